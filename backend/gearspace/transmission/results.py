"""What the transmission analysis answers, each JSON-ready through ``to_dict``.

Exact quantities, a gear's speeds, its results, the steps of the table and the analysis as a whole.

A row of the shift table is a *gear* (``GearResult``); its ``status`` says what the engaged elements make of
it (``"gear"``: a fixed ratio, ``"locked"``, ``"neutral"``, ``"multi_dof"``). The first names of these
classes, ``ModeResult`` and ``ModeAnalysis`` (and ``ModeAnalysis.modes``, ``Step.from_mode``), are kept as
aliases.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

import sympy

from ..core import Diagnostic, Model

Status = Literal["gear", "locked", "neutral", "multi_dof"]
GearSource = Literal["table", "given", "enumerated", "drawing"]
STATUS_WORDS: dict[str, str] = {
    "gear": "a gear: the output turns at a fixed ratio of the input",
    "locked": "locked: the input or the output cannot turn",
    "neutral": "neutral: the output is free of the input (no torque can be passed on)",
    "multi_dof": "several degrees of freedom: the output speed depends on the input and further shafts",
}


@dataclass(frozen=True)
class Quantity:
    """An exact quantity of the analysis.

    Attributes
    ----------
    exact : sympy.Rational or None
        The rational number at the teeth counts' values (``None`` when a teeth count has no value).
    symbolic : sympy.Expr or None
        The rational function of the teeth symbols (``None`` when the teeth are numbers).

    Examples
    --------
    >>> import sympy
    >>> Quantity(sympy.Rational(-1744, 529), None).to_dict()
    {'exact': '-1744/529', 'value': -3.2967863894139886, 'symbolic': None, 'latex': None}
    """

    exact: sympy.Rational | None
    symbolic: sympy.Expr | None

    @property
    def value(self) -> float | None:
        """The float of :attr:`exact` (``None`` without it)."""
        return None if self.exact is None else float(self.exact)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready data: ``exact`` (text), ``value`` (float), ``symbolic`` (sympy text) and ``latex``."""
        return {
            "exact": None if self.exact is None else str(self.exact),
            "value": self.value,
            "symbolic": None if self.symbolic is None else str(self.symbolic),
            "latex": None if self.symbolic is None else sympy.latex(self.symbolic),
        }


@dataclass(frozen=True)
class SpeedRelation:
    """The speeds of named shafts as linear functions of a gear's free coordinates.

    The speed of ``rows[i]`` is ``sum_j entries[i][j] * speed of coordinates[j]``.

    Attributes
    ----------
    rows : tuple of str
        The shafts: input, output, then the shift table's further shafts.
    coordinates : tuple of str
        The shafts whose speeds are free (the input first whenever it can be).
    entries : tuple of tuples of Quantity
        One row per shaft, one entry per coordinate.
    """

    rows: tuple[str, ...]
    coordinates: tuple[str, ...]
    entries: tuple[tuple[Quantity, ...], ...]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready data: ``rows``, ``coordinates`` and the entries as ``exact``, ``value`` and ``symbolic``."""
        return {
            "rows": list(self.rows),
            "coordinates": list(self.coordinates),
            "exact": [[None if q.exact is None else str(q.exact) for q in row] for row in self.entries],
            "value": [[q.value for q in row] for row in self.entries],
            "symbolic": (
                [[str(q.symbolic) for q in row] for row in self.entries]
                if all(q.symbolic is not None for row in self.entries for q in row)
                else None
            ),
        }


@dataclass(frozen=True)
class GearResult:
    """One gear (a row of the shift table): its engagement and what the kinematics say about it.

    ``ModeResult`` is its first name, kept as an alias.

    Attributes
    ----------
    name : str
        The table's name for the gear, or the engaged ids joined by '+' for an enumerated one.
    engaged : tuple of str
        The clutches engaged in the gear (every other clutch is open).
    source : {"table", "given", "enumerated", "drawing"}
        Where the gear comes from: the document's shift table, the ``gears`` argument, the enumeration, or
        (when the table lists none) the drawing's own engagement, named "as drawn".
    dof : int
        The free speeds of the rigid clusters that hold the input and the output (0: nothing turns).
    status : {"gear", "locked", "neutral", "multi_dof"}
        See :data:`STATUS_WORDS`.
    ratio : Quantity or None
        Input speed / output speed, when the status is ``"gear"``.
    speeds : SpeedRelation or None
        The speeds of input, output and the table's shafts over the free coordinates (None when nothing turns).
    slip_speeds : mapping of str to Quantity or None
        Per open clutch: w_a - w_b per unit input speed (None when the input speed does not fix it).
    element_torques : mapping of str to Quantity or None
        Per engaged clutch: the torque on its shaft ``a`` per unit input torque (None when not unique).
    output_torque : Quantity or None
        The output torque balancing a unit input torque (-ratio when the status is ``"gear"``).
    reaction_torques : mapping of str to Quantity or None
        With several degrees of freedom (``"multi_dof"``): the torque each further torque input must supply.
    warnings : tuple of Diagnostic
        Redundant engagements, locked shafts, torques the balance leaves open, a structure that depends on
        the teeth values.
    model : Model or None
        The gear's state-space model (with ``models=True``).
    model_errors : tuple of Diagnostic
        Why there is no model of the gear (with ``models=True``).
    """

    name: str
    engaged: tuple[str, ...]
    source: GearSource
    dof: int
    status: Status
    ratio: Quantity | None
    speeds: SpeedRelation | None
    slip_speeds: Mapping[str, Quantity | None]
    element_torques: Mapping[str, Quantity | None]
    output_torque: Quantity | None
    reaction_torques: Mapping[str, Quantity | None]
    warnings: tuple[Diagnostic, ...] = ()
    model: Model | None = None
    model_errors: tuple[Diagnostic, ...] = ()

    def to_dict(self, *, model_format: Any = "dense") -> dict[str, Any]:
        """JSON-ready data; ``model`` and ``model_errors`` only when models were asked for.

        Parameters
        ----------
        model_format : {"dense", "sparse", "auto"}
            How the model's matrices are written (:meth:`gearspace.Model.to_dict`).
        """

        def quantities(items: Mapping[str, Quantity | None]) -> dict[str, Any]:
            return {k: None if q is None else q.to_dict() for k, q in items.items()}

        out: dict[str, Any] = {
            "name": self.name,
            "engaged": list(self.engaged),
            "source": self.source,
            "dof": self.dof,
            "status": self.status,
            "ratio": None if self.ratio is None else self.ratio.to_dict(),
            "speeds": None if self.speeds is None else self.speeds.to_dict(),
            "slip_speeds": quantities(self.slip_speeds),
            "element_torques": quantities(self.element_torques),
            "output_torque": None if self.output_torque is None else self.output_torque.to_dict(),
            "reaction_torques": quantities(self.reaction_torques),
            "warnings": [d.to_dict() for d in self.warnings],
        }
        if self.model is not None or self.model_errors:
            out["model"] = None if self.model is None else self.model.to_dict(format=model_format)
            out["model_errors"] = [d.to_dict() for d in self.model_errors]
        return out


@dataclass(frozen=True)
class Step:
    """From one forward gear to the next smaller one: the ratio step i_from / i_to and the shift.

    Attributes
    ----------
    from_gear, to_gear : str
        The names of the two gears (``from_mode``, ``to_mode``: their first names, kept).
    step : Quantity
        The ratio of ``from_gear`` over the ratio of ``to_gear``.
    released, applied : tuple of str
        The elements the shift opens and the ones it engages.
    """

    from_gear: str
    to_gear: str
    step: Quantity
    released: tuple[str, ...]
    applied: tuple[str, ...]

    @property
    def from_mode(self) -> str:
        """The first name of :attr:`from_gear` (kept for the code that reads it)."""
        return self.from_gear

    @property
    def to_mode(self) -> str:
        """The first name of :attr:`to_gear` (kept for the code that reads it)."""
        return self.to_gear

    @property
    def single_element(self) -> bool:
        """One element released and one applied: the shift a transmission can make without a gap."""
        return len(self.released) == 1 and len(self.applied) == 1

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready data: ``from``, ``to``, ``step``, ``released``, ``applied`` and ``single_element``."""
        return {
            "from": self.from_gear,
            "to": self.to_gear,
            "step": self.step.to_dict(),
            "released": list(self.released),
            "applied": list(self.applied),
            "single_element": self.single_element,
        }


@dataclass(frozen=True)
class ShiftTableAnalysis:
    """The transmission analysis of :func:`~gearspace.transmission.analyze_shift_table`.

    ``ModeAnalysis`` is its first name, kept as an alias (and :attr:`modes` of :attr:`gears`).

    Attributes
    ----------
    input, output : str
        The shafts the drive enters and leaves.
    shift_elements : tuple of str
        Every clutch (brakes are clutches to a grounded shaft), in document order.
    shafts : tuple of str
        The rows of every gear's ``speeds``: input, output, then the table's shafts.
    gears : tuple of GearResult
        One per row of the table (or per combination of engaged clutches, enumerated).
    steps : tuple of Step
        Between consecutive forward gears of the table, ordered by ratio (largest first).
    spread : Quantity or None
        The largest forward ratio over the smallest.
    warnings : tuple of Diagnostic
        What concerns the analysis as a whole.
    """

    input: str
    output: str
    shift_elements: tuple[str, ...]
    shafts: tuple[str, ...]
    gears: tuple[GearResult, ...]
    steps: tuple[Step, ...]
    spread: Quantity | None
    warnings: tuple[Diagnostic, ...] = ()

    @property
    def modes(self) -> tuple[GearResult, ...]:
        """The first name of :attr:`gears` (kept for the code that reads it)."""
        return self.gears

    def __getitem__(self, name: str) -> GearResult:
        """The gear of this name (``KeyError`` when there is none)."""
        for gear in self.gears:
            if gear.name == name:
                return gear
        raise KeyError(name)

    def to_dict(self, *, model_format: Any = "dense") -> dict[str, Any]:
        """JSON-ready data, as ``POST /api/v1/shift-table`` answers it: the gears under ``gears``.

        (Its first form, which ``POST /api/v1/modes`` still answers, had them under ``modes``; every other
        key is the same.)

        Parameters
        ----------
        model_format : {"dense", "sparse", "auto"}
            How the gears' models are written, when there are models (:meth:`gearspace.Model.to_dict`).
        """
        return {
            "input": self.input,
            "output": self.output,
            "shift_elements": list(self.shift_elements),
            "shafts": list(self.shafts),
            "gears": [g.to_dict(model_format=model_format) for g in self.gears],
            "steps": [s.to_dict() for s in self.steps],
            "spread": None if self.spread is None else self.spread.to_dict(),
            "warnings": [d.to_dict() for d in self.warnings],
        }


# The first names, kept for the code that uses them.
ModeResult = GearResult
ModeAnalysis = ShiftTableAnalysis
