import type { Study, StudyRecording } from "../../api/client";
import { fixed } from "../../lib/numbers";
import { bothSides, decimalsOf, emptyNote, labelOf, tableValues, unitOf } from "../../lib/study";

/** Summary values shown per recording (both sides), when the study has them. */
export const TABLE_VALUES = ["gait_speed_m_s", "cadence_spm", "stride_length_mean", "stride_time_mean", "n_strides"];
/** Values shown when a recording has them: the steps' cadence and count (a trunk
 * accelerometer alone gives steps whose sides are unknown, no strides). */
export const STEP_VALUES = ["step_cadence_spm", "n_steps"];

/** The study's recordings (those the filters keep): status, error, manifest columns and
 * summary values with their units (those of {@link TABLE_VALUES} with values, and the
 * values the cohort plots show, `plotted`); a note says which have no value and why; a done
 * recording opens in the normal screens. */
export function StudyTable({
  study,
  recordings,
  plotted = [],
  busy,
  onOpen,
}: {
  study: Study;
  recordings: StudyRecording[];
  plotted?: string[];
  busy: boolean;
  onOpen: (rec: StudyRecording) => void;
}) {
  const { shown: values, empty } = tableValues(study, recordings, TABLE_VALUES, plotted, STEP_VALUES);
  const note = empty.length > 0 ? emptyNote(study, recordings, empty) : null;
  return (
    <div className="study-table-wrap">
      <table className="study-table" aria-label="Study recordings">
        <thead>
          <tr>
            <th>Recording</th>
            {study.columns.map((c) => (
              <th key={c}>{c}</th>
            ))}
            <th>Status</th>
            {values.map((v) => {
              const unit = unitOf(study, v);
              return (
                <th key={v} className="num">
                  {labelOf(study, v)}
                  {unit && <span className="unit"> ({unit})</span>}
                </th>
              );
            })}
            <th />
          </tr>
        </thead>
        <tbody>
          {recordings.map((r) => (
            <tr key={r.recording} className={`status-${r.status}`}>
              <td title={r.source}>{(r.path ?? r.recording).split("/").pop()}</td>
              {study.columns.map((c) => (
                <td key={c}>{r.columns[c] ?? ""}</td>
              ))}
              <td>
                <span className={`study-status ${r.status}`}>{r.status}</span>
                {r.error && <div className="study-error">{r.error}</div>}
              </td>
              {values.map((v) => (
                <td key={v} className="num">
                  {fixed(bothSides(r)[v], decimalsOf(study, v))}
                </td>
              ))}
              <td>
                <button
                  disabled={busy || r.path === null || r.status === "failed"}
                  title={r.path === null ? "The file is outside the server's data folders" : `Open ${r.path}`}
                  aria-label={`Open ${r.recording}`}
                  onClick={() => onOpen(r)}
                >
                  Open
                </button>
              </td>
            </tr>
          ))}
        </tbody>
      </table>
      {recordings.length === 0 && <p className="hint">No recording matches the filters.</p>}
      {note && (
        <p className="hint" aria-label="Values without a value">
          {note}
        </p>
      )}
    </div>
  );
}
