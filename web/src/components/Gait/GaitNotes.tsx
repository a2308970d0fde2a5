import type { GaitSummary } from "../../api/client";
import { sentence } from "../../lib/gait";

/** What could not be measured, in plain sentences: no events at all (naming the units), the
 * strides not measured, and the analysis' own warnings (steps found without their sides say
 * what came of them there). */
export function GaitNotes({ summary }: { summary: GaitSummary }) {
  const notes: string[] = [];
  if (summary.n_strides === 0) {
    if (!summary.units.some((u) => u.events > 0)) {
      const units = summary.units.map((u) => u.label).join(", ");
      notes.push(`No gait events could be found for these units: ${units || "none processed"}.`);
    }
  } else if (summary.n_measured === 0) {
    notes.push(`None of the ${summary.n_strides} strides is measured, so there is nothing to summarise; the stride table gives each one's reason.`);
  } else if (summary.n_measured < summary.n_strides) {
    const n = summary.n_strides - summary.n_measured;
    notes.push(`${n} of ${summary.n_strides} strides are not measured; the stride table gives each one's reason.`);
  }
  notes.push(...summary.warnings.map(sentence));
  if (notes.length === 0) return null;
  return (
    <section className="gait-notes" role="region" aria-label="Gait notes">
      <ul>
        {notes.map((n) => (
          <li key={n}>{n}</li>
        ))}
      </ul>
    </section>
  );
}
