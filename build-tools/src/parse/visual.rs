//! Parse stage, the `[visual]` table: what a view of the model draws.
//!
//! In: the raw `[visual]` table of a model file (or none) and the rest of the parsed file.
//! Out: a [`Visual`]: named points (position expressions of the coordinates and
//! parameters), links between them and simple bodies at them, every name checked; for a
//! file without the table, the default scene (the positions whose velocities enter T).

use super::expr::{Expr, ExprKind};
use super::{Definition, ModelFile, Name, Reader, parse_string_expr, spanned_range};
use crate::diagnostic::{Diagnostic, Span};
use crate::names;
use indexmap::IndexMap;
use serde::Deserialize;
use toml::Spanned;

/// What a view of the model draws.
#[derive(Clone, Debug, PartialEq)]
pub struct Visual {
    /// Named points, each a 3-vector of the coordinates and parameters, in file order: the
    /// columns of the generated `visual_positions`.
    pub points: Vec<VisualPoint>,
    /// Straight links between two points (a boom, a rope, a cable).
    pub links: Vec<VisualLink>,
    /// Simple bodies centred at a point.
    pub bodies: Vec<VisualBody>,
    /// The point whose path is drawn (the payload), if any.
    pub trace: Option<usize>,
    /// Whether the file has `[visual]`; without it, this is the default scene.
    pub given: bool,
}

impl Visual {
    /// The default scene with only the points `kept` marks (the origin always): the expand
    /// stage keeps the positions that are 3-vectors of q alone.
    pub fn keeping(&self, kept: &[bool]) -> Visual {
        let points = self
            .points
            .iter()
            .zip(kept)
            .enumerate()
            .filter(|&(k, (_, &keep))| k == 0 || keep)
            .map(|(_, (p, _))| p.clone())
            .collect();
        chained(points)
    }
}

/// A named point of the view.
#[derive(Clone, Debug, PartialEq)]
pub struct VisualPoint {
    /// Its name in the view.
    pub name: Name,
    /// Its position, a 3-vector.
    pub position: Expr,
}

/// What a link is, which sets how it is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinkKind {
    /// A rigid member: tower, boom, jib, girder.
    Beam,
    /// A hoist rope.
    Rope,
    /// A cable other than the hoist rope (a bifilar suspension, a stay).
    Cable,
}

/// A length of the view: a number in metres or a parameter's value.
#[derive(Clone, Debug, PartialEq)]
pub enum Size {
    /// A fixed length.
    Number(f64),
    /// The value of the parameter with this index (in `parameters` order).
    Parameter(usize),
}

/// A link drawn between two points.
#[derive(Clone, Debug, PartialEq)]
pub struct VisualLink {
    /// Its name in the model file.
    pub name: Name,
    /// The point it starts at (index into [`Visual::points`]).
    pub from: usize,
    /// The point it ends at.
    pub to: usize,
    /// What it is.
    pub kind: LinkKind,
    /// Its radius; `None` lets the view choose one from the scene's size.
    pub radius: Option<Size>,
}

/// The shape of a body.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BodyShape {
    /// `size = [radius]`.
    Sphere,
    /// `size = [x, y, z]`, edges along the model's axes.
    Box,
    /// `size = [radius, height]`, its axis vertical.
    Cylinder,
}

impl BodyShape {
    /// Its name in the model file and in the view.
    pub fn as_str(self) -> &'static str {
        match self {
            BodyShape::Sphere => "sphere",
            BodyShape::Box => "box",
            BodyShape::Cylinder => "cylinder",
        }
    }

    fn sizes(self) -> (usize, &'static str) {
        match self {
            BodyShape::Sphere => (1, "[radius]"),
            BodyShape::Box => (3, "[x, y, z]"),
            BodyShape::Cylinder => (2, "[radius, height]"),
        }
    }
}

/// A body drawn at a point.
#[derive(Clone, Debug, PartialEq)]
pub struct VisualBody {
    /// Its name in the model file.
    pub name: Name,
    /// The point it is centred at.
    pub at: usize,
    /// Its shape.
    pub shape: BodyShape,
    /// Its sizes, as many as the shape takes; `None` lets the view size it from the scene.
    pub size: Option<Vec<Size>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawVisual {
    #[serde(default)]
    points: IndexMap<Spanned<String>, Spanned<String>>,
    #[serde(default)]
    links: IndexMap<Spanned<String>, Spanned<RawLink>>,
    #[serde(default)]
    bodies: IndexMap<Spanned<String>, Spanned<RawBody>>,
    trace: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLink {
    from: Spanned<String>,
    to: Spanned<String>,
    kind: Option<Spanned<String>>,
    radius: Option<Spanned<toml::Value>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBody {
    at: Spanned<String>,
    shape: Spanned<String>,
    size: Option<Spanned<Vec<Spanned<toml::Value>>>>,
}

/// The `[visual]` table of `file`, read by `reader`.
pub(super) fn visual(
    reader: &Reader<'_>,
    raw: &Spanned<RawVisual>,
    file: &ModelFile,
) -> Result<Visual, Diagnostic> {
    let table = raw.get_ref();
    if table.points.is_empty() {
        let why = "[visual] needs at least one point in [visual.points]".to_owned();
        return Err(reader.err(spanned_range(raw), why));
    }
    let mut points: Vec<VisualPoint> = Vec::new();
    for (key, value) in &table.points {
        let name = view_name(reader, key, "point")?;
        if let Some(first) = points.iter().find(|p| p.name.text == name.text) {
            return Err(twice(reader, &name, first.name.span));
        }
        let position = parse_string_expr(reader.path, reader.text, value)?;
        points.push(VisualPoint { name, position });
    }
    let point = |s: &Spanned<String>, what: &str| {
        points
            .iter()
            .position(|p| &p.name.text == s.get_ref())
            .ok_or_else(|| {
                let known: Vec<&str> = points.iter().map(|p| p.name.text.as_str()).collect();
                let why = format!(
                    "`{}` is not a point of [visual.points]; {what} names one of: {}",
                    s.get_ref(),
                    known.join(", ")
                );
                reader.err(spanned_range(s), why)
            })
    };
    let mut links = Vec::new();
    for (key, raw_link) in &table.links {
        let name = view_name(reader, key, "link")?;
        let l = raw_link.get_ref();
        let (from, to) = (point(&l.from, "`from`")?, point(&l.to, "`to`")?);
        if from == to {
            let why = format!("link `{}` goes from a point to itself", name.text);
            return Err(reader.err(spanned_range(&l.to), why));
        }
        let kind = match &l.kind {
            None => LinkKind::Beam,
            Some(k) => match k.get_ref().as_str() {
                "beam" => LinkKind::Beam,
                "rope" => LinkKind::Rope,
                "cable" => LinkKind::Cable,
                other => {
                    let why = format!(
                        "`{other}` is not a kind of link; use \"beam\", \"rope\" or \"cable\""
                    );
                    return Err(reader.err(spanned_range(k), why));
                }
            },
        };
        let radius = match &l.radius {
            None => None,
            Some(r) => Some(size(reader, r, file, "a link's radius")?),
        };
        links.push(VisualLink {
            name,
            from,
            to,
            kind,
            radius,
        });
    }
    let mut bodies = Vec::new();
    for (key, raw_body) in &table.bodies {
        let name = view_name(reader, key, "body")?;
        let b = raw_body.get_ref();
        let at = point(&b.at, "`at`")?;
        let shape = match b.shape.get_ref().as_str() {
            "sphere" => BodyShape::Sphere,
            "box" => BodyShape::Box,
            "cylinder" => BodyShape::Cylinder,
            other => {
                let why =
                    format!("`{other}` is not a shape; use \"sphere\", \"box\" or \"cylinder\"");
                return Err(reader.err(spanned_range(&b.shape), why));
            }
        };
        let size = match &b.size {
            None => None,
            Some(sizes) => {
                let (count, form) = shape.sizes();
                if sizes.get_ref().len() != count {
                    let why = format!(
                        "a {} takes size = {form}, {count} value{}",
                        shape.as_str(),
                        if count == 1 { "" } else { "s" }
                    );
                    return Err(reader.err(spanned_range(sizes), why));
                }
                let values = sizes.get_ref().iter();
                Some(
                    values
                        .map(|s| size(reader, s, file, "a body's size"))
                        .collect::<Result<Vec<_>, _>>()?,
                )
            }
        };
        bodies.push(VisualBody {
            name,
            at,
            shape,
            size,
        });
    }
    let trace = match &table.trace {
        None => None,
        Some(t) => Some(point(t, "`trace`")?),
    };
    Ok(Visual {
        points,
        links,
        bodies,
        trace,
        given: true,
    })
}

/// The scene of a file without `[visual]`: the origin and every position whose velocity
/// enters the kinetic energy (`dt(p)` of a `[let]` definition), in file order, linked one
/// after the other, each with a sphere, the last one traced. Which of them are 3-vectors of
/// q alone only the expand stage knows; it drops the others ([`Visual::keeping`]).
pub(super) fn default_visual(file: &ModelFile) -> Visual {
    let mut moving: Vec<&Definition> = Vec::new();
    let mut differentiated = Vec::new();
    for e in file
        .definitions
        .iter()
        .map(|d| &d.expr)
        .chain([&file.kinetic])
    {
        collect_differentiated(e, &mut differentiated);
    }
    for d in &file.definitions {
        if differentiated.contains(&d.name.text.as_str()) {
            moving.push(d);
        }
    }
    let origin = Span::new(0, 0);
    let zero = |span| Expr {
        kind: ExprKind::Number(0.into()),
        span,
    };
    let mut points = vec![VisualPoint {
        name: Name {
            text: "origin".to_owned(),
            span: origin,
        },
        position: Expr {
            kind: ExprKind::List(vec![zero(origin), zero(origin), zero(origin)]),
            span: origin,
        },
    }];
    for d in moving {
        points.push(VisualPoint {
            name: d.name.clone(),
            position: Expr {
                kind: ExprKind::Name(d.name.text.clone()),
                span: d.expr.span,
            },
        });
    }
    chained(points)
}

/// The default scene of `points`: linked one after the other, a sphere at each but the
/// first, the last one traced.
fn chained(points: Vec<VisualPoint>) -> Visual {
    let links = (1..points.len())
        .map(|k| VisualLink {
            name: points[k].name.clone(),
            from: k - 1,
            to: k,
            kind: LinkKind::Beam,
            radius: None,
        })
        .collect();
    let bodies = (1..points.len())
        .map(|k| VisualBody {
            name: points[k].name.clone(),
            at: k,
            shape: BodyShape::Sphere,
            size: None,
        })
        .collect();
    let trace = (points.len() > 1).then(|| points.len() - 1);
    Visual {
        points,
        links,
        bodies,
        trace,
        given: false,
    }
}

/// The names `e` differentiates in time (`dt(name)`), anywhere inside it.
fn collect_differentiated<'e>(e: &'e Expr, out: &mut Vec<&'e str>) {
    match &e.kind {
        ExprKind::Number(_) | ExprKind::Name(_) => {}
        ExprKind::Neg(x) => collect_differentiated(x, out),
        ExprKind::Sum(terms) | ExprKind::Product(terms) => {
            for (_, t) in terms {
                collect_differentiated(t, out);
            }
        }
        ExprKind::Power(a, b) | ExprKind::Index(a, b) => {
            collect_differentiated(a, out);
            collect_differentiated(b, out);
        }
        ExprKind::Call { name, args, .. } => {
            if name == "dt"
                && let [
                    Expr {
                        kind: ExprKind::Name(x),
                        ..
                    },
                ] = args.as_slice()
            {
                out.push(x);
            }
            for a in args {
                collect_differentiated(a, out);
            }
        }
        ExprKind::List(items) => {
            for i in items {
                collect_differentiated(i, out);
            }
        }
    }
}

fn view_name(reader: &Reader<'_>, key: &Spanned<String>, what: &str) -> Result<Name, Diagnostic> {
    let span = super::key_span(reader.text, key);
    if let Some(why) = names::check_name(key.get_ref()) {
        return Err(reader.err(span, format!("a {what} of [visual]: {why}")));
    }
    Ok(Name {
        text: key.get_ref().clone(),
        span,
    })
}

fn twice(reader: &Reader<'_>, name: &Name, first: Span) -> Diagnostic {
    let first = Diagnostic::at(reader.path, reader.text, first, "");
    reader.err(
        name.span,
        format!(
            "`{}` is a point of [visual] twice (first at line {}, column {})",
            name.text, first.line, first.column
        ),
    )
}

/// A positive finite number, or the name of a parameter.
fn size(
    reader: &Reader<'_>,
    value: &Spanned<toml::Value>,
    file: &ModelFile,
    what: &str,
) -> Result<Size, Diagnostic> {
    let number = match value.get_ref() {
        toml::Value::Integer(i) => Some(*i as f64),
        toml::Value::Float(f) => Some(*f),
        toml::Value::String(name) => {
            return file
                .parameters
                .iter()
                .position(|p| &p.name.text == name)
                .map(Size::Parameter)
                .ok_or_else(|| {
                    let why = format!(
                        "`{name}` is not a parameter; {what} is a number in metres or a parameter's name"
                    );
                    reader.err(spanned_range(value), why)
                });
        }
        _ => None,
    };
    match number {
        Some(x) if x.is_finite() && x > 0.0 => Ok(Size::Number(x)),
        _ => {
            let why = format!("{what} must be a positive number in metres or a parameter's name");
            Err(reader.err(spanned_range(value), why))
        }
    }
}
