"""SciPy's solution of the continuous algebraic Riccati equation for a set of systems, as the
independent reference for crane-sim's solver (crane-sim/src/riccati.rs).

    python3 build-tools/casadi/riccati_fixture.py           # write tests/fixtures/riccati.json
    python3 build-tools/casadi/riccati_fixture.py --check   # fail if it is stale

The systems: seeded random ones of growing size (A with eigenvalues on both sides of the imaginary
axis), and the linearisations of two crane models at rest from their CasADi derivation, with the
unactuated swing the regulator has to damp.
"""

import argparse
import json
import sys
from typing import TypeAlias

import casadi as ca
import numpy as np
import scipy
from numpy.typing import NDArray

from crane_casadi import care, crosscheck

ROOT = crosscheck.ROOT
FIXTURE = ROOT / "tests/fixtures/riccati.json"

Matrix: TypeAlias = NDArray[np.float64]
# (A, B, Q, R) of x' = A x + B u and the cost integral of x' Q x + u' R u
System: TypeAlias = tuple[Matrix, Matrix, Matrix, Matrix]


def random_system(rng: np.random.Generator, n: int, m: int) -> System:
    a = rng.normal(size=(n, n))
    b = rng.normal(size=(n, m))
    q = np.diag(rng.uniform(0.5, 2.0, size=n))
    r = np.diag(rng.uniform(0.5, 2.0, size=m))
    return a, b, q, r


def crane_system(model_id: str) -> System:
    """A, B of x' = f(x, u) at q = 0 (domains permitting), q' = 0, u holding gravity."""
    file = crosscheck.read_model(ROOT / "models" / f"{model_id}.toml")
    model = crosscheck.build_model(file)
    M, C, G, _ = crosscheck.mass_coriolis_gravity(model)
    n = model.q.numel()
    actuated = [i for i, c in enumerate(model.coordinates) if file.data["coordinates"][c].get("actuated")]
    u = ca.SX.sym("u", len(actuated))
    selection = np.zeros((n, len(actuated)))
    for k, i in enumerate(actuated):
        selection[i, k] = 1.0
    qdd = ca.solve(M, ca.mtimes(ca.DM(selection), u) - ca.mtimes(C, model.qd) - G)
    x = ca.vertcat(model.q, model.qd)
    f = ca.vertcat(model.qd, qdd)
    jac = ca.Function("linearisation", [x, u, model.p], [ca.jacobian(f, x), ca.jacobian(f, u)])
    q0 = np.zeros(n)
    g0 = np.array(ca.Function("g", [model.q, model.p], [G])(q0, model.defaults)).ravel()
    u0 = np.linalg.lstsq(selection, g0, rcond=None)[0]
    a, b = (np.array(v) for v in jac.call([np.zeros(2 * n), u0, model.defaults]))
    return a, b, np.eye(2 * n), np.eye(len(actuated))


def systems() -> list[tuple[str, Matrix, Matrix, Matrix, Matrix]]:
    rng = np.random.default_rng(20261215)
    out: list[tuple[str, Matrix, Matrix, Matrix, Matrix]] = []
    for n, m in [(2, 1), (4, 2), (8, 3), (12, 4)]:
        out.append((f"random {n}x{m}", *random_system(rng, n, m)))
    for model_id in ["overhead_crane_3d", "pendulum_moving_attachment"]:
        out.append((model_id, *crane_system(model_id)))
    return out


def render() -> str:
    cases = []
    for name, a, b, q, r in systems():
        p = care.solve(a, b, q, r)
        cases.append(
            {"name": name, "a": a.tolist(), "b": b.tolist(), "q": q.tolist(), "r": r.tolist(), "p": p.tolist()}
        )
    return (
        json.dumps(
            {
                "source": "scipy.linalg.solve_continuous_are "
                + scipy.__version__
                + ", refined by Newton-Kleinman steps",
                "cases": cases,
            },
            indent=1,
        )
        + "\n"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=f"Write SciPy's Riccati solutions to {FIXTURE.relative_to(ROOT)}.")
    parser.add_argument("--check", action="store_true", help=f"fail if {FIXTURE.relative_to(ROOT)} is stale")
    args = parser.parse_args(argv)
    text = render()
    if args.check:
        if not FIXTURE.is_file() or not crosscheck.same_fixture(
            json.loads(FIXTURE.read_text())["cases"], json.loads(text)["cases"]
        ):
            print(
                f"stale: {FIXTURE.relative_to(ROOT)}; run python3 build-tools/casadi/riccati_fixture.py",
                file=sys.stderr,
            )
            return 1
        print("Riccati fixture up to date")
        return 0
    FIXTURE.write_text(text)
    print(f"wrote {FIXTURE.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
