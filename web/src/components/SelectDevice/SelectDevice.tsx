import { useState } from "react";
import type { Device } from "../../api/client";
import { ConfirmDialog, Dialog } from "../Dialog/Dialog";

/** "Select device": exactly one of the known devices is checked; Accept switches (after a
 * warning when data are loaded). */
export function SelectDevice({
  devices,
  current,
  hasData,
  onAccept,
  onCancel,
}: {
  devices: Device[];
  current: string;
  hasData: boolean;
  onAccept: (device: string) => void;
  onCancel: () => void;
}) {
  const [chosen, setChosen] = useState(current);
  const [confirm, setConfirm] = useState(false);
  return (
    <Dialog
      title="Select device"
      onClose={onCancel}
      footer={
        <>
          <button onClick={onCancel}>Cancel</button>
          <button
            data-autofocus
            onClick={() => {
              if (chosen === current) onCancel();
              else if (hasData) setConfirm(true);
              else onAccept(chosen);
            }}
          >
            Accept
          </button>
        </>
      }
    >
      <div role="radiogroup" aria-label="Devices" className="choices">
        {devices.map((d) => (
          <label key={d.id}>
            <input type="radio" name="device" checked={chosen === d.id} onChange={() => setChosen(d.id)} />
            {d.name}
            <small className="help"> {d.source === "built-in" ? d.description : `${d.description} (${d.source})`}</small>
          </label>
        ))}
      </div>
      {confirm && (
        <ConfirmDialog
          title="Switch device"
          message="The loaded data and figures will be lost. Switch device?"
          onYes={() => onAccept(chosen)}
          onNo={() => setConfirm(false)}
        />
      )}
    </Dialog>
  );
}
