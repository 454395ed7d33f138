"""The kinematics of a gear in one exact field: its rows of J_f, their rigid clusters and J_x.

The rows come from the engine (:func:`gearspace.core.assembly.constraint_rows`) and are reduced by the engine's
one reduction (:func:`gearspace.core.reduction.field_kinematics`, J_x^T in reduced row echelon form), in one of
two fields: ``QQ`` at the teeth counts' values, and ``QQ(teeth)`` on FLINT polynomials when teeth are symbols.
The rows of grounds, spur gears, planetary sets and flexible shafts are the same in every gear; only the
engaged clutches' rows change, so :class:`SharedRows` converts the former once.

Ratios are steady-state quantities, so a flexible shaft turns both its ends at one speed here (a row
w_a - w_b = 0); inertias, dampings and stiffnesses do not enter.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import sympy
from sympy.polys.domains import QQ

from ..core.arithmetic import Arithmetic, NumericArithmetic, SymbolicArithmetic
from ..core.assembly import Constraint, constraint_rows
from ..core.domains import Field, RationalField, RationalFunctionField
from ..core.reduction import Cluster, Redundancy, field_kinematics
from ..core.topology import Clutch, FlexibleShaft, Topology, with_engagement


@dataclass(frozen=True)
class SharedRows:
    """The rows every gear shares, in one exact field, and how that field's results become sympy.

    Attributes
    ----------
    field : Field
        ``QQ`` (a :class:`~gearspace.core.domains.RationalField` of QQ elements) or ``QQ(teeth)`` (a
        :class:`~gearspace.core.domains.RationalFunctionField`).
    to_sympy : callable
        A field element as a sympy expression (a Rational, or a factored rational function of the teeth).
    rows : tuple of Constraint
        Grounds, spur gears, planetary sets, then flexible shafts (both ends at one speed), over the states of
        the analysis.
    """

    field: Field
    to_sympy: Callable[[Any], sympy.Expr]
    rows: tuple[Constraint, ...]


def numeric_rows(
    topology: Topology, index: Mapping[str, int], values: Mapping[str, sympy.Rational | None]
) -> SharedRows:
    """The shared rows in ``QQ``, at the symbols' ``values`` (every teeth count must have one)."""
    field = RationalField(sympy_elements=False)  # the rows' QQ elements as they are
    return SharedRows(field, QQ.to_sympy, _shared_rows(topology, index, NumericArithmetic(dict(values)), field))


def symbolic_rows(topology: Topology, index: Mapping[str, int], teeth: Iterable[str]) -> SharedRows:
    """The shared rows in ``QQ(teeth)``: rational functions of the teeth symbols on FLINT polynomials."""
    field = RationalFunctionField(sympy.Symbol(name) for name in teeth)
    return SharedRows(field, field.back, _shared_rows(topology, index, SymbolicArithmetic(), field))


def _shared_rows(topology: Topology, index: Mapping[str, int], ar: Arithmetic, field: Field) -> tuple[Constraint, ...]:
    states = dict(index)
    rows = [
        Constraint(r.label, r.component, {s: field.to(v) for s, v in r.coefficients.items()})
        for r in constraint_rows(with_engagement(topology, ()), ar, states)
    ]
    for fs in topology.of_type(FlexibleShaft):  # steady state: both ends turn at one speed
        rows.append(Constraint(fs.id, fs.id, {states[fs.a]: field.one, states[fs.b]: -field.one}))
    return tuple(rows)


class GearKinematics:
    """One gear's kinematics in one field.

    Attributes
    ----------
    shared : SharedRows
        The field and the rows every gear has.
    field : Field
        ``shared.field``.
    rows : list of Constraint
        The shared rows, then one per engaged clutch (w_a - w_b = 0), in the order of ``clutches``.
    clusters : list of Cluster
        The rigid clusters of the rows, each with its free states (``coordinates``).
    cluster_of : dict of int to Cluster
        The cluster of each state.
    jx : dict of int to dict of int to element
        J_x by state: the speed of a state over the coordinate states (no entry, or an empty one: it stands).
    redundancies : list of Redundancy
        The rows implied by earlier ones (more elements engaged than needed).
    """

    def __init__(
        self,
        shared: SharedRows,
        clutches: Sequence[Clutch],
        engaged: Iterable[str],
        index: Mapping[str, int],
        n_states: int,
    ) -> None:
        F = shared.field
        on = set(engaged)
        self.shared = shared
        self.field = F
        self.rows: list[Constraint] = [
            *shared.rows,
            *(Constraint(c.id, c.id, {index[c.a]: F.one, index[c.b]: -F.one}) for c in clutches if c.id in on),
        ]
        reduced = field_kinematics(n_states, self.rows, F)
        self.clusters: list[Cluster] = reduced.clusters
        self.cluster_of = {s: c for c in self.clusters for s in c.states}
        self.jx: dict[int, dict[int, Any]] = {}
        for (state, coordinate), value in reduced.J_x.items():
            self.jx.setdefault(state, {})[coordinate] = value
        self.redundancies: list[Redundancy] = reduced.redundancies

    @property
    def coordinates(self) -> list[int]:
        """The free states of every cluster, ascending."""
        return sorted(s for c in self.clusters for s in c.coordinates)
