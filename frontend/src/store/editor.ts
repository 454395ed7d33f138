// The one store of the editor, made of slices (zustand's slices pattern; each in slices/):
// document (the graph, its meta and undo history), wiring, files (autosave, New, presets, Open,
// Save), validation, compute, shift table, analysis, export and view. The slices share one
// context (types.ts: the dependencies, get and set) and one request lifecycle (request.ts).
import { createStore } from 'zustand/vanilla';
import { api as defaultApi } from '../api/client';
import { downloadBlob } from '../download';
import { layoutDrawing } from '../model/layout';
import { requestKind } from './request';
import { createAnalysisSlice } from './slices/analysis';
import { createComputeSlice } from './slices/compute';
import { createDocumentSlice } from './slices/document';
import { createExportSlice } from './slices/export';
import { adoptLayoutRoutes, createFilesSlice, layOutStart, startFromAutosave } from './slices/files';
import { createShiftTableSlice } from './slices/shiftTable';
import { createValidationSlice } from './slices/validation';
import { createViewSlice } from './slices/view';
import { createWiringSlice } from './slices/wiring';
import type { EditorContext, EditorDeps, EditorRequests, EditorState, EditorStore, StorageLike } from './types';

export { explainFailure, TOO_MUCH_SYMBOLIC, type ComputeError, type RequestState, type RequestStatus } from './request';
export type { EditorDeps, EditorState, EditorStore, StorageLike } from './types';
export type { AnalysisState, AnalysisView } from './slices/analysis';
export type { ComputeState, ExpandedDownloadState } from './slices/compute';
export type { ExportState } from './slices/export';
export { AUTOSAVE_KEY, SAVED_KEY, UNREADABLE_PREFIX, type ReplaceRequest, type UnreadableAutosave } from './slices/files';
export type { ShiftTableAnalysisState } from './slices/shiftTable';
export type { ValidationState } from './slices/validation';
export type { Display, Message, ResultsTab } from './slices/view';
export type { KeyConnect } from './slices/wiring';

/** A store of the editor with these dependencies (the app's is `editorStore`; tests make their own). */
export function createEditorStore(deps: EditorDeps): EditorStore {
  const now = deps.now ?? (() => Date.now());
  const requests: EditorRequests = {
    validation: requestKind(now),
    compute: requestKind(now),
    expanded: requestKind(now),
    export: requestKind(now),
    shiftTableAnalysis: requestKind(now),
    analysis: requestKind(now),
    load: requestKind(now),
  };
  const start = startFromAutosave(deps.storage, now());

  return createStore<EditorState>()((set, get, store) => {
    const ctx: EditorContext = {
      api: deps.api,
      storage: deps.storage,
      now,
      validateDelayMs: deps.validateDelayMs ?? 300,
      saveFile: deps.saveFile ?? downloadBlob,
      layout: deps.layout ?? layoutDrawing,
      routesOnOpen: deps.routesOnOpen ?? true,
      requests,
      start,
      get,
      set,
    };
    if (start.needsLayout) layOutStart(ctx);
    else if (start.routes.size === 0) adoptLayoutRoutes(ctx, start.doc);
    return {
      ...createDocumentSlice(ctx)(set, get, store),
      ...createWiringSlice(ctx)(set, get, store),
      ...createFilesSlice(ctx)(set, get, store),
      ...createValidationSlice(ctx)(set, get, store),
      ...createComputeSlice(ctx)(set, get, store),
      ...createShiftTableSlice(ctx)(set, get, store),
      ...createAnalysisSlice(ctx)(set, get, store),
      ...createExportSlice(ctx)(set, get, store),
      ...createViewSlice(ctx)(set, get, store),
    };
  });
}

export function browserStorage(): StorageLike | undefined {
  try {
    return typeof window !== 'undefined' ? window.localStorage : undefined;
  } catch {
    return undefined;
  }
}

/** The editor store of the app. */
export const editorStore: EditorStore = createEditorStore({ api: defaultApi, storage: browserStorage() });
