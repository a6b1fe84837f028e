"""The CasADi external functions of `build-tools export casadi`, loaded with
`casadi.external`, against CasADi's own derivation of the same model file: ẋ and its
Jacobian at random states (CasADi cannot differentiate an external function itself, so a
Jacobian that agrees is ours), a refused state as an error, and one optimal-control problem
solved with each plant to the same optimum."""

import math
import tempfile
import unittest
from pathlib import Path

import casadi as ca

from crane_casadi import crosscheck, external

MODELS = sorted(p.stem for p in crosscheck.MODELS_DIR.glob("*.toml"))
# each entry within this fraction of the largest entry of its quantity (at least 1)
TOLERANCE = 1e-9


def worst(a: ca.DM, b: ca.DM) -> float:
    """The largest difference between `a` and `b`, relative to the largest entry of `b`
    (infinite when their shapes differ, 0 when both are empty)."""
    if a.shape != b.shape:
        return math.inf
    if b.numel() == 0:
        return 0.0
    scale = max(1.0, float(ca.mmax(ca.fabs(b))))
    return float(ca.mmax(ca.fabs(a - b))) / scale


class ExternalFunctions(unittest.TestCase):
    directory: tempfile.TemporaryDirectory[str]
    out: Path

    @classmethod
    def setUpClass(cls) -> None:
        cls.directory = tempfile.TemporaryDirectory()
        cls.out = Path(cls.directory.name)

    @classmethod
    def tearDownClass(cls) -> None:
        cls.directory.cleanup()

    def test_every_model_agrees_with_casadis_own_derivation(self) -> None:
        self.assertTrue(MODELS, "no model files")
        for model_id in MODELS:
            with self.subTest(model=model_id):
                ours = external.build(model_id, self.out / model_id)
                theirs = external.own(model_id)
                self.assertEqual(ours.size1_in(0), theirs.size1_in(0))
                self.assertEqual(ours.size1_in(1), theirs.size1_in(1))
                jac_ours, jac_theirs = ours.jacobian(), theirs.jacobian()
                x, u = external.states(model_id, 20)
                for k in range(x.size2()):
                    xk, uk = x[:, k], u[:, k]
                    self.assertLess(worst(ours(xk, uk), theirs(xk, uk)), TOLERANCE, f"xdot at state {k}")
                    nominal = ca.DM(xk.size1(), 1)
                    for a, b, name in zip(jac_ours(xk, uk, nominal), jac_theirs(xk, uk, nominal), ["x", "u"]):
                        self.assertLess(worst(a, b), TOLERANCE, f"d xdot / d {name} at state {k}")

    def test_a_state_without_accelerations_is_an_error_not_nan(self) -> None:
        model_id = "overhead_crane_3d"
        ours = external.build(model_id, self.out / "refused")
        x, u = external.states(model_id, 1)
        x[2] = math.nan
        with self.assertRaises(RuntimeError):
            ours(x, u)
        with self.assertRaises(RuntimeError):
            ours.jacobian()(x, u, ca.DM(x.size1(), 1))

    def test_the_transfer_problem_has_the_same_optimum_with_either_plant(self) -> None:
        model_id = "overhead_crane_3d"
        ours = external.transfer(external.build(model_id, self.out / "transfer"))
        theirs = external.transfer(external.own(model_id))
        self.assertAlmostEqual(ours.objective / theirs.objective, 1.0, delta=1e-8)
        scale = max(1.0, max(abs(v) for v in theirs.w))
        gap = max(abs(a - b) for a, b in zip(ours.w, theirs.w, strict=True))
        self.assertLess(gap / scale, 1e-6)
        # the optimum moves the crane: the problem is not met by doing nothing
        self.assertGreater(theirs.objective, 1.0)


if __name__ == "__main__":
    unittest.main()
