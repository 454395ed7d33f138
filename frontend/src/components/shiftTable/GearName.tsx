import { useState } from 'react';
import { gearNameProblem } from '../../model/shiftTable';
import type { ShiftTable } from '../../model/types';
import { useEditor } from '../../store/hooks';

/** The name field of a table's gear: renamed as typed; a name refused stays, with why, until fixed or left. */
export function GearName({ table, index, name }: { table: ShiftTable; index: number; name: string }) {
  const rename = useEditor((s) => s.renameGear);
  // a name that is refused stays in the field (with why) until it is fixed or the field is left
  const [draft, setDraft] = useState<string | null>(null);
  const problem = draft === null ? null : gearNameProblem(table, index, draft);
  return (
    <span className="gs-shift__name">
      <input
        type="text"
        value={draft ?? name}
        aria-label={`Name of gear ${name}`}
        aria-invalid={problem ? true : undefined}
        title={problem ?? 'The gear\'s name, unique in the table (e.g. 1, 2, R)'}
        size={Math.max(3, Math.min(10, (draft ?? name).length + 1))}
        onChange={(e) => {
          const text = e.target.value;
          setDraft(rename(index, text) === null ? null : text);
        }}
        onBlur={() => {
          setDraft(null);
        }}
        onKeyDown={(e) => {
          if (e.key === 'Escape') setDraft(null);
        }}
      />
      {problem ? (
        <span className="gs-field__error" role="alert">
          {problem}
        </span>
      ) : null}
    </span>
  );
}
