"""A model as a file for the tool used next.

The formats: a python-control script, a MATLAB/GNU Octave script, JSON, an FMU, a Modelica package and a LaTeX
document. The registry of the formats (:data:`FORMATS`: each one's media type, file extension and writer, one module per
format) and :func:`export`, which writes a model in one of them. :meth:`Model.export <gearspace.Model.export>`,
the command line (``gearspace export FILE --format F``) and the service (``POST /api/v1/export?format=F``) all call
it; :func:`to_control` is :meth:`Model.to_control <gearspace.Model.to_control>`.

This package sits above the engine (:mod:`gearspace.core`), which imports nothing from it: on import it registers
:func:`export` and :func:`to_control` in :mod:`gearspace.core.exporters`, the small registry that ``Model.export``
and ``Model.to_control`` call (``import gearspace`` imports this package). What the formats share is written once
in :mod:`gearspace.export.common`; why an export fails is one class each in :mod:`gearspace.export.errors`.

Adding a format: a module with a function ``model -> str`` (or ``bytes`` for a binary file), and a line in
:data:`FORMATS` (and in :data:`ExportFormat`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal, cast

from gearspace.core import exporters

from . import fmu, json_model, latex, matlab, modelica, python_control
from .common import stem
from .errors import (
    CompileFailed,
    CompilerTimedOut,
    CompilerUnavailable,
    ExportError,
    MissingValues,
    NotRepresentable,
)
from .python_control import to_control

if TYPE_CHECKING:
    from gearspace.core.model import Model

ExportFormat = Literal["python-control", "matlab", "json", "fmu", "modelica", "latex"]


@dataclass(frozen=True)
class Format:
    """An export format: how its file is written and served.

    Attributes
    ----------
    media_type : str
        The file's media type (``text/x-matlab``), as the service answers it.
    extension : str
        The file name's extension, with its dot (``.m``).
    write : callable
        ``write(model)``: the file's text, or its bytes for a binary format.
    """

    media_type: str
    extension: str
    write: Callable[[Model], str | bytes]


FORMATS: dict[ExportFormat, Format] = {
    "python-control": Format("text/x-python", ".py", python_control.script),
    "matlab": Format("text/x-matlab", ".m", matlab.script),
    "json": Format("application/json", ".json", json_model.text),
    "fmu": Format("application/octet-stream", ".fmu", fmu.fmu),
    "modelica": Format("text/x-modelica", ".mo", modelica.package),
    "latex": Format("application/x-tex", ".tex", latex.document),
}
EXPORT_FORMATS: tuple[ExportFormat, ...] = tuple(FORMATS)
MEDIA_TYPES: dict[ExportFormat, str] = {name: f.media_type for name, f in FORMATS.items()}
EXTENSIONS: dict[ExportFormat, str] = {name: f.extension for name, f in FORMATS.items()}


@dataclass(frozen=True)
class Export:
    """An exported model: the file and what to serve it as.

    Attributes
    ----------
    format : ExportFormat
        The format's name (``"matlab"``).
    text : str
        The file's text; empty for a binary format (``fmu``).
    media_type : str
        The file's media type.
    file_name : str
        From the document's name (or ``model``), with the format's extension.
    data : bytes or None
        A binary format's file; None for a text format. :attr:`content` is the file's bytes for every format.
    """

    format: ExportFormat
    text: str
    media_type: str
    file_name: str
    data: bytes | None = None

    @property
    def binary(self) -> bool:
        """Whether the file is bytes (``data``), not text."""
        return self.data is not None

    @property
    def content(self) -> bytes:
        """The file's bytes: ``data``, or ``text`` in UTF-8."""
        return self.data if self.data is not None else self.text.encode("utf-8")


def export(model: Model, format: ExportFormat) -> Export:
    """The model as a file of ``format``.

    Parameters
    ----------
    model : Model
        From :func:`~gearspace.build_model`.
    format : {"python-control", "matlab", "json", "fmu", "modelica", "latex"}
        ``python-control``: a Python script building ``control.ss(A, B, C, D, states=..., inputs=...,
        outputs=..., name=...)`` into ``sys_model`` (with symbols: through ``build(**parameters)``); see
        :mod:`gearspace.export.python_control`. ``matlab``: an ``.m`` script for MATLAB (Control System Toolbox)
        and GNU Octave (control package, loaded by the script) building ``ss(A, B, C, D, 'StateName', ...)`` into
        ``sys_model`` (with symbols: the parameters are variables at its top); see :mod:`gearspace.export.matlab`.
        ``json``: the service's model answer, ``model.to_dict(format="dense")``, exactly; see
        :mod:`gearspace.export.json_model`. ``fmu``: an FMI 2.0 Model Exchange FMU (a zip, in ``data``), compiled
        with the machine's C compiler, its parameters the document's symbols; see :mod:`gearspace.export.fmu`.
        ``modelica``: a Modelica package (MSL 4.0) with the drivetrain rebuilt from
        ``Modelica.Mechanics.Rotational`` components and the linear model as a ``StateSpace`` block; see
        :mod:`gearspace.export.modelica`. ``latex``: a standalone LaTeX document with the parameters, the
        coordinates and every matrix in the compact symbolic form; see :mod:`gearspace.export.latex`.

    Returns
    -------
    Export
        ``format``, ``text``, ``media_type`` and ``file_name``.

    Raises
    ------
    ValueError
        For an unknown format (the message names the known ones).
    MissingValues
        A :class:`ValueError`: for a script, an FMU or a Modelica package of a model with symbols without a value
        (it names them: a script must run). A model built with ``symbolic=False`` is written as numbers (no
        ``build``); one built with ``numeric=False`` from its symbolic entries.
    NotRepresentable
        A :class:`ValueError`: ``modelica`` only, for a numeric entry that is not finite.
    CompilerUnavailable, CompilerTimedOut, CompileFailed
        ``fmu`` only: the machine has no C compiler, the compiler ran past its time, or it rejected the C (a bug).

    Examples
    --------
    >>> import gearspace
    >>> model = gearspace.build_model(gearspace.example("paper_fig3"))
    >>> out = export(model, "matlab")
    >>> out.file_name, out.media_type
    ('paper_fig_3_conventional_drivetrain_with_differential.m', 'text/x-matlab')
    >>> "sys_model = ss(A, B, C, D" in out.text
    True
    """
    spec = FORMATS.get(format)
    if spec is None:
        raise ValueError(f"Unknown export format {format!r}; the formats are {', '.join(EXPORT_FORMATS)}.")
    file_name = stem(model.topology.name) + spec.extension
    written = spec.write(model)
    if isinstance(written, bytes):
        return Export(format, "", spec.media_type, file_name, data=written)
    return Export(format, written, spec.media_type, file_name)


def _export_by_name(model: Any, format: str) -> Export:
    return export(model, cast(ExportFormat, format))  # an unknown name: export says so


exporters.register(export=_export_by_name, to_control=to_control)  # what Model.export and Model.to_control call

__all__ = [
    "EXPORT_FORMATS",
    "EXTENSIONS",
    "FORMATS",
    "MEDIA_TYPES",
    "CompileFailed",
    "CompilerTimedOut",
    "CompilerUnavailable",
    "Export",
    "ExportError",
    "ExportFormat",
    "Format",
    "MissingValues",
    "NotRepresentable",
    "export",
    "stem",
    "to_control",
]
