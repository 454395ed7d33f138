"""The drivetrain presets (issue 18) and the modes per gear (gearspace.analysis.gear_modes, docs/dynamics.md).

The 8- and 10-speed automatics and the THS-II power split inside a passenger car: engine, torsional damper,
gearbox, (propeller shaft, final drive,) open differential, two half shafts and the vehicle's inertia. In every
gear of their shift tables the model has its torsional modes: the shuffle (the lowest oscillating mode) a few Hz,
falling as the ratio rises, and the damper mode in the tens of Hz.

Hand estimates of the shuffle (all at the wheels, i the gear's ratio times the final drive's 41/13):

- two inertias: J_1 = (J_engine + J_gearbox) i^2 + J_pinion i_fd^2 + J_case + 2 J_side (J_gearbox: the gearbox's
  inertia at its input, sum J_s (w_s / w_input)^2 over its shafts, from its kinematics) against J_vehicle, on the
  half shafts (2 k_half) in series with the propeller shaft (k_prop i_fd^2) and the damper (k_damper i^2):
  omega^2 = k (1/J_1 + 1/J_2). It treats the engine and the gearbox as one body, which holds while the damper is
  much stiffer than the axle seen from the wheels: within 5 % in 1st, 2nd and reverse (the damper at least 5
  times the axle's stiffness there), off by up to 40 % in the top gears, where the damper is the softest spring.
- three inertias (engine | gearbox and axle | vehicle on the damper and the axle spring): the undamped 3 x 3
  problem K v = omega^2 M v, by hand a quadratic in omega^2; within 1 % in every gear, the damper mode (its
  highest frequency) within 2 %. The models' small dampings and the propeller shaft's own mode are the rest.
"""

from __future__ import annotations

import itertools
import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import scipy.linalg

import gearspace
from gearspace import analysis
from gearspace.analysis import AnalysisError
from gearspace.transmission import with_engagement
from tests.helpers import EXAMPLES, load_json, motion, present

# drivetrain preset -> the gearbox preset it is built around
AROUND = {
    "eight_speed_drivetrain": "eight_speed_automatic",
    "ten_speed_drivetrain": "ten_speed_automatic",
    "ths_ii_drivetrain": "ths_ii_power_split",
}
GEARED = ("eight_speed_drivetrain", "ten_speed_drivetrain")
FINAL_DRIVE = 41 / 13


def preset(name: str) -> dict[str, Any]:
    return load_json(EXAMPLES / f"{name}.json")  # type: ignore[no-any-return]


def value(doc: dict[str, Any], cid: str, field: str) -> float:
    """A parameter's value (a number, or a symbol with its value) of a component."""
    parameter = next(c for c in doc["components"] if c["id"] == cid)[field]
    return float(parameter["value"] if isinstance(parameter, dict) else parameter)


@pytest.fixture(scope="module")
def gear_modes() -> dict[str, analysis.GearModesAnalysis]:
    return {name: analysis.gear_modes(EXAMPLES / f"{name}.json") for name in AROUND}


# -- the presets ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", AROUND)
def test_the_gearbox_is_the_gearbox_presets(name: str) -> None:
    doc, base = preset(name), preset(AROUND[name])
    ours = {c["id"]: c for c in doc["components"]}
    moved = {"engine": "carrier"} if name == "ths_ii_drivetrain" else {}  # its engine shaft split by the damper
    for c in base["components"]:
        if c["type"] in ("torque_input", "speed_sensor") or c["id"] in moved:
            continue
        mine = dict(ours[c["id"]])
        if c["type"] == "planetary_gear":
            mine["ports"] = {k: moved.get(v, v) if isinstance(v, str) else v for k, v in mine["ports"].items()}
            theirs = dict(c, ports={k: moved.get(v, v) if isinstance(v, str) else v for k, v in c["ports"].items()})
        else:
            theirs = c
        assert {k: v for k, v in mine.items() if k != "label"} == {k: v for k, v in theirs.items() if k != "label"}
    table, base_table = doc["shift_table"], base["shift_table"]
    assert table["modes"] == base_table["modes"] and table["input"] == base_table["input"]
    # the same exact ratios as the gearbox alone, and the drawing in the table's first gear
    ratios = {g.name: (g.status, g.ratio and g.ratio.exact) for g in gearspace.analyze_shift_table(doc).gears}
    assert ratios == {g.name: (g.status, g.ratio and g.ratio.exact) for g in gearspace.analyze_shift_table(base).gears}
    engaged = {c["id"] for c in doc["components"] if c["type"] == "clutch" and c["engaged"]}
    assert engaged == set(table["modes"][0]["engaged"])


@pytest.mark.parametrize("name", AROUND)
def test_the_drivetrain_around_it(name: str) -> None:
    doc = preset(name)
    ids = {c["id"]: c for c in doc["components"]}
    flexible = {c["id"]: (c["ports"]["a"], c["ports"]["b"]) for c in doc["components"] if c["type"] == "flexible_shaft"}
    assert flexible["half_L"] == ("side_L", "vehicle") and flexible["half_R"] == ("side_R", "vehicle")
    assert flexible["damper"][0] == "engine"
    differential = ids["differential"]
    assert differential["ports"]["sun"] == "side_L" and differential["ports"]["ring"] == "side_R"
    assert value(doc, "differential", "teeth_sun") == value(doc, "differential", "teeth_ring")  # a bevel differential
    # the values of the published order of a passenger car, as the description reasons them
    assert 5_000 <= value(doc, "half_L", "stiffness") <= 15_000
    assert value(doc, "half_L", "stiffness") == value(doc, "half_R", "stiffness")
    assert 100 <= value(doc, "vehicle", "inertia") <= 250  # m r^2: 1,500 to 1,800 kg at 0.3 to 0.33 m
    for c in doc["components"]:
        if c["type"] in ("rigid_shaft", "flexible_shaft") and c["id"] != "housing":
            assert value(doc, c["id"], "damping") > 0, c["id"]  # small but not zero
    if name in GEARED:
        assert (value(doc, "final_drive", "teeth_primary"), value(doc, "final_drive", "teeth_secondary")) == (13, 41)
        assert flexible["prop_shaft"] == ("output", "pinion")
    inputs = {c["id"]: c["ports"]["shaft"] for c in doc["components"] if c["type"] == "torque_input"}
    assert inputs["T_engine"] == "engine" and inputs["T_road"] == "vehicle"
    sensors = {c["id"] for c in doc["components"] if c["type"] in ("speed_sensor", "torsion_sensor")}
    assert {"n_engine", "n_vehicle", "tw_half_L"} <= sensors
    for words in ("round figures chosen here", "shuffle", "damper mode", "kg m^2", "N m/rad"):
        assert words in doc["description"], words  # the values' reasoning
    # power flows left to right: the engine left of the gearbox input, the vehicle right of everything
    # (the layout is Tidy layout's: a torque input is drawn above its shaft, in its column)
    x = {cid: pos["x"] for cid, pos in doc["layout"].items()}
    assert set(x) == set(ids)
    assert x["T_engine"] <= x["engine"] < x["damper"] < x[flexible["damper"][1]] < x["output"] < x["vehicle"]
    assert x["vehicle"] <= x["T_road"] and x["vehicle"] == max(v for k, v in x.items() if k != "T_road")


@pytest.mark.parametrize("name", AROUND)
def test_validates_with_only_the_gearbox_warnings(name: str) -> None:
    found = sorted((d.code.value, tuple(d.components)) for d in gearspace.validate(EXAMPLES / f"{name}.json"))
    expected = sorted(
        (d.code.value, tuple(d.components)) for d in gearspace.validate(EXAMPLES / f"{AROUND[name]}.json")
    )
    assert found == expected  # none, but the THS-II's profile-shifted power-split pinions


# -- modes in every gear --------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", AROUND)
def test_every_gear_has_its_torsional_modes(name: str, gear_modes: dict[str, analysis.GearModesAnalysis]) -> None:
    result = gear_modes[name]
    table = preset(name)["shift_table"]["modes"]
    assert [g.gear for g in result.gears] == [g["name"] for g in table]
    assert result.damper == "damper"  # found next to the shift table's input shaft
    for g in result.gears:
        # shuffle, damper mode, the differential's side gears on the half shafts (and the propeller shaft's)
        assert len(g.modes) == (3 if name == "ths_ii_drivetrain" else 4), g.gear
        shuffle, damper = present(g.shuffle), present(g.damper_mode)
        assert shuffle is g.modes[0] and damper is not shuffle
        assert all(0 < present(m.mode.damping_ratio) < 1 for m in g.modes)  # every one damped, none unstable
        assert 2 <= shuffle.mode.frequency_hz <= 12, (g.gear, shuffle.mode.frequency_hz)
        assert 10 <= damper.mode.frequency_hz <= 40, (g.gear, damper.mode.frequency_hz)  # tens of Hz
        assert damper.spring == "damper" and damper.strain_energy["damper"] > 0.4
        assert math.isclose(sum(shuffle.strain_energy.values()), 1)
        # the differential mode: the side gears against each other, all its strain energy in the half shafts
        differential = next(m for m in g.modes if {"side_L", "side_R"} <= set(m.mode.dominant))
        assert differential.strain_energy["half_L"] + differential.strain_energy["half_R"] > 0.99
        assert g.rigid_modes == 0 and g.real_modes >= 1  # the vehicle's roll-down is real (damped to ground)


@pytest.mark.parametrize("name", GEARED)
def test_the_shuffle_falls_as_the_ratio_rises(name: str, gear_modes: dict[str, analysis.GearModesAnalysis]) -> None:
    forward = sorted((g for g in gear_modes[name].gears if present(g.ratio) > 0), key=lambda g: present(g.ratio))
    assert len(forward) == (8 if name == "eight_speed_drivetrain" else 10)
    shuffle = [present(g.shuffle).mode.frequency_hz for g in forward]
    assert all(low > high for low, high in itertools.pairwise(shuffle)), shuffle
    # 1st, a few Hz; the top gear, under 10 Hz
    assert 2.4 < shuffle[-1] < 2.8 and 8.5 < shuffle[0] < 9.5
    # in the low gears the half shafts twist most in the shuffle; in the top gears the damper does
    assert forward[-1].shuffle is not None and forward[-1].shuffle.spring in ("half_L", "half_R")
    assert forward[0].shuffle is not None and forward[0].shuffle.spring == "damper"


def gearbox_inertia(name: str, engaged: tuple[str, ...]) -> float:
    """The gearbox's inertia at its input shaft in a gear: sum J_s (w_s / w_input)^2 over its rigid shafts."""
    base = preset(AROUND[name])
    model = gearspace.build_model(with_engagement(gearspace.load(base), engaged), symbolic=False)
    speeds = motion(model)
    return sum(
        value(base, c["id"], "inertia") * float(speeds[c["id"]] / speeds["input"]) ** 2
        for c in base["components"]
        if c["type"] == "rigid_shaft" and c["id"] != "housing"
    )


@pytest.mark.parametrize("name", GEARED)
def test_the_shuffle_against_hand_estimates(name: str, gear_modes: dict[str, analysis.GearModesAnalysis]) -> None:
    doc = preset(name)
    J_e, J_v = value(doc, "engine", "inertia"), value(doc, "vehicle", "inertia")
    J_axle = (
        value(doc, "pinion", "inertia") * FINAL_DRIVE**2
        + value(doc, "diff_case", "inertia")
        + 2 * value(doc, "side_L", "inertia")
    )
    k_d, k_p, k_h = (value(doc, s, "stiffness") for s in ("damper", "prop_shaft", "half_L"))
    k_axle = 1 / (1 / (2 * k_h) + 1 / (k_p * FINAL_DRIVE**2))  # half shafts in parallel, the propeller shaft in series
    for g in gear_modes[name].gears:
        i = present(g.ratio) * FINAL_DRIVE
        J_g = gearbox_inertia(name, g.engaged) * i**2 + J_axle
        k_damper = k_d * i**2
        shuffle = present(g.shuffle).mode.frequency_hz
        # two inertias: engine and gearbox as one body against the vehicle, all springs in series
        J_1 = J_e * i**2 + J_g
        k = 1 / (1 / k_axle + 1 / k_damper)
        two = math.sqrt(k * (1 / J_1 + 1 / J_v)) / (2 * math.pi)
        if k_damper >= 5 * k_axle:
            assert two == pytest.approx(shuffle, rel=0.05), g.gear
        # three inertias: engine | gearbox and axle | vehicle
        M = np.diag([J_e * i**2, J_g, J_v])
        K = np.array([[k_damper, -k_damper, 0], [-k_damper, k_damper + k_axle, -k_axle], [0, -k_axle, k_axle]])
        omega = np.sqrt(np.clip(scipy.linalg.eigh(K, M, eigvals_only=True), 0, None)) / (2 * math.pi)
        assert omega[0] == pytest.approx(0, abs=1e-6)  # the drivetrain's free roll with the vehicle
        assert omega[1] == pytest.approx(shuffle, rel=0.01), g.gear
        assert omega[2] == pytest.approx(present(g.damper_mode).mode.frequency_hz, rel=0.02), g.gear
    low = [g for g in gear_modes[name].gears if g.gear in ("1", "2", "R")]
    assert all(value(doc, "damper", "stiffness") * (present(g.ratio) * FINAL_DRIVE) ** 2 >= 5 * k_axle for g in low)


def test_the_power_split_in_its_car(gear_modes: dict[str, analysis.GearModesAnalysis]) -> None:
    (split,) = gear_modes["ths_ii_drivetrain"].gears
    assert (split.gear, split.status, split.ratio) == ("Power split", "multi_dof", None)
    shuffle = present(split.shuffle)
    assert 8 < shuffle.mode.frequency_hz < 13  # MG2 geared 8.6 : 1 to the wheels, against the vehicle
    assert {"mg2", "mg1"} <= set(shuffle.mode.dominant)
    assert split.real_modes == 2  # the free engine-and-MG1 speed of the power split, and the vehicle's roll-down


# -- the library's answers and errors -------------------------------------------------------------------------


def test_the_answer_as_data(gear_modes: dict[str, analysis.GearModesAnalysis]) -> None:
    data = gear_modes["eight_speed_drivetrain"].to_dict()
    assert json.loads(json.dumps(data)) == data
    first = data[0]
    assert (first["gear"], first["ratio_exact"], first["status"], first["shuffle"], first["damper_mode"]) == (
        "1",
        "108/23",
        "gear",
        0,
        1,
    )
    assert first["damper"] == "damper"
    shuffle = first["modes"][0]
    assert set(shuffle) == {
        "eigenvalue",
        "frequency_hz",
        "damped_frequency_hz",
        "damping_ratio",
        "dominant",
        "spring",
        "strain_energy",
    }
    shares = [s["share"] for s in shuffle["strain_energy"]]
    assert shares == sorted(shares, reverse=True) and len(shares) <= 4 and min(shares) >= 0.01


def test_a_subset_of_gears_and_another_damper() -> None:
    result = analysis.gear_modes(EXAMPLES / "eight_speed_drivetrain.json", ["8", "1"], damper="prop_shaft")
    assert [g.gear for g in result.gears] == ["8", "1"]
    assert all(present(g.damper_mode).spring == "prop_shaft" for g in result.gears)
    assert result["1"].shuffle is not None and result["1"].ratio == pytest.approx(108 / 23)
    with pytest.raises(KeyError, match="gears: 8, 1"):
        result["2"]


def test_the_rigid_gearbox_has_gears_without_oscillation() -> None:
    result = analysis.gear_modes(EXAMPLES / "eight_speed_automatic.json")
    assert len(result.gears) == 9 and result.damper is None
    assert all(g.modes == () and g.shuffle is None and g.damper_mode is None for g in result.gears)


def test_errors_name_the_problem(tmp_path: Path) -> None:
    with pytest.raises(AnalysisError, match="shift table"):
        analysis.gear_modes(EXAMPLES / "paper_fig3.json")
    with pytest.raises(AnalysisError, match=r"no gear '9' \(its gears: 1, 2, 3, 4, 5, 6, 7, 8, R\)"):
        analysis.gear_modes(EXAMPLES / "eight_speed_drivetrain.json", ["1", "9"])
    with pytest.raises(AnalysisError, match=r"'engine' is not a flexible shaft.*damper, prop_shaft, half_L, half_R"):
        analysis.gear_modes(EXAMPLES / "eight_speed_drivetrain.json", damper="engine")
    doc = preset("eight_speed_drivetrain")
    for c in doc["components"]:
        if c["id"] == "half_R":
            c["stiffness"] = {"symbol": "k_half_R"}  # a symbol without a value
    with pytest.raises(AnalysisError, match=r"Gear '1' of the shift table: .*k_half_R"):
        analysis.gear_modes(doc)
    empty = preset("eight_speed_drivetrain")
    empty["shift_table"]["modes"] = []
    with pytest.raises(AnalysisError, match="lists no gear"):
        analysis.gear_modes(empty)
