"""What the routes depend on: the settings, the example documents, the computations, and the request's body.

As in the FastAPI full-stack template, each is a FastAPI dependency with an ``Annotated`` name a route declares as
a parameter (``settings: SettingsDep``). The app's own objects live on ``app.state`` (``create_app`` puts them
there, one app per set of settings). They are coroutines, so FastAPI calls them on the event loop rather than in
a thread of its pool (a thread hop per dependency, in every request).

The body is a :class:`RequestBody`, read when the route asks for it (:meth:`RequestBody.json`,
:meth:`RequestBody.topology`): FastAPI runs dependencies before it checks the query, so a body read by a dependency
would answer a bad query with the body's error (a 400 for bad JSON, a 413 for a large body) and parse a large
document first; read by the route, a bad query is answered first, without reading the body.
"""

from __future__ import annotations

import asyncio
import json
from collections.abc import Callable
from typing import Annotated, Any, TypeVar

from fastapi import Depends, Request

from gearspace.core import Code, Diagnostic, Severity, Topology
from gearspace.core.parse import parse_topology

from .computations import Computations
from .errors import ApiError, ErrorCode, invalid_topology
from .presets import Presets
from .settings import Settings

T = TypeVar("T")

# Documents from this size on are decoded and checked in a thread, so the event loop keeps serving.
IN_THREAD_FROM = 64 * 1024


async def get_settings(request: Request) -> Settings:
    """The app's settings."""
    settings: Settings = request.app.state.settings
    return settings


async def get_presets(request: Request) -> Presets:
    """The app's example documents and schema."""
    presets: Presets = request.app.state.presets
    return presets


async def get_computations(request: Request) -> Computations:
    """The app's cache, worker pool and computations in flight."""
    computations: Computations = request.app.state.computations
    return computations


SettingsDep = Annotated[Settings, Depends(get_settings)]
PresetsDep = Annotated[Presets, Depends(get_presets)]
ComputationsDep = Annotated[Computations, Depends(get_computations)]


class RequestBody:
    """The body of a request, read as JSON (and as a checked topology) when the route asks.

    Parameters
    ----------
    request
        The request.
    settings
        Its limits: ``max_body_bytes``, ``max_components``.
    """

    def __init__(self, request: Request, settings: Settings) -> None:
        self.request = request
        self.settings = settings
        self.size = 0  # bytes, once read

    async def json(self) -> Any:
        """The body as JSON; 413 ``payload_too_large`` past the limit, 400 ``invalid_json`` (:func:`parse_json`)."""
        limit = self.settings.max_body_bytes
        declared = self.request.headers.get("content-length")
        if declared is not None and declared.isdigit() and int(declared) > limit:
            raise ApiError(ErrorCode.PAYLOAD_TOO_LARGE, f"The request body is larger than the limit of {limit} bytes.")
        body = bytearray()
        async for chunk in self.request.stream():
            body += chunk
            if len(body) > limit:
                raise ApiError(
                    ErrorCode.PAYLOAD_TOO_LARGE, f"The request body is larger than the limit of {limit} bytes."
                )
        self.size = len(body)
        return await self.in_thread(parse_json, bytes(body))

    async def in_thread(self, function: Callable[..., T], *args: Any) -> T:
        """``function(*args)``: at once for a small body, in a thread for a large one.

        In a thread, the event loop keeps serving meanwhile.
        """
        if self.size < IN_THREAD_FROM:
            return function(*args)
        return await asyncio.get_running_loop().run_in_executor(None, function, *args)

    async def topology(self) -> Topology:
        """The body as a checked topology; 422 ``too_many_components`` or ``invalid_topology``."""
        return await self.checked(await self.json())

    async def checked(self, doc: Any) -> Topology:
        """``doc`` (this body's, or a part of it) as a checked topology.

        Raises ApiError 422 ``too_many_components`` or ``invalid_topology``.
        """
        limit = too_many_components(doc, self.settings.max_components)
        if limit is not None:
            raise ApiError(ErrorCode.TOO_MANY_COMPONENTS, limit.message, errors=[limit.to_dict()], warnings=[])
        topology, diagnostics = await self.in_thread(parse_topology, doc)
        if topology is None:
            raise invalid_topology([d.to_dict() for d in diagnostics])
        return topology


async def get_body(request: Request, settings: SettingsDep) -> RequestBody:
    """The request's body, not read yet."""
    return RequestBody(request, settings)


BodyDep = Annotated[RequestBody, Depends(get_body)]


def too_many_components(doc: Any, limit: int) -> Diagnostic | None:
    """The diagnostic ``too_many_components`` of a document with more than ``limit`` components, else None."""
    components = doc.get("components") if isinstance(doc, dict) else None
    if isinstance(components, list) and len(components) > limit:
        return Diagnostic(
            Code.TOO_MANY_COMPONENTS,
            Severity.ERROR,
            f"The topology has {len(components)} components; this service computes at most "
            f"{limit} (GEARSPACE_MAX_COMPONENTS).",
            (),
            "/components",
        )
    return None


def _reject_constant(name: str) -> Any:
    raise ValueError(f"{name} is not a JSON number")


def parse_json(body: bytes) -> Any:
    """The body as JSON (RFC 8259): UTF-8 only, no NaN or Infinity, no unpaired surrogates.

    Otherwise raises ApiError 400 ``invalid_json`` saying what is wrong.
    """
    try:
        text = body.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ApiError(ErrorCode.INVALID_JSON, f"The request body is not UTF-8 text (byte {exc.start}).") from None
    try:
        doc = json.loads(text, parse_constant=_reject_constant)
    except RecursionError:
        raise ApiError(ErrorCode.INVALID_JSON, "The JSON is nested too deeply.") from None
    except ValueError as exc:
        message = str(exc)
        if "digits" in message and "limit" in message:
            message = "a number has more than 4300 digits"
        raise ApiError(ErrorCode.INVALID_JSON, f"The request body is not valid JSON: {message}") from None
    try:  # "\ud800" escapes decode to unpaired surrogates, which no answer could echo
        json.dumps(doc, ensure_ascii=False).encode("utf-8")
    except UnicodeEncodeError:
        raise ApiError(
            ErrorCode.INVALID_JSON, "The JSON contains an unpaired surrogate escape (e.g. \\ud800)."
        ) from None
    except RecursionError:
        raise ApiError(ErrorCode.INVALID_JSON, "The JSON is nested too deeply.") from None
    return doc
