import { vectorLatex } from '../../model/format';
import type { StateOut } from '../../model/types';
import { CopyButton, useCopy } from '../actions';
import { Tex } from '../Tex';

/** A vector of states (x, or the generalized coordinates q): the formula and the list. */
export function VectorCard({ name, states, caption }: { name: string; states: StateOut[]; caption: string }) {
  const { copied, copy } = useCopy();
  return (
    <section className="gs-matrix gs-matrix--vector" aria-label={`Vector ${name}`}>
      <header className="gs-matrix__head">
        <span className="gs-matrix__name">
          <Tex tex={name} fallback={name} />
        </span>
        <span className="gs-matrix__size">{states.length}</span>
        <span className="gs-matrix__desc">{caption}</span>
        <span className="gs-matrix__buttons">
          <CopyButton kind="LaTeX" onCopy={() => copy('LaTeX', vectorLatex(states))} />
          <CopyButton kind="JSON" onCopy={() => copy('JSON', JSON.stringify(states, null, 2))} />
        </span>
        <span className="gs-matrix__copied" role="status" aria-live="polite">
          {copied}
        </span>
      </header>
      <div className="gs-vector">
        <Tex tex={`${name} = ${vectorLatex(states)}`} display />
        <ol className="gs-vector__list">
          {states.map((s) => (
            <li key={s.id}>
              <strong>{s.id}</strong> {s.kind === 'speed' ? 'speed ω' : 'torsion Δφ'}
              {s.label ? <span className="gs-hint"> — {s.label}</span> : null}
            </li>
          ))}
        </ol>
      </div>
    </section>
  );
}
