"""The transmission analysis (gearspace.analyze_shift_table) against hand kinematics, the published 8-speed
table, the virtual-work balance of torques and the model's own J_x."""

from __future__ import annotations

import copy
from fractions import Fraction
from typing import Any

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gearspace
from tests.cases import EIGHT_SPEED_GEARS, SHIFT_ELEMENTS, ravigneaux_shared_pinions
from tests.helpers import EXAMPLES, clutch, document, ground, load_json, motion, planetary, shaft, sym, torque
from tests.helpers import gear as spur_gear  # "gear" names a row of the shift table here


def q(quantity: gearspace.Quantity | None) -> Fraction | None:
    """A quantity's exact value as a Fraction (None for None)."""
    if quantity is None or quantity.exact is None:
        return None
    return Fraction(str(quantity.exact))


def simple_set(*, symbolic: bool = False) -> dict[str, Any]:
    """Sun in, carrier out, ring held by a brake (30/78 teeth): Willis gives i = 1 + z_R / z_S."""
    teeth: dict[str, Any] = {"z_sun": sym("z_S", 30) if symbolic else 30, "z_ring": sym("z_R", 78) if symbolic else 78}
    return document(
        shaft("sun"),
        shaft("carrier"),
        shaft("ring"),
        shaft("housing"),
        ground("gnd", "housing"),
        planetary("pg", sun="sun", ring="ring", carrier="carrier", z_planets=[24], **teeth),
        clutch("brake", "ring", "housing", False),
        clutch("lock", "sun", "carrier", False),
        torque("T_in", "sun"),
        torque("T_out", "carrier"),
        shift_table={
            "input": "sun",
            "output": "carrier",
            "modes": [
                {"name": "low", "engaged": ["brake"]},
                {"name": "direct", "engaged": ["lock"]},
                {"name": "free", "engaged": []},
                {"name": "park", "engaged": ["brake", "lock"]},
            ],
        },
    )


def eight_speed() -> dict[str, Any]:
    """The ZF 8HP preset, whose shift table is the published one (tests/test_presets_shift_tables.py)."""
    doc: dict[str, Any] = load_json(EXAMPLES / "eight_speed_automatic.json")
    return doc


# -- one planetary set by hand ------------------------------------------------------------------------------------


def test_simple_set_gears_by_hand() -> None:
    analysis = gearspace.analyze_shift_table(simple_set())
    low, direct, free, park = analysis.gears
    assert (low.status, low.dof, q(low.ratio)) == ("gear", 1, Fraction(108, 30))  # 1 + 78/30
    assert (direct.status, q(direct.ratio)) == ("gear", Fraction(1))
    assert (free.status, free.dof, free.ratio) == ("neutral", 2, None)
    assert (park.status, park.dof) == ("locked", 0)
    assert [w.code for w in park.warnings] == [gearspace.Code.LOCKED_SHAFTS]
    # Torques of the low gear (lossless): T_S : T_R : T_C = 1 : z_R/z_S : -(1 + z_R/z_S). The brake holds the ring
    # (its shaft a) with +z_R/z_S per unit sun torque; the output balances with -i.
    assert q(low.element_torques["brake"]) == Fraction(78, 30)
    assert q(low.output_torque) == -Fraction(108, 30)
    # The open lock slips at w_sun - w_carrier = (1 - 1/i) w_in; in direct drive the ring turns with everything.
    assert q(low.slip_speeds["lock"]) == 1 - Fraction(30, 108)
    assert q(direct.slip_speeds["brake"]) == 1
    assert direct.element_torques["lock"] is not None  # the lock passes the whole torque through the set
    # Speeds of a gear are per unit input speed; of the neutral over both free speeds.
    assert low.speeds is not None and low.speeds.coordinates == ("sun",)
    assert [q(e[0]) for e in low.speeds.entries] == [1, Fraction(30, 108)]
    assert free.speeds is not None and free.speeds.coordinates == ("sun", "carrier")
    assert free.slip_speeds["brake"] is None  # not fixed by the input speed alone
    assert [s.to_dict()["from"] for s in analysis.steps] == ["low"]
    assert q(analysis.steps[0].step) == Fraction(108, 30)
    assert analysis.steps[0].single_element  # brake released, lock applied
    assert q(analysis.spread) == Fraction(108, 30)


def test_symbolic_teeth_give_the_ratio_as_a_rational_function() -> None:
    analysis = gearspace.analyze_shift_table(simple_set(symbolic=True))
    z_s, z_r = sp.symbols("z_S z_R")
    low = analysis["low"]
    assert low.ratio is not None and low.ratio.symbolic is not None
    assert sp.simplify(low.ratio.symbolic - (1 + z_r / z_s)) == 0
    assert q(low.ratio) == Fraction(108, 30)
    torque_symbolic = low.element_torques["brake"]
    assert torque_symbolic is not None and sp.simplify(torque_symbolic.symbolic - z_r / z_s) == 0
    # Without values only the symbolic form exists, and the table is kept in its own order.
    doc = simple_set(symbolic=True)
    for c in doc["components"]:
        if c["type"] == "planetary_gear":
            c["teeth_sun"], c["teeth_ring"] = sym("z_S"), sym("z_R")
    bare = gearspace.analyze_shift_table(doc)["low"]
    assert bare.ratio is not None and bare.ratio.exact is None and bare.ratio.value is None
    assert sp.simplify(bare.ratio.symbolic - (1 + z_r / z_s)) == 0
    assert bare.to_dict()["ratio"]["exact"] is None


def test_a_power_split_set_is_multi_dof_with_its_lever_relation() -> None:
    # The THS-II power-split device: engine on the carrier, MG1 on the sun, the ring drives the wheels.
    doc = document(
        shaft("engine"),
        shaft("mg1"),
        shaft("ring"),
        planetary("psd", sun="mg1", ring="ring", carrier="engine", z_sun=30, z_ring=78, z_planets=[23]),
        torque("T_engine", "engine"),
        torque("T_mg1", "mg1"),
        torque("T_load", "ring"),
        shift_table={
            "input": "engine",
            "output": "ring",
            "shafts": ["mg1"],
            "modes": [{"name": "split", "engaged": []}],
        },
    )
    gear = gearspace.analyze_shift_table(doc)["split"]
    assert (gear.status, gear.dof) == ("multi_dof", 2)
    assert gear.speeds is not None
    assert gear.speeds.rows == ("engine", "ring", "mg1") and gear.speeds.coordinates == ("engine", "ring")
    # (z_S + z_R) w_C = z_S w_S + z_R w_R  ->  w_S = (108 w_engine - 78 w_ring) / 30
    assert [q(e) for e in gear.speeds.entries[2]] == [Fraction(108, 30), Fraction(-78, 30)]
    # MG1 reacts z_S / (z_S + z_R) of the engine torque, the ring gets z_R / (z_S + z_R).
    assert q(gear.reaction_torques["T_mg1"]) == -Fraction(30, 108)
    assert q(gear.output_torque) == -Fraction(78, 108)


# -- the published 8-speed -------------------------------------------------------------------------------------------


def test_eight_speed_table_gives_the_published_ratios_steps_and_spread() -> None:
    table = eight_speed()["shift_table"]
    assert (table["input"], table["output"]) == ("input", "output")
    assert {m["name"]: {SHIFT_ELEMENTS[x] for x in EIGHT_SPEED_GEARS[m["name"]][0]} for m in table["modes"]} == {
        m["name"]: set(m["engaged"]) for m in table["modes"]
    }
    analysis = gearspace.analyze_shift_table(eight_speed())
    for name, (_, published) in EIGHT_SPEED_GEARS.items():
        gear = analysis[name]
        assert (gear.status, gear.dof) == ("gear", 1)
        assert gear.ratio is not None and gear.ratio.value == pytest.approx(published, abs=5e-5)
        assert gear.warnings == ()
    assert q(analysis["R"].ratio) == Fraction(-1744, 529)
    assert [(s.from_gear, s.to_gear) for s in analysis.steps] == [(str(k), str(k + 1)) for k in range(1, 8)]
    assert all(s.single_element for s in analysis.steps)  # the 8HP shifts one element at a time
    assert q(analysis.spread) == Fraction(108, 23) / Fraction(2, 3)


def test_eight_speed_enumeration_finds_the_table_and_marks_the_rest() -> None:
    analysis = gearspace.analyze_shift_table(eight_speed(), enumerate=True)
    assert len(analysis.gears) == 32
    by_engaged = {frozenset(m.engaged): m for m in analysis.gears}
    for name, (letters, _) in EIGHT_SPEED_GEARS.items():
        found = by_engaged[frozenset(SHIFT_ELEMENTS[x] for x in letters)]
        assert (found.name, found.source, found.status) == (name, "table", "gear")
    for gear in analysis.gears:
        size = len(gear.engaged)
        if size <= 2:  # two elements or fewer leave 2-4 free speeds and nothing to react the torque
            assert (gear.status, gear.dof) == ("neutral", 6 - 2 - size), gear.name
        elif size >= 4:  # more than the gear needs: input and output held (all five: one row redundant)
            assert (gear.status, gear.dof) == ("locked", 0), gear.name
    leftover = [m for m in analysis.gears if len(m.engaged) == 3 and m.source == "enumerated"]
    assert [(m.name, m.status) for m in leftover] == [("brake_A+clutch_C+clutch_E", "locked")]
    everything = by_engaged[frozenset(SHIFT_ELEMENTS.values())]
    assert gearspace.Code.REDUNDANT_CONSTRAINT in [w.code for w in everything.warnings]
    # Steps and spread stay those of the table's gears.
    assert (analysis.steps[0].from_gear, analysis.steps[0].to_gear) == ("1", "2")


def test_gears_given_as_arguments_are_checked_like_the_table() -> None:
    doc = eight_speed()
    given = gearspace.analyze_shift_table(doc, gears=[("first", ["brake_A", "brake_B", "clutch_C"])])
    assert [(m.name, m.source) for m in given.gears] == [("first", "given")]
    with pytest.raises(gearspace.TopologyError) as caught:
        gearspace.analyze_shift_table(doc, gears=[{"name": "x", "engaged": ["n_in"]}])
    assert [d.code for d in caught.value.errors] == [gearspace.Code.NOT_A_CLUTCH]
    with pytest.raises(gearspace.TopologyError) as caught:
        gearspace.analyze_shift_table(doc, input="output")
    assert [d.code for d in caught.value.errors] == [gearspace.Code.SAME_SHAFT_TWICE]
    doc.pop("shift_table")
    with pytest.raises(gearspace.TopologyError) as caught:
        gearspace.analyze_shift_table(doc)
    assert caught.value.errors[0].path == "/shift_table/input" and "input" in str(caught.value)
    assert gearspace.analyze_shift_table(doc, input="input", output="output", enumerate=True).gears[0].name == "none"


def test_enumeration_is_refused_above_twelve_clutches() -> None:
    doc = document(shaft("a"), shaft("b"), *[clutch(f"c{i}", "a", "b", False) for i in range(13)])
    with pytest.raises(gearspace.TopologyError) as caught:
        gearspace.analyze_shift_table(doc, input="a", output="b", enumerate=True)
    assert [d.code for d in caught.value.errors] == [gearspace.Code.TOO_MANY_MODES]
    assert "8,192" in caught.value.errors[0].message


def test_models_are_attached_with_the_engagement_of_each_gear() -> None:
    analysis = gearspace.analyze_shift_table(eight_speed(), models=True)
    for gear in analysis.gears:
        assert gear.model is not None
        slipping = {u.id for u in gear.model.inputs if u.kind == "clutch"}
        assert slipping == set(SHIFT_ELEMENTS.values()) - set(gear.engaged)
        assert gear.model.A.symbolic_entries is None  # numeric by default
    data = analysis.to_dict()
    assert data["gears"][0]["model"]["dof"] == 1 and data["gears"][0]["model_errors"] == []


# -- independent checks: virtual work and the model's J_x ------------------------------------------------------------


def released_balance(doc: dict[str, Any], gear: gearspace.GearResult, element: str, inp: str, out: str) -> Fraction:
    """The torque of ``element`` from virtual work, without the analysis: release it (one more free speed), load
    the input with 1 and the output with -ratio, and find the slipping torque (+u on a, -u on b) that balances every
    motion of the model's J_x."""
    ratio = q(gear.ratio)
    assert ratio is not None
    engaged = set(gear.engaged) - {element}
    released = copy.deepcopy(doc)
    for c in released["components"]:
        if c["type"] == "clutch":
            c["engaged"] = c["id"] in engaged
    model = gearspace.build_model(released, symbolic=False)
    a, b = next((c["ports"]["a"], c["ports"]["b"]) for c in doc["components"] if c["id"] == element)
    solutions = set()
    for k in range(model.dof):
        v = motion(model, k)
        known = v[inp] * 1 + v[out] * -ratio  # virtual power of the input and output torques
        slip = v[a] - v[b]
        if slip:
            solutions.add(-known / slip)
        else:
            assert known == 0
    assert len(solutions) == 1, solutions
    return solutions.pop()


@pytest.mark.parametrize("gear_name", list(EIGHT_SPEED_GEARS))
def test_eight_speed_element_torques_agree_with_virtual_work(gear_name: str) -> None:
    doc = eight_speed()
    gear = gearspace.analyze_shift_table(doc)[gear_name]
    for element in gear.engaged:
        assert q(gear.element_torques[element]) == released_balance(doc, gear, element, "input", "output"), element
    # Power balance of the lossless gear: T_in w_in + T_out w_out = 0 with w_out = w_in / i.
    ratio, t_out = q(gear.ratio), q(gear.output_torque)
    assert ratio is not None and t_out is not None and 1 + t_out / ratio == 0


@pytest.mark.parametrize("gear_name", list(EIGHT_SPEED_GEARS))
def test_eight_speed_slip_speeds_agree_with_the_model(gear_name: str) -> None:
    doc = eight_speed()
    gear = gearspace.analyze_shift_table(doc)[gear_name]
    engaged = set(gear.engaged)
    for c in doc["components"]:
        if c["type"] == "clutch":
            c["engaged"] = c["id"] in engaged
    speeds = motion(gearspace.build_model(doc, symbolic=False))
    for c in doc["components"]:
        if c["type"] == "clutch" and c["id"] not in engaged:
            slip = (speeds[c["ports"]["a"]] - speeds[c["ports"]["b"]]) / speeds["input"]
            assert q(gear.slip_speeds[c["id"]]) == slip, c["id"]


@st.composite
def transmissions(draw: st.DrawFn) -> tuple[dict[str, Any], str, str]:
    """A random geared drivetrain without flexible shafts (ratios are steady-state: the model and the analysis see
    the same kinematics), with an input and an output shaft."""
    n = draw(st.integers(2, 6))
    shafts = [f"s{i}" for i in range(n)]
    components: list[dict[str, Any]] = [shaft(s, draw(st.integers(1, 8)) / 2) for s in shafts]
    teeth = st.integers(10, 60)
    for i in range(1, n):  # a tree of gears and clutches joins every shaft to an earlier one, so none is loose
        a, b = shafts[i], shafts[draw(st.integers(0, i - 1))]
        if draw(st.booleans()):
            components.append(spur_gear(f"t{i}", a, b, draw(teeth), draw(teeth)))
        else:
            components.append(clutch(f"k{i}", a, b, draw(st.booleans())))
    for k in range(draw(st.integers(0, n))):
        kind = draw(st.sampled_from(["gear", "gear", "planetary", "clutch", "clutch", "ground"]))
        if kind == "ground":
            components.append(ground(f"g{k}", draw(st.sampled_from(shafts))))
        elif kind == "planetary" and n >= 3:
            sun, ring, carrier = draw(st.lists(st.sampled_from(shafts), min_size=3, max_size=3, unique=True))
            z_s, z_p = draw(teeth), draw(teeth)
            components.append(
                planetary(
                    f"p{k}", sun=sun, ring=ring, carrier=carrier, z_sun=z_s, z_ring=z_s + 2 * z_p, z_planets=[z_p]
                )
            )
        else:
            a, b = draw(st.lists(st.sampled_from(shafts), min_size=2, max_size=2, unique=True))
            if kind == "gear":
                components.append(spur_gear(f"z{k}", a, b, draw(teeth), draw(teeth)))
            else:
                components.append(clutch(f"c{k}", a, b, draw(st.booleans())))
    inp, out = draw(st.lists(st.sampled_from(shafts), min_size=2, max_size=2, unique=True))
    return document(*components), inp, out


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(transmissions())
def test_ratio_from_the_analysis_equals_the_ratio_of_the_models_jx(case: tuple[dict[str, Any], str, str]) -> None:
    doc, inp, out = case
    engaged = [c["id"] for c in doc["components"] if c["type"] == "clutch" and c["engaged"]]
    gear = gearspace.analyze_shift_table(doc, input=inp, output=out, gears=[("as drawn", engaged)]).gears[0]
    model = gearspace.build_model(doc, symbolic=False)
    columns = [motion(model, k) for k in range(model.dof)]
    row_in = [v[inp] for v in columns]
    row_out = [v[out] for v in columns]
    pivot = next((k for k, a in enumerate(row_in) if a), None)
    if pivot is None or not any(row_out):
        assert gear.status == "locked"
    elif all(row_out[k] * row_in[pivot] == row_in[k] * row_out[pivot] for k in range(model.dof)):
        # Proportional rows: one speed fixes the other, whatever the other coordinates do.
        assert gear.status == "gear"
        assert q(gear.ratio) == row_in[pivot] / row_out[pivot]
    else:
        assert gear.status in ("neutral", "multi_dof")
    # Every gear's dof counts the free speeds of the clusters of input and output, at most the model's.
    assert gear.dof <= model.dof


def test_the_ravigneaux_set_built_both_ways_gives_the_same_table() -> None:
    # Shared ring (two planetary sets on carrier and ring) or the long pinions as a shaft on both sets' planet ports.
    shared_ring = gearspace.analyze_shift_table(load_json(EXAMPLES / "ravigneaux.json"))
    pinion_shaft = gearspace.analyze_shift_table(ravigneaux_shared_pinions())

    def table(analysis: gearspace.ShiftTableAnalysis) -> list[Any]:
        return [
            (
                m.name,
                m.status,
                m.dof,
                q(m.ratio),
                {k: q(v) for k, v in m.slip_speeds.items()},
                {k: q(v) for k, v in m.element_torques.items()},
                q(m.output_torque),
            )
            for m in analysis.gears
        ]

    assert table(shared_ring) == table(pinion_shaft)
    assert [(s.from_gear, s.to_gear, q(s.step)) for s in shared_ring.steps] == [
        (s.from_gear, s.to_gear, q(s.step)) for s in pinion_shaft.steps
    ]
    assert q(shared_ring["1"].ratio) == Fraction(72, 30) and q(shared_ring["R"].ratio) == -2


# -- the first names (analyze_modes, ModeAnalysis, ModeResult, .modes, Step.from_mode) keep working -------------------


def test_the_first_names_give_the_same_analysis() -> None:
    doc = eight_speed()
    first = [("first", ["brake_A", "brake_B", "clutch_C"]), ("second", ["brake_A", "brake_B", "clutch_E"])]
    old = gearspace.analyze_modes(doc, modes=first, models=True)
    new = gearspace.analyze_shift_table(doc, gears=first, models=True)
    assert gearspace.ModeAnalysis is gearspace.ShiftTableAnalysis and isinstance(old, gearspace.ModeAnalysis)
    assert gearspace.ModeResult is gearspace.GearResult and isinstance(old.modes[0], gearspace.ModeResult)
    assert old.modes == old.gears and [g.name for g in old.modes] == ["first", "second"]
    assert old.to_dict() == new.to_dict()
    data = old.to_dict()
    assert "gears" in data and "modes" not in data  # the rows' key of to_dict is "gears" now (the service renames it)
    assert list(data) == ["input", "output", "shift_elements", "shafts", "gears", "steps", "spread", "warnings"]
    (step,) = old.steps
    assert (step.from_mode, step.to_mode) == (step.from_gear, step.to_gear) == ("first", "second")
    assert step.to_dict()["from"] == "first"
    assert gearspace.transmission.analyze_modes is gearspace.analyze_modes
    assert gearspace.transmission.with_engagement is gearspace.with_engagement is gearspace.core.with_engagement


def test_the_engine_does_not_import_the_transmission_analysis() -> None:
    import ast
    from pathlib import Path

    core = Path(gearspace.core.__file__).parent
    for path in core.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom):
                module = "." * node.level + (node.module or "")
                assert "transmission" not in module, f"{path.name} imports {module}"
            elif isinstance(node, ast.Import):
                assert not any("transmission" in a.name for a in node.names), path.name
