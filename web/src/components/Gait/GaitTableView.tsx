import type { GaitTable } from "../../api/client";
import { INDEX_COLUMNS, columnLabel, shownIndex } from "../../lib/gait";
import { fixed } from "../../lib/numbers";

/** Unit ids by their labels; an episode found on several units names each ("right_shank+trunk"
 * → "Right Shank + Center Trunk"). */
function unitNames(ids: string, units?: Map<string, string>): string {
  return ids
    .split("+")
    .map((id) => units?.get(id) ?? id)
    .join(" + ");
}

/** A small gait table (bouts, turns, episodes) with every column labelled with its unit; the
 * column's description is its header's tooltip; unit ids ("unit" column) shown by their labels;
 * bout and turn numbers from 1, as the report numbers them. */
export function GaitTableView({
  table,
  label,
  empty,
  hide = [],
  units,
}: {
  table: GaitTable;
  label: string;
  empty: string;
  hide?: string[];
  units?: Map<string, string>;
}) {
  const columns = table.columns.filter((c) => !hide.includes(c.name));
  if (table.rows.length === 0) return <p className="empty">{empty}</p>;
  return (
    <div className="gait-scroll">
      <table className="gait-table" aria-label={label}>
        <thead>
          <tr>
            {columns.map((c) => (
              <th key={c.name} scope="col" title={c.description}>
                {columnLabel(c.name, c.unit)}
              </th>
            ))}
          </tr>
        </thead>
        <tbody>
          {table.rows.map((row, k) => (
            <tr key={k}>
              {columns.map((c) => {
                const v = row[c.name];
                return (
                  <td key={c.name} className={typeof v === "number" ? "num" : undefined}>
                    {INDEX_COLUMNS.includes(c.name)
                      ? shownIndex(v)
                      : typeof v === "number"
                      ? fixed(v, c.decimals)
                      : c.name === "unit"
                        ? unitNames(String(v), units)
                        : String(v ?? "—")}
                  </td>
                );
              })}
            </tr>
          ))}
        </tbody>
      </table>
    </div>
  );
}
