"""The energy bookkeeping of a linear model, exact over each step of a first-order-hold simulation.

The stored energy of a state is E = 1/2 sum J w^2 + 1/2 sum k phi^2 (the rigid shafts' speeds, the flexible shafts'
torsions). Along a motion of the constrained equations M_bar x' = A_bar x + B_bar u + J_f^T lambda (the constraint
torques do no work: J_f x = 0, and the springs' terms of A_bar cancel against phi' = w_a - w_b),

    dE/dt = sum_j u_j (B_bar e_j)^T x - w^T D w,    D = -(speed block of A_bar), the dampers,

so the work of every input and the energy the dampers take are integrals of quadratic forms of the augmented state
z = [q; u; v] of a first-order-hold step (u linear in time with slope v: q' = A q + B u, u' = v, v' = 0). Over a
step of length h, integral z^T Q z dt = z_0^T G(h) z_0 with G(h) = integral_0^h e^{F^T t} Q e^{F t} dt, computed by
Van Loan's block exponential on a step small enough to be safe and doubled back up (G(2h) = G(h) + Phi(h)^T G(h)
Phi(h)), so a stiff shaft cannot overflow it. The integrals are exact for the inputs as simulated (linear between
samples), as the states are.

The torque a constraint row carries (an engaged clutch's) and the torque the constraints apply to a rigid shaft are
linear in q and u: J_f^T lambda = M_bar J_x q' - A_bar x - B_bar u with q' = A q + B u.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from ..core import FlexibleShaft
from .linear import AnalysisError, Array, LinearModel

_SAFE_NORM = 0.5  # ||F|| h at most this for the Van Loan exponential; larger steps are doubled up to


def step_key(h: float) -> float:
    """Steps equal to 12 digits are one step (a linspace's differences differ in the last bits): one cache entry."""
    return float(f"{h:.12g}")


@dataclass
class Linear:
    """A linear function of a step's samples, ``row_q @ q + row_u @ u``."""

    row_q: Array
    row_u: Array

    def __call__(self, q: Array, u: Array) -> Array:
        """Evaluate at samples: q (k x n) and u (k x m) give k values."""
        return np.asarray(q @ self.row_q + u @ self.row_u, dtype=float)


@dataclass
class EnergyModel:
    """A linear model with its stored energy, the quadratic forms of its powers and their exact step integrals.

    Attributes
    ----------
    linear : LinearModel
    stiffness : ndarray
        Per state: its stiffness for a torsion, 0 for a speed (the spring energy is 1/2 sum k x^2).
    forms : dict of str to ndarray
        The quadratic forms over z = [q; u; v]: ``"damping"`` (the power the dampers take) and, per input id, the
        power it puts in.
    """

    linear: LinearModel
    stiffness: Array
    forms: dict[str, Array]
    _steps: dict[float, tuple[Array, dict[str, Array]]] = field(default_factory=dict, repr=False)

    @property
    def size(self) -> int:
        """The augmented state's length, n + 2 m."""
        n, m = self.linear.B.shape
        return int(n + 2 * m)

    def augmented(self) -> Array:
        """F of z' = F z for z = [q; u; v]: q' = A q + B u, u' = v, v' = 0."""
        n, m = self.linear.B.shape
        F = np.zeros((n + 2 * m, n + 2 * m))
        F[:n, :n] = self.linear.A
        F[:n, n : n + m] = self.linear.B
        F[n : n + m, n + m :] = np.eye(m)
        return F

    def stored(self, x: Array) -> float:
        """Return the stored energy of a state: 1/2 sum J w^2 + 1/2 sum k phi^2 (J).

        Parameters
        ----------
        x : ndarray
            The state, x = J_x q.
        """
        return float(0.5 * np.sum((self.linear.inertia + self.stiffness) * x * x))

    def step(self, h: float, keep: bool = True) -> tuple[Array, dict[str, Array]]:
        """Return Phi(h) = e^{F h} and, per form, G(h) = integral_0^h e^{F^T t} Q e^{F t} dt (cached per step).

        Parameters
        ----------
        h : float
            The step (s), at least 0.
        keep : bool, default True
            Keep them for the next step of the same length (False for a one-off, such as a step cut at a lock).
        """
        if not keep:
            return self._integrals(h)
        key = step_key(h)
        if key not in self._steps:
            self._steps[key] = self._integrals(h)
        return self._steps[key]

    def _integrals(self, h: float) -> tuple[Array, dict[str, Array]]:
        N = self.size
        F = self.augmented()
        if h <= 0 or N == 0:
            return np.eye(N), {name: np.zeros((N, N)) for name in self.forms}
        norm = float(np.linalg.norm(F, 1)) * h
        doublings = max(0, int(np.ceil(np.log2(norm / _SAFE_NORM)))) if norm > _SAFE_NORM else 0
        small = h / 2.0**doublings
        Phi = scipy.linalg.expm(F * small)
        G: dict[str, Array] = {}
        for name, Q in self.forms.items():
            block = np.zeros((2 * N, 2 * N))
            block[:N, :N] = -F.T
            block[:N, N:] = Q
            block[N:, N:] = F
            E = scipy.linalg.expm(block * small)
            G[name] = E[N:, N:].T @ E[:N, N:]
        for _ in range(doublings):
            G = {name: g + Phi.T @ g @ Phi for name, g in G.items()}
            Phi = Phi @ Phi
        return Phi, {name: 0.5 * (g + g.T) for name, g in G.items()}

    def flexible_torque(self, shaft: FlexibleShaft) -> Linear:
        """Return the torque a flexible shaft passes from its port a to b, k phi + d (w_a - w_b), over (q, u).

        Parameters
        ----------
        shaft : FlexibleShaft
        """
        states = self.linear.states
        row = np.zeros(len(states))
        row[states.index(shaft.id)] = float(value_of(shaft.stiffness))
        d = float(value_of(shaft.damping))
        row[states.index(shaft.a)] += d
        row[states.index(shaft.b)] -= d
        return Linear(self.linear.J_x.T @ row, np.zeros(len(self.linear.inputs)))

    def constraint_torques(self) -> tuple[Array, Array]:
        """Return (R, S) with J_f^T lambda = R q + S u: the torque the constraints apply to every state's row."""
        lm = self.linear
        model = lm.model
        M_bar, A_bar, B_bar = (np.asarray(model[k].numeric, dtype=float) for k in ("M_bar", "A_bar", "B_bar"))
        n_x = len(lm.states)
        A_bar, B_bar = A_bar.reshape(n_x, n_x), B_bar.reshape(n_x, len(lm.inputs))
        R = M_bar @ lm.J_x @ lm.A - A_bar @ lm.J_x
        S = M_bar @ lm.J_x @ lm.B - B_bar
        return R, S

    def shaft_torque(self, shaft: str) -> Linear:
        """Return the torque the gears, grounds and clutches (engaged or slipping) apply to a rigid shaft, over (q, u).

        The constraint torques on its row and the slipping clutches' torques on it: what the transmission passes to
        it (its inertia, its damping, the torque inputs on it and the flexible shafts at it take the rest).

        Parameters
        ----------
        shaft : str
            A rigid shaft's id.
        """
        R, S = self.constraint_torques()
        i = self.linear.states.index(shaft)
        model = self.linear.model
        B_bar = np.asarray(model.B_bar.numeric, dtype=float).reshape(len(self.linear.states), len(self.linear.inputs))
        clutches = np.array([u.kind == "clutch" for u in model.inputs], dtype=bool)
        return Linear(R[i], S[i] + np.where(clutches, B_bar[i], 0.0))

    def reaction(self, row: str) -> Linear | None:
        """Return the torque a constraint row carries (an engaged clutch: on its shaft a), or None if not unique.

        Parameters
        ----------
        row : str
            The row's label in J_f (a clutch's id).

        Returns
        -------
        Linear or None
            None when the rows of J_f are dependent (redundant constraints share the torque in no fixed way).
        """
        model = self.linear.model
        J_f = np.asarray(model.J_f.numeric, dtype=float).reshape(len(model.J_f.rows), len(self.linear.states))
        labels = list(model.J_f.rows)
        if row not in labels or np.linalg.matrix_rank(J_f) < len(labels):
            return None
        R, S = self.constraint_torques()
        L = np.linalg.pinv(J_f.T)[labels.index(row)]
        return Linear(L @ R, L @ S)


def value_of(parameter: object) -> float:
    """Return a document parameter's value as a float (the analysis has checked every symbol has one)."""
    value = getattr(parameter, "value", None)
    if value is None:
        raise AnalysisError("The dynamic analysis needs a value for every parameter.")
    return float(value)


def energy_model(linear: LinearModel) -> EnergyModel:
    """Make the energy bookkeeping of a linear model: its springs, its dampers and its inputs' powers.

    Parameters
    ----------
    linear : LinearModel

    Returns
    -------
    EnergyModel
    """
    model = linear.model
    n_x, n = linear.J_x.shape
    m = len(linear.inputs)
    shafts = {c.id: c for c in model.topology.of_type(FlexibleShaft)}
    stiffness = np.array(
        [
            value_of(shafts[s].stiffness) if kind == "torsion" else 0.0
            for s, kind in zip(linear.states, linear.state_kinds)
        ]
    )
    A_bar = np.asarray(model.A_bar.numeric, dtype=float).reshape(n_x, n_x)
    B_bar = np.asarray(model.B_bar.numeric, dtype=float).reshape(n_x, m)
    speeds = np.array([kind == "speed" for kind in linear.state_kinds])
    dampers = np.zeros((n_x, n_x))
    dampers[np.ix_(speeds, speeds)] = -A_bar[np.ix_(speeds, speeds)]
    dampers = 0.5 * (dampers + dampers.T)
    N = n + 2 * m
    forms: dict[str, Array] = {}
    damping = np.zeros((N, N))
    damping[:n, :n] = linear.J_x.T @ dampers @ linear.J_x
    forms["damping"] = damping
    for j, name in enumerate(linear.inputs):
        Q = np.zeros((N, N))
        half = 0.5 * (linear.J_x.T @ B_bar[:, j])
        Q[:n, n + j] = half
        Q[n + j, :n] = half
        forms[name] = Q
    return EnergyModel(linear, stiffness, forms)
