#!/usr/bin/env python3
"""Runs crane_casadi.optimize (its docstring says how): `python3 build-tools/casadi/optimize.py --help`.

A launcher that CI, the Rust tests and the benchmarks call by path (see _launch.py)."""

from _launch import run

if __name__ == "__main__":
    run("optimize")
