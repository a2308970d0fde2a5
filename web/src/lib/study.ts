/**
 * A study's results as the app shows them: filters by manifest columns, the cohort plots'
 * groups and box statistics (pure functions; the components draw them).
 */

import type { Study, StudyRecording } from "../api/client";

/** Per manifest column, the values kept (a column absent: every value); the recordings'
 * statuses under the key {@link STATUS_FILTER}. */
export type StudyFilters = Record<string, string[]>;

/** The filter key of the status (not a manifest column name: those are CSV headers). */
export const STATUS_FILTER = "@status";

/** The statuses in the order the app lists them. */
export const STATUSES = ["done", "stale", "failed", "pending"] as const;

/** The values a recording's both-sides summary row holds, by column. */
export function bothSides(rec: StudyRecording): Record<string, number | null | undefined> {
  return rec.values["both"] ?? {};
}

/** The summary columns a table shows: each of `always` the study knows, and each of `ifAny`
 * the study knows when a recording has a value for it (the cadence from steps whose sides are
 * unknown, `step_cadence_spm`, only beside recordings of a trunk accelerometer alone: a
 * column of its own, labelled apart from the cadence from strides, never mixed into it). */
export function shownValues(study: Study, recordings: StudyRecording[], always: string[], ifAny: string[]): string[] {
  const known = new Set(study.values.map((v) => v.name));
  const found = (v: string) => recordings.some((r) => typeof bothSides(r)[v] === "number");
  return [...always.filter((v) => known.has(v)), ...ifAny.filter((v) => known.has(v) && found(v))];
}

/** The distinct values of a manifest column, sorted. */
export function columnValues(study: Study, column: string): string[] {
  return [...new Set(study.recordings.map((r) => r.columns[column] ?? ""))].sort((a, b) => a.localeCompare(b));
}

/** What a filter looks at: the recording's status, or a manifest column's value. */
function filterValue(rec: StudyRecording, key: string): string {
  return key === STATUS_FILTER ? rec.status : (rec.columns[key] ?? "");
}

/** The recordings every filter keeps. */
export function filtered(study: Study, filters: StudyFilters): StudyRecording[] {
  return study.recordings.filter((r) => Object.entries(filters).every(([key, kept]) => kept.includes(filterValue(r, key))));
}

/** The unit of a summary column ("" when unknown). */
export function unitOf(study: Study, name: string): string {
  return study.values.find((v) => v.name === name)?.unit ?? "";
}

/** The decimals a summary column is shown with (the server's, by the library's rule). */
export function decimalsOf(study: Study, name: string): number | null {
  return study.values.find((v) => v.name === name)?.decimals ?? null;
}

/** The label of a summary column (the server's, from the gait value catalogue; the name when
 * unknown). */
export function labelOf(study: Study, name: string): string {
  return study.values.find((v) => v.name === name)?.label ?? name;
}

/** "Gait speed (m/s)": a summary column's label with its unit. */
export function labelWithUnit(study: Study, name: string): string {
  const unit = unitOf(study, name);
  return unit ? `${labelOf(study, name)} (${unit})` : labelOf(study, name);
}

/** "1.12 m/s": a value with its column's unit. */
export function valueWithUnit(study: Study, name: string, value: string): string {
  const unit = unitOf(study, name);
  return unit ? `${value} ${unit}` : value;
}

/** Five-number summary of a box plot: quartiles (linear interpolation, as numpy's default),
 * whiskers at the furthest values within 1.5 IQR, the values beyond them as outliers. */
export interface BoxStats {
  n: number;
  q1: number;
  median: number;
  q3: number;
  low: number;
  high: number;
  outliers: number[];
}

export function quantile(sorted: number[], q: number): number {
  const pos = (sorted.length - 1) * q;
  const lo = Math.floor(pos);
  const hi = Math.ceil(pos);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo);
}

export function boxStats(values: number[]): BoxStats | null {
  const v = values.filter((x) => Number.isFinite(x)).sort((a, b) => a - b);
  if (v.length === 0) return null;
  const q1 = quantile(v, 0.25);
  const q3 = quantile(v, 0.75);
  const fence = 1.5 * (q3 - q1);
  const inside = v.filter((x) => x >= q1 - fence && x <= q3 + fence);
  return {
    n: v.length,
    q1,
    median: quantile(v, 0.5),
    q3,
    low: inside[0],
    high: inside[inside.length - 1],
    outliers: v.filter((x) => x < q1 - fence || x > q3 + fence),
  };
}

/** Values of `name` grouped by the manifest columns `by` ("PD · fast"), groups sorted. */
export function groupedValues(recs: StudyRecording[], name: string, by: string[]): [string, number[]][] {
  const groups = new Map<string, number[]>();
  for (const r of recs) {
    const value = bothSides(r)[name];
    if (typeof value !== "number" || !Number.isFinite(value)) continue;
    const key = by.map((c) => r.columns[c] ?? "").join(" · ");
    groups.set(key, [...(groups.get(key) ?? []), value]);
  }
  return [...groups.entries()].sort(([a], [b]) => a.localeCompare(b));
}

/** "Nice" axis ticks covering [lo, hi]: about `count` of them, at 1, 2 or 5 × 10^k. */
export function ticks(lo: number, hi: number, count = 5): number[] {
  if (!(hi > lo)) return [lo];
  const raw = (hi - lo) / count;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= raw) ?? raw;
  const out = [];
  for (let t = Math.ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) out.push(Number(t.toFixed(10)));
  return out;
}

/** An axis range with a margin, from the values it must show. */
export function extent(values: number[], margin = 0.08): [number, number] {
  const v = values.filter((x) => Number.isFinite(x));
  if (v.length === 0) return [0, 1];
  let lo = Math.min(...v);
  let hi = Math.max(...v);
  if (hi === lo) {
    lo -= Math.abs(lo) * 0.1 || 1;
    hi += Math.abs(hi) * 0.1 || 1;
  }
  const pad = (hi - lo) * margin;
  return [lo - pad, hi + pad];
}

/** A study run's counts, "5 done · 1 failed of 6": the recordings finished well, those that
 * failed, of all those the run computes (`done` counts both). */
export function runCounts(s: { done: number; total: number; failures: number }): string {
  return `${s.done - s.failures} done · ${s.failures} failed of ${s.total}`;
}
