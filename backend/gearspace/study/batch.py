"""One chunk of a study's points, evaluated: in batch on a :class:`~gearspace.study.structure.Structure`, or exactly.

A chunk is what an executor runs (:func:`evaluate_chunk` of a :class:`ChunkTask`, both picklable): its numbers
depend only on the task, never on where it runs, so the same chunking gives the same bits on any executor.

- **Batch**: M_q and A_q of every point as stacks, ``numpy.linalg.solve`` for A (and B), ``numpy.linalg.eig`` on
  the stack, the eigenvalues classified and ordered as ``gearspace.analysis`` lists modes
  (:func:`gearspace.analysis.eigen.classify_eigenvalues`), the shapes x = J_x v; DC gains as
  ``gearspace.analysis.gains`` computes them (``D - C A^-1 B`` in batch where no mode is rigid, else the group
  inverse point by point).
- **Exact**: ``build_model(symbolic=False)`` of the document with the point's values, then
  ``gearspace.analysis.linear_model``: a point whose values make the model invalid records its first error.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..analysis import AnalysisError, linear_model
from ..analysis.eigen import CONJUGATE, OSCILLATING, REAL, RIGID, classify_eigenvalues
from ..analysis.gains import steady_state_gains
from ..core import TopologyError, build_model
from .outputs import DcGainOutput, EntryOutput, ModesOutput, Output
from .structure import Structure, with_values
from .tracking import pair_modes

__all__ = ["ChunkResult", "ChunkTask", "evaluate_chunk"]

Array = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]
KIND_CODES = {"rigid": RIGID, "real": REAL, "oscillating": OSCILLATING}


@dataclass(frozen=True)
class ChunkTask:
    """A chunk of points and how to evaluate them.

    Attributes
    ----------
    index : ndarray of int
        The points' indices in the study.
    points : ndarray, shape (n, parameters)
        The values of every varied symbol, one row per point.
    symbols : tuple of str
        The varied symbols (the columns of ``points``).
    integer : frozenset of str
        The symbols written into a document as integers (teeth counts).
    outputs : tuple of Output
        What to compute.
    shapes : bool
        Whether to keep the mode shapes (for tracking).
    structure : Structure or None
        The batch path's structure; ``None``: every point exactly, one by one, from ``document``.
    document : dict or None
        The study's document (the exact path).
    parents : ndarray of int or None
        For tracking in the chunk: per point, the row of its parent in this chunk (-1: none here). Given, the chunk
        pairs those modes by shape itself and returns only the shapes of the rows in ``keep``.
    keep : ndarray of bool or None
        The rows whose shapes the study needs to pair across chunks.
    """

    index: NDArray[np.intp]
    points: Array
    symbols: tuple[str, ...]
    integer: frozenset[str]
    outputs: tuple[Output, ...]
    shapes: bool
    structure: Structure | None = None
    document: Mapping[str, Any] | None = None
    parents: NDArray[np.intp] | None = None
    keep: NDArray[np.bool_] | None = None


@dataclass
class ChunkResult:
    """What a chunk gives, point by point (rows in the order of the task's points).

    Attributes
    ----------
    index : ndarray of int
        The points' indices in the study.
    exact : bool
        Whether the points were computed exactly one by one (else in batch).
    n_modes : ndarray of int
        The number of listed modes per point (0 for a failed point).
    eigenvalues : ndarray of complex, shape (n, K)
        The listed modes' eigenvalues, in the analysis's order (NaN past ``n_modes``).
    kinds : ndarray of int8, shape (n, K)
        Their kinds (the codes of ``classify_eigenvalues``; -1 past ``n_modes``).
    shapes : ndarray of complex, shape (n, states, K) or None
        x = J_x v per mode (any scale), when asked.
    values : dict of str to ndarray
        Per DC gain or entry output, its value per point (NaN for a failed point).
    error_code, error_message : list of str or None
        Per point, the first error of a point without a model.
    pairing, pair_mac : ndarray or None
        With the task's ``parents``: per point, the parent mode each mode continues (-1: none) and its MAC
        (:func:`gearspace.study.tracking.pair_modes`); then ``shapes`` holds only the rows ``shape_rows``.
    shape_rows : ndarray of int or None
        The rows whose shapes ``shapes`` holds (None: every row).
    """

    index: NDArray[np.intp]
    exact: bool
    n_modes: NDArray[np.intp]
    eigenvalues: ComplexArray
    kinds: NDArray[np.int8]
    shapes: ComplexArray | None
    values: dict[str, Array] = field(default_factory=dict)
    error_code: list[str | None] = field(default_factory=list)
    error_message: list[str | None] = field(default_factory=list)
    pairing: NDArray[np.intp] | None = None
    pair_mac: Array | None = None
    shape_rows: NDArray[np.intp] | None = None


def point_values(symbols: Sequence[str], row: Array, integer: frozenset[str]) -> dict[str, float | int]:
    """The values of one point as a document writes them (teeth counts as integers).

    Parameters
    ----------
    symbols : sequence of str
        The varied symbols.
    row : ndarray
        Their values.
    integer : frozenset of str
        The symbols written as integers.
    """
    return {
        s: (int(v) if s in integer and float(v).is_integer() else float(v)) for s, v in zip(symbols, row, strict=True)
    }


def evaluate_chunk(task: ChunkTask) -> ChunkResult:
    """Evaluate one chunk (in batch when the task has a structure, else exactly point by point).

    Parameters
    ----------
    task : ChunkTask
        The chunk.

    Returns
    -------
    ChunkResult
    """
    result = _batch(task, task.structure) if task.structure is not None else _exact(task)
    if task.parents is not None and result.shapes is not None:
        _pair_in_chunk(task.parents, task.keep, result)
    return result


def _pair_in_chunk(parents: NDArray[np.intp], keep: NDArray[np.bool_] | None, result: ChunkResult) -> None:
    """Pair each point's modes with its parent's where both are in the chunk; keep only the shapes needed later."""
    shapes = result.shapes
    assert shapes is not None
    n, _, K = shapes.shape
    result.pairing = np.full((n, K), -1, dtype=np.intp)
    result.pair_mac = np.full((n, K), np.nan)
    child = np.flatnonzero(parents >= 0)
    if len(child):
        par = parents[child]
        pairing, mac = pair_modes(shapes[par], shapes[child], result.n_modes[par], result.n_modes[child])
        result.pairing[child], result.pair_mac[child] = pairing, mac
    rows = np.flatnonzero(keep) if keep is not None else np.zeros(0, dtype=np.intp)
    result.shapes = shapes[rows]
    result.shape_rows = rows


def _batch(task: ChunkTask, st: Structure) -> ChunkResult:
    n = task.points.shape[0]
    columns = [task.symbols.index(s) for s in st.symbols]
    P = np.ascontiguousarray(task.points[:, columns])
    M_q, A_q = st.matrices(P)
    A: Array = np.asarray(np.linalg.solve(M_q, A_q), dtype=float)
    want_modes = any(isinstance(o, ModesOutput) for o in task.outputs)
    want_b = any(isinstance(o, DcGainOutput) or (isinstance(o, EntryOutput) and o.matrix == "B") for o in task.outputs)
    B: Array | None = (
        np.asarray(np.linalg.solve(M_q, np.broadcast_to(st.B_q, (n, *st.B_q.shape))), dtype=float) if want_b else None
    )
    k = len(st.coordinates)
    need_eig = want_modes or any(isinstance(o, DcGainOutput) for o in task.outputs)  # gains: which are rigid
    w, v = np.linalg.eig(A) if need_eig else (np.zeros((n, 0), complex), np.zeros((n, 0, 0), complex))
    codes, lam, order = classify_eigenvalues(w)
    listed = codes != CONJUGATE
    n_modes = listed.sum(axis=1).astype(np.intp)
    K = int(n_modes.max()) if n > 0 else 0
    sorted_codes = np.take_along_axis(codes, order, axis=1)[:, :K]
    sorted_lam = np.take_along_axis(lam, order, axis=1)[:, :K]
    mask = np.arange(K)[None, :] < n_modes[:, None]
    eig = np.where(mask, sorted_lam, np.nan + 0j)
    kinds = np.where(mask, sorted_codes, -1).astype(np.int8)
    shapes = None
    if task.shapes and want_modes:
        vecs = np.take_along_axis(v, order[:, None, :], axis=2)[:, :, :K]
        shapes = np.einsum("sk,nkm->nsm", st.J_x, vecs) if k else np.zeros((n, len(st.states), K), complex)
        shapes = np.where(mask[:, None, :], shapes, 0)
    result = ChunkResult(task.index, False, n_modes, eig, kinds, shapes)
    rigid = (codes == RIGID).any(axis=1)
    D = np.zeros((len(st.outputs), len(st.inputs)))
    gains: Array | None = None
    for o in task.outputs:
        if isinstance(o, DcGainOutput):
            assert B is not None
            if gains is None:
                gains = _gains(A, B, st.C, D, rigid)
            result.values[o.name] = gains[:, st.outputs.index(o.output), st.inputs.index(o.input)].copy()
        elif isinstance(o, EntryOutput):
            result.values[o.name] = _entry(o, st, A, B, n)
    result.error_code = [None] * n
    result.error_message = [None] * n
    return result


def _gains(A: Array, B: Array, C: Array, D: Array, rigid: NDArray[np.bool_]) -> Array:
    n = A.shape[0]
    out = np.empty((n, *D.shape))
    free = ~rigid
    if free.any():
        try:
            out[free] = D - C @ np.linalg.solve(A[free], B[free])
        except np.linalg.LinAlgError:  # a singular A the tolerance did not call rigid: the careful path
            rigid = np.ones(n, dtype=bool)
    for i in np.flatnonzero(rigid):
        g = steady_state_gains(A[i], B[i], C, D)
        out[i] = np.nan if g is None else g
    return out


def _entry(o: EntryOutput, st: Structure, A: Array, B: Array | None, n: int) -> Array:
    if o.matrix == "A":
        return A[:, st.coordinates.index(o.row), st.coordinates.index(o.column)].copy()
    if o.matrix == "B":
        assert B is not None
        return B[:, st.coordinates.index(o.row), st.inputs.index(o.column)].copy()
    if o.matrix == "C":
        return np.full(n, st.C[st.outputs.index(o.row), st.coordinates.index(o.column)])
    return np.zeros(n)  # D = 0: no feedthrough in a drivetrain's model


def _exact(task: ChunkTask) -> ChunkResult:
    assert task.document is not None
    n = task.points.shape[0]
    per_point: list[tuple[list[complex], list[int], list[NDArray[np.complex128]], dict[str, float]]] = []
    codes: list[str | None] = []
    messages: list[str | None] = []
    states: tuple[str, ...] = ()
    want_modes = any(isinstance(o, ModesOutput) for o in task.outputs)
    for row in task.points:
        values = point_values(task.symbols, row, task.integer)
        try:
            model = build_model(with_values(task.document, values), symbolic=False)
            lm = linear_model(model)
        except TopologyError as exc:
            first = next((d for d in exc.diagnostics if d.is_error), exc.diagnostics[0])
            codes.append(first.code.value)
            messages.append(first.message)
            per_point.append(([], [], [], {o.name: np.nan for o in task.outputs if not isinstance(o, ModesOutput)}))
            continue
        except AnalysisError as exc:
            codes.append("invalid_request")
            messages.append(str(exc))
            per_point.append(([], [], [], {o.name: np.nan for o in task.outputs if not isinstance(o, ModesOutput)}))
            continue
        states = lm.states
        modes = lm.modes() if want_modes else ()
        lams = [m.eigenvalue for m in modes]
        kinds = [KIND_CODES[m.kind] for m in modes]
        shapes = [np.array([m.shape.get(s, 0j) for s in lm.states], dtype=complex) for m in modes]
        out: dict[str, float] = {}
        gains = lm.dc_gains() if any(isinstance(o, DcGainOutput) for o in task.outputs) else None
        for o in task.outputs:
            if isinstance(o, DcGainOutput):
                out[o.name] = (
                    np.nan if gains is None else float(gains[lm.outputs.index(o.output), lm.inputs.index(o.input)])
                )
            elif isinstance(o, EntryOutput):
                matrix = getattr(lm, o.matrix)
                rows = lm.outputs if o.matrix in ("C", "D") else lm.coordinates
                cols = lm.inputs if o.matrix in ("B", "D") else lm.coordinates
                out[o.name] = (
                    float(matrix[rows.index(o.row), cols.index(o.column)])
                    if o.row in rows and o.column in cols
                    else np.nan  # a coordinate this point's structure does not have
                )
        codes.append(None)
        messages.append(None)
        per_point.append((lams, kinds, shapes, out))
    n_modes = np.array([len(p[0]) for p in per_point], dtype=np.intp)
    K = int(n_modes.max()) if n else 0
    eig = np.full((n, K), np.nan + 0j)
    kinds_out = np.full((n, K), -1, dtype=np.int8)
    ns = max((len(p[2][0]) for p in per_point if p[2]), default=len(states))
    shapes_out = np.zeros((n, ns, K), dtype=complex) if task.shapes and want_modes else None
    for i, (lams, kinds, shapes, _) in enumerate(per_point):
        eig[i, : len(lams)] = lams
        kinds_out[i, : len(kinds)] = kinds
        if shapes_out is not None:
            for j, x in enumerate(shapes):
                shapes_out[i, : len(x), j] = x
    result = ChunkResult(task.index, True, n_modes, eig, kinds_out, shapes_out)
    for o in task.outputs:
        if not isinstance(o, ModesOutput):
            result.values[o.name] = np.array([p[3][o.name] for p in per_point], dtype=float)
    result.error_code = codes
    result.error_message = messages
    return result
