//! Reading a TOML input file and its values with their positions: in, a path, or a field as
//! parsed with its span (`toml::Spanned`); out, the file's text, or the checked value or a
//! [`Diagnostic`] at that span. What every reader of a file does alike: a regular file of
//! bounded size, and values finite, positive, non-empty, a known name.

use crate::{Diagnostic, Span, closest};

/// The closest of `names` to `name` within two edits, when no other is as close.
fn unique_closest<'n>(name: &str, names: &[&'n str]) -> Option<&'n str> {
    let best = closest(name, names.iter().copied(), 2)?;
    let distance = |c: &str| {
        if c.eq_ignore_ascii_case(name) {
            0
        } else {
            strsim::levenshtein(name, c)
        }
    };
    let d = distance(best);
    (names.iter().filter(|c| distance(c) == d).count() == 1).then_some(best)
}
use indexmap::IndexMap;
use std::ops::Range;
use toml::Spanned;

/// Numbers by name, in file order, each with its span.
pub type Table = IndexMap<Spanned<String>, Spanned<f64>>;

/// The file a reader reports against: its path as the user gave it, and its text.
#[derive(Clone, Copy, Debug)]
pub struct Fields<'a> {
    /// The file as given.
    pub path: &'a str,
    /// Its text.
    pub text: &'a str,
}

impl<'a> Fields<'a> {
    /// A reader of the file `path` with contents `text`.
    pub fn new(path: &'a str, text: &'a str) -> Self {
        Fields { path, text }
    }

    /// A diagnostic at the byte range `span`.
    pub fn err(&self, span: Range<usize>, message: impl Into<String>) -> Diagnostic {
        Diagnostic::at(
            self.path,
            self.text,
            Span::new(span.start, span.end),
            message,
        )
    }

    /// The number, refused when NaN or infinite.
    pub fn finite(&self, value: &Spanned<f64>, what: &str) -> Result<f64, Diagnostic> {
        let v = *value.get_ref();
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(
                value.span(),
                format!("{what} must be a finite number, not {v}"),
            ))
        }
    }

    /// The number, refused unless finite and above 0.
    pub fn positive(&self, value: &Spanned<f64>, what: &str) -> Result<f64, Diagnostic> {
        let v = self.finite(value, what)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(value.span(), format!("{what} must be positive, not {v}")))
        }
    }

    /// The text trimmed, refused when empty.
    pub fn text(&self, value: &Spanned<String>, what: &str) -> Result<String, Diagnostic> {
        let v = value.get_ref().trim();
        if v.is_empty() {
            Err(self.err(value.span(), format!("{what} must not be empty")))
        } else {
            Ok(v.to_owned())
        }
    }

    /// The index of a named item among `names`, or an error listing them, with a hint where
    /// one name alone is the closest, within two edits (of `k_i` among `k_E`, `k_v`, `k_p`
    /// none is).
    pub fn index_of(
        &self,
        key: &Spanned<String>,
        names: &[&str],
        what: &str,
    ) -> Result<usize, Diagnostic> {
        let name = key.get_ref();
        names.iter().position(|n| n == name).ok_or_else(|| {
            let hint = unique_closest(name, names)
                .map(|c| format!("; did you mean `{c}`?"))
                .unwrap_or_default();
            self.err(
                key.span(),
                format!(
                    "`{name}` is not {what}; expected one of: {}{hint}",
                    names.join(", ")
                ),
            )
        })
    }

    /// Values per name over `names`, starting from `base`; each finite.
    pub fn values(
        &self,
        table: &Table,
        names: &[&str],
        what: &str,
        base: Vec<f64>,
    ) -> Result<Vec<f64>, Diagnostic> {
        let mut values = base;
        for (key, value) in table {
            let i = self.index_of(key, names, what)?;
            values[i] = self.finite(value, &format!("`{}`", key.get_ref()))?;
        }
        Ok(values)
    }

    /// One of `options`, or an error listing them.
    pub fn choice<'c>(
        &self,
        value: &Spanned<String>,
        options: &[&'c str],
        what: &str,
    ) -> Result<&'c str, Diagnostic> {
        let v = value.get_ref().as_str();
        options.iter().copied().find(|o| *o == v).ok_or_else(|| {
            self.err(
                value.span(),
                format!(
                    "`{v}` is not {what}; expected one of: {}",
                    options.join(", ")
                ),
            )
        })
    }
}

/// The text of the input file at `path` (`kind` names it in messages, e.g. "scenario", with
/// `doc` the document of its format): a regular file (a FIFO or a device is refused, not read)
/// of at most `most` bytes, line ends normalised to `\n`; or a message starting with the path.
pub fn read_input(
    path: &std::path::Path,
    most: u64,
    kind: &str,
    doc: &str,
) -> Result<String, String> {
    read_bounded(
        path,
        most,
        &format!("a {kind} is a TOML file ({doc})"),
        &format!("a {kind} file is a few kilobytes"),
    )
}

/// The text of the regular file at `path` of at most `most` bytes, line ends normalised to
/// `\n`; a FIFO or a device is refused (`not_a_file` says what is expected), and so is a
/// larger file (`why_smaller` says why it should not be), without reading it.
pub fn read_bounded(
    path: &std::path::Path,
    most: u64,
    not_a_file: &str,
    why_smaller: &str,
) -> Result<String, String> {
    use std::io::Read;
    let shown = path.display();
    let metadata = std::fs::metadata(path).map_err(|e| format!("{shown}: {e}"))?;
    if !metadata.is_file() {
        return Err(format!("{shown}: not a regular file; {not_a_file}"));
    }
    let too_large = || format!("{shown}: larger than {} MiB; {why_smaller}", most >> 20);
    if metadata.len() > most {
        return Err(too_large());
    }
    let mut text = String::new();
    std::fs::File::open(path)
        .and_then(|file| file.take(most + 1).read_to_string(&mut text))
        .map_err(|e| format!("{shown}: {e}"))?;
    // the file may have grown since it was measured
    if text.len() as u64 > most {
        return Err(too_large());
    }
    Ok(text.replace("\r\n", "\n"))
}

#[cfg(test)]
mod tests {
    use super::unique_closest;

    #[test]
    fn a_hint_names_the_one_closest_name_only() {
        assert_eq!(
            unique_closest("alpah", &["x", "alpha", "beta"]),
            Some("alpha")
        );
        assert_eq!(unique_closest("k_i", &["k_E", "k_v", "k_p", "k_d"]), None);
        assert_eq!(unique_closest("gamma", &["x", "alpha", "beta"]), None);
    }
}
