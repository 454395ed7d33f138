"""Numbers and symbols: what a parameter may be, checked by its kind, as the exact value meant.

A parameter is a number or ``{"symbol": name, "value": number}`` (the value optional). JSON's
numbers, numpy's scalars and fractions are all read as the rational a person meant
(:func:`exact`) and checked against the schema's limits and the parameter's kind (nonnegative,
positive, a teeth count). A symbol name is matched against the schema's pattern and must not be a
Python keyword (the model's sympy text could not be read back); it stands for one value
throughout the document.
"""

from __future__ import annotations

import keyword
import math
import numbers
import re
from typing import Any

import numpy as np
import sympy

from ..component_table import COMPONENTS, LIMITS
from ..diagnostics import Code
from ..topology import Component, Parameter
from .reader import Reader, pointer_join, type_name

# The limits of the schema (component_table.py, generated from it).
SYMBOL_PATTERN = re.compile(LIMITS.symbol_pattern)
MAX_SYMBOL_LENGTH = LIMITS.symbol_max_length
# Names the pattern allows that sympy cannot read back as a symbol (``lambda*x`` is a syntax error).
RESERVED_SYMBOLS = frozenset(keyword.kwlist)
# Beyond these a number is a typo, and floats of the results would overflow.
MAX_PARAMETER = LIMITS.parameter_max
MAX_PARAMETER_EXACT = sympy.Integer(int(MAX_PARAMETER))
# The numbers JSON gives: they compare exactly with the limits without sympy (see read_number()).
PLAIN_NUMBERS = frozenset({int, float})
MIN_TEETH = LIMITS.teeth_min
MAX_TEETH = LIMITS.teeth_max

# A real number as is_number() accepts it, for the type checker (which knows neither float nor numpy's
# scalars as numbers.Real).
RealNumber = numbers.Real | float | np.floating[Any] | np.integer[Any]

# Parameter kinds: how a value is checked (x-gearspace-parameter-kind in the schema).
NONNEGATIVE, POSITIVE, TEETH = "nonnegative", "positive", "teeth"


def is_number(value: object) -> bool:
    """Whether the value is a real number, as JSON or the scientific Python stack gives it.

    That is ``int``, ``float``, numpy integer and float scalars, ``fractions.Fraction`` and any
    other :class:`numbers.Real`; not ``bool`` (nor ``numpy.bool_``), not complex.

    Parameters
    ----------
    value : object
        Anything a document may hold.

    Examples
    --------
    >>> import fractions, numpy as np
    >>> [is_number(v) for v in (1, 0.5, np.int64(3), np.float32(0.1), fractions.Fraction(1, 3))]
    [True, True, True, True, True]
    >>> [is_number(v) for v in (True, np.bool_(True), "1", 1j, None)]
    [False, False, False, False, False]
    """
    if type(value) in _PLAIN_NUMBERS:  # JSON's numbers: skip the slower ABC check
        return True
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


_PLAIN_NUMBERS = (int, float)


def is_finite(value: RealNumber) -> bool:
    """Not infinite, not NaN. Integers and fractions always are (and may be too large for a float)."""
    if type(value) is float:
        return math.isfinite(value)
    if type(value) is int or isinstance(value, numbers.Rational):
        return True
    if isinstance(value, np.floating):
        return bool(np.isfinite(value))
    try:
        return math.isfinite(float(value))
    except (OverflowError, ValueError):
        return False


def show_number(value: RealNumber) -> str:
    """A number for a message: as Python prints it (``0.1``, ``1/3``), a huge integer by its size."""
    try:
        text = str(value)
    except ValueError:  # an int of more than 4300 digits
        size = abs(int(value)).bit_length() if isinstance(value, numbers.Integral) else 0
        return f"a whole number of about {int(size * math.log10(2))} digits"
    return text if len(text) <= 40 else f"{text[:20]}...({len(text)} characters)"


def exact(value: RealNumber) -> sympy.Rational:
    """The rational a person meant by a number: ``0.1`` is 1/10, not the float's binary value.

    A float is read as the shortest decimal that reads back as the same float. Integers (numpy's
    too) are taken as they are, and so are fractions (:class:`numbers.Rational` such as
    ``fractions.Fraction``): they are exact already. A numpy float is read like a Python
    float in its own precision: ``np.float64(0.1)`` is ``0.1``, and so is ``np.float32(0.1)``
    (its shortest decimal, not the float64 ``0.10000000149011612`` it widens to). Any other real
    (``sympy.Float``, ...) is taken as the Python float it converts to.

    Examples
    --------
    >>> import fractions, numpy as np
    >>> exact(0.1), exact(np.float64(0.1)), exact(np.float32(0.1)), exact(np.int64(7))
    (1/10, 1/10, 1/10, 7)
    >>> exact(fractions.Fraction(1, 3)), exact(2.5e-3)
    (1/3, 1/400)
    """
    if type(value) is float:
        return sympy.Rational(repr(value))
    if isinstance(value, numbers.Integral):
        return sympy.Integer(int(value))
    if isinstance(value, numbers.Rational):
        return sympy.Rational(int(value.numerator), int(value.denominator))
    if isinstance(value, float):  # also numpy.float64, a subclass of float (whose repr is "np.float64(...)")
        return sympy.Rational(repr(float(value)))
    if isinstance(value, np.floating):
        return sympy.Rational(np.format_float_scientific(value, unique=True, trim="-"))
    return sympy.Rational(repr(float(value)))


def read_parameter(reader: Reader, raw: object, kind: str, cid: str, what: str, path: str) -> Parameter | None:
    """The parameter ``raw`` of the component ``cid``, checked; ``None`` after reporting what is wrong.

    Parameters
    ----------
    reader : Reader
        Collects the diagnostics.
    raw : object
        A number or a symbol object (``{"symbol": ..., "value": ...}``).
    kind : str
        How the value is checked: NONNEGATIVE, POSITIVE or TEETH.
    cid : str
        The component's id.
    what : str
        The parameter's name in messages (``"inertia"``).
    path : str
        The parameter's JSON pointer.
    """
    if is_number(raw):
        value = read_number(reader, raw, kind, cid, what, path)
        return None if value is None else Parameter(None, value)
    if isinstance(raw, dict):
        extra = set(raw) - {"symbol", "value"}
        if extra:
            reader.err(
                Code.UNKNOWN_FIELD,
                f"The {what} of '{cid}' has unknown field(s) {sorted(extra)}; a parameter is a "
                'number or {"symbol": name, "value": number}.',
                [cid],
                path,
            )
            return None
        symbol = raw.get("symbol")
        if not isinstance(symbol, str) or not SYMBOL_PATTERN.fullmatch(symbol) or len(symbol) > MAX_SYMBOL_LENGTH:
            shown = repr(symbol)[:80]
            reader.err(
                Code.INVALID_SYMBOL_NAME,
                f"The {what} of '{cid}' has the symbol name {shown}: a symbol name starts with a "
                "letter and has only letters, digits and underscores (e.g. J_1).",
                [cid],
                pointer_join(path, "symbol"),
            )
            return None
        if symbol in RESERVED_SYMBOLS:
            reader.err(
                Code.INVALID_SYMBOL_NAME,
                f"The {what} of '{cid}' has the symbol name '{symbol}', a Python keyword: the model's "
                f"sympy text could not be read back with it. Choose another name (e.g. {symbol}_1).",
                [cid],
                pointer_join(path, "symbol"),
            )
            return None
        if "value" not in raw or raw["value"] is None:
            return Parameter(symbol, None)
        value = read_number(reader, raw["value"], kind, cid, what, pointer_join(path, "value"))
        if value is None or not note_symbol_value(reader, symbol, value, cid, pointer_join(path, "value")):
            return None
        return Parameter(symbol, value)
    reader.err(
        Code.INVALID_PARAMETER,
        f"The {what} of '{cid}' must be a number or a symbol object like "
        f'{{"symbol": "J_1", "value": 0.5}}, not {type_name(raw)}.',
        [cid],
        path,
    )
    return None


def read_number(reader: Reader, raw: object, kind: str, cid: str, what: str, path: str) -> sympy.Rational | None:
    """The exact value of the number ``raw``, checked against the limits and its ``kind``.

    ``None`` after reporting what is wrong; the parameters are as :func:`read_parameter` takes them.
    """
    if not is_number(raw):
        reader.err(
            Code.INVALID_PARAMETER, f"The {what} of '{cid}' must be a number, not {type_name(raw)}.", [cid], path
        )
        return None
    assert isinstance(raw, numbers.Real)
    if not is_finite(raw):
        reader.err(
            Code.INVALID_PARAMETER,
            f"The {what} of '{cid}' must be a finite number, not {show_number(raw)}.",
            [cid],
            path,
        )
        return None
    value = exact(raw)  # the checks compare exact values, whatever type the number came as
    # JSON's numbers (Python int and float) compare exactly with the integer limits as they
    # are; sympy comparisons cost more than the rest of the parse of a large document
    plain = raw.__class__ in PLAIN_NUMBERS
    probe: Any = raw if plain else value
    if kind == TEETH:
        whole = raw.is_integer() if plain and isinstance(raw, float) else value.q == 1
        if not whole or probe < MIN_TEETH:
            reader.err(
                Code.INVALID_TEETH_COUNT,
                f"The {what} of '{cid}' is {show_number(raw)}: a number of teeth is a whole number of at least 1.",
                [cid],
                path,
            )
            return None
        if probe > MAX_TEETH:
            reader.err(
                Code.PARAMETER_TOO_LARGE,
                f"The {what} of '{cid}' ({show_number(raw)}) is above {MAX_TEETH}.",
                [cid],
                path,
            )
            return None
        return value
    if abs(probe) > (MAX_PARAMETER if plain else MAX_PARAMETER_EXACT):
        reader.err(
            Code.PARAMETER_TOO_LARGE,
            f"The {what} of '{cid}' ({show_number(raw)}) is larger than {MAX_PARAMETER:g}; check its unit.",
            [cid],
            path,
        )
        return None
    if kind == POSITIVE and probe <= 0:
        reader.err(
            Code.NONPOSITIVE_STIFFNESS,
            f"The {what} of '{cid}' is {show_number(raw)}: it must be greater than zero (a shaft without "
            "stiffness transmits nothing; remove it instead).",
            [cid],
            path,
        )
        return None
    if kind == NONNEGATIVE and probe < 0:
        reader.err(
            Code.NEGATIVE_PARAMETER,
            f"The {what} of '{cid}' is {show_number(raw)}: it cannot be negative.",
            [cid],
            path,
        )
        return None
    return value


def note_symbol_value(reader: Reader, symbol: str, value: sympy.Rational, cid: str, path: str) -> bool:
    """Remember the first value of a symbol; False (and an error) when it had another one."""
    first = reader.symbol_values.get(symbol)
    if first is None:
        reader.symbol_values[symbol] = (value, cid, path)
        return True
    if first[0] != value:
        reader.err(
            Code.CONFLICTING_SYMBOL_VALUES,
            f"The symbol {symbol} has the value {first[0]} at '{first[1]}' but {value} at '{cid}': "
            "one symbol stands for one value.",
            sorted({first[1], cid}),
            path,
        )
        return False
    return True


def parameter_kind(ctype: str, name: str) -> str:
    """The kind of a parameter of ``Component.parameters()`` ("teeth_planets/0" is a teeth count)."""
    return next(p.kind for p in COMPONENTS[ctype].parameters if p.name == name.split("/")[0])


def check_symbol_kinds(reader: Reader, components: list[Component]) -> None:
    """A symbol used as a teeth count must have a whole value wherever it has one."""
    teeth_symbols: dict[str, str] = {}
    for c in components:
        for name, param in c.parameters().items():
            if parameter_kind(c.type, name) == TEETH and param.symbol is not None:
                teeth_symbols.setdefault(param.symbol, c.id)
    for symbol, cid in teeth_symbols.items():
        entry = reader.symbol_values.get(symbol)
        if entry is not None and (entry[0].q != 1 or entry[0] < 1):
            reader.err(
                Code.INVALID_TEETH_COUNT,
                f"The symbol {symbol} counts teeth of '{cid}', so its value must be a whole number of at least 1, not {entry[0]}.",
                sorted({cid, entry[1]}),
                entry[2],
            )
