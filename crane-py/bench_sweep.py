#!/usr/bin/env python3
"""Sweeps on this machine's cores, and on Dask: the shipped knuckle-crane sweep (200 runs of
the 400 s energy-law scenario) by `crane sweep --jobs 1`, by `crane sweep` on all cores, and as
Dask tasks on a LocalCluster of one single-threaded worker process per core. Wall-clock times,
medians of rounds that alternate the three; the cluster's start is not timed (a cluster is
started once for many sweeps), each task's pickling, scheduling and gathering is.

    python3 crane-py/bench_sweep.py [SWEEP] [--rounds 3] [--write]

--write puts the table into docs/performance.md under "## Sweeps". The targets: all cores
≥ 1.8x the throughput of one on two cores, and Dask within 1.3x of `crane sweep`'s time.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import crane_lagrange as cl
from performance import ROOT, write_section

HEADING = "## Sweeps"
SHIPPED = ROOT / "sweeps" / "knuckle_boom_crane_payload_uncertainty.toml"


def crane_binary() -> Path:
    """target/release/crane, built if need be."""
    subprocess.run(["cargo", "build", "--release", "--quiet", "--bin", "crane"], cwd=ROOT, check=True)
    return Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target")) / "release" / "crane"


def timed_cli(binary: Path, sweep: Path, out: str, jobs: int | None) -> float:
    flags = [] if jobs is None else ["--jobs", str(jobs)]
    start = time.perf_counter()
    subprocess.run([str(binary), "sweep", str(sweep), "--out", out, *flags], check=True, capture_output=True)
    return time.perf_counter() - start


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep", nargs="?", type=Path, default=SHIPPED)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--write", action="store_true", help="put the table into docs/performance.md")
    args = parser.parse_args(argv)

    from dask.distributed import Client, LocalCluster

    spec = importlib.util.spec_from_file_location("dask_sweep", ROOT / "examples" / "python" / "dask_sweep.py")
    assert spec is not None and spec.loader is not None
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)

    cores = os.cpu_count() or 1
    binary = crane_binary()
    runs = cl.sweep_runs(args.sweep)
    times: dict[str, list[float]] = {"one core": [], "all cores": [], "dask": []}
    with tempfile.TemporaryDirectory() as out:
        with LocalCluster(n_workers=cores, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
            with Client(cluster) as client:
                example.dask_sweep(args.sweep, client)  # the workers import the package once
                for _ in range(args.rounds):
                    times["one core"].append(timed_cli(binary, args.sweep, out, 1))
                    times["all cores"].append(timed_cli(binary, args.sweep, out, None))
                    start = time.perf_counter()
                    example.dask_sweep(args.sweep, client)
                    times["dask"].append(time.perf_counter() - start)
    one, many, dask = (statistics.median(times[k]) for k in ("one core", "all cores", "dask"))
    section = "\n".join(
        [
            HEADING,
            "",
            f"Produced by `python3 crane-py/bench_sweep.py --write`: `{args.sweep.relative_to(ROOT)}` ({runs} runs) "
            f"on this machine's {cores} cores, medians of {args.rounds} rounds. `crane sweep --jobs 1` and "
            "`crane sweep` (one thread per core) are whole command runs, files written; Dask is "
            "`examples/python/dask_sweep.py` on a LocalCluster of one single-threaded worker process per core "
            "(started before timing), a few batches of runs per worker. Targets: throughput on all cores "
            "≥ 1.8 times one core's on two cores; Dask's time ≤ 1.3 times `crane sweep`'s.",
            "",
            "| sweep | runs | one core (s) | all cores (s) | all / one, throughput | Dask (s) "
            "| Dask / all cores, time |",
            "|---|---:|---:|---:|---:|---:|---:|",
            f"| {args.sweep.stem} | {runs} | {one:.2f} | {many:.2f} | {one / many:.2f} "
            f"| {dask:.2f} | {dask / many:.2f} |",
            "",
        ]
    )
    print(section)
    if args.write:
        write_section(HEADING, section)
    return 0


if __name__ == "__main__":
    sys.exit(main())
