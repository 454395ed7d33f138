// Palette definitions: every component type with its ports, parameters and defaults, plus
// the helpers that read and write ports and parameters of a (draft) component. The facts
// (types, names, groups, ports and the shaft kind each takes, parameters, units, defaults,
// limits) come from the schema through the generated component table
// (components.generated.ts, `npm run gen:types`); what is the editor's own (the planetary set's
// ports by member, the order ports are drawn in, planet handles) is written here.
import { COMPONENT_TABLE } from './components.generated';
import type { ComponentType, DraftComponent, Parameter } from './types';

export type Category = 'shaft' | 'connector' | 'input' | 'sensor';
/** What a port may be wired to. */
export type Accepts = 'rigid_shaft' | 'flexible_shaft';
export type Side = 'left' | 'right' | 'top' | 'bottom';
export type ParamKind = 'nonnegative' | 'positive' | 'teeth';

/** One port of a type in the component table. */
export interface TablePort {
  name: string;
  label: string;
  target: Accepts;
  side: Side;
  short: string;
  required: boolean;
  /** May be absent or null (not connected), e.g. a planetary set's members. */
  nullable: boolean;
  /** A list of ports (a planetary set's planets). */
  many: boolean;
}

/** One parameter of a type in the component table. */
export interface TableParameter {
  name: string;
  display_name: string;
  kind: ParamKind;
  unit: string;
  /** The value of a new component (of each entry, for a list). */
  default: number;
  symbol_hint: string;
  required: boolean;
  many: boolean;
  /** Required when this port is connected (a planetary set's teeth_sun, teeth_ring). */
  required_with_port: string | null;
}

/** One component type of the component table. */
export interface TableComponent {
  type: ComponentType;
  name: string;
  group: Category;
  summary: string;
  id_prefix: string;
  state: boolean;
  fields: readonly string[];
  model_neutral: readonly string[];
  ports: readonly TablePort[];
  parameters: readonly TableParameter[];
  field_defaults: Readonly<Record<string, unknown>>;
}

/** The component table, by type (generated from the schema). */
export const TABLE: Readonly<Record<ComponentType, TableComponent>> = COMPONENT_TABLE.components;

/** The schema's limits of ids, symbols, texts and numbers. */
export const LIMITS = COMPONENT_TABLE.limits;

/** What does not change the model: top-level fields and component fields (see modelKey). */
export const MODEL_NEUTRAL: { document: readonly string[]; component: readonly string[] } =
  COMPONENT_TABLE.model_neutral;

export interface PortDef {
  /** Key in `ports` (also the xyflow handle id). */
  key: string;
  /** Human name of the port, e.g. "primary", "flexible shaft". */
  label: string;
  /** Short text drawn next to the handle. */
  short: string;
  accepts: Accepts;
  side: Side;
}

export interface ParamDef {
  key: string;
  label: string;
  unit: string;
  /** Start of suggested symbol names, e.g. "J" gives J_w1. */
  symbolHint: string;
  kind: ParamKind;
  defaultValue: number;
}

export interface ComponentDef {
  type: ComponentType;
  name: string;
  category: Category;
  idPrefix: string;
  description: string;
  /** Fixed ports (the planetary set's ports depend on its members, see portSlots). */
  ports: PortDef[];
  params: ParamDef[];
  /** Is it a state (a row of x)? */
  isState: boolean;
}

function portDef(port: TablePort): PortDef {
  return { key: port.name, label: port.label, short: port.short, accepts: port.target, side: port.side };
}

function paramDef(param: TableParameter): ParamDef {
  return {
    key: param.name,
    label: param.display_name,
    unit: param.unit,
    symbolHint: param.symbol_hint,
    kind: param.kind,
    defaultValue: param.default,
  };
}

function componentDef(entry: TableComponent): ComponentDef {
  return {
    type: entry.type,
    name: entry.name,
    category: entry.group,
    idPrefix: entry.id_prefix,
    description: entry.summary,
    // the ports every component of the type has, and its parameters that are single and required
    ports: entry.ports.filter((p) => p.required && !p.many).map(portDef),
    params: entry.parameters.filter((p) => p.required && !p.many).map(paramDef),
    isState: entry.state,
  };
}

/** Palette order: the schema's order of the component types. */
export const PALETTE_ORDER = Object.keys(TABLE) as ComponentType[];

export const COMPONENT_DEFS = Object.fromEntries(PALETTE_ORDER.map((t) => [t, componentDef(TABLE[t])])) as Record<
  ComponentType,
  ComponentDef
>;

export const COMPONENT_TYPES: readonly ComponentType[] = PALETTE_ORDER;

export function isComponentType(value: unknown): value is ComponentType {
  return typeof value === 'string' && (PALETTE_ORDER as string[]).includes(value);
}

// ---- new components and ids ----------------------------------------------------------------

export const ID_PATTERN = new RegExp(LIMITS.id_pattern);
export const SYMBOL_PATTERN = new RegExp(LIMITS.symbol_pattern);

/** The first free id `prefix1`, `prefix2`, ... for a new component of this type. */
export function newId(type: ComponentType, existing: Iterable<string>): string {
  const taken = new Set(existing);
  const prefix = COMPONENT_DEFS[type].idPrefix;
  for (let n = 1; ; n += 1) {
    const id = `${prefix}${n}`;
    if (!taken.has(id)) return id;
  }
}

/**
 * A new component of this type with default parameters and no connections, its fields in the
 * schema's order: `ports` empty but for the members that may stay unconnected (declared as
 * null), every parameter with a default (a list with one entry), other fields at their default.
 */
export function createComponent(type: ComponentType, id: string): DraftComponent {
  const entry = TABLE[type];
  const out: Record<string, unknown> = { id, type };
  for (const field of entry.fields) {
    const param = entry.parameters.find((p) => p.name === field);
    if (field === 'ports') {
      out.ports = Object.fromEntries(entry.ports.filter((p) => p.nullable && !p.many).map((p) => [p.name, null]));
    } else if (param) {
      out[field] = param.many ? [param.default] : param.default;
    } else if (field in entry.field_defaults) {
      out[field] = entry.field_defaults[field];
    }
  }
  return out as DraftComponent;
}

// ---- ports ---------------------------------------------------------------------------------

export interface PortSlot extends PortDef {
  /** The connected component id, null (declared, not connected) or undefined (absent). */
  value: string | null | undefined;
  /** For planet ports: 0-based index in ports.planets. */
  planetIndex?: number;
}

export const PLANETARY_MEMBERS = ['sun', 'ring', 'carrier'] as const;
export type PlanetaryMember = (typeof PLANETARY_MEMBERS)[number];

function planetaryPort(name: string): TablePort {
  const port = TABLE.planetary_gear.ports.find((p) => p.name === name);
  if (!port) throw new Error(`the component table has no planetary port ${name}`);
  return port;
}

const PLANETARY_PORTS = Object.fromEntries(PLANETARY_MEMBERS.map((m) => [m, portDef(planetaryPort(m))])) as Record<
  PlanetaryMember,
  PortDef
>;
const PLANET_PORT = planetaryPort('planets');

export function planetHandleId(index: number): string {
  return `planet-${index + 1}`;
}

function portsRecord(component: DraftComponent): Record<string, unknown> {
  const ports = (component as { ports?: unknown }).ports;
  return ports && typeof ports === 'object' && !Array.isArray(ports) ? (ports as Record<string, unknown>) : {};
}

function asPortValue(v: unknown): string | null | undefined {
  if (typeof v === 'string') return v;
  if (v === null) return null;
  return undefined;
}

/** The ports a component has now, in drawing order, with what each is connected to. */
export function portSlots(component: DraftComponent): PortSlot[] {
  const ports = portsRecord(component);
  if (component.type === 'planetary_gear') {
    const slots: PortSlot[] = [];
    for (const member of ['carrier', 'ring', 'sun'] as const) {
      if (member in ports) slots.push({ ...PLANETARY_PORTS[member], value: asPortValue(ports[member]) });
    }
    const planets = ports.planets;
    if (Array.isArray(planets)) {
      planets.forEach((v, i) => {
        slots.push({
          key: planetHandleId(i),
          label: `planet ${i + 1}`,
          short: `${PLANET_PORT.short}${i + 1}`,
          accepts: PLANET_PORT.target,
          side: PLANET_PORT.side,
          value: asPortValue(v),
          planetIndex: i,
        });
      });
    }
    return slots;
  }
  return COMPONENT_DEFS[component.type].ports.map((def) => ({ ...def, value: asPortValue(ports[def.key]) }));
}

export function findSlot(component: DraftComponent, handleId: string | null | undefined): PortSlot | undefined {
  if (handleId === null || handleId === undefined) return undefined;
  return portSlots(component).find((s) => s.key === handleId);
}

/**
 * The component with one port connected to `value` (a component id) or disconnected (null).
 * A disconnected required port is removed (the service reports it as missing); a planetary
 * member stays declared as null; a planet entry becomes null.
 */
export function setPort(component: DraftComponent, handleId: string, value: string | null): DraftComponent {
  const ports = { ...portsRecord(component) };
  if (component.type === 'planetary_gear') {
    const m = /^planet-(\d+)$/.exec(handleId);
    if (m) {
      const index = Number(m[1]) - 1;
      const planets = Array.isArray(ports.planets) ? [...(ports.planets as unknown[])] : [];
      while (planets.length <= index) planets.push(null);
      planets[index] = value;
      ports.planets = planets;
    } else if ((PLANETARY_MEMBERS as readonly string[]).includes(handleId)) {
      ports[handleId] = value;
    } else {
      return component;
    }
    return { ...component, ports };
  }
  const defs = COMPONENT_DEFS[component.type].ports;
  if (!defs.some((d) => d.key === handleId)) return component;
  ports[handleId] = value;
  // Keep the ports in their canonical order (primary before secondary, a before b); a
  // disconnected port is left out.
  const ordered: Record<string, unknown> = {};
  for (const d of defs) if (d.key in ports && ports[d.key] !== null) ordered[d.key] = ports[d.key];
  for (const [k, v] of Object.entries(ports)) if (!(k in ordered) && k !== handleId) ordered[k] = v;
  return { ...component, ports: ordered } as DraftComponent;
}

/** Every component id this component's ports name (connected ports only). */
export function connectedIds(component: DraftComponent): string[] {
  return portSlots(component)
    .map((s) => s.value)
    .filter((v): v is string => typeof v === 'string');
}

/** The component with every port that names `targetId` disconnected. */
export function disconnectFrom(component: DraftComponent, targetId: string): DraftComponent {
  let out = component;
  for (const slot of portSlots(component)) {
    if (slot.value === targetId) out = setPort(out, slot.key, null);
  }
  return out;
}

/** The component with every port naming `oldId` renamed to `newId`. */
export function renameReferences(component: DraftComponent, oldId: string, newIdValue: string): DraftComponent {
  let out = component;
  for (const slot of portSlots(component)) {
    if (slot.value === oldId) out = setPort(out, slot.key, newIdValue);
  }
  return out;
}

// ---- planetary members ---------------------------------------------------------------------

export function hasMember(component: DraftComponent, member: PlanetaryMember | 'planets'): boolean {
  return member in portsRecord(component);
}

/** Declare (as not connected) or remove a planetary member, or the planet ports. */
export function setMemberPresent(
  component: DraftComponent,
  member: PlanetaryMember | 'planets',
  present: boolean,
): DraftComponent {
  if (component.type !== 'planetary_gear') return component;
  const ports = { ...portsRecord(component) };
  if (present === member in ports) return component;
  if (present) ports[member] = member === 'planets' ? component.teeth_planets.map(() => null) : null;
  const ordered: Record<string, unknown> = {};
  for (const k of ['sun', 'ring', 'carrier', 'planets']) {
    if (k in ports && (present || k !== member)) ordered[k] = ports[k];
  }
  return { ...component, ports: ordered };
}

/** Change the number of planet sets: teeth_planets (and ports.planets, if present) follow. */
export function setPlanetCount(component: DraftComponent, count: number): DraftComponent {
  if (component.type !== 'planetary_gear' || !Number.isInteger(count) || count < 1) return component;
  const teeth = [...component.teeth_planets] as Parameter[];
  while (teeth.length < count) {
    const last = teeth[teeth.length - 1];
    teeth.push(typeof last === 'number' ? last : 20);
  }
  teeth.length = count;
  const ports = { ...portsRecord(component) };
  if (Array.isArray(ports.planets)) {
    const planets = [...(ports.planets as unknown[])];
    while (planets.length < count) planets.push(null);
    planets.length = count;
    ports.planets = planets;
  }
  return { ...component, ports, teeth_planets: teeth } as DraftComponent;
}

// ---- parameters ----------------------------------------------------------------------------

export interface ParamSlot extends ParamDef {
  /** 'inertia' or 'teeth_planets.0' */
  path: string;
  value: Parameter | undefined;
}

function readParam(v: unknown): Parameter | undefined {
  if (typeof v === 'number') return v;
  if (v && typeof v === 'object' && typeof (v as { symbol?: unknown }).symbol === 'string') {
    return v as Parameter;
  }
  return undefined;
}

/** The parameters the inspector shows for this component. */
export function paramSlots(component: DraftComponent): ParamSlot[] {
  const record = component as unknown as Record<string, unknown>;
  if (component.type === 'planetary_gear') {
    const slots: ParamSlot[] = [];
    for (const param of TABLE.planetary_gear.parameters) {
      if (param.many) {
        component.teeth_planets.forEach((p, i) => {
          slots.push({
            ...paramDef(param),
            label: `${param.display_name} ${i + 1}`,
            symbolHint: `${param.symbol_hint}${i + 1}`,
            path: `${param.name}.${i}`,
            value: readParam(p),
          });
        });
      } else if (
        (param.required_with_port !== null && hasMember(component, param.required_with_port as PlanetaryMember)) ||
        param.name in record
      ) {
        slots.push({ ...paramDef(param), path: param.name, value: readParam(record[param.name]) });
      }
    }
    return slots;
  }
  return COMPONENT_DEFS[component.type].params.map((def) => ({
    ...def,
    path: def.key,
    value: readParam(record[def.key]),
  }));
}

/** The component with the parameter at `path` set to `value`. */
export function setParam(component: DraftComponent, path: string, value: Parameter): DraftComponent {
  const [key, indexText] = path.split('.');
  if (key === undefined) return component;
  const record = component as unknown as Record<string, unknown>;
  if (indexText !== undefined) {
    const index = Number(indexText);
    const list = Array.isArray(record[key]) ? [...(record[key] as unknown[])] : [];
    if (!Number.isInteger(index) || index < 0 || index >= list.length) return component;
    list[index] = value;
    return { ...record, [key]: list } as unknown as DraftComponent;
  }
  return { ...record, [key]: value } as unknown as DraftComponent;
}

/** A symbol name suggestion such as J_w1 for the inertia of w1. */
export function suggestSymbol(hint: string, componentId: string): string {
  const tail = componentId.replace(/[^A-Za-z0-9_]/g, '_');
  return `${hint}_${tail}`;
}

/** The numeric value of a parameter, if it has one. */
export function paramNumber(p: Parameter | undefined): number | undefined {
  if (typeof p === 'number') return p;
  return p?.value;
}

/** Switch a parameter between a fixed number and a symbol (keeping its value). */
export function toggleSymbolic(p: Parameter | undefined, symbolic: boolean, symbol: string, fallback: number): Parameter {
  const value = paramNumber(p) ?? fallback;
  if (symbolic) {
    if (typeof p === 'object') return p;
    return { symbol, value };
  }
  return value;
}

// ---- placement -----------------------------------------------------------------------------

export interface XY {
  x: number;
  y: number;
}

/**
 * A free canvas spot near `preferred` (a position no other component is within one grid
 * cell of), searching rings of grid cells around it.
 */
export function freeSpot(occupied: readonly XY[], preferred: XY, step = 150): XY {
  const start = { x: Math.round(preferred.x / 10) * 10, y: Math.round(preferred.y / 10) * 10 };
  const isFree = (p: XY) => occupied.every((o) => Math.abs(o.x - p.x) >= 110 || Math.abs(o.y - p.y) >= 100);
  for (let ring = 0; ring < 50; ring += 1) {
    for (let dy = -ring; dy <= ring; dy += 1) {
      for (let dx = -ring; dx <= ring; dx += 1) {
        if (Math.max(Math.abs(dx), Math.abs(dy)) !== ring) continue;
        const p = { x: start.x + dx * step, y: start.y + dy * step };
        if (isFree(p)) return p;
      }
    }
  }
  return start;
}

/** The component with a new label (placed after "type", as in the examples); '' removes it. */
export function withLabel(component: DraftComponent, label: string): DraftComponent {
  const out: Record<string, unknown> = {};
  for (const [k, v] of Object.entries(component)) {
    if (k === 'label') continue;
    out[k] = v;
    if (k === 'type' && label !== '') out.label = label;
  }
  return out as DraftComponent;
}
