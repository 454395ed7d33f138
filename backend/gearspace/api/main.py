"""The app factory: :func:`create_app` puts the service together from its settings.

The parts, each in its own module: the computations (cache, worker pool, single flight; ``computations.py``) and
the kinds of job the workers run (``jobs.py``), the dependencies of the routes (``deps.py``), the routes by group
(``routes/``), the middleware (``middleware.py``), the error answers (``errors.py``, ``error_handlers.py``) and what
the OpenAPI spec adds (``openapi.py``).
"""

from __future__ import annotations

from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from fastapi import FastAPI

from gearspace.version import __version__

from .computations import Computations
from .error_handlers import add_error_handlers
from .middleware import add_middleware
from .openapi import install_openapi
from .presets import Presets
from .routes import api_router
from .routes.editor import mount_editor
from .routing import CancelOnDisconnect
from .settings import Settings

DESCRIPTION = (
    "Validate drivetrain topologies and compute their state-space models (coordinate partitioning: "
    "the generalized coordinates are real shaft speeds and torsions). Documents follow the topology "
    "schema at `GET /api/v1/schema`; examples at `GET /api/v1/presets`. Every error body has a stable "
    "`code` (schema `ErrorCode`: every code the service answers), a `message` and the `request_id` (the "
    "response's `X-Request-ID`); diagnostics have the codes of schema `Code`."
)


def create_app(settings: Settings | None = None) -> FastAPI:
    """The service as an ASGI app.

    Parameters
    ----------
    settings
        Its limits and places (default: from the ``GEARSPACE_*`` environment).

    Returns
    -------
    FastAPI
        The app; its lifespan starts and stops the worker processes. ``app.state`` holds ``settings``, ``presets``,
        ``computations`` and, for short, the computations' ``cache`` and ``pool``.
    """
    settings = settings or Settings()
    presets = Presets(settings.schema_dir)
    computations = Computations(settings, warm_up=presets.documents.get("paper_fig3"))

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        await computations.start()
        try:
            yield
        finally:
            await computations.close()

    app = FastAPI(
        title="Gearspace",
        version=__version__,
        summary="From a drivetrain topology to its equations of motion.",
        description=DESCRIPTION,
        lifespan=lifespan,
    )
    app.router.route_class = CancelOnDisconnect  # the editor's routes too: a client that leaves stops its computation
    app.state.settings, app.state.presets, app.state.computations = settings, presets, computations
    app.state.cache, app.state.pool = computations.cache, computations.pool
    add_middleware(app, settings)
    add_error_handlers(app)
    app.include_router(api_router)
    mount_editor(app, settings.editor_dir)
    install_openapi(app, presets)
    return app
