"""`POST /api/v1/export?format=fmu` (issue 12): the FMU through the service, a zip whose modelDescription.xml FMPy
accepts, with its file name and media type; 503 worker_failed on a server without a C compiler (the FMU itself is
simulated by tests/test_export_fmu.py)."""

from __future__ import annotations

import json
import zipfile
from io import BytesIO
from pathlib import Path

import fmpy  # FMPy (requirements-dev.lock): not skipped when missing, the check must run
import fmpy.validation
import pytest

import gearspace
from gearspace.api import create_app
from tests.api.support import JSON, TestClient, assert_error, example, settings


@pytest.mark.parametrize("preset", ["paper_fig3", "eight_speed_automatic"])
def test_the_fmu_is_a_named_zip(client: TestClient, tmp_path: Path, preset: str) -> None:
    doc = example(preset)
    response = client.post("/api/v1/export", params={"format": "fmu"}, content=json.dumps(doc), headers=JSON)
    assert response.status_code == 200, response.text[:500]
    assert response.headers["content-type"] == "application/octet-stream"
    model = gearspace.build_model(doc)
    name = model.export("json").file_name.removesuffix(".json") + ".fmu"
    assert response.headers["content-disposition"] == f'attachment; filename="{name}"'
    path = tmp_path / name
    path.write_bytes(response.content)
    assert zipfile.ZipFile(BytesIO(response.content)).testzip() is None
    assert fmpy.validation.validate_fmu(str(path)) == []
    md = fmpy.read_model_description(str(path), validate=True)
    assert md.modelExchange.modelIdentifier == name.removesuffix(".fmu")
    assert [v.name for v in md.modelVariables if v.causality == "input"] == [u.id for u in model.inputs]
    assert [v.name for v in md.modelVariables if v.causality == "output"] == [y.id for y in model.outputs]


def test_the_fmu_needs_every_value(client: TestClient) -> None:
    doc = example("paper_fig3")
    del doc["components"][0]["inertia"]["value"]  # J_1
    response = client.post("/api/v1/export", params={"format": "fmu"}, content=json.dumps(doc), headers=JSON)
    body = assert_error(response, 422, "invalid_request")
    assert "1 parameter has no value: J_1" in body["message"], body["message"]


@pytest.mark.slow  # a server of its own, without a compiler
def test_a_server_without_a_c_compiler(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    """Not the request's fault: 503 worker_failed, saying that this server cannot build FMUs."""
    monkeypatch.delenv("CC", raising=False)
    monkeypatch.setenv("PATH", str(tmp_path))  # the workers start without a compiler on their PATH
    with TestClient(create_app(settings(workers=1)), raise_server_exceptions=False) as client:
        response = client.post(
            "/api/v1/export", params={"format": "fmu"}, content=json.dumps(example("paper_fig3")), headers=JSON
        )
        body = assert_error(response, 503, "worker_failed")
        assert "cannot build FMUs" in body["message"] and "Nothing is wrong with the request" in body["message"]
        matlab = client.post(
            "/api/v1/export", params={"format": "matlab"}, content=json.dumps(example("paper_fig3")), headers=JSON
        )
        assert matlab.status_code == 200  # the other formats need no compiler
