#!/usr/bin/env python3
"""Runs crane_casadi.crosscheck (its docstring says how): `python3 build-tools/casadi/crosscheck.py --help`.

This file is a launcher that CI, the Rust tests and the benchmarks call by path. Python puts
its folder first on the module path, so the crane_casadi package beside it is imported from
the checkout whether or not it is installed; its dependencies must be installed."""

import os
import sys

try:
    from crane_casadi.crosscheck import main
except ModuleNotFoundError as missing:
    here = os.path.relpath(os.path.dirname(os.path.abspath(__file__)))
    print(
        f"{sys.argv[0]}: the Python module `{missing.name}` is missing; install this package and its "
        f"dependencies with: python3 -m pip install -e '{here}'",
        file=sys.stderr,
    )
    sys.exit(2)

if __name__ == "__main__":
    sys.exit(main())
