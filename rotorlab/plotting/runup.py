"""Figures of a run-up (:class:`rotorlab.signal.runup_analysis.RunupAnalysis`): the STFT
Campbell diagram with the shaft orders and the linear model's natural frequencies drawn
over it, the order map, the order cuts, and the fixed-rate spectrum beside the order
spectrum.

Every builder is ``fn(result, *, ..., fig=None) -> go.Figure``: given a figure it made before
(e.g. a ``go.FigureWidget``) it writes the new data into the same traces — their number is
fixed, never set by the data (all natural-frequency branches share one trace, separated by
gaps) — which is what the app does inside ``fig.batch_update()``. Display units (rpm, dB)
live here. Labels are Unicode and plotly's ``<sub>``/``<sup>``: no LaTeX.

Two drawings belong to the same lesson (notebook 08): the measurement set-up of a run-up test
(:func:`measurement_setup_drawing`: the rotor to scale, the accelerometers on the bearing
housings with their directions, the tacho on the shaft) and the idea of computed order
tracking (:func:`angular_resampling_drawing`: samples at equal increments of shaft angle on a
speed ramp, which crowd in time as the speed rises).
"""

from __future__ import annotations

import math

import numpy as np
import plotly.graph_objects as go
from plotly.subplots import make_subplots

from .. import _validate as v
from ..rotor import BallBearingSupport, Belt, Rotor
from ..signal.runup_analysis import RunupAnalysis
from ..units import to_rpm
from .drawing import HATCH, INK, Sketch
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


# ---------------------------------------------------------------- drawings

#: The accelerometer directions of a housing, as :func:`rotorlab.signal.runup_analysis` names
#: them: x horizontal, y vertical.
_SENSOR_DIRECTIONS = ("horizontal", "vertical")
_STEEL_FILL = "#c9ced6"
_HOUSING_FILL = "#e4e7ed"
_SENSOR_FILL = "#4a5260"
_SELECTED = COLORS["outer"]


def equivalent_disc(disc) -> tuple[float, float]:
    """The solid cylinder with a disc's mass and inertias, for drawing it.

    D = √(8 Iₚ/m) and w = √(12 (I_d − Iₚ/2)/m), from Iₚ = m D²/8 and I_d = Iₚ/2 + m w²/12 (a
    bored disc draws a little larger than its outer diameter: √(D² + d²)).

    Parameters
    ----------
    disc : Disc
        The disc.

    Returns
    -------
    tuple of float
        (diameter, width), m; the width is 0 for a disc whose I_d is at most Iₚ/2 (thin).
    """
    d = math.sqrt(8.0 * disc.polar_inertia / disc.mass)
    w2 = 12.0 * (disc.diametral_inertia - 0.5 * disc.polar_inertia) / disc.mass
    return d, math.sqrt(max(0.0, w2))


def _bearing_size(bearing) -> tuple[float, float]:
    """(outside diameter, width) of a bearing, m; estimated from the balls when the
    bearing has no boundary dimensions."""
    od = bearing.outside_diameter or bearing.pitch_diameter + 1.5 * bearing.ball_diameter
    width = bearing.width or 1.6 * bearing.ball_diameter
    return od, width


def _shaft_diameter_at(rotor: Rotor, node: int) -> float:
    """Outer diameter of the element to the left of ``node`` (the right one at node 0), m."""
    elements = rotor.elements
    return elements[max(node - 1, 0)][1].outer_diameter


def _sensor_of(sensor, letters) -> tuple[str, str]:
    if not isinstance(sensor, tuple | list) or len(sensor) != 2:
        raise TypeError(f"sensor must be a (housing, direction) pair such as ('B', "
                        f"'vertical'), got {sensor!r}")
    name = str(sensor[0]).removeprefix("housing ").strip().upper()
    if name not in letters:
        raise ValueError(f"sensor={tuple(sensor)!r}: the rotor's housings are "
                         f"{', '.join(letters)} (in the order of its ball bearings)")
    v.choice("sensor direction", sensor[1], _SENSOR_DIRECTIONS)
    return name, sensor[1]


def _accelerometer(sk: Sketch, xc: float, yc: float, a: float, *, selected: bool,
                   name: str, into_page: bool = False) -> None:
    """A square accelerometer of side ``a`` centred at (xc, yc); ``into_page`` marks its axis
    ⊗ (pointing into the drawing)."""
    sk.rectangle(xc - a / 2, yc - a / 2, xc + a / 2, yc + a / 2,
                 fill=_SELECTED if selected else _SENSOR_FILL, name=name)
    if into_page:
        r = 0.36 * a
        sk.circle(xc, yc, r, color="white", width=1.2)
        c = r / math.sqrt(2.0)
        sk.line([xc - c, xc + c, np.nan, xc - c, xc + c], [yc - c, yc + c, np.nan, yc + c, yc - c],
                color="white", width=1.2)


def measurement_setup_drawing(rotor: Rotor, *, sensor=("B", "vertical"),
                              height: int = 360) -> go.Figure:
    """The measurement set-up of a run-up test: the rotor, its housed ball bearings, the
    accelerometers and the tacho.

    Left, the side elevation (z along the shaft to the right, y up; x points into the
    drawing): the shaft sections, the discs, the ball bearings (outer ring and two balls) in
    their housings on the ground, an accelerometer on top of each housing (vertical, y) and
    one on its side (horizontal, x: ⊗), the tacho probe over the shaft with its reflective
    mark, and the belt's pull. Right, the last housing seen from the free end (x to the
    right, y up) with the bearing's balls and both accelerometers. The accelerometer of
    ``sensor`` is red. Dimensions: the axial distances between the discs and the bearings,
    in mm (the labels are the numbers, "mm" written once).

    To scale (in mm): the shaft (lengths and diameters), the node positions, the bearings
    (outside diameter, width, pitch circle, ball diameter, number of balls) and the discs,
    each drawn as the solid cylinder of its mass and inertias (:func:`equivalent_disc`).
    Schematic: the housings' outline (the model has their mass and stiffness, not their
    shape), the sensors and the tacho.

    Parameters
    ----------
    rotor : Rotor
        A rotor on :class:`~rotorlab.rotor.BallBearingSupport` bearings, each in a
        :class:`~rotorlab.rotor.Housing` (the housings are lettered A, B, … in the order of
        the ball bearings, as :func:`rotorlab.signal.runup_analysis` letters them).
    sensor : (housing, direction), optional
        The accelerometer to highlight: a housing letter and "horizontal" or "vertical";
        default ("B", "vertical"), the thesis's channel.
    height : int, optional
        Figure height, px, in [200, 1200]; default 360.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing. Accelerometers are the traces named "accelerometer <letter>
        <direction>" (both views), balls "ball".

    Raises
    ------
    TypeError
        If ``rotor`` is not a Rotor or ``sensor`` not a pair.
    ValueError
        If the rotor has no ball bearing, a ball bearing has no housing, or ``sensor`` names a
        housing or direction the rotor does not have.
    """
    v.instance("rotor", rotor, Rotor)
    height = v.integer("height", height, 200, 1200)
    ball = [s for s in rotor.supports if isinstance(s, BallBearingSupport)]
    if not ball:
        raise ValueError("rotor has no BallBearingSupport: a run-up test measures on the "
                         "housings of its ball bearings")
    bare = [s.node for s in ball if s.housing is None]
    if bare:
        raise ValueError(f"rotor: the ball bearing(s) at node(s) {bare} have no Housing; the "
                         "accelerometers sit on housings (BallBearingSupport(..., "
                         "housing=rotorlab.Housing(...)))")
    letters = [chr(ord("A") + k) for k in range(len(ball))]
    chosen = _sensor_of(sensor, letters)
    mm = 1e3
    z = rotor.node_positions * mm
    sk = Sketch()
    # the housings (schematic) on the ground, with their bearings
    od, bw = (x * mm for x in _bearing_size(ball[0].bearing))
    centre = od                            # shaft centre above the housings' feet, mm
    ground = -centre
    discs = [(d, *(x * mm for x in equivalent_disc(d))) for d in rotor.discs]
    for s, letter in zip(ball, letters, strict=True):
        o, w = (x * mm for x in _bearing_size(s.bearing))
        zb, top = z[s.node], 0.75 * o
        sk.polygon([zb - 3 * w, zb + 3 * w, zb + 3 * w, zb + 1.5 * w, zb + 1.5 * w,
                    zb - 1.5 * w, zb - 1.5 * w, zb - 3 * w],
                   [ground, ground, ground + 0.2 * o, ground + 0.2 * o, top, top,
                    ground + 0.2 * o, ground + 0.2 * o], fill=_HOUSING_FILL)
        sk.rectangle(zb - w / 2, -o / 2, zb + w / 2, o / 2, fill="white")
        a = 0.22 * o
        _accelerometer(sk, zb, top + a / 2, a, selected=chosen == (letter, "vertical"),
                       name=f"accelerometer {letter} vertical")
        sk.arrow(zb, top + a, zb, top + 2.6 * a)
        sk.label(zb, top + 2.6 * a, f"<b>{letter}</b>  y", shift=(0, 10))
        yx = 0.5 * (ground + 0.2 * o - o / 2)
        _accelerometer(sk, zb, yx, a, into_page=True, selected=chosen == (letter, "horizontal"),
                       name=f"accelerometer {letter} horizontal")
        sk.label(zb + 1.5 * w, yx, "x", anchor="left", shift=(3, 0))
    lo = min(z[s.node] for s in ball) - 4 * bw
    hi = max(z[s.node] for s in ball) + 4 * bw
    sk.ground(lo, hi, ground, depth=0.25 * od)
    # the shaft, the discs, the balls (over the shaft's outline)
    z0 = 0.0
    for section in rotor.shaft:
        r = section.outer_diameter * mm / 2
        sk.rectangle(z0, -r, z0 + section.length * mm, r, fill=_STEEL_FILL, width=1.2)
        z0 += section.length * mm
    length = z0
    for d, dia, wid in discs:
        wid = max(wid, 0.012 * length)
        sk.rectangle(z[d.node] - wid / 2, -dia / 2, z[d.node] + wid / 2, dia / 2,
                     fill=COLORS["ring"])
        sk.label(z[d.node], dia / 2, d.name or "disc", shift=(0, 10))
    for s in ball:
        zb, b = z[s.node], s.bearing
        for y in (-0.5, 0.5):
            sk.circle(zb, y * b.pitch_diameter * mm, b.ball_diameter * mm / 2,
                      fill=COLORS["ball"], width=1.0, name="ball")
    # the belt's pull and the tacho
    for belt in (s for s in rotor.supports if isinstance(s, Belt)):
        zp = z[belt.node]
        reach = max((dia / 2 for d, dia, _ in discs if d.node == belt.node), default=0.0)
        ux, uy = -math.cos(belt.angle), -math.sin(belt.angle)   # towards the motor's pulley
        tail = (zp, reach * (1.0 if uy > 0 else -1.0))
        head = (tail[0] + 0.18 * length * ux, tail[1] + 0.18 * length * uy)
        sk.arrow(*tail, *head)
        sk.label(*head, f"belt to the motor, pull {belt.pull:.0f} N", anchor="left",
                 shift=(8, 0))
    # the tacho over the middle of the longest free stretch of shaft between the stations
    # (discs and bearings), aimed at a reflective mark on the shaft
    stations = sorted({float(z[d.node]) for d in rotor.discs} | {float(z[s.node]) for s in ball}
                      | {0.0, length})
    gaps = [(b_ - a_, 0.5 * (a_ + b_)) for a_, b_ in zip(stations[:-1], stations[1:],
                                                          strict=True)]
    zt = max(gaps)[1]
    rs = _shaft_diameter_at(rotor, int(np.argmin(np.abs(z - zt)))) * mm / 2
    sk.rectangle(zt - 2.5, rs - 1.5, zt + 2.5, rs, fill=INK, width=0.5)
    sk.rectangle(zt - 4, rs + 8, zt + 4, rs + 8 + 0.4 * od, fill=_SENSOR_FILL, name="tacho")
    sk.label(zt, rs + 8 + 0.4 * od, "tacho → θ(t)", shift=(0, 12))
    # dimensions between the discs and the bearings, below everything
    stations = sorted({float(z[d.node]) for d in rotor.discs} | {float(z[s.node]) for s in ball})
    rs = _shaft_diameter_at(rotor, 0) * mm / 2
    below = min([ground - 0.25 * od] + [-dia / 2 for _, dia, _ in discs]) - 0.15 * od
    for a_, b_ in zip(stations[:-1], stations[1:], strict=True):
        sk.dimension(a_, -rs, b_, -rs, f"{b_ - a_:.4g}", offset=below + rs)
    sk.label(stations[-1], below, "mm", anchor="left", shift=(6, 0))
    # axes: z to the right, y up, x into the drawing
    left = min([0.0, lo] + [z[d.node] - dia / 2 for d, dia, _ in discs if z[d.node] < lo])
    ax0, ay0, arm = left - 1.1 * od, ground, 0.45 * od
    sk.arrow(ax0, ay0, ax0 + arm, ay0)
    sk.label(ax0 + arm, ay0, "z", anchor="left", shift=(4, 0))
    sk.arrow(ax0, ay0, ax0, ay0 + arm)
    sk.label(ax0, ay0 + arm, "y", shift=(0, 10))
    sk.circle(ax0, ay0, 0.08 * od, width=1.2)
    c = 0.08 * od / math.sqrt(2.0)
    sk.line([ax0 - c, ax0 + c, np.nan, ax0 - c, ax0 + c], [ay0 - c, ay0 + c, np.nan, ay0 + c,
                                                            ay0 - c], width=1.2)
    sk.label(ax0, ay0, "x", anchor="right", shift=(-8, -8))
    # the last housing seen from the free end: x to the right, y up
    s, letter = ball[-1], letters[-1]
    o, w = (x * mm for x in _bearing_size(s.bearing))
    b = s.bearing
    xe = length + max([wid / 2 for _, _, wid in discs], default=0.0) + 3.0 * o
    top = 0.75 * o
    sk.polygon([xe - 1.9 * o, xe + 1.9 * o, xe + 1.9 * o, xe + 0.9 * o, xe + 0.9 * o,
                xe - 0.9 * o, xe - 0.9 * o, xe - 1.9 * o],
               [ground, ground, ground + 0.2 * o, ground + 0.2 * o, top, top,
                ground + 0.2 * o, ground + 0.2 * o], fill=_HOUSING_FILL)
    sk.ground(xe - 2.1 * o, xe + 2.1 * o, ground, depth=0.25 * od)
    sk.circle(xe, 0.0, o / 2, fill="white")
    sk.circle(xe, 0.0, b.pitch_diameter * mm / 2, dash="dot", width=1.0, color=HATCH)
    for k in range(b.n_balls):
        phi = 2 * math.pi * k / b.n_balls - math.pi / 2
        sk.circle(xe + b.pitch_diameter * mm / 2 * math.cos(phi),
                  b.pitch_diameter * mm / 2 * math.sin(phi), b.ball_diameter * mm / 2,
                  fill=COLORS["ball"], width=1.0, name="ball")
    sk.circle(xe, 0.0, _shaft_diameter_at(rotor, s.node) * mm / 2, fill=_STEEL_FILL)
    a = 0.22 * o
    _accelerometer(sk, xe, top + a / 2, a, selected=chosen == (letter, "vertical"),
                   name=f"accelerometer {letter} vertical")
    sk.arrow(xe, top + a, xe, top + 2.6 * a)
    sk.label(xe, top + 2.6 * a, "y, vertical", shift=(0, 10))
    _accelerometer(sk, xe + 0.9 * o + a / 2, 0.0, a, selected=chosen == (letter, "horizontal"),
                   name=f"accelerometer {letter} horizontal")
    sk.arrow(xe + 0.9 * o + a, 0.0, xe + 0.9 * o + 2.6 * a, 0.0)
    sk.label(xe + 0.9 * o + 2.6 * a, 0.0, "x, horizontal", anchor="left", shift=(4, 0))
    sk.label(xe, ground - 0.25 * od, f"housing {letter} seen from the free end", shift=(0, -12))
    return sk.figure(height=height)


def angular_resampling_drawing(profile, *, samples_per_rev: int = 8, revolutions: float = 2.0,
                               start: float = 0.0, height: int = 400) -> go.Figure:
    """The idea of computed order tracking: samples at equal increments of shaft angle.

    Above, the shaft angle θ(t) of a speed profile over ``revolutions`` turns from time
    ``start``; the equal angle increments Δθ = 2π/N (horizontal lines) meet the curve at the
    instants t<sub>j</sub> where θ(t<sub>j</sub>) = θ(start) + j·Δθ (vertical lines down to
    the time axis): on a run-up they crowd in time as the speed rises. Below, the same number
    of samples at a constant time step, for comparison. The first and the last interval of
    the angle samples are dimensioned in ms, the window in s; the speeds at its ends in rpm.
    Drawn to scale in time (across) and in angle (up), each axis with its own scale.

    Parameters
    ----------
    profile : SpeedProfile
        The shaft's speed against time, e.g. ``rotorlab.sim.runup(0, rl.rpm(1200), 10)``: any
        object with ``speed(t)`` (rad/s) and ``angle(t)`` (rad) methods.
    samples_per_rev : int, optional
        N, samples per revolution, in [2, 64]; default 8.
    revolutions : float, optional
        Turns of the shaft drawn, in (0, 20]; N·revolutions must be at most 400 samples;
        default 2.
    start : float, optional
        Time at which the drawing starts, s, ≥ 0; default 0.
    height : int, optional
        Figure height, px, in [200, 1200]; default 400.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing. The samples are the marker traces named "samples at constant angle"
        and "samples at constant time step".

    Raises
    ------
    TypeError
        If ``profile`` has no ``speed`` and ``angle`` methods.
    ValueError
        If an argument is out of range, or the shaft does not turn ``revolutions`` turns after
        ``start`` (it stands still).
    """
    if not all(callable(getattr(profile, m, None)) for m in ("speed", "angle")):
        raise TypeError(f"profile must be a speed profile with speed(t) and angle(t) methods "
                        f"(rotorlab.sim.runup(...)), got {type(profile).__name__}")
    n_rev = v.integer("samples_per_rev", samples_per_rev, 2, 64)
    revs = v.in_range("revolutions", revolutions, 0.0, 20.0, low_open=True)
    if n_rev * revs > 400:
        raise ValueError(f"samples_per_rev={n_rev}, revolutions={revs:g}: {n_rev * revs:g} "
                         "samples; draw at most 400")
    t0 = v.non_negative("start", start, "s")
    height = v.integer("height", height, 200, 1200)
    theta0 = float(profile.angle(t0))
    dtheta = 2 * math.pi / n_rev
    theta1 = theta0 + 2 * math.pi * revs
    span = 1.0
    for _ in range(80):  # the end of the window: double the span until the shaft gets there
        if float(profile.angle(t0 + span)) >= theta1:
            break
        span *= 2.0
    else:
        raise ValueError(f"profile: the shaft does not turn revolutions={revs:g} turns after "
                         f"start={t0:g} s (it stands still)")
    targets = theta0 + dtheta * np.arange(int(math.floor(n_rev * revs + 1e-9)) + 1)
    wanted = np.append(targets, theta1)          # the samples' angles and the window's end
    lo, hi = np.full(wanted.shape, t0), np.full(wanted.shape, t0 + span)
    for _ in range(100):  # θ(t) is non-decreasing: bisection to the instants θ(t_j) = θ_j
        mid = 0.5 * (lo + hi)
        below = np.asarray(profile.angle(mid), dtype=float) < wanted
        lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
    found = 0.5 * (lo + hi)
    times, t1 = found[:-1], float(found[-1])
    times[0] = t0
    wide, tall = 10.0, 5.0                       # drawing units across (time) and up (angle)

    def x_of(t):
        return (np.asarray(t, dtype=float) - t0) / (t1 - t0) * wide

    def y_of(theta):
        return (np.asarray(theta, dtype=float) - theta0) / (theta1 - theta0) * tall

    sk = Sketch()
    sk.arrow(0.0, 0.0, wide + 0.7, 0.0)
    sk.label(wide + 0.7, 0.0, "t", anchor="left", shift=(6, 0))
    sk.arrow(0.0, 0.0, 0.0, tall + 0.7)
    sk.label(0.0, tall + 0.7, "θ", shift=(0, 10))
    xs, ys = x_of(times), y_of(targets)
    gx, gy = [], []
    for x, y in zip(xs[1:], ys[1:], strict=True):
        gx += [0.0, x, x, np.nan]
        gy += [y, y, 0.0, np.nan]
    sk.line(gx, gy, color=HATCH, width=1.0, dash="dot")
    fine = np.linspace(t0, t1, 400)
    sk.line(x_of(fine), y_of(profile.angle(fine)), color=COLORS["inner"], width=2.5,
            name="shaft angle")
    sk.label(x_of(fine[-1]), y_of(theta1), "θ(t)", color=COLORS["inner"], anchor="left",
             shift=(6, 0))
    row = -2.0
    sk.line([0.0, wide], [row, row], color=INK, width=1.0)

    def samples(x, y, name, color):
        sk.traces.append(go.Scatter(x=list(x), y=list(y), mode="markers", name=name,
                                    hoverinfo="skip",
                                    marker=dict(size=8, color=color, line=dict(width=0))))

    samples(xs, np.zeros(xs.size), "samples at constant angle", COLORS["outer"])
    samples(np.linspace(0.0, wide, xs.size), np.full(xs.size, row),
            "samples at constant time step", INK)
    sk.label(0.0, -1.25, f"constant Δθ = 2π/{n_rev}: the samples crowd in time as the speed "
             "rises", anchor="left", color=COLORS["outer"])
    sk.label(0.0, row - 0.5, "constant Δt: fixed-rate sampling, as many samples",
             anchor="left")
    sk.dimension(-0.45, ys[-2], -0.45, ys[-1], "")
    sk.label(-0.6, 0.5 * (ys[-2] + ys[-1]), f"Δθ = 2π/{n_rev}", anchor="right")
    if xs.size > 2:
        dt_first, dt_last = (times[1] - times[0]) * 1e3, (times[-1] - times[-2]) * 1e3
        sk.dimension(xs[0], -0.6, xs[1], -0.6, f"{dt_first:.3g} ms")
        sk.dimension(xs[-2], -0.6, xs[-1], -0.6, "")
        sk.label(xs[-1], -0.6, f"{dt_last:.3g} ms", anchor="left", shift=(6, 0))
    bottom = row - 1.3
    sk.dimension(0.0, bottom, wide, bottom,
                 f"{t1 - t0:.3g} s, {revs:g} revolutions, {xs.size} samples")
    for t, x, side in ((t0, 0.0, "right"), (t1, wide, "left")):
        sk.label(x, bottom, f"{float(to_rpm(profile.speed(t))):.0f} rpm", anchor=side,
                 shift=(-6 if side == "right" else 6, 0))
    return sk.figure(height=height, xrange=(-2.6, wide + 1.6),
                     yrange=(bottom - 0.6, tall + 1.2))
