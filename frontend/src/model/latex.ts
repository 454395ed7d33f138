// How symbolic results are shown without freezing the editor: a matrix's LaTeX split into its
// entries, which entries are long (collapsed behind a size hint), which are too long to typeset
// at all, and when a matrix is too large to show usefully. KaTeX's HTML is about 90 times the
// size of its LaTeX, and the browser takes about 0.5 ms per kB of it to insert and lay out, so
// the limits below keep every piece of typesetting that reaches the page well under 200 ms.
import { symbolicTexts } from './sparse';
import type { Definition, MatrixOut } from './types';

/** A matrix up to this much LaTeX (and no long entry) is typeset as one formula, as always. */
export const WHOLE_MATRIX_LIMIT = 3000;
/** An entry longer than this is collapsed behind its size, with an expand control. */
export const LONG_ENTRY = 600;
/** Longer than this, an entry is typeset as several lines, each a formula of its own. */
export const TYPESET_LIMIT = 2000;
/** About this much LaTeX a line when a long entry is broken into lines. */
export const LINE_CHARS = 300;
/** An entry longer than this is never typeset: expanding it shows its text instead. */
export const PIECEWISE_LIMIT = 20_000;
/** Entries longer than this are typeset without the MathML copy (it doubles the HTML). */
export const MATHML_LIMIT = 300;
/** A matrix with more LaTeX than this is too large to show usefully: copy or download it. */
export const TOO_LARGE_MATRIX = 100_000;
/** How much of an entry's text is shown when it is too long to typeset. */
export const SOURCE_PREVIEW = 3000;

/** A size as a short hint: 840 B, 12.3 kB, 178.9 kB, 1.76 MB (decimal units, LaTeX is ASCII). */
export function sizeHint(chars: number): string {
  if (chars < 1000) return `${chars} B`;
  if (chars < 1_000_000) return `${(chars / 1000).toFixed(1)} kB`;
  return `${(chars / 1_000_000).toFixed(2)} MB`;
}

const MATRIX_RE = /^\s*\\left[[(]\s*\\begin\{(matrix|array|smallmatrix|pmatrix|bmatrix)\}(?:\{[^}]*\})?([\s\S]*)\\end\{\1\}\s*\\right[\])]\s*$/;

/**
 * The entries of a matrix as sympy writes it (\left[\begin{matrix} a & b \\ c & d \end{matrix}\right],
 * or \begin{array}{cc...} above 10 columns): `&` and `\\` split only outside braces and inner
 * environments. Null when the text is not such a matrix or its shape differs from `shape`.
 */
export function splitMatrixLatex(latex: string, shape?: { rows: number; cols: number }): string[][] | null {
  const m = MATRIX_RE.exec(latex);
  if (!m) return null;
  const body = m[2] ?? '';
  const rows: string[][] = [];
  let row: string[] = [];
  let depth = 0;
  let env = 0;
  let start = 0;
  for (let i = 0; i < body.length; i++) {
    const c = body.charCodeAt(i);
    if (c === 92 /* \ */) {
      if (body.charCodeAt(i + 1) === 92 && depth === 0 && env === 0) {
        row.push(body.slice(start, i).trim());
        rows.push(row);
        row = [];
        i++;
        start = i + 1;
        continue;
      }
      if (body.startsWith('begin{', i + 1)) env++;
      else if (body.startsWith('end{', i + 1)) env--;
      i++; // the escaped character: \{ \} \& \\ are not structure
      continue;
    }
    if (c === 123 /* { */) depth++;
    else if (c === 125 /* } */) depth--;
    else if (c === 38 /* & */ && depth === 0 && env === 0) {
      row.push(body.slice(start, i).trim());
      start = i + 1;
    }
  }
  const last = body.slice(start).trim();
  if (last !== '' || row.length > 0) {
    row.push(last);
    rows.push(row);
  }
  if (depth !== 0 || env !== 0) return null;
  if (shape) {
    if (rows.length !== shape.rows || rows.some((r) => r.length !== shape.cols)) return null;
  } else if (rows.some((r) => r.length !== rows[0]?.length)) {
    return null;
  }
  return rows;
}

export interface EntryInfo {
  latex: string;
  /** The sympy text of the entry (for reading and copying when it is too long to typeset). */
  symbolic: string | null;
  chars: number;
  /** Collapsed by default. */
  long: boolean;
  /** Short enough to typeset when expanded (as one formula, or as lines: see breakLines). */
  typesettable: boolean;
}

export type SymbolicLayout =
  | { kind: 'none' }
  | { kind: 'whole'; latex: string }
  | { kind: 'grid'; entries: EntryInfo[][]; total: number; longest: number; tooLarge: boolean }
  | { kind: 'unsplit'; total: number };

export function entryInfo(latex: string, symbolic: string | null = null): EntryInfo {
  const chars = latex.length;
  return { latex, symbolic, chars, long: chars > LONG_ENTRY, typesettable: chars <= PIECEWISE_LIMIT };
}

/** Up to this much LaTeX a matrix is split where it is shown; above, in the worker. */
export const SPLIT_HERE_LIMIT = 50_000;

/**
 * How to show a symbolic matrix: as one formula (small, as today), as a grid of entries typeset
 * one by one (with long ones collapsed; "tooLarge" adds a copy/download notice), or, when the
 * LaTeX cannot be split into entries, not at all. `split` is the matrix's LaTeX split into
 * entries already (splitMatrixLatex, e.g. in a worker); without it, it is split here.
 */
export function symbolicLayout(
  matrix: Pick<MatrixOut, 'rows' | 'cols' | 'latex' | 'symbolic'>,
  split?: string[][] | null,
): SymbolicLayout {
  const latex = matrix.latex;
  if (latex === null || matrix.rows.length === 0 || matrix.cols.length === 0) return { kind: 'none' };
  const entries = split === undefined ? splitMatrixLatex(latex, { rows: matrix.rows.length, cols: matrix.cols.length }) : split;
  if (!entries) return latex.length <= WHOLE_MATRIX_LIMIT ? { kind: 'whole', latex } : { kind: 'unsplit', total: latex.length };
  let longest = 0;
  const infos = entries.map((row, i) =>
    row.map((tex, j) => {
      const info = entryInfo(tex, Array.isArray(matrix.symbolic) ? (matrix.symbolic[i]?.[j] ?? null) : null);
      longest = Math.max(longest, info.chars);
      return info;
    }),
  );
  if (latex.length <= WHOLE_MATRIX_LIMIT && longest <= LONG_ENTRY) return { kind: 'whole', latex };
  return { kind: 'grid', entries: infos, total: latex.length, longest, tooLarge: latex.length > TOO_LARGE_MATRIX };
}

/** Where a group that opened at `from` (a "{") closes, or -1. */
function closingBrace(tex: string, from: number): number {
  let depth = 0;
  for (let i = from; i < tex.length; i++) {
    const c = tex.charCodeAt(i);
    if (c === 92) {
      i++;
      continue;
    }
    if (c === 123) depth++;
    else if (c === 125 && --depth === 0) return i;
  }
  return -1;
}

/**
 * The terms of a sum at its top level, each with its sign: "a + b \left(c + d\right) - e"
 * gives ["a", "+ b \left(c + d\right)", "- e"]. Splits only outside braces, \left...\right
 * and environments.
 */
export function sumTerms(tex: string): string[] {
  const terms: string[] = [];
  let depth = 0;
  let start = 0;
  for (let i = 0; i < tex.length; i++) {
    const c = tex.charCodeAt(i);
    if (c === 92) {
      if (tex.startsWith('left', i + 1) && !/[a-zA-Z]/.test(tex.charAt(i + 5))) depth++;
      else if (tex.startsWith('right', i + 1) && !/[a-zA-Z]/.test(tex.charAt(i + 6))) depth--;
      else if (tex.startsWith('begin{', i + 1)) depth++;
      else if (tex.startsWith('end{', i + 1)) depth--;
      i++;
      continue;
    }
    if (c === 123) depth++;
    else if (c === 125) depth--;
    else if ((c === 43 || c === 45) && depth === 0 && i > start && tex.charCodeAt(i - 1) === 32 && tex.charCodeAt(i + 1) === 32) {
      const term = tex.slice(start, i).trim();
      if (term) {
        terms.push(term);
        start = i;
      }
    }
  }
  const last = tex.slice(start).trim();
  if (last) terms.push(last);
  return terms;
}

/** The largest \left( ... \right) group at the top level of a term: [start, inner start, inner end, end]. */
function largestParenGroup(tex: string): [number, number, number, number] | null {
  let depth = 0;
  let open = -1;
  let best: [number, number, number, number] | null = null;
  for (let i = 0; i < tex.length; i++) {
    const c = tex.charCodeAt(i);
    if (c === 92) {
      if (tex.startsWith('left', i + 1) && !/[a-zA-Z]/.test(tex.charAt(i + 5))) {
        if (depth === 0 && tex.charAt(i + 5) === '(') open = i;
        depth++;
      } else if (tex.startsWith('right', i + 1) && !/[a-zA-Z]/.test(tex.charAt(i + 6))) {
        depth--;
        if (depth === 0 && open >= 0 && tex.charAt(i + 6) === ')') {
          const group: [number, number, number, number] = [open, open + 6, i, i + 7];
          if (!best || group[2] - group[1] > best[2] - best[1]) best = group;
          open = -1;
        }
      }
      i++;
      continue;
    }
    if (c === 123) depth++;
    else if (c === 125) depth--;
  }
  return best;
}

/** A sum as lines of about `width` characters, long terms broken further where they can be. */
function sumLines(tex: string, width: number): string[] {
  const lines: string[] = [];
  let line = '';
  for (const t of sumTerms(tex)) {
    const broken = t.length > width ? termLines(t, width) : null;
    if (broken) {
      if (line) lines.push(line);
      lines.push(...broken);
      line = '';
    } else if (line && line.length + t.length + 1 > width) {
      lines.push(line);
      line = t;
    } else {
      line = line ? `${line} ${t}` : t;
    }
  }
  if (line) lines.push(line);
  return lines;
}

/** Wrap lines in big parentheses, with a prefix on the first and a suffix on the last. */
function wrapLines(prefix: string, lines: readonly string[], suffix: string): string[] {
  return lines.map((l, i) => {
    let out = l;
    if (i === 0) out = `${prefix}\\Big( ${out}`;
    if (i === lines.length - 1) out = `${out} \\Big)${suffix}`;
    return out;
  });
}

/**
 * One long term as lines: a fraction N/D as 1/D (N's lines), or (N's lines) / (D's lines) when
 * D is long too; a product around a long parenthesized sum as the product's other factors,
 * then the sum's lines in big parentheses. Null when the term has neither form.
 */
function termLines(term: string, width: number): string[] | null {
  const frac = /^([+-]\s*)?\\frac\{/.exec(term);
  if (frac) {
    const numEnd = closingBrace(term, frac[0].length - 1);
    const denEnd = numEnd >= 0 && term.charAt(numEnd + 1) === '{' ? closingBrace(term, numEnd + 1) : -1;
    if (denEnd === term.length - 1) {
      const sign = frac[1] ? `${frac[1].trim()} ` : '';
      const num = sumLines(term.slice(frac[0].length, numEnd), width);
      const den = term.slice(numEnd + 2, denEnd);
      if (den.length <= width) return wrapLines(`${sign}\\frac{1}{${den}} `, num, '');
      return [...wrapLines(sign, num, ''), ...wrapLines('\\Big/ ', sumLines(den, width), '')];
    }
  }
  const group = largestParenGroup(term);
  if (group && group[2] - group[1] > width / 2) {
    const [start, innerStart, innerEnd, end] = group;
    const before = term.slice(0, start).trim();
    return wrapLines(before ? `${before} ` : '', sumLines(term.slice(innerStart, innerEnd), width), term.slice(end));
  }
  return null;
}

/**
 * A long entry as lines to typeset one by one (KaTeX cannot break a formula itself, and one
 * huge formula is one long task): sums are broken between their terms, fractions and products
 * around their parts (see termLines). Null when it cannot be broken into lines of at most
 * TYPESET_LIMIT characters.
 */
export function breakLines(tex: string, width = LINE_CHARS): string[] | null {
  const t = tex.trim();
  if (t.length <= width) return [t];
  const lines = sumLines(t, width);
  return lines.every((l) => l.length <= TYPESET_LIMIT) ? lines : null;
}

/** For display only: full-size fractions and some row spacing (copying keeps the original). */
export function readableLatex(tex: string): string {
  if (!tex.includes('\\frac{')) return tex;
  return tex.replace(/\\frac\{/g, '\\dfrac{').replace(/\\\\/g, '\\\\[0.9em]');
}

/** One entry for display: full-size fractions. */
export function readableEntry(tex: string): string {
  return `\\displaystyle ${tex}`;
}

/** The start of a long text, and how much was left out. */
export function preview(text: string, max = SOURCE_PREVIEW): { text: string; omitted: number } {
  if (text.length <= max) return { text, omitted: 0 };
  return { text: text.slice(0, max), omitted: text.length - max };
}

// ---- named subexpressions (the compact symbolic form) ------------------------------------

const GREEK = new Set([
  'alpha', 'beta', 'gamma', 'delta', 'epsilon', 'zeta', 'eta', 'theta', 'iota', 'kappa', 'lambda', 'mu',
  'nu', 'xi', 'pi', 'rho', 'sigma', 'tau', 'upsilon', 'phi', 'chi', 'psi', 'omega',
]);
const GREEK_TEXT: Record<string, string> = {
  alpha: 'α', beta: 'β', gamma: 'γ', delta: 'δ', epsilon: 'ε', zeta: 'ζ', eta: 'η', theta: 'θ', iota: 'ι',
  kappa: 'κ', lambda: 'λ', mu: 'μ', nu: 'ν', xi: 'ξ', pi: 'π', rho: 'ρ', sigma: 'σ', tau: 'τ', upsilon: 'υ',
  phi: 'φ', chi: 'χ', psi: 'ψ', omega: 'ω', Gamma: 'Γ', Delta: 'Δ', Theta: 'Θ', Lambda: 'Λ', Xi: 'Ξ', Pi: 'Π',
  Sigma: 'Σ', Upsilon: 'Υ', Phi: 'Φ', Psi: 'Ψ', Omega: 'Ω',
};
const SUBSCRIPT_DIGITS = '₀₁₂₃₄₅₆₇₈₉';

/** A symbol name as sympy typesets it: Delta_1 -> \Delta_{1}, J_e -> J_{e}, k -> k. */
export function symbolLatex(name: string): string {
  const cut = name.indexOf('_');
  const base = cut < 0 ? name : name.slice(0, cut);
  const sub = cut < 0 ? '' : name.slice(cut + 1);
  const b = GREEK.has(base.toLowerCase()) ? `\\${base}` : base;
  return sub ? `${b}_{${sub.replace(/_/g, ' ')}}` : b;
}

/** A symbol name as plain text: Delta_1 -> Δ₁, Delta_x -> Δ_x. */
export function symbolText(name: string): string {
  const cut = name.indexOf('_');
  const base = cut < 0 ? name : name.slice(0, cut);
  const sub = cut < 0 ? '' : name.slice(cut + 1);
  const b = GREEK_TEXT[base] ?? base;
  if (!sub) return b;
  if (/^\d+$/.test(sub)) return b + sub.replace(/\d/g, (d) => SUBSCRIPT_DIGITS[Number(d)] ?? d);
  return `${b}_${sub}`;
}

/** Is this name the determinant of a cluster's mass matrix (Delta_1, Delta_2, ...)? */
export function isClusterDeterminant(name: string): boolean {
  return /^Delta_\d+$/.test(name);
}

/**
 * What a definition is, in words: "Δ₁ = det M_q (cluster: input, output, sun12, ring1)", or,
 * when the service says how det M_q relates to the name, "Δ₁ (cluster: w1): det M_q = Delta_1/z_is**2".
 */
export function definitionCaption(def: Pick<Definition, 'name' | 'coordinates' | 'determinant'>): string {
  const name = symbolText(def.name);
  const cluster = def.coordinates.length ? ` (cluster: ${def.coordinates.join(', ')})` : '';
  if (def.determinant !== def.name) return `${name}${cluster}: det M_q = ${def.determinant}`;
  return isClusterDeterminant(def.name) ? `${name} = det M_q${cluster}` : `${name}${cluster}`;
}

/** What "Copy LaTeX" of the definitions copies: one `name = value` a line. */
export function definitionsLatex(defs: readonly Pick<Definition, 'name' | 'latex'>[]): string {
  return defs.map((d) => `${symbolLatex(d.name)} = ${d.latex}`).join('\n');
}

/** The definitions whose names the matrices' sympy text uses (in the definitions' order). */
export function referencedDefinitions<D extends Pick<Definition, 'name'>>(
  matrices: readonly (Pick<MatrixOut, 'symbolic'> | undefined)[],
  defs: readonly D[],
): D[] {
  if (defs.length === 0) return [];
  const wanted = new Map(defs.map((d) => [d.name, false]));
  const pattern = new RegExp(`(?<![A-Za-z0-9_])(${defs.map((d) => d.name.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')).join('|')})(?![A-Za-z0-9_])`, 'g');
  let missing = defs.length;
  for (const m of matrices) {
    for (const text of symbolicTexts(m?.symbolic ?? null)) {
      for (const hit of text.matchAll(pattern)) {
        const name = hit[1] ?? '';
        if (wanted.get(name) === false) {
          wanted.set(name, true);
          if (--missing === 0) return defs.slice();
        }
      }
    }
  }
  return defs.filter((d) => wanted.get(d.name));
}
