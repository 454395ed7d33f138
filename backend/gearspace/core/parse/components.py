"""One component of a document, read as its row of the component table says.

Every type is read by the same code (:func:`read_component`): unknown fields, the label, the
required single parameters (``inertia``, ``teeth_primary``, ...) and the ports (required,
nullable or a list) from its row of ``component_table.py``; the fields a type has besides
(:func:`own_fields`: a clutch's ``engaged``, a planetary set's teeth counts and planet ports) by its
reader in :data:`FIELD_READERS`; the component is then its class from :data:`CLASSES` called with
the ports and parameters as keyword arguments (docs/engine.md, "The component table"). Whether a
port names a component of the right type is the document's check (``document.check_references``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from ..component_spec import ComponentSpec
from ..component_table import COMPONENTS, LIMITS
from ..diagnostics import Code, pointer
from ..topology import (
    Clutch,
    Component,
    FlexibleShaft,
    Ground,
    Parameter,
    PlanetaryGear,
    RigidShaft,
    SpeedSensor,
    SpurGear,
    TorqueInput,
    TorsionSensor,
)
from .numbers import TEETH, read_parameter
from .reader import TYPE_NAMES, Reader, pointer_join, type_name

MAX_LABEL_LENGTH = LIMITS.label_max_length
# Fields every component may have whatever its type; the rest are its ports and parameters.
COMMON_FIELDS = ("id", "type", "label", "ports")


def generic_parameters(spec: ComponentSpec) -> list[str]:
    """The parameters the generic reader checks: the required single ones (inertia, teeth_primary, ...)."""
    return [p.name for p in spec.parameters if p.required and not p.many]


def own_fields(spec: ComponentSpec) -> list[str]:
    """The fields a type's reader (FIELD_READERS) checks: what is neither common nor generic."""
    generic = set(COMMON_FIELDS) | set(generic_parameters(spec))
    return [name for name in spec.fields if name not in generic]


def read_component(reader: Reader, raw: Mapping[str, Any], index: int, cid: str) -> Component | None:
    """The component ``raw`` read as its row of the component table says; ``None`` after reporting an error.

    The table gives the ports and the parameters; a type's own fields are read by its reader
    (FIELD_READERS).

    Parameters
    ----------
    reader : Reader
        Collects the diagnostics.
    raw : mapping
        The document's ``components[index]``, whose id and type were checked.
    index : int
        Its position in ``components`` (for the diagnostics' paths).
    cid : str
        Its id.
    """
    base = pointer("components", index)
    ctype = raw["type"]
    spec = COMPONENTS[ctype]
    ok = True
    for key in raw:
        if key not in spec.fields:
            reader.err(
                Code.UNKNOWN_FIELD,
                f"'{cid}' ({TYPE_NAMES[ctype]}) has an unknown field '{key}'. Allowed: {', '.join(sorted(spec.fields))}.",
                [cid],
                pointer_join(base, key),
            )
            ok = False
    label = raw.get("label")
    if "label" in raw and (not isinstance(label, str) or len(label) > MAX_LABEL_LENGTH):
        reader.err(
            Code.INVALID_FIELD,
            f"The label of '{cid}' must be text of at most {MAX_LABEL_LENGTH} characters.",
            [cid],
            pointer_join(base, "label"),
        )
        ok = False
    fields: dict[str, Any] = {}
    kinds = {p.name: p.kind for p in spec.parameters}
    for name in generic_parameters(spec):
        fields[name] = read_required_parameter(reader, raw, name, kinds[name], cid, base)
        ok = ok and fields[name] is not None
    ports = read_ports(reader, raw, spec, cid, base)
    field_reader = FIELD_READERS.get(ctype)
    if field_reader is not None:
        own = field_reader(reader, raw, cid, base, ports)
        if own is None:
            return None
        fields.update(own)
    if not ok or ports is None:
        return None
    return CLASSES[ctype](id=cid, label=label if isinstance(label, str) else None, **{**ports, **fields})


def read_required_parameter(
    reader: Reader, raw: Mapping[str, Any], name: str, kind: str, cid: str, base: str
) -> Parameter | None:
    """The parameter ``name`` that every component of the type has; ``None`` after reporting it missing or wrong."""
    what = name.replace("_", " ")
    if name not in raw:
        reader.err(Code.MISSING_PARAMETER, f"'{cid}' needs a value for its {what}.", [cid], pointer_join(base, name))
        return None
    return read_parameter(reader, raw[name], kind, cid, what, pointer_join(base, name))


def read_ports(
    reader: Reader, raw: Mapping[str, Any], spec: ComponentSpec, cid: str, base: str
) -> dict[str, Any] | None:
    """The port values by port name, or ``None`` after reporting an error.

    A nullable port may be ``None``, a list port a tuple.

    Parameters
    ----------
    reader : Reader
        Collects the diagnostics.
    raw : mapping
        The component's object in the document.
    spec : ComponentSpec
        Its type's row of the component table.
    cid : str
        Its id.
    base : str
        The JSON pointer of the component.
    """
    names = [port.name for port in spec.ports]
    if not names:
        return {}
    type_name_ = TYPE_NAMES[spec.type]
    path = pointer_join(base, "ports")
    ports = raw.get("ports")
    if not isinstance(ports, dict):
        expected = ", ".join(names)
        if "ports" not in raw:
            reader.err(
                Code.MISSING_PORT,
                f"'{cid}' ({type_name_}) has no 'ports'; it needs {expected}.",
                [cid],
                path,
            )
        else:
            reader.err(Code.INVALID_PORT, f"'ports' of '{cid}' must be an object with {expected}.", [cid], path)
        return None
    ok = True
    for key in ports:
        if key not in names:
            reader.err(
                Code.UNKNOWN_FIELD,
                f"'{cid}' ({type_name_}) has no port '{key}'. Its ports: {', '.join(names)}.",
                [cid],
                pointer_join(path, key),
            )
            ok = False
    out: dict[str, Any] = {}
    for port in spec.ports:
        name = port.name
        value = ports.get(name)
        if port.many:  # a list port (the planets): absent or null, or one id or null per entry
            if value is None:
                out[name] = None
            elif isinstance(value, list) and all(v is None or isinstance(v, str) for v in value):
                out[name] = tuple(value)
            else:
                reader.err(
                    Code.INVALID_PORT,
                    f"'{name}' of '{cid}' must be a list with one shaft id (or null) per planet set.",
                    [cid],
                    pointer_join(path, name),
                )
                ok = False
        elif port.nullable:  # a member that may be left unconnected (absent or null)
            if value is None or isinstance(value, str):
                out[name] = value
            else:
                reader.err(
                    Code.INVALID_PORT,
                    f"The port '{name}' of '{cid}' must be a shaft id or null, not {type_name(value)}.",
                    [cid],
                    pointer_join(path, name),
                )
                ok = False
        elif name not in ports or value is None:
            reader.err(
                Code.MISSING_PORT,
                f"The port '{name}' of '{cid}' ({type_name_}) is not connected to a {TYPE_NAMES[port.target]}.",
                [cid],
                pointer_join(path, name),
            )
            ok = False
        elif not isinstance(value, str):
            reader.err(
                Code.INVALID_PORT,
                f"The port '{name}' of '{cid}' must be a component id (text), not {type_name(value)}.",
                [cid],
                pointer_join(path, name),
            )
            ok = False
        else:
            out[name] = value
    return out if ok else None


# -- the fields of one type (FIELD_READERS) ----------------------------------------------------
#
# Each reads and checks the fields of its type that the table's generic reading leaves to it
# (own_fields), reports what is wrong and returns them as keyword arguments of the type's
# class, or None when one of them is wrong. ``ports`` is what read_ports read (None when the
# ports were wrong: the reader still checks the rest).


def read_clutch_fields(
    reader: Reader, raw: Mapping[str, Any], cid: str, base: str, ports: dict[str, Any] | None
) -> dict[str, Any] | None:
    """A clutch's ``engaged``: true (locked) or false (slipping)."""
    engaged = raw.get("engaged")
    if "engaged" not in raw:
        reader.err(
            Code.MISSING_FIELD,
            f"The clutch '{cid}' needs 'engaged': true (locked) or false (slipping).",
            [cid],
            pointer_join(base, "engaged"),
        )
        return None
    if not isinstance(engaged, (bool, np.bool_)):
        reader.err(
            Code.INVALID_FIELD,
            f"'engaged' of the clutch '{cid}' must be true or false, not {type_name(engaged)}.",
            [cid],
            pointer_join(base, "engaged"),
        )
        return None
    return {"engaged": bool(engaged)}


def read_planetary_fields(
    reader: Reader, raw: Mapping[str, Any], cid: str, base: str, ports: dict[str, Any] | None
) -> dict[str, Any] | None:
    """A planetary set's teeth counts and planet ports; ``None`` after reporting an error.

    The sun's and the ring's teeth counts when given or needed, one per planet set; the planet
    ports one per planet set (``None`` for each when absent).

    Parameters
    ----------
    reader : Reader
        Collects the diagnostics.
    raw : mapping
        The set's object in the document.
    cid : str
        Its id.
    base : str
        The JSON pointer of the set.
    ports : dict or None
        Its ports as :func:`read_ports` read them (``None``: they had an error).
    """
    ok = True
    teeth_planets_raw = raw.get("teeth_planets")
    teeth_planets: list[Parameter | None] = []
    tp_path = pointer_join(base, "teeth_planets")
    if "teeth_planets" not in raw:
        reader.err(
            Code.MISSING_PARAMETER,
            f"The planetary set '{cid}' needs 'teeth_planets': one teeth count per planet set, from the sun outwards.",
            [cid],
            tp_path,
        )
        ok = False
    elif not isinstance(teeth_planets_raw, list) or not teeth_planets_raw:
        reader.err(
            Code.INVALID_PARAMETER,
            f"'teeth_planets' of '{cid}' must be a non-empty list, one teeth count per planet set.",
            [cid],
            tp_path,
        )
        ok = False
    else:
        for i, item in enumerate(teeth_planets_raw):
            teeth_planets.append(
                read_parameter(reader, item, TEETH, cid, f"teeth count of planet set {i + 1}", pointer_join(tp_path, i))
            )
        ok = all(p is not None for p in teeth_planets)
    teeth: dict[str, Parameter | None] = {}
    for member in ("sun", "ring"):
        key = f"teeth_{member}"
        if key in raw:
            teeth[member] = read_parameter(
                reader, raw[key], TEETH, cid, f"teeth count of the {member}", pointer_join(base, key)
            )
            ok = ok and teeth[member] is not None
        else:
            teeth[member] = None
            if ports is not None and ports.get(member) is not None:
                reader.err(
                    Code.MISSING_PARAMETER,
                    f"The {member} of '{cid}' is connected, so it needs '{key}'.",
                    [cid],
                    pointer_join(base, key),
                )
                ok = False
    planets: tuple[str | None, ...] = ()
    if ports is not None:
        planets = ports["planets"]
        if planets is None:
            planets = (None,) * len(teeth_planets)
        elif teeth_planets and len(planets) != len(teeth_planets):
            reader.err(
                Code.PLANET_COUNT_MISMATCH,
                f"'{cid}' has {len(teeth_planets)} planet set(s) in 'teeth_planets' but {len(planets)} planet port(s); give one port (or null) per planet set.",
                [cid],
                pointer_join(base, "ports", "planets"),
            )
            ok = False
    if not ok:
        return None
    return {
        "planets": planets,
        "teeth_sun": teeth["sun"],
        "teeth_ring": teeth["ring"],
        "teeth_planets": tuple(p for p in teeth_planets if p is not None),
    }


# The per-type part of building a component (the rest is read as the component table says):
# the class the engine computes with, whose fields are named as the document's ports and
# parameters (its physics: core/assembly.py), and the readers of the fields that are the type's
# own (own_fields: a clutch's state, a planetary set's teeth counts and planet ports).
CLASSES: dict[str, Callable[..., Component]] = {
    "rigid_shaft": RigidShaft,
    "flexible_shaft": FlexibleShaft,
    "ground": Ground,
    "spur_gear": SpurGear,
    "planetary_gear": PlanetaryGear,
    "clutch": Clutch,
    "torque_input": TorqueInput,
    "speed_sensor": SpeedSensor,
    "torsion_sensor": TorsionSensor,
}
FieldReader = Callable[[Reader, Mapping[str, Any], str, str, "dict[str, Any] | None"], "dict[str, Any] | None"]
FIELD_READERS: dict[str, FieldReader] = {
    "planetary_gear": read_planetary_fields,
    "clutch": read_clutch_fields,
}
assert set(CLASSES) == set(COMPONENTS), "every type of the schema needs its class (and a reader of its own fields)"
