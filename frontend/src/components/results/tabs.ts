// The tabs of the results: the model's matrices in three views, the shift table and the dynamics.
import type { MatrixName } from '../../model/types';
import type { ResultsTab } from '../../store/editor';

export interface ResultsTabSpec {
  id: ResultsTab;
  title: string;
  /** the model's matrices the tab shows (none: the tab shows a computation of its own) */
  matrices: MatrixName[];
  /** the vectors x and q too */
  vectors?: boolean;
}

export const TABS: ResultsTabSpec[] = [
  { id: 'state-space', title: 'State space', matrices: ['A', 'B', 'C', 'D'] },
  { id: 'step1', title: 'Step I', matrices: ['M_bar', 'A_bar', 'B_bar', 'C_bar', 'J_f'] },
  { id: 'coordinates', title: 'Coordinates', matrices: ['J_x', 'M_q', 'A_q', 'B_q'], vectors: true },
  // shown while the drawing has clutches (or a shift table): the transmission's modes
  { id: 'shift-table', title: 'Shift table', matrices: [] },
  // the dynamics (POST /analysis): modes, Bode plots, time responses, shifts
  { id: 'analysis', title: 'Analysis', matrices: [] },
];

/** The tabs while the drawing has no clutches and no shift table. */
export const MODEL_TABS = TABS.filter((t) => t.id !== 'shift-table');

/** The tabs that show a computation of their own, not the model of Compute. */
export function ownComputation(tab: ResultsTab | undefined): boolean {
  return tab === 'shift-table' || tab === 'analysis';
}

/** What the definitions shown with a tab's matrices are used in ("Used in A and B"). */
export const SHOWN_WITH_DEFINITIONS: Record<ResultsTab, string> = {
  'state-space': 'A and B',
  step1: 'these matrices',
  coordinates: 'these matrices',
  'shift-table': '',
  analysis: '',
};
