// The sparsity picture of a matrix's numbers: zoom (buttons, keys, wheel, a dragged box), the entry
// under the pointer, a click keeps it.
import { useEffect, useMemo, useRef, useState, type KeyboardEvent, type PointerEvent } from 'react';
import { boxWindow, clampWindow, rasterize, readoutAt, zoomWindow, type NonzeroList, type Readout, type ZoomWindow } from '../../model/sparse';
import type { MatrixOut } from '../../model/types';
import { drawRaster, keyWindow, pictureSize, readoutText, WHEEL_STEP } from './picture';
import { PictureLegend } from './PictureLegend';
import { PictureTools } from './PictureTools';

/** A box being dragged on the picture (fractions of its size). */
interface Drag {
  start: { y: number; x: number };
  now: { y: number; x: number };
  moved: boolean;
}

/** The sparsity picture of a matrix's numbers, with zoom and the entry under the pointer. */
export function SparsityPicture({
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

  useEffect(() => {
    const canvas = canvasRef.current;
    if (canvas) drawRaster(canvas, raster, width, height);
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
    const next = keyWindow(e.key, e.shiftKey, shown, rows, cols);
    if (!next) return;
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
  const legendId = `gs-sparse-legend-${name}`;
  return (
    <div className="gs-sparse__picture">
      <PictureTools name={name} shown={shown} rows={rows} cols={cols} onWindow={change} />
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
      <PictureLegend id={legendId} raster={raster} />
    </div>
  );
}
