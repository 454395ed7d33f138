"""The numeric model as float arrays with labels: what the dynamic analyses compute with.

A :class:`LinearModel` computes its eigendecomposition, its vibration modes and its DC gains once, on first use,
and keeps them: every analysis of the same model (modes, frequency response, time response, their warnings)
reads them from it instead of taking them as arguments.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..core import Model
from .eigen import MAX_SHAPED_MODES, VibrationMode, vibration_modes
from .gains import steady_state_gains

Array = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]
_MATRICES = ("A", "B", "C", "D", "J_x", "inertia")


def finite_floats(values: Array) -> list[float | None]:
    """Return a series as JSON numbers: null where it is not a finite number (a diverged response)."""
    return [float(v) if np.isfinite(v) else None for v in values]


class AnalysisError(ValueError):
    """A request the analysis cannot answer.

    An unknown input id, a mode the shift table does not have, a model without numbers, a limit passed; the
    message names the cause.
    """


@dataclass(frozen=True)
class LinearModel:
    """``q' = A q + B u, y = C q + D u`` in float64, the states ``x = J_x q`` and the rigid shafts' inertias.

    Made by :func:`linear_model`. Its matrices are read-only: the eigendecomposition, the modes and the DC gains
    are computed once and kept, so a changed model is a new one (``dataclasses.replace(lm, A=...)``, which starts
    without them).

    Attributes
    ----------
    model : Model
        The model it was made from.
    states, coordinates, inputs, outputs : tuple of str
        The ids of x, q, u and y.
    state_kinds : tuple of str
        "speed" or "torsion", per state.
    A, B, C, D, J_x : ndarray
        The model's matrices at the parameter values.
    inertia : ndarray
        Per state: its inertia for a speed, 0 for a torsion (the kinetic energy is 1/2 sum inertia x^2).

    Examples
    --------
    >>> import gearspace
    >>> from gearspace import analysis
    >>> lm = analysis.linear_model(gearspace.build_model(gearspace.example("paper_fig3"), symbolic=False))
    >>> [(m.kind, round(m.frequency_hz, 3)) for m in lm.modes()][-1]
    ('oscillating', 8.038)
    >>> lm.modes() is lm.modes()  # computed once
    True
    >>> round(float(lm.dc_gains()[lm.outputs.index("n_wheel_L"), lm.inputs.index("T_engine")]), 4)
    -2.8504
    """

    model: Model
    states: tuple[str, ...]
    state_kinds: tuple[str, ...]
    coordinates: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    A: Array
    B: Array
    C: Array
    D: Array
    J_x: Array
    inertia: Array
    # What the analyses share, computed on first use (a new instance, e.g. from dataclasses.replace, starts empty).
    _computed: dict[Any, Any] = field(default_factory=dict, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        """Make the matrices read-only views: the kept modes and gains cannot go stale under a change in place."""
        for name in _MATRICES:
            view = np.asarray(getattr(self, name)).view()
            view.setflags(write=False)
            object.__setattr__(self, name, view)

    def eigendecomposition(self) -> tuple[ComplexArray, ComplexArray]:
        """Return the eigenvalues and right eigenvectors of A (``numpy.linalg.eig``), computed once.

        Returns
        -------
        eigenvalues, vectors : ndarray
            Read-only; A = V diag(lambda) V^-1 (empty for a model without coordinates).
        """
        if "eig" not in self._computed:
            n = len(self.coordinates)
            if n == 0:
                eigenvalues, vectors = np.zeros(0, dtype=complex), np.zeros((0, 0), dtype=complex)
            else:
                eigenvalues, vectors = np.linalg.eig(self.A)
            for kept in (eigenvalues, vectors):
                kept.setflags(write=False)
            self._computed["eig"] = (eigenvalues, vectors)
        decomposition: tuple[ComplexArray, ComplexArray] = self._computed["eig"]
        return decomposition

    def modes(self, shaped: int | None = None) -> tuple[VibrationMode, ...]:
        """Return every vibration mode, rigid first, then by frequency (one per conjugate pair), computed once.

        Parameters
        ----------
        shaped : int, optional
            How many of the lowest modes carry their shape (default :data:`~gearspace.analysis.eigen.MAX_SHAPED_MODES`);
            the others an empty one, their dominant shafts still named.

        Returns
        -------
        tuple of VibrationMode
        """
        limit = MAX_SHAPED_MODES if shaped is None else shaped
        key = ("modes", limit)
        if key not in self._computed:
            eigenvalues, vectors = self.eigendecomposition()
            self._computed[key] = vibration_modes(eigenvalues, vectors, self.J_x, self.states, self.state_kinds, limit)
        found: tuple[VibrationMode, ...] = self._computed[key]
        return found

    def dc_gains(self) -> Array | None:
        """Return the steady-state gains H(0) = D - C A^# B, computed once.

        Returns
        -------
        ndarray or None
            Read-only, outputs x inputs; inf where a pair has a pole at 0 (e.g. the speed of a free shaft), None
            when the zero eigenvalue of A is not semisimple (nothing settles). See
            :func:`~gearspace.analysis.gains.steady_state_gains`.
        """
        if "dc" not in self._computed:
            gains = steady_state_gains(self.A, self.B, self.C, self.D)
            if gains is not None:
                gains.setflags(write=False)
            self._computed["dc"] = gains
        kept: Array | None = self._computed["dc"]
        return kept

    @property
    def M_bar(self) -> Array:
        """M_bar = diag(inertias of the speeds, 1 for each torsion), as in Step I (eq. 11)."""
        kinds = np.array(self.state_kinds)
        return np.diag(np.where(kinds == "speed", self.inertia, 1.0))

    def kinetic_energy(self, x: Array) -> float:
        """Return the kinetic energy 1/2 sum inertia x^2 of a state (the torsions carry none).

        Parameters
        ----------
        x : ndarray
            The state, x = J_x q.
        """
        return float(0.5 * np.sum(self.inertia * x * x))

    def coordinates_from_states(self, given: Mapping[str, float]) -> Array:
        """Find the coordinates q from values of some states (the others free).

        Parameters
        ----------
        given : mapping of str to float
            Values of some states by id.

        Returns
        -------
        ndarray
            The least-squares q of J_x q = x on the given rows (zeros when nothing is given).

        Raises
        ------
        AnalysisError
            A state the model does not have, a value that is not finite, or values that break the constraints
            (e.g. two geared shafts at independent speeds).
        """
        q = np.zeros(len(self.coordinates))
        if not given:
            return q
        index = {s: i for i, s in enumerate(self.states)}
        unknown = [s for s in given if s not in index]
        if unknown:
            raise AnalysisError(
                f"The initial state names {', '.join(repr(s) for s in unknown[:5])}, which "
                f"{'is not a state' if len(unknown) == 1 else 'are not states'} of the model (states: "
                f"{', '.join(self.states[:20])}{', ...' if len(self.states) > 20 else ''})."
            )
        rows = [index[s] for s in given]
        values = np.array([float(v) for v in given.values()])
        if not np.all(np.isfinite(values)):
            raise AnalysisError("The initial state has a value that is not a finite number.")
        if not self.coordinates:
            if np.any(values != 0):
                raise AnalysisError("The drivetrain is locked (no coordinates): its initial state can only be rest.")
            return q
        block = self.J_x[rows, :]
        q, *_ = np.linalg.lstsq(block, values, rcond=None)
        residual = block @ q - values
        if np.max(np.abs(residual)) > 1e-9 * max(1.0, float(np.max(np.abs(values)))):
            worst = rows[int(np.argmax(np.abs(residual)))]
            raise AnalysisError(
                f"The initial state breaks the constraints: the gears, grounds and engaged clutches do not let "
                f"'{self.states[worst]}' have the value given together with the others. Give the speeds of the "
                f"generalized coordinates ({', '.join(self.coordinates)}) only."
            )
        return np.asarray(q, dtype=float)


def linear_model(model: Model) -> LinearModel:
    """Make the linear model of a model: its numeric matrices as float arrays.

    Parameters
    ----------
    model : Model
        From :func:`gearspace.build_model` (``symbolic=False`` is enough, and faster).

    Returns
    -------
    LinearModel

    Raises
    ------
    AnalysisError
        The model has no numbers (a symbol without a value).
    """
    missing = model.missing_values
    if model.A.numeric is None:
        reason = f"these symbols have no value: {', '.join(missing)}" if missing else "the model has no numbers"
        raise AnalysisError(f"The dynamic analysis needs a numeric model, but {reason}.")
    mass = np.asarray(model.M_bar.numeric, dtype=float)
    kinds = tuple(s.kind for s in model.states)
    inertia = np.array([mass[i, i] if kind == "speed" else 0.0 for i, kind in enumerate(kinds)])
    return LinearModel(
        model=model,
        states=tuple(s.id for s in model.states),
        state_kinds=kinds,
        coordinates=tuple(model.coordinates),
        inputs=tuple(u.id for u in model.inputs),
        outputs=tuple(y.id for y in model.outputs),
        A=np.array(model.A.numeric, dtype=float).reshape(len(model.coordinates), len(model.coordinates)),
        B=np.array(model.B.numeric, dtype=float).reshape(len(model.coordinates), len(model.inputs)),
        C=np.array(model.C.numeric, dtype=float).reshape(len(model.outputs), len(model.coordinates)),
        D=np.array(model.D.numeric, dtype=float).reshape(len(model.outputs), len(model.inputs)),
        J_x=np.array(model.J_x.numeric, dtype=float).reshape(len(model.states), len(model.coordinates)),
        inertia=inertia,
    )


def modes(linear: LinearModel, shaped: int | None = None) -> list[VibrationMode]:
    """List every vibration mode of a linear model: :meth:`LinearModel.modes` as a list.

    Parameters
    ----------
    linear : LinearModel
    shaped : int, optional
        How many of the lowest modes carry their shape (default 100).

    Returns
    -------
    list of VibrationMode
        Rigid-body modes (lambda = 0: a free rotation, no restoring torque), then real (overdamped or first-order)
        modes and oscillating pairs, by frequency.
    """
    return list(linear.modes(shaped))


def dc_gains(linear: LinearModel) -> Array | None:
    """Return the steady-state gains H(0): :meth:`LinearModel.dc_gains` (a copy, which the caller may change).

    Parameters
    ----------
    linear : LinearModel

    Returns
    -------
    ndarray or None
        Outputs x inputs; inf where a pair has a pole at 0; None when nothing settles.
    """
    gains = linear.dc_gains()
    return None if gains is None else gains.copy()
