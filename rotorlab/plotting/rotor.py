"""Figures for rotor dynamics: the Campbell diagram with whirl colours, order lines and
critical speeds, and the whirling mode shape of the shaft (3-D and 2-D).

Every builder keeps a fixed number of traces whatever its input (branches of one whirl
direction share one trace, separated by gaps), so a figure it made before can be updated
in place. Modes and branches are numbered from 1 in labels (index 0 is "mode 1").
"""

from __future__ import annotations

import math

import numpy as np
import plotly.graph_objects as go

from .. import _validate as v
from ..linear.campbell import CampbellResult
from ..linear.modal import ModalResult
from ..rotor.components import Disc
from ..rotor.supports import Belt, Joint
from ..units import to_rpm
from .drawing import HATCH, INK, Sketch
from .theme import COLORS, FONT, apply_theme, update_traces_in_place

#: Whirl colours: forward (in the sense of the spin) and backward, used by every rotor figure
WHIRL_COLORS = {
    "forward": COLORS["inner"],
    "backward": COLORS["outer"],
    "mixed": COLORS["cage"],
    "planar": COLORS["cage"],
}
_CLASSES = (("forward", ("forward",), "forward whirl"),
            ("backward", ("backward",), "backward whirl"),
            ("other", ("mixed", "planar"), "mixed / planar whirl"))
_ORDER_COLOR = COLORS["approx"]
_TWO_PI = 2.0 * math.pi
_MM = 1e3


def _gapped(pieces, n_fields):
    """Concatenate polylines (tuples of n_fields numeric arrays, the first axis along the
    line) into float arrays for one trace, with a NaN row (a gap in the line) after each.
    Arrays, not lists: plotly validates and sends them in one piece, many times faster."""
    out = [[] for _ in range(n_fields)]
    for piece in pieces:
        for field, values in zip(out, piece, strict=True):
            values = np.asarray(values, dtype=float)
            field += [values, np.full((1,) + values.shape[1:], np.nan)]
    return [np.concatenate(f) if f else np.empty(0) for f in out]


def _order_label(order: float) -> str:
    return f"{order:g}×"


# --- Campbell diagram -------------------------------------------------------------------------

def _branch_class_runs(freqs, whirl, members):
    """y values of one branch, kept only where its whirl label is in ``members``. A point is
    kept when it or the next point has the label, so a branch that changes whirl is drawn
    without gaps, the segment across the change in the new colour."""
    inside = np.isin(whirl.astype(str), members)
    keep = inside.copy()
    keep[:-1] |= inside[1:]
    return np.where(keep, freqs, np.nan)


def _campbell_data(result: CampbellResult, orders, reference, selected):
    speeds = np.asarray(result.speeds, dtype=float)
    rpm = to_rpm(speeds)
    freqs = np.asarray(result.frequencies_hz, dtype=float)
    zeta = np.asarray(result.damping_ratios, dtype=float)
    finite = freqs[np.isfinite(freqs)]
    top = 1.05 * float(finite.max()) if finite.size else 1.0
    data = []
    for _, members, _ in _CLASSES:
        pieces = []
        for b in range(result.n_modes):
            y = _branch_class_runs(freqs[:, b], result.whirl[:, b], members)
            if np.all(np.isnan(y)):
                continue
            custom = np.column_stack([np.full(rpm.size, b + 1.0), zeta[:, b]])
            pieces.append((rpm, y, custom))
        x, y, custom = _gapped(pieces, 3)
        data.append(dict(x=x, y=y, customdata=custom.reshape(-1, 2), showlegend=bool(pieces)))
    # excitation orders: straight lines through the origin, clipped at the top of the plot
    lines = []
    for o in orders:
        s_end = min(speeds[-1], top * _TWO_PI / o)
        lines.append(([0.0, to_rpm(s_end)], [0.0, o * s_end / _TWO_PI]))
    x, y = _gapped(lines, 2)
    data.append(dict(x=x, y=y, showlegend=bool(lines)))
    # their labels are annotations: plotly drops some text points of a lines+text trace
    labels = [dict(x=xe, y=ye, text=_order_label(o), showarrow=False, xanchor="right",
                   yanchor="bottom", font=dict(color=_ORDER_COLOR))
              for o, ((_, xe), (_, ye)) in zip(orders, lines, strict=True)]
    # critical speeds of the orders shown (those the result lacks are found the same way)
    known = sorted(result.critical_speeds_of(orders), key=lambda c: c.speed)
    data.append(dict(
        x=[c.rpm for c in known], y=[c.frequency_hz for c in known],
        customdata=[[_order_label(c.order), c.whirl, c.branch + 1] for c in known],
        marker=dict(color=[WHIRL_COLORS.get(c.whirl, "black") for c in known], size=11,
                    symbol="circle-open", line=dict(width=2.5)),
        showlegend=bool(known),
    ))
    # reference curves (e.g. a closed form), forward and backward, hidden above the plot
    for key in ("forward_hz", "backward_hz"):
        ref = None if reference is None else reference.get(key)
        if ref is None:
            data.append(dict(x=[], y=[], showlegend=False,
                             name=f"reference, {key.split('_')[0]}"))
            continue
        ref_speeds = to_rpm(np.asarray(reference.get("speeds", speeds), dtype=float))
        ref = np.asarray(ref, dtype=float).reshape(ref_speeds.size, -1)
        ref = np.where(ref <= top, ref, np.nan)
        pieces = [(ref_speeds, ref[:, j]) for j in range(ref.shape[1])]
        x, y = _gapped(pieces, 2)
        name = f"{reference.get('name', 'reference')}, {key.split('_')[0]}"
        data.append(dict(x=x, y=y, name=name, showlegend=True))
    if selected is None:
        data.append(dict(x=[], y=[], hovertext=[], showlegend=False))
    else:
        s, f_hz, label = (tuple(selected) + ("selected mode",))[:3]
        data.append(dict(x=[to_rpm(s)], y=[f_hz], hovertext=[label], showlegend=True))
    return data, labels


def campbell_figure(result: CampbellResult, *, orders=None, reference=None, selected=None,
                    fig=None) -> go.Figure:
    """Campbell diagram: natural frequencies (Hz) of the tracked branches against the speed (rpm).

    Branches coloured by whirl (forward, backward, mixed/planar, point by point along each
    branch), the excitation ``orders`` as grey lines labelled "1×", "2×", …, and the critical
    speeds (crossings of the branches with those lines) as rings in the colour of their whirl,
    with speed, frequency, order and whirl in the hover. The figure has 8 traces whatever the
    input: forward, backward and mixed/planar branches, order lines, critical speeds,
    reference forward, reference backward, selected point.

    Parameters
    ----------
    result : CampbellResult
        The diagram (:func:`rotorlab.campbell`).
    orders : sequence of float, optional
        Excitation orders, each finite and > 0; default the result's own.
    reference : dict, optional
        Curves to draw dotted, e.g. a closed form, with keys ``forward_hz`` and/or
        ``backward_hz`` (arrays of shape (n_speeds, k) in Hz over ``result.speeds``, or over
        ``reference["speeds"]`` in rad/s) and ``name``. Values above the highest branch are not
        drawn.
    selected : tuple, optional
        (speed in rad/s, frequency in Hz[, label]) marked with a star, e.g. the mode shown
        beside the diagram.
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.

    Raises
    ------
    ValueError
        If an order is not a finite number > 0.
    """
    orders = tuple(float(o) for o in (result.orders if orders is None else orders))
    for o in orders:
        if not (math.isfinite(o) and o > 0):
            raise ValueError(f"orders contains {o!r}: every order must be a number > 0")
    data, labels = _campbell_data(result, orders, reference, selected)
    if fig is not None and len(fig.data) == len(data):
        update_traces_in_place(fig, data)
        fig.layout.annotations = labels
        return fig
    fig = go.Figure()
    branch_hover = ("mode %{customdata[0]:.0f}, %{fullData.name}<br>%{x:.0f} rpm: "
                    "%{y:.2f} Hz<br>damping ratio %{customdata[1]:.3g}<extra></extra>")
    for (key, _, label), d in zip(_CLASSES, data[:3], strict=True):
        fig.add_trace(go.Scatter(mode="lines", name=label, legendgroup=key,
                                 line=dict(color=WHIRL_COLORS[key if key != "other" else "mixed"],
                                           width=2.5),
                                 hovertemplate=branch_hover, **d))
    fig.add_trace(go.Scatter(mode="lines", name="excitation orders", hoverinfo="skip",
                             line=dict(color=_ORDER_COLOR, width=1.5, dash="dash"), **data[3]))
    fig.add_trace(go.Scatter(
        mode="markers", name="critical speeds",
        hovertemplate=("critical speed %{x:.0f} rpm<br>%{y:.2f} Hz, order %{customdata[0]}"
                       "<br>%{customdata[1]} whirl, mode %{customdata[2]}<extra></extra>"),
        **data[4]))
    for key, d in zip(("forward", "backward"), data[5:7], strict=True):
        fig.add_trace(go.Scatter(mode="lines", line=dict(color=WHIRL_COLORS[key], width=1.5,
                                                         dash="dot"),
                                 hovertemplate="%{fullData.name}<br>%{x:.0f} rpm: %{y:.2f} Hz"
                                               "<extra></extra>", **d))
    fig.add_trace(go.Scatter(mode="markers", name="selected mode",
                             marker=dict(symbol="star", size=14, color="black"),
                             hovertemplate="%{hovertext}<br>%{x:.0f} rpm: %{y:.2f} Hz"
                                           "<extra></extra>", **data[7]))
    fig.update_layout(annotations=labels)
    fig.update_xaxes(title_text="speed (rpm)", rangemode="tozero")
    fig.update_yaxes(title_text="natural frequency (Hz)", rangemode="tozero")
    return apply_theme(fig, height=460)


# --- mode shapes ------------------------------------------------------------------------------

_N_PHASES = 12
_ORBIT = np.exp(1j * np.linspace(0.0, _TWO_PI, 49))
_DISC_RING = np.exp(1j * np.linspace(0.0, _TWO_PI, 37))
_DISC_RADIUS = 0.3  # drawn radius of a disc, in units of the largest deflection (schematic)


def _mode_title(modal_result: ModalResult, mode: int) -> str:
    f = modal_result.frequencies_hz[mode]
    return (f"mode {mode + 1} at {to_rpm(modal_result.speed):.0f} rpm: {f:.2f} Hz, "
            f"{modal_result.whirl[mode]} whirl")


def _check_mode(modal_result: ModalResult, mode) -> int:
    if isinstance(mode, bool) or not isinstance(mode, int | np.integer):
        raise TypeError(f"mode must be an integer index, got {type(mode).__name__} {mode!r}")
    if not 0 <= mode < modal_result.n_modes:
        raise ValueError(f"mode={mode}: the result has modes 0 … {modal_result.n_modes - 1}")
    return int(mode)


def _supports_z(rotor):
    z = rotor.node_positions * _MM
    out = []
    for s in rotor.supports:
        node = getattr(s, "node", None)
        if node is not None:
            out.append((float(z[node]), type(s).__name__ if not isinstance(s, Joint)
                        else f"{s.kind} joint"))
    return out


def _mode_shape_3d_data(modal_result: ModalResult, mode: int):
    rotor = modal_result.rotor
    z = rotor.node_positions * _MM
    ux, uy = modal_result.translations(mode)
    ux, uy = np.asarray(ux), np.asarray(uy)
    data = [dict(x=[z[0], z[-1]], y=[0.0, 0.0], z=[0.0, 0.0])]
    # the shaft at several phases of one period
    phases = np.exp(1j * _TWO_PI * np.arange(1, _N_PHASES) / _N_PHASES)
    x, y, w = _gapped(((z, np.real(ux * p), np.real(uy * p)) for p in phases), 3)
    data.append(dict(x=x, y=y, z=w))
    # orbit of every node over one period
    x, y, w = _gapped(((np.full(_ORBIT.size, z[i]), np.real(ux[i] * _ORBIT),
                        np.real(uy[i] * _ORBIT)) for i in range(z.size)), 3)
    data.append(dict(x=x, y=y, z=w))
    # the shaft now and an eighth of a period later: the sense of the whirl
    for p in (1.0, np.exp(1j * _TWO_PI / 8.0)):
        data.append(dict(x=z, y=np.real(ux * p), z=np.real(uy * p)))
    # discs: a ring around the deflected centre at t = 0 (drawn to a schematic size)
    discs = [d for d in rotor.discs if isinstance(d, Disc)]
    x, y, w = _gapped(((np.full(_DISC_RING.size, z[d.node]),
                        np.real(ux[d.node]) + _DISC_RADIUS * _DISC_RING.real,
                        np.real(uy[d.node]) + _DISC_RADIUS * _DISC_RING.imag) for d in discs), 3)
    data.append(dict(x=x, y=y, z=w))
    sup = _supports_z(rotor)
    data.append(dict(x=[s[0] for s in sup], y=[0.0] * len(sup), z=[0.0] * len(sup),
                     text=[s[1] for s in sup]))
    return data


def mode_shape_figure(modal_result: ModalResult, mode: int, *, fig=None) -> go.Figure:
    """3-D whirl of the shaft in one mode.

    The deflected centre line at t = 0 (thick) and T/8 later (the sense of the whirl), at
    eleven more phases of one period (every twelfth of it; thin), the orbit of every node, the
    undeformed axis, rings at the discs (schematic size) and markers at the supports. Axial
    position in mm; the deflections are the mode shape normalised to a largest translation of
    1. The figure has 7 traces whatever the rotor.

    Parameters
    ----------
    modal_result : ModalResult
        The modes (:func:`rotorlab.modal`).
    mode : int
        Mode index, 0 = lowest, in [0, n_modes − 1].
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces and title are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.

    Raises
    ------
    TypeError
        If ``mode`` is not an integer.
    ValueError
        If ``mode`` is out of range.
    """
    mode = _check_mode(modal_result, mode)
    data = _mode_shape_3d_data(modal_result, mode)
    title = _mode_title(modal_result, mode)
    color = WHIRL_COLORS.get(modal_result.whirl[mode], "black")
    if fig is not None and len(fig.data) == len(data):
        update_traces_in_place(fig, data)
        fig.data[3].line.color = color
        fig.layout.title.text = title
        return fig
    fig = go.Figure()
    grey = COLORS["approx"]
    fig.add_trace(go.Scatter3d(mode="lines", name="undeformed axis", hoverinfo="skip",
                               line=dict(color=grey, width=3, dash="dash"), **data[0]))
    fig.add_trace(go.Scatter3d(mode="lines", name="other phases", hoverinfo="skip",
                               line=dict(color="#9fb3c8", width=2), opacity=0.6, **data[1]))
    fig.add_trace(go.Scatter3d(mode="lines", name="orbits", hoverinfo="skip",
                               line=dict(color=COLORS["ring"], width=2), **data[2]))
    fig.add_trace(go.Scatter3d(mode="lines+markers", name="shaft at t = 0",
                               line=dict(color=color, width=7), marker=dict(size=2.5, color=color),
                               hovertemplate="z = %{x:.0f} mm<extra>t = 0</extra>", **data[3]))
    fig.add_trace(go.Scatter3d(mode="lines", name="t = T/8 later", hoverinfo="skip",
                               line=dict(color=COLORS["ball"], width=4), **data[4]))
    fig.add_trace(go.Scatter3d(mode="lines", name="disc", hoverinfo="skip",
                               line=dict(color="black", width=5), **data[5]))
    fig.add_trace(go.Scatter3d(mode="markers", name="supports",
                               marker=dict(symbol="diamond", size=6, color="black"),
                               hovertemplate="%{text} at z = %{x:.0f} mm<extra></extra>",
                               **data[6]))
    apply_theme(fig, height=500, title=title)
    fig.update_layout(scene=dict(
        xaxis=dict(title=dict(text="axial position z (mm)")),
        yaxis=dict(title=dict(text="x-deflection"), range=[-1.4, 1.4]),
        zaxis=dict(title=dict(text="y-deflection"), range=[-1.4, 1.4]),
        aspectmode="manual", aspectratio=dict(x=2.6, y=1.0, z=1.0),
        camera=dict(eye=dict(x=-0.95, y=-1.85, z=0.8)),
    ), margin=dict(l=0, r=0, t=40, b=40),
        legend=dict(orientation="h", yanchor="top", y=0.0, x=0.0))
    return fig


def _mode_shape_2d_data(modal_result: ModalResult, mode: int):
    rotor = modal_result.rotor
    z = rotor.node_positions * _MM
    ux, uy = modal_result.translations(mode)
    # u_x + i u_y = r₊ e^{iωt} + r₋ e^{−iωt}: forward and backward circular components
    r_fw = 0.5 * np.abs(np.asarray(ux) + 1j * np.asarray(uy))
    r_bw = 0.5 * np.abs(np.asarray(ux) - 1j * np.asarray(uy))
    top = float(max(r_fw.max(initial=0.0), r_bw.max(initial=0.0), 1e-12))
    discs = [float(z[d.node]) for d in rotor.discs]
    x, y = _gapped((([zd, zd], [0.0, 1.1 * top]) for zd in discs), 2)
    sup = _supports_z(rotor)
    return [dict(x=z, y=r_fw), dict(x=z, y=r_bw), dict(x=x, y=y),
            dict(x=[s[0] for s in sup], y=[0.0] * len(sup), text=[s[1] for s in sup])]


def mode_shape_2d_figure(modal_result: ModalResult, mode: int, *, fig=None) -> go.Figure:
    """The whirl of one mode along the shaft, split into its forward and backward circular parts.

    u_x + i·u_y = r₊e<sup>iωt</sup> + r₋e<sup>−iωt</sup>. A purely forward mode has r₋ = 0; a
    mixed mode has both, the sense changing where they cross. Amplitudes of the shape
    normalised to a largest translation of 1; vertical lines at the discs, diamonds at the
    supports. 4 traces.

    Parameters
    ----------
    modal_result : ModalResult
        The modes (:func:`rotorlab.modal`).
    mode : int
        Mode index, 0 = lowest, in [0, n_modes − 1].
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces and title are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.

    Raises
    ------
    TypeError
        If ``mode`` is not an integer.
    ValueError
        If ``mode`` is out of range.
    """
    mode = _check_mode(modal_result, mode)
    data = _mode_shape_2d_data(modal_result, mode)
    title = _mode_title(modal_result, mode)
    if fig is not None and len(fig.data) == len(data):
        update_traces_in_place(fig, data)
        fig.layout.title.text = title
        return fig
    fig = go.Figure()
    fig.add_trace(go.Scatter(mode="lines+markers", name="forward part r₊",
                             line=dict(color=WHIRL_COLORS["forward"], width=2.5), **data[0]))
    fig.add_trace(go.Scatter(mode="lines+markers", name="backward part r₋",
                             line=dict(color=WHIRL_COLORS["backward"], width=2.5), **data[1]))
    fig.add_trace(go.Scatter(mode="lines", name="disc", hoverinfo="skip",
                             line=dict(color="black", width=4), **data[2]))
    fig.add_trace(go.Scatter(mode="markers", name="supports",
                             marker=dict(symbol="diamond", size=10, color="black"),
                             hovertemplate="%{text} at z = %{x:.0f} mm<extra></extra>",
                             **data[3]))
    fig.update_xaxes(title_text="axial position z (mm)")
    fig.update_yaxes(title_text="whirl radius (normalised)", rangemode="tozero")
    apply_theme(fig, height=380, title=title)
    fig.update_layout(margin=dict(t=80), title=dict(y=0.97, yanchor="top"))
    return fig


# --- drawings ---------------------------------------------------------------------------------
# What a lecturer draws on the board for the gyroscopic effect: the overhung disc whirling
# forward and backward (side view and end view), and the angular momentum of a spinning,
# precessing disc (thesis Fig. 3.10). Lengths are drawn in mm, to scale.

_STEEL_FILL = "#d9dee6"
_SMALL = FONT["size"] - 1
#: the ellipse of a rotation arrow drawn around an axis seen from the side: its width over its
#: height (a circle seen slightly from the axis's +z end; its near half is drawn solid, left)
_SIDE_SQUASH = 0.32


def _disc_cylinder(disc: Disc) -> tuple[float, float]:
    """(D, w), m: the solid cylinder with the disc's mass and inertias, Iₚ = mD²/8 and
    I_d = Iₚ/2 + mw²/12 (exact for a solid disc; a bored one is drawn solid)."""
    if disc.polar_inertia <= 0.0:
        raise ValueError(f"disc at node {disc.node}: polar_inertia={disc.polar_inertia:g} "
                         "kg·m²; a drawn disc needs Ip > 0 (a point mass has no diameter)")
    diameter = math.sqrt(8.0 * disc.polar_inertia / disc.mass)
    w2 = 12.0 * (disc.diametral_inertia - 0.5 * disc.polar_inertia) / disc.mass
    if w2 < -1e-9 * diameter**2:
        raise ValueError(f"disc at node {disc.node}: diametral_inertia="
                         f"{disc.diametral_inertia:g} kg·m² < polar_inertia/2 = "
                         f"{0.5 * disc.polar_inertia:g} kg·m², which no axisymmetric body has")
    return diameter, math.sqrt(max(w2, 0.0))


def _rotated(xc, yc, x, y, angle):
    """Points (x, y) relative to (xc, yc), turned by ``angle`` (rad) about it."""
    c, s = math.cos(angle), math.sin(angle)
    x, y = np.asarray(x, float), np.asarray(y, float)
    return xc + c * x - s * y, yc + s * x + c * y


def _named_arrow(sk: Sketch, x0, y0, x1, y1, name: str, text: str = "", **kw) -> None:
    """An arrow from (x0, y0) to (x1, y1) whose annotation carries ``name`` (for tests and
    readers of the figure's JSON); its label, if any, at the tail."""
    n = len(sk.annotations)
    sk.arrow(x0, y0, x1, y1, text, **kw)
    sk.annotations[n]["name"] = name


def _turn_arrow(sk: Sketch, xc, yc, height, sense, *, color, name, text="", squash=_SIDE_SQUASH):
    """A rotation about a horizontal axis seen from the side, at (xc, yc): an ellipse of
    ``height`` whose near half (left) is solid and far half dashed, an arrowhead on the near
    half pointing down for a positive rotation about +z (``sense`` = +1), up for −1."""
    b, a = 0.5 * height, 0.5 * height * squash
    t_near = np.linspace(0.0, math.pi, 41)
    t_far = np.linspace(math.pi, 2 * math.pi, 41)
    for t, dash in ((t_near, None), (t_far, "dot")):
        sk.line(xc - a * np.sin(t), yc + b * np.cos(t), color=color, width=1.8, dash=dash)
    t0, t1 = (0.38 * math.pi, 0.62 * math.pi) if sense > 0 else (0.62 * math.pi, 0.38 * math.pi)
    _named_arrow(sk, xc - a * math.sin(t0), yc + b * math.cos(t0), xc - a * math.sin(t1),
                 yc + b * math.cos(t1), name, color=color, width=2.0)
    if text:
        sk.label(xc + a, yc + b, text, color=color, shift=(10, 6))


def _caption(sk: Sketch, x, y, text: str) -> None:
    """A small left-aligned caption whose top left corner is at (x, y)."""
    sk.label(x, y, text, size=_SMALL, anchor="left")
    sk.annotations[-1].update(align="left", yanchor="top")


def _check_modes(modal_result: ModalResult, modes) -> list[int]:
    if modes is None:
        picked = [next((i for i, w in enumerate(modal_result.whirl) if w == label), None)
                  for label in ("forward", "backward")]
        if None in picked:
            raise ValueError(f"modes=None: the result's whirl labels {modal_result.whirl} lack a "
                             "forward or a backward mode; name the modes to draw")
        return picked
    if isinstance(modes, int | np.integer) and not isinstance(modes, bool):
        modes = [modes]
    modes = list(modes)
    if not 1 <= len(modes) <= 3:
        raise ValueError(f"modes={modes!r}: draw one to three modes")
    return [_check_mode(modal_result, m) for m in modes]


def _hermite_line(z, u, slope, n: int = 24):
    """The deflected line between nodes at ``z`` (m) with deflections ``u`` and slopes
    ``slope`` (1/m): the cubic of each beam element (Hermite shape functions)."""
    zs, us = [z[:1]], [u[:1]]
    xi = np.linspace(0.0, 1.0, n + 1)[1:]
    n1, n3 = 1 - 3 * xi**2 + 2 * xi**3, 3 * xi**2 - 2 * xi**3
    n2, n4 = xi - 2 * xi**2 + xi**3, -(xi**2) + xi**3
    for e in range(z.size - 1):
        h = z[e + 1] - z[e]
        zs.append(z[e] + h * xi)
        us.append(n1 * u[e] + h * n2 * slope[e] + n3 * u[e + 1] + h * n4 * slope[e + 1])
    return np.concatenate(zs), np.concatenate(us)


def _draw_support(sk: Sketch, support, z_mm, y_axis, y_shaft, r_mm, size):
    """A bearing (a spring to ground below the shaft) or a joint (a clamp: a wall; a pin: a
    triangle) at ``z_mm``; ``y_axis`` the undeformed axis, ``y_shaft`` the deflected one."""
    ground = y_axis - r_mm - size
    if isinstance(support, Joint) and support.kind == "cylindrical":
        sk.wall(z_mm, y_axis - r_mm - 0.6 * size, y_axis + r_mm + 0.6 * size, left=True,
                depth=0.25 * size)
        sk.traces[-2].name = f"clamp at node {support.node}"
        return
    if isinstance(support, Joint):  # a pin: translations fixed, tilts free
        sk.polygon([z_mm, z_mm - 0.35 * size, z_mm + 0.35 * size],
                   [y_shaft - r_mm, ground, ground], fill="white",
                   name=f"pin at node {support.node}")
    else:
        sk.spring(z_mm, ground, z_mm, y_shaft - r_mm, coils=4, amplitude=0.18 * size)
        sk.traces[-1].name = f"bearing at node {support.node}"
    sk.ground(z_mm - 0.5 * size, z_mm + 0.5 * size, ground, depth=0.2 * size)


def overhung_whirl_drawing(modal_result: ModalResult, modes=None, *, deflection: float = 0.15,
                           height: int = 450) -> go.Figure:
    """The overhung disc whirling: side view of the deflected rotor and end view of the orbit.

    One row per mode (default: the lowest forward and the lowest backward one). The side view
    draws the shaft sections, the supports (a bearing as a spring to ground, a clamped joint
    as a wall, a pinned one as a triangle) and the last disc to scale, in mm, and the shaft
    deflected in the mode at t = 0 (the cubic of each element from the nodes' deflections and
    slopes), so the disc is tilted by the slope θ of the shaft at its node. The spin Ω is a
    curved arrow around the shaft. The end view, seen from the free end (z towards the
    reader, x up, y to the left), draws the disc's orbit in the mode with its whirl arrow ω,
    and the spin arrow Ω: the same sense for forward whirl, opposite for backward. A mode
    shape has no amplitude: it is scaled so that its largest deflection is drawn at
    ``deflection`` × the shaft length, and the drawing says so. The disc is drawn as the solid
    cylinder of its mass, Iₚ and I_d. A dimension gives the overhang, from the nearest
    support to the disc, and the disc's diameter.

    Parameters
    ----------
    modal_result : ModalResult
        The modes of a rotor with at least one disc (:func:`rotorlab.modal`).
    modes : int or sequence of int, optional
        The modes to draw (indices, 0 = lowest), one to three; default the lowest mode labelled
        forward and the lowest labelled backward.
    deflection : float, optional
        The largest drawn deflection as a fraction of the shaft length, in (0, 0.3];
        default 0.15.
    height : int, optional
        Figure height, px, in [200, 1200]; default 450.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing (equal scales, no axes).

    Raises
    ------
    TypeError
        If a mode index is not an integer.
    ValueError
        If the rotor has no disc, a disc has no polar inertia, ``modes`` names a mode out of
        range or is None without a forward and a backward mode, or ``deflection`` or ``height``
        lies outside its range.
    """
    if not isinstance(modal_result, ModalResult):
        raise TypeError(f"modal_result must be a ModalResult (rotorlab.modal), got "
                        f"{type(modal_result).__name__}")
    deflection = v.in_range("deflection", v.positive("deflection", deflection), 1e-6, 0.3)
    height = v.integer("height", height, 200, 1200)
    rotor = modal_result.rotor
    discs = [d for d in rotor.discs if isinstance(d, Disc)]
    if not discs:
        raise ValueError("modal_result: its rotor has no disc to draw")
    modes = _check_modes(modal_result, modes)
    disc = max(discs, key=lambda d: d.node)
    diameter, width = (x * _MM for x in _disc_cylinder(disc))
    z = rotor.node_positions
    z_mm, length = z * _MM, float(z[-1] * _MM)
    radius = np.array([0.5 * s.outer_diameter * _MM for _, s in rotor.elements])
    drawn_max = deflection * length
    size = max(0.1 * length, 1.5 * float(radius.max()))      # support symbols, mm
    end_x = length + 0.35 * length + 0.5 * diameter            # centre of the end view
    pitch = 1.3 * diameter + 2.4 * drawn_max + 2 * size + 0.12 * length
    sk = Sketch()
    for row, mode in enumerate(modes):
        y0 = -row * pitch
        n = rotor.n_nodes
        shape = modal_result.shapes[: 4 * n, mode]
        ux, uy, phi_y = shape[0::4], shape[1::4], shape[3::4]
        ref = ux[disc.node] if abs(ux[disc.node]) > 1e-9 else ux[np.argmax(np.abs(ux))]
        turn = np.conj(ref) / abs(ref)            # phase: the disc's x-deflection real at t = 0
        line_z, line_u = _hermite_line(z, np.real(ux * turn), np.real(phi_y * turn))
        amplitude = float(max(np.abs(line_u).max(), np.abs(uy).max(), 1e-300))
        scale = drawn_max / amplitude             # mm of drawing per unit of the mode shape
        w_mm = scale * line_u
        sense = 1.0 if abs(ux[disc.node] + 1j * uy[disc.node]) >= abs(
            ux[disc.node] - 1j * uy[disc.node]) else -1.0
        whirl = modal_result.whirl[mode]
        color = WHIRL_COLORS.get(whirl, INK)
        # the undeformed axis and the deflected shaft, section by section
        sk.line([-0.04 * length, length + 0.06 * length], [y0, y0], color=HATCH, width=1,
                dash="dashdot")
        zl = 1e3 * line_z
        r_line = radius[np.clip(np.searchsorted(z_mm, zl, side="right") - 1, 0, radius.size - 1)]
        sk.polygon(np.r_[zl, zl[::-1]], np.r_[y0 + w_mm + r_line, (y0 + w_mm - r_line)[::-1]],
                   fill=_STEEL_FILL, width=1.2, name=f"shaft (mode {mode + 1})")
        sk.line(zl, y0 + w_mm, color=color, width=1.5, dash="dash",
                name=f"deflected axis (mode {mode + 1})")
        for s in rotor.supports:
            node = getattr(s, "node", None)
            if node is None or isinstance(s, Belt):
                continue
            yz = y0 + scale * float(np.real(ux[node] * turn))
            _draw_support(sk, s, float(z_mm[node]), y0, yz, float(radius[min(node, radius.size
                                                                            - 1)]), size)
        # the disc, tilted by the drawn slope of the shaft at its node
        zd = float(z_mm[disc.node])
        yd = y0 + scale * float(np.real(ux[disc.node] * turn))
        tilt = math.atan(scale * float(np.real(phi_y[disc.node] * turn)) / _MM)
        sk.rectangle(zd - 0.5 * width, y0 - 0.5 * diameter, zd + 0.5 * width,
                     y0 + 0.5 * diameter, fill="rgba(0,0,0,0)", color=HATCH, width=1)
        cx, cy = _rotated(0.0, 0.0, [-0.5 * width, 0.5 * width, 0.5 * width, -0.5 * width],
                          [-0.5 * diameter, -0.5 * diameter, 0.5 * diameter, 0.5 * diameter],
                          tilt)
        sk.polygon(zd + cx, yd + cy, fill=color, opacity=0.55, name=f"disc (mode {mode + 1})")
        # θ: between the undeformed axis and the disc's spin axis
        reach = 0.32 * diameter
        ax, ay = _rotated(zd, yd, [0.0, reach + 0.5 * width], [0.0, 0.0], tilt)
        sk.line(ax, ay, color=INK, width=1.5)
        sk.line([zd, zd + reach + 0.5 * width], [yd, yd], color=HATCH, width=1)
        t = np.linspace(0.0, tilt, 12)
        sk.line(zd + 0.8 * reach * np.cos(t), yd + 0.8 * reach * np.sin(t), color=INK, width=1)
        sk.label(zd + reach + 0.5 * width, yd + 0.5 * (ay[1] - yd), "θ", shift=(10, 0))
        # the spin, around the shaft near its left end
        z_spin = 0.22 * length
        y_spin = y0 + float(np.interp(z_spin, zl, w_mm))
        _turn_arrow(sk, z_spin, y_spin, 4.5 * float(radius.max()), 1.0, color=INK,
                    name=f"spin (mode {mode + 1})", text="Ω")
        senses = "the same sense" if sense > 0 else "opposite senses"
        sk.label(-0.04 * length, y0 + 0.5 * diameter + 1.1 * drawn_max + 0.04 * diameter,
                 f"<b>{whirl} whirl</b>, mode {mode + 1}: "
                 f"{modal_result.frequencies_hz[mode]:.2f} Hz at "
                 f"{to_rpm(modal_result.speed):.0f} rpm<br>whirl ω and spin Ω in {senses}",
                 color=color, anchor="left")
        sk.annotations[-1].update(align="left", yanchor="bottom")
        # end view: the disc's orbit and the spin, seen from the free end
        orbit = np.exp(1j * np.linspace(0.0, _TWO_PI, 97))
        ox = scale * np.real(ux[disc.node] * turn * orbit)
        oy = scale * np.real(uy[disc.node] * turn * orbit)
        sk.line([end_x - 0.62 * diameter, end_x + 0.62 * diameter], [y0, y0], color=HATCH,
                width=1, dash="dashdot")
        sk.line([end_x, end_x], [y0 - 0.62 * diameter, y0 + 0.62 * diameter], color=HATCH,
                width=1, dash="dashdot")
        sk.circle(end_x - oy[0], y0 + ox[0], 0.5 * diameter, color=color, width=1.2)
        sk.circle(end_x - oy[0], y0 + ox[0], float(radius[-1]), fill=_STEEL_FILL, width=1)
        sk.line(end_x - oy, y0 + ox, color=color, width=2, name=f"orbit (mode {mode + 1})")
        k = 10          # the whirl arrow: the orbit's last points before t = 0 … t = 0
        _named_arrow(sk, end_x - oy[-1 - k], y0 + ox[-1 - k], end_x - oy[0], y0 + ox[0],
                     f"whirl (mode {mode + 1})", color=color, width=2.5)
        tail = np.array([-oy[-1 - k], ox[-1 - k]])
        out = 16 * tail / max(float(np.hypot(*tail)), 1e-300)   # px, away from the axis
        sk.label(end_x + tail[0], y0 + tail[1], "ω", color=color, shift=tuple(out))
        r_spin = 0.36 * diameter
        a0, a1 = math.radians(200), math.radians(330)       # counter-clockwise: +z spin
        sk.arc(end_x - oy[0], y0 + ox[0], r_spin, a0, a1, color=INK, width=1.8)
        _named_arrow(sk, end_x - oy[0] + r_spin * math.cos(a1 - 0.15),
                     y0 + ox[0] + r_spin * math.sin(a1 - 0.15),
                     end_x - oy[0] + r_spin * math.cos(a1), y0 + ox[0] + r_spin * math.sin(a1),
                     f"end-view spin (mode {mode + 1})", width=2.0)
        sk.label(end_x - oy[0] + r_spin * math.cos(a0), y0 + ox[0] + r_spin * math.sin(a0),
                 "Ω", shift=(-10, -4))
    # dimensions, on the first row: the overhang and the disc's diameter
    zd = float(z_mm[disc.node])
    nodes = [s.node for s in rotor.supports if isinstance(getattr(s, "node", None), int)]
    if nodes:
        z_support = float(z_mm[min(nodes, key=lambda i: abs(z_mm[i] - zd))])
        if z_support != zd:
            y_dim = -0.5 * diameter - 0.4 * size
            sk.dimension(z_support, y_dim, zd, y_dim, f"{abs(zd - z_support):.4g} mm")
    y_dim = -0.5 * diameter - 1.3 * drawn_max
    sk.dimension(end_x - 0.5 * diameter, y_dim, end_x + 0.5 * diameter, y_dim,
                 f"Ø{diameter:.4g} mm")
    bottom = -(len(modes) - 1) * pitch - 0.5 * diameter - 1.6 * size
    _caption(sk, -0.04 * length, bottom,
             f"Rotor to scale (mm). Deflection exaggerated: a mode<br>shape has no amplitude "
             f"of its own; its largest deflection<br>is drawn as {drawn_max:.3g} mm, "
             f"{100 * deflection:.3g} % of the shaft length.<br>End view from the free end: "
             f"z towards you, x up, y to the left.")
    return sk.figure(height=height)


def gyroscopic_moment_drawing(disc: Disc, speed: float, precession_rate: float, *,
                              dt: float | None = None, height: int = 400) -> go.Figure:
    """The gyroscopic moment of a spinning, precessing disc (thesis Fig. 3.10), to scale.

    Seen along the precession axis y (towards the reader; z to the right, x up): the disc
    spins at Ω about its axis, which turns about y at the precession rate θ̇. Its angular
    momentum I_p·Ω lies along the spin axis; at t and at t + δt the two vectors differ by the
    angle θ̇·δt, so by ΔH = I_p·Ω·θ̇·δt along x (to first order; the drawn chord is
    2·I_p·Ω·sin(θ̇δt/2)). Turning the momentum needs the moment M_g = ΔH/δt = I_p·Ω·θ̇ about
    x, which the shaft applies to the disc (and the disc, reversed, to the shaft). The disc is
    drawn in mm as the solid cylinder of its mass, Iₚ and I_d, at t (solid) and t + δt
    (dashed); the vectors to one momentum scale, so ΔH/H is the model's θ̇·δt. The labels
    give H, ΔH and M_g in N·m·s and N·m.

    Parameters
    ----------
    disc : Disc
        The disc (its Iₚ > 0; its mass and inertias give the drawn cylinder).
    speed : float
        Spin speed Ω, rad/s, in (0, 1e7].
    precession_rate : float
        Precession rate θ̇ about y, rad/s, finite and ≠ 0 (negative: clockwise as drawn).
    dt : float, optional
        The time step δt, s, > 0 with |θ̇|·δt ≤ 0.6 rad (the angle drawn); default
        0.3 rad / |θ̇|.
    height : int, optional
        Figure height, px, in [200, 1200]; default 400.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing (equal scales, no axes).

    Raises
    ------
    TypeError
        If ``disc`` is not a Disc or a number is not real.
    ValueError
        If the disc has no polar inertia, or ``speed``, ``precession_rate``, ``dt`` or
        ``height`` lies outside its range.
    """
    if not isinstance(disc, Disc):
        raise TypeError(f"disc must be a rotorlab Disc, got {type(disc).__name__}")
    speed = v.speed("speed", v.positive("speed", speed, "rad/s"))
    rate = v.real("precession_rate", precession_rate, "rad/s")
    if rate == 0.0:
        raise ValueError("precession_rate=0 rad/s: a disc that does not precess needs no "
                         "gyroscopic moment; give a rate ≠ 0")
    dt = 0.3 / abs(rate) if dt is None else v.positive("dt", dt, "s")
    if abs(rate) * dt > 0.6:
        raise ValueError(f"dt={dt:.6g} s: the angle |θ̇|·δt = {abs(rate) * dt:.3g} rad must be "
                         "at most 0.6 rad (a small turn of the axis)")
    height = v.integer("height", height, 200, 1200)
    diameter, width = (x * _MM for x in _disc_cylinder(disc))
    angle = rate * dt
    momentum = disc.polar_inertia * speed              # H = Iₚ Ω, N·m·s
    moment = momentum * rate                           # M_g = Iₚ Ω θ̇, N·m
    arm = 1.5 * diameter                               # drawn length of H, mm
    per_mm = momentum / arm                            # the momentum scale, N·m·s per mm
    sk = Sketch()
    # axes: z (the spin axis at t) to the right, x up, y (the precession axis) towards you
    sk.line([-0.45 * diameter, 1.9 * arm], [0.0, 0.0], color=HATCH, width=1, dash="dashdot")
    sk.line([0.0, 0.0], [-0.7 * diameter, 0.75 * diameter], color=HATCH, width=1, dash="dashdot")
    sk.label(1.9 * arm, 0.0, "z", color=HATCH, shift=(10, 0))
    sk.label(0.0, 0.75 * diameter, "x", color=HATCH, shift=(0, 10))
    # the disc at t (filled) and at t + δt (dashed), and its spin axis then
    rx = [-0.5 * width, 0.5 * width, 0.5 * width, -0.5 * width]
    ry = [-0.5 * diameter, -0.5 * diameter, 0.5 * diameter, 0.5 * diameter]
    sk.polygon(rx, ry, fill=_STEEL_FILL, name="disc at t")
    later_x, later_y = _rotated(0.0, 0.0, rx + rx[:1], ry + ry[:1], angle)
    sk.line(later_x, later_y, color=INK, width=1.2, dash="dash", name="disc at t + δt")
    ax, ay = _rotated(0.0, 0.0, [-0.45 * diameter, 1.3 * arm], [0.0, 0.0], angle)
    sk.line(ax, ay, color=HATCH, width=1, dash="dot")
    sk.circle(0.0, 0.0, 0.035 * diameter, fill="white")
    sk.circle(0.0, 0.0, 0.008 * diameter, fill=INK)
    sk.label(-0.5 * width - 0.12 * diameter, -0.2 * diameter, "y ⊙: the<br>precession<br>axis",
             color=HATCH, anchor="right")
    sk.annotations[-1].update(align="right")
    # the angular momentum at t and t + δt, and their difference
    h0 = (arm, 0.0)
    h1 = (arm * math.cos(angle), arm * math.sin(angle))
    blue, red, green = WHIRL_COLORS["forward"], WHIRL_COLORS["backward"], COLORS["series"]
    _named_arrow(sk, 0.0, 0.0, *h0, "H(t)", color=blue, width=3)
    sk.label(*h0, f"I<sub>p</sub>Ω = {momentum:.3g} N·m·s", color=blue,
             shift=(0, -16 if angle > 0 else 16))
    _named_arrow(sk, 0.0, 0.0, *h1, "H(t+δt)", color=blue, width=3)
    sk.label(*h1, "I<sub>p</sub>Ω at t + δt", color=blue, shift=(0, 14 if angle > 0 else -14))
    _named_arrow(sk, *h0, *h1, "ΔH", color=red, width=3)
    sk.label(h0[0], 0.5 * h1[1], f"ΔH = I<sub>p</sub>Ωθ̇δt<br>= {momentum * abs(angle):.3g} "
             "N·m·s", color=red, shift=(12, 0), anchor="left")
    sk.annotations[-1].update(align="left")
    # the precession: the axis turns by θ̇δt about y
    t = np.linspace(0.0, angle, 24)
    r_arc = 0.62 * arm
    sk.line(r_arc * np.cos(t), r_arc * np.sin(t), color=INK, width=1.5)
    _named_arrow(sk, r_arc * math.cos(0.8 * angle), r_arc * math.sin(0.8 * angle),
                 r_arc * math.cos(angle), r_arc * math.sin(angle), "precession", width=1.5)
    sk.label(r_arc * math.cos(0.5 * angle), r_arc * math.sin(0.5 * angle),
             f"θ̇δt = {math.degrees(angle):.3g}°", shift=(8, 10 if angle > 0 else -10),
             anchor="left")
    # the spin about the axis, and the moment that turns it: along x, ΔH/δt
    _turn_arrow(sk, 0.5 * width + 0.22 * arm, 0.0, 0.55 * diameter, 1.0, color=INK,
                name="spin", text="Ω")
    z_m = 1.6 * arm
    tip = math.copysign(momentum * abs(angle) / per_mm, angle)     # M_g·δt = ΔH, drawn
    _named_arrow(sk, z_m, 0.0, z_m, tip, "M_g", color=green, width=4)
    sk.label(z_m, 0.5 * tip, f"M<sub>g</sub> = I<sub>p</sub>Ωθ̇<br>= {moment:.3g} N·m<br>"
             "about x", color=green, shift=(10, 0), anchor="left")
    sk.annotations[-1].update(align="left")
    _caption(sk, -0.45 * diameter, -0.7 * diameter - 0.1 * arm,
             f"Ω = {to_rpm(speed):.0f} rpm, θ̇ = {rate:.3g} rad/s, δt = {1e3 * dt:.3g} ms. "
             f"Disc Ø{diameter:.3g} × {width:.3g} mm to scale; vectors to "
             f"{per_mm:.3g} N·m·s per mm<br>(M<sub>g</sub> drawn as M<sub>g</sub>δt = ΔH)")
    return sk.figure(height=height)
