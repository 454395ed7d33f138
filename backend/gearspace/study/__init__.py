"""Parameter studies: sweeps of a drivetrain's parameters, evaluated in batch (docs/studies.md).

Above the engine and the analysis: a study may import ``gearspace.core``, ``gearspace.analysis`` and
``gearspace.transmission``; nothing below imports it.
"""

from __future__ import annotations

from .derivatives import ModelDerivatives, model_at, model_derivatives, topology_with_values
from .parameters import (
    DESIGNS,
    MAX_POINTS,
    SCALES,
    Parameter,
    StudyError,
    check_parameters,
    design_points,
    grid_shape,
    number_of_points,
    parameters_from,
)
from .sensitivity import (
    DCGainSensitivities,
    EigenvalueSensitivities,
    ModeSensitivity,
    dc_gain_sensitivities,
    eigenvalue_sensitivities,
)
from .sobol import SobolIndices, SobolOutput, sobol_analysis, sobol_indices
from .study import DEFAULT_CHUNK_SIZE, Study, StudyResult, study

__all__ = [
    "DEFAULT_CHUNK_SIZE",
    "DESIGNS",
    "MAX_POINTS",
    "SCALES",
    "DCGainSensitivities",
    "EigenvalueSensitivities",
    "ModeSensitivity",
    "ModelDerivatives",
    "Parameter",
    "SobolIndices",
    "SobolOutput",
    "Study",
    "StudyError",
    "StudyResult",
    "check_parameters",
    "dc_gain_sensitivities",
    "design_points",
    "eigenvalue_sensitivities",
    "grid_shape",
    "model_at",
    "model_derivatives",
    "number_of_points",
    "parameters_from",
    "sobol_analysis",
    "sobol_indices",
    "study",
    "topology_with_values",
]
