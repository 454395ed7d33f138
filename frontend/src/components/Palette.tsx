import { useReactFlow } from '@xyflow/react';
import type { DragEvent } from 'react';
import { COMPONENT_DEFS, PALETTE_ORDER } from '../model/components';
import type { ComponentType } from '../model/types';
import { useEditor } from '../store/hooks';
import { DRAG_MIME } from './Canvas';
import { PanelToggle } from './Panels';
import { ComponentSymbol, NODE_SIZE } from './symbols';

const GROUPS: { title: string; category: string }[] = [
  { title: 'Shafts', category: 'shaft' },
  { title: 'Connectors', category: 'connector' },
  { title: 'Inputs', category: 'input' },
  { title: 'Sensors', category: 'sensor' },
];

export function Palette() {
  const addComponent = useEditor((s) => s.addComponent);
  const open = useEditor((s) => s.panels.palette);
  const togglePanel = useEditor((s) => s.togglePanel);
  const flow = useReactFlow();

  const addAtFreeSpot = (type: ComponentType) => {
    const pane = document.querySelector('.gs-canvas');
    const box = pane?.getBoundingClientRect();
    const near = box
      ? flow.screenToFlowPosition({ x: box.left + box.width / 2, y: box.top + box.height / 2 })
      : { x: 0, y: 0 };
    addComponent(type, { near });
  };

  const onDragStart = (event: DragEvent, type: ComponentType) => {
    event.dataTransfer.setData(DRAG_MIME, type);
    event.dataTransfer.setData('text/plain', COMPONENT_DEFS[type].name);
    event.dataTransfer.effectAllowed = 'copy';
  };

  return (
    <nav className={`gs-palette${open ? '' : ' gs-palette--collapsed'}`} aria-label="Component palette">
      <div className="gs-palette__head">
        <h2 className="gs-panel-title">Components</h2>
        <PanelToggle
          expanded={open}
          controls="gs-palette-body"
          name="components"
          side="left"
          onToggle={() => {
            togglePanel('palette');
          }}
        />
      </div>
      <div className="gs-palette__body" id="gs-palette-body" hidden={!open}>
      <p className="gs-hint">Drag onto the canvas, or click (or Enter) to add.</p>
      {GROUPS.map((group) => (
        <div key={group.category} className="gs-palette__group" role="group" aria-label={group.title}>
          <h3 className="gs-palette__group-title">{group.title}</h3>
          <div className="gs-palette__items">
          {PALETTE_ORDER.filter((t) => COMPONENT_DEFS[t].category === group.category).map((type) => {
            const def = COMPONENT_DEFS[type];
            return (
              <button
                key={type}
                type="button"
                className={`gs-palette__item gs-palette__item--${def.category}`}
                draggable
                onDragStart={(e) => onDragStart(e, type)}
                onClick={() => addAtFreeSpot(type)}
                aria-label={`Add ${def.name.toLowerCase()}`}
                title={`${def.name}: ${def.description}`}
                data-testid={`palette-${type}`}
              >
                <span className="gs-palette__symbol">
                  <ComponentSymbol type={type} scale={paletteScale(type)} />
                </span>
                <span className="gs-palette__name">{def.name}</span>
              </button>
            );
          })}
          </div>
        </div>
      ))}
      </div>
    </nav>
  );
}

/** Palette symbols fit a 60 x 40 box. */
function paletteScale(type: ComponentType): number {
  const { width, height } = NODE_SIZE[type];
  return Math.min(1, 60 / width, 40 / height);
}
