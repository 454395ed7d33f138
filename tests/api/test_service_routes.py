"""The service's own routes in process (TestClient, lifespan running): health, the HTML page and the editor's
files, compression, the schema and the OpenAPI spec, the presets, unknown paths and wrong methods, a second
lifespan, the settings' defaults and the version.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import gearspace
from gearspace.api import Settings, create_app
from tests.api.support import (
    MAX_BODY_BYTES,
    MAX_COMPONENTS,
    PRESETS,
    WORKERS,
    TestClient,
    assert_error,
    example,
    model,
    validate,
)
from tests.helpers import (
    ROOT,
    document,
    shaft,
    speed_sensor,
    torque,
)

# -- health, HTML page, schema, OpenAPI -------------------------------------------------------------


def test_health(client: TestClient) -> None:
    response = client.get("/api/health")
    assert response.status_code == 200
    body = response.json()
    assert body["status"] == "ok"
    assert body["workers"] == WORKERS
    assert 0 <= body["idle_workers"] <= WORKERS


def test_root_is_html(client: TestClient) -> None:
    response = client.get("/")
    assert response.status_code == 200
    assert response.headers["content-type"].startswith("text/html")
    assert "<title>" in response.text.lower()
    assert response.headers.get("x-request-id")


def test_root_serves_a_built_editor(tmp_path: Path) -> None:
    """With frontend/dist built, / is the editor and the API and JSON errors are unchanged.

    Nothing here computes, so the app runs without its lifespan (no worker pool needed).
    """
    (tmp_path / "index.html").write_text("<!doctype html><title>Gearspace editor</title>", encoding="utf-8")
    app = create_app(Settings(workers=1, editor_dir=tmp_path, cors_origins=[]))
    client = TestClient(app, raise_server_exceptions=False)
    response = client.get("/")
    assert response.status_code == 200
    assert "Gearspace editor" in response.text
    assert response.headers["content-type"].startswith("text/html")
    assert client.get("/api/v1/presets").status_code == 200
    assert_error(client.get("/no/such/page"), 404, "not_found")
    assert_error(client.get("/api/v1/nothing"), 404, "not_found")
    assert_error(client.post("/"), 405, "method_not_allowed")


def test_hashed_assets_are_cached_for_a_year_and_the_page_never(tmp_path: Path) -> None:
    (tmp_path / "index.html").write_text("<!doctype html><title>Gearspace editor</title>", encoding="utf-8")
    (tmp_path / "assets").mkdir()
    (tmp_path / "assets" / "index-DtrUTKCU.js").write_text("console.log(1)", encoding="utf-8")
    client = TestClient(create_app(Settings(workers=1, editor_dir=tmp_path, cors_origins=[])))
    asset = client.get("/assets/index-DtrUTKCU.js")
    assert asset.status_code == 200
    assert asset.headers["cache-control"] == "public, max-age=31536000, immutable"
    assert client.get("/").headers["cache-control"] == "no-cache"
    assert client.get("/assets/missing.js").status_code == 404


def test_answers_are_compressed_for_clients_that_accept_it(client: TestClient) -> None:
    doc = example("paper_fig3")
    plain = client.post("/api/v1/model", json=doc, headers={"Accept-Encoding": "identity"})
    packed = client.post("/api/v1/model", json=doc, headers={"Accept-Encoding": "gzip"})
    assert plain.status_code == packed.status_code == 200
    assert "content-encoding" not in plain.headers
    assert packed.headers["content-encoding"] == "gzip"
    assert packed.json() == plain.json()  # httpx unpacks it
    assert int(packed.headers["content-length"]) < len(plain.content) / 4


def test_schema_is_the_shared_json_schema(client: TestClient) -> None:
    response = client.get("/api/v1/schema")
    assert response.status_code == 200
    assert response.headers["content-type"].startswith("application/json")
    on_disk = json.loads((ROOT / "shared-schema" / "topology.schema.json").read_text(encoding="utf-8"))
    assert response.json() == on_disk


def test_openapi_documents_every_endpoint(client: TestClient) -> None:
    spec = client.get("/openapi.json").json()
    assert spec["openapi"].startswith("3.1")
    assert {path: sorted(ops) for path, ops in spec["paths"].items()} == {
        "/api/v1/validate": ["post"],
        "/api/v1/model": ["post"],
        "/api/v1/shift-table": ["post"],
        "/api/v1/modes": ["post"],
        "/api/v1/analysis": ["post"],
        "/api/v1/export": ["post"],
        "/api/v1/presets": ["get"],
        "/api/v1/presets/{preset_id}": ["get"],
        "/api/v1/schema": ["get"],
        "/api/health": ["get"],
    }
    model_op = spec["paths"]["/api/v1/model"]["post"]
    assert {p["name"] for p in model_op["parameters"]} == {"symbolic", "numeric", "symbolic_form", "format"}
    assert {"200", "400", "413", "422"} <= set(model_op["responses"])
    assert "Topology" in spec["components"]["schemas"]


# -- presets ------------------------------------------------------------------------------------------


def test_presets_list(client: TestClient) -> None:
    response = client.get("/api/v1/presets")
    assert response.status_code == 200
    presets = response.json()
    assert sorted(p["id"] for p in presets) == PRESETS
    for preset in presets:
        assert set(preset) == {"id", "name", "description"}
        doc = example(preset["id"])
        assert preset["name"] == doc["name"]
        assert preset["description"] == doc["description"]


@pytest.mark.parametrize("preset", PRESETS)
def test_preset_document_is_the_example_and_valid(client: TestClient, preset: str) -> None:
    response = client.get(f"/api/v1/presets/{preset}")
    assert response.status_code == 200
    assert response.json() == example(preset)
    answer = validate(client, response.json())
    # the one documented warning of the THS-II presets: Toyota's profile-shifted power-split pinions (23 teeth)
    # do not fit z_R = z_S + 2 z_P of standard gears (their descriptions say so)
    expected = [("planetary_teeth_mismatch", ["psd"])] if preset.startswith("ths_ii") else []
    assert [(w["code"], w["components"]) for w in answer.pop("warnings")] == expected
    assert answer == {"valid": True, "errors": []}


@pytest.mark.parametrize("preset_id", ["nope", "paper_fig3.json", "PAPER_FIG3", "x" * 5000, "%C3%A9t%C3%A9"])
def test_unknown_preset(client: TestClient, preset_id: str) -> None:
    body = assert_error(client.get(f"/api/v1/presets/{preset_id}"), 404, "preset_not_found")
    assert all(p in body["message"] for p in PRESETS), body["message"]
    assert len(body["message"]) < 400, "the message echoes at most a bounded part of the id"


# -- unknown paths, wrong methods ----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("method", "path"), [("GET", "/nope"), ("GET", "/api/v1/nope"), ("POST", "/api/v2/model"), ("GET", "/api")]
)
def test_unknown_path(client: TestClient, method: str, path: str) -> None:
    assert_error(client.request(method, path), 404, "not_found")


@pytest.mark.parametrize(
    ("method", "path", "allowed"),
    [
        ("GET", "/api/v1/validate", "POST"),
        ("PUT", "/api/v1/model", "POST"),
        ("DELETE", "/api/v1/model", "POST"),
        ("POST", "/api/v1/presets", "GET"),
        ("PATCH", "/api/v1/presets/paper_fig3", "GET"),
        ("POST", "/api/v1/schema", "GET"),
        ("POST", "/api/health", "GET"),
        ("OPTIONS", "/api/v1/validate", "POST"),
    ],
)
def test_wrong_method(client: TestClient, method: str, path: str, allowed: str) -> None:
    response = client.request(method, path)
    assert_error(response, 405, "method_not_allowed")
    assert allowed in response.headers.get("allow", ""), response.headers


# -- lifespan ------------------------------------------------------------------------------------------------


@pytest.mark.slow  # a second lifespan: a second worker pool
def test_the_same_app_computes_after_a_second_lifespan() -> None:
    app = create_app(Settings(workers=1, cors_origins=[]))
    with TestClient(app, raise_server_exceptions=False) as c:
        model(c, document(shaft("first"), torque("T", "first")))
    with TestClient(app, raise_server_exceptions=False) as c:
        health = c.get("/api/health").json()
        answer = c.post("/api/v1/model", json=document(shaft("second"), speed_sensor("n", "second")))
        assert answer.status_code == 200, answer.text
        assert health["idle_workers"] <= health["workers"], health


def test_settings_defaults_are_the_documented_limits() -> None:
    fields = Settings.model_fields
    assert fields["max_body_bytes"].default == MAX_BODY_BYTES
    assert fields["max_components"].default == MAX_COMPONENTS
    assert fields["cors_origins"].default_factory() == []  # type: ignore[misc,call-arg]


def test_one_version_number(client: TestClient) -> None:
    """The package metadata, gearspace.__version__ and the OpenAPI spec give the same version."""
    import importlib.metadata

    assert client.get("/openapi.json").json()["info"]["version"] == gearspace.__version__
    assert importlib.metadata.version("gearspace") == gearspace.__version__


def test_the_committed_openapi_spec_is_the_services(client: TestClient) -> None:
    """shared-schema/openapi.json (the editor's API types are generated from it) is current."""
    committed = json.loads((ROOT / "shared-schema" / "openapi.json").read_text(encoding="utf-8"))
    assert client.get("/openapi.json").json() == committed, "stale: run `make openapi` and commit the result"
