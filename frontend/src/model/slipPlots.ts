// The plots and figures of a shift with its slip phase (the answer's `shift.slip`, docs/dynamics.md):
// the torques (output torque, clutch torque, engine torque), the speeds (engine, slip), the energy the
// element dissipates, and a table of the figures an engineer judges a shift by.
import { colour, formatNumber, type PlotSpec } from './analysis';
import type { ShiftSimulation, SlipResult } from './types';

function markers(slip: SlipResult): PlotSpec['markers'] {
  const out = [{ x: slip.start, label: `shift ${slip.from ?? ''} → ${slip.to ?? ''}`.replace(/\s+/g, ' ') }];
  if (slip.lock_time !== null) out.push({ x: slip.lock_time, label: `${slip.oncoming} locks` });
  return out;
}

function base(shift: ShiftSimulation, slip: SlipResult) {
  return { xLabel: 'Time', xUnit: 's', logX: false, x: shift.t, markers: markers(slip) };
}

/** The three plots of a slip-phase shift: torques, speeds, the clutch's energy (empty for an instant shift). */
export function slipPlots(shift: ShiftSimulation): PlotSpec[] {
  const slip = shift.slip;
  if (!slip) return [];
  const inputs = Object.entries(slip.input_torques_nm);
  const torques: PlotSpec = {
    ...base(shift, slip),
    id: 'slip-torques',
    title: `Torques through the shift ${slip.from ?? ''} → ${slip.to ?? ''}`.replace(/\s+/g, ' '),
    yLabel: 'Torque',
    yUnit: 'N·m',
    series: [
      { label: `output torque (${slip.output})`, unit: 'N·m', stroke: colour(0) },
      { label: `clutch torque T_c (${slip.oncoming})`, unit: 'N·m', stroke: colour(1) },
      ...inputs.map(([id], i) => ({ label: id, unit: 'N·m', stroke: colour(2 + i) })),
    ],
    y: [slip.output_torque_nm, slip.clutch_torque_nm, ...inputs.map(([, values]) => values)],
  };
  const speeds: PlotSpec = {
    ...base(shift, slip),
    id: 'slip-speeds',
    title: 'Engine speed and slip speed',
    yLabel: 'Speed',
    yUnit: 'rad/s',
    series: [
      { label: `engine speed (${slip.engine})`, unit: 'rad/s', stroke: colour(0) },
      { label: `slip speed (${slip.oncoming})`, unit: 'rad/s', stroke: colour(3) },
    ],
    y: [slip.engine_speed_rad_s, slip.slip_speed_rad_s],
  };
  const energy: PlotSpec = {
    ...base(shift, slip),
    id: 'slip-energy',
    title: `Energy dissipated in ${slip.oncoming}`,
    yLabel: 'Energy',
    yUnit: 'J',
    series: [{ label: `dissipated (${slip.oncoming})`, unit: 'J', stroke: colour(4) }],
    y: [slip.clutch_energy_j],
  };
  return [torques, speeds, energy];
}

/** One line of the shift's figures. */
export interface SlipFigure {
  id: string;
  label: string;
  value: string;
  /** what it is, for the cell's title */
  detail: string;
}

/** The figures of a slip-phase shift: lock, energy, the output torque's hole and jerk, the energy balance. */
export function slipFigures(slip: SlipResult): SlipFigure[] {
  const nm = (v: number | null) => (v === null ? '—' : `${formatNumber(v)} N·m`);
  const torque = slip.output_torque;
  const balance = slip.energy_balance;
  return [
    {
      id: 'elements',
      label: 'Elements',
      value: `+${slip.oncoming}${slip.offgoing ? ` −${slip.offgoing}` : ''}`,
      detail: 'the on-coming element slips and locks; the off-going one releases at the start',
    },
    {
      id: 'time-to-lock',
      label: 'Time to lock',
      value: slip.time_to_lock === null ? 'not locked' : `${formatNumber(slip.time_to_lock)} s`,
      detail:
        slip.lock_time === null
          ? 'the slip speed did not reach zero before the end'
          : `from the start at ${formatNumber(slip.start)} s to the lock at ${formatNumber(slip.lock_time)} s (found between samples)`,
    },
    {
      id: 'dissipated',
      label: 'Energy dissipated',
      value: `${formatNumber(slip.dissipated_energy_j)} J`,
      detail: `the integral of T_c |slip speed| in ${slip.oncoming}`,
    },
    {
      id: 'torque-before',
      label: 'Output torque before',
      value: nm(torque.before_nm),
      detail: `${slip.output} just before the shift starts`,
    },
    {
      id: 'torque-hole',
      label: 'Output torque, least',
      value: nm(torque.min_nm),
      detail: 'the least from the start on: the torque hole',
    },
    {
      id: 'torque-most',
      label: 'Output torque, most',
      value: nm(torque.max_nm),
      detail: 'the most from the start on',
    },
    {
      id: 'jerk',
      label: 'Output torque rate, largest',
      value: torque.max_rate_nm_s === null ? '—' : `${formatNumber(torque.max_rate_nm_s)} N·m/s`,
      detail: 'the largest |dT/dt| from the start on: the shift jerk',
    },
    {
      id: 'balance',
      label: 'Energy balance residual',
      value: `${formatNumber(balance.residual_j)} J (${formatNumber(balance.relative_residual, 2)})`,
      detail:
        `initial ${formatNumber(balance.initial_j)} J + work ${formatNumber(Object.values(balance.input_work_j).reduce((a, b) => a + b, 0))} J` +
        ` = final ${formatNumber(balance.final_j)} J + dampers ${formatNumber(balance.damping_j)} J + clutch ${formatNumber(balance.clutch_j)} J` +
        ` + engagement ${formatNumber(balance.engagement_j)} J + residual`,
    },
  ];
}
