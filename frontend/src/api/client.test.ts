import { afterEach, describe, expect, it, vi } from 'vitest';
import { api, ApiError, modelQuery, shiftTableQuery } from './client';

const doc = { schema_version: 1 as const, components: [] };

afterEach(() => {
  vi.unstubAllGlobals();
});

describe('POST /model', () => {
  it('query parameters', () => {
    expect(modelQuery({ symbolic: true })).toBe('');
    expect(modelQuery({ symbolic: false })).toBe('?symbolic=false');
    expect(modelQuery({ symbolic: true, symbolicForm: 'expanded' })).toBe('?symbolic_form=expanded');
    expect(modelQuery({ symbolic: false, symbolicForm: 'compact' })).toBe('?symbolic=false&symbolic_form=compact');
  });

  it('the expanded form as a file: streamed, with progress, never parsed', async () => {
    const text = '{"symbolic_form": "expanded", "definitions": [], "matrices": {}}';
    const fetch = vi.fn<(url: string, init: RequestInit) => Promise<Response>>(() =>
      Promise.resolve(
        new Response(text, { status: 200, headers: { 'Content-Type': 'application/json', 'Content-Length': String(text.length) } }),
      ),
    );
    vi.stubGlobal('fetch', fetch);
    const progress: [number, number | null][] = [];
    const blob = await api.modelFile(doc, { symbolic: true, symbolicForm: 'expanded' }, (r, t) => progress.push([r, t]));
    expect(fetch.mock.calls[0]?.[0]).toBe('/api/v1/model?symbolic_form=expanded');
    expect(fetch.mock.calls[0]?.[1]).toMatchObject({ method: 'POST', body: JSON.stringify(doc) });
    expect(await blob.text()).toBe(text);
    expect(progress.at(-1)).toEqual([text.length, text.length]);
  });

  it('failures of the file download carry the service\'s code and message', async () => {
    vi.stubGlobal(
      'fetch',
      vi.fn(() =>
        Promise.resolve(
          new Response(JSON.stringify({ code: 'response_too_large', message: 'The answer would be 80 MB.' }), { status: 422 }),
        ),
      ),
    );
    const error = await api.modelFile(doc, { symbolic: true, symbolicForm: 'expanded' }).catch((e: unknown) => e);
    expect(error).toBeInstanceOf(ApiError);
    expect((error as ApiError).failure).toEqual({
      kind: 'http',
      status: 422,
      body: { code: 'response_too_large', message: 'The answer would be 80 MB.' },
    });
    expect((error as ApiError).message).toBe('The answer would be 80 MB.');
  });

  it('a model answer with the new fields', async () => {
    const answer = {
      symbolic_form: 'compact',
      definitions: [{ name: 'Delta_1', symbolic: 'J_a + J_b', latex: 'J_{a} + J_{b}', coordinates: ['a', 'b'] }],
      matrices: {},
    };
    vi.stubGlobal('fetch', vi.fn(() => Promise.resolve(new Response(JSON.stringify(answer), { status: 200 }))));
    const result = await api.model(doc, { symbolic: true });
    expect(result.symbolic_form).toBe('compact');
    expect(result.definitions[0]?.coordinates).toEqual(['a', 'b']);
  });

  it('503 worker_failed', async () => {
    vi.stubGlobal(
      'fetch',
      vi.fn(() =>
        Promise.resolve(new Response(JSON.stringify({ code: 'worker_failed', message: 'A worker stopped.' }), { status: 503 })),
      ),
    );
    await expect(api.model(doc, { symbolic: true })).rejects.toMatchObject({
      failure: { kind: 'http', status: 503, body: { code: 'worker_failed' } },
    });
  });
});

describe('POST /shift-table', () => {
  it('query parameters', () => {
    expect(shiftTableQuery({})).toBe('');
    expect(shiftTableQuery({ input: 'input', output: 'output' })).toBe('?input=input&output=output');
    expect(shiftTableQuery({ input: 'in', enumerate: true, models: true })).toBe('?input=in&enumerate=true&models=true');
    expect(shiftTableQuery({ input: undefined, enumerate: false })).toBe('');
  });

  it('posts the document and reads the answer', async () => {
    const answer = { input: 'a', output: 'b', shift_elements: [], shafts: ['a', 'b'], gears: [], steps: [], spread: null, warnings: [] };
    const fetch = vi.fn<(url: string, init: RequestInit) => Promise<Response>>(() =>
      Promise.resolve(new Response(JSON.stringify(answer), { status: 200 })),
    );
    vi.stubGlobal('fetch', fetch);
    expect(await api.shiftTable(doc, { input: 'a', output: 'b', enumerate: true })).toEqual(answer);
    expect(fetch.mock.calls[0]?.[0]).toBe('/api/v1/shift-table?input=a&output=b&enumerate=true');
    expect(fetch.mock.calls[0]?.[1]).toMatchObject({ method: 'POST', body: JSON.stringify(doc) });
  });
});

describe('POST /analysis', () => {
  it('posts the request (document and parts) and reads the answer', async () => {
    const answer = { states: [], coordinates: [], inputs: [], outputs: [], modes: [], frequency_response: null, time_response: null, shift: null, warnings: [] };
    const fetch = vi.fn<(url: string, init: RequestInit) => Promise<Response>>(() =>
      Promise.resolve(new Response(JSON.stringify(answer), { status: 200 })),
    );
    vi.stubGlobal('fetch', fetch);
    const body = { topology: doc, modes: true, frequency_response: { points: 200 }, time_response: null, shift: null };
    expect(await api.analysis(body)).toEqual(answer);
    expect(fetch.mock.calls[0]?.[0]).toBe('/api/v1/analysis');
    expect(fetch.mock.calls[0]?.[1]).toMatchObject({ method: 'POST', body: JSON.stringify(body) });
  });
});

describe('POST /export', () => {
  it('the file as a Blob (bytes kept) with its Content-Disposition', async () => {
    const bytes = new Uint8Array([0x50, 0x4b, 0x03, 0x04, 0x00, 0xff, 0x80]);
    const fetch = vi.fn<(url: string, init: RequestInit) => Promise<Response>>(() =>
      Promise.resolve(
        new Response(bytes, {
          status: 200,
          headers: { 'Content-Type': 'application/octet-stream', 'Content-Disposition': 'attachment; filename="x.fmu"' },
        }),
      ),
    );
    vi.stubGlobal('fetch', fetch);
    const file = await api.exportFile(doc, 'python-control');
    expect(fetch.mock.calls[0]?.[0]).toBe('/api/v1/export?format=python-control');
    expect(fetch.mock.calls[0]?.[1]).toMatchObject({ method: 'POST', body: JSON.stringify(doc) });
    expect(file.disposition).toBe('attachment; filename="x.fmu"');
    expect(new Uint8Array(await file.blob.arrayBuffer())).toEqual(bytes);
  });

  it('a refusal carries the service\'s code and message', async () => {
    vi.stubGlobal(
      'fetch',
      vi.fn(() =>
        Promise.resolve(new Response(JSON.stringify({ code: 'invalid_request', message: 'J_1 has no value.' }), { status: 422 })),
      ),
    );
    const error = await api.exportFile(doc, 'matlab').catch((e: unknown) => e);
    expect(error).toBeInstanceOf(ApiError);
    expect((error as ApiError).message).toBe('J_1 has no value.');
  });
});
