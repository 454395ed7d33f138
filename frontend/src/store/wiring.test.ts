// Wiring without a mouse: the inspector's port choice and the keyboard connection on a port handle.
import { describe, expect, it } from 'vitest';
import { editorSetup } from './testing';

function setup() {
  let t = 0;
  const { s, doc } = editorSetup({ now: () => (t += 5000) });
  const ports = (id: string) => (doc().components.find((c) => c.id === id) as { ports?: unknown } | undefined)?.ports;
  s().addComponent('rigid_shaft', { at: { x: 300, y: 0 } }); // shaft1
  s().addComponent('rigid_shaft', { at: { x: -300, y: 0 } }); // shaft2
  s().addComponent('rigid_shaft', { at: { x: 0, y: 200 } }); // shaft3
  s().addComponent('flexible_shaft', { at: { x: 0, y: -200 } }); // flex1
  s().addComponent('spur_gear', { at: { x: 100, y: 0 } }); // gear1
  return { s, ports };
}

describe('wiring without a mouse', () => {
  it('connects, moves and removes a wire from the inspector, each one undo step', () => {
    const { s, ports } = setup();
    const steps = s().history.past.length;
    s().connectPort('gear1', 'primary', 'shaft2');
    expect(ports('gear1')).toEqual({ primary: 'shaft2' });
    s().connectPort('gear1', 'primary', 'shaft3');
    expect(ports('gear1')).toEqual({ primary: 'shaft3' });
    s().connectPort('gear1', 'primary', null);
    expect(ports('gear1')).toEqual({});
    expect(s().history.past.length).toBe(steps + 3);
    s().undo();
    expect(ports('gear1')).toEqual({ primary: 'shaft3' });
    s().undo();
    expect(ports('gear1')).toEqual({ primary: 'shaft2' });
    // refused: a flexible shaft for a gear port, the gear itself
    s().connectPort('gear1', 'primary', 'flex1');
    expect(ports('gear1')).toEqual({ primary: 'shaft2' });
    expect(s().message?.kind).toBe('error');
    s().connectPort('gear1', 'secondary', 'gear1');
    expect(ports('gear1')).toEqual({ primary: 'shaft2' });
  });

  it('walks the shafts from the nearest one, wraps, connects on finish, and cancels', () => {
    const { s, ports } = setup();
    s().startKeyConnect('gear1', 'primary');
    // rigid shafts in reading order: shaft2 (x -300), shaft3 (x 0), shaft1 (x 300); nearest to gear1 (100, 0): shaft1
    expect(s().keyConnect).toEqual({ node: 'gear1', port: 'primary', targets: ['shaft2', 'shaft3', 'shaft1'], target: 'shaft1' });
    expect(s().message?.text).toMatch(/shaft1 \(3 of 3\)/);
    s().stepKeyConnect(1);
    expect(s().keyConnect?.target).toBe('shaft2');
    s().stepKeyConnect(1);
    expect(s().keyConnect?.target).toBe('shaft3');
    s().stepKeyConnect(-1);
    expect(s().keyConnect?.target).toBe('shaft2');
    const steps = s().history.past.length;
    s().finishKeyConnect();
    expect(s().keyConnect).toBeNull();
    expect(ports('gear1')).toEqual({ primary: 'shaft2' });
    expect(s().edges.map((e) => e.id)).toEqual(['gear1:primary']);
    expect(s().history.past.length).toBe(steps + 1);

    // a wired port starts at its shaft and may move
    s().startKeyConnect('gear1', 'primary');
    expect(s().keyConnect?.target).toBe('shaft2');
    s().stepKeyConnect(1);
    s().cancelKeyConnect();
    expect(s().keyConnect).toBeNull();
    expect(ports('gear1')).toEqual({ primary: 'shaft2' });
    s().startKeyConnect('gear1', 'primary');
    s().stepKeyConnect(1);
    s().finishKeyConnect();
    expect(ports('gear1')).toEqual({ primary: 'shaft3' });
  });

  it('says so when no shaft can take the port', () => {
    const { s } = setup();
    const sensor = s().addComponent('torsion_sensor', { at: { x: 0, y: 400 } });
    s().deleteElements(['flex1'], []);
    s().startKeyConnect(sensor, 'flexible_shaft');
    expect(s().keyConnect).toBeNull();
    expect(s().message).toMatchObject({ kind: 'error' });
  });
});
