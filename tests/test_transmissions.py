"""Whole transmissions through the engine: every gear's ratio against published values."""

from __future__ import annotations

from fractions import Fraction
from itertools import combinations, pairwise
from typing import Any

import pytest

import gearspace
from tests.cases import EIGHT_SPEED_GEARS, SHIFT_ELEMENTS, ten_speed_all_slipping
from tests.helpers import EXAMPLES, in_gear, load_json, present, speed_ratio


@pytest.mark.parametrize("gear", EIGHT_SPEED_GEARS)
def test_eight_speed_gears_have_two_slipping_shift_elements(gear: str) -> None:
    # The ratios of the 8-speed and Ravigneaux gears: tests/test_schema.py (engine against hand-derived kinematics).
    letters, _ = EIGHT_SPEED_GEARS[gear]
    doc = in_gear(load_json(EXAMPLES / "eight_speed_automatic.json"), {SHIFT_ELEMENTS[x] for x in letters})
    model = gearspace.build_model(doc, symbolic=False)
    assert model.dof == 1
    # Two slipping shift elements are the inputs beside the engine and load torques.
    assert [u.kind for u in model.inputs].count("clutch") == 2


def test_eight_speed_all_slipping_has_four_degrees_of_freedom() -> None:
    # Four simple sets on eight moving shafts: 8 - 4 = 4 speeds, and five clutch torques as inputs.
    doc = in_gear(load_json(EXAMPLES / "eight_speed_automatic.json"), set())
    model = gearspace.build_model(doc, symbolic=False)
    assert model.dof == 4
    assert [u.kind for u in model.inputs].count("clutch") == 5
    assert model.coordinates[0] == "input"


# Ford 10R80 / GM 10L80: Ford's clutch application chart (four of six elements in every gear), the
# published ratios, and the exact ratios of the example's teeth S1/R1 = 45/95, S2/R2 = 51/89,
# S3/R3 = 73/119, S4/R4 = 23/85 (with k_i = z_Ri / z_Si).
TEN_SPEED_GEARS = {
    "1": ("ABDE", 4.696, Fraction(108, 23)),  # 1 + k4
    "2": ("ABCD", 2.985, Fraction(108, 23) * Fraction(89, 140)),  # (1 + k4) k2 / (1 + k2)
    "3": ("ACDE", 2.146, Fraction(3024, 1409)),  # (1 + k1) (1 + k4) / (1 + k1 + k4)
    "4": ("ACDF", 1.769, 1 + Fraction(95, 45) * Fraction(51, 140)),  # 1 + k1 / (1 + k2)
    "5": ("ACEF", 1.520, Fraction(80244, 52789)),  # (1 + k4) (1 + k1 + k2) / (1 + k1 + k2 + k4 + k2 k4)
    # 6th: (1 + k4) (1 + k1 + k2 + k2 k3) / (1 + k1 + k2 + k4 + k2 k3 + k2 k4 + k2 k3 k4)
    "6": ("ADEF", 1.275, Fraction(9289296, 7285081)),
    "7": ("CDEF", 1.000, Fraction(1)),  # every clutch engaged: direct drive
    "8": ("BDEF", 0.854, Fraction(615168, 720653)),  # k2 (1 + k3) (1 + k4) / (k2 + k4 + k2 k3 + k2 k4 + k2 k3 k4)
    "9": ("BCEF", 0.689, Fraction(3204, 4649)),  # k2 (1 + k4) / (k2 k4 + k2 + k4)
    "10": ("BCDF", 0.636, Fraction(89, 140)),  # k2 / (1 + k2)
    "R": ("ABDF", -4.866, -Fraction(89 * 119 * 108, 140 * 73 * 23)),  # -k2 k3 (1 + k4) / (1 + k2)
}
TEN_SPEED_ELEMENTS = {
    "A": "brake_A",
    "B": "brake_B",
    "C": "clutch_C",
    "D": "clutch_D",
    "E": "clutch_E",
    "F": "clutch_F",
}


def ten_speed(letters: str) -> dict[str, Any]:
    doc = load_json(EXAMPLES / "ten_speed_automatic.json")
    return in_gear(doc, {TEN_SPEED_ELEMENTS[x] for x in letters})


@pytest.mark.parametrize("gear", TEN_SPEED_GEARS)
def test_ten_speed_ratios_through_the_engine(gear: str) -> None:
    letters, published, exact = TEN_SPEED_GEARS[gear]
    model = gearspace.build_model(ten_speed(letters), symbolic=False)
    assert speed_ratio(model, "input", "output") == exact
    assert float(exact) == pytest.approx(published, abs=5e-4)  # the published ratios have three decimals
    assert (exact < 0) == (gear == "R")
    # Two slipping shift elements are the inputs beside the engine and load torques.
    assert [u.kind for u in model.inputs].count("clutch") == 2
    assert model.warnings == []


def test_ten_speed_gears_are_ordered_and_each_upshift_swaps_one_element() -> None:
    forward = [TEN_SPEED_GEARS[str(n)] for n in range(1, 11)]
    assert [r for _, r, _ in forward] == sorted((r for _, r, _ in forward), reverse=True)
    for (low, _, _), (high, _, _) in pairwise(forward):
        assert len(low) == len(high) == 4
        assert len(set(low) - set(high)) == len(set(high) - set(low)) == 1, (low, high)
    assert len({letters for letters, _, _ in TEN_SPEED_GEARS.values()}) == 11


def test_ten_speed_unused_combinations() -> None:
    """The four combinations of four elements not in the chart: two more ways to 1st gear (A, B
    and E alone set it), and two that hold the input still while the output turns freely."""
    used = {letters for letters, _, _ in TEN_SPEED_GEARS.values()}
    unused = {"".join(c) for c in combinations("ABCDEF", 4)} - used
    assert unused == {"ABCE", "ABEF", "ABCF", "BCDE"}
    for letters in ("ABCE", "ABEF"):
        model = gearspace.build_model(ten_speed(letters), symbolic=False)
        assert speed_ratio(model, "input", "output") == Fraction(108, 23)
    for letters in ("ABCF", "BCDE"):
        model = gearspace.build_model(ten_speed(letters), symbolic=False)
        assert model.dof == 1
        assert model.coordinates == ("output",)
        states = [s.id for s in model.states]
        assert present(model.J_x.exact)[states.index("input"), 0] == 0


def test_ten_speed_document_is_in_first_gear() -> None:
    doc = load_json(EXAMPLES / "ten_speed_automatic.json")
    clutches = {c["id"]: c["engaged"] for c in doc["components"] if c["type"] == "clutch"}
    assert clutches == {
        "brake_A": True,
        "brake_B": True,
        "clutch_C": False,
        "clutch_D": True,
        "clutch_E": True,
        "clutch_F": False,
    }
    model = gearspace.build_model(doc, symbolic=False)
    assert speed_ratio(model, "input", "output") == Fraction(108, 23)
    assert model.coordinates == ("input",)
    assert doc["state_priority"] == ["input", "output"]
    comps = {c["id"]: c for c in doc["components"]}
    for c in doc["components"]:  # every parameter a symbol with a value
        params = [c.get(key) for key in ("inertia", "damping", "teeth_sun", "teeth_ring")]
        params += c.get("teeth_planets", [])
        assert all(isinstance(p, dict) and "value" in p for p in params if p is not None), c["id"]
    for n in range(1, 5):  # simple sets with consistent teeth
        pg = comps[f"PS{n}"]
        assert len(pg["teeth_planets"]) == 1
        zs, zr, zp = pg["teeth_sun"], pg["teeth_ring"], pg["teeth_planets"][0]
        assert (zs["symbol"], zr["symbol"], zp["symbol"]) == (f"z_S{n}", f"z_R{n}", f"z_P{n}")
        assert zr["value"] == zs["value"] + 2 * zp["value"]
    assert [comps[f"brake_{x}"]["ports"]["b"] for x in "AB"] == ["housing", "housing"]


def test_ten_speed_all_slipping_has_five_degrees_of_freedom() -> None:
    # Four simple sets on nine moving shafts: 9 - 4 = 5 speeds, and six clutch torques as inputs.
    model = gearspace.build_model(ten_speed_all_slipping(), symbolic=False)
    assert model.dof == 5
    assert [u.kind for u in model.inputs].count("clutch") == 6
    assert model.coordinates[0] == "input"
    assert model.warnings == []
