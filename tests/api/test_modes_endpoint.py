"""`POST /api/v1/modes` (issue 10): the transmission analysis through the service."""

from __future__ import annotations

import copy
import json
from typing import Any

from fastapi import FastAPI

from gearspace.api.models import ModesResponse
from tests.api.support import JSON, TestClient, assert_error, strict_json
from tests.cases import EIGHT_SPEED_GEARS, SHIFT_ELEMENTS
from tests.helpers import EXAMPLES, load_json


def eight_speed() -> dict[str, Any]:
    """The ZF 8HP preset, whose shift table is the published one (tests/test_presets_shift_tables.py)."""
    doc: dict[str, Any] = load_json(EXAMPLES / "eight_speed_automatic.json")
    return doc


def post(client: TestClient, doc: Any, **params: str) -> dict[str, Any]:
    response = client.post("/api/v1/modes", params=params, content=json.dumps(doc), headers=JSON)
    assert response.status_code == 200, response.text[:1000]
    body: dict[str, Any] = strict_json(response.content)
    ModesResponse.model_validate(body)  # the documented shape
    return body


def test_the_table_of_the_eight_speed(client: TestClient) -> None:
    body = post(client, eight_speed())
    assert (body["input"], body["output"]) == ("input", "output")
    assert body["shift_elements"] == list(SHIFT_ELEMENTS.values())
    ratios = {m["name"]: m["ratio"]["value"] for m in body["modes"]}
    assert {name: round(value, 4) for name, value in ratios.items()} == {
        name: published for name, (_, published) in EIGHT_SPEED_GEARS.items()
    }
    first = body["modes"][0]
    assert first["ratio"]["exact"] == "108/23" and first["ratio"]["symbolic"] == "(z_R4 + z_S4)/z_S4"
    assert set(first["element_torques"]) == {"brake_A", "brake_B", "clutch_C"}
    assert set(first["slip_speeds"]) == {"clutch_D", "clutch_E"}
    assert "model" not in first
    assert [s["single_element"] for s in body["steps"]] == [True] * 7
    assert body["spread"]["exact"] == "162/23"


def test_enumeration_with_models(client: TestClient) -> None:
    body = post(client, eight_speed(), enumerate="true", models="true")
    assert len(body["modes"]) == 32
    statuses = [m["status"] for m in body["modes"]]
    assert (statuses.count("gear"), statuses.count("neutral"), statuses.count("locked")) == (9, 16, 7)
    gear = next(m for m in body["modes"] if m["name"] == "1")
    assert gear["model"]["dof"] == 1 and gear["model_errors"] == []
    labels = {s["id"]: s["label"] for s in gear["model"]["states"]}
    assert labels["input"] is not None  # the document's labels reach the modes' models


def test_query_overrides_and_cache(client: TestClient, app: FastAPI) -> None:
    doc = eight_speed()
    doc.pop("shift_table")
    body = post(client, doc, input="input", output="output", enumerate="true")
    assert body["modes"][0]["name"] == "none" and body["steps"]  # without a table: over the gears found
    hits = app.state.cache.hits
    post(client, doc, input="input", output="output", enumerate="true")
    assert app.state.cache.hits == hits + 1
    renamed = eight_speed()
    renamed["shift_table"]["modes"][0]["name"] = "first"
    assert post(client, renamed)["modes"][0]["name"] == "first"  # the table is part of the key


def test_bad_requests_get_clear_errors(client: TestClient) -> None:
    doc = eight_speed()
    doc.pop("shift_table")
    response = client.post("/api/v1/modes", content=json.dumps(doc), headers=JSON)
    assert_error(response, 422, "invalid_topology")
    assert "needs the input and the output" in response.json()["message"]
    bad = copy.deepcopy(eight_speed())
    bad["shift_table"]["modes"][1]["engaged"].append("PS1")
    response = client.post("/api/v1/modes", content=json.dumps(bad), headers=JSON)
    assert_error(response, 422, "invalid_topology")
    assert [e["code"] for e in response.json()["errors"]] == ["not_a_clutch"]
    assert response.json()["errors"][0]["path"] == "/shift_table/modes/1/engaged/3"
    response = client.post("/api/v1/modes?enumerate=maybe", content=json.dumps(eight_speed()), headers=JSON)
    assert_error(response, 422, "invalid_request")
    response = client.post("/api/v1/modes?input=n_in", content=json.dumps(eight_speed()), headers=JSON)
    assert_error(response, 422, "invalid_topology")
    assert [e["code"] for e in response.json()["errors"]] == ["not_a_rigid_shaft"]


def test_documented_in_the_openapi_spec(client: TestClient) -> None:
    operation = client.get("/openapi.json").json()["paths"]["/api/v1/modes"]["post"]
    assert {p["name"] for p in operation["parameters"]} == {"input", "output", "enumerate", "models", "format"}
    spec = client.get("/openapi.json").json()
    examples = operation["requestBody"]["content"]["application/json"]["examples"]
    # each preset is written once, in components/examples, and referred to
    assert examples["eight_speed_automatic"] == {"$ref": "#/components/examples/eight_speed_automatic"}
    assert "shift_table" in spec["components"]["examples"]["eight_speed_automatic"]["value"]
    assert operation["responses"]["200"]["content"]["application/json"]["schema"] == {
        "$ref": "#/components/schemas/ModesResponse"
    }
