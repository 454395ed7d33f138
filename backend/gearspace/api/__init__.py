"""The HTTP service.

``gearspace.api:app`` is the ASGI application (built on first access, so that worker processes importing this
package do not build one).
"""

from __future__ import annotations

from typing import Any

from .main import create_app
from .settings import Settings

__all__ = ["Settings", "app", "create_app"]


_app: Any = None


def __getattr__(name: str) -> Any:
    global _app
    if name == "app":
        if _app is None:
            _app = create_app()
        return _app
    raise AttributeError(name)
