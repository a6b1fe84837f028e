"""Euler-Lagrange crane models derived and checked in Rust, evaluated from Python.

Every model of the workspace's ``models/`` folder is compiled in: list them with
:func:`models`, build one with :class:`Model` (parameters overridden by name), or read any model
file at run time with :meth:`Model.from_file` (no compiler: its programs are evaluated from
tapes), and evaluate
M, C, G, their derivatives and the dynamics at one state (arrays of shape ``(n,)``) or at a
batch of states (shape ``(k, n)``), which runs on all cores with the Python lock released.
Bad arguments and results that are not numbers raise :class:`CraneError` with the message
the ``crane`` command line gives. :func:`simulate` runs a scenario and :func:`optimize` solves an
optimal-control problem, from a file or a dict, as ``crane simulate`` and ``crane optimize`` do;
:func:`sweep` runs a sweep's runs (or a part of them) on all cores, as ``crane sweep`` does.
"""

from ._native import CraneError, Model, models
from .runs import Optimum, Run, optimize, simulate
from .sweeps import Column, Sweep, concatenate, sweep, sweep_runs
from .types import Coordinate, Input, Parameter

__all__ = [
    "Column",
    "Coordinate",
    "CraneError",
    "Input",
    "Model",
    "Optimum",
    "Parameter",
    "Run",
    "Sweep",
    "concatenate",
    "models",
    "optimize",
    "simulate",
    "sweep",
    "sweep_runs",
]
