"""Type stubs of the native module; the API is documented in crane_lagrange's docstrings."""

import os
from typing import Any, final

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .types import Coordinate, Input, Parameter

__all__ = ["CraneError", "Model", "models", "optimize", "simulate", "sweep", "sweep_runs"]

_Array = NDArray[np.float64]

class CraneError(ValueError):
    """A bad argument or a result that is not a number, with the message the `crane` CLI gives."""

def models() -> list[str]:
    """The id of every model, in order."""

def simulate(source: str, table: str | None = None) -> tuple[dict[str, _Array], str]:
    """A scenario file at `source`, or the table `table` (JSON text) shown as `source`: its
    trajectory's arrays and its summary's JSON text."""

def optimize(source: str, table: str | None = None) -> tuple[dict[str, _Array], str]:
    """As simulate, for an optimal-control problem."""

def sweep_runs(source: str, table: str | None = None) -> int:
    """The number of runs of the sweep file at `source`, or of the table `table` (JSON text)."""

def sweep(
    source: str,
    table: str | None = None,
    start: int | None = None,
    end: int | None = None,
    shard: tuple[int, int] | None = None,
    jobs: int | None = None,
) -> tuple[list[tuple[str, str, str, list[Any]]], str, str]:
    """Runs start..end (or part shard = (i, n)) of a sweep: its columns as (name, kind, doc,
    values), its description's JSON text and its markdown section."""

@final
class Model:
    """A model with its parameters bound: generated and compiled in, or read from a file."""

    def __new__(cls, id: str, **parameters: float) -> Model: ...
    @staticmethod
    def from_file(path: str | os.PathLike[str], **parameters: float) -> Model:
        """The model of the file at `path`, run through the pipeline now and evaluated from its
        programs without a compiler; a bad file raises CraneError with its line and column."""

    def with_parameters(self, **parameters: float) -> Model:
        """The same model with the parameters given by name changed."""

    @property
    def id(self) -> str: ...
    @property
    def title(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def file(self) -> str | None:
        """The model file read at run time (`from_file`), or None for a compiled model."""

    @property
    def coordinates(self) -> list[Coordinate]: ...
    @property
    def parameters(self) -> list[Parameter]: ...
    @property
    def inputs(self) -> list[Input]: ...
    @property
    def parameter_values(self) -> dict[str, float]: ...
    def mass_matrix(self, q: ArrayLike) -> _Array:
        """M(q)."""

    def coriolis_matrix(self, q: ArrayLike, qd: ArrayLike) -> _Array:
        """C(q, qd), the Christoffel form: Mdot - 2C is skew-symmetric."""

    def gravity_vector(self, q: ArrayLike) -> _Array:
        """G(q) = dV/dq."""

    def mass_coriolis_gravity(self, q: ArrayLike, qd: ArrayLike) -> tuple[_Array, _Array, _Array]:
        """(M, C, G) in one pass, sharing their subexpressions."""

    def mass_matrix_dot(self, q: ArrayLike, qd: ArrayLike) -> _Array:
        """Mdot(q, qd)."""

    def kinetic_energy(self, q: ArrayLike, qd: ArrayLike) -> float | _Array:
        """T(q, qd): a float for one state, an array of k for k states."""

    def potential_energy(self, q: ArrayLike) -> float | _Array:
        """V(q): a float for one state, an array of k for k states."""

    def input_matrix(self, q: ArrayLike) -> _Array:
        """B(q), n x m."""

    def generalized_forces(self, q: ArrayLike, qd: ArrayLike, u: ArrayLike | None = None) -> _Array:
        """tau(q, qd, u) = B(q) u + Q(q, qd) - dD/dqd; u defaults to zeros."""

    def inverse_dynamics(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> _Array:
        """M(q) qdd + C(q, qd) qd + G(q)."""

    def inverse_dynamics_derivatives(
        self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike
    ) -> tuple[_Array, _Array, _Array]:
        """(ID, dID/dq, dID/dqd) of the inverse dynamics ID = M qdd + C qd + G."""

    def forward_dynamics(self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike) -> _Array:
        """qdd = M^-1 (tau - C qd - G) under generalized forces tau."""

    def forward_dynamics_from_inputs(self, q: ArrayLike, qd: ArrayLike, u: ArrayLike | None = None) -> _Array:
        """qdd under the inputs u; u defaults to zeros."""

    def forward_dynamics_derivatives(
        self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike
    ) -> tuple[_Array, _Array, _Array, _Array]:
        """(qdd, dqdd/dq, dqdd/dqd, dqdd/dtau = M^-1) under generalized forces tau."""

    def linearize(self, q: ArrayLike, qd: ArrayLike | None = None, u: ArrayLike | None = None) -> tuple[_Array, _Array]:
        """(A, B) of xdot = f(x, u), x = (q, qd), at (q, qd, u); qd and u default to zeros."""
