// The editor store's shape: its state is the union of its slices (zustand's slices pattern),
// and every slice is built from one context (the dependencies, the request kinds, get and set).
import type { StateCreator, StoreApi } from 'zustand/vanilla';
import type { Api } from '../api/client';
import type { Graph } from '../model/document';
import type { DrawingLayout } from '../model/layout';
import type { WireRoutes } from '../model/wires';
import type { DraftDocument } from '../model/types';
import type { RequestKind } from './request';
import type { AnalysisSlice } from './slices/analysis';
import type { ComputeSlice } from './slices/compute';
import type { DocumentSlice } from './slices/document';
import type { ExportSlice } from './slices/export';
import type { FilesSlice, UnreadableAutosave } from './slices/files';
import type { ShiftTableSlice } from './slices/shiftTable';
import type { ValidationSlice } from './slices/validation';
import type { ViewSlice } from './slices/view';
import type { WiringSlice } from './slices/wiring';

/** The whole state of the editor: every slice's fields and actions. */
export type EditorState = DocumentSlice &
  WiringSlice &
  FilesSlice &
  ValidationSlice &
  ComputeSlice &
  ShiftTableSlice &
  AnalysisSlice &
  ExportSlice &
  ViewSlice;

export type EditorStore = StoreApi<EditorState>;

export interface StorageLike {
  getItem: (key: string) => string | null;
  setItem: (key: string, value: string) => void;
}

export interface EditorDeps {
  api: Api;
  storage?: StorageLike | undefined;
  now?: () => number;
  validateDelayMs?: number;
  /** How a downloaded file is saved (the browser's download by default). */
  saveFile?: (blob: Blob, fileName: string) => void;
  /** The automatic layout (ELK by default): canvas positions of a document's components, routes of its wires. */
  layout?: (doc: DraftDocument) => Promise<DrawingLayout>;
  /**
   * Lay a small drawing opened with its own positions (a preset, a file, the autosave) out in the
   * background and draw its wires along the routes when its positions are the layout's (true by
   * default; the store tests' editorSetup turns it off unless they test it).
   */
  routesOnOpen?: boolean;
}

/** The kinds of request of the editor (one run of each at a time). */
export interface EditorRequests {
  validation: RequestKind;
  compute: RequestKind;
  expanded: RequestKind;
  export: RequestKind;
  /** The transmission analysis of the shift table (POST /shift-table). */
  shiftTableAnalysis: RequestKind;
  analysis: RequestKind;
  /** The layout of a loaded document that has no positions (a newer load makes it stale). */
  load: RequestKind;
}

/** What the editor starts with: the autosaved drawing (or an empty one) and what was found. */
export interface EditorStart {
  doc: DraftDocument;
  /** The drawing's graph (hidden until laid out when the document has no positions). */
  graph: Graph;
  /** The wire routes of the last automatic layout, kept beside the autosave. */
  routes: WireRoutes;
  needsLayout: boolean;
  savedFingerprint: string | null;
  unreadable: UnreadableAutosave | null;
}

/** What every slice shares besides the state: the dependencies with their defaults, the request kinds, get and set. */
export interface EditorContext {
  readonly api: Api;
  readonly storage: StorageLike | undefined;
  readonly now: () => number;
  readonly validateDelayMs: number;
  readonly saveFile: (blob: Blob, fileName: string) => void;
  readonly layout: (doc: DraftDocument) => Promise<DrawingLayout>;
  readonly routesOnOpen: boolean;
  readonly requests: EditorRequests;
  readonly start: EditorStart;
  readonly get: () => EditorState;
  readonly set: StoreApi<EditorState>['setState'];
}

/** A slice of the editor store: a zustand StateCreator of its part, built from the shared context. */
export type SliceCreator<T> = (ctx: EditorContext) => StateCreator<EditorState, [], [], T>;
