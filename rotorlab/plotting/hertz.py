"""Figures for Hertz point contact: ellipses to scale, pressure profiles, load–deflection,
and the drawings of a ball in its grooves and of a contact ellipse."""

from __future__ import annotations

import numpy as np
import plotly.graph_objects as go
from plotly.subplots import make_subplots

from ..bearing.geometry import BallBearing
from ..bearing.hertz import ContactUnderLoad, PointContact, series_stiffness
from .drawing import HATCH, Sketch
from .theme import COLORS, apply_theme, update_traces_in_place

_THETA = np.linspace(0.0, 2.0 * np.pi, 121)
_UM = 1e6  # m -> µm
_GPA = 1e-9  # Pa -> GPa


def _trace_data(inner: PointContact, outer: PointContact, load: float) -> list[dict]:
    li, lo = inner.under_load(load), outer.under_load(load)
    data = []
    # 1) ellipses to scale: semi-minor b along x (rolling), semi-major a along y
    for c in (li, lo):
        data.append(dict(x=c.semi_minor * np.cos(_THETA) * _UM,
                         y=c.semi_major * np.sin(_THETA) * _UM))
    # 2) pressure along the major axis (y) for both contacts
    for c in (li, lo):
        y = np.linspace(-1.0, 1.0, 101) * c.semi_major
        data.append(dict(x=y * _UM, y=c.pressure(0.0, y) * _GPA))
    # 3) load–deflection up to twice the chosen load (at least 100 N)
    w = np.linspace(0.0, max(2.0 * load, 100.0), 121)
    k_series = series_stiffness(inner.stiffness, outer.stiffness)
    for k in (inner.stiffness, outer.stiffness, k_series):
        data.append(dict(x=(w / k) ** (2.0 / 3.0) * _UM, y=w))
    d_now = (load / k_series) ** (2.0 / 3.0) if load > 0 else 0.0
    data.append(dict(x=[d_now * _UM], y=[load]))
    return data


def hertz_figure(inner: PointContact, outer: PointContact, load: float, *, fig=None):
    """Three panels for the inner and outer contact of one ball under a load.

    The contact ellipses to scale (µm), the Hertz pressure along the major axis (GPa) and the
    load–deflection curves W(δ) of each contact and of the ball between both races (up to
    twice ``load``, at least 100 N).

    Parameters
    ----------
    inner, outer : PointContact
        The inner- and outer-race contacts of one ball (scalar geometry), e.g. from
        :func:`rotorlab.hertz_contact`.
    load : float
        Ball load W, N, in [0, 1e12] (see :meth:`~rotorlab.bearing.PointContact.under_load`).
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure (``fig`` itself when given and compatible).
    """
    data = _trace_data(inner, outer, load)
    if fig is not None and len(fig.data) == len(data):
        update_traces_in_place(fig, data)
        return fig
    fig = make_subplots(
        rows=1, cols=3, horizontal_spacing=0.09,
        subplot_titles=("Contact ellipses (to scale)", "Pressure along the major axis",
                        "Load–deflection W = K δ<sup>1.5</sup>"),
    )
    names = ["inner race", "outer race"]
    for i, race in enumerate(("inner", "outer")):
        fig.add_trace(go.Scatter(mode="lines", name=names[i], legendgroup=race,
                                 line=dict(color=COLORS[race], width=2), **data[i]), 1, 1)
    for i, race in enumerate(("inner", "outer")):
        fig.add_trace(go.Scatter(mode="lines", name=names[i], legendgroup=race, showlegend=False,
                                 line=dict(color=COLORS[race], width=2), **data[2 + i]), 1, 2)
    for i, (race, label) in enumerate((("inner", "inner contact"), ("outer", "outer contact"),
                                       ("series", "ball between both races"))):
        fig.add_trace(go.Scatter(mode="lines", name=label, legendgroup=race,
                                 showlegend=race == "series",
                                 line=dict(color=COLORS[race], width=2,
                                           dash="solid" if race == "series" else "dot"),
                                 **data[4 + i]), 1, 3)
    fig.add_trace(go.Scatter(mode="markers", name="chosen load", showlegend=False,
                             marker=dict(color="black", size=9), **data[7]), 1, 3)
    fig.update_xaxes(title_text="x (rolling direction), µm", row=1, col=1)
    fig.update_yaxes(title_text="y (across the groove), µm", row=1, col=1,
                     scaleanchor="x", scaleratio=1)
    fig.update_xaxes(title_text="y, µm", row=1, col=2)
    fig.update_yaxes(title_text="p, GPa", row=1, col=2, rangemode="tozero")
    fig.update_xaxes(title_text="approach δ, µm", row=1, col=3, rangemode="tozero")
    fig.update_yaxes(title_text="load W, N", row=1, col=3, rangemode="tozero")
    apply_theme(fig, height=460)
    # the subplot titles sit where the theme puts the legend: move the legend below
    fig.update_layout(legend=dict(orientation="h", yanchor="top", y=-0.2, x=0.0),
                      margin=dict(b=90))
    return fig


def approximation_error_figure(curvature_ratio, exact, approximate, *, fig=None):
    """Relative error (%) of the Brewe–Hamrock fits against the exact solution.

    Over a range of curvature ratios.

    Parameters
    ----------
    curvature_ratio : array_like
        (n,) curvature ratios R_y/R_x, dimensionless (the x axis, logarithmic).
    exact, approximate : tuple of array_like
        (k, ℱ, ℰ) tuples of (n,) arrays: the exact and the curve-fit solutions, e.g. from
        :func:`rotorlab.ellipticity_exact` and :func:`rotorlab.ellipticity_brewe_hamrock`.
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.
    """
    names = ("k (ellipticity)", "ℱ (first kind)", "ℰ (second kind)")
    data = [dict(x=curvature_ratio, y=100.0 * (np.asarray(a) / np.asarray(e) - 1.0))
            for e, a in zip(exact, approximate, strict=True)]
    if fig is not None and len(fig.data) == 3:
        update_traces_in_place(fig, data)
        return fig
    fig = go.Figure([go.Scatter(mode="lines", name=n, **d) for n, d in zip(names, data,
                                                                            strict=True)])
    fig.update_xaxes(type="log", title_text="curvature ratio R<sub>y</sub>/R<sub>x</sub>")
    fig.update_yaxes(title_text="Brewe–Hamrock error, %")
    return apply_theme(fig, height=360)


# --------------------------------------------------------------------------- drawings
_MM = 1e3  # m -> mm
_BALL_FILL = "rgba(255, 127, 14, 0.25)"
_PRESSURE_FILL = "rgba(31, 119, 180, 0.18)"


def _check_height(height) -> int:
    if isinstance(height, bool) or not isinstance(height, int | np.integer):
        raise TypeError(f"height must be an integer number of pixels, got {height!r}")
    if not 150 <= height <= 1200:
        raise ValueError(f"height={height} px: a drawing's height must lie in [150, 1200] px")
    return int(height)


def _groove_arc(center, radius, depth, bottom: bool):
    """The groove cut of a ring: the arc of the groove circle below (inner ring) or above
    (outer ring) its centre, down to ``depth`` from the groove bottom, mm."""
    phi = np.arccos(1.0 - depth / radius)  # half the arc's angle, seen from the centre
    mid = -0.5 * np.pi if bottom else 0.5 * np.pi
    t = np.linspace(mid + phi, mid - phi, 61)  # from the right (inner) / left (outer) end
    return center[0] + radius * np.cos(t), center[1] + radius * np.sin(t)


def ball_groove_drawing(bearing: BallBearing, *, height: int = 440) -> go.Figure:
    """A ball in its two grooves: the bearing's half cross-section, to scale, with the
    symbols of Hertz contact theory.

    The section lies in a plane through the bearing axis, which runs horizontally d_m/2 below
    the ball centre (the drawing shows the rings from bore to outside diameter and says how
    far the axis is). It shows the inner and outer ring with their grooves of radii r_i, r_o
    about the groove centres O_i, O_o, the ball of diameter D on the pitch circle d_m, the
    contact line through the ball centre at the contact angle α from the radial direction,
    and the transverse direction y of the contact (the rolling direction x is normal to the
    section). The ball touches both grooves on the contact line, the geometry the Hertz
    curvatures assume; the diametral clearance (tens of µm) is too small to be seen and is
    only stated. A note below gives the conformities f = r/D and the osculations D/(2r). The
    shoulder height (a fifth of D above the groove bottom, or enough to hold the contact) is
    a drawing choice; the rings' bore, outside diameter and width are the bearing's when it
    has them (else 0.35·D of ring beyond the grooves and a width of 1.6·D).

    Parameters
    ----------
    bearing : BallBearing
        The bearing, e.g. ``rotorlab.bearing("6206")``; drawn in mm.
    height : int, optional
        Figure height, px, in [150, 1200] (default 440).

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing, equal scales on both axes, lengths in mm.

    Raises
    ------
    TypeError
        If ``bearing`` is not a :class:`~rotorlab.BallBearing` or ``height`` not an integer.
    ValueError
        If ``height`` lies outside [150, 1200] px.
    """
    if not isinstance(bearing, BallBearing):
        raise TypeError(f"bearing must be a BallBearing, got {type(bearing).__name__}")
    height = _check_height(height)
    D, dm = bearing.ball_diameter * _MM, bearing.pitch_diameter * _MM
    ri, ro = bearing.inner_groove_radius * _MM, bearing.outer_groove_radius * _MM
    alpha = bearing.contact_angle
    rb = 0.5 * D
    n = np.array([np.sin(alpha), np.cos(alpha)])  # contact line, inner towards outer contact
    t = np.array([np.cos(alpha), -np.sin(alpha)])  # the contact's transverse direction y
    ball = np.array([0.0, 0.5 * dm])
    o_i, o_o = ball + (ri - rb) * n, ball - (ro - rb) * n  # groove centres
    p_i, p_o = ball - rb * n, ball + rb * n  # contact points
    width = bearing.width * _MM if bearing.width is not None else 1.6 * D

    s = Sketch()
    # the ball first: the rings' groove edges, a hair's breadth outside it, are drawn over it
    s.circle(ball[0], ball[1], rb, fill=_BALL_FILL, color=COLORS["ball"], width=2, name="ball")
    edges, floors = [], []
    for race, center, radius in (("inner", o_i, ri), ("outer", o_o, ro)):
        # the shoulder: D/5 above the groove bottom, or enough to hold the contact point
        depth = min(max(0.2 * D, radius * (1.0 - np.cos(alpha)) + 0.1 * D), 0.9 * radius)
        gx, gy = _groove_arc(center, radius, depth, bottom=race == "inner")
        half = max(0.5 * width, abs(gx[0] - center[0]) + 0.1 * D)
        left, right = center[0] - half, center[0] + half
        if race == "inner":
            floor = (0.5 * bearing.bore * _MM if bearing.bore is not None
                     else center[1] - radius - 0.35 * D)
            xs = [left, right, right, *gx, left]
            ys = [floor, floor, gy[0], *gy, gy[-1]]
        else:
            floor = (0.5 * bearing.outside_diameter * _MM if bearing.outside_diameter
                     is not None else center[1] + radius + 0.35 * D)
            xs = [left, left, *gx, right, right]
            ys = [floor, gy[0], *gy, gy[-1], floor]
        s.polygon(xs, ys, fill=COLORS["ring"], name=f"{race} ring")
        edges += [left, right]
        floors.append(floor)
    left, right = min(edges), max(edges)

    # the pitch line, the radial direction and the contact line
    s.line([left - 0.1 * D, right + 0.1 * D], [ball[1], ball[1]], dash="dash", width=1,
           color=HATCH, name="pitch line")
    s.label(left - 0.1 * D, ball[1], f"pitch circle<br><i>d</i><sub>m</sub> = {dm:.2f} mm",
            anchor="right", shift=(-4, 0))
    s.annotations[-1]["align"] = "right"
    s.arrow(left - 0.3 * D, ball[1] - 0.25 * D, left - 0.3 * D, ball[1] - 0.75 * D)
    s.label(left - 0.3 * D, ball[1] - 0.5 * D, f"to the axis:<br>{0.5 * dm:.2f} mm",
            anchor="right", shift=(-6, 0))
    s.annotations[-1]["align"] = "right"
    s.line([0.0, 0.0], [ball[1], ball[1] + 1.3 * rb], dash="dot", width=1, name="radial")
    ends = np.array([p_i - 0.3 * rb * n, p_o + 0.3 * rb * n])
    s.line(ends[:, 0], ends[:, 1], dash="dashdot", width=1.2, color=COLORS["series"],
           name="contact line")
    if alpha > 0.0:
        s.arc(ball[0], ball[1], 1.15 * rb, 0.5 * np.pi - alpha, 0.5 * np.pi,
              color=COLORS["series"])
    s.label(ball[0] + 1.2 * rb * np.sin(0.5 * alpha), ball[1] + 1.35 * rb, "<i>α</i>",
            color=COLORS["series"], anchor="left")

    # the groove centres, each marked with a small cross, and a pointer to them
    c = 0.05 * D
    for x, y in (o_i, o_o):
        s.line([x - c, x + c], [y, y], width=1.5).line([x, x], [y - c, y + c], width=1.5)
    s.arrow(right + 0.1 * D, ball[1] + 0.12 * D, 0.5 * (o_i[0] + o_o[0]) + 1.5 * c,
            0.5 * (o_i[1] + o_o[1]) + 0.5 * c, width=1.2)
    s.label(right + 0.1 * D, ball[1] + 0.12 * D,
            "groove centres<br>O<sub>i</sub>, O<sub>o</sub>", anchor="left", shift=(4, 0))
    s.annotations[-1]["align"] = "left"

    # dimensions: D across the ball, r_i and r_o along the contact line
    s.dimension(-rb, ball[1] - 0.2 * rb, rb, ball[1] - 0.2 * rb, f"<i>D</i> = {D:.2f} mm")
    s.dimension(*o_i, *p_i, f"<i>r</i><sub>i</sub> = {ri:.2f} mm", offset=0.35 * rb)
    s.dimension(*o_o, *p_o, f"<i>r</i><sub>o</sub> = {ro:.2f} mm", offset=0.35 * rb)

    # the contact's transverse direction y at the inner contact (x is normal to the page)
    s.arrow(*p_i, *(p_i + 0.9 * rb * t), color=COLORS["inner"])
    s.label(*(p_i + 0.9 * rb * t), "<i>y</i>", color=COLORS["inner"], shift=(8, -8))
    s.label(*p_i, "<i>x</i> ⊙", color=COLORS["inner"], shift=(-16, -12))

    # what the drawing cannot show at this scale, and the dimensionless groove numbers
    note = "<br>".join([
        (f"<b>{bearing.name}</b>: " if bearing.name else "") + f"Z = {bearing.n_balls} balls",
        f"contact angle <i>α</i> = {alpha:.3f} rad ({np.degrees(alpha):.1f}°)",
        f"conformity <i>f</i> = <i>r</i>/<i>D</i>: {bearing.inner_conformity:.3f} (inner), "
        f"{bearing.outer_conformity:.3f} (outer)",
        f"osculation <i>D</i>/(2<i>r</i>): {bearing.inner_osculation:.3f}, "
        f"{bearing.outer_osculation:.3f}",
        f"clearance <i>P</i><sub>d</sub> = {bearing.clearance * 1e6:.0f} µm"
        + (" (not drawn: too small to see)" if bearing.clearance else ""),
        "<i>x</i>: rolling direction, out of the page",
    ])
    bottom, top = min(floors), max(floors)
    s.label(left - 1.25 * D, bottom - 0.12 * D, note, anchor="left", size=12)
    s.annotations[-1].update(align="left", yanchor="top")
    return s.figure(height=height, xrange=(left - 1.3 * D, right + 1.3 * D),
                    yrange=(bottom - 0.75 * D, top + 0.1 * D))


def contact_ellipse_drawing(contact: ContactUnderLoad, *, title: str | None = None,
                            height: int = 340) -> go.Figure:
    """The contact ellipse of a loaded Hertz contact, to scale, with its semi-axes and the
    pressure along both axes.

    The ellipse lies in the contact plane with its major axis (semi-axis a, along the
    transverse direction y) horizontal and its minor axis (semi-axis b, along the rolling
    direction x) vertical, drawn in µm. Above it, the Hertz pressure
    p = p₀ √(1 − x²/b² − y²/a²) along the major axis (x = 0); to its right, along the minor
    axis (y = 0). Both profiles are computed with :meth:`ContactUnderLoad.pressure` and drawn
    to one pressure scale of their own (p₀ as 0.45·a), so the two show the same p₀ and how
    much steeper the pressure falls across the rolling direction.

    Parameters
    ----------
    contact : ContactUnderLoad
        A contact under one positive scalar load, e.g.
        ``rotorlab.hertz_contact(b, "inner").under_load(200.0)``.
    title : str, optional
        Figure title (default: the load and p₀).
    height : int, optional
        Figure height, px, in [150, 1200] (default 340).

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing, equal scales on both axes, lengths in µm.

    Raises
    ------
    TypeError
        If ``contact`` is not a :class:`~rotorlab.bearing.ContactUnderLoad` or ``height`` not an
        integer.
    ValueError
        If ``contact`` is under an array of loads or under no load (no ellipse), or
        ``height`` lies outside [150, 1200] px.
    """
    if not isinstance(contact, ContactUnderLoad):
        raise TypeError(f"contact must be a ContactUnderLoad (PointContact.under_load(W)), "
                        f"got {type(contact).__name__}")
    if np.ndim(contact.load) != 0 or np.ndim(contact.semi_major) != 0:
        raise ValueError(f"contact: it is under the loads {np.ravel(contact.load)[:3]}...; a "
                         "drawing needs one contact under one scalar load")
    if not contact.load > 0.0:
        raise ValueError(f"contact: its load is {float(contact.load):.6g} N; a contact under no "
                         "load has no ellipse to draw (give a load > 0)")
    height = _check_height(height)
    a, b = contact.semi_major * _UM, contact.semi_minor * _UM
    p0 = contact.max_pressure
    scale = 0.45 * a / p0  # µm of drawing per Pa
    s = Sketch()
    s.ellipse(0.0, 0.0, a, b, fill=_PRESSURE_FILL, color=COLORS["inner"], width=2,
              name="contact ellipse")
    s.line([-1.2 * a, 1.2 * a], [0.0, 0.0], dash="dashdot", width=1, color=HATCH)
    s.line([0.0, 0.0], [-b - 0.12 * a, b + 0.12 * a], dash="dashdot", width=1, color=HATCH)
    s.arrow(1.2 * a, 0.0, 1.32 * a, 0.0)
    s.label(1.32 * a, 0.0, "<i>y</i>", shift=(0, 12))
    s.arrow(0.0, b + 0.12 * a, 0.0, b + 0.2 * a)
    s.label(0.0, b + 0.2 * a, "<i>x</i> (rolling)", anchor="left", shift=(6, 0))

    # the semi-axes
    s.dimension(0.0, 0.0, a, 0.0, f"<i>a</i> = {a:.3g} µm")
    s.dimension(0.0, 0.0, 0.0, b, "")
    s.label(-0.02 * a, 0.5 * b, f"<i>b</i> = {b:.3g} µm", anchor="right")

    # the pressure along the major axis (above) and along the minor axis (to the right)
    base = b + 0.3 * a
    y = np.linspace(-a, a, 121)
    p_y = contact.pressure(0.0, y / _UM)
    s.polygon(y, base + scale * p_y, fill=_PRESSURE_FILL, color=COLORS["inner"], width=2,
              name="pressure along y")
    s.line([-a, a], [base, base], width=1.5)
    for end in (-a, a):
        s.line([end, end], [0.0, base], dash="dot", width=1, color=HATCH)
    s.label(0.0, base + scale * p0, f"<i>p</i><sub>0</sub> = {p0 * 1e-6:.4g} MPa",
            shift=(0, 12))
    s.label(-a, base + 0.5 * scale * p0, "<i>p</i> along <i>y</i> (<i>x</i> = 0)",
            anchor="right", shift=(-4, 0))
    side = 1.45 * a
    x = np.linspace(-b, b, 61)
    p_x = contact.pressure(x / _UM, 0.0)
    s.polygon(side + scale * p_x, x, fill=_PRESSURE_FILL, color=COLORS["inner"], width=2,
              name="pressure along x")
    s.line([side, side], [-b, b], width=1.5)
    s.label(side + scale * p0, 0.0, "<i>p</i> along <i>x</i><br>(<i>y</i> = 0)",
            anchor="left", shift=(6, 0))
    s.annotations[-1]["align"] = "left"
    s.label(0.0, -b - 0.12 * a, "<i>p</i> = <i>p</i><sub>0</sub> √(1 − <i>x</i>²/<i>b</i>² − "
            "<i>y</i>²/<i>a</i>²), pressure drawn to its own scale", shift=(0, -6), size=12)
    if title is None:
        title = (f"Contact ellipse to scale (µm) under W = {contact.load:.4g} N, "
                 f"a/b = {a / b:.3g}")
    return s.figure(height=height, title=title, xrange=(-1.75 * a, 2.5 * a),
                    yrange=(-b - 0.25 * a, base + scale * p0 + 0.2 * a))
