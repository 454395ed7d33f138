"""Symbolic entries as sympy text and LaTeX, printed straight from FLINT polynomials.

Building sympy trees from large polynomials and printing those is what made large symbolic
answers slow (the 8-speed with its shift elements slipping: ~16 s). Terms and coefficients are
right there in a FLINT polynomial, so the text is written from them directly, through a small
tree of sums and products that both printers share.

Two styles (the answer's ``symbolic_form``):

* ``compact``: a polynomial in the physical parameters (inertias, dampings, stiffnesses) is
  written collected by them, each coefficient (a polynomial in the teeth counts) factored:
  ``J_3*J_4*z_pS**2 + J_4*J_5*(z_pR + z_pS)**2`` rather than five expanded terms. A whole
  polynomial that factors is written as its factors.
* ``expanded``: each polynomial as its irreducible factors when it has at most
  ``FACTOR_TERMS_LIMIT`` terms, else expanded (what sympy would print for the same entry).

The text is sympy's syntax (``*``, ``**``, ``/``): ``sympy.sympify`` reads it back, with the
parameter symbols and the names of the answer's definitions as the only names.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Literal, Union

import flint
import sympy

from .domains import FACTOR_TERMS_LIMIT, Factored, PolyFraction, RationalFunction, RationalFunctionField

SymbolicForm = Literal["compact", "expanded"]
SYMBOLIC_FORMS: tuple[SymbolicForm, ...] = ("compact", "expanded")

Base = Union[str, "Sum"]  # a symbol's name, or a parenthesized sum


@dataclass(frozen=True)
class Term:
    """A product term, coefficient * prod(base**exponent); the coefficient a nonzero integer."""

    coefficient: int
    factors: tuple[tuple[Base, int], ...] = ()


@dataclass(frozen=True)
class Sum:
    """A sum of terms, in printing order (no terms: zero); a base of a term when parenthesized."""

    terms: tuple[Term, ...]


ZERO = Sum(())
ONE = Sum((Term(1),))


@dataclass(frozen=True)
class Style:
    """How entries are printed: the symbolic form, and what a compact polynomial is collected by.

    Attributes
    ----------
    form : {"compact", "expanded"}
        The answer's ``symbolic_form``.
    collect : frozenset of str
        The symbol names a compact polynomial is collected by (the physical parameters).
    """

    form: SymbolicForm
    collect: frozenset[str]  # the names a compact polynomial is collected by


@dataclass(frozen=True)
class Text:
    """One printed entry: sympy text and LaTeX."""

    sympy: str
    latex: str


# -- polynomials to sums and products ------------------------------------------------------------


_factorizations: dict[tuple[tuple[str, ...], str, bool], Factored] = {}
# Irreducible factors found so far, per context: most teeth-count coefficients are products of
# a few recurring ones ((z_R2 + z_S2)**2 ...), which trial division finds far faster than FLINT's
# factoring (a failing exact division stops at once).
_seen_factors: dict[tuple[str, ...], list[Any]] = {}
SEEN_FACTORS_LIMIT = 400
# The compact form does not prove a large polynomial irreducible (FLINT's factoring is the slow
# part of printing): past this many terms it splits off the monomial and the factors seen before.
COMPACT_FACTOR_TERMS = 60


def factor(poly: Any, complete: bool = True) -> Factored:
    """Content and factors of a FLINT polynomial, remembered by its text across entries and requests.

    Parameters
    ----------
    poly : flint.fmpz_mpoly
        The polynomial.
    complete : bool
        Whether the factors must be irreducible; if not, a large polynomial only has its monomial
        and the factors seen before split off (the compact form's shortcut).
    """
    names = tuple(poly.context().names())
    key = (names, str(poly), complete)
    known = _factorizations.get(key)
    if known is None:
        if len(_factorizations) > 50_000:
            _factorizations.clear()
        known = _factorizations[key] = _factor(poly, names, complete)
    return known


def _factor(poly: Any, names: tuple[str, ...], complete: bool = True) -> Factored:
    ctx = poly.context()
    gens = ctx.gens()
    if len(poly) == 1:  # a monomial: its variables are its factors
        exponents = poly.monoms()[0]
        return Factored(int(poly.leading_coefficient()), tuple((gens[i], e) for i, e in enumerate(exponents) if e))
    monomial = poly.term_content()  # the integer content times the monomial content, positive
    rest = poly / monomial
    found: list[tuple[Any, int]] = [(gens[i], e) for i, e in enumerate(monomial.monoms()[0]) if e]
    content = int(monomial.leading_coefficient())
    if names not in _seen_factors and len(_seen_factors) > 256:
        _seen_factors.clear()
    seen = _seen_factors.setdefault(names, [])
    for f in seen:
        if len(rest) < len(f):
            continue
        exponent = 0
        while True:
            try:
                quotient = rest / f
            except Exception:  # not divisible (flint's DomainError)
                break
            rest, exponent = quotient, exponent + 1
        if exponent:
            found.append((f, exponent))
            if len(rest) == 1:
                break
    if rest.is_constant():
        return Factored(content * int(rest.leading_coefficient()), tuple(found))
    if not complete:
        sign = -1 if rest.leading_coefficient() < 0 else 1
        return Factored(content * sign, (*tuple(found), (rest * sign, 1)))
    leftover_content, leftover = _flint_factor(rest)
    if len(seen) < SEEN_FACTORS_LIMIT:
        seen.extend(f for f, _ in leftover)
        seen.sort(key=len)
    return Factored(content * leftover_content, tuple(found) + tuple(leftover))


def _flint_factor(poly: Any) -> tuple[int, list[tuple[Any, int]]]:
    ctx = poly.context()
    used = tuple(name for name, d in zip(ctx.names(), poly.degrees()) if d)
    if len(used) < ctx.nvars():
        # FLINT factors several times faster in a context of only the variables used.
        small = flint.fmpz_mpoly_ctx.get(used, "lex")
        content, factors = poly.project_to_context(small).factor()
        return int(content), [(f.project_to_context(ctx), int(e)) for f, e in factors]
    content, factors = poly.factor()
    return int(content), [(f, int(e)) for f, e in factors]


def _monomial(names: tuple[str, ...], exponents: Sequence[int]) -> tuple[tuple[Base, int], ...]:
    return tuple((names[i], e) for i, e in enumerate(exponents) if e)


class PolynomialPrinter:
    """Sums and products for the polynomials of one FLINT context in one style."""

    def __init__(self, ctx: Any, style: Style) -> None:
        self.ctx = ctx
        self.names: tuple[str, ...] = tuple(ctx.names())
        self.style = style
        self.collected = [i for i, name in enumerate(self.names) if name in style.collect]

    def polynomial(self, poly: Any) -> Sum:
        """The polynomial as a sum; a single product term when it factors."""
        if poly.is_zero():
            return ZERO
        if poly.is_constant():
            return Sum((Term(int(poly.leading_coefficient())),))
        if len(poly) <= FACTOR_TERMS_LIMIT:
            f = factor(poly, complete=self.style.form == "expanded" or len(poly) <= COMPACT_FACTOR_TERMS)
            if len(f.factors) > 1 or f.factors[0][1] > 1 or abs(f.content) != 1:
                return Sum((self.product(f),))
        return self.irreducible(poly)

    def product(self, f: Factored) -> Term:
        """The term content * prod(f_i**e_i): symbols first (by name), then sums (shortest first)."""
        symbols: list[tuple[Base, int]] = []
        sums: list[tuple[int, str, tuple[Base, int]]] = []
        for poly, exponent in f.factors:
            if len(poly) == 1 and poly.leading_coefficient() == 1:
                symbols.extend((name, e * exponent) for name, e in _monomial(self.names, poly.monoms()[0]))
            else:
                sums.append((len(poly), str(poly), (self.irreducible(poly), exponent)))
        symbols.sort(key=lambda item: str(item[0]))
        sums.sort(key=lambda item: (item[0], item[1]))
        return Term(f.content, tuple(symbols) + tuple(s for _, _, s in sums))

    def irreducible(self, poly: Any) -> Sum:
        """A polynomial that is not factored further: collected (compact) or expanded."""
        if self.style.form == "compact" and self.collected:
            groups: dict[tuple[int, ...], dict[tuple[int, ...], int]] = {}
            for exponents, c in poly.terms():
                key = tuple(exponents[i] for i in self.collected)
                rest = list(exponents)
                for i in self.collected:
                    rest[i] = 0
                groups.setdefault(key, {})[tuple(rest)] = int(c)
            if 1 < len(groups) < len(poly):
                return Sum(tuple(self._group(key, terms) for key, terms in groups.items()))
        return Sum(tuple(Term(int(c), _monomial(self.names, e)) for e, c in poly.terms()))

    def _group(self, key: tuple[int, ...], terms: dict[tuple[int, ...], int]) -> Term:
        monomial = tuple((self.names[i], e) for i, e in zip(self.collected, key) if e)
        coefficient = self.ctx.from_dict(terms)
        if coefficient.is_constant():
            return Term(int(coefficient.leading_coefficient()), monomial)
        if len(coefficient) <= FACTOR_TERMS_LIMIT:
            product = self.product(factor(coefficient))
            return Term(product.coefficient, monomial + product.factors)
        return Term(1, (*monomial, (self.irreducible(coefficient), 1)))


@lru_cache(maxsize=256)
def polynomial_printer(ctx: Any, style: Style) -> PolynomialPrinter:
    """The printer of one FLINT context's polynomials in one style, made once (cached)."""
    return PolynomialPrinter(ctx, style)


# -- rendering ---------------------------------------------------------------------------------


@lru_cache(maxsize=10_000)
def symbol_latex(name: str) -> str:
    """A symbol's LaTeX as sympy writes it (``z_S`` is ``z_{S}``), cached."""
    return str(sympy.latex(sympy.Symbol(name)))


def _term_str(term: Term) -> str:
    """The term without its sign."""
    parts = [] if abs(term.coefficient) == 1 and term.factors else [str(abs(term.coefficient))]
    for base, exponent in term.factors:
        text = base if isinstance(base, str) else f"({_sum_str(base)})"
        parts.append(text if exponent == 1 else f"{text}**{exponent}")
    return "*".join(parts)


def _sum_str(s: Sum) -> str:
    return _joined(s, _term_str, "-")


def _joined(s: Sum, term_text: Callable[[Term], str], leading_minus: str) -> str:
    """The terms of a sum joined by their signs (each term printed without its own)."""
    if not s.terms:
        return "0"
    out = []
    for k, term in enumerate(s.terms):
        sign = term.coefficient < 0
        out.append((leading_minus if sign else "") if k == 0 else (" - " if sign else " + "))
        out.append(term_text(term))
    return "".join(out)


def _term_latex(term: Term) -> str:
    parts = [] if abs(term.coefficient) == 1 and term.factors else [str(abs(term.coefficient))]
    for base, exponent in term.factors:
        if isinstance(base, str):
            text = symbol_latex(base)
            if exponent != 1 and "^" in text:
                text = rf"\left({text}\right)"
        else:
            text = rf"\left({_sum_latex(base)}\right)"
        parts.append(text if exponent == 1 else f"{text}^{{{exponent}}}")
    return " ".join(parts)


def _sum_latex(s: Sum) -> str:
    return _joined(s, _term_latex, "- ")


def _is_atom(s: Sum) -> bool:
    """Whether the sum needs no parentheses as a denominator (``a/x**2`` is ``a/(x**2)``).

    That is a positive integer, a power of a symbol or of a parenthesized sum.
    """
    if len(s.terms) != 1:
        return False
    term = s.terms[0]
    if not term.factors:
        return term.coefficient > 0
    return term.coefficient == 1 and len(term.factors) == 1


def _bare_latex(s: Sum) -> str:
    """A sum's LaTeX where it stands alone (a fraction's numerator or denominator).

    A single parenthesized sum loses its parentheses.
    """
    if len(s.terms) == 1:
        term = s.terms[0]
        if term.coefficient == 1 and len(term.factors) == 1:
            base, exponent = term.factors[0]
            if exponent == 1 and not isinstance(base, str):
                return _sum_latex(base)
    return _sum_latex(s)


def fraction_text(num: Sum, den: Sum, definition: tuple[str, str] | None = None) -> Text:
    """The fraction num / (den * definition) as sympy text and LaTeX.

    Parameters
    ----------
    num, den : Sum
        The numerator and the denominator.
    definition : (str, str) or None
        The name and the LaTeX of a definition the denominator is written with.
    """
    if not num.terms:
        return Text("0", "0")
    den_is_one = den == ONE
    if den_is_one and definition is None:
        return Text(_sum_str(num), _sum_latex(num))
    # The denominator as one product: its factors, then the definition's name.
    if definition is None:
        den_str, den_latex, atom = _sum_str(den), _bare_latex(den), _is_atom(den)
    else:
        name, name_latex = definition
        if den_is_one:
            den_str, den_latex, atom = name, name_latex, True
        else:
            single = len(den.terms) == 1
            den_str = (_sum_str(den) if single else "(" + _sum_str(den) + ")") + "*" + name
            den_latex = (_sum_latex(den) if single else r"\left(" + _sum_latex(den) + r"\right)") + " " + name_latex
            atom = False
    if len(num.terms) == 1:
        term = num.terms[0]
        negative = term.coefficient < 0
        num_str = ("-" if negative else "") + _term_str(term)
        num_latex = _bare_latex(Sum((Term(abs(term.coefficient), term.factors),)))
        latex = ("- " if negative else "") + rf"\frac{{{num_latex}}}{{{den_latex}}}"
    else:
        num_str = f"({_sum_str(num)})"
        latex = rf"\frac{{{_sum_latex(num)}}}{{{den_latex}}}"
    return Text(f"{num_str}/{den_str if atom else '(' + den_str + ')'}", latex)


def definition_product_text(coefficient: Sum, name: tuple[str, str], den: Sum) -> Text:
    """The text of coefficient * name / den: a determinant written with its definition's name.

    Parameters
    ----------
    coefficient : Sum
        A one-term sum: the determinant's integer content.
    name : (str, str)
        The definition's name and its LaTeX.
    den : Sum
        The determinant's denominator.
    """
    num = Sum((Term(coefficient.terms[0].coefficient, (*coefficient.terms[0].factors, (name[0], 1))),))
    text = fraction_text(num, den)
    return Text(text.sympy, text.latex.replace(_term_latex(Term(1, ((name[0], 1),))), name[1]))


# -- entries -----------------------------------------------------------------------------------


@dataclass(frozen=True)
class Definition:
    """A name for the shared denominator of a cluster's rows of A and B: ``name`` = ``polynomial``.

    The polynomial is the numerator of det M_q of the cluster, without its integer content.
    """

    name: str
    latex: str
    coordinates: tuple[int, ...]  # global coordinate indices of the cluster
    polynomial: Any  # fmpz_mpoly, primitive
    factors: Factored  # polynomial = prod f**e (content 1)
    determinant: PolyFraction  # det M_q = content * polynomial / determinant.den
    content: int
    field: RationalFunctionField
    key: str  # the polynomial's text: tells definitions of the same name apart in caches

    def text(self, style: Style) -> Text:
        """The polynomial as text and LaTeX (the right side of the definition) in the given style."""
        polys = polynomial_printer(self.field.ctx, style)
        (first, exponent), *others = self.factors.factors
        body = polys.irreducible(first) if not others and exponent == 1 else Sum((polys.product(self.factors),))
        return Text(_sum_str(body), _sum_latex(body))

    def divides(self, den: Factored) -> Factored | None:
        """The factors of den / polynomial if the polynomial divides den; else None."""
        left = [[f, e] for f, e in den.factors]
        for f, e in self.factors.factors:
            entry = next((item for item in left if len(item[0]) == len(f) and item[0] == f), None)
            if entry is None or entry[1] < e:
                return None
            entry[1] -= e
        return Factored(den.content, tuple((f, e) for f, e in left if e))

    def to_sympy(self) -> sympy.Expr:
        """The polynomial as an expanded sympy expression."""
        return self.field.expanded(self.polynomial)


_sympy_fields: dict[frozenset[str], RationalFunctionField] = {}


def _field_of(expr: sympy.Expr) -> RationalFunctionField:
    names = frozenset(s.name for s in expr.free_symbols)
    field = _sympy_fields.get(names)
    if field is None:
        if len(_sympy_fields) > 1000:
            _sympy_fields.clear()
        field = _sympy_fields[names] = RationalFunctionField(expr.free_symbols)
    return field


@lru_cache(maxsize=100_000)
def _number_text(value: sympy.Rational) -> Text:
    return Text(str(value), str(sympy.latex(value)))


def entry_text(entry: Any, style: Style, definition: Definition | None = None) -> Text:
    """An entry (a RationalFunction, or a small sympy expression of Step I) as text and LaTeX.

    With ``definition``: when its polynomial divides the entry's denominator, the entry is
    written over the definition's name.
    """
    if isinstance(entry, RationalFunction):
        return _rational_text(entry.field, entry.value, entry.denominator, style, definition)
    if entry.is_Rational:
        return _number_text(entry)
    field = _field_of(entry)
    return _rational_text(field, field.to(entry), None, style, None)


def _rational_text(
    field: RationalFunctionField, value: PolyFraction, den: Factored | None, style: Style, definition: Definition | None
) -> Text:
    key = (str(value.num), str(value.den), style, None if definition is None else (definition.name, definition.key))
    cached = _texts.get(key)
    if cached is not None:
        return cached
    polys = polynomial_printer(field.ctx, style)
    num = polys.polynomial(value.num)
    named = None
    if value.den.is_constant():
        den_sum = Sum((Term(int(value.den.leading_coefficient())),))
    else:
        den = den if den is not None else factor(value.den) if len(value.den) <= FACTOR_TERMS_LIMIT else None
        if den is not None and definition is not None and style.form == "compact":
            rest = definition.divides(den)
            if rest is not None:
                named, den = (definition.name, definition.latex), rest
        if den is None:
            den_sum = polys.irreducible(value.den)
        elif not den.factors:
            den_sum = Sum((Term(den.content),))
        else:
            den_sum = Sum((polys.product(den),))
    text = fraction_text(num, den_sum, named)
    if len(_texts) > 20_000:
        _texts.clear()
    _texts[key] = text
    return text


# Printed entries, by their polynomials' text: the same entries recur across the requests that
# change only a value.
_texts: dict[tuple[Any, ...], Text] = {}
