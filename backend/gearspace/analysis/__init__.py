"""Dynamics of the numeric model: vibration modes, frequency responses, time responses and shifts.

Pure numpy and scipy on the matrices of :func:`gearspace.build_model` (docs/dynamics.md). The functions take a
:class:`LinearModel` and give values (dataclasses of arrays); the model computes its modes and DC gains once and
every analysis of it reuses them:

>>> import gearspace
>>> from gearspace import analysis
>>> lm = analysis.linear_model(gearspace.build_model(gearspace.example("paper_fig3"), symbolic=False))
>>> [(m.kind, round(m.frequency_hz, 2), m.dominant) for m in lm.modes()][-1]
('oscillating', 8.04, ('w1', 'fs'))
>>> len(analysis.frequency_response(lm, points=200).pairs)
9

The JSON answer of ``POST /api/v1/analysis`` (option dicts in, JSON-ready data out) is the service's request
adapter, :func:`gearspace.api.analysis_request.analyze_request` (``gearspace.analysis.analyze`` before issue 17).

Names before issue 17, still working: ``Mode`` (:class:`VibrationMode`), ``modes(lm)`` (``lm.modes()``, as a list)
and ``dc_gains(lm)`` (``lm.dc_gains()``, a copy). What changed: :func:`frequency_response` and
:func:`time_response` no longer take the modes and the DC gains (``modes``, ``dc``, ``dc_gain``): they read them
from the model; :func:`simulate_shift` also takes a :class:`LinearModel` and its ``t_end`` is optional.
"""

from __future__ import annotations

from .diagnostics import mode_warnings, time_grid_warnings
from .eigen import Mode, VibrationMode
from .frequency import FrequencyResponse, Pair, frequency_response
from .gear_modes import GearMode, GearModes, GearModesAnalysis, gear_modes
from .linear import AnalysisError, LinearModel, dc_gains, linear_model, modes
from .shift import ShiftSimulation, simulate_shift
from .slip import SlipShiftSimulation, simulate_slip_shift
from .time import Signal, TimeResponse, default_horizon, points_to_draw, time_response

__all__ = [
    "AnalysisError",
    "FrequencyResponse",
    "GearMode",
    "GearModes",
    "GearModesAnalysis",
    "LinearModel",
    "Mode",
    "Pair",
    "ShiftSimulation",
    "Signal",
    "SlipShiftSimulation",
    "TimeResponse",
    "VibrationMode",
    "dc_gains",
    "default_horizon",
    "frequency_response",
    "gear_modes",
    "linear_model",
    "mode_warnings",
    "modes",
    "points_to_draw",
    "simulate_shift",
    "simulate_slip_shift",
    "time_grid_warnings",
    "time_response",
]
