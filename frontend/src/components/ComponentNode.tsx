import { Handle, Position, useConnection, useUpdateNodeInternals, type NodeProps } from '@xyflow/react';
import { memo, useEffect, useRef, type CSSProperties, type KeyboardEvent } from 'react';
import { COMPONENT_DEFS, portSlots, type PortSlot, type Side } from '../model/components';
import { animationDelay, formatNumber, modeMarkVariables, type ModeMark } from '../model/analysis';
import { captionTitle, componentSpec } from '../model/captions';
import { TARGET_HANDLE, type GearNode } from '../model/document';
import { sideToward } from '../model/geometry';
import { connectKeyAction } from '../model/keyboard';
import { editorStore, useEditor } from '../store/hooks';
import { ComponentSymbol, NODE_SIZE } from './symbols';

const POSITION: Record<Side, Position> = {
  left: Position.Left,
  right: Position.Right,
  top: Position.Top,
  bottom: Position.Bottom,
};

function handleStyle(side: Side, fraction: number): CSSProperties {
  const pct = `${(fraction * 100).toFixed(1)}%`;
  return side === 'left' || side === 'right' ? { top: pct } : { left: pct };
}

function labelStyle(side: Side, fraction: number): CSSProperties {
  const pct = `${(fraction * 100).toFixed(1)}%`;
  switch (side) {
    case 'left':
      return { top: pct, right: '100%' };
    case 'right':
      return { top: pct, left: '100%' };
    case 'top':
      return { left: pct, bottom: '100%' };
    case 'bottom':
      return { left: pct, top: '100%' };
  }
}

function layoutSlots(slots: PortSlot[]): { slot: PortSlot; fraction: number }[] {
  const bySide = new Map<Side, PortSlot[]>();
  for (const s of slots) bySide.set(s.side, [...(bySide.get(s.side) ?? []), s]);
  return slots.map((slot) => {
    const group = bySide.get(slot.side) ?? [slot];
    const i = group.indexOf(slot);
    return { slot, fraction: (i + 1) / (group.length + 1) };
  });
}

/**
 * The nodes by id, built once per nodes array: every node's selectors run on every store change,
 * and a search of the array in each made opening a drawing of 2,000 nodes quadratic (minutes).
 * The first node of an id wins, as with Array.find.
 */
const nodeIndexes = new WeakMap<readonly GearNode[], Map<string, GearNode>>();
function nodeIndex(nodes: readonly GearNode[]): Map<string, GearNode> {
  let index = nodeIndexes.get(nodes);
  if (!index) {
    index = new Map();
    for (const n of nodes) if (!index.has(n.id)) index.set(n.id, n);
    nodeIndexes.set(nodes, index);
  }
  return index;
}

type UpdateNodeInternals = ReturnType<typeof useUpdateNodeInternals>;
/**
 * Nodes whose handles moved, sent to xyflow in one call after the effects of a render (a call
 * per node is a store update and a scan of the DOM per node: a tidy layout of a large drawing
 * turns many ports at once).
 */
const pendingInternals = new Map<UpdateNodeInternals, Set<string>>();
function updateInternalsSoon(update: UpdateNodeInternals, id: string) {
  const ids = pendingInternals.get(update);
  if (ids) {
    ids.add(id);
    return;
  }
  pendingInternals.set(update, new Set([id]));
  queueMicrotask(() => {
    const batch = pendingInternals.get(update);
    pendingInternals.delete(update);
    if (batch) update([...batch]);
  });
}

/**
 * Keys on a focused port handle: Enter (or Space) starts a wire, then the arrow keys or Tab
 * pick the shaft, Enter connects, Escape cancels. Handled keys do not reach xyflow's node
 * (which would select the node or move it).
 */
function onPortKeyDown(event: KeyboardEvent, node: string, port: string) {
  const state = editorStore.getState();
  const k = state.keyConnect;
  if (k?.node !== node || k.port !== port) {
    if (event.key !== 'Enter' && event.key !== ' ') return;
    state.startKeyConnect(node, port);
  } else {
    const action = connectKeyAction(event.key, event.shiftKey);
    if (action === null) return;
    if (action === 'connect') state.finishKeyConnect();
    else if (action === 'cancel') state.cancelKeyConnect();
    else state.stepKeyConnect(action.step);
  }
  event.preventDefault();
  event.stopPropagation();
}

function onPortBlur(node: string, port: string) {
  const k = editorStore.getState().keyConnect;
  if (k?.node === node && k.port === port) editorStore.getState().cancelKeyConnect();
}

/**
 * A shaft's part in the mode shown (Analysis tab): a halo whose opacity and size grow with
 * |shape|, a bar and the number; animated, the bar swings with Re(shape e^{iωt}) (slowed down).
 */
function ModeMarkView({ id, mark, animate }: { id: string; mark: ModeMark; animate: boolean }) {
  // the period is set here, from the one constant the delays are computed with
  const style = modeMarkVariables(mark) as CSSProperties;
  const delay = animate ? { animationDelay: `${animationDelay(mark).toFixed(3)}s` } : undefined;
  const degrees = Math.round((mark.phase * 180) / Math.PI);
  const text = formatNumber(mark.amplitude, 2);
  return (
    <span
      className={`gs-mode-mark${animate ? ' gs-mode-mark--animate' : ''}${mark.dominant ? ' gs-mode-mark--dominant' : ''}`}
      style={style}
      data-testid={`mode-mark-${id}`}
      data-amplitude={mark.amplitude.toFixed(3)}
      data-dominant={mark.dominant ? 'true' : undefined}
      title={`${id} in this mode: |shape| ${text}, phase ${String(degrees)}°${mark.dominant ? ' (dominant)' : ''} (a speed in rad/s, a torsion in rad)`}
      aria-label={`${id}: mode amplitude ${text}`}
    >
      <span className="gs-mode-mark__halo" style={delay} />
      <span className="gs-mode-mark__track">
        <span className="gs-mode-mark__fill" style={delay} />
      </span>
      <span className="gs-mode-mark__value">{text}</span>
    </span>
  );
}

/** One canvas node for every component type: its symbol, id and label, and its port handles. */
function ComponentNodeView({ id, data, selected }: NodeProps<GearNode>) {
  const component = data.component;
  const type = component.type;
  const size = NODE_SIZE[type];
  const severity = useEditor((s) => s.problemSeverity[id]);
  const isShaft = type === 'rigid_shaft' || type === 'flexible_shaft';
  // While a wire is dragged, a shaft that would accept it catches it anywhere on its body.
  const catches = useConnection((c) => {
    if (!isShaft || !c.inProgress || c.fromHandle.type !== 'source') return false;
    return editorStore.getState().isValidConnection({
      source: c.fromHandle.nodeId,
      sourceHandle: c.fromHandle.id ?? null,
      target: id,
      targetHandle: TARGET_HANDLE,
    });
  });
  // A wire being made with the keyboard: its candidate shafts are outlined as for a mouse drag,
  // the picked one more strongly.
  const keyMark = useEditor((s) => {
    const k = s.keyConnect;
    if (!isShaft || !k) return undefined;
    if (k.target === id) return 'picked';
    return k.targets.includes(id) ? 'candidate' : undefined;
  });
  const mark = useEditor((s) => (isShaft ? s.analysisView.marks?.[id] : undefined));
  const animate = useEditor((s) => s.analysisView.animate);
  const connectingPort = useEditor((s) => (s.keyConnect?.node === id ? s.keyConnect.port : undefined));
  const ports = portSlots(component);
  // A one-port component (torque input, ground, sensor) turns its port toward its shaft.
  const single = ports.length === 1 ? ports[0] : undefined;
  const singleTarget = typeof single?.value === 'string' ? single.value : undefined;
  const facing = useEditor((s) => {
    if (singleTarget === undefined) return undefined;
    const index = nodeIndex(s.nodes);
    const me = index.get(id);
    const other = index.get(singleTarget);
    return me && other ? sideToward(me.position, other.position) : undefined;
  });
  const updateNodeInternals = useUpdateNodeInternals();
  // Not when mounted: xyflow measures a new node and its handles itself.
  const mounted = useRef(false);
  useEffect(() => {
    if (mounted.current) updateInternalsSoon(updateNodeInternals, id);
    mounted.current = true;
  }, [facing, ports.length, id, updateNodeInternals]);
  const slots = layoutSlots(single && facing ? [{ ...single, side: facing }] : ports);
  const engaged = component.type === 'clutch' ? component.engaged : true;
  const classes = [
    'gs-node',
    `gs-node--${COMPONENT_DEFS[type].category}`,
    `gs-node--${type}`,
    severity ? `gs-node--${severity}` : '',
    selected ? 'gs-node--selected' : '',
    catches || keyMark ? 'gs-node--catching' : '',
    keyMark === 'picked' ? 'gs-node--picked' : '',
  ]
    .filter(Boolean)
    .join(' ');
  const hasBottomPorts = slots.some((s) => s.slot.side === 'bottom');
  const spec = componentSpec(component);
  return (
    <div
      className={classes}
      style={{ width: size.width, height: size.height }}
      data-testid={`node-${id}`}
      data-component-type={type}
      data-problem={severity ?? undefined}
      data-key-target={keyMark}
    >
      {mark ? <ModeMarkView id={id} mark={mark} animate={animate} /> : null}
      <ComponentSymbol type={type} engaged={engaged} />
      <div className={`gs-node__caption${hasBottomPorts ? ' gs-node__caption--low' : ''}`}>
        <span className="gs-node__id">{id}</span>
        {spec !== null ? (
          <span className={`gs-node__spec${type === 'clutch' ? ` gs-node__spec--${engaged ? 'engaged' : 'slipping'}` : ''}`} data-testid={`spec-${id}`}>
            {spec}
          </span>
        ) : null}
        {component.label ? <span className="gs-node__label">{component.label}</span> : null}
      </div>
      {/* the full text, shown on hover and keyboard focus of the node (styles/canvas.css) */}
      <span className="gs-node__tip" role="tooltip" data-testid={`tip-${id}`}>
        {captionTitle(component)}
      </span>
      {slots.map(({ slot, fraction }) => {
        const connected = typeof slot.value === 'string';
        return (
          <Handle
            key={slot.key}
            id={slot.key}
            type="source"
            position={POSITION[slot.side]}
            style={handleStyle(slot.side, fraction)}
            className={`gs-port${connected ? ' gs-port--connected' : ''}${connectingPort === slot.key ? ' gs-port--connecting' : ''}`}
            tabIndex={0}
            role="button"
            aria-keyshortcuts="Enter"
            onKeyDown={(e) => {
              onPortKeyDown(e, id, slot.key);
            }}
            onBlur={() => {
              onPortBlur(id, slot.key);
            }}
            aria-label={`Port ${slot.label} of ${id}`}
            title={`${slot.label}: ${connected ? `connected to ${slot.value ?? ''}` : `drag to a ${slot.accepts === 'rigid_shaft' ? 'rigid shaft' : 'flexible shaft'}`} (or Enter, arrow keys, Enter)`}
            data-testid={`handle-${id}-${slot.key}`}
            data-port={slot.key}
          />
        );
      })}
      {slots
        .filter(({ slot }) => slot.short)
        .map(({ slot, fraction }) => (
          <span
            key={`label-${slot.key}`}
            className={`gs-port-label gs-port-label--${slot.side}`}
            style={labelStyle(slot.side, fraction)}
            aria-hidden="true"
          >
            {slot.short}
          </span>
        ))}
      {type === 'rigid_shaft' ? (
        <Handle
          id={TARGET_HANDLE}
          type="target"
          position={Position.Top}
          className="gs-target gs-target--rigid"
          aria-label={`Connect to rigid shaft ${id}`}
          title={`Rigid shaft ${id}: drop a port here`}
          data-testid={`handle-${id}-${TARGET_HANDLE}`}
        />
      ) : null}
      {type === 'flexible_shaft' ? (
        <Handle
          id={TARGET_HANDLE}
          type="target"
          position={Position.Bottom}
          className="gs-target gs-target--flexible"
          aria-label={`Connect a torsion sensor to flexible shaft ${id}`}
          title={`Flexible shaft ${id}: drop a torsion sensor's port here`}
          data-testid={`handle-${id}-${TARGET_HANDLE}`}
        />
      ) : null}
    </div>
  );
}

/**
 * What a node draws depends on these props only (the rest comes from the stores): xyflow also
 * passes its position and measured size, which change for every node when a drawing is measured
 * or dragged, and redrawing 2,000 nodes then takes seconds.
 */
function sameDrawing(a: NodeProps<GearNode>, b: NodeProps<GearNode>): boolean {
  return a.id === b.id && a.data === b.data && a.selected === b.selected;
}

export const ComponentNode = memo(ComponentNodeView, sameDrawing);
