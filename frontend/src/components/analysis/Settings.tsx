import { useMemo, useState } from 'react';
import { defaultShift, formatNumber, torqueInputs, type AnalysisOptions } from '../../model/analysis';
import { useEditor } from '../../store/hooks';
import { defaultSlip, engineInput, slipText } from '../../model/slipShift';
import { NumberField } from './NumberField';
import { ShiftForm } from './ShiftForm';
import { SlipShiftForm } from './SlipShiftForm';

/** The settings in one line (the summary of the folded settings). */
function settingsText(options: AnalysisOptions, input: string): string {
  const time = `${options.timeKind} response to ${input || 'the first input'} for ${formatNumber(options.timeEnd)} s`;
  const shift = options.shift;
  if (!shift) return `${time}; no shift`;
  if (shift.slip) return `${time}; ${slipText(shift.slip)}, ${formatNumber(shift.tEnd)} s`;
  const rows = shift.rows.map((r) => r.mode ?? 'drawing').join(' → ');
  return `${time}; shift ${rows} in ${formatNumber(shift.tEnd)} s`;
}

/** The folded settings of the analysis: the time response (kind, input, end) and the shift. */
export function Settings() {
  const present = useEditor((s) => s.history.present);
  const options = useEditor((s) => s.analysisOptions);
  const setOptions = useEditor((s) => s.setAnalysisOptions);
  const answerInputs = useEditor((s) => s.analysis.answer?.inputs);
  const [open, setOpen] = useState(false);
  // the model's inputs (a slipping clutch's torque too) once analysed, else the drawing's torque inputs
  const inputs = useMemo(() => {
    const drawn = torqueInputs(present.components).map((c) => ({ id: c.id, label: c.label ?? null }));
    const ids = new Set(present.components.map((c) => c.id));
    const known = (answerInputs ?? []).filter((u) => ids.has(u.id)).map((u) => ({ id: u.id, label: u.label }));
    return [...known, ...drawn.filter((d) => !known.some((k) => k.id === d.id))];
  }, [present, answerInputs]);
  const input = options.timeInput ?? inputs[0]?.id ?? '';
  return (
    <details
      className="gs-analysis__box"
      open={open}
      onToggle={(e) => {
        setOpen(e.currentTarget.open);
      }}
    >
      <summary className="gs-analysis__summary" data-testid="analysis-settings">
        <strong>Settings</strong> <span className="gs-hint">{settingsText(options, input)}</span>
      </summary>
      <div className="gs-analysis__settings">
        <fieldset className="gs-analysis__group">
          <legend>Time response</legend>
          <div className="gs-analysis__fields">
            <label className="gs-analysis__field">
              <span>Kind</span>
              <select
                className="gs-select"
                value={options.timeKind}
                aria-label="Kind of time response"
                onChange={(e) => {
                  setOptions({ timeKind: e.target.value === 'impulse' ? 'impulse' : 'step' });
                }}
              >
                <option value="step">step</option>
                <option value="impulse">impulse</option>
              </select>
            </label>
            <label className="gs-analysis__field">
              <span>Input</span>
              <select
                className="gs-select"
                value={input}
                aria-label="Input of the time response"
                data-testid="time-input"
                onChange={(e) => {
                  setOptions({ timeInput: e.target.value || null });
                }}
              >
                {inputs.length === 0 ? <option value="">no inputs</option> : null}
                {inputs.map((c) => (
                  <option key={c.id} value={c.id}>
                    {c.label ? `${c.id} — ${c.label}` : c.id}
                  </option>
                ))}
              </select>
            </label>
            <NumberField
              label="End"
              unit="s"
              value={options.timeEnd}
              min={0}
              onValue={(v) => {
                setOptions({ timeEnd: v });
              }}
              testId="time-t-end"
            />
          </div>
        </fieldset>
        <fieldset className="gs-analysis__group">
          <legend>
            <label>
              <input
                type="checkbox"
                checked={options.shift !== null}
                data-testid="shift-enabled"
                onChange={(e) => {
                  setOptions({ shift: e.target.checked ? defaultShift(present) : null });
                }}
              />{' '}
              Simulate a shift
            </label>
          </legend>
          {options.shift ? (
            <label className="gs-analysis__field">
              <span>Kind</span>
              <select
                className="gs-select"
                aria-label="Kind of shift"
                value={options.shift.slip ? 'slip' : 'sequence'}
                data-testid="shift-kind"
                onChange={(e) => {
                  const shift = options.shift ?? defaultShift(present);
                  if (e.target.value !== 'slip') {
                    setOptions({ shift: { ...shift, slip: null } });
                    return;
                  }
                  const slip = defaultSlip(present);
                  const engine = engineInput(present, slip);
                  const inputs = engine !== null && !shift.inputs[engine] ? { ...shift.inputs, [engine]: 150 } : shift.inputs;
                  setOptions({ shift: { ...shift, slip, inputs, tEnd: Math.max(shift.tEnd, 2), initialSpeed: 200 } });
                }}
              >
                <option value="sequence">gears engaged at once (a sequence)</option>
                <option value="slip">one shift with its slip phase</option>
              </select>
            </label>
          ) : null}
          {options.shift?.slip ? (
            <SlipShiftForm
              shift={options.shift}
              slip={options.shift.slip}
              onShift={(shift) => {
                setOptions({ shift });
              }}
            />
          ) : options.shift ? (
            <ShiftForm
              shift={options.shift}
              onShift={(shift) => {
                setOptions({ shift });
              }}
            />
          ) : (
            <p className="gs-hint">The shaft speeds through a sequence of the shift table's modes, and the energy each shift loses.</p>
          )}
        </fieldset>
      </div>
    </details>
  );
}
