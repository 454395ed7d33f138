"""The service's limits and cache in process: computation_timeout, service_busy (and /validate's 200 with
checks_incomplete for both), and the cache (labels of the request's own document, what the key holds).
"""

from __future__ import annotations

import copy
import time
from collections.abc import Iterator
from typing import Any

import pytest
from fastapi import FastAPI

from gearspace.api import Settings, create_app
from gearspace.api.workers import PoolBusy
from tests.api.support import (
    TestClient,
    assert_error,
    example,
    model,
    serve,
    slow_document,
    unique_paper,
    validate,
    wait_idle,
    without_values,
)
from tests.helpers import (
    document,
    shaft,
    torque,
)

# -- time limit ----------------------------------------------------------------------------------------------

TIMEOUT = 1.0


@pytest.fixture(scope="module")
def slow_client() -> Iterator[TestClient]:
    """One worker and a 1 s limit: the slow document (seconds of sympy) runs past it."""
    with serve(workers=1, timeout_seconds=TIMEOUT) as c:
        yield c


@pytest.mark.slow  # seconds of sympy past a 1 s limit
def test_model_computation_timeout(slow_client: TestClient) -> None:
    wait_idle(slow_client)
    start = time.perf_counter()
    response = slow_client.post("/api/v1/model", json=slow_document())
    elapsed = time.perf_counter() - start
    body = assert_error(response, 422, "computation_timeout")
    assert f"{TIMEOUT:g} s" in body["message"], body["message"]
    assert TIMEOUT - 0.1 <= elapsed < TIMEOUT + 4, elapsed  # stopped at the limit, not when sympy finished
    # the event loop answers at once; the killed worker is replaced and computes again
    health = slow_client.get("/api/health")
    assert health.status_code == 200 and health.json()["status"] == "ok"
    wait_idle(slow_client)
    small = document(shaft("a", inertia=3), torque("T", "a"))
    assert model(slow_client, small)["matrices"]["A"]["numeric"] == [[0.0]]
    # a timeout is not cached: asked again, it is computed (and stopped) again
    assert_error(slow_client.post("/api/v1/model", json=slow_document()), 422, "computation_timeout")
    wait_idle(slow_client)
    assert model(slow_client, slow_document(), "?symbolic=false")["dof"] > 0  # numeric only is fast


@pytest.mark.slow  # the slow document on a service of its own with a 1 s limit
def test_validate_past_the_time_limit_is_still_200(slow_client: TestClient) -> None:
    wait_idle(slow_client)
    spec = slow_client.get("/openapi.json").json()
    documented = set(spec["paths"]["/api/v1/validate"]["post"]["responses"])
    response = slow_client.post("/api/v1/validate", json=without_values(slow_document()))
    assert str(response.status_code) in documented, (response.status_code, response.text, documented)
    assert response.status_code == 200


def busy_app(monkeypatch: pytest.MonkeyPatch) -> TestClient:
    """An app whose worker pool reports every worker busy (no lifespan: nothing reaches a worker)."""
    app = create_app(Settings(workers=1, cors_origins=[]))

    async def busy(kind: str, payload: dict[str, Any]) -> Any:
        raise PoolBusy(2.0)

    monkeypatch.setattr(app.state.pool, "run", busy)
    return TestClient(app, raise_server_exceptions=False)


def test_service_busy(monkeypatch: pytest.MonkeyPatch) -> None:
    response = busy_app(monkeypatch).post("/api/v1/model", json=example("simple_planetary"))
    body = assert_error(response, 503, "service_busy")
    assert "2 s" in body["message"]
    assert response.headers.get("retry-after") == "5"


def test_validate_when_busy_is_200_with_checks_incomplete(monkeypatch: pytest.MonkeyPatch) -> None:
    response = busy_app(monkeypatch).post("/api/v1/validate", json=example("simple_planetary"))
    assert response.status_code == 200
    body = response.json()
    assert body["valid"] is True and body["errors"] == []
    assert [w["code"] for w in body["warnings"]] == ["checks_incomplete"]
    assert "2 s" in body["warnings"][0]["message"]


def test_service_busy_is_documented(client: TestClient) -> None:
    assert "503" in client.get("/openapi.json").json()["paths"]["/api/v1/model"]["post"]["responses"]


# -- cache ----------------------------------------------------------------------------------------------------


def relabeled(doc: dict[str, Any]) -> dict[str, Any]:
    """The same drivetrain with other labels (one removed), name, description and layout."""
    out = copy.deepcopy(doc)
    for component in out["components"]:
        component["label"] = f"Other label of {component['id']}"
    del next(c for c in out["components"] if c["id"] == "w2")["label"]
    out["name"] = "Another name"
    out["description"] = "Another description."
    out["layout"] = {"w1": {"x": -5, "y": 7.5}}
    return out


PAPER_LABELLED = [
    "w1",
    "w4",
    "w5",
    "w2",
    "w3",
    "fs",
    "T_engine",
    "T_wheel_L",
    "T_wheel_R",
    "n_engine",
    "n_wheel_L",
    "n_wheel_R",
]


def labels(answer: dict[str, Any]) -> dict[str, Any]:
    return {item["id"]: item["label"] for key in ("states", "inputs", "outputs") for item in answer[key]}


def test_cache_answers_with_the_labels_of_the_request(app: FastAPI, client: TestClient) -> None:
    cache = app.state.cache
    doc = unique_paper()
    first = model(client, doc)
    hits = cache.hits

    other = relabeled(doc)
    second = model(client, other)
    assert cache.hits == hits + 1, "layout, labels, name and description are not part of the cache key"
    assert labels(second) == {cid: (None if cid == "w2" else f"Other label of {cid}") for cid in PAPER_LABELLED}
    assert second["matrices"] == first["matrices"]
    assert {k: v for k, v in second.items() if k not in ("states", "inputs", "outputs")} == {
        k: v for k, v in first.items() if k not in ("states", "inputs", "outputs")
    }

    # the cached entry is not changed by answering with other labels
    third = model(client, doc)
    assert cache.hits == hits + 2
    assert third == first
    assert labels(third)["w1"] == "Engine and flywheel"


def test_cache_key_has_what_changes_the_model(app: FastAPI, client: TestClient) -> None:
    cache = app.state.cache
    doc = unique_paper()
    model(client, doc)
    hits, misses = cache.hits, cache.misses

    model(client, doc, "?numeric=false")  # other options: another entry
    changed = copy.deepcopy(doc)
    changed["state_priority"] = ["w2"]
    assert model(client, changed)["coordinates"][0] == "w2"
    value = copy.deepcopy(doc)
    next(c for c in value["components"] if c["id"] == "w4")["inertia"]["value"] = 41
    assert model(client, value)["matrices"]["M_q"]["numeric"] != model(client, doc)["matrices"]["M_q"]["numeric"]
    assert cache.misses == misses + 3
    assert cache.hits == hits + 1  # the last request for doc itself


def test_validate_is_cached_too(app: FastAPI, client: TestClient) -> None:
    cache = app.state.cache
    doc = unique_paper()
    first = validate(client, doc)
    hits = cache.hits
    assert validate(client, relabeled(doc)) == first
    assert cache.hits == hits + 1
