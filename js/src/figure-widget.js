// rotorlab's figure widget: the front end of plotly.py's FigureWidget, light on the wire.
//
// The Python side is plotly's own FigureWidget (rotorlab.ui._figure): it sends the figure
// once as `_widget_data` / `_widget_layout` / `_config`, then only the edits, as messages
// named `_py2js_<operation>` whose payload is what the plotly.js function of that name takes
// (restyle, relayout, update, addTraces, deleteTraces, moveTraces, animate). This module
// renders and applies them with a plotly.js that holds only the trace types the apps draw,
// served as an ordinary static file the browser caches.
//
// What it leaves out, on purpose: the deltas plotly's own front end sends back after every
// edit (`_js2py_traceDeltas`, `_js2py_layoutDelta`: the computed defaults, e.g. an
// autorange's result) and the user's zoom and clicks (`_js2py_relayout`, ...). The apps read
// none of them, and each delta is a round trip that costs the kernel time after every slider
// step. A consequence on the Python side: `FigureWidget.on_edits_completed` callbacks never
// run (rotorlab registers none).
import Plotly, { ensureTraceTypes } from "./plotly-traces.js";

const TYPED_ARRAYS = {
  int8: Int8Array,
  uint8: Uint8Array,
  int16: Int16Array,
  uint16: Uint16Array,
  int32: Int32Array,
  uint32: Uint32Array,
  float32: Float32Array,
  float64: Float64Array,
};

/** plotly.py's wire format to plotly.js values: numpy arrays arrive as
 * `{buffer: DataView, dtype, shape}` (binary buffers), Undefined as "_undefined_". */
export function fromWire(value) {
  if (value === "_undefined_") return undefined;
  if (Array.isArray(value)) return value.map(fromWire);
  if (value === null || typeof value !== "object") return value;
  if (ArrayBuffer.isView(value.buffer) && typeof value.dtype === "string") {
    const TypedArray = TYPED_ARRAYS[value.dtype];
    if (TypedArray === undefined) throw new TypeError(`unsupported array dtype ${value.dtype}`);
    const view = value.buffer;
    // a copy: the message's buffer need not be aligned for the element type
    const bytes = view.buffer.slice(view.byteOffset, view.byteOffset + view.byteLength);
    return new TypedArray(bytes);
  }
  if (ArrayBuffer.isView(value)) return value;
  const out = {};
  for (const [key, item] of Object.entries(value)) out[key] = fromWire(item);
  return out;
}

// message trait -> how to apply it to a plot `gd`
const OPERATIONS = {
  _py2js_restyle: (gd, msg) =>
    Plotly.restyle(gd, fromWire(msg.restyle_data), msg.restyle_traces),
  _py2js_relayout: (gd, msg) => Plotly.relayout(gd, fromWire(msg.relayout_data)),
  _py2js_update: (gd, msg) =>
    Plotly.update(gd, fromWire(msg.style_data), fromWire(msg.layout_data), msg.style_traces),
  _py2js_addTraces: async (gd, msg) => {
    const traces = fromWire(msg.trace_data);
    await ensureTraceTypes(traces);
    return Plotly.addTraces(gd, traces);
  },
  _py2js_deleteTraces: (gd, msg) => Plotly.deleteTraces(gd, msg.delete_inds),
  _py2js_moveTraces: (gd, msg) =>
    Plotly.moveTraces(gd, msg.current_trace_inds, msg.new_trace_inds),
  _py2js_animate: (gd, msg) =>
    Plotly.animate(
      gd,
      { data: fromWire(msg.style_data), layout: fromWire(msg.layout_data), traces: msg.style_traces },
      fromWire(msg.animation_opts),
    ),
};

/** Per-model state shared by its views. While no view is shown, edits are kept (`pending`)
 * and applied to the next view; while views are shown they are applied to each at once. A
 * view that opens beside a shown one starts from that one's current figure.
 *
 * anywidget hands `initialize` and each `render` a proxy of its own for the same model, so
 * the state is found by the id the Python side gives each figure (`_rotorlab_figure_id`). */
const FIGURES = new Map();

function figureState(model) {
  const id = model.get("_rotorlab_figure_id");
  let state = FIGURES.get(id);
  if (state === undefined) {
    state = { views: new Set(), pending: [], snapshot: null };
    FIGURES.set(id, state);
  }
  return state;
}

function showError(el, error) {
  let box = el.querySelector(".rotorlab-figure-error");
  if (box === null) {
    box = document.createElement("pre");
    box.className = "rotorlab-figure-error";
    box.style.cssText = "color:#b00020;white-space:pre-wrap;margin:4px 0;font-size:12px";
    el.prepend(box);
  }
  box.textContent = `figure could not be drawn: ${error && error.message ? error.message : error}`;
  console.error("rotorlab figure:", error);
}

// Resolves in a new task: the browser may paint what the previous edits drew in between,
// so that the first figure of a slider step shows while the page's other figures are still
// being redrawn (a MessageChannel task, not setTimeout, which may wait 4 ms).
function nextTask() {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => resolve();
    channel.port2.postMessage(null);
  });
}

function clone(value) {
  return typeof structuredClone === "function" ? structuredClone(value) : JSON.parse(JSON.stringify(value));
}

function initialize({ model }) {
  const state = figureState(model);
  const handlers = Object.entries(OPERATIONS).map(([trait, apply]) => {
    const handler = () => {
      const msg = model.get(trait);
      if (msg === null || msg === undefined) return; // the reset that follows each message
      if (state.views.size === 0) {
        state.pending.push([apply, msg]);
        return;
      }
      for (const view of state.views) view.enqueue((gd) => apply(gd, msg));
    };
    model.on(`change:${trait}`, handler);
    return [trait, handler];
  });
  return () => {
    for (const [trait, handler] of handlers) model.off(`change:${trait}`, handler);
    FIGURES.delete(model.get("_rotorlab_figure_id"));
  };
}

function render({ model, el }) {
  const state = figureState(model);
  const gd = document.createElement("div");
  gd.className = "rotorlab-figure";
  el.appendChild(gd);

  // edits run one after another, in the order they came, each after the previous resolved
  let queue = Promise.resolve();
  const view = {
    enqueue(step) {
      queue = queue
        .then(async () => {
          await nextTask();
          await step(gd);
        })
        .catch((error) => showError(el, error));
      return queue;
    },
  };

  let start;
  const shown = [...state.views][0];
  if (shown !== undefined && shown.gd.data) {
    start = { data: clone(shown.gd.data), layout: clone(shown.gd.layout), edits: [] };
  } else if (state.snapshot !== null) {
    start = { ...state.snapshot, edits: state.pending };
  } else {
    start = {
      data: fromWire(model.get("_widget_data")),
      layout: fromWire(model.get("_widget_layout")),
      edits: state.pending,
    };
  }
  state.pending = [];
  const config = fromWire(model.get("_config")) || {};
  view.gd = gd;
  view.enqueue(async () => {
    await ensureTraceTypes(start.data);
    await Plotly.newPlot(gd, start.data, start.layout, config);
  });
  // The widget's element may not be in the page yet when it is rendered (plotly would then
  // size it 700 px wide), and pages reflow: resize to the element whenever it changes size.
  let resizePending = false;
  const observer = new ResizeObserver(() => {
    if (resizePending) return;
    resizePending = true;
    requestAnimationFrame(() => {
      resizePending = false;
      if (gd.data && el.isConnected) view.enqueue(() => Plotly.Plots.resize(gd));
    });
  });
  observer.observe(el);
  for (const [apply, msg] of start.edits) view.enqueue(() => apply(gd, msg));
  state.views.add(view);

  return () => {
    observer.disconnect();
    state.views.delete(view);
    if (state.views.size === 0 && gd.data) {
      state.snapshot = { data: clone(gd.data), layout: clone(gd.layout) };
    }
    Plotly.purge(gd);
  };
}

export default { initialize, render };
export { Plotly };
