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
    tol = eigenvalue_tolerance(eigenvalues)
    found: list[tuple[VibrationModeKind, complex, int]] = []
    for k, lam in enumerate(eigenvalues):
        lam = complex(lam)
        if abs(lam) <= tol:
            kind: VibrationModeKind = "rigid"
            lam = 0j
        elif abs(lam.imag) <= tol:
            kind, lam = "real", complex(lam.real, 0.0)
        elif lam.imag < 0:
            continue  # the conjugate of a pair listed with Im > 0
        else:
            kind = "oscillating"
            if abs(lam.real) <= tol:
                lam = complex(0.0, lam.imag)  # undamped: exactly, not a rounding error's sign
        found.append((kind, lam, k))
    order = {"rigid": 0, "real": 1, "oscillating": 1}
    found.sort(key=lambda m: (order[m[0]], abs(m[1])))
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
