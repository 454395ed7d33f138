"""A topology built by hand, checked with the rules of a document.

``gearspace.Topology(...)`` and the component classes can be called directly; nothing stops them
from naming a shaft that does not exist. :func:`check_topology` writes such a topology as the
document it stands for (:func:`document_form`) and parses that, so it is checked by the very same
rules and gets the very same diagnostics as a document, their paths pointing into that form
(``/components/3/ports/a`` is the port ``a`` of ``topology.components[3]``). The form is lenient:
whatever a component holds goes into it as it is (a value that is no :class:`Parameter`, a missing
attribute as an absent field), so that the parser says what is wrong instead of the conversion
failing; values are passed as they are, so a rational stays exact.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from ..component_table import COMPONENTS
from ..diagnostics import Diagnostic
from ..topology import SCHEMA_VERSION, Parameter, ShiftTable, Topology
from .components import COMMON_FIELDS
from .document import parse_topology

_ABSENT = object()


def check_topology(topology: Topology) -> tuple[Topology | None, list[Diagnostic]]:
    """Check a topology built by hand as if it were a document.

    Parameters
    ----------
    topology : Topology
        Built through the exported constructors (``Topology``, ``RigidShaft``, ``Parameter``, ...).

    Returns
    -------
    topology : Topology or None
        The topology as the parser reads its document form (equal to the one given when that was
        right, its values exact rationals), ``None`` when an error was found.
    diagnostics : list of Diagnostic
        What is wrong, as for a document (:func:`parse_topology`).
    """
    return parse_topology(document_form(topology))


def document_form(topology: Topology) -> dict[str, Any]:
    """The document a topology stands for, written leniently (see the module's docstring)."""
    doc: dict[str, Any] = {"schema_version": SCHEMA_VERSION}
    for key in ("name", "description"):
        value = getattr(topology, key, None)
        if value is not None:
            doc[key] = value
    components = getattr(topology, "components", ())
    doc["components"] = (
        [_component_form(c) for c in components] if isinstance(components, (tuple, list)) else components
    )
    state_priority = getattr(topology, "state_priority", ())
    if not isinstance(state_priority, (tuple, list)) or state_priority:
        doc["state_priority"] = list(state_priority) if isinstance(state_priority, (tuple, list)) else state_priority
    shift_table = getattr(topology, "shift_table", None)
    if shift_table is not None:
        doc["shift_table"] = _shift_table_form(shift_table)
    layout = getattr(topology, "layout", None)
    if isinstance(layout, Mapping):
        if layout:
            doc["layout"] = {k: dict(v) if isinstance(v, Mapping) else v for k, v in layout.items()}
    elif layout is not None:
        doc["layout"] = layout
    return doc


def _component_form(component: object) -> object:
    """One component as the document has it.

    A mapping is taken as a document's component already, and what has no ``type`` at all as it
    is (the parser says it is no component).
    """
    if isinstance(component, Mapping):
        return dict(component)
    ctype = getattr(component, "type", None)
    if not isinstance(ctype, str):
        return component
    out: dict[str, Any] = {"id": component.id} if hasattr(component, "id") else {}
    out["type"] = ctype
    spec = COMPONENTS.get(ctype)
    if spec is None:  # not one of the component classes: the parser names it an unknown type
        return out
    label = getattr(component, "label", None)
    if label is not None:
        out["label"] = label
    if spec.ports:
        out["ports"] = {port.name: _listed(getattr(component, port.name, None)) for port in spec.ports}
    parameters = {p.name: p for p in spec.parameters}
    for name in spec.fields:
        if name in COMMON_FIELDS:
            continue
        value = getattr(component, name, _ABSENT)
        if value is _ABSENT or (value is None and name in parameters and not parameters[name].required):
            continue  # absent, as a planetary set's unconnected sun may leave its teeth count
        if name in parameters:
            out[name] = (
                [_parameter_form(v) for v in value]
                if parameters[name].many and isinstance(value, (tuple, list))
                else _parameter_form(value)
            )
        else:
            out[name] = value
    return out


def _parameter_form(parameter: object) -> object:
    """A parameter as the document has it: its value (exact, as it is), or its symbol object."""
    if not isinstance(parameter, Parameter):
        return parameter  # a bare number is what a document may hold; anything else the parser reports
    if parameter.symbol is None:
        return parameter.value
    out: dict[str, Any] = {"symbol": parameter.symbol}
    if parameter.value is not None:
        out["value"] = parameter.value
    return out


def _shift_table_form(table: object) -> object:
    if not isinstance(table, ShiftTable):
        return table
    out: dict[str, Any] = {}
    if table.input is not None:
        out["input"] = table.input
    if table.output is not None:
        out["output"] = table.output
    if table.shafts:
        out["shafts"] = _listed(table.shafts)
    modes = table.modes
    out["modes"] = (
        [{"name": getattr(m, "name", None), "engaged": _listed(getattr(m, "engaged", None))} for m in modes]
        if isinstance(modes, (tuple, list))
        else modes
    )
    return out


def _listed(value: object) -> object:
    """A tuple as the list a document has; anything else as it is."""
    return list(value) if isinstance(value, tuple) else value
