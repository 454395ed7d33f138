"""POST /api/v1/export: the model as a file for another tool."""

from __future__ import annotations

from typing import Annotated

from fastapi import Query, Response

from gearspace.export import EXPORT_FORMATS, MEDIA_TYPES, ExportFormat

from ..computations import refuse
from ..deps import BodyDep, ComputationsDep, SettingsDep
from ..openapi import COMPUTING, TOPOLOGY_BODY, error_responses
from ..routing import service_router

router = service_router()


@router.post(
    "/api/v1/export",
    openapi_extra=TOPOLOGY_BODY,
    response_class=Response,
    responses={
        200: {
            "description": "The file (`Content-Disposition: attachment; filename=...`, from the document's name)",
            "content": {
                MEDIA_TYPES["python-control"]: {"schema": {"type": "string"}},
                MEDIA_TYPES["matlab"]: {"schema": {"type": "string"}},
                MEDIA_TYPES["json"]: {"schema": {"$ref": "#/components/schemas/ModelResponse"}},
                MEDIA_TYPES["fmu"]: {"schema": {"type": "string", "format": "binary"}},
                MEDIA_TYPES["modelica"]: {"schema": {"type": "string"}},
                MEDIA_TYPES["latex"]: {"schema": {"type": "string"}},
            },
        },
        **error_responses(*COMPUTING),
    },
    summary="Export the model as a file for another tool",
    description="The model as a file: `python-control` (a Python script, `text/x-python`, building "
    "`control.ss(A, B, C, D)` with the names of the states q, inputs and outputs into `sys_model`; where the "
    "parameters are symbols through a function `build(J_1=0.2, ...)` of them, their values the defaults), "
    "`matlab` (an `.m` script for MATLAB and GNU Octave's control package, `text/x-matlab`: `ss(A, B, C, D, "
    "'StateName', ..., 'InputName', ..., 'OutputName', ...)` into `sys_model`, the parameters variables at its "
    "top and the matrices expressions of them) or `json` (the answer of POST /api/v1/model with dense matrices, "
    "`application/json`) or `fmu` (an FMI 2.0 Model Exchange FMU, a zip, `application/octet-stream`: the linear "
    "model compiled with the server's C compiler for its platform, with its C source, the inputs, outputs and "
    "states named by their ids and the symbols as tunable parameters; a server without a C compiler answers 503 "
    "`worker_failed`), `modelica` (a Modelica package, `text/x-modelica`: the drivetrain rebuilt from Modelica "
    "Standard Library 4.0 Rotational components, its symbols as parameters, and the linear model as a "
    "`Modelica.Blocks.Continuous.StateSpace`) or `latex` (a standalone LaTeX document, `application/x-tex`, "
    "with the parameters, the coordinates and every matrix in the compact symbolic form). The scripts name the "
    "document and the Gearspace version in a header comment; the scripts, the FMU and the Modelica package need a "
    "value for every symbol (else 422 `invalid_request`, naming them).",
)
async def export_endpoint(
    body: BodyDep,
    computations: ComputationsDep,
    settings: SettingsDep,
    format: Annotated[ExportFormat, Query(description=f"the file's format: {', '.join(EXPORT_FORMATS)}")],
) -> Response:
    """The file, as an attachment named after the document."""
    topology = await body.topology()
    result = await computations.answer("export", topology, {"format": format}, format=format)
    refuse(
        result,
        "The file",
        "Raise the limit, or export with the command line (gearspace export) or the Python API (Model.export).",
        settings.max_response_bytes,
    )
    return Response(
        result["export"],
        media_type=result["media_type"],
        headers={"Content-Disposition": f'attachment; filename="{result["file_name"]}"'},
    )
