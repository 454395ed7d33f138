"""Mode tracking by shape: follow each mode across the points of a grid with the modal assurance criterion.

At each point the modes are listed as ``gearspace.analysis`` lists them (rigid first, then by frequency), so where
two frequencies cross, "mode 2" of the list jumps from one shape to the other. A *track* follows one shape instead:
each point is matched to a neighbour (its *parent*) by the MAC between their shapes x = J_x v,

    MAC(a, b) = |a^H b|^2 / ((a^H a) (b^H b))     (1 for the same shape at any scale, 0 for orthogonal shapes),

the pairing of the point's modes with the parent's that maximizes the total MAC (the best match of each mode when
those are distinct, else ``scipy.optimize.linear_sum_assignment``), and each mode takes over its parent mode's track.
A mode left without a partner (the parent has fewer modes, e.g. an overdamped pair became two real modes) starts a
new track.

Parents (:func:`grid_parents`): in a 1-D sweep the previous point. In a grid (C order, the last parameter fastest)
the previous point along the last axis; the first point of a line is matched to the first point of the line before
it (one step back along the last axis that is not at its start). So the parents form a spanning tree of the grid:
each point's track ids follow its line, and lines are tied together through their first points. Only the tree's
edges are compared, not every neighbour: tracks are consistent along the last axis and along the first column, and
elsewhere are as good as a chain of matches through that column. Sampled designs have no neighbours: no tracks.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import linear_sum_assignment

__all__ = ["grid_parents", "modal_assurance", "pair_modes", "propagate_tracks", "track_modes"]

BLOCK = 4096  # points per block of MAC matrices


def grid_parents(shape: tuple[int, ...]) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """The parent of each point of a grid in C order, and each point's depth in the tree of parents.

    Parameters
    ----------
    shape : tuple of int
        The grid's shape.

    Returns
    -------
    parents : ndarray of int
        The flat index of each point's parent; -1 for the first point.
    depth : ndarray of int
        The number of steps to the first point (the sum of the grid indices).

    Examples
    --------
    >>> grid_parents((2, 3))[0].tolist()
    [-1, 0, 1, 0, 3, 4]
    """
    n = int(np.prod(shape))
    index = np.stack(np.unravel_index(np.arange(n), shape), axis=1) if n else np.zeros((0, len(shape)), np.intp)
    parents = np.full(n, -1, dtype=np.intp)
    strides = np.array([int(np.prod(shape[a + 1 :])) for a in range(len(shape))], dtype=np.intp)
    done = np.zeros(n, dtype=bool)
    for axis in range(len(shape) - 1, -1, -1):
        later_zero = np.all(index[:, axis + 1 :] == 0, axis=1) if axis + 1 < len(shape) else np.ones(n, bool)
        pick = ~done & later_zero & (index[:, axis] > 0)
        parents[pick] = np.flatnonzero(pick) - strides[axis]
        done |= pick
    depth = index.sum(axis=1).astype(np.intp) if n else np.zeros(0, np.intp)
    return parents, depth


def modal_assurance(a: NDArray[np.complex128], b: NDArray[np.complex128]) -> NDArray[np.float64]:
    """The MAC between every mode of ``a`` and every mode of ``b``, point by point.

    Parameters
    ----------
    a, b : ndarray of complex, shape (n, states, K)
        Shapes (columns), at any scale; a zero column (no mode) has MAC 0 with everything.

    Returns
    -------
    ndarray of float, shape (n, K, K)
        ``mac[p, i, j]`` between mode i of ``a`` and mode j of ``b`` at point p.
    """
    na = np.sum(np.abs(a) ** 2, axis=1)
    nb = np.sum(np.abs(b) ** 2, axis=1)
    cross = np.abs(np.einsum("nsi,nsj->nij", a.conj(), b)) ** 2
    denominator = na[:, :, None] * nb[:, None, :]
    with np.errstate(invalid="ignore", divide="ignore"):
        out = np.where(denominator > 0, cross / np.where(denominator > 0, denominator, 1.0), 0.0)
    return np.asarray(out, dtype=float)


def _pairing(mac: NDArray[np.float64], n_parent: int, n_child: int) -> NDArray[np.intp]:
    """For each child mode, the parent mode it continues (-1: none), maximizing the total MAC."""
    out = np.full(mac.shape[1], -1, dtype=np.intp)
    if n_parent == 0 or n_child == 0:
        return out
    rows, cols = linear_sum_assignment(mac[:n_parent, :n_child], maximize=True)
    out[cols] = rows
    return out


def pair_modes(
    parent_shapes: NDArray[np.complex128],
    child_shapes: NDArray[np.complex128],
    n_parent: NDArray[np.intp],
    n_child: NDArray[np.intp],
) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
    """Pair the modes of each child point with those of its parent by shape (the MAC summed at its largest).

    Parameters
    ----------
    parent_shapes, child_shapes : ndarray of complex, shape (pairs, states, K)
        The shapes of the parents and of the children, pair by pair (zero columns past their modes).
    n_parent, n_child : ndarray of int
        The number of modes of each.

    Returns
    -------
    pairing : ndarray of int, shape (pairs, K)
        For each child mode, the parent mode it continues (-1: none).
    mac : ndarray of float, shape (pairs, K)
        The MAC of each child mode with that parent mode (NaN: none).
    """
    m, _, K = child_shapes.shape
    pairing = np.full((m, K), -1, dtype=np.intp)
    mac_out = np.full((m, K), np.nan)
    if K == 0:
        return pairing, mac_out
    for start in range(0, m, BLOCK):
        rows = slice(start, start + BLOCK)
        mac = modal_assurance(parent_shapes[rows], child_shapes[rows])
        nc, npar = n_child[rows], n_parent[rows]
        full = (nc == K) & (npar == K)
        best = np.argmax(mac, axis=1)  # per child mode, its best parent mode
        distinct = np.all(np.sort(best, axis=1) == np.arange(K), axis=1)
        fast = full & distinct
        block = np.where(fast[:, None], best, -1)
        for j in np.flatnonzero(~fast):
            block[j] = _pairing(mac[j], int(npar[j]), int(nc[j]))
        got = np.take_along_axis(mac, np.maximum(block, 0)[:, None, :], axis=1)[:, 0, :]
        pairing[rows] = block
        mac_out[rows] = np.where(block >= 0, got, np.nan)
    return pairing, mac_out


def propagate_tracks(
    pairing: NDArray[np.intp], n_modes: NDArray[np.intp], parents: NDArray[np.intp], depth: NDArray[np.intp]
) -> NDArray[np.intp]:
    """Number the tracks: each mode takes over the track of the parent mode it is paired with, else a new one.

    Parameters
    ----------
    pairing : ndarray of int, shape (points, K)
        From :func:`pair_modes`, per point (-1 where a mode has no parent mode).
    n_modes : ndarray of int
        The number of modes at each point.
    parents, depth : ndarray of int
        From :func:`grid_parents`.

    Returns
    -------
    ndarray of int, shape (points, K)
        The track of each mode (-1 past ``n_modes``), numbered from 0 in order of appearance, level by level of the
        tree of parents (deterministic).
    """
    n, K = pairing.shape
    tracks = np.full((n, K), -1, dtype=np.intp)
    valid = np.arange(K)[None, :] < n_modes[:, None]
    next_id = 0
    order = np.argsort(depth, kind="stable")
    levels = np.split(order, np.flatnonzero(np.diff(depth[order])) + 1) if n else []
    for level in levels:
        par = parents[level]
        has_parent = par >= 0
        inherited = np.full((len(level), K), -1, dtype=np.intp)
        if has_parent.any():
            p = pairing[level[has_parent]]
            from_parent = np.take_along_axis(tracks[par[has_parent]], np.maximum(p, 0), axis=1)
            inherited[has_parent] = np.where(p >= 0, from_parent, -1)
        new = valid[level] & (inherited < 0)
        count = int(new.sum())
        inherited[new] = next_id + np.arange(count)  # row by row, in order
        next_id += count
        tracks[level] = np.where(valid[level], inherited, -1)
    return tracks


def track_modes(
    shapes: NDArray[np.complex128], n_modes: NDArray[np.intp], parents: NDArray[np.intp], depth: NDArray[np.intp]
) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
    """Follow the modes of every point from its parent by shape (:func:`pair_modes`, then :func:`propagate_tracks`).

    Parameters
    ----------
    shapes : ndarray of complex, shape (points, states, K)
        The modes' shapes, in the order of the list at each point (zero columns past ``n_modes``).
    n_modes : ndarray of int
        The number of modes at each point (0 for a point without a model: it starts no track and its children
        start new ones).
    parents, depth : ndarray of int
        From :func:`grid_parents`.

    Returns
    -------
    tracks : ndarray of int, shape (points, K)
        The track of each mode (-1 past ``n_modes``); tracks are numbered from 0 in order of appearance.
    mac : ndarray of float, shape (points, K)
        The MAC of each mode with the parent mode it continues (NaN where it starts a track).
    """
    n, _, K = shapes.shape
    pairing = np.full((n, K), -1, dtype=np.intp)
    mac = np.full((n, K), np.nan)
    child = np.flatnonzero(parents >= 0)
    if len(child):
        pairing[child], mac[child] = pair_modes(
            shapes[parents[child]], shapes[child], n_modes[parents[child]], n_modes[child]
        )
    return propagate_tracks(pairing, n_modes, parents, depth), mac
