import { describe, expect, it, vi } from 'vitest';
import { ApiError, type Api } from '../api/client';
import { graphToDocument } from '../model/document';
import { example, exampleText } from '../model/testing';
import type { ModelResponse, ValidateResponse } from '../model/types';
import { AUTOSAVE_KEY, explainFailure, TOO_MUCH_SYMBOLIC } from './editor';
import { answerLater, editorSetup, fakeApi, memoryStorage, fakeTimersInEachTest } from './testing';

const setup = (api = fakeApi(), storage = memoryStorage()) => editorSetup({ api, storage });

fakeTimersInEachTest();

describe('editor store', () => {
  it('builds a drivetrain: add, connect, edit, delete, undo, redo', () => {
    const { s, doc } = setup();
    expect(s().addComponent('rigid_shaft')).toBe('shaft1');
    expect(s().addComponent('rigid_shaft')).toBe('shaft2');
    expect(s().addComponent('spur_gear')).toBe('gear1');
    expect(s().nodes.filter((n) => n.selected).map((n) => n.id)).toEqual(['gear1']);
    s().onConnect({ source: 'gear1', sourceHandle: 'primary', target: 'shaft1', targetHandle: 'target' });
    s().onConnect({ source: 'gear1', sourceHandle: 'secondary', target: 'shaft2', targetHandle: 'target' });
    expect(s().edges.map((e) => e.id)).toEqual(['gear1:primary', 'gear1:secondary']);
    expect(doc().components[2]).toEqual({
      id: 'gear1',
      type: 'spur_gear',
      ports: { primary: 'shaft1', secondary: 'shaft2' },
      teeth_primary: 20,
      teeth_secondary: 40,
    });
    // refused: a second wire on the same port
    expect(s().isValidConnection({ source: 'gear1', sourceHandle: 'primary', target: 'shaft2', targetHandle: 'target' })).toBe(
      false,
    );
    s().deleteElements(['shaft2'], []);
    expect(doc().components.map((c) => c.id)).toEqual(['shaft1', 'gear1']);
    expect(doc().components[1]).toMatchObject({ ports: { primary: 'shaft1' } });
    s().undo();
    expect(doc().components.map((c) => c.id)).toEqual(['shaft1', 'shaft2', 'gear1']);
    expect(s().edges).toHaveLength(2);
    s().redo();
    expect(doc().components).toHaveLength(2);
    s().deleteElements([], ['gear1:primary']);
    expect(doc().components[1]).toMatchObject({ ports: {} });
  });

  it('renames a component and every reference to it', () => {
    const { s, doc } = setup();
    s().loadDocument(example('paper_fig3'));
    expect(s().renameComponent('w1', 'engine')).toBeNull();
    const d = doc();
    expect(d.components.find((c) => c.id === 'gear')).toMatchObject({ ports: { primary: 'engine' } });
    expect(d.state_priority).toEqual(['engine', 'w4', 'w5']);
    expect(d.layout?.engine).toEqual(example('paper_fig3').layout?.w1);
    expect(s().renameComponent('w2', 'engine')).toMatch(/already used/);
    expect(s().renameComponent('w2', '2x')).toMatch(/starts with a letter/);
  });

  it('reorders states into state_priority', () => {
    const { s, doc } = setup();
    s().loadDocument(example('paper_fig3'));
    s().moveState('w2', -1);
    expect(doc().state_priority).toEqual(['w1', 'w4', 'w2', 'w5']);
    s().undo();
    expect(doc().state_priority).toEqual(['w1', 'w4', 'w5']);
  });

  it('merges typing into one undo step', () => {
    const { s, doc } = setup();
    s().addComponent('rigid_shaft');
    for (const label of ['E', 'En', 'Eng']) s().updateComponent('shaft1', (c) => ({ ...c, label }), 'label:shaft1');
    expect(doc().components[0]?.label).toBe('Eng');
    s().undo();
    expect(doc().components[0]?.label).toBeUndefined();
  });

  it('validates 300 ms after the last edit, and marks offending components', async () => {
    const validate = vi.fn(() =>
      Promise.resolve<ValidateResponse>({
        valid: false,
        errors: [
          {
            code: 'missing_port',
            severity: 'error',
            message: "The port 'shaft' of 'torque1' (torque input) is not connected to a rigid shaft.",
            components: ['torque1'],
            path: '/components/0/ports/shaft',
          },
        ],
        warnings: [],
      }),
    );
    const { s } = setup(fakeApi({ validate }));
    s().addComponent('torque_input');
    vi.advanceTimersByTime(200);
    s().addComponent('rigid_shaft');
    vi.advanceTimersByTime(200);
    expect(validate).not.toHaveBeenCalled();
    expect(s().validation.status).toBe('pending');
    await vi.advanceTimersByTimeAsync(150);
    expect(validate).toHaveBeenCalledTimes(1);
    expect(s().validation.status).toBe('done');
    expect(s().problemSeverity).toEqual({ torque1: 'error' });
    // moving a component does not change the model: no new validation
    s().onNodesChange([{ type: 'position', id: 'torque1', position: { x: 500, y: 500 }, dragging: false }]);
    await vi.advanceTimersByTimeAsync(400);
    expect(validate).toHaveBeenCalledTimes(1);
  });

  it('reports an unreachable service during validation', async () => {
    const validate = vi.fn(() => Promise.reject(new ApiError({ kind: 'network', message: 'Failed to fetch' })));
    const { s } = setup(fakeApi({ validate }));
    s().addComponent('rigid_shaft');
    await vi.advanceTimersByTimeAsync(400);
    expect(s().validation.status).toBe('unavailable');
    expect(s().validation.message).toMatch(/cannot be reached/);
  });

  it('opens files: a broken file leaves the drawing untouched', () => {
    const { s, doc } = setup();
    s().loadDocument(example('simple_planetary'));
    const before = JSON.stringify(doc());
    s().openText('not json', 'broken.json');
    expect(s().message?.kind).toBe('error');
    expect(s().message?.text).toMatch(/broken\.json was not opened: The file is not valid JSON/);
    s().openText('{"schema_version": 1, "components": 3}', 'bad.json');
    expect(s().message?.text).toMatch(/components/);
    expect(JSON.stringify(doc())).toBe(before);
    s().openText(exampleText('paper_fig3'), 'paper.json');
    expect(doc()).toEqual(example('paper_fig3'));
  });

  it('autosaves every change and restores it', () => {
    const storage = memoryStorage();
    const { s } = setup(fakeApi(), storage);
    s().loadDocument(example('ravigneaux'));
    s().addComponent('ground');
    const saved = JSON.parse(storage.data[AUTOSAVE_KEY] ?? 'null') as unknown;
    const again = setup(fakeApi(), storage);
    expect(graphToDocument(again.s().nodes, again.s().meta)).toEqual(saved);
    expect(again.s().nodes.some((n) => n.id === 'ground1')).toBe(true);
  });

  it('ignores a broken autosave', () => {
    const { s } = setup(fakeApi(), memoryStorage({ [AUTOSAVE_KEY]: '{oops' }));
    expect(s().nodes).toEqual([]);
  });

  it('loads presets', async () => {
    const { s, doc } = setup();
    await s().loadPresets();
    expect(s().presets.map((p) => p.id)).toEqual(['paper_fig3']);
    await s().loadPreset('paper_fig3');
    expect(doc()).toEqual(example('paper_fig3'));
    expect(s().fitRequest).toBe(1);
  });

  it('computes, and explains 422, timeouts, network errors and cancelling', async () => {
    const answers: (() => Promise<ModelResponse>)[] = [
      () => Promise.resolve({ coordinates: ['w1'], matrices: {} } as unknown as ModelResponse),
      () =>
        Promise.reject(
          new ApiError({
            kind: 'http',
            status: 422,
            body: {
              code: 'invalid_topology',
              message: 'bad',
              errors: [{ code: 'missing_port', severity: 'error', message: 'm', components: ['w1'], path: '' }],
              warnings: [],
            },
          }),
        ),
      () =>
        Promise.reject(
          new ApiError({ kind: 'http', status: 422, body: { code: 'computation_timeout', message: 'took longer' } }),
        ),
      () => Promise.reject(new ApiError({ kind: 'network', message: 'Failed to fetch' })),
    ];
    const model = vi.fn(() => (answers.shift() ?? (() => Promise.reject(new Error('none'))))());
    const { s } = setup(fakeApi({ model }));
    s().loadDocument(example('paper_fig3'));
    await s().runCompute();
    expect(s().compute.status).toBe('done');
    expect(s().compute.result?.coordinates).toEqual(['w1']);
    await s().runCompute();
    expect(s().compute.error).toMatchObject({ code: 'invalid_topology', diagnostics: [{ code: 'missing_port' }] });
    await s().runCompute();
    expect(s().compute.error).toMatchObject({ title: 'The computation took too long', message: 'took longer' });
    await s().runCompute();
    expect(s().compute.error?.message).toMatch(/cannot be reached/);
    expect(model).toHaveBeenCalledTimes(4);
  });

  it('explains the codes of large computations, and offers the numbers only for them', async () => {
    const failures: [number, string, string][] = [
      [503, 'worker_failed', 'The computation failed in the service'],
      [422, 'computation_too_large', 'The symbolic model is too large to compute'],
      [422, 'response_too_large', 'The answer is too large to send'],
      [503, 'service_busy', 'The service is busy'],
      [418, 'teapot', 'The service refused the request (teapot)'],
    ];
    const model = vi.fn(() => {
      const [status, code] = failures[model.mock.calls.length - 1] ?? [500, 'none'];
      return Promise.reject(new ApiError({ kind: 'http', status, body: { code, message: `message of ${code}` } }));
    });
    const { s } = setup(fakeApi({ model }));
    s().loadDocument(example('paper_fig3'));
    for (const [, code, title] of failures) {
      await s().runCompute();
      expect(s().compute).toEqual({
        status: 'error',
        error: { title, message: `message of ${code}`, code },
        errorKey: expect.any(String) as string,
        errorDoc: s().history.present,
      });
    }
    expect([...TOO_MUCH_SYMBOLIC].sort()).toEqual(['computation_timeout', 'computation_too_large', 'response_too_large']);
    expect(explainFailure({ kind: 'bad_response', status: 502, message: 'Unexpected token' })).toEqual({
      title: 'No answer from the service',
      message: 'The service answered with status 502 but an unreadable body (Unexpected token).',
    });
  });

  it('downloads the expanded form of the result: progress, file name, errors, cancelling', async () => {
    const saved: [string, string][] = [];
    let finish: ((blob: Blob) => void) | undefined;
    const calls: { doc: unknown; options: unknown }[] = [];
    const modelFile = vi.fn(
      (doc: unknown, options: unknown, onProgress?: (r: number, t: number | null) => void, signal?: AbortSignal) =>
        new Promise<Blob>((resolve, reject) => {
          calls.push({ doc, options });
          onProgress?.(10, 300_000);
          onProgress?.(200_000, 300_000);
          finish = resolve;
          signal?.addEventListener('abort', () => {
            reject(new ApiError({ kind: 'aborted' }));
          });
        }),
    );
    const model = vi.fn(() => Promise.resolve({ coordinates: ['w1'], matrices: {} } as unknown as ModelResponse));
    const { s } = editorSetup({
      api: fakeApi({ model, modelFile: modelFile as unknown as Api['modelFile'] }),
      now: () => 1000,
      saveFile: (blob, name) => {
        void blob.text().then((t) => saved.push([name, t]));
      },
    });
    s().loadDocument(example('paper_fig3'));
    await s().downloadExpanded(); // nothing computed yet: nothing to download
    expect(modelFile).not.toHaveBeenCalled();
    await s().runCompute();
    s().setMeta({ name: 'changed since' }); // the download is of the result's drawing
    const running = s().downloadExpanded();
    expect(calls[0]?.options).toEqual({ symbolic: true, symbolicForm: 'expanded' });
    expect((calls[0]?.doc as { name?: string }).name).toBe(example('paper_fig3').name);
    const fileName = 'paper_fig_3_conventional_drivetrain_with_differential-expanded.json';
    expect(s().expanded).toEqual({ status: 'running', startedAt: 1000, received: 200_000, total: 300_000, fileName });
    finish?.(new Blob(['{"matrices": {}}'], { type: 'application/json' }));
    await running;
    await vi.advanceTimersByTimeAsync(0);
    expect(saved).toEqual([[fileName, '{"matrices": {}}']]);
    expect(s().expanded).toEqual({ status: 'done', fileName, received: 16 });

    // cancelled
    const again = s().downloadExpanded();
    s().cancelExpanded();
    await again;
    expect(s().expanded).toEqual({ status: 'idle', notice: 'Download of the expanded form cancelled.' });

    // refused by the service
    modelFile.mockImplementationOnce(() =>
      Promise.reject(
        new ApiError({ kind: 'http', status: 422, body: { code: 'response_too_large', message: 'The answer would be 80 MB.' } }),
      ),
    );
    await s().downloadExpanded();
    expect(s().expanded).toEqual({
      status: 'error',
      fileName,
      error: { title: 'The answer is too large to send', message: 'The answer would be 80 MB.', code: 'response_too_large' },
    });
    expect(saved).toHaveLength(1);
    // a new drawing forgets it
    s().loadDocument(example('ravigneaux'));
    expect(s().expanded).toEqual({ status: 'idle' });
  });

  it('cancels a running computation', async () => {
    const model = vi.fn((_doc: unknown, _o: unknown, signal?: AbortSignal) => answerLater<ModelResponse>(signal));
    const { s } = setup(fakeApi({ model: model as unknown as Api['model'] }));
    s().loadDocument(example('paper_fig3'));
    const running = s().runCompute();
    expect(s().compute.status).toBe('running');
    s().cancelCompute();
    await running;
    expect(s().compute).toEqual({ status: 'idle', notice: 'Computation cancelled.' });
  });

  it('commits a drag when it ends, and merges arrow-key moves into one undo step', () => {
    const { s, doc } = setup();
    s().addComponent('rigid_shaft', { at: { x: 0, y: 0 } });
    s().onNodesChange([{ type: 'position', id: 'shaft1', position: { x: 50, y: 0 }, dragging: true }]);
    expect(doc().layout?.shaft1).toEqual({ x: 50, y: 0 });
    expect(s().history.present.layout?.shaft1).toEqual({ x: 0, y: 0 });
    s().onNodesChange([{ type: 'position', id: 'shaft1', position: { x: 60, y: 0 }, dragging: false }]);
    expect(s().history.present.layout?.shaft1).toEqual({ x: 60, y: 0 });
    for (const x of [65, 70, 75]) s().onNodesChange([{ type: 'position', id: 'shaft1', position: { x, y: 0 } }]);
    expect(s().history.present.layout?.shaft1).toEqual({ x: 75, y: 0 });
    s().undo();
    expect(s().history.present.layout?.shaft1).toEqual({ x: 60, y: 0 });
    s().undo();
    expect(s().history.present.layout?.shaft1).toEqual({ x: 0, y: 0 });
  });

  it('ignores remove changes from xyflow (deletion goes through onDelete -> deleteElements)', () => {
    const { s } = setup();
    s().addComponent('rigid_shaft');
    s().onNodesChange([{ type: 'remove', id: 'shaft1' }]);
    expect(s().nodes).toHaveLength(1);
    s().deleteSelection();
    expect(s().nodes).toHaveLength(0);
  });

  it('selects the components of a problem', () => {
    const { s } = setup();
    s().loadDocument(example('paper_fig3'));
    s().select(['gear']);
    expect(s().nodes.filter((n) => n.selected).map((n) => n.id)).toEqual(['gear']);
    expect(s().focusRequest?.id).toBe('gear');
  });
});
