"""Sweeps, run as ``crane sweep`` runs them: many runs of one scenario or optimal-control problem
over values from a grid or drawn (seeded), one row per run (docs/sweeps.md). A part of a sweep
(``runs`` or ``shard``) holds exactly the rows the whole sweep holds for those runs, so parts
made anywhere, by Dask tasks or a cluster's jobs, concatenate to the whole."""

from __future__ import annotations

import json
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Union

import numpy as np

from . import _native

Source = Union[str, "os.PathLike[str]", Mapping[str, Any]]


@dataclass(frozen=True)
class Column:
    """A column of a sweep's table: its name (``parameters.m``, ``alpha.settling_time``,
    ``claim3.holds``), the kind of its values (``"integer"``, ``"number"``, ``"flag"`` or
    ``"text"``) and what it holds."""

    name: str
    kind: str
    doc: str


@dataclass(frozen=True)
class Sweep:
    """The rows of some runs of a sweep, column by column (``None`` where a run gives no value:
    it ended early, or never settled), what ``crane sweep`` writes beside them as JSON, and the
    markdown section of these runs."""

    columns: tuple[Column, ...]
    values: dict[str, list[Any]]
    description: dict[str, Any]
    markdown: str

    def __len__(self) -> int:
        return len(self.values["run"])

    @property
    def rows(self) -> list[dict[str, Any]]:
        """One dict per run, in run order, keyed by column name."""
        names = [c.name for c in self.columns]
        return [dict(zip(names, cells)) for cells in zip(*(self.values[n] for n in names))]

    def column(self, name: str) -> np.ma.MaskedArray[Any, Any] | list[str | None]:
        """A column as a NumPy masked array (masked where a run gives no value), or, for text,
        a list."""
        kind = next((c.kind for c in self.columns if c.name == name), None)
        if kind is None:
            raise KeyError(f"no column `{name}`; the columns are {', '.join(c.name for c in self.columns)}")
        cells = self.values[name]
        if kind == "text":
            return list(cells)
        dtype = {"integer": np.int64, "number": np.float64, "flag": np.bool_}[kind]
        mask = np.array([v is None for v in cells], dtype=bool)
        data: np.ndarray[Any, Any] = np.array([0 if v is None else v for v in cells], dtype=dtype)
        # numpy.ma has no type annotations
        return np.ma.MaskedArray(data, mask=mask)  # type: ignore[no-untyped-call]


def _arguments(source: Source) -> tuple[str, str | None]:
    if isinstance(source, Mapping):
        return "<sweep dict>", json.dumps(source, allow_nan=False)
    return os.fspath(source), None


def sweep_runs(source: Source) -> int:
    """The number of runs of a sweep file, or of a dict holding what one holds."""
    path, table = _arguments(source)
    return _native.sweep_runs(path, table)


def sweep(
    source: Source,
    *,
    runs: range | None = None,
    shard: tuple[int, int] | None = None,
    jobs: int | None = None,
) -> Sweep:
    """Runs a sweep file, or a dict holding what one holds (its scenario path relative to the
    working directory), on ``jobs`` threads (all cores by default) with the Python lock
    released: all its runs, the runs in ``runs`` (a range with step 1), or part ``shard`` =
    (i, n), 1 ≤ i ≤ n, of n contiguous parts. A bad sweep raises CraneError with the file, line
    and column; a run that ends early, or that its values make invalid, is a row saying why."""
    if runs is not None and shard is not None:
        raise ValueError("give runs or shard, not both")
    if runs is not None and runs.step != 1:
        raise ValueError(f"runs must be a range with step 1, not {runs}")
    path, table = _arguments(source)
    start, end = (runs.start, runs.stop) if runs is not None else (None, None)
    columns, description, markdown = _native.sweep(path, table, start, end, shard, jobs)
    return Sweep(
        columns=tuple(Column(name, kind, doc) for name, kind, doc, _ in columns),
        values={name: values for name, _, _, values in columns},
        description=json.loads(description),
        markdown=markdown,
    )


def concatenate(parts: Sequence[Sweep]) -> dict[str, list[Any]]:
    """The columns of parts of one sweep, in the order given: for parts in run order, the whole
    sweep's columns."""
    if not parts:
        raise ValueError("no parts to concatenate")
    names = [c.name for c in parts[0].columns]
    for part in parts[1:]:
        if [c.name for c in part.columns] != names:
            raise ValueError("the parts come from sweeps with different columns")
    return {name: [v for part in parts for v in part.values[name]] for name in names}
