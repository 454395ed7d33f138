import { TOO_MUCH_SYMBOLIC, type ComputeError } from '../../store/editor';
import { useEditor } from '../../store/hooks';
import { RequestFailure } from '../request/RequestFailure';
import type { Staleness } from './freshness';

/** Why Compute failed, and the way out when it was too much: "Compute numeric matrices only". */
export function ComputeFailure({ error, stale }: { error: ComputeError; stale: Staleness }) {
  const present = useEditor((s) => s.history.present);
  const errorDoc = useEditor((s) => s.compute.errorDoc);
  const runCompute = useEditor((s) => s.runCompute);
  const setIncludeSymbolic = useEditor((s) => s.setIncludeSymbolic);
  return (
    <RequestFailure
      title={error.title}
      error={error}
      stale={
        stale === 'pending'
          ? 'The inspector shows values that are not accepted: this error is about the drawing without them.'
          : stale === 'drawing'
            ? 'The drawing changed since this error: press Compute to check it again.'
            : null
      }
      staleTestId="results-stale"
      doc={errorDoc ?? present}
      label="Diagnostics"
      testId="compute-error"
    >
      {error.code !== undefined && TOO_MUCH_SYMBOLIC.has(error.code) ? (
        <button
          type="button"
          className="gs-button"
          onClick={() => {
            setIncludeSymbolic(false);
            void runCompute();
          }}
        >
          Compute numeric matrices only
        </button>
      ) : null}
    </RequestFailure>
  );
}
