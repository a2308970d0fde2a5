import type { ParamSpec } from "../../api/client";
import { checkParam, type ParamValue } from "../../lib/params";

export type FormValues = Record<string, string | boolean>;

/** Form fields generated from parameter specs: labelled, range-checked, with help text. */
export function ParamForm({
  specs,
  values,
  onChange,
  idPrefix,
}: {
  specs: ParamSpec[];
  values: FormValues;
  onChange: (name: string, value: string | boolean) => void;
  idPrefix: string;
}) {
  return (
    <div className="param-form">
      {specs.map((spec) => {
        const id = `${idPrefix}-${spec.name}`;
        const raw = values[spec.name] ?? String(spec.default);
        const checked = checkParam(spec, raw);
        const helpId = `${id}-help`;
        return (
          <div key={spec.name} className={checked.ok ? "param" : "param invalid"}>
            {spec.type === "bool" ? (
              <label htmlFor={id}>
                <input id={id} type="checkbox" checked={raw === true || raw === "true"} aria-describedby={helpId} onChange={(e) => onChange(spec.name, e.target.checked)} />
                {spec.label}
              </label>
            ) : (
              <>
                <label htmlFor={id}>
                  {spec.label}
                  {spec.unit ? ` (${spec.unit})` : ""}
                </label>
                {spec.type === "choice" ? (
                  <select id={id} value={String(raw)} aria-describedby={helpId} onChange={(e) => onChange(spec.name, e.target.value)}>
                    {(spec.choices ?? []).map((c) => (
                      <option key={c}>{c}</option>
                    ))}
                  </select>
                ) : (
                  <input
                    id={id}
                    type="text"
                    inputMode="decimal"
                    value={String(raw)}
                    aria-invalid={!checked.ok}
                    aria-describedby={helpId}
                    onChange={(e) => onChange(spec.name, e.target.value)}
                  />
                )}
              </>
            )}
            <small id={helpId} className="help">
              {spec.help}
            </small>
            {!checked.ok && (
              <small role="alert" className="field-error">
                {checked.error}
              </small>
            )}
          </div>
        );
      })}
    </div>
  );
}

/** Parsed values of a form, or the first error. */
export function parseForm(specs: ParamSpec[], values: FormValues): { values: Record<string, ParamValue> } | { error: string } {
  const out: Record<string, ParamValue> = {};
  for (const spec of specs) {
    const r = checkParam(spec, values[spec.name] ?? String(spec.default));
    if (!r.ok) return { error: r.error };
    out[spec.name] = r.value;
  }
  return { values: out };
}
