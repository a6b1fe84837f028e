"""Models read from a file at run time (`Model.from_file`): every shipped model file against its
compiled twin for every quantity over a batch of random states; a crane that is in no model
folder against CasADi's own derivation of the same file; an edit of the file seen at once; and
the diagnostics of a bad file, with its line and column."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import ROOT
from hypothesis import given, settings
from hypothesis import strategies as st

import crane_lagrange as cl

MODELS = sorted((ROOT / "models").glob("*.toml"))

# a trolley with an elastic rope: no model of the workspace, written for this test
ELASTIC = """
[model]
name = "ElasticRopeTrolley"
title = "Trolley with a pendulum on an elastic rope, rope drag and a drive force"
source = "a test crane of crane-py's tests"

[coordinates]
x     = { unit = "m",   doc = "trolley position" }
theta = { unit = "rad", domain = "abs(theta) < pi", doc = "swing angle" }
l     = { unit = "m",   domain = "l > 0", doc = "rope length" }

[parameters]
m_t = { value = 20,   unit = "kg",    doc = "trolley mass" }
m   = { value = 5,    unit = "kg",    doc = "payload mass" }
k   = { value = 4000, unit = "N/m",   doc = "rope stiffness" }
l0  = { value = 1.5,  unit = "m",     doc = "unstretched rope length" }
c   = { value = 3,    unit = "N s/m", doc = "trolley friction" }
g   = { value = 9.81, unit = "m/s^2", doc = "gravity" }

[inputs]
F = { unit = "N", min = -300, max = 300, doc = "drive force on the trolley" }

[let]
p = "[x + l*sin(theta), 0, -l*cos(theta)]"

[energy]
T = "m_t/2*dot(x)^2 + m/2*norm2(dt(p))"
V = "m*g*p[2] + k/2*(l - l0)^2"

[dissipation]
D = "c/2*dot(x)^2"

[forces.drive]
on = "x"
force = "F"
doc = "the trolley drive"
"""


def states(model: cl.Model, count: int, seed: int) -> tuple[np.ndarray[Any, Any], ...]:
    rng = np.random.default_rng(seed)
    columns = []
    for c in model.coordinates:
        low = -1.0 if c["lower"] is None else c["lower"]
        high = 1.0 if c["upper"] is None else min(c["upper"], low + 3.0)
        if c["upper"] is None and c["lower"] is not None:
            low, high = c["lower"] + 0.5, c["lower"] + 3.0
        columns.append(low + (0.05 + 0.9 * rng.random(count)) * (high - low))
    n, m = len(model.coordinates), len(model.inputs)
    q = np.column_stack(columns)
    return q, rng.uniform(-1, 1, (count, n)), rng.uniform(-1, 1, (count, n)), rng.uniform(-1, 1, (count, m))


def close(a: Any, b: Any, what: str) -> None:
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape, what
    scale = max(1.0, float(np.max(np.abs(b))) if b.size else 1.0)
    assert np.max(np.abs(a - b), initial=0.0) <= 1e-10 * scale, what


def quantities(model: cl.Model, q: Any, qd: Any, qdd: Any, u: Any) -> dict[str, Any]:
    tau = model.generalized_forces(q, qd, u)
    return {
        "M, C, G": model.mass_coriolis_gravity(q, qd),
        "Mdot": model.mass_matrix_dot(q, qd),
        "T": model.kinetic_energy(q, qd),
        "V": model.potential_energy(q),
        "B": model.input_matrix(q),
        "tau": tau,
        "inverse dynamics": model.inverse_dynamics_derivatives(q, qd, qdd),
        "forward dynamics": model.forward_dynamics(q, qd, tau),
        "from inputs": model.forward_dynamics_from_inputs(q, qd, u),
        "derivatives": model.forward_dynamics_derivatives(q, qd, tau),
    }


@pytest.mark.parametrize("path", MODELS, ids=[p.stem for p in MODELS])
def test_a_model_read_at_run_time_is_its_compiled_twin(path: Path) -> None:
    compiled = cl.Model(path.stem, g=9.5)
    read = cl.Model.from_file(path, g=9.5)
    assert read.file == str(path) and compiled.file is None
    for key in ("id", "title", "source", "coordinates", "parameters", "inputs", "parameter_values"):
        assert getattr(read, key) == getattr(compiled, key), key
    q, qd, qdd, u = states(compiled, 40, 3)
    ours, theirs = quantities(read, q, qd, qdd, u), quantities(compiled, q, qd, qdd, u)
    for name, value in ours.items():
        pairs = zip(value, theirs[name]) if isinstance(value, tuple) else [(value, theirs[name])]
        for a, b in pairs:
            close(a, b, f"{path.stem}: {name}")
    A, B = read.linearize(q[0], qd[0], u[0])
    A2, B2 = compiled.linearize(q[0], qd[0], u[0])
    close(A, A2, "A")
    close(B, B2, "B")


def test_a_new_crane_from_its_file_is_what_casadi_derives_from_it(tmp_path: Path) -> None:
    crosscheck = pytest.importorskip("crane_casadi.crosscheck")
    path = tmp_path / "elastic_rope_trolley.toml"
    path.write_text(ELASTIC, encoding="utf-8")
    model = cl.Model.from_file(path)
    assert [c["name"] for c in model.coordinates] == ["x", "theta", "l"]
    assert [i["name"] for i in model.inputs] == ["F"]
    reference = crosscheck.load_model(path)
    terms = crosscheck.derive(reference)
    applied = crosscheck.applied_forces(reference)
    inverse = crosscheck.inverse_dynamics(reference)
    p = np.array([parameter["default"] for parameter in model.parameters])
    q, qd, qdd, u = states(model, 25, 11)
    for k in range(len(q)):
        M, C, G, Mdot, T, V = (np.array(x) for x in terms(q[k], qd[k], p))
        close(model.mass_matrix(q[k]), M, "M")
        close(model.coriolis_matrix(q[k], qd[k]), C, "C")
        close(model.gravity_vector(q[k]), G.ravel(), "G")
        close(model.mass_matrix_dot(q[k], qd[k]), Mdot, "Mdot")
        close(model.kinetic_energy(q[k], qd[k]), T.item(), "T")
        close(model.potential_energy(q[k]), V.item(), "V")
        B, tau = (np.array(x) for x in applied(q[k], qd[k], u[k], p)[:2])
        close(model.input_matrix(q[k]), B, "B")
        close(model.generalized_forces(q[k], qd[k], u[k]), tau.ravel(), "tau")
        ID, by_q, by_qd = (np.array(x) for x in inverse(q[k], qd[k], qdd[k], p))
        got = model.inverse_dynamics_derivatives(q[k], qd[k], qdd[k])
        close(got[0], ID.ravel(), "ID")
        close(got[1], by_q, "dID/dq")
        close(got[2], by_qd, "dID/dqd")
        # q̈ under the inputs solves CasADi's inverse dynamics for them
        qdd_u = model.forward_dynamics_from_inputs(q[k], qd[k], u[k])
        residual = np.array(inverse(q[k], qd[k], qdd_u, p)[0]).ravel() - tau.ravel()
        close(residual, np.zeros(3), "M qdd + C qd + G - tau")


def test_an_edited_file_is_seen_at_once(tmp_path: Path) -> None:
    path = tmp_path / "elastic_rope_trolley.toml"
    path.write_text(ELASTIC, encoding="utf-8")
    q = np.array([0.0, 0.2, 1.6])
    before = cl.Model.from_file(path).gravity_vector(q)
    path.write_text(ELASTIC.replace("k   = { value = 4000", "k   = { value = 8000"), encoding="utf-8")
    after = cl.Model.from_file(path).gravity_vector(q)
    # the spring's force on l, k (l - l0), doubles; nothing else changes
    assert after[2] - before[2] == pytest.approx(4000 * (1.6 - 1.5), rel=1e-12)
    assert after[:2] == pytest.approx(before[:2], rel=1e-15)
    assert cl.Model.from_file(path, k=4000.0).gravity_vector(q) == pytest.approx(before, rel=1e-15)


def test_a_bad_file_raises_with_its_line_and_column(tmp_path: Path) -> None:
    path = tmp_path / "broken.toml"
    path.write_text(ELASTIC.replace('V = "m*g*p[2]', 'V = "m*g*p[2] + qq'), encoding="utf-8")
    with pytest.raises(cl.CraneError, match=rf"{path}:\d+:\d+: error: .*`qq`"):
        cl.Model.from_file(path)
    with pytest.raises(cl.CraneError, match="No such file"):
        cl.Model.from_file(tmp_path / "missing.toml")
    with pytest.raises(cl.CraneError, match="not a regular file"):
        cl.Model.from_file(tmp_path)
    path.write_text(ELASTIC, encoding="utf-8")
    with pytest.raises(cl.CraneError, match="`mass` is not a parameter"):
        cl.Model.from_file(path, mass=3.0)
    model = cl.Model.from_file(path, m=7.0)
    assert repr(model) == f"Model.from_file({str(path)!r}, m=7.0)"
    with pytest.raises(cl.CraneError, match="outside its domain `l > 0`"):
        model.mass_matrix(np.array([0.0, 0.1, -1.0]))


@settings(max_examples=25, deadline=None)
@given(st.integers(min_value=0, max_value=2**31 - 1))
def test_a_batch_of_a_file_model_is_its_single_calls(seed: int) -> None:
    model = cl.Model.from_file(ROOT / "models" / "knuckle_boom_crane.toml")
    q, qd, _, u = states(model, 5, seed)
    A = model.forward_dynamics_from_inputs(q, qd, u)
    for k in range(5):
        assert np.array_equal(A[k], model.forward_dynamics_from_inputs(q[k], qd[k], u[k]))
