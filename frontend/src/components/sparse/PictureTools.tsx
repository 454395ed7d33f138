import { fullWindow, zoomLevel, zoomWindow, type ZoomWindow } from '../../model/sparse';
import { ZOOM_STEP } from './picture';

/** The picture's buttons (Zoom in, Zoom out, Reset zoom) and the window shown, in words. */
export function PictureTools({
  name,
  shown,
  rows,
  cols,
  onWindow,
}: {
  name: string;
  /** the window shown (clamped) */
  shown: ZoomWindow;
  rows: number;
  cols: number;
  onWindow: (w: ZoomWindow) => void;
}) {
  const zoom = zoomLevel(shown, rows, cols);
  const full = shown.rows === rows && shown.cols === cols;
  return (
    <div className="gs-sparse__tools">
      <button
        type="button"
        className="gs-button gs-button--small"
        onClick={() => {
          onWindow(zoomWindow(shown, rows, cols, ZOOM_STEP));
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
          onWindow(zoomWindow(shown, rows, cols, 1 / ZOOM_STEP));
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
          onWindow(fullWindow(rows, cols));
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
  );
}
