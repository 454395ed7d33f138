// A palette item dropped onto the canvas: where it goes and what it is wired to. A component
// with a single port (ground, torque input, speed or torsion sensor) dropped onto a node is
// placed next to it, and wired to it when that node can take the port (a rigid shaft, or a
// flexible shaft for the torsion sensor); otherwise it stays unwired, with the reason. Pure:
// positions are flow coordinates of node centres (the canvas' nodeOrigin is [0.5, 0.5]).
import { COMPONENT_DEFS, type XY } from './components';
import { NODE_SIZE } from './geometry';
import type { ComponentType, DraftComponent } from './types';

export interface DropNode {
  id: string;
  component: DraftComponent;
  /** the centre of the node */
  position: XY;
  /** the measured size, if known (NODE_SIZE otherwise) */
  width?: number | undefined;
  height?: number | undefined;
}

export interface DropPlan {
  /** where the new component goes (its centre, on the 10 grid) */
  at: XY;
  /** the node it was dropped onto, if it has a single port and landed on one */
  onto?: string;
  /** wire the new component's port to this shaft */
  connectTo?: { port: string; shaft: string };
  /** why it was not wired to `onto` */
  reason?: string;
}

/** How far around a node's box a drop still counts as onto it (flow units). */
const HIT_MARGIN = 4;
/** Room between the shaft and the component placed next to it. */
const GAP_Y = 56; // below a shaft: past its caption
const GAP_X = 48;
/** Room kept free around the placed component. */
const CLEARANCE = 12;

const snap = (v: number) => Math.round(v / 10) * 10;

function sizeOf(n: DropNode): { width: number; height: number } {
  const fallback = NODE_SIZE[n.component.type];
  return { width: n.width ?? fallback.width, height: n.height ?? fallback.height };
}

/** The topmost node whose box (grown by a few units) holds the point: the last drawn wins. */
export function nodeAt(point: XY, nodes: readonly DropNode[]): DropNode | undefined {
  for (let i = nodes.length - 1; i >= 0; i -= 1) {
    const n = nodes[i];
    if (!n) continue;
    const { width, height } = sizeOf(n);
    if (
      Math.abs(point.x - n.position.x) <= width / 2 + HIT_MARGIN &&
      Math.abs(point.y - n.position.y) <= height / 2 + HIT_MARGIN
    ) {
      return n;
    }
  }
  return undefined;
}

/** What a component of this type does with the shaft its single port takes, in plain words. */
const VERB: Partial<Record<ComponentType, string>> = {
  ground: 'holds',
  torque_input: 'acts on',
  speed_sensor: 'measures',
  torsion_sensor: 'measures',
};

const article = (name: string) => (/^[aeiou]/i.test(name) ? `An ${name}` : `A ${name}`);

/** The single port of a component type, if it has exactly one. */
export function singlePort(type: ComponentType) {
  const ports = COMPONENT_DEFS[type].ports;
  return ports.length === 1 ? ports[0] : undefined;
}

/**
 * A free spot next to `target` for a new component of this type: below the shaft first (where a
 * sensor or ground is drawn), the torque input to its left; then the other sides, then farther
 * out. A spot is free when the new component's box, with some clearance, meets no other node.
 */
export function spotNextTo(type: ComponentType, target: DropNode, nodes: readonly DropNode[]): XY {
  const me = NODE_SIZE[type];
  const t = sizeOf(target);
  const dy = t.height / 2 + GAP_Y + me.height / 2;
  const dx = t.width / 2 + GAP_X + me.width / 2;
  const below = { x: 0, y: dy };
  const above = { x: 0, y: -dy };
  const left = { x: -dx, y: 0 };
  const right = { x: dx, y: 0 };
  const order: [XY, ...XY[]] = type === 'torque_input' ? [left, below, above, right] : [below, above, left, right];
  const others = nodes.filter((n) => n.id !== target.id);
  const free = (p: XY) =>
    others.every((n) => {
      const s = sizeOf(n);
      return (
        Math.abs(n.position.x - p.x) >= (s.width + me.width) / 2 + CLEARANCE ||
        Math.abs(n.position.y - p.y) >= (s.height + me.height) / 2 + CLEARANCE
      );
    });
  for (let ring = 1; ring <= 6; ring += 1) {
    for (const d of order) {
      const p = { x: snap(target.position.x + d.x * ring), y: snap(target.position.y + d.y * ring) };
      if (free(p)) return p;
    }
    // beside the first choice, shifted sideways
    for (const d of order) {
      for (const shift of [1, -1]) {
        const p = {
          x: snap(target.position.x + d.x * ring + (d.x === 0 ? shift * dx * 0.75 : 0)),
          y: snap(target.position.y + d.y * ring + (d.y === 0 ? shift * dy : 0)),
        };
        if (free(p)) return p;
      }
    }
  }
  const first = order[0];
  return { x: snap(target.position.x + first.x), y: snap(target.position.y + first.y) };
}

/**
 * Where a palette item of `type` dropped at `point` goes. Only a single-port component dropped
 * onto a node is placed next to it (and wired, when the node can take its port); anything else
 * lands at the drop point, as before.
 */
export function planDrop(type: ComponentType, point: XY, nodes: readonly DropNode[]): DropPlan {
  const at = { x: snap(point.x), y: snap(point.y) };
  const port = singlePort(type);
  if (!port) return { at };
  const target = nodeAt(point, nodes);
  if (!target) return { at };
  const spot = spotNextTo(type, target, nodes);
  if (target.component.type === port.accepts) {
    return { at: spot, onto: target.id, connectTo: { port: port.key, shaft: target.id } };
  }
  const name = COMPONENT_DEFS[type].name.toLowerCase();
  const wanted = port.accepts === 'rigid_shaft' ? 'a rigid shaft' : 'a flexible shaft';
  const verb = VERB[type] ?? 'connects to';
  const what = COMPONENT_DEFS[target.component.type].name.toLowerCase();
  return {
    at: spot,
    onto: target.id,
    reason: `${article(name)} ${verb} ${wanted}, and ${target.id} is ${article(what).toLowerCase()}`,
  };
}

/** The message the editor shows after the drop, with the new component's id; null for a plain drop. */
export function dropMessage(plan: DropPlan, id: string): string | null {
  if (plan.onto === undefined) return null;
  if (plan.connectTo) {
    return `${id} placed next to ${plan.onto} and connected to it (Undo takes both back).`;
  }
  return `${plan.reason ?? `${plan.onto} cannot take its port`}: dropped ${id} next to ${plan.onto}, not connected.`;
}
