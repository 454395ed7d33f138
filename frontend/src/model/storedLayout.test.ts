import { describe, expect, it } from 'vitest';
import { parseDocument } from './document';
import { layoutDrawing, SMALL_LAYOUT, type DrawingLayout } from './layout';
import { adoptedRoutes, smallLayout } from './storedLayout';
import { example, exampleNames } from './testing';
import type { DraftComponent, DraftDocument } from './types';
import type { WireRoute } from './wires';

/** A layout of `doc` putting every component where `doc` stores it, with one route. */
function layoutAsStored(doc: DraftDocument): DrawingLayout {
  const positions: DrawingLayout['positions'] = {};
  for (const [id, p] of Object.entries(doc.layout ?? {})) if (p) positions[id] = { x: p.x, y: p.y };
  const route: WireRoute = { points: [{ x: 0, y: 0 }, { x: 10, y: 0 }], source: { x: 0, y: 0 }, target: { x: 10, y: 0 } };
  return { positions, routes: new Map([['S1:sun', route]]) };
}

describe('adoptedRoutes: the routes of a layout that puts every component where it is stored', () => {
  it('adopts the routes when every position is the stored one (within half a pixel)', () => {
    const doc = example('ravigneaux');
    const laid = layoutAsStored(doc);
    expect(adoptedRoutes(doc, laid)).toBe(laid.routes);
    const first = doc.components[0]?.id ?? '';
    const p = laid.positions[first] ?? { x: 0, y: 0 };
    const nearly = { ...laid, positions: { ...laid.positions, [first]: { x: p.x + 0.4, y: p.y - 0.4 } } };
    expect(adoptedRoutes(doc, nearly)).toBe(laid.routes);
  });

  it('adopts none when one component is elsewhere, has no stored position or was not laid out', () => {
    const doc = example('ravigneaux');
    const laid = layoutAsStored(doc);
    const last = doc.components[doc.components.length - 1]?.id ?? '';
    const p = laid.positions[last] ?? { x: 0, y: 0 };
    expect(adoptedRoutes(doc, { ...laid, positions: { ...laid.positions, [last]: { x: p.x + 1, y: p.y } } })).toBeNull();
    expect(adoptedRoutes(doc, { ...laid, positions: { ...laid.positions, [last]: { x: p.x, y: p.y - 0.6 } } })).toBeNull();
    const others = <T,>(entries: Record<string, T>) => Object.fromEntries(Object.entries(entries).filter(([id]) => id !== last));
    expect(adoptedRoutes(doc, { ...laid, positions: others(laid.positions) })).toBeNull();
    expect(adoptedRoutes({ ...doc, layout: others(doc.layout ?? {}) }, laid)).toBeNull();
  });
});

describe('smallLayout: which drawings are laid out in the background when opened', () => {
  it('every preset; not an empty drawing, nor a chain of more than SMALL_LAYOUT shafts', () => {
    for (const name of exampleNames()) expect(smallLayout(example(name)), name).toBe(true);
    expect(smallLayout({ schema_version: 1, components: [] })).toBe(false);
    const chain: DraftComponent[] = [];
    for (let i = 0; i <= SMALL_LAYOUT; i += 1) chain.push({ id: `s${String(i)}`, type: 'rigid_shaft', inertia: 1, damping: 0 });
    expect(smallLayout({ schema_version: 1, components: chain.slice(0, SMALL_LAYOUT) })).toBe(true);
    expect(smallLayout({ schema_version: 1, components: chain })).toBe(false);
  });
});

describe('the presets as shipped', () => {
  // their stored positions are those Tidy layout gives them today, so they open with routed wires
  // (a change of the layout or of the captions' room needs the presets laid out again: see the README)
  it.each(exampleNames())('%s is stored as Tidy layout lays it out', async (name) => {
    const parsed = parseDocument(example(name));
    if (!parsed.ok) throw new Error(parsed.message);
    const laid = await layoutDrawing(parsed.doc);
    expect(adoptedRoutes(parsed.doc, laid)).not.toBeNull();
    expect(laid.routes.size).toBeGreaterThan(0);
  }, 30_000);
});
