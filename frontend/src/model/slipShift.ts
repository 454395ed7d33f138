// A shift with its slip phase (docs/dynamics.md, "Slip-phase shifts"): the settings of the Analysis
// tab's shift form and the `shift` part of POST /api/v1/analysis built from them. Pure (no React);
// its plots are in slipPlots.ts.
import type { ShiftOptions } from './analysis';
import type { ClutchTorqueProfile, DraftComponent, DraftDocument, ShiftRequest, Signal } from './types';

export type ProfileKind = ClutchTorqueProfile['kind'];

export const PROFILE_KINDS: { kind: ProfileKind; label: string }[] = [
  { kind: 'ramp', label: 'ramp' },
  { kind: 'constant', label: 'constant' },
  { kind: 'table', label: 'table' },
  { kind: 'fill', label: 'fill (pressure-like)' },
];

/** The settings of a slip-phase shift (one set of fields per profile kind, so switching kinds keeps them). */
export interface SlipOptions {
  /** gears of the shift table */
  from: string;
  to: string;
  /** s, more than 0 */
  start: number;
  profile: ProfileKind;
  /** ramp: N·m at the start, N·m after `duration` s */
  initial: number;
  final: number;
  duration: number;
  /** constant: N·m */
  value: number;
  /** fill: max (1 - exp(-(t - delay)/timeConstant)) */
  max: number;
  delay: number;
  timeConstant: number;
  /** table: "t T" pairs (s since the start, N·m), one per line or separated by commas */
  table: string;
  /** the output torque's shaft (null: the service's default, the shift table's output) */
  output: string | null;
  /** the engine speed's shaft (null: the shaft of the engine torque, else the table's input) */
  engine: string | null;
  /** the torque input that is the engine (null: the first torque input) */
  engineInput: string | null;
  /** the engine torque as a table over absolute time ("t T" pairs); '' : the constant of the shift's inputs */
  engineTable: string;
}

function byId(doc: Pick<DraftDocument, 'components'>): Map<string, DraftComponent> {
  return new Map(doc.components.map((c) => [c.id, c]));
}

function port(c: DraftComponent | undefined, name: string): string | undefined {
  const ports = (c as { ports?: Record<string, string | undefined> } | undefined)?.ports;
  return ports?.[name];
}

/** The shift table's gears by name (their engaged clutches). */
function gears(doc: Pick<DraftDocument, 'shift_table'>): Map<string, string[]> {
  return new Map((doc.shift_table?.modes ?? []).map((g) => [g.name, [...g.engaged]]));
}

/** What a shift from `from` to `to` changes: the elements it engages (on-coming) and releases (off-going). */
export function shiftElements(
  doc: Pick<DraftDocument, 'shift_table'>,
  from: string,
  to: string,
): { oncoming: string[]; offgoing: string[] } {
  const table = gears(doc);
  const a = table.get(from) ?? [];
  const b = table.get(to) ?? [];
  return { oncoming: b.filter((c) => !a.includes(c)), offgoing: a.filter((c) => !b.includes(c)) };
}

/** The engine's torque input: the chosen one, else the first torque input of the drawing. */
export function engineInput(doc: Pick<DraftDocument, 'components'>, slip: Pick<SlipOptions, 'engineInput'>): string | null {
  const inputs = doc.components.filter((c) => c.type === 'torque_input');
  return inputs.find((c) => c.id === slip.engineInput)?.id ?? inputs[0]?.id ?? null;
}

/** The engine speed's shaft: the chosen one, else where the engine torque acts, else the shift table's input. */
export function engineShaft(doc: Pick<DraftDocument, 'components' | 'shift_table'>, slip: SlipOptions): string | null {
  const components = byId(doc);
  if (slip.engine !== null && components.get(slip.engine)?.type === 'rigid_shaft') return slip.engine;
  const input = engineInput(doc, slip);
  const shaft = input === null ? undefined : port(components.get(input), 'shaft');
  return shaft ?? doc.shift_table?.input ?? null;
}

/** The shafts the output torque can be read on: flexible shafts first, then rigid shafts. */
export function outputChoices(doc: Pick<DraftDocument, 'components'>): DraftComponent[] {
  return [
    ...doc.components.filter((c) => c.type === 'flexible_shaft'),
    ...doc.components.filter((c) => c.type === 'rigid_shaft'),
  ];
}

/** The default output torque: the flexible shaft leaving the table's output shaft (a prop shaft), else none (the service's). */
function defaultOutput(doc: Pick<DraftDocument, 'components' | 'shift_table'>): string | null {
  const out = doc.shift_table?.output;
  if (!out) return null;
  return doc.components.find((c) => c.type === 'flexible_shaft' && port(c, 'a') === out)?.id ?? null;
}

/** A slip-phase shift to start from: the table's first gear to its second at 0.5 s, clutch torque 50 -> 300 N·m in 0.2 s. */
export function defaultSlip(doc: Pick<DraftDocument, 'components' | 'shift_table'>): SlipOptions {
  const modes = doc.shift_table?.modes ?? [];
  return {
    from: modes[0]?.name ?? '',
    to: modes[1]?.name ?? modes[0]?.name ?? '',
    start: 0.5,
    profile: 'ramp',
    initial: 50,
    final: 300,
    duration: 0.2,
    value: 200,
    max: 300,
    delay: 0.02,
    timeConstant: 0.05,
    table: '0 0\n0.1 150\n0.3 300',
    output: defaultOutput(doc),
    engine: null,
    engineInput: null,
    engineTable: '',
  };
}

/** Read "t v" pairs (lines, or separated by commas or semicolons): the points, or why they are not. */
export function parsePairs(text: string, what: string): [number, number][] | string {
  const parts = text
    .split(/[\n;,]+/)
    .map((p) => p.trim())
    .filter(Boolean);
  if (parts.length === 0) return `The ${what} needs at least one "time value" pair.`;
  const points: [number, number][] = [];
  for (const part of parts) {
    const numbers = part.split(/\s+/).map(Number);
    const [t, v] = numbers;
    if (numbers.length !== 2 || t === undefined || v === undefined || !Number.isFinite(t) || !Number.isFinite(v)) {
      return `The ${what} has "${part}": write a time and a value per line, e.g. "0.1 150".`;
    }
    const last = points[points.length - 1];
    if (last && t <= last[0]) return `The times of the ${what} must increase (${String(t)} s after ${String(last[0])} s).`;
    points.push([t, v]);
  }
  return points;
}

/** The clutch torque profile of the request, or why it cannot be sent. */
export function clutchTorque(slip: SlipOptions): ClutchTorqueProfile | string {
  const negative = (v: number, name: string) => (v < 0 ? `The clutch torque's ${name} cannot be negative.` : null);
  switch (slip.profile) {
    case 'constant':
      return negative(slip.value, 'value') ?? { kind: 'constant', value: slip.value };
    case 'ramp':
      if (!(slip.duration > 0)) return "The clutch torque ramp's duration must be above 0 s.";
      return (
        negative(slip.initial, 'initial value') ??
        negative(slip.final, 'final value') ?? { kind: 'ramp', initial: slip.initial, final: slip.final, duration: slip.duration }
      );
    case 'fill':
      if (!(slip.timeConstant > 0)) return "The clutch torque fill's time constant must be above 0 s.";
      if (slip.delay < 0) return "The clutch torque fill's delay cannot be negative.";
      return negative(slip.max, 'maximum') ?? { kind: 'fill', max: slip.max, delay: slip.delay, time_constant: slip.timeConstant };
    case 'table': {
      const points = parsePairs(slip.table, 'clutch torque table');
      if (typeof points === 'string') return points;
      if (points.some(([, v]) => v < 0)) return 'The clutch torque table cannot have a negative torque.';
      return { kind: 'table', points };
    }
  }
}

/** Why a slip-phase shift cannot be sent (null: it can). */
export function slipProblem(doc: Pick<DraftDocument, 'components' | 'shift_table'>, shift: ShiftOptions): string | null {
  const slip = shift.slip;
  if (!slip) return null;
  const table = gears(doc);
  if (table.size === 0) return 'A shift with its slip phase needs a shift table (its gears).';
  if (!table.has(slip.from) || !table.has(slip.to)) return 'Choose the gears to shift from and to.';
  const { oncoming, offgoing } = shiftElements(doc, slip.from, slip.to);
  if (oncoming.length !== 1) {
    return `From ${slip.from} to ${slip.to} ${oncoming.length === 0 ? 'engages no element' : `engages ${oncoming.join(', ')}`}: a shift with its slip phase engages exactly one.`;
  }
  if (offgoing.length > 1) return `From ${slip.from} to ${slip.to} releases ${offgoing.join(', ')}: at most one element can release.`;
  if (!(slip.start > 0)) return 'The shift must start after 0 s.';
  if (!(shift.tEnd > slip.start)) return 'The shift must start before its end.';
  const profile = clutchTorque(slip);
  if (typeof profile === 'string') return profile;
  if (slip.engineTable.trim() !== '') {
    const points = parsePairs(slip.engineTable, 'engine torque table');
    if (typeof points === 'string') return points;
  }
  return null;
}

/**
 * The `shift` part of the request for a slip-phase shift. Never throws: the settings' key is made of it before
 * slipProblem is asked, and settings with a problem are not sent (an unreadable profile is a NaN constant here).
 */
export function slipShiftRequest(doc: DraftDocument, shift: ShiftOptions & { slip: SlipOptions }): ShiftRequest {
  const slip = shift.slip;
  const read = clutchTorque(slip);
  const profile: ClutchTorqueProfile = typeof read === 'string' ? { kind: 'constant', value: Number.NaN } : read;
  const inputs: Record<string, Signal> = {};
  const known = new Set(doc.components.filter((c) => c.type === 'torque_input').map((c) => c.id));
  for (const [id, value] of Object.entries(shift.inputs)) {
    if (known.has(id) && Number.isFinite(value) && value !== 0) inputs[id] = { kind: 'constant', value };
  }
  const engine = engineInput(doc, slip);
  if (engine !== null && slip.engineTable.trim() !== '') {
    const points = parsePairs(slip.engineTable, 'engine torque table');
    if (typeof points !== 'string') inputs[engine] = { kind: 'table', points };
  }
  const shaft = engineShaft(doc, slip);
  const out: ShiftRequest = {
    slip: {
      from: slip.from,
      to: slip.to,
      start: slip.start,
      clutch_torque: profile,
      ...(slip.output !== null && doc.components.some((c) => c.id === slip.output) ? { output: slip.output } : {}),
      ...(shaft !== null ? { engine: shaft } : {}),
      uniform_start: true,
    },
    inputs,
    t_end: shift.tEnd,
    points: 2000,
  };
  if (shaft !== null && shift.initialSpeed !== 0) out.initial_state = { [shaft]: shift.initialSpeed };
  return out;
}

/** The slip-phase shift in a few words (the folded settings' summary). */
export function slipText(slip: SlipOptions): string {
  const profile =
    slip.profile === 'ramp'
      ? `ramp ${String(slip.initial)} → ${String(slip.final)} N·m in ${String(slip.duration)} s`
      : slip.profile === 'constant'
        ? `${String(slip.value)} N·m`
        : slip.profile === 'fill'
          ? `fill to ${String(slip.max)} N·m`
          : 'table';
  return `slip shift ${slip.from} → ${slip.to} at ${String(slip.start)} s, clutch torque ${profile}`;
}
