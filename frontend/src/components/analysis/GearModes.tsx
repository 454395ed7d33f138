// The Analysis tab's "Modes per gear" (docs/dynamics.md): for each gear of the shift table its ratio, the
// shuffle (the lowest oscillating mode), the damper mode and the other oscillating modes, each with the
// flexible shaft that stores most of its strain energy; and the shuffle frequency plotted against the ratio.
import { useMemo } from 'react';
import { gearModesRows, shufflePlot, stateLabels, type GearModeCell } from '../../model/gearModes';
import { useEditor } from '../../store/hooks';
import { Plot } from '../Plot';

/** The labels of a cell's shafts ("half_L + half_R": each by its label). */
function springText(spring: string, labels: Map<string, string>): string {
  return spring
    .split(' + ')
    .map((id) => labels.get(id) ?? id)
    .join(' + ');
}

function Cell({ mode, labels, testId }: { mode: GearModeCell | null; labels: Map<string, string>; testId: string }) {
  if (!mode) {
    return (
      <td className="gs-shift__num" data-testid={testId}>
        —
      </td>
    );
  }
  const where = mode.spring ? `${springText(mode.spring, labels)}: ${mode.share} of the strain energy` : '';
  return (
    <td className="gs-shift__num" data-testid={testId} data-hz={mode.hz} title={`ζ = ${mode.damping}${where ? `; ${where}` : ''}`}>
      {mode.frequency}
    </td>
  );
}

/** The modes per gear of the answer (shown when the document has a shift table). */
export function GearModes({ docName }: { docName: string | undefined }) {
  const answer = useEditor((s) => s.analysis.answer);
  const gears = answer?.gears;
  const rows = useMemo(() => (gears ? gearModesRows(gears) : []), [gears]);
  const plot = useMemo(() => (gears ? shufflePlot(gears) : null), [gears]);
  const labels = useMemo(() => (answer ? stateLabels(answer) : new Map<string, string>()), [answer]);
  if (!gears) return null;
  const damper = gears.find((g) => g.damper !== null)?.damper ?? null;
  return (
    <div className="gs-gear-modes__row">
      <section className="gs-analysis__modes gs-gear-modes" aria-label="Modes per gear" data-testid="gear-modes">
        <div className="gs-plot__bar">
          <span className="gs-plot__title">Modes per gear ({rows.length})</span>
        </div>
        <div className="gs-analysis__scroll">
          <table className="gs-table gs-analysis__table" aria-label="Modes in each gear of the shift table">
            <thead>
              <tr>
                <th scope="col">Gear</th>
                <th scope="col" title="Input speed / output speed of the shift table">
                  Ratio
                </th>
                <th scope="col" title="The lowest oscillating mode: its undamped natural frequency">
                  Shuffle (Hz)
                </th>
                <th scope="col" title="The shuffle's damping ratio −Re λ / |λ|">
                  ζ
                </th>
                <th
                  scope="col"
                  title={
                    damper
                      ? `Of the other modes, the one storing most of its strain energy in ${labels.get(damper) ?? damper}`
                      : 'No flexible shaft next to the shift table’s input: no damper'
                  }
                >
                  Damper mode (Hz)
                </th>
                <th scope="col" title="The other oscillating modes (Hz), each with the flexible shaft storing most of its strain energy">
                  Other modes (Hz)
                </th>
              </tr>
            </thead>
            <tbody>
              {rows.map((r) => (
                <tr key={r.gear} data-testid="gear-modes-row" data-gear={r.gear}>
                  <th scope="row">{r.gear}</th>
                  <td className="gs-shift__num" data-testid="gear-modes-ratio">
                    {r.status ?? r.ratio}
                  </td>
                  <Cell mode={r.shuffle} labels={labels} testId="gear-modes-shuffle" />
                  <td className="gs-shift__num" data-testid="gear-modes-zeta">
                    {r.shuffle?.damping ?? '—'}
                  </td>
                  <Cell mode={r.damper} labels={labels} testId="gear-modes-damper" />
                  <td data-testid="gear-modes-others">
                    {r.others.length === 0 && r.shuffle === null ? (
                      <span className="gs-hint">nothing oscillates</span>
                    ) : (
                      r.others.map((m, i) => (
                        <span
                          key={i}
                          className="gs-gear-modes__mode"
                          title={`ζ = ${m.damping}${m.spring ? `; ${springText(m.spring, labels)}: ${m.share} of the strain energy` : ''}`}
                        >
                          {m.frequency}
                          {m.spring ? <span className="gs-gear-modes__spring"> {m.spring}</span> : null}
                        </span>
                      ))
                    )}
                  </td>
                </tr>
              ))}
            </tbody>
          </table>
        </div>
        <p className="gs-hint">
          The shuffle is the lowest oscillating mode of each gear (the engine and gearbox against the vehicle); it falls
          as the ratio rises. Hover a frequency for its damping and where it stores its strain energy.
        </p>
      </section>
      {plot ? <Plot spec={plot} docName={docName} /> : null}
    </div>
  );
}
