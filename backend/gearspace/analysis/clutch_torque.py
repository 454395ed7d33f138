"""The torque an on-coming shift element is given while it slips: a profile in time since the shift starts.

A magnitude T_c >= 0 (N m): constant, a ramp from an initial to a final value over a duration, a table of
[tau, T] points, or a "pressure-like" first-order fill (nothing before a fill delay, then T_max (1 - e^(-t/tau))).
The simulation applies it against the slip, linear between samples like every input (a ramp and a table exactly:
their kinks are added to the samples; the fill by its samples).
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from .linear import AnalysisError, Array
from .time import MAX_POINTS

ProfileKind = Literal["constant", "ramp", "table", "fill"]
FIELDS: dict[str, tuple[str, ...]] = {
    "constant": ("value",),
    "ramp": ("initial", "final", "duration"),
    "table": ("points",),
    "fill": ("max", "delay", "time_constant"),
}
REQUIRED: dict[str, tuple[str, ...]] = {
    "constant": ("value",),
    "ramp": ("final", "duration"),
    "table": ("points",),
    "fill": ("max", "time_constant"),
}


@dataclass(frozen=True)
class ClutchTorque:
    """The torque magnitude of a slipping element over the time since the shift starts.

    Attributes
    ----------
    kind : {"constant", "ramp", "table", "fill"}
        ``constant`` (``value``), ``ramp`` (``initial`` to ``final`` over ``duration`` s, then held), ``table``
        (``points`` [tau, T], linear between, held outside) or ``fill`` (0 before ``delay``, then ``max`` (1 -
        exp(-(tau - delay) / time_constant))).
    value, initial, final, max : float
        Torques (N m), at least 0.
    duration, delay, time_constant : float
        Times (s); ``duration`` and ``time_constant`` more than 0, ``delay`` at least 0.
    points : tuple of (float, float)
        A table's points, in increasing time.

    Examples
    --------
    >>> ramp = ClutchTorque.from_dict({"kind": "ramp", "initial": 50, "final": 250, "duration": 0.2}, "c")
    >>> ramp.sample(np.array([0.0, 0.1, 0.2, 0.5])).tolist(), ramp.breakpoints()
    ([50.0, 150.0, 250.0, 250.0], (0.0, 0.2))
    """

    kind: ProfileKind
    value: float = 0.0
    initial: float = 0.0
    final: float = 0.0
    duration: float = 1.0
    max: float = 0.0
    delay: float = 0.0
    time_constant: float = 1.0
    points: tuple[tuple[float, float], ...] = ()

    @staticmethod
    def from_dict(data: Mapping[str, Any], element: str) -> ClutchTorque:
        """Read a profile from its JSON form, checked (docs/dynamics.md, "Slip-phase shifts").

        Parameters
        ----------
        data : mapping
            ``{"kind": ..., <the fields of that kind>}``.
        element : str
            The element it drives, for the messages.

        Raises
        ------
        AnalysisError
            An unknown kind or field, a missing field, a torque below 0, a time not above 0 where it must be, a
            table not increasing in time.
        """
        if not isinstance(data, Mapping):
            raise AnalysisError(f"The clutch torque of '{element}' is an object with a 'kind'.")
        kind = data.get("kind")
        if kind not in FIELDS:
            raise AnalysisError(f"The clutch torque of '{element}' has the kind {kind!r}; kinds: {', '.join(FIELDS)}.")
        unknown = [k for k in data if k != "kind" and k not in FIELDS[kind]]
        if unknown:
            raise AnalysisError(
                f"A {kind} clutch torque ('{element}') has no field {', '.join(repr(k) for k in unknown)} "
                f"(fields: {', '.join(FIELDS[kind])})."
            )
        missing = [k for k in REQUIRED[kind] if data.get(k) is None]
        if missing:
            raise AnalysisError(f"The {kind} clutch torque of '{element}' needs {', '.join(map(repr, missing))}.")
        values: dict[str, Any] = {}
        for key in FIELDS[kind]:
            if data.get(key) is None:
                continue
            if key == "points":
                values["points"] = _table(data["points"], element)
                continue
            number = data[key]
            if isinstance(number, bool) or not isinstance(number, (int, float)) or not np.isfinite(number):
                raise AnalysisError(f"The {key} of the clutch torque of '{element}' must be a finite number.")
            if key in ("duration", "time_constant") and number <= 0:
                raise AnalysisError(f"The {key} of the clutch torque of '{element}' must be more than 0 s.")
            if number < 0:
                what = "s" if key == "delay" else "N·m: it is a magnitude, applied against the slip"
                raise AnalysisError(
                    f"The {key} of the clutch torque of '{element}' is {number:g}; it cannot be negative ({what})."
                )
            values[key] = float(number)
        return ClutchTorque(kind, **values)

    def sample(self, tau: Array) -> Array:
        """Return the torque (N m) at the times ``tau`` since the shift started (0 before it).

        Parameters
        ----------
        tau : ndarray
            Times since the shift's start (s).
        """
        tau = np.asarray(tau, dtype=float)
        if self.kind == "constant":
            out = np.full_like(tau, self.value)
        elif self.kind == "ramp":
            share = np.clip(tau / self.duration, 0.0, 1.0)
            out = self.initial + (self.final - self.initial) * share
        elif self.kind == "table":
            times = np.array([p[0] for p in self.points])
            out = np.interp(tau, times, np.array([p[1] for p in self.points]))
        else:
            since = np.maximum(tau - self.delay, 0.0)
            out = self.max * -np.expm1(-since / self.time_constant)
        return np.asarray(np.where(tau >= 0, out, 0.0), dtype=float)

    def breakpoints(self) -> tuple[float, ...]:
        """Return the times since the start where the profile has a kink (the simulation samples them)."""
        if self.kind == "ramp":
            return (0.0, self.duration)
        if self.kind == "table":
            return tuple(dict.fromkeys(t for t, _ in self.points if t >= 0))
        if self.kind == "fill":
            return (self.delay,)
        return (0.0,)


def _table(raw: Any, element: str) -> tuple[tuple[float, float], ...]:
    if not isinstance(raw, list) or not raw or len(raw) > MAX_POINTS:
        raise AnalysisError(f"The clutch torque table of '{element}' needs 1 to {MAX_POINTS} [t, torque] points.")
    points: list[tuple[float, float]] = []
    for k, point in enumerate(raw):
        ok = isinstance(point, (list, tuple)) and len(point) == 2
        ok = ok and all(not isinstance(v, bool) and isinstance(v, (int, float)) and np.isfinite(v) for v in point)
        if not ok:
            raise AnalysisError(f"Point {k} of the clutch torque table of '{element}' is not a [t, torque] pair.")
        points.append((float(point[0]), float(point[1])))
    for k, (a, b) in enumerate(itertools.pairwise(points)):
        if b[0] <= a[0]:
            raise AnalysisError(
                f"The clutch torque table of '{element}' must increase in time: point {k + 1} ({b[0]:g} s) does not "
                f"come after point {k} ({a[0]:g} s)."
            )
    negative = [k for k, (_, v) in enumerate(points) if v < 0]
    if negative:
        raise AnalysisError(
            f"The clutch torque table of '{element}' has a negative torque at point {negative[0]} "
            f"({points[negative[0]][1]:g} N·m); it is a magnitude, applied against the slip."
        )
    return tuple(points)
