"""Figures for the static load distribution of a ball bearing: the ball loads on a polar chart
with the load zone and the load direction, the inner-ring centre inside the clearance circle,
the tangent stiffness against the cage angle over one ball pitch, and the varying-compliance
peak-to-peak against the clearance; and two drawings to scale, the load zone (the bearing with
an arrow of its load on every loaded ball) and the clearance (the inner ring displaced inside
the outer ring, the micrometre gaps exaggerated by a stated factor).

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

from .. import _validate as v
from ..bearing.geometry import BallBearing
from ..bearing.load import MAX_COMPRESSION, LoadDistribution, contact_forces
from ..bearing.stiffness import BearingStiffness
from .drawing import INK, Sketch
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


# --- drawings: the load zone and the clearance, to scale ------------------------------------------

_MM = 1e3  # m -> mm, the drawings' length unit
_RING_FILL = "#dde1e7"
_FREE_BALL = "#f4f5f7"
_LOAD_INK = "#b3400a"  # the ball-load arrows
_COMPRESSION = "#8b1a1a"  # the compressions, dark on the orange balls


def _ring_radii_mm(b: BallBearing, exaggeration: float = 1.0):
    """(outside, outer race, inner race, bore) radii in mm, the races' clearance share P_d/4
    each drawn ``exaggeration`` times its size (1: to scale)."""
    extra = 0.25 * exaggeration * b.clearance * _MM
    r_out_race = 0.5 * (b.pitch_diameter + b.ball_diameter) * _MM + extra
    r_in_race = 0.5 * (b.pitch_diameter - b.ball_diameter) * _MM - extra
    wall = 0.35 * b.ball_diameter * _MM
    r_outside = (0.5 * b.outside_diameter * _MM if b.outside_diameter
                 else r_out_race + wall)
    r_bore = 0.5 * b.bore * _MM if b.bore else max(r_in_race - wall, 0.3 * r_in_race)
    return max(r_outside, r_out_race + 0.1 * wall), r_out_race, r_in_race, min(
        r_bore, r_in_race - 0.1 * wall)


def _annulus(sketch: Sketch, outer, inner, *, name: str, fill: str = _RING_FILL):
    """A ring between two closed outlines ((x, y) arrays): the outer one filled, the inner one
    white."""
    sketch.polygon(*outer, fill=fill, name=name)
    sketch.polygon(*inner, fill="#ffffff", name=name + " bore")


def _nice_floor(x: float) -> float:
    """The largest of 1, 2, 5 × 10ⁿ that is ≤ x (x > 0)."""
    decade = 10.0 ** math.floor(math.log10(x))
    for m in (5.0, 2.0, 1.0):
        if m * decade <= x * (1.0 + 1e-12):
            return m * decade
    return decade


def _radial(p: float, r0: float, r1: float):
    """The segment from radius r0 to r1 along the angle p: ([x0, x1], [y0, y1])."""
    c, s = math.cos(p), math.sin(p)
    return [r0 * c, r1 * c], [r0 * s, r1 * s]


def _outward_anchor(p: float) -> str:
    """The text anchor that keeps a label at angle p clear of the drawing inside it."""
    c = math.cos(p)
    return "left" if c > 0.3 else "right" if c < -0.3 else "center"


def load_zone_drawing(distribution: LoadDistribution, *, force_scale: float | None = None,
                      height: int = 440) -> go.Figure:
    """The bearing with its balls and, on each loaded ball, an arrow of its load: the load zone.

    Drawn to scale in mm (rings from the boundary dimensions when the bearing has them, balls
    of diameter D on the pitch circle d<sub>m</sub> at the angles ψ<sub>j</sub> of the
    equilibrium, loaded ones orange). Each loaded ball carries an arrow along its contact line,
    outwards from its contact with the outer race (the load it passes to the outer ring), of
    length ``force_scale`` × Q<sub>j</sub> and labelled with Q<sub>j</sub> in N; the applied
    radial load F<sub>r</sub> is an arrow through the centre on the same force scale. The load
    zone ±ψ<sub>l</sub> about the ring's displacement is marked by two dashed radii and an arc
    just outside the outer ring (a full dashed circle when every ball is loaded).

    Parameters
    ----------
    distribution : LoadDistribution
        The equilibrium (:func:`rotorlab.load_distribution`).
    force_scale : float, optional
        Arrow length per newton, mm/N (> 0); default: the largest ball load's arrow is 1.2·D
        long, shortened if need be so that the F<sub>r</sub> arrow fits in the bore. Give it to
        draw two equilibria on the same scale.
    height : int, optional
        Figure height, px, in [200, 1200]; default 440.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing. ``fig.layout.meta`` holds ``force_scale`` (mm/N) and
        ``load_zone_half_angle`` (rad).

    Raises
    ------
    TypeError
        If ``distribution`` is not a :class:`~rotorlab.bearing.load.LoadDistribution`.
    ValueError
        If ``force_scale`` or ``height`` is out of range.
    """
    v.instance("distribution", distribution, LoadDistribution)
    height = v.integer("height", height, 200, 1200)
    b = distribution.bearing
    r_outside, r_out_race, r_in_race, r_bore = _ring_radii_mm(b)
    rp, rb = 0.5 * b.pitch_diameter * _MM, 0.5 * b.ball_diameter * _MM
    q = np.asarray(distribution.loads, dtype=float)
    psi = np.asarray(distribution.ball_angles, dtype=float)
    fx, fy = (float(c) for c in distribution.load[:2])
    fr = math.hypot(fx, fy)
    q_max = float(q.max())
    if force_scale is None:
        scale = 2.4 * rb / q_max if q_max > 0 else 1.0
        if fr * scale > 1.6 * r_bore:
            scale = 1.6 * r_bore / fr
    else:
        scale = v.positive("force_scale", force_scale, "mm/N")
    s = Sketch()
    circle = np.linspace(0.0, 2.0 * math.pi, 181)[:-1]

    def ring(r):
        return r * np.cos(circle), r * np.sin(circle)

    _annulus(s, ring(r_outside), ring(r_out_race), name="outer ring")
    _annulus(s, ring(r_in_race), ring(r_bore), name="inner ring")
    for p, load in zip(psi, q, strict=True):
        s.circle(rp * math.cos(p), rp * math.sin(p), rb, name="ball",
                 fill=COLORS["ball"] if load > 0 else _FREE_BALL)
    # the load zone about the ring's displacement, just outside the outer ring
    dx, dy = (float(c) for c in distribution.displacement[:2])
    centre = math.atan2(dy, dx) if (dx or dy) else math.atan2(fy, fx)
    half = distribution.load_zone_half_angle
    r_zone = r_outside + 0.5 * rb
    zone = COLORS["approx"]
    if half >= math.pi:
        s.circle(0.0, 0.0, r_zone, color=zone, dash="dash", name="load zone")
        s.label(0.0, r_zone + 0.6 * rb, "every ball loaded: ψ<sub>l</sub> = 180°", color=zone,
                background=True)
    elif half > 0.0:
        for edge in (centre - half, centre + half):
            s.line(*_radial(edge, r_out_race, r_zone + 2.8 * rb), color=zone, width=1.2,
                   dash="dash", name="load zone")
        s.arc(0.0, 0.0, r_zone, centre - half, centre + half, color=zone)
        end = centre + half
        (_, x_end), (_, y_end) = _radial(end, 0.0, r_zone + 3.0 * rb)
        s.label(x_end, y_end, f"ψ<sub>l</sub> = {math.degrees(half):.1f}°", color=zone,
                background=True, anchor=_outward_anchor(end))
    # the ball loads, outwards from each contact with the outer race, and their values
    reach = rp + rb
    for p, load in zip(psi, q, strict=True):
        if load <= 0.0:
            continue
        (x0, x1), (y0, y1) = _radial(p, reach, reach + scale * load)
        s.arrow(x0, y0, x1, y1, color=_LOAD_INK, width=2.5)
        (_, tx), (_, ty) = _radial(p, 0.0, max(reach + scale * load, r_zone) + 0.35 * rb)
        s.label(tx, ty, f"{load:.3g} N", color=_LOAD_INK, size=12,
                anchor=_outward_anchor(p))
    # the applied load, through the centre, on the same scale
    if fr > 0.0:
        ux, uy = fx / fr, fy / fr
        half_arrow = 0.5 * scale * fr
        s.arrow(-half_arrow * ux, -half_arrow * uy, half_arrow * ux, half_arrow * uy,
                color=INK, width=3)
        s.label(-(half_arrow + 0.45 * rb) * ux, -(half_arrow + 0.45 * rb) * uy,
                f"F<sub>r</sub> = {fr:.4g} N", background=True)
    lim = max(r_zone + 1.2 * rb, reach + scale * q_max + 1.1 * rb)
    title = (f"{b.label()}: ball loads Q<sub>j</sub> to scale "
             f"(1 mm of arrow = {1.0 / scale:.3g} N)")
    fig = s.figure(height=height, title=title, xrange=(-1.6 * lim, 1.6 * lim),
                   yrange=(-lim, lim))
    fig.update_layout(meta=dict(force_scale=scale, load_zone_half_angle=half),
                      margin=dict(t=50))
    return fig


def _gap_mark(s: Sketch, p: float, r0: float, r1: float, text: str, *, side: float):
    """A dimension from radius r0 to r1 along the angle p, arrowheads at both ends, and its
    text beside it, ``side`` px along the tangent (+: counter-clockwise), reading towards the
    centre."""
    (x0, x1), (y0, y1) = _radial(p, r0, r1)
    xm, ym = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    s.arrow(xm, ym, x0, y0, width=1.2)
    s.arrow(xm, ym, x1, y1, width=1.2)
    tx, ty = -math.sin(p), math.cos(p)
    s.label(xm, ym, text, shift=(side * tx, side * ty), background=True,
            anchor="right" if math.cos(p) >= 0 else "left")


def clearance_drawing(bearing: BallBearing, displacement, *, cage_angle: float = 0.0,
                      ball: int | None = None, exaggeration: float | None = None,
                      height: int = 440) -> go.Figure:
    """The inner ring displaced inside the outer ring: clearance and ball compressions.

    Rings and balls are drawn to scale in mm; the micrometre quantities (the radial
    clearance, the ring displacement and the compressions) are drawn ``exaggeration`` times
    their size, as the title says. The loaded half of the bearing is shown. Each ball sits
    against the outer race; the centred inner race (dashed) leaves the radial clearance
    P<sub>d</sub>/2 between it and every ball. The displaced inner race is drawn as
    r<sub>i</sub> + k(δ<sub>x</sub> cos φ + δ<sub>y</sub> sin φ), the displaced circle to first
    order in δ/r<sub>i</sub> as the compatibility condition has it, so that where it overlaps
    a ball the overlap is k·δ<sub>j</sub>, the model's compression δ<sub>j</sub> =
    δ<sub>r</sub> cos(ψ<sub>j</sub> − ψ<sub>δ</sub>) − P<sub>d</sub>/2
    (:func:`rotorlab.bearing.contact_forces`). Every overlap is marked, one ball's is
    labelled, and the displacement δ<sub>r</sub> is an arrow from the outer ring's centre to
    the inner ring's.

    Parameters
    ----------
    bearing : BallBearing
        The bearing (its clearance P<sub>d</sub>, m, negative for preload).
    displacement : array_like
        (δ<sub>x</sub>, δ<sub>y</sub>) of the inner ring relative to the outer ring, m, e.g.
        ``load_distribution(...).displacement`` (a third, axial component must be 0: this is
        the radial plane); δ<sub>r</sub> at most P<sub>d</sub>/2 + 0.05·D.
    cage_angle : float, optional
        Cage angle ψ<sub>c</sub> of ball 0, rad from +x towards +y (any finite value);
        default 0.
    ball : int, optional
        The ball whose compression (or gap) is labelled, in [0, Z − 1]; default the most
        compressed one.
    exaggeration : float, optional
        The factor k on the micrometre quantities, ≥ 1 and at most D / max(δ<sub>r</sub>,
        |P<sub>d</sub>|/2) (a larger one draws gaps wider than a ball); default the largest of
        1, 2, 5 × 10ⁿ that draws max(δ<sub>r</sub>, |P<sub>d</sub>|/2) at most D/2 long.
    height : int, optional
        Figure height, px, in [200, 1200]; default 440.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing. ``fig.layout.meta`` holds ``exaggeration``, ``ball`` and that ball's
        ``compression`` δ<sub>j</sub> (m, negative = gap).

    Raises
    ------
    TypeError
        If ``bearing`` is not a :class:`~rotorlab.bearing.geometry.BallBearing`.
    ValueError
        If ``displacement``, ``cage_angle``, ``ball``, ``exaggeration`` or ``height`` is out
        of range.
    """
    v.instance("bearing", bearing, BallBearing)
    height = v.integer("height", height, 200, 1200)
    psi_c = v.real("cage_angle", cage_angle, "rad")
    d = np.asarray(displacement, dtype=float)
    if d.ndim != 1 or d.size not in (2, 3) or not np.all(np.isfinite(d)):
        raise ValueError(f"displacement={displacement!r}: (δ_x, δ_y) or (δ_x, δ_y, 0) in m, "
                         "finite")
    if d.size == 3 and d[2] != 0.0:
        raise ValueError(f"displacement={displacement!r}: the drawing is the radial plane; "
                         "its axial component must be 0")
    dr = math.hypot(d[0], d[1])
    gap = 0.5 * bearing.clearance  # radial clearance P_d/2, m (negative: preload)
    most = max(gap, 0.0) + MAX_COMPRESSION * bearing.ball_diameter
    if dr > most:
        raise ValueError(f"displacement={displacement!r}: δ_r = {dr:.6g} m exceeds P_d/2 + "
                         f"{MAX_COMPRESSION:g}·D = {most:.6g} m, a compression far outside "
                         "Hertz theory")
    n = bearing.n_balls
    _, _, deflection, *_ = contact_forces(bearing, d[:2], psi_c)
    if ball is None:
        ball = int(np.argmax(deflection))
    ball = v.integer("ball", ball, 0, n - 1)
    size = max(dr, abs(gap))
    largest = bearing.ball_diameter / size if size > 0 else math.inf
    if exaggeration is None:
        k = max(_nice_floor(0.5 * largest), 1.0) if math.isfinite(largest) else 1.0
    else:
        k = v.real("exaggeration", exaggeration)
        if not 1.0 <= k <= largest:
            raise ValueError(f"exaggeration={k:.6g}: it must lie in [1, {largest:.6g}] for "
                             "this clearance and displacement (a larger factor draws gaps "
                             "wider than a ball)")
    r_outside, r_out_race, r_in_race, r_bore = _ring_radii_mm(bearing, k)
    rb = 0.5 * bearing.ball_diameter * _MM
    r_ball = r_out_race - rb  # ball centres, against the outer race
    inner_surface = r_ball - rb  # the balls' inner surfaces: r_in_race + k·P_d/2
    kx, ky = k * d[0] * _MM, k * d[1] * _MM  # the inner ring's centre, as drawn
    toward = math.atan2(d[1], d[0]) if dr else -0.5 * math.pi
    phi = np.linspace(0.0, 2.0 * math.pi, 361)
    c, sn = np.cos(phi), np.sin(phi)
    race = r_in_race + kx * c + ky * sn  # the displaced race, first order in δ/r_i
    s = Sketch()
    s.polygon(r_outside * c[:-1], r_outside * sn[:-1], fill=_RING_FILL, name="outer ring")
    s.polygon(r_out_race * c[:-1], r_out_race * sn[:-1], fill="#ffffff",
              name="outer ring bore")
    s.polygon((race * c)[:-1], (race * sn)[:-1], fill=_RING_FILL, name="inner ring")
    s.polygon(kx + r_bore * c[:-1], ky + r_bore * sn[:-1], fill="#ffffff",
              name="inner ring bore")
    psi = psi_c + 2.0 * math.pi * np.arange(n) / n
    for p, defl in zip(psi, deflection, strict=True):
        s.polygon(r_ball * math.cos(p) + rb * c[:-1], r_ball * math.sin(p) + rb * sn[:-1],
                  fill=COLORS["ball"] if defl > 0 else _FREE_BALL, opacity=0.75, name="ball")
    s.line(r_in_race * c, r_in_race * sn, color=COLORS["approx"], width=1.2, dash="dash",
           name="centred inner race")
    s.line(race * c, race * sn, color=INK, width=1.5, name="inner race")
    # every compression: from the ball's inner surface into the race, k·δ_j long
    for p, defl in zip(psi, deflection, strict=True):
        if defl > 0:
            s.line(*_radial(p, inner_surface, inner_surface + k * defl * _MM),
                   color=_COMPRESSION, width=7, name="compression")
    # the labelled ball: its compression (or gap), outside the outer ring
    p = psi[ball]
    relative = math.degrees(math.remainder(p - toward, 2.0 * math.pi))
    word = ("δ<sub>ψ</sub> = δ<sub>r</sub> cos ψ − P<sub>d</sub>/2" if deflection[ball] > 0
            else "gap −δ<sub>ψ</sub> = P<sub>d</sub>/2 − δ<sub>r</sub> cos ψ")
    (_, tx), (_, ty) = _radial(p, 0.0, r_outside + 0.3 * rb)
    s.label(tx, ty, f"{word} = {abs(deflection[ball]) * 1e6:.3g} µm (ψ = {relative:.0f}°)",
            color=_COMPRESSION, size=12, background=True, shift=(0.0, -10.0),
            anchor=_outward_anchor(p))
    # the radial clearance, at the ball nearest 90° from the displacement (the race barely
    # moved there); under preload (P_d < 0) it is an interference
    side = int(np.argmin(np.abs(np.cos(psi - toward))))
    if gap != 0:
        ps = psi[side]
        along = -1.0 if math.sin(ps - toward) > 0 else 1.0  # towards the loaded side
        _gap_mark(s, ps, r_in_race, inner_surface,
                  f"P<sub>d</sub>/2 = {gap * 1e6:.3g} µm" + (" (preload)" if gap < 0 else ""),
                  side=along * 18.0)
    # the displacement: from the outer ring's centre (a cross) to the inner ring's
    s.line([-0.4 * rb, 0.4 * rb], [0.0, 0.0], color=COLORS["approx"], width=1)
    s.line([0.0, 0.0], [-0.4 * rb, 0.4 * rb], color=COLORS["approx"], width=1)
    if dr > 0:
        s.arrow(0.0, 0.0, kx, ky, color=COLORS["inner"], width=2.5)
        # its label reads away from the clearance's, which sits on the side of ball `side`
        right = math.cos(psi[side]) < 0
        s.label(kx, ky, f"δ<sub>r</sub> = {dr * 1e6:.3g} µm", color=COLORS["inner"],
                shift=(8.0 if right else -8.0, 0.0), background=True,
                anchor="left" if right else "right")
    # the window: the loaded half, from a little behind the centre to beyond the outer ring
    ux, uy = math.cos(toward), math.sin(toward)
    lim = r_outside + 1.5 * rb
    xs = lim * np.cos(phi)
    ys = lim * np.sin(phi)
    keep = xs * ux + ys * uy >= -0.3 * r_outside
    title = f"{bearing.label()}: gaps and compressions ×{k:g}, rings and balls to scale"
    fig = s.figure(height=height, title=title,
                   xrange=(float(xs[keep].min()), float(xs[keep].max())),
                   yrange=(float(ys[keep].min()), float(ys[keep].max())))
    fig.update_layout(meta=dict(exaggeration=k, ball=ball,
                                compression=float(deflection[ball])), margin=dict(t=50))
    return fig
