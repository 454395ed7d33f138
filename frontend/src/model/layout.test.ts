import { describe, expect, it } from 'vitest';
import { portSlots } from './components';
import type { Rect } from './geometry';
import {
  buildLayoutGraph,
  flowEnds,
  footprintRect,
  LARGE_LAYOUT,
  layoutDrawing,
  layoutPositions,
  needsLayout,
  shouldWrap,
  withPositions,
  type DrawingLayout,
  type Positions,
} from './layout';
import { example, exampleNames } from './testing';
import type { DraftComponent, DraftDocument } from './types';
import { countCrossings, drawnWires, portPoints, symbolRect } from './wires';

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

/**
 * Every route runs at right angles from its port's handle on the symbol to its shaft's outline, for
 * the positions it was made for.
 */
function assertRoutesFit(doc: DraftDocument, { positions, routes }: DrawingLayout): void {
  const byId = new Map(doc.components.map((c) => [c.id, c]));
  for (const [id, route] of routes) {
    const [connector = '', port = ''] = id.split(':');
    const c = byId.get(connector);
    const start = c && portPoints(c, at(positions, connector), (k) => positions[k]).get(port);
    expect(start, id).toBeDefined();
    if (!c || !start) continue;
    const shaft = byId.get(start.shaft);
    expect(route.source).toEqual(at(positions, connector));
    expect(route.target).toEqual(at(positions, start.shaft));
    const first = route.points[0];
    const last = route.points.at(-1);
    expect(first, id).toEqual(start.point);
    for (let i = 1; i < route.points.length; i += 1) {
      const [a, b] = [route.points[i - 1], route.points[i]];
      expect(Math.min(Math.abs((a?.x ?? 0) - (b?.x ?? 0)), Math.abs((a?.y ?? 0) - (b?.y ?? 0))), `${id} segment ${String(i)}`).toBeLessThan(0.01);
    }
    if (!shaft || !last) continue;
    const r = symbolRect(shaft, at(positions, start.shaft));
    const onOutline =
      ((Math.abs(last.x - r.x) < 0.01 || Math.abs(last.x - r.x - r.width) < 0.01) && last.y >= r.y && last.y <= r.y + r.height) ||
      ((Math.abs(last.y - r.y) < 0.01 || Math.abs(last.y - r.y - r.height) < 0.01) && last.x >= r.x && last.x <= r.x + r.width);
    expect(onOutline, `${id} ends on the outline of ${shaft.id}`).toBe(true);
  }
}

/**
 * The wire crossings of the presets' Tidy layout before issue 18 (ELK's polyline layout, every
 * wire a straight line from its port to its shaft; measured at commit 4f7975c).
 */
const CROSSINGS_BEFORE: Record<string, number> = {
  eight_speed_automatic: 2,
  eight_speed_drivetrain: 4,
  paper_fig3: 0,
  ravigneaux: 2,
  simple_planetary: 0,
  simpson_three_speed: 3,
  ten_speed_automatic: 6,
  ten_speed_drivetrain: 10,
  ths_ii_drivetrain: 1,
  ths_ii_power_split: 1,
};

describe('Tidy layout over the presets (issue 18)', () => {
  it.each(exampleNames())(
    '%s: the power flows left to right, the wires run at right angles and cross no more than before',
    async (name) => {
      const doc = withoutLayout(example(name));
      const laid = await layoutDrawing(doc);
      const { positions, routes } = laid;
      expect(overlapping(doc, positions)).toEqual([]);
      // the input shaft (with its torque input) left of every output shaft (with its sensors)
      const ends = flowEnds(doc);
      const input = ends.input ?? '';
      expect(input, 'every preset has an input').not.toBe('');
      expect(ends.outputs.size, 'every preset has an output').toBeGreaterThan(0);
      for (const out of ends.outputs) expect(at(positions, input).x, `${input} left of ${out}`).toBeLessThan(at(positions, out).x);
      const on = (shaft: string, type: string) =>
        doc.components.filter((c) => c.type === type && portSlots(c)[0]?.value === shaft).map((c) => at(positions, c.id).x);
      const torques = on(input, 'torque_input');
      const sensors = [...ends.outputs].flatMap((out) => on(out, 'speed_sensor'));
      for (const t of torques) for (const s of sensors) expect(t).toBeLessThan(s);
      // every wire between two boxes has its route, with bends where its ends are not in line
      const wires = drawnWires(doc, positions, routes);
      const satellites = new Set(
        doc.components.filter((c) => ['torque_input', 'speed_sensor', 'ground', 'torsion_sensor'].includes(c.type)).map((c) => c.id),
      );
      const between = [...wires.keys()].filter((id) => !satellites.has(id.split(':')[0] ?? ''));
      expect([...routes.keys()].sort()).toEqual(between.sort());
      expect([...routes.values()].some((r) => r.points.length > 2)).toBe(true);
      assertRoutesFit(doc, laid);
      // the crossings: no more than before (a preset measured before), else than straight lines would have
      const routed = countCrossings(wires.values());
      const straight = countCrossings(drawnWires(doc, positions).values());
      const before = CROSSINGS_BEFORE[name];
      console.info(`${name}: ${String(routed)} crossings routed (straight lines: ${String(straight)}; before: ${String(before ?? '-')})`);
      expect(routed).toBeLessThanOrEqual(before ?? straight);
    },
    30_000,
  );

  it('puts the output of a carrier (a left-hand port) right of its planetary set', async () => {
    // 10-speed: the output is carrier 4; drawn by its port's side it would land left of PS4
    const doc = withoutLayout(example('ten_speed_automatic'));
    const { graph } = buildLayoutGraph(doc);
    const edge = graph.edges?.find((e) => e.id === 'PS4:carrier');
    expect(`${edge?.sources.join() ?? ''} -> ${edge?.targets.join() ?? ''}`).toBe('PS4.carrier -> output.in');
    expect(graph.children?.find((c) => c.id === 'output')?.layoutOptions?.['elk.layered.layering.layerConstraint']).toBe('LAST');
    expect(graph.children?.find((c) => c.id === 'input')?.layoutOptions?.['elk.layered.layering.layerConstraint']).toBe('FIRST');
    const { positions } = await layoutDrawing(doc);
    // every planetary set and clutch between the input and the output
    for (const c of doc.components) {
      if (c.type !== 'planetary_gear' && c.type !== 'clutch') continue;
      expect(at(positions, c.id).x, c.id).toBeGreaterThan(at(positions, 'input').x);
      expect(at(positions, c.id).x, c.id).toBeLessThan(at(positions, 'output').x);
    }
  }, 30_000);
});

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
    const laid = await layoutDrawing(doc);
    const positions = laid.positions;
    const measures = performance.getEntriesByName('gearspace:layout', 'measure') as PerformanceMeasure[];
    expect((measures.at(-1)?.detail as { runs: number } | undefined)?.runs).toBe(1);
    // the wires within a row keep ELK's routes (shifted with their row), nothing crosses
    expect(laid.routes.size).toBeGreaterThan(n * 0.8);
    assertRoutesFit(doc, laid);
    expect(countCrossings(drawnWires(doc, positions, laid.routes).values())).toBe(0);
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
          expect(Math.abs(me.y - shaft.y), c.id).toBeLessThan(200); // (below its caption)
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
