// The power flow of a drawing (layout.ts lays it out left to right): where the power enters and
// leaves it, and the order of its shafts along the flow.
import { portSlots } from './components';
import type { DraftComponent, DraftDocument } from './types';

/** The component a one-port component (torque input, sensor, ground) is wired to. */
export function targetOf(c: DraftComponent): string | undefined {
  const slot = portSlots(c)[0];
  return typeof slot?.value === 'string' ? slot.value : undefined;
}

/** The shaft the power comes in by and the shafts it leaves by (see flowEnds). */
export interface FlowEnds {
  input: string | undefined;
  outputs: ReadonlySet<string>;
}

/** The rigid shafts joined to each rigid shaft by a connector. */
function shaftNeighbours(doc: DraftDocument, isShaft: (id: string) => boolean): Map<string, string[]> {
  const neighbours = new Map<string, string[]>();
  for (const c of doc.components) {
    if (c.type === 'rigid_shaft') continue;
    const shafts = portSlots(c)
      .map((s) => s.value)
      .filter((v): v is string => typeof v === 'string' && isShaft(v));
    if (shafts.length < 2) continue;
    for (const a of shafts) {
      const list = neighbours.get(a) ?? [];
      for (const b of shafts) if (a !== b) list.push(b);
      neighbours.set(a, list);
    }
  }
  return neighbours;
}

/** The distance (connectors between them) of every shaft reached from `start`. */
function distancesFrom(start: string, neighbours: ReadonlyMap<string, string[]>): Map<string, number> {
  const distance = new Map([[start, 0]]);
  const queue = [start];
  for (let id = queue.shift(); id !== undefined; id = queue.shift()) {
    for (const n of neighbours.get(id) ?? []) {
      if (distance.has(n)) continue;
      distance.set(n, (distance.get(id) ?? 0) + 1);
      queue.push(n);
    }
  }
  return distance;
}

/**
 * Where the power enters and leaves the drawing: the shift table's input and output shafts;
 * without a shift table, the shaft of the first torque input and the shafts carrying a torque
 * input or a speed sensor that are farthest from it (fewest connectors between them: the paper
 * example's two wheels). No outputs when nothing but the input carries one. A gearbox inside a
 * drivetrain (the *_drivetrain presets: engine, damper, gearbox, final drive, wheels): when the
 * first torque input is on a shaft farther from the table's output than the table's input (the
 * engine, upstream of the gearbox), the power enters there, and leaves by the shafts farthest from
 * it, as without a shift table (the vehicle).
 */
export function flowEnds(doc: DraftDocument): FlowEnds {
  const byId = new Map(doc.components.map((c) => [c.id, c]));
  const isShaft = (id: string | undefined): id is string => id !== undefined && byId.get(id)?.type === 'rigid_shaft';
  const table = doc.shift_table;
  const tableInput = typeof table?.input === 'string' ? table.input : undefined;
  const tableOutput = typeof table?.output === 'string' ? table.output : undefined;
  const first = doc.components.find((c) => c.type === 'torque_input' && isShaft(targetOf(c)));
  const firstShaft = first ? targetOf(first) : undefined;
  const neighbours = shaftNeighbours(doc, isShaft);
  let input = isShaft(tableInput) ? tableInput : firstShaft;
  let upstream = false;
  if (isShaft(tableInput) && isShaft(tableOutput) && isShaft(firstShaft) && firstShaft !== tableInput) {
    const toOutput = distancesFrom(tableOutput, neighbours);
    upstream = (toOutput.get(firstShaft) ?? -1) > (toOutput.get(tableInput) ?? Infinity);
    if (upstream) input = firstShaft;
  }
  if (input === undefined) return { input, outputs: new Set() };
  if (isShaft(tableOutput) && !upstream) return { input, outputs: new Set(tableOutput === input ? [] : [tableOutput]) };
  const marked = new Set<string>();
  for (const c of doc.components) {
    const t = c.type === 'torque_input' || c.type === 'speed_sensor' ? targetOf(c) : undefined;
    if (isShaft(t) && t !== input) marked.add(t);
  }
  if (isShaft(tableOutput) && tableOutput !== input) marked.add(tableOutput);
  const distance = distancesFrom(input, neighbours);
  const reached = [...marked].filter((id) => distance.has(id));
  const farthest = Math.max(0, ...reached.map((id) => distance.get(id) ?? 0));
  return { input, outputs: new Set(reached.filter((id) => distance.get(id) === farthest)) };
}

/** Rigid shafts in power-flow order: breadth first from the shaft of the first torque input. */
export function flowOrder(doc: DraftDocument): string[] {
  const byId = new Map(doc.components.map((c) => [c.id, c]));
  const isShaft = (id: string) => byId.get(id)?.type === 'rigid_shaft';
  const neighbours = shaftNeighbours(doc, isShaft);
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
