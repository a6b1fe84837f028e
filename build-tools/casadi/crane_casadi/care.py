"""The stabilising solution P of the continuous algebraic Riccati equation

    A' P + P A - P B R^-1 B' P + Q = 0,

to the accuracy the data allow, the same on every machine to about 1e-13.

SciPy's Schur-method solution alone is accurate to only ~1e-9 relative on the stiff crane
linearisations, and those last digits depend on which OpenBLAS kernel the CPU selects, so a
fixture written on one machine was stale on the next. Newton-Kleinman steps from it (each a
Lyapunov solve with the closed loop A - B K) converge quadratically to the solution itself.
"""

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

Matrix = NDArray[np.float64]

# Newton steps are taken until one changes P by less than this, relative to its largest entry.
CONVERGED = 1e-15
MAX_STEPS = 30


def residual(a: Matrix, b: Matrix, q: Matrix, r: Matrix, p: Matrix) -> float:
    """Largest entry of A' P + P A - P B R^-1 B' P + Q."""
    return float(np.max(np.abs(a.T @ p + p @ a - p @ b @ np.linalg.solve(r, b.T @ p) + q)))


def solve(a: Matrix, b: Matrix, q: Matrix, r: Matrix) -> Matrix:
    """P (symmetric, A - B R^-1 B' P Hurwitz), refined from SciPy's by Newton-Kleinman steps.

    The steps stop when they converge or stop reducing the residual; the iterate with the least
    residual is returned."""
    p = _symmetric(np.asarray(scipy.linalg.solve_continuous_are(a, b, q, r), dtype=np.float64))
    best, best_residual = p, residual(a, b, q, r, p)
    for _ in range(MAX_STEPS):
        k = np.linalg.solve(r, b.T @ p)
        closed = a - b @ k
        lyapunov = scipy.linalg.solve_continuous_lyapunov(closed.T, -(q + k.T @ r @ k))
        following = _symmetric(np.asarray(lyapunov, dtype=np.float64))
        change = float(np.max(np.abs(following - p))) / max(float(np.max(np.abs(p))), 1e-300)
        p = following
        following_residual = residual(a, b, q, r, p)
        if following_residual < best_residual:
            best, best_residual = p, following_residual
        if change < CONVERGED or following_residual >= 2 * best_residual:
            break
    return best


def _symmetric(p: Matrix) -> Matrix:
    return np.asarray((p + p.T) / 2, dtype=np.float64)
