"""What every launcher beside this file does: run the `main` of a module of crane_casadi, or
say in one line which dependency is missing and how to install it.

Python puts a script's folder first on the module path, so this file and the crane_casadi
package beside it are imported from the checkout whether or not the package is installed;
its dependencies must be installed."""

import importlib
import os
import sys


def run(module: str, extra: str = "") -> None:
    """Runs crane_casadi.`module`'s main and exits with its status."""
    try:
        main = importlib.import_module(f"crane_casadi.{module}").main
    except ModuleNotFoundError as missing:
        here = os.path.relpath(os.path.dirname(os.path.abspath(__file__)))
        suffix = f"[{extra}]" if extra else ""
        print(
            f"{sys.argv[0]}: the Python module `{missing.name}` is missing; install this package and its "
            f"dependencies with: python3 -m pip install -e '{here}{suffix}'",
            file=sys.stderr,
        )
        sys.exit(2)
    sys.exit(main())
