import type { ReactNode } from "react";
import type { Signal } from "../../api/client";

/** One multi-select list of signals with its own "Select all"/"Unselect all". */
export function SignalList({
  title,
  signals,
  selected,
  onChange,
  extra,
  empty,
}: {
  title: string;
  signals: Signal[];
  selected: ReadonlySet<string>;
  onChange: (next: Set<string>) => void;
  extra?: ReactNode;
  empty: string;
}) {
  const all = signals.length > 0 && signals.every((s) => selected.has(s.id));
  const setAll = (on: boolean) => {
    const next = new Set(selected);
    for (const s of signals) {
      if (on) next.add(s.id);
      else next.delete(s.id);
    }
    onChange(next);
  };
  return (
    <fieldset className="signal-list">
      <legend>{title}</legend>
      <div className="signal-list-items" role="group" aria-label={`${title} signals`}>
        {signals.length === 0 && <p className="empty">{empty}</p>}
        {signals.map((s) => (
          <label key={s.id} title={s.id}>
            <input
              type="checkbox"
              checked={selected.has(s.id)}
              onChange={(e) => {
                const next = new Set(selected);
                if (e.target.checked) next.add(s.id);
                else next.delete(s.id);
                onChange(next);
              }}
            />
            {s.name}
            {s.unit && <span className="unit"> [{s.unit}]</span>}
          </label>
        ))}
      </div>
      <div className="signal-list-buttons">
        <button disabled={signals.length === 0} onClick={() => setAll(!all)}>
          {all ? "Unselect all" : "Select all"}
        </button>
        {extra}
      </div>
    </fieldset>
  );
}
