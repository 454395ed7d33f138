"""Response bodies, as pydantic models: they document the API in the OpenAPI spec.

Request bodies are topology documents; their schema is the shared JSON Schema itself
(``shared-schema/topology.schema.json``), put into the spec by ``gearspace.api.openapi``.
"""

# A model's docstring becomes its schema's description in the spec (shared-schema/openapi.json): the models
# document themselves with their fields' descriptions instead, and need no docstring.
# ruff: noqa: D101

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from gearspace.core import Code

from .errors import ErrorCode


class DiagnosticOut(BaseModel):
    code: Code = Field(description="stable machine-readable code of the diagnostic, e.g. unknown_shaft")
    severity: Literal["error", "warning"]
    message: str = Field(description="what is wrong, in plain words")
    components: list[str] = Field(description="ids of the components involved")
    path: str = Field(description="JSON pointer into the document, e.g. /components/3/ports/primary")


class ValidateResponse(BaseModel):
    valid: bool
    errors: list[DiagnosticOut]
    warnings: list[DiagnosticOut]


class StateOut(BaseModel):
    id: str
    kind: Literal["speed", "torsion"]
    label: str | None


class InputOut(BaseModel):
    id: str
    kind: Literal["torque", "clutch"]
    label: str | None


class OutputOut(BaseModel):
    id: str
    kind: Literal["speed", "torsion"]
    target: str = Field(description="the shaft the sensor measures")
    label: str | None


class SparseNumericOut(BaseModel):
    """A sparse matrix of numbers: its nonzero entries only, row by row (each row's by column)."""

    shape: tuple[int, int] = Field(description="[rows, cols]")
    entries: list[tuple[int, int, float | None]] = Field(
        description="[i, j, value]: 0-based row and column, the value (null where it overflows float64); the entries "
        "not listed are 0"
    )


class SparseSymbolicOut(BaseModel):
    """A sparse matrix of sympy text: its nonzero entries only, row by row (each row's by column)."""

    shape: tuple[int, int] = Field(description="[rows, cols]")
    entries: list[tuple[int, int, str]] = Field(
        description='[i, j, text]: 0-based row and column, the entry as sympy text; the entries not listed are "0"'
    )


class MatrixOut(BaseModel):
    rows: list[str]
    cols: list[str]
    format: Literal["dense", "sparse"] = Field(
        description="how `symbolic` and `numeric` are written: dense, a list of rows; sparse, {shape, entries} with "
        "the nonzero entries (?format=, default auto: sparse above 10,000 entries)"
    )
    symbolic: list[list[str]] | SparseSymbolicOut | None = Field(
        description="entries as sympy text (str()), dense or sparse as `format` says; null if not requested"
    )
    latex: str | None = Field(description="the whole matrix in LaTeX, in either format; null if not requested")
    numeric: list[list[float | None]] | SparseNumericOut | None = Field(
        description="entries at the parameter values, dense or sparse as `format` says; null if not requested or "
        "values are missing"
    )


class DefinitionOut(BaseModel):
    name: str = Field(description="the name used in the symbolic entries, e.g. Delta_1")
    symbolic: str = Field(description="its polynomial as sympy text (the numerator of det M_q of the cluster)")
    latex: str
    coordinates: list[str] = Field(description="the coordinates of the rigid cluster whose rows of A and B use it")
    determinant: str = Field(description="det M_q of the cluster in terms of the name, e.g. Delta_1/z_is**2")
    determinant_latex: str
    description: str = Field(description="the same in words")


class ModelResponse(BaseModel):
    states: list[StateOut] = Field(description="x, in priority order")
    coordinates: list[str] = Field(description="ids of the states chosen as generalized coordinates q")
    inputs: list[InputOut] = Field(description="u: torque inputs, then slipping clutches")
    outputs: list[OutputOut] = Field(description="y: the sensors")
    constraints: list[str] = Field(description="row labels of J_f")
    dof: int = Field(description="n_q")
    warnings: list[DiagnosticOut]
    symbolic_form: Literal["compact", "expanded"] = Field(description="how the symbolic entries are written")
    definitions: list[DefinitionOut] = Field(
        description="names the compact A and B refer to (Delta_k: a rigid cluster's mass-matrix determinant); empty "
        "for the expanded form"
    )
    matrices: dict[str, MatrixOut] = Field(description="M_bar A_bar B_bar C_bar J_f J_x M_q A_q B_q A B C D")


class QuantityOut(BaseModel):
    """An exact quantity of the transmission analysis."""

    exact: str | None = Field(
        description='the exact rational, e.g. "-1744/529"; null when teeth are symbols without values'
    )
    value: float | None = Field(description="its float; null with exact")
    symbolic: str | None = Field(
        description="the rational function of the teeth symbols as sympy text; null when no teeth are symbols"
    )
    latex: str | None = Field(description="the same in LaTeX")


class SpeedsOut(BaseModel):
    """The speeds of named shafts as linear functions of the mode's free coordinates (exact, with labels)."""

    rows: list[str] = Field(description="the shafts: input, output, then the shift table's shafts")
    coordinates: list[str] = Field(description="the free speeds (shaft ids) the rows are written in")
    exact: list[list[str | None]] = Field(description="speed of rows[i] = sum_j exact[i][j] * speed of coordinates[j]")
    value: list[list[float | None]]
    symbolic: list[list[str]] | None = Field(
        description="the same in the teeth symbols; null when no teeth are symbols"
    )


class ModeOut(BaseModel):
    name: str = Field(description="the shift table's name; for an enumerated combination the engaged ids joined by +")
    engaged: list[str] = Field(description="the clutches engaged in the mode; every other one is open")
    source: Literal["table", "given", "enumerated", "drawing"] = Field(
        description="the shift table, the enumeration, or (no modes listed) the drawing's own engagement, 'as drawn'"
    )
    dof: int = Field(description="free speeds of the rigid clusters of input and output (0: nothing turns)")
    status: Literal["gear", "locked", "neutral", "multi_dof"] = Field(
        description="gear: the output turns at a fixed ratio of the input; locked: the input or the output cannot "
        "turn; neutral: the output is free of the input; multi_dof: the output speed depends on the input and "
        "further shafts whose torque inputs balance the torques (a power-split mode)"
    )
    ratio: QuantityOut | None = Field(description="input speed / output speed of a gear (negative: reverse)")
    speeds: SpeedsOut | None = Field(description="null when nothing turns")
    slip_speeds: dict[str, QuantityOut | None] = Field(
        description="per open clutch: speed of its shaft a minus that of b, per unit input speed (null when the input "
        "speed does not fix it)"
    )
    element_torques: dict[str, QuantityOut | None] = Field(
        description="per engaged clutch: the torque it exerts on its shaft a (the opposite on b) per unit input "
        "torque, lossless steady state (null when not unique)"
    )
    output_torque: QuantityOut | None = Field(description="the output torque balancing a unit input torque (-ratio)")
    reaction_torques: dict[str, QuantityOut | None] = Field(
        description="multi_dof: the torque each further torque input supplies per unit input torque (null: not unique)"
    )
    warnings: list[DiagnosticOut]
    model: ModelResponse | None = Field(None, description="with ?models=true: the mode's state-space model")
    model_errors: list[DiagnosticOut] | None = Field(None, description="with ?models=true: why the mode has no model")


class StepOut(BaseModel):
    from_: str = Field(alias="from", description="the gear shifted from")
    to: str = Field(description="the next forward gear (the next smaller ratio)")
    step: QuantityOut = Field(description="ratio of from / ratio of to")
    released: list[str]
    applied: list[str]
    single_element: bool = Field(description="one element released and one applied")


class ModesResponse(BaseModel):
    input: str
    output: str
    shift_elements: list[str] = Field(description="every clutch (brakes are clutches to a grounded shaft)")
    shafts: list[str] = Field(description="the rows of every mode's speeds")
    modes: list[ModeOut]
    steps: list[StepOut] = Field(description="between consecutive forward gears of the table, ordered by ratio")
    spread: QuantityOut | None = Field(description="largest forward ratio / smallest")
    warnings: list[DiagnosticOut]


class GearOut(ModeOut):
    """A gear of the shift table (a row: the clutches engaged), analyzed."""

    name: str = Field(description="the shift table's name; for an enumerated combination the engaged ids joined by +")
    engaged: list[str] = Field(description="the clutches engaged in the gear; every other one is open")
    source: Literal["table", "given", "enumerated", "drawing"] = Field(
        description="the shift table, the enumeration, or (no gears listed) the drawing's own engagement, 'as drawn'"
    )
    model: ModelResponse | None = Field(None, description="with ?models=true: the gear's state-space model")
    model_errors: list[DiagnosticOut] | None = Field(None, description="with ?models=true: why the gear has no model")


class ShiftTableResponse(BaseModel):
    """The transmission's shift-table analysis (POST /api/v1/shift-table): ModesResponse with ``gears`` for
    ``modes``."""  # noqa: D205, D209 (this text is the schema's description in the spec)

    input: str
    output: str
    shift_elements: list[str] = Field(description="every clutch (brakes are clutches to a grounded shaft)")
    shafts: list[str] = Field(description="the rows of every gear's speeds")
    gears: list[GearOut]
    steps: list[StepOut] = Field(description="between consecutive forward gears of the table, ordered by ratio")
    spread: QuantityOut | None = Field(description="largest forward ratio / smallest")
    warnings: list[DiagnosticOut]


# -- POST /api/v1/analysis (docs/dynamics.md) ------------------------------------------------------------------


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class ConstantSignal(_Strict):
    kind: Literal["constant"]
    value: float = Field(1.0, allow_inf_nan=False)


class StepSignal(_Strict):
    kind: Literal["step"]
    value: float = Field(1.0, allow_inf_nan=False)
    time: float = Field(0.0, allow_inf_nan=False, description="s: the value from this time on, 0 before")


class RampSignal(_Strict):
    kind: Literal["ramp"]
    slope: float = Field(1.0, allow_inf_nan=False, description="per s, from `time` on")
    time: float = Field(0.0, allow_inf_nan=False)


class SineSignal(_Strict):
    kind: Literal["sine"]
    amplitude: float = Field(1.0, allow_inf_nan=False)
    frequency_hz: float = Field(1.0, allow_inf_nan=False)
    phase_deg: float = Field(0.0, allow_inf_nan=False)
    offset: float = Field(0.0, allow_inf_nan=False)


class TableSignal(_Strict):
    kind: Literal["table"]
    points: list[tuple[float, float]] = Field(
        min_length=1, max_length=20000, description="[t, value] in increasing t: linear between, held outside"
    )


Signal = Annotated[ConstantSignal | StepSignal | RampSignal | SineSignal | TableSignal, Field(discriminator="kind")]


class PairIn(_Strict):
    input: str = Field(max_length=64)
    output: str = Field(max_length=64)


class FrequencyResponseIn(_Strict):
    pairs: list[PairIn] | None = Field(None, max_length=400, description="default: every input with every output")
    points: int = Field(500, ge=2, le=5000, description="frequencies on the grid")
    f_min_hz: float | None = Field(
        None, gt=0, allow_inf_nan=False, description="default: a decade below the lowest mode"
    )
    f_max_hz: float | None = Field(None, gt=0, allow_inf_nan=False, description="default: a decade above the highest")


class TimeResponseIn(_Strict):
    kind: Literal["step", "impulse", "simulation"] = "step"
    input: str | None = Field(None, max_length=64, description="step, impulse: the input (default: the first)")
    inputs: dict[str, Signal] | None = Field(None, description="simulation: a signal per input id (missing ones 0)")
    t_end: float | None = Field(
        None,
        gt=0,
        le=1e6,
        allow_inf_nan=False,
        description="s; default: 6 time constants / 10 periods of the slowest mode",
    )
    points: int | None = Field(
        None,
        ge=2,
        le=20000,
        description="samples, t = 0 and t_end included; default: 10 per period of the fastest mode over t_end, "
        "1,000 to 10,000 (1,000 without t_end)",
    )
    initial_state: dict[str, float] | None = Field(None, description="state id -> value (default: rest)")
    states: bool = Field(False, description="also every state x = J_x q")


class SwitchIn(_Strict):
    time: float = Field(ge=0, allow_inf_nan=False, description="s; the first entry at 0")
    mode: str | None = Field(None, max_length=40, description="a mode of the document's shift table")
    engaged: list[str] | None = Field(None, max_length=64, description="or the clutches engaged")


# A slip-phase shift's clutch torque: a magnitude (N m) over the time since the shift starts (docs/dynamics.md). The
# bounds (torques >= 0, times > 0, a table increasing in time) are checked by the library, whose messages name the
# element.
class ConstantTorque(_Strict):
    kind: Literal["constant"]
    value: float = Field(allow_inf_nan=False, description="N·m, at least 0")


class RampTorque(_Strict):
    kind: Literal["ramp"]
    initial: float = Field(0.0, allow_inf_nan=False, description="N·m at the shift's start, at least 0")
    final: float = Field(allow_inf_nan=False, description="N·m after `duration`, held; at least 0")
    duration: float = Field(allow_inf_nan=False, description="s, more than 0")


class TableTorque(_Strict):
    kind: Literal["table"]
    points: list[tuple[float, float]] = Field(
        min_length=1,
        max_length=20000,
        description="[s since the start, N·m]: increasing in time, torques at least 0; linear between, held outside",
    )


class FillTorque(_Strict):
    kind: Literal["fill"]
    max: float = Field(allow_inf_nan=False, description="N·m, at least 0")
    delay: float = Field(0.0, allow_inf_nan=False, description="s after the start before the torque rises")
    time_constant: float = Field(allow_inf_nan=False, description="s, more than 0: max (1 - exp(-(t - delay)/tau))")


ClutchTorque = Annotated[ConstantTorque | RampTorque | TableTorque | FillTorque, Field(discriminator="kind")]


class SlipIn(_Strict):
    model_config = ConfigDict(extra="forbid", populate_by_name=True)
    from_: str | list[str] = Field(
        alias="from", description="the gear shifted from: a name of the shift table, or the clutches engaged"
    )
    to: str | list[str] | None = Field(
        None, description="the gear shifted to (name or clutches); optional when `oncoming` is given"
    )
    oncoming: str | None = Field(
        None, max_length=64, description="the element that slips and locks (default: the one `to` adds)"
    )
    offgoing: str | None = Field(
        None, max_length=64, description="the element released at `start` (default: the one `to` drops)"
    )
    start: float = Field(allow_inf_nan=False, description="s, more than 0: the shift starts")
    clutch_torque: ClutchTorque = Field(description="the on-coming element's torque magnitude, against its slip")
    output: str | None = Field(
        None,
        max_length=64,
        description="the output torque: a flexible shaft or torsion sensor (k phi + d phi'), or a rigid shaft (the "
        "torque the gears and clutches apply to it); default the shift table's output",
    )
    engine: str | None = Field(
        None, max_length=64, description="the engine speed's rigid shaft or speed sensor; default the table's input"
    )
    uniform_start: bool = Field(
        True,
        description="start turning as one body at the initial_state's speeds, accelerating uniformly under the inputs "
        "(no vibration before the shift); false: the initial_state as given, the rest at rest",
    )


class ShiftIn(_Strict):
    sequence: list[SwitchIn] | None = Field(
        None, min_length=1, max_length=64, description="instant engagements (or `slip`, not both)"
    )
    slip: SlipIn | None = Field(
        None, description="a shift with its slip phase: release, slip with a clutch torque, lock (or `sequence`)"
    )
    inputs: dict[str, Signal] | None = Field(
        None, description="a signal per input id (torque inputs, slipping clutches)"
    )
    t_end: float | None = Field(None, gt=0, le=1e6, allow_inf_nan=False)
    points: int | None = Field(
        None,
        ge=2,
        le=20000,
        description="samples; default: 10 per period of the fastest mode over t_end, 1,500 to 10,000 (1,500 "
        "without t_end)",
    )
    initial_state: dict[str, float] | None = None


class GearsIn(_Strict):
    gears: list[str] | None = Field(
        None, max_length=64, description="names of the shift table's gears (default: every gear, in its order)"
    )
    damper: str | None = Field(
        None,
        max_length=64,
        description="the flexible shaft whose mode is the damper mode (default: the first one with an end on the "
        "shift table's input shaft)",
    )


class AnalysisRequest(_Strict):
    topology: dict[str, Any] = Field(description="a topology document (GET /api/v1/schema)")
    modes: bool = Field(True, description="the modes of A")
    frequency_response: FrequencyResponseIn | None = None
    time_response: TimeResponseIn | None = None
    shift: ShiftIn | None = None
    gears: GearsIn | None = Field(None, description="the modes in each gear of the document's shift table")


class Complex(BaseModel):
    re: float
    im: float


class AnalysisModeOut(BaseModel):
    kind: Literal["oscillating", "real", "rigid"]
    eigenvalue: Complex
    frequency_hz: float = Field(description="|lambda| / 2 pi: the undamped natural frequency")
    damped_frequency_hz: float = Field(description="|Im lambda| / 2 pi")
    damping_ratio: float | None = Field(description="-Re lambda / |lambda|; null for a rigid mode")
    time_constant_s: float | None = Field(description="-1 / Re lambda when Re lambda < 0")
    shape: dict[str, Complex] = Field(
        description="x = J_x v per state, the largest entry 1; empty past the 100 lowest modes"
    )
    dominant: list[str] = Field(description="the states that move most (speeds, then torsions)")


class PairOut(BaseModel):
    input: str
    output: str
    magnitude_db: list[float | None]
    phase_deg: list[float | None] = Field(description="unwrapped")
    dc_gain: float | None = Field(description="H(0); null where the pair has a pole at 0 (a free rotation)")


class FrequencyResponseOut(BaseModel):
    frequencies_hz: list[float]
    resonances_hz: list[float]
    pairs: list[PairOut]


class TimeResponseOut(BaseModel):
    kind: Literal["step", "impulse", "simulation"]
    input: str | None
    t: list[float]
    inputs: dict[str, list[float | None]]
    outputs: dict[str, list[float | None]]
    states: dict[str, list[float | None]] | None
    final_value: dict[str, float | None] = Field(description="step: the DC gain of each output (null: none)")


class SegmentOut(BaseModel):
    start: float
    end: float
    mode: str | None
    engaged: list[str]
    dof: int


class EventOut(BaseModel):
    time: float
    from_: str | None = Field(alias="from")
    to: str | None
    applied: list[str]
    released: list[str]
    energy_lost_j: float = Field(description="kinetic energy before minus after the switch (J)")
    kinetic_energy_before_j: float
    kinetic_energy_after_j: float


class OutputTorqueOut(BaseModel):
    before_nm: float | None = Field(description="just before the shift starts")
    at_start_after_nm: float | None = Field(description="just after the release")
    min_nm: float | None = Field(description="the least from the start on (the torque hole)")
    max_nm: float | None = Field(description="the most from the start on")
    at_lock_before_nm: float | None
    at_lock_after_nm: float | None
    max_rate_nm_s: float | None = Field(description="the largest |dT/dt| between samples from the start on (jerk)")


class EnergyBalanceOut(BaseModel):
    initial_j: float = Field(description="stored at 0: 1/2 sum J w^2 + 1/2 sum k phi^2")
    final_j: float = Field(description="stored at the end")
    input_work_j: dict[str, float] = Field(description="work of each input (torque inputs, other open clutches)")
    damping_j: float = Field(description="taken by the dampers")
    clutch_j: float = Field(description="dissipated by the slipping elements")
    engagement_j: float = Field(description="kinetic energy lost at the switches (~0)")
    residual_j: float = Field(description="initial + work - final - damping - clutch - engagement")
    relative_residual: float = Field(description="|residual| / the largest term")


class SlipOut(BaseModel):
    from_: str | None = Field(alias="from", description="the gear's name (null: given as clutches)")
    to: str | None
    from_engaged: list[str]
    to_engaged: list[str]
    oncoming: str
    offgoing: str | None
    start: float = Field(description="s")
    locked: bool
    lock_time: float | None = Field(description="s: the slip speed's zero on the exact solution; null: not locked")
    time_to_lock: float | None = Field(description="s: lock_time - start")
    slip_direction: int = Field(description="sign of the slip at the start (+1, -1; 0: in step, locked at once)")
    output: str
    engine: str
    clutch_torque_nm: list[float | None] = Field(description="the prescribed magnitude T_c (0 before the start)")
    element_torque_nm: list[float | None] = Field(
        description="the on-coming element's torque on its shaft a (slipping: -T_c sign; locked: its reaction)"
    )
    offgoing_torque_nm: list[float | None] = Field(description="the same for the off-going element")
    slip_speed_rad_s: list[float | None] = Field(description="w_a - w_b of the on-coming element")
    output_torque_nm: list[float | None]
    engine_speed_rad_s: list[float | None]
    clutch_power_w: list[float | None] = Field(description="T_c |slip| while slipping")
    clutch_energy_j: list[float | None] = Field(description="its integral from 0")
    input_torques_nm: dict[str, list[float | None]] = Field(description="the torque inputs' signals")
    dissipated_energy_j: float
    lock_energy_jump_j: float | None = Field(description="kinetic energy lost at the lock (~0)")
    output_torque: OutputTorqueOut
    energy_balance: EnergyBalanceOut


class ShiftOut(BaseModel):
    t: list[float] = Field(description="s; each switch time twice: before and after")
    outputs: dict[str, list[float | None]]
    states: dict[str, list[float | None]] = Field(description="every shaft speed and torsion")
    segments: list[SegmentOut]
    events: list[EventOut]
    slip: SlipOut | None = Field(None, description="a slip-phase shift's own results (null for a sequence)")


class StrainEnergyOut(BaseModel):
    shaft: str = Field(description="a flexible shaft")
    share: float = Field(description="its share of the mode's strain energy k |dphi|^2 (the shares sum to 1)")


class GearModeOut(BaseModel):
    eigenvalue: Complex
    frequency_hz: float = Field(description="|lambda| / 2 pi: the undamped natural frequency")
    damped_frequency_hz: float = Field(description="|Im lambda| / 2 pi")
    damping_ratio: float | None = Field(description="-Re lambda / |lambda|")
    dominant: list[str] = Field(description="the states that move most (speeds, then torsions)")
    spring: str | None = Field(description="the flexible shaft storing the largest share of the strain energy")
    strain_energy: list[StrainEnergyOut] = Field(description="the largest shares (at most 4, each at least 1 %)")


class GearModesOut(BaseModel):
    gear: str = Field(description="the gear's name in the shift table")
    engaged: list[str]
    status: Literal["gear", "locked", "neutral", "multi_dof"]
    ratio: float | None = Field(description="input / output speed of the shift table; null unless status is gear")
    ratio_exact: str | None = Field(description="the same as an exact rational")
    modes: list[GearModeOut] = Field(description="the oscillating modes of the gear's model, lowest first")
    real_modes: int = Field(description="modes that do not oscillate: real (first-order, overdamped)")
    rigid_modes: int = Field(description="rigid-body modes (lambda = 0)")
    shuffle: int | None = Field(description="index in modes of the shuffle: the lowest oscillating mode")
    damper: str | None = Field(description="the flexible shaft taken as the damper")
    damper_mode: int | None = Field(
        description="index in modes of the damper mode: of the other oscillating modes, the one storing the largest "
        "share of its strain energy in the damper"
    )


class AnalysisResponse(BaseModel):
    states: list[StateOut]
    coordinates: list[str]
    inputs: list[InputOut]
    outputs: list[OutputOut]
    modes: list[AnalysisModeOut] | None
    frequency_response: FrequencyResponseOut | None
    time_response: TimeResponseOut | None
    shift: ShiftOut | None
    gears: list[GearModesOut] | None = Field(description="the modes per gear of the shift table")
    warnings: list[DiagnosticOut]


class ErrorResponse(BaseModel):
    code: ErrorCode = Field(
        description="stable machine-readable code, e.g. invalid_json, computation_timeout (README: every code, its "
        "status and what to do)"
    )
    message: str = Field(description="what went wrong and what to do, in plain words")
    request_id: str = Field(description="the id of the request (its X-Request-ID), as the access log shows it")
    errors: list[DiagnosticOut] | None = None
    warnings: list[DiagnosticOut] | None = None


class PresetSummary(BaseModel):
    id: str
    name: str
    description: str


class Health(BaseModel):
    status: Literal["ok"]
    workers: int = Field(description="computation worker processes alive")
    idle_workers: int = Field(description="of which free to take a job now")
    computations: int = Field(description="computations in flight (identical requests share one)")
    waiting: int = Field(description="requests waiting for them")
