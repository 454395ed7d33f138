import { useMemo } from 'react';
import {
  COMPONENT_DEFS,
  hasMember,
  LIMITS,
  paramNumber,
  paramSlots,
  portSlots,
  setMemberPresent,
  setParam,
  setPlanetCount,
  setPort,
  suggestSymbol,
  SYMBOL_PATTERN,
  toggleSymbolic,
  type ParamSlot,
  type PlanetaryMember,
  type PortSlot,
  withLabel,
} from '../model/components';
import { shaftsForPort } from '../model/connections';
import { diagnosticTargets } from '../model/problems';
import { pendingKey, PLANET_COUNT, type PendingInput } from '../model/inputs';
import type { DraftComponent, Parameter } from '../model/types';
import { useEditor, useEditorShallow } from '../store/hooks';
import { NumberField, TextField, type FieldProblem } from './fields';
import { ComponentSymbol } from './symbols';

/** The largest parameter as the schema says it, 1e15. */
const PARAMETER_MAX_TEXT = LIMITS.parameter_max.toExponential().replace('e+', 'e');

function rangeCheck(kind: ParamSlot['kind']) {
  return (n: number): string | null => {
    if (kind === 'teeth') {
      if (!Number.isInteger(n) || n < LIMITS.teeth_min || n > LIMITS.teeth_max) {
        return `A teeth count is a whole number from ${LIMITS.teeth_min} to ${LIMITS.teeth_max}.`;
      }
      return null;
    }
    if (kind === 'positive' && n <= 0) return 'Must be greater than 0.';
    if (kind === 'nonnegative' && n < 0) return 'Must be 0 or more.';
    if (Math.abs(n) > LIMITS.parameter_max) return `At most ${PARAMETER_MAX_TEXT}.`;
    return null;
  };
}

/** The store's pending (not accepted) text of one field, and how to set or drop it. */
function usePending(component: string, path: string, part: PendingInput['part'], label: string) {
  const key = pendingKey(component, path, part);
  const pending = useEditor((s) => s.pendingInputs[key]);
  const setPendingInput = useEditor((s) => s.setPendingInput);
  return {
    pending,
    onPending: (p: FieldProblem | null) => {
      setPendingInput(key, p && { component, path, part, label, text: p.text, message: p.message });
    },
  };
}

function ParamField({ component, slot }: { component: DraftComponent; slot: ParamSlot }) {
  const updateComponent = useEditor((s) => s.updateComponent);
  const valuePending = usePending(component.id, slot.path, 'value', `${slot.label} value`);
  const symbolPending = usePending(component.id, slot.path, 'symbol', `${slot.label} symbol`);
  const id = component.id;
  const value = slot.value;
  const symbolic = typeof value === 'object';
  const mergeKey = `param:${id}:${slot.path}`;
  const write = (next: Parameter, key = mergeKey) => {
    updateComponent(id, (c) => setParam(c, slot.path, next), key);
  };
  const check = rangeCheck(slot.kind);
  return (
    <fieldset className="gs-param" data-testid={`param-${slot.path}`}>
      <legend>
        {slot.label} <span className="gs-unit">{slot.unit}</span>
      </legend>
      <label className="gs-switch">
        <input
          type="checkbox"
          role="switch"
          aria-label={`${slot.label} is symbolic`}
          checked={symbolic}
          onChange={(e) => {
            write(
              toggleSymbolic(value, e.target.checked, suggestSymbol(slot.symbolHint, id), slot.defaultValue),
              `${mergeKey}:kind`,
            );
          }}
        />
        <span>Symbolic</span>
      </label>
      {symbolic ? (
        <div className="gs-param__row">
          <label className="gs-field gs-field--inline">
            <span className="gs-field__label">Symbol</span>
            <TextField
              label={`${slot.label} symbol`}
              value={value.symbol}
              check={(t) =>
                SYMBOL_PATTERN.test(t) ? null : 'A symbol starts with a letter, then letters, digits or "_".'
              }
              onCommit={(t) => {
                write(value.value === undefined ? { symbol: t } : { symbol: t, value: value.value }, `${mergeKey}:symbol`);
              }}
              {...symbolPending}
              spellCheck={false}
            />
          </label>
          <label className="gs-field gs-field--inline">
            <span className="gs-field__label">Value</span>
            <NumberField
              label={`${slot.label} value`}
              value={value.value}
              optional
              integer={slot.kind === 'teeth'}
              check={check}
              placeholder="none"
              {...valuePending}
              onCommit={(n) => {
                write(n === undefined ? { symbol: value.symbol } : { symbol: value.symbol, value: n });
              }}
            />
          </label>
        </div>
      ) : (
        <div className="gs-param__row">
          <label className="gs-field gs-field--inline">
            <span className="gs-field__label">Value</span>
            <NumberField
              label={`${slot.label} value`}
              value={paramNumber(value)}
              integer={slot.kind === 'teeth'}
              check={check}
              {...valuePending}
              onCommit={(n) => {
                if (n !== undefined) write(n);
              }}
            />
          </label>
        </div>
      )}
      {symbolic && value.value === undefined ? (
        <p className="gs-hint">Without a value this parameter stays symbolic: no numeric matrices.</p>
      ) : null}
    </fieldset>
  );
}

const MEMBER_LABEL: Record<PlanetaryMember | 'planets', string> = {
  sun: 'Sun present',
  ring: 'Ring present',
  carrier: 'Carrier present',
  planets: 'Planet ports present',
};

function PlanetaryFields({ component }: { component: DraftComponent }) {
  const updateComponent = useEditor((s) => s.updateComponent);
  const countPending = usePending(component.id, PLANET_COUNT, 'value', 'Number of planet sets');
  if (component.type !== 'planetary_gear') return null;
  const id = component.id;
  return (
    <fieldset className="gs-param">
      <legend>Planetary set</legend>
      <label className="gs-field gs-field--inline">
        <span className="gs-field__label">Number of planet sets</span>
        <NumberField
          label="Number of planet sets"
          value={component.teeth_planets.length}
          integer
          check={(n) => (n >= 1 && n <= 12 ? null : 'From 1 to 12 planet sets.')}
          {...countPending}
          onCommit={(n) => {
            if (n !== undefined) updateComponent(id, (c) => setPlanetCount(c, n), `planets:${id}`);
          }}
        />
      </label>
      <div className="gs-checks" role="group" aria-label="Members">
        {(['sun', 'ring', 'carrier', 'planets'] as const).map((member) => (
          <label key={member} className="gs-check">
            <input
              type="checkbox"
              checked={hasMember(component, member)}
              onChange={(e) => {
                updateComponent(id, (c) => setMemberPresent(c, member, e.target.checked));
              }}
            />
            {MEMBER_LABEL[member]}
          </label>
        ))}
      </div>
      <p className="gs-hint">
        A member that is not present is not implemented (e.g. a Ravigneaux half without a ring). Planet ports couple a
        shaft to a planet set.
      </p>
    </fieldset>
  );
}

/**
 * A port's wire as a choice: "not connected" or one of the shafts it may take (the connection
 * rules). Choosing makes, moves or removes the wire, one undo step (quick changes with the
 * keyboard, walking through the options, merge into one).
 */
function PortSelect({ id, slot }: { id: string; slot: PortSlot }) {
  const shafts = useEditorShallow((s) => shaftsForPort(s.nodes.map((n) => n.data.component), id, slot.key));
  const connectPort = useEditor((s) => s.connectPort);
  const value = typeof slot.value === 'string' ? slot.value : '';
  const kind = slot.accepts === 'rigid_shaft' ? 'rigid' : 'flexible';
  return (
    <select
      className="gs-ports__select"
      aria-label={`Port ${slot.label}`}
      title={`The ${kind} shaft the port ${slot.label} is wired to`}
      value={value}
      onChange={(e) => {
        connectPort(id, slot.key, e.target.value === '' ? null : e.target.value, `port:${id}:${slot.key}`);
      }}
    >
      <option value="">not connected</option>
      {value !== '' && !shafts.includes(value) ? <option value={value}>{value} (not allowed)</option> : null}
      {shafts.map((shaft) => (
        <option key={shaft} value={shaft}>
          {shaft}
        </option>
      ))}
    </select>
  );
}

function ComponentInspector({ id }: { id: string }) {
  const component = useEditor((s) => s.nodes.find((n) => n.id === id)?.data.component);
  const updateComponent = useEditor((s) => s.updateComponent);
  const renameComponent = useEditor((s) => s.renameComponent);
  const deleteElements = useEditor((s) => s.deleteElements);
  const validation = useEditor((s) => s.validation);
  const problems = useMemo(
    () =>
      [...validation.errors, ...validation.warnings].filter((d) => diagnosticTargets(d, validation.doc).includes(id)),
    [validation, id],
  );
  if (!component) return null;
  const def = COMPONENT_DEFS[component.type];
  const slots = portSlots(component);
  return (
    <div className="gs-inspector__body" data-testid="inspector">
      <div className="gs-inspector__head">
        <ComponentSymbol type={component.type} engaged={component.type === 'clutch' ? component.engaged : true} scale={0.7} />
        <div>
          <div className="gs-inspector__type">{def.name}</div>
          <div className="gs-hint">{def.description}</div>
        </div>
      </div>
      <label className="gs-field">
        <span className="gs-field__label">Id</span>
        <TextField
          key={`id-${id}`}
          label="Id"
          value={id}
          commitOnBlur
          spellCheck={false}
          onCommit={(t) => renameComponent(id, t.trim())}
        />
      </label>
      <label className="gs-field">
        <span className="gs-field__label">Label</span>
        <TextField
          key={`label-${id}`}
          label="Label"
          value={component.label ?? ''}
          placeholder="e.g. Engine and flywheel"
          onCommit={(t) => {
            updateComponent(id, (c) => withLabel(c, t), `label:${id}`);
          }}
        />
      </label>
      {component.type === 'clutch' ? (
        <fieldset className="gs-param">
          <legend>Clutch state</legend>
          <div className="gs-radios">
            {[
              { engaged: true, text: 'Engaged', hint: 'locked: a and b turn together' },
              { engaged: false, text: 'Slipping', hint: 'its torque is an input of the model' },
            ].map((o) => (
              <label key={o.text} className="gs-check" title={o.hint}>
                <input
                  type="radio"
                  name={`clutch-${id}`}
                  checked={component.engaged === o.engaged}
                  onChange={() => {
                    updateComponent(id, (c) => ({ ...c, engaged: o.engaged }) as DraftComponent);
                  }}
                />
                {o.text}
              </label>
            ))}
          </div>
        </fieldset>
      ) : null}
      <PlanetaryFields component={component} />
      {paramSlots(component).map((slot) => (
        <ParamField key={`${id}:${slot.path}`} component={component} slot={slot} />
      ))}
      {slots.length > 0 ? (
        <fieldset className="gs-param">
          <legend>Ports</legend>
          <ul className="gs-ports">
            {slots.map((slot) => (
              <li key={slot.key}>
                <span className="gs-ports__name">{slot.label}</span>
                <PortSelect id={id} slot={slot} />
                {typeof slot.value === 'string' ? (
                  <>
                    <button
                      type="button"
                      className="gs-button gs-button--small"
                      aria-label={`Disconnect port ${slot.label}`}
                      onClick={() => {
                        updateComponent(id, (c) => setPort(c, slot.key, null));
                      }}
                    >
                      Disconnect
                    </button>
                  </>
                ) : null}
              </li>
            ))}
          </ul>
          <p className="gs-hint">
            Or on the canvas: drag from the port&apos;s dot onto a shaft, or Tab to the dot, press Enter, pick the shaft
            with the arrow keys, Enter.
          </p>
        </fieldset>
      ) : null}
      {problems.length > 0 ? (
        <ul className="gs-inspector__problems" aria-label={`Problems of ${id}`}>
          {problems.map((d, i) => (
            <li key={i} className={`gs-problem-text gs-problem-text--${d.severity}`}>
              {d.message}
            </li>
          ))}
        </ul>
      ) : null}
      <button
        type="button"
        className="gs-button gs-button--danger"
        onClick={() => {
          deleteElements([id], []);
        }}
      >
        Delete component
      </button>
    </div>
  );
}

function DocumentInspector() {
  const meta = useEditor((s) => s.meta);
  const setMeta = useEditor((s) => s.setMeta);
  const count = useEditor((s) => s.nodes.length);
  return (
    <div className="gs-inspector__body">
      <p className="gs-hint">
        {count === 0
          ? 'Nothing selected. Add components from the palette.'
          : 'Select a component on the canvas to edit it. Drivetrain:'}
      </p>
      <label className="gs-field">
        <span className="gs-field__label">Drivetrain name</span>
        <TextField
          label="Drivetrain name"
          value={meta.name ?? ''}
          onCommit={(t) => {
            setMeta({ name: t }, 'meta:name');
          }}
        />
      </label>
      <label className="gs-field">
        <span className="gs-field__label">Description</span>
        <textarea
          aria-label="Description"
          rows={4}
          value={meta.description ?? ''}
          onChange={(e) => {
            setMeta({ description: e.target.value }, 'meta:description');
          }}
        />
      </label>
    </div>
  );
}

export function Inspector() {
  const selected = useEditorShallow((s) => s.nodes.filter((n) => n.selected).map((n) => n.id));
  const deleteSelection = useEditor((s) => s.deleteSelection);
  return (
    <section className="gs-panel gs-inspector" aria-label="Inspector">
      <h2 className="gs-panel-title">Inspector</h2>
      {selected.length === 1 && selected[0] !== undefined ? (
        <ComponentInspector key={selected[0]} id={selected[0]} />
      ) : selected.length > 1 ? (
        <div className="gs-inspector__body">
          <p>{selected.length} components selected.</p>
          <button type="button" className="gs-button gs-button--danger" onClick={deleteSelection}>
            Delete selected
          </button>
        </div>
      ) : (
        <DocumentInspector />
      )}
    </section>
  );
}
