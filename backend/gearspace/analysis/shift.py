"""A simulation across a sequence of modes (shifts).

The model of each mode between its switch times, and at each switch the state mapped by the physics of the
method's coordinates.

When clutches engage, their impulse acts along the new constraints' J_f^T, which J_x,new^T annihilates: the
generalized momentum of the new coordinates is kept, M_q,new q+ = J_x,new^T M_bar x- with x- = J_x,old q-
(angular momentum is conserved, kinetic energy is lost). When clutches open, every motion stays possible and
the same formula gives x+ = x- (the speeds are continuous). Torsions are continuous either way (unit rows of
J_x, unit entries of M_bar). The energy lost is the kinetic energy before minus after (torsions, hence the
springs' energy, do not jump).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..core import Topology, TopologyError, build_model, with_engagement
from .linear import AnalysisError, Array, LinearModel, finite_floats, linear_model
from .time import DEFAULT_POINTS, Signal, check_grid, default_horizon, propagate

MAX_SEGMENTS = 64


@dataclass(frozen=True)
class Switch:
    """At ``time`` the drivetrain enters a mode: ``mode`` (a name of the document's shift table) or ``engaged``."""

    time: float
    engaged: tuple[str, ...]
    mode: str | None = None


@dataclass
class ShiftSimulation:
    """A simulation through a sequence of modes of a shift table.

    Attributes
    ----------
    t : ndarray
        The sample times (s); each switch time twice (before, after).
    outputs, states : dict of str to ndarray
        Every output and every state (shaft speeds and torsions) at the samples.
    segments : list of dict
        Per mode entered: ``start``, ``end``, ``mode``, ``engaged``, ``dof``.
    events : list of dict
        Per switch: ``time``, ``from``, ``to``, ``applied``, ``released``, ``kinetic_energy_before_j``,
        ``kinetic_energy_after_j``, ``energy_lost_j``.
    """

    t: Array
    outputs: dict[str, Array]
    states: dict[str, Array]
    segments: list[dict[str, Any]]
    events: list[dict[str, Any]]

    def to_dict(self) -> dict[str, object]:
        """Return the simulation as JSON-ready data (docs/dynamics.md, the answer's ``shift``)."""
        return {
            "t": [float(v) for v in self.t],
            "outputs": {k: finite_floats(v) for k, v in self.outputs.items()},
            "states": {k: finite_floats(v) for k, v in self.states.items()},
            "segments": self.segments,
            "events": self.events,
            "slip": None,  # a slip-phase shift's own results (SlipShiftSimulation)
        }


def switches(topology: Topology, sequence: Sequence[Mapping[str, Any]]) -> list[Switch]:
    """Read and check a sequence: times from 0 increasing, modes of the shift table, clutches of the drawing.

    Raises
    ------
    AnalysisError
        The first problem found, named.
    """
    if not 1 <= len(sequence) <= MAX_SEGMENTS:
        raise AnalysisError(f"A shift sequence has 1 to {MAX_SEGMENTS} entries, not {len(sequence)}.")
    clutches = {c.id for c in topology.components if c.type == "clutch"}
    table = {m.name: m.engaged for m in topology.shift_table.modes} if topology.shift_table else {}
    out: list[Switch] = []
    for k, entry in enumerate(sequence):
        time = entry.get("time")
        if isinstance(time, bool) or not isinstance(time, (int, float)) or not np.isfinite(time):
            raise AnalysisError(f"Entry {k} of the shift sequence needs a finite 'time' (s).")
        if k == 0 and time != 0:
            raise AnalysisError("The shift sequence starts at time 0 (its first entry is the mode to start in).")
        if out and time <= out[-1].time:
            raise AnalysisError(f"The times of the shift sequence must increase (entry {k}: {time:g} s).")
        mode = entry.get("mode")
        if mode is not None:
            if entry.get("engaged") is not None:
                raise AnalysisError(f"Entry {k} of the shift sequence gives both a mode and the engaged clutches.")
            if mode not in table:
                known = ", ".join(table) or "none: the document has no shift table"
                raise AnalysisError(
                    f"The shift sequence names the mode {str(mode)[:40]!r}; the shift table's modes: {known}."
                )
            engaged = tuple(table[mode])
        else:
            raw = entry.get("engaged")
            if not isinstance(raw, list):
                raise AnalysisError(f"Entry {k} of the shift sequence needs a 'mode' or an 'engaged' list of clutches.")
            unknown = [c for c in raw if c not in clutches]
            if unknown:
                raise AnalysisError(f"Entry {k} of the shift sequence engages {unknown[0]!r}, which is not a clutch.")
            engaged = tuple(dict.fromkeys(raw))
        out.append(Switch(float(time), engaged, mode))
    return out


def mode_model(topology: Topology, engaged: Sequence[str], label: str) -> LinearModel:
    """Make the linear model of the drivetrain with the clutches ``engaged`` (an :class:`AnalysisError` if none)."""
    try:
        return linear_model(build_model(with_engagement(topology, engaged), symbolic=False))
    except TopologyError as exc:
        reason = "; ".join(d.message for d in exc.errors) or str(exc)
        raise AnalysisError(f"The mode {label} has no model: {reason}") from None


def simulate_shift(
    drivetrain: Topology | LinearModel,
    sequence: Sequence[Mapping[str, Any]],
    t_end: float | None = None,
    inputs: Mapping[str, Signal] | None = None,
    points: int = DEFAULT_POINTS,
    initial_state: Mapping[str, float] | None = None,
) -> ShiftSimulation:
    """Simulate through the modes of a sequence, each from its switch time to the next.

    Parameters
    ----------
    drivetrain : Topology or LinearModel
        The drivetrain (a linear model: the topology it was built from); each mode's model comes from it with
        that mode's clutches engaged.
    sequence : sequence of mapping
        Each ``{"time", "mode"}`` (a name of the shift table) or ``{"time", "engaged": [clutch ids]}``; times from
        0, increasing; at most 64.
    t_end : float, optional
        The end (s); default :func:`~gearspace.analysis.time.default_horizon` of the drivetrain as drawn.
    inputs : mapping of str to Signal, optional
        By input id: torque inputs, and the torques of clutches while they slip (missing ones 0).
    points : int, default 1000
        Samples from 0 to ``t_end`` (each switch time is added).
    initial_state : mapping of str to float, optional
        Values of some states of the first mode (default rest).

    Returns
    -------
    ShiftSimulation

    Raises
    ------
    AnalysisError
        A bad sequence, a mode without a model, an input no mode has, a grid out of bounds.
    """
    if isinstance(drivetrain, LinearModel):
        topology = drivetrain.model.topology
        if t_end is None:
            t_end = default_horizon(drivetrain, points)
    else:
        topology = drivetrain
        if t_end is None:
            t_end = default_horizon(linear_model(build_model(topology, symbolic=False)), points)
    t_end = float(t_end)
    check_grid(t_end, points)
    plan = switches(topology, sequence)
    if plan[-1].time >= t_end:
        raise AnalysisError(f"The last switch ({plan[-1].time:g} s) must come before the end ({t_end:g} s).")
    models: dict[tuple[str, ...], LinearModel] = {}
    grid = np.linspace(0.0, t_end, points)
    signals = dict(inputs or {})
    t_all: list[Array] = []
    x_all: list[Array] = []
    y_all: list[Array] = []
    segments: list[dict[str, Any]] = []
    events: list[dict[str, Any]] = []
    q: Array | None = None
    previous: LinearModel | None = None
    x_before: Array | None = None
    known_inputs: set[str] = set()
    for k, switch in enumerate(plan):
        key = tuple(sorted(switch.engaged))
        label = (
            repr(switch.mode) if switch.mode is not None else f"with {', '.join(switch.engaged) or 'no clutch'} engaged"
        )
        if key not in models:
            models[key] = mode_model(topology, switch.engaged, label)
        linear = models[key]
        known_inputs |= set(linear.inputs)
        end = plan[k + 1].time if k + 1 < len(plan) else t_end
        t = np.unique(np.concatenate([[switch.time], grid[(grid > switch.time) & (grid < end)], [end]]))
        if previous is None:
            q = linear.coordinates_from_states(initial_state or {})
        else:
            assert x_before is not None
            q = engage(linear, x_before)
            x_after = linear.J_x @ q
            before, after = previous.kinetic_energy(x_before), linear.kinetic_energy(x_after)
            old = plan[k - 1]
            events.append(
                {
                    "time": switch.time,
                    "from": old.mode,
                    "to": switch.mode,
                    "applied": [c for c in switch.engaged if c not in old.engaged],
                    "released": [c for c in old.engaged if c not in switch.engaged],
                    "kinetic_energy_before_j": before,
                    "kinetic_energy_after_j": after,
                    "energy_lost_j": before - after,
                }
            )
        u = np.zeros((len(t), len(linear.inputs)))
        for j, name in enumerate(linear.inputs):
            if name in signals:
                u[:, j] = signals[name].sample(t)
        assert q is not None
        qs = propagate(linear, t, u, q)
        xs = qs @ linear.J_x.T
        t_all.append(t)
        x_all.append(xs)
        y_all.append(qs @ linear.C.T + u @ linear.D.T)
        segments.append(
            {
                "start": switch.time,
                "end": end,
                "mode": switch.mode,
                "engaged": list(switch.engaged),
                "dof": len(linear.coordinates),
            }
        )
        previous, x_before = linear, xs[-1]
    unknown = [name for name in signals if name not in known_inputs]
    if unknown:
        raise AnalysisError(
            f"The shift's inputs name {unknown[0]!r}, which is no input of any of its modes (torque inputs, and the "
            "clutches that slip in some mode)."
        )
    assert previous is not None
    t_joined = np.concatenate(t_all)
    x_joined = np.concatenate(x_all)
    y_joined = np.concatenate(y_all)
    return ShiftSimulation(
        t_joined,
        {name: y_joined[:, i] for i, name in enumerate(previous.outputs)},
        {name: x_joined[:, i] for i, name in enumerate(previous.states)},
        segments,
        events,
    )


def engage(linear: LinearModel, x_before: Array) -> Array:
    """Find q+ of the new mode from the state x- before the switch: M_q q+ = J_x^T M_bar x- (the momentum kept)."""
    if not linear.coordinates:
        return np.zeros(0)
    M_bar = linear.M_bar
    M_q = linear.J_x.T @ M_bar @ linear.J_x
    return np.asarray(np.linalg.solve(M_q, linear.J_x.T @ M_bar @ x_before), dtype=float)
