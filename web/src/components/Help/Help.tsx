import { Dialog } from "../Dialog/Dialog";

export const SHORTCUTS: [string, string][] = [
  ["Ctrl+O", "Load data"],
  ["Ctrl+S", "Save figure as"],
  ["Ctrl+E", "Export data"],
  ["Ctrl+Shift+S", "Save workspace"],
  ["Ctrl+Shift+O", "Open workspace"],
  ["F1", "Help"],
  ["Drag / wheel", "Zoom the time axis (all plots of the tab follow)"],
  ["Shift+wheel, ← →", "Pan"],
  ["Double click, 0", "Reset zoom"],
];

export function Help({ version, onClose }: { version: string; onClose: () => void }) {
  return (
    <Dialog title="Help" onClose={onClose} footer={<button data-autofocus onClick={onClose}>Close</button>}>
      <p>
        GaitScope {version}: load a recording, review the magnetometer, choose body units and signals, tune calibration and
        orientation, arrange figures and explore the plots. The legend of each plot reads every signal at the cursor.
      </p>
      <table className="shortcuts">
        <tbody>
          {SHORTCUTS.map(([k, what]) => (
            <tr key={k}>
              <th scope="row">
                <kbd>{k}</kbd>
              </th>
              <td>{what}</td>
            </tr>
          ))}
        </tbody>
      </table>
    </Dialog>
  );
}

/** The calibration screens arrive with the next issue; until then the menu items say so. */
export function CalibratePlaceholder({ sensor, onClose }: { sensor: string; onClose: () => void }) {
  return (
    <Dialog title={`Calibrate ${sensor}`} onClose={onClose} footer={<button data-autofocus onClick={onClose}>OK</button>}>
      <p>
        The {sensor} calibration screen is not part of this version yet (it comes with the calibration issue). Meanwhile
        use <code>gaitscope calibrate</code> on the command line; the sets it writes appear under Calibrated › Options.
      </p>
    </Dialog>
  );
}
