"""Sweeps from Python: the shipped sweep in one process, as Dask tasks on a two-worker
LocalCluster, and as `crane sweep` writes it (CSV read with the csv module, Parquet with
pyarrow), row for row; the statistics against NumPy's; the results document against a fresh
run; and the errors a bad sweep or a bad part raises."""

from __future__ import annotations

import csv
import importlib.util
import math
import os
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np
import pytest
from conftest import ROOT, crane
from hypothesis import given, settings
from hypothesis import strategies as st

import crane_lagrange as cl

SHIPPED = ROOT / "sweeps" / "knuckle_boom_crane_payload_uncertainty.toml"
PENDULUM = ROOT / "scenarios" / "pendulum_moving_attachment_egeland_damping.toml"


def small_sweep(draws: int = 3) -> dict[str, Any]:
    """A quick sweep as a dict: two damping ratios, drawn initial swings."""
    return {
        "title": "pendulum damping",
        "scenario": str(PENDULUM),
        "seed": 5,
        "draws": draws,
        "vary": {
            "controller.gains.zeta": {"values": [0.1, 0.3]},
            "initial.q.theta": {"normal": [0.1, 0.02]},
        },
    }


@pytest.fixture(scope="module")
def shipped() -> cl.Sweep:
    # run from the repository's root with the path as the README gives it, so that the paths the
    # results document shows are the ones a user sees
    here = os.getcwd()
    os.chdir(ROOT)
    try:
        return cl.sweep(SHIPPED.relative_to(ROOT))
    finally:
        os.chdir(here)


def example() -> ModuleType:
    path = ROOT / "examples" / "python" / "dask_sweep.py"
    spec = importlib.util.spec_from_file_location("dask_sweep", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_shipped_sweep_as_dask_tasks_on_two_workers_is_the_one_process_sweep(shipped: cl.Sweep) -> None:
    from dask.distributed import Client, LocalCluster

    dask_sweep = example()
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            assert len(client.scheduler_info()["workers"]) == 2
            columns = dask_sweep.dask_sweep(SHIPPED, client)
    assert list(columns) == [c.name for c in shipped.columns]
    assert columns == shipped.values
    assert len(shipped) == cl.sweep_runs(SHIPPED) == 200


def test_batches_cover_the_runs_in_order() -> None:
    batches = example().batches
    for runs in [1, 7, 200]:
        for workers in [1, 2, 3]:
            parts = batches(runs, workers)
            assert [i for part in parts for i in part] == list(range(runs))


def read_cell(text: str, kind: str) -> Any:
    if text == "":
        return None
    if kind == "integer":
        return int(text)
    if kind == "number":
        return float(text)
    if kind == "flag":
        return {"true": True, "false": False}[text]
    return text


def test_the_cli_writes_the_same_rows_as_csv_and_parquet(shipped: cl.Sweep, tmp_path: Path) -> None:
    import pyarrow.parquet as pq

    crane("sweep", str(SHIPPED), "--out", str(tmp_path))
    with (tmp_path / f"{SHIPPED.stem}.csv").open(encoding="utf-8", newline="") as f:
        rows = list(csv.reader(f))
    names = [c.name for c in shipped.columns]
    assert rows[0] == names
    kinds = [c.kind for c in shipped.columns]
    from_csv = {name: [read_cell(row[k], kinds[k]) for row in rows[1:]] for k, name in enumerate(names)}
    assert from_csv == shipped.values
    table = pq.read_table(tmp_path / f"{SHIPPED.stem}.parquet")
    assert table.column_names == names
    assert table.to_pydict() == shipped.values
    assert table.schema.field("parameters.m").type == "double"
    assert table.schema.field("completed").type == "bool"


def test_statistics_are_numpy_quantiles_over_the_runs_with_a_value(shipped: cl.Sweep) -> None:
    checked = 0
    for column in shipped.description["columns"]:
        stats = column["statistics"]
        values = shipped.values[column["name"]]
        present = [v for v in values if v is not None]
        assert stats["count"] == len(present)
        if column["kind"] in ("number", "integer") and present:
            x = np.array(present, dtype=float)
            for key, q in [("p05", 0.05), ("median", 0.5), ("p95", 0.95)]:
                assert math.isclose(stats[key], float(np.quantile(x, q)), rel_tol=1e-12, abs_tol=1e-300), column
            assert (stats["min"], stats["max"]) == (x.min(), x.max())
            assert math.isclose(stats["mean"], float(x.mean()), rel_tol=1e-12)
            checked += 1
        if column["kind"] == "flag":
            assert stats["true_count"] == sum(bool(v) for v in present)
    assert checked > 20


def test_the_results_document_is_what_the_shipped_sweeps_give_now(shipped: cl.Sweep) -> None:
    document = (ROOT / "docs" / "sweep-results.md").read_text(encoding="utf-8")
    assert shipped.markdown in document, (
        "docs/sweep-results.md is stale: run cargo run --release --bin crane -- sweep sweeps/*.toml "
        "--markdown docs/sweep-results.md"
    )


def test_the_column_accessor_masks_what_a_run_does_not_give(shipped: cl.Sweep) -> None:
    settled = shipped.column("beta.settling_time")
    assert isinstance(settled, np.ma.MaskedArray)
    settled_count = int((~np.asarray(settled.mask, dtype=bool)).sum())
    assert settled_count == sum(v is not None for v in shipped.values["beta.settling_time"])
    assert 0 < settled_count < len(shipped)
    assert shipped.column("error") == [None] * len(shipped)
    with pytest.raises(KeyError, match="no column `nope`"):
        shipped.column("nope")


@settings(max_examples=8, deadline=None)
@given(st.integers(min_value=1, max_value=7), st.integers(min_value=1, max_value=3))
def test_parts_concatenate_to_the_whole(count: int, jobs: int) -> None:
    whole = cl.sweep(small_sweep(), jobs=jobs)
    parts = [cl.sweep(small_sweep(), shard=(i, count), jobs=1) for i in range(1, count + 1)]
    assert cl.concatenate(parts) == whole.values
    assert [p.description["first_run"] for p in parts] == [6 * (i - 1) // count for i in range(1, count + 1)]


def test_a_bad_sweep_or_part_raises_with_the_place() -> None:
    bad = small_sweep()
    bad["vary"]["initial.q.theta"] = {"uniform": [0.2, 0.1]}
    with pytest.raises(cl.CraneError, match=r"<sweep dict>:\d+:\d+: error: uniform needs low ≤ high"):
        cl.sweep(bad)
    with pytest.raises(cl.CraneError, match="1 ≤ i ≤ n"):
        cl.sweep(small_sweep(), shard=(0, 3))
    with pytest.raises(cl.CraneError, match="outside the sweep's 6 runs"):
        cl.sweep(small_sweep(), runs=range(4, 9))
    with pytest.raises(ValueError, match="step 1"):
        cl.sweep(small_sweep(), runs=range(0, 6, 2))
    with pytest.raises(cl.CraneError, match="jobs must be 1 or more"):
        cl.sweep(small_sweep(), jobs=0)
    with pytest.raises(cl.CraneError, match=r"not a regular file|No such file"):
        cl.sweep(ROOT / "sweeps" / "no_such_sweep.toml")


def test_a_run_its_draw_makes_invalid_is_a_row_saying_why() -> None:
    wild = small_sweep(draws=12)
    wild["vary"]["initial.q.theta"] = {"normal": [3.0, 0.3]}
    result = cl.sweep(wild)
    refused = [row for row in result.rows if abs(row["initial.q.theta"]) >= math.pi]
    assert refused, "some draws beyond pi"
    for row in refused:
        assert row["completed"] is False and "domain" in row["error"]
        assert row["theta.peak_abs"] is None
