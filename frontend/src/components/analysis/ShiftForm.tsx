import { useMemo } from 'react';
import { torqueInputs, type ShiftOptions, type ShiftRow } from '../../model/analysis';
import { useEditor } from '../../store/hooks';
import { NumberField } from './NumberField';

/** The shift to simulate: its rows (from a time on, a mode of the shift table), its end, its inputs. */
export function ShiftForm({ shift, onShift }: { shift: ShiftOptions; onShift: (s: ShiftOptions) => void }) {
  const present = useEditor((s) => s.history.present);
  const table = present.shift_table;
  const modes = table?.modes ?? [];
  const inputs = useMemo(() => torqueInputs(present.components), [present]);
  const setRow = (i: number, row: Partial<ShiftRow>) => {
    onShift({ ...shift, rows: shift.rows.map((r, j) => (j === i ? { ...r, ...row } : r)) });
  };
  return (
    <div className="gs-analysis__shift" data-testid="analysis-shift-form">
      <table className="gs-table gs-analysis__rows" aria-label="Shift sequence">
        <thead>
          <tr>
            <th scope="col">From (s)</th>
            <th scope="col">Gear</th>
            <th scope="col">
              <span className="gs-visually-hidden">Delete</span>
            </th>
          </tr>
        </thead>
        <tbody>
          {shift.rows.map((row, i) => (
            <tr key={i}>
              <td>
                <NumberField
                  label={`Time of row ${String(i + 1)}`}
                  value={row.time}
                  min={0}
                  onValue={(v) => {
                    setRow(i, { time: v });
                  }}
                  testId={`shift-row-time-${String(i)}`}
                />
              </td>
              <td>
                <select
                  className="gs-select"
                  aria-label={`Gear of row ${String(i + 1)}`}
                  value={row.mode ?? ''}
                  data-testid={`shift-row-mode-${String(i)}`}
                  onChange={(e) => {
                    setRow(i, { mode: e.target.value === '' ? null : e.target.value });
                  }}
                >
                  <option value="">the drawing's clutches</option>
                  {row.mode !== null && !modes.some((m) => m.name === row.mode) ? (
                    <option value={row.mode}>{row.mode} (not in the shift table)</option>
                  ) : null}
                  {modes.map((m) => (
                    <option key={m.name} value={m.name}>
                      {m.name}
                    </option>
                  ))}
                </select>
              </td>
              <td>
                <button
                  type="button"
                  className="gs-icon-button gs-button--danger"
                  aria-label={`Delete row ${String(i + 1)}`}
                  title="Delete this row"
                  disabled={shift.rows.length <= 1}
                  onClick={() => {
                    onShift({ ...shift, rows: shift.rows.filter((_, j) => j !== i) });
                  }}
                >
                  ✕
                </button>
              </td>
            </tr>
          ))}
        </tbody>
      </table>
      <div className="gs-analysis__fields">
        <button
          type="button"
          className="gs-button gs-button--small"
          onClick={() => {
            const last = shift.rows[shift.rows.length - 1];
            const time = last ? Number((last.time + 0.5).toFixed(6)) : 0;
            const index = last?.mode ? modes.findIndex((m) => m.name === last.mode) : -1;
            const mode = modes[index + 1]?.name ?? last?.mode ?? null;
            onShift({ ...shift, rows: [...shift.rows, { time, mode }], tEnd: Math.max(shift.tEnd, time + 0.5) });
          }}
        >
          Add row
        </button>
        <NumberField
          label="End"
          unit="s"
          value={shift.tEnd}
          min={0}
          onValue={(v) => {
            onShift({ ...shift, tEnd: v });
          }}
          testId="shift-t-end"
        />
        {table?.input ? (
          <NumberField
            label={`Initial speed of ${table.input}`}
            unit="rad/s"
            value={shift.initialSpeed}
            onValue={(v) => {
              onShift({ ...shift, initialSpeed: v });
            }}
          />
        ) : null}
        {inputs.map((c) => (
          <NumberField
            key={c.id}
            label={`${c.id} (constant)`}
            unit="N·m"
            value={shift.inputs[c.id] ?? 0}
            onValue={(v) => {
              onShift({ ...shift, inputs: { ...shift.inputs, [c.id]: v } });
            }}
          />
        ))}
      </div>
    </div>
  );
}
