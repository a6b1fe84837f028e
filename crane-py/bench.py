#!/usr/bin/env python3
"""The package against CasADi from Python, on the knuckle and bifilar cranes (knuckle alone
with a model argument): one call of M, C and G, and a batch of 10^5 states; and a model read
from its file at run time against CasADi's SX function and the compiled model.

CasADi's side is CasADi's own derivation of the same model file (crane_casadi.crosscheck), as
the function (q, qd, p) -> (M, C, G): compiled (its generated C, gcc -O3, loaded with
casadi.external) for single calls, and mapped over the states (Function.map, serial and with
two threads) for the batch. Ours: Model.mass_coriolis_gravity on one state and on an array of
states (all cores, the Python lock released). Times are medians of repeated rounds,
alternating the two sides; the ratio is ours over theirs.

    python3 crane-py/bench.py [MODEL ...] [--write]

--write puts the table into docs/performance.md under "## Python".
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import casadi as ca
import numpy as np
from crane_casadi import bench, crosscheck
from numpy.typing import NDArray

import crane_lagrange as cl
from performance import write_section

ROOT = Path(__file__).resolve().parents[1]
HEADING = "## Python"
BATCH = 100_000
ROUNDS = 15


def median_seconds(call: Callable[[], object], repeats: int, rounds: int = ROUNDS) -> float:
    """The median over `rounds` of the mean time of `repeats` calls."""
    times = []
    for _ in range(rounds):
        started = time.perf_counter()
        for _ in range(repeats):
            call()
        times.append((time.perf_counter() - started) / repeats)
    return statistics.median(times)


def states(model: cl.Model, count: int, seed: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """`count` states inside every coordinate's domain, and velocities in [-1, 1]."""
    rng = np.random.default_rng(seed)
    columns = []
    for c in model.coordinates:
        low = c["lower"] if c["lower"] is not None else -1.0
        high = c["upper"] if c["upper"] is not None else low + 2.5
        columns.append(low + (0.05 + 0.9 * rng.random(count)) * (high - low))
    return np.column_stack(columns), rng.uniform(-1.0, 1.0, (count, len(columns)))


def compiled(function: ca.Function, model_id: str, directory: Path) -> ca.Function:
    """CasADi's generated C of `function`, compiled with gcc -O3 and loaded back."""
    c_path, _ = bench.generate_c(function, model_id, directory)
    library = directory / f"{model_id}.so"
    subprocess.run([*bench.GCC, "-o", str(library), str(c_path)], check=True)
    return ca.external(function.name(), str(library))


def measure(model_id: str, directory: Path) -> dict[str, float]:
    ours = cl.Model(model_id)
    start = time.perf_counter()
    from_file = cl.Model.from_file(ROOT / "models" / f"{model_id}.toml")
    load = time.perf_counter() - start
    reference = crosscheck.load_model(ROOT / "models" / f"{model_id}.toml")
    M, C, G, _ = crosscheck.mass_coriolis_gravity(reference)
    virtual = bench.mcg_function(model_id, reference, M, C, G)
    external = compiled(virtual, model_id, directory)
    p = np.array([parameter["default"] for parameter in ours.parameters])
    q, qd = states(ours, BATCH, 7)
    # the same numbers on both sides, at one state and over the batch
    theirs = [np.array(x) for x in external(q[0], qd[0], p)]
    for a, b in zip(ours.mass_coriolis_gravity(q[0], qd[0]), theirs):
        assert np.allclose(a.reshape(b.shape), b, rtol=1e-9, atol=1e-9), model_id
    for a, b in zip(from_file.mass_coriolis_gravity(q[0], qd[0]), theirs):
        assert np.allclose(a.reshape(b.shape), b, rtol=1e-9, atol=1e-9), model_id
    serial, threads = virtual.map(BATCH), virtual.map(BATCH, "thread", 2)
    external_map = external.map(BATCH, "thread", 2)
    qt, qdt = np.ascontiguousarray(q.T), np.ascontiguousarray(qd.T)
    batch_ours = ours.mass_coriolis_gravity(q, qd)
    batch_theirs = external_map(qt, qdt, p)
    assert np.allclose(batch_ours[2].T, np.array(batch_theirs[2]), rtol=1e-9, atol=1e-9), model_id
    one_q, one_qd = q[0], qd[0]
    results = {
        "single ours": median_seconds(lambda: ours.mass_coriolis_gravity(one_q, one_qd), 2000),
        "single ours, three calls": median_seconds(
            lambda: (ours.mass_matrix(one_q), ours.coriolis_matrix(one_q, one_qd), ours.gravity_vector(one_q)), 2000
        ),
        "single CasADi compiled": median_seconds(lambda: external(one_q, one_qd, p), 2000),
        "single CasADi SX": median_seconds(lambda: virtual(one_q, one_qd, p), 2000),
        "single from file": median_seconds(lambda: from_file.mass_coriolis_gravity(one_q, one_qd), 2000),
        "from file load": load,
        "batch ours": median_seconds(lambda: ours.mass_coriolis_gravity(q, qd), 1, 7),
        "batch CasADi map serial": median_seconds(lambda: serial(qt, qdt, p), 1, 3),
        "batch CasADi map 2 threads": median_seconds(lambda: threads(qt, qdt, p), 1, 3),
        "batch CasADi compiled map 2 threads": median_seconds(lambda: external_map(qt, qdt, p), 1, 3),
    }
    return results


def table(all_results: dict[str, dict[str, float]]) -> str:
    lines = [
        HEADING,
        "",
        "Produced by `python3 crane-py/bench.py --write` (one run, the package installed with `pip install "
        "./crane-py`). M, C and G of one model from Python: ours is `Model.mass_coriolis_gravity` (and M, C, G "
        "as three calls); CasADi's is its own derivation of the same model file as the function "
        "(q, qd, p) -> (M, C, G), compiled (generated C, gcc -O3, `casadi.external`) and as its SX virtual "
        f"machine. A batch is {BATCH} states in one call: ours over all cores with the Python lock released, "
        "CasADi's `Function.map` of its SX function (serial and with 2 threads) and of its compiled one (2 threads). "
        "Times in microseconds (single) and milliseconds "
        "(batch), medians of repeated rounds; ratios are ours over CasADi's.",
        "",
        "| model | one call: ours (µs) | three calls (µs) | CasADi compiled (µs) | SX (µs) | ours / compiled "
        "| batch: ours (ms) | CasADi map, serial (ms) | 2 threads (ms) | compiled, 2 threads (ms) "
        "| SX map, 2 threads / ours | compiled map, 2 threads / ours |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for model_id, r in all_results.items():
        lines.append(
            f"| {model_id} | {r['single ours'] * 1e6:.2f} | {r['single ours, three calls'] * 1e6:.2f} "
            f"| {r['single CasADi compiled'] * 1e6:.2f} | {r['single CasADi SX'] * 1e6:.2f} "
            f"| {r['single ours'] / r['single CasADi compiled']:.3f} "
            f"| {r['batch ours'] * 1e3:.1f} | {r['batch CasADi map serial'] * 1e3:.1f} "
            f"| {r['batch CasADi map 2 threads'] * 1e3:.1f} | {r['batch CasADi compiled map 2 threads'] * 1e3:.1f} "
            f"| {r['batch CasADi map 2 threads'] / r['batch ours']:.1f} "
            f"| {r['batch CasADi compiled map 2 threads'] / r['batch ours']:.1f} |"
        )
    lines += [
        "",
        "A model read from its file at run time (`Model.from_file`: the pipeline in-process, then the "
        "programs evaluated from tapes, no compiler) against CasADi's SX virtual machine evaluating the "
        "same M, C and G, and against the compiled model: one call from Python, and the time to read and "
        "derive the file. Target: the file model at most 1x the SX function's time.",
        "",
        "| model | read and derive (ms) | one call from file (µs) | CasADi SX (µs) | from file / SX "
        "| compiled (µs) | from file / compiled |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for model_id, r in all_results.items():
        lines.append(
            f"| {model_id} | {r['from file load'] * 1e3:.0f} | {r['single from file'] * 1e6:.2f} "
            f"| {r['single CasADi SX'] * 1e6:.2f} | {r['single from file'] / r['single CasADi SX']:.3f} "
            f"| {r['single ours'] * 1e6:.2f} | {r['single from file'] / r['single ours']:.2f} |"
        )
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("models", nargs="*", default=["knuckle_boom_crane", "bifilar_crane_payload"])
    parser.add_argument("--write", action="store_true", help="put the table into docs/performance.md")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as directory:
        results = {m: measure(m, Path(directory)) for m in args.models}
    section = table(results)
    print(section)
    if args.write:
        write_section(HEADING, section)
    return 0


if __name__ == "__main__":
    sys.exit(main())
