// Large matrices as their nonzeros (issue 9, "sparse answers"): the service sends a matrix with
// more than ~10,000 entries as `{shape, entries: [[i, j, value], ...]}`; the editor shows such a
// matrix (and a dense one too large for a table) as a sparsity picture with zoom and a list of
// nonzeros. Pure logic, no React: normalising either form, density, binning for the picture,
// zoom windows, the entry under a pixel, the list (filter, pages) and the copy texts.
import { cooText, displayNumber, pyFloat } from './format';
import type { DenseNumeric, MatrixOut, SparseNumeric, SparseSymbolic } from './types';

/** One nonzero entry: row, column (0-based) and its value (null: no value). */
export interface Nonzero {
  i: number;
  j: number;
  v: number | null;
}

/** The nonzeros of a matrix, row-major, with a row index (CSR-like) for lookups. */
export interface NonzeroList {
  rows: number;
  cols: number;
  entries: Nonzero[];
  /** entries of row r are entries[rowStart[r] .. rowStart[r + 1]) */
  rowStart: Int32Array;
}

export function isSparseNumeric(x: MatrixOut['numeric']): x is SparseNumeric {
  return x !== null && !Array.isArray(x);
}

export function isSparseSymbolic(x: MatrixOut['symbolic']): x is SparseSymbolic {
  return x !== null && !Array.isArray(x);
}

/** The numeric part as a dense array (null when absent or sparse). */
export function denseNumeric(m: Pick<MatrixOut, 'numeric'>): DenseNumeric | null {
  return Array.isArray(m.numeric) ? m.numeric : null;
}

/** Every sympy text of the symbolic part, dense or sparse (zeros of a sparse form are absent). */
export function* symbolicTexts(symbolic: MatrixOut['symbolic']): Generator<string> {
  if (symbolic === null) return;
  if (Array.isArray(symbolic)) {
    for (const row of symbolic) yield* row;
  } else {
    for (const e of symbolic.entries) yield e[2];
  }
}

function byRowCol(a: Nonzero, b: Nonzero): number {
  return a.i - b.i || a.j - b.j;
}

function withRowIndex(rows: number, cols: number, entries: Nonzero[]): NonzeroList {
  const rowStart = new Int32Array(rows + 1);
  for (const e of entries) rowStart[e.i + 1] = (rowStart[e.i + 1] ?? 0) + 1;
  for (let r = 0; r < rows; r++) rowStart[r + 1] = (rowStart[r + 1] ?? 0) + (rowStart[r] ?? 0);
  return { rows, cols, entries, rowStart };
}

/**
 * The nonzeros of the numeric part, dense or sparse (a missing value counts as nonzero: it is not
 * known to be 0). Entries of a sparse form outside its shape are dropped; duplicates keep the last.
 */
export function numericNonzeros(m: Pick<MatrixOut, 'rows' | 'cols' | 'numeric'>): NonzeroList | null {
  const numeric = m.numeric;
  if (numeric === null) return null;
  if (Array.isArray(numeric)) {
    const entries: Nonzero[] = [];
    numeric.forEach((row, i) => {
      row.forEach((v, j) => {
        if (v !== 0) entries.push({ i, j, v });
      });
    });
    return withRowIndex(m.rows.length, m.cols.length, entries);
  }
  const [rows, cols] = numeric.shape;
  const seen = new Map<number, Nonzero>();
  for (const [i, j, v] of numeric.entries) {
    if (!Number.isInteger(i) || !Number.isInteger(j) || i < 0 || j < 0 || i >= rows || j >= cols) continue;
    if (v === 0) {
      seen.delete(i * cols + j);
      continue;
    }
    seen.set(i * cols + j, { i, j, v });
  }
  const entries = [...seen.values()];
  // the service sends them row-major; sort only when they are not
  const sorted = entries.every((e, k) => {
    const prev = entries[k - 1];
    return prev === undefined || byRowCol(prev, e) < 0;
  });
  if (!sorted) entries.sort(byRowCol);
  return withRowIndex(rows, cols, entries);
}

/** One nonzero symbolic entry: its sympy text. */
export interface SymbolicNonzero {
  i: number;
  j: number;
  text: string;
}

/** The entries of the symbolic part that are not "0", row-major. */
export function symbolicNonzeros(m: Pick<MatrixOut, 'symbolic'>): SymbolicNonzero[] {
  const s = m.symbolic;
  if (s === null) return [];
  const out: SymbolicNonzero[] = [];
  if (Array.isArray(s)) {
    s.forEach((row, i) => {
      row.forEach((text, j) => {
        if (text !== '0') out.push({ i, j, text });
      });
    });
    return out;
  }
  for (const [i, j, text] of s.entries) if (text !== '0') out.push({ i, j, text });
  return out.sort((a, b) => a.i - b.i || a.j - b.j);
}

/** Fraction of entries that are nonzero (0 for an empty matrix). */
export function density(nnz: number, rows: number, cols: number): number {
  const total = rows * cols;
  return total > 0 ? nnz / total : 0;
}

const count = (n: number) => n.toLocaleString('en-US');

/** A density as a percentage: 0.98%, 12.3%, 100%, <0.01%. */
export function percent(d: number): string {
  if (d <= 0) return '0%';
  if (d >= 1) return '100%';
  const p = d * 100;
  if (p < 0.01) return '<0.01%';
  return `${p < 10 ? p.toFixed(2) : p.toFixed(1)}%`;
}

/** "272,169 entries, 2,667 nonzero (0.98%)". */
export function sparsitySummary(rows: number, cols: number, nnz: number): string {
  return `${count(rows * cols)} entries, ${count(nnz)} nonzero (${percent(density(nnz, rows, cols))})`;
}

// ---- which view ---------------------------------------------------------------------------------

/** A dense numeric matrix is a table up to this many columns and cells; above, a sparsity picture. */
export const TABLE_MAX_COLS = 60;
export const TABLE_MAX_CELLS = 4_000;

/** Whether the numeric part is shown as a sparsity picture (sparse, or too large for a table). */
export function usesSparseView(m: Pick<MatrixOut, 'rows' | 'cols' | 'numeric'>): boolean {
  if (m.numeric === null) return false;
  if (isSparseNumeric(m.numeric)) return true;
  return m.cols.length > TABLE_MAX_COLS || m.rows.length * m.cols.length > TABLE_MAX_CELLS;
}

// ---- zoom windows -------------------------------------------------------------------------------

/** The part of the matrix shown: rows row0 .. row0 + rows - 1, columns col0 .. col0 + cols - 1. */
export interface ZoomWindow {
  row0: number;
  col0: number;
  rows: number;
  cols: number;
}

export function fullWindow(rows: number, cols: number): ZoomWindow {
  return { row0: 0, col0: 0, rows, cols };
}

function clampInt(x: number, lo: number, hi: number): number {
  return Math.max(lo, Math.min(hi, Math.round(x)));
}

/** The window moved so that it lies inside the matrix (its size kept, at most the matrix). */
export function clampWindow(w: ZoomWindow, rows: number, cols: number): ZoomWindow {
  const r = clampInt(w.rows, Math.min(1, rows), rows);
  const c = clampInt(w.cols, Math.min(1, cols), cols);
  return { rows: r, cols: c, row0: clampInt(w.row0, 0, rows - r), col0: clampInt(w.col0, 0, cols - c) };
}

/** The smallest window zoom goes to (a few cells, so that single entries are large). */
export const MIN_WINDOW = 8;

/**
 * Zoom by `factor` (> 1 in, < 1 out) about a point given as fractions (0..1) of the window's
 * height and width (the centre by default): that point stays where it is on the picture.
 */
export function zoomWindow(
  w: ZoomWindow,
  rows: number,
  cols: number,
  factor: number,
  at: { y: number; x: number } = { y: 0.5, x: 0.5 },
): ZoomWindow {
  const size = (n: number, full: number) => clampInt(n / factor, Math.min(MIN_WINDOW, full), full);
  const r = size(w.rows, rows);
  const c = size(w.cols, cols);
  const row0 = w.row0 + at.y * w.rows - at.y * r;
  const col0 = w.col0 + at.x * w.cols - at.x * c;
  return clampWindow({ row0, col0, rows: r, cols: c }, rows, cols);
}

/** Pan by fractions of the window (e.g. 0.25 of its height down). */
export function panWindow(w: ZoomWindow, rows: number, cols: number, dy: number, dx: number): ZoomWindow {
  const stepR = dy === 0 ? 0 : Math.sign(dy) * Math.max(1, Math.round(Math.abs(dy) * w.rows));
  const stepC = dx === 0 ? 0 : Math.sign(dx) * Math.max(1, Math.round(Math.abs(dx) * w.cols));
  return clampWindow({ ...w, row0: w.row0 + stepR, col0: w.col0 + stepC }, rows, cols);
}

/** The window of a box dragged on the picture, its corners as fractions (0..1) of the window. */
export function boxWindow(
  w: ZoomWindow,
  rows: number,
  cols: number,
  a: { y: number; x: number },
  b: { y: number; x: number },
): ZoomWindow {
  const r0 = Math.floor(w.row0 + Math.min(a.y, b.y) * w.rows);
  const r1 = Math.ceil(w.row0 + Math.max(a.y, b.y) * w.rows);
  const c0 = Math.floor(w.col0 + Math.min(a.x, b.x) * w.cols);
  const c1 = Math.ceil(w.col0 + Math.max(a.x, b.x) * w.cols);
  const minR = Math.min(MIN_WINDOW, rows);
  const minC = Math.min(MIN_WINDOW, cols);
  const rr = Math.max(minR, r1 - r0);
  const cc = Math.max(minC, c1 - c0);
  // a box smaller than the minimum grows about its centre
  return clampWindow(
    { row0: Math.round((r0 + r1) / 2 - rr / 2), col0: Math.round((c0 + c1) / 2 - cc / 2), rows: rr, cols: cc },
    rows,
    cols,
  );
}

/** How far the window is zoomed in: the larger of full/shown over rows and columns (1: all of it). */
export function zoomLevel(w: ZoomWindow, rows: number, cols: number): number {
  return Math.max(rows / Math.max(1, w.rows), cols / Math.max(1, w.cols));
}

// ---- the raster of the picture -----------------------------------------------------------------

/** The largest raster, in bins per side: a window larger than this puts several cells in a bin. */
export const MAX_BINS = 512;

/** Nonzeros binned into a raster of the window: per bin, how many positive, negative, missing. */
export interface Raster {
  window: ZoomWindow;
  binRows: number;
  binCols: number;
  /** cells per bin (fractional when the window does not divide evenly) */
  cellsPerBin: number;
  positive: Uint32Array;
  negative: Uint32Array;
  missing: Uint32Array;
  /** the largest |value| in the bin */
  maxAbs: Float64Array;
  /** the largest |value| of the whole window */
  peak: number;
  /** nonzeros inside the window */
  inside: number;
}

/** Which bin a row (or column) of the window falls in. */
function binOf(offset: number, size: number, bins: number): number {
  return Math.min(bins - 1, Math.floor((offset * bins) / size));
}

export function rasterize(list: NonzeroList, w: ZoomWindow, maxBins = MAX_BINS): Raster {
  const binRows = Math.max(1, Math.min(w.rows, maxBins));
  const binCols = Math.max(1, Math.min(w.cols, maxBins));
  const n = binRows * binCols;
  const positive = new Uint32Array(n);
  const negative = new Uint32Array(n);
  const missing = new Uint32Array(n);
  const maxAbs = new Float64Array(n);
  let peak = 0;
  let inside = 0;
  const r1 = Math.min(list.rows, w.row0 + w.rows);
  for (let r = Math.max(0, w.row0); r < r1; r++) {
    const start = list.rowStart[r] ?? 0;
    const end = list.rowStart[r + 1] ?? start;
    const by = binOf(r - w.row0, w.rows, binRows);
    for (let k = firstAtOrAfter(list, start, end, w.col0); k < end; k++) {
      const e = list.entries[k];
      if (!e || e.j >= w.col0 + w.cols) break;
      const b = by * binCols + binOf(e.j - w.col0, w.cols, binCols);
      inside++;
      if (e.v === null || Number.isNaN(e.v)) {
        missing[b] = (missing[b] ?? 0) + 1;
        continue;
      }
      if (e.v > 0) positive[b] = (positive[b] ?? 0) + 1;
      else negative[b] = (negative[b] ?? 0) + 1;
      const a = Math.abs(e.v);
      if (a > (maxAbs[b] ?? 0)) maxAbs[b] = a;
      if (a > peak) peak = a;
    }
  }
  return {
    window: w,
    binRows,
    binCols,
    cellsPerBin: (w.rows / binRows) * (w.cols / binCols),
    positive,
    negative,
    missing,
    maxAbs,
    peak,
    inside,
  };
}

/** The first index in entries[start..end) (one row, sorted by column) with column >= col. */
function firstAtOrAfter(list: NonzeroList, start: number, end: number, col: number): number {
  let lo = start;
  let hi = end;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if ((list.entries[mid]?.j ?? col) < col) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/** The value at (i, j): the nonzero, or 0. */
export function valueAt(list: NonzeroList, i: number, j: number): number | null {
  if (i < 0 || i >= list.rows || j < 0 || j >= list.cols) return 0;
  const start = list.rowStart[i] ?? 0;
  const end = list.rowStart[i + 1] ?? start;
  const k = firstAtOrAfter(list, start, end, j);
  const e = list.entries[k];
  return k < end && e?.j === j ? e.v : 0;
}

/** The cells a point of the picture (fractions 0..1 of its height and width) covers. */
export interface CellRange {
  row0: number;
  row1: number;
  col0: number;
  col1: number;
}

/** The rows and columns under a point of the picture: one cell, or the cells of its bin. */
export function cellsAt(r: Pick<Raster, 'window' | 'binRows' | 'binCols'>, y: number, x: number): CellRange | null {
  if (!(y >= 0 && y < 1 && x >= 0 && x < 1)) return null;
  const w = r.window;
  const by = Math.floor(y * r.binRows);
  const bx = Math.floor(x * r.binCols);
  const row0 = w.row0 + Math.ceil((by * w.rows) / r.binRows);
  const row1 = w.row0 + Math.ceil(((by + 1) * w.rows) / r.binRows) - 1;
  const col0 = w.col0 + Math.ceil((bx * w.cols) / r.binCols);
  const col1 = w.col0 + Math.ceil(((bx + 1) * w.cols) / r.binCols) - 1;
  return { row0, row1: Math.max(row0, row1), col0, col1: Math.max(col0, col1) };
}

/** What a pointer on the picture shows: the entry there, or, for a bin of several cells, its nonzeros. */
export interface Readout {
  cells: CellRange;
  /** the entry shown: the only cell, else the bin's largest nonzero (or its first cell) */
  i: number;
  j: number;
  v: number | null;
  /** nonzeros in the bin */
  nonzeros: number;
}

export function readoutAt(list: NonzeroList, r: Raster, y: number, x: number): Readout | null {
  const cells = cellsAt(r, y, x);
  if (!cells) return null;
  if (cells.row0 === cells.row1 && cells.col0 === cells.col1) {
    const v = valueAt(list, cells.row0, cells.col0);
    return { cells, i: cells.row0, j: cells.col0, v, nonzeros: v === 0 ? 0 : 1 };
  }
  let best: Nonzero | null = null;
  let nonzeros = 0;
  for (let i = cells.row0; i <= cells.row1; i++) {
    const start = list.rowStart[i] ?? 0;
    const end = list.rowStart[i + 1] ?? start;
    for (let k = firstAtOrAfter(list, start, end, cells.col0); k < end; k++) {
      const e = list.entries[k];
      if (!e || e.j > cells.col1) break;
      nonzeros++;
      if (!best || Math.abs(e.v ?? 0) > Math.abs(best.v ?? 0)) best = e;
    }
  }
  if (best) return { cells, i: best.i, j: best.j, v: best.v, nonzeros };
  return { cells, i: cells.row0, j: cells.col0, v: 0, nonzeros };
}

// ---- the list of nonzeros -----------------------------------------------------------------------

/** The nonzeros whose row and column labels contain the filter texts (case-insensitive). */
export function filterNonzeros<T extends { i: number; j: number }>(
  entries: readonly T[],
  rowLabels: readonly string[],
  colLabels: readonly string[],
  rowFilter: string,
  colFilter: string,
): readonly T[] {
  const rf = rowFilter.trim().toLowerCase();
  const cf = colFilter.trim().toLowerCase();
  if (!rf && !cf) return entries;
  const rowOk = rf ? rowLabels.map((l) => l.toLowerCase().includes(rf)) : null;
  const colOk = cf ? colLabels.map((l) => l.toLowerCase().includes(cf)) : null;
  return entries.filter((e) => (rowOk ? rowOk[e.i] === true : true) && (colOk ? colOk[e.j] === true : true));
}

/** A page of a list: its items, where they start, how many pages. */
export interface Page<T> {
  items: readonly T[];
  page: number;
  pages: number;
  first: number;
  total: number;
}

export const PAGE_SIZE = 100;

export function pageOf<T>(list: readonly T[], page: number, size = PAGE_SIZE): Page<T> {
  const pages = Math.max(1, Math.ceil(list.length / size));
  const p = Math.max(0, Math.min(pages - 1, Math.floor(page)));
  const first = p * size;
  return { items: list.slice(first, first + size), page: p, pages, first, total: list.length };
}

/** "101–200 of 2,667" (or "none"). */
export function pageRange(p: Pick<Page<unknown>, 'first' | 'items' | 'total'>): string {
  if (p.total === 0) return 'none';
  return `${count(p.first + 1)}–${count(p.first + p.items.length)} of ${count(p.total)}`;
}

/** A line of the list: the labels and the value as shown. */
export function nonzeroLine(e: Nonzero, rowLabels: readonly string[], colLabels: readonly string[]) {
  return {
    row: rowLabels[e.i] ?? String(e.i),
    col: colLabels[e.j] ?? String(e.j),
    value: displayNumber(e.v),
    exact: e.v === null ? 'no value' : pyFloat(e.v),
  };
}

// ---- copies -------------------------------------------------------------------------------------

/** The sparse form of the numeric part: what the service sends for a large matrix. */
export function sparseNumeric(list: NonzeroList): SparseNumeric {
  return { shape: [list.rows, list.cols], entries: list.entries.map((e) => [e.i, e.j, e.v]) };
}

/** "Copy JSON" of a sparse view: labels and the sparse numeric (and symbolic) form. */
export function sparseJson(m: MatrixOut, list: NonzeroList): string {
  const symbolic =
    m.symbolic === null || isSparseSymbolic(m.symbolic)
      ? m.symbolic
      : { shape: [m.rows.length, m.cols.length], entries: symbolicNonzeros(m).map((e) => [e.i, e.j, e.text]) };
  return JSON.stringify({
    format: 'sparse',
    rows: m.rows,
    cols: m.cols,
    latex: m.latex,
    numeric: sparseNumeric(list),
    symbolic,
  });
}

/**
 * "Copy NumPy" of a sparse view: a scipy COO array,
 * `scipy.sparse.coo_array((data, (rows, cols)), shape=(r, c))` (missing values as np.nan).
 */
export function cooNumpy(list: NonzeroList): string {
  return cooText([list.rows, list.cols], sparseNumeric(list).entries);
}
