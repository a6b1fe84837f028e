//! Derive stage: energies → Euler–Lagrange quantities.
//!
//! In: an [`Expanded`] model (T quadratic in q̇, V free of q̇). Out: [`Derived`]: the mass
//! matrix M, the Christoffel-form Coriolis matrix C, the gravity vector G, Ṁ, T and V,
//! all as polynomials in the same algebra.
//!
//! M is read off T's coefficients (T = ½ q̇ᵀ M q̇, so M_ii is twice the coefficient of
//! q̇_i² and M_ij the coefficient of q̇_i q̇_j), which equals ∂²T/∂q̇_i∂q̇_j exactly and
//! costs no differentiation. Each ∂M_ij/∂q_k is computed once and shared by C and Ṁ.

use crate::expand::Expanded;
use crate::symbolic::{AlgebraError, Coef, Monomial, Poly};
use num_traits::One;

/// Euler–Lagrange quantities of one model, `M(q) q̈ + C(q, q̇) q̇ + G(q) = τ`.
pub struct Derived {
    /// M(q), symmetric.
    pub mass_matrix: Vec<Vec<Poly>>,
    /// C(q, q̇) from Christoffel symbols of the first kind, so Ṁ − 2C is skew-symmetric.
    pub coriolis_matrix: Vec<Vec<Poly>>,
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
}

/// Derives M, C, G, Ṁ from the energies of `model`.
pub fn derive(model: &mut Expanded) -> Result<Derived, AlgebraError> {
    let n = model.coordinates.len();
    let vel = model.velocity_atoms.clone();
    let half = Coef::new(1.into(), 2.into());

    let mut mass = vec![vec![Poly::zero(); n]; n];
    for i in 0..n {
        for j in i..n {
            let m = Monomial::from_pairs(vec![(vel[i], 1), (vel[j], 1)]);
            let c = model.kinetic.coefficient_of(&vel, &m);
            mass[i][j] = if i == j {
                c.scale(&Coef::from_integer(2.into()))
            } else {
                c
            };
            mass[j][i] = mass[i][j].clone();
        }
    }

    // dm[i][j][k] = ∂M_ij/∂q_k, computed for i ≤ j and mirrored.
    let mut dm = vec![vec![vec![Poly::zero(); n]; n]; n];
    for i in 0..n {
        for j in i..n {
            for (k, &coordinate) in model.coordinates.iter().enumerate() {
                let d = model.algebra.diff(&mass[i][j], coordinate)?;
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
                let gamma = dm[i][j][k]
                    .add(&dm[i][k][j])
                    .add(&dm[j][k][i].scale(&-Coef::one()))
                    .scale(&half);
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
                    let term = model.algebra.mul(gamma, &velocity(k))?;
                    c = c.add(&term);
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
                    acc = acc.add(&model.algebra.mul(d, &velocity(k))?);
                }
            }
            mass_dot[j][i] = acc.clone();
            mass_dot[i][j] = acc;
        }
    }

    let mut gravity = Vec::with_capacity(n);
    for &coordinate in &model.coordinates {
        gravity.push(model.algebra.diff(&model.potential, coordinate)?);
    }

    let mut gravity_jacobian = vec![vec![Poly::zero(); n]; n];
    for (i, g) in gravity.iter().enumerate() {
        for (j, &coordinate) in model.coordinates.iter().enumerate().skip(i) {
            let d = model.algebra.diff(g, coordinate)?;
            gravity_jacobian[j][i] = d.clone();
            gravity_jacobian[i][j] = d;
        }
    }

    Ok(Derived {
        mass_matrix: mass,
        coriolis_matrix: coriolis,
        christoffel,
        gravity_vector: gravity,
        mass_matrix_dot: mass_dot,
        gravity_jacobian,
        kinetic_energy: model.kinetic.clone(),
        potential_energy: model.potential.clone(),
    })
}
