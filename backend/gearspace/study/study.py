"""A parameter study: the points of a design, planned into chunks, run on an executor, gathered into a table.

:func:`study` (or :class:`Study` and :meth:`Study.run`) takes a document, the parameters to vary, the design and
the outputs, and gives a :class:`StudyResult` (``to_dataframe()``, ``to_dataset()``). docs/studies.md explains the
plan: points whose varied inertias, dampings and stiffnesses are all positive are solved in batch on one structure
per combination of teeth values (:mod:`gearspace.study.structure`); the others (a value <= 0, which may change the
structure or be invalid), the points of a teeth combination with fewer than :data:`MIN_BATCH` points, and every
point of a group whose structure cannot be built are computed exactly one by one with ``build_model``.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import Executor, ProcessPoolExecutor
from dataclasses import dataclass
from os import PathLike
from typing import Any, Literal

import numpy as np
import pandas as pd
import xarray as xr
from numpy.typing import NDArray

from ..core import Topology, TopologyError, build_model, load
from ..core.build import read_document
from ..core.parse import symbol_values
from .batch import ChunkResult, ChunkTask, evaluate_chunk, point_values
from .outputs import DcGainOutput, EntryOutput, ModesOutput, Output, read_outputs
from .parameters import MAX_POINTS, Parameter, StudyError, check_parameters, design_points, grid_shape, parameters_from
from .structure import Structure, build_structure, with_values
from .tracking import grid_parents, pair_modes, propagate_tracks

__all__ = ["DEFAULT_CHUNK_SIZE", "EXACT_CHUNK_SIZE", "MIN_BATCH", "Study", "StudyResult", "study"]

DEFAULT_CHUNK_SIZE = 4096  # points per batch chunk: scheduling a chunk costs far less than computing it
EXACT_CHUNK_SIZE = 32  # points per chunk of exact, one-by-one points (a few ms each)
MIN_BATCH = 8  # a teeth combination with fewer points is computed exactly (building its structure costs as much)
KIND_NAMES = np.array(["rigid", "real", "oscillating"], dtype=object)
ExecutorChoice = Literal["serial", "processes"] | Executor | None
DocumentSource = Mapping[str, Any] | str | PathLike[str] | Topology


def _document(source: DocumentSource) -> dict[str, Any]:
    if isinstance(source, Topology):
        return source.to_document()
    if isinstance(source, (str, PathLike)):
        doc = read_document(source)
        if not isinstance(doc, dict):
            raise StudyError("document", f"{source} does not hold a topology document (a JSON object)")
        return doc
    if not isinstance(source, Mapping):
        raise StudyError("document", f"a study's document is a dict, a path or a Topology, not {type(source).__name__}")
    return dict(source)


class Study:
    """A parameter study of a drivetrain: checked and planned on construction, computed by :meth:`run`.

    Parameters
    ----------
    document : dict, str, os.PathLike or Topology
        The base drivetrain (every symbol not varied needs a value).
    vary : sequence of Parameter, dict or str
        The varied symbols (:meth:`Parameter.from_spec`).
    design : {"grid", "random", "lhs", "sobol"}
        How the points are placed (:func:`gearspace.study.design_points`).
    samples : int, optional
        The number of points of a sampled design.
    seed : int, optional
        The seed of a sampled design.
    outputs : sequence
        ``"modes"``, ``{"dc_gain": {"input": ..., "output": ...}}``, ``{"entry": {"matrix": "A", "row": ...,
        "column": ...}}``.
    chunk_size : int
        Points per batch chunk (the unit of work an executor runs).
    track : bool
        Follow the modes by shape (grids only; :mod:`gearspace.study.tracking`).

    Raises
    ------
    StudyError
        With the field in the message: a parameter, the design, the samples, an output; a document that cannot be
        read (``document``), symbols without a value that are not varied (``document``).
    """

    def __init__(
        self,
        document: DocumentSource,
        vary: Sequence[Parameter | Mapping[str, Any] | str],
        *,
        design: str = "grid",
        samples: int | None = None,
        seed: int | None = None,
        outputs: Sequence[str | Mapping[str, Any] | Output] = ("modes",),
        chunk_size: int = DEFAULT_CHUNK_SIZE,
        track: bool = True,
    ) -> None:
        if isinstance(chunk_size, bool) or not isinstance(chunk_size, int) or chunk_size < 1:
            raise StudyError("chunk_size", f"chunk_size is a positive integer, not {chunk_size!r}")
        self.document = _document(document)
        self.parameters = parameters_from(vary)
        try:
            topology = load(self.document)
        except TopologyError as exc:
            try:  # the document's own value of a varied symbol may be what is invalid (a stiffness of 0)
                highs = {p.symbol: p.bounds[1] for p in self.parameters}
                topology = load(
                    with_values(self.document, {k: int(v) if v.is_integer() else v for k, v in highs.items()})
                )
            except TopologyError:
                raise StudyError("document", f"the document is invalid: {exc.diagnostics[0].message}") from None
        self.teeth = check_parameters(self.parameters, topology)
        self.symbols = tuple(p.symbol for p in self.parameters)
        missing = [s for s, v in symbol_values(topology).items() if v is None and s not in self.symbols]
        if missing:
            raise StudyError("document", f"these symbols have no value and are not varied: {', '.join(missing)}")
        self.design = design
        self.points = design_points(self.parameters, design, samples, seed, integer=self.teeth)
        self.shape = grid_shape(self.parameters) if design == "grid" else (len(self.points),)
        self.chunk_size = chunk_size
        self.labels = self._labels(topology)
        self.outputs = read_outputs(outputs, self.labels)
        self.track = track and design == "grid" and any(isinstance(o, ModesOutput) for o in self.outputs)
        empty = np.zeros(0, dtype=np.intp)
        self.tracking: tuple[NDArray[np.intp], NDArray[np.intp], NDArray[np.bool_]] = (empty, empty, empty.astype(bool))

    @classmethod
    def from_points(
        cls,
        document: DocumentSource,
        symbols: Sequence[str],
        points: NDArray[np.float64],
        *,
        outputs: Sequence[str | Mapping[str, Any] | Output] = ("modes",),
        chunk_size: int = DEFAULT_CHUNK_SIZE,
    ) -> Study:
        """A study of given points (no design): e.g. the samples of a sensitivity analysis.

        Parameters
        ----------
        document : dict, str, os.PathLike or Topology
            The base drivetrain.
        symbols : sequence of str
            The varied symbols, the columns of ``points``.
        points : ndarray, shape (n, len(symbols))
            The values, one row per point (finite numbers).
        outputs : sequence
            What to compute (as :class:`Study`).
        chunk_size : int
            Points per batch chunk.

        Returns
        -------
        Study
            Its design is ``"points"`` (no grid: no tracking, no ``to_dataset``).

        Raises
        ------
        StudyError
            As :class:`Study`; ``points`` for an array of the wrong shape, not finite, or more than
            :data:`~gearspace.study.MAX_POINTS` rows.
        """
        array = np.asarray(points, dtype=float)
        if array.ndim != 2 or array.shape[1] != len(symbols) or not np.isfinite(array).all():
            raise StudyError("points", f"points is a finite array of shape (n, {len(symbols)}), not {array.shape}")
        if array.shape[0] > MAX_POINTS or array.shape[0] < 1:
            raise StudyError("points", f"a study has 1 to {MAX_POINTS:,} points, not {array.shape[0]:,}")
        vary = [Parameter(s, [float(array[:, j].min()), float(array[:, j].max())]) for j, s in enumerate(symbols)]
        self = cls(document, vary, design="random", samples=1, outputs=outputs, chunk_size=chunk_size, track=False)
        self.design = "points"
        self.points = array
        self.shape = (len(array),)
        return self

    def _labels(self, topology: Topology) -> dict[str, tuple[tuple[str, ...], tuple[str, ...]]]:
        """The labels of A, B, C, D: of the model at the first point (or at the document's values)."""
        for row in self.points[:1]:
            try:
                model = build_model(with_values(self.document, self._values(row)), symbolic=False)
                break
            except TopologyError:
                pass
        else:
            try:
                model = build_model(topology, symbolic=True, numeric=False)
            except TopologyError as exc:
                raise StudyError("document", f"no model: {exc.diagnostics[0].message}") from None
        q = tuple(model.coordinates)
        u = tuple(x.id for x in model.inputs)
        y = tuple(x.id for x in model.outputs)
        return {"A": (q, q), "B": (q, u), "C": (y, q), "D": (y, u)}

    def _values(self, row: NDArray[np.float64]) -> dict[str, float | int]:
        return point_values(self.symbols, row, self.teeth)

    @property
    def n_points(self) -> int:
        """The number of points."""
        return int(self.points.shape[0])

    def plan(self) -> list[ChunkTask]:
        """The chunks of the study, in a fixed order (the same for every executor).

        Returns
        -------
        list of ChunkTask
            Batch chunks (one structure per combination of teeth values, ``chunk_size`` points each) and exact
            chunks (:data:`EXACT_CHUNK_SIZE` points each).
        """
        teeth_cols = [j for j, s in enumerate(self.symbols) if s in self.teeth]
        other = [s for s in self.symbols if s not in self.teeth]
        other_cols = [j for j, s in enumerate(self.symbols) if s not in self.teeth]
        positive = np.all(self.points[:, other_cols] > 0, axis=1) if other_cols else np.ones(self.n_points, bool)
        exact = list(np.flatnonzero(~positive))
        batch_groups: list[tuple[Structure, NDArray[np.intp]]] = []
        candidates = np.flatnonzero(positive)
        if len(candidates):
            if teeth_cols:
                _, inverse = np.unique(self.points[candidates][:, teeth_cols], axis=0, return_inverse=True)
                inverse = np.asarray(inverse).reshape(-1)
            else:
                inverse = np.zeros(len(candidates), dtype=np.intp)
            for g in range(int(inverse.max()) + 1):
                members = candidates[inverse == g]
                structure = self._structure(members[0], other) if len(members) >= MIN_BATCH else None
                if structure is None:
                    exact += list(members)
                else:
                    batch_groups.append((structure, members))
        tasks: list[ChunkTask] = []
        shapes = self.track
        for structure, members in batch_groups:
            for start in range(0, len(members), self.chunk_size):
                index = members[start : start + self.chunk_size]
                tasks.append(
                    ChunkTask(index, self.points[index], self.symbols, self.teeth, self.outputs, shapes, structure)
                )
        exact_index = np.array(sorted(exact), dtype=np.intp)
        for start in range(0, len(exact_index), EXACT_CHUNK_SIZE):
            index = exact_index[start : start + EXACT_CHUNK_SIZE]
            tasks.append(
                ChunkTask(
                    index, self.points[index], self.symbols, self.teeth, self.outputs, shapes, None, self.document
                )
            )
        if self.track:
            tasks = self._tracking_plan(tasks)
        return tasks

    def _tracking_plan(self, tasks: list[ChunkTask]) -> list[ChunkTask]:
        """Tell each chunk which of its points have their parent in it (paired there) and which shapes to return.

        The pairs whose parent is in another chunk (a chunk's first point, a line's start) are paired by
        :meth:`StudyResult.gather` from the shapes the chunks return for them.
        """
        parents, depth = grid_parents(self.shape)
        chunk_of = np.empty(self.n_points, dtype=np.intp)
        local = np.empty(self.n_points, dtype=np.intp)
        for c, t in enumerate(tasks):
            chunk_of[t.index] = c
            local[t.index] = np.arange(len(t.index))
        has = parents >= 0
        cross = has & (chunk_of[np.maximum(parents, 0)] != chunk_of)
        needed = cross.copy()
        needed[parents[cross]] = True
        self.tracking = (parents, depth, cross)
        out = []
        for t in tasks:
            par = parents[t.index]
            inside = (par >= 0) & ~cross[t.index]
            out.append(
                dataclasses.replace(t, parents=np.where(inside, local[np.maximum(par, 0)], -1), keep=needed[t.index])
            )
        return out

    def _structure(self, point: int, symbols: list[str]) -> Structure | None:
        """The structure at one point of a teeth group, or None when the model there does not exist."""
        try:
            topology = load(with_values(self.document, self._values(self.points[point])))
            model = build_model(topology, symbolic=False)
        except TopologyError:
            return None  # its points are computed one by one, each recording its failure
        return build_structure(topology, model, symbols)

    def run(
        self,
        executor: ExecutorChoice = None,
        *,
        workers: int | None = None,
        progress: Callable[[int, int], None] | None = None,
    ) -> StudyResult:
        """Compute every point.

        Parameters
        ----------
        executor : {"serial", "processes"}, concurrent.futures.Executor or None
            Where the chunks run: in this process, in a ``ProcessPoolExecutor`` of ``workers`` processes (default
            the CPUs), or on a given executor (its ``submit``). ``None``: processes when the machine has more than
            one CPU and the study more than one chunk, else serial. The results are the same to the last bit on
            every executor.
        workers : int, optional
            The number of processes of ``"processes"``.
        progress : callable, optional
            Called as ``progress(points_done, points_total)`` when a chunk has finished (in this process, in the
            chunks' order), and once at the start with 0.

        Returns
        -------
        StudyResult
        """
        tasks = self.plan()
        total = sum(len(t.index) for t in tasks)
        done = 0

        def finished(chunk: ChunkResult, task: ChunkTask) -> ChunkResult:
            nonlocal done
            done += len(task.index)
            if progress is not None:
                progress(done, total)
            return chunk

        if progress is not None:
            progress(0, total)
        cpus = os.cpu_count() or 1
        if executor is None:
            executor = "processes" if cpus > 1 and len(tasks) > 1 else "serial"
        if executor == "serial":
            chunks = [finished(evaluate_chunk(t), t) for t in tasks]
        elif executor == "processes":
            with ProcessPoolExecutor(max_workers=min(workers or cpus, max(1, len(tasks)))) as pool:
                chunks = [finished(c, t) for c, t in zip(pool.map(evaluate_chunk, tasks), tasks, strict=True)]
        elif isinstance(executor, Executor):
            futures = [executor.submit(evaluate_chunk, t) for t in tasks]
            chunks = [finished(f.result(), t) for f, t in zip(futures, tasks, strict=True)]
        else:
            raise StudyError("executor", f"the executor is 'serial', 'processes' or an Executor, not {executor!r}")
        return StudyResult.gather(self, chunks)


@dataclass(frozen=True)
class StudyResult:
    """The outputs of a study at every point.

    Attributes
    ----------
    parameters : tuple of Parameter
        The varied parameters.
    design : str
        The design.
    shape : tuple of int
        The grid's shape (a sampled design: ``(points,)``).
    points : ndarray, shape (points, parameters)
        The values of the parameters.
    outputs : tuple of Output
        What was computed.
    exact : ndarray of bool
        Per point, computed exactly one by one (else in batch).
    error_code, error_message : ndarray of object
        Per point, the code and message of the error of a point without a model (None where it has one).
    eigenvalues : ndarray of complex, shape (points, K)
        The modes of each point in the analysis's order (NaN past the point's modes).
    kinds : ndarray of int8, shape (points, K)
        Their kinds (0 rigid, 1 real, 2 oscillating; -1 none).
    tracks : ndarray of int or None, shape (points, K)
        The track of each mode (grids, with ``track``).
    track_mac : ndarray or None
        The MAC of each mode with the parent mode it continues.
    values : dict of str to ndarray
        Per DC gain or entry output, its value per point.
    """

    parameters: tuple[Parameter, ...]
    design: str
    shape: tuple[int, ...]
    points: NDArray[np.float64]
    outputs: tuple[Output, ...]
    exact: NDArray[np.bool_]
    error_code: NDArray[np.object_]
    error_message: NDArray[np.object_]
    eigenvalues: NDArray[np.complex128]
    kinds: NDArray[np.int8]
    tracks: NDArray[np.intp] | None
    track_mac: NDArray[np.float64] | None
    values: dict[str, NDArray[np.float64]]

    @classmethod
    def gather(cls, s: Study, chunks: Sequence[ChunkResult]) -> StudyResult:
        """Put the chunks' results together in the order of the points (and track the modes).

        Parameters
        ----------
        s : Study
            The study.
        chunks : sequence of ChunkResult
            Every chunk of :meth:`Study.plan`, evaluated.

        Returns
        -------
        StudyResult
        """
        n = s.n_points
        K = max((c.eigenvalues.shape[1] for c in chunks), default=0)
        eig = np.full((n, K), np.nan + 0j)
        kinds = np.full((n, K), -1, dtype=np.int8)
        n_modes = np.zeros(n, dtype=np.intp)
        exact = np.zeros(n, dtype=bool)
        code = np.full(n, None, dtype=object)
        message = np.full(n, None, dtype=object)
        names = [o.name for o in s.outputs if not isinstance(o, ModesOutput)]
        values = {name: np.full(n, np.nan) for name in names}
        pairing = np.full((n, K), -1, dtype=np.intp)
        pair_mac = np.full((n, K), np.nan)
        ns = max((c.shapes.shape[1] for c in chunks if c.shapes is not None), default=0)
        kept_index: list[NDArray[np.intp]] = []
        kept_shapes: list[NDArray[np.complex128]] = []
        for c in chunks:
            k = c.eigenvalues.shape[1]
            eig[c.index, :k] = c.eigenvalues
            kinds[c.index, :k] = c.kinds
            n_modes[c.index] = c.n_modes
            exact[c.index] = c.exact
            code[c.index] = np.array(c.error_code, dtype=object)
            message[c.index] = np.array(c.error_message, dtype=object)
            for name in names:
                values[name][c.index] = c.values[name]
            if s.track and c.shapes is not None and c.pairing is not None and c.pair_mac is not None:
                pairing[c.index, :k] = c.pairing
                pair_mac[c.index, :k] = c.pair_mac
                rows = c.shape_rows if c.shape_rows is not None else np.arange(len(c.index))
                padded = np.zeros((len(rows), ns, K), dtype=complex)
                padded[:, : c.shapes.shape[1], : c.shapes.shape[2]] = c.shapes
                kept_index.append(c.index[rows])
                kept_shapes.append(padded)
        tracks = mac = None
        if s.track:
            parents, depth, cross = s.tracking
            index = np.concatenate(kept_index) if kept_index else np.zeros(0, dtype=np.intp)
            stack = np.concatenate(kept_shapes) if kept_shapes else np.zeros((0, ns, K), dtype=complex)
            order = np.argsort(index)
            index, stack = index[order], stack[order]
            child = np.flatnonzero(cross)
            if len(child):
                at_child = np.searchsorted(index, child)
                at_parent = np.searchsorted(index, parents[child])
                p, m = pair_modes(stack[at_parent], stack[at_child], n_modes[parents[child]], n_modes[child])
                pairing[child], pair_mac[child] = p, m
            tracks, mac = propagate_tracks(pairing, n_modes, parents, depth), pair_mac
        if not any(isinstance(o, ModesOutput) for o in s.outputs):
            eig, kinds = np.zeros((n, 0), complex), np.zeros((n, 0), np.int8)
        return cls(
            s.parameters, s.design, s.shape, s.points, s.outputs, exact, code, message, eig, kinds, tracks, mac, values
        )

    @property
    def symbols(self) -> tuple[str, ...]:
        """The varied symbols, in the order of the columns of ``points``."""
        return tuple(p.symbol for p in self.parameters)

    @property
    def failed(self) -> NDArray[np.bool_]:
        """Per point, whether it has no model (its error is recorded)."""
        return np.asarray(self.error_code != None, dtype=bool)  # noqa: E711 (elementwise on an object array)

    def frequencies_hz(self) -> NDArray[np.float64]:
        """|lambda| / 2 pi of each listed mode, shape (points, K)."""
        return np.asarray(np.abs(self.eigenvalues) / (2 * np.pi), dtype=float)

    def damping_ratios(self) -> NDArray[np.float64]:
        """-Re lambda / |lambda| of each listed mode (NaN for a rigid mode and past the modes)."""
        with np.errstate(invalid="ignore", divide="ignore"):
            zeta = -self.eigenvalues.real / np.abs(self.eigenvalues)
        return np.asarray(np.where(self.kinds == 0, np.nan, zeta), dtype=float)

    def columns(self) -> dict[str, Any]:
        """Every column of :meth:`to_dataframe`, as arrays of one value per point."""
        cols: dict[str, Any] = {p.symbol: self.points[:, j] for j, p in enumerate(self.parameters)}
        cols["status"] = np.where(self.failed, "failed", "ok").astype(object)
        cols["evaluation"] = np.where(self.exact, "exact", "batch").astype(object)
        cols["error_code"] = self.error_code
        cols["error_message"] = self.error_message
        hz, zeta = self.frequencies_hz(), self.damping_ratios()
        kind_names = np.where(self.kinds >= 0, KIND_NAMES[np.maximum(self.kinds, 0)], np.array(None, dtype=object))
        for i in range(self.eigenvalues.shape[1]):
            cols[f"mode_{i + 1}_hz"] = hz[:, i]
            cols[f"mode_{i + 1}_zeta"] = zeta[:, i]
            cols[f"mode_{i + 1}_kind"] = kind_names[:, i]
        if self.tracks is not None and self.track_mac is not None:
            n_tracks = int(self.tracks.max()) + 1 if self.tracks.size else 0
            rows, modes = np.nonzero(self.tracks >= 0)
            tables = {}
            for name, source in (("hz", hz), ("zeta", zeta), ("mac", self.track_mac)):
                tables[name] = np.full((len(self.points), n_tracks), np.nan)
                tables[name][rows, self.tracks[rows, modes]] = source[rows, modes]
            for t in range(n_tracks):
                for name, table in tables.items():
                    cols[f"track_{t + 1}_{name}"] = table[:, t]
        for o in self.outputs:
            if isinstance(o, (DcGainOutput, EntryOutput)):
                cols[o.name] = self.values[o.name]
        return cols

    def to_dataframe(self) -> pd.DataFrame:
        """One row per point: the parameters, ``status``, ``evaluation``, ``error_code``, ``error_message``, the outputs.

        Returns
        -------
        pandas.DataFrame
            Modes as ``mode_<i>_hz``, ``mode_<i>_zeta``, ``mode_<i>_kind`` in the analysis's order at each point (i
            from 1; NaN / None past a point's modes); on a grid also ``track_<j>_hz``, ``track_<j>_zeta`` and
            ``track_<j>_mac`` (the mode followed by shape); DC gains ``dc_gain_<input>_<output>``; entries
            ``A[row,column]``.
        """
        return pd.DataFrame(self.columns())

    def to_dataset(self) -> xr.Dataset:
        """The results of a grid as an xarray Dataset with the parameters as dimensions.

        Returns
        -------
        xarray.Dataset
            Every column of :meth:`to_dataframe` but the parameters, as a variable over the grid.

        Raises
        ------
        StudyError
            ``design``: for a sampled design (its points are not a grid; use :meth:`to_dataframe`).
        """
        if self.design != "grid":
            raise StudyError("design", f"a {self.design} design is not a grid: use to_dataframe()")
        dims = [p.symbol for p in self.parameters]
        coords = {p.symbol: p.grid_values() for p in self.parameters}
        data = {
            name: (dims, np.asarray(col).reshape(self.shape))
            for name, col in self.columns().items()
            if name not in coords
        }
        return xr.Dataset(data, coords=coords)


def study(
    document: DocumentSource,
    vary: Sequence[Parameter | Mapping[str, Any] | str],
    *,
    design: str = "grid",
    samples: int | None = None,
    seed: int | None = None,
    outputs: Sequence[str | Mapping[str, Any] | Output] = ("modes",),
    executor: ExecutorChoice = None,
    workers: int | None = None,
    chunk_size: int = DEFAULT_CHUNK_SIZE,
    track: bool = True,
    progress: Callable[[int, int], None] | None = None,
) -> StudyResult:
    """Run a parameter study: ``Study(...).run(executor)``.

    Parameters
    ----------
    document : dict, str, os.PathLike or Topology
        The base drivetrain.
    vary : sequence of Parameter, dict or str
        The varied symbols.
    design : {"grid", "random", "lhs", "sobol"}
        How the points are placed.
    samples : int, optional
        Points of a sampled design.
    seed : int, optional
        Seed of a sampled design.
    outputs : sequence
        What to compute at each point (:class:`Study`).
    executor : {"serial", "processes"}, concurrent.futures.Executor or None
        Where the chunks run (:meth:`Study.run`).
    workers : int, optional
        Processes of ``"processes"``.
    chunk_size : int
        Points per batch chunk.
    track : bool
        Follow the modes by shape on a grid.
    progress : callable, optional
        ``progress(points_done, points_total)`` as chunks finish (:meth:`Study.run`).

    Returns
    -------
    StudyResult

    Raises
    ------
    StudyError
        As :class:`Study` says.

    Examples
    --------
    >>> import gearspace
    >>> from gearspace.study import study
    >>> result = study(gearspace.example("paper_fig3"), [{"symbol": "k", "values": [2500, 5000]}], executor="serial")
    >>> frame = result.to_dataframe()
    >>> [round(f, 2) for f in frame["mode_3_hz"]]
    [5.68, 8.04]
    """
    return Study(
        document, vary, design=design, samples=samples, seed=seed, outputs=outputs, chunk_size=chunk_size, track=track
    ).run(executor, workers=workers, progress=progress)
