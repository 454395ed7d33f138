// Text formats of result matrices: what "Copy LaTeX", "Copy JSON" and "Copy NumPy" put on the
// clipboard, and how numbers are shown in the numeric tables.
import type { MatrixOut, StateOut } from './types';

/**
 * A float as Python's repr() writes it: the shortest digits that read back to the same
 * double, fixed notation for exponents -4..15 (always with a fractional part: 40.0), else
 * scientific with a two-digit exponent (1e-05, 1.5e+16).
 */
export function pyFloat(x: number): string {
  if (Number.isNaN(x)) return 'nan';
  if (x === Infinity) return 'inf';
  if (x === -Infinity) return '-inf';
  if (x === 0) return Object.is(x, -0) ? '-0.0' : '0.0';
  const sign = x < 0 ? '-' : '';
  const [mantissa = '0', expText = '0'] = Math.abs(x).toExponential().split('e');
  const exp = Number(expText);
  const digits = mantissa.replace('.', '');
  if (exp < -4 || exp >= 16) {
    const m = digits.length > 1 ? `${digits[0]}.${digits.slice(1)}` : digits;
    const e = Math.abs(exp).toString().padStart(2, '0');
    return `${sign}${m}e${exp < 0 ? '-' : '+'}${e}`;
  }
  let text: string;
  if (exp < 0) {
    text = `0.${'0'.repeat(-exp - 1)}${digits}`;
  } else if (digits.length <= exp + 1) {
    text = `${digits}${'0'.repeat(exp + 1 - digits.length)}.0`;
  } else {
    text = `${digits.slice(0, exp + 1)}.${digits.slice(exp + 1)}`;
  }
  return sign + text;
}

/**
 * A sparse matrix as scipy text: `scipy.sparse.coo_array((data, (rows, cols)), shape=(r, c))`
 * (missing numbers as np.nan).
 */
export function cooText(shape: readonly [number, number], entries: readonly (readonly [number, number, number | null])[]): string {
  const data = entries.map((e) => (e[2] === null ? 'np.nan' : pyFloat(e[2]))).join(', ');
  const rows = entries.map((e) => String(e[0])).join(', ');
  const cols = entries.map((e) => String(e[1])).join(', ');
  return (
    `scipy.sparse.coo_array((np.array([${data}]),\n` +
    `                        (np.array([${rows}]), np.array([${cols}]))),\n` +
    `                       shape=(${String(shape[0])}, ${String(shape[1])}))`
  );
}

/**
 * `np.array([[...], [...]])`, one row a line; missing numbers as np.nan; empty as np.zeros; a
 * sparse matrix (issue 9) as a scipy COO array (cooText).
 */
export function toNumpy(matrix: Pick<MatrixOut, 'rows' | 'cols' | 'numeric'>): string | null {
  const numeric = matrix.numeric;
  if (!numeric) return null;
  if (!Array.isArray(numeric)) return cooText(numeric.shape, numeric.entries);
  const r = matrix.rows.length;
  const c = matrix.cols.length;
  if (r === 0 || c === 0) return `np.zeros((${r}, ${c}))`;
  const rows = numeric.map((row) => `[${row.map((v) => (v === null ? 'np.nan' : pyFloat(v))).join(', ')}]`);
  return `np.array([${rows.join(',\n          ')}])`;
}

/** A number in LaTeX: 1.5 \cdot 10^{-6} for scientific notation. */
export function latexNumber(x: number | null): string {
  if (x === null) return '\\text{?}';
  const text = pyFloat(x).replace(/\.0(?=$|e)/, '');
  const m = /^(-?[\d.]+)e([+-])(\d+)$/.exec(text);
  if (!m) return text;
  const [, mantissa = '', sign = '+', exp = '0'] = m;
  return `${mantissa} \\cdot 10^{${sign === '-' ? '-' : ''}${String(Number(exp))}}`;
}

/** The numeric matrix as a LaTeX bmatrix. */
export function numericLatex(matrix: Pick<MatrixOut, 'rows' | 'cols' | 'numeric'>): string | null {
  // a sparse (large) matrix has no useful LaTeX of its numbers
  if (!matrix.numeric || !Array.isArray(matrix.numeric)) return null;
  const body = matrix.numeric.map((row) => row.map(latexNumber).join(' & ')).join(' \\\\ ');
  return `\\begin{bmatrix}${body}\\end{bmatrix}`;
}

/** What "Copy LaTeX" copies: the service's symbolic LaTeX, or the numbers. */
export function toLatex(matrix: MatrixOut, mode: 'symbolic' | 'numeric'): string | null {
  if (mode === 'symbolic') return matrix.latex ?? numericLatex(matrix);
  return numericLatex(matrix) ?? matrix.latex;
}

/** What "Copy JSON" copies: the matrix as the service sent it. */
export function toJson(matrix: MatrixOut): string {
  return JSON.stringify(
    {
      format: matrix.format,
      rows: matrix.rows,
      cols: matrix.cols,
      symbolic: matrix.symbolic,
      latex: matrix.latex,
      numeric: matrix.numeric,
    },
    null,
    2,
  );
}

/** A short display form: 6 significant digits, scientific outside 1e-4 .. 1e6. */
export function displayNumber(x: number | null): string {
  if (x === null) return '—';
  if (x === 0) return '0';
  const abs = Math.abs(x);
  if (abs >= 1e-4 && abs < 1e6) {
    return String(Number(x.toPrecision(6)));
  }
  const [m = '0', e = '0'] = x.toExponential(4).split('e');
  return `${String(Number(m))}e${e}`;
}

/** An id as LaTeX text (upright, underscores escaped). */
export function latexId(id: string): string {
  return `\\mathrm{${id.replace(/_/g, '\\_')}}`;
}

/** The LaTeX symbol of a state: ω for a speed, Δφ for a torsion. */
export function stateSymbol(state: Pick<StateOut, 'id' | 'kind'>): string {
  return state.kind === 'speed' ? `\\omega_{${latexId(state.id)}}` : `\\Delta\\varphi_{${latexId(state.id)}}`;
}

/** A column vector of states, e.g. x or q. */
export function vectorLatex(states: readonly Pick<StateOut, 'id' | 'kind'>[]): string {
  if (states.length === 0) return '\\begin{bmatrix}\\end{bmatrix}';
  return `\\begin{bmatrix}${states.map(stateSymbol).join(' \\\\ ')}\\end{bmatrix}`;
}

/** LaTeX of a matrix name: M_bar -> \bar{M}, A_q -> A_q. */
export function matrixNameLatex(name: string): string {
  const bar = /^([A-Z])_bar$/.exec(name);
  if (bar) return `\\bar{${bar[1] ?? ''}}`;
  const sub = /^([A-Z])_([a-z])$/.exec(name);
  if (sub) return `${sub[1] ?? ''}_{${sub[2] ?? ''}}`;
  return name;
}
