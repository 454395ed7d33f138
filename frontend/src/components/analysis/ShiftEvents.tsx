import { eventName, formatEnergy, formatNumber } from '../../model/analysis';
import { useEditor } from '../../store/hooks';

/** The engagements of the simulated shift: when, which elements, the energy lost. */
export function ShiftEvents() {
  const shift = useEditor((s) => s.analysis.answer?.shift);
  if (!shift) return null;
  return (
    <section className="gs-analysis__events" aria-label="Shift events" data-testid="shift-events">
      <div className="gs-plot__bar">
        <span className="gs-plot__title">Shift events ({shift.events.length})</span>
      </div>
      {shift.events.length === 0 ? (
        <p className="gs-hint">No clutch was applied or released during the simulation.</p>
      ) : (
        <table className="gs-table gs-analysis__table" aria-label="Shift events">
          <thead>
            <tr>
              <th scope="col">t (s)</th>
              <th scope="col">Shift</th>
              <th scope="col">Applied / released</th>
              <th scope="col" title="Kinetic energy before minus after">
                Energy lost
              </th>
            </tr>
          </thead>
          <tbody>
            {shift.events.map((e, i) => (
              <tr key={i} data-testid="shift-event">
                <td className="gs-shift__num">{formatNumber(e.time)}</td>
                <td>{eventName(e)}</td>
                <td>
                  {e.applied.length ? `+${e.applied.join(', +')}` : ''}
                  {e.applied.length && e.released.length ? ' ' : ''}
                  {e.released.length ? `−${e.released.join(', −')}` : ''}
                </td>
                <td
                  className="gs-shift__num"
                  data-testid="shift-energy"
                  title={`kinetic energy ${formatEnergy(e.kinetic_energy_before_j)} → ${formatEnergy(e.kinetic_energy_after_j)}`}
                >
                  {formatEnergy(e.energy_lost_j)}
                </td>
              </tr>
            ))}
          </tbody>
        </table>
      )}
    </section>
  );
}
