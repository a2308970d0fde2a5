/**
 * What a page reload keeps: the session's id, the choices, the selection, the figures (with
 * each tab's view and the angle wrapping) and the screen, in the tab's sessionStorage (the
 * server holds the recording and its result).
 */

import { parseLayout } from "../lib/layout";
import { DEFAULT_DISPLAY, type PlotDisplay, type Range } from "../lib/plotData";
import type { CohortChoice, StudyFilters } from "../lib/study";
import { isProcessed, type AnalysisState, type Choices, type Saved } from "./analysis";
import { SCREENS, type Screen } from "./flow";

export const STORAGE_KEY = "gaitscope.analysis";

/** The state to keep, or null when no recording is loaded. */
export function toSaved(state: AnalysisState): Saved | null {
  if (!state.session) return null;
  const screen: Screen = state.screen === "processing" ? (state.job?.back ?? "data") : state.screen;
  return {
    version: 1,
    sessionId: state.session.id,
    screen,
    choices: state.choices,
    processed: isProcessed(state),
    selected: [...state.selected],
    layout: state.layout,
    figure: state.figure,
    display: state.display,
    warningsOpen: state.warningsOpen,
  };
}

function isRecord(x: unknown): x is Record<string, unknown> {
  return typeof x === "object" && x !== null && !Array.isArray(x);
}

function isChoices(x: unknown): x is Choices {
  return (
    isRecord(x) &&
    Array.isArray(x.units) &&
    x.units.every((u) => typeof u === "string") &&
    isRecord(x.orientation) &&
    isRecord(x.calibrationFiles) &&
    Array.isArray(x.spikeEdits)
  );
}

function isRange(x: unknown): x is Range {
  return Array.isArray(x) && x.length === 2 && x.every(Number.isFinite) && x[0] < x[1];
}

/** The tabs' views and the wrapping read back; what is not a view is dropped (the whole recording). */
function parseDisplay(x: unknown): PlotDisplay {
  if (!isRecord(x)) return DEFAULT_DISPLAY;
  const views = isRecord(x.views)
    ? Object.fromEntries(Object.entries(x.views).filter((e): e is [string, Range] => /^\d+$/.test(e[0]) && isRange(e[1])))
    : {};
  return { views, wrap: x.wrap === true };
}

/** The kept state read back; null when there is none or it is not one this app wrote. */
export function parseSaved(text: string | null): Saved | null {
  if (!text) return null;
  try {
    const x: unknown = JSON.parse(text);
    if (!isRecord(x) || x.version !== 1 || typeof x.sessionId !== "string") return null;
    if (!SCREENS.includes(x.screen as Screen) || !isChoices(x.choices)) return null;
    if (!Array.isArray(x.selected) || !x.selected.every((s) => typeof s === "string")) return null;
    const layout = parseLayout(x.layout);
    const figure = typeof x.figure === "number" ? x.figure : (layout.figures[0]?.number ?? 1);
    return {
      version: 1,
      sessionId: x.sessionId,
      screen: x.screen as Screen,
      choices: { ...x.choices, gait: isRecord(x.choices.gait) ? x.choices.gait : {} },
      processed: x.processed === true,
      selected: x.selected,
      layout,
      figure,
      display: parseDisplay(x.display),
      warningsOpen: x.warningsOpen !== false,
    };
  } catch {
    return null; // not JSON, or a layout that does not validate
  }
}

/** Read, write and forget one kept item (sessionStorage may be unavailable: then nothing is kept). */
function stored<T>(key: string, parse: (text: string | null) => T | null) {
  return {
    read(): T | null {
      try {
        return parse(window.sessionStorage.getItem(key));
      } catch {
        return null;
      }
    },
    write(value: T | null): void {
      try {
        if (value) window.sessionStorage.setItem(key, JSON.stringify(value));
        else window.sessionStorage.removeItem(key);
      } catch {
        /* storage full or disabled: a reload starts afresh */
      }
    },
  };
}

/** The kept analysis. */
export const savedState = stored(STORAGE_KEY, parseSaved);

export const STUDY_STORAGE_KEY = "gaitscope.study";

/** What a reload keeps of the open study: which file (the server plans it again, so its
 * statuses are current), its filters, and whether the study screen was shown. */
export interface SavedStudy {
  version: 1;
  root: number;
  path: string;
  filters: StudyFilters;
  shown: boolean;
  /** The values the cohort plots show, when chosen. */
  plots?: Partial<CohortChoice>;
}

/** The study to keep, or null when none is open. */
export function toSavedStudy(state: AnalysisState): SavedStudy | null {
  if (!state.study) return null;
  const { data, filters, plots } = state.study;
  return { version: 1, root: data.root, path: data.path, filters, shown: state.screen === "study", ...(plots ? { plots } : {}) };
}

/** The kept study read back; null when there is none or it is not one this app wrote. */
export function parseSavedStudy(text: string | null): SavedStudy | null {
  if (!text) return null;
  try {
    const x: unknown = JSON.parse(text);
    if (!isRecord(x) || x.version !== 1 || typeof x.root !== "number" || typeof x.path !== "string") return null;
    const filters = isRecord(x.filters)
      ? Object.fromEntries(
          Object.entries(x.filters).filter((e): e is [string, string[]] => Array.isArray(e[1]) && e[1].every((v) => typeof v === "string")),
        )
      : {};
    const plots = isRecord(x.plots)
      ? Object.fromEntries(Object.entries(x.plots).filter((e): e is [keyof CohortChoice, string] => ["box", "x", "y"].includes(e[0]) && typeof e[1] === "string"))
      : undefined;
    return { version: 1, root: x.root, path: x.path, filters, shown: x.shown === true, ...(plots ? { plots } : {}) };
  } catch {
    return null;
  }
}

/** The kept study. */
export const savedStudy = stored(STUDY_STORAGE_KEY, parseSavedStudy);
