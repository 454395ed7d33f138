"""The registry of file formats that ``Model.export`` and ``Model.to_control`` call.

:meth:`Model.export <gearspace.Model.export>` and :meth:`Model.to_control <gearspace.Model.to_control>`
look up what the package of file formats, :mod:`gearspace.export`, registers here as it loads.

The engine writes no file format itself, and uses nothing of the packages above it (not even inside a function),
so that the layers have no circle: the package of formats uses the engine, and as it loads it registers its
``export`` and ``to_control`` here with :func:`register`. The package ``gearspace`` loads the formats, and loading
``gearspace.core`` runs the parent package's ``__init__`` first, so the formats are always there for a user; a
program that somehow has the engine without them gets a :class:`RuntimeError` saying what to load.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Protocol


class ExportedFile(Protocol):
    """A model written as a file (:class:`gearspace.export.Export` is the one implementation)."""

    @property
    def format(self) -> str:
        """The format's name (one of :data:`gearspace.export.EXPORT_FORMATS`)."""

    @property
    def text(self) -> str:
        """The file's text (empty for a binary format)."""

    @property
    def media_type(self) -> str:
        """The file's media type (``text/x-python``, ...)."""

    @property
    def file_name(self) -> str:
        """A file name: from the document's name (or ``model``) with the format's extension."""

    @property
    def data(self) -> bytes | None:
        """The file's bytes for a binary format (``fmu``), else None."""

    @property
    def binary(self) -> bool:
        """Whether the file is bytes (``data``), not text."""

    @property
    def content(self) -> bytes:
        """The file's bytes, for every format."""


Exporter = Callable[[Any, str], ExportedFile]
"""``export(model, format)``: the model as a file of that format."""
ControlConverter = Callable[[Any], Any]
"""``to_control(model)``: the numeric model as a python-control ``StateSpace``."""

NOT_REGISTERED = (
    "No export formats are registered: they are in the package gearspace.export, which registers them when it is "
    "imported (import gearspace does so)."
)

REGISTERED: dict[str, Any] = {}
"""``"export"`` and ``"to_control"``: the functions :func:`register` was given (empty until gearspace.export is
imported)."""


def register(*, export: Exporter, to_control: ControlConverter) -> None:
    """Make ``export`` and ``to_control`` what :meth:`Model.export` and :meth:`Model.to_control` call.

    Parameters
    ----------
    export : callable
        ``export(model, format)``, returning the file (an :class:`ExportedFile`).
    to_control : callable
        ``to_control(model)``, returning a ``control.StateSpace``.
    """
    REGISTERED["export"] = export
    REGISTERED["to_control"] = to_control


def export_model(model: Any, format: str) -> ExportedFile:
    """The model as a file of ``format``, by the registered exporter; RuntimeError when none is registered."""
    exporter: Exporter | None = REGISTERED.get("export")
    if exporter is None:
        raise RuntimeError(NOT_REGISTERED)
    return exporter(model, format)


def model_to_control(model: Any) -> Any:
    """The model as a ``control.StateSpace``, by the registered converter; RuntimeError when none is registered."""
    convert: ControlConverter | None = REGISTERED.get("to_control")
    if convert is None:
        raise RuntimeError(NOT_REGISTERED)
    return convert(model)
