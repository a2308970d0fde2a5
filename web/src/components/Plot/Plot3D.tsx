import { lazy, Suspense } from "react";

export interface Plot3DProps {
  /** plotly.js traces (e.g. scatter3d of magnetometer samples and the fitted ellipsoid). */
  data: object[];
  layout?: object;
  height?: number;
  label: string;
}

/** The 3-D view, loaded on demand: plotly.js is fetched only when a Plot3D is first shown. */
const Plotly3D = lazy(() => import("./Plotly3D"));

export function Plot3D(props: Plot3DProps) {
  return (
    <Suspense fallback={<div className="empty-cell">Loading 3-D view…</div>}>
      <Plotly3D {...props} />
    </Suspense>
  );
}
