import { describe, expect, it } from 'vitest';
import { fakeGearModes } from '../store/testing';
import { analysisRequest, DEFAULT_ANALYSIS_OPTIONS, wantsGearModes } from './analysis';
import { gearModesRows, modeCell, shufflePlot } from './gearModes';
import { example } from './testing';
import type { GearModeOut, GearModesOut } from './types';

function mode(hz: number, spring: string | null, share = 0.9): GearModeOut {
  return {
    eigenvalue: { re: -0.1, im: 2 * Math.PI * hz },
    frequency_hz: hz,
    damped_frequency_hz: hz,
    damping_ratio: 0.0123,
    dominant: [],
    spring,
    strain_energy: spring === null ? [] : [{ shaft: spring, share }],
  };
}

function gear(name: string, ratio: number | null, modes: GearModeOut[], shuffle: number | null, damper: number | null): GearModesOut {
  return {
    gear: name,
    engaged: [],
    status: ratio === null ? 'multi_dof' : 'gear',
    ratio,
    ratio_exact: null,
    modes,
    real_modes: 1,
    rigid_modes: 0,
    shuffle,
    damper: 'damper',
    damper_mode: damper,
  };
}

// Three gears as the 8-speed drivetrain answers them (1st, 8th, reverse), in the table's order.
const GEARS = [
  gear('1', 4.6957, [mode(2.576, 'half_L', 0.43), mode(18.69, 'damper', 0.97), mode(151, 'half_L', 0.5)], 0, 1),
  gear('8', 0.6667, [mode(8.919, 'damper', 0.53), mode(17.54, 'damper', 0.47), mode(159.2, 'prop_shaft')], 0, 1),
  gear('R', -3.2968, [mode(3.326, 'half_L'), mode(18.79, 'damper')], 0, 1),
];

describe('modes per gear', () => {
  it('is asked for when the shift table has gears', () => {
    const eight = example('eight_speed_drivetrain');
    expect(wantsGearModes(eight)).toBe(true);
    expect(analysisRequest(eight, DEFAULT_ANALYSIS_OPTIONS).gears).toEqual({});
    const paper = example('paper_fig3');
    expect(wantsGearModes(paper)).toBe(false);
    expect(analysisRequest(paper, DEFAULT_ANALYSIS_OPTIONS).gears).toBeNull();
    expect(wantsGearModes({ shift_table: { modes: [] } })).toBe(false);
  });

  it('rows: ratio, shuffle, damper mode and the others, each with its spring', () => {
    const rows = gearModesRows(GEARS);
    expect(rows.map((r) => r.gear)).toEqual(['1', '8', 'R']);
    const [first, top, reverse] = rows;
    expect(first?.ratio).toBe('4.696');
    expect(first?.status).toBeNull();
    expect(first?.shuffle).toEqual({ frequency: '2.58', damping: '0.012', spring: 'half_L', share: '43 %', hz: 2.576 });
    expect(first?.damper?.frequency).toBe('18.7');
    expect(first?.damper?.spring).toBe('damper');
    expect(first?.others.map((m) => m.frequency)).toEqual(['151']);
    // the two half shafts share the shuffle's and the differential mode's strain energy: both named, summed
    const axle = modeCell({
      ...mode(151, 'half_L'),
      strain_energy: [
        { shaft: 'half_L', share: 0.435 },
        { shaft: 'half_R', share: 0.435 },
        { shaft: 'prop_shaft', share: 0.1 },
      ],
    });
    expect([axle.spring, axle.share]).toEqual(['half_L + half_R', '87 %']);
    expect(top?.shuffle?.spring).toBe('damper');
    expect(top?.others.map((m) => m.spring)).toEqual(['prop_shaft']);
    expect(reverse?.ratio).toBe('-3.297');
    expect(reverse?.others).toEqual([]);
    expect(first?.still).toBe(1);
  });

  it('a power split has no ratio; a gear without oscillation no shuffle', () => {
    const [split, rigid] = gearModesRows([
      gear('Power split', null, [mode(10.7, 'half_L'), mode(21, 'damper')], 0, 1),
      gear('1', 4.7, [], null, null),
    ]);
    expect(split?.ratio).toBe('—');
    expect(split?.status).toBe('power split');
    expect(rigid?.shuffle).toBeNull();
    expect(rigid?.damper).toBeNull();
    expect(modeCell({ ...mode(1, null), damping_ratio: null }).damping).toBe('—');
  });

  it('the plot: forward gears by ratio, the shuffle and the damper mode, the gears marked', () => {
    const plot = shufflePlot(GEARS);
    expect(plot).not.toBeNull();
    expect(plot?.x).toEqual([0.6667, 4.6957]); // reverse left out, ascending ratio for uPlot
    expect(plot?.series.map((s) => s.label)).toEqual(['shuffle', 'damper mode']);
    expect(plot?.y).toEqual([
      [8.919, 2.576],
      [17.54, 18.69],
    ]);
    expect(plot?.markers).toEqual([
      { x: 0.6667, label: '8' },
      { x: 4.6957, label: '1' },
    ]);
    expect(plot?.points).toBe(true);
    // the 10-speed's 9th (0.689) is too close to its 10th (0.636) on an axis to 4.7 for both labels
    const ten = [0.636, 0.689, 0.854, 4.696].map((r, i) => gear(String(10 - i), r, [mode(9 - i, null)], 0, null));
    expect(shufflePlot(ten)?.markers.map((m) => m.label)).toEqual(['10', '8', '7']);
    // one forward gear, or none oscillating: nothing to plot
    expect(shufflePlot(GEARS.slice(0, 1))).toBeNull();
    expect(shufflePlot([gear('1', 4.7, [], null, null), gear('2', 3.1, [], null, null)])).toBeNull();
    // without a damper mode: the shuffle only
    const plain = shufflePlot(GEARS.map((g) => ({ ...g, damper_mode: null, damper: null })));
    expect(plain?.series.map((s) => s.label)).toEqual(['shuffle']);
  });

  it('the fake answer of the tests has a row per gear of the table', () => {
    const rows = gearModesRows(fakeGearModes(example('eight_speed_drivetrain')));
    expect(rows.map((r) => r.gear)).toEqual(['1', '2', '3', '4', '5', '6', '7', '8', 'R']);
    expect(rows[0]?.shuffle?.spring).toBe('damper');
  });
});
