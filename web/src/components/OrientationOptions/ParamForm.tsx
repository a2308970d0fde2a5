import { allowedText, checkParam, crossedRange, paramsOf, type FormValues, type ParamsSchema } from "../../lib/params";

/** Form fields generated from the JSON Schema of a parameter set: labelled with the unit, the
 * allowed range under a bounded number, range-checked as typed, with the help text; `names` limits them to some parameters (in the
 * schema's order). */
export function ParamForm({
  schema,
  names,
  values,
  onChange,
  idPrefix,
}: {
  schema: ParamsSchema;
  names?: readonly string[];
  values: FormValues;
  onChange: (name: string, value: string | boolean) => void;
  idPrefix: string;
}) {
  const shown = paramsOf(schema).filter(([name]) => !names || names.includes(name));
  // two bounds of one range that cross: both marked, the message beside the upper one
  const parsed = Object.fromEntries(paramsOf(schema).map(([name, p]) => {
    const r = checkParam(p, values[name] ?? String(p.default));
    return [name, r.ok ? r.value : undefined];
  }));
  const crossed = crossedRange(schema, parsed);
  return (
    <div className="param-form">
      {shown.map(([name, p]) => {
        const id = `${idPrefix}-${name}`;
        const raw = values[name] ?? String(p.default);
        const own = checkParam(p, raw);
        const inCrossed = own.ok && crossed !== null && (crossed.lower === name || crossed.upper === name);
        const checked = inCrossed ? { ok: false as const, error: crossed.upper === name ? crossed.error : "" } : own;
        const helpId = `${id}-help`;
        const unit = p["x-unit"];
        const allowed = allowedText(p);
        const rangeId = `${id}-range`;
        const describedBy = allowed ? `${rangeId} ${helpId}` : helpId;
        return (
          <div key={name} className={checked.ok ? "param" : "param invalid"}>
            {p.type === "boolean" ? (
              <label htmlFor={id}>
                <input id={id} type="checkbox" checked={raw === true || raw === "true"} aria-describedby={helpId} onChange={(e) => onChange(name, e.target.checked)} />
                {p.title}
              </label>
            ) : (
              <>
                <label htmlFor={id}>
                  {p.title}
                  {unit ? ` (${unit})` : ""}
                </label>
                {p.type === "string" ? (
                  <select id={id} value={String(raw)} aria-describedby={helpId} onChange={(e) => onChange(name, e.target.value)}>
                    {(p.enum ?? []).map((c) => (
                      <option key={c}>{c}</option>
                    ))}
                  </select>
                ) : (
                  <input
                    id={id}
                    type="text"
                    inputMode="decimal"
                    value={String(raw)}
                    title={allowed ? `Allowed: ${allowed}` : undefined}
                    aria-invalid={!checked.ok}
                    aria-describedby={describedBy}
                    onChange={(e) => onChange(name, e.target.value)}
                  />
                )}
              </>
            )}
            {allowed && (
              <small id={rangeId} className="help range">
                Allowed: {allowed}
              </small>
            )}
            <small id={helpId} className="help">
              {p.description}
            </small>
            {!checked.ok && checked.error && (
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
