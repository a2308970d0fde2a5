/**
 * Preferences → "Describe a new device…": the editor's state — the sample loaded and what
 * was sniffed from it, the draft (each column's role, the units, the device's names and
 * rate), the description the server wrote from the draft and what it reads, the saved
 * device — and every change to it, as a reducer. Pure: the requests are the component's.
 */

import type { Device, DeviceDraft, DraftColumn, DraftPreview, DraftUnit, Sample, SniffedColumn } from "../api/client";

export interface DeviceEditorState {
  sample: Sample | null;
  /** A binary sample's frame layout (NAME:TYPE,…) and the bytes before the first frame. */
  frame: string;
  headerBytes: number;
  /** The frame layout the sample was last sniffed with (null: as text). */
  sniffedFrame: string | null;
  draft: DeviceDraft | null;
  /** The description written from `previewFor` (the draft may have changed since). */
  preview: DraftPreview | null;
  previewFor: DeviceDraft | null;
  /** Why the draft is not a description yet (the server's message naming the column). */
  problem: string | null;
  busy: "loading" | "sniffing" | "saving" | "opening" | null;
  saved: Device | null;
  /** A failure to load, sniff or save. */
  message: string | null;
}

export type DeviceEditorAction =
  | { type: "loading" }
  | { type: "loaded"; sample: Sample; frame: string | null }
  | { type: "frameChanged"; frame: string }
  | { type: "headerBytesChanged"; bytes: number }
  | { type: "columnChanged"; position: number; change: Partial<DraftColumn> }
  | { type: "unitChanged"; index: number; change: Partial<DraftUnit> }
  | { type: "unitAdded" }
  | { type: "unitRemoved"; index: number }
  | { type: "deviceChanged"; change: Partial<Pick<DeviceDraft, "id" | "name" | "sampling_rate_hz">> }
  | { type: "previewed"; for: DeviceDraft; preview: DraftPreview }
  | { type: "previewRefused"; for: DeviceDraft; message: string }
  | { type: "saving" }
  | { type: "saved"; device: Device }
  | { type: "opening" }
  | { type: "failed"; message: string };

export const INITIAL_EDITOR: DeviceEditorState = {
  sample: null,
  frame: "",
  headerBytes: 0,
  sniffedFrame: null,
  draft: null,
  preview: null,
  previewFor: null,
  problem: null,
  busy: null,
  saved: null,
  message: null,
};

/** Unit ids the proposal or "Add unit" make up when nothing says where a unit is. */
const PLACEHOLDER_UNIT = /^(imu|left|right|unit\d+)$/;

/** A unit's id and label from its side and segment ("left_foot", "Left Foot"). */
export function unitNames(side: DraftUnit["side"], segment: string): { id: string; label: string } {
  const id = side === "center" ? segment : `${side}_${segment}`;
  const label = id
    .split("_")
    .map((w) => w.charAt(0).toUpperCase() + w.slice(1))
    .join(" ");
  return { id, label };
}

/** What a column needs once its role changes: a time column a unit; a sensor column a unit
 * (the first), a sensor, an axis and a raw unit (counts for integers). */
function withRole(column: DraftColumn, change: Partial<DraftColumn>, sniffed: SniffedColumn, draft: DeviceDraft): DraftColumn {
  const next = { ...column, ...change };
  if (change.role === "time") {
    const guess = sniffed.guess;
    return { ...next, time_unit: next.time_unit ?? guess?.time_unit ?? "s", wrap: next.wrap ?? guess?.wrap ?? null };
  }
  if (change.role === "sensor") {
    return {
      ...next,
      unit: next.unit ?? draft.units[0]?.id ?? null,
      sensor: next.sensor ?? "aux",
      axis: next.axis ?? sniffed.axis_name, // named by the server, as in its proposal
      raw_unit: next.raw_unit ?? (sniffed.dtype === "int" ? "counts" : null),
    };
  }
  return next;
}

function renameUnit(draft: DeviceDraft, from: string, to: string): DraftColumn[] {
  return draft.columns.map((c) => (c.unit === from ? { ...c, unit: to } : c));
}

function changeUnit(draft: DeviceDraft, index: number, change: Partial<DraftUnit>): DeviceDraft {
  const old = draft.units[index];
  let unit = { ...old, ...change };
  if (change.side !== undefined || change.segment !== undefined) {
    // names made from the side and segment (or the proposal's placeholders) follow them;
    // names the user typed stay
    const before = unitNames(old.side, old.segment);
    const after = unitNames(unit.side, unit.segment);
    const placeholder = PLACEHOLDER_UNIT.test(old.id);
    if (old.id === before.id || placeholder) unit = { ...unit, id: after.id };
    if (old.label === before.label || (placeholder && old.label.toLowerCase().replace(/ /g, "") === old.id)) {
      unit = { ...unit, label: after.label };
    }
    unit = { ...unit, body: null }; // placed from the side and segment again
  }
  const units = draft.units.map((u, i) => (i === index ? unit : u));
  const columns = unit.id !== old.id ? renameUnit(draft, old.id, unit.id) : draft.columns;
  return { ...draft, units, columns };
}

function addUnit(draft: DeviceDraft): DeviceDraft {
  const taken = new Set(draft.units.map((u) => u.id));
  let k = 2;
  while (taken.has(`unit${k}`)) k++;
  return { ...draft, units: [...draft.units, { id: `unit${k}`, label: `Unit ${k}`, side: "center", segment: "body" }] };
}

function removeUnit(draft: DeviceDraft, index: number): DeviceDraft {
  const gone = draft.units[index].id;
  const columns = draft.columns.map((c) => (c.unit === gone ? { ...c, role: "unused" as const, unit: null } : c));
  return { ...draft, units: draft.units.filter((_, i) => i !== index), columns };
}

/** A new draft: the description shown is no longer its own, the save is to be done again. */
function drafted(state: DeviceEditorState, draft: DeviceDraft): DeviceEditorState {
  return { ...state, draft, saved: null, message: null };
}

export function deviceEditorReducer(state: DeviceEditorState, action: DeviceEditorAction): DeviceEditorState {
  switch (action.type) {
    case "loading":
      return { ...state, busy: state.sample ? "sniffing" : "loading", message: null };
    case "loaded":
      return {
        ...INITIAL_EDITOR,
        frame: action.frame ?? state.frame,
        headerBytes: state.headerBytes,
        sample: action.sample,
        sniffedFrame: action.frame,
        draft: action.sample.draft ?? null,
      };
    case "frameChanged":
      return { ...state, frame: action.frame };
    case "headerBytesChanged":
      return { ...state, headerBytes: action.bytes };
    case "columnChanged": {
      const { draft, sample } = state;
      const sniffed = sample?.sniff?.columns.find((c) => c.position === action.position);
      if (!draft || !sniffed) return state;
      const columns = draft.columns.map((c) => (c.position === action.position ? withRole(c, action.change, sniffed, draft) : c));
      return drafted(state, { ...draft, columns });
    }
    case "unitChanged":
      return state.draft ? drafted(state, changeUnit(state.draft, action.index, action.change)) : state;
    case "unitAdded":
      return state.draft ? drafted(state, addUnit(state.draft)) : state;
    case "unitRemoved":
      return state.draft ? drafted(state, removeUnit(state.draft, action.index)) : state;
    case "deviceChanged":
      return state.draft ? drafted(state, { ...state.draft, ...action.change }) : state;
    case "previewed":
      return { ...state, preview: action.preview, previewFor: action.for, problem: action.for === state.draft ? null : state.problem };
    case "previewRefused":
      return action.for === state.draft ? { ...state, problem: action.message, previewFor: null } : state;
    case "saving":
      return { ...state, busy: "saving", message: null };
    case "saved":
      return { ...state, busy: null, saved: action.device };
    case "opening":
      return { ...state, busy: "opening" };
    case "failed":
      return { ...state, busy: null, message: action.message };
  }
}

/** Whether the description shown is the draft's own (not one of an earlier draft). */
export function previewIsCurrent(state: DeviceEditorState): boolean {
  return state.preview !== null && state.previewFor === state.draft && state.problem === null;
}
