// Wires on the canvas, pure: where each wire starts (its port's handle on the symbol), the
// orthogonal routes of a tidy layout (ELK's, kept in the editor's state with the node positions
// they were computed for) and when one still fits, the SVG path of a route with rounded corners,
// and the number of crossings of a drawing's wires (issue 18: counted for every preset before
// and after the orthogonal routes, layout.test.ts).
import { portSlots, type Side } from './components';
import { boundaryPoint, NODE_SIZE, sideToward, type Point, type Rect } from './geometry';
import type { DraftComponent, DraftDocument } from './types';

/** The orthogonal route of one wire, from its port (on the connector's outline) to its shaft's outline. */
export interface WireRoute {
  points: Point[];
  /** The centres of the wire's two nodes when it was routed: the route fits while they stay there. */
  source: Point;
  target: Point;
}

/** Routes by wire id (`<connector>:<port>`, the canvas edge's id). */
export type WireRoutes = ReadonlyMap<string, WireRoute>;

export const NO_ROUTES: WireRoutes = new Map();

/** The rectangle of a component's symbol (its canvas node) centred at `centre`. */
export function symbolRect(c: DraftComponent, centre: Point): Rect {
  const size = NODE_SIZE[c.type];
  return { x: centre.x - size.width / 2, y: centre.y - size.height / 2, width: size.width, height: size.height };
}

/**
 * Where each connected port of a component at `centre` is drawn: on its symbol's outline, the
 * ports of a side spread evenly along it (as ComponentNode draws them); a one-port component
 * turns its port toward its shaft (at `centreOf` its id).
 */
export function portPoints(
  c: DraftComponent,
  centre: Point,
  centreOf: (id: string) => Point | undefined,
): Map<string, { point: Point; side: Side; shaft: string }> {
  const slots = portSlots(c);
  const single = slots.length === 1 ? slots[0] : undefined;
  const r = symbolRect(c, centre);
  const sideOf = (s: (typeof slots)[number]): Side => {
    if (s !== single || typeof s.value !== 'string') return s.side;
    const other = centreOf(s.value);
    return other ? sideToward(centre, other) : s.side;
  };
  const sides = slots.map(sideOf);
  const count = new Map<Side, number>();
  for (const side of sides) count.set(side, (count.get(side) ?? 0) + 1);
  const seen = new Map<Side, number>();
  const out = new Map<string, { point: Point; side: Side; shaft: string }>();
  slots.forEach((s, i) => {
    const side = sides[i] ?? s.side;
    const index = seen.get(side) ?? 0;
    seen.set(side, index + 1);
    if (typeof s.value !== 'string') return;
    const f = (index + 1) / ((count.get(side) ?? 1) + 1);
    const point =
      side === 'left'
        ? { x: r.x, y: r.y + r.height * f }
        : side === 'right'
          ? { x: r.x + r.width, y: r.y + r.height * f }
          : side === 'top'
            ? { x: r.x + r.width * f, y: r.y }
            : { x: r.x + r.width * f, y: r.y + r.height };
    out.set(s.key, { point, side, shaft: s.value });
  });
  return out;
}

/**
 * Every wire of a drawing at `positions` (node centres) as a polyline: its route where `routes`
 * has one that fits, else the straight line from the port to the shaft's outline (how the canvas
 * drew every wire before issue 18). Wires to a missing shaft or node are left out.
 */
export function drawnWires(
  doc: DraftDocument,
  positions: Readonly<Record<string, Point>>,
  routes: WireRoutes = NO_ROUTES,
): Map<string, Point[]> {
  const byId = new Map(doc.components.map((c) => [c.id, c]));
  const centreOf = (id: string) => positions[id];
  const out = new Map<string, Point[]>();
  for (const c of doc.components) {
    const centre = positions[c.id];
    if (!centre) continue;
    for (const [port, { point, shaft }] of portPoints(c, centre, centreOf)) {
      const target = byId.get(shaft);
      const at = positions[shaft];
      if (!target || !at || (target.type !== 'rigid_shaft' && target.type !== 'flexible_shaft')) continue;
      const id = `${c.id}:${port}`;
      const route = routes.get(id);
      out.set(id, route && routeFits(route, centre, at) ? route.points : [point, boundaryPoint(symbolRect(target, at), point)]);
    }
  }
  return out;
}

/**
 * A route from a box's border to another's, carried on to `start` (a port on a symbol inside the
 * first box) and to the outline of `shaft` (a symbol inside the second), where ELK's port is: on
 * its centre line. The positions were rounded to whole pixels and ELK's were not: the first and
 * the last segment move onto the port and the centre line (with the bend next to them, so the
 * route stays orthogonal), or, off by a pixel or more, take a jog. Every wire into one side of a
 * shaft ends at the same point, as ELK routed them (merging, never crossing by a fraction).
 */
export function reachEnds(points: readonly Point[], start: Point, shaft: Rect): Point[] {
  const route = points.map((p) => ({ ...p }));
  const first = route[0];
  const last = route.at(-1);
  const prior = route.at(-2);
  if (!first || !last || !prior) return route;
  const horizontal = (a: Point, b: Point) => Math.abs(a.y - b.y) <= Math.abs(a.x - b.x);
  const centre = { x: shaft.x + shaft.width / 2, y: shaft.y + shaft.height / 2 };
  const end = horizontal(prior, last)
    ? { x: last.x <= centre.x ? shaft.x : shaft.x + shaft.width, y: centre.y }
    : { x: Math.min(Math.max(last.x, shaft.x), shaft.x + shaft.width), y: last.y <= centre.y ? shaft.y : shaft.y + shaft.height };
  const out: Point[] = [start];
  if (route.length === 2) {
    // a straight route: any step right at the port, so it meets the shaft on its centre line
    if (horizontal(first, last) && Math.abs(start.y - end.y) > 0.01) {
      const x = start.x + Math.sign(end.x - start.x) * 2;
      out.push({ x, y: start.y }, { x, y: end.y });
    } else if (!horizontal(first, last) && Math.abs(start.x - end.x) > 0.01) {
      const y = start.y + Math.sign(end.y - start.y) * 2;
      out.push({ x: start.x, y }, { x: end.x, y });
    }
    out.push(end);
    return simplify(out);
  }
  // onto the port (first segment) and onto the shaft's entry (last segment)
  const snap = (a: Point, b: Point, to: Point): boolean => {
    const h = horizontal(a, b);
    const off = h ? to.y - a.y : to.x - a.x;
    if (Math.abs(off) >= 1) return false;
    if (h) [a.y, b.y] = [to.y, to.y];
    else [a.x, b.x] = [to.x, to.x];
    return true;
  };
  const second = route[1] ?? last;
  if (!snap(first, second, start)) out.push(horizontal(first, second) ? { x: start.x, y: first.y } : { x: first.x, y: start.y });
  const jogEnd = !snap(last, prior, end);
  out.push(...route);
  if (jogEnd) out.push(horizontal(prior, last) ? { x: end.x, y: last.y } : { x: last.x, y: end.y });
  out.push(end);
  return simplify(out);
}
/** A route fits while both of its nodes are where they were when it was computed. */
export function routeFits(route: WireRoute, source: Point, target: Point): boolean {
  const same = (a: Point, b: Point) => Math.abs(a.x - b.x) < 0.5 && Math.abs(a.y - b.y) < 0.5;
  return same(route.source, source) && same(route.target, target);
}

function orientation(a: Point, b: Point, c: Point): number {
  const v = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return Math.abs(v) < 1e-9 ? 0 : Math.sign(v);
}

/** Wires are drawn 2 px wide: an end within a pixel of another wire touches it. */
export const TOUCH = 1;

/** The side of the line a-b that c lies on: -1, 1, or 0 within TOUCH of it. */
function side(a: Point, b: Point, c: Point): number {
  const length = Math.hypot(b.x - a.x, b.y - a.y);
  if (length === 0) return 0;
  const distance = ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / length;
  return Math.abs(distance) < TOUCH ? 0 : Math.sign(distance);
}

/**
 * Do two segments cross: meet at one point inside both, each passing the other by more than TOUCH?
 * Touching (an end on the other segment, as wires merging into a shaft do), running along each
 * other and shared ends are no crossing.
 */
export function segmentsCross(a: Point, b: Point, c: Point, d: Point): boolean {
  return side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0;
}

/** The number of points where two different wires (polylines) cross (segmentsCross). */
export function countCrossings(wires: Iterable<readonly Point[]>): number {
  const segments: { wire: number; a: Point; b: Point; box: Rect }[] = [];
  let wire = 0;
  for (const points of wires) {
    for (let i = 1; i < points.length; i += 1) {
      const a = points[i - 1];
      const b = points[i];
      if (!a || !b) continue;
      const x = Math.min(a.x, b.x);
      const y = Math.min(a.y, b.y);
      segments.push({ wire, a, b, box: { x, y, width: Math.max(a.x, b.x) - x, height: Math.max(a.y, b.y) - y } });
    }
    wire += 1;
  }
  segments.sort((p, q) => p.box.x - q.box.x);
  let crossings = 0;
  for (let i = 0; i < segments.length; i += 1) {
    const s = segments[i];
    if (!s) continue;
    for (let j = i + 1; j < segments.length; j += 1) {
      const t = segments[j];
      if (!t) continue;
      if (t.box.x > s.box.x + s.box.width) break; // sorted by left edge: none further can meet s
      if (t.wire === s.wire || t.box.y > s.box.y + s.box.height || s.box.y > t.box.y + t.box.height) continue;
      if (segmentsCross(s.a, s.b, t.a, t.b)) crossings += 1;
    }
  }
  return crossings;
}

/** The points without repeats and without the middle points of straight runs. */
export function simplify(points: readonly Point[]): Point[] {
  const out: Point[] = [];
  for (const p of points) {
    const last = out.at(-1);
    if (last && Math.abs(last.x - p.x) < 0.01 && Math.abs(last.y - p.y) < 0.01) continue;
    const before = out.at(-2);
    if (before && last && orientation(before, last, p) === 0 && (p.x - last.x) * (last.x - before.x) + (p.y - last.y) * (last.y - before.y) >= 0) {
      out[out.length - 1] = p;
      continue;
    }
    out.push(p);
  }
  return out;
}

const round = (v: number) => Math.round(v * 10) / 10;

/**
 * The SVG path of a polyline with its corners rounded (radius at most `radius`, and at most
 * half of each segment at the corner, so short jogs stay orthogonal).
 */
export function roundedPath(points: readonly Point[], radius = 6): string {
  const p = simplify(points);
  const first = p[0];
  if (!first) return '';
  const xy = (q: Point) => `${String(round(q.x))},${String(round(q.y))}`;
  const parts = [`M ${xy(first)}`];
  let at = xy(first); // where the path is
  const lineTo = (q: Point) => {
    if (xy(q) !== at) parts.push(`L ${xy(q)}`);
    at = xy(q);
  };
  for (let i = 1; i < p.length; i += 1) {
    const corner = p[i];
    const before = p[i - 1];
    const after = p[i + 1];
    if (!corner || !before) continue;
    if (!after) {
      lineTo(corner);
      continue;
    }
    const lenIn = Math.hypot(corner.x - before.x, corner.y - before.y);
    const lenOut = Math.hypot(after.x - corner.x, after.y - corner.y);
    const r = Math.min(radius, lenIn / 2, lenOut / 2);
    lineTo({ x: corner.x - ((corner.x - before.x) / lenIn) * r, y: corner.y - ((corner.y - before.y) / lenIn) * r });
    const b = { x: corner.x + ((after.x - corner.x) / lenOut) * r, y: corner.y + ((after.y - corner.y) / lenOut) * r };
    parts.push(`Q ${xy(corner)} ${xy(b)}`);
    at = xy(b);
  }
  return parts.join(' ');
}

/**
 * A stored route drawn from the handle xyflow reports (`start`, a few pixels off the outline):
 * the first point moved there, the next one with it so that the first segment stays straight.
 */
export function fromHandle(points: readonly Point[], start: Point): Point[] {
  const [p0, p1, ...rest] = points;
  if (!p0 || !p1) return [start];
  const horizontal = Math.abs(p0.y - p1.y) <= Math.abs(p0.x - p1.x);
  return [start, horizontal ? { x: p1.x, y: start.y } : { x: start.x, y: p1.y }, ...rest];
}

/**
 * Where a wire without a route (a step path) enters its shaft: the middle of the side of the
 * shaft's outline that faces the port (left or right unless the port is above or below it).
 */
export function shaftEntry(shaft: Rect, from: Point): { point: Point; side: Side } {
  const c = { x: shaft.x + shaft.width / 2, y: shaft.y + shaft.height / 2 };
  const side = from.x < shaft.x ? 'left' : from.x > shaft.x + shaft.width ? 'right' : sideToward(c, from);
  const point =
    side === 'left'
      ? { x: shaft.x, y: c.y }
      : side === 'right'
        ? { x: shaft.x + shaft.width, y: c.y }
        : side === 'top'
          ? { x: c.x, y: shaft.y }
          : { x: c.x, y: shaft.y + shaft.height };
  return { point, side };
}

function isPoint(v: unknown): v is Point {
  if (typeof v !== 'object' || v === null) return false;
  const { x, y } = v as Record<string, unknown>;
  return typeof x === 'number' && Number.isFinite(x) && typeof y === 'number' && Number.isFinite(y);
}

/** Routes as JSON text (kept beside the autosave, so a reload draws the wires as before). */
export function routesText(routes: WireRoutes): string {
  return JSON.stringify(Object.fromEntries(routes));
}

/** Routes read back from routesText; anything not a route is left out (an old or damaged text). */
export function parseRoutes(text: string | null): WireRoutes {
  if (!text) return NO_ROUTES;
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    return NO_ROUTES;
  }
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return NO_ROUTES;
  const out = new Map<string, WireRoute>();
  for (const [id, r] of Object.entries(value as Record<string, unknown>)) {
    if (typeof r !== 'object' || r === null) continue;
    const { points, source, target } = r as Record<string, unknown>;
    if (!Array.isArray(points) || points.length < 2 || !points.every(isPoint) || !isPoint(source) || !isPoint(target)) continue;
    out.set(id, { points, source, target });
  }
  return out;
}
