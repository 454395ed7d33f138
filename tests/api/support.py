"""Helpers shared by the in-process API tests: documents, raw requests, checks of error bodies."""

from __future__ import annotations

import copy
import itertools
import json
import re
import time
import warnings
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import httpx

import gearspace
from gearspace.api import Settings, create_app
from tests.cases import planetary_ladder
from tests.helpers import EXAMPLES

with warnings.catch_warnings():
    # Starlette 1.x warns on import that its TestClient wants the `httpx2` package; unrelated to the service.
    warnings.filterwarnings("ignore", message=".*httpx2.*")
    from fastapi.testclient import TestClient

__all__ = ["TestClient"]

# The documented defaults (settings.py, README "Configuration"); the tests pass them explicitly so that
# GEARSPACE_* variables in the environment cannot change what the tests see.
WORKERS = 2  # of the session app (conftest.py)
MAX_BODY_BYTES = 1024 * 1024
MAX_COMPONENTS = 500
DEFAULTS: dict[str, Any] = {
    "max_body_bytes": MAX_BODY_BYTES,
    "max_components": MAX_COMPONENTS,
    "timeout_seconds": 30.0,
    "cache_size": 128,
    "cors_origins": [],
}
MATRICES = ("M_bar", "A_bar", "B_bar", "C_bar", "J_f", "J_x", "M_q", "A_q", "B_q", "A", "B", "C", "D")
JSON = {"content-type": "application/json"}
GENERATED_REQUEST_ID = re.compile(r"[0-9a-f]{32}")

_unique = itertools.count(1)


# The example documents (shared-schema/examples), by name.
PRESETS = sorted(p.stem for p in EXAMPLES.glob("*.json"))


def engine(doc: dict[str, Any], **options: bool) -> dict[str, Any]:
    """The model computed in this process, as the JSON the service sends."""
    out: dict[str, Any] = json.loads(json.dumps(gearspace.build_model(copy.deepcopy(doc), **options).to_dict()))
    return out


def model(client: TestClient, doc: Any, query: str = "") -> dict[str, Any]:
    response = client.post("/api/v1/model" + query, content=json.dumps(doc), headers=JSON)
    assert response.status_code == 200, response.text[:1000]
    assert response.headers.get("x-request-id")
    body: dict[str, Any] = strict_json(response.content)
    return body


def settings(**overrides: Any) -> Settings:
    return Settings(**{**DEFAULTS, **overrides})


@contextmanager
def serve(**overrides: Any) -> Iterator[TestClient]:
    """A client on a fresh app whose lifespan (and so its worker pool) runs for the ``with`` block."""
    app = create_app(settings(**overrides))
    with TestClient(app, raise_server_exceptions=False) as client:
        yield client


def wait_idle(client: TestClient, idle: int = 1, limit: float = 60.0) -> dict[str, Any]:
    """Poll /api/health until ``idle`` workers are free (a killed worker's replacement takes seconds)."""
    deadline = time.monotonic() + limit
    while True:
        health: dict[str, Any] = client.get("/api/health").json()
        if health["idle_workers"] >= idle or time.monotonic() > deadline:
            assert health["idle_workers"] >= idle, f"no idle worker within {limit:g} s: {health}"
            return health
        time.sleep(0.05)


def example(name: str) -> dict[str, Any]:
    loaded: dict[str, Any] = json.loads((EXAMPLES / f"{name}.json").read_text(encoding="utf-8"))
    return loaded


def unique_paper() -> dict[str, Any]:
    """The paper example with a value of J_1 no earlier request used, so that no cache answers it."""
    doc = example("paper_fig3")
    w1 = next(c for c in doc["components"] if c["id"] == "w1")
    w1["inertia"]["value"] = 0.2 + next(_unique) * 1e-6
    return doc


# The 8-speed automatic with every clutch slipping: several seconds of symbolic work for /model.
def slow_document() -> dict[str, Any]:
    """Minutes of symbolic work (a 7-DOF cluster), fast numerically."""
    return planetary_ladder(7)


def without_values(doc: dict[str, Any]) -> dict[str, Any]:
    """Every symbol loses its value: only a (slow) symbolic pass can check the document."""
    out = copy.deepcopy(doc)
    for component in out["components"]:
        for value in component.values():
            for item in value if isinstance(value, list) else [value]:
                if isinstance(item, dict) and "symbol" in item:
                    item.pop("value", None)
    return out


def strict_json(text: str | bytes) -> Any:
    """Parse as RFC 8259 JSON: NaN and Infinity are not JSON."""

    def reject(name: str) -> Any:
        raise ValueError(f"{name} in a response body")

    return json.loads(text, parse_constant=reject)


def post_analysis(client: TestClient, body: Any) -> dict[str, Any]:
    """The 200 answer of ``POST /api/v1/analysis`` to ``body``, checked strict JSON of the documented shape."""
    from gearspace.api.models import AnalysisResponse

    response = client.post("/api/v1/analysis", content=json.dumps(body), headers=JSON)
    assert response.status_code == 200, response.text[:1000]
    answer: dict[str, Any] = strict_json(response.content)
    AnalysisResponse.model_validate(answer)  # the documented shape
    return answer


def post_raw(client: TestClient, path: str, body: bytes, **headers: str) -> httpx.Response:
    response: httpx.Response = client.post(path, content=body, headers={**JSON, **headers})
    return response


def assert_error(response: httpx.Response, status: int, code: str) -> dict[str, Any]:
    """An error answer: the status, a JSON body with the stable code and a message, a request id."""
    assert response.status_code == status, (response.status_code, response.text[:500])
    assert response.headers["content-type"].startswith("application/json"), response.headers
    body = strict_json(response.content)
    assert isinstance(body, dict), body
    assert body.get("code") == code, body
    assert isinstance(body.get("message"), str) and body["message"], body
    assert response.headers.get("x-request-id"), response.headers
    return body


def validate(client: TestClient, doc: Any) -> dict[str, Any]:
    """POST /api/v1/validate: 200 and a well-formed answer."""
    response = client.post("/api/v1/validate", content=json.dumps(doc), headers=JSON)
    assert response.status_code == 200, response.text[:500]
    body: dict[str, Any] = strict_json(response.content)
    assert set(body) == {"valid", "errors", "warnings"}, body
    assert body["valid"] is (not body["errors"])
    for key, severity in (("errors", "error"), ("warnings", "warning")):
        for diagnostic in body[key]:
            assert_diagnostic(diagnostic, severity)
    return body


def assert_diagnostic(diagnostic: dict[str, Any], severity: str) -> None:
    assert set(diagnostic) == {"code", "severity", "message", "components", "path"}, diagnostic
    assert diagnostic["severity"] == severity, diagnostic
    assert re.fullmatch(r"[a-z_]+", diagnostic["code"]), diagnostic
    assert isinstance(diagnostic["message"], str) and diagnostic["message"], diagnostic
    assert all(isinstance(c, str) for c in diagnostic["components"]), diagnostic
    path = diagnostic["path"]
    assert path == "" or path.startswith("/"), diagnostic


def resolve_parent(doc: Any, pointer: str) -> bool:
    """Whether every token of a JSON pointer but the last names a member of ``doc`` (RFC 6901)."""
    if pointer == "":
        return True
    tokens = [t.replace("~1", "/").replace("~0", "~") for t in pointer[1:].split("/")]
    node = doc
    for token in tokens[:-1]:
        if isinstance(node, dict) and token in node:
            node = node[token]
        elif isinstance(node, list) and token.isdigit() and int(token) < len(node):
            node = node[int(token)]
        else:
            return False
    return isinstance(node, (dict, list))
