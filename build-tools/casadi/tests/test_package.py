"""The package as a package: its launchers, its imports and its controller modules."""

import subprocess
import sys
import tempfile
import textwrap
import unittest
from pathlib import Path

from crane_casadi import simulate

HERE = Path(__file__).resolve().parents[1]  # build-tools/casadi
LAUNCHERS = ("crosscheck", "simulate", "riccati_fixture", "bench", "dynamics_c", "optimize")


class Launchers(unittest.TestCase):
    def test_every_launcher_runs_its_module(self) -> None:
        for name in LAUNCHERS:
            with self.subTest(name):
                result = subprocess.run(
                    [sys.executable, str(HERE / f"{name}.py"), "--help"], capture_output=True, text=True, check=False
                )
                self.assertEqual(result.returncode, 0, result.stderr)
                self.assertIn("usage:", result.stdout)

    def test_a_missing_dependency_is_one_line_with_the_install_command(self) -> None:
        # -S: without site-packages, so casadi cannot be imported (the package beside the launcher can)
        result = subprocess.run(
            [sys.executable, "-S", str(HERE / "crosscheck.py"), "--check"], capture_output=True, text=True, check=False
        )
        self.assertEqual(result.returncode, 2)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn("the Python module `", result.stderr)
        self.assertIn("python3 -m pip install -e ", result.stderr)

    def test_no_module_edits_the_module_path(self) -> None:
        sources = [*HERE.glob("*.py"), *(HERE / "crane_casadi").rglob("*.py"), *(HERE / "tests").glob("*.py")]
        self.assertGreater(len(sources), 10)
        offenders = [
            path.name
            for path in sources
            if path != Path(__file__).resolve() and "sys." + "path" in path.read_text(encoding="utf-8")
        ]
        self.assertEqual(offenders, [])


class Controllers(unittest.TestCase):
    def test_the_package_laws_are_its_controllers_subpackage(self) -> None:
        registry = simulate.Registry()
        self.assertEqual(registry.problems, [])
        law = registry.laws["egeland_damping"]
        self.assertEqual(law.module, simulate.CONTROLLERS_DIR / "egeland.py")
        self.assertEqual(law.function.__module__, "crane_casadi.controllers.egeland")

    def test_a_folder_of_modules_imports_its_helpers_relatively_and_is_read_anew(self) -> None:
        with tempfile.TemporaryDirectory() as directory:
            folder = Path(directory)
            (folder / "_shared.py").write_text("GAIN = 2.0\n", encoding="utf-8")
            module = textwrap.dedent("""\
                from ._shared import GAIN


                def law(ctx):
                    return [GAIN * ctx.coordinate(c) for c in ctx.actuated]


                LAWS = {"NAME": {"gains": (), "law": law}}
                """)
            (folder / "mine.py").write_text(module.replace("NAME", "first"), encoding="utf-8")
            first = simulate.Registry(folder)
            self.assertEqual(first.problems, [])
            self.assertEqual(list(first.laws), ["first"])
            (folder / "mine.py").write_text(module.replace("NAME", "second"), encoding="utf-8")
            second = simulate.Registry(folder)
            self.assertEqual(list(second.laws), ["second"])
            self.assertNotEqual(first.laws["first"].function.__module__, second.laws["second"].function.__module__)


if __name__ == "__main__":
    unittest.main()
