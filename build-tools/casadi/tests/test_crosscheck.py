"""Self-checks of crosscheck.py that do not depend on the Rust side.

Run from the repository root, with the package installed (python3 -m pip install -e
'build-tools/casadi[dev]'), with
    python3 -m pytest build-tools/casadi/tests/test_crosscheck.py
or with every test of the package: python3 -m pytest build-tools/casadi
"""

import json
import math
import subprocess
import sys
import tempfile
import textwrap
import unittest
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np

from crane_casadi import crosscheck

# The launcher that CI and the Rust tests run.
SCRIPT = Path(__file__).resolve().parents[1] / "crosscheck.py"
MODELS = sorted(crosscheck.MODELS_DIR.glob("*.toml"))
# A hand-derived term of a sample: (params, q, qd, qdd) -> value
Term = Callable[[dict[str, float], list[float], list[float], list[float]], Any]


def fixture_of(model_id: str) -> dict[str, Any]:
    return crosscheck.build_fixture(crosscheck.load_model(crosscheck.MODELS_DIR / f"{model_id}.toml"))


def model_text(
    let: str = 'r = "[-L*sin(theta), 0, -L*cos(theta)]"',
    T: str = "m/2*norm2(dt(r))",
    V: str = "m*g*r[2]",
    extra: str = "",
) -> str:
    """A pendulum model file with replaceable pieces."""
    return textwrap.dedent("""\
        [model]
        name = "Test"
        title = "test model"
        source = "none"

        [coordinates]
        theta = {{ unit = "rad", domain = "abs(theta) < pi", doc = "angle" }}

        [parameters]
        m = {{ value = 2, unit = "kg", doc = "mass" }}
        L = {{ value = 1.5, unit = "m", doc = "length" }}
        g = {{ value = 9.81, unit = "m/s^2", doc = "gravity" }}
        {extra}
        [let]
        {let}

        [energy]
        T = {T}
        V = {V}
        """).format(let=let, T=json.dumps(T), V=json.dumps(V), extra=extra)


def forced_text(
    D: str = "b/2*dot(x)^2 + c/2*dot(theta)^2",
    drive: str = 'on = "x"\nforce = "F"',
    inputs: str = 'F = { unit = "N", min = -10, max = 10, doc = "cart force" }',
    coordinate: str = "",
    T: str = "m0/2*dot(x)^2 + m/2*norm2(dt(p))",
    extra: str = "",
) -> str:
    """A cart pendulum driven by an input, with damping and replaceable pieces; `extra` is
    appended at the end (more [forces] entries)."""
    return (
        textwrap.dedent("""\
        [model]
        name = "Forced"
        title = "forced test model"
        source = "none"

        [coordinates]
        x = {{ unit = "m", {coordinate}doc = "cart position" }}
        theta = {{ unit = "rad", domain = "abs(theta) < pi", doc = "angle" }}

        [parameters]
        m0 = {{ value = 3, unit = "kg", doc = "cart mass" }}
        m = {{ value = 2, unit = "kg", doc = "mass" }}
        L = {{ value = 1.5, unit = "m", doc = "length" }}
        g = {{ value = 9.81, unit = "m/s^2", doc = "gravity" }}
        b = {{ value = 4, unit = "N s/m", doc = "cart friction" }}
        c = {{ value = 0.5, unit = "N m s", doc = "joint friction" }}

        [inputs]
        {inputs}

        [let]
        p = "[x + L*sin(theta), 0, -L*cos(theta)]"

        [energy]
        T = {T}
        V = "m*g*p[2]"

        [dissipation]
        D = {D}

        [forces.drive]
        {drive}
        """).format(D=json.dumps(D), drive=drive, inputs=inputs, coordinate=coordinate, T=json.dumps(T))
        + extra
    )


class Case(unittest.TestCase):
    def assertClose(self, actual: Any, expected: Any, tolerance: float = 1e-12) -> None:
        """Scalars or nested lists, relative to the size of the entries above 1."""
        if isinstance(expected, list):
            self.assertEqual(len(actual), len(expected))
            for a, e in zip(actual, expected):
                self.assertClose(a, e, tolerance)
        else:
            self.assertLessEqual(abs(actual - expected), tolerance * max(1.0, abs(expected)), f"{actual} != {expected}")


class ClosedForms(Case):
    """The derived terms against hand-derived closed forms."""

    def test_simple_pendulum(self) -> None:
        for s in fixture_of("simple_pendulum")["samples"]:
            m, L, g = (s["params"][k] for k in ("m", "L", "g"))
            (theta,), (theta_dot,) = s["q"], s["qd"]
            self.assertClose(s["M"], [[m * L**2]])
            self.assertClose(s["C"], [[0.0]])
            self.assertClose(s["Mdot"], [[0.0]])
            self.assertClose(s["G"], [m * g * L * math.sin(theta)])
            self.assertClose(s["T"], m / 2 * L**2 * theta_dot**2)
            self.assertClose(s["V"], m * g * L * (1 - math.cos(theta)))

    def test_pendulum_varying_rope(self) -> None:
        for s in fixture_of("pendulum_varying_rope")["samples"]:
            m0, m, g = (s["params"][k] for k in ("m0", "m", "g"))
            _, L, theta = s["q"]
            st, ct = math.sin(theta), math.cos(theta)
            self.assertClose(s["M"], [[m0 + m, -m * st, -m * L * ct], [-m * st, m, 0.0], [-m * L * ct, 0.0, m * L**2]])
            self.assertClose(s["G"], [0.0, -m * g * ct, m * g * L * st])

    def test_spherical_pendulum(self) -> None:
        for s in fixture_of("spherical_pendulum")["samples"]:
            m, L, g = (s["params"][k] for k in ("m", "L", "g"))
            (phi_x, phi_y), (wx, wy) = s["q"], s["qd"]
            cx, sx, cy, sy = math.cos(phi_x), math.sin(phi_x), math.cos(phi_y), math.sin(phi_y)
            self.assertClose(s["M"], [[m * L**2 * cy**2, 0.0], [0.0, m * L**2]])
            self.assertClose(s["G"], [m * g * L * sx * cy, m * g * L * cx * sy])
            # Coriolis and centripetal forces by hand: Mdot qd - dT/dq
            C_qd = [sum(c * w for c, w in zip(row, (wx, wy))) for row in s["C"]]
            self.assertClose(C_qd, [-2 * m * L**2 * cy * sy * wx * wy, m * L**2 * cy * sy * wx**2])

    def test_overhead_crane_3d(self) -> None:
        """M as printed in Laus et al."""
        for s in fixture_of("overhead_crane_3d")["samples"]:
            R, m_t, m_b, m_p, I_p, g = (s["params"][k] for k in ("R", "m_t", "m_b", "m_p", "I_p", "g"))
            _, _, a, b = s["q"]
            ca_, sa, cb, sb = math.cos(a), math.sin(a), math.cos(b), math.sin(b)
            self.assertClose(
                s["M"],
                [
                    [m_t + m_p, 0.0, R * m_p * ca_ * cb, -R * m_p * sa * sb],
                    [0.0, m_t + m_p + m_b, 0.0, R * m_p * cb],
                    [R * m_p * ca_ * cb, 0.0, m_p * R**2 * cb**2 + I_p, 0.0],
                    [-R * m_p * sa * sb, R * m_p * cb, 0.0, m_p * R**2 + I_p],
                ],
            )
            self.assertClose(s["G"], [0.0, 0.0, m_p * g * R * sa * cb, m_p * g * R * ca_ * sb])


class Structure(Case):
    """Properties every model's terms must have."""

    def test_every_model(self) -> None:
        self.assertTrue(MODELS)
        for path in MODELS:
            with self.subTest(model=path.stem):
                model = crosscheck.load_model(path)
                fixture = crosscheck.build_fixture(model)
                self.assertEqual(len(fixture["samples"]), 20)
                # C qd from Lagrange's equations directly, without Christoffel symbols
                coriolis = ca.Function(
                    "coriolis",
                    [model.q, model.qd, model.p],
                    [
                        ca.mtimes(
                            crosscheck.time_derivative(ca.hessian(model.T, model.qd)[0], model.q, model.qd), model.qd
                        )
                        - ca.gradient(model.T, model.q)
                    ],
                )
                for s in fixture["samples"]:
                    M, C, Mdot = s["M"], s["C"], s["Mdot"]
                    n = len(M)
                    scale = max(1.0, max(abs(x) for row in M + C + Mdot for x in row))
                    for i in range(n):
                        for j in range(n):
                            self.assertClose(M[i][j], M[j][i])
                            # Mdot - 2C is skew-symmetric
                            self.assertLessEqual(
                                abs(Mdot[i][j] - 2 * C[i][j] + Mdot[j][i] - 2 * C[j][i]), 1e-12 * scale
                            )
                    expected = coriolis(s["q"], s["qd"], list(s["params"].values())).elements()
                    C_qd = [sum(c * w for c, w in zip(row, s["qd"])) for row in C]
                    for a, e in zip(C_qd, expected):
                        self.assertLessEqual(abs(a - e), 1e-12 * scale)

    def test_samples_respect_domains(self) -> None:
        fixture = fixture_of("pendulum_varying_rope")
        params = [s["params"] for s in fixture["samples"]]
        self.assertEqual(params[0], {"m0": 10.0, "m": 1.0, "g": 9.81})
        self.assertEqual(len({json.dumps(p) for p in params}), 4)
        for s in fixture["samples"]:
            x0, L, theta = s["q"]
            self.assertTrue(-2 <= x0 <= 2)
            self.assertTrue(0.1 <= L <= 3)
            self.assertTrue(abs(theta) <= 0.9 * math.pi)
            self.assertTrue(all(abs(v) <= 2 for v in s["qd"]))

    def test_rendering_is_deterministic(self) -> None:
        path = crosscheck.MODELS_DIR / "overhead_crane_3d.toml"
        first = crosscheck.render(crosscheck.build_fixture(crosscheck.load_model(path)))
        second = crosscheck.render(crosscheck.build_fixture(crosscheck.load_model(path)))
        self.assertEqual(first, second)
        self.assertTrue(first.endswith("}\n"))

    def test_committed_fixtures_are_fresh(self) -> None:
        result = subprocess.run([sys.executable, str(SCRIPT), "--check"], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)


def central_differences(
    f: Callable[[list[float]], Sequence[float]], x: list[float], h: float = 1e-6
) -> list[list[float]]:
    """J[i][j] = (f(x + h e_j)_i - f(x - h e_j)_i) / 2h for a vector function f of the list x."""
    columns = []
    for j in range(len(x)):
        up, down = list(x), list(x)
        up[j] += h
        down[j] -= h
        columns.append([(a - b) / (2 * h) for a, b in zip(f(up), f(down))])
    return [list(row) for row in zip(*columns)]


class InverseDynamics(Case):
    """ID = M qdd + C qd + G and its derivatives in q and qd against hand-derived forms and
    central finite differences."""

    FD_TOLERANCE = 1e-6  # h = 1e-6: truncation ~1e-12, rounding ~1e-16 |ID| / h

    def check_hand_form(self, model_id: str, inverse_dynamics: Term, dID_dq: Term, dID_dqd: Term) -> None:
        """The fixture's qdd, ID, dID_dq and dID_dqd against functions (p, q, qd, qdd) -> value."""
        fixture = fixture_of(model_id)
        for s in fixture["samples"]:
            p, q, qd, qdd = s["params"], s["q"], s["qd"], s["qdd"]
            self.assertEqual(len(qdd), len(q))
            self.assertTrue(all(abs(a) <= 2 for a in qdd))
            self.assertClose(s["ID"], inverse_dynamics(p, q, qd, qdd))
            self.assertClose(s["dID_dq"], dID_dq(p, q, qd, qdd))
            self.assertClose(s["dID_dqd"], dID_dqd(p, q, qd, qdd))
            # the derivatives of the hand-derived ID, numerically
            self.assertClose(
                s["dID_dq"], central_differences(lambda x: inverse_dynamics(p, x, qd, qdd), q), self.FD_TOLERANCE
            )
            self.assertClose(
                s["dID_dqd"], central_differences(lambda x: inverse_dynamics(p, q, x, qdd), qd), self.FD_TOLERANCE
            )

    def test_simple_pendulum(self) -> None:
        # m L^2 theta'' + m g L sin(theta): no velocity terms
        def ID(p: dict[str, float], q: list[float], qd: list[float], qdd: list[float]) -> Any:
            return [p["m"] * p["L"] ** 2 * qdd[0] + p["m"] * p["g"] * p["L"] * math.sin(q[0])]

        def dID_dq(p: dict[str, float], q: list[float], qd: list[float], qdd: list[float]) -> Any:
            return [[p["m"] * p["g"] * p["L"] * math.cos(q[0])]]

        self.check_hand_form("simple_pendulum", ID, dID_dq, lambda p, q, qd, qdd: [[0.0]])

    def test_cart_pendulum(self) -> None:
        # pendulum_moving_attachment: r = [x0 - L sin(theta), 0, -L cos(theta)], so
        #   ID_x0    = (m0 + m) x0'' - m L cos(theta) theta'' + m L sin(theta) theta'^2
        #   ID_theta = -m L cos(theta) x0'' + m L^2 theta'' + m g L sin(theta)
        def ID(p: dict[str, float], q: list[float], qd: list[float], qdd: list[float]) -> Any:
            m0, m, L, g = (p[k] for k in ("m0", "m", "L", "g"))
            (_, theta), (_, w), (a, b) = q, qd, qdd
            c, s = math.cos(theta), math.sin(theta)
            return [(m0 + m) * a - m * L * c * b + m * L * s * w**2, -m * L * c * a + m * L**2 * b + m * g * L * s]

        def dID_dq(p: dict[str, float], q: list[float], qd: list[float], qdd: list[float]) -> Any:
            m, L, g = (p[k] for k in ("m", "L", "g"))
            (_, theta), (_, w), (a, b) = q, qd, qdd
            c, s = math.cos(theta), math.sin(theta)
            return [[0.0, m * L * s * b + m * L * c * w**2], [0.0, m * L * s * a + m * g * L * c]]

        def dID_dqd(p: dict[str, float], q: list[float], qd: list[float], qdd: list[float]) -> Any:
            m, L = p["m"], p["L"]
            (_, theta), (_, w) = q, qd
            return [[0.0, 2 * m * L * math.sin(theta) * w], [0.0, 0.0]]

        self.check_hand_form("pendulum_moving_attachment", ID, dID_dq, dID_dqd)

    def test_every_model(self) -> None:
        for path in MODELS:
            with self.subTest(model=path.stem):
                model = crosscheck.load_model(path)
                fixture = crosscheck.build_fixture(model)
                dynamics = crosscheck.inverse_dynamics(model)
                for s in fixture["samples"]:
                    q, qd, qdd, p = s["q"], s["qd"], s["qdd"], list(s["params"].values())
                    n = len(q)
                    # ID from the sample's own M, C and G
                    expected = [
                        sum(s["M"][i][j] * qdd[j] + s["C"][i][j] * qd[j] for j in range(n)) + s["G"][i]
                        for i in range(n)
                    ]
                    scale = max(1.0, *(abs(x) for row in s["M"] + s["C"] for x in row), *map(abs, s["G"]))
                    for a, e in zip(s["ID"], expected):
                        self.assertLessEqual(abs(a - e), 1e-12 * scale)

                    def ID(q: list[float], qd: list[float]) -> list[float]:
                        return list(dynamics(q, qd, qdd, p)[0].elements())

                    for key, derivative in (
                        ("dID_dq", central_differences(lambda x: ID(x, qd), q)),
                        ("dID_dqd", central_differences(lambda x: ID(q, x), qd)),
                    ):
                        scale = max(1.0, *(abs(x) for row in s[key] for x in row))
                        for row, fd_row in zip(s[key], derivative):
                            for a, e in zip(row, fd_row):
                                self.assertLessEqual(abs(a - e), self.FD_TOLERANCE * scale, key)

    def test_accelerations_have_their_own_stream(self) -> None:
        # Drawing qdd leaves the (params, q, qd) of the samples as sample_inputs draws them.
        model = crosscheck.load_model(crosscheck.MODELS_DIR / "overhead_crane_3d.toml")
        fixture = crosscheck.build_fixture(model)
        inputs = list(crosscheck.sample_inputs(model))
        self.assertEqual([(list(s["params"].values()), s["q"], s["qd"]) for s in fixture["samples"]], inputs)
        accelerations = [s["qdd"] for s in fixture["samples"]]
        self.assertEqual(accelerations, [crosscheck.sample_accelerations(model, k) for k in range(len(inputs))])
        self.assertEqual(len({json.dumps(a) for a in accelerations}), len(accelerations))

    def test_fixture_without_inverse_dynamics_is_stale(self) -> None:
        path = crosscheck.MODELS_DIR / "simple_pendulum.toml"
        with tempfile.TemporaryDirectory() as directory:
            fixture = crosscheck.build_fixture(crosscheck.load_model(path))
            for s in fixture["samples"]:
                for key in ("qdd", "ID", "dID_dq", "dID_dqd"):
                    del s[key]
            (Path(directory) / "simple_pendulum.json").write_text(crosscheck.render(fixture))
            result = subprocess.run(
                [sys.executable, str(SCRIPT), "--check", str(path), "--out", directory], capture_output=True, text=True
            )
        self.assertEqual(result.returncode, 1)
        self.assertIn("stale: ", result.stderr)


class Language(Case):
    """Constructs the current models do not use: [derived], integrate, powers, matrices."""

    def derive(self, text: str, model_id: str = "m") -> dict[str, Any]:
        with tempfile.TemporaryDirectory() as directory:
            path = Path(directory) / f"{model_id}.toml"
            path.write_text(text)
            return crosscheck.build_fixture(crosscheck.load_model(path))

    def test_rod_pendulum_by_integration(self) -> None:
        # A rod of line density rho: M = rho L^3 / 3 and G = rho g L^2 / 2 sin(theta)
        text = model_text(
            extra='\n[derived]\nrho = "m/L"\nm_rod = "integrate(rho, s, 0, L)"\n',
            T="integrate(rho/2*norm2(dt(s*[sin(theta), 0, -cos(theta)])), s, 0, L)",
            V="-m_rod*g*L/2*cos(theta) + integrate(integrate(x, x, 0, s), s, 0, L) - integrate(13*s^12, s, 0, L)",
            let="",
        )
        for s in self.derive(text)["samples"]:
            m, L, g = (s["params"][k] for k in ("m", "L", "g"))
            (theta,) = s["q"]
            self.assertClose(s["M"], [[m * L**2 / 3]])
            self.assertClose(s["G"], [m * g * L / 2 * math.sin(theta)])
            self.assertClose(s["V"], -m * g * L / 2 * math.cos(theta) + L**3 / 6 - L**13)

    def test_derived_parameter(self) -> None:
        text = model_text(extra='\n[derived]\nJ = "m*L^2"\n', T="J/2*dot(theta)^2", V="-m*g*L*cos(theta)", let="")
        for s in self.derive(text)["samples"]:
            self.assertClose(s["M"], [[s["params"]["m"] * s["params"]["L"] ** 2]])

    def test_powers_indexing_and_matrices(self) -> None:
        text = model_text(
            let='A = "transpose(Rz(theta))*Ry(theta)"\nr = "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]*[A[0][2], 0, 0]"',
            T="m/2*inner(dt(r), dt(r))",
            V="-m*g*L*cos(theta)^2 + L^(1/2) - 2^-1",
        )
        for s in self.derive(text)["samples"]:
            m, L, g = (s["params"][k] for k in ("m", "L", "g"))
            (theta,) = s["q"]
            # A[0][2] = cos(theta) sin(theta) = sin(2 theta) / 2
            self.assertClose(s["M"], [[m * math.cos(2 * theta) ** 2]])
            self.assertClose(s["V"], -m * g * L * math.cos(theta) ** 2 + math.sqrt(L) - 0.5)

    def test_rotations_are_right_handed(self) -> None:
        # R(a) turns each axis towards the next one: x -> y, y -> z, z -> x
        c, s = math.cos(0.3), math.sin(0.3)
        for axis, (first, second) in {"Rx": (1, 2), "Ry": (2, 0), "Rz": (0, 1)}.items():
            R = ca.evalf(crosscheck.rotation(axis, ca.SX(0.3)))
            turned = [0.0, 0.0, 0.0]
            turned[first], turned[second] = c, s
            self.assertClose(R[:, first].elements(), turned)
            self.assertClose(ca.mtimes(R.T, R).elements(), ca.DM.eye(3).elements())

    def test_domains(self) -> None:
        where = crosscheck.Where("m.toml", 1, "coordinates.q.domain")
        for text, bounds in {
            "abs(q) < pi/2": (-math.pi / 2, math.pi / 2),
            "q > 0": (0.0, None),
            "q < -1e-1": (None, -0.1),
            "-1 < q < 2*pi": (-1.0, 2 * math.pi),
            "q >= 0": (0.0, None),
            "1 < q": (1.0, None),
            "2 > q >= -1": (-1.0, 2.0),
        }.items():
            self.assertEqual(crosscheck.parse_domain(text, "q", where), bounds)
        for text in ("abs(q) < L", "q != 1", "q == 1", "abs(r) < 1", "2 < q < 1"):
            with self.assertRaises(crosscheck.ModelError):
                crosscheck.parse_domain(text, "q", where)

    def test_precedence(self) -> None:
        text = model_text(let="", T="m/2*dot(theta)^2", V="-theta^2 + 2*theta^2^1 - (-1)^2")
        for s in self.derive(text)["samples"]:
            self.assertClose(s["V"], s["q"][0] ** 2 - 1)


class ScriptErrors(Case):
    """Invalid models give `file:line: message` and exit status 2, never a traceback."""

    def run_on(self, text: str) -> str:
        with tempfile.TemporaryDirectory() as directory:
            path = Path(directory) / "bad.toml"
            path.write_text(text)
            result = subprocess.run(
                [sys.executable, str(SCRIPT), str(path), "--out", directory], capture_output=True, text=True
            )
            self.assertFalse(list(Path(directory).glob("*.json")))
        self.assertEqual(result.returncode, 2)
        self.assertNotIn("Traceback", result.stderr)
        self.assertEqual(result.stdout, "")
        return result.stderr.strip().replace(str(path), "bad.toml")

    def line_of(self, text: str, prefix: str) -> int:
        return next(n for n, line in enumerate(text.splitlines(), 1) if line.startswith(prefix))


class Errors(ScriptErrors):
    """The diagnostics of T, V, the syntax and the tables."""

    def test_unsupported_function(self) -> None:
        text = model_text(let='r = "[-L*tan(theta), 0, -L*cos(theta)]"')
        self.assertEqual(
            self.run_on(text),
            f"bad.toml:{self.line_of(text, 'r =')}: unsupported construct `tan(theta)` in let.r: "
            "not a function of the model language",
        )

    def test_unsupported_operator(self) -> None:
        text = model_text(V="m*g*r[2] % 2")
        self.assertRegex(
            self.run_on(text),
            rf"^bad\.toml:{self.line_of(text, 'V =')}: unsupported construct "
            r"`m\*g\*r\[2\] % 2` in energy\.V",
        )

    def test_unsupported_table(self) -> None:
        text = model_text() + '\n[constraints]\nh = "0"\n'
        self.assertRegex(
            self.run_on(text),
            rf"^bad\.toml:{self.line_of(text, '[constraints]')}: unsupported construct \[constraints\]",
        )

    def test_unsupported_domain(self) -> None:
        text = model_text().replace("abs(theta) < pi", "theta != 0")
        self.assertRegex(self.run_on(text), rf"^bad\.toml:{self.line_of(text, 'theta =')}: unsupported construct")

    def test_syntax_error(self) -> None:
        text = model_text(T="m/2*(dot(theta)^2")
        self.assertRegex(self.run_on(text), rf"^bad\.toml:{self.line_of(text, 'T =')}: syntax error in energy\.T: ")

    def test_toml_syntax_error(self) -> None:
        text = model_text().replace('name = "Test"', "name = Test")
        self.assertRegex(self.run_on(text), r"^bad\.toml:2: TOML syntax error: ")

    def test_semantic_errors(self) -> None:
        cases = {
            "unknown name": (model_text(V="m*g*h"), "V ="),
            "velocity in V": (model_text(V="m*dot(theta)"), "V ="),
            "T not quadratic": (model_text(T="m*dot(theta)"), "T ="),
            "vector times vector": (model_text(V="m*(r*r)"), "V ="),
            "non-polynomial integrand": (model_text(V="integrate(sin(s), s, 0, L)"), "V ="),
            "non-constant exponent": (model_text(V="m^L"), "V ="),
        }
        for name, (text, prefix) in cases.items():
            with self.subTest(name):
                self.assertRegex(self.run_on(text), rf"^bad\.toml:{self.line_of(text, prefix)}: ")


def winch_model() -> crosscheck.Model:
    return crosscheck.load_model(crosscheck.MODELS_DIR / "overhead_crane_winch.toml")


class AppliedForces(Case):
    """u, B, tau, D and R: closed forms for the winch model, the power balance, finite
    differences and the models without [inputs]."""

    FD_TOLERANCE = 1e-6

    @staticmethod
    def payload_velocity(q: list[float], qd: list[float]) -> list[float]:
        """dt(p) of the winch model by hand, p = [x + l cb sa, y + l sb, -l ca cb]."""
        _, _, l, a, b = q
        xd, yd, ld, ad, bd = qd
        sa, ca_, sb, cb = math.sin(a), math.cos(a), math.sin(b), math.cos(b)
        return [
            xd + ld * cb * sa - l * sb * sa * bd + l * cb * ca_ * ad,
            yd + ld * sb + l * cb * bd,
            -ld * ca_ * cb + l * sa * cb * ad + l * ca_ * sb * bd,
        ]

    def test_winch_closed_forms(self) -> None:
        fixture = fixture_of("overhead_crane_winch")
        self.assertEqual(fixture["inputs"], ["F_x", "F_y", "tau_w"])
        self.assertEqual(list(fixture)[list(fixture).index("parameters") + 1], "inputs")
        for s in fixture["samples"]:
            p = s["params"]
            self.assertClose(
                s["B"], [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1 / p["r_d"]], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]
            )
            damping = [p["b_x"], p["b_y"], p["b_l"], p["c_s"], p["c_s"]]
            self.assertClose(s["R"], [[damping[i] if i == j else 0.0 for j in range(5)] for i in range(5)])
            self.assertClose(s["D"], sum(d / 2 * v**2 for d, v in zip(damping, s["qd"])))
            # tau by hand: drives, smoothed Coulomb friction, viscous damping, winch, drag at p
            xd, yd, _ld, _, _ = s["qd"]
            F_x, F_y, tau_w = s["u"]
            v = self.payload_velocity(s["q"], s["qd"])
            wind = [p["w_x"], p["w_y"], 0.0]
            drag = [-p["k_d"] * abs(vi - wi) * (vi - wi) for vi, wi in zip(v, wind)]
            _, _, l, a, b = s["q"]
            # dp/dq columns: the partial velocities of the payload
            dp = [
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [math.cos(b) * math.sin(a), math.sin(b), -math.cos(a) * math.cos(b)],
                [l * math.cos(b) * math.cos(a), 0.0, l * math.sin(a) * math.cos(b)],
                [-l * math.sin(b) * math.sin(a), l * math.cos(b), l * math.cos(a) * math.sin(b)],
            ]
            Q_drag = [sum(f * d for f, d in zip(drag, column)) for column in dp]
            friction = [
                F_x - p["F_cx"] * math.tanh(xd / p["v_s"]),
                F_y - p["F_cy"] * math.tanh(yd / p["v_s"]),
                -tau_w / p["r_d"],
                0.0,
                0.0,
            ]
            expected = [f + qd_drag - d * w for f, qd_drag, d, w in zip(friction, Q_drag, damping, s["qd"])]
            self.assertClose(s["tau"], expected, 1e-10)

    def test_power_balance(self) -> None:
        """d/dt (T + V) along M qdd = tau - C qd - G is the power of the forces, qd . (B u + Q) - qd . dD/dqd,
        with T and V differentiated by CasADi and the power of the forces written by hand."""
        model = winch_model()
        E = model.T + model.V
        qdd = ca.SX.sym("qdd", model.q.numel())
        rate = ca.Function(
            "rate",
            [model.q, model.qd, qdd, model.p],
            [ca.mtimes(ca.jacobian(E, model.q), model.qd) + ca.mtimes(ca.jacobian(E, model.qd), qdd)],
        )
        fixture = crosscheck.build_fixture(model)
        for s in fixture["samples"][::4]:
            p, q, qd = s["params"], s["q"], s["qd"]
            M, C, G, tau = (np.array(s[k]) for k in ("M", "C", "G", "tau"))
            accelerations = np.linalg.solve(M, tau - C @ np.array(qd) - G)
            dE_dt = float(rate(q, qd, accelerations, list(p.values())))
            F_x, F_y, tau_w = s["u"]
            xd, yd, ld, ad, bd = qd
            v = self.payload_velocity(q, qd)
            drag = [-p["k_d"] * abs(vi - wi) * (vi - wi) for vi, wi in zip(v, (p["w_x"], p["w_y"], 0.0))]
            drives = F_x * xd + F_y * yd + tau_w * (-ld / p["r_d"])
            friction = -p["F_cx"] * math.tanh(xd / p["v_s"]) * xd - p["F_cy"] * math.tanh(yd / p["v_s"]) * yd
            # qd . dD/dqd = qd' R qd = 2 D for a quadratic form
            dissipated = p["b_x"] * xd**2 + p["b_y"] * yd**2 + p["b_l"] * ld**2 + p["c_s"] * (ad**2 + bd**2)
            self.assertClose(2 * s["D"], sum(qd[i] * s["R"][i][j] * qd[j] for i in range(5) for j in range(5)))
            power = drives + friction + sum(f * w for f, w in zip(drag, v)) - dissipated
            scale = max(1.0, abs(drives), abs(friction), abs(dissipated))
            self.assertLessEqual(abs(dE_dt - power), 1e-9 * scale, f"{dE_dt} != {power}")

    def test_B_is_the_derivative_in_u(self) -> None:
        for path in MODELS:
            with self.subTest(model=path.stem):
                model = crosscheck.load_model(path)
                applied = crosscheck.applied_forces(model)
                for s in crosscheck.build_fixture(model)["samples"]:
                    p = list(s["params"].values())
                    self.assertEqual(len(s["u"]), len(model.inputs))
                    if not s["u"]:
                        self.assertEqual(s["B"], [[]] * len(s["q"]))
                        continue
                    derivative = central_differences(lambda x: applied(s["q"], s["qd"], x, p)[1].elements(), s["u"])
                    self.assertClose(s["B"], derivative, self.FD_TOLERANCE)
                    # tau is affine in u: B u is all of tau's dependence on u
                    at_zero = applied(s["q"], s["qd"], [0.0] * len(s["u"]), p)[1].elements()
                    B_u = [sum(b * x for b, x in zip(row, s["u"])) for row in s["B"]]
                    self.assertClose(s["tau"], [a + b for a, b in zip(at_zero, B_u)], 1e-10)

    def test_tau_derivatives(self) -> None:
        for path in MODELS:
            with self.subTest(model=path.stem):
                model = crosscheck.load_model(path)
                applied = crosscheck.applied_forces(model)
                for s in crosscheck.build_fixture(model)["samples"][::3]:
                    p = list(s["params"].values())

                    def tau(q: list[float], qd: list[float]) -> list[float]:
                        return list(applied(q, qd, s["u"], p)[1].elements())

                    self.assertClose(
                        s["dtau_dq"], central_differences(lambda x: tau(x, s["qd"]), s["q"]), self.FD_TOLERANCE
                    )
                    # h well below the velocity scale v_s of the smoothed Coulomb friction
                    self.assertClose(s["dtau_dqd"], central_differences(lambda x: tau(s["q"], x), s["qd"], 1e-7), 1e-5)

    def test_force_at_a_point_is_virtual_work(self) -> None:
        """Q of a force `at` p(q) is the gradient in q of F . p(q), F held at its value."""
        model = winch_model()
        (drag,) = [force for force in model.forces if force.kind == "at"]
        assert drag.point is not None
        args = [model.q, model.qd, model.u, model.p]
        applied = ca.Function("F", args, [drag.applied, drag.Q])
        point = ca.Function("p", [model.q, model.p], [drag.point])
        for s in fixture_of("overhead_crane_winch")["samples"]:
            p = list(s["params"].values())
            F, Q = applied(s["q"], s["qd"], s["u"], p)
            F = F.elements()
            self.assertGreater(max(map(abs, F)), 0.0)

            def work(x: list[float]) -> list[float]:
                return [sum(f * c for f, c in zip(F, point(x, p).elements()))]

            (gradient,) = central_differences(work, s["q"])
            self.assertClose(Q.elements(), gradient, self.FD_TOLERANCE)

    def test_models_without_inputs_or_forces(self) -> None:
        for model_id in ("simple_pendulum", "spherical_pendulum"):
            fixture = fixture_of(model_id)
            self.assertEqual(fixture["inputs"], [])
            for s in fixture["samples"]:
                n = len(s["q"])
                self.assertEqual(s["u"], [])
                self.assertEqual(s["B"], [[]] * n)
                self.assertEqual(s["tau"], [0.0] * n)
                self.assertEqual(s["D"], 0.0)
                self.assertEqual(s["R"], [[0.0] * n] * n)

    def test_actuated_shorthand(self) -> None:
        # overhead_crane_3d: x and y actuated, B = [e_x, e_y] and tau = B u
        fixture = fixture_of("overhead_crane_3d")
        self.assertEqual(fixture["inputs"], ["x", "y"])
        for s in fixture["samples"]:
            self.assertEqual(s["B"], [[1.0, 0.0], [0.0, 1.0], [0.0, 0.0], [0.0, 0.0]])
            self.assertEqual(s["tau"], [*s["u"], 0.0, 0.0])
            self.assertEqual(s["dtau_dq"], [[0.0] * 4] * 4)

    def test_inputs_have_their_own_stream(self) -> None:
        model = winch_model()
        fixture = crosscheck.build_fixture(model)
        self.assertEqual(
            [(list(s["params"].values()), s["q"], s["qd"]) for s in fixture["samples"]],
            list(crosscheck.sample_inputs(model)),
        )
        self.assertEqual(
            [s["qdd"] for s in fixture["samples"]], [crosscheck.sample_accelerations(model, k) for k in range(20)]
        )
        self.assertEqual(
            [s["u"] for s in fixture["samples"]], [crosscheck.sample_controls(model, k) for k in range(20)]
        )
        self.assertTrue(all(abs(x) <= 2 for s in fixture["samples"] for x in s["u"]))
        self.assertEqual(list(fixture["samples"][0])[-8:], ["u", "B", "tau", "dtau_dq", "dtau_dqd", "D", "R", "visual"])

    def test_torque_on_a_body_and_new_functions(self) -> None:
        # A torque tau_j on the pendulum, whose angular velocity is [0, -dot(theta), 0] about y; a force `on`
        # theta with tanh, exp and abs; abs in V differentiates to sign.
        text = forced_text(
            extra=textwrap.dedent("""\

            [forces.joint]
            angular_velocity = "[0, -dot(theta), 0]"
            torque = "[1, tau_j, 2]"

            [forces.nonlinear]
            on = "theta"
            force = "tanh(dot(theta)) + exp(theta) - abs(theta*dot(x))"
            """),
            inputs='F = { unit = "N", doc = "cart force" }\ntau_j = { unit = "N m", doc = "joint torque" }',
        )
        text = text.replace('V = "m*g*p[2]"', 'V = "m*g*p[2] + abs(theta)"')
        with tempfile.TemporaryDirectory() as directory:
            path = Path(directory) / "forced.toml"
            path.write_text(text)
            fixture = crosscheck.build_fixture(crosscheck.load_model(path))
        self.assertEqual(fixture["inputs"], ["F", "tau_j"])
        for s in fixture["samples"]:
            p = s["params"]
            (_x, theta), (xd, wd), (F, tau_j) = s["q"], s["qd"], s["u"]
            self.assertClose(s["B"], [[1.0, 0.0], [0.0, -1.0]])
            self.assertClose(
                s["tau"], [F - p["b"] * xd, -tau_j + math.tanh(wd) + math.exp(theta) - abs(theta * xd) - p["c"] * wd]
            )
            self.assertClose(s["G"], [0.0, p["m"] * p["g"] * p["L"] * math.sin(theta) + math.copysign(1.0, theta)])
            sign = math.copysign(1.0, theta * xd)
            self.assertClose(s["dtau_dq"], [[0.0, 0.0], [0.0, math.exp(theta) - sign * xd]])
            self.assertClose(s["dtau_dqd"], [[-p["b"], 0.0], [-sign * theta, 1 - math.tanh(wd) ** 2 - p["c"]]])


class ForceErrors(ScriptErrors):
    """The diagnostics of [inputs], [dissipation] and [forces]."""

    def assertError(self, text: str, prefix: str, pattern: str) -> None:
        self.assertRegex(self.run_on(text), rf"^bad\.toml:{self.line_of(text, prefix)}: {pattern}")

    def test_valid_text(self) -> None:
        with tempfile.TemporaryDirectory() as directory:
            path = Path(directory) / "forced.toml"
            path.write_text(forced_text())
            self.assertEqual(crosscheck.build_fixture(crosscheck.load_model(path))["inputs"], ["F"])

    def test_linear_term_in_D(self) -> None:
        self.assertError(forced_text(D="b/2*dot(x)^2 + c*dot(theta)"), "D =", "D is not a quadratic form.*linear")

    def test_velocity_free_term_in_D(self) -> None:
        self.assertError(forced_text(D="b/2*dot(x)^2 + c*theta^2"), "D =", "D is not a quadratic form.*without")

    def test_velocity_inside_a_function_in_D(self) -> None:
        self.assertError(forced_text(D="b*abs(dot(x))*dot(x)"), "D =", "D is not a quadratic form")

    def test_D_not_semidefinite(self) -> None:
        self.assertError(
            forced_text(D="b/2*dot(x)^2 - c/2*dot(theta)^2"), "D =", "D is not positive semidefinite: .* eigenvalue"
        )

    def test_unknown_coordinate_in_on(self) -> None:
        self.assertError(
            forced_text(drive='on = "z"\nforce = "F"'),
            'on = "z"',
            r'forces\.drive\.on must name a coordinate \(x, theta\), not "z"',
        )

    def test_input_used_nowhere(self) -> None:
        text = forced_text(inputs='F = { unit = "N", doc = "cart force" }\nF2 = { unit = "N", doc = "unused" }')
        self.assertError(text, "F2 =", "input `F2` is used by no force")

    def test_actuated_and_inputs(self) -> None:
        self.assertError(forced_text(coordinate="actuated = true, "), "x =", "ambiguous actuation")

    def test_input_multiplying_a_velocity(self) -> None:
        self.assertError(
            forced_text(drive='on = "x"\nforce = "F*(1 + dot(theta))"'),
            'force = "F*',
            "tau is not affine in the inputs with B = B\\(q\\): in force `drive`, an input multiplies a velocity",
        )

    def test_input_not_affine(self) -> None:
        self.assertError(
            forced_text(drive='on = "x"\nforce = "F^2"'),
            'force = "F^2"',
            "tau is not affine in the inputs: the force of force `drive` is not linear",
        )

    def test_angular_velocity_not_linear(self) -> None:
        for omega, why in (
            ("[0, dot(theta)^2, 0]", r"\(its Jacobian"),
            ("[0, sin(dot(theta)), 0]", r"\(its Jacobian"),
            ("[0, dot(theta) + 1, 0]", "it has a term without velocities"),
        ):
            with self.subTest(omega):
                text = forced_text(extra=f'\n[forces.joint]\nangular_velocity = "{omega}"\ntorque = "[0, 1, 0]"\n')
                self.assertError(
                    text,
                    "angular_velocity =",
                    f"forces\\.joint\\.angular_velocity is not linear in the velocities.*{why}",
                )

    def test_point_with_velocities(self) -> None:
        text = forced_text(extra='\n[forces.push]\nat = "dt(p)"\nforce = "[F, 0, 0]"\n')
        self.assertError(text, "at =", "forces\\.push\\.at is a point and must not depend on the velocities")

    def test_dependent_inputs(self) -> None:
        text = forced_text(
            inputs='F = { unit = "N", doc = "cart force" }\nF2 = { unit = "N", doc = "also" }',
            extra='\n[forces.second]\non = "x"\nforce = "-3*F2"\n',
        )
        self.assertError(
            text, "F2 =", "the columns of B are linearly dependent: input `F2` acts as a combination of `F`"
        )

    def test_inputs_only_in_forces(self) -> None:
        for where, text in (
            ("T =", forced_text(T="m0/2*dot(x)^2 + m/2*norm2(dt(p)) + F*dot(x)^2")),
            ("D =", forced_text(D="F*dot(x)^2")),
            ('p = "', forced_text().replace("-L*cos(theta)]", "-L*cos(theta) + F]")),
        ):
            with self.subTest(where):
                self.assertError(
                    text,
                    where,
                    "in .*, `F`: `F` is an input, and inputs may appear only in the "
                    "`force` or `torque` of a \\[forces\\] entry",
                )

    def test_force_kinds(self) -> None:
        cases = {
            "two kinds": ('on = "x"\nat = "p"\nforce = "F"', "[forces.drive]", "forces.drive needs exactly one of"),
            "no kind": ('force = "F"', "[forces.drive]", "forces.drive needs exactly one of"),
            "torque for a force": ('on = "x"\ntorque = "F"', "[forces.drive]", "missing key forces.drive.force"),
            "torque and force": (
                'on = "x"\nforce = "F"\ntorque = "F"',
                "torque =",
                "forces.drive.torque: a force with `on` applies a `force`, not",
            ),
            "unknown key": ('on = "x"\nforce = "F"\nwhere = "p"', "where =", "unsupported construct: key"),
            "vector on a coordinate": ('on = "x"\nforce = "[F, 0, 0]"', "force =", ".*must be a scalar"),
            "scalar at a point": ('at = "p"\nforce = "F"', "force =", ".*must be a 3-vector"),
            "doc not a string": ('on = "x"\nforce = "F"\ndoc = 1', "doc =", "forces.drive.doc must be a string"),
        }
        for name, (drive, prefix, pattern) in cases.items():
            with self.subTest(name):
                self.assertError(forced_text(drive=drive), prefix, pattern)

    def test_input_keys(self) -> None:
        cases = {
            "no doc": ('F = { unit = "N" }', "missing key inputs.F.doc"),
            "min not below max": ('F = { unit = "N", doc = "d", min = 1, max = 1 }', "inputs.F: min must be less"),
            "min not a number": ('F = { unit = "N", doc = "d", min = "low" }', "inputs.F.min must be a number"),
            "unknown key": ('F = { unit = "N", doc = "d", value = 1 }', "unsupported construct: key inputs.F.value"),
            "built-in name": ('exp = { unit = "N", doc = "d" }', "`exp` is a built-in name"),
        }
        for name, (inputs, pattern) in cases.items():
            with self.subTest(name):
                text = forced_text(inputs=inputs)
                self.assertError(text, inputs.split()[0] + " =", pattern)

    def test_dissipation_keys(self) -> None:
        text = forced_text().replace("D = ", "R = ")
        self.assertError(text, "R =", "unsupported construct: key dissipation.R")


if __name__ == "__main__":
    unittest.main()
