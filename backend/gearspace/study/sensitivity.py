"""Local sensitivities at a point: exact derivatives of the eigenvalues and of the DC gains by each parameter.

From the exact derivatives of A, B, C, D (:mod:`gearspace.study.derivatives`):

- **Eigenvalues.** For a simple eigenvalue lambda of A with right and left eigenvectors v and w
  (A v = lambda v, w^H A = lambda w^H; ``scipy.linalg.eig(left=True, right=True)``),
  d lambda / dp = w^H (dA/dp) v / (w^H v). The modes are those of :meth:`LinearModel.modes`, in its order (rigid
  first, then by frequency, one per conjugate pair). From d lambda follow the undamped natural frequency's
  d f / dp = Re(conj(lambda) d lambda) / (2 pi |lambda|) and the damping ratio's
  d zeta / dp = -Re(d lambda) / |lambda| - Re(lambda) Re(conj(lambda) d lambda) / |lambda|^3, and the relative
  (normalized, logarithmic) sensitivities (p / f) df/dp, (p / zeta) dzeta/dp, (p / lambda) dlambda/dp.
  A repeated eigenvalue (two rigid modes, a symmetric design's double mode, a Jordan block) has no derivative of
  its own: its derivatives are None and ``repeated`` says why, rather than a number that depends on LAPACK's
  choice of vectors.
- **DC gains** H(0) = D - C A^# B (:func:`~gearspace.analysis.gains.steady_state_gains`): with G = A^-1 where A is
  invertible, dH = dD - dC G B - C dG B - C G dB, dG = -G dA G. Where a rigid mode makes A singular, G is the group
  inverse, differentiable where the zero eigenvalue keeps its multiplicity (its left and right null vectors
  W0, V0 with W0^H dA V0 = 0), and then (Campbell and Meyer, constant rank) dG = -G dA G + G^2 dA P0 + P0 dA G^2,
  P0 = I - A G. A parameter that moves the zero eigenvalue (a damping to ground that is 0 at the point), a pair
  with a pole at 0 or a zero eigenvalue that is not semisimple gives None.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from ..analysis import AnalysisError, LinearModel, VibrationMode
from ..analysis.eigen import eigenvalue_tolerance
from ..core import Model, Topology
from .derivatives import ModelDerivatives, Values, model_derivatives

Array = NDArray[np.float64]

REPEATED_RELATIVE = 1e-6  # two eigenvalues closer than this (relative to |lambda|) are one repeated eigenvalue
MAX_CONDITION = 1e10  # an eigenvalue condition number past this: (nearly) defective, no derivative

__all__ = [
    "DCGainSensitivities",
    "EigenvalueSensitivities",
    "ModeSensitivity",
    "dc_gain_sensitivities",
    "eigenvalue_sensitivities",
]

Source = Model | Topology | Mapping[str, Any] | str


@dataclass(frozen=True)
class ModeSensitivity:
    """The derivatives of one mode's eigenvalue, frequency and damping ratio by each parameter.

    Attributes
    ----------
    index : int
        The mode's index in :meth:`LinearModel.modes`.
    mode : VibrationMode
        The mode.
    repeated : str or None
        None for a simple eigenvalue; else why it has no derivatives ("repeated": another eigenvalue equals it,
        "defective": its left and right eigenvectors are (nearly) orthogonal).
    condition : float
        The eigenvalue's condition number ||w|| ||v|| / |w^H v| (1 for a normal matrix; inf when defective).
    eigenvalue : dict of str to complex or None
        d lambda / dp per parameter (of the eigenvalue with Im >= 0).
    frequency_hz : dict of str to float or None
        d f / dp of the undamped natural frequency f = |lambda| / 2 pi, in Hz per unit of p (None for a rigid mode).
    damping_ratio : dict of str to float or None
        d zeta / dp (0 for a real mode, whose zeta stays 1; None for a rigid mode).
    relative_frequency, relative_damping : dict of str to float or None
        (p / f) df/dp and (p / zeta) dzeta/dp: the percent change per percent change of p (None where f or zeta
        is 0).
    relative_eigenvalue : dict of str to complex or None
        (p / lambda) dlambda/dp (None for lambda = 0).
    """

    index: int
    mode: VibrationMode
    repeated: str | None
    condition: float
    eigenvalue: dict[str, complex | None]
    frequency_hz: dict[str, float | None]
    damping_ratio: dict[str, float | None]
    relative_frequency: dict[str, float | None]
    relative_damping: dict[str, float | None]
    relative_eigenvalue: dict[str, complex | None]

    def to_dict(self) -> dict[str, Any]:
        """The mode's sensitivities as JSON-ready data (complex numbers as ``{"re", "im"}``)."""

        def cplx(v: complex | None) -> dict[str, float] | None:
            return None if v is None else {"re": v.real, "im": v.imag}

        return {
            "index": self.index,
            "kind": self.mode.kind,
            "eigenvalue": cplx(self.mode.eigenvalue),
            "frequency_hz": self.mode.frequency_hz,
            "damping_ratio": self.mode.damping_ratio,
            "repeated": self.repeated,
            "condition": self.condition if math.isfinite(self.condition) else None,
            "d_eigenvalue": {p: cplx(v) for p, v in self.eigenvalue.items()},
            "d_frequency_hz": dict(self.frequency_hz),
            "d_damping_ratio": dict(self.damping_ratio),
            "relative_frequency": dict(self.relative_frequency),
            "relative_damping": dict(self.relative_damping),
            "relative_eigenvalue": {p: cplx(v) for p, v in self.relative_eigenvalue.items()},
        }


@dataclass(frozen=True)
class EigenvalueSensitivities:
    """The sensitivities of every mode at a point.

    Attributes
    ----------
    linear : LinearModel
        The numeric model at the point.
    parameters : tuple of str
        The symbols differentiated by.
    values : dict of str to float
        Every symbol's value at the point.
    modes : tuple of ModeSensitivity
        One per mode of :meth:`LinearModel.modes`, in its order.
    """

    linear: LinearModel
    parameters: tuple[str, ...]
    values: dict[str, float]
    modes: tuple[ModeSensitivity, ...]

    def table(self, quantity: str = "frequency_hz") -> NDArray[Any]:
        """One quantity as an array, modes x parameters (nan where there is no derivative).

        Parameters
        ----------
        quantity : str
            A dict attribute of :class:`ModeSensitivity`: ``eigenvalue`` (complex), ``frequency_hz``,
            ``damping_ratio``, ``relative_frequency``, ``relative_damping`` or ``relative_eigenvalue`` (complex).

        Returns
        -------
        ndarray
        """
        if quantity not in _QUANTITIES:
            raise ValueError(f"quantity is one of {', '.join(_QUANTITIES)}, not {quantity!r}")
        dtype = complex if quantity in ("eigenvalue", "relative_eigenvalue") else float
        out = np.full((len(self.modes), len(self.parameters)), np.nan, dtype=dtype)
        for i, m in enumerate(self.modes):
            row = getattr(m, quantity)
            for j, p in enumerate(self.parameters):
                if row[p] is not None:
                    out[i, j] = row[p]
        return out

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready data: ``parameters``, ``values`` and ``modes`` (each :meth:`ModeSensitivity.to_dict`)."""
        return {
            "parameters": list(self.parameters),
            "values": {p: self.values[p] for p in self.parameters},
            "modes": [m.to_dict() for m in self.modes],
        }


_QUANTITIES = (
    "eigenvalue",
    "frequency_hz",
    "damping_ratio",
    "relative_frequency",
    "relative_damping",
    "relative_eigenvalue",
)


@dataclass(frozen=True)
class DCGainSensitivities:
    """The derivatives of the DC gains H(0) by each parameter at a point.

    Attributes
    ----------
    linear : LinearModel
        The numeric model at the point.
    parameters : tuple of str
        The symbols differentiated by.
    values : dict of str to float
        Every symbol's value at the point.
    gains : ndarray or None
        H(0), outputs x inputs (:meth:`LinearModel.dc_gains`: inf where a pair has a pole at 0); None when the zero
        eigenvalue is not semisimple.
    derivatives : dict of str to ndarray
        Per parameter, dH(0)/dp, outputs x inputs; nan where there is none (a pair with a pole at 0, a parameter
        that moves the zero eigenvalue, no gains).
    """

    linear: LinearModel
    parameters: tuple[str, ...]
    values: dict[str, float]
    gains: Array | None
    derivatives: dict[str, Array]

    def pair(self, input: str, output: str) -> dict[str, float | None]:
        """The derivatives of one input/output pair's gain, per parameter (None where there is none).

        Parameters
        ----------
        input, output : str
            The ids of the input and the output.

        Raises
        ------
        AnalysisError
            When the model has no such input or output.
        """
        i, j = self._index(input, output)
        return {p: _finite(self.derivatives[p][i, j]) for p in self.parameters}

    def relative(self, input: str, output: str) -> dict[str, float | None]:
        """(p / H) dH/dp of one pair per parameter (None where H is 0, infinite or has no derivative).

        Parameters
        ----------
        input, output : str
            The ids of the input and the output.
        """
        i, j = self._index(input, output)
        gain = None if self.gains is None else float(self.gains[i, j])
        out: dict[str, float | None] = {}
        for p in self.parameters:
            d = _finite(self.derivatives[p][i, j])
            out[p] = (
                None if d is None or gain is None or gain == 0 or not np.isfinite(gain) else self.values[p] / gain * d
            )
        return out

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready data: per pair (``input``, ``output``, ``gain``, ``derivatives``, ``relative``)."""
        pairs = []
        for j, u in enumerate(self.linear.inputs):
            for i, y in enumerate(self.linear.outputs):
                gain = None if self.gains is None else _finite(self.gains[i, j])
                pairs.append(
                    {
                        "input": u,
                        "output": y,
                        "gain": gain,
                        "derivatives": self.pair(u, y),
                        "relative": self.relative(u, y),
                    }
                )
        return {"parameters": list(self.parameters), "pairs": pairs}

    def _index(self, input: str, output: str) -> tuple[int, int]:
        lm = self.linear
        if input not in lm.inputs:
            raise AnalysisError(f"The model has no input {input!r} (inputs: {', '.join(lm.inputs) or 'none'}).")
        if output not in lm.outputs:
            raise AnalysisError(f"The model has no output {output!r} (outputs: {', '.join(lm.outputs) or 'none'}).")
        return lm.outputs.index(output), lm.inputs.index(input)


def _derivatives(
    source: Source | ModelDerivatives, values: Values | None, parameters: Sequence[str] | None
) -> ModelDerivatives:
    if not isinstance(source, ModelDerivatives):
        return model_derivatives(source, values, parameters)
    if values or parameters is not None:
        raise ValueError("values and parameters are those of the ModelDerivatives given; do not give them again")
    return source


def _finite(value: float) -> float | None:
    return float(value) if np.isfinite(value) else None


def eigenvalue_sensitivities(
    source: Source | ModelDerivatives, values: Values | None = None, parameters: Sequence[str] | None = None
) -> EigenvalueSensitivities:
    """Differentiate every mode's eigenvalue, natural frequency and damping ratio by each parameter, exactly.

    Parameters
    ----------
    source : Model, Topology, dict, path or ModelDerivatives
        The drivetrain (:func:`~gearspace.study.derivatives.model_derivatives` reads it), or its derivatives.
    values : mapping of str to number, optional
        The point: values of some symbols instead of the document's.
    parameters : sequence of str, optional
        The symbols to differentiate by (default: every symbol of the document).

    Returns
    -------
    EigenvalueSensitivities

    Raises
    ------
    StudyError
        For an unknown symbol among ``values`` or ``parameters``.
    AnalysisError, TopologyError
        When there is no numeric or symbolic model at the point.

    Examples
    --------
    >>> import gearspace
    >>> s = eigenvalue_sensitivities(gearspace.example("paper_fig3"), parameters=["k", "J_1"])
    >>> top = s.modes[-1]  # the propeller shaft's mode, 8.04 Hz
    >>> round(top.mode.frequency_hz, 3), round(top.relative_frequency["k"], 3)  # f ~ sqrt(k): about 1/2
    (8.038, 0.5)
    """
    md = _derivatives(source, values, parameters)
    lm = md.linear
    modes = lm.modes()
    if not modes:
        return EigenvalueSensitivities(lm, md.parameters, md.values, ())
    eigenvalues, left, right = scipy.linalg.eig(lm.A, left=True, right=True)
    tol = eigenvalue_tolerance(eigenvalues)
    used: set[int] = set()
    found = []
    for index, mode in enumerate(modes):
        k = _matching(eigenvalues, mode.eigenvalue, used)
        used.add(k)
        found.append(_mode_sensitivity(index, mode, k, eigenvalues, left, right, md, tol))
    return EigenvalueSensitivities(lm, md.parameters, md.values, tuple(found))


def _matching(eigenvalues: NDArray[np.complex128], lam: complex, used: set[int]) -> int:
    """The index of the eigenvalue nearest ``lam`` (of a pair: the one with Im >= 0) not used yet."""
    distance = np.abs(eigenvalues - lam)
    distance[list(used)] = np.inf
    if lam.imag > 0:
        distance[eigenvalues.imag < 0] = np.inf
    return int(np.argmin(distance))


def _mode_sensitivity(
    index: int,
    mode: VibrationMode,
    k: int,
    eigenvalues: NDArray[np.complex128],
    left: NDArray[np.complex128],
    right: NDArray[np.complex128],
    md: ModelDerivatives,
    tol: float,
) -> ModeSensitivity:
    lam = complex(eigenvalues[k])
    v, w = right[:, k], left[:, k]
    coupling = complex(np.vdot(w, v))  # w^H v
    condition = float(np.linalg.norm(w) * np.linalg.norm(v) / abs(coupling)) if coupling != 0 else math.inf
    others = np.delete(eigenvalues, k)
    separation = max(REPEATED_RELATIVE * abs(lam), tol)
    repeated: str | None = None
    if others.size and float(np.min(np.abs(others - lam))) <= separation:
        repeated = "repeated"
    elif condition > MAX_CONDITION:
        repeated = "defective"
    if repeated is not None:
        nones = [dict.fromkeys(md.parameters) for _ in range(6)]
        return ModeSensitivity(index, mode, repeated, condition, *nones)
    d_lam: dict[str, complex | None] = {}
    d_f: dict[str, float | None] = {}
    d_zeta: dict[str, float | None] = {}
    rel_f: dict[str, float | None] = {}
    rel_zeta: dict[str, float | None] = {}
    rel_lam: dict[str, complex | None] = {}
    modulus = abs(lam)
    f = mode.frequency_hz
    zeta = mode.damping_ratio
    for p in md.parameters:
        dl = complex(np.vdot(w, md.dA[p] @ v) / coupling)
        if mode.kind == "real":
            dl = complex(dl.real, 0.0)  # a real eigenvalue of a real matrix stays real
        value = md.values[p]
        d_lam[p] = dl
        rel_lam[p] = value * dl / lam if modulus > tol else None
        if mode.kind == "rigid":
            d_f[p] = d_zeta[p] = rel_f[p] = rel_zeta[p] = None  # |lambda| has no derivative at 0
            continue
        radial = (lam.conjugate() * dl).real / modulus  # d|lambda|
        d_f[p] = radial / (2 * math.pi)
        d_zeta[p] = 0.0 if mode.kind == "real" else -dl.real / modulus + lam.real * radial / modulus**2
        rel_f[p] = value * d_f[p] / f if f > 0 else None  # type: ignore[operator]
        rel_zeta[p] = value * d_zeta[p] / zeta if zeta else None  # type: ignore[operator]
    return ModeSensitivity(index, mode, None, condition, d_lam, d_f, d_zeta, rel_f, rel_zeta, rel_lam)


def dc_gain_sensitivities(
    source: Source | ModelDerivatives, values: Values | None = None, parameters: Sequence[str] | None = None
) -> DCGainSensitivities:
    """Differentiate the DC gains H(0) = D - C A^# B of every input/output pair by each parameter, exactly.

    Parameters
    ----------
    source : Model, Topology, dict, path or ModelDerivatives
        The drivetrain, or its derivatives.
    values : mapping of str to number, optional
        The point: values of some symbols instead of the document's.
    parameters : sequence of str, optional
        The symbols to differentiate by (default: every symbol of the document).

    Returns
    -------
    DCGainSensitivities

    Raises
    ------
    StudyError
        For an unknown symbol among ``values`` or ``parameters``.
    AnalysisError, TopologyError
        When there is no numeric or symbolic model at the point.

    Examples
    --------
    >>> import gearspace
    >>> s = dc_gain_sensitivities(gearspace.example("paper_fig3"), parameters=["d_4", "k"])
    >>> relative = s.relative("T_engine", "n_wheel_L")  # the wheel's speed per engine torque: set by the dampings
    >>> round(relative["d_4"], 3), abs(relative["k"]) < 1e-12
    (-0.952, True)
    """
    md = _derivatives(source, values, parameters)
    lm = md.linear
    gains = lm.dc_gains()
    shape = (len(lm.outputs), len(lm.inputs))
    derivatives = {p: np.full(shape, np.nan) for p in md.parameters}
    if gains is None or not lm.coordinates:
        if gains is not None:  # no coordinates: H = D
            derivatives = {p: np.array(md.dD[p], dtype=float) for p in md.parameters}
        return DCGainSensitivities(lm, md.parameters, md.values, None if gains is None else gains.copy(), derivatives)
    A, B, C = lm.A, lm.B, lm.C
    right = scipy.linalg.null_space(A, rcond=1e-10)
    finite = np.isfinite(gains)
    if right.shape[1] == 0:
        G = np.linalg.inv(A)
        for p in md.parameters:
            dA = md.dA[p]
            dG = -G @ dA @ G
            dH = md.dD[p] - md.dC[p] @ G @ B - C @ dG @ B - C @ G @ md.dB[p]
            derivatives[p] = np.where(finite, dH, np.nan)
        return DCGainSensitivities(lm, md.parameters, md.values, gains.copy(), derivatives)
    left = scipy.linalg.null_space(A.T, rcond=1e-10)
    coupling = left.T @ right
    P0 = right @ np.linalg.solve(coupling, left.T)  # the projector onto the null space along the range
    G = np.linalg.inv(A + P0) - P0  # the group inverse, as steady_state_gains computes it
    scale = max(1.0, float(np.max(np.abs(C))) * float(np.max(np.abs(B))))
    for p in md.parameters:
        dA = md.dA[p]
        moved = left.T @ dA @ right  # the zero eigenvalue's first-order motion
        if float(np.max(np.abs(moved), initial=0.0)) > 1e-9 * float(np.max(np.abs(dA), initial=0.0)):
            continue  # the parameter moves the zero eigenvalue: the gain is not differentiable there
        dG = -G @ dA @ G + G @ G @ dA @ P0 + P0 @ dA @ G @ G
        dP0 = -(dA @ G + A @ dG)
        residue_change = np.abs(C @ dP0 @ B + md.dC[p] @ P0 @ B + C @ P0 @ md.dB[p])
        dH = md.dD[p] - md.dC[p] @ G @ B - C @ dG @ B - C @ G @ md.dB[p]
        ok = finite & (residue_change <= 1e-9 * scale)
        derivatives[p] = np.where(ok, dH, np.nan)
    return DCGainSensitivities(lm, md.parameters, md.values, gains.copy(), derivatives)
