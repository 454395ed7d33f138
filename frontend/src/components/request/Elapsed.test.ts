// @vitest-environment happy-dom
// The one elapsed-time display of the editor's requests, rendered as the editor does (fake clock).
import { act, createElement } from 'react';
import { createRoot, type Root } from 'react-dom/client';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { Elapsed, elapsedText } from './Elapsed';
import { RequestStatus } from './RequestStatus';

declare global {
  var IS_REACT_ACT_ENVIRONMENT: boolean | undefined;
}

let root: Root;
let host: HTMLElement;

beforeEach(() => {
  globalThis.IS_REACT_ACT_ENVIRONMENT = true;
  vi.useFakeTimers({ now: 1_000_000 });
  host = document.createElement('div');
  document.body.append(host);
  root = createRoot(host);
});

afterEach(() => {
  act(() => {
    root.unmount();
  });
  host.remove();
  vi.useRealTimers();
});

function render(since: number | undefined) {
  act(() => {
    root.render(createElement(Elapsed, { since }));
  });
}

function advance(ms: number) {
  act(() => {
    vi.advanceTimersByTime(ms);
  });
}

describe('Elapsed', () => {
  it('counts whole seconds up from the start', () => {
    render(Date.now());
    expect(host.textContent).toBe('0 s');
    advance(999);
    expect(host.textContent).toBe('0 s');
    advance(1);
    expect(host.textContent).toBe('1 s');
    advance(2_500);
    expect(host.textContent).toBe('3 s');
  });

  it('starts from zero for a second run shown by the same element', () => {
    render(Date.now());
    advance(5_000);
    expect(host.textContent).toBe('5 s');
    const shown = host.firstChild;
    // a new run (e.g. Compute pressed again while the first one runs): a new startedAt
    render(Date.now());
    expect(host.firstChild).toBe(shown);
    expect(host.textContent).toBe('0 s');
    advance(2_000);
    expect(host.textContent).toBe('2 s');
  });

  it('shows nothing without a start, and never a negative time', () => {
    render(undefined);
    expect(host.textContent).toBe('');
    expect(elapsedText(2_000, 1_000)).toBe('0 s');
    expect(elapsedText(0, 61_999)).toBe('61 s');
  });
});

describe('RequestStatus', () => {
  it('is a live status with the text, the elapsed time and a Cancel button; a second run starts from zero', () => {
    const onCancel = vi.fn();
    const show = (since: number) => {
      act(() => {
        root.render(createElement(RequestStatus, { text: 'Computing the model…', since, onCancel, testId: 'computing' }));
      });
    };
    show(Date.now());
    advance(3_000);
    const status = host.querySelector('[data-testid="computing"]');
    expect(status?.getAttribute('role')).toBe('status');
    expect(status?.textContent).toBe('Computing the model… 3 sCancel');
    show(Date.now());
    expect(status?.textContent).toBe('Computing the model… 0 sCancel');
    const button = status?.querySelector('button');
    expect(button?.textContent).toBe('Cancel');
    act(() => {
      button?.click();
    });
    expect(onCancel).toHaveBeenCalledTimes(1);
  });
});
