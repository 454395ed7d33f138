"""The service's routes, one module per group; :data:`api_router` holds them all, in the order of the spec."""

from __future__ import annotations

from ..routing import service_router
from . import analysis, examples, export, model, shift_table, validate

api_router = service_router()
api_router.include_router(validate.router)
api_router.include_router(model.router)
api_router.include_router(shift_table.router)
api_router.include_router(export.router)
api_router.include_router(analysis.router)
api_router.include_router(examples.router)

__all__ = ["api_router"]
