//! Expand stage: parsed model → scalar energies T(q, q̇) and V(q) as polynomials.
//!
//! In: a [`ModelFile`]. Out: an [`Expanded`] model: the algebra with one symbol per
//! coordinate, velocity and parameter, and T and V in normal form, with T checked to be
//! a quadratic form in the velocities and V checked to have none. Vectors, matrices,
//! rotations and time derivatives are resolved here and do not reach later stages.

use crate::diagnostic::{Diagnostic, Span};
use crate::parse::ModelFile;
use crate::parse::expr::{BinOp, Expr, ExprKind};
use crate::symbolic::{Algebra, AlgebraError, AtomId, Coef, Poly, SymId, SymKind};
use num_traits::{One, ToPrimitive};
use std::collections::HashMap;

/// The model with its energies as polynomials.
pub struct Expanded {
    /// Symbols, atoms and caches.
    pub algebra: Algebra,
    /// Coordinate symbols, in order.
    pub coordinates: Vec<SymId>,
    /// Velocity symbols, in coordinate order.
    pub velocities: Vec<SymId>,
    /// Velocity atoms, in coordinate order.
    pub velocity_atoms: Vec<AtomId>,
    /// Parameter symbols, in order: the base parameters, then the derived ones.
    pub parameters: Vec<SymId>,
    /// The value of each derived parameter in terms of the base (and earlier derived) ones.
    pub derived_values: Vec<Poly>,
    /// Kinetic energy, a quadratic form in the velocities.
    pub kinetic: Poly,
    /// Potential energy, free of velocities.
    pub potential: Poly,
}

/// A value in the model language.
#[derive(Clone, Debug)]
enum Value {
    Scalar(Poly),
    Vector(Box<[Poly; 3]>),
    Matrix(Box<[[Poly; 3]; 3]>),
}

impl Value {
    fn shape(&self) -> &'static str {
        match self {
            Value::Scalar(_) => "a scalar",
            Value::Vector(_) => "a 3-vector",
            Value::Matrix(_) => "a 3×3 matrix",
        }
    }
}

#[derive(Clone, Copy)]
enum Binding {
    Coordinate(usize),
    /// Base and derived parameters, numbered base first.
    Parameter(usize),
    Definition(usize),
    /// An integration variable, bound inside its `integrate(...)`.
    Local(usize),
}

struct Expander<'a> {
    file: &'a ModelFile,
    alg: Algebra,
    coordinates: Vec<(SymId, Poly)>,
    velocities: Vec<(SymId, Poly)>,
    parameters: Vec<(SymId, Poly)>,
    pi: Poly,
    names: HashMap<String, Binding>,
    definitions: Vec<(Value, bool)>,
    locals: Vec<(SymId, Poly)>,
}

type Res<T> = Result<T, Diagnostic>;

/// Expands `file` into polynomial energies.
pub fn expand(file: &ModelFile) -> Res<Expanded> {
    let mut alg = Algebra::new();
    let mut names = HashMap::new();
    let coordinates: Vec<_> = file
        .coordinates
        .iter()
        .enumerate()
        .map(|(i, c)| {
            names.insert(c.name.text.clone(), Binding::Coordinate(i));
            alg.symbol(&c.name.text, SymKind::Coordinate(i))
        })
        .collect();
    let velocities: Vec<_> = file
        .coordinates
        .iter()
        .enumerate()
        .map(|(i, c)| alg.symbol(&format!("{}_dot", c.name.text), SymKind::Velocity(i)))
        .collect();
    let parameters: Vec<_> = file
        .parameters
        .iter()
        .map(|p| &p.name)
        .chain(file.derived.iter().map(|d| &d.name))
        .enumerate()
        .map(|(i, name)| alg.symbol(&name.text, SymKind::Parameter(i)))
        .collect();
    for (i, p) in file.parameters.iter().enumerate() {
        names.insert(p.name.text.clone(), Binding::Parameter(i));
    }
    let (_, pi) = alg.symbol("pi", SymKind::Pi);
    let mut ex = Expander {
        file,
        alg,
        coordinates,
        velocities,
        parameters,
        pi,
        names,
        definitions: Vec::new(),
        locals: Vec::new(),
    };
    let mut derived_values = Vec::new();
    for (k, d) in file.derived.iter().enumerate() {
        let value = ex.eval_scalar(&d.expr, "a derived parameter")?;
        let coordinates: Vec<SymId> = ex
            .coordinates
            .iter()
            .chain(&ex.velocities)
            .map(|c| c.0)
            .collect();
        if ex.alg.depends_on(&value, &|s| coordinates.contains(&s)) {
            return Err(ex.err(d.expr.span, "a derived parameter may use parameters and constants only, not coordinates or velocities"));
        }
        derived_values.push(value);
        let index = file.parameters.len() + k;
        ex.names
            .insert(d.name.text.clone(), Binding::Parameter(index));
    }
    for (i, d) in file.definitions.iter().enumerate() {
        let value = ex.eval(&d.expr)?;
        let moving = ex.has_velocity(&value);
        ex.definitions.push((value, moving));
        ex.names.insert(d.name.text.clone(), Binding::Definition(i));
    }
    let kinetic = ex.eval_scalar(&file.kinetic, "T")?;
    ex.check_quadratic(&kinetic, file.kinetic.span)?;
    let potential = ex.eval_potential(&file.potential)?;
    let velocity_atoms = ex
        .velocities
        .iter()
        .map(|(_, p)| p.terms()[0].0.factors()[0].0)
        .collect();
    Ok(Expanded {
        algebra: ex.alg,
        coordinates: ex.coordinates.iter().map(|c| c.0).collect(),
        velocities: ex.velocities.iter().map(|c| c.0).collect(),
        velocity_atoms,
        parameters: ex.parameters.iter().map(|c| c.0).collect(),
        derived_values,
        kinetic,
        potential,
    })
}

impl Expander<'_> {
    fn err(&self, span: Span, msg: impl Into<String>) -> Diagnostic {
        self.file.error(span, msg)
    }

    fn alg_err(&self, span: Span, e: AlgebraError) -> Diagnostic {
        self.err(span, e.to_string())
    }

    fn poly_has_velocity(&self, p: &Poly) -> bool {
        let vel: Vec<SymId> = self.velocities.iter().map(|v| v.0).collect();
        self.alg.depends_on(p, &|s| vel.contains(&s))
    }

    fn has_velocity(&self, v: &Value) -> bool {
        match v {
            Value::Scalar(p) => self.poly_has_velocity(p),
            Value::Vector(v) => v.iter().any(|p| self.poly_has_velocity(p)),
            Value::Matrix(m) => m.iter().flatten().any(|p| self.poly_has_velocity(p)),
        }
    }

    fn eval_scalar(&mut self, e: &Expr, what: &str) -> Res<Poly> {
        match self.eval(e)? {
            Value::Scalar(p) => Ok(p),
            other => Err(self.err(
                e.span,
                format!("{what} must be a scalar, found {}", other.shape()),
            )),
        }
    }

    fn eval_potential(&mut self, e: &Expr) -> Res<Poly> {
        if let Some(span) = self.first_velocity_use(e) {
            return Err(self.err(
                span,
                "V must not depend on velocities: the potential energy is a function of q only",
            ));
        }
        self.eval_scalar(e, "V")
    }

    /// The span of the first `dot(...)` or velocity-dependent definition used in `e`.
    fn first_velocity_use(&self, e: &Expr) -> Option<Span> {
        match &e.kind {
            ExprKind::Number(_) => None,
            ExprKind::Name(n) => match self.names.get(n.as_str()) {
                Some(Binding::Definition(i)) if self.definitions[*i].1 => Some(e.span),
                _ => None,
            },
            ExprKind::Neg(a) => self.first_velocity_use(a),
            ExprKind::Binary(_, a, b) | ExprKind::Index(a, b) => self
                .first_velocity_use(a)
                .or_else(|| self.first_velocity_use(b)),
            ExprKind::Call { name, args, .. } => {
                if name == "dot" {
                    Some(e.span)
                } else {
                    args.iter().find_map(|a| self.first_velocity_use(a))
                }
            }
            ExprKind::List(items) => items.iter().find_map(|a| self.first_velocity_use(a)),
        }
    }

    fn check_quadratic(&self, t: &Poly, span: Span) -> Res<()> {
        let vel: Vec<SymId> = self.velocities.iter().map(|v| v.0).collect();
        if self
            .alg
            .has_nonpolynomial_dependence(t, &|s| vel.contains(&s))
        {
            return Err(self.err(
                span,
                "T is not quadratic in the velocities: a velocity appears inside sin, cos, sqrt or a division",
            ));
        }
        let vel_atoms: Vec<AtomId> = self
            .velocities
            .iter()
            .map(|v| v.1.terms()[0].0.factors()[0].0)
            .collect();
        for (m, c) in t.terms() {
            let degree: i32 = m
                .factors()
                .iter()
                .filter(|(a, _)| vel_atoms.contains(a))
                .map(|&(_, e)| e)
                .sum();
            if degree != 2 {
                let term = self
                    .alg
                    .display(&Poly::from_terms([(m.clone(), c.clone())]));
                return Err(self.err(
                    span,
                    format!(
                        "T is not quadratic in the velocities: the term `{term}` has degree {degree} in the velocities (every term of T needs degree 2)"
                    ),
                ));
            }
        }
        Ok(())
    }

    fn eval(&mut self, e: &Expr) -> Res<Value> {
        match &e.kind {
            ExprKind::Number(c) => Ok(Value::Scalar(Poly::constant(c.clone()))),
            ExprKind::Name(n) => self.lookup(n, e.span),
            ExprKind::Neg(a) => {
                let v = self.eval(a)?;
                Ok(map_value(v, |p| p.scale(&-Coef::one())))
            }
            ExprKind::Binary(op, a, b) => self.binary(*op, a, b, e.span),
            ExprKind::Call {
                name,
                name_span,
                args,
            } => self.call(name, *name_span, args, e.span),
            ExprKind::List(items) => self.list(items, e.span),
            ExprKind::Index(base, index) => {
                let v = self.eval(base)?;
                let i = self.index(index)?;
                match v {
                    Value::Vector(v) => Ok(Value::Scalar(v[i].clone())),
                    Value::Matrix(m) => Ok(Value::Vector(Box::new(m[i].clone()))),
                    Value::Scalar(_) => {
                        Err(self.err(base.span, "only vectors and matrices can be indexed"))
                    }
                }
            }
        }
    }

    fn index(&mut self, e: &Expr) -> Res<usize> {
        let p = self.eval_scalar(e, "an index")?;
        p.as_constant()
            .filter(|c| c.is_integer())
            .and_then(|c| c.to_integer().to_usize())
            .filter(|&i| i < 3)
            .ok_or_else(|| self.err(e.span, "an index must be the constant 0, 1 or 2"))
    }

    fn lookup(&mut self, n: &str, span: Span) -> Res<Value> {
        if n == "pi" {
            return Ok(Value::Scalar(self.pi.clone()));
        }
        match self.names.get(n) {
            Some(Binding::Coordinate(i)) => Ok(Value::Scalar(self.coordinates[*i].1.clone())),
            Some(Binding::Parameter(i)) => Ok(Value::Scalar(self.parameters[*i].1.clone())),
            Some(Binding::Definition(i)) => Ok(self.definitions[*i].0.clone()),
            Some(Binding::Local(i)) => Ok(Value::Scalar(self.locals[*i].1.clone())),
            None => {
                if crate::parse::names::BUILTINS.contains(&n) {
                    return Err(
                        self.err(span, format!("`{n}` is a function: call it as `{n}(...)`"))
                    );
                }
                let later = self
                    .file
                    .definitions
                    .iter()
                    .chain(&self.file.derived)
                    .any(|d| d.name.text == n);
                let hint = if later {
                    " (it is defined later in [let]; definitions may only use earlier ones)"
                        .to_owned()
                } else {
                    self.suggestion(n)
                };
                Err(self.err(span, format!("unknown name `{n}`{hint}")))
            }
        }
    }

    fn suggestion(&self, n: &str) -> String {
        let mut best: Option<(usize, &str)> = None;
        // a different case is the likeliest slip (`M` for `m`), so it ranks first
        for k in self.names.keys().map(String::as_str) {
            let d = if k.eq_ignore_ascii_case(n) {
                0
            } else {
                edit_distance(n, k)
            };
            if d <= 2 && best.is_none_or(|(bd, bk)| (d, k) < (bd, bk)) {
                best = Some((d, k));
            }
        }
        best.map(|(_, k)| format!("; did you mean `{k}`?"))
            .unwrap_or_default()
    }

    fn list(&mut self, items: &[Expr], span: Span) -> Res<Value> {
        if items.len() != 3 {
            return Err(self.err(
                span,
                format!(
                    "vectors and matrices are 3-dimensional: found {} entries",
                    items.len()
                ),
            ));
        }
        let values: Vec<Value> = items.iter().map(|i| self.eval(i)).collect::<Res<_>>()?;
        if values.iter().all(|v| matches!(v, Value::Scalar(_))) {
            let s: Vec<Poly> = values
                .into_iter()
                .map(|v| scalar(v).expect("checked"))
                .collect();
            return Ok(Value::Vector(Box::new([
                s[0].clone(),
                s[1].clone(),
                s[2].clone(),
            ])));
        }
        if values.iter().all(|v| matches!(v, Value::Vector(_))) {
            let rows: Vec<[Poly; 3]> = values
                .into_iter()
                .map(|v| match v {
                    Value::Vector(r) => *r,
                    _ => unreachable!("checked above"),
                })
                .collect();
            return Ok(Value::Matrix(Box::new([
                rows[0].clone(),
                rows[1].clone(),
                rows[2].clone(),
            ])));
        }
        Err(self.err(
            span,
            "a list holds three scalars (a vector) or three vectors (the rows of a matrix)",
        ))
    }

    fn binary(&mut self, op: BinOp, a: &Expr, b: &Expr, span: Span) -> Res<Value> {
        let va = self.eval(a)?;
        if op == BinOp::Pow {
            let base = match va {
                Value::Scalar(p) => p,
                other => {
                    return Err(self.err(
                        a.span,
                        format!(
                            "only scalars can be raised to a power, found {}",
                            other.shape()
                        ),
                    ));
                }
            };
            let exponent = self.eval_scalar(b, "an exponent")?;
            let k = exponent
                .as_constant()
                .ok_or_else(|| self.err(b.span, "an exponent must be a constant number"))?;
            return self
                .alg
                .powr(&base, &k)
                .map(Value::Scalar)
                .map_err(|e| self.alg_err(span, e));
        }
        let vb = self.eval(b)?;
        let shapes = format!("{} and {}", va.shape(), vb.shape());
        let r = match op {
            BinOp::Add | BinOp::Sub => {
                let sign = if op == BinOp::Add {
                    Coef::one()
                } else {
                    -Coef::one()
                };
                match (va, vb) {
                    (Value::Scalar(x), Value::Scalar(y)) => Value::Scalar(x.add(&y.scale(&sign))),
                    (Value::Vector(x), Value::Vector(y)) => {
                        Value::Vector(Box::new(std::array::from_fn(|i| {
                            x[i].add(&y[i].scale(&sign))
                        })))
                    }
                    (Value::Matrix(x), Value::Matrix(y)) => {
                        Value::Matrix(Box::new(std::array::from_fn(|i| {
                            std::array::from_fn(|j| x[i][j].add(&y[i][j].scale(&sign)))
                        })))
                    }
                    _ => {
                        let verb = if op == BinOp::Add { "add" } else { "subtract" };
                        return Err(self.err(span, format!("cannot {verb} {shapes}")));
                    }
                }
            }
            BinOp::Mul => self.multiply(va, vb).map_err(|e| match e {
                Some(e) => self.alg_err(span, e),
                None => self.err(span, format!("cannot multiply {shapes}")),
            })?,
            BinOp::Div => {
                let d = match vb {
                    Value::Scalar(d) => d,
                    _ => return Err(self.err(b.span, format!("cannot divide by {}", vb.shape()))),
                };
                if d.is_zero() {
                    return Err(self.err(b.span, "division by zero"));
                }
                let inv = self.alg.recip(&d).map_err(|e| self.alg_err(b.span, e))?;
                self.multiply(va, Value::Scalar(inv))
                    .map_err(|e| self.alg_err(span, e.unwrap_or(AlgebraError::DivisionByZero)))?
            }
            BinOp::Pow => unreachable!("handled above"),
        };
        Ok(r)
    }

    /// Products of every allowed pair of shapes; `Err(None)` for a shape mismatch.
    fn multiply(&mut self, a: Value, b: Value) -> Result<Value, Option<AlgebraError>> {
        let alg = &mut self.alg;
        Ok(match (a, b) {
            (Value::Scalar(x), Value::Scalar(y)) => Value::Scalar(alg.mul(&x, &y)?),
            (Value::Scalar(s), Value::Vector(v)) | (Value::Vector(v), Value::Scalar(s)) => {
                Value::Vector(Box::new(try_array(|i| alg.mul(&s, &v[i]))?))
            }
            (Value::Scalar(s), Value::Matrix(m)) | (Value::Matrix(m), Value::Scalar(s)) => {
                Value::Matrix(Box::new(try_array(|i| {
                    try_array(|j| alg.mul(&s, &m[i][j]))
                })?))
            }
            (Value::Matrix(m), Value::Vector(v)) => Value::Vector(Box::new(try_array(|i| {
                let mut acc = Poly::zero();
                for k in 0..3 {
                    acc = acc.add(&alg.mul(&m[i][k], &v[k])?);
                }
                Ok::<_, AlgebraError>(acc)
            })?)),
            (Value::Matrix(x), Value::Matrix(y)) => Value::Matrix(Box::new(try_array(|i| {
                try_array(|j| {
                    let mut acc = Poly::zero();
                    for k in 0..3 {
                        acc = acc.add(&alg.mul(&x[i][k], &y[k][j])?);
                    }
                    Ok::<_, AlgebraError>(acc)
                })
            })?)),
            _ => return Err(None),
        })
    }

    fn call(&mut self, name: &str, name_span: Span, args: &[Expr], span: Span) -> Res<Value> {
        let arity = match name {
            "sin" | "cos" | "sqrt" | "dot" | "dt" | "norm2" | "transpose" | "Rx" | "Ry" | "Rz"
            | "abs" => 1,
            "inner" => 2,
            "integrate" => 4,
            _ => {
                let known = self.names.contains_key(name) || name == "pi";
                let msg = if known {
                    format!("`{name}` is not a function")
                } else {
                    format!(
                        "unknown function `{name}`{}",
                        self.function_suggestion(name)
                    )
                };
                return Err(self.err(name_span, msg));
            }
        };
        if args.len() != arity {
            let plural = if arity == 1 { "" } else { "s" };
            return Err(self.err(
                span,
                format!(
                    "`{name}` takes {arity} argument{plural}, found {}",
                    args.len()
                ),
            ));
        }
        match name {
            "dot" => {
                let i = match &args[0].kind {
                    ExprKind::Name(n) => match self.names.get(n.as_str()) {
                        Some(Binding::Coordinate(i)) => Some(*i),
                        _ => None,
                    },
                    _ => None,
                };
                let i = i.ok_or_else(|| {
                    self.err(args[0].span, "`dot` takes a coordinate name; use `dt(...)` for the time derivative of an expression")
                })?;
                Ok(Value::Scalar(self.velocities[i].1.clone()))
            }
            "dt" => {
                let v = self.eval(&args[0])?;
                if self.has_velocity(&v) {
                    return Err(self.err(args[0].span, "`dt` of an expression with velocities would need accelerations; T and V cannot use them"));
                }
                self.time_derivative(v).map_err(|e| self.alg_err(span, e))
            }
            "abs" => Err(self.err(name_span, "`abs` is only allowed in coordinate domains")),
            "integrate" => self.integrate(args, span),
            "sin" | "cos" | "sqrt" => {
                let u = self.eval_scalar(&args[0], &format!("the argument of `{name}`"))?;
                Ok(Value::Scalar(match name {
                    "sin" => self.alg.sin(&u),
                    "cos" => self.alg.cos(&u),
                    _ => self.alg.sqrt(&u).map_err(|e| self.alg_err(span, e))?,
                }))
            }
            "Rx" | "Ry" | "Rz" => {
                let a = self.eval_scalar(&args[0], "a rotation angle")?;
                let (s, c) = (self.alg.sin(&a), self.alg.cos(&a));
                let (o, z) = (Poly::int(1), Poly::zero());
                let ns = s.scale(&-Coef::one());
                let m = match name {
                    "Rx" => [
                        [o, z.clone(), z.clone()],
                        [z.clone(), c.clone(), ns],
                        [z, s, c],
                    ],
                    "Ry" => [
                        [c.clone(), z.clone(), s],
                        [z.clone(), o, z.clone()],
                        [ns, z, c],
                    ],
                    _ => [
                        [c.clone(), ns, z.clone()],
                        [s, c, z.clone()],
                        [z.clone(), z, o],
                    ],
                };
                Ok(Value::Matrix(Box::new(m)))
            }
            "transpose" => match self.eval(&args[0])? {
                Value::Matrix(m) => Ok(Value::Matrix(Box::new(std::array::from_fn(|i| {
                    std::array::from_fn(|j| m[j][i].clone())
                })))),
                other => Err(self.err(
                    args[0].span,
                    format!("`transpose` takes a matrix, found {}", other.shape()),
                )),
            },
            "norm2" => {
                let v = self.eval_vector(&args[0], "norm2")?;
                self.inner(&v, &v)
                    .map(Value::Scalar)
                    .map_err(|e| self.alg_err(span, e))
            }
            "inner" => {
                let a = self.eval_vector(&args[0], "inner")?;
                let b = self.eval_vector(&args[1], "inner")?;
                self.inner(&a, &b)
                    .map(Value::Scalar)
                    .map_err(|e| self.alg_err(span, e))
            }
            _ => unreachable!("arity table covers every function"),
        }
    }

    /// `integrate(e, s, lo, hi)`: the exact integral of `e`, a polynomial in the fresh
    /// variable `s`, over [lo, hi], entry by entry for vectors and matrices.
    fn integrate(&mut self, args: &[Expr], span: Span) -> Res<Value> {
        let var =
            match &args[1].kind {
                ExprKind::Name(n) => n.as_str(),
                _ => return Err(self.err(
                    args[1].span,
                    "the second argument of `integrate` is the name of the integration variable",
                )),
            };
        if let Some(why) = crate::parse::names::check_name(var) {
            return Err(self.err(args[1].span, why));
        }
        if self.names.contains_key(var) || var == "pi" {
            return Err(self.err(
                args[1].span,
                format!("`{var}` is already defined; the integration variable needs a fresh name"),
            ));
        }
        let lo = self.eval_scalar(&args[2], "a bound of `integrate`")?;
        let hi = self.eval_scalar(&args[3], "a bound of `integrate`")?;
        let (sid, spoly) = self.alg.symbol(var, SymKind::Local);
        self.locals.push((sid, spoly));
        self.names
            .insert(var.to_owned(), Binding::Local(self.locals.len() - 1));
        let integrand = self.eval(&args[0]);
        self.names.remove(var);
        let integrand = integrand?;
        let mut integrate = |p: &Poly| -> Res<Poly> {
            crate::symbolic::integrate_polynomial(&mut self.alg, p, sid, &lo, &hi).map_err(|e| match e {
                None => self.file.error(
                    args[0].span,
                    format!("the integrand is not a polynomial in `{var}` (it appears inside a function, a root or a denominator)"),
                ),
                Some(e) => self.file.error(span, e.to_string()),
            })
        };
        Ok(match integrand {
            Value::Scalar(p) => Value::Scalar(integrate(&p)?),
            Value::Vector(v) => Value::Vector(Box::new([
                integrate(&v[0])?,
                integrate(&v[1])?,
                integrate(&v[2])?,
            ])),
            Value::Matrix(m) => {
                let mut out: [[Poly; 3]; 3] = Default::default();
                for i in 0..3 {
                    for j in 0..3 {
                        out[i][j] = integrate(&m[i][j])?;
                    }
                }
                Value::Matrix(Box::new(out))
            }
        })
    }

    fn function_suggestion(&self, name: &str) -> String {
        let funcs = [
            "sin",
            "cos",
            "sqrt",
            "dot",
            "dt",
            "norm2",
            "transpose",
            "Rx",
            "Ry",
            "Rz",
            "inner",
            "integrate",
        ];
        funcs
            .iter()
            .map(|f| (edit_distance(name, f), *f))
            .filter(|(d, _)| *d <= 2)
            .min()
            .map(|(_, f)| format!("; did you mean `{f}`?"))
            .unwrap_or_default()
    }

    fn eval_vector(&mut self, e: &Expr, func: &str) -> Res<[Poly; 3]> {
        match self.eval(e)? {
            Value::Vector(v) => Ok(*v),
            other => Err(self.err(
                e.span,
                format!("`{func}` takes 3-vectors, found {}", other.shape()),
            )),
        }
    }

    fn inner(&mut self, a: &[Poly; 3], b: &[Poly; 3]) -> Result<Poly, AlgebraError> {
        let mut acc = Poly::zero();
        for i in 0..3 {
            acc = acc.add(&self.alg.mul(&a[i], &b[i])?);
        }
        Ok(acc)
    }

    fn time_derivative(&mut self, v: Value) -> Result<Value, AlgebraError> {
        Ok(match v {
            Value::Scalar(p) => Value::Scalar(self.dt(&p)?),
            Value::Vector(v) => {
                let mut out: [Poly; 3] = Default::default();
                for i in 0..3 {
                    out[i] = self.dt(&v[i])?;
                }
                Value::Vector(Box::new(out))
            }
            Value::Matrix(m) => {
                let mut out: [[Poly; 3]; 3] = Default::default();
                for i in 0..3 {
                    for j in 0..3 {
                        out[i][j] = self.dt(&m[i][j])?;
                    }
                }
                Value::Matrix(Box::new(out))
            }
        })
    }

    /// d/dt p = Σ_i ∂p/∂q_i · q̇_i (p has no velocities).
    fn dt(&mut self, p: &Poly) -> Result<Poly, AlgebraError> {
        let mut acc = Poly::zero();
        for i in 0..self.coordinates.len() {
            let d = self.alg.diff(p, self.coordinates[i].0)?;
            if !d.is_zero() {
                let v = self.velocities[i].1.clone();
                acc = acc.add(&self.alg.mul(&d, &v)?);
            }
        }
        Ok(acc)
    }
}

fn scalar(v: Value) -> Option<Poly> {
    match v {
        Value::Scalar(p) => Some(p),
        _ => None,
    }
}

fn map_value(v: Value, f: impl Fn(&Poly) -> Poly) -> Value {
    match v {
        Value::Scalar(p) => Value::Scalar(f(&p)),
        Value::Vector(v) => Value::Vector(Box::new(std::array::from_fn(|i| f(&v[i])))),
        Value::Matrix(m) => Value::Matrix(Box::new(std::array::from_fn(|i| {
            std::array::from_fn(|j| f(&m[i][j]))
        }))),
    }
}

fn try_array<T: Default, E>(mut f: impl FnMut(usize) -> Result<T, E>) -> Result<[T; 3], E> {
    Ok([f(0)?, f(1)?, f(2)?])
}

/// Levenshtein distance, for "did you mean" hints.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur.push(sub.min(prev[j + 1] + 1).min(cur[j] + 1));
        }
        prev = cur;
    }
    prev[b.len()]
}
