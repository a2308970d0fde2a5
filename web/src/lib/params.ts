/**
 * Parameter forms, built from the JSON Schema the server serves for every parameter set
 * (`params_schema` of an orientation or gait algorithm and of a calibration procedure's
 * parameter group: `gaitscope.params.ParamsSchema`, derived from the library's `ParamSpec`).
 * A value as typed is checked against its schema with the messages of
 * `gaitscope.params.ParamSpec.check` (tests/core/param_cases.json runs in pytest and vitest);
 * defaults come from the schema (the orientation options' "Reset to defaults" adds the
 * algorithm's segment defaults; the configuration's defaults are the server's).
 */

import type { components } from "../api/schema";

type S = components["schemas"];
/** The JSON Schema of one parameter's value. */
export type ParamSchema = S["ParamSchema"];
/** The JSON Schema of a parameter set: one property per parameter, in the declared order. */
export type ParamsSchema = S["ParamsSchema"];
export type ParamValue = ParamSchema["default"];
/** What the defaults need of an algorithm (a whole `AlgorithmInfo` will do). */
export type AlgorithmLike = Pick<S["AlgorithmInfo"], "segment_defaults" | "params_schema">;
/** A form's values as typed: text from an input, or a checkbox's boolean. */
export type FormValues = Record<string, string | boolean>;

/** Python's `f"{x:g}"`: six significant digits, exponent form below 1e-4 and from 1e6. */
export function formatG(x: number): string {
  if (Number.isNaN(x)) return "nan";
  if (!Number.isFinite(x)) return x > 0 ? "inf" : "-inf";
  if (x === 0) return Object.is(x, -0) ? "-0" : "0";
  const [mantissa, e] = x.toExponential(5).split("e");
  const exponent = Number(e);
  const strip = (t: string) => (t.includes(".") ? t.replace(/0+$/, "").replace(/\.$/, "") : t);
  if (exponent < -4 || exponent >= 6) {
    const sign = exponent < 0 ? "-" : "+";
    return `${strip(mantissa)}e${sign}${String(Math.abs(exponent)).padStart(2, "0")}`;
  }
  return strip(x.toFixed(5 - exponent));
}

/** `text`, or its first `keep` characters and its length when longer (as the library's `cut`). */
function cut(text: string, keep = 60): string {
  const chars = [...text];
  return chars.length <= keep ? text : `${chars.slice(0, keep).join("")}… (${chars.length} characters)`;
}

/** Python's `repr` of a string, shortened as the library's messages show it. */
function shown(text: string): string {
  const quote = text.includes("'") && !text.includes('"') ? '"' : "'";
  const escapes: Record<string, string> = { "\\": "\\\\", "\n": "\\n", "\r": "\\r", "\t": "\\t" };
  let body = "";
  for (const ch of text) {
    const code = ch.codePointAt(0) ?? 0;
    if (ch in escapes) body += escapes[ch];
    else if (ch === quote) body += `\\${ch}`;
    else if (code < 0x20 || code === 0x7f) body += `\\x${code.toString(16).padStart(2, "0")}`;
    else body += ch;
  }
  return cut(quote + body + quote);
}

/** "0.01 to 100 Hz", as ParamSpec.range_text. */
export function rangeText(schema: ParamSchema): string {
  if (schema.type === "string") return "one of " + (schema.enum ?? []).join(", ");
  if (schema.type === "boolean") return "true or false";
  const unit = schema["x-unit"] ? ` ${schema["x-unit"]}` : "";
  const lo = schema.minimum === null || schema.minimum === undefined ? "-inf" : formatG(schema.minimum);
  const hi = schema.maximum === null || schema.maximum === undefined ? "inf" : formatG(schema.maximum);
  return `${lo} to ${hi}${unit}`;
}

/** A bounded number's limits as a form shows them before anything is typed: "0.01 to 100 Hz",
 * "at least 0 s", "at most 5"; null when unbounded or not a number. */
export function allowedText(schema: ParamSchema): string | null {
  if (schema.type !== "number" && schema.type !== "integer") return null;
  const hasMin = schema.minimum !== null && schema.minimum !== undefined;
  const hasMax = schema.maximum !== null && schema.maximum !== undefined;
  if (hasMin && hasMax) return rangeText(schema);
  const unit = schema["x-unit"] ? ` ${schema["x-unit"]}` : "";
  if (hasMin) return `at least ${formatG(schema.minimum!)}${unit}`;
  if (hasMax) return `at most ${formatG(schema.maximum!)}${unit}`;
  return null;
}

/** What a refusal says was expected, in plain words, as ParamSpec.expected_text: "a number from
 * 0 to 0.6 m", "a whole number of at least 2", "one of NED, ENU", "true or false". */
export function expectedText(schema: ParamSchema): string {
  if (schema.type === "string" || schema.type === "boolean") return rangeText(schema);
  const kind = schema.type === "integer" ? "a whole number" : "a number";
  const allowed = allowedText(schema);
  if (allowed === null) return schema["x-unit"] ? `${kind} (in ${schema["x-unit"]})` : kind;
  return allowed.startsWith("at ") ? `${kind} of ${allowed}` : `${kind} from ${allowed}`;
}

export type Checked = { ok: true; value: ParamValue } | { ok: false; error: string };

/** What Python's `float()` reads: decimal digits (with single `_` between them), an exponent. */
const DECIMAL = /^[+-]?(?:\d(?:_?\d)*(?:\.(?:\d(?:_?\d)*)?)?|\.\d(?:_?\d)*)(?:[eE][+-]?\d(?:_?\d)*)?$/;
const NOT_FINITE = /^[+-]?(?:inf|infinity|nan)$/i;
const TRUE_WORDS = ["true", "1", "yes"];
const FALSE_WORDS = ["false", "0", "no"];

/** Check a form value (text from an input, or a boolean) against the schema of its values. */
export function checkParam(schema: ParamSchema, raw: string | boolean): Checked {
  const fail = (reason: string): Checked => ({
    ok: false,
    error: `${schema.title} ${reason}; expected ${expectedText(schema)}`,
  });
  if (schema.type === "boolean") {
    if (typeof raw === "boolean") return { ok: true, value: raw };
    const word = raw.trim().toLowerCase();
    if (TRUE_WORDS.includes(word)) return { ok: true, value: true };
    if (FALSE_WORDS.includes(word)) return { ok: true, value: false };
    return fail(`is ${shown(raw)}`);
  }
  if (schema.type === "string") {
    const v = String(raw);
    return (schema.enum ?? []).includes(v) ? { ok: true, value: v } : fail(`is ${shown(v)}`);
  }
  const text = String(raw).trim();
  if (text === "") return fail("is empty");
  if (NOT_FINITE.test(text)) return fail(`is ${cut(text)}`);
  if (!DECIMAL.test(text)) return fail(`is ${shown(String(raw))}, not a number`);
  const n = Number(text.replaceAll("_", ""));
  const given = cut(text);
  if (!Number.isFinite(n)) return fail(`is ${given}`);
  if (schema.type === "integer" && !Number.isInteger(n)) return fail(`is ${given}, not a whole number`);
  if (schema.minimum !== null && schema.minimum !== undefined && n < schema.minimum) return fail(`is ${given}, below the minimum`);
  if (schema.maximum !== null && schema.maximum !== undefined && n > schema.maximum) return fail(`is ${given}, above the maximum`);
  return { ok: true, value: n };
}

/** The parameters of a set, in the declared order: [name, schema of its values]. */
export function paramsOf(schema: ParamsSchema): [string, ParamSchema][] {
  return Object.entries(schema.properties);
}

/** A form's values for `given` parameter values (the schema's defaults for the others). */
export function formValues(schema: ParamsSchema, given: Record<string, unknown> = {}): FormValues {
  const out: FormValues = {};
  for (const [name, p] of paramsOf(schema)) {
    const v = name in given ? given[name] : p.default;
    out[name] = typeof v === "boolean" ? v : String(v);
  }
  return out;
}

/** Every value of a form checked against its schema (a missing one is its default), or the
 * first error. */
export function parseForm(schema: ParamsSchema, values: FormValues): { values: Record<string, ParamValue> } | { error: string } {
  const out: Record<string, ParamValue> = {};
  for (const [name, p] of paramsOf(schema)) {
    const r = checkParam(p, values[name] ?? String(p.default));
    if (!r.ok) return { error: r.error };
    out[name] = r.value;
  }
  const crossed = crossedRange(schema, out);
  return crossed ? { error: crossed.error } : { values: out };
}

/** The first range whose bounds cross (a parameter's `x-below` not below it), as the library's
 * `check_pairs` refuses it, by the fields' labels: "Shortest stride (2.5 s) must be below
 * Longest stride (0.6 s): the range they bound would hold nothing". Null when none does. */
export function crossedRange(
  schema: ParamsSchema,
  values: Record<string, ParamValue | string | boolean | undefined>,
): { lower: string; upper: string; error: string } | null {
  for (const [name, p] of paramsOf(schema)) {
    const upper = p["x-below"];
    const q = upper ? schema.properties[upper] : undefined;
    if (!upper || !q) continue;
    const lo = Number(values[name] ?? p.default);
    const hi = Number(values[upper] ?? q.default);
    if (!Number.isFinite(lo) || !Number.isFinite(hi) || lo < hi) continue;
    const unit = p["x-unit"] ? ` ${p["x-unit"]}` : "";
    const error = `${p.title} (${formatG(lo)}${unit}) must be below ${q.title} (${formatG(hi)}${unit}): the range they bound would hold nothing`;
    return { lower: name, upper, error };
  }
  return null;
}

/** Parsed values that differ from the schema's defaults (what a request needs to send). */
export function changedFromDefaults(schema: ParamsSchema, values: Record<string, ParamValue>): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  for (const [name, p] of paramsOf(schema)) {
    const v = values[name];
    if (v !== undefined && v !== p.default) out[name] = v;
  }
  return out;
}

/** Defaults of `algorithm` on `segment` (the schema's defaults, then the segment's own). */
export function defaultsFor(algorithm: AlgorithmLike, segment: string): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  for (const [name, p] of paramsOf(algorithm.params_schema)) out[name] = p.default;
  Object.assign(out, algorithm.segment_defaults[segment] ?? {});
  return out;
}
