"""Figures for the Jeffcott rotor: unbalance response against speed, the orbit, and drawings
of the rotor (C, G, e and the phase at one speed) and of its supports.

Inputs are SI (a :class:`~rotorlab.rotor.jeffcott.JeffcottRotor`, speeds in rad/s); the
figures show rpm, µm (or multiples of the eccentricity e), degrees and N.
"""

from __future__ import annotations

import math

import numpy as np
import plotly.graph_objects as go
from plotly.subplots import make_subplots

from .. import _validate as v
from ..rotor.jeffcott import JeffcottRotor
from ..units import to_rpm
from .drawing import HATCH, Sketch
from .theme import COLORS, apply_theme, update_traces_in_place

_UM = 1e6  # m -> µm
# colours by role (the theme has no x/y roles yet: reuse the inner/outer pair)
_X, _Y = COLORS["inner"], COLORS["outer"]
_CRITICAL, _ORBIT_SPEED = COLORS["approx"], COLORS["ball"]
_UNITS = ("µm", "e")
_N_PANELS = 3


def _critical_list(rotor: JeffcottRotor):
    """[(label, speed in rad/s)]: one critical speed when isotropic, two when not."""
    wx, wy = rotor.critical_speeds
    if math.isclose(wx, wy, rel_tol=1e-9):
        return [("ω<sub>c</sub>", wx)]
    return [("ω<sub>c,x</sub>", wx), ("ω<sub>c,y</sub>", wy)]


def critical_speed_markers(fig) -> list:
    """The critical-speed labels a response figure shows (one per drawn marker).

    Parameters
    ----------
    fig : plotly.graph_objects.Figure
        A figure of :func:`jeffcott_response_figure`.

    Returns
    -------
    list
        Its layout annotations named "critical".
    """
    return [a for a in fig.layout.annotations if a.name == "critical"]


def phase_lags_deg(rotor: JeffcottRotor, speeds):
    """Phase lags of x and of y behind their own component of the unbalance force.

    The components are m e Ω² along x and −i m e Ω² along y: 90° at each critical speed, 180°
    (not −180°) above it when undamped.

    Parameters
    ----------
    rotor : JeffcottRotor
        The rotor.
    speeds : float or array_like
        Shaft speeds Ω, rad/s, in [0, 1e7].

    Returns
    -------
    (lag_x, lag_y) : tuple of ndarray
        Phase lags, degrees, in [0, 180].
    """
    x, y = rotor.response(speeds)
    return (np.degrees(np.mod(-np.angle(x), 2.0 * np.pi)),
            np.degrees(np.mod(-np.angle(1j * y), 2.0 * np.pi)))


def _response_data(rotor: JeffcottRotor, speeds, amplitude_unit: str):
    w = np.asarray(speeds, dtype=float)
    x, y = rotor.response(w)
    fx, fy = rotor.transmitted_force(w)
    scale = _UM if amplitude_unit == "µm" else 1.0 / rotor.eccentricity
    rpm = to_rpm(w)
    lag_x, lag_y = phase_lags_deg(rotor, w)
    limit = rotor.eccentricity * scale
    return [
        dict(x=rpm, y=np.abs(x) * scale),
        dict(x=rpm, y=np.abs(y) * scale),
        dict(x=[rpm[0], rpm[-1]], y=[limit, limit]),
        dict(x=rpm, y=lag_x),
        dict(x=rpm, y=lag_y),
        dict(x=rpm, y=fx),
        dict(x=rpm, y=fy),
    ]


def _response_layout(rotor, speeds, log, amplitude_unit, orbit_speed):
    w = np.asarray(speeds, dtype=float)
    lo, hi = float(w.min()), float(w.max())
    shapes, labels = [], []
    inside = [(name, c) for name, c in _critical_list(rotor) if lo <= c <= hi]
    for k, (name, c) in enumerate(inside):
        for row in range(1, _N_PANELS + 1):
            yref = "y domain" if row == 1 else f"y{row} domain"
            shapes.append(dict(type="line", name="critical", xref="x" if row == 1 else f"x{row}",
                               yref=yref, x0=to_rpm(c), x1=to_rpm(c), y0=0, y1=1,
                               line=dict(color=_CRITICAL, width=1.5, dash="dash")))
        second = k == 1
        labels.append(dict(name="critical", xref="x", yref="y domain", x=to_rpm(c), y=0.97,
                           text=f" {name} = {to_rpm(c):.0f} rpm ", showarrow=False,
                           xanchor="left" if second else "right", yanchor="top",
                           bgcolor="rgba(255,255,255,0.85)", font=dict(size=11, color="#444")))
    if orbit_speed is not None and lo <= orbit_speed <= hi:
        for row in range(1, _N_PANELS + 1):
            shapes.append(dict(type="line", name="orbit speed",
                               xref="x" if row == 1 else f"x{row}",
                               yref="y domain" if row == 1 else f"y{row} domain",
                               x0=to_rpm(orbit_speed), x1=to_rpm(orbit_speed), y0=0, y1=1,
                               line=dict(color=_ORBIT_SPEED, width=2)))
    amp_title = ("amplitude, µm (0-peak)" if amplitude_unit == "µm"
                 else "amplitude / e (0-peak)")
    return shapes, labels, amp_title, ("log" if log else "linear")


def jeffcott_response_figure(rotor: JeffcottRotor, speeds, *, log: bool = False,
                             amplitude_unit: str = "µm", orbit_speed: float | None = None,
                             fig=None):
    """Unbalance response of a Jeffcott rotor over a speed range: three stacked panels.

    The panels share the speed axis (shown in rpm): the 0-peak amplitudes |X|, |Y| of the disc
    centre (µm, or in units of the eccentricity e with ``amplitude_unit="e"``) with the
    high-speed limit |X| → e; the phase lag of x and y behind the unbalance force (°); the
    dynamic force the supports transmit to ground (N). Dashed lines mark the undamped critical
    speeds (one when the supports are isotropic, two when not), a solid line ``orbit_speed``.

    Parameters
    ----------
    rotor : JeffcottRotor
        The rotor.
    speeds : array_like
        Shaft speeds, rad/s, in [0, 1e7], at least 2 values.
    log : bool, optional
        Put the amplitude and force axes on a log scale (default False).
    amplitude_unit : {"µm", "e"}, optional
        Amplitudes in µm (default) or in units of the eccentricity e (which must be > 0).
    orbit_speed : float, optional
        Speed marked with a solid line, rad/s (drawn when within ``speeds``); default None.
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces and markers are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.

    Raises
    ------
    ValueError
        If ``amplitude_unit`` is unknown, ``speeds`` holds fewer than 2 values, amplitudes in
        units of e are asked for with e = 0, or a speed is out of range.
    """
    if amplitude_unit not in _UNITS:
        raise ValueError(f"amplitude_unit={amplitude_unit!r}: it must be one of {_UNITS}")
    if np.size(speeds) < 2:
        raise ValueError(f"speeds must hold at least 2 values, got {np.size(speeds)}")
    if amplitude_unit == "e" and rotor.eccentricity == 0:
        raise ValueError("eccentricity=0 m: amplitudes in units of e need e > 0")
    data = _response_data(rotor, speeds, amplitude_unit)
    shapes, labels, amp_title, axis_type = _response_layout(rotor, speeds, log,
                                                            amplitude_unit, orbit_speed)
    if fig is not None and len(fig.data) == len(data):
        update_traces_in_place(fig, data)
        titles = [a for a in fig.layout.annotations if a.name != "critical"]
        fig.layout.shapes = shapes
        fig.layout.annotations = [*titles, *labels]
        fig.update_yaxes(type=axis_type, title_text=amp_title, row=1, col=1)
        fig.update_yaxes(type=axis_type, row=3, col=1)
        return fig

    fig = make_subplots(
        rows=3, cols=1, shared_xaxes=True, vertical_spacing=0.07,
        subplot_titles=("Amplitude of the disc centre", "Phase lag behind the unbalance",
                        "Force transmitted to ground (both supports)"),
    )
    style = dict(mode="lines", hovertemplate="%{x:.0f} rpm: %{y:.4g}<extra>%{fullData.name}"
                                             "</extra>")
    fig.add_trace(go.Scatter(name="x", legendgroup="x", line=dict(color=_X, width=2),
                             **style, **data[0]), 1, 1)
    fig.add_trace(go.Scatter(name="y", legendgroup="y", line=dict(color=_Y, width=2, dash="dot"),
                             **style, **data[1]), 1, 1)
    fig.add_trace(go.Scatter(name="high-speed limit e", line=dict(color=_CRITICAL, width=1,
                                                                   dash="dot"),
                             **style, **data[2]), 1, 1)
    fig.add_trace(go.Scatter(name="x", legendgroup="x", showlegend=False,
                             line=dict(color=_X, width=2), **style, **data[3]), 2, 1)
    fig.add_trace(go.Scatter(name="y", legendgroup="y", showlegend=False,
                             line=dict(color=_Y, width=2, dash="dot"), **style, **data[4]), 2, 1)
    fig.add_trace(go.Scatter(name="x", legendgroup="x", showlegend=False,
                             line=dict(color=_X, width=2), **style, **data[5]), 3, 1)
    fig.add_trace(go.Scatter(name="y", legendgroup="y", showlegend=False,
                             line=dict(color=_Y, width=2, dash="dot"), **style, **data[6]), 3, 1)
    fig.update_yaxes(title_text=amp_title, type=axis_type, row=1, col=1)
    fig.update_yaxes(title_text="phase lag, °", range=[0, 180], tickvals=[0, 45, 90, 135, 180],
                     row=2, col=1)
    fig.update_yaxes(title_text="force, N (0-peak)", type=axis_type, row=3, col=1)
    fig.update_xaxes(title_text="speed, rpm", row=3, col=1)
    fig.layout.shapes = shapes
    fig.layout.annotations = [*fig.layout.annotations, *labels]
    return apply_theme(fig, height=720)


# --- orbit -------------------------------------------------------------------------------

_WHIRL_TEXT = {1: "forward whirl (counter-clockwise, with the spin)",
               -1: "backward whirl (clockwise, against the spin)",
               0: "no whirl (straight line or at rest)"}


def whirl_text(rotor: JeffcottRotor, speed: float) -> str:
    """Text naming the whirl direction of a Jeffcott rotor at one speed.

    The shaft spins counter-clockwise (from +x towards +y).

    Parameters
    ----------
    rotor : JeffcottRotor
        The rotor.
    speed : float
        Shaft speed, rad/s, in [0, 1e7].

    Returns
    -------
    str
        'forward whirl …', 'backward whirl …' or 'no whirl …'.
    """
    return _WHIRL_TEXT[int(rotor.whirl(float(speed)))]


def _positions(rotor: JeffcottRotor, speed: float, phase: float):
    """Disc centre C and mass centre G (µm) at the shaft angle ``phase`` = Ωt (rad)."""
    x, y = rotor.response(float(speed))
    e = np.exp(1j * phase)
    cx, cy = float(np.real(x * e)) * _UM, float(np.real(y * e)) * _UM
    ecc = rotor.eccentricity * _UM
    return (cx, cy), (cx + ecc * math.cos(phase), cy + ecc * math.sin(phase))


def _marker_data(rotor, speed, phase):
    (cx, cy), (gx, gy) = _positions(rotor, speed, phase)
    return [dict(x=[cx, gx], y=[cy, gy]), dict(x=[cx], y=[cy]), dict(x=[gx], y=[gy])]


def _orbit_layout(rotor: JeffcottRotor, speed: float):
    ox, oy = rotor.orbit(float(speed), 181)
    ox, oy = ox * _UM, oy * _UM
    reach = float(np.max(np.hypot(ox, oy))) + rotor.eccentricity * _UM
    reach = 1.15 * reach if reach > 0 else 1.0
    arrows = []
    span = float(np.ptp(ox) + np.ptp(oy))
    if span > 1e-9 * reach:  # an arrow along the orbit in the direction of motion
        i0, i1 = 84, 96  # half a revolution after the markers' start (θ = π)
        arrows.append(dict(name="whirl", x=ox[i1], y=oy[i1], ax=ox[i0], ay=oy[i0],
                           xref="x", yref="y", axref="x", ayref="y", text="",
                           showarrow=True, arrowhead=3, arrowsize=1.4, arrowwidth=2,
                           arrowcolor="#333"))
    title = f"Orbit at {to_rpm(float(speed)):.0f} rpm<br>{whirl_text(rotor, speed)}"
    return dict(x=ox, y=oy), reach, arrows, title


def orbit_figure(rotor: JeffcottRotor, speed: float, *, phase: float = 0.0, fig=None):
    """The orbit of the disc centre C over one revolution, in µm with equal axes.

    With markers for C and the mass centre G (a distance e from C, along the unbalance) at
    the shaft angle ``phase`` = Ωt, an arrow in the direction of whirl and the whirl direction
    in the title. Animate with :func:`orbit_marker`.

    Parameters
    ----------
    rotor : JeffcottRotor
        The rotor.
    speed : float
        Shaft speed Ω, rad/s, 0 or in [1e-23, 1e7].
    phase : float, optional
        Shaft angle Ωt of the markers, rad; default 0.
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.
    """
    orbit, reach, arrows, title = _orbit_layout(rotor, speed)
    data = [orbit, dict(x=[0.0], y=[0.0]), *_marker_data(rotor, speed, phase)]
    rng = [-reach, reach]
    if fig is not None and len(fig.data) == len(data):
        update_traces_in_place(fig, data)
        fig.layout.annotations = arrows
        fig.update_layout(title_text=title)
        fig.update_xaxes(range=rng)
        fig.update_yaxes(range=rng)
        return fig
    fig = go.Figure([
        go.Scatter(mode="lines", name="orbit of the disc centre C",
                   line=dict(color=COLORS["inner"], width=2), hoverinfo="skip", **data[0]),
        go.Scatter(mode="markers", name="bearing centre line", hoverinfo="skip",
                   marker=dict(symbol="cross-thin", size=14, line=dict(width=2, color="#555")),
                   **data[1]),
        go.Scatter(mode="lines", name="eccentricity e (C→G)", hoverinfo="skip",
                   line=dict(color=COLORS["ball"], width=2), **data[2]),
        go.Scatter(mode="markers", name="disc centre C",
                   marker=dict(color=COLORS["inner"], size=11), **data[3]),
        go.Scatter(mode="markers", name="mass centre G",
                   marker=dict(color=COLORS["ball"], size=9, symbol="diamond"), **data[4]),
    ])
    fig.update_xaxes(title_text="x, µm", range=rng, constrain="domain")
    fig.update_yaxes(title_text="y, µm", range=rng, scaleanchor="x", scaleratio=1,
                     constrain="domain")
    fig.layout.annotations = arrows
    apply_theme(fig, height=460, title=title)
    fig.update_layout(title_font_size=13, legend=dict(y=-0.2, yanchor="top"),
                      margin=dict(t=70, b=110))
    return fig


def orbit_marker(rotor: JeffcottRotor, speed: float, phase: float, fig) -> None:
    """Move the markers of an :func:`orbit_figure` to another shaft angle.

    Only the three marker traces change (what an animation frame sends).

    Parameters
    ----------
    rotor : JeffcottRotor
        The rotor of the figure.
    speed : float
        Shaft speed Ω, rad/s, in [0, 1e7].
    phase : float
        Shaft angle Ωt, rad.
    fig : plotly.graph_objects.Figure
        The figure of :func:`orbit_figure`, updated in place.
    """
    _update_tail(fig, _marker_data(rotor, speed, phase))


def _update_tail(fig, data: list[dict]) -> None:
    """Update the last ``len(data)`` traces of ``fig``."""
    for trace, props in zip(fig.data[-len(data):], data, strict=True):
        trace.update(props)


# --- drawings ------------------------------------------------------------------------------
# A lecturer's pictures of the Jeffcott rotor (rotorlab.plotting.drawing.Sketch). The side views
# are schematic (the model has no span); the end view of jeffcott_drawing puts O, C and G where
# the model's response puts them, to scale with one another.

_SPAN = 6.0  # drawn span between the bearings, drawing units
_DISC_HALF = 1.0  # half height of the disc in the side views
_GROUND = -1.9  # drawn ground level
_END_X = 9.6  # x of the end view's centre
_ROTOR_SPAN, _ROTOR_END_X = 5.0, 8.2  # the same in jeffcott_drawing (a larger end view)
_END_REACH = 1.6  # drawn radius of the farthest of C and G from O in the end view
_SIDE_REACH = 0.75  # the same in the side view's bend
_CAPTION = 2.2  # height of the views' captions
_DISC_FILL = "rgba(176,183,195,0.45)"
_C_COLOR, _G_COLOR = COLORS["inner"], COLORS["ball"]


def _check_drawing_args(rotor, height) -> int:
    v.instance("rotor", rotor, JeffcottRotor)
    return v.integer("height", height, 150, 450)


def _micro(length_m: float) -> str:
    """A length for a label: µm below 1 mm, else mm, three significant digits."""
    if abs(length_m) < 1e-3:
        return f"{length_m * 1e6:.3g} µm"
    return f"{length_m * 1e3:.3g} mm"


def _stiffness(k: float) -> str:
    """A stiffness for a label: N/m, kN/m, MN/m or GN/m, three significant digits."""
    if math.isinf(k):
        return "∞ (rigid)"
    for scale, unit in ((1e9, "GN/m"), (1e6, "MN/m"), (1e3, "kN/m")):
        if abs(k) >= scale:
            return f"{k / scale:.3g} {unit}"
    return f"{k:.3g} N/m"


def _name_last(sketch: Sketch, n: int, name: str) -> None:
    """Name the last ``n`` traces of a sketch (a spring is one trace, a damper six), so that a
    reader of the figure (or a test) can find them."""
    for trace in sketch.traces[-n:]:
        trace.name = name


def _pin_support(sketch: Sketch, x: float, y: float, ground: float, label: str) -> None:
    """A bearing drawn as a pin on a triangle standing on hatched ground."""
    half = 0.32
    sketch.polygon([x - half, x + half, x], [ground, ground, y], fill="white", width=1.5,
                   name=f"bearing {label}")
    sketch.circle(x, y, 0.08, fill="white", width=1.5)
    sketch.ground(x - 0.55, x + 0.55, ground, depth=0.15)
    sketch.label(x, ground - 0.3, label)


def jeffcott_drawing(rotor: JeffcottRotor, speed: float, *, angle: float = math.pi / 3,
                     height: int = 330) -> go.Figure:
    """The Jeffcott rotor at one speed: side view and end view, with C, G, e and the phase.

    Left, a side view in the plane of the bearing line and the shaft centre C: the shaft
    between two bearings A and B, bent by the whirl radius |OC| at mid-span, the disc there,
    its mass centre G (projected on that plane), labelled with the model's m, k_s and c. The
    side view is schematic and its deflection exaggerated (the model has no span). Right, an
    end view looking along the shaft: the bearing line O, the orbit of C over one revolution,
    C and G at the shaft angle ``angle`` = Ωt, the eccentricity e = CG along the unbalance,
    the whirl radius |OC| and the phase lag φ of OC behind the unbalance, in (−180°, 180°]
    (on isotropic supports rotor.phase(speed), in [0°, 180°]; on anisotropic ones it changes
    over the revolution and is negative where C runs ahead). The end view is
    magnified but to scale: O, C, G and the orbit are where the model's response puts them,
    relative to each other; the shaft section around C is not to scale.

    Parameters
    ----------
    rotor : JeffcottRotor
        The rotor; its eccentricity must be > 0.
    speed : float
        Shaft speed Ω, rad/s, in [0, 1e7] (not a critical speed of an undamped rotor).
    angle : float, optional
        Shaft angle Ωt of the instant drawn, rad: the direction of the unbalance from +x
        (counter-clockwise, the sense of the spin); default π/3.
    height : int, optional
        Figure height, px, in [150, 450]; default 330.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing. Traces named "orbit", "C", "G", "e (C→G)" and "O→C" carry the end view's
        geometry, in drawing units (the end view's scale is ``_END_REACH`` divided by the
        largest of |OC| and |OG| over the revolution).

    Raises
    ------
    TypeError
        If ``rotor`` is not a JeffcottRotor.
    ValueError
        If ``speed`` is out of range (or an undamped critical speed), ``angle`` is not finite,
        ``height`` is out of range, or the rotor's eccentricity is 0 (there is nothing to draw).
    """
    height = _check_drawing_args(rotor, height)
    speed = v.speed("speed", speed)
    angle = v.real("angle", angle, "rad")
    if rotor.eccentricity == 0:
        raise ValueError("rotor.eccentricity=0 m: a rotor without unbalance does not whirl; "
                         "give it an eccentricity > 0 to draw C, G and the phase")
    e = rotor.eccentricity
    X, Y = rotor.response(speed)
    ox, oy = rotor.orbit(speed, 181)
    cx, cy = float(np.real(X * np.exp(1j * angle))), float(np.real(Y * np.exp(1j * angle)))
    radius = math.hypot(cx, cy)  # |OC| at this instant (|X| when isotropic)
    t = np.linspace(0.0, 2 * math.pi, ox.size)  # the shaft angles of the orbit's points
    reach = max(float(np.max(np.hypot(ox + e * np.cos(t), oy + e * np.sin(t)))),
                float(np.max(np.hypot(ox, oy))), e)
    scale = _END_REACH / reach  # drawing units per metre in the end view
    side = _SIDE_REACH / reach  # and in the side view's bend (G stays on the disc)
    # the lag of O→C behind the unbalance, in (−π, π] (in [0, π] when isotropic)
    lag = -math.remainder(math.atan2(cy, cx) - angle, 2 * math.pi) if radius > 0 else 0.0
    lag = math.pi if math.isclose(lag, -math.pi) else lag
    s = Sketch()

    # side view: the plane of the bearing line and C; "up" is the direction O→C
    bend = radius * side
    xs = np.linspace(0.0, _ROTOR_SPAN, 121)
    xi = np.minimum(xs, _ROTOR_SPAN - xs) / _ROTOR_SPAN
    s.line([-0.4, _ROTOR_SPAN + 0.4], [0.0, 0.0], color=HATCH, width=1, dash="dash",
           name="bearing line")
    s.label(0.75 * _ROTOR_SPAN, -0.22, "bearing line", color=HATCH, size=11)
    s.line(xs, bend * (3 * xi - 4 * xi**3), width=3, name="shaft")  # a central load's shape
    for x, name in ((0.0, "A"), (_ROTOR_SPAN, "B")):
        _pin_support(s, x, 0.0, _GROUND + 0.6, name)
    mid = 0.5 * _ROTOR_SPAN
    s.rectangle(mid - 0.14, bend - _DISC_HALF, mid + 0.14, bend + _DISC_HALF, fill=_DISC_FILL,
                name="disc")
    g_side = bend + e * side * math.cos(lag)  # G projected on the drawing's plane
    s.line([mid], [bend], name="C (side)")
    s.traces[-1].update(mode="markers", marker=dict(color=_C_COLOR, size=9))
    s.line([mid], [g_side], name="G (side)")
    s.traces[-1].update(mode="markers", marker=dict(color=_G_COLOR, size=9, symbol="diamond"))
    s.label(mid + 0.25, bend + _DISC_HALF - 0.2, f"<i>m</i> = {rotor.mass:.3g} kg",
            anchor="left")
    s.label(0.25 * _ROTOR_SPAN, 0.5 * bend - 0.35, f"<i>k</i><sub>s</sub> = "
            f"{_stiffness(rotor.shaft_stiffness)}", size=12)
    if rotor.damping > 0:
        s.label(mid, _GROUND + 0.15, f"<i>c</i> = {rotor.damping:.3g} N·s/m (at the disc)",
                size=11, color="#555")
    s.label(mid + 0.2, bend, "C", color=_C_COLOR, anchor="left")
    s.label(mid - 0.2, g_side, "G", color=_G_COLOR, anchor="right")
    s.label(mid, _CAPTION, "side view (plane of O and C), bend exaggerated", size=11,
            color="#555")

    # end view, looking along the shaft from B: x to the right, y up, spin counter-clockwise
    o = (_ROTOR_END_X, 0.0)
    s.line(o[0] + ox * scale, o[1] + oy * scale, color=_C_COLOR, width=1.5, dash="dot",
           name="orbit")
    gx, gy = cx + e * math.cos(angle), cy + e * math.sin(angle)
    pc = (o[0] + cx * scale, o[1] + cy * scale)
    pg = (o[0] + gx * scale, o[1] + gy * scale)
    s.circle(pc[0], pc[1], 0.22, fill=_DISC_FILL, width=1, name="shaft section")
    s.line([o[0] - 0.15, o[0] + 0.15, None, o[0], o[0]],
           [o[1], o[1], None, o[1] - 0.15, o[1] + 0.15], width=2, name="O")
    s.line([o[0], pc[0]], [o[1], pc[1]], color=_C_COLOR, width=2, name="O→C")
    s.line([pc[0], pg[0]], [pc[1], pg[1]], color=_G_COLOR, width=2.5, name="e (C→G)")
    ray = 1.15 * _END_REACH
    s.line([o[0], o[0] + ray * math.cos(angle)], [o[1], o[1] + ray * math.sin(angle)],
           color=_G_COLOR, width=1, dash="dash", name="unbalance direction")
    s.label(o[0] + 1.08 * ray * math.cos(angle), o[1] + 1.08 * ray * math.sin(angle),
            "unbalance", color=_G_COLOR, size=11)
    s.line([pc[0]], [pc[1]], name="C")
    s.traces[-1].update(mode="markers", marker=dict(color=_C_COLOR, size=10))
    s.line([pg[0]], [pg[1]], name="G")
    s.traces[-1].update(mode="markers", marker=dict(color=_G_COLOR, size=10, symbol="diamond"))
    if radius > 0 and abs(lag) > 1e-3:  # the lag: from O→C (counter-clockwise) to the unbalance
        start = math.atan2(cy, cx)
        arc_r = 0.45 * _END_REACH
        s.arc(o[0], o[1], arc_r, start, start + lag, color="#555", width=1.5)
        s.traces[-1].name = "phase lag"
        mid_angle = start + 0.5 * lag
        s.label(o[0] + 1.5 * arc_r * math.cos(mid_angle),
                o[1] + 1.5 * arc_r * math.sin(mid_angle), f"φ = {math.degrees(lag):.0f}°",
                size=12, background=True)
    s.label(o[0], o[1], "O", shift=(-14, -14), size=12)
    s.label(pc[0], pc[1], "C", color=_C_COLOR, shift=(14, 10), size=12)
    s.label(pg[0], pg[1], "G", color=_G_COLOR, shift=(14, 10), size=12)
    s.label(o[0], -_END_REACH - 0.3, f"|OC| = {_micro(radius)}", size=12)
    s.label(o[0], -_END_REACH - 0.7, f"<i>e</i> = CG = {_micro(e)}", size=12)
    s.label(o[0], _CAPTION, "end view, to scale (magnified)", size=11, color="#555")
    # the whirl: an arrow on the orbit a little ahead of C, in the direction of motion
    i = int(round((angle % (2 * math.pi)) / (2 * math.pi) * 180))
    j = (i + 8) % 181
    if math.hypot(ox[j] - ox[i], oy[j] - oy[i]) * scale > 0.05:
        s.arrow(o[0] + ox[i] * scale, o[1] + oy[i] * scale, o[0] + ox[j] * scale,
                o[1] + oy[j] * scale, color=_C_COLOR, width=1.5)
    title = (f"Jeffcott rotor at {to_rpm(speed):.0f} rpm: phase lag φ = "
             f"{math.degrees(lag):.0f}°, {whirl_text(rotor, speed).split(' (')[0]}")
    fig = s.figure(height=height, title=title, xrange=(-0.8, _ROTOR_END_X + 2.6),
                   yrange=(_GROUND - 0.6, _CAPTION + 0.3))
    return fig.update_layout(title_x=0.02)


def _support_spring(sketch: Sketch, x: float, top: float, k: float, name: str,
                    label: str, side: float) -> None:
    """A bearing housing at (x, 0) on a vertical spring (or a rigid pedestal) to the ground,
    its label on the ``side`` (+1 right, −1 left) of the spring."""
    sketch.rectangle(x - 0.3, -0.25, x + 0.3, 0.25, fill="white", name=f"bearing {name}")
    sketch.circle(x, 0.0, 0.1, fill=_DISC_FILL, width=1)
    if math.isinf(k):
        sketch.rectangle(x - 0.22, _GROUND, x + 0.22, top, fill=HATCH, width=1,
                         name=f"rigid pedestal {name}")
    else:
        sketch.spring(x, top, x, _GROUND, coils=4, amplitude=0.16)
        _name_last(sketch, 1, f"spring k_y/2 {name}")
        sketch.label(x + 0.3 * side, 0.5 * (top + _GROUND), label, size=11,
                     anchor="left" if side > 0 else "right")
    sketch.ground(x - 0.6, x + 0.6, _GROUND, depth=0.15)
    sketch.label(x, 0.5, name)


def _chain(sketch: Sketch, start: tuple[float, float], end: tuple[float, float],
           k_shaft: float, k_support: float, axis: str) -> tuple[float, float]:
    """Shaft and support springs in series from the disc (``start``) to the ground (``end``),
    with a node (the bearing) between them; a rigid support is a straight link. Returns the
    node."""
    (x0, y0), (x1, y1) = start, end
    node = (x0 + 0.5 * (x1 - x0), y0 + 0.5 * (y1 - y0))
    sketch.spring(x0, y0, *node, coils=4, amplitude=0.14)
    _name_last(sketch, 1, f"spring k_s ({axis})")
    if math.isinf(k_support):
        sketch.line([node[0], x1], [node[1], y1], width=3, name=f"rigid support ({axis})")
    else:
        sketch.spring(*node, x1, y1, coils=4, amplitude=0.14)
        _name_last(sketch, 1, f"spring k_{axis} (supports)")
    sketch.circle(*node, 0.07, fill="white", width=1.5)
    return node


def jeffcott_supports_drawing(rotor: JeffcottRotor, *, height: int = 360) -> go.Figure:
    """The Jeffcott rotor on flexible, anisotropic supports, labelled with the model's values.

    Left, a side view: the shaft between two bearing housings, each on a vertical spring of
    half the model's vertical support stiffness, k_y/2 (a rigid pedestal when the supports are
    rigid), the disc at mid-span with the damper c between it and the ground. Right, the
    model the equations of motion describe, seen along the shaft: the disc held to the ground
    in x and in y by the shaft spring k_s in series with the supports k_x or k_y (both bearings
    together, as :class:`~rotorlab.rotor.jeffcott.JeffcottRotor` takes them), with the damper
    c in parallel; under it the series stiffness and the critical speed of each direction. The
    geometry is schematic (the model has none); every number is the model's.

    Parameters
    ----------
    rotor : JeffcottRotor
        The rotor (supports rigid, or flexible in x and y).
    height : int, optional
        Figure height, px, in [150, 450]; default 360.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing; its spring traces are named "spring k_s (x)", "spring k_x (supports)",
        "spring k_y/2 A", ..., its damper traces "damper c (x)", "damper c (y)",
        "damper c (side)".

    Raises
    ------
    TypeError
        If ``rotor`` is not a JeffcottRotor.
    ValueError
        If ``height`` is out of range.
    """
    height = _check_drawing_args(rotor, height)
    s = Sketch()
    kx, ky = rotor.support_stiffness_x, rotor.support_stiffness_y
    half_y = f"<i>k</i><sub>y</sub>/2 = {_stiffness(ky / 2)}"

    # side view: the supports in the vertical plane
    s.line([0.0, _SPAN], [0.0, 0.0], width=3, name="shaft")
    mid = 0.5 * _SPAN
    for x, name, side in ((0.0, "A", 1.0), (_SPAN, "B", -1.0)):
        _support_spring(s, x, -0.25, ky, name, half_y, side)
    s.rectangle(mid - 0.14, -_DISC_HALF, mid + 0.14, _DISC_HALF, fill=_DISC_FILL, name="disc")
    s.label(mid + 0.25, _DISC_HALF - 0.2, f"<i>m</i> = {rotor.mass:.3g} kg", anchor="left")
    s.label(0.25 * _SPAN, 0.3, f"<i>k</i><sub>s</sub> = {_stiffness(rotor.shaft_stiffness)}",
            size=12)
    if rotor.damping > 0:
        s.damper(mid, -_DISC_HALF, mid, _GROUND, size=0.12)
        _name_last(s, 6, "damper c (side)")
        s.ground(mid - 0.4, mid + 0.4, _GROUND, depth=0.15)
        s.label(mid + 0.25, 0.5 * (_GROUND - _DISC_HALF), f"<i>c</i> = {rotor.damping:.3g} N·s/m",
                anchor="left", size=11)
    s.label(mid, _CAPTION, "side view: the vertical (y) supports", size=11, color="#555")

    # the model seen along the shaft: k_s in series with the supports, c in parallel
    o = (_END_X + 0.5, 0.6)
    s.circle(*o, 0.3, fill=_DISC_FILL, width=1.5, name="disc (end view)")
    s.label(o[0] + 0.3, o[1] + 0.3, "<i>m</i>", shift=(8, 6), size=12)
    wall, floor = o[0] - 2.6, _GROUND + 0.4
    for axis, start, end, k in (("x", (o[0] - 0.3, o[1] + 0.15), (wall, o[1] + 0.15), kx),
                                ("y", (o[0] - 0.15, o[1] - 0.3), (o[0] - 0.15, floor), ky)):
        node = _chain(s, start, end, rotor.shaft_stiffness, k, axis)
        text = f"<i>k</i><sub>{axis}</sub> = {_stiffness(k)}"
        if axis == "x":
            s.label(0.5 * (node[0] + wall), node[1] + 0.3, text, size=11)
            s.label(0.5 * (node[0] + start[0]), node[1] + 0.3, "<i>k</i><sub>s</sub>", size=11)
        else:
            s.label(node[0] - 0.3, 0.5 * (node[1] + floor), text, size=11, anchor="right")
            s.label(node[0] - 0.3, 0.5 * (node[1] + start[1]), "<i>k</i><sub>s</sub>", size=11,
                    anchor="right")
    if rotor.damping > 0:
        s.damper(o[0] - 0.25, o[1] - 0.15, wall, o[1] - 0.15, size=0.1)
        _name_last(s, 6, "damper c (x)")
        s.damper(o[0] + 0.15, o[1] - 0.25, o[0] + 0.15, floor, size=0.1)
        _name_last(s, 6, "damper c (y)")
        s.label(o[0] + 0.35, 0.5 * (o[1] + floor), "<i>c</i>", size=12, anchor="left")
    s.wall(wall, floor, o[1] + 0.9, depth=0.15)
    s.ground(wall, o[0] + 0.9, floor, depth=0.15)
    (wx, wy), (cx_, cy_) = rotor.critical_speeds, (rotor.stiffness_x, rotor.stiffness_y)
    s.label(o[0] - 0.6, floor - 0.5, f"x: <i>k</i> = {_stiffness(cx_)}, "
            f"ω<sub>c</sub> = {to_rpm(wx):.0f} rpm", size=11)
    s.label(o[0] - 0.6, floor - 0.85, f"y: <i>k</i> = {_stiffness(cy_)}, "
            f"ω<sub>c</sub> = {to_rpm(wy):.0f} rpm", size=11)
    s.label(o[0] - 0.6, _CAPTION, "the model, seen along the shaft",
            size=11, color="#555")
    title = ("Jeffcott rotor on rigid supports" if math.isinf(kx) and math.isinf(ky)
             else "Jeffcott rotor on flexible supports")
    fig = s.figure(height=height, title=title, xrange=(-1.0, _END_X + 2.6),
                   yrange=(_GROUND - 1.2, _CAPTION + 0.3))
    return fig.update_layout(title_x=0.02)
