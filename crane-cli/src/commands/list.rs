//! `crane list`: the id of every model, one a line.

use crate::Error;
use crate::output::print_text;
use crane_models::generated::MODELS;

/// Prints the ids.
pub fn run() -> Result<(), Error> {
    let ids: Vec<&str> = MODELS.iter().map(|m| m.id()).collect();
    Ok(print_text(&(ids.join("\n") + "\n"))?)
}
