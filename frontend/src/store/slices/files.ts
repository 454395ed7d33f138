// The files slice: the drawing's life as a file. The autosave (restored at start; one that cannot
// be read is kept aside), New, presets, Open and Save, and the question before a drawing with
// unsaved changes is replaced.
import {
  documentFingerprint,
  documentToGraph,
  emptyDocument,
  parseDocument,
  parseDocumentText,
  serializeDocument,
} from '../../model/document';
import { documentFileName } from '../../model/files';
import * as hist from '../../model/history';
import { needsLayout, withPositions, type DrawingLayout } from '../../model/layout';
import { adoptedRoutes, smallLayout } from '../../model/storedLayout';
import { NO_ROUTES, parseRoutes, routesText, type WireRoutes } from '../../model/wires';
import type { DraftDocument, PresetSummary } from '../../model/types';
import type { EditorContext, EditorStart, SliceCreator, StorageLike } from '../types';
import { refreshSeverity, scheduleValidation } from './validation';
import { clearMessage, type Message } from './view';

export const AUTOSAVE_KEY = 'gearspace.editor.document';
/** The fingerprint of the drawing as last saved (so a reload still knows what is saved). */
export const SAVED_KEY = 'gearspace.editor.saved';
/** Prefix of the keys that unreadable autosaves are kept under (with the time they were found). */
export const UNREADABLE_PREFIX = 'gearspace.editor.unreadable.';
/**
 * The wire routes of the last automatic layout (not part of the document: a reload draws the
 * wires along them again where their nodes have not moved).
 */
export const ROUTES_KEY = 'gearspace.editor.routes';
/** Routes longer than this (as text) are not kept across a reload (a drawing of thousands of wires). */
const ROUTES_MAX_CHARS = 1_000_000;

/** The routes of a new layout: drawn from now on, and kept for the next start. */
export function keepRoutes(ctx: EditorContext, wireRoutes: WireRoutes): void {
  ctx.set({ wireRoutes });
  try {
    const text = wireRoutes.size > 0 ? routesText(wireRoutes) : '';
    ctx.storage?.setItem(ROUTES_KEY, text.length <= ROUTES_MAX_CHARS ? text : '');
  } catch {
    // storage full or unavailable: the routes last until the page is closed
  }
}

/** An autosave the editor could not read at start: kept aside in storage, never overwritten. */
export interface UnreadableAutosave {
  /** the storage key it was copied to (null: the copy failed, so autosave is off until it is downloaded) */
  key: string | null;
  text: string;
  reason: string;
}

/** A New, preset or file about to replace a drawing with changes not saved to a file. */
export interface ReplaceRequest {
  /** what replaces the drawing, in words: "a new drawing", "the preset …", "rav.json" */
  what: string;
  proceed: () => void;
}

export interface FilesSlice {
  /** documentFingerprint of the drawing as last saved, opened, loaded or started (null: none). */
  savedFingerprint: string | null;
  /** Waiting for the user: replace a drawing that has unsaved changes? */
  replaceRequest: ReplaceRequest | null;
  unreadableAutosave: UnreadableAutosave | null;
  presets: PresetSummary[];
  presetsStatus: 'idle' | 'loading' | 'ready' | 'error';

  /** New, preset and Open ask first (replaceRequest) when the drawing has unsaved changes. */
  newDocument: () => void;
  loadDocument: (doc: DraftDocument) => void;
  /** Download the drawing as a JSON file; it counts as saved. */
  saveDocument: () => void;
  /** Does the drawing have changes that were not saved to a file? */
  hasUnsavedChanges: () => boolean;
  /** The answer to replaceRequest: replace, save first then replace, or keep the drawing. */
  answerReplace: (answer: 'replace' | 'save' | 'cancel') => void;
  downloadUnreadableAutosave: () => void;
  loadPresets: () => Promise<void>;
  loadPreset: (id: string) => Promise<void>;
  openText: (text: string, fileName: string) => void;
}

/**
 * What the editor starts with: the autosaved drawing. One that cannot be read (damaged, or
 * written by a newer Gearspace) is copied aside under UNREADABLE_PREFIX + the time, to be
 * reported and offered for download: the empty drawing that replaces it never overwrites it
 * silently. A drawing without positions stays hidden until it is laid out (no flash of the row).
 */
export function startFromAutosave(storage: StorageLike | undefined, now: number): EditorStart {
  const restored = readAutosave(storage, now);
  const doc = restored.doc ?? emptyDocument();
  const graph = documentToGraph(doc);
  const laidOutLater = needsLayout(doc);
  if (laidOutLater) graph.nodes = graph.nodes.map((n) => ({ ...n, hidden: true }));
  let routes: WireRoutes = NO_ROUTES;
  try {
    routes = restored.doc ? parseRoutes(storage?.getItem(ROUTES_KEY) ?? null) : NO_ROUTES;
  } catch {
    // storage unavailable
  }
  return {
    doc,
    graph,
    routes,
    needsLayout: laidOutLater,
    savedFingerprint: restored.doc ? restored.savedFingerprint : documentFingerprint(doc),
    unreadable: restored.unreadable,
  };
}

interface Restored {
  doc: DraftDocument | null;
  savedFingerprint: string | null;
  unreadable: UnreadableAutosave | null;
}

function readAutosave(storage: StorageLike | undefined, now: number): Restored {
  const none: Restored = { doc: null, savedFingerprint: null, unreadable: null };
  if (!storage) return none;
  let text: string | null;
  let saved: string | null = null;
  try {
    text = storage.getItem(AUTOSAVE_KEY);
    saved = storage.getItem(SAVED_KEY);
  } catch {
    return none;
  }
  if (!text) return { ...none, savedFingerprint: saved };
  const parsed = parseDocumentText(text);
  if (parsed.ok) return { doc: parsed.doc, savedFingerprint: saved, unreadable: null };
  let key: string | null = `${UNREADABLE_PREFIX}${new Date(now).toISOString()}`;
  try {
    storage.setItem(key, text);
  } catch {
    key = null;
  }
  return { doc: null, savedFingerprint: null, unreadable: { key, text, reason: parsed.message } };
}

// Documents are immutable values: a fingerprint is computed once per document.
const fingerprints = new WeakMap<DraftDocument, string>();
function fingerprintOf(doc: DraftDocument): string {
  let f = fingerprints.get(doc);
  if (f === undefined) {
    f = documentFingerprint(doc);
    fingerprints.set(doc, f);
  }
  return f;
}

/** Keep `doc` in storage (so a reload restores it). */
export function autosave(ctx: EditorContext, doc: DraftDocument): void {
  // an unreadable autosave that could not be copied aside is not overwritten
  if (ctx.get().unreadableAutosave?.key === null) return;
  try {
    ctx.storage?.setItem(AUTOSAVE_KEY, JSON.stringify(doc));
  } catch {
    // storage full or unavailable: the editor keeps working
  }
}

/** `doc` (the drawing shown) counts as saved: New, a preset, a file opened or saved. */
function markSaved(ctx: EditorContext, doc: DraftDocument): void {
  const savedFingerprint = fingerprintOf(doc);
  ctx.set({ savedFingerprint });
  try {
    ctx.storage?.setItem(SAVED_KEY, savedFingerprint);
  } catch {
    // storage unavailable: the fingerprint lasts until the page is closed
  }
}

/** Show a loaded document (one undo step), with `message` in the message bar; the requests for the drawing before are dropped. */
function showLoaded(
  ctx: EditorContext,
  doc: DraftDocument,
  message: Message | null,
  saved: boolean,
  wireRoutes: WireRoutes = NO_ROUTES,
): void {
  const { requests, get, set } = ctx;
  requests.compute.drop();
  requests.expanded.drop();
  requests.shiftTableAnalysis.drop();
  requests.analysis.drop();
  const graph = documentToGraph(doc);
  const history = hist.commit(get().history, doc, { now: ctx.now() });
  set({
    nodes: graph.nodes,
    edges: graph.edges,
    meta: graph.meta,
    history,
    compute: { status: 'idle' },
    expanded: { status: 'idle' },
    shiftTableAnalysis: { status: 'idle' },
    shiftTableEditing: false,
    analysis: { status: 'idle' },
    analysisView: { ...get().analysisView, selectedMode: null, marks: null },
    fitRequest: get().fitRequest + 1,
    message,
    pendingInputs: {},
  });
  keepRoutes(ctx, wireRoutes);
  if (saved) markSaved(ctx, doc);
  refreshSeverity(ctx);
  autosave(ctx, doc);
  scheduleValidation(ctx, doc);
}

/**
 * Load a document. One without positions (written by hand or by a program) is laid out
 * first and shown once laid out, its positions part of the loaded document: one undo step,
 * autosaved as shown. The previous drawing stays until then (a few ms; the first layout
 * also loads elkjs); if the layout fails, the components are shown in a row. A layout that
 * comes back after another load is dropped.
 */
function openDocument(ctx: EditorContext, doc: DraftDocument, message: Message | null = null, saved = false): void {
  const run = ctx.requests.load.start();
  if (!needsLayout(doc)) {
    showLoaded(ctx, doc, message, saved);
    adoptLayoutRoutes(ctx, doc);
    return;
  }
  ctx.layout(doc).then(
    (laid) => {
      if (run.current) showLoaded(ctx, withPositions(doc, laid.positions), message, saved, laid.routes);
    },
    () => {
      if (run.current) showLoaded(ctx, doc, message, saved);
    },
  );
}

/**
 * A small drawing shown with its own positions (a preset, a file, the autosave) is laid out in
 * the background as Tidy layout would; when every position that gives is the stored one, its
 * wires are drawn along that run's routes (the document is not changed: no undo step, nothing
 * unsaved). Otherwise, or when the drawing changed or another was opened meanwhile, nothing
 * happens: its wires stay step paths. A large drawing is not laid out (storedLayout.ts).
 */
export function adoptLayoutRoutes(ctx: EditorContext, doc: DraftDocument): void {
  if (!ctx.routesOnOpen || !smallLayout(doc)) return;
  ctx.layout(doc).then(
    (laid) => {
      if (ctx.get().history.present !== doc) return;
      const routes = adoptedRoutes(doc, laid);
      if (routes) keepRoutes(ctx, routes);
    },
    () => {
      // no routes: the step paths stay
    },
  );
}

/** Lay out the drawing the editor started with (it has no positions); a load meanwhile wins. */
export function layOutStart(ctx: EditorContext): void {
  const run = ctx.requests.load.start();
  const initialDoc = ctx.start.doc;
  const showRestored = (laid: DrawingLayout | null) => {
    if (!run.current || ctx.get().history.present !== initialDoc) return;
    const doc = laid ? withPositions(initialDoc, laid.positions) : initialDoc;
    const graph = documentToGraph(doc);
    keepRoutes(ctx, laid?.routes ?? NO_ROUTES);
    ctx.set({
      nodes: graph.nodes,
      edges: graph.edges,
      history: hist.reset(ctx.get().history, doc),
      fitRequest: ctx.get().fitRequest + 1,
    });
    autosave(ctx, doc);
  };
  ctx.layout(initialDoc).then(showRestored, () => {
    showRestored(null);
  });
}

export const createFilesSlice: SliceCreator<FilesSlice> = (ctx) => (set, get) => {
  /** Run `proceed` now, or after the user agrees when the drawing has unsaved changes. */
  const guardReplace = (what: string, proceed: () => void) => {
    if (get().hasUnsavedChanges()) set({ replaceRequest: { what, proceed } });
    else proceed();
  };

  /** Replace the drawing by `doc` (New, a preset, a file): it counts as saved. */
  const replaceWith = (doc: DraftDocument, message: Message | null = null) => {
    openDocument(ctx, doc, message, true);
  };

  const fetchPreset = async (id: string) => {
    try {
      const value = await ctx.api.preset(id);
      const parsed = parseDocument(value);
      if (!parsed.ok) {
        set({ message: { kind: 'error', text: `The preset "${id}" could not be read: ${parsed.message}` } });
        return;
      }
      replaceWith(parsed.doc);
    } catch (e) {
      set({
        message: { kind: 'error', text: `The preset "${id}" could not be loaded: ${e instanceof Error ? e.message : String(e)}` },
      });
    }
  };

  return {
    savedFingerprint: ctx.start.savedFingerprint,
    replaceRequest: null,
    unreadableAutosave: ctx.start.unreadable,
    presets: [],
    presetsStatus: 'idle',

    newDocument: () => {
      guardReplace('a new, empty drawing', () => {
        replaceWith(emptyDocument());
      });
    },

    // programmatically (no question asked): it counts as saved
    loadDocument: (doc) => {
      openDocument(ctx, doc, null, true);
    },

    saveDocument: () => {
      clearMessage(ctx);
      const doc = get().history.present;
      ctx.saveFile(new Blob([serializeDocument(doc)], { type: 'application/json' }), documentFileName(doc.name));
      markSaved(ctx, doc);
    },

    hasUnsavedChanges: () => {
      const doc = get().history.present;
      if (doc.components.length === 0 && doc.name === undefined && doc.description === undefined) return false;
      return fingerprintOf(doc) !== get().savedFingerprint;
    },

    answerReplace: (answer) => {
      const request = get().replaceRequest;
      if (!request) return;
      set({ replaceRequest: null });
      if (answer === 'cancel') return;
      if (answer === 'save') get().saveDocument();
      request.proceed();
    },

    downloadUnreadableAutosave: () => {
      const u = get().unreadableAutosave;
      if (!u) return;
      const stamp = new Date(ctx.now()).toISOString().replace(/[:.]/g, '-');
      ctx.saveFile(new Blob([u.text], { type: 'application/json' }), `gearspace-unreadable-autosave-${stamp}.json`);
      const message: Message = {
        kind: 'info',
        text: u.key
          ? `Downloaded the unreadable autosave (it stays kept aside as ${u.key}).`
          : 'Downloaded the unreadable autosave; autosave is on again.',
      };
      set({ unreadableAutosave: u.key ? u : null, message });
      if (!u.key) autosave(ctx, get().history.present);
    },

    loadPresets: async () => {
      set({ presetsStatus: 'loading' });
      try {
        const presets = await ctx.api.presets();
        set({ presets, presetsStatus: 'ready' });
      } catch {
        set({ presetsStatus: 'error' });
      }
    },

    loadPreset: async (id) => {
      const name = get().presets.find((p) => p.id === id)?.name ?? id;
      // asked before the preset is fetched: keeping the drawing costs no request
      if (get().hasUnsavedChanges()) {
        set({ replaceRequest: { what: `the preset "${name}"`, proceed: () => void fetchPreset(id) } });
        return;
      }
      await fetchPreset(id);
    },

    openText: (text, fileName) => {
      const parsed = parseDocumentText(text);
      if (!parsed.ok) {
        set({
          message: { kind: 'error', text: `${fileName} was not opened: ${parsed.message} The current drawing is unchanged.` },
        });
        return;
      }
      const migrated =
        parsed.migratedFrom === undefined
          ? ''
          : ` It was written in schema_version ${String(parsed.migratedFrom)} and is shown migrated to version ${String(parsed.doc.schema_version)}; Save writes the new version.`;
      const doc = parsed.doc;
      guardReplace(fileName, () => {
        replaceWith(doc, { kind: 'info', text: `Opened ${fileName}.${migrated}` });
      });
    },
  };
};
