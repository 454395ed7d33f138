import { describe, expect, it } from 'vitest';
import { flowEnds, flowOrder } from './flow';
import { example } from './testing';
import type { DraftComponent, DraftDocument } from './types';

describe('the power flow', () => {
  it('finds where the power enters and leaves', () => {
    // the shift table's input and output
    expect(flowEnds(example('ten_speed_automatic'))).toEqual({ input: 'input', outputs: new Set(['output']) });
    // a gearbox in a drivetrain: the engine upstream of the table's input, the vehicle beyond its output
    for (const name of ['eight_speed_drivetrain', 'ten_speed_drivetrain']) {
      expect(example(name).shift_table?.input).toBe('input');
      expect(flowEnds(example(name))).toEqual({ input: 'engine', outputs: new Set(['vehicle']) });
    }
    // (its table starts at the engine: the table's ends)
    expect(flowEnds(example('ths_ii_drivetrain'))).toEqual({ input: 'engine', outputs: new Set(['output']) });
    // without one: the first torque input's shaft, and the farthest shafts with a sensor or torque input
    expect(flowEnds(example('paper_fig3'))).toEqual({ input: 'w1', outputs: new Set(['w4', 'w5']) });
    // a chain: the torque input's shaft to the sensor's, four connectors on
    const chain: DraftDocument = {
      schema_version: 1,
      components: [
        ...[1, 2, 3, 4, 5].map((i): DraftComponent => ({ id: `s${String(i)}`, type: 'rigid_shaft', inertia: 1, damping: 0 })),
        ...[1, 2, 3, 4].map(
          (i): DraftComponent => ({ id: `k${String(i)}`, type: 'flexible_shaft', ports: { a: `s${String(i)}`, b: `s${String(i + 1)}` }, stiffness: 1, damping: 0 }),
        ),
        { id: 'n', type: 'speed_sensor', ports: { shaft: 's5' } },
        { id: 'n1', type: 'speed_sensor', ports: { shaft: 's3' } },
        { id: 'T', type: 'torque_input', ports: { shaft: 's1' } },
      ],
    };
    expect(flowEnds(chain)).toEqual({ input: 's1', outputs: new Set(['s5']) });
    expect(flowOrder(chain)).toEqual(['s1', 's2', 's3', 's4', 's5']);
    const bare: DraftDocument = { schema_version: 1, components: [{ id: 'a', type: 'rigid_shaft', inertia: 1, damping: 0 }] };
    expect(flowEnds(bare)).toEqual({ input: undefined, outputs: new Set() });
  });
});
