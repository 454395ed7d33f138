import { BaseEdge, getSmoothStepPath, Position, useInternalNode, type EdgeProps, type InternalNode } from '@xyflow/react';
import { memo } from 'react';
import type { Side } from '../model/components';
import type { GearNode, WireEdge as WireEdgeType } from '../model/document';
import type { Rect } from '../model/geometry';
import { fromHandle, roundedPath, routeFits, shaftEntry } from '../model/wires';
import { useEditor } from '../store/hooks';

const POSITION: Record<Side, Position> = {
  left: Position.Left,
  right: Position.Right,
  top: Position.Top,
  bottom: Position.Bottom,
};

function rectOf(node: InternalNode<GearNode>): Rect {
  return {
    x: node.internals.positionAbsolute.x,
    y: node.internals.positionAbsolute.y,
    width: node.measured.width ?? 0,
    height: node.measured.height ?? 0,
  };
}

/**
 * A wire from the port handle to the shaft's outline, with right-angled bends as in a stick
 * diagram: along the route of the last automatic layout (ELK's, `wireRoutes` in the store) while
 * both of its nodes are where that layout put them, else a step path (a node was moved, or the
 * drawing was opened with its own positions). `data-route` says which (Playwright reads it).
 */
function WireEdgeView({ id, source, target, sourceX, sourceY, sourcePosition, data, selected }: EdgeProps<WireEdgeType>) {
  const sourceNode = useInternalNode<GearNode>(source);
  const targetNode = useInternalNode<GearNode>(target);
  const route = useEditor((s) => s.wireRoutes.get(id));
  if (!sourceNode || !targetNode) return null;
  const start = { x: sourceX, y: sourceY };
  const routed = route !== undefined && routeFits(route, sourceNode.position, targetNode.position);
  let path: string;
  if (routed) {
    path = roundedPath(fromHandle(route.points, start));
  } else {
    const entry = shaftEntry(rectOf(targetNode), start);
    [path] = getSmoothStepPath({
      sourceX,
      sourceY,
      sourcePosition,
      targetX: entry.point.x,
      targetY: entry.point.y,
      targetPosition: POSITION[entry.side],
      borderRadius: 6,
      offset: 12,
    });
  }
  const classes = ['gs-wire', data?.valid === false ? 'gs-wire--invalid' : '', selected ? 'gs-wire--selected' : '']
    .filter(Boolean)
    .join(' ');
  return (
    <BaseEdge
      id={id}
      path={path}
      className={classes}
      interactionWidth={14}
      data-route={routed ? 'layout' : 'step'}
    />
  );
}

export const WireEdge = memo(WireEdgeView);
