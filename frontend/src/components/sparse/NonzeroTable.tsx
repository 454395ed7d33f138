import { nonzeroLine, type Nonzero, type NonzeroList } from '../../model/sparse';
import type { MatrixOut } from '../../model/types';
import { FilterBar } from './FilterBar';
import { useEntryFilter } from './useEntryFilter';

/** The list of nonzeros of a matrix's numbers: filters by label, pages of 100. */
export function NonzeroTable({
  name,
  matrix,
  list,
  onShow,
}: {
  name: string;
  matrix: MatrixOut;
  list: NonzeroList;
  onShow: (e: Nonzero) => void;
}) {
  const filter = useEntryFilter<Nonzero>(list.entries, matrix);
  return (
    <div className="gs-sparse__list">
      <FilterBar name={name} what="nonzeros" filter={filter} />
      <div className="gs-sparse__scroll">
        <table className="gs-table gs-sparse__table" aria-label={`${name} nonzeros`}>
          <thead>
            <tr>
              <th scope="col">row</th>
              <th scope="col">column</th>
              <th scope="col">value</th>
            </tr>
          </thead>
          <tbody>
            {filter.shown.items.map((e) => {
              const line = nonzeroLine(e, matrix.rows, matrix.cols);
              return (
                <tr key={`${String(e.i)},${String(e.j)}`} data-row={e.i} data-col={e.j}>
                  <th scope="row">
                    <button
                      type="button"
                      className="gs-sparse__show"
                      title={`Show ${name}[${line.row}, ${line.col}] in the picture`}
                      onClick={() => {
                        onShow(e);
                      }}
                    >
                      {line.row}
                    </button>
                  </th>
                  <td className="gs-sparse__col">{line.col}</td>
                  <td title={line.exact}>{line.value}</td>
                </tr>
              );
            })}
          </tbody>
        </table>
      </div>
      {filter.shown.total === 0 ? <p className="gs-hint">No nonzero entry matches.</p> : null}
    </div>
  );
}
