"""The codes of the service's error answers, and the id of the request being served.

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


@dataclass
class Served:
    """The request being served: its id, and the code of its error answer once it has one (for the access log)."""

    request_id: str
    error: ErrorCode | None = None


# Set by the access-log middleware for each request; the tasks a request starts get a copy of the context (the same
# Served), so error bodies, the access log and the worker pool's log lines about its computation all have its id.
SERVED: ContextVar[Served | None] = ContextVar("gearspace_served", default=None)


def current_request_id() -> str | None:
    served = SERVED.get()
    return served.request_id if served is not None else None
