"""The entry of the transmission analysis: :func:`analyze_shift_table`, and its first name :func:`analyze_modes`.

It checks the arguments, lists the gears to analyze (the table's, the given ones, every combination of engaged
clutches, or the drawing as it is) and attaches models on request.
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Iterable, Mapping
from typing import Any

from ..core.build import build_model, load
from ..core.diagnostics import Code, TopologyError, error
from ..core.model import Source
from ..core.topology import Clutch, Topology, with_engagement
from .gears import GearAnalyzer
from .results import GearResult, GearSource, ShiftTableAnalysis
from .steps import steps_and_spread

AS_DRAWN = "as drawn"  # the name of the one gear analyzed when the table lists none: the drawing's engagement
MAX_SHIFT_ELEMENTS_ENUMERATED = 12  # 2^12 = 4096 combinations at most
GearSpec = Mapping[str, Any] | tuple[str, Iterable[str]]  # {"name": ..., "engaged": [...]} or (name, engaged)


def analyze_shift_table(
    document: Source,
    *,
    input: str | None = None,
    output: str | None = None,
    gears: Iterable[GearSpec] | None = None,
    enumerate: bool = False,
    models: bool = False,
    symbolic_models: bool = False,
) -> ShiftTableAnalysis:
    """Analyze the gears of a shift table: exact ratios, speeds, slips and torques, and the steps and spread.

    For each gear: its degrees of freedom, status, exact ratio, speeds, slip speeds and element torques; over
    the table: the steps between consecutive forward gears and the spread.

    Everything comes from the kinematic part of the method, exactly: for each gear the constraint rows J_f
    (grounds, spur gears, planetary sets, the gear's engaged clutches) and their null space J_x, by the
    engine's reduction, over ``QQ`` when every teeth count has a value and over ``QQ(teeth)`` when teeth are
    symbols. Sign conventions (docs/transmission.md): a ratio is w_input / w_output (negative: reverse); a
    slip speed is w_a - w_b of the open clutch per unit input speed; an element torque is the torque the
    engaged clutch exerts on its shaft ``a`` per unit input torque, with the output loaded so that the
    transmission is in a lossless steady state (output torque = -ratio in a gear).

    Parameters
    ----------
    document : dict, str, os.PathLike or Topology
        A topology document, the path of a JSON file, or a topology.
    input, output : str, optional
        The rigid shafts the drive enters and leaves; default: the document's shift table's.
    gears : iterable, optional
        The gears to analyze, each ``{"name": ..., "engaged": [clutch ids]}`` or ``(name, engaged)``;
        default: the rows of the document's shift table (the document field ``shift_table.modes``; none
        listed: the drawing as it is, "as drawn").
    enumerate : bool, default False
        Analyze every combination of engaged clutches instead (at most 2^12); a combination in the
        table keeps the table's name.
    models : bool, default False
        Attach each gear's state-space model (:func:`~gearspace.build_model` with that engagement).
    symbolic_models : bool, default False
        With ``models``: compute the models' symbolic form too (numeric only by default).

    Returns
    -------
    ShiftTableAnalysis

    Raises
    ------
    TopologyError
        An invalid document or shift table, no input or output, more than 12 clutches to enumerate.

    Examples
    --------
    >>> import gearspace
    >>> analysis = gearspace.analyze_shift_table(gearspace.example("simple_planetary"),
    ...     input="sun", output="carrier", gears=[("low", ["brake"]), ("free", [])])
    >>> [(g.name, g.status, g.ratio and g.ratio.exact) for g in analysis.gears]
    [('low', 'gear', 18/5), ('free', 'neutral', None)]
    >>> analysis["low"].element_torques["brake"].exact  # the brake's torque on the ring: z_R / z_S
    13/5
    """
    topology = load(document)
    table = topology.shift_table
    given = None if gears is None else [_gear_json(g) for g in gears]
    table_gears = table.modes if table is not None else ()
    if input is not None or output is not None or given is not None:
        # Check the arguments as the document's shift table is checked (the same diagnostics).
        doc = topology.to_document()
        merged = dict(table.to_json()) if table is not None else {"modes": []}
        if input is not None:
            merged["input"] = input
        if output is not None:
            merged["output"] = output
        if given is not None:
            merged["modes"] = given  # the document's field for the table's rows
        doc["shift_table"] = merged
        table = load(doc).shift_table
        assert table is not None
    missing = [end for end in ("input", "output") if table is None or getattr(table, end) is None]
    if missing:
        raise TopologyError(
            [
                error(
                    Code.MISSING_FIELD,
                    f"The transmission analysis needs the {' and the '.join(missing)} shaft: choose "
                    f"{'them' if len(missing) == 2 else 'it'} in the shift table (or pass "
                    f"{' and '.join(end + '=...' for end in missing)}).",
                    path=f"/shift_table/{missing[0]}",
                )
            ]
        )
    assert table is not None and table.input is not None and table.output is not None
    clutches = [c.id for c in topology.of_type(Clutch)]
    wanted: list[tuple[str, tuple[str, ...], GearSource]]
    if enumerate:
        if len(clutches) > MAX_SHIFT_ELEMENTS_ENUMERATED:
            raise TopologyError(
                [
                    error(
                        Code.TOO_MANY_MODES,
                        f"The drawing has {len(clutches)} clutches: {2 ** len(clutches):,} combinations are more than "
                        f"the {2**MAX_SHIFT_ELEMENTS_ENUMERATED:,} the enumeration analyzes. List the gears in the "
                        "shift table instead.",
                        clutches,
                    )
                ]
            )
        named = {frozenset(g.engaged): g.name for g in table_gears}
        wanted = []
        for size in range(len(clutches) + 1):
            for combination in itertools.combinations(clutches, size):
                key = frozenset(combination)
                name = named.get(key, "+".join(combination) or "none")
                wanted.append((name, combination, "table" if key in named else "enumerated"))
    else:
        source: GearSource = "given" if given is not None else "table"
        wanted = [(g.name, g.engaged, source) for g in table.modes]
        if not wanted and given is None:  # no gears listed: the drawing as it is
            engaged = tuple(c.id for c in topology.of_type(Clutch) if c.engaged)
            wanted = [(AS_DRAWN, engaged, "drawing")]
    analyzer = GearAnalyzer(topology, table.input, table.output, table.shafts)
    results = []
    for name, engaged, origin in wanted:
        result = analyzer.gear(name, engaged, origin)
        if models:
            result = _with_model(topology, result, symbolic_models)
        results.append(result)
    listed = [r for r in results if r.source != "enumerated"] or results
    steps, spread = steps_and_spread(listed, analyzer.divide)
    return ShiftTableAnalysis(
        table.input,
        table.output,
        tuple(clutches),
        analyzer.rows,
        tuple(results),
        steps,
        spread,
        tuple(analyzer.warnings),
    )


def analyze_modes(
    source: Source,
    *,
    input: str | None = None,
    output: str | None = None,
    modes: Iterable[GearSpec] | None = None,
    enumerate: bool = False,
    models: bool = False,
    symbolic_models: bool = False,
) -> ShiftTableAnalysis:
    """Analyze a shift table under the first name of :func:`analyze_shift_table`, kept for the code that calls it.

    The same analysis, the gears to analyze passed as ``modes``.

    The answer is the same :class:`ShiftTableAnalysis` (``ModeAnalysis`` is its first name; ``.modes`` is
    ``.gears``); its ``to_dict()`` has the gears under ``"gears"``.

    Parameters
    ----------
    source : dict, str, os.PathLike or Topology
        ``document`` of :func:`analyze_shift_table`.
    input, output, enumerate, models, symbolic_models
        As for :func:`analyze_shift_table`.
    modes : iterable, optional
        Its ``gears``: the gears to analyze, each ``{"name": ..., "engaged": [...]}`` or ``(name, engaged)``.

    Returns
    -------
    ShiftTableAnalysis

    Examples
    --------
    >>> import gearspace
    >>> analysis = gearspace.analyze_modes(gearspace.example("simple_planetary"), input="sun", output="carrier",
    ...     modes=[("low", ["brake"])])
    >>> analysis.modes == analysis.gears, str(analysis["low"].ratio.exact)
    (True, '18/5')
    """
    return analyze_shift_table(
        source,
        input=input,
        output=output,
        gears=modes,
        enumerate=enumerate,
        models=models,
        symbolic_models=symbolic_models,
    )


def _gear_json(gear: GearSpec) -> dict[str, Any]:
    if isinstance(gear, Mapping):
        return dict(gear)
    name, engaged = gear
    return {"name": name, "engaged": list(engaged)}


def _with_model(topology: Topology, result: GearResult, symbolic: bool) -> GearResult:
    try:
        model = build_model(with_engagement(topology, result.engaged), symbolic=symbolic, numeric=True)
    except TopologyError as exc:
        return dataclasses.replace(result, model_errors=exc.diagnostics)
    return dataclasses.replace(result, model=model)
