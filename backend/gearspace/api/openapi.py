"""What the service adds to FastAPI's OpenAPI spec.

The error answers of each route with what each code means (:func:`error_responses`), the request bodies the routes
read by hand (a topology document: the shared JSON Schema itself, its ``$defs`` as ``Topology_*`` components; the
analysis request: its pydantic schema), the example documents as examples of those bodies, and the service's own
422 shape instead of FastAPI's. ``make openapi`` writes the spec to ``shared-schema/openapi.json``.
"""

from __future__ import annotations

import json
from typing import Any

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi
from pydantic import BaseModel

from .errors import ErrorCode
from .models import AnalysisRequest, ErrorResponse
from .presets import Presets

# What each code means, in the OpenAPI spec (the README's table says the same, with what to do).
MEANING: dict[ErrorCode, str] = {
    ErrorCode.INVALID_JSON: "the body is not JSON (UTF-8, no NaN, not nested too deeply)",
    ErrorCode.CORS_REJECTED: "a refused CORS preflight (OPTIONS with Origin)",
    ErrorCode.PAYLOAD_TOO_LARGE: "the body is larger than GEARSPACE_MAX_BODY_BYTES",
    ErrorCode.INVALID_TOPOLOGY: "the document has errors (`errors` and `warnings`, as /api/v1/validate lists them)",
    ErrorCode.TOO_MANY_COMPONENTS: "more components than GEARSPACE_MAX_COMPONENTS (`errors`: one diagnostic "
    "too_many_components)",
    ErrorCode.COMPUTATION_TIMEOUT: "the computation ran past GEARSPACE_TIMEOUT_SECONDS and was stopped",
    ErrorCode.COMPUTATION_TOO_LARGE: "the computation needed more memory than GEARSPACE_WORKER_MEMORY_MB and was "
    "stopped",
    ErrorCode.RESPONSE_TOO_LARGE: "the answer would be larger than GEARSPACE_MAX_RESPONSE_BYTES (the message says "
    "what to ask for instead)",
    ErrorCode.INVALID_REQUEST: "a bad query parameter",
    ErrorCode.NOT_FOUND: "no such path",
    ErrorCode.PRESET_NOT_FOUND: "no such preset",
    ErrorCode.METHOD_NOT_ALLOWED: "a wrong method (`Allow` names the right ones)",
    ErrorCode.CLIENT_DISCONNECTED: "the client left before its answer and its computation was stopped (never "
    "received; the access log shows it)",
    ErrorCode.SERVICE_BUSY: "every worker stayed busy past twice the time limit (`Retry-After`)",
    ErrorCode.WORKER_FAILED: "the worker computing the job died, and so did the one that took it again (or, for "
    "an FMU, the server has no C compiler, or it ran past its time)",
    ErrorCode.INTERNAL_ERROR: "a bug: the engine or the server failed unexpectedly",
}

# The codes each kind of route may answer.
EVERYWHERE = (ErrorCode.NOT_FOUND, ErrorCode.METHOD_NOT_ALLOWED, ErrorCode.CORS_REJECTED, ErrorCode.INTERNAL_ERROR)
READING = (ErrorCode.INVALID_JSON, ErrorCode.PAYLOAD_TOO_LARGE, ErrorCode.CLIENT_DISCONNECTED, *EVERYWHERE)
COMPUTING = (  # the routes that compute from a topology
    *READING,
    ErrorCode.INVALID_TOPOLOGY,
    ErrorCode.TOO_MANY_COMPONENTS,
    ErrorCode.COMPUTATION_TIMEOUT,
    ErrorCode.COMPUTATION_TOO_LARGE,
    ErrorCode.RESPONSE_TOO_LARGE,
    ErrorCode.INVALID_REQUEST,
    ErrorCode.SERVICE_BUSY,
    ErrorCode.WORKER_FAILED,
)

TOPOLOGY = {"$ref": "#/components/schemas/Topology"}
ANALYSIS_REQUEST = {"$ref": "#/components/schemas/AnalysisRequest"}

# The request body of the routes that read a topology document (``openapi_extra``); the examples are the presets.
TOPOLOGY_BODY: dict[str, Any] = {
    "requestBody": {
        "required": True,
        "description": "A topology document (see GET /api/v1/schema).",
        "content": {"application/json": {"schema": TOPOLOGY}},
    }
}

# The request body of POST /api/v1/analysis; its examples are two presets' analyses (analysis_examples).
ANALYSIS_BODY: dict[str, Any] = {
    "requestBody": {
        "required": True,
        "description": "The topology and the parts of the analysis to compute (docs/dynamics.md).",
        "content": {"application/json": {"schema": ANALYSIS_REQUEST}},
    }
}


def error_responses(*codes: ErrorCode) -> dict[int | str, dict[str, Any]]:
    """OpenAPI responses of a route: for each status its error codes and what they mean."""
    out: dict[int | str, dict[str, Any]] = {}
    for code in codes:
        entry = out.setdefault(code.status, {"model": ErrorResponse, "description": ""})
        entry["description"] += ("; " if entry["description"] else "") + f"`{code.value}`: {MEANING[code]}"
    return out


def analysis_examples(presets: Presets) -> dict[str, Any]:
    """The examples of POST /api/v1/analysis: the paper's example, 8-speed upshifts, modes per gear."""
    return {
        "eight_speed_drivetrain_gears": {
            "summary": "The 8-speed in its car: the modes in every gear (the shuffle falls with the ratio)",
            "value": {"topology": presets.documents.get("eight_speed_drivetrain", {}), "modes": False, "gears": {}},
        },
        "paper_fig3": {
            "summary": "The paper's example: modes, Bode of the engine torque to the wheel speeds, a step",
            "value": {
                "topology": presets.documents.get("paper_fig3", {}),
                "modes": True,
                "frequency_response": {"pairs": [{"input": "T_engine", "output": "n_wheel_L"}], "points": 500},
                "time_response": {"kind": "step", "input": "T_engine", "t_end": 10, "points": 1000},
            },
        },
        "eight_speed_drivetrain_slip_shift": {
            "summary": "The 8-speed in its car: 1st to 2nd with its slip phase, clutch E's torque ramped 50 to 300 N m",
            "value": {
                "topology": presets.documents.get("eight_speed_drivetrain", {}),
                "modes": False,
                "shift": {
                    "slip": {
                        "from": "1",
                        "to": "2",
                        "start": 0.5,
                        "clutch_torque": {"kind": "ramp", "initial": 50, "final": 300, "duration": 0.2},
                        "output": "prop_shaft",
                        "engine": "engine",
                    },
                    "inputs": {"T_engine": {"kind": "constant", "value": 150}},
                    "initial_state": {"engine": 200},
                    "t_end": 2.0,
                    "points": 2000,
                },
            },
        },
        "eight_speed_shift": {
            "summary": "The 8-speed: an upshift from 1st to 2nd at 0.5 s under 100 N m of engine torque",
            "value": {
                "topology": presets.documents.get("eight_speed_automatic", {}),
                "modes": True,
                "shift": {
                    "sequence": [{"time": 0, "mode": "1"}, {"time": 0.5, "mode": "2"}],
                    "inputs": {"T_engine": {"kind": "constant", "value": 100}},
                    "initial_state": {"input": 100},
                    "t_end": 1.0,
                    "points": 1000,
                },
            },
        },
    }


def install_openapi(app: FastAPI, presets: Presets) -> None:
    """Make ``app.openapi()`` FastAPI's spec with the service's additions (built once, on first use)."""

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            spec = get_openapi(
                title=app.title,
                version=app.version,
                summary=app.summary,
                description=app.description,
                routes=app.routes,
            )
            schemas = spec.setdefault("components", {}).setdefault("schemas", {})
            schemas.update(topology_components(presets.schema))
            schemas.update(request_components(AnalysisRequest))
            add_body_examples(spec, presets)
            only_error_responses(spec)
            app.openapi_schema = spec
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]


def add_body_examples(spec: dict[str, Any], presets: Presets) -> None:
    """The presets as examples of every topology body, a few analyses as examples of the analysis request.

    Each preset is written once, in ``components/examples``, and every topology body refers to it (``$ref``): written
    out in each of the seven bodies, the presets made the spec seven times larger.
    """
    spec.setdefault("components", {})["examples"] = {
        name: {"summary": str(doc.get("name", name)), "value": doc} for name, doc in presets.documents.items()
    }
    examples = {
        json.dumps(TOPOLOGY): {name: {"$ref": f"#/components/examples/{name}"} for name in presets.documents},
        json.dumps(ANALYSIS_REQUEST): analysis_examples(presets),
    }
    for operations in spec.get("paths", {}).values():
        for operation in operations.values():
            body = operation.get("requestBody", {})
            content = body.get("content", {}).get("application/json")
            if content is not None and json.dumps(content.get("schema")) in examples:
                # a new body: FastAPI put the route's own openapi_extra (shared by routes and apps) into the spec
                with_examples = {**content, "examples": examples[json.dumps(content["schema"])]}
                operation["requestBody"] = {**body, "content": {**body["content"], "application/json": with_examples}}


def only_error_responses(spec: dict[str, Any]) -> None:
    """Document the 422 answers of ``spec`` as the service gives them: ErrorResponse, code invalid_request.

    FastAPI documents a 422 of its own shape (HTTPValidationError) for routes with parameters.
    """
    default = {"$ref": "#/components/schemas/HTTPValidationError"}
    for operations in spec.get("paths", {}).values():
        for operation in operations.values():
            response = operation.get("responses", {}).get("422")
            if response and response.get("content", {}).get("application/json", {}).get("schema") == default:
                response["description"] = f"`{ErrorCode.INVALID_REQUEST.value}`: {MEANING[ErrorCode.INVALID_REQUEST]}"
                response["content"]["application/json"]["schema"] = {"$ref": "#/components/schemas/ErrorResponse"}
    schemas = spec.get("components", {}).get("schemas", {})
    if "HTTPValidationError" not in json.dumps(spec.get("paths", {})):
        schemas.pop("HTTPValidationError", None)
        schemas.pop("ValidationError", None)


def request_components(model: type[BaseModel]) -> dict[str, Any]:
    """A request body read by hand as OpenAPI components: its pydantic schema, the topology a reference.

    Such bodies are read by hand so that their limits and errors are the service's own; the topology refers to the
    shared schema's component.
    """
    schema = model.model_json_schema(ref_template="#/components/schemas/{model}")
    out: dict[str, Any] = schema.pop("$defs", {})
    schema["properties"]["topology"] = {"$ref": "#/components/schemas/Topology", "description": "a topology document"}
    out[model.__name__] = schema
    return out


def topology_components(schema: dict[str, Any]) -> dict[str, Any]:
    """The topology JSON Schema as OpenAPI 3.1 components (its $defs become component schemas)."""
    text = json.dumps(schema).replace('"#/$defs/', '"#/components/schemas/Topology_')
    rewritten = json.loads(text)
    defs = rewritten.pop("$defs", {})
    for key in ("$schema", "$id"):
        rewritten.pop(key, None)
    out = {"Topology": rewritten}
    out.update({f"Topology_{name}": value for name, value in defs.items()})
    return out
