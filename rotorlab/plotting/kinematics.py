"""Figures for bearing kinematics: an animated schematic, the defect-line chart, and two
drawings to scale (the geometry with its symbols, the velocities of a rolling ball)."""

from __future__ import annotations

import math

import numpy as np
import plotly.graph_objects as go

from .. import _validate as v
from ..bearing.geometry import BallBearing
from ..bearing.kinematics import (
    BearingFrequencies,
    DefectLines,
    KinematicState,
    bearing_frequencies,
)
from ..units import to_rpm
from .drawing import HATCH, INK, Sketch
from .theme import COLORS, apply_theme, update_traces_in_place

_PHI = np.linspace(0.0, 2.0 * math.pi, 73)
_MM = 1e3


def _circle(radius: float, cx=0.0, cy=0.0):
    return cx + radius * np.cos(_PHI), cy + radius * np.sin(_PHI)


def _joined(pieces):
    """Concatenate (x, y) polylines into one trace, separated by None (gaps)."""
    xs, ys = [], []
    for x, y in pieces:
        xs.extend(np.asarray(x, dtype=float).tolist() + [None])
        ys.extend(np.asarray(y, dtype=float).tolist() + [None])
    return dict(x=xs, y=ys)


def _ring_radii(b: BallBearing):
    """Radii in mm of: outer ring outside, outer raceway, inner raceway, bore."""
    r_out_race = 0.5 * b.outer_race_diameter * _MM
    r_in_race = 0.5 * b.inner_race_diameter * _MM
    wall = 0.35 * b.ball_diameter * _MM
    r_outside = 0.5 * b.outside_diameter * _MM if b.outside_diameter else r_out_race + wall
    r_bore = 0.5 * b.bore * _MM if b.bore else max(r_in_race - wall, 0.3 * r_in_race)
    return r_outside, r_out_race, r_in_race, r_bore


def _schematic_data(b: BallBearing, state: KinematicState, defect: str, defect_angle: float):
    r_outside, r_out_race, r_in_race, r_bore = _ring_radii(b)
    rb = 0.5 * b.ball_diameter * _MM
    rp = 0.5 * b.pitch_diameter * _MM
    centres = [(rp * math.cos(a), rp * math.sin(a)) for a in state.ball_centres]

    def radial(angle, r0, r1):
        return [r0 * math.cos(angle), r1 * math.cos(angle)], [r0 * math.sin(angle),
                                                              r1 * math.sin(angle)]

    balls = _joined(_circle(rb, cx, cy) for cx, cy in centres)
    spokes = _joined(
        ([cx - rb * math.cos(state.ball_spin), cx + rb * math.cos(state.ball_spin)],
         [cy - rb * math.sin(state.ball_spin), cy + rb * math.sin(state.ball_spin)])
        for cx, cy in centres
    )
    if defect == "outer":
        ang = state.outer + defect_angle
        dx, dy = [r_out_race * math.cos(ang)], [r_out_race * math.sin(ang)]
    elif defect == "inner":
        ang = state.inner + defect_angle
        dx, dy = [r_in_race * math.cos(ang)], [r_in_race * math.sin(ang)]
    elif defect == "ball":
        cx, cy = centres[0]
        ang = state.ball_spin + defect_angle
        dx, dy = [cx + rb * math.cos(ang)], [cy + rb * math.sin(ang)]
    else:  # no defect: park the marker out of sight
        dx, dy = [None], [None]
    return [
        _joined([_circle(r_outside), _circle(r_out_race)]),
        _joined([_circle(r_in_race), _circle(r_bore)]),
        _joined([radial(state.outer, r_out_race, r_outside)]),
        _joined([radial(state.inner, r_bore, r_in_race)]),
        _joined([_circle(rp)] + [radial(state.cage, rp - 1.3 * rb, rp - rb)]),
        balls,
        spokes,
        dict(x=dx, y=dy),
    ]


def bearing_schematic(
    bearing: BallBearing,
    state: KinematicState,
    *,
    defect: str = "outer",
    defect_angle: float = -0.5 * math.pi,
    fig=None,
):
    """Rings, cage and balls of a bearing at given positions, to scale (mm), with a defect mark.

    Parameters
    ----------
    bearing : BallBearing
        The bearing (its boundary dimensions, when given, draw the rings).
    state : KinematicState
        Positions of the parts (:func:`rotorlab.bearing.kinematics.kinematic_state`).
    defect : str, optional
        Which part carries the red defect mark: "outer" (default), "inner", "ball" (ball 0)
        or "none".
    defect_angle : float, optional
        Where the mark sits on its part, rad; default −π/2.
    fig : plotly.graph_objects.Figure, optional
        A figure from an earlier call: its traces are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.
    """
    data = _schematic_data(bearing, state, defect, defect_angle)
    if fig is not None and len(fig.data) == len(data):
        update_traces_in_place(fig, data)
        return fig
    styles = [
        ("outer ring", dict(color=COLORS["outer"], width=2)),
        ("inner ring", dict(color=COLORS["inner"], width=2)),
        ("outer-ring mark", dict(color=COLORS["outer"], width=4)),
        ("inner-ring mark", dict(color=COLORS["inner"], width=4)),
        ("cage", dict(color=COLORS["cage"], width=1.5, dash="dot")),
        ("balls", dict(color=COLORS["ball"], width=2)),
        ("ball spin", dict(color=COLORS["ball"], width=1)),
    ]
    traces = [go.Scatter(mode="lines", name=n, line=s, hoverinfo="skip", **d)
              for (n, s), d in zip(styles, data[:-1], strict=True)]
    traces.append(go.Scatter(mode="markers", name="defect", **data[-1],
                             marker=dict(color=COLORS["defect"], size=13, symbol="x")))
    fig = go.Figure(traces)
    lim = 1.05 * _ring_radii(bearing)[0]
    fig.update_xaxes(range=[-lim, lim], visible=False)
    fig.update_yaxes(range=[-lim, lim], visible=False, scaleanchor="x", scaleratio=1)
    apply_theme(fig, height=420)
    fig.update_layout(showlegend=False, margin=dict(l=10, r=10, t=10, b=10))
    return fig


def _nice_ceiling(x: float) -> float:
    """The smallest of 1, 2, 5 × 10ⁿ that is ≥ x."""
    decade = 10.0 ** math.floor(math.log10(x))
    for m in (1.0, 2.0, 5.0, 10.0):
        if m * decade >= x:
            return m * decade
    return 10.0 * decade


def _stems(freqs, height):
    xs, ys = [], []
    for f in freqs:
        xs += [f, f, None]
        ys += [0.0, height, None]
    return dict(x=xs, y=ys)


def defect_lines_figure(freqs: BearingFrequencies, lines: DefectLines, *, fig=None):
    """Where a defect's lines fall in frequency (Hz).

    Harmonics as tall stems, sidebands as short ones, the kinematic fundamentals FTF, BPFO,
    BPFI and 2×BSF as labelled reference marks. The frequency axis steps in 1–2–5 decades.

    Parameters
    ----------
    freqs : BearingFrequencies
        Frequencies of one operating speed.
    lines : DefectLines
        The defect's lines (:func:`rotorlab.bearing.kinematics.defect_lines`).
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.
    """
    carrier = lines.sideband == 0
    refs = [("FTF", float(freqs.ftf)), ("BPFO", float(freqs.bpfo)), ("BPFI", float(freqs.bpfi)),
            ("2×BSF", float(freqs.bsf2))]
    sideband_name = f"sidebands ±j×{lines.modulation_name}" if lines.modulation_name else ""
    data = [
        dict(_stems(lines.frequency_hz[carrier], 1.0), name=f"n×{lines.fundamental_name}"),
        dict(_stems(lines.frequency_hz[~carrier], 0.55), name=sideband_name or "sidebands"),
        dict(x=[f for _, f in refs], y=[1.12] * 4, text=[n for n, _ in refs]),
        dict(x=lines.frequency_hz, y=np.where(carrier, 1.0, 0.55), text=list(lines.label)),
    ]
    x_range = [0.0, _nice_ceiling(1.08 * max([f for _, f in refs]
                                             + list(lines.frequency_hz) + [1.0]))]
    if fig is not None and len(fig.data) == len(data):
        update_traces_in_place(fig, data)
        fig.layout.xaxis.range = x_range
        return fig
    fig = go.Figure([
        go.Scatter(mode="lines", line=dict(color=COLORS["defect"], width=3), hoverinfo="skip",
                   **data[0]),
        go.Scatter(mode="lines", line=dict(color=COLORS["defect"], width=1.2), hoverinfo="skip",
                   opacity=0.7, **data[1]),
        go.Scatter(mode="markers+text", name="fundamentals", textposition="top center",
                   marker=dict(symbol="triangle-down", size=10, color="#444"),
                   hovertemplate="%{text}: %{x:.2f} Hz<extra></extra>", **data[2]),
        go.Scatter(mode="markers", name="line", showlegend=False,
                   marker=dict(size=6, color=COLORS["defect"]),
                   hovertemplate="%{text}: %{x:.2f} Hz<extra></extra>", **data[3]),
    ])
    # a range that steps in 1–2–5 decades: small speed changes move the lines along a fixed
    # axis instead of rescaling it (which would leave the picture unchanged)
    fig.update_xaxes(title_text="frequency, Hz", range=x_range)
    fig.update_yaxes(visible=False, range=[0.0, 1.35])
    return apply_theme(fig, height=300)


# ------------------------------------------------------------------ drawings to scale
_RING_FILL = "#e3e7ee"   # a ring seen from the front
_CUT_FILL = "#c9cfd9"    # a ring cut by the section plane
_BALL_FILL = "#ffe3c4"


def _drawing_angle(bearing, contact_angle) -> float:
    """The contact angle a drawing uses, rad: the bearing's, or ``contact_angle`` checked."""
    v.instance("bearing", bearing, BallBearing)
    if contact_angle is None:
        return bearing.contact_angle
    return v.in_range("contact_angle", contact_angle, 0.0, math.pi / 2, "rad", high_open=True)


def _contact_radii(b: BallBearing, alpha: float) -> tuple[float, float]:
    """Distances of the inner and outer contact points from the bearing axis, mm:
    ½(d_m ∓ D cos α), the radii on which the rings' surface speeds are taken."""
    rp, half = 0.5 * b.pitch_diameter * _MM, 0.5 * b.ball_diameter * math.cos(alpha) * _MM
    return rp - half, rp + half


def _length(x_mm: float) -> str:
    """A length of the model, mm, as a drawing labels it."""
    return f"{x_mm:.4g} mm"


def _annulus(sketch: Sketch, r0: float, r1: float, *, fill: str, name: str) -> None:
    """A filled ring between radii r0 < r1 about the origin, with its two edges."""
    xo, yo = _circle(r1)
    xi, yi = _circle(r0)
    sketch.traces.append(go.Scatter(x=list(np.r_[xo, xi[::-1]]), y=list(np.r_[yo, yi[::-1]]),
                                    mode="lines", fill="toself", fillcolor=fill, name=name,
                                    line=dict(width=0), hoverinfo="skip"))
    sketch.circle(0.0, 0.0, r0, width=1.5).circle(0.0, 0.0, r1, width=1.5)


def _groove(centre, radius: float, land: float, below: bool):
    """The arc of a groove of ``radius`` about ``centre`` (mm) cut below a land at height
    ``land`` (outer ring: the arc above the land, ``below=False``; inner ring: below it), from
    the right end of the land's opening to its left end."""
    cx, cy = centre
    s = (land - cy) / radius
    if not -1.0 < s < 1.0:
        raise ValueError("the groove does not reach its land")  # not reached for real bearings
    start = math.asin(s)
    stop = -math.pi - start if below else math.pi - start
    t = np.linspace(start, stop, 61)
    return cx + radius * np.cos(t), cy + radius * np.sin(t)


def _section_geometry(b: BallBearing, alpha: float):
    """The axial half-section through one ball, mm (x along the axis from the ball's plane,
    y from the axis): the ball centre, the unit vector u of the contact line (towards the
    outer contact), the two contact points, the lands and the outlines of the two rings."""
    rb, rp = 0.5 * b.ball_diameter * _MM, 0.5 * b.pitch_diameter * _MM
    r_i, r_o = b.inner_groove_radius * _MM, b.outer_groove_radius * _MM
    r_outside, _, _, r_bore = _ring_radii(b)
    half_width = 0.5 * (b.width * _MM if b.width else 1.6 * b.ball_diameter * _MM)
    u = (math.sin(alpha), math.cos(alpha))
    inner_contact = (-rb * u[0], rp - rb * u[1])
    outer_contact = (rb * u[0], rp + rb * u[1])
    # each groove touches the ball at its contact point: its centre lies on the contact line
    c_o = (-(r_o - rb) * u[0], rp - (r_o - rb) * u[1])
    c_i = ((r_i - rb) * u[0], rp + (r_i - rb) * u[1])
    depth = 0.2 * b.ball_diameter * _MM  # shoulder height of a deep-groove ring, about 0.2 D
    land_o = min(c_o[1] + r_o - depth, outer_contact[1] - 0.05 * depth)
    land_i = max(c_i[1] - r_i + depth, inner_contact[1] + 0.05 * depth)
    gx, gy = _groove(c_o, r_o, land_o, below=False)
    outer = ([-half_width, half_width, half_width, *gx, -half_width],
             [r_outside, r_outside, land_o, *gy, land_o])
    gx, gy = _groove(c_i, r_i, land_i, below=True)
    inner = ([-half_width, half_width, half_width, *gx, -half_width],
             [r_bore, r_bore, land_i, *gy, land_i])
    return dict(centre=(0.0, rp), u=u, inner_contact=inner_contact,
                outer_contact=outer_contact, outer=outer, inner=inner, land_i=land_i,
                land_o=land_o, half_width=half_width)


#: the scale of the section beside the front view: its half (axis to outside diameter) as tall
#: as the whole front view
SECTION_SCALE = 2.0


def bearing_geometry_drawing(bearing: BallBearing, *, contact_angle: float | None = None,
                             height: int = 360) -> go.Figure:
    """The bearing's geometry with its symbols, to scale: a front view (1:1, mm) and an axial
    half-section through one ball beside it (2:1).

    The front view shows the rings, the Z balls on the pitch circle and the dimensions d_m and
    D. The section shows the ball in its grooves (radii r_i and r_o, each touching the ball
    where the contact line, at angle α to the radial plane, meets it), the two contact points
    and their distances ½(d_m ∓ D cos α) from the axis: the radii on which the rings' surface
    speeds are taken. The contact line is drawn down to the bearing axis, where the angle α is
    marked. Every label is the model's number, mm or rad.

    Parameters
    ----------
    bearing : BallBearing
        The bearing; its boundary dimensions (bore, outside diameter, width), when given, draw
        the rings, otherwise they are sketched from D.
    contact_angle : float, optional
        Contact angle α, rad, in [0, π/2); default ``bearing.contact_angle``.
    height : int, optional
        Figure height, px; default 360.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing, in mm of the front view (the section's coordinates are
        :data:`SECTION_SCALE` times its own, from the front view's bottom edge). Its traces are
        named: "ball" (the Z balls of the front view), "pitch circle", "ball (section)",
        "contact points", "contact line" and the rings.

    Raises
    ------
    TypeError
        If ``bearing`` is not a :class:`~rotorlab.bearing.geometry.BallBearing`.
    ValueError
        If ``contact_angle`` is not in [0, π/2).
    """
    alpha = _drawing_angle(bearing, contact_angle)
    b, k = bearing, SECTION_SCALE
    D, rb, rp = b.ball_diameter * _MM, 0.5 * b.ball_diameter * _MM, 0.5 * b.pitch_diameter * _MM
    r_outside, _, _, r_bore = _ring_radii(b)
    r_ci, r_co = _contact_radii(b, alpha)
    sec = _section_geometry(b, alpha)
    hw, reach = sec["half_width"], rp * math.tan(alpha)  # the contact line meets the axis
    xs = r_outside + 2.8 * D + k * max(hw + 0.9 * D, reach + 0.5 * D)  # the section's plane

    def at(x, y):  # section coordinates (mm) -> the drawing's
        return xs + k * np.asarray(x, float), -r_outside + k * np.asarray(y, float)

    sk = Sketch()
    # ---- front view: rings (to their shoulders), the pitch circle, Z balls, d_m and D
    _annulus(sk, sec["land_o"], r_outside, fill=_RING_FILL, name="outer ring")
    _annulus(sk, r_bore, sec["land_i"], fill=_RING_FILL, name="inner ring")
    sk.circle(0.0, 0.0, rp, color=COLORS["cage"], width=1.2, dash="dashdot",
              name="pitch circle")
    for j in range(b.n_balls):
        phi = 0.5 * math.pi + 2.0 * math.pi * j / b.n_balls
        sk.circle(rp * math.cos(phi), rp * math.sin(phi), rb, fill=_BALL_FILL, name="ball")
    sk.dimension(-rp, 0.0, rp, 0.0, f"<i>d</i><sub>m</sub> = {_length(2 * rp)}")
    sk.dimension(-rb, rp, rb, rp, f"<i>D</i> = {_length(D)}", offset=r_outside - rp + 0.45 * D)
    sk.label(0.0, -r_outside - 0.6 * D, f"front view: <i>Z</i> = {b.n_balls} balls")

    # ---- half-section through the top ball, at scale k
    sk.polygon(*at(*sec["outer"]), fill=_CUT_FILL, name="outer ring (section)")
    sk.polygon(*at(*sec["inner"]), fill=_CUT_FILL, name="inner ring (section)")
    cx, cy = at(*sec["centre"])
    sk.circle(float(cx), float(cy), k * rb, fill=_BALL_FILL, name="ball (section)")
    sk.line(*at([-hw - 0.6 * D, hw + 0.6 * D], [0.0, 0.0]), color=HATCH, width=1,
            dash="dashdot", name="axis")
    sk.line(*at([0.0, 0.0], [0.0, r_outside + 0.2 * D]), color=HATCH, width=1, dash="dashdot")
    (ix, iy), (ox, oy) = (at(*p) for p in (sec["inner_contact"], sec["outer_contact"]))
    ux, uy = sec["u"]
    top = r_outside + 0.25 * D
    sk.line(*at([-reach, (top - rp) * ux / uy], [0.0, top]), color=COLORS["defect"],
            width=1.2, dash="dash", name="contact line")
    sk.traces.append(go.Scatter(x=[float(ix), float(ox)], y=[float(iy), float(oy)],
                                mode="markers", name="contact points", hoverinfo="skip",
                                marker=dict(color=COLORS["defect"], size=8)))
    xp, y_axis = at(-reach, 0.0)
    xp, y_axis, rho = float(xp), float(y_axis), 0.5 * k * r_bore
    if alpha > 1e-3:
        sk.arc(xp, y_axis, rho, 0.5 * math.pi - alpha, 0.5 * math.pi, color=COLORS["defect"])
    sk.line([xp, xp], [y_axis, y_axis + 1.2 * rho], color=HATCH, width=1)
    sk.label(xp + rho * math.sin(alpha) + 0.3 * D, y_axis + 0.45 * rho,
             f"<i>α</i> = {alpha:.3g} rad", color=COLORS["defect"], anchor="left")
    left, right = float(at(-hw - 0.9 * D, 0.0)[0]), float(at(hw + 0.9 * D, 0.0)[0])
    sk.dimension(float(ix), y_axis, float(ix), float(iy),
                 f"½(<i>d</i><sub>m</sub> − <i>D</i> cos <i>α</i>)<br>= {_length(r_ci)}",
                 offset=float(ix) - left, color=COLORS["inner"])
    sk.dimension(float(ox), y_axis, float(ox), float(oy),
                 f"½(<i>d</i><sub>m</sub> + <i>D</i> cos <i>α</i>)<br>= {_length(r_co)}",
                 offset=float(ox) - right, color=COLORS["outer"])
    sk.label(float(cx), -r_outside - 0.6 * D, f"section through a ball ({k:g}:1)")
    sk.label(float(ox) + 0.25 * D, float(oy) + 0.45 * D, "outer contact", anchor="left",
             size=11)
    sk.label(float(ix) + 0.25 * D, float(iy) - 0.45 * D, "inner contact", anchor="left",
             size=11)
    for name, side, y, r in (("o", -1.0, r_outside + 0.45 * D, b.outer_groove_radius),
                             ("i", 1.0, r_bore - 0.5 * D, b.inner_groove_radius)):
        lx, ly = at(0.1 * side * hw, y)  # on the side the contact line leaves free
        sk.label(float(lx), float(ly), f"groove radius <i>r</i><sub>{name}</sub> = "
                 f"{_length(r * _MM)}", size=11, anchor="left" if side > 0 else "right")
    xrange = (-r_outside - 0.3 * D, right + 1.8 * D)
    yrange = (-r_outside - 1.1 * D, r_outside + 1.3 * D)
    return sk.figure(height=height, xrange=xrange, yrange=yrange)


def _nice_floor(x: float) -> float:
    """The largest of 1, 2, 5 × 10ⁿ that is ≤ x."""
    decade = 10.0 ** math.floor(math.log10(x))
    for m in (5.0, 2.0, 1.0):
        if m * decade <= x:
            return m * decade
    return decade


def _sector(sk: Sketch, r0: float, r1: float, x_left: float, x_right: float, *, fill: str,
            name: str) -> None:
    """The part of a ring between radii r0 < r1 (mm, about the origin) that lies over
    x_left < x < x_right near the top, filled."""
    start = 0.5 * math.pi - math.asin(x_right / r1)
    stop = 0.5 * math.pi - math.asin(x_left / r1)
    t1 = np.linspace(start, stop, 41)
    t0 = np.linspace(0.5 * math.pi - math.asin(x_left / r0),
                     0.5 * math.pi - math.asin(x_right / r0), 41)
    sk.polygon(np.r_[r1 * np.cos(t1), r0 * np.cos(t0)], np.r_[r1 * np.sin(t1), r0 * np.sin(t0)],
               fill=fill, name=name)


def rolling_velocity_drawing(bearing: BallBearing, speed: float, *,
                             contact_angle: float | None = None,
                             height: int = 340) -> go.Figure:
    """The velocities of one ball rolling without slip between a turning inner ring and an
    outer ring at rest, to scale: the geometry in mm, the velocity arrows in proportion.

    The view is the top ball of a front view, turned so that the inner ring's top moves to the
    right. At the inner contact, ½(d_m − D cos α) from the axis, the ball moves with the inner
    ring's surface, v_i = ω_i·½(d_m − D cos α); at the outer contact it is at rest with the
    outer ring, which makes that point the ball's instantaneous centre. The ball's velocities
    grow linearly between the two, so its centre, midway, moves at v_i / 2: the cage speed.
    The cage arrow is the model's (:func:`~rotorlab.bearing.kinematics.bearing_frequencies`),
    not drawn as half of the inner one; a scale arrow gives the velocity scale.

    Parameters
    ----------
    bearing : BallBearing
        The bearing.
    speed : float
        Inner-ring speed ω_i, rad/s, > 0 and at most 1e7.
    contact_angle : float, optional
        Contact angle α, rad, in [0, π/2); default ``bearing.contact_angle``.
    height : int, optional
        Figure height, px; default 340.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing, in mm. Its arrows are annotations coloured by part: the inner ring's
        and the cage's with their tails at x = 0, the scale arrow (black) beside them; an
        arrow's length in mm is its velocity in m/s times the same scale.

    Raises
    ------
    TypeError
        If ``bearing`` is not a :class:`~rotorlab.bearing.geometry.BallBearing`.
    ValueError
        If ``speed`` is not in (0, 1e7] rad/s or ``contact_angle`` not in [0, π/2).
    """
    alpha = _drawing_angle(bearing, contact_angle)
    w = v.bounded("speed", speed, v.MAX_SPEED, "rad/s", kind="positive")
    b = bearing
    D, rb, rp = b.ball_diameter * _MM, 0.5 * b.ball_diameter * _MM, 0.5 * b.pitch_diameter * _MM
    r_ci, r_co = _contact_radii(b, alpha)
    f = bearing_frequencies(b, w, 0.0, contact_angle=alpha)
    v_inner = w * r_ci / _MM                                   # m/s, the inner ring's surface
    v_cage = 2.0 * math.pi * float(f.cage_hz) * rp / _MM       # m/s, the ball centre
    scale = 2.0 * D / v_inner                                  # mm of arrow per m/s
    r_low = max(r_ci - 0.5 * D, 0.5 * r_ci)                  # the inner ring shown down to here
    x_right = min(1.4 * D, 0.9 * r_low)                         # the rings shown over |x| < it
    x_left = -x_right
    sk = Sketch()
    _sector(sk, r_co, r_co + 0.5 * D, x_left, x_right, fill=_RING_FILL,
            name="outer ring (at rest)")
    _sector(sk, r_low, r_ci, x_left, x_right, fill=_RING_FILL, name="inner ring")
    sk.arc(0.0, 0.0, rp, 0.5 * math.pi - math.asin(x_right / rp),
           0.5 * math.pi - math.asin(x_left / rp), color=COLORS["cage"], width=1.2,
           dash="dashdot")
    sk.circle(0.0, rp, rb, fill=_BALL_FILL, name="ball")
    sk.line([0.0, 0.0], [r_ci - 0.3 * D, r_co + 0.3 * D], color=HATCH, width=1, dash="dashdot")
    # the velocity profile across the ball: zero at the outer contact, v_i at the inner one
    sk.line([0.0, scale * v_inner], [r_co, r_ci], color=HATCH, width=1.2, dash="dash",
            name="velocity profile")
    sk.traces.append(go.Scatter(x=[0.0, 0.0], y=[r_ci, r_co], mode="markers",
                                name="contact points", hoverinfo="skip",
                                marker=dict(color=COLORS["defect"], size=8)))
    sk.arrow(0.0, r_ci, scale * v_inner, r_ci, color=COLORS["inner"], width=2.5)
    sk.arrow(0.0, rp, scale * v_cage, rp, color=COLORS["cage"], width=2.5)
    sk.label(scale * v_inner + 0.15 * D, r_ci,
             f"<i>v</i><sub>i</sub> = <i>ω</i><sub>i</sub>·½(<i>d</i><sub>m</sub> − <i>D</i> cos "
             f"<i>α</i>) = {v_inner:.3g} m/s", color=COLORS["inner"], anchor="left")
    sk.label(scale * v_cage + 0.15 * D, rp,
             f"<i>v</i><sub>c</sub> = {v_cage:.3g} m/s = <i>v</i><sub>i</sub>/2: "
             "ball centre and cage", color=COLORS["cage"], anchor="left")
    sk.label(x_right + 0.2 * D, r_co, "outer ring at rest: <i>v</i> = 0 at the outer "
             "contact,<br>the ball's instantaneous centre", color=COLORS["outer"],
             anchor="left")
    bar = _nice_floor(v_inner)
    x_bar, y_bar = x_right + 0.4 * D, r_ci - 0.7 * D
    sk.arrow(x_bar, y_bar, x_bar + scale * bar, y_bar, color=INK, width=1.5)
    sk.label(x_bar + scale * bar + 0.15 * D, y_bar, f"velocity scale: {bar:g} m/s",
             anchor="left", size=11)
    cage_rpm = to_rpm(2.0 * math.pi * float(f.cage_hz))
    y_text = y_bar - 0.5 * D
    sk.label(x_bar, y_text,
             f"inner ring <i>ω</i><sub>i</sub> = {to_rpm(w):.4g} rpm; cage <i>ω</i><sub>c</sub>"
             f" = <i>v</i><sub>c</sub>/(½<i>d</i><sub>m</sub>) = {cage_rpm:.4g} rpm",
             anchor="left", size=12)
    xrange = (x_left - 0.2 * D, 2.0 * D + 5.2 * D)
    yrange = (min(y_text, r_low) - 0.4 * D, r_co + 0.7 * D)
    return sk.figure(height=height, xrange=xrange, yrange=yrange)
