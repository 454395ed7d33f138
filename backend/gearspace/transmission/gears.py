"""One gear of a shift table: its status, ratio, speeds, slip speeds, element torques and warnings.

They come from the gear's kinematics over ``QQ`` (every teeth count has a value) and over ``QQ(teeth)`` (teeth
are symbols).

The rigid shafts are ordered input, output, the table's ``shafts``, then the drawing's order, so the reduced
row echelon form picks the input (and then the output) as free coordinates whenever they can be: a gear's
speeds are per unit input speed, a power-split gear's speeds are functions of the input and output speeds
(its lever relation).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import Any

import sympy

from ..core.assembly import order_states
from ..core.build import teeth_symbols
from ..core.diagnostics import Code, Diagnostic, pointer, quote_ids, warning
from ..core.domains import RationalFunctionField
from ..core.parse import symbol_values
from ..core.topology import Clutch, Topology, TorqueInput
from .kinematics import GearKinematics, SharedRows, numeric_rows, symbolic_rows
from .results import GearResult, GearSource, Quantity, SpeedRelation, Status
from .torques import OUTPUT, static_balance


class GearAnalyzer:
    """What every gear of one transmission shares, and the analysis of one gear (:meth:`gear`).

    The shared part: the states in their order and the shared rows in each field.

    Parameters
    ----------
    topology : Topology
        The drivetrain.
    input, output : str
        The rigid shafts the drive enters and leaves.
    shafts : sequence of str
        The table's further shafts whose speeds are reported.
    """

    def __init__(self, topology: Topology, input: str, output: str, shafts: Sequence[str]) -> None:
        self.topology = topology
        self.input, self.output = input, output
        self.rows = tuple(dict.fromkeys([input, output, *shafts]))
        rigid = [s.id for s in order_states(topology) if s.kind == "speed"]
        self.order = list(dict.fromkeys([*self.rows, *rigid]))
        self.index = {sid: i for i, sid in enumerate(self.order)}
        self.clutches = topology.of_type(Clutch)
        self.component_index = {c.id: i for i, c in enumerate(topology.components)}
        self.warnings: list[Diagnostic] = []
        values = symbol_values(topology)
        teeth = sorted(teeth_symbols(topology))
        self.numeric = (
            numeric_rows(topology, self.index, values) if all(values.get(t) is not None for t in teeth) else None
        )
        self.symbolic = symbolic_rows(topology, self.index, teeth) if teeth else None

    def divide(self, a: sympy.Expr, b: sympy.Expr) -> sympy.Expr:
        """Divide two symbolic results in the teeth's field (FLINT: sympy's factor is 100x slower).

        Parameters
        ----------
        a, b : sympy.Expr
            Rational functions of the teeth symbols; ``b`` nonzero.

        Returns
        -------
        sympy.Expr
            ``a / b``, its numerator and denominator factored.
        """
        assert self.symbolic is not None
        F = self.symbolic.field
        assert isinstance(F, RationalFunctionField)
        return F.back(F.to(a) / F.to(b))

    def kinematics(self, engaged: tuple[str, ...], shared: SharedRows) -> GearKinematics:
        """The kinematics of the gear ``engaged`` in the field of ``shared``."""
        return GearKinematics(shared, self.clutches, engaged, self.index, len(self.order))

    def gear(self, name: str, engaged: tuple[str, ...], source: GearSource) -> GearResult:
        """The analysis of one gear: the clutches ``engaged`` engaged, every other one open."""
        num = self.kinematics(engaged, self.numeric) if self.numeric is not None else None
        sym = self.kinematics(engaged, self.symbolic) if self.symbolic is not None else None
        lead = num if num is not None else sym
        assert lead is not None
        warnings = self.redundancy_warnings(lead, name)
        if num is not None and sym is not None and num.coordinates != sym.coordinates:
            warnings.append(
                warning(
                    Code.VALUE_DEPENDENT_STRUCTURE,
                    f"In gear '{name}' the teeth values make the constraints dependent where general values of the "
                    "symbols do not: the symbolic results do not hold at these values and are left out.",
                    sorted({r.component for r in num.rows}),
                )
            )
            sym = None
        evaluated = [GearEvaluation(self, k) for k in (num, sym) if k is not None]
        main = evaluated[0]
        status = main.status
        numeric = main if num is not None else None
        symbolic = evaluated[-1] if sym is not None else None

        def quantity(pick: Callable[[GearEvaluation], Any]) -> Quantity | None:
            exact = pick(numeric) if numeric is not None else None
            function = pick(symbolic) if symbolic is not None else None
            if (numeric is not None and exact is None) or (numeric is None and function is None):
                return None
            return Quantity(
                None if exact is None else numeric.kinematics.shared.to_sympy(exact),  # type: ignore[union-attr]
                None if function is None else symbolic.kinematics.shared.to_sympy(function),  # type: ignore[union-attr]
            )

        def speed(row: str, coordinate: int) -> Callable[[GearEvaluation], Any]:
            return lambda e: e.kinematics.jx.get(self.index[row], {}).get(coordinate, e.kinematics.field.zero)

        def slip(clutch: Clutch) -> Callable[[GearEvaluation], Any]:
            return lambda e: e.slip(clutch)

        ratio = quantity(lambda e: e.ratio) if status == "gear" else None
        speeds = None
        if main.dof and main.speed_coordinates:
            entries = tuple(
                tuple(quantity(speed(r, c)) or Quantity(None, None) for c in main.speed_coordinates) for r in self.rows
            )
            speeds = SpeedRelation(self.rows, tuple(self.order[c] for c in main.speed_coordinates), entries)
        engaged_set = set(engaged)
        slips = {c.id: quantity(slip(c)) for c in self.clutches if c.id not in engaged_set}
        solutions = {id(e): e.torques(engaged) for e in evaluated}
        element_torques: dict[str, Quantity | None] = {c: None for c in engaged}
        output_torque = None
        reactions: dict[str, Quantity | None] = {}
        if solutions[id(main)] is not None:

            def torque(key: str) -> Quantity | None:
                return quantity(lambda e: (solutions[id(e)] or {}).get(key))

            element_torques = {c: torque(c) for c in engaged}
            output_torque = torque(OUTPUT)
            reactions = {t: torque(t) for t in main.reaction_inputs}
            undetermined = [c for c, q in element_torques.items() if q is None]
            if undetermined:
                warnings.append(
                    warning(
                        Code.INDETERMINATE_TORQUES,
                        f"In gear '{name}' the torques of {quote_ids(undetermined)} are not determined by the balance "
                        "of torques (more elements hold the shafts than needed); they depend on the elements' "
                        "compliance, which a rigid model does not have.",
                        undetermined,
                    )
                )
        if status == "locked":
            held = [end for end, i in (("input", main.i_in), ("output", main.i_out)) if not main.kinematics.jx.get(i)]
            shafts = [self.order[main.i_in] if end == "input" else self.order[main.i_out] for end in held]
            warnings.append(
                warning(
                    Code.LOCKED_SHAFTS,
                    f"In gear '{name}' the {' and the '.join(held)} cannot turn ({quote_ids(shafts)}): the engaged "
                    "elements lock the transmission.",
                    [*shafts, *engaged],
                )
            )
        return GearResult(
            name,
            tuple(engaged),
            source,
            main.dof,
            status,
            ratio,
            speeds,
            slips,
            element_torques,
            output_torque,
            reactions,
            tuple(warnings),
        )

    def redundancy_warnings(self, kinematics: GearKinematics, name: str) -> list[Diagnostic]:
        """A ``redundant_constraint`` warning per row that earlier rows imply."""
        out = []
        for red in kinematics.redundancies:
            row = kinematics.rows[red.row].component
            others = list(dict.fromkeys(kinematics.rows[r].component for r in red.implied_by))
            out.append(
                warning(
                    Code.REDUNDANT_CONSTRAINT,
                    f"In gear '{name}' the constraint of '{row}' already follows from {quote_ids(others)}: "
                    "more elements are engaged than the gear needs.",
                    list(dict.fromkeys([row, *others])),
                    pointer("components", self.component_index[row]) if row in self.component_index else "",
                )
            )
        return out


class GearEvaluation:
    """Status, ratio, slips and torques of one gear in one field.

    Parameters
    ----------
    analyzer : GearAnalyzer
        The transmission's shared data.
    kinematics : GearKinematics
        The gear's kinematics in the field.
    """

    def __init__(self, analyzer: GearAnalyzer, kinematics: GearKinematics) -> None:
        self.analyzer = analyzer
        self.kinematics = k = kinematics
        i_in, i_out = analyzer.index[analyzer.input], analyzer.index[analyzer.output]
        self.i_in, self.i_out = i_in, i_out
        clusters = {id(k.cluster_of[i]): k.cluster_of[i] for i in (i_in, i_out)}
        self.clusters = list(clusters.values())
        self.dof = sum(len(c.coordinates) for c in self.clusters)
        row_clusters = {id(k.cluster_of[analyzer.index[r]]): k.cluster_of[analyzer.index[r]] for r in analyzer.rows}
        self.speed_coordinates = sorted(s for c in row_clusters.values() for s in c.coordinates)
        r_in, r_out = k.jx.get(i_in, {}), k.jx.get(i_out, {})
        self.ratio: Any = None
        self.reaction_inputs: list[str] = []
        if not r_in or not r_out:
            self.status: Status = "locked"
        elif set(r_out) == {i_in} and set(r_in) == {i_in}:
            self.status = "gear"
            self.ratio = r_in[i_in] / r_out[i_in]
        elif len(self.clusters) > 1:
            self.status = "neutral"  # nothing joins the output to the input
        else:
            # Two or more free speeds in one cluster: a power-split gear when the drawing's other torque
            # inputs in it (motors) can balance the input torque, else a neutral.
            cluster = self.clusters[0]
            self.reaction_inputs = [
                t.id
                for t in analyzer.topology.of_type(TorqueInput)
                if t.shaft not in (analyzer.input, analyzer.output) and analyzer.index[t.shaft] in cluster.states
            ]
            self.status = "multi_dof" if self.balance(()) is not None else "neutral"
            if self.status == "neutral":
                self.reaction_inputs = []

    def slip(self, clutch: Clutch) -> Any:
        """w_a - w_b per unit input speed (None when the input speed does not fix it)."""
        k, F = self.kinematics, self.kinematics.field
        a, b = k.jx.get(self.analyzer.index[clutch.a], {}), k.jx.get(self.analyzer.index[clutch.b], {})
        row = {c: a.get(c, F.zero) - b.get(c, F.zero) for c in set(a) | set(b)}
        row = {c: v for c, v in row.items() if v}
        if not row:
            return F.zero
        if set(row) != {self.i_in} or self.status not in ("gear", "multi_dof"):
            return None
        return row[self.i_in]

    def torques(self, engaged: Iterable[str]) -> dict[str, Any] | None:
        """The static torques of a lossless steady state with a unit input torque.

        Per engaged clutch (on its shaft a), the output (``OUTPUT``) and the reaction torque inputs; None when
        no torque is passed on (neutral, locked).
        """
        if self.status not in ("gear", "multi_dof"):
            return None
        return self.balance(engaged)

    def balance(self, engaged: Iterable[str]) -> dict[str, Any] | None:
        """:func:`~gearspace.transmission.torques.static_balance` on the clusters of input and output."""
        index, topology = self.analyzer.index, self.analyzer.topology
        reactions = {}
        for t in self.reaction_inputs:
            torque_input = topology.by_id(t)
            assert isinstance(torque_input, TorqueInput)
            reactions[t] = index[torque_input.shaft]
        return static_balance(self.kinematics, self.clusters, self.i_in, self.i_out, reactions, engaged)
