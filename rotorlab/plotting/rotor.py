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

from ..linear.campbell import CampbellResult
from ..linear.modal import ModalResult
from ..rotor.components import Disc
from ..rotor.supports import Joint
from ..units import to_rpm
from .theme import COLORS, apply_theme, update_traces_in_place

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
