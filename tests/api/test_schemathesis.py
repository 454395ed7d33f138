"""Schemathesis against the app's own OpenAPI spec: no 5xx, every answer conforms to the spec.

Bounded: 30 generated examples per operation (plus schemathesis' example and coverage phases), no
deadline. Checks: all of schemathesis' defaults, less two that the contract makes inapplicable to one
operation each (see ``EXCLUDED``), plus our own checks of /validate and /model answers.

Two adaptations, both explained where they are made:

* the request-body schema is rewritten into an equivalent form that schemathesis can generate from
  (``generatable``; a test below checks the equivalence);
* every operation runs on an app of its own (``fresh_app``), because schemathesis ends the lifespan
  it started after each test and the service does not survive a second lifespan of the same app
  (reported; see test_endpoints.py::test_the_same_app_computes_after_a_second_lifespan).
"""

from __future__ import annotations

import copy
import json
from typing import Any

import jsonschema
import pytest
import schemathesis
from fastapi import FastAPI
from hypothesis import HealthCheck, settings
from schemathesis.checks import CheckFunction
from schemathesis.python import asgi
from schemathesis.specs.openapi.checks import negative_data_rejection, positive_data_acceptance

from gearspace.api import create_app
from tests.api.support import JSON, TestClient, example, resolve_parent
from tests.api.support import settings as service_settings
from tests.helpers import EXAMPLES, ROOT

pytestmark = pytest.mark.slow  # property-based runs against the whole API (minutes)

TOPOLOGY_SCHEMA = json.loads((ROOT / "shared-schema" / "topology.schema.json").read_text(encoding="utf-8"))
TOPOLOGY = jsonschema.Draft202012Validator(TOPOLOGY_SCHEMA)


def generatable(spec: dict[str, Any]) -> dict[str, Any]:
    """The spec with ``Topology_component`` as ``anyOf`` of the nine component schemas.

    The shared schema dispatches on ``type`` with ``allOf: [{if: {type: X}, then: X}, ...]`` (so that a
    validator reports errors inside the intended type). Schemathesis' generator (jsonschema_rs
    canonicalisation) does not support if/then: it refuses to generate bodies for /validate and /model
    ("result is not supported in canonical form"). As ``type`` is required and one of the nine names and
    each component schema is an object that requires ``type`` and pins it with ``const``, the
    allOf/if/then is equivalent to an ``anyOf`` of the nine ``then`` schemas; ``test_generatable_spec_is_equivalent`` checks that on a corpus. Both
    requests and responses (GET /presets/{id} answers a Topology) are checked against this same form.
    """
    out = copy.deepcopy(spec)
    schemas = out["components"]["schemas"]
    component = schemas["Topology_component"]
    branches = component["allOf"]
    assert all(set(b) == {"if", "then"} for b in branches), "the component schema changed: revisit generatable()"
    schemas["Topology_component"] = {"description": component["description"], "anyOf": [b["then"] for b in branches]}
    return out


SPEC_APP = create_app(service_settings(workers=1))  # only its spec is used: its lifespan never runs
SPEC = SPEC_APP.openapi()
schema = schemathesis.openapi.from_dict(generatable(SPEC))
schema.app = SPEC_APP  # ASGI transport; each call names the app that answers (fresh_app)

EXCLUDED: dict[str, list[CheckFunction]] = {
    # /validate exists to report what is wrong with a document: by the contract it answers 200 (with
    # valid: false and the diagnostics) for every JSON body, schema-violating ones included, so "negative
    # data must be rejected with a 4xx" does not apply. Replaced by check_validate_answer below, which
    # requires valid: false for every schema-violating body.
    "/api/v1/validate": [negative_data_rejection],
    # The JSON Schema checks a document's shape only; what it cannot express (ports naming existing
    # shafts, unique ids, state_priority naming shafts, a non-singular mass matrix) makes a schema-valid
    # document rightly get 422 invalid_topology, so "schema-valid data must be accepted" does not apply.
    # Replaced by check_model_answer: a 422 must be invalid_topology carrying the /validate diagnostics.
    "/api/v1/model": [positive_data_acceptance],
    # The same for the transmission analysis, and more: a schema-valid document without a shift table (or with an
    # input the query names but the drawing has not) has no modes to analyze. Replaced by check_modes_answer.
    "/api/v1/modes": [positive_data_acceptance],
    "/api/v1/shift-table": [positive_data_acceptance],
    # The same for the dynamic analysis: a schema-valid request may name an input the model does not have.
    "/api/v1/analysis": [positive_data_acceptance],
    # The same for the exports, and more: a schema-valid document with a symbol without a value has no numeric
    # model, which the two scripts compute (422 invalid_request naming the symbols). Checked by check_modes_answer.
    "/api/v1/export": [positive_data_acceptance],
}


@pytest.fixture
def fresh_app() -> FastAPI:
    """A new app for each operation: schemathesis starts its lifespan on first use and ends it after the test."""
    return create_app(service_settings(workers=1))


@schema.parametrize()
@settings(max_examples=30, deadline=None, suppress_health_check=list(HealthCheck), database=None)
def test_api_conforms_to_its_openapi_spec(case: schemathesis.Case[Any], fresh_app: FastAPI) -> None:
    response = case.call_and_validate(app=fresh_app, excluded_checks=EXCLUDED.get(case.operation.path, []))
    assert response.status_code < 500
    assert response.headers.get("x-request-id")
    if case.operation.path == "/api/v1/validate":
        check_validate_answer(case, response)
    elif case.operation.path == "/api/v1/model":
        check_model_answer(case, response, fresh_app)
    elif case.operation.path in ("/api/v1/shift-table", "/api/v1/modes", "/api/v1/analysis", "/api/v1/export"):
        check_modes_answer(case, response)


def sent_json(case: schemathesis.Case[Any]) -> tuple[bool, Any]:
    """Whether the case sent a JSON body, and that body."""
    body = case.body
    if isinstance(body, (dict, list, str, int, float, bool)) or body is None:
        try:
            json.dumps(body, allow_nan=False)
        except (ValueError, TypeError):
            return False, None
        return case.media_type in (None, "application/json"), body
    return False, None


def check_validate_answer(case: schemathesis.Case[Any], response: Any) -> None:
    is_json, body = sent_json(case)
    if not is_json or response.status_code != 200:
        return
    verdict = response.json()
    if not TOPOLOGY.is_valid(body):
        assert verdict["valid"] is False, ("a schema-violating document is reported valid", body)
    for diagnostic in verdict["errors"] + verdict["warnings"]:
        assert resolve_parent(body, diagnostic["path"]), diagnostic


def check_model_answer(case: schemathesis.Case[Any], response: Any, app: FastAPI) -> None:
    is_json, body = sent_json(case)
    if not is_json or response.status_code != 422:
        return
    answer = response.json()
    assert answer["code"] in {"invalid_topology", "too_many_components", "invalid_request", "computation_timeout"}
    if answer["code"] != "invalid_topology":
        return
    # The 422 carries what /validate says of the same document. Asked through schemathesis' own client
    # on the same app (its lifespan, hence its worker, is running).
    # (FastAPI's ASGI signature uses MutableMapping where schemathesis' uses dict)
    checked = asgi.get_client(app).post("/api/v1/validate", data=json.dumps(body), headers=JSON)  # type: ignore[arg-type]
    assert checked.status_code == 200, (checked.status_code, checked.text[:300], body)
    verdict = checked.json()
    assert answer["errors"] == verdict["errors"]
    if str((case.query or {}).get("numeric", "true")).lower() not in ("false", "0"):
        # with ?numeric=false the warnings differ (reported bug: no missing_values warning)
        assert answer["warnings"] == verdict["warnings"]


def check_modes_answer(case: schemathesis.Case[Any], response: Any) -> None:
    """A refused analysis says why: an invalid topology (with its diagnostics, each at a path of the document or of
    its shift table) or an invalid request, never anything vaguer."""
    is_json, _ = sent_json(case)
    if not is_json or response.status_code != 422:
        return
    answer = response.json()
    assert answer["code"] in {"invalid_topology", "too_many_components", "invalid_request", "computation_timeout"}
    if answer["code"] == "invalid_topology":
        assert answer["errors"], answer
        assert all(e["code"] and e["message"] for e in answer["errors"]), answer


def test_the_fuzzed_spec_is_the_served_spec(client: TestClient) -> None:
    assert client.get("/openapi.json").json() == SPEC


def test_generatable_spec_is_equivalent() -> None:
    """Original and rewritten component schema accept the same components, on every preset component
    and on mutations of each (a key dropped, another type, a stray field, a wrong value)."""

    def validator(spec: dict[str, Any]) -> jsonschema.Draft202012Validator:
        root = {"$ref": "#/components/schemas/Topology_component", "components": spec["components"]}
        return jsonschema.Draft202012Validator(root)

    original, rewritten = validator(SPEC), validator(generatable(SPEC))
    types = TOPOLOGY_SCHEMA["$defs"]["component_type"]["enum"]
    corpus: list[Any] = [None, [], "rigid_shaft", {}, {"type": None}, {"type": "warp_drive"}]
    for path in sorted(EXAMPLES.glob("*.json")):
        for component in example(path.stem)["components"]:
            corpus.append(component)
            corpus += [{k: v for k, v in component.items() if k != key} for key in component]
            corpus += [{**component, "type": t} for t in types]
            corpus += [{**component, "stray": 1}, {**component, "id": 5}, {**component, "label": "x" * 201}]
    accepted = 0
    for component in corpus:
        verdict = original.is_valid(component)
        assert rewritten.is_valid(component) is verdict, component
        accepted += verdict
    assert 0 < accepted < len(corpus)
