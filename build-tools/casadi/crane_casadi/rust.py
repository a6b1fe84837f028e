"""CasADi's fixture of a model against the generated code, through the `crane eval` command.

The second opinion on a model file that `crosscheck.py MODEL.toml` gives: at every sample of
the fixture it has just written, the generated code is evaluated by

    crane eval <model id> --q ... --qd ... --param NAME=VALUE ... [--u NAME=VALUE,...]

(`--u` for a model with inputs), and M, C, G, Mdot, T and V, and B and tau with inputs, are
compared with CasADi's entry by entry.

Tolerance: an entry agrees when |generated - CasADi| <= RELATIVE_TOLERANCE * s, s the largest
absolute entry of that quantity at that sample, on either side, and at least 1; the relative
difference reported is |generated - CasADi| / s. So near-zero entries are compared at the scale
of their matrix, where the rounding of a cancellation lives, and a quantity that is rounding
noise about 0 on both sides (an Mdot of a constant M) agrees. This is the rule of the Rust
fixture test, tests/tests/casadi.rs, which compares the committed fixtures at 1e-12.

The program: <repository>/target/release/crane (or $CARGO_TARGET_DIR/release/crane) if it
exists, else `cargo run --release --quiet --bin crane --` in the repository (which builds it).
"""

import json
import math
import os
import subprocess
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeAlias

# A parsed JSON value: a fixture, a sample, the output of `crane eval`.
Json: TypeAlias = Any

RELATIVE_TOLERANCE = 1e-9
# The least scale s of a quantity (see the module docstring): below it, differences are absolute.
SCALE_FLOOR = 1.0
QUANTITIES = ("M", "C", "G", "Mdot", "T", "V")
INPUT_QUANTITIES = ("B", "tau")
# Disagreeing entries listed in a report; the rest are counted.
LISTED = 12
GENERATE = "cargo run --release -p build-tools -- generate"
BUILD = "cargo build --release --bin crane"

# Runs a command (argv) and returns (exit status, stdout, stderr).
Runner = Callable[[Sequence[str]], tuple[int, str, str]]


@dataclass(frozen=True)
class Difference:
    """One entry of one quantity at one sample where the two derivations differ."""

    sample: int
    quantity: str
    entry: tuple[int, ...]  # () for a scalar, (i,) for a vector, (i, j) for a matrix
    casadi: float
    generated: float
    relative: float

    def describe(self) -> str:
        name = self.quantity + "".join(f"[{i}]" for i in self.entry)
        return (
            f"sample {self.sample}: {name}: CasADi {self.casadi!r}, generated code {self.generated!r} "
            f"(relative difference {self.relative:.2e})"
        )


@dataclass
class Comparison:
    """The verdict on all samples of one model."""

    samples: int = 0
    largest: float = 0.0  # the largest relative difference of any entry
    differences: list[Difference] = field(default_factory=list)  # entries beyond the tolerance
    mismatches: list[str] = field(default_factory=list)  # shapes or names that differ

    @property
    def agrees(self) -> bool:
        return not self.differences and not self.mismatches


def entries(value: Json) -> list[tuple[tuple[int, ...], float]] | None:
    """The (index, number) entries of a number, a list of numbers or a list of rows; None for
    anything else."""
    if isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        return [((), float(value))]
    if not isinstance(value, list):
        return None
    result: list[tuple[tuple[int, ...], float]] = []
    for i, item in enumerate(value):
        if isinstance(item, list):
            if not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in item):
                return None
            result.extend(((i, j), float(x)) for j, x in enumerate(item))
        elif isinstance(item, (int, float)) and not isinstance(item, bool):
            result.append(((i,), float(item)))
        else:
            return None
    return result


def shape(value: Json) -> str:
    """The shape of a number, vector or list of rows, as a report writes it."""
    if not isinstance(value, list):
        return "a number"
    if value and all(isinstance(row, list) for row in value):
        return f"{len(value)}x{len(value[0])}" if len({len(row) for row in value}) == 1 else "ragged rows"
    return f"a vector of {len(value)}"


def compare_quantity(
    number: int, quantity: str, casadi: Json, generated: Json, tolerance: float = RELATIVE_TOLERANCE
) -> tuple[float, list[Difference], str | None]:
    """(largest relative difference, the entries beyond tolerance, a shape mismatch or None) of
    one quantity at sample `number`."""
    ours, theirs = entries(casadi), entries(generated)
    if (
        ours is None
        or theirs is None
        or [i for i, _ in ours] != [i for i, _ in theirs]
        or (isinstance(casadi, list) != isinstance(generated, list))
    ):
        return (
            0.0,
            [],
            (
                f"sample {number}: {quantity} is {shape(casadi)} in CasADi's fixture but "
                f"{shape(generated)} from the generated code"
            ),
        )
    scale = max((abs(x) for _, x in ours + theirs if math.isfinite(x)), default=0.0)
    scale = max(scale, SCALE_FLOOR)
    largest, differences = 0.0, []
    for (index, a), (_, b) in zip(ours, theirs, strict=True):
        finite = math.isfinite(a) and math.isfinite(b)
        relative = abs(b - a) / scale if finite else (0.0 if a == b else math.inf)
        largest = max(largest, relative)
        if not relative <= tolerance:
            differences.append(Difference(number, quantity, index, a, b, relative))
    return largest, differences, None


def compare(
    fixture: dict[str, Json], evaluations: Sequence[dict[str, Json]], tolerance: float = RELATIVE_TOLERANCE
) -> Comparison:
    """CasADi's fixture against the generated code's `crane eval` output at each of its samples
    (evaluations[k] is the output at fixture["samples"][k])."""
    result = Comparison(samples=len(fixture["samples"]))
    if len(evaluations) != len(fixture["samples"]):
        result.mismatches.append(f"{len(evaluations)} evaluations for {len(fixture['samples'])} samples")
        return result
    quantities = QUANTITIES + (INPUT_QUANTITIES if fixture["inputs"] else ())
    for number, (sample, generated) in enumerate(zip(fixture["samples"], evaluations, strict=True)):
        for key, what in (("coordinates", "coordinates"), ("inputs", "inputs")):
            if key in generated and generated[key] != fixture[key]:
                result.mismatches.append(
                    f"sample {number}: the generated code has the {what} "
                    f"{generated[key]}, CasADi's fixture {fixture[key]}"
                )
        for quantity in quantities:
            if quantity not in generated:
                result.mismatches.append(f"sample {number}: the generated code gave no {quantity}")
                continue
            largest, differences, mismatch = compare_quantity(
                number, quantity, sample[quantity], generated[quantity], tolerance
            )
            result.largest = max(result.largest, largest)
            result.differences += differences
            if mismatch:
                result.mismatches.append(mismatch)
    return result


def report(display: str, comparison: Comparison) -> list[str]:
    """The lines that tell the verdict: one line when the derivations agree."""
    if comparison.agrees:
        return [
            f"{display}: CasADi and the generated code agree at {comparison.samples} samples "
            f"(largest relative difference {comparison.largest:.1e})"
        ]
    bad = {d.sample for d in comparison.differences}
    quantities = sorted({d.quantity for d in comparison.differences})
    lines = []
    if comparison.differences:
        lines.append(
            f"{display}: CasADi and the generated code DISAGREE in {', '.join(quantities)} at "
            f"{len(bad)} of {comparison.samples} samples (largest relative difference "
            f"{comparison.largest:.2e}, tolerance {RELATIVE_TOLERANCE:g}):"
        )
    else:
        lines.append(f"{display}: CasADi and the generated code cannot be compared:")
    problems = comparison.mismatches + [d.describe() for d in comparison.differences]
    lines += [f"  {problem}" for problem in problems[:LISTED]]
    if len(problems) > LISTED:
        lines.append(f"  ... and {len(problems) - LISTED} more")
    return lines


# -- running `crane eval` ----------------------------------------------------------


def number_text(x: float) -> str:
    """A number as `crane eval` reads it back exactly (repr round-trips)."""
    return repr(float(x))


def eval_arguments(model_id: str, sample: dict[str, Json], inputs: Sequence[str]) -> list[str]:
    """The arguments of `crane eval` at one sample of a fixture."""
    arguments = [
        "eval",
        model_id,
        "--q",
        ",".join(map(number_text, sample["q"])),
        "--qd",
        ",".join(map(number_text, sample["qd"])),
    ]
    for name, value in sample["params"].items():
        arguments += ["--param", f"{name}={number_text(value)}"]
    if inputs:
        arguments += ["--u", ",".join(f"{name}={number_text(u)}" for name, u in zip(inputs, sample["u"], strict=True))]
    return arguments


def run(command: Sequence[str], cwd: Path) -> tuple[int, str, str]:
    done = subprocess.run(list(command), capture_output=True, text=True, cwd=cwd, check=False)
    return done.returncode, done.stdout, done.stderr


class UnknownModel(Exception):
    """The generated code has no model of that id."""


class CraneFailed(Exception):
    """`crane eval` could not be run or failed; the text says why."""


class Crane:
    """The `crane` program of a repository: the built binary, else `cargo run`.

    After a `cargo run` has built it, the binary is used directly."""

    def __init__(self, root: Path, runner: Runner | None = None, binary: Path | None = None) -> None:
        """`binary`: the program to run, which must exist (crosscheck.py --crane); without it, the
        repository's."""
        self.root = root
        self.runner = runner or (lambda command: run(command, root))
        target = Path(os.environ.get("CARGO_TARGET_DIR") or root / "target")
        self.binary = binary or (
            (target if target.is_absolute() else root / target)
            / "release"
            / ("crane.exe" if os.name == "nt" else "crane")
        )
        self.cargo = [os.environ.get("CARGO", "cargo"), "run", "--release", "--quiet", "--bin", "crane", "--"]
        self.built = binary is not None or self.binary.is_file()
        self._told = False

    def command(self) -> list[str]:
        return [str(self.binary)] if self.built else list(self.cargo)

    def shown(self) -> str:
        """The program as messages name it."""
        if not self.built:
            return " ".join(self.cargo[:-1])
        try:
            return self.binary.relative_to(self.root).as_posix()
        except ValueError:
            return str(self.binary)

    def eval(self, arguments: Sequence[str]) -> dict[str, Json]:
        command = [*self.command(), *arguments]
        if not self.built and not self._told:
            print(
                f"note: running {self.shown()}, since there is no {self.binary} (the first run builds it)",
                file=sys.stderr,
            )
            self._told = True
        try:
            status, stdout, stderr = self.runner(command)
        except OSError as e:
            raise CraneFailed(f"cannot run `{command[0]}`: {e}") from None
        if not self.built and self.binary.is_file():
            self.built = True
        if status != 0:
            lines = [line.strip() for line in stderr.splitlines() if line.strip()]
            message = next(
                (line for line in lines if line.startswith("error")), lines[-1] if lines else f"exit status {status}"
            )
            if "unknown model" in stderr:
                raise UnknownModel(message)
            raise CraneFailed(f"`{' '.join(command)}` failed: {message}")
        try:
            value = json.loads(stdout)
        except json.JSONDecodeError as e:
            raise CraneFailed(f"`{' '.join(command)}` printed no JSON object ({e})") from None
        if not isinstance(value, dict):
            raise CraneFailed(f"`{' '.join(command)}` printed no JSON object")
        result: dict[str, Json] = value
        return result

    def stale_note(self, model_id: str) -> str | None:
        """A note if the binary is older than the model's generated code."""
        generated = self.root / "crane-models" / "src" / "generated" / f"{model_id}.rs"
        if self.built and generated.is_file() and self.binary.stat().st_mtime < generated.stat().st_mtime:
            return (
                f"note: {self.shown()} is older than {generated.relative_to(self.root).as_posix()}; "
                f"if they disagree, rebuild it with `{BUILD}` first"
            )
        return None


def second_opinion(path: Path, display: str, fixture: dict[str, Json], crane: Crane) -> int:
    """Compares a fixture with the generated code and prints the verdict; the exit status
    (0 agree, 1 disagree or not comparable)."""
    model_id = fixture["model"]
    note = crane.stale_note(model_id)
    if note:
        print(note, file=sys.stderr)
    evaluations = []
    for number, sample in enumerate(fixture["samples"]):
        try:
            evaluations.append(crane.eval(eval_arguments(model_id, sample, fixture["inputs"])))
        except UnknownModel:
            generated = crane.root / "crane-models" / "src" / "generated" / f"{model_id}.rs"
            if generated.is_file() and crane.built:
                hint = f"{crane.shown()} was built before it was generated: rebuild it with `{BUILD}`"
            elif path.resolve().parent != (crane.root / "models").resolve():
                hint = (
                    f"the generator reads models/*.toml only: copy the file to models/{model_id}.toml, "
                    f"then run `{GENERATE}`"
                )
            else:
                hint = f"run `{GENERATE}` first"
            print(
                f"{display}: the generated code has no model `{model_id}` yet, so there is nothing to "
                f"compare CasADi's fixture with; {hint}",
                file=sys.stderr,
            )
            return 1
        except CraneFailed as e:
            print(f"{display}: cannot evaluate the generated code at sample {number}: {e}", file=sys.stderr)
            return 1
    comparison = compare(fixture, evaluations)
    lines = report(display, comparison)
    print("\n".join(lines), file=sys.stdout if comparison.agrees else sys.stderr)
    return 0 if comparison.agrees else 1
