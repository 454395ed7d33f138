import { sameEngagement, type FoundRow, type ShiftElement } from '../../model/shiftTable';
import { useEditor } from '../../store/hooks';
import { GearRowView } from './GearRowView';
import { TableHead } from './TableHead';

/** "Find all gears": every combination of engaged elements, gears first, each with Keep and Apply. */
export function FoundGears({
  rows,
  elements,
  inDrawing,
  onApply,
}: {
  rows: FoundRow[];
  elements: ShiftElement[];
  /** the elements engaged in the drawing */
  inDrawing: string[];
  onApply: (gear: { name: string; engaged: string[] }) => void;
}) {
  const keep = useEditor((s) => s.keepGears);
  const newGears = rows.filter((r) => r.result?.status === 'gear' && r.inTable === undefined);
  return (
    <section className="gs-shift__found" aria-label="All gears found" data-testid="found-gears">
      <h3 className="gs-shift__title">
        Every combination ({rows.length}): {rows.filter((r) => r.result?.status === 'gear').length} gears
        <button
          type="button"
          className="gs-button gs-button--small"
          disabled={newGears.length === 0}
          onClick={() => {
            keep(newGears);
          }}
          title="Add every gear found that the table does not have yet, 1st gear first"
        >
          {newGears.length === 0
            ? 'Every gear is in the table'
            : `Keep the ${String(newGears.length)} new gear${newGears.length === 1 ? '' : 's'}`}
        </button>
      </h3>
      <div className="gs-shift__scroll">
        <table className="gs-table gs-shift__table" aria-label="Gears found">
          <TableHead elements={elements} last="Keep or apply" step={false} />
          <tbody>
            {rows.map((row) => (
              <GearRowView
                key={row.engaged.join(' ') || '-'}
                row={row}
                elements={elements}
                current={sameEngagement(row.engaged, inDrawing)}
                other={row.result?.status !== 'gear'}
                title="Click, or Enter, to apply this gear to the drawing and compute its model"
                step={false}
                onApply={() => {
                  onApply(row);
                }}
              >
                {row.inTable !== undefined ? (
                  <span className="gs-hint">in the table as {row.inTable}</span>
                ) : (
                  <button
                    type="button"
                    className="gs-button gs-button--small"
                    aria-label={`Keep ${row.name}`}
                    title="Add this gear to the shift table"
                    onClick={() => {
                      keep([row]);
                    }}
                  >
                    Keep
                  </button>
                )}
                <button
                  type="button"
                  className="gs-button gs-button--small"
                  aria-label={`Apply ${row.name}`}
                  onClick={() => {
                    onApply(row);
                  }}
                >
                  Apply
                </button>
              </GearRowView>
            ))}
          </tbody>
        </table>
      </div>
    </section>
  );
}
