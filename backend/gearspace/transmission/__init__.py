"""Transmission analysis: the gears of a shift table, their exact ratios, torques, steps and spread.

For each gear (a row of the shift table: which shift elements are engaged) its exact ratio, speeds, slip speeds
and element torques; over the table the steps between consecutive forward gears and the spread.

Above the engine: it builds on :mod:`gearspace.core` (the constraint rows of :mod:`~gearspace.core.assembly`,
the one reduction of :mod:`~gearspace.core.reduction` over ``QQ`` and ``QQ(teeth)``), which imports nothing of
it. A row of the shift table is a *gear*; the vibration modes of the dynamics (:mod:`gearspace.analysis`) are
the only "modes". The first names of the analysis are kept working and documented as such:
:func:`analyze_modes`, :class:`ModeAnalysis`, :class:`ModeResult`, ``ModeAnalysis.modes``, ``Step.from_mode``
and ``Step.to_mode``. The document keeps its field ``shift_table.modes`` (the saved file format), and the
status values and diagnostic codes are unchanged.

Modules: :mod:`.results` (what it answers), :mod:`.kinematics` (a gear's rows and J_x in one field),
:mod:`.torques` (the static balance), :mod:`.gears` (one gear), :mod:`.steps` (steps and spread),
:mod:`.analyze` (the entry).

Examples
--------
>>> import gearspace
>>> analysis = gearspace.analyze_shift_table(gearspace.example("eight_speed_automatic"))
>>> [(g.name, g.status, str(g.ratio.exact)) for g in analysis.gears][:2]
[('1', 'gear', '108/23'), ('2', 'gear', '72/23')]
"""

from ..core.topology import with_engagement
from .analyze import AS_DRAWN, MAX_SHIFT_ELEMENTS_ENUMERATED, analyze_modes, analyze_shift_table
from .results import (
    STATUS_WORDS,
    GearResult,
    ModeAnalysis,
    ModeResult,
    Quantity,
    ShiftTableAnalysis,
    SpeedRelation,
    Step,
)

__all__ = [
    "AS_DRAWN",
    "MAX_SHIFT_ELEMENTS_ENUMERATED",
    "STATUS_WORDS",
    "GearResult",
    "ModeAnalysis",
    "ModeResult",
    "Quantity",
    "ShiftTableAnalysis",
    "SpeedRelation",
    "Step",
    "analyze_modes",
    "analyze_shift_table",
    "with_engagement",
]
