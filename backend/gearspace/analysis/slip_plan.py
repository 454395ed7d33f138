"""What a slip-phase shift asks for, read and checked against the drawing: the gears, the two elements, the profile.

``from`` and ``to`` are gears of the shift table (a name) or lists of engaged clutches; the on-coming element is the
one ``to`` engages that ``from`` does not (exactly one), the off-going the one ``from`` engages that ``to`` does not
(at most one: none is a pure engagement). Either may be given to say it (it must then be that element), and with
the on-coming given ``to`` may be left out (``from`` less the off-going plus the on-coming).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..core import Clutch, FlexibleShaft, RigidShaft, SpeedSensor, Topology, TorsionSensor
from .clutch_torque import ClutchTorque
from .linear import AnalysisError

FIELDS = ("from", "to", "oncoming", "offgoing", "start", "clutch_torque", "output", "engine", "uniform_start")


@dataclass(frozen=True)
class SlipPlan:
    """A slip-phase shift, checked: the gears on either side, the elements, the profile and what to report.

    Attributes
    ----------
    from_gear, to_gear : str or None
        The shift table's names of the gears (None: given as a list of engaged clutches).
    from_engaged, to_engaged : tuple of str
        The clutches engaged before the shift and after the lock.
    oncoming : str
        The element that slips from ``start`` with ``clutch_torque`` and locks when its slip speed reaches 0.
    offgoing : str or None
        The element released at ``start`` (None: none is released).
    start : float
        When the shift starts (s, more than 0).
    clutch_torque : ClutchTorque
        The on-coming element's torque magnitude over the time since ``start``.
    output : str
        The output torque's shaft: a flexible shaft (its torque) or a rigid shaft (the torque the gears apply to it).
    output_kind : {"flexible", "rigid"}
    engine : str
        The rigid shaft whose speed is the engine speed.
    uniform_start : bool
        The ``from`` gear starts turning as one body at the initial speeds given, accelerating uniformly under the
        inputs (nothing vibrates before the shift); False: the initial state as given, the rest at rest.
    """

    from_gear: str | None
    to_gear: str | None
    from_engaged: tuple[str, ...]
    to_engaged: tuple[str, ...]
    oncoming: str
    offgoing: str | None
    start: float
    clutch_torque: ClutchTorque
    output: str
    output_kind: str
    engine: str
    uniform_start: bool = True

    @property
    def slipping_engaged(self) -> tuple[str, ...]:
        """The clutches engaged while the on-coming element slips: the ``from`` gear's less the off-going."""
        return tuple(c for c in self.from_engaged if c != self.offgoing)


def slip_plan(topology: Topology, data: Mapping[str, Any]) -> SlipPlan:
    """Read and check a slip-phase shift (the request's ``shift.slip``) against the drawing.

    Parameters
    ----------
    topology : Topology
        The drivetrain.
    data : mapping
        ``{"from", "to", "oncoming", "offgoing", "start", "clutch_torque", "output", "engine"}`` (docs/dynamics.md).

    Returns
    -------
    SlipPlan

    Raises
    ------
    AnalysisError
        The first problem found, naming the element or the gear.
    """
    if not isinstance(data, Mapping):
        raise AnalysisError("The slip of a shift is an object: from, to, start, clutch_torque, ...")
    unknown = [str(k) for k in data if k not in FIELDS]
    if unknown:
        raise AnalysisError(
            f"The slip of a shift has no field {', '.join(map(repr, unknown))} (fields: {', '.join(FIELDS)})."
        )
    table = topology.shift_table
    from_gear, from_engaged = _gear(topology, data.get("from"), "from")
    to_gear: str | None = None
    to_engaged: tuple[str, ...] | None = None
    if data.get("to") is not None:
        to_gear, to_engaged = _gear(topology, data["to"], "to")
    oncoming = _element(topology, data.get("oncoming"), "on-coming")
    offgoing = _element(topology, data.get("offgoing"), "off-going")
    from_label = _label(from_gear, from_engaged)
    if to_engaged is None:
        if oncoming is None:
            raise AnalysisError("A slip-phase shift needs the gear it shifts 'to' (or the 'oncoming' element).")
        if oncoming in from_engaged:
            raise AnalysisError(f"The on-coming element '{oncoming}' is already engaged in {from_label}.")
        if offgoing is not None and offgoing not in from_engaged:
            raise AnalysisError(
                f"The off-going element '{offgoing}' is not engaged in {from_label}: it cannot release."
            )
        to_engaged = (*(c for c in from_engaged if c != offgoing), oncoming)
        to_gear = next((g.name for g in table.modes if set(g.engaged) == set(to_engaged)), None) if table else None
    to_label = _label(to_gear, to_engaged)
    engaging = [c for c in to_engaged if c not in from_engaged]
    releasing = [c for c in from_engaged if c not in to_engaged]
    if len(engaging) != 1:
        listed = ", ".join(engaging) or "none"
        raise AnalysisError(
            f"A slip-phase shift engages exactly one element; from {from_label} to {to_label} engages {listed}."
        )
    if len(releasing) > 1:
        raise AnalysisError(
            f"A slip-phase shift releases at most one element; from {from_label} to {to_label} releases "
            f"{', '.join(releasing)}."
        )
    if oncoming is not None and oncoming != engaging[0]:
        raise AnalysisError(
            f"The on-coming element '{oncoming}' is not the one that engages from {from_label} to {to_label} "
            f"('{engaging[0]}')."
        )
    if offgoing is not None and [offgoing] != releasing:
        released = f"'{releasing[0]}'" if releasing else "none"
        raise AnalysisError(
            f"The off-going element '{offgoing}' is not the one that releases from {from_label} to {to_label} "
            f"({released})."
        )
    start = data.get("start")
    if isinstance(start, bool) or not isinstance(start, (int, float)) or not np.isfinite(start) or start <= 0:
        raise AnalysisError(
            "A slip-phase shift needs its 'start' (s), more than 0: the gear it shifts from runs until then."
        )
    profile = data.get("clutch_torque")
    if profile is None:
        raise AnalysisError(f"A slip-phase shift needs the 'clutch_torque' of its on-coming element '{engaging[0]}'.")
    output, output_kind = _output(topology, data.get("output"))
    uniform = data.get("uniform_start", True)
    if not isinstance(uniform, bool):
        raise AnalysisError("The slip's uniform_start is true or false.")
    return SlipPlan(
        from_gear=from_gear,
        to_gear=to_gear,
        from_engaged=from_engaged,
        to_engaged=tuple(to_engaged),
        oncoming=engaging[0],
        offgoing=releasing[0] if releasing else None,
        start=float(start),
        clutch_torque=ClutchTorque.from_dict(profile, engaging[0]),
        output=output,
        output_kind=output_kind,
        engine=_engine(topology, data.get("engine")),
        uniform_start=uniform,
    )


def _label(name: str | None, engaged: Sequence[str]) -> str:
    return f"gear {name!r}" if name is not None else f"[{', '.join(engaged)}]"


def _gear(topology: Topology, raw: Any, side: str) -> tuple[str | None, tuple[str, ...]]:
    """A gear of the shift table by name, or a list of engaged clutches."""
    if isinstance(raw, str):
        table = topology.shift_table
        gears = {g.name: tuple(g.engaged) for g in table.modes} if table else {}
        if raw not in gears:
            known = ", ".join(gears) or "none: the document has no shift table"
            raise AnalysisError(
                f"The slip-phase shift's '{side}' gear {raw[:40]!r} is not in the shift table ({known})."
            )
        return raw, gears[raw]
    if isinstance(raw, list):
        engaged = tuple(dict.fromkeys(_element(topology, c, f"'{side}' gear's") for c in raw))
        return None, tuple(c for c in engaged if c is not None)
    raise AnalysisError(
        f"A slip-phase shift needs its '{side}' gear: a name of the shift table or the list of engaged clutches."
    )


def _element(topology: Topology, raw: Any, role: str) -> str | None:
    """A clutch of the drawing by id (None when not given)."""
    if raw is None:
        return None
    name = str(raw)[:64]
    try:
        component = topology.by_id(name)
    except KeyError:
        raise AnalysisError(f"The {role} element '{name}' is not in the drawing.") from None
    if not isinstance(component, Clutch):
        raise AnalysisError(
            f"The {role} element '{name}' is a {component.type.replace('_', ' ')}, not a clutch (brakes are "
            "clutches to a grounded shaft)."
        )
    return name


def _output(topology: Topology, raw: Any) -> tuple[str, str]:
    """The output torque's shaft: a flexible shaft (or a torsion sensor's), or a rigid shaft."""
    if raw is None:
        table = topology.shift_table
        if table is None or table.output is None:
            raise AnalysisError(
                "A slip-phase shift needs its 'output' (a shaft whose torque is the output torque): the document's "
                "shift table names no output shaft."
            )
        raw = table.output
    name = str(raw)[:64]
    try:
        component = topology.by_id(name)
    except KeyError:
        raise AnalysisError(f"The output torque's shaft '{name}' is not in the drawing.") from None
    if isinstance(component, TorsionSensor):
        return component.flexible_shaft, "flexible"
    if isinstance(component, FlexibleShaft):
        return name, "flexible"
    if isinstance(component, RigidShaft):
        return name, "rigid"
    raise AnalysisError(
        f"The output torque is read on a shaft or a torsion sensor; '{name}' is a {component.type.replace('_', ' ')}."
    )


def _engine(topology: Topology, raw: Any) -> str:
    """The engine shaft: a rigid shaft (or a speed sensor's)."""
    if raw is None:
        table = topology.shift_table
        if table is None or table.input is None:
            raise AnalysisError(
                "A slip-phase shift needs its 'engine' shaft: the document's shift table names no input shaft."
            )
        raw = table.input
    name = str(raw)[:64]
    try:
        component = topology.by_id(name)
    except KeyError:
        raise AnalysisError(f"The engine shaft '{name}' is not in the drawing.") from None
    if isinstance(component, SpeedSensor):
        return component.shaft
    if isinstance(component, RigidShaft):
        return name
    raise AnalysisError(
        f"The engine speed is read on a rigid shaft or a speed sensor; '{name}' is a "
        f"{component.type.replace('_', ' ')}."
    )
