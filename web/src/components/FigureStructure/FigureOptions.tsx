import { useState } from "react";
import { checkDimensions, LayoutError } from "../../lib/layout";
import { Dialog } from "../Dialog/Dialog";

/** "Figure options": rows and columns (1–3) with the 2014 GUI's error messages. */
export function FigureOptions({
  rows,
  cols,
  onAccept,
  onCancel,
}: {
  rows: number;
  cols: number;
  onAccept: (rows: number, cols: number) => void;
  onCancel: () => void;
}) {
  const [r, setR] = useState(String(rows));
  const [c, setC] = useState(String(cols));
  const [error, setError] = useState<string | null>(null);
  const accept = () => {
    try {
      const [nr, nc] = checkDimensions(r, c);
      onAccept(nr, nc);
    } catch (e) {
      if (e instanceof LayoutError) setError(e.message);
      else throw e;
    }
  };
  return (
    <Dialog
      title="Figure options"
      onClose={onCancel}
      footer={
        <>
          <button onClick={onCancel}>Cancel</button>
          <button onClick={accept}>OK</button>
        </>
      }
    >
      <form
        className="figure-options"
        onSubmit={(e) => {
          e.preventDefault();
          accept();
        }}
      >
        <label>
          Rows <input data-autofocus type="text" inputMode="numeric" value={r} onChange={(e) => setR(e.target.value)} />
        </label>
        <label>
          Columns <input type="text" inputMode="numeric" value={c} onChange={(e) => setC(e.target.value)} />
        </label>
        <small className="help">1 to 3 rows and 1 to 3 columns.</small>
        {error && (
          <p role="alert" className="field-error">
            {error}
          </p>
        )}
        <button type="submit" hidden />
      </form>
    </Dialog>
  );
}
