// One matrix of the model: its name, size and meaning, the copy buttons, and its body (a table of
// numbers, a typeset formula, or the sparse views of a large matrix).
import { displayNumber, matrixNameLatex, toJson, toLatex, toNumpy } from '../../model/format';
import { sizeHint } from '../../model/latex';
import { cooNumpy, denseNumeric, isSparseSymbolic, sparseJson, usesSparseView } from '../../model/sparse';
import type { MatrixName, MatrixOut } from '../../model/types';
import type { Display } from '../../store/editor';
import { CopyButton, useCopy } from '../actions';
import { ColumnHead, SymbolicMatrix } from '../MatrixView';
import { SparseMatrix } from '../sparse/SparseMatrix';
import { SparseSymbolic } from '../sparse/SparseSymbolic';
import { useNonzeros } from '../sparse/useNonzeros';
import { Tex } from '../Tex';

const DESCRIPTION: Record<MatrixName, string> = {
  A: "system matrix: q' = A q + B u",
  B: 'input matrix',
  C: 'output matrix: y = C q + D u',
  D: 'feedthrough matrix',
  M_bar: 'mass matrix of all states x',
  A_bar: 'damping and stiffness of x',
  B_bar: 'inputs acting on x',
  C_bar: 'outputs measured from x',
  J_f: 'constraints: J_f x = 0',
  J_x: 'states from coordinates: x = J_x q',
  M_q: 'mass matrix in q',
  A_q: 'damping and stiffness in q',
  B_q: 'inputs in q',
};

function NumericTable({ name, matrix }: { name: string; matrix: MatrixOut }) {
  const numeric = denseNumeric(matrix);
  if (!numeric) return null;
  return (
    <div className="gs-matrix__scroll">
      <table className="gs-table" aria-label={`${name} numeric`}>
        <ColumnHead cols={matrix.cols} corner="gs-table__corner" />
        <tbody>
          {numeric.map((row, i) => (
            <tr key={matrix.rows[i] ?? i}>
              <th scope="row">{matrix.rows[i]}</th>
              {row.map((v, j) => (
                <td key={j} className={v === 0 ? 'gs-table__zero' : undefined} title={v === null ? 'no value' : String(v)}>
                  {displayNumber(v)}
                </td>
              ))}
            </tr>
          ))}
        </tbody>
      </table>
    </div>
  );
}

export function MatrixCard({
  name,
  matrix,
  display,
  docName,
}: {
  name: MatrixName;
  matrix: MatrixOut;
  display: Display;
  docName: string | undefined;
}) {
  const { copied, copy } = useCopy();
  const empty = matrix.rows.length === 0 || matrix.cols.length === 0;
  // a large matrix (sent sparse, or too large for a table) is shown and copied as its nonzeros
  const sparseView = !empty && usesSparseView(matrix);
  const nonzeros = useNonzeros(matrix);
  const sparseCopy = (sparseView || isSparseSymbolic(matrix.symbolic)) && nonzeros !== null;
  const numpy = sparseCopy ? cooNumpy(nonzeros) : toNumpy(matrix);
  const latex = toLatex(matrix, display);
  let body;
  if (empty) {
    body = (
      <p className="gs-hint">
        Empty ({matrix.rows.length} × {matrix.cols.length}).
      </p>
    );
  } else if (display === 'symbolic' && isSparseSymbolic(matrix.symbolic)) {
    body = <SparseSymbolic name={name} matrix={matrix} />;
  } else if (display === 'symbolic') {
    body = matrix.latex ? (
      <SymbolicMatrix name={name} matrix={matrix} docName={docName} />
    ) : (
      <p className="gs-hint">No symbolic form: the model was computed without symbolic matrices.</p>
    );
  } else {
    body = nonzeros && sparseView ? (
      <SparseMatrix name={name} matrix={matrix} list={nonzeros} />
    ) : matrix.numeric ? (
      <NumericTable name={name} matrix={matrix} />
    ) : (
      <p className="gs-hint">No numbers: some symbols have no value (see the warnings above).</p>
    );
  }
  return (
    <section className="gs-matrix" aria-label={`Matrix ${name}`} data-matrix={name}>
      <header className="gs-matrix__head">
        <span className="gs-matrix__name">
          <Tex tex={matrixNameLatex(name)} fallback={name} />
        </span>
        <span className="gs-matrix__size">
          {matrix.rows.length} × {matrix.cols.length}
        </span>
        <span className="gs-matrix__desc">{DESCRIPTION[name]}</span>
        <span className="gs-matrix__buttons">
          <CopyButton
            kind="LaTeX"
            onCopy={() => copy('LaTeX', latex)}
            disabled={latex === null}
            title={latex !== null && latex.length > 20_000 ? `${sizeHint(latex.length)} of LaTeX` : undefined}
          />
          <CopyButton
            kind="JSON"
            onCopy={() => copy('JSON', sparseCopy ? sparseJson(matrix, nonzeros) : toJson(matrix))}
            title={sparseCopy ? 'The sparse form: {"shape", "entries": [[i, j, value], ...]}' : undefined}
          />
          <CopyButton
            kind="NumPy"
            onCopy={() => copy('NumPy', numpy)}
            disabled={numpy === null}
            title={
              numpy === null
                ? 'No numeric values'
                : sparseCopy
                  ? 'scipy.sparse.coo_array((data, (rows, cols)), shape=...) text'
                  : 'np.array([...]) text'
            }
          />
        </span>
        <span className="gs-matrix__copied" role="status" aria-live="polite">
          {copied}
        </span>
      </header>
      {body}
    </section>
  );
}
