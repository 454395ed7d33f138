import { useMemo, type KeyboardEvent } from 'react';
import { MODE_PERIOD_S, modeRows } from '../../model/analysis';
import { useEditor } from '../../store/hooks';

/** The modes of the answer; a row click shows (or hides) its shape on the canvas, Animate swings it. */
export function ModeTable({ stale }: { stale: boolean }) {
  const answer = useEditor((s) => s.analysis.answer);
  const view = useEditor((s) => s.analysisView);
  const select = useEditor((s) => s.selectAnalysisMode);
  const setAnimate = useEditor((s) => s.setAnalysisAnimate);
  const rows = useMemo(() => modeRows(answer?.modes ?? []), [answer]);
  const labels = useMemo(() => new Map((answer?.states ?? []).map((s) => [s.id, s.label])), [answer]);
  if (!answer?.modes) return null;
  const onKey = (i: number) => (e: KeyboardEvent<HTMLTableRowElement>) => {
    if (e.key !== 'Enter' && e.key !== ' ') return;
    e.preventDefault();
    select(i);
  };
  const selected = view.selectedMode === null ? undefined : rows[view.selectedMode];
  return (
    <section className="gs-analysis__modes" aria-label="Modes" data-testid="analysis-modes">
      <div className="gs-plot__bar">
        <span className="gs-plot__title">Modes ({rows.length})</span>
        <label className="gs-analysis__animate" title={`Swing the marks on the canvas with Re(shape · e^{iωt}), slowed to a ${String(MODE_PERIOD_S)} s period`}>
          <input
            type="checkbox"
            checked={view.animate}
            disabled={view.selectedMode === null}
            data-testid="mode-animate"
            onChange={(e) => {
              setAnimate(e.target.checked);
            }}
          />{' '}
          Animate
        </label>
      </div>
      <div className="gs-analysis__scroll">
        <table className="gs-table gs-analysis__table" aria-label="Modes of the drivetrain">
          <thead>
            <tr>
              <th scope="col">#</th>
              <th scope="col">Kind</th>
              <th scope="col" title="Undamped natural frequency |λ| / 2π of an oscillating mode (a real mode has none: its τ)">
                f (Hz)
              </th>
              <th scope="col" title="Time constant −1 / Re λ: the time the mode takes to decay to 1/e">
                τ (s)
              </th>
              <th scope="col" title="−Re λ / |λ|">
                ζ
              </th>
              <th scope="col">Dominant shafts</th>
            </tr>
          </thead>
          <tbody>
            {rows.map((r) => {
              const on = view.selectedMode === r.index;
              return (
                <tr
                  key={r.index}
                  className={`gs-analysis__mode${on ? ' gs-analysis__mode--on' : ''}`}
                  tabIndex={0}
                  aria-selected={on}
                  data-testid="analysis-mode"
                  data-kind={r.kind}
                  data-dominant={r.dominant.join(' ')}
                  title={on ? 'Shown on the canvas (click again to hide)' : 'Click, or Enter, to show its shape on the canvas'}
                  onClick={() => {
                    select(r.index);
                  }}
                  onKeyDown={onKey(r.index)}
                >
                  <td className="gs-shift__num">{r.index + 1}</td>
                  <td>
                    <span className={`gs-analysis__kind gs-analysis__kind--${r.kind}`}>{r.kind}</span>
                  </td>
                  <td className="gs-shift__num" title={r.detail} data-col="frequency">
                    {r.frequency}
                  </td>
                  <td className="gs-shift__num" title={r.detail} data-col="time-constant">
                    {r.timeConstant}
                  </td>
                  <td className="gs-shift__num">{r.damping}</td>
                  <td>
                    {r.dominant.map((id) => (
                      <span key={id} className="gs-analysis__shaft" title={labels.get(id) ?? id}>
                        {id}
                      </span>
                    ))}
                  </td>
                </tr>
              );
            })}
          </tbody>
        </table>
      </div>
      <p className="gs-hint" data-testid="mode-shown">
        {stale
          ? 'The drawing changed since this analysis: its modes are not drawn on it (press Analyze).'
          : selected
            ? `Mode ${String(selected.index + 1)} (${selected.kind}, ${selected.summary}) on the canvas: each shaft's halo and bar show |shape|${view.animate ? ', swinging with its phase' : ''}.`
            : 'Select a mode to see its shape on the canvas.'}
      </p>
    </section>
  );
}
