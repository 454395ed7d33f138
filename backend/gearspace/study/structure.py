"""The structure of a model built once, so that many points of inertias, dampings and stiffnesses solve in batch.

Step I (``core/assembly.py``) writes M_bar's diagonal as the rigid shafts' inertias (1 for a torsion) and every entry
of A_bar as a sum of terms ``+-d``, ``+-k`` or ``+-1``: both are affine in the vector p of the inertias, dampings and
stiffnesses (a symbol shared by several components adds up). J_x depends only on the constraint rows, whose only
parameters are teeth counts. So at fixed teeth

    M_q(p) = J_x^T M_bar(p) J_x = M_q0 + sum_s p_s M_qs,   A_q(p) = J_x^T A_bar(p) J_x = A_q0 + sum_s p_s A_qs,

with constant matrices, and A = M_q^-1 A_q, B = M_q^-1 J_x^T B_bar, C = C_bar J_x, D = 0. The coefficient matrices are
taken from Step I in exact arithmetic (the symbol at 0, then at 1), and the affine form is checked exactly against
Step I at the structure's own point before it is used.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy
from numpy.typing import NDArray
from sympy.polys.domains import QQ

from ..core import Model, Topology
from ..core.arithmetic import NumericArithmetic
from ..core.assembly import assemble
from ..core.parse import symbol_values

__all__ = ["Structure", "build_structure", "with_values"]

Array = NDArray[np.float64]


def with_values(document: Mapping[str, Any], values: Mapping[str, float | int]) -> dict[str, Any]:
    """A copy of a document with the given symbols set to the given values (every use of each symbol).

    Parameters
    ----------
    document : dict
        A topology document.
    values : mapping of str to number
        Symbol -> value.

    Returns
    -------
    dict
        The document with ``"value"`` of every parameter ``{"symbol": s, ...}`` with ``s`` in ``values`` replaced.
    """
    out = copy.deepcopy(dict(document))

    def walk(node: Any) -> None:
        if isinstance(node, dict):
            symbol = node.get("symbol")
            if isinstance(symbol, str) and symbol in values:
                node["value"] = values[symbol]
            for v in node.values():
                walk(v)
        elif isinstance(node, list):
            for v in node:
                walk(v)

    walk(out.get("components"))
    return out


@dataclass(frozen=True)
class Structure:
    """A model's matrices as affine functions of some of its symbols, at fixed teeth and zero pattern.

    Attributes
    ----------
    symbols : tuple of str
        The symbols p_s the matrices are affine in (inertias, dampings, stiffnesses), in the order of ``M_qs``.
    states, state_kinds, coordinates, inputs, outputs : tuple of str
        The labels of x (and their kinds), q, u, y.
    J_x : ndarray, shape (states, k)
        x = J_x q.
    M_q0, A_q0 : ndarray, shape (k, k)
        M_q and A_q with every p_s = 0.
    M_qs, A_qs : ndarray, shape (len(symbols), k, k)
        The coefficient of each p_s.
    B_q : ndarray, shape (k, inputs)
        J_x^T B_bar.
    C : ndarray, shape (outputs, k)
        C_bar J_x.
    """

    symbols: tuple[str, ...]
    states: tuple[str, ...]
    state_kinds: tuple[str, ...]
    coordinates: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    J_x: Array
    M_q0: Array
    A_q0: Array
    M_qs: Array
    A_qs: Array
    B_q: Array
    C: Array

    def matrices(self, points: Array) -> tuple[Array, Array]:
        """M_q and A_q at each point, as stacks.

        Parameters
        ----------
        points : ndarray, shape (n, len(symbols))
            The values of the symbols, one row per point.

        Returns
        -------
        M_q, A_q : ndarray, shape (n, k, k)
            Summed term by term in the order of the symbols (elementwise, so a point's numbers do not depend on the
            other points of the stack).
        """
        n = points.shape[0]
        M = np.broadcast_to(self.M_q0, (n, *self.M_q0.shape)).copy()
        A = np.broadcast_to(self.A_q0, (n, *self.A_q0.shape)).copy()
        for s in range(len(self.symbols)):
            p = points[:, s, None, None]
            M += p * self.M_qs[s]
            A += p * self.A_qs[s]
        return M, A


def _dense(entries: Mapping[tuple[int, int], Any], rows: int, cols: int) -> Array:
    out = np.zeros((rows, cols))
    for (i, j), v in entries.items():
        out[i, j] = float(v)
    return out


def build_structure(topology: Topology, model: Model, symbols: Sequence[str]) -> Structure:
    """The affine structure of a model in the given (non-teeth) symbols.

    Parameters
    ----------
    topology : Topology
        The drivetrain with every symbol valued (the structure's own point: its teeth and zero pattern).
    model : Model
        ``build_model(topology, symbolic=False)``: its J_x and labels.
    symbols : sequence of str
        Symbols of inertias, dampings or stiffnesses (not teeth counts).

    Returns
    -------
    Structure

    Raises
    ------
    AssertionError
        When the affine form does not give Step I's matrices back at the topology's own values (it always does for
        the engine's components; the check guards the argument above against a change of Step I).
    """
    values = symbol_values(topology)
    base: dict[str, sympy.Rational | None] = dict(values)
    for s in symbols:
        base[s] = sympy.Integer(0)
    zero = assemble(topology, NumericArithmetic(base))
    n = len(zero.states)
    k = len(model.coordinates)
    J = np.asarray(model.J_x.numeric, dtype=float).reshape(n, k)
    mass0 = np.array([float(m) for m in zero.mass])
    A0 = _dense(zero.A_bar, n, n)
    dm, dA = [], []
    exact_mass = list(zero.mass)
    exact_A = dict(zero.A_bar)
    for s in symbols:
        unit = dict(base)
        unit[s] = sympy.Integer(1)
        one = assemble(topology, NumericArithmetic(unit))
        dm.append(np.array([float(a - b) for a, b in zip(one.mass, zero.mass, strict=True)]))
        keys = set(one.A_bar) | set(zero.A_bar)
        delta = {key: one.A_bar.get(key, 0) - zero.A_bar.get(key, 0) for key in keys}
        dA.append(_dense(delta, n, n))
        value = values[s]
        assert value is not None
        v = QQ(int(value.p), int(value.q))  # the engine's exact rationals (python-flint's fmpq)
        exact_mass = [m + v * (a - b) for m, a, b in zip(exact_mass, one.mass, zero.mass, strict=True)]
        for key, d in delta.items():
            exact_A[key] = exact_A.get(key, 0) + v * d
    actual = assemble(topology, NumericArithmetic(dict(values)))
    assert exact_mass == list(actual.mass), "M_bar is not affine in the varied symbols"
    assert {key: e for key, e in exact_A.items() if e != 0} == dict(actual.A_bar), "A_bar is not affine"
    B_bar = _dense(zero.B_bar, n, len(zero.inputs))
    C_bar = _dense(zero.C_bar, len(zero.outputs), n)
    p = len(symbols)
    return Structure(
        symbols=tuple(symbols),
        states=tuple(st.id for st in zero.states),
        state_kinds=tuple(st.kind for st in zero.states),
        coordinates=tuple(model.coordinates),
        inputs=tuple(u.id for u in zero.inputs),
        outputs=tuple(y.id for y in zero.outputs),
        J_x=J,
        M_q0=J.T @ (mass0[:, None] * J),
        A_q0=J.T @ A0 @ J,
        M_qs=np.array([J.T @ (d[:, None] * J) for d in dm]).reshape(p, k, k),
        A_qs=np.array([J.T @ d @ J for d in dA]).reshape(p, k, k),
        B_q=J.T @ B_bar,
        C=C_bar @ J,
    )
