"""The read-only routes: the example documents, the topology schema, and liveness."""

from __future__ import annotations

from typing import Any

from fastapi.responses import JSONResponse

from ..deps import ComputationsDep, PresetsDep
from ..errors import ApiError, ErrorCode
from ..models import Health, PresetSummary
from ..openapi import EVERYWHERE, error_responses
from ..routing import service_router

router = service_router()

# These handlers have comments, not docstrings: FastAPI would show a docstring as the route's description
# in the spec (shared-schema/openapi.json); hence the noqa: D103.


@router.get(
    "/api/v1/presets",
    response_model=list[PresetSummary],
    responses=error_responses(*EVERYWHERE),
    summary="The example topologies",
)
async def list_presets(presets: PresetsDep) -> list[dict[str, str]]:  # noqa: D103
    # id, name and description of each example document
    return [
        {"id": pid, "name": doc.get("name", pid), "description": doc.get("description", "")}
        for pid, doc in presets.documents.items()
    ]


@router.get(
    "/api/v1/presets/{preset_id}",
    summary="One example topology document",
    responses={
        200: {"content": {"application/json": {"schema": {"$ref": "#/components/schemas/Topology"}}}},
        **error_responses(ErrorCode.PRESET_NOT_FOUND, *EVERYWHERE),
    },
)
async def get_preset(preset_id: str, presets: PresetsDep) -> JSONResponse:  # noqa: D103
    # the document, or 404 preset_not_found naming the presets there are
    if preset_id not in presets.documents:
        known = ", ".join(presets.documents)
        raise ApiError(ErrorCode.PRESET_NOT_FOUND, f"There is no preset '{preset_id[:64]}'. Presets: {known}.")
    return JSONResponse(presets.documents[preset_id])


@router.get(
    "/api/v1/schema", responses=error_responses(*EVERYWHERE), summary="The topology JSON Schema (draft 2020-12)"
)
async def get_schema(presets: PresetsDep) -> JSONResponse:  # noqa: D103
    return JSONResponse(presets.schema)


@router.get("/api/health", response_model=Health, responses=error_responses(*EVERYWHERE), summary="Liveness")
async def health(computations: ComputationsDep) -> dict[str, Any]:  # noqa: D103
    # the workers alive and idle, the computations in flight and the requests waiting for them
    return {
        "status": "ok",
        "workers": computations.pool.alive,
        "idle_workers": computations.pool.idle,
        "computations": len(computations.flights),
        "waiting": computations.waiting,
    }
