"""Figures of a run-up (:class:`rotorlab.signal.runup_analysis.RunupAnalysis`): the STFT
Campbell diagram with the shaft orders and the linear model's natural frequencies drawn
over it, the order map, the order cuts, and the fixed-rate spectrum beside the order
spectrum.

Every builder is ``fn(result, *, ..., fig=None) -> go.Figure``: given a figure it made before
(e.g. a ``go.FigureWidget``) it writes the new data into the same traces — their number is
fixed, never set by the data (all natural-frequency branches share one trace, separated by
gaps) — which is what the app does inside ``fig.batch_update()``. Display units (rpm, dB)
live here. Labels are Unicode and plotly's ``<sub>``/``<sup>``: no LaTeX.
"""

from __future__ import annotations

import numpy as np
import plotly.graph_objects as go
from plotly.subplots import make_subplots

from .. import _validate as v
from ..signal.runup_analysis import RunupAnalysis
from .spectra import _built, _updated
from .theme import COLORS, apply_theme

#: Order lines: 1×, 2×, BPFO (the order of RunupAnalysis.order_lines and .cuts).
_ORDER_COLORS = ("#ffffff", "#f6c945", COLORS["outer"])
_CUT_COLORS = (COLORS["inner"], COLORS["series"], COLORS["outer"])
_CUT_KEYS = ("1×", "2×", "BPFO")
_NATURAL_COLOR = "#e0e0e0"
_COLORSCALE = "Viridis"
_DB_REF = 1.0  # m/s²: colours in dB re 1 m/s²
_DB_FLOOR = 1e-12


def _check(result) -> RunupAnalysis:
    if not isinstance(result, RunupAnalysis):
        raise TypeError(f"result must be a RunupAnalysis (from rotorlab.signal.runup_analysis), "
                        f"got {type(result).__name__}")
    return result


def _db(amplitude) -> np.ndarray:
    return 20.0 * np.log10(np.maximum(np.asarray(amplitude) / _DB_REF, _DB_FLOOR))


def _colour_range(z: np.ndarray, dynamic_range_db, top_db) -> tuple[float, float]:
    rng = v.in_range("dynamic_range_db", dynamic_range_db, 1.0, 200.0, "dB")
    top = float(np.max(z)) if top_db is None else v.real("top_db", top_db, "dB")
    return top - rng, top


def _title(result: RunupAnalysis, what: str) -> str:
    label = f" — {result.label}" if result.label else ""
    return f"{what}, {result.sensor_text}{label}"


def _gapped(xs, ys) -> tuple[np.ndarray, np.ndarray]:
    """Concatenate curves with NaN gaps between them (one trace, many branches)."""
    if not xs:
        return np.array([]), np.array([])
    x = np.concatenate([np.append(np.asarray(a, float), np.nan) for a in xs])
    y = np.concatenate([np.append(np.asarray(b, float), np.nan) for b in ys])
    return x, y


def _natural_xy(result: RunupAnalysis, as_order: bool):
    """Natural-frequency branches, (rpm, Hz) or (rpm, order = 60·f/rpm), within the record's
    speed range; empty without a linear model."""
    nf = result.natural_frequencies
    if nf is None or nf.frequencies_hz.size == 0:
        return dict(x=[], y=[])
    rpm = nf.rpm
    lo, hi = result.rpm_range
    inside = (rpm >= lo - 1e-9) & (rpm <= hi + 1e-9)
    xs, ys = [], []
    for k in range(nf.frequencies_hz.shape[1]):
        f = nf.frequencies_hz[inside, k]
        r = rpm[inside]
        if as_order:
            ok = r > 0
            r, f = r[ok], 60.0 * f[ok] / r[ok]
        xs.append(r)
        ys.append(f)
    x, y = _gapped(xs, ys)
    return dict(x=x, y=y)


# ---------------------------------------------------------------- STFT Campbell


def stft_campbell_figure(result: RunupAnalysis, *, dynamic_range_db: float = 60.0,
                         top_db: float | None = None, fig=None) -> go.Figure:
    """The STFT Campbell diagram of a run-up.

    Amplitude (dB re 1 m/s², 0-peak) against shaft speed (rpm) and frequency (Hz), with the
    order lines 1×, 2×, BPFO (radial lines through the origin) and the linear model's natural
    frequencies (dashed). 5 traces.

    Parameters
    ----------
    result : RunupAnalysis
        The run-up analysis.
    dynamic_range_db : float, optional
        Range coloured below ``top_db``, dB, in [1, 200]; default 60.
    top_db : float, optional
        Top of the colour range, dB re 1 m/s² (any finite value); default the strongest bin.
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.

    Raises
    ------
    TypeError
        If ``result`` is not a RunupAnalysis.
    ValueError
        If ``dynamic_range_db`` or ``top_db`` is out of range.
    """
    r = _check(result)
    s = r.stft
    z = _db(s.amplitude)
    zmin, zmax = _colour_range(z, dynamic_range_db, top_db)
    rpm = s.rpm
    heat = dict(x=rpm, y=s.frequencies_hz, z=z, zmin=zmin, zmax=zmax)
    lines = [dict(x=rpm, y=ln.frequency_hz, name=ln.name) for ln in r.order_lines]
    natural = _natural_xy(r, as_order=False)
    title = _title(r, "STFT Campbell diagram")
    layout = dict(title_text=title, yaxis_range=[0.0, float(s.frequencies_hz[-1])],
                  xaxis_range=[float(rpm[0]), float(rpm[-1])])
    data = [heat] + lines + [natural]
    meta = "rotorlab.runup.stft_campbell"
    if _updated(fig, meta, data, layout):
        return fig
    new = go.Figure()
    new.add_trace(go.Heatmap(colorscale=_COLORSCALE, name="STFT",
                             colorbar=dict(title=dict(text="dB re 1 m/s²", side="right")),
                             hovertemplate="%{x:.0f} rpm, %{y:.1f} Hz: %{z:.1f} dB<extra></extra>",
                             **heat))
    for ln, color in zip(lines, _ORDER_COLORS, strict=True):
        new.add_trace(go.Scatter(mode="lines", line=dict(color=color, width=1.2),
                                 hovertemplate=ln["name"] + ": %{y:.1f} Hz at %{x:.0f} rpm"
                                 "<extra></extra>", **ln))
    new.add_trace(go.Scatter(mode="lines", name="natural frequencies (linear model)",
                             line=dict(color=_NATURAL_COLOR, width=1.2, dash="dash"),
                             hovertemplate="natural frequency %{y:.1f} Hz at %{x:.0f} rpm"
                                           "<extra></extra>", **natural))
    new.update_xaxes(title_text="shaft speed, rpm")
    new.update_yaxes(title_text="frequency, Hz")
    apply_theme(new, height=460, title=title)
    return _built(fig, new, meta, layout)


# ---------------------------------------------------------------- order map


def order_map_figure(result: RunupAnalysis, *, dynamic_range_db: float = 60.0,
                     top_db: float | None = None, fig=None) -> go.Figure:
    """The order map of a run-up, from order tracking.

    Amplitude (dB re 1 m/s²) against shaft speed (rpm) and order (cycles/rev); the orders 1×,
    2×, BPFO are horizontal lines and the natural frequencies, fixed in Hz, become hyperbolae
    order = 60·f/rpm (dashed). 5 traces.

    Parameters
    ----------
    result : RunupAnalysis
        The run-up analysis.
    dynamic_range_db : float, optional
        Range coloured below ``top_db``, dB, in [1, 200]; default 60.
    top_db : float, optional
        Top of the colour range, dB re 1 m/s² (any finite value); default the strongest bin.
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.

    Raises
    ------
    TypeError
        If ``result`` is not a RunupAnalysis.
    ValueError
        If ``dynamic_range_db`` or ``top_db`` is out of range.
    """
    r = _check(result)
    m = r.order_map
    z = _db(m.amplitude)
    zmin, zmax = _colour_range(z, dynamic_range_db, top_db)
    rpm = m.rpm
    heat = dict(x=rpm, y=m.orders, z=z, zmin=zmin, zmax=zmax)
    span = [float(rpm[0]), float(rpm[-1])]
    lines = [dict(x=span, y=[ln.order, ln.order], name=ln.name) for ln in r.order_lines]
    natural = _natural_xy(r, as_order=True)
    title = _title(r, "Order map")
    layout = dict(title_text=title, yaxis_range=[0.0, float(m.max_order)],
                  xaxis_range=span)
    data = [heat] + lines + [natural]
    meta = "rotorlab.runup.order_map"
    if _updated(fig, meta, data, layout):
        return fig
    new = go.Figure()
    new.add_trace(go.Heatmap(colorscale=_COLORSCALE, name="order map",
                             colorbar=dict(title=dict(text="dB re 1 m/s²", side="right")),
                             hovertemplate="%{x:.0f} rpm, order %{y:.2f}: %{z:.1f} dB"
                                           "<extra></extra>", **heat))
    for ln, color in zip(lines, _ORDER_COLORS, strict=True):
        new.add_trace(go.Scatter(mode="lines", line=dict(color=color, width=1.2),
                                 hovertemplate=ln["name"] + "<extra></extra>", **ln))
    new.add_trace(go.Scatter(mode="lines", name="natural frequencies (linear model)",
                             line=dict(color=_NATURAL_COLOR, width=1.2, dash="dash"),
                             hovertemplate="natural frequency at order %{y:.2f}, %{x:.0f} rpm"
                                           "<extra></extra>", **natural))
    new.update_xaxes(title_text="shaft speed, rpm")
    new.update_yaxes(title_text="order, cycles/rev")
    apply_theme(new, height=420, title=title)
    return _built(fig, new, meta, layout)


# ---------------------------------------------------------------- order cuts


def order_cut_figure(result: RunupAnalysis, *, fig=None) -> go.Figure:
    """Amplitude of the orders 1×, 2× and BPFO against shaft speed, read from the order map.

    0-peak, m/s², on a logarithmic axis; speed in rpm. 3 traces.

    Parameters
    ----------
    result : RunupAnalysis
        The run-up analysis.
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.

    Raises
    ------
    TypeError
        If ``result`` is not a RunupAnalysis.
    """
    r = _check(result)
    data = []
    for key in _CUT_KEYS:
        c = r.cuts[key]
        name = f"{key} (order {c.order:.3g}, bin {c.bin_order:.3g})" if key == "BPFO" else key
        data.append(dict(x=c.rpm, y=c.amplitude, name=name))
    title = _title(r, "Order cuts")
    layout = dict(title_text=title)
    meta = "rotorlab.runup.order_cut"
    if _updated(fig, meta, data, layout):
        return fig
    new = go.Figure()
    for d, color in zip(data, _CUT_COLORS, strict=True):
        new.add_trace(go.Scatter(mode="lines+markers", line=dict(color=color, width=1.6),
                                 marker=dict(size=4),
                                 hovertemplate="%{x:.0f} rpm: %{y:.3g} m/s²<extra></extra>",
                                 **d))
    new.update_xaxes(title_text="shaft speed, rpm")
    new.update_yaxes(title_text="amplitude (0-peak), m/s²", type="log")
    apply_theme(new, height=360, title=title)
    return _built(fig, new, meta, layout)


# ---------------------------------------------------------------- fixed-rate vs order


def runup_spectra_figure(result: RunupAnalysis, *, fig=None) -> go.Figure:
    """Fixed-rate spectrum beside order spectrum, for the same samples.

    The samples are the record above ``min_speed``. Left: the fixed-rate amplitude spectrum
    against frequency (Hz), with the band each order line swept during the record shaded — its
    power is smeared over that band; right: the order spectrum against order, where the same
    lines are sharp; 1×, 2×, BPFO marked. Amplitudes 0-peak, m/s². 4 traces.

    Parameters
    ----------
    result : RunupAnalysis
        The run-up analysis.
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.

    Raises
    ------
    TypeError
        If ``result`` is not a RunupAnalysis.
    """
    r = _check(result)
    fs_, os_ = r.fixed_spectrum, r.order_spectrum
    fmax = float(r.stft.frequencies_hz[-1])
    keep = fs_.frequencies_hz <= fmax
    fixed = dict(x=fs_.frequencies_hz[keep], y=fs_.amplitude[keep])
    order = dict(x=os_.orders, y=os_.amplitude)
    lo_hz, hi_hz = (x / 60.0 for x in os_.rpm_range)
    top = float(max(np.max(fixed["y"]), np.max(order["y"])))
    xs, ys, text = [], [], []
    for k, ln in enumerate(r.order_lines):
        y = top * (1.1 + 0.1 * k)
        xs += [ln.order * lo_hz, ln.order * hi_hz, np.nan]
        ys += [y, y, np.nan]
        text += [f"{ln.name} swept {ln.order * lo_hz:.1f}–{ln.order * hi_hz:.1f} Hz"] * 3
    sweeps = dict(x=xs, y=ys, text=text)
    mx, my, mt = [], [], []
    for ln in r.order_lines:
        mx += [ln.order, ln.order, np.nan]
        my += [0.0, top * 1.1, np.nan]
        mt += [ln.name] * 3
    marks = dict(x=mx, y=my, text=mt)
    title = _title(r, "Fixed-rate spectrum against order spectrum")
    layout = dict(title_text=title, yaxis_range=[0.0, top * 1.4],
                  xaxis_range=[0.0, fmax], xaxis2_range=[0.0, float(os_.max_order)])
    data = [fixed, sweeps, order, marks]
    meta = "rotorlab.runup.spectra"
    if _updated(fig, meta, data, layout):
        return fig
    new = make_subplots(rows=1, cols=2, shared_yaxes=True, horizontal_spacing=0.06,
                        subplot_titles=("sampled in time (fs fixed): smeared",
                                        "sampled in shaft angle (order tracking): sharp"))
    new.add_trace(go.Scatter(mode="lines", name="fixed-rate spectrum",
                             line=dict(color="#1a1a2e", width=1.0),
                             hovertemplate="%{x:.2f} Hz: %{y:.3g} m/s²<extra></extra>",
                             **fixed), 1, 1)
    new.add_trace(go.Scatter(mode="lines", name="band swept by 1×, 2×, BPFO",
                             line=dict(color=COLORS["outer"], width=4),
                             hovertemplate="%{text}<extra></extra>", **sweeps), 1, 1)
    new.add_trace(go.Scatter(mode="lines", name="order spectrum",
                             line=dict(color=COLORS["inner"], width=1.0),
                             hovertemplate="order %{x:.3f}: %{y:.3g} m/s²<extra></extra>",
                             **order), 1, 2)
    new.add_trace(go.Scatter(mode="lines", name="1×, 2×, BPFO",
                             line=dict(color=COLORS["outer"], width=1.0, dash="dot"),
                             hovertemplate="%{text}<extra></extra>", **marks), 1, 2)
    new.update_xaxes(title_text="frequency, Hz", row=1, col=1)
    new.update_xaxes(title_text="order, cycles/rev", row=1, col=2)
    new.update_yaxes(title_text="amplitude (0-peak), m/s²", row=1, col=1)
    apply_theme(new, height=380, title=title)
    return _built(fig, new, meta, layout)
