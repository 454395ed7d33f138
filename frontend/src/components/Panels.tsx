// The editor's frame: the grid of toolbar, palette, canvas, side panel and results, with panels
// that collapse to a rail and resize (view state in the store's `panels`, pure rules in
// model/view.ts). Small screens: see README "Panels".
import { useStoreApi } from '@xyflow/react';
import { useEffect, useLayoutEffect, useRef, useState, type KeyboardEvent, type PointerEvent, type ReactNode } from 'react';
import {
  PALETTE_WIDTH,
  RAIL_WIDTH,
  sideWidth as sideWidthOf,
  sideWidthBounds,
  splitterKey,
  type ResultsView,
} from '../model/view';
import type { EditorState } from '../store/editor';
import { editorStore, useEditor } from '../store/hooks';

/** Is there anything for the results to show (else they are only their bar)? */
export const selectHasResults = (s: EditorState): boolean =>
  s.compute.result !== undefined || s.compute.status === 'running' || s.compute.status === 'error';

/** The results' view as shown: without results there is no full or sized view, only the bar. */
export function shownResultsView(view: ResultsView, hasResults: boolean): ResultsView {
  return hasResults ? view : view === 'collapsed' ? 'collapsed' : 'docked';
}

export function useWindowSize(): { width: number; height: number } {
  const [size, setSize] = useState(() => ({ width: window.innerWidth, height: window.innerHeight }));
  useEffect(() => {
    const onResize = () => {
      setSize((s) =>
        s.width === window.innerWidth && s.height === window.innerHeight
          ? s
          : { width: window.innerWidth, height: window.innerHeight },
      );
    };
    window.addEventListener('resize', onResize);
    return () => {
      window.removeEventListener('resize', onResize);
    };
  }, []);
  return size;
}

/** Ask the canvas to fit once the grid has its new size (xyflow measures it on the next frames). */
export function fitSoon(): () => void {
  const t = setTimeout(() => {
    editorStore.getState().requestFit();
  }, 80);
  return () => {
    clearTimeout(t);
  };
}

/**
 * The grid. Its columns follow the palette and the side panel; the current zoom of the canvas is
 * the CSS variable --gs-zoom (node captions keep a readable size on screen when zoomed out).
 */
export function AppShell({ children }: { children: ReactNode }) {
  const palette = useEditor((s) => s.panels.palette);
  const side = useEditor((s) => s.panels.side);
  const userSideWidth = useEditor((s) => s.panels.sideWidth);
  const hasResults = useEditor(selectHasResults);
  const results = shownResultsView(
    useEditor((s) => s.panels.results),
    hasResults,
  );
  const { width } = useWindowSize();
  const paletteWidth = palette ? PALETTE_WIDTH : RAIL_WIDTH;
  const sideWidth = side ? sideWidthOf({ sideWidth: userSideWidth }, width, paletteWidth) : RAIL_WIDTH;

  const ref = useRef<HTMLDivElement>(null);
  const flow = useStoreApi();
  useLayoutEffect(() => {
    const el = ref.current;
    if (!el) return;
    let zoom = NaN;
    const apply = (z: number) => {
      if (z === zoom) return;
      zoom = z;
      el.style.setProperty('--gs-zoom', String(z));
    };
    apply(flow.getState().transform[2]);
    return flow.subscribe((s) => {
      apply(s.transform[2]);
    });
  }, [flow]);

  // A panel opened or closed: the canvas has another size, fit the drawing into it.
  const first = useRef(true);
  useEffect(() => {
    if (first.current) {
      first.current = false;
      return;
    }
    return fitSoon();
  }, [palette, side]);

  const classes = ['gs-app'];
  if (!palette) classes.push('gs-app--palette-collapsed');
  if (!side) classes.push('gs-app--side-collapsed');
  if (results === 'full') classes.push('gs-app--results-full');
  return (
    <div
      ref={ref}
      className={classes.join(' ')}
      style={{ gridTemplateColumns: `${String(paletteWidth)}px minmax(0, 1fr) ${String(sideWidth)}px` }}
      data-testid="app"
    >
      {children}
    </div>
  );
}

/** The button that collapses a panel to its rail and expands it again. */
export function PanelToggle({
  expanded,
  controls,
  name,
  onToggle,
  side,
}: {
  expanded: boolean;
  controls: string;
  /** what the panel is called: "components" gives "Hide components" / "Show components" */
  name: string;
  onToggle: () => void;
  /** where the panel is: its arrow points the way it collapses */
  side: 'left' | 'right' | 'bottom';
}) {
  const arrows = { left: ['«', '»'], right: ['»', '«'], bottom: ['▾', '▴'] }[side];
  const label = `${expanded ? 'Hide' : 'Show'} ${name}`;
  return (
    <button
      type="button"
      className={`gs-panel-toggle gs-panel-toggle--${side}`}
      aria-expanded={expanded}
      aria-controls={controls}
      aria-label={label}
      title={label}
      onClick={onToggle}
    >
      <span aria-hidden="true">{expanded ? arrows[0] : arrows[1]}</span>
    </button>
  );
}

/**
 * Drag (pointer capture) or keys on a splitter: `size` is the panel's size now, `toSize` turns
 * the pointer's travel since the press into a new size.
 */
export function useSplitter(
  size: number,
  setSize: (size: number) => void,
  toSize: (start: number, dx: number, dy: number) => number,
  onEnd?: () => void,
): { onPointerDown: (e: PointerEvent<HTMLElement>) => void } {
  const onPointerDown = (e: PointerEvent<HTMLElement>) => {
    if (e.button !== 0) return;
    e.preventDefault();
    const startX = e.clientX;
    const startY = e.clientY;
    const start = size;
    const target = e.currentTarget;
    target.setPointerCapture(e.pointerId);
    target.classList.add('gs-splitter--dragging');
    const move = (ev: globalThis.PointerEvent) => {
      setSize(toSize(start, ev.clientX - startX, ev.clientY - startY));
    };
    const up = () => {
      target.classList.remove('gs-splitter--dragging');
      target.removeEventListener('pointermove', move);
      target.removeEventListener('pointerup', up);
      target.removeEventListener('pointercancel', up);
      onEnd?.();
    };
    target.addEventListener('pointermove', move);
    target.addEventListener('pointerup', up);
    target.addEventListener('pointercancel', up);
  };
  return { onPointerDown };
}

/** The side panel (inspector, problems, state priority): collapses to a rail, resizes at its left edge. */
export function SidePanel({ children }: { children: ReactNode }) {
  const open = useEditor((s) => s.panels.side);
  const palette = useEditor((s) => s.panels.palette);
  const userWidth = useEditor((s) => s.panels.sideWidth);
  const togglePanel = useEditor((s) => s.togglePanel);
  const setPanels = useEditor((s) => s.setPanels);
  const { width: windowWidth } = useWindowSize();
  const paletteWidth = palette ? PALETTE_WIDTH : RAIL_WIDTH;
  const bounds = sideWidthBounds(windowWidth, paletteWidth);
  const width = sideWidthOf({ sideWidth: userWidth }, windowWidth, paletteWidth);
  const setWidth = (w: number) => {
    setPanels({ sideWidth: Math.round(Math.min(Math.max(w, bounds.min), bounds.max)) });
  };
  // the splitter is on the panel's left edge: dragging left widens it
  const drag = useSplitter(width, setWidth, (start, dx) => start - dx);
  const onKeyDown = (e: KeyboardEvent<HTMLElement>) => {
    const next = splitterKey(e.key, width, bounds, 'ArrowLeft');
    if (next === null) return;
    e.preventDefault();
    setWidth(next);
  };
  return (
    <aside className={`gs-side${open ? '' : ' gs-side--collapsed'}`} aria-label="Details">
      {open ? (
        <div
          className="gs-splitter gs-splitter--vertical"
          role="separator"
          aria-orientation="vertical"
          aria-label="Resize the details panel"
          aria-controls="gs-side-body"
          aria-valuenow={width}
          aria-valuemin={bounds.min}
          aria-valuemax={bounds.max}
          tabIndex={0}
          onPointerDown={drag.onPointerDown}
          onKeyDown={onKeyDown}
          onDoubleClick={() => {
            setPanels({ sideWidth: null });
          }}
          title="Drag, or arrow keys, to resize; double-click for the default width"
        />
      ) : null}
      <div className="gs-rail gs-rail--side">
        <PanelToggle
          expanded={open}
          controls="gs-side-body"
          name="details"
          side="right"
          onToggle={() => {
            togglePanel('side');
          }}
        />
        {open ? null : (
          <span className="gs-rail__title" aria-hidden="true">
            Inspector · Problems · Priority
          </span>
        )}
      </div>
      <div className="gs-side__body" id="gs-side-body" hidden={!open}>
        {children}
      </div>
    </aside>
  );
}
