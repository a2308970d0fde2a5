import { useState } from "react";
import { Dialog } from "../Dialog/Dialog";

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
  onExport: (format: string) => void;
  onCancel: () => void;
  busy: boolean;
}) {
  const [format, setFormat] = useState("csv");
  return (
    <Dialog
      title="Export data"
      onClose={onCancel}
      footer={
        <>
          <button onClick={onCancel}>Cancel</button>
          <button data-autofocus disabled={busy || count === 0} onClick={() => onExport(format)}>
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
      {busy && <p role="status">Writing…</p>}
    </Dialog>
  );
}
