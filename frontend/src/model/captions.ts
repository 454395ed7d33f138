// What a node's caption says besides its id and label (issue 18): what an engineer reads on a
// drawing of a gear train. A spur gear's teeth and ratio, a planetary set's teeth, a clutch's
// state; and the full text of the node's tooltip (hover and keyboard focus), where nothing is cut.
import { COMPONENT_DEFS, portSlots } from './components';
import { NODE_SIZE, type Rect } from './geometry';
import type { DraftComponent, Parameter } from './types';

/** A teeth count as drawn: its number, else its symbol (a symbol without a value). */
function teeth(p: Parameter | undefined): string | undefined {
  if (p === undefined) return undefined;
  if (typeof p === 'number') return String(p);
  return p.value !== undefined ? String(p.value) : p.symbol;
}

function valueOf(p: Parameter | undefined): number | undefined {
  return typeof p === 'number' ? p : p?.value;
}

/** A ratio with at most three decimals, trailing zeros dropped (3, 1.824). */
export function ratioText(x: number): string {
  return String(Math.round(x * 1000) / 1000);
}

/**
 * A spur gear's teeth (primary : secondary) and its ratio i = z_secondary / z_primary, the speed of
 * the primary over that of the secondary (an external mesh: the two turn opposite ways), e.g.
 * "23:69  i = 3"; without both numbers, the teeth alone (their symbols).
 */
export function spurGearSpec(c: Extract<DraftComponent, { type: 'spur_gear' }>): string {
  const [p, s] = [teeth(c.teeth_primary), teeth(c.teeth_secondary)];
  const [zp, zs] = [valueOf(c.teeth_primary), valueOf(c.teeth_secondary)];
  const pair = `${p ?? '?'}:${s ?? '?'}`;
  return zp !== undefined && zs !== undefined && zp !== 0 ? `${pair}  i = ${ratioText(zs / zp)}` : pair;
}

/** A planetary set's teeth: sun, ring and planets from the sun outwards, "S45 R95 P25" (P17/19: two planet sets). */
export function planetarySpec(c: Extract<DraftComponent, { type: 'planetary_gear' }>): string {
  const parts: string[] = [];
  const sun = teeth(c.teeth_sun);
  const ring = teeth(c.teeth_ring);
  // a number right after its letter, a symbol (no value) a space apart
  const tag = (letter: string, t: string) => (/^\d/.test(t) ? `${letter}${t}` : `${letter} ${t}`);
  if (sun !== undefined) parts.push(tag('S', sun));
  if (ring !== undefined) parts.push(tag('R', ring));
  const planets = c.teeth_planets.map(teeth).filter((t): t is string => t !== undefined);
  if (planets.length > 0) parts.push(tag('P', planets.join('/')));
  return parts.join(' ');
}

/** A clutch's state: engaged (a filled mark, the shafts turn together) or slipping (hollow: its torque is an input). */
export function clutchSpec(c: Extract<DraftComponent, { type: 'clutch' }>): string {
  return c.engaged ? '● engaged' : '○ slipping';
}

/** The line of data under a node's id, or null for the components that have none. */
export function componentSpec(c: DraftComponent): string | null {
  switch (c.type) {
    case 'spur_gear':
      return spurGearSpec(c);
    case 'planetary_gear':
      return planetarySpec(c);
    case 'clutch':
      return clutchSpec(c);
    default:
      return null;
  }
}

/** A node's tooltip: its type, id, label and data in full ("Clutch clutch_F: Clutch F (...), ○ slipping"). */
export function captionTitle(c: DraftComponent): string {
  const name = `${COMPONENT_DEFS[c.type].name} ${c.id}`;
  const label = typeof c.label === 'string' && c.label !== '' ? `: ${c.label}` : '';
  const spec = componentSpec(c);
  return `${name}${label}${spec ? `, ${spec.replace(/ {2}/g, ' ')}` : ''}`;
}

/** A caption text's size in the drawing at `zoom`: at least `least` px, 9.5 px on screen, at most 24 px (canvas.css). */
function fontAt(zoom: number, least: number): number {
  return Math.min(24, Math.max(least, 9.5 / zoom));
}

/**
 * About the rectangle a node takes on the canvas at `zoom`, its symbol (centred at `centre`) and
 * the caption texts under it (styles/canvas.css: id, data line, label in two lines at most), in
 * drawing coordinates; a little larger than drawn (glyphs taken wide). For fitting the drawing
 * clear of the canvas' overlays (fit.ts).
 */
export function captionExtent(c: DraftComponent, centre: { x: number; y: number }, zoom: number): Rect {
  const size = NODE_SIZE[c.type];
  const box = Math.min(150, Math.max(140, 84 / zoom)); // .gs-node__caption's width
  const idFont = fontAt(zoom, 12);
  let width = Math.max(size.width, 0.7 * idFont * c.id.length + 6);
  let height = idFont * 1.15;
  const spec = componentSpec(c);
  if (spec !== null) {
    const f = fontAt(zoom, 10.5);
    width = Math.max(width, Math.min(box, 0.62 * f * spec.length));
    height += f * 1.15;
  }
  if (typeof c.label === 'string' && c.label !== '') {
    const f = fontAt(zoom, 10);
    const long = 0.6 * f * c.label.length;
    width = Math.max(width, Math.min(box, long));
    height += f * 1.15 * (long > box ? 2 : 1);
  }
  const low = portSlots(c).some((s) => s.side === 'bottom') ? 16 : 5;
  const top = centre.y - size.height / 2;
  return { x: centre.x - width / 2, y: top, width, height: size.height + low + height };
}
