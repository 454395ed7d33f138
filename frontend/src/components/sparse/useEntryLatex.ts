import { useEffect, useState } from 'react';
import { splitMatrixLatex } from '../../model/latex';
import type { MatrixOut } from '../../model/types';
import { splitInWorker } from '../../tex/render';

const splits = new WeakMap<MatrixOut, string[][] | null>();

/** The matrix's LaTeX split into entries (in the worker), when it has LaTeX; null until then or without. */
export function useEntryLatex(matrix: MatrixOut): string[][] | null {
  const [, setDone] = useState(0);
  const latex = matrix.latex;
  const known = splits.get(matrix);
  useEffect(() => {
    if (known !== undefined || latex === null) return;
    let live = true;
    const rows = matrix.rows.length;
    const cols = matrix.cols.length;
    const split =
      latex.length <= 50_000
        ? Promise.resolve(splitMatrixLatex(latex, { rows, cols }))
        : splitInWorker(latex, rows, cols);
    void split.then((entries) => {
      splits.set(matrix, entries);
      if (live) setDone((n) => n + 1);
    });
    return () => {
      live = false;
    };
  }, [matrix, latex, known]);
  return known ?? null;
}
