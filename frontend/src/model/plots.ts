// What the plots say besides their data (issue 18): which curves coincide (drawn over each other,
// one would hide the other: marked in the legend and dashed), and the unit of a frequency
// response's magnitude (dB of which ratio). Pure: Plot.tsx and model/analysis.ts use them.

/** The unit of a model signal by its kind: inputs (a torque, a slipping clutch's torque) and sensors. */
export const SIGNAL_UNIT: Readonly<Record<string, string>> = {
  torque: 'N·m',
  clutch: 'N·m',
  speed: 'rad/s',
  torsion: 'rad',
};

/** A unit as a factor of a ratio: compound units in parentheses ("(rad/s)", "(N·m)", "rad"). */
function factor(unit: string): string {
  return /[/·\s*]/.test(unit) ? `(${unit})` : unit;
}

/**
 * The unit of output / input: "(rad/s)/(N·m)", "rad/(N·m)"; "1" when both are the same unit
 * (dimensionless); "" when either is unknown.
 */
export function ratioUnit(output: string, input: string): string {
  if (!output || !input) return '';
  if (output === input) return '1';
  return `${factor(output)}/${factor(input)}`;
}

/** The magnitude's unit: dB re 1 of the ratio's unit ("dB re 1 (rad/s)/(N·m)"); plain "dB" when it is unknown. */
export function magnitudeUnit(ratio: string): string {
  if (!ratio) return 'dB';
  return ratio === '1' ? 'dB re 1' : `dB re 1 ${ratio}`;
}

/** The unit of each frequency-response pair's ratio, from the kinds of its input and output. */
export function pairRatioUnits(
  pairs: readonly { input: string; output: string }[],
  signals: { inputs: readonly { id: string; kind: string }[]; outputs: readonly { id: string; kind: string }[] },
): string[] {
  const unitOf = (list: readonly { id: string; kind: string }[], id: string) => {
    const kind = list.find((s) => s.id === id)?.kind;
    return kind === undefined ? '' : (SIGNAL_UNIT[kind] ?? '');
  };
  return pairs.map((p) => ratioUnit(unitOf(signals.outputs, p.output), unitOf(signals.inputs, p.input)));
}

export interface CoincidenceTolerance {
  /** a fraction of the plot's range of values (all its series): 1e-3 is a quarter pixel on a 220 px plot */
  relative?: number;
  /** at least this much (the unit of the values) */
  absolute?: number;
}

/**
 * For each series, the index of the earlier series it coincides with (null: none): both have a value
 * at the same points (gaps alike), at least one, and they differ by at most the tolerance at every
 * point. A group of coinciding series all point to its first member.
 */
export function coincidingSeries(
  ys: readonly (readonly (number | null | undefined)[])[],
  tolerance: CoincidenceTolerance = {},
): (number | null)[] {
  const relative = tolerance.relative ?? 1e-3;
  const absolute = tolerance.absolute ?? 1e-9;
  let lo = Infinity;
  let hi = -Infinity;
  for (const y of ys) {
    for (const v of y) {
      if (typeof v === 'number' && Number.isFinite(v)) {
        lo = Math.min(lo, v);
        hi = Math.max(hi, v);
      }
    }
  }
  const tol = Math.max(absolute, relative * (hi > lo ? hi - lo : Math.abs(hi)));
  const finite = (v: number | null | undefined): v is number => typeof v === 'number' && Number.isFinite(v);
  const same = (a: readonly (number | null | undefined)[], b: readonly (number | null | undefined)[]) => {
    if (a.length !== b.length) return false;
    let points = 0;
    for (let k = 0; k < a.length; k++) {
      const x = a[k];
      const y = b[k];
      if (finite(x) !== finite(y)) return false;
      if (!finite(x) || !finite(y)) continue;
      if (Math.abs(x - y) > tol) return false;
      points += 1;
    }
    return points > 0;
  };
  const out: (number | null)[] = [];
  ys.forEach((y, i) => {
    let first: number | null = null;
    for (let j = 0; j < i && first === null; j++) {
      const other = ys[j];
      if (out[j] === null && other !== undefined && same(other, y)) first = j;
    }
    out.push(first);
  });
  return out;
}

/** The dash of the n-th curve (1, 2, ...) drawn over an earlier one it coincides with: both stay visible. */
export const COINCIDING_DASHES: readonly (readonly number[])[] = [
  [8, 8],
  [3, 13],
  [1.5, 6],
];

export function coincidingDash(n: number): number[] {
  return [...(COINCIDING_DASHES[(Math.max(1, n) - 1) % COINCIDING_DASHES.length] ?? [8, 8])];
}

/** A series as the legend and the canvas show it: its legend text and its dash (none: solid). */
export interface SeriesLook {
  legend: string;
  dash: number[] | null;
}

/**
 * The legend text and dash of each series: one that coincides with an earlier series says so
 * ("T_engine → n_wheel_R = T_engine → n_wheel_L") and is dashed, each further one of the group in
 * another dash, so that every curve of the group shows through the others.
 */
export function seriesLooks(
  series: readonly { label: string; legend?: string }[],
  ys: readonly (readonly (number | null | undefined)[])[],
  tolerance?: CoincidenceTolerance,
): SeriesLook[] {
  const coincide = coincidingSeries(ys, tolerance);
  const rank = new Map<number, number>();
  return series.map((s, i) => {
    const text = s.legend ?? s.label;
    const first = coincide[i] ?? null;
    if (first === null) return { legend: text, dash: null };
    const n = (rank.get(first) ?? 0) + 1;
    rank.set(first, n);
    return { legend: `${text} = ${series[first]?.label ?? ''}`, dash: coincidingDash(n) };
  });
}
