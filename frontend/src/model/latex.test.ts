import { describe, expect, it } from 'vitest';
import {
  breakLines,
  definitionCaption,
  definitionsLatex,
  entryInfo,
  isClusterDeterminant,
  LONG_ENTRY,
  PIECEWISE_LIMIT,
  preview,
  readableLatex,
  referencedDefinitions,
  sizeHint,
  splitMatrixLatex,
  sumTerms,
  symbolicLayout,
  symbolLatex,
  symbolText,
  TOO_LARGE_MATRIX,
  TYPESET_LIMIT,
  WHOLE_MATRIX_LIMIT,
} from './latex';
import type { Definition, MatrixOut } from './types';

const m = (body: string) => `\\left[\\begin{matrix}${body}\\end{matrix}\\right]`;

/** A matrix as the service sends it, from entries. */
function matrix(entries: string[][], symbolic?: string[][]): MatrixOut {
  return {
    format: 'dense',
    rows: entries.map((_, i) => `r${String(i)}`),
    cols: (entries[0] ?? []).map((_, j) => `c${String(j)}`),
    symbolic: symbolic ?? entries,
    latex: m(entries.map((r) => r.join(' & ')).join('\\\\')),
    numeric: null,
  };
}

describe('size hints', () => {
  it.each([
    [0, '0 B'],
    [840, '840 B'],
    [999, '999 B'],
    [1000, '1.0 kB'],
    [12_345, '12.3 kB'],
    [178_857, '178.9 kB'],
    [1_755_104, '1.76 MB'],
  ])('%d -> %s', (n, text) => {
    expect(sizeHint(n)).toBe(text);
  });
});

describe('splitting a matrix into entries', () => {
  it('splits at & and \\\\ outside braces', () => {
    expect(splitMatrixLatex(m('\\frac{a & b}{c} & 0\\\\- \\frac{z_{ip}}{z_{is}} & 1'))).toEqual([
      ['\\frac{a & b}{c}', '0'],
      ['- \\frac{z_{ip}}{z_{is}}', '1'],
    ]);
  });

  it('keeps inner environments, escaped characters and \\left( \\right) together', () => {
    const cases = '\\begin{cases} 1 & x > 0 \\\\ 0 & \\text{else} \\end{cases}';
    expect(splitMatrixLatex(m(`${cases} & \\{ a \\& b \\}\\\\\\left(x + y\\right) & 2`))).toEqual([
      [cases, '\\{ a \\& b \\}'],
      ['\\left(x + y\\right)', '2'],
    ]);
  });

  it('reads sympy\'s array form (more than 10 columns), one row, one entry', () => {
    const cols = Array.from({ length: 11 }, (_, i) => String(i));
    expect(
      splitMatrixLatex(`\\left[\\begin{array}{ccccccccccc}${cols.join(' & ')}\\end{array}\\right]`, { rows: 1, cols: 11 }),
    ).toEqual([cols]);
    expect(splitMatrixLatex(m('x'))).toEqual([['x']]);
  });

  it('refuses other text and shapes that do not match', () => {
    expect(splitMatrixLatex('x + y')).toBeNull();
    expect(splitMatrixLatex(m('a & b\\\\c'))).toBeNull();
    expect(splitMatrixLatex(m('a & b\\\\c & d'), { rows: 2, cols: 3 })).toBeNull();
    expect(splitMatrixLatex(m('\\frac{a}{b'))).toBeNull();
  });

  it('splits the paper example the way the service writes it', () => {
    const latex =
      '\\left[\\begin{matrix}\\frac{z_{is}^{2}}{J_{1} z_{is}^{2} + J_{2} z_{ip}^{2}} & 0 & 0\\\\0 & \\frac{z_{pR}}{J_{3}} & 0\\end{matrix}\\right]';
    expect(splitMatrixLatex(latex, { rows: 2, cols: 3 })?.[1]).toEqual(['0', '\\frac{z_{pR}}{J_{3}}', '0']);
  });
});

describe('how a symbolic matrix is shown', () => {
  it('small matrices as one formula, as always', () => {
    const small = matrix([
      ['\\frac{1}{J}', '0'],
      ['0', 'k'],
    ]);
    expect(symbolicLayout(small)).toEqual({ kind: 'whole', latex: small.latex });
    expect(symbolicLayout({ ...small, latex: null })).toEqual({ kind: 'none' });
    expect(symbolicLayout({ ...small, rows: [], cols: [], latex: m('') })).toEqual({ kind: 'none' });
  });

  it('a long entry makes a grid, with the entry collapsed', () => {
    const long = 'x + '.repeat(250) + 'y';
    const layout = symbolicLayout(matrix([['1', long]], [['1', 'x + ... + y']]));
    expect(layout.kind).toBe('grid');
    if (layout.kind !== 'grid') return;
    expect(layout.tooLarge).toBe(false);
    expect(layout.longest).toBe(long.length);
    expect(layout.entries[0]?.[0]).toEqual({ latex: '1', symbolic: '1', chars: 1, long: false, typesettable: true });
    expect(layout.entries[0]?.[1]).toMatchObject({ long: true, typesettable: true, symbolic: 'x + ... + y' });
  });

  it('many short entries make a grid of short entries', () => {
    const entries = Array.from({ length: 30 }, (_, i) => Array.from({ length: 30 }, (_, j) => `a_{${String(i)} ${String(j)}}`));
    const layout = symbolicLayout(matrix(entries));
    expect(layout.kind).toBe('grid');
    if (layout.kind === 'grid') expect(layout.entries.flat().every((e) => !e.long)).toBe(true);
  });

  it('the 8-speed all slipping: too large, entries beyond typesetting', () => {
    const huge = 'J_{1} z_{R1}^{2} + '.repeat(3000) + 'k';
    const layout = symbolicLayout(matrix([[huge, '0'], ['0', huge]]));
    expect(layout).toMatchObject({ kind: 'grid', tooLarge: true, longest: huge.length });
    if (layout.kind === 'grid') {
      expect(layout.total).toBeGreaterThan(TOO_LARGE_MATRIX);
      expect(layout.entries[0]?.[0]).toMatchObject({ long: true, typesettable: false });
      expect(layout.entries[0]?.[1]).toMatchObject({ long: false, typesettable: true });
    }
  });

  it('LaTeX that is not a matrix: whole when small, else it cannot be shown', () => {
    const odd = { rows: ['a'], cols: ['b'], symbolic: [['x']], latex: 'x', numeric: null };
    expect(symbolicLayout(odd)).toEqual({ kind: 'whole', latex: 'x' });
    const big = 'x'.repeat(WHOLE_MATRIX_LIMIT + 1);
    expect(symbolicLayout({ ...odd, latex: big })).toEqual({ kind: 'unsplit', total: big.length });
  });

  it('limits: long, typesettable', () => {
    expect(entryInfo('x'.repeat(LONG_ENTRY))).toMatchObject({ long: false, typesettable: true });
    expect(entryInfo('x'.repeat(LONG_ENTRY + 1))).toMatchObject({ long: true, typesettable: true });
    expect(entryInfo('x'.repeat(TYPESET_LIMIT + 1))).toMatchObject({ long: true, typesettable: true });
    expect(entryInfo('x'.repeat(PIECEWISE_LIMIT + 1))).toMatchObject({ long: true, typesettable: false });
  });

  it('display forms and previews', () => {
    expect(readableLatex(m('\\frac{1}{2} & 0\\\\0 & 1'))).toBe(m('\\dfrac{1}{2} & 0\\\\[0.9em]0 & 1'));
    expect(readableLatex('x')).toBe('x');
    expect(preview('abcdef', 4)).toEqual({ text: 'abcd', omitted: 2 });
    expect(preview('abc', 4)).toEqual({ text: 'abc', omitted: 0 });
  });
});

describe('long entries as lines', () => {
  it('sum terms at the top level only', () => {
    expect(sumTerms('a + b \\left(c + d\\right) - \\frac{e - f}{g}')).toEqual([
      'a',
      '+ b \\left(c + d\\right)',
      '- \\frac{e - f}{g}',
    ]);
    expect(sumTerms('- a - b')).toEqual(['- a', '- b']);
    expect(sumTerms('x^{-1} + y')).toEqual(['x^{-1}', '+ y']);
  });

  const term = (i: number) => `J_{${String(i)}} z_{R${String(i)}}^{2}`;
  const sum = (n: number) => Array.from({ length: n }, (_, i) => term(i)).join(' + ');

  it('short entries stay one line; a long sum is broken between terms', () => {
    expect(breakLines('x + y')).toEqual(['x + y']);
    const lines = breakLines(sum(100), 200);
    expect(lines?.length).toBeGreaterThan(5);
    expect(lines?.every((l) => l.length <= 200)).toBe(true);
    expect(lines?.join(' ')).toBe(sum(100));
  });

  it('a fraction: 1/D times the lines of N in big parentheses', () => {
    const lines = breakLines(`- \\frac{${sum(60)}}{z_{S4} \\Delta_{1}}`, 300) ?? [];
    expect(lines[0]).toMatch(/^- \\frac\{1\}\{z_\{S4\} \\Delta_\{1\}\} \\Big\( J_\{0\}/);
    expect(lines.at(-1)).toMatch(/\\Big\)$/);
    expect(lines.join(' ').replace(/^- \\frac\{1\}\{[^]*?\}\} \\Big\( | \\Big\)$/g, '')).toBe(sum(60));
  });

  it('a fraction with a long denominator, and a product around a long sum', () => {
    const both = breakLines(`\\frac{${sum(40)}}{${sum(40)}}`, 300) ?? [];
    expect(both[0]).toMatch(/^\\Big\( /);
    expect(both.some((l) => l.startsWith('\\Big/ \\Big( '))).toBe(true);
    const product = breakLines(`z_{a} \\left(z_{R2} + z_{S2}\\right) \\left(${sum(60)}\\right)^{2}`, 300) ?? [];
    expect(product[0]).toMatch(/^z_\{a\} \\left\(z_\{R2\} \+ z_\{S2\}\\right\) \\Big\( J_\{0\}/);
    expect(product.at(-1)).toMatch(/\\Big\)\^\{2\}$/);
  });

  it('an entry that cannot be broken', () => {
    expect(breakLines(`\\sqrt{${sum(200)}}`, 300)).toBeNull();
  });
});

const DEFS: Definition[] = [
  {
    name: 'Delta_1',
    symbolic: 'J_input*z_R2**2 + J_ring1*z_S2**2',
    latex: 'J_{input} z_{R2}^{2} + J_{ring1} z_{S2}^{2}',
    coordinates: ['input', 'output', 'sun12', 'ring1'],
  },
  { name: 'Delta_2', symbolic: 'J_a + J_b', latex: 'J_{a} + J_{b}', coordinates: ['a'] },
  { name: 'Delta_12', symbolic: 'J_c', latex: 'J_{c}', coordinates: [] },
].map((d) => ({ ...d, determinant: d.name, determinant_latex: d.latex, description: `det M_q of ${d.name}` }));

describe('definitions (the compact form)', () => {
  it('names as LaTeX and as text', () => {
    expect(symbolLatex('Delta_1')).toBe('\\Delta_{1}');
    expect(symbolLatex('Delta_12')).toBe('\\Delta_{12}');
    expect(symbolLatex('delta')).toBe('\\delta');
    expect(symbolLatex('J_e')).toBe('J_{e}');
    expect(symbolLatex('k')).toBe('k');
    expect(symbolText('Delta_1')).toBe('Δ₁');
    expect(symbolText('Delta_12')).toBe('Δ₁₂');
    expect(symbolText('Delta_x')).toBe('Δ_x');
    expect(symbolText('k')).toBe('k');
    expect(isClusterDeterminant('Delta_3')).toBe(true);
    expect(isClusterDeterminant('D_3')).toBe(false);
  });

  it('captions', () => {
    const [first] = DEFS;
    if (!first) throw new Error('no fixture');
    expect(definitionCaption(first)).toBe('Δ₁ = det M_q (cluster: input, output, sun12, ring1)');
    expect(definitionCaption({ name: 'Delta_12', coordinates: [], determinant: 'Delta_12' })).toBe('Δ₁₂ = det M_q');
    expect(definitionCaption({ name: 'S_1', coordinates: ['a'], determinant: 'S_1' })).toBe('S₁ (cluster: a)');
    expect(definitionCaption({ name: 'Delta_1', coordinates: ['w1'], determinant: 'Delta_1/z_is**2' })).toBe(
      'Δ₁ (cluster: w1): det M_q = Delta_1/z_is**2',
    );
    expect(definitionCaption({ name: 'Delta_1', coordinates: ['w1'], determinant: 'Delta_1' })).toBe(
      'Δ₁ = det M_q (cluster: w1)',
    );
  });

  it('Copy LaTeX: one definition a line', () => {
    expect(definitionsLatex(DEFS.slice(0, 2))).toBe(
      '\\Delta_{1} = J_{input} z_{R2}^{2} + J_{ring1} z_{S2}^{2}\n\\Delta_{2} = J_{a} + J_{b}',
    );
  });

  it('which definitions the matrices use (whole names only)', () => {
    const a = { symbolic: [['k/Delta_1', '0'], ['Delta_12**2', 'x_Delta_2']] };
    expect(referencedDefinitions([a], DEFS).map((d) => d.name)).toEqual(['Delta_1', 'Delta_12']);
    expect(referencedDefinitions([undefined, { symbolic: null }], DEFS)).toEqual([]);
    expect(referencedDefinitions([a], [])).toEqual([]);
  });
});
