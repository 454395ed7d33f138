"""DC gains H(0) = D - C A^# B over the arrays of a linear model, also when a rigid-body mode makes A singular.

Pure numpy and scipy over arrays (not over :class:`~gearspace.analysis.LinearModel`, which calls this module for
its cached :meth:`~gearspace.analysis.LinearModel.dc_gains`).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from numpy.typing import NDArray


def steady_state_gains(
    A: NDArray[np.float64], B: NDArray[np.float64], C: NDArray[np.float64], D: NDArray[np.float64]
) -> NDArray[np.float64] | None:
    """Compute the steady-state gains H(0) = D - C A^# B where they exist, inf where a pair has a pole at 0.

    A rigid-body mode (an eigenvalue 0, e.g. a free-spinning shaft) makes A singular, yet a torsion or a speed
    difference may still settle: with P0 the projector onto A's null space along its range (right and left null
    vectors, valid when the zero eigenvalue is semisimple), a pair settles iff C P0 B is 0 for it, and then
    H(0) = D - C ((A + P0)^-1 - P0) B (the group inverse of A).

    Parameters
    ----------
    A, B, C, D : ndarray
        ``q' = A q + B u, y = C q + D u``.

    Returns
    -------
    ndarray or None
        Outputs x inputs; inf where the pair has a pole at 0. None when the zero eigenvalue is not semisimple (a
        double integrator: nothing settles).
    """
    if A.shape[0] == 0 or B.shape[1] == 0 or C.shape[0] == 0:
        return D.copy()
    right = scipy.linalg.null_space(A, rcond=1e-10)
    if right.shape[1] == 0:
        return np.asarray(D - C @ np.linalg.solve(A, B), dtype=float)
    left = scipy.linalg.null_space(A.T, rcond=1e-10)
    if left.shape[1] != right.shape[1]:
        return None
    coupling = left.T @ right
    if np.linalg.cond(coupling) > 1e10:
        return None  # not semisimple: a Jordan block at 0
    P0 = right @ np.linalg.solve(coupling, left.T)
    group = np.linalg.inv(A + P0) - P0
    gains = D - C @ group @ B
    residue = C @ P0 @ B
    size = max(1.0, float(np.max(np.abs(C))) * float(np.max(np.abs(B))))
    gains = np.where(np.abs(residue) <= 1e-9 * size, gains, np.inf)
    return np.asarray(gains, dtype=float)
