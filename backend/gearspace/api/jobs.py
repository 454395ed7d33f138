"""What the worker processes compute: the kinds of job, each a function of plain data (picklable, JSON-ready).

:data:`JOBS` is the table of job kinds: the worker's dispatch (:func:`run`) looks a kind up there, and the service
asks it which document a kind computes from (:func:`job_document`, also the cache key's). A new kind of job is one
function here and one row of the table, and a route that calls ``Computations.answer`` with its name.

A job's reply is a dict. Its answer's bytes come first (``{"model": ...}`` is the exception: head and tail, see
:func:`encode_model`); instead of an answer it may be ``{"diagnostics": [...]}`` (the document has errors),
``{"refused": message}`` (a request the job cannot answer: 422 ``invalid_request``), ``{"unavailable": message}``
(this server cannot build the answer: 503), ``{"timed_out": message}`` (a tool the job runs, the C compiler,
ran past its time: 503) or ``{"too_large": n}`` (the answer would be ``n`` bytes, past
``payload["max_response_bytes"]``: the large bytes never cross the pipe). Any exception is a bug: the worker
reports it and the service answers 500 ``internal_error`` with the request id.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from gearspace.analysis import AnalysisError
from gearspace.core import Topology, TopologyError, build_model, validate
from gearspace.core.gc_pause import cyclic_gc_paused  # the answers are millions of new objects too
from gearspace.core.json_values import json_finite
from gearspace.export import CompilerTimedOut, CompilerUnavailable, MissingValues, NotRepresentable, export
from gearspace.transmission import analyze_shift_table

from .analysis_request import analyze_request

Payload = dict[str, Any]


def ping_job(payload: Payload) -> str:
    """``"pong"``: a worker that answers is alive."""
    return "pong"


def validate_job(payload: Payload) -> list[dict[str, Any]]:
    """Every diagnostic of the document, the computed checks too."""
    return [d.to_dict() for d in validate(payload["document"])]


# The first keys of a model answer, kept as data so the service can put the request's labels in; the rest is sent
# as JSON text, encoded here in the worker (the event loop only splices it in).
MODEL_HEAD = ("states", "coordinates", "inputs", "outputs")


def model_job(payload: Payload) -> dict[str, Any]:
    """The state-space model, encoded (:func:`encode_model`) in ``payload["symbolic_form"]`` and ``["format"]``."""
    try:
        model = build_model(payload["document"], symbolic=payload["symbolic"], numeric=payload["numeric"])
    except TopologyError as exc:
        return {"diagnostics": [d.to_dict() for d in exc.diagnostics]}
    form = payload.get("symbolic_form", "compact")
    data = model.to_dict(symbolic_form=form, format=payload.get("format", "auto"))
    return encode_model(data, payload.get("max_response_bytes"))


def encode_model(model: dict[str, Any], limit: int | None = None) -> dict[str, Any]:
    """A model answer as the service sends it: ``{"head": {...}, "tail": b'{"constraints":...}'}``.

    The head (:data:`MODEL_HEAD`) stays data, for the request's labels; the rest is JSON. The answer is
    ``{"too_large": n}`` past ``limit`` bytes.
    """
    head = {key: model[key] for key in MODEL_HEAD}  # ids, kinds and labels: no numbers
    tail = to_json({key: value for key, value in model.items() if key not in MODEL_HEAD})
    # The body is head + tail joined at "}{" -> ","; the labels are null here (the service checks again with its own).
    size = len(to_json(head)) + len(tail) - 1
    if limit is not None and size > limit:
        return {"too_large": size}
    return {"head": head, "tail": tail}


def _transmission(payload: Payload) -> dict[str, Any]:
    """The shift-table analysis as a dict whose rows are ``"gears"``, or ``{"diagnostics": [...]}``."""
    try:
        analysis = analyze_shift_table(
            payload["document"],
            input=payload.get("input"),
            output=payload.get("output"),
            enumerate=payload.get("enumerate", False),
            models=payload.get("models", False),
        )
    except TopologyError as exc:
        return {"diagnostics": [d.to_dict() for d in exc.diagnostics]}
    data: dict[str, Any] = analysis.to_dict(model_format=payload.get("format", "auto"))
    return data


def shift_table_job(payload: Payload) -> dict[str, Any]:
    """The transmission's shift-table analysis (POST /api/v1/shift-table): one row per gear, key ``"gears"``."""
    data = _transmission(payload)
    if "diagnostics" in data:
        return data
    return _within_limit(payload, shift_table=to_json(data))


def modes_job(payload: Payload) -> dict[str, Any]:
    """The same analysis in its first shape (the deprecated POST /api/v1/modes): the rows under ``"modes"``."""
    data = _transmission(payload)
    if "diagnostics" in data:
        return data
    return _within_limit(payload, modes=to_json(renamed_key(data, "gears", "modes")))


def renamed_key(data: dict[str, Any], old: str, new: str) -> dict[str, Any]:
    """``data`` with its key ``old`` named ``new``, in the same place (the same dict when it has no ``old``)."""
    if old not in data:
        return data
    return {(new if key == old else key): value for key, value in data.items()}


def analysis_job(payload: Payload) -> dict[str, Any]:
    """The dynamic analysis of ``payload["options"]`` (an ``AnalysisRequest`` without its topology)."""
    try:
        result = analyze_request(payload["document"], payload["options"])
    except TopologyError as exc:
        return {"diagnostics": [d.to_dict() for d in exc.diagnostics]}
    except AnalysisError as exc:
        return {"refused": str(exc)}
    return _within_limit(payload, analysis=to_json(result))


def export_job(payload: Payload) -> dict[str, Any]:
    """The model as a file of ``payload["format"]``: its bytes, media type and file name."""
    try:
        model = build_model(payload["document"])
    except TopologyError as exc:
        return {"diagnostics": [d.to_dict() for d in exc.diagnostics]}
    try:
        out = export(model, payload["format"])
    except (MissingValues, NotRepresentable) as exc:  # symbols without values, a value the format cannot write
        return {"refused": str(exc)}
    except CompilerUnavailable as exc:  # an FMU on a server without a C compiler
        return {"unavailable": str(exc)}
    except CompilerTimedOut as exc:  # the compiler ran past its time: the server's trouble, perhaps a passing one
        return {"timed_out": str(exc)}
    # CompileFailed (the generated C did not compile) and any other exception are bugs: 500 with the request id
    return _within_limit(payload, export=out.content, media_type=out.media_type, file_name=out.file_name)


@dataclass(frozen=True)
class JobKind:
    """A kind of job.

    Attributes
    ----------
    compute
        The function a worker runs: the payload (``document``, ``max_response_bytes`` and the route's options) to
        the reply.
    reads_names
        Whether its answer shows the document's names and labels (the shift table's gears, an export's file and
        header): it computes from the document without its layout; otherwise from the model document alone
        (``Topology.model_document``: no layout, labels, name or description), so that relabelled documents share
        a cached answer.
    """

    compute: Callable[[Payload], Any]
    reads_names: bool


JOBS: dict[str, JobKind] = {
    "ping": JobKind(ping_job, reads_names=False),
    "validate": JobKind(validate_job, reads_names=False),
    "model": JobKind(model_job, reads_names=False),
    "shift_table": JobKind(shift_table_job, reads_names=True),
    "modes": JobKind(modes_job, reads_names=True),
    "analysis": JobKind(analysis_job, reads_names=True),
    "export": JobKind(export_job, reads_names=True),
}


def job_document(kind: str, topology: Topology) -> dict[str, Any]:
    """What a job of ``kind`` computes from (and its cache key holds): see :attr:`JobKind.reads_names`."""
    if JOBS[kind].reads_names:
        return topology.to_document(layout=False)
    return topology.model_document()


def run(kind: str, payload: Payload) -> Any:
    """The reply of a job of ``kind`` (:data:`JOBS`); ValueError for an unknown kind."""
    job = JOBS.get(kind)
    if job is None:
        raise ValueError(f"unknown job {kind!r}")
    return job.compute(payload)


def answer(kind: str, payload: Payload) -> Any:
    """What a worker replies: :func:`run`, with the cyclic garbage collector paused (see ``cyclic_gc_paused``)."""
    with cyclic_gc_paused():
        return run(kind, payload)


def _within_limit(payload: Payload, **reply: Any) -> dict[str, Any]:
    """The reply, whose first field is the answer's bytes; ``{"too_large": n}`` past the response limit.

    Past the limit the large bytes never cross the pipe.
    """
    size = len(next(iter(reply.values())))
    limit = payload.get("max_response_bytes")
    return {"too_large": size} if limit is not None and size > limit else reply


def to_json(data: Any) -> bytes:
    """JSON as the service sends it (the same form as FastAPI's JSONResponse).

    A float that is not finite (an overflowing numeric entry) becomes null (``json_finite``).
    """
    try:
        text = json.dumps(data, ensure_ascii=False, allow_nan=False, separators=(",", ":"))
    except ValueError:  # rare: only then walk the data for the NaN or infinity (a copy of every dict and list)
        text = json.dumps(json_finite(data), ensure_ascii=False, allow_nan=False, separators=(",", ":"))
    return text.encode("utf-8")


def warm_up(document: dict[str, Any] | None) -> None:
    """Run a small real model through every stage a request uses, so that a fresh worker starts warm.

    The stages: parse, Step I and II symbolically and numerically, LaTeX, JSON. Without this a fresh worker's first
    request pays for first use (5-10x a warm one). ``document`` replaces the built-in small model if given.
    """
    doc = document if document is not None else WARM_UP_DOCUMENT
    encode_model(build_model(doc, symbolic=True, numeric=True).to_dict())
    validate(doc)


# Used when the service has no paper example (another GEARSPACE_SCHEMA_DIR): a gear and a flexible shaft.
WARM_UP_DOCUMENT: dict[str, Any] = {
    "schema_version": 1,
    "components": [
        {"id": "a", "type": "rigid_shaft", "inertia": {"symbol": "J_a", "value": 0.2}, "damping": 0.01},
        {"id": "b", "type": "rigid_shaft", "inertia": {"symbol": "J_b", "value": 1.5}, "damping": 0},
        {"id": "c", "type": "rigid_shaft", "inertia": 2, "damping": {"symbol": "d_c", "value": 0.1}},
        {
            "id": "g",
            "type": "spur_gear",
            "ports": {"primary": "a", "secondary": "b"},
            "teeth_primary": 13,
            "teeth_secondary": 41,
        },
        {
            "id": "f",
            "type": "flexible_shaft",
            "ports": {"a": "b", "b": "c"},
            "stiffness": {"symbol": "k", "value": 1e4},
            "damping": 1.5,
        },
        {"id": "T", "type": "torque_input", "ports": {"shaft": "a"}},
        {"id": "n", "type": "speed_sensor", "ports": {"shaft": "c"}},
    ],
    "state_priority": ["c"],
}
