//! Generated model files: expressions with known values placed into a small valid model, the reference they must evaluate to, an interpreter of the emitted code, the generators of hostile expressions and hostile text.

use super::*;

// ---------------------------------------------------------------- expressions with values

/// An expression of the model language that the generators build, with its value.
/// Long and deep structures are built as text around a short value (see `Alias`), so
/// neither building nor evaluating them recurses deeply here.
#[derive(Clone, Debug)]
pub(crate) enum E {
    /// The coordinate `x`.
    X,
    /// The coordinate `y`.
    Y,
    /// The parameter `m`.
    M,
    /// The parameter `k`.
    K,
    /// A constant: its text and its value (which may be infinite, zero or NaN when the
    /// exact value has no f64).
    Const(String, f64),
    /// `a + b - c ...` (`true` = subtracted).
    Sum(Vec<(bool, E)>),
    /// `a * b * ...`
    Product(Vec<E>),
    /// `-a`
    Neg(Box<E>),
    /// `a^k`
    Pow(Box<E>, i64),
    /// `a^(p/q)`
    Root(Box<E>, i64, i64),
    /// `sin(a)`
    Sin(Box<E>),
    /// `cos(a)`
    Cos(Box<E>),
    /// Text whose value is that of the expression.
    Alias(String, Box<E>),
}

impl E {
    pub(crate) fn num(n: i64) -> E {
        E::Const(n.to_string(), n as f64)
    }

    pub(crate) fn is_atom(&self) -> bool {
        matches!(self, E::X | E::Y | E::M | E::K)
            || matches!(self, E::Const(t, _) if t.bytes().all(|b| b.is_ascii_digit()))
    }

    /// The text, fully parenthesised where it is compound.
    pub(crate) fn text(&self) -> String {
        let wrap = |e: &E| {
            if e.is_atom() {
                e.text()
            } else {
                format!("({})", e.text())
            }
        };
        match self {
            E::X => "x".into(),
            E::Y => "y".into(),
            E::M => "m".into(),
            E::K => "k".into(),
            E::Const(t, _) | E::Alias(t, _) => t.clone(),
            E::Sum(terms) => {
                let mut out = String::new();
                for (i, (minus, t)) in terms.iter().enumerate() {
                    match (i, minus) {
                        (0, false) => {}
                        (0, true) => out.push('-'),
                        (_, false) => out.push_str(" + "),
                        (_, true) => out.push_str(" - "),
                    }
                    out.push_str(&wrap(t));
                }
                out
            }
            E::Product(factors) => factors.iter().map(wrap).collect::<Vec<_>>().join("*"),
            E::Neg(a) => format!("-{}", wrap(a)),
            E::Pow(a, k) => format!(
                "{}^{}",
                wrap(a),
                if *k < 0 {
                    format!("({k})")
                } else {
                    k.to_string()
                }
            ),
            E::Root(a, p, q) => format!("{}^({p}/{q})", wrap(a)),
            E::Sin(a) => format!("sin({})", a.text()),
            E::Cos(a) => format!("cos({})", a.text()),
        }
    }

    /// The value at (x, y), with m and k at their defaults, and its derivative along the
    /// dual parts of x and y.
    pub(crate) fn eval(&self, x: Dual64, y: Dual64) -> Dual64 {
        match self {
            E::X => x,
            E::Y => y,
            E::M => Dual64::from(M_VALUE),
            E::K => Dual64::from(K_VALUE),
            E::Const(_, v) => Dual64::from(*v),
            E::Sum(terms) => terms.iter().fold(Dual64::from(0.0), |acc, (minus, t)| {
                let v = t.eval(x, y);
                if *minus { acc - v } else { acc + v }
            }),
            E::Product(factors) => factors
                .iter()
                .fold(Dual64::from(1.0), |acc, f| acc * f.eval(x, y)),
            E::Neg(a) => -a.eval(x, y),
            E::Pow(a, k) => {
                let base = a.eval(x, y);
                match i32::try_from(*k) {
                    Ok(k) => base.powi(k),
                    Err(_) => base.powf(*k as f64),
                }
            }
            E::Root(a, p, q) => a.eval(x, y).powf(*p as f64 / *q as f64),
            E::Sin(a) => a.eval(x, y).sin(),
            E::Cos(a) => a.eval(x, y).cos(),
            E::Alias(_, a) => a.eval(x, y),
        }
    }

    /// A bound on the degree in x and y, to place the evaluation point where high
    /// powers stay finite.
    pub(crate) fn degree(&self) -> f64 {
        match self {
            E::X | E::Y => 1.0,
            E::M | E::K | E::Const(..) | E::Sin(_) | E::Cos(_) => 0.0,
            E::Sum(terms) => terms.iter().fold(0.0, |d, (_, t)| t.degree().max(d)),
            E::Product(factors) => factors.iter().map(E::degree).sum(),
            E::Neg(a) | E::Alias(_, a) => a.degree(),
            E::Pow(a, k) => a.degree() * k.unsigned_abs() as f64,
            E::Root(a, p, q) => a.degree() * (*p as f64 / *q as f64).abs(),
        }
    }
}

/// Default of the skeleton's parameter `m`.
pub(crate) const M_VALUE: f64 = 2.0;
/// Default of the skeleton's parameter `k`.
pub(crate) const K_VALUE: f64 = 3.0;

/// A piece of model text to insert, with its value when known.
#[derive(Clone, Debug)]
pub(crate) struct Piece {
    pub(crate) text: String,
    pub(crate) value: Option<E>,
    /// Has velocities in it: goes into T only.
    pub(crate) velocities: bool,
}

impl Piece {
    pub(crate) fn known(e: E) -> Piece {
        Piece {
            text: e.text(),
            value: Some(e),
            velocities: false,
        }
    }

    pub(crate) fn raw(text: impl Into<String>) -> Piece {
        Piece {
            text: text.into(),
            value: None,
            velocities: false,
        }
    }

    pub(crate) fn kinetic(text: impl Into<String>) -> Piece {
        Piece {
            text: text.into(),
            value: None,
            velocities: true,
        }
    }
}

// ---------------------------------------------------------------- the skeleton model

/// Where a piece goes in the skeleton.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Place {
    /// `V = ... + (piece)`
    PotentialTerm,
    /// `V = (...)*(piece)`
    PotentialFactor,
    /// `T = ... + (piece)*dot(x)^2`
    KineticCoefficient,
    /// `[let] uN = "piece"`, used in V
    LetInPotential,
    /// `[let] uN = "piece"`, used in T's coefficient
    LetInKinetic,
    /// `[let] uN = "piece"`, never used
    UnusedLet,
    /// `[derived] dN = "piece"`, used in V
    Derived,
    /// The bound of y's domain.
    Domain,
    /// `T = ... + piece` (pieces with velocities)
    KineticTerm,
    /// `T = piece`
    WholeKinetic,
}

/// Text slots of the skeleton.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Slot {
    Title,
    Source,
    CoordinateDoc,
    CoordinateUnit,
    ParameterDoc,
    ParameterUnit,
}

/// The small valid model every generated model file starts from; its energies are
/// T = m/2 (ẋ² + ẏ²), V = k/2 (x² + y²).
#[derive(Clone, Debug, Default)]
pub(crate) struct Skeleton {
    pub(crate) texts: BTreeMap<String, String>,
    pub(crate) lets: Vec<(String, String)>,
    pub(crate) derived: Vec<(String, String)>,
    pub(crate) domain: Option<String>,
    pub(crate) potential_terms: Vec<String>,
    pub(crate) potential_factors: Vec<String>,
    pub(crate) kinetic_terms: Vec<String>,
    pub(crate) kinetic_coefficients: Vec<String>,
    pub(crate) whole_kinetic: Option<String>,
    /// V − V₀ and the coefficient of ẋ² added to T, when every inserted piece is known.
    pub(crate) potential: Option<(Vec<E>, Vec<E>)>,
    pub(crate) kinetic: Option<Vec<E>>,
}

impl Skeleton {
    pub(crate) fn new() -> Self {
        Skeleton {
            potential: Some((Vec::new(), Vec::new())),
            kinetic: Some(Vec::new()),
            ..Skeleton::default()
        }
    }

    pub(crate) fn insert(&mut self, piece: &Piece, place: Place) {
        let text = piece.text.clone();
        let name = format!("u{}", self.lets.len() + 1);
        let known = piece.value.clone();
        match place {
            Place::PotentialTerm | Place::LetInPotential => {
                if let Place::LetInPotential = place {
                    self.lets.push((name.clone(), text));
                    self.potential_terms.push(name);
                } else {
                    self.potential_terms.push(text);
                }
                match (&mut self.potential, known) {
                    (Some((terms, _)), Some(e)) => terms.push(e),
                    _ => self.potential = None,
                }
            }
            Place::PotentialFactor => {
                self.potential_factors.push(text);
                match (&mut self.potential, known) {
                    (Some((_, factors)), Some(e)) => factors.push(e),
                    _ => self.potential = None,
                }
            }
            Place::KineticCoefficient | Place::LetInKinetic => {
                if let Place::LetInKinetic = place {
                    self.lets.push((name.clone(), text));
                    self.kinetic_coefficients.push(name);
                } else {
                    self.kinetic_coefficients.push(text);
                }
                match (&mut self.kinetic, known) {
                    (Some(terms), Some(e)) => terms.push(e),
                    _ => self.kinetic = None,
                }
            }
            Place::UnusedLet => self.lets.push((name, text)),
            Place::Derived => {
                let name = format!("d{}", self.derived.len() + 1);
                self.derived.push((name.clone(), text));
                self.potential_terms.push(format!("{name}*x^2"));
                self.potential = None;
            }
            Place::Domain => {
                self.domain = Some(text);
            }
            Place::KineticTerm => {
                self.kinetic_terms.push(text);
                self.kinetic = None;
            }
            Place::WholeKinetic => {
                self.whole_kinetic = Some(text);
                self.kinetic = None;
            }
        }
    }

    /// Text of a slot, as TOML: a basic string with the given content as is (the
    /// content is already TOML, escapes and all).
    pub(crate) fn slot(&self, slot: Slot, default: &str) -> String {
        self.texts
            .get(&format!("{slot:?}"))
            .cloned()
            .unwrap_or_else(|| format!("\"{default}\""))
    }

    pub(crate) fn toml(&self) -> String {
        let mut out = String::new();
        out.push_str("[model]\nname = \"Fuzzed\"\n");
        out.push_str(&format!(
            "title = {}\n",
            self.slot(Slot::Title, "Fuzzed model")
        ));
        out.push_str(&format!(
            "source = {}\n\n",
            self.slot(Slot::Source, "generated")
        ));
        out.push_str("[coordinates]\n");
        out.push_str(&format!(
            "x = {{ unit = {}, actuated = true, doc = {} }}\n",
            self.slot(Slot::CoordinateUnit, "m"),
            self.slot(Slot::CoordinateDoc, "first coordinate")
        ));
        let domain = self.domain.as_deref().unwrap_or("pi");
        out.push_str(&format!(
            "y = {{ unit = \"rad\", domain = \"abs(y) < {domain}\", doc = \"second coordinate\" }}\n\n"
        ));
        out.push_str("[parameters]\n");
        out.push_str(&format!(
            "m = {{ value = {M_VALUE}, unit = {}, doc = {} }}\n",
            self.slot(Slot::ParameterUnit, "kg"),
            self.slot(Slot::ParameterDoc, "mass")
        ));
        out.push_str(&format!(
            "k = {{ value = {K_VALUE}, unit = \"N/m\", doc = \"stiffness\" }}\n\n"
        ));
        if !self.derived.is_empty() {
            out.push_str("[derived]\n");
            for (name, text) in &self.derived {
                out.push_str(&format!("{name} = \"{text}\"\n"));
            }
            out.push('\n');
        }
        out.push_str("[let]\nv = \"[x, y, 1]\"\nA = \"[[x, 2, 3], [4, y, 6], [7, 8, 9]]\"\n");
        for (name, text) in &self.lets {
            out.push_str(&format!("{name} = \"{text}\"\n"));
        }
        out.push_str("\n[energy]\n");
        let kinetic = match &self.whole_kinetic {
            Some(t) => t.clone(),
            None => {
                let mut t = "m/2*(dot(x)^2 + dot(y)^2)".to_owned();
                for c in &self.kinetic_coefficients {
                    t.push_str(&format!(" + ({c})*dot(x)^2"));
                }
                for term in &self.kinetic_terms {
                    t.push_str(&format!(" + ({term})"));
                }
                t
            }
        };
        out.push_str(&format!("T = \"{kinetic}\"\n"));
        let mut potential = "k/2*(x^2 + y^2)".to_owned();
        for term in &self.potential_terms {
            potential.push_str(&format!(" + ({term})"));
        }
        for factor in &self.potential_factors {
            potential = format!("({potential})*({factor})");
        }
        out.push_str(&format!("V = \"{potential}\"\n"));
        out
    }

    /// What the emitted energies must evaluate to, when every piece in them is known.
    pub(crate) fn reference(&self) -> Option<Reference> {
        let (terms, factors) = self.potential.clone()?;
        let coefficients = self.kinetic.clone()?;
        let mut v = vec![E::Product(vec![
            E::Const("k/2".into(), K_VALUE / 2.0),
            E::Sum(vec![
                (false, E::Pow(Box::new(E::X), 2)),
                (false, E::Pow(Box::new(E::Y), 2)),
            ]),
        ])];
        v.extend(terms);
        let mut potential = E::Sum(v.into_iter().map(|e| (false, e)).collect());
        for f in factors {
            potential = E::Product(vec![potential, f]);
        }
        let coefficient = E::Sum(coefficients.into_iter().map(|e| (false, e)).collect());
        // where the highest power stays finite, inside y's domain
        let degree = potential.degree().max(coefficient.degree()).max(1.0);
        let at = 1.0 + 0.5 / degree;
        Some(Reference {
            potential,
            coefficient,
            q: [at, at],
            qd: [0.7, -0.4],
            degree,
        })
    }
}

pub(crate) fn case(label: impl Into<String>, skeleton: &Skeleton) -> Case {
    Case {
        label: label.into(),
        text: skeleton.toml(),
        reference: skeleton.reference(),
    }
}

// ---------------------------------------------------------------- the reference values

/// V(q) and the coefficient c(q) of ẋ² added to T = m/2 (ẋ² + ẏ²), at one state.
#[derive(Clone, Debug)]
pub(crate) struct Reference {
    pub(crate) potential: E,
    pub(crate) coefficient: E,
    pub(crate) q: [f64; 2],
    pub(crate) qd: [f64; 2],
    /// The highest total degree of the energies.
    pub(crate) degree: f64,
}

impl Reference {
    /// The emitted V, G, T and M[0][0] equal the reference at the state (within 1e-6,
    /// relative, as rounding in powers of thousands grows; and eight times more per eight
    /// degrees past the eighth, since the generator expands every polynomial and an
    /// expanded high power near 1, like a squaring chain's, loses digits to cancellation
    /// that the nested form the reference evaluates does not), unless the reference itself
    /// is not finite there.
    pub(crate) fn matches(&self, file: &syn::File) -> Result<(), String> {
        let [x, y] = self.q;
        let along_x = self.potential.eval(Dual64::new(x, 1.0), Dual64::from(y));
        let along_y = self.potential.eval(Dual64::from(x), Dual64::new(y, 1.0));
        let c = self.coefficient.eval(Dual64::from(x), Dual64::from(y)).re;
        let v = along_x.re;
        let g = [along_x.eps, along_y.eps];
        let t = M_VALUE / 2.0 * (self.qd[0].powi(2) + self.qd[1].powi(2)) + c * self.qd[0].powi(2);
        let m00 = M_VALUE + 2.0 * c;
        if ![v, g[0], g[1], t, m00].iter().all(|r| r.is_finite()) {
            return Ok(());
        }
        let run = |function: &str| interpret::call(file, function, &self.q, &self.qd);
        let tol = 1e-6 * (self.degree / 8.0).max(1.0);
        let at = format!("at q = {:?}, q̇ = {:?}", self.q, self.qd);
        close(
            &format!("V {at}"),
            &run("potential_energy")?.scalar()?,
            &v,
            tol,
            Scale::Largest,
        )?;
        let emitted_g = run("gravity_vector")?;
        let g_emitted = [emitted_g.entry(0, 0), emitted_g.entry(1, 0)];
        close(&format!("G {at}"), &g_emitted, &g, tol, Scale::Largest)?;
        close(
            &format!("T {at}"),
            &run("kinetic_energy")?.scalar()?,
            &t,
            tol,
            Scale::Largest,
        )?;
        let emitted_m = run("mass_matrix")?;
        close(
            &format!("M[0][0] {at}"),
            &emitted_m.entry(0, 0),
            &m00,
            tol,
            Scale::Largest,
        )
    }
}

/// Runs one function of a generated file on f64 values: just enough of Rust for what
/// the emitter writes (lets, arithmetic, `lit`, `sin`/`cos`/`sqrt`/`powi`/`powf`,
/// indexing and `zeros()` results filled entry by entry).
pub(crate) mod interpret {
    use super::{K_VALUE, M_VALUE};
    use std::collections::{BTreeMap, HashMap};
    use syn::{BinOp, Expr, ImplItem, Item, Lit, Member, Pat, Stmt, UnOp};

    /// A scalar, or a vector or matrix by (row, column) (entries not written are 0).
    #[derive(Clone, Debug)]
    pub enum Value {
        Scalar(f64),
        Entries(BTreeMap<(usize, usize), f64>),
        Tuple(Vec<f64>),
        /// `Params { values, a: .., .. }`, the fields after `values`.
        Fields(HashMap<String, f64>),
    }

    impl Value {
        pub fn scalar(&self) -> Result<f64, String> {
            match self {
                Value::Scalar(v) => Ok(*v),
                _ => Err("a matrix or tuple where a number belongs".into()),
            }
        }

        pub fn entry(&self, r: usize, c: usize) -> f64 {
            match self {
                Value::Scalar(v) => *v,
                Value::Entries(e) => e.get(&(r, c)).copied().unwrap_or(0.0),
                Value::Tuple(t) => t.get(r).copied().unwrap_or(f64::NAN),
                Value::Fields(_) => f64::NAN,
            }
        }
    }

    struct Frame<'a> {
        q: &'a [f64],
        qd: &'a [f64],
        locals: HashMap<String, Value>,
        /// The fields `Params::new` computes, by name.
        hoisted: HashMap<String, f64>,
    }

    /// `function` of the generated impl at (q, q̇), the skeleton's parameters at their
    /// defaults, with what `Params::new` computes from them.
    pub fn call(file: &syn::File, function: &str, q: &[f64], qd: &[f64]) -> Result<Value, String> {
        let find = |name: &str| {
            file.items
                .iter()
                .filter_map(|item| match item {
                    Item::Impl(i) => Some(i),
                    _ => None,
                })
                .flat_map(|i| &i.items)
                .find_map(|item| match item {
                    ImplItem::Fn(f) if f.sig.ident == name => Some(&f.block),
                    _ => None,
                })
                .ok_or_else(|| format!("the source has no `fn {name}`"))
        };
        let mut parameters = Frame {
            q,
            qd,
            locals: HashMap::new(),
            hoisted: HashMap::new(),
        };
        let hoisted = match run(&mut parameters, find("new")?)? {
            Value::Fields(fields) => fields,
            _ => return Err("`Params::new` does not end in `Params { .. }`".into()),
        };
        let mut frame = Frame {
            q,
            qd,
            locals: HashMap::new(),
            hoisted,
        };
        run(&mut frame, find(function)?)
    }

    /// The statements of `body`, then its tail expression.
    fn run(frame: &mut Frame, body: &syn::Block) -> Result<Value, String> {
        for stmt in &body.stmts {
            match stmt {
                Stmt::Local(local) => {
                    let init = local
                        .init
                        .as_ref()
                        .ok_or_else(|| unsupported("let without a value", local))?;
                    let value = frame.eval(&init.expr)?;
                    match (&local.pat, value) {
                        (Pat::Ident(p), value) => {
                            frame.locals.insert(p.ident.to_string(), value);
                        }
                        // `let (s, c) = a.sin_cos();`
                        (Pat::Tuple(t), Value::Tuple(values)) if t.elems.len() == values.len() => {
                            for (pat, v) in t.elems.iter().zip(values) {
                                let Pat::Ident(p) = pat else {
                                    return Err(unsupported("pattern", pat));
                                };
                                frame.locals.insert(p.ident.to_string(), Value::Scalar(v));
                            }
                        }
                        (other, _) => return Err(unsupported("pattern", other)),
                    }
                }
                Stmt::Expr(Expr::Assign(assign), Some(_)) => {
                    let Expr::Index(target) = &*assign.left else {
                        return Err(unsupported("assignment", &*assign.left));
                    };
                    let name = path_name(&target.expr)?;
                    let at = position(&target.index)?;
                    let value = frame.eval(&assign.right)?.scalar()?;
                    match frame.locals.get_mut(&name) {
                        Some(Value::Entries(e)) => {
                            e.insert(at, value);
                        }
                        _ => return Err(format!("`{name}[..] =` on something not a matrix")),
                    }
                }
                Stmt::Expr(tail, None) => return frame.eval(tail),
                other => return Err(unsupported("statement", other)),
            }
        }
        Err("a function without a result".into())
    }

    fn unsupported(what: &str, node: &dyn quote::ToTokens) -> String {
        format!(
            "the interpreter does not know the {what} `{}`",
            node.to_token_stream()
        )
    }

    fn path_name(e: &Expr) -> Result<String, String> {
        match e {
            Expr::Path(p) if p.path.segments.len() == 1 => Ok(p.path.segments[0].ident.to_string()),
            other => Err(unsupported("name", other)),
        }
    }

    fn integer(e: &Expr) -> Result<usize, String> {
        match e {
            Expr::Lit(l) => match &l.lit {
                Lit::Int(i) => i.base10_parse().map_err(|e| e.to_string()),
                other => Err(unsupported("index", other)),
            },
            other => Err(unsupported("index", other)),
        }
    }

    /// `[i]` or `[(r, c)]`.
    fn position(e: &Expr) -> Result<(usize, usize), String> {
        match e {
            Expr::Tuple(t) if t.elems.len() == 2 => {
                Ok((integer(&t.elems[0])?, integer(&t.elems[1])?))
            }
            Expr::Paren(p) => position(&p.expr),
            other => Ok((integer(other)?, 0)),
        }
    }

    impl Frame<'_> {
        fn eval(&self, e: &Expr) -> Result<Value, String> {
            use Value::Scalar;
            Ok(match e {
                Expr::Lit(l) => Scalar(match &l.lit {
                    Lit::Float(f) => f.base10_parse().map_err(|e| e.to_string())?,
                    Lit::Int(i) => i.base10_parse::<f64>().map_err(|e| e.to_string())?,
                    other => return Err(unsupported("literal", other)),
                }),
                Expr::Path(_) => {
                    let name = path_name(e)?;
                    self.locals
                        .get(&name)
                        .cloned()
                        .ok_or_else(|| format!("`{name}` is not bound"))?
                }
                Expr::Field(f) => {
                    let base = path_name(&f.base)?;
                    let Member::Named(field) = &f.member else {
                        return Err(unsupported("field", e));
                    };
                    match (base.as_str(), field.to_string().as_str()) {
                        ("params" | "values", "m") => Scalar(M_VALUE),
                        ("params" | "values", "k") => Scalar(K_VALUE),
                        ("params", name) => match self.hoisted.get(name) {
                            Some(&v) => Scalar(v),
                            None => return Err(unsupported("field", e)),
                        },
                        _ => return Err(unsupported("field", e)),
                    }
                }
                Expr::Index(i) => {
                    let at = position(&i.index)?;
                    match path_name(&i.expr)?.as_str() {
                        "q" => Scalar(self.q[at.0]),
                        "qd" => Scalar(self.qd[at.0]),
                        name => match self.locals.get(name) {
                            Some(v @ Value::Entries(_)) => Scalar(v.entry(at.0, at.1)),
                            _ => return Err(unsupported("indexing", e)),
                        },
                    }
                }
                Expr::Paren(p) => self.eval(&p.expr)?,
                Expr::Group(g) => self.eval(&g.expr)?,
                Expr::Unary(u) => match u.op {
                    UnOp::Neg(_) => Scalar(-self.eval(&u.expr)?.scalar()?),
                    _ => return Err(unsupported("operator", e)),
                },
                Expr::Binary(b) => {
                    let (l, r) = (
                        self.eval(&b.left)?.scalar()?,
                        self.eval(&b.right)?.scalar()?,
                    );
                    Scalar(match b.op {
                        BinOp::Add(_) => l + r,
                        BinOp::Sub(_) => l - r,
                        BinOp::Mul(_) => l * r,
                        BinOp::Div(_) => l / r,
                        _ => return Err(unsupported("operator", e)),
                    })
                }
                Expr::MethodCall(m) => {
                    let x = self.eval(&m.receiver)?.scalar()?;
                    let arg = |k: usize| -> Result<f64, String> {
                        let a = m.args.iter().nth(k).ok_or("a missing argument")?;
                        self.eval(a)?.scalar()
                    };
                    // the generated code calls the SIMD-capable names, `simd_sin` for `sin`
                    let method = m.method.to_string();
                    let method = method.strip_prefix("simd_").unwrap_or(&method);
                    if method == "sin_cos" {
                        let (sin, cos) = x.sin_cos();
                        return Ok(Value::Tuple(vec![sin, cos]));
                    }
                    Scalar(match method {
                        "sin" => x.sin(),
                        "cos" => x.cos(),
                        "sqrt" => x.sqrt(),
                        "abs" => x.abs(),
                        "recip" => x.recip(),
                        "powi" | "powf" => x.powf(arg(0)?),
                        _ => return Err(unsupported("method", e)),
                    })
                }
                Expr::Call(c) => {
                    let Expr::Path(f) = &*c.func else {
                        return Err(unsupported("call", e));
                    };
                    let last = f.path.segments.last().map(|s| s.ident.to_string());
                    match last.as_deref() {
                        Some("lit") if c.args.len() == 1 => self.eval(&c.args[0])?,
                        Some("zeros") if c.args.is_empty() => Value::Entries(BTreeMap::new()),
                        _ => return Err(unsupported("call", e)),
                    }
                }
                Expr::Struct(s) => {
                    let mut fields = HashMap::new();
                    for f in &s.fields {
                        let Member::Named(name) = &f.member else {
                            return Err(unsupported("field", e));
                        };
                        if name != "values" {
                            fields.insert(name.to_string(), self.eval(&f.expr)?.scalar()?);
                        }
                    }
                    Value::Fields(fields)
                }
                other => return Err(unsupported("expression", other)),
            })
        }
    }
}

/// The reference check is not vacuous: on a small model whose energies are known it
/// passes, and with a wrong V or T coefficient it fails.
#[test]
pub(crate) fn the_reference_check_sees_wrong_values() {
    let cube = E::Pow(Box::new(E::Sum(vec![(false, E::X), (false, E::Y)])), 3);
    // non-negative, so that M stays positive definite
    let coefficient = E::Product(vec![E::M, E::Pow(Box::new(E::Sin(Box::new(E::X))), 2)]);
    let mut s = Skeleton::new();
    s.insert(&Piece::known(cube), Place::PotentialTerm);
    s.insert(&Piece::known(coefficient), Place::KineticCoefficient);
    let known = case("known energies", &s);
    check(&known).unwrap();
    let source = generate_model("models/fuzzed.toml", &known.text)
        .unwrap_or_else(|d| panic!("{d}"))
        .source;
    let file = syn::parse_file(&source).unwrap();
    let right = known.reference.clone().unwrap();
    let square = E::Pow(Box::new(E::Sum(vec![(false, E::X), (false, E::Y)])), 2);
    let wrong_potential = Reference {
        potential: E::Sum(vec![(false, right.potential.clone()), (true, square)]),
        ..right.clone()
    };
    assert!(wrong_potential.matches(&file).is_err());
    let wrong_kinetic = Reference {
        coefficient: E::Cos(Box::new(E::X)),
        ..right
    };
    assert!(wrong_kinetic.matches(&file).is_err());
}

// ---------------------------------------------------------------- generators

/// Mantissas that reach the ends of f64: 1, 9, f64::MAX, f64::MIN_POSITIVE and the
/// smallest subnormal, as digits (their exponents are added separately).
pub(crate) const MANTISSAS: &[(&str, i64)] = &[
    ("1", 0),
    ("2", 0),
    ("9", 0),
    ("17976931348623157", -16),
    ("22250738585072014", -16),
    ("49406564584124654", -16),
];

/// A number literal `digits e exponent` whose exponent reaches the lexer's limit.
pub(crate) fn literal() -> impl Strategy<Value = (String, f64, i64)> {
    let exponent = prop_oneof![
        3 => 150i64..=300,
        3 => -300i64..=-150,
        1 => -20i64..=20,
    ];
    (proptest::sample::select(MANTISSAS), exponent).prop_map(|((digits, shift), e)| {
        let mantissa: f64 = format!("{digits}e{shift}").parse().unwrap();
        // digits·10^e = mantissa·10^(e − shift)
        (format!("{digits}e{e}"), mantissa, e - shift)
    })
}

/// Products, quotients and powers of huge and tiny literals, possibly times x or y to
/// a power so that the constant grows or shrinks further under differentiation.
pub(crate) fn huge_constant() -> impl Strategy<Value = Piece> {
    (
        proptest::collection::vec((literal(), any::<bool>()), 1..=4),
        prop_oneof![Just(1i64), 2i64..=8, Just(-1i64), Just(-2i64)],
        proptest::option::of((prop_oneof![Just(E::X), Just(E::Y)], 1i64..=4)),
    )
        .prop_map(|(factors, power, variable)| {
            // the value as mantissa · 10^exponent, so that 1e300*1e300*1e-300 is finite
            let (mut mantissa, mut exponent) = (1.0f64, 0i64);
            let mut text = String::new();
            for (i, ((literal, m, e), divide)) in factors.iter().enumerate() {
                if i > 0 {
                    text.push(if *divide { '/' } else { '*' });
                }
                text.push_str(literal);
                if *divide && i > 0 {
                    mantissa /= m;
                    exponent -= e;
                } else {
                    mantissa *= m;
                    exponent += e;
                }
            }
            if power != 1 {
                text = format!(
                    "({text})^{}",
                    if power < 0 {
                        format!("({power})")
                    } else {
                        power.to_string()
                    }
                );
                mantissa = mantissa.powi(power as i32);
                exponent *= power;
            }
            // mantissa in [1, 10) and f64's parser for the rounding at the ends of the range
            while mantissa.abs() >= 10.0 {
                mantissa /= 10.0;
                exponent += 1;
            }
            while mantissa != 0.0 && mantissa.abs() < 1.0 {
                mantissa *= 10.0;
                exponent -= 1;
            }
            let value: f64 = format!("{mantissa}e{exponent}").parse().unwrap();
            let constant = E::Const(text, value);
            let e = match variable {
                Some((v, k)) => E::Product(vec![constant, E::Pow(Box::new(v), k)]),
                None => constant,
            };
            Piece::known(e)
        })
}

/// Powers of powers of `base`, `((b^64)^64)^...`, possibly to a rational power at the end.
pub(crate) fn tower(base: impl Strategy<Value = E>) -> impl Strategy<Value = E> {
    let exponent = proptest::sample::select(vec![2i64, 3, 7, 16, 63, 64, -1, -2, -64]);
    (
        base,
        proptest::collection::vec(exponent, 1..=7),
        proptest::option::of((1i64..=64, 2i64..=64)),
    )
        .prop_map(|(base, exponents, root)| {
            let mut e = base;
            for k in exponents {
                e = E::Pow(Box::new(e), k);
            }
            if let Some((p, q)) = root {
                e = E::Root(Box::new(e), p, q);
            }
            e
        })
}

/// Towers of powers of monomials (`((((x^64)^64)^64)^64)^64`), alone, times m, or times
/// a second tower, whose exponents overflow an i32 on the way: in a power, a product, or
/// a derivative. The monomials are of x and y only, which the reference check puts near
/// 1, so that the values stay in f64's range where the exponents do not.
pub(crate) fn power_tower() -> impl Strategy<Value = Piece> {
    let monomial = || {
        prop_oneof![
            Just(E::X),
            Just(E::Product(vec![E::X, E::Y])),
            Just(E::Product(vec![E::X, E::Pow(Box::new(E::Y), -1)])),
            Just(E::Product(vec![E::Pow(Box::new(E::X), 2), E::Y])),
        ]
    };
    (
        tower(monomial()),
        proptest::option::of(tower(monomial())),
        any::<bool>(),
    )
        .prop_map(|(a, b, scaled)| {
            let mut factors = vec![a];
            factors.extend(b);
            if scaled {
                factors.push(E::M);
            }
            Piece::known(E::Product(factors))
        })
}

/// Towers of powers of sums, whose expansion grows exponentially: `((x + y)/2)^64^...`,
/// `(x + 1)^...`, and of `sin(x)`, whose even powers are polynomials in `cos(x)`.
pub(crate) fn sum_tower() -> impl Strategy<Value = Piece> {
    let sum = prop_oneof![
        Just(E::Product(vec![
            E::Const("1/2".into(), 0.5),
            E::Sum(vec![(false, E::X), (false, E::Y)])
        ])),
        Just(E::Sum(vec![(false, E::X), (false, E::num(1))])),
        Just(E::Sin(Box::new(E::X))),
    ];
    tower(sum).prop_map(Piece::known)
}

/// `sqrt(sqrt(...(x)))`: roots of roots.
pub(crate) fn root_tower() -> impl Strategy<Value = Piece> {
    (1usize..=12).prop_map(|n| {
        let text = format!("{}x{}", "sqrt(".repeat(n), ")".repeat(n));
        let value = E::Root(Box::new(E::X), 1, 1i64 << n);
        Piece {
            text,
            value: Some(value),
            velocities: false,
        }
    })
}

/// Counts of terms: a few, or thousands.
pub(crate) fn count() -> impl Strategy<Value = usize> {
    prop_oneof![1usize..=20, 1000usize..=6000]
}

/// `x + x + ... + x`, `x*x*...*x`, `1 - x - x - ...`, `x - x + x ...` and `x*-x*-x...`
/// over thousands of terms.
pub(crate) fn long_flat() -> impl Strategy<Value = Piece> {
    let term = prop_oneof![
        Just(E::X),
        Just(E::num(1)),
        Just(E::Product(vec![E::M, E::X])),
        Just(E::Sum(vec![(false, E::X), (false, E::num(1))])),
        Just(E::Pow(Box::new(E::Y), 2)),
        Just(E::Alias("v[0]".into(), Box::new(E::X))),
        Just(E::Alias("A[1][1]".into(), Box::new(E::Y))),
    ];
    (0usize..5, count(), term).prop_map(|(kind, n, t)| {
        let one = t.text();
        let one = if t.is_atom() || matches!(t, E::Alias(..)) {
            one
        } else {
            format!("({one})")
        };
        let (text, value) = match kind {
            0 => (
                vec![one.as_str(); n].join(" + "),
                E::Product(vec![E::num(n as i64), t]),
            ),
            1 => (
                vec![one.as_str(); n].join("*"),
                E::Pow(Box::new(t), n as i64),
            ),
            2 => (
                format!("1 - {}", vec![one.as_str(); n].join(" - ")),
                E::Sum(vec![
                    (false, E::num(1)),
                    (true, E::Product(vec![E::num(n as i64), t])),
                ]),
            ),
            3 => {
                let mut s = one.clone();
                for i in 1..n {
                    s.push_str(if i % 2 == 1 { " - " } else { " + " });
                    s.push_str(&one);
                }
                let value = if n % 2 == 1 { t } else { E::num(0) };
                (s, value)
            }
            _ => {
                let text = vec![one.as_str(); n].join("*-");
                let sign = if (n - 1) % 2 == 1 { -1 } else { 1 };
                (
                    text,
                    E::Product(vec![E::num(sign), E::Pow(Box::new(t), n as i64)]),
                )
            }
        };
        Piece {
            text,
            value: Some(value),
            velocities: false,
        }
    })
}

/// Long postfix index chains (`v[0][0]...`, `A[1][1][1]...`), literal matrices indexed
/// inside literal matrices, and odd indices.
pub(crate) fn index_chain() -> impl Strategy<Value = Piece> {
    let postfix = (
        prop_oneof![
            Just("v"),
            Just("A"),
            Just("[x, y, 1]"),
            Just("[[x, 2, 3], [4, y, 6], [7, 8, 9]]")
        ],
        count(),
        0usize..3,
    )
        .prop_map(|(base, n, i)| {
            let text = format!("{base}{}", format!("[{i}]").repeat(n));
            let vector = base == "v" || base.starts_with("[x");
            let value = match (vector, n, i) {
                (true, 1, 0) => Some(E::X),
                (true, 1, 1) => Some(E::Y),
                (true, 1, _) => Some(E::num(1)),
                (false, 2, 0) => Some(E::X),
                (false, 2, 1) => Some(E::Y),
                (false, 2, _) => Some(E::num(9)),
                _ => None,
            };
            Piece {
                text,
                value,
                velocities: false,
            }
        });
    // [[e, 2, 3], [4, 5, 6], [7, 8, 9]][0][0] with e itself such an expression
    let nested = (1usize..=80).prop_map(|depth| {
        let mut text = "x".to_owned();
        for _ in 0..depth {
            text = format!("[[{text}, 2, 3], [4, 5, 6], [7, 8, 9]][0][0]");
        }
        Piece {
            text,
            value: Some(E::X),
            velocities: false,
        }
    });
    let odd = proptest::sample::select(vec![
        "v[3]",
        "v[-1]",
        "v[0.5]",
        "v[x]",
        "v[1e300]",
        "v[2-1]",
        "v[1/1]",
        "v[-0]",
        "A[3][0]",
        "A[0][1e-300]",
        "A[0]",
        "[[[x]]]",
        "[[[x, y, 1]]][0][0][0]",
        "v[0]()",
        "v[]",
        "v[0,1]",
        "[x, y][0]",
        "[][0]",
    ])
    .prop_map(Piece::raw);
    prop_oneof![postfix, nested, odd]
}

/// Thousands of unary minuses or pluses, bare, spaced or parenthesised.
pub(crate) fn unary_chain() -> impl Strategy<Value = Piece> {
    (0usize..4, count()).prop_map(|(kind, n)| {
        let sign = if n % 2 == 1 {
            E::Neg(Box::new(E::X))
        } else {
            E::X
        };
        let (text, value) = match kind {
            0 => (format!("{}x", "-".repeat(n)), sign),
            1 => (format!("{}x", "- ".repeat(n)), sign),
            2 => (format!("{}x{}", "-(".repeat(n), ")".repeat(n)), sign),
            _ => (format!("{}x", "+".repeat(n)), E::X),
        };
        Piece {
            text,
            value: Some(value),
            velocities: false,
        }
    })
}

/// A squaring chain of `let`s, `a1 = (x+1)^2`, `a2 = (a1+1)^2`, ...: unused, or used
/// when short.
pub(crate) fn squaring_chain() -> impl Strategy<Value = (Vec<(String, String)>, Option<E>, bool)> {
    let step = proptest::sample::select(vec!["(P+1)^2", "P*P + x", "P^2 - P", "(P + x)^2"]);
    (proptest::collection::vec(step, 1..=30), any::<bool>()).prop_map(|(steps, used)| {
        let mut lets = Vec::new();
        let used = used && steps.len() <= 6;
        // a value only for a chain short enough to use: `P*P` doubles the tree
        let mut value = used.then_some(E::X);
        for (i, step) in steps.iter().enumerate() {
            let previous = if i == 0 {
                "x".to_owned()
            } else {
                format!("a{i}")
            };
            lets.push((format!("a{}", i + 1), step.replace('P', &previous)));
            value = value.map(|p| {
                let text = step.replace('P', &previous);
                let p2 = Box::new(p.clone());
                let e = match *step {
                    "(P+1)^2" => E::Pow(Box::new(E::Sum(vec![(false, p), (false, E::num(1))])), 2),
                    "P*P + x" => E::Sum(vec![(false, E::Product(vec![p, *p2])), (false, E::X)]),
                    "P^2 - P" => E::Sum(vec![(false, E::Pow(p2, 2)), (true, p)]),
                    _ => E::Pow(Box::new(E::Sum(vec![(false, p), (false, E::X)])), 2),
                };
                E::Alias(text, Box::new(e))
            });
        }
        let last = format!("a{}", steps.len());
        let value = value.map(|v| E::Alias(last, Box::new(v)));
        (lets, value, used)
    })
}

/// `Rx(x)*Ry(y)*Rz(x)*...` applied to a point, in T.
pub(crate) fn rotation_chain() -> impl Strategy<Value = (String, String)> {
    let factor = (
        proptest::sample::select(vec!["Rx", "Ry", "Rz"]),
        proptest::sample::select(vec!["x", "y", "x + y", "2*x", "x*y"]),
    );
    proptest::collection::vec(factor, 1..=16).prop_map(|factors| {
        let product = factors
            .iter()
            .map(|(r, a)| format!("{r}({a})"))
            .collect::<Vec<_>>()
            .join("*");
        (
            format!("{product}*[1, 0, 0]"),
            "m/2*norm2(dt(rot))".to_owned(),
        )
    })
}

/// `(x + y + m + 1 + ...)^p` as a coefficient of ẋ² in T (small enough to derive in
/// well under a second; [`listed_inputs`] has one that is not).
pub(crate) fn power_of_sum() -> impl Strategy<Value = Piece> {
    let summand = prop_oneof![
        Just(E::X),
        Just(E::Y),
        Just(E::M),
        Just(E::K),
        Just(E::num(1)),
        Just(E::Sin(Box::new(E::X))),
        Just(E::Sin(Box::new(E::Y))),
        Just(E::Cos(Box::new(E::Y))),
    ];
    (proptest::collection::vec(summand, 2..=5), 1i64..=32).prop_map(|(terms, p)| {
        Piece::known(E::Pow(
            Box::new(E::Sum(terms.into_iter().map(|t| (false, t)).collect())),
            p,
        ))
    })
}

/// Energies the derivation has to refuse or survive: velocities in denominators, zero
/// T, roots of negatives, divisions by zero, odd integrals.
pub(crate) fn odd_energy() -> impl Strategy<Value = Piece> {
    let kinetic = proptest::sample::select(vec![
        "m*dot(x)^4/dot(y)^2",
        "0",
        "0*dot(x)^2",
        "dot(x)^2/dot(y)",
        "dot(x)*dot(y)^-1",
        "m/dot(x)^-2",
        "sqrt(dot(x)^4)",
        "dot(x)^2*dot(y)^2/dot(y)^2",
        "(dot(x) + dot(y))^2/(dot(x) - dot(y))",
        "dot(x)^(1/2)*dot(x)^(3/2)",
        "dot(x)^2 - dot(x)^2",
        "-m*dot(x)^2",
        "m*dot(x)^2*sin(dot(y))",
        "1/(x - x)*dot(x)^2",
        "dot(x)^2/0",
        "m*dot(x)^2 + 1",
        "m*dot(x)",
        "dt(x)^2",
        "dt(dt(x))^2",
        "norm2(dt(v))",
        "norm2(dt(A*v))",
        "inner(dt(v), dt(v))^2",
        "integrate(norm2(dt(s*v)), s, 0, 1)",
        "integrate(dot(x)^2/s, s, 0, 1)",
    ])
    .prop_map(Piece::kinetic);
    let potential = proptest::sample::select(vec![
        "sqrt(-1)*x",
        "sqrt(-x^2 - 1)",
        "(-1)^(1/2)*x",
        "(-8)^(1/3)*x",
        "0^-1",
        "x/0",
        "1/(x - x)",
        "(x - x)^-1",
        "sqrt(0)*x",
        "0^0",
        "(x^2)^(1/2)",
        "sqrt(x^2)",
        "sqrt(k - k)",
        "1/sqrt(x - x)",
        "(x - x)^(1/2)",
        "0*x",
        "x^0",
        "x^-0",
        "1/(1/x)",
        "x^(1/3)^3",
        "(x^(1/3))^3",
        "x^(2/4)",
        "integrate(s^2, s, 0, x)",
        "integrate(1/s, s, 0, 1)",
        "integrate(s, s, x, x)",
        "integrate(s^64, s, 0, 1e300)",
        "integrate(s^64, s, 0, 1e200)",
        "integrate(integrate(s^64, s, 0, x)^64, s, 0, 1)",
        "dt(x)",
        "pi^64*x",
        "sin(1e300)*x",
        "cos(1e300*x)",
        "sin(x)^64*cos(x)^64",
    ])
    .prop_map(Piece::raw);
    prop_oneof![kinetic, potential]
}

/// Where a piece without velocities may go.
pub(crate) fn place() -> impl Strategy<Value = Place> {
    prop_oneof![
        4 => Just(Place::PotentialTerm),
        1 => Just(Place::PotentialFactor),
        2 => Just(Place::KineticCoefficient),
        2 => Just(Place::LetInPotential),
        1 => Just(Place::LetInKinetic),
        2 => Just(Place::UnusedLet),
        1 => Just(Place::Derived),
        1 => Just(Place::Domain),
    ]
}

pub(crate) fn kinetic_place() -> impl Strategy<Value = Place> {
    prop_oneof![
        Just(Place::KineticTerm),
        Just(Place::WholeKinetic),
        Just(Place::UnusedLet)
    ]
}

/// The skeleton with one to three pieces at random places.
pub(crate) fn model_with(
    piece: impl Strategy<Value = Piece>,
    what: &'static str,
) -> impl Strategy<Value = Case> {
    proptest::collection::vec((piece, place(), kinetic_place()), 1..=3).prop_map(move |pieces| {
        let mut s = Skeleton::new();
        let mut label = what.to_owned();
        for (piece, place, kinetic_place) in &pieces {
            let place = if piece.velocities {
                *kinetic_place
            } else {
                *place
            };
            s.insert(piece, place);
            label.push_str(&format!(" {place:?}"));
        }
        case(label, &s)
    })
}

// ---------------------------------------------------------------- hostile text

/// Characters rustc, TOML or the emitter treat specially.
pub(crate) const DANGEROUS: &[char] = &[
    '\r',
    '\n',
    '\t',
    '\u{0}',
    '\u{7}',
    '\u{8}',
    '\u{b}',
    '\u{c}',
    '\u{1b}',
    '\u{7f}',
    '\u{85}',
    '\u{2028}',
    '\u{2029}',
    '\u{feff}',
    '\u{200b}',
    '\u{61c}',
    '\u{200e}',
    '\u{200f}',
    '\u{202a}',
    '\u{202b}',
    '\u{202c}',
    '\u{202d}',
    '\u{202e}',
    '\u{2066}',
    '\u{2067}',
    '\u{2068}',
    '\u{2069}',
    '"',
    '\\',
    '\'',
    '{',
    '}',
    '#',
    '`',
    '$',
    '\u{10ffff}',
];

/// Sequences that mean something in Rust source or doc comments.
pub(crate) const FRAGMENTS: &[&str] = &[
    "*/", "/*", "//", "#[", "\"#", "r#\"", "}}", "{}", "\")", "```", "<script>",
];

/// How one dangerous character is written in the TOML string.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Spelling {
    /// As is (TOML rejects raw control characters, which is one more path).
    Raw,
    /// `\uXXXX`
    Escape,
    /// `\r`, `\n`, `\t`, `\"`, `\\` where TOML has them, else `\uXXXX`.
    Short,
}

pub(crate) fn spell(c: char, how: Spelling) -> String {
    match how {
        Spelling::Raw => c.to_string(),
        Spelling::Escape => {
            if (c as u32) > 0xffff {
                format!("\\U{:08X}", c as u32)
            } else {
                format!("\\u{:04X}", c as u32)
            }
        }
        Spelling::Short => match c {
            '\r' => "\\r".into(),
            '\n' => "\\n".into(),
            '\t' => "\\t".into(),
            '"' => "\\\"".into(),
            '\\' => "\\\\".into(),
            '\u{8}' => "\\b".into(),
            '\u{c}' => "\\f".into(),
            _ => spell(c, Spelling::Escape),
        },
    }
}

/// The TOML text of a string value: plain words with dangerous characters and
/// fragments mixed in, as a basic string (usually) or a literal string.
pub(crate) fn hostile_string() -> impl Strategy<Value = String> {
    let spelling = prop_oneof![1 => Just(Spelling::Raw), 2 => Just(Spelling::Escape), 2 => Just(Spelling::Short)];
    let part = prop_oneof![
        3 => "[a-zA-Z0-9 .,;:()/^*=+-]{1,8}",
        3 => (proptest::sample::select(DANGEROUS), spelling).prop_map(|(c, s)| spell(c, s)),
        1 => proptest::sample::select(FRAGMENTS).prop_map(str::to_owned),
    ];
    (proptest::collection::vec(part, 1..=12), 0usize..8).prop_map(|(parts, form)| {
        let body: String = parts.concat();
        match form {
            // a literal string has no escapes: only raw characters and no `'`
            0 => format!("'{}'", body.replace(['\'', '\\', '\n'], "_")),
            1 => format!("\"\"\"{body}\"\"\""),
            _ => format!("\"{body}\""),
        }
    })
}

pub(crate) fn slot() -> impl Strategy<Value = Slot> {
    proptest::sample::select(vec![
        Slot::Title,
        Slot::Source,
        Slot::CoordinateDoc,
        Slot::CoordinateUnit,
        Slot::ParameterDoc,
        Slot::ParameterUnit,
    ])
}

/// The skeleton with hostile text in one to three of its text slots, and now and then
/// a bare carriage return for a line end.
pub(crate) fn hostile_text_model() -> impl Strategy<Value = Case> {
    (
        proptest::collection::vec((slot(), hostile_string()), 1..=3),
        proptest::option::of((any::<usize>(), prop_oneof![Just("\r"), Just("\r\n")])),
    )
        .prop_map(|(texts, line_end)| {
            let mut s = Skeleton::new();
            for (slot, text) in &texts {
                s.texts.insert(format!("{slot:?}"), text.clone());
            }
            let mut text = s.toml();
            if let Some((at, end)) = line_end {
                let breaks: Vec<usize> = text.match_indices('\n').map(|(i, _)| i).collect();
                let i = breaks[at % breaks.len()];
                text.replace_range(i..=i, end);
            }
            let slots: Vec<Slot> = texts.iter().map(|(s, _)| *s).collect();
            Case {
                label: format!("hostile text in {slots:?}"),
                text,
                reference: s.reference(),
            }
        })
}

/// A squaring chain of lets, with now and then a chain of rotations in T and a power
/// of a sum as a coefficient in T.
pub(crate) fn let_chain_model() -> impl Strategy<Value = Case> {
    (
        squaring_chain(),
        proptest::option::weighted(0.3, rotation_chain()),
        proptest::option::of(prop_oneof![power_of_sum(), sum_tower()]),
    )
        .prop_map(|((lets, value, used), rotations, power)| {
            let mut s = Skeleton::new();
            let used_note = if used { ", used" } else { "" };
            let mut label = format!("{} squaring lets{used_note}", lets.len());
            let last = lets.last().map(|(n, _)| n.clone()).unwrap_or_default();
            s.lets.extend(lets);
            if used {
                // the chain's lets are in place: V uses the last one
                let piece = Piece {
                    text: last,
                    value,
                    velocities: false,
                };
                s.insert(&piece, Place::PotentialTerm);
            }
            if let Some((rotated, kinetic)) = rotations {
                label.push_str(", rotations in T");
                s.lets.push(("rot".into(), rotated));
                s.insert(&Piece::kinetic(kinetic), Place::KineticTerm);
            }
            if let Some(power) = power {
                label.push_str(", power of a sum in T");
                s.insert(&power, Place::KineticCoefficient);
            }
            case(label, &s)
        })
}

/// Generated models of every kind, then mutated like the model files.
pub(crate) fn mutated_generated_model() -> impl Strategy<Value = Case> {
    let piece = prop_oneof![
        huge_constant(),
        power_tower(),
        sum_tower(),
        long_flat(),
        index_chain(),
        unary_chain(),
        odd_energy(),
    ];
    (
        model_with(piece, "mixed"),
        proptest::collection::vec(mutation(), 0..4),
    )
        .prop_map(|(case, mutations)| Case {
            label: format!("{} after {mutations:?}", case.label),
            text: apply(&case.text, &mutations),
            // a mutation may change the value
            reference: case.reference.filter(|_| mutations.is_empty()),
        })
}
