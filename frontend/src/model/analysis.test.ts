import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { fakeAnalysisAnswer } from '../store/testing';
import {
  alignedData,
  analysisKeys,
  analysisRequest,
  animationDelay,
  bodePlots,
  csvText,
  DEFAULT_ANALYSIS_OPTIONS,
  defaultShift,
  formatNumber,
  MODE_PERIOD_S,
  modeMarks,
  modeMarkVariables,
  modeRows,
  optionsProblem,
  plotFileName,
  shiftPlot,
  timePlot,
  type AnalysisOptions,
} from './analysis';
import { example } from './testing';
import type { AnalysisMode } from './types';

const paper = () => example('paper_fig3');

function eightSpeed() {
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

function mode(shape: AnalysisMode['shape']): AnalysisMode {
  return {
    kind: 'oscillating',
    eigenvalue: { re: -1, im: 60 },
    frequency_hz: 9.55,
    damped_frequency_hz: 9.549,
    damping_ratio: 0.0167,
    time_constant_s: 1,
    shape,
    dominant: ['fs'],
  };
}

describe('the request', () => {
  it('modes, every pair, the step of the first input, no shift by default', () => {
    const doc = paper();
    const r = analysisRequest(doc, DEFAULT_ANALYSIS_OPTIONS);
    expect(r.topology).toBe(doc);
    expect(r.modes).toBe(true);
    expect(r.frequency_response).toEqual({ points: 500 });
    expect(r.time_response).toEqual({ kind: 'step', input: 'T_engine', t_end: 5 });
    expect(r.shift).toBeNull();
  });

  it('the chosen input (one that is gone: the first), impulse', () => {
    const doc = paper();
    const options: AnalysisOptions = { ...DEFAULT_ANALYSIS_OPTIONS, timeKind: 'impulse', timeInput: 'T_wheel_L', timeEnd: 2 };
    expect(analysisRequest(doc, options).time_response).toEqual({ kind: 'impulse', input: 'T_wheel_L', t_end: 2 });
    expect(analysisRequest(doc, { ...options, timeInput: 'gone' }).time_response?.input).toBe('T_engine');
    // a slipping clutch's torque is an input too
    const eight = eightSpeed();
    expect(analysisRequest(eight, { ...options, timeInput: 'clutch_D' }).time_response?.input).toBe('clutch_D');
    expect(analysisRequest(eight, { ...options, timeInput: 'ring1' }).time_response?.input).toBe('T_engine');
  });

  it('a shift: the table modes by name, the drawing as its clutches, the drive input spinning', () => {
    const doc = eightSpeed();
    const shift = defaultShift(doc);
    expect(shift.rows).toEqual([
      { time: 0, mode: '1' },
      { time: 0.5, mode: '2' },
    ]);
    const r = analysisRequest(doc, {
      ...DEFAULT_ANALYSIS_OPTIONS,
      shift: { ...shift, rows: [...shift.rows, { time: 0.8, mode: null }], inputs: { T_engine: 50, gone: 3, T_load: 0 } },
    });
    const engaged = doc.components.filter((c) => c.type === 'clutch' && c.engaged).map((c) => c.id);
    expect(r.shift).toEqual({
      sequence: [
        { time: 0, mode: '1' },
        { time: 0.5, mode: '2' },
        { time: 0.8, engaged },
      ],
      inputs: { T_engine: { kind: 'constant', value: 50 } },
      t_end: 1,
      initial_state: { input: 100 },
    });
    // without a table: the drawing only
    expect(defaultShift(paper()).rows).toEqual([{ time: 0, mode: null }]);
  });

  it('settings that cannot be sent', () => {
    const shift = defaultShift(eightSpeed());
    expect(optionsProblem(DEFAULT_ANALYSIS_OPTIONS)).toBeNull();
    expect(optionsProblem({ ...DEFAULT_ANALYSIS_OPTIONS, timeEnd: 0 })).toMatch(/above 0/);
    expect(optionsProblem({ ...DEFAULT_ANALYSIS_OPTIONS, shift })).toBeNull();
    expect(optionsProblem({ ...DEFAULT_ANALYSIS_OPTIONS, shift: { ...shift, tEnd: 0.5 } })).toMatch(/ends before/);
    const back = { ...shift, rows: [{ time: 0.5, mode: '1' }, { time: 0.2, mode: '2' }] };
    expect(optionsProblem({ ...DEFAULT_ANALYSIS_OPTIONS, shift: back })).toMatch(/increase/);
    expect(optionsProblem({ ...DEFAULT_ANALYSIS_OPTIONS, shift: { ...shift, rows: [] } })).toMatch(/at least one/);
  });

  it('keys: the model (not its layout) and the settings; the shift table only with a shift or its gears', () => {
    const doc = eightSpeed();
    const k = analysisKeys(doc, DEFAULT_ANALYSIS_OPTIONS);
    const moved = { ...doc, layout: { input: { x: 1, y: 2 } } };
    expect(analysisKeys(moved, DEFAULT_ANALYSIS_OPTIONS)).toEqual(k);
    const renamed = { ...doc, shift_table: { ...doc.shift_table, modes: [] } };
    // the modes per gear are of the table's gears: a changed table is a changed request
    expect(analysisKeys(renamed, DEFAULT_ANALYSIS_OPTIONS).settings).not.toBe(k.settings);
    const input = { ...doc, shift_table: { ...doc.shift_table, modes: doc.shift_table?.modes ?? [], input: 'sun12' } };
    expect(analysisKeys(input, DEFAULT_ANALYSIS_OPTIONS).settings).not.toBe(k.settings);
    // without gears in the table, only a shift makes the table count
    const bare = { ...renamed, shift_table: { ...renamed.shift_table, output: 'ring1' } };
    expect(analysisKeys(bare, DEFAULT_ANALYSIS_OPTIONS).settings).toBe(analysisKeys(renamed, DEFAULT_ANALYSIS_OPTIONS).settings);
    const shift = { ...DEFAULT_ANALYSIS_OPTIONS, shift: defaultShift(doc) };
    expect(analysisKeys(renamed, shift).settings).not.toBe(analysisKeys(doc, shift).settings);
    expect(analysisKeys(doc, { ...DEFAULT_ANALYSIS_OPTIONS, timeEnd: 3 }).settings).not.toBe(k.settings);
  });
});

describe('modes', () => {
  it('rows: kind, frequency, damping, dominant shafts', () => {
    const answer = fakeAnalysisAnswer(analysisRequest(paper(), DEFAULT_ANALYSIS_OPTIONS));
    const rows = modeRows(answer.modes ?? []);
    expect(rows.map((r) => [r.kind, r.frequency, r.damping, r.dominant])).toEqual([
      ['rigid', '0', '—', ['w1', 'w2', 'w3', 'w4', 'w5']],
      ['oscillating', '10', '0.05', ['fs']],
    ]);
    expect(rows[1]?.detail).toMatch(/damped frequency 9\.987 Hz, λ = -3\.142 \+ 62\.75i 1\/s, time constant 0\.3183 s/);
  });

  it('the marks of a shape: |shape| scaled to 1 at most, phase in [0, 2π)', () => {
    const marks = modeMarks(mode({ fs: { re: 1, im: 0 }, w1: { re: -0.5, im: 0 }, w2: { re: 0, im: 0.25 }, w3: { re: 0, im: 0 } }));
    expect(marks.fs).toEqual({ amplitude: 1, phase: 0, dominant: true });
    expect(marks.w1?.amplitude).toBeCloseTo(0.5);
    expect(marks.w1?.phase).toBeCloseTo(Math.PI);
    expect(marks.w2?.phase).toBeCloseTo(Math.PI / 2);
    expect(marks.w3).toEqual({ amplitude: 0, phase: 0, dominant: false });
    expect(modeMarks(mode({ a: { re: 0, im: -2 } })).a?.phase).toBeCloseTo((3 * Math.PI) / 2);
    // a shape not normalized by the service: the largest is 1 here
    expect(modeMarks(mode({ a: { re: 4, im: 0 }, b: { re: 2, im: 0 } })).b?.amplitude).toBeCloseTo(0.5);
    // speeds and torsions each scaled to their own largest (different units)
    const mixed = modeMarks(mode({ w1: { re: 1, im: 0 }, w2: { re: -0.5, im: 0 }, fs: { re: 0, im: 0.006 } }), {
      w1: 'speed',
      w2: 'speed',
      fs: 'torsion',
    });
    expect([mixed.w1?.amplitude, mixed.w2?.amplitude, mixed.fs?.amplitude]).toEqual([1, 0.5, 1]);
  });

  it('the animation: Re(shape e^{iωt}) at a 2 s period, the CSS delay from the phase', () => {
    expect(MODE_PERIOD_S).toBe(2);
    expect(animationDelay({ phase: 0 })).toBe(0);
    expect(animationDelay({ phase: Math.PI })).toBeCloseTo(-1);
    expect(animationDelay({ phase: Math.PI / 2 })).toBeCloseTo(-0.5);
    expect(modeMarkVariables({ amplitude: 0.5 })).toEqual({ '--gs-amp': '0.500', '--gs-mode-period': '2s' });
  });

  it('the stylesheet takes the period from --gs-mode-period (no second constant to keep in step)', () => {
    const css = readFileSync(new URL('../styles/analysis.css', import.meta.url), 'utf8');
    const animations = [...css.matchAll(/\.gs-mode-mark--animate[^{]*\{([^}]*)\}/g)]
      .map((m) => m[1] ?? '')
      .filter((rule) => /gs-mode-(swing|pulse)/.test(rule));
    expect(animations).toHaveLength(2);
    for (const rule of animations) {
      expect(rule).toMatch(/animation:[^;]*calc\(var\(--gs-mode-period\) \/ 2\)[^;]*alternate/);
      expect(rule).not.toMatch(/\d+(\.\d+)?m?s\b/);
    }
  });
});

describe('plots', () => {
  const answer = fakeAnalysisAnswer(analysisRequest(eightSpeed(), { ...DEFAULT_ANALYSIS_OPTIONS, shift: defaultShift(eightSpeed()) }));

  it('Bode: a curve per pair, log frequency, resonances marked', () => {
    const fr = answer.frequency_response;
    if (!fr) throw new Error('no frequency response');
    const [mag, phase] = bodePlots(fr);
    expect(mag.logX).toBe(true);
    expect(mag.series.map((s) => s.label)).toEqual(['T_engine → n_in', 'T_engine → n_out', 'T_load → n_in', 'T_load → n_out']);
    expect(new Set(mag.series.map((s) => s.stroke)).size).toBe(4);
    expect(mag.yUnit).toBe('dB');
    expect(phase.yUnit).toBe('deg');
    expect(phase.y[0]).toEqual([-90, -135, -270]);
    expect(mag.markers).toEqual([{ x: 10, label: '10 Hz' }]);
    expect(alignedData(mag)).toEqual([[1, 10, 100], [0, 20, -40], [0, 20, -40], [0, 20, -40], [0, 20, -40]]);
    // a long chain's hundred resonances: only the lowest are marked
    const many = bodePlots({ ...fr, resonances_hz: Array.from({ length: 100 }, (_, i) => i + 1) })[0];
    expect(many.markers.map((m) => m.x)).toEqual([1, 2, 3, 4, 5, 6]);
  });

  it('the time response: the outputs against time, units from their kind', () => {
    const tr = answer.time_response;
    if (!tr) throw new Error('no time response');
    const spec = timePlot(tr, answer);
    expect(spec.title).toBe('Step response to T_engine');
    expect(spec.series.map((s) => [s.label, s.unit])).toEqual([
      ['n_in', 'rad/s'],
      ['n_out', 'rad/s'],
    ]);
    expect(spec.yUnit).toBe('rad/s');
    expect(spec.id).toBe('step-response');
  });

  it('the shift: speeds only, a marker per event', () => {
    const shift = answer.shift;
    if (!shift) throw new Error('no shift');
    const spec = shiftPlot(shift, answer);
    const speeds = answer.states.filter((s) => s.kind === 'speed').map((s) => s.id);
    expect(spec.series.map((s) => s.label)).toEqual(speeds);
    expect(spec.markers).toEqual([{ x: 0.5, label: '1 → 2' }]);
  });

  it('CSV: x then a column per series, names and units in the header, gaps empty', () => {
    const spec = {
      id: 'bode-magnitude',
      title: 't',
      xLabel: 'Frequency',
      xUnit: 'Hz',
      logX: true,
      yLabel: 'Magnitude',
      yUnit: 'dB',
      x: [1, 10],
      series: [
        { label: 'a → b', unit: 'dB', stroke: '#000' },
        { label: 'with, comma "q"', unit: '', stroke: '#000' },
      ],
      y: [
        [1.5, null],
        [-2, 3],
      ],
      markers: [],
    };
    expect(csvText(spec)).toBe('Frequency (Hz),a → b (dB),"with, comma ""q"""\n1,1.5,-2\n10,,3\n');
    expect(plotFileName('Paper Fig. 3', spec, 'png')).toBe('paper_fig_3-bode-magnitude.png');
    expect(plotFileName(undefined, spec, 'csv')).toBe('drivetrain-bode-magnitude.csv');
  });

  it('numbers', () => {
    expect(formatNumber(null)).toBe('—');
    expect(formatNumber(0)).toBe('0');
    expect(formatNumber(12.3456)).toBe('12.35');
    expect(formatNumber(1.5e-5)).toBe('1.500e-5');
    expect(formatNumber(2.5e7)).toBe('2.500e7');
  });
});
