import { useEffect, useReducer, useRef } from "react";
import { ApiError, api, saveDownload, type Session } from "../../api/client";
import {
  PATIENT_FIELDS,
  SEXES,
  bandsNotApplied,
  initialReport,
  reportReducer,
  reportRequest,
  type HeaderField,
} from "../../state/report";
import { Dialog } from "../Dialog/Dialog";
import "./report.css";
import { counted as count } from "../../lib/words";

const FIELDS = Object.entries(PATIENT_FIELDS) as [HeaderField, (typeof PATIENT_FIELDS)[HeaderField]][];


/** "Create report": the clinical gait report of the processed session (header fields,
 * normative set, a second session beside it), previewed in the page, downloaded as PDF or HTML. */
export function CreateReport({
  session,
  onClose,
  onError,
}: {
  session: Session;
  onClose: () => void;
  onError: (message: string) => void;
}) {
  const [state, dispatch] = useReducer(reportReducer, undefined, () => initialReport());
  useEffect(() => {
    Promise.all([api.normativeSets(), api.reportSessions()]).then(
      ([sets, sessions]) => dispatch({ type: "listed", sets, others: sessions.filter((s) => s.id !== session.id) }),
      (e: Error) => onError(e.message),
    );
  }, [session.id, onError]);

  const failed = (e: Error) => {
    // a refused header field is said beside it (the dialog stays as typed); anything else in the error dialog
    const problems = e instanceof ApiError ? (e.body?.problems ?? []) : [];
    if (problems.length > 0 && problems.every((p) => p.field[0] === "patient" && p.field[1] in PATIENT_FIELDS)) {
      dispatch({ type: "refused", problems });
      return;
    }
    dispatch({ type: "busy", what: null });
    onError(e.message);
  };
  const run = (format: "html" | "pdf", what: "preview" | "pdf" | "html") => {
    dispatch({ type: "busy", what });
    const request = reportRequest(state, format);
    if (what === "preview") {
      api.reportPreview(session.id, request).then(
        (p) => dispatch({ type: "previewed", html: p.html, warnings: p.warnings, bandsUsed: p.bands_used }),
        failed,
      );
    } else {
      api.report(session.id, request).then((d) => {
        saveDownload(d);
        dispatch({ type: "busy", what: null });
      }, failed);
    }
  };
  const fileInput = useRef<HTMLInputElement>(null);
  const upload = (file: File | undefined) => {
    if (!file) return;
    api.uploadNormative(file).then((set) => dispatch({ type: "uploaded", set }), (e: Error) => onError(e.message));
    if (fileInput.current) fileInput.current.value = ""; // the same file can be chosen again
  };
  const busy = state.busy !== null || state.sets === null;
  const chosenSet = state.sets?.find((s) => s.id === state.normative);

  return (
    <Dialog
      title="Create report"
      wide="full"
      onClose={onClose}
      footer={
        <>
          <button onClick={onClose}>Close</button>
          <button disabled={busy} onClick={() => run("html", "preview")}>
            Preview
          </button>
          <button disabled={busy} onClick={() => run("html", "html")}>
            Download HTML
          </button>
          <button data-autofocus disabled={busy} onClick={() => run("pdf", "pdf")}>
            Download PDF
          </button>
        </>
      }
    >
      <div className="create-report">
        <form className="report-fields" onSubmit={(e) => e.preventDefault()}>
          <p>
            Gait report of <strong>{session.file_name}</strong>: the gait analysis&apos;s numbers against the
            normative bands, with data quality and methods.
          </p>
          {FIELDS.map(([field, spec]) => {
            const set = (value: string) => dispatch({ type: "field", field, value });
            const refused = state.refused[field];
            const describedBy = refused ? `report-field-${field}-refused` : undefined;
            const common = { value: state.fields[field], "aria-invalid": refused ? true : undefined, "aria-describedby": describedBy };
            return (
              <div key={field} className="report-field">
                <label>
                {spec.label}
                {spec.input === "textarea" ? (
                  <textarea {...common} rows={3} onChange={(e) => set(e.target.value)} />
                ) : spec.input === "sex" ? (
                  <select {...common} onChange={(e) => set(e.target.value)}>
                    <option value="">not given</option>
                    {Object.entries(SEXES).map(([value, text]) => (
                      <option key={value} value={value}>
                        {text}
                      </option>
                    ))}
                  </select>
                ) : (
                  <input
                    {...common}
                    type={spec.input}
                    {...(spec.input === "number" ? { step: "any" } : {})}
                    placeholder={spec.placeholder}
                    onChange={(e) => set(e.target.value)}
                  />
                )}
                </label>
                {refused && (
                  <span className="field-error" role="alert" id={describedBy}>
                    {refused}
                  </span>
                )}
              </div>
            );
          })}
          <label className="inline">
            <input
              type="checkbox"
              checked={state.anonymise}
              onChange={(e) => dispatch({ type: "anonymise", on: e.target.checked })}
            />{" "}
            Anonymise (drop the name, shift every date)
          </label>
          <label>
            Normative set
            <select value={state.normative} onChange={(e) => dispatch({ type: "normative", id: e.target.value })}>
              {(state.sets ?? []).map((s) => (
                <option key={s.id} value={s.id} title={s.description}>
                  {s.name}
                </option>
              ))}
            </select>
          </label>
          {bandsNotApplied(state, chosenSet) && (
            <p className="hint bands-not-applied" role="note">
              {bandsNotApplied(state, chosenSet)}
            </p>
          )}
          {chosenSet && (
            <p className="hint" title={chosenSet.description}>
              {count(chosenSet.bands, "parameter band")}, {count(chosenSet.curves, "curve band")}, each with its
              source (listed in the report){chosenSet.uploaded ? "; your file, offered until GaitScope is closed" : ""}.
            </p>
          )}
          <div className="report-own-norms">
            <button type="button" onClick={() => fileInput.current?.click()}>
              Use your own normative file…
            </button>
            <input
              ref={fileInput}
              type="file"
              accept=".yaml,.yml"
              aria-label="Normative file (YAML)"
              hidden
              onChange={(e) => upload(e.target.files?.[0])}
            />
          </div>
          <label>
            Compare with
            <select value={state.compare} onChange={(e) => dispatch({ type: "compare", id: e.target.value })}>
              <option value="">No second session</option>
              {state.others.map((s) => (
                <option key={s.id} value={s.id}>
                  {s.file_name} ({s.device})
                </option>
              ))}
            </select>
          </label>
          {state.others.length === 0 && <p className="hint">Load and process another recording to compare sessions.</p>}
          {state.compare && (
            <label>
              Second session&apos;s patient id
              <input
                type="text"
                value={state.compareId}
                placeholder="the same id as above"
                onChange={(e) => dispatch({ type: "compareId", value: e.target.value })}
              />
            </label>
          )}
          {state.preview !== null && (
            <p className="hint">
              {state.bandsUsed.length === 0
                ? "No normative band matched this patient (the report says why)."
                : `${count(state.bandsUsed.length, "normative band")} used (listed in the report).`}
            </p>
          )}
          {state.busy && <p role="status">{state.busy === "preview" ? "Building the preview…" : "Writing the report…"}</p>}
        </form>
        <div className="report-preview">
          {state.warnings.length > 0 && (
            <div className="report-warnings" role="alert" aria-label="Report warnings">
              <strong>Warnings</strong>
              <ul>
                {state.warnings.map((w) => (
                  <li key={w}>{w}</li>
                ))}
              </ul>
            </div>
          )}
          {state.preview === null ? (
            <p className="hint">Preview shows the HTML report here, as it will be downloaded.</p>
          ) : (
            <iframe title="Report preview" sandbox="" srcDoc={state.preview} />
          )}
        </div>
      </div>
    </Dialog>
  );
}
