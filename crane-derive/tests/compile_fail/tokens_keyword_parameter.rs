crane_derive::model!(bad {
    [model]
    name = "Bad"
    title = "t"
    source = "s"
    [coordinates]
    x = { unit = "m", doc = "position" }
    [parameters]
    // `impl` would be pasted into the generated Rust as a field name
    impl = { value = 1, unit = "kg", doc = "mass" }
    [energy]
    T = "impl/2*dot(x)^2"
    V = "0"
});

fn main() {}
