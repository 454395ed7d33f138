// The store's pending inputs (values the inspector did not accept), Compute's refusal, stale
// errors and "Make all parameters symbolic".
import { describe, expect, it, vi } from 'vitest';
import { ApiError } from '../api/client';
import { pendingKey, type PendingInput } from '../model/inputs';
import { modelKey } from '../model/document';
import { parameterSummary } from '../model/symbolic';
import { example } from '../model/testing';
import { editorSetup, fakeApi, fakeTimersInEachTest } from './testing';


const setup = (api = fakeApi()) => editorSetup({ api });

const key = pendingKey('w1', 'inertia', 'value');
const abc: PendingInput = {
  component: 'w1',
  path: 'inertia',
  part: 'value',
  label: 'Inertia value',
  text: 'abc',
  message: 'Enter a number, e.g. 0.25 or 1e-3.',
};

fakeTimersInEachTest();

describe('pending inputs', () => {
  it('are problems on their component, and Compute refuses until they are fixed', async () => {
    const { s, api } = setup();
    s().loadDocument(example('paper_fig3'));
    await vi.runAllTimersAsync();
    expect(s().problemSeverity).toEqual({});
    s().setPendingInput(key, abc);
    expect(s().problemSeverity).toEqual({ w1: 'error' });
    await s().runCompute();
    expect(api.model).not.toHaveBeenCalled();
    expect(s().message).toMatchObject({ kind: 'error' });
    expect(s().message?.text).toMatch(/^Not computed: Inertia value of w1 \("abc"\) is not accepted/);
    // a selection change keeps it; the document is unchanged (no undo step)
    s().select(['w2']);
    const before = s().history;
    expect(s().pendingInputs[key]).toEqual(abc);
    s().setPendingInput(key, null);
    expect(s().history).toBe(before);
    expect(s().problemSeverity).toEqual({});
    await s().runCompute();
    expect(api.model).toHaveBeenCalledTimes(1);
  });

  it('survive undo and redo while their field exists; go with their component, follow a rename, clear on New', async () => {
    const { s } = setup();
    s().loadDocument(example('paper_fig3'));
    s().updateComponent('w1', (c) => ({ ...c, label: 'x' }));
    s().setPendingInput(key, abc);
    s().undo();
    expect(s().pendingInputs[key]).toEqual(abc);
    s().redo();
    expect(s().pendingInputs[key]).toEqual(abc);
    expect(s().renameComponent('w1', 'engine')).toBeNull();
    expect(s().pendingInputs).toEqual({ [pendingKey('engine', 'inertia', 'value')]: { ...abc, component: 'engine' } });
    expect(s().problemSeverity.engine).toBe('error');
    s().deleteElements(['engine'], []);
    expect(s().pendingInputs).toEqual({});
    expect(s().problemSeverity.engine).toBeUndefined();
    s().undo();
    s().setPendingInput(pendingKey('w1', 'inertia', 'value'), abc);
    s().newDocument();
    s().answerReplace('replace');
    expect(s().pendingInputs).toEqual({});
    await vi.runAllTimersAsync();
  });
});

describe('compute errors', () => {
  it('remember the drawing they belong to', async () => {
    const body = { code: 'invalid_topology', message: 'bad', errors: [], warnings: [] };
    const api = fakeApi({
      model: vi.fn(() => Promise.reject(new ApiError({ kind: 'http', status: 422, body }))),
    });
    const { s } = setup(api);
    s().loadDocument(example('paper_fig3'));
    await s().runCompute();
    expect(s().compute.status).toBe('error');
    expect(s().compute.errorKey).toBe(modelKey(s().history.present));
    expect(s().compute.errorDoc).toBe(s().history.present);
  });
});

describe('make all parameters symbolic', () => {
  it('is one undo step that leaves no fixed number', () => {
    const { s } = setup();
    s().loadDocument(example('paper_fig3'));
    const before = s().history.present;
    expect(s().makeAllSymbolic()).toBe(1);
    const after = s().history.present;
    expect(parameterSummary(after.components).fixed).toEqual([]);
    expect(after.components.find((c) => c.id === 'diff')).toMatchObject({ teeth_planets: [{ symbol: 'z_diff_P1', value: 10 }] });
    expect(s().makeAllSymbolic()).toBe(0);
    s().undo();
    expect(s().history.present).toEqual(before);
  });
});
