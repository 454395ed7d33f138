// The analysis slice: the dynamics of the drawing (POST /analysis, numeric: modes, frequency and
// time responses, a shift) with the Analysis tab's settings, and the selected mode's shape as
// marks on the canvas's shafts. Not part of the document.
import { modelKey } from '../../model/document';
import {
  analysisKeys,
  analysisRequest,
  DEFAULT_ANALYSIS_OPTIONS,
  modeMarks,
  requestProblem,
  stateKinds,
  type AnalysisOptions,
  type ModeMark,
} from '../../model/analysis';
import type { AnalysisAnswer, DraftDocument } from '../../model/types';
import { runningState, runRequest, type RequestState } from '../request';
import type { EditorContext, SliceCreator } from '../types';
import { refusedForPendingInputs } from './validation';

/**
 * The dynamics of the drawing (POST /analysis, numeric): modes, frequency and time responses, a
 * shift. Not part of the document.
 */
export interface AnalysisState extends RequestState {
  answer?: AnalysisAnswer;
  /** modelKey and settingsKey of what the answer was computed for (stale once they differ) */
  answerModel?: string;
  answerSettings?: string;
  answerDoc?: DraftDocument;
  errorModel?: string;
  errorSettings?: string;
  errorDoc?: DraftDocument;
  /** modelKey of the drawing whose analysis was cancelled (not started again by itself) */
  cancelledModel?: string;
}

/** The mode of the answer shown on the canvas (its shape as marks on the shafts), animated or not. */
export interface AnalysisView {
  selectedMode: number | null;
  animate: boolean;
  /** the selected mode's marks by shaft id (null: none shown) */
  marks: Record<string, ModeMark> | null;
}

export interface AnalysisSlice {
  analysis: AnalysisState;
  /** the Analysis tab's settings (time response, shift) */
  analysisOptions: AnalysisOptions;
  analysisView: AnalysisView;

  setAnalysisOptions: (patch: Partial<AnalysisOptions>) => void;
  /** POST /analysis of the present drawing with the tab's settings. */
  runAnalysis: () => Promise<void>;
  cancelAnalysis: () => void;
  /** Show a mode of the answer on the canvas (null: none; the same again: none). */
  selectAnalysisMode: (index: number | null) => void;
  setAnalysisAnimate: (on: boolean) => void;
}

/** A mode shape on the canvas is of the analysed model: it goes when the present model is another. */
export function dropStaleModeMarks(ctx: EditorContext): void {
  const view = ctx.get().analysisView;
  if (view.marks !== null && modelKey(ctx.get().history.present) !== ctx.get().analysis.answerModel) {
    ctx.set({ analysisView: { ...view, selectedMode: null, marks: null } });
  }
}

export const createAnalysisSlice: SliceCreator<AnalysisSlice> = (ctx) => (set, get) => ({
  analysis: { status: 'idle' },
  analysisOptions: DEFAULT_ANALYSIS_OPTIONS,
  analysisView: { selectedMode: null, animate: false, marks: null },

  setAnalysisOptions: (patch) => set({ analysisOptions: { ...get().analysisOptions, ...patch } }),

  runAnalysis: async () => {
    if (refusedForPendingInputs(ctx, 'Not analysed')) return;
    const options = get().analysisOptions;
    const doc = get().history.present;
    const keys = analysisKeys(doc, options);
    const problem = requestProblem(doc, options);
    if (problem !== null) {
      const failed: AnalysisState = {
        ...get().analysis,
        status: 'error',
        error: { title: 'The settings of the analysis are not complete', message: problem },
        errorModel: keys.model,
        errorSettings: keys.settings,
        errorDoc: doc,
      };
      delete failed.notice;
      set({ analysis: failed });
      return;
    }
    const previous = get().analysis;
    await runRequest(ctx.requests.analysis, {
      started: (run) => {
        const running = runningState(previous, run);
        delete running.cancelledModel;
        set({ analysis: running });
      },
      send: (run) => ctx.api.analysis(analysisRequest(doc, options), run.signal),
      answered: (answer) => {
        set({
          analysis: { status: 'done', answer, answerModel: keys.model, answerSettings: keys.settings, answerDoc: doc },
        });
        // the selected mode stays selected when the new answer has it
        const view = get().analysisView;
        const mode = view.selectedMode === null ? undefined : answer.modes?.[view.selectedMode];
        set({
          analysisView: mode
            ? { ...view, marks: modeMarks(mode, stateKinds(answer)) }
            : { ...view, selectedMode: null, marks: null },
        });
      },
      cancelled: () => {
        const restored: AnalysisState = {
          ...previous,
          status: previous.answer ? 'done' : 'idle',
          notice: previous.answer ? 'Analysis cancelled; the results below are the previous ones.' : 'Analysis cancelled.',
          cancelledModel: keys.model,
        };
        delete restored.error;
        set({ analysis: restored });
      },
      failed: (error) => {
        const failed: AnalysisState = {
          ...previous,
          status: 'error',
          error,
          errorModel: keys.model,
          errorSettings: keys.settings,
          errorDoc: doc,
        };
        delete failed.notice;
        set({ analysis: failed });
      },
    });
  },

  cancelAnalysis: () => {
    ctx.requests.analysis.cancel();
  },

  selectAnalysisMode: (index) => {
    const view = get().analysisView;
    // the modes of another model than the drawing's are not drawn on it
    const fresh = get().analysis.answerModel === modelKey(get().history.present);
    const modes = (fresh ? get().analysis.answer?.modes : undefined) ?? [];
    const mode = index === null || index === view.selectedMode ? undefined : modes[index];
    set({
      analysisView:
        mode && index !== null
          ? { ...view, selectedMode: index, marks: modeMarks(mode, stateKinds(get().analysis.answer ?? { states: [] })) }
          : { ...view, selectedMode: null, marks: null },
    });
  },

  setAnalysisAnimate: (on) => set({ analysisView: { ...get().analysisView, animate: on } }),
});
