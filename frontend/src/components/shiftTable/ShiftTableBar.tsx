// The Shift table tab's bar: input and output, the further shafts reported, Edit table (the edit
// mode of the table's cells, names and ✕), Add gear, Analyze, Find all gears, the analysis running
// (with Cancel) and the spread.
import type { Shown } from '../../model/shiftTable';
import type { ShiftTable } from '../../model/types';
import { useEditor } from '../../store/hooks';
import { RequestStatus } from '../request/RequestStatus';

type Shaft = { id: string; label?: string };

const shaftText = (s: Shaft) => (s.label ? `${s.id} — ${s.label}` : s.id);

function EndSelect({ table, end, label, shafts }: { table: ShiftTable | undefined; end: 'input' | 'output'; label: string; shafts: Shaft[] }) {
  const setEnds = useEditor((s) => s.setShiftEnds);
  const value = table?.[end] ?? '';
  const known = value === '' || shafts.some((s) => s.id === value);
  return (
    <label className="gs-shift__end">
      {label}
      <select
        className="gs-select"
        value={value}
        aria-label={`${label} shaft`}
        onChange={(e) => {
          setEnds({ [end]: e.target.value || undefined });
        }}
      >
        <option value="">choose a shaft…</option>
        {known ? null : <option value={value}>{value} (not a rigid shaft)</option>}
        {shafts.map((s) => (
          <option key={s.id} value={s.id}>
            {shaftText(s)}
          </option>
        ))}
      </select>
    </label>
  );
}

/** "Also report": the further shafts whose speeds the analysis reports (the table's `shafts`). */
function AlsoReport({ table, shafts }: { table: ShiftTable | undefined; shafts: Shaft[] }) {
  const toggleShaft = useEditor((s) => s.toggleShiftShaft);
  const reported = table?.shafts ?? [];
  return (
    <details className="gs-shift__shafts" data-testid="shift-shafts">
      <summary title="Further shafts whose speeds the analysis reports with those of input and output (a power split's motor-generators)">
        Also report {reported.length > 0 ? reported.join(', ') : 'no other shaft'}
      </summary>
      <fieldset className="gs-shift__shafts-list">
        <legend className="gs-visually-hidden">Shafts whose speeds the analysis reports</legend>
        {shafts
          .filter((sh) => sh.id !== table?.input && sh.id !== table?.output)
          .map((sh) => (
            <label key={sh.id}>
              <input
                type="checkbox"
                checked={reported.includes(sh.id)}
                onChange={() => {
                  toggleShaft(sh.id);
                }}
              />{' '}
              {shaftText(sh)}
            </label>
          ))}
      </fieldset>
    </details>
  );
}

export function ShiftTableBar({
  table,
  shafts,
  elementCount,
  spread,
}: {
  table: ShiftTable | undefined;
  /** the drawing's rigid shafts */
  shafts: Shaft[];
  /** the number of shift elements (clutches and brakes) */
  elementCount: number;
  /** the table's spread, when the answer is of the present table */
  spread: Shown | null;
}) {
  const analysis = useEditor((s) => s.shiftTableAnalysis);
  const addGear = useEditor((s) => s.addGear);
  const editing = useEditor((s) => s.shiftTableEditing);
  const setEditing = useEditor((s) => s.setShiftTableEditing);
  const analyze = useEditor((s) => s.analyzeShiftTable);
  const cancel = useEditor((s) => s.cancelShiftTable);
  const running = analysis.status === 'running';
  return (
    <div className="gs-shift__bar">
      <EndSelect table={table} end="input" label="Input" shafts={shafts} />
      <EndSelect table={table} end="output" label="Output" shafts={shafts} />
      <AlsoReport table={table} shafts={shafts} />
      <button
        type="button"
        className={`gs-button gs-button--small gs-shift__edit${editing ? ' gs-shift__edit--on' : ''}`}
        aria-pressed={editing}
        disabled={!table || table.modes.length === 0}
        onClick={() => {
          setEditing(!editing);
        }}
        title={
          editing
            ? 'Editing the table: a cell engages or opens its element in that gear. Press again to stop editing'
            : "Edit the table's cells, gear names and rows (a row click applies a gear, it never edits it)"
        }
      >
        Edit table
      </button>
      <button
        type="button"
        className="gs-button gs-button--small"
        onClick={() => {
          addGear();
        }}
        title="A new gear (row) with every element open, the table in edit mode: tick the ones engaged in it"
      >
        Add gear
      </button>
      <button
        type="button"
        className="gs-button gs-button--small"
        disabled={running || !table || table.modes.length === 0}
        onClick={() => void analyze(false)}
        title="POST /api/v1/shift-table: DOF, ratio, step and status of every gear of the table"
      >
        Analyze
      </button>
      <button
        type="button"
        className="gs-button gs-button--small"
        disabled={running || elementCount === 0}
        onClick={() => void analyze(true)}
        title={`Every combination of the ${String(elementCount)} shift elements (${String(2 ** elementCount)})`}
      >
        Find all gears
      </button>
      {running ? (
        <RequestStatus
          text={analysis.enumerate ? 'Finding every gear…' : 'Analyzing the gears…'}
          since={analysis.startedAt}
          onCancel={cancel}
          inline
          testId="shift-table-running"
        />
      ) : null}
      {spread && spread.text !== '—' ? (
        <span className="gs-shift__spread" title={spread.title || undefined} data-testid="shift-spread">
          Spread {spread.text}
        </span>
      ) : null}
    </div>
  );
}
