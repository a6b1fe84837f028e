"""Cibicik, Myhre, Egeland: Modeling and Control of a Bifilar Crane Payload, Section III.

Model: bifilar_crane_payload, q = [phi, psi, theta, x, y, z, alpha]; theta is the paper's skew
angle vartheta. The order, signs and units are the paper's q = [q_u; q_a] of (41)-(42), so the
law needs no mapping; the model's inputs tau_1..tau_4 are the generalized forces on x, y, z (N)
and alpha (N m), each alone with unit gain, and the law gives them in that order (ctx.actuated).

One law, the energy (passivity) based PD controller with gravity compensation, eq. (59):

    tau_a = -k_D qd_a - k_P q_a + G_a,        G_a = [0, 0, g (m1 + m2), 0]^T   (45)

with q_a = [x, y, z, alpha] (42) and tau = [0, 0, 0, tau_a^T]^T (40, read with 7 entries).
It comes from the Lyapunov function (46)/(48)

    V = T + 1/2 k_P q_a^T q_a + m1 g (e3 p_m^1 + h0),

whose derivative along the closed loop (37), (59) is (58): Vdot = -k_D qd_a^T qd_a.

The paper stabilises the origin only. The set point of the scenario is read as a shift of
the actuated coordinates, q_a -> q_a - q_a*: T does not depend on x, y, z, alpha and V depends
on them only through g (m1 + m2) z, so the shifted law is the paper's law in shifted
coordinates. The unactuated equilibrium is fixed at phi = psi = theta = 0 by gravity, so a
target on phi, psi or theta cannot be honoured by this law and is refused.

G_a is the printed (45), built from the parameters the law believes: it is the gravity force on
the cart and payload together, which the z actuator carries at rest.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import casadi as ca

if TYPE_CHECKING:
    from crane_casadi.simulate import Context

UNACTUATED = ("phi", "psi", "theta")


def _g_a(ctx: Context, name: str) -> float:
    # (45): only the vertical actuator carries the weight; the other entries are 0.
    if name == "z":
        p = ctx.params
        return p["g"] * (p["m1"] + p["m2"])
    return 0.0


def energy_pd(ctx: Context) -> list[ca.SX]:
    """Eq. (59): tau_a = -k_D qd_a - k_P (q_a - q_a*) + G_a, one scalar k_P and k_D for all four."""
    for name in UNACTUATED:
        if ctx.target.get(name, 0.0) != 0.0:
            raise ValueError(
                f"cibicik_energy: target {name} = {ctx.target[name]} is not reachable; "
                "the law regulates the payload to its hanging equilibrium phi = psi = theta = 0"
            )
    k_P, k_D = ctx.gains["k_P"], ctx.gains["k_D"]
    u = []
    for name in ctx.actuated:
        e = ctx.coordinate(name) - ctx.target.get(name, 0.0)
        u.append(-k_D * ctx.velocity(name) - k_P * e + _g_a(ctx, name))
    return u


def lyapunov(ctx: Context) -> ca.SX:
    """V of (46)/(48) in model coordinates (shifted by the target as the law is).

    e3 p_m^1 is the payload CoG height below the cart, so with the model's potential
    V_model = m1 g (z + e3 p_m^1) + m2 g z the payload term (47) is
    V_u = V_model - g (m1 + m2) z + m1 g h0."""
    p = ctx.params
    z = ctx.coordinate("z")
    V_u = ctx.V - p["g"] * (p["m1"] + p["m2"]) * z + p["m1"] * p["g"] * p["h0"]
    e = ca.vertcat(*[ctx.coordinate(n) - ctx.target.get(n, 0.0) for n in ctx.actuated])
    return ctx.T + 0.5 * ctx.gains["k_P"] * ca.dot(e, e) + V_u


LAWS = {
    "cibicik_energy": {"gains": ("k_P", "k_D"), "law": energy_pd},
}
