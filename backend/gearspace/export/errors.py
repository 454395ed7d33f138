"""Why an export failed: one exception class per cause.

The class says whose problem it is, for the caller (the service, the command line) to answer:

* :class:`MissingValues`: parameters without a value, and the format needs numbers (a request problem; the
  service answers 422);
* :class:`NotRepresentable`: a value the format cannot write, such as a non-finite entry in a Modelica package (a
  request problem: 422);
* :class:`CompilerUnavailable`: no C compiler on this machine, for the ``fmu`` export (the server's: 503);
* :class:`CompilerTimedOut`: the C compiler ran past its time (the server's: 503, said as a time-out);
* :class:`CompileFailed`: the generated C did not compile, a bug of Gearspace (500).

All are :class:`ExportError`; the two request problems are also :class:`ValueError` (what they were before
these classes existed).
"""

from __future__ import annotations

from collections.abc import Sequence


class ExportError(Exception):
    """An export could not be written; the subclasses say why."""


class MissingValues(ExportError, ValueError):
    """The format needs the numeric model, and some parameters have no value (``missing`` names them).

    Parameters
    ----------
    message : str
        What the export needs and which parameters lack a value.
    missing : sequence of str
        The symbols without a value.
    """

    def __init__(self, message: str, missing: Sequence[str]) -> None:
        super().__init__(message)
        self.missing = tuple(missing)


class NotRepresentable(ExportError, ValueError):
    """The model has a value the format has no literal for (a non-finite entry in a Modelica package)."""


class CompilerUnavailable(ExportError):
    """No C compiler on this machine (or it cannot be run): it cannot build FMUs."""


class CompilerTimedOut(ExportError):
    """The C compiler did not finish within its time (:data:`gearspace.export.fmu.COMPILE_TIMEOUT`)."""


class CompileFailed(ExportError):
    """The C compiler rejected the generated C: a bug of Gearspace (the message holds the compiler's output)."""
