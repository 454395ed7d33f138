import { describe, expect, it } from 'vitest';
import { documentFileName, expandedFileName, matrixFileName, matrixFileText, slug } from './files';
import type { MatrixOut } from './types';

describe('file names', () => {
  it('slugs of drivetrain names', () => {
    expect(slug('8-speed automatic (ZF 8HP style), all shift elements slipping')).toBe(
      '8_speed_automatic_zf_8hp_style_all_shift_elements_slipping',
    );
    expect(slug(undefined)).toBe('drivetrain');
    expect(slug('  ***  ')).toBe('drivetrain');
    expect(slug('x'.repeat(59) + ' y')).toBe('x'.repeat(59)); // no "_" left at the cut
  });

  it('Save, expanded download, matrix downloads', () => {
    expect(documentFileName('Paper Fig. 3')).toBe('paper_fig_3.json');
    expect(expandedFileName('8-speed automatic')).toBe('8_speed_automatic-expanded.json');
    expect(expandedFileName(undefined)).toBe('drivetrain-expanded.json');
    expect(matrixFileName('8-speed automatic', 'A', 'latex')).toBe('8_speed_automatic-A.tex');
    expect(matrixFileName('x', 'M_bar', 'json')).toBe('x-M_bar.json');
    expect(matrixFileName('x', 'B', 'numpy')).toBe('x-B.py');
  });
});

describe('matrix downloads', () => {
  const B: MatrixOut = {
    format: 'dense',
    rows: ['w1'],
    cols: ['T'],
    symbolic: [['1/J']],
    latex: '\\left[\\begin{matrix}\\frac{1}{J}\\end{matrix}\\right]',
    numeric: [[0.5]],
  };

  it('LaTeX, JSON and a NumPy script', () => {
    expect(matrixFileText('B', B, 'latex')).toBe(`${B.latex ?? ''}\n`);
    expect(JSON.parse(matrixFileText('B', B, 'json') ?? '')).toEqual(B);
    expect(matrixFileText('B', B, 'numpy')).toBe('import numpy as np\n\nB = np.array([[0.5]])\n');
    expect(matrixFileText('B', { ...B, numeric: null }, 'numpy')).toBeNull();
  });
});
