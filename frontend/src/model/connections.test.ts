import { describe, expect, it } from 'vitest';
import { createComponent, setPort } from './components';
import { checkConnection, shaftsForPort } from './connections';
import { TARGET_HANDLE } from './document';
import type { DraftComponent } from './types';

const shaft = (id: string) => createComponent('rigid_shaft', id);
const flex = (id: string) => createComponent('flexible_shaft', id);

function world(...components: DraftComponent[]) {
  return components;
}

describe('connection rules', () => {
  const components = world(
    shaft('w1'),
    shaft('w2'),
    flex('fs'),
    createComponent('spur_gear', 'gear1'),
    createComponent('planetary_gear', 'pg'),
    createComponent('torque_input', 'T'),
    createComponent('ground', 'g'),
    createComponent('clutch', 'c'),
    createComponent('speed_sensor', 'n'),
    createComponent('torsion_sensor', 'dphi'),
  );
  const to = (source: string, sourceHandle: string, target: string, targetHandle: string | null = TARGET_HANDLE) => ({
    source,
    sourceHandle,
    target,
    targetHandle,
  });

  it.each([
    ['gear1', 'primary'],
    ['gear1', 'secondary'],
    ['pg', 'sun'],
    ['pg', 'ring'],
    ['pg', 'carrier'],
    ['T', 'shaft'],
    ['g', 'shaft'],
    ['c', 'a'],
    ['c', 'b'],
    ['n', 'shaft'],
    ['fs', 'a'],
    ['fs', 'b'],
  ])('lets %s.%s connect to a rigid shaft', (node, handle) => {
    expect(checkConnection(components, to(node, handle, 'w1'))).toEqual({
      ok: true,
      port: { node, handle },
      shaft: 'w1',
    });
  });

  it('accepts the connection in the other direction (dragged from the shaft)', () => {
    const r = checkConnection(components, { source: 'w2', sourceHandle: TARGET_HANDLE, target: 'gear1', targetHandle: 'primary' });
    expect(r).toEqual({ ok: true, port: { node: 'gear1', handle: 'primary' }, shaft: 'w2' });
  });

  it('connects a torsion sensor only to a flexible shaft', () => {
    expect(checkConnection(components, to('dphi', 'flexible_shaft', 'fs')).ok).toBe(true);
    const r = checkConnection(components, to('dphi', 'flexible_shaft', 'w1'));
    expect(r.ok).toBe(false);
    expect(!r.ok && r.reason).toMatch(/only to a flexible shaft/);
  });

  it('refuses component ports on a flexible shaft', () => {
    for (const [node, handle] of [
      ['gear1', 'primary'],
      ['T', 'shaft'],
      ['n', 'shaft'],
      ['c', 'b'],
    ] as const) {
      const r = checkConnection(components, to(node, handle, 'fs'));
      expect(r.ok).toBe(false);
      expect(!r.ok && r.reason).toMatch(/only to a rigid shaft/);
    }
  });

  it('refuses port to port', () => {
    const r = checkConnection(components, to('gear1', 'primary', 'c', 'a'));
    expect(r.ok).toBe(false);
    expect(!r.ok && r.reason).toMatch(/Two ports/);
  });

  it('refuses shaft to shaft', () => {
    const r = checkConnection(components, { source: 'w1', sourceHandle: TARGET_HANDLE, target: 'w2', targetHandle: TARGET_HANDLE });
    expect(r.ok).toBe(false);
    expect(!r.ok && r.reason).toMatch(/Shafts are not wired/);
    const toFlexible = { source: 'w1', sourceHandle: TARGET_HANDLE, target: 'fs', targetHandle: TARGET_HANDLE };
    expect(checkConnection(components, toFlexible).ok).toBe(false);
  });

  it('refuses a second wire on one port', () => {
    const wired = components.map((c) => (c.id === 'gear1' ? setPort(c, 'primary', 'w1') : c));
    const r = checkConnection(wired, to('gear1', 'primary', 'w2'));
    expect(r.ok).toBe(false);
    expect(!r.ok && r.reason).toMatch(/already connected to w1/);
    expect(checkConnection(wired, to('gear1', 'secondary', 'w2')).ok).toBe(true);
  });

  it('lets a port whose shaft was deleted be wired again', () => {
    const wired = components.map((c) => (c.id === 'gear1' ? setPort(c, 'primary', 'gone') : c));
    expect(checkConnection(wired, to('gear1', 'primary', 'w2')).ok).toBe(true);
  });

  it('refuses unknown handles, unknown nodes, connectors as targets and self connections', () => {
    expect(checkConnection(components, to('gear1', 'tertiary', 'w1')).ok).toBe(false);
    expect(checkConnection(components, to('gear1', 'primary', 'nope')).ok).toBe(false);
    expect(checkConnection(components, to('gear1', 'primary', 'T', null)).ok).toBe(false);
    expect(checkConnection(components, to('fs', 'a', 'fs')).ok).toBe(false);
  });

  it('knows only the planetary members that exist', () => {
    const noRing = components.map((c) =>
      c.id === 'pg' && c.type === 'planetary_gear' ? { ...c, ports: { sun: null, carrier: null } } : c,
    );
    expect(checkConnection(noRing, to('pg', 'ring', 'w1')).ok).toBe(false);
    expect(checkConnection(noRing, to('pg', 'planet-1', 'w1')).ok).toBe(false);
    const withPlanets = components.map(
      (c): DraftComponent =>
        c.id === 'pg' && c.type === 'planetary_gear' ? { ...c, ports: { planets: [null] } } : c,
    );
    expect(checkConnection(withPlanets, to('pg', 'planet-1', 'w1')).ok).toBe(true);
    expect(checkConnection(withPlanets, to('pg', 'planet-2', 'w1')).ok).toBe(false);
  });
});

describe('shafts a port may take', () => {
  const components = [
    shaft('w10'),
    shaft('w2'),
    shaft('w1'),
    flex('fs'),
    setPort(createComponent('spur_gear', 'gear1'), 'primary', 'w1'),
    createComponent('torsion_sensor', 'dphi'),
    createComponent('planetary_gear', 'pg'),
  ];

  it('lists every rigid shaft for a rigid port, in natural id order, its present shaft included', () => {
    expect(shaftsForPort(components, 'gear1', 'primary')).toEqual(['w1', 'w2', 'w10']);
    expect(shaftsForPort(components, 'gear1', 'secondary')).toEqual(['w1', 'w2', 'w10']);
    expect(shaftsForPort(components, 'pg', 'sun')).toEqual(['w1', 'w2', 'w10']);
  });

  it('lists only flexible shafts for a torsion sensor', () => {
    expect(shaftsForPort(components, 'dphi', 'flexible_shaft')).toEqual(['fs']);
  });

  it('never lists the component itself, and nothing for unknown ports or components', () => {
    const fsPorts = shaftsForPort([...components, flex('fs2')], 'fs', 'a');
    expect(fsPorts).toEqual(['w1', 'w2', 'w10']);
    expect(shaftsForPort(components, 'gear1', 'nope')).toEqual([]);
    expect(shaftsForPort(components, 'missing', 'primary')).toEqual([]);
    expect(shaftsForPort(components, 'w1', 'primary')).toEqual([]);
  });

  it('agrees with checkConnection for a free port', () => {
    for (const target of ['w1', 'w2', 'w10', 'fs', 'gear1', 'dphi']) {
      const allowed = shaftsForPort(components, 'gear1', 'secondary').includes(target);
      const request = { source: 'gear1', sourceHandle: 'secondary', target, targetHandle: TARGET_HANDLE };
      expect(checkConnection(components, request).ok).toBe(allowed);
    }
  });
});
