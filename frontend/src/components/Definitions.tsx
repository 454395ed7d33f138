// The names of the compact symbolic form (Delta_1 = det M_q of a cluster, ...), each value
// typeset the same lazy way as matrix entries (long ones collapsed).
import { useMemo } from 'react';
import {
  definitionCaption,
  definitionsLatex,
  entryInfo,
  isClusterDeterminant,
  symbolLatex,
  symbolText,
} from '../model/latex';
import type { Definition } from '../model/types';
import { CopyButton, useCopy } from './actions';
import { EntryBody } from './MatrixView';
import { Tex } from './Tex';

function DefinitionRow({ def }: { def: Definition }) {
  const entry = useMemo(() => entryInfo(def.latex, def.symbolic), [def]);
  const caption = definitionCaption(def);
  // det M_q is the name itself (the contract), or, when the service says so, an expression of it
  const scaled = def.determinant !== def.name;
  return (
    <div className="gs-def" data-definition={def.name} title={def.description || caption}>
      <dt>
        <span className="gs-visually-hidden">{caption}</span>
        <span aria-hidden="true" className="gs-def__name">
          <Tex tex={symbolLatex(def.name)} fallback={symbolText(def.name)} />
          {isClusterDeterminant(def.name) && !scaled ? (
            <>
              {' = '}
              <Tex tex="\det M_{q}" fallback="det M_q" />
            </>
          ) : null}
        </span>
      </dt>
      <dd>
        <span className="gs-def__eq" aria-hidden="true">
          =
        </span>
        <EntryBody entry={entry} label={symbolText(def.name)} />
        {/* After the value, so that "=" never reads as det M_q = value. */}
        <span className="gs-def__note" aria-hidden="true">
          {def.coordinates.length ? <span className="gs-def__cluster">cluster: {def.coordinates.join(', ')}</span> : null}
          {scaled ? (
            <span className="gs-def__det">
              <Tex tex={`\\det M_{q} = ${def.determinant_latex}`} fallback={`det M_q = ${def.determinant}`} />
            </span>
          ) : null}
        </span>
      </dd>
    </div>
  );
}

export function Definitions({ definitions, used }: { definitions: Definition[]; used: string }) {
  const { copied, copy } = useCopy();
  const determinants = definitions.every((d) => isClusterDeterminant(d.name));
  return (
    <section className="gs-matrix gs-definitions" aria-label="Definitions" data-testid="definitions">
      <header className="gs-matrix__head">
        <span className="gs-matrix__title">Definitions</span>
        <span className="gs-matrix__size">{definitions.length}</span>
        <span className="gs-matrix__desc">
          names used in {used}
          {determinants ? ', one for each rigid cluster of shafts, from the determinant of its mass matrix M_q' : ''}
        </span>
        <span className="gs-matrix__buttons">
          <CopyButton kind="LaTeX" onCopy={() => copy('LaTeX', definitionsLatex(definitions))} />
          <CopyButton kind="JSON" onCopy={() => copy('JSON', JSON.stringify(definitions, null, 2))} />
        </span>
        <span className="gs-matrix__copied" role="status" aria-live="polite">
          {copied}
        </span>
      </header>
      <dl className="gs-defs">
        {definitions.map((d) => (
          <DefinitionRow key={d.name} def={d} />
        ))}
      </dl>
    </section>
  );
}
