"""The shapes of the component table: one dataclass per kind of entry.

``component_table.py`` holds the table itself, generated from ``shared-schema/topology.schema.json``
by ``tools/gen_component_table.py``; the classes its data is made of are written here by hand, so
that the generated module is data only. What each field means: docs/engine.md, "The component
table".
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Limits:
    """The schema's limits of ids, symbols, texts and numbers.

    Attributes
    ----------
    id_pattern, symbol_pattern : str
        The regular expressions an id and a symbol name match (whole).
    id_max_length, symbol_max_length, label_max_length, name_max_length, description_max_length : int
        The longest id, symbol name, component label, document name and description.
    parameter_max : float
        The largest magnitude of a parameter's value (beyond it a number is a typo).
    teeth_min, teeth_max : int
        The smallest and largest number of teeth.
    """

    id_pattern: str
    id_max_length: int
    symbol_pattern: str
    symbol_max_length: int
    label_max_length: int
    name_max_length: int
    description_max_length: int
    parameter_max: float
    teeth_min: int
    teeth_max: int


@dataclass(frozen=True)
class ModelNeutral:
    """Fields that do not change the model (dropped from the cache key and the editor's modelKey).

    Attributes
    ----------
    document : tuple of str
        Top-level fields of the document (its name, description, shift table and layout).
    component : tuple of str
        Fields of any component (its label).
    """

    document: tuple[str, ...]
    component: tuple[str, ...]


@dataclass(frozen=True)
class PortSpec:
    """One port: the id of the component it is wired to, and which kind that must be.

    Attributes
    ----------
    name : str
        The key in the component's ``ports``.
    label : str
        The port's name for people.
    target : str
        The component type the port names (``rigid_shaft`` or ``flexible_shaft``).
    side : str
        Where the editor draws it: ``left``, ``right``, ``top`` or ``bottom``.
    short : str
        The editor's short label of the port.
    required : bool
        Whether a document must give it.
    nullable : bool
        Whether it may be ``null`` (a planetary set's member left unconnected).
    many : bool
        Whether it is a list of ids (the planets, one per planet set).
    """

    name: str
    label: str
    target: str
    side: str
    short: str
    required: bool
    nullable: bool
    many: bool


@dataclass(frozen=True)
class ParameterSpec:
    """One parameter: a number or a symbol, checked by its kind.

    Attributes
    ----------
    name : str
        The component's field that holds it.
    display_name : str
        Its name for people.
    kind : str
        How a value is checked: ``nonnegative``, ``positive`` or ``teeth``.
    unit : str
        The SI unit of its value.
    default : float
        The editor's value for a new component.
    symbol_hint : str
        The editor's stem of a new symbol's name (``J``, ``d``, ``z_p``, ...).
    required : bool
        Whether every component of the type needs it.
    many : bool
        Whether it is a list (the teeth of the planet sets).
    required_with_port : str or None
        The port that makes it required when connected (a planetary set's sun and ring).
    """

    name: str
    display_name: str
    kind: str
    unit: str
    default: float
    symbol_hint: str
    required: bool
    many: bool
    required_with_port: str | None


@dataclass(frozen=True)
class ComponentSpec:
    """One component type.

    Attributes
    ----------
    type : str
        The document's ``type`` of it (``rigid_shaft``, ...).
    name, group, summary, id_prefix : str
        Its name for people, its group in the editor's palette, a one-line description and the
        stem of a new component's id.
    state : bool
        Whether its components are states (rigid shafts: speeds; flexible shafts: torsions).
    fields : tuple of str
        Every field a component of the type may have.
    model_neutral : tuple of str
        Its fields that do not change the model.
    ports : tuple of PortSpec
        Its ports, in the schema's order.
    parameters : tuple of ParameterSpec
        Its parameters, in the schema's order.
    field_defaults : dict
        The editor's values of its other fields for a new component (a clutch's ``engaged``).
    """

    type: str
    name: str
    group: str
    summary: str
    id_prefix: str
    state: bool
    fields: tuple[str, ...]
    model_neutral: tuple[str, ...]
    ports: tuple[PortSpec, ...]
    parameters: tuple[ParameterSpec, ...]
    field_defaults: dict[str, Any]


__all__ = ["ComponentSpec", "Limits", "ModelNeutral", "ParameterSpec", "PortSpec"]
