//! Parse stage: model file text → [`ModelFile`].
//!
//! In: the TOML text of one model file and the path it is shown under.
//! Out: the model's metadata, coordinates, parameters, definitions and energies, with
//! every expression parsed and every name validated; or a [`Diagnostic`] at the first
//! problem. Nothing here knows about derivatives or Rust.

pub mod expr;
pub mod visual;

use crate::diagnostic::{Diagnostic, Span};
use crate::names;
use expr::{Condition, Expr, ExprKind, Origin};
use indexmap::IndexMap;
use serde::Deserialize;
use std::collections::HashMap;
use toml::Spanned;
pub use visual::Visual;

/// A name as written, with where it is written.
#[derive(Clone, Debug, PartialEq)]
pub struct Name {
    /// The identifier.
    pub text: String,
    /// Its span in the file.
    pub span: Span,
}

/// A generalized coordinate.
#[derive(Clone, Debug, PartialEq)]
pub struct Coordinate {
    /// Name.
    pub name: Name,
    /// Unit, e.g. `rad`.
    pub unit: String,
    /// What it is.
    pub doc: String,
    /// Whether a generalized force drives it.
    pub actuated: bool,
    /// Valid open interval.
    pub domain: Domain,
}

/// An interval of valid values; a missing bound is unbounded.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Domain {
    /// The condition as written (empty when unbounded).
    pub text: String,
    /// Lower bound.
    pub lower: Option<f64>,
    /// Upper bound.
    pub upper: Option<f64>,
    /// Whether the lower bound itself is valid (`>=`).
    pub lower_inclusive: bool,
    /// Whether the upper bound itself is valid (`<=`).
    pub upper_inclusive: bool,
}

impl Domain {
    /// Whether `x` is inside: finite, and within each bound given.
    pub fn contains(&self, x: f64) -> bool {
        let above = |lo: f64| {
            if self.lower_inclusive {
                x >= lo
            } else {
                x > lo
            }
        };
        let below = |hi: f64| {
            if self.upper_inclusive {
                x <= hi
            } else {
                x < hi
            }
        };
        x.is_finite() && self.lower.is_none_or(above) && self.upper.is_none_or(below)
    }
}

/// A model parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    /// Name.
    pub name: Name,
    /// Default value (the paper's).
    pub value: f64,
    /// Unit.
    pub unit: String,
    /// What it is, with its source.
    pub doc: String,
}

/// A `let` definition.
#[derive(Clone, Debug, PartialEq)]
pub struct Definition {
    /// Name.
    pub name: Name,
    /// Its expression.
    pub expr: Expr,
}

/// A named input u_k of the model, entering through [`Force`]s.
#[derive(Clone, Debug, PartialEq)]
pub struct InputDecl {
    /// Name.
    pub name: Name,
    /// Unit.
    pub unit: String,
    /// What it is.
    pub doc: String,
    /// Lower bound, if any.
    pub min: Option<f64>,
    /// Upper bound, if any.
    pub max: Option<f64>,
}

/// Where a force acts, and so how virtual work turns it into generalized forces.
#[derive(Clone, Debug, PartialEq)]
pub enum ForceKind {
    /// A force vector at a point p(q): Q = (∂p/∂q)ᵀ F.
    AtPoint {
        /// The point, a 3-vector without velocities.
        point: Expr,
        /// The force, a 3-vector.
        force: Expr,
    },
    /// A torque on a body of angular velocity ω (linear in q̇): Q = (∂ω/∂q̇)ᵀ τ.
    Torque {
        /// The body's angular velocity.
        angular_velocity: Expr,
        /// The torque, a 3-vector.
        torque: Expr,
    },
    /// A generalized force on one coordinate.
    OnCoordinate {
        /// The coordinate's index.
        coordinate: usize,
        /// The force, a scalar.
        force: Expr,
    },
}

/// An applied force of `[forces]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Force {
    /// Its key in `[forces]`.
    pub name: Name,
    /// What it is.
    pub doc: String,
    /// Where and how it acts.
    pub kind: ForceKind,
}

impl Force {
    /// The expression of the force or torque itself.
    pub fn value(&self) -> &Expr {
        match &self.kind {
            ForceKind::AtPoint { force, .. } | ForceKind::OnCoordinate { force, .. } => force,
            ForceKind::Torque { torque, .. } => torque,
        }
    }
}

/// An input as the generated code describes it ([`ModelFile::described_inputs`]).
#[derive(Clone, Debug, PartialEq)]
pub struct InputDescription {
    /// Name.
    pub name: String,
    /// Unit.
    pub unit: String,
    /// What it is.
    pub doc: String,
    /// Lower bound, if any.
    pub min: Option<f64>,
    /// Upper bound, if any.
    pub max: Option<f64>,
}

/// A parsed and validated model file.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelFile {
    /// Model id: the file stem, a snake_case module name.
    pub id: String,
    /// Path the file is shown under in diagnostics and headers.
    pub path: String,
    /// The file's text (for diagnostics of later stages).
    pub text: String,
    /// Rust type name.
    pub name: String,
    /// One-line title.
    pub title: String,
    /// Paper and equations the model follows.
    pub source: String,
    /// Coordinates in order.
    pub coordinates: Vec<Coordinate>,
    /// Parameters in order.
    pub parameters: Vec<Parameter>,
    /// Derived parameters (functions of the parameters), in order.
    pub derived: Vec<Definition>,
    /// Definitions in order.
    pub definitions: Vec<Definition>,
    /// Kinetic energy T.
    pub kinetic: Expr,
    /// Potential energy V.
    pub potential: Expr,
    /// Named inputs, in order (empty when the model uses `actuated = true` or has none).
    pub inputs: Vec<InputDecl>,
    /// The Rayleigh dissipation function D, if any.
    pub dissipation: Option<Expr>,
    /// Applied forces, in order.
    pub forces: Vec<Force>,
    /// What a view of the model draws (`[visual]`, or the default scene).
    pub visual: Visual,
}

impl ModelFile {
    /// Whether the inputs are the `actuated = true` shorthand: one unit force per actuated
    /// coordinate, named after it.
    pub fn shorthand_inputs(&self) -> bool {
        self.inputs.is_empty()
    }

    /// The names of the inputs, in order: the declared ones, or the actuated coordinates.
    pub fn input_names(&self) -> Vec<&str> {
        if self.shorthand_inputs() {
            self.coordinates
                .iter()
                .filter(|c| c.actuated)
                .map(|c| c.name.text.as_str())
                .collect()
        } else {
            self.inputs.iter().map(|i| i.name.text.as_str()).collect()
        }
    }

    /// Every input as the generated code describes it: the declared ones, or for
    /// `actuated = true` one generalized force per actuated coordinate, named after it, in N
    /// for a length and N m for an angle.
    pub fn described_inputs(&self) -> Vec<InputDescription> {
        if !self.shorthand_inputs() {
            return self
                .inputs
                .iter()
                .map(|i| InputDescription {
                    name: i.name.text.clone(),
                    unit: i.unit.clone(),
                    doc: i.doc.clone(),
                    min: i.min,
                    max: i.max,
                })
                .collect();
        }
        self.coordinates
            .iter()
            .filter(|c| c.actuated)
            .map(|c| InputDescription {
                name: c.name.text.clone(),
                unit: match c.unit.as_str() {
                    "m" => "N".to_owned(),
                    "rad" => "N m".to_owned(),
                    other => format!("generalized force of {other}"),
                },
                doc: format!("generalized force on `{}` (`actuated = true`)", c.name.text),
                min: None,
                max: None,
            })
            .collect()
    }

    /// A diagnostic at `span` of this file.
    pub fn error(&self, span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic::at(&self.path, &self.text, span, message)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    model: Spanned<RawMeta>,
    coordinates: Spanned<IndexMap<Spanned<String>, Spanned<RawCoordinate>>>,
    #[serde(default)]
    parameters: IndexMap<Spanned<String>, Spanned<RawParameter>>,
    #[serde(default)]
    derived: IndexMap<Spanned<String>, Spanned<String>>,
    #[serde(default, rename = "let")]
    definitions: IndexMap<Spanned<String>, Spanned<String>>,
    energy: Spanned<RawEnergy>,
    #[serde(default)]
    inputs: IndexMap<Spanned<String>, Spanned<RawInput>>,
    dissipation: Option<Spanned<RawDissipation>>,
    #[serde(default)]
    forces: IndexMap<Spanned<String>, Spanned<RawForce>>,
    visual: Option<Spanned<visual::RawVisual>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawInput {
    unit: Spanned<String>,
    doc: Spanned<String>,
    min: Option<Spanned<toml::Value>>,
    max: Option<Spanned<toml::Value>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
struct RawDissipation {
    D: Spanned<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawForce {
    at: Option<Spanned<String>>,
    angular_velocity: Option<Spanned<String>>,
    on: Option<Spanned<String>>,
    force: Option<Spanned<String>>,
    torque: Option<Spanned<String>>,
    doc: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMeta {
    name: Spanned<String>,
    title: Spanned<String>,
    source: Spanned<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCoordinate {
    unit: Spanned<String>,
    doc: Spanned<String>,
    #[serde(default)]
    actuated: bool,
    domain: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawParameter {
    value: Spanned<toml::Value>,
    unit: Spanned<String>,
    doc: Spanned<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
struct RawEnergy {
    T: Spanned<String>,
    V: Spanned<String>,
}

/// Parses the model file `path` (shown as given) with contents `text`.
pub fn parse_model(path: &str, text: &str) -> Result<ModelFile, Diagnostic> {
    check_path(path, text)?;
    let id = std::path::Path::new(path)
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("")
        .to_owned();
    let whole = Span::new(0, 0);
    if let Some(why) = names::check_model_id(&id) {
        return Err(Diagnostic::at(path, text, whole, why));
    }
    if let Some((at, c)) = hidden_character(text) {
        let span = Span::new(at, at + c.len_utf8());
        let why = format!(
            "the model file contains {}; a reviewer would not see it",
            describe(c)
        );
        return Err(Diagnostic::at(path, text, span, why));
    }
    let raw: RawFile = toml::from_str(text).map_err(|e| {
        let span = e.span().map_or(whole, |r| Span::new(r.start, r.end));
        Diagnostic::at(path, text, span, e.message().trim_end().to_owned())
    })?;
    let mut reader = Reader {
        path,
        text,
        defined: HashMap::new(),
    };
    let meta = raw.model.get_ref();
    let name = &meta.name;
    if let Some(why) = names::check_type_name(name.get_ref()) {
        return Err(reader.err(spanned_range(name), why));
    }
    let mut file = ModelFile {
        id,
        path: path.to_owned(),
        text: text.to_owned(),
        name: name.get_ref().clone(),
        title: reader.visible(&meta.title)?,
        source: reader.visible(&meta.source)?,
        coordinates: Vec::new(),
        parameters: Vec::new(),
        derived: Vec::new(),
        definitions: Vec::new(),
        kinetic: placeholder(),
        potential: placeholder(),
        inputs: Vec::new(),
        dissipation: None,
        forces: Vec::new(),
        visual: Visual {
            points: Vec::new(),
            links: Vec::new(),
            bodies: Vec::new(),
            trace: None,
            given: false,
        },
    };
    if raw.coordinates.get_ref().is_empty() {
        let why = "a model needs at least one coordinate".to_owned();
        return Err(reader.err(spanned_range(&raw.coordinates), why));
    }
    for (key, value) in raw.coordinates.get_ref() {
        file.coordinates
            .push(reader.coordinate(key, value.get_ref())?);
    }
    for (key, value) in &raw.parameters {
        file.parameters
            .push(reader.parameter(key, value.get_ref())?);
    }
    for (key, value) in &raw.inputs {
        file.inputs.push(reader.input(key, value.get_ref())?);
    }
    if !file.inputs.is_empty()
        && let Some(c) = file.coordinates.iter().find(|c| c.actuated)
    {
        let why = format!(
            "ambiguous actuation: `{}` is `actuated = true` while the model declares [inputs]; \
             drive it through a force of an input instead (`on = \"{}\"` in [forces])",
            c.name.text, c.name.text
        );
        return Err(reader.err(c.name.span, why));
    }
    for (key, value) in &raw.derived {
        let name = reader.define(key, true)?;
        let expr = parse_string_expr(path, text, value)?;
        file.derived.push(Definition { name, expr });
    }
    for (key, value) in &raw.definitions {
        let name = reader.define(key, false)?;
        let expr = parse_string_expr(path, text, value)?;
        file.definitions.push(Definition { name, expr });
    }
    if let Some(&span) = reader.defined.get(&file.name) {
        let why = format!(
            "`{}` is also the model's type name; a quantity of the model cannot share it",
            file.name
        );
        return Err(reader.err(span, why));
    }
    let energy = raw.energy.get_ref();
    file.kinetic = parse_string_expr(path, text, &energy.T)?;
    file.potential = parse_string_expr(path, text, &energy.V)?;
    if let Some(d) = &raw.dissipation {
        file.dissipation = Some(parse_string_expr(path, text, &d.get_ref().D)?);
    }
    for (key, value) in &raw.forces {
        let force = reader.force(key, value, &file.coordinates)?;
        file.forces.push(force);
    }
    file.visual = match &raw.visual {
        Some(v) => visual::visual(&reader, v, &file)?,
        None => visual::default_visual(&file),
    };
    Ok(file)
}

/// Refuses a path that would not stay on one line of the generated header: it may hold no
/// control character at all (newlines included) and no bidirectional control.
fn check_path(path: &str, text: &str) -> Result<(), Diagnostic> {
    let hidden = path
        .chars()
        .find(|&c| c.is_control())
        .or_else(|| hidden_character(path).map(|(_, c)| c));
    match hidden {
        None => Ok(()),
        Some(c) => Err(Diagnostic::at(
            &path.escape_debug().to_string(),
            text,
            Span::new(0, 0),
            format!(
                "the model file's path contains {}; it would reach the generated code",
                describe(c)
            ),
        )),
    }
}

/// Reads the tables of one model file, remembering every name it defines.
struct Reader<'a> {
    path: &'a str,
    text: &'a str,
    defined: HashMap<String, Span>,
}

impl Reader<'_> {
    fn err(&self, span: Span, message: String) -> Diagnostic {
        Diagnostic::at(self.path, self.text, span, message)
    }

    /// A decoded string that reaches generated code; escapes (`\r`, `\u202E`) are decoded
    /// by now, so it is checked again as a value.
    fn visible(&self, s: &Spanned<String>) -> Result<String, Diagnostic> {
        match hidden_character(s.get_ref()) {
            None => Ok(s.get_ref().clone()),
            Some((_, c)) => Err(self.err(
                spanned_range(s),
                format!(
                    "this text contains {}; it would reach the generated code",
                    describe(c)
                ),
            )),
        }
    }

    /// A newly defined name: valid (for Rust too when `rust`), and not defined before.
    fn define(&mut self, n: &Spanned<String>, rust: bool) -> Result<Name, Diagnostic> {
        let span = key_span(self.text, n);
        let check = if rust {
            names::check_rust_name
        } else {
            names::check_name
        };
        if let Some(why) = check(n.get_ref()) {
            return Err(self.err(span, why));
        }
        if let Some(first) = self.defined.get(n.get_ref()) {
            let first = Diagnostic::at(self.path, self.text, *first, "");
            return Err(self.err(
                span,
                format!(
                    "`{}` is defined twice (first at line {}, column {})",
                    n.get_ref(),
                    first.line,
                    first.column
                ),
            ));
        }
        self.defined.insert(n.get_ref().clone(), span);
        Ok(Name {
            text: n.get_ref().clone(),
            span,
        })
    }

    fn coordinate(
        &mut self,
        key: &Spanned<String>,
        c: &RawCoordinate,
    ) -> Result<Coordinate, Diagnostic> {
        let name = self.define(key, true)?;
        let domain = match &c.domain {
            None => Domain::default(),
            Some(d) => parse_domain(self.path, self.text, d, &name.text)?,
        };
        Ok(Coordinate {
            name,
            unit: self.visible(&c.unit)?,
            doc: self.visible(&c.doc)?,
            actuated: c.actuated,
            domain,
        })
    }

    fn input(&mut self, key: &Spanned<String>, i: &RawInput) -> Result<InputDecl, Diagnostic> {
        let name = self.define(key, true)?;
        let bound = |b: &Option<Spanned<toml::Value>>, which: &str| match b {
            None => Ok(None),
            Some(v) => match v.get_ref() {
                toml::Value::Integer(i) => Ok(Some(*i as f64)),
                toml::Value::Float(f) if f.is_finite() => Ok(Some(*f)),
                _ => Err(self.err(
                    spanned_range(v),
                    format!(
                        "the {which} of input `{}` must be a finite number",
                        name.text
                    ),
                )),
            },
        };
        let (min, max) = (bound(&i.min, "min")?, bound(&i.max, "max")?);
        if let (Some(lo), Some(hi), Some(at)) = (min, max, &i.max)
            && lo >= hi
        {
            let why = format!("input `{}` has min {lo} not below its max {hi}", name.text);
            return Err(self.err(spanned_range(at), why));
        }
        Ok(InputDecl {
            name,
            unit: self.visible(&i.unit)?,
            doc: self.visible(&i.doc)?,
            min,
            max,
        })
    }

    /// One `[forces.<name>]` table: exactly one of `at` + `force`, `angular_velocity` +
    /// `torque` or `on` + `force`.
    fn force(
        &mut self,
        key: &Spanned<String>,
        raw: &Spanned<RawForce>,
        coordinates: &[Coordinate],
    ) -> Result<Force, Diagnostic> {
        let span = key_span(self.text, key);
        if let Some(why) = names::check_name(key.get_ref()) {
            return Err(self.err(span, why));
        }
        let name = Name {
            text: key.get_ref().clone(),
            span,
        };
        let f = raw.get_ref();
        let whole = spanned_range(raw);
        let expr = |s: &Spanned<String>| parse_string_expr(self.path, self.text, s);
        let doc = match &f.doc {
            Some(d) => self.visible(d)?,
            None => String::new(),
        };
        let kind = match (&f.at, &f.angular_velocity, &f.on, &f.force, &f.torque) {
            (Some(at), None, None, Some(force), None) => ForceKind::AtPoint {
                point: expr(at)?,
                force: expr(force)?,
            },
            (None, Some(w), None, None, Some(torque)) => ForceKind::Torque {
                angular_velocity: expr(w)?,
                torque: expr(torque)?,
            },
            (None, None, Some(on), Some(force), None) => {
                let Some(coordinate) = coordinates
                    .iter()
                    .position(|c| &c.name.text == on.get_ref())
                else {
                    let why = format!(
                        "`{}` is not a coordinate; `on` names the coordinate the force acts on",
                        on.get_ref()
                    );
                    return Err(self.err(spanned_range(on), why));
                };
                ForceKind::OnCoordinate {
                    coordinate,
                    force: expr(force)?,
                }
            }
            _ => {
                let why = format!(
                    "force `{}` needs exactly one of: `at` and `force` (a force at a point), \
                     `angular_velocity` and `torque` (a torque on a body), or `on` and `force` \
                     (a generalized force on a coordinate)",
                    name.text
                );
                return Err(self.err(whole, why));
            }
        };
        Ok(Force { name, doc, kind })
    }

    fn parameter(
        &mut self,
        key: &Spanned<String>,
        p: &RawParameter,
    ) -> Result<Parameter, Diagnostic> {
        let name = self.define(key, true)?;
        let value = match p.value.get_ref() {
            toml::Value::Integer(i) => *i as f64,
            toml::Value::Float(f) if f.is_finite() => *f,
            _ => {
                let why = format!(
                    "parameter `{}` needs a finite number as its value",
                    name.text
                );
                return Err(self.err(spanned_range(&p.value), why));
            }
        };
        Ok(Parameter {
            name,
            value,
            unit: self.visible(&p.unit)?,
            doc: self.visible(&p.doc)?,
        })
    }
}

/// The first character of `text` a reader could not see or that changes how the text
/// around it is read: a control character other than tab and newline (a carriage return
/// only before a newline), or a Unicode bidirectional control (the "Trojan source" pattern).
fn hidden_character(text: &str) -> Option<(usize, char)> {
    let mut chars = text.char_indices().peekable();
    while let Some((at, c)) = chars.next() {
        let line_ending = c == '\r' && chars.peek().is_some_and(|&(_, n)| n == '\n');
        let hidden = (c.is_control() && c != '\t' && c != '\n' && !line_ending)
            || matches!(c, '\u{202A}'..='\u{202E}' | '\u{2066}'..='\u{2069}' | '\u{200E}' | '\u{200F}' | '\u{061C}');
        if hidden {
            return Some((at, c));
        }
    }
    None
}

fn describe(c: char) -> String {
    let kind = if c.is_control() {
        "a control character"
    } else {
        "a bidirectional text control"
    };
    format!("{kind} (U+{:04X})", c as u32)
}

fn placeholder() -> Expr {
    Expr {
        kind: ExprKind::Name(String::new()),
        span: Span::default(),
    }
}

fn spanned_range<T>(s: &Spanned<T>) -> Span {
    let r = s.span();
    Span::new(r.start, r.end)
}

fn key_span(text: &str, key: &Spanned<String>) -> Span {
    let span = spanned_range(key);
    // keys may be quoted; the span covers the whole key either way
    if text.get(span.start..span.end).is_some() {
        span
    } else {
        Span::new(span.start, span.start)
    }
}

/// Where the content of a string literal at `span` starts, if it stands verbatim in the file.
fn origin_of(text: &str, span: Span, value: &str) -> Origin {
    let raw = text.get(span.start..span.end).unwrap_or("");
    for quote in ["\"\"\"", "'''", "\"", "'"] {
        if raw.len() >= 2 * quote.len() && raw.starts_with(quote) && raw.ends_with(quote) {
            let inner = &raw[quote.len()..raw.len() - quote.len()];
            if inner == value {
                return Origin::Exact(span.start + quote.len());
            }
            // a multi-line string drops one newline right after the opening quotes
            if quote.len() == 3 && inner.strip_prefix('\n') == Some(value) {
                return Origin::Exact(span.start + quote.len() + 1);
            }
        }
    }
    Origin::Whole(span)
}

fn parse_string_expr(path: &str, text: &str, s: &Spanned<String>) -> Result<Expr, Diagnostic> {
    let span = spanned_range(s);
    if let Some((_, c)) = hidden_character(s.get_ref()) {
        return Err(Diagnostic::at(
            path,
            text,
            span,
            format!("this expression contains {}", describe(c)),
        ));
    }
    let origin = origin_of(text, span, s.get_ref());
    expr::parse_expr(s.get_ref(), origin).map_err(|e| Diagnostic::at(path, text, e.span, e.message))
}

fn parse_domain(
    path: &str,
    text: &str,
    s: &Spanned<String>,
    coord: &str,
) -> Result<Domain, Diagnostic> {
    let span = spanned_range(s);
    let origin = origin_of(text, span, s.get_ref());
    let err = |span: Span, msg: String| Diagnostic::at(path, text, span, msg);
    let cond: Condition = expr::parse_condition(s.get_ref(), origin)
        .map_err(|e| Diagnostic::at(path, text, e.span, e.message))?;
    let mut domain = Domain {
        text: s.get_ref().clone(),
        ..Domain::default()
    };
    // Find the coordinate operand; everything else must be a constant.
    let is_coord = |e: &Expr| matches!(&e.kind, ExprKind::Name(n) if n == coord);
    let is_abs = |e: &Expr| matches!(&e.kind, ExprKind::Call { name, args, .. } if name == "abs" && args.len() == 1 && is_coord(&args[0]));
    let position = cond
        .operands
        .iter()
        .position(|e| is_coord(e) || is_abs(e))
        .ok_or_else(|| {
            err(
                span,
                format!(
                    "a domain of `{coord}` must compare `{coord}` or `abs({coord})` with constants"
                ),
            )
        })?;
    let abs = is_abs(&cond.operands[position]);
    for (i, operand) in cond.operands.iter().enumerate() {
        if i == position {
            continue;
        }
        let value = constant_value(operand).map_err(|(sp, m)| err(sp, m))?;
        // operand i relates to the coordinate through the comparison between them
        let (lo, hi) = (i.min(position), i.max(position));
        if hi - lo != 1 {
            return Err(err(
                operand.span,
                "a domain compares the coordinate with its neighbours only".into(),
            ));
        }
        let less = cond.less[lo];
        let inclusive = cond.inclusive[lo];
        // `a < q` (operand left, less) or `q > a` (operand right, greater): a lower bound
        let lower = (i < position) == less;
        if abs {
            if lower || value <= 0.0 {
                return Err(err(
                    operand.span,
                    format!(
                        "`abs({coord})` needs a positive upper bound, as in `abs({coord}) < c`"
                    ),
                ));
            }
            domain.lower = Some(-value);
            domain.upper = Some(value);
            domain.lower_inclusive = inclusive;
            domain.upper_inclusive = inclusive;
        } else if lower {
            domain.lower = Some(value);
            domain.lower_inclusive = inclusive;
        } else {
            domain.upper = Some(value);
            domain.upper_inclusive = inclusive;
        }
    }
    if let (Some(lo), Some(hi)) = (domain.lower, domain.upper)
        && lo >= hi
    {
        return Err(err(span, format!("the domain of `{coord}` is empty")));
    }
    Ok(domain)
}

/// Evaluates a constant expression (numbers, `pi`, arithmetic) to f64.
fn constant_value(e: &Expr) -> Result<f64, (Span, String)> {
    let value = match &e.kind {
        ExprKind::Number(c) => c.to_f64().value(),
        ExprKind::Name(n) if n == "pi" => std::f64::consts::PI,
        ExprKind::Neg(inner) => -constant_value(inner)?,
        ExprKind::Sum(terms) => terms.iter().try_fold(0.0, |acc, (minus, t)| {
            let v = constant_value(t)?;
            Ok(if *minus { acc - v } else { acc + v })
        })?,
        ExprKind::Product(factors) => factors.iter().try_fold(1.0, |acc, (divide, f)| {
            let v = constant_value(f)?;
            Ok(if *divide { acc / v } else { acc * v })
        })?,
        ExprKind::Power(a, b) => constant_value(a)?.powf(constant_value(b)?),
        _ => {
            return Err((
                e.span,
                "a domain bound must be a constant (numbers and `pi`)".into(),
            ));
        }
    };
    if value.is_finite() {
        Ok(value)
    } else {
        Err((e.span, "a domain bound must be finite".into()))
    }
}

#[cfg(test)]
mod tests;
