"""POST /api/v1/validate: every problem of a document, always 200 for JSON."""

from __future__ import annotations

from typing import Any

from gearspace.core import Code, Diagnostic, Severity
from gearspace.core.parse import parse_topology

from ..deps import BodyDep, ComputationsDep, SettingsDep, too_many_components
from ..errors import ApiError, ErrorCode
from ..models import ValidateResponse
from ..openapi import READING, TOPOLOGY_BODY, error_responses
from ..routing import service_router

router = service_router()

# The codes of a job that did not finish for a reason other than the document: /validate answers 200 with the
# document's own diagnostics and a warning checks_incomplete instead.
INCOMPLETE = frozenset(
    {ErrorCode.COMPUTATION_TIMEOUT, ErrorCode.COMPUTATION_TOO_LARGE, ErrorCode.SERVICE_BUSY, ErrorCode.WORKER_FAILED}
)


@router.post(
    "/api/v1/validate",
    response_model=ValidateResponse,
    openapi_extra=TOPOLOGY_BODY,
    responses=error_responses(*READING),
    summary="Check a topology document",
    description="Every problem of the document: errors (which stop a model) and warnings. Always 200 for a JSON "
    "body; if the computed checks cannot finish in time, a warning checks_incomplete says so.",
)
async def validate_endpoint(body: BodyDep, computations: ComputationsDep, settings: SettingsDep) -> dict[str, Any]:
    """The document's diagnostics: the parser's, then (for a well-formed document) the computed checks'."""
    doc = await body.json()
    limit = too_many_components(doc, settings.max_components)
    if limit is not None:
        return {"valid": False, "errors": [limit.to_dict()], "warnings": []}
    topology, diagnostics = await body.in_thread(parse_topology, doc)
    if topology is not None:
        try:
            diagnostics_out = await computations.answer("validate", topology, {})
        except ApiError as exc:
            if exc.code not in INCOMPLETE:
                raise
            # /validate answers 200 for any JSON: the document's structure is fine, say what was not checked.
            incomplete = Diagnostic(
                Code.CHECKS_INCOMPLETE,
                Severity.WARNING,
                "The document is well formed, but the checks that need computing (redundant or contradicting "
                "constraints, locked shafts, a singular mass matrix) were not finished: " + exc.message,
            )
            diagnostics_out = [incomplete.to_dict()]
    else:
        diagnostics_out = [d.to_dict() for d in diagnostics]
    errors = [d for d in diagnostics_out if d["severity"] == "error"]
    warnings = [d for d in diagnostics_out if d["severity"] == "warning"]
    return {"valid": not errors, "errors": errors, "warnings": warnings}
