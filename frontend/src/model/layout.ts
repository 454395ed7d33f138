// Automatic layout of a drivetrain drawing with ELK's layered algorithm (elkjs). Pure, apart
// from layoutPositions, which loads elkjs on first use (a dynamic import: the editor's first
// screen does not carry it) and runs it.
//
// The graph given to ELK follows the drivetrain's structure, left to right:
//  - every rigid shaft is one ELK node, a box holding the shaft with its torque inputs above it
//    and its speed sensors and grounds below it (so they are drawn next to their shaft);
//  - every connector (flexible shaft, spur gear, clutch, planetary set) is one ELK node with a
//    port where each of its handles is drawn (fixed positions: ELK respects the sides), and
//    torsion sensors below a flexible shaft are part of its box;
//  - a connector's left-hand port is fed by its shaft (edge shaft -> connector), its right-hand
//    and bottom ports feed theirs (connector -> shaft): the connector lands between the shafts
//    it joins;
//  - the power flows left to right, as the Tidy layout button promises (issue 18): the input
//    shaft (the shift table's, else the first torque input's) is in ELK's first layer, the
//    output shafts (the shift table's, else the shafts with a sensor or torque input farthest
//    from the input) in its last, and every wire of theirs points away from the input and
//    toward the output whatever side its port is on (ELK routes it around the connector);
//  - the nodes are given in power-flow order (breadth first from the shaft of the first torque
//    input) and ELK keeps that order where it can, which makes the result deterministic.
//
// The result maps back to the canvas positions of every component (node centres, as the canvas
// uses nodeOrigin [0.5, 0.5]) and to the routes of the wires: ELK routes the edges orthogonally
// (bends at right angles, between the layers), and each ELK edge is one wire, drawn along its
// route by WireEdge while its two nodes stay where the layout put them. A drawing too long for
// one row is cut into rows (rows.ts): by ELK's graph wrapping (a second run), or for a large graph
// (a chain of hundreds of shafts) by cutIntoRows, from the first run: ELK takes seconds for each
// run of a graph that large (issue 17). The power flow's ends and order: flow.ts.
import type { ELK, ElkExtendedEdge, ElkNode, ElkPort } from 'elkjs/lib/elk-api';
import { componentSpec } from './captions';
import { portSlots, type Side } from './components';
import { NODE_SIZE, type Point, type Rect } from './geometry';
import type { ComponentType, DraftComponent, DraftDocument, LayoutEntry } from './types';
import { flowEnds, flowOrder, targetOf, type FlowEnds } from './flow';
import { cutIntoRows, shouldWrap, WRAP_OPTIONS } from './rows';
import { countCrossings, drawnWires, portPoints, reachEnds, symbolRect, type WireRoute, type WireRoutes } from './wires';

export { flowEnds, type FlowEnds } from './flow';
export { cutIntoRows, ROW_GAP, shouldWrap, WRAP_ASPECT, WRAP_OPTIONS, WRAP_WIDTH } from './rows';
export { reachEnds } from './wires';

export type Positions = Record<string, { x: number; y: number }>;

/** Gaps of the layout, in canvas pixels. */
const GAP_SATELLITE = 26; // between a shaft and the inputs above / sensors below it
const GAP_ROW = 18; // between satellites side by side
const PORT_LABEL_CHAR = 5.5; // width of a character of a port's short label ("prim", "a", "C")
const CAPTION_GAP = 5; // the caption starts 5 px below the symbol (styles/canvas.css .gs-node__caption)
const CAPTION_LOW = 11; // ... 16 px when the node has ports at the bottom
// The caption's room: its text is at least 9.5 px on screen, so it grows in the drawing when zoomed
// out, up to 24 px at 40 % zoom (styles/canvas.css); the layout keeps room for it at its largest,
// so captions never run into their neighbours, whatever the zoom a drawing is fitted at
const ID_LINE = 28; // 24 px text
const SPEC_LINE = 28; // a gear's teeth and ratio, a planetary set's teeth, a clutch's state (captions.ts)
const LABEL_LINES = 56; // two lines
const LABEL_WIDTH = 150; // the caption box at its widest
const ID_CHAR = 16.5; // a character of the id (bold 24 px); an id is not cut
const SPEC_CHAR = 14.5; // ... of the data line (cut at the caption box)

export const ELK_OPTIONS: Record<string, string> = {
  'elk.algorithm': 'layered',
  'elk.direction': 'RIGHT',
  'elk.edgeRouting': 'ORTHOGONAL',
  'elk.layered.spacing.nodeNodeBetweenLayers': '30',
  'elk.spacing.nodeNode': '26',
  'elk.spacing.edgeNode': '14',
  'elk.spacing.componentComponent': '60',
  'elk.layered.nodePlacement.strategy': 'BRANDES_KOEPF',
  'elk.layered.nodePlacement.bk.fixedAlignment': 'BALANCED',
  'elk.layered.considerModelOrder.strategy': 'NODES_AND_EDGES',
  'elk.layered.crossingMinimization.semiInteractive': 'false',
  'elk.randomSeed': '1',
};

/** The room a component takes on the canvas: its symbol, caption and port labels. */
export interface Footprint {
  width: number;
  height: number;
  /** Where the symbol's top left corner lies in the footprint. */
  symbolX: number;
  symbolY: number;
}

/** The room the short port labels take beside a side of the symbol (9 px bold text). */
function sideLabels(c: DraftComponent, side: Side): number {
  const longest = Math.max(0, ...portSlots(c).filter((s) => s.side === side).map((s) => s.short.length));
  return longest === 0 ? 0 : Math.round(PORT_LABEL_CHAR * longest + 6);
}

export function footprint(c: DraftComponent): Footprint {
  const size = NODE_SIZE[c.type];
  const label = typeof c.label === 'string' && c.label !== '';
  const specText = componentSpec(c);
  // the id may be wider than the caption box (it is not cut); the data line is cut at the box
  const idWidth = ID_CHAR * c.id.length + 8;
  const specWidth = specText === null ? 0 : Math.min(LABEL_WIDTH, SPEC_CHAR * specText.length + 8);
  const captionWidth = Math.max(label ? LABEL_WIDTH : 0, idWidth, specWidth);
  const bottomPorts = portSlots(c).some((s) => s.side === 'bottom');
  const left = sideLabels(c, 'left');
  const right = sideLabels(c, 'right');
  const top = 0;
  const body = left + size.width + right;
  // the caption is centred on the symbol, which sits off centre when its port labels differ
  const width = Math.max(body, captionWidth + Math.abs(left - right));
  const captionHeight =
    CAPTION_GAP + (bottomPorts ? CAPTION_LOW : 0) + ID_LINE + (specText !== null ? SPEC_LINE : 0) + (label ? LABEL_LINES : 0);
  return {
    width,
    height: top + size.height + captionHeight,
    symbolX: (width - size.width) / 2 + (left - right) / 2,
    symbolY: top,
  };
}

/** The rectangle a component at canvas position `center` takes (symbol, caption, labels). */
export function footprintRect(c: DraftComponent, center: { x: number; y: number }): Rect {
  const f = footprint(c);
  const size = NODE_SIZE[c.type];
  return {
    x: center.x - size.width / 2 - f.symbolX,
    y: center.y - size.height / 2 - f.symbolY,
    width: f.width,
    height: f.height,
  };
}

const SATELLITE_ABOVE: ReadonlySet<ComponentType> = new Set(['torque_input']);
const SATELLITE_BELOW: ReadonlySet<ComponentType> = new Set(['speed_sensor', 'ground', 'torsion_sensor']);

/**
 * A box: one main component with the satellites drawn above and below it, and in a large graph
 * maybe a trailing connector drawn right after it (see trailingConnectors).
 */
interface Box {
  main: DraftComponent;
  above: DraftComponent[];
  below: DraftComponent[];
  trailing?: DraftComponent;
  /** Every component drawn in the box. */
  members: DraftComponent[];
  width: number;
  height: number;
  /** Offsets of each member's footprint in the box. */
  offsets: Map<string, { x: number; y: number }>;
}

type FootprintOf = (c: DraftComponent) => Footprint;

function row(members: DraftComponent[], footprintOf: FootprintOf): { width: number; height: number } {
  const fs = members.map(footprintOf);
  return {
    width: fs.reduce((w, f) => w + f.width, 0) + GAP_ROW * Math.max(0, fs.length - 1),
    height: Math.max(0, ...fs.map((f) => f.height)),
  };
}

function makeBox(
  main: DraftComponent,
  above: DraftComponent[],
  below: DraftComponent[],
  footprintOf: FootprintOf,
  trailing?: DraftComponent,
): Box {
  const f = footprintOf(main);
  const top = row(above, footprintOf);
  const bottom = row(below, footprintOf);
  const width = Math.max(f.width, top.width, bottom.width);
  const offsets = new Map<string, { x: number; y: number }>();
  let y = 0;
  const place = (members: DraftComponent[], rowWidth: number, rowHeight: number) => {
    let x = (width - rowWidth) / 2;
    for (const m of members) {
      const mf = footprintOf(m);
      offsets.set(m.id, { x, y: y + (rowHeight - mf.height) });
      x += mf.width + GAP_ROW;
    }
  };
  if (above.length) {
    place(above, top.width, top.height);
    y += top.height + GAP_SATELLITE;
  }
  offsets.set(main.id, { x: (width - f.width) / 2, y });
  y += f.height;
  if (below.length) {
    y += GAP_SATELLITE;
    let x = (width - bottom.width) / 2;
    for (const m of below) {
      offsets.set(m.id, { x, y });
      x += footprintOf(m).width + GAP_ROW;
    }
    y += bottom.height;
  }
  const members = [...above, main, ...below];
  if (!trailing) return { main, above, below, members, width, height: y, offsets };
  // one layer spacing to the right of the column, its ports in line with the shaft's (straight wires)
  const t = footprintOf(trailing);
  const tSize = NODE_SIZE[trailing.type];
  const centre = (offsets.get(main.id)?.y ?? 0) + f.symbolY + NODE_SIZE[main.type].height / 2;
  const tTop = centre - tSize.height / 2 - t.symbolY;
  const down = Math.max(0, -tTop); // a trailing connector taller than the column above its shaft
  for (const [id, o] of offsets) offsets.set(id, { x: o.x, y: o.y + down });
  offsets.set(trailing.id, { x: width + SPACING_LAYERS, y: tTop + down });
  return {
    main,
    above,
    below,
    trailing,
    members: [...members, trailing],
    width: width + SPACING_LAYERS + t.width,
    height: Math.max(y, tTop + t.height) + down,
    offsets,
  };
}

const SPACING_LAYERS = Number(ELK_OPTIONS['elk.layered.spacing.nodeNodeBetweenLayers']);

/**
 * In a large graph (LARGE_LAYOUT), the connectors that only join two rigid shafts from left to
 * right (a flexible shaft, a spur gear or a clutch in a chain) ride in the box of the shaft on
 * their left when that shaft feeds nothing else, right after it, in line: ELK then lays out half
 * the nodes and ports of a chain, in about half the time. Keyed by the shaft they follow.
 */
function trailingConnectors(
  doc: DraftDocument,
  byId: ReadonlyMap<string, DraftComponent>,
  hasSatellites: (id: string) => boolean,
): Map<string, DraftComponent> {
  const isShaft = (v: unknown): v is string => typeof v === 'string' && byId.get(v)?.type === 'rigid_shaft';
  const feeds = new Map<string, number>(); // how many ports on a left-hand side each shaft feeds
  const candidates: [string, DraftComponent][] = [];
  for (const c of doc.components) {
    if (c.type === 'rigid_shaft') continue;
    const slots = portSlots(c);
    for (const slot of slots) {
      if (slot.side === 'left' && isShaft(slot.value)) feeds.set(slot.value, (feeds.get(slot.value) ?? 0) + 1);
    }
    const [left, right] = [slots.find((x) => x.side === 'left'), slots.find((x) => x.side === 'right')];
    if (slots.length !== 2 || !left || !right || hasSatellites(c.id)) continue;
    if (isShaft(left.value) && isShaft(right.value) && left.value !== right.value) candidates.push([left.value, c]);
  }
  return new Map(candidates.filter(([shaft]) => feeds.get(shaft) === 1));
}

/** A wire as an ELK edge: its connector and shaft, and whether ELK's edge runs from the shaft. */
export interface LayoutWire {
  connector: string;
  port: string;
  shaft: string;
  fromShaft: boolean;
}

/** The ELK ports of a connector whose symbol's top left corner is at (sx, sy) in its box, and its edges. */
function connectorPorts(
  c: DraftComponent,
  sx: number,
  sy: number,
  byId: ReadonlyMap<string, DraftComponent>,
  trailing: boolean,
  ends: FlowEnds,
  wires: Map<string, LayoutWire>,
): { ports: ElkPort[]; edges: ElkExtendedEdge[] } {
  const size = NODE_SIZE[c.type];
  const ports: ElkPort[] = [];
  const edges: ElkExtendedEdge[] = [];
  const slots = portSlots(c);
  const bySide = new Map<Side, number>();
  for (const s of slots) bySide.set(s.side, (bySide.get(s.side) ?? 0) + 1);
  const index = new Map<Side, number>();
  for (const s of slots) {
    const i = index.get(s.side) ?? 0;
    index.set(s.side, i + 1);
    // a trailing connector's left-hand port meets its host shaft inside the box: no port, no edge
    if (trailing && s.side === 'left') continue;
    const fraction = (i + 1) / ((bySide.get(s.side) ?? 1) + 1);
    const x = s.side === 'left' ? sx : s.side === 'right' ? sx + size.width : sx + size.width * fraction;
    const y = s.side === 'top' ? sy : s.side === 'bottom' ? sy + size.height : sy + size.height * fraction;
    ports.push({
      id: `${c.id}.${s.key}`,
      x,
      y,
      width: 0,
      height: 0,
      layoutOptions: { 'elk.port.side': ELK_SIDE[s.side] },
    });
    const target = typeof s.value === 'string' ? byId.get(s.value) : undefined;
    if (target?.type !== 'rigid_shaft' || target.id === c.id) continue;
    // the shaft of a left-hand port to the left, others to the right; but the input always on
    // the left and the outputs always on the right (their wires go round the connector)
    const fromShaft = target.id === ends.input || (s.side === 'left' && !ends.outputs.has(target.id));
    const id = `${c.id}:${s.key}`;
    wires.set(id, { connector: c.id, port: s.key, shaft: target.id, fromShaft });
    edges.push(
      fromShaft
        ? { id, sources: [`${target.id}.out`], targets: [`${c.id}.${s.key}`] }
        : { id, sources: [`${c.id}.${s.key}`], targets: [`${target.id}.in`] },
    );
  }
  return { ports, edges };
}

/**
 * Drawings of this many components or more, not counting the satellites (a chain of 150 shafts;
 * no preset comes near), are laid out the cheaper way: each ELK run of a graph that large takes
 * seconds. Their simple connectors ride in their shafts' boxes (trailingConnectors), and a row
 * too long is cut into rows here (cutIntoRows) rather than laid out a second time by ELK.
 */
export const LARGE_LAYOUT = 300;

const ELK_SIDE: Record<Side, string> = { left: 'WEST', right: 'EAST', top: 'NORTH', bottom: 'SOUTH' };

export interface LayoutGraph {
  graph: ElkNode;
  boxes: Map<string, Box>;
  /** Of LARGE_LAYOUT components or more (not counting satellites): laid out the cheaper way. */
  large: boolean;
  /** The wires that are ELK edges, by edge id (the canvas edge's id, `<connector>:<port>`). */
  wires: Map<string, LayoutWire>;
  ends: FlowEnds;
}

/** The ELK graph of a document (see the top of this file). */
export function buildLayoutGraph(doc: DraftDocument): LayoutGraph {
  const byId = new Map(doc.components.map((c) => [c.id, c]));
  const above = new Map<string, DraftComponent[]>();
  const below = new Map<string, DraftComponent[]>();
  const satellites = new Set<string>();
  for (const c of doc.components) {
    if (!SATELLITE_ABOVE.has(c.type) && !SATELLITE_BELOW.has(c.type)) continue;
    const t = targetOf(c);
    const host = t === undefined ? undefined : byId.get(t);
    if (!host || host.id === c.id) continue;
    const wants = c.type === 'torsion_sensor' ? 'flexible_shaft' : 'rigid_shaft';
    if (host.type !== wants) continue;
    const side = SATELLITE_ABOVE.has(c.type) ? above : below;
    side.set(host.id, [...(side.get(host.id) ?? []), c]);
    satellites.add(c.id);
  }
  // Power-flow order: each shaft, then the connectors it feeds, in document order.
  const order: string[] = [];
  const placed = new Set<string>();
  const put = (id: string) => {
    if (!placed.has(id) && !satellites.has(id) && byId.has(id)) {
      placed.add(id);
      order.push(id);
    }
  };
  // the connectors at each shaft, in document order (indexed once: a scan of every component
  // per shaft made a chain of 1,000 shafts take seconds here)
  const connectorsAt = new Map<string, string[]>();
  for (const c of doc.components) {
    if (c.type === 'rigid_shaft' || satellites.has(c.id)) continue;
    const shafts = new Set(portSlots(c).map((s) => s.value));
    for (const shaft of shafts) {
      if (typeof shaft !== 'string') continue;
      const list = connectorsAt.get(shaft);
      if (list) list.push(c.id);
      else connectorsAt.set(shaft, [c.id]);
    }
  }
  for (const shaft of flowOrder(doc)) {
    put(shaft);
    for (const id of connectorsAt.get(shaft) ?? []) put(id);
  }
  for (const c of doc.components) put(c.id);
  const large = order.length >= LARGE_LAYOUT;
  const trailing = large
    ? trailingConnectors(doc, byId, (id) => above.has(id) || below.has(id))
    : new Map<string, DraftComponent>();
  const riding = new Set([...trailing.values()].map((c) => c.id));
  const ends = flowEnds(doc);
  const wires = new Map<string, LayoutWire>();

  // each footprint once (they take the port slots apart)
  const footprints = new Map<DraftComponent, Footprint>();
  const footprintOf = (c: DraftComponent) => {
    let f = footprints.get(c);
    if (!f) footprints.set(c, (f = footprint(c)));
    return f;
  };
  const boxes = new Map<string, Box>();
  const children: ElkNode[] = [];
  const edges: ElkExtendedEdge[] = [];
  for (const id of order) {
    const c = byId.get(id);
    if (!c || riding.has(id)) continue;
    const box = makeBox(c, above.get(id) ?? [], below.get(id) ?? [], footprintOf, trailing.get(id));
    boxes.set(id, box);
    const symbolAt = (m: DraftComponent) => {
      const offset = box.offsets.get(m.id) ?? { x: 0, y: 0 };
      const f = footprintOf(m);
      return { sx: offset.x + f.symbolX, sy: offset.y + f.symbolY };
    };
    const { sx, sy } = symbolAt(c);
    const ports: ElkPort[] = [];
    if (c.type === 'rigid_shaft') {
      const size = NODE_SIZE[c.type];
      for (const [key, side, x] of [
        ['in', 'WEST', sx],
        ['out', 'EAST', sx + size.width],
      ] as const) {
        if (key === 'out' && box.trailing) continue; // it feeds only its trailing connector
        ports.push({
          id: `${id}.${key}`,
          x,
          y: sy + size.height / 2,
          width: 0,
          height: 0,
          layoutOptions: { 'elk.port.side': side },
        });
      }
    } else {
      const own = connectorPorts(c, sx, sy, byId, false, ends, wires);
      ports.push(...own.ports);
      edges.push(...own.edges);
    }
    if (box.trailing) {
      const at = symbolAt(box.trailing);
      const rides = connectorPorts(box.trailing, at.sx, at.sy, byId, true, ends, wires);
      ports.push(...rides.ports);
      edges.push(...rides.edges);
    }
    const layoutOptions: Record<string, string> = { 'elk.portConstraints': 'FIXED_POS' };
    if (id === ends.input) layoutOptions['elk.layered.layering.layerConstraint'] = 'FIRST';
    else if (ends.outputs.has(id)) layoutOptions['elk.layered.layering.layerConstraint'] = 'LAST';
    children.push({ id, width: box.width, height: box.height, ports, layoutOptions });
  }
  return { graph: { id: 'root', layoutOptions: { ...ELK_OPTIONS }, children, edges }, boxes, large, wires, ends };
}

/**
 * The routes of the wires from ELK's answer, each from its port to its shaft, with the node
 * centres (`positions`) it was routed for. `moved` gives the shift of a node that was moved after
 * ELK (cutIntoRows): a route is shifted with its nodes, and left out when they moved apart.
 */
export function routesFromLayout(
  layout: LayoutGraph,
  result: ElkNode,
  positions: Positions,
  moved: ReadonlyMap<string, Point> = new Map(),
): Map<string, WireRoute> {
  const boxOf = new Map<string, string>();
  const byId = new Map<string, DraftComponent>();
  for (const [id, box] of layout.boxes) {
    for (const m of box.members) {
      boxOf.set(m.id, id);
      byId.set(m.id, m);
    }
  }
  const routes = new Map<string, WireRoute>();
  for (const edge of result.edges ?? []) {
    const wire = layout.wires.get(edge.id);
    const sections = edge.sections ?? [];
    if (!wire || sections.length === 0) continue;
    const source = positions[wire.connector];
    const target = positions[wire.shaft];
    if (!source || !target) continue;
    const a = moved.get(boxOf.get(wire.connector) ?? '') ?? { x: 0, y: 0 };
    const b = moved.get(boxOf.get(wire.shaft) ?? '') ?? { x: 0, y: 0 };
    if (a.x !== b.x || a.y !== b.y) continue;
    const points: Point[] = [];
    for (const section of sections) {
      for (const p of [section.startPoint, ...(section.bendPoints ?? []), section.endPoint]) {
        points.push({ x: p.x + a.x, y: p.y + a.y });
      }
    }
    if (wire.fromShaft) points.reverse();
    // ELK ends the route at the box's border; the symbols can lie inside their boxes (a caption
    // wider than the symbol): on to the port's handle, and on to the shaft's outline
    const connector = byId.get(wire.connector);
    const shaft = byId.get(wire.shaft);
    const port = connector && portPoints(connector, source, (id) => positions[id]).get(wire.port);
    if (!port || !shaft) continue;
    routes.set(edge.id, { points: reachEnds(points, port.point, symbolRect(shaft, target)), source, target });
  }
  return routes;
}

/** Canvas positions (node centres) of every component from ELK's answer. */
export function positionsFromLayout(layout: LayoutGraph, result: ElkNode): Positions {
  const out: Positions = {};
  for (const child of result.children ?? []) {
    const box = layout.boxes.get(child.id);
    if (!box) continue;
    for (const member of box.members) {
      const offset = box.offsets.get(member.id) ?? { x: 0, y: 0 };
      const f = footprint(member);
      const size = NODE_SIZE[member.type];
      out[member.id] = {
        x: Math.round((child.x ?? 0) + offset.x + f.symbolX + size.width / 2),
        y: Math.round((child.y ?? 0) + offset.y + f.symbolY + size.height / 2),
      };
    }
  }
  return out;
}

/** A document drawn without positions: no component has a layout entry. */
export function needsLayout(doc: DraftDocument): boolean {
  if (doc.components.length === 0) return false;
  const layout = doc.layout ?? {};
  return doc.components.every((c) => layout[c.id] === undefined);
}

/** The document with its components at `positions` (other layout properties kept). */
export function withPositions(doc: DraftDocument, positions: Positions): DraftDocument {
  const layout: Record<string, LayoutEntry> = {};
  for (const c of doc.components) {
    const p = positions[c.id];
    const old = doc.layout?.[c.id];
    if (p) layout[c.id] = { ...(old ?? {}), x: p.x, y: p.y };
    else if (old) layout[c.id] = old;
  }
  return { ...doc, layout };
}

let elkPromise: Promise<ELK> | undefined;

function elk() {
  elkPromise ??= import('elkjs/lib/elk.bundled.js').then((m) => new m.default());
  return elkPromise;
}

/** A drawing laid out: the canvas position (node centre) of every component, the routes of its wires. */
export interface DrawingLayout {
  positions: Positions;
  routes: WireRoutes;
}

/** How far cutIntoRows moved each node. */
function shifts(before: ElkNode, after: ElkNode): Map<string, Point> {
  const was = new Map((before.children ?? []).map((c) => [c.id, c]));
  const out = new Map<string, Point>();
  for (const c of after.children ?? []) {
    const old = was.get(c.id);
    if (old) out.set(c.id, { x: (c.x ?? 0) - (old.x ?? 0), y: (c.y ?? 0) - (old.y ?? 0) });
  }
  return out;
}

/**
 * Drawings of at most this many ELK nodes (every preset) are laid out a few times, with the
 * options of SMALL_CANDIDATES, and the layout whose wires cross least is kept: ELK's crossing
 * minimization starts from random orders, and its own count is not that of the routed wires.
 */
export const SMALL_LAYOUT = 60;
/**
 * The options tried on a small drawing, on top of ELK_OPTIONS (measured over the presets, issue 18):
 * Coffman-Graham layering (layers of bounded width: the connectors of a planetary automatic side
 * by side rather than one long column), more thorough crossing minimization, a few seeds.
 */
export const SMALL_CANDIDATES: readonly Record<string, string>[] = ['1', '2', '3', '4'].map((seed) => ({
  'elk.layered.layering.strategy': 'COFFMAN_GRAHAM',
  'elk.layered.crossingMinimization.greedySwitch.type': 'ONE_SIDED',
  'elk.layered.thoroughness': '30',
  'elk.randomSeed': seed,
}));

/** The crossings and the length of a layout's wires (which of two layouts reads better). */
function wireCost(doc: DraftDocument, drawn: DrawingLayout): { crossings: number; length: number } {
  const wires = drawnWires(doc, drawn.positions, drawn.routes);
  let length = 0;
  for (const points of wires.values()) {
    for (let i = 1; i < points.length; i += 1) {
      const [a, b] = [points[i - 1], points[i]];
      if (a && b) length += Math.abs(b.x - a.x) + Math.abs(b.y - a.y);
    }
  }
  return { crossings: countCrossings(wires.values()), length };
}

/**
 * Lay the document out with ELK: the canvas position of every component and the orthogonal
 * route of every wire between boxes. Along the power flow in one row; a row too long for the
 * screen is cut into rows that read like lines of text (left to right, then the next row from
 * the left). Leaves a performance measure "gearspace:layout" (detail: the number of ELK runs),
 * which benchmarks/editor_open.py reads.
 */
export async function layoutDrawing(doc: DraftDocument): Promise<DrawingLayout> {
  const start = performance.now();
  let runs = 0;
  const engine = await elk();
  const first = buildLayoutGraph(doc);
  // each run its own graph (ELK may write into it); the first is built once, a large one takes long
  const run = async (extra: Record<string, string> = {}, layout = buildLayoutGraph(doc)) => {
    layout.graph.layoutOptions = { ...layout.graph.layoutOptions, ...extra };
    runs += 1;
    return { layout, result: await engine.layout(layout.graph) };
  };
  const drawn = (layout: LayoutGraph, result: ElkNode, moved?: Map<string, Point>): DrawingLayout => {
    const positions = positionsFromLayout(layout, result);
    return { positions, routes: routesFromLayout(layout, result, positions, moved) };
  };
  const done = (out: DrawingLayout) => {
    performance.measure('gearspace:layout', { start, end: performance.now(), detail: { runs } });
    return out;
  };
  if ((first.graph.children?.length ?? 0) <= SMALL_LAYOUT) {
    let best: { out: DrawingLayout; cost: { crossings: number; length: number } } | undefined;
    for (const options of SMALL_CANDIDATES) {
      const tried = await run(options);
      if (shouldWrap(tried.result.width ?? 0, tried.result.height ?? 0)) continue;
      const out = drawn(tried.layout, tried.result);
      const cost = wireCost(doc, out);
      const better = !best || cost.crossings < best.cost.crossings;
      if (better || (cost.crossings === best?.cost.crossings && cost.length < best.cost.length)) best = { out, cost };
      if (best?.cost.crossings === 0) break; // (none better)
    }
    if (best) return done(best.out);
  }
  const { layout, result } = await run({}, first);
  if (!shouldWrap(result.width ?? 0, result.height ?? 0)) return done(drawn(layout, result));
  if (layout.large) {
    const cut = cutIntoRows(result);
    return done(drawn(layout, cut, shifts(result, cut)));
  }
  const wrapped = await run(WRAP_OPTIONS);
  return done(drawn(wrapped.layout, wrapped.result));
}

/** The canvas positions of layoutDrawing alone. */
export async function layoutPositions(doc: DraftDocument): Promise<Positions> {
  return (await layoutDrawing(doc)).positions;
}
