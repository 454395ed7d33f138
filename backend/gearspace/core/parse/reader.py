"""What one parse collects, and the words its messages share.

A :class:`Reader` holds the diagnostics found so far and the first value each symbol was given;
every reader of the package (``read_document``, ``read_component``, ``read_parameter``, ...)
takes it first, reports into it and goes on, so that one pass finds every problem.
"""

from __future__ import annotations

import numbers
import re
from collections.abc import Iterable

import numpy as np
import sympy

from ..component_table import COMPONENTS, LIMITS
from ..diagnostics import Code, Diagnostic, error, pointer

# An id (component_table.py, generated from the schema).
ID_PATTERN = re.compile(LIMITS.id_pattern)
MAX_ID_LENGTH = LIMITS.id_max_length
# Names of the component types in messages: "spur gear", "planetary gear set", ...
TYPE_NAMES = {ctype: spec.name.lower() for ctype, spec in COMPONENTS.items()}
# The types whose components are states (rigid shafts: speeds, flexible shafts: torsions).
STATE_TYPES = frozenset(ctype for ctype, spec in COMPONENTS.items() if spec.state)


class Reader:
    """The state of one parse: what was found wrong, and the symbols' values so far.

    Attributes
    ----------
    diagnostics : list of Diagnostic
        Every problem reported, in the order found.
    symbol_values : dict
        Symbol name -> (value, component id, JSON pointer) of its first use with a value.
    """

    def __init__(self) -> None:
        self.diagnostics: list[Diagnostic] = []
        self.symbol_values: dict[str, tuple[sympy.Rational, str, str]] = {}

    def err(self, code: Code, message: str, components: Iterable[str] = (), path: str = "") -> None:
        """Report an error about the ``components`` (ids) at ``path`` (a JSON pointer)."""
        self.diagnostics.append(error(code, message, components, path))


def pointer_join(base: str, *parts: str | int) -> str:
    """The JSON pointer ``base`` extended by ``parts``: ``pointer_join("/components/0", "ports", "a")``."""
    return base + pointer(*parts)


def type_name(value: object) -> str:
    """What a value is, in a message: ``null``, ``true/false``, ``a number``, ``text``, ``a list``, ..."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true/false"
    if isinstance(value, np.bool_):
        return "true/false"
    if isinstance(value, numbers.Real):
        return "a number"
    if isinstance(value, str):
        return "text"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "an object"
    return type(value).__name__
