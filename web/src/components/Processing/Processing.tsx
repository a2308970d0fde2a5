import type { Job } from "../../api/client";

/** Processing: the pipeline's progress (fraction and stage, pushed by the server) and Cancel. */
export function Processing({ job, onCancel }: { job: Job | null; onCancel: () => void }) {
  const fraction = job?.fraction ?? 0;
  const percent = Math.round(fraction * 100);
  return (
    <section className="screen processing" aria-labelledby="proc-title">
      <h2 id="proc-title">Processing</h2>
      <div
        role="progressbar"
        aria-label="Processing progress"
        aria-valuemin={0}
        aria-valuemax={100}
        aria-valuenow={percent}
        aria-valuetext={`${percent}% ${job?.stage ?? "Starting"}`}
        className="progress"
      >
        <div className="progress-fill" style={{ width: `${percent}%` }} />
      </div>
      <p role="status" className="stage">
        {percent}% — {job?.stage ?? "Starting"}
      </p>
      <div className="screen-footer">
        <button onClick={onCancel} disabled={job !== null && job.state !== "running"}>
          Cancel
        </button>
      </div>
    </section>
  );
}
