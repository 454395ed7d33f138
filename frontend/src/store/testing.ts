// Test helpers of the store tests (used by *.test.ts only): an API that answers at once, and
// storage in memory.
import { vi } from 'vitest';
import type { Api } from '../api/client';
import { example } from '../model/testing';
import type { ModelResponse, ValidateResponse } from '../model/types';
import type { StorageLike } from './editor';

/** An API whose every call succeeds at once: one preset (the paper example), no problems. */
export function fakeApi(overrides: Partial<Api> = {}): Api {
  const ok: ValidateResponse = { valid: true, errors: [], warnings: [] };
  return {
    presets: vi.fn(() => Promise.resolve([{ id: 'paper_fig3', name: 'Paper', description: '' }])),
    preset: vi.fn(() => Promise.resolve(example('paper_fig3'))),
    validate: vi.fn(() => Promise.resolve(ok)),
    model: vi.fn(() => Promise.resolve({ coordinates: [], matrices: {} } as unknown as ModelResponse)),
    modelFile: vi.fn(() => Promise.resolve(new Blob(['{}'], { type: 'application/json' }))),
    ...overrides,
  };
}

/** localStorage in memory; `data` shows what was stored. */
export function memoryStorage(initial: Record<string, string> = {}): StorageLike & { data: Record<string, string> } {
  const data = { ...initial };
  return {
    data,
    getItem: (k) => data[k] ?? null,
    setItem: (k, v) => {
      data[k] = v;
    },
  };
}
