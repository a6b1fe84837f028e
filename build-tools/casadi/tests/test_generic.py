"""Tests of controllers/generic.py (the laws lqr, pd and nmpc for any model) and of what the
simulation and the optimiser gained for them, against answers that do not come from them.

Run from the repository root, with the package installed (python3 -m pip install -e
'build-tools/casadi[dev]'), with
    python3 -m pytest build-tools/casadi/tests/test_generic.py
"""

import contextlib
import dataclasses
import io
import math
import tempfile
import textwrap
import unittest
from pathlib import Path
from typing import ClassVar

import casadi as ca
import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from crane_casadi import crosscheck, optimize, simulate
from crane_casadi.controllers import generic

Array = NDArray[np.float64]

SOURCE = '[source]\npaper = "none"\nsection = "none"\nfigure = "none"\n'
SIMULATION = textwrap.dedent("""\
    [simulation]
    duration = 1.0
    integrator = "dopri5"
    rtol = 1e-8
    atol = 1e-10
    output_step = 0.25
    """)

# models/tower_crane_drag.toml: the crane, at its target, in its 5 m/s wind
TOWER = textwrap.dedent("""\
    title = "tower crane"
    model = "tower_crane_drag"
    [initial]
    q = { phi = 0.0, r = 10.0 }
    [target]
    q = { phi = 1.0, r = 25.0 }
    """)
LQR_GAINS = (
    "gains = { q_phi = 1e3, q_r = 10.0, q_theta_1 = 1e3, q_theta_2 = 1e3, q_phi_dot = 1e3, q_r_dot = 10.0, "
    "q_theta_1_dot = 1e2, q_theta_2_dot = 1e2, r_tau_s = 1e-8, r_F_r = 1e-5 }\n"
)
PD_GAINS = "gains = { k_p_phi = 2.0e5, k_p_r = 500.0, k_d_phi = 4.0e5, k_d_r = 1500.0 }\n"
NMPC = textwrap.dedent("""\
    [controller]
    law = "nmpc"
    sample_time = 0.25
    [controller.nmpc]
    horizon = { duration = 1.0, intervals = 4 }
    cost = { q = { phi = 1e3, r = 10.0 }, u = { tau_s = 1e-8, F_r = 1e-5 } }
    """)


class Case(unittest.TestCase):
    registry: ClassVar[simulate.Registry]

    @classmethod
    def setUpClass(cls) -> None:
        cls.registry = simulate.Registry()

    def setUp(self) -> None:
        self._dir = tempfile.TemporaryDirectory()
        self.dir = Path(self._dir.name)

    def tearDown(self) -> None:
        self._dir.cleanup()

    def path(self, text: str) -> Path:
        """The scenario with a [source] table at its end, where it moves no line."""
        path = self.dir / "scenario.toml"
        path.write_text(text + SOURCE, encoding="utf-8")
        return path

    def read(self, text: str) -> simulate.Scenario:
        return simulate.read_scenario(self.path(text), self.registry)

    def assertError(self, text: str, line: int, col: int, *fragments: str) -> None:
        path = self.path(text)
        with self.assertRaises(simulate.ScenarioError) as caught:
            simulate.read_scenario(path, self.registry)
        message = str(caught.exception)
        self.assertTrue(message.startswith(f"{crosscheck.show(path)}:{line}:{col}: "), message)
        for fragment in fragments:
            self.assertIn(fragment, message)

    def context(self, scenario: simulate.Scenario) -> simulate.Context:
        controller = scenario.controller
        assert controller is not None
        return simulate.Context(
            scenario.model,
            controller.believed,
            scenario.target,
            controller.gains,
            ca.SX.sym("t"),
            sample_time=controller.sample_time,
            table=controller.table,
        )


class ReaderErrors(Case):
    def test_the_laws_are_listed_with_their_gain_patterns(self) -> None:
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            self.assertEqual(simulate.main(["--laws"]), 0)
        lines = {line.split()[0]: line for line in out.getvalue().splitlines()}
        self.assertIn("q_<coordinate>_dot", lines["lqr"])
        self.assertIn("k_p_<coordinate>", lines["pd"])
        self.assertIn("gains: -  table: [controller.nmpc]", lines["nmpc"])
        self.assertIn("controllers/generic.py", lines["nmpc"])

    def test_gain_names_follow_the_model(self) -> None:
        scenario = self.read(TOWER + '[controller]\nlaw = "lqr"\n' + LQR_GAINS + SIMULATION)
        assert scenario.controller is not None
        self.assertEqual(
            list(scenario.controller.gains),
            ["q_phi", "q_r", "q_theta_1", "q_theta_2"]
            + ["q_phi_dot", "q_r_dot", "q_theta_1_dot", "q_theta_2_dot", "r_tau_s", "r_F_r"],
        )
        scenario = self.read(TOWER + '[controller]\nlaw = "pd"\n' + PD_GAINS + SIMULATION)
        assert scenario.controller is not None
        self.assertEqual(list(scenario.controller.gains), ["k_p_phi", "k_p_r", "k_d_phi", "k_d_r"])

    def test_wrong_gain_names_for_lqr(self) -> None:
        self.assertError(
            TOWER + '[controller]\nlaw = "lqr"\n' + LQR_GAINS.replace("q_theta_2 =", "q_theta2 =") + SIMULATION,
            9,
            53,
            "`q_theta2` is not a gain of law lqr (q_phi, q_r, q_theta_1, q_theta_2, q_phi_dot",
            "r_tau_s, r_F_r; build-tools/casadi/crane_casadi/controllers/generic.py)",
        )
        self.assertError(
            TOWER + '[controller]\nlaw = "lqr"\n' + LQR_GAINS.replace(", r_F_r = 1e-5", "") + SIMULATION,
            9,
            1,
            "law lqr needs the gain(s) r_F_r in controller.gains",
        )
        # the knuckle crane's names are not the tower crane's
        self.assertError(
            TOWER + '[controller]\nlaw = "lqr"\ngains = { q_alpha = 1.0 }\n' + SIMULATION,
            9,
            11,
            "`q_alpha` is not a gain of law lqr",
        )

    def test_wrong_gain_names_for_pd(self) -> None:
        self.assertError(
            TOWER + '[controller]\nlaw = "pd"\n' + PD_GAINS.replace("k_d_r", "k_d_theta_1") + SIMULATION,
            9,
            60,
            "`k_d_theta_1` is not a gain of law pd (k_p_phi, k_p_r, k_d_phi, k_d_r;",
        )

    def test_pd_needs_unit_forces(self) -> None:
        # double_pendulum_crane: u2 enters the hoist with the gain 1/Theta_l1
        self.assertError(
            'title = "t"\nmodel = "double_pendulum_crane"\n[controller]\nlaw = "pd"\n' + SIMULATION,
            4,
            7,
            "law pd (",
            "cannot be used on model double_pendulum_crane",
            "PD acts on the coordinates the inputs drive: the input `u2` of model double_pendulum_crane is not a "
            "unit generalized force",
        )

    def test_generic_laws_need_the_model_inputs_alone(self) -> None:
        self.assertError(
            'title = "t"\nmodel = "simple_pendulum"\n[controller]\nlaw = "lqr"\n' + SIMULATION,
            4,
            7,
            "the law controls a model through its inputs, and simple_pendulum has none",
        )
        self.assertError(
            'title = "t"\nmodel = "double_pendulum_crane"\nactuated = ["theta2"]\n[controller]\nlaw = "lqr"\n'
            + SIMULATION,
            5,
            7,
            "the law drives the model's inputs (F_z, u2, F_theta1), not also actuators on theta2",
        )

    def test_nmpc_takes_no_gains(self) -> None:
        self.assertError(
            TOWER + NMPC.replace("sample_time = 0.25\n", "sample_time = 0.25\ngains = { k = 1.0 }\n") + SIMULATION,
            10,
            1,
            "law nmpc takes no gains",
        )
        self.assertError(
            TOWER + NMPC.replace("sample_time = 0.25\n", "sample_time = 0.25\ngains = {}\n") + SIMULATION,
            10,
            1,
            "law nmpc takes no gains",
        )

    def test_unknown_key_in_the_nmpc_table(self) -> None:
        self.assertError(
            TOWER + NMPC + "horizons = { duration = 1.0 }\n" + SIMULATION,
            13,
            1,
            "unknown key `horizons` in [controller.nmpc] (allowed: horizon, terminal, cost, bounds, solver, "
            "iterations)",
        )
        # the ocp file's section readers, with their positions and messages
        self.assertError(
            TOWER + NMPC.replace("u = { tau_s", "u = { tau = 1.0, tau_s") + SIMULATION,
            12,
            45,
            "`tau` is not an input of the model; expected one of: tau_s, F_r; did you mean `tau_s`?",
        )
        self.assertError(
            TOWER + NMPC.replace("q = { phi = 1e3", "q = { phi = -1e3") + SIMULATION,
            12,
            22,
            "the weight on `phi` must not be negative",
        )
        self.assertError(
            TOWER + NMPC + "bounds = { q = { theta_1 = [0.1, -0.1] } }\n" + SIMULATION,
            13,
            28,
            "the bound on `theta_1` is empty",
        )
        self.assertError(
            TOWER + NMPC + 'solver = { hessian = "newton" }\n' + SIMULATION,
            13,
            22,
            "controller.nmpc.solver.hessian = 'newton' must be one of 'gauss-newton', 'exact'",
        )
        self.assertError(
            TOWER + NMPC.replace("intervals = 4", "intervals = 4, steps = 2") + SIMULATION,
            11,
            44,
            "unknown key `steps` in [controller.nmpc.horizon]",
        )

    def test_iterations(self) -> None:
        scenario = self.read(TOWER + NMPC + 'iterations = "converge"\n' + SIMULATION)
        assert scenario.controller is not None
        self.assertIsInstance(scenario.controller.table, optimize.Problem)
        self.assertError(
            TOWER + NMPC + 'iterations = "real-time"\n' + SIMULATION,
            13,
            14,
            'iterations = "real-time" (one SQP iteration per sample) has no independent reference',
        )
        self.assertError(
            TOWER + NMPC + 'iterations = "sometimes"\n' + SIMULATION,
            13,
            14,
            "must be one of 'converge', 'real-time'",
        )

    def test_the_sample_time_is_the_plans_interval(self) -> None:
        self.assertError(
            TOWER + NMPC.replace("sample_time = 0.25", "sample_time = 0.2") + SIMULATION,
            9,
            15,
            "sample_time 0.2 s differs from the plan's interval 0.25 s (horizon duration / intervals)",
        )
        self.assertError(
            TOWER + NMPC.replace("sample_time = 0.25\n", "") + SIMULATION,
            7,
            1,
            "NMPC is a sampled law: give sample_time = 0.25 s, the plan's interval",
        )
        # within 1e-9 relative is the interval
        self.read(TOWER + NMPC.replace("sample_time = 0.25", "sample_time = 0.2500000000001") + SIMULATION)

    def test_the_table_belongs_to_its_law(self) -> None:
        self.assertError(
            TOWER + '[controller]\nlaw = "lqr"\n' + LQR_GAINS + "[controller.nmpc]\nhorizon = {}\n" + SIMULATION,
            10,
            1,
            "[controller.nmpc] is the table of law nmpc; law lqr takes none",
        )
        self.assertError(
            TOWER + '[controller]\nlaw = "nmpc"\nsample_time = 0.25\n' + SIMULATION,
            8,
            7,
            "law nmpc needs its table [controller.nmpc]",
        )

    def test_the_nmpc_problem_is_the_scenarios(self) -> None:
        text = TOWER + NMPC.replace("sample_time = 0.25\n", "sample_time = 0.25\nbelieved = { m_p = 400.0 }\n")
        scenario = self.read(text + "bounds = { q = { theta_1 = [-0.1, 0.1] } }\n" + SIMULATION)
        assert scenario.controller is not None
        problem = scenario.controller.table
        assert isinstance(problem, optimize.Problem)
        self.assertEqual(problem.context.params["m_p"], 400.0)
        self.assertEqual(scenario.plant_params["m_p"], 500.0)
        np.testing.assert_array_equal(problem.target, [1.0, 25.0, 0.0, 0.0])
        self.assertEqual((problem.duration, problem.intervals, problem.substeps), (1.0, 4, 1))
        self.assertEqual(problem.bounds.q[2], (-0.1, 0.1))
        # the open domain |theta_2| < pi/2, inset; the inputs within the model's [inputs]
        self.assertEqual(problem.bounds.q[3], optimize.domain_interval((-math.pi / 2, math.pi / 2, False, False)))
        self.assertEqual(problem.bounds.u, [(-2.0e5, 2.0e5), (-5000.0, 5000.0)])
        # u* holds the plumb target in the least-squares sense: the drag at rest on phi and r
        drag = problem.context.params["c_d"] * problem.context.params["w_x"] ** 2
        np.testing.assert_allclose(problem.holding, [25.0 * drag * math.sin(1.0), -drag * math.cos(1.0)], rtol=1e-12)
        self.assertFalse(problem.at_rest)


class Equilibrium(Case):
    """The tower crane's rest in its wind: the payload's weight m_p g (down) and its drag at rest,
    c_d w_x^2 along the world's x axis, line up with the rope; the inputs hold the pull on the
    trolley and its moment about the mast."""

    def balance(self, phi: float, r: float, params: dict[str, float]) -> tuple[Array, Array]:
        """The exact rest: the rope along (sin d, 0, -cos d) in the world, tan d = c_d w^2 / (m_p g);
        in the jib frame (turned by phi) that is (sin d cos phi, -sin d sin phi, -cos d), which the
        model writes as (sin theta_1 cos theta_2, sin theta_2, -cos theta_1 cos theta_2)."""
        drag = params["c_d"] * params["w_x"] ** 2
        weight = params["m_p"] * params["g"]
        delta = math.atan2(drag, weight)
        theta_2 = -math.asin(math.sin(delta) * math.sin(phi))
        theta_1 = math.atan2(math.sin(delta) * math.cos(phi), math.cos(delta))
        # the trolley holds the drag's radial part, the slew motor its moment r sin(phi) about the mast
        return np.array([phi, r, theta_1, theta_2]), np.array([drag * r * math.sin(phi), -drag * math.cos(phi)])

    def test_the_rest_in_the_wind(self) -> None:
        for phi, r in ((1.0, 25.0), (0.0, 10.0), (-2.5, 33.0)):
            with self.subTest(phi=phi):
                text = TOWER.replace("phi = 1.0, r = 25.0", f"phi = {phi!r}, r = {r!r}")
                scenario = self.read(text + '[controller]\nlaw = "lqr"\n' + LQR_GAINS + SIMULATION)
                ctx = self.context(scenario)
                q_eq, u_eq = generic.equilibrium(ctx)
                q_exact, u_exact = self.balance(phi, r, ctx.params)
                np.testing.assert_allclose(q_eq, q_exact, rtol=0, atol=1e-14)
                np.testing.assert_allclose(u_eq, u_exact, rtol=1e-11, atol=1e-9)
                # to first order in the deflection, theta_1 = d cos(phi) and theta_2 = -d sin(phi)
                delta = math.atan(ctx.params["c_d"] * ctx.params["w_x"] ** 2 / (ctx.params["m_p"] * ctx.params["g"]))
                self.assertAlmostEqual(q_eq[2], delta * math.cos(phi), delta=delta**3)
                self.assertAlmostEqual(q_eq[3], -delta * math.sin(phi), delta=delta**3)

    def test_a_held_target_is_kept(self) -> None:
        # without wind the plumb target is an equilibrium, held by no input at all
        scenario = self.read(TOWER + '[parameters]\nw_x = 0.0\n[controller]\nlaw = "lqr"\n' + LQR_GAINS + SIMULATION)
        q_eq, u_eq = generic.equilibrium(self.context(scenario))
        self.assertEqual(list(q_eq), [1.0, 25.0, 0.0, 0.0])
        np.testing.assert_allclose(u_eq, [0.0, 0.0], atol=1e-12)

    def test_the_lqr_regulates_about_that_rest(self) -> None:
        scenario = self.read(TOWER + '[controller]\nlaw = "lqr"\n' + LQR_GAINS + SIMULATION)
        ctx = self.context(scenario)
        q_exact, u_exact = self.balance(1.0, 25.0, ctx.params)
        law = ca.Function("u", [ctx.q, ctx.qd], [ca.vertcat(*generic.lqr(ctx))])
        # at the rest the law gives the holding inputs; off it, -K (x - x_eq) with a K whose loop is stable
        np.testing.assert_allclose(np.array(law(q_exact, np.zeros(4))).ravel(), u_exact, rtol=1e-9, atol=1e-7)
        A, B = ctx.linearization(dict(zip(ctx.model.coordinates, q_exact)), u_exact)
        K = -np.column_stack(
            [
                np.array(law(q_exact + e[:4], e[4:])).ravel() - np.array(law(q_exact, np.zeros(4))).ravel()
                for e in np.eye(8)
            ]
        )
        self.assertTrue(np.all(np.linalg.eigvals(A - B @ K).real < 0))
        # K = R^-1 B'P with P solving the Riccati equation of Q and R
        Q = np.diag([1e3, 10.0, 1e3, 1e3, 1e3, 10.0, 1e2, 1e2])
        R = np.diag([1e-8, 1e-5])
        P = scipy_care(A, B, Q, R)
        np.testing.assert_allclose(K, np.linalg.solve(R, B.T @ P), rtol=1e-6)

    def test_pd_compensates_gravity_and_the_drag_at_rest(self) -> None:
        scenario = self.read(TOWER + '[controller]\nlaw = "pd"\n' + PD_GAINS + SIMULATION)
        ctx = self.context(scenario)
        law = ca.Function("u", [ctx.q, ctx.qd], [ca.vertcat(*generic.pd(ctx))])
        p = ctx.params
        drag = p["c_d"] * p["w_x"] ** 2
        L = p["L"]
        phi, r, theta_1, theta_2 = 0.3, 12.0, 0.02, -0.01
        phi_dot, r_dot = 0.1, -0.4
        # the drag at rest c_d w^2 e_x on the payload at p: its generalized forces are e_x . dp/dq;
        # dp/dr = (cos phi, sin phi, 0) and e_x . dp/dphi = -sin(phi) (r + L s1 c2) - cos(phi) L s2
        a, b = L * math.sin(theta_1) * math.cos(theta_2), L * math.sin(theta_2)
        hold_phi = drag * (math.sin(phi) * (r + a) + math.cos(phi) * b)
        hold_r = -drag * math.cos(phi)
        expected = [
            hold_phi + 2.0e5 * (1.0 - phi) - 4.0e5 * phi_dot,
            hold_r + 500.0 * (25.0 - r) - 1500.0 * r_dot,
        ]
        value = np.array(law([phi, r, theta_1, theta_2], [phi_dot, r_dot, 0.7, -0.3])).ravel()
        np.testing.assert_allclose(value, expected, rtol=1e-13)


def scipy_care(A: Array, B: Array, Q: Array, R: Array) -> Array:
    return np.asarray(scipy.linalg.solve_continuous_are(A, B, Q, R), dtype=float)


# The knuckle crane, at rest at a target its inputs hold (gravity on the boom, the jib and the payload)
KNUCKLE = textwrap.dedent("""\
    title = "knuckle crane at rest"
    model = "knuckle_boom_crane"
    [initial]
    q = { alpha = 0.3, beta = 0.5, gamma = 0.4, d = 2.0 }
    [target]
    q = { alpha = 0.3, beta = 0.5, gamma = 0.4, d = 2.0 }
    [controller]
    law = "nmpc"
    sample_time = 0.5
    believed = { m = 80.0 }
    [controller.nmpc]
    horizon = { duration = 2.0, intervals = 4 }
    bounds = { q = { theta1 = [-0.1, 0.1], theta2 = [-0.1, 0.1] } }
    [controller.nmpc.cost]
    u = { u1 = 1e-4, u2 = 1e-6, u3 = 1e-6, u4 = 1e-4 }
    q = { alpha = 100.0, beta = 100.0, gamma = 100.0, d = 100.0, theta1 = 100.0, theta2 = 100.0 }
    """)


class Nmpc(Case):
    def test_at_rest_at_a_held_target_the_first_input_holds_it(self) -> None:
        # the plan that stays put costs nothing, so it is the optimum, and its inputs hold the
        # target: the gravity terms of Ambrosino & Garone's (23)-(25), with the believed payload
        scenario = self.read(KNUCKLE + SIMULATION)
        ctx = self.context(scenario)
        law = generic.nmpc(ctx)
        q = np.array(scenario.initial_q)
        u = law(0.0, q, np.zeros(6))
        p = ctx.params
        g, m, m_B, m_J, l_B, l_J = (p[n] for n in ("g", "m", "m_B", "m_J", "l_B", "l_J"))
        held = [0.0, g * l_B * math.cos(0.5) * (m + m_B / 2 + m_J), g * l_J * math.cos(0.4) * (m + m_J / 2), -m * g]
        np.testing.assert_allclose(u, held, rtol=1e-8, atol=1e-8)
        self.assertEqual(law.horizon.solutions[-1].status, "Solve_Succeeded")

    def test_a_warm_started_sample_finds_the_cold_solution(self) -> None:
        # the plan does not depend on where IPOPT starts: a later sample's input is that of the
        # problem solved afresh from the same measured state
        scenario = self.read(TOWER + NMPC + "bounds = { q = { theta_1 = [-0.05, 0.05] } }\n" + SIMULATION)
        simulator = simulate.Simulator(scenario)
        run = simulator.run()
        assert simulator.numeric is not None
        law = simulator.numeric.function
        assert isinstance(law, generic.Nmpc)
        horizon = law.horizon
        self.assertEqual(len(horizon.solutions), 4)  # samples at 0, 0.25, 0.5, 0.75
        problem = scenario.controller.table if scenario.controller else None
        assert isinstance(problem, optimize.Problem)
        k = 2  # the sample at t = 0.5, an output time
        index = run.t.index(0.5)
        start = np.array(run.q[index] + run.qd[index])
        fresh = optimize.solve(optimize.transcribe(dataclasses.replace(problem, initial=start)))
        self.assertTrue(fresh.success)
        layout = optimize.layout_of(problem)
        np.testing.assert_allclose(run.u[index], fresh.w[layout.input(0)], rtol=1e-7, atol=1e-6)
        np.testing.assert_allclose(horizon.solutions[k].w, fresh.w, rtol=1e-7, atol=1e-6)
        # and the input is held until the next sample, at t = 0.75
        self.assertEqual(run.u[index], list(horizon.solutions[k].w[layout.input(0)]))

    def test_a_sample_ipopt_cannot_solve_ends_the_run(self) -> None:
        # from a swing of 0.3 rad at rest, the swing cannot be within 1e-3 rad 0.25 s later
        text = TOWER.replace("q = { phi = 0.0, r = 10.0 }", "q = { phi = 0.0, r = 10.0, theta_1 = 0.3 }")
        scenario = self.read(text + NMPC + "bounds = { q = { theta_1 = [-1e-3, 1e-3] } }\n" + SIMULATION)
        with self.assertRaises(simulate.ScenarioError) as caught:
            simulate.simulate(scenario)
        message = str(caught.exception)
        self.assertIn("law nmpc failed at the sample t = 0.0", message)
        self.assertIn("IPOPT did not solve the receding-horizon problem", message)
        self.assertIn("Infeasible", message)

    def test_the_derivatives_are_casadis_own(self) -> None:
        for text in (TOWER + NMPC + "terminal = { at_rest = false }\n", KNUCKLE):
            with self.subTest(text.splitlines()[1]):
                scenario = self.read(text + SIMULATION)
                problem = scenario.controller.table if scenario.controller else None
                assert isinstance(problem, optimize.Problem)
                nlp = optimize.transcribe(problem, parametric=True)
                ours = optimize.derivative_functions(problem, nlp)
                lam_f, lam_g = ca.MX.sym("lam_f"), ca.MX.sym("lam_g", nlp.constraints.numel())
                lagrangian = lam_f * nlp.cost + ca.dot(lam_g, nlp.constraints)
                jacobian = ca.Function("j", [nlp.w, nlp.parameter], [ca.jacobian(nlp.constraints, nlp.w)])
                hessian = ca.Function(
                    "h", [nlp.w, nlp.parameter, lam_f, lam_g], [ca.triu(ca.hessian(lagrangian, nlp.w)[0])]
                )
                rng = np.random.default_rng(3)
                w = nlp.guess + rng.uniform(-0.01, 0.01, nlp.guess.size)
                p = rng.uniform(-0.1, 0.1, nlp.parameter.numel())
                multipliers = rng.uniform(-10.0, 10.0, nlp.constraints.numel())
                J = ours["jac_g"](w, p)[1]
                H = ours["hess_lag"](w, p, 0.7, multipliers)
                scale_j = float(ca.norm_inf(jacobian(w, p)))
                scale_h = float(ca.norm_inf(hessian(w, p, 0.7, multipliers)))
                self.assertLessEqual(float(ca.norm_inf(J - jacobian(w, p))), 1e-13 * scale_j)
                self.assertLessEqual(float(ca.norm_inf(H - hessian(w, p, 0.7, multipliers))), 1e-13 * scale_h)

    def test_the_shift(self) -> None:
        # w = [x0, u0, x1, u1, x2] with 2n = 2, m = 1: x_k <- x_(k+1), u_k <- u_(k+1), the last repeated
        w = np.array([0.0, 0.1, 10.0, 1.0, 1.1, 11.0, 2.0, 2.1])
        np.testing.assert_array_equal(optimize.shifted(w, 3), [1.0, 1.1, 11.0, 2.0, 2.1, 11.0, 2.0, 2.1])
        # multipliers: blocks of 2 up to `end`, the rest in place
        lam = np.array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0])
        np.testing.assert_array_equal(optimize.shifted(lam, 2, 6), [3.0, 4.0, 5.0, 6.0, 5.0, 6.0, 7.0, 8.0])


class Registry(unittest.TestCase):
    def test_gains_as_a_function_and_a_table_are_checked(self) -> None:
        with tempfile.TemporaryDirectory() as directory:
            folder = Path(directory)
            (folder / "bad.py").write_text(
                'LAWS = {"a": {"gains": (), "law": print, "table": ("gains", print)}}\n', encoding="utf-8"
            )
            (folder / "good.py").write_text(
                textwrap.dedent('''\
                    def names(ctx):
                        """k_<coordinate> (one per coordinate)"""
                        return tuple("k_" + c for c in ctx.model.coordinates)


                    def law(ctx):
                        return [sum(ctx.gains[f"k_{c}"] * ctx.coordinate(c) for c in ctx.model.coordinates)]


                    LAWS = {"per_coordinate": {"gains": names, "law": law}}
                    '''),
                encoding="utf-8",
            )
            registry = simulate.Registry(folder)
            self.assertEqual(len(registry.problems), 1)
            self.assertIn('["table"] must be (name, read)', registry.problems[0])
            law = registry.laws["per_coordinate"]
            self.assertEqual(law.describe_gains(), "k_<coordinate> (one per coordinate)")
            path = folder / "s.toml"
            text = (
                'title = "t"\nmodel = "pendulum_moving_attachment"\n[controller]\nlaw = "per_coordinate"\n'
                "gains = { k_x0 = 2.0, k_theta = 3.0 }\n" + SOURCE + SIMULATION
            )
            path.write_text(text, encoding="utf-8")
            scenario = simulate.read_scenario(path, registry)
            assert scenario.controller is not None
            self.assertEqual(list(scenario.controller.gains), ["k_x0", "k_theta"])
            path.write_text(text.replace("k_theta", "k_phi"), encoding="utf-8")
            with self.assertRaises(simulate.ScenarioError) as caught:
                simulate.read_scenario(path, registry)
            self.assertIn("`k_phi` is not a gain of law per_coordinate (k_x0, k_theta;", str(caught.exception))


class NumericLaws(unittest.TestCase):
    """A law may give a numeric law of the samples instead of expressions."""

    MODULE = textwrap.dedent('''\
        class Counter:
            """u = (k t + q[0], c) at the k-th sample of a run (k from 0)."""

            def __init__(self, c):
                self.c, self.k = c, 0

            def reset(self):
                self.k = 0

            def __call__(self, t, q, qd):
                self.k += 1
                return [(self.k - 1) * t + q[0], self.c]


        def law(ctx):
            return Counter(ctx.gains["c"])


        LAWS = {"counter": {"gains": ("c",), "law": law}}
        ''')

    def test_a_numeric_law_is_sampled_held_and_saturated(self) -> None:
        with tempfile.TemporaryDirectory() as directory:
            folder = Path(directory)
            (folder / "counting.py").write_text(self.MODULE, encoding="utf-8")
            registry = simulate.Registry(folder)
            self.assertEqual(registry.problems, [])
            text = (
                'title = "t"\nmodel = "overhead_crane_3d"\n[controller]\nlaw = "counter"\nsample_time = 0.25\n'
                "gains = { c = 7.0 }\nsaturation = { y = 5.0 }\n" + SOURCE + SIMULATION
            )
            path = folder / "s.toml"
            path.write_text(text, encoding="utf-8")
            scenario = simulate.read_scenario(path, registry)
            simulator = simulate.Simulator(scenario)
            for _ in range(2):  # a second run starts the law afresh
                run = simulator.run()
                self.assertEqual(run.t, [0.0, 0.25, 0.5, 0.75, 1.0])
                # the sample at t, the k-th, gives k t + x(t); the y input saturated at 5
                expected = [k * t + q[0] for k, (t, q) in enumerate(zip(run.t[:4], run.q[:4]))]
                self.assertEqual([u[0] for u in run.u], [*expected, expected[-1]])
                self.assertEqual([u[1] for u in run.u], [5.0] * 5)
            with self.assertRaises(simulate.ScenarioError) as caught:
                simulate.build_law(scenario)
            self.assertIn(
                "law counter is computed numerically at each sample; it has no expression", str(caught.exception)
            )
            path.write_text(text.replace("sample_time = 0.25", "sample_time = 0.0"), encoding="utf-8")
            with self.assertRaises(simulate.ScenarioError) as caught:
                simulate.Simulator(simulate.read_scenario(path, registry))
            message = str(caught.exception)
            self.assertTrue(message.startswith(f"{crosscheck.show(path)}:4:7: "), message)
            self.assertIn("is computed numerically at each sample: it needs controller.sample_time > 0", message)


class ProblemFiles(unittest.TestCase):
    def test_the_solver_section_takes_the_hessian(self) -> None:
        text = (optimize.OCP_DIR / "overhead_crane_3d_laus_move.toml").read_text(encoding="utf-8")
        with tempfile.TemporaryDirectory() as directory:
            path = Path(directory) / "p.toml"
            for hessian, ok in (('"exact"', True), ('"gauss-newton"', True), ('"bfgs"', False)):
                body = text.split("[solver]")[0] + f"[solver]\nhessian = {hessian}\n"
                path.write_text(body, encoding="utf-8")
                if ok:
                    optimize.read_problem(path)
                    continue
                with self.assertRaises(simulate.ScenarioError) as caught:
                    optimize.read_problem(path)
                self.assertIn("solver.hessian = 'bfgs' must be one of 'gauss-newton', 'exact'", str(caught.exception))


if __name__ == "__main__":
    unittest.main()
