crane_derive::model!("../../models/overhead_crane_3d.toml");

fn main() {}
