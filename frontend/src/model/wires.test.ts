import { describe, expect, it } from 'vitest';
import type { Point } from './geometry';
import type { DraftDocument } from './types';
import {
  countCrossings,
  parseRoutes,
  reachEnds,
  routesText,
  drawnWires,
  fromHandle,
  portPoints,
  roundedPath,
  routeFits,
  segmentsCross,
  shaftEntry,
  simplify,
  symbolRect,
  type WireRoute,
} from './wires';

const p = (x: number, y: number): Point => ({ x, y });

describe('segmentsCross', () => {
  it('is a crossing only where two segments meet inside both', () => {
    expect(segmentsCross(p(0, 0), p(10, 10), p(0, 10), p(10, 0))).toBe(true); // an X
    expect(segmentsCross(p(0, 5), p(10, 5), p(5, 0), p(5, 10))).toBe(true); // a + of orthogonal wires
    expect(segmentsCross(p(0, 5), p(10, 5), p(5, 5), p(5, 10))).toBe(false); // a T: one ends on the other
    expect(segmentsCross(p(0, 0), p(10, 0), p(10, 0), p(10, 10))).toBe(false); // a shared end (one shaft)
    expect(segmentsCross(p(0, 0), p(10, 0), p(5, 0), p(15, 0))).toBe(false); // running along each other
    expect(segmentsCross(p(0, 0), p(10, 0), p(0, 3), p(10, 3))).toBe(false); // parallel
    expect(segmentsCross(p(0, 0), p(4, 4), p(5, 0), p(9, -4))).toBe(false); // apart
  });
});

describe('countCrossings', () => {
  it('counts the points where two different wires cross', () => {
    const horizontal = [p(0, 50), p(100, 50)];
    // a step wire that crosses the horizontal one twice: down, across, up
    const step = [p(20, 0), p(20, 100), p(80, 100), p(80, 0)];
    expect(countCrossings([horizontal, step])).toBe(2);
    // a wire never crosses itself here, and wires meeting at one shaft end do not cross
    expect(countCrossings([[p(0, 0), p(50, 0), p(50, 50), p(0, 50), p(0, -10)]])).toBe(0);
    expect(countCrossings([[p(0, 0), p(50, 0)], [p(50, 0), p(50, 40)], [p(100, 0), p(50, 0)]])).toBe(0);
    // three parallel wires crossed by one: three crossings
    const parallel = [0, 1, 2].map((i) => [p(0, 10 * i), p(100, 10 * i)]);
    expect(countCrossings([...parallel, [p(50, -5), p(50, 30)]])).toBe(3);
  });

  it('agrees with a count of every pair on random orthogonal wires (the sweep skips nothing)', () => {
    let seed = 7;
    const random = () => {
      seed = (seed * 16807) % 2147483647;
      return seed / 2147483647;
    };
    const wires = Array.from({ length: 25 }, () => {
      const points = [p(Math.round(random() * 500), Math.round(random() * 500))];
      for (let i = 0; i < 4; i += 1) {
        const last = points[points.length - 1] ?? p(0, 0);
        points.push(i % 2 === 0 ? p(Math.round(random() * 500), last.y) : p(last.x, Math.round(random() * 500)));
      }
      return points;
    });
    let brute = 0;
    wires.forEach((a, i) => {
      for (const b of wires.slice(i + 1)) {
        for (let s = 1; s < a.length; s += 1) {
          for (let t = 1; t < b.length; t += 1) {
            const [a0, a1, b0, b1] = [a[s - 1], a[s], b[t - 1], b[t]];
            if (a0 && a1 && b0 && b1 && segmentsCross(a0, a1, b0, b1)) brute += 1;
          }
        }
      }
    });
    expect(brute).toBeGreaterThan(20);
    expect(countCrossings(wires)).toBe(brute);
  });
});

describe('wire paths', () => {
  it('simplify drops repeated points and the middle of straight runs', () => {
    expect(simplify([p(0, 0), p(0, 0), p(5, 0), p(10, 0), p(10, 8), p(10, 8)])).toEqual([p(0, 0), p(10, 0), p(10, 8)]);
    // a wire that turns back keeps its turning point
    expect(simplify([p(0, 0), p(10, 0), p(4, 0)])).toEqual([p(0, 0), p(10, 0), p(4, 0)]);
  });

  it('roundedPath: straight segments, each corner a quarter curve of at most the radius', () => {
    expect(roundedPath([p(0, 0), p(40, 0)])).toBe('M 0,0 L 40,0');
    expect(roundedPath([p(0, 0), p(40, 0), p(40, 30)], 6)).toBe('M 0,0 L 34,0 Q 40,0 40,6 L 40,30');
    // a jog of 4 px: the corners take half of it each, the wire stays orthogonal
    expect(roundedPath([p(0, 0), p(20, 0), p(20, 4), p(40, 4)], 6)).toBe('M 0,0 L 18,0 Q 20,0 20,2 Q 20,4 22,4 L 40,4');
    expect(roundedPath([])).toBe('');
  });

  it('fromHandle starts a route at the handle, its first segment still straight', () => {
    // the route leaves a left-hand port at x 100; the handle is 5 px further out, half a pixel lower
    const route = [p(100, 50), p(80, 50), p(80, 10), p(20, 10)];
    expect(fromHandle(route, p(95, 50.5))).toEqual([p(95, 50.5), p(80, 50.5), p(80, 10), p(20, 10)]);
    expect(fromHandle([p(0, 0), p(0, 30)], p(0.5, -5))).toEqual([p(0.5, -5), p(0.5, 30)]);
  });

  it('routeFits while both nodes are where the route was made for', () => {
    const route: WireRoute = { points: [p(0, 0), p(10, 0)], source: p(5, 5), target: p(50, 5) };
    expect(routeFits(route, p(5, 5), p(50, 5))).toBe(true);
    expect(routeFits(route, p(5, 5), p(60, 5))).toBe(false); // the shaft was dragged
    expect(routeFits(route, p(5, 15), p(50, 5))).toBe(false);
  });

  it('shaftEntry: the middle of the side facing the port', () => {
    const shaft = { x: 100, y: 100, width: 84, height: 36 };
    expect(shaftEntry(shaft, p(40, 20))).toEqual({ point: p(100, 118), side: 'left' });
    expect(shaftEntry(shaft, p(300, 118))).toEqual({ point: p(184, 118), side: 'right' });
    expect(shaftEntry(shaft, p(142, 20))).toEqual({ point: p(142, 100), side: 'top' }); // a torque input above it
    expect(shaftEntry(shaft, p(130, 200))).toEqual({ point: p(142, 136), side: 'bottom' });
  });
});

describe('wires of a drawing', () => {
  const doc: DraftDocument = {
    schema_version: 1,
    components: [
      { id: 'a', type: 'rigid_shaft', inertia: 1, damping: 0 },
      { id: 'b', type: 'rigid_shaft', inertia: 1, damping: 0 },
      { id: 'g', type: 'spur_gear', ports: { primary: 'a', secondary: 'b' }, teeth_primary: 23, teeth_secondary: 69 },
      { id: 'T', type: 'torque_input', ports: { shaft: 'a' } },
    ],
  };
  const positions: Record<string, Point> = { a: p(0, 0), b: p(300, 100), g: p(150, 0), T: p(0, -80) };
  const component = (id: string) => {
    const c = doc.components.find((x) => x.id === id);
    if (!c) throw new Error(id);
    return c;
  };
  const centre = (id: string) => positions[id] ?? p(NaN, NaN);

  it('portPoints: each port on its side of the symbol, a one-port component facing its shaft', () => {
    const g = portPoints(component('g'), centre('g'), (id) => positions[id]);
    expect(g.get('primary')).toEqual({ point: p(150 - 33, 0), side: 'left', shaft: 'a' });
    expect(g.get('secondary')).toEqual({ point: p(150 + 33, 0), side: 'right', shaft: 'b' });
    const t = portPoints(component('T'), centre('T'), (id) => positions[id]);
    expect(t.get('shaft')).toEqual({ point: p(0, -80 + 21), side: 'bottom', shaft: 'a' });
  });

  it('drawnWires: straight from port to outline, or the route while it fits', () => {
    const straight = drawnWires(doc, positions);
    expect([...straight.keys()].sort()).toEqual(['T:shaft', 'g:primary', 'g:secondary']);
    expect(straight.get('g:primary')).toEqual([p(117, 0), p(42, 0)]); // to the right end of shaft a
    expect(straight.get('T:shaft')).toEqual([p(0, -59), p(0, -18)]);
    const shaftB = symbolRect(component('b'), centre('b'));
    const route = [p(183, 0), p(220, 0), p(220, 100), p(shaftB.x, 100)];
    const routes = new Map([['g:secondary', { points: route, source: centre('g'), target: centre('b') }]]);
    expect(drawnWires(doc, positions, routes).get('g:secondary')).toEqual(route);
    // shaft b moved: the straight line again
    const moved = { ...positions, b: p(300, 140) };
    expect(drawnWires(doc, moved, routes).get('g:secondary')).toHaveLength(2);
  });
});

describe('routes from ELK', () => {
  it('reachEnds carries a route on from the box borders to the symbols', () => {
    const shaft = { x: 300, y: 80, width: 84, height: 36 };
    // ELK's route from a box's right border to the next box's left border
    const route = [{ x: 150, y: 40 }, { x: 200, y: 40 }, { x: 200, y: 98 }, { x: 280, y: 98 }];
    expect(reachEnds(route, { x: 130, y: 40 }, shaft)).toEqual([
      { x: 130, y: 40 },
      { x: 200, y: 40 },
      { x: 200, y: 98 },
      { x: 300, y: 98 },
    ]);
    // half a pixel off line at the start (rounded positions): a jog keeps it orthogonal
    expect(reachEnds(route, { x: 130, y: 41 }, shaft).slice(0, 3)).toEqual([
      { x: 130, y: 41 },
      { x: 130, y: 40 },
      { x: 200, y: 40 },
    ]);
  });
});

describe('routes kept across a reload', () => {
  it('routesText and parseRoutes give the routes back; anything else is left out', () => {
    const routes = new Map([['g:primary', { points: [p(0, 0), p(10, 0), p(10, 5)], source: p(1, 2), target: p(3, 4) }]]);
    expect(parseRoutes(routesText(routes))).toEqual(routes);
    expect(parseRoutes(null).size).toBe(0);
    expect(parseRoutes('').size).toBe(0);
    expect(parseRoutes('{not json').size).toBe(0);
    expect(parseRoutes('[1, 2]').size).toBe(0);
    const damaged = JSON.stringify({
      a: { points: [p(0, 0)], source: p(0, 0), target: p(0, 0) }, // one point
      b: { points: [p(0, 0), { x: 'x', y: 1 }], source: p(0, 0), target: p(0, 0) },
      c: { points: [p(0, 0), p(1, 0)], source: p(0, 0) },
      d: { points: [p(0, 0), p(1, 0)], source: p(0, 0), target: p(5, 5) },
    });
    expect([...parseRoutes(damaged).keys()]).toEqual(['d']);
  });
});
