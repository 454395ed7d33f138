// A tab of the model (State space, Step I, Coordinates): the summary, the expanded download, the
// warnings, the parameters and definitions of the symbolic form, then the tab's vectors and matrices.
import { useMemo } from 'react';
import { referencedDefinitions } from '../../model/latex';
import { decimalLatex, decimalsByDefault } from '../../model/symbolic';
import type { Definition, ModelResponse, StateOut } from '../../model/types';
import { useEditor } from '../../store/hooks';
import { Definitions } from '../Definitions';
import { DiagnosticList } from '../ProblemsPanel';
import { TexDisplayContext } from '../texDisplay';
import { ExpandedDownload } from './ExpandedDownload';
import type { Staleness } from './freshness';
import { MatrixCard } from './MatrixCard';
import { Parameters } from './Parameters';
import { Summary } from './Summary';
import { SHOWN_WITH_DEFINITIONS, type ResultsTabSpec } from './tabs';
import { VectorCard } from './VectorCard';

export function ModelTabPanel({ tab, result, stale }: { tab: ResultsTabSpec; result: ModelResponse; stale: Staleness }) {
  const compute = useEditor((s) => s.compute);
  const display = useEditor((s) => s.display);
  const decimalsChoice = useEditor((s) => s.decimals);
  const resultDoc = compute.resultDoc;
  const decimals = useMemo(
    () => decimalsChoice ?? (resultDoc ? decimalsByDefault(resultDoc.components) : false),
    [decimalsChoice, resultDoc],
  );
  const hasSymbolic = useMemo(() => Object.values(result.matrices).some((m) => m.latex !== null), [result]);
  const statesById = useMemo(() => new Map(result.states.map((s) => [s.id, s])), [result]);
  // the definitions the tab's matrices use (State space: all of them, as A and B use them all)
  const definitions = useMemo((): Definition[] => {
    const all = result.definitions;
    if (all.length === 0) return [];
    if (tab.id === 'state-space') return all;
    return referencedDefinitions(
      tab.matrices.map((n) => result.matrices[n]),
      all,
    );
  }, [result, tab]);
  return (
    <div
      role="tabpanel"
      id={`panel-${tab.id}`}
      aria-labelledby={`tab-${tab.id}`}
      className={compute.status === 'running' ? 'gs-results__dim' : undefined}
    >
      {stale ? (
        <p className="gs-notice" data-testid="results-stale">
          {stale === 'pending'
            ? 'The inspector shows values that are not accepted: this result is of the drawing without them.'
            : 'The drawing changed since this result: press Compute to update it.'}
        </p>
      ) : null}
      <Summary result={result} />
      <ExpandedDownload result={result} />
      {result.warnings.length > 0 ? (
        <DiagnosticList diagnostics={result.warnings} doc={resultDoc} label="Model warnings" />
      ) : null}
      {display === 'symbolic' && hasSymbolic && resultDoc ? <Parameters doc={resultDoc} decimals={decimals} /> : null}
      <TexDisplayContext.Provider value={display === 'symbolic' && decimals ? decimalLatex : null}>
        {display === 'symbolic' && definitions.length > 0 ? (
          <Definitions definitions={definitions} used={SHOWN_WITH_DEFINITIONS[tab.id]} />
        ) : null}
        <div className="gs-matrices">
          {tab.vectors ? (
            <>
              <VectorCard name="x" states={result.states} caption="all states, in priority order" />
              <VectorCard
                name="q"
                states={result.coordinates.map((id): StateOut => statesById.get(id) ?? { id, kind: 'speed', label: null })}
                caption="generalized coordinates"
              />
            </>
          ) : null}
          {tab.matrices.map((name) => {
            const m = result.matrices[name];
            return m ? <MatrixCard key={name} name={name} matrix={m} display={display} docName={resultDoc?.name} /> : null;
          })}
        </div>
      </TexDisplayContext.Provider>
    </div>
  );
}
