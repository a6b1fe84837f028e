#!/usr/bin/env python3
"""Independent CasADi simulation of the scenario files (docs/scenarios.md).

Every scenarios/<name>.toml is read with a reader of its own, its model is
derived by crosscheck.py (M, C, G from T and V; the inputs, B(q) and the
generalized force tau(q, q', u) = B(q) u + Q(q, q') - dD/dq' from [inputs],
[forces] and [dissipation]), its control law is taken from the Python laws in
the package crane_casadi.controllers (build-tools/casadi/crane_casadi/controllers/*.py,
each module a `LAWS` dict, called with the `ctx` of class Context below: a law gives SX
expressions of t, q and q', or, as nmpc does, a numeric law evaluated at each sample), and the
closed loop

    M(q) q'' + C(q, q') q' + G(q) = tau_plant(q, q', u) + tau_disturbance,
    tau_plant(q, q', u) = tau(q, q', u[:m]) + sum_k e_(a_k) u[m + k]

is integrated with CasADi's CVODES (Adams, without Jacobians; BDF where that
fails). The trajectory on the output grid is written as the JSON fixture
tests/fixtures/trajectories/<name>.json that the Rust trajectory is compared
against.

Tolerances: a dopri5 scenario is integrated with its own rtol and atol; an rk4
scenario with rtol 1e-10, atol 1e-12, since its fixture stands for the exact
solution that the fixed-step Rust result is compared to. CVODES is restarted at
every discontinuity (controller samples, disturbance window edges) so that no
step straddles one; a continuous law (sample_time = 0) is part of the ODE.

The plant's inputs u are the model's m inputs in model order (for a model with
`actuated = true` flags, one per flagged coordinate, named after it), then one
unit generalized force per coordinate a_k of the scenario's top-level
`actuated = [...]`, in its order, named after that coordinate: `actuated` adds
actuators to the model's inputs, it does not replace them. A coordinate that is
not the model's, that is listed twice, or that a model input already drives
alone with unit gain (its column of B is the constant e_i) is an error. The
names of the plant's inputs are what `u.<name>` in a claim and the keys of
controller.saturation refer to; a claim's signal is a coordinate `x`, a velocity
`x_dot`, an input `u.<name>` or the plant's generalized force `tau.x` on a
coordinate (tau_plant at the output sample, without disturbances). The model's
own applied forces and dissipation act in every run, open loop (u = 0) too.

Where docs/scenarios.md leaves a choice, the reading here is: a sampled law is
sampled at k sample_time < duration, and u on the grid is the hold's value
(right-continuous: a sample instant on the grid shows the new input; the end
shows the last sample's); the noise draws one normal per sample for every
coordinate with a std > 0, in model order; a claim without `compare` is
"within"; domains are checked on the output samples only, `<=` and `>=`
bounds belonging to the domain; "stop" keeps the samples before the first one
outside and records that one in `stopped`. The fixture holds the samples kept,
`u` the plant's inputs applied at each, in plant order (after saturation).

Usage (paths are relative to the working directory; without any, every
scenarios/*.toml of the repository is used):

    simulate.py [SCENARIO.toml ...]          write the fixtures
    simulate.py --check [SCENARIO.toml ...]  compare with the fixtures on disk
    simulate.py --out DIR ...                use DIR instead of tests/fixtures/trajectories
    simulate.py --claims ...                 also print each [[claims]] entry with our value
    simulate.py --laws                       list the laws of the controller modules
    simulate.py --estimate-error ...         also integrate at 1/100 of the tolerances and
                                             print the largest difference (the fixture's error)

Exit status: 0 on success; 1 if --check finds stale, missing or orphaned
fixtures; 2 if a scenario, its model or a controller module cannot be used
(reported as `file:line:col: message`, or `file:line: message` for the model
and controller files).
"""

import argparse
import ast
import bisect
import contextlib
import dataclasses
import importlib
import importlib.machinery
import importlib.util
import itertools
import json
import math
import re
import sys
import time
import tomllib
import traceback
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar, TypeAlias

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from crane_casadi import controllers, crosscheck
from crane_casadi.crosscheck import Json, ModelError, show

ROOT = crosscheck.ROOT
MODELS_DIR = crosscheck.MODELS_DIR
SCENARIOS_DIR = ROOT / "scenarios"
CONTROLLERS_PACKAGE = controllers.__name__
CONTROLLERS_DIR = Path(controllers.__file__).resolve().parent
FIXTURES_DIR = ROOT / "tests" / "fixtures" / "trajectories"

CHECK_TOLERANCE = crosscheck.CHECK_TOLERANCE
RK4_REFERENCE_RTOL, RK4_REFERENCE_ATOL = 1e-10, 1e-12
# Times closer than this fraction of the smallest grid spacing are one instant:
# k * sample_time and j * output_step differ in the last bits when they coincide.
MERGE_FRACTION = 1e-9
# Steps CVODES may take between two output times: CasADi's default gives up on a
# long output step of a fast closed loop at tight tolerances.
MAX_NUM_STEPS = 1_000_000

LAW_NAME = re.compile(r"[a-z][a-z0-9_]*\Z")
IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")

METRICS = ("final", "max_abs", "max_abs_after", "max", "min", "settling_time", "rms_after")
METRIC_KEYS = {"max_abs_after": ("after",), "rms_after": ("after",), "settling_time": ("band",)}
COMPARES = ("within", "at_most", "at_least")
VERDICTS = ("agrees", "disagrees")

TOP_KEYS = (
    "title",
    "model",
    "actuated",
    "source",
    "parameters",
    "initial",
    "target",
    "controller",
    "disturbance",
    "noise",
    "simulation",
    "claims",
)
SOURCE_KEYS = ("paper", "section", "figure")
CONTROLLER_KEYS = ("law", "sample_time", "gains", "believed", "saturation")
DISTURBANCE_KEYS = ("coordinate", "start", "end", "value")
NOISE_KEYS = ("std", "seed")
SIMULATION_KEYS = (
    "duration",
    "integrator",
    "rtol",
    "atol",
    "step",
    "output_step",
    "on_domain_exit",
    "max_evaluations",
)
CLAIM_KEYS = ("text", "where", "metric", "signal", "paper", "compare", "tolerance", "why", "verdict", "after", "band")


# A key path in a scenario file: table and key names, and the indices of array entries.
KeyPath: TypeAlias = tuple[str | int, ...]
Position: TypeAlias = tuple[int, int]
# (lower, upper, lower inclusive, upper inclusive) of a coordinate's domain
DomainBound: TypeAlias = tuple[float | None, float | None, bool, bool]
Vector: TypeAlias = NDArray[np.float64]


class ScenarioError(Exception):
    """A scenario, model or controller the simulation cannot use; the text says where."""


# -- positions in a TOML file ---------------------------------------------------


class Positions:
    """Line and column (both from 1) of every key and value of a TOML file.

    tomllib keeps no positions. The file has already been parsed by tomllib
    when this scans it, so the scan only needs to follow the structure, not to
    reject anything: table headers, arrays of tables (their entries are
    numbered from 0, as in the parsed data), dotted keys, inline tables and
    arrays, strings of the four kinds and comments."""

    BARE = re.compile(r"[A-Za-z0-9_-]+")
    SCALAR = re.compile(r"[^,\]\}\n#]*")

    def __init__(self, text: str) -> None:
        self.text = text
        self.starts = [0] + [m.end() for m in re.finditer("\n", text)]
        self.keys: dict[KeyPath, Position] = {}
        self.values: dict[KeyPath, Position] = {}
        self.i = 0
        self._arrays: dict[KeyPath, int] = {}  # path of an array of tables -> index of its current entry
        # A layout the scan does not follow costs positions, never the parse.
        with contextlib.suppress(IndexError, ValueError):
            self._document()

    def key(self, path: KeyPath) -> Position:
        """(line, column) of a key, else of the nearest enclosing key or table."""
        for end in range(len(path), 0, -1):
            if path[:end] in self.keys:
                return self.keys[path[:end]]
        return 1, 1

    def value(self, path: KeyPath) -> Position:
        """(line, column) of a value, else of its key or the nearest enclosing one."""
        return self.values.get(tuple(path)) or self.key(tuple(path))

    def _pos(self, i: int) -> Position:
        line = bisect.bisect_right(self.starts, i)
        return line, i - self.starts[line - 1] + 1

    def _record(self, path: KeyPath, i: int) -> None:
        for end in range(len(path) + 1):
            prefix = path[:end]
            if prefix and prefix not in self.keys:
                self.keys[prefix] = self._pos(i)
        self.keys.setdefault(path, self._pos(i))

    def _skip(self, newlines: bool) -> None:
        text = self.text
        while self.i < len(text):
            c = text[self.i]
            if c in " \t\r" or (newlines and c == "\n"):
                self.i += 1
            elif c == "#":
                end = text.find("\n", self.i)
                self.i = len(text) if end < 0 else end
            else:
                break

    def _dotted(self) -> tuple[str, ...]:
        parts: list[str] = []
        while True:
            self._skip(newlines=False)
            c = self.text[self.i]
            if c in "\"'":
                start = self.i
                self._string()
                raw = self.text[start : self.i]
                parts.append(json.loads(raw) if c == '"' else raw[1:-1])
            else:
                match = self.BARE.match(self.text, self.i)
                if not match:
                    raise ValueError("not a key")
                parts.append(match[0])
                self.i = match.end()
            self._skip(newlines=False)
            if self.i < len(self.text) and self.text[self.i] == ".":
                self.i += 1
                continue
            return tuple(parts)

    def _resolve(self, path: tuple[str, ...], new_entry: bool = False) -> KeyPath:
        """The path with the current entry index of every array of tables it passes."""
        resolved: KeyPath = ()
        for number, part in enumerate(path):
            resolved += (part,)
            last = number == len(path) - 1
            if last and new_entry:
                index = self._arrays.get(resolved, -1) + 1
                self._arrays[resolved] = index
                resolved += (index,)
            elif resolved in self._arrays:
                resolved += (self._arrays[resolved],)
        return resolved

    def _document(self) -> None:
        table: KeyPath = ()
        text = self.text
        while True:
            self._skip(newlines=True)
            if self.i >= len(text):
                return
            start = self.i
            if text.startswith("[[", self.i):
                self.i += 2
                table = self._resolve(self._dotted(), new_entry=True)
                self.i = text.index("]]", self.i) + 2
                self._record(table, start)
            elif text[self.i] == "[":
                self.i += 1
                table = self._resolve(self._dotted())
                self.i = text.index("]", self.i) + 1
                self._record(table, start)
            else:
                path = table + self._dotted()
                self._record(path, start)
                self._skip(newlines=False)
                if text[self.i] != "=":
                    raise ValueError("expected =")
                self.i += 1
                self._skip(newlines=False)
                self._value(path)

    def _value(self, path: KeyPath) -> None:
        text = self.text
        self.values.setdefault(path, self._pos(self.i))
        c = text[self.i]
        if c in "\"'":
            self._string()
        elif c == "{":
            self.i += 1
            while True:
                self._skip(newlines=True)
                if text[self.i] == "}":
                    self.i += 1
                    return
                if text[self.i] == ",":
                    self.i += 1
                    continue
                start = self.i
                key = path + self._dotted()
                self._record(key, start)
                self._skip(newlines=False)
                self.i += 1  # the `=`
                self._skip(newlines=False)
                self._value(key)
        elif c == "[":
            self.i += 1
            index = 0
            while True:
                self._skip(newlines=True)
                if text[self.i] == "]":
                    self.i += 1
                    return
                if text[self.i] == ",":
                    self.i += 1
                    continue
                self._value(path + (index,))
                index += 1
        else:
            if scalar := self.SCALAR.match(text, self.i):  # it matches the empty string too
                self.i = scalar.end()

    def _string(self) -> None:
        text, i = self.text, self.i
        for quote in ('"""', "'''"):
            if text.startswith(quote, i):
                j = i + 3
                while True:
                    if quote == '"""' and text[j] == "\\":
                        j += 2
                        continue
                    if text.startswith(quote, j):
                        j += 3
                        while j < len(text) and text[j] == quote[0]:
                            j += 1  # up to two quotes may close the content itself
                        self.i = j
                        return
                    j += 1
        quote = text[i]
        j = i + 1
        while text[j] != quote:
            j += 2 if quote == '"' and text[j] == "\\" else 1
        self.i = j + 1


# -- reading a scenario -----------------------------------------------------------


def path_name(path: KeyPath) -> str:
    """A key path as messages write it: controller.gains.k_p, disturbance[0].start."""
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else part)
    return text


class Reader:
    """Typed access to the parsed data of one scenario file, every complaint with file:line:col."""

    def __init__(self, display: str, data: dict[str, Json], positions: Positions) -> None:
        self.display = display
        self.data = data
        self.positions = positions

    def error(self, path: KeyPath, message: str, value: bool = False) -> ScenarioError:
        line, col = self.positions.value(path) if value else self.positions.key(tuple(path))
        return ScenarioError(f"{self.display}:{line}:{col}: {message}")

    def table(
        self, path: KeyPath, value: Json, allowed: Sequence[str], required: Sequence[str] = ()
    ) -> dict[str, Json]:
        if not isinstance(value, dict):
            raise self.error(path, f"{path_name(path)} must be a table", value=True)
        for key in value:
            if key not in allowed:
                raise self.error(
                    path + (key,), f"unknown key `{key}` in {self._where(path)} (allowed: {', '.join(allowed)})"
                )
        for key in required:
            if key not in value:
                raise self.error(path, f"missing key `{key}` in {self._where(path)}")
        return value

    @staticmethod
    def _where(path: KeyPath) -> str:
        return f"[{path_name(path)}]" if path else "the top level"

    def number(
        self,
        path: KeyPath,
        value: Json,
        minimum: float | None = None,
        above: float | None = None,
        maximum: float | None = None,
        below: float | None = None,
    ) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.error(path, f"{path_name(path)} must be a number, not {toml_type(value)}", value=True)
        number = float(value)
        if not math.isfinite(number):
            raise self.error(path, f"{path_name(path)} must be finite", value=True)
        if minimum is not None and number < minimum:
            raise self.error(path, f"{path_name(path)} = {number!r} must be >= {minimum!r}", value=True)
        if above is not None and number <= above:
            raise self.error(path, f"{path_name(path)} = {number!r} must be > {above!r}", value=True)
        if maximum is not None and number > maximum:
            raise self.error(path, f"{path_name(path)} = {number!r} must be <= {maximum!r}", value=True)
        if below is not None and number >= below:
            raise self.error(path, f"{path_name(path)} = {number!r} must be < {below!r}", value=True)
        return number

    def string(self, path: KeyPath, value: Json, choices: Sequence[str] | None = None, nonempty: bool = False) -> str:
        if not isinstance(value, str):
            raise self.error(path, f"{path_name(path)} must be a string, not {toml_type(value)}", value=True)
        if nonempty and not value.strip():
            raise self.error(path, f"{path_name(path)} must not be empty", value=True)
        if choices is not None and value not in choices:
            raise self.error(
                path, f"{path_name(path)} = {value!r} must be one of {', '.join(repr(c) for c in choices)}", value=True
            )
        return value

    def names(
        self,
        path: KeyPath,
        value: Json,
        known: Sequence[str],
        what: str,
        check: Callable[[KeyPath, Json], float] | None = None,
    ) -> dict[str, float]:
        """A table name -> number whose names must be in `known`; returns it with float values."""
        self.table(path, value, allowed=tuple(value))
        result: dict[str, float] = {}
        for name, entry in value.items():
            if name not in known:
                raise self.error(
                    path + (name,),
                    f"`{name}` in {path_name(path)} is not {what} ({', '.join(known) or 'there is none'})",
                )
            result[name] = check(path + (name,), entry) if check else self.number(path + (name,), entry)
        return result


def toml_type(value: Json) -> str:
    return {
        bool: "a boolean",
        int: "an integer",
        float: "a number",
        str: "a string",
        list: "an array",
        dict: "a table",
    }.get(type(value), type(value).__name__)


@dataclass
class Controller:
    law: "Law"
    sample_time: float
    gains: dict[str, float]
    believed: dict[str, float]
    saturation: dict[int, float]  # index of a plant input -> limit
    path: KeyPath = ("controller", "law")  # where errors of the law itself are reported
    table: object = None  # what the law's own [controller.<table>] was read into, if it takes one


@dataclass
class Disturbance:
    coordinate: int
    start: float
    end: float
    value: float


@dataclass
class Claim:
    text: str
    where: str
    metric: str
    signal: str
    paper: float
    compare: str
    tolerance: float
    why: str
    verdict: str
    after: float | None = None
    band: float | None = None


@dataclass
class Scenario:
    path: Path
    display: str
    reader: Reader
    title: str
    model: "LoadedModel"
    plant_params: dict[str, float]
    initial_q: list[float]
    initial_qd: list[float]
    target: dict[str, float]
    controller: Controller | None
    disturbances: list[Disturbance]
    noise_std: dict[int, float]  # coordinate index -> std, in coordinate order
    noise_seed: int | None
    duration: float
    integrator: str
    rtol: float
    atol: float
    step: float | None
    output_step: float
    on_domain_exit: str
    claims: list[Claim] = field(default_factory=list)


@dataclass
class LoadedModel:
    """A model as one scenario's plant: the model's inputs, then the scenario's extra actuators."""

    model: crosscheck.Model
    terms: tuple[ca.SX, ca.SX, ca.SX]  # M, C, G as SX in model.q, model.qd, model.p
    bounds: list[DomainBound]  # (lower, upper, lower inclusive, upper inclusive) per coordinate
    domain_texts: list[str | None]
    acts_on: list[int | None]  # per model input: the coordinate its constant unit column e_i of B drives
    actuators: list[int] = field(default_factory=list)  # coordinates of the scenario's extra unit actuators
    file: crosscheck.ModelFile | None = None  # the model file as read (its [inputs] limits, say)

    @property
    def coordinates(self) -> list[str]:
        return self.model.coordinates

    @property
    def input_names(self) -> list[str]:
        """The plant's inputs: the model's, then the extra actuators named after their coordinates."""
        return list(self.model.inputs) + [self.coordinates[i] for i in self.actuators]

    @property
    def acts_on_plant(self) -> list[int | None]:
        """Per plant input: the coordinate it drives alone with unit gain, else None."""
        return list(self.acts_on) + list(self.actuators)

    def extra_columns(self) -> Vector:
        """The extra actuators' columns of the plant's B: columns of the identity."""
        columns = np.zeros((len(self.coordinates), len(self.actuators)))
        for column, row in enumerate(self.actuators):
            columns[row, column] = 1.0
        return columns

    def forces(self, u: ca.SX) -> ca.SX:
        """tau_plant(q, qd, u) as SX in model.q, model.qd, model.p: the model's tau under its own
        inputs u[:m], plus the unit force u[m + k] on each extra actuator's coordinate."""
        model = self.model
        m = len(model.inputs)
        tau = ca.substitute(model.tau, model.u, u[:m]) if m else model.tau
        if self.actuators:
            tau = tau + ca.mtimes(ca.DM(self.extra_columns()), u[m:])
        return ca.densify(tau)

    def input_map(self) -> ca.SX:
        """The plant's B(q) (N x plant inputs) as SX in model.q and model.p."""
        B = ca.densify(ca.jacobian(self.model.tau, self.model.u))
        return ca.horzcat(ca.SX.zeros(len(self.coordinates), 0), B, ca.SX(ca.DM(self.extra_columns())))


def load_model_for(model_id: str, models_dir: Path, cache: dict[str, LoadedModel]) -> LoadedModel:
    if model_id not in cache:
        path = models_dir / f"{model_id}.toml"
        file = crosscheck.read_model(path)
        model = crosscheck.build_model(file)
        M, C, G, _ = crosscheck.mass_coriolis_gravity(model)
        bounds: list[DomainBound] = []
        texts: list[str | None] = []
        for number, (name, entry) in enumerate(file.coordinates.items()):
            lower, upper = file.domains[number]
            text = entry.get("domain")
            texts.append(text)
            inclusive = (
                domain_inclusive(text, name, file.where("coordinates", name, "domain")) if text else (False, False)
            )
            bounds.append((lower, upper, *inclusive))
        cache[model_id] = LoadedModel(model, (M, C, G), bounds, texts, unit_columns(model), file=file)
    return cache[model_id]


def unit_columns(model: crosscheck.Model) -> list[int | None]:
    """Per input of the model: i if its column of B is the constant unit vector e_i, else None.

    Such an input is a force on coordinate i alone, what an extra actuator on i would
    duplicate and what a law written for forces on coordinates can drive."""
    B = ca.densify(ca.jacobian(model.tau, model.u))
    variables = ca.vertcat(model.q, model.qd, model.p)
    result: list[int | None] = []
    for j in range(len(model.inputs)):
        column = B[:, j]
        if ca.depends_on(column, variables):
            result.append(None)
            continue
        values = np.array(ca.evalf(column)).ravel()
        ones = np.nonzero(values == 1.0)[0]
        unit = len(ones) == 1 and np.count_nonzero(values) == 1
        result.append(int(ones[0]) if unit else None)
    return result


def domain_inclusive(text: str, coordinate: str, where: crosscheck.Where) -> tuple[bool, bool]:
    """Whether the lower and the upper bound belong to the domain (`<=`, `>=`).

    crosscheck.parse_domain keeps the bounds only, since its samples stay strictly
    inside; a run that reaches a closed bound is still in the domain."""
    node = crosscheck.Expression(text, crosscheck.constant_env(), where).tree
    if not isinstance(node, ast.Compare):
        raise ValueError(f"not a domain: {text}")  # parse_domain has read the text as one
    ops = [type(op) for op in node.ops]
    closed = {ast.LtE, ast.GtE}

    def is_coordinate(n: ast.expr) -> bool:
        return isinstance(n, ast.Name) and n.id == coordinate

    if len(ops) == 2:
        first, second = ops[0] in closed, ops[1] in closed
        return (first, second) if ops[0] in (ast.Lt, ast.LtE) else (second, first)
    if not is_coordinate(node.left) and not is_coordinate(node.comparators[0]):  # abs(q) < c
        return (ops[0] in closed,) * 2
    upper = (ops[0] in (ast.Lt, ast.LtE)) == is_coordinate(node.left)
    return (False, ops[0] in closed) if upper else (ops[0] in closed, False)


def inside(value: float, bound: DomainBound) -> bool:
    lower, upper, lower_inclusive, upper_inclusive = bound
    if not math.isfinite(value):
        return False
    if lower is not None and (value < lower if lower_inclusive else value <= lower):
        return False
    return not (upper is not None and (value > upper if upper_inclusive else value >= upper))


def read_toml(path: Path) -> "Reader":
    """A TOML input file (a scenario, a problem) read with its positions; a file that cannot be
    read or parsed is a ScenarioError naming the file, line and column."""
    display = show(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise ScenarioError(f"{display}: cannot read the file: {e}") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        message = str(e)
        if position := re.search(r" \(at line (\d+), column (\d+)\)", message):
            raise ScenarioError(
                f"{display}:{position[1]}:{position[2]}: TOML syntax error: {message[: position.start()]}"
            ) from None
        line = len(text.splitlines()) or 1
        raise ScenarioError(f"{display}:{line}:1: TOML syntax error: {message}") from None
    return Reader(display, data, Positions(text))


def read_scenario(
    path: Path, registry: "Registry", models_dir: Path = MODELS_DIR, model_cache: dict[str, LoadedModel] | None = None
) -> Scenario:
    """Reads and checks a scenario file; every error names the file, line and column."""
    model_cache = {} if model_cache is None else model_cache
    r = read_toml(path)
    data = r.data
    r.table((), data, TOP_KEYS, required=("title", "model", "source", "simulation"))

    title = r.string(("title",), data["title"], nonempty=True)
    model_id = r.string(("model",), data["model"])
    if not IDENTIFIER.match(model_id) or not (models_dir / f"{model_id}.toml").is_file():
        raise r.error(
            ("model",), f"unknown model `{model_id}` (no {show(models_dir / (model_id + '.toml'))})", value=True
        )
    try:
        loaded = load_model_for(model_id, models_dir, model_cache)
    except ModelError as e:
        raise r.error(("model",), f"model `{model_id}` cannot be read: {e}", value=True) from None
    model = loaded.model
    coordinates = model.coordinates
    if "actuated" in data:
        # actuators the plant has beyond the model's inputs, where a paper adds one the model leaves free
        names = data["actuated"]
        if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
            raise r.error(("actuated",), "actuated must be an array of coordinate names", value=True)
        actuators = []
        for number, name in enumerate(names):
            at = ("actuated", number)
            if name not in coordinates:
                raise r.error(
                    at,
                    f"`{name}` in actuated is not a coordinate of model {model_id} ({', '.join(coordinates)})",
                    value=True,
                )
            index = coordinates.index(name)
            if index in actuators:
                raise r.error(at, f"`{name}` is listed twice in actuated", value=True)
            driven = [input_ for input_, i in zip(model.inputs, loaded.acts_on) if i == index]
            if driven:
                raise r.error(
                    at,
                    f"`{name}` in actuated is already driven alone, with unit gain, by the input "
                    f"`{driven[0]}` of model {model_id}; actuated adds actuators to the model's inputs",
                    value=True,
                )
            actuators.append(index)
        loaded = dataclasses.replace(loaded, actuators=actuators)
    input_names = loaded.input_names

    source = r.table(("source",), data["source"], SOURCE_KEYS, required=SOURCE_KEYS)
    for key, value in source.items():
        r.string(("source", key), value, nonempty=True)

    plant = dict(zip(model.parameters, model.defaults))
    if "parameters" in data:
        plant.update(r.names(("parameters",), data["parameters"], model.parameters, f"a parameter of model {model_id}"))

    initial_q, initial_qd = [0.0] * len(coordinates), [0.0] * len(coordinates)
    if "initial" in data:
        initial = r.table(("initial",), data["initial"], ("q", "qd"))
        for key, values in (("q", initial_q), ("qd", initial_qd)):
            if key in initial:
                given = r.names(("initial", key), initial[key], coordinates, f"a coordinate of model {model_id}")
                for name, value in given.items():
                    values[coordinates.index(name)] = value
        for number, name in enumerate(coordinates):
            if not inside(initial_q[number], loaded.bounds[number]):
                raise r.error(
                    ("initial", "q", name),
                    f"the initial {name} = {initial_q[number]!r} is outside its domain "
                    f"`{loaded.domain_texts[number]}` in model {model_id}",
                    value=True,
                )
    else:
        for number, name in enumerate(coordinates):
            if not inside(0.0, loaded.bounds[number]):
                raise r.error(
                    (),
                    f"the initial {name} = 0 (left out) is outside its domain "
                    f"`{loaded.domain_texts[number]}` in model {model_id}; give [initial] q.{name}",
                )

    target = dict.fromkeys(coordinates, 0.0)
    if "target" in data:
        given = r.table(("target",), data["target"], ("q",))
        if "q" in given:
            target.update(r.names(("target", "q"), given["q"], coordinates, f"a coordinate of model {model_id}"))

    controller = None
    if "controller" in data:
        controller = read_controller(r, data["controller"], registry, loaded, plant, target)

    disturbances = []
    if "disturbance" in data:
        entries = data["disturbance"]
        if not isinstance(entries, list):
            raise r.error(("disturbance",), "disturbance must be an array of tables ([[disturbance]])", value=True)
        for number, entry in enumerate(entries):
            at = ("disturbance", number)
            r.table(at, entry, DISTURBANCE_KEYS, required=DISTURBANCE_KEYS)
            name = r.string(at + ("coordinate",), entry["coordinate"])
            if name not in coordinates:
                raise r.error(
                    at + ("coordinate",),
                    f"`{name}` is not a coordinate of model {model_id} ({', '.join(coordinates)})",
                    value=True,
                )
            start = r.number(at + ("start",), entry["start"], minimum=0.0)
            end = r.number(at + ("end",), entry["end"], above=start)
            value = r.number(at + ("value",), entry["value"])
            disturbances.append(Disturbance(coordinates.index(name), start, end, value))

    noise_std, noise_seed = {}, None
    if "noise" in data:
        noise = r.table(("noise",), data["noise"], NOISE_KEYS, required=NOISE_KEYS)
        given = r.names(
            ("noise", "std"),
            noise["std"],
            coordinates,
            f"a coordinate of model {model_id}",
            check=lambda p, v: r.number(p, v, minimum=0.0),
        )
        # A std of 0 draws nothing: "noisy coordinates" are those with noise.
        noise_std = {coordinates.index(name): given[name] for name in coordinates if given.get(name, 0.0) > 0}
        seed = noise["seed"]
        if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**64:
            raise r.error(("noise", "seed"), "noise.seed must be an integer from 0 to 2^64 - 1", value=True)
        noise_seed = seed
        if controller is None or controller.sample_time == 0:
            raise r.error(("noise",), "[noise] needs controller.sample_time > 0 (one draw per controller sample)")

    sim = r.table(
        ("simulation",), data["simulation"], SIMULATION_KEYS, required=("duration", "integrator", "output_step")
    )
    s = ("simulation",)
    duration = r.number(s + ("duration",), sim["duration"], above=0.0)
    integrator = r.string(s + ("integrator",), sim["integrator"], ("dopri5", "rk4"))
    if integrator == "dopri5":
        for key in ("rtol", "atol"):
            if key not in sim:
                raise r.error(s, f'missing key `{key}` in [simulation] (integrator = "dopri5" needs rtol and atol)')
        if "step" in sim:
            raise r.error(s + ("step",), 'simulation.step is for integrator = "rk4" only')
        rtol = r.number(s + ("rtol",), sim["rtol"], above=0.0, maximum=1.0)
        atol = r.number(s + ("atol",), sim["atol"], above=0.0)
        step = None
    else:
        for key in ("rtol", "atol"):
            if key in sim:
                raise r.error(s + (key,), f'simulation.{key} is for integrator = "dopri5" only')
        if "step" not in sim:
            raise r.error(s, 'missing key `step` in [simulation] (integrator = "rk4" needs step)')
        step = r.number(s + ("step",), sim["step"], above=0.0, maximum=duration)
        rtol, atol = RK4_REFERENCE_RTOL, RK4_REFERENCE_ATOL
        if controller is not None and controller.sample_time > 0 and not divides(step, controller.sample_time):
            raise r.error(
                ("controller", "sample_time"),
                f"controller.sample_time = {controller.sample_time!r} must be a multiple of simulation.step = {step!r}",
                value=True,
            )
    output_step = r.number(s + ("output_step",), sim["output_step"], above=0.0, maximum=duration)
    if not divides(output_step, duration):
        # docs/scenarios.md: the output grid ends where the run does
        raise r.error(
            s + ("duration",),
            f"simulation.duration = {duration!r} must be a whole number of output steps of {output_step!r}",
            value=True,
        )
    if integrator == "rk4" and step is not None and not divides(step, output_step):
        # Not in docs/scenarios.md, but the Rust reader asks it: its RK4 has no dense output.
        raise r.error(
            s + ("output_step",),
            f"simulation.output_step = {output_step!r} must be a multiple of simulation.step = {step!r}",
            value=True,
        )
    on_exit = r.string(s + ("on_domain_exit",), sim.get("on_domain_exit", "stop"), ("stop", "report"))

    claims = []
    if "claims" in data:
        entries = data["claims"]
        if not isinstance(entries, list):
            raise r.error(("claims",), "claims must be an array of tables ([[claims]])", value=True)
        for number, entry in enumerate(entries):
            claims.append(read_claim(r, ("claims", number), entry, model, input_names, duration))

    return Scenario(
        path,
        r.display,
        r,
        title,
        loaded,
        plant,
        initial_q,
        initial_qd,
        target,
        controller,
        disturbances,
        noise_std,
        noise_seed,
        duration,
        integrator,
        rtol,
        atol,
        step,
        output_step,
        on_exit,
        claims,
    )


def read_controller(
    r: Reader,
    table: Json,
    registry: "Registry",
    loaded: LoadedModel,
    plant: dict[str, float],
    target: dict[str, float],
) -> Controller:
    model, input_names = loaded.model, loaded.input_names
    c: KeyPath = ("controller",)
    tables = registry.tables()
    r.table(c, table, CONTROLLER_KEYS + tuple(key for key in tables if key not in CONTROLLER_KEYS), required=("law",))
    name = r.string(c + ("law",), table["law"])
    law = registry.laws.get(name)
    if law is None:
        raise r.error(c + ("law",), registry.unknown(name), value=True)
    sample_time = r.number(c + ("sample_time",), table.get("sample_time", 0.0), minimum=0.0)
    believed = dict(plant)
    if "believed" in table:
        believed.update(
            r.names(c + ("believed",), table["believed"], model.parameters, f"a parameter of model {model.model_id}")
        )
    # The law's own view of the plant, for gain names that follow the model and for its table.
    design: list[Context] = []

    def context() -> Context:
        if not design:
            design.append(Context(loaded, believed, target, {}, ca.SX.sym("t"), sample_time=sample_time))
        return design[0]

    def unusable(e: Exception) -> ScenarioError:
        return r.error(
            c + ("law",),
            f"law {name} ({frame_of(e, law.module)}) cannot be used on model {model.model_id}: {type(e).__name__}: {e}",
            value=True,
        )

    try:
        names = law.gain_names(context()) if callable(law.gains) else law.gains
    except Exception as e:
        raise unusable(e) from None
    gains = table.get("gains", {})
    if "gains" in table:
        r.table(c + ("gains",), gains, allowed=tuple(gains))
        if not names:
            raise r.error(c + ("gains",), f"law {name} takes no gains ({show(law.module)})")
    for gain in gains:
        if gain not in names:
            raise r.error(
                c + ("gains", gain),
                f"`{gain}` is not a gain of law {name} ({', '.join(names) or 'it has none'}; {show(law.module)})",
            )
    missing = [gain for gain in names if gain not in gains]
    if missing:
        at = c + ("gains",) if "gains" in table else c
        raise r.error(at, f"law {name} needs the gain(s) {', '.join(missing)} in controller.gains ({show(law.module)})")
    gains = {gain: r.number(c + ("gains", gain), gains[gain]) for gain in names}
    saturation = {}
    if "saturation" in table:
        given = r.names(
            c + ("saturation",),
            table["saturation"],
            input_names,
            f"an input of this plant of model {model.model_id}",
            check=lambda p, v: r.number(p, v, above=0.0),
        )
        saturation = {input_names.index(name): value for name, value in given.items()}
    own = law.table[0] if law.table is not None else None
    for key, owners in tables.items():
        if key in table and key != own:
            raise r.error(
                c + (key,),
                f"[controller.{key}] is the table of law {', '.join(owners)}; law {name} takes "
                + (f"[controller.{own}]" if own else "none"),
            )
    value = None
    if law.table is not None:
        key, read = law.table
        if key not in table:
            raise r.error(
                c + ("law",), f"law {name} needs its table [controller.{key}] ({show(law.module)})", value=True
            )
        try:
            value = read(r, c + (key,), context())
        except ScenarioError:
            raise
        except Exception as e:
            raise unusable(e) from None
    return Controller(law, sample_time, gains, believed, saturation, table=value)


def read_claim(
    r: Reader, at: KeyPath, entry: Json, model: crosscheck.Model, input_names: list[str], duration: float
) -> Claim:
    r.table(at, entry, CLAIM_KEYS)
    for key in ("text", "where", "metric", "signal", "paper", "tolerance", "why", "verdict"):
        if key not in entry:
            raise r.error(at, f"missing key `{key}` in [[claims]] entry {at[1]}")
    metric = r.string(at + ("metric",), entry["metric"], METRICS)
    for key in ("after", "band"):
        if key in METRIC_KEYS.get(metric, ()):
            if key not in entry:
                raise r.error(at + ("metric",), f"metric {metric} needs the key `{key}`", value=True)
        elif key in entry:
            raise r.error(
                at + (key,),
                f"`{key}` is only for the metric(s) {', '.join(m for m, keys in METRIC_KEYS.items() if key in keys)}",
            )
    signal = r.string(at + ("signal",), entry["signal"])
    if signal_of(signal, model.coordinates, input_names) is None:
        raise r.error(
            at + ("signal",),
            f"signal `{signal}` is not a coordinate, a velocity (`<coordinate>_dot`), an input "
            f"(`u.<input>`: {', '.join(input_names) or 'this plant has none'}) or a generalized "
            f"force (`tau.<coordinate>`) of model {model.model_id}",
            value=True,
        )
    return Claim(
        text=r.string(at + ("text",), entry["text"], nonempty=True),
        where=r.string(at + ("where",), entry["where"], nonempty=True),
        metric=metric,
        signal=signal,
        paper=r.number(at + ("paper",), entry["paper"]),
        compare=r.string(at + ("compare",), entry.get("compare", "within"), COMPARES),
        tolerance=r.number(at + ("tolerance",), entry["tolerance"], minimum=0.0),
        why=r.string(at + ("why",), entry["why"], nonempty=True),
        verdict=r.string(at + ("verdict",), entry["verdict"], VERDICTS),
        after=r.number(at + ("after",), entry["after"], minimum=0.0, below=duration) if "after" in entry else None,
        band=r.number(at + ("band",), entry["band"], above=0.0) if "band" in entry else None,
    )


def divides(step: float, value: float) -> bool:
    ratio = value / step
    return round(ratio) >= 1 and abs(ratio - round(ratio)) <= 1e-9 * ratio


def signal_of(signal: str, coordinates: list[str], input_names: list[str]) -> tuple[str, int] | None:
    """("q" | "qd" | "u" | "tau", index) of a claim's signal, or None; "u" indexes the plant's
    inputs, "tau" the coordinates."""
    if signal in coordinates:
        return "q", coordinates.index(signal)
    if signal.endswith("_dot") and signal[:-4] in coordinates:
        return "qd", coordinates.index(signal[:-4])
    if signal.startswith("u.") and signal[2:] in input_names:
        return "u", input_names.index(signal[2:])
    if signal.startswith("tau.") and signal[4:] in coordinates:
        return "tau", coordinates.index(signal[4:])
    return None


# -- the controller modules -----------------------------------------------------


# A law's own sub-table [controller.<name>]: its name, and the function reading it,
# read(reader, path of the table, ctx) -> what ctx.table then is (errors by reader.error).
TableReader: TypeAlias = Callable[["Reader", KeyPath, "Context"], object]


@dataclass
class Law:
    name: str
    # the gains' names, or a function of ctx giving them (names that follow the model)
    gains: tuple[str, ...] | Callable[["Context"], Sequence[str]]
    function: Callable[["Context"], object]
    module: Path
    table: tuple[str, TableReader] | None = None

    def gain_names(self, ctx: "Context") -> tuple[str, ...]:
        """The gains' names for the plant of ctx, checked as the registry checks a tuple."""
        if not callable(self.gains):
            return self.gains
        names = self.gains(ctx)
        if (
            isinstance(names, str)
            or not isinstance(names, (tuple, list))
            or not all(isinstance(g, str) and IDENTIFIER.match(g) for g in names)
            or len(set(names)) != len(names)
        ):
            raise ValueError(
                f'LAWS[{self.name!r}]["gains"] gave {names!r} for model {ctx.model.model_id}, not a tuple of '
                "distinct gain names"
            )
        return tuple(names)

    def describe_gains(self) -> str:
        """The gains as --laws lists them: the names, or the first line of the function's docstring."""
        if not callable(self.gains):
            return ", ".join(self.gains) or "-"
        doc = (self.gains.__doc__ or "").strip().splitlines()
        return doc[0] if doc else f"named per model by {getattr(self.gains, '__name__', 'a function')}(ctx)"


class Registry:
    """The laws of every controller module in a folder (`<folder>/*.py`, each with a LAWS dict).

    LAWS maps a law's name to {"gains": ..., "law": ...} and optionally "table":

    - "gains": the tuple of the gains' names, or a function of ctx returning it, for names that
      follow the model (`q_<coordinate>`); the scenario's controller.gains must give exactly
      those. --laws shows such a function by the first line of its docstring.
    - "law": a function of ctx returning the plant's inputs, a list of SX expressions of ctx.t,
      ctx.q and ctx.qd (one per plant input), or a numeric law of the samples: a callable
      law(t, q_measured, qd) -> the inputs as floats, called at every sample (only with
      controller.sample_time > 0; a `reset()` of it is called at the start of every run).
    - "table": (name, read) for a law that takes a sub-table [controller.<name>] (nmpc's
      problem): the table must be given, read(reader, path, ctx) reads and checks it (its
      errors by reader.error, with file:line:col) when the scenario is read, and the law finds
      the result as ctx.table.

    The modules are imported as the submodules of a package: those of the package's own
    folder (the default) as crane_casadi.controllers.<name>; those of another folder
    (--controllers) as the submodules of a package made for that folder and this registry,
    so that a module changed on disk is read anew. A module imports its `_`-helpers from
    the same folder relatively (`from . import _helpers`).

    A module that cannot be imported or whose LAWS is malformed is a problem of
    its own (`problems`); the laws of the other modules stay usable, so that one
    module being written does not stop the scenarios of the others."""

    _folders: ClassVar[Iterator[int]] = itertools.count()

    def __init__(self, folder: Path = CONTROLLERS_DIR) -> None:
        self.folder = folder
        self.laws: dict[str, Law] = {}
        self.problems: list[str] = []
        self.broken: list[Path] = []
        self.ambiguous: dict[str, list[Path]] = {}  # law name -> the modules defining it
        defined_in: dict[str, Path] = {}
        package = self._package(folder)
        # `_`-files are helpers of the modules (or __init__), not laws of their own.
        for path in sorted(folder.glob("*.py")):
            if path.name.startswith("_"):
                continue
            try:
                laws = self._read(package, path)
            except ScenarioError as e:
                self.problems.append(str(e))
                self.broken.append(path)
                continue
            for law in laws:
                if law.name in defined_in:
                    self.problems.append(
                        f"{show(path)}: law `{law.name}` is also defined in {show(defined_in[law.name])}"
                    )
                    self.laws.pop(law.name, None)
                    self.ambiguous.setdefault(law.name, [defined_in[law.name]]).append(path)
                    continue
                defined_in[law.name] = path
                self.laws[law.name] = law

    def tables(self) -> dict[str, list[str]]:
        """The laws' own sub-tables of [controller]: name -> the laws taking it."""
        result: dict[str, list[str]] = {}
        for law in self.laws.values():
            if law.table is not None:
                result.setdefault(law.table[0], []).append(law.name)
        return result

    def unknown(self, name: str) -> str:
        if name in self.ambiguous:
            modules = ", ".join(show(p) for p in self.ambiguous[name])
            return f"law `{name}` is defined in more than one module: {modules}"
        message = f"unknown law `{name}` (laws: {', '.join(sorted(self.laws)) or 'none'}, in {show(self.folder)}/*.py)"
        if self.broken:
            message += f"; not loaded: {', '.join(show(p) for p in self.broken)}"
        return message

    @classmethod
    def _package(cls, folder: Path) -> str:
        """The name of the package whose submodules the modules of `folder` are imported as."""
        if folder.resolve() == CONTROLLERS_DIR:
            return CONTROLLERS_PACKAGE
        name = f"{CONTROLLERS_PACKAGE}_{next(cls._folders)}"
        spec = importlib.machinery.ModuleSpec(name, None, is_package=True)
        spec.submodule_search_locations = [str(folder)]
        sys.modules[name] = importlib.util.module_from_spec(spec)
        # The folder's files may be new since the import system last listed a folder of that name.
        importlib.invalidate_caches()
        return name

    @staticmethod
    def _read(package: str, path: Path) -> list[Law]:
        display = show(path)
        try:
            module = importlib.import_module(f"{package}.{path.stem}")
        except SyntaxError as e:
            raise ScenarioError(f"{display}:{e.lineno}: syntax error: {e.msg}") from None
        except Exception as e:  # any failure of a module is reported, not raised
            raise ScenarioError(
                f"{frame_of(e, path)}: cannot import the module {display}: {type(e).__name__}: {e}"
            ) from None
        laws = getattr(module, "LAWS", None)
        if not isinstance(laws, dict):
            raise ScenarioError(f"{display}: the module defines no LAWS dict")
        result: list[Law] = []
        for law_name, entry in laws.items():
            where = f"{display}: LAWS[{law_name!r}]"
            if not isinstance(law_name, str) or not LAW_NAME.match(law_name):
                raise ScenarioError(f"{where}: a law name is lowercase letters, digits and `_`")
            if not isinstance(entry, dict) or not {"gains", "law"} <= set(entry) <= {"gains", "law", "table"}:
                raise ScenarioError(f'{where} must be a dict with the keys "gains" and "law" (and "table")')
            gains = entry["gains"]
            if callable(gains):
                pass  # a function of ctx, whose names are checked where a scenario uses the law
            elif (
                isinstance(gains, str)
                or not isinstance(gains, (tuple, list))
                or not all(isinstance(g, str) and IDENTIFIER.match(g) for g in gains)
            ):
                raise ScenarioError(f'{where}["gains"] must be a tuple of gain names or a function of ctx giving one')
            elif len(set(gains)) != len(gains):
                raise ScenarioError(f'{where}["gains"] names a gain twice')
            if not callable(entry["law"]):
                raise ScenarioError(f'{where}["law"] must be a function of ctx')
            table = entry.get("table")
            if table is not None and not (
                isinstance(table, tuple)
                and len(table) == 2
                and isinstance(table[0], str)
                and LAW_NAME.match(table[0])
                and table[0] not in CONTROLLER_KEYS
                and callable(table[1])
            ):
                raise ScenarioError(
                    f'{where}["table"] must be (name, read): the name of a sub-table of [controller] other than '
                    f"{', '.join(CONTROLLER_KEYS)}, and a function read(reader, path, ctx)"
                )
            result.append(Law(law_name, gains if callable(gains) else tuple(gains), entry["law"], path, table))
        return result


def frame_of(error: BaseException, path: Path) -> str:
    """`file:line` of the innermost frame of the traceback in `path`, else of the innermost frame.

    The frame in the module is the line its author has to look at; ctx's own
    checks (an unknown coordinate) raise further in."""
    frames = traceback.extract_tb(error.__traceback__)
    inside_module = [f for f in frames if Path(f.filename).resolve() == path.resolve()]
    candidates = inside_module or list(frames)
    if not candidates:
        return show(path)
    frame = candidates[-1]
    return f"{show(Path(frame.filename))}:{frame.lineno}"


class Context:
    """The `ctx` a law is called with (the interface shared with the controller modules).

    model: the crosscheck Model; q, qd: its SX columns, what the law measures; t:
    SX time; coordinate(name), velocity(name): entries of q, qd; target: set point
    by coordinate (every coordinate, 0 if left out); gains: exactly the law's gains;
    params: the parameters the law believes (the plant's, overridden by
    controller.believed); M, C, G, T, V: SX of the model with params substituted;
    inputs: the names of the plant's inputs, in plant order, the order of the list
    a law returns; B: the plant's input map B(q) (N x len(inputs), SX in q);
    forces(u): the plant's generalized force tau_plant(q, qd, u) (SX in q, qd);
    actuated: for a law that computes forces on coordinates, the coordinate each
    plant input drives alone with unit gain, in input order (a ValueError if one
    does not); linearization(q_eq) and equilibrium_input(q_eq) for designs at an
    equilibrium (q_eq: coordinate -> value, missing = 0). All of B, forces and the
    designs use the believed parameters. sample_time: controller.sample_time (0 for a
    continuous law); table: what the law's own [controller.<table>] was read into (None for
    a law without one); plant: the LoadedModel (the plant's inputs, domains and model file)."""

    def __init__(
        self,
        loaded: LoadedModel,
        params: dict[str, float],
        target: dict[str, float],
        gains: dict[str, float],
        t: ca.SX,
        sample_time: float = 0.0,
        table: object = None,
    ) -> None:
        model = loaded.model
        self.model = model
        self.plant = loaded
        self.sample_time = sample_time
        self.table = table
        self.q, self.qd, self.t = model.q, model.qd, t
        self.target = dict(target)
        self.gains = dict(gains)
        self.params = dict(params)
        values = [self.params[name] for name in model.parameters]
        M, C, G = loaded.terms
        self.M, self.C, self.G, self.T, self.V = (substitute(e, model.p, values) for e in (M, C, G, model.T, model.V))
        self.inputs = loaded.input_names
        self.B = ca.densify(substitute(loaded.input_map(), model.p, values))
        self._u = ca.SX.sym("u", len(self.inputs))
        self._tau = substitute(loaded.forces(self._u), model.p, values)
        self._acts_on = loaded.acts_on_plant
        self._linear: ca.Function | None = None

    @property
    def actuated(self) -> list[str]:
        names = []
        for name, index in zip(self.inputs, self._acts_on):
            if index is None:
                raise ValueError(
                    f"the input `{name}` of model {self.model.model_id} is not a unit generalized force on one "
                    "coordinate (its column of B is not a constant e_i), and this law drives coordinates"
                )
            names.append(self.model.coordinates[index])
        return names

    def forces(self, u: list[ca.SX | float] | tuple[ca.SX | float, ...] | ca.SX | ca.DM) -> ca.SX:
        """tau_plant(q, qd, u) for u a list or column of len(inputs) entries."""
        column = ca.vertcat(ca.SX(0, 1), *u) if isinstance(u, (list, tuple)) else ca.SX(u)
        if column.shape != self._u.shape:
            raise ValueError(
                f"forces(u) takes {len(self.inputs)} input(s) ({', '.join(self.inputs)}), "
                f"not an array of shape {column.shape}"
            )
        return ca.substitute(self._tau, self._u, column)

    def coordinate(self, name: str) -> ca.SX:
        return self.q[self._index(name)]

    def velocity(self, name: str) -> ca.SX:
        return self.qd[self._index(name)]

    def _index(self, name: str) -> int:
        if name not in self.model.coordinates:
            raise ValueError(
                f"`{name}` is not a coordinate of model {self.model.model_id} ({', '.join(self.model.coordinates)})"
            )
        return self.model.coordinates.index(name)

    def _point(self, q_eq: dict[str, float]) -> Vector:
        if not isinstance(q_eq, dict):
            raise TypeError("q_eq must be a dict coordinate name -> value")
        point = np.zeros(len(self.model.coordinates))
        for name, value in q_eq.items():
            point[self._index(name)] = float(value)
        return point

    def equilibrium_input(self, q_eq: dict[str, float]) -> Vector:
        """The input holding q = q_eq at rest, in the least-squares sense: B(q_eq) u = G(q_eq) -
        tau_plant(q_eq, 0, 0), the model's own forces at rest included."""
        point = self._point(q_eq)
        m = len(self.inputs)
        if m == 0:
            return np.zeros(0)
        unforced = ca.substitute(self._tau, self._u, ca.DM.zeros(m))
        rest = ca.Function("rest", [self.q, self.qd], [self.B, self.G - unforced])
        B, rhs = rest.call([point, np.zeros(len(point))])
        solution: Vector = np.linalg.lstsq(np.array(B.full()), np.array(rhs.full()).ravel(), rcond=None)[0]
        return solution

    def linearization(
        self, q_eq: dict[str, float], u_eq: Sequence[float] | Vector | None = None
    ) -> tuple[Vector, Vector]:
        """(A, B) of x' = f(x, u), x = [q; qd], at q = q_eq, qd = 0 and u = u_eq, by default the
        equilibrium input; f is the plant's, so B's columns are M^-1 times the plant's B(q_eq)."""
        point = self._point(q_eq)
        u0 = self.equilibrium_input(q_eq) if u_eq is None else np.array(u_eq, dtype=float)
        if u0.shape != (len(self.inputs),):
            raise ValueError(f"u_eq has {u0.size} entries, not one per input ({', '.join(self.inputs)})")
        if self._linear is None:
            x = ca.vertcat(self.q, self.qd)
            qdd = ca.solve(self.M, self._tau - ca.mtimes(self.C, self.qd) - self.G)
            f = ca.vertcat(self.qd, qdd)
            self._linear = ca.Function("linearization", [x, self._u], [ca.jacobian(f, x), ca.jacobian(f, self._u)])
        A, B = self._linear.call([np.concatenate([point, np.zeros(len(point))]), u0])
        n = len(point)
        return np.array(A.full()).reshape(2 * n, 2 * n), np.array(B.full()).reshape(2 * n, len(u0))


def substitute(expression: ca.SX, symbols: ca.SX, values: Sequence[float]) -> ca.SX:
    if symbols.numel() == 0:
        return expression
    return ca.substitute(expression, symbols, ca.DM(values))


def plant_force_function(scenario: Scenario) -> ca.Function:
    """(q, qd, u) -> tau_plant with the plant's parameters, without disturbances."""
    loaded = scenario.model
    model = loaded.model
    u = ca.SX.sym("u", len(loaded.input_names))
    values = [scenario.plant_params[name] for name in model.parameters]
    tau = substitute(loaded.forces(u), model.p, values)
    return ca.Function("tau_plant", [model.q, model.qd, u], [tau])


class NumericLaw:
    """A law of the samples computed numerically (nmpc's solve): law(t, q_measured, qd) -> the
    plant's inputs, with controller.saturation applied after it as to an expression."""

    def __init__(self, name: str, function: Callable[..., Any], inputs: int, saturation: dict[int, float]) -> None:
        self.name = name
        self.function = function
        self.inputs = inputs
        self.saturation = dict(saturation)

    def reset(self) -> None:
        """The start of a run: a law that keeps state (the last plan) forgets it."""
        reset = getattr(self.function, "reset", None)
        if callable(reset):
            reset()

    def __call__(self, t: float, q: Vector, qd: Vector) -> Vector:
        u = np.array(self.function(t, q, qd), dtype=float).ravel()
        if u.shape != (self.inputs,):
            raise ValueError(f"it gave {u.size} input(s), not {self.inputs}, one per input of the plant")
        for index, limit in self.saturation.items():
            u[index] = np.clip(u[index], -limit, limit)
        return u


def build_law(scenario: Scenario) -> tuple[ca.SX, ca.SX, ca.Function]:
    """(t, u, u_function): the saturated plant input u as SX in t, model.q and model.qd, and it as
    a Function; a ScenarioError for a numeric law (make_law gives that)."""
    law = make_law(scenario)
    if isinstance(law, NumericLaw):
        assert scenario.controller is not None
        raise scenario.reader.error(
            scenario.controller.path,
            f"law {law.name} is computed numerically at each sample; it has no expression",
            value=True,
        )
    return law


def make_law(scenario: Scenario) -> tuple[ca.SX, ca.SX, ca.Function] | NumericLaw:
    """The law of the scenario: (t, u, u_function), the saturated plant input u as SX in t,
    model.q and model.qd and it as a Function, or a NumericLaw.

    Open loop (no [controller]) is u = 0, which leaves the model's own forces acting. The law
    sees the parameters it believes; the plant keeps its own, so a mismatch reaches the loop
    only through the law."""
    loaded, controller, r = scenario.model, scenario.controller, scenario.reader
    model = loaded.model
    t = ca.SX.sym("t")
    m = len(loaded.input_names)
    if controller is None:
        u = ca.SX.zeros(m, 1)
    else:
        law = controller.law
        ctx = Context(
            loaded,
            controller.believed,
            scenario.target,
            controller.gains,
            t,
            sample_time=controller.sample_time,
            table=controller.table,
        )
        origin = f"law {law.name} ({show(law.module)}) on model {model.model_id}"

        def failure(message: str) -> ScenarioError:
            return r.error(controller.path, message, value=True)

        try:
            result = law.function(ctx)
        except Exception as e:
            raise failure(
                f"law {law.name} ({frame_of(e, law.module)}) failed on model {model.model_id}: {type(e).__name__}: {e}"
            ) from None
        if callable(result) and not isinstance(result, ca.Function):
            if controller.sample_time == 0:
                raise failure(f"{origin} is computed numerically at each sample: it needs controller.sample_time > 0")
            return NumericLaw(law.name, result, m, controller.saturation)
        if isinstance(result, (ca.SX, ca.DM)) and (result.is_vector() or result.numel() == 0):
            result = [ca.vec(result)[i] for i in range(result.numel())]
        elif isinstance(result, np.ndarray) and (result.ndim == 1 or 1 in result.shape or result.size == 0):
            result = list(result.ravel())
        if not isinstance(result, (list, tuple)) or len(result) != m:
            raise failure(
                f"{origin} must return a list of {m} expression(s), one per input of the plant "
                f"({', '.join(ctx.inputs) or 'it has none'}), not {type(result).__name__}"
                + (f" of length {len(result)}" if isinstance(result, (list, tuple)) else "")
            )
        entries = []
        for number, entry in enumerate(result):
            try:
                entry = ca.SX(float(entry)) if isinstance(entry, (int, float, np.floating)) else ca.SX(entry)
            except (NotImplementedError, TypeError, RuntimeError):
                raise failure(
                    f"{origin}: entry {number} is {type(entry).__name__}, not a CasADi SX expression"
                ) from None
            if entry.shape != (1, 1):
                raise failure(f"{origin}: entry {number} has shape {entry.shape}, not a scalar")
            entries.append(entry)
        u = ca.vertcat(ca.SX(0, 1), *entries)
        allowed = {str(s) for s in ca.symvar(ca.vertcat(t, model.q, model.qd))}
        foreign = sorted({str(s) for s in ca.symvar(u)} - allowed)
        if foreign:
            raise failure(f"{origin}: the input depends on {', '.join(foreign)}, not only on ctx.t, ctx.q and ctx.qd")
        for index, limit in controller.saturation.items():
            u[index] = ca.fmin(ca.fmax(u[index], -limit), limit)
        try:
            return t, u, ca.Function("u", [t, model.q, model.qd], [u])
        except RuntimeError as e:
            raise failure(
                f"{origin}: the input depends on symbols that are not ctx.t, ctx.q or ctx.qd "
                f"({str(e).strip().splitlines()[-1]})"
            ) from None
    return t, u, ca.Function("u", [t, model.q, model.qd], [u])


# -- the noise sequence ------------------------------------------------------------


MASK64 = (1 << 64) - 1


class SplitMix64:
    """The generator of docs/scenarios.md (wrapping 64-bit arithmetic on Python ints)."""

    def __init__(self, seed: int) -> None:
        self.state = seed & MASK64

    def next(self) -> int:
        self.state = (self.state + 0x9E3779B97F4A7C15) & MASK64
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK64
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK64
        return z ^ (z >> 31)

    def normal(self) -> float:
        """One standard normal from two outputs (Box-Muller, the cosine branch only)."""
        a, b = self.next(), self.next()
        # u1 is in (0, 1], so that the logarithm is finite; both quotients are exact.
        u1 = ((a >> 11) + 1) / 2.0**53
        u2 = (b >> 11) / 2.0**53
        return math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)


# -- simulation --------------------------------------------------------------------


@dataclass
class Point:
    """An instant of the timeline: an output time, a controller sample, a disturbance edge."""

    t: float
    output: bool = False
    sample: bool = False


@dataclass
class Trajectory:
    t: list[float]
    q: list[list[float]]
    qd: list[list[float]]
    u: list[list[float]]
    stopped: dict[str, Any] | None  # None or {"t", "coordinate", "value"} of the first sample outside
    exits: list[dict[str, Any]]  # every exit from a domain, with on_domain_exit = "report"
    rtol: float
    atol: float


class IntegrationFailure(Exception):
    pass


def output_grid(duration: float, step: float) -> list[float]:
    """0, step, 2 step, ... up to duration, which is always the last point."""
    count = duration / step
    n = round(count)
    if abs(count - n) <= 1e-9 * max(n, 1):
        return [k * step for k in range(n)] + [duration]
    n = math.floor(count)
    return [k * step for k in range(n + 1)] + [duration]


def timeline(scenario: Scenario) -> list[Point]:
    outputs = output_grid(scenario.duration, scenario.output_step)
    spacing = [scenario.output_step]
    sample_time = scenario.controller.sample_time if scenario.controller is not None else 0.0
    sampled = sample_time > 0
    samples = []
    if sampled:
        spacing.append(sample_time)
    tolerance = MERGE_FRACTION * min(spacing)
    if sampled:
        # No sample at t = duration: nothing is integrated after it, so the last row's u is
        # the hold of the last sample before the end, as in the Rust simulation.
        k = 0
        while k * sample_time < scenario.duration - tolerance:
            samples.append(k * sample_time)
            k += 1
    # The output grid's own values win a tie: the fixture's t is exactly that grid.
    candidates = [(t, 0) for t in outputs] + [(t, 1) for t in samples]
    for d in scenario.disturbances:
        candidates += [(t, 2) for t in (d.start, d.end) if 0 < t < scenario.duration]
    candidates.sort()
    points: list[Point] = []
    for t, kind in candidates:
        if points and t - points[-1].t <= tolerance:
            point = points[-1]
        else:
            point = Point(t)
            points.append(point)
        if kind == 0:
            point.t, point.output = t, True
        point.sample |= kind == 1
    return points


def disturbance_force(scenario: Scenario, a: float, b: float) -> list[float]:
    n = len(scenario.model.coordinates)
    force = [0.0] * n
    middle = 0.5 * (a + b)
    for d in scenario.disturbances:
        if d.start < middle < d.end:
            force[d.coordinate] += d.value
    return force


class Simulator:
    """The closed loop of one scenario, integrated piece by piece with CVODES.

    A piece is a stretch of constant parameters (held input, disturbance force)
    and is one call of an integrator with the piece's output times as its grid.
    The held input and the force are integrator parameters, not CasADi's
    piecewise-constant `u` input: CVODES was seen to step across a change of `u`
    at a grid point (it failed on a pulse), so each change starts a new call."""

    METHODS: ClassVar[tuple[dict[str, str], ...]] = (
        {"linear_multistep_method": "adams", "nonlinear_solver_iteration": "functional"},
        {"linear_multistep_method": "bdf", "nonlinear_solver_iteration": "newton"},
    )

    def __init__(self, scenario: Scenario, rtol: float | None = None, atol: float | None = None) -> None:
        self.scenario = scenario
        self.rtol = scenario.rtol if rtol is None else rtol
        self.atol = scenario.atol if atol is None else atol
        loaded = scenario.model
        model = loaded.model
        n, m = len(model.coordinates), len(loaded.input_names)
        self.n, self.m = n, m
        controller = scenario.controller
        self.sampled = controller is not None and controller.sample_time > 0
        law = make_law(scenario)
        self.numeric: NumericLaw | None = None
        self.u_function: ca.Function | None = None
        if isinstance(law, NumericLaw):
            self.numeric = law
            t, u_expr = ca.SX.sym("t"), ca.SX.zeros(m, 1)  # sampled: the held input is a parameter
        else:
            t, u_expr, self.u_function = law

        values = [scenario.plant_params[name] for name in model.parameters]
        M, C, G = (substitute(e, model.p, values) for e in loaded.terms)
        s = ca.SX.sym("s")  # time since the start of the piece
        t_start = ca.SX.sym("t_start")
        tau_d = ca.SX.sym("tau_d", n)
        if self.sampled:
            u = ca.SX.sym("u_held", m)
            p = ca.vertcat(t_start, u, tau_d)
        else:
            u = ca.substitute(u_expr, t, t_start + s)
            p = ca.vertcat(t_start, tau_d)
        force = substitute(loaded.forces(u), model.p, values) + tau_d
        qdd = ca.solve(M, force - ca.mtimes(C, model.qd) - G)
        self.dae = {"x": ca.vertcat(model.q, model.qd), "t": s, "p": p, "ode": ca.vertcat(model.qd, qdd)}
        self.cache: dict[tuple[int, tuple[float, ...]], ca.Function] = {}
        self.u_held: Vector = np.zeros(m)

    def integrator(self, offsets: Sequence[float], method: int) -> ca.Function:
        key = (method, tuple(round(o, 12) for o in offsets))
        if key not in self.cache:
            options: dict[str, Any] = dict(
                self.METHODS[method], reltol=self.rtol, abstol=self.atol, max_num_steps=MAX_NUM_STEPS
            )
            self.cache[key] = ca.integrator("piece", "cvodes", self.dae, 0.0, list(offsets), options)
        return self.cache[key]

    def advance(self, x: Vector, offsets: Sequence[float], p: Sequence[float]) -> Vector:
        """The states at t_start + offsets, Adams first and BDF if Adams fails."""
        errors = []
        for method in range(len(self.METHODS)):
            try:
                columns: Vector = self.integrator(offsets, method)(x0=x, p=p)["xf"].full()
            except RuntimeError as e:
                errors.append(str(e).strip().splitlines()[-1])
                continue
            if np.all(np.isfinite(columns)):
                return columns
            errors.append("the state is not finite")
        raise IntegrationFailure("; ".join(errors))

    def run(self) -> Trajectory:
        sc = self.scenario
        loaded, coordinates = sc.model, sc.model.coordinates
        n = self.n
        points = timeline(sc)
        # Drawn from only with [noise], which has a seed.
        noise = SplitMix64(sc.noise_seed if sc.noise_seed is not None else 0)
        x = np.array(sc.initial_q + sc.initial_qd, dtype=float)
        self.u_held = np.zeros(self.m)
        result = Trajectory([], [], [], [], None, [], self.rtol, self.atol)
        outside = [False] * n
        if self.numeric is not None:
            self.numeric.reset()

        def sample(t: float, state: Vector) -> Vector:
            measured = state[:n].copy()
            for index, std in sc.noise_std.items():
                measured[index] += std * noise.normal()
            u: Vector
            if self.numeric is not None:
                try:
                    u = self.numeric(t, measured, state[n:].copy())
                except ScenarioError:
                    raise
                except Exception as e:
                    raise ScenarioError(
                        f"{sc.display}: law {self.numeric.name} failed at the sample t = {t!r}: {type(e).__name__}: {e}"
                    ) from None
            else:
                assert self.u_function is not None
                u = self.u_function(t, measured, state[n:]).full().ravel()
            if not np.all(np.isfinite(u)):
                raise ScenarioError(f"{sc.display}: the law gave a non-finite input {list(u)} at t = {t!r}")
            return u

        def visit(point: Point, state: Vector) -> bool:
            """Handles the state at a point; False ends the run."""
            if point.sample:
                self.u_held = sample(point.t, state)
            if not point.output:
                return True
            for index, name in enumerate(coordinates):
                value = float(state[index])
                if inside(value, loaded.bounds[index]):
                    outside[index] = False
                    continue
                if not math.isfinite(value):
                    raise ScenarioError(f"{sc.display}: {name} is not finite at t = {point.t!r}")
                exit_ = {"t": point.t, "coordinate": name, "value": value}
                if sc.on_domain_exit == "stop":
                    result.stopped = exit_
                    return False
                if not outside[index]:
                    result.exits.append(exit_)
                outside[index] = True
            result.t.append(point.t)
            result.q.append([float(v) for v in state[:n]])
            result.qd.append([float(v) for v in state[n:]])
            if self.sampled:
                result.u.append([float(v) for v in self.u_held])
            return True

        self._track(points, x, visit)
        if not self.sampled and result.t:
            assert self.u_function is not None  # a numeric law is sampled
            # The continuous law is evaluated once for all samples: one call per sample would cost
            # more than the integration itself.
            u = (
                self.u_function.map(len(result.t))(np.array(result.t), np.array(result.q).T, np.array(result.qd).T)
                .full()
                .reshape(self.m, len(result.t))
            )
            if not np.all(np.isfinite(u)):
                at = int(np.nonzero(~np.all(np.isfinite(u), axis=0))[0][0])
                raise ScenarioError(
                    f"{sc.display}: the law gave a non-finite input {list(u[:, at])} at t = {result.t[at]!r}"
                )
            result.u = [[float(v) for v in column] for column in u.T]
        return result

    def _track(self, points: list[Point], x: Vector, visit: Callable[[Point, Vector], bool]) -> None:
        """Integrates from point to point, calling visit(point, state) until it returns False."""
        sc, n = self.scenario, self.n
        if not visit(points[0], x):
            return
        # Pieces of constant parameters: a new one at every sample (a new held input)
        # and wherever the disturbance force changes.
        pieces, start, last_force = [], 0, None
        for j in range(1, len(points)):
            force = disturbance_force(sc, points[j - 1].t, points[j].t)
            if j - 1 > start and ((self.sampled and points[j - 1].sample) or force != last_force):
                pieces.append((start, j - 1))
                start = j - 1
            last_force = force
        pieces.append((start, len(points) - 1))

        queue = list(reversed(pieces))
        while queue:
            a, b = queue.pop()
            t_a = points[a].t
            force = disturbance_force(sc, t_a, points[a + 1].t)
            p = [t_a, *(self.u_held if self.sampled else []), *force]
            offsets = [points[j].t - t_a for j in range(a + 1, b + 1)]
            try:
                columns = self.advance(x, offsets, p)
            except IntegrationFailure as e:
                if b - a > 1:
                    # Point by point, so that a domain exit before the failure still ends the run cleanly.
                    queue.extend((j, j + 1) for j in reversed(range(a, b)))
                    continue
                raise ScenarioError(
                    f"{sc.display}: the integration failed between t = {t_a!r} and t = {points[b].t!r} "
                    f"(q = {list(x[:n])}, qd = {list(x[n:])} at t = {t_a!r}): {e}"
                ) from None
            for j in range(a + 1, b + 1):
                x = columns[:, j - a - 1]
                if not visit(points[j], x):
                    return


def simulate(scenario: Scenario, rtol: float | None = None, atol: float | None = None) -> Trajectory:
    return Simulator(scenario, rtol, atol).run()


def time_scenarios(paths: list[Path], registry: Registry, models_dir: Path, repeats: int) -> int:
    """Median seconds per run of each scenario, integrators built beforehand, as the benchmark
    compares them with the Rust side's."""
    times: dict[str, float] = {}
    models: dict[str, LoadedModel] = {}
    for path in paths:
        scenario = read_scenario(path, registry, models_dir, models)
        simulator = Simulator(scenario)
        simulator.run()
        runs = []
        for _ in range(repeats):
            began = time.perf_counter()
            simulator.run()
            runs.append(time.perf_counter() - began)
        times[path.stem] = sorted(runs)[len(runs) // 2]
    print(json.dumps(times))
    return 0


# -- fixtures ----------------------------------------------------------------------


# A fixture keeps about this many samples of the output grid (and always the last): enough to
# follow every swing of the papers' runs, few enough that the files stay reviewable.
FIXTURE_SAMPLES = 200


def build_fixture(scenario: Scenario, trajectory: Trajectory) -> dict[str, Json]:
    count = len(trajectory.t)
    stride = max(1, math.ceil((count - 1) / FIXTURE_SAMPLES))
    keep = list(range(0, count, stride))
    if count and keep[-1] != count - 1:
        keep.append(count - 1)

    def pick(rows: list[Any]) -> list[Any]:
        return [rows[i] for i in keep]

    return {
        "scenario": scenario.display,
        "model": scenario.model.model.model_id,
        "integrator": "cvodes",
        "rtol": trajectory.rtol,
        "atol": trajectory.atol,
        "t": pick(trajectory.t),
        "q": pick(trajectory.q),
        "qd": pick(trajectory.qd),
        "u": pick(trajectory.u),
        "stopped": trajectory.stopped,
    }


def render(fixture: dict[str, Json]) -> str:
    """JSON with one sample per line; floats as Python's repr, which round-trips."""
    parts = []
    for key, value in fixture.items():
        if isinstance(value, list) and value:
            rows = ",\n".join("  " + json.dumps(row, allow_nan=False) for row in value)
            text = f"[\n{rows}\n ]"
        else:
            text = json.dumps(value, allow_nan=False)
        parts.append(f" {json.dumps(key)}: {text}")
    return "{\n" + ",\n".join(parts) + "\n}\n"


# How far a current trajectory fixture may be from one written on another machine. A stiff
# closed loop amplifies the last bits that the CPU's BLAS kernels change in CVODES' linear
# solves: the tower crane's LQR (gains up to 3e5) moves its inputs by 1.2e-6 relative between
# OpenBLAS's Haswell kernels and the ones it detects itself, with P and K the same to 3e-12.
# A fixture that no longer comes from the scenario, the law or the model is off by far more.
TRAJECTORY_CHECK_TOLERANCE = 1e-5


def check(rendered: dict[str, str], out_dir: Path, every_scenario: bool) -> int:
    """Compares the rendered fixtures with out_dir; returns the exit status."""
    return crosscheck.check_fixtures(
        rendered,
        out_dir,
        every_scenario,
        "scenarios",
        "simulate.py",
        "trajectory fixture(s)",
        TRAJECTORY_CHECK_TOLERANCE,
    )


def write(stem: str, text: str, out_dir: Path) -> str:
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"{stem}.json"
    # Unchanged files are left alone so that their timestamps stay too.
    if path.is_file() and path.read_text(encoding="utf-8") == text:
        return f"unchanged {show(path)}"
    with open(path, "w", encoding="utf-8", newline="\n") as file:
        file.write(text)
    return f"wrote {show(path)}"


# -- claims ------------------------------------------------------------------------


def claim_value(scenario: Scenario, trajectory: Trajectory, claim: Claim) -> float:
    """Our value of a claim's metric, on the output grid with the end point included."""
    loaded = scenario.model
    signal = signal_of(claim.signal, loaded.coordinates, loaded.input_names)
    if signal is None:
        raise AssertionError(claim.signal)  # read_claim has checked it
    kind, index = signal
    t = np.array(trajectory.t)
    if len(t) == 0:
        return math.nan
    if kind == "tau":
        s = plant_forces_along(scenario, trajectory)[index]
    else:
        rows = {"q": trajectory.q, "qd": trajectory.qd, "u": trajectory.u}[kind]
        s = np.array([row[index] for row in rows])
    after = t >= (claim.after or 0.0) - MERGE_FRACTION * scenario.output_step
    match claim.metric:
        case "final":
            return float(s[-1])
        case "max_abs":
            return float(np.max(np.abs(s)))
        case "max_abs_after":
            return float(np.max(np.abs(s[after]))) if after.any() else math.nan
        case "max":
            return float(np.max(s))
        case "min":
            return float(np.min(s))
        case "rms_after":
            return float(np.sqrt(np.mean(s[after] ** 2))) if after.any() else math.nan
        case "settling_time":
            target = scenario.target[loaded.coordinates[index]] if kind == "q" else 0.0
            out = np.nonzero(np.abs(s - target) > claim.band)[0]
            if len(out) == 0:
                return float(t[0])
            return math.inf if out[-1] == len(s) - 1 else float(t[out[-1] + 1])
    raise AssertionError(claim.metric)


def plant_forces_along(scenario: Scenario, trajectory: Trajectory) -> Vector:
    """tau_plant at every output sample, from its q, qd and the input applied there (N x samples)."""
    count, n = len(trajectory.t), len(scenario.model.coordinates)
    u = np.array(trajectory.u, dtype=float).reshape(count, len(scenario.model.input_names))
    tau = plant_force_function(scenario).map(count)(np.array(trajectory.q).T, np.array(trajectory.qd).T, u.T)
    return np.array(tau.full()).reshape(n, count)


def claim_holds(claim: Claim, ours: float) -> bool:
    if not math.isfinite(ours) and not (math.isinf(ours) and claim.compare == "at_least"):
        return False
    if claim.compare == "within":
        return abs(ours - claim.paper) <= claim.tolerance
    if claim.compare == "at_most":
        return ours <= claim.paper + claim.tolerance
    return ours >= claim.paper - claim.tolerance


def claims_table(scenario: Scenario, trajectory: Trajectory) -> list[str]:
    lines = []
    for number, claim in enumerate(scenario.claims):
        ours = claim_value(scenario, trajectory, claim)
        holds = claim_holds(claim, ours)
        observed = "agrees" if holds else "disagrees"
        mark = "ok" if observed == claim.verdict else f"MISMATCH (file says {claim.verdict})"
        line, _ = scenario.reader.positions.key(("claims", number))
        lines.append(
            f"  {scenario.display}:{line} {claim.where}: {claim.metric}({claim.signal}) "
            f"ours {ours:.6g}, paper {claim.paper:.6g}, {claim.compare} {claim.tolerance:g} "
            f"-> {observed}: {mark}"
        )
    return lines


# -- command line --------------------------------------------------------------------


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description="Simulate the scenario files with CasADi into JSON trajectory fixtures."
    )
    parser.add_argument("scenarios", nargs="*", type=Path, help="scenario files (default: every scenarios/*.toml)")
    parser.add_argument("--check", action="store_true", help="compare with the fixtures instead of writing")
    parser.add_argument("--out", type=Path, default=FIXTURES_DIR, help="fixture directory")
    parser.add_argument("--controllers", type=Path, default=CONTROLLERS_DIR, help="folder of the law modules")
    parser.add_argument("--models", type=Path, default=MODELS_DIR, help="folder of the model files")
    parser.add_argument("--claims", action="store_true", help="print every claim with our value")
    parser.add_argument("--laws", action="store_true", help="list the laws and exit")
    parser.add_argument(
        "--time",
        type=int,
        metavar="REPEATS",
        help="print one JSON object: per scenario, the median wall time (s) of REPEATS runs "
        "after a first run that builds the integrators; writes no fixture",
    )
    parser.add_argument(
        "--estimate-error",
        action="store_true",
        help="integrate again at 1/100 of the tolerances and print the largest difference",
    )
    args = parser.parse_args(argv)

    registry = Registry(args.controllers)
    every = not args.scenarios
    for problem in registry.problems:
        print(("" if every or args.laws else "warning: ") + problem, file=sys.stderr)
    if args.laws:
        for name, law in sorted(registry.laws.items()):
            table = f"  table: [controller.{law.table[0]}]" if law.table is not None else ""
            print(f"{name}  gains: {law.describe_gains()}{table}  ({show(law.module)})")
        return 2 if registry.problems else 0

    paths = args.scenarios or sorted(SCENARIOS_DIR.glob("*.toml"))
    if args.time:
        return time_scenarios(paths, registry, args.models, args.time)
    if not paths and not args.check:
        print(f"{show(SCENARIOS_DIR)}: no scenario files", file=sys.stderr)
    rendered: dict[str, str] = {}
    errors: list[str] = []
    models: dict[str, LoadedModel] = {}
    started = time.perf_counter()
    for path in paths:
        began = time.perf_counter()
        try:
            if path.stem in rendered:
                raise ScenarioError(f"{show(path)}: a second scenario named {path.stem}")
            scenario = read_scenario(path, registry, args.models, models)
            trajectory = simulate(scenario)
            text = render(build_fixture(scenario, trajectory))
        except ScenarioError as e:
            errors.append(str(e))
            print(str(e), file=sys.stderr)
            continue
        rendered[path.stem] = text
        notes = [f"{len(trajectory.t)} samples", f"{time.perf_counter() - began:.2f} s"]
        if trajectory.stopped:
            s = trajectory.stopped
            notes.append(f"stopped: {s['coordinate']} = {s['value']:.6g} outside its domain at t = {s['t']:g}")
        notes += [f"left the domain: {e['coordinate']} = {e['value']:.6g} at t = {e['t']:g}" for e in trajectory.exits]
        if args.estimate_error:
            fine = simulate(scenario, scenario.rtol / 100, scenario.atol / 100)
            notes.append(f"max |difference| at 1/100 of the tolerances: {trajectory_difference(trajectory, fine):.2e}")
        status = "" if args.check else write(path.stem, text, args.out) + ": "
        print(f"{status}{show(path)} ({'; '.join(notes)})")
        if args.claims:
            print("\n".join(claims_table(scenario, trajectory)))
    print(f"{len(paths)} scenario(s) in {time.perf_counter() - started:.1f} s")
    if errors or (every and registry.problems):
        return 2
    if args.check:
        return check(rendered, args.out, every_scenario=every)
    return 0


def trajectory_difference(a: Trajectory, b: Trajectory) -> float:
    """The largest difference of q and qd between two runs, relative to the size of the entries above 1."""
    worst = 0.0
    for rows_a, rows_b in ((a.q, b.q), (a.qd, b.qd)):
        for ra, rb in zip(rows_a, rows_b):
            for x, y in zip(ra, rb):
                worst = max(worst, abs(x - y) / max(1.0, abs(x), abs(y)))
    return worst


if __name__ == "__main__":
    sys.exit(main())
