#!/usr/bin/env python3
"""Independent CasADi cross-check of the Euler-Lagrange terms of the crane models.

Reads the model files (docs/model-language.md) with a parser of its own, builds
the kinetic energy T(q, qd) and the potential energy V(q) as CasADi SX
expressions and lets CasADi differentiate them:

    M    = d^2 T / d qd^2
    C_ij = sum_k 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) qd_k   (Christoffel symbols)
    G    = dV / dq
    Mdot = sum_k dM/dq_k qd_k
    ID   = M qdd + C qd + G                (inverse dynamics)
    dID_dq[i][j] = d ID_i / d q_j,  dID_dqd[i][j] = d ID_i / d qd_j

and, from the inputs u ([inputs], or one per `actuated = true` coordinate), the
Rayleigh function D(q, qd) of [dissipation] and the [forces] entries, the total
generalized force

    tau  = sum over the forces of Q - dD/dqd (+ u_i on each actuated coordinate i)
           Q = J_p' F for a force F `at` a point p(q), J_p = dp/dq;
           Q = J_w' torque for a torque on a body of `angular_velocity` w = J_w qd;
           Q = F e_i for a force `on` coordinate i
    B    = dtau / du                       (checked to be a function of q only)
    R    = d^2 D / d qd^2                  (the damping matrix, D = qd' R qd / 2)
    dtau_dq[i][j] = d tau_i / d q_j,  dtau_dqd[i][j] = d tau_i / d qd_j

and the positions at q of the points a view draws ([visual.points], or without
[visual] the origin and every [let] position whose dt(...) is taken), one
[x, y, z] per point in "visual".

The terms are evaluated at deterministic samples and written as JSON fixtures,
tests/fixtures/casadi/<model id>.json, that the Rust tests compare against.

Samples: random.Random seeded with zlib.crc32 of the model id. First the
parameter sets are drawn: the defaults, then 3 sets in which every parameter is
its default times uniform(0.5, 2) (uniform(0.1, 1) for a zero default), drawn
in file order. Then, for each set in turn, 5 states, each drawing q coordinate
by coordinate and then qd from uniform(-2, 2). A coordinate whose domain has
both bounds is drawn from the inner 90% of the interval, one with only a lower
bound lo from uniform(lo + 0.1, lo + 3), one with only an upper bound hi from
uniform(hi - 3, hi - 0.1), and one without a domain from uniform(-2, 2).
The accelerations qdd of sample k (counted from 0) come from a stream of their
own, random.Random seeded with zlib.crc32 of "<model id> qdd <k>", one
uniform(-2, 2) per coordinate, so that they leave the other samples as they are.
The inputs u of sample k likewise come from random.Random seeded with zlib.crc32
of "<model id> u <k>", one uniform(-2, 2) per input in input order.

A fixture holds "model", "source_file", "casadi_version", "coordinates",
"parameters", "inputs" (the input names in input order; [] without inputs) and
"samples", each with params, q, qd, M, C, G, Mdot, T, V, qdd, ID, dID_dq,
dID_dqd, then u, B (N rows of m entries, rows of [] for m = 0), tau, dtau_dq,
dtau_dqd, D and R (D = 0 and R = 0 without [dissipation]). Matrices are lists
of rows.

At the samples it is also checked that D has no term of degree 0 or 1 in the
velocities, that R is positive semidefinite, that no angular velocity has a
velocity-free term and that B has full column rank.

Usage (paths of model files are relative to the working directory; without
any, every models/*.toml of the repository is used):

    crosscheck.py [MODEL.toml ...]          write the fixtures
    crosscheck.py --check [MODEL.toml ...]  compare with the fixtures on disk
    crosscheck.py --out DIR ...             use DIR instead of tests/fixtures/casadi
    crosscheck.py --no-compare MODEL.toml   write without comparing with the generated code
    crosscheck.py --crane PATH MODEL.toml   compare with PATH's `crane eval` (default: the
                                            repository's target/release/crane, else cargo run)

Given model files (and no --check), it is the second opinion on them: after writing
each one's fixture it evaluates the generated code at every sample of that fixture
with `crane eval` (crane_casadi.rust) and says whether the two derivations agree.

Exit status: 0 on success; 1 if --check finds stale, missing or orphaned
fixtures, or if a model given by name disagrees with the generated code or is
not in it yet; 2 if a model cannot be read (reported as `file:line: message`).
"""

import argparse
import ast
import itertools
import json
import math
import random
import re
import sys
import tomllib
import zlib
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeAlias

import casadi as ca
import numpy as np

from crane_casadi import rust


def find_root() -> Path:
    """The repository: the checkout this package lies in (build-tools/casadi/crane_casadi),
    else, for a copy installed elsewhere, the nearest folder at or above the working
    directory that has models/ and Cargo.toml."""

    def is_root(folder: Path) -> bool:
        return (folder / "models").is_dir() and (folder / "Cargo.toml").is_file()

    checkout = Path(__file__).resolve().parents[3]
    if is_root(checkout):
        return checkout
    here = Path.cwd().resolve()
    return next((folder for folder in (here, *here.parents) if is_root(folder)), checkout)


ROOT = find_root()
MODELS_DIR = ROOT / "models"
FIXTURES_DIR = ROOT / "tests" / "fixtures" / "casadi"

RANDOM_PARAMETER_SETS = 3
STATES_PER_PARAMETER_SET = 5
CASADI_VERSION: str = ca.__version__  # type: ignore[attr-defined]  # casadi's stubs leave it out
# Highest power of the integration variable that integrate() accepts.
MAX_INTEGRAND_DEGREE = 12
# --check tolerance: another machine's libm may round sin/cos differently.
CHECK_TOLERANCE = 1e-9

BUILTINS = frozenset("pi sin cos sqrt tanh exp abs dot dt inner norm2 norm transpose Rx Ry Rz integrate".split())
IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
# Numbers as the model language writes them. Signs are unary minus; Python's
# hex, digit separators and complex literals are not numbers of the language.
NUMBER = re.compile(r"(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?\Z")

Shape: TypeAlias = tuple[int, int]
# (lower, upper) bounds of a coordinate's domain; None for a missing bound.
Bounds: TypeAlias = tuple[float | None, float | None]
# The integration variables in scope, by name.
Local: TypeAlias = dict[str, ca.SX]
# A parsed JSON value (a fixture and its samples).
Json: TypeAlias = Any

SCALAR: Shape = (1, 1)
VECTOR: Shape = (3, 1)
MATRIX: Shape = (3, 3)
SHAPE_NAMES = {SCALAR: "a scalar", VECTOR: "a 3-vector", MATRIX: "a 3x3 matrix"}

TABLES = ("model", "coordinates", "parameters", "derived", "let", "energy", "inputs", "dissipation", "forces", "visual")
KEYS = {
    "model": {"name", "title", "source"},
    "coordinates": {"unit", "doc", "actuated", "domain"},
    "parameters": {"value", "unit", "doc"},
    "energy": {"T", "V"},
    "inputs": {"unit", "doc", "min", "max"},
    "dissipation": {"D"},
    "forces": {"at", "force", "angular_velocity", "torque", "on", "doc"},
}
# The kinds of [forces.<name>]: the key that names the kind, and the key of the force it applies.
FORCE_KINDS = {"at": "force", "angular_velocity": "torque", "on": "force"}
ARITY = {
    "sin": 1,
    "cos": 1,
    "sqrt": 1,
    "tanh": 1,
    "exp": 1,
    "abs": 1,
    "dot": 1,
    "dt": 1,
    "Rx": 1,
    "Ry": 1,
    "Rz": 1,
    "transpose": 1,
    "inner": 2,
    "norm2": 1,
    "norm": 1,
    "integrate": 4,
}
# Relative tolerance of the checks at the sample states (quadratic forms, semidefiniteness, rank).
SAMPLE_TOLERANCE = 1e-9
DOMAIN_FORMS = "`abs(q) < c`, `q > c`, `q < c` or `a < q < b` (or with `<=`, `>=`)"


class ModelError(Exception):
    """A model the cross-check cannot read; the text is `file:line: message`."""


@dataclass(frozen=True)
class Where:
    """The origin of a value in a model file, for error messages."""

    file: str
    line: int
    key: str

    def error(self, message: str) -> ModelError:
        return ModelError(f"{self.file}:{self.line}: {message}")


class KeyLines:
    """Line numbers of the table headers and keys of a TOML file.

    tomllib keeps no positions, so the text is scanned for `[table]` headers and
    `key =` lines, which is all the layout model files use."""

    HEADER = re.compile(r"\[([^\[\]]+)\]\s*(#.*)?\Z")
    KEY = re.compile(r"([A-Za-z0-9_\-.\"' ]+?)\s*=")

    def __init__(self, text: str) -> None:
        self.lines: dict[tuple[str, ...], int] = {}
        table: tuple[str, ...] = ()
        multiline: str | None = None  # closing delimiter of a multi-line string being skipped
        for number, raw in enumerate(text.splitlines(), start=1):
            line = raw.strip()
            if multiline:
                if multiline in line:
                    multiline = None
            elif header := self.HEADER.match(line):
                table = self._path(header[1])
                self.lines.setdefault(table, number)
            elif key := self.KEY.match(line):
                self.lines.setdefault(table + self._path(key[1]), number)
                rest = line[key.end() :]
                multiline = next((d for d in ('"""', "'''") if rest.count(d) % 2), None)

    @staticmethod
    def _path(dotted: str) -> tuple[str, ...]:
        return tuple(part.strip().strip("\"'") for part in dotted.split("."))

    def line(self, *key: str) -> int:
        """The line of the key, else of the nearest enclosing key or table it is in."""
        for end in range(len(key), 0, -1):
            if key[:end] in self.lines:
                return self.lines[key[:end]]
        return 1


@dataclass
class Env:
    """What the expressions of one part of a model may refer to."""

    names: dict[str, ca.SX]  # name -> SX value
    coordinates: dict[str, int]  # coordinate name -> index into q
    q: ca.SX
    qd: ca.SX
    allowed: str  # which names are allowed, for the unknown-name message
    refused: dict[str, str] = field(default_factory=dict)  # name -> why it cannot be used here
    u: ca.SX = field(default_factory=lambda: ca.SX(0, 1))  # the inputs, if they may be used here


def constant_env() -> Env:
    empty = ca.SX(0, 1)
    return Env({"pi": ca.SX(math.pi)}, {}, empty, empty, "only numbers and pi are allowed here")


class ParsedExpression:
    """One expression string of a model, parsed with `ast`, with the error messages about it.

    Once `^` is written `**` the model language is a subset of Python's
    expression grammar with the same precedences: `**` binds tighter than a
    unary minus on its left and is right-associative, so `-x^2` is `-(x^2)` and
    `x^-1` parses. (Python's own `^` is a low-precedence xor that would read
    `a*b^2` as `(a*b)^2`.) Subclasses evaluate the tree and reject every node
    the language does not have."""

    def __init__(self, text: object, where: Where) -> None:
        if not isinstance(text, str):
            raise where.error(f"{where.key} must be an expression string")
        self.where = where
        self.text = " ".join(text.split())  # line breaks of multi-line strings are blanks
        if "**" in self.text:
            raise self._syntax("`**` is not an operator (powers are written `^`)")
        # A `#` or `\` would make Python skip or join text silently.
        if bad := re.search(r"[^\x20-\x7e]|[#\\]", self.text):
            raise self._syntax(f"unexpected character {bad[0]!r}")
        self.source = self.text.replace("^", "**")
        try:
            self.tree = ast.parse(self.source, mode="eval").body
        except SyntaxError as e:
            raise self._syntax(e.msg) from None

    def _segment(self, node: ast.AST) -> str:
        return (ast.get_source_segment(self.source, node) or "").replace("**", "^")

    def _syntax(self, message: str) -> ModelError:
        return self.where.error(f"syntax error in {self.where.key}: {message}: `{self.text}`")

    def _unsupported(self, node: ast.AST, why: str) -> ModelError:
        return self.where.error(f"unsupported construct `{self._segment(node)}` in {self.where.key}: {why}")

    def _error(self, node: ast.AST, message: str) -> ModelError:
        return self.where.error(f"in {self.where.key}, `{self._segment(node)}`: {message}")


class Expression(ParsedExpression):
    """One expression string of a model, evaluated to a CasADi SX.

    Values are SX of shape 1x1 (scalar), 3x1 (vector) or 3x3 (matrix)."""

    def __init__(self, text: object, env: Env, where: Where) -> None:
        super().__init__(text, where)
        self.env = env

    def value(self, shape: Shape | None = None) -> ca.SX:
        """The value of the expression; with `shape`, it must have that shape."""
        if shape is None:
            return self._eval(self.tree, {})
        return self._expect(self.tree, self._eval(self.tree, {}), shape, self.where.key)

    def constant(self, node: ast.expr, local: Local | None = None, what: str = "the value") -> float:
        """The float value of a constant scalar subexpression (made of numbers and pi)."""
        value = self._eval(node, local or {})
        if value.shape != SCALAR or not value.is_constant():
            raise self._error(node, f"{what} must be a constant number")
        return float(ca.evalf(value))

    # -- shapes ------------------------------------------------------------

    def _expect(self, node: ast.AST, value: ca.SX, shape: Shape, what: str) -> ca.SX:
        if value.shape != shape:
            raise self._error(node, f"{what} must be {SHAPE_NAMES[shape]}, not {SHAPE_NAMES[value.shape]}")
        return value

    def _scalar(self, node: ast.expr, local: Local, what: str) -> ca.SX:
        return self._expect(node, self._eval(node, local), SCALAR, what)

    # -- evaluation ----------------------------------------------------------

    def _eval(self, node: ast.expr, local: Local) -> ca.SX:
        """Evaluates `node`; `local` holds the integration variables in scope."""
        match node:
            case ast.Constant(value=int() | float()) if not isinstance(node.value, bool):
                if not NUMBER.match(self._segment(node)):
                    raise self._unsupported(node, "not a number of the model language")
                number = float(self._segment(node))
                if not math.isfinite(number):
                    raise self._error(node, "number out of range")
                return ca.SX(number)
            case ast.Name(id=name):
                if name in local:
                    return local[name]
                if name in self.env.names:
                    return self.env.names[name]
                if name in self.env.refused:
                    raise self._error(node, self.env.refused[name])
                raise self._error(node, f"unknown name ({self.env.allowed})")
            case ast.UnaryOp(op=ast.USub(), operand=operand):
                return -self._eval(operand, local)
            case ast.BinOp():
                return self._binop(node, local)
            case ast.Call():
                return self._call(node, local)
            case ast.List():
                return self._literal(node, local, row=False)
            case ast.Subscript():
                return self._index(node, local)
            case ast.Compare():
                raise self._unsupported(node, "comparisons only appear in domains")
        raise self._unsupported(node, "not part of the model language")

    def _binop(self, node: ast.BinOp, local: Local) -> ca.SX:
        if isinstance(node.op, ast.Pow):
            base = self._scalar(node.left, local, "the base of `^`")
            return ca.constpow(base, self.constant(node.right, local, "an exponent"))
        if not isinstance(node.op, (ast.Add, ast.Sub, ast.Mult, ast.Div)):
            raise self._unsupported(node, "operator not in the model language")
        a, b = self._eval(node.left, local), self._eval(node.right, local)
        shapes = f"{SHAPE_NAMES[a.shape]} and {SHAPE_NAMES[b.shape]}"
        if isinstance(node.op, (ast.Add, ast.Sub)):
            if a.shape != b.shape:
                raise self._error(node, f"cannot add or subtract {shapes}")
            return a + b if isinstance(node.op, ast.Add) else a - b
        if isinstance(node.op, ast.Div):
            if b.shape != SCALAR:
                raise self._error(node, f"cannot divide by {SHAPE_NAMES[b.shape]}")
            return a / b
        if SCALAR in (a.shape, b.shape):
            return a * b
        if a.shape == MATRIX:
            return ca.mtimes(a, b)
        hint = " (use inner(u, v))" if a.shape == b.shape == VECTOR else ""
        raise self._error(node, f"cannot multiply {shapes}{hint}")

    def _call(self, node: ast.Call, local: Local) -> ca.SX:
        name = node.func.id if isinstance(node.func, ast.Name) else None
        if name is None or name not in ARITY:
            raise self._unsupported(node, "not a function of the model language")
        if node.keywords or any(isinstance(arg, ast.Starred) for arg in node.args):
            raise self._unsupported(node, "functions take plain positional arguments")
        if len(node.args) != ARITY[name]:
            raise self._error(node, f"{name} takes {ARITY[name]} argument(s)")
        if name == "dot":
            return self._velocity(node.args[0])
        if name == "integrate":
            return self._integrate(node, local)
        arg = node.args[0]
        value = self._eval(arg, local)
        match name:
            case "sin" | "cos" | "sqrt" | "tanh" | "exp":
                function: Callable[[ca.SX], ca.SX] = getattr(ca, name)
                return function(self._expect(arg, value, SCALAR, f"the argument of {name}"))
            case "abs":
                # CasADi differentiates fabs to sign (sign(0) = 0) and sign to 0, as the language does.
                return ca.fabs(self._expect(arg, value, SCALAR, "the argument of abs"))
            case "Rx" | "Ry" | "Rz":
                return rotation(name, self._expect(arg, value, SCALAR, f"the angle of {name}"))
            case "transpose":
                return self._expect(arg, value, MATRIX, "the argument of transpose").T
            case "norm2":
                value = self._expect(arg, value, VECTOR, "the argument of norm2")
                return ca.dot(value, value)
            case "norm":
                # sqrt(max(|v|^2, 0)): the language's norm never sees a negative square
                value = self._expect(arg, value, VECTOR, "the argument of norm")
                return ca.sqrt(ca.fmax(ca.dot(value, value), 0))
            case "inner":
                other = self._eval(node.args[1], local)
                self._expect(arg, value, VECTOR, "the arguments of inner")
                return ca.dot(value, self._expect(node.args[1], other, VECTOR, "the arguments of inner"))
            case "dt":
                if ca.depends_on(value, self.env.qd):
                    raise self._error(node, "dt() of an expression with velocities in it")
                # The inputs are no functions of q, so the chain rule through q would drop du/dt.
                if ca.depends_on(value, self.env.u):
                    raise self._error(node, "dt() of an expression with inputs in it")
                return time_derivative(value, self.env.q, self.env.qd)
        raise AssertionError(name)  # every name of ARITY is a case above

    def _velocity(self, arg: ast.expr) -> ca.SX:
        if not (isinstance(arg, ast.Name) and arg.id in self.env.coordinates):
            raise self._error(arg, "dot() takes the name of a coordinate")
        return self.env.qd[self.env.coordinates[arg.id]]

    def _literal(self, node: ast.List, local: Local, row: bool) -> ca.SX:
        if len(node.elts) != 3:
            raise self._error(node, "vectors have 3 entries and matrices 3 rows")
        lists = [element for element in node.elts if isinstance(element, ast.List)]
        if lists:
            if row or len(lists) != len(node.elts):
                raise self._error(node, "a matrix is written [[a, b, c], [d, e, f], [g, h, i]]")
            return ca.vertcat(*(self._literal(element, local, row=True).T for element in lists))
        return ca.vertcat(*(self._scalar(element, local, "a vector entry") for element in node.elts))

    def _index(self, node: ast.Subscript, local: Local) -> ca.SX:
        index = node.slice
        if not (isinstance(index, ast.Constant) and self._segment(index).isdigit()):
            raise self._unsupported(node, "an index is a constant 0, 1 or 2")
        position = int(self._segment(index))  # index.value: the digits are a decimal literal
        value = self._eval(node.value, local)
        if value.shape == SCALAR:
            raise self._error(node, "a scalar cannot be indexed")
        if position > 2:
            raise self._error(node, "index out of range (0, 1 or 2)")
        # A[i] is row i, so that A[i][j] is the entry in row i and column j.
        return value[position] if value.shape == VECTOR else value[position, :].T

    def _integrate(self, node: ast.Call, local: Local) -> ca.SX:
        integrand, variable, lower_node, upper_node = node.args
        name = variable.id if isinstance(variable, ast.Name) else None
        if name is None or name in BUILTINS or name in self.env.names or name in local:
            raise self._error(variable, "the variable of integrate() must be a fresh name")
        lower = self._scalar(lower_node, local, "a bound of integrate()")
        upper = self._scalar(upper_node, local, "a bound of integrate()")
        s = ca.SX.sym(name)
        integral = integrate_polynomial(self._eval(integrand, {**local, name: s}), s, lower, upper)
        if integral is None:
            raise self._error(node, f"the integrand is not a polynomial in {name} of degree <= {MAX_INTEGRAND_DEGREE}")
        return integral


def rotation(axis: str, angle: ca.SX) -> ca.SX:
    """Right-handed elementary rotation matrix about the x, y or z axis."""
    c, s = ca.cos(angle), ca.sin(angle)
    matrices: dict[str, list[list[ca.SX | int]]] = {
        "Rx": [[1, 0, 0], [0, c, -s], [0, s, c]],
        "Ry": [[c, 0, s], [0, 1, 0], [-s, 0, c]],
        "Rz": [[c, -s, 0], [s, c, 0], [0, 0, 1]],
    }
    rows = matrices[axis]
    return ca.vertcat(*(ca.horzcat(*(ca.SX(entry) for entry in row)) for row in rows))


def time_derivative(value: ca.SX, q: ca.SX, qd: ca.SX) -> ca.SX:
    """d/dt by the chain rule through the coordinates, entry by entry."""
    return ca.reshape(ca.mtimes(ca.jacobian(ca.vec(value), q), qd), *value.shape)


def integrate_polynomial(f: ca.SX, s: ca.SX, lower: ca.SX, upper: ca.SX) -> ca.SX | None:
    """The integral of f over s from lower to upper, entry by entry, if f is a polynomial in s.

    The coefficients are the Taylor coefficients at s = 0, f^(k)(0) / k!, so the
    integral is exact. Differentiation stops at a structurally zero derivative
    or at the degree bound; the polynomial is then compared with f at a few
    points, since a non-polynomial f (sin(s), 1/s, ...) would otherwise be
    truncated silently. Returns None if f is not such a polynomial."""
    coefficients = []
    derivative = f
    for k in range(MAX_INTEGRAND_DEGREE + 1):
        coefficients.append(ca.substitute(derivative, s, ca.SX(0)) / math.factorial(k))
        derivative = ca.reshape(ca.jacobian(ca.vec(derivative), s), *f.shape)
        if derivative.is_zero():
            break
    powers = [ca.constpow(s, k) for k in range(len(coefficients))]
    polynomial = sum((c * p for c, p in zip(coefficients, powers)), ca.SX.zeros(*f.shape))
    # Rounding grows with the size of the terms, not of their (cancelling) sum.
    scale = sum((ca.fabs(c * p) for c, p in zip(coefficients, powers)), ca.fabs(f))
    others = [x for x in ca.symvar(ca.vertcat(ca.vec(f), ca.vec(polynomial))) if not ca.is_equal(x, s)]
    check = ca.Function("remainder", [s, ca.vertcat(ca.SX(0, 1), *others)], [f - polynomial, scale])
    generic = random.Random(0)
    values = [generic.uniform(0.5, 1.5) for _ in others]
    for point in (-3.1, 1.7, 2.3):
        remainder, size = check(point, values)
        if not all(abs(r) <= 1e-9 * (1 + m) for r, m in zip(remainder.elements(), size.elements())):
            return None
    return sum(
        (c * (ca.constpow(upper, k + 1) - ca.constpow(lower, k + 1)) / (k + 1) for k, c in enumerate(coefficients)),
        ca.SX.zeros(*f.shape),
    )


def parse_domain(text: object, coordinate: str, where: Where) -> Bounds:
    """The (lower, upper) bounds of a domain string; a missing bound is None."""
    expression = Expression(text, constant_env(), where)
    node = expression.tree

    def is_coordinate(n: ast.expr) -> bool:
        return isinstance(n, ast.Name) and n.id == coordinate

    # `<=`/`>=` only say whether the bound itself is valid; samples stay strictly inside.
    closed: dict[type[ast.cmpop], type[ast.cmpop]] = {ast.LtE: ast.Lt, ast.GtE: ast.Gt}
    ops = [closed.get(type(op), type(op)) for op in node.ops] if isinstance(node, ast.Compare) else []
    operands = [node.left, *node.comparators] if isinstance(node, ast.Compare) else []

    def bound(n: ast.expr) -> float:
        return expression.constant(n, what="a domain bound")

    lower: float | None
    upper: float | None
    if (
        isinstance(node, ast.Compare)
        and ops == [ast.Lt]
        and isinstance(node.left, ast.Call)
        and isinstance(node.left.func, ast.Name)
        and node.left.func.id == "abs"
        and len(node.left.args) == 1
        and not node.left.keywords
        and is_coordinate(node.left.args[0])
    ):
        b = bound(node.comparators[0])
        lower, upper = -b, b
    elif ops in ([ast.Lt], [ast.Gt]) and is_coordinate(operands[0]):
        value = bound(operands[1])
        lower, upper = (value, None) if ops == [ast.Gt] else (None, value)
    elif ops in ([ast.Lt], [ast.Gt]) and is_coordinate(operands[1]):
        value = bound(operands[0])
        lower, upper = (value, None) if ops == [ast.Lt] else (None, value)
    elif ops in ([ast.Lt, ast.Lt], [ast.Gt, ast.Gt]) and is_coordinate(operands[1]):
        first, last = bound(operands[0]), bound(operands[2])
        lower, upper = (first, last) if ops[0] is ast.Lt else (last, first)
    else:
        raise where.error(
            f"unsupported construct `{expression.text}` in {where.key}: "
            f"a domain is {DOMAIN_FORMS} with q = {coordinate}"
        )
    if lower is not None and upper is not None and not lower < upper:
        raise where.error(f"{where.key}: the domain `{expression.text}` is empty")
    return lower, upper


@dataclass
class Force:
    """One [forces.<name>] entry evaluated: its generalized force Q(q, qd, u) and its parts."""

    name: str
    kind: str  # "at", "angular_velocity" or "on"
    where: Where  # where its `force` or `torque` is defined
    Q: ca.SX  # N x 1
    applied: ca.SX  # the force (3-vector, or scalar for `on`) or the torque
    kind_where: Where  # where its `at`, `angular_velocity` or `on` is defined
    point: ca.SX | None = None  # `at`: the point, a function of q
    angular_velocity: ca.SX | None = None  # `angular_velocity`: linear in qd
    coordinate: int | None = None  # `on`: the index of the coordinate


@dataclass
class Model:
    """A model read from its file: the symbols, T and V, and what sampling needs."""

    model_id: str
    source_file: str
    coordinates: list[str]
    parameters: list[str]
    defaults: list[float]
    domains: list[Bounds]  # (lower, upper) per coordinate, None for a missing bound
    q: ca.SX
    qd: ca.SX
    p: ca.SX
    T: ca.SX
    V: ca.SX
    kinetic: Where  # where T is defined, for errors found while deriving
    # Inputs and applied forces; a model without them has m = 0, D = 0 and tau = 0.
    inputs: list[str] = field(default_factory=list)  # input names in input order
    u: ca.SX = field(default_factory=lambda: ca.SX(0, 1))
    input_wheres: list[Where] = field(default_factory=list)  # where each input is declared
    D: ca.SX = field(default_factory=lambda: ca.SX(0))
    dissipation: Where | None = None  # where D is defined, None without [dissipation]
    forces: list[Force] = field(default_factory=list)  # in file order
    # sum of the forces' Q - dD/dqd + the shorthand inputs; set by build_forces
    tau: ca.SX = field(default_factory=lambda: ca.SX(0, 1))
    # the points a view draws ([visual.points], or the default scene) and their positions,
    # one column per point
    visual_points: list[str] = field(default_factory=list)
    visual: ca.SX = field(default_factory=lambda: ca.SX(3, 0))


def show(path: Path) -> str:
    """A path as messages and fixtures name it: relative to the repository if inside it."""
    try:
        return path.resolve().relative_to(ROOT).as_posix()
    except ValueError:
        return str(path)


def column(symbols: Iterable[ca.SX]) -> ca.SX:
    """The symbols as a column vector, 0x1 if there are none."""
    return ca.vertcat(ca.SX(0, 1), *symbols)


@dataclass
class ModelFile:
    """A model file read and checked up to its expressions, for any backend to evaluate.

    The [derived] and [let] names are checked (`definer`) while the backend
    evaluates them in file order, so that errors come in the order of the file."""

    model_id: str  # the file name without `.toml`
    display: str
    data: dict[str, Json]
    lines: KeyLines
    coordinates: dict[str, dict[str, Json]]  # name -> entry, in file order
    parameters: dict[str, dict[str, Json]]  # name -> entry, in file order
    defaults: list[float]
    domains: list[Bounds]  # (lower, upper) per coordinate, None for a missing bound
    defined: dict[str, str]  # name -> table, of the coordinates, parameters and inputs
    inputs: dict[str, dict[str, Json]] = field(default_factory=dict)  # name -> entry of [inputs], in file order
    input_names: list[str] = field(default_factory=list)  # [inputs] or the shorthand's actuated coordinates
    actuated: list[int] = field(default_factory=list)  # indices of `actuated = true` coordinates (shorthand)
    forces: dict[str, dict[str, Json]] = field(default_factory=dict)  # name -> entry of [forces], in file order

    def where(self, *key: str) -> Where:
        return Where(self.display, self.lines.line(*key), ".".join(key))

    def definer(self) -> Callable[[str, str], Where]:
        """A function that checks a new [derived] or [let] name and returns its location."""
        defined = dict(self.defined)

        def define(table: str, name: str) -> Where:
            return _define(defined, self.where, table, name)

        return define


def _define(defined: dict[str, str], where: Callable[..., Where], table: str, name: str) -> Where:
    """Checks a new name and records it in `defined`; returns the entry's location."""
    at = where(table, name)
    if not IDENTIFIER.match(name):
        raise at.error(f"`{name}` is not an identifier")
    if name in BUILTINS:
        raise at.error(f"`{name}` is a built-in name")
    if name in defined:
        raise at.error(f"`{name}` is already defined in [{defined[name]}]")
    defined[name] = table
    return at


def load_model(path: Path) -> Model:
    """Reads and checks a model file and builds its T and V."""
    return build_model(read_model(path))


def read_model(path: Path) -> ModelFile:
    """Reads a model file and checks everything but the [derived], [let] and [energy] expressions."""
    display = show(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise ModelError(f"{display}: cannot read the file: {e}") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        message = str(e)
        line: int | str
        if position := re.search(r" \(at line (\d+), column (\d+)\)", message):
            line, message = position[1], f"{message[: position.start()]} (column {position[2]})"
        else:
            line = len(text.splitlines()) or 1
        raise ModelError(f"{display}:{line}: TOML syntax error: {message}") from None

    lines = KeyLines(text)

    def where(*key: str) -> Where:
        return Where(display, lines.line(*key), ".".join(key))

    for table, content in data.items():
        if table not in TABLES:
            raise where(table).error(f"unsupported construct [{table}]: not a table of the model language")
        if not isinstance(content, dict):
            raise where(table).error(f"`{table}` must be a table")
    for table in ("model", "coordinates", "energy"):
        if table not in data:
            raise ModelError(f"{display}:1: missing table [{table}]")
    for table in ("model", "energy"):
        for key in data[table]:
            if key not in KEYS[table]:
                raise where(table, key).error(f"unsupported construct: key {table}.{key}")
    for key in ("T", "V"):
        if key not in data["energy"]:
            raise where("energy").error(f"missing key energy.{key}")

    defined: dict[str, str] = {}

    def define(table: str, name: str) -> Where:
        return _define(defined, where, table, name)

    def entries(table: str) -> dict[str, dict[str, Json]]:
        """The name -> entry table of [coordinates] or [parameters], checked."""
        for name, entry in data.get(table, {}).items():
            at = define(table, name)
            if not isinstance(entry, dict):
                raise at.error(f"{table}.{name} must be a table")
            for key in entry:
                if key not in KEYS[table]:
                    raise where(table, name, key).error(f"unsupported construct: key {table}.{name}.{key}")
        result: dict[str, dict[str, Json]] = data.get(table, {})
        return result

    coordinates = entries("coordinates")
    if not coordinates:
        raise where("coordinates").error("a model needs at least one coordinate")
    domains: list[Bounds] = []
    for name, entry in coordinates.items():
        if not isinstance(entry.get("actuated", False), bool):
            raise where("coordinates", name, "actuated").error(f"coordinates.{name}.actuated must be true or false")
        if entry.get("actuated", False) and "inputs" in data:
            raise where("coordinates", name, "actuated").error(
                f"ambiguous actuation: coordinates.{name}.actuated = true and an [inputs] table "
                "(a model declares its inputs with one or the other)"
            )
        domain = entry.get("domain")
        at = where("coordinates", name, "domain")
        domains.append(parse_domain(domain, name, at) if domain is not None else (None, None))

    parameters = entries("parameters")
    defaults: list[float] = []
    for name, entry in parameters.items():
        value = entry.get("value")
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise where("parameters", name, "value").error(f"parameters.{name}.value must be a number")
        defaults.append(float(value))

    inputs = entries("inputs")
    for name, entry in inputs.items():
        for key in ("unit", "doc"):
            if key not in entry:
                raise where("inputs", name).error(f"missing key inputs.{name}.{key}")
            if not isinstance(entry[key], str):
                raise where("inputs", name, key).error(f"inputs.{name}.{key} must be a string")
        for key in ("min", "max"):
            value = entry.get(key, 0.0)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise where("inputs", name, key).error(f"inputs.{name}.{key} must be a number")
        if "min" in entry and "max" in entry and not entry["min"] < entry["max"]:
            raise where("inputs", name, "min").error(f"inputs.{name}: min must be less than max")
    actuated = [i for i, entry in enumerate(coordinates.values()) if entry.get("actuated", False)]
    input_names = list(inputs) if inputs else [list(coordinates)[i] for i in actuated]

    dissipation = data.get("dissipation")
    if dissipation is not None:
        for key in dissipation:
            if key not in KEYS["dissipation"]:
                raise where("dissipation", key).error(f"unsupported construct: key dissipation.{key}")
        if "D" not in dissipation:
            raise where("dissipation").error("missing key dissipation.D")

    forces = data.get("forces", {})
    for name, entry in forces.items():
        at = where("forces", name)
        if not isinstance(entry, dict):
            raise at.error(f"forces.{name} must be a table")
        for key in entry:
            if key not in KEYS["forces"]:
                raise where("forces", name, key).error(f"unsupported construct: key forces.{name}.{key}")
        kinds = [kind for kind in FORCE_KINDS if kind in entry]
        if len(kinds) != 1:
            given = f" (it has {' and '.join(f'`{k}`' for k in kinds)})" if kinds else ""
            raise at.error(f"forces.{name} needs exactly one of `at`, `angular_velocity` or `on`{given}")
        kind = kinds[0]
        applied = FORCE_KINDS[kind]
        if applied not in entry:
            raise at.error(f"missing key forces.{name}.{applied} (a force with `{kind}` applies a `{applied}`)")
        for other in ("force", "torque"):
            if other != applied and other in entry:
                raise where("forces", name, other).error(
                    f"forces.{name}.{other}: a force with `{kind}` applies a `{applied}`, not a `{other}`"
                )
        if not isinstance(entry.get("doc", ""), str):
            raise where("forces", name, "doc").error(f"forces.{name}.doc must be a string")
        if kind == "on" and not (isinstance(entry["on"], str) and entry["on"] in coordinates):
            raise where("forces", name, "on").error(
                f"forces.{name}.on must name a coordinate ({', '.join(coordinates)}), not {json.dumps(entry['on'])}"
            )
    return ModelFile(
        path.stem,
        display,
        data,
        lines,
        coordinates,
        parameters,
        defaults,
        domains,
        defined,
        inputs=inputs,
        input_names=input_names,
        actuated=actuated,
        forces=forces,
    )


def build_model(file: ModelFile) -> Model:
    """Evaluates the expressions of a read model file to CasADi SX: T and V, D, the forces and tau."""
    data, where, define = file.data, file.where, file.definer()
    coordinates, parameters = file.coordinates, file.parameters
    q = column(ca.SX.sym(name) for name in coordinates)
    qd = column(ca.SX.sym(f"{name}_dot") for name in coordinates)
    p = column(ca.SX.sym(name) for name in parameters)

    # Inputs are no names of T, V, D, [derived] or [let]; saying why beats "unknown name".
    refused = {
        name: f"`{name}` is an input, and inputs may appear only in the `force` or `torque` of a [forces] entry"
        for name in file.inputs
    }
    names = {"pi": ca.SX(math.pi), **{name: p[i] for i, name in enumerate(parameters)}}
    derived_env = Env(
        names,
        {},
        ca.SX(0, 1),
        ca.SX(0, 1),
        "derived parameters use numbers, pi, parameters and earlier derived parameters",
        refused,
    )
    for name, text in data.get("derived", {}).items():
        at = define("derived", name)
        names[name] = Expression(text, derived_env, at).value(SCALAR)

    names.update({name: q[i] for i, name in enumerate(coordinates)})
    env = Env(
        names,
        {name: i for i, name in enumerate(coordinates)},
        q,
        qd,
        "not a coordinate, parameter, derived parameter, earlier let or pi",
        refused,
    )
    for name, text in data.get("let", {}).items():
        at = define("let", name)
        names[name] = Expression(text, env, at).value()

    T = Expression(data["energy"]["T"], env, where("energy", "T")).value(SCALAR)
    V = Expression(data["energy"]["V"], env, where("energy", "V")).value(SCALAR)
    if ca.depends_on(V, qd):
        raise where("energy", "V").error("V must not depend on the velocities")
    model = Model(
        file.model_id,
        file.display,
        list(coordinates),
        list(parameters),
        file.defaults,
        file.domains,
        q,
        qd,
        p,
        T,
        V,
        where("energy", "T"),
    )
    build_forces(file, model, env)
    columns = []
    given = isinstance(data.get("visual"), dict)
    for name, text, at in visual_points(file):
        if not given:
            # the default scene draws the positions the energies use that are 3-vectors of q
            value = names.get(name) if name != "origin" else ca.SX(3, 1)
            if value is None or value.shape != VECTOR or ca.depends_on(value, qd):
                continue
            if name != "origin" and name not in used_lets(data):
                continue
        else:
            value = Expression(text, env, at).value(VECTOR)
            if ca.depends_on(value, qd):
                raise at.error(f"visual point `{name}` depends on the velocities")
        model.visual_points.append(name)
        columns.append(value)
    model.visual = ca.horzcat(*columns) if columns else ca.SX(3, 0)
    return model


def used_lets(data: dict[str, Json]) -> set[str]:
    """The [let] names T, V, D and the forces use, directly or through other lets."""
    lets: dict[str, Json] = data.get("let", {})
    energy: dict[str, Json] = data["energy"]
    roots = [energy["T"], energy["V"]]
    dissipation = data.get("dissipation")
    if isinstance(dissipation, dict):
        roots.append(dissipation.get("D", ""))
    forces = data.get("forces", {})
    if isinstance(forces, dict):
        roots += [v for entry in forces.values() if isinstance(entry, dict) for k, v in entry.items() if k != "doc"]
    words = {w for text in roots for w in re.findall(r"[A-Za-z_]\w*", str(text))}
    used = set()
    for name in reversed(list(lets)):
        if name in words:
            used.add(name)
            words |= set(re.findall(r"[A-Za-z_]\w*", str(lets[name])))
    return used


def visual_points(file: ModelFile) -> list[tuple[str, str, Where]]:
    """The points a view draws: [visual.points], or without [visual] the origin and every
    [let] position whose time derivative `dt(name)` a [let] or T takes, in file order."""
    data, where = file.data, file.where
    visual = data.get("visual")
    if isinstance(visual, dict):
        points = visual.get("points", {})
        if not isinstance(points, dict) or not points:
            raise where("visual").error("[visual] needs a table [visual.points] with at least one point")
        return [(name, str(text), where("visual", "points", name)) for name, text in points.items()]
    lets = data.get("let", {})
    texts = [*lets.values(), data["energy"]["T"]]
    moving = {name for text in texts for name in re.findall(r"\bdt\(\s*([A-Za-z_]\w*)\s*\)", str(text))}
    return [("origin", "[0, 0, 0]", where("energy", "T"))] + [
        (name, name, where("let", name)) for name in lets if name in moving
    ]


def build_forces(file: ModelFile, model: Model, env: Env) -> None:
    """Evaluates [dissipation] and [forces] into `model`: its inputs u, D, the forces and tau.

    Structural checks are made here; the ones that need numbers (D semidefinite, no
    velocity-free terms, B of full rank) at the samples, by check_applied."""
    data, where = file.data, file.where
    q, qd, n = model.q, model.qd, model.q.numel()
    if file.inputs:
        u = column(ca.SX.sym(name) for name in file.input_names)
        model.input_wheres = [where("inputs", name) for name in file.input_names]
    else:
        u = column(ca.SX.sym(f"u_{name}") for name in file.input_names)
        model.input_wheres = [where("coordinates", name, "actuated") for name in file.input_names]
    model.inputs, model.u = list(file.input_names), u

    if "dissipation" in data:
        model.dissipation = where("dissipation", "D")
        model.D = Expression(data["dissipation"]["D"], env, model.dissipation).value(SCALAR)
        if ca.depends_on(ca.hessian(model.D, qd)[0], qd):
            raise model.dissipation.error(
                "D is not a quadratic form in the velocities (its Hessian in them depends on them)"
            )

    force_env = Env(
        {**env.names, **{name: u[i] for i, name in enumerate(file.inputs)}},
        env.coordinates,
        q,
        qd,
        "not a coordinate, parameter, derived parameter, let, input or pi",
        u=u,
    )
    for name, entry in file.forces.items():
        kind = next(kind for kind in FORCE_KINDS if kind in entry)
        applied_key = FORCE_KINDS[kind]
        at_kind, at_applied = where("forces", name, kind), where("forces", name, applied_key)
        # Q and applied are set below, by kind.
        force = Force(name, kind, at_applied, ca.SX(0, 1), ca.SX(0, 1), kind_where=at_kind)
        if kind == "on":
            force.coordinate = model.coordinates.index(entry["on"])
            force.applied = Expression(entry["force"], force_env, at_applied).value(SCALAR)
            force.Q = ca.SX.zeros(n, 1)
            force.Q[force.coordinate] = force.applied
        elif kind == "at":
            force.point = Expression(entry["at"], env, at_kind).value(VECTOR)
            if ca.depends_on(force.point, qd):
                raise at_kind.error(f"forces.{name}.at is a point and must not depend on the velocities")
            force.applied = Expression(entry["force"], force_env, at_applied).value(VECTOR)
            # virtual work: F . dp = sum_i F . dp/dq_i dq_i
            force.Q = ca.mtimes(ca.jacobian(force.point, q).T, force.applied)
        else:
            force.angular_velocity = Expression(entry["angular_velocity"], env, at_kind).value(VECTOR)
            gain = ca.jacobian(force.angular_velocity, qd)
            if ca.depends_on(gain, qd):
                raise at_kind.error(
                    f"forces.{name}.angular_velocity is not linear in the velocities "
                    "(its Jacobian in them depends on them)"
                )
            force.applied = Expression(entry["torque"], force_env, at_applied).value(VECTOR)
            force.Q = ca.mtimes(gain.T, force.applied)
        force.Q = ca.densify(force.Q)
        # Only the forces bring inputs into tau, so each one's part of B must be B(q) already.
        part = ca.jacobian(force.Q, u)
        if ca.depends_on(part, u):
            raise at_applied.error(
                f"tau is not affine in the inputs: the {applied_key} of force `{name}` is not linear in them"
            )
        if ca.depends_on(part, qd):
            raise at_applied.error(
                f"tau is not affine in the inputs with B = B(q): in force `{name}`, an input multiplies a velocity"
            )
        model.forces.append(force)

    tau = ca.SX.zeros(n, 1) - ca.densify(ca.gradient(model.D, qd))
    for force in model.forces:
        tau = tau + force.Q
    for number, i in enumerate(file.actuated):
        tau[i] = tau[i] + u[number]
    model.tau = ca.densify(tau)
    for number, name in enumerate(model.inputs):
        if not ca.depends_on(model.tau, u[number]):
            raise model.input_wheres[number].error(f"input `{name}` is used by no force (its column of B is zero)")


def derive(model: Model) -> ca.Function:
    """A CasADi function (q, qd, params) -> (M, C, G, Mdot, T, V)."""
    M, C, G, dM = mass_coriolis_gravity(model)
    n = model.q.numel()
    Mdot = sum((dM[k] * model.qd[k] for k in range(n)), ca.SX.zeros(n, n))
    return ca.Function("terms", [model.q, model.qd, model.p], [M, C, G, Mdot, model.T, model.V])


def inverse_dynamics(model: Model) -> ca.Function:
    """A CasADi function (q, qd, qdd, params) -> (ID, dID/dq, dID/dqd) with ID = M qdd + C qd + G."""
    M, C, G, _ = mass_coriolis_gravity(model)
    qdd = column(ca.SX.sym(f"{name}_ddot") for name in model.coordinates)
    ID = ca.densify(ca.mtimes(M, qdd) + ca.mtimes(C, model.qd) + G)
    dID_dq = ca.densify(ca.jacobian(ID, model.q))
    dID_dqd = ca.densify(ca.jacobian(ID, model.qd))
    return ca.Function("inverse_dynamics", [model.q, model.qd, qdd, model.p], [ID, dID_dq, dID_dqd])


def applied_forces(model: Model) -> ca.Function:
    """A CasADi function (q, qd, u, params) -> (B, tau, dtau/dq, dtau/dqd, D, R), all dense,
    with tau = sum of the forces' Q - dD/dqd (+ the shorthand's e_i u_i), B = dtau/du and
    R = d^2 D / d qd^2."""
    q, qd, u, tau = model.q, model.qd, model.u, model.tau
    outputs = [ca.jacobian(tau, u), tau, ca.jacobian(tau, q), ca.jacobian(tau, qd), model.D, ca.hessian(model.D, qd)[0]]
    return ca.Function("applied_forces", [q, qd, u, model.p], [ca.densify(x) for x in outputs])


def rest_terms(model: Model) -> ca.Function:
    """A CasADi function (q, params) -> (D and dD/dqd at qd = 0, then w at qd = 0 for each
    `angular_velocity` force w in file order, then each one's dw/dqd), for check_applied."""
    q, qd, n = model.q, model.qd, model.q.numel()
    zero = ca.SX.zeros(n, 1)
    angular = [
        force.angular_velocity
        for force in model.forces
        if force.kind == "angular_velocity" and force.angular_velocity is not None
    ]
    at_rest = [model.D, ca.gradient(model.D, qd), *angular]
    rest = [ca.densify(ca.substitute(x, qd, zero)) for x in at_rest]
    gains = [ca.densify(ca.jacobian(omega, qd)) for omega in angular]
    return ca.Function("rest_terms", [q, model.p], [*rest, *gains])


def mass_coriolis_gravity(model: Model) -> tuple[ca.SX, ca.SX, ca.SX, list[ca.SX]]:
    """M, C (Christoffel symbols) and G as dense SX, and dM[k] = dM/dq_k."""
    q, qd, n = model.q, model.qd, model.q.numel()
    M = ca.densify(ca.hessian(model.T, qd)[0])
    if ca.depends_on(M, qd):
        raise model.kinetic.error("T is not quadratic in the velocities (its Hessian in them depends on them)")
    dM = [ca.reshape(ca.jacobian(ca.vec(M), q[k]), n, n) for k in range(n)]  # dM[k] = dM/dq_k
    C = ca.SX.zeros(n, n)
    for i, j in itertools.product(range(n), repeat=2):
        C[i, j] = sum(0.5 * (dM[k][i, j] + dM[j][i, k] - dM[i][j, k]) * qd[k] for k in range(n))
    G = ca.densify(ca.gradient(model.V, q))
    return M, C, G, dM


def sample_coordinate(rng: random.Random, lower: float | None, upper: float | None) -> float:
    if lower is not None and upper is not None:
        margin = 0.05 * (upper - lower)
        return rng.uniform(lower + margin, upper - margin)
    if lower is not None:
        return rng.uniform(lower + 0.1, lower + 3)
    if upper is not None:
        return rng.uniform(upper - 3, upper - 0.1)
    return rng.uniform(-2, 2)


def sample_inputs(model: Model) -> Iterator[tuple[list[float], list[float], list[float]]]:
    """The (params, q, qd) samples, in the order the module docstring describes."""
    rng = random.Random(zlib.crc32(model.model_id.encode("utf-8")))
    parameter_sets = [list(model.defaults)]
    for _ in range(RANDOM_PARAMETER_SETS):
        parameter_sets.append(
            [value * rng.uniform(0.5, 2.0) if value != 0 else rng.uniform(0.1, 1.0) for value in model.defaults]
        )
    for params in parameter_sets:
        for _ in range(STATES_PER_PARAMETER_SET):
            q = [sample_coordinate(rng, lower, upper) for lower, upper in model.domains]
            qd = [rng.uniform(-2, 2) for _ in model.domains]
            yield params, q, qd


def sample_accelerations(model: Model, number: int) -> list[float]:
    """The qdd of sample `number`, from its own stream as the module docstring describes."""
    rng = random.Random(zlib.crc32(f"{model.model_id} qdd {number}".encode()))
    return [rng.uniform(-2, 2) for _ in model.domains]


def sample_controls(model: Model, number: int) -> list[float]:
    """The inputs u of sample `number`, from their own stream as the module docstring describes."""
    rng = random.Random(zlib.crc32(f"{model.model_id} u {number}".encode()))
    return [rng.uniform(-2, 2) for _ in model.inputs]


def check_applied(model: Model, number: int, sample: dict[str, Json], at_rest: list[ca.DM]) -> None:
    """The checks of D, the angular velocities and B that need numbers, at one sample.

    `at_rest` is rest_terms' value at the sample's q and parameters."""
    state = f"sample {number} (q = {sample['q']}, params = {list(sample['params'].values())})"
    R = np.array(sample["R"], dtype=float).reshape(len(sample["q"]), len(sample["q"]))
    D0, dD0, *angular = at_rest
    scale = 1.0 + float(np.max(np.abs(R), initial=0.0))
    if model.dissipation is not None:
        # With R independent of qd, D = qd' R qd / 2 exactly when D and dD/dqd vanish at qd = 0.
        if abs(float(D0)) > SAMPLE_TOLERANCE * scale:
            raise model.dissipation.error(
                f"D is not a quadratic form in the velocities: it has a term "
                f"without velocities (D = {float(D0)} at qd = 0 at {state})"
            )
        if any(abs(x) > SAMPLE_TOLERANCE * scale for x in dD0.elements()):
            raise model.dissipation.error(
                f"D is not a quadratic form in the velocities: it has a term "
                f"linear in them (dD/dqd = {dD0.elements()} at qd = 0 at {state})"
            )
        lowest = float(np.linalg.eigvalsh((R + R.T) / 2)[0])
        if lowest < -SAMPLE_TOLERANCE * scale:
            raise model.dissipation.error(
                f"D is not positive semidefinite: R = d^2 D / d qd^2 has the eigenvalue {lowest} at {state}"
            )
    forces = [force for force in model.forces if force.kind == "angular_velocity"]
    for force, omega, gain in zip(forces, angular[: len(forces)], angular[len(forces) :]):
        size = 1.0 + max(abs(x) for x in gain.elements())
        if any(abs(x) > SAMPLE_TOLERANCE * size for x in omega.elements()):
            raise force.kind_where.error(
                f"forces.{force.name}.angular_velocity is not linear in the velocities: it has a term "
                f"without velocities ({omega.elements()} at qd = 0 at {state})"
            )
    m = len(model.inputs)
    if m:
        B = np.array(sample["B"], dtype=float)
        norms = np.linalg.norm(B, axis=0)
        for j in range(m):
            if norms[j] == 0:
                raise model.input_wheres[j].error(
                    f"the columns of B are linearly dependent: input `{model.inputs[j]}` acts on nothing at {state}"
                )
        # Columns scaled to length 1, so that inputs of different units weigh the same.
        unit = B / norms
        for j in range(1, m):
            singular = np.linalg.svd(unit[:, : j + 1], compute_uv=False)
            if singular[-1] <= SAMPLE_TOLERANCE * singular[0]:
                weights = np.linalg.lstsq(unit[:, :j], unit[:, j], rcond=None)[0]
                others = [model.inputs[i] for i in range(j) if abs(weights[i]) > 1e-6]
                raise model.input_wheres[j].error(
                    f"the columns of B are linearly dependent: input `{model.inputs[j]}` acts as a "
                    f"combination of {', '.join(f'`{name}`' for name in others)} at {state}"
                )


def rows(matrix: ca.DM) -> list[list[float]]:
    return [[float(matrix[i, j]) for j in range(matrix.size2())] for i in range(matrix.size1())]


def build_fixture(model: Model) -> dict[str, Json]:
    terms, dynamics = derive(model), inverse_dynamics(model)
    applied, rest = applied_forces(model), rest_terms(model)
    view = ca.Function("visual_positions", [model.q, model.p], [model.visual])
    samples = []
    for number, (params, q, qd) in enumerate(sample_inputs(model)):
        M, C, G, Mdot, T, V = terms.call([q, qd, params])
        qdd = sample_accelerations(model, number)
        ID, dID_dq, dID_dqd = dynamics.call([q, qd, qdd, params])
        sample: dict[str, Json] = {
            "params": dict(zip(model.parameters, params)),
            "q": q,
            "qd": qd,
            "M": rows(M),
            "C": rows(C),
            "G": [float(g) for g in G.elements()],
            "Mdot": rows(Mdot),
            "T": float(T),
            "V": float(V),
            "qdd": qdd,
            "ID": [float(x) for x in ID.elements()],
            "dID_dq": rows(dID_dq),
            "dID_dqd": rows(dID_dqd),
        }
        values = [
            sample["T"],
            sample["V"],
            *sample["G"],
            *sample["ID"],
            *itertools.chain(*sample["M"], *sample["C"], *sample["Mdot"], *sample["dID_dq"], *sample["dID_dqd"]),
        ]
        if not all(math.isfinite(v) for v in values):
            raise model.kinetic.error(f"the terms are not finite at sample {number} (q = {q}, params = {params})")
        # With M the Hessian, T = qd' M qd / 2 holds only without velocity-free or linear terms.
        quadratic = 0.5 * sum(qd[i] * sample["M"][i][j] * qd[j] for i in range(len(q)) for j in range(len(q)))
        if abs(sample["T"] - quadratic) > 1e-9 * (1 + abs(sample["T"])):
            raise model.kinetic.error(f"T is not quadratic in the velocities (T != qd' M qd / 2 at sample {number})")
        u = sample_controls(model, number)
        B, tau, dtau_dq, dtau_dqd, D, R = applied.call([q, qd, u, params])
        sample.update(
            {
                "u": u,
                "B": rows(B),
                "tau": [float(x) for x in tau.elements()],
                "dtau_dq": rows(dtau_dq),
                "dtau_dqd": rows(dtau_dqd),
                "D": float(D),
                "R": rows(R),
            }
        )
        values = [
            sample["D"],
            *sample["tau"],
            *itertools.chain(*sample["B"], *sample["dtau_dq"], *sample["dtau_dqd"], *sample["R"]),
        ]
        if not all(math.isfinite(v) for v in values):
            where = model.dissipation or (model.forces[0].where if model.forces else model.kinetic)
            raise where.error(f"the applied forces are not finite at sample {number} (q = {q}, params = {params})")
        check_applied(model, number, sample, rest.call([q, params]))
        (points,) = view.call([q, params])
        sample["visual"] = rows(points.T)
        if not all(math.isfinite(v) for v in itertools.chain(*sample["visual"])):
            raise model.kinetic.error(f"the visual points are not finite at sample {number} (q = {q})")
        samples.append(sample)
    return {
        "model": model.model_id,
        "source_file": model.source_file,
        "casadi_version": CASADI_VERSION,
        "coordinates": model.coordinates,
        "parameters": model.parameters,
        "inputs": model.inputs,
        "visual_points": model.visual_points,
        "samples": samples,
    }


def render(fixture: dict[str, Json]) -> str:
    return json.dumps(fixture, indent=1, allow_nan=False) + "\n"


def same_fixture(a: Json, b: Json, tolerance: float = CHECK_TOLERANCE) -> bool:
    """Equal JSON values, numbers up to `tolerance` (relative above 1)."""
    if isinstance(a, dict) and isinstance(b, dict):
        return list(a) == list(b) and all(same_fixture(a[k], b[k], tolerance) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same_fixture(x, y, tolerance) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, float):
        return abs(a - b) <= tolerance * max(1.0, abs(a), abs(b))
    return type(a) is type(b) and a == b


def check(rendered: dict[str, str], out_dir: Path, every_model: bool) -> int:
    """Compares the rendered fixtures with out_dir; returns the exit status."""
    return check_fixtures(rendered, out_dir, every_model, "models", "crosscheck.py", "fixture(s)")


def check_fixtures(
    rendered: dict[str, str],
    out_dir: Path,
    every_source: bool,
    source_dir: str,
    script: str,
    noun: str,
    tolerance: float = CHECK_TOLERANCE,
) -> int:
    """Compares rendered fixtures (stem -> text) with the files in out_dir, floats to
    `tolerance`; with every_source, a file without a `source_dir/<stem>.toml` is orphaned.
    Prints what is missing, stale or orphaned and returns the exit status."""
    problems = []
    for stem, text in rendered.items():
        path = out_dir / f"{stem}.json"
        if not path.is_file():
            problems.append(f"missing: {show(path)}")
            continue
        on_disk = path.read_text(encoding="utf-8")
        try:
            fresh = on_disk == text or same_fixture(json.loads(on_disk), json.loads(text), tolerance)
        except json.JSONDecodeError:
            fresh = False
        if not fresh:
            problems.append(f"stale: {show(path)}")
    if every_source:
        for path in sorted(out_dir.glob("*.json")):
            if path.stem not in rendered:
                problems.append(f"orphaned: {show(path)} (there is no {source_dir}/{path.stem}.toml)")
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        print(f"regenerate with: python3 build-tools/casadi/{script}", file=sys.stderr)
        return 1
    print(f"{len(rendered)} {noun} up to date")
    return 0


def write(rendered: dict[str, str], out_dir: Path) -> None:
    out_dir.mkdir(parents=True, exist_ok=True)
    for model_id, text in rendered.items():
        path = out_dir / f"{model_id}.json"
        # Unchanged files are left alone so that their timestamps stay too.
        if path.is_file() and path.read_text(encoding="utf-8") == text:
            print(f"unchanged {show(path)}")
            continue
        with open(path, "w", encoding="utf-8", newline="\n") as file:
            file.write(text)
        print(f"wrote {show(path)}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description="Derive the models' M, C, G, inverse dynamics and applied forces with CasADi into JSON fixtures."
    )
    parser.add_argument("models", nargs="*", type=Path, help="model files (default: every models/*.toml)")
    parser.add_argument("--check", action="store_true", help="compare with the fixtures instead of writing")
    parser.add_argument("--out", type=Path, default=FIXTURES_DIR, help="fixture directory")
    parser.add_argument(
        "--no-compare",
        action="store_true",
        help="with model files: do not compare them with the generated code (crane eval)",
    )
    parser.add_argument(
        "--crane",
        type=Path,
        metavar="PATH",
        help="the crane program to compare with (default: target/release/crane, else cargo run --bin crane)",
    )
    args = parser.parse_args(argv)
    if args.crane is not None and not args.crane.is_file():
        parser.error(f"--crane {args.crane}: no such file")

    paths = args.models or sorted(MODELS_DIR.glob("*.toml"))
    if not paths:
        print(f"{show(MODELS_DIR)}: no model files", file=sys.stderr)
        return 2
    rendered: dict[str, str] = {}
    fixtures: dict[str, dict[str, Json]] = {}
    errors: list[str] = []
    for path in paths:
        try:
            if path.stem in rendered:
                raise ModelError(f"{show(path)}: a second model with the id {path.stem}")
            fixtures[path.stem] = build_fixture(load_model(path))
            rendered[path.stem] = render(fixtures[path.stem])
        except ModelError as e:
            errors.append(str(e))
    if errors:
        print("\n".join(errors), file=sys.stderr)
        return 2
    if args.check:
        return check(rendered, args.out, every_model=not args.models)
    write(rendered, args.out)
    if not args.models or args.no_compare:
        return 0
    # The second opinion on the models given: do the two derivations agree?
    sys.stdout.flush()
    crane = rust.Crane(ROOT, binary=args.crane.resolve() if args.crane else None)
    status = 0
    for path in args.models:
        status = max(status, rust.second_opinion(path, show(path), fixtures[path.stem], crane))
    return status


if __name__ == "__main__":
    sys.exit(main())
