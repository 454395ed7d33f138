import { sameEngagement, type GearRow, type ShiftElement } from '../../model/shiftTable';
import type { ShiftTable } from '../../model/types';
import { useEditor } from '../../store/hooks';
import { GearName } from './GearName';
import { GearRowView } from './GearRowView';
import { TableHead } from './TableHead';

/** The document's shift table: a row per gear, each cell a button, Apply and ✕ per row. */
export function GearTable({
  table,
  rows,
  elements,
  inDrawing,
  onApply,
}: {
  table: ShiftTable;
  rows: GearRow[];
  elements: ShiftElement[];
  /** the elements engaged in the drawing */
  inDrawing: string[];
  onApply: (gear: { name: string; engaged: string[] }) => void;
}) {
  const toggle = useEditor((s) => s.toggleShiftElement);
  const removeGear = useEditor((s) => s.removeGear);
  return (
    <div className="gs-shift__scroll">
      <table className="gs-table gs-shift__table" aria-label="Shift table">
        <TableHead elements={elements} last="Apply or delete" />
        <tbody>
          {table.modes.map((gear, index) => {
            const row = rows[index];
            if (!row) return null;
            const current = sameEngagement(gear.engaged, inDrawing);
            return (
              <GearRowView
                key={index}
                row={row}
                elements={elements}
                current={current}
                title={
                  current
                    ? "The drawing's clutches are engaged as in this gear"
                    : 'Click, or Enter, to apply this gear to the drawing and compute its model'
                }
                heading={<GearName table={table} index={index} name={gear.name} />}
                onToggle={(element) => {
                  toggle(index, element);
                }}
                onApply={() => {
                  onApply(gear);
                }}
              >
                <button
                  type="button"
                  className="gs-button gs-button--small"
                  aria-label={`Apply ${gear.name}`}
                  title="Engage these clutches in the drawing (open the others) and compute its model"
                  onClick={() => {
                    onApply(gear);
                  }}
                >
                  Apply
                </button>
                <button
                  type="button"
                  className="gs-icon-button gs-button--danger"
                  aria-label={`Delete gear ${gear.name}`}
                  title={`Delete gear ${gear.name}`}
                  onClick={() => {
                    removeGear(index);
                  }}
                >
                  ✕
                </button>
              </GearRowView>
            );
          })}
        </tbody>
      </table>
    </div>
  );
}
