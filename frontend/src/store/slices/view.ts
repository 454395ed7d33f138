// The view slice: the results tab and display, the message bar, the panels (persisted under
// VIEW_KEY) and the canvas's requests to fit the view or center on a component.
import { parseView, serializeView, VIEW_KEY, type PanelsView, type ResultsView } from '../../model/view';
import type { EditorContext, SliceCreator, StorageLike } from '../types';
import type { UnreadableAutosave } from './files';

export type ResultsTab = 'state-space' | 'step1' | 'coordinates' | 'shift-table' | 'analysis';
export type Display = 'symbolic' | 'numeric';

/**
 * The message bar's message. It belongs to the action that made it: the next action replaces it with
 * its own or clears it (clearMessage): every change of the document, undo and redo, Compute, Tidy
 * layout, Save. A message that offers a button stays until it is used or dismissed.
 */
export interface Message {
  kind: 'error' | 'info';
  text: string;
  /** A button the message offers (the one action so far: download the autosave kept aside). */
  action?: 'download-unreadable-autosave';
  /** What it reports, when its cause can go away by itself: values not accepted (gone once none is left). */
  about?: 'pending-inputs';
}

/** The next action has come: the message of the one before is cleared (one that offers a button stays). */
export function clearMessage(ctx: EditorContext): void {
  const message = ctx.get().message;
  if (message && message.action === undefined) ctx.set({ message: null });
}

export interface ViewSlice {
  resultsTab: ResultsTab;
  display: Display;
  message: Message | null;
  /** Incremented to ask the canvas to fit the view. */
  fitRequest: number;
  /** The panels: open or collapsed, docked or full results, sizes (persisted under VIEW_KEY). */
  panels: PanelsView;
  /** Asks the canvas to center on a component. */
  focusRequest: { id: string; n: number } | null;

  setResultsTab: (tab: ResultsTab) => void;
  setDisplay: (display: Display) => void;
  showMessage: (message: Message | null) => void;
  /** Ask the canvas to fit the view (e.g. after it was resized). */
  requestFit: () => void;
  /** Change the panels' view (persisted); sizes are clamped by the components that measure the window. */
  setPanels: (patch: Partial<PanelsView>) => void;
  togglePanel: (panel: 'palette' | 'side') => void;
  setResultsView: (view: ResultsView) => void;
}

function restorePanels(storage: StorageLike | undefined): PanelsView {
  try {
    return parseView(storage?.getItem(VIEW_KEY));
  } catch {
    return parseView(null);
  }
}

/** The message that reports an autosave that could not be read at start. */
export function unreadableMessage(u: UnreadableAutosave): Message {
  const kept = u.key
    ? `It is kept aside in this browser's storage (${u.key}), not overwritten`
    : 'It could not be copied aside (storage full), so autosave is off until you download it';
  return {
    kind: 'error',
    text: `The autosaved drawing could not be read: ${u.reason} ${kept}. You start with an empty drawing.`,
    action: 'download-unreadable-autosave',
  };
}

export const createViewSlice: SliceCreator<ViewSlice> = (ctx) => (set, get) => ({
  resultsTab: 'state-space',
  display: 'symbolic',
  message: ctx.start.unreadable ? unreadableMessage(ctx.start.unreadable) : null,
  fitRequest: 0,
  panels: restorePanels(ctx.storage),
  focusRequest: null,

  setResultsTab: (tab) => set({ resultsTab: tab }),
  setDisplay: (display) => set({ display }),
  showMessage: (message) => set({ message }),
  requestFit: () => set({ fitRequest: get().fitRequest + 1 }),
  setPanels: (patch) => {
    const panels = { ...get().panels, ...patch };
    set({ panels });
    try {
      ctx.storage?.setItem(VIEW_KEY, serializeView(panels));
    } catch {
      // storage full or refused: the view is only not remembered
    }
  },
  togglePanel: (panel) => {
    get().setPanels({ [panel]: !get().panels[panel] });
  },
  setResultsView: (view) => {
    get().setPanels({ results: view });
  },
});
