"""POST /api/v1/analysis: the dynamics of the numeric model (docs/dynamics.md)."""

from __future__ import annotations

import json

from fastapi import Response
from pydantic import ValidationError

from ..computations import refuse
from ..deps import BodyDep, ComputationsDep, SettingsDep
from ..errors import ApiError, ErrorCode
from ..models import AnalysisRequest, AnalysisResponse
from ..openapi import ANALYSIS_BODY, COMPUTING, error_responses
from ..routing import service_router

router = service_router()


@router.post(
    "/api/v1/analysis",
    response_model=AnalysisResponse,
    openapi_extra=ANALYSIS_BODY,
    responses=error_responses(*COMPUTING),
    summary="Analyze the dynamics of the numeric model",
    description="On the numeric model (every symbol needs a value): the modes of A (kind oscillating, real or "
    "rigid; eigenvalue, natural frequency |lambda|/2 pi, damping ratio, the shape on every state x = J_x v with "
    "the dominant shafts), frequency responses (magnitude in dB and unwrapped phase in degrees of each chosen "
    "input/output pair on a log grid chosen from the modes, denser near resonances, with DC gains), a time "
    "response (step, impulse, or a simulation with a signal per input: constant, step, ramp, sine, table; "
    "exact first-order-hold discretization) and a shift (a simulation through a sequence of modes of the "
    "shift table: at each switch the generalized momentum of the new coordinates is kept, M_q,new q+ = "
    "J_x,new^T M_bar x-, and the kinetic energy lost is reported) and the modes per gear (each gear of the shift "
    "table: its ratio, its oscillating modes with the share of strain energy in each flexible shaft, the shuffle "
    "(the lowest one) and the damper mode). Each part is optional; limits: 5,000 "
    "frequencies, 20,000 time samples, 64 switches.",
)
async def analysis_endpoint(body: BodyDep, computations: ComputationsDep, settings: SettingsDep) -> Response:
    """The analysis's JSON, as the worker encoded it."""
    document = await body.json()
    try:
        # strict: a number is not a bool, a text is not a number (as the JSON Schema of the spec says)
        asked = AnalysisRequest.model_validate_json(json.dumps(document), strict=True)
    except ValidationError as exc:
        problems = "; ".join(f"{'.'.join(str(p) for p in e['loc']) or 'body'}: {e['msg']}" for e in exc.errors()[:8])
        raise ApiError(ErrorCode.INVALID_REQUEST, f"Invalid analysis request: {problems}") from None
    topology = await body.checked(asked.topology)
    options = asked.model_dump(exclude={"topology"}, mode="json", by_alias=True)  # shift.slip.from
    result = await computations.answer(
        "analysis", topology, {"options": options}, options=json.dumps(options, sort_keys=True)
    )
    refuse(
        result,
        "The answer",
        "Ask for fewer points or pairs, leave the states out of the time response, or raise the limit.",
        settings.max_response_bytes,
    )
    return Response(result["analysis"], media_type="application/json")
