"""The exact linear algebra the engine's reduction (core/reduction.py) runs in: two eliminations.

* :class:`ArithmeticElimination`, the model's: a cluster's rows of J_f in an :class:`Arithmetic` (sympy
  expressions or QQ elements), reduced with ``DomainMatrix`` in a small local field of the cluster's entries;
  a lone row solved for its latest state with the projection field's canonical quotients.
* :class:`FieldElimination`, the transmission analysis's: rows whose entries are elements of a given field
  already (``QQ``, or ``QQ(teeth)`` on FLINT polynomials, core/domains.py), reduced by
  :func:`reduced_row_echelon`, Gauss-Jordan elimination that skips zeros (sympy's ``QQ(symbols)`` runs on
  pure-Python polynomials, 10x slower on these small blocks).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, Protocol

from sympy.polys.matrices import DomainMatrix

from .arithmetic import Arithmetic, Element
from .domains import Field


def reduced_row_echelon(matrix: Sequence[Sequence[Any]], field: Field) -> tuple[list[list[Any]], list[int]]:
    """The reduced row echelon form of a small matrix of ``field`` elements, and its pivot columns.

    Gauss-Jordan elimination that skips the zeros (the blocks of a shift table's gears and their torque
    balances are small and sparse; ``DomainMatrix`` over ``QQ(symbols)`` runs on sympy's pure-Python
    polynomials, where ``field`` may be FLINT's).

    Parameters
    ----------
    matrix : sequence of sequences
        The rows, each of the same length, of elements of ``field``.
    field : Field
        Their field (its ``one``, and the elements' ``+ - * /`` and truth value).

    Returns
    -------
    rows : list of lists
        The reduced rows (as many as given; the rows past the rank are zero).
    pivots : list of int
        The pivot column of each nonzero row, ascending.

    Examples
    --------
    >>> from sympy.polys.domains import QQ
    >>> from gearspace.core.domains import RationalField
    >>> reduced_row_echelon([[QQ(2), QQ(4)], [QQ(1), QQ(2)]], RationalField(sympy_elements=False))
    ([[1, 2], [0, 0]], [0])
    """
    rows = [list(r) for r in matrix]
    n = len(rows[0]) if rows else 0
    pivots: list[int] = []
    for col in range(n):
        r = len(pivots)
        if r == len(rows):
            break
        pick = next((i for i in range(r, len(rows)) if rows[i][col]), None)
        if pick is None:
            continue
        rows[r], rows[pick] = rows[pick], rows[r]
        inverse = field.one / rows[r][col]
        rows[r] = [v * inverse if v else v for v in rows[r]]
        for i in range(len(rows)):
            if i != r and rows[i][col]:
                factor = rows[i][col]
                rows[i] = [a - factor * b if b else a for a, b in zip(rows[i], rows[r], strict=True)]
        pivots.append(col)
    return rows, pivots


class Block(Protocol):
    """A cluster's rows of J_f, columns in reverse state order, in the domain an elimination reduces in."""

    def rref(self) -> tuple[list[list[Any]], list[int]]:
        """The reduced row echelon form (entries in the block's domain) and its pivot columns."""
        ...

    def transpose(self) -> Block:
        """The rows as columns (which rows follow from earlier ones: the pivots of its reduced form)."""
        ...

    def back(self, value: Any) -> Element:
        """An entry of the reduced rows as an entry of J_x."""
        ...


class Elimination(Protocol):
    """Where the reduction of a cluster runs: J_x's ``one``, a lone row solved for its latest state, a block.

    Attributes
    ----------
    one : element
        The unit entry of J_x (a free state's own column).
    """

    one: Element

    def solve_row(self, row: dict[int, Element], last: int) -> Callable[[Element], Element]:
        """The map v -> -v / row[last]: the entries of J_x of a lone constraint row."""
        ...

    def block(self, rows: list[dict[int, Element]], columns: list[int]) -> Block:
        """The ``rows`` (state -> coefficient) over the states ``columns``, to reduce."""
        ...


class ArithmeticElimination:
    """The model's elimination in an arithmetic: canonical quotients for a lone row, ``DomainMatrix`` for a block.

    A lone row's quotients come from the arithmetic's projection field (canonical, whatever the arithmetic);
    a block is reduced by ``DomainMatrix`` in the arithmetic's local field of the block's entries.

    Parameters
    ----------
    ar : Arithmetic
        The arithmetic of the rows' coefficients (symbolic or numeric).
    """

    def __init__(self, ar: Arithmetic) -> None:
        self.ar = ar
        self.one = ar.one

    def solve_row(self, row: dict[int, Element], last: int) -> Callable[[Element], Element]:
        """The map v -> -v / row[last] in the projection field of the row's entries.

        Parameters
        ----------
        row : dict of int to element
            The constraint row (state -> coefficient).
        last : int
            Its latest state, the one it determines.
        """
        field = self.ar.projection_field(row.values())  # canonical quotients, whatever the arithmetic
        pivot = field.to(row[last])
        return lambda v: field.back(-field.to(v) / pivot)

    def block(self, rows: list[dict[int, Element]], columns: list[int]) -> DomainBlock:
        """The rows as a ``DomainMatrix`` in the local field of their entries.

        Parameters
        ----------
        rows : list of dict of int to element
            The cluster's constraint rows.
        columns : list of int
            The states, in the order of the matrix's columns.
        """
        local = self.ar.local(v for row in rows for v in row.values())
        K = local.domain
        matrix = DomainMatrix(
            [[local.to_domain(row[s]) if s in row else K.zero for s in columns] for row in rows],
            (len(rows), len(columns)),
            K,
        )
        return DomainBlock(matrix, local.from_domain)


class DomainBlock:
    """A block as a ``DomainMatrix``, reduced by sympy (FLINT's ``fmpq_mat`` over ``QQ``).

    Parameters
    ----------
    matrix : DomainMatrix
        The rows.
    back : callable
        A domain element as an element of the arithmetic.
    """

    def __init__(self, matrix: DomainMatrix, back: Callable[[Any], Element]) -> None:
        self.matrix = matrix
        self.back = back

    def rref(self) -> tuple[list[list[Any]], list[int]]:
        """``DomainMatrix.rref``: the reduced rows as lists, and the pivot columns."""
        reduced, pivots = self.matrix.rref()
        return reduced.to_list(), list(pivots)

    def transpose(self) -> DomainBlock:
        """The transposed block."""
        return DomainBlock(self.matrix.transpose(), self.back)


class FieldElimination:
    """The elimination in a given field whose elements the rows hold already (the transmission analysis's).

    Parameters
    ----------
    field : Field
        ``QQ`` or ``QQ(teeth)`` (core/domains.py); the rows' coefficients are its elements.
    """

    def __init__(self, field: Field) -> None:
        self.field = field
        self.one = field.one

    def solve_row(self, row: dict[int, Element], last: int) -> Callable[[Element], Element]:
        """The map v -> -v / row[last].

        Parameters
        ----------
        row : dict of int to element
            The constraint row (state -> coefficient).
        last : int
            Its latest state, the one it determines.
        """
        pivot = row[last]
        return lambda v: -v / pivot

    def block(self, rows: list[dict[int, Element]], columns: list[int]) -> FieldBlock:
        """The rows as a dense list of lists, zeros filled in.

        Parameters
        ----------
        rows : list of dict of int to element
            The cluster's constraint rows.
        columns : list of int
            The states, in the order of the matrix's columns.
        """
        zero = self.field.zero
        return FieldBlock([[row.get(s, zero) for s in columns] for row in rows], self.field)


class FieldBlock:
    """A block of field elements, reduced by :func:`reduced_row_echelon`.

    Parameters
    ----------
    matrix : list of lists
        The rows.
    field : Field
        The field of the entries.
    """

    def __init__(self, matrix: list[list[Any]], field: Field) -> None:
        self.matrix = matrix
        self.field = field

    def rref(self) -> tuple[list[list[Any]], list[int]]:
        """:func:`reduced_row_echelon` of the rows."""
        return reduced_row_echelon(self.matrix, self.field)

    def transpose(self) -> FieldBlock:
        """The transposed block."""
        return FieldBlock([list(col) for col in zip(*self.matrix, strict=True)], self.field)

    def back(self, value: Any) -> Element:
        """The entry as it is (J_x's entries are the field's elements).

        Parameters
        ----------
        value : element
            An entry of the reduced rows.
        """
        return value
