import { ReactFlowProvider } from '@xyflow/react';
import { useEffect } from 'react';
import { Canvas } from './components/Canvas';
import { Inspector } from './components/Inspector';
import { MessageBar } from './components/MessageBar';
import { Palette } from './components/Palette';
import { AppShell, PaletteSplitter, SidePanel } from './components/Panels';
import { PriorityPanel } from './components/PriorityPanel';
import { ProblemsPanel } from './components/ProblemsPanel';
import { ReplaceDialog } from './components/ReplaceDialog';
import { ResultsPanel } from './components/results/ResultsPanel';
import { Toolbar } from './components/Toolbar';
import { editorStore } from './store/hooks';

const TEXT_INPUTS = new Set(['text', 'search', 'number', 'email', 'url', 'tel', 'password']);

/** Is the key going to a text field (which has its own undo)? Checkboxes and buttons are not. */
function isTyping(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable || target.tagName === 'TEXTAREA') return true;
  return target instanceof HTMLInputElement && TEXT_INPUTS.has(target.type);
}

export function App() {
  useEffect(() => {
    const state = editorStore.getState();
    void state.loadPresets();
    state.revalidate();
    const onKey = (e: KeyboardEvent) => {
      if (!(e.ctrlKey || e.metaKey) || isTyping(e.target)) return;
      const key = e.key.toLowerCase();
      if (key === 'z' && !e.shiftKey) {
        e.preventDefault();
        editorStore.getState().undo();
      } else if ((key === 'z' && e.shiftKey) || key === 'y') {
        e.preventDefault();
        editorStore.getState().redo();
      }
    };
    window.addEventListener('keydown', onKey);
    return () => {
      window.removeEventListener('keydown', onKey);
    };
  }, []);

  return (
    <ReactFlowProvider>
      <AppShell>
        <Toolbar />
        <MessageBar />
        <Palette />
        <main className="gs-main">
          <PaletteSplitter />
          <Canvas />
        </main>
        <SidePanel>
          <Inspector />
          <ProblemsPanel />
          <PriorityPanel />
        </SidePanel>
        <ResultsPanel />
        <ReplaceDialog />
      </AppShell>
    </ReactFlowProvider>
  );
}
