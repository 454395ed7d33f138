"""The codes of the service's error answers, the error a route raises, and the request being served.

Every error answer is a JSON body ``{"code", "message", "request_id", ...}`` whose ``code`` is an
:class:`ErrorCode`; the diagnostics inside answers (``errors``, ``warnings``) have the codes of
:class:`gearspace.core.Code`. Both enums are complete: the OpenAPI spec lists their values, the
README's table lists every ``ErrorCode`` with its status, and ``tests/api/test_error_codes.py``
provokes each member of both through the API. This module imports no web framework (the worker
pool uses the request id for its log lines).
"""

from __future__ import annotations

from contextvars import ContextVar
from dataclasses import dataclass
from enum import StrEnum
from typing import Any


class ErrorCode(StrEnum):
    """Stable codes of error answers. Never rename one: clients (the editor's ``explainFailure``) switch on them."""

    INVALID_JSON = "invalid_json"
    CORS_REJECTED = "cors_rejected"
    PAYLOAD_TOO_LARGE = "payload_too_large"
    INVALID_TOPOLOGY = "invalid_topology"
    TOO_MANY_COMPONENTS = "too_many_components"
    COMPUTATION_TIMEOUT = "computation_timeout"
    COMPUTATION_TOO_LARGE = "computation_too_large"
    RESPONSE_TOO_LARGE = "response_too_large"
    INVALID_REQUEST = "invalid_request"
    NOT_FOUND = "not_found"
    PRESET_NOT_FOUND = "preset_not_found"
    METHOD_NOT_ALLOWED = "method_not_allowed"
    CLIENT_DISCONNECTED = "client_disconnected"
    SERVICE_BUSY = "service_busy"
    WORKER_FAILED = "worker_failed"
    INTERNAL_ERROR = "internal_error"

    @property
    def status(self) -> int:
        """The HTTP status of answers with this code."""
        return STATUS[self]


STATUS: dict[ErrorCode, int] = {
    ErrorCode.INVALID_JSON: 400,
    ErrorCode.CORS_REJECTED: 400,
    ErrorCode.PAYLOAD_TOO_LARGE: 413,
    ErrorCode.INVALID_TOPOLOGY: 422,
    ErrorCode.TOO_MANY_COMPONENTS: 422,
    ErrorCode.COMPUTATION_TIMEOUT: 422,
    ErrorCode.COMPUTATION_TOO_LARGE: 422,
    ErrorCode.RESPONSE_TOO_LARGE: 422,
    ErrorCode.INVALID_REQUEST: 422,
    ErrorCode.NOT_FOUND: 404,
    ErrorCode.PRESET_NOT_FOUND: 404,
    ErrorCode.METHOD_NOT_ALLOWED: 405,
    ErrorCode.CLIENT_DISCONNECTED: 499,
    ErrorCode.SERVICE_BUSY: 503,
    ErrorCode.WORKER_FAILED: 503,
    ErrorCode.INTERNAL_ERROR: 500,
}


class ApiError(Exception):
    """An error answer: its code (which gives its status), message, headers and extra fields of the body.

    Raised anywhere while a request is served; the service's exception handler writes the answer.
    """

    def __init__(self, code: ErrorCode, message: str, headers: dict[str, str] | None = None, **extra: Any) -> None:
        super().__init__(message)
        self.status, self.code, self.message, self.headers, self.extra = code.status, code, message, headers, extra


def invalid_topology(diagnostics: list[dict[str, Any]]) -> ApiError:
    """The 422 ``invalid_topology`` of a document with errors: the first one's message, every error and warning."""
    errors = [d for d in diagnostics if d["severity"] == "error"]
    warnings = [d for d in diagnostics if d["severity"] == "warning"]
    first = errors[0]["message"] if errors else "The topology is invalid."
    more = f" ({len(errors) - 1} more problem{'s' if len(errors) > 2 else ''})" if len(errors) > 1 else ""
    return ApiError(ErrorCode.INVALID_TOPOLOGY, first + more, errors=errors, warnings=warnings)


@dataclass
class Served:
    """The request being served, as its access log line tells it.

    Attributes
    ----------
    request_id
        Its id (``X-Request-ID``).
    error
        The code of its error answer, once it has one.
    answer
        How a computing request was answered: ``"computed"`` (by the job it started), ``"joined"`` (by the job of
        an identical request already in flight) or ``"cached"``; None for the others.
    job
        The id of the request whose job computed the answer (its own when ``"computed"``).
    """

    request_id: str
    error: ErrorCode | None = None
    answer: str | None = None
    job: str | None = None


# Set by the access-log middleware for each request; the tasks a request starts get a copy of the context (the same
# Served), so error bodies, the access log and the worker pool's log lines about its computation all have its id.
SERVED: ContextVar[Served | None] = ContextVar("gearspace_served", default=None)


def current_request_id() -> str | None:
    """The id of the request being served; None outside a request."""
    served = SERVED.get()
    return served.request_id if served is not None else None


def error_body(code: ErrorCode, message: str, **extra: Any) -> dict[str, Any]:
    """The body of an error answer, with the id of the request being served (noted for its access log line)."""
    served = SERVED.get()
    if served is not None:
        served.error = code
    return {"code": code.value, "message": message, "request_id": served.request_id if served else "", **extra}
