crane_derive::model!("models/no_such_crane.toml");

fn main() {}
