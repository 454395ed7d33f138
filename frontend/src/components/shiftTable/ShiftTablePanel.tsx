// The Shift table tab of the results: the document's shift table (gears as rows, every clutch a
// column, engaged ● / open ○ the way shift tables are printed), its analysis (POST /shift-table:
// DOF, ratio, step, status), "Find all gears" (every combination) and applying a gear to the drawing.
import { useEffect, useMemo } from 'react';
import { modelKey } from '../../model/document';
import {
  driveKey,
  drawingEngagement,
  foundRows,
  formatQuantity,
  gearsKey,
  rigidShafts,
  sameEngagement,
  shiftElements,
  tableRows,
} from '../../model/shiftTable';
import { useEditor } from '../../store/hooks';
import { DiagnosticList } from '../ProblemsPanel';
import { RequestFailure } from '../request/RequestFailure';
import { FoundGears } from './FoundGears';
import { GearDetails } from './GearDetails';
import { GearTable } from './GearTable';
import { ShiftTableBar } from './ShiftTableBar';

/** The pause after a change of the drawing before the table is analyzed again. */
const AUTO_ANALYZE_MS = 400;

/** Where the model of the drawing stands (a gear applied computes it), with a link to its tab. */
function ModelStatus() {
  const present = useEditor((s) => s.history.present);
  const compute = useEditor((s) => s.compute);
  const setTab = useEditor((s) => s.setResultsTab);
  const currentModel = useMemo(() => modelKey(present), [present]);
  let text: string | null = null;
  if (compute.status === 'running') text = 'Computing the model of the drawing…';
  else if (compute.status === 'error') text = `The model of the drawing could not be computed: ${compute.error?.title ?? ''}.`;
  else if (compute.result && compute.resultKey === currentModel) {
    const dof = compute.result.dof;
    text = `The model of the drawing is computed: ${String(dof)} generalized coordinate${dof === 1 ? '' : 's'}.`;
  }
  if (!text) return null;
  return (
    <p className="gs-shift__model" data-testid="shift-model-status" role="status">
      {text}{' '}
      <button
        type="button"
        className="gs-link"
        onClick={() => {
          setTab('state-space');
        }}
      >
        Show the model
      </button>
    </p>
  );
}

export function ShiftTablePanel() {
  const present = useEditor((s) => s.history.present);
  const analysis = useEditor((s) => s.shiftTableAnalysis);
  const apply = useEditor((s) => s.applyGear);
  const analyze = useEditor((s) => s.analyzeShiftTable);
  const editing = useEditor((s) => s.shiftTableEditing);

  const table = present.shift_table;
  const elements = useMemo(() => shiftElements(present.components), [present]);
  const shafts = useMemo(() => rigidShafts(present.components), [present]);
  const inDrawing = useMemo(() => drawingEngagement(present.components), [present]);
  const drive = useMemo(() => driveKey(present), [present]);
  const currentGears = useMemo(() => gearsKey(present), [present]);

  const answerStale = analysis.answer !== undefined && analysis.answerDrive !== drive;
  const answer = answerStale ? undefined : analysis.answer;
  const tableChanged = answer !== undefined && analysis.answerGears !== currentGears;
  const rows = useMemo(() => tableRows(table, answer), [table, answer]);
  const found = analysis.found && analysis.foundDrive === drive ? analysis.found : undefined;
  const foundList = useMemo(() => (found ? foundRows(found, table) : []), [found, table]);
  const errorStale =
    analysis.status === 'error' && (analysis.errorDrive !== drive || analysis.errorGears !== currentGears);
  const spread = answer && !tableChanged ? formatQuantity(answer.spread, 2) : null;
  const ready = Boolean(table?.input && table.output && table.modes.length > 0);

  // The table's numbers come by themselves: when the tab opens without an answer and when the drawing
  // changes (after a pause, so that typing does not send a request per key). A failed analysis waits
  // for Analyze; a changed table (ticks, names) too, since the user is still editing it.
  const idle = analysis.status === 'idle' || analysis.status === 'done';
  const wanted = ready && idle && (analysis.answer === undefined || answerStale);
  useEffect(() => {
    if (!wanted) return undefined;
    const timer = setTimeout(() => void analyze(false), AUTO_ANALYZE_MS);
    return () => {
      clearTimeout(timer);
    };
  }, [wanted, drive, analyze]);

  const applyGear = (gear: { name: string; engaged: string[] }) => {
    void apply(gear);
  };

  if (elements.length === 0 && !table) {
    return (
      <p className="gs-hint gs-results__empty" data-testid="shift-table-empty">
        The drawing has no clutches: add clutches (a brake is a clutch to a grounded shaft) to make a shift table.
      </p>
    );
  }

  // the gear the drawing is in, in detail (when the answer has it)
  const currentIndex = table?.modes.findIndex((m) => sameEngagement(m.engaged, inDrawing)) ?? -1;
  const current = currentIndex >= 0 ? rows[currentIndex] : undefined;
  return (
    <div className="gs-shift" data-testid="shift-table-panel">
      <ShiftTableBar table={table} shafts={shafts} elementCount={elements.length} spread={spread} />
      {analysis.notice ? <p className="gs-notice">{analysis.notice}</p> : null}
      {analysis.status === 'error' && analysis.error ? (
        <RequestFailure
          title={`${analysis.enumerate ? 'The gears could not be found' : 'The shift table could not be analyzed'}: ${analysis.error.title.toLowerCase()}`}
          error={analysis.error}
          stale={errorStale ? 'The drawing or the table changed since this error: press Analyze to check again.' : null}
          doc={analysis.errorDoc ?? present}
          label="Analysis problems"
          testId="shift-table-error"
        />
      ) : null}
      {answerStale ? (
        <p className="gs-notice" data-testid="shift-table-stale">
          The drawing changed since the analysis: press Analyze to update the ratios.
        </p>
      ) : tableChanged ? (
        <p className="gs-notice" data-testid="shift-table-stale">
          The table changed since the analysis: press Analyze to update its steps and new rows.
        </p>
      ) : null}
      {answer && answer.warnings.length > 0 ? (
        <DiagnosticList diagnostics={answer.warnings} doc={present} label="Analysis warnings" />
      ) : null}
      <ModelStatus />
      {editing && table && table.modes.length > 0 ? (
        <p className="gs-notice gs-shift__editing" data-testid="shift-table-editing">
          Editing the table: a cell engages (●) or opens (○) its element in that gear, the names and ✕ edit the rows
          (each edit one undo step). Press <strong>Edit table</strong> again when done.
        </p>
      ) : null}
      {table && table.modes.length > 0 ? (
        <GearTable table={table} rows={rows} elements={elements} inDrawing={inDrawing} onApply={applyGear} />
      ) : (
        <p className="gs-hint">
          No gears yet: <strong>Add gear</strong> and tick the clutches engaged in it, or <strong>Find all gears</strong> and keep
          the gears found.
        </p>
      )}
      {current?.result && answer ? <GearDetails name={current.name} result={current.result} input={answer.input} /> : null}
      {found ? <FoundGears rows={foundList} elements={elements} inDrawing={inDrawing} onApply={applyGear} /> : null}
    </div>
  );
}
