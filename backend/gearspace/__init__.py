"""Gearspace: from a drivetrain topology to its equations of motion.

Read a topology document (a dict, or the path of a JSON file), get its state-space model
``q' = A q + B u, y = C q + D u`` symbolically (sympy) and numerically (numpy):

>>> import gearspace
>>> model = gearspace.build_model(gearspace.example("paper_fig3"))
>>> model.coordinates
('w1', 'w4', 'w5', 'fs')
>>> model.A
LabeledMatrix('A', 4x4, rows=['w1', 'w4', 'w5', 'fs'], cols=['w1', 'w4', 'w5', 'fs'])
>>> model.A.symbolic[0, 0]
(-d*z_ip**2 - d_1*z_is**2 - d_2*z_ip**2)/(J_1*z_is**2 + J_2*z_ip**2)
>>> float(model.A.numeric[0, 0])
-2.538865657577007

An invalid document raises :class:`TopologyError` (a :class:`ValueError`) with every
diagnostic:

>>> try:
...     gearspace.build_model(
...         {"schema_version": 1, "components": [{"id": "s", "type": "rigid_shaft", "inertia": -1, "damping": 0}]}
...     )
... except ValueError as exc:
...     print(exc)
invalid topology:
  negative_parameter: The inertia of 's' is -1: it cannot be negative.
"""

# The file formats: importing them registers Model.export and Model.to_control in the engine (core/exporters.py).
from . import export  # noqa: F401
from .core import (
    MATRIX_NAMES,
    SCHEMA_VERSION,
    Clutch,
    Code,
    Component,
    Diagnostic,
    FlexibleShaft,
    Ground,
    Input,
    LabeledMatrix,
    Model,
    Output,
    Parameter,
    PlanetaryGear,
    RigidShaft,
    Severity,
    ShiftMode,
    ShiftTable,
    SpeedSensor,
    SpurGear,
    State,
    Topology,
    TopologyError,
    TorqueInput,
    TorsionSensor,
    build_model,
    load,
    migrate,
    validate,
    with_engagement,
)
from .data import example, examples  # the example documents, shipped inside the package (gearspace/data/)
from .transmission import (  # the shift-table analysis; Mode* and analyze_modes are its first names, kept
    GearResult,
    ModeAnalysis,
    ModeResult,
    Quantity,
    ShiftTableAnalysis,
    SpeedRelation,
    Step,
    analyze_modes,
    analyze_shift_table,
)
from .version import __version__ as __version__  # the one version number (gearspace/version.py)

__all__ = [
    "MATRIX_NAMES",
    "SCHEMA_VERSION",
    "Clutch",
    "Code",
    "Component",
    "Diagnostic",
    "FlexibleShaft",
    "GearResult",
    "Ground",
    "Input",
    "LabeledMatrix",
    "ModeAnalysis",
    "ModeResult",
    "Model",
    "Output",
    "Parameter",
    "PlanetaryGear",
    "Quantity",
    "RigidShaft",
    "Severity",
    "ShiftMode",
    "ShiftTable",
    "ShiftTableAnalysis",
    "SpeedRelation",
    "SpeedSensor",
    "SpurGear",
    "State",
    "Step",
    "Topology",
    "TopologyError",
    "TorqueInput",
    "TorsionSensor",
    "analyze_modes",
    "analyze_shift_table",
    "build_model",
    "example",
    "examples",
    "load",
    "migrate",
    "validate",
    "with_engagement",
]
