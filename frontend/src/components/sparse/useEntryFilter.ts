import { useMemo, useState } from 'react';
import { filterNonzeros, pageOf } from '../../model/sparse';
import type { MatrixOut } from '../../model/types';

/** Filters and paging of a list of entries by their labels. */
export function useEntryFilter<T extends { i: number; j: number }>(entries: readonly T[], matrix: MatrixOut) {
  const [rowFilter, setRowFilter] = useState('');
  const [colFilter, setColFilter] = useState('');
  const [page, setPage] = useState(0);
  const filtered = useMemo(
    () => filterNonzeros(entries, matrix.rows, matrix.cols, rowFilter, colFilter),
    [entries, matrix, rowFilter, colFilter],
  );
  const shown = pageOf(filtered, page);
  return { rowFilter, colFilter, setRowFilter, setColFilter, setPage, shown, filtered };
}

/** The state of useEntryFilter (for FilterBar). */
export type EntryFilter = ReturnType<typeof useEntryFilter>;
