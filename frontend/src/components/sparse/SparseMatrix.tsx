// A large matrix (sent sparse by the service, or dense but too large for a table) as a sparsity
// picture with zoom, the entry under the pointer, and a list of its nonzeros (issue 9).
import { useCallback, useState } from 'react';
import { clampWindow, fullWindow, sparsitySummary, valueAt, type Nonzero, type NonzeroList, type Readout, type ZoomWindow } from '../../model/sparse';
import type { MatrixOut } from '../../model/types';
import { NonzeroTable } from './NonzeroTable';
import { SHOW_CELLS } from './picture';
import { SparsityPicture } from './SparsityPicture';

/** The numeric body of a large matrix: summary, sparsity picture, list of nonzeros. */
export function SparseMatrix({ name, matrix, list }: { name: string; matrix: MatrixOut; list: NonzeroList }) {
  // the zoom window and the kept readout; a new result of another shape starts from the whole matrix
  const shape = `${String(list.rows)}x${String(list.cols)}`;
  const [view, setView] = useState<{ shape: string; win: ZoomWindow; pinned: Readout | null }>(() => ({
    shape,
    win: fullWindow(list.rows, list.cols),
    pinned: null,
  }));
  const current = view.shape === shape ? view : { shape, win: fullWindow(list.rows, list.cols), pinned: null };
  const { win } = current;
  // a kept readout shows the value of this result
  const pinned = current.pinned && {
    ...current.pinned,
    v:
      current.pinned.cells.row0 === current.pinned.cells.row1 && current.pinned.cells.col0 === current.pinned.cells.col1
        ? valueAt(list, current.pinned.i, current.pinned.j)
        : current.pinned.v,
  };
  const setWin = useCallback(
    (w: ZoomWindow) => {
      setView((v) => ({ shape, win: w, pinned: v.shape === shape ? v.pinned : null }));
    },
    [shape],
  );
  const setPinned = useCallback(
    (r: Readout | null) => {
      setView((v) => ({ shape, win: v.shape === shape ? v.win : fullWindow(list.rows, list.cols), pinned: r }));
    },
    [shape, list.rows, list.cols],
  );
  // a line of the list: the picture zoomed to it, the entry kept in the readout
  const show = (e: Nonzero) => {
    const side = Math.min(SHOW_CELLS, Math.max(list.rows, list.cols));
    const w = clampWindow(
      { row0: e.i - Math.floor(side / 2), col0: e.j - Math.floor(side / 2), rows: side, cols: side },
      list.rows,
      list.cols,
    );
    setView({
      shape,
      win: w,
      pinned: { cells: { row0: e.i, row1: e.i, col0: e.j, col1: e.j }, i: e.i, j: e.j, v: e.v, nonzeros: 1 },
    });
  };
  return (
    <div className="gs-sparse" data-testid={`sparse-${name}`}>
      <p
        className="gs-sparse__summary"
        id={`gs-sparse-summary-${name}`}
        data-testid={`sparse-summary-${name}`}
        data-nonzeros={list.entries.length}
      >
        {sparsitySummary(list.rows, list.cols, list.entries.length)}
        {matrix.format === 'sparse' ? ' · sent sparse by the service' : ' · too large for a table'}
      </p>
      <div className="gs-sparse__body">
        <SparsityPicture
          name={name}
          matrix={matrix}
          list={list}
          win={win}
          setWin={setWin}
          pinned={pinned}
          setPinned={setPinned}
        />
        <NonzeroTable name={name} matrix={matrix} list={list} onShow={show} />
      </div>
    </div>
  );
}
