import type { GearRow } from '../../model/shiftTable';

/** The cells of the analysis of a row: DOF, ratio, step (the table only) and status. */
export function Figures({ row, step = true }: { row: GearRow; step?: boolean }) {
  const warnings = row.result?.warnings ?? [];
  return (
    <>
      <td className="gs-shift__num">{row.dof}</td>
      <td className="gs-shift__num" title={row.ratio.title || undefined} data-col="ratio">
        {row.ratio.text}
      </td>
      {step ? (
        <td className="gs-shift__num" title={row.step.title || undefined} data-col="step">
          {row.step.text}
        </td>
      ) : null}
      <td
        className={`gs-shift__status${row.result ? ` gs-shift__status--${row.result.status}` : ''}`}
        title={[row.status.title, ...warnings.map((w) => w.message)].filter(Boolean).join('\n') || undefined}
        data-col="status"
      >
        {row.status.text}
        {warnings.length > 0 ? <span className="gs-severity gs-severity--warning"> ⚠</span> : null}
      </td>
    </>
  );
}
