import { useState } from "react";
import type { FitResult, SeriesData } from "../../api/calibrate";
import { formatNumber, type EditInterval, type IntervalKind } from "../../lib/calibration";
import type { Range } from "../../lib/plotData";
import { CloudViews } from "./CloudViews";
import { CoverageMap } from "./CoverageMap";
import { IntervalPlot, type EditMode } from "./IntervalPlot";

interface ResultProps {
  fit: FitResult;
  intervals: EditInterval[];
  onIntervals: (intervals: EditInterval[]) => void;
}

/** The plain-language verdict, or the library's refusal with what to record instead. */
export function VerdictBanner({ fit }: { fit: FitResult }) {
  const v = fit.verdict;
  return (
    <div className={`verdict ${v.level}`} role={v.level === "refused" ? "alert" : "status"} aria-label="Verdict">
      <strong>{v.headline}</strong>
      {fit.refused && <p className="refusal">{fit.refused}</p>}
      {!fit.refused && fit.summary && <p>{fit.summary}</p>}
      {v.hints.length > 0 && !fit.refused && (
        <ul>
          {v.hints.map((h) => (
            <li key={h}>{h}</li>
          ))}
        </ul>
      )}
    </div>
  );
}

const MODE_LABELS: Record<string, string> = {
  adjust: "Drag edges",
  "add-static": "Add interval",
  "add-rest": "Add rest",
  "add-turn": "Add turn",
  remove: "Remove",
};

/** The editable raw plot: a mode toolbar (no modifier keys) over the interval plot. */
function EditablePlot({
  series,
  kinds,
  intervals,
  onIntervals,
  view,
  onView,
  label,
  edited,
  onReset,
}: {
  series: SeriesData;
  kinds: IntervalKind[];
  intervals: EditInterval[];
  onIntervals: (intervals: EditInterval[]) => void;
  view: Range | null;
  onView: (v: Range | null) => void;
  label: string;
  edited: boolean;
  onReset: () => void;
}) {
  const [mode, setMode] = useState<EditMode>("adjust");
  const modes: EditMode[] = ["adjust", ...kinds.map((k) => `add-${k}` as EditMode), "remove"];
  return (
    <div className="editable-plot">
      <div role="radiogroup" aria-label="Dragging on the plot" className="mode-toolbar">
        {modes.map((m) => (
          <label key={m}>
            <input type="radio" name={`mode-${label}`} checked={mode === m} onChange={() => setMode(m)} />
            {MODE_LABELS[m]}
          </label>
        ))}
        <button onClick={onReset} disabled={!edited}>
          Use detected intervals
        </button>
        <span className="hint">Wheel: zoom · double click: whole recording</span>
      </div>
      <IntervalPlot series={series} intervals={intervals} editKinds={kinds} mode={mode} onChange={onIntervals} view={view} onView={onView} label={label} />
    </div>
  );
}

function IntervalTable({ fit, unit }: { fit: FitResult; unit: string }) {
  return (
    <table className="calibration-table interval-table" aria-label="Intervals">
      <thead>
        <tr>
          <th>#</th>
          <th>Kind</th>
          <th>Start (s)</th>
          <th>End (s)</th>
          <th>Duration (s)</th>
          <th>Level ({unit})</th>
          <th>Position</th>
        </tr>
      </thead>
      <tbody>
        {fit.intervals.map((iv, i) => (
          <tr key={`${iv.kind}-${iv.start}`} className={iv.role ?? iv.kind}>
            <td>{i + 1}</td>
            <td>{iv.role === "up" ? "+1 g" : iv.role === "down" ? "−1 g" : iv.kind}</td>
            <td>{iv.t0.toFixed(3)}</td>
            <td>{iv.t1.toFixed(3)}</td>
            <td>{(iv.t1 - iv.t0).toFixed(3)}</td>
            <td>{(iv.level ?? []).map((v) => formatNumber(v, 6)).join(", ")}</td>
            <td>{iv.position ?? ""}</td>
          </tr>
        ))}
      </tbody>
    </table>
  );
}

type Params = Record<string, Record<string, number>>;
type Errors = Record<string, Record<string, number | null>>;

/** 1-axis accelerometer: +1 g and −1 g positions, k and b, the calibrated signal. */
export function Acc1dResult({ fit, intervals, onIntervals, onReset }: ResultProps & { onReset: () => void }) {
  const [view, setView] = useState<Range | null>(null);
  const axis = fit.axes[0];
  const p = (fit.parameters as Params | null)?.[axis];
  const se = fit.standard_errors as Errors | null;
  const up = fit.intervals.filter((iv) => iv.role === "up");
  const down = fit.intervals.filter((iv) => iv.role === "down");
  const level = (ivs: typeof up) => (ivs.length ? formatNumber(ivs.reduce((s, iv) => s + (iv.level?.[0] ?? 0), 0) / ivs.length, 7) : "—");
  return (
    <div className="fit-result">
      <EditablePlot series={fit.series[0]} kinds={["static"]} intervals={intervals} onIntervals={onIntervals} view={view} onView={setView} label={`Raw accelerometer ${axis.toUpperCase()}`} edited={fit.edited} onReset={onReset} />
      <p className="legend-bands">
        <span className="swatch up" /> +1 g position (axis up) <span className="swatch down" /> −1 g position (axis down) <span className="swatch static" /> other rests ·{" "}
        {fit.intervals.length} static intervals, {fit.positions ?? 0} positions
      </p>
      {p && (
        <table className="calibration-table params-table" aria-label="Parameters">
          <tbody>
            <tr>
              <th scope="row">k (g/{fit.raw_unit})</th>
              <td aria-label="k">{formatNumber(p.k, 8)}</td>
              <td>± {formatNumber(se?.k?.[axis], 3)}</td>
            </tr>
            <tr>
              <th scope="row">b (g)</th>
              <td aria-label="b">{formatNumber(p.b, 8)}</td>
              <td>± {formatNumber(se?.b?.[axis], 3)}</td>
            </tr>
            <tr>
              <th scope="row">+1 g level ({fit.raw_unit})</th>
              <td>{level(up)}</td>
              <td />
            </tr>
            <tr>
              <th scope="row">−1 g level ({fit.raw_unit})</th>
              <td>{level(down)}</td>
              <td />
            </tr>
          </tbody>
        </table>
      )}
      {fit.series[1] && <IntervalPlot series={fit.series[1]} intervals={intervals} view={view} onView={setView} label={`Calibrated accelerometer ${axis.toUpperCase()}`} references={[1, -1]} height={180} />}
      <IntervalTable fit={fit} unit={fit.raw_unit} />
    </div>
  );
}

/** Gyroscope: rests and turns, bias and scale, each turn's calibrated angle, the integrated angle. */
export function GyroResult({ fit, intervals, onIntervals, onReset }: ResultProps & { onReset: () => void }) {
  const [view, setView] = useState<Range | null>(null);
  const axis = fit.axes[0];
  const p = (fit.parameters as Params | null)?.[axis];
  const se = fit.standard_errors as Record<string, number | null> | null;
  const turns = fit.turns ?? [];
  const angles = turns.map((t) => t.angle_deg);
  const mean = angles.length ? angles.reduce((s, a) => s + Math.abs(a), 0) / angles.length : null;
  return (
    <div className="fit-result">
      <EditablePlot series={fit.series[0]} kinds={["rest", "turn"]} intervals={intervals} onIntervals={onIntervals} view={view} onView={setView} label={`Raw gyroscope ${axis.toUpperCase()}`} edited={fit.edited} onReset={onReset} />
      <p className="legend-bands">
        <span className="swatch rest" /> rest (bias) <span className="swatch turn" /> turn
      </p>
      {p && (
        <div className="gyro-numbers">
          <table className="calibration-table params-table" aria-label="Parameters">
            <tbody>
              <tr>
                <th scope="row">Bias b ({fit.raw_unit})</th>
                <td aria-label="b">{formatNumber(p.b, 8)}</td>
                <td>± {formatNumber(se?.b, 3)}</td>
              </tr>
              <tr>
                <th scope="row">Scale k ({fit.raw_unit} per °/s)</th>
                <td aria-label="k">{formatNumber(p.k, 8)}</td>
                <td>± {formatNumber(se?.k, 3)}</td>
              </tr>
              <tr>
                <th scope="row">Spread of the turns</th>
                <td aria-label="Spread">{fit.spread_relative === null || fit.spread_relative === undefined ? "—" : `${(100 * fit.spread_relative).toFixed(3)} %`}</td>
                <td>mean |angle| {formatNumber(mean, 6)}°</td>
              </tr>
            </tbody>
          </table>
          <table className="calibration-table turns-table" aria-label="Turns">
            <thead>
              <tr>
                <th>Turn</th>
                <th>Start (s)</th>
                <th>End (s)</th>
                <th>Calibrated angle (°)</th>
                <th>|angle| − known (°)</th>
              </tr>
            </thead>
            <tbody>
              {turns.map((t) => (
                <tr key={t.number}>
                  <td>{t.number}</td>
                  <td>{t.t0.toFixed(3)}</td>
                  <td>{t.t1.toFixed(3)}</td>
                  <td>{t.angle_deg.toFixed(3)}</td>
                  <td>{t.error_deg >= 0 ? "+" : ""}{t.error_deg.toFixed(3)}</td>
                </tr>
              ))}
            </tbody>
          </table>
        </div>
      )}
      {fit.series[2] && <IntervalPlot series={fit.series[2]} intervals={intervals} view={view} onView={setView} label={`Integrated angle ${axis.toUpperCase()}`} height={200} />}
      {fit.series[1] && <IntervalPlot series={fit.series[1]} intervals={intervals} view={view} onView={setView} label={`Calibrated gyroscope ${axis.toUpperCase()}`} height={160} />}
    </div>
  );
}

function Matrix({ rows, label }: { rows: number[][]; label: string }) {
  return (
    <table className="matrix" aria-label={label}>
      <tbody>
        {rows.map((r, i) => (
          <tr key={i}>
            {r.map((v, j) => (
              <td key={j}>{formatNumber(v, 7)}</td>
            ))}
          </tr>
        ))}
      </tbody>
    </table>
  );
}

/** 3-axis accelerometer and magnetometer: intervals, 3-D views and projections, residual, coverage. */
export function EllipsoidResult({ fit, intervals, onIntervals, onReset }: ResultProps & { onReset: () => void }) {
  const [view, setView] = useState<Range | null>(null);
  const acc = fit.flow === "acc3d";
  const params = fit.parameters as { S: number[][]; b: number[]; norm: number; axis_signs: number[] } | null;
  const q = fit.quality as { residual_rms: number | null; coverage: number | null; condition_number: number | null; details: { model?: string } } | null;
  const norm = params?.norm ?? fit.field?.gauss ?? 1;
  return (
    <div className="fit-result">
      {acc ? (
        <EditablePlot series={fit.series[0]} kinds={["static"]} intervals={intervals} onIntervals={onIntervals} view={view} onView={setView} label="Raw accelerometer" edited={fit.edited} onReset={onReset} />
      ) : (
        <IntervalPlot series={fit.series[0]} intervals={[]} view={view} onView={setView} label="Raw magnetometer" />
      )}
      {acc && (
        <p className="legend-bands" aria-label="Static intervals">
          <span className="swatch static" /> {fit.intervals.length} quasi-static intervals, {fit.positions ?? 0} distinct positions
        </p>
      )}
      {fit.field && <p className="field-used">Reference field: {fit.field.source}</p>}
      {fit.raw_points && (
        <CloudViews
          raw={fit.raw_points}
          calibrated={fit.calibrated_points ?? null}
          rawTitle={acc ? "Raw static points" : "Raw field"}
          sphereName={`Sphere of radius ${formatNumber(norm, 6)} ${fit.physical_unit}`}
        />
      )}
      {params && q && (
        <div className="ellipsoid-numbers">
          <table className="calibration-table params-table" aria-label="Quality">
            <tbody>
              <tr>
                <th scope="row">Residual (RMS of |x| − norm)</th>
                <td aria-label="Residual">{q.residual_rms === null ? "—" : `${(100 * q.residual_rms).toFixed(3)} %`}</td>
              </tr>
              <tr>
                <th scope="row">Coverage of the sphere</th>
                <td aria-label="Coverage">{q.coverage === null ? "—" : `${Math.round(100 * q.coverage)} %`}</td>
              </tr>
              <tr>
                <th scope="row">Model</th>
                <td>{q.details.model ?? ""} S</td>
              </tr>
              <tr>
                <th scope="row">Condition number</th>
                <td>{formatNumber(q.condition_number, 4)}</td>
              </tr>
            </tbody>
          </table>
          <div>
            <h4>S ({fit.raw_unit} per {fit.physical_unit})</h4>
            <Matrix rows={params.S} label="S" />
            <h4>b ({fit.raw_unit})</h4>
            <Matrix rows={[params.b]} label="b" />
          </div>
          {fit.coverage && <CoverageMap coverage={fit.coverage} upLabel={acc ? "+Z: unit upside down" : undefined} />}
        </div>
      )}
      {fit.series[1] && <IntervalPlot series={fit.series[1]} intervals={acc ? intervals : []} view={view} onView={setView} label={acc ? "Calibrated accelerometer" : "Calibrated magnetometer"} height={180} />}
      {acc && <IntervalTable fit={fit} unit={fit.raw_unit} />}
    </div>
  );
}
