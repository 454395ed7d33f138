import { useMemo } from 'react';
import { torqueInputs, type ShiftOptions } from '../../model/analysis';
import {
  engineInput,
  engineShaft,
  outputChoices,
  PROFILE_KINDS,
  shiftElements,
  type ProfileKind,
  type SlipOptions,
} from '../../model/slipShift';
import { useEditor } from '../../store/hooks';
import { NumberField } from './NumberField';

/**
 * A shift with its slip phase (docs/dynamics.md): the gears from and to (the on-coming and off-going
 * elements follow from the shift table), the start, the on-coming element's clutch torque, the engine
 * torque, where the output torque and the engine speed are read, the initial engine speed and the end.
 */
export function SlipShiftForm({
  shift,
  slip,
  onShift,
}: {
  shift: ShiftOptions;
  slip: SlipOptions;
  onShift: (s: ShiftOptions) => void;
}) {
  const present = useEditor((s) => s.history.present);
  const gears = present.shift_table?.modes ?? [];
  const inputs = useMemo(() => torqueInputs(present.components), [present]);
  const outputs = useMemo(() => outputChoices(present), [present]);
  const rigid = useMemo(() => present.components.filter((c) => c.type === 'rigid_shaft'), [present]);
  const set = (patch: Partial<SlipOptions>) => {
    onShift({ ...shift, slip: { ...slip, ...patch } });
  };
  const { oncoming, offgoing } = shiftElements(present, slip.from, slip.to);
  const engine = engineInput(present, slip);
  const speedShaft = engineShaft(present, slip);
  const number = (label: string, key: keyof SlipOptions, unit: string, testId: string, min?: number) => (
    <NumberField
      label={label}
      unit={unit}
      value={slip[key] as number}
      min={min}
      onValue={(v) => {
        set({ [key]: v });
      }}
      testId={testId}
    />
  );
  return (
    <div className="gs-analysis__shift" data-testid="slip-shift-form">
      <div className="gs-analysis__fields">
        {(['from', 'to'] as const).map((side) => (
          <label key={side} className="gs-analysis__field">
            <span>{side === 'from' ? 'From gear' : 'To gear'}</span>
            <select
              className="gs-select"
              aria-label={side === 'from' ? 'Gear to shift from' : 'Gear to shift to'}
              value={slip[side]}
              data-testid={`slip-${side}`}
              onChange={(e) => {
                set({ [side]: e.target.value });
              }}
            >
              {gears.map((g) => (
                <option key={g.name} value={g.name}>
                  {g.name}
                </option>
              ))}
            </select>
          </label>
        ))}
        <span className="gs-hint" data-testid="slip-elements">
          {oncoming.length === 1
            ? `on-coming ${oncoming[0] ?? ''}${offgoing.length ? `, off-going ${offgoing.join(', ')}` : ''}`
            : `engages ${oncoming.join(', ') || 'nothing'}: choose gears one element apart`}
        </span>
        {number('Start', 'start', 's', 'slip-start', 0)}
      </div>
      <div className="gs-analysis__fields">
        <label className="gs-analysis__field">
          <span>Clutch torque</span>
          <select
            className="gs-select"
            aria-label="Clutch torque profile"
            value={slip.profile}
            data-testid="slip-profile"
            onChange={(e) => {
              set({ profile: e.target.value as ProfileKind });
            }}
          >
            {PROFILE_KINDS.map((p) => (
              <option key={p.kind} value={p.kind}>
                {p.label}
              </option>
            ))}
          </select>
        </label>
        {slip.profile === 'ramp' ? (
          <>
            {number('from', 'initial', 'N·m', 'slip-initial', 0)}
            {number('to', 'final', 'N·m', 'slip-final', 0)}
            {number('in', 'duration', 's', 'slip-duration', 0)}
          </>
        ) : null}
        {slip.profile === 'constant' ? number('value', 'value', 'N·m', 'slip-value', 0) : null}
        {slip.profile === 'fill' ? (
          <>
            {number('max', 'max', 'N·m', 'slip-max', 0)}
            {number('delay', 'delay', 's', 'slip-delay', 0)}
            {number('time constant', 'timeConstant', 's', 'slip-time-constant', 0)}
          </>
        ) : null}
        {slip.profile === 'table' ? (
          <label className="gs-analysis__field">
            <span>t (s since the start) and N·m, a pair per line</span>
            <textarea
              className="gs-analysis__table-text"
              rows={3}
              aria-label="Clutch torque table"
              value={slip.table}
              data-testid="slip-table"
              onChange={(e) => {
                set({ table: e.target.value });
              }}
            />
          </label>
        ) : null}
      </div>
      <div className="gs-analysis__fields">
        {inputs.map((c) => (
          <NumberField
            key={c.id}
            label={`${c.id} (constant)`}
            unit="N·m"
            value={shift.inputs[c.id] ?? 0}
            onValue={(v) => {
              onShift({ ...shift, inputs: { ...shift.inputs, [c.id]: v } });
            }}
            testId={`slip-input-${c.id}`}
          />
        ))}
        {engine !== null ? (
          <label className="gs-analysis__field">
            <span>{`${engine} as a table (t s, N·m per line; empty: the constant)`}</span>
            <textarea
              className="gs-analysis__table-text"
              rows={2}
              aria-label="Engine torque table"
              value={slip.engineTable}
              data-testid="slip-engine-table"
              onChange={(e) => {
                set({ engineTable: e.target.value });
              }}
            />
          </label>
        ) : null}
      </div>
      <div className="gs-analysis__fields">
        <label className="gs-analysis__field">
          <span>Output torque of</span>
          <select
            className="gs-select"
            aria-label="Output torque shaft"
            value={slip.output ?? ''}
            data-testid="slip-output"
            onChange={(e) => {
              set({ output: e.target.value || null });
            }}
          >
            <option value="">{`the shift table's output${present.shift_table?.output ? ` (${present.shift_table.output})` : ''}`}</option>
            {outputs.map((c) => (
              <option key={c.id} value={c.id}>
                {c.type === 'flexible_shaft' ? `${c.id} (flexible)` : c.id}
              </option>
            ))}
          </select>
        </label>
        <label className="gs-analysis__field">
          <span>Engine speed of</span>
          <select
            className="gs-select"
            aria-label="Engine speed shaft"
            value={slip.engine ?? ''}
            data-testid="slip-engine"
            onChange={(e) => {
              set({ engine: e.target.value || null });
            }}
          >
            <option value="">{`the engine torque's shaft${speedShaft ? ` (${speedShaft})` : ''}`}</option>
            {rigid.map((c) => (
              <option key={c.id} value={c.id}>
                {c.id}
              </option>
            ))}
          </select>
        </label>
        <NumberField
          label={`Initial speed of ${speedShaft ?? 'the engine'}`}
          unit="rad/s"
          value={shift.initialSpeed}
          onValue={(v) => {
            onShift({ ...shift, initialSpeed: v });
          }}
          testId="slip-initial-speed"
        />
        <NumberField
          label="End"
          unit="s"
          value={shift.tEnd}
          min={0}
          onValue={(v) => {
            onShift({ ...shift, tEnd: v });
          }}
          testId="slip-t-end"
        />
      </div>
    </div>
  );
}
