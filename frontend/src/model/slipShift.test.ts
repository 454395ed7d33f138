import { describe, expect, it } from 'vitest';
import { analysisRequest, DEFAULT_ANALYSIS_OPTIONS, defaultShift, requestProblem, settingsKey, type ShiftOptions } from './analysis';
import { slipFigures, slipPlots } from './slipPlots';
import {
  clutchTorque,
  defaultSlip,
  engineShaft,
  parsePairs,
  shiftElements,
  slipProblem,
  slipShiftRequest,
  slipText,
  type SlipOptions,
} from './slipShift';
import { example } from './testing';
import type { ShiftSimulation, SlipResult } from './types';

const drivetrain = () => example('eight_speed_drivetrain');
const gearbox = () => example('eight_speed_automatic');

function slipShift(doc = drivetrain(), patch: Partial<SlipOptions> = {}): ShiftOptions & { slip: SlipOptions } {
  return { ...defaultShift(doc), tEnd: 2, initialSpeed: 200, inputs: { T_engine: 150 }, slip: { ...defaultSlip(doc), ...patch } };
}

describe('the slip-phase shift settings', () => {
  it('start from the first two gears, the elements from the shift table, the prop shaft as the output', () => {
    const slip = defaultSlip(drivetrain());
    expect([slip.from, slip.to, slip.profile, slip.output]).toEqual(['1', '2', 'ramp', 'prop_shaft']);
    expect(shiftElements(drivetrain(), '1', '2')).toEqual({ oncoming: ['clutch_E'], offgoing: ['clutch_C'] });
    expect(shiftElements(drivetrain(), '2', '1')).toEqual({ oncoming: ['clutch_C'], offgoing: ['clutch_E'] });
    // the rigid gearbox has no flexible shaft at its output: the service's default (the table's output shaft)
    expect(defaultSlip(gearbox()).output).toBeNull();
    // the engine speed is read where the engine torque acts
    expect(engineShaft(drivetrain(), slip)).toBe('engine');
    expect(engineShaft(gearbox(), defaultSlip(gearbox()))).toBe('input');
  });

  it('build the request: the slip, the inputs, the initial engine speed, no sequence', () => {
    const shift = slipShift();
    const body = analysisRequest(drivetrain(), { ...DEFAULT_ANALYSIS_OPTIONS, shift });
    expect(body.shift).toEqual({
      slip: {
        from: '1',
        to: '2',
        start: 0.5,
        clutch_torque: { kind: 'ramp', initial: 50, final: 300, duration: 0.2 },
        output: 'prop_shaft',
        engine: 'engine',
        uniform_start: true,
      },
      inputs: { T_engine: { kind: 'constant', value: 150 } },
      t_end: 2,
      points: 2000,
      initial_state: { engine: 200 },
    });
    // an engine torque table replaces its constant; the other profiles
    const table = slipShiftRequest(drivetrain(), slipShift(drivetrain(), { engineTable: '0 150\n0.6 150\n0.7 50' }));
    expect(table.inputs?.T_engine).toEqual({ kind: 'table', points: [[0, 150], [0.6, 150], [0.7, 50]] });
    expect(clutchTorque({ ...defaultSlip(gearbox()), profile: 'fill' })).toEqual({ kind: 'fill', max: 300, delay: 0.02, time_constant: 0.05 });
    expect(clutchTorque({ ...defaultSlip(gearbox()), profile: 'table' })).toEqual({ kind: 'table', points: [[0, 0], [0.1, 150], [0.3, 300]] });
    expect(clutchTorque({ ...defaultSlip(gearbox()), profile: 'constant', value: 80 })).toEqual({ kind: 'constant', value: 80 });
  });

  it('say what is wrong before a request is sent', () => {
    const doc = drivetrain();
    const problem = (patch: Partial<SlipOptions>, tEnd = 2) =>
      requestProblem(doc, { ...DEFAULT_ANALYSIS_OPTIONS, shift: { ...slipShift(doc, patch), tEnd } });
    expect(problem({})).toBeNull();
    expect(problem({ to: '4' })).toBe('From 1 to 4 engages clutch_D, clutch_E: a shift with its slip phase engages exactly one.');
    expect(problem({ to: '1' })).toBe('From 1 to 1 engages no element: a shift with its slip phase engages exactly one.');
    expect(problem({ start: 0 })).toBe('The shift must start after 0 s.');
    expect(problem({}, 0.4)).toBe('The shift must start before its end.');
    expect(problem({ final: -1 })).toBe("The clutch torque's final value cannot be negative.");
    expect(problem({ profile: 'table', table: '0 0\n0.2 10\n0.1 5' })).toBe('The times of the clutch torque table must increase (0.1 s after 0.2 s).');
    expect(problem({ profile: 'table', table: '0 -5' })).toBe('The clutch torque table cannot have a negative torque.');
    expect(problem({ engineTable: 'soon 100' })).toContain('write a time and a value per line');
    expect(slipProblem({ components: [], shift_table: undefined }, slipShift())).toBe(
      'A shift with its slip phase needs a shift table (its gears).',
    );
    // the settings' key is made even of settings that cannot be sent
    expect(() => settingsKey(doc, { ...DEFAULT_ANALYSIS_OPTIONS, shift: slipShift(doc, { duration: 0 }) })).not.toThrow();
  });

  it('read pairs of numbers', () => {
    expect(parsePairs('0 0, 0.1 100; 0.2 50', 't')).toEqual([[0, 0], [0.1, 100], [0.2, 50]]);
    expect(parsePairs('  ', 'table')).toBe('The table needs at least one "time value" pair.');
    expect(slipText(defaultSlip(drivetrain()))).toBe('slip shift 1 → 2 at 0.5 s, clutch torque ramp 50 → 300 N·m in 0.2 s');
  });
});

function answer(lock: number | null): ShiftSimulation {
  const t = [0, 0.5, 0.5, 0.8, 0.8, 1];
  const series = (values: number[]) => values;
  const slip: SlipResult = {
    from: '1',
    to: '2',
    from_engaged: ['a', 'c'],
    to_engaged: ['a', 'e'],
    oncoming: 'e',
    offgoing: 'c',
    start: 0.5,
    locked: lock !== null,
    lock_time: lock,
    time_to_lock: lock === null ? null : lock - 0.5,
    slip_direction: -1,
    output: 'prop',
    engine: 'engine',
    clutch_torque_nm: series([0, 0, 50, 110, 110, 110]),
    element_torque_nm: series([0, 0, 50, 110, 90, 90]),
    offgoing_torque_nm: series([-40, -40, 0, 0, 0, 0]),
    slip_speed_rad_s: series([-60, -60, -60, 0, 0, 0]),
    output_torque_nm: series([480, 480, 470, 600, 600, 500]),
    engine_speed_rad_s: series([200, 220, 220, 180, 180, 185]),
    clutch_power_w: series([0, 0, 3000, 0, 0, 0]),
    clutch_energy_j: series([0, 0, 0, 400, 400, 400]),
    input_torques_nm: { T_engine: series([150, 150, 150, 150, 150, 150]) },
    dissipated_energy_j: 400,
    lock_energy_jump_j: 0,
    output_torque: {
      before_nm: 480,
      at_start_after_nm: 480,
      min_nm: 120,
      max_nm: 600,
      at_lock_before_nm: 600,
      at_lock_after_nm: 600,
      max_rate_nm_s: 5000,
    },
    energy_balance: {
      initial_j: 1000,
      final_j: 2000,
      input_work_j: { T_engine: 1500 },
      damping_j: 100,
      clutch_j: 400,
      engagement_j: 0,
      residual_j: 1e-9,
      relative_residual: 5e-13,
    },
  };
  return { t, outputs: {}, states: {}, segments: [], events: [], slip };
}

function slipOf(lock: number | null): SlipResult {
  const slip = answer(lock).slip;
  if (!slip) throw new Error('a slip-phase answer has its slip');
  return slip;
}

describe('the slip-phase shift plots', () => {
  it('torques, speeds and the energy against time, marked at the start and the lock', () => {
    const [torques, speeds, energy] = slipPlots(answer(0.8));
    expect(torques?.series.map((s) => s.label)).toEqual(['output torque (prop)', 'clutch torque T_c (e)', 'T_engine']);
    expect(torques?.y[0]).toEqual([480, 480, 470, 600, 600, 500]);
    expect(torques?.yUnit).toBe('N·m');
    expect(speeds?.series.map((s) => s.label)).toEqual(['engine speed (engine)', 'slip speed (e)']);
    expect(energy?.y).toEqual([[0, 0, 0, 400, 400, 400]]);
    expect(torques?.markers).toEqual([
      { x: 0.5, label: 'shift 1 → 2' },
      { x: 0.8, label: 'e locks' },
    ]);
    expect(slipPlots(answer(null))[0]?.markers).toHaveLength(1);
    expect(slipPlots({ ...answer(0.8), slip: null })).toEqual([]);
  });

  it('the figures of the shift', () => {
    const figures = Object.fromEntries(slipFigures(slipOf(0.8)).map((f) => [f.id, f.value]));
    expect(figures).toMatchObject({
      elements: '+e −c',
      'time-to-lock': '0.3 s',
      dissipated: '400 J',
      'torque-before': '480 N·m',
      'torque-hole': '120 N·m',
      jerk: '5000 N·m/s',
    });
    expect(slipFigures(slipOf(null)).find((f) => f.id === 'time-to-lock')?.value).toBe('not locked');
  });
});
