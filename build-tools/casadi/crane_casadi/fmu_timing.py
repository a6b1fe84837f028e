"""The cost of calling an FMU's model-exchange right-hand side through FMPy's C interface
(ctypes), beside the cost of a call that does nothing: `python3 -m crane_casadi.fmu_timing
[MODEL ...]` builds each model's FMU with `crane fmu`, and prints µs per
`fmi2SetContinuousStates` + `fmi2GetDerivatives` pair and per `fmi2SetTime`, the medians of
alternating rounds. The right-hand side itself, called from C, is timed against the Rust in
`cargo bench -p crane-tests --bench c_export`; the difference is FMPy's overhead."""

from __future__ import annotations

import argparse
import ctypes
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model

from crane_casadi import crosscheck

CRANE = [os.environ.get("CARGO", "cargo"), "run", "--release", "--quiet", "--bin", "crane", "--"]
CALLS = 2000
ROUNDS = 21


def time_fmu(model_id: str, out: Path) -> tuple[float, float]:
    """(µs per state-and-derivatives pair, µs per fmi2SetTime) through FMPy."""
    fmu = out / f"{model_id}.fmu"
    subprocess.run(
        [*CRANE, "fmu", model_id, "--out", str(fmu)], cwd=crosscheck.ROOT, check=True, stdout=subprocess.DEVNULL
    )
    description = read_model_description(str(fmu))
    unzipped = extract(str(fmu), unzipdir=str(out / model_id))
    instance = FMU2Model(
        guid=description.guid,
        unzipDirectory=unzipped,
        modelIdentifier=description.modelExchange.modelIdentifier,
        instanceName="timing",
    )
    instance.instantiate()
    instance.setupExperiment(startTime=0.0)
    instance.enterInitializationMode()
    instance.exitInitializationMode()
    instance.enterContinuousTimeMode()
    states = description.numberOfContinuousStates
    x = (ctypes.c_double * states)()
    dx = (ctypes.c_double * states)()
    instance.getContinuousStates(x, states)
    pair, empty = [], []
    for _ in range(ROUNDS):
        start = time.perf_counter()
        for _ in range(CALLS):
            instance.setContinuousStates(x, states)
            instance.getDerivatives(dx, states)
        pair.append((time.perf_counter() - start) / CALLS * 1e6)
        start = time.perf_counter()
        for _ in range(CALLS):
            instance.setTime(0.0)
        empty.append((time.perf_counter() - start) / CALLS * 1e6)
    instance.terminate()
    instance.freeInstance()
    pair.sort()
    empty.sort()
    return pair[ROUNDS // 2], empty[ROUNDS // 2]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("models", nargs="*", default=["overhead_crane_3d", "knuckle_boom_crane"])
    args = parser.parse_args(argv)
    print("| model | SetContinuousStates + GetDerivatives (µs) | SetTime (µs) |\n|---|---:|---:|")
    with tempfile.TemporaryDirectory() as directory:
        for model_id in args.models:
            pair, empty = time_fmu(model_id, Path(directory))
            print(f"| {model_id} | {pair:.2f} | {empty:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
