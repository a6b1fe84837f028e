"""The FMUs `crane fmu` writes, through FMPy: every model's FMU validates; FMPy builds the
binary again from the FMU's own sources; and an open-loop run under a given input signal (a
push of 50 N along x for one second) with a changed parameter reproduces `crane simulate` of
the same run, for model exchange (FMPy's CVODE) and co-simulation (the FMU's own RK4), while
the same run at the model file's parameter value does not."""

import os
import shutil
import subprocess
import tempfile
import unittest
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.build import build_platform_binary
from fmpy.validation import validate_fmu

from crane_casadi import crosscheck

ROOT = crosscheck.ROOT
MODELS = sorted(p.stem for p in crosscheck.MODELS_DIR.glob("*.toml"))
CRANE = [os.environ.get("CARGO", "cargo"), "run", "--release", "--quiet", "--bin", "crane", "--"]
STATES = ["x", "y", "alpha", "beta", "x_dot", "y_dot", "alpha_dot", "beta_dot"]
# both integrators run far below this (1e-8 for CVODE at rtol 1e-11, 1e-10 for RK4 at 1 ms)
TOLERANCE = 1e-6

SCENARIO = """title = "Open-loop swing of the overhead crane, pushed along x for one second"
model = "overhead_crane_3d"

[source]
paper = "none: the FMU against crane simulate"
section = "-"
figure = "-"

[parameters]
m_p = 100.0

[initial]
q = { alpha = 0.3, beta = 0.1 }
qd = { x = 0.5 }

[[disturbance]]
coordinate = "x"
start = 0.5
end = 1.5
value = 50.0

[simulation]
duration = 5.0
integrator = "dopri5"
rtol = 1e-11
atol = 1e-12
output_step = 0.01
"""


def crane(*args: str) -> None:
    subprocess.run([*CRANE, *args], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)


def push() -> np.ndarray[Any, Any]:
    """u.x = 50 N on [0.5, 1.5) s, else 0, as FMPy takes an input signal (a repeated time is a
    step), the same force as the scenario's disturbance on x."""
    rows = [(0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (0.5, 50.0, 0.0), (1.5, 50.0, 0.0), (1.5, 0.0, 0.0), (5.0, 0.0, 0.0)]
    return np.array(rows, dtype=[("time", float), ("u.x", float), ("u.y", float)])


def gap(result: np.ndarray[Any, Any], reference: np.ndarray[Any, Any]) -> float:
    """The largest difference of the states between an FMPy result and crane simulate's CSV, at
    the CSV's times (the last sample where FMPy repeats a time at a step of the input)."""
    times = result["time"]
    last = np.array([i for i in range(len(times)) if i + 1 == len(times) or times[i + 1] != times[i]])
    worst = 0.0
    for name in STATES:
        values = np.interp(reference["t"], times[last], result[name][last])
        worst = max(worst, float(np.max(np.abs(values - reference[name]))))
    return worst


class Fmus(unittest.TestCase):
    directory: tempfile.TemporaryDirectory[str]
    out: Path

    @classmethod
    def setUpClass(cls) -> None:
        cls.directory = tempfile.TemporaryDirectory()
        cls.out = Path(cls.directory.name)

    @classmethod
    def tearDownClass(cls) -> None:
        cls.directory.cleanup()

    def fmu(self, model_id: str) -> Path:
        path = self.out / f"{model_id}.fmu"
        if not path.exists():
            crane("fmu", model_id, "--out", str(path))
        return path

    def test_every_models_fmu_validates(self) -> None:
        self.assertTrue(MODELS, "no model files")
        for model_id in MODELS:
            with self.subTest(model=model_id):
                path = self.fmu(model_id)
                self.assertEqual(validate_fmu(str(path)), [])
                description = read_model_description(str(path), validate_model_structure=True)
                self.assertIsNotNone(description.modelExchange)
                self.assertIsNotNone(description.coSimulation)
                names = {v.name: v for v in description.modelVariables}
                model = crosscheck.load_model(crosscheck.MODELS_DIR / f"{model_id}.toml")
                for name, default in zip(model.parameters, model.defaults):
                    self.assertEqual(names[name].causality, "parameter")
                    self.assertEqual(names[name].variability, "tunable")
                    self.assertEqual(float(names[name].start), default)
                for name in model.coordinates:
                    self.assertEqual(names[name].causality, "output")
                    self.assertEqual(names[f"{name}_dot"].causality, "output")
                for name in model.inputs:
                    self.assertEqual(names[f"u.{name}"].causality, "input")
                self.assertEqual(len(description.derivatives), 2 * len(model.coordinates))
                self.assertEqual(description.numberOfContinuousStates, 2 * len(model.coordinates))

    def test_fmpy_builds_the_binary_from_the_sources(self) -> None:
        unzipped = self.out / "from_sources"
        with zipfile.ZipFile(self.fmu("overhead_crane_3d")) as archive:
            archive.extractall(unzipped)
        shutil.rmtree(unzipped / "binaries")
        build_platform_binary(unzipped)
        self.assertTrue((unzipped / "binaries" / "linux64" / "overhead_crane_3d.so").exists())
        result = simulate_fmu(str(unzipped), fmi_type="CoSimulation", stop_time=1.0, output=["alpha"])
        self.assertEqual(result["alpha"][-1], 0.0, "at rest at the bottom it stays there")

    def test_an_open_loop_run_reproduces_crane_simulate(self) -> None:
        scenario = self.out / "swing.toml"
        scenario.write_text(SCENARIO)
        crane("simulate", str(scenario), "--out", str(self.out / "runs"))
        reference = np.genfromtxt(self.out / "runs" / "swing.csv", delimiter=",", names=True)
        start = {"m_p": 100.0, "alpha": 0.3, "beta": 0.1, "x_dot": 0.5}
        path = str(self.fmu("overhead_crane_3d"))
        common: dict[str, Any] = {"stop_time": 5.0, "output_interval": 0.01, "input": push(), "output": STATES}
        exchange = simulate_fmu(path, fmi_type="ModelExchange", relative_tolerance=1e-11, start_values=start, **common)
        cosimulation = simulate_fmu(path, fmi_type="CoSimulation", start_values=start, **common)
        self.assertLess(gap(exchange, reference), TOLERANCE)
        self.assertLess(gap(cosimulation, reference), TOLERANCE)
        # the parameter reaches the model: the model file's payload mass gives another run
        default = {**start, "m_p": 160.0}
        other = simulate_fmu(path, fmi_type="CoSimulation", start_values=default, **common)
        self.assertGreater(gap(other, reference), 1e3 * TOLERANCE)


if __name__ == "__main__":
    unittest.main()
