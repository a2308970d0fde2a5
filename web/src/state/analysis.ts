/**
 * The state of one analysis — the loaded recording, the user's choices, the signal lists,
 * the processed signals, the figure layout and the screen shown — and every change to it, as
 * a reducer. Pure: the requests to the server are made by the hooks that dispatch here.
 */

import type { ConfigRequest, ProcessingConfig, Session, Signal, Spikes, Study } from "../api/client";
import type { CalibrationFiles } from "../components/CalibrationOptions/CalibrationOptions";
import type { OrientationChoice } from "../components/OrientationOptions/OrientationOptions";
import { isEmpty, keepKnown, resetLayout, signalIds, type Layout } from "../lib/layout";
import { DEFAULT_DISPLAY, type PlotDisplay, type Range } from "../lib/plotData";
import type { SpikeEdit } from "../lib/spikes";
import type { CohortChoice, StudyFilters } from "../lib/study";
import { firstScreen, isRecordingScreen, previousScreen, type Screen } from "./flow";

/** What the user chose before processing. */
export interface Choices {
  /** Units of "Select the unit", in the device's order. */
  units: string[];
  /** Per unit: algorithm → parameters, as accepted in the orientation options; units left
   * out get the device's defaults (the server writes them out in the plan). */
  orientation: OrientationChoice;
  /** Per unit: sensor → calibration file chosen instead of the set's. */
  calibrationFiles: CalibrationFiles;
  /** The magnetometer review's edits of the automatic spike flags. */
  spikeEdits: SpikeEdit[];
  /** The gait options (the configuration's `gait` section; empty: the registry's defaults). */
  gait: GaitChoice;
}

/** A gait configuration as the gait options dialog writes it (`gaitscope.gait.GaitConfig`). */
export type GaitChoice = Record<string, unknown>;

export interface AnalysisState {
  /** True until the start-up (a reload's session, the command line's file) is settled. */
  starting: boolean;
  screen: Screen;
  session: Session | null;
  spikes: Spikes[];
  choices: Choices;
  /** The configuration the server resolved `choices` to (null while asked, or refused). */
  plan: ProcessingConfig | null;
  /** The signal lists before processing (null while they are being listed). */
  catalogue: Signal[] | null;
  /** Why the lists are short or empty (a refused plan, no pipeline). */
  listsNote: string | null;
  selected: ReadonlySet<string>;
  /** The processed signals, and the choices they were processed with. */
  signals: Signal[];
  processedWith: Choices | null;
  /** Where the running processing job leads when it is done, and when it stops. */
  job: { next: Screen; back: Screen } | null;
  layout: Layout;
  /** The figure (tab) shown in the results. */
  figure: number;
  /** Each tab's visible range and the angle wrapping (a saved figure is drawn the same). */
  display: PlotDisplay;
  /** A passing message in the status bar. */
  notice: string | null;
  /** Whether the recording's warnings are shown (else a "Warnings (n)" button). */
  warningsOpen: boolean;
  /** Whether the results' time plots mark the gait events. */
  gaitEvents: boolean;
  /** The study open (File › Open study) and its filters; kept while its recordings are
   * analysed, so that the study screen can be shown again. */
  study: { data: Study; filters: StudyFilters; plots?: Partial<CohortChoice> } | null;
}

/** What a reload keeps (sessionStorage): the server still holds the session itself. */
export interface Saved {
  version: 1;
  sessionId: string;
  screen: Screen;
  choices: Choices;
  /** Whether the server's result was processed with these choices. */
  processed: boolean;
  selected: string[];
  layout: Layout;
  figure: number;
  display: PlotDisplay;
  warningsOpen: boolean;
}

export type Action =
  | { type: "started"; study?: AnalysisState["study"]; showStudy?: boolean }
  | { type: "opened"; session: Session; spikes: Spikes[] }
  | { type: "workspaceOpened"; session: Session; config: ProcessingConfig; layout: Layout }
  | { type: "restored"; saved: Saved; session: Session; spikes: Spikes[]; signals: Signal[]; study?: AnalysisState["study"] }
  | { type: "closed" }
  | { type: "spikesReviewed"; edits: SpikeEdit[] }
  | { type: "unitsChosen"; units: string[] }
  | { type: "toSignalLists" }
  | { type: "orientationChosen"; orientation: OrientationChoice }
  | { type: "calibrationFilesChosen"; files: CalibrationFiles }
  | { type: "planned"; for: Choices; plan: ProcessingConfig }
  | { type: "planRefused"; for: Choices; message: string }
  | { type: "catalogued"; for: ProcessingConfig | null; signals: Signal[]; note?: string }
  | { type: "selected"; ids: ReadonlySet<string> }
  | { type: "processing"; next: Screen; back: Screen }
  | { type: "processed"; signals: Signal[] }
  | { type: "processingStopped"; cancelled: boolean }
  | { type: "layoutChanged"; layout: Layout }
  | { type: "toResults" }
  | { type: "toGait" }
  | { type: "gaitChosen"; gait: GaitChoice }
  | { type: "gaitEventsShown"; shown: boolean }
  | { type: "figureShown"; figure: number }
  | { type: "viewChanged"; figure: number; view: Range | null }
  | { type: "wrapChanged"; wrap: boolean }
  | { type: "back" }
  | { type: "navigated"; screen: Screen }
  | { type: "notice"; message: string | null }
  | { type: "warningsShown"; open: boolean }
  | { type: "studyOpened"; study: Study }
  | { type: "studyFiltered"; column: string; values: string[] | null }
  /** A cohort plot shows another value (`plot`: the box plot's, the scatter's x or y). */
  | { type: "studyPlotted"; plot: keyof CohortChoice; value: string }
  | { type: "studyRefreshed"; study: Study }
  | { type: "toStudy" }
  | { type: "studyClosed" };

export const NO_CHOICES: Choices = { units: [], orientation: {}, calibrationFiles: {}, spikeEdits: [], gait: {} };

export function initialState(starting = false): AnalysisState {
  return {
    starting,
    screen: "welcome",
    session: null,
    spikes: [],
    choices: NO_CHOICES,
    plan: null,
    catalogue: null,
    listsNote: null,
    selected: new Set(),
    signals: [],
    processedWith: null,
    job: null,
    layout: resetLayout(),
    figure: 1,
    display: DEFAULT_DISPLAY,
    notice: null,
    warningsOpen: true,
    gaitEvents: false,
    study: null,
  };
}

/** A fresh analysis that keeps the open study. */
function fresh(state: AnalysisState): AnalysisState {
  return { ...initialState(), study: state.study };
}

/** The study's filters with `column` set to `values` (null: every value). */
function filter(study: NonNullable<AnalysisState["study"]>, column: string, values: string[] | null) {
  const filters = { ...study.filters };
  if (values === null) delete filters[column];
  else filters[column] = values;
  return { ...study, filters };
}

/** The configuration asked of the server: the choices of the selected units only (choices
 * of a unit deselected for now are kept, in case it comes back). */
export function planRequest(choices: Choices): ConfigRequest {
  const { units } = choices;
  const orientation = Object.fromEntries(units.filter((u) => u in choices.orientation).map((u) => [u, choices.orientation[u]]));
  const out: ConfigRequest = { units, orientation };
  const files = units.filter((u) => Object.keys(choices.calibrationFiles[u] ?? {}).length > 0);
  if (files.length) out.calibration_files = Object.fromEntries(files.map((u) => [u, choices.calibrationFiles[u]]));
  const spikes = choices.spikeEdits.filter((e) => units.includes(e.unit));
  if (spikes.length) out.spikes = spikes;
  if (Object.keys(choices.gait).length) out.gait = choices.gait;
  return out;
}

/** The choices a resolved configuration (a workspace's) stands for. */
export function choicesOf(config: ProcessingConfig): Choices {
  return {
    units: config.units ?? [],
    orientation: (config.orientation ?? {}) as OrientationChoice,
    calibrationFiles: config.calibration_files ?? {},
    spikeEdits: (config.spikes ?? []).map((e) => ({ ...e, add: e.add ?? [], remove: e.remove ?? [] })),
    gait: config.gait ?? {},
  };
}

/** The open recording's warnings (from its reader, or from opening its workspace), on the
 * recording's screens; none on the others (a study's screen has its recordings' errors). */
export function recordingWarnings(state: AnalysisState): string[] {
  const { session } = state;
  if (!session || !isRecordingScreen(state.screen)) return [];
  return [...session.messages, ...session.warnings.map((w) => w.message)];
}

/** Whether the processed signals are those of the current choices. */
export function isProcessed(state: AnalysisState): boolean {
  return state.processedWith === state.choices && state.signals.length > 0;
}

/** Whether `screen` can be shown now (browser Back and Forward, a reload). */
export function canShow(state: AnalysisState, screen: Screen): boolean {
  switch (screen) {
    case "welcome":
      return true;
    case "magReview":
      return state.session !== null && state.spikes.length > 0;
    case "units":
      return state.session !== null;
    case "data":
      return state.session !== null && state.choices.units.length > 0;
    case "processing":
      return false;
    case "figures":
      return isProcessed(state);
    case "results":
      return isProcessed(state) && !isEmpty(state.layout);
    case "gait":
      return isProcessed(state);
    case "study":
      return state.study !== null;
  }
}

/** New choices: the plan and the lists made for the old ones are dropped. */
function choose(state: AnalysisState, choices: Partial<Choices>): AnalysisState {
  return { ...state, choices: { ...state.choices, ...choices }, plan: null, catalogue: null, listsNote: null };
}

/** A new selection; signals no longer selected leave the figures, with a note naming them. */
function select(state: AnalysisState, selected: ReadonlySet<string>): AnalysisState {
  const dropped = signalIds(state.layout).filter((id) => !selected.has(id));
  if (dropped.length === 0) return { ...state, selected };
  const names = new Map([...state.signals, ...(state.catalogue ?? [])].map((s) => [s.id, s.name]));
  return {
    ...state,
    selected,
    layout: keepKnown(state.layout, selected),
    notice: `No longer selected, so removed from the figures: ${dropped.map((id) => names.get(id) ?? id).join(", ")}.`,
  };
}

/** The views of the figures `layout` still has (a deleted figure's number may come back). */
function viewsOf(display: PlotDisplay, layout: Layout): PlotDisplay {
  const numbers = new Set(layout.figures.map((f) => String(f.number)));
  const kept = Object.entries(display.views).filter(([n]) => numbers.has(n));
  if (kept.length === Object.keys(display.views).length) return display;
  return { ...display, views: Object.fromEntries(kept) };
}

function only(ids: Iterable<string>, known: ReadonlySet<string>): Set<string> {
  return new Set([...ids].filter((id) => known.has(id)));
}

function restore(state: AnalysisState, action: Extract<Action, { type: "restored" }>): AnalysisState {
  const { saved, session, spikes, signals } = action;
  const choices = saved.choices;
  const restored: AnalysisState = {
    ...initialState(),
    session,
    spikes,
    choices,
    signals,
    processedWith: saved.processed && signals.length > 0 ? choices : null,
    selected: new Set(saved.selected),
    layout: saved.layout,
    figure: saved.figure,
    display: saved.display,
    warningsOpen: saved.warningsOpen,
    notice: state.notice,
    study: action.study ?? null,
  };
  const screen = canShow(restored, saved.screen) ? saved.screen : firstScreen(spikes.length > 0);
  return { ...restored, screen };
}

export function reducer(state: AnalysisState, action: Action): AnalysisState {
  switch (action.type) {
    case "started": {
      const study = action.study ?? null;
      return { ...state, starting: false, study, screen: study && action.showStudy ? "study" : state.screen };
    }
    case "opened":
      return { ...fresh(state), session: action.session, spikes: action.spikes, screen: firstScreen(action.spikes.length > 0) };
    case "workspaceOpened":
      return {
        ...fresh(state),
        session: action.session,
        choices: choicesOf(action.config),
        layout: action.layout,
        figure: action.layout.figures[0]?.number ?? 1,
        selected: new Set(signalIds(action.layout)),
      };
    case "restored":
      return restore(state, action);
    case "closed":
      return { ...fresh(state), notice: state.notice };
    case "spikesReviewed":
      return { ...choose(state, { spikeEdits: action.edits }), screen: "units" };
    case "unitsChosen":
      return choose(state, { units: action.units });
    case "toSignalLists":
      return { ...state, screen: "data" };
    case "orientationChosen":
      return choose(state, { orientation: action.orientation });
    case "calibrationFilesChosen":
      return choose(state, { calibrationFiles: action.files });
    case "planned":
      return action.for === state.choices ? { ...state, plan: action.plan, catalogue: null } : state;
    case "planRefused":
      return action.for === state.choices ? { ...state, plan: null, catalogue: [], listsNote: action.message } : state;
    case "catalogued": {
      if (action.for !== state.plan) return state;
      const listed = { ...state, catalogue: action.signals, listsNote: action.note ?? null };
      return select(listed, only(state.selected, new Set(action.signals.map((s) => s.id))));
    }
    case "selected":
      return select(state, action.ids);
    case "processing":
      return { ...state, screen: "processing", job: { next: action.next, back: action.back } };
    case "processed": {
      if (state.job === null) return state; // the analysis was closed meanwhile
      const known = new Set(action.signals.map((s) => s.id));
      return {
        ...state,
        signals: action.signals,
        processedWith: state.choices,
        layout: keepKnown(state.layout, known),
        selected: only(state.selected, known),
        screen: state.job?.next ?? "figures",
        job: null,
      };
    }
    case "processingStopped":
      if (state.job === null) return state;
      return {
        ...state,
        screen: state.job?.back ?? "data",
        job: null,
        notice: action.cancelled ? "Processing was cancelled." : state.notice,
      };
    case "layoutChanged":
      return { ...state, layout: action.layout, display: viewsOf(state.display, action.layout) };
    case "toResults":
      return { ...state, screen: "results", figure: state.layout.figures[0]?.number ?? 1 };
    case "toGait":
      return { ...state, screen: "gait" };
    case "gaitChosen":
      return choose(state, { gait: action.gait });
    case "gaitEventsShown":
      return { ...state, gaitEvents: action.shown };
    case "figureShown":
      return { ...state, figure: action.figure };
    case "viewChanged":
      return { ...state, display: { ...state.display, views: { ...state.display.views, [action.figure]: action.view } } };
    case "wrapChanged":
      return { ...state, display: { ...state.display, wrap: action.wrap } };
    case "back": {
      const prev = previousScreen(state.screen, state.spikes.length > 0);
      return prev === "welcome" ? fresh(state) : { ...state, screen: prev };
    }
    case "navigated":
      if (state.starting || action.screen === state.screen || state.screen === "processing") return state;
      if (action.screen === "welcome") return fresh(state);
      return canShow(state, action.screen) ? { ...state, screen: action.screen } : state;
    case "notice":
      return { ...state, notice: action.message };
    case "warningsShown":
      return { ...state, warningsOpen: action.open };
    case "studyOpened":
      return { ...state, study: { data: action.study, filters: {} }, screen: "study" };
    case "studyRefreshed":
      return state.study ? { ...state, study: { ...state.study, data: action.study } } : state;
    case "studyFiltered":
      return state.study ? { ...state, study: filter(state.study, action.column, action.values) } : state;
    case "studyPlotted":
      return state.study ? { ...state, study: { ...state.study, plots: { ...state.study.plots, [action.plot]: action.value } } } : state;
    case "toStudy":
      return state.study && state.screen !== "processing" ? { ...state, screen: "study" } : state;
    case "studyClosed":
      return { ...state, study: null, screen: state.screen === "study" ? (state.session ? firstScreen(state.spikes.length > 0) : "welcome") : state.screen };
  }
}
