"""The static torques of a gear: a lossless steady state with a unit input torque.

With the speeds fixed by the kinematics, the torques balance on every shaft of the clusters of input and
output: B_bar u + J_f^T lambda = 0, with u the unit input torque, the output torque and the torques of further
torque inputs (a power-split gear's motors), and lambda the reaction of each constraint row. An engaged
clutch's lambda is the torque it exerts on its shaft ``a`` (the opposite acts on ``b``).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from ..core.domains import Field
from ..core.elimination import reduced_row_echelon
from ..core.reduction import Cluster
from .kinematics import GearKinematics

OUTPUT = "@output"  # the key of the output torque among the clutch and torque input ids


def static_balance(
    kinematics: GearKinematics,
    clusters: Sequence[Cluster],
    input_state: int,
    output_state: int,
    reactions: Mapping[str, int],
    engaged: Iterable[str],
) -> dict[str, Any] | None:
    """The torques that balance a unit input torque on ``clusters`` (those of input and output).

    Parameters
    ----------
    kinematics : GearKinematics
        The gear's rows and field.
    clusters : sequence of Cluster
        The clusters of the input and the output.
    input_state, output_state : int
        The states of the input and the output shaft.
    reactions : mapping of str to int
        The further torque inputs that take part (id -> the state of their shaft).
    engaged : iterable of str
        The engaged clutches whose torques are wanted.

    Returns
    -------
    dict or None
        ``OUTPUT`` and each id of ``reactions`` and ``engaged`` -> its torque (None where the balance leaves it
        open); None when no balance exists.
    """
    F = kinematics.field
    states = sorted({s for c in clusters for s in c.states})
    row_of = {s: k for k, s in enumerate(states)}
    unknowns: list[str] = [OUTPUT, *reactions]
    columns: list[dict[int, Any]] = [{row_of[output_state]: F.one}]
    columns += [{row_of[state]: F.one} for state in reactions.values()]
    rows = sorted({r for c in clusters for r in c.rows})
    for r in rows:  # the reaction lambda_r of each constraint row
        unknowns.append(f"@row{r}")
        columns.append({row_of[s]: v for s, v in kinematics.rows[r].coefficients.items()})
    matrix = [[F.zero] * (len(columns) + 1) for _ in states]
    for j, column in enumerate(columns):
        for i, v in column.items():
            matrix[i][j] = v
    matrix[row_of[input_state]][-1] = -F.one
    solution = solve_unique(matrix, F)
    if solution is None:
        return None
    values = dict(zip(unknowns, solution, strict=True))
    out: dict[str, Any] = {OUTPUT: values[OUTPUT]}
    out.update({t: values[t] for t in reactions})
    row_of_label = {kinematics.rows[r].label: r for r in rows}
    for c in engaged:
        out[c] = values.get(f"@row{row_of_label[c]}") if c in row_of_label else None
    return out


def solve_unique(augmented: Sequence[Sequence[Any]], field: Field) -> list[Any] | None:
    """Solve the system [A | b] exactly in ``field``.

    Returns
    -------
    list or None
        None without a solution; else each unknown that every solution shares (None for the others).
    """
    n = len(augmented[0]) - 1
    reduced, pivots = reduced_row_echelon(augmented, field)
    if n in pivots:
        return None  # inconsistent: no static balance
    free = [j for j in range(n) if j not in pivots]
    out: list[Any] = [None] * n
    for i, p in enumerate(pivots):
        if all(not reduced[i][f] for f in free):
            out[p] = reduced[i][n]
    return out
