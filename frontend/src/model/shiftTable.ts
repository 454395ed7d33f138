// The shift table (docs/transmission.md): which clutches are engaged in each gear (a row) of a
// transmission, as the document's optional `shift_table`, and the rows the editor shows from
// the answer of POST /api/v1/shift-table. Pure: no React, no store.
//
// Every clutch of the drawing is a shift element (a brake is a clutch to a grounded shaft). The
// table is model-neutral: it does not change the drawing's model until a gear is applied, which
// sets every clutch's own `engaged` flag. The document keeps the gears under `shift_table.modes`
// (the saved format, schema_version 1); the editor calls them gears everywhere else.
import { modelKey } from './document';
import type {
  DraftComponent,
  DraftDocument,
  GearResult,
  GearStatus,
  GearStep,
  Quantity,
  ShiftGear,
  ShiftTable,
  ShiftTableAnswer,
} from './types';

/** The schema's limit of a gear's name. */
export const GEAR_NAME_MAX_LENGTH = 40;

export interface ShiftElement {
  id: string;
  /** the clutch's label, else its id: the column header */
  title: string;
  label?: string;
}

/** Every clutch of the drawing, in document order: the columns of the table. */
export function shiftElements(components: readonly DraftComponent[]): ShiftElement[] {
  return components
    .filter((c) => c.type === 'clutch')
    .map((c) => (c.label ? { id: c.id, title: c.label, label: c.label } : { id: c.id, title: c.id }));
}

/** The rigid shafts, for the input and output pickers. */
export function rigidShafts(components: readonly DraftComponent[]): { id: string; label?: string }[] {
  return components
    .filter((c) => c.type === 'rigid_shaft')
    .map((c) => (c.label ? { id: c.id, label: c.label } : { id: c.id }));
}

/** A table with nothing in it is no table: the document goes without `shift_table`. */
export function normalizeTable(table: ShiftTable | undefined): ShiftTable | undefined {
  if (!table) return undefined;
  const empty =
    table.input === undefined && table.output === undefined && (table.shafts ?? []).length === 0 && table.modes.length === 0;
  return empty ? undefined : table;
}

/** The table's keys in the schema's order (input, output, shafts, modes), absent ones left out. */
interface TableParts {
  input?: string | undefined;
  output?: string | undefined;
  shafts?: string[] | undefined;
  modes: ShiftGear[];
}

function build(parts: TableParts): ShiftTable {
  const out = {} as ShiftTable;
  if (parts.input !== undefined) out.input = parts.input;
  if (parts.output !== undefined) out.output = parts.output;
  if (parts.shafts !== undefined) out.shafts = parts.shafts;
  out.modes = parts.modes;
  return out;
}

/** Input and/or output set (undefined: cleared). */
export function setEnds(
  table: ShiftTable | undefined,
  ends: { input?: string | undefined; output?: string | undefined },
): ShiftTable | undefined {
  const t = table ?? { modes: [] };
  return normalizeTable(
    build({
      input: 'input' in ends ? ends.input : t.input,
      output: 'output' in ends ? ends.output : t.output,
      shafts: t.shafts,
      modes: t.modes,
    }),
  );
}

/**
 * A further shaft whose speed the analysis reports (a power split's motor-generators) added, or taken away
 * again; the list kept in the drawing's order of `order` (its rigid shafts).
 */
export function toggleShaft(table: ShiftTable | undefined, id: string, order: readonly string[] = []): ShiftTable | undefined {
  const t = table ?? { modes: [] };
  const current = t.shafts ?? [];
  const next = current.includes(id) ? current.filter((s) => s !== id) : [...current, id];
  const rank = (s: string) => (order.includes(s) ? order.indexOf(s) : order.length);
  next.sort((a, b) => rank(a) - rank(b));
  return normalizeTable(build({ input: t.input, output: t.output, shafts: next.length ? next : undefined, modes: t.modes }));
}

/** The first of "1", "2", … that no gear is called. */
export function nextGearName(table: ShiftTable | undefined): string {
  const names = new Set((table?.modes ?? []).map((m) => m.name));
  let i = 1;
  while (names.has(String(i))) i += 1;
  return String(i);
}

/** `name`, or "name (2)", "name (3)", … : the first that is not in `taken` (within the length limit). */
export function uniqueName(name: string, taken: ReadonlySet<string>): string {
  const base = (name.trim() || 'gear').slice(0, GEAR_NAME_MAX_LENGTH);
  if (!taken.has(base)) return base;
  for (let i = 2; ; i += 1) {
    const suffix = ` (${String(i)})`;
    const candidate = `${base.slice(0, GEAR_NAME_MAX_LENGTH - suffix.length)}${suffix}`;
    if (!taken.has(candidate)) return candidate;
  }
}

/** A new gear at the end: nothing engaged unless `engaged` says so. */
export function addGear(table: ShiftTable | undefined, engaged: readonly string[] = [], name?: string): ShiftTable {
  const t = table ?? { modes: [] };
  const taken = new Set(t.modes.map((m) => m.name));
  const gearName = name === undefined ? nextGearName(t) : uniqueName(name, taken);
  return build({ ...t, modes: [...t.modes, { name: gearName, engaged: [...engaged] }] });
}

/** The table without its gear at `index` (undefined when nothing is left in it). */
export function removeGear(table: ShiftTable, index: number): ShiftTable | undefined {
  if (index < 0 || index >= table.modes.length) return table;
  return normalizeTable(build({ ...table, modes: table.modes.filter((_, i) => i !== index) }));
}

/** Why a gear may not be called `name` (null: it may). */
export function gearNameProblem(table: ShiftTable, index: number, name: string): string | null {
  if (name.trim() === '') return 'A gear needs a name.';
  if (name.length > GEAR_NAME_MAX_LENGTH) return `A gear's name has at most ${String(GEAR_NAME_MAX_LENGTH)} characters.`;
  if (table.modes.some((m, i) => i !== index && m.name === name)) return `Another gear is called "${name}".`;
  return null;
}

export type RenameResult = { ok: true; table: ShiftTable } | { ok: false; message: string };

/** The table with its gear at `index` called `name`, or why it may not be. */
export function renameGear(table: ShiftTable, index: number, name: string): RenameResult {
  const gear = table.modes[index];
  if (!gear) return { ok: false, message: 'There is no such gear.' };
  const problem = gearNameProblem(table, index, name);
  if (problem) return { ok: false, message: problem };
  if (gear.name === name) return { ok: true, table };
  return { ok: true, table: build({ ...table, modes: table.modes.map((m, i) => (i === index ? { ...m, name } : m)) }) };
}

/**
 * The element engaged in the gear, or open again. The engaged ids stay in the order of
 * `order` (the clutches' document order); ids not in it keep their place at the end.
 */
export function toggleElement(table: ShiftTable, index: number, id: string, order: readonly string[] = []): ShiftTable {
  const gear = table.modes[index];
  if (!gear) return table;
  const set = new Set(gear.engaged);
  if (set.has(id)) set.delete(id);
  else set.add(id);
  const known = order.filter((k) => set.has(k));
  const rest = [...set].filter((k) => !order.includes(k));
  const engaged = [...known, ...rest];
  return build({ ...table, modes: table.modes.map((m, i) => (i === index ? { ...m, engaged } : m)) });
}

/** The components with every clutch engaged exactly when it is in `engaged` (unchanged ones are the same objects). */
export function withEngagement(components: readonly DraftComponent[], engaged: readonly string[]): DraftComponent[] {
  const set = new Set(engaged);
  return components.map((c) => {
    if (c.type !== 'clutch') return c;
    const want = set.has(c.id);
    return c.engaged === want ? c : { ...c, engaged: want };
  });
}

/** The clutches engaged in the drawing, in document order. */
export function drawingEngagement(components: readonly DraftComponent[]): string[] {
  return components.filter((c) => c.type === 'clutch' && c.engaged).map((c) => c.id);
}

/** Do two lists engage the same elements (in any order)? */
export function sameEngagement(a: readonly string[], b: readonly string[]): boolean {
  const sa = new Set(a);
  const sb = new Set(b);
  return sa.size === sb.size && [...sa].every((id) => sb.has(id));
}

/**
 * The table without dangling ids, after components were deleted: engaged ids, input, output
 * and shafts that name no component of `ids` are dropped (ids of components of another type
 * stay: the service reports them). The same table when nothing dangles.
 */
export function cleanShiftTable(table: ShiftTable | undefined, ids: ReadonlySet<string>): ShiftTable | undefined {
  if (!table) return undefined;
  const dangling = (id: string | undefined) => id !== undefined && !ids.has(id);
  const gearsDangle = table.modes.some((m) => m.engaged.some((id) => !ids.has(id)));
  const shaftsDangle = (table.shafts ?? []).some((id) => !ids.has(id));
  if (!dangling(table.input) && !dangling(table.output) && !gearsDangle && !shaftsDangle) return table;
  return normalizeTable(
    build({
      input: dangling(table.input) ? undefined : table.input,
      output: dangling(table.output) ? undefined : table.output,
      shafts: table.shafts?.filter((id) => ids.has(id)),
      modes: gearsDangle ? table.modes.map((m) => ({ ...m, engaged: m.engaged.filter((id) => ids.has(id)) })) : table.modes,
    }),
  );
}

/** The table after a component was renamed (the same table when it does not name it). */
export function renameInShiftTable(table: ShiftTable | undefined, oldId: string, newId: string): ShiftTable | undefined {
  if (!table) return undefined;
  const r = (id: string) => (id === oldId ? newId : id);
  const names =
    table.input === oldId ||
    table.output === oldId ||
    (table.shafts ?? []).includes(oldId) ||
    table.modes.some((m) => m.engaged.includes(oldId));
  if (!names) return table;
  return build({
    input: table.input === undefined ? undefined : r(table.input),
    output: table.output === undefined ? undefined : r(table.output),
    shafts: table.shafts?.map(r),
    modes: table.modes.map((m) => (m.engaged.includes(oldId) ? { ...m, engaged: m.engaged.map(r) } : m)),
  });
}

/**
 * Gears of the answer added to the table: those whose engagement is not in it already, each
 * under its own name (made unique). The same table when every one is there.
 */
export function keepGears(
  table: ShiftTable | undefined,
  gears: readonly { name: string; engaged: readonly string[] }[],
): ShiftTable | undefined {
  let t = table;
  for (const g of gears) {
    if (t?.modes.some((x) => sameEngagement(x.engaged, g.engaged))) continue;
    t = addGear(t, g.engaged, g.name);
  }
  return t;
}

/** Forward gears by falling ratio (1st first), then reverse gears, then the rest in the answer's order. */
export function gearOrder(gears: readonly GearResult[]): GearResult[] {
  const ratio = (g: GearResult) => g.ratio?.value ?? null;
  const forward = gears.filter((g) => g.status === 'gear' && (ratio(g) ?? 0) > 0);
  const reverse = gears.filter((g) => g.status === 'gear' && (ratio(g) ?? 0) < 0);
  const rest = gears.filter((g) => !forward.includes(g) && !reverse.includes(g));
  forward.sort((a, b) => (ratio(b) ?? 0) - (ratio(a) ?? 0));
  reverse.sort((a, b) => Math.abs(ratio(b) ?? 0) - Math.abs(ratio(a) ?? 0));
  return [...forward, ...reverse, ...rest];
}

// ---- what an answer belongs to ---------------------------------------------------------------

/**
 * What an answer of POST /shift-table depends on besides the table's gears: the model of the drawing
 * without the clutches' own `engaged` flags (every gear sets them), and the table's input,
 * output and shafts. Applying a gear keeps it; any other change of the drawing changes it.
 */
export function driveKey(doc: DraftDocument): string {
  const stripped: DraftDocument = {
    ...doc,
    components: doc.components.map((c) => {
      if (c.type !== 'clutch') return c;
      const rest: Record<string, unknown> = { ...c };
      delete rest.engaged;
      return rest as unknown as DraftComponent;
    }),
  };
  const t = doc.shift_table;
  return JSON.stringify([modelKey(stripped), t?.input ?? null, t?.output ?? null, t?.shafts ?? []]);
}

/** The table's gears, as a key (names, order and engagements). */
export function gearsKey(doc: DraftDocument): string {
  return JSON.stringify((doc.shift_table?.modes ?? []).map((m) => [m.name, m.engaged]));
}

/** What the validation depends on: the model, and the shift table (which the engine checks too). */
export function validationKey(doc: DraftDocument): string {
  return doc.shift_table === undefined ? modelKey(doc) : `${modelKey(doc)}|${JSON.stringify(doc.shift_table)}`;
}

// ---- display ----------------------------------------------------------------------------------

export interface Shown {
  text: string;
  /** the exact value (and the symbolic one), for the tooltip */
  title: string;
}

const NONE: Shown = { text: '—', title: '' };

/** A quantity with `digits` decimals; its exact rational (or rational function) in the title. */
export function formatQuantity(q: Quantity | null | undefined, digits = 4): Shown {
  if (!q) return NONE;
  const exact = q.exact ? `exactly ${q.exact}` : '';
  const symbolic = q.symbolic ? `in the symbols: ${q.symbolic}` : '';
  const title = [exact, symbolic, q.value !== null ? `≈ ${String(q.value)}` : ''].filter(Boolean).join('; ');
  if (q.value !== null && Number.isFinite(q.value)) return { text: q.value.toFixed(digits), title };
  if (q.symbolic) {
    const text = q.symbolic.length > 24 ? `${q.symbolic.slice(0, 23)}…` : q.symbolic;
    return { text, title };
  }
  if (q.exact) return { text: q.exact, title };
  return NONE;
}

export const STATUS_TEXT: Record<GearStatus, string> = {
  gear: 'gear',
  locked: 'locked',
  neutral: 'neutral',
  multi_dof: 'multi-DOF',
};

export const STATUS_TITLE: Record<GearStatus, string> = {
  gear: 'One free speed: the output turns at a fixed ratio to the input',
  locked: 'The input or the output cannot turn (more elements engaged than the gear needs, or the output held)',
  neutral: 'The output is free of the input: nothing reacts the torque, so none is passed on',
  multi_dof: "More than one free speed, balanced by the drawing's other torque inputs (a power split): its speeds relate them",
};

/** The status in words; a gear with a negative ratio is a reverse gear. */
export function statusText(result: GearResult): string {
  if (result.status === 'gear' && (result.ratio?.value ?? 0) < 0) return 'gear (reverse)';
  return STATUS_TEXT[result.status];
}

export interface GearRow {
  name: string;
  engaged: string[];
  /** the answer's gear of the same engagement (undefined: not analyzed) */
  result: GearResult | undefined;
  ratio: Shown;
  /** the step to the next forward gear */
  step: Shown;
  dof: string;
  status: Shown;
}

function stepShown(step: GearStep | undefined): Shown {
  if (!step) return NONE;
  const q = formatQuantity(step.step, 2);
  const how = [
    step.released.length ? `releases ${step.released.join(', ')}` : '',
    step.applied.length ? `applies ${step.applied.join(', ')}` : '',
  ]
    .filter(Boolean)
    .join(', ');
  const single = step.single_element ? 'a single-element shift' : 'not a single-element shift';
  return { text: q.text, title: `${step.from} → ${step.to}: ${how ? `${how}; ` : ''}${single}${q.title ? `; ${q.title}` : ''}` };
}

/** A row of the table: the gear, and what the answer says of it. */
export function gearRow(gear: ShiftGear, answer: ShiftTableAnswer | undefined, own = true): GearRow {
  const gears = answer?.gears ?? [];
  // the answer's gear of this name and engagement, else any of the same engagement (same ratio)
  const named = gears.find((g) => g.name === gear.name && sameEngagement(g.engaged, gear.engaged));
  const result = named ?? gears.find((g) => sameEngagement(g.engaged, gear.engaged));
  const step = named && own ? answer?.steps.find((s) => s.from === gear.name) : undefined;
  return {
    name: gear.name,
    engaged: [...gear.engaged],
    result,
    ratio: result ? formatQuantity(result.ratio) : NONE,
    step: stepShown(step),
    dof: result ? String(result.dof) : '—',
    status: result ? { text: statusText(result), title: STATUS_TITLE[result.status] } : NONE,
  };
}

/** The rows of the document's table. */
export function tableRows(table: ShiftTable | undefined, answer: ShiftTableAnswer | undefined): GearRow[] {
  return (table?.modes ?? []).map((g) => gearRow(g, answer));
}

export interface FoundRow extends GearRow {
  /** the name of the table's gear of the same engagement, if it has one */
  inTable: string | undefined;
}

/**
 * Every combination of an enumerating answer, once each (a table gear and the enumerated one of
 * the same engagement are one row), gears first by falling ratio.
 */
export function foundRows(answer: ShiftTableAnswer, table: ShiftTable | undefined): FoundRow[] {
  const unique: GearResult[] = [];
  for (const g of answer.gears) {
    if (!unique.some((u) => sameEngagement(u.engaged, g.engaged))) unique.push(g);
  }
  return gearOrder(unique).map((g) => {
    const row = gearRow({ name: g.name, engaged: g.engaged }, { ...answer, gears: [g] }, false);
    return { ...row, inTable: table?.modes.find((t) => sameEngagement(t.engaged, g.engaged))?.name };
  });
}

/** The accessible name of a cell's toggle button (aria-pressed says whether it is engaged): "brake_A engaged in 1". */
export function cellName(element: string, gear: string): string {
  return `${element} engaged in ${gear}`;
}

/** One line of a gear's details: what, its value, and the exact value and symbols on hover. */
export interface DetailLine {
  id: string;
  text: string;
  title: string;
}

export interface GearDetails {
  /** the speed relation: "mg1 = 3.6000 engine − 8.4961 output" (a gear: per unit input speed) */
  speeds: DetailLine[];
  /** open elements: slip speed w_a − w_b per unit input speed */
  slips: DetailLine[];
  /** engaged elements: torque on shaft a per unit input torque; then output and reaction torques */
  torques: DetailLine[];
}

function term(coefficient: Shown, name: string, first: boolean): string {
  const negative = coefficient.text.startsWith('-');
  const magnitude = negative ? coefficient.text.slice(1) : coefficient.text;
  const sign = first ? (negative ? '−' : '') : negative ? ' − ' : ' + ';
  return `${sign}${magnitude === '1.0000' ? '' : `${magnitude} `}${name}`;
}

/** What a gear's answer says beyond its ratio, as lines to show: speeds, slips, torques. */
export function gearDetails(result: GearResult, input: string): GearDetails {
  const speeds: DetailLine[] = [];
  const relation = result.speeds;
  if (relation) {
    relation.rows.forEach((row, i) => {
      if (relation.coordinates.length === 1 && row === relation.coordinates[0]) return; // "input = input"
      if (relation.coordinates.includes(row) && relation.coordinates.length > 1) return;
      const terms: string[] = [];
      const titles: string[] = [];
      relation.coordinates.forEach((c, j) => {
        const q: Quantity = {
          exact: relation.exact[i]?.[j] ?? null,
          value: relation.value[i]?.[j] ?? null,
          symbolic: relation.symbolic?.[i]?.[j] ?? null,
          latex: null,
        };
        if (q.exact === '0' || (q.exact === null && q.value === 0) || q.symbolic === '0') return;
        terms.push(term(formatQuantity(q), c, terms.length === 0));
        titles.push(`${c}: ${formatQuantity(q).title}`);
      });
      speeds.push({ id: row, text: `${row} = ${terms.join('') || '0'}`, title: titles.join('\n') });
    });
  }
  const slips = Object.entries(result.slip_speeds).map(([id, q]) => {
    const shown = formatQuantity(q);
    return {
      id,
      text: `${id}: ${q ? shown.text : 'not fixed by the input speed'}`,
      title: q ? `slip speed w_a − w_b per unit ${input} speed; ${shown.title}` : 'the input speed alone does not fix it',
    };
  });
  const torques = Object.entries(result.element_torques).map(([id, q]) => {
    const shown = formatQuantity(q);
    return {
      id,
      text: `${id}: ${q ? shown.text : 'not unique'}`,
      title: q
        ? `torque on its shaft a per unit ${input} torque (the opposite on b); ${shown.title}`
        : 'more elements hold the shafts than needed: the balance does not fix it',
    };
  });
  if (result.output_torque) {
    const shown = formatQuantity(result.output_torque);
    torques.push({ id: '@output', text: `output: ${shown.text}`, title: `the output torque balancing a unit input torque; ${shown.title}` });
  }
  for (const [id, q] of Object.entries(result.reaction_torques)) {
    const shown = formatQuantity(q);
    torques.push({
      id,
      text: `${id}: ${q ? shown.text : 'not unique'}`,
      title: q ? `the torque this input supplies per unit ${input} torque; ${shown.title}` : 'depends on the other torques',
    });
  }
  return { speeds, slips, torques };
}
