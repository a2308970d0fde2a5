import { useRef, useState } from "react";
import { api, type Job, type ProcessingConfig } from "../api/client";

/** What happens when a processing job ends (the screens to go to are the caller's). */
export interface JobHandlers {
  onDone: () => void;
  onFailed: (message: string) => void;
  onCancelled: () => void;
  /** The server refused to start the job. */
  onNotStarted: (message: string) => void;
  /** A failure to reach the server while the job runs (the job may go on). */
  onError: (message: string) => void;
}

/**
 * One processing job at a time: started on the server, followed through its progress events,
 * cancellable — also before the server has answered with the job (the click is kept and sent
 * as soon as the job exists).
 */
export function useProcessingJob() {
  const [job, setJob] = useState<Job | null>(null);
  const stopEvents = useRef<(() => void) | null>(null);
  const cancelRequested = useRef(false);

  const start = (sessionId: string, config: ProcessingConfig, on: JobHandlers) => {
    setJob(null);
    cancelRequested.current = false;
    api.startJob(sessionId, config).then(
      (started) => {
        setJob(started);
        if (cancelRequested.current) api.cancelJob(started.id).catch((e: Error) => on.onError(e.message));
        stopEvents.current = api.jobEvents(
          started.id,
          (update) => {
            setJob(update);
            if (update.state === "done") on.onDone();
            else if (update.state === "error") on.onFailed(update.error ?? "processing failed");
            else if (update.state === "cancelled") on.onCancelled();
          },
          on.onError,
        );
      },
      (e: Error) => on.onNotStarted(e.message),
    );
  };

  const cancel = (onError: (message: string) => void) => {
    if (job) api.cancelJob(job.id).catch((e: Error) => onError(e.message));
    else cancelRequested.current = true;
  };

  /** Stop following the job and forget it. */
  const reset = () => {
    stopEvents.current?.();
    setJob(null);
  };

  return { job, start, cancel, reset };
}
