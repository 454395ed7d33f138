"""Every diagnostic, each from a broken (or suspicious) document: code, components, path, words."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path
from typing import Any

import pytest

import gearspace
from gearspace import Code, Diagnostic
from tests.helpers import (
    EXAMPLES,
    clutch,
    document,
    flex,
    gear,
    ground,
    load_json,
    planetary,
    shaft,
    speed_sensor,
    sym,
    torque,
)


def errors_of(doc: Any) -> list[Diagnostic]:
    with pytest.raises(gearspace.TopologyError) as info:
        gearspace.build_model(doc)
    assert gearspace.validate(doc) == list(info.value.diagnostics)
    return info.value.errors


def only_error(doc: Any, code: Code, components: tuple[str, ...] = (), path: str | None = None) -> Diagnostic:
    errors = errors_of(doc)
    assert [e.code for e in errors] == [code], [e.to_dict() for e in errors]
    e = errors[0]
    assert e.components == components
    if path is not None:
        assert e.path == path
    for cid in components:
        assert cid in e.message
    return e


def warnings_of(doc: Any, code: Code) -> list[Diagnostic]:
    model = gearspace.build_model(doc)
    found = [w for w in model.warnings if w.code is code]
    assert found, [w.to_dict() for w in model.warnings]
    return found


PAIR = (shaft("a"), shaft("b"), gear("g", "a", "b", 10, 20))


# -- the document ------------------------------------------------------------------------------


def test_invalid_json(tmp_path: Path) -> None:
    path = tmp_path / "broken.json"
    path.write_text('{"schema_version": 1, "components": [')
    with pytest.raises(gearspace.TopologyError) as info:
        gearspace.load(path)
    assert info.value.errors[0].code is Code.INVALID_JSON
    assert "broken.json" in info.value.errors[0].message


def test_a_path_that_cannot_be_a_file() -> None:
    # A null byte makes the OS refuse the path with ValueError, not OSError (found by test_properties).
    assert [d.code for d in gearspace.validate("\x00")] == [Code.INVALID_DOCUMENT]
    with pytest.raises(gearspace.TopologyError) as info:
        gearspace.build_model("a\x00.json")
    assert [d.code for d in info.value.errors] == [Code.INVALID_DOCUMENT]


def test_not_an_object() -> None:
    only_error([1, 2], Code.INVALID_DOCUMENT)
    only_error({**document(), "components": ["not a component"]}, Code.INVALID_DOCUMENT, path="/components/0")


def test_schema_version() -> None:
    doc = document(*PAIR)
    doc["schema_version"] = 2
    only_error(doc, Code.UNSUPPORTED_SCHEMA_VERSION, path="/schema_version")
    del doc["schema_version"]
    only_error(doc, Code.MISSING_FIELD, path="/schema_version")


def test_unknown_fields() -> None:
    doc = document(*PAIR)
    doc["colour"] = "red"
    only_error(doc, Code.UNKNOWN_FIELD, path="/colour")
    doc = document(shaft("a") | {"inertai": 1}, shaft("b"), PAIR[2])
    only_error(doc, Code.UNKNOWN_FIELD, ("a",), "/components/0/inertai")


def test_invalid_field() -> None:
    only_error(document(*PAIR, name=5), Code.INVALID_FIELD, path="/name")
    doc = document(clutch("c", "a", "b", True), shaft("a"), shaft("b"))
    doc["components"][0]["engaged"] = "yes"
    only_error(doc, Code.INVALID_FIELD, ("c",), "/components/0/engaged")


def test_missing_engaged() -> None:
    doc = document(clutch("c", "a", "b", True), shaft("a"), shaft("b"))
    del doc["components"][0]["engaged"]
    only_error(doc, Code.MISSING_FIELD, ("c",), "/components/0/engaged")


def test_ids() -> None:
    only_error(document(shaft("1st shaft")), Code.INVALID_ID, path="/components/0/id")
    only_error(document(*PAIR, shaft("a")), Code.DUPLICATE_ID, ("a",), "/components/3/id")


def test_unknown_component_type() -> None:
    doc = document(*PAIR, {"id": "x", "type": "belt_drive"})
    e = only_error(doc, Code.UNKNOWN_COMPONENT_TYPE, ("x",), "/components/3/type")
    assert "rigid_shaft" in e.message  # says what is known


# -- ports and wiring --------------------------------------------------------------------------


def test_missing_port() -> None:
    doc = document(*PAIR, speed_sensor("n", "b"))
    del doc["components"][2]["ports"]["secondary"]
    only_error(doc, Code.MISSING_PORT, ("g",), "/components/2/ports/secondary")


def test_invalid_port() -> None:
    doc = document(*PAIR, speed_sensor("n", "b"))
    doc["components"][2]["ports"]["secondary"] = 7
    only_error(doc, Code.INVALID_PORT, ("g",), "/components/2/ports/secondary")


def test_unknown_shaft() -> None:
    doc = document(shaft("a"), gear("g", "a", "nowhere", 10, 20))
    e = only_error(doc, Code.UNKNOWN_SHAFT, ("g",), "/components/1/ports/secondary")
    assert "nowhere" in e.message


def test_port_on_something_that_is_not_a_rigid_shaft() -> None:
    doc = document(shaft("a"), shaft("b"), flex("f", "a", "b"), gear("g", "a", "f", 10, 20))
    e = only_error(doc, Code.NOT_A_RIGID_SHAFT, ("g", "f"), "/components/3/ports/secondary")
    assert "flexible shaft" in e.message


def test_torsion_sensor_needs_a_flexible_shaft() -> None:
    doc = document(*PAIR, {"id": "t", "type": "torsion_sensor", "ports": {"flexible_shaft": "a"}})
    only_error(doc, Code.NOT_A_FLEXIBLE_SHAFT, ("t", "a"), "/components/3/ports/flexible_shaft")


def test_same_shaft_twice() -> None:
    doc = document(shaft("a"), gear("g", "a", "a", 10, 20))
    only_error(doc, Code.SAME_SHAFT_TWICE, ("g", "a"), "/components/1/ports/secondary")


def test_planet_count_mismatch() -> None:
    doc = document(
        shaft("s"),
        shaft("c"),
        shaft("r"),
        planetary("p", sun="s", carrier="c", ring="r", z_sun=20, z_ring=60, z_planets=[20]),
    )
    doc["components"][3]["ports"]["planets"] = [None, None]
    only_error(doc, Code.PLANET_COUNT_MISMATCH, ("p",), "/components/3/ports/planets")


def test_unconnected_components() -> None:
    only_error(document(*PAIR, shaft("lonely")), Code.UNCONNECTED_COMPONENT, ("lonely",), "/components/3")
    doc = document(*PAIR, planetary("p", z_planets=[20]))
    only_error(doc, Code.UNCONNECTED_COMPONENT, ("p",), "/components/3/ports")
    # A single shaft on its own is a (tiny) drivetrain, not a mistake.
    assert gearspace.build_model(document(shaft("a"))).dof == 1


# -- parameters --------------------------------------------------------------------------------


def test_missing_parameter() -> None:
    doc = document(*PAIR)
    del doc["components"][0]["inertia"]
    only_error(doc, Code.MISSING_PARAMETER, ("a",), "/components/0/inertia")
    doc = document(
        shaft("s"), shaft("c"), shaft("r"), planetary("p", sun="s", carrier="c", ring="r", z_ring=60, z_planets=[20])
    )
    only_error(doc, Code.MISSING_PARAMETER, ("p",), "/components/3/teeth_sun")


def test_wrong_parameter_types() -> None:
    only_error(
        document(shaft("a", "heavy"), shaft("b"), PAIR[2]), Code.INVALID_PARAMETER, ("a",), "/components/0/inertia"
    )
    only_error(document(shaft("a", True), shaft("b"), PAIR[2]), Code.INVALID_PARAMETER, ("a",), "/components/0/inertia")
    only_error(
        document(shaft("a", sym("J", "1")), shaft("b"), PAIR[2]),
        Code.INVALID_PARAMETER,
        ("a",),
        "/components/0/inertia/value",
    )
    only_error(document(shaft("a", float("nan")), shaft("b"), PAIR[2]), Code.INVALID_PARAMETER, ("a",))


@pytest.mark.parametrize("name", ["__import__('os')", "1J", "J-1", "", "J 1", "x" * 65])
def test_symbol_names_are_never_evaluated(name: str) -> None:
    doc = document(shaft("a", {"symbol": name}), shaft("b"), PAIR[2])
    only_error(doc, Code.INVALID_SYMBOL_NAME, ("a",), "/components/0/inertia/symbol")


@pytest.mark.parametrize("name", ["lambda", "class", "None", "True", "yield", "import"])
def test_a_python_keyword_is_no_symbol_name(name: str) -> None:
    """The pattern allows it, but the model's sympy text could not be read back (``lambda*x`` is no expression)."""
    doc = document(shaft("a", {"symbol": name, "value": 1}), shaft("b"), PAIR[2])
    e = only_error(doc, Code.INVALID_SYMBOL_NAME, ("a",), "/components/0/inertia/symbol")
    assert f"'{name}'" in e.message and "keyword" in e.message
    # a name that only starts like one is a name
    assert gearspace.validate(document(shaft("a", {"symbol": f"{name}_1", "value": 1}), shaft("b"), PAIR[2])) == []


def test_negative_inertia_and_damping() -> None:
    e = only_error(
        document(shaft("a", -1), shaft("b"), PAIR[2]), Code.NEGATIVE_PARAMETER, ("a",), "/components/0/inertia"
    )
    assert "inertia" in e.message
    only_error(document(shaft("a", 1, sym("d", -0.1)), shaft("b"), PAIR[2]), Code.NEGATIVE_PARAMETER, ("a",))


def test_zero_stiffness() -> None:
    doc = document(shaft("a"), shaft("b"), flex("f", "a", "b", stiffness=0))
    only_error(doc, Code.NONPOSITIVE_STIFFNESS, ("f",), "/components/2/stiffness")


@pytest.mark.parametrize("teeth", [0, -3, 12.5])
def test_zero_negative_or_fractional_teeth(teeth: Any) -> None:
    doc = document(shaft("a"), shaft("b"), gear("g", "a", "b", teeth, 20))
    only_error(doc, Code.INVALID_TEETH_COUNT, ("g",), "/components/2/teeth_primary")


def test_whole_float_teeth_are_accepted() -> None:
    assert gearspace.build_model(document(shaft("a"), shaft("b"), gear("g", "a", "b", 10.0, 20))).dof == 1


def test_teeth_symbol_with_a_fractional_value() -> None:
    # The same symbol as an inertia (value 2.5) and as teeth: a teeth count must be whole.
    doc = document(shaft("a", sym("z", 2.5)), shaft("b"), gear("g", "a", "b", sym("z"), 20))
    only_error(doc, Code.INVALID_TEETH_COUNT, ("a", "g"))


def test_huge_numbers() -> None:
    only_error(document(shaft("a", 1e300), shaft("b"), PAIR[2]), Code.PARAMETER_TOO_LARGE, ("a",))
    only_error(document(shaft("a"), shaft("b"), gear("g", "a", "b", 10**9, 20)), Code.PARAMETER_TOO_LARGE, ("g",))


def test_conflicting_symbol_values() -> None:
    doc = document(shaft("a", sym("J", 1)), shaft("b", sym("J", 2)), PAIR[2])
    only_error(doc, Code.CONFLICTING_SYMBOL_VALUES, ("a", "b"), "/components/1/inertia/value")


# -- state priority and layout -----------------------------------------------------------------


def test_state_priority() -> None:
    only_error(document(*PAIR, state_priority=["zz"]), Code.UNKNOWN_STATE, path="/state_priority/0")
    only_error(document(*PAIR, state_priority=["g"]), Code.NOT_A_STATE, ("g",), "/state_priority/0")
    only_error(document(*PAIR, state_priority=["a", "a"]), Code.DUPLICATE_STATE, ("a",), "/state_priority/1")


def test_layout() -> None:
    only_error(document(*PAIR, layout={"a": {"x": "left", "y": 0}}), Code.INVALID_LAYOUT, path="/layout/a")
    # Entries of ids that are gone are ignored, and extra editor fields are kept.
    doc = document(*PAIR, layout={"gone": {"x": 1, "y": 2}, "a": {"x": 0, "y": 0, "rotation": 90}})
    assert gearspace.load(doc).layout["a"]["rotation"] == 90


def test_the_list_of_problems_is_cut_at_200() -> None:
    doc = document(*PAIR, *[shaft(f"lonely{i}") for i in range(300)])
    errors = errors_of(doc)
    assert len(errors) == 200
    assert errors[-1].code is Code.TOO_MANY_PROBLEMS and "101 more problems" in errors[-1].message


def test_every_error_is_reported_at_once() -> None:
    doc = document(shaft("a", -1), shaft("b", "x"), gear("g", "a", "nowhere", 0, 20), speed_sensor("n", "b"))
    codes = {e.code for e in errors_of(doc)}
    assert codes == {Code.NEGATIVE_PARAMETER, Code.INVALID_PARAMETER, Code.UNKNOWN_SHAFT, Code.INVALID_TEETH_COUNT}


# -- found by computing ------------------------------------------------------------------------


def test_singular_mass_matrix_names_the_massless_shafts() -> None:
    doc = document(shaft("m", 1), shaft("a", 0), shaft("b", 0), gear("g", "a", "b", 10, 20), flex("f", "m", "a"))
    e = only_error(doc, Code.SINGULAR_MASS_MATRIX, ("a", "b"))
    assert "inertia" in e.message


def test_singular_planetary_with_one_inertia() -> None:
    # Two degrees of freedom, but only the sun has inertia: ring and carrier can move without it.
    doc = document(
        shaft("s", 1),
        shaft("r", 0),
        shaft("c", 0),
        planetary("p", sun="s", ring="r", carrier="c", z_sun=30, z_ring=78, z_planets=[24]),
    )
    (e,) = errors_of(doc)
    assert e.code is Code.SINGULAR_MASS_MATRIX
    assert set(e.components) == {"r", "c"}


def test_singular_only_at_the_given_values() -> None:
    doc = document(shaft("a", sym("J_a", 0)), shaft("b", sym("J_b", 0)), PAIR[2])
    only_error(doc, Code.SINGULAR_MASS_MATRIX, ("a", "b"))
    assert gearspace.build_model(doc, numeric=False).dof == 1  # the symbolic model exists


def test_redundant_constraint_in_a_consistent_gear_loop() -> None:
    # Two gear pairs between the same shafts with the same ratio: the second adds nothing.
    doc = document(shaft("a"), shaft("b"), gear("g1", "a", "b", 10, 20), gear("g2", "a", "b", 15, 30))
    (w,) = warnings_of(doc, Code.REDUNDANT_CONSTRAINT)
    assert w.components == ("g2", "g1")
    assert w.path == "/components/3"
    assert gearspace.build_model(doc).dof == 1


def test_contradicting_gears_lock_shafts() -> None:
    doc = document(shaft("a"), shaft("b"), gear("g1", "a", "b", 10, 20), gear("g2", "a", "b", 10, 30))
    (w,) = warnings_of(doc, Code.LOCKED_SHAFTS)
    assert set(w.components) == {"a", "b", "g1", "g2"}
    assert "contradict" in w.message
    warnings_of(doc, Code.FULLY_LOCKED)


def test_gear_to_a_grounded_shaft_locks_it() -> None:
    doc = document(
        shaft("a"), shaft("b"), shaft("c"), ground("gnd", "a"), gear("g", "a", "b", 10, 20), flex("f", "b", "c")
    )
    (w,) = warnings_of(doc, Code.LOCKED_SHAFTS)
    assert w.components[0] == "b"
    assert "'a'" in w.message


def test_an_engaged_brake_is_not_a_warning() -> None:
    doc = document(
        shaft("housing"),
        shaft("s"),
        shaft("m"),
        ground("gnd", "housing"),
        clutch("brake", "s", "housing", True),
        flex("f", "s", "m"),
    )
    assert gearspace.build_model(doc).warnings == []


def test_fully_locked() -> None:
    doc = document(shaft("a"), ground("gnd", "a"))
    warnings_of(doc, Code.FULLY_LOCKED)
    model = gearspace.build_model(doc)
    assert model.dof == 0 and model.A.shape == (0, 0)


def test_planetary_teeth_mismatch() -> None:
    doc = document(
        shaft("s"),
        shaft("c"),
        shaft("r"),
        planetary("p", sun="s", carrier="c", ring="r", z_sun=30, z_ring=80, z_planets=[24]),
    )
    (w,) = warnings_of(doc, Code.PLANETARY_TEETH_MISMATCH)
    assert w.components == ("p",) and "78" in w.message
    # 2 teeth off: what profile-shifted pinions take up (issue 18: it read like an error)
    assert "A difference of 2 teeth is taken up by profile-shifted pinions" in w.message
    assert "check the teeth" not in w.message


@pytest.mark.parametrize(
    ("teeth", "expected"),
    [
        ((30, 77, 23), "A difference of 1 tooth is taken up by profile-shifted pinions"),
        ((30, 74, 23), "A difference of 2 teeth is taken up by profile-shifted pinions"),
        ((10, 50, 10), "A difference of 20 teeth is more than profile-shifted gears take up (2 at most): check the"),
        ((30, 79, 23), "A difference of 3 teeth is more than profile-shifted gears take up"),
    ],
)
def test_planetary_teeth_mismatch_says_when_profile_shift_explains_it(
    teeth: tuple[int, int, int], expected: str
) -> None:
    z_sun, z_ring, z_planet = teeth
    doc = document(
        shaft("s"),
        shaft("c"),
        shaft("r"),
        planetary("p", sun="s", carrier="c", ring="r", z_sun=z_sun, z_ring=z_ring, z_planets=[z_planet]),
    )
    (w,) = warnings_of(doc, Code.PLANETARY_TEETH_MISMATCH)
    assert w.severity == "warning"
    assert f"z_R = z_S + 2 z_P = {z_sun + 2 * z_planet}" in w.message and expected in w.message
    assert "The model uses the numbers as given" in w.message


def test_the_ths_ii_preset_explains_its_profile_shifted_pinions() -> None:
    doc = load_json(EXAMPLES / "ths_ii_power_split.json")
    (w,) = [d for d in gearspace.validate(doc) if d.code == Code.PLANETARY_TEETH_MISMATCH]
    assert w.severity == "warning" and w.components == ("psd",)
    assert w.message.startswith("The planetary set 'psd' has z_S = 30, z_R = 78, z_P = 23: standard (unshifted)")
    assert "profile-shifted pinions" in w.message and "THS-II" in w.message


def test_missing_values() -> None:
    doc = document(shaft("a", sym("J_a")), shaft("b", sym("J_b", 2)), PAIR[2])
    (w,) = warnings_of(doc, Code.MISSING_VALUES)
    assert "J_a" in w.message and w.components == ("a",)
    model = gearspace.build_model(doc)
    assert model.A.numeric is None and model.A.symbolic is not None
    assert model.missing_values == ["J_a"]
    assert [d.code for d in gearspace.validate(doc)] == [Code.MISSING_VALUES]


def test_value_dependent_structure() -> None:
    # Symbolic teeth make the loop contradictory in general; at these values it is consistent.
    doc = document(
        shaft("a"),
        shaft("b"),
        gear("g1", "a", "b", sym("z_1", 10), sym("z_2", 20)),
        gear("g2", "a", "b", sym("z_3", 15), sym("z_4", 30)),
    )
    (w,) = warnings_of(doc, Code.VALUE_DEPENDENT_STRUCTURE)
    assert set(w.components) == {"g1", "g2"}
    model = gearspace.build_model(doc)
    assert model.dof == 0 and model.A.numeric is None


def test_ineffective_planetary() -> None:
    doc = document(shaft("s"), shaft("r"), planetary("p", sun="s", ring="r", z_sun=30, z_ring=78, z_planets=[24]))
    (w,) = warnings_of(doc, Code.INEFFECTIVE_PLANETARY)
    assert w.components == ("p",)


def test_examples_have_no_diagnostics() -> None:
    for path in sorted(EXAMPLES.glob("*.json")):
        found = [(d.code, d.components) for d in gearspace.validate(path)]
        # but the THS-II presets' documented warning: Toyota's profile-shifted power-split pinions
        # (23 teeth) do not fit z_R = z_S + 2 z_P = 76 of standard gears
        expected = [(Code.PLANETARY_TEETH_MISMATCH, ("psd",))] if path.stem.startswith("ths_ii") else []
        assert found == expected, path.name


# -- the shift table ---------------------------------------------------------------------------


def with_table(**table: Any) -> dict[str, Any]:
    return document(*PAIR, clutch("c", "a", "b", False), shift_table=table)


def test_shift_table_errors_name_the_entry() -> None:
    e = only_error(with_table(modes={"1": ["c"]}), Code.INVALID_SHIFT_TABLE, path="/shift_table/modes")
    assert "list of at most 4096 modes" in e.message
    only_error(
        with_table(modes=[{"name": "", "engaged": []}]), Code.INVALID_SHIFT_TABLE, path="/shift_table/modes/0/name"
    )
    e = only_error(
        with_table(modes=[{"name": "1", "engaged": ["zz"]}]), Code.UNKNOWN_CLUTCH, path="/shift_table/modes/0/engaged/0"
    )
    assert "Mode '1' of the shift table engages 'zz'" in e.message
    e = only_error(with_table(modes=[{"name": "1", "engaged": ["g"]}]), Code.NOT_A_CLUTCH, ("g",))
    assert "a spur gear" in e.message
    only_error(with_table(modes=[{"name": "1", "engaged": []}, {"name": "1", "engaged": ["c"]}]), Code.DUPLICATE_MODE)
    only_error(with_table(input="a", output="a", modes=[]), Code.SAME_SHAFT_TWICE, ("a",), "/shift_table/output")
    only_error(with_table(input="g", modes=[]), Code.NOT_A_RIGID_SHAFT, ("g",), "/shift_table/input")
    only_error(with_table(output="nowhere", modes=[]), Code.UNKNOWN_SHAFT, path="/shift_table/output")
    only_error(with_table(modes=[], colour="red"), Code.UNKNOWN_FIELD, path="/shift_table/colour")
    only_error(with_table(), Code.MISSING_FIELD, path="/shift_table/modes")
    assert (
        gearspace.validate(with_table(input="a", output="b", shafts=["a"], modes=[{"name": "1", "engaged": ["c"]}]))
        == []
    )


def test_the_transmission_analysis_diagnostics() -> None:
    doc = document(*PAIR, *[clutch(f"c{i}", "a", "b", False) for i in range(13)])
    with pytest.raises(gearspace.TopologyError) as caught:
        gearspace.analyze_shift_table(doc, input="a", output="b", enumerate=True)
    assert [d.code for d in caught.value.errors] == [Code.TOO_MANY_MODES]
    parallel = document(shaft("a"), shaft("b"), clutch("c1", "a", "b", True), clutch("c2", "a", "b", True))
    both = gearspace.analyze_shift_table(parallel, input="a", output="b", gears=[("both", ["c1", "c2"])]).gears[0]
    assert both.status == "gear" and both.element_torques == {"c1": None, "c2": None}
    assert [w.code for w in both.warnings] == [Code.REDUNDANT_CONSTRAINT, Code.INDETERMINATE_TORQUES]


# -- a topology built by hand (gearspace.Topology(...)) is checked like a document ------------------------------


def hand_built(*components: Any, **fields: Any) -> gearspace.Topology:
    return gearspace.Topology(tuple(components), **fields)


def value(v: Any) -> gearspace.Parameter:
    return gearspace.Parameter(None, v)


def rigid(cid: str) -> gearspace.RigidShaft:
    return gearspace.RigidShaft(cid, value(1), value(0))


def hand_built_errors(topology: gearspace.Topology) -> list[tuple[Code, tuple[str, ...], str]]:
    """The errors of a topology built by hand, the same from load, build_model and validate."""
    with pytest.raises(gearspace.TopologyError) as info:
        gearspace.load(topology)
    with pytest.raises(gearspace.TopologyError) as built:
        gearspace.build_model(topology)
    assert built.value.diagnostics == info.value.diagnostics == tuple(gearspace.validate(topology))
    return [(e.code, e.components, e.path) for e in info.value.errors]


def test_a_hand_built_topology_with_a_bad_reference() -> None:
    """Found when it is loaded, as for a document; not as a KeyError in the assembly."""
    topology = hand_built(rigid("a"), rigid("b"), gearspace.SpurGear("g", "a", "nowhere", value(10), value(20)))
    assert hand_built_errors(topology) == [
        (Code.UNKNOWN_SHAFT, ("g",), "/components/2/ports/secondary"),
        (Code.UNCONNECTED_COMPONENT, ("b",), "/components/1"),
    ]
    sensor = hand_built(rigid("a"), gearspace.TorqueInput("T", "a"), gearspace.SpeedSensor("n", "a "))
    assert hand_built_errors(sensor) == [(Code.UNKNOWN_SHAFT, ("n",), "/components/2/ports/shaft")]
    ordered = hand_built(rigid("a"), gearspace.TorqueInput("T", "a"), state_priority=("b",))
    assert hand_built_errors(ordered) == [(Code.UNKNOWN_STATE, (), "/state_priority/0")]


def test_a_hand_built_topology_with_duplicate_ids() -> None:
    topology = hand_built(rigid("a"), rigid("a"), gearspace.TorqueInput("T", "a"))
    assert hand_built_errors(topology) == [(Code.DUPLICATE_ID, ("a",), "/components/1/id")]
    clash = hand_built(rigid("a"), rigid("b"), gearspace.SpurGear("a", "a", "b", value(10), value(20)))
    assert hand_built_errors(clash) == [  # the second 'a' is not read, so nothing attaches the shafts
        (Code.DUPLICATE_ID, ("a",), "/components/2/id"),
        (Code.UNCONNECTED_COMPONENT, ("a",), "/components/0"),
        (Code.UNCONNECTED_COMPONENT, ("b",), "/components/1"),
    ]


def test_a_hand_built_topology_with_wrong_port_kinds() -> None:
    flexible = gearspace.FlexibleShaft("f", "a", "b", value(100), value(0))
    torsion_of_a_rigid_shaft = hand_built(rigid("a"), rigid("b"), flexible, gearspace.TorsionSensor("t", "a"))
    assert hand_built_errors(torsion_of_a_rigid_shaft) == [
        (Code.NOT_A_FLEXIBLE_SHAFT, ("t", "a"), "/components/3/ports/flexible_shaft")
    ]
    gear_on_a_flexible_shaft = hand_built(
        rigid("a"), rigid("b"), flexible, gearspace.SpurGear("g", "a", "f", value(10), value(20))
    )
    assert hand_built_errors(gear_on_a_flexible_shaft) == [
        (Code.NOT_A_RIGID_SHAFT, ("g", "f"), "/components/3/ports/secondary")
    ]
    shifting_a_shaft = hand_built(
        rigid("a"), rigid("b"), flexible, shift_table=gearspace.ShiftTable((gearspace.ShiftMode("1st", ("a",)),))
    )
    assert hand_built_errors(shifting_a_shaft) == [(Code.NOT_A_CLUTCH, ("a",), "/shift_table/modes/0/engaged/0")]


def test_a_hand_built_topology_with_wrong_values() -> None:
    """Whatever the objects hold, the parser says what is wrong (no AttributeError on the way)."""
    unset = hand_built(gearspace.RigidShaft("a", value(None), value(-1)))
    assert hand_built_errors(unset) == [
        (Code.INVALID_PARAMETER, ("a",), "/components/0/inertia"),
        (Code.NEGATIVE_PARAMETER, ("a",), "/components/0/damping"),
    ]
    keyword = hand_built(gearspace.RigidShaft("a", gearspace.Parameter("lambda", None), value(0)))
    assert hand_built_errors(keyword) == [(Code.INVALID_SYMBOL_NAME, ("a",), "/components/0/inertia/symbol")]
    not_components = hand_built("a shaft", 3)
    assert hand_built_errors(not_components) == [
        (Code.INVALID_DOCUMENT, (), "/components/0"),
        (Code.INVALID_DOCUMENT, (), "/components/1"),
    ]


def test_a_right_hand_built_topology_is_read_as_its_document() -> None:
    import pickle
    from fractions import Fraction

    import sympy

    topology = hand_built(
        gearspace.RigidShaft("a", value(Fraction(1, 3)), gearspace.Parameter("d", 0.5)),
        gearspace.TorqueInput("T", "a"),
        name="by hand",
        layout={"a": {"x": 1, "y": 2}},
    )
    loaded = gearspace.load(topology)
    assert loaded.to_document() == topology.to_document() == gearspace.load(loaded.to_document()).to_document()
    assert (loaded.name, loaded.layout) == ("by hand", {"a": {"x": 1, "y": 2}})
    inertia = loaded.by_id("a").parameters()["inertia"].value
    assert inertia == sympy.Rational(1, 3)  # exact, not the float its document text would hold
    exact_a = gearspace.build_model(topology).A.exact
    assert exact_a is not None and exact_a[0, 0] == -sympy.Rational(3, 2)
    # What load made is taken as it is, also after a trip to a worker process, and so is a change of engagement;
    # a topology changed by dataclasses.replace is checked again.
    assert gearspace.load(loaded) is loaded
    assert gearspace.load(pickle.loads(pickle.dumps(loaded))) == loaded
    assert gearspace.load(gearspace.with_engagement(loaded, [])) == loaded
    renamed = dataclasses.replace(loaded, components=(*loaded.components[:1], gearspace.TorqueInput("T", "b")))
    assert hand_built_errors(renamed) == [
        (Code.UNKNOWN_SHAFT, ("T",), "/components/1/ports/shaft"),
        (Code.UNCONNECTED_COMPONENT, ("a",), "/components/0"),
    ]


def test_a_layout_key_that_is_not_text() -> None:
    """A dict document (not JSON) may have any key: a diagnostic, not a TypeError."""
    only_error(document(*PAIR, layout={1: {"x": 0, "y": 0}}), Code.INVALID_LAYOUT, (), "/layout")


def test_torque_and_sensor_helpers_are_valid() -> None:
    doc = document(*PAIR, torque("T", "a"), speed_sensor("n", "b"))
    assert gearspace.validate(doc) == []


def test_every_code_has_a_test() -> None:
    # Every code is asserted by a test above (through only_error / warnings_of / an assert), but the two only the
    # service gives (too_many_components, checks_incomplete): tests/api/test_error_codes.py provokes those, and
    # every code again, through the API.
    tested = set(re.findall(r"Code\.([A-Z_]+)", Path(__file__).read_text()))
    assert {c.name for c in Code} - tested == {"TOO_MANY_COMPONENTS", "CHECKS_INCOMPLETE"}


def test_the_dynamic_analysis_warnings() -> None:
    from gearspace import analysis
    from gearspace.api.analysis_request import analyze_request

    def codes(result: dict[str, Any]) -> list[str]:
        return [w["code"] for w in result["warnings"]]

    free_pair = document(shaft("a"), shaft("b"), flex("f", "a", "b", stiffness=100, damping=0), torque("T", "a"))
    assert codes(analyze_request(free_pair, {})) == [Code.UNDAMPED_MODES.value]
    stiff = document(shaft("a"), shaft("b", damping=0.1), flex("f", "a", "b", stiffness=1e9), torque("T", "a"))
    coarse = analyze_request(stiff, {"time_response": {"kind": "step", "t_end": 1, "points": 11}})
    assert codes(coarse) == [Code.COARSE_TIME_GRID.value]
    # no document of passive components is unstable: a model changed by hand is
    linear = analysis.linear_model(gearspace.build_model(document(shaft("s", 1, 1), torque("T", "s")), symbolic=False))
    unstable = dataclasses.replace(linear, A=-linear.A)
    assert [d.code for d in analysis.mode_warnings(unstable)] == [Code.UNSTABLE_MODEL]
    # a slip-phase shift whose clutch cannot bring the driven shaft into step, and one that locks too weak to hold
    pair = document(shaft("a", 0.5), shaft("b", 1.5), clutch("c", "a", "b", False), torque("T", "a"))

    def press(profile: dict[str, Any]) -> list[str]:
        slip = {"from": [], "to": ["c"], "start": 0.5, "clutch_torque": profile, "output": "b", "engine": "a"}
        shift = {"slip": slip, "inputs": {"T": {"kind": "constant", "value": 30}}, "t_end": 3}
        return codes(analyze_request(pair, {"modes": False, "shift": {**shift, "initial_state": {"a": 50, "b": 0}}}))

    assert press({"kind": "constant", "value": 10}) == [Code.CLUTCH_NOT_LOCKED.value]
    weak = {"kind": "table", "points": [[0, 120], [1.0, 120], [1.1, 1]]}
    assert press(weak) == [Code.CLUTCH_SLIPS_AFTER_LOCK.value]
