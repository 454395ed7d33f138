"""Vibration modes: the eigenvalues of A, their frequencies and damping, and their shapes on every state.

Pure numpy over arrays (not over :class:`~gearspace.analysis.LinearModel`, which calls this module for its
cached :meth:`~gearspace.analysis.LinearModel.modes`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

VibrationModeKind = Literal["oscillating", "real", "rigid"]
DOMINANT_SHARE = 0.5  # a state is dominant in a mode when its amplitude is at least half the largest of its kind
MAX_DOMINANT = 4
MAX_SHAPED_MODES = 100  # only the lowest modes carry their shape (a 1,000-shaft chain: 30 MB of shapes otherwise)


@dataclass(frozen=True)
class VibrationMode:
    """One eigenvalue of A (one per conjugate pair, the one with Im > 0) and its shape x = J_x v.

    ``Mode`` is the same class under its name before issue 17 (kept as an alias).

    Attributes
    ----------
    kind : {"oscillating", "real", "rigid"}
        An oscillating pair, a real (first-order or overdamped) mode, or a rigid-body mode (lambda = 0: a free
        rotation, no restoring torque).
    eigenvalue : complex
        lambda (exactly 0 for a rigid mode, exactly real for a real one, Re exactly 0 for an undamped pair).
    shape : dict of str to complex
        x = J_x v on every state, normalized so that its largest entry is 1 (real, positive); empty past the
        first :data:`MAX_SHAPED_MODES` modes.
    dominant : tuple of str
        The shafts that move most: the speeds of at least half the largest speed amplitude, then the torsions
        of at least half the largest torsion amplitude (speeds and torsions have different units), largest
        first, at most :data:`MAX_DOMINANT` of each.
    """

    kind: VibrationModeKind
    eigenvalue: complex
    shape: dict[str, complex]
    dominant: tuple[str, ...]

    @property
    def frequency_hz(self) -> float:
        """The undamped natural frequency |lambda| / 2 pi."""
        return abs(self.eigenvalue) / (2 * np.pi)

    @property
    def damped_frequency_hz(self) -> float:
        """The damped frequency |Im lambda| / 2 pi."""
        return abs(self.eigenvalue.imag) / (2 * np.pi)

    @property
    def damping_ratio(self) -> float | None:
        """-Re lambda / |lambda|; None for a rigid mode."""
        if self.kind == "rigid":
            return None
        return float(-self.eigenvalue.real / abs(self.eigenvalue))

    @property
    def time_constant_s(self) -> float | None:
        """-1 / Re lambda; None unless the mode decays (Re lambda < 0, not rigid)."""
        return float(-1 / self.eigenvalue.real) if self.eigenvalue.real < 0 and self.kind != "rigid" else None

    def to_dict(self) -> dict[str, object]:
        """Return the mode as JSON-ready data (docs/dynamics.md, the answer's ``modes``)."""
        return {
            "kind": self.kind,
            "eigenvalue": {"re": self.eigenvalue.real, "im": self.eigenvalue.imag},
            "frequency_hz": self.frequency_hz,
            "damped_frequency_hz": self.damped_frequency_hz,
            "damping_ratio": self.damping_ratio,
            "time_constant_s": self.time_constant_s,
            "shape": {k: {"re": v.real, "im": v.imag} for k, v in self.shape.items()},
            "dominant": list(self.dominant),
        }


Mode = VibrationMode  # the name before issue 17, kept for code that imports it


def eigenvalue_tolerance(eigenvalues: NDArray[np.complex128] | Sequence[complex]) -> float:
    """Below this |lambda| (or |Im lambda|) a value is zero: relative to the largest, as LAPACK's error is.

    Parameters
    ----------
    eigenvalues : array_like of complex
        The eigenvalues of A (one of each conjugate pair is enough: the largest modulus is the same).

    Returns
    -------
    float
        ``1e-9 * max(1, max |lambda|)``.
    """
    values = np.asarray(eigenvalues)
    scale = float(np.max(np.abs(values))) if values.size else 1.0
    return 1e-9 * max(scale, 1.0)


RIGID, REAL, OSCILLATING, CONJUGATE = 0, 1, 2, 3  # the codes of classify_eigenvalues


def classify_eigenvalues(
    eigenvalues: NDArray[np.complex128],
) -> tuple[NDArray[np.int8], NDArray[np.complex128], NDArray[np.intp]]:
    """Classify the eigenvalues of one matrix A or of a stack of them, as the modes are listed.

    Per row (one matrix's eigenvalues), with ``tol`` = :func:`eigenvalue_tolerance` of the row: |lambda| <= tol is
    a rigid mode (lambda set to exactly 0); else |Im lambda| <= tol a real one (Im set to 0); else Im < 0 the
    conjugate of a pair (not listed); else an oscillating pair (Re set to 0 when |Re| <= tol: undamped). The
    listed modes are ordered rigid first, then real and oscillating by |lambda|, ties in the order of the
    eigenvalues. :func:`vibration_modes` lists the modes of one A by this; ``gearspace.study`` of many at once.

    Parameters
    ----------
    eigenvalues : ndarray of complex, shape (k,) or (n, k)
        The eigenvalues of one matrix, or of n matrices (``numpy.linalg.eig`` of a stack).

    Returns
    -------
    codes : ndarray of int8, the shape of ``eigenvalues``
        :data:`RIGID`, :data:`REAL`, :data:`OSCILLATING` or :data:`CONJUGATE` (not listed), per eigenvalue.
    values : ndarray of complex
        The eigenvalues as listed (rigid exactly 0, real exactly real, undamped exactly imaginary).
    order : ndarray of intp
        Per row, the indices of the eigenvalues in the order of the list, the conjugates last.
    """
    lam = np.asarray(eigenvalues, dtype=complex)
    if lam.shape[-1] == 0:
        return np.zeros(lam.shape, dtype=np.int8), lam.copy(), np.zeros(lam.shape, dtype=np.intp)
    modulus = np.abs(lam)
    tol = 1e-9 * np.maximum(np.max(modulus, axis=-1, keepdims=True), 1.0)
    rigid = modulus <= tol
    real = ~rigid & (np.abs(lam.imag) <= tol)
    conjugate = ~rigid & ~real & (lam.imag < 0)
    codes = np.full(lam.shape, OSCILLATING, dtype=np.int8)
    codes[real] = REAL
    codes[conjugate] = CONJUGATE
    codes[rigid] = RIGID
    re = np.where(rigid | ((codes == OSCILLATING) & (np.abs(lam.real) <= tol)), 0.0, lam.real)
    im = np.where(rigid | real, 0.0, lam.imag)
    values = np.empty(lam.shape, dtype=complex)
    values.real, values.imag = re, im
    group = np.where(rigid, 0, np.where(conjugate, 2, 1))
    index = np.broadcast_to(np.arange(lam.shape[-1]), lam.shape)
    order = np.lexsort((index, np.abs(values), group), axis=-1)
    return codes, values, np.asarray(order, dtype=np.intp)


def vibration_modes(
    eigenvalues: NDArray[np.complex128],
    vectors: NDArray[np.complex128],
    J_x: NDArray[np.float64],
    states: Sequence[str],
    state_kinds: Sequence[str],
    shaped: int = MAX_SHAPED_MODES,
) -> tuple[VibrationMode, ...]:
    """Every mode of an eigendecomposition of A, ordered rigid first, then by frequency.

    Parameters
    ----------
    eigenvalues, vectors : ndarray
        ``numpy.linalg.eig(A)``.
    J_x : ndarray
        The states from the coordinates, x = J_x q.
    states, state_kinds : sequence of str
        The ids of the states and their kinds ("speed" or "torsion").
    shaped : int
        How many of the lowest modes carry their shape on every state; the others an empty shape (their
        dominant shafts still named): a chain of 1,000 shafts has 1,000 modes of 2,000 states each, 30 MB of
        answer that nobody reads past the lowest modes.

    Returns
    -------
    tuple of VibrationMode
        Rigid-body modes (lambda = 0), then real and oscillating modes (one per conjugate pair) by frequency.
    """
    if len(eigenvalues) == 0:
        return ()
    codes, values, order = classify_eigenvalues(np.asarray(eigenvalues)[None, :])
    names: tuple[VibrationModeKind, ...] = ("rigid", "real", "oscillating")
    found = [(names[codes[0, k]], complex(values[0, k]), int(k)) for k in order[0] if codes[0, k] != CONJUGATE]
    shapes = J_x @ vectors[:, [k for _, _, k in found]]  # x = J_x v, every mode at once
    kinds = np.array(state_kinds)
    return tuple(_mode(states, kinds, kind, lam, shapes[:, i], i < shaped) for i, (kind, lam, _) in enumerate(found))


def _mode(
    states: Sequence[str], kinds: np.ndarray, kind: VibrationModeKind, lam: complex, x: np.ndarray, shaped: bool
) -> VibrationMode:
    biggest = int(np.argmax(np.abs(x)))
    if abs(x[biggest]) > 0:
        x = x / x[biggest]  # the largest entry 1: real and positive
    if kind != "oscillating":
        x = x.real.astype(complex)
    dominant: list[tuple[float, str]] = []
    for kind_of_state in ("speed", "torsion"):
        amplitudes = np.abs(x) * (kinds == kind_of_state)
        largest = float(amplitudes.max())
        if largest <= 1e-12:
            continue
        chosen = np.flatnonzero(amplitudes >= DOMINANT_SHARE * largest)
        ranked = sorted((-float(amplitudes[i]) / largest, states[int(i)]) for i in chosen)
        dominant += ranked[:MAX_DOMINANT]
    shape = {s: complex(round(x[i].real, 12), round(x[i].imag, 12)) for i, s in enumerate(states)} if shaped else {}
    return VibrationMode(kind, lam, shape, tuple(s for _, s in dominant))
