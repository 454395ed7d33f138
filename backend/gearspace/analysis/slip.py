"""A shift with its slip phase: the on-coming element slips with a prescribed torque and locks at zero slip speed.

The off-going element releases at the start (docs/dynamics.md, "Slip-phase shifts").

Three models, each the drivetrain with some clutches engaged: the ``from`` gear until ``start``; from ``start`` the
``from`` gear less the off-going element, the on-coming element open, its torque an input of u (+1 on its shaft a,
-1 on b, as the paper treats a slipping clutch) set to -T_c(t - start) sign(s0), against the slip speed s0 = w_a -
w_b it had at ``start``; from the instant its slip speed crosses zero, the ``to`` gear. The crossing is the root of
the slip speed on the exact solution within the step (first-order hold: the inputs linear between samples), found
to machine precision, not to the grid. At each switch the state is mapped as in :mod:`.shift` (the momentum of the
new coordinates kept): releasing keeps every speed, and locking at zero slip loses no energy (reported, ~0).

Along the way every power is integrated exactly over each step (:mod:`.energy`): the work of each input, the energy
the dampers take and the energy the slipping element dissipates, T_c |s| (the negative of its input's work), so the
energy balance initial + work = final + damping + clutch + jumps closes to rounding (its residual is reported).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.linalg
import scipy.optimize

from ..core import Clutch, Code, Diagnostic, FlexibleShaft, Topology, build_model
from ..core.diagnostics import warning
from .energy import EnergyModel, Linear, energy_model
from .linear import AnalysisError, Array, LinearModel, finite_floats, linear_model
from .shift import ShiftSimulation, engage, mode_model
from .slip_plan import SlipPlan, slip_plan
from .time import DEFAULT_POINTS, Signal, check_grid, default_horizon

_ZERO_SLIP = 1e-12  # |s0| at most this times the largest speed: the element is in step already and locks at once


@dataclass
class Phase:
    """One stretch of the simulation in one model: its samples, inputs, coordinates and exact step integrals."""

    name: str
    energy: EnergyModel
    t: Array
    u: Array
    q: Array
    integrals: dict[str, Array]  # per form: the integral over each step

    @property
    def linear(self) -> LinearModel:
        """The phase's linear model."""
        return self.energy.linear

    @property
    def x(self) -> Array:
        """The states at the samples."""
        return np.asarray(self.q @ self.linear.J_x.T, dtype=float)

    def total(self, form: str) -> float:
        """The integral of a form (a power) over the phase (0 when the model has no such input)."""
        return float(np.sum(self.integrals[form])) if form in self.integrals else 0.0


@dataclass
class SlipShiftSimulation(ShiftSimulation):
    """A shift with its slip phase: the :class:`ShiftSimulation` fields and the slip's own results.

    Attributes
    ----------
    t : ndarray
        The sample times (s); the shift's start and the lock instant twice (before, after).
    outputs, states : dict of str to ndarray
        Every output and every state (shaft speeds and torsions) at the samples.
    segments : list of dict
        Per phase (the ``from`` gear, the slip, the ``to`` gear): ``start``, ``end``, ``mode``, ``engaged``, ``dof``.
    events : list of dict
        The release at the start and the lock: ``time``, ``from``, ``to``, ``applied``, ``released``,
        ``kinetic_energy_before_j``, ``kinetic_energy_after_j``, ``energy_lost_j``.
    slip : dict
        The answer's ``shift.slip`` (docs/dynamics.md): the elements, the lock, the series (clutch torque, element
        torques, slip speed, output torque, engine speed, clutch power and energy), the output torque's figures and
        the energy balance.
    warnings : list of Diagnostic
        ``clutch_not_locked``, ``clutch_slips_after_lock``.
    """

    slip: dict[str, Any] = field(default_factory=dict)
    warnings: list[Diagnostic] = field(default_factory=list)

    def to_dict(self) -> dict[str, object]:
        """Return the simulation as JSON-ready data (the answer's ``shift``, with ``slip``)."""
        out = super().to_dict()
        out["slip"] = self.slip
        return out


def simulate_slip_shift(
    drivetrain: Topology | LinearModel,
    slip: SlipPlan | Mapping[str, Any],
    t_end: float | None = None,
    inputs: Mapping[str, Signal] | None = None,
    points: int = DEFAULT_POINTS,
    initial_state: Mapping[str, float] | None = None,
) -> SlipShiftSimulation:
    """Simulate a shift with its slip phase: the ``from`` gear, the slip of the on-coming element, its lock.

    Parameters
    ----------
    drivetrain : Topology or LinearModel
        The drivetrain (a linear model: the topology it was built from).
    slip : SlipPlan or mapping
        The shift: ``{"from", "to", "oncoming", "offgoing", "start", "clutch_torque", "output", "engine"}``
        (:func:`~gearspace.analysis.slip_plan.slip_plan` reads it).
    t_end : float, optional
        The end (s); default the horizon of the drivetrain as drawn.
    inputs : mapping of str to Signal, optional
        The torque inputs' signals (absolute time; missing ones 0); not the on-coming or off-going element.
    points : int, default 1000
        Samples from 0 to ``t_end`` (the shift's start, the profile's kinks and the lock instant are added).
    initial_state : mapping of str to float, optional
        Values of some states of the ``from`` gear (default rest).

    Returns
    -------
    SlipShiftSimulation

    Raises
    ------
    AnalysisError
        A bad shift (named), a gear without a model, an input no model has, a grid out of bounds.

    Examples
    --------
    Two free inertias, 0.5 and 1.5 kg m^2, at 100 and 20 rad/s, a clutch between them pressed with 40 N m: it locks
    after (w1 - w2) / (T (1/J1 + 1/J2)) = 0.75 s and dissipates J1 J2 (w1 - w2)^2 / (2 (J1 + J2)) = 1200 J.

    >>> import gearspace
    >>> doc = {"schema_version": 1, "components": [
    ...     {"id": "a", "type": "rigid_shaft", "inertia": 0.5, "damping": 0},
    ...     {"id": "b", "type": "rigid_shaft", "inertia": 1.5, "damping": 0},
    ...     {"id": "c", "type": "clutch", "ports": {"a": "a", "b": "b"}, "engaged": False}]}
    >>> shift = simulate_slip_shift(gearspace.load(doc), {"from": [], "to": ["c"], "start": 0.5,
    ...     "clutch_torque": {"kind": "constant", "value": 40}, "output": "b", "engine": "a"},
    ...     t_end=3, points=7, initial_state={"a": 100, "b": 20})
    >>> round(shift.slip["time_to_lock"], 9), round(shift.slip["dissipated_energy_j"], 6)
    (0.75, 1200.0)
    """
    topology = drivetrain.model.topology if isinstance(drivetrain, LinearModel) else drivetrain
    plan = slip if isinstance(slip, SlipPlan) else slip_plan(topology, slip)
    if t_end is None:
        drawn = (
            drivetrain if isinstance(drivetrain, LinearModel) else linear_model(build_model(topology, symbolic=False))
        )
        t_end = default_horizon(drawn, points)
    t_end = float(t_end)
    check_grid(t_end, points)
    if plan.start >= t_end:
        raise AnalysisError(f"The shift's start ({plan.start:g} s) must come before the end ({t_end:g} s).")
    signals = dict(inputs or {})
    for element in (plan.oncoming, plan.offgoing):
        if element is not None and element in signals:
            raise AnalysisError(
                f"The inputs name '{element}', the shift's {'on-coming' if element == plan.oncoming else 'off-going'} "
                "element: its torque comes from the shift (the clutch torque; released: 0)."
            )
    from_label = repr(plan.from_gear) if plan.from_gear is not None else "the 'from' gear"
    to_label = repr(plan.to_gear) if plan.to_gear is not None else "the 'to' gear"
    models = {
        "from": energy_model(mode_model(topology, plan.from_engaged, from_label)),
        "slip": energy_model(mode_model(topology, plan.slipping_engaged, f"of the slip of '{plan.oncoming}'")),
        "to": energy_model(mode_model(topology, plan.to_engaged, to_label)),
    }
    known = set().union(*(m.linear.inputs for m in models.values()))
    unknown = [name for name in signals if name not in known]
    if unknown:
        raise AnalysisError(
            f"The shift's inputs name {unknown[0]!r}, which is no input of its gears (torque inputs, and the clutches "
            "open in them)."
        )
    grid = _grid(t_end, points, plan, signals)

    def torques(phase: str, linear: LinearModel, t: Array, direction: float) -> Array:
        u = np.zeros((len(t), len(linear.inputs)))
        for j, name in enumerate(linear.inputs):
            if name == plan.oncoming:
                if phase == "slip":
                    u[:, j] = -direction * plan.clutch_torque.sample(t - plan.start)
            elif name in signals:
                u[:, j] = signals[name].sample(t)
        return u

    before = models["from"]
    t_a = _span(grid, 0.0, plan.start)
    u_a = torques("from", before.linear, t_a, 0.0)
    if plan.uniform_start and initial_state:
        q0 = uniform_motion(before.linear, initial_state, u_a[0], from_label)
    else:
        q0 = before.linear.coordinates_from_states(initial_state or {})
    phases = [_run("from", before, t_a, u_a, q0)]
    x_start = phases[0].x[-1]
    slipping = models["slip"]
    q_slip = engage(slipping.linear, x_start)
    states = slipping.linear.states
    a, b = (states.index(s) for s in _shafts(topology, plan.oncoming))
    slip_row = slipping.linear.J_x[a] - slipping.linear.J_x[b]
    s0 = float(slip_row @ q_slip)
    scale = max(1.0, float(np.max(np.abs(x_start)))) if len(x_start) else 1.0
    direction = 0.0 if abs(s0) <= _ZERO_SLIP * scale else float(np.sign(s0))
    lock_time: float | None = None
    if direction == 0.0:
        lock_time = plan.start
    else:
        t_b = _span(grid, plan.start, t_end)
        phase, lock_time = _run_until_lock(
            slipping, t_b, torques("slip", slipping.linear, t_b, direction), q_slip, slip_row, direction
        )
        phases.append(phase)
    if lock_time is not None:
        after = models["to"]
        x_lock = phases[-1].x[-1]
        q_to = engage(after.linear, x_lock)
        t_c = _span(grid, lock_time, t_end)
        phases.append(_run("to", after, t_c, torques("to", after.linear, t_c, direction), q_to))
    return _assemble(topology, plan, phases, direction, lock_time, signals)


def uniform_motion(linear: LinearModel, given: Mapping[str, float], u0: Array, label: str = "the gear") -> Array:
    """Find the coordinates of a gear turning as one body at the given speeds, accelerating uniformly under ``u0``.

    Every flexible shaft's ends turn at one speed and their accelerations are those of one rigid motion of the gear
    (q' = A q + B u0 lies in the rigid motions: speeds in the gear's kinematics, no torsion rate), so the torsions
    carry just the torques of that acceleration and nothing vibrates at the start.

    Parameters
    ----------
    linear : LinearModel
        The gear's model.
    given : mapping of str to float
        Speeds of some rigid shafts (e.g. the engine's), which fix the motion.
    u0 : ndarray
        The inputs at the start.
    label : str
        The gear, for the message.

    Returns
    -------
    ndarray
        q at the start.

    Raises
    ------
    AnalysisError
        A state the model does not have, or speeds no uniform motion of the gear has.
    """
    n = len(linear.coordinates)
    shafts = linear.model.topology.of_type(FlexibleShaft)
    if n == 0 or not shafts:  # nothing to wind up: the speeds as given
        return linear.coordinates_from_states(given)
    index = {s: i for i, s in enumerate(linear.states)}
    unknown = [s for s in given if s not in index]
    if unknown:
        raise AnalysisError(f"The initial state names {unknown[0]!r}, which is not a state of the model.")
    rows = [linear.J_x[index[f.a]] - linear.J_x[index[f.b]] for f in shafts] + [linear.J_x[index[f.id]] for f in shafts]
    rigid = scipy.linalg.null_space(np.array(rows))
    picked = [index[s] for s in given]
    values = np.array([float(v) for v in given.values()])
    if not np.all(np.isfinite(values)):
        raise AnalysisError("The initial state has a value that is not a finite number.")
    d = rigid.shape[1]
    system = np.zeros((n + len(picked), n + d))
    system[:n, :n] = linear.A
    system[:n, n:] = -rigid
    system[n:, :n] = linear.J_x[picked]
    rhs = np.concatenate([-(linear.B @ u0), values])
    solution, *_ = np.linalg.lstsq(system, rhs, rcond=None)
    residual = system @ solution - rhs
    if np.max(np.abs(residual)) > 1e-8 * max(1.0, float(np.max(np.abs(rhs)))):
        raise AnalysisError(
            f"The initial speeds ({', '.join(given)}) do not fit one uniform motion of {label}: give the speed of "
            "one shaft (e.g. the engine's), or set uniform_start to false."
        )
    return np.asarray(solution[:n], dtype=float)


def _grid(t_end: float, points: int, plan: SlipPlan, signals: Mapping[str, Signal]) -> Array:
    """The samples: the even grid, the shift's start, the profile's kinks and the signals' kinks."""
    extra = [plan.start] + [plan.start + tau for tau in plan.clutch_torque.breakpoints()]
    for signal in signals.values():
        if signal.kind == "table":
            extra += [t for t, _ in signal.points]
        elif signal.kind in ("ramp", "step"):
            extra.append(signal.time)
    inside = [t for t in extra if 0 < t < t_end]
    return np.unique(np.concatenate([np.linspace(0.0, t_end, points), inside]))


def _span(grid: Array, start: float, end: float) -> Array:
    """The samples of a phase: its start, the grid's samples strictly inside, its end."""
    return np.unique(np.concatenate([[start], grid[(grid > start) & (grid < end)], [end]]))


def _shafts(topology: Topology, clutch: str) -> tuple[str, str]:
    component = topology.by_id(clutch)
    assert isinstance(component, Clutch)
    return component.a, component.b


def _augmented(q: Array, u: Array, v: Array) -> Array:
    return np.concatenate([q, u, v])


def _slopes(t: Array, u: Array) -> Array:
    """The inputs' slopes over each step (0 over a step of no length)."""
    h = np.diff(t)[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(h > 0, np.diff(u, axis=0) / np.where(h > 0, h, 1.0), 0.0)


def _run(name: str, energy: EnergyModel, t: Array, u: Array, q0: Array) -> Phase:
    """Step a model over the samples ``t`` exactly (first-order hold), with every form's integral per step."""
    n = len(q0)
    q = np.empty((len(t), n))
    q[0] = q0
    integrals = {form: np.zeros(len(t) - 1) for form in energy.forms}
    slopes = _slopes(t, u)
    for k in range(len(t) - 1):
        Phi, G = energy.step(float(t[k + 1] - t[k]))
        z = _augmented(q[k], u[k], slopes[k])
        q[k + 1] = (Phi @ z)[:n]
        for form, g in G.items():
            integrals[form][k] = z @ g @ z
    return Phase(name, energy, t, u, q, integrals)


def _run_until_lock(
    energy: EnergyModel, t: Array, u: Array, q0: Array, slip_row: Array, direction: float
) -> tuple[Phase, float | None]:
    """Step the slip phase until the slip speed crosses zero; cut it at the crossing (None: it did not lock)."""
    n = len(q0)
    q = np.empty((len(t), n))
    q[0] = q0
    integrals = {form: np.zeros(len(t) - 1) for form in energy.forms}
    slopes = _slopes(t, u)
    F = energy.augmented()
    for k in range(len(t) - 1):
        h = float(t[k + 1] - t[k])
        Phi, G = energy.step(h)
        z = _augmented(q[k], u[k], slopes[k])
        q_next = (Phi @ z)[:n]
        if not np.all(np.isfinite(q_next)):
            raise AnalysisError(f"The slip phase diverged at {t[k]:.4g} s (the model grows without bound).")
        if direction * float(slip_row @ q_next) > 0:
            q[k + 1] = q_next
            for form, g in G.items():
                integrals[form][k] = z @ g @ z
            continue

        def slip_at(tau: float, z: Array = z) -> float:
            return direction * float(slip_row @ (scipy.linalg.expm(F * tau) @ z)[:n])

        tau = h if slip_at(h) == 0 else float(scipy.optimize.brentq(slip_at, 0.0, h, xtol=1e-15 * max(h, 1e-300)))
        Phi_tau, G_tau = energy.step(tau, keep=False)
        t_cut = np.concatenate([t[: k + 1], [t[k] + tau]])
        u_cut = np.concatenate([u[: k + 1], [u[k] + slopes[k] * tau]])
        q[k + 1] = (Phi_tau @ z)[:n]
        for form, g in G_tau.items():
            integrals[form][k] = z @ g @ z
        cut = {form: values[: k + 1] for form, values in integrals.items()}
        return Phase("slip", energy, t_cut, u_cut, q[: k + 2], cut), float(t_cut[-1])
    return Phase("slip", energy, t, u, q, integrals), None


def _element_torque(phase: Phase, element: str | None) -> Array:
    """The torque an element applies to its shaft a: its input where it slips, its reaction where it is engaged."""
    count = len(phase.t)
    if element is None:
        return np.full(count, np.nan)
    linear = phase.linear
    if element in linear.inputs:
        return np.asarray(phase.u[:, linear.inputs.index(element)], dtype=float)
    reaction = phase.energy.reaction(element)
    return np.full(count, np.nan) if reaction is None else reaction(phase.q, phase.u)


def _output_torque(topology: Topology, phase: Phase, plan: SlipPlan) -> Array:
    if plan.output_kind == "flexible":
        shaft = topology.by_id(plan.output)
        assert isinstance(shaft, FlexibleShaft)
        measure: Linear = phase.energy.flexible_torque(shaft)
    else:
        measure = phase.energy.shaft_torque(plan.output)
    return measure(phase.q, phase.u)


def _assemble(
    topology: Topology,
    plan: SlipPlan,
    phases: list[Phase],
    direction: float,
    lock_time: float | None,
    signals: Mapping[str, Signal],
) -> SlipShiftSimulation:
    """Join the phases into the answer: series, segments, events, the slip's figures and the energy balance."""
    states = phases[0].linear.states
    ia, ib = (states.index(s) for s in _shafts(topology, plan.oncoming))
    ie = states.index(plan.engine)
    t = np.concatenate([p.t for p in phases])
    x = np.concatenate([p.x for p in phases])
    y = np.concatenate([p.q @ p.linear.C.T + p.u @ p.linear.D.T for p in phases])
    outputs = phases[0].linear.outputs
    capacity = np.concatenate(
        [plan.clutch_torque.sample(p.t - plan.start) if p.name != "from" else np.zeros(len(p.t)) for p in phases]
    )
    slip_speed = x[:, ia] - x[:, ib]
    power, energy_series = [], []
    dissipated = 0.0
    for p in phases:
        if p.name == "slip":
            steps = -p.integrals[plan.oncoming]
            energy_series.append(dissipated + np.concatenate([[0.0], np.cumsum(steps)]))
            dissipated += float(np.sum(steps))
            power.append(np.abs(p.u[:, p.linear.inputs.index(plan.oncoming)]) * np.abs(p.x[:, ia] - p.x[:, ib]))
        else:
            energy_series.append(np.full(len(p.t), dissipated))
            power.append(np.zeros(len(p.t)))
    output_torque = np.concatenate([_output_torque(topology, p, plan) for p in phases])
    oncoming_torque = np.concatenate([_element_torque(p, plan.oncoming) for p in phases])
    offgoing_torque = np.concatenate([_element_torque(p, plan.offgoing) for p in phases])

    segments, events, jumps = [], [], []
    names = {"from": (plan.from_gear, plan.from_engaged), "slip": (None, plan.slipping_engaged)}
    names["to"] = (plan.to_gear, plan.to_engaged)
    for k, p in enumerate(phases):
        mode, engaged = names[p.name]
        segments.append(
            {"start": float(p.t[0]), "end": float(p.t[-1]), "mode": mode, "engaged": list(engaged), "dof": len(p.q[0])}
        )
        if k == 0:
            continue
        previous = phases[k - 1]
        before, after = previous.linear.kinetic_energy(previous.x[-1]), p.linear.kinetic_energy(p.x[0])
        jumps.append(before - after)
        old_engaged = names[previous.name][1]
        events.append(
            {
                "time": float(p.t[0]),
                "from": names[previous.name][0],
                "to": mode,
                "applied": [c for c in engaged if c not in old_engaged],
                "released": [c for c in old_engaged if c not in engaged],
                "kinetic_energy_before_j": before,
                "kinetic_energy_after_j": after,
                "energy_lost_j": before - after,
            }
        )
    balance = _balance(plan, phases, jumps)
    energies = [v for k, v in balance.items() if k != "input_work_j"] + [*balance["input_work_j"].values(), dissipated]
    if not all(np.isfinite(energies)):
        raise AnalysisError(
            "The shift's energies overflow (no finite number): are the torques or speeds far larger than a drivetrain's?"
        )
    warnings = _warnings(plan, phases, lock_time, t[-1])
    offsets = np.cumsum([0, *(len(p.t) for p in phases)])
    figures = _torque_figures(t, output_torque, offsets, phases, lock_time)
    lock_jump = jumps[-1] if lock_time is not None and jumps else None
    inputs_nm = {
        name: np.concatenate([signals[name].sample(p.t) if name in signals else np.zeros(len(p.t)) for p in phases])
        for name in phases[0].linear.inputs
        if name not in (plan.oncoming, plan.offgoing) and topology.by_id(name).type == "torque_input"
    }
    slip = {
        "from": plan.from_gear,
        "to": plan.to_gear,
        "from_engaged": list(plan.from_engaged),
        "to_engaged": list(plan.to_engaged),
        "oncoming": plan.oncoming,
        "offgoing": plan.offgoing,
        "start": plan.start,
        "locked": lock_time is not None,
        "lock_time": lock_time,
        "time_to_lock": None if lock_time is None else lock_time - plan.start,
        "slip_direction": int(direction),
        "output": plan.output,
        "engine": plan.engine,
        "clutch_torque_nm": finite_floats(capacity),
        "element_torque_nm": finite_floats(oncoming_torque),
        "offgoing_torque_nm": finite_floats(offgoing_torque),
        "slip_speed_rad_s": finite_floats(slip_speed),
        "output_torque_nm": finite_floats(output_torque),
        "engine_speed_rad_s": finite_floats(x[:, ie]),
        "clutch_power_w": finite_floats(np.concatenate(power)),
        "clutch_energy_j": finite_floats(np.concatenate(energy_series)),
        "input_torques_nm": {name: finite_floats(v) for name, v in inputs_nm.items()},
        "dissipated_energy_j": dissipated,
        "lock_energy_jump_j": lock_jump,
        "output_torque": figures,
        "energy_balance": balance,
    }
    return SlipShiftSimulation(
        t,
        {name: y[:, i] for i, name in enumerate(outputs)},
        {name: x[:, i] for i, name in enumerate(states)},
        segments,
        events,
        slip,
        warnings,
    )


def _torque_figures(
    t: Array, torque: Array, offsets: Array, phases: list[Phase], lock_time: float | None
) -> dict[str, float | None]:
    """The output torque's figures: before the shift, its range after, at the lock, its largest rate (the jerk)."""

    def number(v: float) -> float | None:
        return float(v) if np.isfinite(v) else None

    shifted = torque[int(offsets[1]) :]
    rates = []
    for k in range(1, len(phases)):
        part_t, part = t[offsets[k] : offsets[k + 1]], torque[offsets[k] : offsets[k + 1]]
        h = np.diff(part_t)
        keep = h > 0
        if keep.any():
            rates.append(np.max(np.abs(np.diff(part)[keep] / h[keep])))
    locked = lock_time is not None and len(phases) >= 2 and phases[-1].name == "to"
    return {
        "before_nm": number(torque[offsets[1] - 1]),
        "at_start_after_nm": number(torque[offsets[1]]) if len(phases) > 1 else None,
        "min_nm": number(np.min(shifted)) if len(shifted) else None,
        "max_nm": number(np.max(shifted)) if len(shifted) else None,
        "at_lock_before_nm": number(torque[offsets[-2] - 1]) if locked else None,
        "at_lock_after_nm": number(torque[offsets[-2]]) if locked else None,
        "max_rate_nm_s": number(max(rates)) if rates else None,
    }


def _balance(plan: SlipPlan, phases: list[Phase], jumps: list[float]) -> dict[str, Any]:
    """Balance the energy: initial + work of the inputs = final + damping + clutch + jumps + residual (J)."""
    initial = phases[0].energy.stored(phases[0].x[0])
    final = phases[-1].energy.stored(phases[-1].x[-1])
    elements = {plan.oncoming, plan.offgoing}
    names = dict.fromkeys(name for p in phases for name in p.linear.inputs if name not in elements)
    work = {name: sum(p.total(name) for p in phases) for name in names}
    damping = sum(p.total("damping") for p in phases)
    clutch = -sum(p.total(name) for p in phases for name in elements if name is not None)
    engagement = float(sum(jumps))
    residual = initial + sum(work.values()) - final - damping - clutch - engagement
    terms = [abs(initial), abs(final), *map(abs, work.values()), abs(damping), abs(clutch), abs(engagement)]
    largest = max(terms)
    return {
        "initial_j": initial,
        "final_j": final,
        "input_work_j": work,
        "damping_j": damping,
        "clutch_j": clutch,
        "engagement_j": engagement,
        "residual_j": residual,
        "relative_residual": abs(residual) / largest if largest > 0 else 0.0,
    }


def _warnings(plan: SlipPlan, phases: list[Phase], lock_time: float | None, t_end: float) -> list[Diagnostic]:
    out: list[Diagnostic] = []
    if lock_time is None:
        out.append(
            warning(
                Code.CLUTCH_NOT_LOCKED,
                f"The on-coming element '{plan.oncoming}' did not lock before the end ({t_end:g} s): its slip speed "
                "did not reach zero (more clutch torque, less engine torque, or a later end). The answer runs to the "
                f"end with '{plan.oncoming}' slipping.",
                [plan.oncoming],
            )
        )
        return out
    last = phases[-1]
    if last.name != "to":
        return out
    reaction = _element_torque(last, plan.oncoming)
    capacity = plan.clutch_torque.sample(last.t - plan.start)
    over = np.flatnonzero(np.abs(reaction) > capacity * (1 + 1e-9) + 1e-9)
    if len(over):
        k = int(over[0])
        out.append(
            warning(
                Code.CLUTCH_SLIPS_AFTER_LOCK,
                f"After its lock the on-coming element '{plan.oncoming}' must carry {abs(reaction[k]):.4g} N·m at "
                f"{last.t[k]:.4g} s, more than its clutch torque there ({capacity[k]:.4g} N·m): it would slip again. "
                "The simulation keeps it locked; raise its clutch torque after the lock.",
                [plan.oncoming],
            )
        )
    return out
