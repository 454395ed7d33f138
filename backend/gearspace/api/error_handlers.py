"""Every error as the service's JSON body ``{"code", "message", "request_id", ...}``.

:class:`~gearspace.api.errors.ApiError` raised by a route or a dependency, FastAPI's own query validation and
Starlette's 404 and 405 all become an :class:`~gearspace.api.errors.ErrorCode` answer here.
"""

from __future__ import annotations

import logging
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from .errors import ApiError, ErrorCode, current_request_id, error_body

access_log = logging.getLogger("gearspace.access")


def error_response(code: ErrorCode, message: str, headers: dict[str, str] | None = None, **extra: Any) -> JSONResponse:
    """An error answer: the status of ``code``, its body (:func:`~gearspace.api.errors.error_body`) and headers."""
    return JSONResponse(error_body(code, message, **extra), status_code=code.status, headers=headers)


async def api_error(request: Request, exc: Exception) -> JSONResponse:
    """An :class:`ApiError`, as the answer it describes."""
    assert isinstance(exc, ApiError)
    return error_response(exc.code, exc.message, exc.headers, **exc.extra)


async def request_validation(request: Request, exc: Exception) -> JSONResponse:
    """A query parameter FastAPI refused: 422 ``invalid_request`` naming each problem."""
    assert isinstance(exc, RequestValidationError)
    problems = "; ".join(f"{'.'.join(str(p) for p in e['loc'])}: {e['msg']}" for e in exc.errors())
    return error_response(ErrorCode.INVALID_REQUEST, f"Invalid request: {problems}")


async def http_error(request: Request, exc: Exception) -> JSONResponse:
    """Starlette's 404 and 405 as ``not_found`` and ``method_not_allowed``; anything else is a deployment fault."""
    assert isinstance(exc, StarletteHTTPException)
    code = {404: ErrorCode.NOT_FOUND, 405: ErrorCode.METHOD_NOT_ALLOWED}.get(exc.status_code)
    if code is None:  # no route raises another; the editor's static files do (401: a file the server cannot read)
        access_log.error(
            f"HTTP {exc.status_code} ({exc.detail}) answered as internal_error (request {current_request_id()})"
        )
        return error_response(ErrorCode.INTERNAL_ERROR, "The server could not serve this path.")
    message = exc.detail if isinstance(exc.detail, str) else "HTTP error"
    return error_response(code, message, getattr(exc, "headers", None))


def add_error_handlers(app: FastAPI) -> None:
    """Answer every expected exception of ``app`` with the service's error body."""
    app.add_exception_handler(ApiError, api_error)
    app.add_exception_handler(RequestValidationError, request_validation)
    app.add_exception_handler(StarletteHTTPException, http_error)
