import { describe, expect, it } from 'vitest';
import { createComponent, setPort } from './components';
import {
  documentToGraph,
  edgesFromNodes,
  emptyDocument,
  graphToDocument,
  makeNode,
  modelKey,
  parseDocument,
  parseDocumentText,
  serializeDocument,
  TARGET_HANDLE,
} from './document';
import { example, exampleNames, exampleText } from './testing';
import type { DraftDocument } from './types';

describe('document <-> graph round trip', () => {
  it('finds the shared examples', () => {
    expect(exampleNames()).toEqual(
      expect.arrayContaining(['paper_fig3', 'simple_planetary', 'ravigneaux', 'eight_speed_automatic']),
    );
  });

  for (const name of exampleNames()) {
    it(`gives back ${name}.json exactly (layout, key order and all)`, () => {
      const doc = example(name);
      const graph = documentToGraph(doc);
      const back = graphToDocument(graph.nodes, graph.meta);
      expect(back).toEqual(doc);
      expect(JSON.stringify(back)).toBe(JSON.stringify(doc));
    });

    it(`opens ${name}.json as a file and saves it back unchanged`, () => {
      const parsed = parseDocumentText(exampleText(name));
      expect(parsed.ok).toBe(true);
      if (!parsed.ok) return;
      const graph = documentToGraph(parsed.doc);
      const saved = serializeDocument(graphToDocument(graph.nodes, graph.meta));
      expect(JSON.parse(saved)).toEqual(JSON.parse(exampleText(name)));
      const again = parseDocumentText(saved);
      expect(again.ok && again.doc).toEqual(parsed.doc);
    });
  }

  it('makes one edge per connected port, from the port handle to the shaft', () => {
    const graph = documentToGraph(example('paper_fig3'));
    // fs: a, b; gear: primary, secondary; diff: sun, ring, carrier (planet not connected);
    // three torque inputs and three speed sensors.
    expect(graph.edges).toHaveLength(2 + 2 + 3 + 3 + 3);
    const gear = graph.edges.filter((e) => e.source === 'gear');
    expect(gear.map((e) => [e.sourceHandle, e.target, e.targetHandle])).toEqual([
      ['primary', 'w1', TARGET_HANDLE],
      ['secondary', 'w2', TARGET_HANDLE],
    ]);
    const diff = graph.edges.filter((e) => e.source === 'diff').map((e) => `${e.sourceHandle ?? ''}->${e.target}`);
    expect(diff.sort()).toEqual(['carrier->w3', 'ring->w4', 'sun->w5']);
    expect(graph.edges.every((e) => e.data?.valid)).toBe(true);
  });

  it('keeps ids, labels, parameters, state_priority and layout', () => {
    const graph = documentToGraph(example('paper_fig3'));
    const w1 = graph.nodes.find((n) => n.id === 'w1');
    expect(w1?.position).toEqual(example('paper_fig3').layout?.w1);
    expect(w1?.data.component).toMatchObject({ label: 'Engine and flywheel', inertia: { symbol: 'J_1', value: 0.2 } });
    expect(graph.meta.statePriority).toEqual(['w1', 'w4', 'w5']);
    expect(w1?.ariaLabel).toBe('Rigid shaft w1: Engine and flywheel');
  });

  it('writes moved positions to the layout', () => {
    const graph = documentToGraph(example('simple_planetary'));
    const nodes = graph.nodes.map((n) => (n.id === 'sun' ? { ...n, position: { x: 10, y: 20 } } : n));
    expect(graphToDocument(nodes, graph.meta).layout?.sun).toEqual({ x: 10, y: 20 });
  });

  it('keeps extra properties of layout entries', () => {
    const doc: DraftDocument = {
      schema_version: 1,
      components: [{ id: 's', type: 'rigid_shaft', inertia: 1, damping: 0 }],
      layout: { s: { x: 1, y: 2, collapsed: true } },
    };
    const g = documentToGraph(doc);
    expect(graphToDocument(g.nodes, g.meta)).toEqual(doc);
  });

  it('places components without layout below the others and writes them only once moved', () => {
    const doc: DraftDocument = {
      schema_version: 1,
      components: [
        { id: 'a', type: 'rigid_shaft', inertia: 1, damping: 0 },
        { id: 'b', type: 'rigid_shaft', inertia: 1, damping: 0 },
      ],
      layout: { a: { x: 100, y: 50 } },
    };
    const g = documentToGraph(doc);
    expect(g.nodes[1]?.position).toEqual({ x: 100, y: 200 });
    expect(graphToDocument(g.nodes, g.meta)).toEqual(doc);
    const moved = g.nodes.map((n) => (n.id === 'b' ? { ...n, data: { component: n.data.component } } : n));
    expect(graphToDocument(moved, g.meta).layout).toEqual({ a: { x: 100, y: 50 }, b: { x: 100, y: 200 } });
  });

  it('round-trips a document without layout, name or state_priority', () => {
    const doc: DraftDocument = { schema_version: 1, components: [] };
    const g = documentToGraph(doc);
    expect(graphToDocument(g.nodes, g.meta)).toEqual(doc);
    const empty = emptyDocument();
    const ge = documentToGraph(empty);
    expect(graphToDocument(ge.nodes, ge.meta)).toEqual(empty);
  });

  it('round-trips planetary members: absent, null, connected', () => {
    const doc: DraftDocument = {
      schema_version: 1,
      components: [
        { id: 's', type: 'rigid_shaft', inertia: 1, damping: 0 },
        {
          id: 'p',
          type: 'planetary_gear',
          ports: { sun: 's', carrier: null, planets: [null, 's'] },
          teeth_sun: 10,
          teeth_planets: [5, 6],
        },
      ],
    };
    const g = documentToGraph(doc);
    expect(graphToDocument(g.nodes, g.meta)).toEqual(doc);
    expect(g.edges.map((e) => e.sourceHandle)).toEqual(['sun', 'planet-2']);
  });

  it('does not draw wires to missing or non-shaft components, and marks wrong-type wires', () => {
    const doc: DraftDocument = {
      schema_version: 1,
      components: [
        { id: 's', type: 'rigid_shaft', inertia: 1, damping: 0 },
        { id: 'f', type: 'flexible_shaft', ports: { a: 's', b: 'nowhere' }, stiffness: 1, damping: 0 },
        { id: 't', type: 'torque_input', ports: { shaft: 'f' } },
        { id: 'n', type: 'speed_sensor', ports: { shaft: 't' } },
      ],
    };
    const edges = documentToGraph(doc).edges;
    expect(edges.map((e) => [e.id, e.data?.valid])).toEqual([
      ['f:a', true],
      ['t:shaft', false],
    ]);
  });

  it('derives edges from ports after a connection', () => {
    const shaft = makeNode(createComponent('rigid_shaft', 'shaft1'), { x: 0, y: 0 });
    const gear = makeNode(setPort(createComponent('spur_gear', 'gear1'), 'secondary', 'shaft1'), { x: 150, y: 0 });
    expect(edgesFromNodes([shaft, gear]).map((e) => e.id)).toEqual(['gear1:secondary']);
    expect(edgesFromNodes([shaft, gear], new Set(['gear1:secondary']))[0]?.selected).toBe(true);
  });
});

describe('parseDocument (opening a file)', () => {
  it('refuses non-JSON text with a clear message', () => {
    const r = parseDocumentText('{"schema_version": 1, "components": [');
    expect(r.ok).toBe(false);
    expect(!r.ok && r.message).toMatch(/not valid JSON/);
  });

  it.each([
    [[], /expected a JSON object/],
    [null, /expected a JSON object/],
    [{ components: [] }, /schema_version.*missing/],
    [{ schema_version: 2, components: [] }, /newer version of Gearspace \(schema_version 2\)/],
    [{ schema_version: 1 }, /"components" must be a list/],
    [{ schema_version: 1, components: [42] }, /Component 1 is not an object/],
    [{ schema_version: 1, components: [{ type: 'ground' }] }, /no valid "id"/],
    [{ schema_version: 1, components: [{ id: '1x', type: 'ground' }] }, /no valid "id"/],
    [{ schema_version: 1, components: [{ id: 'g', type: 'flywheel' }] }, /unknown type "flywheel"/],
    [
      {
        schema_version: 1,
        components: [
          { id: 'g', type: 'ground' },
          { id: 'g', type: 'ground' },
        ],
      },
      /more than one component/,
    ],
    [{ schema_version: 1, components: [{ id: 'g', type: 'ground', ports: [] }] }, /ports of "g" must be an object/],
    [{ schema_version: 1, components: [{ id: 'p', type: 'planetary_gear', ports: {} }] }, /teeth_planets/],
    [{ schema_version: 1, components: [], layout: { a: { x: 1 } } }, /layout entry of "a"/],
    [{ schema_version: 1, components: [], state_priority: 'w1' }, /state_priority/],
  ])('refuses %j', (value, message) => {
    const r = parseDocument(value);
    expect(r.ok).toBe(false);
    expect(!r.ok && r.message).toMatch(message);
  });

  it('accepts an incomplete drawing (the service reports what is missing)', () => {
    const r = parseDocument({ schema_version: 1, components: [{ id: 'T', type: 'torque_input' }] });
    expect(r.ok).toBe(true);
  });

  it('puts top-level fields in schema order and drops unknown ones', () => {
    const r = parseDocument({ layout: {}, components: [], extra: 1, name: 'n', schema_version: 1 });
    expect(r.ok && Object.keys(r.doc)).toEqual(['schema_version', 'name', 'components', 'layout']);
  });
});

describe('modelKey', () => {
  it('ignores layout, labels, name and description', () => {
    const doc = example('paper_fig3');
    const other = structuredClone(doc);
    other.name = 'other';
    other.layout = {};
    other.components = other.components.map((c) => ({ ...c, label: 'x' }));
    expect(modelKey(other)).toBe(modelKey(doc));
    other.description = 'other';
    expect(modelKey(other)).toBe(modelKey(doc));
    other.state_priority = ['w2'];
    expect(modelKey(other)).not.toBe(modelKey(doc));
  });

  it('is the document without the model-neutral fields, an absent state_priority as an empty one', () => {
    const doc = example('simple_planetary');
    const withoutPriority = structuredClone(doc);
    delete withoutPriority.state_priority;
    expect(modelKey(withoutPriority)).toBe(modelKey({ ...withoutPriority, state_priority: [] }));
    const unlabelled = doc.components.map((c) => {
      const copy: Record<string, unknown> = { ...c };
      delete copy.label;
      return copy;
    });
    expect(JSON.parse(modelKey(doc))).toEqual({ components: unlabelled, state_priority: doc.state_priority ?? [] });
  });
});
