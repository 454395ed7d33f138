import { describe, expect, it } from 'vitest';
import { captionExtent, captionTitle, componentSpec, ratioText } from './captions';
import { example } from './testing';
import type { DraftComponent } from './types';

describe('node captions', () => {
  it("a spur gear's teeth (primary:secondary) and its ratio i = z_secondary / z_primary", () => {
    const gear: DraftComponent = { id: 'g', type: 'spur_gear', ports: {}, teeth_primary: 23, teeth_secondary: 69 };
    expect(componentSpec(gear)).toBe('23:69  i = 3');
    expect(componentSpec({ ...gear, teeth_primary: 17, teeth_secondary: 31 })).toBe('17:31  i = 1.824');
    // symbols with values: the values; a symbol without one: its name, and no ratio
    expect(componentSpec({ ...gear, teeth_primary: { symbol: 'z_ip', value: 12 }, teeth_secondary: { symbol: 'z_is', value: 40 } })).toBe(
      '12:40  i = 3.333',
    );
    expect(componentSpec({ ...gear, teeth_primary: { symbol: 'z_ip' }, teeth_secondary: 40 })).toBe('z_ip:40');
    expect(ratioText(0.5)).toBe('0.5');
  });

  it("a planetary set's teeth: sun, ring, planets from the sun outwards", () => {
    const ten = example('ten_speed_automatic').components.find((c) => c.id === 'PS1');
    expect(ten && componentSpec(ten)).toBe('S45 R95 P25');
    const rav = example('ravigneaux').components.filter((c) => c.type === 'planetary_gear').map(componentSpec);
    // a double-planet half (two planet sets, one without a ring) and a single-planet half
    expect(rav.some((s) => s?.includes('/'))).toBe(true);
    const bare: DraftComponent = { id: 'p', type: 'planetary_gear', ports: {}, teeth_planets: [{ symbol: 'z_P' }] };
    expect(componentSpec(bare)).toBe('P z_P');
  });

  it("a clutch's state: a filled mark when engaged, hollow when slipping", () => {
    const clutch: DraftComponent = { id: 'c', type: 'clutch', ports: { a: 'x', b: 'y' }, engaged: true };
    expect(componentSpec(clutch)).toBe('● engaged');
    expect(componentSpec({ ...clutch, engaged: false })).toBe('○ slipping');
  });

  it('shafts, inputs and sensors have no data line', () => {
    for (const c of example('paper_fig3').components) {
      if (c.type !== 'spur_gear' && c.type !== 'planetary_gear' && c.type !== 'clutch') expect(componentSpec(c)).toBeNull();
    }
  });

  it('the tooltip says it all: type, id, label in full, data', () => {
    const f = example('ten_speed_automatic').components.find((c) => c.id === 'clutch_F');
    expect(f && captionTitle(f)).toBe('Clutch clutch_F: Clutch F (carrier 3 to carrier 1 / ring 4), ○ slipping');
    expect(captionTitle({ id: 's', type: 'rigid_shaft', inertia: 1, damping: 0 })).toBe('Rigid shaft s');
    expect(captionTitle({ id: 'g', type: 'spur_gear', ports: {}, teeth_primary: 23, teeth_secondary: 69, label: 'Final drive' })).toBe(
      'Spur gear g: Final drive, 23:69 i = 3',
    );
  });

  it("captionExtent: the symbol and its caption, growing when zoomed out down to 40 %", () => {
    const f = example('ten_speed_automatic').components.find((c) => c.id === 'clutch_F');
    if (!f) throw new Error('clutch_F');
    const near = captionExtent(f, { x: 0, y: 0 }, 1);
    const far = captionExtent(f, { x: 0, y: 0 }, 0.39);
    // the symbol (44 x 54) at the top, centred; id, data line and two lines of label below it
    expect(near.y).toBe(-27);
    expect(near.x).toBeCloseTo(-near.width / 2, 9);
    expect(near.height).toBeGreaterThan(54 + 12 * 1.15 + 10.5 * 1.15 + 2 * 10 * 1.15);
    expect(far.height).toBeGreaterThan(near.height * 1.5);
    expect(far.width).toBeLessThanOrEqual(150); // the caption box at its widest
    expect(captionExtent(f, { x: 0, y: 0 }, 0.2)).toEqual(far); // the text stops growing at 40 %
  });
});
