// The one lifecycle of the editor's requests to the service (validation, compute, the expanded
// download, export, the shift-table analysis, the dynamics). Every kind of request runs the same
// way: a new request aborts the one of its kind before it, an answer (or failure) that is no
// longer the latest is never written, failures are explained in one shape (ComputeError), and
// every run has its own start time for the elapsed-time display.
import { ApiError, describeFailure, type ApiFailure } from '../api/client';
import type { Diagnostic } from '../model/types';

/** A failed request in plain words: a title, the service's message, its diagnostics. */
export interface ComputeError {
  title: string;
  message: string;
  code?: string;
  diagnostics?: Diagnostic[];
}

/** Where a request of one kind stands. */
export type RequestStatus = 'idle' | 'running' | 'done' | 'error';

/**
 * The part of the state that every request kind has, the same way, so that one running/cancel
 * block and one elapsed-time display serve them all.
 */
export interface RequestState {
  status: RequestStatus;
  /** When the present run started (`now()` at its start: a fresh time for every run). */
  startedAt?: number;
  error?: ComputeError;
  /** A word about the last run that is not an error (e.g. that it was cancelled). */
  notice?: string;
}

/** Error codes for which computing the numbers only is the way out. */
export const TOO_MUCH_SYMBOLIC = new Set(['computation_timeout', 'computation_too_large', 'response_too_large']);

/** A failure of a request to the service in plain words (a title, the service's message, its diagnostics). */
export function explainFailure(failure: ApiFailure): ComputeError {
  if (failure.kind !== 'http') return { title: 'No answer from the service', message: describeFailure(failure) };
  const body = failure.body;
  const code = body.code;
  switch (code) {
    case 'invalid_topology':
    case 'too_many_components':
      return {
        title: 'The drivetrain cannot be computed yet',
        message: body.message,
        code,
        diagnostics: [...(body.errors ?? []), ...(body.warnings ?? [])],
      };
    case 'computation_timeout':
      return { title: 'The computation took too long', message: body.message, code };
    case 'computation_too_large':
      return { title: 'The symbolic model is too large to compute', message: body.message, code };
    case 'response_too_large':
      return { title: 'The answer is too large to send', message: body.message, code };
    case 'worker_failed':
      return { title: 'The computation failed in the service', message: body.message, code };
    case 'service_busy':
      return { title: 'The service is busy', message: body.message, code };
    default:
      return { title: `The service refused the request (${code})`, message: body.message, code };
  }
}

/** An explained failure as one sentence for the message bar: title, message, then its errors. */
export function errorText(error: ComputeError): string {
  const details = (error.diagnostics ?? []).filter((d) => d.severity === 'error').map((d) => d.message);
  return [`${error.title}. ${error.message}`, ...details].join(' ');
}

/** What a request threw, as the API client's failure (anything but an ApiError counts as no answer). */
export function failureOf(thrown: unknown): ApiFailure {
  return thrown instanceof ApiError ? thrown.failure : { kind: 'network', message: String(thrown) };
}

/** One run of a request. */
export interface RequestRun {
  /** Aborted when the run is cancelled, dropped or replaced by a newer run. */
  readonly signal: AbortSignal;
  readonly startedAt: number;
  /** Is this still the latest run of its kind? A newer run or a drop makes it stale: nothing of it is written. */
  readonly current: boolean;
}

/** One kind of request (compute, analysis, …): at most one run is current at a time. */
export interface RequestKind {
  /** Start a run: the previous run of the kind is aborted and stale from now on. */
  start: () => RequestRun;
  /** Call `start` (a function that starts a run) after `delayMs`, unless the kind is dropped or scheduled again first. */
  later: (delayMs: number, start: () => void) => void;
  /** The user cancels: the running request is aborted but stays current, so its cancellation is written. */
  cancel: () => void;
  /** Abort and forget (a new document replaced the one it was for): nothing of the run is written. */
  drop: () => void;
  /** Is a run of the kind under way (started by runRequest and not ended)? */
  running: () => boolean;
  /** The run has ended (its answer, failure or cancellation handled): cancel no longer reaches it. */
  finish: (run: RequestRun) => void;
}

/** A kind of request whose runs are timed by `now` (milliseconds). */
export function requestKind(now: () => number): RequestKind {
  let latest: RequestRun | undefined;
  let controller: AbortController | undefined;
  let timer: ReturnType<typeof setTimeout> | undefined;

  const clearTimer = () => {
    if (timer !== undefined) clearTimeout(timer);
    timer = undefined;
  };

  return {
    start: () => {
      clearTimer();
      controller?.abort();
      const mine = new AbortController();
      controller = mine;
      const run: RequestRun = {
        signal: mine.signal,
        startedAt: now(),
        get current() {
          return latest === run;
        },
      };
      latest = run;
      return run;
    },
    later: (delayMs, start) => {
      clearTimer();
      timer = setTimeout(() => {
        timer = undefined;
        start();
      }, delayMs);
    },
    cancel: () => {
      controller?.abort();
    },
    drop: () => {
      clearTimer();
      controller?.abort();
      controller = undefined;
      latest = undefined;
    },
    running: () => controller !== undefined,
    finish: (run) => {
      if (latest === run) controller = undefined;
    },
  };
}

/** What a request does at each step of its run; the step handlers write the store. */
export interface RequestHandlers<T> {
  /** Send the request with the run's signal (it rejects when the signal aborts). */
  send: (run: RequestRun) => Promise<T>;
  /** Show the run as running (called at once, before the request is sent). */
  started?: (run: RequestRun) => void;
  /** The answer of the latest run. */
  answered: (answer: T, run: RequestRun) => void;
  /** The user cancelled the latest run (without this handler, a cancelled run writes nothing). */
  cancelled?: (run: RequestRun) => void;
  /** The latest run failed: the failure explained, and as the client reported it. */
  failed: (error: ComputeError, failure: ApiFailure, run: RequestRun) => void;
}

/**
 * Run one request of `kind`: abort the previous one, send, and hand the outcome to the
 * handlers only while the run is the latest of its kind (an old answer never overwrites a newer
 * one). A handler that throws counts as a failure of the run, as a failed download would.
 */
export async function runRequest<T>(kind: RequestKind, handlers: RequestHandlers<T>): Promise<void> {
  const run = kind.start();
  handlers.started?.(run);
  try {
    const answer = await handlers.send(run);
    if (run.current) handlers.answered(answer, run);
  } catch (thrown) {
    if (!run.current) return;
    const failure = failureOf(thrown);
    if (failure.kind === 'aborted') handlers.cancelled?.(run);
    else handlers.failed(explainFailure(failure), failure, run);
  } finally {
    kind.finish(run);
  }
}

/** The state of a run that starts: the previous state (its answer stays shown) running since `run.startedAt`, without its notice. */
export function runningState<S extends RequestState>(previous: S, run: RequestRun): S {
  const running: S = { ...previous, status: 'running', startedAt: run.startedAt };
  delete running.notice;
  return running;
}
