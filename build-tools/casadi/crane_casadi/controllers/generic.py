"""Laws for any model with inputs, built from the model's own equations alone: the Python second
opinion on the Rust side's `lqr`, `pd` and `nmpc` (crane-sim/src/laws/generic.rs).

Every law works on the model's inputs u (in model order; a scenario's extra `actuated`
coordinates are refused), with the parameters the law believes (ctx.params: the plant's,
overridden by controller.believed); controller.saturation is applied after the law. q* is the
scenario's [target] (0 for a coordinate it leaves out), tau(q, q', u) the model's generalized
force (inputs, applied forces such as the wind drag, dissipation), and at rest (q' = 0)

    B(q) u = G(q) - tau(q, 0, 0)

is the balance the inputs must strike; its least-squares solution at q is ctx.equilibrium_input.

lqr: gains q_<c> for every coordinate c in model order, then q_<c>_dot for every coordinate,
then r_<input> for every input; Q = diag(q_..., q_..._dot), R = diag(r_...) (Q >= 0, R > 0).
The equilibrium (q_eq, u_eq): if the least-squares inputs at q* leave at most 1e-9 (1 + max |G -
tau(q*, 0, 0)|) on every coordinate, q* with those inputs; otherwise the coordinates no input
drives (the zero rows of B(q*)) move, with the inputs, to the rest where tau(q, 0, u) - G(q) = 0
(the same as q''(q, 0, u) = 0), found from (q*, u*) by CasADi's Newton rootfinder (Gauss-Newton
steps when the unknowns outnumber or fall short of the equations) to full precision.
That is the payload's rest deflected by the tower crane's steady wind. Then (A, B) of x' = f(x,
u), x = [q; q'], at (q_eq, 0, u_eq), P the stabilising solution of A'P + PA - PBR^-1B'P + Q = 0
(crane_casadi.care: SciPy's solution refined by Newton-Kleinman steps), K = R^-1 B'P, and

    u = u_eq - K (x - x_eq),   x_eq = [q_eq; 0].

pd: every input must drive one coordinate alone with unit gain (its column of B the constant
e_c; ctx.actuated gives those coordinates, in input order). Gains k_p_<c> for each such
coordinate in input order, then k_d_<c> for each:

    u_j = u_hold,j(q) + k_p_c (q*_c - q_c) - k_d_c q'_c,   u_hold,j(q) = G_c(q) - tau_c(q, 0, 0),

u_hold the least-squares holding input at (q, q' = 0), which for unit columns is that row of
the balance: gravity and the model's own forces at rest (the wind drag) compensated.

nmpc: no gains; the problem is [controller.nmpc], the sections horizon, terminal, cost, bounds
and solver of an ocp file (docs/optimal-control.md) plus `iterations`, read by optimize.py's
readers with the scenario's model, the believed parameters and the scenario's target (u* the
holding inputs there). controller.sample_time must be the plan's interval, horizon.duration /
horizon.intervals. At every sample the law solves that problem from the measured state (q
measured, q') with IPOPT to its tolerance (1e-10) and applies u_0 of the solution, held until the
next sample; the first sample starts from optimize.py's guess built from that state, each later
one from the previous solution shifted one interval (optimize.RecedingHorizon). The program
is optimize.py's own transcription, built once per scenario with x(0) a parameter. A sample
IPOPT does not solve ends the run with its status. `iterations = "real-time"` is refused: it is
the Rust solver's single SQP step per sample, with no independent counterpart here. The Rust
solver's settings ([solver] max_iterations, tolerance, hessian) are checked, not used: the Rust
SQP stops at its own KKT tolerance or iteration limit, IPOPT here at 1e-10, so the two runs
differ by what the Rust solver leaves unconverged, amplified by the closed loop.

Independent of the Rust side: the model's terms (CasADi's derivation, crosscheck.py), the
balance and its Jacobians (CasADi), the root finder (CasADi's Newton), the Riccati solution
(care.py on SciPy), the linearisation (CasADi), the program's derivatives (CasADi's AD of one
interval, optimize.derivative_functions) and the optimiser (IPOPT with MUMPS).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from crane_casadi import care, optimize

if TYPE_CHECKING:
    from crane_casadi.simulate import Context, KeyPath, Reader

Vector = NDArray[np.float64]

# The target is held when the least-squares inputs leave at most this times 1 + max |G - tau(q*, 0, 0)|.
HOLD_TOLERANCE = optimize.HOLD_TOLERANCE
# The rest found must balance to this times 1 + max |G - tau(q*, 0, 0)|, everywhere.
REST_TOLERANCE = 1e-12
GAUSS_NEWTON_STEPS = 50
NEWTON_OPTIONS: dict[str, Any] = {"abstol": 1e-16, "abstolStep": 1e-16, "max_iter": 50, "error_on_fail": False}


def model_inputs(ctx: Context) -> list[str]:
    """The model's inputs; a ValueError for a model without any or a plant with extra actuators."""
    model = ctx.model
    if not model.inputs:
        raise ValueError(f"the law controls a model through its inputs, and {model.model_id} has none")
    extra = ctx.inputs[len(model.inputs) :]
    if extra:
        raise ValueError(
            f"the law drives the model's inputs ({', '.join(model.inputs)}), not also actuators on "
            f"{', '.join(extra)} (the scenario's `actuated`)"
        )
    return list(model.inputs)


# -- lqr ----------------------------------------------------------------------------


def lqr_gains(ctx: Context) -> tuple[str, ...]:
    """q_<coordinate>, ..., q_<coordinate>_dot, ..., r_<input>, ... (the diagonals of Q and R, per model)"""
    inputs = model_inputs(ctx)
    coordinates = ctx.model.coordinates
    weights = [f"q_{c}" for c in coordinates] + [f"q_{c}_dot" for c in coordinates] + [f"r_{i}" for i in inputs]
    return tuple(weights)


def balance(ctx: Context) -> ca.Function:
    """(q, u) -> (tau(q, 0, u) - G(q), B(q), G(q) - tau(q, 0, 0)): the generalized force left at
    rest, the input map and the force the inputs must hold."""
    u = ca.SX.sym("u", len(ctx.inputs))
    rest = ca.DM.zeros(ctx.qd.shape[0])
    left = ca.substitute(ctx.forces(u) - ctx.G, ctx.qd, rest)
    needed = ca.substitute(ctx.G - ctx.forces(ca.DM.zeros(len(ctx.inputs))), ctx.qd, rest)
    B = ca.substitute(ctx.B, ctx.qd, rest)
    return ca.Function("balance", [ctx.q, u], [left, B, needed])


def equilibrium(ctx: Context) -> tuple[Vector, Vector]:
    """(q_eq, u_eq): the target with its holding inputs when they hold it, else the rest nearby
    where the coordinates no input drives settle (see the module docstring)."""
    coordinates = ctx.model.coordinates
    n, m = len(coordinates), len(ctx.inputs)
    start = np.array([float(ctx.target.get(c, 0.0)) for c in coordinates])
    u_star = np.asarray(ctx.equilibrium_input(dict(zip(coordinates, start))), dtype=float)
    f = balance(ctx)
    left, B, needed = (np.array(v.full()) for v in f.call([start, u_star]))
    left, needed = left.ravel(), needed.ravel()
    scale = 1.0 + float(np.max(np.abs(needed), initial=0.0))
    unheld = [i for i in range(n) if not abs(left[i]) <= HOLD_TOLERANCE * scale]
    if not unheld:
        return start, u_star
    free = [i for i in range(n) if np.all(B.reshape(n, m)[i, :] == 0.0)]
    forces = ", ".join(f"{coordinates[i]} ({left[i]:.3e})" for i in unheld)
    if not free:
        raise ValueError(
            f"the target is not an equilibrium: the least-squares inputs leave a force on {forces}, and every "
            "coordinate is driven by an input, so none can settle elsewhere"
        )
    # unknowns z = (q_free, u); q is the target elsewhere
    z = ca.SX.sym("z", len(free) + m)
    q = ca.SX(ca.DM(start))
    for k, i in enumerate(free):
        q[i] = z[k]
    residual = f(q, z[len(free) :])[0]
    z0 = np.concatenate([start[free], u_star])
    z_eq: Vector
    if len(free) + m == n:
        solver = ca.rootfinder("rest", "newton", ca.Function("g", [z], [residual]), NEWTON_OPTIONS)
        z_eq = np.array(solver(z0).full()).ravel()
    else:
        # more or fewer unknowns than equations: Gauss-Newton steps, least squares by NumPy
        g = ca.Function("g", [z], [residual, ca.jacobian(residual, z)])
        z_eq = z0.copy()
        for _ in range(GAUSS_NEWTON_STEPS):
            value, jacobian = (np.array(v.full()) for v in g.call([z_eq]))
            step = np.linalg.lstsq(jacobian, -value.ravel(), rcond=None)[0]
            z_eq = z_eq + step
            if np.max(np.abs(step)) <= 1e-15 * (1.0 + np.max(np.abs(z_eq))):
                break
    q_eq = start.copy()
    q_eq[free] = z_eq[: len(free)]
    u_eq = z_eq[len(free) :]
    rest = np.array(f.call([q_eq, u_eq])[0].full()).ravel()
    if not np.all(np.abs(rest) <= REST_TOLERANCE * scale):
        raise ValueError(
            f"the target is not an equilibrium (a force is left on {forces}) and no rest was found near it by moving "
            f"{', '.join(coordinates[i] for i in free)}: the best leaves {np.max(np.abs(rest)):.3e}"
        )
    for i in free:
        lower, upper = ctx.plant.bounds[i][:2]
        if (lower is not None and q_eq[i] <= lower) or (upper is not None and q_eq[i] >= upper):
            raise ValueError(f"the rest near the target has {coordinates[i]} = {q_eq[i]!r}, outside its domain")
    return q_eq, u_eq


def lqr(ctx: Context) -> list[ca.SX]:
    """u = u_eq - K (x - x_eq), K = R^-1 B'P at the equilibrium nearest the target."""
    names = lqr_gains(ctx)
    coordinates = ctx.model.coordinates
    n = len(coordinates)
    weights = np.array([ctx.gains[name] for name in names])
    for k, (name, weight) in enumerate(zip(names, weights)):
        if weight < 0 or (k >= 2 * n and weight == 0):
            raise ValueError(f"the weight {name} = {weight!r}: Q must be >= 0 and R > 0")
    q_eq, u_eq = equilibrium(ctx)
    A, B = ctx.linearization(dict(zip(coordinates, q_eq)), u_eq)
    Q, R = np.diag(weights[: 2 * n]), np.diag(weights[2 * n :])
    P = care.solve(A, B, Q, R)
    K = np.linalg.solve(R, B.T @ P)
    closed = np.linalg.eigvals(A - B @ K)
    if not np.all(closed.real < 0):
        raise ValueError(f"A - B K is not Hurwitz (eigenvalues {closed}): (A, B) is not stabilisable")
    x = ca.vertcat(ctx.q, ctx.qd)
    x_eq = ca.DM(np.concatenate([q_eq, np.zeros(n)]))
    u = ca.DM(u_eq) - ca.mtimes(ca.DM(K), x - x_eq)
    return [u[j] for j in range(len(u_eq))]


# -- pd -----------------------------------------------------------------------------


def driven(ctx: Context) -> list[str]:
    """The coordinate each input drives alone with unit gain, in input order."""
    model_inputs(ctx)
    try:
        coordinates = ctx.actuated
    except ValueError as e:
        raise ValueError(f"PD acts on the coordinates the inputs drive: {e}") from None
    twice = sorted({c for c in coordinates if coordinates.count(c) > 1})
    if twice:
        raise ValueError(f"PD gives each driven coordinate one input, and {', '.join(twice)} has more than one")
    return coordinates


def pd_gains(ctx: Context) -> tuple[str, ...]:
    """k_p_<coordinate>, ..., k_d_<coordinate>, ... for the coordinate each input drives (per model)"""
    coordinates = driven(ctx)
    return tuple(f"k_p_{c}" for c in coordinates) + tuple(f"k_d_{c}" for c in coordinates)


def pd(ctx: Context) -> list[ca.SX]:
    """u_j = G_c(q) - tau_c(q, 0, 0) + k_p_c (q*_c - q_c) - k_d_c q'_c on the coordinate c input j drives."""
    coordinates = driven(ctx)
    rest = ca.DM.zeros(ctx.qd.shape[0])
    needed = ca.substitute(ctx.G - ctx.forces(ca.DM.zeros(len(ctx.inputs))), ctx.qd, rest)
    u = []
    for c in coordinates:
        i = ctx.model.coordinates.index(c)
        k_p, k_d = ctx.gains[f"k_p_{c}"], ctx.gains[f"k_d_{c}"]
        u.append(needed[i] + k_p * (ctx.target[c] - ctx.coordinate(c)) - k_d * ctx.velocity(c))
    return u


# -- nmpc ---------------------------------------------------------------------------


def read_nmpc(r: Reader, path: KeyPath, ctx: Context) -> optimize.Problem:
    """[controller.nmpc] by optimize.py's section readers (file:line:col errors)."""
    model_inputs(ctx)
    return optimize.read_predictive(r, path, ctx.plant, ctx, ctx.sample_time)


class Nmpc:
    """The receding-horizon law of the samples: u_0 of the plan from (q measured, q')."""

    def __init__(self, problem: optimize.Problem) -> None:
        self.horizon = optimize.RecedingHorizon(problem)

    def reset(self) -> None:
        self.horizon.reset()

    def __call__(self, t: float, q: Vector, qd: Vector) -> Vector:
        return self.horizon.control(np.concatenate([q, qd]))


def nmpc(ctx: Context) -> Nmpc:
    model_inputs(ctx)
    if not isinstance(ctx.table, optimize.Problem):
        raise ValueError("the law needs its problem, [controller.nmpc]")
    return Nmpc(ctx.table)


LAWS = {
    "lqr": {"gains": lqr_gains, "law": lqr},
    "pd": {"gains": pd_gains, "law": pd},
    "nmpc": {"gains": (), "law": nmpc, "table": ("nmpc", read_nmpc)},
}
