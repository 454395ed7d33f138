// The Export menu's action: POST /export of the present drawing, saved under the service's file
// name, with progress and failures in the message bar; refused while the drawing has problems.
import { describe, expect, it, vi } from 'vitest';
import { ApiError, type Api, type ServedFile } from '../api/client';
import { pendingKey } from '../model/inputs';
import type { ValidateResponse } from '../model/types';
import { editorSetup, fakeApi, fakeTimersInEachTest } from './testing';

const setup = (api: Api = fakeApi()) => editorSetup({ api, validateDelayMs: 0 });

/** The paper example loaded and validated. */
async function paper(api?: Api) {
  const t = setup(api);
  await t.s().loadPreset('paper_fig3');
  await vi.advanceTimersByTimeAsync(10);
  expect(t.s().validation.status).toBe('done');
  return t;
}

const missingValues: ValidateResponse = {
  valid: true,
  errors: [],
  warnings: [
    { code: 'missing_values', severity: 'warning', message: 'J_1 has no value.', components: [], path: '' },
  ],
};

fakeTimersInEachTest();

describe('exportModel', () => {
  it('posts the present document and saves the file under the service\'s name', async () => {
    let answer: (file: ServedFile) => void = () => undefined;
    const exportFile = vi.fn(() => new Promise<ServedFile>((resolve) => (answer = resolve)));
    const { s, files } = await paper(fakeApi({ exportFile }));
    const doc = s().history.present;
    const running = s().exportModel('python-control');
    expect(exportFile).toHaveBeenCalledWith(doc, 'python-control', expect.any(AbortSignal));
    expect(s().exporting).toBe('python-control');
    expect(s().message).toEqual({ kind: 'info', text: 'Exporting the python-control script (.py)…' });
    const bytes = new Uint8Array([0x50, 0x4b, 0x03, 0x04, 0xff]);
    answer({ blob: new Blob([bytes]), disposition: 'attachment; filename="paper.py"' });
    await running;
    expect(s().exporting).toBeNull();
    expect(files.map((f) => f.name)).toEqual(['paper.py']);
    const saved = files[0]?.blob;
    expect(saved && new Uint8Array(await saved.arrayBuffer())).toEqual(bytes);
    expect(s().message).toEqual({ kind: 'info', text: 'Exported paper.py (python-control script (.py)).' });
  });

  it('without a Content-Disposition the name comes from the document\'s name', async () => {
    const exportFile = vi.fn(() => Promise.resolve({ blob: new Blob(['x']), disposition: null }));
    const { s, files } = await paper(fakeApi({ exportFile }));
    await s().exportModel('matlab');
    expect(files.map((f) => f.name)).toEqual(['paper_fig_3_conventional_drivetrain_with_differential.m']);
  });

  it('the fake answers every format under its Content-Disposition', async () => {
    const { s, files } = await paper();
    await s().exportModel('json');
    expect(files.map((f) => f.name)).toEqual(['model.json']);
  });

  it('a refusal of the service is explained like a compute error', async () => {
    const exportFile = vi.fn(() =>
      Promise.reject(
        new ApiError({ kind: 'http', status: 422, body: { code: 'computation_timeout', message: 'It took over 30 s.' } }),
      ),
    );
    const { s, files } = await paper(fakeApi({ exportFile }));
    await s().exportModel('json');
    expect(files).toEqual([]);
    expect(s().exporting).toBeNull();
    expect(s().message).toEqual({
      kind: 'error',
      text: 'Not exported (JSON model (.json)): The computation took too long. It took over 30 s.',
    });
  });

  it('an unreachable service says so', async () => {
    const exportFile = vi.fn(() => Promise.reject(new ApiError({ kind: 'network', message: 'Failed to fetch' })));
    const { s } = await paper(fakeApi({ exportFile }));
    await s().exportModel('json');
    expect(s().message?.kind).toBe('error');
    expect(s().message?.text).toMatch(/^Not exported \(JSON model \(\.json\)\): No answer from the service\. .*cannot be reached/);
  });

  it('symbols without values: the scripts are refused, the JSON is not', async () => {
    const { s, api, files } = await paper(fakeApi({ validate: vi.fn(() => Promise.resolve(missingValues)) }));
    expect(s().exportReadiness()).toEqual({ empty: false, pending: 0, errors: 0, missingValues: true });
    await s().exportModel('python-control');
    expect(api.exportFile).not.toHaveBeenCalled();
    expect(s().message?.kind).toBe('error');
    expect(s().message?.text).toMatch(/^Not exported: Some symbols have no value/);
    await s().exportModel('json');
    expect(files.map((f) => f.name)).toEqual(['model.json']);
  });

  it('problems of the drawing and refused inputs block every format', async () => {
    const invalid: ValidateResponse = {
      valid: false,
      errors: [{ code: 'unknown_shaft', severity: 'error', message: 'x', components: [], path: '' }],
      warnings: [],
    };
    const { s, api } = await paper(fakeApi({ validate: vi.fn(() => Promise.resolve(invalid)) }));
    await s().exportModel('json');
    expect(api.exportFile).not.toHaveBeenCalled();
    expect(s().message?.text).toBe('Not exported: The drawing has 1 problem: fix it first (see Problems).');
    s().setPendingInput(pendingKey('w1', 'inertia', 'value'), {
      component: 'w1',
      path: 'inertia',
      part: 'value',
      label: 'Inertia value',
      text: 'abc',
      message: 'Enter a number.',
    });
    expect(s().exportReadiness().pending).toBe(1);
    await s().exportModel('json');
    expect(s().message?.text).toMatch(/^Not exported: 1 value is not accepted/);
  });

  it('an empty drawing is not exported', async () => {
    const { s, api } = setup();
    await s().exportModel('json');
    expect(api.exportFile).not.toHaveBeenCalled();
    expect(s().message?.text).toBe('Not exported: The drawing is empty: add components first.');
  });
});
