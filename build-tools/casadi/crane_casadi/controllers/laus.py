"""Laus, Moreno, de Pieri, Castelan: Passivity based control of a 3D overhead crane.

Model: overhead_crane_3d, q = [x, y, alpha, beta], actuated x (trolley force F_x) and y (bridge
force F_y). The paper's coordinates, signs and units are the model's, so no mapping is needed.

The law is Section 3. With r = [x, y], e = r_d - r (32) and the total energy
E = T + U (27), U = R g m_p (1 - cos(alpha) cos(beta)) (7) (the model's V), the Lyapunov
candidate (34) is

    V = k_E/2 E^2 + k_v/2 |r'|^2 + k_p/2 |e|^2.

Passivity gives E' = r'^T F (28), (36), and the forward dynamics (19) give
r'' = A F - b with

    A = [M^-1]_{rr}                  (2x2, the x, y rows and columns of M^-1)
    b = [M^-1 (C q' + G)]_r          (the x, y entries)

so V' = r'^T (k_E E F + k_v r'' - k_p e) (41). Asking V' = -k_d |r'|^2 (43) and solving for F
gives (44)-(45):

    F = Omega^-1 (k_p e - k_d r' + k_v b),     Omega = k_E E I_2 + k_v A.

In the paper's notation A = P / det M and, from (19), b = -W / det M; (37) however prints
r'' = (P F + W) / det M with a W of (38) that is minus the one (19) gives (errata L9): its
w1, w2 (read as in errata L10-L13) equal +adj(M)(C q' + G) in rows 1-2. The paper's (44) with
that printed W is therefore

    F = Omega^-1 (k_p e - k_d r' - k_v b),

which does not make V' = -k_d |r'|^2. `laus_passivity` is the law the derivation (39)-(43)
gives; `laus_passivity_printed` is (44) with W exactly as printed in (38), kept so that the
two readings can be told apart in simulation.

The law needs M, C and G of the model (A and b contain M^-1): the paper's "General Inverse
(LU)" block inverts the 2x2 Omega, and its Omega and Fcc blocks compute (45) and the bracket
of (44), both from M^-1 (footnote 8: the simulator inverts (16)). Omega is positive definite
for every state (E >= 0 and A is a principal block of the positive definite M^-1), so the
inverse always exists.

The gains are scalars in Section 4 (Table 1: k_d = 600, k_p = 120, k_E = 0.05, k_v = 50).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import casadi as ca

if TYPE_CHECKING:
    from crane_casadi.simulate import Context


def _parts(ctx: Context) -> tuple[ca.SX, ca.SX, ca.SX, ca.SX, ca.SX]:
    """(r, r', e, E, A, b) of the law, in the model's coordinates."""
    names = ctx.actuated
    index = [ctx.model.coordinates.index(name) for name in names]
    n = ctx.q.numel()
    r_dot = ca.vertcat(*(ctx.velocity(name) for name in names))
    e = ca.vertcat(*(ctx.target[name] - ctx.coordinate(name) for name in names))
    E = ctx.T + ctx.V
    # One solve gives the needed columns of M^-1 and M^-1 (C q' + G) without forming the
    # symbolic 4x4 inverse.
    unit = ca.SX.zeros(n, len(index))
    for column, i in enumerate(index):
        unit[i, column] = 1
    solved = ca.solve(ctx.M, ca.horzcat(unit, ca.mtimes(ctx.C, ctx.qd) + ctx.G))
    A = solved[index, : len(index)]
    b = solved[index, len(index)]
    return r_dot, e, E, A, b


def _law(ctx: Context, sign_of_b: float) -> list[ca.SX]:
    k_E, k_v, k_p, k_d = (ctx.gains[name] for name in ("k_E", "k_v", "k_p", "k_d"))
    r_dot, e, E, A, b = _parts(ctx)
    m = r_dot.numel()
    Omega = k_E * E * ca.SX.eye(m) + k_v * A
    F = ca.solve(Omega, k_p * e - k_d * r_dot + sign_of_b * k_v * b)
    return [F[i] for i in range(m)]


def passivity(ctx: Context) -> list[ca.SX]:
    """(44)-(45) as the derivation (39)-(43) requires: V' = -k_d |r'|^2."""
    return _law(ctx, +1.0)


def passivity_printed(ctx: Context) -> list[ca.SX]:
    """(44)-(45) with W as printed in (38): the term k_v W / det M has the opposite sign."""
    return _law(ctx, -1.0)


def lyapunov(ctx: Context) -> ca.SX:
    """V of (34) with scalar gains: the function the derived law makes non-increasing."""
    k_E, k_v, k_p = (ctx.gains[name] for name in ("k_E", "k_v", "k_p"))
    r_dot, e, E, _, _ = _parts(ctx)
    return k_E / 2 * E**2 + k_v / 2 * ca.dot(r_dot, r_dot) + k_p / 2 * ca.dot(e, e)


GAINS = ("k_E", "k_v", "k_p", "k_d")

LAWS = {
    "laus_passivity": {"gains": GAINS, "law": passivity},
    "laus_passivity_printed": {"gains": GAINS, "law": passivity_printed},
}
