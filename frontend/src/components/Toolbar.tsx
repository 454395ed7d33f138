import { useRef } from 'react';
import { canRedo, canUndo } from '../model/history';
import { useEditor } from '../store/hooks';
import { ExportMenu } from './ExportMenu';

export function Toolbar() {
  const presets = useEditor((s) => s.presets);
  const presetsStatus = useEditor((s) => s.presetsStatus);
  const loadPreset = useEditor((s) => s.loadPreset);
  const newDocument = useEditor((s) => s.newDocument);
  const saveDocument = useEditor((s) => s.saveDocument);
  const unsaved = useEditor((s) => s.hasUnsavedChanges());
  const openText = useEditor((s) => s.openText);
  const showMessage = useEditor((s) => s.showMessage);
  const undo = useEditor((s) => s.undo);
  const redo = useEditor((s) => s.redo);
  const undoable = useEditor((s) => canUndo(s.history));
  const redoable = useEditor((s) => canRedo(s.history));
  const tidyLayout = useEditor((s) => s.tidyLayout);
  const empty = useEditor((s) => s.nodes.length === 0);
  const running = useEditor((s) => s.compute.status === 'running');
  const runCompute = useEditor((s) => s.runCompute);
  const refused = useEditor((s) => Object.keys(s.pendingInputs).length);
  const includeSymbolic = useEditor((s) => s.includeSymbolic);
  const setIncludeSymbolic = useEditor((s) => s.setIncludeSymbolic);
  const name = useEditor((s) => s.meta.name);
  const fileInput = useRef<HTMLInputElement>(null);

  return (
    <header className="gs-toolbar">
      <div className="gs-brand">
        <span className="gs-brand__name">Gearspace</span>
        <span className="gs-brand__doc" title={name} data-testid="document-name">
          {name ?? 'Untitled drivetrain'}
        </span>
      </div>
      <div className="gs-toolbar__group" role="group" aria-label="Document">
        <select
          aria-label="Load preset"
          className="gs-select"
          value=""
          onChange={(e) => {
            if (e.target.value) void loadPreset(e.target.value);
          }}
        >
          <option value="" disabled>
            {presetsStatus === 'error' ? 'Presets unavailable' : 'Presets…'}
          </option>
          {presets.map((p) => (
            <option key={p.id} value={p.id} title={p.description}>
              {p.name}
            </option>
          ))}
        </select>
        <button type="button" className="gs-button" onClick={newDocument} title="Start an empty drawing (undo brings it back)">
          New
        </button>
        <button
          type="button"
          className="gs-button"
          onClick={() => fileInput.current?.click()}
          title="Open a topology JSON file"
        >
          Open
        </button>
        <input
          ref={fileInput}
          type="file"
          accept=".json,application/json"
          aria-label="Open file"
          className="gs-visually-hidden"
          tabIndex={-1}
          data-testid="open-file"
          onChange={(e) => {
            const file = e.target.files?.[0];
            e.target.value = '';
            if (!file) return;
            file.text().then(
              (text) => {
                openText(text, file.name);
              },
              () => {
                showMessage({ kind: 'error', text: `${file.name} could not be read. The current drawing is unchanged.` });
              },
            );
          }}
        />
        <button
          type="button"
          className="gs-button"
          onClick={saveDocument}
          title={unsaved ? 'Download the topology document (JSON): it has changes not saved to a file' : 'Download the topology document (JSON)'}
          aria-describedby={unsaved ? 'gs-unsaved' : undefined}
        >
          Save
          {unsaved ? <span className="gs-unsaved-dot" aria-hidden="true" data-testid="unsaved" /> : null}
        </button>
        <span id="gs-unsaved" hidden>
          The drawing has changes not saved to a file.
        </span>
      </div>
      <div className="gs-toolbar__group" role="group" aria-label="History">
        <button type="button" className="gs-button" onClick={undo} disabled={!undoable} title="Undo (Ctrl+Z)">
          Undo
        </button>
        <button type="button" className="gs-button" onClick={redo} disabled={!redoable} title="Redo (Ctrl+Shift+Z)">
          Redo
        </button>
      </div>
      <div className="gs-toolbar__group" role="group" aria-label="Drawing">
        <button
          type="button"
          className="gs-button"
          onClick={() => void tidyLayout()}
          disabled={empty}
          title="Lay the drawing out automatically: power flow left to right (undo brings the old one back)"
        >
          Tidy layout
        </button>
      </div>
      <span className="gs-toolbar__spacer" />
      <div className="gs-toolbar__group" role="group" aria-label="Model">
        {/* before the buttons: Compute keeps its place at the right end when it appears */}
        {refused ? (
          <span id="gs-compute-refused" className="gs-toolbar__refused" data-testid="compute-refused">
            {refused} value{refused > 1 ? 's' : ''} not accepted
          </span>
        ) : null}
        <label className="gs-check" title="Symbolic matrices can take long for large drivetrains">
          <input
            type="checkbox"
            checked={includeSymbolic}
            onChange={(e) => {
              setIncludeSymbolic(e.target.checked);
            }}
          />
          Include symbolic matrices
        </label>
        <ExportMenu />
        <button
          type="button"
          className="gs-button gs-button--primary"
          onClick={() => void runCompute()}
          disabled={running}
          aria-describedby={refused ? 'gs-compute-refused' : undefined}
          title={refused ? 'Some values are not accepted: fix or reset them first (see Problems)' : 'Compute the state-space model'}
        >
          Compute
        </button>
      </div>
    </header>
  );
}
