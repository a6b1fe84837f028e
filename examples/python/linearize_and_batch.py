"""The knuckle boom crane from Python: its description, the equations of motion at one state,
the linearisation at rest, and M at 100 000 random states in one call.

    pip install ./crane-py
    python3 examples/python/linearize_and_batch.py
"""

from __future__ import annotations

import time

import numpy as np

import crane_lagrange as cl


def main() -> None:
    model = cl.Model("knuckle_boom_crane", m=120.0)  # a 20 % heavier payload than Table 2's
    print(model.title)
    print("coordinates:", [c["name"] for c in model.coordinates])
    print("inputs:", [i["name"] for i in model.inputs])

    q = np.array([0.3, 0.4, 0.2, 2.0, 0.05, -0.02])
    qd = np.array([0.1, 0.0, -0.1, 0.0, 0.2, 0.0])
    M, C, G = model.mass_matrix(q), model.coriolis_matrix(q, qd), model.gravity_vector(q)
    print("M is symmetric:", np.allclose(M, M.T), "| Mdot - 2C is skew:", end=" ")
    skew = model.mass_matrix_dot(q, qd) - 2 * C
    print(np.allclose(skew, -skew.T))
    print("G =", np.round(G, 3))

    # at rest with the swing plumb: the inputs that hold it, then A and B there
    rest = np.array([0.0, 0.4, 0.2, 2.0, 0.0, 0.0])
    hold = np.linalg.lstsq(model.input_matrix(rest), model.gravity_vector(rest), rcond=None)[0]
    A, _ = model.linearize(rest, u=hold)
    print("eigenvalues of A at rest:", np.round(np.linalg.eigvals(A), 3))

    # a batch: one call, all cores, the Python lock released
    rng = np.random.default_rng(1)
    states = np.column_stack(
        [
            rng.uniform(-np.pi, np.pi, 100_000),
            rng.uniform(-1.2, 1.2, (100_000, 2)),
            rng.uniform(0.5, 3.0, 100_000),
            rng.uniform(-0.5, 0.5, (100_000, 2)),
        ]
    )
    started = time.perf_counter()
    masses = model.mass_matrix(states)
    seconds = time.perf_counter() - started
    print(f"M at {len(states)} states: shape {masses.shape}, {seconds * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
