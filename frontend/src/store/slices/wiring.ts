// The wiring slice: wires from a port to a shaft, with the mouse (xyflow's connections), from the
// inspector's port choice, or with the keyboard (Enter on a port handle, then the arrow keys).
import type { Connection } from '@xyflow/react';
import { findSlot, setPort } from '../../model/components';
import { checkConnection, shaftsForPort, type ConnectionRequest } from '../../model/connections';
import { withComponent } from '../../model/document';
import { firstTarget, stepTarget, targetOrder } from '../../model/keyboard';
import type { DraftComponent } from '../../model/types';
import type { EditorContext, SliceCreator } from '../types';
import { commitGraph } from './document';

/** A wire being made with the keyboard: from a port, to the picked one of the shafts it may take. */
export interface KeyConnect {
  node: string;
  port: string;
  /** the shafts the port may take, in keyboard order */
  targets: string[];
  target: string | undefined;
}

export interface WiringSlice {
  /** The wire being made with the keyboard (Enter on a port handle), if any. */
  keyConnect: KeyConnect | null;

  onConnect: (connection: Connection) => void;
  isValidConnection: (connection: ConnectionRequest) => boolean;
  /** Wire a port to a shaft, move its wire, or (null) remove it: one undo step. */
  connectPort: (node: string, port: string, shaft: string | null, mergeKey?: string) => void;
  /** Keyboard wiring: start at a port, step through its shafts, connect the picked one, or cancel. */
  startKeyConnect: (node: string, port: string) => void;
  stepKeyConnect: (delta: number) => void;
  finishKeyConnect: () => void;
  cancelKeyConnect: () => void;
}

function keyConnectText(k: KeyConnect): string {
  const i = k.target === undefined ? 0 : k.targets.indexOf(k.target) + 1;
  return `Wiring the port ${k.port} of ${k.node} to ${k.target ?? '…'} (${i} of ${k.targets.length}): arrow keys or Tab choose the shaft, Enter connects, Escape cancels.`;
}

/** The drawing's components by id. */
function lookup(ctx: EditorContext): (id: string) => DraftComponent | undefined {
  const map = new Map(ctx.get().nodes.map((n) => [n.id, n.data.component]));
  return (id) => map.get(id);
}

export const createWiringSlice: SliceCreator<WiringSlice> = (ctx) => (set, get) => ({
  keyConnect: null,

  isValidConnection: (connection) => checkConnection(lookup(ctx), connection).ok,

  onConnect: (connection) => {
    const check = checkConnection(lookup(ctx), connection);
    if (!check.ok) {
      set({ message: { kind: 'error', text: check.reason } });
      return;
    }
    const nodes = get().nodes.map((n) =>
      n.id === check.port.node ? withComponent(n, setPort(n.data.component, check.port.handle, check.shaft)) : n,
    );
    commitGraph(ctx, nodes, get().meta);
  },

  connectPort: (node, port, shaft, mergeKey) => {
    const owner = get().nodes.find((n) => n.id === node);
    if (!owner) return;
    if (shaft !== null) {
      const components = get().nodes.map((n) => n.data.component);
      if (!shaftsForPort(components, node, port).includes(shaft)) {
        const check = checkConnection(lookup(ctx), { source: node, sourceHandle: port, target: shaft, targetHandle: null });
        set({ message: { kind: 'error', text: check.ok ? `${shaft} cannot take the port ${port} of ${node}.` : check.reason } });
        return;
      }
    }
    const nodes = get().nodes.map((n) => (n.id === node ? withComponent(n, setPort(n.data.component, port, shaft)) : n));
    commitGraph(ctx, nodes, get().meta, mergeKey);
  },

  startKeyConnect: (node, port) => {
    const nodes = get().nodes;
    const owner = nodes.find((n) => n.id === node);
    if (!owner) return;
    const ids = new Set(shaftsForPort(nodes.map((n) => n.data.component), node, port));
    const targets = nodes.filter((n) => ids.has(n.id)).map((n) => ({ id: n.id, position: n.position }));
    const target = firstTarget(targets, owner.position, findSlot(owner.data.component, port)?.value);
    if (target === undefined) {
      set({ keyConnect: null, message: { kind: 'error', text: `No shaft can take the port ${port} of ${node}: add one first.` } });
      return;
    }
    const keyConnect = { node, port, targets: targetOrder(targets), target };
    set({ keyConnect, message: { kind: 'info', text: keyConnectText(keyConnect) } });
  },

  stepKeyConnect: (delta) => {
    const k = get().keyConnect;
    if (!k) return;
    const keyConnect = { ...k, target: stepTarget(k.targets, k.target, delta) };
    set({ keyConnect, message: { kind: 'info', text: keyConnectText(keyConnect) } });
  },

  finishKeyConnect: () => {
    const k = get().keyConnect;
    if (!k) return;
    set({ keyConnect: null, message: null });
    if (k.target !== undefined) {
      get().connectPort(k.node, k.port, k.target);
      if (!get().message) set({ message: { kind: 'info', text: `Wired the port ${k.port} of ${k.node} to ${k.target}.` } });
    }
  },

  cancelKeyConnect: () => {
    if (!get().keyConnect) return;
    set({ keyConnect: null, message: { kind: 'info', text: 'Wiring cancelled.' } });
  },
});
