"""Figures for bearing kinematics: an animated schematic and the defect-line chart."""

from __future__ import annotations

import math

import numpy as np
import plotly.graph_objects as go

from ..bearing.geometry import BallBearing
from ..bearing.kinematics import BearingFrequencies, DefectLines, KinematicState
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
