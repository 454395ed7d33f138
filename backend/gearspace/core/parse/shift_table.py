"""The document's optional shift table: the transmission's gears, for the transmission analysis.

Its ``input``, ``output`` and ``shafts`` name rigid shafts; each of its ``modes`` (the document's
word for a gear) has a unique name and engages clutches. It does not change the model.
"""

from __future__ import annotations

from ..diagnostics import Code
from ..topology import ShiftMode, ShiftTable
from .reader import TYPE_NAMES, Reader, pointer_join, type_name

SHIFT_TABLE_FIELDS = ("input", "output", "shafts", "modes")
MAX_SHIFT_MODES = 4096  # 2^12: the enumeration limit of the transmission analysis
MAX_SHIFT_SHAFTS = 64
MAX_MODE_NAME_LENGTH = 40


def read_shift_table(reader: Reader, raw: object, types: dict[str, str]) -> ShiftTable | None:
    """The optional shift table: shafts that are rigid shafts, modes of clutches, unique names.

    ``types`` maps every component id of the document to its type (``"?"`` for an unknown one);
    ``None`` when the table is not an object at all (every other problem is reported and left out).
    """
    base = "/shift_table"
    if not isinstance(raw, dict):
        reader.err(
            Code.INVALID_SHIFT_TABLE,
            f"'shift_table' must be an object with 'input', 'output' and 'modes', not {type_name(raw)}.",
            path=base,
        )
        return None
    for key in raw:
        if key not in SHIFT_TABLE_FIELDS:
            reader.err(
                Code.UNKNOWN_FIELD,
                f"Unknown field '{key}' in the shift table. Allowed: {', '.join(SHIFT_TABLE_FIELDS)}.",
                path=pointer_join(base, key),
            )
    ends: dict[str, str | None] = {}
    for end in ("input", "output"):
        ends[end] = (
            read_shift_shaft(reader, raw.get(end), types, f"the shift table's {end}", pointer_join(base, end))
            if end in raw
            else None
        )
    if ends["input"] is not None and ends["input"] == ends["output"]:
        reader.err(
            Code.SAME_SHAFT_TWICE,
            f"The shift table's input and output are both '{ends['input']}'; they must be two different shafts.",
            [ends["input"]],
            pointer_join(base, "output"),
        )
    shafts: list[str] = []
    raw_shafts = raw.get("shafts", [])
    if not isinstance(raw_shafts, list) or len(raw_shafts) > MAX_SHIFT_SHAFTS:
        reader.err(
            Code.INVALID_SHIFT_TABLE,
            f"The shift table's 'shafts' must be a list of at most {MAX_SHIFT_SHAFTS} rigid shaft ids.",
            path=pointer_join(base, "shafts"),
        )
        raw_shafts = []
    for i, sid in enumerate(raw_shafts):
        shaft = read_shift_shaft(
            reader, sid, types, f"the shift table's shafts entry {i}", pointer_join(base, "shafts", i)
        )
        if shaft is not None and shaft not in shafts:
            shafts.append(shaft)
    raw_modes = raw.get("modes")
    if "modes" not in raw:
        reader.err(Code.MISSING_FIELD, "The shift table has no 'modes' list.", path=pointer_join(base, "modes"))
        raw_modes = []
    elif not isinstance(raw_modes, list) or len(raw_modes) > MAX_SHIFT_MODES:
        reader.err(
            Code.INVALID_SHIFT_TABLE,
            f"The shift table's 'modes' must be a list of at most {MAX_SHIFT_MODES} modes.",
            path=pointer_join(base, "modes"),
        )
        raw_modes = []
    modes: list[ShiftMode] = []
    names: set[str] = set()
    for i, mode in enumerate(raw_modes):
        path = pointer_join(base, "modes", i)
        if not isinstance(mode, dict) or not isinstance(mode.get("engaged"), list):
            reader.err(
                Code.INVALID_SHIFT_TABLE,
                f"Mode {i} of the shift table must be an object with a 'name' and an 'engaged' list of clutch ids.",
                path=path,
            )
            continue
        for key in mode:
            if key not in ("name", "engaged"):
                reader.err(
                    Code.UNKNOWN_FIELD,
                    f"Unknown field '{key}' in mode {i} of the shift table.",
                    path=pointer_join(path, key),
                )
        name = mode.get("name")
        if not isinstance(name, str) or not name.strip() or len(name) > MAX_MODE_NAME_LENGTH:
            reader.err(
                Code.INVALID_SHIFT_TABLE,
                f"Mode {i} of the shift table needs a name: text of 1 to {MAX_MODE_NAME_LENGTH} characters.",
                path=pointer_join(path, "name"),
            )
            continue
        if name in names:
            reader.err(
                Code.DUPLICATE_MODE,
                f"Two modes of the shift table are called '{name}'; names must be unique.",
                path=pointer_join(path, "name"),
            )
        names.add(name)
        engaged: list[str] = []
        for j, cid in enumerate(mode["engaged"]):
            where = pointer_join(path, "engaged", j)
            if not isinstance(cid, str) or cid not in types:
                shown = repr(cid)[:80] if not isinstance(cid, str) else f"'{cid[:80]}'"
                reader.err(
                    Code.UNKNOWN_CLUTCH,
                    f"Mode '{name}' of the shift table engages {shown}, but there is no component with that id.",
                    path=where,
                )
            elif types[cid] != "clutch":
                reader.err(
                    Code.NOT_A_CLUTCH,
                    f"Mode '{name}' of the shift table engages '{cid}', a {TYPE_NAMES.get(types[cid], types[cid])}; only clutches (and brakes, clutches to a grounded shaft) are shift elements.",
                    [cid],
                    where,
                )
            elif cid in engaged:
                reader.err(
                    Code.INVALID_SHIFT_TABLE,
                    f"Mode '{name}' of the shift table engages '{cid}' twice.",
                    [cid],
                    where,
                )
            else:
                engaged.append(cid)
        modes.append(ShiftMode(name, tuple(engaged)))
    return ShiftTable(tuple(modes), ends["input"], ends["output"], tuple(shafts))


def read_shift_shaft(reader: Reader, sid: object, types: dict[str, str], what: str, path: str) -> str | None:
    """A rigid shaft the shift table names (``what`` says where, for messages); ``None`` after reporting."""
    if not isinstance(sid, str) or sid not in types:
        shown = f"'{sid[:80]}'" if isinstance(sid, str) else type_name(sid)
        reader.err(
            Code.UNKNOWN_SHAFT,
            f"{what[0].upper()}{what[1:]} names {shown}, but there is no component with that id.",
            path=path,
        )
        return None
    if types[sid] != "rigid_shaft":
        reader.err(
            Code.NOT_A_RIGID_SHAFT,
            f"{what[0].upper()}{what[1:]} is '{sid}', a {TYPE_NAMES.get(types[sid], types[sid])}; it must be a rigid shaft.",
            [sid],
            path,
        )
        return None
    return sid
