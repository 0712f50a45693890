"""Figures for the Jeffcott rotor: unbalance response against speed, and the orbit.

Inputs are SI (a :class:`~rotorlab.rotor.jeffcott.JeffcottRotor`, speeds in rad/s); the
figures show rpm, µm (or multiples of the eccentricity e), degrees and N.
"""

from __future__ import annotations

import math

import numpy as np
import plotly.graph_objects as go
from plotly.subplots import make_subplots

from ..rotor.jeffcott import JeffcottRotor
from ..units import to_rpm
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
