import {
  Background,
  BackgroundVariant,
  ConnectionLineType,
  Controls,
  getViewportForBounds,
  MiniMap,
  ReactFlow,
  useReactFlow,
  useStore as useFlowStore,
  type NodeTypes,
  type EdgeTypes,
  type IsValidConnection,
  type OnDelete,
} from '@xyflow/react';
import { useCallback, useEffect, useRef, type DragEvent } from 'react';
import { COMPONENT_DEFS, connectedIds, isComponentType } from '../model/components';
import type { GearNode, WireEdge as WireEdgeType } from '../model/document';
import { dropMessage, planDrop, type DropNode } from '../model/drop';
import { fitClear, type FitPadding, type Overlay } from '../model/fit';
import { captionExtent } from '../model/captions';
import { editorStore, useEditor } from '../store/hooks';
import { ComponentNode } from './ComponentNode';
import { WireEdge } from './WireEdge';

export const DRAG_MIME = 'application/x-gearspace-component';

const nodeTypes: NodeTypes = Object.fromEntries(Object.keys(COMPONENT_DEFS).map((t) => [t, ComponentNode]));
const edgeTypes: EdgeTypes = { wire: WireEdge };

const MINIMAP_COLOR: Record<string, string> = {
  shaft: '#475569',
  connector: '#2563eb',
  input: '#ea580c',
  sensor: '#16a34a',
};

const isValidConnection: IsValidConnection<WireEdgeType> = (c) =>
  editorStore.getState().isValidConnection({
    source: c.source,
    sourceHandle: c.sourceHandle ?? null,
    target: c.target,
    targetHandle: c.targetHandle ?? null,
  });

const onDelete: OnDelete<GearNode, WireEdgeType> = ({ nodes, edges }) => {
  editorStore.getState().deleteElements(
    nodes.map((n) => n.id),
    edges.map((e) => e.id),
  );
};

// the captions hang about 35 px under the lowest nodes (at least 9.5 px text, see styles/canvas.css)
const FIT_PADDING: FitPadding = { x: 0.15, top: 0.1, bottom: '44px' };
const MIN_ZOOM = 0.15;
const FIT_MAX_ZOOM = 1.25;

/** The overlays of the canvas (minimap, zoom buttons) in pane coordinates. */
function overlays(pane: DOMRect): Overlay[] {
  const out: Overlay[] = [];
  for (const [selector, corner] of [
    ['.react-flow__minimap', 'bottom-right'],
    ['.react-flow__controls', 'bottom-left'],
  ] as const) {
    const r = document.querySelector(`.gs-canvas ${selector}`)?.getBoundingClientRect();
    if (r && r.width > 0) out.push({ rect: { x: r.x - pane.x, y: r.y - pane.y, width: r.width, height: r.height }, corner });
  }
  return out;
}

export function Canvas() {
  const nodes = useEditor((s) => s.nodes);
  const edges = useEditor((s) => s.edges);
  const onNodesChange = useEditor((s) => s.onNodesChange);
  const onEdgesChange = useEditor((s) => s.onEdgesChange);
  const onConnect = useEditor((s) => s.onConnect);
  const addComponent = useEditor((s) => s.addComponent);
  const showMessage = useEditor((s) => s.showMessage);
  const loadPreset = useEditor((s) => s.loadPreset);
  const fitRequest = useEditor((s) => s.fitRequest);
  const focusRequest = useEditor((s) => s.focusRequest);
  const flow = useReactFlow<GearNode, WireEdgeType>();
  // The minimap only where it does not cover much of a small canvas.
  // (not at 1280 x 720 with both side panels open: it would cover the captions of the lowest nodes)
  const roomy = useFlowStore((s) => s.width >= 900 && s.height >= 480);

  // Fit once every node has been measured (right after a load they have no size yet), also at
  // start (a restored drawing). Not xyflow's fitView prop: it fits to the nodes measured first,
  // often a single one.
  const pendingFit = useRef(-1);
  // Fit the drawing in, nothing of it under the minimap or the zoom buttons (model/fit.ts); more
  // room below: the captions (ids, labels) hang under the nodes and are not in their boxes.
  const fitDrawing = useCallback(() => {
    const pane = document.querySelector('.gs-canvas')?.getBoundingClientRect();
    const shown = flow.getNodes().filter((n) => !n.hidden);
    if (!pane || shown.length === 0) return;
    const bounds = flow.getNodesBounds(shown);
    const parts = (zoom: number) => shown.map((n) => captionExtent(n.data.component, n.position, zoom));
    const viewport = fitClear(parts, overlays(pane), pane, FIT_PADDING, (padding) =>
      getViewportForBounds(bounds, pane.width, pane.height, MIN_ZOOM, FIT_MAX_ZOOM, padding),
    );
    void flow.setViewport(viewport, { duration: 200 });
  }, [flow]);
  useEffect(() => {
    if (fitRequest > 0) pendingFit.current = fitRequest;
  }, [fitRequest]);
  useEffect(() => {
    if (pendingFit.current === 0) return;
    if (nodes.length === 0) {
      pendingFit.current = 0;
      // Nothing to fit: put the origin in the middle at 100 %.
      const pane = document.querySelector('.gs-canvas')?.getBoundingClientRect();
      void flow.setViewport({ x: (pane?.width ?? 800) / 2, y: (pane?.height ?? 600) / 2, zoom: 1 });
      return;
    }
    if (!nodes.every((n) => n.measured?.width && n.measured.height)) return;
    pendingFit.current = 0;
    fitDrawing();
  }, [nodes, fitRequest, flow, fitDrawing]);

  useEffect(() => {
    if (!focusRequest) return;
    const node = flow.getNode(focusRequest.id);
    if (node) void flow.setCenter(node.position.x, node.position.y, { zoom: Math.max(flow.getZoom(), 0.9), duration: 250 });
  }, [focusRequest, flow]);

  // Wiring by keyboard: bring the picked shaft into view when it is outside.
  const keyTarget = useEditor((s) => s.keyConnect?.target);
  useEffect(() => {
    if (keyTarget === undefined) return;
    const node = flow.getNode(keyTarget);
    const pane = document.querySelector('.gs-canvas')?.getBoundingClientRect();
    if (!node || !pane) return;
    const p = flow.flowToScreenPosition(node.position);
    const margin = 40;
    if (p.x < pane.left + margin || p.x > pane.right - margin || p.y < pane.top + margin || p.y > pane.bottom - margin) {
      void flow.setCenter(node.position.x, node.position.y, { zoom: flow.getZoom(), duration: 200 });
    }
  }, [keyTarget, flow]);

  const onDragOver = useCallback((event: DragEvent) => {
    if (event.dataTransfer.types.includes(DRAG_MIME)) {
      event.preventDefault();
      event.dataTransfer.dropEffect = 'copy';
    }
  }, []);

  const onDrop = useCallback(
    (event: DragEvent) => {
      const type = event.dataTransfer.getData(DRAG_MIME);
      if (!isComponentType(type)) return;
      event.preventDefault();
      const point = flow.screenToFlowPosition({ x: event.clientX, y: event.clientY });
      // A sensor, torque input or ground dropped onto a shaft goes next to it, wired to it.
      const targets: DropNode[] = editorStore
        .getState()
        .nodes.filter((n) => !n.hidden)
        .map((n) => ({
          id: n.id,
          component: n.data.component,
          position: n.position,
          width: n.measured?.width,
          height: n.measured?.height,
        }));
      const plan = planDrop(type, point, targets);
      const id = addComponent(type, plan.connectTo ? { at: plan.at, connectTo: plan.connectTo } : { at: plan.at });
      const added = editorStore.getState().nodes.find((n) => n.id === id)?.data.component;
      const wired = plan.connectTo !== undefined && added !== undefined && connectedIds(added).includes(plan.connectTo.shaft);
      // (a refused wire has left its reason as the message already)
      const text = plan.connectTo && !wired ? null : dropMessage(plan, id);
      if (text !== null) showMessage({ kind: 'info', text });
    },
    [flow, addComponent, showMessage],
  );

  return (
    <section className="gs-canvas" aria-label="Drivetrain canvas" data-testid="canvas">
      {nodes.length === 0 ? (
        // The hint covers the middle of the empty canvas: a palette item dropped on it lands there too.
        // Before the canvas in the document: Tab reaches its button before the zoom controls.
        <div className="gs-empty" onDragOver={onDragOver} onDrop={onDrop}>
          <p className="gs-empty__title">Drag components from the palette, or load a preset</p>
          <p className="gs-empty__hint">
            Start with rigid shafts, then join them with gears, clutches or flexible shafts: drag from a port (the
            small dots) onto a shaft.
          </p>
          <button type="button" className="gs-button gs-button--primary" onClick={() => void loadPreset('paper_fig3')}>
            Load the paper example (Fig. 3)
          </button>
        </div>
      ) : null}
      <ReactFlow<GearNode, WireEdgeType>
        nodes={nodes}
        edges={edges}
        nodeTypes={nodeTypes}
        edgeTypes={edgeTypes}
        onNodesChange={onNodesChange}
        onEdgesChange={onEdgesChange}
        onConnect={onConnect}
        isValidConnection={isValidConnection}
        onDelete={onDelete}
        onDragOver={onDragOver}
        onDrop={onDrop}
        nodeOrigin={[0.5, 0.5]}
        deleteKeyCode={['Delete', 'Backspace']}
        snapToGrid
        snapGrid={[10, 10]}
        connectionRadius={28}
        connectionLineType={ConnectionLineType.Straight}
        connectionLineStyle={{ stroke: '#2563eb', strokeWidth: 2, strokeDasharray: '5 4' }}
        minZoom={MIN_ZOOM}
        maxZoom={3}
        ariaLabelConfig={{ 'node.a11yDescription.default': 'Press Enter to select, Delete to remove.' }}
      >
        <Background variant={BackgroundVariant.Dots} gap={20} size={1.2} color="#cbd5e1" />
        <Controls position="bottom-left" fitViewOptions={{ padding: FIT_PADDING, duration: 200, maxZoom: FIT_MAX_ZOOM }} onFitView={fitDrawing} />
        {roomy ? (
        <MiniMap
          position="bottom-right"
          pannable
          zoomable
          ariaLabel="Minimap of the drivetrain"
          nodeColor={(n: GearNode) => MINIMAP_COLOR[COMPONENT_DEFS[n.data.component.type].category] ?? '#64748b'}
          nodeStrokeWidth={2}
          style={{ width: 130, height: 84 }}
          bgColor="rgba(255, 255, 255, 0.85)"
        />
        ) : null}
      </ReactFlow>
    </section>
  );
}
