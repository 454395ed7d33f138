"""A deliberately naive sympy ``Matrix`` implementation of Step II (the paper's eqs. 9-10).

This is the baseline the engine is measured against and an independent cross-check of it:
it uses nothing of gearspace except the Step I matrices (``M_bar, A_bar, B_bar, C_bar,
J_f``), and computes Step II the way a textbook reader would with sympy's dense ``Matrix``:

    J_x^T = rref(nullspace(J_f)^T)          (unique basis, J_x^T in reduced row echelon form)
    M_q = J_x^T M_bar J_x,  A_q = J_x^T A_bar J_x,  B_q = J_x^T B_bar          (eq. 9)
    A = M_q^-1 A_q,  B = M_q^-1 B_q,  C = C_bar J_x                           (eq. 10)

``A`` and ``B`` are then tidied with ``sympy.cancel`` applied elementwise. A naive user
might call ``simplify``; ``cancel`` is the fair choice here: every entry is a rational
function of the parameters, and ``cancel`` puts a rational function in its canonical form
p/q with gcd(p, q) = 1, deterministically and much faster than ``simplify`` (which tries
many heuristics and would only make the baseline slower). Nothing else is simplified.

Keep it plain: no block structure, no DomainMatrix, no caching. Its speed is the point.
"""

from __future__ import annotations

from typing import Any

import sympy

STEP_ONE = ("M_bar", "A_bar", "B_bar", "C_bar", "J_f")
STEP_TWO = ("J_x", "M_q", "A_q", "B_q", "A", "B", "C")


def step_one(model: Any, *, exact: bool = False) -> dict[str, sympy.MatrixBase]:
    """The Step I matrices of a gearspace model, as gearspace hands them out (sparse, immutable).

    ``exact=False`` takes the symbolic matrices (``build_model(..., numeric=False)``),
    ``exact=True`` the exact rational ones (``build_model(..., symbolic=False)``).
    :func:`reference` converts them to dense ``sympy.Matrix`` itself, so that conversion is
    part of what a benchmark of it measures (it is the naive way to hold them).
    """
    out = {}
    for name in STEP_ONE:
        labeled = model.matrices[name]
        matrix = labeled.exact if exact else labeled.symbolic
        if matrix is None:
            raise ValueError(f"the model has no {'exact' if exact else 'symbolic'} {name}")
        out[name] = matrix
    return out


def reference(
    M_bar: sympy.Matrix,
    A_bar: sympy.Matrix,
    B_bar: sympy.Matrix,
    C_bar: sympy.Matrix,
    J_f: sympy.Matrix,
) -> dict[str, sympy.Matrix]:
    """Step II from the Step I matrices: ``J_x, M_q, A_q, B_q, A, B, C`` (and ``D = 0``).

    Any sympy matrices are accepted; they are converted to dense mutable ``sympy.Matrix``.
    """
    M_bar, A_bar, B_bar, C_bar, J_f = (sympy.Matrix(m) for m in (M_bar, A_bar, B_bar, C_bar, J_f))
    n_x = M_bar.rows

    # J_x: a basis of the null space of J_f, with J_x^T in reduced row echelon form.
    basis = J_f.nullspace()
    N = sympy.Matrix.hstack(*basis) if basis else sympy.zeros(n_x, 0)
    J_xT = N.T.rref()[0]
    J_x = J_xT.T

    # eq. 9
    M_q = J_xT * M_bar * J_x
    A_q = J_xT * A_bar * J_x
    B_q = J_xT * B_bar

    # eq. 10
    M_q_inv = M_q.inv()
    A = (M_q_inv * A_q).applyfunc(sympy.cancel)
    B = (M_q_inv * B_q).applyfunc(sympy.cancel)
    C = C_bar * J_x
    D = sympy.zeros(C_bar.rows, B_bar.cols)
    return {"J_x": J_x, "M_q": M_q, "A_q": A_q, "B_q": B_q, "A": A, "B": B, "C": C, "D": D}
