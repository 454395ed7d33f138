// Issue 8, item 6: a component added wired to a shaft (a drop onto it), and a state placed by a
// drop in the priority list, each one undo step.
import { describe, expect, it } from 'vitest';
import { editorSetup } from './testing';

function setup() {
  let t = 0;
  const { s, doc } = editorSetup({ now: () => (t += 5000) });
  const ports = (id: string) => (doc().components.find((c) => c.id === id) as { ports?: unknown } | undefined)?.ports;
  s().addComponent('rigid_shaft', { at: { x: 0, y: 0 } }); // shaft1
  s().addComponent('flexible_shaft', { at: { x: 300, y: 0 } }); // flex1
  s().addComponent('rigid_shaft', { at: { x: 600, y: 0 } }); // shaft2
  return { s, doc, ports };
}

describe('adding a component wired to a shaft', () => {
  it('adds and wires in one undo step', () => {
    const { s, doc, ports } = setup();
    const steps = s().history.past.length;
    const id = s().addComponent('speed_sensor', { at: { x: 0, y: 70 }, connectTo: { port: 'shaft', shaft: 'shaft1' } });
    expect(id).toBe('speed1');
    expect(ports('speed1')).toEqual({ shaft: 'shaft1' });
    expect(s().edges.map((e) => e.id)).toEqual(['speed1:shaft']);
    expect(s().nodes.find((n) => n.id === 'speed1')?.selected).toBe(true);
    expect(s().history.past.length).toBe(steps + 1);
    s().undo();
    expect(doc().components.map((c) => c.id)).toEqual(['shaft1', 'flex1', 'shaft2']);
    expect(s().edges).toEqual([]);
    s().redo();
    expect(ports('speed1')).toEqual({ shaft: 'shaft1' });
  });

  it('wires a torsion sensor to a flexible shaft, and refuses what cannot be wired (added unwired, with the reason)', () => {
    const { s, ports } = setup();
    s().addComponent('torsion_sensor', { at: { x: 300, y: 70 }, connectTo: { port: 'flexible_shaft', shaft: 'flex1' } });
    expect(ports('torsion1')).toEqual({ flexible_shaft: 'flex1' });
    const steps = s().history.past.length;
    s().addComponent('ground', { at: { x: 300, y: -70 }, connectTo: { port: 'shaft', shaft: 'flex1' } });
    expect(ports('ground1')).toEqual({});
    expect(s().history.past.length).toBe(steps + 1);
    expect(s().message).toEqual({ kind: 'error', text: "A ground's port shaft connects only to a rigid shaft." });
    s().addComponent('torque_input', { at: { x: 0, y: -70 }, connectTo: { port: 'shaft', shaft: 'nope' } });
    expect(ports('torque1')).toEqual({});
  });
});

describe('placing a state by a drop', () => {
  it('commits the new priority as one undo step; a drop in place changes nothing', () => {
    const { s, doc } = setup();
    // x = shaft1 shaft2 flex1
    const steps = s().history.past.length;
    s().placeState('flex1', 0);
    expect(doc().state_priority).toEqual(['flex1']);
    expect(s().history.past.length).toBe(steps + 1);
    s().placeState('shaft1', 2);
    expect(doc().state_priority).toEqual(['flex1', 'shaft2']); // shaft1 follows by default
    s().placeState('shaft1', 2);
    expect(s().history.past.length).toBe(steps + 2);
    s().undo();
    expect(doc().state_priority).toEqual(['flex1']);
    s().moveState('flex1', 1); // the buttons still work alongside
    expect(doc().state_priority).toEqual(['shaft1', 'flex1']);
  });
});
