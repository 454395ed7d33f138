// Test helpers of the store tests (used by *.test.ts only): a store with an API that answers at
// once and storage in memory, the documents the tests share, requests that wait for their
// abort, and fake answers of the service.
import { afterEach, beforeEach, vi } from 'vitest';
import { ApiError, type Api, type ServedFile } from '../api/client';
import { graphToDocument } from '../model/document';
import { example } from '../model/testing';
import type {
  AnalysisAnswer,
  AnalysisRequest,
  DraftDocument,
  GearResult,
  ModelResponse,
  ShiftTableAnswer,
  ValidateResponse,
} from '../model/types';
import { createEditorStore, type EditorDeps, type StorageLike } from './editor';

/** A file the store saved (its download), with its text read at once. */
export interface SavedFile {
  name: string;
  blob: Blob;
  text: Promise<string>;
}

/**
 * A store of the editor for a test: `fakeApi()`, storage in memory and validation 300 ms after
 * the last change unless `deps` say otherwise; the files it saves are kept in `files`.
 * `s()` is the present state, `doc()` the document of the present graph.
 */
export function editorSetup<S extends StorageLike = MemoryStorage>(
  deps: Partial<Omit<EditorDeps, 'storage'>> & { storage?: S } = {},
) {
  const files: SavedFile[] = [];
  const api = deps.api ?? fakeApi();
  const storage = deps.storage ?? (memoryStorage() as StorageLike as S);
  const store = createEditorStore({
    validateDelayMs: 300,
    // no background layout of every document a test opens (editor.layout.test.ts tests it)
    routesOnOpen: false,
    saveFile: (blob, name) => files.push({ name, blob, text: blob.text() }),
    ...deps,
    api,
    storage,
  });
  const s = () => store.getState();
  const doc = () => graphToDocument(s().nodes, s().meta);
  return { store, api, storage, files, s, doc };
}

/** Run every test of the file with fake timers (validation waits on a timer). */
export function fakeTimersInEachTest(): void {
  beforeEach(() => {
    vi.useFakeTimers();
  });
  afterEach(() => {
    vi.useRealTimers();
  });
}

/** The eight-speed automatic with a shift table of two modes (1 and 2) from input to output. */
export function eightSpeed(): DraftDocument {
  const doc = example('eight_speed_automatic');
  doc.shift_table = {
    input: 'input',
    output: 'output',
    modes: [
      { name: '1', engaged: ['brake_A', 'brake_B', 'clutch_C'] },
      { name: '2', engaged: ['brake_A', 'brake_B', 'clutch_E'] },
    ],
  };
  return doc;
}

/**
 * The answer of a request that does not come by itself: it rejects as aborted when `signal`
 * aborts (as the API client does); `hold` receives the function that answers it.
 */
export function answerLater<T>(signal: AbortSignal | undefined, hold?: (answer: (value: T) => void) => void): Promise<T> {
  return new Promise<T>((resolve, reject) => {
    hold?.(resolve);
    signal?.addEventListener('abort', () => {
      reject(new ApiError({ kind: 'aborted' }));
    });
  });
}

/** An API whose every call succeeds at once: one preset (the paper example), no problems. */
export function fakeApi(overrides: Partial<Api> = {}): Api {
  const ok: ValidateResponse = { valid: true, errors: [], warnings: [] };
  return {
    presets: vi.fn(() => Promise.resolve([{ id: 'paper_fig3', name: 'Paper', description: '' }])),
    preset: vi.fn(() => Promise.resolve(example('paper_fig3'))),
    validate: vi.fn(() => Promise.resolve(ok)),
    model: vi.fn(() => Promise.resolve({ coordinates: [], matrices: {} } as unknown as ModelResponse)),
    modelFile: vi.fn(() => Promise.resolve(new Blob(['{}'], { type: 'application/json' }))),
    shiftTable: vi.fn((doc: DraftDocument, options: { enumerate?: boolean }) =>
      Promise.resolve(fakeShiftTableAnswer(doc, options)),
    ),
    analysis: vi.fn((request: AnalysisRequest) => Promise.resolve(fakeAnalysisAnswer(request))),
    exportFile: vi.fn((_doc: DraftDocument, format: string) => Promise.resolve(fakeExport(format))),
    ...overrides,
  };
}

/** A fake answer of POST /export: a few bytes named model.<format> by Content-Disposition. */
export function fakeExport(format: string): ServedFile {
  return {
    blob: new Blob([`exported ${format}`], { type: 'text/plain' }),
    disposition: `attachment; filename="model.${format}"`,
  };
}

/** Storage in memory: `data` shows what was stored. */
export type MemoryStorage = StorageLike & { data: Record<string, string> };

/** localStorage in memory; `data` shows what was stored. */
export function memoryStorage(initial: Record<string, string> = {}): MemoryStorage {
  const data = { ...initial };
  return {
    data,
    getItem: (k) => data[k] ?? null,
    setItem: (k, v) => {
      data[k] = v;
    },
  };
}

/** One gear of a fake answer: status gear with ratio `ratio` (null: neutral). */
export function fakeGear(name: string, engaged: string[], ratio: number | null, source: GearResult['source'] = 'table'): GearResult {
  return {
    name,
    engaged,
    source,
    dof: ratio === null ? 2 : 1,
    status: ratio === null ? 'neutral' : 'gear',
    ratio: ratio === null ? null : { exact: String(ratio), value: ratio, symbolic: null, latex: null },
    speeds: null,
    slip_speeds: {},
    element_torques: {},
    output_torque: null,
    reaction_torques: {},
    warnings: [],
  };
}

/**
 * A fake answer of POST /shift-table: the table's gears, the n-th of ratio 4 / n, steps
 * between them; with enumerate, every combination of the clutches too (neutral unless in the table).
 */
export function fakeShiftTableAnswer(doc: DraftDocument, options: { enumerate?: boolean } = {}): ShiftTableAnswer {
  const table = doc.shift_table ?? { modes: [] };
  const clutches = doc.components.filter((c) => c.type === 'clutch').map((c) => c.id);
  const gears = table.modes.map((g, i) => fakeGear(g.name, g.engaged, 4 / (i + 1)));
  if (options.enumerate) {
    for (let bits = 0; bits < 2 ** clutches.length; bits += 1) {
      const engaged = clutches.filter((_, i) => (bits >> i) & 1);
      const known = gears.find((g) => g.engaged.length === engaged.length && g.engaged.every((e) => engaged.includes(e)));
      gears.push(known ? { ...known, source: 'enumerated' } : fakeGear(engaged.join('+') || 'none', engaged, null, 'enumerated'));
    }
  }
  const steps = table.modes.slice(1).map((m, i) => ({
    from: table.modes[i]?.name ?? '',
    to: m.name,
    step: { exact: null, value: (i + 2) / (i + 1), symbolic: null, latex: null },
    released: [],
    applied: [],
    single_element: true,
  }));
  return {
    input: table.input ?? 'input',
    output: table.output ?? 'output',
    shift_elements: clutches,
    shafts: [table.input ?? 'input', table.output ?? 'output'],
    gears,
    steps,
    spread: null,
    warnings: [],
  };
}

/**
 * A fake answer of POST /analysis: the shafts as states (rigid: speed, flexible: torsion), the
 * torque inputs and the sensors; a rigid mode and an oscillating one at 10 Hz whose shape is
 * largest on the first flexible shaft; every pair at 3 frequencies with a resonance at 10 Hz; the
 * time response and the shift (an event per row after the first, 5 J lost) when asked.
 */
export function fakeAnalysisAnswer(request: AnalysisRequest): AnalysisAnswer {
  const doc = request.topology;
  const shafts = doc.components.filter((c) => c.type === 'rigid_shaft' || c.type === 'flexible_shaft');
  const states = shafts.map((c) => ({
    id: c.id,
    kind: c.type === 'rigid_shaft' ? ('speed' as const) : ('torsion' as const),
    label: c.label ?? null,
  }));
  const inputs = doc.components
    .filter((c) => c.type === 'torque_input')
    .map((c) => ({ id: c.id, kind: 'torque' as const, label: c.label ?? null }));
  const outputs = doc.components
    .filter((c) => c.type === 'speed_sensor')
    .map((c) => ({ id: c.id, kind: 'speed' as const, target: c.ports?.shaft ?? '', label: c.label ?? null }));
  const flexible = states.find((x) => x.kind === 'torsion')?.id;
  const shape = Object.fromEntries(
    states.map((x, i) => [x.id, x.id === flexible ? { re: 1, im: 0 } : { re: i % 2 ? -0.5 : 0.25, im: 0.1 }]),
  );
  const rigid = Object.fromEntries(states.map((x) => [x.id, { re: x.kind === 'speed' ? 1 : 0, im: 0 }]));
  const omega = 2 * Math.PI * 10;
  const modes: AnalysisAnswer['modes'] = request.modes === false
    ? null
    : [
        {
          kind: 'rigid',
          eigenvalue: { re: 0, im: 0 },
          frequency_hz: 0,
          damped_frequency_hz: 0,
          damping_ratio: null,
          time_constant_s: null,
          shape: rigid,
          dominant: states.filter((x) => x.kind === 'speed').map((x) => x.id),
        },
        {
          kind: 'oscillating',
          eigenvalue: { re: -0.05 * omega, im: omega * Math.sqrt(1 - 0.0025) },
          frequency_hz: 10,
          damped_frequency_hz: 10 * Math.sqrt(1 - 0.0025),
          damping_ratio: 0.05,
          time_constant_s: 1 / (0.05 * omega),
          shape,
          dominant: flexible ? [flexible] : [],
        },
      ];
  const freqs = [1, 10, 100];
  const frequency_response: AnalysisAnswer['frequency_response'] = request.frequency_response
    ? {
        frequencies_hz: freqs,
        resonances_hz: [10],
        pairs: inputs.flatMap((u) =>
          outputs.map((y) => ({ input: u.id, output: y.id, magnitude_db: [0, 20, -40], phase_deg: [-90, -135, -270], dc_gain: null })),
        ),
      }
    : null;
  const t = [0, 0.5, 1];
  const tr = request.time_response;
  const time_response: AnalysisAnswer['time_response'] = tr
    ? {
        kind: tr.kind,
        input: tr.kind === 'simulation' ? null : (tr.input ?? inputs[0]?.id ?? null),
        t,
        inputs: {},
        outputs: Object.fromEntries(outputs.map((y) => [y.id, [0, 0.5, 1]])),
        states: null,
        final_value: Object.fromEntries(outputs.map((y) => [y.id, null])),
      }
    : null;
  const sh = request.shift;
  const shift: AnalysisAnswer['shift'] = sh
    ? {
        t,
        outputs: Object.fromEntries(outputs.map((y) => [y.id, [1, 1, 1]])),
        states: Object.fromEntries(states.map((x) => [x.id, [100, 90, 80]])),
        segments: [],
        events: (sh.sequence ?? []).slice(1).map((row, i) => ({
          time: row.time,
          from: 'mode' in (sh.sequence?.[i] ?? {}) ? (sh.sequence?.[i] as { mode: string }).mode : null,
          to: 'mode' in row ? row.mode : null,
          applied: [],
          released: [],
          energy_lost_j: 5,
          kinetic_energy_before_j: 50,
          kinetic_energy_after_j: 45,
        })),
      }
    : null;
  return {
    states,
    coordinates: states.map((x) => x.id),
    inputs,
    outputs,
    modes,
    frequency_response,
    time_response,
    shift,
    gears: request.gears ? fakeGearModes(doc) : null,
    warnings: [],
  };
}

/**
 * The fake modes per gear: the n-th gear of the table of ratio 4 / n, a shuffle at 2 n Hz (half the strain
 * energy in the first flexible shaft) and a damper mode at 20 Hz.
 */
export function fakeGearModes(doc: DraftDocument): NonNullable<AnalysisAnswer['gears']> {
  const spring = doc.components.find((c) => c.type === 'flexible_shaft')?.id ?? null;
  const mode = (hz: number, zeta: number) => ({
    eigenvalue: { re: -zeta * 2 * Math.PI * hz, im: 2 * Math.PI * hz * Math.sqrt(1 - zeta * zeta) },
    frequency_hz: hz,
    damped_frequency_hz: hz * Math.sqrt(1 - zeta * zeta),
    damping_ratio: zeta,
    dominant: [],
    spring,
    strain_energy: spring === null ? [] : [{ shaft: spring, share: 0.5 }],
  });
  return (doc.shift_table?.modes ?? []).map((g, i) => ({
    gear: g.name,
    engaged: g.engaged,
    status: 'gear' as const,
    ratio: 4 / (i + 1),
    ratio_exact: null,
    modes: [mode(2 * (i + 1), 0.02), mode(20, 0.1)],
    real_modes: 1,
    rigid_modes: 0,
    shuffle: 0,
    damper: spring,
    damper_mode: 1,
  }));
}
