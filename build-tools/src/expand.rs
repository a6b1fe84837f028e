//! Expand stage: parsed model → scalar energies T(q, q̇) and V(q) as polynomials.
//!
//! In: a [`ModelFile`]. Out: an [`Expanded`] model: the algebra with one symbol per
//! coordinate, velocity and parameter, and T and V in normal form, with T checked to be
//! a quadratic form in the velocities and V checked to have none. Vectors, matrices,
//! rotations and time derivatives are resolved here and do not reach later stages.
//!
//! Every name in every definition is resolved first, without evaluating anything; then
//! only the definitions T and V use (directly or through other definitions) are
//! evaluated, in file order, so an unused definition costs nothing.

use crate::builtins::{self, Builtin};
use crate::diagnostic::{Diagnostic, Span};
use crate::parse::expr::{Expr, ExprKind};
use crate::parse::visual::VisualPoint;
use crate::parse::{Force, ForceKind, ModelFile};
use crate::symbolic::{Algebra, AlgebraError, AtomId, Coef, Elementary, Poly, SymId, SymKind};
use num_traits::One;
use std::collections::HashMap;

/// The model with its energies as polynomials.
pub struct Expanded {
    /// Symbols, atoms and caches.
    pub algebra: Algebra,
    /// Coordinate symbols, in order.
    pub coordinates: Vec<SymId>,
    /// Velocity atoms, in coordinate order.
    pub velocity_atoms: Vec<AtomId>,
    /// The value of each derived parameter in terms of the base (and earlier derived) ones.
    pub derived_values: Vec<Poly>,
    /// Kinetic energy, a quadratic form in the velocities.
    pub kinetic: Poly,
    /// Potential energy, free of velocities.
    pub potential: Poly,
    /// Input symbols, in input order.
    pub inputs: Vec<SymId>,
    /// The Rayleigh dissipation function D, a quadratic form in the velocities (zero when
    /// the model has none).
    pub dissipation: Poly,
    /// The generalized force of each `[forces]` entry, by virtual work, in file order;
    /// then one per `actuated = true` coordinate (its input on it alone).
    pub forces: Vec<Vec<Poly>>,
    /// The position of each point of the view (`[visual]`), free of velocities and inputs.
    pub visual_points: Vec<[Poly; 3]>,
    /// Which points of the default scene (a file without `[visual]`) are such positions; the
    /// others are not drawn. All `true` for a `[visual]` of the file.
    pub visual_kept: Vec<bool>,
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
    /// A declared input.
    Input(usize),
}

struct Expander<'a> {
    file: &'a ModelFile,
    alg: Algebra,
    coordinates: Vec<(SymId, Poly)>,
    velocities: Vec<(SymId, Poly)>,
    parameters: Vec<(SymId, Poly)>,
    pi: Poly,
    names: HashMap<String, Binding>,
    /// Each definition's value and whether it has velocities; `None` while unused.
    definitions: Vec<Option<(Value, bool)>>,
    locals: Vec<(SymId, Poly)>,
    inputs: Vec<(SymId, Poly)>,
    /// Whether inputs may be read: only in the value of a force or torque.
    inputs_allowed: bool,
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
        inputs: Vec::new(),
        inputs_allowed: false,
    };
    for (k, name) in file.input_names().into_iter().enumerate() {
        // a shorthand input is named after its coordinate; `u_x` tells the two apart where
        // formulas are shown
        let shown = if file.shorthand_inputs() {
            format!("u_{name}")
        } else {
            name.to_owned()
        };
        let symbol = ex.alg.symbol(&shown, SymKind::Input(k));
        ex.inputs.push(symbol);
        if !file.shorthand_inputs() {
            ex.names.insert(name.to_owned(), Binding::Input(k));
        }
    }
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
        ex.names.insert(d.name.text.clone(), Binding::Definition(i));
    }
    let forces_used = file.forces.iter().flat_map(|f| match &f.kind {
        ForceKind::AtPoint { point, force } => [point, force],
        ForceKind::Torque {
            angular_velocity,
            torque,
        } => [angular_velocity, torque],
        ForceKind::OnCoordinate { force, .. } => [force, force],
    });
    let roots: Vec<&Expr> = [&file.kinetic, &file.potential]
        .into_iter()
        .chain(file.dissipation.as_ref())
        .chain(forces_used)
        .collect();
    let used = ex.used_definitions(&roots)?;
    ex.definitions = vec![None; file.definitions.len()];
    ex.evaluate_definitions(&used)?;
    let kinetic = ex.eval_scalar(&file.kinetic, "T")?;
    ex.check_quadratic(&kinetic, file.kinetic.span)?;
    let potential = ex.eval_potential(&file.potential)?;
    let dissipation = match &file.dissipation {
        Some(d) => {
            let value = ex.eval_scalar(d, "D")?;
            ex.check_quadratic_form(&value, d.span, "D", false)?;
            value
        }
        None => Poly::zero(),
    };
    let mut forces = Vec::new();
    for force in &file.forces {
        forces.push(ex.generalized_force(force)?);
    }
    for (i, c) in file.coordinates.iter().enumerate() {
        if c.actuated && file.shorthand_inputs() {
            let k = forces.len() - file.forces.len();
            let mut q = vec![Poly::zero(); file.coordinates.len()];
            q[i] = ex.inputs[k].1.clone();
            forces.push(q);
        }
    }
    // after the energies, so the view adds no atom before theirs and their programs stay as
    // they were
    let visual = &file.visual;
    if visual.given {
        let roots: Vec<&Expr> = visual.points.iter().map(|p| &p.position).collect();
        let used = ex.used_definitions(&roots)?;
        ex.evaluate_definitions(&used)?;
    }
    let mut visual_points = Vec::new();
    let mut visual_kept = Vec::new();
    for point in &visual.points {
        if visual.given {
            visual_points.push(ex.eval_visual_point(point)?);
            visual_kept.push(true);
            continue;
        }
        // a default point is the origin or a `[let]` some `dt` differentiates: one the
        // energies do not use, a scalar, or a vector of the velocities is not drawn
        let evaluated = match &point.position.kind {
            ExprKind::Name(n) => match ex.names.get(n.as_str()) {
                Some(Binding::Definition(i)) => ex.definitions[*i].is_some(),
                _ => false,
            },
            _ => true,
        };
        match evaluated.then(|| ex.eval_visual_point(point)) {
            Some(Ok(position)) => {
                visual_points.push(position);
                visual_kept.push(true);
            }
            _ => visual_kept.push(false),
        }
    }
    let velocity_atoms = ex
        .velocities
        .iter()
        .map(|(_, p)| p.terms()[0].0.factors()[0].0)
        .collect();
    Ok(Expanded {
        algebra: ex.alg,
        coordinates: ex.coordinates.iter().map(|c| c.0).collect(),
        velocity_atoms,
        derived_values,
        kinetic,
        potential,
        inputs: ex.inputs.iter().map(|i| i.0).collect(),
        dissipation,
        forces,
        visual_points,
        visual_kept,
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
        value_polys(v).any(|p| self.poly_has_velocity(p))
    }

    fn has_input(&self, v: &Value) -> bool {
        let inputs: Vec<SymId> = self.inputs.iter().map(|i| i.0).collect();
        value_polys(v).any(|p| self.alg.depends_on(p, &|s| inputs.contains(&s)))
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

    /// Evaluates, in file order, each definition `used` marks that is not evaluated yet.
    fn evaluate_definitions(&mut self, used: &[bool]) -> Res<()> {
        for (i, d) in self.file.definitions.iter().enumerate() {
            if used[i] && self.definitions[i].is_none() {
                let value = self.eval(&d.expr)?;
                let moving = self.has_velocity(&value);
                self.definitions[i] = Some((value, moving));
            }
        }
        Ok(())
    }

    /// A point of the view: a 3-vector of the coordinates and parameters only, since the
    /// view places it from q alone.
    fn eval_visual_point(&mut self, point: &VisualPoint) -> Res<[Poly; 3]> {
        let e = &point.position;
        let value = self.eval(e)?;
        let name = &point.name.text;
        if self.has_velocity(&value) {
            let span = self.first_velocity_use(e).unwrap_or(e.span);
            let why = format!(
                "point `{name}` of [visual] depends on velocities; a view places its points from the coordinates alone"
            );
            return Err(self.err(span, why));
        }
        if self.has_input(&value) {
            let why = format!(
                "point `{name}` of [visual] depends on an input; a view places its points from the coordinates alone"
            );
            return Err(self.err(e.span, why));
        }
        match value {
            Value::Vector(v) => Ok(*v),
            other => {
                let why = format!(
                    "point `{name}` of [visual] is {}; a point's position is a 3-vector",
                    other.shape()
                );
                Err(self.err(e.span, why))
            }
        }
    }

    fn eval_potential(&mut self, e: &Expr) -> Res<Poly> {
        let v = self.eval_scalar(e, "V")?;
        if self.poly_has_velocity(&v) {
            let span = self.first_velocity_use(e).unwrap_or(e.span);
            return Err(self.err(
                span,
                "V must not depend on velocities: the potential energy is a function of q only",
            ));
        }
        Ok(v)
    }

    /// Where in `e`, whose value has velocities, they come from: the first `dot(...)`,
    /// `dt(...)` of something that moves, or definition with velocities. Whether a value
    /// has velocities is always decided on the expanded value; this only points at the
    /// cause, so a `dt` of a constant (which is zero) is not blamed.
    fn first_velocity_use(&self, e: &Expr) -> Option<Span> {
        match &e.kind {
            ExprKind::Number(_) => None,
            ExprKind::Name(n) => match self.names.get(n.as_str()) {
                Some(Binding::Definition(i))
                    if self.definitions[*i].as_ref().is_some_and(|d| d.1) =>
                {
                    Some(e.span)
                }
                _ => None,
            },
            ExprKind::Neg(a) => self.first_velocity_use(a),
            ExprKind::Sum(operands) | ExprKind::Product(operands) => operands
                .iter()
                .find_map(|(_, a)| self.first_velocity_use(a)),
            ExprKind::Power(a, b) | ExprKind::Index(a, b) => self
                .first_velocity_use(a)
                .or_else(|| self.first_velocity_use(b)),
            ExprKind::Call { name, args, .. } => match name.as_str() {
                "dot" => Some(e.span),
                "dt" if args.iter().any(|a| self.mentions_coordinate(a)) => Some(e.span),
                _ => args.iter().find_map(|a| self.first_velocity_use(a)),
            },
            ExprKind::List(items) => items.iter().find_map(|a| self.first_velocity_use(a)),
        }
    }

    /// Whether `e` names a coordinate, directly or through a definition (so `dt(e)` may
    /// be nonzero).
    fn mentions_coordinate(&self, e: &Expr) -> bool {
        match &e.kind {
            ExprKind::Number(_) => false,
            ExprKind::Name(n) => match self.names.get(n.as_str()) {
                Some(Binding::Coordinate(_)) => true,
                Some(Binding::Definition(i)) => {
                    let coordinates: Vec<SymId> = self.coordinates.iter().map(|c| c.0).collect();
                    self.definitions[*i].as_ref().is_none_or(|(value, _)| {
                        value_polys(value)
                            .any(|p| self.alg.depends_on(p, &|s| coordinates.contains(&s)))
                    })
                }
                _ => false,
            },
            ExprKind::Neg(a) => self.mentions_coordinate(a),
            ExprKind::Sum(operands) | ExprKind::Product(operands) => {
                operands.iter().any(|(_, a)| self.mentions_coordinate(a))
            }
            ExprKind::Power(a, b) | ExprKind::Index(a, b) => {
                self.mentions_coordinate(a) || self.mentions_coordinate(b)
            }
            ExprKind::Call { args, .. } => args.iter().any(|a| self.mentions_coordinate(a)),
            ExprKind::List(items) => items.iter().any(|a| self.mentions_coordinate(a)),
        }
    }

    fn check_quadratic(&self, t: &Poly, span: Span) -> Res<()> {
        self.check_quadratic_form(t, span, "T", true)
    }

    /// `p` (T or D, named `what`) is a quadratic form in the velocities: every term of
    /// degree exactly 2 in them, none inside a function or a denominator.
    fn check_quadratic_form(&self, t: &Poly, span: Span, what: &str, nonzero: bool) -> Res<()> {
        if self.has_nonpolynomial_velocity(t) {
            return Err(self.err(
                span,
                format!("{what} is not quadratic in the velocities: a velocity appears inside a function (sin, cos, sqrt, tanh, exp, abs) or a division"),
            ));
        }
        if nonzero && t.is_zero() {
            return Err(self.err(
                span,
                "T is zero: a model needs kinetic energy in every coordinate",
            ));
        }
        if let Some((term, degree, negative)) = self.term_of_wrong_velocity_degree(t, 2) {
            let why = if negative {
                "divides by a velocity".to_owned()
            } else {
                format!("has degree {degree} in the velocities")
            };
            return Err(self.err(
                span,
                format!(
                    "{what} is not quadratic in the velocities: the term `{term}` {why} (every term of {what} needs degree 2)"
                ),
            ));
        }
        Ok(())
    }

    fn has_nonpolynomial_velocity(&self, p: &Poly) -> bool {
        let vel: Vec<SymId> = self.velocities.iter().map(|v| v.0).collect();
        self.alg
            .has_nonpolynomial_dependence(p, &|s| vel.contains(&s))
    }

    /// The first term of `p` whose degree in the velocities is not `degree`, shown, with
    /// its degree and whether it divides by a velocity.
    fn term_of_wrong_velocity_degree(&self, p: &Poly, degree: i32) -> Option<(String, i32, bool)> {
        let vel_atoms: Vec<AtomId> = self
            .velocities
            .iter()
            .map(|v| v.1.terms()[0].0.factors()[0].0)
            .collect();
        for (m, c) in p.terms() {
            let velocities: Vec<i32> = m
                .factors()
                .iter()
                .filter(|(a, _)| vel_atoms.contains(a))
                .map(|&(_, e)| e)
                .collect();
            let found: i32 = velocities.iter().sum();
            let negative = velocities.iter().any(|&e| e < 0);
            if found != degree || negative {
                let term = self
                    .alg
                    .display(&Poly::from_terms([(m.clone(), c.clone())]));
                return Some((term, found, negative));
            }
        }
        None
    }

    /// Q_i = F · ∂v/∂s_i for each symbol s_i of `by`: the generalized force of F acting
    /// through v (a point by the coordinates, or an angular velocity by the velocities).
    fn virtual_work(
        &mut self,
        f: &[Poly; 3],
        v: &[Poly; 3],
        by: &[SymId],
    ) -> Result<Vec<Poly>, AlgebraError> {
        let mut q = Vec::with_capacity(by.len());
        for &s in by {
            let mut acc = Poly::zero();
            for (fk, vk) in f.iter().zip(v) {
                let d = self.alg.diff(vk, s)?;
                let term = self.alg.mul(fk, &d)?;
                acc = self.alg.add(&acc, &term)?;
            }
            q.push(acc);
        }
        Ok(q)
    }

    /// The generalized force of one `[forces]` entry, by virtual work.
    fn generalized_force(&mut self, force: &Force) -> Res<Vec<Poly>> {
        let n = self.coordinates.len();
        let label = &force.name.text;
        let value = force.value();
        self.inputs_allowed = true;
        let evaluated = self.eval(value);
        self.inputs_allowed = false;
        let evaluated = evaluated?;
        let mut q = vec![Poly::zero(); n];
        match &force.kind {
            ForceKind::OnCoordinate { coordinate, .. } => {
                q[*coordinate] = scalar(evaluated).ok_or_else(|| {
                    self.err(
                        value.span,
                        format!("the force of `{label}` on a coordinate must be a scalar"),
                    )
                })?;
            }
            ForceKind::AtPoint { point, .. } => {
                let Value::Vector(f) = evaluated else {
                    return Err(self.err(
                        value.span,
                        format!("the force of `{label}` must be a 3-vector"),
                    ));
                };
                let p = self.eval_vector(point, "at")?;
                if p.iter().any(|pk| self.poly_has_velocity(pk)) {
                    let span = self.first_velocity_use(point).unwrap_or(point.span);
                    return Err(self.err(span, format!("the point `{label}` acts at must not depend on velocities: it is a position p(q)")));
                }
                // Q_i = F · ∂p/∂q_i
                let by: Vec<SymId> = self.coordinates.iter().map(|c| c.0).collect();
                q = self
                    .virtual_work(&f, &p, &by)
                    .map_err(|e| self.alg_err(value.span, e))?;
            }
            ForceKind::Torque {
                angular_velocity, ..
            } => {
                let Value::Vector(t) = evaluated else {
                    return Err(self.err(
                        value.span,
                        format!("the torque of `{label}` must be a 3-vector"),
                    ));
                };
                let w = self.eval_vector(angular_velocity, "angular_velocity")?;
                for wk in &w {
                    let nonlinear = self
                        .has_nonpolynomial_velocity(wk)
                        .then(|| "a velocity inside a function or a division".to_owned());
                    let wrong = self
                        .term_of_wrong_velocity_degree(wk, 1)
                        .map(|(term, d, _)| {
                            format!("the term `{term}` of degree {d} in the velocities")
                        });
                    if let Some(why) = nonlinear.or(wrong) {
                        return Err(self.err(angular_velocity.span, format!("the angular velocity of `{label}` must be linear in the velocities, but has {why}")));
                    }
                }
                // Q_i = τ · ∂ω/∂q̇_i
                let by: Vec<SymId> = self.velocities.iter().map(|v| v.0).collect();
                q = self
                    .virtual_work(&t, &w, &by)
                    .map_err(|e| self.alg_err(value.span, e))?;
            }
        }
        Ok(q)
    }

    /// Which definitions T and V use, directly or through other definitions; every name
    /// of every definition is resolved on the way, so unused ones still get their errors.
    /// Which definitions `roots` need, directly or through other definitions.
    fn used_definitions(&self, roots: &[&Expr]) -> Res<Vec<bool>> {
        let file = self.file;
        let mut references: Vec<Vec<usize>> = Vec::with_capacity(file.definitions.len());
        for (i, d) in file.definitions.iter().enumerate() {
            references.push(self.references(&d.expr, i)?);
        }
        let mut used = vec![false; file.definitions.len()];
        let all = file.definitions.len();
        for &e in roots {
            for i in self.references(e, all)? {
                used[i] = true;
            }
        }
        // a definition only refers to earlier ones, so one pass from the end is enough
        for i in (0..all).rev() {
            if used[i] {
                for &j in &references[i] {
                    used[j] = true;
                }
            }
        }
        Ok(used)
    }

    /// The definitions `e` names, checking that each name exists and, for definitions, is
    /// one of the first `visible`.
    fn references(&self, e: &Expr, visible: usize) -> Res<Vec<usize>> {
        let mut out = Vec::new();
        let mut bound = Vec::new();
        self.collect_references(e, visible, &mut bound, &mut out)?;
        Ok(out)
    }

    fn collect_references(
        &self,
        e: &Expr,
        visible: usize,
        bound: &mut Vec<String>,
        out: &mut Vec<usize>,
    ) -> Res<()> {
        match &e.kind {
            ExprKind::Number(_) => Ok(()),
            ExprKind::Name(n) => {
                if bound.contains(n) || builtins::CONSTANTS.contains(&n.as_str()) {
                    return Ok(());
                }
                match self.names.get(n.as_str()) {
                    Some(Binding::Definition(i)) if *i < visible => {
                        out.push(*i);
                        Ok(())
                    }
                    Some(Binding::Definition(_)) => Err(self.err(
                        e.span,
                        format!("unknown name `{n}` (it is defined later in [let]; definitions may only use earlier ones)"),
                    )),
                    Some(_) => Ok(()),
                    None => Err(self.unknown_name(n, e.span)),
                }
            }
            ExprKind::Neg(a) => self.collect_references(a, visible, bound, out),
            ExprKind::Sum(operands) | ExprKind::Product(operands) => {
                for (_, a) in operands {
                    self.collect_references(a, visible, bound, out)?;
                }
                Ok(())
            }
            ExprKind::Power(a, b) | ExprKind::Index(a, b) => {
                self.collect_references(a, visible, bound, out)?;
                self.collect_references(b, visible, bound, out)
            }
            ExprKind::List(items) => {
                for a in items {
                    self.collect_references(a, visible, bound, out)?;
                }
                Ok(())
            }
            ExprKind::Call { name, args, .. } => {
                // `integrate(e, s, lo, hi)` binds `s` inside `e`
                if name == "integrate"
                    && let [integrand, var, lo, hi] = args.as_slice()
                    && let ExprKind::Name(v) = &var.kind
                {
                    bound.push(v.clone());
                    let inner = self.collect_references(integrand, visible, bound, out);
                    bound.pop();
                    inner?;
                    self.collect_references(lo, visible, bound, out)?;
                    return self.collect_references(hi, visible, bound, out);
                }
                for a in args {
                    self.collect_references(a, visible, bound, out)?;
                }
                Ok(())
            }
        }
    }

    fn eval(&mut self, e: &Expr) -> Res<Value> {
        match &e.kind {
            ExprKind::Number(c) => Ok(Value::Scalar(Poly::constant(c.clone()))),
            ExprKind::Name(n) => self.lookup(n, e.span),
            ExprKind::Neg(a) => {
                let v = self.eval(a)?;
                Ok(map_value(v, |p| p.scale(&-Coef::one())))
            }
            ExprKind::Sum(terms) => self.sum(terms),
            ExprKind::Product(factors) => self.product(factors),
            ExprKind::Power(base, exponent) => self.power(base, exponent, e.span),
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
            .filter(|c| c.is_int())
            .and_then(|c| usize::try_from(c.numerator()).ok())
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
            Some(Binding::Definition(i)) => match &self.definitions[*i] {
                Some((value, _)) => Ok(value.clone()),
                None => Err(self.err(
                    span,
                    format!("unknown name `{n}` (it is defined later in [let]; definitions may only use earlier ones)"),
                )),
            },
            Some(Binding::Local(i)) => Ok(Value::Scalar(self.locals[*i].1.clone())),
            Some(Binding::Input(k)) if self.inputs_allowed => {
                Ok(Value::Scalar(self.inputs[*k].1.clone()))
            }
            Some(Binding::Input(_)) => Err(self.err(
                span,
                format!("input `{n}` can only be used in the `force` or `torque` of [forces]; it acts on the model through them"),
            )),
            None => Err(self.unknown_name(n, span)),
        }
    }

    fn unknown_name(&self, n: &str, span: Span) -> Diagnostic {
        if builtins::function(n).is_some() {
            return self.err(span, format!("`{n}` is a function: call it as `{n}(...)`"));
        }
        let later = self.file.derived.iter().any(|d| d.name.text == n);
        let hint = if later {
            " (it is defined later in [derived]; derived parameters may only use earlier ones)"
                .to_owned()
        } else {
            self.suggestion(n)
        };
        self.err(span, format!("unknown name `{n}`{hint}"))
    }

    fn suggestion(&self, n: &str) -> String {
        // a different case is the likeliest slip (`M` for `m`), so it ranks first
        crate::diagnostic::closest(n, self.names.keys().map(String::as_str), 2)
            .map(|k| format!("; did you mean `{k}`?"))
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

    fn sum(&mut self, terms: &[(bool, Expr)]) -> Res<Value> {
        let (_, first) = &terms[0];
        let mut acc = self.eval(first)?;
        for (minus, term) in &terms[1..] {
            let value = self.eval(term)?;
            let span = first.span.join(term.span);
            let shapes = format!("{} and {}", acc.shape(), value.shape());
            let sign = if *minus { -Coef::one() } else { Coef::one() };
            let alg = &mut self.alg;
            let mut add = |x: &Poly, y: &Poly| alg.add(x, &y.scale(&sign));
            let result = match (acc, value) {
                (Value::Scalar(x), Value::Scalar(y)) => add(&x, &y).map(Value::Scalar),
                (Value::Vector(x), Value::Vector(y)) => {
                    try_array(|i| add(&x[i], &y[i])).map(|v| Value::Vector(Box::new(v)))
                }
                (Value::Matrix(x), Value::Matrix(y)) => {
                    try_array(|i| try_array(|j| add(&x[i][j], &y[i][j])))
                        .map(|m| Value::Matrix(Box::new(m)))
                }
                _ => {
                    let verb = if *minus { "subtract" } else { "add" };
                    return Err(self.err(span, format!("cannot {verb} {shapes}")));
                }
            };
            acc = result.map_err(|e| self.alg_err(span, e))?;
        }
        Ok(acc)
    }

    fn product(&mut self, factors: &[(bool, Expr)]) -> Res<Value> {
        let (_, first) = &factors[0];
        let mut acc = self.eval(first)?;
        for (divide, factor) in &factors[1..] {
            let value = self.eval(factor)?;
            let span = first.span.join(factor.span);
            acc = if *divide {
                let d = match value {
                    Value::Scalar(d) => d,
                    _ => {
                        return Err(
                            self.err(factor.span, format!("cannot divide by {}", value.shape()))
                        );
                    }
                };
                if d.is_zero() {
                    return Err(self.err(factor.span, "division by zero"));
                }
                let inv = self
                    .alg
                    .recip(&d)
                    .map_err(|e| self.alg_err(factor.span, e))?;
                self.multiply(acc, Value::Scalar(inv))
                    .map_err(|e| self.alg_err(span, e.unwrap_or(AlgebraError::DivisionByZero)))?
            } else {
                let shapes = format!("{} and {}", acc.shape(), value.shape());
                self.multiply(acc, value).map_err(|e| match e {
                    Some(e) => self.alg_err(span, e),
                    None => self.err(span, format!("cannot multiply {shapes}")),
                })?
            };
        }
        Ok(acc)
    }

    fn power(&mut self, a: &Expr, b: &Expr, span: Span) -> Res<Value> {
        let base = match self.eval(a)? {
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
        self.alg
            .powr(&base, &k)
            .map(Value::Scalar)
            .map_err(|e| self.alg_err(span, e))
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
                    let term = alg.mul(&m[i][k], &v[k])?;
                    acc = alg.add(&acc, &term)?;
                }
                Ok::<_, AlgebraError>(acc)
            })?)),
            (Value::Matrix(x), Value::Matrix(y)) => Value::Matrix(Box::new(try_array(|i| {
                try_array(|j| {
                    let mut acc = Poly::zero();
                    for k in 0..3 {
                        let term = alg.mul(&x[i][k], &y[k][j])?;
                        acc = alg.add(&acc, &term)?;
                    }
                    Ok::<_, AlgebraError>(acc)
                })
            })?)),
            _ => return Err(None),
        })
    }

    fn call(&mut self, name: &str, name_span: Span, args: &[Expr], span: Span) -> Res<Value> {
        let Some(info) = builtins::function(name) else {
            let known = self.names.contains_key(name) || builtins::CONSTANTS.contains(&name);
            let msg = if known {
                format!("`{name}` is not a function")
            } else {
                let hint = builtins::closest_function(name)
                    .map(|f| format!("; did you mean `{f}`?"))
                    .unwrap_or_default();
                format!("unknown function `{name}`{hint}")
            };
            return Err(self.err(name_span, msg));
        };
        let arity = info.arity;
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
        match info.builtin {
            Builtin::Dot => {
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
            Builtin::Dt => {
                let v = self.eval(&args[0])?;
                if self.has_velocity(&v) {
                    return Err(self.err(args[0].span, "`dt` of an expression with velocities would need accelerations; T and V cannot use them"));
                }
                // dt is the chain rule through q alone: an input's rate of change is not
                // known to the model, so dt of one would silently be zero
                if self.has_input(&v) {
                    return Err(self.err(args[0].span, "`dt` of an expression with inputs: the model knows no rate of change of an input (dt differentiates through the coordinates only); declare the rate as an input of its own"));
                }
                self.time_derivative(v).map_err(|e| self.alg_err(span, e))
            }
            Builtin::Abs | Builtin::Tanh | Builtin::Exp => {
                let u = self.eval_scalar(&args[0], &format!("the argument of `{name}`"))?;
                let f = match info.builtin {
                    Builtin::Abs => Elementary::Abs,
                    Builtin::Tanh => Elementary::Tanh,
                    _ => Elementary::Exp,
                };
                self.alg
                    .apply(f, &u)
                    .map(Value::Scalar)
                    .map_err(|e| self.alg_err(span, e))
            }
            Builtin::Integrate => self.integrate(args, span),
            Builtin::Norm => {
                let v = self.eval_vector(&args[0], "norm")?;
                let squares = self.inner(&v, &v).map_err(|e| self.alg_err(span, e))?;
                self.root_of_squares(&squares, span)
            }
            Builtin::Sqrt if is_sum_of_squares(&args[0]) => {
                let squares = self.eval_scalar(&args[0], "the argument of `sqrt`")?;
                self.root_of_squares(&squares, span)
            }
            Builtin::Sin | Builtin::Cos | Builtin::Sqrt => {
                let u = self.eval_scalar(&args[0], &format!("the argument of `{name}`"))?;
                let value = match info.builtin {
                    Builtin::Sin => self.alg.sin(&u),
                    Builtin::Cos => self.alg.cos(&u),
                    _ => self.alg.sqrt(&u),
                };
                value.map(Value::Scalar).map_err(|e| self.alg_err(span, e))
            }
            Builtin::Rx | Builtin::Ry | Builtin::Rz => {
                let a = self.eval_scalar(&args[0], "a rotation angle")?;
                let s = self.alg.sin(&a).map_err(|e| self.alg_err(span, e))?;
                let c = self.alg.cos(&a).map_err(|e| self.alg_err(span, e))?;
                let (o, z) = (Poly::int(1), Poly::zero());
                let ns = s.scale(&-Coef::one());
                let m = match info.builtin {
                    Builtin::Rx => [
                        [o, z.clone(), z.clone()],
                        [z.clone(), c.clone(), ns],
                        [z, s, c],
                    ],
                    Builtin::Ry => [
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
            Builtin::Transpose => match self.eval(&args[0])? {
                Value::Matrix(m) => Ok(Value::Matrix(Box::new(std::array::from_fn(|i| {
                    std::array::from_fn(|j| m[j][i].clone())
                })))),
                other => Err(self.err(
                    args[0].span,
                    format!("`transpose` takes a matrix, found {}", other.shape()),
                )),
            },
            Builtin::Norm2 => {
                let v = self.eval_vector(&args[0], "norm2")?;
                self.inner(&v, &v)
                    .map(Value::Scalar)
                    .map_err(|e| self.alg_err(span, e))
            }
            Builtin::Inner => {
                let a = self.eval_vector(&args[0], "inner")?;
                let b = self.eval_vector(&args[1], "inner")?;
                self.inner(&a, &b)
                    .map(Value::Scalar)
                    .map_err(|e| self.alg_err(span, e))
            }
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
        if let Some(why) = crate::names::check_name(var) {
            return Err(self.err(args[1].span, why));
        }
        if self.names.contains_key(var) || builtins::is_builtin(var) {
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

    /// √(a sum of squares), as [`Elementary::RootOfSquares`]: its expanded form can round
    /// below zero, and its derivative must exist where the sum vanishes (a still payload
    /// under quadratic drag).
    /// Of parameters alone the sum is computed as written, from squares, and cannot round
    /// below zero: there it stays a plain square root.
    fn root_of_squares(&mut self, squares: &Poly, span: Span) -> Res<Value> {
        let states: Vec<SymId> = self
            .coordinates
            .iter()
            .chain(&self.velocities)
            .map(|c| c.0)
            .collect();
        let value = if self.alg.depends_on(squares, &|s| states.contains(&s)) {
            self.alg.apply(Elementary::RootOfSquares, squares)
        } else {
            self.alg.sqrt(squares)
        };
        value.map(Value::Scalar).map_err(|e| self.alg_err(span, e))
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
            let term = self.alg.mul(&a[i], &b[i])?;
            acc = self.alg.add(&acc, &term)?;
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
                let term = self.alg.mul(&d, &v)?;
                acc = self.alg.add(&acc, &term)?;
            }
        }
        Ok(acc)
    }
}

/// Whether `e` is written as a sum of squares: `norm2(v)`, or terms that are each a
/// square (`a^2`) or such a sum again, added, never subtracted.
fn is_sum_of_squares(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Call { name, .. } => name == "norm2",
        ExprKind::Power(_, exponent) => {
            matches!(&exponent.kind, ExprKind::Number(c) if *c == Coef::from(2))
        }
        ExprKind::Sum(terms) => terms
            .iter()
            .all(|(minus, term)| !*minus && is_sum_of_squares(term)),
        _ => false,
    }
}

/// Every entry of a value.
fn value_polys(v: &Value) -> Box<dyn Iterator<Item = &Poly> + '_> {
    match v {
        Value::Scalar(p) => Box::new(std::iter::once(p)),
        Value::Vector(v) => Box::new(v.iter()),
        Value::Matrix(m) => Box::new(m.iter().flatten()),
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
