"""Global sensitivity: Sobol first-order and total indices of a scalar output over a box of parameters (SALib).

Saltelli's sampling (``SALib.sample.sobol.sample``, scrambled Sobol sequence, N (D + 2) points without second-order
indices, N (2 D + 2) with) places the points on the unit cube; each parameter maps it onto its range, uniform in
the value on a linear scale and in its logarithm on a log scale (:meth:`gearspace.study.Parameter.from_unit`, as
the study designs sample). The output is evaluated at every point and ``SALib.analyze.sobol.analyze`` estimates
S1 (the share of the output's variance that a parameter explains alone), ST (its share with all its interactions)
and their bootstrap confidence intervals.

The outputs of a drivetrain (:class:`SobolOutput`): the natural frequency or the damping ratio of an oscillating
mode by its rank (0 the lowest: a car's shuffle), or a DC gain of an input/output pair, or any function of the
:class:`~gearspace.analysis.LinearModel`. A :class:`SobolOutput` is evaluated at all the points at once as a study
of given points (:meth:`gearspace.study.Study.from_points`): in batch where the varied inertias, dampings and
stiffnesses are positive (per combination of teeth counts), exactly one by one elsewhere. A function of the linear
model, or ``exact=True``, builds each point's numeric model with :func:`gearspace.build_model` one after the other
(a few milliseconds a point).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from SALib.analyze import sobol as sobol_analyze
from SALib.sample import sobol as sobol_sample

from ..analysis import LinearModel, linear_model
from ..analysis.eigen import OSCILLATING
from ..core import Model, Topology, TopologyError, build_model, load
from ..core.build import teeth_symbols
from .derivatives import topology_with_values
from .outputs import DcGainOutput, ModesOutput
from .parameters import Parameter, StudyError, check_parameters
from .study import ExecutorChoice, Study

Array = NDArray[np.float64]
Box = Mapping[str, Parameter | Sequence[Any]]
QUANTITIES = ("frequency_hz", "damping_ratio", "dc_gain")

__all__ = ["QUANTITIES", "SobolIndices", "SobolOutput", "sobol_analysis", "sobol_indices"]


@dataclass(frozen=True)
class SobolOutput:
    """A scalar output of a drivetrain's linear model.

    Parameters
    ----------
    quantity : {"frequency_hz", "damping_ratio", "dc_gain"}
        The natural frequency |lambda| / 2 pi or the damping ratio of an oscillating mode, or a DC gain.
    mode : int
        The mode's rank among the oscillating modes, lowest frequency first (0: the lowest, a car's shuffle);
        for ``frequency_hz`` and ``damping_ratio``.
    input, output : str, optional
        The pair of a ``dc_gain`` (ids of the model's input and output).

    Raises
    ------
    StudyError
        ``output`` for an unknown quantity, a negative mode, or a DC gain without its pair.

    Examples
    --------
    >>> SobolOutput.from_spec("frequency_hz:0"), SobolOutput.from_spec("dc_gain:T_engine:n_wheel_L").input
    (SobolOutput(quantity='frequency_hz', mode=0, input=None, output=None), 'T_engine')
    """

    quantity: str
    mode: int = 0
    input: str | None = None
    output: str | None = None

    def __post_init__(self) -> None:
        """Check the quantity and its fields."""
        if self.quantity not in QUANTITIES:
            raise StudyError("output", f"the quantity is one of {', '.join(QUANTITIES)}, not {self.quantity!r}")
        if self.quantity == "dc_gain":
            if not self.input or not self.output:
                raise StudyError("output", "a dc_gain output names its input and its output")
        elif isinstance(self.mode, bool) or not isinstance(self.mode, int) or self.mode < 0:
            raise StudyError(
                "output.mode", f"the mode is a rank 0, 1, ... among the oscillating modes, not {self.mode!r}"
            )

    @classmethod
    def from_spec(cls, spec: SobolOutput | Mapping[str, Any] | str) -> SobolOutput:
        """Read an output: ``"frequency_hz:0"``, ``"damping_ratio:1"``, ``"dc_gain:<input>:<output>"`` or a dict.

        Parameters
        ----------
        spec : SobolOutput, dict or str
            A dict has ``quantity`` and ``mode`` or ``input`` and ``output``.

        Returns
        -------
        SobolOutput
        """
        if isinstance(spec, SobolOutput):
            return spec
        if isinstance(spec, Mapping):
            unknown = sorted(set(spec) - {"quantity", "mode", "input", "output"})
            if unknown or "quantity" not in spec:
                raise StudyError("output", f"an output has quantity and mode, or input and output; not {dict(spec)!r}")
            return cls(spec["quantity"], spec.get("mode", 0), spec.get("input"), spec.get("output"))
        if not isinstance(spec, str):
            raise StudyError("output", f"an output is a text, a dict or a function of the linear model, not {spec!r}")
        quantity, *rest = spec.split(":")
        if quantity == "dc_gain":
            if len(rest) != 2:
                raise StudyError("output", f"write dc_gain:<input>:<output>, not {spec!r}")
            return cls(quantity, 0, rest[0], rest[1])
        if len(rest) > 1 or (rest and not rest[0].strip().isdigit()):
            raise StudyError("output", f"write {quantity}:<mode rank>, not {spec!r}")
        return cls(quantity, int(rest[0]) if rest else 0)

    @property
    def name(self) -> str:
        """The output as text (the form :meth:`from_spec` reads)."""
        if self.quantity == "dc_gain":
            return f"dc_gain:{self.input}:{self.output}"
        return f"{self.quantity}:{self.mode}"

    def __call__(self, lm: LinearModel) -> float:
        """The output's value for one linear model (nan where it has none: too few modes, a pole at 0)."""
        if self.quantity == "dc_gain":
            if self.input not in lm.inputs or self.output not in lm.outputs:
                raise StudyError(
                    "output",
                    f"the model has no pair {self.input} -> {self.output} (inputs: {', '.join(lm.inputs) or 'none'}; "
                    f"outputs: {', '.join(lm.outputs) or 'none'})",
                )
            gains = lm.dc_gains()
            if gains is None:
                return math.nan
            value = float(gains[lm.outputs.index(self.output), lm.inputs.index(self.input)])
            return value if math.isfinite(value) else math.nan
        oscillating = [m for m in lm.modes() if m.kind == "oscillating"]
        if self.mode >= len(oscillating):
            return math.nan
        mode = oscillating[self.mode]
        if self.quantity == "frequency_hz":
            return float(mode.frequency_hz)
        ratio = mode.damping_ratio
        return math.nan if ratio is None else float(ratio)


@dataclass(frozen=True)
class SobolIndices:
    """Sobol indices of one output over a box, with their confidence intervals.

    Attributes
    ----------
    parameters : tuple of Parameter
        The box: each symbol and its range and scale.
    output : str
        What was analysed.
    S1, S1_conf, ST, ST_conf : ndarray
        Per parameter: the first-order and total indices and the half-widths of their confidence intervals.
    S2, S2_conf : ndarray or None
        The second-order indices (parameters x parameters, upper triangle) when asked for.
    samples : int
        N, the base sample size.
    evaluations : int
        The number of points evaluated, N (D + 2) (N (2 D + 2) with second-order indices).
    confidence : float
        The level of the confidence intervals (0.95).
    mean, variance : float
        The output's mean and variance over the points.
    """

    parameters: tuple[Parameter, ...]
    output: str
    S1: Array
    S1_conf: Array
    ST: Array
    ST_conf: Array
    S2: Array | None
    S2_conf: Array | None
    samples: int
    evaluations: int
    confidence: float
    mean: float
    variance: float

    @property
    def symbols(self) -> tuple[str, ...]:
        """The symbols of the box, in order."""
        return tuple(p.symbol for p in self.parameters)

    def ranking(self) -> list[str]:
        """The symbols by total index, largest first."""
        return [self.symbols[i] for i in np.argsort(-self.ST, kind="stable")]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready data: per parameter its indices, plus the sample sizes and the output's mean and variance."""
        rows = [
            {
                "symbol": p.symbol,
                "low": p.bounds[0],
                "high": p.bounds[1],
                "scale": p.scale,
                "S1": float(self.S1[i]),
                "S1_conf": float(self.S1_conf[i]),
                "ST": float(self.ST[i]),
                "ST_conf": float(self.ST_conf[i]),
            }
            for i, p in enumerate(self.parameters)
        ]
        out: dict[str, Any] = {
            "output": self.output,
            "parameters": rows,
            "samples": self.samples,
            "evaluations": self.evaluations,
            "confidence": self.confidence,
            "mean": self.mean,
            "variance": self.variance,
        }
        if self.S2 is not None and self.S2_conf is not None:
            out["S2"] = [[None if not np.isfinite(v) else float(v) for v in row] for row in self.S2]
            out["S2_conf"] = [[None if not np.isfinite(v) else float(v) for v in row] for row in self.S2_conf]
        return out


def _box(box: Box) -> tuple[Parameter, ...]:
    if not isinstance(box, Mapping) or not box:
        raise StudyError("box", "the box maps at least one symbol to (low, high) or (low, high, scale)")
    out = []
    for symbol, spec in box.items():
        field = f"box.{symbol}"
        if isinstance(spec, Parameter):
            if spec.values is not None:
                raise StudyError(field, f"{symbol}: a box needs a range (start and stop), not a list of values")
            out.append(spec)
            continue
        if isinstance(spec, (str, bytes)) or not isinstance(spec, Sequence) or len(spec) not in (2, 3):
            raise StudyError(field, f"{symbol}: give (low, high) or (low, high, scale), not {spec!r}")
        scale = spec[2] if len(spec) == 3 else "linear"
        parameter = Parameter(symbol, start=spec[0], stop=spec[1], scale=scale, field=field)
        if parameter.bounds[0] == parameter.bounds[1]:
            raise StudyError(f"{field}.stop", f"{symbol}: the range is empty (low = high)")
        out.append(parameter)
    return tuple(out)


def sobol_analysis(
    function: Callable[[Array], Array],
    box: Box,
    samples: int = 1024,
    *,
    seed: int | None = None,
    second_order: bool = False,
    confidence: float = 0.95,
    resamples: int = 100,
    output: str = "output",
    integer: Sequence[str] = (),
) -> SobolIndices:
    """Sobol indices of any function of the parameters over a box (Saltelli sampling, SALib's analysis).

    Parameters
    ----------
    function : callable
        Takes the points, an array (points x parameters, columns in the box's order), and returns the output at
        each (an array of as many finite numbers).
    box : mapping of str to (low, high) or (low, high, scale) or Parameter
        Each parameter's range; scale ``linear`` (the default) or ``log`` (uniform in the logarithm).
    samples : int
        N, the base sample size (a power of 2: Sobol's sequence is balanced there); N (D + 2) points are evaluated.
    seed : int, optional
        The seed of the scrambling and of the bootstrap: the same seed gives the same indices.
    second_order : bool
        Also estimate the second-order indices S2 (N (2 D + 2) points).
    confidence : float
        The level of the bootstrap confidence intervals.
    resamples : int
        The number of bootstrap resamples.
    output : str
        The output's name in the result.
    integer : sequence of str
        Symbols whose values are rounded to integers (teeth counts).

    Returns
    -------
    SobolIndices

    Raises
    ------
    StudyError
        For a box that is not a mapping of ranges, ``samples`` that is not a positive integer, or a function that
        gives a value that is not a finite number (the point named).

    Examples
    --------
    >>> s = sobol_analysis(lambda x: 3 * x[:, 0] + x[:, 1], {"a": (0, 1), "b": (0, 1)}, 1024, seed=1)
    >>> [round(float(v), 1) for v in s.S1]  # 9/10 and 1/10
    [0.9, 0.1]
    """
    parameters = _box(box)
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 2:
        raise StudyError("samples", f"samples is an integer of at least 2 (a power of 2 is best), not {samples!r}")
    if not 0 < confidence < 1:
        raise StudyError("confidence", f"the confidence level is between 0 and 1, not {confidence!r}")
    problem = {
        "num_vars": len(parameters),
        "names": [p.symbol for p in parameters],
        "bounds": [[0.0, 1.0]] * len(parameters),
    }
    unit = sobol_sample.sample(problem, int(samples), calc_second_order=second_order, scramble=True, seed=seed)
    rounded = set(integer)
    columns = []
    for j, p in enumerate(parameters):
        column = p.from_unit(unit[:, j])
        columns.append(np.round(column) if p.symbol in rounded else column)
    points = np.stack(columns, axis=1)
    values = np.asarray(function(points), dtype=float).reshape(-1)
    if values.shape[0] != points.shape[0]:
        raise StudyError("output", f"the function gave {values.shape[0]} values for {points.shape[0]} points")
    bad = np.flatnonzero(~np.isfinite(values))
    if bad.size:
        where = ", ".join(f"{p.symbol} = {points[bad[0], j]:.6g}" for j, p in enumerate(parameters))
        raise StudyError(
            "output", f"{output} has no finite value at {bad.size} of {values.size} points, the first at {where}"
        )
    result = sobol_analyze.analyze(
        problem,
        values,
        calc_second_order=second_order,
        num_resamples=resamples,
        conf_level=confidence,
        print_to_console=False,
        seed=seed,
    )
    return SobolIndices(
        parameters=parameters,
        output=output,
        S1=np.asarray(result["S1"], dtype=float),
        S1_conf=np.asarray(result["S1_conf"], dtype=float),
        ST=np.asarray(result["ST"], dtype=float),
        ST_conf=np.asarray(result["ST_conf"], dtype=float),
        S2=np.asarray(result["S2"], dtype=float) if second_order else None,
        S2_conf=np.asarray(result["S2_conf"], dtype=float) if second_order else None,
        samples=int(samples),
        evaluations=int(points.shape[0]),
        confidence=confidence,
        mean=float(np.mean(values)),
        variance=float(np.var(values)),
    )


def sobol_indices(
    source: Model | Topology | Mapping[str, Any] | str,
    box: Box,
    output: SobolOutput | Mapping[str, Any] | str | Callable[[LinearModel], float],
    samples: int = 1024,
    *,
    seed: int | None = None,
    second_order: bool = False,
    confidence: float = 0.95,
    resamples: int = 100,
    exact: bool = False,
    executor: ExecutorChoice = None,
) -> SobolIndices:
    """Sobol indices of a drivetrain's output (a mode's frequency or damping, a DC gain) over a box of parameters.

    Parameters
    ----------
    source : Model, Topology, dict or path
        The drivetrain (a model: its topology); the values of the symbols outside the box are the document's.
    box : mapping of str to (low, high) or (low, high, scale) or Parameter
        The varied symbols and their ranges (scale ``linear`` or ``log``); teeth counts are rounded to integers.
    output : SobolOutput, dict, str or callable
        ``"frequency_hz:<rank>"``, ``"damping_ratio:<rank>"`` (among the oscillating modes, 0 the lowest),
        ``"dc_gain:<input>:<output>"`` (:class:`SobolOutput`), or a function of the
        :class:`~gearspace.analysis.LinearModel` returning a number.
    samples : int
        N, the base sample size (a power of 2); N (D + 2) models are built (N (2 D + 2) with ``second_order``).
    seed : int, optional
        The seed: the same seed gives the same indices.
    second_order : bool
        Also estimate S2.
    confidence : float
        The level of the confidence intervals.
    resamples : int
        The number of bootstrap resamples.
    exact : bool
        Build every point's model one by one (:func:`gearspace.build_model`) even where the batch evaluation applies
        (the two agree to rounding).
    executor : {"serial", "processes"}, concurrent.futures.Executor or None
        Where the study of the points runs (:meth:`gearspace.study.Study.run`; not for ``exact`` or a function).

    Returns
    -------
    SobolIndices

    Raises
    ------
    StudyError
        ``box.<symbol>`` for a symbol the document does not have or a range that is refused; ``output`` for an
        output the model does not have, or one without a value at a point (the point named: too few oscillating
        modes, a pole at 0, no model there).

    Examples
    --------
    >>> import gearspace
    >>> s = sobol_indices(gearspace.example("paper_fig3"), {"k": (2500, 10000, "log"), "J_1": (0.18, 0.22)},
    ...                   "frequency_hz:0", 256, seed=3)
    >>> s.ranking()
    ['k', 'J_1']
    """
    topology = source.topology if isinstance(source, Model) else load(source)
    parameters = _box(box)
    teeth = check_parameters(parameters, topology)
    teeth_all = teeth_symbols(topology)
    evaluate = SobolOutput.from_spec(output) if not callable(output) or isinstance(output, SobolOutput) else output
    name = evaluate.name if isinstance(evaluate, SobolOutput) else getattr(output, "__name__", "output")
    symbols = [p.symbol for p in parameters]
    batch = None
    if not exact and isinstance(evaluate, SobolOutput):
        batch = _study_function(topology, symbols, evaluate, executor)

    def function(points: Array) -> Array:
        out = np.empty(points.shape[0])
        for i, row in enumerate(points):
            values = {s: int(v) if s in teeth_all else float(v) for s, v in zip(symbols, row)}
            try:
                lm = linear_model(build_model(topology_with_values(topology, values), symbolic=False))
            except TopologyError as exc:
                where = ", ".join(f"{s} = {v:.6g}" for s, v in values.items())
                raise StudyError("box", f"there is no model at {where}: {exc}") from None
            out[i] = evaluate(lm)
        return out

    return sobol_analysis(
        function if batch is None else batch,
        dict(zip(symbols, parameters)),
        samples,
        seed=seed,
        second_order=second_order,
        confidence=confidence,
        resamples=resamples,
        output=name,
        integer=sorted(teeth),
    )


def _study_function(
    topology: Topology, symbols: Sequence[str], output: SobolOutput, executor: ExecutorChoice
) -> Callable[[Array], Array]:
    """The output at all the points at once, as a study of given points (batch where it can)."""
    wanted = DcGainOutput(output.input or "", output.output or "") if output.quantity == "dc_gain" else ModesOutput()

    def function(points: Array) -> Array:
        try:
            result = Study.from_points(topology, symbols, points, outputs=[wanted]).run(executor)
        except StudyError as exc:
            if exc.field.startswith("outputs"):
                raise StudyError("output", str(exc).partition(": ")[2]) from None
            raise
        failed = np.flatnonzero(result.failed)
        if failed.size:
            i = int(failed[0])
            where = ", ".join(f"{s} = {v:.6g}" for s, v in zip(symbols, points[i]))
            raise StudyError("box", f"there is no model at {where}: {result.error_message[i]}")
        if isinstance(wanted, DcGainOutput):
            values = result.values[wanted.name]
            return np.asarray(np.where(np.isfinite(values), values, np.nan), dtype=float)
        out = np.full(points.shape[0], np.nan)
        for i, (lams, kinds) in enumerate(zip(result.eigenvalues, result.kinds)):
            oscillating = lams[kinds == OSCILLATING]  # in the listed order: by |lambda|
            if output.mode < oscillating.size:
                lam = complex(oscillating[output.mode])
                out[i] = abs(lam) / (2 * math.pi) if output.quantity == "frequency_hz" else -lam.real / abs(lam)
        return out

    return function
