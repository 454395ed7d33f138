import { describe, expect, it } from 'vitest';
import { fullWindow, panWindow, zoomWindow } from '../../model/sparse';
import { keyWindow, pictureSize, ZOOM_STEP } from './picture';

describe('the sparsity picture', () => {
  const whole = fullWindow(300, 200);
  const zoomed = zoomWindow(whole, 300, 200, 4);

  it('maps the keys of the focused picture to windows', () => {
    for (const key of ['+', '=']) expect(keyWindow(key, false, whole, 300, 200)).toEqual(zoomWindow(whole, 300, 200, ZOOM_STEP));
    for (const key of ['-', '−', '_']) {
      expect(keyWindow(key, false, zoomed, 300, 200)).toEqual(zoomWindow(zoomed, 300, 200, 1 / ZOOM_STEP));
    }
    expect(keyWindow('0', false, zoomed, 300, 200)).toEqual(whole);
    expect(keyWindow('ArrowDown', false, zoomed, 300, 200)).toEqual(panWindow(zoomed, 300, 200, 0.25, 0));
    expect(keyWindow('ArrowRight', true, zoomed, 300, 200)).toEqual(panWindow(zoomed, 300, 200, 0, 1));
    expect(keyWindow('ArrowUp', false, zoomed, 300, 200)).toEqual(panWindow(zoomed, 300, 200, -0.25, 0));
    expect(keyWindow('ArrowLeft', true, zoomed, 300, 200)).toEqual(panWindow(zoomed, 300, 200, 0, -1));
    expect(keyWindow('a', false, zoomed, 300, 200)).toBeNull();
  });

  it('draws cells square, the longer side 480 px, at least 24 px', () => {
    expect(pictureSize(whole)).toEqual({ width: 320, height: 480 });
    expect(pictureSize(fullWindow(500, 1))).toEqual({ width: 24, height: 480 });
  });
});
