"""Egeland: Crane-Load Dynamics and Control (working note, NTNU, 2018).

Models and how the note's symbols map onto them (the coordinates have the note's names, signs
and units, so the mapping is the identity):

- pendulum_moving_attachment, q = [x0, theta], actuated x0. r = [x0 - L sin(theta), 0,
  -L cos(theta)] is the note's 2.3 (sin(theta) = -(x - x0)/L, errata E1); the theta row of the
  model is (18).
- pendulum_varying_rope, q = [x0, L, theta], actuated x0 and L; the theta row is (57). The
  rope length L is a coordinate there, not a parameter.
- spherical_pendulum_moving_attachment, q = [x0, y0, z0, phi_x, phi_y], actuated x0, y0, z0;
  r = o - L R_x(phi_x) R_y(phi_y) e3 is (77), the phi rows are (109)-(112).

The note prescribes the ACCELERATION of the suspension point (x0'' in (20), (28), y0'' and x0''
in (116)-(117), (135)-(136)). In the models the suspension point is a body of mass m0 driven by
a force, so every acceleration law here is realised by collocated partial feedback
linearisation: with a the actuated and p the passive coordinates and h = C q' + G (all with
the parameters the law believes, ctx.M, ctx.C, ctx.G),

    qdd_p = M_pp^-1 (-h_p - M_pa a_d),      u = M_aa a_d + M_ap qdd_p + h_a,

which makes q_a'' = a_d exactly when the believed parameters are the plant's. Actuated
coordinates that the note's law does not move get a_d = 0: the rope length L of
pendulum_varying_rope (the note's sections 2.4-2.5 assume a constant L) and z0 of the spherical
model (3.3 and 3.5: "the attachment point is moving in the horizontal plane so that z0'' = 0").

omega0 = sqrt(g/L) (3) from the believed g and L; on pendulum_varying_rope L is the measured
coordinate.

Laws:
- egeland_damping (2.4, (20)): x0'' = -2 L zeta omega0 theta'.
- egeland_velocity_damping (2.4 remark after (23) with the velocity loop (39) of 2.6):
  velocity command v0d = -2 L zeta omega0 theta, suspension point x0'' = (v0d - x0')/T_v.
- egeland_outer_loop (2.5, (29) and (38)): x0'' = -2 L zeta omega0 theta' + k_p (x_d - x0)
  - k_d x0', x_d the target of x0 (x_d' = 0).
- egeland_spherical_damping (3.3, (116)-(117)): y0'' = 2 zeta omega0 L phi_x',
  x0'' = -2 zeta omega0 L phi_y' - y0'' sin(phi_x) sin(phi_y) / cos(phi_y), z0'' = 0.
- egeland_spherical_pd (3.5, (135)-(136)): y0'' = L (k_d phi_x' + k_p phi_x),
  x0'' = -L (k_d phi_y' + k_p phi_y) - y0'' sin(phi_x) sin(phi_y) / cos(phi_y), z0'' = 0.
- egeland_pd (4, (142)-(144)): the force u = -k_p x1 - k_d x2 on a mass, x1 the position error
  (errata E16), on every actuated coordinate: u_i = G_i - k_p (q_i - q_i,d) - k_d q_i'. The
  note's mass carries no weight; G_i (the believed gravity force on the coordinate, zero for
  horizontal ones) is added so that the closed loop of a vertical coordinate is (144) too.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING

import casadi as ca

if TYPE_CHECKING:
    from crane_casadi.simulate import Context


def _rope_length(ctx: Context) -> ca.SX | float:
    """L as the law knows it: the measured coordinate if the model hoists, else the parameter."""
    if "L" in ctx.model.coordinates:
        return ctx.coordinate("L")
    return ctx.params["L"]


def _omega0(ctx: Context) -> ca.SX:
    return ca.sqrt(ctx.params["g"] / _rope_length(ctx))


def _require(ctx: Context, names: Iterable[str]) -> None:
    missing = [name for name in names if name not in ctx.model.coordinates]
    if missing:
        raise ValueError(f"{ctx.model.model_id}: the law needs the coordinates {', '.join(missing)}")


def _realise(ctx: Context, accelerations: dict[str, ca.SX]) -> list[ca.SX]:
    """The actuated forces that give the actuated coordinates the accelerations asked for.

    `accelerations` maps actuated coordinate -> SX; the ones left out get 0."""
    unknown = set(accelerations) - set(ctx.actuated)
    if unknown:
        raise ValueError(f"{ctx.model.model_id}: {', '.join(sorted(unknown))} not actuated")
    names = ctx.model.coordinates
    a = [names.index(name) for name in ctx.actuated]
    p = [i for i in range(len(names)) if i not in a]
    a_d = ca.vertcat(*(accelerations.get(name, ca.SX(0)) for name in ctx.actuated))
    h = ca.mtimes(ctx.C, ctx.qd) + ctx.G
    M = ctx.M
    if p:
        qdd_p = ca.solve(M[p, p], -h[p] - ca.mtimes(M[p, a], a_d))
        u = ca.mtimes(M[a, a], a_d) + ca.mtimes(M[a, p], qdd_p) + h[a]
    else:
        u = ca.mtimes(M[a, a], a_d) + h[a]
    return [u[i] for i in range(len(a))]


def damping(ctx: Context) -> list[ca.SX]:
    """(20): x0'' = -2 L zeta omega0 theta', which gives the closed loop (21)."""
    _require(ctx, ("x0", "theta"))
    zeta = ctx.gains["zeta"]
    L = _rope_length(ctx)
    return _realise(ctx, {"x0": -2 * L * zeta * _omega0(ctx) * ctx.velocity("theta")})


def velocity_damping(ctx: Context) -> list[ca.SX]:
    """The velocity form of (20) (remark after (23)) through the velocity loop (39).

    v0d = -2 L zeta omega0 theta is (20) integrated once, with the integration constant that
    brings the suspension point to rest; (39) is the industrial velocity loop of 2.6, here part
    of the law because the model's input is a force."""
    _require(ctx, ("x0", "theta"))
    zeta, T_v = ctx.gains["zeta"], ctx.gains["T_v"]
    L = _rope_length(ctx)
    v0d = -2 * L * zeta * _omega0(ctx) * ctx.coordinate("theta")
    return _realise(ctx, {"x0": (v0d - ctx.velocity("x0")) / T_v})


def outer_loop(ctx: Context) -> list[ca.SX]:
    """(28)-(29) with u_s of (38): x0'' = u_p + u_s, u_p = -2 L zeta omega0 theta'."""
    _require(ctx, ("x0", "theta"))
    zeta, k_p, k_d = (ctx.gains[name] for name in ("zeta", "k_p", "k_d"))
    L = _rope_length(ctx)
    u_p = -2 * L * zeta * _omega0(ctx) * ctx.velocity("theta")
    # x_d is a set point, so x_d' = 0 in (38)
    u_s = k_p * (ctx.target["x0"] - ctx.coordinate("x0")) - k_d * ctx.velocity("x0")
    return _realise(ctx, {"x0": u_p + u_s})


def _spherical(ctx: Context, y0_dd: ca.SX, phi_y_term: ca.SX) -> list[ca.SX]:
    """(117) / (136): x0'' cancels the y0'' sin(phi_x) sin(phi_y) term of (115)."""
    phi_x, phi_y = ctx.coordinate("phi_x"), ctx.coordinate("phi_y")
    x0_dd = phi_y_term - y0_dd * ca.sin(phi_x) * ca.sin(phi_y) / ca.cos(phi_y)
    return _realise(ctx, {"x0": x0_dd, "y0": y0_dd})


def spherical_damping(ctx: Context) -> list[ca.SX]:
    """(116)-(117), z0'' = 0; closed loop (118)-(119)."""
    _require(ctx, ("x0", "y0", "phi_x", "phi_y"))
    zeta = ctx.gains["zeta"]
    L, w0 = _rope_length(ctx), _omega0(ctx)
    y0_dd = 2 * zeta * w0 * L * ctx.velocity("phi_x")
    return _spherical(ctx, y0_dd, -2 * zeta * w0 * L * ctx.velocity("phi_y"))


def spherical_pd(ctx: Context) -> list[ca.SX]:
    """(135)-(136), z0'' = 0; linear closed loop (139)-(140) (the printed (137)-(138) have
    slips, errata E14, E15)."""
    _require(ctx, ("x0", "y0", "phi_x", "phi_y"))
    k_p, k_d = ctx.gains["k_p"], ctx.gains["k_d"]
    L = _rope_length(ctx)
    phi_x, phi_y = ctx.coordinate("phi_x"), ctx.coordinate("phi_y")
    y0_dd = L * (k_d * ctx.velocity("phi_x") + k_p * phi_x)
    return _spherical(ctx, y0_dd, -L * (k_d * ctx.velocity("phi_y") + k_p * phi_y))


def pd(ctx: Context) -> list[ca.SX]:
    """(142)-(144): u = -k_p x1 - k_d x2 with x1 = q - q_d and x2 = q', plus the weight G."""
    k_p, k_d = ctx.gains["k_p"], ctx.gains["k_d"]
    names = ctx.model.coordinates
    u = []
    for name in ctx.actuated:
        x1 = ctx.coordinate(name) - ctx.target[name]
        u.append(ctx.G[names.index(name)] - k_p * x1 - k_d * ctx.velocity(name))
    return u


LAWS = {
    "egeland_damping": {"gains": ("zeta",), "law": damping},
    "egeland_velocity_damping": {"gains": ("zeta", "T_v"), "law": velocity_damping},
    "egeland_outer_loop": {"gains": ("zeta", "k_p", "k_d"), "law": outer_loop},
    "egeland_spherical_damping": {"gains": ("zeta",), "law": spherical_damping},
    "egeland_spherical_pd": {"gains": ("k_p", "k_d"), "law": spherical_pd},
    "egeland_pd": {"gains": ("k_p", "k_d"), "law": pd},
}
