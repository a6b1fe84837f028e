"""The comparison of a CasADi fixture with the generated code's `crane eval` output
(crane_casadi.rust), on hand-made outputs: no subprocess, no Rust build."""

import contextlib
import copy
import io
import json
import math
import os
import unittest
from collections.abc import Sequence
from pathlib import Path
from typing import Any
from unittest import mock

from crane_casadi import crosscheck, rust


def fixture_with_inputs() -> dict[str, Any]:
    """A fixture of two samples of a two-coordinate model with one input, as crosscheck writes it."""
    sample = {
        "params": {"m": 2.0, "L": 1.5},
        "q": [0.1, -0.25],
        "qd": [1e-05, -2.0],
        "M": [[3.0, 0.5], [0.5, 2.0]],
        "C": [[0.0, -0.125], [0.25, 0.0]],
        "G": [0.0, 9.81],
        "Mdot": [[0.0, 1e-3], [1e-3, 0.0]],
        "T": 4.5,
        "V": -12.0,
        "u": [0.75],
        "B": [[1.0], [0.0]],
        "tau": [0.75, -0.2],
    }
    second = copy.deepcopy(sample)
    second["q"] = [-0.3, 0.4]
    second["M"] = [[3.1, 0.4], [0.4, 2.2]]
    return {
        "model": "cart",
        "coordinates": ["x", "theta"],
        "parameters": ["m", "L"],
        "inputs": ["F"],
        "samples": [sample, second],
    }


def crane_eval(fixture: dict[str, Any], number: int) -> dict[str, Any]:
    """What `crane eval` prints at sample `number`: its quantities, with the coordinates and inputs."""
    sample = fixture["samples"][number]
    output = {key: copy.deepcopy(sample[key]) for key in (*rust.QUANTITIES, "B", "tau", "q", "qd", "u", "params")}
    output.update(model=fixture["model"], coordinates=fixture["coordinates"], inputs=fixture["inputs"])
    return output


class Compare(unittest.TestCase):
    def test_equal_outputs_agree(self) -> None:
        fixture = fixture_with_inputs()
        comparison = rust.compare(fixture, [crane_eval(fixture, k) for k in range(2)])
        self.assertTrue(comparison.agrees)
        self.assertEqual(comparison.samples, 2)
        self.assertEqual(comparison.largest, 0.0)
        self.assertEqual(
            rust.report("models/cart.toml", comparison),
            [
                "models/cart.toml: CasADi and the generated code agree at 2 samples "
                "(largest relative difference 0.0e+00)"
            ],
        )

    def test_rounding_differences_agree_and_the_largest_is_reported(self) -> None:
        fixture = fixture_with_inputs()
        evaluations = [crane_eval(fixture, k) for k in range(2)]
        evaluations[1]["M"][0][1] += 3.1e-15 * 3.1  # relative to M's largest entry, 3.1
        evaluations[0]["T"] *= 1 + 1e-16
        comparison = rust.compare(fixture, evaluations)
        self.assertTrue(comparison.agrees)
        self.assertAlmostEqual(comparison.largest, 3.1e-15, delta=1e-16)
        self.assertIn("(largest relative difference 3.1e-15)", rust.report("m.toml", comparison)[0])

    def test_near_zero_entries_are_measured_at_the_scale_of_their_matrix(self) -> None:
        fixture = fixture_with_inputs()
        evaluations = [crane_eval(fixture, k) for k in range(2)]
        # M's largest entry is 3: 2.5e-9 on its entry 0.5 (or on a 0) is a relative 8.3e-10, within 1e-9.
        evaluations[0]["M"][0][1] += 2.5e-9
        evaluations[0]["Mdot"][0][0] = 2.5e-12
        self.assertTrue(rust.compare(fixture, evaluations).agrees)
        evaluations[0]["M"][0][1] += 1e-9
        comparison = rust.compare(fixture, evaluations)
        self.assertFalse(comparison.agrees)
        (difference,) = comparison.differences
        self.assertEqual((difference.sample, difference.quantity, difference.entry), (0, "M", (0, 1)))
        self.assertAlmostEqual(difference.relative, 3.5e-9 / 3.0, delta=1e-15)

    def test_a_quantity_below_1_is_compared_at_scale_1(self) -> None:
        fixture = fixture_with_inputs()
        evaluations = [crane_eval(fixture, k) for k in range(2)]
        # C's largest entry is 0.25; rounding noise about 0 agrees, a difference of 2e-9 does not.
        evaluations[0]["C"][0][0] = 5e-10
        self.assertTrue(rust.compare(fixture, evaluations).agrees)
        evaluations[0]["C"][0][0] = 2e-9
        (difference,) = rust.compare(fixture, evaluations).differences
        self.assertEqual((difference.quantity, difference.entry), ("C", (0, 0)))
        self.assertAlmostEqual(difference.relative, 2e-9)

    def test_a_disagreement_names_the_quantity_the_entry_and_the_sample(self) -> None:
        fixture = fixture_with_inputs()
        evaluations = [crane_eval(fixture, k) for k in range(2)]
        evaluations[1]["M"][1][0] = 0.41  # CasADi: 0.4
        evaluations[0]["G"][1] = 9.8
        evaluations[1]["V"] = -12.5
        comparison = rust.compare(fixture, evaluations)
        self.assertFalse(comparison.agrees)
        found = {(d.sample, d.quantity, d.entry) for d in comparison.differences}
        self.assertEqual(found, {(1, "M", (1, 0)), (0, "G", (1,)), (1, "V", ())})
        lines = rust.report("models/cart.toml", comparison)
        self.assertTrue(
            lines[0].startswith(
                "models/cart.toml: CasADi and the generated code DISAGREE in G, M, V at 2 of 2 samples"
            ),
            lines[0],
        )
        text = "\n".join(lines)
        self.assertIn("sample 1: M[1][0]: CasADi 0.4, generated code 0.41", text)
        self.assertIn("sample 0: G[1]: CasADi 9.81, generated code 9.8", text)
        self.assertIn("sample 1: V: CasADi -12.0, generated code -12.5", text)

    def test_inputs_are_compared_only_when_the_model_has_some(self) -> None:
        fixture = fixture_with_inputs()
        evaluations = [crane_eval(fixture, k) for k in range(2)]
        evaluations[0]["tau"][1] = 0.0
        comparison = rust.compare(fixture, evaluations)
        self.assertEqual([(d.quantity, d.entry) for d in comparison.differences], [("tau", (1,))])

        fixture["inputs"] = []
        for sample, evaluation in zip(fixture["samples"], evaluations, strict=True):
            sample["B"], sample["u"] = [[], []], []
            evaluation["B"], evaluation["inputs"] = [[], []], []
        self.assertTrue(rust.compare(fixture, evaluations).agrees)

    def test_shapes_and_names_that_differ_are_reported(self) -> None:
        fixture = fixture_with_inputs()
        evaluations = [crane_eval(fixture, k) for k in range(2)]
        evaluations[0]["M"] = [3.0, 0.5, 0.5, 2.0]  # flat instead of rows
        evaluations[1]["coordinates"] = ["theta", "x"]
        del evaluations[1]["B"]
        comparison = rust.compare(fixture, evaluations)
        self.assertFalse(comparison.agrees)
        text = "\n".join(rust.report("m.toml", comparison))
        self.assertIn("sample 0: M is 2x2 in CasADi's fixture but a vector of 4 from the generated code", text)
        self.assertIn("sample 1: the generated code has the coordinates ['theta', 'x']", text)
        self.assertIn("sample 1: the generated code gave no B", text)
        self.assertIn("cannot be compared", text)

    def test_non_finite_values_disagree(self) -> None:
        fixture = fixture_with_inputs()
        evaluations = [crane_eval(fixture, k) for k in range(2)]
        evaluations[0]["T"] = math.nan
        comparison = rust.compare(fixture, evaluations)
        self.assertEqual([(d.quantity, d.relative) for d in comparison.differences], [("T", math.inf)])

    def test_the_list_of_differences_is_cut(self) -> None:
        fixture = fixture_with_inputs()
        evaluations = [crane_eval(fixture, k) for k in range(2)]
        for evaluation in evaluations:
            evaluation["M"] = [[x + 1.0 for x in row] for row in evaluation["M"]]
            evaluation["Mdot"] = [[x + 1.0 for x in row] for row in evaluation["Mdot"]]
        lines = rust.report("m.toml", rust.compare(fixture, evaluations))
        self.assertEqual(len(lines), 1 + rust.LISTED + 1)
        self.assertEqual(lines[-1], f"  ... and {16 - rust.LISTED} more")

    def test_a_real_fixture_agrees_with_itself(self) -> None:
        fixture = crosscheck.build_fixture(crosscheck.load_model(crosscheck.MODELS_DIR / "overhead_crane_winch.toml"))
        self.assertTrue(fixture["inputs"])
        evaluations = [
            {**sample, "coordinates": fixture["coordinates"], "inputs": fixture["inputs"]}
            for sample in json.loads(crosscheck.render(fixture))["samples"]
        ]
        comparison = rust.compare(fixture, evaluations)
        self.assertTrue(comparison.agrees)
        self.assertEqual(comparison.samples, 20)


class Arguments(unittest.TestCase):
    def test_eval_arguments_give_every_number_exactly(self) -> None:
        fixture = fixture_with_inputs()
        sample = fixture["samples"][0]
        sample["q"][0] = 0.1 + 0.2  # 0.30000000000000004
        arguments = rust.eval_arguments("cart", sample, fixture["inputs"])
        self.assertEqual(
            arguments,
            [
                "eval",
                "cart",
                "--q",
                "0.30000000000000004,-0.25",
                "--qd",
                "1e-05,-2.0",
                "--param",
                "m=2.0",
                "--param",
                "L=1.5",
                "--u",
                "F=0.75",
            ],
        )
        self.assertNotIn("--u", rust.eval_arguments("cart", sample, []))


class FakeCrane:
    """A runner that answers `crane eval` from a fixture, or with an error."""

    def __init__(self, fixture: dict[str, Any], error: str | None = None) -> None:
        self.fixture = fixture
        self.error = error
        self.commands: list[list[str]] = []

    def __call__(self, command: Sequence[str]) -> tuple[int, str, str]:
        self.commands.append(list(command))
        if self.error:
            return 2, "", self.error
        q = [float(x) for x in command[command.index("--q") + 1].split(",")]
        (number,) = [k for k, s in enumerate(self.fixture["samples"]) if s["q"] == q]
        return 0, json.dumps(crane_eval(self.fixture, number)) + "\n", ""


class SecondOpinion(unittest.TestCase):
    def run_opinion(
        self, runner: FakeCrane, root: Path = Path("/nonexistent"), path: Path = Path("/nonexistent/models/cart.toml")
    ) -> tuple[int, str, str]:
        crane = rust.Crane(root, runner)
        crane.built = True  # as if target/release/crane were there
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            status = rust.second_opinion(path, "models/cart.toml", runner.fixture, crane)
        return status, out.getvalue(), err.getvalue()

    def test_agreement_is_one_line_and_status_0(self) -> None:
        runner = FakeCrane(fixture_with_inputs())
        status, out, err = self.run_opinion(runner)
        self.assertEqual((status, err), (0, ""))
        self.assertEqual(
            out,
            "models/cart.toml: CasADi and the generated code agree at 2 samples "
            "(largest relative difference 0.0e+00)\n",
        )
        self.assertEqual(len(runner.commands), 2)
        self.assertEqual(runner.commands[0][1:3], ["eval", "cart"])

    def test_an_unknown_model_says_to_generate_first(self) -> None:
        runner = FakeCrane(
            fixture_with_inputs(),
            error="error: invalid value 'cart' for '<MODEL>': unknown model "
            "`cart`; models: simple_pendulum\n\nFor more information, "
            "try '--help'.\n",
        )
        status, out, err = self.run_opinion(runner)
        self.assertEqual((status, out), (1, ""))
        self.assertIn("the generated code has no model `cart` yet", err)
        self.assertIn("cargo run --release -p build-tools -- generate", err)

    def test_another_failure_is_reported_with_the_sample(self) -> None:
        runner = FakeCrane(fixture_with_inputs(), error="error: q = 9 is outside the domain of theta\n")
        status, _, err = self.run_opinion(runner)
        self.assertEqual(status, 1)
        self.assertIn("cannot evaluate the generated code at sample 0", err)
        self.assertIn("error: q = 9 is outside the domain of theta", err)

    def test_the_binary_is_looked_for_in_the_target_directory_else_cargo_runs_it(self) -> None:
        environment = {k: v for k, v in os.environ.items() if k not in ("CARGO_TARGET_DIR", "CARGO")}
        with mock.patch.dict(os.environ, environment, clear=True):
            crane = rust.Crane(Path("/nonexistent"))
            self.assertFalse(crane.built)
            self.assertEqual(crane.command(), ["cargo", "run", "--release", "--quiet", "--bin", "crane", "--"])
            self.assertEqual(crane.binary, Path("/nonexistent/target/release/crane"))
        with mock.patch.dict(os.environ, {"CARGO_TARGET_DIR": "elsewhere"}):
            self.assertEqual(rust.Crane(Path("/nonexistent")).binary, Path("/nonexistent/elsewhere/release/crane"))


if __name__ == "__main__":
    unittest.main()
