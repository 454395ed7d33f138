// The store's automatic layout: layout-less documents are laid out before they are shown, and
// Tidy layout is one undo step. The layout itself is faked here (src/model/layout.test.ts tests
// the real one).
import { describe, expect, it } from 'vitest';
import { portSlots } from '../model/components';
import type { DrawingLayout } from '../model/layout';
import { example } from '../model/testing';
import type { DraftDocument } from '../model/types';
import type { WireRoute } from '../model/wires';
import { AUTOSAVE_KEY } from './editor';
import { ROUTES_KEY } from './slices/files';
import { editorSetup, memoryStorage } from './testing';



/** A layout that answers when told to: every component in a diagonal. */
function controlledLayout() {
  const calls: { doc: DraftDocument; resolve: () => void; reject: () => void }[] = [];
  const layout = (doc: DraftDocument) =>
    new Promise<DrawingLayout>((resolve, reject) => {
      calls.push({
        doc,
        resolve: () => {
          const positions = Object.fromEntries(doc.components.map((c, i) => [c.id, { x: i * 100, y: i * 10 }]));
          // a route for every wire, straight from centre to centre
          const routes = new Map<string, WireRoute>();
          for (const c of doc.components) {
            for (const slot of portSlots(c)) {
              const [source, target] = [positions[c.id], typeof slot.value === 'string' ? positions[slot.value] : undefined];
              if (source && target) routes.set(`${c.id}:${slot.key}`, { points: [source, target], source, target });
            }
          }
          resolve({ positions, routes });
        },
        reject: () => {
          reject(new Error('no layout'));
        },
      });
    });
  return { layout, calls };
}

function setup(storage = memoryStorage(), routesOnOpen = false) {
  const { layout, calls } = controlledLayout();
  return { ...editorSetup({ storage, validateDelayMs: 1, layout, routesOnOpen }), calls };
}

/** `name` stored where controlledLayout puts it (as if laid out by it). */
function asLaidOut(name: string): DraftDocument {
  const doc = example(name);
  return { ...doc, layout: Object.fromEntries(doc.components.map((c, i) => [c.id, { x: i * 100, y: i * 10 }])) };
}

function layoutLess(name: string): DraftDocument {
  const doc = example(name);
  delete doc.layout;
  return doc;
}

const flush = () => new Promise((r) => setTimeout(r, 0));

describe('automatic layout in the store', () => {
  it('opens a layout-less document laid out: one undo step, autosaved with its positions', async () => {
    const { s, calls, storage } = setup();
    s().loadDocument(example('paper_fig3'));
    const before = s().history.present;
    s().openText(JSON.stringify(layoutLess('ravigneaux')), 'rav.json');
    // the previous drawing stays until the layout is there (no row of components first)
    expect(s().history.present).toBe(before);
    expect(s().nodes.map((n) => n.id)).toEqual(example('paper_fig3').components.map((c) => c.id));
    expect(calls).toHaveLength(1);
    calls[0]?.resolve();
    await flush();
    expect(s().nodes.map((n) => n.id)).toEqual(example('ravigneaux').components.map((c) => c.id));
    expect(s().nodes[1]?.position).toEqual({ x: 100, y: 10 });
    expect(s().nodes.every((n) => !n.data.autoPlaced)).toBe(true);
    expect(s().message).toEqual({ kind: 'info', text: 'Opened rav.json.' });
    expect(s().history.present.layout?.S1).toEqual({ x: 100, y: 10 });
    expect(JSON.parse(storage.data[AUTOSAVE_KEY] ?? '{}')).toEqual(s().history.present);
    s().undo();
    expect(s().history.present).toEqual(before);
    expect(s().nodes.map((n) => n.id)).toEqual(example('paper_fig3').components.map((c) => c.id));
  });

  it('drops a layout that comes back after another document was loaded', async () => {
    const { s, calls } = setup();
    s().loadDocument(layoutLess('ravigneaux'));
    s().loadDocument(example('paper_fig3'));
    calls[0]?.resolve();
    await flush();
    expect(s().history.present).toEqual(example('paper_fig3'));
  });

  it('shows the components in a row when the layout fails', async () => {
    const { s, calls } = setup();
    s().loadDocument(layoutLess('paper_fig3'));
    calls[0]?.reject();
    await flush();
    expect(s().nodes).toHaveLength(example('paper_fig3').components.length);
    expect(s().nodes.every((n) => n.data.autoPlaced)).toBe(true);
  });

  it('Tidy layout is one undo step; a drawing changed meanwhile is left alone', async () => {
    const { s, calls } = setup();
    s().loadDocument(example('paper_fig3'));
    const drawn = s().history.present;
    const steps = s().history.past.length;
    const tidy = s().tidyLayout();
    calls[0]?.resolve();
    await tidy;
    expect(s().history.past).toHaveLength(steps + 1);
    expect(s().nodes[2]?.position).toEqual({ x: 200, y: 20 });
    expect(s().history.present.layout?.[s().nodes[2]?.id ?? '']).toMatchObject({ x: 200, y: 20 });
    s().undo();
    expect(s().history.present).toEqual(drawn);
    expect(s().nodes[2]?.position).toEqual(drawn.layout?.[s().nodes[2]?.id ?? '']);

    const again = s().tidyLayout();
    s().setMeta({ name: 'renamed' });
    const changed = s().history.present;
    calls[1]?.resolve();
    await again;
    expect(s().history.present).toBe(changed);
  });

  it("keeps Tidy layout's wire routes (not in the document), across a reload, until another drawing is loaded", async () => {
    const storage = memoryStorage();
    const { s, calls } = setup(storage);
    s().loadDocument(example('paper_fig3'));
    expect(s().wireRoutes.size).toBe(0); // its own positions: no routes
    const tidy = s().tidyLayout();
    calls[0]?.resolve();
    await tidy;
    const wires = s().edges.map((e) => e.id).sort();
    expect([...s().wireRoutes.keys()].sort()).toEqual(wires);
    expect(s().history.present.layout?.[s().nodes[0]?.id ?? '']).toEqual({ x: 0, y: 0 }); // positions only
    // undo keeps them (they are drawn again once their nodes are back, after redo)
    s().undo();
    expect(s().wireRoutes.size).toBe(wires.length);
    s().redo();
    // a reload: the routes come back with the autosave
    const again = setup(storage);
    expect([...again.s().wireRoutes.keys()].sort()).toEqual(wires);
    expect(again.s().wireRoutes.get(wires[0] ?? '')).toEqual(s().wireRoutes.get(wires[0] ?? ''));
    // another drawing: none
    again.s().loadDocument(example('ravigneaux'));
    expect(again.s().wireRoutes.size).toBe(0);
    expect(storage.data[ROUTES_KEY]).toBe('');
  });

  it('lays a restored layout-less autosave out before showing it, without an undo step', async () => {
    const storage = memoryStorage({ [AUTOSAVE_KEY]: JSON.stringify(layoutLess('simple_planetary')) });
    const { s, calls } = setup(storage);
    expect(s().nodes.every((n) => n.hidden)).toBe(true);
    calls[0]?.resolve();
    await flush();
    expect(s().nodes.some((n) => n.hidden)).toBe(false);
    expect(s().nodes[1]?.position).toEqual({ x: 100, y: 10 });
    expect(s().history.past).toHaveLength(0);
    const saved = JSON.parse(storage.data[AUTOSAVE_KEY] ?? '{}') as DraftDocument;
    expect(saved.layout).toBeDefined();
  });

  it('draws the wires of a document opened where the layout would put it along its routes: no undo step, nothing unsaved', async () => {
    const { s, calls } = setup(memoryStorage(), true);
    s().loadDocument(asLaidOut('paper_fig3'));
    const steps = s().history.past.length;
    expect(s().wireRoutes.size).toBe(0); // until the background layout answers
    expect(calls).toHaveLength(1);
    calls[0]?.resolve();
    await flush();
    expect([...s().wireRoutes.keys()].sort()).toEqual(s().edges.map((e) => e.id).sort());
    expect(s().history.past).toHaveLength(steps);
    expect(s().history.present).toEqual(asLaidOut('paper_fig3'));
    expect(s().hasUnsavedChanges()).toBe(false);
  });

  it('keeps step paths when one component is stored elsewhere, or the drawing changed meanwhile', async () => {
    const { s, calls } = setup(memoryStorage(), true);
    const moved = asLaidOut('paper_fig3');
    const first = moved.components[0]?.id ?? '';
    moved.layout = { ...moved.layout, [first]: { x: 3, y: 0 } };
    s().loadDocument(moved);
    calls[0]?.resolve();
    await flush();
    expect(s().wireRoutes.size).toBe(0);

    s().loadDocument(asLaidOut('paper_fig3'));
    s().setMeta({ name: 'renamed' });
    calls[1]?.resolve();
    await flush();
    expect(s().wireRoutes.size).toBe(0);
  });

  it('draws a restored autosave along the routes when it is where the layout would put it', async () => {
    const storage = memoryStorage({ [AUTOSAVE_KEY]: JSON.stringify(asLaidOut('simple_planetary')) });
    const { s, calls } = setup(storage, true);
    expect(calls).toHaveLength(1);
    calls[0]?.resolve();
    await flush();
    expect(s().wireRoutes.size).toBe(s().edges.length);
    expect(s().history.past).toHaveLength(0);
    expect(storage.data[ROUTES_KEY]).not.toBe('');
  });
});
