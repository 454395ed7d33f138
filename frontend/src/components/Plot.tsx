// One plot of the Analysis tab: a PlotSpec (model/analysis.ts) drawn by uPlot on a canvas, made
// and destroyed with the component, resized with its container; the legend toggles the series and
// reads the values out at the cursor (it scrolls when the curves are many); vertical markers
// (resonances, shift events); PNG and CSV export. Curves that coincide (model/plots.ts) say so in
// the legend ("= <the other>") and are dashed, so that the one drawn last does not hide the other.
import { useEffect, useMemo, useRef } from 'react';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { downloadBlob, downloadText } from '../download';
import { alignedData, csvText, formatNumber, plotFileName, type PlotSpec } from '../model/analysis';
import { seriesLooks, type SeriesLook } from '../model/plots';

const MARKER_COLOUR = 'rgba(220, 38, 38, 0.75)';
/** uPlot's logarithmic distribution (its Distr is an ambient const enum, not usable here) */
// eslint-disable-next-line @typescript-eslint/no-unsafe-enum-assignment
const LOGARITHMIC = 3 as uPlot.Scale.Distr;

/** A tick of a log axis: 0.0001, 0.01, 1, 100, 1e+6 (never rounded to 0). */
function logTick(v: number | null): string {
  if (v === null) return ''; // uPlot leaves out the ticks it filtered (too close together) as null
  if (v === 0) return '0';
  const magnitude = Math.abs(v);
  if (magnitude >= 1e-4 && magnitude < 1e6) return String(Number(v.toPrecision(6)));
  return v.toExponential(0);
}

/** A tick of a linear axis, with as many decimals as its spacing needs: 1e-13 rad/s does not read "0". */
function linearTick(v: number | null, increment: number): string {
  if (v === null) return '';
  if (v === 0) return '0';
  if (!(increment > 0) || increment < 1e-3 || Math.abs(v) >= 1e6) return v.toExponential(1);
  const decimals = Math.max(0, Math.min(6, -Math.floor(Math.log10(increment))));
  return v.toFixed(decimals);
}

function axisLabel(label: string, unit: string): string {
  return unit ? `${label} (${unit})` : label;
}

/** About the width (px) of a character of uPlot's axis label (bold 12 px). */
const LABEL_CHAR_PX = 7;

/** The y axis' label, or its unit alone when both would not fit along the axis ("dB re 1 (rad/s)/(N·m)"). */
function yAxisLabel(spec: PlotSpec, room: number): string {
  const full = axisLabel(spec.yLabel, spec.yUnit);
  return spec.yUnit && full.length * LABEL_CHAR_PX > room ? spec.yUnit : full;
}

/** Vertical dashed lines at the spec's markers, their labels at the top. */
function drawMarkers(u: uPlot, markers: PlotSpec['markers']) {
  if (markers.length === 0) return;
  const ctx = u.ctx;
  const { left, top, width, height } = u.bbox;
  const ratio = uPlot.pxRatio;
  ctx.save();
  ctx.strokeStyle = MARKER_COLOUR;
  ctx.fillStyle = MARKER_COLOUR;
  ctx.lineWidth = 1 * ratio;
  ctx.setLineDash([4 * ratio, 3 * ratio]);
  ctx.font = `${String(10 * ratio)}px system-ui, sans-serif`;
  ctx.textBaseline = 'top';
  for (const m of markers) {
    const x = u.valToPos(m.x, 'x', true);
    if (!Number.isFinite(x) || x < left - 0.5 || x > left + width + 0.5) continue;
    ctx.beginPath();
    ctx.moveTo(x, top);
    ctx.lineTo(x, top + height);
    ctx.stroke();
    ctx.fillText(m.label, x + 3 * ratio, top + 2 * ratio);
  }
  ctx.restore();
}

function options(
  spec: PlotSpec,
  looks: readonly SeriesLook[],
  width: number,
  height: number,
  syncKey: string | undefined,
): uPlot.Options {
  const markers = spec.markers;
  return {
    width,
    height,
    pxAlign: false,
    scales: {
      x: spec.logX ? { time: false, distr: LOGARITHMIC, log: 10 } : { time: false },
    },
    axes: [
      {
        label: axisLabel(spec.xLabel, spec.xUnit),
        labelSize: 20,
        size: 36,
        // uPlot's default tick text has at most 3 decimals: 0.0001 Hz would read "0" on a log axis
        ...(spec.logX ? { values: (_u: uPlot, splits: (number | null)[]) => splits.map((v) => logTick(v)) } : {}),
      },
      {
        // along the plot's height less the x axis (size and label)
        label: yAxisLabel(spec, height - 56),
        labelSize: 20,
        size: 56,
        values: (_u: uPlot, splits: (number | null)[], _axis: number, _space: number, increment: number) =>
          splits.map((v) => linearTick(v, increment)),
      },
    ],
    series: [
      { label: axisLabel(spec.xLabel, spec.xUnit), value: (_u, v) => formatNumber(v) },
      ...spec.series.map((s, i): uPlot.Series => {
        const dash = looks[i]?.dash;
        return {
          label: looks[i]?.legend ?? s.label,
          stroke: s.stroke,
          width: 1.5,
          ...(dash ? { dash } : {}),
          points: { show: spec.points === true },
          value: (_u, v) => formatNumber(v),
        };
      }),
    ],
    cursor: syncKey ? { sync: { key: syncKey } } : {},
    legend: { live: true, markers: { dash: (_u: uPlot, i: number) => (looks[i - 1]?.dash ? 'dashed' : 'solid') } },
    hooks: {
      draw: [
        (u) => {
          drawMarkers(u, markers);
        },
      ],
    },
  };
}

/** The plot as a PNG: white background, the title above, the shown series' legend below. */
function pngBlob(u: uPlot, spec: PlotSpec, looks: readonly SeriesLook[]): Promise<Blob | null> {
  const source = u.ctx.canvas;
  const ratio = uPlot.pxRatio;
  const shown = spec.series
    .map((s, i) => ({ ...s, label: looks[i]?.legend ?? s.label, dash: looks[i]?.dash ?? null, show: u.series[i + 1]?.show !== false }))
    .filter((s) => s.show);
  const font = `${String(12 * ratio)}px system-ui, sans-serif`;
  const titleHeight = 26 * ratio;
  const rowHeight = 18 * ratio;
  const canvas = document.createElement('canvas');
  const measure = canvas.getContext('2d');
  if (!measure) return Promise.resolve(null);
  measure.font = font;
  // the legend's entries flow in rows under the plot
  const rows: { x: number; row: number; text: string; stroke: string; dash: number[] | null }[] = [];
  let x = 10 * ratio;
  let row = 0;
  for (const s of shown) {
    const w = 22 * ratio + measure.measureText(s.label).width + 14 * ratio;
    if (x + w > source.width && x > 10 * ratio) {
      row += 1;
      x = 10 * ratio;
    }
    rows.push({ x, row, text: s.label, stroke: s.stroke, dash: s.dash });
    x += w;
  }
  const legendHeight = (shown.length ? row + 1 : 0) * rowHeight + 6 * ratio;
  canvas.width = source.width;
  canvas.height = titleHeight + source.height + legendHeight;
  const ctx = canvas.getContext('2d');
  if (!ctx) return Promise.resolve(null);
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.fillStyle = '#0f172a';
  ctx.font = `600 ${String(14 * ratio)}px system-ui, sans-serif`;
  ctx.textBaseline = 'middle';
  ctx.fillText(spec.title, 10 * ratio, titleHeight / 2);
  ctx.drawImage(source, 0, titleHeight);
  ctx.font = font;
  for (const e of rows) {
    const y = titleHeight + source.height + e.row * rowHeight + rowHeight / 2;
    ctx.strokeStyle = e.stroke;
    ctx.lineWidth = 2 * ratio;
    ctx.setLineDash(e.dash ? e.dash.map((d) => (d * ratio) / 2) : []);
    ctx.beginPath();
    ctx.moveTo(e.x, y);
    ctx.lineTo(e.x + 16 * ratio, y);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = '#0f172a';
    ctx.fillText(e.text, e.x + 22 * ratio, y);
  }
  return new Promise((resolve) => {
    canvas.toBlob(resolve, 'image/png');
  });
}

export function Plot({
  spec,
  docName,
  height = 220,
  syncKey,
  wide = false,
}: {
  spec: PlotSpec;
  docName: string | undefined;
  height?: number;
  syncKey?: string;
  /** a row of the grid of its own */
  wide?: boolean;
}) {
  const box = useRef<HTMLDivElement>(null);
  const plot = useRef<uPlot | null>(null);
  const looks = useMemo(() => seriesLooks(spec.series, spec.y), [spec]);

  useEffect(() => {
    const el = box.current;
    if (!el) return undefined;
    const u = new uPlot(options(spec, looks, Math.max(200, el.clientWidth), height, syncKey), alignedData(spec), el);
    plot.current = u;
    const observer =
      typeof ResizeObserver === 'undefined'
        ? undefined
        : new ResizeObserver(() => {
            const width = Math.max(200, Math.floor(el.clientWidth));
            if (width !== u.width) u.setSize({ width, height });
          });
    observer?.observe(el);
    return () => {
      observer?.disconnect();
      u.destroy();
      if (plot.current === u) plot.current = null;
    };
  }, [spec, looks, height, syncKey]);

  const savePng = () => {
    const u = plot.current;
    if (!u) return;
    void pngBlob(u, spec, looks).then((blob) => {
      if (blob) downloadBlob(blob, plotFileName(docName, spec, 'png'));
    });
  };
  const saveCsv = () => {
    downloadText(csvText(spec), plotFileName(docName, spec, 'csv'), 'text/csv');
  };

  return (
    <figure
      className={`gs-plot${wide ? ' gs-plot--wide' : ''}`}
      data-testid={`plot-${spec.id}`}
      data-series={spec.series.length}
      data-coinciding={looks.filter((l) => l.dash !== null).length}
      data-y-label={yAxisLabel(spec, height - 56)}
    >
      <figcaption className="gs-plot__bar">
        <span className="gs-plot__title">{spec.title}</span>
        <span className="gs-plot__actions">
          <button
            type="button"
            className="gs-button gs-button--small"
            onClick={savePng}
            title={`Download the plot as ${plotFileName(docName, spec, 'png')}`}
            aria-label={`PNG of ${spec.title}`}
          >
            PNG
          </button>
          <button
            type="button"
            className="gs-button gs-button--small"
            onClick={saveCsv}
            title={`Download the plot's data as ${plotFileName(docName, spec, 'csv')}`}
            aria-label={`CSV of ${spec.title}`}
          >
            CSV
          </button>
        </span>
      </figcaption>
      <div className="gs-plot__canvas" ref={box} />
    </figure>
  );
}
