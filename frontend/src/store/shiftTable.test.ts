// The shift table in the store: editing it (one undo step each, unsaved but model-neutral),
// its analysis (POST /shift-table) and stale answers, applying a gear, deletes and renames.
import { describe, expect, it, vi } from 'vitest';
import { ApiError, type Api } from '../api/client';
import { drawingEngagement, validationKey } from '../model/shiftTable';
import { example } from '../model/testing';
import type { DraftDocument, ModelResponse } from '../model/types';
import { AUTOSAVE_KEY } from './editor';
import { answerLater, editorSetup, eightSpeed, fakeApi, fakeShiftTableAnswer, fakeTimersInEachTest } from './testing';

const setup = (api = fakeApi()) => editorSetup({ api });

const done = { coordinates: ['input'], matrices: {}, dof: 1 } as unknown as ModelResponse;

fakeTimersInEachTest();

describe('shift table in the store', () => {
  it('edits are undo steps, autosaved, unsaved, and leave the computed model fresh', async () => {
    const api = fakeApi({ model: vi.fn(() => Promise.resolve(done)) });
    const { s, doc, storage } = setup(api);
    s().loadDocument(eightSpeed());
    await s().runCompute();
    const resultKey = s().compute.resultKey;
    expect(s().hasUnsavedChanges()).toBe(false);

    expect(s().addGear()).toBe('3');
    s().toggleShiftElement(2, 'clutch_D');
    s().toggleShiftElement(2, 'brake_A');
    expect(doc().shift_table?.modes[2]).toEqual({ name: '3', engaged: ['brake_A', 'clutch_D'] });
    expect(s().renameGear(2, '1')).toBe('Another gear is called "1".');
    expect(s().renameGear(2, 'R')).toBeNull();
    s().setShiftEnds({ output: 'carrier3' });
    expect(doc().shift_table?.output).toBe('carrier3');
    expect(s().hasUnsavedChanges()).toBe(true);
    expect((JSON.parse(storage.data[AUTOSAVE_KEY] ?? '{}') as DraftDocument).shift_table?.modes).toHaveLength(3);
    // model-neutral: the result is still the drawing's
    expect(s().compute.resultKey).toBe(resultKey);
    expect(s().history.present.shift_table?.output).toBe('carrier3');

    s().undo();
    expect(doc().shift_table?.output).toBe('output');
    s().undo();
    expect(doc().shift_table?.modes[2]?.name).toBe('3');
    s().undo();
    s().undo();
    s().undo();
    expect(doc().shift_table?.modes).toHaveLength(2);
    s().removeGear(0);
    s().removeGear(0);
    // nothing left but the ends
    expect(doc().shift_table).toEqual({ input: 'input', output: 'output', modes: [] });
    s().setShiftEnds({ input: undefined, output: undefined });
    expect(doc().shift_table).toBeUndefined();
    expect('shift_table' in doc()).toBe(false);
  });

  it('edit mode: off at first and for every loaded document, on with Add gear, not part of the document', () => {
    const { s, doc } = setup();
    s().loadDocument(eightSpeed());
    expect(s().shiftTableEditing).toBe(false);
    const steps = s().history.past.length;
    s().setShiftTableEditing(true);
    expect(s().shiftTableEditing).toBe(true);
    expect(s().history.past.length).toBe(steps); // no undo step, no change of the document
    expect(s().hasUnsavedChanges()).toBe(false);
    s().setShiftTableEditing(false);
    s().addGear();
    expect(s().shiftTableEditing).toBe(true); // the new row's cells are to be ticked
    expect(doc().shift_table?.modes).toHaveLength(3);
    s().loadDocument(eightSpeed());
    expect(s().shiftTableEditing).toBe(false);
  });

  it('typing a name is one undo step', () => {
    const { s, doc } = setup();
    s().loadDocument(eightSpeed());
    const steps = s().history.past.length;
    expect(s().renameGear(0, 'F')).toBeNull();
    expect(s().renameGear(0, 'Fi')).toBeNull();
    expect(s().renameGear(0, 'Fir')).toBeNull();
    expect(s().history.past.length).toBe(steps + 1);
    expect(doc().shift_table?.modes[0]?.name).toBe('Fir');
    s().undo();
    expect(doc().shift_table?.modes[0]?.name).toBe('1');
  });

  it('editing the table revalidates (the engine checks it), not only the model', async () => {
    const { s, api } = setup();
    s().loadDocument(eightSpeed());
    await vi.advanceTimersByTimeAsync(400);
    expect(api.validate).toHaveBeenCalledTimes(1);
    s().toggleShiftElement(0, 'clutch_D');
    await vi.advanceTimersByTimeAsync(400);
    expect(api.validate).toHaveBeenCalledTimes(2);
    expect(vi.mocked(api.validate).mock.calls[1]?.[0].shift_table?.modes[0]?.engaged).toContain('clutch_D');
  });

  it('applies a gear: every clutch set in one undo step, then computes', async () => {
    const api = fakeApi({ model: vi.fn(() => Promise.resolve(done)) });
    const { s, doc } = setup(api);
    s().loadDocument(eightSpeed());
    expect(drawingEngagement(doc().components)).toEqual(['brake_A', 'brake_B', 'clutch_C']);
    const steps = s().history.past.length;
    await s().applyGear({ name: '2', engaged: ['brake_A', 'brake_B', 'clutch_E'] });
    expect(drawingEngagement(doc().components)).toEqual(['brake_A', 'brake_B', 'clutch_E']);
    expect(s().history.past.length).toBe(steps + 1);
    expect(api.model).toHaveBeenCalledTimes(1);
    expect(vi.mocked(api.model).mock.calls[0]?.[0].components.find((c) => c.id === 'clutch_E')).toMatchObject({ engaged: true });
    expect(s().compute.status).toBe('done');
    s().undo();
    expect(drawingEngagement(doc().components)).toEqual(['brake_A', 'brake_B', 'clutch_C']);
  });

  it('analyzes the table, finds every gear, keeps found gears', async () => {
    const { s, api } = setup();
    s().loadDocument(eightSpeed());
    await s().analyzeShiftTable(false);
    const call = vi.mocked(api.shiftTable).mock.calls[0];
    expect(call?.[0].shift_table?.modes).toHaveLength(2);
    expect(call?.[1]).toEqual({ input: 'input', output: 'output', enumerate: false });
    expect(s().shiftTableAnalysis.status).toBe('done');
    expect(s().shiftTableAnalysis.answer?.gears).toHaveLength(2);
    expect(s().shiftTableAnalysis.found).toBeUndefined();

    await s().analyzeShiftTable(true);
    expect(s().shiftTableAnalysis.found?.gears.length).toBe(2 + 32);
    // Analyze again keeps what was found
    await s().analyzeShiftTable(false);
    expect(s().shiftTableAnalysis.found).toBeDefined();

    // keeping found gears: the new engagements only, one undo step
    const found = s().shiftTableAnalysis.found?.gears ?? [];
    const steps = s().history.past.length;
    s().keepGears(found.filter((g) => g.source === 'enumerated').slice(0, 3));
    expect(s().history.past.length).toBe(steps + 1);
    expect(s().history.present.shift_table?.modes.map((m) => m.name)).toEqual(['1', '2', 'none', 'brake_A', 'brake_B']);
  });

  it('shows a failure of the analysis with its diagnostics, and a cancel keeps the previous answer', async () => {
    const failing = vi.fn<Api['shiftTable']>(() =>
      Promise.reject(
        new ApiError({
          kind: 'http',
          status: 422,
          body: {
            code: 'invalid_topology',
            message: 'The topology is invalid.',
            errors: [{ code: 'same_shaft_twice', severity: 'error', message: 'Input and output are both x.', path: '/shift_table/output', components: [] }],
          } as never,
        }),
      ),
    );
    const { s } = setup(fakeApi({ shiftTable: failing }));
    s().loadDocument(eightSpeed());
    await s().analyzeShiftTable(false);
    expect(s().shiftTableAnalysis.status).toBe('error');
    expect(s().shiftTableAnalysis.error?.title).toBe('The drivetrain cannot be computed yet');
    expect(s().shiftTableAnalysis.error?.diagnostics?.[0]?.path).toBe('/shift_table/output');

    let release: (v: ReturnType<typeof fakeShiftTableAnswer>) => void = () => undefined;
    const slow = vi.fn<Api['shiftTable']>((_doc, _options, signal) =>
      answerLater(signal, (answer) => {
        release = answer;
      }),
    );
    const second = setup(fakeApi({ shiftTable: slow }));
    second.s().loadDocument(eightSpeed());
    const running = second.s().analyzeShiftTable(true);
    expect(second.s().shiftTableAnalysis.status).toBe('running');
    second.s().cancelShiftTable();
    await running;
    expect(second.s().shiftTableAnalysis.status).toBe('idle');
    expect(second.s().shiftTableAnalysis.notice).toBe('Analysis cancelled.');
    release(fakeShiftTableAnswer(eightSpeed()));
  });

  it('deleting a clutch or a shaft leaves no dangling id in the table; renames follow', () => {
    const { s, doc } = setup();
    s().loadDocument(eightSpeed());
    s().deleteElements(['brake_A', 'output'], []);
    expect(doc().shift_table).toEqual({
      input: 'input',
      modes: [
        { name: '1', engaged: ['brake_B', 'clutch_C'] },
        { name: '2', engaged: ['brake_B', 'clutch_E'] },
      ],
    });
    s().undo();
    expect(s().renameComponent('brake_B', 'B')).toBeNull();
    expect(s().renameComponent('input', 'turbine')).toBeNull();
    expect(doc().shift_table?.input).toBe('turbine');
    expect(doc().shift_table?.modes[0]?.engaged).toEqual(['brake_A', 'B', 'clutch_C']);
  });

  it('a loaded document drops the previous analysis', async () => {
    const { s } = setup();
    s().loadDocument(eightSpeed());
    await s().analyzeShiftTable(true);
    expect(s().shiftTableAnalysis.found).toBeDefined();
    s().loadDocument(example('paper_fig3'));
    expect(s().shiftTableAnalysis).toEqual({ status: 'idle' });
  });
});

describe('a compute error about the shift table', () => {
  it('is keyed by the validation key: fixing the table makes it stale', async () => {
    const refuse = vi.fn<Api['model']>(() =>
      Promise.reject(
        new ApiError({
          kind: 'http',
          status: 422,
          body: { code: 'invalid_topology', message: 'Bad shift table.', errors: [] },
        }),
      ),
    );
    const { s } = setup(fakeApi({ model: refuse }));
    s().loadDocument(eightSpeed());
    s().setShiftEnds({ output: 'input' });
    await s().runCompute();
    const key = s().compute.errorKey;
    expect(s().compute.status).toBe('error');
    s().setShiftEnds({ output: 'output' });
    expect(validationKey(s().history.present)).not.toBe(key);
  });
});
