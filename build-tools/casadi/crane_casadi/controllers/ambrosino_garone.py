"""Ambrosino, Garone: Modelling and control of a knuckle boom crane (Int. J. Control, 2021).

Model: knuckle_boom_crane, q = [alpha, beta, gamma, d, theta1, theta2], with the inputs
u1..u4 of its [inputs], each a generalized force on one coordinate alone with unit gain:
u1 the slew torque on alpha, u2 the boom luff torque on beta, u3 the jib luff torque on gamma
(gamma absolute from the horizontal) and u4 the rope force on d (positive lengthening). These
are the paper's q and zeta of (4), in the same order, with the same signs and units (the
model's V is (3) plus a constant, so its G is the paper's (14)); no mapping is needed.

ambrosino_garone_energy: the PD law with gravity compensation (22)-(25), with the errors
e_i = q_i,d - q_i of (20):

    u1 = k_palpha e_alpha - k_dalpha alpha'
    u2 = k_pbeta  e_beta  - k_dbeta  beta'  + g l_B cos(beta)  (m + m_B/2 + m_J)
    u3 = k_pgamma e_gamma - k_dgamma gamma' + g l_J cos(gamma) (m + m_J/2)
    u4 = k_pd     e_d     - k_dd     d'     - m g

It has no swing-damping term: theta1, theta2 and their rates are not used; the swing is damped
only through the coupling of the payload with the actuated joints. The compensation terms are
G_beta and G_gamma of the model exactly, and -m g is G_d at theta1 = theta2 = 0 only
(G_d = -m g cos(theta1) cos(theta2)); the rest of G_d is what the swing term m g d (1 - cos
theta1 cos theta2) of the energy (16) accounts for. They are computed from ctx.params, the
parameters the law believes, so a payload mass mismatch (Scenario 3) enters here.

With exact parameters, the Lyapunov function (19)

    V = 1/2 q'^T M(q) q' + m g d (1 - cos theta1 cos theta2) + sum_i 1/2 k_pi e_i^2

has V' = -(k_dalpha alpha'^2 + k_dbeta beta'^2 + k_dgamma gamma'^2 + k_dd d'^2) (26);
`lyapunov` gives it (with the law's parameters) so that simulations can check it.

ambrosino_garone_lqr: the LQR of the comparison analysis (section 5, Figs. 23-25), designed on
the linearisation of the plant (its input map B(q), ctx.linearization) at the target (q = q_d,
q' = 0, the input holding q_d against gravity), with x = [q; q'] in the model's (= the paper's)
order and u = (u1, u2, u3, u4):

    Q = diag(q_alpha, q_beta, q_gamma, q_d, q_theta1, q_theta2,
             q_alpha_dot, q_beta_dot, q_gamma_dot, q_d_dot, q_theta1_dot, q_theta2_dot)
    R = diag(r_alpha, r_beta, r_gamma, r_d)
    K = R^-1 B^T P,  P the stabilising solution of A^T P + P A - P B R^-1 B^T P + Q = 0
    u = u_eq - K (x - x_d),  x_d = [q_d; 0]

The linearisation and u_eq use the parameters the law believes (the paper designs the LQR on
the nominal model; Fig. 25 repeats Scenario 3, the lighter payload, with it).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from crane_casadi import care

if TYPE_CHECKING:
    from crane_casadi.simulate import Context

INPUTS = ("u1", "u2", "u3", "u4")
# the coordinates INPUTS drive, in the same order
ACTUATED = ("alpha", "beta", "gamma", "d")
COORDINATES = ("alpha", "beta", "gamma", "d", "theta1", "theta2")

ENERGY_GAINS = ("k_palpha", "k_pbeta", "k_pgamma", "k_pd", "k_dalpha", "k_dbeta", "k_dgamma", "k_dd")

LQR_GAINS = (
    tuple(f"q_{c}" for c in COORDINATES) + tuple(f"q_{c}_dot" for c in COORDINATES) + tuple(f"r_{c}" for c in ACTUATED)
)


def _check_model(ctx: Context, law: str) -> None:
    # the inputs first: ctx.actuated refuses a plant with an input that is not a force on one coordinate
    if tuple(ctx.model.coordinates) != COORDINATES or tuple(ctx.inputs) != INPUTS or tuple(ctx.actuated) != ACTUATED:
        raise ValueError(
            f"{law}: written for knuckle_boom_crane (q = {', '.join(COORDINATES)}, inputs "
            f"{', '.join(INPUTS)} on {', '.join(ACTUATED)}), not the inputs {', '.join(ctx.inputs) or 'none'} "
            f"of {ctx.model.model_id}"
        )


def _errors(ctx: Context) -> dict[str, ca.SX]:
    return {c: ctx.target[c] - ctx.coordinate(c) for c in ACTUATED}


def energy(ctx: Context) -> list[ca.SX]:
    """(22)-(25): PD on each actuated joint plus the gravity compensation of (23)-(25)."""
    _check_model(ctx, "ambrosino_garone_energy")
    k, p, e = ctx.gains, ctx.params, _errors(ctx)
    g, m, m_B, m_J, l_B, l_J = (p[n] for n in ("g", "m", "m_B", "m_J", "l_B", "l_J"))
    beta, gamma = ctx.coordinate("beta"), ctx.coordinate("gamma")
    u1 = k["k_palpha"] * e["alpha"] - k["k_dalpha"] * ctx.velocity("alpha")
    u2 = k["k_pbeta"] * e["beta"] - k["k_dbeta"] * ctx.velocity("beta") + g * l_B * ca.cos(beta) * (m + m_B / 2 + m_J)
    u3 = k["k_pgamma"] * e["gamma"] - k["k_dgamma"] * ctx.velocity("gamma") + g * l_J * ca.cos(gamma) * (m + m_J / 2)
    u4 = k["k_pd"] * e["d"] - k["k_dd"] * ctx.velocity("d") - m * g
    return [u1, u2, u3, u4]


def lyapunov(ctx: Context) -> ca.SX:
    """V of (19) with the law's parameters: non-increasing along the loop when they are the plant's."""
    k, p, e = ctx.gains, ctx.params, _errors(ctx)
    d = ctx.coordinate("d")
    c1, c2 = ca.cos(ctx.coordinate("theta1")), ca.cos(ctx.coordinate("theta2"))
    kinetic = 0.5 * ca.mtimes([ctx.qd.T, ctx.M, ctx.qd])
    swing = p["m"] * p["g"] * d * (1 - c1 * c2)
    springs = sum(0.5 * k[f"k_p{c}"] * e[c] ** 2 for c in ACTUATED)
    return kinetic + swing + springs


def lqr_gain(ctx: Context) -> NDArray[np.float64]:
    """K of the LQR (4 x 12) from the linearisation at the target and Q, R of the scenario."""
    k = ctx.gains
    A, B = ctx.linearization(dict(ctx.target))
    Q = np.diag([k[f"q_{c}"] for c in COORDINATES] + [k[f"q_{c}_dot"] for c in COORDINATES])
    R = np.diag([k[f"r_{c}"] for c in ACTUATED])
    P = care.solve(A, B, Q, R)
    K = np.linalg.solve(R, B.T @ P)
    closed = np.linalg.eigvals(A - B @ K)
    if not np.all(closed.real < 0):
        raise ValueError(f"ambrosino_garone_lqr: A - B K is not Hurwitz (eigenvalues {closed})")
    return K


def lqr(ctx: Context) -> list[ca.DM | ca.SX]:
    """u = u_eq - K (x - x_d), the comparison law of section 5."""
    _check_model(ctx, "ambrosino_garone_lqr")
    K = lqr_gain(ctx)
    u_eq = np.asarray(ctx.equilibrium_input(dict(ctx.target)), dtype=float).ravel()
    x = ca.vertcat(ctx.q, ctx.qd)
    x_d = ca.DM([ctx.target[c] for c in COORDINATES] + [0.0] * len(COORDINATES))
    u = ca.DM(u_eq) - ca.mtimes(ca.DM(K), x - x_d)
    return [u[i] for i in range(len(INPUTS))]


LAWS = {
    "ambrosino_garone_energy": {"gains": ENERGY_GAINS, "law": energy},
    "ambrosino_garone_lqr": {"gains": LQR_GAINS, "law": lqr},
}
