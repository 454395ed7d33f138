// The routes of a drawing opened with its own positions (issue 18): a preset, a file or the
// autosave whose positions are those Tidy layout gives it can draw its wires along ELK's routes
// at once. The store lays such a drawing out in the background when it is small (smallLayout)
// and adopts that run's routes when every position it computed is the stored one (adoptedRoutes);
// otherwise its wires stay step paths. Pure.
import { buildLayoutGraph, SMALL_LAYOUT, type DrawingLayout } from './layout';
import type { DraftDocument } from './types';
import type { WireRoutes } from './wires';

/** How far (canvas pixels, each way) a stored position may be from the computed one. */
export const SAME_POSITION = 0.5;

/**
 * Is the drawing small enough to be laid out in the background when it is opened: one of at most
 * SMALL_LAYOUT ELK nodes (the layout's small-drawing path: every preset). A drawing of more than
 * four times as many components is not even looked at (its graph would take long to build).
 */
export function smallLayout(doc: DraftDocument): boolean {
  if (doc.components.length === 0 || doc.components.length > 4 * SMALL_LAYOUT) return false;
  return (buildLayoutGraph(doc).graph.children?.length ?? 0) <= SMALL_LAYOUT;
}

/**
 * The routes of `laid` (a layout of `doc`) when every component of `doc` is stored where `laid`
 * puts it, within SAME_POSITION; null when one is elsewhere, has no stored position or was not
 * laid out.
 */
export function adoptedRoutes(doc: DraftDocument, laid: DrawingLayout): WireRoutes | null {
  const stored = doc.layout ?? {};
  for (const c of doc.components) {
    const [a, b] = [stored[c.id], laid.positions[c.id]];
    if (!a || !b) return null;
    if (Math.abs(a.x - b.x) > SAME_POSITION || Math.abs(a.y - b.y) > SAME_POSITION) return null;
  }
  return laid.routes;
}
