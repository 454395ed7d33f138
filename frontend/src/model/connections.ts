// Which port may connect to what. Component ports connect only to rigid shafts; the torsion
// sensor's port only to a flexible shaft. Refused: port to port, shaft to shaft, a port that
// already has a wire, a component to itself, anything to a non-shaft.
import { COMPONENT_DEFS, findSlot, setPort, type PortSlot } from './components';
import { TARGET_HANDLE } from './document';
import type { DraftComponent } from './types';

export interface ConnectionRequest {
  source: string;
  sourceHandle?: string | null;
  target: string;
  targetHandle?: string | null;
}

export type ConnectionCheck =
  | { ok: true; port: { node: string; handle: string }; shaft: string }
  | { ok: false; reason: string };

type Lookup = (id: string) => DraftComponent | undefined;

function lookupOf(components: readonly DraftComponent[] | Lookup): Lookup {
  if (typeof components === 'function') return components;
  const map = new Map(components.map((c) => [c.id, c]));
  return (id) => map.get(id);
}

function isShaftEnd(c: DraftComponent, handle: string | null | undefined): boolean {
  return (c.type === 'rigid_shaft' || c.type === 'flexible_shaft') && (handle === TARGET_HANDLE || handle == null);
}

const article = (name: string) => (/^[aeiou]/i.test(name) ? `An ${name}` : `A ${name}`);

/**
 * Checks one connection, in either direction: one end must be a component's port (its
 * handle id is the port key), the other end a shaft's target handle.
 */
export function checkConnection(
  components: readonly DraftComponent[] | Lookup,
  request: ConnectionRequest,
): ConnectionCheck {
  const get = lookupOf(components);
  const a = get(request.source);
  const b = get(request.target);
  if (!a || !b) return { ok: false, reason: 'Both ends must be components on the canvas.' };
  const slotA = findSlot(a, request.sourceHandle);
  const slotB = findSlot(b, request.targetHandle);
  if (slotA && slotB) {
    return { ok: false, reason: 'Two ports cannot be wired to each other: connect each port to a rigid shaft.' };
  }
  let port: { component: DraftComponent; slot: PortSlot };
  let shaft: DraftComponent;
  if (slotA && isShaftEnd(b, request.targetHandle)) {
    port = { component: a, slot: slotA };
    shaft = b;
  } else if (slotB && isShaftEnd(a, request.sourceHandle)) {
    port = { component: b, slot: slotB };
    shaft = a;
  } else if (isShaftEnd(a, request.sourceHandle) && isShaftEnd(b, request.targetHandle)) {
    return {
      ok: false,
      reason: 'Shafts are not wired to each other directly: join them with a connector (gear, clutch, flexible shaft…).',
    };
  } else {
    return { ok: false, reason: 'Connect a port of a component to a shaft.' };
  }
  if (port.component.id === shaft.id) return { ok: false, reason: 'A component cannot be connected to itself.' };
  const name = COMPONENT_DEFS[port.component.type].name.toLowerCase();
  if (port.slot.accepts !== shaft.type) {
    const wanted = port.slot.accepts === 'rigid_shaft' ? 'a rigid shaft' : 'a flexible shaft';
    return {
      ok: false,
      reason: `${article(name)}'s port ${port.slot.label} connects only to ${wanted}.`,
    };
  }
  if (typeof port.slot.value === 'string' && get(port.slot.value)) {
    return {
      ok: false,
      reason: `The port ${port.slot.label} of ${port.component.id} is already connected to ${port.slot.value}; delete that wire first.`,
    };
  }
  return { ok: true, port: { node: port.component.id, handle: port.slot.key }, shaft: shaft.id };
}

/** Ids in natural order: w2 before w10. */
const byId = (a: string, b: string) => a.localeCompare(b, 'en', { numeric: true });

/**
 * The shafts one port may be wired to, by the rules of `checkConnection`, in id order. A port
 * that is wired already may move: its present shaft is listed too (it would be accepted once
 * the port is free). Empty for an unknown component or port.
 */
export function shaftsForPort(components: readonly DraftComponent[], nodeId: string, portKey: string): string[] {
  const owner = components.find((c) => c.id === nodeId);
  if (!owner || !findSlot(owner, portKey)) return [];
  const freed = setPort(owner, portKey, null);
  const map = new Map(components.map((c) => [c.id, c.id === nodeId ? freed : c]));
  const get: Lookup = (id) => map.get(id);
  return components
    .filter((c) => c.type === 'rigid_shaft' || c.type === 'flexible_shaft')
    .filter((c) => checkConnection(get, { source: nodeId, sourceHandle: portKey, target: c.id, targetHandle: TARGET_HANDLE }).ok)
    .map((c) => c.id)
    .sort(byId);
}
