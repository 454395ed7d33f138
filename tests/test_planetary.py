"""Planetary gear sets against Willis (eq. 21), Table 2 and kinematics derived by hand."""

from __future__ import annotations

from typing import Any

import pytest
import sympy as sp

import gearspace
from tests.helpers import assert_same, document, ground, planetary, present, shaft, sym

zS, zR = sp.symbols("z_S z_R")
zP = sp.symbols("z_P1:4")


def planets(n_p: int) -> list[Any]:
    return [sym(f"z_P{i + 1}") for i in range(n_p)]


def constraint_rows(doc: dict[str, Any]) -> sp.Matrix:
    return gearspace.build_model(doc, numeric=False).J_f.symbolic


@pytest.mark.parametrize("n_p", [1, 2, 3])
def test_willis_equation(n_p: int) -> None:
    doc = document(
        shaft("s"),
        shaft("r"),
        shaft("c"),
        planetary("pg", sun="s", ring="r", carrier="c", z_sun=sym("z_S"), z_ring=sym("z_R"), z_planets=planets(n_p)),
    )
    sign = (-1) ** (n_p + 1)
    willis = sp.Matrix([[1, sign * zR / zS, -(1 + sign * zR / zS)]])  # eq. 21, sun first
    assert_same(constraint_rows(doc), willis)


def table2_row(kind: str, i: int, n_p: int) -> dict[str, sp.Expr]:
    """Coefficients (k_S, k_C, k_R, k_P,i) of Table 2 for planet set i (1-based)."""
    z = zP[i - 1]
    if kind == "SCP":
        return {"s": 1, "c": -1, "p": z / zS * (-1) ** (i + 1)}
    if kind == "SPR":
        return {"s": 1, "r": -1, "p": z / zS * (-1) ** (i + 1) + z / zR * (-1) ** (i + n_p)}
    return {"c": -1, "r": 1, "p": z / zR * (-1) ** (i + n_p + 1)}


@pytest.mark.parametrize("n_p", [1, 2, 3])
@pytest.mark.parametrize("kind", ["SCP", "SPR", "CPR"])
def test_table2_three_members_with_a_planet(kind: str, n_p: int) -> None:
    for i in range(1, n_p + 1):
        members = {"s": "sun", "c": "carrier", "r": "ring"}
        connected = {members[m]: m for m in kind.lower() if m != "p"}
        planet_ports: list[str | None] = [None] * n_p
        planet_ports[i - 1] = "p"
        shafts = [m for m in ("s", "c", "r") if m in kind.lower()] + ["p"]
        doc = document(
            *[shaft(x) for x in shafts],
            planetary(
                "pg",
                **connected,
                planets=planet_ports,
                z_sun=sym("z_S"),
                z_ring=sym("z_R"),
                z_planets=planets(n_p),
            ),
        )
        rows = constraint_rows(doc)
        expected = table2_row(kind, i, n_p)
        row = sp.Matrix([[expected.get(x, 0) for x in shafts]])
        # Table 2 is one representative; ours is scaled so the first shaft has coefficient 1.
        assert rows.shape == (1, len(shafts))
        assert_same(rows * row[0], row)


def test_k_members_give_k_minus_two_rows() -> None:
    # eq. 25: sun, ring, carrier and both planet sets of a two-planet set -> 3 constraints
    doc = document(
        *[shaft(x) for x in ("s", "r", "c", "p1", "p2")],
        planetary("pg", sun="s", ring="r", carrier="c", planets=["p1", "p2"], z_sun=40, z_ring=100, z_planets=[15, 17]),
    )
    model = gearspace.build_model(doc)
    assert model.J_f.shape == (3, 5)
    assert model.dof == 2


def speeds(model: gearspace.Model, free: dict[str, float]) -> dict[str, float]:
    """Speed of every shaft when the coordinates take the given values."""
    jx = model.J_x.exact
    q = sp.Matrix([free[c] for c in model.coordinates])
    return {s.id: float(v) for s, v in zip(model.states, jx * q)}


def test_simple_set_ratios_by_hand() -> None:
    # Ring held: the classic reduction sun -> carrier is 1 + z_R/z_S.
    doc = document(
        shaft("s"),
        shaft("r"),
        shaft("c"),
        ground("g", "r"),
        planetary("pg", sun="s", ring="r", carrier="c", z_sun=30, z_ring=78, z_planets=[24]),
    )
    w = speeds(gearspace.build_model(doc), {"s": 1.0})
    assert w["c"] == pytest.approx(1 / (1 + 78 / 30))
    assert w["r"] == 0
    # Carrier held: sun and ring turn opposite ways, w_S / w_R = -z_R / z_S.
    doc["components"][3]["ports"]["shaft"] = "c"
    w = speeds(gearspace.build_model(doc), {"s": 1.0})
    assert w["r"] == pytest.approx(-30 / 78)
    # Double-planet set, carrier held: sun and ring turn the same way.
    doc["components"][4]["teeth_planets"] = [12, 13]
    doc["components"][4]["ports"]["planets"] = [None, None]
    w = speeds(gearspace.build_model(doc), {"s": 1.0})
    assert w["r"] == pytest.approx(30 / 78)


def test_planet_speeds_relative_to_carrier() -> None:
    # Carrier held, sun turning at 1: planet 1 turns at -z_S/z_P1 (eq. 19 with w_C = 0).
    doc = document(
        shaft("s"),
        shaft("c"),
        shaft("p"),
        ground("g", "c"),
        planetary("pg", sun="s", carrier="c", planets=["p"], z_sun=30, z_planets=[24]),
    )
    w = speeds(gearspace.build_model(doc), {"s": 1.0})
    assert w["p"] == pytest.approx(-30 / 24)


def test_unconnected_sun_or_ring() -> None:
    # Without a sun, ring + carrier + planet: Table 2's CPR row, and two degrees of freedom.
    no_sun = document(
        shaft("r"),
        shaft("c"),
        shaft("p"),
        planetary("pg", ring="r", carrier="c", planets=["p"], z_ring=sym("z_R"), z_planets=planets(1)),
    )
    assert_same(constraint_rows(no_sun), sp.Matrix([[1, -1, -zP[0] / zR]]))
    no_ring = document(
        shaft("s"),
        shaft("c"),
        shaft("p"),
        planetary("pg", sun="s", carrier="c", planets=["p"], z_sun=sym("z_S"), z_planets=planets(1)),
    )
    assert_same(constraint_rows(no_ring), sp.Matrix([[1, -1, zP[0] / zS]]))


def test_members_on_one_shaft_lock_the_set() -> None:
    # Sun and carrier on one shaft: the set turns as a block, so the ring turns with it.
    doc = document(
        shaft("sc"),
        shaft("r"),
        planetary("pg", sun="sc", ring="r", carrier="sc", z_sun=30, z_ring=78, z_planets=[24]),
    )
    model = gearspace.build_model(doc)
    assert_same(model.J_f.symbolic, sp.Matrix([[1, -1]]))


def test_only_two_planets_lock_their_ratio() -> None:
    doc = document(
        shaft("p1"),
        shaft("p2"),
        planetary("pg", planets=["p1", "p2"], z_planets=[sym("z_P1"), sym("z_P2")]),
    )
    # eq. 20: z_P1 w_P1 = -z_P2 w_P2
    assert_same(constraint_rows(doc), sp.Matrix([[1, zP[1] / zP[0]]]))


def test_differential_with_equal_teeth_splits_evenly() -> None:
    doc = document(
        shaft("left"),
        shaft("right"),
        shaft("cage"),
        planetary("diff", sun="left", ring="right", carrier="cage", z_sun=16, z_ring=16, z_planets=[10]),
    )
    model = gearspace.build_model(doc, numeric=False)
    assert_same(model.J_f.symbolic, sp.Matrix([[1, 1, -2]]))
    assert not model.warnings  # z_S = z_R is a differential, not a teeth mismatch


RAVIGNEAUX_TEETH = {"z_S1": 34, "z_S2": 38, "z_R": 78, "z_short": 17, "z_long": 20}


def ravigneaux(connected_planets: bool) -> dict[str, Any]:
    """A Ravigneaux set built two ways: two planetary sets sharing the ring, or sharing the
    long planets through a connected planet port (a massless shaft for their relative speed)."""

    def z(name: str) -> dict[str, Any]:
        return sym(name, RAVIGNEAUX_TEETH[name])

    shafts = [
        shaft("S1", sym("J_S1", 0.01), sym("d_S1", 0.001)),
        shaft("S2", sym("J_S2", 0.012), sym("d_S2", 0.001)),
        shaft("C", sym("J_C", 0.03), sym("d_C", 0.002)),
        shaft("R", sym("J_R", 0.05), sym("d_R", 0.002)),
    ]
    inputs = [
        {"id": "T1", "type": "torque_input", "ports": {"shaft": "S1"}},
        {"id": "T2", "type": "torque_input", "ports": {"shaft": "S2"}},
        {"id": "n_R", "type": "speed_sensor", "ports": {"shaft": "R"}},
    ]
    if not connected_planets:
        small = planetary(
            "small",
            sun="S1",
            ring="R",
            carrier="C",
            z_sun=z("z_S1"),
            z_ring=z("z_R"),
            z_planets=[z("z_short"), z("z_long")],
        )
        large = planetary(
            "large", sun="S2", ring="R", carrier="C", z_sun=z("z_S2"), z_ring=z("z_R"), z_planets=[z("z_long")]
        )
        return document(*shafts, small, large, *inputs)
    long_planets = shaft("PL", 0, 0)
    small = planetary(
        "small",
        sun="S1",
        ring="R",
        carrier="C",
        planets=[None, "PL"],
        z_sun=z("z_S1"),
        z_ring=z("z_R"),
        z_planets=[z("z_short"), z("z_long")],
    )
    large = planetary("large", sun="S2", carrier="C", planets=["PL"], z_sun=z("z_S2"), z_planets=[z("z_long")])
    return document(*shafts, long_planets, small, large, *inputs)


def test_ravigneaux_two_ways_give_the_same_model() -> None:
    shared_ring = gearspace.build_model(ravigneaux(connected_planets=False))
    shared_planets = gearspace.build_model(ravigneaux(connected_planets=True))
    assert shared_ring.coordinates == shared_planets.coordinates == ("S1", "S2")
    assert shared_ring.J_f.shape == (2, 4)
    assert shared_planets.J_f.shape == (3, 5)
    for name in ("M_q", "A_q", "B_q", "A", "B", "C"):
        assert_same(shared_planets[name].symbolic, shared_ring[name].symbolic)
        assert (present(shared_planets[name].exact) - shared_ring[name].exact).is_zero_matrix
