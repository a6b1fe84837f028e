crane_derive::model!(bad {
    [model]
    name = "Bad"
    title = "t"
    source = "s"
    [coordinates]
    x = { unit = "m" doc = "position" }
    [energy]
    T = "dot(x)^2"
    V = "0"
});

fn main() {}
