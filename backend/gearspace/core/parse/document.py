"""The whole document, and :func:`parse_topology`, the entry point.

This module reads the document's top level, the components' ids and types, their wiring and the
state priority.

The components are read in two passes: first every id and type, so that a port may name a
component further down, then each component's fields (``components.read_component``). The
references between components are checked on the raw ports, so that a component with a bad
parameter still counts as attaching its shafts (no cascade of follow-up errors).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import sympy

from ..component_table import COMPONENTS, DOCUMENT_FIELDS, LIMITS
from ..diagnostics import Code, Diagnostic, error, pointer
from ..migrate import migrate_document
from ..topology import Component, Topology, mark_checked
from .components import read_component
from .layout import read_layout
from .numbers import check_symbol_kinds
from .reader import ID_PATTERN, MAX_ID_LENGTH, STATE_TYPES, TYPE_NAMES, Reader, pointer_join, type_name
from .shift_table import read_shift_table

TOP_LEVEL_FIELDS = set(DOCUMENT_FIELDS)
MAX_NAME_LENGTH = LIMITS.name_max_length
MAX_DESCRIPTION_LENGTH = LIMITS.description_max_length
MAX_DIAGNOSTICS = 200  # a broken 1 MiB document can have 100,000 problems; nobody reads past the first

# One of the document's components that has a valid id and a known type: (index, id, raw object).
Candidate = tuple[int, str, Mapping[str, Any]]


def parse_topology(doc: object) -> tuple[Topology | None, list[Diagnostic]]:
    """Check a document, and read it as a topology when it has no error.

    At most MAX_DIAGNOSTICS diagnostics are given, the last one saying how many more there were.

    Parameters
    ----------
    doc : object
        A topology document as JSON gives it (a dict; numbers may also be numpy scalars or
        fractions). A document of an older ``schema_version`` is migrated first.

    Returns
    -------
    topology : Topology or None
        The checked topology; ``None`` when an error was found.
    diagnostics : list of Diagnostic
        Every error found, each with its code, message, components and JSON pointer.
    """
    reader = Reader()
    doc, migration_errors = migrate_document(doc)
    reader.diagnostics.extend(migration_errors)
    try:
        topology = read_document(reader, doc)
    except RecursionError:
        return None, [error(Code.INVALID_DOCUMENT, "The document is nested too deeply.")]
    diagnostics = reader.diagnostics
    if len(diagnostics) > MAX_DIAGNOSTICS:
        more = len(diagnostics) - MAX_DIAGNOSTICS + 1
        diagnostics = [
            *diagnostics[: MAX_DIAGNOSTICS - 1],
            error(
                Code.TOO_MANY_PROBLEMS,
                f"... and {more} more problems (only the first {MAX_DIAGNOSTICS - 1} are listed).",
            ),
        ]
    return topology, diagnostics


def read_document(reader: Reader, doc: object) -> Topology | None:
    """The topology of a document at the current schema version, or ``None`` when ``reader`` got an error."""
    if not isinstance(doc, dict):
        reader.err(Code.INVALID_DOCUMENT, f"A topology document is a JSON object, not {type_name(doc)}.")
        return None
    for key in doc:
        if key not in TOP_LEVEL_FIELDS:
            reader.err(
                Code.UNKNOWN_FIELD,
                f"Unknown top-level field '{key}'. Allowed: {', '.join(sorted(TOP_LEVEL_FIELDS))}.",
                path=pointer(key),
            )
    # the version is checked (and an older document brought forward) by migrate_document
    texts: dict[str, str | None] = {}
    for key, limit in (("name", MAX_NAME_LENGTH), ("description", MAX_DESCRIPTION_LENGTH)):
        value = doc.get(key)
        if key in doc and (not isinstance(value, str) or len(value) > limit):
            reader.err(Code.INVALID_FIELD, f"'{key}' must be text of at most {limit} characters.", path=pointer(key))
            value = None
        texts[key] = value
    raw_components = doc.get("components")
    if "components" not in doc:
        reader.err(Code.MISSING_FIELD, "The document has no 'components' list.", path="/components")
        return None
    if not isinstance(raw_components, list):
        reader.err(
            Code.INVALID_FIELD, f"'components' must be a list, not {type_name(raw_components)}.", path="/components"
        )
        return None

    # Pass 1: ids and types, so that references can be checked whatever the order.
    types, candidates = read_ids_and_types(reader, raw_components)

    # Pass 2: fields of each component.
    components: list[Component] = []
    for index, cid, raw in candidates:
        component = read_component(reader, raw, index, cid)
        if component is not None:
            components.append(component)

    check_references(reader, candidates, types)
    check_symbol_kinds(reader, components)
    state_priority = read_state_priority(reader, doc.get("state_priority", []), types)
    layout = read_layout(reader, doc.get("layout", {}))
    shift_table = read_shift_table(reader, doc["shift_table"], types) if "shift_table" in doc else None
    if any(d.is_error for d in reader.diagnostics):
        return None
    return mark_checked(
        Topology(tuple(components), texts["name"], texts["description"], state_priority, layout, shift_table)
    )


def read_ids_and_types(reader: Reader, raw_components: list[Any]) -> tuple[dict[str, str], list[Candidate]]:
    """Every component's id -> type (``"?"`` for an unknown type), and the components to read further.

    Those to read further are the ones with a valid, unique id and a known type.

    Parameters
    ----------
    reader : Reader
        Collects the diagnostics.
    raw_components : list
        The document's ``components``.
    """
    types: dict[str, str] = {}
    candidates: list[Candidate] = []
    for index, raw in enumerate(raw_components):
        path = pointer("components", index)
        if not isinstance(raw, dict):
            reader.err(
                Code.INVALID_DOCUMENT,
                f"Component {index} must be an object with 'id' and 'type', not {type_name(raw)}.",
                path=path,
            )
            continue
        cid = raw.get("id")
        if not isinstance(cid, str) or not ID_PATTERN.fullmatch(cid) or len(cid) > MAX_ID_LENGTH:
            shown = repr(cid)[:80] if "id" in raw else "no id"
            reader.err(
                Code.INVALID_ID if "id" in raw else Code.MISSING_FIELD,
                f"Component {index} has {shown}: an id starts with a letter or underscore and has only "
                f"letters, digits, '_', '.', '-' (at most {MAX_ID_LENGTH} characters).",
                path=pointer_join(path, "id"),
            )
            continue
        ctype = raw.get("type")
        if cid in types:
            reader.err(
                Code.DUPLICATE_ID,
                f"Two components have the id '{cid}'; ids must be unique.",
                [cid],
                pointer_join(path, "id"),
            )
            continue
        if not isinstance(ctype, str) or ctype not in COMPONENTS:
            known = ", ".join(COMPONENTS)
            reader.err(
                Code.UNKNOWN_COMPONENT_TYPE if "type" in raw else Code.MISSING_FIELD,
                f"'{cid}' has the type {repr(ctype)[:60] if 'type' in raw else '(none)'}; known types: {known}.",
                [cid],
                pointer_join(path, "type"),
            )
            types[cid] = "?"
            continue
        types[cid] = ctype
        candidates.append((index, cid, raw))
    return types, candidates


def check_references(reader: Reader, candidates: list[Candidate], types: dict[str, str]) -> None:
    """Port targets exist and have the right type; every rigid shaft is attached to something.

    Works on the raw ports, so that a component with a bad parameter still counts as
    attaching its shafts (no cascade of follow-up errors).

    Parameters
    ----------
    reader : Reader
        Collects the diagnostics.
    candidates : list of Candidate
        The components with a valid id and a known type.
    types : dict of str to str
        Every component's type by id (``"?"``: unknown).
    """
    referenced: set[str] = set()
    for index, cid, raw in candidates:
        ctype = raw["type"]
        wiring = raw_connections(raw)
        base = pointer("components", index, "ports")
        targets = {p.name: p.target for p in COMPONENTS[ctype].ports}
        seen: dict[str, str] = {}
        for port, target in wiring:
            path = pointer_join(base, *port.split("/"))
            wanted = targets[port.split("/")[0]]
            if target not in types:
                reader.err(
                    Code.UNKNOWN_SHAFT,
                    f"The port '{port_name(port)}' of '{cid}' names '{target[:80]}', but there is no component with that id.",
                    [cid],
                    path,
                )
                continue
            referenced.add(target)
            if types[target] != wanted and types[target] != "?":
                code = Code.NOT_A_FLEXIBLE_SHAFT if wanted == "flexible_shaft" else Code.NOT_A_RIGID_SHAFT
                reader.err(
                    code,
                    f"The port '{port_name(port)}' of '{cid}' is connected to '{target}', a {TYPE_NAMES.get(types[target], types[target])}; "
                    f"it must be connected to a {TYPE_NAMES[wanted]}.",
                    [cid, target],
                    path,
                )
                continue
            if target in seen and ctype != "planetary_gear":
                reader.err(
                    Code.SAME_SHAFT_TWICE,
                    f"Both ports '{seen[target]}' and '{port}' of '{cid}' are connected to '{target}'; they must join two different shafts.",
                    [cid, target],
                    path,
                )
            seen[target] = port
        if ctype == "planetary_gear" and isinstance(raw.get("ports"), dict) and not wiring:
            reader.err(Code.UNCONNECTED_COMPONENT, f"The planetary set '{cid}' is connected to nothing.", [cid], base)
    if len(types) > 1:
        for index, cid, raw in candidates:
            if raw["type"] == "rigid_shaft" and cid not in referenced:
                reader.err(
                    Code.UNCONNECTED_COMPONENT,
                    f"The rigid shaft '{cid}' is attached to nothing; connect it or delete it.",
                    [cid],
                    pointer("components", index),
                )


def raw_connections(raw: Mapping[str, Any]) -> list[tuple[str, str]]:
    """(port path, target id) for each port of a raw component that names an id."""
    ports = raw.get("ports")
    if not isinstance(ports, dict):
        return []
    out: list[tuple[str, str]] = []
    for port in COMPONENTS[raw["type"]].ports:
        name = port.name
        value = ports.get(name)
        if port.many and isinstance(value, list):
            out += [(f"planets/{i}", v) for i, v in enumerate(value) if isinstance(v, str)]
        elif isinstance(value, str):
            out.append((name, value))
    return out


def port_name(port: str) -> str:
    """A port path for a message: ``planets/0`` is "planet set 1"."""
    if port.startswith("planets/"):
        return f"planet set {int(port.split('/')[1]) + 1}"
    return port


def read_state_priority(reader: Reader, raw: object, types: dict[str, str]) -> tuple[str, ...]:
    """The states the user put first: ids of rigid and flexible shafts, each once."""
    if not isinstance(raw, list):
        reader.err(Code.INVALID_FIELD, "'state_priority' must be a list of shaft ids.", path="/state_priority")
        return ()
    out: list[str] = []
    for i, sid in enumerate(raw):
        path = pointer("state_priority", i)
        if not isinstance(sid, str):
            reader.err(
                Code.INVALID_FIELD, f"state_priority entry {i} must be a shaft id, not {type_name(sid)}.", path=path
            )
        elif sid not in types:
            reader.err(
                Code.UNKNOWN_STATE,
                f"state_priority names '{sid}', but there is no component with that id.",
                [],
                path,
            )
        elif types[sid] not in STATE_TYPES:
            reader.err(
                Code.NOT_A_STATE,
                f"state_priority names '{sid}', a {TYPE_NAMES.get(types[sid], types[sid])}; only rigid shafts (speeds) and flexible shafts (torsions) are states.",
                [sid],
                path,
            )
        elif sid in out:
            reader.err(Code.DUPLICATE_STATE, f"state_priority names '{sid}' twice.", [sid], path)
        else:
            out.append(sid)
    return tuple(out)


def symbols_used(topology: Topology) -> dict[str, list[str]]:
    """Symbol name -> ids of the components that use it, in document order."""
    used: dict[str, list[str]] = {}
    for c in topology:
        for param in c.parameters().values():
            if param.symbol is not None:
                ids = used.setdefault(param.symbol, [])
                if c.id not in ids:
                    ids.append(c.id)
    return used


def symbol_values(topology: Topology) -> dict[str, sympy.Rational | None]:
    """Symbol name -> its value (``None`` when no use of it gives one)."""
    values: dict[str, sympy.Rational | None] = {}
    for c in topology:
        for param in c.parameters().values():
            if param.symbol is not None and values.get(param.symbol) is None:
                values[param.symbol] = param.value
    return values
