// The state list (x) and state_priority. x = the shafts named in state_priority, then the other
// rigid shafts, then the other flexible shafts, each in document order (schema, eq. 1).
import type { DraftComponent } from './types';

export interface StateEntry {
  id: string;
  kind: 'speed' | 'torsion';
  label?: string;
  /** Named in state_priority. */
  prioritized: boolean;
}

function stateKind(c: DraftComponent): 'speed' | 'torsion' | undefined {
  if (c.type === 'rigid_shaft') return 'speed';
  if (c.type === 'flexible_shaft') return 'torsion';
  return undefined;
}

/** The states in the order of x. Priority ids that are not shafts are skipped. */
export function stateOrder(components: readonly DraftComponent[], statePriority: readonly string[] = []): StateEntry[] {
  const byId = new Map(components.map((c) => [c.id, c]));
  const out: StateEntry[] = [];
  const seen = new Set<string>();
  const push = (c: DraftComponent, prioritized: boolean) => {
    const kind = stateKind(c);
    if (!kind || seen.has(c.id)) return;
    seen.add(c.id);
    const entry: StateEntry = { id: c.id, kind, prioritized };
    if (c.label !== undefined) entry.label = c.label;
    out.push(entry);
  };
  for (const id of statePriority) {
    const c = byId.get(id);
    if (c) push(c, true);
  }
  for (const c of components) if (c.type === 'rigid_shaft') push(c, false);
  for (const c of components) if (c.type === 'flexible_shaft') push(c, false);
  return out;
}

/** The order with `id` moved by `delta` places (clamped); unchanged if `id` is not in it. */
export function moveInOrder(order: readonly string[], id: string, delta: number): string[] {
  const from = order.indexOf(id);
  if (from < 0) return [...order];
  const to = Math.min(order.length - 1, Math.max(0, from + delta));
  const out = [...order];
  out.splice(from, 1);
  out.splice(to, 0, id);
  return out;
}

/**
 * The shortest state_priority that gives this state order: the order minus the longest tail
 * that already is in default order (rigid shafts, then flexible shafts, document order).
 */
export function priorityFromOrder(order: readonly string[], components: readonly DraftComponent[]): string[] {
  for (let k = 0; k <= order.length; k += 1) {
    const prefix = order.slice(0, k);
    const implied = stateOrder(components, prefix).map((s) => s.id);
    if (implied.length === order.length && implied.every((id, i) => id === order[i])) return prefix;
  }
  return [...order];
}

/** state_priority after moving one state up (delta < 0) or down (delta > 0) in x. */
export function moveState(
  components: readonly DraftComponent[],
  statePriority: readonly string[] | undefined,
  id: string,
  delta: number,
): string[] {
  const order = stateOrder(components, statePriority).map((s) => s.id);
  return priorityFromOrder(moveInOrder(order, id, delta), components);
}

/** The order with `id` put at index `toIndex` (clamped); unchanged if `id` is not in it. */
export function placeInOrder(order: readonly string[], id: string, toIndex: number): string[] {
  const from = order.indexOf(id);
  if (from < 0 || !Number.isFinite(toIndex)) return [...order];
  return moveInOrder(order, id, Math.round(toIndex) - from);
}

/** state_priority after putting one state at index `toIndex` of x (a drag and drop in the list). */
export function placeState(
  components: readonly DraftComponent[],
  statePriority: readonly string[] | undefined,
  id: string,
  toIndex: number,
): string[] {
  const order = stateOrder(components, statePriority).map((s) => s.id);
  return priorityFromOrder(placeInOrder(order, id, toIndex), components);
}
