// @vitest-environment jsdom
/**
 * The cohort plots as drawn: axes labelled with the served labels and units (never a unit
 * written here), an empty plot with its labels and a word instead of a made-up 0–1 scale.
 */
import { createElement } from "react";
import { renderToStaticMarkup } from "react-dom/server";
import { describe, expect, it } from "vitest";
import type { Study, StudyRecording } from "../../api/client";
import { SpeedBoxPlot, StrideCadenceScatter } from "./CohortPlots";

const values = [
  { name: "gait_speed_m_s", label: "Walking speed", unit: "km/h", decimals: 2 },
  { name: "cadence_spm", label: "Step rate", unit: "1/min", decimals: 1 },
  { name: "stride_length_mean", label: "Stride", unit: "cm", decimals: 2 },
];

function rec(id: string, speed: number, cadence: number, stride: number): StudyRecording {
  return {
    recording: id, path: `${id}.csv`, source: id, status: "done", error: "", columns: { group: "PD" },
    values: { both: { gait_speed_m_s: speed, cadence_spm: cadence, stride_length_mean: stride } },
  };
}

const study = (recordings: StudyRecording[]): Study => ({
  name: "s", root: 0, path: "s/study.yaml", results: "/r", counts: {}, columns: ["group"], values, recordings,
});

function draw(recordings: StudyRecording[]): HTMLElement {
  const s = study(recordings);
  const root = document.createElement("div");
  root.innerHTML = renderToStaticMarkup(createElement("div", null, createElement(SpeedBoxPlot, { study: s, recordings }), createElement(StrideCadenceScatter, { study: s, recordings })));
  return root;
}

const axisNumbers = (root: HTMLElement) => [...root.querySelectorAll("g.axis > g > text, g.axis > text:not(.axis-label)")].map((t) => t.textContent);

describe("cohort plots", () => {
  it("label every axis with the served label and unit", () => {
    const root = draw([rec("a", 4.1, 101, 120), rec("b", 3.6, 96, 110)]);
    const labels = [...root.querySelectorAll(".axis-label")].map((t) => t.textContent);
    expect(labels).toEqual(["Walking speed (km/h)", "Stride (cm)", "Step rate (1/min)"]);
    expect([...root.querySelectorAll("circle.point title")].map((t) => t.textContent)).toEqual(["a: 101 1/min, 120 cm", "b: 96 1/min, 110 cm"]);
    expect(axisNumbers(root).length).toBeGreaterThan(0);
  });
  it("before any recording is done: labels and units, a word, no made-up scale", () => {
    const root = draw([]);
    const labels = [...root.querySelectorAll(".axis-label")].map((t) => t.textContent);
    expect(labels).toEqual(["Walking speed (km/h)", "Stride (cm)", "Step rate (1/min)"]);
    expect(axisNumbers(root)).toEqual([]);
    expect(root.querySelectorAll("p.hint")).toHaveLength(2);
    for (const hint of root.querySelectorAll("p.hint")) expect(hint.textContent).toBe("No recording shown is analysed yet: Run stale and pending computes them.");
  });
  it("analysed recordings without the value: says so", () => {
    const root = draw([{ ...rec("a", 1, 1, 1), values: { both: {} } }]);
    expect([...root.querySelectorAll("p.hint")].map((p) => p.textContent)).toEqual([
      "No gait speed among the recordings shown.",
      "No stride length and cadence among the recordings shown.",
    ]);
  });
});
