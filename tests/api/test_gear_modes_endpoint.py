"""`POST /api/v1/analysis` with its `gears` part (issue 18): the modes per gear of the shift table through the
service, as gearspace.analysis.gear_modes answers them (docs/dynamics.md, "Modes per gear")."""

from __future__ import annotations

import itertools
import json
from typing import Any

import pytest

from gearspace import analysis
from tests.api.support import JSON, TestClient, assert_error, post_analysis
from tests.helpers import EXAMPLES, load_json


def eight_speed() -> dict[str, Any]:
    doc: dict[str, Any] = load_json(EXAMPLES / "eight_speed_drivetrain.json")
    return doc


def test_every_gear_of_the_eight_speed_drivetrain(client: TestClient) -> None:
    answer = post_analysis(client, {"topology": eight_speed(), "modes": False, "gears": {}})
    assert answer["modes"] is None and answer["frequency_response"] is None
    gears = answer["gears"]
    assert [g["gear"] for g in gears] == ["1", "2", "3", "4", "5", "6", "7", "8", "R"]
    assert gears == analysis.gear_modes(EXAMPLES / "eight_speed_drivetrain.json").to_dict()  # the library's answer
    shuffle = {g["gear"]: g["modes"][g["shuffle"]]["frequency_hz"] for g in gears}
    ratio = {g["gear"]: g["ratio"] for g in gears}
    forward = sorted((g for g in shuffle if ratio[g] > 0), key=lambda g: ratio[g])
    assert all(shuffle[a] > shuffle[b] for a, b in itertools.pairwise(forward))  # falls as the ratio rises
    first = gears[0]
    assert first["ratio_exact"] == "108/23" and first["damper"] == "damper"
    assert first["modes"][first["damper_mode"]]["spring"] == "damper"
    assert 15 < first["modes"][first["damper_mode"]]["frequency_hz"] < 25


def test_chosen_gears_and_damper(client: TestClient) -> None:
    answer = post_analysis(
        client, {"topology": eight_speed(), "modes": False, "gears": {"gears": ["2"], "damper": "prop_shaft"}}
    )
    (second,) = answer["gears"]
    assert second["gear"] == "2" and second["damper"] == "prop_shaft"
    assert second["modes"][second["damper_mode"]]["spring"] == "prop_shaft"


def test_without_the_part_no_gears(client: TestClient) -> None:
    assert post_analysis(client, {"topology": eight_speed(), "modes": False})["gears"] is None


@pytest.mark.parametrize(
    ("preset", "part", "message"),
    [
        ("paper_fig3", {}, "shift table"),
        ("eight_speed_drivetrain", {"gears": ["9"]}, "no gear '9'"),
        ("eight_speed_drivetrain", {"damper": "engine"}, "'engine' is not a flexible shaft"),
        ("eight_speed_drivetrain", {"gears": "1"}, "gears.gears"),
        ("eight_speed_drivetrain", {"colour": "red"}, "gears.colour"),
    ],
)
def test_requests_it_cannot_answer(client: TestClient, preset: str, part: dict[str, Any], message: str) -> None:
    body = {"topology": load_json(EXAMPLES / f"{preset}.json"), "modes": False, "gears": part}
    response = client.post("/api/v1/analysis", content=json.dumps(body), headers=JSON)
    assert message in assert_error(response, 422, "invalid_request")["message"]
