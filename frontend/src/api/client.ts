// The Gearspace HTTP API (same origin; the Vite dev server proxies /api).
import type {
  AnalysisAnswer,
  AnalysisRequest,
  DraftDocument,
  ErrorBody,
  ModelResponse,
  PresetSummary,
  ShiftTableAnswer,
  SymbolicForm,
  ValidateResponse,
} from '../model/types';
import type { ExportFormat } from '../model/exports';

export const API_BASE = '/api/v1';

export type ApiFailure =
  | { kind: 'aborted' }
  | { kind: 'network'; message: string }
  | { kind: 'http'; status: number; body: ErrorBody }
  | { kind: 'bad_response'; status: number; message: string };

export class ApiError extends Error {
  readonly failure: ApiFailure;
  constructor(failure: ApiFailure) {
    super(describeFailure(failure));
    this.failure = failure;
    this.name = 'ApiError';
  }
}

export function describeFailure(f: ApiFailure): string {
  switch (f.kind) {
    case 'aborted':
      return 'Cancelled.';
    case 'network':
      return `The Gearspace service cannot be reached (${f.message}). Is it running?`;
    case 'http':
      return f.body.message;
    case 'bad_response':
      return `The service answered with status ${String(f.status)} but an unreadable body (${f.message}).`;
  }
}

function isErrorResponse(v: unknown): v is ErrorBody {
  return (
    typeof v === 'object' &&
    v !== null &&
    typeof (v as { code?: unknown }).code === 'string' &&
    typeof (v as { message?: unknown }).message === 'string'
  );
}

/** fetch, with every failure as an ApiError; the response when it is 2xx. */
async function send(path: string, init: RequestInit): Promise<Response> {
  let response: Response;
  try {
    response = await fetch(`${API_BASE}${path}`, {
      ...init,
      headers: { Accept: 'application/json', ...(init.body ? { 'Content-Type': 'application/json' } : {}) },
    });
  } catch (e) {
    if (init.signal?.aborted) throw new ApiError({ kind: 'aborted' });
    throw new ApiError({ kind: 'network', message: e instanceof Error ? e.message : String(e) });
  }
  if (response.ok) return response;
  const body = await readJson(response, init);
  if (isErrorResponse(body)) throw new ApiError({ kind: 'http', status: response.status, body });
  throw new ApiError({ kind: 'bad_response', status: response.status, message: 'no error code' });
}

/** The body as JSON; an aborted read or a body that is not JSON is an ApiError. */
async function readJson(response: Response, init: RequestInit): Promise<unknown> {
  try {
    return (await response.json()) as unknown;
  } catch (e) {
    if (init.signal?.aborted) throw new ApiError({ kind: 'aborted' });
    throw new ApiError({
      kind: 'bad_response',
      status: response.status,
      message: e instanceof Error ? e.message : String(e),
    });
  }
}

async function request<T>(path: string, init: RequestInit = {}): Promise<T> {
  const response = await send(path, init);
  return (await readJson(response, init)) as T;
}

/** Progress of a download: bytes received, and the total when the service said it. */
export type Progress = (received: number, total: number | null) => void;

/** The body of a 2xx answer as a Blob, read chunk by chunk (reporting progress), never parsed. */
async function fetchBlob(path: string, init: RequestInit, onProgress?: Progress): Promise<Blob> {
  const response = await send(path, init);
  const type = response.headers.get('Content-Type') ?? 'application/json';
  // A compressed answer's Content-Length counts the compressed bytes; the stream gives them unpacked.
  const compressed = (response.headers.get('Content-Encoding') ?? 'identity') !== 'identity';
  const length = Number(response.headers.get('Content-Length') ?? '');
  const total = !compressed && Number.isFinite(length) && length > 0 ? length : null;
  try {
    if (!response.body) {
      const blob = await response.blob();
      onProgress?.(blob.size, total);
      return blob;
    }
    const reader = response.body.getReader();
    const chunks: BlobPart[] = [];
    let received = 0;
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      chunks.push(value);
      received += value.byteLength;
      onProgress?.(received, total);
    }
    return new Blob(chunks, { type });
  } catch (e) {
    if (init.signal?.aborted) throw new ApiError({ kind: 'aborted' });
    throw new ApiError({ kind: 'network', message: e instanceof Error ? e.message : String(e) });
  }
}

/** A file the service answered: its bytes, and its Content-Disposition header (null: none). */
export interface ServedFile {
  blob: Blob;
  disposition: string | null;
}

/** The body of a 2xx answer as a Blob (binary files survive) with its Content-Disposition. */
async function fetchFile(path: string, init: RequestInit): Promise<ServedFile> {
  const response = await send(path, init);
  const disposition = response.headers.get('Content-Disposition');
  try {
    return { blob: await response.blob(), disposition };
  } catch (e) {
    if (init.signal?.aborted) throw new ApiError({ kind: 'aborted' });
    throw new ApiError({ kind: 'network', message: e instanceof Error ? e.message : String(e) });
  }
}

export interface ModelOptions {
  symbolic: boolean;
  /** compact (the service's default: named subexpressions such as Delta_1) or expanded */
  symbolicForm?: SymbolicForm;
}

/** The query of POST /model: ?symbolic=false, ?symbolic_form=expanded. */
export function modelQuery(options: ModelOptions): string {
  const params: string[] = [];
  if (!options.symbolic) params.push('symbolic=false');
  if (options.symbolicForm) params.push(`symbolic_form=${options.symbolicForm}`);
  return params.length ? `?${params.join('&')}` : '';
}

export interface ShiftTableOptions {
  /** the rigid shafts the drive enters and leaves (else the document's shift_table says them) */
  input?: string | undefined;
  output?: string | undefined;
  /** every combination of engaged shift elements, not only the table's gears */
  enumerate?: boolean;
  /** the model of every gear as well */
  models?: boolean;
}

/** The query of POST /shift-table: ?input=…&output=…&enumerate=true&models=true. */
export function shiftTableQuery(options: ShiftTableOptions): string {
  const params = new URLSearchParams();
  if (options.input) params.set('input', options.input);
  if (options.output) params.set('output', options.output);
  if (options.enumerate) params.set('enumerate', 'true');
  if (options.models) params.set('models', 'true');
  const text = params.toString();
  return text ? `?${text}` : '';
}

export const api = {
  presets: (signal?: AbortSignal) => request<PresetSummary[]>('/presets', { signal: signal ?? null }),
  preset: (id: string, signal?: AbortSignal) =>
    request<unknown>(`/presets/${encodeURIComponent(id)}`, { signal: signal ?? null }),
  validate: (doc: DraftDocument, signal?: AbortSignal) =>
    request<ValidateResponse>('/validate', { method: 'POST', body: JSON.stringify(doc), signal: signal ?? null }),
  model: (doc: DraftDocument, options: ModelOptions, signal?: AbortSignal) =>
    request<ModelResponse>(`/model${modelQuery(options)}`, {
      method: 'POST',
      body: JSON.stringify(doc),
      signal: signal ?? null,
    }),
  /**
   * The transmission analysis (docs/transmission.md): the gears of the document's shift table, or every
   * combination. POST /shift-table (the deprecated /modes answers the same under `modes`).
   */
  shiftTable: (doc: DraftDocument, options: ShiftTableOptions, signal?: AbortSignal) =>
    request<ShiftTableAnswer>(`/shift-table${shiftTableQuery(options)}`, {
      method: 'POST',
      body: JSON.stringify(doc),
      signal: signal ?? null,
    }),
  /** The dynamics (docs/dynamics.md): modes, frequency and time responses, a shift; numeric only. */
  analysis: (body: AnalysisRequest, signal?: AbortSignal) =>
    request<AnalysisAnswer>('/analysis', {
      method: 'POST',
      body: JSON.stringify(body),
      signal: signal ?? null,
    }),
  /** The answer of POST /model as a file (not parsed: it may be megabytes). */
  modelFile: (doc: DraftDocument, options: ModelOptions, onProgress?: Progress, signal?: AbortSignal) =>
    fetchBlob(
      `/model${modelQuery(options)}`,
      { method: 'POST', body: JSON.stringify(doc), signal: signal ?? null },
      onProgress,
    ),
  /** POST /export?format=F: the model as a file for another tool (read as a Blob, never parsed). */
  exportFile: (doc: DraftDocument, format: ExportFormat, signal?: AbortSignal) =>
    fetchFile(`/export?format=${encodeURIComponent(format)}`, {
      method: 'POST',
      body: JSON.stringify(doc),
      signal: signal ?? null,
    }),
};

export type Api = typeof api;
