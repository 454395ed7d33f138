import { describe, expect, it } from 'vitest';
import { covered, fitClear, onScreen, pixels, type FitPadding, type Overlay, type Viewport } from './fit';
import type { Rect } from './geometry';

const pane = { width: 900, height: 600 };
const minimap: Overlay = { rect: { x: 900 - 15 - 130, y: 600 - 15 - 84, width: 130, height: 84 }, corner: 'bottom-right' };
const controls: Overlay = { rect: { x: 15, y: 600 - 15 - 110, width: 26, height: 110 }, corner: 'bottom-left' };

/** xyflow's fit of bounds into the pane (getViewportForBounds: centred, then off the larger paddings). */
function fitter(bounds: Rect): (padding: FitPadding) => Viewport {
  return (padding) => {
    const top = pixels(padding.top ?? padding.y, pane.height);
    const bottom = pixels(padding.bottom ?? padding.y, pane.height);
    const left = pixels(padding.left ?? padding.x, pane.width);
    const right = pixels(padding.right ?? padding.x, pane.width);
    const zoom = Math.min((pane.width - left - right) / bounds.width, (pane.height - top - bottom) / bounds.height);
    const x = pane.width / 2 - (bounds.x + bounds.width / 2) * zoom;
    const y = pane.height / 2 - (bounds.y + bounds.height / 2) * zoom;
    const applied = {
      left: x + bounds.x * zoom,
      top: y + bounds.y * zoom,
      right: pane.width - (x + (bounds.x + bounds.width) * zoom),
      bottom: pane.height - (y + (bounds.y + bounds.height) * zoom),
    };
    const off = (have: number, want: number) => Math.min(have - want, 0);
    return {
      x: x - off(applied.left, left) + off(applied.right, right),
      y: y - off(applied.top, top) + off(applied.bottom, bottom),
      zoom,
    };
  };
}

describe('fitting clear of the overlays', () => {
  const base: FitPadding = { x: 0.15, top: 0.1, bottom: '44px' };

  it('keeps the plain fit when nothing lies under the minimap or the zoom buttons', () => {
    // a drawing wider than the pane is high: it leaves the bottom corners free
    const parts = [{ x: 0, y: 0, width: 1000, height: 100 }];
    const fit = fitter({ x: 0, y: 0, width: 1000, height: 100 });
    expect(fitClear(() => parts, [minimap, controls], pane, base, fit)).toEqual(fit(base));
  });

  it('moves a drawing off the minimap, beside it or above it, whichever zooms out least', () => {
    // a wide drawing with a node in its bottom right corner, its caption hanging below the nodes'
    // bounds (the 10-speed's housing mount)
    const bounds = { x: 0, y: 0, width: 1600, height: 800 };
    const parts = [
      { x: 0, y: 0, width: 100, height: 60 },
      { x: 1500, y: 760, width: 100, height: 100 },
    ];
    const fit = fitter(bounds);
    expect(covered(() => parts, fit(base), [minimap, controls])).toEqual([minimap]);
    const v = fitClear(() => parts, [minimap, controls], pane, base, fit);
    expect(covered(() => parts, v, [minimap, controls])).toEqual([]);
    const corner = onScreen(parts[1] ?? bounds, v);
    expect(corner.x + corner.width <= minimap.rect.x || corner.y + corner.height <= minimap.rect.y).toBe(true);
    // here the width limits the zoom: moved up, clear of the minimap, it keeps its size
    expect(v.zoom).toBeCloseTo(fit(base).zoom, 6);
    expect(v.y).toBeLessThan(fit(base).y);
    expect(corner.y + corner.height).toBeLessThanOrEqual(minimap.rect.y);
  });

  it('makes room for captions that hang past the nodes, beside the minimap when that zooms out least', () => {
    // a tall drawing (the height limits the zoom): moving it up costs more than moving it aside;
    // the caption of the node in the corner reaches 60 px right of and 80 px below the nodes' bounds
    const bounds = { x: 0, y: 0, width: 500, height: 1000 };
    const parts = [
      { x: 0, y: 0, width: 60, height: 60 },
      { x: 440, y: 900, width: 120, height: 180 },
    ];
    const fit = fitter(bounds);
    const tallPane = { width: 900, height: 600 };
    const wideMinimap: Overlay = { rect: { x: 600, y: 400, width: 285, height: 185 }, corner: 'bottom-right' };
    expect(covered(() => parts, fit(base), [wideMinimap])).toEqual([wideMinimap]);
    const v = fitClear(() => parts, [wideMinimap], tallPane, base, fit);
    expect(covered(() => parts, v, [wideMinimap])).toEqual([]);
    const corner = onScreen(parts[1] ?? bounds, v);
    expect(corner.x + corner.width).toBeLessThanOrEqual(wideMinimap.rect.x); // beside it, caption included
    expect(v.zoom).toBeGreaterThan(0.3);
  });

  it('clears both corners at once', () => {
    const parts = [
      { x: -60, y: 760, width: 120, height: 100 }, // a caption wider than its node, at the left edge
      { x: 1540, y: 760, width: 60, height: 100 },
      { x: 400, y: 0, width: 60, height: 60 },
    ];
    const fit = fitter({ x: 0, y: 0, width: 1600, height: 800 });
    expect(covered(() => parts, fit(base), [minimap, controls])).toHaveLength(2);
    expect(covered(() => parts, fitClear(() => parts, [minimap, controls], pane, base, fit), [minimap, controls])).toEqual([]);
  });

  it("reads paddings as xyflow does", () => {
    expect(pixels('44px', 600)).toBe(44);
    expect(pixels(0.15, 900)).toBe(Math.floor((900 - 900 / 1.15) / 2));
    expect(pixels(undefined, 900)).toBe(0);
  });
});

describe('captions that grow when zoomed out', () => {
  it('are measured at the zoom of each candidate fit', () => {
    const pane = { width: 900, height: 600 };
    const minimap: Overlay = { rect: { x: 755, y: 501, width: 130, height: 84 }, corner: 'bottom-right' };
    const bounds = { x: 0, y: 0, width: 1600, height: 800 };
    // a node in the bottom right corner whose caption hangs 20 px below it at zoom 1, 20 / zoom zoomed out
    const node = { x: 1500, y: 700, width: 100, height: 100 };
    const zooms: number[] = [];
    const parts = (zoom: number) => {
      zooms.push(zoom);
      return [{ ...node, height: node.height + 20 / zoom }];
    };
    const fit = (padding: FitPadding): Viewport => {
      const right = pixels(padding.right ?? padding.x, pane.width);
      const zoom = (pane.width - 58 - right) / bounds.width;
      return { x: 58, y: (pane.height - bounds.height * zoom) / 2 - Math.max(0, pixels(padding.bottom, pane.height) - 200), zoom };
    };
    const base: FitPadding = { x: 0.15, top: 0.1, bottom: '44px' };
    const v = fitClear(parts, [minimap], pane, base, fit);
    expect(covered(parts, v, [minimap])).toEqual([]);
    expect(new Set(zooms).size).toBeGreaterThan(1); // every candidate measured at its own zoom
  });
});
