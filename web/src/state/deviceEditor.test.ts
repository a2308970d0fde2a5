import { describe, expect, it } from "vitest";
import type { DeviceDraft, Sample } from "../api/client";
import { deviceEditorReducer as reduce, INITIAL_EDITOR, previewIsCurrent, unitNames, type DeviceEditorAction } from "./deviceEditor";

const column = (position: number, name: string | null, dtype: "int" | "float" | "text", axis_name: string) => ({ position, name, ref: name ?? position, dtype, axis_name });
const draft: DeviceDraft = {
  id: "belt",
  name: "Belt",
  units: [{ id: "imu", label: "IMU", side: "center", segment: "body" }],
  columns: [
    { position: 1, role: "time", time_unit: "s", sign: 1 },
    { position: 2, role: "sensor", unit: "imu", sensor: "acc", axis: "x", sign: 1, raw_unit: "g" },
    { position: 3, role: "unused", sign: 1 },
    { position: 4, role: "unused", sign: 1 },
  ],
};
const sample = {
  sample_id: "s",
  file_name: "belt.csv",
  sniff: { columns: [column(1, "t", "float", "t"), column(2, "ax", "float", "ax"), column(3, "left_sensor/gyr_x [LSB]", "int", "left_sensor_gyr_x"), column(4, null, "float", "c4")] },
  draft,
} as unknown as Sample;

function run(...actions: DeviceEditorAction[]) {
  return actions.reduce(reduce, INITIAL_EDITOR);
}

describe("the device editor", () => {
  it("names units from their side and segment until the user names them", () => {
    expect(unitNames("left", "foot")).toEqual({ id: "left_foot", label: "Left Foot" });
    let s = run({ type: "loaded", sample, frame: null }, { type: "unitChanged", index: 0, change: { side: "left", segment: "foot" } });
    expect(s.draft!.units[0]).toMatchObject({ id: "left_foot", label: "Left Foot", body: null });
    expect(s.draft!.columns[1].unit).toBe("left_foot"); // its columns follow the new id
    s = reduce(s, { type: "unitChanged", index: 0, change: { label: "Left shoe" } });
    s = reduce(s, { type: "unitChanged", index: 0, change: { side: "right" } });
    expect(s.draft!.units[0]).toMatchObject({ id: "right_foot", label: "Left shoe" });
  });

  it("gives a column made a sensor axis a unit, a sensor, an axis and counts for integers", () => {
    const s = run({ type: "loaded", sample, frame: null }, { type: "columnChanged", position: 3, change: { role: "sensor" } });
    expect(s.draft!.columns[2]).toMatchObject({ unit: "imu", sensor: "aux", axis: "left_sensor_gyr_x", raw_unit: "counts" });
  });

  it("frees the columns of a removed unit", () => {
    let s = run({ type: "loaded", sample, frame: null }, { type: "unitAdded" });
    expect(s.draft!.units.map((u) => u.id)).toEqual(["imu", "unit2"]);
    s = reduce(s, { type: "unitRemoved", index: 0 });
    expect(s.draft!.columns[1]).toMatchObject({ role: "unused", unit: null });
  });

  it("shows a preview as current only for the draft it was made from", () => {
    const s = run({ type: "loaded", sample, frame: null });
    const preview = { yaml: "", device: {}, check: {} } as never;
    const shown = reduce(s, { type: "previewed", for: s.draft!, preview });
    expect(previewIsCurrent(shown)).toBe(true);
    const changed = reduce(shown, { type: "deviceChanged", change: { name: "Belt 2" } });
    expect(previewIsCurrent(changed)).toBe(false);
    const refused = reduce(changed, { type: "previewRefused", for: changed.draft!, message: "column 2: no" });
    expect(refused.problem).toBe("column 2: no");
    expect(previewIsCurrent(reduce(refused, { type: "previewed", for: refused.draft!, preview }))).toBe(true);
  });
});
