// Editor-side types. The topology types themselves are generated from the shared schema
// (topology.generated.ts); the editor works on "drafts" of them, in which a port that is not
// connected yet is simply absent (the service reports it as missing_port).
import type * as Api from '../api/openapi.generated';
import type * as Generated from './topology.generated';

export type ComponentType = Generated.ComponentType;
export type Component = Generated.Component;
export type TopologyDocument = Generated.TopologyDocument;
export type LayoutEntry = Generated.LayoutEntry;
/**
 * The document's optional shift table (docs/transmission.md): input, output, and its gears (rows of
 * engaged clutches). The document keeps them under `modes` (the saved format, schema_version 1).
 */
export type ShiftTable = Generated.ShiftTable;
/** A gear of the shift table (an entry of the document's `shift_table.modes`): its name and the clutches engaged. */
export type ShiftGear = Generated.ModeOfAShiftTable;

/** A parameter: a fixed number, or a symbol with an optional numeric value. */
export type Parameter = number | { symbol: string; value?: number };

type DraftOf<C> = C extends { ports: infer P } ? Omit<C, 'ports'> & { ports?: Partial<P> } : C;

/** A component as the editor holds it: like the schema's, but ports may be missing. */
export type DraftComponent = DraftOf<Component>;

export type DraftOfType<T extends ComponentType> = Extract<DraftComponent, { type: T }>;

/** A topology document that may still be incomplete (unconnected ports). */
export interface DraftDocument {
  schema_version: 1;
  name?: string;
  description?: string;
  components: DraftComponent[];
  state_priority?: string[];
  shift_table?: ShiftTable;
  layout?: Record<string, LayoutEntry | undefined>;
}

// ---- API response shapes: generated from the service's OpenAPI spec ------------------------
// (src/api/openapi.generated.ts from ../shared-schema/openapi.json; `npm run check:types` fails
// when either is stale), so the editor follows every change of the service's answers.

/** Codes of the diagnostics the editor makes itself (a value typed into a field it does not accept). */
export type EditorDiagnosticCode = 'invalid_input';
/** A diagnostic of the service, or one of the editor's own. */
export type Diagnostic = Omit<Api.DiagnosticOut, 'code'> & { code: Api.Code | EditorDiagnosticCode };
export type ValidateResponse = Api.ValidateResponse;
export type StateOut = Api.StateOut;
export type InputOut = Api.InputOut;
export type OutputOut = Api.OutputOut;
/** A matrix's numbers in full, row by row (null: no value). */
export type DenseNumeric = (number | null)[][];
/** A matrix's sympy texts in full, row by row. */
export type DenseSymbolic = string[][];
/** A large matrix's numbers as its nonzeros: `[i, j, value]` (0-based), the rest 0 (issue 9). */
export type SparseNumeric = Api.SparseNumericOut;
/** A large matrix's sympy texts as its nonzero entries: `[i, j, text]`, the rest "0". */
export type SparseSymbolic = Api.SparseSymbolicOut;
/** How a matrix is sent: in full, or as its nonzeros (`?format=auto|sparse|dense`). */
export type MatrixFormat = Api.MatrixOut['format'];
/**
 * A result matrix, dense or sparse as its `format` says (the service sends matrices with more
 * than 10,000 entries sparse by default); `rows`/`cols` are always the full label lists.
 */
export type MatrixOut = Api.MatrixOut;
/**
 * A name used in the compact symbolic form, e.g. Delta_1: the determinant of the mass matrix M_q
 * of one rigid cluster of shafts, whose coordinates are listed.
 */
export type Definition = Api.DefinitionOut;
export type ErrorResponse = Api.ErrorResponse;
/**
 * An error body as the editor reads it: a service newer than the editor may send a code this
 * editor does not know (shown as "refused (code)"), and request_id is only there to be quoted.
 */
export type ErrorBody = Omit<ErrorResponse, 'code' | 'request_id' | 'errors' | 'warnings'> & {
  code: Api.ErrorCode | (string & Record<never, never>);
  request_id?: string;
  errors?: Diagnostic[] | null;
  warnings?: Diagnostic[] | null;
};
export type ErrorCode = Api.ErrorCode;
export type DiagnosticCode = Api.Code;
export type PresetSummary = Api.PresetSummary;

export const MATRIX_NAMES = [
  'M_bar',
  'A_bar',
  'B_bar',
  'C_bar',
  'J_f',
  'J_x',
  'M_q',
  'A_q',
  'B_q',
  'A',
  'B',
  'C',
  'D',
] as const;
export type MatrixName = (typeof MATRIX_NAMES)[number];

/** How the symbolic matrices are written (issue 7). */
export type SymbolicForm = Api.ModelResponse['symbolic_form'];

/** The answer of POST /model; the spec's matrices are a map, the editor knows their names. */
export type ModelResponse = Omit<Api.ModelResponse, 'matrices'> & { matrices: Partial<Record<MatrixName, MatrixOut>> };

// ---- POST /api/v1/shift-table (docs/transmission.md): the spec's types, with the editor's diagnostics and models.

/** An exact rational (when every teeth count has a value), its float, and its rational function of the teeth symbols. */
export type Quantity = Api.QuantityOut;
export type GearStatus = Api.GearOut['status'];
export type GearSource = Api.GearOut['source'];
/** The speeds of the answer's `shafts` (rows) in the free coordinates of a gear (columns). */
export type GearSpeeds = Api.SpeedsOut;
/** One gear of the answer: a combination of engaged shift elements and what it gives. */
export type GearResult = Omit<Api.GearOut, 'warnings' | 'model' | 'model_errors'> & {
  warnings: Diagnostic[];
  model?: ModelResponse | null;
  model_errors?: Diagnostic[] | null;
};
/** A shift from one forward gear to the next. */
export type GearStep = Api.StepOut;
/** The answer of POST /api/v1/shift-table: its gears under `gears`. */
export type ShiftTableAnswer = Omit<Api.ShiftTableResponse, 'gears' | 'warnings'> & {
  gears: GearResult[];
  warnings: Diagnostic[];
};

// ---- POST /api/v1/analysis (docs/dynamics.md): the request as the editor builds it (its topology a draft).

/** A complex number of the answer (an eigenvalue, a mode shape's entry). */
export type Complex = Api.Complex;

/** An input's signal over time (a time simulation or a shift). */
export type Signal =
  | { kind: 'constant'; value: number }
  | { kind: 'step'; value: number; time: number }
  | { kind: 'ramp'; slope: number; time: number }
  | { kind: 'sine'; amplitude: number; frequency_hz: number; phase_deg?: number; offset?: number }
  | { kind: 'table'; points: [number, number][] };

export interface FrequencyResponseRequest {
  /** default: every input/output pair */
  pairs?: { input: string; output: string }[];
  points?: number;
  f_min_hz?: number | null;
  f_max_hz?: number | null;
}

export type TimeResponseKind = 'step' | 'impulse' | 'simulation';

export interface TimeResponseRequest {
  kind: TimeResponseKind;
  /** step / impulse: which input (default: the first) */
  input?: string;
  /** simulation: per input (missing: 0) */
  inputs?: Record<string, Signal>;
  t_end?: number;
  points?: number;
  initial_state?: Record<string, number>;
  /** also every state x = J_x q */
  states?: boolean;
}

/** One row of a shift's sequence: from `time` on, a gear of the shift table (the API names it `mode`) or these engaged clutches. */
export type ShiftStep = { time: number; mode: string } | { time: number; engaged: string[] };

/** A slip-phase shift's clutch torque magnitude (N·m) over the time since the shift starts (docs/dynamics.md). */
export type ClutchTorqueProfile =
  | { kind: 'constant'; value: number }
  | { kind: 'ramp'; initial?: number; final: number; duration: number }
  | { kind: 'table'; points: [number, number][] }
  | { kind: 'fill'; max: number; delay?: number; time_constant: number };

/** A shift with its slip phase: `from` releases its off-going element, the on-coming one slips and locks. */
export interface SlipRequest {
  /** a gear of the shift table, or the clutches engaged */
  from: string | string[];
  to?: string | string[];
  oncoming?: string;
  offgoing?: string;
  /** s, more than 0 */
  start: number;
  clutch_torque: ClutchTorqueProfile;
  /** the output torque's shaft: a flexible shaft, torsion sensor or rigid shaft */
  output?: string;
  /** the engine speed's rigid shaft */
  engine?: string;
  uniform_start?: boolean;
}

/** A shift: a sequence of gears engaged at once, or (`slip`) one shift with its slip phase. */
export interface ShiftRequest {
  sequence?: ShiftStep[];
  slip?: SlipRequest;
  inputs?: Record<string, Signal>;
  t_end?: number;
  points?: number;
  initial_state?: Record<string, number>;
}

/** The body of POST /api/v1/analysis: a part that is absent or null is not computed. */
export interface AnalysisRequest {
  topology: DraftDocument;
  modes?: boolean;
  frequency_response?: FrequencyResponseRequest | null;
  time_response?: TimeResponseRequest | null;
  shift?: ShiftRequest | null;
  /** the modes per gear of the shift table (every gear; the damper found by the service) */
  gears?: { gears?: string[]; damper?: string } | null;
}

export type AnalysisModeKind = Api.AnalysisModeOut['kind'];

// The answer's types are the spec's (generated), with the editor's diagnostics.
/** A mode of q' = A q (one entry per conjugate pair), its shape in the states x = J_x v. */
export type AnalysisMode = Api.AnalysisModeOut;
export type FrequencyPair = Api.PairOut;
export type FrequencyResponse = Api.FrequencyResponseOut;
export type TimeResponse = Api.TimeResponseOut;
export type ShiftSegment = Api.SegmentOut;
export type ShiftEvent = Api.EventOut;
export type ShiftSimulation = Api.ShiftOut;
/** A slip-phase shift's own results (the answer's `shift.slip`). */
export type SlipResult = Api.SlipOut;
/** The modes of one gear of the shift table (the answer's `gears`), and one of its oscillating modes. */
export type GearModesOut = Api.GearModesOut;
export type GearModeOut = Api.GearModeOut;
/** The answer of POST /api/v1/analysis. */
export type AnalysisAnswer = Omit<Api.AnalysisResponse, 'warnings'> & { warnings: Diagnostic[] };
