import type { ReactNode } from 'react';
import { Elapsed } from './Elapsed';

/**
 * A request in progress, the same for every request of the editor (Compute, the expanded download,
 * the shift table's analysis, the dynamics): a spinner, what runs, the time it has taken and a
 * button that cancels it. A live status region, so a screen reader hears it start.
 */
export function RequestStatus({
  text,
  since,
  detail,
  onCancel,
  cancelLabel = 'Cancel',
  inline = false,
  testId,
}: {
  /** what runs ("Computing the model…") */
  text: string;
  /** when it started (the store's startedAt, Date.now() ms) */
  since: number | undefined;
  /** more after the time ("· 2.1 MB received") */
  detail?: ReactNode;
  onCancel: () => void;
  cancelLabel?: string;
  /** small, in a row of buttons (else a block of its own) */
  inline?: boolean;
  testId?: string;
}) {
  return (
    <div
      className={`gs-running${inline ? ' gs-running--inline' : ''}`}
      role="status"
      aria-live="polite"
      data-testid={testId}
    >
      <span className="gs-spinner" aria-hidden="true" />
      <span>
        {text} <Elapsed since={since} />
        {detail}
      </span>
      <button type="button" className={inline ? 'gs-button gs-button--small' : 'gs-button'} onClick={onCancel}>
        {cancelLabel}
      </button>
    </div>
  );
}
