import {
  closestCenter,
  DndContext,
  KeyboardSensor,
  PointerSensor,
  useSensor,
  useSensors,
  type Announcements,
  type DragEndEvent,
  type DragOverEvent,
  type DragStartEvent,
  type Modifier,
  type UniqueIdentifier,
} from '@dnd-kit/core';
import { SortableContext, sortableKeyboardCoordinates, useSortable, verticalListSortingStrategy } from '@dnd-kit/sortable';
import { CSS } from '@dnd-kit/utilities';
import { useMemo, useRef, useState } from 'react';
import { modelKey } from '../model/document';
import { placeInOrder, stateOrder, type StateEntry } from '../model/priority';
import { useEditor, useEditorShallow } from '../store/hooks';

/** Rows move up and down only, and stay within the list. */
const alongTheList: Modifier = ({ transform, draggingNodeRect, containerNodeRect }) => {
  const moved = { ...transform, x: 0 };
  if (!draggingNodeRect || !containerNodeRect) return moved;
  const highest = containerNodeRect.top - draggingNodeRect.top;
  const lowest = containerNodeRect.bottom - draggingNodeRect.bottom;
  return { ...moved, y: Math.min(lowest, Math.max(highest, transform.y)) };
};

const INSTRUCTIONS =
  'To reorder a state, press Space on its drag handle, move it with the up and down arrow keys, then press Space again to drop it, or Escape to cancel.';

/**
 * The drag handle's six dots as one path (six circles of radius 1.5): one element instead of
 * nine in each of the rows, which a drawing of 1,000 shafts has 1,500 of.
 */
const GRIP = [3, 8, 13]
  .flatMap((y) => [2.5, 7.5].map((x) => `M${String(x - 1.5)} ${String(y)}a1.5 1.5 0 1 0 3 0a1.5 1.5 0 1 0 -3 0`))
  .join('');

interface RowProps {
  state: StateEntry;
  index: number;
  /** the place shown: its index + 1, or while a row is dragged, the place the drop would give */
  place: number;
  count: number;
  q: number;
  onSelect: (id: string) => void;
  onMove: (id: string, delta: number) => void;
}

function PriorityRow({ state: s, index: i, place, count, q, onSelect, onMove }: RowProps) {
  const { attributes, listeners, setNodeRef, setActivatorNodeRef, transform, transition, isDragging } = useSortable({
    id: s.id,
  });
  const style = { transform: CSS.Translate.toString(transform), transition };
  const classes = ['gs-priority__item', q >= 0 ? 'gs-priority__item--q' : '', isDragging ? 'gs-priority__item--dragging' : '']
    .filter(Boolean)
    .join(' ');
  return (
    <li ref={setNodeRef} style={style} className={classes} data-state={s.id}>
      <button
        type="button"
        ref={setActivatorNodeRef}
        className="gs-priority__handle"
        {...attributes}
        {...listeners}
        aria-label={`Drag ${s.id}`}
        title="Drag to reorder (or Space, arrow keys, Space)"
      >
        <svg width="10" height="16" viewBox="0 0 10 16" aria-hidden="true">
          <path d={GRIP} />
        </svg>
      </button>
      <span className="gs-priority__index">{place}</span>
      <button
        type="button"
        className="gs-priority__name"
        onClick={() => {
          onSelect(s.id);
        }}
        title={s.label ?? s.id}
        aria-label={`Select ${s.id}`}
      >
        <span className="gs-priority__symbol">{s.kind === 'speed' ? 'ω' : 'Δφ'}</span>
        <span className="gs-priority__id">{s.id}</span>
        {s.label ? <span className="gs-priority__label">{s.label}</span> : null}
      </button>
      {q >= 0 ? (
        <span className="gs-badge gs-badge--q" title="generalized coordinate">
          q{q + 1}
        </span>
      ) : null}
      <button
        type="button"
        className="gs-icon-button"
        aria-label={`Move ${s.id} up`}
        title="Move up"
        disabled={i === 0}
        onClick={() => {
          onMove(s.id, -1);
        }}
      >
        ▲
      </button>
      <button
        type="button"
        className="gs-icon-button"
        aria-label={`Move ${s.id} down`}
        title="Move down"
        disabled={i === count - 1}
        onClick={() => {
          onMove(s.id, 1);
        }}
      >
        ▼
      </button>
    </li>
  );
}

export function PriorityPanel() {
  const components = useEditorShallow((s) => s.nodes.map((n) => n.data.component));
  const statePriority = useEditor((s) => s.meta.statePriority);
  const moveState = useEditor((s) => s.moveState);
  const placeState = useEditor((s) => s.placeState);
  const select = useEditor((s) => s.select);
  const present = useEditor((s) => s.history.present);
  const result = useEditor((s) => s.compute.result);
  const resultKey = useEditor((s) => s.compute.resultKey);
  const states = useMemo(() => stateOrder(components, statePriority), [components, statePriority]);
  const ids = useMemo(() => states.map((s) => s.id), [states]);
  const current = useMemo(() => modelKey(present), [present]);
  const upToDate = result !== undefined && resultKey === current;
  const coordinates = upToDate ? result.coordinates : [];

  const sensors = useSensors(
    // a few pixels of movement before a drag starts: a click on the handle is no drag
    useSensor(PointerSensor, { activationConstraint: { distance: 4 } }),
    useSensor(KeyboardSensor, { coordinateGetter: sortableKeyboardCoordinates }),
  );

  // The place last announced: a drag starts over its own place, which is said with the pick-up.
  const lastOver = useRef<UniqueIdentifier | null>(null);
  const announcements = useMemo<Announcements>(() => {
    const place = (id: UniqueIdentifier | undefined) => ids.indexOf(String(id)) + 1;
    const n = ids.length;
    return {
      onDragStart: ({ active }) => {
        lastOver.current = active.id;
        return `Picked up ${String(active.id)}, at place ${place(active.id)} of ${n}. Arrow keys move it, Space drops it, Escape cancels.`;
      },
      onDragOver: ({ active, over }) => {
        const now = over?.id ?? null;
        if (now === lastOver.current) return undefined;
        lastOver.current = now;
        return over ? `${String(active.id)} is over place ${place(over.id)} of ${n}.` : `${String(active.id)} is outside the list.`;
      },
      onDragEnd: ({ active, over }) =>
        over
          ? `Dropped ${String(active.id)} at place ${place(over.id)} of ${n}.`
          : `Dropped ${String(active.id)} outside the list; it stays at place ${place(active.id)}.`,
      onDragCancel: ({ active }) =>
        `Moving ${String(active.id)} cancelled; it stays at place ${place(active.id)} of ${n}.`,
    };
  }, [ids]);

  // While a row is dragged, the places shown are those the drop would give.
  const [dragging, setDragging] = useState<{ id: string; to: number } | null>(null);
  const shownOrder = useMemo(() => (dragging ? placeInOrder(ids, dragging.id, dragging.to) : ids), [ids, dragging]);
  const onDragStart = ({ active }: DragStartEvent) => {
    setDragging({ id: String(active.id), to: ids.indexOf(String(active.id)) });
  };
  const onDragOver = ({ active, over }: DragOverEvent) => {
    const to = over ? ids.indexOf(String(over.id)) : -1;
    setDragging({ id: String(active.id), to: to >= 0 ? to : ids.indexOf(String(active.id)) });
  };
  const onDragEnd = ({ active, over }: DragEndEvent) => {
    setDragging(null);
    if (!over || over.id === active.id) return;
    const to = ids.indexOf(String(over.id));
    if (to >= 0) placeState(String(active.id), to);
  };

  return (
    <section className="gs-panel gs-priority" aria-label="State priority">
      <h2 className="gs-panel-title">State priority</h2>
      <p className="gs-hint">
        The states x in order. Higher states are preferred as generalized coordinates q (the paper's permutation P).
        Drag a row by its handle, or use the arrows.
      </p>
      {states.length === 0 ? (
        <p className="gs-hint">No states yet: add rigid or flexible shafts.</p>
      ) : (
        <DndContext
          sensors={sensors}
          collisionDetection={closestCenter}
          modifiers={[alongTheList]}
          onDragStart={onDragStart}
          onDragOver={onDragOver}
          onDragEnd={onDragEnd}
          onDragCancel={() => {
            setDragging(null);
          }}
          accessibility={{ announcements, screenReaderInstructions: { draggable: INSTRUCTIONS } }}
        >
          <SortableContext items={ids} strategy={verticalListSortingStrategy}>
            <ol className="gs-priority__list" aria-label="States in priority order">
              {states.map((s, i) => (
                <PriorityRow
                  key={s.id}
                  state={s}
                  index={i}
                  place={shownOrder.indexOf(s.id) + 1}
                  count={states.length}
                  q={coordinates.indexOf(s.id)}
                  onSelect={(id) => {
                    select([id]);
                  }}
                  onMove={moveState}
                />
              ))}
            </ol>
          </SortableContext>
        </DndContext>
      )}
      {upToDate ? (
        <p className="gs-priority__result" data-testid="coordinates-summary">
          Generalized coordinates: q = ({coordinates.join(', ')}), {coordinates.length} degree
          {coordinates.length === 1 ? '' : 's'} of freedom.
        </p>
      ) : result ? (
        <p className="gs-hint">Compute again to see the generalized coordinates of this order.</p>
      ) : (
        <p className="gs-hint">Compute to see which states become generalized coordinates.</p>
      )}
    </section>
  );
}
