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
//    it joins, and the wires (straight lines from the handle to the shaft) do not cross it;
//  - the nodes are given in power-flow order (breadth first from the shaft of the first torque
//    input) and ELK keeps that order where it can, which makes the result deterministic.
//
// The result maps back to the canvas positions of every component (node centres, as the canvas
// uses nodeOrigin [0.5, 0.5]). A drawing too long for one row is cut into rows: by ELK's graph
// wrapping (a second run), or for a large graph (a chain of hundreds of shafts) by cutIntoRows
// here, from the first run: ELK takes seconds for each run of a graph that large (issue 17).
import type { ELK, ElkExtendedEdge, ElkNode, ElkPort } from 'elkjs/lib/elk-api';
import { portSlots, type Side } from './components';
import { NODE_SIZE, type Rect } from './geometry';
import type { ComponentType, DraftComponent, DraftDocument, LayoutEntry } from './types';

export type Positions = Record<string, { x: number; y: number }>;

/** Gaps of the layout, in canvas pixels. */
const GAP_SATELLITE = 26; // between a shaft and the inputs above / sensors below it
const GAP_ROW = 18; // between satellites side by side
const PORT_LABEL_CHAR = 5.5; // width of a character of a port's short label ("prim", "a", "C")
const CAPTION_GAP = 5; // the caption starts 5 px below the symbol (styles/canvas.css .gs-node__caption)
const CAPTION_LOW = 11; // ... 16 px when the node has ports at the bottom
const ID_LINE = 16;
const LABEL_LINES = 26; // two lines of 10 px text
const LABEL_WIDTH = 124;
const BADGE = 14; // the clutch's "slipping" badge above the symbol

export const ELK_OPTIONS: Record<string, string> = {
  'elk.algorithm': 'layered',
  'elk.direction': 'RIGHT',
  'elk.edgeRouting': 'POLYLINE',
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
  const idWidth = Math.min(LABEL_WIDTH, 7.5 * c.id.length + 8);
  const captionWidth = label ? LABEL_WIDTH : idWidth;
  const bottomPorts = portSlots(c).some((s) => s.side === 'bottom');
  const left = sideLabels(c, 'left');
  const right = sideLabels(c, 'right');
  const top = c.type === 'clutch' ? BADGE : 0;
  const body = left + size.width + right;
  // the caption is centred on the symbol, which sits off centre when its port labels differ
  const width = Math.max(body, captionWidth + Math.abs(left - right));
  const captionHeight = CAPTION_GAP + (bottomPorts ? CAPTION_LOW : 0) + ID_LINE + (label ? LABEL_LINES : 0);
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

/** The ELK ports of a connector whose symbol's top left corner is at (sx, sy) in its box, and its edges. */
function connectorPorts(
  c: DraftComponent,
  sx: number,
  sy: number,
  byId: ReadonlyMap<string, DraftComponent>,
  trailing: boolean,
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
    edges.push(
      s.side === 'left'
        ? { id: `${c.id}:${s.key}`, sources: [`${target.id}.out`], targets: [`${c.id}.${s.key}`] }
        : { id: `${c.id}:${s.key}`, sources: [`${c.id}.${s.key}`], targets: [`${target.id}.in`] },
    );
  }
  return { ports, edges };
}

function targetOf(c: DraftComponent): string | undefined {
  const slot = portSlots(c)[0];
  return typeof slot?.value === 'string' ? slot.value : undefined;
}

/** Rigid shafts in power-flow order: breadth first from the shaft of the first torque input. */
function flowOrder(doc: DraftDocument): string[] {
  const byId = new Map(doc.components.map((c) => [c.id, c]));
  const isShaft = (id: string) => byId.get(id)?.type === 'rigid_shaft';
  const neighbours = new Map<string, string[]>();
  for (const c of doc.components) {
    if (c.type === 'rigid_shaft') continue;
    const shafts = portSlots(c)
      .map((s) => s.value)
      .filter((v): v is string => typeof v === 'string' && isShaft(v));
    for (const a of shafts) {
      for (const b of shafts) if (a !== b) neighbours.set(a, [...(neighbours.get(a) ?? []), b]);
    }
  }
  const starts: string[] = [];
  for (const c of doc.components) {
    const t = c.type === 'torque_input' ? targetOf(c) : undefined;
    if (t !== undefined && isShaft(t)) starts.push(t);
  }
  for (const c of doc.components) if (c.type === 'rigid_shaft') starts.push(c.id);
  const seen = new Set<string>();
  const order: string[] = [];
  for (const start of starts) {
    if (seen.has(start)) continue;
    seen.add(start);
    const queue = [start];
    for (let id = queue.shift(); id !== undefined; id = queue.shift()) {
      order.push(id);
      for (const n of neighbours.get(id) ?? []) {
        if (!seen.has(n)) {
          seen.add(n);
          queue.push(n);
        }
      }
    }
  }
  return order;
}

const ELK_SIDE: Record<Side, string> = { left: 'WEST', right: 'EAST', top: 'NORTH', bottom: 'SOUTH' };

export interface LayoutGraph {
  graph: ElkNode;
  boxes: Map<string, Box>;
  /** Of LARGE_LAYOUT components or more (not counting satellites): laid out the cheaper way. */
  large: boolean;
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
      const own = connectorPorts(c, sx, sy, byId, false);
      ports.push(...own.ports);
      edges.push(...own.edges);
    }
    if (box.trailing) {
      const at = symbolAt(box.trailing);
      const rides = connectorPorts(box.trailing, at.sx, at.sy, byId, true);
      ports.push(...rides.ports);
      edges.push(...rides.edges);
    }
    children.push({
      id,
      width: box.width,
      height: box.height,
      ports,
      layoutOptions: { 'elk.portConstraints': 'FIXED_POS' },
    });
  }
  return { graph: { id: 'root', layoutOptions: { ...ELK_OPTIONS }, children, edges }, boxes, large };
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

/**
 * A drawing this much wider than high (and wider than a large screen) is cut into rows: a chain
 * of 100 shafts in one row cannot be read at any zoom.
 */
export const WRAP_WIDTH = 2600;
export const WRAP_ASPECT = 4;
/** Wrapped drawings aim at the shape of a wide screen (ELK's graph wrapping, width/height). */
export const WRAP_OPTIONS: Record<string, string> = {
  'elk.layered.wrapping.strategy': 'MULTI_EDGE',
  'elk.aspectRatio': '1.6',
};

/** Does a laid-out drawing of this size read better cut into rows? */
export function shouldWrap(width: number, height: number): boolean {
  return width > WRAP_WIDTH && width > WRAP_ASPECT * Math.max(height, 1);
}

/**
 * Drawings of this many components or more, not counting the satellites (a chain of 150 shafts;
 * no preset comes near), are laid out the cheaper way: each ELK run of a graph that large takes
 * seconds. Their simple connectors ride in their shafts' boxes (trailingConnectors), and a row
 * too long is cut into rows here (cutIntoRows) rather than laid out a second time by ELK.
 */
export const LARGE_LAYOUT = 300;
/** The vertical gap between the rows that cutIntoRows makes. */
export const ROW_GAP = 60;

/** The bounds of nodes laid out by ELK. */
function boundsOf(nodes: readonly ElkNode[]): { left: number; right: number; top: number; bottom: number } {
  const out = { left: Infinity, right: -Infinity, top: Infinity, bottom: -Infinity };
  for (const c of nodes) {
    out.left = Math.min(out.left, c.x ?? 0);
    out.right = Math.max(out.right, (c.x ?? 0) + (c.width ?? 0));
    out.top = Math.min(out.top, c.y ?? 0);
    out.bottom = Math.max(out.bottom, (c.y ?? 0) + (c.height ?? 0));
  }
  return out;
}

/** The nodes of a one-row layout cut into `count` rows of equal length (see cutIntoRows). */
function cutInto(nodes: readonly ElkNode[], count: number): ElkNode[] {
  const all = boundsOf(nodes);
  const length = (all.right - all.left) / count;
  const rowOf = (c: ElkNode) =>
    Math.max(0, Math.min(count - 1, Math.floor(((c.x ?? 0) + (c.width ?? 0) / 2 - all.left) / length)));
  const rows: ElkNode[][] = Array.from({ length: count }, () => []);
  for (const c of nodes) rows[rowOf(c)]?.push(c);
  const out: ElkNode[] = [];
  let y = all.top;
  for (const row of rows) {
    if (row.length === 0) continue; // (an empty row takes no room)
    const b = boundsOf(row);
    for (const c of row) out.push({ ...c, x: (c.x ?? 0) - b.left + all.left, y: (c.y ?? 0) - b.top + y });
    y += b.bottom - b.top + ROW_GAP;
  }
  return out;
}

/**
 * A one-row layout cut into rows that read like lines of text: the nodes keep their places
 * within their row, every row starts at the left, each below the one before, and the number of
 * rows gives the drawing the shape closest to WRAP_OPTIONS' (width / height: elk.aspectRatio).
 * A node goes to the row of its centre, so the nodes of a layer (ELK centres them on one line)
 * stay together.
 */
export function cutIntoRows(result: ElkNode): ElkNode {
  const children = result.children ?? [];
  if (children.length === 0) return result;
  const aspect = Number(WRAP_OPTIONS['elk.aspectRatio']);
  let best: { nodes: ElkNode[]; miss: number } | undefined;
  for (let count = 1; count <= Math.ceil(Math.sqrt(children.length)) + 1; count += 1) {
    const nodes = cutInto(children, count);
    const b = boundsOf(nodes);
    const miss = Math.abs(Math.log((b.right - b.left) / Math.max(1, b.bottom - b.top) / aspect));
    if (!best || miss < best.miss) best = { nodes, miss };
  }
  const nodes = best?.nodes ?? children;
  // the padding ELK left around the drawing stays
  const before = boundsOf(children);
  const after = boundsOf(nodes);
  return {
    ...result,
    children: nodes,
    width: after.right + (result.width ?? before.right) - before.right,
    height: after.bottom + (result.height ?? before.bottom) - before.bottom,
  };
}

/**
 * Lay the document out with ELK: the canvas position of every component. Along the power flow
 * in one row; a row too long for the screen is cut into rows that read like lines of text
 * (left to right, then the next row from the left). Leaves a performance measure
 * "gearspace:layout" (detail: the number of ELK runs), which benchmarks/editor_open.py reads.
 */
export async function layoutPositions(doc: DraftDocument): Promise<Positions> {
  const start = performance.now();
  const done = (positions: Positions, runs: number) => {
    performance.measure('gearspace:layout', { start, end: performance.now(), detail: { runs } });
    return positions;
  };
  const layout = buildLayoutGraph(doc);
  const engine = await elk();
  const result = await engine.layout(layout.graph);
  if (!shouldWrap(result.width ?? 0, result.height ?? 0)) return done(positionsFromLayout(layout, result), 1);
  if (layout.large) return done(positionsFromLayout(layout, cutIntoRows(result)), 1);
  const wrapped = buildLayoutGraph(doc);
  wrapped.graph.layoutOptions = { ...wrapped.graph.layoutOptions, ...WRAP_OPTIONS };
  return done(positionsFromLayout(wrapped, await engine.layout(wrapped.graph)), 2);
}
