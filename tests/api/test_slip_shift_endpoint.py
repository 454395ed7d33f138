"""`POST /api/v1/analysis` with `shift.slip` (issue 18): a shift with its slip phase through the service."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pytest

from gearspace import Code
from tests.api.support import JSON, TestClient, assert_error, post_analysis
from tests.api.test_error_codes import DIAGNOSTICS, SLIP_SHIFTS
from tests.helpers import EXAMPLES, load_json


def eight_speed() -> dict[str, Any]:
    doc: dict[str, Any] = load_json(EXAMPLES / "eight_speed_automatic.json")
    return doc


def slip_body(topology: dict[str, Any], **slip: Any) -> dict[str, Any]:
    return {
        "topology": topology,
        "modes": False,
        "shift": {
            "slip": {
                "from": "1",
                "to": "2",
                "start": 0.2,
                "clutch_torque": {"kind": "ramp", "initial": 0, "final": 150, "duration": 0.2},
                **slip,
            },
            "inputs": {"T_engine": {"kind": "constant", "value": 100}},
            "initial_state": {"input": 200},
            "t_end": 1.0,
            "points": 501,
        },
    }


def test_a_slip_phase_shift_of_the_eight_speed(client: TestClient) -> None:
    answer = post_analysis(client, slip_body(eight_speed()))
    shift = answer["shift"]
    slip = shift["slip"]
    t = shift["t"]
    assert (slip["from"], slip["to"], slip["oncoming"], slip["offgoing"]) == ("1", "2", "clutch_E", "clutch_C")
    assert slip["from_engaged"] == ["brake_A", "brake_B", "clutch_C"]
    assert slip["to_engaged"] == ["brake_A", "brake_B", "clutch_E"]
    assert slip["locked"] and slip["time_to_lock"] == pytest.approx(slip["lock_time"] - 0.2)
    assert t.count(0.2) == 2 and t.count(slip["lock_time"]) == 2  # before and after each switch
    for series in (
        "clutch_torque_nm",
        "element_torque_nm",
        "offgoing_torque_nm",
        "slip_speed_rad_s",
        "output_torque_nm",
        "engine_speed_rad_s",
        "clutch_power_w",
        "clutch_energy_j",
    ):
        assert len(slip[series]) == len(t), series
    assert slip["input_torques_nm"]["T_engine"] == [100.0] * len(t)
    assert slip["clutch_energy_j"][-1] == pytest.approx(slip["dissipated_energy_j"]) and slip["dissipated_energy_j"] > 0
    assert slip["energy_balance"]["relative_residual"] < 1e-9
    assert [s["mode"] for s in shift["segments"]] == ["1", None, "2"]
    assert [(e["from"], e["to"]) for e in shift["events"]] == [("1", None), (None, "2")]
    assert shift["events"][1]["energy_lost_j"] == pytest.approx(0, abs=1e-6)
    # the shift table's input and output shafts by default
    assert (slip["engine"], slip["output"]) == ("input", "output")
    speeds = np.array(shift["states"]["input"]) / np.array(shift["states"]["output"])
    assert speeds[-1] == pytest.approx(72 / 23)


def test_the_instant_sequence_still_answers_without_a_slip(client: TestClient) -> None:
    body = {
        "topology": eight_speed(),
        "modes": False,
        "shift": {"sequence": [{"time": 0, "mode": "1"}, {"time": 0.5, "mode": "2"}], "t_end": 1, "points": 51},
    }
    shift = post_analysis(client, body)["shift"]
    assert shift["slip"] is None and len(shift["events"]) == 1


def test_the_gears_may_be_lists_and_the_to_gear_follows_from_the_elements(client: TestClient) -> None:
    body = slip_body(eight_speed(), to=None, oncoming="clutch_E")
    body["shift"]["slip"]["from"] = ["brake_A", "brake_B", "clutch_C"]
    body["shift"]["slip"]["offgoing"] = "clutch_C"
    slip = post_analysis(client, body)["shift"]["slip"]
    assert (slip["from"], slip["to"], slip["locked"]) == (None, "2", True)


def test_a_clutch_that_does_not_lock_is_a_warning_and_the_answer_runs_to_the_end(client: TestClient) -> None:
    answer = post_analysis(client, slip_body(eight_speed(), clutch_torque={"kind": "constant", "value": 20}))
    slip = answer["shift"]["slip"]
    assert not slip["locked"] and slip["lock_time"] is None and answer["shift"]["t"][-1] == 1.0
    (warning,) = [w for w in answer["warnings"] if w["code"] == "clutch_not_locked"]
    assert "'clutch_E' did not lock" in warning["message"] and warning["components"] == ["clutch_E"]


@pytest.mark.parametrize(
    ("slip", "message"),
    [
        ({"oncoming": "clutch_Z"}, "The on-coming element 'clutch_Z' is not in the drawing."),
        ({"offgoing": "T_engine"}, "The off-going element 'T_engine' is a torque input, not a clutch"),
        ({"to": ["brake_A", "brake_B", "clutch_Q"]}, "The 'to' gear's element 'clutch_Q' is not in the drawing."),
        ({"to": "11"}, "The slip-phase shift's 'to' gear '11' is not in the shift table"),
        ({"clutch_torque": {"kind": "ramp", "initial": -10, "final": 100, "duration": 0.1}}, "cannot be negative"),
        (
            {"clutch_torque": {"kind": "table", "points": [[0, 0], [0.1, 50], [0.1, 80]]}},
            "The clutch torque table of 'clutch_E' must increase in time",
        ),
        ({"output": "nowhere"}, "The output torque's shaft 'nowhere' is not in the drawing."),
    ],
)
def test_bad_slip_shifts_are_invalid_request_naming_the_element(
    client: TestClient, slip: dict[str, Any], message: str
) -> None:
    response = client.post("/api/v1/analysis", content=json.dumps(slip_body(eight_speed(), **slip)), headers=JSON)
    body = assert_error(response, 422, "invalid_request")
    assert message in body["message"], body["message"]


def test_numbers_that_overflow_are_refused_not_a_500(client: TestClient) -> None:
    body = slip_body(eight_speed(), clutch_torque={"kind": "constant", "value": 1e300})
    body["shift"]["inputs"] = {"T_engine": {"kind": "constant", "value": 1e300}}
    response = client.post("/api/v1/analysis", json=body)
    assert "The shift's energies overflow" in assert_error(response, 422, "invalid_request")["message"]


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"sequence": [{"time": 0, "mode": "1"}]}, "not both"),
        ({"slip": None}, "give one"),
    ],
)
def test_a_shift_is_a_sequence_or_a_slip(client: TestClient, change: dict[str, Any], message: str) -> None:
    body = slip_body(eight_speed())
    body["shift"].update(change)
    assert message in assert_error(client.post("/api/v1/analysis", json=body), 422, "invalid_request")["message"]


@pytest.mark.parametrize(
    ("slip", "where"),
    [
        ({"clutch_torque": {"kind": "pressure", "max": 1}}, "shift.slip.clutch_torque"),
        ({"gear": "2"}, "shift.slip.gear"),
        ({"start": "soon"}, "shift.slip.start"),
    ],
)
def test_malformed_slip_shifts_say_where(client: TestClient, slip: dict[str, Any], where: str) -> None:
    response = client.post("/api/v1/analysis", json=slip_body(eight_speed(), **slip))
    assert where in assert_error(response, 422, "invalid_request")["message"]


@pytest.mark.parametrize("code", sorted(SLIP_SHIFTS))
def test_the_slip_warnings_of_the_code_walk(client: TestClient, code: Code) -> None:
    body = {"topology": DIAGNOSTICS[code], "modes": False, "shift": SLIP_SHIFTS[code]}
    answer = post_analysis(client, body)
    assert code.value in [w["code"] for w in answer["warnings"]]
