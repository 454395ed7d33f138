// The Analysis tab's pure side (docs/dynamics.md): the request of POST /api/v1/analysis from the
// drawing and the tab's settings, the answer as plot data (x, series, markers: what uPlot draws),
// CSV text of a plot, the mode table's rows, and a mode's shape as marks on the canvas's shafts.
// No React, no DOM, no uPlot (it needs a canvas): components/Plot.tsx draws a PlotSpec.
import { modelKey } from './document';
import { slug } from './files';
import { magnitudeUnit, pairRatioUnits } from './plots';
import { drawingEngagement } from './shiftTable';
import { slipProblem, slipShiftRequest, type SlipOptions } from './slipShift';
import type {
  AnalysisAnswer,
  AnalysisMode,
  AnalysisRequest,
  DraftComponent,
  DraftDocument,
  FrequencyResponse,
  ShiftSimulation,
  ShiftStep,
  Signal,
  TimeResponse,
} from './types';

// ---- the settings of the tab and the request ---------------------------------------------------

/** One row of the shift's sequence: from `time` (s) on, a mode of the shift table (null: the drawing's clutches). */
export interface ShiftRow {
  time: number;
  mode: string | null;
}

export interface ShiftOptions {
  rows: ShiftRow[];
  tEnd: number;
  /** initial speed (rad/s) of the shift table's input shaft (0: at rest) */
  initialSpeed: number;
  /** constant torque (N·m) of the inputs that have one (missing: 0) */
  inputs: Record<string, number>;
  /** a shift with its slip phase instead of the rows' instant engagements (model/slipShift.ts; null/absent: the rows) */
  slip?: SlipOptions | null;
}

export interface AnalysisOptions {
  timeKind: 'step' | 'impulse';
  /** the input of the step or impulse (null: the first) */
  timeInput: string | null;
  timeEnd: number;
  /** the shift to simulate (null: none) */
  shift: ShiftOptions | null;
}

export const DEFAULT_ANALYSIS_OPTIONS: AnalysisOptions = { timeKind: 'step', timeInput: null, timeEnd: 5, shift: null };

/** Points of the frequency response (the service's default) */
export const FREQUENCY_POINTS = 500;

/** A shift to start from: the table's first two modes (first -> second at 0.5 s), else the drawing. */
export function defaultShift(doc: Pick<DraftDocument, 'shift_table'>): ShiftOptions {
  const modes = doc.shift_table?.modes ?? [];
  const first = modes[0];
  const second = modes[1];
  const rows: ShiftRow[] =
    first && second
      ? [
          { time: 0, mode: first.name },
          { time: 0.5, mode: second.name },
        ]
      : [{ time: 0, mode: first?.name ?? null }];
  return { rows, tEnd: 1, initialSpeed: 100, inputs: {} };
}

/** The torque inputs of the drawing (the inputs u of the model), in document order. */
export function torqueInputs(components: readonly DraftComponent[]): DraftComponent[] {
  return components.filter((c) => c.type === 'torque_input');
}

/** Why the settings cannot be sent (null: they can). */
export function optionsProblem(options: AnalysisOptions): string | null {
  if (!Number.isFinite(options.timeEnd) || options.timeEnd <= 0) return 'The end time of the time response must be above 0 s.';
  const shift = options.shift;
  if (!shift) return null;
  if (!Number.isFinite(shift.tEnd) || shift.tEnd <= 0) return 'The end time of the shift must be above 0 s.';
  if (shift.slip) return Number.isFinite(shift.initialSpeed) ? null : 'The initial speed must be a number.'; // and requestProblem
  if (shift.rows.length === 0) return 'The shift needs at least one row.';
  let last = -Infinity;
  for (const row of shift.rows) {
    if (!Number.isFinite(row.time) || row.time < 0) return 'The times of the shift must be numbers from 0 s on.';
    if (row.time <= last) return 'The times of the shift must increase from row to row.';
    last = row.time;
  }
  if (last >= shift.tEnd) return 'The shift ends before its last row.';
  if (!Number.isFinite(shift.initialSpeed)) return 'The initial speed must be a number.';
  return null;
}

/** Why the settings cannot be sent for this drawing (null: they can): optionsProblem, and a slip-phase shift's own. */
export function requestProblem(doc: Pick<DraftDocument, 'components' | 'shift_table'>, options: AnalysisOptions): string | null {
  return optionsProblem(options) ?? (options.shift ? slipProblem(doc, options.shift) : null);
}

function shiftRequest(doc: DraftDocument, shift: ShiftOptions): NonNullable<AnalysisRequest['shift']> {
  if (shift.slip) return slipShiftRequest(doc, { ...shift, slip: shift.slip });
  const engaged = drawingEngagement(doc.components);
  const sequence: ShiftStep[] = shift.rows.map((r) =>
    r.mode === null ? { time: r.time, engaged: [...engaged] } : { time: r.time, mode: r.mode },
  );
  const inputs: Record<string, Signal> = {};
  const known = new Set(torqueInputs(doc.components).map((c) => c.id));
  for (const [id, value] of Object.entries(shift.inputs)) {
    if (known.has(id) && Number.isFinite(value) && value !== 0) inputs[id] = { kind: 'constant', value };
  }
  const out: NonNullable<AnalysisRequest['shift']> = { sequence, inputs, t_end: shift.tEnd };
  const start = doc.shift_table?.input;
  if (start && shift.initialSpeed !== 0) out.initial_state = { [start]: shift.initialSpeed };
  return out;
}

/** Whether the analysis asks for the modes per gear (model/gearModes.ts): the document's shift table has gears. */
export function wantsGearModes(doc: Pick<DraftDocument, 'shift_table'>): boolean {
  return (doc.shift_table?.modes.length ?? 0) > 0;
}

/** The body of POST /api/v1/analysis: modes, every frequency response pair, the step (impulse), the shift. */
export function analysisRequest(doc: DraftDocument, options: AnalysisOptions): AnalysisRequest {
  const inputs = torqueInputs(doc.components).map((c) => c.id);
  // a slipping clutch's torque is an input of the model too
  const known = doc.components.some((c) => c.id === options.timeInput && (c.type === 'torque_input' || c.type === 'clutch'));
  const input = options.timeInput !== null && known ? options.timeInput : inputs[0];
  return {
    topology: doc,
    modes: true,
    frequency_response: { points: FREQUENCY_POINTS },
    time_response: { kind: options.timeKind, ...(input === undefined ? {} : { input }), t_end: options.timeEnd },
    shift: options.shift ? shiftRequest(doc, options.shift) : null,
    gears: wantsGearModes(doc) ? {} : null,
  };
}

/**
 * What an answer was computed for, besides the model: the request's parts (and the shift table,
 * whose modes a shift names and whose gears the modes per gear are of). An answer is stale once this or the document's modelKey differs.
 */
export function settingsKey(doc: DraftDocument, options: AnalysisOptions): string {
  const rest: Partial<AnalysisRequest> = { ...analysisRequest(doc, options) };
  delete rest.topology;
  return JSON.stringify([rest, options.shift || rest.gears ? (doc.shift_table ?? null) : null]);
}

/** modelKey and settingsKey together. */
export function analysisKeys(doc: DraftDocument, options: AnalysisOptions): { model: string; settings: string } {
  return { model: modelKey(doc), settings: settingsKey(doc, options) };
}

// ---- numbers --------------------------------------------------------------------------------

/** A number for a table cell: 4 significant digits, no exponent for ordinary sizes. */
export function formatNumber(v: number | null | undefined, digits = 4): string {
  if (v === null || v === undefined || !Number.isFinite(v)) return '—';
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e6 || a < 1e-3) return v.toExponential(digits - 1).replace('e+', 'e');
  return String(Number(v.toPrecision(digits)));
}

// ---- the mode table and the mode shape ----------------------------------------------------------

export interface ModeRowView {
  index: number;
  kind: AnalysisMode['kind'];
  /** the undamped natural frequency (Hz); '—' for a real mode (a real pole has none: see timeConstant) */
  frequency: string;
  /** -1 / Re λ (s): how fast the mode decays; '—' for a rigid mode (Re λ = 0) */
  timeConstant: string;
  /** the mode in a few words: "10 Hz", "τ = 80 s", "rigid" */
  summary: string;
  /** the damped frequency, the eigenvalue and the time constant (a cell's title) */
  detail: string;
  damping: string;
  dominant: string[];
}

export function modeRows(modes: readonly AnalysisMode[]): ModeRowView[] {
  return modes.map((m, index) => {
    const im = m.eigenvalue.im;
    const eig = `λ = ${formatNumber(m.eigenvalue.re)} ${im < 0 ? '−' : '+'} ${formatNumber(Math.abs(im))}i 1/s`;
    const detail = [
      `damped frequency ${formatNumber(m.damped_frequency_hz)} Hz`,
      eig,
      m.time_constant_s === null ? null : `time constant ${formatNumber(m.time_constant_s)} s`,
    ]
      .filter(Boolean)
      .join(', ');
    const frequency = m.kind === 'rigid' ? '0' : m.kind === 'real' ? '—' : formatNumber(m.frequency_hz);
    const timeConstant = m.time_constant_s === null ? '—' : formatNumber(m.time_constant_s);
    return {
      index,
      kind: m.kind,
      frequency,
      timeConstant,
      summary: m.kind === 'rigid' ? 'rigid' : m.kind === 'real' ? `τ = ${timeConstant} s` : `${frequency} Hz`,
      detail,
      damping: m.damping_ratio === null ? '—' : formatNumber(m.damping_ratio, 3),
      dominant: m.dominant,
    };
  });
}

/** A shaft's part in a mode: |shape| (0..1, the largest is 1) and its phase (radians, 0..2π). */
export interface ModeMark {
  amplitude: number;
  phase: number;
  /** one of the mode's dominant states (the service's choice) */
  dominant: boolean;
}

/** The marks of a mode's shape by state id (a state is a rigid shaft's speed or a flexible shaft's torsion: the shaft's id). */
export function modeMarks(
  mode: AnalysisMode,
  kinds: Readonly<Record<string, 'speed' | 'torsion'>> = {},
): Record<string, ModeMark> {
  // Speeds (rad/s) and torsions (rad) have different units: each kind is scaled to its own largest
  // amplitude, so a twisting propeller shaft shows as strongly as the shafts swinging at its ends.
  const entries = Object.entries(mode.shape).map(([id, z]) => [id, Math.hypot(z.re, z.im), Math.atan2(z.im, z.re)] as const);
  const kindOf = (id: string) => kinds[id] ?? 'speed';
  const largest: Record<string, number> = {};
  for (const [id, a] of entries) largest[kindOf(id)] = Math.max(largest[kindOf(id)] ?? 0, a);
  const dominant = new Set(mode.dominant);
  const out: Record<string, ModeMark> = {};
  for (const [id, a, p] of entries) {
    const phase = ((p % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
    const scale = largest[kindOf(id)] ?? 0;
    out[id] = {
      amplitude: scale > 0 ? Math.min(1, a / scale) : 0,
      phase: Math.abs(phase - 2 * Math.PI) < 1e-12 ? 0 : phase,
      dominant: dominant.has(id),
    };
  }
  return out;
}

/** The kind of each state of an answer (for modeMarks). */
export function stateKinds(answer: Pick<AnalysisAnswer, 'states'>): Record<string, 'speed' | 'torsion'> {
  return Object.fromEntries(answer.states.map((s) => [s.id, s.kind]));
}

/**
 * The period (s) of the animated shape: every mode slowed down (or sped up) to it. The one source
 * of the period: the stylesheet's animation reads it from `--gs-mode-period` (see modeMarkVariables).
 */
export const MODE_PERIOD_S = 2;

/**
 * The CSS custom properties of a mark: `--gs-amp` (|shape|, 0..1) scales its halo and bar, and
 * `--gs-mode-period` is the period the stylesheet's swing animation runs at (half of it each way).
 */
export function modeMarkVariables(mark: Pick<ModeMark, 'amplitude'>, period = MODE_PERIOD_S): Record<string, string> {
  return { '--gs-amp': mark.amplitude.toFixed(3), '--gs-mode-period': `${String(period)}s` };
}

/**
 * The CSS animation delay (s, negative) of a mark: the animation swings from +1 at 0 to -1 at
 * period / 2 (alternate), so a phase φ starts it φ / 2π of a period in.
 */
export function animationDelay(mark: Pick<ModeMark, 'phase'>, period = MODE_PERIOD_S): number {
  const d = -(mark.phase / (2 * Math.PI)) * period;
  return d === 0 ? 0 : d;
}

// ---- plots -----------------------------------------------------------------------------------

export interface PlotSeries {
  label: string;
  /** the legend's text when it says more than the label (the unit of a Bode curve among others') */
  legend?: string;
  /** the series' unit (the CSV header) */
  unit: string;
  stroke: string;
}

/** At most this many resonances are marked on a Bode plot (the lowest). */
export const MAX_RESONANCE_MARKERS = 6;

/** One plot: x, one y array per series, vertical markers; what Plot.tsx hands to uPlot. */
export interface PlotSpec {
  /** part of the file names: <drivetrain>-<id>.png / .csv */
  id: string;
  title: string;
  xLabel: string;
  xUnit: string;
  logX: boolean;
  yLabel: string;
  yUnit: string;
  x: number[];
  series: PlotSeries[];
  y: (number | null)[][];
  markers: { x: number; label: string }[];
  /** draw each sample as a point too (a few samples: the gears of a shift table) */
  points?: boolean;
}

/** Colours of the series, in turn (Tableau 10, readable on white). */
export const PALETTE = [
  '#1f77b4',
  '#ff7f0e',
  '#2ca02c',
  '#d62728',
  '#9467bd',
  '#8c564b',
  '#e377c2',
  '#7f7f7f',
  '#bcbd22',
  '#17becf',
];

export function colour(i: number): string {
  return PALETTE[i % PALETTE.length] ?? '#000';
}

const OUTPUT_UNIT: Record<string, string> = { speed: 'rad/s', torque: 'N·m', torsion: 'rad' };
const STATE_UNIT: Record<string, string> = { speed: 'rad/s', torsion: 'rad' };

function outputUnit(answer: Pick<AnalysisAnswer, 'outputs'>, id: string): string {
  const kind = answer.outputs.find((o) => o.id === id)?.kind;
  return kind === undefined ? '' : (OUTPUT_UNIT[kind] ?? '');
}

/** The label of a frequency-response pair (its legend entry). */
export function pairLabel(input: string, output: string): string {
  return `${input} → ${output}`;
}

/**
 * The Bode plots: magnitude (dB) and phase (deg) against frequency (Hz, log), a curve per pair,
 * resonances marked. With the answer's inputs and outputs the magnitude says its reference, "dB re 1
 * (rad/s)/(N·m)": on the axis when every pair has that unit, else in each curve's legend.
 */
export function bodePlots(
  fr: FrequencyResponse,
  signals?: Pick<AnalysisAnswer, 'inputs' | 'outputs'>,
): [PlotSpec, PlotSpec] {
  const series = fr.pairs.map((p, i) => ({ label: pairLabel(p.input, p.output), stroke: colour(i) }));
  const dbUnits = (signals ? pairRatioUnits(fr.pairs, signals) : fr.pairs.map(() => '')).map(magnitudeUnit);
  const oneUnit = new Set(dbUnits).size <= 1;
  // The lowest resonances only: a chain of 200 shafts has a hundred, a red wall rather than marks.
  const markers = fr.resonances_hz
    .slice(0, MAX_RESONANCE_MARKERS)
    .map((f) => ({ x: f, label: `${formatNumber(f, 3)} Hz` }));
  const base = { xLabel: 'Frequency', xUnit: 'Hz', logX: true, x: fr.frequencies_hz, markers };
  return [
    {
      ...base,
      id: 'bode-magnitude',
      title: 'Bode magnitude',
      yLabel: 'Magnitude',
      yUnit: oneUnit ? (dbUnits[0] ?? 'dB') : 'dB',
      series: series.map((s, i) => {
        const unit = dbUnits[i] ?? 'dB';
        return oneUnit ? { ...s, unit } : { ...s, unit, legend: `${s.label} (${unit})` };
      }),
      y: fr.pairs.map((p) => p.magnitude_db),
    },
    {
      ...base,
      id: 'bode-phase',
      title: 'Bode phase',
      yLabel: 'Phase',
      yUnit: 'deg',
      series: series.map((s) => ({ ...s, unit: 'deg' })),
      y: fr.pairs.map((p) => p.phase_deg),
    },
  ];
}

/** The step (impulse) response: every output against time. */
export function timePlot(tr: TimeResponse, answer: Pick<AnalysisAnswer, 'outputs'>): PlotSpec {
  const ids = Object.keys(tr.outputs);
  const what = tr.kind === 'impulse' ? 'Impulse' : tr.kind === 'step' ? 'Step' : 'Time';
  const units = new Set(ids.map((id) => outputUnit(answer, id)));
  return {
    id: `${tr.kind}-response`,
    title: tr.input ? `${what} response to ${tr.input}` : `${what} response`,
    xLabel: 'Time',
    xUnit: 's',
    logX: false,
    yLabel: 'Outputs',
    yUnit: units.size === 1 ? ([...units][0] ?? '') : '',
    x: tr.t,
    series: ids.map((id, i) => ({ label: id, unit: outputUnit(answer, id), stroke: colour(i) })),
    y: ids.map((id) => tr.outputs[id] ?? []),
    markers: [],
  };
}

/** The shift: every shaft speed against time, a marker at each event. */
export function shiftPlot(shift: ShiftSimulation, answer: Pick<AnalysisAnswer, 'states'>): PlotSpec {
  const kinds = new Map(answer.states.map((s) => [s.id, s.kind]));
  const all = Object.keys(shift.states);
  const speeds = all.filter((id) => (kinds.get(id) ?? 'speed') === 'speed');
  return {
    id: 'shift',
    title: 'Shaft speeds through the shift',
    xLabel: 'Time',
    xUnit: 's',
    logX: false,
    yLabel: 'Speed',
    yUnit: 'rad/s',
    x: shift.t,
    series: speeds.map((id, i) => ({ label: id, unit: STATE_UNIT[kinds.get(id) ?? 'speed'] ?? '', stroke: colour(i) })),
    y: speeds.map((id) => shift.states[id] ?? []),
    markers: shift.events.map((e) => ({ x: e.time, label: eventName(e) })),
  };
}

export function eventName(e: { from: string | null; to: string | null }): string {
  return `${e.from ?? '?'} → ${e.to ?? '?'}`;
}

/** uPlot's data: x first, then one array per series (null: a gap). */
export function alignedData(spec: PlotSpec): [number[], ...(number | null)[][]] {
  return [spec.x, ...spec.y];
}

function csvField(text: string): string {
  return /[",\n\r]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
}

function headerName(label: string, unit: string): string {
  return unit ? `${label} (${unit})` : label;
}

/** A plot's data as CSV: x, then one column per series; a header of names and units. */
export function csvText(spec: PlotSpec): string {
  const header = [headerName(spec.xLabel, spec.xUnit), ...spec.series.map((s) => headerName(s.label, s.unit))].map(csvField);
  const lines = [header.join(',')];
  spec.x.forEach((x, i) => {
    const values = spec.y.map((col) => {
      const v = col[i];
      return v === null || v === undefined || !Number.isFinite(v) ? '' : String(v);
    });
    lines.push([String(x), ...values].join(','));
  });
  return `${lines.join('\n')}\n`;
}

/** <drivetrain>-<plot>.png / .csv */
export function plotFileName(docName: string | undefined, spec: Pick<PlotSpec, 'id'>, ext: 'png' | 'csv'): string {
  return `${slug(docName)}-${spec.id}.${ext}`;
}

/** Energy in J, for the event list. */
export function formatEnergy(j: number): string {
  return `${formatNumber(j)} J`;
}
