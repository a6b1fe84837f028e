// Not on the first line of the file: the message must still name the file's lines.

crane_derive::model!(bad {
    [model]
    name = "Bad"
    title = "t"
    source = "s"
    [coordinates]
    x = { unit = "m", doc = "position" }
    [parameters]
    x = { value = 1, unit = "kg", doc = "mass" }
    [energy]
    T = "dot(x)^2"
    V = "0"
});

fn main() {}
