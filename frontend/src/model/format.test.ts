import { describe, expect, it } from 'vitest';
import {
  displayNumber,
  latexNumber,
  matrixNameLatex,
  numericLatex,
  pyFloat,
  toJson,
  toLatex,
  toNumpy,
  vectorLatex,
} from './format';
import type { MatrixOut } from './types';

describe('pyFloat (Python repr of floats)', () => {
  it.each([
    [0, '0.0'],
    [-0, '-0.0'],
    [1, '1.0'],
    [40, '40.0'],
    [-2, '-2.0'],
    [0.2, '0.2'],
    [3.1538461538461537, '3.1538461538461537'],
    [0.0001, '0.0001'],
    [0.00001, '1e-05'],
    [-7.807620237351655e-6, '-7.807620237351655e-06'],
    [1e15, '1000000000000000.0'],
    [1e16, '1e+16'],
    [1.5e16, '1.5e+16'],
    [123456.789, '123456.789'],
    [1e-100, '1e-100'],
    [Number.NaN, 'nan'],
  ])('%d -> %s', (x, text) => {
    expect(pyFloat(x)).toBe(text);
  });
});

const B: MatrixOut = {
  format: 'dense',
  rows: ['w1', 'w4'],
  cols: ['T_engine', 'T_wheel_L'],
  symbolic: [
    ['z_is**2/J', '0'],
    ['0', '1/J_4'],
  ],
  latex: '\\left[\\begin{matrix}\\frac{z_{is}^{2}}{J} & 0\\\\0 & \\frac{1}{J_{4}}\\end{matrix}\\right]',
  numeric: [
    [4.950232640320396, 0],
    [0, -7.807620237351655e-6],
  ],
};

describe('copy formats', () => {
  it('NumPy: np.array with one row a line', () => {
    expect(toNumpy(B)).toBe('np.array([[4.950232640320396, 0.0],\n          [0.0, -7.807620237351655e-06]])');
  });

  it('NumPy: missing numbers, empty matrices, no numeric part', () => {
    expect(toNumpy({ rows: ['a'], cols: ['b'], numeric: [[null]] })).toBe('np.array([[np.nan]])');
    expect(toNumpy({ rows: [], cols: ['a', 'b', 'c'], numeric: [] })).toBe('np.zeros((0, 3))');
    expect(toNumpy({ rows: ['a'], cols: [], numeric: [[]] })).toBe('np.zeros((1, 0))');
    expect(toNumpy({ ...B, numeric: null })).toBeNull();
  });

  it('LaTeX: the symbolic LaTeX of the service, or the numbers', () => {
    expect(toLatex(B, 'symbolic')).toBe(B.latex);
    expect(toLatex(B, 'numeric')).toBe(
      '\\begin{bmatrix}4.950232640320396 & 0 \\\\ 0 & -7.807620237351655 \\cdot 10^{-6}\\end{bmatrix}',
    );
    expect(toLatex({ ...B, latex: null }, 'symbolic')).toBe(numericLatex(B));
    expect(toLatex({ ...B, numeric: null }, 'numeric')).toBe(B.latex);
    expect(latexNumber(1e20)).toBe('1 \\cdot 10^{20}');
    expect(latexNumber(40)).toBe('40');
    expect(latexNumber(null)).toBe('\\text{?}');
  });

  it('JSON: the matrix as sent', () => {
    expect(JSON.parse(toJson(B))).toEqual(B);
  });

  it('display numbers', () => {
    expect(displayNumber(0)).toBe('0');
    expect(displayNumber(3.1538461538461537)).toBe('3.15385');
    expect(displayNumber(7847.929795629896)).toBe('7847.93');
    expect(displayNumber(-7.807620237351655e-6)).toBe('-7.8076e-6');
    expect(displayNumber(1e7)).toBe('1e+7');
    expect(displayNumber(null)).toBe('—');
  });

  it('names and vectors', () => {
    expect(matrixNameLatex('M_bar')).toBe('\\bar{M}');
    expect(matrixNameLatex('A_q')).toBe('A_{q}');
    expect(matrixNameLatex('J_f')).toBe('J_{f}');
    expect(matrixNameLatex('A')).toBe('A');
    expect(
      vectorLatex([
        { id: 'w1', kind: 'speed' },
        { id: 'prop_shaft', kind: 'torsion' },
      ]),
    ).toBe('\\begin{bmatrix}\\omega_{\\mathrm{w1}} \\\\ \\Delta\\varphi_{\\mathrm{prop\\_shaft}}\\end{bmatrix}');
  });
});
