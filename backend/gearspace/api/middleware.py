"""What wraps every request: its id and access log line, CORS (with a JSON refusal), gzip."""

from __future__ import annotations

import json
import logging
import re
import time
import uuid

from fastapi import FastAPI, Response
from fastapi.middleware.cors import CORSMiddleware
from fastapi.middleware.gzip import GZipMiddleware
from starlette.datastructures import Headers, MutableHeaders
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from .error_handlers import error_response
from .errors import SERVED, ErrorCode, Served
from .settings import Settings

access_log = logging.getLogger("gearspace.access")
VALID_REQUEST_ID = re.compile(r"[A-Za-z0-9._-]{1,64}")


class RequestIdAndAccessLog:
    """Give each request an id, answer with it, and write one JSON access log line when the answer is sent.

    The id is the client's ``X-Request-ID`` if it is a sane one. An exception no handler answered becomes 500
    ``internal_error``.

    Plain ASGI rather than Starlette's ``BaseHTTPMiddleware`` (``app.middleware("http")``), which runs the app in a
    task of its own and streams the body through memory channels: a third of the service's own CPU time per request
    (``make load``).
    """

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        """Serve one ASGI connection: HTTP requests get an id and a log line, other scopes pass through."""
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        incoming = Headers(scope=scope).get("x-request-id", "")
        request_id = incoming if VALID_REQUEST_ID.fullmatch(incoming) else uuid.uuid4().hex
        scope.setdefault("state", {})["request_id"] = request_id
        served = Served(request_id)
        token = SERVED.set(served)  # the error bodies and the worker pool's log lines carry its id
        start = time.perf_counter()
        status = 500
        started = False

        async def send_with_id(message: Message) -> None:
            nonlocal status, started
            if message["type"] == "http.response.start":
                started, status = True, message["status"]
                MutableHeaders(scope=message)["X-Request-ID"] = request_id
            await send(message)

        try:
            await self.app(scope, receive, send_with_id)
        except Exception:  # the error handlers turn exceptions into responses; this is the last guard
            access_log.exception(f"unhandled error (request {request_id})", extra={"request_id": request_id})
            if not started:
                response = error_response(ErrorCode.INTERNAL_ERROR, "Unexpected server error.")
                await response(scope, receive, send_with_id)
            status = 500
        finally:
            SERVED.reset(token)
        client = scope.get("client")
        access_log.info(
            json.dumps(
                {
                    "event": "request",
                    "request_id": request_id,
                    "method": scope["method"],
                    "path": scope["path"],
                    "status": status,
                    "duration_ms": round((time.perf_counter() - start) * 1000, 2),
                    "client": client[0] if client else None,
                    "code": served.error,  # of an error answer
                    # how a computing request was answered: "computed" (by the job it started), "joined" (the job of
                    # the identical request `job` already in flight), "cached"; null for the others
                    "answer": served.answer,
                    "job": served.job,
                }
            )
        )


class JSONCORSMiddleware(CORSMiddleware):
    """CORS whose refused preflight answers with a JSON error body like every other error."""

    def preflight_response(self, request_headers: Headers) -> Response:
        """The preflight answer; a refusal (400) as ``cors_rejected`` with Starlette's reason."""
        response = super().preflight_response(request_headers)
        if response.status_code != 400:
            return response
        reason = bytes(response.body).decode()
        headers = {k: v for k, v in response.headers.items() if k.lower() not in ("content-length", "content-type")}
        return error_response(ErrorCode.CORS_REJECTED, f"{reason}.", headers)


def add_middleware(app: FastAPI, settings: Settings) -> None:
    """Add the service's middleware to ``app``: gzip innermost, then CORS, the request id and access log outermost.

    CORS only when ``settings`` configures origins. The access log is outermost so that it times and logs every
    answer, refused preflights too.
    """
    # Answers are JSON of up to megabytes that compresses 10-20x; level 1 costs ~10 ms a megabyte on the
    # event loop, a small price against the transfer of a symbolic transmission model.
    app.add_middleware(GZipMiddleware, minimum_size=1024, compresslevel=1)
    if settings.cors_origins:
        app.add_middleware(
            JSONCORSMiddleware, allow_origins=settings.cors_origins, allow_methods=["GET", "POST"], allow_headers=["*"]
        )
    app.add_middleware(RequestIdAndAccessLog)
