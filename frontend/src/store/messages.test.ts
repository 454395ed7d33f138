// The message bar's message belongs to the action that made it (issue 18): the next action replaces
// or clears it, a refusal goes with its cause, a message with a button stays until used or dismissed.
import { describe, expect, it, vi } from 'vitest';
import { pendingKey, type PendingInput } from '../model/inputs';
import { example } from '../model/testing';
import type { ModelResponse } from '../model/types';
import { AUTOSAVE_KEY } from './editor';
import { editorSetup, fakeApi, fakeTimersInEachTest, memoryStorage } from './testing';

const done = { coordinates: ['w1'], matrices: {}, dof: 1 } as unknown as ModelResponse;
const setup = () => editorSetup({ api: fakeApi({ model: vi.fn(() => Promise.resolve(done)) }) });

const key = pendingKey('w1', 'inertia', 'value');
const negative: PendingInput = {
  component: 'w1',
  path: 'inertia',
  part: 'value',
  label: 'Inertia value',
  text: '-0.5',
  message: 'An inertia is not negative.',
};

fakeTimersInEachTest();

describe('the message of an action', () => {
  it("a refusal goes when its cause is fixed, and a later Compute's success shows no old error", async () => {
    const { s, api } = setup();
    s().loadDocument(example('paper_fig3'));
    s().setPendingInput(key, negative);
    await s().runCompute();
    expect(s().message?.text).toMatch(/^Not computed: Inertia value of w1 \("-0.5"\) is not accepted/);
    // fixed by typing the value the drawing has (no change of the document): the refusal is gone
    s().setPendingInput(key, null);
    expect(s().message).toBeNull();
    // refused again, then fixed by a new value (a change of the document), then computed
    s().setPendingInput(key, negative);
    await s().runCompute();
    expect(s().message?.kind).toBe('error');
    s().updateComponent('w1', (c) => ({ ...c, inertia: 0.5 }));
    s().setPendingInput(key, null);
    expect(s().message).toBeNull();
    await s().runCompute();
    expect(api.model).toHaveBeenCalledTimes(1);
    expect(s().compute.status).toBe('done');
    expect(s().message).toBeNull();
  });

  it('an info message is cleared by the next action: a change, undo, Compute, Save', async () => {
    const { s } = setup();
    s().loadDocument(example('paper_fig3'));
    const info = () => {
      s().showMessage({ kind: 'info', text: 'Wired the port a of fs to w2.' });
    };
    info();
    s().updateComponent('w1', (c) => ({ ...c, label: 'Engine' }));
    expect(s().message).toBeNull();
    info();
    s().undo();
    expect(s().message).toBeNull();
    info();
    await s().runCompute();
    expect(s().message).toBeNull();
    info();
    s().saveDocument();
    expect(s().message).toBeNull();
    // the next action's own message replaces it
    info();
    expect(s().makeAllSymbolic()).toBeGreaterThan(0);
    expect(s().message?.text).toMatch(/fixed numbers? (is|are) now (a symbol|symbols)/);
  });

  it("an action's own message outlives its own change of the document (a drop refused its wire)", () => {
    const { s } = setup();
    s().loadDocument(example('paper_fig3'));
    s().showMessage({ kind: 'info', text: 'an older message' });
    s().addComponent('speed_sensor', { at: { x: 0, y: 0 }, connectTo: { port: 'shaft', shaft: 'fs' } });
    expect(s().message).toMatchObject({ kind: 'error' });
    expect(s().message?.text).toMatch(/speed sensor/i);
  });

  it('a message with a button (the unreadable autosave) stays through other actions until dismissed', async () => {
    const storage = memoryStorage({ [AUTOSAVE_KEY]: '{"not": "a document"' });
    const { s } = editorSetup({ api: fakeApi({ model: vi.fn(() => Promise.resolve(done)) }), storage });
    expect(s().message?.action).toBe('download-unreadable-autosave');
    s().addComponent('rigid_shaft');
    await s().runCompute();
    expect(s().message?.action).toBe('download-unreadable-autosave');
    s().showMessage(null);
    expect(s().message).toBeNull();
  });
});
