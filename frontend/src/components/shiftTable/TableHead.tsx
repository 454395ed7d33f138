import type { ShiftElement } from '../../model/shiftTable';

/** The head of a table of gears: Gear, a column per shift element, the analysis' columns. */
export function TableHead({ elements, last, step = true }: { elements: ShiftElement[]; last: string; step?: boolean }) {
  return (
    <thead>
      <tr>
        <th scope="col" className="gs-shift__gear-head">
          Gear
        </th>
        {elements.map((e) => (
          <th key={e.id} scope="col" className="gs-shift__element" title={e.label ? `${e.id}: ${e.label}` : e.id}>
            <span className="gs-shift__element-text">{e.title}</span>
          </th>
        ))}
        <th scope="col" title="Free speeds of the rigid clusters of input and output">
          DOF
        </th>
        <th scope="col" title="Input speed / output speed (exact value on hover)">
          Ratio
        </th>
        {step ? (
          <th scope="col" title="Ratio of this gear / ratio of the next forward gear">
            Step
          </th>
        ) : null}
        <th scope="col">Status</th>
        <th scope="col">
          <span className="gs-visually-hidden">{last}</span>
        </th>
      </tr>
    </thead>
  );
}
