import { useState } from 'react';

/** A number field that keeps what is typed until it is a number (then it is the value). */
export function NumberField({
  label,
  value,
  onValue,
  min,
  step = 'any',
  unit,
  testId,
}: {
  label: string;
  value: number;
  onValue: (v: number) => void;
  min?: number;
  step?: string;
  unit?: string;
  testId?: string;
}) {
  const [draft, setDraft] = useState<string | null>(null);
  return (
    <label className="gs-analysis__field">
      <span>{label}</span>
      <input
        type="number"
        className="gs-analysis__number"
        value={draft ?? String(value)}
        min={min}
        step={step}
        data-testid={testId}
        onChange={(e) => {
          setDraft(e.target.value);
          const n = Number(e.target.value);
          if (e.target.value.trim() !== '' && Number.isFinite(n)) onValue(n);
        }}
        onBlur={() => {
          setDraft(null);
        }}
      />
      {unit ? <span className="gs-analysis__unit">{unit}</span> : null}
    </label>
  );
}
