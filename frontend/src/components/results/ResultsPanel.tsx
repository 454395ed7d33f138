// The results under the drawing: a bar of tabs over the model's matrices (ModelResults), the shift
// table (ShiftTablePanel) and the dynamics (AnalysisPanel); collapsible, resizable, or full height.
import { useEffect, useRef, useState, type KeyboardEvent } from 'react';
import { clampResultsHeight, resultsHeight as resultsHeightOf, resultsHeightBounds } from '../../model/view';
import { useEditor } from '../../store/hooks';
import { preloadTex } from '../../tex/render';
import { AnalysisPanel } from '../analysis/AnalysisPanel';
import {
  fitSoon,
  selectHasResults,
  selectHasShiftElements,
  shownResultsView,
  Splitter,
  useSplitter,
  useWindowSize,
} from '../Panels';
import { ShiftTablePanel } from '../shiftTable/ShiftTablePanel';
import { ScrollRootContext } from '../visibility';
import { useComputeFreshness } from './freshness';
import { ModelResults } from './ModelResults';
import { ResultsBar } from './ResultsBar';
import { measureRoom, useResultsRoom } from './room';
import { MODEL_TABS, ownComputation, TABS } from './tabs';

export function ResultsPanel() {
  const tab = useEditor((s) => s.resultsTab);
  const hasContent = useEditor(selectHasResults);
  const view = shownResultsView(
    useEditor((s) => s.panels.results),
    hasContent,
  );
  const userHeight = useEditor((s) => s.panels.resultsHeight);
  const setPanels = useEditor((s) => s.setPanels);
  const setResultsView = useEditor((s) => s.setResultsView);
  const open = view !== 'collapsed';
  const room = useResultsRoom();
  const { height: windowHeight } = useWindowSize();
  const height = resultsHeightOf({ resultsHeight: userHeight }, room, windowHeight);
  const bounds = resultsHeightBounds(room);
  const freshness = useComputeFreshness();
  const hasShift = useEditor(selectHasShiftElements);
  const tabs = hasShift ? TABS : MODEL_TABS;
  const activeTab = tabs.find((t) => t.id === tab) ?? tabs[0];

  const sized = open && hasContent;
  const [body, setBody] = useState<HTMLDivElement | null>(null);
  // KaTeX (its CSS and worker) is loaded when results are first shown, not with the editor
  useEffect(() => {
    if (hasContent) preloadTex();
  }, [hasContent]);
  // Opening or closing the results (or their full view, or back) gives the canvas another size:
  // fit the drawing into it.
  const layoutKey = `${String(sized)}:${view}`;
  const shownAs = useRef(layoutKey);
  useEffect(() => {
    if (layoutKey === shownAs.current) return;
    shownAs.current = layoutKey;
    // the full view hides the canvas: it is fitted when it comes back
    if (layoutKey.endsWith(':full')) return;
    return fitSoon();
  }, [layoutKey]);
  const setHeight = (h: number) => {
    setPanels({ resultsHeight: clampResultsHeight(h, measureRoom()) });
  };
  // the splitter is on the results' top edge: dragging up makes them taller
  const drag = useSplitter(height, setHeight, (start, _dx, dy) => start - dy);
  // Escape in the full view goes back to the drawing (not from a text field or a menu)
  const onSectionKeyDown = (e: KeyboardEvent<HTMLElement>) => {
    if (e.key !== 'Escape' || view !== 'full' || e.defaultPrevented) return;
    const t = e.target;
    if (t instanceof HTMLInputElement && t.type !== 'checkbox' && t.type !== 'radio') return;
    if (t instanceof HTMLTextAreaElement || t instanceof HTMLSelectElement) return;
    e.preventDefault();
    setResultsView('docked');
  };
  return (
    <section
      className={`gs-results${sized ? '' : ' gs-results--compact'}${sized && view === 'full' ? ' gs-results--full' : ''}`}
      aria-label="Results"
      data-view={view}
      style={sized && view === 'docked' ? { height } : undefined}
      onKeyDown={onSectionKeyDown}
    >
      {sized && view === 'docked' ? (
        <Splitter
          label="Resize results panel"
          controls="gs-results-body"
          orientation="horizontal"
          size={height}
          bounds={bounds}
          grow="ArrowUp"
          onSize={setHeight}
          onPointerDown={drag.onPointerDown}
          onReset={() => {
            setPanels({ resultsHeight: null });
          }}
          what="height"
        />
      ) : null}
      <ResultsBar tabs={tabs} active={activeTab?.id} view={view} hasContent={hasContent} stale={freshness.result !== null} />
      {open ? (
        <ScrollRootContext.Provider value={body}>
          <div className="gs-results__body" id="gs-results-body" ref={setBody}>
            {activeTab?.id === 'shift-table' ? (
              <div role="tabpanel" id="panel-shift-table" aria-labelledby="tab-shift-table">
                <ShiftTablePanel />
              </div>
            ) : null}
            {activeTab?.id === 'analysis' ? (
              <div role="tabpanel" id="panel-analysis" aria-labelledby="tab-analysis">
                <AnalysisPanel />
              </div>
            ) : null}
            {ownComputation(activeTab?.id) ? null : <ModelResults tab={activeTab} freshness={freshness} />}
          </div>
        </ScrollRootContext.Provider>
      ) : null}
    </section>
  );
}
