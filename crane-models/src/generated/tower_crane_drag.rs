// @generated from models/tower_crane_drag.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Tower crane: slewing jib, trolley and a payload with quadratic wind drag.
//!
//! Source: representative small tower crane; payload drag F = -c_d |v_rel| v_rel with c_d = rho c_D A / 2.
//!
//! Generated from `models/tower_crane_drag.toml`.
//!
//! # Equations of motion
//!
//! M(q) q̈ + C(q, q̇) q̇ + G(q) = τ(q, q̇, u) with q = (phi, r, theta_1, theta_2), as derived, before factoring (`x_dot` is the velocity of `x`; entries not listed are zero).
//!
//! M, the mass matrix (symmetric: its upper triangle):
//!
//! ```text
//! M[0][0] = 2*r*m_p*L*sin(theta_1)*cos(theta_2) + r^2*m_t + r^2*m_p + J_s + m_p*L^2
//!           - m_p*L^2*cos(theta_1)^2*cos(theta_2)^2
//! M[0][1] = -m_p*L*sin(theta_2)
//! M[0][2] = -m_p*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//! M[0][3] = r*m_p*L*cos(theta_2) + m_p*L^2*sin(theta_1)
//! M[1][1] = m_t + m_p
//! M[1][2] = m_p*L*cos(theta_1)*cos(theta_2)
//! M[1][3] = -m_p*L*sin(theta_1)*sin(theta_2)
//! M[2][2] = m_p*L^2*cos(theta_2)^2
//! M[3][3] = m_p*L^2
//! ```
//!
//! C q̇, the Coriolis and centrifugal forces (C from Christoffel symbols):
//!
//! ```text
//! Cqd[0] = 2*r*phi_dot*r_dot*m_t + 2*r*phi_dot*r_dot*m_p
//!          + 2*r*phi_dot*theta_1_dot*m_p*L*cos(theta_1)*cos(theta_2)
//!          - 2*r*phi_dot*theta_2_dot*m_p*L*sin(theta_1)*sin(theta_2)
//!          - r*theta_2_dot^2*m_p*L*sin(theta_2) + 2*phi_dot*r_dot*m_p*L*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*theta_1_dot*m_p*L^2*sin(theta_1)*cos(theta_1)*cos(theta_2)^2
//!          + 2*phi_dot*theta_2_dot*m_p*L^2*cos(theta_1)^2*sin(theta_2)*cos(theta_2)
//!          + 2*theta_1_dot*theta_2_dot*m_p*L^2*cos(theta_1)
//!          - 2*theta_1_dot*theta_2_dot*m_p*L^2*cos(theta_1)*cos(theta_2)^2
//!          + theta_1_dot^2*m_p*L^2*sin(theta_1)*sin(theta_2)*cos(theta_2)
//! Cqd[1] = -r*phi_dot^2*m_t - r*phi_dot^2*m_p - 2*phi_dot*theta_2_dot*m_p*L*cos(theta_2)
//!          - phi_dot^2*m_p*L*sin(theta_1)*cos(theta_2)
//!          - 2*theta_1_dot*theta_2_dot*m_p*L*cos(theta_1)*sin(theta_2)
//!          - theta_1_dot^2*m_p*L*sin(theta_1)*cos(theta_2)
//!          - theta_2_dot^2*m_p*L*sin(theta_1)*cos(theta_2)
//! Cqd[2] = -r*phi_dot^2*m_p*L*cos(theta_1)*cos(theta_2)
//!          - 2*phi_dot*theta_2_dot*m_p*L^2*cos(theta_1)*cos(theta_2)^2
//!          - phi_dot^2*m_p*L^2*sin(theta_1)*cos(theta_1)*cos(theta_2)^2
//!          - 2*theta_1_dot*theta_2_dot*m_p*L^2*sin(theta_2)*cos(theta_2)
//! Cqd[3] = r*phi_dot^2*m_p*L*sin(theta_1)*sin(theta_2) + 2*phi_dot*r_dot*m_p*L*cos(theta_2)
//!          + 2*phi_dot*theta_1_dot*m_p*L^2*cos(theta_1)*cos(theta_2)^2
//!          - phi_dot^2*m_p*L^2*cos(theta_1)^2*sin(theta_2)*cos(theta_2)
//!          + theta_1_dot^2*m_p*L^2*sin(theta_2)*cos(theta_2)
//! ```
//!
//! G = ∂V/∂q, the gravity vector:
//!
//! ```text
//! G[2] = m_p*L*g*sin(theta_1)*cos(theta_2)
//! G[3] = m_p*L*g*cos(theta_1)*sin(theta_2)
//! ```
//!
//! B, the input map (row: coordinate, column: input):
//!
//! ```text
//! B[0][0] = 1
//! B[1][1] = 1
//! ```
//!
//! τ = B u + Q − ∂D/∂q̇, the generalized forces:
//!
//! ```text
//! tau[0] = -2*r*phi_dot*L*c_d*sin(theta_1)*cos(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          - r*theta_2_dot*L*c_d*cos(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          - r*c_d*w_x*sin(phi)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          - r^2*phi_dot*c_d*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          + phi_dot*L^2*c_d*cos(theta_1)^2*cos(theta_2)^2*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          - phi_dot*L^2*c_d*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          + r_dot*L*c_d*sin(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          + theta_1_dot*L^2*c_d*cos(theta_1)*sin(theta_2)*cos(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          - theta_2_dot*L^2*c_d*sin(theta_1)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          - L*c_d*w_x*sin(phi)*sin(theta_1)*cos(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          - L*c_d*w_x*cos(phi)*sin(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          + tau_s
//! tau[1] = phi_dot*L*c_d*sin(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          - r_dot*c_d*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2) + 2*r*phi_dot*w_x*sin(phi)
//!          + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          - theta_1_dot*L*c_d*cos(theta_1)*cos(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          + theta_2_dot*L*c_d*sin(theta_1)*sin(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          + c_d*w_x*cos(phi)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          + F_r
//! tau[2] = phi_dot*L^2*c_d*cos(theta_1)*sin(theta_2)*cos(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          - r_dot*L*c_d*cos(theta_1)*cos(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          - theta_1_dot*L^2*c_d*cos(theta_2)^2*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          + L*c_d*w_x*cos(phi)*cos(theta_1)*cos(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//! tau[3] = -r*phi_dot*L*c_d*cos(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          - phi_dot*L^2*c_d*sin(theta_1)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          + r_dot*L*c_d*sin(theta_1)*sin(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          - theta_2_dot*L^2*c_d*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          - L*c_d*w_x*sin(phi)*cos(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//!          - L*c_d*w_x*cos(phi)*sin(theta_1)*sin(theta_2)*norm(2*r*phi_dot*theta_2_dot*L*cos(theta_2)
//!          + 2*r*phi_dot*w_x*sin(phi) + 2*r*phi_dot^2*L*sin(theta_1)*cos(theta_2) + r^2*phi_dot^2
//!          - 2*phi_dot*r_dot*L*sin(theta_2)
//!          - 2*phi_dot*theta_1_dot*L^2*cos(theta_1)*sin(theta_2)*cos(theta_2)
//!          + 2*phi_dot*theta_2_dot*L^2*sin(theta_1)
//!          + 2*phi_dot*L*w_x*sin(phi)*sin(theta_1)*cos(theta_2)
//!          + 2*phi_dot*L*w_x*cos(phi)*sin(theta_2) + phi_dot^2*L^2
//!          - phi_dot^2*L^2*cos(theta_1)^2*cos(theta_2)^2
//!          + 2*r_dot*theta_1_dot*L*cos(theta_1)*cos(theta_2)
//!          - 2*r_dot*theta_2_dot*L*sin(theta_1)*sin(theta_2) - 2*r_dot*w_x*cos(phi) + r_dot^2
//!          - 2*theta_1_dot*L*w_x*cos(phi)*cos(theta_1)*cos(theta_2)
//!          + theta_1_dot^2*L^2*cos(theta_2)^2 + 2*theta_2_dot*L*w_x*sin(phi)*cos(theta_2)
//!          + 2*theta_2_dot*L*w_x*cos(phi)*sin(theta_1)*sin(theta_2) + theta_2_dot^2*L^2 + w_x^2)
//! ```

#![allow(non_snake_case, clippy::all)]

use ::crane_models::runtime::{
    lit, CoordinateInfo, ForwardDynamicsDerivatives, InputInfo, Interval,
    LagrangianModel, ModelError, ParameterInfo, zeros,
};
use nalgebra::{DMatrix, RealField, SMatrix, SVector, SimdRealField};

/// Parameter values, with the source's values as defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterValues<Real> {
    /// moment of inertia of the jib, counter-jib and slewing gear about the mast (unit: kg m^2).
    pub J_s: Real,
    /// trolley mass (unit: kg).
    pub m_t: Real,
    /// payload mass (unit: kg).
    pub m_p: Real,
    /// rope length from the trolley to the payload (unit: m).
    pub L: Real,
    /// acceleration due to gravity (unit: m/s^2).
    pub g: Real,
    /// drag constant rho c_D A / 2 of the payload (air 1.2 kg/m^3, c_D 1, A 1 m^2) (unit: kg/m).
    pub c_d: Real,
    /// wind velocity along the world's x axis (unit: m/s).
    pub w_x: Real,
}

/// The parameters as the functions take them: their values, read through `Deref`
/// (`params.m`) and never written, and what the functions compute from them alone,
/// computed once by [`Params::new`]. Changing a value means building `Params` again,
/// so nothing computed from the values can go stale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params<Real> {
    values: ParameterValues<Real>,
    /// `p0 = L*m_p`
    p0: Real,
    /// `p1 = m_p*L^2`
    p1: Real,
    /// `p2 = m_p + m_t`
    p2: Real,
    /// `p3 = L*m_p*g`
    p3: Real,
    /// `p4 = 2*L*m_p`
    p4: Real,
    /// `p5 = w_x*c_d`
    p5: Real,
    /// `p6 = w_x^2`
    p6: Real,
    /// `p7 = L^2`
    p7: Real,
    /// `p8 = L*c_d`
    p8: Real,
    /// `p9 = L^2*c_d`
    p9: Real,
}

impl<Real: SimdRealField + Copy> Params<Real> {
    /// The parameters from their values, with everything computed from them alone.
    pub fn new(values: ParameterValues<Real>) -> Self {
        let m_t = values.m_t;
        let m_p = values.m_p;
        let L = values.L;
        let g = values.g;
        let c_d = values.c_d;
        let w_x = values.w_x;
        let t0 = L * m_p;
        let t1 = L * L;
        Params {
            values,
            p0: t0,
            p1: m_p * t1,
            p2: m_p + m_t,
            p3: t0 * g,
            p4: t0 * lit::<Real>(2.0),
            p5: w_x * c_d,
            p6: w_x * w_x,
            p7: t1,
            p8: L * c_d,
            p9: t1 * c_d,
        }
    }

    /// The values.
    pub fn values(&self) -> &ParameterValues<Real> {
        &self.values
    }
}

impl<Real> ::core::ops::Deref for Params<Real> {
    type Target = ParameterValues<Real>;
    fn deref(&self) -> &ParameterValues<Real> {
        &self.values
    }
}

/// Tower crane: slewing jib, trolley and a payload with quadratic wind drag (`models/tower_crane_drag.toml`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TowerCraneDrag;

impl LagrangianModel<4> for TowerCraneDrag {
    type Params<Real: SimdRealField + Copy> = Params<Real>;
    const ID: &'static str = "tower_crane_drag";
    const NAME: &'static str = "TowerCraneDrag";
    const TITLE: &'static str = "Tower crane: slewing jib, trolley and a payload with quadratic wind drag";
    const SOURCE: &'static str = "representative small tower crane; payload drag F = -c_d |v_rel| v_rel with c_d = rho c_D A / 2";
    const COORDINATES: &'static [CoordinateInfo] = &[
        CoordinateInfo {
            name: "phi",
            unit: "rad",
            doc: "slew angle of the jib about the mast, from the world's x axis",
            actuated: false,
            domain: Interval {
                lower: None,
                upper: None,
                lower_inclusive: false,
                upper_inclusive: false,
                text: "",
            },
        },
        CoordinateInfo {
            name: "r",
            unit: "m",
            doc: "radius of the trolley along the jib",
            actuated: false,
            domain: Interval {
                lower: Some(1.0),
                upper: Some(40.0),
                lower_inclusive: false,
                upper_inclusive: false,
                text: "1 < r < 40",
            },
        },
        CoordinateInfo {
            name: "theta_1",
            unit: "rad",
            doc: "payload swing in the jib's vertical plane, outwards positive",
            actuated: false,
            domain: Interval {
                lower: Some(-1.5707963267948966),
                upper: Some(1.5707963267948966),
                lower_inclusive: false,
                upper_inclusive: false,
                text: "abs(theta_1) < pi/2",
            },
        },
        CoordinateInfo {
            name: "theta_2",
            unit: "rad",
            doc: "payload swing across the jib's plane",
            actuated: false,
            domain: Interval {
                lower: Some(-1.5707963267948966),
                upper: Some(1.5707963267948966),
                lower_inclusive: false,
                upper_inclusive: false,
                text: "abs(theta_2) < pi/2",
            },
        },
    ];
    const PARAMETERS: &'static [ParameterInfo] = &[
        ParameterInfo {
            name: "J_s",
            unit: "kg m^2",
            doc: "moment of inertia of the jib, counter-jib and slewing gear about the mast",
            default: 40000.0,
        },
        ParameterInfo {
            name: "m_t",
            unit: "kg",
            doc: "trolley mass",
            default: 150.0,
        },
        ParameterInfo {
            name: "m_p",
            unit: "kg",
            doc: "payload mass",
            default: 500.0,
        },
        ParameterInfo {
            name: "L",
            unit: "m",
            doc: "rope length from the trolley to the payload",
            default: 12.0,
        },
        ParameterInfo {
            name: "g",
            unit: "m/s^2",
            doc: "acceleration due to gravity",
            default: 9.81,
        },
        ParameterInfo {
            name: "c_d",
            unit: "kg/m",
            doc: "drag constant rho c_D A / 2 of the payload (air 1.2 kg/m^3, c_D 1, A 1 m^2)",
            default: 0.6,
        },
        ParameterInfo {
            name: "w_x",
            unit: "m/s",
            doc: "wind velocity along the world's x axis",
            default: 5.0,
        },
    ];
    const INPUTS: &'static [InputInfo] = &[
        InputInfo {
            name: "tau_s",
            unit: "N m",
            doc: "slewing motor torque",
            min: Some(-200000.0),
            max: Some(200000.0),
            acts_on: Some(0),
        },
        InputInfo {
            name: "F_r",
            unit: "N",
            doc: "trolley drive force along the jib",
            min: Some(-5000.0),
            max: Some(5000.0),
            acts_on: Some(1),
        },
    ];
    const CHOLESKY_PATTERN: [[bool; 4]; 4] = [
        [true, true, true, true],
        [true, true, true, true],
        [true, true, true, true],
        [true, true, true, true],
    ];
    fn params_from_slice<Real: SimdRealField + Copy>(
        values: &[Real],
    ) -> Option<Params<Real>> {
        if values.len() != 7 {
            return None;
        }
        Some(
            Params::new(ParameterValues {
                J_s: values[0],
                m_t: values[1],
                m_p: values[2],
                L: values[3],
                g: values[4],
                c_d: values[5],
                w_x: values[6],
            }),
        )
    }

    fn params_to_vec<Real: SimdRealField + Copy>(params: &Params<Real>) -> Vec<Real> {
        vec![
            params.J_s, params.m_t, params.m_p, params.L, params.g, params.c_d, params
            .w_x
        ]
    }

    fn mass_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let r = q[1];
        let theta_1 = q[2];
        let theta_2 = q[3];
        let J_s = params.J_s;
        let m_t = params.m_t;
        let m_p = params.m_p;
        let L = params.L;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let t0 = cos_theta_2 * cos_theta_2;
        let t1 = r * r;
        let t2 = cos_theta_1 * cos_theta_2;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = (L
            * (L * (lit::<Real>(1.0) - cos_theta_1 * cos_theta_1 * t0)
                + cos_theta_2 * r * sin_theta_1 * lit::<Real>(2.0)) + t1) * m_p
            + t1 * m_t + J_s;
        mass[(0, 1)] = -sin_theta_2 * p0;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = -sin_theta_2 * t2 * p1;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = p0 * (cos_theta_2 * r + L * sin_theta_1);
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p2;
        mass[(1, 2)] = p0 * t2;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -sin_theta_1 * sin_theta_2 * p0;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = t0 * p1;
        mass[(3, 3)] = p1;
        mass
    }

    fn coriolis_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let r = q[1];
        let theta_1 = q[2];
        let theta_2 = q[3];
        let phi_dot = qd[0];
        let r_dot = qd[1];
        let theta_1_dot = qd[2];
        let theta_2_dot = qd[3];
        let L = params.L;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let t0 = cos_theta_2 * p0;
        let t1 = p2 * r + sin_theta_1 * t0;
        let t2 = cos_theta_2 * L;
        let t3 = t0 * (r + sin_theta_1 * t2) * cos_theta_1;
        let t4 = r * sin_theta_1 - t2 * cos_theta_1 * cos_theta_1;
        let t5 = p0 * sin_theta_2;
        let t6 = theta_2_dot * t5;
        let t7 = t1 * phi_dot;
        let t8 = t3 * phi_dot;
        let t9 = p1 * cos_theta_2 * sin_theta_2;
        let t10 = sin_theta_1 * theta_1_dot;
        let t11 = cos_theta_1 * p1;
        let t12 = sin_theta_2 * sin_theta_2 * t11;
        let t13 = t4 * t5 * phi_dot;
        let t14 = t0 * phi_dot;
        let t15 = t11 * cos_theta_2 * cos_theta_2;
        let t16 = phi_dot * t15 + theta_1_dot * t9;
        let mut coriolis = zeros::<Real, 4, 4>();
        coriolis[(0, 0)] = t1 * r_dot + theta_1_dot * t3 - t4 * t6;
        coriolis[(0, 1)] = t7;
        coriolis[(0, 2)] = t8 + t9 * t10 + theta_2_dot * t12;
        coriolis[(0, 3)] = theta_1_dot * t12 - t13 - r * t6;
        coriolis[(1, 0)] = -(t7 + t0 * theta_2_dot);
        coriolis[(1, 2)] = -(t0 * t10 + cos_theta_1 * t6);
        coriolis[(1, 3)] = -(t14 + theta_1_dot * cos_theta_1 * t5
            + sin_theta_1 * t0 * theta_2_dot);
        coriolis[(2, 0)] = -(t8 + theta_2_dot * t15);
        coriolis[(2, 2)] = -theta_2_dot * t9;
        coriolis[(2, 3)] = -t16;
        coriolis[(3, 0)] = t13 + t0 * r_dot + theta_1_dot * t15;
        coriolis[(3, 1)] = t14;
        coriolis[(3, 2)] = t16;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> SVector<Real, 4> {
        let theta_1 = q[2];
        let theta_2 = q[3];
        let p3 = params.p3;
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = sin_theta_1 * cos_theta_2 * p3;
        gravity[3] = p3 * cos_theta_1 * sin_theta_2;
        gravity
    }

    fn mass_matrix_dot<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let r = q[1];
        let theta_1 = q[2];
        let theta_2 = q[3];
        let r_dot = qd[1];
        let theta_1_dot = qd[2];
        let theta_2_dot = qd[3];
        let m_t = params.m_t;
        let m_p = params.m_p;
        let L = params.L;
        let p0 = params.p0;
        let p1 = params.p1;
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t0 = cos_theta_2 * sin_theta_1;
        let t1 = theta_2_dot * sin_theta_2;
        let t2 = L * cos_theta_1;
        let t3 = theta_1_dot * sin_theta_2;
        let mut mass_dot = zeros::<Real, 4, 4>();
        mass_dot[(0, 0)] = ((L
            * (cos_theta_2
                * (cos_theta_1 * ((r + L * t0) * theta_1_dot + t1 * t2)
                    + sin_theta_1 * r_dot) - r * sin_theta_1 * t1) + r * r_dot) * m_p
            + r * r_dot * m_t) * lit::<Real>(2.0);
        mass_dot[(0, 1)] = -cos_theta_2 * theta_2_dot * p0;
        mass_dot[(1, 0)] = mass_dot[(0, 1)];
        mass_dot[(0, 2)] = (cos_theta_1 * theta_2_dot
            * (lit::<Real>(1.0) - lit::<Real>(2.0) * cos_theta_2 * cos_theta_2)
            + t0 * t3) * p1;
        mass_dot[(2, 0)] = mass_dot[(0, 2)];
        mass_dot[(0, 3)] = -p0 * (r * t1 - cos_theta_2 * r_dot - theta_1_dot * t2);
        mass_dot[(3, 0)] = mass_dot[(0, 3)];
        mass_dot[(1, 2)] = -p0 * (t0 * theta_1_dot + cos_theta_1 * t1);
        mass_dot[(2, 1)] = mass_dot[(1, 2)];
        mass_dot[(1, 3)] = -p0 * (cos_theta_1 * t3 + t0 * theta_2_dot);
        mass_dot[(3, 1)] = mass_dot[(1, 3)];
        mass_dot[(2, 2)] = -cos_theta_2 * t1 * lit::<Real>(2.0) * p1;
        mass_dot
    }

    fn mass_coriolis_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> ::crane_models::runtime::MassCoriolisGravity<Real, 4> {
        let r = q[1];
        let theta_1 = q[2];
        let theta_2 = q[3];
        let phi_dot = qd[0];
        let r_dot = qd[1];
        let theta_1_dot = qd[2];
        let theta_2_dot = qd[3];
        let J_s = params.J_s;
        let m_t = params.m_t;
        let m_p = params.m_p;
        let L = params.L;
        let g = params.g;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t0 = cos_theta_1 * cos_theta_1;
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let t1 = cos_theta_2 * cos_theta_2;
        let t2 = r * r;
        let t3 = sin_theta_2 * p0;
        let t4 = cos_theta_1 * p1;
        let t5 = cos_theta_2 * sin_theta_2;
        let t6 = cos_theta_2 * p0;
        let t7 = sin_theta_1 * t6;
        let t8 = r * p2 + t7;
        let t9 = L * cos_theta_2;
        let t10 = t6 * cos_theta_1 * (r + sin_theta_1 * t9);
        let t11 = t3 * (r * sin_theta_1 - t0 * t9);
        let t12 = t8 * phi_dot;
        let t13 = t10 * phi_dot;
        let t14 = p1 * t5;
        let t15 = t4 * sin_theta_2 * sin_theta_2;
        let t16 = t11 * phi_dot;
        let t17 = cos_theta_1 * t3;
        let t18 = t6 * phi_dot;
        let t19 = t1 * t4;
        let t20 = phi_dot * t19 + theta_1_dot * t14;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = (L
            * (L * (lit::<Real>(1.0) - t0 * t1)
                + cos_theta_2 * r * sin_theta_1 * lit::<Real>(2.0)) + t2) * m_p
            + t2 * m_t + J_s;
        mass[(0, 1)] = -t3;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = -t4 * t5;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = p0 * (cos_theta_2 * r + L * sin_theta_1);
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p2;
        mass[(1, 2)] = cos_theta_1 * t6;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -sin_theta_1 * t3;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = t1 * p1;
        mass[(3, 3)] = p1;
        let mut coriolis = zeros::<Real, 4, 4>();
        coriolis[(0, 0)] = t8 * r_dot + theta_1_dot * t10 - theta_2_dot * t11;
        coriolis[(0, 1)] = t12;
        coriolis[(0, 2)] = t13 + sin_theta_1 * theta_1_dot * t14 + theta_2_dot * t15;
        coriolis[(0, 3)] = theta_1_dot * t15 - t16 - r * t3 * theta_2_dot;
        coriolis[(1, 0)] = -(t12 + t6 * theta_2_dot);
        coriolis[(1, 2)] = -(t7 * theta_1_dot + theta_2_dot * t17);
        coriolis[(1, 3)] = -(t18 + theta_1_dot * t17 + t7 * theta_2_dot);
        coriolis[(2, 0)] = -(t13 + theta_2_dot * t19);
        coriolis[(2, 2)] = -theta_2_dot * t14;
        coriolis[(2, 3)] = -t20;
        coriolis[(3, 0)] = t16 + t6 * r_dot + theta_1_dot * t19;
        coriolis[(3, 1)] = t18;
        coriolis[(3, 2)] = t20;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = t7 * g;
        gravity[3] = t17 * g;
        ::crane_models::runtime::MassCoriolisGravity {
            mass_matrix: mass,
            coriolis_matrix: coriolis,
            gravity_vector: gravity,
        }
    }

    fn mass_coriolis_force_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> ::crane_models::runtime::MassCoriolisForceGravity<Real, 4> {
        let r = q[1];
        let theta_1 = q[2];
        let theta_2 = q[3];
        let phi_dot = qd[0];
        let r_dot = qd[1];
        let theta_1_dot = qd[2];
        let theta_2_dot = qd[3];
        let J_s = params.J_s;
        let m_t = params.m_t;
        let m_p = params.m_p;
        let L = params.L;
        let g = params.g;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t0 = cos_theta_1 * cos_theta_1;
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let t1 = cos_theta_2 * cos_theta_2;
        let t2 = r * r;
        let t3 = sin_theta_2 * p0;
        let t4 = cos_theta_2 * sin_theta_2;
        let t5 = cos_theta_2 * p0;
        let t6 = r * p2 + sin_theta_1 * t5;
        let t7 = lit::<Real>(2.0) * phi_dot;
        let t8 = r_dot * t7;
        let t9 = cos_theta_1 * t7;
        let t10 = L * cos_theta_2;
        let t11 = t5 * (r + sin_theta_1 * t10);
        let t12 = sin_theta_1 * theta_1_dot;
        let t13 = p1 * theta_1_dot;
        let t14 = t4 * t13;
        let t15 = cos_theta_1 * lit::<Real>(2.0);
        let t16 = r * sin_theta_1 - t0 * t10;
        let t17 = t3 * theta_2_dot;
        let t18 = t5 * theta_2_dot;
        let t19 = t1 * t9;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = (L
            * (L * (lit::<Real>(1.0) - t0 * t1)
                + cos_theta_2 * r * sin_theta_1 * lit::<Real>(2.0)) + t2) * m_p
            + t2 * m_t + J_s;
        mass[(0, 1)] = -t3;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = -cos_theta_1 * p1 * t4;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = p0 * (cos_theta_2 * r + L * sin_theta_1);
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p2;
        mass[(1, 2)] = cos_theta_1 * t5;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -sin_theta_1 * t3;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = t1 * p1;
        mass[(3, 3)] = p1;
        let mut coriolis_force = zeros::<Real, 4, 1>();
        coriolis_force[0] = t6 * t8 + theta_1_dot * t9 * t11 + t12 * t14
            + t13 * theta_2_dot * sin_theta_2 * sin_theta_2 * t15 - t7 * t16 * t17
            - r * theta_2_dot * t17;
        coriolis_force[1] = -(phi_dot * t6 * phi_dot + t7 * t18 + t5 * theta_1_dot * t12
            + theta_1_dot * t15 * t17 + sin_theta_1 * theta_2_dot * t18);
        coriolis_force[2] = -(phi_dot * t11 * cos_theta_1 * phi_dot
            + p1 * theta_2_dot * t19 + lit::<Real>(2.0) * t14 * theta_2_dot);
        coriolis_force[3] = t3 * phi_dot * phi_dot * t16 + t5 * t8 + t13 * t19
            + theta_1_dot * t14;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = sin_theta_1 * t5 * g;
        gravity[3] = cos_theta_1 * t3 * g;
        ::crane_models::runtime::MassCoriolisForceGravity {
            mass_matrix: mass,
            coriolis_force: coriolis_force,
            gravity_vector: gravity,
        }
    }

    fn gravity_jacobian<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let theta_1 = q[2];
        let theta_2 = q[3];
        let p3 = params.p3;
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let t0 = cos_theta_1 * cos_theta_2 * p3;
        let mut stiffness = zeros::<Real, 4, 4>();
        stiffness[(2, 2)] = t0;
        stiffness[(2, 3)] = -p3 * sin_theta_1 * sin_theta_2;
        stiffness[(3, 2)] = stiffness[(2, 3)];
        stiffness[(3, 3)] = t0;
        stiffness
    }

    fn kinetic_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> Real {
        let r = q[1];
        let theta_1 = q[2];
        let theta_2 = q[3];
        let phi_dot = qd[0];
        let r_dot = qd[1];
        let theta_1_dot = qd[2];
        let theta_2_dot = qd[3];
        let J_s = params.J_s;
        let m_t = params.m_t;
        let m_p = params.m_p;
        let L = params.L;
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let t0 = cos_theta_2 * cos_theta_2;
        let t1 = cos_theta_1 * cos_theta_2;
        let t2 = r * r;
        let t3 = r_dot * r_dot;
        ((L
            * (phi_dot
                * (L
                    * (phi_dot * (lit::<Real>(1.0) - cos_theta_1 * cos_theta_1 * t0)
                        - (theta_1_dot * sin_theta_2 * t1 - theta_2_dot * sin_theta_1)
                            * lit::<Real>(2.0))
                    + lit::<Real>(2.0)
                        * (cos_theta_2 * (theta_2_dot + phi_dot * sin_theta_1) * r
                            - sin_theta_2 * r_dot))
                + lit::<Real>(2.0) * r_dot
                    * (theta_1_dot * t1 - sin_theta_2 * theta_2_dot * sin_theta_1)
                + L * (t0 * theta_1_dot * theta_1_dot + theta_2_dot * theta_2_dot))
            + t2 * phi_dot * phi_dot + t3) * m_p + phi_dot * phi_dot * (t2 * m_t + J_s)
            + t3 * m_t) * lit::<Real>(0.5)
    }

    fn potential_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> Real {
        let theta_1 = q[2];
        let theta_2 = q[3];
        let m_p = params.m_p;
        let L = params.L;
        let g = params.g;
        let cos_theta_1 = theta_1.simd_cos();
        let cos_theta_2 = theta_2.simd_cos();
        (lit::<Real>(1.0) - cos_theta_1 * cos_theta_2) * m_p * L * g
    }

    fn inverse_dynamics<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
        qdd: &SVector<Real, 4>,
    ) -> SVector<Real, 4> {
        let r = q[1];
        let theta_1 = q[2];
        let theta_2 = q[3];
        let phi_dot = qd[0];
        let r_dot = qd[1];
        let theta_1_dot = qd[2];
        let theta_2_dot = qd[3];
        let phi_ddot = qdd[0];
        let r_ddot = qdd[1];
        let theta_1_ddot = qdd[2];
        let theta_2_ddot = qdd[3];
        let J_s = params.J_s;
        let m_t = params.m_t;
        let m_p = params.m_p;
        let L = params.L;
        let g = params.g;
        let p0 = params.p0;
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t0 = phi_dot * sin_theta_1;
        let t1 = lit::<Real>(2.0) * theta_1_dot;
        let t2 = phi_dot * lit::<Real>(2.0);
        let t3 = cos_theta_1 * theta_2_dot;
        let t4 = theta_1_dot * theta_1_dot;
        let t5 = sin_theta_1 * theta_2_ddot;
        let t6 = phi_ddot * r + t2 * r_dot;
        let t7 = phi_dot * phi_dot;
        let t8 = r * t7;
        let t9 = t8 - r_ddot;
        let t10 = cos_theta_1 * phi_dot;
        let mut tau = zeros::<Real, 4, 1>();
        tau[0] = (L
            * (cos_theta_2
                * (L
                    * (cos_theta_1
                        * (cos_theta_2
                            * ((t0 - theta_2_dot) * t1 - cos_theta_1 * phi_ddot)
                            + (t2 * t3 - theta_1_ddot) * sin_theta_2)
                        + sin_theta_1 * sin_theta_2 * t4)
                    + (cos_theta_1 * theta_1_dot * t2
                        + sin_theta_1 * lit::<Real>(2.0) * phi_ddot + theta_2_ddot) * r
                    + sin_theta_1 * t2 * r_dot) + L * (phi_ddot + t5)
                - theta_2_dot
                    * (sin_theta_2 * r * (theta_2_dot + sin_theta_1 * t2)
                        - L * cos_theta_1 * t1) - sin_theta_2 * r_ddot) + r * t6) * m_p
            + r * t6 * m_t + phi_ddot * J_s;
        tau[1] = -(m_p
            * (L
                * (cos_theta_2
                    * (sin_theta_1 * (t4 + t7 + theta_2_dot * theta_2_dot)
                        + theta_2_dot * t2 - cos_theta_1 * theta_1_ddot)
                    + sin_theta_2 * (phi_ddot + t5 + t1 * t3)) + t8 - r_ddot)
            + m_t * t9);
        tau[2] = -cos_theta_2
            * (L
                * (cos_theta_1
                    * (cos_theta_2 * phi_dot * (t0 + theta_2_dot * lit::<Real>(2.0))
                        + phi_ddot * sin_theta_2) + theta_2_dot * t1 * sin_theta_2
                    - cos_theta_2 * theta_1_ddot) + cos_theta_1 * t9 - sin_theta_1 * g)
            * p0;
        tau[3] = p0
            * (L
                * (theta_2_ddot + sin_theta_1 * phi_ddot
                    + cos_theta_2
                        * (sin_theta_2 * t4
                            - t10 * (sin_theta_2 * t10 - cos_theta_2 * t1)))
                + sin_theta_2 * (sin_theta_1 * t9 + cos_theta_1 * g) + cos_theta_2 * t6);
        tau
    }

    fn inverse_dynamics_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
        qdd: &SVector<Real, 4>,
    ) -> ::crane_models::runtime::StateJacobians<Real, 4> {
        let r = q[1];
        let theta_1 = q[2];
        let theta_2 = q[3];
        let phi_dot = qd[0];
        let r_dot = qd[1];
        let theta_1_dot = qd[2];
        let theta_2_dot = qd[3];
        let phi_ddot = qdd[0];
        let r_ddot = qdd[1];
        let theta_1_ddot = qdd[2];
        let theta_2_ddot = qdd[3];
        let m_t = params.m_t;
        let m_p = params.m_p;
        let L = params.L;
        let g = params.g;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p4 = params.p4;
        let t0 = phi_dot * lit::<Real>(2.0);
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t1 = theta_1_dot * cos_theta_1;
        let t2 = t0 * t1 + lit::<Real>(2.0) * sin_theta_1 * phi_ddot + theta_2_ddot;
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let t3 = t0 * sin_theta_1 + theta_2_dot;
        let t4 = theta_2_dot * sin_theta_2;
        let t5 = phi_ddot * r + phi_dot * r_dot;
        let t6 = theta_1_dot * sin_theta_1;
        let t7 = cos_theta_1 * phi_ddot;
        let t8 = phi_dot * cos_theta_1;
        let t9 = t1 * sin_theta_2;
        let t10 = cos_theta_1 * cos_theta_1;
        let t11 = lit::<Real>(2.0) * t10;
        let t12 = sin_theta_1 * theta_2_dot;
        let t13 = lit::<Real>(2.0) * cos_theta_2;
        let t14 = phi_ddot * cos_theta_2;
        let t15 = sin_theta_2 * theta_1_ddot;
        let t16 = r * t8;
        let t17 = cos_theta_1 * L;
        let t18 = cos_theta_1 * theta_2_dot;
        let t19 = t0 * t18;
        let t20 = phi_dot * sin_theta_1;
        let t21 = lit::<Real>(2.0) * theta_1_dot;
        let t22 = cos_theta_2 * cos_theta_2;
        let t23 = theta_1_dot * theta_1_dot;
        let t24 = sin_theta_1 * sin_theta_2;
        let t25 = phi_dot * phi_dot;
        let t26 = t23 + t25 + theta_2_dot * theta_2_dot;
        let t27 = cos_theta_2 * p0;
        let t28 = sin_theta_1 * r;
        let t29 = cos_theta_2 * L;
        let t30 = L * t13;
        let t31 = phi_ddot * sin_theta_2;
        let t32 = cos_theta_1 * g;
        let t33 = r + sin_theta_1 * t29;
        let t34 = r * p2 + sin_theta_1 * t27;
        let t35 = cos_theta_2 * t8 + theta_1_dot * sin_theta_2;
        let t36 = t13 * p0;
        let t37 = t13 * p1;
        let t38 = t35 * t37;
        let mut dtau_dq = zeros::<Real, 4, 4>();
        dtau_dq[(0, 1)] = ((t2 * cos_theta_2 - t3 * t4) * L + lit::<Real>(2.0) * t5)
            * m_p + lit::<Real>(2.0) * t5 * m_t;
        dtau_dq[(0, 2)] = -(cos_theta_2
            * (lit::<Real>(2.0) * (r * (phi_dot * t6 - t7) - r_dot * t8)
                - L
                    * (theta_1_dot
                        * (t9 - (phi_dot * (lit::<Real>(1.0) - t11) - t12) * t13)
                        - sin_theta_1
                            * (lit::<Real>(2.0) * cos_theta_1 * (t0 * t4 - t14) - t15)))
            + lit::<Real>(2.0) * theta_2_dot * (sin_theta_2 * t16 + L * t6)
            - theta_2_ddot * t17) * p0;
        dtau_dq[(0, 3)] = -p0
            * (L
                * (cos_theta_1
                    * (t19
                        + t13
                            * (sin_theta_2 * ((t20 - theta_2_dot) * t21 - t7)
                                - cos_theta_2 * (t19 - theta_1_ddot)) - theta_1_ddot)
                    + sin_theta_1 * (lit::<Real>(1.0) - lit::<Real>(2.0) * t22) * t23)
                + r * (t2 * sin_theta_2 + cos_theta_2 * theta_2_dot * t3)
                + t0 * r_dot * t24 + cos_theta_2 * r_ddot);
        dtau_dq[(1, 1)] = -p2 * t25;
        dtau_dq[(1, 2)] = -p0
            * (cos_theta_1 * (cos_theta_2 * t26 + theta_2_ddot * sin_theta_2)
                - sin_theta_1 * (t4 * t21 - cos_theta_2 * theta_1_ddot));
        dtau_dq[(1, 3)] = p0
            * (sin_theta_2
                * (sin_theta_1 * t26 + t0 * theta_2_dot - cos_theta_1 * theta_1_ddot)
                - cos_theta_2 * (phi_ddot + t18 * t21 + sin_theta_1 * theta_2_ddot));
        dtau_dq[(2, 1)] = -cos_theta_1 * t25 * t27;
        dtau_dq[(2, 2)] = t27
            * (phi_dot
                * (phi_dot * (t28 - (t11 - lit::<Real>(1.0)) * t29)
                    + sin_theta_1 * theta_2_dot * t30) + sin_theta_1 * (L * t31 - r_ddot)
                + t32);
        dtau_dq[(2, 3)] = p0
            * (L
                * (t7
                    + t13
                        * (cos_theta_1
                            * (phi_dot * sin_theta_2
                                * (t20 + lit::<Real>(2.0) * theta_2_dot) - t14) - t15
                            - theta_1_dot * theta_2_dot * t13) + theta_2_dot * t21)
                + sin_theta_2 * (cos_theta_1 * (r * t25 - r_ddot) - sin_theta_1 * g));
        dtau_dq[(3, 1)] = p0 * (t14 + t24 * t25);
        dtau_dq[(3, 2)] = p0
            * (cos_theta_1
                * (sin_theta_2 * (phi_dot * phi_dot * (r + sin_theta_1 * t30) - r_ddot)
                    + phi_ddot * L)
                - sin_theta_1 * (t0 * theta_1_dot * L * t22 + sin_theta_2 * g));
        dtau_dq[(3, 3)] = p0
            * (cos_theta_2
                * (t32
                    + phi_dot
                        * (phi_dot * (t28 - t10 * t30)
                            - theta_1_dot * sin_theta_2 * t17 * lit::<Real>(4.0))
                    + t23 * t30 - sin_theta_1 * r_ddot)
                + phi_dot * (phi_dot * L * t10 - lit::<Real>(2.0) * sin_theta_2 * r_dot)
                - r * t31 - L * t23);
        let mut dtau_dqd = zeros::<Real, 4, 4>();
        dtau_dqd[(0, 0)] = lit::<Real>(2.0)
            * (m_p
                * (L
                    * (cos_theta_2
                        * (cos_theta_1 * (theta_1_dot * t33 + t4 * t17)
                            + sin_theta_1 * r_dot) - sin_theta_1 * t4 * r) + r * r_dot)
                + r * r_dot * m_t);
        dtau_dqd[(0, 1)] = t0 * t34;
        dtau_dqd[(0, 2)] = (L
            * (cos_theta_1
                * (theta_2_dot * sin_theta_2 * sin_theta_2 + phi_dot * sin_theta_1 * t22)
                + cos_theta_2 * sin_theta_2 * t6) + cos_theta_2 * t16) * p4;
        dtau_dqd[(0, 3)] = -sin_theta_2 * p4 * (r * (theta_2_dot + t20) - t17 * t35);
        dtau_dqd[(1, 0)] = -lit::<Real>(2.0) * (phi_dot * t34 + theta_2_dot * t27);
        dtau_dqd[(1, 2)] = -p4 * (cos_theta_2 * t6 + cos_theta_1 * t4);
        dtau_dqd[(1, 3)] = -p4 * (t9 + cos_theta_2 * (phi_dot + t12));
        dtau_dqd[(2, 0)] = -cos_theta_1 * (phi_dot * t33 + theta_2_dot * t29) * t36;
        dtau_dqd[(2, 2)] = -t4 * t37;
        dtau_dqd[(2, 3)] = -t38;
        dtau_dqd[(3, 0)] = p4
            * (phi_dot * r * t24
                - cos_theta_2
                    * (t17 * (sin_theta_2 * t8 - theta_1_dot * cos_theta_2) - r_dot));
        dtau_dqd[(3, 1)] = phi_dot * t36;
        dtau_dqd[(3, 2)] = t38;
        ::crane_models::runtime::StateJacobians {
            by_coordinates: dtau_dq,
            by_velocities: dtau_dqd,
        }
    }

    fn input_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 4>,
    ) -> DMatrix<Real> {
        let mut input = DMatrix::<Real>::zeros(4, 2);
        input[(0, 0)] = lit::<Real>(1.0);
        input[(1, 1)] = lit::<Real>(1.0);
        input
    }

    fn generalized_forces<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
        u: &[Real],
    ) -> Result<SVector<Real, 4>, ModelError> {
        if u.len() != 2 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 2,
                found: u.len(),
            });
        }
        let phi = q[0];
        let r = q[1];
        let theta_1 = q[2];
        let theta_2 = q[3];
        let phi_dot = qd[0];
        let r_dot = qd[1];
        let theta_1_dot = qd[2];
        let theta_2_dot = qd[3];
        let L = params.L;
        let c_d = params.c_d;
        let w_x = params.w_x;
        let tau_s = u[0];
        let F_r = u[1];
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t0 = sin_theta_1 * lit::<Real>(2.0);
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t1 = w_x * sin_phi;
        let t2 = cos_theta_2 * phi_dot * cos_theta_1;
        let t3 = L * cos_theta_1;
        let t4 = phi_dot + sin_theta_1 * theta_2_dot;
        let t5 = r_dot - w_x * cos_phi;
        let t6 = sin_theta_2 * t5;
        let t7 = t1 + phi_dot * r;
        let t8 = lit::<Real>(2.0) * r;
        let t9 = lit::<Real>(2.0) * sin_theta_2;
        let t10 = cos_theta_2 * theta_1_dot;
        let t11 = L * t10;
        let t12 = L * theta_2_dot;
        let t13 = ::crane_models::runtime::root_of_squares(
            L
                * (phi_dot
                    * (cos_theta_2
                        * ((theta_2_dot + phi_dot * sin_theta_1) * t8 + t0 * t1
                            - t3 * (t2 + theta_1_dot * t9))
                        + L * (phi_dot + t0 * theta_2_dot) - t5 * t9)
                    + t10 * (lit::<Real>(2.0) * cos_theta_1 * t5 + t11)
                    - theta_2_dot
                        * (t0 * sin_theta_2 * r_dot
                            - lit::<Real>(2.0) * w_x
                                * (cos_theta_2 * sin_phi
                                    + sin_theta_1 * sin_theta_2 * cos_phi) - t12))
                + w_x
                    * (w_x + phi_dot * sin_phi * t8 - lit::<Real>(2.0) * r_dot * cos_phi)
                + r * r * phi_dot * phi_dot + r_dot * r_dot,
        ) * c_d;
        let t14 = L * t13;
        let mut forces = zeros::<Real, 4, 1>();
        forces[0] = -((L
            * (cos_theta_2
                * ((phi_dot * t0 + theta_2_dot) * r + sin_theta_1 * t1
                    - (t2 + theta_1_dot * sin_theta_2) * t3) + L * t4 - t6) + r * t7)
            * t13 - tau_s);
        forces[1] = t13 * (L * (sin_theta_2 * t4 - cos_theta_1 * t10) - t5) + F_r;
        forces[2] = cos_theta_2 * (cos_theta_1 * (L * phi_dot * sin_theta_2 - t5) - t11)
            * t14;
        forces[3] = -t14 * (t12 + sin_theta_1 * (L * phi_dot - t6) + cos_theta_2 * t7);
        Ok(forces)
    }

    fn generalized_forces_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
        u: &[Real],
    ) -> Result<::crane_models::runtime::StateJacobians<Real, 4>, ModelError> {
        if u.len() != 2 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 2,
                found: u.len(),
            });
        }
        let phi = q[0];
        let r = q[1];
        let theta_1 = q[2];
        let theta_2 = q[3];
        let phi_dot = qd[0];
        let r_dot = qd[1];
        let theta_1_dot = qd[2];
        let theta_2_dot = qd[3];
        let L = params.L;
        let c_d = params.c_d;
        let w_x = params.w_x;
        let p5 = params.p5;
        let p6 = params.p6;
        let p7 = params.p7;
        let p8 = params.p8;
        let p9 = params.p9;
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t0 = cos_theta_1 * cos_theta_1;
        let t1 = sin_phi * w_x;
        let t2 = cos_theta_1 * theta_1_dot;
        let t3 = cos_theta_2 * r;
        let t4 = L * cos_theta_2;
        let t5 = t2 * t4;
        let t6 = r_dot + t5;
        let t7 = w_x * cos_phi;
        let t8 = lit::<Real>(2.0) * t7;
        let t9 = theta_2_dot * r;
        let t10 = sin_theta_2 * t9;
        let t11 = L * t2;
        let t12 = lit::<Real>(2.0) * t11;
        let t13 = L * sin_theta_1;
        let t14 = t3 + t13;
        let t15 = theta_2_dot * t14;
        let t16 = sin_theta_2 * w_x;
        let t17 = sin_phi * (r_dot + t7);
        let t18 = r * phi_dot;
        let t19 = cos_phi * t18;
        let t20 = theta_2_dot * sin_theta_1;
        let t21 = phi_dot + t20;
        let t22 = cos_theta_2 * t2;
        let t23 = sin_theta_2 * t21 - t22;
        let t24 = sin_theta_1 * phi_dot;
        let t25 = theta_2_dot + t24;
        let t26 = cos_theta_2 * t25;
        let t27 = lit::<Real>(2.0) * r;
        let t28 = cos_theta_2 * sin_phi;
        let t29 = sin_theta_2 * sin_theta_1;
        let t30 = cos_phi * t29;
        let t31 = t28 + t30;
        let t32 = theta_2_dot * cos_theta_1;
        let t33 = sin_phi * lit::<Real>(2.0);
        let t34 = lit::<Real>(2.0) * theta_1_dot;
        let t35 = cos_phi * t32;
        let t36 = lit::<Real>(2.0) * phi_dot;
        let t37 = sin_theta_1 * t36;
        let t38 = r * (t37 + theta_2_dot * lit::<Real>(3.0));
        let t39 = lit::<Real>(2.0) * sin_theta_1;
        let t40 = t1 * t39;
        let t41 = cos_theta_2 * r_dot;
        let t42 = cos_theta_2 * theta_2_dot;
        let t43 = r * lit::<Real>(3.0);
        let t44 = L * phi_dot;
        let t45 = sin_theta_2 * r_dot;
        let t46 = t44 - t45;
        let t47 = t1 + t18;
        let t48 = cos_theta_2 * t47;
        let t49 = L * theta_2_dot;
        let t50 = t48 + t49;
        let t51 = lit::<Real>(2.0) * t50;
        let t52 = lit::<Real>(2.0) * r_dot;
        let t53 = t7 - t52;
        let t54 = t5 - t53;
        let t55 = cos_theta_2 * sin_theta_1;
        let t56 = t1 * t55;
        let t57 = t29 * t49;
        let t58 = phi_dot + lit::<Real>(2.0) * t20;
        let t59 = L * sin_theta_2;
        let t60 = t58 * t59;
        let t61 = sin_phi * t29;
        let t62 = cos_theta_2 * cos_phi;
        let t63 = t61 - t62;
        let t64 = w_x * t63;
        let t65 = cos_theta_2 * t1 * t2;
        let t66 = r * t23;
        let t67 = r_dot * t55;
        let t68 = sin_phi * sin_theta_2;
        let t69 = cos_phi * t55;
        let t70 = t68 - t69;
        let t71 = w_x * t70;
        let t72 = lit::<Real>(3.0) * t24;
        let t73 = theta_2_dot * lit::<Real>(2.0);
        let t74 = t72 + t73;
        let t75 = sin_phi * t55;
        let t76 = sin_theta_2 * cos_phi;
        let t77 = w_x * (t75 + t76);
        let t78 = sin_phi * r_dot;
        let t79 = sin_phi * sin_phi;
        let t80 = cos_theta_1 * phi_dot;
        let t81 = cos_theta_2 * t80;
        let t82 = sin_theta_2 * lit::<Real>(2.0);
        let t83 = t40 - L * cos_theta_1 * (t81 + theta_1_dot * t82);
        let t84 = L * t58;
        let t85 = r_dot - t7;
        let t86 = t82 * t85;
        let t87 = lit::<Real>(2.0) * t85;
        let t88 = theta_1_dot * t4;
        let t89 = cos_theta_2 * theta_1_dot;
        let t90 = lit::<Real>(2.0) * t29;
        let t91 = r_dot * t90;
        let t92 = t49 - t91;
        let t93 = lit::<Real>(2.0) * r_dot * cos_phi;
        let t94 = r * r;
        let t95 = phi_dot * phi_dot;
        let t96 = r_dot * r_dot;
        let t97 = t94 * t95 + t96;
        let t98 = L
            * (phi_dot * (cos_theta_2 * (t25 * t27 + t83) + t84 - t86)
                + (cos_theta_1 * t87 + t88) * t89
                - theta_2_dot * (-lit::<Real>(2.0) * w_x * t31 - t92))
            + w_x * (w_x + t18 * t33 - t93) + t97;
        let t99 = ::crane_models::runtime::reciprocal_root_of_squares(t98);
        let t100 = ::crane_models::runtime::root_of_squares(t98);
        let t101 = theta_2_dot * t4;
        let t102 = sin_theta_1 * t85;
        let t103 = t2 * r;
        let t104 = t102 + t103;
        let t105 = lit::<Real>(3.0) * t20;
        let t106 = t36 + t105;
        let t107 = sin_theta_1 * t4;
        let t108 = phi_dot * (t43 + t107);
        let t109 = lit::<Real>(2.0) * t1;
        let t110 = t101 + t109;
        let t111 = L * theta_1_dot;
        let t112 = t29 * t111;
        let t113 = lit::<Real>(2.0) - t0;
        let t114 = t24 + theta_2_dot * t113;
        let t115 = sin_theta_2 * t2;
        let t116 = t1 * t115;
        let t117 = t5 + t85;
        let t118 = r * t74;
        let t119 = t1 * sin_theta_1;
        let t120 = lit::<Real>(4.0) * t119;
        let t121 = theta_2_dot * t1;
        let t122 = lit::<Real>(2.0) * t121;
        let t123 = t79 * p6;
        let t124 = sin_theta_1 * t123;
        let t125 = sin_theta_2 * t85;
        let t126 = L * t20;
        let t127 = t125 - t126;
        let t128 = L * t21;
        let t129 = t128 - t125;
        let t130 = t18 + t109;
        let t131 = t123 + t18 * t130;
        let t132 = r + t107;
        let t133 = lit::<Real>(2.0) * t100;
        let t134 = sin_phi * cos_theta_1;
        let t135 = r_dot * t29;
        let t136 = t20 + t36;
        let t137 = t0 * lit::<Real>(2.0);
        let t138 = sin_theta_2 * sin_theta_2;
        let t139 = theta_1_dot * theta_1_dot;
        let t140 = L * t139;
        let t141 = sin_theta_1 * t140;
        let t142 = lit::<Real>(2.0) * t2;
        let t143 = t85 * t142;
        let t144 = t2 * t82;
        let t145 = cos_theta_2 * cos_theta_2;
        let t146 = lit::<Real>(2.0) - t145;
        let t147 = cos_theta_2 * t85;
        let t148 = t10 + t147;
        let t149 = phi_dot * t59;
        let t150 = t8 - t52;
        let t151 = t1 + lit::<Real>(2.0) * t18;
        let t152 = t49 + cos_theta_2 * t151;
        let t153 = cos_theta_2 * lit::<Real>(2.0);
        let t154 = r * t42;
        let t155 = t52 - t7;
        let t156 = sin_theta_2 * t155;
        let t157 = cos_theta_2 * t1;
        let t158 = cos_theta_2 * t78;
        let t159 = r * t47;
        let t160 = theta_2_dot * t125;
        let t161 = sin_theta_1 * t89;
        let t162 = sin_theta_2 * t32 + t161;
        let t163 = cos_theta_2 * cos_theta_1;
        let t164 = r * t95;
        let t165 = lit::<Real>(3.0) * t138;
        let t166 = lit::<Real>(1.0) - t138;
        let t167 = cos_theta_1 * cos_theta_1 * t166;
        let t168 = lit::<Real>(2.0) - t165;
        let t169 = t85 * t163;
        let t170 = w_x * t31;
        let t171 = phi_dot * t117;
        let t172 = t20 * t85;
        let t173 = t28 - t30;
        let t174 = cos_theta_2 * t18;
        let t175 = lit::<Real>(3.0) * t18;
        let t176 = sin_theta_2 * phi_dot;
        let t177 = t85 * t153;
        let t178 = sin_theta_2 * cos_theta_1;
        let t179 = theta_2_dot * theta_2_dot;
        let t180 = phi_dot * lit::<Real>(3.0) + t20 * lit::<Real>(4.0);
        let t181 = t4 * t139;
        let t182 = t139 * p7;
        let t183 = lit::<Real>(2.0) * t79;
        let t184 = t96 - w_x * (t93 - w_x * (lit::<Real>(1.0) - t183));
        let t185 = lit::<Real>(2.0) * t49;
        let t186 = sin_theta_1 * t153;
        let t187 = sin_theta_1 * sin_theta_1;
        let t188 = t187 - lit::<Real>(2.0);
        let t189 = sin_theta_2 * theta_1_dot;
        let t190 = r_dot * t163;
        let t191 = t2 * t59;
        let t192 = r_dot * t82;
        let t193 = t55 * t78;
        let t194 = t9 - t191;
        let t195 = sin_theta_2 * t194;
        let t196 = sin_phi * r;
        let t197 = w_x * (lit::<Real>(1.0) - t79);
        let t198 = t20 + phi_dot * t113;
        let t199 = t1 * t2;
        let t200 = phi_dot * t104;
        let t201 = theta_2_dot * t85;
        let t202 = t200 + t201;
        let t203 = t1 * t102;
        let t204 = r * t25;
        let t205 = phi_dot * t85;
        let t206 = t172 + t205;
        let t207 = t67 + t71;
        let t208 = theta_2_dot * t207;
        let t209 = theta_2_dot + t37;
        let t210 = r * t209;
        let t211 = t119 + t210;
        let t212 = t176 - t22;
        let t213 = sin_phi * t85;
        let t214 = r_dot * (t19 + t213);
        let t215 = cos_phi * cos_phi;
        let t216 = w_x * t18 * t215;
        let t217 = t1 + r * t21;
        let t218 = r_dot * t18;
        let t219 = w_x * (t19 - t213);
        let t220 = phi_dot * t99;
        let t221 = t115 + cos_theta_2 * t21;
        let t222 = r * t212;
        let t223 = sin_theta_2 * t1;
        let t224 = t161 + t32 * t82;
        let t225 = t149 + t150;
        let t226 = theta_2_dot * t59;
        let t227 = theta_1_dot * sin_theta_1;
        let t228 = t21 * t59;
        let t229 = r_dot - t8;
        let t230 = r_dot * t229 + p6 * t215;
        let t231 = t119 + t204;
        let t232 = lit::<Real>(2.0) * t138;
        let t233 = t228 - t85;
        let t234 = cos_theta_2 * t233;
        let t235 = sin_theta_2 * t121;
        let t236 = t24 + t73;
        let t237 = cos_phi * t90;
        let t238 = t121 + phi_dot * t231;
        let t239 = t20 * t230;
        let t240 = t172 + t59 * t139;
        let t241 = L * t23;
        let t242 = theta_1_dot * (t111 + t169);
        let t243 = t149 - t85;
        let t244 = t4 * c_d;
        let t245 = cos_theta_1 * t243;
        let t246 = cos_theta_1 * t85;
        let t247 = t88 + t246;
        let t248 = sin_theta_2 * t80;
        let t249 = t218 - t219;
        let t250 = cos_theta_1 * t249;
        let t251 = t4 * t34;
        let t252 = t245 - t251;
        let t253 = sin_theta_2 * t231;
        let t254 = t80 * t100;
        let t255 = cos_theta_1 * t100;
        let t256 = t125 * t255;
        let t257 = t49 + t157;
        let t258 = t2 * t257;
        let t259 = t258 + t7 * t42;
        let t260 = phi_dot * (t222 + t223);
        let t261 = t2 * t147;
        let t262 = t135 - w_x * (t30 + sin_phi * t153);
        let t263 = t135 - t185;
        let t264 = t18 * (t135 - t174);
        let t265 = t44 - t125;
        let t266 = t48 + sin_theta_1 * t265;
        let t267 = w_x * (sin_phi * (t170 + t18 * t153 - t135) + t19 * t29);
        let t268 = t49 + t266;
        let t269 = t14 * t189;
        let t270 = r_dot * t146;
        let t271 = t7 * t146;
        let t272 = w_x * (t158 + cos_phi * (-t92 - t170));
        let t273 = r_dot * (t49 - t135);
        let t274 = t185 + cos_theta_2 * t130;
        let t275 = t1 * (t157 + t185);
        let t276 = t111 * t166;
        let t277 = sin_theta_2 * t18;
        let t278 = t67 + t71 + t277;
        let t279 = sin_theta_2 * t278 - t110;
        let t280 = theta_2_dot * t27;
        let t281 = cos_theta_2 * w_x;
        let t282 = lit::<Real>(1.0) + t187;
        let t283 = lit::<Real>(2.0) * t129;
        let t284 = sin_theta_2 * t211;
        let t285 = cos_theta_2 * (t210 + lit::<Real>(3.0) * t119);
        let t286 = r_dot * t186;
        let t287 = sin_theta_2 * t96;
        let t288 = -c_d
            * (t99
                * (L
                    * (L
                        * (cos_theta_2
                            * (cos_theta_1
                                * (theta_1_dot
                                    * (t283
                                        + cos_theta_2
                                            * (t211
                                                - L
                                                    * (t115
                                                        + cos_theta_2 * (t20 + phi_dot * (t0 + lit::<Real>(1.0))))))
                                    + cos_theta_1 * (t235 + phi_dot * (t234 + t9 * t82)))
                                - phi_dot * (t147 + sin_theta_2 * (t38 + t119))
                                - theta_2_dot * (t223 + sin_theta_1 * t148))
                            + t20 * (-t57 - t150) - phi_dot * (t60 - t87))
                        + r
                            * (t65 + theta_2_dot * (t41 - w_x * (t61 + t62))
                                - phi_dot * (t66 + w_x * (t68 + cos_phi * t186) - t286))
                        + w_x * (t193 + cos_phi * (t192 - t77)) - t287) + r * t249)
                - t59 * t100);
        let t289 = -t244
            * (t99
                * (L
                    * (t89 * (t159 + L * (t44 + t154 + sin_theta_1 * t152 - t125))
                        - cos_theta_1
                            * (t287
                                + L
                                    * (phi_dot
                                        * (t228
                                            + cos_theta_2
                                                * (t284 - t11 - cos_theta_2 * (cos_theta_1 * t252 - t85))
                                            - t87) + sin_theta_2 * t89 * t247 - t172)
                                + w_x
                                    * (cos_phi * (cos_theta_2 * t211 - t156)
                                        + sin_phi * (t277 - t67))
                                + r * (phi_dot * (t277 - t286) - r_dot * t42)))
                    + cos_theta_1 * r * t249) - t59 * t255);
        let t290 = lit::<Real>(3.0) - t137;
        let t291 = -p8
            * (t99
                * (L
                    * (cos_theta_2
                        * (phi_dot
                            * (L
                                * (t109 + r * t180
                                    - cos_theta_1 * (t269 + cos_theta_1 * (t108 - t279)))
                                + r * (t285 - sin_theta_2 * (r_dot * t290 - t7 * t290)))
                            + w_x
                                * (sin_phi
                                    * (theta_2_dot * (t3 + L * t39)
                                        - sin_theta_2 * (t87 - cos_theta_1 * (t246 - t88)))
                                    + sin_theta_1 * (t281 + cos_phi * (t177 + t195)))
                            + t49 * t194 - sin_theta_1 * r_dot * (t41 + t195))
                        + sin_theta_1 * (t97 + w_x * (sin_phi * t18 - cos_phi * t155))
                        + t9 * t47
                        - L
                            * (t24 * (t86 - t44)
                                - theta_2_dot
                                    * (L * t198 - sin_theta_2 * (r_dot * t113 - t7 * t113))))
                    - r * (t264 - t267)) + t14 * t100);
        let t292 = cos_theta_1 * t230;
        let t293 = t244
            * (t99
                * (L
                    * (cos_theta_1
                        * (sin_theta_2 * (t240 - phi_dot * (t241 - t87)) - t242)
                        + t89 * t233) - t292) - t255);
        let t294 = -p8
            * (t99
                * (L
                    * (cos_theta_2 * (t258 - t260)
                        - sin_theta_1
                            * (sin_theta_2 * (t261 + theta_2_dot * t268 + phi_dot * t265)
                                - t171) - theta_2_dot * t243) + r_dot * (t174 - t135)
                    - w_x * (cos_phi * (t170 + t174 - t91) - t158)) - t29 * t100);
        let t295 = -cos_theta_2 * t99 * p9
            * (cos_theta_1
                * (t272 + t273
                    - phi_dot
                        * (L * (sin_theta_1 * (t149 + t271 - t270) + sin_theta_2 * t50)
                            - t3 * t85)) + t88 * t268);
        let mut dforces_dq = zeros::<Real, 4, 4>();
        dforces_dq[(0, 0)] = -((L
            * (L
                * (cos_theta_2
                    * (theta_2_dot
                        * (sin_phi
                            * (sin_theta_2 * (t0 - lit::<Real>(2.0)) * t1 + t2 * t3
                                - sin_theta_1 * (cos_theta_2 * (t6 - t8) + t10 - t12))
                            + cos_phi * (t15 - sin_theta_2 * t6) + t16)
                        - phi_dot
                            * (cos_theta_1
                                * (cos_theta_2
                                    * (cos_theta_1
                                        * (t17 + lit::<Real>(3.0) * t19
                                            - L * (sin_phi * t23 - cos_phi * t26))
                                        - theta_1_dot * (sin_phi * sin_theta_1 * t27 - L * t31))
                                    + sin_theta_2 * r * (theta_1_dot * cos_phi - t32 * t33)
                                    - L * (sin_phi * t34 - t35))
                                + sin_phi * (sin_theta_2 * (t38 + t40) + t41)
                                - cos_phi * (sin_theta_1 * (t42 * t43 + t46) + t51)
                                - w_x * t29) - sin_phi * t2 * (sin_theta_2 * t54 - t56))
                    + sin_phi * (t20 * (-t53 - t57) - phi_dot * (t53 + t60)) + t19 * t21)
                + r
                    * (sin_phi * (theta_2_dot * (t41 - t64) + t65)
                        - phi_dot
                            * (sin_phi * (t66 - lit::<Real>(2.0) * (t67 - t71)) - t16
                                - cos_phi * (t3 * t74 - t45))) + (t77 - t45) * t78)
            + r * (t18 * (t17 + t19) + w_x * r_dot * t79)) * t99
            + (r * cos_phi - L * t70) * t100) * p5;
        dforces_dq[(0, 1)] = -c_d
            * (t100 * (t1 + t101)
                - phi_dot
                    * (t99
                        * (L
                            * (cos_theta_2
                                * (L
                                    * (phi_dot
                                        * (sin_theta_2 * t104
                                            - cos_theta_2
                                                * (t1 + r * t106
                                                    - cos_theta_1 * (cos_theta_1 * (t108 + t110) + t112))
                                            - L * t114) + t116
                                        - theta_2_dot * (t15 + t56 - sin_theta_2 * t117))
                                    - r * (phi_dot * (t118 + t120) + t122) - t124) + t1 * t127
                                - phi_dot * (r * t129 + L * t1)) - r * t131)
                        - t132 * t133));
        dforces_dq[(0, 2)] = -(t99
            * (L
                * (cos_theta_2
                    * (cos_theta_1
                        * (t89
                            * (w_x * (t85 * t134 - cos_phi * t29 * t111) + t111 * t135)
                            - phi_dot
                                * (cos_theta_2
                                    * (L
                                        * (phi_dot
                                            * (sin_theta_2 * (t102 + t2 * t43)
                                                - cos_theta_2
                                                    * (t1 + r * t136
                                                        - cos_theta_1 * (cos_theta_1 * (t108 + t109) + t90 * t111))
                                                - L * (t24 + theta_2_dot * (lit::<Real>(1.0) - t137)))
                                            + t138 * t141
                                            - cos_theta_1
                                                * (theta_1_dot * (t67 - w_x * (t69 + sin_phi * t82))
                                                    + t32 * t125)) - t124
                                        - r
                                            * (t121 + phi_dot * (t120 + r * (theta_2_dot + t72))
                                                + t143))
                                    + r
                                        * (theta_2_dot * (t85 * t90 - t49)
                                            - phi_dot * (L * (phi_dot + t105) - t125))
                                    + theta_2_dot * p7 * t144 - t1 * (t84 - t125))
                            - theta_2_dot
                                * (r_dot * (t10 + t41 - t11 * t146)
                                    - w_x
                                        * (cos_phi
                                            * (cos_theta_2 * t54 + sin_theta_2 * (t9 + t119) - t12)
                                            - t29 * t78)))
                        - theta_1_dot
                            * (r_dot * (theta_2_dot * (L + r * t55) - t135)
                                - phi_dot
                                    * (L
                                        * (sin_theta_1 * (cos_theta_2 * t148 + t149 + t150)
                                            + sin_theta_2 * t152)
                                        - r
                                            * (r_dot * t153 - w_x * (t61 + cos_phi * t153) - t18 * t29))
                                - w_x
                                    * (cos_phi * (t49 + sin_theta_1 * (t154 - t156) + t157)
                                        - t158)))
                    + t32
                        * (phi_dot * (L * (t128 - t86) + t159)
                            + r_dot * (r_dot - t8 - t57) + t7 * (t7 + t57)))
                + r
                    * (w_x
                        * (sin_phi
                            * (cos_theta_1 * (cos_theta_2 * phi_dot * t151 - t160)
                                - t89 * t102) + t19 * t162)
                        - t18 * (r_dot * t162 - t163 * t164)))
            + t100 * (cos_theta_1 * (t49 + cos_theta_2 * (t1 + t36 * t132)) + t29 * t88))
            * p8;
        dforces_dq[(0, 3)] = p8
            * (t99
                * (L
                    * (cos_theta_2
                        * (phi_dot
                            * (cos_theta_1
                                * (L
                                    * (theta_1_dot
                                        * (t9
                                            + sin_theta_1
                                                * (t18 * (lit::<Real>(2.0) - t138 * lit::<Real>(5.0))
                                                    + t1 * (lit::<Real>(1.0) - t165) + lit::<Real>(2.0) * t101)
                                            + t4 * t36 - sin_theta_2 * lit::<Real>(3.0) * t148)
                                        - cos_theta_1
                                            * (sin_theta_2
                                                * (phi_dot
                                                    * (L
                                                        * (t20 + phi_dot * (lit::<Real>(1.0) - t167)
                                                            - cos_theta_2 * lit::<Real>(3.0) * t115)
                                                        + cos_theta_2 * (t40 + t118) - t86)
                                                    + theta_1_dot * (t111 * t168 + t169)
                                                    - theta_2_dot * (t135 - t170)) + t171 + t172))
                                    + r
                                        * (t34 * (t135 + w_x * t173 + t174)
                                            - cos_theta_1
                                                * ((t175 + t1 * lit::<Real>(4.0)) * t176
                                                    + theta_2_dot * t177)) - t123 * t178)
                                + sin_theta_2
                                    * (r
                                        * (r * (t139 + phi_dot * t106 + t179) + t1 * t180
                                            + t39 * t181) + t182 - t184)
                                + r_dot
                                    * (t84 + t3 * (t72 + theta_2_dot * lit::<Real>(4.0)))
                                - w_x
                                    * (cos_phi
                                        * (t44 + sin_theta_1 * (cos_theta_2 * (t109 + t175) + t185)
                                            + r * t42 * lit::<Real>(4.0)) - t78 * t186))
                            + r_dot
                                * (theta_1_dot
                                    * (sin_theta_2 * (L * (t188 * t189 - t20 * t163) + r * t32)
                                        + t190) + t20 * (t15 - t45))
                            + t59 * t139 * (t15 - t4 * t115)
                            - w_x
                                * (theta_2_dot
                                    * (sin_theta_1
                                        * (cos_phi
                                            * (t126 + cos_theta_2 * (t9 + t119 - t191) - t192) - t193
                                            - sin_theta_2 * w_x * (t183 - lit::<Real>(1.0)))
                                        + r * cos_phi * t115 - sin_phi * (t147 + t195))
                                    - theta_1_dot
                                        * (sin_theta_2
                                            * (theta_1_dot * (L * (t75 - t76 * t188) + t196)
                                                + t102 * t134) - t163 * (t93 - t197))))
                        + w_x
                            * (t2 * (cos_phi * (t52 - t57) - t197)
                                - theta_2_dot * sin_phi * (t85 - t57))
                        + t2 * r_dot * (t57 - r_dot)
                        - phi_dot
                            * (L
                                * (t11 * t21
                                    - sin_theta_2
                                        * (t143 + theta_2_dot * (r * t198 + t1 * t113) + t24 * t47))
                                + r * (t199 + t202) + t203))
                    + r
                        * (phi_dot
                            * (r
                                * (sin_theta_2 * (t122 + t2 * t85 + phi_dot * (t40 + t204))
                                    + cos_theta_2 * t206) + t1 * (t41 + t64))
                            + t1 * (t208 + t2 * t125)))
                + t100
                    * (sin_theta_2 * (t211 - t0 * t4 * t36)
                        + cos_theta_2 * (t85 + t4 * t142) - t11));
        dforces_dq[(1, 0)] = -p5
            * (t99
                * (L
                    * (cos_theta_2
                        * (cos_phi * (t202 - t199) + t78 * t142
                            - L
                                * (sin_theta_1
                                    * (theta_2_dot
                                        * (sin_phi * (t144 + cos_theta_2 * t136) + t25 * t76)
                                        + cos_phi * phi_dot * t212 + sin_phi * t55 * t139)
                                    + phi_dot
                                        * (sin_phi * (t144 + cos_theta_2 * phi_dot)
                                            + theta_2_dot * t76) - t89 * (t35 + sin_phi * theta_1_dot)))
                        - sin_phi * (t20 * (t156 - t126) - phi_dot * (t84 - t156))
                        - sin_theta_2 * t19 * t21) + t214 - t216) + sin_phi * t100);
        dforces_dq[(1, 1)] = -c_d
            * (L
                * (cos_theta_2
                    * (t199
                        + phi_dot * (t102 + t103 - L * (sin_theta_2 * t114 - t2 * t55))
                        + theta_2_dot * (t85 + L * (t22 - theta_2_dot * t29)))
                    - sin_theta_2 * (phi_dot * t217 + t1 * t20)) + t218 - t219) * t220;
        dforces_dq[(1, 2)] = -p8
            * (t99
                * (cos_theta_2
                    * (L
                        * (cos_theta_1
                            * (phi_dot
                                * (t89 * (t112 + cos_theta_1 * t1)
                                    - phi_dot
                                        * (sin_theta_1
                                            * (t10 + L * (sin_theta_2 * t221 - t2) - t147) + t222
                                            + t223)
                                    - theta_2_dot
                                        * (t41 + t64 - t11 * (lit::<Real>(1.0) + t138)))
                                - theta_1_dot * (r_dot * t224 - t7 * t224)
                                - t55 * t85 * t179)
                            + t189 * (t201 - phi_dot * (sin_theta_1 * t225 + t226)))
                        + r_dot * (cos_theta_1 * t164 - r_dot * t227)
                        - w_x * (cos_phi * (t47 * t80 - t155 * t227) - t78 * t80))
                    + t32 * (L * (t172 - phi_dot * (t228 - t87)) - sin_theta_2 * t230))
                - t100 * t162);
        dforces_dq[(1, 3)] = p8
            * (t99
                * (sin_theta_2
                    * (L
                        * (phi_dot
                            * (cos_theta_1
                                * (theta_1_dot
                                    * (cos_theta_2 * t231
                                        - L
                                            * (phi_dot * (lit::<Real>(1.0) + t167 - t232)
                                                + t20 * (lit::<Real>(1.0) - t232) + t115 * t153)
                                        - lit::<Real>(4.0) * t125)
                                    + cos_theta_1 * (phi_dot * (t10 + t234) + t235))
                                - sin_theta_2
                                    * (t181 + r * (phi_dot * t236 + sin_theta_1 * t179)
                                        + t1 * t236) - cos_theta_2 * (t205 + t20 * t87))
                            - theta_1_dot
                                * (t32 * (t91 - w_x * (t28 + t237))
                                    - theta_1_dot
                                        * (cos_theta_2 * (t87 - sin_theta_1 * (t102 + t226))
                                            + t11 * t166)) - sin_theta_1 * t179 * t207)
                        + r_dot * (t2 * r_dot + t18 * t25)
                        - w_x * (cos_phi * (t2 * t155 + t238) - t25 * t78))
                    + cos_theta_2 * (phi_dot * (t230 + t0 * t182) + t239)
                    + t11 * (t172 + t36 * t85)) + t100 * t221);
        dforces_dq[(2, 0)] = -w_x
            * (t99
                * (L
                    * (t89 * (t19 + t78 - L * (phi_dot * t70 + theta_2_dot * t63))
                        - cos_theta_1
                            * (sin_phi
                                * (sin_theta_2 * (t240 - phi_dot * (t53 + t241)) - t242)
                                + cos_phi
                                    * (sin_theta_2 * t164
                                        - cos_theta_2
                                            * (t201 - phi_dot * (t226 + sin_theta_1 * t243)))))
                    + cos_theta_1 * (t214 - t216)) + t100 * t134) * t244;
        dforces_dq[(2, 1)] = -t220 * t244
            * (L
                * (cos_theta_2
                    * (phi_dot
                        * (theta_1_dot * r - sin_theta_1 * (t245 - t88) - t32 * t59)
                        + theta_2_dot * t247 + t1 * theta_1_dot) - t47 * t248) + t250);
        dforces_dq[(2, 2)] = -t244
            * (L
                * (t99
                    * (cos_theta_1
                        * (cos_theta_2
                            * (phi_dot
                                * (t250
                                    + L
                                        * (theta_1_dot * (t49 + t91 + w_x * (t28 - t237))
                                            - phi_dot
                                                * (sin_theta_1 * (t111 + cos_theta_2 * t252)
                                                    + r * (t248 - t89) + t1 * t178) - t32 * t147))
                                - theta_1_dot
                                    * (r_dot * (t226 + sin_theta_1 * t229)
                                        - t7 * (t226 - sin_theta_1 * t7)))
                            + t32 * (L * t36 * t85 - sin_theta_2 * (t230 + t95 * p7)))
                        + t141 * t145 * t243) + phi_dot * t29 * t100) - t100 * t102);
        dforces_dq[(2, 3)] = p8
            * (L
                * (cos_theta_2
                    * (t99
                        * (cos_theta_1
                            * (sin_theta_2
                                * (phi_dot
                                    * (t203 + r * (t201 + phi_dot * t102)
                                        - L
                                            * (phi_dot
                                                * (t147 + t253
                                                    - cos_theta_1
                                                        * (L * (cos_theta_2 * t248 - theta_1_dot * t168) - t169))
                                                + sin_theta_2
                                                    * (t121 + theta_1_dot * lit::<Real>(3.0) * t247)
                                                + t20 * t147))
                                    + theta_1_dot
                                        * (r_dot * (t251 + cos_theta_1 * t229)
                                            - t7 * (t251 - cos_theta_1 * t7)) + t85 * t121)
                                + cos_theta_2 * (t239 + phi_dot * (t182 + t230))
                                + t11 * phi_dot * t85)
                            + t88
                                * (t208 + phi_dot * (t147 + t253) + sin_theta_2 * t181))
                        + t133 * (t81 + t189)) - t254) + t256);
        dforces_dq[(3, 0)] = -w_x * p8
            * (t99
                * (L
                    * (sin_phi
                        * (cos_theta_2 * (t259 - t260)
                            - sin_theta_1
                                * (sin_theta_2
                                    * (phi_dot * (t15 + t46 + w_x * (t75 + cos_phi * t82))
                                        + t261 - theta_2_dot * (t262 - t49)) - phi_dot * (t6 + t7))
                            - theta_2_dot * (t149 - r_dot))
                        + cos_phi
                            * (phi_dot
                                * (sin_theta_1
                                    * (t18 + cos_theta_2 * (t14 * phi_dot - t263))
                                    + t9 * (lit::<Real>(1.0) + t145)) - t42 * (t135 - t49))
                        + w_x * t26 * t29)
                    + t18
                        * (w_x * (t29 - sin_phi * t63) + r_dot * t173
                            + cos_theta_2 * t19) + t78 * (t170 - t135)) - t63 * t100);
        dforces_dq[(3, 1)] = phi_dot * p8
            * (t99
                * (t264
                    - L
                        * (t238
                            + cos_theta_2
                                * (sin_theta_1 * (phi_dot * (t185 + t266) - t160)
                                    + theta_2_dot * t50)) - t267) - cos_theta_2 * t100);
        dforces_dq[(3, 2)] = p8
            * (t256
                + L
                    * (t99
                        * (cos_theta_2
                            * (sin_theta_1
                                * (phi_dot
                                    * (r * (t80 * t125 + t85 * t89) + cos_theta_1 * t1 * t125
                                        - L
                                            * (phi_dot
                                                * (cos_theta_1 * (t1 + t18 + cos_theta_2 * t268) + t269)
                                                - theta_1_dot
                                                    * (sin_theta_1 * (t270 - t271) - sin_theta_2 * t257)))
                                    + theta_1_dot * (t272 + t273) + cos_theta_2 * t32 * t230)
                                + cos_theta_1
                                    * (t121 * t125
                                        - phi_dot * (r * (phi_dot * t274 - t160) + t275)))
                            + t32
                                * (L * (t160 - phi_dot * (t49 + sin_theta_1 * (t44 - t86)))
                                    - sin_theta_1 * t230)) - t254));
        dforces_dq[(3, 3)] = p8
            * (L * t99
                * (sin_theta_2
                    * (w_x
                        * (cos_phi
                            * (sin_theta_1
                                * (sin_theta_2
                                    * (t122 + theta_1_dot * (t88 + cos_theta_1 * t155))
                                    + cos_theta_2 * t20 * t155) - t259)
                            + sin_phi
                                * (theta_1_dot * (t190 + t276) - theta_2_dot * (t91 - t49))
                            + w_x * t42) + t42 * t182
                        - phi_dot
                            * (sin_theta_1
                                * (r_dot * (t41 + t82 * t194)
                                    - phi_dot
                                        * (L
                                            * (sin_theta_1 * (phi_dot * (t27 + t107) - t279)
                                                + sin_theta_2 * (t147 - t12) + t280 - t4 * phi_dot)
                                            - r * (t262 - t174))
                                    - w_x
                                        * (cos_phi
                                            * (t177 + sin_theta_2 * (t119 + t280 - t59 * t142)) + t281
                                            - sin_phi * t263) - cos_theta_2 * t182)
                                + L * (phi_dot * (t101 + t1 * t166) + t144 * t257)
                                + t1 * t125
                                - r
                                    * (phi_dot
                                        * (t154 + sin_theta_2 * (L * (t176 - t2 * t153) - t85)
                                            - t44) + theta_1_dot * (t169 + t276)
                                        + theta_2_dot * (t49 + t1 * t153)))
                        - r_dot
                            * (theta_1_dot * (L * (t29 * t89 - t32) + cos_theta_1 * t135)
                                + r_dot * t42 * t187))
                    + phi_dot
                        * (L
                            * (cos_theta_2
                                * (t199 + t200 + theta_2_dot * (r_dot * t282 - t7 * t282))
                                + t11 * t25) + r * t206 + t1 * t85)
                    + t20 * (w_x * (t213 - cos_phi * t101) + r_dot * t101))
                + t100 * t278);
        let mut dforces_dqd = zeros::<Real, 4, 4>();
        dforces_dqd[(0, 0)] = c_d
            * (L
                * (t99
                    * (L
                        * (cos_theta_2
                            * (cos_theta_2
                                * (t184
                                    + cos_theta_1
                                        * (L
                                            * (cos_theta_1
                                                * (phi_dot * (cos_theta_2 * (t83 + t27 * t209) + t283)
                                                    - t138 * t140) + t34 * (t147 + t284))
                                            + cos_theta_1 * (t123 + t18 * t47 * lit::<Real>(6.0)))
                                    - r
                                        * (r * (t179 + phi_dot * t21 * lit::<Real>(4.0))
                                            + lit::<Real>(2.0) * t1 * t136))
                                + lit::<Real>(2.0)
                                    * (r
                                        * (t116 + phi_dot * (r * t115 - t49 - t39 * t129)
                                            + theta_2_dot * t127) + L * (t2 * t233 - t21 * t119)
                                        + t1 * t29 * t85))
                            - phi_dot * (L * (t84 - t86) + t27 * t217)
                            - w_x
                                * (t197 + lit::<Real>(2.0) * t20 * (t196 + cos_phi * t59)
                                    - t93) - r_dot * (r_dot - t49 * t90) - p7 * t179 * t187)
                        + t27
                            * (t1 * (t45 - t77)
                                - r * (phi_dot * (t285 - t125) + t1 * t42)))
                    - t100 * (L * (lit::<Real>(1.0) - t0 * t145) + r * t186))
                - t94 * (t100 + t99 * t131));
        dforces_dqd[(0, 1)] = t288;
        dforces_dqd[(0, 2)] = t289;
        dforces_dqd[(0, 3)] = t291;
        dforces_dqd[(1, 0)] = t288;
        dforces_dqd[(1, 1)] = c_d
            * (t99
                * (L
                    * (sin_theta_2
                        * (L
                            * (t2 * t21 * t153
                                - sin_theta_2
                                    * (t95
                                        + sin_theta_1 * (theta_2_dot * t136 + sin_theta_1 * t139)
                                        - t139)) + lit::<Real>(2.0) * t206)
                        - theta_1_dot
                            * (t111 * (lit::<Real>(1.0) - t187) + cos_theta_1 * t177))
                    - t230) - t100);
        dforces_dqd[(1, 2)] = t293;
        dforces_dqd[(1, 3)] = t294;
        dforces_dqd[(2, 0)] = t289;
        dforces_dqd[(2, 1)] = t293;
        dforces_dqd[(2, 2)] = -t145
            * (t100
                + t99
                    * (cos_theta_1
                        * (t292
                            + L
                                * (t176 * (cos_theta_1 * t225 - t251) + theta_1_dot * t177))
                        + t145 * t182)) * p9;
        dforces_dqd[(2, 3)] = t295;
        dforces_dqd[(3, 0)] = t291;
        dforces_dqd[(3, 1)] = t294;
        dforces_dqd[(3, 2)] = t295;
        dforces_dqd[(3, 3)] = p9
            * (t99
                * (sin_theta_1
                    * (sin_theta_2
                        * (r_dot * (t14 * t36 - t263)
                            - w_x
                                * (cos_phi * (t51 + sin_theta_1 * (L * t36 - t156))
                                    - t78 * t153))
                        - L * phi_dot
                            * (phi_dot * (t13 + r * t153) + lit::<Real>(2.0) * t257))
                    - cos_theta_2 * (t275 + t18 * t274) - p7 * t179) - t100);
        Ok(::crane_models::runtime::StateJacobians {
            by_coordinates: dforces_dq,
            by_velocities: dforces_dqd,
        })
    }

    fn dissipation<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 4>,
        _qd: &SVector<Real, 4>,
    ) -> Real {
        lit::<Real>(0.0)
    }

    fn damping_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let damping = zeros::<Real, 4, 4>();
        damping
    }

    fn forward_dynamics_derivatives<Real: RealField + SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
        tau: &SVector<Real, 4>,
    ) -> Result<ForwardDynamicsDerivatives<Real, 4>, ModelError> {
        let r = q[1];
        let theta_1 = q[2];
        let theta_2 = q[3];
        let phi_dot = qd[0];
        let r_dot = qd[1];
        let theta_1_dot = qd[2];
        let theta_2_dot = qd[3];
        let J_s = params.J_s;
        let m_t = params.m_t;
        let m_p = params.m_p;
        let L = params.L;
        let g = params.g;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p4 = params.p4;
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t0 = cos_theta_1 * cos_theta_1;
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let t1 = cos_theta_2 * cos_theta_2;
        let t2 = cos_theta_2 * lit::<Real>(2.0);
        let t3 = sin_theta_1 * t2;
        let t4 = r * r;
        let t5 = cos_theta_1 * sin_theta_2;
        let t6 = cos_theta_2 * p0;
        let t7 = sin_theta_1 * sin_theta_2;
        let t8 = L * cos_theta_2;
        let t9 = r + sin_theta_1 * t8;
        let t10 = L * theta_2_dot;
        let t11 = cos_theta_1 * (t9 * theta_1_dot + t5 * t10) + sin_theta_1 * r_dot;
        let t12 = lit::<Real>(2.0) * phi_dot;
        let t13 = cos_theta_1 * theta_2_dot;
        let t14 = L * theta_1_dot;
        let t15 = theta_2_dot + sin_theta_1 * t12;
        let t16 = r * sin_theta_2;
        let t17 = lit::<Real>(2.0) * theta_1_dot;
        let t18 = L * cos_theta_1;
        let t19 = r_dot * t12;
        let t20 = r * m_t;
        let t21 = phi_dot * phi_dot;
        let t22 = theta_1_dot * theta_1_dot;
        let t23 = t21 + t22 + theta_2_dot * theta_2_dot;
        let t24 = sin_theta_1 * t23;
        let t25 = theta_2_dot * t12;
        let t26 = r * t21;
        let t27 = t9 * phi_dot;
        let t28 = cos_theta_1 * phi_dot;
        let t29 = r * phi_dot;
        let t30 = t7 * t29;
        let t31 = t5 * phi_dot;
        let t32 = sin_theta_2 * theta_2_dot;
        let t33 = sin_theta_1 * phi_dot;
        let t34 = t5 * theta_1_dot;
        let t35 = t0 * lit::<Real>(2.0);
        let t36 = sin_theta_1 * theta_2_dot;
        let t37 = t12 * t13;
        let t38 = r * sin_theta_1;
        let t39 = cos_theta_1 * g;
        let t40 = L * t2;
        let t41 = r * p2 + sin_theta_1 * t6;
        let t42 = cos_theta_2 * theta_1_dot;
        let t43 = cos_theta_2 * t28 + sin_theta_2 * theta_1_dot;
        let t44 = t2 * p0;
        let t45 = t2 * p1;
        let t46 = t43 * t45;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = (L * (L * (lit::<Real>(1.0) - t0 * t1) + r * t3) + t4) * m_p
            + t4 * m_t + J_s;
        mass[(0, 1)] = -sin_theta_2 * p0;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = -cos_theta_2 * t5 * p1;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = p0 * (cos_theta_2 * r + L * sin_theta_1);
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p2;
        mass[(1, 2)] = cos_theta_1 * t6;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -p0 * t7;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = t1 * p1;
        mass[(3, 3)] = p1;
        let mut coriolis_force = zeros::<Real, 4, 1>();
        coriolis_force[0] = m_p
            * (L
                * (cos_theta_2 * (t11 * t12 - (t2 * t13 - t7 * theta_1_dot) * t14)
                    - theta_2_dot * (t15 * t16 - t17 * t18)) + r * t19) + t19 * t20;
        coriolis_force[1] = -(m_p
            * (L * (cos_theta_2 * (t24 + t25) + t5 * theta_2_dot * t17) + t26)
            + t20 * t21);
        coriolis_force[2] = -t6 * ((t27 + t2 * t10) * t28 + sin_theta_2 * t10 * t17);
        coriolis_force[3] = p0
            * (phi_dot
                * (t30
                    - cos_theta_2
                        * (t18 * (t31 - t2 * theta_1_dot) - lit::<Real>(2.0) * r_dot))
                + sin_theta_2 * t8 * t22);
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = sin_theta_1 * t6 * g;
        gravity[3] = p0 * t5 * g;
        let (qdd, mass_factor) = ::crane_models::runtime::solve_accelerations(
            &mass,
            &coriolis_force,
            &gravity,
            tau,
            &Self::CHOLESKY_PATTERN,
        )?;
        let phi_ddot = qdd[0];
        let r_ddot = qdd[1];
        let theta_1_ddot = qdd[2];
        let theta_2_ddot = qdd[3];
        let t47 = cos_theta_1 * theta_1_dot * t12
            + sin_theta_1 * lit::<Real>(2.0) * phi_ddot + theta_2_ddot;
        let t48 = r * phi_ddot + r_dot * phi_dot;
        let t49 = cos_theta_1 * phi_ddot;
        let t50 = cos_theta_2 * phi_ddot;
        let t51 = sin_theta_2 * theta_1_ddot;
        let mut dtau_dq = zeros::<Real, 4, 4>();
        dtau_dq[(0, 1)] = m_p
            * (L * (cos_theta_2 * t47 - t15 * t32) + lit::<Real>(2.0) * t48)
            + lit::<Real>(2.0) * m_t * t48;
        dtau_dq[(0, 2)] = -p0
            * (cos_theta_2
                * (lit::<Real>(2.0) * (r * (theta_1_dot * t33 - t49) - r_dot * t28)
                    - L
                        * (theta_1_dot
                            * (t34 - t2 * (phi_dot * (lit::<Real>(1.0) - t35) - t36))
                            - sin_theta_1
                                * (cos_theta_1 * lit::<Real>(2.0) * (t12 * t32 - t50)
                                    - t51)))
                + lit::<Real>(2.0) * theta_2_dot * (t5 * t29 + sin_theta_1 * t14)
                - t18 * theta_2_ddot);
        dtau_dq[(0, 3)] = -p0
            * (L
                * (cos_theta_1
                    * (t37
                        + t2
                            * (sin_theta_2 * (t17 * (t33 - theta_2_dot) - t49)
                                - cos_theta_2 * (t37 - theta_1_ddot)) - theta_1_ddot)
                    + sin_theta_1 * t22 * (lit::<Real>(1.0) - t1 * lit::<Real>(2.0)))
                + r * (sin_theta_2 * t47 + cos_theta_2 * theta_2_dot * t15) + t7 * t19
                + cos_theta_2 * r_ddot);
        dtau_dq[(1, 1)] = -p2 * t21;
        dtau_dq[(1, 2)] = -p0
            * (cos_theta_1 * (cos_theta_2 * t23 + sin_theta_2 * theta_2_ddot)
                - sin_theta_1 * (t17 * t32 - cos_theta_2 * theta_1_ddot));
        dtau_dq[(1, 3)] = p0
            * (sin_theta_2 * (t24 + t25 - cos_theta_1 * theta_1_ddot)
                - cos_theta_2 * (phi_ddot + t13 * t17 + sin_theta_1 * theta_2_ddot));
        dtau_dq[(2, 1)] = -cos_theta_1 * t6 * t21;
        dtau_dq[(2, 2)] = t6
            * (phi_dot * (phi_dot * (t38 - t8 * (t35 - lit::<Real>(1.0))) + t3 * t10)
                + sin_theta_1 * (L * sin_theta_2 * phi_ddot - r_ddot) + t39);
        dtau_dq[(2, 3)] = p0
            * (L
                * (t49
                    + t2
                        * (cos_theta_1
                            * (sin_theta_2 * phi_dot
                                * (t33 + lit::<Real>(2.0) * theta_2_dot) - t50) - t51
                            - t2 * theta_1_dot * theta_2_dot) + theta_2_dot * t17)
                + sin_theta_2 * (cos_theta_1 * (t26 - r_ddot) - sin_theta_1 * g));
        dtau_dq[(3, 1)] = p0 * (t50 + t7 * t21);
        dtau_dq[(3, 2)] = p0
            * (cos_theta_1
                * (sin_theta_2 * (phi_dot * phi_dot * (r + sin_theta_1 * t40) - r_ddot)
                    + L * phi_ddot) - sin_theta_1 * (t1 * t12 * t14 + sin_theta_2 * g));
        dtau_dq[(3, 3)] = p0
            * (cos_theta_2
                * (t39
                    + phi_dot
                        * (phi_dot * (t38 - t0 * t40) - t5 * t14 * lit::<Real>(4.0))
                    + t22 * t40 - sin_theta_1 * r_ddot)
                + phi_dot * (L * t0 * phi_dot - lit::<Real>(2.0) * sin_theta_2 * r_dot)
                - t16 * phi_ddot - L * t22);
        let mut dtau_dqd = zeros::<Real, 4, 4>();
        dtau_dqd[(0, 0)] = lit::<Real>(2.0)
            * (m_p * (L * (cos_theta_2 * t11 - r * t7 * theta_2_dot) + r * r_dot)
                + r_dot * t20);
        dtau_dqd[(0, 1)] = t12 * t41;
        dtau_dqd[(0, 2)] = (L
            * (cos_theta_1 * (theta_2_dot * sin_theta_2 * sin_theta_2 + t1 * t33)
                + t7 * t42) + cos_theta_2 * r * t28) * p4;
        dtau_dqd[(0, 3)] = -sin_theta_2 * p4 * (r * (theta_2_dot + t33) - t18 * t43);
        dtau_dqd[(1, 0)] = -lit::<Real>(2.0) * (phi_dot * t41 + t6 * theta_2_dot);
        dtau_dqd[(1, 2)] = -p4 * (sin_theta_1 * t42 + t5 * theta_2_dot);
        dtau_dqd[(1, 3)] = -p4 * (t34 + cos_theta_2 * (phi_dot + t36));
        dtau_dqd[(2, 0)] = -cos_theta_1 * (t27 + cos_theta_2 * t10) * t44;
        dtau_dqd[(2, 2)] = -t32 * t45;
        dtau_dqd[(2, 3)] = -t46;
        dtau_dqd[(3, 0)] = p4 * (t30 - cos_theta_2 * (t18 * (t31 - t42) - r_dot));
        dtau_dqd[(3, 1)] = phi_dot * t44;
        dtau_dqd[(3, 2)] = t46;
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }
}
