// Fitting the drawing into the canvas without putting any of it under the canvas' overlays (the
// minimap in the bottom right corner, the zoom buttons in the bottom left; issue 18: after Tidy
// layout a node of the 10-speed landed under the minimap). Pure: the canvas gives the viewport
// of a padding (xyflow's getViewportForBounds) and the rectangles.
import type { Rect } from './geometry';

export interface Viewport {
  x: number;
  y: number;
  zoom: number;
}

/** A fit's padding as xyflow takes it: a fraction of the pane, or pixels ("44px"). */
export type PaddingValue = number | `${number}px`;
export interface FitPadding {
  top?: PaddingValue;
  right?: PaddingValue;
  bottom?: PaddingValue;
  left?: PaddingValue;
  x?: PaddingValue;
  y?: PaddingValue;
}

/** An overlay of the canvas, in pane coordinates, and the corner it sits in. */
export interface Overlay {
  rect: Rect;
  corner: 'bottom-left' | 'bottom-right';
}

/** A rectangle of the drawing (flow coordinates) on the screen (pane coordinates). */
export function onScreen(r: Rect, v: Viewport): Rect {
  return { x: r.x * v.zoom + v.x, y: r.y * v.zoom + v.y, width: r.width * v.zoom, height: r.height * v.zoom };
}

function overlap(a: Rect, b: Rect): boolean {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

/** The parts of the drawing (flow rectangles: symbols and captions) at a zoom: captions grow when zoomed out. */
export type PartsAt = (zoom: number) => readonly Rect[];

/** The overlays that some part of the drawing lies under. */
export function covered(parts: PartsAt, v: Viewport, overlays: readonly Overlay[]): Overlay[] {
  const at = parts(v.zoom);
  return overlays.filter((o) => at.some((p) => overlap(onScreen(p, v), o.rect)));
}

/** How much room a fit keeps beside an overlay, in pixels, besides the overlay itself. */
const CLEARANCE = 10;
/** Tries per candidate: each moves the drawing further by as much as it still reaches under an overlay. */
const TRIES = 4;

/** How far (pane pixels) the parts reach under an overlay: past its left edge, or below its top. */
function reach(parts: PartsAt, v: Viewport, o: Overlay, above: boolean): number {
  let most = 0;
  for (const p of parts(v.zoom)) {
    const r = onScreen(p, v);
    if (!overlap(r, o.rect)) continue;
    const depth = above
      ? r.y + r.height - o.rect.y
      : o.corner === 'bottom-right'
        ? r.x + r.width - o.rect.x
        : o.rect.x + o.rect.width - r.x;
    most = Math.max(most, depth);
  }
  return most;
}

/**
 * The fit of the drawing that leaves every overlay uncovered, with the largest zoom: the plain
 * fit (`base` padding) when nothing lies under an overlay, else, for each overlay covered, room
 * kept beside it (the drawing moves off its side) or above it (off the bottom), whichever choices
 * zoom least out; the room grows until the parts (symbols and captions, which hang past the
 * nodes' bounds) clear the overlays. `viewportFor` is the fit of a padding (xyflow's
 * getViewportForBounds of the nodes' bounds); `pane` the canvas' size.
 */
export function fitClear(
  parts: PartsAt,
  overlays: readonly Overlay[],
  pane: { width: number; height: number },
  base: FitPadding,
  viewportFor: (padding: FitPadding) => Viewport,
): Viewport {
  const plain = viewportFor(base);
  const hit = covered(parts, plain, overlays);
  if (hit.length === 0) return plain;
  let best: Viewport | undefined;
  // every overlay covered: room beside it or above it (2^n candidates, n <= the overlays)
  for (let choice = 0; choice < 1 << hit.length; choice += 1) {
    const above = hit.map((_, i) => (choice & (1 << i)) !== 0);
    const extra = hit.map(() => CLEARANCE);
    for (let attempt = 0; attempt < TRIES; attempt += 1) {
      const padding: FitPadding = { ...base };
      hit.forEach((o, i) => {
        const more = extra[i] ?? 0;
        if (above[i]) {
          padding.bottom = px(Math.max(pixels(padding.bottom ?? padding.y, pane.height), pane.height - o.rect.y + more));
        } else if (o.corner === 'bottom-right') {
          padding.right = px(Math.max(pixels(padding.right ?? padding.x, pane.width), pane.width - o.rect.x + more));
        } else {
          padding.left = px(Math.max(pixels(padding.left ?? padding.x, pane.width), o.rect.x + o.rect.width + more));
        }
      });
      const v = viewportFor(padding);
      const still = covered(parts, v, overlays);
      if (still.length === 0) {
        if (!best || v.zoom > best.zoom) best = v;
        break;
      }
      if (still.some((o) => !hit.includes(o))) break; // (moved under the other one)
      hit.forEach((o, i) => {
        extra[i] = (extra[i] ?? 0) + reach(parts, v, o, above[i] ?? false) + 1;
      });
    }
  }
  return best ?? plain;
}

function px(n: number): `${number}px` {
  return `${String(Math.ceil(n))}px` as `${number}px`;
}

/** A padding in pixels, as xyflow reads it (a number is a fraction: (size - size / (1 + p)) / 2). */
export function pixels(p: PaddingValue | undefined, size: number): number {
  if (p === undefined) return 0;
  if (typeof p === 'number') return Math.floor((size - size / (1 + p)) * 0.5);
  return Math.floor(parseFloat(p));
}
