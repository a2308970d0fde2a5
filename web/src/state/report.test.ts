import { describe, expect, it } from "vitest";
import { PATIENT_FIELDS, bandsNotApplied, initialReport, reportReducer, reportRequest } from "./report";

const sets = [
  { id: "healthy_adults", name: "Healthy adults", description: "", bands: 20, curves: 0, uploaded: false, stratified_by: ["age" as const] },
  { id: "lab", name: "Lab", description: "", bands: 3, curves: 1, uploaded: false, stratified_by: [] },
];

describe("create report state", () => {
  it("chooses the first (default) normative set once listed, keeping a choice made", () => {
    const listed = reportReducer(initialReport(), { type: "listed", sets, others: [] });
    expect(listed.normative).toBe("healthy_adults");
    const chosen = reportReducer(listed, { type: "normative", id: "lab" });
    expect(reportReducer(chosen, { type: "listed", sets, others: [] }).normative).toBe("lab");
  });

  it("sends only the fields typed, trimmed, and the second session when chosen", () => {
    let s = reportReducer(initialReport(), { type: "listed", sets, others: [] });
    s = reportReducer(s, { type: "field", field: "id", value: " P-017 " });
    s = reportReducer(s, { type: "field", field: "condition", value: "OFF medication" });
    s = reportReducer(s, { type: "field", field: "name", value: "   " });
    expect(reportRequest(s, "pdf")).toEqual({
      format: "pdf",
      patient: { id: "P-017", condition: "OFF medication" },
      anonymise: false,
      normative: "healthy_adults",
      compare_session: null,
    });
    s = reportReducer(s, { type: "compare", id: "abc" });
    s = reportReducer(s, { type: "anonymise", on: true });
    expect(reportRequest(s, "html")).toMatchObject({ format: "html", compare_session: "abc", anonymise: true });
  });

  it("sends the second session's patient id only with a second session", () => {
    let s = reportReducer(initialReport(), { type: "compareId", value: " P-2 " });
    expect(reportRequest(s, "html").compare_patient).toBeUndefined();
    s = reportReducer(s, { type: "compare", id: "abc" });
    expect(reportRequest(s, "html")).toMatchObject({ compare_session: "abc", compare_patient: { id: "P-2" } });
  });

  it("an uploaded set is listed after the shipped ones, replaces its earlier upload and is chosen", () => {
    let s = reportReducer(initialReport(), { type: "listed", sets, others: [] });
    const upload = { id: "upload:own", name: "Own", description: "", bands: 1, curves: 0, uploaded: true, stratified_by: [] };
    s = reportReducer(s, { type: "uploaded", set: upload });
    s = reportReducer(s, { type: "uploaded", set: { ...upload, name: "Own v2" } });
    expect(s.sets?.map((x) => x.name)).toEqual(["Healthy adults", "Lab", "Own v2"]);
    expect(s.normative).toBe("upload:own");
  });

  it("a change to what the report holds drops the stale preview", () => {
    let s = reportReducer(initialReport(), { type: "busy", what: "preview" });
    s = reportReducer(s, { type: "previewed", html: "<html></html>", warnings: ["w"], bandsUsed: ["b"] });
    expect(s.busy).toBeNull();
    expect(s.preview).toBe("<html></html>");
    expect(s.warnings).toEqual(["w"]);
    const changed = reportReducer(s, { type: "field", field: "notes", value: "x" });
    expect([changed.preview, changed.warnings, changed.bandsUsed]).toEqual([null, [], []]);
    expect(reportReducer(s, { type: "busy", what: "pdf" }).preview).toBe("<html></html>");
  });

  it("offers every PatientInfo field, sends the age as a number", () => {
    // the library's PatientInfo fields (src/gaitscope/report/_patient.py), in its order
    expect(Object.keys(PATIENT_FIELDS)).toEqual(["id", "name", "birth_date", "age", "sex", "session_date", "condition", "clinician", "notes"]);
    let s = reportReducer(initialReport(), { type: "field", field: "age", value: " 72 " });
    s = reportReducer(s, { type: "field", field: "sex", value: "female" });
    s = reportReducer(s, { type: "field", field: "clinician", value: "Dr A. Smith" });
    expect(reportRequest(s, "html").patient).toEqual({ age: 72, sex: "female", clinician: "Dr A. Smith" });
  });

  it("says when the age-stratified bands will not be applied", () => {
    let s = reportReducer(initialReport(), { type: "listed", sets, others: [] });
    expect(bandsNotApplied(s, sets[0])).toMatch(/^Age not known/);
    expect(bandsNotApplied(s, sets[1])).toBeNull(); // no band of an age range
    s = reportReducer(s, { type: "field", field: "birth_date", value: "1954-03-02" });
    expect(bandsNotApplied(s, sets[0])).toMatch(/^Age not known/); // a birth date alone gives no age
    s = reportReducer(s, { type: "field", field: "session_date", value: "2026-11-30" });
    expect(bandsNotApplied(s, sets[0])).toBeNull();
    const bySex = { ...sets[1], stratified_by: ["sex" as const] };
    expect(bandsNotApplied(s, bySex)).toMatch(/^Sex not known/);
  });

  it("keeps the server's refusal beside its field until that field or a related date changes", () => {
    let s = reportReducer(initialReport(), { type: "busy", what: "preview" });
    s = reportReducer(s, {
      type: "refused",
      problems: [{ field: ["patient", "session_date"], message: "the session (2020-01-01) is before the birth date (2050-01-01)" }],
    });
    expect(s.busy).toBeNull();
    expect(s.refused).toEqual({ session_date: "the session (2020-01-01) is before the birth date (2050-01-01)" });
    expect(reportReducer(s, { type: "field", field: "notes", value: "x" }).refused.session_date).toBeDefined();
    expect(reportReducer(s, { type: "field", field: "birth_date", value: "1950-01-01" }).refused).toEqual({});
  });
});
