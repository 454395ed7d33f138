"""The one version number of Gearspace.

``gearspace.__version__`` re-exports it, the package metadata reads it (``backend/pyproject.toml``), the OpenAPI
spec and the exported files name it. A module of its own, importing nothing, so that every layer can read it
without importing the package above it.
"""

__version__ = "0.1.0"
