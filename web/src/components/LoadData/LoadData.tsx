import { useEffect, useState } from "react";
import { api, type App, type FileListing, type Session } from "../../api/client";
import { Dialog } from "../Dialog/Dialog";

interface LoadDataProps {
  app: App;
  onLoaded: (session: Session) => void;
  onError: (message: string) => void;
  onCancel: () => void;
}

/** "Load data": from the hard drive (upload, or a file under the server's data roots). */
export function LoadData({ app, onLoaded, onError, onCancel }: LoadDataProps) {
  const [source, setSource] = useState<"drive" | "device">("drive");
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

  const finish = (p: Promise<Session>) => {
    setBusy(true);
    p.then(
      (s) => {
        setBusy(false);
        onLoaded(s);
      },
      (e: Error) => {
        setBusy(false);
        onError(e.message);
      },
    );
  };

  return (
    <Dialog
      title="Load data"
      onClose={onCancel}
      wide
      footer={
        <>
          <button onClick={onCancel}>Cancel</button>
          <button
            data-autofocus
            disabled={busy || chosen === null || source !== "drive"}
            onClick={() => chosen !== null && finish(api.loadFile(root, chosen))}
          >
            Load
          </button>
        </>
      }
    >
      <div role="radiogroup" aria-label="Data source" className="choices">
        <label>
          <input type="radio" name="source" checked={source === "drive"} onChange={() => setSource("drive")} />
          Load data from hard drive
        </label>
        <label title="Downloading from the logger is not available yet: copy the file from the card and load it from the hard drive">
          <input type="radio" name="source" disabled checked={source === "device"} onChange={() => setSource("device")} />
          Load data from device
        </label>
      </div>
      <section className="load-upload">
        <label>
          Upload a file from this computer{" "}
          <input
            type="file"
            aria-label="Upload file"
            disabled={busy}
            onChange={(e) => {
              const f = e.target.files?.[0];
              if (f) {
                if (f.size > app.upload_limit_bytes) {
                  onError(`${f.name}: the file exceeds the server's upload limit of ${Math.round(app.upload_limit_bytes / 1e6)} MB`);
                  return;
                }
                finish(api.upload(f));
              }
            }}
          />
        </label>
      </section>
      {app.roots.length > 0 ? (
        <section className="browser" aria-label="Data folders">
          <div className="browser-head">
            <label>
              Folder{" "}
              <select aria-label="Data root" value={root} onChange={(e) => setRoot(Number(e.target.value))}>
                {app.roots.map((r) => (
                  <option key={r.index} value={r.index}>
                    {r.name}
                  </option>
                ))}
              </select>
            </label>
            <span className="path">/{listing?.path}</span>
          </div>
          <ul role="listbox" aria-label="Files" className="file-list">
            {listing?.parent !== null && listing?.parent !== undefined && (
              <li role="option" aria-selected={false} tabIndex={0} onDoubleClick={() => browse(listing.parent ?? "")} onKeyDown={(e) => e.key === "Enter" && browse(listing.parent ?? "")} onClick={() => browse(listing.parent ?? "")}>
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
                onDoubleClick={() => entry.kind === "file" && finish(api.loadFile(root, entry.path))}
                onKeyDown={(e) => {
                  if (e.key !== "Enter") return;
                  if (entry.kind === "dir") browse(entry.path);
                  else finish(api.loadFile(root, entry.path));
                }}
              >
                {entry.name}
                {entry.kind === "dir" ? "/" : ""}
                {entry.size !== null && entry.size !== undefined && <span className="size">{(entry.size / 1024).toFixed(0)} kB</span>}
              </li>
            ))}
            {listing && listing.entries.length === 0 && <li className="empty">(empty folder)</li>}
          </ul>
        </section>
      ) : (
        <p className="hint">The server has no data folders; start it with --data-root DIR to browse files.</p>
      )}
      {busy && <p role="status">Reading the recording…</p>}
    </Dialog>
  );
}
