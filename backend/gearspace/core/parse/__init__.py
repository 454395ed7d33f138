"""From a JSON document to a :class:`Topology`, or to diagnostics that say what is wrong.

The checks mirror ``shared-schema/topology.schema.json`` (a test keeps them in agreement) and
add what a schema cannot say: references between components, unique ids, one value per symbol.
What each component type has (fields, ports and the shaft kind each names, parameters and their
kinds) and the limits are read from ``component_table.py``, generated from the schema; every
type is built by the same code (``read_component``), with its class from ``CLASSES`` and the
reader of its own fields, if any, from ``FIELD_READERS`` (docs/engine.md, "The component table").
Nothing here evaluates or parses user strings: symbol names are matched against a pattern and
become plain ``sympy.Symbol`` names.

One module per concern, each reader taking the parse's :class:`Reader` (its diagnostics) first:

* ``document``: the entry point :func:`parse_topology`, the top level, the components' ids and
  types, their references to each other, the state priority;
* ``components``: one component, as its row of the component table says;
* ``numbers``: parameters, numbers (JSON's and Python's), the limits, exact values, symbols;
* ``shift_table`` and ``layout``: the fields that do not change the model;
* ``document_form``: :func:`check_topology`, a topology built by hand checked as a document;
* ``reader``: the state of one parse and the words messages share.
"""

from __future__ import annotations

from .components import CLASSES, COMMON_FIELDS, FIELD_READERS, FieldReader, generic_parameters, own_fields
from .document import MAX_DIAGNOSTICS, parse_topology, read_document, symbol_values, symbols_used
from .document_form import check_topology, document_form
from .numbers import (
    MAX_PARAMETER,
    MAX_TEETH,
    MIN_TEETH,
    NONNEGATIVE,
    POSITIVE,
    RESERVED_SYMBOLS,
    SYMBOL_PATTERN,
    TEETH,
    exact,
    is_number,
    parameter_kind,
)
from .reader import ID_PATTERN, STATE_TYPES, TYPE_NAMES, Reader
from .shift_table import MAX_MODE_NAME_LENGTH, MAX_SHIFT_MODES, MAX_SHIFT_SHAFTS, SHIFT_TABLE_FIELDS

__all__ = [
    "CLASSES",
    "COMMON_FIELDS",
    "FIELD_READERS",
    "ID_PATTERN",
    "MAX_DIAGNOSTICS",
    "MAX_MODE_NAME_LENGTH",
    "MAX_PARAMETER",
    "MAX_SHIFT_MODES",
    "MAX_SHIFT_SHAFTS",
    "MAX_TEETH",
    "MIN_TEETH",
    "NONNEGATIVE",
    "POSITIVE",
    "RESERVED_SYMBOLS",
    "SHIFT_TABLE_FIELDS",
    "STATE_TYPES",
    "SYMBOL_PATTERN",
    "TEETH",
    "TYPE_NAMES",
    "FieldReader",
    "Reader",
    "check_topology",
    "document_form",
    "exact",
    "generic_parameters",
    "is_number",
    "own_fields",
    "parameter_kind",
    "parse_topology",
    "read_document",
    "symbol_values",
    "symbols_used",
]
