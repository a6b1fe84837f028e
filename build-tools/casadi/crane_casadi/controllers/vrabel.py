"""Vrabel (2018), "Feedback stabilization of double pendulum: application to the crane
systems with time-varying rope length": linear state feedback u = -K x about x = 0.

Model: models/double_pendulum_crane.toml, q = (z, l1, theta1, theta2). The paper's state is
x = (x1..x8) = (z, l1, theta1, theta2, z', l1', theta1', theta2') (Section 4, first
paragraph), the same coordinates, order, signs and units as the model (masses in 10^3 kg,
forces in kN). Its x = 0 (Section 3, last paragraph) is z = 0, l1 = 0 (hook at the trolley,
payload at y = -l2), theta1 = theta2 = 0, all velocities 0. Here x1..x4 are measured from
the scenario's target (q - q_target), so a target z* != 0 is the same design shifted along
the rail (the dynamics do not depend on z); the paper itself only uses q_target = 0.

The paper's inputs are u1 = F_z, u3 = F_theta1, u4 = F_theta2 (Section 5 only) and u2, which is
not F_l1: the hoist force is F_l1 = -(Gamma_l1 - u2)/Theta_l1 by eq. (1). The model declares
u = (F_z, u2, F_theta1) as its inputs and applies eq. (1) itself, so the laws return u as the
paper computes it; u2 is in the units of Delta * G_6 (Delta = 2 det M), and at x = 0, u2 = 0
the model's hoist force is F_l1 = -g (m_h + m_p) (Remark 4.1), the hoist holding hook and payload.

vrabel_section4: (u1, u2, u3) = -K x with the 3x8 K printed in Section 4 (Matlab place, poles
p = -0.5, -1, ..., -4), on the plant inputs (F_z, u2, F_theta1); F_theta2 = 0, so theta2 is
the unactuated coordinate (the model's).

vrabel_section5: (u1, u2, u3, u4) = -K^ x with the 4x8 K^ printed in Section 5 (same p), on
the plant inputs (F_z, u2, F_theta1, theta2): u4 = F_theta2 is a torque on theta2, which the
model leaves free, so the scenario adds that actuator (`actuated = ["theta2"]`). The law
refuses a plant without it rather than drop u4, because without u4 it is another closed loop
(K^ is designed for four inputs; with u4 removed A - B K^ has eigenvalues 2.58 +- 6.38i).

Gains K_ij / Khat_ij are the entries (row i = input, column j = state x_j) of the printed
matrices; the scenario files list them with the paper's four decimals.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import casadi as ca

    from crane_casadi.simulate import Context

MODEL = "double_pendulum_crane"
STATE = ("z", "l1", "theta1", "theta2")
SECTION4_INPUTS = ("F_z", "u2", "F_theta1")
# The extra actuator on theta2 is named after its coordinate.
SECTION5_INPUTS = SECTION4_INPUTS + ("theta2",)


def _gain_names(symbol: str, rows: int) -> tuple[str, ...]:
    return tuple(f"{symbol}{i}{j}" for i in range(1, rows + 1) for j in range(1, 9))


def _state(ctx: Context) -> list[ca.SX]:
    """x1..x8 of the paper, measured from the target."""
    q = [ctx.coordinate(c) - ctx.target.get(c, 0.0) for c in STATE]
    qd = [ctx.velocity(c) for c in STATE]
    return q + qd


def _feedback(ctx: Context, symbol: str, rows: int) -> list[ca.SX | float]:
    x = _state(ctx)
    return [-sum(ctx.gains[f"{symbol}{i}{j}"] * x[j - 1] for j in range(1, 9)) for i in range(1, rows + 1)]


def _require_inputs(ctx: Context, law: str, expected: tuple[str, ...], hint: str) -> None:
    """Row i of K is the paper's u_i; the plant's inputs have to be those, in that order."""
    if ctx.model.model_id != MODEL or tuple(ctx.inputs) != expected:
        raise ValueError(
            f"{law}: written for the inputs {', '.join(expected)} of {MODEL}, not "
            f"{', '.join(ctx.inputs) or 'none'} of {ctx.model.model_id}{hint}"
        )


def section4(ctx: Context) -> list[ca.SX | float]:
    """Section 4: (F_z, u2, F_theta1) = -K x; the model turns u2 into F_l1 by (1), F_theta2 = 0."""
    _require_inputs(ctx, "vrabel_section4", SECTION4_INPUTS, "")
    return _feedback(ctx, "K", 3)


def section5(ctx: Context) -> list[ca.SX | float]:
    """Section 5: (F_z, u2, F_theta1, F_theta2) = -K^ x; the model turns u2 into F_l1 by (1)."""
    _require_inputs(
        ctx,
        "vrabel_section5",
        SECTION5_INPUTS,
        '; F_theta2 = u4 needs the scenario\'s `actuated = ["theta2"]`, and dropping it '
        "would simulate another closed loop",
    )
    return _feedback(ctx, "Khat", 4)


LAWS = {
    "vrabel_section4": {"gains": _gain_names("K", 3), "law": section4},
    "vrabel_section5": {"gains": _gain_names("Khat", 4), "law": section5},
}
