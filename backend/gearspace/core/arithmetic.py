"""The two exact arithmetics the engine runs in.

* :class:`SymbolicArithmetic`: entries are sympy expressions (rational functions of the
  parameter symbols). Linear algebra on a group of entries runs in a *local* field
  ``QQ(symbols of that group)`` with ``DomainMatrix``: one small field per rigid cluster keeps
  polynomial arithmetic (and its gcds) in a handful of variables however large the drivetrain.
* :class:`NumericArithmetic`: every parameter has a value; entries are exact rationals of the
  domain ``QQ`` (python-flint's ``fmpq`` when installed), floats appear only in the output.

Both expose the same small interface, so Step I and Step II are written once.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

import sympy
from sympy.polys.domains import QQ
from sympy.polys.domains.domain import Domain

from .domains import Field, RationalField, RationalFunctionField
from .topology import Parameter

Element = Any  # a sympy Expr (symbolic) or a QQ element (numeric)


@dataclass(frozen=True)
class Local:
    """A field to do linear algebra in, with conversions to and from the arithmetic's elements."""

    domain: Domain
    to_domain: Callable[[Element], Any]
    from_domain: Callable[[Any], Element]


class SymbolicArithmetic:
    """Entries are sympy expressions: rational functions of the parameter symbols."""

    def __init__(self) -> None:
        self.zero: Element = sympy.Integer(0)
        self.one: Element = sympy.Integer(1)

    def param(self, p: Parameter) -> Element:
        """The parameter as an entry: its symbol, or its exact value if it has no symbol."""
        return p.symbolic()

    def div(self, a: Element, b: Element) -> Element:
        """The quotient ``a / b``, left unsimplified (the local fields cancel common factors)."""
        return sympy.Mul(a, sympy.Pow(b, -1))

    def neg(self, a: Element) -> Element:
        """The negation ``-a``."""
        return -a

    def is_zero(self, a: Element) -> bool:
        """Whether the entry is structurally zero."""
        return bool(a == 0)

    def local(self, elements: Iterable[Element]) -> Local:
        """The field ``QQ(symbols of the elements)`` to run ``DomainMatrix`` algebra on a group of entries in.

        Parameters
        ----------
        elements : iterable of Element
            The entries the linear algebra will see (one rigid cluster's, one block's).

        Returns
        -------
        Local
            ``QQ`` itself if the entries have no symbol, else the smallest rational function field holding them.
        """
        symbols: set[sympy.Symbol] = set()
        for e in elements:
            symbols |= e.free_symbols
        if not symbols:
            return Local(QQ, QQ.from_sympy, QQ.to_sympy)
        functions = RationalFunctionField(symbols)
        field = functions.sympy_field
        return Local(field, field.from_sympy, functions.from_sympy_field)

    def projection_field(self, elements: Iterable[Element]) -> Field:
        """The field whose canonical quotients reduce the elements (the projection of Step II runs in it).

        Parameters
        ----------
        elements : iterable of Element
            The entries to be combined.

        Returns
        -------
        Field
            The rationals (with sympy elements) if the entries have no symbol, else the rational functions of
            their symbols.
        """
        symbols: set[sympy.Symbol] = set()
        for e in elements:
            symbols |= e.free_symbols
        if not symbols:
            return RationalField(sympy_elements=True)
        return RationalFunctionField(symbols)


class NumericArithmetic:
    """Every parameter has a value: entries are exact rationals of ``QQ``.

    Parameters
    ----------
    values : dict of str to sympy.Rational or None
        The value of each parameter symbol (None: the document gives it none, so using it is an error).
    """

    def __init__(self, values: dict[str, sympy.Rational | None]) -> None:
        self.values = values
        self.zero: Element = QQ.zero
        self.one: Element = QQ.one
        self._local = Local(QQ, _identity, _identity)
        self._field = RationalField(sympy_elements=False)

    def param(self, p: Parameter) -> Element:
        """The parameter's value as an exact rational.

        Raises
        ------
        ValueError
            If the parameter is a symbol without a value.
        """
        value = p.value if p.symbol is None else self.values.get(p.symbol)
        if value is None:
            raise ValueError(f"parameter {p.symbol} has no value")
        return QQ(int(value.p), int(value.q))

    def div(self, a: Element, b: Element) -> Element:
        """The exact quotient ``a / b``."""
        return a / b

    def neg(self, a: Element) -> Element:
        """The negation ``-a``."""
        return -a

    def is_zero(self, a: Element) -> bool:
        """Whether the rational is zero."""
        return not a

    def local(self, elements: Iterable[Element]) -> Local:
        """``QQ`` for every group of entries (the elements are already in it)."""
        return self._local

    def projection_field(self, elements: Iterable[Element]) -> Field:
        """The rationals for every group of entries."""
        return self._field


def _identity(a: Any) -> Any:
    return a


Arithmetic = SymbolicArithmetic | NumericArithmetic
