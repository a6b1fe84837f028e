"""Self-checks of crosscheck.py that do not depend on the Rust side.

Run from the repository root with
    python3 -m unittest build-tools/casadi/test_crosscheck.py
or directly with
    python3 build-tools/casadi/test_crosscheck.py
"""

import json
import math
import subprocess
import sys
import tempfile
import textwrap
import unittest
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import casadi as ca  # noqa: E402
import crosscheck  # noqa: E402

SCRIPT = HERE / "crosscheck.py"
MODELS = sorted(crosscheck.MODELS_DIR.glob("*.toml"))


def fixture_of(model_id):
    return crosscheck.build_fixture(crosscheck.load_model(crosscheck.MODELS_DIR / f"{model_id}.toml"))


def model_text(let="r = \"[-L*sin(theta), 0, -L*cos(theta)]\"", T="m/2*norm2(dt(r))",
               V="m*g*r[2]", extra=""):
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


class Case(unittest.TestCase):
    def assertClose(self, actual, expected, tolerance=1e-12):
        """Scalars or nested lists, relative to the size of the entries above 1."""
        if isinstance(expected, list):
            self.assertEqual(len(actual), len(expected))
            for a, e in zip(actual, expected):
                self.assertClose(a, e, tolerance)
        else:
            self.assertLessEqual(abs(actual - expected), tolerance * max(1.0, abs(expected)),
                                 f"{actual} != {expected}")


class ClosedForms(Case):
    """The derived terms against hand-derived closed forms."""

    def test_simple_pendulum(self):
        for s in fixture_of("simple_pendulum")["samples"]:
            m, L, g = (s["params"][k] for k in ("m", "L", "g"))
            (theta,), (theta_dot,) = s["q"], s["qd"]
            self.assertClose(s["M"], [[m * L**2]])
            self.assertClose(s["C"], [[0.0]])
            self.assertClose(s["Mdot"], [[0.0]])
            self.assertClose(s["G"], [m * g * L * math.sin(theta)])
            self.assertClose(s["T"], m / 2 * L**2 * theta_dot**2)
            self.assertClose(s["V"], m * g * L * (1 - math.cos(theta)))

    def test_pendulum_varying_rope(self):
        for s in fixture_of("pendulum_varying_rope")["samples"]:
            m0, m, g = (s["params"][k] for k in ("m0", "m", "g"))
            _, L, theta = s["q"]
            st, ct = math.sin(theta), math.cos(theta)
            self.assertClose(s["M"], [[m0 + m, -m * st, -m * L * ct],
                                      [-m * st, m, 0.0],
                                      [-m * L * ct, 0.0, m * L**2]])
            self.assertClose(s["G"], [0.0, -m * g * ct, m * g * L * st])

    def test_spherical_pendulum(self):
        for s in fixture_of("spherical_pendulum")["samples"]:
            m, L, g = (s["params"][k] for k in ("m", "L", "g"))
            (phi_x, phi_y), (wx, wy) = s["q"], s["qd"]
            cx, sx, cy, sy = math.cos(phi_x), math.sin(phi_x), math.cos(phi_y), math.sin(phi_y)
            self.assertClose(s["M"], [[m * L**2 * cy**2, 0.0], [0.0, m * L**2]])
            self.assertClose(s["G"], [m * g * L * sx * cy, m * g * L * cx * sy])
            # Coriolis and centripetal forces by hand: Mdot qd - dT/dq
            C_qd = [sum(c * w for c, w in zip(row, (wx, wy))) for row in s["C"]]
            self.assertClose(C_qd, [-2 * m * L**2 * cy * sy * wx * wy, m * L**2 * cy * sy * wx**2])

    def test_overhead_crane_3d(self):
        """M as printed in Laus et al."""
        for s in fixture_of("overhead_crane_3d")["samples"]:
            R, m_t, m_b, m_p, I_p, g = (s["params"][k] for k in ("R", "m_t", "m_b", "m_p", "I_p", "g"))
            _, _, a, b = s["q"]
            ca_, sa, cb, sb = math.cos(a), math.sin(a), math.cos(b), math.sin(b)
            self.assertClose(s["M"], [
                [m_t + m_p, 0.0, R * m_p * ca_ * cb, -R * m_p * sa * sb],
                [0.0, m_t + m_p + m_b, 0.0, R * m_p * cb],
                [R * m_p * ca_ * cb, 0.0, m_p * R**2 * cb**2 + I_p, 0.0],
                [-R * m_p * sa * sb, R * m_p * cb, 0.0, m_p * R**2 + I_p],
            ])
            self.assertClose(s["G"], [0.0, 0.0, m_p * g * R * sa * cb, m_p * g * R * ca_ * sb])


class Structure(Case):
    """Properties every model's terms must have."""

    def test_every_model(self):
        self.assertTrue(MODELS)
        for path in MODELS:
            with self.subTest(model=path.stem):
                model = crosscheck.load_model(path)
                fixture = crosscheck.build_fixture(model)
                self.assertEqual(len(fixture["samples"]), 20)
                # C qd from Lagrange's equations directly, without Christoffel symbols
                coriolis = ca.Function("coriolis", [model.q, model.qd, model.p], [
                    ca.mtimes(crosscheck.time_derivative(ca.hessian(model.T, model.qd)[0], model.q, model.qd),
                              model.qd) - ca.gradient(model.T, model.q)])
                for s in fixture["samples"]:
                    M, C, Mdot = s["M"], s["C"], s["Mdot"]
                    n = len(M)
                    scale = max(1.0, max(abs(x) for row in M + C + Mdot for x in row))
                    for i in range(n):
                        for j in range(n):
                            self.assertClose(M[i][j], M[j][i])
                            # Mdot - 2C is skew-symmetric
                            self.assertLessEqual(
                                abs(Mdot[i][j] - 2 * C[i][j] + Mdot[j][i] - 2 * C[j][i]), 1e-12 * scale)
                    expected = coriolis(s["q"], s["qd"], list(s["params"].values())).elements()
                    C_qd = [sum(c * w for c, w in zip(row, s["qd"])) for row in C]
                    for a, e in zip(C_qd, expected):
                        self.assertLessEqual(abs(a - e), 1e-12 * scale)

    def test_samples_respect_domains(self):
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

    def test_rendering_is_deterministic(self):
        path = crosscheck.MODELS_DIR / "overhead_crane_3d.toml"
        first = crosscheck.render(crosscheck.build_fixture(crosscheck.load_model(path)))
        second = crosscheck.render(crosscheck.build_fixture(crosscheck.load_model(path)))
        self.assertEqual(first, second)
        self.assertTrue(first.endswith("}\n"))

    def test_committed_fixtures_are_fresh(self):
        result = subprocess.run([sys.executable, str(SCRIPT), "--check"], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)


def central_differences(f, x, h=1e-6):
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

    def check_hand_form(self, model_id, inverse_dynamics, dID_dq, dID_dqd):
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
            self.assertClose(s["dID_dq"], central_differences(lambda x: inverse_dynamics(p, x, qd, qdd), q),
                             self.FD_TOLERANCE)
            self.assertClose(s["dID_dqd"], central_differences(lambda x: inverse_dynamics(p, q, x, qdd), qd),
                             self.FD_TOLERANCE)

    def test_simple_pendulum(self):
        # m L^2 theta'' + m g L sin(theta): no velocity terms
        def ID(p, q, qd, qdd):
            return [p["m"] * p["L"] ** 2 * qdd[0] + p["m"] * p["g"] * p["L"] * math.sin(q[0])]

        def dID_dq(p, q, qd, qdd):
            return [[p["m"] * p["g"] * p["L"] * math.cos(q[0])]]

        self.check_hand_form("simple_pendulum", ID, dID_dq, lambda p, q, qd, qdd: [[0.0]])

    def test_cart_pendulum(self):
        # pendulum_moving_attachment: r = [x0 - L sin(theta), 0, -L cos(theta)], so
        #   ID_x0    = (m0 + m) x0'' - m L cos(theta) theta'' + m L sin(theta) theta'^2
        #   ID_theta = -m L cos(theta) x0'' + m L^2 theta'' + m g L sin(theta)
        def ID(p, q, qd, qdd):
            m0, m, L, g = (p[k] for k in ("m0", "m", "L", "g"))
            (_, theta), (_, w), (a, b) = q, qd, qdd
            c, s = math.cos(theta), math.sin(theta)
            return [(m0 + m) * a - m * L * c * b + m * L * s * w**2,
                    -m * L * c * a + m * L**2 * b + m * g * L * s]

        def dID_dq(p, q, qd, qdd):
            m, L, g = (p[k] for k in ("m", "L", "g"))
            (_, theta), (_, w), (a, b) = q, qd, qdd
            c, s = math.cos(theta), math.sin(theta)
            return [[0.0, m * L * s * b + m * L * c * w**2],
                    [0.0, m * L * s * a + m * g * L * c]]

        def dID_dqd(p, q, qd, qdd):
            m, L = p["m"], p["L"]
            (_, theta), (_, w) = q, qd
            return [[0.0, 2 * m * L * math.sin(theta) * w], [0.0, 0.0]]

        self.check_hand_form("pendulum_moving_attachment", ID, dID_dq, dID_dqd)

    def test_every_model(self):
        for path in MODELS:
            with self.subTest(model=path.stem):
                model = crosscheck.load_model(path)
                fixture = crosscheck.build_fixture(model)
                dynamics = crosscheck.inverse_dynamics(model)
                for s in fixture["samples"]:
                    q, qd, qdd, p = s["q"], s["qd"], s["qdd"], list(s["params"].values())
                    n = len(q)
                    # ID from the sample's own M, C and G
                    expected = [sum(s["M"][i][j] * qdd[j] + s["C"][i][j] * qd[j] for j in range(n)) + s["G"][i]
                                for i in range(n)]
                    scale = max(1.0, *(abs(x) for row in s["M"] + s["C"] for x in row), *map(abs, s["G"]))
                    for a, e in zip(s["ID"], expected):
                        self.assertLessEqual(abs(a - e), 1e-12 * scale)

                    def ID(q, qd):
                        return dynamics(q, qd, qdd, p)[0].elements()

                    for key, derivative in (("dID_dq", central_differences(lambda x: ID(x, qd), q)),
                                            ("dID_dqd", central_differences(lambda x: ID(q, x), qd))):
                        scale = max(1.0, *(abs(x) for row in s[key] for x in row))
                        for row, fd_row in zip(s[key], derivative):
                            for a, e in zip(row, fd_row):
                                self.assertLessEqual(abs(a - e), self.FD_TOLERANCE * scale, key)

    def test_accelerations_have_their_own_stream(self):
        # Drawing qdd leaves the (params, q, qd) of the samples as sample_inputs draws them.
        model = crosscheck.load_model(crosscheck.MODELS_DIR / "overhead_crane_3d.toml")
        fixture = crosscheck.build_fixture(model)
        inputs = list(crosscheck.sample_inputs(model))
        self.assertEqual([(list(s["params"].values()), s["q"], s["qd"]) for s in fixture["samples"]], inputs)
        accelerations = [s["qdd"] for s in fixture["samples"]]
        self.assertEqual(accelerations, [crosscheck.sample_accelerations(model, k) for k in range(len(inputs))])
        self.assertEqual(len({json.dumps(a) for a in accelerations}), len(accelerations))

    def test_fixture_without_inverse_dynamics_is_stale(self):
        path = crosscheck.MODELS_DIR / "simple_pendulum.toml"
        with tempfile.TemporaryDirectory() as directory:
            fixture = crosscheck.build_fixture(crosscheck.load_model(path))
            for s in fixture["samples"]:
                for key in ("qdd", "ID", "dID_dq", "dID_dqd"):
                    del s[key]
            (Path(directory) / "simple_pendulum.json").write_text(crosscheck.render(fixture))
            result = subprocess.run([sys.executable, str(SCRIPT), "--check", str(path), "--out", directory],
                                    capture_output=True, text=True)
        self.assertEqual(result.returncode, 1)
        self.assertIn("stale: ", result.stderr)


class Language(Case):
    """Constructs the current models do not use: [derived], integrate, powers, matrices."""

    def derive(self, text, model_id="m"):
        with tempfile.TemporaryDirectory() as directory:
            path = Path(directory) / f"{model_id}.toml"
            path.write_text(text)
            return crosscheck.build_fixture(crosscheck.load_model(path))

    def test_rod_pendulum_by_integration(self):
        # A rod of line density rho: M = rho L^3 / 3 and G = rho g L^2 / 2 sin(theta)
        text = model_text(
            extra='\n[derived]\nrho = "m/L"\nm_rod = "integrate(rho, s, 0, L)"\n',
            T="integrate(rho/2*norm2(dt(s*[sin(theta), 0, -cos(theta)])), s, 0, L)",
            V="-m_rod*g*L/2*cos(theta) + integrate(integrate(x, x, 0, s), s, 0, L) - integrate(13*s^12, s, 0, L)",
            let="")
        for s in self.derive(text)["samples"]:
            m, L, g = (s["params"][k] for k in ("m", "L", "g"))
            theta, = s["q"]
            self.assertClose(s["M"], [[m * L**2 / 3]])
            self.assertClose(s["G"], [m * g * L / 2 * math.sin(theta)])
            self.assertClose(s["V"], -m * g * L / 2 * math.cos(theta) + L**3 / 6 - L**13)

    def test_derived_parameter(self):
        text = model_text(extra='\n[derived]\nJ = "m*L^2"\n', T="J/2*dot(theta)^2", V="-m*g*L*cos(theta)", let="")
        for s in self.derive(text)["samples"]:
            self.assertClose(s["M"], [[s["params"]["m"] * s["params"]["L"] ** 2]])

    def test_powers_indexing_and_matrices(self):
        text = model_text(
            let='A = "transpose(Rz(theta))*Ry(theta)"\nr = "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]*[A[0][2], 0, 0]"',
            T="m/2*inner(dt(r), dt(r))", V="-m*g*L*cos(theta)^2 + L^(1/2) - 2^-1")
        for s in self.derive(text)["samples"]:
            m, L, g = (s["params"][k] for k in ("m", "L", "g"))
            theta, = s["q"]
            # A[0][2] = cos(theta) sin(theta) = sin(2 theta) / 2
            self.assertClose(s["M"], [[m * math.cos(2 * theta) ** 2]])
            self.assertClose(s["V"], -m * g * L * math.cos(theta) ** 2 + math.sqrt(L) - 0.5)

    def test_rotations_are_right_handed(self):
        # R(a) turns each axis towards the next one: x -> y, y -> z, z -> x
        c, s = math.cos(0.3), math.sin(0.3)
        for axis, (first, second) in {"Rx": (1, 2), "Ry": (2, 0), "Rz": (0, 1)}.items():
            R = ca.evalf(crosscheck.rotation(axis, ca.SX(0.3)))
            turned = [0.0, 0.0, 0.0]
            turned[first], turned[second] = c, s
            self.assertClose(R[:, first].elements(), turned)
            self.assertClose(ca.mtimes(R.T, R).elements(), ca.DM.eye(3).elements())

    def test_domains(self):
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

    def test_precedence(self):
        text = model_text(let="", T="m/2*dot(theta)^2", V="-theta^2 + 2*theta^2^1 - (-1)^2")
        for s in self.derive(text)["samples"]:
            self.assertClose(s["V"], s["q"][0] ** 2 - 1)


class Errors(Case):
    """Invalid models give `file:line: message` and exit status 2, never a traceback."""

    def run_on(self, text):
        with tempfile.TemporaryDirectory() as directory:
            path = Path(directory) / "bad.toml"
            path.write_text(text)
            result = subprocess.run([sys.executable, str(SCRIPT), str(path), "--out", directory],
                                    capture_output=True, text=True)
            self.assertFalse(list(Path(directory).glob("*.json")))
        self.assertEqual(result.returncode, 2)
        self.assertNotIn("Traceback", result.stderr)
        self.assertEqual(result.stdout, "")
        return result.stderr.strip().replace(str(path), "bad.toml")

    def line_of(self, text, prefix):
        return next(n for n, line in enumerate(text.splitlines(), 1) if line.startswith(prefix))

    def test_unsupported_function(self):
        text = model_text(let='r = "[-L*tan(theta), 0, -L*cos(theta)]"')
        self.assertEqual(self.run_on(text),
                         f"bad.toml:{self.line_of(text, 'r =')}: unsupported construct `tan(theta)` in let.r: "
                         "not a function of the model language")

    def test_unsupported_operator(self):
        text = model_text(V="m*g*r[2] % 2")
        self.assertRegex(self.run_on(text), rf"^bad\.toml:{self.line_of(text, 'V =')}: unsupported construct "
                                            r"`m\*g\*r\[2\] % 2` in energy\.V")

    def test_unsupported_table(self):
        text = model_text() + "\n[dissipation]\nD = \"0\"\n"
        self.assertRegex(self.run_on(text),
                         rf"^bad\.toml:{self.line_of(text, '[dissipation]')}: unsupported construct \[dissipation\]")

    def test_unsupported_domain(self):
        text = model_text().replace("abs(theta) < pi", "theta != 0")
        self.assertRegex(self.run_on(text), rf"^bad\.toml:{self.line_of(text, 'theta =')}: unsupported construct")

    def test_syntax_error(self):
        text = model_text(T="m/2*(dot(theta)^2")
        self.assertRegex(self.run_on(text), rf"^bad\.toml:{self.line_of(text, 'T =')}: syntax error in energy\.T: ")

    def test_toml_syntax_error(self):
        text = model_text().replace('name = "Test"', "name = Test")
        self.assertRegex(self.run_on(text), r"^bad\.toml:2: TOML syntax error: ")

    def test_semantic_errors(self):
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


if __name__ == "__main__":
    unittest.main()
