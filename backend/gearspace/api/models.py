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
    points: int = Field(1000, ge=2, le=20000)
    initial_state: dict[str, float] | None = Field(None, description="state id -> value (default: rest)")
    states: bool = Field(False, description="also every state x = J_x q")


class SwitchIn(_Strict):
    time: float = Field(ge=0, allow_inf_nan=False, description="s; the first entry at 0")
    mode: str | None = Field(None, max_length=40, description="a mode of the document's shift table")
    engaged: list[str] | None = Field(None, max_length=64, description="or the clutches engaged")


class ShiftIn(_Strict):
    sequence: list[SwitchIn] = Field(min_length=1, max_length=64)
    inputs: dict[str, Signal] | None = Field(
        None, description="a signal per input id (torque inputs, slipping clutches)"
    )
    t_end: float | None = Field(None, gt=0, le=1e6, allow_inf_nan=False)
    points: int = Field(1500, ge=2, le=20000)
    initial_state: dict[str, float] | None = None


class AnalysisRequest(_Strict):
    topology: dict[str, Any] = Field(description="a topology document (GET /api/v1/schema)")
    modes: bool = Field(True, description="the modes of A")
    frequency_response: FrequencyResponseIn | None = None
    time_response: TimeResponseIn | None = None
    shift: ShiftIn | None = None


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


class ShiftOut(BaseModel):
    t: list[float] = Field(description="s; each switch time twice: before and after")
    outputs: dict[str, list[float | None]]
    states: dict[str, list[float | None]] = Field(description="every shaft speed and torsion")
    segments: list[SegmentOut]
    events: list[EventOut]


class AnalysisResponse(BaseModel):
    states: list[StateOut]
    coordinates: list[str]
    inputs: list[InputOut]
    outputs: list[OutputOut]
    modes: list[AnalysisModeOut] | None
    frequency_response: FrequencyResponseOut | None
    time_response: TimeResponseOut | None
    shift: ShiftOut | None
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
