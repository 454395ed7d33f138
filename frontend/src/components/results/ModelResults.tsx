// The model's tabs of the results: Compute running (with Cancel), its notice, its failure, the hint
// before the first result, and the tab of the result.
import { useEditor } from '../../store/hooks';
import { RequestStatus } from '../request/RequestStatus';
import { ComputeFailure } from './ComputeFailure';
import type { ComputeFreshness } from './freshness';
import { ModelTabPanel } from './ModelTabPanel';
import type { ResultsTabSpec } from './tabs';

export function ModelResults({ tab, freshness }: { tab: ResultsTabSpec | undefined; freshness: ComputeFreshness }) {
  const compute = useEditor((s) => s.compute);
  const cancel = useEditor((s) => s.cancelCompute);
  const result = compute.result;
  return (
    <>
      {compute.status === 'running' ? (
        <RequestStatus text="Computing the model…" since={compute.startedAt} onCancel={cancel} testId="computing" />
      ) : null}
      {compute.notice ? <p className="gs-notice">{compute.notice}</p> : null}
      {compute.status === 'error' && compute.error ? <ComputeFailure error={compute.error} stale={freshness.error} /> : null}
      {compute.status !== 'running' && compute.status !== 'error' && !result ? (
        <p className="gs-hint gs-results__empty">
          Press <strong>Compute</strong> to get the state-space model q′ = A q + B u, y = C q + D u of the drawing,
          symbolically and numerically.
        </p>
      ) : null}
      {tab && result && compute.status !== 'error' ? <ModelTabPanel tab={tab} result={result} stale={freshness.result} /> : null}
    </>
  );
}
