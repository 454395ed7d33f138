import { describe, expect, it } from 'vitest';
import { moveInOrder, moveState, placeInOrder, placeState, priorityFromOrder, stateOrder } from './priority';
import { example } from './testing';

const paper = example('paper_fig3');

describe('state priority', () => {
  it('lists the states of the paper example in the order of x', () => {
    expect(stateOrder(paper.components, paper.state_priority)).toEqual([
      { id: 'w1', kind: 'speed', label: 'Engine and flywheel', prioritized: true },
      { id: 'w4', kind: 'speed', label: 'Left wheel (differential ring side)', prioritized: true },
      { id: 'w5', kind: 'speed', label: 'Right wheel (differential sun side)', prioritized: true },
      { id: 'w2', kind: 'speed', label: 'Gearbox output shaft', prioritized: false },
      { id: 'w3', kind: 'speed', label: 'Differential carrier (input)', prioritized: false },
      { id: 'fs', kind: 'torsion', label: 'Propeller shaft', prioritized: false },
    ]);
  });

  it('puts rigid shafts before flexible ones without a priority, and skips ids that are not shafts', () => {
    const ids = stateOrder(paper.components, ['gear', 'fs', 'nope', 'fs']).map((s) => s.id);
    expect(ids).toEqual(['fs', 'w1', 'w2', 'w3', 'w4', 'w5']);
    expect(stateOrder(paper.components).map((s) => s.id)).toEqual(['w1', 'w2', 'w3', 'w4', 'w5', 'fs']);
  });

  it('moves within bounds', () => {
    expect(moveInOrder(['a', 'b', 'c'], 'c', -1)).toEqual(['a', 'c', 'b']);
    expect(moveInOrder(['a', 'b', 'c'], 'a', -1)).toEqual(['a', 'b', 'c']);
    expect(moveInOrder(['a', 'b', 'c'], 'a', 5)).toEqual(['b', 'c', 'a']);
    expect(moveInOrder(['a'], 'x', 1)).toEqual(['a']);
  });

  it('writes the shortest state_priority giving the order', () => {
    expect(priorityFromOrder(['w1', 'w4', 'w5', 'w2', 'w3', 'fs'], paper.components)).toEqual(['w1', 'w4', 'w5']);
    expect(priorityFromOrder(['w1', 'w2', 'w3', 'w4', 'w5', 'fs'], paper.components)).toEqual([]);
    expect(priorityFromOrder(['fs', 'w1', 'w2', 'w3', 'w4', 'w5'], paper.components)).toEqual(['fs']);
  });

  it('reorders: moving w2 up puts it before w5', () => {
    // x = w1 w4 w2 w5 | w3 fs: w5 must be listed, since by default w3 would come before it.
    expect(moveState(paper.components, paper.state_priority, 'w2', -1)).toEqual(['w1', 'w4', 'w2', 'w5']);
    expect(moveState(paper.components, paper.state_priority, 'w3', -1)).toEqual(['w1', 'w4', 'w5', 'w3']);
    expect(moveState(paper.components, paper.state_priority, 'w1', 1)).toEqual(['w4', 'w1', 'w5']);
    expect(moveState(paper.components, undefined, 'fs', -1)).toEqual(['w1', 'w2', 'w3', 'w4', 'fs']);
  });

  it('every order it produces is the order of x it describes', () => {
    const ids = stateOrder(paper.components).map((s) => s.id);
    // all rotations of the list
    for (let k = 0; k < ids.length; k += 1) {
      const order = [...ids.slice(k), ...ids.slice(0, k)];
      const prio = priorityFromOrder(order, paper.components);
      expect(stateOrder(paper.components, prio).map((s) => s.id)).toEqual(order);
    }
  });

  it('places a state at an index (a drop in the list), clamped', () => {
    expect(placeInOrder(['a', 'b', 'c', 'd'], 'd', 0)).toEqual(['d', 'a', 'b', 'c']);
    expect(placeInOrder(['a', 'b', 'c', 'd'], 'a', 2)).toEqual(['b', 'c', 'a', 'd']);
    expect(placeInOrder(['a', 'b', 'c', 'd'], 'b', 1)).toEqual(['a', 'b', 'c', 'd']);
    expect(placeInOrder(['a', 'b', 'c'], 'a', 9)).toEqual(['b', 'c', 'a']);
    expect(placeInOrder(['a', 'b', 'c'], 'c', -4)).toEqual(['c', 'a', 'b']);
    expect(placeInOrder(['a', 'b'], 'x', 0)).toEqual(['a', 'b']);
    expect(placeInOrder(['a', 'b'], 'b', Number.NaN)).toEqual(['a', 'b']);
  });

  it('writes the state_priority of a drop: fs to the top, w3 to the second place, w1 back to its default', () => {
    // x = w1 w4 w5 w2 w3 fs
    expect(placeState(paper.components, paper.state_priority, 'fs', 0)).toEqual(['fs', 'w1', 'w4', 'w5']);
    expect(placeState(paper.components, paper.state_priority, 'w3', 1)).toEqual(['w1', 'w3', 'w4', 'w5']);
    expect(placeState(paper.components, ['w4'], 'w4', 3)).toEqual([]);
    expect(placeState(paper.components, paper.state_priority, 'w1', 0)).toEqual(['w1', 'w4', 'w5']);
    expect(placeState(paper.components, paper.state_priority, 'nope', 0)).toEqual(['w1', 'w4', 'w5']);
    // a drop one place down is the same as the down button
    for (const s of stateOrder(paper.components, paper.state_priority)) {
      const i = stateOrder(paper.components, paper.state_priority).findIndex((e) => e.id === s.id);
      expect(placeState(paper.components, paper.state_priority, s.id, i + 1)).toEqual(
        moveState(paper.components, paper.state_priority, s.id, 1),
      );
    }
  });
});
