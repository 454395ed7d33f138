import { describe, expect, it } from 'vitest';
import { portSlots } from './components';
import type { Rect } from './geometry';
import type { ElkNode } from 'elkjs/lib/elk-api';
import {
  buildLayoutGraph,
  cutIntoRows,
  footprintRect,
  LARGE_LAYOUT,
  layoutPositions,
  needsLayout,
  ROW_GAP,
  shouldWrap,
  withPositions,
  type Positions,
} from './layout';
import { example, exampleNames } from './testing';
import type { DraftComponent, DraftDocument } from './types';

/** tests/cases.py chain(n): shafts joined alternately by flexible shafts and spur gears. */
function chain(n: number): DraftDocument {
  const components: DraftComponent[] = [];
  for (let i = 1; i <= n; i += 1) components.push({ id: `s${i}`, type: 'rigid_shaft', inertia: 0.1, damping: 0.01 });
  for (let i = 1; i < n; i += 1) {
    components.push(
      i % 2 === 1
        ? { id: `f${i}`, type: 'flexible_shaft', ports: { a: `s${i}`, b: `s${i + 1}` }, stiffness: 1000, damping: 1.5 }
        : {
            id: `g${i}`,
            type: 'spur_gear',
            ports: { primary: `s${i}`, secondary: `s${i + 1}` },
            teeth_primary: 17,
            teeth_secondary: 31,
          },
    );
  }
  components.push({ id: 'T_in', type: 'torque_input', ports: { shaft: 's1' } });
  components.push({ id: 'n_out', type: 'speed_sensor', ports: { shaft: `s${n}` } });
  return { schema_version: 1, name: `chain of ${n} shafts`, components };
}

function withoutLayout(doc: DraftDocument): DraftDocument {
  const out = { ...doc };
  delete out.layout;
  return out;
}

function overlaps(a: Rect, b: Rect): boolean {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

function rects(doc: DraftDocument, positions: Positions): Map<string, Rect> {
  return new Map(
    doc.components.map((c) => {
      const p = positions[c.id];
      if (!p) throw new Error(`no position for ${c.id}`);
      return [c.id, footprintRect(c, p)];
    }),
  );
}

function overlapping(doc: DraftDocument, positions: Positions): string[] {
  const all = [...rects(doc, positions)];
  const out: string[] = [];
  all.forEach(([a, ra], i) => {
    for (const [b, rb] of all.slice(i + 1)) if (overlaps(ra, rb)) out.push(`${a} / ${b}`);
  });
  return out;
}

function at(positions: Positions, id: string): { x: number; y: number } {
  const p = positions[id];
  if (!p) throw new Error(`no position for ${id}`);
  return p;
}

describe('automatic layout', () => {
  it('lays a chain out left to right in chain order, connectors between their shafts', async () => {
    const doc = chain(8);
    const positions = await layoutPositions(doc);
    expect(Object.keys(positions).sort()).toEqual(doc.components.map((c) => c.id).sort());
    expect(overlapping(doc, positions)).toEqual([]);
    const xs = Array.from({ length: 8 }, (_, i) => at(positions, `s${i + 1}`).x);
    for (let i = 1; i < xs.length; i += 1) expect(xs[i]).toBeGreaterThan(xs[i - 1] ?? Infinity);
    for (let i = 1; i < 8; i += 1) {
      const connector = at(positions, i % 2 === 1 ? `f${i}` : `g${i}`);
      expect(connector.x).toBeGreaterThan(at(positions, `s${i}`).x);
      expect(connector.x).toBeLessThan(at(positions, `s${i + 1}`).x);
      // in line with the shafts it joins: the wires are straight
      expect(Math.abs(connector.y - at(positions, `s${i}`).y)).toBeLessThan(20);
    }
    // the torque input sits right above its shaft, the sensor right below its shaft
    const s1 = at(positions, 's1');
    const s8 = at(positions, 's8');
    expect(Math.abs(at(positions, 'T_in').x - s1.x)).toBeLessThan(1);
    expect(at(positions, 'T_in').y).toBeLessThan(s1.y);
    expect(Math.abs(at(positions, 'n_out').x - s8.x)).toBeLessThan(1);
    expect(at(positions, 'n_out').y).toBeGreaterThan(s8.y);
  });

  it('cuts a chain too long for one row into rows read like text, nothing overlapping', async () => {
    const n = 100;
    const doc = chain(n);
    const positions = await layoutPositions(doc);
    expect(overlapping(doc, positions)).toEqual([]);
    const shafts = Array.from({ length: n }, (_, i) => at(positions, `s${i + 1}`));
    const rows = [...new Set(shafts.map((p) => p.y))].sort((a, b) => a - b);
    expect(rows.length).toBeGreaterThan(4);
    // reading order (top row first, left to right in a row) is chain order
    const reading = shafts
      .map((p, i) => ({ ...p, i }))
      .sort((a, b) => a.y - b.y || a.x - b.x)
      .map((p) => p.i);
    expect(reading).toEqual(Array.from({ length: n }, (_, i) => i));
    // every connector lies in its row between the shafts it joins (a row break: left of the next)
    for (let i = 1; i < n; i += 1) {
      const connector = at(positions, i % 2 === 1 ? `f${i}` : `g${i}`);
      const [left, right] = [shafts[i - 1], shafts[i]];
      if (left?.y === right?.y) {
        expect(connector.x).toBeGreaterThan(left?.x ?? Infinity);
        expect(connector.x).toBeLessThan(right?.x ?? -Infinity);
      }
    }
    const xs = Object.values(positions).map((p) => p.x);
    const ys = Object.values(positions).map((p) => p.y);
    const [width, height] = [Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys)];
    expect(width / height).toBeLessThan(3);
    expect(shouldWrap(width, height)).toBe(false);
  });

  it('cuts a long chain into rows itself, after one ELK run, nothing overlapping (issue 17)', async () => {
    const n = 300;
    const doc = chain(n);
    expect(buildLayoutGraph(doc).graph.children?.length).toBeGreaterThanOrEqual(LARGE_LAYOUT);
    const positions = await layoutPositions(doc);
    const measures = performance.getEntriesByName('gearspace:layout', 'measure') as PerformanceMeasure[];
    expect((measures.at(-1)?.detail as { runs: number } | undefined)?.runs).toBe(1);
    expect(Object.keys(positions).sort()).toEqual(doc.components.map((c) => c.id).sort());
    expect(overlapping(doc, positions)).toEqual([]);
    const shafts = Array.from({ length: n }, (_, i) => at(positions, `s${i + 1}`));
    const rows = [...new Set(shafts.map((p) => p.y))].sort((a, b) => a - b);
    expect(rows.length).toBeGreaterThan(8);
    const reading = shafts
      .map((p, i) => ({ ...p, i }))
      .sort((a, b) => a.y - b.y || a.x - b.x)
      .map((p) => p.i);
    expect(reading).toEqual(Array.from({ length: n }, (_, i) => i));
    for (let i = 1; i < n; i += 1) {
      const connector = at(positions, i % 2 === 1 ? `f${i}` : `g${i}`);
      const [left, right] = [shafts[i - 1], shafts[i]];
      if (left?.y === right?.y) {
        expect(connector.x).toBeGreaterThan(left?.x ?? Infinity);
        expect(connector.x).toBeLessThan(right?.x ?? -Infinity);
        expect(Math.abs(connector.y - (left?.y ?? Infinity))).toBeLessThan(20);
      }
    }
    // every row starts at the left, as lines of text do
    const firsts = rows.map((y) => Math.min(...shafts.filter((p) => p.y === y).map((p) => p.x)));
    expect(Math.max(...firsts) - Math.min(...firsts)).toBeLessThan(150);
    const xs = Object.values(positions).map((p) => p.x);
    const ys = Object.values(positions).map((p) => p.y);
    const [width, height] = [Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys)];
    expect(width / height).toBeGreaterThan(1);
    expect(width / height).toBeLessThan(2.5);
  }, 60_000);

  it('builds the graph of a chain of 3,000 shafts in linear time (issue 17: it took minutes)', () => {
    const doc = chain(3000);
    const started = performance.now();
    const { graph } = buildLayoutGraph(doc);
    // quadratic (every component scanned for each shaft) this took about 40 s; linear, well under 1 s
    expect(performance.now() - started).toBeLessThan(10_000);
    // large: each connector rides in the box of the shaft on its left, which feeds only it
    expect(graph.children?.slice(0, 3).map((c) => c.id)).toEqual(['s1', 's2', 's3']);
    expect(graph.children).toHaveLength(3000);
    expect(graph.edges?.slice(0, 2).map((e) => `${e.sources.join()} -> ${e.targets.join()}`)).toEqual([
      'f1.b -> s2.in',
      'g2.secondary -> s3.in',
    ]);
    expect(graph.edges).toHaveLength(2999);
  }, 60_000);

  it('cutIntoRows: rows of equal length from the left, one below the other, shaped like a screen', () => {
    // a row of 40 layers; layer 7 holds two nodes, one above the other (one centre line)
    const children: ElkNode[] = Array.from({ length: 40 }, (_, i) => ({
      id: `n${i}`,
      x: 12 + 130 * i,
      y: 40,
      width: 100,
      height: 50,
    }));
    children.push({ id: 'n7b', x: 12 + 130 * 7 + 20, y: 110, width: 60, height: 30 });
    const cut = cutIntoRows({ id: 'root', x: 0, y: 0, width: 12 + 130 * 40 - 30 + 12, height: 152, children });
    const byId = new Map((cut.children ?? []).map((c) => [c.id, c]));
    const rowYs = [...new Set(Array.from({ length: 40 }, (_, i) => byId.get(`n${i}`)?.y))];
    expect(rowYs.length).toBeGreaterThan(2);
    // reading order is the old order, every row starts at the left edge
    const order = Array.from({ length: 40 }, (_, i) => `n${i}`).sort((a, b) => {
      const [p, q] = [byId.get(a), byId.get(b)];
      return (p?.y ?? 0) - (q?.y ?? 0) || (p?.x ?? 0) - (q?.x ?? 0);
    });
    expect(order).toEqual(Array.from({ length: 40 }, (_, i) => `n${i}`));
    for (const y of rowYs) {
      const xs = (cut.children ?? []).filter((c) => c.y === y).map((c) => c.x ?? 0);
      expect(Math.min(...xs)).toBe(12);
    }
    // the layer stays together, its nodes where they were relative to each other
    const [a, b] = [byId.get('n7'), byId.get('n7b')];
    expect((b?.x ?? 0) - (a?.x ?? 0)).toBe(20);
    expect((b?.y ?? 0) - (a?.y ?? 0)).toBe(70);
    // rows do not overlap: the next row starts ROW_GAP below the lowest node of the one before
    const sorted = [...rowYs].sort((p, q) => (p ?? 0) - (q ?? 0));
    expect((sorted[1] ?? 0) - (sorted[0] ?? 0)).toBeGreaterThanOrEqual(50 + ROW_GAP);
    expect((cut.width ?? 0) / (cut.height ?? 1)).toBeGreaterThan(1);
    expect((cut.width ?? 0) / (cut.height ?? 1)).toBeLessThan(2.5);
  });

  it('wraps only drawings much wider than a large screen', () => {
    expect(shouldWrap(1845, 90)).toBe(false); // a chain of 8 stays one row
    expect(shouldWrap(7500, 90)).toBe(true);
    expect(shouldWrap(3000, 1400)).toBe(false); // wide and high: the 10-speed's shape
  });

  it('is deterministic', async () => {
    const doc = withoutLayout(example('ravigneaux'));
    const first = await layoutPositions(doc);
    const second = await layoutPositions(structuredClone(doc));
    expect(second).toEqual(first);
    expect(buildLayoutGraph(doc).graph).toEqual(buildLayoutGraph(doc).graph);
  });

  it('keeps every connector between the shafts on its two sides (Ravigneaux)', async () => {
    const doc = withoutLayout(example('ravigneaux'));
    const positions = await layoutPositions(doc);
    expect(overlapping(doc, positions)).toEqual([]);
    for (const c of doc.components) {
      if (c.type === 'rigid_shaft') continue;
      const me = at(positions, c.id);
      for (const slot of portSlots(c)) {
        if (typeof slot.value !== 'string') continue;
        const shaft = at(positions, slot.value);
        if (c.type === 'torque_input' || c.type === 'speed_sensor' || c.type === 'ground') {
          // beside its shaft: in its column, just above or below
          expect(Math.abs(me.x - shaft.x), c.id).toBeLessThan(80);
          expect(Math.abs(me.y - shaft.y), c.id).toBeLessThan(150);
        } else if (slot.side === 'left') expect(shaft.x, `${c.id} ${slot.key}`).toBeLessThan(me.x);
        else expect(shaft.x, `${c.id} ${slot.key}`).toBeGreaterThan(me.x);
      }
    }
    // the power flows from the turbine (its torque input comes first) to the ring
    expect(at(positions, 'turbine').x).toBeLessThan(at(positions, 'carrier').x);
    expect(at(positions, 'carrier').x).toBeLessThan(at(positions, 'ring').x);
  });

  it.each(exampleNames())('lays out %s without overlaps', async (name) => {
    const doc = withoutLayout(example(name));
    const positions = await layoutPositions(doc);
    expect(overlapping(doc, positions)).toEqual([]);
  });

  it('puts torsion sensors below their flexible shaft and lays out loose parts too', async () => {
    const doc: DraftDocument = {
      schema_version: 1,
      components: [
        { id: 'a', type: 'rigid_shaft', inertia: 1, damping: 0 },
        { id: 'b', type: 'rigid_shaft', inertia: 1, damping: 0 },
        { id: 'k', type: 'flexible_shaft', ports: { a: 'a', b: 'b' }, stiffness: 1, damping: 0 },
        { id: 'm', type: 'torsion_sensor', ports: { flexible_shaft: 'k' } },
        { id: 'loose', type: 'spur_gear', ports: {}, teeth_primary: 1, teeth_secondary: 2 },
        { id: 'T', type: 'torque_input', ports: {} },
      ],
    };
    const positions = await layoutPositions(doc);
    expect(overlapping(doc, positions)).toEqual([]);
    expect(at(positions, 'm').x).toBe(at(positions, 'k').x);
    expect(at(positions, 'm').y).toBeGreaterThan(at(positions, 'k').y);
  });
});

describe('layout helpers', () => {
  it('needsLayout: components and not one layout entry', () => {
    expect(needsLayout(withoutLayout(example('paper_fig3')))).toBe(true);
    expect(needsLayout({ ...example('paper_fig3'), layout: {} })).toBe(true);
    expect(needsLayout(example('paper_fig3'))).toBe(false);
    expect(needsLayout({ schema_version: 1, components: [] })).toBe(false);
  });

  it('withPositions writes the layout last, keeping extra properties', () => {
    const doc: DraftDocument = {
      schema_version: 1,
      components: [{ id: 'a', type: 'rigid_shaft', inertia: 1, damping: 0 }],
      layout: { a: { x: 1, y: 2, colour: 'red' } },
    };
    expect(withPositions(doc, { a: { x: 5, y: 6 } }).layout).toEqual({ a: { x: 5, y: 6, colour: 'red' } });
    const bare = withPositions(withoutLayout(doc), { a: { x: 5, y: 6 } });
    expect(Object.keys(bare)).toEqual(['schema_version', 'components', 'layout']);
  });

  it('feeds each connector from the shaft at its left-hand port', () => {
    const { graph } = buildLayoutGraph(chain(3));
    expect(graph.edges?.map((e) => `${e.sources.join()} -> ${e.targets.join()}`)).toEqual([
      's1.out -> f1.a',
      'f1.b -> s2.in',
      's2.out -> g2.primary',
      'g2.secondary -> s3.in',
    ]);
    // the torque input and the sensor are part of their shafts' boxes, not nodes of their own
    expect(graph.children?.map((c) => c.id)).toEqual(['s1', 'f1', 's2', 'g2', 's3']);
  });
});
