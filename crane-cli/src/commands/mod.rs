//! One module per command, each a `run(args) -> Result<(), Error>` over its own `Args`.

pub mod eval;
pub mod fmu;
pub mod laws;
pub mod linearize;
pub mod list;
pub mod optimize;
pub mod show;
pub mod simulate;
pub mod sweep;
pub mod view;
