"""`POST /api/v1/analysis` (issue 11): the dynamic analysis through the service."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pytest
from fastapi import FastAPI

import gearspace
from tests.api.support import JSON, TestClient, assert_error, post_analysis
from tests.helpers import EXAMPLES, load_json


def paper() -> dict[str, Any]:
    doc: dict[str, Any] = load_json(EXAMPLES / "paper_fig3.json")
    return doc


def test_modes_bode_and_step_of_the_paper_example(client: TestClient) -> None:
    answer = post_analysis(
        client,
        {
            "topology": paper(),
            "frequency_response": {"points": 300},
            "time_response": {"kind": "step", "input": "T_engine", "t_end": 5, "points": 501, "states": True},
        },
    )
    A = np.asarray(gearspace.build_model(paper(), symbolic=False).A.numeric)
    frequencies = sorted(abs(z) / (2 * np.pi) for z in np.linalg.eigvals(A) if z.imag >= 0)
    assert sorted(m["frequency_hz"] for m in answer["modes"]) == pytest.approx(frequencies, rel=1e-9)
    assert [m["kind"] for m in answer["modes"]].count("oscillating") == 1
    fr = answer["frequency_response"]
    assert len(fr["pairs"]) == 9 and len(fr["frequencies_hz"]) <= 300
    assert all(len(p["magnitude_db"]) == len(fr["frequencies_hz"]) for p in fr["pairs"])
    step = answer["time_response"]
    assert len(step["t"]) == 501 and set(step["outputs"]) == {"n_engine", "n_wheel_L", "n_wheel_R"}
    assert set(step["states"]) == {s["id"] for s in answer["states"]}
    assert step["inputs"]["T_engine"] == [1.0] * 501
    assert answer["states"][0]["label"] is not None  # the document's labels


def test_a_shift_of_the_eight_speed_and_the_cache(client: TestClient, app: FastAPI) -> None:
    body = {
        "topology": load_json(EXAMPLES / "eight_speed_automatic.json"),
        "modes": False,
        "shift": {
            "sequence": [{"time": 0, "mode": "1"}, {"time": 0.5, "mode": "2"}],
            "inputs": {"T_engine": {"kind": "constant", "value": 100}},
            "initial_state": {"input": 100},
            "t_end": 1.0,
            "points": 400,
        },
    }
    answer = post_analysis(client, body)
    assert answer["modes"] is None
    (event,) = answer["shift"]["events"]
    assert event["time"] == 0.5 and event["energy_lost_j"] > 0
    hits = app.state.cache.hits
    post_analysis(client, body)
    assert app.state.cache.hits == hits + 1


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"time_response": {"kind": "stepp"}}, "time_response.kind"),
        ({"frequency_response": {"points": 1}}, "frequency_response.points"),
        ({"colour": "red"}, "colour"),
        ({"time_response": {"input": "nope"}}, "'nope' is not an input"),
        ({"shift": {"sequence": [{"time": 0, "mode": "1"}], "t_end": 1}}, "the shift table's modes: none"),
        (
            {"time_response": {"kind": "simulation", "inputs": {"T_engine": {"kind": "sine", "amplitude": "big"}}}},
            "amplitude",
        ),
    ],
)
def test_bad_requests_are_invalid_request(client: TestClient, change: dict[str, Any], message: str) -> None:
    response = client.post("/api/v1/analysis", content=json.dumps({"topology": paper(), **change}), headers=JSON)
    body = assert_error(response, 422, "invalid_request")
    assert message in body["message"]


def test_an_invalid_topology_and_a_body_without_one(client: TestClient) -> None:
    bad = {"schema_version": 1, "components": [{"id": "s", "type": "rigid_shaft", "inertia": -1, "damping": 0}]}
    response = client.post("/api/v1/analysis", content=json.dumps({"topology": bad}), headers=JSON)
    assert [e["code"] for e in assert_error(response, 422, "invalid_topology")["errors"]] == ["negative_parameter"]
    response = client.post("/api/v1/analysis", content=json.dumps({"modes": True}), headers=JSON)
    assert "topology" in assert_error(response, 422, "invalid_request")["message"]


def test_documented_with_examples(client: TestClient) -> None:
    spec = client.get("/openapi.json").json()
    operation = spec["paths"]["/api/v1/analysis"]["post"]
    content = operation["requestBody"]["content"]["application/json"]
    assert content["schema"] == {"$ref": "#/components/schemas/AnalysisRequest"}
    request = spec["components"]["schemas"]["AnalysisRequest"]
    assert request["properties"]["topology"]["$ref"] == "#/components/schemas/Topology"
    for example in content["examples"].values():  # the examples are answered
        post_analysis(client, example["value"])


def test_a_drivetrains_step_gets_the_samples_its_fastest_mode_needs(client: TestClient) -> None:
    """Without ``points``, a 5 s step of the 8-speed drivetrain is sampled finely enough for its 150 Hz modes."""
    doc = load_json(EXAMPLES / "eight_speed_drivetrain.json")
    answer = post_analysis(client, {"topology": doc, "modes": True, "time_response": {"kind": "step", "t_end": 5}})
    fastest = max(m["frequency_hz"] for m in answer["modes"] if m["kind"] == "oscillating")
    samples = len(answer["time_response"]["t"])
    assert fastest > 100
    assert samples - 1 >= 10 * fastest * 5  # ten per period of the fastest mode
    assert "coarse_time_grid" not in [w["code"] for w in answer["warnings"]]
    # points given are kept, and a grid too coarse is said
    answer = post_analysis(client, {"topology": doc, "time_response": {"kind": "step", "t_end": 5, "points": 1000}})
    assert len(answer["time_response"]["t"]) == 1000
    assert "coarse_time_grid" in [w["code"] for w in answer["warnings"]]
