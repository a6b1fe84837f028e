crane_derive::model!(bad {
    [model]
    name = "Bad"
    title = "t"
    source = "s"
    [coordinates]
    x = { unit = "m", doc = "position" }
    [parameters]
    m = { value = 1, unit = "kg", doc = "mass" }
    [energy]
    T = "m/2*dot(x)^2 + m*dot(x)^3"
    V = "0"
});

fn main() {}
