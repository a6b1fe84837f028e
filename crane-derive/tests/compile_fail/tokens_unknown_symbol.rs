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
    T = "m/2*dot(x)^2"
    V = "m*g*x"
});

fn main() {}
