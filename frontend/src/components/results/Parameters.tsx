import { useMemo } from 'react';
import { decimalsByDefault, parameterSummary, SHORT_DIGITS } from '../../model/symbolic';
import type { DraftDocument } from '../../model/types';
import { useEditor } from '../../store/hooks';

/**
 * What the symbolic result is written in: its symbols, its fixed numbers (exact rationals in the
 * formulas), the "fixed numbers as decimals" option and "Make all parameters symbolic".
 */
export function Parameters({ doc, decimals }: { doc: DraftDocument; decimals: boolean }) {
  const summary = useMemo(() => parameterSummary(doc.components), [doc]);
  const auto = useMemo(() => decimalsByDefault(doc.components), [doc]);
  const setDecimals = useEditor((s) => s.setDecimals);
  const makeAll = useEditor((s) => s.makeAllSymbolic);
  const presentFixed = useEditor((s) => parameterSummary(s.history.present.components).fixed.length);
  const { symbols, fixed } = summary;
  return (
    <section className="gs-params" aria-label="Parameters" data-testid="parameters">
      <p className="gs-params__line" data-testid="parameter-symbols">
        <strong>Symbols ({symbols.length}):</strong>{' '}
        {symbols.length === 0
          ? 'none: every parameter is a fixed number.'
          : symbols.map((sym, i) => (
              <span key={sym.symbol} title={sym.uses.map((u) => `${u.label} of ${u.component}`).join(', ')}>
                {i > 0 ? ', ' : ''}
                <code data-symbol={sym.symbol}>{sym.symbol}</code>
                {sym.value === undefined ? ' (no value)' : ` = ${String(sym.value)}`}
              </span>
            ))}
      </p>
      <p className="gs-params__line" data-testid="parameter-fixed">
        <strong>Fixed numbers ({fixed.length}):</strong>{' '}
        {fixed.length === 0 ? (
          'none.'
        ) : (
          <>
            {fixed.slice(0, 12).map((f, i) => (
              <span key={`${f.component}:${f.path}`}>
                {i > 0 ? ', ' : ''}
                {f.label.toLowerCase()} of {f.component} = {String(f.value)}
                {f.exact !== String(f.value) ? ` (exactly ${f.exact})` : ''}
              </span>
            ))}
            {fixed.length > 12 ? `, and ${String(fixed.length - 12)} more` : ''}. They appear in the formulas as exact
            numbers (0.3 as 3/10), not as symbols.
          </>
        )}
      </p>
      <p className="gs-params__line gs-params__actions">
        <label className="gs-check" title="Display only: copies and downloads keep the exact LaTeX">
          <input
            type="checkbox"
            checked={decimals}
            onChange={(e) => {
              setDecimals(e.target.checked);
            }}
          />
          Fixed numbers as decimals
        </label>
        <span className="gs-hint">
          display only: fractions of integers and integers of more than {SHORT_DIGITS} digits rounded to {SHORT_DIGITS}{' '}
          significant digits; copies and downloads stay exact.{' '}
          {auto
            ? `On by default here: a fixed number is not a short fraction (more than ${String(SHORT_DIGITS)} digits).`
            : 'Off by default: every fixed number is a short fraction.'}
        </span>
        {presentFixed > 0 ? (
          <button
            type="button"
            className="gs-button gs-button--small"
            onClick={() => {
              makeAll();
            }}
            title="Every fixed number of the drawing becomes a symbol with that value (one undo step); then Compute"
          >
            Make all parameters symbolic
          </button>
        ) : null}
      </p>
    </section>
  );
}
