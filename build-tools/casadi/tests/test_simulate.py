"""Tests of simulate.py against answers that do not come from it.

Run from the repository root, with the package installed (python3 -m pip install -e
'build-tools/casadi[dev]'), with
    python3 -m pytest build-tools/casadi/tests/test_simulate.py
or with every test of the package: python3 -m pytest build-tools/casadi
"""

import contextlib
import io
import json
import math
import tempfile
import textwrap
import unittest
from pathlib import Path

import casadi as ca
import numpy as np
import scipy.special
from scipy.integrate import cumulative_simpson

from crane_casadi import crosscheck, simulate

MODELS = sorted(simulate.MODELS_DIR.glob("*.toml"))

# The laws most tests run, as a controller module of their own, so that those tests do not
# depend on the papers' laws; class Vrabel below runs a real one.
TEST_LAWS = '''
import casadi as ca


def pd(ctx):
    """u = k_p (target - q) - k_d qd on every actuated coordinate."""
    k_p, k_d = ctx.gains["k_p"], ctx.gains["k_d"]
    return [k_p * (ctx.target[c] - ctx.coordinate(c)) - k_d * ctx.velocity(c) for c in ctx.actuated]


def echo(ctx):
    """Each input is eps times one measured coordinate: u_i = eps q_(source_i)."""
    eps = ctx.gains["eps"]
    return [eps * ctx.coordinate("x"), eps * ctx.coordinate("alpha")]


def believed_mass(ctx):
    """A constant input equal to the mass the law believes, and a clock."""
    return [ctx.params["m"] + 0 * ctx.t]


def clock(ctx):
    return [ctx.t]


def ramp(ctx):
    """u_k = c (k + 1) on plant input k, whatever the plant's inputs are."""
    return [ctx.gains["c"] * (k + 1) for k in range(len(ctx.inputs))]


LAWS = {
    "test_pd": {"gains": ("k_p", "k_d"), "law": pd},
    "test_echo": {"gains": ("eps",), "law": echo},
    "test_believed": {"gains": (), "law": believed_mass},
    "test_clock": {"gains": (), "law": clock},
    "test_ramp": {"gains": ("c",), "law": ramp},
}
'''


SOURCE = '\n[source]\npaper = "none"\nsection = "none"\nfigure = "none"\n'


def simulation_table(
    duration: float = 2.0, output_step: float = 0.01, rtol: float = 1e-10, atol: float = 1e-12, extra: str = ""
) -> str:
    return textwrap.dedent(f"""\
        [simulation]
        duration = {duration!r}
        integrator = "dopri5"
        rtol = {rtol!r}
        atol = {atol!r}
        output_step = {output_step!r}
        {extra}""")


class Case(unittest.TestCase):
    def setUp(self) -> None:
        self._dir = tempfile.TemporaryDirectory()
        self.dir = Path(self._dir.name)
        controllers = self.dir / "controllers"
        controllers.mkdir()
        (controllers / "test_laws.py").write_text(TEST_LAWS, encoding="utf-8")
        self.registry = simulate.Registry(controllers)
        self.assertEqual(self.registry.problems, [])

    def tearDown(self) -> None:
        self._dir.cleanup()

    def scenario_file(self, text: str, name: str = "scenario.toml") -> Path:
        """The scenario with a [source] table added at its end, where it moves no line."""
        path = self.dir / name
        path.write_text(textwrap.dedent(text) + SOURCE, encoding="utf-8")
        return path

    def read(self, text: str, name: str = "scenario.toml") -> simulate.Scenario:
        return simulate.read_scenario(self.scenario_file(text, name), self.registry)

    def run_text(self, text: str) -> tuple[simulate.Scenario, simulate.Trajectory]:
        scenario = self.read(text)
        return scenario, simulate.simulate(scenario)

    def assertError(self, text: str, line: int, col: int, *fragments: str) -> None:
        path = self.scenario_file(text)
        with self.assertRaises(simulate.ScenarioError) as caught:
            simulate.read_scenario(path, self.registry)
        message = str(caught.exception)
        self.assertTrue(message.startswith(f"{crosscheck.show(path)}:{line}:{col}: "), message)
        for fragment in fragments:
            self.assertIn(fragment, message)


class SimplePendulum(Case):
    """models/simple_pendulum.toml: m = 1 kg, L = 1 m, g = 9.81 m/s^2, I = m L^2."""

    omega = math.sqrt(9.81)

    def test_small_amplitude_is_harmonic(self) -> None:
        theta0, duration = 0.01, 10.0
        _, run = self.run_text(
            f"""\
            title = "small oscillation"
            model = "simple_pendulum"
            [initial]
            q = {{ theta = {theta0!r} }}
            """
            + simulation_table(duration)
        )
        self.assertEqual(len(run.t), 1001)
        self.assertIsNone(run.stopped)
        # sin(theta) = theta - theta^3/6 lowers the frequency by theta0^2/16 (the period grows by
        # theta0^2/16) and adds a third harmonic of amplitude theta0^3/192; the phase error grows
        # linearly in time.
        bound = theta0 * (theta0**2 / 16 * self.omega * duration + theta0**2 / 192) * 1.2
        worst = max(abs(q[0] - theta0 * math.cos(self.omega * t)) for t, q in zip(run.t, run.q))
        self.assertLess(worst, bound)
        # ... and it is that effect, not a looser one: the error reaches most of the bound.
        self.assertGreater(worst, 0.5 * bound)

    def test_large_amplitude_matches_the_elliptic_solution(self) -> None:
        # Released from rest at theta0: sin(theta/2) = k cd(omega t | k^2), k = sin(theta0/2).
        theta0, rtol = 2.0, 1e-10
        _, run = self.run_text(
            f"""\
            title = "large oscillation"
            model = "simple_pendulum"
            [initial]
            q = {{ theta = {theta0!r} }}
            """
            + simulation_table(10.0, 0.05, rtol, 1e-12)
        )
        k = math.sin(theta0 / 2)
        t = np.array(run.t)
        _sn, cn, dn, _ = scipy.special.ellipj(self.omega * t, k * k)
        exact = 2 * np.arcsin(k * cn / dn)
        error = np.max(np.abs(np.array(run.q)[:, 0] - exact))
        # the global error of a tolerance-controlled run, over about 5 periods
        self.assertLess(error, 1e4 * rtol * theta0)

    def test_disturbance_pulse_gives_the_impulse_over_the_inertia(self) -> None:
        # A short torque pulse on a pendulum at rest: theta_dot = P (end - start) / (m L^2) after
        # it, up to gravity acting on the small angle reached during the pulse. The window edges
        # are off the output grid, so only a split integration puts the pulse where it belongs.
        start, end, torque = 0.5003, 0.5013, 2.0
        _, run = self.run_text(
            f"""\
            title = "pulse"
            model = "simple_pendulum"
            [[disturbance]]
            coordinate = "theta"
            start = {start!r}
            end = {end!r}
            value = {torque!r}
            """
            + simulation_table(0.6, 0.001)
        )
        t = np.array(run.t)
        qd = np.array(run.qd)[:, 0]
        before = t <= 0.5 + 1e-12
        self.assertEqual(np.max(np.abs(qd[before])), 0.0)
        impulse = torque * (end - start)
        after = int(np.searchsorted(t, 0.502 - 1e-9))
        self.assertAlmostEqual(t[after], 0.502)
        # gravity over 1 ms at an angle of about impulse * 1 ms: a relative change of omega^2 (1 ms)^2
        self.assertLess(abs(qd[after] / impulse - 1.0), 1e-4)
        # in the middle of the window it is the ramp P (t - start)
        middle = int(np.searchsorted(t, 0.501 - 1e-9))
        self.assertLess(abs(qd[middle] - torque * (t[middle] - start)) / impulse, 1e-4)

    def test_leaving_the_domain(self) -> None:
        # Over the top: the energy of theta_dot = 7 > 2 omega takes theta past pi = the domain's bound.
        text = """\
            title = "over the top"
            model = "simple_pendulum"
            [initial]
            qd = { theta = 7.0 }
            """
        _, stop = self.run_text(text + simulation_table(2.0, 0.01))
        self.assertIsNotNone(stop.stopped)
        assert stop.stopped is not None
        self.assertEqual(stop.stopped["coordinate"], "theta")
        self.assertGreaterEqual(stop.stopped["value"], math.pi)
        self.assertTrue(all(abs(q[0]) < math.pi for q in stop.q))
        self.assertAlmostEqual(stop.stopped["t"], stop.t[-1] + 0.01)
        _, report = self.run_text(text + simulation_table(2.0, 0.01, extra='on_domain_exit = "report"'))
        self.assertIsNone(report.stopped)
        self.assertEqual(len(report.t), 201)
        self.assertEqual(report.exits, [stop.stopped])
        self.assertEqual(report.q[: len(stop.q)], stop.q)


class Energy(Case):
    def test_open_loop_energy_balance_in_every_model(self) -> None:
        # Open loop is u = 0, but the model's own forces still act (friction, drag, the double
        # pendulum's hoist of eq. (1)): E(t) - E(0) is their work, 0 for a conservative model.
        # The work is integrated from the output samples, fine enough for Simpson's rule to stay
        # below the integration error.
        rtol = 1e-9
        forced = set()
        self.assertTrue(MODELS)
        for path in MODELS:
            with self.subTest(model=path.stem):
                loaded = simulate.load_model_for(path.stem, simulate.MODELS_DIR, {})
                q = []
                for lower, upper, *_ in loaded.bounds:
                    if lower is not None and upper is not None:
                        q.append(lower + 0.55 * (upper - lower))
                    elif lower is not None:
                        q.append(lower + 1.0)
                    elif upper is not None:
                        q.append(upper - 1.0)
                    else:
                        q.append(0.1)
                initial_q = ", ".join(f"{c} = {v!r}" for c, v in zip(loaded.coordinates, q))
                initial_qd = ", ".join(f"{c} = 0.05" for c in loaded.coordinates)
                scenario, run = self.run_text(
                    f"""\
                    title = "energy"
                    model = "{path.stem}"
                    [initial]
                    q = {{ {initial_q} }}
                    qd = {{ {initial_qd} }}
                    """
                    + simulation_table(2.0, 0.001, rtol, rtol * 1e-2)
                )
                # Unactuated booms fall in open loop (the knuckle boom's jib leaves its domain
                # within a second); what was integrated up to the stop still has to conserve energy.
                self.assertGreaterEqual(len(run.t), 500)
                model = loaded.model
                energy = ca.Function("E", [model.q, model.qd, model.p], [model.T, model.V])
                p = [scenario.plant_params[name] for name in model.parameters]
                terms = np.array([[float(v) for v in energy(a, b, p)] for a, b in zip(run.q, run.qd)])
                power = np.sum(np.array(run.qd).T * simulate.plant_forces_along(scenario, run), axis=0)
                # scipy-stubs 1.14.1.6 leave out the scalar `initial` that SciPy documents
                work = cumulative_simpson(power, x=np.array(run.t), initial=0.0)  # type: ignore[call-overload]
                if np.max(np.abs(work)) > 0:
                    forced.add(path.stem)
                total = terms.sum(axis=1) - work
                # Local errors of relative size rtol in the state, over a couple of hundred steps,
                # against the largest energy term (T and V exchange and V has an arbitrary zero).
                scale = np.max(np.abs(terms))
                self.assertLess(np.max(np.abs(total - total[0])), 100 * rtol * scale)
        self.assertLessEqual({"double_pendulum_crane", "overhead_crane_winch"}, forced)


class Errors(Case):
    BASE = 'title = "t"\nmodel = "pendulum_moving_attachment"\n'
    SIM = simulation_table(1.0, 0.1)

    def test_unknown_key(self) -> None:
        self.assertError(
            self.BASE + "[initial]\nq = { x0 = 1.0 }\nqdd = {}\n" + self.SIM, 5, 1, "unknown key `qdd` in [initial]"
        )

    def test_unknown_key_in_an_array_of_tables(self) -> None:
        self.assertError(
            self.BASE
            + textwrap.dedent("""\
            [[disturbance]]
            coordinate = "theta"
            start = 0.1
            end = 0.2
            value = 1.0

            [[disturbance]]
            coordinate = "theta"
            begin = 0.1
            """)
            + self.SIM,
            11,
            1,
            "unknown key `begin` in [disturbance[1]]",
        )

    def test_unknown_law(self) -> None:
        self.assertError(
            self.BASE + '[controller]\nlaw  =  "nobody_pd"\n' + self.SIM, 4, 9, "unknown law `nobody_pd`", "test_pd"
        )

    def test_missing_gain(self) -> None:
        self.assertError(
            self.BASE + '[controller]\nlaw = "test_pd"\ngains = { k_p = 1.0 }\n' + self.SIM,
            5,
            1,
            "law test_pd needs the gain(s) k_d",
            "test_laws.py",
        )

    def test_extra_gain(self) -> None:
        self.assertError(
            self.BASE + '[controller]\nlaw = "test_pd"\ngains = { k_p = 1.0, k_d = 2.0, k_i = 3.0 }\n' + self.SIM,
            5,
            33,
            "`k_i` is not a gain of law test_pd",
        )

    def test_unknown_coordinate_and_parameter(self) -> None:
        self.assertError(
            self.BASE + "[initial]\nq = { x0 = 1.0, phi = 2.0 }\n" + self.SIM,
            4,
            17,
            "`phi` in initial.q is not a coordinate of model pendulum_moving_attachment",
        )
        self.assertError(
            self.BASE + "[parameters]\nm = 2.0\nlength = 3.0\n" + self.SIM,
            5,
            1,
            "`length` in parameters is not a parameter",
        )
        self.assertError(
            self.BASE + '[controller]\nlaw = "test_clock"\nbelieved = { m = 2.0, M = 1.0 }\n' + self.SIM,
            5,
            23,
            "`M` in controller.believed is not a parameter",
        )

    def test_wrong_type_and_range(self) -> None:
        self.assertError(
            self.BASE + self.SIM.replace("duration = 1.0", 'duration = "1 s"'),
            4,
            12,
            "simulation.duration must be a number, not a string",
        )
        self.assertError(self.BASE + self.SIM.replace("rtol = 1e-10", "rtol = -1.0"), 6, 8, "must be > 0.0")

    def test_toml_syntax_error(self) -> None:
        self.assertError(self.BASE + "[initial\n" + self.SIM, 3, 9, "TOML syntax error")

    def test_controller_module_errors_name_the_module(self) -> None:
        folder = self.dir / "broken"
        folder.mkdir()
        (folder / "syntax.py").write_text("LAWS = {\n", encoding="utf-8")
        (folder / "fails.py").write_text("import casadi\n\nraise ValueError('no')\n", encoding="utf-8")
        (folder / "good.py").write_text(TEST_LAWS, encoding="utf-8")
        registry = simulate.Registry(folder)
        self.assertEqual(len(registry.problems), 2)
        self.assertTrue(any(p.startswith(crosscheck.show(folder / "fails.py") + ":3: ") for p in registry.problems))
        self.assertIn("test_pd", registry.laws)


class Noise(Case):
    @staticmethod
    def splitmix64(seed: int, count: int) -> list[int]:
        """docs/scenarios.md's generator, written out with Python ints."""
        mask = 2**64 - 1
        state, out = seed, []
        for _ in range(count):
            state = (state + 0x9E3779B97F4A7C15) % 2**64
            z = state
            z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & mask
            z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & mask
            out.append(z ^ (z >> 31))
        return out

    def test_splitmix64_of_seed_1(self) -> None:
        expected = self.splitmix64(1, 6)
        # The first output for seed 1 as published with the reference implementation's test vectors.
        self.assertEqual(expected[0], 0x910A2DEC89025CC1)
        generator = simulate.SplitMix64(1)
        self.assertEqual([generator.next() for _ in range(6)], expected)

    def test_normal_draws(self) -> None:
        words = self.splitmix64(7, 8)
        expected = []
        for a, b in zip(words[0::2], words[1::2]):
            u1 = (a // 2**11 + 1) / 2**53
            u2 = (b // 2**11) / 2**53
            expected.append(math.sqrt(-2 * math.log(u1)) * math.cos(2 * math.pi * u2))
        generator = simulate.SplitMix64(7)
        self.assertEqual([generator.normal() for _ in range(4)], expected)

    def test_draws_per_sample_in_coordinate_order(self) -> None:
        # u_x = eps x_measured, u_y = eps alpha_measured: each input gives back its coordinate's draw;
        # beta, with a std of 0, draws nothing.
        eps, std_x, std_alpha, sample = 1e-3, 0.1, 0.01, 0.02
        _, run = self.run_text(
            f"""\
            title = "noise"
            model = "overhead_crane_3d"
            [controller]
            law = "test_echo"
            sample_time = {sample!r}
            gains = {{ eps = {eps!r} }}
            [noise]
            std = {{ alpha = {std_alpha!r}, beta = 0.0, x = {std_x!r} }}
            seed = 1
            """
            + simulation_table(0.2, 0.02)
        )
        words = self.splitmix64(1, 4 * len(run.t))
        normals = []
        for a, b in zip(words[0::2], words[1::2]):
            normals.append(
                math.sqrt(-2 * math.log((a // 2**11 + 1) / 2**53)) * math.cos(2 * math.pi * (b // 2**11) / 2**53)
            )
        # the samples are at 0, 0.02, ..., 0.18: not at the end, where the last input is held
        self.assertEqual(run.u[-1], run.u[-2])
        for k, (q, u) in enumerate(zip(run.q[:-1], run.u[:-1])):
            self.assertAlmostEqual((u[0] / eps - q[0]) / std_x, normals[2 * k], places=6)
            self.assertAlmostEqual((u[1] / eps - q[2]) / std_alpha, normals[2 * k + 1], places=6)


class Laws(Case):
    def test_continuous_pd_with_saturation(self) -> None:
        limit = 5.0
        _, run = self.run_text(
            f"""\
            title = "pd"
            model = "pendulum_moving_attachment"
            [target]
            q = {{ x0 = 1.0 }}
            [controller]
            law = "test_pd"
            gains = {{ k_p = 40.0, k_d = 30.0 }}
            saturation = {{ x0 = {limit!r} }}
            """
            + simulation_table(20.0, 0.05, 1e-9, 1e-11)
        )
        for q, qd, u in zip(run.q, run.qd, run.u):
            self.assertEqual(u[0], max(-limit, min(limit, 40.0 * (1.0 - q[0]) - 30.0 * qd[0])))
        self.assertEqual(run.u[0][0], limit)
        self.assertAlmostEqual(run.q[-1][0], 1.0, places=3)

    def test_sampled_law_holds_its_input(self) -> None:
        # u = t sampled every 0.05 s and read every 0.01 s: the staircase of the sample instants.
        _, run = self.run_text(
            """\
            title = "hold"
            model = "pendulum_moving_attachment"
            [controller]
            law = "test_clock"
            sample_time = 0.05
            """
            + simulation_table(0.5, 0.01, 1e-9, 1e-11)
        )
        for t, u in zip(run.t, run.u):
            last_sample = min(math.floor(t / 0.05 + 1e-9), 9)  # none at the end, t = 0.5
            self.assertAlmostEqual(u[0], 0.05 * last_sample, places=12)
        # The cart under a force ramped in steps of 0.05 N every 0.05 s: x0'' = (u - m g theta
        # - ...) / m0, so at first x0 follows the integral of the staircase over m0.
        self.assertGreater(run.q[-1][0], 0.0)

    def test_believed_parameters_reach_the_law_only(self) -> None:
        scenario, run = self.run_text(
            """\
            title = "believed"
            model = "pendulum_moving_attachment"
            [parameters]
            m = 3.0
            [controller]
            law = "test_believed"
            believed = { m = 2.5 }
            """
            + simulation_table(0.1, 0.05)
        )
        self.assertEqual([u[0] for u in run.u], [2.5] * 3)
        self.assertEqual(scenario.plant_params["m"], 3.0)

    def test_linearization_and_equilibrium_input(self) -> None:
        # Pendulum on a cart, linearized at rest: x0'' = (u - m g theta) / m0 and
        # theta'' = (x0'' - g theta) / L (m0 = 10, m = 1, L = 1, g = 9.81).
        scenario = self.read('title = "t"\nmodel = "pendulum_moving_attachment"\n' + simulation_table(1.0, 0.1))
        ctx = simulate.Context(scenario.model, scenario.plant_params, scenario.target, {}, ca.SX.sym("t"))
        A, B = ctx.linearization({})
        g, m0, m, L = 9.81, 10.0, 1.0, 1.0
        expected_A = [
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
            [0.0, -m * g / m0, 0.0, 0.0],
            [0.0, -(m * g / m0 + g) / L, 0.0, 0.0],
        ]
        np.testing.assert_allclose(A, expected_A, atol=1e-12)
        np.testing.assert_allclose(B, [[0.0], [0.0], [1 / m0], [1 / (m0 * L)]], atol=1e-12)
        # With a hoist, gravity pulls on the rope: V = -m g L cos(theta) is held by u_L = dV/dL;
        # dV/dtheta cannot be held by the inputs (x0, L) at all.
        scenario = self.read(
            'title = "t"\nmodel = "pendulum_varying_rope"\n[initial]\nq = { L = 1.0 }\n' + simulation_table(1.0, 0.1)
        )
        ctx = simulate.Context(scenario.model, scenario.plant_params, scenario.target, {}, ca.SX.sym("t"))
        np.testing.assert_allclose(
            ctx.equilibrium_input({"L": 2.0, "theta": 0.3}), [0.0, -1.0 * 9.81 * math.cos(0.3)], atol=1e-12
        )
        with self.assertRaises(ValueError):
            ctx.linearization({"l": 1.0})


def claim_table(signal: str, metric: str = "final", paper: float = 0.0, tolerance: float = 1.0) -> str:
    return textwrap.dedent(f"""\
        [[claims]]
        text = "t"
        where = "w"
        metric = "{metric}"
        signal = "{signal}"
        paper = {paper!r}
        tolerance = {tolerance!r}
        why = "y"
        verdict = "agrees"
        """)


def eq_1_hoist_force(params: dict[str, float], theta1: float, theta2: float, u2: float) -> tuple[float, float]:
    """F_l1 of Vrabel's eq. (1), with Gamma and Theta_l1 factored by hand from the printed bracket."""
    M, m_h, m_p, I_h, I_p, l2, g = (params[k] for k in ("M", "m_h", "m_p", "I_h", "I_p", "l2", "g"))
    c1 = math.cos(theta1)
    gamma = (
        g
        * I_h
        * (
            2 * I_p * (m_h + m_p) * (M + m_h + m_p) * c1
            + 2 * l2**2 * m_h * m_p * (m_h + m_p) * c1
            + 2 * M * l2**2 * m_h * m_p * c1
            + M * l2**2 * m_p**2 * (c1 + math.cos(theta1 - 2 * theta2))
        )
    )
    theta_l1 = I_h * (
        2 * I_p * (M + m_h + m_p)
        + 2 * l2**2 * m_h * m_p
        + 2 * M * l2**2 * m_p
        + l2**2 * m_p**2 * (1 - math.cos(2 * theta2))
    )
    return (u2 - gamma) / theta_l1, theta_l1


class PlantInputs(Case):
    """The plant's inputs: the model's own, then a unit force per coordinate of `actuated`."""

    CRANE = 'title = "t"\nmodel = "double_pendulum_crane"\n'
    CART = 'title = "t"\nmodel = "pendulum_moving_attachment"\n'
    SIM = simulation_table(1.0, 0.1)

    def context(self, scenario: simulate.Scenario) -> simulate.Context:
        return simulate.Context(scenario.model, scenario.plant_params, scenario.target, {}, ca.SX.sym("t"))

    def test_model_inputs_come_first_then_the_extra_actuators(self) -> None:
        scenario = self.read(self.CRANE + 'actuated = ["theta2"]\n' + self.SIM)
        self.assertEqual(scenario.model.input_names, ["F_z", "u2", "F_theta1", "theta2"])
        ctx = self.context(scenario)
        self.assertEqual(ctx.inputs, ["F_z", "u2", "F_theta1", "theta2"])
        q = [0.3, 1.2, 0.1, -0.2]
        B = np.array(ca.Function("B", [ctx.q], [ctx.B])(q).full())
        _, theta_l1 = eq_1_hoist_force(scenario.plant_params, q[2], q[3], 0.0)
        expected = np.zeros((4, 4))
        expected[0, 0], expected[1, 1], expected[2, 2], expected[3, 3] = 1.0, 1.0 / theta_l1, 1.0, 1.0
        np.testing.assert_allclose(B, expected, rtol=1e-14, atol=0)
        # u2 scales the hoist force by 1/Theta_l1(theta2): no force on one coordinate with unit gain
        with self.assertRaises(ValueError) as caught:
            _ = ctx.actuated
        self.assertIn("`u2`", str(caught.exception))
        knuckle = self.read('title = "t"\nmodel = "knuckle_boom_crane"\n[initial]\nq = { d = 2.0 }\n' + self.SIM)
        self.assertEqual(self.context(knuckle).actuated, ["alpha", "beta", "gamma", "d"])
        self.assertEqual(knuckle.model.input_names, ["u1", "u2", "u3", "u4"])

    def test_an_extra_actuator_is_a_unit_force_on_its_coordinate(self) -> None:
        # x0 is the shorthand's input; a torque 2c on theta added as an actuator moves the cart and
        # the pendulum as the same torque given as a disturbance does.
        c = 0.5
        law = f'[controller]\nlaw = "test_ramp"\ngains = {{ c = {c!r} }}\n'
        sim = simulation_table(2.0, 0.05, 1e-10, 1e-12)
        scenario, actuated = self.run_text(self.CART + 'actuated = ["theta"]\n' + law + sim)
        self.assertEqual(scenario.model.input_names, ["x0", "theta"])
        self.assertEqual(actuated.u, [[c, 2 * c]] * len(actuated.t))
        pulse = f'[[disturbance]]\ncoordinate = "theta"\nstart = 0.0\nend = 10.0\nvalue = {2 * c!r}\n'
        _, disturbed = self.run_text(self.CART + law + pulse + sim)
        self.assertEqual(disturbed.u, [[c]] * len(disturbed.t))
        self.assertGreater(abs(actuated.q[-1][1]), 1e-3)
        np.testing.assert_allclose(actuated.q, disturbed.q, rtol=1e-8, atol=1e-10)
        np.testing.assert_allclose(actuated.qd, disturbed.qd, rtol=1e-8, atol=1e-10)

    def test_errors_of_actuated(self) -> None:
        self.assertError(
            self.CRANE + 'actuated = ["theta2", "theta2"]\n' + self.SIM, 3, 23, "`theta2` is listed twice in actuated"
        )
        self.assertError(
            self.CRANE + 'actuated = ["theta2", "z"]\n' + self.SIM,
            3,
            23,
            "`z` in actuated is already driven alone, with unit gain, by the input `F_z`",
        )
        self.assertError(
            self.CART + 'actuated = ["x0"]\n' + self.SIM,
            3,
            13,
            "`x0` in actuated is already driven alone, with unit gain, by the input `x0`",
        )
        self.assertError(
            self.CRANE + 'actuated = ["phi"]\n' + self.SIM,
            3,
            13,
            "`phi` in actuated is not a coordinate of model double_pendulum_crane",
        )
        self.assertError(
            self.CRANE + 'actuated = "theta2"\n' + self.SIM, 3, 12, "actuated must be an array of coordinate names"
        )

    def test_saturation_and_signals_name_the_plant_inputs(self) -> None:
        law = '[controller]\nlaw = "test_ramp"\ngains = { c = 1.0 }\n'
        scenario = self.read(
            self.CRANE + 'actuated = ["theta2"]\n' + law + "saturation = { u2 = 1.5, theta2 = 2.5 }\n" + self.SIM
        )
        assert scenario.controller is not None
        self.assertEqual(scenario.controller.saturation, {1: 1.5, 3: 2.5})
        self.assertError(
            self.CRANE + law + "saturation = { l1 = 1.0 }\n" + self.SIM,
            6,
            16,
            "`l1` in controller.saturation is not an input of this plant",
        )
        self.assertError(
            self.CRANE + self.SIM + claim_table("u.l1"),
            13,
            10,
            "signal `u.l1` is not a coordinate",
            "F_z, u2, F_theta1",
            "`tau.<coordinate>`",
        )
        self.assertError(self.CRANE + self.SIM + claim_table("tau.u2"), 13, 10, "signal `tau.u2` is not")
        for signal in ("u.u2", "tau.l1", "u.F_z"):
            self.assertEqual(self.read(self.CRANE + self.SIM + claim_table(signal)).claims[0].signal, signal)

    def test_the_law_returns_one_entry_per_plant_input(self) -> None:
        path = self.scenario_file(self.CRANE + 'actuated = ["theta2"]\n[controller]\nlaw = "test_clock"\n' + self.SIM)
        with self.assertRaises(simulate.ScenarioError) as caught:
            simulate.build_law(simulate.read_scenario(path, self.registry))
        message = str(caught.exception)
        self.assertTrue(message.startswith(f"{crosscheck.show(path)}:5:7: "), message)
        self.assertIn(
            "must return a list of 4 expression(s), one per input of the plant (F_z, u2, F_theta1, theta2)", message
        )


class GeneralizedForceSignal(Case):
    def test_tau_is_the_plant_force_at_each_sample(self) -> None:
        scenario, run = self.run_text(
            """\
            title = "pd"
            model = "pendulum_moving_attachment"
            [initial]
            q = { theta = 0.2 }
            [target]
            q = { x0 = 1.0 }
            [controller]
            law = "test_pd"
            gains = { k_p = 40.0, k_d = 30.0 }
            [[disturbance]]
            coordinate = "theta"
            start = 0.0
            end = 10.0
            value = 3.0
            """
            + simulation_table(2.0, 0.05, 1e-9, 1e-11)
            + claim_table("tau.x0")
            + claim_table("tau.theta", "max_abs")
            + claim_table("tau.x0", "min")
        )
        tau = simulate.plant_forces_along(scenario, run)
        self.assertEqual(tau.shape, (2, len(run.t)))
        # x0 is the shorthand's input, tau = u on it; theta is unforced, the disturbance not counted
        self.assertEqual(list(tau[0]), [u[0] for u in run.u])
        self.assertEqual(list(tau[1]), [0.0] * len(run.t))
        final, largest, smallest = (simulate.claim_value(scenario, run, claim) for claim in scenario.claims)
        self.assertEqual(final, run.u[-1][0])
        self.assertEqual(largest, 0.0)
        self.assertEqual(smallest, min(u[0] for u in run.u))
        self.assertLess(smallest, 0.0)

    def test_tau_of_a_model_without_inputs(self) -> None:
        scenario, run = self.run_text(
            'title = "t"\nmodel = "simple_pendulum"\n[initial]\nq = { theta = 0.5 }\n'
            + simulation_table(0.5, 0.1)
            + claim_table("tau.theta", "max_abs")
        )
        self.assertEqual(run.u, [[]] * 6)
        self.assertEqual(simulate.claim_value(scenario, run, scenario.claims[0]), 0.0)

    def test_the_double_pendulum_hoist_force_is_eq_1(self) -> None:
        c = 0.01
        scenario, run = self.run_text(
            f"""\
            title = "hoist"
            model = "double_pendulum_crane"
            actuated = ["theta2"]
            [initial]
            q = {{ l1 = 1.0, theta1 = 0.1, theta2 = -0.2 }}
            [controller]
            law = "test_ramp"
            gains = {{ c = {c!r} }}
            """
            + simulation_table(0.5, 0.05, 1e-9, 1e-11)
            + claim_table("tau.l1")
        )
        self.assertEqual(run.u[0], [c, 2 * c, 3 * c, 4 * c])
        tau = simulate.plant_forces_along(scenario, run)
        self.assertNotEqual(run.q[-1][2:], [0.1, -0.2])
        for k in (0, 5, len(run.t) - 1):
            with self.subTest(sample=k):
                _, _, theta1, theta2 = run.q[k]
                expected, _ = eq_1_hoist_force(scenario.plant_params, theta1, theta2, run.u[k][1])
                self.assertAlmostEqual(tau[1, k], expected, delta=1e-13 * abs(expected))
                self.assertEqual([tau[0, k], tau[2, k], tau[3, k]], [c, 3 * c, 4 * c])
        self.assertEqual(simulate.claim_value(scenario, run, scenario.claims[0]), tau[1, -1])
        # u2 enters with the gain 1/Theta_l1; a u2 far from the run's shows it
        forces = simulate.plant_force_function(scenario)
        q, qd, u = [0.3, 0.8, -0.4, 0.25], [0.1, -0.2, 0.3, -0.4], [1.0, 40.0, 2.0, 3.0]
        expected, _ = eq_1_hoist_force(scenario.plant_params, q[2], q[3], u[1])
        value = np.array(forces(q, qd, u).full()).ravel()
        np.testing.assert_allclose(value, [1.0, expected, 2.0, 3.0], rtol=1e-14)
        # at x = 0 with u2 = 0 the hoist holds hook and payload (Remark 4.1)
        rest = np.array(forces([0.0] * 4, [0.0] * 4, [0.0] * 4).full()).ravel()
        p = scenario.plant_params
        self.assertAlmostEqual(rest[1], -p["g"] * (p["m_h"] + p["m_p"]), places=12)

    def test_double_pendulum_design_point(self) -> None:
        # G(0) = tau_plant(0, 0, 0): the input holding x = 0 is u = 0, and the linearization's input
        # columns are M^-1 times the plant's B, u2 with the gain 1/Theta_l1(0).
        scenario = self.read('title = "t"\nmodel = "double_pendulum_crane"\n' + simulation_table(1.0, 0.1))
        ctx = simulate.Context(scenario.model, scenario.plant_params, scenario.target, {}, ca.SX.sym("t"))
        np.testing.assert_allclose(ctx.equilibrium_input({}), [0.0, 0.0, 0.0], atol=1e-12)
        _, B = ctx.linearization({})
        M = np.array(ca.Function("M", [ctx.q], [ctx.M])([0.0] * 4).full())
        _, theta_l1 = eq_1_hoist_force(scenario.plant_params, 0.0, 0.0, 0.0)
        input_map = np.zeros((4, 3))
        input_map[0, 0], input_map[1, 1], input_map[2, 2] = 1.0, 1.0 / theta_l1, 1.0
        np.testing.assert_allclose(
            B, np.vstack([np.zeros((4, 3)), np.linalg.solve(M, input_map)]), rtol=1e-12, atol=1e-15
        )


class Vrabel(unittest.TestCase):
    """controllers/vrabel.py on scenarios/double_pendulum_crane_vrabel_fig6.toml: u = -K^ x as is."""

    PATH = simulate.SCENARIOS_DIR / "double_pendulum_crane_vrabel_fig6.toml"

    def setUp(self) -> None:
        self.registry = simulate.Registry()
        self.assertNotIn("vrabel.py", " ".join(self.registry.problems))

    def test_section5_drives_the_plant_inputs_with_minus_k_x(self) -> None:
        scenario = simulate.read_scenario(self.PATH, self.registry)
        self.assertEqual(scenario.model.input_names, ["F_z", "u2", "F_theta1", "theta2"])
        _, _, law = simulate.build_law(scenario)
        assert scenario.controller is not None
        gains = scenario.controller.gains
        q, qd = [0.1, 0.2, 0.03, -0.04], [0.5, -0.6, 0.07, 0.08]
        x = q + qd
        expected = [-sum(gains[f"Khat{i}{j}"] * x[j - 1] for j in range(1, 9)) for i in range(1, 5)]
        np.testing.assert_allclose(np.array(law(0.0, q, qd).full()).ravel(), expected, rtol=1e-14)

    def test_section5_refuses_a_plant_without_theta2(self) -> None:
        with tempfile.TemporaryDirectory() as folder:
            path = Path(folder) / "no_theta2.toml"
            # without its claims, which name the input u.theta2 the plant would not have
            text = self.PATH.read_text(encoding="utf-8").split("[[claims]]")[0]
            self.assertIn('actuated = ["theta2"]', text)
            path.write_text(text.replace('actuated = ["theta2"]', ""), encoding="utf-8")
            scenario = simulate.read_scenario(path, self.registry)
            self.assertEqual(scenario.model.input_names, ["F_z", "u2", "F_theta1"])
            with self.assertRaises(simulate.ScenarioError) as caught:
                simulate.build_law(scenario)
        message = str(caught.exception)
        self.assertIn("vrabel_section5: written for the inputs F_z, u2, F_theta1, theta2", message)
        self.assertIn('`actuated = ["theta2"]`', message)


class Fixtures(Case):
    def test_write_check_stale_missing_orphaned(self) -> None:
        scenarios = self.dir / "scenarios"
        scenarios.mkdir()
        (scenarios / "swing.toml").write_text(
            textwrap.dedent("""\
            title = "swing"
            model = "simple_pendulum"
            [initial]
            q = { theta = 0.3 }
            [controller]
            law = "test_clock"
            """)
            + simulation_table(0.5, 0.1, 1e-8, 1e-10)
            + SOURCE,
            encoding="utf-8",
        )
        out = self.dir / "fixtures"
        controllers = self.dir / "controllers"
        arguments = ["--out", str(out), "--controllers", str(controllers)]
        original = simulate.SCENARIOS_DIR
        simulate.SCENARIOS_DIR = scenarios
        try:

            def run(*extra: str) -> tuple[int, str]:
                with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()) as err:
                    status = simulate.main([*extra, *arguments])
                return status, err.getvalue()

            self.assertEqual(run()[0], 2)  # test_clock on a model without inputs: one input too many
            (scenarios / "swing.toml").write_text(
                (scenarios / "swing.toml").read_text().replace('[controller]\nlaw = "test_clock"\n', "")
            )
            self.assertEqual(run(), (0, ""))
            fixture = json.loads((out / "swing.json").read_text())
            self.assertEqual(
                list(fixture), ["scenario", "model", "integrator", "rtol", "atol", "t", "q", "qd", "u", "stopped"]
            )
            self.assertEqual(fixture["t"], [0.0, 0.1, 0.2, 0.30000000000000004, 0.4, 0.5])
            self.assertEqual(fixture["u"], [[]] * 6)
            self.assertEqual(run("--check")[0], 0)

            # beyond what another CPU's BLAS may move a trajectory (TRAJECTORY_CHECK_TOLERANCE)
            fixture["q"][3][0] *= 1 + 10 * simulate.TRAJECTORY_CHECK_TOLERANCE
            (out / "swing.json").write_text(json.dumps(fixture))
            status, err = run("--check")
            self.assertEqual(status, 1)
            self.assertIn("stale: ", err)
            self.assertIn("swing.json", err)

            (out / "swing.json").unlink()
            status, err = run("--check")
            self.assertEqual(status, 1)
            self.assertIn("missing: ", err)

            run()
            (out / "gone.json").write_text("{}")
            status, err = run("--check")
            self.assertEqual(status, 1)
            self.assertIn("orphaned: ", err)
            self.assertIn("gone.json", err)
            # with file arguments only those are checked
            self.assertEqual(run("--check", str(scenarios / "swing.toml"))[0], 0)
        finally:
            simulate.SCENARIOS_DIR = original

    def test_round_trip_of_floats(self) -> None:
        text = simulate.render({"t": [0.1, 1 / 3], "q": [[1e-300, -2.5e17]], "stopped": None})
        self.assertEqual(json.loads(text), {"t": [0.1, 1 / 3], "q": [[1e-300, -2.5e17]], "stopped": None})


class Domains(unittest.TestCase):
    def test_closed_bounds_belong_to_the_domain(self) -> None:
        bifilar = simulate.load_model_for("bifilar_crane_payload", simulate.MODELS_DIR, {})
        phi = bifilar.bounds[bifilar.coordinates.index("phi")]  # abs(phi) <= pi/6
        self.assertTrue(simulate.inside(math.pi / 6, phi))
        self.assertFalse(simulate.inside(math.nextafter(math.pi / 6, 1), phi))
        crane = simulate.load_model_for("double_pendulum_crane", simulate.MODELS_DIR, {})
        l1 = crane.bounds[crane.coordinates.index("l1")]  # l1 >= 0
        self.assertTrue(simulate.inside(0.0, l1))
        self.assertFalse(simulate.inside(-1e-300, l1))
        pendulum = simulate.load_model_for("simple_pendulum", simulate.MODELS_DIR, {})
        self.assertFalse(simulate.inside(math.pi, pendulum.bounds[0]))  # abs(theta) < pi
        self.assertFalse(simulate.inside(math.nan, pendulum.bounds[0]))


class Positions(unittest.TestCase):
    def test_keys_and_values_of_every_kind(self) -> None:
        text = textwrap.dedent("""\
            a = 1 # comment with = and [x]
            s = \"\"\"multi
            line = not a key\"\"\"
            [t]
            inline = { k = 'v', "quoted key" = [1, 2] }
            [[arr]]
            x = 1
            [[arr]]
            x = 2
            """)
        positions = simulate.Positions(text)
        self.assertEqual(positions.key(("a",)), (1, 1))
        self.assertNotIn(("line",), positions.keys)
        self.assertEqual(positions.key(("t", "inline", "k")), (5, 12))
        self.assertEqual(positions.value(("t", "inline", "quoted key", 1)), (5, 40))
        self.assertEqual(positions.key(("arr", 1, "x")), (9, 1))
        self.assertEqual(positions.key(("arr", 1)), (8, 1))
        self.assertEqual(positions.value(("arr", 0, "x")), (7, 5))


if __name__ == "__main__":
    unittest.main()
