import { useMemo } from 'react';
import { modelKey } from '../../model/document';
import { validationKey } from '../../model/shiftTable';
import { useEditor } from '../../store/hooks';

/**
 * Why a result (or an error) of Compute no longer shows the drawing: it changed since
 * ('drawing'), or the inspector shows typed values that are not in it ('pending'); null: current.
 */
export type Staleness = 'drawing' | 'pending' | null;

export interface ComputeFreshness {
  result: Staleness;
  error: Staleness;
}

/** How the last result and the last error of Compute stand to the present drawing. */
export function useComputeFreshness(): ComputeFreshness {
  const compute = useEditor((s) => s.compute);
  const present = useEditor((s) => s.history.present);
  const pendingCount = useEditor((s) => Object.keys(s.pendingInputs).length);
  const currentKey = useMemo(() => modelKey(present), [present]);
  // a compute error may be about the shift table too (the engine checks it), a result is not
  const currentErrorKey = useMemo(() => validationKey(present), [present]);
  const why = (key: string | undefined, current: string): Staleness =>
    key !== current ? 'drawing' : pendingCount > 0 ? 'pending' : null;
  return {
    result: compute.result === undefined ? null : why(compute.resultKey, currentKey),
    error: compute.status === 'error' ? why(compute.errorKey, currentErrorKey) : null,
  };
}
