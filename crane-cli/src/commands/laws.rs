//! `crane laws`: every control law a scenario can name, with its models, gains and source.

use crate::Error;
use crate::output::print_text;

/// Prints the laws.
pub fn run() -> Result<(), Error> {
    let mut text = String::new();
    for law in crane_sim::laws::all() {
        text.push_str(&format!("{}  ({})\n", law.name, law.models.describe()));
        text.push_str(&format!("    {}\n", law.doc));
        text.push_str(&format!("    gains: {}\n", law.gains.describe()));
        text.push_str(&format!("    source: {}\n", law.source));
    }
    Ok(print_text(&text)?)
}
