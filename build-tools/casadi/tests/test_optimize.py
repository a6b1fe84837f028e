"""Tests of optimize.py against answers that do not come from it.

The solution of the shipped problem is checked with NumPy alone: RK4 written out again on the
model's M, C, G and tau, the cost formula of docs/optimal-control.md summed again, the bounds.

Run from the repository root, with the package installed (python3 -m pip install -e
'build-tools/casadi[dev]'), with
    python3 -m pytest build-tools/casadi/tests/test_optimize.py
or with every test of the package: python3 -m pytest build-tools/casadi
"""

import contextlib
import io
import json
import math
import subprocess
import sys
import tempfile
import textwrap
import unittest
from pathlib import Path
from typing import Any, ClassVar

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from crane_casadi import optimize, simulate

HERE = Path(__file__).resolve().parents[1]  # build-tools/casadi
SHIPPED = optimize.OCP_DIR / "overhead_crane_3d_laus_move.toml"
Array = NDArray[np.float64]

# A small problem of the same model: quick to solve, with every table of the format.
SMALL = textwrap.dedent("""\
    title = "a short move"
    model = "overhead_crane_3d"
    source = "none"

    [parameters]
    m_p = 100.0

    [horizon]
    duration = 4.0
    intervals = 10
    substeps = 2

    [initial]
    q = { x = 0.0, y = 0.0 }

    [target]
    q = { x = 1.0, y = 0.5 }

    [terminal]
    at_rest = true

    [cost]
    u = { x = 1e-4 }
    u_rate = { y = 1e-3 }
    q = { alpha = 1.0, beta = 1.0 }
    qd = { x = 0.1 }

    [bounds]
    u = { x = [-200.0, 200.0], y = [-inf, 150.0] }
    q = { alpha = [-0.05, 0.05] }
    """)


def run_main(arguments: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = optimize.main(arguments)
    return status, out.getvalue(), err.getvalue()


def numpy_interval(problem: optimize.Problem) -> Any:
    """F(x, u) in NumPy: `substeps` RK4 steps on q'' = M^-1 (tau - C q' - G) evaluated numerically."""
    ctx = problem.context
    u = ca.SX.sym("u", len(problem.inputs))
    terms = ca.Function("terms", [ctx.q, ctx.qd, u], [ctx.M, ctx.C, ctx.G, ctx.forces(u)])
    n = len(problem.coordinates)

    def f(x: Array, inputs: Array) -> Array:
        M, C, G, tau = (np.array(v.full()) for v in terms.call([x[:n], x[n:], inputs]))
        qdd = np.linalg.solve(M, tau.ravel() - C @ x[n:] - G.ravel())
        return np.concatenate([x[n:], qdd])

    def step(x: Array, inputs: Array) -> Array:
        h = problem.step / problem.substeps
        for _ in range(problem.substeps):
            k1 = f(x, inputs)
            k2 = f(x + h / 2 * k1, inputs)
            k3 = f(x + h / 2 * k2, inputs)
            k4 = f(x + h * k3, inputs)
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        return x

    return step


def cost_of(problem: optimize.Problem, q: Array, qd: Array, u: Array) -> float:
    """J by the formula of docs/optimal-control.md, term by term."""
    w, h, N = problem.weights, problem.step, problem.intervals
    target, held = problem.target, problem.holding
    total = 0.0
    for k in range(N):
        total += h * float(np.sum(w.q * (q[k] - target) ** 2) + np.sum(w.qd * qd[k] ** 2))
        total += h * float(np.sum(w.u * (u[k] - held) ** 2))
    for k in range(1, N):
        total += float(np.sum(w.u_rate * (u[k] - u[k - 1]) ** 2)) / h
    return total + float(np.sum(w.terminal_q * (q[N] - target) ** 2) + np.sum(w.terminal_qd * qd[N] ** 2))


class Solved:
    """One problem solved once: the problem, its fixture and the fixture's arrays."""

    def __init__(self, path: Path) -> None:
        self.problem = optimize.read_problem(path)
        nlp = optimize.transcribe(self.problem)
        self.nlp = nlp
        self.solution = optimize.solve(nlp)
        self.fixture = json.loads(simulate.render(optimize.build_fixture(self.problem, nlp.layout, self.solution)))
        self.q, self.qd, self.u = (np.array(self.fixture[key]) for key in ("q", "qd", "u"))


class ShippedProblem(unittest.TestCase):
    solved: ClassVar[Solved]

    @classmethod
    def setUpClass(cls) -> None:
        cls.solved = Solved(SHIPPED)

    def test_the_fixture_has_the_documented_shape(self) -> None:
        fixture, problem = self.solved.fixture, self.solved.problem
        keys = ["problem", "model", "solver", "status", "iterations", "seconds", "cost", "t", "q", "qd", "u"]
        self.assertEqual(list(fixture), keys)
        self.assertEqual(fixture["problem"], "ocp/overhead_crane_3d_laus_move.toml")
        self.assertEqual(fixture["model"], "overhead_crane_3d")
        self.assertEqual(fixture["solver"], "ipopt")
        self.assertEqual(fixture["status"], "Solve_Succeeded")
        N, n, m = problem.intervals, len(problem.coordinates), len(problem.inputs)
        self.assertEqual((N, n, m), (40, 4, 2))
        self.assertEqual(self.solved.q.shape, (N + 1, n))
        self.assertEqual(self.solved.qd.shape, (N + 1, n))
        self.assertEqual(self.solved.u.shape, (N, m))
        self.assertEqual(fixture["t"], [k * (problem.duration / N) for k in range(N + 1)])
        self.assertEqual(problem.inputs, ["x", "y"])

    def test_the_trajectory_is_continuous_under_rk4_recomputed(self) -> None:
        problem, q, qd, u = self.solved.problem, self.solved.q, self.solved.qd, self.solved.u
        step = numpy_interval(problem)
        x = np.hstack([q, qd])
        worst = max(float(np.max(np.abs(x[k + 1] - step(x[k], u[k])))) for k in range(problem.intervals))
        self.assertLess(worst, 1e-8)
        np.testing.assert_allclose(x[0], problem.initial, rtol=0, atol=1e-10)
        np.testing.assert_allclose(x[-1], [10.0, 3.0, 0, 0, 0, 0, 0, 0], rtol=0, atol=1e-10)

    def test_the_bounds_hold(self) -> None:
        q, u = self.solved.q, self.solved.u
        slack = 1e-8  # IPOPT's bound_relax_factor
        self.assertTrue(np.all(np.abs(q[1:, 2:]) <= 0.1 + slack))
        self.assertTrue(np.all(np.abs(u) <= 500.0 * (1 + slack)))
        # the swing bound is active: the optimum uses all the swing it may
        self.assertGreater(float(np.max(np.abs(q[:, 2]))), 0.1 - 1e-6)

    def test_the_cost_is_the_formula_on_the_trajectory(self) -> None:
        s = self.solved
        ours = cost_of(s.problem, s.q, s.qd, s.u)
        self.assertAlmostEqual(s.fixture["cost"] / ours, 1.0, delta=1e-12)
        self.assertGreater(ours, 0.0)

    def test_the_holding_inputs_and_bounds_of_the_model(self) -> None:
        problem = self.solved.problem
        np.testing.assert_allclose(problem.holding, [0.0, 0.0], atol=1e-12)
        lower = -math.pi + 1e-6 * math.pi
        self.assertEqual(problem.bounds.q[:2], [optimize.FREE, optimize.FREE])
        self.assertEqual(problem.bounds.q[2:], [(-0.1, 0.1), (-0.1, 0.1)])
        self.assertEqual(problem.bounds.u, [(-500.0, 500.0), (-500.0, 500.0)])
        self.assertEqual(optimize.domain_interval((-math.pi, math.pi, False, False)), (lower, -lower))

    def test_node_zero_is_free_and_the_inputs_bounded(self) -> None:
        nlp = self.solved.nlp
        layout = nlp.layout
        self.assertTrue(np.all(np.isinf(nlp.lower[layout.state(0)])))
        self.assertEqual(list(nlp.upper[layout.state(3)]), [math.inf, math.inf, 0.1, 0.1, *[math.inf] * 4])
        self.assertEqual(list(nlp.lower[layout.input(39)]), [-500.0, -500.0])
        self.assertEqual(layout.variables, 40 * 10 + 8)
        self.assertEqual(nlp.constraints.numel(), 8 * 42)


class Transcription(unittest.TestCase):
    def problem(self, text: str) -> optimize.Problem:
        with tempfile.TemporaryDirectory() as directory:
            path = Path(directory) / "small.toml"
            path.write_text(text, encoding="utf-8")
            return optimize.read_problem(path)

    def test_the_guess_interpolates_and_is_clipped(self) -> None:
        text = SMALL.replace("q = { x = 0.0, y = 0.0 }", "q = { x = 0.0, y = 0.0, alpha = 0.2 }").replace(
            "[terminal]\nat_rest = true\n", ""
        )
        problem = self.problem(text)
        nlp = optimize.transcribe(problem)
        layout = nlp.layout
        for k in range(layout.intervals + 1):
            s = k / layout.intervals
            x = nlp.guess[layout.state(k)]
            self.assertAlmostEqual(x[0], s * 1.0)
            self.assertAlmostEqual(x[1], s * 0.5)
            # alpha from 0.2 to 0, within [-0.05, 0.05] from node 1 on
            expected = (1 - s) * 0.2 if k == 0 else min((1 - s) * 0.2, 0.05)
            self.assertAlmostEqual(x[2], expected)
        self.assertEqual(list(nlp.guess[layout.input(0)]), list(problem.holding))
        self.assertEqual(nlp.constraints.numel(), 8 * 11)  # no terminal block without at_rest

    def test_cost_and_constraints_by_the_formula_at_a_random_point(self) -> None:
        problem = self.problem(SMALL)
        nlp = optimize.transcribe(problem)
        layout, n, N = nlp.layout, 4, problem.intervals
        w = np.random.default_rng(1).uniform(-0.3, 0.3, layout.variables)
        functions = ca.Function("nlp", [nlp.w], [nlp.cost, nlp.constraints])
        cost, constraints = (np.array(v.full()).ravel() for v in functions.call([w]))
        q = np.array([w[layout.state(k)][:n] for k in range(N + 1)])
        qd = np.array([w[layout.state(k)][n:] for k in range(N + 1)])
        u = np.array([w[layout.input(k)] for k in range(N)])
        self.assertAlmostEqual(float(cost[0]) / cost_of(problem, q, qd, u), 1.0, delta=1e-12)
        step = numpy_interval(problem)
        x = np.hstack([q, qd])
        expected = [x[0] - problem.initial]
        expected += [x[k + 1] - step(x[k], u[k]) for k in range(N)]
        expected.append(x[N] - problem.reference)
        np.testing.assert_allclose(constraints, np.concatenate(expected), rtol=1e-11, atol=1e-11)

    def test_the_parameters_reach_the_dynamics(self) -> None:
        light, heavy = self.problem(SMALL), self.problem(SMALL.replace("m_p = 100.0", "m_p = 400.0"))
        x, u = np.array([0, 0, 0.05, 0, 0, 0, 0, 0]), np.array([100.0, 0.0])
        moved = [numpy_interval(p)(x, u)[4] for p in (light, heavy)]
        self.assertGreater(moved[0], moved[1])

    def test_domains_open_and_closed(self) -> None:
        self.assertEqual(optimize.domain_interval((0.0, None, True, False)), (0.0, math.inf))
        self.assertEqual(optimize.domain_interval((0.0, None, False, False)), (1e-6, math.inf))
        self.assertEqual(optimize.domain_interval((None, 5.0, False, False)), (-math.inf, 5.0 - 5e-6))
        self.assertEqual(optimize.domain_interval((None, None, False, False)), optimize.FREE)

    def test_a_bound_wider_than_the_domain_is_cut_to_it(self) -> None:
        problem = self.problem(SMALL.replace("alpha = [-0.05, 0.05]", "alpha = [-inf, 4.0]"))
        self.assertEqual(problem.bounds.q[2], (-math.pi + 1e-6 * math.pi, math.pi - 1e-6 * math.pi))
        self.assertEqual(problem.bounds.u[1], (-math.inf, 150.0))


class Errors(unittest.TestCase):
    def status_and_message(self, text: str) -> tuple[int, str, str]:
        with tempfile.TemporaryDirectory() as directory:
            path = Path(directory) / "bad.toml"
            path.write_text(text, encoding="utf-8")
            status, _, err = run_main([str(path), "--out", directory])
            return status, err, str(path)

    def assert_refused(self, text: str, *parts: str) -> None:
        status, err, path = self.status_and_message(text)
        self.assertEqual(status, 2, err)
        self.assertIn(path, err)
        for part in parts:
            self.assertIn(part, err)

    def test_unknown_coordinate(self) -> None:
        self.assert_refused(
            SMALL.replace("q = { alpha = 1.0, beta", "q = { alhpa = 1.0, beta"),
            ":25:7: `alhpa` is not a coordinate of the model; expected one of: x, y, alpha, beta",
            "did you mean `alpha`?",
        )

    def test_unknown_input_and_parameter(self) -> None:
        self.assert_refused(SMALL.replace("u = { x = 1e-4 }", "u = { F = 1e-4 }"), "`F` is not an input of the model")
        self.assert_refused(
            SMALL.replace("m_p = 100.0", "m_pp = 100.0"), "`m_pp` is not a parameter", "did you mean `m_p`?"
        )
        self.assert_refused(SMALL.replace('"overhead_crane_3d"', '"overhead_crane_3'), "TOML syntax error")
        self.assert_refused(SMALL.replace('"overhead_crane_3d"', '"overhead_crane_4d"'), "is not a model")

    def test_weights(self) -> None:
        self.assert_refused(SMALL.replace("u = { x = 1e-4 }", "u = { x = -1e-4 }"), "must not be negative")
        self.assert_refused(SMALL.replace("u = { x = 1e-4 }", "u = {}"), "input `x` has neither")

    def test_bounds(self) -> None:
        self.assert_refused(SMALL.replace("[-0.05, 0.05]", "[0.05, -0.05]"), "is empty")
        self.assert_refused(SMALL.replace("[-0.05, 0.05]", "[-0.05]"), "must be [lower, upper]")
        self.assert_refused(SMALL.replace("[-0.05, 0.05]", "[-9.0, -4.0]"), "lies outside")
        self.assert_refused(SMALL.replace("[bounds]\n", "[bounds]\nqd = { x = [1.0, 2.0] }\n"), "excludes 0")

    def test_the_target_must_be_held_at_rest(self) -> None:
        self.assert_refused(SMALL.replace("q = { x = 1.0, y = 0.5 }", "q = { x = 1.0, alpha = 0.01 }"), "equilibrium")
        self.assert_refused(
            SMALL.replace("q = { x = 1.0, y = 0.5 }", "q = { x = 1.0 }").replace("[-0.05, 0.05]", "[0.01, 0.05]"),
            "the target alpha = 0.0 lies outside",
        )

    def test_keys_and_values(self) -> None:
        self.assert_refused(SMALL + "\n[extra]\n", "unknown key `extra`")
        self.assert_refused(SMALL.replace("intervals = 10", "intervals = 0"), "from 1 to 10000")
        self.assert_refused(SMALL.replace("duration = 4.0", "duration = -1.0"), "must be > 0.0")
        self.assert_refused(SMALL.replace("q = { x = 0.0, y = 0.0 }", "q = { alpha = 4.0 }"), "outside its domain")


class CommandLine(unittest.TestCase):
    def test_write_then_check_with_the_optimiser_tolerance(self) -> None:
        with tempfile.TemporaryDirectory() as directory:
            folder = Path(directory)
            problem = folder / "small.toml"
            problem.write_text(SMALL, encoding="utf-8")
            out = folder / "fixtures"
            arguments = [str(problem), "--out", str(out)]
            status, printed, err = run_main(arguments)
            self.assertEqual(status, 0, err)
            self.assertIn("wrote", printed)
            fixture_path = out / "small.json"
            text = fixture_path.read_text(encoding="utf-8")
            self.assertEqual(run_main(["--check", *arguments])[0], 0)
            fixture = json.loads(text)

            def check_with(change: dict[str, Any]) -> int:
                fixture_path.write_text(simulate.render({**fixture, **change}), encoding="utf-8")
                return run_main(["--check", *arguments])[0]

            q = [list(row) for row in fixture["q"]]
            q[3][2] += 1e-4
            self.assertEqual(check_with({"iterations": 999, "seconds": 1e3}), 0)
            self.assertEqual(check_with({"cost": fixture["cost"] * (1 + 1e-9)}), 0)
            self.assertEqual(check_with({"cost": fixture["cost"] * (1 + 1e-6)}), 1)
            self.assertEqual(check_with({"q": q}), 1)
            self.assertEqual(check_with({"status": "Maximum_Iterations_Exceeded"}), 1)
            fixture_path.unlink()
            self.assertEqual(run_main(["--check", *arguments])[0], 1)

    def test_a_fixture_that_agrees_is_left_alone(self) -> None:
        with tempfile.TemporaryDirectory() as directory:
            folder = Path(directory)
            problem = folder / "small.toml"
            problem.write_text(SMALL, encoding="utf-8")
            arguments = [str(problem), "--out", str(folder)]
            self.assertEqual(run_main(arguments)[0], 0)
            fixture = json.loads((folder / "small.json").read_text(encoding="utf-8"))
            earlier = simulate.render({**fixture, "seconds": 123.0})
            (folder / "small.json").write_text(earlier, encoding="utf-8")
            status, printed, _ = run_main(arguments)
            self.assertEqual(status, 0)
            self.assertIn("unchanged", printed)
            self.assertEqual((folder / "small.json").read_text(encoding="utf-8"), earlier)

    def test_sqpmethod_agrees_with_ipopt(self) -> None:
        with tempfile.TemporaryDirectory() as directory:
            problem = Path(directory) / "small.toml"
            problem.write_text(SMALL, encoding="utf-8")
            status, printed, err = run_main([str(problem), "--check", "--out", directory, "--sqpmethod"])
            self.assertEqual(status, 1, err)  # no fixture in the folder: missing
            self.assertIn("missing", err)
            self.assertIn("sqpmethod (qrqp): Solve_Succeeded", printed)

    def test_the_launcher_runs_the_module(self) -> None:
        result = subprocess.run(
            [sys.executable, str(HERE / "optimize.py"), "--help"], capture_output=True, text=True, check=False
        )
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("usage:", result.stdout)

    def test_same_solution(self) -> None:
        base = {"problem": "p", "status": "ok", "iterations": 3, "seconds": 0.1, "cost": 2.0, "q": [[1.0, 2000.0]]}
        self.assertTrue(optimize.same_solution(base, {**base, "iterations": 4, "seconds": 9.0}))
        self.assertTrue(optimize.same_solution(base, {**base, "q": [[1.0 + 9e-7, 2000.001]]}))
        self.assertFalse(optimize.same_solution(base, {**base, "q": [[1.0 + 2e-6, 2000.0]]}))
        self.assertFalse(optimize.same_solution(base, {**base, "q": [[1.0]]}))
        self.assertFalse(optimize.same_solution(base, {**base, "cost": 2.0 + 1e-7}))
        self.assertFalse(optimize.same_solution(base, {**base, "problem": "other"}))


if __name__ == "__main__":
    unittest.main()
