import type { ModelResponse } from '../../model/types';

/** One line about the model: its coordinates, inputs, outputs, constraints and symbolic form. */
export function Summary({ result }: { result: ModelResponse }) {
  const list = (items: { id: string }[]) => (items.length ? items.map((i) => i.id).join(', ') : 'none');
  return (
    <p className="gs-results__summary" data-testid="results-summary">
      <strong>{result.dof}</strong> generalized coordinate{result.dof === 1 ? '' : 's'} q = ({result.coordinates.join(', ')})
      · inputs u = ({list(result.inputs)}) · outputs y = ({list(result.outputs)}) · constraints: {result.constraints.length}
      {result.definitions.length
        ? ` · symbolic form: compact (${String(result.definitions.length)} named subexpression${result.definitions.length === 1 ? '' : 's'})`
        : ''}
    </p>
  );
}
