import { gearDetails, statusText } from '../../model/shiftTable';
import type { GearResult } from '../../model/types';

/** Speeds, slips and torques of the gear the drawing is in (as the analysis found them). */
export function GearDetails({ name, result, input }: { name: string; result: GearResult; input: string }) {
  const details = gearDetails(result, input);
  const list = (title: string, lines: { id: string; text: string; title: string }[], testId: string) =>
    lines.length > 0 ? (
      <div className="gs-shift__detail" data-testid={testId}>
        <h4 className="gs-shift__detail-title">{title}</h4>
        <ul>
          {lines.map((l) => (
            <li key={l.id} title={l.title}>
              {l.text}
            </li>
          ))}
        </ul>
      </div>
    ) : null;
  const perSpeed = result.speeds?.coordinates.length === 1;
  return (
    <section className="gs-shift__details" aria-label={`Gear ${name} in detail`} data-testid="gear-details">
      <h3 className="gs-shift__title">
        Gear {name} (the drawing's engagement): {statusText(result)}
      </h3>
      <div className="gs-shift__detail-grid">
        {list(perSpeed ? `Speeds per unit ${input} speed` : 'Speeds (the lever relation)', details.speeds, 'gear-speeds')}
        {list(`Slip of the open elements per unit ${input} speed`, details.slips, 'gear-slips')}
        {list(`Torques per unit ${input} torque (lossless)`, details.torques, 'gear-torques')}
      </div>
    </section>
  );
}
