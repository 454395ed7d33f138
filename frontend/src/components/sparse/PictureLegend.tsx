import { displayNumber } from '../../model/format';
import type { Raster } from '../../model/sparse';

/** What the picture's colours and shades mean, and its keys (the picture's description). */
export function PictureLegend({ id, raster }: { id: string; raster: Raster }) {
  const binned = raster.cellsPerBin > 1;
  return (
    <p className="gs-sparse__legend" id={id}>
      <span className="gs-sparse__swatch gs-sparse__swatch--pos" aria-hidden="true" /> positive
      <span className="gs-sparse__swatch gs-sparse__swatch--neg" aria-hidden="true" /> negative
      {binned ? (
        <>
          <span className="gs-sparse__swatch gs-sparse__swatch--mixed" aria-hidden="true" /> both in one pixel
        </>
      ) : null}
      <span className="gs-sparse__swatch gs-sparse__swatch--missing" aria-hidden="true" /> no value · paler: smaller
      |value| (down to 10⁻⁶ of the largest shown, {displayNumber(raster.peak)})
      {binned ? ` · one pixel: ${raster.cellsPerBin.toFixed(raster.cellsPerBin < 10 ? 1 : 0)} entries` : ''} ·{' '}
      {raster.inside.toLocaleString('en-US')} nonzero shown · keys: + − zoom, arrows pan, 0 whole matrix
    </p>
  );
}
