// Modes per gear (docs/dynamics.md, "Modes per gear"): the `gears` part of POST /api/v1/analysis as the
// rows of the Analysis tab's table (gear, ratio, shuffle, damper mode, the other modes) and as the plot of
// the shuffle (and damper-mode) frequency against the ratio of the forward gears. Pure: no React, no uPlot.
import { colour, formatNumber, type PlotSpec } from './analysis';
import type { AnalysisAnswer, GearModeOut, GearModesOut } from './types';

/** One mode of a cell: its frequency and damping ratio as text, the spring that stores most of its energy. */
export interface GearModeCell {
  frequency: string;
  damping: string;
  /** the flexible shaft(s) storing the largest share of the mode's strain energy (null: none twists) */
  spring: string | null;
  /** that share (summed over tied shafts), as "97 %" (empty without one) */
  share: string;
  /** frequency_hz, for sorting and tests */
  hz: number;
}

export interface GearModesRow {
  gear: string;
  ratio: string;
  /** the gear's status when it is not a gear of one ratio ("power split" for multi_dof, "neutral", ...) */
  status: string | null;
  shuffle: GearModeCell | null;
  damper: GearModeCell | null;
  /** the other oscillating modes, lowest first */
  others: GearModeCell[];
  /** modes that do not oscillate (real, rigid) */
  still: number;
}

const STATUS_TEXT: Record<GearModesOut['status'], string | null> = {
  gear: null,
  multi_dof: 'power split',
  neutral: 'neutral',
  locked: 'locked',
};

function percent(share: number): string {
  return `${String(Math.round(share * 100))} %`;
}

/** Shares within this fraction of the largest name their shafts together (the two half shafts of an axle). */
export const SPRING_TIE = 0.9;

/**
 * A mode as a cell: its frequency (3 digits), damping ratio, and where it stores its strain energy: the shaft of
 * the largest share, with those of nearly as large shares ("half_L + half_R", their shares summed).
 */
export function modeCell(m: GearModeOut): GearModeCell {
  const top = m.strain_energy[0];
  const tied = top ? m.strain_energy.filter((e) => e.share >= SPRING_TIE * top.share) : [];
  return {
    frequency: formatNumber(m.frequency_hz, 3),
    damping: m.damping_ratio === null ? '—' : formatNumber(m.damping_ratio, 2),
    spring: tied.length > 0 ? tied.map((e) => e.shaft).join(' + ') : m.spring,
    share: tied.length > 0 ? percent(tied.reduce((sum, e) => sum + e.share, 0)) : '',
    hz: m.frequency_hz,
  };
}

/** The table's rows, in the order of the shift table. */
export function gearModesRows(gears: readonly GearModesOut[]): GearModesRow[] {
  return gears.map((g) => {
    const pick = (i: number | null) => (i === null ? undefined : g.modes[i]);
    const shuffle = pick(g.shuffle);
    const damper = pick(g.damper_mode);
    return {
      gear: g.gear,
      ratio: g.ratio === null ? '—' : g.ratio.toFixed(3),
      status: STATUS_TEXT[g.status],
      shuffle: shuffle ? modeCell(shuffle) : null,
      damper: damper ? modeCell(damper) : null,
      others: g.modes.filter((_, i) => i !== g.shuffle && i !== g.damper_mode).map(modeCell),
      still: g.real_modes + g.rigid_modes,
    };
  });
}

/** Markers closer than this share of the ratio axis to the last one kept are left out (their labels would overlap). */
export const MARKER_SPACING = 0.035;

/** A marker per forward gear at its ratio, named by the gear, from the top gear up, crowded ones left out. */
function gearMarkers(forward: readonly GearModesOut[]): { x: number; label: string }[] {
  const ratios = forward.map((g) => g.ratio ?? 0);
  const span = Math.max(...ratios) - Math.min(...ratios);
  const out: { x: number; label: string }[] = [];
  for (const g of forward) {
    const x = g.ratio ?? 0;
    const last = out[out.length - 1];
    if (last === undefined || x - last.x >= MARKER_SPACING * span) out.push({ x, label: g.gear });
  }
  return out;
}

/**
 * The shuffle frequency (and the damper mode's) against the ratio of the forward gears (status gear, ratio
 * above 0), by ratio; null when fewer than two forward gears oscillate (nothing to draw a line through).
 */
export function shufflePlot(gears: readonly GearModesOut[]): PlotSpec | null {
  const forward = gears
    .filter((g) => g.status === 'gear' && g.ratio !== null && g.ratio > 0 && g.shuffle !== null)
    .sort((a, b) => (a.ratio ?? 0) - (b.ratio ?? 0));
  if (forward.length < 2) return null;
  const hz = (g: GearModesOut, i: number | null) => (i === null ? null : (g.modes[i]?.frequency_hz ?? null));
  const damper = forward.map((g) => hz(g, g.damper_mode));
  const series = [{ label: 'shuffle', unit: 'Hz', stroke: colour(0) }];
  const y = [forward.map((g) => hz(g, g.shuffle))];
  if (damper.some((v) => v !== null)) {
    series.push({ label: 'damper mode', unit: 'Hz', stroke: colour(1) });
    y.push(damper);
  }
  return {
    id: 'shuffle-by-ratio',
    title: 'Shuffle and damper mode by gear',
    xLabel: 'Ratio',
    xUnit: '',
    logX: false,
    yLabel: 'Frequency',
    yUnit: 'Hz',
    x: forward.map((g) => g.ratio ?? 0),
    series,
    y,
    markers: gearMarkers(forward),
    points: true,
  };
}

/** The labels of the answer's states (flexible shafts among them), for the springs' titles. */
export function stateLabels(answer: Pick<AnalysisAnswer, 'states'>): Map<string, string> {
  return new Map(answer.states.map((s) => [s.id, s.label ?? s.id]));
}
