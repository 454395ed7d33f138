"""The Gearspace engine: pure computation (sympy, numpy), no web framework, no I/O beyond files."""

from .assembly import Input, Output, State
from .diagnostics import Code, Diagnostic, Severity, TopologyError
from .matrix import LabeledMatrix
from .migrate import migrate
from .model import MATRIX_NAMES, Model, build_model, load, validate
from .topology import (
    SCHEMA_VERSION,
    Clutch,
    Component,
    FlexibleShaft,
    Ground,
    Parameter,
    PlanetaryGear,
    RigidShaft,
    SpeedSensor,
    SpurGear,
    Topology,
    TorqueInput,
    TorsionSensor,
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
]
