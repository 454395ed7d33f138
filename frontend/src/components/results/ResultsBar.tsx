// The results' bar: the tabs, the Symbolic / Numeric choice, a brief line while collapsed, the
// typesetting status and the buttons that change the panel's size.
import type { ResultsView } from '../../model/view';
import type { ResultsTab } from '../../store/editor';
import { useEditor } from '../../store/hooks';
import { ownComputation, type ResultsTabSpec } from './tabs';
import { TypesetStatus } from './TypesetStatus';

/** What the collapsed results say of the model ("3 generalized coordinates"). */
function Brief({ stale }: { stale: boolean }) {
  const compute = useEditor((s) => s.compute);
  const result = compute.result;
  return (
    <span className="gs-results__brief" data-testid="results-brief">
      {compute.status === 'running'
        ? 'Computing…'
        : compute.status === 'error'
          ? 'The computation failed.'
          : result
            ? `${String(result.dof)} generalized coordinate${result.dof === 1 ? '' : 's'}${stale ? ' (the drawing changed since)' : ''}`
            : ''}
    </span>
  );
}

function DisplayChoice({ hidden }: { hidden: boolean }) {
  const display = useEditor((s) => s.display);
  const setDisplay = useEditor((s) => s.setDisplay);
  return (
    <div className="gs-segmented" role="radiogroup" aria-label="Display" hidden={hidden}>
      {(['symbolic', 'numeric'] as const).map((d) => (
        <label key={d} className={`gs-segmented__option${display === d ? ' gs-segmented__option--on' : ''}`}>
          <input
            type="radio"
            name="display"
            value={d}
            checked={display === d}
            onChange={() => {
              setDisplay(d);
            }}
          />
          {d === 'symbolic' ? 'Symbolic' : 'Numeric'}
        </label>
      ))}
    </div>
  );
}

export function ResultsBar({
  tabs,
  active,
  view,
  hasContent,
  stale,
}: {
  tabs: ResultsTabSpec[];
  active: ResultsTab | undefined;
  view: ResultsView;
  hasContent: boolean;
  /** the result is not of the present drawing */
  stale: boolean;
}) {
  const setTab = useEditor((s) => s.setResultsTab);
  const setResultsView = useEditor((s) => s.setResultsView);
  const open = view !== 'collapsed';
  return (
    <header className="gs-results__bar">
      <h2 className="gs-panel-title">Results</h2>
      <div role="tablist" aria-label="Result views" className="gs-tabs">
        {tabs.map((t) => (
          <button
            key={t.id}
            type="button"
            role="tab"
            id={`tab-${t.id}`}
            aria-selected={t.id === active}
            aria-controls={`panel-${t.id}`}
            className="gs-tab"
            onClick={() => {
              setTab(t.id);
              if (!open) setResultsView('docked');
            }}
          >
            {t.title}
          </button>
        ))}
      </div>
      <DisplayChoice hidden={ownComputation(active)} />
      {!open && hasContent ? <Brief stale={stale} /> : null}
      <span className="gs-results__spacer" />
      <TypesetStatus />
      {hasContent && open ? (
        <button
          type="button"
          className="gs-button gs-button--small"
          onClick={() => {
            setResultsView(view === 'full' ? 'docked' : 'full');
          }}
          title={
            view === 'full' ? 'Dock the results under the drawing again (Escape)' : 'The results over the whole editor below the toolbar'
          }
        >
          {view === 'full' ? 'Back to the drawing' : 'Full height'}
        </button>
      ) : null}
      <button
        type="button"
        className="gs-button gs-button--small"
        aria-expanded={open}
        aria-controls="gs-results-body"
        onClick={() => {
          setResultsView(open ? 'collapsed' : 'docked');
        }}
      >
        {open ? 'Hide results' : 'Show results'}
      </button>
    </header>
  );
}
