//! The runtime every generated model plugs into: one trait, its metadata types, forward
//! dynamics, and an object-safe `f64` view for registries and command-line tools.

use nalgebra::{DMatrix, DVector, RealField, SMatrix, SVector, SimdRealField};
use std::fmt;
use std::marker::PhantomData;

/// An `f64` constant as the scalar type (exact for `f64`, the real part for duals).
#[inline(always)]
pub fn lit<Real: SimdRealField>(value: f64) -> Real {
    nalgebra::convert(value)
}

/// √max(x, 0): the value of the model language's `norm` and of `sqrt` of a sum of squares,
/// which rounding can leave slightly below zero.
#[doc(hidden)]
#[inline(always)]
pub fn root_of_squares<Real: SimdRealField + Copy>(x: Real) -> Real {
    x.simd_max(Real::zero()).simd_sqrt()
}

/// 1/√x for x > 0 and 0 otherwise: the derivative factor of [`root_of_squares`], so that
/// the derivative of a norm is the subgradient 0 where the vector vanishes instead of NaN.
#[doc(hidden)]
#[inline(always)]
pub fn reciprocal_root_of_squares<Real: SimdRealField + Copy>(x: Real) -> Real {
    let positive = x.simd_gt(Real::zero());
    // the reciprocal of a lane that is not positive is discarded, whatever it is
    let safe = x.select(positive, Real::one());
    (Real::one() / safe.simd_sqrt()).select(positive, Real::zero())
}

/// A matrix of zeros, built as an array: nalgebra's `zeros()` fills through an iterator,
/// which the compiler reduces to plain stores for `f64` but not for SIMD lanes, where it
/// costs a stack round trip per entry.
#[inline(always)]
pub fn zeros<Real: SimdRealField + Copy, const R: usize, const C: usize>() -> SMatrix<Real, R, C> {
    SMatrix::from_data(nalgebra::ArrayStorage([[Real::zero(); R]; C]))
}

/// The interval a coordinate must stay in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    /// Lower bound, if any.
    pub lower: Option<f64>,
    /// Upper bound, if any.
    pub upper: Option<f64>,
    /// Whether the lower bound itself is valid.
    pub lower_inclusive: bool,
    /// Whether the upper bound itself is valid.
    pub upper_inclusive: bool,
    /// The condition as written in the model file.
    pub text: &'static str,
}

impl Interval {
    /// Whether `x` is inside.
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

/// A generalized coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoordinateInfo {
    /// Name in the model file.
    pub name: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Meaning.
    pub doc: &'static str,
    /// Whether a generalized force acts on it.
    pub actuated: bool,
    /// Valid range.
    pub domain: Interval,
}

/// A model parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterInfo {
    /// Name in the model file.
    pub name: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Meaning and source.
    pub doc: &'static str,
    /// The source's value.
    pub default: f64,
}

/// An input u_k: what drives the model through its generalized forces τ = B(q) u + ….
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputInfo {
    /// Name in the model file (for `actuated = true`, the coordinate's).
    pub name: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Meaning.
    pub doc: &'static str,
    /// Lower bound, if the model gives one.
    pub min: Option<f64>,
    /// Upper bound, if the model gives one.
    pub max: Option<f64>,
    /// The coordinate this input drives alone with unit gain (its column of B is the
    /// constant e_i), if it does: what a law written for forces on coordinates needs.
    pub acts_on: Option<usize>,
}

/// Why a state or an evaluation was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    /// A coordinate is outside its domain (or not finite).
    OutsideDomain {
        /// Coordinate name.
        coordinate: &'static str,
        /// Its value.
        value: f64,
        /// The domain as written.
        domain: &'static str,
    },
    /// M(q) is not positive definite (its Cholesky factorisation fails) or not finite at
    /// this state, so q̈ is undefined.
    MassMatrixNotPositiveDefinite,
    /// A quantity other than M is infinite or NaN at this state, typically an overflow from
    /// huge velocities, parameters or forces, so q̈ is undefined.
    NotFinite {
        /// The quantity, as written in the equations: `"C q̇"`, `"G"`, `"τ"`, `"τ − C q̇ − G"`
        /// (each term finite, their sum not) or `"q̈"` (the solve with M overflows).
        quantity: &'static str,
    },
    /// A slice had the wrong length.
    WrongLength {
        /// What was given.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Given length.
        found: usize,
    },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::OutsideDomain {
                coordinate,
                value,
                domain,
            } => {
                write!(
                    f,
                    "coordinate `{coordinate}` = {value} is outside its domain `{domain}`"
                )
            }
            ModelError::MassMatrixNotPositiveDefinite => {
                write!(f, "the mass matrix is not positive definite at this state")
            }
            ModelError::NotFinite { quantity } => {
                write!(
                    f,
                    "{quantity} is not finite (overflow or NaN) at this state"
                )
            }
            ModelError::WrongLength {
                what,
                expected,
                found,
            } => {
                write!(f, "expected {expected} values for {what}, found {found}")
            }
        }
    }
}

impl std::error::Error for ModelError {}

/// A Lagrangian model with `N` generalized coordinates:
/// `M(q) q̈ + C(q, q̇) q̇ + G(q) = τ`, with C in Christoffel form (Ṁ − 2C skew-symmetric).
///
/// Every function is generic over the scalar, so `f32`, `f64`, dual numbers and SIMD lanes
/// ([`crate::batch`]) work; forward dynamics and what needs a comparison, over `RealField`.
pub trait LagrangianModel<const N: usize> {
    /// The parameter struct, generic over the scalar.
    type Params<Real: SimdRealField + Copy>: Clone + fmt::Debug;

    /// Model id: the model file's stem.
    const ID: &'static str;
    /// Rust type name.
    const NAME: &'static str;
    /// One-line title.
    const TITLE: &'static str;
    /// Paper and equations the model follows.
    const SOURCE: &'static str;
    /// The coordinates, in order (`N` of them).
    const COORDINATES: &'static [CoordinateInfo];
    /// The parameters, in order.
    const PARAMETERS: &'static [ParameterInfo];
    /// The inputs u, in order.
    const INPUTS: &'static [InputInfo];
    /// Which entries of the Cholesky factor of M can be nonzero (`[i][j]`, symmetric): the
    /// structure of M with its fill-in, known when the model is generated.
    const CHOLESKY_PATTERN: [[bool; N]; N];

    /// Parameters from values in [`Self::PARAMETERS`] order; `None` on a length mismatch.
    fn params_from_values<Real: SimdRealField + Copy>(
        values: &[Real],
    ) -> Option<Self::Params<Real>>;
    /// Parameter values in [`Self::PARAMETERS`] order.
    fn params_values<Real: SimdRealField + Copy>(params: &Self::Params<Real>) -> Vec<Real>;

    /// Mass matrix M(q), symmetric positive definite inside the domain.
    fn mass_matrix<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
    ) -> SMatrix<Real, N, N>;
    /// Coriolis/centrifugal matrix C(q, q̇) from Christoffel symbols of the first kind.
    fn coriolis_matrix<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
    ) -> SMatrix<Real, N, N>;
    /// Gravity vector G(q) = ∂V/∂q.
    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
    ) -> SVector<Real, N>;
    /// Ṁ(q, q̇) = Σ_k ∂M/∂q_k q̇_k.
    fn mass_matrix_dot<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
    ) -> SMatrix<Real, N, N>;
    /// (M, C, G) in one pass that shares every sin, cos and subexpression: what
    /// simulation needs per step.
    #[allow(clippy::type_complexity)]
    fn mass_coriolis_gravity<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
    ) -> (SMatrix<Real, N, N>, SMatrix<Real, N, N>, SVector<Real, N>);
    /// (M, C q̇, G) in one pass: what forward dynamics needs, without forming C.
    #[allow(clippy::type_complexity)]
    fn mass_coriolis_force_gravity<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
    ) -> (SMatrix<Real, N, N>, SVector<Real, N>, SVector<Real, N>);
    /// ∂G/∂q = ∂²V/∂q² (symmetric), for linearisation.
    fn gravity_jacobian<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
    ) -> SMatrix<Real, N, N>;
    /// Kinetic energy T(q, q̇).
    fn kinetic_energy<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
    ) -> Real;
    /// Potential energy V(q).
    fn potential_energy<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
    ) -> Real;
    /// Inverse dynamics τ = ID(q, q̇, q̈) = M(q) q̈ + C(q, q̇) q̇ + G(q).
    fn inverse_dynamics<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
        qdd: &SVector<Real, N>,
    ) -> SVector<Real, N>;
    /// (∂ID/∂q, ∂ID/∂q̇) at any state, in one pass; row i is the derivative of τ_i.
    #[allow(clippy::type_complexity)]
    fn inverse_dynamics_derivatives<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
        qdd: &SVector<Real, N>,
    ) -> (SMatrix<Real, N, N>, SMatrix<Real, N, N>);

    /// B(q) = ∂τ/∂u (N × number of inputs): how the inputs enter the generalized forces.
    fn input_matrix<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
    ) -> DMatrix<Real>;
    /// τ(q, q̇, u) = B(q) u + Q(q, q̇) − ∂D/∂q̇: every generalized force but C q̇ and G (the
    /// inputs, the applied forces and dissipation); an error when u has not one value per input.
    fn generalized_forces<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
        u: &[Real],
    ) -> Result<SVector<Real, N>, ModelError>;
    /// (∂τ/∂q, ∂τ/∂q̇) of [`Self::generalized_forces`] in one pass.
    #[allow(clippy::type_complexity)]
    fn generalized_forces_derivatives<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
        u: &[Real],
    ) -> Result<(SMatrix<Real, N, N>, SMatrix<Real, N, N>), ModelError>;
    /// The Rayleigh dissipation function D(q, q̇) (zero for a model without one).
    fn dissipation<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
    ) -> Real;
    /// R(q) = ∂²D/∂q̇², symmetric positive semidefinite: D = ½ q̇ᵀ R q̇.
    fn damping_matrix<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
    ) -> SMatrix<Real, N, N>;

    /// The parameters with the source's values.
    fn default_params() -> Self::Params<f64> {
        let values: Vec<f64> = Self::PARAMETERS.iter().map(|p| p.default).collect();
        Self::params_from_values(&values).expect("one default per parameter")
    }

    /// Coordinate names, in order.
    fn coordinate_names() -> [&'static str; N] {
        std::array::from_fn(|i| Self::COORDINATES[i].name)
    }

    /// Input names, in order.
    fn input_names() -> Vec<&'static str> {
        Self::INPUTS.iter().map(|i| i.name).collect()
    }

    /// Forward dynamics under the inputs: M q̈ = B(q) u + Q(q, q̇) − ∂D/∂q̇ − C q̇ − G.
    fn forward_dynamics_from_inputs<Real: RealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
        u: &[Real],
    ) -> Result<SVector<Real, N>, ModelError> {
        let tau = Self::generalized_forces(params, q, qd, u)?;
        Self::forward_dynamics(params, q, qd, &tau)
    }

    /// Checks that every coordinate of `q` is inside its domain.
    fn check_domain(q: &SVector<f64, N>) -> Result<(), ModelError> {
        for (info, &value) in Self::COORDINATES.iter().zip(q.iter()) {
            if !info.domain.contains(value) {
                return Err(ModelError::OutsideDomain {
                    coordinate: info.name,
                    value,
                    domain: if info.domain.text.is_empty() {
                        "finite"
                    } else {
                        info.domain.text
                    },
                });
            }
        }
        Ok(())
    }

    /// q̈ and its derivatives at any state: ∂q̈/∂q = −M⁻¹ ∂ID/∂q and ∂q̈/∂q̇ = −M⁻¹ ∂ID/∂q̇,
    /// both at the acceleration q̈ itself, and ∂q̈/∂τ = M⁻¹ as M's factor. Generated as one
    /// pass: (M, C q̇, G), the solve for q̈ ([`solve_accelerations`]), then the derivatives of
    /// the inverse dynamics at that q̈, sharing every sin, cos and subexpression.
    fn forward_dynamics_derivatives<Real: RealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
        tau: &SVector<Real, N>,
    ) -> Result<ForwardDynamicsDerivatives<Real, N>, ModelError>;

    /// The generalized forces at (q, q̇, u) with their derivatives by q, q̇ and u.
    fn generalized_forces_with_derivatives(
        params: &Self::Params<f64>,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        u: &[f64],
    ) -> Result<ForceDerivatives<N>, ModelError> {
        let forces = Self::generalized_forces(params, q, qd, u)?;
        let (by_coordinates, by_velocities) =
            Self::generalized_forces_derivatives(params, q, qd, u)?;
        Ok(ForceDerivatives {
            forces,
            by_coordinates,
            by_velocities,
            by_inputs: Self::input_matrix(params, q),
        })
    }

    /// A = ∂f/∂x and B = ∂f/∂u of ẋ = f(x, u) = [q̇; q̈(q, q̇, τ(q, q̇, u))] at any
    /// (q, q̇, u), exactly, from [`Self::forward_dynamics_derivatives`] and the derivatives
    /// of the generalized forces.
    fn linearize(
        params: &Self::Params<f64>,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        u: &DVector<f64>,
    ) -> Result<Linearization, ModelError> {
        let forces = Self::generalized_forces_with_derivatives(params, q, qd, u.as_slice())?;
        let d = Self::forward_dynamics_derivatives(params, q, qd, &forces.forces)?;
        let (a, b) = d.state_space(&forces);
        Ok(Linearization {
            a,
            b,
            acceleration: DVector::from_iterator(N, d.acceleration.iter().copied()),
        })
    }

    /// Forward dynamics q̈ = M⁻¹(τ − C q̇ − G), solved by Cholesky; an error, not NaN:
    /// [`ModelError::MassMatrixNotPositiveDefinite`] when M is not finite or not positive
    /// definite, [`ModelError::NotFinite`] naming C q̇, G, τ or q̈ when one of them overflows.
    fn forward_dynamics<Real: RealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
        tau: &SVector<Real, N>,
    ) -> Result<SVector<Real, N>, ModelError> {
        let (m, coriolis, g) = Self::mass_coriolis_force_gravity(params, q, qd);
        let solve =
            |rhs: &SVector<Real, N>| solve_positive_definite(&m, rhs, &Self::CHOLESKY_PATTERN);
        accelerations(&m, &coriolis, &g, tau, solve)
    }
}

/// q̈ = M⁻¹(τ − C q̇ − G) from M, C q̇ and G, refusing what is not finite by name; `solve`
/// is M⁻¹ applied to a vector, `None` where M is not positive definite.
fn accelerations<Real: RealField + Copy, const N: usize>(
    m: &SMatrix<Real, N, N>,
    coriolis: &SVector<Real, N>,
    g: &SVector<Real, N>,
    tau: &SVector<Real, N>,
    solve: impl FnOnce(&SVector<Real, N>) -> Option<SVector<Real, N>>,
) -> Result<SVector<Real, N>, ModelError> {
    if !all_finite(m) {
        return Err(ModelError::MassMatrixNotPositiveDefinite);
    }
    for (quantity, value) in [("C q̇", coriolis), ("G", g), ("τ", tau)] {
        if !all_finite(value) {
            return Err(ModelError::NotFinite { quantity });
        }
    }
    let rhs = tau - coriolis - g;
    if !all_finite(&rhs) {
        return Err(ModelError::NotFinite {
            quantity: "τ − C q̇ − G",
        });
    }
    let qdd = solve(&rhs).ok_or(ModelError::MassMatrixNotPositiveDefinite)?;
    if all_finite(&qdd) {
        Ok(qdd)
    } else {
        Err(ModelError::NotFinite { quantity: "q̈" })
    }
}

/// q̈ = M⁻¹(τ − C q̇ − G) with M's factor, for generated forward dynamics that goes on to
/// its derivatives: the errors of [`LagrangianModel::forward_dynamics`].
#[inline(always)]
#[allow(clippy::type_complexity)]
pub fn solve_accelerations<Real: RealField + Copy, const N: usize>(
    m: &SMatrix<Real, N, N>,
    coriolis: &SVector<Real, N>,
    g: &SVector<Real, N>,
    tau: &SVector<Real, N>,
    pattern: &[[bool; N]; N],
) -> Result<(SVector<Real, N>, StructuredCholesky<Real, N>), ModelError> {
    // one factorisation serves q̈ and the matrix right-hand sides of its derivatives
    let factor = StructuredCholesky::new(m, pattern);
    let solve = |rhs: &SVector<Real, N>| factor.as_ref().map(|l| l.solve(rhs));
    let acceleration = accelerations(m, coriolis, g, tau, solve)?;
    let factor = factor.ok_or(ModelError::MassMatrixNotPositiveDefinite)?;
    Ok((acceleration, factor))
}

/// x with M x = b for a symmetric positive definite M, by a Cholesky factorisation that
/// computes only the entries of the factor `pattern` allows (M's structure with its
/// fill-in): `None` when a pivot is not positive. Written out here because the factor's
/// zeros are known per model and N is fixed, which a general factorisation cannot use.
#[inline(always)]
pub fn solve_positive_definite<Real: RealField + Copy, const N: usize>(
    m: &SMatrix<Real, N, N>,
    b: &SVector<Real, N>,
    pattern: &[[bool; N]; N],
) -> Option<SVector<Real, N>> {
    StructuredCholesky::new(m, pattern).map(|factor| factor.solve(b))
}

/// The Cholesky factorisation M = L D Lᵀ of a symmetric positive definite M with a known
/// structure, computed once and applied to any number of right-hand sides. Generic over
/// SIMD lanes too: [`Self::factor`] factors one M per lane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StructuredCholesky<Real: SimdRealField + Copy, const N: usize> {
    /// U = Lᵀ above its unit diagonal, so the sums over k run down contiguous columns.
    pub(crate) u: SMatrix<Real, N, N>,
    /// 1 / d_j for the diagonal D, so each pivot costs one division.
    pub(crate) inverse_diagonal: SVector<Real, N>,
}

impl<Real: RealField + Copy, const N: usize> StructuredCholesky<Real, N> {
    /// Factors `m`, computing only the entries `pattern` allows; `None` when a pivot is not
    /// positive (or NaN).
    #[inline(always)]
    pub fn new(m: &SMatrix<Real, N, N>, pattern: &[[bool; N]; N]) -> Option<Self> {
        let (factor, positive) = Self::factor(m, pattern);
        positive.then_some(factor)
    }
}

impl<Real: SimdRealField + Copy, const N: usize> StructuredCholesky<Real, N> {
    /// Factors `m` in every lane, computing only the entries `pattern` allows, with a mask of
    /// the lanes whose pivots were all positive (NaN is not). A failed lane goes on with
    /// pivot 1, so the other lanes are unaffected and nothing traps; its factor means nothing.
    ///
    /// The factor is square-root free, M = L D Lᵀ with L unit lower triangular: the pivots
    /// form a chain in which each waits for the one before, and a square root on that chain
    /// costs as much again as the division.
    #[inline(always)]
    pub fn factor(m: &SMatrix<Real, N, N>, pattern: &[[bool; N]; N]) -> (Self, Real::SimdBool) {
        // entries outside the pattern stay exactly zero and are never summed over
        let mut u = zeros::<Real, N, N>();
        let mut inverse_diagonal = zeros::<Real, N, 1>();
        let zero = Real::zero();
        let one = Real::one();
        let mut positive = one.simd_gt(zero);
        let mut pivots = zeros::<Real, N, 1>();
        for j in 0..N {
            let mut pivot = m[(j, j)];
            for k in 0..j {
                pivot -= u[(k, j)] * u[(k, j)] * pivots[k];
            }
            // NaN compares false, so it is refused with every pivot that is not positive
            let this = pivot.simd_gt(zero);
            positive = positive & this;
            let pivot = pivot.select(this, one);
            pivots[j] = pivot;
            let inverse = one / pivot;
            inverse_diagonal[j] = inverse;
            for i in j + 1..N {
                if !pattern[i][j] {
                    continue;
                }
                let mut s = m[(i, j)];
                for k in 0..j {
                    s -= u[(k, i)] * u[(k, j)] * pivots[k];
                }
                u[(j, i)] = s * inverse;
            }
        }
        (
            StructuredCholesky {
                u,
                inverse_diagonal,
            },
            positive,
        )
    }

    /// x with M x = b.
    #[inline(always)]
    pub fn solve(&self, b: &SVector<Real, N>) -> SVector<Real, N> {
        let (u, inverse_diagonal) = (&self.u, &self.inverse_diagonal);
        // L y = b, D z = y, then Lᵀ x = z
        let mut x = *b;
        for i in 0..N {
            for k in 0..i {
                let t = u[(k, i)] * x[k];
                x[i] -= t;
            }
        }
        for i in 0..N {
            x[i] *= inverse_diagonal[i];
        }
        for i in (0..N).rev() {
            for k in i + 1..N {
                let t = u[(i, k)] * x[k];
                x[i] -= t;
            }
        }
        x
    }

    /// X with M X = B, column by column. A column of zeros stays zero without a solve:
    /// the derivatives of the inverse dynamics by a cyclic coordinate (a trolley's position)
    /// or by its velocity are such columns, often half of them.
    #[inline(always)]
    pub fn solve_matrix<const C: usize>(&self, b: &SMatrix<Real, N, C>) -> SMatrix<Real, N, C> {
        let (u, inverse_diagonal) = (&self.u, &self.inverse_diagonal);
        let mut x = *b;
        let zero = Real::zero();
        for c in 0..C {
            if (0..N).all(|i| x[(i, c)] == zero) {
                continue;
            }
            for i in 0..N {
                for k in 0..i {
                    let t = u[(k, i)] * x[(k, c)];
                    x[(i, c)] -= t;
                }
            }
            for i in 0..N {
                x[(i, c)] *= inverse_diagonal[i];
            }
            for i in (0..N).rev() {
                for k in i + 1..N {
                    let t = u[(i, k)] * x[(k, c)];
                    x[(i, c)] -= t;
                }
            }
        }
        x
    }
}

/// Whether every entry is finite (neither infinite nor NaN).
fn all_finite<Real: RealField + Copy, const R: usize, const C: usize>(
    value: &SMatrix<Real, R, C>,
) -> bool {
    value.iter().all(|x| x.is_finite())
}

/// q̈ = M⁻¹(τ − C q̇ − G) at one state, with its derivatives by q, q̇ and τ.
#[derive(Clone, Debug, PartialEq)]
pub struct ForwardDynamicsDerivatives<Real: RealField + Copy, const N: usize> {
    /// q̈.
    pub acceleration: SVector<Real, N>,
    /// ∂q̈/∂q.
    pub by_coordinates: SMatrix<Real, N, N>,
    /// ∂q̈/∂q̇.
    pub by_velocities: SMatrix<Real, N, N>,
    /// M's factor: ∂q̈/∂τ = M⁻¹ is applied with it ([`Self::response`]) rather than formed,
    /// since most uses need it on fewer than N columns.
    pub mass_factor: StructuredCholesky<Real, N>,
}

impl<Real: RealField + Copy, const N: usize> ForwardDynamicsDerivatives<Real, N> {
    /// From q̈, M's factor and the derivatives of the inverse dynamics at that q̈:
    /// ∂q̈/∂q = −M⁻¹ ∂ID/∂q, ∂q̈/∂q̇ = −M⁻¹ ∂ID/∂q̇; an error naming the one that is not finite.
    pub fn from_inverse_dynamics_derivatives(
        acceleration: SVector<Real, N>,
        mass_factor: StructuredCholesky<Real, N>,
        by_q: &SMatrix<Real, N, N>,
        by_qd: &SMatrix<Real, N, N>,
    ) -> Result<Self, ModelError> {
        let by_coordinates = -mass_factor.solve_matrix(by_q);
        let by_velocities = -mass_factor.solve_matrix(by_qd);
        for (quantity, value) in [("∂q̈/∂q", &by_coordinates), ("∂q̈/∂q̇", &by_velocities)]
        {
            if !all_finite(value) {
                return Err(ModelError::NotFinite { quantity });
            }
        }
        Ok(ForwardDynamicsDerivatives {
            acceleration,
            by_coordinates,
            by_velocities,
            mass_factor,
        })
    }

    /// (∂q̈/∂τ) X = M⁻¹ X.
    pub fn response<const C: usize>(&self, x: &SMatrix<Real, N, C>) -> SMatrix<Real, N, C> {
        self.mass_factor.solve_matrix(x)
    }

    /// ∂q̈/∂τ = M⁻¹, formed.
    pub fn by_forces(&self) -> SMatrix<Real, N, N> {
        self.response(&SMatrix::<Real, N, N>::identity())
    }
}

/// τ(q, q̇, u) at one state with its derivatives.
#[derive(Clone, Debug, PartialEq)]
pub struct ForceDerivatives<const N: usize> {
    /// τ.
    pub forces: SVector<f64, N>,
    /// ∂τ/∂q.
    pub by_coordinates: SMatrix<f64, N, N>,
    /// ∂τ/∂q̇.
    pub by_velocities: SMatrix<f64, N, N>,
    /// ∂τ/∂u = B(q), N × m.
    pub by_inputs: DMatrix<f64>,
}

impl<const N: usize> ForwardDynamicsDerivatives<f64, N> {
    /// A = ∂f/∂x (2N × 2N) and B = ∂f/∂u (2N × m) of ẋ = f(x, u) = [q̇; q̈], x = [q; q̇],
    /// with q̈ also moved by τ(q, q̇, u) through its derivatives `forces`.
    pub fn state_space(&self, forces: &ForceDerivatives<N>) -> (DMatrix<f64>, DMatrix<f64>) {
        let by_coordinates = self.by_coordinates + self.response(&forces.by_coordinates);
        let by_velocities = self.by_velocities + self.response(&forces.by_velocities);
        let mut a = DMatrix::zeros(2 * N, 2 * N);
        for i in 0..N {
            a[(i, N + i)] = 1.0;
            for k in 0..N {
                a[(N + i, k)] = by_coordinates[(i, k)];
                a[(N + i, N + k)] = by_velocities[(i, k)];
            }
        }
        let input = &forces.by_inputs;
        let mut b = DMatrix::zeros(2 * N, input.ncols());
        for (j, column) in input.column_iter().enumerate() {
            let response = self
                .mass_factor
                .solve(&SVector::from_iterator(column.iter().copied()));
            b.view_mut((N, j), (N, 1)).copy_from(&response);
        }
        (a, b)
    }
}

/// The linearisation of ẋ = f(x, u), x = [q; q̇], at one state.
#[derive(Clone, Debug, PartialEq)]
pub struct Linearization {
    /// A = ∂f/∂x (2N × 2N).
    pub a: DMatrix<f64>,
    /// B = ∂f/∂u (2N × number of inputs).
    pub b: DMatrix<f64>,
    /// q̈ at the point; zero (to rounding) at an equilibrium with q̇ = 0.
    pub acceleration: DVector<f64>,
}

impl Linearization {
    /// Rank of the controllability matrix [B, AB, …, A^(2N−1) B], by SVD with a tolerance
    /// relative to its largest singular value; 0 when A or B is not finite.
    ///
    /// Each block is normalised before the next is formed from it, and A is first scaled
    /// by a power of two (exact, and no change of any block's direction), so no power of A
    /// can overflow however large its entries are.
    pub fn controllability_rank(&self) -> usize {
        let finite = |m: &DMatrix<f64>| m.iter().all(|x| x.is_finite());
        if !finite(&self.a) || !finite(&self.b) {
            return 0;
        }
        let largest = self.a.amax();
        let a = if largest > 0.0 {
            &self.a * 2f64.powi(-(largest.log2().floor() as i32))
        } else {
            self.a.clone()
        };
        let n = a.nrows();
        let mut blocks = Vec::with_capacity(n);
        let mut block = self.b.clone();
        for _ in 0..n {
            // each block is scaled to unit norm so fast and slow modes weigh alike
            let norm = block.norm();
            if norm > 0.0 {
                block /= norm;
            }
            let next = &a * &block;
            blocks.push(block);
            block = next;
        }
        let columns: Vec<_> = blocks
            .iter()
            .flat_map(|b| b.column_iter().map(|c| c.into_owned()))
            .collect();
        if columns.is_empty() {
            return 0;
        }
        let controllability = DMatrix::from_columns(&columns);
        let svd = controllability.svd(false, false);
        let largest = svd.singular_values.max();
        svd.singular_values
            .iter()
            .filter(|&&s| s > 1e-9 * largest)
            .count()
    }
}

/// Everything a model evaluates at one state, as plain `f64`.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// M(q).
    pub mass_matrix: DMatrix<f64>,
    /// C(q, q̇).
    pub coriolis_matrix: DMatrix<f64>,
    /// G(q).
    pub gravity_vector: DVector<f64>,
    /// Ṁ(q, q̇).
    pub mass_matrix_dot: DMatrix<f64>,
    /// T(q, q̇).
    pub kinetic_energy: f64,
    /// V(q).
    pub potential_energy: f64,
}

/// The generalized forces beyond C q̇ and G at one state and input, as plain `f64`.
#[derive(Clone, Debug, PartialEq)]
pub struct ForceEvaluation {
    /// B(q), N × m.
    pub input_matrix: DMatrix<f64>,
    /// τ(q, q̇, u) = B u + Q − ∂D/∂q̇.
    pub generalized_forces: DVector<f64>,
    /// ∂τ/∂q.
    pub by_coordinates: DMatrix<f64>,
    /// ∂τ/∂q̇.
    pub by_velocities: DMatrix<f64>,
    /// D(q, q̇).
    pub dissipation: f64,
    /// R(q) = ∂²D/∂q̇².
    pub damping_matrix: DMatrix<f64>,
}

/// An object-safe `f64` view of a [`LagrangianModel`], for registries and tools that
/// pick a model by name at run time.
pub trait Model: Sync {
    /// Model id (file stem).
    fn id(&self) -> &'static str;
    /// Rust type name.
    fn name(&self) -> &'static str;
    /// One-line title.
    fn title(&self) -> &'static str;
    /// Paper and equations.
    fn source(&self) -> &'static str;
    /// The coordinates.
    fn coordinates(&self) -> &'static [CoordinateInfo];
    /// The parameters.
    fn parameters(&self) -> &'static [ParameterInfo];
    /// M, C, G, Ṁ, T, V at a state, after checking lengths and the domain.
    fn evaluate(&self, params: &[f64], q: &[f64], qd: &[f64]) -> Result<Evaluation, ModelError>;
    /// q̈ at a state under generalized forces τ.
    fn forward_dynamics(
        &self,
        params: &[f64],
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
    ) -> Result<Vec<f64>, ModelError>;
    /// The inputs.
    fn inputs(&self) -> &'static [InputInfo];
    /// B(q), N × number of inputs, after checking lengths and the domain.
    fn input_matrix(&self, params: &[f64], q: &[f64]) -> Result<DMatrix<f64>, ModelError>;
    /// τ(q, q̇, u) = B(q) u + Q(q, q̇) − ∂D/∂q̇, after checking lengths and the domain.
    fn generalized_forces(
        &self,
        params: &[f64],
        q: &[f64],
        qd: &[f64],
        u: &[f64],
    ) -> Result<Vec<f64>, ModelError>;
    /// B, τ, its derivatives, D and R at a state and input, after checking lengths and the
    /// domain.
    fn evaluate_forces(
        &self,
        params: &[f64],
        q: &[f64],
        qd: &[f64],
        u: &[f64],
    ) -> Result<ForceEvaluation, ModelError>;
    /// G(q), e.g. to find the inputs that hold an equilibrium.
    fn gravity_vector(&self, params: &[f64], q: &[f64]) -> Result<Vec<f64>, ModelError>;
    /// The linearisation at (q, q̇ = 0, u), after checking the domain.
    fn linearize(
        &self,
        params: &[f64],
        q: &[f64],
        qd: &[f64],
        u: &[f64],
    ) -> Result<Linearization, ModelError>;
    /// (ID, ∂ID/∂q, ∂ID/∂q̇) of the inverse dynamics ID = M q̈ + C q̇ + G at a state,
    /// after checking lengths and the domain.
    #[allow(clippy::type_complexity)]
    fn inverse_dynamics_derivatives(
        &self,
        params: &[f64],
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> Result<(Vec<f64>, DMatrix<f64>, DMatrix<f64>), ModelError>;
}

/// Generic code to run on a model picked by id at run time, with the model as a type: what
/// [`crate::generated::visit`] calls, so a simulation or benchmark is monomorphised per model
/// instead of going through the `f64` slices of [`Model`].
pub trait ModelVisitor {
    /// What the visit returns.
    type Output;
    /// Runs on the model `M` with `N` coordinates.
    fn visit<M: LagrangianModel<N> + 'static, const N: usize>(self) -> Self::Output;
}

/// Wraps a [`LagrangianModel`] as a [`Model`].
pub struct Erased<M, const N: usize>(PhantomData<fn() -> M>);

impl<M, const N: usize> Erased<M, N> {
    /// The wrapper.
    pub const NEW: Self = Erased(PhantomData);
}

fn state<const N: usize>(
    what: &'static str,
    values: &[f64],
) -> Result<SVector<f64, N>, ModelError> {
    if values.len() != N {
        return Err(ModelError::WrongLength {
            what,
            expected: N,
            found: values.len(),
        });
    }
    Ok(SVector::from_column_slice(values))
}

impl<M: LagrangianModel<N>, const N: usize> Erased<M, N> {
    fn params(values: &[f64]) -> Result<M::Params<f64>, ModelError> {
        M::params_from_values(values).ok_or(ModelError::WrongLength {
            what: "params",
            expected: M::PARAMETERS.len(),
            found: values.len(),
        })
    }
}

impl<M: LagrangianModel<N>, const N: usize> Model for Erased<M, N> {
    fn id(&self) -> &'static str {
        M::ID
    }
    fn name(&self) -> &'static str {
        M::NAME
    }
    fn title(&self) -> &'static str {
        M::TITLE
    }
    fn source(&self) -> &'static str {
        M::SOURCE
    }
    fn coordinates(&self) -> &'static [CoordinateInfo] {
        M::COORDINATES
    }
    fn parameters(&self) -> &'static [ParameterInfo] {
        M::PARAMETERS
    }
    fn evaluate(&self, params: &[f64], q: &[f64], qd: &[f64]) -> Result<Evaluation, ModelError> {
        let p = Self::params(params)?;
        let q: SVector<f64, N> = state("q", q)?;
        let qd: SVector<f64, N> = state("qd", qd)?;
        M::check_domain(&q)?;
        Ok(Evaluation {
            mass_matrix: DMatrix::from_iterator(N, N, M::mass_matrix(&p, &q).iter().copied()),
            coriolis_matrix: DMatrix::from_iterator(
                N,
                N,
                M::coriolis_matrix(&p, &q, &qd).iter().copied(),
            ),
            gravity_vector: DVector::from_iterator(N, M::gravity_vector(&p, &q).iter().copied()),
            mass_matrix_dot: DMatrix::from_iterator(
                N,
                N,
                M::mass_matrix_dot(&p, &q, &qd).iter().copied(),
            ),
            kinetic_energy: M::kinetic_energy(&p, &q, &qd),
            potential_energy: M::potential_energy(&p, &q),
        })
    }
    fn inputs(&self) -> &'static [InputInfo] {
        M::INPUTS
    }
    fn input_matrix(&self, params: &[f64], q: &[f64]) -> Result<DMatrix<f64>, ModelError> {
        let p = Self::params(params)?;
        let q: SVector<f64, N> = state("q", q)?;
        M::check_domain(&q)?;
        Ok(M::input_matrix(&p, &q))
    }
    fn generalized_forces(
        &self,
        params: &[f64],
        q: &[f64],
        qd: &[f64],
        u: &[f64],
    ) -> Result<Vec<f64>, ModelError> {
        let p = Self::params(params)?;
        let q: SVector<f64, N> = state("q", q)?;
        let qd: SVector<f64, N> = state("qd", qd)?;
        M::check_domain(&q)?;
        Ok(M::generalized_forces(&p, &q, &qd, u)?
            .iter()
            .copied()
            .collect())
    }
    fn evaluate_forces(
        &self,
        params: &[f64],
        q: &[f64],
        qd: &[f64],
        u: &[f64],
    ) -> Result<ForceEvaluation, ModelError> {
        let p = Self::params(params)?;
        let q: SVector<f64, N> = state("q", q)?;
        let qd: SVector<f64, N> = state("qd", qd)?;
        M::check_domain(&q)?;
        let forces = M::generalized_forces(&p, &q, &qd, u)?;
        let (by_q, by_qd) = M::generalized_forces_derivatives(&p, &q, &qd, u)?;
        let dynamic = |m: SMatrix<f64, N, N>| DMatrix::from_iterator(N, N, m.iter().copied());
        Ok(ForceEvaluation {
            input_matrix: M::input_matrix(&p, &q),
            generalized_forces: DVector::from_iterator(N, forces.iter().copied()),
            by_coordinates: dynamic(by_q),
            by_velocities: dynamic(by_qd),
            dissipation: M::dissipation(&p, &q, &qd),
            damping_matrix: dynamic(M::damping_matrix(&p, &q)),
        })
    }
    fn gravity_vector(&self, params: &[f64], q: &[f64]) -> Result<Vec<f64>, ModelError> {
        let p = Self::params(params)?;
        let q: SVector<f64, N> = state("q", q)?;
        Ok(M::gravity_vector(&p, &q).iter().copied().collect())
    }
    fn linearize(
        &self,
        params: &[f64],
        q: &[f64],
        qd: &[f64],
        u: &[f64],
    ) -> Result<Linearization, ModelError> {
        let p = Self::params(params)?;
        let q: SVector<f64, N> = state("q", q)?;
        let qd: SVector<f64, N> = state("qd", qd)?;
        M::check_domain(&q)?;
        M::linearize(&p, &q, &qd, &DVector::from_column_slice(u))
    }
    fn inverse_dynamics_derivatives(
        &self,
        params: &[f64],
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> Result<(Vec<f64>, DMatrix<f64>, DMatrix<f64>), ModelError> {
        let p = Self::params(params)?;
        let q: SVector<f64, N> = state("q", q)?;
        let qd: SVector<f64, N> = state("qd", qd)?;
        let qdd: SVector<f64, N> = state("qdd", qdd)?;
        M::check_domain(&q)?;
        let tau = M::inverse_dynamics(&p, &q, &qd, &qdd);
        let (by_q, by_qd) = M::inverse_dynamics_derivatives(&p, &q, &qd, &qdd);
        let dynamic = |m: SMatrix<f64, N, N>| DMatrix::from_iterator(N, N, m.iter().copied());
        Ok((tau.iter().copied().collect(), dynamic(by_q), dynamic(by_qd)))
    }
    fn forward_dynamics(
        &self,
        params: &[f64],
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
    ) -> Result<Vec<f64>, ModelError> {
        let p = Self::params(params)?;
        let q: SVector<f64, N> = state("q", q)?;
        let qd: SVector<f64, N> = state("qd", qd)?;
        let tau: SVector<f64, N> = state("tau", tau)?;
        M::check_domain(&q)?;
        Ok(M::forward_dynamics(&p, &q, &qd, &tau)?
            .iter()
            .copied()
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A banded SPD matrix with the pattern of its factor, against nalgebra's Cholesky.
    #[test]
    fn the_structured_solve_agrees_with_a_general_one() {
        let m = SMatrix::<f64, 5, 5>::from_fn(|i, j| match i.abs_diff(j) {
            0 => 4.0 + i as f64,
            1 => -1.0 + 0.1 * (i + j) as f64,
            _ => 0.0,
        });
        let b = SVector::<f64, 5>::from_fn(|i, _| 1.0 - 0.3 * i as f64);
        // a tridiagonal matrix factors without fill-in
        let pattern: [[bool; 5]; 5] =
            std::array::from_fn(|i| std::array::from_fn(|j| i.abs_diff(j) <= 1));
        let ours = solve_positive_definite(&m, &b, &pattern).unwrap();
        let general = nalgebra::Cholesky::new(m).unwrap().solve(&b);
        assert!((ours - general).amax() < 1e-14, "{ours} vs {general}");
        assert!((m * ours - b).amax() < 1e-14);
        // a full pattern gives the same answer
        let full = [[true; 5]; 5];
        assert!((solve_positive_definite(&m, &b, &full).unwrap() - general).amax() < 1e-14);
        // one factor solves a matrix right-hand side column by column: M⁻¹ M = I
        let factor = StructuredCholesky::new(&m, &pattern).unwrap();
        let identity = factor.solve_matrix(&m);
        assert!(
            (identity - SMatrix::<f64, 5, 5>::identity()).amax() < 1e-13,
            "{identity}"
        );
    }

    #[test]
    fn the_structured_solve_refuses_what_is_not_positive_definite() {
        let full = [[true; 2]; 2];
        let b = SVector::<f64, 2>::from([1.0, 1.0]);
        let indefinite = SMatrix::<f64, 2, 2>::new(1.0, 2.0, 2.0, 1.0);
        assert!(solve_positive_definite(&indefinite, &b, &full).is_none());
        let singular = SMatrix::<f64, 2, 2>::new(1.0, 1.0, 1.0, 1.0);
        assert!(solve_positive_definite(&singular, &b, &full).is_none());
        let nan = SMatrix::<f64, 2, 2>::new(f64::NAN, 0.0, 0.0, 1.0);
        assert!(solve_positive_definite(&nan, &b, &full).is_none());
    }

    /// Lanes factor independently: an indefinite or NaN lane is flagged alone, and every
    /// positive definite lane solves as if it were factored by itself.
    #[test]
    fn each_lane_is_factored_on_its_own() {
        use crate::batch::Lanes;
        use nalgebra::{SimdBool, SimdValue};
        let full = [[true; 2]; 2];
        let matrices = [
            SMatrix::<f64, 2, 2>::new(4.0, 1.0, 1.0, 3.0),
            SMatrix::<f64, 2, 2>::new(1.0, 2.0, 2.0, 1.0),
            SMatrix::<f64, 2, 2>::new(f64::NAN, 0.0, 0.0, 1.0),
            SMatrix::<f64, 2, 2>::new(2.0, -0.5, -0.5, 9.0),
        ];
        let m = SMatrix::<Lanes, 2, 2>::from_fn(|i, j| {
            Lanes::from(std::array::from_fn(|lane| matrices[lane][(i, j)]))
        });
        let b = SVector::<Lanes, 2>::new(Lanes::splat(1.0), Lanes::splat(-2.0));
        let (factor, positive) = StructuredCholesky::factor(&m, &full);
        assert_eq!(positive.bitmask(), 0b1001);
        let x = factor.solve(&b);
        for lane in [0, 3] {
            let alone =
                solve_positive_definite(&matrices[lane], &SVector::from([1.0, -2.0]), &full)
                    .unwrap();
            let ours = x.map(|v| v.extract(lane));
            assert!(
                (ours - alone).amax() < 1e-15,
                "lane {lane}: {ours} vs {alone}"
            );
        }
    }
}
