import { describe, expect, it } from 'vitest';
import { matrixFileText } from './files';
import { toNumpy } from './format';
import { referencedDefinitions, symbolicLayout } from './latex';
import {
  boxWindow,
  cellsAt,
  clampWindow,
  cooNumpy,
  density,
  filterNonzeros,
  fullWindow,
  nonzeroLine,
  numericNonzeros,
  pageOf,
  pageRange,
  panWindow,
  percent,
  rasterize,
  readoutAt,
  sparseJson,
  sparsitySummary,
  symbolicNonzeros,
  usesSparseView,
  valueAt,
  zoomLevel,
  zoomWindow,
} from './sparse';
import type { MatrixOut } from './types';

const labels = (prefix: string, n: number) => Array.from({ length: n }, (_, k) => `${prefix}${String(k + 1)}`);

function dense(numeric: (number | null)[][]): MatrixOut {
  return {
    format: 'dense',
    rows: labels('r', numeric.length),
    cols: labels('c', numeric[0]?.length ?? 0),
    symbolic: null,
    latex: null,
    numeric,
  };
}

/** A banded n x n matrix (tridiagonal: 2 on the diagonal, -1 beside it), sparse as the service sends it. */
function band(n: number): MatrixOut {
  const entries: [number, number, number][] = [];
  for (let i = 0; i < n; i++) {
    if (i > 0) entries.push([i, i - 1, -1]);
    entries.push([i, i, 2]);
    if (i < n - 1) entries.push([i, i + 1, -1]);
  }
  return {
    format: 'sparse',
    rows: labels('w_s', n),
    cols: labels('w_s', n),
    symbolic: { shape: [n, n], entries: entries.map(([i, j, v]) => [i, j, String(v)]) },
    latex: null,
    numeric: { shape: [n, n], entries },
  };
}

describe('normalising to nonzeros', () => {
  it('takes the nonzeros of a dense matrix, row-major, a missing value included', () => {
    const list = numericNonzeros(
      dense([
        [0, 1.5],
        [null, 0],
        [0, -2],
      ]),
    );
    expect(list?.entries).toEqual([
      { i: 0, j: 1, v: 1.5 },
      { i: 1, j: 0, v: null },
      { i: 2, j: 1, v: -2 },
    ]);
    expect(Array.from(list?.rowStart ?? [])).toEqual([0, 1, 2, 3]);
  });

  it('reads the sparse form the same way: sorted, zeros, out-of-shape entries and duplicates dropped', () => {
    const m: MatrixOut = {
      format: 'sparse',
      rows: labels('r', 3),
      cols: labels('c', 2),
      symbolic: null,
      latex: null,
      numeric: {
        shape: [3, 2],
        entries: [
          [2, 1, -2],
          [0, 1, 1],
          [1, 0, null],
          [0, 0, 0],
          [5, 0, 3],
          [0, 1, 1.5],
        ],
      },
    };
    expect(numericNonzeros(m)?.entries).toEqual(
      numericNonzeros(
        dense([
          [0, 1.5],
          [null, 0],
          [0, -2],
        ]),
      )?.entries,
    );
  });

  it('has no nonzeros without numbers, and symbolic nonzeros skip "0"', () => {
    expect(numericNonzeros({ ...dense([[1]]), numeric: null })).toBeNull();
    expect(
      symbolicNonzeros({
        symbolic: [
          ['0', 'J_1'],
          ['k', '0'],
        ],
      }),
    ).toEqual([
      { i: 0, j: 1, text: 'J_1' },
      { i: 1, j: 0, text: 'k' },
    ]);
    expect(symbolicNonzeros(band(3)).map((e) => e.text)).toEqual(['2', '-1', '-1', '2', '-1', '-1', '2']);
  });

  it('finds values by (row, column)', () => {
    const list = numericNonzeros(band(50));
    if (!list) throw new Error('no list');
    expect(valueAt(list, 10, 10)).toBe(2);
    expect(valueAt(list, 10, 11)).toBe(-1);
    expect(valueAt(list, 10, 12)).toBe(0);
    expect(valueAt(list, 99, 0)).toBe(0);
  });
});

describe('density and summary', () => {
  it('writes the summary as the issue does', () => {
    expect(sparsitySummary(9, 30_241, 2667)).toBe('272,169 entries, 2,667 nonzero (0.98%)');
    expect(density(0, 0, 0)).toBe(0);
    expect(percent(1)).toBe('100%');
    expect(percent(0.5)).toBe('50.0%');
    expect(percent(1e-6)).toBe('<0.01%');
    expect(percent(0)).toBe('0%');
  });

  it('shows a sparse or a too large dense matrix as a picture, a small dense one as a table', () => {
    expect(usesSparseView(band(5))).toBe(true);
    expect(usesSparseView(dense([[1, 2]]))).toBe(false);
    expect(usesSparseView(dense(Array.from({ length: 2 }, () => new Array<number>(61).fill(0))))).toBe(true);
    expect(usesSparseView(dense(Array.from({ length: 100 }, () => new Array<number>(41).fill(0))))).toBe(true);
    expect(usesSparseView(dense(Array.from({ length: 100 }, () => new Array<number>(40).fill(0))))).toBe(false);
    expect(usesSparseView({ ...band(5), numeric: null })).toBe(false);
  });
});

describe('zoom windows', () => {
  it('zooms about the centre or a point, never past the matrix or below a few cells', () => {
    const full = fullWindow(1000, 500);
    expect(zoomWindow(full, 1000, 500, 2)).toEqual({ row0: 250, col0: 125, rows: 500, cols: 250 });
    // about the top left corner: it stays put
    expect(zoomWindow(full, 1000, 500, 4, { y: 0, x: 0 })).toEqual({ row0: 0, col0: 0, rows: 250, cols: 125 });
    expect(zoomWindow(full, 1000, 500, 0.5)).toEqual(full);
    let w = full;
    for (let k = 0; k < 20; k++) w = zoomWindow(w, 1000, 500, 2);
    expect(w.rows).toBe(8);
    expect(w.cols).toBe(8);
    expect(zoomLevel(w, 1000, 500)).toBe(125);
    // a matrix smaller than the minimum window keeps its size
    expect(zoomWindow(fullWindow(3, 100), 3, 100, 100)).toMatchObject({ rows: 3, cols: 8 });
  });

  it('pans by a fraction of the window, clamped to the matrix', () => {
    const w = { row0: 0, col0: 0, rows: 100, cols: 100 };
    expect(panWindow(w, 1000, 1000, 0.25, 0)).toEqual({ row0: 25, col0: 0, rows: 100, cols: 100 });
    expect(panWindow(w, 1000, 1000, -0.25, -1)).toEqual(w);
    expect(panWindow({ ...w, row0: 890 }, 1000, 1000, 1, 0).row0).toBe(900);
    // at least one row per step
    expect(panWindow({ row0: 0, col0: 0, rows: 2, cols: 2 }, 10, 10, 0.25, 0.25)).toMatchObject({ row0: 1, col0: 1 });
    expect(clampWindow({ row0: -5, col0: 990, rows: 20, cols: 20 }, 1000, 1000)).toEqual({
      row0: 0,
      col0: 980,
      rows: 20,
      cols: 20,
    });
  });

  it('zooms into a dragged box (either direction), at least a few cells', () => {
    const full = fullWindow(100, 200);
    expect(boxWindow(full, 100, 200, { y: 0.5, x: 0.5 }, { y: 0.1, x: 0.1 })).toEqual({
      row0: 10,
      col0: 20,
      rows: 40,
      cols: 80,
    });
    expect(boxWindow(full, 100, 200, { y: 0.5, x: 0.5 }, { y: 0.5, x: 0.5 })).toMatchObject({ rows: 8, cols: 8 });
  });
});

describe('the raster', () => {
  it('bins a large window into at most maxBins per side and counts by sign', () => {
    const list = numericNonzeros(band(2000));
    if (!list) throw new Error('no list');
    const r = rasterize(list, fullWindow(2000, 2000), 512);
    expect([r.binRows, r.binCols]).toEqual([512, 512]);
    expect(r.inside).toBe(list.entries.length);
    const pos = r.positive.reduce((a, b) => a + b, 0);
    const neg = r.negative.reduce((a, b) => a + b, 0);
    expect(pos).toBe(2000);
    expect(neg).toBe(2 * 1999);
    expect(r.peak).toBe(2);
    // the diagonal lies in the diagonal bins only
    for (let b = 0; b < 512; b++) expect(r.positive[b * 512 + b]).toBeGreaterThan(0);
    expect(r.positive[511]).toBe(0);
  });

  it('one bin per cell when zoomed in, only the window counted', () => {
    const list = numericNonzeros(band(100));
    if (!list) throw new Error('no list');
    const w = { row0: 10, col0: 10, rows: 5, cols: 5 };
    const r = rasterize(list, w);
    expect([r.binRows, r.binCols, r.cellsPerBin]).toEqual([5, 5, 1]);
    expect(r.inside).toBe(5 + 4 + 4);
    expect(r.positive[0]).toBe(1);
    expect(r.negative[1]).toBe(1);
    expect(r.negative[2]).toBe(0);
  });

  it('reads the entry under a point: one cell, or the largest of a bin', () => {
    const list = numericNonzeros(band(100));
    if (!list) throw new Error('no list');
    const zoomed = rasterize(list, { row0: 10, col0: 10, rows: 5, cols: 5 });
    // the middle of the second cell of the first row: (10, 11) = -1
    expect(readoutAt(list, zoomed, 0.1, 0.3)).toMatchObject({ i: 10, j: 11, v: -1, nonzeros: 1 });
    expect(readoutAt(list, zoomed, 0.1, 0.9)).toMatchObject({ i: 10, j: 14, v: 0, nonzeros: 0 });
    expect(readoutAt(list, zoomed, 1.2, 0.5)).toBeNull();
    const binned = rasterize(list, fullWindow(100, 100), 10);
    expect(cellsAt(binned, 0.05, 0.05)).toEqual({ row0: 0, row1: 9, col0: 0, col1: 9 });
    expect(readoutAt(list, binned, 0.05, 0.05)).toMatchObject({ i: 0, j: 0, v: 2, nonzeros: 10 + 9 + 9 });
    expect(readoutAt(list, binned, 0.05, 0.95)).toMatchObject({ nonzeros: 0, v: 0 });
  });
});

describe('the list of nonzeros', () => {
  const m = band(300);
  const list = numericNonzeros(m);
  if (!list) throw new Error('no list');

  it('filters by row and column label text, case-insensitively', () => {
    const rows = filterNonzeros(list.entries, m.rows, m.cols, 'W_S12', '');
    // w_s12 and w_s120..w_s129: 11 rows of 3 entries
    expect(rows.length).toBe(33);
    const both = filterNonzeros(list.entries, m.rows, m.cols, 'w_s12', 'w_s13');
    // rows w_s12, w_s120..w_s129 and columns w_s13, w_s130..w_s139 meet on the band only twice
    expect(both.map((e) => [e.i, e.j])).toEqual([
      [11, 12],
      [128, 129],
    ]);
    expect(filterNonzeros(list.entries, m.rows, m.cols, ' ', '')).toBe(list.entries);
  });

  it('pages 10^5 entries without copying them all', () => {
    const big = numericNonzeros(band(40_000));
    if (!big) throw new Error('no list');
    expect(big.entries.length).toBe(119_998);
    const p = pageOf(big.entries, 3);
    expect(p.items.length).toBe(100);
    expect(p.first).toBe(300);
    expect(p.pages).toBe(1200);
    expect(pageRange(p)).toBe('301–400 of 119,998');
    expect(pageOf(big.entries, 5000).page).toBe(1199);
    expect(pageRange(pageOf([], 0))).toBe('none');
  });

  it('formats a line with labels and the value', () => {
    expect(nonzeroLine({ i: 2, j: 1, v: -1 / 3 }, m.rows, m.cols)).toEqual({
      row: 'w_s3',
      col: 'w_s2',
      value: '-0.333333',
      exact: '-0.3333333333333333',
    });
    expect(nonzeroLine({ i: 0, j: 0, v: null }, ['a'], ['b']).value).toBe('—');
  });
});

describe('copies of the sparse form', () => {
  const m = band(3);
  const list = numericNonzeros(m);
  if (!list) throw new Error('no list');

  it('NumPy: a scipy COO array', () => {
    const text = cooNumpy(list);
    expect(text).toBe(
      'scipy.sparse.coo_array((np.array([2.0, -1.0, -1.0, 2.0, -1.0, -1.0, 2.0]),\n' +
        '                        (np.array([0, 0, 1, 1, 1, 2, 2]), np.array([0, 1, 0, 1, 2, 1, 2]))),\n' +
        '                       shape=(3, 3))',
    );
    expect(toNumpy(m)).toBe(text);
    expect(matrixFileText('A', m, 'numpy')).toBe(`import numpy as np\nimport scipy.sparse\n\nA = ${text}\n`);
  });

  it('JSON: the sparse form, also of a dense matrix', () => {
    const d = dense([
      [0, 1],
      [null, 0],
    ]);
    const dl = numericNonzeros(d);
    if (!dl) throw new Error('no list');
    expect(JSON.parse(sparseJson(d, dl))).toEqual({
      format: 'sparse',
      rows: ['r1', 'r2'],
      cols: ['c1', 'c2'],
      latex: null,
      symbolic: null,
      numeric: {
        shape: [2, 2],
        entries: [
          [0, 1, 1],
          [1, 0, null],
        ],
      },
    });
    expect((JSON.parse(sparseJson(m, list)) as MatrixOut).symbolic).toEqual(m.symbolic);
  });

  it('the symbolic helpers read the sparse form', () => {
    const defs = [{ name: 'Delta_1' }, { name: 'Delta_2' }];
    const s: MatrixOut = { ...m, symbolic: { shape: [3, 3], entries: [[0, 0, 'k/Delta_2']] } };
    expect(referencedDefinitions([s], defs)).toEqual([{ name: 'Delta_2' }]);
    expect(symbolicLayout(s).kind).toBe('none');
  });
});
