"""The symbolic forms of an answer (compact over named determinants, and expanded): exact,
readable by sympy, and the compact one small."""

from __future__ import annotations

import json
import random
import re
from fractions import Fraction
from typing import Any

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings

import gearspace
from tests.cases import eight_speed_all_slipping, ten_speed_all_slipping
from tests.helpers import (
    EXAMPLES,
    assert_same,
    document,
    evaluate_answer,
    gear,
    parse_symbolic,
    present,
    shaft,
    substituted_answer,
    sym,
    torque,
)
from tests.strategies import topologies

FORMS = ("compact", "expanded")
SHIPPED = sorted(p.stem for p in EXAMPLES.glob("*.json"))


@pytest.mark.parametrize("name", SHIPPED)
@pytest.mark.parametrize("form", FORMS)
def test_every_form_is_exact_on_the_examples(name: str, form: str) -> None:
    """Evaluated exactly at the values, definitions first: the numeric pass's exact numbers."""
    model = gearspace.build_model(EXAMPLES / f"{name}.json")
    answer = model.to_dict(symbolic_form=form)  # type: ignore[arg-type]
    assert answer["symbolic_form"] == form
    if form == "expanded":
        assert answer["definitions"] == []
    evaluated = evaluate_answer(answer, dict(model.symbols))
    for matrix_name, entries in evaluated.items():
        exact = model[matrix_name].exact
        assert exact is not None
        assert (
            sp.Matrix(
                len(entries), exact.cols, [sp.Rational(v.numerator, v.denominator) for row in entries for v in row]
            )
            == exact
        ), (name, form, matrix_name)


@pytest.mark.parametrize("name", ["paper_fig3", "simple_planetary", "ravigneaux"])
def test_both_forms_equal_the_sympy_matrices(name: str) -> None:
    """As rational functions, not only at the values."""
    model = gearspace.build_model(EXAMPLES / f"{name}.json")
    for form in FORMS:
        parsed = substituted_answer(model.to_dict(symbolic_form=form), set(model.symbols))  # type: ignore[arg-type]
        for matrix_name, matrix in model.matrices.items():
            assert matrix.symbolic is not None
            assert_same(parsed[matrix_name], matrix.symbolic)


def test_compact_paper_example_is_eqs_45_to_47() -> None:
    """The paper's example, compact form: Delta_1 and Delta_2 named, M_q, A_q, B_q as in
    eqs. (45)-(47) (with the errata in docs/engine.md; the differential z_pS = z_pR), A and B their
    eq. (10) products once the definitions are substituted."""
    J1, J2, J3, J4, J5 = sp.symbols("J_1 J_2 J_3 J_4 J_5")
    d1, d2, d3, d4, d5, d, k = sp.symbols("d_1 d_2 d_3 d_4 d_5 d k")
    z_is, z_ip, z_pS, z_pR = sp.symbols("z_is z_ip z_pS z_pR")
    model = gearspace.build_model(EXAMPLES / "paper_fig3.json")
    answer = model.to_dict()
    assert [(d["name"], d["coordinates"]) for d in answer["definitions"]] == [
        ("Delta_1", ["w1"]),
        ("Delta_2", ["w4", "w5"]),
    ]
    names = set(model.symbols)
    assert_same(
        sp.Matrix([[parse_symbolic(answer["definitions"][0]["symbolic"], names)]]),
        sp.Matrix([[J1 * z_is**2 + J2 * z_ip**2]]),
    )
    delta_2 = parse_symbolic(answer["definitions"][1]["symbolic"], names)
    assert sp.expand(delta_2 - (J3 * J4 * z_pS**2 + J3 * J5 * z_pR**2 + J4 * J5 * (z_pR + z_pS) ** 2)) == 0
    assert answer["matrices"]["A"]["symbolic"][0][0] == "(-d*z_ip**2 - d_1*z_is**2 - d_2*z_ip**2)/Delta_1"
    assert all("Delta_2" in t for t in answer["matrices"]["A"]["symbolic"][1]) and "Delta_1" not in "".join(
        answer["matrices"]["A"]["symbolic"][1]
    )
    parsed = substituted_answer(answer, names)

    def diff(m: sp.Matrix) -> sp.Matrix:
        return m.subs(z_pR, z_pS).applyfunc(sp.cancel)

    r = z_ip / z_is
    eq45 = sp.Matrix(
        [[J1 + J2 * r**2, 0, 0, 0], [0, J3 / 4 + J4, J3 / 4, 0], [0, J3 / 4, J3 / 4 + J5, 0], [0, 0, 0, 1]]
    )
    eq46 = sp.Matrix(
        [
            [(-d1 * z_is**2 - (d2 + d) * z_ip**2) / z_is**2, -d / 2 * r, -d / 2 * r, k * r],
            [-d / 2 * r, (-d - d3 - 4 * d4) / 4, -d / 4 - d3 / 4, k / 2],
            [-d / 2 * r, -d / 4 - d3 / 4, (-d - d3 - 4 * d5) / 4, k / 2],
            [-r, -sp.Rational(1, 2), -sp.Rational(1, 2), 0],
        ]
    )
    eq47 = sp.Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 0]])
    assert_same(diff(parsed["M_q"]), eq45)
    assert_same(diff(parsed["A_q"]), eq46)
    assert_same(parsed["B_q"], eq47)
    assert_same(diff(parsed["A"]), eq45.inv() * eq46)
    assert_same(diff(parsed["B"]), eq45.inv() * eq47)
    determinant = parse_symbolic(answer["definitions"][1]["determinant"], names | {"Delta_2"})
    assert_same(
        sp.Matrix([[determinant.subs(sp.Symbol("Delta_2"), delta_2)]]),
        sp.Matrix([[present(model.M_q.symbolic)[1:3, 1:3].det()]]),
    )


@pytest.fixture(scope="module")
def eight_speed() -> gearspace.Model:
    return gearspace.build_model(eight_speed_all_slipping())


@pytest.mark.slow  # the larger presets, symbolic
def test_eight_speed_all_slipping_compact_form(eight_speed: gearspace.Model) -> None:
    """One determinant named for the 4-DOF cluster, written once; the answer is small and every
    entry of A and B refers to it."""
    answer = eight_speed.to_dict()
    (definition,) = answer["definitions"]
    assert definition["name"] == "Delta_1"
    assert definition["coordinates"] == ["input", "output", "sun12", "ring1"]
    text = json.dumps(answer)
    assert len(text) < 500_000
    assert text.count(definition["symbolic"]) == 1
    for name in ("A", "B"):
        for row in answer["matrices"][name]["symbolic"]:
            assert all(t == "0" or t.endswith("Delta_1") or t.endswith("*Delta_1)") for t in row), row
    assert len(json.dumps(eight_speed.to_dict(symbolic_form="expanded"))) > 10 * len(text)


@pytest.mark.slow  # the larger presets, symbolic
def test_eight_speed_forms_agree_at_random_points(eight_speed: gearspace.Model) -> None:
    """Compact (grouped, over Delta_1) and expanded text are separate printings of the same
    rational functions: they agree at random rational points, and at the document's values
    both give the numeric pass's exact numbers."""
    compact = eight_speed.to_dict()
    expanded = eight_speed.to_dict(symbolic_form="expanded")
    rnd = random.Random(7)
    points = [dict(eight_speed.symbols)]
    points += [{k: Fraction(rnd.randint(1, 90), rnd.randint(1, 9)) for k in eight_speed.symbols} for _ in range(3)]
    for point in points:
        a, b = evaluate_answer(compact, point), evaluate_answer(expanded, point)
        assert a == b
        if point is points[0]:
            for name, entries in a.items():
                assert [[sp.Rational(v.numerator, v.denominator) for v in row] for row in entries] == eight_speed[
                    name
                ].exact.tolist(), name  # type: ignore[union-attr]


@pytest.mark.slow  # the larger presets, symbolic
def test_ten_speed_all_slipping_both_forms() -> None:
    """The largest preset with every shift element slipping: one 5-DOF cluster named once, and both
    forms exact at the values and equal at a random point."""
    model = gearspace.build_model(ten_speed_all_slipping())
    compact, expanded = model.to_dict(), model.to_dict(symbolic_form="expanded")
    assert [d["coordinates"] for d in compact["definitions"]] == [list(model.coordinates[:5])]
    assert len(json.dumps(compact)) < 500_000
    rnd = random.Random(11)
    point = {k: Fraction(rnd.randint(1, 90), rnd.randint(1, 9)) for k in model.symbols}
    assert evaluate_answer(compact, point) == evaluate_answer(expanded, point)
    at_values = evaluate_answer(compact, dict(model.symbols))
    for name in ("A", "B"):
        assert [[sp.Rational(v.numerator, v.denominator) for v in row] for row in at_values[name]] == model[
            name
        ].exact.tolist()  # type: ignore[union-attr]


symbolic_settings = settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@pytest.mark.slow  # property-based
@symbolic_settings
@given(topologies(symbolic=True, max_shafts=5))
def test_every_form_is_exact_on_random_topologies(doc: dict[str, Any]) -> None:
    model = gearspace.build_model(doc)
    for form in FORMS:
        parsed = substituted_answer(model.to_dict(symbolic_form=form), set(model.symbols))  # type: ignore[arg-type]
        for name, matrix in model.matrices.items():
            assert matrix.symbolic is not None
            assert_same(parsed[name], matrix.symbolic)


def test_definition_names_avoid_parameter_symbols() -> None:
    """A parameter called Delta_1 does not collide with the definitions."""
    doc = document(
        shaft("a", sym("Delta_1", 1), sym("d_a", 1)),
        shaft("b", sym("J_b", 2), 0),
        gear("g", "a", "b", sym("z_1", 10), sym("z_2", 20)),
        torque("T", "a"),
    )
    model = gearspace.build_model(doc)
    answer = model.to_dict()
    (definition,) = answer["definitions"]
    assert definition["name"] not in model.symbols and definition["name"].startswith("Delta")
    assert definition["latex"] != r"\Delta_{1}"
    parsed = substituted_answer(answer, set(model.symbols))
    assert_same(parsed["A"], model.A.symbolic)


@pytest.mark.parametrize("name", SHIPPED)
def test_latex_is_balanced(name: str) -> None:
    model = gearspace.build_model(EXAMPLES / f"{name}.json")
    for form in FORMS:
        answer = model.to_dict(symbolic_form=form)  # type: ignore[arg-type]
        texts = [m["latex"] for m in answer["matrices"].values()] + [d["latex"] for d in answer["definitions"]]
        for tex in texts:
            depth = 0
            for ch in re.sub(r"\\[{}]", "", tex):
                depth += {"{": 1, "}": -1}.get(ch, 0)
                assert depth >= 0
            assert depth == 0
            assert tex.count(r"\left") == tex.count(r"\right")


def test_unknown_form_is_refused() -> None:
    model = gearspace.build_model(EXAMPLES / "paper_fig3.json")
    with pytest.raises(ValueError, match="symbolic_form"):
        model.to_dict(symbolic_form="pretty")  # type: ignore[arg-type]
