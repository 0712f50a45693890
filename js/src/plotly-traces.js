// The plotly.js the apps need: the core with the 2-D trace types they draw. The 3-D
// scatter (~0.55 MB of WebGL code) is a separate chunk, fetched only by a figure that has one.
import Plotly from "plotly.js/lib/core";
import bar from "plotly.js/lib/bar";
import barpolar from "plotly.js/lib/barpolar";
import heatmap from "plotly.js/lib/heatmap";
import scatterpolar from "plotly.js/lib/scatterpolar";
import table from "plotly.js/lib/table";

Plotly.register([bar, barpolar, heatmap, scatterpolar, table]);

// trace types that live in the lazily loaded chunk
const LAZY_TRACE_TYPES = new Set(["scatter3d"]);
let threeD = null;

/** Resolve once every trace type in `traces` is registered (loads the 3-D chunk if needed). */
export function ensureTraceTypes(traces) {
  const needsLazy = (traces || []).some((trace) => LAZY_TRACE_TYPES.has(trace && trace.type));
  if (!needsLazy) return Promise.resolve();
  if (threeD === null) {
    threeD = import("./three-d.js").then((module) => Plotly.register(module.default));
  }
  return threeD;
}

export default Plotly;
