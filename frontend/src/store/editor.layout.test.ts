// The store's automatic layout: layout-less documents are laid out before they are shown, and
// Tidy layout is one undo step. The layout itself is faked here (src/model/layout.test.ts tests
// the real one).
import { describe, expect, it } from 'vitest';
import type { Positions } from '../model/layout';
import { example } from '../model/testing';
import type { DraftDocument } from '../model/types';
import { AUTOSAVE_KEY } from './editor';
import { editorSetup, memoryStorage } from './testing';



/** A layout that answers when told to: every component in a diagonal. */
function controlledLayout() {
  const calls: { doc: DraftDocument; resolve: () => void; reject: () => void }[] = [];
  const layout = (doc: DraftDocument) =>
    new Promise<Positions>((resolve, reject) => {
      calls.push({
        doc,
        resolve: () => {
          resolve(Object.fromEntries(doc.components.map((c, i) => [c.id, { x: i * 100, y: i * 10 }])));
        },
        reject: () => {
          reject(new Error('no layout'));
        },
      });
    });
  return { layout, calls };
}

function setup(storage = memoryStorage()) {
  const { layout, calls } = controlledLayout();
  return { ...editorSetup({ storage, validateDelayMs: 1, layout }), calls };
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
});
