import { describe, expect, it } from "vitest";
import cases from "../../../tests/gait/options_cases.json";
import type { GaitAlgorithm, GaitCycle, GaitTable } from "../api/client";
import {
  band,
  columnLabel,
  cyclePairs,
  eventMarks,
  lineDecimals,
  marksIn,
  meanSd,
  sentence,
  signed,
  sortRows,
  warningsAbout,
} from "./gait";
import { fromDraft, optionTabs, toDraft, toggle, type OptionsDraft } from "./gaitOptions";

const table = (rows: Record<string, unknown>[]): GaitTable => ({ columns: [], rows, metadata: {} });

describe("event marks", () => {
  it("keep the used initial and final contacts per side, in time order", () => {
    const events = table([
      { unit: "right_shank", side: "right", kind: "initial_contact", time_s: 2.0, used: true },
      { unit: "trunk", side: "left", kind: "initial_contact", time_s: 1.5, used: false },
      { unit: "left_shank", side: "left", kind: "final_contact", time_s: 1.0, used: true },
      { unit: "left_shank", side: "left", kind: "mid_swing", time_s: 1.2, used: true },
    ]);
    const marks = eventMarks(events);
    expect(marks).toEqual([
      { time: 1.0, side: "left", kind: "final_contact" },
      { time: 2.0, side: "right", kind: "initial_contact" },
    ]);
    expect(marksIn(marks, 1.5, 3)).toEqual([marks[1]]);
    expect(marksIn(marks, 0, 1)).toEqual([marks[0]]);
  });
});

describe("summary", () => {
  it("show a mean with as many decimals as its SD, and signed percentages", () => {
    expect(meanSd({ n: 3, mean: 1.1, sd: 0.01, cv_pct: 0.9 }, "s")).toBe("1.100 ± 0.010");
    expect(meanSd({ n: 2, mean: 1.2, sd: null, cv_pct: null }, "s")).toBe("1.200");
    expect(meanSd(null, "s")).toBe("—");
    // a small spread keeps two significant digits, and the mean as many decimals
    expect(meanSd({ n: 9, mean: 1.0294, sd: 0.0272, cv_pct: 2.6 }, "deg")).toBe("1.029 ± 0.027");
    expect(meanSd({ n: 9, mean: 0.8986, sd: 0.02, cv_pct: 2.2 }, "m")).toBe("0.899 ± 0.020");
    expect(meanSd({ n: 9, mean: 51.7, sd: 3.1, cv_pct: 6 }, "deg")).toBe("51.7 ± 3.1");
    expect(signed(-0.04)).toBe("0.0");
    expect(signed(2.71)).toBe("+2.7");
    expect(signed(-1.25)).toBe("-1.3");
    expect(signed(null)).toBe("—");
    expect(sentence("no walking bout found")).toBe("No walking bout found");
  });

  it("line up a parameter's sides with the same decimals, keeping every SD's first digit", () => {
    const line = (sds: (number | null)[], unit: string) => ({
      parameter: "p",
      label: "P",
      unit,
      left: { n: 9, mean: 0.8986, sd: sds[0], cv_pct: 1 },
      right: { n: 9, mean: 0.8958, sd: sds[1], cv_pct: 1 },
      both: { n: 18, mean: 0.8972, sd: sds[2], cv_pct: 1 },
      symmetry_index_pct: 0,
      symmetry_ratio: 1,
    });
    // 0.020, 0.0059, 0.015 m: three decimals on every side (0.0059 alone would take four)
    const length = line([0.02, 0.0059, 0.015], "m");
    expect(lineDecimals(length)).toBe(3);
    expect(meanSd(length.right, "m", lineDecimals(length))).toBe("0.896 ± 0.006");
    // 0.38 and 3.5 deg: one decimal, the small SD still shows a digit
    expect(lineDecimals(line([0.38, 3.5, 2.4], "deg"))).toBe(1);
    // 0.001 and 0.1 m are two decades apart: the coarse side gives one decimal up
    expect(lineDecimals(line([0.001, 0.1, null], "m"))).toBe(3);
  });

  it("find the warnings that name a parameter by its label, as whole words", () => {
    const warnings = [
      "Right Foot: 1 stride with a stride length outside 0.05–3 m (not possible in walking) is not reported",
      "right foot IMU dead: events from pressure only",
    ];
    expect(warningsAbout("Stride length", warnings)).toEqual([warnings[0]]);
    expect(warningsAbout("Stride", warnings)).toEqual([warnings[0]]);
    expect(warningsAbout("Stride time", warnings)).toEqual([]);
    expect(warningsAbout("Length", warnings)).toEqual([warnings[0]]);
    expect(warningsAbout("Gait speed (m/s)", ["Gait speed (m/s) implausible"])).toHaveLength(1);
  });
});

describe("stride table", () => {
  it("sorts numbers and text, missing values last both ways", () => {
    const rows = [{ v: 2, s: "b" }, { v: null, s: "a" }, { v: 1, s: "c" }];
    expect(sortRows(rows, "v", "ascending").map((r) => r.v)).toEqual([1, 2, null]);
    expect(sortRows(rows, "v", "descending").map((r) => r.v)).toEqual([2, 1, null]);
    expect(sortRows(rows, "s", "descending").map((r) => r.s)).toEqual(["c", "b", "a"]);
  });
  it("labels columns with their unit", () => {
    expect(columnLabel("start_s", "s")).toBe("Start (s)");
    expect(columnLabel("peak_rate_dps", "deg/s")).toBe("Peak rate (deg/s)");
    expect(columnLabel("n_strides", "")).toBe("Strides");
    expect(columnLabel("n_steps", "")).toBe("Steps");
    expect(columnLabel("n_left", "")).toBe("Left strides");
    expect(columnLabel("direction", "")).toBe("Direction");
  });
});

describe("cycles", () => {
  it("pairs the sides of each quantity and makes the SD band", () => {
    const cycle = (id: string, side: string): GaitCycle =>
      ({ id: `gait/${id}_cycle`, cycle: id, name: "", label: "Knee flexion", side, unit: "deg", n: 2, percent: [], mean: [], sd: [], curves: null, algorithm: "", params: {} }) as GaitCycle;
    const pairs = cyclePairs([cycle("left/knee_flexion", "left"), cycle("right/knee_flexion", "right"), cycle("right/shank_pitch", "right")]);
    expect(pairs.map((p) => [p.quantity, !!p.left, !!p.right])).toEqual([
      ["knee_flexion", true, true],
      ["shank_pitch", false, true],
    ]);
    expect(band([1, 2, null], [0.5, null, 1], 1)).toEqual([1.5, 2, null]);
  });
});

// The algorithms the shared cases copy from the registry, as the server serves them.
const algorithms = cases.algorithms.map(
  (a) =>
    ({
      ...a,
      label: a.name,
      params_schema: {
        type: "object",
        additionalProperties: false,
        properties: a.name === "walking_bouts" ? { min_bout_strides: { type: "integer", title: "Shortest bout", default: 3, minimum: 1, maximum: 100 } } : {},
      },
      requires: [],
      optional: [],
      outputs: [],
      help: "",
      references: [],
      priority: 0,
      multi_unit: false,
      source: "gaitscope",
    }) as GaitAlgorithm,
);
const tabs = optionTabs(algorithms, cases.segments);

function running(draft: OptionsDraft): string[] {
  const out: string[] = [];
  for (const tab of tabs) for (const [name, entry] of Object.entries(draft[tab.key])) if (entry.on) out.push(`${tab.key}:${name}`);
  return out.sort();
}

describe("gait options", () => {
  it("has a tab per analysed segment's detectors and per family", () => {
    expect(tabs.map((t) => t.label)).toEqual(["Shank events", "Trunk events", "Turns", "Walking bouts", "Parameters"]);
  });
  for (const c of cases.cases) {
    it(`runs what GaitConfig.resolve runs for ${JSON.stringify(c.config)}`, () => {
      const draft = toDraft(c.config, tabs);
      expect(running(draft)).toEqual([...c.runs].sort());
      // what the dialog writes back stands for the same algorithms
      const written = fromDraft(draft, tabs, c.config);
      if (!("config" in written)) throw new Error(written.error);
      expect(running(toDraft(written.config, tabs))).toEqual([...c.runs].sort());
    });
  }
  it("writes switched-off defaults under disabled, and checks the parameters", () => {
    const tab = tabs.find((t) => t.key === "parameters")!;
    const off = toggle(toDraft({}, tabs), tab, "arm_swing", false);
    const written = fromDraft(off, tabs, { orientation: "kf" });
    expect(written).toMatchObject({ config: { disabled: ["arm_swing"], orientation: "kf" } });
    const bouts = tabs.find((t) => t.key === "bouts")!;
    const bad = toDraft({}, tabs);
    bad[bouts.key].walking_bouts.values.min_bout_strides = "0";
    expect(fromDraft(bad, tabs, {})).toEqual({
      error: "Walking bouts, walking_bouts: Shortest bout is 0, below the minimum; expected a whole number from 1 to 100",
      tab: "bouts",
    });
  });
});
