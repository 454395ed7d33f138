"""What a study computes at each point: the modes, DC gains of input/output pairs, entries of A, B, C, D."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from .parameters import StudyError

__all__ = ["DcGainOutput", "EntryOutput", "ModesOutput", "Output", "read_outputs"]

ENTRY_MATRICES = ("A", "B", "C", "D")


@dataclass(frozen=True)
class ModesOutput:
    """The vibration modes at each point (frequency, damping ratio, kind), as ``gearspace.analysis`` lists them."""

    name: str = "modes"


@dataclass(frozen=True)
class DcGainOutput:
    """The DC gain H(0) of one input/output pair (``gearspace.analysis.gains``): column ``dc_gain_<in>_<out>``.

    Attributes
    ----------
    input, output : str
        The ids of the input (a torque input or a slipping clutch) and of the output (a sensor).
    """

    input: str
    output: str

    @property
    def name(self) -> str:
        """The column's name."""
        return f"dc_gain_{self.input}_{self.output}"


@dataclass(frozen=True)
class EntryOutput:
    """One entry of A, B, C or D by its row and column labels: column ``A[row,column]``.

    Attributes
    ----------
    matrix : {"A", "B", "C", "D"}
        The matrix.
    row, column : str
        The labels of the entry's row and column (``model.A.rows``, ``model.A.cols``).
    """

    matrix: str
    row: str
    column: str

    @property
    def name(self) -> str:
        """The column's name."""
        return f"{self.matrix}[{self.row},{self.column}]"


Output = ModesOutput | DcGainOutput | EntryOutput


def read_outputs(
    specs: Sequence[str | Mapping[str, Any] | Output], labels: Mapping[str, tuple[tuple[str, ...], tuple[str, ...]]]
) -> tuple[Output, ...]:
    """Read and check the outputs of a study against the model's labels.

    Parameters
    ----------
    specs : sequence of str, dict or Output
        ``"modes"``, ``{"dc_gain": {"input": ..., "output": ...}}``, ``{"entry": {"matrix": "A", "row": ...,
        "column": ...}}``.
    labels : mapping of str to (rows, cols)
        The row and column labels of A, B, C and D.

    Returns
    -------
    tuple of Output

    Raises
    ------
    StudyError
        ``outputs[i]`` for an output that cannot be read or names nothing in the model; ``outputs`` when none.
    """
    if isinstance(specs, (str, Mapping)):
        specs = [specs]
    out: list[Output] = []
    inputs, outputs = labels["B"][1], labels["C"][0]
    for i, spec in enumerate(specs):
        f = f"outputs[{i}]"
        item: Output
        if isinstance(spec, (ModesOutput, DcGainOutput, EntryOutput)):
            item = spec
        elif spec == "modes":
            item = ModesOutput()
        elif isinstance(spec, Mapping) and len(spec) == 1 and "dc_gain" in spec:
            pair = spec["dc_gain"]
            if not isinstance(pair, Mapping) or set(pair) != {"input", "output"}:
                raise StudyError(f"{f}.dc_gain", f"a DC gain names its input and output, not {pair!r}")
            item = DcGainOutput(str(pair["input"]), str(pair["output"]))
        elif isinstance(spec, Mapping) and len(spec) == 1 and "entry" in spec:
            entry = spec["entry"]
            if not isinstance(entry, Mapping) or set(entry) != {"matrix", "row", "column"}:
                raise StudyError(f"{f}.entry", f"an entry names its matrix, row and column, not {entry!r}")
            item = EntryOutput(str(entry["matrix"]), str(entry["row"]), str(entry["column"]))
        else:
            raise StudyError(
                f, f"an output is 'modes', {{'dc_gain': {{'input', 'output'}}}} or {{'entry': {{...}}}}, not {spec!r}"
            )
        if isinstance(item, DcGainOutput):
            if item.input not in inputs:
                raise StudyError(f"{f}.dc_gain.input", f"the model has no input {item.input!r} ({_listed(inputs)})")
            if item.output not in outputs:
                raise StudyError(f"{f}.dc_gain.output", f"the model has no output {item.output!r} ({_listed(outputs)})")
        if isinstance(item, EntryOutput):
            if item.matrix not in ENTRY_MATRICES:
                raise StudyError(f"{f}.entry.matrix", f"the matrix is one of A, B, C, D, not {item.matrix!r}")
            rows, cols = labels[item.matrix]
            if item.row not in rows:
                raise StudyError(f"{f}.entry.row", f"{item.matrix} has no row {item.row!r} ({_listed(rows)})")
            if item.column not in cols:
                raise StudyError(f"{f}.entry.column", f"{item.matrix} has no column {item.column!r} ({_listed(cols)})")
        if any(o.name == item.name for o in out):
            raise StudyError(f, f"{item.name} is asked for twice")
        out.append(item)
    if not out:
        raise StudyError("outputs", "a study computes at least one output")
    return tuple(out)


def _listed(names: Sequence[str]) -> str:
    return ", ".join(names) if names else "none"
