#!/usr/bin/env python3
"""CasADi and SymPy side of the benchmark of the crane models' Euler-Lagrange terms.

For every model file, M(q) = d^2 T / d qd^2, the Christoffel-symbol C(q, qd)
and G(q) = dV/dq are derived twice from the same model file:

- with CasADi SX, through crosscheck.py's parser and derivation (the same M, C,
  G as the fixtures), generated as C code of one function
  `mcg_<id>(q[N], qd[N], p[K]) -> (M[NxN], C[NxN], G[N])`, all dense, where p
  are the base parameters in file order (derived parameters are computed inside);
- with SymPy, from T and V built by a SymPy evaluator of the model language
  (numbers as exact rationals), by direct differentiation, once as is and once
  with sympy.simplify applied to every entry of M, C and G.

Output, into --out DIR:

    <id>.c        the CasADi-generated C code, standalone (gcc -O3 -shared -fPIC)
    python.json   the measurements (format below)

Usage (paths of model files relative to the working directory; without any,
every models/*.toml of the repository):

    bench.py --out DIR [--sympy-simplify-timeout SECONDS] [--sympy-seed N] [--selftest] [MODEL.toml ...]

--selftest also compiles every <id>.c with `gcc -O3 -shared -fPIC`, calls it
through ctypes and compares it with CasADi's own evaluation at a few states.
The SymPy terms are always compared with CasADi's numerically (max_rel_diff_*).

The C function follows CasADi's calling convention (casadi_real = double,
casadi_int = long long int, no header file; `<id>_` prefixes the internal names):

    int mcg_<id>(const double** arg, double** res, long long int* iw, double* w, int mem);
    int mcg_<id>_work(long long int* sz_arg, long long int* sz_res,
                      long long int* sz_iw, long long int* sz_w);

arg[0] = q (N doubles), arg[1] = qd (N), arg[2] = p (K); res[0] = M, res[1] = C
(N*N doubles each, column-major: entry (i, j) at i + j*N), res[2] = G (N). arg
and res are arrays of at least sz_arg and sz_res pointers, iw holds sz_iw
integers and w sz_w doubles, as mcg_<id>_work reports; mem = 0. A null res[i]
skips that output, a null arg[i] reads as zeros. It returns 0. The file also
has mcg_<id>_n_in, _n_out, _name_in, _name_out, _sparsity_in, _sparsity_out,
_work_bytes, _checkout, _release, _incref and _decref.

python.json:

    {"casadi_version", "sympy_version", "simplify_timeout_seconds",
     "casadi_excluded_opcodes": opcodes not counted in nontrivial_ops,
     "sympy_symbol_assumptions": "real", "sympy_random_seed": N (see DEFAULT_SYMPY_SEED),
     "models": {id (sorted): {
        "n": N, "k": K, "source_file",
        "casadi": {
          "derive_seconds": median of 3: evaluating the model's expression strings to SX T, V
              (the strings' ast.parse included, a few microseconds) and deriving M, C, G,
          "derive_includes_parse": false (reading the file, TOML and checks are not timed),
          "function_seconds": median of 3: building the mcg Function from M, C, G,
          "instructions": Function.n_instructions(),
          "nontrivial_ops": instructions whose opcode is not excluded (see above),
          "op_counts": {opcode name without OP_: count} of those,
          "instructions_cse", "nontrivial_ops_cse": the same for the Function built with
              the option cse=True (for comparison only; the C file is of the plain Function),
          "c_file": "<id>.c",
          "sz_arg", "sz_res", "sz_iw", "sz_w": the work sizes the generated C reports
              (mcg_<id>_work), what a caller allocates,
          "vm_sz_w": Function.sz_w(), the work vector of CasADi's own evaluator (the
              generated C holds these values in local variables instead),
          "selftest": null, or {"max_rel_diff", "states"} with --selftest},
        "sympy": {
          "build_seconds": median of 3: SymPy T and V from the read model file,
          "derive_seconds_raw": median of 3: T, V and M (hessian of T in qd), C, G,
          "ops_raw_cse": count_ops of sympy.cse over all entries of M, C, G together
              (replacements + reduced expressions),
          "count_ops_visual_raw": {op: count} of the same,
          "max_rel_diff_raw": largest difference from CasADi at the check states,
          "derive_seconds_simplify": one run: T, V, M, C, G and simplify of every entry
              (sympy.core.random reseeded before each), or null if the subprocess exceeded
              the timeout,
          "ops_simplify_cse", "count_ops_visual", "max_rel_diff_simplify": as above, after
              simplify (null on timeout),
          "raw_error", "simplify_error": only if that subprocess failed}}}}

Differences are max |a - b| / max(1, max |b|) per output M, C, G, the largest
over outputs and states. Timing is wall-clock (time.perf_counter); SymPy's
cache is cleared before every timed run. Exit status: 0 on success; 1 if a
check failed or a SymPy subprocess crashed; 2 if a model cannot be read.
"""

import argparse
import ast
import ctypes
import fractions
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeAlias, TypeVar

import casadi as ca
import sympy as sp
from sympy.core.cache import clear_cache
from sympy.core.random import seed as seed_sympy_random

from crane_casadi import crosscheck
from crane_casadi.crosscheck import MATRIX, SCALAR, SHAPE_NAMES, VECTOR, Json, ModelError, Shape

# A SymPy value of the model language: a scalar expression, or a 3x1 or 3x3 sympy.Matrix.
# SymPy has no type information, so this is Any to the type checker.
Sym: TypeAlias = Any
SymLocal: TypeAlias = dict[str, Sym]
# (q, qd, params) of one state
State: TypeAlias = tuple[list[float], list[float], list[float]]
Result = TypeVar("Result")

REPEATS = 3
DEFAULT_SIMPLIFY_TIMEOUT = 300.0
# SymPy's factor() (inside simplify) draws evaluation points from sympy.core.random,
# which is seeded from the OS at import: unseeded, the time of one simplify varies from
# run to run, by orders of magnitude for some entries. It is reseeded with this before
# every entry, so that the result and time of each entry do not depend on the entries
# simplified before it either.
DEFAULT_SYMPY_SEED = 0
# Opcodes that move or load values rather than compute: not counted as operations.
EXCLUDED_OPCODES = ("OP_ASSIGN", "OP_CONST", "OP_INPUT", "OP_OUTPUT", "OP_PARAMETER")
OPCODE_NAMES: dict[int, str] = {}
for _name in dir(ca):
    if _name.startswith("OP_") and isinstance(getattr(ca, _name), int):
        OPCODE_NAMES.setdefault(getattr(ca, _name), _name)
EXCLUDED_IDS = frozenset(getattr(ca, name) for name in EXCLUDED_OPCODES)
CODEGEN_OPTIONS: dict[str, str | bool] = {"with_header": False, "casadi_real": "double", "casadi_int": "long long int"}
GCC = ["gcc", "-O3", "-shared", "-fPIC"]
# Samples of crosscheck.sample_inputs used for the numeric checks: two states with the
# default parameters and one with each of two random parameter sets.
CHECK_SAMPLES = (0, 1, 5, 10)
CHECK_TOLERANCE = 1e-9


def median_time(
    run: Callable[[], Result], repeats: int = REPEATS, before: Callable[[], object] | None = None
) -> tuple[float, Result]:
    """The median wall-clock time of `run()` and its last result."""
    times: list[float] = []
    results: list[Result] = []
    for _ in range(repeats):
        if before:
            before()
        start = time.perf_counter()
        results.append(run())
        times.append(time.perf_counter() - start)
    return statistics.median(times), results[-1]


# -- SymPy backend of the model language ---------------------------------------


def shape_of(value: Sym) -> Shape:
    return value.shape if isinstance(value, sp.MatrixBase) else SCALAR


@dataclass
class SymEnv:
    names: dict[str, Sym]  # name -> SymPy value
    coordinates: dict[str, int]  # coordinate name -> index into q
    q: list[Sym]
    qd: list[Sym]
    allowed: str


class SymExpression(crosscheck.ParsedExpression):
    """An expression string of a model evaluated to SymPy: scalars are expressions,
    vectors 3x1 and matrices 3x3 sympy.Matrix. Numbers are exact rationals."""

    def __init__(self, text: object, env: SymEnv, where: crosscheck.Where) -> None:
        super().__init__(text, where)
        self.env = env

    def value(self, shape: Shape | None = None) -> Sym:
        value = self._eval(self.tree, {})
        return value if shape is None else self._expect(self.tree, value, shape, self.where.key)

    def _expect(self, node: ast.AST, value: Sym, shape: Shape, what: str) -> Sym:
        if shape_of(value) != shape:
            raise self._error(node, f"{what} must be {SHAPE_NAMES[shape]}, not {SHAPE_NAMES[shape_of(value)]}")
        return value

    def _scalar(self, node: ast.expr, local: SymLocal, what: str) -> Sym:
        return self._expect(node, self._eval(node, local), SCALAR, what)

    def _eval(self, node: ast.expr, local: SymLocal) -> Sym:
        match node:
            case ast.Constant(value=int() | float()) if not isinstance(node.value, bool):
                text = self._segment(node)
                if not crosscheck.NUMBER.match(text):
                    raise self._unsupported(node, "not a number of the model language")
                number = fractions.Fraction(text)
                return sp.Rational(number.numerator, number.denominator)
            case ast.Name(id=name):
                if name in local:
                    return local[name]
                if name in self.env.names:
                    return self.env.names[name]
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
        raise self._unsupported(node, "not part of the model language")

    def _binop(self, node: ast.BinOp, local: SymLocal) -> Sym:
        if isinstance(node.op, ast.Pow):
            base = self._scalar(node.left, local, "the base of `^`")
            exponent = self._eval(node.right, local)
            if shape_of(exponent) != SCALAR or exponent.free_symbols:
                raise self._error(node.right, "an exponent must be a constant number")
            return base**exponent
        if not isinstance(node.op, (ast.Add, ast.Sub, ast.Mult, ast.Div)):
            raise self._unsupported(node, "operator not in the model language")
        a, b = self._eval(node.left, local), self._eval(node.right, local)
        sa, sb = shape_of(a), shape_of(b)
        shapes = f"{SHAPE_NAMES[sa]} and {SHAPE_NAMES[sb]}"
        if isinstance(node.op, (ast.Add, ast.Sub)):
            if sa != sb:
                raise self._error(node, f"cannot add or subtract {shapes}")
            return a + b if isinstance(node.op, ast.Add) else a - b
        if isinstance(node.op, ast.Div):
            if sb != SCALAR:
                raise self._error(node, f"cannot divide by {SHAPE_NAMES[sb]}")
            return a / b
        if SCALAR in (sa, sb) or sa == MATRIX:
            return a * b
        raise self._error(node, f"cannot multiply {shapes}")

    def _call(self, node: ast.Call, local: SymLocal) -> Sym:
        name = node.func.id if isinstance(node.func, ast.Name) else None
        if name is None or name not in crosscheck.ARITY:
            raise self._unsupported(node, "not a function of the model language")
        if node.keywords or len(node.args) != crosscheck.ARITY[name]:
            raise self._error(node, f"{name} takes {crosscheck.ARITY[name]} argument(s)")
        if name == "dot":
            arg = node.args[0]
            if not (isinstance(arg, ast.Name) and arg.id in self.env.coordinates):
                raise self._error(arg, "dot() takes the name of a coordinate")
            return self.env.qd[self.env.coordinates[arg.id]]
        if name == "integrate":
            return self._integrate(node, local)
        arg = node.args[0]
        value = self._eval(arg, local)
        match name:
            case "sin" | "cos" | "sqrt" | "tanh" | "exp":
                return getattr(sp, name)(self._expect(arg, value, SCALAR, f"the argument of {name}"))
            case "abs":
                return sp.Abs(self._expect(arg, value, SCALAR, "the argument of abs"))
            case "Rx" | "Ry" | "Rz":
                return rotation(name, self._expect(arg, value, SCALAR, f"the angle of {name}"))
            case "transpose":
                return self._expect(arg, value, MATRIX, "the argument of transpose").T
            case "norm2":
                value = self._expect(arg, value, VECTOR, "the argument of norm2")
                return sum(x * x for x in value)
            case "inner":
                other = self._expect(node.args[1], self._eval(node.args[1], local), VECTOR, "the arguments of inner")
                value = self._expect(arg, value, VECTOR, "the arguments of inner")
                return sum(x * y for x, y in zip(value, other))
            case "dt":
                if value.free_symbols & set(self.env.qd):
                    raise self._error(node, "dt() of an expression with velocities in it")
                return time_derivative(value, self.env.q, self.env.qd)

    def _literal(self, node: ast.List, local: SymLocal, row: bool) -> Sym:
        if len(node.elts) != 3:
            raise self._error(node, "vectors have 3 entries and matrices 3 rows")
        lists = [element for element in node.elts if isinstance(element, ast.List)]
        if lists:
            if row or len(lists) != len(node.elts):
                raise self._error(node, "a matrix is written [[a, b, c], [d, e, f], [g, h, i]]")
            return sp.Matrix([list(self._literal(element, local, row=True)) for element in lists])
        return sp.Matrix([self._scalar(element, local, "a vector entry") for element in node.elts])

    def _index(self, node: ast.Subscript, local: SymLocal) -> Sym:
        index = node.slice
        if not (isinstance(index, ast.Constant) and self._segment(index).isdigit() and int(self._segment(index)) <= 2):
            raise self._unsupported(node, "an index is a constant 0, 1 or 2")
        position = int(self._segment(index))  # index.value: the digits are a decimal literal
        value = self._eval(node.value, local)
        if shape_of(value) == SCALAR:
            raise self._error(node, "a scalar cannot be indexed")
        # A[i] is row i, so that A[i][j] is the entry in row i and column j.
        return value[position] if shape_of(value) == VECTOR else value[position, :].T

    def _integrate(self, node: ast.Call, local: SymLocal) -> Sym:
        integrand, variable, lower_node, upper_node = node.args
        name = variable.id if isinstance(variable, ast.Name) else None
        if name is None or name in crosscheck.BUILTINS or name in self.env.names or name in local:
            raise self._error(variable, "the variable of integrate() must be a fresh name")
        lower = self._scalar(lower_node, local, "a bound of integrate()")
        upper = self._scalar(upper_node, local, "a bound of integrate()")
        s = sp.Symbol(name, real=True)
        f = self._eval(integrand, {**local, name: s})

        def exact(entry: Sym) -> Sym:
            if not entry.is_polynomial(s) or sp.degree(entry, s) > crosscheck.MAX_INTEGRAND_DEGREE:
                raise self._error(
                    node, f"the integrand is not a polynomial in {name} of degree <= {crosscheck.MAX_INTEGRAND_DEGREE}"
                )
            return sp.integrate(entry, (s, lower, upper))

        return f.applyfunc(exact) if isinstance(f, sp.MatrixBase) else exact(f)


def rotation(axis: str, angle: Sym) -> Sym:
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.Matrix(
        {
            "Rx": [[1, 0, 0], [0, c, -s], [0, s, c]],
            "Ry": [[c, 0, s], [0, 1, 0], [-s, 0, c]],
            "Rz": [[c, -s, 0], [s, c, 0], [0, 0, 1]],
        }[axis]
    )


def time_derivative(value: Sym, q: list[Sym], qd: list[Sym]) -> Sym:
    """d/dt by the chain rule through the coordinates: the Jacobian in q times qd."""

    def scalar(e: Sym) -> Sym:
        return sum((sp.diff(e, qi) * qdi for qi, qdi in zip(q, qd)), sp.Integer(0))

    return value.applyfunc(scalar) if isinstance(value, sp.MatrixBase) else scalar(value)


@dataclass
class SymModel:
    q: list[Sym]
    qd: list[Sym]
    p: list[Sym]
    T: Sym
    V: Sym


def build_sympy(file: crosscheck.ModelFile) -> SymModel:
    """SymPy T and V of a model file read by crosscheck.read_model. All symbols are real."""
    data, define = file.data, file.definer()
    q = [sp.Symbol(name, real=True) for name in file.coordinates]
    qd = [sp.Symbol(f"{name}_dot", real=True) for name in file.coordinates]
    p = [sp.Symbol(name, real=True) for name in file.parameters]
    names = {"pi": sp.pi, **dict(zip(file.parameters, p))}
    derived_env = SymEnv(
        names, {}, [], [], "derived parameters use numbers, pi, parameters and earlier derived parameters"
    )
    for name, text in data.get("derived", {}).items():
        names[name] = SymExpression(text, derived_env, define("derived", name)).value(SCALAR)
    names.update(zip(file.coordinates, q))
    env = SymEnv(
        names,
        {name: i for i, name in enumerate(file.coordinates)},
        q,
        qd,
        "not a coordinate, parameter, derived parameter, earlier let or pi",
    )
    for name, text in data.get("let", {}).items():
        names[name] = SymExpression(text, env, define("let", name)).value()
    T = SymExpression(data["energy"]["T"], env, file.where("energy", "T")).value(SCALAR)
    V = SymExpression(data["energy"]["V"], env, file.where("energy", "V")).value(SCALAR)
    return SymModel(q, qd, p, T, V)


def sympy_terms(model: SymModel) -> tuple[Sym, Sym, Sym]:
    """M, C (Christoffel symbols), G as sympy.Matrix, by direct differentiation."""
    q, qd, n = model.q, model.qd, len(model.q)
    M = sp.hessian(model.T, qd)
    dM = [M.diff(qk) for qk in q]  # dM[k] = dM/dq_k
    half = sp.Rational(1, 2)
    C = sp.Matrix(
        n,
        n,
        lambda i, j: sum((half * (dM[k][i, j] + dM[j][i, k] - dM[i][j, k]) * qd[k] for k in range(n)), sp.Integer(0)),
    )
    G = sp.Matrix([sp.diff(model.V, qi) for qi in q])
    return M, C, G


def entries(M: Sym, C: Sym, G: Sym) -> list[Sym]:
    """The entries of M, C (row by row) and G as one list."""
    return [*M, *C, *G]


def op_census(exprs: list[Sym]) -> tuple[int, dict[str, int], tuple[Sym, Sym]]:
    """sympy.cse over all exprs together; count_ops of replacements and reduced expressions,
    in total and by kind."""
    replacements, reduced = sp.cse(exprs)
    parts = [rhs for _, rhs in replacements] + list(reduced)
    visual = sp.Add(*(sp.count_ops(part, visual=True) for part in parts))
    kinds: dict[str, int] = {}
    for term, coefficient in visual.as_coefficients_dict().items():
        if term.is_Symbol:
            kinds[term.name] = kinds.get(term.name, 0) + int(coefficient)
    total: int = sum(sp.count_ops(part) for part in parts)
    assert total == sum(kinds.values()), (total, kinds)
    return total, dict(sorted(kinds.items())), (replacements, reduced)


def max_rel_diff(pairs: Sequence[tuple[Sequence[float], Sequence[float]]]) -> float:
    """pairs: (computed, reference) lists of one output; the measure of the module docstring."""
    worst = 0.0
    for computed, reference in pairs:
        scale = max([1.0, *(abs(r) for r in reference)])
        worst = max(worst, max((abs(c - r) for c, r in zip(computed, reference)), default=0.0) / scale)
    return worst


def check_states(model: crosscheck.Model) -> list[State]:
    """(q, qd, params) of the check states, from crosscheck's deterministic samples."""
    samples = list(crosscheck.sample_inputs(model))
    return [(samples[i][1], samples[i][2], samples[i][0]) for i in CHECK_SAMPLES if i < len(samples)]


def casadi_reference(path: Path) -> tuple[crosscheck.Model, ca.Function, list[State]]:
    """The CasADi mcg function of a model and its check states."""
    model = crosscheck.load_model(path)
    M, C, G, _ = crosscheck.mass_coriolis_gravity(model)
    function = ca.Function("mcg", [model.q, model.qd, model.p], [M, C, G])
    return model, function, check_states(model)


def compare_sympy(sym: SymModel, census: tuple[Sym, Sym], n: int, path: Path) -> float:
    """Largest difference of the cse'd SymPy M, C, G from CasADi's at the check states."""
    _, function, states = casadi_reference(path)
    replacements, reduced = census
    evaluate = sp.lambdify(
        [*sym.q, *sym.qd, *sym.p],
        list(reduced),
        modules="math",
        cse=lambda _: (replacements, list(reduced)),
        dummify=True,
    )
    pairs = []
    for q, qd, params in states:
        values = [float(v) for v in evaluate(*q, *qd, *params)]
        reference = [x for out in function.call([q, qd, params]) for x in row_major(out)]
        for lo, hi in ((0, n * n), (n * n, 2 * n * n), (2 * n * n, 2 * n * n + n)):
            pairs.append((values[lo:hi], reference[lo:hi]))
    return max_rel_diff(pairs)


def row_major(matrix: ca.DM) -> list[float]:
    return [float(matrix[i, j]) for i in range(matrix.size1()) for j in range(matrix.size2())]


def sympy_worker(mode: str, path: Path, seed: int) -> None:
    """One SymPy phase of one model, run in a subprocess; prints its results as JSON."""
    file = crosscheck.read_model(path)
    n = len(file.coordinates)
    seed_sympy_random(seed)

    def simplify(entry: Sym) -> Sym:
        seed_sympy_random(seed)
        return sp.simplify(entry)

    def derive() -> tuple[SymModel, Sym, Sym, Sym]:
        sym = build_sympy(file)
        M, C, G = sympy_terms(sym)
        return sym, M, C, G

    if mode == "raw":
        build_seconds, _ = median_time(lambda: build_sympy(file), before=clear_cache)
        seconds, (sym, M, C, G) = median_time(derive, before=clear_cache)
        total, kinds, census = op_census(entries(M, C, G))
        result = {
            "build_seconds": build_seconds,
            "derive_seconds_raw": seconds,
            "ops_raw_cse": total,
            "count_ops_visual_raw": kinds,
            "max_rel_diff_raw": compare_sympy(sym, census, n, path),
        }
    else:
        clear_cache()
        start = time.perf_counter()
        sym, M, C, G = derive()
        M, C, G = (X.applyfunc(simplify) for X in (M, C, G))
        seconds = time.perf_counter() - start
        total, kinds, census = op_census(entries(M, C, G))
        result = {
            "derive_seconds_simplify": seconds,
            "ops_simplify_cse": total,
            "count_ops_visual": kinds,
            "max_rel_diff_simplify": compare_sympy(sym, census, n, path),
        }
    json.dump(result, sys.stdout)


def run_worker(mode: str, path: Path, timeout: float, seed: int) -> tuple[dict[str, Json] | None, str | None]:
    """Runs sympy_worker in a subprocess; (result dict or None, error text or None).

    The subprocess runs this module with `python -m` in the folder that holds this package,
    which puts that folder first on its module path: it imports this very package, installed
    or not."""
    package_parent = Path(__file__).resolve().parents[1]
    command = [
        sys.executable,
        "-m",
        __spec__.name if __spec__ else "crane_casadi.bench",
        "--sympy-worker",
        mode,
        str(path.resolve()),
        "--sympy-seed",
        str(seed),
    ]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout, cwd=package_parent)
    except subprocess.TimeoutExpired:
        return None, None
    if done.returncode != 0:
        return None, done.stderr.strip().splitlines()[-1] if done.stderr.strip() else f"exit {done.returncode}"
    result: dict[str, Json] = json.loads(done.stdout)
    return result, None


# -- CasADi side ----------------------------------------------------------------


def instruction_stats(function: ca.Function) -> tuple[int, int, dict[str, int]]:
    counts: dict[str, int] = {}
    for k in range(function.n_instructions()):
        op = function.instruction_id(k)
        if op not in EXCLUDED_IDS:
            name = OPCODE_NAMES[op].removeprefix("OP_")
            counts[name] = counts.get(name, 0) + 1
    return function.n_instructions(), sum(counts.values()), dict(sorted(counts.items()))


def mcg_function(
    model_id: str, model: crosscheck.Model, M: ca.SX, C: ca.SX, G: ca.SX, options: dict[str, bool] | None = None
) -> ca.Function:
    return ca.Function(
        f"mcg_{model_id}",
        [model.q, model.qd, model.p],
        [ca.densify(M), ca.densify(C), ca.densify(G)],
        ["q", "qd", "p"],
        ["M", "C", "G"],
        options or {},
    )


def generate_c(function: ca.Function, model_id: str, out_dir: Path) -> tuple[Path, dict[str, int]]:
    generator = ca.CodeGenerator(f"{model_id}.c", CODEGEN_OPTIONS)
    generator.add(function)
    generator.generate(f"{out_dir}{os.sep}")
    path = out_dir / f"{model_id}.c"
    text = path.read_text(encoding="utf-8")
    body = re.search(rf"int mcg_{re.escape(model_id)}_work\([^)]*\) \{{(.*?)\n\}}", text, re.S)
    if body is None:
        raise RuntimeError(f"{path}: CasADi's C has no function mcg_{model_id}_work")
    sizes = dict(re.findall(r"if \((sz_\w+)\) \*\1 = (\d+);", body[1]))
    return path, {key: int(sizes[key]) for key in ("sz_arg", "sz_res", "sz_iw", "sz_w")}


def selftest_c(
    c_path: Path, model_id: str, function: ca.Function, states: list[State], sizes: dict[str, int], build_dir: Path
) -> dict[str, float | int]:
    """Compiles the C file, calls it through ctypes and compares with `function`."""
    library_path = build_dir / f"{model_id}.so"
    compiled = subprocess.run([*GCC, "-o", str(library_path), str(c_path)], capture_output=True, text=True)
    if compiled.returncode != 0 or compiled.stderr.strip():
        raise RuntimeError(f"{c_path}: {' '.join(GCC)} failed or warned:\n{compiled.stderr}")
    library = ctypes.CDLL(str(library_path))
    real_p, int_p = ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_longlong)
    work = getattr(library, f"mcg_{model_id}_work")
    work.argtypes, work.restype = [int_p] * 4, ctypes.c_int
    counts = [ctypes.c_longlong() for _ in range(4)]
    if work(*(ctypes.byref(x) for x in counts)) != 0:
        raise RuntimeError(f"mcg_{model_id}_work failed")
    reported = dict(zip(("sz_arg", "sz_res", "sz_iw", "sz_w"), (x.value for x in counts)))
    if reported != sizes:
        raise RuntimeError(f"mcg_{model_id}_work reports {reported}, the C text {sizes}")
    n_in, n_out = getattr(library, f"mcg_{model_id}_n_in"), getattr(library, f"mcg_{model_id}_n_out")
    n_in.restype = n_out.restype = ctypes.c_longlong
    if (n_in(), n_out()) != (3, 3):
        raise RuntimeError(f"mcg_{model_id} has {n_in()} inputs and {n_out()} outputs")
    call = getattr(library, f"mcg_{model_id}")
    call.argtypes = [ctypes.POINTER(real_p), ctypes.POINTER(real_p), int_p, real_p, ctypes.c_int]
    call.restype = ctypes.c_int
    n = function.size1_in(0)
    pairs = []
    for q, qd, params in states:
        inputs = [(ctypes.c_double * max(1, len(v)))(*v) for v in (q, qd, params)]
        outputs = [(ctypes.c_double * size)() for size in (n * n, n * n, n)]
        arg = (real_p * max(3, sizes["sz_arg"]))(*(ctypes.cast(x, real_p) for x in inputs))
        res = (real_p * max(3, sizes["sz_res"]))(*(ctypes.cast(x, real_p) for x in outputs))
        iw = (ctypes.c_longlong * max(1, sizes["sz_iw"]))()
        w = (ctypes.c_double * max(1, sizes["sz_w"]))()
        if call(arg, res, iw, w, 0) != 0:
            raise RuntimeError(f"mcg_{model_id} returned an error")
        for computed, reference in zip(outputs, function(q, qd, params)):
            # Both column-major: the dense nonzeros of CasADi's outputs.
            pairs.append((list(computed), [float(x) for x in reference.nonzeros()]))
    return {"max_rel_diff": max_rel_diff(pairs), "states": len(states)}


def bench_model(
    path: Path, out_dir: Path, timeout: float, seed: int, selftest: bool, build_dir: Path
) -> dict[str, Json]:
    file = crosscheck.read_model(path)
    model_id = file.model_id

    def derive() -> tuple[crosscheck.Model, ca.SX, ca.SX, ca.SX]:
        model = crosscheck.build_model(file)
        M, C, G, _ = crosscheck.mass_coriolis_gravity(model)
        return model, M, C, G

    derive_seconds, (model, M, C, G) = median_time(derive)
    function_seconds, function = median_time(lambda: mcg_function(model_id, model, M, C, G))
    instructions, nontrivial, op_counts = instruction_stats(function)
    instructions_cse, nontrivial_cse, _ = instruction_stats(mcg_function(model_id, model, M, C, G, {"cse": True}))
    c_path, sizes = generate_c(function, model_id, out_dir)
    casadi: dict[str, Json] = {
        "derive_seconds": derive_seconds,
        "derive_includes_parse": False,
        "function_seconds": function_seconds,
        "instructions": instructions,
        "nontrivial_ops": nontrivial,
        "op_counts": op_counts,
        "instructions_cse": instructions_cse,
        "nontrivial_ops_cse": nontrivial_cse,
        "c_file": c_path.name,
        **sizes,
        "vm_sz_w": function.sz_w(),
        "selftest": None,
    }
    if selftest:
        casadi["selftest"] = selftest_c(c_path, model_id, function, check_states(model), sizes, build_dir)

    sympy = {}
    for mode, keys in (
        ("raw", ("build_seconds", "derive_seconds_raw", "ops_raw_cse", "count_ops_visual_raw", "max_rel_diff_raw")),
        ("simplify", ("derive_seconds_simplify", "ops_simplify_cse", "count_ops_visual", "max_rel_diff_simplify")),
    ):
        print(f"  {model_id}: sympy {mode} ...", file=sys.stderr, flush=True)
        result, error = run_worker(mode, path, timeout, seed)
        sympy.update({key: (result or {}).get(key) for key in keys})
        if error:
            sympy[f"{mode}_error"] = error
    return {
        "n": len(file.coordinates),
        "k": len(file.parameters),
        "source_file": file.display,
        "casadi": casadi,
        "sympy": sympy,
    }


def check_results(models: dict[str, Json]) -> list[str]:
    """Problems of the numeric checks, as messages."""
    problems = []
    for model_id, entry in models.items():
        selftest = entry["casadi"]["selftest"]
        if selftest and not selftest["max_rel_diff"] <= CHECK_TOLERANCE:
            problems.append(f"{model_id}: the compiled C differs from CasADi by {selftest['max_rel_diff']:.3g}")
        for key in ("max_rel_diff_raw", "max_rel_diff_simplify"):
            value = entry["sympy"].get(key)
            if value is not None and not value <= CHECK_TOLERANCE:
                problems.append(f"{model_id}: SymPy ({key}) differs from CasADi by {value:.3g}")
        for key in ("raw_error", "simplify_error"):
            if key in entry["sympy"]:
                problems.append(f"{model_id}: SymPy {key.split('_')[0]} failed: {entry['sympy'][key]}")
    return problems


def table(models: dict[str, Json], timeout: float) -> str:
    def number(x: float | None, digits: int | None = None) -> str:
        if x is None:
            return "-"
        return f"{x:,.{digits}f}" if digits is not None else f"{x:,}"

    head = ("model", "N", "K", "casadi s", "casadi ops", "sympy raw s", "raw cse ops", "simplify s", "simpl cse ops")
    rows = [head]
    for model_id, e in models.items():
        c, s = e["casadi"], e["sympy"]
        simplify_s = (
            number(s["derive_seconds_simplify"], 2)
            if s["derive_seconds_simplify"] is not None
            else ("failed" if "simplify_error" in s else f">{timeout:g}")
        )
        rows.append(
            (
                model_id,
                str(e["n"]),
                str(e["k"]),
                number(c["derive_seconds"], 4),
                number(c["nontrivial_ops"]),
                number(s["derive_seconds_raw"], 3),
                number(s["ops_raw_cse"]),
                simplify_s,
                number(s["ops_simplify_cse"]),
            )
        )
    widths = [max(len(row[i]) for row in rows) for i in range(len(head))]
    lines = []
    for number_of_row, row in enumerate(rows):
        cells = [row[0].ljust(widths[0])] + [cell.rjust(width) for cell, width in zip(row[1:], widths[1:])]
        lines.append("  ".join(cells))
        if number_of_row == 0:
            lines.append("  ".join("-" * width for width in widths))
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="CasADi and SymPy side of the M, C, G benchmark.")
    parser.add_argument("models", nargs="*", type=Path, help="model files (default: every models/*.toml)")
    parser.add_argument("--out", type=Path, help="output directory (<id>.c, python.json)")
    parser.add_argument(
        "--sympy-simplify-timeout",
        type=float,
        default=DEFAULT_SIMPLIFY_TIMEOUT,
        metavar="SECONDS",
        help="limit of each SymPy subprocess per model (default 300)",
    )
    parser.add_argument(
        "--sympy-seed",
        type=int,
        default=DEFAULT_SYMPY_SEED,
        metavar="N",
        help="seed of sympy.core.random, set before every simplify (default 0)",
    )
    parser.add_argument(
        "--selftest",
        action="store_true",
        help="compile the C files with gcc and compare them with CasADi through ctypes",
    )
    parser.add_argument("--sympy-worker", nargs=2, metavar=("MODE", "MODEL"), help=argparse.SUPPRESS)
    args = parser.parse_args(argv)

    if args.sympy_worker:
        sympy_worker(args.sympy_worker[0], Path(args.sympy_worker[1]), args.sympy_seed)
        return 0
    if args.out is None:
        parser.error("--out DIR is required")

    paths = args.models or sorted(crosscheck.MODELS_DIR.glob("*.toml"))
    if not paths:
        print(f"{crosscheck.show(crosscheck.MODELS_DIR)}: no model files", file=sys.stderr)
        return 2
    chosen: dict[str, Path] = {}
    for path in paths:
        if path.stem in chosen:
            if path.read_bytes() == chosen[path.stem].read_bytes():
                print(
                    f"skipping {crosscheck.show(path)}: the same file as {crosscheck.show(chosen[path.stem])}",
                    file=sys.stderr,
                )
                continue
            print(f"{crosscheck.show(path)}: a second model with the id {path.stem}", file=sys.stderr)
            return 2
        chosen[path.stem] = path

    args.out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    models = {}
    with tempfile.TemporaryDirectory(prefix="bench-c-") as build_dir:
        for model_id in sorted(chosen):
            print(f"{model_id} ...", file=sys.stderr, flush=True)
            try:
                models[model_id] = bench_model(
                    chosen[model_id],
                    args.out,
                    args.sympy_simplify_timeout,
                    args.sympy_seed,
                    args.selftest,
                    Path(build_dir),
                )
            except ModelError as e:
                print(e, file=sys.stderr)
                return 2
    summary = {
        "casadi_version": crosscheck.CASADI_VERSION,
        "sympy_version": sp.__version__,
        "simplify_timeout_seconds": args.sympy_simplify_timeout,
        "casadi_excluded_opcodes": list(EXCLUDED_OPCODES),
        "sympy_symbol_assumptions": "real",
        "sympy_random_seed": args.sympy_seed,
        "models": models,
    }
    with open(args.out / "python.json", "w", encoding="utf-8", newline="\n") as out:
        out.write(json.dumps(summary, indent=1, allow_nan=False) + "\n")
    print(table(models, args.sympy_simplify_timeout))
    print(f"\nwrote {len(models)} C file(s) and {args.out / 'python.json'} in {time.perf_counter() - start:.1f} s")
    problems = check_results(models)
    for problem in problems:
        print(problem, file=sys.stderr)
    if args.selftest and not problems:
        print(f"selftest passed: {len(models)} C file(s) compiled with `{' '.join(GCC)}` agree with CasADi")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
