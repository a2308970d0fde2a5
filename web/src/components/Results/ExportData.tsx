import { useState } from "react";
import type { DataExport } from "../../api/client";
import { Dialog } from "../Dialog/Dialog";

type Precision = NonNullable<DataExport["precision"]>;

export const DATA_FORMATS: [string, string][] = [
  ["csv", "CSV"],
  ["parquet", "Parquet"],
  ["h5", "HDF5"],
  ["mat", "MAT"],
];

/** "Export data": the selected signals with units and metadata. */
export function ExportData({
  count,
  onExport,
  onCancel,
  busy,
}: {
  count: number;
  onExport: (format: string, precision: Precision | null) => void;
  onCancel: () => void;
  busy: boolean;
}) {
  const [format, setFormat] = useState("csv");
  const [precision, setPrecision] = useState<Precision | "">("");
  return (
    <Dialog
      title="Export data"
      onClose={onCancel}
      footer={
        <>
          <button onClick={onCancel}>Cancel</button>
          <button data-autofocus disabled={busy || count === 0} onClick={() => onExport(format, precision || null)}>
            Export
          </button>
        </>
      }
    >
      <p>{count} selected signal(s), with their units and the processing settings.</p>
      <label>
        Format{" "}
        <select value={format} onChange={(e) => setFormat(e.target.value)}>
          {DATA_FORMATS.map(([id, label]) => (
            <option key={id} value={id}>
              {label}
            </option>
          ))}
        </select>
      </label>
      <label>
        Numbers{" "}
        <select value={precision} onChange={(e) => setPrecision(e.target.value as Precision | "")}>
          <option value="">Default (float32 in Parquet and HDF5, float64 in CSV and MAT)</option>
          <option value="float32">float32 (7 significant digits, half the size)</option>
          <option value="float64">float64 (16 significant digits)</option>
        </select>
      </label>
      {busy && <p role="status">Writing…</p>}
    </Dialog>
  );
}
