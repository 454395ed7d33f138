import { pageRange } from '../../model/sparse';
import type { EntryFilter } from './useEntryFilter';

/** One label filter of the nonzero list ("label contains"). */
function LabelFilter({
  title,
  label,
  value,
  onChange,
}: {
  title: string;
  label: string;
  value: string;
  onChange: (value: string) => void;
}) {
  return (
    <label className="gs-sparse__filter">
      {title}
      <input
        type="search"
        value={value}
        aria-label={label}
        placeholder="label contains…"
        onChange={(e) => {
          onChange(e.target.value);
        }}
      />
    </label>
  );
}

/** The filters (row and column label) and the pages of a list of entries. */
export function FilterBar({ name, what, filter }: { name: string; what: string; filter: EntryFilter }) {
  const { rowFilter, colFilter, setRowFilter, setColFilter, setPage, shown } = filter;
  return (
    <div className="gs-sparse__filters">
      <LabelFilter
        title="Row"
        label={`Filter the ${what} of ${name} by row label`}
        value={rowFilter}
        onChange={(v) => {
          setRowFilter(v);
          setPage(0);
        }}
      />
      <LabelFilter
        title="Column"
        label={`Filter the ${what} of ${name} by column label`}
        value={colFilter}
        onChange={(v) => {
          setColFilter(v);
          setPage(0);
        }}
      />
      <span className="gs-sparse__pages">
        <button
          type="button"
          className="gs-button gs-button--small"
          disabled={shown.page === 0}
          aria-label={`Previous page of the ${what} of ${name}`}
          onClick={() => {
            setPage(shown.page - 1);
          }}
        >
          ‹ Previous
        </button>
        <span role="status" data-testid={`sparse-range-${name}`}>
          {pageRange(shown)}
        </span>
        <button
          type="button"
          className="gs-button gs-button--small"
          disabled={shown.page >= shown.pages - 1}
          aria-label={`Next page of the ${what} of ${name}`}
          onClick={() => {
            setPage(shown.page + 1);
          }}
        >
          Next ›
        </button>
      </span>
    </div>
  );
}
