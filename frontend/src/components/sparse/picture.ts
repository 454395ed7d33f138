// The sparsity picture's drawing: its size, colours, the raster drawn on a canvas, the readout text.
import { displayNumber } from '../../model/format';
import { fullWindow, panWindow, zoomWindow, type Raster, type Readout, type ZoomWindow } from '../../model/sparse';
import type { MatrixOut } from '../../model/types';

/** The largest side of the picture, in CSS pixels. */
const PICTURE_SIDE = 480;
/** The smallest side (a matrix of one column still gets a visible strip). */
const PICTURE_MIN_SIDE = 24;
/** Zoom in / out by this factor (buttons and keys). */
export const ZOOM_STEP = 2;
/** A line of the list shows its entry in a window of this many cells per side. */
export const SHOW_CELLS = 24;
/** One notch of the mouse wheel zooms by this factor. */
export const WHEEL_STEP = 1.25;
/** Zoomed in to this many cells per side or fewer, the picture draws the cell grid. */
const GRID_CELLS = 64;

const COLOURS = {
  positive: [37, 99, 235],
  negative: [220, 38, 38],
  mixed: [124, 58, 237],
  missing: [100, 116, 139],
} as const;

/** The CSS size of the picture of a window: cells square, the longer side PICTURE_SIDE. */
export function pictureSize(w: ZoomWindow): { width: number; height: number } {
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

/** Draws the raster of a window onto the canvas (device pixels, cells square, a grid when zoomed in). */
export function drawRaster(canvas: HTMLCanvasElement, raster: Raster, width: number, height: number) {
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

/** The readout of an entry (or of a pixel's entries, zoomed out) in words. */
export function readoutText(name: string, matrix: MatrixOut, r: Readout): string {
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

/**
 * The window a key on the focused picture moves to: + / − zoom by ZOOM_STEP, the arrows pan a
 * quarter of the window (with Shift a whole one), 0 the whole matrix; null for any other key.
 */
export function keyWindow(key: string, shift: boolean, shown: ZoomWindow, rows: number, cols: number): ZoomWindow | null {
  const big = shift ? 1 : 0.25;
  switch (key) {
    case '+':
    case '=':
      return zoomWindow(shown, rows, cols, ZOOM_STEP);
    case '-':
    case '−':
    case '_':
      return zoomWindow(shown, rows, cols, 1 / ZOOM_STEP);
    case '0':
      return fullWindow(rows, cols);
    case 'ArrowUp':
      return panWindow(shown, rows, cols, -big, 0);
    case 'ArrowDown':
      return panWindow(shown, rows, cols, big, 0);
    case 'ArrowLeft':
      return panWindow(shown, rows, cols, 0, -big);
    case 'ArrowRight':
      return panWindow(shown, rows, cols, 0, big);
    default:
      return null;
  }
}
