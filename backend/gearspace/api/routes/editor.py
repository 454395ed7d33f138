"""The editor's files: its page at ``/`` and the rest of its build beside the API."""

from __future__ import annotations

from collections.abc import Awaitable, Callable
from pathlib import Path
from typing import Any

from fastapi import FastAPI, Response
from fastapi.responses import FileResponse, HTMLResponse
from fastapi.staticfiles import StaticFiles


def mount_editor(app: FastAPI, editor_dir: Path) -> None:
    """Serve the built editor of ``editor_dir`` at / and its files beside it.

    There is no catch-all route, which would shadow the API's own 404 and 405 answers.
    """
    index = editor_dir / "index.html"
    if not index.is_file():

        @app.get("/", include_in_schema=False)
        async def no_editor() -> HTMLResponse:
            return HTMLResponse(
                "<!doctype html><title>Gearspace</title><h1>Gearspace</h1><p>The editor is not built here "
                '(<code>make run</code> builds it). The API is at <a href="/docs">/docs</a>.</p>'
            )

        return

    @app.get("/", include_in_schema=False)
    async def editor() -> FileResponse:
        return FileResponse(index, headers={"Cache-Control": "no-cache"})

    for entry in sorted(editor_dir.iterdir()):
        if entry.name == "index.html" or entry.name.startswith("."):
            continue
        if entry.is_dir():
            files = ImmutableFiles(directory=entry) if entry.name == "assets" else StaticFiles(directory=entry)
            app.mount(f"/{entry.name}", files, name=f"editor-{entry.name}")
        else:
            app.add_api_route(f"/{entry.name}", file_endpoint(entry), methods=["GET"], include_in_schema=False)


class ImmutableFiles(StaticFiles):
    """The build's assets/, served as immutable.

    Vite puts a hash of each file's content in its name, so a name never changes content and browsers may keep it
    for a year without asking again.
    """

    def file_response(self, *args: Any, **kwargs: Any) -> Response:
        """Starlette's file answer, marked immutable for a year."""
        response = super().file_response(*args, **kwargs)
        if response.status_code == 200:
            response.headers["Cache-Control"] = "public, max-age=31536000, immutable"
        return response


def file_endpoint(path: Path) -> Callable[[], Awaitable[FileResponse]]:
    """A route handler that answers with the file at ``path``."""

    async def serve() -> FileResponse:
        return FileResponse(path)

    return serve
