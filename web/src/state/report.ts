/**
 * "Create report": the header fields, the normative set, the second session, what the server
 * is doing and the last preview — and every change to it, as a reducer. Pure: the requests
 * are made by the dialog that dispatches here.
 */

import type { ErrorOut, NormativeSet, PatientFields, ReportRequest, ReportSession } from "../api/client";

/** The header fields the dialog offers: every field of the library's `PatientInfo` (the patient
 * sidecar's), as text. */
export type HeaderField = keyof PatientFields;

/** How the dialog offers a field. Keyed by the generated `PatientInfo` type, so a field the
 * library adds fails the type check until the dialog offers it. */
export interface FieldSpec {
  label: string;
  input: "text" | "date" | "number" | "sex" | "textarea";
  placeholder?: string;
}

export const PATIENT_FIELDS: Record<HeaderField, FieldSpec> = {
  id: { label: "Patient id", input: "text", placeholder: "P-017" },
  name: { label: "Name", input: "text", placeholder: "dropped when anonymised" },
  birth_date: { label: "Birth date", input: "date" },
  age: { label: "Age (years)", input: "number", placeholder: "or the birth date" },
  sex: { label: "Sex", input: "sex" },
  session_date: { label: "Session date", input: "date" },
  condition: { label: "Condition", input: "text", placeholder: "OFF medication" },
  clinician: { label: "Clinician", input: "text", placeholder: "dropped when anonymised" },
  notes: { label: "Notes", input: "textarea" },
};

/** The sexes `PatientInfo` takes, with their labels (checked against the generated type). */
export const SEXES: Record<NonNullable<PatientFields["sex"]>, string> = { female: "Female", male: "Male", other: "Other" };

export interface ReportState {
  fields: Record<HeaderField, string>;
  /** The server's refusal of a field ("the session (…) is before the birth date (…)"). */
  refused: Partial<Record<HeaderField, string>>;
  anonymise: boolean;
  /** The shipped normative sets (null: not listed yet) and the one chosen. */
  sets: NormativeSet[] | null;
  normative: string;
  /** The processed sessions other than this one, and the one to put beside it ("" none). */
  others: ReportSession[];
  compare: string;
  /** The second session's patient id (its comparison warns when it differs or is missing). */
  compareId: string;
  busy: "preview" | "pdf" | "html" | null;
  /** The last preview's HTML (self-contained), its warnings and the normative bands it used. */
  preview: string | null;
  warnings: string[];
  bandsUsed: string[];
}

export type ReportAction =
  | { type: "listed"; sets: NormativeSet[]; others: ReportSession[] }
  | { type: "field"; field: HeaderField; value: string }
  | { type: "refused"; problems: NonNullable<ErrorOut["problems"]> }
  | { type: "anonymise"; on: boolean }
  | { type: "normative"; id: string }
  | { type: "compare"; id: string }
  | { type: "compareId"; value: string }
  | { type: "uploaded"; set: NormativeSet }
  | { type: "busy"; what: ReportState["busy"] }
  | { type: "previewed"; html: string; warnings: string[]; bandsUsed: string[] };

export function initialReport(condition = ""): ReportState {
  return {
    fields: { ...(Object.fromEntries(Object.keys(PATIENT_FIELDS).map((f) => [f, ""])) as Record<HeaderField, string>), condition },
    refused: {},
    anonymise: false,
    sets: null,
    normative: "",
    others: [],
    compare: "",
    compareId: "",
    busy: null,
    preview: null,
    warnings: [],
    bandsUsed: [],
  };
}

/** What the report holds changed: the last preview (and what it said) no longer applies. */
function stale(state: ReportState): ReportState {
  return { ...state, preview: null, warnings: [], bandsUsed: [] };
}

export function reportReducer(state: ReportState, action: ReportAction): ReportState {
  switch (action.type) {
    case "listed":
      return { ...state, sets: action.sets, others: action.others, normative: state.normative || (action.sets[0]?.id ?? "") };
    case "field": {
      // a changed date or age may settle the refusal of another (birth date after the session)
      const dates: HeaderField[] = ["birth_date", "age", "session_date"];
      const refused = Object.fromEntries(
        Object.entries(state.refused).filter(([f]) => f !== action.field && !(dates.includes(action.field) && dates.includes(f as HeaderField))),
      );
      return { ...stale(state), fields: { ...state.fields, [action.field]: action.value }, refused };
    }
    case "refused": {
      const refused: Partial<Record<HeaderField, string>> = {};
      for (const p of action.problems) {
        const [where, field] = p.field;
        if (where === "patient" && field !== undefined && field in PATIENT_FIELDS) refused[field as HeaderField] = p.message;
      }
      return { ...state, busy: null, refused };
    }
    case "anonymise":
      return { ...stale(state), anonymise: action.on };
    case "normative":
      return { ...stale(state), normative: action.id };
    case "compare":
      return { ...stale(state), compare: action.id };
    case "compareId":
      return { ...stale(state), compareId: action.value };
    case "uploaded": {
      // a file uploaded again replaces its earlier version; the new set is chosen
      const sets = [...(state.sets ?? []).filter((s) => s.id !== action.set.id), action.set];
      return { ...stale(state), sets, normative: action.set.id };
    }
    case "busy":
      return { ...state, busy: action.what };
    case "previewed":
      return { ...state, busy: null, preview: action.html, warnings: action.warnings, bandsUsed: action.bandsUsed };
  }
}

/** The request for the server: empty fields left out (every field is optional). */
export function reportRequest(state: ReportState, format: "html" | "pdf"): ReportRequest {
  const patient: PatientFields = {};
  for (const [field, value] of Object.entries(state.fields) as [HeaderField, string][]) {
    const text = value.trim();
    if (!text) continue;
    if (field === "age") patient.age = Number(text);
    else (patient as Record<string, string>)[field] = text;
  }
  return {
    format,
    patient,
    anonymise: state.anonymise,
    normative: state.normative || null,
    compare_session: state.compare || null,
    ...(state.compare && state.compareId.trim() ? { compare_patient: { id: state.compareId.trim() } } : {}),
  };
}

/** Why some of the chosen set's bands will not be applied, from what is typed: a band of an
 * age range needs the age (or the birth and session dates), a band of one sex the sex. Null
 * when every band can be matched. */
export function bandsNotApplied(state: ReportState, set: NormativeSet | undefined): string | null {
  if (!set) return null;
  const f = state.fields;
  const out: string[] = [];
  const ageKnown = f.age.trim() !== "" || (f.birth_date !== "" && f.session_date !== "");
  if (set.stratified_by.includes("age") && !ageKnown)
    out.push("Age not known: the set's bands for an age range will not be applied (give the age, or the birth date and session date).");
  if (set.stratified_by.includes("sex") && f.sex === "") out.push("Sex not known: the set's bands for one sex will not be applied.");
  return out.length ? out.join(" ") : null;
}
