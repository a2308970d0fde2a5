import { useState } from "react";
import type { GaitParameter, GaitTable } from "../../api/client";
import { SIDE_COLOURS, columnLabel, shownIndex, sortRows, strideStatus, type Row, type SortDirection } from "../../lib/gait";
import { fixed } from "../../lib/numbers";

/** Rows shown before "Show all". */
const PAGE = 100;

interface Column {
  name: string;
  label: string;
  unit: string;
  description: string;
  cell: (row: Row) => string;
}

/** The column's decimals, as the server gives them. */
function decimalsOf(strides: GaitTable, name: string): number | null {
  return strides.columns.find((c) => c.name === name)?.decimals ?? null;
}

/** The columns: stride, side, bout, contact time, the status (why a stride is not measured),
 * then every parameter (its label and unit from the result). */
function columnsOf(strides: GaitTable, parameters: GaitParameter[]): Column[] {
  const info = new Map(strides.columns.map((c) => [c.name, c]));
  const base = (name: string, label: string, cell: (row: Row) => string): Column => ({
    name,
    label,
    unit: info.get(name)?.unit ?? "",
    description: info.get(name)?.description ?? "",
    cell,
  });
  const out: Column[] = [
    base("stride", "#", (r) => shownIndex(r.stride)),
    base("side", "Side", (r) => String(r.side)),
    base("bout", "Bout", (r) => shownIndex(r.bout)),
    base("ic_s", columnLabel("contact", "s"), (r) => fixed(r.ic_s, decimalsOf(strides, "ic_s"))),
    { name: "reason", label: "Status", unit: "", description: "Why a stride is not measured, or whether it overlaps a turn.", cell: strideStatus },
  ];
  for (const p of parameters) {
    if (!info.has(p.name)) continue;
    const decimals = decimalsOf(strides, p.name);
    out.push({
      name: p.name,
      label: p.unit ? `${p.label} (${p.unit})` : p.label,
      unit: p.unit,
      description: `${p.description} [${p.algorithm}]`,
      cell: (r) => fixed(r[p.name], decimals),
    });
  }
  return out;
}

/** The stride table: one row per stride, sortable by any column (click its header), strides
 * not measured greyed with their reason. */
export function StrideTable({ strides, parameters }: { strides: GaitTable; parameters: GaitParameter[] }) {
  const [sort, setSort] = useState<{ column: string; direction: SortDirection }>({ column: "stride", direction: "ascending" });
  const [all, setAll] = useState(false);
  const columns = columnsOf(strides, parameters);
  // the Status column sorts by the text it shows (a blank reason is "measured"), the others by value
  const rows = sortRows(strides.rows, sort.column, sort.direction, sort.column === "reason" ? strideStatus : undefined);
  const shown = all ? rows : rows.slice(0, PAGE);
  const sortBy = (column: string) =>
    setSort((s) => ({ column, direction: s.column === column && s.direction === "ascending" ? "descending" : "ascending" }));
  if (strides.rows.length === 0) return <p className="empty">No strides.</p>;
  return (
    <>
      <div className="gait-scroll strides">
        <table className="gait-table" aria-label="Stride table">
          <thead>
            <tr>
              {columns.map((c) => (
                <th key={c.name} scope="col" aria-sort={sort.column === c.name ? sort.direction : "none"} title={c.description}>
                  <button className="sort" onClick={() => sortBy(c.name)}>
                    {c.label}
                    <span aria-hidden="true">{sort.column === c.name ? (sort.direction === "ascending" ? " ▲" : " ▼") : ""}</span>
                  </button>
                </th>
              ))}
            </tr>
          </thead>
          <tbody>
            {shown.map((row) => (
              <tr key={String(row.stride)} className={row.excluded === true ? "excluded" : row.turning === true ? "turning" : undefined}>
                {columns.map((c) => (
                  <td
                    key={c.name}
                    className={c.name === "reason" ? "status" : c.name === "side" ? "side" : "num"}
                    style={c.name === "side" && (row.side === "left" || row.side === "right") ? { color: SIDE_COLOURS[row.side] } : undefined}
                  >
                    {c.cell(row)}
                  </td>
                ))}
              </tr>
            ))}
          </tbody>
        </table>
      </div>
      {rows.length > PAGE && (
        <button onClick={() => setAll(!all)}>{all ? `Show the first ${PAGE}` : `Show all ${rows.length} strides`}</button>
      )}
    </>
  );
}
