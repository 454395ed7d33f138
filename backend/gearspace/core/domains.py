"""Exact domains (algebraic fields, sympy's word) for Step II's products and the mass-matrix solve.

Two fields with one interface (``zero``, ``one``, ``to``/``back``/``export`` conversions,
``null_vector``):

(Longer than 600 lines on purpose: the two fields, their element types and the cluster solve share one
set of FLINT conversions and invariants, such as fractions kept in lowest terms; split, each half would need
the other's internals.)

* :class:`RationalField`: the rationals ``QQ`` (python-flint ``fmpq``), for numeric models and
  symbol-free blocks; ``solve`` and ``null_vector`` are ``DomainMatrix.lu_solve`` and
  ``DomainMatrix.nullspace`` over ``QQ`` (FLINT's ``fmpq_mat``).
* :class:`RationalFunctionField`: ``QQ(x_1, ..., x_n)`` as fractions of python-flint
  ``fmpz_mpoly`` polynomials in lowest terms. FLINT's multivariate gcd and exact division are
  what make symbolic models with multi-degree-of-freedom clusters (planetary transmissions)
  feasible: ``solve_cluster`` sums minors (Cauchy-Binet), or for large clusters clears
  denominators and takes the adjugate and determinant by fraction-free (Bareiss) Gauss-Jordan
  elimination (``_adj_det``), so the only gcds are one per entry of the result.

Elements support ``+ - * /``, unary ``-`` and truth value (nonzero).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from itertools import combinations
from typing import Any, Protocol

import flint
import sympy
from sympy.polys.domains import QQ
from sympy.polys.matrices import DomainMatrix
from sympy.polys.matrices.exceptions import DMNonInvertibleMatrixError

Row = list[Any]
# Factoring makes entries readable ((z_R + z_S)**2 rather than its expansion); beyond this many
# terms a polynomial is left expanded, since nobody reads it and factoring it costs.
FACTOR_TERMS_LIMIT = 400
# The Cauchy-Binet solve sums over row subsets of the cluster's J_x block; past this many
# subsets the fraction-free elimination is cheaper.
CAUCHY_BINET_SUBSETS_LIMIT = 20_000


class Field(Protocol):
    """What Step II needs of a field: its ``zero`` and ``one``, conversions, and a null vector."""

    zero: Any
    one: Any

    def to(self, element: Any) -> Any:
        """An element of the arithmetic (sympy or ``QQ``) as an element of this field."""
        ...

    def back(self, value: Any) -> Any:
        """An element of this field as an element of the arithmetic again."""
        ...

    def export(self, value: Any, denominator: Any = None) -> Any:
        """An element of this field as an entry of a result matrix.

        Parameters
        ----------
        value : Any
            The element.
        denominator : Factored or None
            Its denominator's factorization when known (a rational function field prints with it).
        """
        ...

    def null_vector(self, matrix: Sequence[Row]) -> Row:
        """The first vector of the null space of a singular square matrix, up to a scalar.

        It is the one of the matrix's first free column in reduced row echelon form.
        """
        ...


class RationalField:
    """QQ; elements convert from sympy Rationals or pass through as QQ elements.

    Parameters
    ----------
    sympy_elements : bool
        Whether the arithmetic's elements are sympy Rationals (symbol-free blocks of a symbolic
        model) rather than ``QQ`` elements already (numeric models).
    """

    def __init__(self, *, sympy_elements: bool) -> None:
        self.zero = QQ.zero
        self.one = QQ.one
        self.sympy_elements = sympy_elements

    def to(self, element: Any) -> Any:
        """The element as a ``QQ`` element."""
        return QQ.from_sympy(element) if self.sympy_elements else element

    def back(self, value: Any) -> Any:
        """The ``QQ`` element as a sympy Rational, or as it is in a numeric model."""
        return QQ.to_sympy(value) if self.sympy_elements else value

    def export(self, value: Any, denominator: Any = None) -> Any:
        """The element as a result entry, as :meth:`back` gives it (``denominator`` is not needed)."""
        return self.back(value)

    def null_vector(self, matrix: Sequence[Row]) -> Row:
        """The first vector of ``DomainMatrix.nullspace`` of a singular square matrix over ``QQ``."""
        n = len(matrix)
        return DomainMatrix([list(r) for r in matrix], (n, n), QQ).nullspace().to_list()[0]  # type: ignore[no-any-return]

    def solve(self, matrix: Sequence[Row], rhs: Sequence[Row]) -> list[Row] | None:
        """X with matrix @ X = rhs, or None when matrix is singular.

        ``DomainMatrix.lu_solve`` over ``QQ``: FLINT's ``fmpq_mat_solve`` (fraction-free for
        small matrices, Dixon p-adic lifting for large ones). A 1x1 system is one division.

        Parameters
        ----------
        matrix : sequence of Row
            A square matrix of ``QQ`` elements.
        rhs : sequence of Row
            The right-hand sides, one row per row of ``matrix`` (may have no columns).
        """
        n = len(matrix)
        if n == 1:
            pivot = matrix[0][0]
            return [[v / pivot for v in rhs[0]]] if pivot else None
        m = len(rhs[0]) if rhs else 0
        M = DomainMatrix([list(r) for r in matrix], (n, n), QQ)
        if not m:  # FLINT solves a system without right-hand sides even when M is singular
            return None if not M.det() else [[] for _ in range(n)]
        try:
            solution = M.lu_solve(DomainMatrix([list(r) for r in rhs], (n, m), QQ))
        except DMNonInvertibleMatrixError:
            return None
        return solution.to_list()  # type: ignore[no-any-return]


class PolyFraction:
    """An element of :class:`RationalFunctionField`: ``num / den`` with ``fmpz_mpoly`` parts.

    The constructor takes the parts as they are; :meth:`reduced` makes the canonical form,
    gcd(num, den) = 1 and den's leading coefficient > 0, which the arithmetic keeps.

    Not :class:`fractions.Fraction` (the plain rationals a document may hold): a fraction of two
    FLINT polynomials in the parameter symbols.

    Parameters
    ----------
    num, den : flint.fmpz_mpoly
        The numerator and the denominator, in one polynomial context.
    """

    __slots__ = ("den", "num")

    def __init__(self, num: Any, den: Any) -> None:
        self.num = num
        self.den = den

    @staticmethod
    def reduced(num: Any, den: Any) -> PolyFraction:
        """``num / den`` in lowest terms, with a positive leading coefficient in the denominator.

        Parameters
        ----------
        num, den : flint.fmpz_mpoly
            The numerator and the (nonzero) denominator.
        """
        if num.is_zero():
            return PolyFraction(num, den.context().constant(1))
        g = num.gcd(den)
        if not g.is_one():
            num, den = num / g, den / g
        if den.leading_coefficient() < 0:
            num, den = -num, -den
        return PolyFraction(num, den)

    @staticmethod
    def over_factors(num: Any, content: int, factors: Sequence[tuple[Any, int]]) -> tuple[PolyFraction, Factored]:
        """The fraction num / (content * prod f**e) in lowest terms, given the denominator's irreducible factors.

        Cancelling by trial division with the known factors is exact and far cheaper than a gcd
        of the expanded polynomials (a failing exact division stops at its first remainder term).

        Parameters
        ----------
        num : flint.fmpz_mpoly
            The numerator.
        content : int
            The denominator's integer content.
        factors : sequence of (flint.fmpz_mpoly, int)
            The denominator's irreducible factors and their exponents.

        Returns
        -------
        tuple of (PolyFraction, Factored)
            The fraction, and the factorization of the denominator that is left.
        """
        ctx = num.context()
        if num.is_zero():
            return PolyFraction(ctx.constant(0), ctx.constant(1)), Factored(1, ())
        kept: list[tuple[Any, int]] = []
        for factor, exponent in factors:
            left = exponent
            while left:
                try:
                    quotient = num / factor
                except Exception:  # not divisible (flint's DomainError)
                    break
                num, left = quotient, left - 1
            if left:
                kept.append((factor, left))
        g = math.gcd(int(num.content()), content)
        if g > 1:
            num, content = num / g, content // g
        den = ctx.constant(content)
        for factor, exponent in kept:
            den = den * factor**exponent
        if den.leading_coefficient() < 0:
            num, den, content = -num, -den, -content
        return PolyFraction(num, den), Factored(content, tuple(kept))

    def __add__(self, other: PolyFraction) -> PolyFraction:
        if self.den == other.den:
            return PolyFraction.reduced(self.num + other.num, self.den)
        return PolyFraction.reduced(self.num * other.den + other.num * self.den, self.den * other.den)

    def __sub__(self, other: PolyFraction) -> PolyFraction:
        return self + (-other)

    def __neg__(self) -> PolyFraction:
        return PolyFraction(-self.num, self.den)

    def __mul__(self, other: PolyFraction) -> PolyFraction:
        if self.num.is_zero() or other.num.is_zero():
            return PolyFraction(self.num.context().constant(0), self.den.context().constant(1))
        g1, g2 = self.num.gcd(other.den), other.num.gcd(self.den)
        num = (self.num / g1) * (other.num / g2)
        den = (self.den / g2) * (other.den / g1)
        if den.leading_coefficient() < 0:
            num, den = -num, -den
        return PolyFraction(num, den)

    def __truediv__(self, other: PolyFraction) -> PolyFraction:
        if other.num.is_zero():
            raise ZeroDivisionError("division by a zero rational function")
        return self * PolyFraction(other.den, other.num)

    def __bool__(self) -> bool:
        return not self.num.is_zero()

    def __eq__(self, other: object) -> bool:
        return isinstance(other, PolyFraction) and self.num == other.num and self.den == other.den

    def __hash__(self) -> int:
        return hash((str(self.num), str(self.den)))


@dataclass(frozen=True)
class Factored:
    """A polynomial as content * prod(factor**exponent), the factors irreducible and primitive."""

    content: int
    factors: tuple[tuple[Any, int], ...]


def factored(poly: Any) -> Factored:
    """The factorization of a FLINT polynomial into its content and irreducible factors."""
    content, factors = poly.factor()
    return Factored(int(content), tuple((f, int(e)) for f, e in factors))


@dataclass(frozen=True)
class Determinant:
    """det M_q of one rigid cluster (a PolyFraction) and its numerator's factorization."""

    value: PolyFraction
    numerator: Factored


@dataclass(frozen=True)
class Solution:
    """X with M X = R for a cluster's mass matrix M, each entry in lowest terms.

    Each entry comes with its denominator's factorization, which the compact symbolic form prints
    over det M.
    """

    rows: list[Row]
    denominators: list[list[Factored]]
    determinant: Determinant

    @property
    def singular(self) -> bool:
        """Whether M is singular (det M = 0), so there is no X."""
        return not self.determinant.value


class RationalFunction:
    """An entry of a symbolic result: a PolyFraction of its field, kept in FLINT.

    Printing reads the polynomials directly; the sympy expression is built only when asked for.

    Parameters
    ----------
    value : PolyFraction
        The entry.
    field : RationalFunctionField
        The field it belongs to (its symbols name the polynomials' variables).
    denominator : Factored or None
        The denominator's factorization, when known.
    """

    __slots__ = ("denominator", "field", "value")

    def __init__(self, value: PolyFraction, field: RationalFunctionField, denominator: Factored | None = None) -> None:
        self.value = value
        self.field = field
        self.denominator = denominator  # the denominator's factorization, when known

    @property
    def names(self) -> tuple[str, ...]:
        """The names of the field's symbols, the polynomials' variables in order."""
        return self.field.names

    def to_sympy(self) -> sympy.Expr:
        """The entry as a sympy expression (factored numerator over factored denominator)."""
        return self.field.back(self.value)

    def __bool__(self) -> bool:
        return bool(self.value)

    def __repr__(self) -> str:
        return f"RationalFunction(({self.value.num})/({self.value.den}))"


class RationalFunctionField:
    """QQ(symbols) on FLINT polynomials; converts from and to sympy expressions.

    Parameters
    ----------
    symbols : iterable of sympy.Symbol
        The field's symbols (ordered by name, lexicographic monomial order).
    """

    def __init__(self, symbols: Iterable[sympy.Symbol]) -> None:
        self.symbols = tuple(sorted(symbols, key=lambda s: s.name))
        self.ctx = flint.fmpz_mpoly_ctx.get(tuple(s.name for s in self.symbols), "lex")
        self.names = tuple(s.name for s in self.symbols)
        self.sympy_field = QQ.frac_field(*self.symbols)
        self.zero = PolyFraction(self.ctx.constant(0), self.ctx.constant(1))
        self.one = PolyFraction(self.ctx.constant(1), self.ctx.constant(1))
        self._gens = dict(zip(self.symbols, self.ctx.gens()))

    def _poly(self, sympy_poly: Any) -> tuple[Any, int]:
        """An integer FLINT polynomial and the factor that made its coefficients whole."""
        items = dict(sympy_poly.items())
        scale = math.lcm(1, *(int(c.denominator) for c in items.values()))
        return self.ctx.from_dict({m: int(c * scale) for m, c in items.items()}), scale

    def to(self, element: Any) -> PolyFraction:
        """A sympy rational function of ``self.symbols`` as a PolyFraction (FLINT arithmetic)."""
        if element.is_Symbol:
            return PolyFraction(self._gens[element], self.one.den)
        if element.is_Rational:
            return PolyFraction(self.ctx.constant(int(element.p)), self.ctx.constant(int(element.q)))
        if element.is_Add:
            total = self.zero
            for term in element.args:
                total = total + self.to(term)
            return total
        if element.is_Mul:
            product = self.one
            for factor in element.args:
                product = product * self.to(factor)
            return product
        if element.is_Pow and element.exp.is_Integer:
            base = self.to(element.base)
            exponent = int(element.exp)
            if exponent < 0:
                base, exponent = PolyFraction(base.den, base.num), -exponent
                if base.den.leading_coefficient() < 0:
                    base = PolyFraction(-base.num, -base.den)
            return PolyFraction(base.num**exponent, base.den**exponent)
        raise TypeError(f"not a rational function of the parameters: {element}")

    def export(self, value: PolyFraction, denominator: Factored | None = None) -> RationalFunction:
        """A result entry (printed from FLINT, converted to sympy on demand)."""
        return RationalFunction(value, self, denominator)

    def back(self, value: PolyFraction) -> sympy.Expr:
        """The sympy expression: factored numerator over factored denominator (canonical)."""
        return self._expr(value.num) / self._expr(value.den)

    def from_sympy_field(self, element: Any) -> sympy.Expr:
        """Present an element of ``self.sympy_field`` the same way as :meth:`back`."""
        num, num_scale = self._poly(element.numer)
        den, den_scale = self._poly(element.denom)
        return self.back(PolyFraction.reduced(num * den_scale, den * num_scale))

    def _expr(self, poly: Any) -> sympy.Expr:
        if poly.is_constant():
            return sympy.Integer(int(poly.leading_coefficient()) if not poly.is_zero() else 0)
        if len(poly) > FACTOR_TERMS_LIMIT:
            return self.expanded(poly)
        content, factors = poly.factor()
        return sympy.Mul(sympy.Integer(int(content)), *(sympy.Pow(self.expanded(f), e) for f, e in factors))

    def expanded(self, poly: Any) -> sympy.Expr:
        """The FLINT polynomial as an expanded sympy expression."""
        ring = self.sympy_field.field.ring
        return ring.from_dict({m: QQ(int(c)) for m, c in poly.to_dict().items()}).as_expr()

    def null_vector(self, matrix: Sequence[Row]) -> Row:
        """The first null vector of a singular square matrix, by Gauss-Jordan elimination on FLINT fractions.

        Not ``DomainMatrix.nullspace``: sympy's ``QQ(symbols)`` runs on pure-Python polynomials, and
        was 15-30x slower even on the 4x4 mass matrix of the 8-speed with all shift elements
        slipping (2-4 ms instead of 0.12).
        """
        n = len(matrix)
        rows = [list(r) for r in matrix]
        pivots: list[int] = []
        for col in range(n):  # to reduced row echelon form
            r = len(pivots)
            pivot = next((i for i in range(r, n) if rows[i][col]), None)
            if pivot is None:
                continue
            rows[r], rows[pivot] = rows[pivot], rows[r]
            inverse = self.one / rows[r][col]
            rows[r] = [v * inverse for v in rows[r]]
            for i in range(n):
                if i != r and rows[i][col]:
                    factor = rows[i][col]
                    rows[i] = [a - factor * b for a, b in zip(rows[i], rows[r])]
            pivots.append(col)
        free = next(c for c in range(n) if c not in pivots)
        vector = [self.zero] * n
        vector[free] = self.one
        for i, p in enumerate(pivots):
            vector[p] = -rows[i][free]
        return vector

    def solve_gram(self, G: Sequence[Row], weights: Sequence[PolyFraction], rhs: Sequence[Row]) -> Solution | None:
        """X with M X = rhs for M = G^T diag(weights) G (a cluster's M_q = J_x^T M_bar J_x).

        Cauchy-Binet: det M = sum over n-row subsets S of w_S det(G_S)^2, and each cofactor of M
        a like sum over (n-1)-row subsets. The minors of G are small polynomials in the teeth
        counts only, so no intermediate result is larger than the answer: eliminating on M
        itself must clear the teeth denominators first, which multiplies every intermediate
        polynomial by them (the 8-speed's 481-term determinant becomes 7,331 terms).

        Parameters
        ----------
        G : sequence of Row
            The cluster's J_x block, one row per state.
        weights : sequence of PolyFraction
            The diagonal of M_bar for those states.
        rhs : sequence of Row
            The right-hand sides, one row per coordinate.

        Returns
        -------
        Solution or None
            The solution (singular when det M = 0), or None when there are too many subsets for
            Cauchy-Binet (see :meth:`solve_cluster`).
        """
        n = len(rhs)
        one, zero = self.ctx.constant(1), self.ctx.constant(0)
        rows: list[list[Any]] = []  # rows of G scaled to polynomials
        weight_num: list[Any] = []
        weight_den: list[Any] = []
        for g, w in zip(G, weights):
            if not w or not any(g):
                continue
            scale = self._lcm(e.den for e in g)
            rows.append([e.num * (scale / e.den) for e in g])
            scaled = w * PolyFraction(one, scale * scale)
            weight_num.append(scaled.num)
            weight_den.append(scaled.den)
        N = len(rows)
        if n > N or math.comb(N, n) + n * (n + 1) // 2 * math.comb(N, n - 1) > CAUCHY_BINET_SUBSETS_LIMIT:
            return None
        memo: dict[tuple[tuple[int, ...], tuple[int, ...]], Any] = {}

        def minor(rs: tuple[int, ...], cs: tuple[int, ...]) -> Any:
            """The determinant of rows rs, columns cs of the scaled G (Laplace along the first row, memoized)."""
            if not rs:
                return one
            key = (rs, cs)
            value = memo.get(key)
            if value is None:
                value = zero
                first = rows[rs[0]]
                for p, c in enumerate(cs):
                    if first[c].is_zero():
                        continue
                    sub = minor(rs[1:], cs[:p] + cs[p + 1 :])
                    if not sub.is_zero():
                        value = value + first[c] * sub if p % 2 == 0 else value - first[c] * sub
                memo[key] = value
            return value

        def weighted_sum(terms: Iterator[tuple[tuple[int, ...], Any]]) -> PolyFraction:
            """The sum of w_S * p_S over subsets S, terms of equal denominators added as polynomials."""
            groups: dict[str, list[Any]] = {}
            for S, p in terms:
                if p.is_zero():
                    continue
                num, den = p, one
                for s in S:
                    num, den = num * weight_num[s], den * weight_den[s]
                key = str(den)
                if key in groups:
                    groups[key][0] += num
                else:
                    groups[key] = [num, den]
            if not groups:
                return self.zero
            common = self._lcm(den for _, den in groups.values())
            total = zero
            for num, den in groups.values():
                total += num * (common / den)
            return PolyFraction.reduced(total, common)

        columns = tuple(range(n))
        det = weighted_sum((S, minor(S, columns) ** 2) for S in combinations(range(N), n))
        if not det:
            return Solution([], [], Determinant(det, Factored(0, ())))
        without = [columns[:i] + columns[i + 1 :] for i in range(n)]
        adjugate: list[list[PolyFraction]] = [[self.zero] * n for _ in range(n)]
        for i in range(n):
            for j in range(i, n):  # M is symmetric, and so is its adjugate
                total = weighted_sum(
                    (T, minor(T, without[j]) * minor(T, without[i])) for T in combinations(range(N), n - 1)
                )
                adjugate[i][j] = adjugate[j][i] = total if (i + j) % 2 == 0 else -total
        det_numerator = factored(det.num)
        den_factors = {str(f): (f, e) for f, e in det_numerator.factors}
        out: list[Row] = []
        denominators: list[list[Factored]] = []
        factor_cache: dict[str, Factored] = {}
        for i in range(n):
            row: Row = []
            dens: list[Factored] = []
            for j in range(len(rhs[0]) if rhs else 0):
                products = [
                    (adjugate[i][k].num * rhs[k][j].num, adjugate[i][k].den * rhs[k][j].den)
                    for k in range(n)
                    if rhs[k][j] and adjugate[i][k]
                ]
                if not products:
                    row.append(self.zero)
                    dens.append(Factored(1, ()))
                    continue
                common = self._lcm(d for _, d in products)
                numerator = zero
                for p, d in products:
                    numerator += p * (common / d)
                # X_ij = numerator * det.den / (common * det.num); cancel factor by factor.
                key = str(common)
                common_factors = factor_cache.get(key)
                if common_factors is None:
                    common_factors = factor_cache[key] = factored(common)
                factors = dict(den_factors)
                for f, e in common_factors.factors:
                    k = str(f)
                    factors[k] = (f, factors[k][1] + e) if k in factors else (f, e)
                value, den = PolyFraction.over_factors(
                    numerator * det.den,
                    det_numerator.content * common_factors.content,
                    list(factors.values()),
                )
                row.append(value)
                dens.append(den)
            out.append(row)
            denominators.append(dens)
        return Solution(out, denominators, Determinant(det, det_numerator))

    def solve_cluster(
        self, matrix: Sequence[Row], rhs: Sequence[Row], G: Sequence[Row], weights: Sequence[PolyFraction]
    ) -> Solution | None:
        """X with M X = rhs for M = matrix = G^T diag(weights) G, with det M; None if M is singular.

        By Cauchy-Binet (:meth:`solve_gram`) when the subsets are few, else by the fraction-free
        adjugate and determinant of ``matrix``.

        Parameters
        ----------
        matrix : sequence of Row
            M itself.
        rhs : sequence of Row
            The right-hand sides, one row per row of M.
        G, weights
            M's factors, as :meth:`solve_gram` takes them.
        """
        solution = self.solve_gram(G, weights, rhs)
        if solution is not None:
            return None if solution.singular else solution
        solved = self._solve_adj_det(matrix, rhs)
        if solved is None:
            return None
        rows, det = solved
        cache: dict[str, Factored] = {}
        denominators = [[cache.setdefault(str(e.den), factored(e.den)) for e in row] for row in rows]
        return Solution(rows, denominators, Determinant(det, factored(det.num)))

    def _solve_adj_det(self, matrix: Sequence[Row], rhs: Sequence[Row]) -> tuple[list[Row], PolyFraction] | None:
        """X with matrix @ X = rhs and det(matrix), or None when matrix is singular.

        Rows of the matrix are scaled to polynomials (the same scaling on the rhs keeps X) and
        columns of the rhs likewise (undone at the end). Then X = adj(M) R / det(M) in
        polynomials, with the adjugate and determinant from :meth:`_adj_det`; the only gcds are
        one per entry of X.
        """
        n = len(matrix)
        m = len(rhs[0]) if rhs else 0
        constant = self.ctx.constant
        row_scale = [self._lcm(e.den for e in matrix[i]) for i in range(n)]
        scaled_rhs = [[e * PolyFraction(row_scale[i], constant(1)) for e in rhs[i]] for i in range(n)]
        col_scale = [self._lcm(scaled_rhs[i][j].den for i in range(n)) for j in range(m)]
        M = [[e.num * (row_scale[i] / e.den) for e in matrix[i]] for i in range(n)]
        R = [[scaled_rhs[i][j].num * (col_scale[j] / scaled_rhs[i][j].den) for j in range(m)] for i in range(n)]
        inverse = self._adj_det(M)
        if inverse is None:
            return None
        adjugate, determinant = inverse
        scale = constant(1)
        for r in row_scale:
            scale = scale * r
        det = PolyFraction.reduced(determinant, scale)
        out: list[Row] = []
        for i in range(n):
            row = []
            for j in range(m):
                total = constant(0)
                for k in range(n):
                    if not R[k][j].is_zero() and not adjugate[i][k].is_zero():
                        total += adjugate[i][k] * R[k][j]
                row.append(PolyFraction.reduced(total, determinant * col_scale[j]))
            out.append(row)
        return out, det

    def _adj_det(self, M: list[list[Any]]) -> tuple[list[list[Any]], Any] | None:
        """(adj(M), det(M)) of a square matrix of FLINT polynomials, as ``DomainMatrix.adj_det``; None if singular.

        Fraction-free (Bareiss) Gauss-Jordan elimination on [M | I]: every division is exact
        and every intermediate entry a minor of M, so nothing swells. It stays hand-written
        because sympy has no FLINT-backed multivariate domain: ``DomainMatrix.adj_det`` (or
        ``inv_den``, ``solve_den``) over ``ZZ[symbols]``/``QQ(symbols)`` runs on sympy's
        pure-Python polynomials (sympy 1.14: no ``fmpz_mpoly`` domain), far slower on the
        clusters that come here (more than ``CAUCHY_BINET_SUBSETS_LIMIT`` subsets: several
        degrees of freedom over many shafts, dozens of symbols).
        """
        n = len(M)
        constant = self.ctx.constant
        rows = [list(M[i]) + [constant(1) if i == j else constant(0) for j in range(n)] for i in range(n)]
        previous = constant(1)
        sign = 1
        for k in range(n):
            pivot = next((r for r in range(k, n) if not rows[r][k].is_zero()), None)
            if pivot is None:
                return None
            if pivot != k:
                rows[k], rows[pivot] = rows[pivot], rows[k]
                sign = -sign
            pk = rows[k]
            for i in range(n):
                if i == k:
                    continue
                ri = rows[i]
                factor = ri[k]
                rows[i] = [(pk[k] * ri[j] - factor * pk[j]) / previous if j != k else constant(0) for j in range(2 * n)]
            previous = pk[k]
        # Every diagonal entry is now d = sign * det(M); the right half is d * M^-1.
        if sign > 0:
            return [row[n:] for row in rows], rows[0][0]
        return [[-e for e in row[n:]] for row in rows], -rows[0][0]

    def _lcm(self, polys: Iterable[Any]) -> Any:
        common = self.ctx.constant(1)
        for p in polys:
            common = common * (p / common.gcd(p))
        return common
