// Coinciding curves and the unit of a Bode magnitude (issue 18).
import { describe, expect, it } from 'vitest';
import { DEFAULT_ANALYSIS_OPTIONS, analysisRequest, bodePlots, modeRows } from './analysis';
import { coincidingDash, coincidingSeries, magnitudeUnit, pairRatioUnits, ratioUnit, seriesLooks } from './plots';
import { fakeAnalysisAnswer } from '../store/testing';
import { example } from './testing';
import type { AnalysisMode } from './types';

describe('coinciding series', () => {
  it('equal within the tolerance at every point: pointing to the first of their group', () => {
    const a = [0, -20, -40, -60];
    const b = [0, -20.01, -40, -60]; // 0.01 dB off on a 60 dB range: 1.7e-4 of it
    const c = [0, -20, -41, -60]; // 1 dB off at one point
    const d = [0, -20, -40, -60];
    expect(coincidingSeries([a, b, c, d])).toEqual([null, 0, null, 0]);
    // a tighter tolerance tells b from a
    expect(coincidingSeries([a, b, c, d], { relative: 1e-6 })).toEqual([null, null, null, 0]);
  });

  it('gaps must be alike, a series without any value coincides with nothing, lengths must agree', () => {
    expect(coincidingSeries([[1, null, 3], [1, null, 3], [1, 2, 3]])).toEqual([null, 0, null]);
    expect(coincidingSeries([[null, null], [null, null]])).toEqual([null, null]);
    expect(coincidingSeries([[1, Number.NaN], [1, 5]])).toEqual([null, null]);
    expect(coincidingSeries([[1, 2], [1, 2, 3]])).toEqual([null, null]);
    // constant curves (no range): the absolute tolerance, or a fraction of their size
    expect(coincidingSeries([[-90, -90], [-90, -90], [90, 90]])).toEqual([null, 0, null]);
  });

  it('the legend says which curve a curve is drawn over, each further one of a group in another dash', () => {
    const looks = seriesLooks(
      [{ label: 'T → a' }, { label: 'T → b' }, { label: 'T → c' }, { label: 'U → a', legend: 'U → a (dB re 1 rad/(N·m))' }],
      [
        [1, 2],
        [1, 2],
        [1, 2],
        [3, 4],
      ],
    );
    expect(looks).toEqual([
      { legend: 'T → a', dash: null },
      { legend: 'T → b = T → a', dash: coincidingDash(1) },
      { legend: 'T → c = T → a', dash: coincidingDash(2) },
      { legend: 'U → a (dB re 1 rad/(N·m))', dash: null },
    ]);
    expect(coincidingDash(1)).not.toEqual(coincidingDash(2));
  });
});

describe('the unit of a Bode magnitude', () => {
  it('dB re 1 of output unit / input unit', () => {
    expect(ratioUnit('rad/s', 'N·m')).toBe('(rad/s)/(N·m)');
    expect(ratioUnit('rad', 'N·m')).toBe('rad/(N·m)');
    expect(ratioUnit('N·m', 'N·m')).toBe('1');
    expect(ratioUnit('', 'N·m')).toBe('');
    expect(magnitudeUnit('(rad/s)/(N·m)')).toBe('dB re 1 (rad/s)/(N·m)');
    expect(magnitudeUnit('1')).toBe('dB re 1');
    expect(magnitudeUnit('')).toBe('dB');
    const signals = {
      inputs: [
        { id: 'T', kind: 'torque' },
        { id: 'K', kind: 'clutch' },
      ],
      outputs: [
        { id: 'n', kind: 'speed' },
        { id: 'phi', kind: 'torsion' },
      ],
    };
    expect(
      pairRatioUnits(
        [
          { input: 'T', output: 'n' },
          { input: 'K', output: 'phi' },
          { input: 'X', output: 'n' },
        ],
        signals,
      ),
    ).toEqual(['(rad/s)/(N·m)', 'rad/(N·m)', '']);
  });

  it("on the axis when every pair has it, else in each curve's legend; the CSV header keeps it", () => {
    const answer = fakeAnalysisAnswer(analysisRequest(example('paper_fig3'), DEFAULT_ANALYSIS_OPTIONS));
    const fr = answer.frequency_response;
    if (!fr) throw new Error('no frequency response');
    const [mag, phase] = bodePlots(fr, answer);
    expect(mag.yUnit).toBe('dB re 1 (rad/s)/(N·m)');
    expect(mag.series.every((s) => s.unit === 'dB re 1 (rad/s)/(N·m)' && s.legend === undefined)).toBe(true);
    expect(phase.yUnit).toBe('deg');
    // a torsion sensor among the speed sensors: the units differ, each legend entry says its own
    const mixed = { ...answer, outputs: answer.outputs.map((o, i) => (i === 0 ? { ...o, kind: 'torsion' as const } : o)) };
    const [mixedMag] = bodePlots(fr, mixed);
    expect(mixedMag.yUnit).toBe('dB');
    const first = mixedMag.series.find((s) => s.label.endsWith(`→ ${answer.outputs[0]?.id ?? ''}`));
    expect(first?.legend).toBe(`${first?.label ?? ''} (dB re 1 rad/(N·m))`);
    expect(first?.unit).toBe('dB re 1 rad/(N·m)');
    // without the answer's signals: plain dB, as before
    expect(bodePlots(fr)[0].yUnit).toBe('dB');
  });
});

describe('the mode table', () => {
  const base: AnalysisMode = {
    kind: 'real',
    eigenvalue: { re: -0.0125, im: 0 },
    frequency_hz: 0.00199,
    damped_frequency_hz: 0,
    damping_ratio: 1,
    time_constant_s: 80,
    shape: {},
    dominant: ['w1'],
  };
  it('a real mode has a time constant, no frequency; an oscillating mode both; a rigid one neither', () => {
    const rows = modeRows([
      base,
      { ...base, kind: 'oscillating', eigenvalue: { re: -3.142, im: 50.4 }, frequency_hz: 8.038, damped_frequency_hz: 8.02, damping_ratio: 0.0622, time_constant_s: 0.3183 },
      { ...base, kind: 'rigid', eigenvalue: { re: 0, im: 0 }, frequency_hz: 0, damping_ratio: null, time_constant_s: null },
    ]);
    expect(rows.map((r) => [r.kind, r.frequency, r.timeConstant, r.summary])).toEqual([
      ['real', '—', '80', 'τ = 80 s'],
      ['oscillating', '8.038', '0.3183', '8.038 Hz'],
      ['rigid', '0', '—', 'rigid'],
    ]);
  });
});
