"""CORS closed and open, and X-Request-ID (echoed, replaced when invalid, fresh for every response), in process."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from tests.api.support import (
    GENERATED_REQUEST_ID,
    MAX_BODY_BYTES,
    TestClient,
    assert_error,
    example,
    post_raw,
    serve,
)

# -- CORS --------------------------------------------------------------------------------------------------

ORIGIN = "http://x"


@pytest.fixture(scope="module")
def cors_client() -> Iterator[TestClient]:
    with serve(workers=1, cors_origins=[ORIGIN]) as c:
        yield c


def preflight(client: TestClient, origin: str) -> Any:
    return client.options(
        "/api/v1/validate",
        headers={
            "Origin": origin,
            "Access-Control-Request-Method": "POST",
            "Access-Control-Request-Headers": "content-type",
        },
    )


def test_cors_closed_by_default(client: TestClient) -> None:
    for response in (
        client.get("/api/health", headers={"Origin": ORIGIN}),
        client.post("/api/v1/validate", json=example("simple_planetary"), headers={"Origin": ORIGIN}),
        preflight(client, ORIGIN),
    ):
        assert "access-control-allow-origin" not in response.headers, response.headers
    assert_error(preflight(client, ORIGIN), 405, "method_not_allowed")


def test_cors_open_to_configured_origins(cors_client: TestClient) -> None:
    response = cors_client.get("/api/health", headers={"Origin": ORIGIN})
    assert response.headers.get("access-control-allow-origin") == ORIGIN
    response = cors_client.post("/api/v1/validate", json=example("simple_planetary"), headers={"Origin": ORIGIN})
    assert response.status_code == 200 and response.json()["valid"] is True
    assert response.headers.get("access-control-allow-origin") == ORIGIN
    response = preflight(cors_client, ORIGIN)
    assert response.status_code == 200
    assert response.headers.get("access-control-allow-origin") == ORIGIN
    assert "POST" in response.headers.get("access-control-allow-methods", "")
    assert response.headers.get("x-request-id")


def test_cors_closed_to_other_origins(cors_client: TestClient) -> None:
    for origin in ("http://evil.example", "http://x.evil.example", "null"):
        response = cors_client.get("/api/health", headers={"Origin": origin})
        assert response.status_code == 200
        assert "access-control-allow-origin" not in response.headers
        assert "access-control-allow-origin" not in preflight(cors_client, origin).headers


def test_cors_rejected_preflight_is_a_json_error(cors_client: TestClient) -> None:
    response = preflight(cors_client, "http://evil.example")
    assert response.status_code >= 400
    assert response.headers["content-type"].startswith("application/json"), response.headers
    assert {"code", "message"} <= set(response.json())


# -- X-Request-ID ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("request_id", ["abc-123", "A.b_c-9", "x" * 64, "0"])
def test_request_id_is_echoed(client: TestClient, request_id: str) -> None:
    for response in (
        client.get("/api/health", headers={"X-Request-ID": request_id}),
        client.get("/nope", headers={"X-Request-ID": request_id}),
        post_raw(client, "/api/v1/model", b"{", **{"X-Request-ID": request_id}),
    ):
        assert response.headers["x-request-id"] == request_id


@pytest.mark.parametrize("request_id", ["", "a b", "x" * 65, "<script>", "a/b", "id;drop", "\t"])
def test_invalid_request_id_is_replaced(client: TestClient, request_id: str) -> None:
    response = client.get("/api/health", headers={"X-Request-ID": request_id})
    assert response.status_code == 200
    assert GENERATED_REQUEST_ID.fullmatch(response.headers["x-request-id"]), response.headers


def test_every_response_has_a_fresh_request_id(client: TestClient) -> None:
    responses = [
        client.get("/api/health"),
        client.get("/"),
        client.get("/api/v1/presets"),
        client.get("/api/v1/presets/nope"),
        client.get("/nope"),
        client.delete("/api/v1/model"),
        post_raw(client, "/api/v1/validate", b"nope"),
        post_raw(client, "/api/v1/validate", b" " * (MAX_BODY_BYTES + 1)),
        client.post("/api/v1/model", json=[]),
        client.post("/api/v1/validate", json=example("paper_fig3")),
        client.post("/api/v1/model", json=example("paper_fig3")),
    ]
    assert sorted({r.status_code for r in responses}) == [200, 400, 404, 405, 413, 422]
    ids = [r.headers["x-request-id"] for r in responses]
    assert all(GENERATED_REQUEST_ID.fullmatch(i) for i in ids), ids
    assert len(set(ids)) == len(ids)
