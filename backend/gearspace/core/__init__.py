"""The Gearspace engine: pure computation (sympy, python-flint, numpy).

It has no web framework, no I/O but reading a document's file, and no child process. The packages above it
build on it, and it uses none of them: the file formats and the C compiler of an FMU are :mod:`gearspace.export`,
which registers what ``Model.export`` and ``Model.to_control`` call in
:mod:`gearspace.core.exporters`; the analyses and the service are above it too.
"""

from .assembly import Input, Output, State
from .build import build_model, load, validate
from .diagnostics import Code, Diagnostic, Severity, TopologyError
from .matrix import LabeledMatrix
from .migrate import migrate
from .model import MATRIX_NAMES, Model
from .topology import (
    SCHEMA_VERSION,
    Clutch,
    Component,
    FlexibleShaft,
    Ground,
    Parameter,
    PlanetaryGear,
    RigidShaft,
    ShiftMode,
    ShiftTable,
    SpeedSensor,
    SpurGear,
    Topology,
    TorqueInput,
    TorsionSensor,
    with_engagement,
)

__all__ = [
    "MATRIX_NAMES",
    "SCHEMA_VERSION",
    "Clutch",
    "Code",
    "Component",
    "Diagnostic",
    "FlexibleShaft",
    "Ground",
    "Input",
    "LabeledMatrix",
    "Model",
    "Output",
    "Parameter",
    "PlanetaryGear",
    "RigidShaft",
    "Severity",
    "ShiftMode",
    "ShiftTable",
    "SpeedSensor",
    "SpurGear",
    "State",
    "Topology",
    "TopologyError",
    "TorqueInput",
    "TorsionSensor",
    "build_model",
    "load",
    "migrate",
    "validate",
    "with_engagement",
]
