// A large matrix (sent sparse by the service, or dense but too large for a table) as a sparsity
// picture with zoom, the entry under the pointer, and a list of its nonzeros (issue 9). The
// symbolic side of a sparse matrix is a list of its nonzero entries, each typeset lazily.
import { useCallback, useEffect, useMemo, useRef, useState, type KeyboardEvent, type PointerEvent } from 'react';
import { displayNumber } from '../model/format';
import { entryInfo, splitMatrixLatex } from '../model/latex';
import {
  boxWindow,
  clampWindow,
  filterNonzeros,
  fullWindow,
  nonzeroLine,
  numericNonzeros,
  pageOf,
  pageRange,
  panWindow,
  rasterize,
  readoutAt,
  sparsitySummary,
  symbolicNonzeros,
  zoomLevel,
  zoomWindow,
  type Nonzero,
  type NonzeroList,
  type Raster,
  type Readout,
  type SymbolicNonzero,
  valueAt,
  type ZoomWindow,
} from '../model/sparse';
import type { MatrixOut } from '../model/types';
import { splitInWorker } from '../tex/render';
import { EntryBody } from './MatrixView';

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

/** The largest side of the picture, in CSS pixels. */
const PICTURE_SIDE = 480;
/** The smallest side (a matrix of one column still gets a visible strip). */
const PICTURE_MIN_SIDE = 24;
const ZOOM_STEP = 2;
/** A line of the list shows its entry in a window of this many cells per side. */
const SHOW_CELLS = 24;
const WHEEL_STEP = 1.25;
/** Zoomed in to this many cells per side or fewer, the picture draws the cell grid. */
const GRID_CELLS = 64;

const COLOURS = {
  positive: [37, 99, 235],
  negative: [220, 38, 38],
  mixed: [124, 58, 237],
  missing: [100, 116, 139],
} as const;

/** The CSS size of the picture of a window: cells square, the longer side PICTURE_SIDE. */
function pictureSize(w: ZoomWindow): { width: number; height: number } {
  const scale = PICTURE_SIDE / Math.max(w.rows, w.cols, 1);
  return {
    width: Math.max(PICTURE_MIN_SIDE, Math.round(w.cols * scale)),
    height: Math.max(PICTURE_MIN_SIDE, Math.round(w.rows * scale)),
  };
}

/** Paler for smaller |value|: opacity over six decades below the window's largest value. */
function opacity(abs: number, peak: number): number {
  if (!(peak > 0) || !(abs > 0)) return 1;
  const decades = Math.log10(peak / abs);
  return Math.max(0.3, 1 - (0.7 * Math.min(decades, 6)) / 6);
}

function draw(canvas: HTMLCanvasElement, raster: Raster, width: number, height: number) {
  const dpr = window.devicePixelRatio || 1;
  canvas.width = Math.round(width * dpr);
  canvas.height = Math.round(height * dpr);
  const ctx = canvas.getContext('2d');
  if (!ctx) return;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, width, height);
  const { binRows, binCols } = raster;
  const bw = width / binCols;
  const bh = height / binRows;
  // a bin is at least one device pixel, so a single nonzero of a large matrix shows
  const minSide = 1 / dpr;
  const pad = bw > 6 && bh > 6 ? Math.min(bw, bh) * 0.08 : 0;
  for (let by = 0; by < binRows; by++) {
    for (let bx = 0; bx < binCols; bx++) {
      const b = by * binCols + bx;
      const pos = raster.positive[b] ?? 0;
      const neg = raster.negative[b] ?? 0;
      const miss = raster.missing[b] ?? 0;
      if (pos + neg + miss === 0) continue;
      const rgb = pos && neg ? COLOURS.mixed : pos ? COLOURS.positive : neg ? COLOURS.negative : COLOURS.missing;
      const alpha = pos + neg > 0 ? opacity(raster.maxAbs[b] ?? 0, raster.peak) : 1;
      ctx.fillStyle = `rgba(${String(rgb[0])}, ${String(rgb[1])}, ${String(rgb[2])}, ${alpha.toFixed(3)})`;
      ctx.fillRect(bx * bw + pad, by * bh + pad, Math.max(minSide, bw - 2 * pad), Math.max(minSide, bh - 2 * pad));
    }
  }
  const w = raster.window;
  if (w.rows <= GRID_CELLS && w.cols <= GRID_CELLS) {
    ctx.strokeStyle = 'rgba(148, 163, 184, 0.45)';
    ctx.lineWidth = 1 / dpr;
    ctx.beginPath();
    for (let r = 1; r < w.rows; r++) {
      const y = (r * height) / w.rows;
      ctx.moveTo(0, y);
      ctx.lineTo(width, y);
    }
    for (let c = 1; c < w.cols; c++) {
      const x = (c * width) / w.cols;
      ctx.moveTo(x, 0);
      ctx.lineTo(x, height);
    }
    ctx.stroke();
  }
}

interface Drag {
  start: { y: number; x: number };
  now: { y: number; x: number };
  moved: boolean;
}

function readoutText(name: string, matrix: MatrixOut, r: Readout): string {
  const rowL = (i: number) => matrix.rows[i] ?? String(i);
  const colL = (j: number) => matrix.cols[j] ?? String(j);
  const entry = `${name}[${rowL(r.i)}, ${colL(r.j)}] = ${displayNumber(r.v)}`;
  const where = `row ${String(r.i + 1)}, column ${String(r.j + 1)}`;
  const { row0, row1, col0, col1 } = r.cells;
  if (row0 === row1 && col0 === col1) return `${entry} (${where})`;
  const span = `rows ${String(row0 + 1)}–${String(row1 + 1)} × columns ${String(col0 + 1)}–${String(col1 + 1)}`;
  if (r.nonzeros === 0) return `${span}: all zero`;
  return `${span}: ${String(r.nonzeros)} nonzero${r.nonzeros === 1 ? '' : 's'}, the largest ${entry} (${where})`;
}

/** The sparsity picture of a matrix's numbers, with zoom and the entry under the pointer. */
function SparsityPicture({
  name,
  matrix,
  list,
  win,
  setWin,
  pinned,
  setPinned,
}: {
  name: string;
  matrix: MatrixOut;
  list: NonzeroList;
  win: ZoomWindow;
  setWin: (w: ZoomWindow) => void;
  pinned: Readout | null;
  setPinned: (r: Readout | null) => void;
}) {
  const { rows, cols } = list;
  const [hover, setHover] = useState<Readout | null>(null);
  const [drag, setDrag] = useState<Drag | null>(null);
  const canvasRef = useRef<HTMLCanvasElement | null>(null);
  const shown = useMemo(() => clampWindow(win, rows, cols), [win, rows, cols]);
  const raster = useMemo(() => rasterize(list, shown), [list, shown]);
  const { width, height } = pictureSize(shown);
  const zoom = zoomLevel(shown, rows, cols);
  const binned = raster.cellsPerBin > 1;

  useEffect(() => {
    const canvas = canvasRef.current;
    if (canvas) draw(canvas, raster, width, height);
  }, [raster, width, height]);

  const at = (e: { clientX: number; clientY: number }) => {
    const box = canvasRef.current?.getBoundingClientRect();
    if (!box || box.width === 0 || box.height === 0) return null;
    return { y: (e.clientY - box.top) / box.height, x: (e.clientX - box.left) / box.width };
  };
  const change = (next: ZoomWindow) => {
    setWin(next);
    setHover(null);
    setPinned(null);
  };

  // the wheel zooms about the pointer (a native listener: React's wheel listener is passive)
  const zoomRef = useRef({ shown, rows, cols });
  useEffect(() => {
    zoomRef.current = { shown, rows, cols };
  }, [shown, rows, cols]);
  useEffect(() => {
    const canvas = canvasRef.current;
    if (!canvas) return;
    const onWheel = (e: WheelEvent) => {
      if (e.deltaY === 0) return;
      const box = canvas.getBoundingClientRect();
      const p = { y: (e.clientY - box.top) / box.height, x: (e.clientX - box.left) / box.width };
      const { shown: s, rows: r, cols: c } = zoomRef.current;
      const next = zoomWindow(s, r, c, e.deltaY < 0 ? WHEEL_STEP : 1 / WHEEL_STEP, p);
      // nothing to zoom (the whole matrix, or the smallest window): the page scrolls as usual
      if (next.row0 === s.row0 && next.col0 === s.col0 && next.rows === s.rows && next.cols === s.cols) return;
      e.preventDefault();
      setWin(next);
      setHover(null);
    };
    canvas.addEventListener('wheel', onWheel, { passive: false });
    return () => {
      canvas.removeEventListener('wheel', onWheel);
    };
  }, [setWin]);

  const onKeyDown = (e: KeyboardEvent<HTMLCanvasElement>) => {
    const big = e.shiftKey ? 1 : 0.25;
    let next: ZoomWindow | null = null;
    switch (e.key) {
      case '+':
      case '=':
        next = zoomWindow(shown, rows, cols, ZOOM_STEP);
        break;
      case '-':
      case '−':
      case '_':
        next = zoomWindow(shown, rows, cols, 1 / ZOOM_STEP);
        break;
      case '0':
        next = fullWindow(rows, cols);
        break;
      case 'ArrowUp':
        next = panWindow(shown, rows, cols, -big, 0);
        break;
      case 'ArrowDown':
        next = panWindow(shown, rows, cols, big, 0);
        break;
      case 'ArrowLeft':
        next = panWindow(shown, rows, cols, 0, -big);
        break;
      case 'ArrowRight':
        next = panWindow(shown, rows, cols, 0, big);
        break;
      default:
        return;
    }
    e.preventDefault();
    change(next);
  };

  const onPointerDown = (e: PointerEvent<HTMLCanvasElement>) => {
    if (e.button !== 0) return;
    const p = at(e);
    if (!p) return;
    e.currentTarget.setPointerCapture(e.pointerId);
    setDrag({ start: p, now: p, moved: false });
  };
  const onPointerMove = (e: PointerEvent<HTMLCanvasElement>) => {
    const p = at(e);
    if (!p) return;
    if (drag) {
      const dx = (p.x - drag.start.x) * width;
      const dy = (p.y - drag.start.y) * height;
      setDrag({ ...drag, now: p, moved: drag.moved || Math.hypot(dx, dy) > 4 });
    }
    setHover(readoutAt(list, raster, p.y, p.x));
  };
  const onPointerUp = (e: PointerEvent<HTMLCanvasElement>) => {
    const p = at(e);
    const d = drag;
    setDrag(null);
    if (!d || !p) return;
    const clamp = (v: number) => Math.max(0, Math.min(1, v));
    if (d.moved) {
      change(boxWindow(shown, rows, cols, d.start, { y: clamp(p.y), x: clamp(p.x) }));
    } else {
      const r = readoutAt(list, raster, p.y, p.x);
      setPinned(r);
    }
  };

  const shownReadout = hover ?? pinned;
  const mark = (r: Readout | null) => {
    if (!r) return null;
    const { row0, row1, col0, col1 } = r.cells;
    return {
      top: ((row0 - shown.row0) / shown.rows) * height,
      left: ((col0 - shown.col0) / shown.cols) * width,
      height: ((row1 - row0 + 1) / shown.rows) * height,
      width: ((col1 - col0 + 1) / shown.cols) * width,
    };
  };
  const hoverMark = mark(shownReadout);
  const box = drag?.moved
    ? {
        top: Math.min(drag.start.y, drag.now.y) * height,
        left: Math.min(drag.start.x, drag.now.x) * width,
        height: Math.abs(drag.now.y - drag.start.y) * height,
        width: Math.abs(drag.now.x - drag.start.x) * width,
      }
    : null;
  const label = (labels: string[], k: number) => labels[k] ?? String(k);
  const full = shown.rows === rows && shown.cols === cols;
  const legendId = `gs-sparse-legend-${name}`;
  return (
    <div className="gs-sparse__picture">
      <div className="gs-sparse__tools">
        <button
          type="button"
          className="gs-button gs-button--small"
          onClick={() => {
            change(zoomWindow(shown, rows, cols, ZOOM_STEP));
          }}
          disabled={shown.rows <= Math.min(8, rows) && shown.cols <= Math.min(8, cols)}
          title="Zoom in (+ on the picture; or drag a box, or the mouse wheel)"
        >
          Zoom in
        </button>
        <button
          type="button"
          className="gs-button gs-button--small"
          onClick={() => {
            change(zoomWindow(shown, rows, cols, 1 / ZOOM_STEP));
          }}
          disabled={full}
          title="Zoom out (− on the picture)"
        >
          Zoom out
        </button>
        <button
          type="button"
          className="gs-button gs-button--small"
          onClick={() => {
            change(fullWindow(rows, cols));
          }}
          disabled={full}
          title="The whole matrix (0 on the picture)"
        >
          Reset zoom
        </button>
        <span className="gs-sparse__zoom" data-testid={`sparse-window-${name}`}>
          {full
            ? `the whole ${String(rows)} × ${String(cols)}`
            : `rows ${String(shown.row0 + 1)}–${String(shown.row0 + shown.rows)}, columns ${String(shown.col0 + 1)}–${String(
                shown.col0 + shown.cols,
              )} (zoom ${zoom >= 10 ? zoom.toFixed(0) : zoom.toFixed(1)}×)`}
        </span>
      </div>
      <div className="gs-sparse__frame">
        <span className="gs-sparse__axis gs-sparse__axis--cols" aria-hidden="true">
          <span>{label(matrix.cols, shown.col0)}</span>
          {shown.cols > 1 ? <span>{label(matrix.cols, shown.col0 + shown.cols - 1)}</span> : null}
        </span>
        <span className="gs-sparse__axis gs-sparse__axis--rows" aria-hidden="true" style={{ height }}>
          <span>{label(matrix.rows, shown.row0)}</span>
          {shown.rows > 1 ? <span>{label(matrix.rows, shown.row0 + shown.rows - 1)}</span> : null}
        </span>
        <div className="gs-sparse__canvas" style={{ width, height }}>
          <canvas
            ref={canvasRef}
            style={{ width, height }}
            tabIndex={0}
            role="application"
            aria-roledescription="sparsity picture"
            aria-label={`Sparsity picture of ${name}`}
            aria-describedby={`gs-sparse-summary-${name} ${legendId}`}
            data-testid={`sparsity-${name}`}
            data-window={`${String(shown.row0)},${String(shown.col0)},${String(shown.rows)},${String(shown.cols)}`}
            onKeyDown={onKeyDown}
            onPointerDown={onPointerDown}
            onPointerMove={onPointerMove}
            onPointerUp={onPointerUp}
            onPointerCancel={() => {
              setDrag(null);
            }}
            onPointerLeave={() => {
              if (!drag) setHover(null);
            }}
          />
          {hoverMark ? <span className="gs-sparse__mark" style={hoverMark} aria-hidden="true" /> : null}
          {box ? <span className="gs-sparse__box" style={box} aria-hidden="true" /> : null}
        </div>
      </div>
      <p className="gs-sparse__readout" data-testid={`sparse-readout-${name}`} aria-live="polite">
        {shownReadout
          ? readoutText(name, matrix, shownReadout)
          : 'Point at the picture to read an entry; click to keep it.'}
      </p>
      <p className="gs-sparse__legend" id={legendId}>
        <span className="gs-sparse__swatch gs-sparse__swatch--pos" aria-hidden="true" /> positive
        <span className="gs-sparse__swatch gs-sparse__swatch--neg" aria-hidden="true" /> negative
        {binned ? (
          <>
            <span className="gs-sparse__swatch gs-sparse__swatch--mixed" aria-hidden="true" /> both in one pixel
          </>
        ) : null}
        <span className="gs-sparse__swatch gs-sparse__swatch--missing" aria-hidden="true" /> no value · paler: smaller
        |value| (down to 10⁻⁶ of the largest shown, {displayNumber(raster.peak)})
        {binned ? ` · one pixel: ${raster.cellsPerBin.toFixed(raster.cellsPerBin < 10 ? 1 : 0)} entries` : ''} ·{' '}
        {raster.inside.toLocaleString('en-US')} nonzero shown · keys: + − zoom, arrows pan, 0 whole matrix
      </p>
    </div>
  );
}

/** Filters and paging of a list of entries by their labels. */
function useEntryFilter<T extends { i: number; j: number }>(entries: readonly T[], matrix: MatrixOut) {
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

/** One label filter of the nonzero list ("label contains"). */
function LabelFilter({
  title,
  label,
  value,
  onChange,
}: {
  title: string;
  label: string;
  value: string;
  onChange: (value: string) => void;
}) {
  return (
    <label className="gs-sparse__filter">
      {title}
      <input
        type="search"
        value={value}
        aria-label={label}
        placeholder="label contains…"
        onChange={(e) => {
          onChange(e.target.value);
        }}
      />
    </label>
  );
}

function FilterBar({ name, what, filter }: { name: string; what: string; filter: ReturnType<typeof useEntryFilter> }) {
  const { rowFilter, colFilter, setRowFilter, setColFilter, setPage, shown } = filter;
  return (
    <div className="gs-sparse__filters">
      <LabelFilter
        title="Row"
        label={`Filter the ${what} of ${name} by row label`}
        value={rowFilter}
        onChange={(v) => {
          setRowFilter(v);
          setPage(0);
        }}
      />
      <LabelFilter
        title="Column"
        label={`Filter the ${what} of ${name} by column label`}
        value={colFilter}
        onChange={(v) => {
          setColFilter(v);
          setPage(0);
        }}
      />
      <span className="gs-sparse__pages">
        <button
          type="button"
          className="gs-button gs-button--small"
          disabled={shown.page === 0}
          aria-label={`Previous page of the ${what} of ${name}`}
          onClick={() => {
            setPage(shown.page - 1);
          }}
        >
          ‹ Previous
        </button>
        <span role="status" data-testid={`sparse-range-${name}`}>
          {pageRange(shown)}
        </span>
        <button
          type="button"
          className="gs-button gs-button--small"
          disabled={shown.page >= shown.pages - 1}
          aria-label={`Next page of the ${what} of ${name}`}
          onClick={() => {
            setPage(shown.page + 1);
          }}
        >
          Next ›
        </button>
      </span>
    </div>
  );
}

/** The list of nonzeros of a matrix's numbers: filters by label, pages of 100. */
function NonzeroTable({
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

// ---- symbolic ----------------------------------------------------------------------------------

const splits = new WeakMap<MatrixOut, string[][] | null>();

/** The matrix's LaTeX split into entries (in the worker), when it has LaTeX; null until then or without. */
function useEntryLatex(matrix: MatrixOut): string[][] | null {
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
