"""`POST /api/v1/shift-table` (issue 17): the transmission analysis under its own name, the rows of the table as
``gears``; `POST /api/v1/modes` stays, deprecated, with the same analysis under ``modes`` (tests/api/
test_modes_endpoint.py keeps testing it as it was)."""

from __future__ import annotations

import json
from typing import Any

from fastapi import FastAPI

from gearspace.api.models import ModesResponse, ShiftTableResponse
from tests.api.support import JSON, TestClient, assert_error, strict_json
from tests.cases import EIGHT_SPEED_GEARS, SHIFT_ELEMENTS
from tests.helpers import EXAMPLES, load_json


def eight_speed() -> dict[str, Any]:
    """The ZF 8HP preset, whose shift table is the published one (tests/test_presets_shift_tables.py)."""
    doc: dict[str, Any] = load_json(EXAMPLES / "eight_speed_automatic.json")
    return doc


def post(client: TestClient, doc: Any, path: str = "/api/v1/shift-table", **params: str) -> dict[str, Any]:
    response = client.post(path, params=params, content=json.dumps(doc), headers=JSON)
    assert response.status_code == 200, response.text[:1000]
    body: dict[str, Any] = strict_json(response.content)
    return body


def test_the_gears_of_the_eight_speed(client: TestClient) -> None:
    body = post(client, eight_speed())
    ShiftTableResponse.model_validate(body)  # the documented shape
    assert list(body) == ["input", "output", "shift_elements", "shafts", "gears", "steps", "spread", "warnings"]
    assert (body["input"], body["output"]) == ("input", "output")
    assert body["shift_elements"] == list(SHIFT_ELEMENTS.values())
    ratios = {g["name"]: round(g["ratio"]["value"], 4) for g in body["gears"]}
    assert ratios == {name: published for name, (_, published) in EIGHT_SPEED_GEARS.items()}
    assert body["gears"][0]["ratio"]["exact"] == "108/23"
    assert body["spread"]["exact"] == "162/23"


def test_the_deprecated_route_answers_the_same_under_modes(client: TestClient) -> None:
    for params in ({}, {"enumerate": "true", "models": "true"}):
        gears = post(client, eight_speed(), **params)
        modes = post(client, eight_speed(), "/api/v1/modes", **params)
        ModesResponse.model_validate(modes)
        assert "gears" not in modes and "modes" not in gears
        assert list(modes) == [("modes" if key == "gears" else key) for key in gears]
        assert modes["modes"] == gears["gears"]
        assert {k: v for k, v in modes.items() if k != "modes"} == {k: v for k, v in gears.items() if k != "gears"}


def test_query_and_errors_as_for_modes(client: TestClient, app: FastAPI) -> None:
    doc = eight_speed()
    doc.pop("shift_table")
    body = post(client, doc, input="input", output="output", enumerate="true")
    assert body["gears"][0]["name"] == "none" and body["steps"]
    hits = app.state.cache.hits
    post(client, doc, input="input", output="output", enumerate="true")
    assert app.state.cache.hits == hits + 1
    response = client.post("/api/v1/shift-table", content=json.dumps(doc), headers=JSON)
    assert_error(response, 422, "invalid_topology")
    assert "needs the input and the output" in response.json()["message"]
    response = client.post("/api/v1/shift-table?enumerate=maybe", content=json.dumps(eight_speed()), headers=JSON)
    assert_error(response, 422, "invalid_request")


def test_a_bad_query_is_answered_before_the_body_is_read(client: TestClient) -> None:
    response = client.post("/api/v1/shift-table?enumerate=maybe", content=b"{not json", headers=JSON)
    assert_error(response, 422, "invalid_request")


def test_documented_and_the_old_route_deprecated(client: TestClient) -> None:
    spec = client.get("/openapi.json").json()
    paths = spec["paths"]
    new, old = paths["/api/v1/shift-table"]["post"], paths["/api/v1/modes"]["post"]
    assert {p["name"] for p in new["parameters"]} == {p["name"] for p in old["parameters"]}
    assert new["responses"]["200"]["content"]["application/json"]["schema"] == {
        "$ref": "#/components/schemas/ShiftTableResponse"
    }
    example = new["requestBody"]["content"]["application/json"]["examples"]["eight_speed_automatic"]
    assert example == {"$ref": "#/components/examples/eight_speed_automatic"}
    assert "shift_table" in spec["components"]["examples"]["eight_speed_automatic"]["value"]
    assert old.get("deprecated") is True and "deprecated" not in new
    assert "/api/v1/shift-table" in old["description"]
