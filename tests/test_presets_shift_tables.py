"""The shift tables of the transmission presets: every mode through the engine against its exact
ratio from hand kinematics and against the published ratio.

Hand kinematics: Willis' equation of a simple planetary set, (z_S + z_R) w_C = z_S w_S + z_R w_R,
written with k = z_R / z_S as w_S + k w_R = (1 + k) w_C; an engaged brake sets a member's speed to
0, an engaged clutch makes two speeds equal; the input speed is 1, the ratio is 1 / w_out.
"""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path
from typing import Any

import pytest

import gearspace
from tests.cases import ravigneaux_shared_pinions
from tests.helpers import EXAMPLES, in_gear, load_json, motion, present, speed_ratio
from tests.test_transmissions import TEN_SPEED_ELEMENTS, TEN_SPEED_GEARS

F = Fraction

# --------------------------------------------------------------------------------------- ZF 8HP70
# S1/R1 = 48/96, S2/R2 = 48/96, S3/R3 = 69/111, S4/R4 = 23/85: k1 = k2 = 2, k3 = 37/23, k4 = 85/23.
# PS1: sun12 + 2 ring1 = 3 carrier1_ring4     PS2: sun12 + 2 ring2_sun3 = 3 input
# PS3: ring2_sun3 + k3 ring3_sun4 = (1 + k3) carrier3     PS4: ring3_sun4 + k4 carrier1_ring4 = (1 + k4) output
K3, K4 = F(111, 69), F(85, 23)
EIGHT_SPEED = {
    # A, B: sun12 = ring1 = 0, so carrier1_ring4 = 0; C: ring3_sun4 = 1; PS4: 1 = (1 + k4) w_out
    "1": (1 + K4, 4.6957),
    # A, B: carrier1_ring4 = 0; PS2: ring2_sun3 = 3/2; E locks PS3: ring3_sun4 = 3/2; PS4: ratio (2/3)(1 + k4)
    "2": (F(2, 3) * (1 + K4), 3.1304),
    # B: sun12 = 3 carrier1_ring4; C, E: PS3 locked at 1, so PS2 gives sun12 = 1, carrier1_ring4 = 1/3;
    # PS4: 1 + k4/3 = (1 + k4) w_out
    "3": (3 * (1 + K4) / (3 + K4), 2.1039),
    # B: sun12 = 3 carrier1_ring4; E locks PS3 at x, D: w_out = x; PS2: sun12 = 3 - 2x;
    # PS4: x + k4 (1 - 2x/3) = (1 + k4) x, so x = 3/5
    "4": (F(5, 3), 1.6667),
    # B: carrier1_ring4 = sun12 / 3 = 1 - (2/3) ring2_sun3; C: ring3_sun4 = 1; D: carrier3 = w_out = o;
    # PS3: ring2_sun3 = (1 + k3) o - k3; PS4: 1 + k4 (1 + 2 k3/3 - 2 (1 + k3) o / 3) = (1 + k4) o
    "5": ((3 * (1 + K4) + 2 * K4 * (1 + K3)) / (3 * (1 + K4) + 2 * K3 * K4), 1.2845),
    # C, D, E: PS3 locked, input = ring3_sun4 = carrier3 = output
    "6": (F(1), 1.0000),
    # A: sun12 = 0, PS2: ring2_sun3 = 3/2; C: ring3_sun4 = 1; D: carrier3 = o; PS3: 3/2 + k3 = (1 + k3) o
    "7": (2 * (1 + K3) / (3 + 2 * K3), 0.8392),
    # A: ring2_sun3 = 3/2; E locks PS3 and D joins its carrier to the output: w_out = 3/2
    "8": (F(2, 3), 0.6667),
    # A, B: carrier1_ring4 = 0, PS4: ring3_sun4 = (1 + k4) o; PS2: ring2_sun3 = 3/2; D: carrier3 = o;
    # PS3: 3/2 + k3 (1 + k4) o = (1 + k3) o, so o (1 - k3 k4) = 3/2
    "R": (F(2, 3) * (1 - K3 * K4), -3.2968),
}
# the ZF figures have four decimals here (tests/cases.py EIGHT_SPEED_GEARS)

# --------------------------------------------------------------------------------------- Ford AOD
# Forward sun S1 = 30 (short and long pinions to the ring: n_p = 2, so S1 and ring turn the same way
# about the carrier: w_S1 - w_C = (z_R / z_S1)(w_R - w_C)), reverse sun S2 = 36 (long pinions only:
# w_S2 + 2 w_R = 3 w_C with z_R / z_S2 = 2), ring 72 = output.
AOD = {
    # low-reverse: carrier 0; forward clutch: S1 = 1; w_S1 = (72/30) w_R
    "1": (F(72, 30), 2.40),
    # intermediate: S2 = 0, so w_C = (2/3) w_R; w_S1 = w_C + (72/30)(w_R - w_C) = (2/3 + 12/15) w_R
    "2": (F(2, 3) + F(72, 30) / 3, 1.47),
    # forward and direct clutches: S1 = carrier = input, the set turns as one
    "3": (F(1), 1.00),
    # overdrive band: S2 = 0, w_C = (2/3) w_R; direct clutch: carrier = input
    "4": (F(2, 3), 0.67),
    # low-reverse: carrier 0; reverse clutch: S2 = 1 = -2 w_R
    "R": (F(-2), -2.00),
}

# ------------------------------------------------------------------------------------ ZF 3HP22
# Common sun 35, R1 = R2 = 73. PS1: 35 sun + 73 ring1 = 108 output (its carrier);
# PS2: 35 sun + 73 output (its ring) = 108 carrier2.
SIMPSON = {
    # A: ring1 = 1; F: carrier2 = 0, so sun = -(73/35) output; PS1: -73 o + 73 = 108 o, o = 73/181
    "1": (F(181, 73), 2.4795),
    # A: ring1 = 1; C: sun = 0; PS1: 73 = 108 o
    "2": (F(108, 73), 1.4795),
    # A and B: ring1 = sun = input, PS1 turns as one
    "3": (F(1), 1.0000),
    # B: sun = 1; D: carrier2 = 0; PS2: 35 + 73 o = 0
    "R": (F(-73, 35), -2.0857),
}
# Wikipedia's 'ZF 3HP22 transmission' gives these four decimals; the rounded ones of the brief and of
# the current 'ZF 3HP transmission' article (2.48 / 2.479, 1.48 / 1.479, 1.00, -2.09 / -2.086) hold too.
SIMPSON_ROUNDED = {"1": (2.479, 2.48), "2": (1.479, 1.48), "3": (1.000, 1.00), "R": (-2.086, -2.09)}

TEN_SPEED = {name: (exact, published) for name, (_, published, exact) in TEN_SPEED_GEARS.items()}

# preset -> (expected table: mode -> (exact ratio, published ratio), half a unit of the last published digit)
GEARED: dict[str, tuple[dict[str, tuple[Fraction, float]], float]] = {
    "eight_speed_automatic": (EIGHT_SPEED, 5e-5),
    "ten_speed_automatic": (TEN_SPEED, 5e-4),  # exact ratios derived in tests/test_transmissions.py
    "ravigneaux": (AOD, 5e-3),
    "simpson_three_speed": (SIMPSON, 5e-5),
}


def preset(name: str) -> dict[str, Any]:
    return load_json(EXAMPLES / f"{name}.json")  # type: ignore[no-any-return]


def table_cases() -> list[tuple[str, str]]:
    return [(name, mode) for name, (table, _) in GEARED.items() for mode in table]


def presets_with_a_table() -> list[Path]:
    return [p for p in sorted(EXAMPLES.glob("*.json")) if "shift_table" in load_json(p)]


# the drivetrain presets around the gearboxes (issue 18; tests/test_drivetrain_presets.py checks that their tables
# and ratios are the gearboxes')
DRIVETRAINS = {"eight_speed_drivetrain", "ten_speed_drivetrain", "ths_ii_drivetrain"}


def test_the_presets_with_a_table() -> None:
    assert {p.stem for p in presets_with_a_table()} == {*GEARED, "ths_ii_power_split", *DRIVETRAINS}
    for name, (table, _) in GEARED.items():
        modes = present(gearspace.load(preset(name)).shift_table).modes
        assert [m.name for m in modes] == list(table), name


@pytest.mark.parametrize(("name", "mode"), table_cases())
def test_every_mode_is_a_gear_of_the_exact_and_published_ratio(name: str, mode: str) -> None:
    doc = preset(name)
    table = present(gearspace.load(doc).shift_table)
    engaged = {m.name: set(m.engaged) for m in table.modes}[mode]
    model = gearspace.build_model(in_gear(doc, engaged), symbolic=False)
    assert model.dof == 1, model.coordinates
    expected, published = GEARED[name][0][mode]
    half_digit = GEARED[name][1]
    ratio = speed_ratio(model, present(table.input), present(table.output))
    assert ratio == expected
    assert float(ratio) == pytest.approx(published, abs=half_digit)
    assert model.warnings == []


@pytest.mark.parametrize("mode", SIMPSON)
def test_simpson_rounded_published_ratios(mode: str) -> None:
    exact = float(SIMPSON[mode][0])
    three, two = SIMPSON_ROUNDED[mode]
    assert exact == pytest.approx(three, abs=5e-4)
    assert exact == pytest.approx(two, abs=5e-3)


def test_the_document_state_is_the_first_mode() -> None:
    # the clutches keep their own engaged flags: each geared preset is drawn in its first gear
    for name in GEARED:
        doc = preset(name)
        first = present(gearspace.load(doc).shift_table).modes[0]
        engaged = {c["id"] for c in doc["components"] if c["type"] == "clutch" and c["engaged"]}
        if name == "ten_speed_automatic":  # drawn with A, B, D, E: its 1st gear
            assert engaged == {TEN_SPEED_ELEMENTS[x] for x in "ABDE"}
        assert engaged == set(first.engaged), name


@pytest.mark.parametrize("mode", AOD)
def test_ravigneaux_built_both_ways_gives_the_same_ratios(mode: str) -> None:
    shared_ring = preset("ravigneaux")
    shared_pinions = ravigneaux_shared_pinions()
    engaged = {m.name: set(m.engaged) for m in present(gearspace.load(shared_ring).shift_table).modes}[mode]
    ratios = []
    for doc in (shared_ring, shared_pinions):
        model = gearspace.build_model(in_gear(doc, engaged), symbolic=False)
        assert model.dof == 1
        ratios.append(speed_ratio(model, "turbine", "ring"))
        # in 3rd the set turns as one: the long pinions stand still on the carrier, and the engine
        # rightly warns that the shaft of their relative speed is locked
        locked = [w.code.value for w in model.warnings] == ["locked_shafts"] and "long_pinion" in model.warnings[
            0
        ].components
        assert model.warnings == [] or (doc is shared_pinions and mode == "3" and locked)
    assert ratios[0] == ratios[1] == AOD[mode][0]
    # every shaft of the shared-ring build moves the same in both
    speeds = [
        motion(gearspace.build_model(in_gear(doc, engaged), symbolic=False)) for doc in (shared_ring, shared_pinions)
    ]
    scale = [s["turbine"] for s in speeds]
    assert {k: v / scale[0] for k, v in speeds[0].items()} == {
        k: v / scale[1] for k, v in speeds[1].items() if k != "long_pinion"
    }


def test_ravigneaux_pinion_shaft_speed() -> None:
    # 1st gear: the carrier is held, the long pinions (18) turn against the ring (72): 72 w_R = 18 w_P
    # about the carrier, and w_R = 30/72 w_in, so w_P = 30/18 w_in relative to the carrier (sign per
    # the engine's convention for the second planet set of pg_small: opposite to the first)
    model = gearspace.build_model(in_gear(ravigneaux_shared_pinions(), {"forward_clutch", "low_reverse_clutch"}))
    speeds = motion(model)
    assert abs(speeds["long_pinion"] / speeds["turbine"]) == F(30, 18)


# ----------------------------------------------------------------------------------- Toyota THS-II
Z_S, Z_R = 30, 78  # power-split device: sun MG1, carrier engine, ring
Z_S2, Z_R2 = 22, 58  # motor speed reduction: sun MG2, carrier held, ring on the ring gear shaft


def test_ths_power_split_mode_has_two_degrees_of_freedom_and_the_lever_relation() -> None:
    doc = preset("ths_ii_power_split")
    table = present(gearspace.load(doc).shift_table)
    assert (table.input, table.output, table.shafts) == ("engine", "output", ("mg1", "mg2"))
    assert [(m.name, m.engaged) for m in table.modes] == [("Power split", ())]
    model = gearspace.build_model(in_gear(doc, set()), symbolic=False)
    assert model.dof == 2
    assert model.coordinates == ("engine", "output")
    for k in range(model.dof):
        w = motion(model, k)
        # lever of the power-split device: (z_S + z_R) w_C = z_S w_S + z_R w_R
        assert (Z_S + Z_R) * w["engine"] == Z_S * w["mg1"] + Z_R * w["ring"]
        # reduction set, carrier held: z_S w_MG2 + z_R w_ring = 0
        assert w["mg2"] == -F(Z_R2, Z_S2) * w["ring"]
        # counter gears 54/55 and final drive 24/77, two direction reversals: z_p w_p + z_s w_s = 0
        assert 54 * w["ring"] + 55 * w["counter"] == 0
        assert 24 * w["counter"] + 77 * w["output"] == 0
        assert w["ring"] == F(55, 54) * F(77, 24) * w["output"]
    # the engine alone at 1 with the vehicle at rest: MG1 at (z_S + z_R)/z_S = 3.6 forward
    at_rest = motion(model, 0)
    assert (at_rest["engine"], at_rest["output"], at_rest["mg1"]) == (F(1), F(0), F(108, 30))
    # vehicle moving forward with the engine stopped: MG1 backwards, output forward
    ev = motion(model, 1)
    assert ev["engine"] == 0 and ev["output"] == 1 and ev["ring"] > 0 and ev["mg1"] < 0 and ev["mg2"] < 0


def test_ths_published_reduction_and_final_drive_ratios() -> None:
    model = gearspace.build_model(preset("ths_ii_power_split"), symbolic=False)
    w = motion(model, 1)  # engine at rest, output 1
    mg2_reduction = -w["mg2"] / w["ring"]
    final_drive = w["ring"] / w["output"]
    assert mg2_reduction == F(58, 22)
    assert float(mg2_reduction) == pytest.approx(2.636, abs=5e-4)
    assert final_drive == F(4235, 1296)  # 3.26775...
    # Toyota's 3.267 is the exact 3.26775 truncated, not rounded: it is off by 0.75 of its last digit
    assert 3.267 <= float(final_drive) < 3.268


def test_every_preset_validates() -> None:
    for path in sorted(EXAMPLES.glob("*.json")):
        diagnostics = gearspace.validate(path)
        assert [d for d in diagnostics if d.severity.value == "error"] == [], path.name
        warnings = sorted((d.code.value, tuple(d.components)) for d in diagnostics)
        # the only warning: Toyota's power-split pinions (23 teeth, profile shifted) do not fit
        # z_R = z_S + 2 z_P = 76 of standard gears; explained in the presets' descriptions
        expected = [("planetary_teeth_mismatch", ("psd",))] if path.stem.startswith("ths_ii") else []
        assert warnings == expected, path.name
