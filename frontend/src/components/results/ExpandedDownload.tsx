import { useMemo } from 'react';
import { sizeHint } from '../../model/latex';
import type { ModelResponse } from '../../model/types';
import { useEditor } from '../../store/hooks';
import { RequestStatus } from '../request/RequestStatus';

/** "Download expanded form (JSON)": the result's drawing again, every symbolic entry written out. */
export function ExpandedDownload({ result }: { result: ModelResponse }) {
  const expanded = useEditor((s) => s.expanded);
  const download = useEditor((s) => s.downloadExpanded);
  const cancel = useEditor((s) => s.cancelExpanded);
  const hasSymbolic = useMemo(() => Object.values(result.matrices).some((m) => m.latex !== null), [result]);
  if (!hasSymbolic) return null;
  const compact = result.definitions.length > 0;
  return (
    <div className="gs-results__actions" data-testid="expanded-download">
      {expanded.status === 'running' ? (
        <RequestStatus
          text="Preparing the expanded form…"
          since={expanded.startedAt}
          detail={expanded.received ? ` · ${sizeHint(expanded.received)} received` : ''}
          onCancel={cancel}
          cancelLabel="Cancel download"
          inline
        />
      ) : (
        <>
          <button
            type="button"
            className="gs-button gs-button--small"
            onClick={() => void download()}
            title="POST /api/v1/model?symbolic_form=expanded with this result's drawing; saves the JSON answer"
          >
            Download expanded form (JSON)
          </button>
          <span className="gs-hint">
            {compact
              ? 'every matrix with the named subexpressions written out (can be megabytes)'
              : "the service's whole answer, every symbolic entry written out"}
          </span>
        </>
      )}
      {expanded.status === 'done' && expanded.fileName ? (
        <span className="gs-hint" role="status">
          Saved {expanded.fileName}
          {expanded.received ? ` (${sizeHint(expanded.received)})` : ''}.
        </span>
      ) : null}
      {expanded.notice ? (
        <span className="gs-hint" role="status">
          {expanded.notice}
        </span>
      ) : null}
      {expanded.status === 'error' && expanded.error ? (
        <div className="gs-error gs-error--inline" role="alert" data-testid="expanded-error">
          <p className="gs-error__title">The expanded form could not be downloaded: {expanded.error.title.toLowerCase()}.</p>
          <p>{expanded.error.message}</p>
        </div>
      ) : null}
    </div>
  );
}
