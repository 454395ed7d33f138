// The export slice: the Export menu's POST /export of the present drawing, saved under the
// service's file name, with progress and failures in the message bar.
import {
  exportEntry,
  exportFileName,
  exportProblem,
  readinessOf,
  type ExportFormat,
  type ExportReadiness,
} from '../../model/exports';
import { errorText, runRequest, type RequestState } from '../request';
import type { SliceCreator } from '../types';

/** The export request: the format being exported (or last exported), and how it went. */
export interface ExportState extends RequestState {
  format?: ExportFormat;
}

export interface ExportSlice {
  /** the format being exported (POST /export), or null (the same as exportRequest's format while it runs) */
  exporting: ExportFormat | null;
  /** the export as a request like the others (running since, error, notice) */
  exportRequest: ExportState;

  /** What the Export menu needs to know of the drawing (exportProblem says why an entry is off). */
  exportReadiness: () => ExportReadiness;
  /** POST /export?format=F of the present drawing, saved under the service's file name. */
  exportModel: (format: ExportFormat) => Promise<void>;
  cancelExport: () => void;
}

export const createExportSlice: SliceCreator<ExportSlice> = (ctx) => (set, get) => ({
  exporting: null,
  exportRequest: { status: 'idle' },

  exportReadiness: () => {
    const s = get();
    return readinessOf(s.history.present.components.length, Object.keys(s.pendingInputs).length, s.validation);
  },

  exportModel: async (format) => {
    const entry = exportEntry(format);
    const problem = exportProblem(entry, get().exportReadiness());
    if (problem !== null) {
      set({ message: { kind: 'error', text: `Not exported: ${problem}` } });
      return;
    }
    const doc = get().history.present;
    await runRequest(ctx.requests.export, {
      started: (run) =>
        set({
          exporting: format,
          exportRequest: { status: 'running', startedAt: run.startedAt, format },
          message: { kind: 'info', text: `Exporting the ${entry.label}…` },
        }),
      send: (run) => ctx.api.exportFile(doc, format, run.signal),
      answered: (file) => {
        const fileName = exportFileName(file.disposition, doc.name, entry);
        ctx.saveFile(file.blob, fileName);
        set({
          exporting: null,
          exportRequest: { status: 'done', format },
          message: { kind: 'info', text: `Exported ${fileName} (${entry.label}).` },
        });
      },
      cancelled: () =>
        set({
          exporting: null,
          exportRequest: { status: 'idle', format, notice: 'Export cancelled.' },
          message: { kind: 'info', text: 'Export cancelled.' },
        }),
      failed: (error) =>
        set({
          exporting: null,
          exportRequest: { status: 'error', format, error },
          message: { kind: 'error', text: `Not exported (${entry.label}): ${errorText(error)}` },
        }),
    });
  },

  cancelExport: () => {
    ctx.requests.export.cancel();
  },
});
