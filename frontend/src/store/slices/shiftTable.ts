// The shift table slice: editing document.shift_table (each change one undo step, model-neutral),
// applying a gear to the drawing, and the transmission analysis of the table (POST /shift-table).
import { withComponent } from '../../model/document';
import {
  addGear,
  driveKey,
  gearsKey,
  keepGears,
  normalizeTable,
  removeGear,
  renameGear,
  setEnds,
  shiftElements,
  toggleElement,
  toggleShaft,
  withEngagement,
} from '../../model/shiftTable';
import type { DraftDocument, ShiftGear, ShiftTable, ShiftTableAnswer } from '../../model/types';
import { runningState, runRequest, type RequestState } from '../request';
import type { SliceCreator } from '../types';
import { commitGraph } from './document';

/**
 * The transmission analysis (POST /shift-table) of the shift table: the answer for the table's gears
 * (Analyze) and the answer with every combination (Find all gears). Not part of the document.
 */
export interface ShiftTableAnalysisState extends RequestState {
  /** what is running or failed: every combination, or the table's gears */
  enumerate?: boolean;
  /** the last answer (either kind): the table's rows read their numbers from it */
  answer?: ShiftTableAnswer;
  /** driveKey and gearsKey of the document the answer belongs to (stale once they differ) */
  answerDrive?: string;
  answerGears?: string;
  /** the last answer of "Find all gears" */
  found?: ShiftTableAnswer;
  foundDrive?: string;
  errorDrive?: string;
  errorGears?: string;
  errorDoc?: DraftDocument;
}

export interface ShiftTableSlice {
  shiftTableAnalysis: ShiftTableAnalysisState;
  /**
   * The table is being edited ("Edit table"): only then are its cells buttons that engage or open an
   * element, and its names and ✕ fields; otherwise a click anywhere on a row applies the gear. Not part
   * of the document: a loaded document starts out of it.
   */
  shiftTableEditing: boolean;

  setShiftTableEditing: (editing: boolean) => void;

  /** Replace the shift table (undefined: none); `mergeKey` merges typing into one undo step. */
  setShiftTable: (table: ShiftTable | undefined, mergeKey?: string) => void;
  /** The shafts the drive enters and leaves (undefined: not chosen). */
  setShiftEnds: (ends: { input?: string | undefined; output?: string | undefined }) => void;
  /** Report (or stop reporting) the speed of a further shaft in the analysis (the table's `shafts`). */
  toggleShiftShaft: (shaft: string) => void;
  /** A new gear at the end (nothing engaged), the table in edit mode (its cells to tick); returns its name. */
  addGear: () => string;
  removeGear: (index: number) => void;
  /** Rename a gear: null, or why the name is refused (empty, too long, taken). */
  renameGear: (index: number, name: string) => string | null;
  /** Engage a clutch in a gear, or open it again. */
  toggleShiftElement: (index: number, clutch: string) => void;
  /** Add found gears to the table (those whose engagement it does not have yet): one undo step. */
  keepGears: (gears: readonly { name: string; engaged: readonly string[] }[]) => void;
  /** Set every clutch's `engaged` to whether the gear engages it (one undo step), then compute. */
  applyGear: (gear: Pick<ShiftGear, 'engaged'> & { name?: string }) => Promise<void>;
  /** POST /shift-table for the table's gears, or (enumerate) for every combination. */
  analyzeShiftTable: (enumerate: boolean) => Promise<void>;
  /** Stop the running analysis of the shift table (the previous answer stays). */
  cancelShiftTable: () => void;
}

export const createShiftTableSlice: SliceCreator<ShiftTableSlice> = (ctx) => (set, get) => ({
  shiftTableAnalysis: { status: 'idle' },
  shiftTableEditing: false,

  setShiftTableEditing: (editing) => set({ shiftTableEditing: editing }),

  setShiftTable: (table, mergeKey) => {
    const meta = { ...get().meta };
    const normalized = normalizeTable(table);
    if (normalized) meta.shiftTable = normalized;
    else delete meta.shiftTable;
    commitGraph(ctx, get().nodes, meta, mergeKey);
  },

  setShiftEnds: (ends) => {
    get().setShiftTable(setEnds(get().meta.shiftTable, ends));
  },

  toggleShiftShaft: (shaft) => {
    const order = get()
      .nodes.map((n) => n.data.component)
      .filter((c) => c.type === 'rigid_shaft')
      .map((c) => c.id);
    get().setShiftTable(toggleShaft(get().meta.shiftTable, shaft, order));
  },

  addGear: () => {
    const table = addGear(get().meta.shiftTable);
    get().setShiftTable(table);
    set({ shiftTableEditing: true });
    return table.modes[table.modes.length - 1]?.name ?? '';
  },

  removeGear: (index) => {
    const table = get().meta.shiftTable;
    if (table) get().setShiftTable(removeGear(table, index));
  },

  renameGear: (index, name) => {
    const table = get().meta.shiftTable;
    if (!table) return 'There is no shift table.';
    const renamed = renameGear(table, index, name);
    if (!renamed.ok) return renamed.message;
    get().setShiftTable(renamed.table, `gear-name:${String(index)}`);
    return null;
  },

  toggleShiftElement: (index, clutch) => {
    const table = get().meta.shiftTable;
    if (!table) return;
    const order = shiftElements(get().nodes.map((n) => n.data.component)).map((e) => e.id);
    get().setShiftTable(toggleElement(table, index, clutch, order));
  },

  keepGears: (gears) => {
    get().setShiftTable(keepGears(get().meta.shiftTable, gears));
  },

  applyGear: async (gear) => {
    const components = withEngagement(
      get().nodes.map((n) => n.data.component),
      gear.engaged,
    );
    const nodes = get().nodes.map((n, i) => {
      const c = components[i];
      return c && c !== n.data.component ? withComponent(n, c) : n;
    });
    commitGraph(ctx, nodes, get().meta);
    await get().runCompute();
  },

  analyzeShiftTable: async (enumerate) => {
    const doc = get().history.present;
    const drive = driveKey(doc);
    const table = doc.shift_table;
    const previous = get().shiftTableAnalysis;
    await runRequest(ctx.requests.shiftTableAnalysis, {
      started: (run) => set({ shiftTableAnalysis: { ...runningState(previous, run), enumerate } }),
      send: (run) => ctx.api.shiftTable(doc, { input: table?.input, output: table?.output, enumerate }, run.signal),
      answered: (answer) => {
        const next: ShiftTableAnalysisState = { status: 'done', answer, answerDrive: drive, answerGears: gearsKey(doc) };
        if (enumerate) {
          next.found = answer;
          next.foundDrive = drive;
        } else if (previous.found && previous.foundDrive !== undefined) {
          next.found = previous.found;
          next.foundDrive = previous.foundDrive;
        }
        set({ shiftTableAnalysis: next });
      },
      cancelled: () => {
        const restored: ShiftTableAnalysisState = {
          ...previous,
          status: previous.answer ? 'done' : 'idle',
          notice: 'Analysis cancelled.',
        };
        delete restored.error;
        set({ shiftTableAnalysis: restored });
      },
      failed: (error) => {
        const failed: ShiftTableAnalysisState = {
          ...previous,
          status: 'error',
          enumerate,
          error,
          errorDrive: drive,
          errorGears: gearsKey(doc),
          errorDoc: doc,
        };
        delete failed.notice;
        set({ shiftTableAnalysis: failed });
      },
    });
  },

  cancelShiftTable: () => {
    ctx.requests.shiftTableAnalysis.cancel();
  },
});
