import { describe, expect, it } from "vitest";
import type { ProcessingConfig, Session, Signal, Spikes } from "../api/client";
import { addFigure, addSignals, deleteFigure, resetLayout, setDimensions, type Layout } from "../lib/layout";
import { figureDisplay } from "../lib/plotData";
import { canShow, initialState, planRequest, recordingWarnings, reducer, type Action, type AnalysisState } from "./analysis";
import { historyStep } from "./history";
import { parseSaved, parseSavedStudy, toSaved, toSavedStudy } from "./persist";

const session = { id: "s1", device: "gaitwatch", file_name: "walk.mat" } as Session;
const spikes = [{ unit: "trunk", sensor: "mag", axes: ["x"], flagged: { x: [3] } }] as Spikes[];
const signal = (id: string, name: string): Signal => ({ id, name, group: "Orientation", unit: "deg", unit_id: id.split("/")[0], warnings: [] });
const KF = signal("right_shank/pitch/kf", "Pitch-KF-Right Shank");
const ACC = signal("right_shank/pitch/acc", "Pitch-Acc-Right Shank");
const plan: ProcessingConfig = {
  units: ["right_shank"],
  orientation: { right_shank: { kf: { alpha: 1000 } } },
  calibration_set: null,
  calibration_roots: [],
  calibration_files: {},
  spikes: [],
  frame: "NED",
  gyro_bias: "auto",
  gait: {},
};

function run(state: AnalysisState, ...actions: Action[]): AnalysisState {
  return actions.reduce(reducer, state);
}

/** A recording with spike flags, the Right Shank chosen, its lists listed, KF and Acc selected. */
function onTheLists(): AnalysisState {
  let s = run(initialState(), { type: "opened", session, spikes }, { type: "spikesReviewed", edits: [] });
  s = run(s, { type: "unitsChosen", units: ["right_shank"] }, { type: "toSignalLists" });
  s = run(s, { type: "planned", for: s.choices, plan });
  return run(s, { type: "catalogued", for: s.plan, signals: [KF, ACC] }, { type: "selected", ids: new Set([KF.id, ACC.id]) });
}

/** ... processed, with KF in the only cell of the only figure. */
function onTheFigures(): AnalysisState {
  const s = run(onTheLists(), { type: "processing", next: "figures", back: "data" }, { type: "processed", signals: [KF, ACC] });
  return run(s, { type: "layoutChanged", layout: addSignals(s.layout, 1, [0], [KF.id]) });
}

describe("the flow", () => {
  it("opens at the magnetometer review when there are spike flags, else at the units", () => {
    expect(run(initialState(), { type: "opened", session, spikes }).screen).toBe("magReview");
    expect(run(initialState(), { type: "opened", session, spikes: [] }).screen).toBe("units");
  });

  it("goes back one screen keeping everything, and to the start closing the recording", () => {
    const s = run(onTheFigures(), { type: "back" });
    expect(s.screen).toBe("data");
    expect(s.layout.figures[0].cells[0]).toEqual([KF.id]);
    expect([...s.selected]).toEqual([KF.id, ACC.id]);
    expect(run(s, { type: "back" }, { type: "back" }).screen).toBe("magReview");
    const closed = run(initialState(), { type: "opened", session, spikes: [] }, { type: "back" });
    expect(closed.screen).toBe("welcome");
    expect(closed.session).toBeNull();
  });

  it("comes back from the results to the figure structure (issue 11, B12)", () => {
    const s = run(onTheFigures(), { type: "toResults" }, { type: "back" });
    expect(s.screen).toBe("figures");
    expect(s.layout.figures[0].cells[0]).toEqual([KF.id]);
  });

  it("processing ends on its next screen, or back where it started when stopped", () => {
    const started = run(onTheLists(), { type: "processing", next: "figures", back: "data" });
    expect(started.screen).toBe("processing");
    expect(run(started, { type: "processed", signals: [KF] }).screen).toBe("figures");
    const cancelled = run(started, { type: "processingStopped", cancelled: true });
    expect(cancelled.screen).toBe("data");
    expect(cancelled.notice).toBe("Processing was cancelled.");
    // the job of an analysis closed meanwhile changes nothing
    const closed = run(started, { type: "closed" });
    expect(run(closed, { type: "processed", signals: [KF] })).toBe(closed);
    expect(run(closed, { type: "processingStopped", cancelled: true })).toBe(closed);
  });
});

describe("browser history", () => {
  it("moves to a screen only when what it shows exists", () => {
    const figures = onTheFigures();
    const lists = run(figures, { type: "navigated", screen: "data" });
    expect(lists.screen).toBe("data");
    expect(run(lists, { type: "navigated", screen: "figures" }).screen).toBe("figures"); // nothing changed
    const changed = run(lists, { type: "unitsChosen", units: ["right_shank", "trunk"] });
    expect(run(changed, { type: "navigated", screen: "figures" }).screen).toBe("data"); // must process again
    expect(run(figures, { type: "navigated", screen: "welcome" }).session).toBeNull();
    expect(canShow(run(figures, { type: "layoutChanged", layout: resetLayout() }), "results")).toBe(false);
  });

  it("is not followed during processing or the start-up", () => {
    const processing = run(onTheLists(), { type: "processing", next: "figures", back: "data" });
    expect(run(processing, { type: "navigated", screen: "units" })).toBe(processing);
    const starting = initialState(true);
    expect(run(starting, { type: "navigated", screen: "units" })).toBe(starting);
  });

  it("adds an entry going on, goes back for Back, and lets the screen after processing take its place", () => {
    const doc = "load-2";
    expect(historyStep({ screen: "data", prev: "units", doc }, "processing", doc)).toEqual({ kind: "push", entry: { screen: "processing", prev: "data", doc } });
    expect(historyStep({ screen: "processing", prev: "data", doc }, "figures", doc)).toEqual({ kind: "replace", entry: { screen: "figures", prev: "data", doc } });
    expect(historyStep({ screen: "figures", prev: "data", doc }, "data", doc)).toEqual({ kind: "back" });
    expect(historyStep({ screen: "data", prev: "units", doc }, "data", doc)).toEqual({ kind: "none" });
  });

  it("after a reload, pushes instead of going back into an entry of the earlier page load", () => {
    // the entry a reload lands on was written by the load before: the one below it is not this load's
    expect(historyStep({ screen: "units", prev: "study", doc: "load-1" }, "study", "load-2")).toEqual({
      kind: "push",
      entry: { screen: "study", prev: "units", doc: "load-2" },
    });
    expect(historyStep({ screen: "units", prev: "study" }, "study", "load-2").kind).toBe("push"); // written before the mark existed
    // from an entry this load wrote, Back goes back (into the reloaded entry: the same document)
    expect(historyStep({ screen: "study", prev: "units", doc: "load-2" }, "units", "load-2")).toEqual({ kind: "back" });
  });
});

describe("selection and figures (issue 11, B13)", () => {
  it("a signal deselected leaves the figures, and a note names it", () => {
    const s = run(onTheFigures(), { type: "back" }, { type: "selected", ids: new Set([ACC.id]) });
    expect(s.layout.figures[0].cells[0]).toEqual([]);
    expect(s.notice).toBe("No longer selected, so removed from the figures: Pitch-KF-Right Shank.");
    const quiet = run(onTheFigures(), { type: "back" }, { type: "selected", ids: new Set([KF.id]) });
    expect(quiet.notice).toBeNull(); // ACC was in no cell
    expect(quiet.layout.figures[0].cells[0]).toEqual([KF.id]);
  });

  it("a unit dropped takes its selected and placed signals with it", () => {
    const figures = onTheFigures();
    const wide: Layout = addSignals(setDimensions(figures.layout, 1, 1, 2), 1, [1], [ACC.id]);
    let s = run(figures, { type: "layoutChanged", layout: wide }, { type: "back" }, { type: "back" });
    s = run(s, { type: "unitsChosen", units: ["trunk"] }, { type: "toSignalLists" });
    expect(s.plan).toBeNull();
    s = run(s, { type: "planned", for: s.choices, plan: { ...plan, units: ["trunk"] } });
    s = run(s, { type: "catalogued", for: s.plan, signals: [signal("trunk/yaw/ekf", "Yaw-EKF-Center Trunk")] });
    expect(s.selected.size).toBe(0);
    expect(s.layout.figures[0].cells).toEqual([[], []]);
    expect(s.notice).toContain("Pitch-KF-Right Shank, Pitch-Acc-Right Shank");
  });
});

describe("the plan", () => {
  it("asks for the selected units' choices only, keeping the others for later", () => {
    const s = run(onTheLists(), { type: "calibrationFilesChosen", files: { trunk: { mag: "t.yaml" }, right_shank: {} } });
    const chosen = run(s, { type: "orientationChosen", orientation: { right_shank: { kf: { alpha: 5 } }, trunk: { ekf: {} } } });
    expect(planRequest(chosen.choices)).toEqual({ units: ["right_shank"], orientation: { right_shank: { kf: { alpha: 5 } } } });
    expect(chosen.choices.orientation.trunk).toEqual({ ekf: {} });
  });

  it("keeps only the answer to the current choices", () => {
    const s = onTheLists();
    const old = s.choices;
    const changed = run(s, { type: "orientationChosen", orientation: {} });
    expect(changed.plan).toBeNull();
    expect(run(changed, { type: "planned", for: old, plan })).toBe(changed);
    expect(run(changed, { type: "catalogued", for: plan, signals: [] })).toBe(changed);
    const refused = run(changed, { type: "planRefused", for: changed.choices, message: "right_shank: KF Alpha is -1" });
    expect(refused.catalogue).toEqual([]);
    expect(refused.listsNote).toBe("right_shank: KF Alpha is -1");
  });

  it("opens a workspace with its configuration's choices and layout", () => {
    const layout = addSignals(resetLayout(), 1, [0], [KF.id]);
    const config: ProcessingConfig = {
      ...plan,
      calibration_files: { right_shank: { acc: "a.yaml" } },
      spikes: [{ unit: "trunk", sensor: "mag", axis: "x", add: [1], remove: [] }],
    };
    const s = run(initialState(), { type: "workspaceOpened", session, config, layout });
    expect(s.choices.units).toEqual(["right_shank"]);
    expect(s.choices.calibrationFiles).toEqual({ right_shank: { acc: "a.yaml" } });
    expect(s.choices.spikeEdits).toEqual([{ unit: "trunk", sensor: "mag", axis: "x", add: [1], remove: [] }]);
    expect([...s.selected]).toEqual([KF.id]);
  });
});

describe("the plots' display (issue 11, B20)", () => {
  /** On the results, the first tab zoomed to 10-20 s and the angles wrapped. */
  function zoomed(): AnalysisState {
    return run(onTheFigures(), { type: "toResults" }, { type: "viewChanged", figure: 1, view: [10, 20] }, { type: "wrapChanged", wrap: true });
  }

  it("keeps each tab's view and the wrapping through Back to the figures and forward again", () => {
    const s = run(zoomed(), { type: "back" }, { type: "toResults" });
    expect(s.display).toEqual({ views: { 1: [10, 20] }, wrap: true });
    expect(figureDisplay(s.display, false)).toEqual({ ranges: [{ figure: 1, t0: 10, t1: 20 }], wrap_angles: true });
  });

  it("forgets them with the analysis (another recording, closed, Back to the start)", () => {
    const none = { views: {}, wrap: false };
    expect(run(zoomed(), { type: "opened", session, spikes: [] }).display).toEqual(none);
    expect(run(zoomed(), { type: "closed" }).display).toEqual(none);
    expect(run(zoomed(), { type: "back" }, { type: "back" }, { type: "back" }, { type: "back" }, { type: "back" }).display).toEqual(none);
  });

  it("drops the view of a deleted figure (a new figure may get its number back)", () => {
    const s = zoomed();
    const two = run(s, { type: "layoutChanged", layout: addFigure(s.layout) }, { type: "viewChanged", figure: 2, view: [1, 2] });
    const deleted = run(two, { type: "layoutChanged", layout: deleteFigure(two.layout, 2) });
    expect(deleted.display.views).toEqual({ 1: [10, 20] });
    expect(run(deleted, { type: "layoutChanged", layout: addFigure(deleted.layout) }).display.views[2]).toBeUndefined();
  });
});

describe("a reload (issue 11, B12)", () => {
  it("keeps the screen, the choices, the selection and the figures", () => {
    const results = run(onTheFigures(), { type: "toResults" });
    const saved = parseSaved(JSON.stringify(toSaved(results)));
    expect(saved).not.toBeNull();
    const back = run(initialState(true), { type: "restored", saved: saved!, session, spikes, signals: [KF, ACC] });
    expect(back.starting).toBe(false);
    expect(back.screen).toBe("results");
    expect(back.layout).toEqual(results.layout);
    expect([...back.selected]).toEqual([KF.id, ACC.id]);
    expect(back.choices).toEqual(results.choices);
    expect(run(back, { type: "back" }).screen).toBe("figures");
  });

  it("keeps each tab's view and the wrapping, and drops a view that is not one", () => {
    const results = run(onTheFigures(), { type: "toResults" }, { type: "viewChanged", figure: 1, view: [10, 20] }, { type: "wrapChanged", wrap: true });
    const saved = parseSaved(JSON.stringify(toSaved(results)))!;
    expect(run(initialState(true), { type: "restored", saved, session, spikes, signals: [KF, ACC] }).display).toEqual({ views: { 1: [10, 20] }, wrap: true });
    const odd = { ...toSaved(results)!, display: { views: { 1: [20, 10], 2: "x", 3: [0, 5] }, wrap: "yes" } };
    expect(parseSaved(JSON.stringify(odd))!.display).toEqual({ views: { 3: [0, 5] }, wrap: false });
    const { display: _older, ...before } = toSaved(results)!; // written before views were kept
    void _older;
    expect(parseSaved(JSON.stringify(before))!.display).toEqual({ views: {}, wrap: false });
  });

  it("falls back to a screen it can show", () => {
    const saved = toSaved(run(onTheFigures(), { type: "toResults" }))!;
    const unprocessed = run(initialState(true), { type: "restored", saved: { ...saved, processed: false }, session, spikes, signals: [] });
    expect(unprocessed.screen).toBe("magReview");
    const processing = toSaved(run(onTheLists(), { type: "processing", next: "figures", back: "data" }))!;
    expect(processing.screen).toBe("data");
  });

  it("ignores what it did not write", () => {
    expect(parseSaved(null)).toBeNull();
    expect(parseSaved("not json")).toBeNull();
    expect(parseSaved(JSON.stringify({ version: 2 }))).toBeNull();
    const saved = toSaved(onTheFigures())!;
    expect(parseSaved(JSON.stringify({ ...saved, screen: "elsewhere" }))).toBeNull();
    expect(parseSaved(JSON.stringify({ ...saved, layout: { figures: [{ rows: 9, cols: 1, cells: [] }] } }))).toBeNull();
    expect(toSaved(initialState())).toBeNull();
  });
});

describe("a study", () => {
  const study = {
    name: "demo", root: 0, path: "demo/study.yaml", results: "/r", counts: { done: 1, failed: 0, stale: 0, pending: 0 },
    columns: ["group"], values: [], recordings: [],
  };
  it("opens on its screen, filters, and stays open while a recording is analysed", () => {
    let s = reducer(initialState(), { type: "studyOpened", study });
    expect(s.screen).toBe("study");
    s = reducer(s, { type: "studyFiltered", column: "group", values: ["PD"] });
    expect(s.study?.filters).toEqual({ group: ["PD"] });
    s = reducer(s, { type: "opened", session: { id: "x" } as Session, spikes: [] });
    expect(s.screen).toBe("units");
    expect(s.study?.filters).toEqual({ group: ["PD"] });
    s = reducer(s, { type: "toStudy" });
    expect(s.screen).toBe("study");
    s = reducer(s, { type: "studyFiltered", column: "group", values: null });
    expect(s.study?.filters).toEqual({});
    s = reducer(s, { type: "studyClosed" });
    expect([s.study, s.screen]).toEqual([null, "units"]);
  });
  it("does not show the open recording's warnings on its screen", () => {
    const warned = { id: "x", messages: ["clock reset at 12 s"], warnings: [{ message: "right_shank: gyro saturated" }] } as Session;
    let s = reducer(initialState(), { type: "studyOpened", study });
    s = reducer(s, { type: "opened", session: warned, spikes: [] });
    expect(recordingWarnings(s)).toEqual(["clock reset at 12 s", "right_shank: gyro saturated"]);
    s = reducer(s, { type: "toStudy" });
    expect(s.screen).toBe("study");
    expect(recordingWarnings(s)).toEqual([]);
    s = reducer(s, { type: "studyClosed" });
    expect(recordingWarnings(s)).toEqual(["clock reset at 12 s", "right_shank: gyro saturated"]);
  });
  it("keeps the values its cohort plots show, across a refresh and a reload", () => {
    let s = reducer(initialState(), { type: "studyOpened", study });
    expect(s.study?.plots).toBeUndefined();
    s = reducer(s, { type: "studyPlotted", plot: "box", value: "cadence_spm" });
    s = reducer(s, { type: "studyPlotted", plot: "y", value: "stance_pct_mean" });
    s = reducer(s, { type: "studyRefreshed", study });
    expect(s.study?.plots).toEqual({ box: "cadence_spm", y: "stance_pct_mean" });
    const saved = parseSavedStudy(JSON.stringify(toSavedStudy(s)));
    expect(saved?.plots).toEqual({ box: "cadence_spm", y: "stance_pct_mean" });
    expect(parseSavedStudy(JSON.stringify({ ...saved, plots: { box: 3, z: "x", x: "cadence_spm" } }))?.plots).toEqual({ x: "cadence_spm" });
    expect(reducer(initialState(), { type: "studyPlotted", plot: "x", value: "cadence_spm" }).study).toBeNull();
  });
  it("is refreshed after a run with its filters kept", () => {
    let s = reducer(initialState(), { type: "studyOpened", study });
    s = reducer(s, { type: "studyFiltered", column: "status", values: ["pending"] });
    const after = { ...study, counts: { done: 3, failed: 0, stale: 0, pending: 0 } };
    s = reducer(s, { type: "studyRefreshed", study: after });
    expect(s.study?.data.counts.done).toBe(3);
    expect(s.study?.filters).toEqual({ status: ["pending"] });
    expect(reducer(initialState(), { type: "studyRefreshed", study: after }).study).toBeNull();
  });
});
