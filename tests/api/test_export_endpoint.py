"""`POST /api/v1/export` (issue 12): the model as a file, through the service (the files themselves are run in
python-control and Octave by tests/test_export.py)."""

from __future__ import annotations

import json
from typing import Any

import pytest
from fastapi import FastAPI

import gearspace
from gearspace.api.models import ModelResponse
from tests.api.support import JSON, TestClient, assert_error, example, serve, strict_json, unique_paper

MEDIA_TYPES = {
    "python-control": "text/x-python",
    "matlab": "text/x-matlab",
    "json": "application/json",
    "modelica": "text/x-modelica",
    "latex": "application/x-tex",
}
EXTENSIONS = {"python-control": ".py", "matlab": ".m", "json": ".json", "modelica": ".mo", "latex": ".tex"}


def post(client: TestClient, doc: Any, format: str) -> Any:
    return client.post("/api/v1/export", params={"format": format}, content=json.dumps(doc), headers=JSON)


@pytest.mark.parametrize("format", list(MEDIA_TYPES))
@pytest.mark.parametrize("preset", ["paper_fig3", "eight_speed_automatic"])
def test_each_format_is_a_named_file(client: TestClient, preset: str, format: str) -> None:
    doc = example(preset)
    response = post(client, doc, format)
    assert response.status_code == 200, response.text[:500]
    assert response.headers["content-type"].split(";")[0] == MEDIA_TYPES[format]
    out = gearspace.build_model(doc).export(format)
    assert response.headers["content-disposition"] == f'attachment; filename="{out.file_name}"'
    assert out.file_name.endswith(EXTENSIONS[format]) and out.file_name != "model" + EXTENSIONS[format]
    assert response.text == out.text  # the same file as Model.export, the command line
    if format == "json":
        ModelResponse.model_validate(strict_json(response.content))  # the documented shape: /model's answer


def test_the_file_names_the_request_s_document(client: TestClient, app: FastAPI) -> None:
    """The cache does not hand out another document's name: the name is part of what an export is made from."""
    doc = unique_paper()
    first = post(client, doc, "matlab")
    hits = app.state.cache.hits
    assert post(client, doc, "matlab").text == first.text and app.state.cache.hits == hits + 1
    doc["name"] = "Another name"
    renamed = post(client, doc, "matlab")
    assert renamed.headers["content-disposition"] == 'attachment; filename="another_name.m"'
    assert "% State-space model of Another name" in renamed.text
    del doc["name"]
    assert post(client, doc, "python-control").headers["content-disposition"] == 'attachment; filename="model.py"'


@pytest.mark.parametrize("query", [{"format": "simulink"}, {"format": ""}, {}])
def test_unknown_or_missing_format(client: TestClient, query: dict[str, str]) -> None:
    response = client.post("/api/v1/export", params=query, content=json.dumps(example("paper_fig3")), headers=JSON)
    body = assert_error(response, 422, "invalid_request")
    assert "format" in body["message"]
    if query:
        assert "python-control" in body["message"] and "matlab" in body["message"], body["message"]


def test_a_script_needs_every_value(client: TestClient) -> None:
    doc = example("paper_fig3")
    del doc["components"][0]["inertia"]["value"]  # J_1
    for format in ("python-control", "matlab", "modelica"):
        body = assert_error(post(client, doc, format), 422, "invalid_request")
        assert "1 parameter has no value: J_1" in body["message"], body["message"]
    latex = post(client, doc, "latex")  # a document of the symbolic model needs no values
    assert latex.status_code == 200 and r"$J_{1}$ & (no value)" in latex.text
    response = post(client, doc, "json")  # the symbolic model is still one
    assert response.status_code == 200 and strict_json(response.content)["matrices"]["A"]["numeric"] is None


def test_an_invalid_topology(client: TestClient) -> None:
    doc = example("paper_fig3")
    doc["components"][0]["inertia"] = -1
    body = assert_error(post(client, doc, "matlab"), 422, "invalid_topology")
    assert body["errors"][0]["code"] == "negative_parameter"
    assert_error(client.post("/api/v1/export?format=json", content=b"{", headers=JSON), 400, "invalid_json")


@pytest.mark.slow  # a service of its own with a small response limit
def test_a_file_past_the_response_limit() -> None:
    with serve(workers=1, max_response_bytes=2000) as small:
        body = assert_error(post(small, example("paper_fig3"), "matlab"), 422, "response_too_large")
        assert "GEARSPACE_MAX_RESPONSE_BYTES" in body["message"]
