// The document slice: the drawing as xyflow nodes (edges derived from their ports), the document
// meta and the undo history of documents, and the edits of them (wiring: the wiring slice).
// Everything that changes the document goes through `commitGraph`, which records an undo step,
// autosaves and schedules validation.
import { applyEdgeChanges, applyNodeChanges, type EdgeChange, type NodeChange } from '@xyflow/react';
import {
  createComponent,
  disconnectFrom,
  freeSpot,
  ID_PATTERN,
  LIMITS,
  newId,
  renameReferences,
  setPort,
  type XY,
} from '../../model/components';
import { checkConnection } from '../../model/connections';
import {
  documentToGraph,
  edgesFromNodes,
  graphToDocument,
  makeNode,
  withComponent,
  type DocumentMeta,
  type GearNode,
  type WireEdge,
} from '../../model/document';
import * as hist from '../../model/history';
import type { DrawingLayout } from '../../model/layout';
import { moveState, placeState } from '../../model/priority';
import { renamePending } from '../../model/inputs';
import { cleanShiftTable, renameInShiftTable } from '../../model/shiftTable';
import { makeAllSymbolic } from '../../model/symbolic';
import type { WireRoutes } from '../../model/wires';
import type { ComponentType, DraftComponent, DraftDocument } from '../../model/types';
import type { EditorContext, SliceCreator } from '../types';
import { dropStaleModeMarks } from './analysis';
import { autosave, keepRoutes } from './files';
import { prunePendingInputs, refreshSeverity, scheduleValidation } from './validation';
import { clearMessage } from './view';

export interface DocumentSlice {
  nodes: GearNode[];
  edges: WireEdge[];
  meta: DocumentMeta;
  history: hist.History<DraftDocument>;
  /**
   * The routes of the last automatic layout by wire id (not part of the document): a wire is drawn
   * along its route while its two nodes are where the layout put them (WireEdge), else as a step path.
   */
  wireRoutes: WireRoutes;

  onNodesChange: (changes: NodeChange<GearNode>[]) => void;
  onEdgesChange: (changes: EdgeChange<WireEdge>[]) => void;
  /**
   * Add a component (selected) at `at`, or at a free spot near `near`; with `connectTo`, its port
   * is wired to that shaft in the same undo step (unwired, with the reason as a message, if the
   * shaft cannot take it).
   */
  addComponent: (
    type: ComponentType,
    where?: { at?: XY; near?: XY; connectTo?: { port: string; shaft: string } },
  ) => string;
  deleteElements: (nodeIds: readonly string[], edgeIds: readonly string[]) => void;
  deleteSelection: () => void;
  updateComponent: (id: string, update: (c: DraftComponent) => DraftComponent, mergeKey?: string) => void;
  renameComponent: (oldId: string, newIdValue: string) => string | null;
  setMeta: (patch: Partial<Pick<DocumentMeta, 'name' | 'description'>>, mergeKey?: string) => void;
  /** Every fixed-number parameter becomes a symbol with that value: one undo step; returns how many. */
  makeAllSymbolic: () => number;
  moveState: (id: string, delta: number) => void;
  /** Put a state at index `toIndex` of x (a drop in the priority list): one undo step. */
  placeState: (id: string, toIndex: number) => void;
  select: (ids: readonly string[]) => void;
  undo: () => void;
  redo: () => void;
  /** Lay the drawing out automatically (ELK), as one undo step. */
  tidyLayout: () => Promise<void>;
}

function selectedEdgeIds(edges: readonly WireEdge[]): Set<string> {
  return new Set(edges.filter((e) => e.selected).map((e) => e.id));
}

/**
 * Record the graph as the new document: undo step, autosave, validation. A change of the document is
 * the next action: the message of the one before is cleared (an action that reports sets its own after).
 */
export function commitGraph(ctx: EditorContext, nodes: GearNode[], meta: DocumentMeta, mergeKey?: string): void {
  const { get, set } = ctx;
  const doc = graphToDocument(nodes, meta);
  const options: hist.CommitOptions = { now: ctx.now() };
  if (mergeKey !== undefined) options.key = mergeKey;
  const history = hist.commit(get().history, doc, options);
  set({ nodes, meta, edges: edgesFromNodes(nodes, selectedEdgeIds(get().edges)), history });
  clearMessage(ctx);
  dropStaleModeMarks(ctx);
  prunePendingInputs(ctx);
  autosave(ctx, history.present);
  scheduleValidation(ctx, history.present);
}

/** New nodes from a document, keeping selection and measurements of nodes that stay. */
function reconcile(previous: readonly GearNode[], next: GearNode[], keepSelection: boolean): GearNode[] {
  const byId = new Map(previous.map((n) => [n.id, n]));
  return next.map((n) => {
    const old = byId.get(n.id);
    if (!old) return n;
    const out: GearNode = { ...n };
    if (old.measured) out.measured = old.measured;
    if (keepSelection && old.selected) out.selected = true;
    return out;
  });
}

/** Show a document from the history (undo/redo). */
function showDocument(ctx: EditorContext, doc: DraftDocument, history: hist.History<DraftDocument>): void {
  const graph = documentToGraph(doc);
  const nodes = reconcile(ctx.get().nodes, graph.nodes, true);
  ctx.set({ nodes, edges: edgesFromNodes(nodes), meta: graph.meta, history });
  clearMessage(ctx);
  prunePendingInputs(ctx);
  autosave(ctx, doc);
  scheduleValidation(ctx, doc);
}

export const createDocumentSlice: SliceCreator<DocumentSlice> = (ctx) => (set, get) => ({
  nodes: ctx.start.graph.nodes,
  edges: ctx.start.graph.edges,
  meta: ctx.start.graph.meta,
  history: hist.createHistory(ctx.start.doc),
  wireRoutes: ctx.start.routes,

  onNodesChange: (changes) => {
    const kept = changes.filter((c) => c.type !== 'remove');
    if (kept.length === 0) return;
    const moved = new Set(kept.filter((c) => c.type === 'position').map((c) => c.id));
    let nodes = applyNodeChanges(kept, get().nodes);
    if (moved.size > 0) {
      nodes = nodes.map((n) => {
        if (!moved.has(n.id) || !n.data.autoPlaced) return n;
        const data = { ...n.data };
        delete data.autoPlaced;
        return { ...n, data };
      });
    }
    // A drag is committed when it ends (dragging: false); moves with the arrow keys
    // (dragging undefined) are committed at once, merged into one undo step.
    const positions = kept.filter((c) => c.type === 'position');
    if (positions.some((c) => c.dragging === false)) commitGraph(ctx, nodes, get().meta);
    else if (positions.length > 0 && positions.every((c) => c.dragging === undefined)) {
      commitGraph(ctx, nodes, get().meta, 'keyboard-move');
    } else set({ nodes });
  },

  onEdgesChange: (changes) => {
    const kept = changes.filter((c) => c.type === 'select');
    if (kept.length === 0) return;
    set({ edges: applyEdgeChanges(kept, get().edges) });
  },

  addComponent: (type, where = {}) => {
    const nodes = get().nodes;
    const id = newId(
      type,
      nodes.map((n) => n.id),
    );
    const at =
      where.at ??
      freeSpot(
        nodes.map((n) => n.position),
        where.near ?? { x: 0, y: 0 },
      );
    const position = { x: Math.round(at.x), y: Math.round(at.y) };
    let component = createComponent(type, id);
    let refused: string | null = null;
    if (where.connectTo) {
      const { port, shaft } = where.connectTo;
      const map = new Map([...nodes.map((n) => [n.id, n.data.component] as const), [id, component] as const]);
      const check = checkConnection((k) => map.get(k), { source: id, sourceHandle: port, target: shaft, targetHandle: null });
      if (check.ok) component = setPort(component, port, shaft);
      else refused = check.reason;
    }
    const node = makeNode(component, position, { selected: true });
    const next = [...nodes.map((n) => (n.selected ? { ...n, selected: false } : n)), node];
    commitGraph(ctx, next, get().meta);
    // (after the commit, which clears the message of the action before)
    if (refused !== null) set({ message: { kind: 'error', text: refused } });
    return id;
  },

  deleteElements: (nodeIds, edgeIds) => {
    const removed = new Set(nodeIds);
    if (removed.size === 0 && edgeIds.length === 0) return;
    let nodes = get().nodes.filter((n) => !removed.has(n.id));
    nodes = nodes.map((n) => {
      let c = n.data.component;
      for (const id of removed) c = disconnectFrom(c, id);
      return c === n.data.component ? n : withComponent(n, c);
    });
    for (const edgeId of edgeIds) {
      const cut = edgeId.indexOf(':');
      if (cut < 0) continue;
      const source = edgeId.slice(0, cut);
      const port = edgeId.slice(cut + 1);
      nodes = nodes.map((n) => (n.id === source ? withComponent(n, setPort(n.data.component, port, null)) : n));
    }
    const meta = { ...get().meta };
    if (meta.statePriority) meta.statePriority = meta.statePriority.filter((id) => !removed.has(id));
    const shiftTable = cleanShiftTable(meta.shiftTable, new Set(nodes.map((n) => n.id)));
    if (shiftTable) meta.shiftTable = shiftTable;
    else delete meta.shiftTable;
    commitGraph(ctx, nodes, meta);
  },

  deleteSelection: () => {
    const { nodes, edges } = get();
    get().deleteElements(
      nodes.filter((n) => n.selected).map((n) => n.id),
      edges.filter((e) => e.selected).map((e) => e.id),
    );
  },

  updateComponent: (id, update, mergeKey) => {
    const nodes = get().nodes.map((n) => (n.id === id ? withComponent(n, update(n.data.component)) : n));
    commitGraph(ctx, nodes, get().meta, mergeKey);
  },

  renameComponent: (oldId, newIdValue) => {
    if (newIdValue === oldId) return null;
    if (!ID_PATTERN.test(newIdValue)) {
      return 'An id starts with a letter or "_", then letters, digits, "_", "." or "-".';
    }
    if (newIdValue.length > LIMITS.id_max_length) return `An id has at most ${LIMITS.id_max_length} characters.`;
    if (get().nodes.some((n) => n.id === newIdValue)) return `The id "${newIdValue}" is already used.`;
    const nodes = get().nodes.map((n) => {
      const c = renameReferences(n.data.component, oldId, newIdValue);
      if (n.id === oldId) return withComponent(n, { ...c, id: newIdValue });
      return c === n.data.component ? n : withComponent(n, c);
    });
    const meta = { ...get().meta };
    if (meta.statePriority) meta.statePriority = meta.statePriority.map((id) => (id === oldId ? newIdValue : id));
    if (meta.shiftTable) meta.shiftTable = renameInShiftTable(meta.shiftTable, oldId, newIdValue);
    const pending = get().pendingInputs;
    set({ pendingInputs: renamePending(pending, oldId, newIdValue) });
    commitGraph(ctx, nodes, meta);
    if (get().pendingInputs !== pending) refreshSeverity(ctx);
    return null;
  },

  setMeta: (patch, mergeKey) => {
    const { name, description, ...rest } = { ...get().meta, ...patch };
    const meta: DocumentMeta = rest;
    if (name) meta.name = name;
    if (description) meta.description = description;
    commitGraph(ctx, get().nodes, meta, mergeKey);
  },

  makeAllSymbolic: () => {
    const { components, changed } = makeAllSymbolic(get().nodes.map((n) => n.data.component));
    if (changed === 0) {
      set({ message: { kind: 'info', text: 'Every parameter is a symbol already.' } });
      return 0;
    }
    const byId = new Map(components.map((c) => [c.id, c]));
    const nodes = get().nodes.map((n) => {
      const c = byId.get(n.id);
      return c && c !== n.data.component ? withComponent(n, c) : n;
    });
    commitGraph(ctx, nodes, get().meta);
    set({
      message: {
        kind: 'info',
        text: `${String(changed)} fixed number${changed === 1 ? ' is now a symbol' : 's are now symbols'} with the same value${changed === 1 ? '' : 's'} (Undo takes it back). Compute to see them in the results.`,
      },
    });
    return changed;
  },

  moveState: (id, delta) => {
    const components = get().nodes.map((n) => n.data.component);
    const statePriority = moveState(components, get().meta.statePriority, id, delta);
    commitGraph(ctx, get().nodes, { ...get().meta, statePriority });
  },

  placeState: (id, toIndex) => {
    const components = get().nodes.map((n) => n.data.component);
    const statePriority = placeState(components, get().meta.statePriority, id, toIndex);
    commitGraph(ctx, get().nodes, { ...get().meta, statePriority });
  },

  select: (ids) => {
    const wanted = new Set(ids);
    const nodes = get().nodes.map((n) => {
      const selected = wanted.has(n.id);
      return Boolean(n.selected) === selected ? n : { ...n, selected };
    });
    const edges = get().edges.map((e) => (e.selected ? { ...e, selected: false } : e));
    const first = ids.find((id) => nodes.some((n) => n.id === id));
    set({
      nodes,
      edges,
      focusRequest: first ? { id: first, n: (get().focusRequest?.n ?? 0) + 1 } : get().focusRequest,
    });
  },

  undo: () => {
    const history = hist.undo(get().history);
    if (history !== get().history) showDocument(ctx, history.present, history);
  },

  redo: () => {
    const history = hist.redo(get().history);
    if (history !== get().history) showDocument(ctx, history.present, history);
  },

  tidyLayout: async () => {
    const doc = get().history.present;
    if (doc.components.length === 0) return;
    clearMessage(ctx);
    let laid: DrawingLayout;
    try {
      laid = await ctx.layout(doc);
    } catch (e) {
      set({ message: { kind: 'error', text: `The layout failed: ${e instanceof Error ? e.message : String(e)}` } });
      return;
    }
    // The drawing changed meanwhile: its layout is no longer wanted.
    if (get().history.present !== doc) return;
    const nodes = get().nodes.map((n) => {
      const p = laid.positions[n.id];
      if (!p) return n;
      const data = { ...n.data };
      delete data.autoPlaced;
      return { ...n, position: { x: p.x, y: p.y }, data };
    });
    commitGraph(ctx, nodes, get().meta);
    // the wires along ELK's routes, while their nodes stay where it put them (undo and redo keep them)
    keepRoutes(ctx, laid.routes);
    set({ fitRequest: get().fitRequest + 1 });
  },
});
