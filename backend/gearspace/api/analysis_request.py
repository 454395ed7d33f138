"""The request adapter of ``POST /api/v1/analysis``: option dicts in, the JSON-ready answer out (docs/dynamics.md).

The library (:mod:`gearspace.analysis`) takes a model and gives values; this module reads the request's parts,
calls it and shapes the answer. It was ``gearspace.analysis.analyze(document, **options)`` before issue 17;
``analyze_request(document, options)`` gives the same answer and raises the same errors.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from gearspace.analysis import (
    AnalysisError,
    FrequencyResponse,
    LinearModel,
    ShiftSimulation,
    Signal,
    SlipShiftSimulation,
    TimeResponse,
    frequency_response,
    gear_modes,
    linear_model,
    mode_warnings,
    points_to_draw,
    simulate_shift,
    simulate_slip_shift,
    time_grid_warnings,
    time_response,
)
from gearspace.core import Diagnostic, build_model, load
from gearspace.core.model import Source

PARTS = ("modes", "frequency_response", "time_response", "shift", "gears")
# The request's defaults where they differ from the library's (docs/dynamics.md).
FREQUENCY_POINTS = 500
TIME_POINTS = 1000
SHIFT_POINTS = 1500


def analyze_request(document: Source, options: Mapping[str, Any]) -> dict[str, Any]:
    """Everything a request asks for, as the JSON-ready answer of ``POST /api/v1/analysis`` (docs/dynamics.md).

    Parameters
    ----------
    document : dict, str, os.PathLike or Topology
        The drivetrain; its model must have a value for every symbol.
    options : mapping
        The request without its topology, each part optional:

        - ``modes`` (bool, default True): the modes in the answer (always computed: the grids come from them).
        - ``frequency_response``: ``{"pairs": [{"input", "output"}], "points", "f_min_hz", "f_max_hz"}``.
        - ``time_response``: ``{"kind": "step" | "impulse" | "simulation", "input", "inputs": {id: signal},
          "t_end", "points", "initial_state": {state id: value}, "states": bool}``.
        - ``shift``: ``{"sequence": [{"time", "mode" | "engaged"}], "inputs", "t_end", "points", "initial_state"}``,
          or ``{"slip": {"from", "to", "start", "clutch_torque", ...}, ...}`` instead of the sequence (a shift with
          its slip phase, :func:`gearspace.analysis.simulate_slip_shift`).
        - ``gears``: ``{"gears": [names], "damper": flexible shaft id}`` (both optional): the modes per gear of the
          shift table (:func:`gearspace.analysis.gear_modes`).

        A part that is absent or None is not computed.

    Returns
    -------
    dict
        ``states``, ``coordinates``, ``inputs``, ``outputs``, ``modes``, ``frequency_response``,
        ``time_response``, ``shift``, ``gears`` (None where not asked for) and ``warnings``.

    Raises
    ------
    TopologyError
        The document has no model.
    AnalysisError
        The request cannot be answered (an unknown part, input or mode, a limit passed, no numbers).

    Examples
    --------
    >>> import gearspace
    >>> from gearspace.api.analysis_request import analyze_request
    >>> answer = analyze_request(gearspace.example("paper_fig3"), {"frequency_response": {"points": 200}})
    >>> [(m["kind"], round(m["frequency_hz"], 2), m["dominant"]) for m in answer["modes"]][-1]
    ('oscillating', 8.04, ['w1', 'fs'])
    >>> len(answer["frequency_response"]["pairs"]), answer["time_response"]
    (9, None)
    """
    unknown = [str(k) for k in options if k not in PARTS]
    if unknown:
        raise AnalysisError(
            f"An analysis request has no part {', '.join(map(repr, unknown))} (parts: {', '.join(PARTS)})."
        )
    model = build_model(load(document), symbolic=False)
    linear = linear_model(model)
    frequency_part = _part(options, "frequency_response")
    time_part = _part(options, "time_response")
    shift_part = _part(options, "shift")
    warnings: list[Diagnostic] = mode_warnings(linear)
    out: dict[str, Any] = {
        "states": [{"id": s.id, "kind": s.kind, "label": s.label} for s in model.states],
        "coordinates": list(model.coordinates),
        "inputs": [{"id": u.id, "kind": u.kind, "label": u.label} for u in model.inputs],
        "outputs": [{"id": y.id, "kind": y.kind, "target": y.target, "label": y.label} for y in model.outputs],
        "modes": [m.to_dict() for m in linear.modes()] if options.get("modes", True) else None,
        "frequency_response": None,
        "time_response": None,
        "shift": None,
        "gears": None,
    }
    if frequency_part is not None:
        out["frequency_response"] = _frequency_response(linear, frequency_part).to_dict()
    if time_part is not None:
        response = _time_response(linear, time_part)
        warnings += time_grid_warnings(linear, response.t, "the time response")
        out["time_response"] = response.to_dict()
    if shift_part is not None:
        simulation = _shift(linear, shift_part)
        if isinstance(simulation, SlipShiftSimulation):
            warnings += simulation.warnings
        warnings += time_grid_warnings(linear, simulation.t, "the shift")
        out["shift"] = simulation.to_dict()
    gears_part = _part(options, "gears")
    if gears_part is not None:
        names = gears_part.get("gears")
        out["gears"] = gear_modes(
            model.topology, None if names is None else [str(n) for n in names], damper=gears_part.get("damper")
        ).to_dict()
    out["warnings"] = [d.to_dict() for d in [*model.warnings, *warnings]]
    return out


def _shift(linear: LinearModel, part: Mapping[str, Any]) -> ShiftSimulation:
    """The shift part: a sequence of instant engagements, or a shift with its slip phase (one of the two)."""
    sequence, slip = part.get("sequence"), part.get("slip")
    if (sequence is None) == (slip is None):
        raise AnalysisError(
            "A shift is either a 'sequence' of gears engaged at once or a 'slip' (a shift with its slip phase): "
            + ("not both." if slip is not None else "give one.")
        )
    t_end = part.get("t_end")
    common: dict[str, Any] = {
        "inputs": _signals(part.get("inputs")),
        "points": _points(linear, part, SHIFT_POINTS),
        "initial_state": part.get("initial_state"),
    }
    horizon = float(t_end) if t_end is not None else None
    if slip is not None:
        if not isinstance(slip, Mapping):
            raise AnalysisError("The slip of a shift is an object: from, to, start, clutch_torque, ...")
        return simulate_slip_shift(linear, slip, horizon, **common)
    if not isinstance(sequence, list):
        raise AnalysisError("The sequence of a shift is a list of {time, mode | engaged}.")
    return simulate_shift(linear, sequence, horizon, **common)


def _points(linear: LinearModel, part: Mapping[str, Any], least: int) -> int:
    """The samples a time part asks for; if none, enough to draw the fastest mode over its t_end (points_to_draw)."""
    if part.get("points"):
        return int(part["points"])
    t_end = part.get("t_end")
    if isinstance(t_end, (int, float)) and not isinstance(t_end, bool):
        return points_to_draw(linear, float(t_end), least=least)
    return least


def _part(options: Mapping[str, Any], name: str) -> Mapping[str, Any] | None:
    part = options.get(name)
    if part is not None and not isinstance(part, Mapping):
        raise AnalysisError(f"The {name} of an analysis request is an object, not {type(part).__name__}.")
    return part


def _frequency_response(linear: LinearModel, part: Mapping[str, Any]) -> FrequencyResponse:
    pairs = part.get("pairs")
    chosen = None
    if pairs is not None:
        if not isinstance(pairs, list):
            raise AnalysisError("frequency_response.pairs is a list of {input, output}.")
        chosen = [(str(p.get("input")), str(p.get("output"))) for p in pairs]
    return frequency_response(
        linear,
        chosen,
        points=int(part.get("points") or FREQUENCY_POINTS),
        f_min=part.get("f_min_hz"),
        f_max=part.get("f_max_hz"),
    )


def _time_response(linear: LinearModel, part: Mapping[str, Any]) -> TimeResponse:
    return time_response(
        linear,
        part.get("kind", "step"),
        input=part.get("input"),
        inputs=_signals(part.get("inputs")),
        t_end=part.get("t_end"),
        points=_points(linear, part, TIME_POINTS),
        initial_state=part.get("initial_state"),
        states=bool(part.get("states", False)),
    )


def _signals(raw: Any) -> dict[str, Signal]:
    if raw is None:
        return {}
    if not isinstance(raw, Mapping):
        raise AnalysisError("The inputs are an object: input id -> signal.")
    return {str(k): Signal.from_dict(v if isinstance(v, Mapping) else {}, str(k)) for k, v in raw.items()}
