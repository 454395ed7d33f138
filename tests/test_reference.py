"""An independent cross-check of the engine's Step II against the naive reference.

``benchmarks/reference.py`` computes eqs. (9)-(10) of the paper with plain sympy ``Matrix``
operations (null space, rref, products, ``inv``) from gearspace's Step I matrices alone; the
engine's Step II (block-wise, over DomainMatrix) must give the same matrices as rational
functions.
"""

from __future__ import annotations

import random
from typing import Any

import pytest
import sympy as sp

import gearspace
from tests.cases import chain, eight_speed_all_slipping, example
from tests.helpers import present
from tests.reference import STEP_TWO, reference, step_one


def same(a: sp.MatrixBase, b: sp.MatrixBase) -> bool:
    return bool(a.shape == b.shape and (sp.Matrix(a) - sp.Matrix(b)).applyfunc(sp.cancel).is_zero_matrix)


def mismatches(model: gearspace.Model, *, exact: bool) -> dict[str, tuple[Any, Any]]:
    expected = reference(**step_one(model, exact=exact))
    out = {}
    for name in STEP_TWO:
        labeled = model.matrices[name]
        actual = labeled.exact if exact else labeled.symbolic
        if not same(actual, expected[name]):
            out[name] = (actual, expected[name])
    return out


SYMBOLIC_CASES = {
    "paper_fig3": lambda: example("paper_fig3"),
    "simple_planetary": lambda: example("simple_planetary"),
    "ravigneaux": lambda: example("ravigneaux"),
    "eight_speed_automatic": lambda: example("eight_speed_automatic"),
    "chain_5": lambda: chain(5, symbolic=True),
    "chain_6": lambda: chain(6, symbolic=True),
}


SLOW_SYMBOLIC_CASES = {"eight_speed_automatic"}  # tens of seconds of naive sympy: `make quick` leaves it out


@pytest.mark.parametrize(
    "name", [pytest.param(n, marks=pytest.mark.slow) if n in SLOW_SYMBOLIC_CASES else n for n in SYMBOLIC_CASES]
)
def test_symbolic_step_two_matches_reference(name: str) -> None:
    model = gearspace.build_model(SYMBOLIC_CASES[name](), numeric=False)
    assert mismatches(model, exact=False) == {}


@pytest.mark.parametrize("name", ["paper_fig3", "simple_planetary", "ravigneaux"])
def test_exact_step_two_matches_reference(name: str) -> None:
    model = gearspace.build_model(example(name), symbolic=False)
    assert mismatches(model, exact=True) == {}


@pytest.mark.parametrize("n", [2, 3, 10, 25])
def test_numeric_chain_matches_reference(n: int) -> None:
    model = gearspace.build_model(chain(n, symbolic=False), symbolic=False)
    assert mismatches(model, exact=True) == {}


def test_eight_speed_all_slipping_exact_matches_reference() -> None:
    # the benchmark's 8-speed case, at its parameter values (the symbolic one takes ~15 s)
    model = gearspace.build_model(eight_speed_all_slipping(), symbolic=False)
    assert model.dof == 4
    assert mismatches(model, exact=True) == {}


@pytest.mark.slow  # the 8-speed all slipping against the naive reference
def test_eight_speed_all_slipping_symbolic_matches_reference_at_random_points() -> None:
    # The naive reference does not finish on this case symbolically (its rref alone takes ~35 s,
    # its inverse of the 4 x 4 M_q many minutes), so compare at random rational parameter
    # values instead: the engine's symbolic matrices evaluated there must equal the reference
    # computed from the Step I matrices evaluated there (two different rational functions
    # agree at a random point only by accident).
    model = gearspace.build_model(eight_speed_all_slipping(), numeric=False)
    inputs = step_one(model)
    symbols = sorted(set().union(*(m.free_symbols for m in inputs.values())), key=str)
    rng = random.Random(20240607)
    point = {s: sp.Rational(rng.randint(1, 997), rng.randint(1, 97)) for s in symbols}
    expected = reference(**{name: m.xreplace(point) for name, m in inputs.items()})
    for name in STEP_TWO:
        actual = present(model.matrices[name].symbolic).xreplace(point)
        assert same(actual, expected[name]), f"{name} at {point}"


def test_reference_reproduces_the_papers_coordinates() -> None:
    # eq. (44): q = [w1 w4 w5 dphi]: the pivots of rref(J_x^T) are the earliest independent states
    model = gearspace.build_model(example("paper_fig3"), numeric=False)
    J_x = reference(**step_one(model))["J_x"]
    pivots = J_x.T.rref()[1]
    assert [model.states[p].id for p in pivots] == list(model.coordinates) == ["w1", "w4", "w5", "fs"]
