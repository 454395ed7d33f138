"""Frequency responses H(j w) = C (j w I - A)^-1 B + D on a grid chosen from the modes of the model."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .linear import AnalysisError, Array, LinearModel

MAX_POINTS = 5000
DEFAULT_POINTS = 500
DEFAULT_BAND_HZ = (0.01, 100.0)  # without a mode to go by (every mode rigid)
CHUNK_BYTES = 32 * 1024 * 1024  # the batched solves work on at most this much at once


@dataclass(frozen=True)
class Pair:
    """The frequency response of one input/output pair.

    Attributes
    ----------
    input, output : str
        The ids of the input and the output.
    response : ndarray
        H(j w) at each frequency of the grid (complex).
    dc_gain : float or None
        H(0); None where the pair has a pole at 0 (or nothing settles).
    """

    input: str
    output: str
    response: np.ndarray  # complex, per frequency
    dc_gain: float | None

    def to_dict(self) -> dict[str, object]:
        """Return the magnitude (dB, null where H is exactly 0) and unwrapped phase (degrees) as JSON-ready data."""
        magnitude = np.abs(self.response)
        with np.errstate(divide="ignore"):
            db = 20 * np.log10(magnitude)
        phase = np.degrees(np.unwrap(np.angle(self.response)))
        zero = magnitude == 0
        return {
            "input": self.input,
            "output": self.output,
            "magnitude_db": [None if z or not np.isfinite(v) else float(v) for v, z in zip(db, zero, strict=True)],
            "phase_deg": [None if z or not np.isfinite(v) else float(v) for v, z in zip(phase, zero, strict=True)],
            "dc_gain": self.dc_gain,
        }


@dataclass(frozen=True)
class FrequencyResponse:
    """Frequency responses of some input/output pairs on one grid.

    Attributes
    ----------
    frequencies_hz : ndarray
        The grid (Hz), increasing.
    resonances_hz : list of float
        The natural frequencies of the oscillating modes within the grid.
    pairs : list of Pair
    """

    frequencies_hz: Array
    resonances_hz: list[float]
    pairs: list[Pair]

    def to_dict(self) -> dict[str, object]:
        """Return the responses as JSON-ready data (docs/dynamics.md, the answer's ``frequency_response``)."""
        return {
            "frequencies_hz": [float(f) for f in self.frequencies_hz],
            "resonances_hz": self.resonances_hz,
            "pairs": [p.to_dict() for p in self.pairs],
        }


def frequency_grid(
    linear: LinearModel, points: int, f_min: float | None = None, f_max: float | None = None
) -> tuple[Array, list[float]]:
    """Choose a log grid from a decade below the lowest mode to a decade above the highest, denser near resonances.

    Parameters
    ----------
    linear : LinearModel
        Whose (kept) modes place the grid.
    points : int
        How many frequencies in all.
    f_min, f_max : float, optional
        The range (Hz); default a decade below the lowest non-rigid mode and above the highest (0.01 to 100 Hz
        when every mode is rigid).

    Returns
    -------
    grid : ndarray
        Increasing frequencies (Hz): the log grid plus, per resonance, points within a few half-power bandwidths
        and the peak itself.
    resonances : list of float
        The natural frequencies of the oscillating modes in the range.

    Raises
    ------
    AnalysisError
        The range is not 0 < f_min < f_max.
    """
    found = linear.modes()
    moving = [m.frequency_hz for m in found if m.kind != "rigid" and m.frequency_hz > 0]
    low = f_min if f_min is not None else (min(moving) / 10 if moving else DEFAULT_BAND_HZ[0])
    high = f_max if f_max is not None else (max(moving) * 10 if moving else DEFAULT_BAND_HZ[1])
    if not (0 < low < high) or not np.isfinite(high):
        raise AnalysisError(f"The frequency range must satisfy 0 < f_min < f_max (got {low:g} to {high:g} Hz).")
    resonances = [m for m in found if m.kind == "oscillating" and low <= m.frequency_hz <= high]
    extra_each = min(24, points // (4 * (len(resonances) + 1))) if resonances else 0
    extras: list[Array] = []
    for m in resonances:
        zeta = max(m.damping_ratio or 0.0, 2e-3)
        lo, hi = max(low, m.frequency_hz * (1 - 3 * zeta)), min(high, m.frequency_hz * (1 + 3 * zeta))
        if hi > lo and extra_each:
            extras.append(np.geomspace(lo, hi, extra_each))
        peak = m.damped_frequency_hz if low <= m.damped_frequency_hz <= high else m.frequency_hz
        extras.append(np.array([peak]))
    dense = np.unique(np.concatenate(extras)) if extras else np.empty(0)
    base = np.logspace(np.log10(low), np.log10(high), max(points - dense.size, 2))
    grid = np.unique(np.concatenate([base, dense]))
    if grid.size > points:  # only with very few points: keep every resonance's own point, thin the rest evenly
        grid = grid[np.unique(np.round(np.linspace(0, grid.size - 1, points)).astype(int))]
    return grid, [m.frequency_hz for m in resonances]


def frequency_response(
    linear: LinearModel,
    pairs: Sequence[tuple[str, str]] | None = None,
    *,
    points: int = DEFAULT_POINTS,
    f_min: float | None = None,
    f_max: float | None = None,
) -> FrequencyResponse:
    """Compute the magnitude and phase of input/output pairs on :func:`frequency_grid`, with their DC gains.

    The grid comes from the model's modes and the DC gains from :meth:`LinearModel.dc_gains`, both computed once
    per model (before issue 17 they were arguments, ``modes`` and ``dc``).

    Parameters
    ----------
    linear : LinearModel
    pairs : sequence of (input id, output id), optional
        Default: every input with every output.
    points : int, default 500
        2 to 5,000 frequencies.
    f_min, f_max : float, optional
        The range in Hz (default: from the modes, see :func:`frequency_grid`).

    Returns
    -------
    FrequencyResponse

    Raises
    ------
    AnalysisError
        An unknown input or output, a number of points or a range out of bounds.

    Examples
    --------
    >>> import gearspace
    >>> from gearspace import analysis
    >>> lm = analysis.linear_model(gearspace.build_model(gearspace.example("paper_fig3"), symbolic=False))
    >>> bode = analysis.frequency_response(lm, [("T_engine", "n_wheel_L")], points=200)
    >>> len(bode.frequencies_hz), [round(f, 2) for f in bode.resonances_hz], round(bode.pairs[0].dc_gain, 4)
    (200, [8.04], -2.8504)
    """
    if not 2 <= points <= MAX_POINTS:
        raise AnalysisError(f"A frequency response has 2 to {MAX_POINTS} points, not {points}.")
    chosen = list(pairs) if pairs is not None else [(u, y) for u in linear.inputs for y in linear.outputs]
    for u, y in chosen:
        if u not in linear.inputs:
            raise AnalysisError(f"'{u}' is not an input of the model (inputs: {', '.join(linear.inputs) or 'none'}).")
        if y not in linear.outputs:
            raise AnalysisError(
                f"'{y}' is not an output of the model (outputs: {', '.join(linear.outputs) or 'none'}; add a sensor)."
            )
    grid, resonances = frequency_grid(linear, points, f_min, f_max)
    H = responses(linear, 2j * np.pi * grid)
    dc = linear.dc_gains()
    out = []
    for u, y in chosen:
        j, i = linear.inputs.index(u), linear.outputs.index(y)
        gain = None if dc is None or not np.isfinite(dc[i, j]) else float(dc[i, j])
        out.append(Pair(u, y, H[:, i, j], gain))
    return FrequencyResponse(grid, resonances, out)


MODAL_ABOVE = 40  # states: above this, H from the eigendecomposition when it is well conditioned
MODAL_CONDITION = 1e8


def responses(linear: LinearModel, s: np.ndarray) -> np.ndarray:
    """H(s) = C (s I - A)^-1 B + D at each complex frequency s.

    Small models: batched LU solves, a chunk of frequencies at a time (n^3 per frequency). Large ones: from the
    model's eigendecomposition A = V diag(lambda) V^-1 (computed once, shared with its modes), H(s) =
    (C V) diag(1 / (s - lambda)) (V^-1 B) + D at n outputs x inputs per frequency, when V is well conditioned
    (else the solves).

    Parameters
    ----------
    linear : LinearModel
    s : ndarray
        Complex frequencies (rad/s), e.g. ``2j * pi * f``.

    Returns
    -------
    ndarray
        Complex, shape (len(s), outputs, inputs).
    """
    n = len(linear.coordinates)
    H = np.empty((len(s), len(linear.outputs), len(linear.inputs)), dtype=complex)
    H[:] = linear.D
    if n == 0 or not linear.inputs or not linear.outputs:
        return H
    if n > MODAL_ABOVE:
        eigenvalues, V = linear.eigendecomposition()
        if np.linalg.cond(V) < MODAL_CONDITION:
            left = linear.C @ V
            right = np.linalg.solve(V, linear.B.astype(complex))
            chunk = max(1, CHUNK_BYTES // (16 * n * max(len(linear.inputs), len(linear.outputs))))
            for start in range(0, len(s), chunk):
                part = s[start : start + chunk]
                with np.errstate(divide="ignore", invalid="ignore"):
                    weights = 1.0 / (part[:, None] - eigenvalues[None, :])
                H[start : start + chunk] += np.einsum("on,fn,ni->foi", left, weights, right)
            return H
    chunk = max(1, CHUNK_BYTES // (16 * n * n))
    identity = np.eye(n)
    for start in range(0, len(s), chunk):
        part = s[start : start + chunk]
        systems = part[:, None, None] * identity - linear.A
        with np.errstate(all="ignore"):
            try:
                solved = np.linalg.solve(systems, np.broadcast_to(linear.B, (len(part), *linear.B.shape)))
            except np.linalg.LinAlgError:  # exactly at an undamped resonance: one frequency at a time
                solved = np.stack([_solve_or_inf(m, linear.B) for m in systems])
        H[start : start + chunk] += linear.C @ solved
    return H


def _solve_or_inf(matrix: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    try:
        return np.linalg.solve(matrix, rhs)
    except np.linalg.LinAlgError:
        return np.full(rhs.shape, np.inf, dtype=complex)
