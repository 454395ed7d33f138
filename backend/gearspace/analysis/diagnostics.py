"""Warnings of the dynamic analysis: a model that grows or does not damp, samples too far apart for its modes."""

from __future__ import annotations

import numpy as np

from ..core import Code, Diagnostic
from ..core.diagnostics import warning
from .eigen import eigenvalue_tolerance
from .linear import Array, LinearModel
from .time import SAMPLES_PER_PERIOD


def mode_warnings(linear: LinearModel) -> list[Diagnostic]:
    """Warn of what the model's modes make of every response of it.

    Parameters
    ----------
    linear : LinearModel

    Returns
    -------
    list of Diagnostic
        ``unstable_model`` when a mode grows (no document of passive components gives one; a model changed by
        hand does), ``undamped_modes`` when oscillating modes have no damping (their peaks are infinite).
    """
    found = linear.modes()
    out: list[Diagnostic] = []
    if not found:
        return out
    tol = eigenvalue_tolerance(np.array([m.eigenvalue for m in found]))
    growing = [m for m in found if m.kind != "rigid" and m.eigenvalue.real > tol]
    if growing:
        listed = ", ".join(f"{m.frequency_hz:.4g} Hz" for m in growing[:5])
        out.append(
            warning(
                Code.UNSTABLE_MODEL,
                f"The model is unstable: {len(growing)} mode(s) grow ({listed}); time responses grow without bound "
                "(a negative damping or stiffness?).",
                [s for m in growing for s in m.dominant],
            )
        )
    undamped = [m for m in found if m.kind == "oscillating" and abs(m.eigenvalue.real) <= tol]
    if undamped:
        listed = ", ".join(f"{m.frequency_hz:.4g} Hz" for m in undamped[:5])
        out.append(
            warning(
                Code.UNDAMPED_MODES,
                f"{len(undamped)} mode(s) have no damping ({listed}): they oscillate for ever and the frequency "
                "response is infinite at their frequency (give a damping to a shaft that moves in them).",
                sorted({s for m in undamped for s in m.dominant}),
            )
        )
    return out


def time_grid_warnings(linear: LinearModel, t: Array, what: str) -> list[Diagnostic]:
    """Warn (``coarse_time_grid``) when samples are too far apart to draw the model's fastest mode.

    Parameters
    ----------
    linear : LinearModel
        Whose (kept) modes set the fastest oscillation.
    t : ndarray
        The sample times of a response.
    what : str
        The response, for the message (e.g. "the time response").

    Returns
    -------
    list of Diagnostic
        Empty, or the warning (fewer than :data:`~gearspace.analysis.time.SAMPLES_PER_PERIOD` samples per period).
    """
    fastest = max((m.frequency_hz for m in linear.modes() if m.kind == "oscillating"), default=0.0)
    step = float(np.max(np.diff(t))) if len(t) > 1 else 0.0
    if fastest <= 0 or step <= 0 or step * fastest * SAMPLES_PER_PERIOD <= 1 + 1e-9:
        return []
    return [
        warning(
            Code.COARSE_TIME_GRID,
            f"The samples of {what} are {step:.3g} s apart, too far to draw the fastest mode ({fastest:.4g} Hz, "
            f"{1 / fastest:.3g} s per period): the values at the samples are exact, the curve between them is not. "
            f"Use at least {int(np.ceil(SAMPLES_PER_PERIOD * fastest * (t[-1] - t[0]))) + 1} points, or a shorter horizon.",
        )
    ]
