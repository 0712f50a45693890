"""Figures for the static load distribution of a ball bearing: the ball loads on a polar chart
with the load zone and the load direction, the inner-ring centre inside the clearance circle,
the tangent stiffness against the cage angle over one ball pitch, and the varying-compliance
peak-to-peak against the clearance.

Inputs are SI (a :class:`~rotorlab.bearing.load.LoadDistribution`, a
:class:`~rotorlab.bearing.stiffness.BearingStiffness`, arrays in m); the figures show N, µm,
N/µm (= MN/m) and degrees. Every builder has a fixed number of traces and, given a figure it
made before (for instance a ``go.FigureWidget``), updates it in place: wrap the call in
``fig.batch_update()``.
"""

from __future__ import annotations

import math

import numpy as np
import plotly.graph_objects as go
from plotly.subplots import make_subplots

from ..bearing.load import LoadDistribution
from ..bearing.stiffness import BearingStiffness
from .theme import COLORS, apply_theme, update_traces_in_place

_UM = 1e6  # m -> µm
_N_PER_UM = 1e-6  # N/m -> N/µm
_PHI = np.linspace(0.0, 2.0 * math.pi, 121)
#: colours of the curves of varying_compliance_figure, one per ball count (or bearing)
CURVE_COLORS = (COLORS["inner"], COLORS["outer"], COLORS["series"], COLORS["cage"],
                COLORS["ball"], COLORS["approx"])


def _deg(angle):
    return np.degrees(angle)


# --- ball loads and ring displacement ---------------------------------------------------------

def _load_data(ld: LoadDistribution):
    q = np.asarray(ld.loads, dtype=float)
    q_max = float(q.max()) if q.size else 0.0
    r_max = 1.2 * q_max if q_max > 0 else 1.0
    pitch_deg = 360.0 / ld.bearing.n_balls
    psi = np.mod(_deg(ld.ball_angles), 360.0)
    dx, dy = (float(c) for c in ld.displacement[:2])
    direction = math.atan2(dy, dx) if (dx or dy) else float(np.arctan2(ld.load[1], ld.load[0]))
    half = ld.load_zone_half_angle
    zone_r = r_max if half > 0 else 0.0
    load_angle = math.atan2(ld.load[1], ld.load[0])
    fr = float(np.hypot(ld.load[0], ld.load[1]))
    hover = [f"ball {j}: ψ = {p:.1f}°<br>Q = {qq:.4g} N<br>δ = {d * _UM:+.3f} µm"
             f"<br>α = {math.degrees(a):.2f}°"
             for j, (p, qq, d, a) in enumerate(zip(psi, q, ld.deflections, ld.contact_angles,
                                                   strict=True))]
    loaded = q > 0.0
    # the inner-ring centre in its clearance circle (µm)
    gap = 0.5 * ld.bearing.clearance * _UM
    circle = (dict(x=gap * np.cos(_PHI), y=gap * np.sin(_PHI)) if gap > 0
              else dict(x=[], y=[]))
    d_um = math.hypot(dx, dy) * _UM
    ray = max(d_um, gap, 1e-3) * 1.15
    data = [
        dict(r=[zone_r], theta=[_deg(direction)], width=[min(2.0 * _deg(half), 360.0)]),
        dict(r=q, theta=psi, width=np.full(q.shape, 0.35 * pitch_deg), hovertext=hover),
        dict(r=np.full(q.shape, r_max), theta=psi,
             marker=dict(color=np.where(loaded, COLORS["ball"], COLORS["ring"]).tolist()),
             hovertext=hover),
        dict(r=[0.0, 0.92 * r_max] if fr > 0 else [], theta=[_deg(load_angle)] * 2
             if fr > 0 else []),
        circle,
        dict(x=[0.0, dx * _UM], y=[0.0, dy * _UM]),
        dict(x=[0.0, ray * math.cos(load_angle)] if fr > 0 else [],
             y=[0.0, ray * math.sin(load_angle)] if fr > 0 else []),
    ]
    lim = 1.25 * max(d_um, gap, 1e-3)
    layout = dict(
        polar=dict(radialaxis=dict(range=[0.0, r_max])),
        xaxis=dict(range=[-lim, lim]),
        yaxis=dict(range=[-lim, lim]),
    )
    return data, layout


def load_distribution_figure(ld: LoadDistribution, *, fig=None):
    """Two panels for one equilibrium: the ball loads and the inner-ring centre.

    (left) a polar chart of the ball loads Q<sub>j</sub> (N) as bars at the ball angles
    ψ<sub>j</sub> (from +x towards +y), every ball marked on the rim (orange when loaded, grey
    when not), the load zone ±ψ<sub>l</sub> about the ring displacement shaded and the applied
    radial load direction as an arrow; (right) the inner-ring centre displacement
    (δ<sub>x</sub>, δ<sub>y</sub>) in µm inside the radial clearance circle of radius
    P<sub>d</sub>/2 (none under preload), with the load direction dotted.

    Parameters
    ----------
    ld : LoadDistribution
        The equilibrium (:func:`rotorlab.load_distribution`).
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: it is updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.
    """
    data, layout = _load_data(ld)
    if fig is not None and len(fig.data) == len(data):
        update_traces_in_place(fig, data)
        fig.update_layout(layout)
        return fig
    fig = make_subplots(
        rows=1, cols=2, column_widths=[0.58, 0.42], horizontal_spacing=0.12,
        specs=[[{"type": "polar"}, {"type": "xy"}]],
        subplot_titles=("Ball loads Q<sub>j</sub> (N) and the load zone",
                        "Inner-ring centre, µm"),
    )
    fig.add_trace(go.Barpolar(name="load zone ±ψ<sub>l</sub>", hoverinfo="skip",
                              marker=dict(color=COLORS["ball"], opacity=0.15,
                                          line=dict(color=COLORS["ball"], width=1)),
                              **data[0]), 1, 1)
    fig.add_trace(go.Barpolar(name="ball load Q<sub>j</sub>", hoverinfo="text",
                              marker=dict(color=COLORS["ball"], line=dict(width=0)),
                              **data[1]), 1, 1)
    fig.add_trace(go.Scatterpolar(mode="markers", name="balls", hoverinfo="text",
                                  showlegend=False,
                                  r=data[2]["r"], theta=data[2]["theta"],
                                  hovertext=data[2]["hovertext"],
                                  marker=dict(size=9, line=dict(color="#555", width=1),
                                              **data[2]["marker"])), 1, 1)
    fig.add_trace(go.Scatterpolar(mode="lines+markers", name="load direction",
                                  hoverinfo="skip", line=dict(color="black", width=2),
                                  marker=dict(symbol=["circle", "arrow"], size=[4, 14],
                                              angleref="previous", color="black"),
                                  **data[3]), 1, 1)
    fig.add_trace(go.Scatter(mode="lines", name="clearance circle P<sub>d</sub>/2",
                             hoverinfo="skip", line=dict(color=COLORS["approx"], dash="dash"),
                             **data[4]), 1, 2)
    fig.add_trace(go.Scatter(mode="lines+markers", name="ring displacement",
                             line=dict(color=COLORS["inner"], width=3),
                             marker=dict(symbol=["circle", "arrow"], size=[5, 14],
                                         angleref="previous", color=COLORS["inner"]),
                             hovertemplate="δ<sub>x</sub> = %{x:.3f} µm<br>"
                                           "δ<sub>y</sub> = %{y:.3f} µm<extra></extra>",
                             **data[5]), 1, 2)
    fig.add_trace(go.Scatter(mode="lines", name="load line", showlegend=False,
                             hoverinfo="skip", line=dict(color="black", width=1, dash="dot"),
                             **data[6]), 1, 2)
    apply_theme(fig, height=480)
    for title in fig.layout.annotations:  # lift the panel titles clear of the 90° label
        title.yshift = 18
    fig.update_layout(
        legend=dict(orientation="h", yanchor="top", y=-0.14, x=0.0),
        margin=dict(t=60, b=90),
        polar=dict(angularaxis=dict(rotation=0, direction="counterclockwise", dtick=45,
                                    ticksuffix="°", gridcolor=COLORS["grid"]),
                   radialaxis=dict(angle=90, tickangle=90, gridcolor=COLORS["grid"]),
                   bargap=0.0),
        barmode="overlay",
    )
    fig.update_xaxes(title_text="δ<sub>x</sub>, µm", row=1, col=2, zeroline=True,
                     zerolinecolor=COLORS["grid"])
    fig.update_yaxes(title_text="δ<sub>y</sub>, µm", row=1, col=2, scaleanchor="x",
                     scaleratio=1, zeroline=True, zerolinecolor=COLORS["grid"])
    fig.update_layout(layout)
    return fig


# --- stiffness against the cage angle -----------------------------------------------------------

def _stiffness_data(bs: BearingStiffness, current: LoadDistribution | None):
    pitch = 2.0 * math.pi / bs.bearing.n_balls
    phase = np.mod(np.asarray(bs.cage_angles, dtype=float), pitch)
    order = np.argsort(phase)
    phase = phase[order]
    k = np.asarray(bs.radial_vs_angle, dtype=float)[order] * _N_PER_UM
    # close the period: the value at one pitch equals the value at zero
    x = _deg(np.r_[phase, phase[0] + pitch])
    kxx, kyy, kxy = (np.r_[k[:, i, j], k[0, i, j]] for i, j in ((0, 0), (1, 1), (0, 1)))
    if current is not None:
        kc = np.asarray(current.stiffness, dtype=float)[:2, :2] * _N_PER_UM
        xc = _deg(math.fmod(current.cage_angle, pitch) % pitch)
        marker = dict(x=[xc, xc, xc], y=[kc[0, 0], kc[1, 1], kc[0, 1]])
    else:
        marker = dict(x=[], y=[])
    data = [dict(x=x, y=kxx), dict(x=x, y=kyy), dict(x=x, y=kxy), marker]
    layout = dict(xaxis=dict(range=[0.0, _deg(pitch)]))
    return data, layout


def stiffness_figure(bs: BearingStiffness, current: LoadDistribution | None = None, *,
                     fig=None):
    """The tangent stiffness of a bearing against the cage angle over one ball pitch.

    k<sub>xx</sub>, k<sub>yy</sub> (and the coupling k<sub>xy</sub>) in N/µm over one ball
    pitch 360°/Z, from ``bs.radial_vs_angle``. The variation repeats at every ball pass: it
    is the parametric excitation of the shaft.

    Parameters
    ----------
    bs : BearingStiffness
        The stiffness and its variation (:func:`rotorlab.bearing_stiffness`).
    current : LoadDistribution, optional
        The equilibrium at the present cage angle: a marker at its cage angle (taken modulo
        the pitch). Default None.
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: it is updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.
    """
    data, layout = _stiffness_data(bs, current)
    if fig is not None and len(fig.data) == len(data):
        update_traces_in_place(fig, data)
        fig.update_layout(layout)
        return fig
    fig = go.Figure()
    for (name, color, dash), d in zip(
            (("k<sub>xx</sub>", COLORS["inner"], "solid"),
             ("k<sub>yy</sub>", COLORS["outer"], "solid"),
             ("k<sub>xy</sub>", COLORS["approx"], "dot")), data[:3], strict=True):
        fig.add_trace(go.Scatter(mode="lines", name=name, line=dict(color=color, width=2,
                                                                     dash=dash),
                                 hovertemplate=f"{name} = %{{y:.4g}} N/µm at %{{x:.2f}}°"
                                               "<extra></extra>", **d))
    fig.add_trace(go.Scatter(mode="markers", name="at the cage angle",
                             marker=dict(color=[COLORS["inner"], COLORS["outer"],
                                                COLORS["approx"]],
                                         size=10, line=dict(color="black", width=1)),
                             hovertemplate="%{y:.4g} N/µm<extra></extra>", **data[3]))
    fig.update_xaxes(title_text="cage angle within one ball pitch, °")
    fig.update_yaxes(title_text="tangent stiffness, N/µm (= MN/m)")
    apply_theme(fig, height=340)
    fig.update_layout(layout)
    return fig


# --- varying compliance against clearance ---------------------------------------------------------

def _step_lines(clearance_um, n_loaded, top):
    """Vertical dotted lines where the range of loaded balls changes, and a label per band."""
    xs, ys, tx, tt = [], [], [], []
    if n_loaded is None or len(clearance_um) == 0:
        return dict(x=xs, y=ys), dict(x=tx, y=[], text=tt)
    n = [tuple(int(c) for c in row) for row in np.asarray(n_loaded).reshape(len(clearance_um), -1)]
    span = float(clearance_um[-1] - clearance_um[0]) or 1.0
    start = 0
    for i in range(1, len(n) + 1):
        if i == len(n) or n[i] != n[start]:
            lo, hi = min(n[start]), max(n[start])
            if clearance_um[i - 1] - clearance_um[start] >= 0.06 * span:  # room for a label
                tx.append(0.5 * (clearance_um[start] + clearance_um[i - 1]))
                tt.append(f"{lo} balls" if lo == hi else f"{lo}–{hi} balls")
            if i < len(n):
                edge = 0.5 * (clearance_um[i - 1] + clearance_um[i])
                xs += [edge, edge, None]
                ys += [0.0, top, None]
            start = i
    return dict(x=xs, y=ys), dict(x=tx, y=[0.94 * top] * len(tx), text=tt)


def _compliance_data(clearances, peak_to_peak, n_loaded, current):
    c_um = np.asarray(clearances, dtype=float) * _UM
    ptp = np.atleast_2d(np.asarray(peak_to_peak, dtype=float)) * _UM
    finite = ptp[np.isfinite(ptp)]
    top = 1.15 * max(float(finite.max()) if finite.size else 0.0, 1e-3)
    if current is not None:
        top = max(top, 1.15 * float(current[1]) * _UM)
    curves = [dict(x=c_um, y=row) for row in ptp]
    steps, labels = _step_lines(c_um, n_loaded, top)
    marker = (dict(x=[current[0] * _UM], y=[current[1] * _UM]) if current is not None
              else dict(x=[], y=[]))
    layout = dict(yaxis=dict(range=[0.0, top]),
                  xaxis=dict(range=[float(c_um.min()), float(c_um.max())] if c_um.size else None))
    return curves + [steps, labels, marker], layout


def varying_compliance_figure(clearances, peak_to_peak, *, labels=None, n_loaded=None,
                              current=None, fig=None):
    """Peak-to-peak of the inner ring's motion along the load against the clearance.

    The quasi-static motion over one ball pitch (µm), against the diametral clearance
    P<sub>d</sub> (µm, negative = preload). The figure has n_curves + 3 traces.

    Parameters
    ----------
    clearances : array_like
        (n,) diametral clearances, m.
    peak_to_peak : array_like
        (n,) or (n_curves, n) peak-to-peak, m, e.g. one row per ball count.
    labels : sequence of str, optional
        A name per curve (as many as curves); default "peak-to-peak" or "curve i".
    n_loaded : array_like, optional
        (n, 2) fewest and most balls loaded over a pitch, for the first curve: dotted lines
        mark where it steps, and each band is labelled with its count.
    current : (float, float), optional
        (clearance, peak_to_peak), m, for a marker.
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before, with as many curves: it is updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.

    Raises
    ------
    ValueError
        If ``labels`` does not give one name per curve.
    """
    data, layout = _compliance_data(clearances, peak_to_peak, n_loaded, current)
    n_curves = len(data) - 3
    if labels is None:
        labels = ["peak-to-peak"] if n_curves == 1 else [f"curve {i}" for i in range(n_curves)]
    if len(labels) != n_curves:
        raise ValueError(f"labels: {len(labels)} given for {n_curves} curves")
    if fig is not None and len(fig.data) == len(data):
        update_traces_in_place(fig, data)
        for trace, name in zip(fig.data[:n_curves], labels, strict=True):
            trace.name = name
        fig.update_layout(layout)
        return fig
    fig = go.Figure()
    for i, (d, name) in enumerate(zip(data[:n_curves], labels, strict=True)):
        fig.add_trace(go.Scatter(mode="lines", name=name,
                                 line=dict(color=CURVE_COLORS[i % len(CURVE_COLORS)], width=2),
                                 hovertemplate="P<sub>d</sub> = %{x:.1f} µm: %{y:.4f} µm"
                                               "<extra></extra>", **d))
    fig.add_trace(go.Scatter(mode="lines", name="loaded-ball count steps", hoverinfo="skip",
                             line=dict(color=COLORS["approx"], width=1, dash="dot"),
                             showlegend=False, **data[n_curves]))
    fig.add_trace(go.Scatter(mode="text", name="balls loaded", hoverinfo="skip",
                             showlegend=False, textfont=dict(color="#555", size=11),
                             **data[n_curves + 1]))
    fig.add_trace(go.Scatter(mode="markers", name="current clearance",
                             marker=dict(color="black", size=11, symbol="diamond"),
                             hovertemplate="P<sub>d</sub> = %{x:.1f} µm: %{y:.4f} µm"
                                           "<extra></extra>", **data[n_curves + 2]))
    fig.update_xaxes(title_text="diametral clearance P<sub>d</sub>, µm (negative = preload)")
    fig.update_yaxes(title_text="peak-to-peak along the load, µm")
    apply_theme(fig, height=360)
    fig.update_layout(layout)
    return fig
