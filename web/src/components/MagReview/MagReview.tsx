import { useMemo, useState } from "react";
import type { Session, Spikes } from "../../api/client";
import type { Range } from "../../lib/plotData";
import { applyEdit, spikeEdit, toggleFlag, type SpikeEdit } from "../../lib/spikes";
import { TimePlot } from "../Plot/TimePlot";
import { WizardFooter } from "../Wizard/WizardFooter";

interface MagReviewProps {
  session: Session;
  spikes: Spikes[];
  edits: SpikeEdit[];
  onApply: (edits: SpikeEdit[]) => void;
  onBack: () => void;
  onError: (message: string) => void;
}

/** Magnetometer review: X, Y, Z with the flagged spikes marked; click a sample to (un)flag it. */
export function MagReview({ session, spikes, edits, onApply, onBack, onError }: MagReviewProps) {
  const [flags, setFlags] = useState<Record<string, Set<number>>>(() => {
    const out: Record<string, Set<number>> = {};
    for (const s of spikes)
      for (const axis of s.axes) {
        const edit = edits.find((e) => e.unit === s.unit && e.sensor === s.sensor && e.axis === axis);
        out[`${s.unit}/${s.sensor}/${axis}`] = applyEdit(s.flagged[axis] ?? [], edit);
      }
    return out;
  });
  const [view, setView] = useState<Range | null>(null);
  const full: Range = useMemo(() => [0, Math.max(session.duration_s - 1 / session.fs, 1e-3)], [session]);
  const apply = () => {
    const out: SpikeEdit[] = [];
    for (const s of spikes)
      for (const axis of s.axes) {
        const e = spikeEdit(s.unit, s.sensor, axis, s.flagged[axis] ?? [], flags[`${s.unit}/${s.sensor}/${axis}`]);
        if (e) out.push(e);
      }
    onApply(out);
  };
  return (
    <section className="screen" aria-labelledby="mag-title">
      <h2 id="mag-title">Magnetometer review</h2>
      <p className="hint">
        Red dots mark the samples flagged automatically as spikes; they are left out of the calibration and replaced by
        their neighbours. Click a sample to flag or unflag it; drag or use the wheel to zoom, double-click to reset.
      </p>
      {spikes.map((s) =>
        s.axes.map((axis) => {
          const key = `${s.unit}/${s.sensor}/${axis}`;
          const set = flags[key];
          return (
            <div key={key} className="mag-axis">
              <h3>
                {axis.toUpperCase()} axis{" "}
                <span className={set.size > 0 ? "flag-count" : "flag-count none"} aria-label={`${axis.toUpperCase()} flagged samples`}>
                  {set.size} flagged
                </span>
              </h3>
              <TimePlot
                sessionId={session.id}
                ids={[`${s.unit}/${s.sensor}/${axis}/raw`]}
                view={view}
                onView={setView}
                fullRange={full}
                syncKey="mag-review"
                height={170}
                label={`Magnetometer ${axis.toUpperCase()}`}
                markers={{ flagged: set, onToggle: (i) => setFlags((f) => ({ ...f, [key]: toggleFlag(f[key], i) })) }}
                onError={onError}
              />
            </div>
          );
        }),
      )}
      <WizardFooter onBack={onBack} onNext={apply} nextLabel="Apply" />
    </section>
  );
}
