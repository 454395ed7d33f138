"""A shift with its slip phase (issue 18): the on-coming element slips with a prescribed torque and locks when its
slip speed reaches zero. Checked against the closed forms of a two-inertia clutch engagement (slip time, energy),
the energy balance of every shift (upshifts and downshifts, power on and off, random drivetrains), the lock instant
on grids coarser than the answer, and the 8-speed drivetrain's shift from 1st to 2nd."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gearspace
from gearspace import analysis
from gearspace.analysis import AnalysisError, Signal, simulate_slip_shift
from gearspace.analysis.clutch_torque import ClutchTorque
from gearspace.analysis.slip import SlipShiftSimulation, uniform_motion
from gearspace.api.analysis_request import analyze_request
from tests.helpers import (
    EXAMPLES,
    clutch,
    document,
    flex,
    gear,
    load_json,
    shaft,
    speed_sensor,
    torque,
    torsion_sensor,
)


def two_inertias(J1: float, J2: float, d1: float = 0.0, d2: float = 0.0) -> gearspace.Topology:
    return gearspace.load(
        document(
            shaft("a", J1, d1),
            shaft("b", J2, d2),
            clutch("c", "a", "b", False),
            torque("T", "a"),
            speed_sensor("n_a", "a"),
        )
    )


def engage(
    topology: gearspace.Topology,
    profile: dict[str, Any],
    *,
    w1: float,
    w2: float,
    T: float = 0.0,
    start: float = 0.5,
    t_end: float = 3.0,
    points: int = 7,
) -> SlipShiftSimulation:
    """Press the clutch between a and b from ``start`` on, a torque T on a throughout."""
    return simulate_slip_shift(
        topology,
        {"from": [], "to": ["c"], "start": start, "clutch_torque": profile, "output": "b", "engine": "a"},
        t_end=t_end,
        points=points,
        inputs={"T": Signal("constant", value=T)},
        initial_state={"a": w1, "b": w2},
    )


def balance_closes(simulation: SlipShiftSimulation, tolerance: float = 1e-9) -> None:
    balance = simulation.slip["energy_balance"]
    assert balance["relative_residual"] < tolerance, balance
    assert balance["damping_j"] >= -1e-9 * max(1.0, abs(balance["initial_j"]))
    assert balance["clutch_j"] == pytest.approx(simulation.slip["dissipated_energy_j"], rel=1e-12, abs=1e-9)


# -- the two-inertia clutch against its closed forms -------------------------------------------------------------


@pytest.mark.parametrize(("w1", "w2"), [(100.0, 20.0), (-30.0, 50.0)])
def test_two_free_inertias_lock_at_the_closed_form_time_and_dissipate_the_closed_form_energy(
    w1: float, w2: float
) -> None:
    J1, J2, Tc = 0.5, 1.5, 40.0
    simulation = engage(two_inertias(J1, J2), {"kind": "constant", "value": Tc}, w1=w1, w2=w2)
    slip = simulation.slip
    s0 = w1 - w2
    assert slip["slip_direction"] == np.sign(s0)
    # s' = -Tc sign(s0) (1/J1 + 1/J2): the slip falls linearly to zero
    assert slip["locked"] and slip["time_to_lock"] == pytest.approx(abs(s0) / (Tc * (1 / J1 + 1 / J2)), rel=1e-12)
    assert slip["dissipated_energy_j"] == pytest.approx(J1 * J2 * s0**2 / (2 * (J1 + J2)), rel=1e-12)
    # the grid (0.5 s apart) is coarser than the answer: the lock instant is found between samples
    assert slip["lock_time"] not in list(np.linspace(0, 3, 7))
    common = (J1 * w1 + J2 * w2) / (J1 + J2)
    assert simulation.states["a"][-1] == pytest.approx(common) and simulation.states["b"][-1] == pytest.approx(common)
    # locking at zero slip loses nothing; the clutch torque always opposed the slip
    assert slip["lock_energy_jump_j"] == pytest.approx(0.0, abs=1e-9)
    torque_on_a, slip_speed = np.array(slip["element_torque_nm"]), np.array(slip["slip_speed_rad_s"])
    slipping = (simulation.t > 0.5) & (simulation.t < slip["lock_time"])
    assert np.all(torque_on_a[slipping] * slip_speed[slipping] < 0)
    assert np.all(np.array(slip["clutch_power_w"]) >= 0)
    balance_closes(simulation)
    assert [e["applied"] for e in simulation.events] == [[], ["c"]]
    assert [s["dof"] for s in simulation.segments] == [2, 2, 1]


def test_a_driven_inertia_locks_later_by_the_closed_form() -> None:
    # T on J1 in the direction of the slip: s' = T/J1 - Tc (1/J1 + 1/J2), and the common speed then grows at T/(J1+J2)
    J1, J2, Tc, T, w1, w2 = 0.4, 1.2, 60.0, 15.0, 150.0, 50.0
    start, t_end = 0.25, 2.0
    simulation = engage(
        two_inertias(J1, J2), {"kind": "constant", "value": Tc}, w1=w1, w2=w2, T=T, start=start, t_end=t_end
    )
    slip = simulation.slip
    s_start = w1 - w2  # b is free before the start and a is driven: a gains T/J1 per second
    s_start += T / J1 * start
    rate = Tc * (1 / J1 + 1 / J2) - T / J1
    lock = s_start / rate
    assert slip["time_to_lock"] == pytest.approx(lock, rel=1e-12)
    assert slip["dissipated_energy_j"] == pytest.approx(Tc * s_start * lock / 2, rel=1e-12)  # T_c * mean slip * time
    momentum = J1 * w1 + J2 * w2 + T * t_end  # the clutch's torques cancel; T adds its impulse
    assert J1 * simulation.states["a"][-1] + J2 * simulation.states["b"][-1] == pytest.approx(momentum, rel=1e-12)
    assert simulation.states["a"][-1] == pytest.approx(simulation.states["b"][-1], rel=1e-12)
    balance_closes(simulation)
    work = slip["energy_balance"]["input_work_j"]["T"]
    assert work == pytest.approx(T * np.trapezoid(simulation.states["a"], simulation.t), rel=1e-3)


@pytest.mark.parametrize("points", [3, 5, 11, 101])
def test_a_torque_ramp_locks_at_the_closed_form_instant_on_any_grid(points: int) -> None:
    # T_c = r tau: s(tau) = s0 - r tau^2 / 2 (1/J1 + 1/J2), zero at sqrt(2 s0 / (r (1/J1 + 1/J2)))
    J1, J2, r, s0 = 0.3, 0.9, 200.0, 60.0
    simulation = engage(
        two_inertias(J1, J2),
        {"kind": "ramp", "initial": 0, "final": 2000, "duration": 10},
        w1=s0,
        w2=0.0,
        start=0.2,
        t_end=2.0,
        points=points,
    )
    expected = math.sqrt(2 * s0 / (r * (1 / J1 + 1 / J2)))
    assert simulation.slip["time_to_lock"] == pytest.approx(expected, rel=1e-10)
    # the energy: integral of r tau s(tau) d tau = r s0 T^2 / 2 - r^2 (1/J1 + 1/J2) T^4 / 8
    k = 1 / J1 + 1 / J2
    energy = r * s0 * expected**2 / 2 - r**2 * k * expected**4 / 8
    assert simulation.slip["dissipated_energy_j"] == pytest.approx(energy, rel=1e-10)
    balance_closes(simulation)


def test_a_table_and_a_fill_profile() -> None:
    table = ClutchTorque.from_dict({"kind": "table", "points": [[0, 0], [0.1, 100], [0.3, 50]]}, "c")
    assert table.sample(np.array([-1, 0, 0.05, 0.2, 1.0])).tolist() == [0, 0, 50, 75, 50]
    fill = ClutchTorque.from_dict({"kind": "fill", "max": 100, "delay": 0.1, "time_constant": 0.05}, "c")
    assert fill.sample(np.array([0.0, 0.1, 0.15])) == pytest.approx([0, 0, 100 * (1 - math.exp(-1))])
    assert fill.breakpoints() == (0.1,) and table.breakpoints() == (0.0, 0.1, 0.3)
    # a table's kinks are samples of the simulation: its ramp is exact, as the closed form of a ramp shows
    J1, J2, s0 = 0.3, 0.9, 60.0
    simulation = engage(
        two_inertias(J1, J2), {"kind": "table", "points": [[0, 0], [5, 1000]]}, w1=s0, w2=0.0, start=0.2, points=4
    )
    assert simulation.slip["time_to_lock"] == pytest.approx(math.sqrt(2 * s0 / (200 * (1 / J1 + 1 / J2))), rel=1e-10)
    filled = engage(
        two_inertias(J1, J2, d1=0.1), {"kind": "fill", "max": 80, "delay": 0.02, "time_constant": 0.1}, w1=s0, w2=5
    )
    assert filled.slip["locked"]
    balance_closes(filled)


def test_damping_is_dissipated_and_balanced() -> None:
    simulation = engage(two_inertias(0.5, 1.5, d1=0.3, d2=0.8), {"kind": "constant", "value": 30}, w1=90, w2=10, T=5)
    balance = simulation.slip["energy_balance"]
    assert balance["damping_j"] > 1
    balance_closes(simulation)


def test_in_step_at_the_start_it_locks_at_once() -> None:
    simulation = engage(two_inertias(0.5, 1.5), {"kind": "constant", "value": 30}, w1=10, w2=10)
    slip = simulation.slip
    assert (slip["slip_direction"], slip["locked"], slip["time_to_lock"]) == (0, True, 0.0)
    assert slip["dissipated_energy_j"] == 0.0 and [s["dof"] for s in simulation.segments] == [2, 1]


# -- upshifts and downshifts, power on and off -------------------------------------------------------------------


def two_speed() -> dict[str, Any]:
    """An engine, two clutches to two gear pairs (3:1 and 2:1) onto an output shaft, an axle to the vehicle."""
    return document(
        shaft("engine", 0.2, 0.01),
        shaft("s1", 0.01, 0.001),
        shaft("s2", 0.01, 0.001),
        shaft("out", 0.05, 0.002),
        shaft("vehicle", 20.0, 0.5),
        clutch("c1", "engine", "s1", True),
        clutch("c2", "engine", "s2", False),
        gear("g1", "s1", "out", 12, 36),
        gear("g2", "s2", "out", 20, 40),
        flex("axle", "out", "vehicle", 5000, 5),
        torque("T_engine", "engine"),
        speed_sensor("n_engine", "engine"),
        torsion_sensor("phi", "axle"),
        shift_table={
            "input": "engine",
            "output": "out",
            "modes": [{"name": "1", "engaged": ["c1"]}, {"name": "2", "engaged": ["c2"]}],
        },
    )


RATIO = {"1": 3.0, "2": 2.0}
SHIFTS = [
    pytest.param("1", "2", 100.0, id="upshift-power-on"),
    pytest.param("1", "2", -20.0, id="upshift-power-off"),
    pytest.param("2", "1", 100.0, id="downshift-power-on"),
    pytest.param("2", "1", -20.0, id="downshift-power-off"),
]


def shift_two_speed(source: str, target: str, engine_torque: float, **slip: Any) -> SlipShiftSimulation:
    return simulate_slip_shift(
        gearspace.load(two_speed()),
        {
            "from": source,
            "to": target,
            "start": 0.2,
            "clutch_torque": {"kind": "ramp", "initial": 20, "final": 300, "duration": 0.1},
            "output": "phi",
            **slip,
        },
        t_end=1.5,
        points=751,
        inputs={"T_engine": Signal("constant", value=engine_torque)},
        initial_state={"engine": 250.0},
    )


@pytest.mark.parametrize(("source", "target", "engine_torque"), SHIFTS)
def test_every_kind_of_shift_locks_against_its_slip_and_balances(
    source: str, target: str, engine_torque: float
) -> None:
    simulation = shift_two_speed(source, target, engine_torque)
    slip = simulation.slip
    t = simulation.t
    assert (slip["oncoming"], slip["offgoing"]) == ({"1": "c1", "2": "c2"}[target], {"1": "c1", "2": "c2"}[source])
    # the slip of the on-coming element at the start: the engine at the old gear's speed against the new one's
    w_engine = np.array(slip["engine_speed_rad_s"])
    start = int(np.flatnonzero(t == 0.2)[0])
    w_out = simulation.states["out"][start]
    assert slip["slip_speed_rad_s"][start] == pytest.approx(w_engine[start] + RATIO[target] * w_out, rel=1e-9)
    # an upshift slips positive (engine faster than the new gear wants), a downshift negative
    assert slip["slip_direction"] == (1 if RATIO[target] < RATIO[source] else -1)
    assert slip["locked"] and 0 < slip["time_to_lock"] < 0.5
    # while it slips, the torque on its shaft a opposes the slip, and it dissipates
    slipping = (t > 0.2) & (t < slip["lock_time"])
    assert np.all(np.array(slip["element_torque_nm"])[slipping] * np.array(slip["slip_speed_rad_s"])[slipping] < 0)
    assert slip["dissipated_energy_j"] > 0 and slip["lock_energy_jump_j"] == pytest.approx(0, abs=1e-9)
    # after the lock the new gear's ratio holds
    after = t > slip["lock_time"]
    assert w_engine[after] / simulation.states["out"][after] == pytest.approx(-RATIO[target], rel=1e-9)
    balance_closes(simulation)


@pytest.mark.parametrize(("source", "target", "engine_torque"), SHIFTS)
def test_the_engine_speed_moves_toward_the_new_gear_s_speed(source: str, target: str, engine_torque: float) -> None:
    simulation = shift_two_speed(source, target, engine_torque)
    slip, t = simulation.slip, simulation.t
    w_engine = np.array(slip["engine_speed_rad_s"])
    start = int(np.flatnonzero(t == 0.2)[-1])
    lock = int(np.flatnonzero(t == slip["lock_time"])[0])
    # at the start the engine is at the old gear's speed, at the lock at the new one's
    assert w_engine[start] == pytest.approx(-RATIO[source] * simulation.states["out"][start], rel=1e-9)
    assert w_engine[lock] == pytest.approx(-RATIO[target] * simulation.states["out"][lock], rel=1e-6)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    J_engine=st.floats(0.05, 1.0),
    J_vehicle=st.floats(1.0, 50.0),
    stiffness=st.floats(500.0, 20000.0),
    damping=st.floats(0.0, 20.0),
    engine_torque=st.floats(-50.0, 200.0),
    final=st.floats(50.0, 600.0),
    duration=st.floats(0.01, 0.4),
    up=st.booleans(),
)
def test_the_energy_balance_of_random_shifts_closes(
    J_engine: float,
    J_vehicle: float,
    stiffness: float,
    damping: float,
    engine_torque: float,
    final: float,
    duration: float,
    up: bool,
) -> None:
    doc = two_speed()
    for c in doc["components"]:
        if c["id"] == "engine":
            c["inertia"] = J_engine
        elif c["id"] == "vehicle":
            c["inertia"] = J_vehicle
        elif c["id"] == "axle":
            c["stiffness"], c["damping"] = stiffness, damping
    simulation = simulate_slip_shift(
        gearspace.load(doc),
        {
            "from": "1" if up else "2",
            "to": "2" if up else "1",
            "start": 0.1,
            "clutch_torque": {"kind": "ramp", "initial": 0, "final": final, "duration": duration},
        },
        t_end=1.0,
        points=201,
        inputs={"T_engine": Signal("constant", value=engine_torque)},
        initial_state={"engine": 200.0},
    )
    balance_closes(simulation, 1e-8)
    slip = simulation.slip
    assert slip["dissipated_energy_j"] >= 0
    if slip["locked"]:
        assert slip["lock_energy_jump_j"] == pytest.approx(0, abs=1e-8 * max(1.0, slip["energy_balance"]["final_j"]))
    else:
        assert [w.code.value for w in simulation.warnings] == ["clutch_not_locked"]


def test_the_output_torque_of_a_flexible_shaft_is_its_spring_and_damper() -> None:
    simulation = shift_two_speed("1", "2", 100.0)
    k, d = 5000.0, 5.0
    phi = simulation.states["axle"]
    relative = simulation.states["out"] - simulation.states["vehicle"]
    assert simulation.slip["output_torque_nm"] == pytest.approx(k * phi + d * relative, rel=1e-12, abs=1e-9)


def test_a_uniform_start_does_not_vibrate_before_the_shift() -> None:
    simulation = shift_two_speed("1", "2", 100.0)
    t, phi = simulation.t, simulation.states["axle"]
    before = t <= 0.2
    # the axle carries the vehicle's share of the uniform acceleration: constant up to the slow drift of the dampers
    assert np.ptp(phi[before]) < 1e-3 * np.max(np.abs(phi[before]))
    lm = analysis.linear_model(gearspace.build_model(two_speed(), symbolic=False))
    q = uniform_motion(lm, {"engine": 250.0}, np.array([100.0 if u == "T_engine" else 0.0 for u in lm.inputs]))
    x = lm.J_x @ q
    assert x[lm.states.index("out")] == pytest.approx(-250 / 3) and x[lm.states.index("vehicle")] == pytest.approx(
        -250 / 3
    )
    shaken = shift_two_speed("1", "2", 100.0, uniform_start=False)
    assert np.ptp(shaken.states["axle"][before]) > 10 * np.ptp(phi[before])


def test_reactions_of_the_engaged_elements() -> None:
    # Locked to each other, a and b share T: the clutch passes J2 T / (J1 + J2) to b, so on a it pushes back with
    # -J2 T / (J1 + J2); before the shift the off-going element carries the same.
    J1, J2, T = 0.5, 1.5, 20.0
    topology = gearspace.load(
        document(
            shaft("a", J1),
            shaft("b", J2),
            clutch("c", "a", "b", True),
            clutch("e", "a", "b", False),
            torque("T", "a"),
        )
    )
    simulation = simulate_slip_shift(
        topology,
        {
            "from": ["c"],
            "to": ["e"],
            "start": 0.5,
            "clutch_torque": {"kind": "constant", "value": 100},
            "output": "b",
            "engine": "a",
        },
        t_end=1.0,
        points=11,
        inputs={"T": Signal("constant", value=T)},
        initial_state={"a": 10.0},
    )
    slip = simulation.slip
    before = simulation.t < 0.5
    assert np.array(slip["offgoing_torque_nm"])[before] == pytest.approx(-J2 * T / (J1 + J2))
    assert slip["slip_direction"] == 0  # released in step: the on-coming element locks at once
    after = simulation.t > 0.5
    assert np.array(slip["element_torque_nm"])[after] == pytest.approx(-J2 * T / (J1 + J2))
    assert np.array(slip["offgoing_torque_nm"])[after] == pytest.approx(0.0)
    # the torque the clutch passes to b, its output torque
    assert np.array(slip["output_torque_nm"])[after] == pytest.approx(J2 * T / (J1 + J2))


def test_a_clutch_too_weak_to_hold_is_warned() -> None:
    # 10 N m cannot bring a driven inertia into step when the drive alone accelerates it faster
    simulation = engage(two_inertias(0.5, 1.5), {"kind": "constant", "value": 10}, w1=50, w2=0, T=30, t_end=2.0)
    slip = simulation.slip
    assert not slip["locked"] and slip["lock_time"] is None and slip["time_to_lock"] is None
    assert simulation.t[-1] == 2.0 and [s["dof"] for s in simulation.segments] == [2, 2]
    (warning,) = simulation.warnings
    assert warning.code.value == "clutch_not_locked" and "'c'" in warning.message
    balance_closes(simulation)
    # locked with a capacity below what it must then carry: it would slip again
    weak = engage(
        two_inertias(0.5, 1.5), {"kind": "table", "points": [[0, 120], [1.0, 120], [1.1, 1]]}, w1=50, w2=0, T=30
    )
    assert weak.slip["locked"]
    assert [w.code.value for w in weak.warnings] == ["clutch_slips_after_lock"]


# -- the presets -------------------------------------------------------------------------------------------------


def test_the_rigid_eight_speed_shifts_from_first_to_second() -> None:
    doc = gearspace.load(load_json(EXAMPLES / "eight_speed_automatic.json"))
    simulation = simulate_slip_shift(
        doc,
        {
            "from": "1",
            "to": "2",
            "start": 0.2,
            "clutch_torque": {"kind": "ramp", "initial": 0, "final": 150, "duration": 0.2},
        },
        t_end=1.0,
        points=501,
        inputs={"T_engine": Signal("constant", value=100)},
        initial_state={"input": 200},
    )
    slip = simulation.slip
    assert (slip["oncoming"], slip["offgoing"], slip["engine"], slip["output"]) == (
        "clutch_E",
        "clutch_C",
        "input",
        "output",
    )
    assert slip["locked"]
    t = simulation.t
    speeds = simulation.states
    before, after = t < 0.2, t > slip["lock_time"]
    assert speeds["input"][before] / speeds["output"][before] == pytest.approx(108 / 23)
    assert speeds["input"][after] / speeds["output"][after] == pytest.approx(72 / 23)
    balance_closes(simulation)


EIGHT_SPEED_DRIVETRAIN = EXAMPLES / "eight_speed_drivetrain.json"


@pytest.mark.skipif(not EIGHT_SPEED_DRIVETRAIN.exists(), reason="the 8-speed drivetrain preset is not there")
def test_the_eight_speed_drivetrain_shifts_from_first_to_second_with_a_torque_ramp() -> None:
    answer = analyze_request(
        load_json(EIGHT_SPEED_DRIVETRAIN),
        {
            "modes": False,
            "shift": {
                "slip": {
                    "from": "1",
                    "to": "2",
                    "start": 0.5,
                    "clutch_torque": {"kind": "ramp", "initial": 0, "final": 400, "duration": 0.3},
                    "output": "prop_shaft",
                    "engine": "engine",
                },
                "inputs": {"T_engine": {"kind": "constant", "value": 150}},
                "initial_state": {"engine": 200},
                "t_end": 2.0,
                "points": 2001,
            },
        },
    )
    shift = answer["shift"]
    slip = shift["slip"]
    t = np.array(shift["t"])
    assert slip["locked"] and slip["oncoming"] == "clutch_E" and slip["offgoing"] == "clutch_C"
    torque = np.array(slip["output_torque_nm"])
    slipping = (t > 0.5) & (t < slip["lock_time"])
    # the torque hole: while it slips, the prop shaft passes less than before the shift
    assert np.min(torque[slipping]) < 0.5 * slip["output_torque"]["before_nm"]
    assert slip["output_torque"]["min_nm"] <= np.min(torque[slipping])
    # the engine falls to the speed of 2nd: at the lock 72/23 times the output's, 2/3 of 1st's at the same speed
    engine = np.array(slip["engine_speed_rad_s"])
    output = np.array(shift["states"]["output"])
    lock = int(np.flatnonzero(t == slip["lock_time"])[0])
    assert engine[lock] == pytest.approx(72 / 23 * output[lock], rel=1e-3)
    assert engine[lock] < np.max(engine[slipping])
    assert slip["dissipated_energy_j"] > 0
    assert slip["energy_balance"]["relative_residual"] < 1e-9
    assert slip["energy_balance"]["clutch_j"] == pytest.approx(slip["dissipated_energy_j"])
    assert [e["applied"] for e in shift["events"]] == [[], ["clutch_E"]]
    assert [e["released"] for e in shift["events"]] == [["clutch_C"], []]


@pytest.mark.skipif(not EIGHT_SPEED_DRIVETRAIN.exists(), reason="the 8-speed drivetrain preset is not there")
def test_the_lock_instant_does_not_depend_on_the_grid() -> None:
    # constant inputs and a ramp whose kinks are samples: the simulation is exact at any grid, and so is the lock
    drivetrain = gearspace.load(load_json(EIGHT_SPEED_DRIVETRAIN))
    found = []
    for points in (201, 500, 4001):
        simulation = simulate_slip_shift(
            drivetrain,
            {
                "from": "1",
                "to": "2",
                "start": 0.5,
                "clutch_torque": {"kind": "ramp", "initial": 50, "final": 300, "duration": 0.2},
                "output": "prop_shaft",
                "engine": "engine",
            },
            t_end=2.0,
            points=points,
            inputs={"T_engine": Signal("constant", value=150)},
            initial_state={"engine": 200},
        )
        found.append((simulation.slip["time_to_lock"], simulation.slip["dissipated_energy_j"]))
        balance_closes(simulation)
    (lock, energy), *others = found
    for other_lock, other_energy in others:
        assert other_lock == pytest.approx(lock, rel=1e-9) and other_energy == pytest.approx(energy, rel=1e-9)


# -- bad requests ------------------------------------------------------------------------------------------------


EIGHT = load_json(EXAMPLES / "eight_speed_automatic.json")
RAMP = {"kind": "ramp", "initial": 0, "final": 150, "duration": 0.2}


@pytest.mark.parametrize(
    ("slip", "message"),
    [
        ({"from": "1", "to": "9"}, "'to' gear '9' is not in the shift table"),
        ({"from": "1", "oncoming": "clutch_X"}, "on-coming element 'clutch_X' is not in the drawing"),
        ({"from": "1", "oncoming": "PS1"}, "'PS1' is a planetary gear, not a clutch"),
        ({"from": "1", "to": "2", "oncoming": "clutch_D"}, "'clutch_D' is not the one that engages"),
        ({"from": "1", "to": "2", "offgoing": "brake_A"}, "'brake_A' is not the one that releases"),
        ({"from": "1", "oncoming": "clutch_C"}, "'clutch_C' is already engaged in gear '1'"),
        ({"from": "1", "to": "4"}, "engages exactly one element; from gear '1' to gear '4' engages clutch_D, clutch_E"),
        ({"from": "1", "to": "2", "start": 0}, "'start' (s), more than 0"),
        ({"from": "1", "to": "2", "start": 2}, "must come before the end"),
        ({"from": "1", "to": "2", "clutch_torque": {"kind": "constant", "value": -5}}, "'clutch_E' is -5; it cannot"),
        (
            {"from": "1", "to": "2", "clutch_torque": {"kind": "table", "points": [[0, 0], [0.2, 10], [0.1, 20]]}},
            "table of 'clutch_E' must increase in time: point 2",
        ),
        ({"from": "1", "to": "2", "clutch_torque": {"kind": "ramp", "final": 5, "duration": 0}}, "more than 0 s"),
        ({"from": "1", "to": "2", "clutch_torque": {"kind": "pressure"}}, "kinds: constant, ramp, table, fill"),
        ({"from": "1", "to": "2", "output": "n_in"}, "'n_in' is a speed sensor"),
        ({"from": "1", "to": "2", "engine": "PS1"}, "'PS1' is a planetary gear"),
        ({"from": "1", "to": "2", "gear": "2"}, "no field 'gear'"),
    ],
)
def test_bad_slip_shifts_name_the_problem(slip: dict[str, Any], message: str) -> None:
    request = {"start": 0.2, "clutch_torque": RAMP, **slip}
    with pytest.raises(AnalysisError, match=message.replace("(", r"\(").replace(")", r"\)")):
        analyze_request(EIGHT, {"shift": {"slip": request, "t_end": 1.0, "points": 101}})


def test_the_shift_s_elements_are_not_inputs_and_a_shift_is_one_kind() -> None:
    slip = {"from": "1", "to": "2", "start": 0.2, "clutch_torque": RAMP}
    with pytest.raises(AnalysisError, match="'clutch_E', the shift's on-coming element"):
        analyze_request(EIGHT, {"shift": {"slip": slip, "inputs": {"clutch_E": {"kind": "constant", "value": 1}}}})
    with pytest.raises(AnalysisError, match="not both"):
        analyze_request(EIGHT, {"shift": {"slip": slip, "sequence": [{"time": 0, "mode": "1"}], "t_end": 1}})
    with pytest.raises(AnalysisError, match="give one"):
        analyze_request(EIGHT, {"shift": {"t_end": 1}})
