import { useEffect, useState } from "react";
import { api, type App, type FileListing } from "../../api/client";
import { calibrateApi, type CalRecording } from "../../api/calibrate";

/**
 * Choosing the calibration recording: upload a file, or pick one under the server's data roots
 * (device recordings and the public calibration sessions alike).
 */
export function RecordingPicker({
  app,
  onLoaded,
  onError,
}: {
  app: App;
  onLoaded: (recording: CalRecording) => void;
  onError: (message: string) => void;
}) {
  const [root, setRoot] = useState(0);
  const [listing, setListing] = useState<FileListing | null>(null);
  const [chosen, setChosen] = useState<string | null>(null);
  const [busy, setBusy] = useState(false);

  const browse = (path: string) => {
    if (!app.roots.length) return;
    api.listFiles(root, path).then(
      (l) => {
        setListing(l);
        setChosen(null);
      },
      (e: Error) => onError(e.message),
    );
  };
  // eslint-disable-next-line react-hooks/exhaustive-deps
  useEffect(() => browse(""), [root]);

  const finish = (p: Promise<CalRecording>) => {
    setBusy(true);
    p.then(
      (r) => {
        setBusy(false);
        onLoaded(r);
      },
      (e: Error) => {
        setBusy(false);
        onError(e.message);
      },
    );
  };
  const open = (path: string) => finish(calibrateApi.load(root, path));

  return (
    <div className="recording-picker">
      <label>
        Upload a calibration recording{" "}
        <input
          type="file"
          aria-label="Upload calibration recording"
          disabled={busy}
          onChange={(e) => {
            const f = e.target.files?.[0];
            if (!f) return;
            if (f.size > app.upload_limit_bytes) {
              onError(`${f.name}: the file exceeds the server's upload limit of ${Math.round(app.upload_limit_bytes / 1e6)} MB`);
              return;
            }
            finish(calibrateApi.upload(f));
          }}
        />
      </label>
      {app.roots.length > 0 ? (
        <div className="browser" aria-label="Calibration data folders" role="group">
          <div className="browser-head">
            <label>
              Folder{" "}
              <select aria-label="Calibration data root" value={root} onChange={(e) => setRoot(Number(e.target.value))}>
                {app.roots.map((r) => (
                  <option key={r.index} value={r.index}>
                    {r.name}
                  </option>
                ))}
              </select>
            </label>
            <span className="path">/{listing?.path}</span>
            <button disabled={busy || chosen === null} onClick={() => chosen !== null && open(chosen)}>
              Open recording
            </button>
          </div>
          <ul role="listbox" aria-label="Calibration files" className="file-list">
            {listing?.parent !== null && listing?.parent !== undefined && (
              <li role="option" aria-selected={false} tabIndex={0} onClick={() => browse(listing.parent ?? "")} onKeyDown={(e) => e.key === "Enter" && browse(listing.parent ?? "")}>
                ..
              </li>
            )}
            {listing?.entries.map((entry) => (
              <li
                key={entry.path}
                role="option"
                tabIndex={0}
                aria-selected={chosen === entry.path}
                className={entry.kind}
                onClick={() => (entry.kind === "dir" ? browse(entry.path) : setChosen(entry.path))}
                onDoubleClick={() => entry.kind === "file" && open(entry.path)}
                onKeyDown={(e) => {
                  if (e.key !== "Enter") return;
                  if (entry.kind === "dir") browse(entry.path);
                  else open(entry.path);
                }}
              >
                {entry.name}
                {entry.kind === "dir" ? "/" : ""}
                {entry.size !== null && entry.size !== undefined && <span className="size">{(entry.size / 1024).toFixed(0)} kB</span>}
              </li>
            ))}
            {listing && listing.entries.length === 0 && <li className="empty">(empty folder)</li>}
          </ul>
        </div>
      ) : (
        <p className="hint">The server has no data folders; upload the file, or start it with --data-root DIR.</p>
      )}
      {busy && <p role="status">Reading the recording…</p>}
    </div>
  );
}
