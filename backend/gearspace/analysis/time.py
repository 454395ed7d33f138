"""Time responses: step, impulse and simulations with given input signals, exactly discretized.

Between two samples the inputs are taken as linear in time (a step or a constant exactly, a ramp exactly,
a sine or a table by its samples), and the state follows from the matrix exponential of the augmented
system (first-order hold: scipy.signal.lsim), which is exact for such inputs whatever the step: a very stiff
flexible shaft does not make it blow up (it is only resolved if the grid is fine enough; a warning says so).
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
import scipy.linalg

from .linear import AnalysisError, Array, LinearModel, finite_floats

MAX_POINTS = 20000
DEFAULT_POINTS = 1000
MAX_T_END = 1e6  # s
SAMPLES_PER_PERIOD = 10  # fewer than this per period of the fastest mode: a warning
SignalKind = Literal["constant", "step", "ramp", "sine", "table"]


@dataclass(frozen=True)
class Signal:
    """An input signal of a simulation.

    ``constant`` (value), ``step`` (value from ``time`` on), ``ramp`` (slope from ``time`` on), ``sine``
    (offset + amplitude sin(2 pi f t + phase)), ``table`` ((t, value) points, linear between them, held before
    the first and after the last); each kind reads only its own fields.

    Attributes
    ----------
    kind : {"constant", "step", "ramp", "sine", "table"}
        The signal's shape.
    value : float
        A constant's value, a step's height.
    time : float
        When a step or a ramp starts (s).
    slope : float
        A ramp's slope (per s).
    amplitude, frequency_hz, phase_deg, offset : float
        A sine's amplitude, frequency (Hz), phase (degrees) and offset.
    points : tuple of (float, float)
        A table's (t, value) points, in increasing time.
    """

    kind: SignalKind
    value: float = 1.0
    time: float = 0.0
    slope: float = 1.0
    amplitude: float = 1.0
    frequency_hz: float = 1.0
    phase_deg: float = 0.0
    offset: float = 0.0
    points: tuple[tuple[float, float], ...] = ()

    @staticmethod
    def from_dict(data: Mapping[str, Any], name: str) -> Signal:
        """Read a signal from its JSON form (docs/dynamics.md), checked.

        Parameters
        ----------
        data : mapping
            ``{"kind": ..., <the fields of that kind>}``.
        name : str
            The input it drives, for the messages.

        Raises
        ------
        AnalysisError
            An unknown kind or field, a number that is not finite, a table out of order.
        """
        kind = data.get("kind")
        fields = {"constant": ("value",), "step": ("value", "time"), "ramp": ("slope", "time")}
        fields |= {"sine": ("amplitude", "frequency_hz", "phase_deg", "offset"), "table": ("points",)}
        if kind not in fields:
            raise AnalysisError(f"The signal of '{name}' has the kind {kind!r}; kinds: {', '.join(fields)}.")
        unknown = [k for k in data if k != "kind" and k not in fields[kind]]
        if unknown:
            raise AnalysisError(f"A {kind} signal ('{name}') has no field {', '.join(repr(k) for k in unknown)}.")
        values: dict[str, Any] = {}
        for key in fields[kind]:
            if key not in data:
                continue
            if key == "points":
                raw = data["points"]
                if not isinstance(raw, list) or not raw or len(raw) > MAX_POINTS:
                    raise AnalysisError(f"The table of '{name}' needs 1 to {MAX_POINTS} [t, value] points.")
                points = tuple((float(p[0]), float(p[1])) for p in raw)
                times = [t for t, _ in points]
                if any(b < a for a, b in itertools.pairwise(times)) or not np.all(np.isfinite(points)):
                    raise AnalysisError(f"The table of '{name}' must have finite points in increasing time.")
                values["points"] = points
            else:
                number = data[key]
                if isinstance(number, bool) or not isinstance(number, (int, float)) or not np.isfinite(number):
                    raise AnalysisError(f"The {key} of the signal of '{name}' must be a finite number.")
                values[key] = float(number)
        return Signal(kind, **values)

    def sample(self, t: Array) -> Array:
        """Return the signal's values at the times ``t``.

        Parameters
        ----------
        t : ndarray
            The times (s).
        """
        if self.kind == "constant":
            return np.full_like(t, self.value)
        if self.kind == "step":
            return np.asarray(np.where(t >= self.time, self.value, 0.0), dtype=float)
        if self.kind == "ramp":
            return np.asarray(np.maximum(t - self.time, 0.0) * self.slope, dtype=float)
        if self.kind == "sine":
            phase = 2 * np.pi * self.frequency_hz * t + np.radians(self.phase_deg)
            return np.asarray(self.offset + self.amplitude * np.sin(phase), dtype=float)
        times = np.array([p[0] for p in self.points])
        values = np.array([p[1] for p in self.points])
        return np.asarray(np.interp(t, times, values), dtype=float)


@dataclass
class TimeResponse:
    """A step or impulse response, or a simulation.

    Attributes
    ----------
    kind : str
        "step", "impulse" or "simulation".
    input : str or None
        The input of a step or impulse.
    t : ndarray
        The sample times (s).
    inputs, outputs : dict of str to ndarray
        Every input's and output's values at the samples (NaN from where the response diverged).
    states : dict of str to ndarray or None
        Every state x = J_x q, when asked for.
    final_value : dict of str to float or None
        A step's final value per output (its DC gain; None where it does not settle).
    """

    kind: str
    input: str | None
    t: Array
    inputs: dict[str, Array]
    outputs: dict[str, Array]
    states: dict[str, Array] | None
    final_value: dict[str, float | None] = field(default_factory=dict)

    def to_dict(self) -> dict[str, object]:
        """Return the response as JSON-ready data (docs/dynamics.md, the answer's ``time_response``)."""
        return {
            "kind": self.kind,
            "input": self.input,
            "t": [float(v) for v in self.t],
            "inputs": {k: finite_floats(v) for k, v in self.inputs.items()},
            "outputs": {k: finite_floats(v) for k, v in self.outputs.items()},
            "states": None if self.states is None else {k: finite_floats(v) for k, v in self.states.items()},
            "final_value": self.final_value,
        }


def default_horizon(linear: LinearModel, points: int = DEFAULT_POINTS) -> float:
    """Choose the time horizon of a response when none is given, from the model's modes.

    Long enough to see the slowest decay settle (6 time constants) and ten periods of the slowest oscillation,
    but no longer than ``points`` samples resolve the fastest oscillation (ten per period: a drivetrain whose
    wheels take minutes to settle still shows its driveline shuffle); 10 s when every mode is rigid; within 1 ms
    and 1,000 s.

    Parameters
    ----------
    linear : LinearModel
    points : int
        The samples of the response.

    Returns
    -------
    float
        Seconds.
    """
    found = linear.modes()
    candidates = [6 * m.time_constant_s for m in found if m.time_constant_s is not None]
    candidates += [10 / m.frequency_hz for m in found if m.kind == "oscillating"]
    if not candidates:
        return 10.0
    horizon = max(candidates)
    fastest = max((m.frequency_hz for m in found if m.kind == "oscillating"), default=0.0)
    if fastest > 0:
        horizon = min(horizon, (points - 1) / (SAMPLES_PER_PERIOD * fastest))
    return float(np.clip(horizon, 1e-3, 1e3))


def points_to_draw(linear: LinearModel, t_end: float, least: int = DEFAULT_POINTS, most: int = 10_000) -> int:
    """Choose the samples of a response over ``t_end`` when none are given: enough to draw the fastest mode.

    :data:`SAMPLES_PER_PERIOD` per period of the fastest oscillating mode, within ``least`` and ``most``: a
    drivetrain's shuffle (a few Hz) seen over seconds also shows its propeller-shaft mode (150 Hz) as a curve.
    Past ``most`` the response still has ``most`` samples (and the answer warns ``coarse_time_grid``).

    Parameters
    ----------
    linear : LinearModel
    t_end : float
        The horizon (s).
    least, most : int
        The bounds of the answer.

    Returns
    -------
    int
        The number of samples, ``t = 0`` and ``t_end`` included.
    """
    fastest = max((m.frequency_hz for m in linear.modes() if m.kind == "oscillating"), default=0.0)
    if not (fastest > 0 and np.isfinite(t_end) and t_end > 0):
        return least
    needed = float(np.ceil(SAMPLES_PER_PERIOD * fastest * t_end)) + 1
    return int(min(max(needed, least), most))


def check_grid(t_end: float, points: int) -> None:
    """Refuse a horizon or a number of samples out of bounds (:class:`AnalysisError`)."""
    if not (0 < t_end <= MAX_T_END) or not np.isfinite(t_end):
        raise AnalysisError(f"The time horizon must be more than 0 and at most {MAX_T_END:g} s, not {t_end:g}.")
    if not 2 <= points <= MAX_POINTS:
        raise AnalysisError(f"A time response has 2 to {MAX_POINTS} points, not {points}.")


def propagate(linear: LinearModel, t: Array, u: Array, q0: Array) -> Array:
    """Compute q at every t (increasing, from t[0]) for inputs u (len(t) x inputs) linear between samples.

    The exact first-order-hold discretization (the matrix exponential of [[A, B, 0], [0, 0, I], [0, 0, 0]] per
    distinct step, as scipy.signal.lsim does), so any stiffness is stable.
    """
    n, m = linear.B.shape
    q = np.empty((len(t), n))
    q[0] = q0
    if n == 0 or len(t) < 2:
        return q
    # Steps equal to 12 digits are one step (a linspace's differences differ in the last bits): one exponential each.
    steps = np.array([float(f"{h:.12g}") for h in np.diff(t)])
    discrete: dict[float, tuple[Array, Array, Array]] = {}
    for h in np.unique(steps):
        block = np.zeros((n + 2 * m, n + 2 * m))
        block[:n, :n] = linear.A * h
        block[:n, n : n + m] = linear.B * h
        block[n : n + m, n + m :] = np.eye(m)
        E = scipy.linalg.expm(block)
        Ad, B1, B2 = E[:n, :n], E[:n, n : n + m], E[:n, n + m :]
        discrete[float(h)] = (Ad, B1 - B2, B2)  # q+ = Ad q + (B1 - B2) u_k + B2 u_k+1
    forcing = np.empty((len(steps), n))
    transitions = []
    for k, h in enumerate(steps):
        Ad, G0, G1 = discrete[float(h)]
        forcing[k] = G0 @ u[k] + G1 @ u[k + 1]
        transitions.append(Ad)
    with np.errstate(over="ignore", invalid="ignore"):  # an unstable model overflows: cut below
        for k, Ad in enumerate(transitions):
            q[k + 1] = Ad @ q[k] + forcing[k]
    bad = ~np.all(np.isfinite(q), axis=1)
    if bad.any():
        q[int(np.argmax(bad)) :] = np.nan  # diverged: from there on no number, not garbage
    return q


def time_response(
    linear: LinearModel,
    kind: Literal["step", "impulse", "simulation"] = "step",
    *,
    input: str | None = None,
    inputs: Mapping[str, Signal] | None = None,
    t_end: float | None = None,
    points: int = DEFAULT_POINTS,
    initial_state: Mapping[str, float] | None = None,
    states: bool = False,
) -> TimeResponse:
    """Compute the step or impulse response from one input, or a simulation with a signal per input.

    Exactly discretized (first-order hold, see the module). The default horizon comes from the model's modes and a
    step's final values from :meth:`LinearModel.dc_gains`, both computed once per model (before issue 17 they were
    arguments, ``modes`` and ``dc_gain``).

    Parameters
    ----------
    linear : LinearModel
    kind : {"step", "impulse", "simulation"}
        A unit step of torque, a unit impulse (q jumps by B e_j at 0+), or the given signals.
    input : str, optional
        The input of a step or impulse (default the first).
    inputs : mapping of str to Signal, optional
        A simulation's signals by input id (missing ones 0).
    t_end : float, optional
        The horizon in s (default :func:`default_horizon`).
    points : int, default 1000
        2 to 20,000 samples from 0 to ``t_end``.
    initial_state : mapping of str to float, optional
        Values of some states (default rest); see :meth:`LinearModel.coordinates_from_states`.
    states : bool, default False
        Also every state x = J_x q.

    Returns
    -------
    TimeResponse

    Raises
    ------
    AnalysisError
        An unknown kind or input, a model without inputs for a step, a grid out of bounds, an initial state that
        breaks the constraints.

    Examples
    --------
    >>> import gearspace
    >>> from gearspace import analysis
    >>> lm = analysis.linear_model(gearspace.build_model(gearspace.example("paper_fig3"), symbolic=False))
    >>> step = analysis.time_response(lm, "step", input="T_engine", t_end=10)
    >>> round(float(step.outputs["n_wheel_L"][-1]), 4), round(step.final_value["n_wheel_L"], 4)
    (-0.3596, -2.8504)
    """
    horizon = default_horizon(linear, points) if t_end is None else float(t_end)
    check_grid(horizon, points)
    t = np.linspace(0.0, horizon, points)
    u = np.zeros((points, len(linear.inputs)))
    q0 = linear.coordinates_from_states(initial_state or {})
    chosen = None
    if kind in ("step", "impulse"):
        if not linear.inputs:
            raise AnalysisError("The model has no inputs: add a torque input to see a step or impulse response.")
        chosen = input if input is not None else linear.inputs[0]
        if chosen not in linear.inputs:
            raise AnalysisError(f"'{chosen}' is not an input of the model (inputs: {', '.join(linear.inputs)}).")
        j = linear.inputs.index(chosen)
        if kind == "step":
            u[:, j] = 1.0
        else:
            q0 = q0 + linear.B[:, j]  # a unit impulse of torque: q jumps by B e_j at t = 0+
    elif kind == "simulation":
        for name, signal in (inputs or {}).items():
            if name not in linear.inputs:
                raise AnalysisError(f"'{name}' is not an input of the model (inputs: {', '.join(linear.inputs)}).")
            u[:, linear.inputs.index(name)] = signal.sample(t)
    else:
        raise AnalysisError(f"A time response is a step, an impulse or a simulation, not {kind!r}.")
    q = propagate(linear, t, u, q0)
    with np.errstate(over="ignore", invalid="ignore"):
        y = q @ linear.C.T + u @ linear.D.T
    final: dict[str, float | None] = {}
    if kind == "step" and chosen is not None:
        j = linear.inputs.index(chosen)
        dc = linear.dc_gains()
        for i, name in enumerate(linear.outputs):
            gain = None if dc is None else dc[i, j]
            final[name] = float(gain) if gain is not None and np.isfinite(gain) else None
    x = q @ linear.J_x.T if states else None
    return TimeResponse(
        kind,
        chosen,
        t,
        {name: u[:, j] for j, name in enumerate(linear.inputs)},
        {name: y[:, i] for i, name in enumerate(linear.outputs)},
        None if x is None else {name: x[:, i] for i, name in enumerate(linear.states)},
        final,
    )
