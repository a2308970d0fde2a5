import { describe, expect, it } from "vitest";
import paramCases from "../../../tests/core/param_cases.json";
import { allowedText, changedFromDefaults, checkParam, crossedRange, defaultsFor, formatG, formValues, parseForm, type AlgorithmLike, type ParamSchema, type ParamsSchema } from "./params";
import { applyEdit, spikeEdit, toggleFlag } from "./spikes";
import { byGroup, orderIds, type SignalLike } from "./signals";

/** Each shared spec's schema, as the server serves it (pytest checks it is `spec.json_schema()`). */
const schemas = Object.fromEntries(Object.entries(paramCases.specs).map(([k, v]) => [k, v.schema as ParamSchema]));
const alpha = schemas.alpha;

describe("checkParam on the served schema, the cases the library's ParamSpec.check runs too", () => {
  it.each(paramCases.cases.map((c) => [c.spec, c.input, c] as const))("%s %j", (name, input, c) => {
    const schema = schemas[name];
    const expected = "ok" in c ? { ok: true, value: c.ok } : { ok: false, error: `${schema.title} ${c.error}` };
    expect(checkParam(schema, input)).toEqual(expected);
  });
  it("takes a checkbox's boolean as it is", () => {
    expect(checkParam(schemas.on, false)).toEqual({ ok: true, value: false });
  });
});

describe("the limits a form shows before anything is typed", () => {
  it("states both bounds as the refusal does, one bound in words, none when unbounded", () => {
    expect(allowedText(schemas.cutoff)).toBe("1e-05 to 1.23457e+08 Hz");
    expect(allowedText({ ...schemas.span, maximum: null })).toBe("at least 0.0001 s");
    expect(allowedText({ ...schemas.frames, minimum: undefined })).toBe("at most 512 samples");
    expect(allowedText(schemas.open)).toBeNull();
    expect(allowedText(schemas.mode)).toBeNull();
    expect(allowedText(schemas.on)).toBeNull();
  });
});

describe("a form's values from the schema", () => {
  const set: ParamsSchema = { type: "object", additionalProperties: false, properties: { cutoff: schemas.cutoff, on: schemas.on, frame: schemas.mode } };
  it("starts from the defaults, as text (a checkbox as a boolean), in the declared order", () => {
    expect(formValues(set)).toEqual({ cutoff: "1", on: true, frame: "NED" });
    expect(Object.keys(formValues(set, { frame: "ENU" }))).toEqual(["cutoff", "on", "frame"]);
  });
  it("parses every field or names the first refused one", () => {
    expect(parseForm(set, { cutoff: "2.5", frame: "ENU" })).toEqual({ values: { cutoff: 2.5, on: true, frame: "ENU" } });
    expect(parseForm(set, { cutoff: "0", frame: "enu" })).toEqual({ error: "Cut-off is 0, below the minimum; expected a number from 1e-05 to 1.23457e+08 Hz" });
  });
  it("sends only what differs from the defaults", () => {
    expect(changedFromDefaults(set, { cutoff: 1, on: false, frame: "NED" })).toEqual({ on: false });
  });
});

describe("formatG, Python's f'{x:g}'", () => {
  it.each([
    [1e-9, "1e-09"],
    [1e12, "1e+12"],
    [0, "0"],
    [1000000, "1e+06"],
    [999999, "999999"],
    [123456789, "1.23457e+08"],
    [0.0001, "0.0001"],
    [0.00001, "1e-05"],
    [-180, "-180"],
    [0.001, "0.001"],
    [2.5, "2.5"],
    [1 / 3, "0.333333"],
    [9999995, "1e+07"],
  ])("%s → %s", (x, text) => expect(formatG(x)).toBe(text));
});

const kf: AlgorithmLike = {
  params_schema: { type: "object", additionalProperties: false, properties: { alpha, beta: { ...alpha, title: "KF Beta", default: 0.001 } } },
  segment_defaults: { trunk: { alpha: 100, beta: 0.01 } },
};

describe("defaults", () => {
  it("uses the segment's defaults over the schema's", () => {
    expect(defaultsFor(kf, "shank")).toEqual({ alpha: 1000, beta: 0.001 });
    expect(defaultsFor(kf, "trunk")).toEqual({ alpha: 100, beta: 0.01 });
  });
});

describe("spike review", () => {
  it("turns the reviewed flags into add and remove lists", () => {
    let flags = new Set([5, 9, 20]);
    flags = toggleFlag(flags, 9); // unflag
    flags = toggleFlag(flags, 3); // flag
    expect(spikeEdit("trunk", "mag", "x", [5, 9, 20], flags)).toEqual({ unit: "trunk", sensor: "mag", axis: "x", add: [3], remove: [9] });
    expect(spikeEdit("trunk", "mag", "x", [5], new Set([5]))).toBeNull();
    expect([...applyEdit([5, 9, 20], { unit: "trunk", sensor: "mag", axis: "x", add: [3], remove: [9] })].sort((a, b) => a - b)).toEqual([3, 5, 20]);
  });
});

describe("signal groups", () => {
  const cat: SignalLike[] = [
    { id: "o1", group: "Orientation" },
    { id: "r1", group: "Raw data" },
    { id: "c1", group: "Calibrated" },
    { id: "r2", group: "Raw data" },
  ];
  it("orders Raw, Calibrated, Orientation", () => {
    expect(orderIds(["o1", "c1", "r2", "r1", "zz"], cat)).toEqual(["r1", "r2", "c1", "o1"]);
    expect(byGroup(cat).Calibrated.map((s) => s.id)).toEqual(["c1"]);
  });
});

describe("a range's two bounds (x-below, the library's check_pairs)", () => {
  const bouts: ParamsSchema = {
    type: "object",
    additionalProperties: false,
    properties: {
      min_stride_s: { type: "number", title: "Shortest stride", default: 0.5, minimum: 0.1, "x-unit": "s", "x-below": "max_stride_s" },
      max_stride_s: { type: "number", title: "Longest stride", default: 3, minimum: 0.1, "x-unit": "s" },
    },
  };
  it("refuses crossed bounds by the fields' labels, as the library words it", () => {
    const values = { min_stride_s: "2.5", max_stride_s: "0.6" };
    const error = "Shortest stride (2.5 s) must be below Longest stride (0.6 s): the range they bound would hold nothing";
    expect(parseForm(bouts, values)).toEqual({ error });
    expect(crossedRange(bouts, { min_stride_s: 2.5 })).toBeNull(); // below the default 3 s
    expect(crossedRange(bouts, { min_stride_s: 3 })).toMatchObject({ lower: "min_stride_s", upper: "max_stride_s" });
    expect(parseForm(bouts, { min_stride_s: "0.4", max_stride_s: "0.6" })).toEqual({ values: { min_stride_s: 0.4, max_stride_s: 0.6 } });
  });
});
