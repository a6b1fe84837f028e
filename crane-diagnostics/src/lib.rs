//! Errors in an input file (a model file, a scenario file): where (file, line, column) and
//! what is wrong, shown with the line and a caret under the offending text; and the
//! "did you mean" hints they carry. In: a file's text and a byte span; out: a
//! [`Diagnostic`]. Shared by the model pipeline and the readers of scenario and problem
//! files, so all report alike; [`fields`] holds the checks those readers make of a value.

pub mod fields;

use std::fmt;

/// A byte range in a model file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Span {
    /// First byte.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
}

impl Span {
    /// A span from `start` to `end`.
    pub fn new(start: usize, end: usize) -> Self {
        Span { start, end }
    }

    /// The smallest span covering both.
    pub fn join(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }
}

/// An error in an input file, rendered as `file:line:column: error: message`, the line and a caret.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// The file as given by the caller.
    pub file: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
    /// What is wrong.
    pub message: String,
    /// The offending line of the file.
    pub source_line: String,
    /// Number of characters to underline (at least 1).
    pub width: usize,
}

impl Diagnostic {
    /// A diagnostic at `span` of the file `file` whose text is `text`.
    pub fn at(file: &str, text: &str, span: Span, message: impl Into<String>) -> Self {
        let start = floor_char_boundary(text, span.start.min(text.len()));
        let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
        let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
        let line = text[..start].matches('\n').count() + 1;
        let column = text[line_start..start].chars().count() + 1;
        let end = floor_char_boundary(text, span.end.clamp(start, line_end));
        let width = text[start..end].chars().count().max(1);
        Diagnostic {
            file: file.to_owned(),
            line,
            column,
            message: message.into(),
            source_line: text[line_start..line_end].trim_end_matches('\r').to_owned(),
            width,
        }
    }
}

fn floor_char_boundary(text: &str, mut i: usize) -> usize {
    while i > 0 && !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{}:{}:{}: error: {}",
            self.file, self.line, self.column, self.message
        )?;
        let gutter = self.line.to_string();
        let pad = " ".repeat(gutter.len());
        writeln!(f, "{pad} |")?;
        writeln!(f, "{gutter} | {}", self.source_line)?;
        write!(f, "{pad} | {}", self.underline())
    }
}

impl Diagnostic {
    /// The line under `source_line` that marks the offending text with carets (tabs kept, so
    /// the carets line up however tabs are shown).
    pub fn underline(&self) -> String {
        let lead: String = self
            .source_line
            .chars()
            .take(self.column - 1)
            .map(|c| if c == '\t' { '\t' } else { ' ' })
            .collect();
        lead + &"^".repeat(self.width)
    }
}

impl std::error::Error for Diagnostic {}

/// The candidate closest to `name` within `max_edits` edits (Levenshtein distance, the
/// same case counting as closest of all), for "did you mean" hints; ties go to the first
/// in alphabetical order, so a hint does not depend on the order candidates come in.
pub fn closest<'a>(
    name: &str,
    candidates: impl IntoIterator<Item = &'a str>,
    max_edits: usize,
) -> Option<&'a str> {
    candidates
        .into_iter()
        .map(|c| {
            let distance = if c.eq_ignore_ascii_case(name) {
                0
            } else {
                strsim::levenshtein(name, c)
            };
            (distance, c)
        })
        .filter(|&(d, c)| d <= max_edits && c != name)
        .min()
        .map(|(_, c)| c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_diagnostic_points_at_its_line_and_column() {
        let text = "a = 1\nbeta = oops\n";
        let d = Diagnostic::at("f.toml", text, Span::new(13, 17), "not a number");
        assert_eq!((d.line, d.column, d.width), (2, 8, 4));
        assert_eq!(
            d.to_string(),
            "f.toml:2:8: error: not a number\n  |\n2 | beta = oops\n  |        ^^^^"
        );
        // a span past the end or inside a character is clamped, never a panic
        let d = Diagnostic::at("f", "é", Span::new(1, 99), "x");
        assert_eq!((d.line, d.column), (1, 1));
    }

    #[test]
    fn hints_find_slips_and_nothing_far() {
        let names = ["theta", "alpha", "m_p"];
        assert_eq!(closest("thetta", names, 2), Some("theta"));
        assert_eq!(closest("M_P", names, 2), Some("m_p"));
        assert_eq!(closest("xyzzy", names, 2), None);
    }
}
