"""Diagnostics: what is wrong (or worth knowing) about a topology, in words a non-expert reads.

Every diagnostic has a stable machine-readable ``code`` (clients switch on it), a ``message``
for people, the ids of the ``components`` involved (the editor outlines them) and a JSON
pointer ``path`` into the document (``""`` is the whole document).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from enum import StrEnum
from typing import Any


class Severity(StrEnum):
    """How much a diagnostic matters: an error stops the computation, a warning does not."""

    ERROR = "error"  # stops the computation
    WARNING = "warning"  # the model is computed, but look here


class Code(StrEnum):
    """Stable diagnostic codes. Never rename one: clients depend on them."""

    # Document structure
    INVALID_JSON = "invalid_json"
    INVALID_DOCUMENT = "invalid_document"
    TOO_MANY_PROBLEMS = "too_many_problems"  # the list of problems was cut
    TOO_MANY_COMPONENTS = "too_many_components"  # past the service's GEARSPACE_MAX_COMPONENTS (service only)
    UNSUPPORTED_SCHEMA_VERSION = "unsupported_schema_version"
    MISSING_FIELD = "missing_field"
    UNKNOWN_FIELD = "unknown_field"
    INVALID_FIELD = "invalid_field"
    INVALID_ID = "invalid_id"
    DUPLICATE_ID = "duplicate_id"
    UNKNOWN_COMPONENT_TYPE = "unknown_component_type"
    # Ports and wiring
    MISSING_PORT = "missing_port"
    INVALID_PORT = "invalid_port"
    UNKNOWN_SHAFT = "unknown_shaft"
    NOT_A_RIGID_SHAFT = "not_a_rigid_shaft"
    NOT_A_FLEXIBLE_SHAFT = "not_a_flexible_shaft"
    SAME_SHAFT_TWICE = "same_shaft_twice"
    PLANET_COUNT_MISMATCH = "planet_count_mismatch"
    UNCONNECTED_COMPONENT = "unconnected_component"
    # Parameters
    MISSING_PARAMETER = "missing_parameter"
    INVALID_PARAMETER = "invalid_parameter"
    INVALID_SYMBOL_NAME = "invalid_symbol_name"  # not the schema's pattern, or a Python keyword (lambda, None, ...)
    NEGATIVE_PARAMETER = "negative_parameter"
    NONPOSITIVE_STIFFNESS = "nonpositive_stiffness"
    INVALID_TEETH_COUNT = "invalid_teeth_count"
    PARAMETER_TOO_LARGE = "parameter_too_large"
    CONFLICTING_SYMBOL_VALUES = "conflicting_symbol_values"
    # State priority
    UNKNOWN_STATE = "unknown_state"
    NOT_A_STATE = "not_a_state"
    DUPLICATE_STATE = "duplicate_state"
    # Shift table (the transmission analysis)
    INVALID_SHIFT_TABLE = "invalid_shift_table"
    UNKNOWN_CLUTCH = "unknown_clutch"
    NOT_A_CLUTCH = "not_a_clutch"
    DUPLICATE_MODE = "duplicate_mode"
    TOO_MANY_MODES = "too_many_modes"  # more clutches than analyze_shift_table enumerates
    # Layout (editor only)
    INVALID_LAYOUT = "invalid_layout"
    # Model (found while computing)
    SINGULAR_MASS_MATRIX = "singular_mass_matrix"
    # Warnings
    REDUNDANT_CONSTRAINT = "redundant_constraint"
    LOCKED_SHAFTS = "locked_shafts"
    FULLY_LOCKED = "fully_locked"
    PLANETARY_TEETH_MISMATCH = "planetary_teeth_mismatch"
    MISSING_VALUES = "missing_values"
    VALUE_DEPENDENT_STRUCTURE = "value_dependent_structure"
    INEFFECTIVE_PLANETARY = "ineffective_planetary"
    INDETERMINATE_TORQUES = "indeterminate_torques"  # a mode's element torques are not unique
    # Warnings of the dynamic analysis (/analysis)
    UNSTABLE_MODEL = "unstable_model"
    UNDAMPED_MODES = "undamped_modes"
    COARSE_TIME_GRID = "coarse_time_grid"
    CLUTCH_NOT_LOCKED = "clutch_not_locked"  # a slip-phase shift's on-coming element did not lock before the end
    CLUTCH_SLIPS_AFTER_LOCK = "clutch_slips_after_lock"  # after its lock it must carry more than its torque capacity
    CHECKS_INCOMPLETE = "checks_incomplete"  # /validate could not finish its computed checks (service only)


@dataclass(frozen=True)
class Diagnostic:
    """One finding about a topology: an error that stops the computation, or a warning.

    Attributes
    ----------
    code : Code
        The stable, machine-readable kind of finding.
    severity : Severity
        Error or warning.
    message : str
        What is wrong and what to do, for people.
    components : tuple of str
        The ids of the components involved (the editor outlines them).
    path : str
        A JSON pointer into the document (``""``: the whole document).
    """

    code: Code
    severity: Severity
    message: str
    components: tuple[str, ...] = ()
    path: str = ""

    @property
    def is_error(self) -> bool:
        """Whether the diagnostic is an error."""
        return self.severity is Severity.ERROR

    def to_dict(self) -> dict[str, object]:
        """The diagnostic as JSON, the way the service answers it."""
        return {
            "code": self.code.value,
            "severity": self.severity.value,
            "message": self.message,
            "components": list(self.components),
            "path": self.path,
        }


def error(code: Code, message: str, components: Iterable[str] = (), path: str = "") -> Diagnostic:
    """An error diagnostic (the fields as in :class:`Diagnostic`)."""
    return Diagnostic(code, Severity.ERROR, message, tuple(components), path)


def warning(code: Code, message: str, components: Iterable[str] = (), path: str = "") -> Diagnostic:
    """A warning diagnostic (the fields as in :class:`Diagnostic`)."""
    return Diagnostic(code, Severity.WARNING, message, tuple(components), path)


def pointer(*parts: str | int) -> str:
    """A JSON pointer (RFC 6901) from path parts."""
    texts = [str(p) for p in parts]
    joined = "".join(texts)
    if "~" in joined or "/" in joined:  # rare (an id with a slash): escape part by part
        return "".join("/" + t.replace("~", "~0").replace("/", "~1") for t in texts)
    return "/" + "/".join(texts) if texts else ""


class TopologyError(ValueError):
    """Raised when a topology cannot be turned into a model; carries every diagnostic found.

    A :class:`ValueError` (the document's value is wrong), so ``except ValueError`` catches it
    too. It pickles with its diagnostics, so it reaches the parent process intact from a
    :class:`~concurrent.futures.ProcessPoolExecutor` or joblib worker.

    Parameters
    ----------
    diagnostics : iterable of Diagnostic
        Everything found: the errors that stop the computation and any warnings.

    Attributes
    ----------
    diagnostics : tuple of Diagnostic
        Every diagnostic, in the order found.
    errors : list of Diagnostic
        The diagnostics of severity ``error``.

    Examples
    --------
    >>> import pickle
    >>> import gearspace
    >>> try:
    ...     gearspace.load({"schema_version": 1, "components": [{"id": "s", "type": "rigid_shaft"}]})
    ... except gearspace.TopologyError as exc:
    ...     caught = exc
    >>> [d.code.value for d in caught.errors]
    ['missing_parameter', 'missing_parameter']
    >>> print(caught)
    invalid topology:
      missing_parameter: 's' needs a value for its inertia.
      missing_parameter: 's' needs a value for its damping.
    >>> isinstance(caught, ValueError), pickle.loads(pickle.dumps(caught)).diagnostics == caught.diagnostics
    (True, True)
    """

    diagnostics: tuple[Diagnostic, ...]

    def __init__(self, diagnostics: Iterable[Diagnostic] = ()) -> None:
        self.diagnostics = tuple(diagnostics)
        super().__init__(self.__str__())

    def __reduce__(self) -> tuple[Any, ...]:
        # BaseException pickles ``args`` (the message) and calls the class with them again; this
        # class is built from its diagnostics instead. The state keeps notes (add_note) and the like.
        return (type(self), (self.diagnostics,), self.__dict__)

    @property
    def errors(self) -> list[Diagnostic]:
        """The diagnostics of severity ``error``."""
        return [d for d in self.diagnostics if d.is_error]

    def __str__(self) -> str:
        lines = [f"{d.code.value}: {d.message}" for d in self.errors]
        return "invalid topology:\n  " + "\n  ".join(lines) if lines else "invalid topology"


def quote_ids(ids: Iterable[str]) -> str:
    """'a', 'a and b', 'a, b and c' with each id in quotes, for messages."""
    quoted = [f"'{i}'" for i in ids]
    if len(quoted) <= 1:
        return "".join(quoted)
    return ", ".join(quoted[:-1]) + " and " + quoted[-1]
