"""The engine's one reduction run in a given field (core/reduction.py: field_kinematics, reduced_row_echelon)
against the model's own (kinematics over an arithmetic): the same clusters, coordinates, J_x and redundancies."""

from __future__ import annotations

from typing import Any

import pytest
from sympy.polys.domains import QQ

import gearspace
from gearspace.core.arithmetic import NumericArithmetic, SymbolicArithmetic
from gearspace.core.assembly import Constraint, assemble
from gearspace.core.domains import RationalField, RationalFunctionField
from gearspace.core.elimination import reduced_row_echelon
from gearspace.core.parse import symbol_values
from gearspace.core.reduction import Kinematics, field_kinematics, kinematics


def engaged(name: str, clutches: list[str]) -> gearspace.Topology:
    return gearspace.with_engagement(gearspace.load(gearspace.example(name)), clutches)


CASES = [
    ("eight_speed_automatic", ["brake_A", "brake_B", "clutch_C"]),  # first gear: one free speed
    ("eight_speed_automatic", ["brake_A", "brake_B", "clutch_C", "clutch_D", "clutch_E"]),  # redundant rows
    ("eight_speed_automatic", []),  # the planetary sets alone: several free speeds in one cluster
    ("ravigneaux", []),
    ("paper_fig3", []),
]


def summary(kin: Kinematics, convert: Any) -> tuple[Any, ...]:
    return (
        [(c.states, c.rows, c.coordinates) for c in kin.clusters],
        {key: convert(v) for key, v in kin.J_x.items()},
        kin.rank,
        [(r.row, r.implied_by) for r in kin.redundancies],
    )


@pytest.mark.parametrize(("name", "clutches"), CASES)
def test_the_reduction_in_qq_is_the_models(name: str, clutches: list[str]) -> None:
    topology = engaged(name, clutches)
    ar = NumericArithmetic(symbol_values(topology))
    one = assemble(topology, ar)
    model = kinematics(len(one.states), one.constraints, ar)
    in_field = field_kinematics(len(one.states), one.constraints, RationalField(sympy_elements=False))
    assert summary(in_field, QQ.to_sympy) == summary(model, QQ.to_sympy)
    if clutches and len(clutches) == 5:
        assert in_field.redundancies  # the case that reduces the rows as columns too


@pytest.mark.parametrize(("name", "clutches"), CASES)
def test_the_reduction_in_rational_functions_is_the_models(name: str, clutches: list[str]) -> None:
    topology = engaged(name, clutches)
    ar = SymbolicArithmetic()
    one = assemble(topology, ar)
    symbols = {s for c in one.constraints for v in c.coefficients.values() for s in v.free_symbols}
    field = RationalFunctionField(symbols)
    rows = [
        Constraint(c.label, c.component, {s: field.to(v) for s, v in c.coefficients.items()}) for c in one.constraints
    ]
    model = kinematics(len(one.states), one.constraints, ar)
    in_field = field_kinematics(len(one.states), rows, field)
    # J_x in the same canonical form: factored numerator over factored denominator
    assert summary(in_field, field.back) == summary(model, lambda v: v)


def test_reduced_row_echelon() -> None:
    F = RationalField(sympy_elements=False)
    rows, pivots = reduced_row_echelon([[QQ(0), QQ(2), QQ(4)], [QQ(1), QQ(1), QQ(1)], [QQ(1), QQ(2), QQ(3)]], F)
    assert pivots == [0, 1]
    assert rows == [[QQ(1), QQ(0), QQ(-1)], [QQ(0), QQ(1), QQ(2)], [QQ(0), QQ(0), QQ(0)]]
    assert reduced_row_echelon([], F) == ([], [])
