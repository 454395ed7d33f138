"""POST /api/v1/model: the state-space model of a document."""

from __future__ import annotations

import copy
from typing import Annotated, Any

from fastapi import Query, Response

from gearspace.core import Topology
from gearspace.core.matrix import MatrixFormat
from gearspace.core.printing import SymbolicForm

from ..deps import BodyDep, ComputationsDep, SettingsDep
from ..errors import ApiError, ErrorCode, invalid_topology
from ..jobs import to_json
from ..models import ModelResponse
from ..openapi import COMPUTING, TOPOLOGY_BODY, error_responses
from ..routing import service_router

router = service_router()


@router.post(
    "/api/v1/model",
    response_model=ModelResponse,
    openapi_extra=TOPOLOGY_BODY,
    responses=error_responses(*COMPUTING),
    summary="Compute the state-space model",
    description="Step I (M_bar, A_bar, B_bar, C_bar, J_f) and Step II (J_x, M_q, A_q, B_q, A, B, C, D), each with "
    "row and column labels, symbolically and numerically. Symbolic entries are sympy text (`sympy.sympify` reads "
    "them, with the parameter symbols and the names in `definitions` as the only names) and LaTeX, in one of two "
    "forms (`symbolic_form`): `compact` (default): polynomials collected by the inertias, dampings and "
    "stiffnesses with factored teeth-count coefficients, and the rows of A and B of each rigid cluster with a "
    "multi-term mass-matrix determinant written over its name `Delta_k`, defined once in `definitions`; "
    "`expanded`: every entry one rational function of the parameters, `definitions` empty. Substituting the "
    "values into either form gives the numeric matrices exactly. Each matrix's `symbolic` and `numeric` are dense "
    '(a list of rows) or sparse (`{"shape": [rows, cols], "entries": [[i, j, value], ...]}`: the nonzero '
    "entries, row by row, 0-based), as its `format` says (`?format=`: `dense`, `sparse`, or `auto`, the default: "
    "sparse for matrices of more than 10,000 entries).",
)
async def model_endpoint(
    body: BodyDep,
    computations: ComputationsDep,
    settings: SettingsDep,
    symbolic: bool = Query(True, description="compute the symbolic matrices"),
    numeric: bool = Query(True, description="compute the numeric matrices"),
    symbolic_form: Annotated[
        SymbolicForm,
        Query(
            description="compact: A and B over the named determinants in `definitions` (small); expanded: "
            "every entry one rational function of the parameters (large for multi-DOF transmissions)",
        ),
    ] = "compact",
    format: Annotated[
        MatrixFormat,
        Query(
            description="how each matrix's `symbolic` and `numeric` are written: dense (a list of rows), sparse "
            '(`{"shape": [rows, cols], "entries": [[i, j, value], ...]}`, the nonzeros only) or auto: sparse for '
            "a matrix of more than 10,000 entries (rows x cols), dense otherwise; each matrix's `format` says which",
        ),
    ] = "auto",
) -> Response:
    """The model's JSON (the worker's bytes, with this request's labels)."""
    topology = await body.topology()
    form = symbolic_form if symbolic else "compact"  # without symbolic entries the forms are the same
    result = await computations.answer(
        "model",
        topology,
        {"symbolic": symbolic, "numeric": numeric, "symbolic_form": form, "format": format},
        symbolic=symbolic,
        numeric=numeric,
        symbolic_form=form,
        format=format,
    )
    if "diagnostics" in result:
        raise invalid_topology(result["diagnostics"])
    return model_response(result, topology, settings.max_response_bytes, symbolic, form, format)


def model_response(
    result: dict[str, Any], topology: Topology, limit: int, symbolic: bool, form: str, format: str = "auto"
) -> Response:
    """The model's JSON as the worker encoded it, with this request's labels.

    The labels are put in again because a cache hit may come from a document with other labels. Past the response
    limit the answer is refused, saying what to ask for instead.

    Parameters
    ----------
    result
        The worker's reply (:func:`gearspace.api.jobs.encode_model`).
    topology
        The request's topology, whose labels the answer carries.
    limit
        The response limit in bytes.
    symbolic, form, format
        What the request asked for (to say what to ask for instead when the model is too large).
    """
    size = result.get("too_large")
    if size is None:
        head = to_json(with_labels(result["head"], topology))
        body = b"".join((head[:-1], b",", memoryview(result["tail"])[1:]))  # {states..., outputs} + {constraints...}
        if len(body) <= limit:
            return Response(body, media_type="application/json")
        size = len(body)
    options = []
    if symbolic and form == "expanded":
        options.append(
            "the compact symbolic form (symbolic_form=compact, the default) instead of symbolic_form=expanded"
        )
    if symbolic:
        options.append("numeric results only (?symbolic=false)")
    if format != "sparse":
        options.append("sparse matrices (?format=sparse: the nonzero entries only)")
    if options:
        instead = "Ask for " + ", or for ".join(options) + ", or raise the limit."
    else:
        instead = "Raise the limit, or compute a smaller drivetrain."
    if symbolic and form != "expanded":
        instead += " The symbolic form is already the compact one (symbolic_form=compact)."
    raise ApiError(
        ErrorCode.RESPONSE_TOO_LARGE,
        f"The answer would be {size} bytes of JSON, larger than the limit of {limit} bytes "
        f"(GEARSPACE_MAX_RESPONSE_BYTES). {instead}",
    )


def with_labels(model: dict[str, Any], topology: Topology) -> dict[str, Any]:
    """A cached model answer with the labels of this request's document."""
    out = copy.copy(model)
    for key in ("states", "inputs", "outputs"):
        out[key] = [dict(item, label=topology.by_id(item["id"]).label) for item in model[key]]
    return out
