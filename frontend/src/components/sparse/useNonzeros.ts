import { useMemo } from 'react';
import { numericNonzeros, type NonzeroList } from '../../model/sparse';
import type { MatrixOut } from '../../model/types';

const lists = new WeakMap<MatrixOut, NonzeroList | null>();

/** The nonzeros of a matrix's numbers (computed once per matrix). */
export function useNonzeros(matrix: MatrixOut): NonzeroList | null {
  return useMemo(() => {
    let list = lists.get(matrix);
    if (list === undefined) {
      list = numericNonzeros(matrix);
      lists.set(matrix, list);
    }
    return list;
  }, [matrix]);
}

