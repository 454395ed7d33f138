// A laid-out drawing too long for one row, cut into rows that read like lines of text (layout.ts):
// when it is cut, ELK's graph wrapping for a drawing of moderate size, cutIntoRows for a large one.
import type { ElkNode } from 'elkjs/lib/elk-api';

/**
 * A drawing this much wider than high (and wider than a large screen) is cut into rows: a chain
 * of 100 shafts in one row cannot be read at any zoom.
 */
export const WRAP_WIDTH = 2600;
export const WRAP_ASPECT = 4;
/** Wrapped drawings aim at the shape of a wide screen (ELK's graph wrapping, width/height). */
export const WRAP_OPTIONS: Record<string, string> = {
  'elk.layered.wrapping.strategy': 'MULTI_EDGE',
  'elk.aspectRatio': '1.6',
};

/** Does a laid-out drawing of this size read better cut into rows? */
export function shouldWrap(width: number, height: number): boolean {
  return width > WRAP_WIDTH && width > WRAP_ASPECT * Math.max(height, 1);
}

/** The vertical gap between the rows that cutIntoRows makes. */
export const ROW_GAP = 60;

/** The bounds of nodes laid out by ELK. */
function boundsOf(nodes: readonly ElkNode[]): { left: number; right: number; top: number; bottom: number } {
  const out = { left: Infinity, right: -Infinity, top: Infinity, bottom: -Infinity };
  for (const c of nodes) {
    out.left = Math.min(out.left, c.x ?? 0);
    out.right = Math.max(out.right, (c.x ?? 0) + (c.width ?? 0));
    out.top = Math.min(out.top, c.y ?? 0);
    out.bottom = Math.max(out.bottom, (c.y ?? 0) + (c.height ?? 0));
  }
  return out;
}

/** The nodes of a one-row layout cut into `count` rows of equal length (see cutIntoRows). */
function cutInto(nodes: readonly ElkNode[], count: number): ElkNode[] {
  const all = boundsOf(nodes);
  const length = (all.right - all.left) / count;
  const rowOf = (c: ElkNode) =>
    Math.max(0, Math.min(count - 1, Math.floor(((c.x ?? 0) + (c.width ?? 0) / 2 - all.left) / length)));
  const rows: ElkNode[][] = Array.from({ length: count }, () => []);
  for (const c of nodes) rows[rowOf(c)]?.push(c);
  const out: ElkNode[] = [];
  let y = all.top;
  for (const row of rows) {
    if (row.length === 0) continue; // (an empty row takes no room)
    const b = boundsOf(row);
    for (const c of row) out.push({ ...c, x: (c.x ?? 0) - b.left + all.left, y: (c.y ?? 0) - b.top + y });
    y += b.bottom - b.top + ROW_GAP;
  }
  return out;
}

/**
 * A one-row layout cut into rows that read like lines of text: the nodes keep their places
 * within their row, every row starts at the left, each below the one before, and the number of
 * rows gives the drawing the shape closest to WRAP_OPTIONS' (width / height: elk.aspectRatio).
 * A node goes to the row of its centre, so the nodes of a layer (ELK centres them on one line)
 * stay together.
 */
export function cutIntoRows(result: ElkNode): ElkNode {
  const children = result.children ?? [];
  if (children.length === 0) return result;
  const aspect = Number(WRAP_OPTIONS['elk.aspectRatio']);
  let best: { nodes: ElkNode[]; miss: number } | undefined;
  for (let count = 1; count <= Math.ceil(Math.sqrt(children.length)) + 1; count += 1) {
    const nodes = cutInto(children, count);
    const b = boundsOf(nodes);
    const miss = Math.abs(Math.log((b.right - b.left) / Math.max(1, b.bottom - b.top) / aspect));
    if (!best || miss < best.miss) best = { nodes, miss };
  }
  const nodes = best?.nodes ?? children;
  // the padding ELK left around the drawing stays
  const before = boundsOf(children);
  const after = boundsOf(nodes);
  return {
    ...result,
    children: nodes,
    width: after.right + (result.width ?? before.right) - before.right,
    height: after.bottom + (result.height ?? before.bottom) - before.bottom,
  };
}
