"""The route class of every route: a client that leaves stops its computation."""

from __future__ import annotations

import asyncio
import contextlib
from collections.abc import Callable, Coroutine
from typing import Any

from fastapi import APIRouter, Request, Response
from fastapi.routing import APIRoute
from starlette.types import Message

from .error_handlers import error_response
from .errors import ErrorCode


class CancelOnDisconnect(APIRoute):
    """A route whose handler is cancelled when its client disconnects after sending the request.

    A client disconnects when it leaves or when the editor's Cancel aborts the fetch. The computation the handler
    waits for is then stopped (its worker killed and replaced, see WorkerPool.run), so abandoned requests cannot pile
    up work. The access log shows such a request as 499.

    Only a handler that has read the whole body is watched (the watch reads the next ASGI message, which after the
    body is ``http.disconnect`` when the client leaves); the GET routes read nothing and answer at once.
    """

    def get_route_handler(self) -> Callable[[Request], Coroutine[Any, Any, Response]]:
        """FastAPI's handler, raced against the client's disconnect."""
        handler = super().get_route_handler()

        async def run(request: Request) -> Response:
            receive = request.receive
            body_read = asyncio.Event()

            async def receive_watched() -> Message:
                message = await receive()
                if message["type"] != "http.request" or not message.get("more_body", False):
                    body_read.set()
                return message

            async def client_left() -> None:
                await body_read.wait()
                if (await receive())["type"] != "http.disconnect":
                    await asyncio.Event().wait()  # not a disconnect (no ASGI server sends more): keep waiting

            work = asyncio.ensure_future(handler(Request(request.scope, receive_watched)))
            left = asyncio.ensure_future(client_left())
            try:
                await asyncio.wait({work, left}, return_when=asyncio.FIRST_COMPLETED)
            finally:
                left.cancel()
                stopped = not work.done()
                if stopped:  # the client left (or the server stops): the handler stops its computation
                    work.cancel()
                    with contextlib.suppress(asyncio.CancelledError):
                        await work
            if stopped:
                message = "The client closed the connection before the answer; the computation was stopped."
                return error_response(ErrorCode.CLIENT_DISCONNECTED, message)
            return work.result()

        return run


def service_router() -> APIRouter:
    """A router of the service's routes (their class :class:`CancelOnDisconnect`)."""
    return APIRouter(route_class=CancelOnDisconnect)
