// The validation slice: the service's check of the drawing (POST /validate, 300 ms after the
// last change), the worst severity per component, and the texts the inspector did not accept.
import { describeFailure } from '../../api/client';
import {
  pendingDiagnostics,
  pendingSummary,
  prunePending,
  type PendingInput,
  type PendingInputs,
} from '../../model/inputs';
import { severityByComponent, type Severity } from '../../model/problems';
import { validationKey } from '../../model/shiftTable';
import type { Diagnostic, DraftDocument } from '../../model/types';
import { runRequest } from '../request';
import type { EditorContext, SliceCreator } from '../types';

export interface ValidationState {
  status: 'idle' | 'pending' | 'done' | 'unavailable';
  errors: Diagnostic[];
  warnings: Diagnostic[];
  message?: string;
  /** The document that was validated (paths point into it). */
  doc?: DraftDocument;
  key?: string;
}

export interface ValidationSlice {
  validation: ValidationState;
  problemSeverity: Record<string, Severity>;
  /**
   * Texts typed into the inspector that are not accepted (by pendingKey): not part of the
   * document, so not undo steps; each is an error in Problems and on the canvas, and Compute
   * refuses while there is one. Kept while its field exists (across selection changes, undo and
   * redo); dropped on Reset, a valid value, when its component or parameter goes, or on New/Open.
   */
  pendingInputs: PendingInputs;

  /** Keep (or, with null, drop) a text a field did not accept. */
  setPendingInput: (key: string, input: PendingInput | null) => void;
  /** Validate the present document (at start, or to retry after a network error). */
  revalidate: () => void;
}

/** The worst severity per component: the validation's diagnostics and the pending inputs. */
function severities(ctx: EditorContext, diagnostics: readonly Diagnostic[], doc: DraftDocument | undefined) {
  const pending = pendingDiagnostics(ctx.get().pendingInputs, ctx.get().history.present.components);
  return Object.fromEntries(severityByComponent([...pending, ...diagnostics], doc));
}

/** Recompute the severities per component (after the pending inputs changed). */
export function refreshSeverity(ctx: EditorContext): void {
  const v = ctx.get().validation;
  ctx.set({ problemSeverity: severities(ctx, v.status === 'done' ? [...v.errors, ...v.warnings] : [], v.doc) });
}

/** Drop the pending inputs whose field is gone from the present document. */
export function prunePendingInputs(ctx: EditorContext): void {
  const pending = ctx.get().pendingInputs;
  const kept = prunePending(pending, ctx.get().history.present.components);
  if (kept !== pending) {
    ctx.set({ pendingInputs: kept });
    refreshSeverity(ctx);
  }
}

/**
 * Refuse a request while the inspector holds a text it did not accept: true (and a message
 * starting with `refusal`, e.g. "Not computed") when refused.
 */
export function refusedForPendingInputs(ctx: EditorContext, refusal: string): boolean {
  const pending = ctx.get().pendingInputs;
  if (Object.keys(pending).length === 0) return false;
  ctx.set({
    message: {
      kind: 'error',
      text: `${refusal}: ${pendingSummary(pending)} is not accepted. Fix it or press its Reset in the inspector (see Problems).`,
      about: 'pending-inputs',
    },
  });
  return true;
}

async function runValidation(ctx: EditorContext, doc: DraftDocument, key: string): Promise<void> {
  await runRequest(ctx.requests.validation, {
    send: (run) => ctx.api.validate(doc, run.signal),
    answered: (result) => {
      ctx.set({
        validation: { status: 'done', errors: result.errors, warnings: result.warnings, doc, key },
        problemSeverity: severities(ctx, [...result.errors, ...result.warnings], doc),
      });
    },
    failed: (_error, failure) => {
      ctx.set({
        validation: { status: 'unavailable', errors: [], warnings: [], message: describeFailure(failure), doc, key },
        problemSeverity: severities(ctx, [], doc),
      });
    },
  });
}

/** Validate `doc` after the delay, unless it was validated (or is pending) already. */
export function scheduleValidation(ctx: EditorContext, doc: DraftDocument): void {
  // the shift table does not change the model, but the engine checks it too
  const key = validationKey(doc);
  const current = ctx.get().validation;
  if (current.key === key && (current.status === 'done' || current.status === 'pending')) return;
  ctx.requests.validation.drop();
  if (doc.components.length === 0) {
    ctx.set({
      validation: { status: 'idle', errors: [], warnings: [], doc, key },
      problemSeverity: severities(ctx, [], doc),
    });
    return;
  }
  ctx.set({ validation: { ...current, status: 'pending', key } });
  ctx.requests.validation.later(ctx.validateDelayMs, () => void runValidation(ctx, doc, key));
}

export const createValidationSlice: SliceCreator<ValidationSlice> = (ctx) => (set, get) => ({
  validation: { status: 'idle', errors: [], warnings: [] },
  problemSeverity: {},
  pendingInputs: {},

  setPendingInput: (key, input) => {
    const pending = get().pendingInputs;
    if (input === null) {
      if (!(key in pending)) return;
      set({ pendingInputs: Object.fromEntries(Object.entries(pending).filter(([k]) => k !== key)) });
    } else {
      const old = pending[key];
      if (old?.text === input.text && old.message === input.message) return;
      set({ pendingInputs: { ...pending, [key]: input } });
    }
    // the refusal's cause is gone with the last value not accepted: so is its message
    if (Object.keys(get().pendingInputs).length === 0 && get().message?.about === 'pending-inputs') set({ message: null });
    refreshSeverity(ctx);
  },

  revalidate: () => {
    const validation = { ...get().validation };
    delete validation.key;
    set({ validation });
    scheduleValidation(ctx, get().history.present);
  },
});
