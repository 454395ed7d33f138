import { sameEngagement, type GearRow, type ShiftElement } from '../../model/shiftTable';
import type { ShiftTable } from '../../model/types';
import { useEditor } from '../../store/hooks';
import { GearName } from './GearName';
import { GearRowView } from './GearRowView';
import { TableHead } from './TableHead';

/**
 * The document's shift table: a row per gear, Apply per row. In edit mode ("Edit table") each cell is a
 * button that engages or opens its element, the names are fields and each row has its ✕; otherwise the
 * cells are dots and a click anywhere on a row applies it.
 */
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
  const editing = useEditor((s) => s.shiftTableEditing);
  return (
    <div className="gs-shift__scroll">
      <table
        className={`gs-table gs-shift__table${editing ? ' gs-shift__table--editing' : ''}`}
        aria-label="Shift table"
        data-editing={editing ? 'true' : 'false'}
      >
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
                    : editing
                      ? 'Click (beside the cells), or Enter, to apply this gear to the drawing and compute its model'
                      : 'Click, or Enter, to apply this gear to the drawing and compute its model'
                }
                heading={editing ? <GearName table={table} index={index} name={gear.name} /> : <span className="gs-shift__gear">{gear.name}</span>}
                {...(editing
                  ? {
                      onToggle: (element: string) => {
                        toggle(index, element);
                      },
                    }
                  : { dotHint: ' (Edit table to change it)' })}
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
                {editing ? (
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
                ) : null}
              </GearRowView>
            );
          })}
        </tbody>
      </table>
    </div>
  );
}
