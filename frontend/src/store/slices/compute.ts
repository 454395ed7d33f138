// The compute slice: the model of the drawing (POST /model) with its symbolic form or not, the
// download of its expanded symbolic form, and how the symbolic view shows fixed numbers.
import { expandedFileName } from '../../model/files';
import { modelKey } from '../../model/document';
import { validationKey } from '../../model/shiftTable';
import type { DraftDocument, ModelResponse } from '../../model/types';
import { runningState, runRequest, type RequestState } from '../request';
import type { SliceCreator } from '../types';
import { refusedForPendingInputs } from './validation';
import { clearMessage } from './view';

export interface ComputeState extends RequestState {
  result?: ModelResponse;
  /** modelKey of the document the result belongs to. */
  resultKey?: string;
  resultDoc?: DraftDocument;
  /** validationKey and document of the drawing an error belongs to (it is stale once they differ). */
  errorKey?: string;
  errorDoc?: DraftDocument;
}

/** The download of the expanded symbolic form (POST /model?symbolic_form=expanded). */
export interface ExpandedDownloadState extends RequestState {
  /** bytes received so far, and the total when the service said it */
  received?: number;
  total?: number | null;
  fileName?: string;
}

export interface ComputeSlice {
  compute: ComputeState;
  expanded: ExpandedDownloadState;
  /** "Fixed numbers as decimals" in the symbolic view; null: the default for the result (decimalsByDefault). */
  decimals: boolean | null;
  includeSymbolic: boolean;

  runCompute: () => Promise<void>;
  cancelCompute: () => void;
  /** Download the expanded symbolic form of the shown result's document as a JSON file. */
  downloadExpanded: () => Promise<void>;
  cancelExpanded: () => void;
  setDecimals: (value: boolean | null) => void;
  setIncludeSymbolic: (value: boolean) => void;
}

/** The download's progress is written at most every 64 kB: the panel shows the amount, not every chunk. */
const PROGRESS_STEP = 65_536;

export const createComputeSlice: SliceCreator<ComputeSlice> = (ctx) => (set, get) => ({
  compute: { status: 'idle' },
  expanded: { status: 'idle' },
  decimals: null,
  includeSymbolic: true,

  runCompute: async () => {
    // Compute is the next action: an earlier message (a refusal since fixed, an info) is gone; its
    // outcome is shown in the results (a refusal in the message bar again)
    clearMessage(ctx);
    if (refusedForPendingInputs(ctx, 'Not computed')) return;
    const doc = get().history.present;
    const previous = get().compute;
    await runRequest(ctx.requests.compute, {
      started: (run) => set({ compute: runningState(previous, run) }),
      send: (run) => ctx.api.model(doc, { symbolic: get().includeSymbolic }, run.signal),
      answered: (result) => {
        const hasSymbolic = Object.values(result.matrices).some((m) => m.latex !== null);
        set({
          compute: { status: 'done', result, resultKey: modelKey(doc), resultDoc: doc },
          decimals: null,
          ...(hasSymbolic ? {} : { display: 'numeric' as const }),
        });
      },
      cancelled: () => {
        set({
          compute: previous.result
            ? { ...previous, status: 'done', notice: 'Computation cancelled; the results below are the previous ones.' }
            : { status: 'idle', notice: 'Computation cancelled.' },
        });
      },
      failed: (error) => {
        // the engine refuses a bad shift table too: fixing it makes the error stale
        set({ compute: { status: 'error', error, errorKey: validationKey(doc), errorDoc: doc } });
      },
    });
  },

  cancelCompute: () => {
    ctx.requests.compute.cancel();
  },

  downloadExpanded: async () => {
    const doc = get().compute.resultDoc;
    if (!doc) return;
    const fileName = expandedFileName(doc.name);
    let shown = 0;
    await runRequest(ctx.requests.expanded, {
      started: (run) => set({ expanded: { status: 'running', startedAt: run.startedAt, received: 0, total: null, fileName } }),
      send: (run) => {
        const onProgress = (received: number, total: number | null) => {
          if (!run.current) return;
          if (received - shown < PROGRESS_STEP && received !== total) return;
          shown = received;
          set({ expanded: { ...get().expanded, received, total } });
        };
        return ctx.api.modelFile(doc, { symbolic: true, symbolicForm: 'expanded' }, onProgress, run.signal);
      },
      answered: (blob) => {
        ctx.saveFile(blob, fileName);
        set({ expanded: { status: 'done', fileName, received: blob.size } });
      },
      cancelled: () => set({ expanded: { status: 'idle', notice: 'Download of the expanded form cancelled.' } }),
      failed: (error) => set({ expanded: { status: 'error', fileName, error } }),
    });
  },

  cancelExpanded: () => {
    ctx.requests.expanded.cancel();
  },

  setDecimals: (value) => set({ decimals: value }),
  setIncludeSymbolic: (value) => set({ includeSymbolic: value }),
});
