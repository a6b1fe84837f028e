//! Several states per call over SIMD lanes: the generated functions evaluated with
//! [`Lanes`] (four `f64` per value), one state in each lane, for optimal control and
//! sampling, where many independent states share one parameter set.
//!
//! Each lane is checked on its own: a lane whose M is not positive definite, or whose
//! result is not finite, is evaluated again alone by the scalar
//! [`LagrangianModel::forward_dynamics`], so it gets exactly the error (or value) a single
//! call gives, and the other lanes of its batch are unaffected.

use crate::runtime::{
    ForwardDynamicsDerivatives, LagrangianModel, ModelError, StructuredLdlt, zeros,
};
use crate::runtime::{MassCoriolisForceGravity, MassCoriolisGravity, StateJacobians};
use nalgebra::{SMatrix, SVector, SimdBool, SimdPartialOrd, SimdValue};

/// Four `f64` lanes: one state per lane.
pub type Lanes = simba::simd::WideF64x4;

/// The number of states one [`Lanes`] value holds.
pub const LANES: usize = 4;

/// M(q), C(q, q̇) and G(q) at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Terms<const N: usize> {
    /// M(q).
    pub mass_matrix: SMatrix<f64, N, N>,
    /// C(q, q̇), Christoffel form.
    pub coriolis_matrix: SMatrix<f64, N, N>,
    /// G(q).
    pub gravity_vector: SVector<f64, N>,
}

impl<const N: usize> Default for Terms<N> {
    fn default() -> Self {
        Terms {
            mass_matrix: SMatrix::zeros(),
            coriolis_matrix: SMatrix::zeros(),
            gravity_vector: SVector::zeros(),
        }
    }
}

/// A model with one parameter set, ready to evaluate states [`LANES`] at a time.
pub struct Batch<M: LagrangianModel<N>, const N: usize> {
    /// The parameters in every lane, built once.
    lanes: M::Params<Lanes>,
    /// The same parameters, for a lane evaluated again alone.
    scalar: M::Params<f64>,
}

impl<M: LagrangianModel<N>, const N: usize> Batch<M, N> {
    /// The model with `params` in every lane.
    pub fn new(params: &M::Params<f64>) -> Self {
        let values: Vec<Lanes> = M::params_to_vec(params)
            .into_iter()
            .map(Lanes::splat)
            .collect();
        Batch {
            lanes: M::params_from_slice(&values)
                .expect("params_to_vec gives one value per parameter"),
            scalar: params.clone(),
        }
    }

    /// The parameters as lanes, for calling the generated functions directly.
    pub fn lane_params(&self) -> &M::Params<Lanes> {
        &self.lanes
    }

    /// (M, C, G) at each state: `out[i]` for `(q[i], qd[i])`.
    pub fn mass_coriolis_gravity(
        &self,
        q: &[SVector<f64, N>],
        qd: &[SVector<f64, N>],
        out: &mut [Terms<N>],
    ) -> Result<(), ModelError> {
        same_lengths(q.len(), &[("qd", qd.len()), ("out", out.len())])?;
        for (start, lanes) in chunks(q.len()) {
            let MassCoriolisGravity {
                mass_matrix: m,
                coriolis_matrix: c,
                gravity_vector: g,
            } = M::mass_coriolis_gravity(
                &self.lanes,
                &pack(&q[start..start + lanes]),
                &pack(&qd[start..start + lanes]),
            );
            let (m, c, g) = (unpack(&m), unpack(&c), unpack(&g));
            for (lane, terms) in out[start..start + lanes].iter_mut().enumerate() {
                *terms = Terms {
                    mass_matrix: m[lane],
                    coriolis_matrix: c[lane],
                    gravity_vector: g[lane],
                };
            }
        }
        Ok(())
    }

    /// q̈ = M⁻¹(τ − C q̇ − G) at each state: `out[i]` for `(q[i], qd[i], tau[i])`, each
    /// exactly what [`LagrangianModel::forward_dynamics`] returns for it. The `Err` of the
    /// call itself is for slices of different lengths.
    pub fn forward_dynamics(
        &self,
        q: &[SVector<f64, N>],
        qd: &[SVector<f64, N>],
        tau: &[SVector<f64, N>],
        out: &mut [Result<SVector<f64, N>, ModelError>],
    ) -> Result<(), ModelError> {
        same_lengths(
            q.len(),
            &[("qd", qd.len()), ("tau", tau.len()), ("out", out.len())],
        )?;
        for (start, lanes) in chunks(q.len()) {
            let range = start..start + lanes;
            let (qdd, valid) = self.forward_dynamics_lanes(
                &pack(&q[range.clone()]),
                &pack(&qd[range.clone()]),
                &pack(&tau[range.clone()]),
            );
            let qdd = unpack(&qdd);
            for (lane, result) in out[range].iter_mut().enumerate() {
                let i = start + lane;
                *result = if valid[lane] {
                    Ok(qdd[lane])
                } else {
                    M::forward_dynamics(&self.scalar, &q[i], &qd[i], &tau[i])
                };
            }
        }
        Ok(())
    }

    /// q̈ in every lane, with whether each lane is valid: M positive definite, and M, C q̇,
    /// G, τ and q̈ finite. An invalid lane's q̈ means nothing.
    pub fn forward_dynamics_lanes(
        &self,
        q: &SVector<Lanes, N>,
        qd: &SVector<Lanes, N>,
        tau: &SVector<Lanes, N>,
    ) -> (SVector<Lanes, N>, [bool; LANES]) {
        let solved = self.solve_lanes(q, qd, tau);
        (solved.acceleration, solved.valid())
    }

    /// q̈ with ∂q̈/∂q, ∂q̈/∂q̇ and M's factor at each state: `out[i]` for
    /// `(q[i], qd[i], tau[i])`, what [`LagrangianModel::forward_dynamics_derivatives`]
    /// returns for it (to rounding: the lanes take the derivatives of the inverse dynamics
    /// from their own generated function, not from the one pass). The `Err` of the call
    /// itself is for slices of different lengths.
    pub fn forward_dynamics_derivatives(
        &self,
        q: &[SVector<f64, N>],
        qd: &[SVector<f64, N>],
        tau: &[SVector<f64, N>],
        out: &mut [Result<ForwardDynamicsDerivatives<f64, N>, ModelError>],
    ) -> Result<(), ModelError> {
        same_lengths(
            q.len(),
            &[("qd", qd.len()), ("tau", tau.len()), ("out", out.len())],
        )?;
        for (start, lanes) in chunks(q.len()) {
            let range = start..start + lanes;
            let (q_lanes, qd_lanes) = (pack(&q[range.clone()]), pack(&qd[range.clone()]));
            let mut solved = self.solve_lanes(&q_lanes, &qd_lanes, &pack(&tau[range.clone()]));
            let StateJacobians {
                by_coordinates: by_q,
                by_velocities: by_qd,
            } = M::inverse_dynamics_derivatives(
                &self.lanes,
                &q_lanes,
                &qd_lanes,
                &solved.acceleration,
            );
            let by_q = solved.factor.solve_matrix(&by_q);
            let by_qd = solved.factor.solve_matrix(&by_qd);
            solved.poison_with(&[by_q.as_slice(), by_qd.as_slice()]);
            let valid = solved.valid();
            let acceleration = unpack(&solved.acceleration);
            let (by_q, by_qd) = (unpack(&by_q), unpack(&by_qd));
            let u = unpack(&solved.factor.u);
            let inverse_diagonal = unpack(&solved.factor.inverse_diagonal);
            for (lane, result) in out[range].iter_mut().enumerate() {
                let i = start + lane;
                *result = if valid[lane] {
                    Ok(ForwardDynamicsDerivatives {
                        acceleration: acceleration[lane],
                        by_coordinates: -by_q[lane],
                        by_velocities: -by_qd[lane],
                        mass_factor: StructuredLdlt {
                            u: u[lane],
                            inverse_diagonal: inverse_diagonal[lane],
                        },
                    })
                } else {
                    M::forward_dynamics_derivatives(&self.scalar, &q[i], &qd[i], &tau[i])
                };
            }
        }
        Ok(())
    }

    /// (M, C q̇, G), M's factor and q̈ in every lane, with what marks the invalid lanes.
    fn solve_lanes(
        &self,
        q: &SVector<Lanes, N>,
        qd: &SVector<Lanes, N>,
        tau: &SVector<Lanes, N>,
    ) -> Solved<N> {
        let MassCoriolisForceGravity {
            mass_matrix: m,
            coriolis_force: coriolis,
            gravity_vector: g,
        } = M::mass_coriolis_force_gravity(&self.lanes, q, qd);
        let (factor, positive) = StructuredLdlt::factor(&m, &M::CHOLESKY_PATTERN);
        let acceleration = factor.solve(&(tau - coriolis - g));
        let mut solved = Solved {
            factor,
            acceleration,
            positive,
            poison: Lanes::splat(0.0),
        };
        solved.poison_with(&[
            m.as_slice(),
            coriolis.as_slice(),
            g.as_slice(),
            tau.as_slice(),
            acceleration.as_slice(),
        ]);
        solved
    }
}

/// One chunk's solve for q̈, lane by lane.
struct Solved<const N: usize> {
    factor: StructuredLdlt<Lanes, N>,
    acceleration: SVector<Lanes, N>,
    /// The lanes whose pivots were all positive.
    positive: <Lanes as SimdValue>::SimdBool,
    /// 0 in the lanes where every value seen so far is finite, NaN in the others.
    poison: Lanes,
}

impl<const N: usize> Solved<N> {
    /// Takes `parts` into [`Self::poison`]: x · 0 is 0 for finite x and NaN for infinite or
    /// NaN x, so one sum finds every lane with a value that is not finite.
    fn poison_with(&mut self, parts: &[&[Lanes]]) {
        let zero = Lanes::splat(0.0);
        for part in parts {
            for &x in *part {
                self.poison += x * zero;
            }
        }
    }

    fn valid(&self) -> [bool; LANES] {
        let valid = (self.positive & self.poison.simd_eq(Lanes::splat(0.0))).bitmask();
        std::array::from_fn(|lane| valid & (1 << lane) != 0)
    }
}

/// Chunks of at most [`LANES`] states covering `0..len`: `(start, lanes)`.
fn chunks(len: usize) -> impl Iterator<Item = (usize, usize)> {
    (0..len)
        .step_by(LANES)
        .map(move |start| (start, LANES.min(len - start)))
}

/// Every slice as long as `q` (`expected`): the error names the first that is not.
fn same_lengths(expected: usize, given: &[(&'static str, usize)]) -> Result<(), ModelError> {
    match given.iter().find(|&&(_, found)| found != expected) {
        Some(&(what, found)) => Err(ModelError::WrongLength {
            what,
            expected,
            found,
        }),
        None => Ok(()),
    }
}

/// One to [`LANES`] matrices as lanes; a short chunk repeats its first matrix in the lanes
/// it does not fill, so those lanes compute something finite that is never read. Written
/// as loops over entries: nalgebra's element-wise constructors go through iterators, which
/// the compiler does not flatten for lanes.
fn pack<const R: usize, const C: usize>(items: &[SMatrix<f64, R, C>]) -> SMatrix<Lanes, R, C> {
    let lanes: [&SMatrix<f64, R, C>; LANES] =
        std::array::from_fn(|lane| items.get(lane).unwrap_or(&items[0]));
    let mut packed = zeros::<Lanes, R, C>();
    for j in 0..C {
        for i in 0..R {
            packed[(i, j)] = Lanes::from([
                lanes[0][(i, j)],
                lanes[1][(i, j)],
                lanes[2][(i, j)],
                lanes[3][(i, j)],
            ]);
        }
    }
    packed
}

/// Every lane of a matrix of lanes, lane `k` at `k`.
fn unpack<const R: usize, const C: usize>(x: &SMatrix<Lanes, R, C>) -> [SMatrix<f64, R, C>; LANES] {
    let mut lanes = [zeros::<f64, R, C>(); LANES];
    for j in 0..C {
        for i in 0..R {
            let values: [f64; LANES] = x[(i, j)].into();
            for (lane, value) in lanes.iter_mut().zip(values) {
                lane[(i, j)] = value;
            }
        }
    }
    lanes
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runtime::solve_positive_definite;
    use nalgebra::{SMatrix, SVector};

    /// Lanes factor independently: an indefinite or NaN lane is flagged alone, and every
    /// positive definite lane solves as if it were factored by itself.
    #[test]
    fn each_lane_is_factored_on_its_own() {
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
        let (factor, positive) = StructuredLdlt::factor(&m, &full);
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
