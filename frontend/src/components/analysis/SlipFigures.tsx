import { slipFigures } from '../../model/slipPlots';
import { useEditor } from '../../store/hooks';

/** The figures of a shift with its slip phase: time to lock, energy dissipated, the output torque's hole and jerk. */
export function SlipFigures() {
  const slip = useEditor((s) => s.analysis.answer?.shift?.slip);
  if (!slip) return null;
  return (
    <section className="gs-analysis__events" aria-label="Slip-phase shift" data-testid="slip-figures">
      <div className="gs-plot__bar">
        <span className="gs-plot__title">
          Shift {slip.from ?? ''} → {slip.to ?? ''} with its slip phase
        </span>
      </div>
      <table className="gs-table gs-analysis__table" aria-label="Slip-phase shift figures">
        <tbody>
          {slipFigures(slip).map((f) => (
            <tr key={f.id} data-testid={`slip-figure-${f.id}`}>
              <th scope="row">{f.label}</th>
              <td className="gs-shift__num" title={f.detail}>
                {f.value}
              </td>
            </tr>
          ))}
        </tbody>
      </table>
    </section>
  );
}
