import type { Unit } from "../../api/client";

const W = 300;
const H = 480;

/** A human figure seen from the front with the device's units as clickable segments, placed
 * from the device description's body positions (0–1 box), so any device draws itself. */
export function BodyDiagram({
  units,
  selected,
  available,
  onToggle,
}: {
  units: Unit[];
  selected: ReadonlySet<string>;
  available: ReadonlySet<string>;
  onToggle: (unit: string) => void;
}) {
  return (
    <svg role="group" aria-label="Body diagram" viewBox={`0 0 ${W} ${H}`} className="body-diagram">
      <g className="silhouette" aria-hidden="true">
        <circle cx={W * 0.5} cy={H * 0.085} r={H * 0.055} />
        <rect x={W * 0.41} y={H * 0.14} width={W * 0.18} height={H * 0.03} rx={4} />
        <path
          d={`M${W * 0.36} ${H * 0.17} h${W * 0.28} l${W * 0.02} ${H * 0.33} h-${W * 0.32} z`}
        />
        <path d={`M${W * 0.34} ${H * 0.18} l-${W * 0.08} ${H * 0.27} l${W * 0.05} ${H * 0.01} l${W * 0.07} -${H * 0.2} z`} />
        <path d={`M${W * 0.66} ${H * 0.18} l${W * 0.08} ${H * 0.27} l-${W * 0.05} ${H * 0.01} l-${W * 0.07} -${H * 0.2} z`} />
        <path d={`M${W * 0.35} ${H * 0.5} h${W * 0.14} l-${W * 0.02} ${H * 0.42} h-${W * 0.09} z`} />
        <path d={`M${W * 0.51} ${H * 0.5} h${W * 0.14} l-${W * 0.03} ${H * 0.42} h-${W * 0.09} z`} />
        <ellipse cx={W * 0.42} cy={H * 0.955} rx={W * 0.06} ry={H * 0.02} />
        <ellipse cx={W * 0.58} cy={H * 0.955} rx={W * 0.06} ry={H * 0.02} />
      </g>
      <text x={W * 0.05} y={H * 0.04} className="side-label" aria-hidden="true">
        Right
      </text>
      <text x={W * 0.95} y={H * 0.04} className="side-label" textAnchor="end" aria-hidden="true">
        Left
      </text>
      {units.map((u) => {
        const on = selected.has(u.id);
        const has = available.has(u.id);
        const x = (u.body.x - u.body.width / 2) * W;
        const y = (u.body.y - u.body.height / 2) * H;
        const toggle = () => has && onToggle(u.id);
        return (
          <g
            key={u.id}
            role="checkbox"
            aria-checked={on}
            aria-disabled={!has}
            aria-label={u.label}
            tabIndex={has ? 0 : -1}
            className={`unit ${on ? "on" : ""} ${has ? "" : "absent"}`}
            onClick={toggle}
            onKeyDown={(e) => {
              if (e.key === " " || e.key === "Enter") {
                e.preventDefault();
                toggle();
              }
            }}
          >
            <title>{has ? u.label : `${u.label} (no data in this recording)`}</title>
            <rect x={x} y={y} width={u.body.width * W} height={u.body.height * H} rx={6} />
          </g>
        );
      })}
    </svg>
  );
}
