"""The parsed, validated topology: immutable values the engine computes with.

Documents (JSON, see ``shared-schema/topology.schema.json``) become these objects through
:func:`gearspace.core.parse.parse_topology`, which checks everything first; code that holds a
:class:`Topology` from it may rely on every reference being valid. A topology built by hand from
these classes is checked by :func:`gearspace.load` (and so by everything that computes with it)
with the same rules, through its document form (:func:`gearspace.core.parse.check_topology`).

(About 600 lines on purpose: one class per component type of the schema, the topology that holds them and
their JSON form, read side by side with ``shared-schema/topology.schema.json``.)
"""

from __future__ import annotations

import dataclasses
import numbers
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, TypeVar

import sympy

from .component_table import COMPONENTS, MODEL_NEUTRAL

SCHEMA_VERSION = 1


@dataclass(frozen=True)
class Parameter:
    """A fixed constant (``symbol is None``) or a named symbol with an optional value.

    Values are exact rationals: a JSON number ``0.1`` means one tenth, not the nearest double.

    Attributes
    ----------
    symbol : str or None
        The symbol's name in symbolic output (``None``: a fixed constant).
    value : sympy.Rational or None
        The exact value (``None``: a symbol without a value, which only symbolic output can use).
    """

    symbol: str | None
    value: sympy.Rational | None

    def symbolic(self) -> sympy.Expr:
        """The parameter as it appears in symbolic output."""
        if self.symbol is not None:
            return sympy.Symbol(self.symbol)
        assert self.value is not None
        return self.value

    def numeric(self) -> sympy.Rational | None:
        """The value used in numeric output (``None`` when a symbol has no value)."""
        return self.value

    def to_json(self) -> Any:
        """The parameter as a document writes it: a number, or ``{"symbol": ..., "value": ...}``."""
        if self.symbol is None:
            return _number_to_json(self.value)
        out: dict[str, Any] = {"symbol": self.symbol}
        if self.value is not None:
            out["value"] = _number_to_json(self.value)
        return out


def _number_to_json(value: sympy.Rational | None) -> int | float:
    assert value is not None
    if isinstance(value, sympy.Rational):  # what the parser makes
        return int(value) if value.q == 1 else float(value)
    return int(value) if isinstance(value, numbers.Integral) else float(value)  # a number set by hand


@dataclass(frozen=True)
class RigidShaft:
    """A rigid shaft: a state (its speed), with an ``inertia`` and a ``damping`` to ground.

    Attributes
    ----------
    id : str
        The component's id in the document.
    inertia : Parameter
        The moment of inertia J.
    damping : Parameter
        The viscous damping d to ground (torque -d w).
    label : str or None
        The editor's label (changes no model).
    """

    id: str
    inertia: Parameter
    damping: Parameter
    label: str | None = None
    type = "rigid_shaft"

    def parameters(self) -> dict[str, Parameter]:
        """The shaft's parameters by document field: ``inertia`` and ``damping``."""
        return {"inertia": self.inertia, "damping": self.damping}


@dataclass(frozen=True)
class FlexibleShaft:
    """A flexible shaft between two rigid shafts: a state (its torsion phi_a - phi_b), a stiffness and a damping.

    Attributes
    ----------
    id : str
        The component's id in the document.
    a, b : str
        The ids of the rigid shafts at its two ends.
    stiffness : Parameter
        The torsional stiffness k.
    damping : Parameter
        The damping d of the relative speed w_a - w_b.
    label : str or None
        The editor's label (changes no model).
    """

    id: str
    a: str
    b: str
    stiffness: Parameter
    damping: Parameter
    label: str | None = None
    type = "flexible_shaft"

    def parameters(self) -> dict[str, Parameter]:
        """The shaft's parameters by document field: ``stiffness`` and ``damping``."""
        return {"stiffness": self.stiffness, "damping": self.damping}


@dataclass(frozen=True)
class Ground:
    """Holds the rigid ``shaft`` still (a constraint ``w = 0``).

    Attributes
    ----------
    id : str
        The component's id in the document.
    shaft : str
        The id of the rigid shaft it holds.
    label : str or None
        The editor's label (changes no model).
    """

    id: str
    shaft: str
    label: str | None = None
    type = "ground"

    def parameters(self) -> dict[str, Parameter]:
        """None: a ground has no parameter."""
        return {}


@dataclass(frozen=True)
class SpurGear:
    """A spur gear pair between two rigid shafts: the constraint ``z_p w_p + z_s w_s = 0``.

    External gears turn in opposite directions.

    Attributes
    ----------
    id : str
        The component's id in the document.
    primary, secondary : str
        The ids of the rigid shafts of the two gears.
    teeth_primary, teeth_secondary : Parameter
        The numbers of teeth z_p and z_s.
    label : str or None
        The editor's label (changes no model).
    """

    id: str
    primary: str
    secondary: str
    teeth_primary: Parameter
    teeth_secondary: Parameter
    label: str | None = None
    type = "spur_gear"

    def parameters(self) -> dict[str, Parameter]:
        """The pair's parameters by document field: ``teeth_primary`` and ``teeth_secondary``."""
        return {"teeth_primary": self.teeth_primary, "teeth_secondary": self.teeth_secondary}


@dataclass(frozen=True)
class PlanetaryGear:
    """A planetary set of a sun, a ring, a carrier and planet sets, any member of which may be absent.

    Planet speeds are relative to the carrier (the paper's Table 3), planet sets are numbered from the
    sun outwards.

    Attributes
    ----------
    id : str
        The component's id in the document.
    sun, ring, carrier : str or None
        The ids of the rigid shafts of the members (``None``: the member is absent).
    planets : tuple of (str or None)
        The rigid shaft of each planet set, from the sun outwards (``None``: not connected).
    teeth_sun, teeth_ring : Parameter or None
        The numbers of teeth of the sun and the ring (``None``: the member is absent).
    teeth_planets : tuple of Parameter
        The number of teeth of each planet set.
    label : str or None
        The editor's label (changes no model).
    """

    id: str
    sun: str | None
    ring: str | None
    carrier: str | None
    planets: tuple[str | None, ...]
    teeth_sun: Parameter | None
    teeth_ring: Parameter | None
    teeth_planets: tuple[Parameter, ...]
    label: str | None = None
    type = "planetary_gear"

    @property
    def n_planets(self) -> int:
        """The number of planet sets."""
        return len(self.teeth_planets)

    def members(self) -> list[tuple[str, str]]:
        """(member name, shaft id) for every connected member, in a fixed order."""
        named: list[tuple[str, str | None]] = [
            ("sun", self.sun),
            ("ring", self.ring),
            ("carrier", self.carrier),
        ]
        named += [(f"planets/{i}", p) for i, p in enumerate(self.planets)]
        return [(name, shaft) for name, shaft in named if shaft is not None]

    def parameters(self) -> dict[str, Parameter]:
        """The set's numbers of teeth by document path: ``teeth_sun``, ``teeth_ring``, ``teeth_planets/0``, ..."""
        out: dict[str, Parameter] = {}
        if self.teeth_sun is not None:
            out["teeth_sun"] = self.teeth_sun
        if self.teeth_ring is not None:
            out["teeth_ring"] = self.teeth_ring
        for i, p in enumerate(self.teeth_planets):
            out[f"teeth_planets/{i}"] = p
        return out


@dataclass(frozen=True)
class Clutch:
    """A clutch or brake. Slipping: its torque is an input, +1 on ``a`` and -1 on ``b``. Engaged: ``w_a = w_b``.

    Attributes
    ----------
    id : str
        The component's id in the document.
    a, b : str
        The ids of the rigid shafts it joins.
    engaged : bool
        Whether it is engaged (locks ``a`` to ``b``) or slipping (a torque input).
    label : str or None
        The editor's label (changes no model).
    """

    id: str
    a: str
    b: str
    engaged: bool
    label: str | None = None
    type = "clutch"

    def parameters(self) -> dict[str, Parameter]:
        """None: a clutch has no parameter."""
        return {}


@dataclass(frozen=True)
class TorqueInput:
    """An input torque on the rigid ``shaft`` (one input of u).

    Attributes
    ----------
    id : str
        The component's id in the document (and the input's name).
    shaft : str
        The id of the rigid shaft the torque acts on.
    label : str or None
        The editor's label (changes no model).
    """

    id: str
    shaft: str
    label: str | None = None
    type = "torque_input"

    def parameters(self) -> dict[str, Parameter]:
        """None: an input has no parameter."""
        return {}


@dataclass(frozen=True)
class SpeedSensor:
    """Measures the speed of the rigid ``shaft`` (one output of y).

    Attributes
    ----------
    id : str
        The component's id in the document (and the output's name).
    shaft : str
        The id of the rigid shaft it measures.
    label : str or None
        The editor's label (changes no model).
    """

    id: str
    shaft: str
    label: str | None = None
    type = "speed_sensor"

    def parameters(self) -> dict[str, Parameter]:
        """None: a sensor has no parameter."""
        return {}


@dataclass(frozen=True)
class TorsionSensor:
    """Measures the torsion of the flexible shaft ``flexible_shaft`` (one output of y).

    Attributes
    ----------
    id : str
        The component's id in the document (and the output's name).
    flexible_shaft : str
        The id of the flexible shaft it measures.
    label : str or None
        The editor's label (changes no model).
    """

    id: str
    flexible_shaft: str
    label: str | None = None
    type = "torsion_sensor"

    def parameters(self) -> dict[str, Parameter]:
        """None: a sensor has no parameter."""
        return {}


@dataclass(frozen=True)
class ShiftMode:
    """One mode (gear) of a shift table: its name and the ids of the clutches engaged in it.

    Attributes
    ----------
    name : str
        The gear's name (``"1"``, ``"R"``, ...).
    engaged : tuple of str
        The ids of the clutches engaged in it; every other clutch is open.
    """

    name: str
    engaged: tuple[str, ...]


@dataclass(frozen=True)
class ShiftTable:
    """The transmission's gears for :func:`gearspace.analyze_shift_table` (the document's ``shift_table``).

    Every clutch is a shift element; a clutch a mode does not list is open in that mode.

    Attributes
    ----------
    modes : tuple of ShiftMode
        The gears, in the table's order (the document's field keeps the name ``modes``).
    input, output : str or None
        The rigid shafts the drive enters and leaves (``None``: not chosen yet).
    shafts : tuple of str
        Further rigid shafts whose speeds the analysis reports.
    """

    modes: tuple[ShiftMode, ...] = ()
    input: str | None = None
    output: str | None = None
    shafts: tuple[str, ...] = ()

    def to_json(self) -> dict[str, Any]:
        """The table as the document's ``shift_table`` object."""
        out: dict[str, Any] = {}
        if self.input is not None:
            out["input"] = self.input
        if self.output is not None:
            out["output"] = self.output
        if self.shafts:
            out["shafts"] = list(self.shafts)
        out["modes"] = [{"name": m.name, "engaged": list(m.engaged)} for m in self.modes]
        return out


Component = (
    RigidShaft | FlexibleShaft | Ground | SpurGear | PlanetaryGear | Clutch | TorqueInput | SpeedSensor | TorsionSensor
)
C = TypeVar("C", bound=Component)

# Port field names per component type, as in the document's "ports" object (from the schema).
PORTS: dict[str, tuple[str, ...]] = {
    ctype: tuple(port.name for port in spec.ports) for ctype, spec in COMPONENTS.items()
}


def connections(component: Component) -> list[tuple[str, str]]:
    """(port path inside ``ports``, connected id) for each connected port."""
    if isinstance(component, PlanetaryGear):
        return [(name, shaft) for name, shaft in component.members()]
    return [(port, getattr(component, port)) for port in PORTS[component.type]]


@dataclass(frozen=True)
class Topology:
    """A checked drivetrain: made by :func:`gearspace.load` from a document, never invalid.

    One built by hand from the component classes is checked by :func:`gearspace.load` (and so by
    :func:`gearspace.build_model` and every analysis) like a document: what is wrong with it
    raises :class:`TopologyError` with its diagnostics, their paths pointing into its document
    form (``/components/3/ports/a`` is the port ``a`` of ``components[3]``).

    Attributes
    ----------
    components : tuple of Component
        In document order.
    name, description : str or None
        The document's texts.
    state_priority : tuple of str
        The states the user put first (the rest follow in document order).
    layout : mapping
        The editor's positions, by component id.
    shift_table : ShiftTable or None
        The transmission's modes, when the document has a shift table.

    Examples
    --------
    >>> import gearspace
    >>> topology = gearspace.load(gearspace.example("simple_planetary"))
    >>> [c.id for c in topology.of_type(gearspace.PlanetaryGear)]
    ['pg']
    >>> gearspace.load(topology.to_document()) == topology
    True
    """

    components: tuple[Component, ...]
    name: str | None = None
    description: str | None = None
    state_priority: tuple[str, ...] = ()
    layout: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    shift_table: ShiftTable | None = None

    def __iter__(self) -> Iterator[Component]:
        return iter(self.components)

    @cached_property
    def _index(self) -> dict[str, Component]:
        return {c.id: c for c in self.components}

    def by_id(self, component_id: str) -> Component:
        """The component with this id.

        Parameters
        ----------
        component_id : str
            The component's id in the document.

        Raises
        ------
        KeyError
            When no component has that id.
        """
        return self._index[component_id]

    def of_type(self, cls: type[C]) -> list[C]:
        """The components of one class (``RigidShaft``, ``Clutch``, ...), in document order."""
        return [c for c in self.components if isinstance(c, cls)]

    def to_document(self, *, layout: bool = True, labels: bool = True) -> dict[str, Any]:
        """The topology as a schema-valid JSON document (canonical field order).

        Parameters
        ----------
        layout : bool
            Whether to include the editor's layout.
        labels : bool
            Whether to include the name, the description and the components' labels.
        """
        doc: dict[str, Any] = {"schema_version": SCHEMA_VERSION}
        if self.name is not None and labels:
            doc["name"] = self.name
        if self.description is not None and labels:
            doc["description"] = self.description
        doc["components"] = [component_to_json(c, labels=labels) for c in self.components]
        if self.state_priority:
            doc["state_priority"] = list(self.state_priority)
        if self.shift_table is not None:
            doc["shift_table"] = self.shift_table.to_json()
        if layout and self.layout:
            doc["layout"] = {k: dict(v) for k, v in self.layout.items()}
        return doc

    def model_document(self) -> dict[str, Any]:
        """The document without what does not change the model (:func:`without_model_neutral`).

        Equal model documents give equal models (the service's cache key).
        """
        return without_model_neutral(self.to_document())


# The parser marks the topologies it made, so that load() checks a topology built by hand and
# only that. Not a field: dataclasses.replace() makes a new, unmarked topology (checked again),
# while pickling (to the service's workers) and copy.copy keep the mark with the instance's __dict__.
_CHECKED = "_checked"


def mark_checked(topology: Topology) -> Topology:
    """Mark ``topology`` as checked: every rule of a document holds for it.

    The parser marks what it makes; a change that keeps the rules (another engagement of the
    clutches) marks its result.

    Parameters
    ----------
    topology : Topology
        The topology to mark (in place).

    Returns
    -------
    Topology
        The same topology.
    """
    object.__setattr__(topology, _CHECKED, True)
    return topology


def is_checked(topology: Topology) -> bool:
    """Whether ``topology`` was marked by :func:`mark_checked` (made by the parser), so needs no check."""
    return bool(topology.__dict__.get(_CHECKED, False))


def with_engagement(topology: Topology, engaged: Iterable[str]) -> Topology:
    """The topology with exactly the clutches ``engaged`` engaged and every other clutch open.

    This is a gear of the shift table applied to the drawing.

    Parameters
    ----------
    topology : Topology
        The drivetrain.
    engaged : iterable of str
        The ids of the clutches to engage.

    Returns
    -------
    Topology
        A new topology (the given one is unchanged), checked when the given one was: changing
        which clutches are engaged breaks no rule of a document.

    Examples
    --------
    >>> import gearspace
    >>> topology = gearspace.load(gearspace.example("eight_speed_automatic"))
    >>> first = with_engagement(topology, ["brake_A", "brake_B", "clutch_C"])
    >>> sorted(c.id for c in first.of_type(Clutch) if c.engaged)
    ['brake_A', 'brake_B', 'clutch_C']
    >>> gearspace.load(first) is first  # checked: load takes it as it is
    True
    """
    on = set(engaged)
    changed = dataclasses.replace(
        topology,
        components=tuple(
            dataclasses.replace(c, engaged=c.id in on) if isinstance(c, Clutch) and c.engaged != (c.id in on) else c
            for c in topology.components
        ),
    )
    return mark_checked(changed) if is_checked(topology) else changed


def without_model_neutral(doc: Mapping[str, Any]) -> dict[str, Any]:
    """A document without the fields the schema marks ``x-gearspace-model-neutral``.

    These (the name, the description, the layout and the components' labels) do not change the model.

    Parameters
    ----------
    doc : mapping
        A topology document (need not be valid: what is not a component object is kept as it is).

    Examples
    --------
    >>> without_model_neutral({"schema_version": 1, "name": "n", "components": [{"id": "s", "label": "S"}]})
    {'schema_version': 1, 'components': [{'id': 's'}]}
    """
    out = {k: v for k, v in doc.items() if k not in MODEL_NEUTRAL.document}
    if isinstance(out.get("components"), list):
        out["components"] = [
            {k: v for k, v in c.items() if k not in MODEL_NEUTRAL.component} if isinstance(c, Mapping) else c
            for c in out["components"]
        ]
    return out


def component_to_json(c: Component, *, labels: bool = True) -> dict[str, Any]:
    """The component as its object in a document's ``components``.

    Parameters
    ----------
    c : Component
        The component.
    labels : bool
        Whether to include its label.
    """
    out: dict[str, Any] = {"id": c.id, "type": c.type}
    if labels and c.label is not None:
        out["label"] = c.label
    if isinstance(c, PlanetaryGear):
        out["ports"] = {
            "sun": c.sun,
            "ring": c.ring,
            "carrier": c.carrier,
            "planets": list(c.planets),
        }
        if c.teeth_sun is not None:
            out["teeth_sun"] = c.teeth_sun.to_json()
        if c.teeth_ring is not None:
            out["teeth_ring"] = c.teeth_ring.to_json()
        out["teeth_planets"] = [p.to_json() for p in c.teeth_planets]
        return out
    if PORTS[c.type]:
        out["ports"] = {port: getattr(c, port) for port in PORTS[c.type]}
    for name, param in c.parameters().items():
        out[name] = param.to_json()
    if isinstance(c, Clutch):
        out["engaged"] = c.engaged
    return out
