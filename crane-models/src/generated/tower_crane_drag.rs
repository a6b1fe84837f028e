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
    LagrangianModel, ModelError, ParameterInfo, visual, zeros,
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
    /// `p7581 = L*m_p`
    p7581: Real,
    /// `p76869 = m_p*L^2`
    p76869: Real,
    /// `p47578 = m_p + m_t`
    p47578: Real,
    /// `p74198 = L*m_p*g`
    p74198: Real,
    /// `p16725 = 2*L*m_p`
    p16725: Real,
    /// `p99525 = w_x*c_d`
    p99525: Real,
    /// `p59717 = w_x^2`
    p59717: Real,
    /// `p90407 = L^2`
    p90407: Real,
    /// `p347 = L*c_d`
    p347: Real,
    /// `p6375 = L^2*c_d`
    p6375: Real,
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
        let t94781 = L * m_p;
        let t93837 = L * L;
        Params {
            values,
            p7581: t94781,
            p76869: m_p * t93837,
            p47578: m_p + m_t,
            p74198: t94781 * g,
            p16725: t94781 * lit::<Real>(2.0),
            p99525: w_x * c_d,
            p59717: w_x * w_x,
            p90407: t93837,
            p347: L * c_d,
            p6375: t93837 * c_d,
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
    const VISUAL: visual::Scene = visual::Scene {
        points: &["mast_foot", "mast_top", "jib_end", "trolley", "payload"],
        links: &[
            visual::Link {
                name: "mast",
                from: 0,
                to: 1,
                kind: visual::LinkKind::Beam,
                radius: Some(visual::Size::Metres(0.6)),
            },
            visual::Link {
                name: "jib",
                from: 1,
                to: 2,
                kind: visual::LinkKind::Beam,
                radius: Some(visual::Size::Metres(0.35)),
            },
            visual::Link {
                name: "rope",
                from: 3,
                to: 4,
                kind: visual::LinkKind::Rope,
                radius: Some(visual::Size::Metres(0.05)),
            },
        ],
        bodies: &[
            visual::Body {
                name: "trolley",
                at: 3,
                shape: visual::Shape::Box(
                    Some([
                        visual::Size::Metres(1.5),
                        visual::Size::Metres(1.2),
                        visual::Size::Metres(0.6),
                    ]),
                ),
            },
            visual::Body {
                name: "payload",
                at: 4,
                shape: visual::Shape::Box(
                    Some([
                        visual::Size::Metres(1.5),
                        visual::Size::Metres(1.5),
                        visual::Size::Metres(1.2),
                    ]),
                ),
            },
        ],
        trace: Some(4),
    };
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
        let p7581 = params.p7581;
        let p76869 = params.p76869;
        let p47578 = params.p47578;
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let t89325 = cos_theta_2 * cos_theta_2;
        let t64621 = r * r;
        let t68752 = cos_theta_1 * cos_theta_2;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = (L
            * (L * (lit::<Real>(1.0) - cos_theta_1 * cos_theta_1 * t89325)
                + cos_theta_2 * r * sin_theta_1 * lit::<Real>(2.0)) + t64621) * m_p
            + t64621 * m_t + J_s;
        mass[(0, 1)] = -sin_theta_2 * p7581;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = -sin_theta_2 * t68752 * p76869;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = p7581 * (cos_theta_2 * r + L * sin_theta_1);
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p47578;
        mass[(1, 2)] = p7581 * t68752;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -sin_theta_1 * sin_theta_2 * p7581;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = t89325 * p76869;
        mass[(3, 3)] = p76869;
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
        let p7581 = params.p7581;
        let p76869 = params.p76869;
        let p47578 = params.p47578;
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let t93331 = cos_theta_2 * p7581;
        let t7249 = p47578 * r + sin_theta_1 * t93331;
        let t95692 = cos_theta_2 * L;
        let t92746 = t93331 * (r + sin_theta_1 * t95692) * cos_theta_1;
        let t73608 = r * sin_theta_1 - t95692 * cos_theta_1 * cos_theta_1;
        let t73182 = p7581 * sin_theta_2;
        let t5731 = theta_2_dot * t73182;
        let t4760 = t7249 * phi_dot;
        let t66470 = t92746 * phi_dot;
        let t58338 = p76869 * cos_theta_2 * sin_theta_2;
        let t79536 = sin_theta_1 * theta_1_dot;
        let t98965 = cos_theta_1 * p76869;
        let t78596 = sin_theta_2 * sin_theta_2 * t98965;
        let t64491 = t73608 * t73182 * phi_dot;
        let t17525 = t93331 * phi_dot;
        let t65808 = t98965 * cos_theta_2 * cos_theta_2;
        let t8283 = phi_dot * t65808 + theta_1_dot * t58338;
        let mut coriolis = zeros::<Real, 4, 4>();
        coriolis[(0, 0)] = t7249 * r_dot + theta_1_dot * t92746 - t73608 * t5731;
        coriolis[(0, 1)] = t4760;
        coriolis[(0, 2)] = t66470 + t58338 * t79536 + theta_2_dot * t78596;
        coriolis[(0, 3)] = theta_1_dot * t78596 - t64491 - r * t5731;
        coriolis[(1, 0)] = -(t4760 + t93331 * theta_2_dot);
        coriolis[(1, 2)] = -(t93331 * t79536 + cos_theta_1 * t5731);
        coriolis[(1, 3)] = -(t17525 + theta_1_dot * cos_theta_1 * t73182
            + sin_theta_1 * t93331 * theta_2_dot);
        coriolis[(2, 0)] = -(t66470 + theta_2_dot * t65808);
        coriolis[(2, 2)] = -theta_2_dot * t58338;
        coriolis[(2, 3)] = -t8283;
        coriolis[(3, 0)] = t64491 + t93331 * r_dot + theta_1_dot * t65808;
        coriolis[(3, 1)] = t17525;
        coriolis[(3, 2)] = t8283;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> SVector<Real, 4> {
        let theta_1 = q[2];
        let theta_2 = q[3];
        let p74198 = params.p74198;
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = sin_theta_1 * cos_theta_2 * p74198;
        gravity[3] = p74198 * cos_theta_1 * sin_theta_2;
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
        let p7581 = params.p7581;
        let p76869 = params.p76869;
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t9081 = cos_theta_2 * sin_theta_1;
        let t45924 = theta_2_dot * sin_theta_2;
        let t29473 = L * cos_theta_1;
        let t26013 = theta_1_dot * sin_theta_2;
        let mut mass_dot = zeros::<Real, 4, 4>();
        mass_dot[(0, 0)] = ((L
            * (cos_theta_2
                * (cos_theta_1 * ((r + L * t9081) * theta_1_dot + t45924 * t29473)
                    + sin_theta_1 * r_dot) - r * sin_theta_1 * t45924) + r * r_dot) * m_p
            + r * r_dot * m_t) * lit::<Real>(2.0);
        mass_dot[(0, 1)] = -cos_theta_2 * theta_2_dot * p7581;
        mass_dot[(1, 0)] = mass_dot[(0, 1)];
        mass_dot[(0, 2)] = (cos_theta_1 * theta_2_dot
            * (lit::<Real>(1.0) - lit::<Real>(2.0) * cos_theta_2 * cos_theta_2)
            + t9081 * t26013) * p76869;
        mass_dot[(2, 0)] = mass_dot[(0, 2)];
        mass_dot[(0, 3)] = -p7581
            * (r * t45924 - cos_theta_2 * r_dot - theta_1_dot * t29473);
        mass_dot[(3, 0)] = mass_dot[(0, 3)];
        mass_dot[(1, 2)] = -p7581 * (t9081 * theta_1_dot + cos_theta_1 * t45924);
        mass_dot[(2, 1)] = mass_dot[(1, 2)];
        mass_dot[(1, 3)] = -p7581 * (cos_theta_1 * t26013 + t9081 * theta_2_dot);
        mass_dot[(3, 1)] = mass_dot[(1, 3)];
        mass_dot[(2, 2)] = -cos_theta_2 * t45924 * lit::<Real>(2.0) * p76869;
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
        let p7581 = params.p7581;
        let p76869 = params.p76869;
        let p47578 = params.p47578;
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t53385 = cos_theta_1 * cos_theta_1;
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let t89325 = cos_theta_2 * cos_theta_2;
        let t64621 = r * r;
        let t88162 = sin_theta_2 * p7581;
        let t98965 = cos_theta_1 * p76869;
        let t24448 = cos_theta_2 * sin_theta_2;
        let t93331 = cos_theta_2 * p7581;
        let t74753 = sin_theta_1 * t93331;
        let t20241 = r * p47578 + t74753;
        let t44840 = L * cos_theta_2;
        let t67891 = t93331 * cos_theta_1 * (r + sin_theta_1 * t44840);
        let t2641 = t88162 * (r * sin_theta_1 - t53385 * t44840);
        let t37511 = t20241 * phi_dot;
        let t92715 = t67891 * phi_dot;
        let t52641 = p76869 * t24448;
        let t37700 = t98965 * sin_theta_2 * sin_theta_2;
        let t49249 = t2641 * phi_dot;
        let t99092 = cos_theta_1 * t88162;
        let t17525 = t93331 * phi_dot;
        let t51771 = t89325 * t98965;
        let t16854 = phi_dot * t51771 + theta_1_dot * t52641;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = (L
            * (L * (lit::<Real>(1.0) - t53385 * t89325)
                + cos_theta_2 * r * sin_theta_1 * lit::<Real>(2.0)) + t64621) * m_p
            + t64621 * m_t + J_s;
        mass[(0, 1)] = -t88162;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = -t98965 * t24448;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = p7581 * (cos_theta_2 * r + L * sin_theta_1);
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p47578;
        mass[(1, 2)] = cos_theta_1 * t93331;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -sin_theta_1 * t88162;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = t89325 * p76869;
        mass[(3, 3)] = p76869;
        let mut coriolis = zeros::<Real, 4, 4>();
        coriolis[(0, 0)] = t20241 * r_dot + theta_1_dot * t67891 - theta_2_dot * t2641;
        coriolis[(0, 1)] = t37511;
        coriolis[(0, 2)] = t92715 + sin_theta_1 * theta_1_dot * t52641
            + theta_2_dot * t37700;
        coriolis[(0, 3)] = theta_1_dot * t37700 - t49249 - r * t88162 * theta_2_dot;
        coriolis[(1, 0)] = -(t37511 + t93331 * theta_2_dot);
        coriolis[(1, 2)] = -(t74753 * theta_1_dot + theta_2_dot * t99092);
        coriolis[(1, 3)] = -(t17525 + theta_1_dot * t99092 + t74753 * theta_2_dot);
        coriolis[(2, 0)] = -(t92715 + theta_2_dot * t51771);
        coriolis[(2, 2)] = -theta_2_dot * t52641;
        coriolis[(2, 3)] = -t16854;
        coriolis[(3, 0)] = t49249 + t93331 * r_dot + theta_1_dot * t51771;
        coriolis[(3, 1)] = t17525;
        coriolis[(3, 2)] = t16854;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = t74753 * g;
        gravity[3] = t99092 * g;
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
        let p7581 = params.p7581;
        let p76869 = params.p76869;
        let p47578 = params.p47578;
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t53385 = cos_theta_1 * cos_theta_1;
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let t89325 = cos_theta_2 * cos_theta_2;
        let t64621 = r * r;
        let t88162 = sin_theta_2 * p7581;
        let t24448 = cos_theta_2 * sin_theta_2;
        let t93331 = cos_theta_2 * p7581;
        let t17249 = r * p47578 + sin_theta_1 * t93331;
        let t96546 = lit::<Real>(2.0) * phi_dot;
        let t75637 = r_dot * t96546;
        let t97579 = cos_theta_1 * t96546;
        let t44840 = L * cos_theta_2;
        let t62633 = t93331 * (r + sin_theta_1 * t44840);
        let t79536 = sin_theta_1 * theta_1_dot;
        let t58365 = p76869 * theta_1_dot;
        let t76036 = t24448 * t58365;
        let t71193 = cos_theta_1 * lit::<Real>(2.0);
        let t18865 = r * sin_theta_1 - t53385 * t44840;
        let t42025 = t88162 * theta_2_dot;
        let t95403 = t93331 * theta_2_dot;
        let t31889 = t89325 * t97579;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = (L
            * (L * (lit::<Real>(1.0) - t53385 * t89325)
                + cos_theta_2 * r * sin_theta_1 * lit::<Real>(2.0)) + t64621) * m_p
            + t64621 * m_t + J_s;
        mass[(0, 1)] = -t88162;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = -cos_theta_1 * p76869 * t24448;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = p7581 * (cos_theta_2 * r + L * sin_theta_1);
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p47578;
        mass[(1, 2)] = cos_theta_1 * t93331;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -sin_theta_1 * t88162;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = t89325 * p76869;
        mass[(3, 3)] = p76869;
        let mut coriolis_force = zeros::<Real, 4, 1>();
        coriolis_force[0] = t17249 * t75637 + theta_1_dot * t97579 * t62633
            + t79536 * t76036 + t58365 * theta_2_dot * sin_theta_2 * sin_theta_2 * t71193
            - t96546 * t18865 * t42025 - r * theta_2_dot * t42025;
        coriolis_force[1] = -(phi_dot * t17249 * phi_dot + t96546 * t95403
            + t93331 * theta_1_dot * t79536 + theta_1_dot * t71193 * t42025
            + sin_theta_1 * theta_2_dot * t95403);
        coriolis_force[2] = -(phi_dot * t62633 * cos_theta_1 * phi_dot
            + p76869 * theta_2_dot * t31889 + lit::<Real>(2.0) * t76036 * theta_2_dot);
        coriolis_force[3] = t88162 * phi_dot * phi_dot * t18865 + t93331 * t75637
            + t58365 * t31889 + theta_1_dot * t76036;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = sin_theta_1 * t93331 * g;
        gravity[3] = cos_theta_1 * t88162 * g;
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
        let p74198 = params.p74198;
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let t493 = cos_theta_1 * cos_theta_2 * p74198;
        let mut stiffness = zeros::<Real, 4, 4>();
        stiffness[(2, 2)] = t493;
        stiffness[(2, 3)] = -p74198 * sin_theta_1 * sin_theta_2;
        stiffness[(3, 2)] = stiffness[(2, 3)];
        stiffness[(3, 3)] = t493;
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
        let t89325 = cos_theta_2 * cos_theta_2;
        let t68752 = cos_theta_1 * cos_theta_2;
        let t64621 = r * r;
        let t1581 = r_dot * r_dot;
        ((L
            * (phi_dot
                * (L
                    * (phi_dot * (lit::<Real>(1.0) - cos_theta_1 * cos_theta_1 * t89325)
                        - (theta_1_dot * sin_theta_2 * t68752
                            - theta_2_dot * sin_theta_1) * lit::<Real>(2.0))
                    + lit::<Real>(2.0)
                        * (cos_theta_2 * (theta_2_dot + phi_dot * sin_theta_1) * r
                            - sin_theta_2 * r_dot))
                + lit::<Real>(2.0) * r_dot
                    * (theta_1_dot * t68752 - sin_theta_2 * theta_2_dot * sin_theta_1)
                + L * (t89325 * theta_1_dot * theta_1_dot + theta_2_dot * theta_2_dot))
            + t64621 * phi_dot * phi_dot + t1581) * m_p
            + phi_dot * phi_dot * (t64621 * m_t + J_s) + t1581 * m_t) * lit::<Real>(0.5)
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
        let p7581 = params.p7581;
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t48387 = phi_dot * sin_theta_1;
        let t42961 = lit::<Real>(2.0) * theta_1_dot;
        let t85182 = phi_dot * lit::<Real>(2.0);
        let t89124 = cos_theta_1 * theta_2_dot;
        let t80353 = theta_1_dot * theta_1_dot;
        let t18753 = sin_theta_1 * theta_2_ddot;
        let t28357 = phi_ddot * r + t85182 * r_dot;
        let t46765 = phi_dot * phi_dot;
        let t14971 = r * t46765;
        let t58398 = t14971 - r_ddot;
        let t43606 = cos_theta_1 * phi_dot;
        let mut tau = zeros::<Real, 4, 1>();
        tau[0] = (L
            * (cos_theta_2
                * (L
                    * (cos_theta_1
                        * (cos_theta_2
                            * ((t48387 - theta_2_dot) * t42961 - cos_theta_1 * phi_ddot)
                            + (t85182 * t89124 - theta_1_ddot) * sin_theta_2)
                        + sin_theta_1 * sin_theta_2 * t80353)
                    + (cos_theta_1 * theta_1_dot * t85182
                        + sin_theta_1 * lit::<Real>(2.0) * phi_ddot + theta_2_ddot) * r
                    + sin_theta_1 * t85182 * r_dot) + L * (phi_ddot + t18753)
                - theta_2_dot
                    * (sin_theta_2 * r * (theta_2_dot + sin_theta_1 * t85182)
                        - L * cos_theta_1 * t42961) - sin_theta_2 * r_ddot) + r * t28357)
            * m_p + r * t28357 * m_t + phi_ddot * J_s;
        tau[1] = -(m_p
            * (L
                * (cos_theta_2
                    * (sin_theta_1 * (t80353 + t46765 + theta_2_dot * theta_2_dot)
                        + theta_2_dot * t85182 - cos_theta_1 * theta_1_ddot)
                    + sin_theta_2 * (phi_ddot + t18753 + t42961 * t89124)) + t14971
                - r_ddot) + m_t * t58398);
        tau[2] = -cos_theta_2
            * (L
                * (cos_theta_1
                    * (cos_theta_2 * phi_dot * (t48387 + theta_2_dot * lit::<Real>(2.0))
                        + phi_ddot * sin_theta_2) + theta_2_dot * t42961 * sin_theta_2
                    - cos_theta_2 * theta_1_ddot) + cos_theta_1 * t58398
                - sin_theta_1 * g) * p7581;
        tau[3] = p7581
            * (L
                * (theta_2_ddot + sin_theta_1 * phi_ddot
                    + cos_theta_2
                        * (sin_theta_2 * t80353
                            - t43606 * (sin_theta_2 * t43606 - cos_theta_2 * t42961)))
                + sin_theta_2 * (sin_theta_1 * t58398 + cos_theta_1 * g)
                + cos_theta_2 * t28357);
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
        let p7581 = params.p7581;
        let p76869 = params.p76869;
        let p47578 = params.p47578;
        let p16725 = params.p16725;
        let t85182 = phi_dot * lit::<Real>(2.0);
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t26261 = theta_1_dot * cos_theta_1;
        let t17681 = t85182 * t26261 + lit::<Real>(2.0) * sin_theta_1 * phi_ddot
            + theta_2_ddot;
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let t68206 = t85182 * sin_theta_1 + theta_2_dot;
        let t45924 = theta_2_dot * sin_theta_2;
        let t44092 = phi_ddot * r + phi_dot * r_dot;
        let t41380 = theta_1_dot * sin_theta_1;
        let t49320 = cos_theta_1 * phi_ddot;
        let t31954 = phi_dot * cos_theta_1;
        let t30208 = t26261 * sin_theta_2;
        let t53385 = cos_theta_1 * cos_theta_1;
        let t60921 = lit::<Real>(2.0) * t53385;
        let t70977 = sin_theta_1 * theta_2_dot;
        let t3692 = lit::<Real>(2.0) * cos_theta_2;
        let t36577 = phi_ddot * cos_theta_2;
        let t69061 = sin_theta_2 * theta_1_ddot;
        let t30999 = r * t31954;
        let t91365 = cos_theta_1 * L;
        let t89124 = cos_theta_1 * theta_2_dot;
        let t37853 = t85182 * t89124;
        let t48387 = phi_dot * sin_theta_1;
        let t42961 = lit::<Real>(2.0) * theta_1_dot;
        let t89325 = cos_theta_2 * cos_theta_2;
        let t80353 = theta_1_dot * theta_1_dot;
        let t44432 = sin_theta_1 * sin_theta_2;
        let t46765 = phi_dot * phi_dot;
        let t79270 = t80353 + t46765 + theta_2_dot * theta_2_dot;
        let t93331 = cos_theta_2 * p7581;
        let t3774 = sin_theta_1 * r;
        let t95692 = cos_theta_2 * L;
        let t85175 = L * t3692;
        let t76676 = phi_ddot * sin_theta_2;
        let t29668 = cos_theta_1 * g;
        let t47314 = r + sin_theta_1 * t95692;
        let t17249 = r * p47578 + sin_theta_1 * t93331;
        let t29897 = cos_theta_2 * t31954 + theta_1_dot * sin_theta_2;
        let t8160 = t3692 * p7581;
        let t7 = t3692 * p76869;
        let t95181 = t29897 * t7;
        let mut dtau_dq = zeros::<Real, 4, 4>();
        dtau_dq[(0, 1)] = ((t17681 * cos_theta_2 - t68206 * t45924) * L
            + lit::<Real>(2.0) * t44092) * m_p + lit::<Real>(2.0) * t44092 * m_t;
        dtau_dq[(0, 2)] = -(cos_theta_2
            * (lit::<Real>(2.0) * (r * (phi_dot * t41380 - t49320) - r_dot * t31954)
                - L
                    * (theta_1_dot
                        * (t30208
                            - (phi_dot * (lit::<Real>(1.0) - t60921) - t70977) * t3692)
                        - sin_theta_1
                            * (lit::<Real>(2.0) * cos_theta_1
                                * (t85182 * t45924 - t36577) - t69061)))
            + lit::<Real>(2.0) * theta_2_dot * (sin_theta_2 * t30999 + L * t41380)
            - theta_2_ddot * t91365) * p7581;
        dtau_dq[(0, 3)] = -p7581
            * (L
                * (cos_theta_1
                    * (t37853
                        + t3692
                            * (sin_theta_2 * ((t48387 - theta_2_dot) * t42961 - t49320)
                                - cos_theta_2 * (t37853 - theta_1_ddot)) - theta_1_ddot)
                    + sin_theta_1 * (lit::<Real>(1.0) - lit::<Real>(2.0) * t89325)
                        * t80353)
                + r * (t17681 * sin_theta_2 + cos_theta_2 * theta_2_dot * t68206)
                + t85182 * r_dot * t44432 + cos_theta_2 * r_ddot);
        dtau_dq[(1, 1)] = -p47578 * t46765;
        dtau_dq[(1, 2)] = -p7581
            * (cos_theta_1 * (cos_theta_2 * t79270 + theta_2_ddot * sin_theta_2)
                - sin_theta_1 * (t45924 * t42961 - cos_theta_2 * theta_1_ddot));
        dtau_dq[(1, 3)] = p7581
            * (sin_theta_2
                * (sin_theta_1 * t79270 + t85182 * theta_2_dot
                    - cos_theta_1 * theta_1_ddot)
                - cos_theta_2
                    * (phi_ddot + t89124 * t42961 + sin_theta_1 * theta_2_ddot));
        dtau_dq[(2, 1)] = -cos_theta_1 * t46765 * t93331;
        dtau_dq[(2, 2)] = t93331
            * (phi_dot
                * (phi_dot * (t3774 - (t60921 - lit::<Real>(1.0)) * t95692)
                    + sin_theta_1 * theta_2_dot * t85175)
                + sin_theta_1 * (L * t76676 - r_ddot) + t29668);
        dtau_dq[(2, 3)] = p7581
            * (L
                * (t49320
                    + t3692
                        * (cos_theta_1
                            * (phi_dot * sin_theta_2
                                * (t48387 + lit::<Real>(2.0) * theta_2_dot) - t36577)
                            - t69061 - theta_1_dot * theta_2_dot * t3692)
                    + theta_2_dot * t42961)
                + sin_theta_2 * (cos_theta_1 * (r * t46765 - r_ddot) - sin_theta_1 * g));
        dtau_dq[(3, 1)] = p7581 * (t36577 + t44432 * t46765);
        dtau_dq[(3, 2)] = p7581
            * (cos_theta_1
                * (sin_theta_2
                    * (phi_dot * phi_dot * (r + sin_theta_1 * t85175) - r_ddot)
                    + phi_ddot * L)
                - sin_theta_1 * (t85182 * theta_1_dot * L * t89325 + sin_theta_2 * g));
        dtau_dq[(3, 3)] = p7581
            * (cos_theta_2
                * (t29668
                    + phi_dot
                        * (phi_dot * (t3774 - t53385 * t85175)
                            - theta_1_dot * sin_theta_2 * t91365 * lit::<Real>(4.0))
                    + t80353 * t85175 - sin_theta_1 * r_ddot)
                + phi_dot
                    * (phi_dot * L * t53385 - lit::<Real>(2.0) * sin_theta_2 * r_dot)
                - r * t76676 - L * t80353);
        let mut dtau_dqd = zeros::<Real, 4, 4>();
        dtau_dqd[(0, 0)] = lit::<Real>(2.0)
            * (m_p
                * (L
                    * (cos_theta_2
                        * (cos_theta_1 * (theta_1_dot * t47314 + t45924 * t91365)
                            + sin_theta_1 * r_dot) - sin_theta_1 * t45924 * r)
                    + r * r_dot) + r * r_dot * m_t);
        dtau_dqd[(0, 1)] = t85182 * t17249;
        dtau_dqd[(0, 2)] = (L
            * (cos_theta_1
                * (theta_2_dot * sin_theta_2 * sin_theta_2
                    + phi_dot * sin_theta_1 * t89325)
                + cos_theta_2 * sin_theta_2 * t41380) + cos_theta_2 * t30999) * p16725;
        dtau_dqd[(0, 3)] = -sin_theta_2 * p16725
            * (r * (theta_2_dot + t48387) - t91365 * t29897);
        dtau_dqd[(1, 0)] = -lit::<Real>(2.0) * (phi_dot * t17249 + theta_2_dot * t93331);
        dtau_dqd[(1, 2)] = -p16725 * (cos_theta_2 * t41380 + cos_theta_1 * t45924);
        dtau_dqd[(1, 3)] = -p16725 * (t30208 + cos_theta_2 * (phi_dot + t70977));
        dtau_dqd[(2, 0)] = -cos_theta_1 * (phi_dot * t47314 + theta_2_dot * t95692)
            * t8160;
        dtau_dqd[(2, 2)] = -t45924 * t7;
        dtau_dqd[(2, 3)] = -t95181;
        dtau_dqd[(3, 0)] = p16725
            * (phi_dot * r * t44432
                - cos_theta_2
                    * (t91365 * (sin_theta_2 * t31954 - theta_1_dot * cos_theta_2)
                        - r_dot));
        dtau_dqd[(3, 1)] = phi_dot * t8160;
        dtau_dqd[(3, 2)] = t95181;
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
        let t76420 = sin_theta_1 * lit::<Real>(2.0);
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t88065 = w_x * sin_phi;
        let t67177 = cos_theta_2 * phi_dot * cos_theta_1;
        let t29473 = L * cos_theta_1;
        let t93475 = phi_dot + sin_theta_1 * theta_2_dot;
        let t34941 = r_dot - w_x * cos_phi;
        let t14482 = sin_theta_2 * t34941;
        let t65046 = t88065 + phi_dot * r;
        let t2919 = lit::<Real>(2.0) * r;
        let t70605 = lit::<Real>(2.0) * sin_theta_2;
        let t95840 = cos_theta_2 * theta_1_dot;
        let t35325 = L * t95840;
        let t67068 = L * theta_2_dot;
        let t17204 = ::crane_models::runtime::root_of_squares(
            L
                * (phi_dot
                    * (cos_theta_2
                        * ((theta_2_dot + phi_dot * sin_theta_1) * t2919
                            + t76420 * t88065 - t29473 * (t67177 + theta_1_dot * t70605))
                        + L * (phi_dot + t76420 * theta_2_dot) - t34941 * t70605)
                    + t95840 * (lit::<Real>(2.0) * cos_theta_1 * t34941 + t35325)
                    - theta_2_dot
                        * (t76420 * sin_theta_2 * r_dot
                            - lit::<Real>(2.0) * w_x
                                * (cos_theta_2 * sin_phi
                                    + sin_theta_1 * sin_theta_2 * cos_phi) - t67068))
                + w_x
                    * (w_x + phi_dot * sin_phi * t2919
                        - lit::<Real>(2.0) * r_dot * cos_phi) + r * r * phi_dot * phi_dot
                + r_dot * r_dot,
        ) * c_d;
        let t63629 = L * t17204;
        let mut forces = zeros::<Real, 4, 1>();
        forces[0] = -((L
            * (cos_theta_2
                * ((phi_dot * t76420 + theta_2_dot) * r + sin_theta_1 * t88065
                    - (t67177 + theta_1_dot * sin_theta_2) * t29473) + L * t93475
                - t14482) + r * t65046) * t17204 - tau_s);
        forces[1] = t17204 * (L * (sin_theta_2 * t93475 - cos_theta_1 * t95840) - t34941)
            + F_r;
        forces[2] = cos_theta_2
            * (cos_theta_1 * (L * phi_dot * sin_theta_2 - t34941) - t35325) * t63629;
        forces[3] = -t63629
            * (t67068 + sin_theta_1 * (L * phi_dot - t14482) + cos_theta_2 * t65046);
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
        let p99525 = params.p99525;
        let p59717 = params.p59717;
        let p90407 = params.p90407;
        let p347 = params.p347;
        let p6375 = params.p6375;
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t53385 = cos_theta_1 * cos_theta_1;
        let t92753 = sin_phi * w_x;
        let t38725 = cos_theta_1 * theta_1_dot;
        let t13582 = cos_theta_2 * r;
        let t44840 = L * cos_theta_2;
        let t41098 = t38725 * t44840;
        let t25988 = r_dot + t41098;
        let t85644 = w_x * cos_phi;
        let t6236 = lit::<Real>(2.0) * t85644;
        let t81410 = theta_2_dot * r;
        let t48531 = sin_theta_2 * t81410;
        let t49850 = L * t38725;
        let t20227 = lit::<Real>(2.0) * t49850;
        let t98912 = L * sin_theta_1;
        let t86816 = t13582 + t98912;
        let t68169 = theta_2_dot * t86816;
        let t93307 = sin_theta_2 * w_x;
        let t18600 = sin_phi * (r_dot + t85644);
        let t55236 = r * phi_dot;
        let t6387 = cos_phi * t55236;
        let t30557 = theta_2_dot * sin_theta_1;
        let t85917 = phi_dot + t30557;
        let t69513 = cos_theta_2 * t38725;
        let t80414 = sin_theta_2 * t85917 - t69513;
        let t64467 = sin_theta_1 * phi_dot;
        let t1036 = theta_2_dot + t64467;
        let t14772 = cos_theta_2 * t1036;
        let t2919 = lit::<Real>(2.0) * r;
        let t60554 = cos_theta_2 * sin_phi;
        let t48776 = sin_theta_2 * sin_theta_1;
        let t83790 = cos_phi * t48776;
        let t92831 = t60554 + t83790;
        let t58856 = theta_2_dot * cos_theta_1;
        let t44439 = sin_phi * lit::<Real>(2.0);
        let t42961 = lit::<Real>(2.0) * theta_1_dot;
        let t71250 = cos_phi * t58856;
        let t96546 = lit::<Real>(2.0) * phi_dot;
        let t16988 = sin_theta_1 * t96546;
        let t45777 = r * (t16988 + theta_2_dot * lit::<Real>(3.0));
        let t85972 = lit::<Real>(2.0) * sin_theta_1;
        let t86886 = t92753 * t85972;
        let t13470 = cos_theta_2 * r_dot;
        let t87057 = cos_theta_2 * theta_2_dot;
        let t5302 = r * lit::<Real>(3.0);
        let t40814 = L * phi_dot;
        let t96419 = sin_theta_2 * r_dot;
        let t21338 = t40814 - t96419;
        let t20153 = t92753 + t55236;
        let t29641 = cos_theta_2 * t20153;
        let t67068 = L * theta_2_dot;
        let t73465 = t29641 + t67068;
        let t71620 = lit::<Real>(2.0) * t73465;
        let t7295 = lit::<Real>(2.0) * r_dot;
        let t48346 = t85644 - t7295;
        let t64597 = t41098 - t48346;
        let t9081 = cos_theta_2 * sin_theta_1;
        let t74093 = t92753 * t9081;
        let t50618 = t48776 * t67068;
        let t34499 = phi_dot + lit::<Real>(2.0) * t30557;
        let t83545 = L * sin_theta_2;
        let t59635 = t34499 * t83545;
        let t66625 = sin_phi * t48776;
        let t27959 = cos_theta_2 * cos_phi;
        let t70215 = t66625 - t27959;
        let t55536 = w_x * t70215;
        let t7811 = cos_theta_2 * t92753 * t38725;
        let t51776 = r * t80414;
        let t30397 = r_dot * t9081;
        let t93771 = sin_phi * sin_theta_2;
        let t4616 = cos_phi * t9081;
        let t25198 = t93771 - t4616;
        let t18124 = w_x * t25198;
        let t62509 = lit::<Real>(3.0) * t64467;
        let t49712 = theta_2_dot * lit::<Real>(2.0);
        let t70216 = t62509 + t49712;
        let t26909 = sin_phi * t9081;
        let t51402 = sin_theta_2 * cos_phi;
        let t16973 = w_x * (t26909 + t51402);
        let t68173 = sin_phi * r_dot;
        let t15037 = sin_phi * sin_phi;
        let t43606 = cos_theta_1 * phi_dot;
        let t57603 = cos_theta_2 * t43606;
        let t93577 = sin_theta_2 * lit::<Real>(2.0);
        let t81842 = t86886 - L * cos_theta_1 * (t57603 + theta_1_dot * t93577);
        let t44648 = L * t34499;
        let t81093 = r_dot - t85644;
        let t61279 = t93577 * t81093;
        let t84046 = lit::<Real>(2.0) * t81093;
        let t65607 = theta_1_dot * t44840;
        let t95840 = cos_theta_2 * theta_1_dot;
        let t59407 = lit::<Real>(2.0) * t48776;
        let t1302 = r_dot * t59407;
        let t32435 = t67068 - t1302;
        let t710 = lit::<Real>(2.0) * r_dot * cos_phi;
        let t64621 = r * r;
        let t46765 = phi_dot * phi_dot;
        let t1581 = r_dot * r_dot;
        let t53700 = t64621 * t46765 + t1581;
        let t75325 = L
            * (phi_dot * (cos_theta_2 * (t1036 * t2919 + t81842) + t44648 - t61279)
                + (cos_theta_1 * t84046 + t65607) * t95840
                - theta_2_dot * (-lit::<Real>(2.0) * w_x * t92831 - t32435))
            + w_x * (w_x + t55236 * t44439 - t710) + t53700;
        let t36532 = ::crane_models::runtime::reciprocal_root_of_squares(t75325);
        let t82087 = ::crane_models::runtime::root_of_squares(t75325);
        let t23028 = theta_2_dot * t44840;
        let t28461 = sin_theta_1 * t81093;
        let t63456 = t38725 * r;
        let t59015 = t28461 + t63456;
        let t61834 = lit::<Real>(3.0) * t30557;
        let t77508 = t96546 + t61834;
        let t73752 = sin_theta_1 * t44840;
        let t11326 = phi_dot * (t5302 + t73752);
        let t92059 = lit::<Real>(2.0) * t92753;
        let t21310 = t23028 + t92059;
        let t78301 = L * theta_1_dot;
        let t36118 = t48776 * t78301;
        let t49786 = lit::<Real>(2.0) - t53385;
        let t42832 = t64467 + theta_2_dot * t49786;
        let t338 = sin_theta_2 * t38725;
        let t76011 = t92753 * t338;
        let t32361 = t41098 + t81093;
        let t51221 = r * t70216;
        let t59118 = t92753 * sin_theta_1;
        let t89 = lit::<Real>(4.0) * t59118;
        let t76464 = theta_2_dot * t92753;
        let t90490 = lit::<Real>(2.0) * t76464;
        let t71302 = t15037 * p59717;
        let t91683 = sin_theta_1 * t71302;
        let t71826 = sin_theta_2 * t81093;
        let t11657 = L * t30557;
        let t88522 = t71826 - t11657;
        let t90729 = L * t85917;
        let t63643 = t90729 - t71826;
        let t41972 = t55236 + t92059;
        let t7737 = t71302 + t55236 * t41972;
        let t72436 = r + t73752;
        let t16004 = lit::<Real>(2.0) * t82087;
        let t67723 = sin_phi * cos_theta_1;
        let t71297 = r_dot * t48776;
        let t36038 = t30557 + t96546;
        let t8549 = t53385 * lit::<Real>(2.0);
        let t33409 = sin_theta_2 * sin_theta_2;
        let t80353 = theta_1_dot * theta_1_dot;
        let t8578 = L * t80353;
        let t40348 = sin_theta_1 * t8578;
        let t28142 = lit::<Real>(2.0) * t38725;
        let t25437 = t81093 * t28142;
        let t85015 = t38725 * t93577;
        let t89325 = cos_theta_2 * cos_theta_2;
        let t18549 = lit::<Real>(2.0) - t89325;
        let t23645 = cos_theta_2 * t81093;
        let t75981 = t48531 + t23645;
        let t21573 = phi_dot * t83545;
        let t79962 = t6236 - t7295;
        let t25715 = t92753 + lit::<Real>(2.0) * t55236;
        let t62428 = t67068 + cos_theta_2 * t25715;
        let t91188 = cos_theta_2 * lit::<Real>(2.0);
        let t55298 = r * t87057;
        let t63626 = t7295 - t85644;
        let t96624 = sin_theta_2 * t63626;
        let t18156 = cos_theta_2 * t92753;
        let t25875 = cos_theta_2 * t68173;
        let t6980 = r * t20153;
        let t93988 = theta_2_dot * t71826;
        let t24478 = sin_theta_1 * t95840;
        let t67311 = sin_theta_2 * t58856 + t24478;
        let t4692 = cos_theta_2 * cos_theta_1;
        let t14971 = r * t46765;
        let t31413 = lit::<Real>(3.0) * t33409;
        let t51860 = lit::<Real>(1.0) - t33409;
        let t33321 = cos_theta_1 * cos_theta_1 * t51860;
        let t68336 = lit::<Real>(2.0) - t31413;
        let t78503 = t81093 * t4692;
        let t77192 = w_x * t92831;
        let t42149 = phi_dot * t32361;
        let t92506 = t30557 * t81093;
        let t46405 = t60554 - t83790;
        let t73517 = cos_theta_2 * t55236;
        let t54581 = lit::<Real>(3.0) * t55236;
        let t38630 = sin_theta_2 * phi_dot;
        let t47195 = t81093 * t91188;
        let t63065 = sin_theta_2 * cos_theta_1;
        let t94901 = theta_2_dot * theta_2_dot;
        let t50232 = phi_dot * lit::<Real>(3.0) + t30557 * lit::<Real>(4.0);
        let t90676 = t44840 * t80353;
        let t8968 = t80353 * p90407;
        let t62823 = lit::<Real>(2.0) * t15037;
        let t53835 = t1581 - w_x * (t710 - w_x * (lit::<Real>(1.0) - t62823));
        let t54956 = lit::<Real>(2.0) * t67068;
        let t75105 = sin_theta_1 * t91188;
        let t29065 = sin_theta_1 * sin_theta_1;
        let t28128 = t29065 - lit::<Real>(2.0);
        let t37493 = sin_theta_2 * theta_1_dot;
        let t92782 = r_dot * t4692;
        let t33081 = t38725 * t83545;
        let t93172 = r_dot * t93577;
        let t39022 = t9081 * t68173;
        let t87275 = t81410 - t33081;
        let t44954 = sin_theta_2 * t87275;
        let t6461 = sin_phi * r;
        let t8634 = w_x * (lit::<Real>(1.0) - t15037);
        let t84395 = t30557 + phi_dot * t49786;
        let t57520 = t92753 * t38725;
        let t7354 = phi_dot * t59015;
        let t60897 = theta_2_dot * t81093;
        let t32425 = t7354 + t60897;
        let t44310 = t92753 * t28461;
        let t90583 = r * t1036;
        let t2591 = phi_dot * t81093;
        let t72475 = t92506 + t2591;
        let t23510 = t30397 + t18124;
        let t41703 = theta_2_dot * t23510;
        let t46027 = theta_2_dot + t16988;
        let t44812 = r * t46027;
        let t73999 = t59118 + t44812;
        let t64382 = t38630 - t69513;
        let t97520 = sin_phi * t81093;
        let t87338 = r_dot * (t6387 + t97520);
        let t12997 = cos_phi * cos_phi;
        let t10852 = w_x * t55236 * t12997;
        let t69642 = t92753 + r * t85917;
        let t9940 = r_dot * t55236;
        let t95756 = w_x * (t6387 - t97520);
        let t8531 = phi_dot * t36532;
        let t36297 = t338 + cos_theta_2 * t85917;
        let t10176 = r * t64382;
        let t78767 = sin_theta_2 * t92753;
        let t3474 = t24478 + t58856 * t93577;
        let t14461 = t21573 + t79962;
        let t11143 = theta_2_dot * t83545;
        let t41380 = theta_1_dot * sin_theta_1;
        let t10892 = t85917 * t83545;
        let t66167 = r_dot - t6236;
        let t8061 = r_dot * t66167 + p59717 * t12997;
        let t30513 = t59118 + t90583;
        let t78238 = lit::<Real>(2.0) * t33409;
        let t52763 = t10892 - t81093;
        let t95079 = cos_theta_2 * t52763;
        let t74150 = sin_theta_2 * t76464;
        let t37416 = t64467 + t49712;
        let t59789 = cos_phi * t59407;
        let t33662 = t76464 + phi_dot * t30513;
        let t11720 = t30557 * t8061;
        let t29246 = t92506 + t83545 * t80353;
        let t73078 = L * t80414;
        let t47645 = theta_1_dot * (t78301 + t78503);
        let t73289 = t21573 - t81093;
        let t72537 = t44840 * c_d;
        let t31620 = cos_theta_1 * t73289;
        let t75650 = cos_theta_1 * t81093;
        let t69831 = t65607 + t75650;
        let t88600 = sin_theta_2 * t43606;
        let t42410 = t9940 - t95756;
        let t73612 = cos_theta_1 * t42410;
        let t42789 = t44840 * t42961;
        let t63034 = t31620 - t42789;
        let t64793 = sin_theta_2 * t30513;
        let t68631 = t43606 * t82087;
        let t81920 = cos_theta_1 * t82087;
        let t44965 = t71826 * t81920;
        let t88354 = t67068 + t18156;
        let t15698 = t38725 * t88354;
        let t3285 = t15698 + t85644 * t87057;
        let t98112 = phi_dot * (t10176 + t78767);
        let t72714 = t38725 * t23645;
        let t47994 = t71297 - w_x * (t83790 + sin_phi * t91188);
        let t48135 = t71297 - t54956;
        let t19627 = t55236 * (t71297 - t73517);
        let t3881 = t40814 - t71826;
        let t22969 = t29641 + sin_theta_1 * t3881;
        let t22614 = w_x
            * (sin_phi * (t77192 + t55236 * t91188 - t71297) + t6387 * t48776);
        let t18015 = t67068 + t22969;
        let t18500 = t86816 * t37493;
        let t90398 = r_dot * t18549;
        let t16695 = t85644 * t18549;
        let t30319 = w_x * (t25875 + cos_phi * (-t32435 - t77192));
        let t12670 = r_dot * (t67068 - t71297);
        let t4615 = t54956 + cos_theta_2 * t41972;
        let t28607 = t92753 * (t18156 + t54956);
        let t74120 = t78301 * t51860;
        let t28374 = sin_theta_2 * t55236;
        let t51785 = t30397 + t18124 + t28374;
        let t93308 = sin_theta_2 * t51785 - t21310;
        let t7127 = theta_2_dot * t2919;
        let t3946 = cos_theta_2 * w_x;
        let t37809 = lit::<Real>(1.0) + t29065;
        let t86081 = lit::<Real>(2.0) * t63643;
        let t62480 = sin_theta_2 * t73999;
        let t74726 = cos_theta_2 * (t44812 + lit::<Real>(3.0) * t59118);
        let t85141 = r_dot * t75105;
        let t91728 = sin_theta_2 * t1581;
        let t35225 = -c_d
            * (t36532
                * (L
                    * (L
                        * (cos_theta_2
                            * (cos_theta_1
                                * (theta_1_dot
                                    * (t86081
                                        + cos_theta_2
                                            * (t73999
                                                - L
                                                    * (t338
                                                        + cos_theta_2
                                                            * (t30557 + phi_dot * (t53385 + lit::<Real>(1.0))))))
                                    + cos_theta_1
                                        * (t74150 + phi_dot * (t95079 + t81410 * t93577)))
                                - phi_dot * (t23645 + sin_theta_2 * (t45777 + t59118))
                                - theta_2_dot * (t78767 + sin_theta_1 * t75981))
                            + t30557 * (-t50618 - t79962) - phi_dot * (t59635 - t84046))
                        + r
                            * (t7811 + theta_2_dot * (t13470 - w_x * (t66625 + t27959))
                                - phi_dot
                                    * (t51776 + w_x * (t93771 + cos_phi * t75105) - t85141))
                        + w_x * (t39022 + cos_phi * (t93172 - t16973)) - t91728)
                    + r * t42410) - t83545 * t82087);
        let t70687 = -t72537
            * (t36532
                * (L
                    * (t95840
                        * (t6980 + L * (t40814 + t55298 + sin_theta_1 * t62428 - t71826))
                        - cos_theta_1
                            * (t91728
                                + L
                                    * (phi_dot
                                        * (t10892
                                            + cos_theta_2
                                                * (t62480 - t49850
                                                    - cos_theta_2 * (cos_theta_1 * t63034 - t81093)) - t84046)
                                        + sin_theta_2 * t95840 * t69831 - t92506)
                                + w_x
                                    * (cos_phi * (cos_theta_2 * t73999 - t96624)
                                        + sin_phi * (t28374 - t30397))
                                + r * (phi_dot * (t28374 - t85141) - r_dot * t87057)))
                    + cos_theta_1 * r * t42410) - t83545 * t81920);
        let t31929 = lit::<Real>(3.0) - t8549;
        let t29686 = -p347
            * (t36532
                * (L
                    * (cos_theta_2
                        * (phi_dot
                            * (L
                                * (t92059 + r * t50232
                                    - cos_theta_1 * (t18500 + cos_theta_1 * (t11326 - t93308)))
                                + r
                                    * (t74726
                                        - sin_theta_2 * (r_dot * t31929 - t85644 * t31929)))
                            + w_x
                                * (sin_phi
                                    * (theta_2_dot * (t13582 + L * t85972)
                                        - sin_theta_2 * (t84046 - cos_theta_1 * (t75650 - t65607)))
                                    + sin_theta_1 * (t3946 + cos_phi * (t47195 + t44954)))
                            + t67068 * t87275 - sin_theta_1 * r_dot * (t13470 + t44954))
                        + sin_theta_1
                            * (t53700 + w_x * (sin_phi * t55236 - cos_phi * t63626))
                        + t81410 * t20153
                        - L
                            * (t64467 * (t61279 - t40814)
                                - theta_2_dot
                                    * (L * t84395
                                        - sin_theta_2 * (r_dot * t49786 - t85644 * t49786))))
                    - r * (t19627 - t22614)) + t86816 * t82087);
        let t8688 = cos_theta_1 * t8061;
        let t40164 = t72537
            * (t36532
                * (L
                    * (cos_theta_1
                        * (sin_theta_2 * (t29246 - phi_dot * (t73078 - t84046)) - t47645)
                        + t95840 * t52763) - t8688) - t81920);
        let t1090 = -p347
            * (t36532
                * (L
                    * (cos_theta_2 * (t15698 - t98112)
                        - sin_theta_1
                            * (sin_theta_2
                                * (t72714 + theta_2_dot * t18015 + phi_dot * t3881)
                                - t42149) - theta_2_dot * t73289)
                    + r_dot * (t73517 - t71297)
                    - w_x * (cos_phi * (t77192 + t73517 - t1302) - t25875))
                - t48776 * t82087);
        let t58525 = -cos_theta_2 * t36532 * p6375
            * (cos_theta_1
                * (t30319 + t12670
                    - phi_dot
                        * (L
                            * (sin_theta_1 * (t21573 + t16695 - t90398)
                                + sin_theta_2 * t73465) - t13582 * t81093))
                + t65607 * t18015);
        let mut dforces_dq = zeros::<Real, 4, 4>();
        dforces_dq[(0, 0)] = -((L
            * (L
                * (cos_theta_2
                    * (theta_2_dot
                        * (sin_phi
                            * (sin_theta_2 * (t53385 - lit::<Real>(2.0)) * t92753
                                + t38725 * t13582
                                - sin_theta_1
                                    * (cos_theta_2 * (t25988 - t6236) + t48531 - t20227))
                            + cos_phi * (t68169 - sin_theta_2 * t25988) + t93307)
                        - phi_dot
                            * (cos_theta_1
                                * (cos_theta_2
                                    * (cos_theta_1
                                        * (t18600 + lit::<Real>(3.0) * t6387
                                            - L * (sin_phi * t80414 - cos_phi * t14772))
                                        - theta_1_dot
                                            * (sin_phi * sin_theta_1 * t2919 - L * t92831))
                                    + sin_theta_2 * r
                                        * (theta_1_dot * cos_phi - t58856 * t44439)
                                    - L * (sin_phi * t42961 - t71250))
                                + sin_phi * (sin_theta_2 * (t45777 + t86886) + t13470)
                                - cos_phi
                                    * (sin_theta_1 * (t87057 * t5302 + t21338) + t71620)
                                - w_x * t48776)
                        - sin_phi * t38725 * (sin_theta_2 * t64597 - t74093))
                    + sin_phi
                        * (t30557 * (-t48346 - t50618) - phi_dot * (t48346 + t59635))
                    + t6387 * t85917)
                + r
                    * (sin_phi * (theta_2_dot * (t13470 - t55536) + t7811)
                        - phi_dot
                            * (sin_phi * (t51776 - lit::<Real>(2.0) * (t30397 - t18124))
                                - t93307 - cos_phi * (t13582 * t70216 - t96419)))
                + (t16973 - t96419) * t68173)
            + r * (t55236 * (t18600 + t6387) + w_x * r_dot * t15037)) * t36532
            + (r * cos_phi - L * t25198) * t82087) * p99525;
        dforces_dq[(0, 1)] = -c_d
            * (t82087 * (t92753 + t23028)
                - phi_dot
                    * (t36532
                        * (L
                            * (cos_theta_2
                                * (L
                                    * (phi_dot
                                        * (sin_theta_2 * t59015
                                            - cos_theta_2
                                                * (t92753 + r * t77508
                                                    - cos_theta_1 * (cos_theta_1 * (t11326 + t21310) + t36118))
                                            - L * t42832) + t76011
                                        - theta_2_dot * (t68169 + t74093 - sin_theta_2 * t32361))
                                    - r * (phi_dot * (t51221 + t89) + t90490) - t91683)
                                + t92753 * t88522 - phi_dot * (r * t63643 + L * t92753))
                            - r * t7737) - t72436 * t16004));
        dforces_dq[(0, 2)] = -(t36532
            * (L
                * (cos_theta_2
                    * (cos_theta_1
                        * (t95840
                            * (w_x * (t81093 * t67723 - cos_phi * t48776 * t78301)
                                + t78301 * t71297)
                            - phi_dot
                                * (cos_theta_2
                                    * (L
                                        * (phi_dot
                                            * (sin_theta_2 * (t28461 + t38725 * t5302)
                                                - cos_theta_2
                                                    * (t92753 + r * t36038
                                                        - cos_theta_1
                                                            * (cos_theta_1 * (t11326 + t92059) + t59407 * t78301))
                                                - L * (t64467 + theta_2_dot * (lit::<Real>(1.0) - t8549)))
                                            + t33409 * t40348
                                            - cos_theta_1
                                                * (theta_1_dot * (t30397 - w_x * (t4616 + sin_phi * t93577))
                                                    + t58856 * t71826)) - t91683
                                        - r
                                            * (t76464 + phi_dot * (t89 + r * (theta_2_dot + t62509))
                                                + t25437))
                                    + r
                                        * (theta_2_dot * (t81093 * t59407 - t67068)
                                            - phi_dot * (L * (phi_dot + t61834) - t71826))
                                    + theta_2_dot * p90407 * t85015
                                    - t92753 * (t44648 - t71826))
                            - theta_2_dot
                                * (r_dot * (t48531 + t13470 - t49850 * t18549)
                                    - w_x
                                        * (cos_phi
                                            * (cos_theta_2 * t64597 + sin_theta_2 * (t81410 + t59118)
                                                - t20227) - t48776 * t68173)))
                        - theta_1_dot
                            * (r_dot * (theta_2_dot * (L + r * t9081) - t71297)
                                - phi_dot
                                    * (L
                                        * (sin_theta_1 * (cos_theta_2 * t75981 + t21573 + t79962)
                                            + sin_theta_2 * t62428)
                                        - r
                                            * (r_dot * t91188 - w_x * (t66625 + cos_phi * t91188)
                                                - t55236 * t48776))
                                - w_x
                                    * (cos_phi
                                        * (t67068 + sin_theta_1 * (t55298 - t96624) + t18156)
                                        - t25875)))
                    + t58856
                        * (phi_dot * (L * (t90729 - t61279) + t6980)
                            + r_dot * (r_dot - t6236 - t50618)
                            + t85644 * (t85644 + t50618)))
                + r
                    * (w_x
                        * (sin_phi
                            * (cos_theta_1 * (cos_theta_2 * phi_dot * t25715 - t93988)
                                - t95840 * t28461) + t6387 * t67311)
                        - t55236 * (r_dot * t67311 - t4692 * t14971)))
            + t82087
                * (cos_theta_1 * (t67068 + cos_theta_2 * (t92753 + t96546 * t72436))
                    + t48776 * t65607)) * p347;
        dforces_dq[(0, 3)] = p347
            * (t36532
                * (L
                    * (cos_theta_2
                        * (phi_dot
                            * (cos_theta_1
                                * (L
                                    * (theta_1_dot
                                        * (t81410
                                            + sin_theta_1
                                                * (t55236 * (lit::<Real>(2.0) - t33409 * lit::<Real>(5.0))
                                                    + t92753 * (lit::<Real>(1.0) - t31413)
                                                    + lit::<Real>(2.0) * t23028) + t44840 * t96546
                                            - sin_theta_2 * lit::<Real>(3.0) * t75981)
                                        - cos_theta_1
                                            * (sin_theta_2
                                                * (phi_dot
                                                    * (L
                                                        * (t30557 + phi_dot * (lit::<Real>(1.0) - t33321)
                                                            - cos_theta_2 * lit::<Real>(3.0) * t338)
                                                        + cos_theta_2 * (t86886 + t51221) - t61279)
                                                    + theta_1_dot * (t78301 * t68336 + t78503)
                                                    - theta_2_dot * (t71297 - t77192)) + t42149 + t92506))
                                    + r
                                        * (t42961 * (t71297 + w_x * t46405 + t73517)
                                            - cos_theta_1
                                                * ((t54581 + t92753 * lit::<Real>(4.0)) * t38630
                                                    + theta_2_dot * t47195)) - t71302 * t63065)
                                + sin_theta_2
                                    * (r
                                        * (r * (t80353 + phi_dot * t77508 + t94901)
                                            + t92753 * t50232 + t85972 * t90676) + t8968 - t53835)
                                + r_dot
                                    * (t44648
                                        + t13582 * (t62509 + theta_2_dot * lit::<Real>(4.0)))
                                - w_x
                                    * (cos_phi
                                        * (t40814
                                            + sin_theta_1 * (cos_theta_2 * (t92059 + t54581) + t54956)
                                            + r * t87057 * lit::<Real>(4.0)) - t68173 * t75105))
                            + r_dot
                                * (theta_1_dot
                                    * (sin_theta_2
                                        * (L * (t28128 * t37493 - t30557 * t4692) + r * t58856)
                                        + t92782) + t30557 * (t68169 - t96419))
                            + t83545 * t80353 * (t68169 - t44840 * t338)
                            - w_x
                                * (theta_2_dot
                                    * (sin_theta_1
                                        * (cos_phi
                                            * (t11657 + cos_theta_2 * (t81410 + t59118 - t33081)
                                                - t93172) - t39022
                                            - sin_theta_2 * w_x * (t62823 - lit::<Real>(1.0)))
                                        + r * cos_phi * t338 - sin_phi * (t23645 + t44954))
                                    - theta_1_dot
                                        * (sin_theta_2
                                            * (theta_1_dot * (L * (t26909 - t51402 * t28128) + t6461)
                                                + t28461 * t67723) - t4692 * (t710 - t8634))))
                        + w_x
                            * (t38725 * (cos_phi * (t7295 - t50618) - t8634)
                                - theta_2_dot * sin_phi * (t81093 - t50618))
                        + t38725 * r_dot * (t50618 - r_dot)
                        - phi_dot
                            * (L
                                * (t49850 * t85917
                                    - sin_theta_2
                                        * (t25437 + theta_2_dot * (r * t84395 + t92753 * t49786)
                                            + t64467 * t20153)) + r * (t57520 + t32425) + t44310))
                    + r
                        * (phi_dot
                            * (r
                                * (sin_theta_2
                                    * (t90490 + t38725 * t81093 + phi_dot * (t86886 + t90583))
                                    + cos_theta_2 * t72475) + t92753 * (t13470 + t55536))
                            + t92753 * (t41703 + t38725 * t71826)))
                + t82087
                    * (sin_theta_2 * (t73999 - t53385 * t44840 * t96546)
                        + cos_theta_2 * (t81093 + t44840 * t28142) - t49850));
        dforces_dq[(1, 0)] = -p99525
            * (t36532
                * (L
                    * (cos_theta_2
                        * (cos_phi * (t32425 - t57520) + t68173 * t28142
                            - L
                                * (sin_theta_1
                                    * (theta_2_dot
                                        * (sin_phi * (t85015 + cos_theta_2 * t36038)
                                            + t1036 * t51402) + cos_phi * phi_dot * t64382
                                        + sin_phi * t9081 * t80353)
                                    + phi_dot
                                        * (sin_phi * (t85015 + cos_theta_2 * phi_dot)
                                            + theta_2_dot * t51402)
                                    - t95840 * (t71250 + sin_phi * theta_1_dot)))
                        - sin_phi
                            * (t30557 * (t96624 - t11657) - phi_dot * (t44648 - t96624))
                        - sin_theta_2 * t6387 * t85917) + t87338 - t10852)
                + sin_phi * t82087);
        dforces_dq[(1, 1)] = -c_d
            * (L
                * (cos_theta_2
                    * (t57520
                        + phi_dot
                            * (t28461 + t63456
                                - L * (sin_theta_2 * t42832 - t38725 * t9081))
                        + theta_2_dot * (t81093 + L * (t69513 - theta_2_dot * t48776)))
                    - sin_theta_2 * (phi_dot * t69642 + t92753 * t30557)) + t9940
                - t95756) * t8531;
        dforces_dq[(1, 2)] = -p347
            * (t36532
                * (cos_theta_2
                    * (L
                        * (cos_theta_1
                            * (phi_dot
                                * (t95840 * (t36118 + cos_theta_1 * t92753)
                                    - phi_dot
                                        * (sin_theta_1
                                            * (t48531 + L * (sin_theta_2 * t36297 - t38725) - t23645)
                                            + t10176 + t78767)
                                    - theta_2_dot
                                        * (t13470 + t55536 - t49850 * (lit::<Real>(1.0) + t33409)))
                                - theta_1_dot * (r_dot * t3474 - t85644 * t3474)
                                - t9081 * t81093 * t94901)
                            + t37493
                                * (t60897 - phi_dot * (sin_theta_1 * t14461 + t11143)))
                        + r_dot * (cos_theta_1 * t14971 - r_dot * t41380)
                        - w_x
                            * (cos_phi * (t20153 * t43606 - t63626 * t41380)
                                - t68173 * t43606))
                    + t58856
                        * (L * (t92506 - phi_dot * (t10892 - t84046))
                            - sin_theta_2 * t8061)) - t82087 * t67311);
        dforces_dq[(1, 3)] = p347
            * (t36532
                * (sin_theta_2
                    * (L
                        * (phi_dot
                            * (cos_theta_1
                                * (theta_1_dot
                                    * (cos_theta_2 * t30513
                                        - L
                                            * (phi_dot * (lit::<Real>(1.0) + t33321 - t78238)
                                                + t30557 * (lit::<Real>(1.0) - t78238) + t338 * t91188)
                                        - lit::<Real>(4.0) * t71826)
                                    + cos_theta_1 * (phi_dot * (t48531 + t95079) + t74150))
                                - sin_theta_2
                                    * (t90676 + r * (phi_dot * t37416 + sin_theta_1 * t94901)
                                        + t92753 * t37416)
                                - cos_theta_2 * (t2591 + t30557 * t84046))
                            - theta_1_dot
                                * (t58856 * (t1302 - w_x * (t60554 + t59789))
                                    - theta_1_dot
                                        * (cos_theta_2 * (t84046 - sin_theta_1 * (t28461 + t11143))
                                            + t49850 * t51860)) - sin_theta_1 * t94901 * t23510)
                        + r_dot * (t38725 * r_dot + t55236 * t1036)
                        - w_x * (cos_phi * (t38725 * t63626 + t33662) - t1036 * t68173))
                    + cos_theta_2 * (phi_dot * (t8061 + t53385 * t8968) + t11720)
                    + t49850 * (t92506 + t96546 * t81093)) + t82087 * t36297);
        dforces_dq[(2, 0)] = -w_x
            * (t36532
                * (L
                    * (t95840
                        * (t6387 + t68173
                            - L * (phi_dot * t25198 + theta_2_dot * t70215))
                        - cos_theta_1
                            * (sin_phi
                                * (sin_theta_2 * (t29246 - phi_dot * (t48346 + t73078))
                                    - t47645)
                                + cos_phi
                                    * (sin_theta_2 * t14971
                                        - cos_theta_2
                                            * (t60897 - phi_dot * (t11143 + sin_theta_1 * t73289)))))
                    + cos_theta_1 * (t87338 - t10852)) + t82087 * t67723) * t72537;
        dforces_dq[(2, 1)] = -t8531 * t72537
            * (L
                * (cos_theta_2
                    * (phi_dot
                        * (theta_1_dot * r - sin_theta_1 * (t31620 - t65607)
                            - t58856 * t83545) + theta_2_dot * t69831
                        + t92753 * theta_1_dot) - t20153 * t88600) + t73612);
        dforces_dq[(2, 2)] = -t72537
            * (L
                * (t36532
                    * (cos_theta_1
                        * (cos_theta_2
                            * (phi_dot
                                * (t73612
                                    + L
                                        * (theta_1_dot * (t67068 + t1302 + w_x * (t60554 - t59789))
                                            - phi_dot
                                                * (sin_theta_1 * (t78301 + cos_theta_2 * t63034)
                                                    + r * (t88600 - t95840) + t92753 * t63065)
                                            - t58856 * t23645))
                                - theta_1_dot
                                    * (r_dot * (t11143 + sin_theta_1 * t66167)
                                        - t85644 * (t11143 - sin_theta_1 * t85644)))
                            + t58856
                                * (L * t96546 * t81093
                                    - sin_theta_2 * (t8061 + t46765 * p90407)))
                        + t40348 * t89325 * t73289) + phi_dot * t48776 * t82087)
                - t82087 * t28461);
        dforces_dq[(2, 3)] = p347
            * (L
                * (cos_theta_2
                    * (t36532
                        * (cos_theta_1
                            * (sin_theta_2
                                * (phi_dot
                                    * (t44310 + r * (t60897 + phi_dot * t28461)
                                        - L
                                            * (phi_dot
                                                * (t23645 + t64793
                                                    - cos_theta_1
                                                        * (L * (cos_theta_2 * t88600 - theta_1_dot * t68336)
                                                            - t78503))
                                                + sin_theta_2
                                                    * (t76464 + theta_1_dot * lit::<Real>(3.0) * t69831)
                                                + t30557 * t23645))
                                    + theta_1_dot
                                        * (r_dot * (t42789 + cos_theta_1 * t66167)
                                            - t85644 * (t42789 - cos_theta_1 * t85644))
                                    + t81093 * t76464)
                                + cos_theta_2 * (t11720 + phi_dot * (t8968 + t8061))
                                + t49850 * phi_dot * t81093)
                            + t65607
                                * (t41703 + phi_dot * (t23645 + t64793)
                                    + sin_theta_2 * t90676)) + t16004 * (t57603 + t37493))
                    - t68631) + t44965);
        dforces_dq[(3, 0)] = -w_x * p347
            * (t36532
                * (L
                    * (sin_phi
                        * (cos_theta_2 * (t3285 - t98112)
                            - sin_theta_1
                                * (sin_theta_2
                                    * (phi_dot
                                        * (t68169 + t21338 + w_x * (t26909 + cos_phi * t93577))
                                        + t72714 - theta_2_dot * (t47994 - t67068))
                                    - phi_dot * (t25988 + t85644))
                            - theta_2_dot * (t21573 - r_dot))
                        + cos_phi
                            * (phi_dot
                                * (sin_theta_1
                                    * (t55236 + cos_theta_2 * (t86816 * phi_dot - t48135))
                                    + t81410 * (lit::<Real>(1.0) + t89325))
                                - t87057 * (t71297 - t67068)) + w_x * t14772 * t48776)
                    + t55236
                        * (w_x * (t48776 - sin_phi * t70215) + r_dot * t46405
                            + cos_theta_2 * t6387) + t68173 * (t77192 - t71297))
                - t70215 * t82087);
        dforces_dq[(3, 1)] = phi_dot * p347
            * (t36532
                * (t19627
                    - L
                        * (t33662
                            + cos_theta_2
                                * (sin_theta_1 * (phi_dot * (t54956 + t22969) - t93988)
                                    + theta_2_dot * t73465)) - t22614) - cos_theta_2 * t82087);
        dforces_dq[(3, 2)] = p347
            * (t44965
                + L
                    * (t36532
                        * (cos_theta_2
                            * (sin_theta_1
                                * (phi_dot
                                    * (r * (t43606 * t71826 + t81093 * t95840)
                                        + cos_theta_1 * t92753 * t71826
                                        - L
                                            * (phi_dot
                                                * (cos_theta_1 * (t92753 + t55236 + cos_theta_2 * t18015)
                                                    + t18500)
                                                - theta_1_dot
                                                    * (sin_theta_1 * (t90398 - t16695) - sin_theta_2 * t88354)))
                                    + theta_1_dot * (t30319 + t12670)
                                    + cos_theta_2 * t58856 * t8061)
                                + cos_theta_1
                                    * (t76464 * t71826
                                        - phi_dot * (r * (phi_dot * t4615 - t93988) + t28607)))
                            + t58856
                                * (L
                                    * (t93988
                                        - phi_dot * (t67068 + sin_theta_1 * (t40814 - t61279)))
                                    - sin_theta_1 * t8061)) - t68631));
        dforces_dq[(3, 3)] = p347
            * (L * t36532
                * (sin_theta_2
                    * (w_x
                        * (cos_phi
                            * (sin_theta_1
                                * (sin_theta_2
                                    * (t90490 + theta_1_dot * (t65607 + cos_theta_1 * t63626))
                                    + cos_theta_2 * t30557 * t63626) - t3285)
                            + sin_phi
                                * (theta_1_dot * (t92782 + t74120)
                                    - theta_2_dot * (t1302 - t67068)) + w_x * t87057)
                        + t87057 * t8968
                        - phi_dot
                            * (sin_theta_1
                                * (r_dot * (t13470 + t93577 * t87275)
                                    - phi_dot
                                        * (L
                                            * (sin_theta_1 * (phi_dot * (t2919 + t73752) - t93308)
                                                + sin_theta_2 * (t23645 - t20227) + t7127
                                                - t44840 * phi_dot) - r * (t47994 - t73517))
                                    - w_x
                                        * (cos_phi
                                            * (t47195
                                                + sin_theta_2 * (t59118 + t7127 - t83545 * t28142)) + t3946
                                            - sin_phi * t48135) - cos_theta_2 * t8968)
                                + L
                                    * (phi_dot * (t23028 + t92753 * t51860) + t85015 * t88354)
                                + t92753 * t71826
                                - r
                                    * (phi_dot
                                        * (t55298
                                            + sin_theta_2 * (L * (t38630 - t38725 * t91188) - t81093)
                                            - t40814) + theta_1_dot * (t78503 + t74120)
                                        + theta_2_dot * (t67068 + t92753 * t91188)))
                        - r_dot
                            * (theta_1_dot
                                * (L * (t48776 * t95840 - t58856) + cos_theta_1 * t71297)
                                + r_dot * t87057 * t29065))
                    + phi_dot
                        * (L
                            * (cos_theta_2
                                * (t57520 + t7354
                                    + theta_2_dot * (r_dot * t37809 - t85644 * t37809))
                                + t49850 * t1036) + r * t72475 + t92753 * t81093)
                    + t30557 * (w_x * (t97520 - cos_phi * t23028) + r_dot * t23028))
                + t82087 * t51785);
        let mut dforces_dqd = zeros::<Real, 4, 4>();
        dforces_dqd[(0, 0)] = c_d
            * (L
                * (t36532
                    * (L
                        * (cos_theta_2
                            * (cos_theta_2
                                * (t53835
                                    + cos_theta_1
                                        * (L
                                            * (cos_theta_1
                                                * (phi_dot
                                                    * (cos_theta_2 * (t81842 + t2919 * t46027) + t86081)
                                                    - t33409 * t8578) + t42961 * (t23645 + t62480))
                                            + cos_theta_1
                                                * (t71302 + t55236 * t20153 * lit::<Real>(6.0)))
                                    - r
                                        * (r * (t94901 + phi_dot * t85917 * lit::<Real>(4.0))
                                            + lit::<Real>(2.0) * t92753 * t36038))
                                + lit::<Real>(2.0)
                                    * (r
                                        * (t76011 + phi_dot * (r * t338 - t67068 - t85972 * t63643)
                                            + theta_2_dot * t88522)
                                        + L * (t38725 * t52763 - t85917 * t59118)
                                        + t92753 * t48776 * t81093))
                            - phi_dot * (L * (t44648 - t61279) + t2919 * t69642)
                            - w_x
                                * (t8634
                                    + lit::<Real>(2.0) * t30557 * (t6461 + cos_phi * t83545)
                                    - t710) - r_dot * (r_dot - t67068 * t59407)
                            - p90407 * t94901 * t29065)
                        + t2919
                            * (t92753 * (t96419 - t16973)
                                - r * (phi_dot * (t74726 - t71826) + t92753 * t87057)))
                    - t82087 * (L * (lit::<Real>(1.0) - t53385 * t89325) + r * t75105))
                - t64621 * (t82087 + t36532 * t7737));
        dforces_dqd[(0, 1)] = t35225;
        dforces_dqd[(0, 2)] = t70687;
        dforces_dqd[(0, 3)] = t29686;
        dforces_dqd[(1, 0)] = t35225;
        dforces_dqd[(1, 1)] = c_d
            * (t36532
                * (L
                    * (sin_theta_2
                        * (L
                            * (t38725 * t85917 * t91188
                                - sin_theta_2
                                    * (t46765
                                        + sin_theta_1
                                            * (theta_2_dot * t36038 + sin_theta_1 * t80353) - t80353))
                            + lit::<Real>(2.0) * t72475)
                        - theta_1_dot
                            * (t78301 * (lit::<Real>(1.0) - t29065)
                                + cos_theta_1 * t47195)) - t8061) - t82087);
        dforces_dqd[(1, 2)] = t40164;
        dforces_dqd[(1, 3)] = t1090;
        dforces_dqd[(2, 0)] = t70687;
        dforces_dqd[(2, 1)] = t40164;
        dforces_dqd[(2, 2)] = -t89325
            * (t82087
                + t36532
                    * (cos_theta_1
                        * (t8688
                            + L
                                * (t38630 * (cos_theta_1 * t14461 - t42789)
                                    + theta_1_dot * t47195)) + t89325 * t8968)) * p6375;
        dforces_dqd[(2, 3)] = t58525;
        dforces_dqd[(3, 0)] = t29686;
        dforces_dqd[(3, 1)] = t1090;
        dforces_dqd[(3, 2)] = t58525;
        dforces_dqd[(3, 3)] = p6375
            * (t36532
                * (sin_theta_1
                    * (sin_theta_2
                        * (r_dot * (t86816 * t96546 - t48135)
                            - w_x
                                * (cos_phi * (t71620 + sin_theta_1 * (L * t96546 - t96624))
                                    - t68173 * t91188))
                        - L * phi_dot
                            * (phi_dot * (t98912 + r * t91188)
                                + lit::<Real>(2.0) * t88354))
                    - cos_theta_2 * (t28607 + t55236 * t4615) - p90407 * t94901)
                - t82087);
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
        let p7581 = params.p7581;
        let p76869 = params.p76869;
        let p47578 = params.p47578;
        let p16725 = params.p16725;
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t53385 = cos_theta_1 * cos_theta_1;
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let t89325 = cos_theta_2 * cos_theta_2;
        let t91188 = cos_theta_2 * lit::<Real>(2.0);
        let t75105 = sin_theta_1 * t91188;
        let t64621 = r * r;
        let t14417 = cos_theta_1 * sin_theta_2;
        let t93331 = cos_theta_2 * p7581;
        let t44432 = sin_theta_1 * sin_theta_2;
        let t44840 = L * cos_theta_2;
        let t97677 = r + sin_theta_1 * t44840;
        let t67068 = L * theta_2_dot;
        let t47981 = cos_theta_1 * (t97677 * theta_1_dot + t14417 * t67068)
            + sin_theta_1 * r_dot;
        let t96546 = lit::<Real>(2.0) * phi_dot;
        let t89124 = cos_theta_1 * theta_2_dot;
        let t78301 = L * theta_1_dot;
        let t75924 = theta_2_dot + sin_theta_1 * t96546;
        let t81915 = r * sin_theta_2;
        let t42961 = lit::<Real>(2.0) * theta_1_dot;
        let t29473 = L * cos_theta_1;
        let t75637 = r_dot * t96546;
        let t72315 = r * m_t;
        let t46765 = phi_dot * phi_dot;
        let t80353 = theta_1_dot * theta_1_dot;
        let t53864 = t46765 + t80353 + theta_2_dot * theta_2_dot;
        let t7290 = sin_theta_1 * t53864;
        let t42864 = theta_2_dot * t96546;
        let t14971 = r * t46765;
        let t63140 = t97677 * phi_dot;
        let t43606 = cos_theta_1 * phi_dot;
        let t55236 = r * phi_dot;
        let t61587 = t44432 * t55236;
        let t24675 = t14417 * phi_dot;
        let t500 = sin_theta_2 * theta_2_dot;
        let t64467 = sin_theta_1 * phi_dot;
        let t79488 = t14417 * theta_1_dot;
        let t8549 = t53385 * lit::<Real>(2.0);
        let t70977 = sin_theta_1 * theta_2_dot;
        let t9709 = t96546 * t89124;
        let t10126 = r * sin_theta_1;
        let t29668 = cos_theta_1 * g;
        let t67594 = L * t91188;
        let t17249 = r * p47578 + sin_theta_1 * t93331;
        let t95840 = cos_theta_2 * theta_1_dot;
        let t89036 = cos_theta_2 * t43606 + sin_theta_2 * theta_1_dot;
        let t17769 = t91188 * p7581;
        let t97164 = t91188 * p76869;
        let t83420 = t89036 * t97164;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = (L * (L * (lit::<Real>(1.0) - t53385 * t89325) + r * t75105)
            + t64621) * m_p + t64621 * m_t + J_s;
        mass[(0, 1)] = -sin_theta_2 * p7581;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = -cos_theta_2 * t14417 * p76869;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = p7581 * (cos_theta_2 * r + L * sin_theta_1);
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p47578;
        mass[(1, 2)] = cos_theta_1 * t93331;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -p7581 * t44432;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = t89325 * p76869;
        mass[(3, 3)] = p76869;
        let mut coriolis_force = zeros::<Real, 4, 1>();
        coriolis_force[0] = m_p
            * (L
                * (cos_theta_2
                    * (t47981 * t96546
                        - (t91188 * t89124 - t44432 * theta_1_dot) * t78301)
                    - theta_2_dot * (t75924 * t81915 - t42961 * t29473)) + r * t75637)
            + t75637 * t72315;
        coriolis_force[1] = -(m_p
            * (L * (cos_theta_2 * (t7290 + t42864) + t14417 * theta_2_dot * t42961)
                + t14971) + t72315 * t46765);
        coriolis_force[2] = -t93331
            * ((t63140 + t91188 * t67068) * t43606 + sin_theta_2 * t67068 * t42961);
        coriolis_force[3] = p7581
            * (phi_dot
                * (t61587
                    - cos_theta_2
                        * (t29473 * (t24675 - t91188 * theta_1_dot)
                            - lit::<Real>(2.0) * r_dot))
                + sin_theta_2 * t44840 * t80353);
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = sin_theta_1 * t93331 * g;
        gravity[3] = p7581 * t14417 * g;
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
        let t75118 = cos_theta_1 * theta_1_dot * t96546
            + sin_theta_1 * lit::<Real>(2.0) * phi_ddot + theta_2_ddot;
        let t4 = r * phi_ddot + r_dot * phi_dot;
        let t49320 = cos_theta_1 * phi_ddot;
        let t54143 = cos_theta_2 * phi_ddot;
        let t69061 = sin_theta_2 * theta_1_ddot;
        let mut dtau_dq = zeros::<Real, 4, 4>();
        dtau_dq[(0, 1)] = m_p
            * (L * (cos_theta_2 * t75118 - t75924 * t500) + lit::<Real>(2.0) * t4)
            + lit::<Real>(2.0) * m_t * t4;
        dtau_dq[(0, 2)] = -p7581
            * (cos_theta_2
                * (lit::<Real>(2.0)
                    * (r * (theta_1_dot * t64467 - t49320) - r_dot * t43606)
                    - L
                        * (theta_1_dot
                            * (t79488
                                - t91188 * (phi_dot * (lit::<Real>(1.0) - t8549) - t70977))
                            - sin_theta_1
                                * (cos_theta_1 * lit::<Real>(2.0) * (t96546 * t500 - t54143)
                                    - t69061)))
                + lit::<Real>(2.0) * theta_2_dot
                    * (t14417 * t55236 + sin_theta_1 * t78301) - t29473 * theta_2_ddot);
        dtau_dq[(0, 3)] = -p7581
            * (L
                * (cos_theta_1
                    * (t9709
                        + t91188
                            * (sin_theta_2 * (t42961 * (t64467 - theta_2_dot) - t49320)
                                - cos_theta_2 * (t9709 - theta_1_ddot)) - theta_1_ddot)
                    + sin_theta_1 * t80353
                        * (lit::<Real>(1.0) - t89325 * lit::<Real>(2.0)))
                + r * (sin_theta_2 * t75118 + cos_theta_2 * theta_2_dot * t75924)
                + t44432 * t75637 + cos_theta_2 * r_ddot);
        dtau_dq[(1, 1)] = -p47578 * t46765;
        dtau_dq[(1, 2)] = -p7581
            * (cos_theta_1 * (cos_theta_2 * t53864 + sin_theta_2 * theta_2_ddot)
                - sin_theta_1 * (t42961 * t500 - cos_theta_2 * theta_1_ddot));
        dtau_dq[(1, 3)] = p7581
            * (sin_theta_2 * (t7290 + t42864 - cos_theta_1 * theta_1_ddot)
                - cos_theta_2
                    * (phi_ddot + t89124 * t42961 + sin_theta_1 * theta_2_ddot));
        dtau_dq[(2, 1)] = -cos_theta_1 * t93331 * t46765;
        dtau_dq[(2, 2)] = t93331
            * (phi_dot
                * (phi_dot * (t10126 - t44840 * (t8549 - lit::<Real>(1.0)))
                    + t75105 * t67068)
                + sin_theta_1 * (L * sin_theta_2 * phi_ddot - r_ddot) + t29668);
        dtau_dq[(2, 3)] = p7581
            * (L
                * (t49320
                    + t91188
                        * (cos_theta_1
                            * (sin_theta_2 * phi_dot
                                * (t64467 + lit::<Real>(2.0) * theta_2_dot) - t54143)
                            - t69061 - t91188 * theta_1_dot * theta_2_dot)
                    + theta_2_dot * t42961)
                + sin_theta_2 * (cos_theta_1 * (t14971 - r_ddot) - sin_theta_1 * g));
        dtau_dq[(3, 1)] = p7581 * (t54143 + t44432 * t46765);
        dtau_dq[(3, 2)] = p7581
            * (cos_theta_1
                * (sin_theta_2
                    * (phi_dot * phi_dot * (r + sin_theta_1 * t67594) - r_ddot)
                    + L * phi_ddot)
                - sin_theta_1 * (t89325 * t96546 * t78301 + sin_theta_2 * g));
        dtau_dq[(3, 3)] = p7581
            * (cos_theta_2
                * (t29668
                    + phi_dot
                        * (phi_dot * (t10126 - t53385 * t67594)
                            - t14417 * t78301 * lit::<Real>(4.0)) + t80353 * t67594
                    - sin_theta_1 * r_ddot)
                + phi_dot
                    * (L * t53385 * phi_dot - lit::<Real>(2.0) * sin_theta_2 * r_dot)
                - t81915 * phi_ddot - L * t80353);
        let mut dtau_dqd = zeros::<Real, 4, 4>();
        dtau_dqd[(0, 0)] = lit::<Real>(2.0)
            * (m_p * (L * (cos_theta_2 * t47981 - r * t44432 * theta_2_dot) + r * r_dot)
                + r_dot * t72315);
        dtau_dqd[(0, 1)] = t96546 * t17249;
        dtau_dqd[(0, 2)] = (L
            * (cos_theta_1 * (theta_2_dot * sin_theta_2 * sin_theta_2 + t89325 * t64467)
                + t44432 * t95840) + cos_theta_2 * r * t43606) * p16725;
        dtau_dqd[(0, 3)] = -sin_theta_2 * p16725
            * (r * (theta_2_dot + t64467) - t29473 * t89036);
        dtau_dqd[(1, 0)] = -lit::<Real>(2.0) * (phi_dot * t17249 + t93331 * theta_2_dot);
        dtau_dqd[(1, 2)] = -p16725 * (sin_theta_1 * t95840 + t14417 * theta_2_dot);
        dtau_dqd[(1, 3)] = -p16725 * (t79488 + cos_theta_2 * (phi_dot + t70977));
        dtau_dqd[(2, 0)] = -cos_theta_1 * (t63140 + cos_theta_2 * t67068) * t17769;
        dtau_dqd[(2, 2)] = -t500 * t97164;
        dtau_dqd[(2, 3)] = -t83420;
        dtau_dqd[(3, 0)] = p16725
            * (t61587 - cos_theta_2 * (t29473 * (t24675 - t95840) - r_dot));
        dtau_dqd[(3, 1)] = phi_dot * t17769;
        dtau_dqd[(3, 2)] = t83420;
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }

    fn visual_positions<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> DMatrix<Real> {
        let phi = q[0];
        let r = q[1];
        let theta_1 = q[2];
        let theta_2 = q[3];
        let L = params.L;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t86920 = cos_phi * r;
        let t6461 = sin_phi * r;
        let (sin_theta_2, cos_theta_2) = theta_2.simd_sin_cos();
        let (sin_theta_1, cos_theta_1) = theta_1.simd_sin_cos();
        let t96765 = sin_theta_1 * cos_theta_2;
        let mut points = DMatrix::<Real>::zeros(3, 5);
        points[(2, 0)] = -lit::<Real>(30.0);
        points[(0, 2)] = cos_phi * lit::<Real>(40.0);
        points[(1, 2)] = lit::<Real>(40.0) * sin_phi;
        points[(0, 3)] = t86920;
        points[(1, 3)] = t6461;
        points[(0, 4)] = t86920 - (sin_phi * sin_theta_2 - cos_phi * t96765) * L;
        points[(1, 4)] = t6461 + L * (sin_phi * t96765 + cos_phi * sin_theta_2);
        points[(2, 4)] = -cos_theta_2 * L * cos_theta_1;
        points
    }
}
