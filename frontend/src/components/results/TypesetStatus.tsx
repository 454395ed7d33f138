import { usePendingTypeset } from '../Tex';

/** "Typesetting… n left" while formulas wait for KaTeX; data-pending for tests. */
export function TypesetStatus() {
  const pending = usePendingTypeset();
  return (
    <span className="gs-results__typesetting" data-testid="typesetting" data-pending={pending} aria-live="off">
      {pending > 0 ? `Typesetting… ${String(pending)} left` : ''}
    </span>
  );
}
