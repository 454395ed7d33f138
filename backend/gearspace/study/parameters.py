"""The parameters of a study, the designs that place its points, and the checks of both against a document.

A :class:`Parameter` is a symbol of the document with its values: a list, or ``start``/``stop``/``count`` on a
``linear`` or ``log`` scale. :func:`design_points` places the points: the full ``grid`` of every parameter's
values, or ``samples`` points of a ``random``, Latin hypercube (``lhs``) or scrambled ``sobol`` sample of the box
(``scipy.stats.qmc``; a log scale is sampled uniformly in log space). :func:`check_parameters` checks them against a
topology. Every refusal is a :class:`StudyError` whose message starts with the field it is about.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray
from scipy.stats import qmc

from ..core import Topology
from ..core.build import teeth_symbols
from ..core.parse import symbol_values

Scale = Literal["linear", "log"]
Design = Literal["grid", "random", "lhs", "sobol"]
SCALES: tuple[str, ...] = ("linear", "log")
DESIGNS: tuple[str, ...] = ("grid", "random", "lhs", "sobol")
MAX_POINTS = 10**7  # the most points one study may have (a grid's product of counts, or ``samples``)

__all__ = [
    "DESIGNS",
    "MAX_POINTS",
    "SCALES",
    "Design",
    "Parameter",
    "Scale",
    "StudyError",
    "check_parameters",
    "design_points",
    "grid_shape",
    "number_of_points",
    "parameters_from",
]


class StudyError(ValueError):
    """A study that cannot run as asked; the message starts with the field (``vary[0].start: ...``).

    Parameters
    ----------
    field : str
        The field the error is about (``vary[1].stop``, ``outputs[2]``, ``samples``, ...).
    message : str
        What is wrong with it.

    Attributes
    ----------
    field : str
        The field the error is about.
    """

    def __init__(self, field: str, message: str) -> None:
        super().__init__(f"{field}: {message}")
        self.field = field


@dataclass(frozen=True)
class Parameter:
    """A varied symbol and its values: a list, or ``start``/``stop``/``count`` on a linear or log scale.

    Parameters
    ----------
    symbol : str
        The symbol of the document (``"k"``, ``"J_1"``, ``"z_ip"``).
    values : sequence of float, optional
        The values, in order (then ``start``, ``stop`` and ``count`` are not given).
    start, stop : float, optional
        The ends of the range, both included; ``start < stop`` (``start == stop`` only with ``count == 1``).
    count : int, optional
        The number of values from ``start`` to ``stop`` in a grid (at least 1). A sampled design ignores it and
        samples the box ``[start, stop]``.
    scale : {"linear", "log"}
        How the range is divided (``numpy.linspace`` or ``numpy.geomspace``) and sampled (uniform in the value
        or in its logarithm). A log scale needs ``start > 0``.
    field : str
        The name of the parameter in error messages (``vary[0]`` by default).

    Raises
    ------
    StudyError
        For an empty list, a value that is not a finite number, a missing or reversed range, ``count < 1``, a
        non-positive value on a log scale, or both a list and a range.

    Examples
    --------
    >>> Parameter("k", start=100, stop=10000, count=3, scale="log").grid_values().tolist()
    [100.0, 1000.0, 10000.0]
    >>> Parameter("d", values=[0.5, 1, 2]).bounds
    (0.5, 2.0)
    """

    symbol: str
    values: tuple[float, ...] | None = None
    start: float | None = None
    stop: float | None = None
    count: int | None = None
    scale: Scale = "linear"
    field: str = "vary[0]"

    def __init__(
        self,
        symbol: str,
        values: Iterable[float] | None = None,
        *,
        start: float | None = None,
        stop: float | None = None,
        count: int | None = None,
        scale: str = "linear",
        field: str = "vary[0]",
    ) -> None:
        f = field
        if not isinstance(symbol, str) or not symbol:
            raise StudyError(f"{f}.symbol", f"a parameter needs a symbol (a non-empty string), not {symbol!r}")
        if scale not in SCALES:
            raise StudyError(f"{f}.scale", f"the scale is 'linear' or 'log', not {scale!r}")
        vals: tuple[float, ...] | None = None
        if values is not None:
            if start is not None or stop is not None or count is not None:
                raise StudyError(f, f"{symbol}: give either values or start/stop/count, not both")
            if isinstance(values, (str, bytes)):
                raise StudyError(f"{f}.values", f"{symbol}: values is a list of numbers, not {values!r}")
            vals = tuple(_number(v, f"{f}.values[{i}]") for i, v in enumerate(values))
            if not vals:
                raise StudyError(f"{f}.values", f"{symbol}: the list of values is empty")
            if scale == "log" and min(vals) <= 0:
                raise StudyError(f"{f}.values", f"{symbol}: a log scale needs values > 0, not {min(vals):g}")
        else:
            if start is None or stop is None:
                raise StudyError(f, f"{symbol}: give values, or start and stop (and count for a grid)")
            start = _number(start, f"{f}.start")
            stop = _number(stop, f"{f}.stop")
            if count is not None:
                if isinstance(count, bool) or not isinstance(count, (int, np.integer)):
                    raise StudyError(f"{f}.count", f"{symbol}: count is an integer, not {count!r}")
                count = int(count)
                if count < 1:
                    raise StudyError(f"{f}.count", f"{symbol}: count must be at least 1, not {count}")
            if stop < start:
                raise StudyError(f"{f}.stop", f"{symbol}: the range is reversed (stop {stop:g} < start {start:g})")
            if stop == start and count != 1:
                raise StudyError(f"{f}.stop", f"{symbol}: the range is empty (start = stop = {start:g})")
            if scale == "log" and start <= 0:
                raise StudyError(f"{f}.start", f"{symbol}: a log scale needs start > 0, not {start:g}")
        object.__setattr__(self, "symbol", symbol)
        object.__setattr__(self, "values", vals)
        object.__setattr__(self, "start", start)
        object.__setattr__(self, "stop", stop)
        object.__setattr__(self, "count", count)
        object.__setattr__(self, "scale", scale)
        object.__setattr__(self, "field", field)

    @classmethod
    def from_spec(cls, spec: Parameter | Mapping[str, Any] | str, field: str = "vary[0]") -> Parameter:
        """Read a parameter from a dict, a text of the command line, or a parameter.

        Parameters
        ----------
        spec : Parameter, dict or str
            ``{"symbol": "k", "values": [...]}``, ``{"symbol": "k", "start": 100, "stop": 1e4, "count": 20,
            "scale": "log"}``, or ``"k=100:10000:20:log"`` (``symbol=start:stop:count[:scale]``) or
            ``"k=1,2,5"`` (a list); the count may be left out for a sampled design (``"k=100:10000::log"``).
        field : str
            Its name in error messages.

        Returns
        -------
        Parameter

        Raises
        ------
        StudyError
            When the spec cannot be read or its values are refused.

        Examples
        --------
        >>> Parameter.from_spec("k=100:10000:3:log").grid_values().tolist()
        [100.0, 1000.0, 10000.0]
        """
        if isinstance(spec, Parameter):
            return spec if spec.field == field else cls._with_field(spec, field)
        if isinstance(spec, str):
            return cls._from_text(spec, field)
        if not isinstance(spec, Mapping):
            raise StudyError(field, f"a parameter is a dict with symbol and values or start/stop/count, not {spec!r}")
        unknown = sorted(set(spec) - {"symbol", "values", "start", "stop", "count", "scale"})
        if unknown:
            raise StudyError(f"{field}.{unknown[0]}", f"unknown field {unknown[0]!r} of a parameter")
        if "symbol" not in spec:
            raise StudyError(f"{field}.symbol", "a parameter needs a symbol")
        return cls(
            spec["symbol"],
            spec.get("values"),
            start=spec.get("start"),
            stop=spec.get("stop"),
            count=spec.get("count"),
            scale=spec.get("scale", "linear"),
            field=field,
        )

    @classmethod
    def _with_field(cls, p: Parameter, field: str) -> Parameter:
        return cls(p.symbol, p.values, start=p.start, stop=p.stop, count=p.count, scale=p.scale, field=field)

    @classmethod
    def _from_text(cls, text: str, field: str) -> Parameter:
        symbol, sep, rest = text.partition("=")
        if not sep or not symbol.strip() or not rest.strip():
            raise StudyError(field, f"write symbol=start:stop:count[:scale] or symbol=v1,v2,..., not {text!r}")
        symbol, rest = symbol.strip(), rest.strip()
        try:
            if ":" not in rest:
                return cls(symbol, [float(v) for v in rest.split(",")], field=field)
            parts = rest.split(":")
            if len(parts) not in (2, 3, 4):
                raise StudyError(field, f"write symbol=start:stop:count[:scale], not {text!r}")
            scale = parts[3].strip() if len(parts) == 4 else "linear"
            count = int(parts[2]) if len(parts) > 2 and parts[2].strip() else None
            return cls(symbol, start=float(parts[0]), stop=float(parts[1]), count=count, scale=scale, field=field)
        except ValueError as exc:
            if isinstance(exc, StudyError):
                raise
            raise StudyError(field, f"cannot read {text!r}: {exc}") from None

    @property
    def bounds(self) -> tuple[float, float]:
        """The smallest and the largest value (the box a sampled design samples)."""
        if self.values is not None:
            return float(min(self.values)), float(max(self.values))
        assert self.start is not None and self.stop is not None
        return float(self.start), float(self.stop)

    @property
    def grid_count(self) -> int:
        """How many values the parameter takes in a grid."""
        if self.values is not None:
            return len(self.values)
        if self.count is None:
            raise StudyError(f"{self.field}.count", f"{self.symbol}: a grid needs count (or a list of values)")
        return self.count

    def grid_values(self) -> NDArray[np.float64]:
        """The values the parameter takes in a grid, in order.

        Returns
        -------
        ndarray of float
            The list as given, or ``count`` values from ``start`` to ``stop`` (linear: ``numpy.linspace``; log:
            ``numpy.geomspace``, so the ends are exactly ``start`` and ``stop``).
        """
        if self.values is not None:
            return np.array(self.values, dtype=float)
        low, high = self.bounds
        n = self.grid_count
        if n == 1:
            return np.array([low])
        out = np.geomspace(low, high, n) if self.scale == "log" else np.linspace(low, high, n)
        out[0], out[-1] = low, high
        return np.asarray(out, dtype=float)

    def from_unit(self, u: NDArray[np.float64]) -> NDArray[np.float64]:
        """Map samples of the unit interval ``[0, 1)`` onto the parameter.

        Parameters
        ----------
        u : ndarray of float
            Samples in ``[0, 1)``.

        Returns
        -------
        ndarray of float
            A range: ``start + u (stop - start)``, in log space on a log scale. A list: the value at index
            ``floor(u * len(values))`` (each value equally likely).
        """
        u = np.asarray(u, dtype=float)
        if self.values is not None:
            index = np.minimum((u * len(self.values)).astype(np.int64), len(self.values) - 1)
            return np.asarray(np.array(self.values, dtype=float)[index], dtype=float)
        low, high = self.bounds
        if self.scale == "log":
            return np.asarray(np.exp(np.log(low) + u * (np.log(high) - np.log(low))), dtype=float)
        return np.asarray(low + u * (high - low), dtype=float)

    def to_dict(self) -> dict[str, Any]:
        """The parameter as JSON-ready data (the form :meth:`from_spec` reads)."""
        if self.values is not None:
            return {"symbol": self.symbol, "values": list(self.values), "scale": self.scale}
        out: dict[str, Any] = {"symbol": self.symbol, "start": self.start, "stop": self.stop, "scale": self.scale}
        if self.count is not None:
            out["count"] = self.count
        return out


def _number(value: Any, field: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        try:
            import fractions

            if isinstance(value, fractions.Fraction):
                return float(value)
        except ImportError:  # pragma: no cover
            pass
        raise StudyError(field, f"a value is a number, not {value!r}")
    out = float(value)
    if not math.isfinite(out):
        raise StudyError(field, f"a value is a finite number, not {value!r}")
    return out


def parameters_from(vary: Sequence[Parameter | Mapping[str, Any] | str]) -> tuple[Parameter, ...]:
    """Read the varied parameters of a study (each as :meth:`Parameter.from_spec` reads it).

    Parameters
    ----------
    vary : sequence of Parameter, dict or str
        At least one; no symbol twice.

    Returns
    -------
    tuple of Parameter
        Each named ``vary[i]`` in its errors.

    Raises
    ------
    StudyError
        When there is none, one is refused, or a symbol comes twice.
    """
    if isinstance(vary, (str, Mapping, Parameter)):
        vary = [vary]
    params = tuple(Parameter.from_spec(spec, f"vary[{i}]") for i, spec in enumerate(vary))
    if not params:
        raise StudyError("vary", "a study varies at least one parameter")
    seen: dict[str, int] = {}
    for i, p in enumerate(params):
        if p.symbol in seen:
            raise StudyError(f"vary[{i}].symbol", f"{p.symbol} is varied twice (also vary[{seen[p.symbol]}])")
        seen[p.symbol] = i
    return params


def check_parameters(parameters: Sequence[Parameter], topology: Topology) -> frozenset[str]:
    """Check that every parameter is a number parameter of the topology; return the teeth symbols among them.

    Parameters
    ----------
    parameters : sequence of Parameter
        The varied parameters.
    topology : Topology
        The study's drivetrain (from :func:`gearspace.load`).

    Returns
    -------
    frozenset of str
        The varied symbols that are teeth counts (they change J_x; their values must be integers >= 1).

    Raises
    ------
    StudyError
        ``vary[i].symbol`` for a symbol the document does not have (a component id or a field name says so: they
        are not number parameters), ``vary[i].values`` / ``.start`` / ``.stop`` for teeth values that are not
        whole numbers (of a range: ends that are not).
    """
    symbols = symbol_values(topology)
    teeth = teeth_symbols(topology)
    ids = {c.id for c in topology.components}
    fields = {name for c in topology.components for name in c.parameters()}
    for p in parameters:
        f = p.field
        if p.symbol not in symbols:
            if p.symbol in ids:
                raise StudyError(
                    f"{f}.symbol",
                    f"{p.symbol!r} is a component id, not a number parameter; vary a parameter symbol "
                    f"({_some(symbols)})",
                )
            if p.symbol in fields:
                raise StudyError(
                    f"{f}.symbol",
                    f"{p.symbol!r} is a field of components, not a parameter symbol; give the parameter a symbol "
                    f"in the document and vary that ({_some(symbols)})",
                )
            raise StudyError(f"{f}.symbol", f"unknown symbol {p.symbol!r}: the document's symbols are {_some(symbols)}")
        if p.symbol in teeth:
            if p.values is not None:
                bad = [v for v in p.values if v != int(v)]
                if bad:
                    raise StudyError(f"{f}.values", f"{p.symbol} is a teeth count: {bad[0]:g} is not a whole number")
            else:
                low, high = p.bounds
                for end, v in (("start", low), ("stop", high)):
                    if v != int(v):
                        raise StudyError(f"{f}.{end}", f"{p.symbol} is a teeth count: {v:g} is not a whole number")
    return frozenset(p.symbol for p in parameters if p.symbol in teeth)


def _some(symbols: Iterable[str], most: int = 12) -> str:
    names = sorted(symbols)
    if not names:
        return "none"
    text = ", ".join(names[:most])
    return text + (f" and {len(names) - most} more" if len(names) > most else "")


def number_of_points(parameters: Sequence[Parameter], design: str, samples: int | None) -> int:
    """How many points the design places (without placing them).

    Parameters
    ----------
    parameters : sequence of Parameter
        The varied parameters.
    design : {"grid", "random", "lhs", "sobol"}
        The design.
    samples : int or None
        The number of points of a sampled design (not given for a grid).

    Returns
    -------
    int
        At most :data:`MAX_POINTS`.

    Raises
    ------
    StudyError
        ``design`` for an unknown design, ``samples`` when it is missing, given to a grid, not a positive integer,
        or the points are more than :data:`MAX_POINTS`.
    """
    if design not in DESIGNS:
        raise StudyError("design", f"the design is one of {', '.join(DESIGNS)}, not {design!r}")
    if design == "grid":
        if samples is not None:
            raise StudyError("samples", "a grid takes every value of every parameter; samples is for sampled designs")
        n = math.prod(p.grid_count for p in parameters)
        if n > MAX_POINTS:
            counts = " x ".join(str(p.grid_count) for p in parameters)
            raise StudyError("vary", f"the grid has {n:,} points ({counts}), more than the limit of {MAX_POINTS:,}")
        return n
    if samples is None:
        raise StudyError("samples", f"a {design} design needs samples (the number of points)")
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 1:
        raise StudyError("samples", f"samples is a positive integer, not {samples!r}")
    if samples > MAX_POINTS:
        raise StudyError("samples", f"{samples:,} points is more than the limit of {MAX_POINTS:,}")
    return int(samples)


def grid_shape(parameters: Sequence[Parameter]) -> tuple[int, ...]:
    """The shape of a grid: one axis per parameter, in order (the first parameter varies slowest).

    Parameters
    ----------
    parameters : sequence of Parameter
        The varied parameters (each with a list of values or a count).

    Returns
    -------
    tuple of int
        The number of values of each.
    """
    return tuple(p.grid_count for p in parameters)


def design_points(
    parameters: Sequence[Parameter],
    design: str = "grid",
    samples: int | None = None,
    seed: int | None = None,
    integer: Iterable[str] = (),
) -> NDArray[np.float64]:
    """The points of a study: one row per point, one column per parameter.

    Parameters
    ----------
    parameters : sequence of Parameter
        The varied parameters.
    design : {"grid", "random", "lhs", "sobol"}
        ``grid``: every combination of the parameters' grid values, in C order (the last parameter varies
        fastest). ``random``: independent uniform samples; ``lhs``: ``scipy.stats.qmc.LatinHypercube``;
        ``sobol``: scrambled ``scipy.stats.qmc.Sobol`` (best with a power of 2 samples); each on the box of the
        parameters' bounds, in log space on a log scale, a list sampled among its values.
    samples : int, optional
        The number of points of a sampled design.
    seed : int, optional
        The seed of a sampled design (``numpy.random.default_rng``): the same seed gives the same points.
    integer : iterable of str
        Symbols whose sampled values are rounded to the nearest integer (teeth counts).

    Returns
    -------
    ndarray of float, shape (points, parameters)

    Raises
    ------
    StudyError
        As :func:`number_of_points` says.

    Examples
    --------
    >>> design_points([Parameter("a", [1, 2]), Parameter("b", [10, 20, 30])]).tolist()[:4]
    [[1.0, 10.0], [1.0, 20.0], [1.0, 30.0], [2.0, 10.0]]
    """
    n = number_of_points(parameters, design, samples)
    d = len(parameters)
    if design == "grid":
        axes = [p.grid_values() for p in parameters]
        mesh = np.meshgrid(*axes, indexing="ij")
        return np.asarray(np.stack([m.reshape(-1) for m in mesh], axis=1), dtype=float)
    rng = np.random.default_rng(seed)
    if design == "random":
        unit = rng.random((n, d))
    elif design == "lhs":
        unit = qmc.LatinHypercube(d=d, rng=rng).random(n)
    else:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # balance properties want a power of 2; documented
            unit = qmc.Sobol(d=d, scramble=True, rng=rng).random(n)
    rounded = set(integer)
    columns = []
    for j, p in enumerate(parameters):
        col = p.from_unit(unit[:, j])
        if p.symbol in rounded:
            col = np.round(col)
        columns.append(col)
    return np.asarray(np.stack(columns, axis=1), dtype=float)
