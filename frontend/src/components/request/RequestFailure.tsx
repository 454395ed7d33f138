import type { ReactNode } from 'react';
import type { DraftDocument } from '../../model/types';
import type { ComputeError } from '../../store/editor';
import { DiagnosticList } from '../ProblemsPanel';

/**
 * A request that failed, the same for every request of the editor: what failed, a notice when the
 * drawing changed since, then the service's diagnostics (each a button to its component) or its
 * message; `children` for a way out (e.g. "Compute numeric matrices only").
 */
export function RequestFailure({
  title,
  error,
  stale,
  staleTestId,
  doc,
  label,
  testId,
  children,
}: {
  title: string;
  error: ComputeError;
  /** why the error may no longer hold (null: it is about the present drawing) */
  stale: string | null;
  staleTestId?: string;
  /** the document the diagnostics' paths point into */
  doc: DraftDocument;
  /** the accessible name of the diagnostics' list */
  label: string;
  testId: string;
  children?: ReactNode;
}) {
  return (
    <div className="gs-error" role="alert" data-testid={testId}>
      <p className="gs-error__title">{title}</p>
      {stale ? (
        <p className="gs-notice" data-testid={staleTestId}>
          {stale}
        </p>
      ) : null}
      {error.diagnostics && error.diagnostics.length > 0 ? (
        <DiagnosticList diagnostics={error.diagnostics} doc={doc} label={label} />
      ) : (
        <p>{error.message}</p>
      )}
      {children}
    </div>
  );
}
