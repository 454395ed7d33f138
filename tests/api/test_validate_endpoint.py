"""`POST /api/v1/validate` in process: every problem of a document with a pointer, 200 for any JSON; the body's
limits (invalid_json, payload_too_large) on /validate and /model.
"""

from __future__ import annotations

from typing import Any

import pytest

from tests.api.support import (
    MAX_BODY_BYTES,
    MAX_COMPONENTS,
    TestClient,
    assert_error,
    example,
    post_raw,
    resolve_parent,
    validate,
)
from tests.helpers import (
    document,
    gear,
    planetary,
    shaft,
    torque,
)

# -- /validate -----------------------------------------------------------------------------------------


def test_validate_a_valid_document(client: TestClient) -> None:
    assert validate(client, example("paper_fig3")) == {"valid": True, "errors": [], "warnings": []}


def test_validate_reports_every_problem_with_a_pointer(client: TestClient) -> None:
    doc = document(
        shaft("a"),
        shaft("b", inertia=-1),
        gear("g", "a", "nowhere", 10, 0),
        {"id": "x", "type": "warp_drive"},
        {"id": "a", "type": "rigid_shaft", "inertia": 1, "damping": 0},
        torque("T", "a"),
        state_priority=["missing"],
        extra_field=1,
    )
    body = validate(client, doc)
    assert body["valid"] is False
    found = {(d["code"], d["path"]) for d in body["errors"]}
    assert {
        ("negative_parameter", "/components/1/inertia"),
        ("unknown_shaft", "/components/2/ports/secondary"),
        ("invalid_teeth_count", "/components/2/teeth_secondary"),
        ("unknown_component_type", "/components/3/type"),
        ("duplicate_id", "/components/4/id"),
        ("unknown_state", "/state_priority/0"),
        ("unknown_field", "/extra_field"),
    } <= found, found
    for diagnostic in body["errors"]:
        assert resolve_parent(doc, diagnostic["path"]), diagnostic
    by_code = {d["code"]: d for d in body["errors"]}
    assert by_code["unknown_shaft"]["components"] == ["g"]
    assert by_code["negative_parameter"]["components"] == ["b"]


def test_validate_warnings_keep_a_document_valid(client: TestClient) -> None:
    # z_R != z_S + 2 z_P: a warning, the model exists
    doc = document(
        shaft("s"),
        shaft("r"),
        shaft("c"),
        planetary("p", sun="s", ring="r", carrier="c", z_sun=10, z_ring=50, z_planets=[10]),
        torque("T", "s"),
    )
    body = validate(client, doc)
    assert body["valid"] is True
    assert [w["code"] for w in body["warnings"]] == ["planetary_teeth_mismatch"]
    assert body["warnings"][0]["components"] == ["p"]


@pytest.mark.parametrize("body", [[], [1, 2], "text", 42, None, True, {}])
def test_validate_any_json_is_200(client: TestClient, body: Any) -> None:
    answer = validate(client, body)
    assert answer["valid"] is False
    assert answer["errors"][0]["code"] in {"invalid_document", "missing_field"}


def test_validate_too_many_components_is_200(client: TestClient) -> None:
    doc = document(*[shaft(f"s{i}") for i in range(MAX_COMPONENTS + 1)])
    body = validate(client, doc)
    assert body["valid"] is False
    assert len(body["errors"]) == 1
    assert str(MAX_COMPONENTS) in body["errors"][0]["message"]
    assert body["errors"][0]["path"] == "/components"


@pytest.mark.parametrize("path", ["/api/v1/validate", "/api/v1/model"])
def test_bad_json_is_400(client: TestClient, path: str) -> None:
    body = assert_error(post_raw(client, path, b'{"schema_version": 1,'), 400, "invalid_json")
    assert "JSON" in body["message"]


@pytest.mark.parametrize("path", ["/api/v1/validate", "/api/v1/model"])
def test_body_limit_is_1_mib(client: TestClient, path: str) -> None:
    def body_of(size: int) -> bytes:
        head, tail = b'{"schema_version": 1, "components": [', b"]}"
        return head + b" " * (size - len(head) - len(tail)) + tail

    at_limit = post_raw(client, path, body_of(MAX_BODY_BYTES))
    assert at_limit.status_code in (200, 422), at_limit.text[:300]  # read and answered: an empty drivetrain
    assert at_limit.json().get("code") != "payload_too_large"
    body = assert_error(post_raw(client, path, body_of(MAX_BODY_BYTES + 1)), 413, "payload_too_large")
    assert str(MAX_BODY_BYTES) in body["message"]
