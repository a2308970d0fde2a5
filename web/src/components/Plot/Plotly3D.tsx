import { useEffect, useRef } from "react";
import Plotly from "plotly.js-dist-min";
import type { Plot3DProps } from "./Plot3D";

/** plotly.js behind Plot3D (its own chunk; never in the app's main bundle). */
export default function Plotly3D({ data, layout, height = 420, label }: Plot3DProps) {
  const el = useRef<HTMLDivElement>(null);
  useEffect(() => {
    const node = el.current;
    if (!node) return;
    // WebGL at the screen's own pixel ratio: plotly's default of 2 draws four times the pixels
    // of a standard screen, which without a GPU cut the rotation's frame rate.
    const config = { displaylogo: false, responsive: true, plotGlPixelRatio: Math.max(1, window.devicePixelRatio || 1) };
    void Plotly.react(node, data as Plotly.Data[], { height, margin: { l: 0, r: 0, t: 0, b: 0 }, ...layout }, config);
    return () => Plotly.purge(node);
  }, [data, layout, height]);
  return <div ref={el} role="figure" aria-label={label} className="plot3d" />;
}
