crane_derive::model!(bad, r#"
[model]
name = "Bad"
title = "t"
source = "s"
[coordinates]
x = { unit = "m", doc = "position" }
theta = { unit = "rad", doc = "angle" }
[parameters]
m = { value = 1, unit = "kg", doc = "mass" }
[energy]
T = "m/2*dot(x)^2 +"
V = "0"
"#);

fn main() {}
