import type { KeyboardEvent, MouseEvent, ReactNode } from 'react';
import { cellName, type GearRow, type ShiftElement } from '../../model/shiftTable';
import { Figures } from './Figures';

/** A click on the row itself (not on one of its buttons or fields) applies the gear. */
function fromControl(e: MouseEvent<HTMLElement> | KeyboardEvent<HTMLElement>): boolean {
  return e.target instanceof Element && e.target.closest('button, input, select, a') !== null;
}

/**
 * One gear as a row, in the shift table and in the gears found alike: its name, a cell per shift
 * element (engaged ● / open ○), the analysis' figures and its buttons. A click on the row or
 * Enter applies the gear to the drawing; the row the drawing is in is marked current. The cells are
 * buttons that edit the gear only while the table is edited (`onToggle`): otherwise a click on a dot
 * is a click on the row, and a user picking a row never changes the table by mistake.
 */
export function GearRowView({
  row,
  elements,
  current,
  title,
  heading,
  onToggle,
  onApply,
  other = false,
  step = true,
  dotHint = '',
  children,
}: {
  row: GearRow;
  elements: ShiftElement[];
  /** the drawing's clutches are engaged as in this gear */
  current: boolean;
  title: string;
  /** the row's heading cell: a name field (the table), else the name as text (the gears found) */
  heading?: ReactNode;
  /**
   * given (the table in edit mode), each cell is a button that engages or opens its element; else a
   * dot, and a click on it applies the row like the rest of the row
   */
  onToggle?: (element: string) => void;
  /** the title of a dot (not in edit mode): how to change it */
  dotHint?: string;
  onApply: () => void;
  /** status other than gear (the gears found): shown paler */
  other?: boolean;
  /** the Step column (the table only) */
  step?: boolean;
  /** the last cell's buttons */
  children: ReactNode;
}) {
  return (
    <tr
      className={['gs-shift__row', current ? 'gs-shift__row--current' : '', other ? 'gs-shift__row--other' : '']
        .filter(Boolean)
        .join(' ')}
      tabIndex={0}
      aria-current={current ? 'true' : undefined}
      data-gear={row.name}
      title={title}
      onClick={(e) => {
        if (!fromControl(e)) onApply();
      }}
      onKeyDown={(e) => {
        if (e.key !== 'Enter' || fromControl(e)) return;
        e.preventDefault();
        onApply();
      }}
    >
      {heading === undefined ? (
        <th scope="row" className="gs-shift__found-name">
          {row.name}
        </th>
      ) : (
        <th scope="row">{heading}</th>
      )}
      {elements.map((el) => {
        const on = row.engaged.includes(el.id);
        return onToggle ? (
          <td key={el.id} className="gs-shift__cell">
            <button
              type="button"
              className={`gs-shift__tick${on ? ' gs-shift__tick--on' : ''}`}
              aria-pressed={on}
              aria-label={cellName(el.id, row.name)}
              title={`${el.title} ${on ? 'engaged' : 'open'} in ${row.name} (click to ${on ? 'open' : 'engage'})`}
              onClick={() => {
                onToggle(el.id);
              }}
            >
              {on ? '●' : '○'}
            </button>
          </td>
        ) : (
          <td key={el.id} className="gs-shift__cell" data-element={el.id} title={`${el.title} ${on ? 'engaged' : 'open'}${dotHint}`}>
            <span className={`gs-shift__dot${on ? ' gs-shift__dot--on' : ''}`}>{on ? '●' : '○'}</span>
          </td>
        );
      })}
      <Figures row={row} step={step} />
      <td className="gs-shift__actions">{children}</td>
    </tr>
  );
}
