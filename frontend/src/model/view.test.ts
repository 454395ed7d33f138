import { describe, expect, it } from 'vitest';
import {
  clampResultsHeight,
  clampSideWidth,
  DEFAULT_VIEW,
  defaultResultsHeight,
  defaultSideWidth,
  MIN_CANVAS_HEIGHT,
  MIN_RESULTS_HEIGHT,
  MIN_SIDE_WIDTH,
  PALETTE_WIDTH,
  paletteWidth,
  paletteWidthBounds,
  parseView,
  resultsHeight,
  resultsHeightBounds,
  serializeView,
  sideWidth,
  sideWidthBounds,
  splitterKey,
  type PanelsView,
} from './view';

describe('results height', () => {
  it('keeps the canvas at least 300 px high', () => {
    // 1280 x 720 with a one-row toolbar: 668 px for the canvas and the results
    expect(resultsHeightBounds(668)).toEqual({ min: MIN_RESULTS_HEIGHT, max: 368 });
    expect(clampResultsHeight(600, 668)).toBe(368);
    expect(668 - clampResultsHeight(10_000, 668)).toBe(MIN_CANVAS_HEIGHT);
    expect(clampResultsHeight(50, 668)).toBe(MIN_RESULTS_HEIGHT);
    expect(clampResultsHeight(250.4, 668)).toBe(250);
  });

  it('keeps the results usable when the window is too low for both', () => {
    expect(resultsHeightBounds(380)).toEqual({ min: MIN_RESULTS_HEIGHT, max: MIN_RESULTS_HEIGHT });
    expect(clampResultsHeight(300, 380)).toBe(MIN_RESULTS_HEIGHT);
    expect(clampResultsHeight(Number.NaN, 668)).toBe(MIN_RESULTS_HEIGHT);
  });

  it('is 40 % of the window by default, at most 420 px and within the bounds', () => {
    expect(defaultResultsHeight(668, 720)).toBe(288);
    expect(defaultResultsHeight(668, 720) / 720).toBeLessThanOrEqual(0.45);
    expect(defaultResultsHeight(1028, 1080)).toBe(420);
    expect(defaultResultsHeight(948, 1000)).toBe(400);
    // a low window: the canvas keeps its 300 px first
    expect(defaultResultsHeight(500, 560)).toBe(200);
  });

  it('takes the user height when there is one', () => {
    expect(resultsHeight({ resultsHeight: null }, 668, 720)).toBe(288);
    expect(resultsHeight({ resultsHeight: 200 }, 668, 720)).toBe(200);
    expect(resultsHeight({ resultsHeight: 900 }, 668, 720)).toBe(368);
    expect(resultsHeight({ resultsHeight: 900 }, 1028, 1080)).toBe(728);
  });
});

describe('side width', () => {
  it('is about a fifth of the window by default', () => {
    expect(defaultSideWidth(1280)).toBe(300);
    expect(defaultSideWidth(1600)).toBe(340);
    expect(defaultSideWidth(1920)).toBe(400);
    expect(defaultSideWidth(800)).toBe(300);
    expect(defaultSideWidth(3000)).toBe(400);
  });

  it('leaves the canvas 480 px and stays within 260 and 640 px', () => {
    expect(sideWidthBounds(1280, 184)).toEqual({ min: MIN_SIDE_WIDTH, max: 616 });
    expect(sideWidthBounds(1920, 184)).toEqual({ min: MIN_SIDE_WIDTH, max: 640 });
    expect(sideWidthBounds(700, 184)).toEqual({ min: MIN_SIDE_WIDTH, max: MIN_SIDE_WIDTH });
    expect(clampSideWidth(1000, 1280, 36)).toBe(640);
    expect(clampSideWidth(100, 1280, 184)).toBe(MIN_SIDE_WIDTH);
    expect(clampSideWidth(Number.POSITIVE_INFINITY, 1280, 184)).toBe(MIN_SIDE_WIDTH);
    expect(sideWidth({ sideWidth: null }, 1280, 184)).toBe(300);
    expect(sideWidth({ sideWidth: 700 }, 1280, 184)).toBe(616);
  });
});

describe('splitter keys', () => {
  const bounds = { min: 140, max: 368 };
  it('moves by a step with the arrows, four with the page keys, to the ends with Home and End', () => {
    expect(splitterKey('ArrowUp', 288, bounds, 'ArrowUp')).toBe(312);
    expect(splitterKey('ArrowDown', 288, bounds, 'ArrowUp')).toBe(264);
    expect(splitterKey('PageUp', 288, bounds, 'ArrowUp')).toBe(368);
    expect(splitterKey('PageDown', 288, bounds, 'ArrowUp')).toBe(192);
    expect(splitterKey('Home', 288, bounds, 'ArrowUp')).toBe(140);
    expect(splitterKey('End', 288, bounds, 'ArrowUp')).toBe(368);
    expect(splitterKey('ArrowDown', 150, bounds, 'ArrowUp')).toBe(140);
    expect(splitterKey('ArrowLeft', 288, bounds, 'ArrowUp')).toBeNull();
    expect(splitterKey('Enter', 288, bounds, 'ArrowUp')).toBeNull();
  });
  it('grows a panel on the right with ArrowLeft', () => {
    const side = { min: 260, max: 616 };
    expect(splitterKey('ArrowLeft', 300, side, 'ArrowLeft')).toBe(324);
    expect(splitterKey('ArrowRight', 300, side, 'ArrowLeft')).toBe(276);
    expect(splitterKey('ArrowUp', 300, side, 'ArrowLeft')).toBeNull();
  });
  it('grows a panel on the left (the palette) with ArrowRight', () => {
    const palette = { min: 150, max: 360 };
    expect(splitterKey('ArrowRight', 184, palette, 'ArrowRight')).toBe(208);
    expect(splitterKey('ArrowLeft', 184, palette, 'ArrowRight')).toBe(160);
    expect(splitterKey('ArrowLeft', 160, palette, 'ArrowRight')).toBe(150);
  });
});

describe('palette width', () => {
  it('is 184 px by default, the user\'s within bounds, never squeezing the canvas', () => {
    expect(paletteWidth({ paletteWidth: null }, 1600)).toBe(PALETTE_WIDTH);
    expect(paletteWidth({ paletteWidth: 300 }, 1600)).toBe(300);
    expect(paletteWidth({ paletteWidth: 9000 }, 1600)).toBe(360);
    expect(paletteWidth({ paletteWidth: 10 }, 1600)).toBe(150);
    // 1280 wide: 1280 - 260 (side) - 480 (canvas) = 540, so the maximum holds
    expect(paletteWidthBounds(1280)).toEqual({ min: 150, max: 360 });
    // 900 wide: only 160 px are left
    expect(paletteWidthBounds(900)).toEqual({ min: 150, max: 160 });
    expect(paletteWidth({ paletteWidth: 300 }, 900)).toBe(160);
  });
});

describe('persisted view', () => {
  it('round-trips', () => {
    const view: PanelsView = {
      palette: false,
      side: true,
      results: 'collapsed',
      resultsHeight: 222,
      sideWidth: 333,
      paletteWidth: 250,
    };
    expect(parseView(serializeView(view))).toEqual(view);
  });

  it('is the default when missing or broken', () => {
    expect(parseView(null)).toEqual(DEFAULT_VIEW);
    expect(parseView('')).toEqual(DEFAULT_VIEW);
    expect(parseView('{not json')).toEqual(DEFAULT_VIEW);
    expect(parseView('[1,2]')).toEqual(DEFAULT_VIEW);
    expect(parseView('null')).toEqual(DEFAULT_VIEW);
    expect(parseView('"docked"')).toEqual(DEFAULT_VIEW);
  });

  it('takes each valid field and drops the others', () => {
    expect(parseView('{"palette":false,"side":"no","results":"sideways","resultsHeight":"big","sideWidth":null}')).toEqual(
      { ...DEFAULT_VIEW, palette: false },
    );
    expect(parseView('{"resultsHeight":12,"sideWidth":99999}')).toEqual({
      ...DEFAULT_VIEW,
      resultsHeight: MIN_RESULTS_HEIGHT,
      sideWidth: 640,
    });
    expect(parseView('{"resultsHeight":1e400}').resultsHeight).toBeNull();
    expect(parseView('{"paletteWidth":20}').paletteWidth).toBe(150);
  });

  it('opens the full results view docked after a reload', () => {
    expect(parseView('{"results":"full"}').results).toBe('docked');
    expect(parseView('{"results":"collapsed"}').results).toBe('collapsed');
  });

  it('does not share the default object', () => {
    const a = parseView(null);
    a.palette = false;
    expect(DEFAULT_VIEW.palette).toBe(true);
  });
});
