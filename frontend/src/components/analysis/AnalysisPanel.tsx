// The Analysis tab of the results (docs/dynamics.md): POST /api/v1/analysis of the drawing — its
// modes (a table; the selected one's shape drawn on the canvas's shafts), Bode plots of every
// input/output pair, the step (impulse) response, and a shift simulated through the shift table's modes.
import { useEffect, useMemo } from 'react';
import { analysisKeys, bodePlots, shiftPlot, timePlot } from '../../model/analysis';
import { slipPlots } from '../../model/slipPlots';
import { useEditor } from '../../store/hooks';
import { Plot } from '../Plot';
import { DiagnosticList } from '../ProblemsPanel';
import { RequestFailure } from '../request/RequestFailure';
import { RequestStatus } from '../request/RequestStatus';
import { GearModes } from './GearModes';
import { ModeTable } from './ModeTable';
import { Settings } from './Settings';
import { ShiftEvents } from './ShiftEvents';
import { SlipFigures } from './SlipFigures';

/** The pause after the tab opens (or the drawing changes) before the drawing is analysed by itself. */
const AUTO_ANALYZE_MS = 400;

export function AnalysisPanel() {
  const present = useEditor((s) => s.history.present);
  const analysis = useEditor((s) => s.analysis);
  const options = useEditor((s) => s.analysisOptions);
  const validation = useEditor((s) => s.validation);
  const pendingCount = useEditor((s) => Object.keys(s.pendingInputs).length);
  const run = useEditor((s) => s.runAnalysis);
  const cancel = useEditor((s) => s.cancelAnalysis);
  const keys = useMemo(() => analysisKeys(present, options), [present, options]);
  const answer = analysis.answer;
  const answerDoc = analysis.answerDoc;
  const modelStale = answer !== undefined && analysis.answerModel !== keys.model;
  const settingsStale = answer !== undefined && !modelStale && analysis.answerSettings !== keys.settings;
  const errorStale =
    analysis.status === 'error' && (analysis.errorModel !== keys.model || analysis.errorSettings !== keys.settings);
  const running = analysis.status === 'running';

  const plots = useMemo(() => {
    if (!answer) return null;
    return {
      bode: answer.frequency_response ? bodePlots(answer.frequency_response, answer) : null,
      time: answer.time_response ? timePlot(answer.time_response, answer) : null,
      shift: answer.shift ? shiftPlot(answer.shift, answer) : null,
      slip: answer.shift ? slipPlots(answer.shift) : [],
    };
  }, [answer]);

  // Analysed by itself when the tab opens on a valid drawing without a fresh answer (or the model
  // changes), after a pause; a failed or cancelled analysis, or changed settings, wait for Analyze.
  const valid = present.components.length > 0 && validation.status === 'done' && validation.errors.length === 0;
  const idle = analysis.status === 'idle' || analysis.status === 'done';
  const wanted =
    valid && idle && pendingCount === 0 && analysis.cancelledModel !== keys.model && (answer === undefined || modelStale);
  useEffect(() => {
    if (!wanted) return undefined;
    const timer = setTimeout(() => void run(), AUTO_ANALYZE_MS);
    return () => {
      clearTimeout(timer);
    };
  }, [wanted, keys.model, run]);

  if (present.components.length === 0) {
    return (
      <p className="gs-hint gs-results__empty" data-testid="analysis-empty">
        Draw a drivetrain (or load a preset) to analyse its dynamics: modes, frequency and step responses, shifts.
      </p>
    );
  }

  const docName = answerDoc?.name ?? present.name;
  return (
    <div className="gs-analysis" data-testid="analysis-panel">
      <div className="gs-shift__bar">
        <button
          type="button"
          className={`gs-button gs-button--small${modelStale || settingsStale ? ' gs-button--primary' : ''}`}
          disabled={running}
          onClick={() => void run()}
          title="POST /api/v1/analysis: modes, Bode plots, the time response and the shift, numerically"
          data-testid="analyze"
        >
          Analyze
        </button>
        {running ? (
          <RequestStatus
            text="Analysing the dynamics…"
            since={analysis.startedAt}
            onCancel={cancel}
            inline
            testId="analysis-running"
          />
        ) : null}
        {answer && !modelStale && !settingsStale ? (
          <span className="gs-hint" data-testid="analysis-summary">
            {answer.states.length} states, {answer.coordinates.length} coordinates, {answer.inputs.length} inputs,{' '}
            {answer.outputs.length} outputs
          </span>
        ) : null}
      </div>
      <Settings />
      {analysis.notice ? <p className="gs-notice">{analysis.notice}</p> : null}
      {analysis.status === 'error' && analysis.error ? (
        <RequestFailure
          title={`The dynamics could not be analysed: ${analysis.error.title.toLowerCase()}`}
          error={analysis.error}
          stale={errorStale ? 'The drawing or the settings changed since this error: press Analyze to check again.' : null}
          doc={analysis.errorDoc ?? present}
          label="Analysis problems"
          testId="analysis-error"
        />
      ) : null}
      {modelStale ? (
        <p className="gs-notice" data-testid="analysis-stale">
          The drawing changed since this analysis: press Analyze to update it.
        </p>
      ) : settingsStale ? (
        <p className="gs-notice" data-testid="analysis-stale">
          The settings changed since this analysis: press Analyze to compute them.
        </p>
      ) : null}
      {!answer && !running && analysis.status !== 'error' ? (
        <p className="gs-hint">
          {valid
            ? 'Press Analyze to compute the modes, the Bode plots and the time response of the drawing.'
            : 'The analysis starts once the drawing is valid (see Problems), or press Analyze.'}
        </p>
      ) : null}
      {answer && answer.warnings.length > 0 ? (
        <DiagnosticList diagnostics={answer.warnings} doc={answerDoc ?? present} label="Analysis warnings" />
      ) : null}
      {answer && plots ? (
        <div className={`gs-analysis__grid${running ? ' gs-results__dim' : ''}`}>
          <ModeTable stale={modelStale} />
          <GearModes docName={docName} />
          {plots.bode ? (
            <>
              <Plot spec={plots.bode[0]} docName={docName} syncKey="gs-bode" />
              <Plot spec={plots.bode[1]} docName={docName} syncKey="gs-bode" />
            </>
          ) : null}
          {plots.time ? <Plot spec={plots.time} docName={docName} /> : null}
          {plots.slip.length > 0 ? (
            <>
              <SlipFigures />
              {plots.slip.map((spec) => (
                <Plot key={spec.id} spec={spec} docName={docName} syncKey="gs-slip" wide />
              ))}
            </>
          ) : null}
          {plots.shift ? (
            <>
              <Plot spec={plots.shift} docName={docName} wide />
              <ShiftEvents />
            </>
          ) : null}
        </div>
      ) : null}
    </div>
  );
}
