"""The editor's layout: a position ``{x, y}`` per component id. It does not change the model."""

from __future__ import annotations

import math
import numbers
from typing import Any

from ..diagnostics import Code, pointer
from .numbers import is_finite, is_number
from .reader import ID_PATTERN, MAX_ID_LENGTH, Reader


def read_layout(reader: Reader, raw: object) -> dict[str, dict[str, Any]]:
    """The layout by component id (its coordinates as JSON numbers), without the entries that are wrong.

    Each wrong entry is reported. A key need not name a component: the editor keeps what it drew.

    Parameters
    ----------
    reader : Reader
        Collects the diagnostics.
    raw : object
        The document's ``layout``.
    """
    if not isinstance(raw, dict):
        reader.err(Code.INVALID_LAYOUT, "'layout' must be an object mapping component ids to {x, y}.", path="/layout")
        return {}
    out: dict[str, dict[str, Any]] = {}
    for key, entry in raw.items():
        if not isinstance(key, str):  # a dict document's key (JSON's are always text)
            reader.err(Code.INVALID_LAYOUT, f"The layout key {key!r:.80} is not a component id.", path="/layout")
            continue
        if not ID_PATTERN.fullmatch(key) or len(key) > MAX_ID_LENGTH:
            reader.err(
                Code.INVALID_LAYOUT, f"The layout key {key[:80]!r} is not a component id.", path=pointer("layout", key)
            )
            continue
        if not isinstance(entry, dict) or not (_is_coordinate(entry.get("x")) and _is_coordinate(entry.get("y"))):
            reader.err(
                Code.INVALID_LAYOUT,
                f"The layout of '{key}' must be an object with numeric x and y.",
                path=pointer("layout", key),
            )
            continue
        out[key] = {k: _plain_number(v) if k in ("x", "y") else v for k, v in entry.items()}
    return out


def _is_coordinate(value: object) -> bool:
    """A number that is a finite float (a layout position)."""
    if type(value) is float:  # the common case, from JSON
        return math.isfinite(value)
    if not is_number(value):
        return False
    assert isinstance(value, numbers.Real)
    try:
        return is_finite(value) and math.isfinite(float(value))
    except OverflowError:
        return False


def _plain_number(value: Any) -> int | float:
    """A layout coordinate as JSON has it (a numpy or fraction coordinate written back as int or float)."""
    if type(value) in (int, float):
        return value  # type: ignore[no-any-return]
    return int(value) if isinstance(value, numbers.Integral) else float(value)
