//! An object-safe `f64` view of a model, [`Model`], for registries and tools that pick a
//! model by id at run time, and [`ModelVisitor`] for generic code run on such a pick.
use super::error::ModelError;
use super::info::{CoordinateInfo, InputInfo, ParameterInfo};
use super::linearization::Linearization;
use super::model::LagrangianModel;
use crate::runtime::StateJacobians;
use nalgebra::{DMatrix, DVector, SMatrix, SVector};
use std::marker::PhantomData;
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
    /// What a view of the model draws.
    fn visual_scene(&self) -> &'static super::visual::Scene;
    /// The positions of the view's points (3 × points), after checking lengths; not the
    /// domain, so a view can draw a run that left it (`on_domain_exit = "report"`).
    fn visual_positions(&self, params: &[f64], q: &[f64]) -> Result<DMatrix<f64>, ModelError>;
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
        M::params_from_slice(values).ok_or(ModelError::WrongLength {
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
    fn visual_scene(&self) -> &'static super::visual::Scene {
        &M::VISUAL
    }
    fn visual_positions(&self, params: &[f64], q: &[f64]) -> Result<DMatrix<f64>, ModelError> {
        let p = Self::params(params)?;
        let q: SVector<f64, N> = state("q", q)?;
        Ok(M::visual_positions(&p, &q))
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
        let StateJacobians {
            by_coordinates: by_q,
            by_velocities: by_qd,
        } = M::generalized_forces_derivatives(&p, &q, &qd, u)?;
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
        let StateJacobians {
            by_coordinates: by_q,
            by_velocities: by_qd,
        } = M::inverse_dynamics_derivatives(&p, &q, &qd, &qdd);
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
