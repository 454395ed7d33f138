// The symbolic side of a sparse matrix: a list of its nonzero entries, each typeset lazily.
import { useMemo } from 'react';
import { entryInfo } from '../../model/latex';
import { sparsitySummary, symbolicNonzeros, type SymbolicNonzero } from '../../model/sparse';
import type { MatrixOut } from '../../model/types';
import { EntryBody } from '../MatrixView';
import { FilterBar } from './FilterBar';
import { useEntryFilter } from './useEntryFilter';
import { useEntryLatex } from './useEntryLatex';

/** The symbolic body of a sparse matrix: its nonzero entries as a list, each typeset when in view. */
export function SparseSymbolic({ name, matrix }: { name: string; matrix: MatrixOut }) {
  const entries = useMemo(() => symbolicNonzeros(matrix), [matrix]);
  const tex = useEntryLatex(matrix);
  const filter = useEntryFilter<SymbolicNonzero>(entries, matrix);
  return (
    <div className="gs-sparse" data-testid={`sparse-symbolic-${name}`}>
      <p className="gs-sparse__summary" data-testid={`sparse-summary-${name}`} data-nonzeros={entries.length}>
        {sparsitySummary(matrix.rows.length, matrix.cols.length, entries.length)} · the nonzero entries,{' '}
        {tex ? 'typeset as they come into view' : 'in sympy text (no LaTeX was sent)'}
      </p>
      <div className="gs-sparse__list gs-sparse__list--symbolic">
        <FilterBar name={name} what="entries" filter={filter} />
        <div className="gs-sparse__scroll">
          <table className="gs-table gs-sparse__table" aria-label={`${name} symbolic entries`}>
            <thead>
              <tr>
                <th scope="col">row</th>
                <th scope="col">column</th>
                <th scope="col">entry</th>
              </tr>
            </thead>
            <tbody>
              {filter.shown.items.map((e) => {
                const t = tex?.[e.i]?.[e.j];
                return (
                  <tr key={`${String(e.i)},${String(e.j)}`}>
                    <th scope="row">{matrix.rows[e.i] ?? e.i}</th>
                    <td className="gs-sparse__col">{matrix.cols[e.j] ?? e.j}</td>
                    <td className="gs-sparse__entry" title={e.text}>
                      {t ? (
                        <EntryBody
                          entry={entryInfo(t, e.text)}
                          label={`${name}[${matrix.rows[e.i] ?? String(e.i)}, ${matrix.cols[e.j] ?? String(e.j)}]`}
                        />
                      ) : (
                        <code>{e.text}</code>
                      )}
                    </td>
                  </tr>
                );
              })}
            </tbody>
          </table>
        </div>
        {filter.shown.total === 0 ? <p className="gs-hint">No entry matches.</p> : null}
      </div>
    </div>
  );
}
