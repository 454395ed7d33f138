/**
 * The editor's panels (palette, side panel with inspector/problems/priority, results): which are
 * open, how large, and the bounds that keep the canvas usable on small screens. Pure: the store
 * keeps a PanelsView, the components measure the window and clamp with these.
 */

/** Results: only their bar, docked under the canvas, or over the whole editor below the toolbar. */
export type ResultsView = 'collapsed' | 'docked' | 'full';

export interface PanelsView {
  /** The component palette is shown (else a thin rail with its expand button). */
  palette: boolean;
  /** The side panel (inspector, problems, state priority) is shown. */
  side: boolean;
  results: ResultsView;
  /** Height of the docked results (px) as the user set it; null: by the window (defaultResultsHeight). */
  resultsHeight: number | null;
  /** Width of the side panel (px) as the user set it; null: by the window (defaultSideWidth). */
  sideWidth: number | null;
  /** Width of the open palette (px) as the user set it; null: PALETTE_WIDTH. */
  paletteWidth: number | null;
}

/** localStorage key of the persisted PanelsView. */
export const VIEW_KEY = 'gearspace.editor.view';

export const DEFAULT_VIEW: PanelsView = {
  palette: true,
  side: true,
  results: 'docked',
  resultsHeight: null,
  sideWidth: null,
  paletteWidth: null,
};

/** The canvas keeps at least this height when the results are docked (px). */
export const MIN_CANVAS_HEIGHT = 300;
/** ... and at least this width when the side panel is widened (px). */
export const MIN_CANVAS_WIDTH = 480;
export const MIN_RESULTS_HEIGHT = 140;
/** Docked results take at most this share of the window by default. */
export const RESULTS_SHARE = 0.4;
export const MAX_DEFAULT_RESULTS_HEIGHT = 420;
export const MIN_SIDE_WIDTH = 260;
export const MAX_SIDE_WIDTH = 640;
/** The palette's width when open, and the width of a collapsed panel's rail (px). */
export const PALETTE_WIDTH = 184;
export const MIN_PALETTE_WIDTH = 150;
export const MAX_PALETTE_WIDTH = 360;
export const RAIL_WIDTH = 36;

const round = Math.round;

/**
 * Bounds of the docked results' height, given `room`: the height below the toolbar (and
 * message bar) that the canvas and the results share. The canvas keeps MIN_CANVAS_HEIGHT unless
 * the room is too small for both, then the results keep MIN_RESULTS_HEIGHT.
 */
export function resultsHeightBounds(room: number): { min: number; max: number } {
  const max = round(Math.max(MIN_RESULTS_HEIGHT, room - MIN_CANVAS_HEIGHT));
  return { min: MIN_RESULTS_HEIGHT, max };
}

export function clampResultsHeight(height: number, room: number): number {
  const { min, max } = resultsHeightBounds(room);
  if (!Number.isFinite(height)) return min;
  return round(Math.min(Math.max(height, min), max));
}

/** 40 % of the window, at most 420 px, within the bounds (at 1280 x 720: 288 px). */
export function defaultResultsHeight(room: number, windowHeight: number): number {
  return clampResultsHeight(Math.min(windowHeight * RESULTS_SHARE, MAX_DEFAULT_RESULTS_HEIGHT), room);
}

/** The docked results' height: the user's, or the default, kept within the bounds of `room`. */
export function resultsHeight(view: Pick<PanelsView, 'resultsHeight'>, room: number, windowHeight: number): number {
  return view.resultsHeight === null
    ? defaultResultsHeight(room, windowHeight)
    : clampResultsHeight(view.resultsHeight, room);
}

/** Bounds of the side panel's width in a window `windowWidth` wide (the palette takes `paletteWidth`). */
export function sideWidthBounds(windowWidth: number, paletteWidth: number): { min: number; max: number } {
  const max = round(Math.max(MIN_SIDE_WIDTH, Math.min(MAX_SIDE_WIDTH, windowWidth - paletteWidth - MIN_CANVAS_WIDTH)));
  return { min: MIN_SIDE_WIDTH, max };
}

export function clampSideWidth(width: number, windowWidth: number, paletteWidth: number): number {
  const { min, max } = sideWidthBounds(windowWidth, paletteWidth);
  if (!Number.isFinite(width)) return min;
  return round(Math.min(Math.max(width, min), max));
}

/** About a fifth of the window: 300 px at 1280, 340 at 1600, 400 at 1920. */
export function defaultSideWidth(windowWidth: number): number {
  return round(Math.min(Math.max(windowWidth * 0.2125, 300), 400));
}

export function sideWidth(view: Pick<PanelsView, 'sideWidth'>, windowWidth: number, paletteWidth: number): number {
  return clampSideWidth(view.sideWidth ?? defaultSideWidth(windowWidth), windowWidth, paletteWidth);
}

/**
 * Bounds of the open palette's width in a window `windowWidth` wide: the canvas keeps
 * MIN_CANVAS_WIDTH beside a side panel of its smallest width.
 */
export function paletteWidthBounds(windowWidth: number): { min: number; max: number } {
  const room = windowWidth - MIN_SIDE_WIDTH - MIN_CANVAS_WIDTH;
  return { min: MIN_PALETTE_WIDTH, max: round(Math.max(MIN_PALETTE_WIDTH, Math.min(MAX_PALETTE_WIDTH, room))) };
}

/** The open palette's width: the user's, or PALETTE_WIDTH, within the bounds of the window. */
export function paletteWidth(view: Pick<PanelsView, 'paletteWidth'>, windowWidth: number): number {
  const { min, max } = paletteWidthBounds(windowWidth);
  const w = view.paletteWidth ?? PALETTE_WIDTH;
  return round(Math.min(Math.max(Number.isFinite(w) ? w : min, min), max));
}

function size(value: unknown, lo: number, hi: number): number | null {
  if (typeof value !== 'number' || !Number.isFinite(value)) return null;
  return round(Math.min(Math.max(value, lo), hi));
}

/**
 * The persisted view (JSON text from localStorage), tolerant: anything missing, of the wrong type
 * or unparsable is the default; sizes are kept within sane limits (the window clamps them again).
 */
export function parseView(text: string | null | undefined): PanelsView {
  if (!text) return { ...DEFAULT_VIEW };
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch {
    return { ...DEFAULT_VIEW };
  }
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) return { ...DEFAULT_VIEW };
  const o = raw as Record<string, unknown>;
  const results = o.results === 'collapsed' || o.results === 'docked' || o.results === 'full' ? o.results : 'docked';
  return {
    palette: typeof o.palette === 'boolean' ? o.palette : DEFAULT_VIEW.palette,
    side: typeof o.side === 'boolean' ? o.side : DEFAULT_VIEW.side,
    // the full view is a moment's choice: a reload shows the editor with the results docked
    results: results === 'full' ? 'docked' : results,
    resultsHeight: size(o.resultsHeight, MIN_RESULTS_HEIGHT, 4000),
    sideWidth: size(o.sideWidth, MIN_SIDE_WIDTH, MAX_SIDE_WIDTH),
    paletteWidth: size(o.paletteWidth, MIN_PALETTE_WIDTH, MAX_PALETTE_WIDTH),
  };
}

export function serializeView(view: PanelsView): string {
  return JSON.stringify(view);
}

/** A splitter's keys: the new size, or null for a key it does not take. `grow` is the key that enlarges. */
export function splitterKey(
  key: string,
  current: number,
  bounds: { min: number; max: number },
  grow: 'ArrowUp' | 'ArrowDown' | 'ArrowLeft' | 'ArrowRight',
  step = 24,
): number | null {
  const OPPOSITE = { ArrowUp: 'ArrowDown', ArrowDown: 'ArrowUp', ArrowLeft: 'ArrowRight', ArrowRight: 'ArrowLeft' } as const;
  const shrink = OPPOSITE[grow];
  let next: number;
  if (key === grow) next = current + step;
  else if (key === shrink) next = current - step;
  else if (key === 'PageUp') next = current + step * 4;
  else if (key === 'PageDown') next = current - step * 4;
  else if (key === 'Home') next = bounds.min;
  else if (key === 'End') next = bounds.max;
  else return null;
  return round(Math.min(Math.max(next, bounds.min), bounds.max));
}
