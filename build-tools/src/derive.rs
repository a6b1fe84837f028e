//! Derive stage: energies → Euler–Lagrange quantities, and the checks at sample states.
//!
//! In: an [`Expanded`] model (T quadratic in q̇, V free of q̇) and the parsed model it came
//! from (for domains, default parameters and diagnostics). Out: [`Derived`]: the mass
//! matrix M, the Christoffel-form Coriolis matrix C, the gravity vector G, Ṁ, ∂G/∂q, T, V,
//! the inverse dynamics and the applied forces with their derivatives, all as polynomials
//! of the algebra it takes over. [`check_at_sample_states`] then refuses, with a
//! diagnostic naming the quantity, the state and the line, a model that is not a
//! Lagrangian system there: a quantity that is not finite, M not positive definite, D not
//! positive semidefinite, inputs that cannot be told apart.
//!
//! M is read off T's coefficients (T = ½ q̇ᵀ M q̇, so M_ii is twice the coefficient of
//! q̇_i² and M_ij the coefficient of q̇_i q̇_j), which equals ∂²T/∂q̇_i∂q̇_j exactly and
//! costs no differentiation. Each ∂M_ij/∂q_k is computed once and shared by C and Ṁ.

use crate::diagnostic::Diagnostic;
use crate::expand::Expanded;
use crate::functions::{Energy, Quantity, Shape};
use crate::parse::{Domain, ModelFile};
use crate::symbolic::{
    Algebra, AlgebraError, AtomId, Coef, Evaluator, Monomial, Poly, SymId, SymKind, ratio,
};

/// Euler–Lagrange quantities of one model, `M(q) q̈ + C(q, q̇) q̇ + G(q) = τ`.
pub struct Derived {
    /// The algebra every polynomial here lives in.
    pub algebra: Algebra,
    /// Velocity atoms, in coordinate order.
    pub velocities: Vec<AtomId>,
    /// Number of base parameters; derived parameters are numbered after them.
    pub base_parameters: usize,
    /// Each derived parameter in terms of the base (and earlier derived) parameters.
    pub derived_parameters: Vec<Poly>,
    /// M(q), symmetric.
    pub mass_matrix: Vec<Vec<Poly>>,
    /// C(q, q̇) from Christoffel symbols of the first kind, so Ṁ − 2C is skew-symmetric.
    pub coriolis_matrix: Vec<Vec<Poly>>,
    /// C(q, q̇) q̇, what forward dynamics needs of C.
    pub coriolis_force: Vec<Poly>,
    /// The Christoffel symbols Γ_ijk (C_ij = Σ_k Γ_ijk q̇_k), symmetric in j and k.
    pub christoffel: Vec<Vec<Vec<Poly>>>,
    /// G(q) = ∂V/∂q.
    pub gravity_vector: Vec<Poly>,
    /// Ṁ = Σ_k ∂M/∂q_k q̇_k.
    pub mass_matrix_dot: Vec<Vec<Poly>>,
    /// ∂G/∂q = ∂²V/∂q², symmetric: the stiffness that linearisation needs.
    pub gravity_jacobian: Vec<Vec<Poly>>,
    /// T(q, q̇).
    pub kinetic_energy: Poly,
    /// V(q).
    pub potential_energy: Poly,
    /// ID(q, q̇, q̈) = M q̈ + C q̇ + G, in acceleration symbols of its own.
    pub inverse_dynamics: Vec<Poly>,
    /// ∂ID/∂q.
    pub inverse_dynamics_by_coordinates: Matrix,
    /// ∂ID/∂q̇.
    pub inverse_dynamics_by_velocities: Matrix,
    /// Number of inputs m.
    pub inputs: usize,
    /// B(q) = ∂τ/∂u, N × m.
    pub input_matrix: Matrix,
    /// τ(q, q̇, u) = B(q) u + Q(q, q̇) − ∂D/∂q̇: every generalized force but C q̇ and G.
    pub generalized_forces: Vec<Poly>,
    /// ∂τ/∂q.
    pub generalized_forces_by_coordinates: Matrix,
    /// ∂τ/∂q̇.
    pub generalized_forces_by_velocities: Matrix,
    /// The Rayleigh dissipation function D(q, q̇).
    pub dissipation: Poly,
    /// R(q) = ∂²D/∂q̇², so that D = ½ q̇ᵀ R q̇ and ∂D/∂q̇ = R q̇.
    pub damping_matrix: Matrix,
    /// The generalized force of each `[forces]` entry, then of each shorthand input: what
    /// a diagnostic about τ points at.
    pub applied_forces: Vec<Vec<Poly>>,
    /// Coordinate symbols, in order.
    pub coordinate_symbols: Vec<SymId>,
    /// Velocity symbols, in coordinate order.
    pub velocity_symbols: Vec<SymId>,
    /// Input symbols, in input order.
    pub input_symbols: Vec<SymId>,
    /// The positions of the view's points: row x, y or z, one column per point.
    pub visual_positions: Matrix,
}

impl Derived {
    /// Entry (`row`, `col`) of `quantity` (0, 0 for scalars; `col` 0 for vectors).
    pub(crate) fn entry(&self, quantity: Quantity, row: usize, col: usize) -> &Poly {
        match quantity {
            Quantity::MassMatrix => &self.mass_matrix[row][col],
            Quantity::CoriolisMatrix => &self.coriolis_matrix[row][col],
            Quantity::CoriolisForce => &self.coriolis_force[row],
            Quantity::GravityVector => &self.gravity_vector[row],
            Quantity::MassMatrixDot => &self.mass_matrix_dot[row][col],
            Quantity::GravityJacobian => &self.gravity_jacobian[row][col],
            Quantity::KineticEnergy => &self.kinetic_energy,
            Quantity::PotentialEnergy => &self.potential_energy,
            Quantity::InverseDynamics => &self.inverse_dynamics[row],
            Quantity::InverseDynamicsByCoordinates => {
                &self.inverse_dynamics_by_coordinates[row][col]
            }
            Quantity::InverseDynamicsByVelocities => &self.inverse_dynamics_by_velocities[row][col],
            Quantity::InputMatrix => &self.input_matrix[row][col],
            Quantity::GeneralizedForces => &self.generalized_forces[row],
            Quantity::GeneralizedForcesByCoordinates => {
                &self.generalized_forces_by_coordinates[row][col]
            }
            Quantity::GeneralizedForcesByVelocities => {
                &self.generalized_forces_by_velocities[row][col]
            }
            Quantity::Dissipation => &self.dissipation,
            Quantity::DampingMatrix => &self.damping_matrix[row][col],
            Quantity::VisualPositions => &self.visual_positions[row][col],
        }
    }

    /// Number of points of the view.
    pub(crate) fn visual_points(&self) -> usize {
        self.visual_positions[0].len()
    }

    /// Number of coordinates.
    pub(crate) fn coordinates(&self) -> usize {
        self.gravity_vector.len()
    }
}

/// Derives M, C, G, Ṁ and ∂G/∂q from the energies of `expanded`, then checks them at
/// sample states of `model`'s domain.
pub fn derive(model: &ModelFile, expanded: Expanded) -> Result<Derived, Diagnostic> {
    let failed = |energy: Energy| {
        move |e: AlgebraError| {
            let span = match energy {
                Energy::Kinetic => model.kinetic.span,
                Energy::Potential => model.potential.span,
                Energy::Applied | Energy::Visual => model.kinetic.span,
            };
            model.error(span, format!("the derivation stopped: {e}"))
        }
    };
    let Expanded {
        mut algebra,
        coordinates,
        velocity_atoms: velocities,
        derived_values,
        kinetic,
        potential,
        inputs,
        dissipation,
        forces,
        visual_points,
        visual_kept: _,
    } = expanded;
    let alg = &mut algebra;
    let (mass_matrix, christoffel, coriolis_matrix, mass_matrix_dot) =
        kinetic_quantities(alg, &kinetic, &coordinates, &velocities)
            .map_err(failed(Energy::Kinetic))?;
    let (gravity_vector, gravity_jacobian) =
        potential_quantities(alg, &potential, &coordinates).map_err(failed(Energy::Potential))?;
    let inverse = InverseDynamics {
        mass: &mass_matrix,
        coriolis: &coriolis_matrix,
        gravity: &gravity_vector,
        coordinates: &coordinates,
        velocities: &velocities,
    };
    let (coriolis_force, inverse_dynamics, by_coordinates, by_velocities) = inverse
        .derive(alg, model)
        .map_err(failed(Energy::Kinetic))?;
    let applied = AppliedForces {
        inputs: &inputs,
        dissipation: &dissipation,
        forces: &forces,
        coordinates: &coordinates,
        velocities: &velocities,
    }
    .derive(alg, model)?;
    let derived = Derived {
        algebra,
        velocities,
        base_parameters: model.parameters.len(),
        derived_parameters: derived_values,
        mass_matrix,
        coriolis_matrix,
        christoffel,
        gravity_vector,
        mass_matrix_dot,
        gravity_jacobian,
        kinetic_energy: kinetic,
        potential_energy: potential,
        coriolis_force,
        inverse_dynamics,
        inverse_dynamics_by_coordinates: by_coordinates,
        inverse_dynamics_by_velocities: by_velocities,
        inputs: inputs.len(),
        input_matrix: applied.input_matrix,
        generalized_forces: applied.total,
        generalized_forces_by_coordinates: applied.by_coordinates,
        generalized_forces_by_velocities: applied.by_velocities,
        dissipation,
        damping_matrix: applied.damping,
        applied_forces: forces,
        coordinate_symbols: coordinates,
        velocity_symbols: applied.velocity_symbols,
        input_symbols: inputs,
        visual_positions: (0..3)
            .map(|axis| visual_points.iter().map(|p| p[axis].clone()).collect())
            .collect(),
    };
    Ok(derived)
}

type Matrix = Vec<Vec<Poly>>;

/// What the inverse dynamics is built from.
struct InverseDynamics<'a> {
    mass: &'a Matrix,
    coriolis: &'a Matrix,
    gravity: &'a [Poly],
    coordinates: &'a [crate::symbolic::SymId],
    velocities: &'a [AtomId],
}

impl InverseDynamics<'_> {
    /// C q̇, ID = M q̈ + C q̇ + G with fresh acceleration symbols, and the Jacobians of ID by
    /// q and q̇: what forward dynamics and optimal control need at any state.
    fn derive(
        &self,
        alg: &mut Algebra,
        model: &ModelFile,
    ) -> Result<(Vec<Poly>, Vec<Poly>, Matrix, Matrix), AlgebraError> {
        let n = self.coordinates.len();
        let accelerations: Vec<Poly> = model
            .coordinates
            .iter()
            .enumerate()
            .map(|(i, c)| {
                alg.symbol(&format!("{}_ddot", c.name.text), SymKind::Acceleration(i))
                    .1
            })
            .collect();
        let velocity_symbols: Vec<crate::symbolic::SymId> = self
            .velocities
            .iter()
            .map(|&a| match alg.atom(a) {
                crate::symbolic::Atom::Sym(s) => *s,
                _ => unreachable!("a velocity atom is a symbol"),
            })
            .collect();
        let mut coriolis_force = Vec::with_capacity(n);
        let mut inverse = Vec::with_capacity(n);
        for i in 0..n {
            let mut force = Poly::zero();
            let mut id = self.gravity[i].clone();
            for (j, acceleration) in accelerations.iter().enumerate() {
                let inertial = alg.mul(&self.mass[i][j], acceleration)?;
                id = alg.add(&id, &inertial)?;
                let velocity = Poly::atom(self.velocities[j]);
                let coriolis = alg.mul(&self.coriolis[i][j], &velocity)?;
                force = alg.add(&force, &coriolis)?;
            }
            id = alg.add(&id, &force)?;
            coriolis_force.push(force);
            inverse.push(id);
        }
        let mut by_coordinates = vec![vec![Poly::zero(); n]; n];
        let mut by_velocities = vec![vec![Poly::zero(); n]; n];
        for i in 0..n {
            for j in 0..n {
                by_coordinates[i][j] = alg.diff(&inverse[i], self.coordinates[j])?;
                by_velocities[i][j] = alg.diff(&inverse[i], velocity_symbols[j])?;
            }
        }
        Ok((coriolis_force, inverse, by_coordinates, by_velocities))
    }
}

/// What the generalized forces beyond C q̇ and G are built from.
struct AppliedForces<'a> {
    inputs: &'a [SymId],
    dissipation: &'a Poly,
    /// Per force of the model file, then per shorthand input.
    forces: &'a [Vec<Poly>],
    coordinates: &'a [SymId],
    velocities: &'a [AtomId],
}

/// τ, B, R and the Jacobians of τ.
struct AppliedQuantities {
    total: Vec<Poly>,
    input_matrix: Matrix,
    damping: Matrix,
    by_coordinates: Matrix,
    by_velocities: Matrix,
    velocity_symbols: Vec<SymId>,
}

impl AppliedForces<'_> {
    /// τ = Σ Q − ∂D/∂q̇ and B = ∂τ/∂u; refuses a force that is not affine in the inputs
    /// with B(q) free of velocities, and an input no force uses.
    fn derive(
        &self,
        alg: &mut Algebra,
        model: &ModelFile,
    ) -> Result<AppliedQuantities, Diagnostic> {
        let n = self.coordinates.len();
        let m = self.inputs.len();
        let failed = |span: crate::diagnostic::Span| {
            move |e: AlgebraError| model.error(span, format!("the derivation stopped: {e}"))
        };
        let velocity_symbols: Vec<SymId> = self
            .velocities
            .iter()
            .map(|&a| match alg.atom(a) {
                crate::symbolic::Atom::Sym(s) => *s,
                _ => unreachable!("a velocity atom is a symbol"),
            })
            .collect();
        let inputs = self.inputs;
        let moving_or_driven = |s: SymId| velocity_symbols.contains(&s) || inputs.contains(&s);
        for (f, force) in self.forces.iter().enumerate() {
            // shorthand inputs come after the file's forces and are affine by construction
            let Some(declared) = model.forces.get(f) else {
                break;
            };
            let span = declared.value().span;
            for (j, &u) in inputs.iter().enumerate() {
                for q in force {
                    let b = alg.diff(q, u).map_err(failed(span))?;
                    if alg.depends_on(&b, &moving_or_driven) {
                        let name = model.input_names()[j];
                        return Err(model.error(
                            span,
                            format!(
                                "force `{}` is not affine in the inputs with an input map B(q): its factor of `{name}`, `{}`, depends on velocities or inputs",
                                declared.name.text,
                                alg.display(&b)
                            ),
                        ));
                    }
                }
            }
        }
        let damping = hessian_of_quadratic_form(self.dissipation, self.velocities);
        let span = model
            .dissipation
            .as_ref()
            .map_or(model.kinetic.span, |d| d.span);
        let mut total = vec![Poly::zero(); n];
        for (i, t) in total.iter_mut().enumerate() {
            for force in self.forces {
                *t = alg.add(t, &force[i]).map_err(failed(span))?;
            }
            // −∂D/∂q̇_i = −Σ_j R_ij q̇_j
            for (r, &v) in damping[i].iter().zip(self.velocities) {
                let term = alg.mul(r, &Poly::atom(v)).map_err(failed(span))?;
                *t = alg.sub(t, &term).map_err(failed(span))?;
            }
        }
        let mut input_matrix = vec![vec![Poly::zero(); m]; n];
        for (j, &u) in inputs.iter().enumerate() {
            for i in 0..n {
                input_matrix[i][j] = alg.diff(&total[i], u).map_err(failed(span))?;
            }
            if input_matrix.iter().all(|row| row[j].is_zero()) {
                return Err(model.error(
                    input_span(model, j),
                    format!(
                        "input `{}` is used nowhere: no force of [forces] depends on it",
                        model.input_names()[j]
                    ),
                ));
            }
        }
        let mut by_coordinates = vec![vec![Poly::zero(); n]; n];
        let mut by_velocities = vec![vec![Poly::zero(); n]; n];
        for i in 0..n {
            for j in 0..n {
                by_coordinates[i][j] = alg
                    .diff(&total[i], self.coordinates[j])
                    .map_err(failed(span))?;
                by_velocities[i][j] = alg
                    .diff(&total[i], velocity_symbols[j])
                    .map_err(failed(span))?;
            }
        }
        Ok(AppliedQuantities {
            total,
            input_matrix,
            damping,
            by_coordinates,
            by_velocities,
            velocity_symbols,
        })
    }
}

/// The symmetric matrix A of a quadratic form ½ q̇ᵀ A q̇ in the velocities, read off its
/// coefficients: A_ii is twice the coefficient of q̇_i², A_ij that of q̇_i q̇_j. This equals
/// the Hessian by q̇ exactly and costs no differentiation.
fn hessian_of_quadratic_form(form: &Poly, vel: &[AtomId]) -> Matrix {
    let n = vel.len();
    let mut matrix = vec![vec![Poly::zero(); n]; n];
    for (i, &vi) in vel.iter().enumerate() {
        for (j, &vj) in vel.iter().enumerate().skip(i) {
            let pair = Monomial::from_pairs(vec![(vi, 1), (vj, 1)]);
            let c = form.coefficient_of(vel, &pair);
            let entry = if i == j { c.scale(&Coef::from(2)) } else { c };
            matrix[j][i] = entry.clone();
            matrix[i][j] = entry;
        }
    }
    matrix
}

/// M, the Christoffel symbols, C and Ṁ from T.
fn kinetic_quantities(
    alg: &mut Algebra,
    kinetic: &Poly,
    coordinates: &[crate::symbolic::SymId],
    vel: &[AtomId],
) -> Result<(Matrix, Vec<Matrix>, Matrix, Matrix), AlgebraError> {
    let n = coordinates.len();
    let half = ratio(1, 2);

    let mass = hessian_of_quadratic_form(kinetic, vel);

    // dm[i][j][k] = ∂M_ij/∂q_k, computed for i ≤ j and mirrored.
    let mut dm = vec![vec![vec![Poly::zero(); n]; n]; n];
    for i in 0..n {
        for j in i..n {
            for (k, &coordinate) in coordinates.iter().enumerate() {
                let d = alg.diff(&mass[i][j], coordinate)?;
                dm[j][i][k] = d.clone();
                dm[i][j][k] = d;
            }
        }
    }

    let velocity = |k: usize| Poly::atom(vel[k]);
    // Γ_ijk = ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i), symmetric in j and k.
    let mut christoffel = vec![vec![vec![Poly::zero(); n]; n]; n];
    #[allow(clippy::needless_range_loop)] // three indices into one tensor read clearer as i, j, k
    for i in 0..n {
        for j in 0..n {
            for k in j..n {
                let sum = alg.add(&dm[i][j][k], &dm[i][k][j])?;
                let gamma = alg.sub(&sum, &dm[j][k][i])?.scale(&half);
                christoffel[i][k][j] = gamma.clone();
                christoffel[i][j][k] = gamma;
            }
        }
    }
    let mut coriolis = vec![vec![Poly::zero(); n]; n];
    #[allow(clippy::needless_range_loop)]
    for i in 0..n {
        for j in 0..n {
            let mut c = Poly::zero();
            for k in 0..n {
                let gamma = &christoffel[i][j][k];
                if !gamma.is_zero() {
                    let term = alg.mul(gamma, &velocity(k))?;
                    c = alg.add(&c, &term)?;
                }
            }
            coriolis[i][j] = c;
        }
    }

    let mut mass_dot = vec![vec![Poly::zero(); n]; n];
    for i in 0..n {
        for j in i..n {
            let mut acc = Poly::zero();
            for (k, d) in dm[i][j].iter().enumerate() {
                if !d.is_zero() {
                    let term = alg.mul(d, &velocity(k))?;
                    acc = alg.add(&acc, &term)?;
                }
            }
            mass_dot[j][i] = acc.clone();
            mass_dot[i][j] = acc;
        }
    }
    Ok((mass, christoffel, coriolis, mass_dot))
}

/// G and ∂G/∂q from V.
fn potential_quantities(
    alg: &mut Algebra,
    potential: &Poly,
    coordinates: &[crate::symbolic::SymId],
) -> Result<(Vec<Poly>, Matrix), AlgebraError> {
    let n = coordinates.len();
    let mut gravity = Vec::with_capacity(n);
    for &coordinate in coordinates {
        gravity.push(alg.diff(potential, coordinate)?);
    }
    let mut gravity_jacobian = vec![vec![Poly::zero(); n]; n];
    for (i, g) in gravity.iter().enumerate() {
        for (j, &coordinate) in coordinates.iter().enumerate().skip(i) {
            let d = alg.diff(g, coordinate)?;
            gravity_jacobian[j][i] = d.clone();
            gravity_jacobian[i][j] = d;
        }
    }
    Ok((gravity, gravity_jacobian))
}

/// The fractional golden ratio: the step of the additive recurrences that spread the
/// sample states and their velocities, so no two coordinates move together.
const PHI: f64 = 0.618_033_988_749_894_9;

/// How many states of the domain the physics is checked at.
const SAMPLE_STATES: usize = 8;

/// Coordinates of sample state `s` (of [`SAMPLE_STATES`]): strictly inside each domain,
/// spread by a low-discrepancy sequence so no two coordinates move together.
pub(crate) fn sample_state(domains: &[&Domain], s: usize) -> Vec<f64> {
    // additive recurrence with the golden ratio, a different phase per coordinate
    domains
        .iter()
        .enumerate()
        .map(|(i, d)| {
            let u = (0.5 + PHI * (s + 1) as f64 + 0.414_213_562_373_095 * i as f64).fract();
            let inside = 0.05 + 0.9 * u;
            match (d.lower, d.upper) {
                (Some(lo), Some(hi)) => lo + (hi - lo) * inside,
                (Some(lo), None) => lo + 0.1 + 2.0 * inside,
                (None, Some(hi)) => hi - 0.1 - 2.0 * inside,
                (None, None) => 2.0 * inside - 1.0,
            }
        })
        .collect()
}

/// The quantities the generated code computes, each checked to be finite at every sample
/// state, at rest and moving, in this order (so the first failure reported is the one
/// closest to its cause).
const CHECKED: &[Quantity] = &[
    Quantity::KineticEnergy,
    Quantity::MassMatrix,
    Quantity::MassMatrixDot,
    Quantity::CoriolisMatrix,
    Quantity::PotentialEnergy,
    Quantity::GravityVector,
    Quantity::GravityJacobian,
    Quantity::InverseDynamicsByCoordinates,
    Quantity::InverseDynamicsByVelocities,
    Quantity::Dissipation,
    Quantity::DampingMatrix,
    Quantity::InputMatrix,
    Quantity::GeneralizedForces,
    Quantity::GeneralizedForcesByCoordinates,
    Quantity::GeneralizedForcesByVelocities,
    Quantity::VisualPositions,
];

/// One state the physics is checked at: q, q̇, q̈ and u.
struct SampleState {
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    u: Vec<f64>,
}

impl SampleState {
    /// Sample `s`, moving or at rest (q̇ = 0: drag and friction laws are most often
    /// singular there, and equilibria are where a model is linearised).
    fn new(model: &ModelFile, domains: &[&Domain], s: usize, moving: bool) -> SampleState {
        let q = sample_state(domains, s);
        let n = q.len();
        // velocities and accelerations of either sign and unequal sizes, so that no
        // velocity-dependent term cancels by symmetry
        let wave = |k: usize, phase: f64| {
            let u = (0.5 + PHI * (s + 1) as f64 + phase * k as f64).fract();
            2.0 * u - 1.0
        };
        let qd = if moving {
            (0..n)
                .map(|i| wave(i, std::f64::consts::FRAC_1_SQRT_2))
                .collect()
        } else {
            vec![0.0; n]
        };
        let qdd = (0..n).map(|i| wave(i, 0.302_775_637)).collect();
        let u = model
            .input_names()
            .iter()
            .enumerate()
            .map(|(k, _)| {
                let x = 0.5 + 0.5 * wave(k, 0.236_067_977);
                let decl = model.inputs.get(k);
                match (decl.and_then(|d| d.min), decl.and_then(|d| d.max)) {
                    (Some(lo), Some(hi)) => lo + (hi - lo) * x,
                    (Some(lo), None) => lo + x,
                    (None, Some(hi)) => hi - x,
                    (None, None) => 2.0 * x - 1.0,
                }
            })
            .collect();
        SampleState { q, qd, qdd, u }
    }

    /// How diagnostics show it.
    fn shown(&self, model: &ModelFile) -> String {
        let mut out = format!("q = ({})", shown(model, &self.q));
        if self.qd.iter().all(|&v| v == 0.0) {
            out.push_str(" at rest");
        } else {
            out.push_str(&format!(", q̇ = ({})", numbers(&self.qd)));
        }
        if !self.u.is_empty() {
            let inputs: Vec<String> = model
                .input_names()
                .iter()
                .zip(&self.u)
                .map(|(name, v)| format!("{name} = {v:.4}"))
                .collect();
            out.push_str(&format!(", u = ({})", inputs.join(", ")));
        }
        out
    }
}

/// Refuses a model, with the default parameters, whose generated quantities are not all
/// finite at every sample state (at rest and moving), whose M is not positive definite at
/// one, whose D is not positive semidefinite at one, or whose inputs cannot be told apart
/// at one. Run after the simplify stage, so that a constant beyond `f64` is named there,
/// as the constant it is, before it shows here as an infinite value.
pub fn check_at_sample_states(model: &ModelFile, d: &mut Derived) -> Result<(), Diagnostic> {
    let domains: Vec<&Domain> = model.coordinates.iter().map(|c| &c.domain).collect();
    for s in 0..SAMPLE_STATES {
        for moving in [false, true] {
            let state = SampleState::new(model, &domains, s, moving);
            check_finite(model, d, &state)?;
        }
    }
    let mut first_bad_mass: Option<(Vec<f64>, &'static str)> = None;
    for s in 0..SAMPLE_STATES {
        let state = SampleState::new(model, &domains, s, false);
        let q = &state.q;
        let mut evaluator = Evaluator::new(&d.algebra, symbol_values(model, d, &state));
        let mass = values(&mut evaluator, &d.mass_matrix);
        if let Some(why) = not_positive_definite(&mass) {
            first_bad_mass.get_or_insert((q.clone(), why));
            continue;
        }
        let damping = values(&mut evaluator, &d.damping_matrix);
        if model.dissipation.is_some() && not_positive_semidefinite(&damping) {
            return Err(model.error(
                model.dissipation.as_ref().map_or(model.kinetic.span, |e| e.span),
                format!(
                    "D is not positive semidefinite in the velocities at q = ({}) with the default parameters: it would feed energy in instead of dissipating it",
                    shown(model, q)
                ),
            ));
        }
        let input = values(&mut evaluator, &d.input_matrix);
        if let Some(dependent) = dependent_column(&input) {
            let names = model.input_names();
            let (j, why) = match dependent {
                DependentColumn::Zero(j) => (
                    j,
                    "is zero there, so the input has no effect on the motion".to_owned(),
                ),
                DependentColumn::Combination(j) => (
                    j,
                    format!(
                        "is a combination of the columns of {} there, so the inputs cannot be told apart by their effect",
                        names[..j]
                            .iter()
                            .map(|n| format!("`{n}`"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                ),
            };
            return Err(model.error(
                input_span(model, j),
                format!(
                    "ambiguous actuation: the input map's column of `{}` at q = ({}) {why}",
                    names[j],
                    shown(model, q)
                ),
            ));
        }
    }
    if let Some((q, why)) = first_bad_mass {
        return Err(model.error(
            model.kinetic.span,
            format!(
                "M is {why} at q = ({}) with the default parameters, so T is not a positive definite quadratic form there; give every coordinate inertia, or narrow the domains",
                shown(model, &q)
            ),
        ));
    }
    Ok(())
}

/// The first entry of [`CHECKED`] that is not finite at `state`, reported where it comes
/// from in the model file.
fn check_finite(model: &ModelFile, d: &mut Derived, state: &SampleState) -> Result<(), Diagnostic> {
    let n = d.coordinates();
    let values = symbol_values(model, d, state);
    let mut evaluator = Evaluator::new(&d.algebra, values.clone());
    let mut bad = None;
    'search: for &quantity in CHECKED {
        let (rows, cols) = match quantity.shape() {
            Shape::Scalar => (1, 1),
            Shape::Vector => (n, 1),
            Shape::Symmetric | Shape::Square => (n, n),
            Shape::InputColumns => (n, d.inputs),
            Shape::Points => (3, d.visual_points()),
        };
        for row in 0..rows {
            for col in 0..cols {
                let v = evaluator.poly(d.entry(quantity, row, col));
                if !v.is_finite() {
                    bad = Some((quantity, row, col, v));
                    break 'search;
                }
            }
        }
    }
    let Some((quantity, row, col, value)) = bad else {
        return Ok(());
    };
    let entry = match quantity.shape() {
        Shape::Scalar => String::new(),
        Shape::Vector => format!("[{row}]"),
        Shape::Points => format!(" (its {})", ["x", "y", "z"][row]),
        _ => format!("[{row}][{col}]"),
    };
    let what = if value.is_nan() {
        "not a real number"
    } else {
        "infinite"
    };
    let (span, source) = source_of(model, d, quantity, row, col, &values);
    Err(model.error(
        span,
        format!(
            "{}{entry} is {what} at {} with the default parameters{source}; the generated code would return it as a result (a square root or power of a negative number, a division by zero, or a value beyond f64?)",
            quantity.symbol(),
            state.shown(model),
        ),
    ))
}

/// Where a quantity that is not finite comes from: T, V, D, or the first force whose own
/// contribution (or its derivative, for the Jacobians of τ) is not finite there.
fn source_of(
    model: &ModelFile,
    d: &mut Derived,
    quantity: Quantity,
    row: usize,
    col: usize,
    values: &[f64],
) -> (crate::diagnostic::Span, String) {
    match quantity.energy() {
        Energy::Kinetic => return (model.kinetic.span, String::new()),
        Energy::Potential => return (model.potential.span, String::new()),
        Energy::Visual => {
            let point = &model.visual.points[col];
            let from = format!(" (point `{}` of [visual])", point.name.text);
            return (point.position.span, from);
        }
        Energy::Applied => {}
    }
    let dissipation = |model: &ModelFile, from: &str| {
        model
            .dissipation
            .as_ref()
            .map(|e| (e.span, from.to_owned()))
    };
    if matches!(quantity, Quantity::Dissipation | Quantity::DampingMatrix)
        && let Some(found) = dissipation(model, "")
    {
        return found;
    }
    let by = match quantity {
        Quantity::GeneralizedForcesByCoordinates => Some(d.coordinate_symbols[col]),
        Quantity::GeneralizedForcesByVelocities => Some(d.velocity_symbols[col]),
        Quantity::InputMatrix => Some(d.input_symbols[col]),
        _ => None,
    };
    for (f, declared) in model.forces.iter().enumerate() {
        let q = d.applied_forces[f][row].clone();
        let contribution = match by {
            Some(s) => d.algebra.diff(&q, s).unwrap_or(q),
            None => q,
        };
        if !Evaluator::new(&d.algebra, values.to_vec())
            .poly(&contribution)
            .is_finite()
        {
            return (
                declared.value().span,
                format!(" (from force `{}`)", declared.name.text),
            );
        }
    }
    dissipation(model, " (from D)").unwrap_or((applied_span(model), String::new()))
}

/// Where a diagnostic about D or the applied forces points when nothing more precise is
/// known: D, else the first force.
pub(crate) fn applied_span(model: &ModelFile) -> crate::diagnostic::Span {
    model
        .dissipation
        .as_ref()
        .or(model.forces.first().map(|f| f.value()))
        .map_or(model.kinetic.span, |e| e.span)
}

fn numbers(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:.4}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The entries of a matrix of polynomials at the evaluator's point.
fn values(evaluator: &mut Evaluator, matrix: &Matrix) -> Vec<Vec<f64>> {
    matrix
        .iter()
        .map(|row| row.iter().map(|p| evaluator.poly(p)).collect())
        .collect()
}

/// Where input `j` is declared; T for the `actuated = true` shorthand, which declares none.
fn input_span(model: &ModelFile, j: usize) -> crate::diagnostic::Span {
    model
        .inputs
        .get(j)
        .map_or(model.kinetic.span, |i| i.name.span)
}

fn shown(model: &ModelFile, q: &[f64]) -> String {
    let state: Vec<String> = model
        .coordinates
        .iter()
        .zip(q)
        .map(|(c, v)| format!("{} = {v:.4}", c.name.text))
        .collect();
    state.join(", ")
}

/// Whether the symmetric `m` has a negative eigenvalue beyond rounding: Cholesky of `m`
/// shifted by a tolerance relative to its largest diagonal entry.
fn not_positive_semidefinite(m: &[Vec<f64>]) -> bool {
    let scale = (0..m.len()).map(|i| m[i][i].abs()).fold(0.0, f64::max);
    let shift = 1e-9 * scale.max(f64::MIN_POSITIVE);
    let shifted: Vec<Vec<f64>> = m
        .iter()
        .enumerate()
        .map(|(i, row)| {
            row.iter()
                .enumerate()
                .map(|(j, &x)| if i == j { x + shift } else { x })
                .collect()
        })
        .collect();
    not_positive_definite(&shifted) == Some("indefinite")
}

/// A column of B that adds nothing to the columns before it.
enum DependentColumn {
    /// Column j is zero.
    Zero(usize),
    /// Column j is a linear combination of the columns before it.
    Combination(usize),
}

/// The first column of `b` (rows of a matrix, all entries finite) that is zero or a linear
/// combination of the columns before it, by Gram–Schmidt with a tolerance relative to the
/// column's own norm.
fn dependent_column(b: &[Vec<f64>]) -> Option<DependentColumn> {
    let columns = b.first().map_or(0, Vec::len);
    let mut basis: Vec<Vec<f64>> = Vec::new();
    for j in 0..columns {
        let mut v: Vec<f64> = b.iter().map(|row| row[j]).collect();
        let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm == 0.0 {
            return Some(DependentColumn::Zero(j));
        }
        for e in &basis {
            let p: f64 = v.iter().zip(e).map(|(a, b)| a * b).sum();
            v.iter_mut().zip(e).for_each(|(a, b)| *a -= p * b);
        }
        let rest = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        if rest <= 1e-9 * norm {
            return Some(DependentColumn::Combination(j));
        }
        basis.push(v.iter().map(|x| x / rest).collect());
    }
    None
}

/// The value of every symbol of `d`'s algebra at `state` with the default parameters.
fn symbol_values(model: &ModelFile, d: &Derived, state: &SampleState) -> Vec<f64> {
    let alg = &d.algebra;
    let base: Vec<f64> = model.parameters.iter().map(|p| p.value).collect();
    let mut parameters = base.clone();
    let mut values = Vec::new();
    let fill = |values: &mut Vec<f64>, parameters: &[f64]| {
        let count = alg.symbol_count();
        values.clear();
        values.extend(
            (0..count).map(|i| match alg.sym(crate::symbolic::SymId(i as u32)).kind {
                SymKind::Coordinate(k) => state.q[k],
                SymKind::Velocity(k) => state.qd[k],
                SymKind::Acceleration(k) => state.qdd[k],
                SymKind::Input(k) => state.u[k],
                SymKind::Parameter(k) => parameters.get(k).copied().unwrap_or(f64::NAN),
                SymKind::Pi => std::f64::consts::PI,
                SymKind::Local => 0.0,
            }),
        );
    };
    // derived parameters in order, each from the ones before
    for value in &d.derived_parameters {
        fill(&mut values, &parameters);
        let v = Evaluator::new(alg, values.clone()).poly(value);
        parameters.push(v);
    }
    fill(&mut values, &parameters);
    values
}

/// Why the symmetric matrix `m` is not positive definite, if it is not: Cholesky with a
/// pivot tolerance relative to the largest diagonal entry.
fn not_positive_definite(m: &[Vec<f64>]) -> Option<&'static str> {
    let n = m.len();
    if m.iter().flatten().any(|x| !x.is_finite()) {
        return Some("not a real matrix");
    }
    let scale = (0..n).map(|i| m[i][i].abs()).fold(0.0, f64::max);
    let mut l = vec![vec![0.0; n]; n];
    for j in 0..n {
        let pivot = m[j][j] - (0..j).map(|k| l[j][k] * l[j][k]).sum::<f64>();
        if pivot.is_nan() || pivot <= 1e-12 * scale || scale == 0.0 {
            return Some(if pivot < -1e-12 * scale {
                "indefinite"
            } else {
                "singular"
            });
        }
        l[j][j] = pivot.sqrt();
        for i in j + 1..n {
            let s = m[i][j] - (0..j).map(|k| l[i][k] * l[j][k]).sum::<f64>();
            l[i][j] = s / l[j][j];
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positive_definiteness() {
        assert_eq!(
            not_positive_definite(&[vec![2.0, 1.0], vec![1.0, 2.0]]),
            None
        );
        assert_eq!(
            not_positive_definite(&[vec![1.0, 1.0], vec![1.0, 1.0]]),
            Some("singular")
        );
        assert_eq!(
            not_positive_definite(&[vec![1.0, 2.0], vec![2.0, 1.0]]),
            Some("indefinite")
        );
        assert_eq!(
            not_positive_definite(&[vec![f64::NAN]]),
            Some("not a real matrix")
        );
    }

    #[test]
    fn sample_states_stay_strictly_inside_their_domains() {
        let domains = [
            Domain {
                lower: Some(-1.5),
                upper: Some(1.5),
                ..Domain::default()
            },
            Domain {
                lower: Some(0.0),
                lower_inclusive: true,
                ..Domain::default()
            },
            Domain {
                upper: Some(2.0),
                ..Domain::default()
            },
        ];
        let refs: Vec<&Domain> = domains.iter().collect();
        for s in 0..SAMPLE_STATES {
            let q = sample_state(&refs, s);
            assert!(
                q[0] > -1.5 && q[0] < 1.5 && q[1] > 0.0 && q[2] < 2.0,
                "{q:?}"
            );
        }
    }
}
