"""A model's CasADi external functions (`build-tools export casadi`) against CasADi's own
derivation of the same model file.

`build` exports a model, compiles it with gcc into a shared library and loads
`crane_<id>_ode(x, u) -> xdot` with `casadi.external`; `own` derives the same ODE from the
model file with CasADi (crosscheck's parser, `ca.solve` for q̈). `python -m
crane_casadi.external` times, per model and in one run, one evaluation of ẋ and of its
Jacobian over a batch of states through `Function.map` (both sides called the same way), and
solves one optimal-control problem with `Opti` and IPOPT once with each, printing the ratios
(`--write` puts the table into the "CasADi external" section of docs/performance.md)."""

from __future__ import annotations

import argparse
import os
import random
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import casadi as ca

from crane_casadi import crosscheck

ROOT = crosscheck.ROOT
EXPORT = ["cargo", "run", "--release", "--quiet", "-p", "build-tools", "--", "export", "casadi"]
GCC = ["gcc", "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-O3", "-fPIC", "-shared"]


def build(model_id: str, out: Path) -> ca.Function:
    """The model's `crane_<id>_ode` from a fresh export, compiled with gcc -O3 and loaded."""
    out.mkdir(parents=True, exist_ok=True)
    cargo = [os.environ.get("CARGO", "cargo"), *EXPORT[1:]]
    subprocess.run([*cargo, model_id, "--out", str(out)], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    library = out / f"libcrane_{model_id}.so"
    sources = [str(out / f"{model_id}.c"), str(out / f"{model_id}_casadi.c")]
    subprocess.run([*GCC, "-o", str(library), *sources, "-lm"], check=True)
    return ca.external(f"crane_{model_id}_ode", str(library))


def own(model_id: str) -> ca.Function:
    """CasADi's own ẋ = (q̇, M⁻¹(τ − C q̇ − G)) of the model file, at its parameters' values."""
    model = crosscheck.load_model(crosscheck.MODELS_DIR / f"{model_id}.toml")
    M, C, G, _ = crosscheck.mass_coriolis_gravity(model)
    qdd = ca.solve(M, model.tau - ca.mtimes(C, model.qd) - G)
    xdot = ca.substitute(ca.vertcat(model.qd, qdd), model.p, ca.DM(model.defaults))
    x = ca.vertcat(model.q, model.qd)
    return ca.Function("own", [x, model.u], [xdot], ["x", "u"], ["xdot"])


def states(model_id: str, count: int, seed: int = 7) -> tuple[ca.DM, ca.DM]:
    """`count` states inside the coordinates' domains and inputs, as columns."""
    model = crosscheck.load_model(crosscheck.MODELS_DIR / f"{model_id}.toml")
    rng = random.Random(seed)
    n, m = model.q.numel(), model.u.numel()
    xs, us = [], []
    for _ in range(count):
        q = [crosscheck.sample_coordinate(rng, lo, hi) for lo, hi in model.domains]
        qd = [rng.uniform(-1.0, 1.0) for _ in range(n)]
        xs.append(q + qd)
        us.append([rng.uniform(-5.0, 5.0) for _ in range(m)])
    x = ca.DM(xs).T
    u = ca.DM(us).T if m > 0 else ca.DM(0, count)
    return x, u


def microseconds_per_state(f: ca.Function, x: ca.DM, u: ca.DM, repeats: int) -> float:
    """The median time of `f` mapped over the columns of x and u (and a nominal output, for a
    Jacobian, which takes one), per state, over `repeats` calls."""
    batch = x.size2()
    mapped = f.map(batch)
    arguments = [x, u] + ([ca.DM(x.size1(), batch)] if f.n_in() == 3 else [])
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        mapped(*arguments)
        times.append(time.perf_counter() - start)
    times.sort()
    return times[len(times) // 2] / batch * 1e6


@dataclass(frozen=True)
class Solved:
    """One solve of the transfer problem: its optimum, objective and IPOPT's wall time."""

    w: list[float]
    objective: float
    seconds: float
    iterations: int


def transfer(f: ca.Function, intervals: int = 40, duration: float = 4.0) -> Solved:
    """The least-effort transfer of the overhead crane from rest at the origin to rest at
    (1, 0.5) m in `duration` s under |F| ≤ 200 N, RK4 per interval, solved by IPOPT (with a
    limited-memory Hessian) through `Opti` with `f` as the plant."""
    opti = ca.Opti()
    n2, m = f.size1_in(0), f.size1_in(1)
    X = opti.variable(n2, intervals + 1)
    U = opti.variable(m, intervals)
    h = duration / intervals
    for k in range(intervals):
        x, u = X[:, k], U[:, k]
        k1 = f(x, u)
        k2 = f(x + h / 2 * k1, u)
        k3 = f(x + h / 2 * k2, u)
        k4 = f(x + h * k3, u)
        opti.subject_to(X[:, k + 1] == x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4))
    target = [1.0, 0.5] + [0.0] * (n2 - 2)
    opti.subject_to(X[:, 0] == 0)
    opti.subject_to(X[:, intervals] == ca.DM(target))
    opti.subject_to(opti.bounded(-200, ca.vec(U), 200))
    opti.minimize(h * ca.sumsqr(U))
    # the external functions give first derivatives only, so both sides use IPOPT's
    # quasi-Newton Hessian
    ipopt: dict[str, str | int | float] = {
        "print_level": 0,
        "tol": 1e-10,
        "sb": "yes",
        "hessian_approximation": "limited-memory",
    }
    opti.solver("ipopt", {"print_time": False}, ipopt)
    start = time.perf_counter()
    solution = opti.solve()
    seconds = time.perf_counter() - start
    stats = opti.stats()
    w = ca.vertcat(ca.vec(solution.value(X)), ca.vec(solution.value(U)))
    return Solved(
        [float(v) for v in ca.DM(w).full().ravel()], float(solution.value(opti.f)), seconds, int(stats["iter_count"])
    )


def bench(model_ids: list[str], out: Path, batch: int = 1000, repeats: int = 51) -> str:
    """The table: per model, µs per state of ẋ and of its Jacobian, ours and CasADi's own
    SX, both through `Function.map` over `batch` states; then the transfer problem."""
    lines = [
        "## CasADi external",
        "",
        "`python3 -m crane_casadi.external --write`: the external functions of `build-tools export casadi` "
        "(gcc -O3) against CasADi's own SX derivation of the same model file (`ca.solve` for q̈), "
        f"both called through `Function.map` over {batch} states, median of {repeats} calls, µs per state; "
        "then the overhead crane's transfer problem solved by IPOPT through `Opti` with each as the plant.",
        "",
        "| model | ẋ ours | ẋ CasADi | ratio | Jacobian ours | Jacobian CasADi | ratio |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for model_id in model_ids:
        ours, theirs = build(model_id, out / model_id), own(model_id)
        x, u = states(model_id, batch)
        row = [model_id]
        for derivative in (False, True):
            a = ours.jacobian() if derivative else ours
            b = theirs.jacobian() if derivative else theirs
            t_a, t_b = (microseconds_per_state(f, x, u, repeats) for f in (a, b))
            row += [f"{t_a:.2f}", f"{t_b:.2f}", f"{t_a / t_b:.2f}"]
        lines.append("| " + " | ".join(row) + " |")
    plant = "overhead_crane_3d"
    mine = transfer(build(plant, out / plant))
    casadis = transfer(own(plant))
    lines += [
        "",
        f"Transfer problem ({plant}, 40 intervals): IPOPT {mine.iterations} iterations in {mine.seconds * 1e3:.0f} ms "
        f"with ours, {casadis.iterations} in {casadis.seconds * 1e3:.0f} ms with CasADi's own model "
        f"(ratio {mine.seconds / casadis.seconds:.2f}); objectives {mine.objective:.10g} and {casadis.objective:.10g}.",
    ]
    return "\n".join(lines) + "\n"


def replace_section(document: str, section: str) -> str:
    """`document` with the section whose heading is `section`'s first line replaced by
    `section`, up to the next `## ` heading; appended when it is not there."""
    heading = section.splitlines()[0]
    lines = document.rstrip().splitlines()
    if heading not in lines:
        return document.rstrip() + "\n\n" + section
    start = lines.index(heading)
    end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("## ")), len(lines))
    before = "\n".join(lines[:start]).rstrip()
    after = "\n".join(lines[end:])
    return before + "\n\n" + section + ("\n" + after + "\n" if after else "")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("models", nargs="*", help="model ids (default: every model file)")
    parser.add_argument("--write", action="store_true", help="write the table into docs/performance.md")
    parser.add_argument("--out", type=Path, default=ROOT / "target" / "casadi-external", help="build folder")
    args = parser.parse_args(argv)
    ids = args.models or sorted(p.stem for p in crosscheck.MODELS_DIR.glob("*.toml"))
    table = bench(ids, args.out)
    print(table, end="")
    if args.write:
        path = ROOT / "docs" / "performance.md"
        path.write_text(replace_section(path.read_text(encoding="utf-8"), table), encoding="utf-8")
        print(f"wrote the CasADi external section of {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
