import { describe, expect, it } from 'vitest';
import { createComponent } from './components';
import { dropMessage, nodeAt, planDrop, spotNextTo, type DropNode } from './drop';
import { NODE_SIZE } from './geometry';
import type { ComponentType } from './types';

const node = (type: ComponentType, id: string, x: number, y: number): DropNode => ({
  id,
  component: createComponent(type, id),
  position: { x, y },
});

const shaft = node('rigid_shaft', 'shaft1', 0, 0);
const flex = node('flexible_shaft', 'spring1', 300, 0);
const gear = node('spur_gear', 'gear1', 0, 300);

/** Do two nodes' boxes overlap? */
function overlap(type: ComponentType, at: { x: number; y: number }, other: DropNode): boolean {
  const a = NODE_SIZE[type];
  const b = NODE_SIZE[other.component.type];
  return (
    Math.abs(at.x - other.position.x) < (a.width + b.width) / 2 &&
    Math.abs(at.y - other.position.y) < (a.height + b.height) / 2
  );
}

describe('dropping a palette item', () => {
  it('finds the node under the point by its box (a few units of margin), the last drawn on top', () => {
    expect(nodeAt({ x: 40, y: 17 }, [shaft])?.id).toBe('shaft1'); // shaft box 84 x 36
    expect(nodeAt({ x: 45, y: 0 }, [shaft])?.id).toBe('shaft1');
    expect(nodeAt({ x: 48, y: 0 }, [shaft])).toBeUndefined();
    expect(nodeAt({ x: 0, y: 30 }, [shaft])).toBeUndefined();
    const over = node('rigid_shaft', 'shaft2', 20, 0);
    expect(nodeAt({ x: 10, y: 0 }, [shaft, over])?.id).toBe('shaft2');
    // a measured size wins over the nominal one
    expect(nodeAt({ x: 0, y: 30 }, [{ ...shaft, width: 84, height: 60 }])?.id).toBe('shaft1');
  });

  it('wires a speed sensor, a torque input and a ground dropped onto a rigid shaft, placed next to it', () => {
    for (const type of ['speed_sensor', 'torque_input', 'ground'] as const) {
      const plan = planDrop(type, { x: 12, y: 5 }, [shaft, flex, gear]);
      expect(plan.onto).toBe('shaft1');
      expect(plan.connectTo).toEqual({ port: 'shaft', shaft: 'shaft1' });
      expect(plan.reason).toBeUndefined();
      expect(overlap(type, plan.at, shaft)).toBe(false);
      expect(Math.hypot(plan.at.x, plan.at.y)).toBeLessThan(150);
      expect(Number.isInteger(plan.at.x / 10)).toBe(true);
      expect(Number.isInteger(plan.at.y / 10)).toBe(true);
    }
    // the sensor and the ground below the shaft, the torque input to its left
    expect(planDrop('speed_sensor', { x: 0, y: 0 }, [shaft]).at).toEqual({ x: 0, y: 90 });
    expect(planDrop('ground', { x: 0, y: 0 }, [shaft]).at.y).toBeGreaterThan(0);
    expect(planDrop('torque_input', { x: 0, y: 0 }, [shaft]).at.x).toBeLessThan(0);
  });

  it('wires a torsion sensor dropped onto a flexible shaft', () => {
    const plan = planDrop('torsion_sensor', { x: 300, y: 0 }, [shaft, flex]);
    expect(plan.connectTo).toEqual({ port: 'flexible_shaft', shaft: 'spring1' });
    expect(dropMessage(plan, 'torsion1')).toBe('torsion1 placed next to spring1 and connected to it (Undo takes both back).');
  });

  it('places it unwired next to a node that cannot take its port, and says why', () => {
    const plan = planDrop('speed_sensor', { x: 300, y: 0 }, [shaft, flex]);
    expect(plan.onto).toBe('spring1');
    expect(plan.connectTo).toBeUndefined();
    expect(overlap('speed_sensor', plan.at, flex)).toBe(false);
    expect(dropMessage(plan, 'speed1')).toBe(
      'A speed sensor measures a rigid shaft, and spring1 is a flexible shaft: dropped speed1 next to spring1, not connected.',
    );
    const torsion = planDrop('torsion_sensor', { x: 0, y: 0 }, [shaft]);
    expect(dropMessage(torsion, 'torsion1')).toBe(
      'A torsion sensor measures a flexible shaft, and shaft1 is a rigid shaft: dropped torsion1 next to shaft1, not connected.',
    );
    expect(dropMessage(planDrop('ground', { x: 0, y: 300 }, [gear]), 'ground1')).toBe(
      'A ground holds a rigid shaft, and gear1 is a spur gear: dropped ground1 next to gear1, not connected.',
    );
    expect(dropMessage(planDrop('torque_input', { x: 300, y: 0 }, [flex]), 'torque1')).toMatch(
      /^A torque input acts on a rigid shaft, and spring1 is a flexible shaft/,
    );
  });

  it('drops anything else, or onto the empty canvas, where it was dropped', () => {
    expect(planDrop('speed_sensor', { x: 503, y: 497 }, [shaft, flex, gear])).toEqual({ at: { x: 500, y: 500 } });
    expect(planDrop('spur_gear', { x: 3, y: 2 }, [shaft])).toEqual({ at: { x: 0, y: 0 } });
    expect(planDrop('rigid_shaft', { x: 3, y: 2 }, [shaft])).toEqual({ at: { x: 0, y: 0 } });
    expect(dropMessage({ at: { x: 0, y: 0 } }, 'gear1')).toBeNull();
  });

  it('finds a free spot when the places next to the shaft are taken', () => {
    const below = node('speed_sensor', 'speed1', 0, 90);
    const above = node('speed_sensor', 'speed2', 0, -90);
    const spot = spotNextTo('speed_sensor', shaft, [shaft, below, above]);
    for (const other of [shaft, below, above]) expect(overlap('speed_sensor', spot, other)).toBe(false);
    expect(Math.hypot(spot.x, spot.y)).toBeLessThan(200);
    // a crowded neighbourhood: still no overlap
    const crowd = [shaft];
    for (let i = -3; i <= 3; i += 1) for (let j = -3; j <= 3; j += 1) if (i || j) crowd.push(node('ground', `g${i}${j}`, i * 60, j * 50));
    const far = spotNextTo('speed_sensor', shaft, crowd);
    for (const other of crowd) expect(overlap('speed_sensor', far, other)).toBe(false);
  });
});
