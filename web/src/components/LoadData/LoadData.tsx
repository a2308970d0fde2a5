import { useState } from "react";
import { api, type App, type Session } from "../../api/client";
import { Dialog } from "../Dialog/Dialog";
import { useLoader } from "../../hooks/useLoader";
import { FileBrowser, UploadInput } from "../FileBrowser/FileBrowser";

interface LoadDataProps {
  app: App;
  onLoaded: (session: Session) => void;
  onError: (message: string) => void;
  onCancel: () => void;
}

/** "Load data": from the hard drive (upload, or a file under the server's data roots). */
export function LoadData({ app, onLoaded, onError, onCancel }: LoadDataProps) {
  const [source, setSource] = useState<"drive" | "device">("drive");
  const [chosen, setChosen] = useState<{ root: number; path: string } | null>(null);
  const { busy, run } = useLoader(onLoaded, onError);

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
            onClick={() => chosen !== null && run(api.loadFile(chosen.root, chosen.path))}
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
        <UploadInput app={app} text="Upload a file from this computer" name="Upload file" busy={busy} onFile={(f) => run(api.upload(f))} onError={onError} />
      </section>
      {app.roots.length > 0 ? (
        <FileBrowser
          app={app}
          names={{ group: "Data folders", root: "Data root", list: "Files" }}
          busy={busy}
          onChoose={(root, path) => setChosen(path === null ? null : { root, path })}
          onOpen={(root, path) => run(api.loadFile(root, path))}
          onError={onError}
        />
      ) : (
        <p className="hint">The server has no data folders; start it with --data-root DIR to browse files.</p>
      )}
      {busy && <p role="status">Reading the recording…</p>}
    </Dialog>
  );
}
