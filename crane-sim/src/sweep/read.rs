//! Sweep files: in, the path and text of `sweeps/<name>.toml`; out, a checked [`Sweep`] (the
//! base scenario or problem with the fixed settings applied, what varies and how, the seed and
//! the number of draws) or a [`Diagnostic`] naming file, line and column.
//!
//! The format is documented in `docs/sweeps.md`. Every path a sweep sets is tried on the base
//! file here, one at a time at a value it can take, so a sweep that reads cannot fail later
//! for a reason the sweep file shows; what a run's drawn values make of the base file is that
//! run's outcome, recorded in its row.

use super::base::{BaseFile, Instance, KeyPath, Kind};
use crane_diagnostics::Diagnostic;
use crane_diagnostics::fields::Fields;
use indexmap::IndexMap;
use serde::Deserialize;
use std::path::Path;
use toml::Spanned;

/// The most runs a sweep may hold: 10⁷ rows of a 7-DOF crane's summary are a few GB.
pub const MAX_RUNS: u128 = 10_000_000;

/// The largest sweep file read.
pub const MAX_SWEEP_BYTES: u64 = 1 << 20;

/// How one quantity varies over the runs.
#[derive(Clone, Debug, PartialEq)]
pub enum Variation {
    /// Every value, each in its own runs: an axis of the grid.
    Grid(Vec<f64>),
    /// A draw per run, uniform on [low, high].
    Uniform {
        /// Lowest value.
        low: f64,
        /// Highest value.
        high: f64,
    },
    /// A draw per run, normal with this mean and standard deviation.
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation.
        std: f64,
    },
}

impl Variation {
    /// A value the variation takes, for trying its path on the base file.
    fn typical(&self) -> f64 {
        match self {
            Variation::Grid(values) => values[0],
            Variation::Uniform { low, high } => 0.5 * (low + high),
            Variation::Normal { mean, .. } => *mean,
        }
    }
}

/// One quantity of the base file that the sweep varies.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Where in the base file.
    pub path: KeyPath,
    /// How.
    pub variation: Variation,
    /// How, in words, as the sweep file put it (e.g. "uniform within ±20 % of 100").
    pub description: String,
}

/// A checked sweep.
#[derive(Clone, Debug)]
pub struct Sweep {
    /// The file as given.
    pub path: String,
    /// Its stem: the name of the outputs.
    pub name: String,
    /// One line on what it asks.
    pub title: String,
    /// The file it varies, with the fixed settings of `[set]` applied.
    pub base: BaseFile,
    /// The settings of `[set]`, in file order.
    pub fixed: Vec<(KeyPath, f64)>,
    /// What varies, in file order.
    pub variables: Vec<Variable>,
    /// The seed of the random draws.
    pub seed: u64,
    /// Random draws per point of the grid.
    pub draws: usize,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSweep {
    title: Spanned<String>,
    scenario: Option<Spanned<String>>,
    problem: Option<Spanned<String>>,
    seed: Option<Spanned<i64>>,
    draws: Option<Spanned<i64>>,
    #[serde(default)]
    set: IndexMap<Spanned<String>, Spanned<f64>>,
    vary: Spanned<IndexMap<Spanned<String>, Spanned<RawVariation>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawVariation {
    values: Option<Spanned<Vec<Spanned<f64>>>>,
    linspace: Option<Spanned<Linspace>>,
    uniform: Option<Spanned<(Spanned<f64>, Spanned<f64>)>>,
    normal: Option<Spanned<(Spanned<f64>, Spanned<f64>)>>,
    relative: Option<Spanned<f64>>,
}

/// `linspace = [from, to, count]`.
type Linspace = (Spanned<f64>, Spanned<f64>, Spanned<i64>);

const KINDS: &str = "values = [...], linspace = [from, to, count], uniform = [low, high], \
    normal = [mean, std] or relative = r (uniform within ±r of the base file's value)";

/// Reads the sweep file `path` (shown as given) with contents `text`; the base file it names
/// is read relative to the sweep file's folder.
pub fn parse_sweep(path: &str, text: &str) -> Result<Sweep, Diagnostic> {
    let r = Fields::new(path, text);
    let raw: RawSweep = toml::from_str(text).map_err(|e| {
        let span = e.span().unwrap_or(0..0);
        r.err(span, e.message().trim_end().to_owned())
    })?;
    let (kind, file) = match (&raw.scenario, &raw.problem) {
        (Some(s), None) => (Kind::Scenario, s),
        (None, Some(p)) => (Kind::Problem, p),
        (Some(_), Some(p)) => {
            return Err(r.err(
                p.span(),
                "a sweep varies one file: give `scenario` or `problem`, not both",
            ));
        }
        (None, None) => {
            return Err(r.err(
                raw.title.span(),
                "a sweep names the file it varies: add `scenario = \"...\"` or `problem = \"...\"`",
            ));
        }
    };
    let folder = Path::new(path).parent().unwrap_or(Path::new(""));
    let base_path = tidy(&folder.join(r.text(file, kind.key())?));
    let mut base = BaseFile::read(kind, &base_path).map_err(|why| {
        r.err(
            file.span(),
            format!("the {} this sweep varies cannot be used: {why}", kind.key()),
        )
    })?;
    let mut fixed = Vec::new();
    for (key, value) in &raw.set {
        let at = read_path(&r, key)?;
        let v = r.finite(value, &format!("`{at}`"))?;
        base.set(&at, v)
            .and_then(|()| base.instantiate(&[]).map(drop))
            .map_err(|why| r.err(key.span(), format!("`{at}` = {v} cannot be set: {why}")))?;
        fixed.push((at, v));
    }
    let plain = base
        .instantiate(&[])
        .map_err(|why| r.err(file.span(), why))?;
    if raw.vary.get_ref().is_empty() {
        return Err(r.err(raw.vary.span(), "nothing varies: `[vary]` is empty"));
    }
    let mut variables: Vec<Variable> = Vec::new();
    for (key, raw_variation) in raw.vary.get_ref() {
        let at = read_path(&r, key)?;
        if variables.iter().any(|v| v.path == at) || fixed.iter().any(|(p, _)| *p == at) {
            return Err(r.err(key.span(), format!("`{at}` is set twice")));
        }
        let (variation, description) = read_variation(&r, &base, &plain, &at, raw_variation)?;
        // every value of a grid is in the file, so each is checked here, at its place; a
        // random draw is checked when it is drawn, and a refused one is its run's outcome
        let tried: Vec<(f64, std::ops::Range<usize>)> =
            match (&variation, &raw_variation.get_ref().values) {
                (Variation::Grid(values), Some(listed)) => values
                    .iter()
                    .zip(listed.get_ref())
                    .map(|(&v, spanned)| (v, spanned.span()))
                    .collect(),
                (Variation::Grid(values), None) => {
                    values.iter().map(|&v| (v, key.span())).collect()
                }
                _ => vec![(variation.typical(), key.span())],
            };
        for (value, span) in tried {
            base.instantiate(&[(&at, value)]).map_err(|why| {
                r.err(
                    span,
                    format!("`{at}` cannot be varied: with {value} there, {why}"),
                )
            })?;
        }
        variables.push(Variable {
            path: at,
            variation,
            description,
        });
    }
    let seed = match &raw.seed {
        None => 0,
        Some(s) => u64::try_from(*s.get_ref()).map_err(|_| {
            r.err(
                s.span(),
                format!("seed must be 0 or more, not {}", s.get_ref()),
            )
        })?,
    };
    let draws = match &raw.draws {
        None => 1,
        Some(d) if *d.get_ref() >= 1 => *d.get_ref() as u128,
        Some(d) => {
            return Err(r.err(
                d.span(),
                format!("draws must be 1 or more, not {}", d.get_ref()),
            ));
        }
    };
    let points: u128 = variables
        .iter()
        .map(|v| match &v.variation {
            Variation::Grid(values) => values.len() as u128,
            _ => 1,
        })
        .try_fold(1u128, |acc, n| {
            acc.checked_mul(n).filter(|&t| t <= MAX_RUNS)
        })
        .unwrap_or(u128::MAX);
    let runs = points.saturating_mul(draws);
    if runs > MAX_RUNS {
        let span = raw.draws.as_ref().map_or(raw.vary.span(), |d| d.span());
        return Err(r.err(
            span,
            format!("the sweep would make more than {MAX_RUNS} runs; split it into several sweeps"),
        ));
    }
    let name = Path::new(path)
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("")
        .to_owned();
    Ok(Sweep {
        path: path.to_owned(),
        name,
        title: r.text(&raw.title, "title")?,
        base,
        fixed,
        variables,
        seed,
        draws: draws as usize,
    })
}

fn read_path(r: &Fields, key: &Spanned<String>) -> Result<KeyPath, Diagnostic> {
    KeyPath::parse(key.get_ref()).ok_or_else(|| {
        r.err(
            key.span(),
            format!(
                "`{}` is not a path into the file: write dotted keys, e.g. \"parameters.m\" or \"initial.q.theta1\"",
                key.get_ref()
            ),
        )
    })
}

/// The variation of `at`, and its description; `plain` is the base file as read, for the
/// value a relative variation is relative to.
fn read_variation(
    r: &Fields,
    base: &BaseFile,
    plain: &Instance,
    at: &KeyPath,
    raw: &Spanned<RawVariation>,
) -> Result<(Variation, String), Diagnostic> {
    let v = raw.get_ref();
    let given = [
        v.values.is_some(),
        v.linspace.is_some(),
        v.uniform.is_some(),
        v.normal.is_some(),
        v.relative.is_some(),
    ]
    .iter()
    .filter(|&&g| g)
    .count();
    if given != 1 {
        return Err(r.err(
            raw.span(),
            format!("`{at}` needs exactly one way to vary: {KINDS}"),
        ));
    }
    let number = |value: &Spanned<f64>, what: &str| r.finite(value, &format!("{what} of `{at}`"));
    if let Some(values) = &v.values {
        let list = values
            .get_ref()
            .iter()
            .map(|x| number(x, "a value"))
            .collect::<Result<Vec<_>, _>>()?;
        if list.is_empty() {
            return Err(r.err(values.span(), format!("`{at}` has no values")));
        }
        let text = format!("each of {}", list_text(&list));
        return Ok((Variation::Grid(list), text));
    }
    if let Some(spec) = &v.linspace {
        let (from, to, count) = spec.get_ref();
        let (a, b) = (number(from, "the start")?, number(to, "the end")?);
        let n = *count.get_ref();
        if !(2..=MAX_RUNS as i64).contains(&n) {
            return Err(r.err(
                count.span(),
                format!("a linspace needs a count of 2 or more, not {n}"),
            ));
        }
        // the ends exactly, and the points between as numpy.linspace places them
        let list = (0..n)
            .map(|k| {
                if k == n - 1 {
                    b
                } else {
                    a + (b - a) * k as f64 / (n - 1) as f64
                }
            })
            .collect();
        return Ok((
            Variation::Grid(list),
            format!("{n} values evenly from {a} to {b}"),
        ));
    }
    if let Some(spec) = &v.uniform {
        let (low, high) = spec.get_ref();
        let (lo, hi) = (number(low, "the low end")?, number(high, "the high end")?);
        if lo > hi {
            return Err(r.err(
                spec.span(),
                format!("uniform needs low ≤ high, not [{lo}, {hi}]"),
            ));
        }
        return Ok((
            Variation::Uniform { low: lo, high: hi },
            format!("uniform on [{lo}, {hi}]"),
        ));
    }
    if let Some(spec) = &v.normal {
        let (mean, std) = spec.get_ref();
        let (m, s) = (
            number(mean, "the mean")?,
            number(std, "the standard deviation")?,
        );
        if s < 0.0 {
            return Err(r.err(
                std.span(),
                format!("a standard deviation must be 0 or more, not {s}"),
            ));
        }
        return Ok((
            Variation::Normal { mean: m, std: s },
            format!("normal, mean {m}, standard deviation {s}"),
        ));
    }
    let relative = v.relative.as_ref().expect("one kind is given");
    let share = number(relative, "the relative spread")?;
    if !(0.0..1.0).contains(&share) {
        return Err(r.err(
            relative.span(),
            format!("a relative spread must be at least 0 and below 1 (a share, 0.2 for ±20 %), not {share}"),
        ));
    }
    let centre = base_value(base, plain, at).ok_or_else(|| {
        r.err(
            raw.span(),
            format!(
                "`{at}` has no value in {} to vary relative to; give one there or in `[set]`, or vary it by uniform = [low, high]",
                base.path
            ),
        )
    })?;
    let spread = share * centre.abs();
    Ok((
        Variation::Uniform {
            low: centre - spread,
            high: centre + spread,
        },
        format!("uniform within ±{} % of {centre}", 100.0 * share),
    ))
}

/// The value at `at` in the base file, or for a model parameter that it does not set, the
/// model's default.
fn base_value(base: &BaseFile, plain: &Instance, at: &KeyPath) -> Option<f64> {
    if let Some(v) = base.number_at(at) {
        return Some(v);
    }
    match at.parts() {
        [section, name] if section == "parameters" => {
            let i = plain
                .model()
                .parameters()
                .iter()
                .position(|p| p.name == name)?;
            Some(plain.parameters()[i])
        }
        _ => None,
    }
}

/// `path` with `.` parts dropped and each `..` cancelling the folder before it, as far as it
/// can without the file system: `sweeps/../scenarios/x.toml` is shown as `scenarios/x.toml`.
fn tidy(path: &Path) -> std::path::PathBuf {
    use std::path::Component;
    let mut parts: Vec<Component> = Vec::new();
    for part in path.components() {
        match part {
            Component::CurDir => {}
            Component::ParentDir if matches!(parts.last(), Some(Component::Normal(_))) => {
                parts.pop();
            }
            other => parts.push(other),
        }
    }
    parts.iter().collect()
}

fn list_text(values: &[f64]) -> String {
    let shown: Vec<String> = values.iter().take(6).map(|v| v.to_string()).collect();
    if values.len() > 6 {
        format!("{}, … ({} values)", shown.join(", "), values.len())
    } else {
        shown.join(", ")
    }
}

/// Reads the sweep file at `path`: a regular file of at most [`MAX_SWEEP_BYTES`].
pub fn read_sweep(path: &Path) -> Result<Sweep, String> {
    let text =
        crane_diagnostics::fields::read_input(path, MAX_SWEEP_BYTES, "sweep", "docs/sweeps.md")?;
    parse_sweep(&path.display().to_string(), &text).map_err(|d| d.to_string())
}
