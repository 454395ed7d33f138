"""The steps between consecutive forward gears of a shift table, and its spread."""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence

import sympy

from .results import GearResult, Quantity, Step

Divide = Callable[[sympy.Expr, sympy.Expr], sympy.Expr]  # a / b of two rational functions of the teeth


def steps_and_spread(gears: Sequence[GearResult], divide: Divide) -> tuple[tuple[Step, ...], Quantity | None]:
    """The steps i_k / i_(k+1) between the forward gears (positive ratios), and the spread.

    The gears are ordered by ratio (largest first) when every ratio has a value, else kept in the table's order;
    the spread is the first ratio over the last.

    Parameters
    ----------
    gears : sequence of GearResult
        The gears of the table.
    divide : callable
        The quotient of two symbolic ratios (in the teeth's field, which keeps it canonical and fast).

    Returns
    -------
    steps : tuple of Step
    spread : Quantity or None
        None without a forward gear.
    """
    forward = [g for g in gears if g.status == "gear" and g.ratio is not None and _positive(g.ratio)]
    if not forward:
        return (), None
    if all(g.ratio is not None and g.ratio.exact is not None for g in forward):
        forward.sort(key=lambda g: -g.ratio.exact)  # type: ignore[union-attr,operator]
    steps = []
    for a, b in itertools.pairwise(forward):
        assert a.ratio is not None and b.ratio is not None
        steps.append(
            Step(
                a.name,
                b.name,
                _quotient(a.ratio, b.ratio, divide),
                tuple(e for e in a.engaged if e not in b.engaged),
                tuple(e for e in b.engaged if e not in a.engaged),
            )
        )
    first, last = forward[0].ratio, forward[-1].ratio
    assert first is not None and last is not None
    return tuple(steps), _quotient(first, last, divide)


def _positive(q: Quantity) -> bool:
    if q.exact is not None:
        return bool(q.exact > 0)
    return q.symbolic is not None and not bool(sympy.ask(sympy.Q.negative(q.symbolic)))


def _quotient(a: Quantity, b: Quantity, divide: Divide) -> Quantity:
    exact = None if a.exact is None or b.exact is None else a.exact / b.exact
    symbolic = None if a.symbolic is None or b.symbolic is None else divide(a.symbolic, b.symbolic)
    return Quantity(exact, symbolic)
