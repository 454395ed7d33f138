import { describe, expect, it } from 'vitest';
import { fakeGear } from '../store/testing';
import { documentToGraph, graphToDocument, modelKey, parseDocument } from './document';
import {
  addGear,
  cellName,
  cleanShiftTable,
  drawingEngagement,
  driveKey,
  formatQuantity,
  foundRows,
  gearDetails,
  gearOrder,
  gearsKey,
  keepGears,
  nextGearName,
  normalizeTable,
  removeGear,
  renameGear,
  renameInShiftTable,
  rigidShafts,
  sameEngagement,
  setEnds,
  shiftElements,
  statusText,
  tableRows,
  toggleElement,
  toggleShaft,
  uniqueName,
  validationKey,
  withEngagement,
} from './shiftTable';
import { example } from './testing';
import type { DraftDocument, GearResult, ShiftTable, ShiftTableAnswer } from './types';

const TABLE: ShiftTable = {
  input: 'input',
  output: 'output',
  modes: [
    { name: '1', engaged: ['brake_A', 'brake_B', 'clutch_C'] },
    { name: '2', engaged: ['brake_A', 'brake_B', 'clutch_E'] },
  ],
};

function eightSpeed(table: ShiftTable | null = TABLE): DraftDocument {
  const doc = example('eight_speed_automatic');
  if (table) doc.shift_table = table;
  else delete doc.shift_table;
  return doc;
}

const q = (value: number | null, exact: string | null = null, symbolic: string | null = null) => ({ exact, value, symbolic, latex: null });

function answer(): ShiftTableAnswer {
  return {
    input: 'input',
    output: 'output',
    shift_elements: ['brake_A', 'brake_B', 'clutch_C', 'clutch_D', 'clutch_E'],
    shafts: ['input', 'output'],
    gears: [
      { ...fakeGear('1', ['brake_A', 'brake_B', 'clutch_C'], null), status: 'gear', dof: 1, ratio: q(108 / 23, '108/23') },
      { ...fakeGear('2', ['clutch_E', 'brake_A', 'brake_B'], null), status: 'gear', dof: 1, ratio: q(3.1429, '22/7') },
    ],
    steps: [{ from: '1', to: '2', step: q(1.494, '1.494'), released: ['clutch_C'], applied: ['clutch_E'], single_element: true }],
    spread: q(7.0, '7'),
    warnings: [],
  };
}

describe('shift table: editing', () => {
  it('lists the clutches as shift elements and the rigid shafts', () => {
    const doc = eightSpeed();
    expect(shiftElements(doc.components).map((e) => e.id)).toEqual(['brake_A', 'brake_B', 'clutch_C', 'clutch_D', 'clutch_E']);
    expect(shiftElements(doc.components)[0]).toEqual({ id: 'brake_A', title: 'Brake A (suns 1 and 2)', label: 'Brake A (suns 1 and 2)' });
    expect(shiftElements([{ id: 'k', type: 'clutch', engaged: false }])).toEqual([{ id: 'k', title: 'k' }]);
    expect(rigidShafts(doc.components).map((s) => s.id)).toContain('output');
    expect(rigidShafts(doc.components).map((s) => s.id)).not.toContain('PS1');
  });

  it('adds, names, toggles and removes gears', () => {
    let t = addGear(undefined);
    expect(t).toEqual({ modes: [{ name: '1', engaged: [] }] });
    t = addGear(t);
    expect(t.modes.map((m) => m.name)).toEqual(['1', '2']);
    const renamed = renameGear(t, 0, 'R');
    expect(renamed.ok).toBe(true);
    if (!renamed.ok) return;
    t = renamed.table;
    expect(nextGearName(t)).toBe('1');
    expect(renameGear(t, 1, 'R')).toEqual({ ok: false, message: 'Another gear is called "R".' });
    expect(renameGear(t, 1, ' ')).toMatchObject({ ok: false });
    expect(renameGear(t, 1, 'x'.repeat(41))).toMatchObject({ ok: false });
    const order = ['a', 'b', 'c'];
    t = toggleElement(t, 1, 'c', order);
    t = toggleElement(t, 1, 'a', order);
    expect(t.modes[1]?.engaged).toEqual(['a', 'c']);
    t = toggleElement(t, 1, 'c', order);
    expect(t.modes[1]?.engaged).toEqual(['a']);
    t = toggleElement(t, 5, 'c', order);
    expect(t.modes).toHaveLength(2);
    const removed = removeGear(t, 0);
    expect(removed?.modes.map((m) => m.name)).toEqual(['2']);
    // a table with nothing left in it is no table
    expect(removed && removeGear(removed, 0)).toBeUndefined();
  });

  it('sets and clears the input and output (keys in the schema order)', () => {
    const t = setEnds(undefined, { output: 'out' });
    expect(t).toEqual({ output: 'out', modes: [] });
    const both = setEnds(t, { input: 'in' });
    expect(Object.keys(both ?? {})).toEqual(['input', 'output', 'modes']);
    expect(setEnds(both, { input: undefined, output: undefined })).toBeUndefined();
    expect(normalizeTable({ modes: [], shafts: ['mg1'] })).toEqual({ modes: [], shafts: ['mg1'] });
  });

  it('unique names for kept gears', () => {
    expect(uniqueName('1', new Set(['1']))).toBe('1 (2)');
    expect(uniqueName('1', new Set(['1', '1 (2)']))).toBe('1 (3)');
    expect(uniqueName('', new Set())).toBe('gear');
    expect(uniqueName('x'.repeat(40), new Set(['x'.repeat(40)]))).toHaveLength(40);
  });

  it('keeps found gears whose engagement the table does not have', () => {
    const t = keepGears(TABLE, [
      { name: 'A+B+C', engaged: ['clutch_C', 'brake_A', 'brake_B'] },
      { name: '1', engaged: ['brake_A', 'clutch_D'] },
    ]);
    expect(t?.modes.map((m) => m.name)).toEqual(['1', '2', '1 (2)']);
    expect(keepGears(TABLE, [{ name: 'x', engaged: ['brake_B', 'brake_A', 'clutch_E'] }])).toBe(TABLE);
    expect(keepGears(undefined, [])).toBeUndefined();
  });

  it('applies a gear to the drawing: every clutch engaged exactly when the gear has it', () => {
    const doc = eightSpeed();
    const out = withEngagement(doc.components, ['clutch_D', 'clutch_E', 'brake_A']);
    expect(drawingEngagement(out)).toEqual(['brake_A', 'clutch_D', 'clutch_E']);
    // untouched components are the same objects
    expect(out[0]).toBe(doc.components[0]);
    expect(out.find((c) => c.id === 'brake_A')).toBe(doc.components.find((c) => c.id === 'brake_A'));
    expect(drawingEngagement(doc.components)).toEqual(['brake_A', 'brake_B', 'clutch_C']);
    expect(sameEngagement(['a', 'b'], ['b', 'a'])).toBe(true);
    expect(sameEngagement(['a'], ['a', 'b'])).toBe(false);
  });

  it('drops dangling ids after a delete, renames ids after a rename', () => {
    const ids = new Set(['input', 'brake_A', 'brake_B', 'clutch_E']);
    expect(cleanShiftTable(TABLE, ids)).toEqual({
      input: 'input',
      modes: [
        { name: '1', engaged: ['brake_A', 'brake_B'] },
        { name: '2', engaged: ['brake_A', 'brake_B', 'clutch_E'] },
      ],
    });
    const all = new Set(['input', 'output', 'brake_A', 'brake_B', 'clutch_C', 'clutch_E']);
    expect(cleanShiftTable(TABLE, all)).toBe(TABLE);
    expect(cleanShiftTable({ modes: [], shafts: ['mg1', 'mg2'] }, new Set(['mg2']))).toEqual({ shafts: ['mg2'], modes: [] });
    expect(cleanShiftTable({ input: 'gone', modes: [] }, new Set())).toBeUndefined();
    expect(cleanShiftTable(undefined, ids)).toBeUndefined();

    const renamed = renameInShiftTable({ ...TABLE, shafts: ['brake_A'] }, 'brake_A', 'A');
    expect(renamed?.modes.map((m) => m.engaged)).toEqual([
      ['A', 'brake_B', 'clutch_C'],
      ['A', 'brake_B', 'clutch_E'],
    ]);
    expect(renamed?.shafts).toEqual(['A']);
    expect(renameInShiftTable(TABLE, 'input', 'turbine')?.input).toBe('turbine');
    expect(renameInShiftTable(TABLE, 'nothing', 'x')).toBe(TABLE);
  });
});

describe('shift table: in the document', () => {
  it('goes through the graph and back, in the schema key order', () => {
    const doc = eightSpeed();
    const graph = documentToGraph(doc);
    expect(graph.meta.shiftTable).toEqual(TABLE);
    const back = graphToDocument(graph.nodes, graph.meta);
    expect(back.shift_table).toEqual(TABLE);
    expect(Object.keys(back)).toEqual(['schema_version', 'name', 'description', 'components', 'state_priority', 'shift_table', 'layout']);
  });

  it('is read from a file, and refused when it has not the basic shape', () => {
    const parsed = parseDocument(eightSpeed());
    expect(parsed.ok && parsed.doc.shift_table).toEqual(TABLE);
    expect(parsed.ok && Object.keys(parsed.doc).indexOf('shift_table')).toBe(5);
    for (const bad of [[], { modes: {} }, { modes: [{ name: 1, engaged: [] }] }, { input: 3, modes: [] }, { modes: [], shafts: [1] }]) {
      const result = parseDocument({ ...eightSpeed(null), shift_table: bad });
      expect(result.ok).toBe(false);
    }
  });

  it('is model-neutral: the model key ignores it, the validation key does not', () => {
    const without = eightSpeed(null);
    const withTable = eightSpeed();
    expect(modelKey(withTable)).toBe(modelKey(without));
    expect(validationKey(withTable)).not.toBe(validationKey(without));
    expect(validationKey(without)).toBe(modelKey(without));
  });

  it("the analysis' keys: applying a gear keeps the drive, the table's gears have their own key", () => {
    const doc = eightSpeed();
    const applied = { ...doc, components: withEngagement(doc.components, ['clutch_D']) };
    expect(modelKey(applied)).not.toBe(modelKey(doc));
    expect(driveKey(applied)).toBe(driveKey(doc));
    expect(driveKey({ ...doc, shift_table: { ...TABLE, output: 'carrier3' } })).not.toBe(driveKey(doc));
    const teeth = structuredClone(doc);
    const ps1 = teeth.components.find((c) => c.id === 'PS1');
    if (ps1?.type === 'planetary_gear') ps1.teeth_ring = 100;
    expect(driveKey(teeth)).not.toBe(driveKey(doc));
    expect(gearsKey({ ...doc, shift_table: addGear(TABLE) })).not.toBe(gearsKey(doc));
  });
});

describe('shift table: rows from an answer', () => {
  it('formats ratios with 4 decimals, the exact value in the title', () => {
    expect(formatQuantity(q(108 / 23, '108/23'))).toEqual({ text: '4.6957', title: `exactly 108/23; ≈ ${String(108 / 23)}` });
    expect(formatQuantity(q(-3.2968, '-1744/529')).text).toBe('-3.2968');
    expect(formatQuantity(q(null, null, 'R_1/S_1 + 1')).text).toBe('R_1/S_1 + 1');
    expect(formatQuantity(q(null, null, 'x'.repeat(40))).text).toHaveLength(24);
    expect(formatQuantity(null)).toEqual({ text: '—', title: '' });
    expect(formatQuantity(q(1.5), 2).text).toBe('1.50');
  });

  it('rows of the table: ratio, step to the next gear, DOF, status', () => {
    const rows = tableRows(TABLE, answer());
    expect(rows.map((r) => r.ratio.text)).toEqual(['4.6957', '3.1429']);
    expect(rows[0]?.step.text).toBe('1.49');
    expect(rows[0]?.step.title).toMatch(/^1 → 2: releases clutch_C, applies clutch_E; a single-element shift/);
    expect(rows[1]?.step.text).toBe('—');
    expect(rows.map((r) => [r.dof, r.status.text])).toEqual([
      ['1', 'gear'],
      ['1', 'gear'],
    ]);
    // a new row of an engagement the answer knows under another name: its ratio, no step
    const renamed = tableRows({ modes: [{ name: 'first', engaged: ['clutch_C', 'brake_B', 'brake_A'] }] }, answer());
    expect(renamed[0]?.ratio.text).toBe('4.6957');
    expect(renamed[0]?.step.text).toBe('—');
    // not analyzed
    expect(tableRows(TABLE, undefined)[0]).toMatchObject({ dof: '—', ratio: { text: '—' }, status: { text: '—' } });
    expect(tableRows(undefined, answer())).toEqual([]);
  });

  it('status in words', () => {
    const m = fakeGear('x', [], null);
    expect(statusText({ ...m, status: 'multi_dof' })).toBe('multi-DOF');
    expect(statusText({ ...m, status: 'locked' })).toBe('locked');
    expect(statusText(m)).toBe('neutral');
    expect(statusText(fakeGear('R', [], -3.3))).toBe('gear (reverse)');
    expect(statusText(fakeGear('1', [], 4.7))).toBe('gear');
  });

  it('rows found: each engagement once, gears first by falling ratio, with their table names', () => {
    const a = answer();
    a.gears = [
      fakeGear('none', [], null, 'enumerated'),
      fakeGear('R', ['clutch_D'], -3.3, 'enumerated'),
      fakeGear('A+B+E', ['brake_A', 'brake_B', 'clutch_E'], 3.1429, 'enumerated'),
      fakeGear('A+B+C', ['brake_A', 'brake_B', 'clutch_C'], 4.6957, 'enumerated'),
      fakeGear('1', ['clutch_C', 'brake_A', 'brake_B'], 4.6957, 'table'),
    ];
    const rows = foundRows(a, TABLE);
    expect(rows.map((r) => r.name)).toEqual(['A+B+C', 'A+B+E', 'R', 'none']);
    expect(rows.map((r) => r.inTable)).toEqual(['1', '2', undefined, undefined]);
    expect(rows[0]?.step.text).toBe('—');
    expect(gearOrder(a.gears).map((g) => g.name)).toEqual(['A+B+C', '1', 'A+B+E', 'R', 'none']);
  });

  it('names the cell buttons', () => {
    expect(cellName('brake_A', '1')).toBe('brake_A engaged in 1');
  });
});

describe('shift table: a gear in detail', () => {
  const speeds = (rows: string[], coordinates: string[], exact: string[][], value: number[][]) => ({
    rows,
    coordinates,
    exact,
    value,
    symbolic: null,
  });

  it('writes a power-split lever relation over the free speeds', () => {
    const result: GearResult = {
      ...fakeGear('Power split', [], null),
      status: 'multi_dof',
      speeds: speeds(
        ['engine', 'output', 'mg1'],
        ['engine', 'output'],
        [['1', '0'], ['0', '1'], ['18/5', '-11011/1296']],
        [[1, 0], [0, 1], [3.6, -11011 / 1296]],
      ),
      reaction_torques: { T_mg1: q(-5 / 18, '-5/18'), T_mg2: null },
    };
    const details = gearDetails(result, 'engine');
    expect(details.speeds.map((l) => l.text)).toEqual(['mg1 = 3.6000 engine − 8.4961 output']);
    expect(details.speeds[0]?.title).toContain('exactly 18/5');
    expect(details.torques.map((l) => l.text)).toEqual(['T_mg1: -0.2778', 'T_mg2: not unique']);
  });

  it('writes a gear per unit input speed, with slips and element torques', () => {
    const result: GearResult = {
      ...fakeGear('1', ['brake'], 3.6),
      speeds: speeds(['sun', 'carrier'], ['sun'], [['1'], ['5/18']], [[1], [5 / 18]]),
      slip_speeds: { lock: q(13 / 18, '13/18'), free: null },
      element_torques: { brake: q(2.6, '13/5') },
      output_torque: q(-3.6, '-18/5'),
    };
    const details = gearDetails(result, 'sun');
    expect(details.speeds.map((l) => l.text)).toEqual(['carrier = 0.2778 sun']);
    expect(details.slips.map((l) => l.text)).toEqual(['lock: 0.7222', 'free: not fixed by the input speed']);
    expect(details.torques.map((l) => l.text)).toEqual(['brake: 2.6000', 'output: -3.6000']);
    expect(details.torques[0]?.title).toContain('torque on its shaft a per unit sun torque');
  });
});

describe('shift table: the further shafts reported', () => {
  it('adds and removes a shaft, in the drawing order, and drops the empty list', () => {
    const order = ['engine', 'mg1', 'mg2', 'ring', 'output'];
    const base: ShiftTable = { input: 'engine', output: 'output', modes: [] };
    const one = toggleShaft(base, 'mg2', order);
    expect(one?.shafts).toEqual(['mg2']);
    const two = toggleShaft(one, 'mg1', order);
    expect(two?.shafts).toEqual(['mg1', 'mg2']);
    expect(Object.keys(two ?? {})).toEqual(['input', 'output', 'shafts', 'modes']); // the schema's order
    const back = toggleShaft(toggleShaft(two, 'mg1', order), 'mg2', order);
    expect(back).toEqual(base);
    expect(toggleShaft(undefined, 'mg1')).toEqual({ shafts: ['mg1'], modes: [] });
  });
});
