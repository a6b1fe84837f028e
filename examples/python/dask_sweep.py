"""A sweep as Dask tasks on a cluster: each task a contiguous batch of runs, made in one call of
the Rust engine, so Dask's per-task overhead (about a millisecond on its distributed scheduler)
is spread over many runs. The batches, gathered in order, are exactly the rows the sweep gives in
one process: a run depends on its index and the sweep's seed alone.

    pip install ./crane-py "dask[distributed]"
    python3 examples/python/dask_sweep.py [SWEEP] [--workers 2] [--scheduler ADDRESS]

Without --scheduler it starts a LocalCluster of --workers processes, one thread each; with it,
it uses a running cluster (dask-scheduler and dask-worker on other machines, or dask-jobqueue on
Slurm) whose workers can read the sweep and its scenario at the same paths.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

import crane_lagrange as cl

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "sweeps" / "knuckle_boom_crane_payload_uncertainty.toml"


def batches(runs: int, workers: int, per_worker: int = 4) -> list[range]:
    """Contiguous batches of the runs: a few per worker, so a slow batch does not leave the others
    idle at the end, and each large enough to make Dask's overhead per task negligible."""
    count = max(1, min(runs, workers * per_worker))
    edges = [runs * k // count for k in range(count + 1)]
    return [range(a, b) for a, b in zip(edges, edges[1:]) if b > a]


def run_batch(sweep: str, runs: range) -> cl.Sweep:
    """One task: the runs of one batch, on the one thread Dask gives the task."""
    return cl.sweep(sweep, runs=runs, jobs=1)


def dask_sweep(sweep: str | Path, client: Any, per_worker: int = 4) -> dict[str, list[Any]]:
    """The whole sweep's columns, made as Dask tasks on the cluster behind `client`."""
    path = str(Path(sweep).resolve())
    workers = max(1, len(client.scheduler_info()["workers"]))
    parts = [
        client.submit(run_batch, path, runs, pure=False) for runs in batches(cl.sweep_runs(path), workers, per_worker)
    ]
    return cl.concatenate(client.gather(parts))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "sweep", nargs="?", default=str(SHIPPED), help="a sweep file (default: the shipped knuckle sweep)"
    )
    parser.add_argument("--workers", type=int, default=2, help="worker processes of the LocalCluster (default 2)")
    parser.add_argument("--scheduler", help="the address of a running Dask scheduler, instead of a LocalCluster")
    args = parser.parse_args()

    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    with client:
        start = time.perf_counter()
        columns = dask_sweep(args.sweep, client)
        seconds = time.perf_counter() - start
    runs = len(columns["run"])
    print(f"{runs} runs as Dask tasks in {seconds:.2f} s ({runs / seconds:.1f} runs/s)")
    completed = sum(bool(c) for c in columns["completed"])
    print(f"completed: {completed} of {runs}")
    for name in columns:
        if name.endswith(".holds"):
            held = sum(bool(v) for v in columns[name])
            print(f"{name}: holds in {held} of {runs} runs")


if __name__ == "__main__":
    main()
