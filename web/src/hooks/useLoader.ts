import { useState } from "react";

/** Run a loading promise with a busy flag, reporting the result or the error message. */
export function useLoader<T>(onLoaded: (value: T) => void, onError: (message: string) => void) {
  const [busy, setBusy] = useState(false);
  const run = (p: Promise<T>) => {
    setBusy(true);
    p.then(
      (v) => {
        setBusy(false);
        onLoaded(v);
      },
      (e: Error) => {
        setBusy(false);
        onError(e.message);
      },
    );
  };
  return { busy, run };
}
