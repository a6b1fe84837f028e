crane_derive::model!(42);

fn main() {}
