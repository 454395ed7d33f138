// File names of what the editor saves or downloads, and the text of matrix downloads.
import { toJson, toLatex, toNumpy } from './format';
import type { MatrixOut } from './types';

/** A drivetrain name as a file name stem: lower case, runs of other characters as "_". */
export function slug(name: string | undefined): string {
  const s = (name ?? '')
    .toLowerCase()
    .replace(/[^a-z0-9]+/g, '_')
    .replace(/^_+|_+$/g, '')
    .slice(0, 60)
    .replace(/_+$/, '');
  return s || 'drivetrain';
}

/** Save: the topology document. */
export function documentFileName(name: string | undefined): string {
  return `${slug(name)}.json`;
}

/** The service's answer with every named subexpression written out. */
export function expandedFileName(name: string | undefined): string {
  return `${slug(name)}-expanded.json`;
}

export type MatrixFileKind = 'latex' | 'json' | 'numpy';

const EXTENSION: Record<MatrixFileKind, string> = { latex: 'tex', json: 'json', numpy: 'py' };

/** One matrix as a file: <drivetrain>-A.tex, -A.json, -A.py. */
export function matrixFileName(docName: string | undefined, matrix: string, kind: MatrixFileKind): string {
  return `${slug(docName)}-${matrix.replace(/[^A-Za-z0-9_]+/g, '_')}.${EXTENSION[kind]}`;
}

/** The content of a matrix download (null when there is nothing of that kind). */
export function matrixFileText(
  name: string,
  matrix: MatrixOut,
  kind: MatrixFileKind,
  display: 'symbolic' | 'numeric' = 'symbolic',
): string | null {
  if (kind === 'json') return `${toJson(matrix)}\n`;
  if (kind === 'latex') {
    const tex = toLatex(matrix, display);
    return tex === null ? null : `${tex}\n`;
  }
  const numpy = toNumpy(matrix);
  if (numpy === null) return null;
  const imports = numpy.startsWith('scipy.') ? 'import numpy as np\nimport scipy.sparse' : 'import numpy as np';
  return `${imports}\n\n${name} = ${numpy}\n`;
}

export const MIME: Record<MatrixFileKind, string> = {
  latex: 'application/x-tex',
  json: 'application/json',
  numpy: 'text/x-python',
};
