import { useMemo, useState } from "react";
import { api, saveDownload, type Download, type GaitSummary, type Session } from "../../api/client";
import { cyclePairs } from "../../lib/gait";
import { fixed } from "../../lib/numbers";
import type { GaitConfigJson } from "../../lib/gaitOptions";
import { CycleChart } from "./CycleChart";
import { GaitNotes } from "./GaitNotes";
import { GaitOptions } from "./GaitOptions";
import { GaitSummaryTable } from "./GaitSummaryTable";
import { GaitTableView } from "./GaitTableView";
import { StrideTable } from "./StrideTable";
import { useGaitResult } from "./useGaitResult";
import "./gait.css";

/** The bouts table's columns that count or measure strides: left out of bouts of steps. */
const STRIDE_BOUT_COLUMNS = ["n_strides", "n_left", "n_right", "n_turning", "gait_speed_m_s", "distance_m"];

/** Why the stride table cannot be exported (no stride was measured). */
const NO_STRIDES = "No measured strides to export";

const FORMATS = [
  ["csv", "CSV"],
  ["parquet", "Parquet"],
  ["h5", "HDF5"],
  ["mat", "MAT (MATLAB)"],
] as const;

function unitLabel(summary: GaitSummary, unit: string): string {
  return summary.units.find((u) => u.unit === unit)?.label ?? unit;
}

/** "left: Shank gyroscope events (Left Shank)" from "shank_gyro@left_shank". */
function sourceText(summary: GaitSummary, labels: Map<string, string>, source: string): string {
  const [algorithm, unit] = source.split("@");
  return `${labels.get(algorithm) ?? algorithm} (${unitLabel(summary, unit)})`;
}

/**
 * The Gait screen: notes on what could not be measured, the recording's values, the summary
 * per side, the cycle curves, the stride table, bouts, turns and episodes; the gait options
 * and the exports. Everything is shown from the gait result as the server gives it.
 */
export function Gait({
  session,
  version,
  onBack,
  onOptions,
  onError,
}: {
  session: Session;
  /** Changes when the analysis was run again. */
  version: unknown;
  onBack: () => void;
  /** New gait options: analyse again with them. */
  onOptions: (config: GaitConfigJson) => void;
  onError: (message: string) => void;
}) {
  const { data, error } = useGaitResult(session.id, version);
  const [options, setOptions] = useState(false);
  /** The options last accepted and the result they were meant to replace: while that result is
   * still shown (the server refused them), the dialog opens with them, not the result's. */
  const [tried, setTried] = useState<{ config: GaitConfigJson; instead: unknown } | null>(null);
  const [format, setFormat] = useState("csv");
  const [busy, setBusy] = useState(false);
  const pairs = useMemo(() => (data ? cyclePairs(data.cycles) : []), [data]);
  const labels = useMemo(() => new Map((data?.algorithms ?? []).map((a) => [a.name, a.label])), [data]);
  // nothing to export without a stride (a lower-back accelerometer alone gives steps, whose
  // sides are unknown): the button says why rather than offering an empty file
  const noStrides = data !== null && data.summary.n_strides === 0;
  const unitLabels = useMemo(() => new Map((data?.summary.units ?? []).map((u) => [u.unit, u.label])), [data]);

  const download = (request: () => Promise<Download>) => {
    setBusy(true);
    request()
      .then(saveDownload, (e: Error) => onError(e.message))
      .finally(() => setBusy(false));
  };

  const head = (
    <div className="gait-head">
      <button onClick={onBack} title="Back to the figures (everything is kept)">
        Back
      </button>
      <h2>Gait analysis</h2>
      <div className="gait-actions" role="toolbar" aria-label="Gait actions">
        <button disabled={!data} onClick={() => setOptions(true)}>
          Options
        </button>
        <label>
          Format{" "}
          <select value={format} onChange={(e) => setFormat(e.target.value)}>
            {FORMATS.map(([value, label]) => (
              <option key={value} value={value}>
                {label}
              </option>
            ))}
          </select>
        </label>
        <button
          disabled={!data || busy || noStrides}
          title={noStrides ? NO_STRIDES : "The stride table, every stride with its parameters and status"}
          aria-describedby={noStrides ? "no-stride-export" : undefined}
          onClick={() => download(() => api.exportStrides(session.id, { format, lab_names: true, csv_metadata: "sidecar" }))}
        >
          Export stride table
        </button>
        {noStrides && (
          <span className="help no-export" id="no-stride-export">
            {NO_STRIDES}
          </span>
        )}
        <button disabled={!data || busy} onClick={() => download(() => api.exportGaitSummary(session.id))}>
          Export summary (JSON)
        </button>
      </div>
    </div>
  );

  if (error) {
    return (
      <section className="screen gait" aria-label="Gait analysis">
        {head}
        <p className="load-problem">{error}</p>
      </section>
    );
  }
  if (!data) {
    return (
      <section className="screen gait" aria-label="Gait analysis">
        {head}
        <p className="empty">Loading the gait analysis…</p>
      </section>
    );
  }
  const { summary } = data;
  const overall = summary.overall.rows.filter((r) => typeof r.value === "number");
  // bouts of steps whose sides are unknown (a trunk unit without a gyroscope): no strides, so
  // no stride columns; the recording's values are the steps' (cadence, walking time)
  const stepBouts = summary.n_strides === 0 && data.bouts.rows.length > 0;
  return (
    <section className="screen gait" aria-label="Gait analysis">
      {head}
      <GaitNotes summary={summary} />
      {(summary.n_strides > 0 || stepBouts) && (
        <>
          <dl className="gait-overall" aria-label="Recording values">
            {overall.map((r) => (
              <div key={String(r.name)} title={String(r.description ?? "")}>
                <dt>{String(r.label)}</dt>
                <dd>
                  {fixed(r.value, typeof r.decimals === "number" ? r.decimals : null)}
                  {r.unit ? ` ${String(r.unit)}` : ""}
                </dd>
              </div>
            ))}
          </dl>
          <details className="help definitions">
            <summary>How these values are defined</summary>
            <dl aria-label="Definitions of the recording values">
              {overall.map((r) => (
                <div key={String(r.name)}>
                  <dt>{String(r.label)}</dt>
                  <dd>{String(r.description ?? "")}</dd>
                </div>
              ))}
            </dl>
          </details>
          {Object.keys(summary.sources).length > 0 && (
            <p className="help sources">
              Events:{" "}
              {Object.entries(summary.sources)
                .map(([side, source]) => `${side} from ${sourceText(summary, labels, source)}`)
                .join("; ")}
              .
            </p>
          )}
          {summary.n_measured > 0 && (
            <>
              <h3>Summary per side</h3>
              <GaitSummaryTable lines={summary.lines} summary={summary.summary} warnings={summary.warnings} />
              <h3>Gait cycle</h3>
              {pairs.length === 0 ? (
                <p className="empty">No cycle curves (they need the leg units' orientation).</p>
              ) : (
                <div className="cycle-grid">
                  {pairs.map((p) => (
                    <CycleChart key={p.quantity} pair={p} />
                  ))}
                </div>
              )}
            </>
          )}
          {!stepBouts && (
            <>
              <h3>Strides</h3>
              <StrideTable strides={data.strides} parameters={data.parameters} />
            </>
          )}
          <h3>{stepBouts ? "Walking bouts (from steps whose sides are unknown)" : "Walking bouts"}</h3>
          <GaitTableView
            table={data.bouts}
            label="Walking bouts"
            empty="No walking bout."
            hide={stepBouts ? STRIDE_BOUT_COLUMNS : []}
          />
          <h3>Turns</h3>
          <GaitTableView
            table={data.turns}
            label="Turns"
            empty={stepBouts ? "Turns not assessed (they need a gyroscope)." : "No turn found."}
            hide={["algorithm"]}
            units={unitLabels}
          />
          {data.episodes.rows.length > 0 && (
            <>
              <h3>Episodes</h3>
              <GaitTableView table={data.episodes} label="Episodes" empty="" hide={["algorithm"]} units={unitLabels} />
            </>
          )}
        </>
      )}
      {options && (
        <GaitOptions
          algorithms={data.algorithms}
          segments={summary.units.map((u) => u.segment)}
          config={tried && tried.instead === data ? tried.config : summary.config}
          onAccept={(config) => {
            setOptions(false);
            setTried({ config, instead: data });
            onOptions(config);
          }}
          onCancel={() => setOptions(false)}
        />
      )}
    </section>
  );
}
