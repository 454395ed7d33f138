import type { ElkNode } from 'elkjs/lib/elk-api';
import { describe, expect, it } from 'vitest';
import { cutIntoRows, ROW_GAP, shouldWrap } from './rows';

describe('rows', () => {
  it('cutIntoRows: rows of equal length from the left, one below the other, shaped like a screen', () => {
    // a row of 40 layers; layer 7 holds two nodes, one above the other (one centre line)
    const children: ElkNode[] = Array.from({ length: 40 }, (_, i) => ({
      id: `n${i}`,
      x: 12 + 130 * i,
      y: 40,
      width: 100,
      height: 50,
    }));
    children.push({ id: 'n7b', x: 12 + 130 * 7 + 20, y: 110, width: 60, height: 30 });
    const cut = cutIntoRows({ id: 'root', x: 0, y: 0, width: 12 + 130 * 40 - 30 + 12, height: 152, children });
    const byId = new Map((cut.children ?? []).map((c) => [c.id, c]));
    const rowYs = [...new Set(Array.from({ length: 40 }, (_, i) => byId.get(`n${i}`)?.y))];
    expect(rowYs.length).toBeGreaterThan(2);
    // reading order is the old order, every row starts at the left edge
    const order = Array.from({ length: 40 }, (_, i) => `n${i}`).sort((a, b) => {
      const [p, q] = [byId.get(a), byId.get(b)];
      return (p?.y ?? 0) - (q?.y ?? 0) || (p?.x ?? 0) - (q?.x ?? 0);
    });
    expect(order).toEqual(Array.from({ length: 40 }, (_, i) => `n${i}`));
    for (const y of rowYs) {
      const xs = (cut.children ?? []).filter((c) => c.y === y).map((c) => c.x ?? 0);
      expect(Math.min(...xs)).toBe(12);
    }
    // the layer stays together, its nodes where they were relative to each other
    const [a, b] = [byId.get('n7'), byId.get('n7b')];
    expect((b?.x ?? 0) - (a?.x ?? 0)).toBe(20);
    expect((b?.y ?? 0) - (a?.y ?? 0)).toBe(70);
    // rows do not overlap: the next row starts ROW_GAP below the lowest node of the one before
    const sorted = [...rowYs].sort((p, q) => (p ?? 0) - (q ?? 0));
    expect((sorted[1] ?? 0) - (sorted[0] ?? 0)).toBeGreaterThanOrEqual(50 + ROW_GAP);
    expect((cut.width ?? 0) / (cut.height ?? 1)).toBeGreaterThan(1);
    expect((cut.width ?? 0) / (cut.height ?? 1)).toBeLessThan(2.5);
  });

  it('wraps only drawings much wider than a large screen', () => {
    expect(shouldWrap(1845, 90)).toBe(false); // a chain of 8 stays one row
    expect(shouldWrap(7500, 90)).toBe(true);
    expect(shouldWrap(3000, 1400)).toBe(false); // wide and high: the 10-speed's shape
  });
});
