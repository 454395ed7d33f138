// The one request lifecycle of the store (request.ts): a new run aborts the previous one of its
// kind, an old answer never overwrites a newer one, cancel and drop, errors in one shape, a
// fresh start time per run; and the store's request kinds using it.
import { describe, expect, it, vi } from 'vitest';
import { ApiError, type ServedFile } from '../api/client';
import { example } from '../model/testing';
import type { ModelResponse } from '../model/types';
import {
  errorText,
  failureOf,
  requestKind,
  runningState,
  runRequest,
  type ComputeError,
  type RequestHandlers,
  type RequestState,
} from './request';
import { answerLater, editorSetup, fakeApi, fakeTimersInEachTest } from './testing';

fakeTimersInEachTest();

/** Handlers that record what happened to a run, with a request answered by hand. */
function recorder<T>() {
  const events: string[] = [];
  const answers: ((value: T) => void)[] = [];
  const failures: ((thrown: unknown) => void)[] = [];
  const handlers = (name: string): RequestHandlers<T> => ({
    send: (run) =>
      new Promise<T>((resolve, reject) => {
        answers.push(resolve);
        failures.push(reject);
        run.signal.addEventListener('abort', () => {
          reject(new ApiError({ kind: 'aborted' }));
        });
      }),
    started: (run) => events.push(`${name} started at ${String(run.startedAt)}`),
    answered: (answer) => events.push(`${name} answered ${String(answer)}`),
    cancelled: () => events.push(`${name} cancelled`),
    failed: (error) => events.push(`${name} failed: ${error.title}: ${error.message}`),
  });
  return { events, answers, failures, handlers };
}

function clock() {
  let t = 0;
  return () => (t += 1000);
}

describe('requestKind and runRequest', () => {
  it('a new run aborts the previous one; each run has its own start time', () => {
    const kind = requestKind(clock());
    const first = kind.start();
    expect(first.current).toBe(true);
    const second = kind.start();
    expect(first.signal.aborted).toBe(true);
    expect(first.current).toBe(false);
    expect(second.current).toBe(true);
    expect(second.signal.aborted).toBe(false);
    expect([first.startedAt, second.startedAt]).toEqual([1000, 2000]);
  });

  it('an old answer never overwrites a newer one, whichever comes first', async () => {
    const kind = requestKind(clock());
    const r = recorder<string>();
    const one = runRequest(kind, { ...r.handlers('one'), send: () => new Promise<string>((ok) => r.answers.push(ok)) });
    const two = runRequest(kind, r.handlers('two'));
    r.answers[1]?.('B');
    await two;
    r.answers[0]?.('A'); // the first answer comes last: ignored
    await one;
    expect(r.events).toEqual(['one started at 1000', 'two started at 2000', 'two answered B']);

    const three = runRequest(kind, { ...r.handlers('three'), send: () => new Promise<string>((ok) => r.answers.push(ok)) });
    const four = runRequest(kind, r.handlers('four'));
    r.answers[2]?.('C'); // the older answer comes first: ignored too
    await three;
    r.answers[3]?.('D');
    await four;
    expect(r.events.slice(3)).toEqual(['three started at 3000', 'four started at 4000', 'four answered D']);
  });

  it('a failure of a replaced run is not written either', async () => {
    const kind = requestKind(clock());
    const r = recorder<string>();
    const one = runRequest(kind, { ...r.handlers('one'), send: () => new Promise<string>((_ok, fail) => r.failures.push(fail)) });
    const two = runRequest(kind, r.handlers('two'));
    r.failures[0]?.(new ApiError({ kind: 'network', message: 'Failed to fetch' }));
    await one;
    r.answers[0]?.('B');
    await two;
    expect(r.events).toEqual(['one started at 1000', 'two started at 2000', 'two answered B']);
  });

  it('cancel aborts the run and writes its cancellation; without a handler, nothing', async () => {
    const kind = requestKind(clock());
    const r = recorder<string>();
    const one = runRequest(kind, r.handlers('one'));
    expect(kind.running()).toBe(true);
    kind.cancel();
    await one;
    expect(kind.running()).toBe(false);
    expect(r.events).toEqual(['one started at 1000', 'one cancelled']);

    const two = runRequest(kind, { ...r.handlers('two'), cancelled: undefined });
    kind.cancel();
    await two;
    expect(r.events.slice(2)).toEqual(['two started at 2000']);
    // a cancel after the run ended reaches nothing
    kind.cancel();
  });

  it('drop aborts and forgets the run: neither its answer nor its cancellation is written', async () => {
    const kind = requestKind(clock());
    const r = recorder<string>();
    const one = runRequest(kind, r.handlers('one'));
    kind.drop();
    expect(kind.running()).toBe(false);
    await one;
    const two = runRequest(kind, { ...r.handlers('two'), send: () => new Promise<string>((ok) => r.answers.push(ok)) });
    kind.drop();
    r.answers[1]?.('late');
    await two;
    expect(r.events).toEqual(['one started at 1000', 'two started at 2000']);
  });

  it('explains failures in one shape: the service refusing, no answer, anything else thrown', async () => {
    const kind = requestKind(clock());
    const errors: ComputeError[] = [];
    const failWith = (thrown: unknown) =>
      runRequest(kind, {
        send: () => Promise.reject(thrown as Error),
        answered: () => undefined,
        failed: (error, failure) => {
          errors.push(error);
          expect(failure).toEqual(failureOf(thrown));
        },
      });
    await failWith(new ApiError({ kind: 'http', status: 422, body: { code: 'computation_timeout', message: 'took 30 s' } }));
    await failWith(new ApiError({ kind: 'network', message: 'Failed to fetch' }));
    await failWith(new TypeError('boom'));
    expect(errors).toEqual([
      { title: 'The computation took too long', message: 'took 30 s', code: 'computation_timeout' },
      { title: 'No answer from the service', message: 'The Gearspace service cannot be reached (Failed to fetch). Is it running?' },
      { title: 'No answer from the service', message: 'The Gearspace service cannot be reached (TypeError: boom). Is it running?' },
    ]);
    expect(failureOf(new ApiError({ kind: 'aborted' }))).toEqual({ kind: 'aborted' });
  });

  it('an answer its handler cannot take counts as a failure of the run', async () => {
    const kind = requestKind(clock());
    const failed = vi.fn();
    await runRequest(kind, {
      send: () => Promise.resolve('x'),
      answered: () => {
        throw new Error('disk full');
      },
      failed,
    });
    expect(failed).toHaveBeenCalledWith(
      { title: 'No answer from the service', message: 'The Gearspace service cannot be reached (Error: disk full). Is it running?' },
      { kind: 'network', message: 'Error: disk full' },
      expect.anything(),
    );
  });

  it('later waits, and a newer schedule, a start or a drop replaces what waits', () => {
    const kind = requestKind(clock());
    const started: string[] = [];
    kind.later(300, () => started.push('a'));
    vi.advanceTimersByTime(200);
    kind.later(300, () => started.push('b'));
    vi.advanceTimersByTime(200);
    expect(started).toEqual([]);
    vi.advanceTimersByTime(100);
    expect(started).toEqual(['b']);
    kind.later(300, () => started.push('c'));
    kind.drop();
    kind.later(300, () => started.push('d'));
    kind.start();
    vi.advanceTimersByTime(1000);
    expect(started).toEqual(['b']);
  });

  it('runningState keeps what the previous state shows, from a fresh start, without its notice', () => {
    const run = requestKind(() => 42).start();
    const previous: RequestState & { answer?: string } = { status: 'done', answer: 'x', notice: 'cancelled', startedAt: 1 };
    expect(runningState(previous, run)).toEqual({ status: 'running', answer: 'x', startedAt: 42 });
    expect(previous.notice).toBe('cancelled');
  });

  it('errorText says an error in one sentence with the errors among its diagnostics', () => {
    expect(
      errorText({
        title: 'The drivetrain cannot be computed yet',
        message: 'bad',
        diagnostics: [
          { code: 'missing_port', severity: 'error', message: 'w1 is not wired.', components: [], path: '' },
          { code: 'missing_values', severity: 'warning', message: 'J has no value.', components: [], path: '' },
        ],
      }),
    ).toBe('The drivetrain cannot be computed yet. bad w1 is not wired.');
  });
});

describe("the store's requests", () => {
  const result = { coordinates: ['w1'], matrices: {} } as unknown as ModelResponse;

  it('every run of a request kind has a fresh start time', async () => {
    let t = 0;
    const model = vi.fn((_d: unknown, _o: unknown, signal?: AbortSignal) => answerLater<ModelResponse>(signal));
    const { s } = editorSetup({ api: fakeApi({ model }), now: () => (t += 1000) });
    s().loadDocument(example('paper_fig3'));
    const first = s().runCompute();
    const firstStart = s().compute.startedAt;
    const second = s().runCompute(); // replaces the first
    expect(s().compute.status).toBe('running');
    expect(s().compute.startedAt).toBeGreaterThan(firstStart ?? Infinity);
    await first;
    expect(s().compute.status).toBe('running'); // the first's abort is not written
    s().cancelCompute();
    await second;
    expect(s().compute).toEqual({ status: 'idle', notice: 'Computation cancelled.' });
  });

  it('an answer for the drawing before a load is not written over the new drawing', async () => {
    let answer: (r: ModelResponse) => void = () => undefined;
    // a service that answers even though the request was aborted
    const model = vi.fn(() => new Promise<ModelResponse>((ok) => (answer = ok)));
    const { s } = editorSetup({ api: fakeApi({ model }) });
    s().loadDocument(example('paper_fig3'));
    const running = s().runCompute();
    s().loadDocument(example('ravigneaux'));
    answer(result);
    await running;
    expect(s().compute).toEqual({ status: 'idle' });
  });

  it('an old compute answer never overwrites the newer one', async () => {
    const answers: ((r: ModelResponse) => void)[] = [];
    const model = vi.fn(() => new Promise<ModelResponse>((ok) => answers.push(ok)));
    const { s } = editorSetup({ api: fakeApi({ model }) });
    s().loadDocument(example('paper_fig3'));
    const first = s().runCompute();
    s().setMeta({ name: 'renamed' });
    const second = s().runCompute();
    answers[1]?.({ ...result, coordinates: ['new'] });
    await second;
    answers[0]?.(result);
    await first;
    expect(s().compute.result?.coordinates).toEqual(['new']);
    expect(s().compute.resultDoc?.name).toBe('renamed');
  });

  it('export is a request like the others: running since, cancel, done', async () => {
    let t = 0;
    const exportFile = vi.fn((_d: unknown, _f: unknown, signal?: AbortSignal) => answerLater<ServedFile>(signal));
    const { s, files } = editorSetup({ api: fakeApi({ exportFile }), now: () => (t += 1000), validateDelayMs: 0 });
    await s().loadPreset('paper_fig3');
    await vi.advanceTimersByTimeAsync(10);
    const running = s().exportModel('json');
    expect(s().exportRequest).toEqual({ status: 'running', startedAt: t, format: 'json' });
    expect(s().exporting).toBe('json');
    s().cancelExport();
    await running;
    expect(s().exporting).toBeNull();
    expect(s().exportRequest).toEqual({ status: 'idle', format: 'json', notice: 'Export cancelled.' });
    expect(s().message).toEqual({ kind: 'info', text: 'Export cancelled.' });
    expect(files).toEqual([]);

    exportFile.mockImplementationOnce(() => Promise.resolve({ blob: new Blob(['{}']), disposition: null }));
    await s().exportModel('json');
    expect(s().exportRequest).toEqual({ status: 'done', format: 'json' });
    expect(files).toHaveLength(1);
  });
});
