"""POST /api/v1/shift-table: the transmission's shift-table analysis; POST /api/v1/modes, its deprecated first name.

Both answer the same analysis (``gearspace.transmission``); the new route lists the rows of the table under
``gears``, the old one under ``modes`` (the shape its clients read). The two are separate kinds of job, cached
apart.
"""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import Query, Response

from gearspace.core.matrix import MatrixFormat

from ..deps import BodyDep, ComputationsDep, SettingsDep
from ..errors import ApiError, ErrorCode, invalid_topology
from ..models import ModesResponse, ShiftTableResponse
from ..openapi import COMPUTING, TOPOLOGY_BODY, error_responses
from ..routing import service_router

router = service_router()

InputShaft = Annotated[str | None, Query(max_length=64, description="the input shaft (default: the shift table's)")]
OutputShaft = Annotated[str | None, Query(max_length=64, description="the output shaft (default: the shift table's)")]
ModelsFormat = Annotated[
    MatrixFormat, Query(description="with models: how the models' matrices are written (as for /model)")
]

ANALYSIS = (
    "(or, with ?enumerate=true, every combination of engaged clutches, at most 2^12) its degrees of freedom, status "
    "(gear, locked, neutral, multi_dof), exact ratio input/output speed, the speeds of the table's shafts over "
    "the free coordinates, the slip speed of each open clutch per unit input speed and the torque each engaged "
    "one carries per unit input torque (lossless steady state); over the table the steps between consecutive "
    "forward gears and the spread. Exact quantities are rationals as text (`exact`), floats (`value`) and, when "
    "teeth are symbols, rational functions of them (`symbolic`). Try the example eight_speed_automatic."
)


@router.post(
    "/api/v1/shift-table",
    response_model=ShiftTableResponse,
    openapi_extra=TOPOLOGY_BODY,
    responses=error_responses(*COMPUTING),
    summary="Analyze the transmission's shift table",
    description="The transmission analysis (docs/transmission.md): for each gear of the document's shift_table "
    + ANALYSIS
    + " The gears are listed under `gears` (the deprecated POST /api/v1/modes answers the same under `modes`).",
)
async def shift_table_endpoint(
    body: BodyDep,
    computations: ComputationsDep,
    settings: SettingsDep,
    input: InputShaft = None,
    output: OutputShaft = None,
    enumerate: Annotated[
        bool, Query(description="analyze every combination of engaged clutches instead of the table's gears")
    ] = False,
    models: Annotated[
        bool, Query(description="attach each gear's numeric state-space model (as POST /api/v1/model answers it)")
    ] = False,
    format: ModelsFormat = "auto",
) -> Response:
    """The analysis's JSON, as the worker encoded it."""
    options = {"input": input, "output": output, "enumerate": enumerate, "models": models, "format": format}
    return await analysis_answer("shift_table", "gears", body, computations, settings, options)


@router.post(
    "/api/v1/modes",
    response_model=ModesResponse,
    openapi_extra=TOPOLOGY_BODY,
    responses=error_responses(*COMPUTING),
    deprecated=True,
    summary="Analyze the transmission's modes",
    description="Deprecated: POST /api/v1/shift-table answers the same analysis, its rows under `gears`; this route "
    "stays for the clients that read `modes`. The transmission analysis (docs/transmission.md): for each mode of "
    "the document's shift_table " + ANALYSIS,
)
async def modes_endpoint(
    body: BodyDep,
    computations: ComputationsDep,
    settings: SettingsDep,
    input: InputShaft = None,
    output: OutputShaft = None,
    enumerate: Annotated[
        bool, Query(description="analyze every combination of engaged clutches instead of the table's modes")
    ] = False,
    models: Annotated[
        bool, Query(description="attach each mode's numeric state-space model (as POST /api/v1/model answers it)")
    ] = False,
    format: ModelsFormat = "auto",
) -> Response:
    """The analysis's JSON in its first shape (rows under ``modes``)."""
    options = {"input": input, "output": output, "enumerate": enumerate, "models": models, "format": format}
    return await analysis_answer("modes", "modes", body, computations, settings, options)


async def analysis_answer(
    kind: str, rows: str, body: BodyDep, computations: ComputationsDep, settings: SettingsDep, options: dict[str, Any]
) -> Response:
    """The answer of a shift-table job of ``kind`` (its table rows called ``rows``), or the error to answer."""
    topology = await body.topology()
    result = await computations.answer(kind, topology, options, **options)
    if "diagnostics" in result:
        raise invalid_topology(result["diagnostics"])
    if "too_large" in result:
        raise ApiError(
            ErrorCode.RESPONSE_TOO_LARGE,
            f"The answer would be {result['too_large']} bytes of JSON, larger than the limit of "
            f"{settings.max_response_bytes} bytes (GEARSPACE_MAX_RESPONSE_BYTES). Ask without models "
            f"(?models=false), for the table's {rows} only (?enumerate=false), or raise the limit.",
        )
    return Response(result[kind], media_type="application/json")
