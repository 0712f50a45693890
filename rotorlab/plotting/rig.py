"""Figures for the thesis test rig: the support-model table (the five natural frequencies of
each support model beside the measured ones and the thesis's own predictions, with their
errors), a mark for the torsional mode on a Campbell diagram, and two drawings: a rotor on
its supports to scale (:func:`rig_drawing`) and the support models side by side
(:func:`support_models_drawing`).

Modes follow :data:`rotorlab.rig.THESIS_MODES` (1st bending H, 1st bending V,
torsion, 2nd bending H, 2nd bending V); frequencies in Hz, errors in % of the measured value.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import plotly.graph_objects as go
from plotly.subplots import make_subplots

from .. import _validate as v
from ..bearing import BallBearing
from ..bearing import bearing as catalogue
from ..rig import (
    RIG_DIMENSIONS,
    RIG_FITTED,
    RIG_HOUSING_DAMPING_RATIO,
    THESIS_FREQUENCIES,
    THESIS_MODES,
)
from ..rotor import BallBearingSupport, Belt, Housing, Joint, LinearBearing, Rotor
from .drawing import HATCH, INK, Sketch
from .theme import COLORS, apply_theme

#: one colour per support model, the same in the table and the bars
VARIANT_COLORS = {
    "cylindrical": COLORS["cage"],
    "spherical": COLORS["ball"],
    "ball-bearing": COLORS["inner"],
    "improved": COLORS["series"],
}
_FALLBACK = ("#8c564b", "#e377c2", "#17becf", "#bcbd22")
_HIGHLIGHT = "#fff4cc"
_HEADER = "#e9edf3"
_PLAIN = "white"


def _frequencies(name: str, values, n: int) -> np.ndarray:
    f = np.asarray(values, dtype=float)
    if f.shape != (n,):
        raise ValueError(f"{name}: expected {n} frequencies (Hz, one per mode), got shape "
                         f"{f.shape}")
    if not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise ValueError(f"{name}={f.tolist()}: every frequency must be finite and > 0 Hz")
    return f


def errors_percent(frequencies_hz, measured_hz) -> np.ndarray:
    """100 (f − f<sub>measured</sub>)/f<sub>measured</sub>, element by element (%).

    Parameters
    ----------
    frequencies_hz : array_like
        Model frequencies, Hz.
    measured_hz : array_like
        Measured frequencies, Hz (broadcast against ``frequencies_hz``).

    Returns
    -------
    ndarray
        Errors, % of the measured value.
    """
    f = np.asarray(frequencies_hz, dtype=float)
    m = np.asarray(measured_hz, dtype=float)
    return 100.0 * (f / m - 1.0)


def _color(variant: str, k: int) -> str:
    return VARIANT_COLORS.get(variant, _FALLBACK[k % len(_FALLBACK)])


def _cell(f: float, err: float | None) -> str:
    return f"{f:.2f}" if err is None else f"{f:.2f} ({err:+.1f} %)"


def _table_data(models, thesis, measured, modes, selected):
    rows = [("measured (thesis Table 6.1)", measured, None, None)]
    for variant, f in models.items():
        rows.append((f"{variant}: rotorlab", f, errors_percent(f, measured), variant))
        if variant in thesis:
            t = thesis[variant]
            rows.append((f"{variant}: thesis", t, errors_percent(t, measured), variant))
    columns = [[r[0] for r in rows]]
    for i in range(len(modes)):
        columns.append([_cell(r[1][i], None if r[2] is None else r[2][i]) for r in rows])
    worst = ["–" if r[2] is None else f"{np.max(np.abs(r[2])):.1f} %" for r in rows]
    columns.append(worst)
    fill = [_HIGHLIGHT if r[3] is not None and r[3] == selected else _PLAIN for r in rows]
    return dict(header=dict(values=["model"] + [f"{m} (Hz)" for m in modes]
                            + ["worst |error|"]),
                cells=dict(values=columns, fill=dict(color=[fill] * len(columns))))


def _bar_data(models, thesis, measured, modes):
    data = []
    for variant, f in models.items():
        err = errors_percent(f, measured)
        data.append(dict(x=list(modes), y=err, customdata=np.column_stack([f, measured]),
                         text=[f"{e:+.1f}" for e in err], name=f"{variant} (rotorlab)"))
        t = thesis.get(variant)
        if t is None:
            data.append(dict(x=list(modes), y=np.full(len(modes), np.nan),
                             customdata=np.full((len(modes), 2), np.nan), text=[""] * len(modes),
                             name=f"{variant} (thesis)", showlegend=False))
        else:
            et = errors_percent(t, measured)
            data.append(dict(x=list(modes), y=et, customdata=np.column_stack([t, measured]),
                             text=[f"{e:+.1f}" for e in et], name=f"{variant} (thesis)",
                             showlegend=True))
    return data


def support_models_figure(models: Mapping[str, object], *, measured=None, thesis=None,
                          modes=None, selected: str | None = None, fig=None) -> go.Figure:
    """The support-model table of the thesis rig.

    Top: a table, one row per model (rotorlab's and, where given, the thesis's), each cell
    "f (error %)". Below: the error in % of the measured frequency per mode as grouped bars,
    rotorlab solid and the thesis hatched, in the model's colour, with frequency and
    measurement in the hover. 1 + 2·len(models) traces.

    Parameters
    ----------
    models : Mapping[str, array_like]
        {support model name: natural frequencies (Hz)} computed by rotorlab, one per mode in
        the order of ``modes``; non-empty.
    measured : array_like, optional
        Hz, one per mode, each finite and > 0: the reference of every error; default the
        measured column of thesis Table 6.1.
    thesis : Mapping[str, array_like], optional
        {support model name: the thesis's own predictions (Hz)}; default Tables 4.9, 4.10 and
        6.1 from :data:`~rotorlab.rig.THESIS_FREQUENCIES`; ``{}`` for none. Only the models in
        ``models`` are shown.
    modes : sequence of str, optional
        Mode names; default :data:`~rotorlab.rig.THESIS_MODES`.
    selected : str, optional
        Highlights one model's rows.
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before for as many models: it is updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.

    Raises
    ------
    TypeError
        If ``models`` is not a non-empty mapping or ``thesis`` not a mapping.
    ValueError
        If a set of frequencies does not have one finite value > 0 per mode.
    """
    if not isinstance(models, Mapping) or not models:
        raise TypeError("models must be a non-empty mapping {support model: frequencies in Hz}")
    modes = tuple(THESIS_MODES if modes is None else modes)
    n = len(modes)
    measured = _frequencies("measured", THESIS_FREQUENCIES["measured"] if measured is None
                            else measured, n)
    if thesis is None:
        thesis = {k: v for k, v in THESIS_FREQUENCIES.items() if k != "measured"}
    if not isinstance(thesis, Mapping):
        raise TypeError("thesis must be a mapping {support model: frequencies in Hz} or None")
    models = {str(k): _frequencies(f"models[{k!r}]", v, n) for k, v in models.items()}
    thesis = {str(k): _frequencies(f"thesis[{k!r}]", v, n) for k, v in thesis.items()
              if k in models}
    table = _table_data(models, thesis, measured, modes, selected)
    bars = _bar_data(models, thesis, measured, modes)
    if fig is not None and len(fig.data) == 1 + len(bars):
        fig.data[0].update(table)
        for trace, props in zip(fig.data[1:], bars, strict=True):
            trace.update(props)
        return fig
    n_rows = len(table["cells"]["values"][0])
    table_height = 28 * (n_rows + 1) + 10
    bars_height = 300
    fig = make_subplots(rows=2, cols=1, vertical_spacing=0.08,
                        row_heights=[table_height, bars_height],
                        specs=[[{"type": "table"}], [{"type": "xy"}]])
    fig.add_trace(go.Table(
        columnwidth=[1.9] + [1.35] * n + [0.9],
        header=dict(values=table["header"]["values"], fill_color=_HEADER, align="left",
                    font=dict(size=12), height=26),
        cells=dict(values=table["cells"]["values"], fill=table["cells"]["fill"],
                   align="left", font=dict(size=12), height=24),
    ), row=1, col=1)
    hover = ("%{fullData.name}, %{x}<br>%{customdata[0]:.2f} Hz against %{customdata[1]:.2f}"
             " Hz measured: %{y:+.1f} %<extra></extra>")
    for k, props in enumerate(bars):
        variant = list(models)[k // 2]
        color = _color(variant, k // 2)
        thesis_bar = k % 2 == 1
        fig.add_trace(go.Bar(
            marker=dict(color=color, opacity=0.45 if thesis_bar else 0.95,
                        pattern=dict(shape="/" if thesis_bar else "")),
            textposition="outside", cliponaxis=False, textfont=dict(size=10),
            legendgroup=variant, hovertemplate=hover, **props), row=2, col=1)
    fig.update_layout(barmode="group", bargap=0.18, bargroupgap=0.05)
    fig.update_yaxes(title_text="error against measured (%)", zeroline=True,
                     zerolinecolor="#888", row=2, col=1)
    apply_theme(fig, height=table_height + bars_height + 150,
                title="Natural frequencies of the rig by support model")
    fig.update_layout(legend=dict(orientation="h", yanchor="top", y=-0.06, x=0.0),
                      margin=dict(t=50, b=40))
    return fig


def mark_torsion(fig, torsion_hz: float, text: str = "torsion") -> go.Figure:
    """Draw the torsional natural frequency on a Campbell diagram.

    A horizontal dotted line with a label. The torsional model is separate from the lateral one
    and does not depend on the speed. Replaces the mark drawn before (layout shape named
    "torsion"); call it after :func:`~rotorlab.plotting.campbell_figure` (which resets the
    annotations).

    Parameters
    ----------
    fig : plotly.graph_objects.Figure
        The Campbell diagram, changed in place.
    torsion_hz : float
        The torsional natural frequency, Hz, finite and > 0.
    text : str, optional
        Label before the frequency; default "torsion".

    Returns
    -------
    plotly.graph_objects.Figure
        ``fig`` itself.

    Raises
    ------
    ValueError
        If ``torsion_hz`` is not a finite frequency > 0.
    """
    f = float(torsion_hz)
    if not (math.isfinite(f) and f > 0):
        raise ValueError(f"torsion_hz={torsion_hz!r}: it must be a frequency > 0 Hz")
    shapes = [s for s in (fig.layout.shapes or ()) if s.name != "torsion"]
    shapes.append(dict(type="line", name="torsion", xref="paper", x0=0.0, x1=1.0, y0=f, y1=f,
                       line=dict(color="#444", width=1.5, dash="dot")))
    notes = [a for a in (fig.layout.annotations or ()) if a.name != "torsion"]
    notes.append(dict(name="torsion", xref="paper", x=0.01, y=f, xanchor="left",
                      yanchor="bottom", showarrow=False, font=dict(color="#444"),
                      text=f"{text} {f:.2f} Hz (separate model, independent of speed)"))
    fig.layout.shapes = shapes
    fig.layout.annotations = notes
    return fig


# --------------------------------------------------------------------------- drawings
_STEEL = "#c9d1dc"
_DISC = "#9fb3c8"
_HOUSING = "#ead9b0"
_BEARING = "#f4c890"
_LABEL = 11


def _mm(length: float) -> str:
    """A length in m as the drawings label it: mm, up to 4 significant digits."""
    return f"{1e3 * length:.4g}"


def _power(x: float) -> str:
    """x to two significant digits as a·10^n, in HTML."""
    mantissa, exponent = f"{x:.1e}".split("e")
    return f"{mantissa}·10<sup>{int(exponent)}</sup>"


def disc_drawn_size(disc, bore: float) -> tuple[float, float]:
    """The outer diameter and width of the cylinder a :class:`~rotorlab.rotor.Disc` is drawn
    as: the cylinder with the disc's mass and inertias on a bore (``Disc.from_geometry``
    inverted).

    Parameters
    ----------
    disc : Disc
        The disc: mass m (kg), polar and diametral inertias Iₚ, I_d (kg·m²).
    bore : float
        Bore d, m, ≥ 0: the shaft's diameter where the disc sits.

    Returns
    -------
    (float, float)
        Outer diameter D = √(8Iₚ/m − d²) and width w = √(12(I_d − Iₚ/2)/m), m. D is 0 when
        the inertia is too small for a cylinder on that bore (a lumped mass) and w is 0 for a
        thin disc (I_d ≤ Iₚ/2).
    """
    d2 = 8.0 * disc.polar_inertia / disc.mass - bore**2
    outer = math.sqrt(d2) if d2 > bore**2 else 0.0
    w2 = 12.0 * (disc.diametral_inertia - 0.5 * disc.polar_inertia) / disc.mass
    return outer, (math.sqrt(w2) if w2 > 0 else 0.0)


def _sections(rotor):
    """(z0, z1, section) of every shaft section, m."""
    z, out = 0.0, []
    for s in rotor.shaft:
        out.append((z, z + s.length, s))
        z += s.length
    return out


def _shaft_diameter_at(sections, z: float) -> float:
    tol = 1e-9
    return max(s.outer_diameter for z0, z1, s in sections if z0 - tol <= z <= z1 + tol)


def _spring_damper(sk: Sketch, x: float, y0: float, y1: float, u: float, damping: bool,
                   name: str) -> None:
    """A vertical spring from y0 down to y1 at x, with a damper in parallel if asked."""
    if not damping:
        sk.spring(x, y0, x, y1, coils=4, amplitude=0.25 * u)
        sk.traces[-1].name = name
        return
    dx = 0.45 * u
    for y in (y0, y1):
        sk.line([x - dx, x + dx], [y, y], width=2)
    sk.spring(x - dx, y0, x - dx, y1, coils=4, amplitude=0.22 * u)
    sk.traces[-1].name = name
    sk.damper(x + dx, y0, x + dx, y1, size=0.18 * u)


def rig_drawing(rotor, *, nodes=None, diameter_scale: float = 1.0, show_nodes: bool = False,
                height: int = 400) -> go.Figure:
    """A rotor on its supports, drawn to scale from its model (side view, z to the right).

    Shaft sections are rectangles of their length and outer diameter; each
    :class:`~rotorlab.rotor.Disc` is the cylinder of its mass and inertias on the shaft's
    diameter (:func:`disc_drawn_size`; a thin disc is a plate); a point mass is a dot.
    Supports hang from the shaft to a common ground: a :class:`~rotorlab.rotor.Joint` is a
    clamping sleeve ("cylindrical") or a pin ("spherical") on a rigid post; a
    :class:`~rotorlab.rotor.LinearBearing` or :class:`~rotorlab.rotor.BallBearingSupport` is a
    bearing block (a ball bearing's outside diameter and width when its geometry gives them)
    on a spring, or on a spring to its :class:`~rotorlab.rotor.Housing` (a block, labelled with
    its mass) standing on a spring and a damper; a :class:`~rotorlab.rotor.Belt` is a spring
    with an arrow for its pull. Above the rotor, a chain of dimensions between the shaft's
    ends, the supports and the discs gives the model's lengths in mm.

    Parameters
    ----------
    rotor : Rotor
        The model drawn.
    nodes : Mapping[str, int], optional
        Names of nodes to write under the ground, e.g. the ``nodes`` of
        :func:`rotorlab.rig.thesis_rig` ("bearing_a" is written "bearing a"); default none.
    diameter_scale : float, optional
        Factor on the shaft's and the bearings' diameters, in [1, 20], to make a slender
        shaft visible (the discs and all lengths stay true; the drawing says so); default 1.
    show_nodes : bool, optional
        Mark the mesh: a tick and the node number at every node; default False.
    height : int, optional
        Figure height, px, in [200, 900]; default 400.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing, lengths in mm. Traces are named "shaft section", "disc", "bearing",
        "housing", "spring" and so on, so a test can find them.

    Raises
    ------
    TypeError
        If ``rotor`` is not a Rotor or ``nodes`` not a mapping of names to nodes.
    ValueError
        If ``diameter_scale`` or ``height`` is out of range, or a named node is not on the
        shaft.
    """
    v.instance("rotor", rotor, Rotor)
    scale = v.in_range("diameter_scale", diameter_scale, 1.0, 20.0)
    v.flag("show_nodes", show_nodes)
    height = v.integer("height", height, 200, 900)
    names = {} if nodes is None else nodes
    if not isinstance(names, Mapping):
        raise TypeError(f"nodes must be a mapping of names to node numbers, got "
                        f"{type(nodes).__name__}")
    for key, node in names.items():
        v.integer(f"nodes[{key!r}]", node, 0, rotor.n_nodes - 1)

    k = 1e3  # the drawing is in mm
    pos = rotor.node_positions
    length = rotor.length
    u = k * length / 20.0  # the drawing's unit for symbols: 1/20 of the shaft
    sections = _sections(rotor)
    sk = Sketch()

    def radius(node):  # drawn shaft radius at a node, mm
        return 0.5 * k * scale * _shaft_diameter_at(sections, pos[node])

    # discs: their drawn size first, to find how far the rotor reaches up and down
    discs = []
    for d in rotor.discs:
        outer, width = disc_drawn_size(d, _shaft_diameter_at(sections, pos[d.node]))
        discs.append((d, k * outer, k * width))
    bearings = [s for s in rotor.supports if isinstance(s, LinearBearing | BallBearingSupport)]

    def bearing_box(s):  # (half width, half height) of a bearing block, mm
        b = getattr(s, "bearing", None)
        od = getattr(b, "outside_diameter", None)
        wd = getattr(b, "width", None)
        half_h = 0.5 * k * scale * od if od else 1.8 * radius(s.node)
        half_w = 0.5 * k * wd if wd else 0.3 * u
        return half_w, max(half_h, 1.3 * radius(s.node))

    reach = max([radius(n) for n in range(rotor.n_nodes)]
                + [0.5 * outer for _, outer, _ in discs]
                + [bearing_box(s)[1] for s in bearings])
    y_ground = -reach - 4.0 * u

    # shaft sections, then the centre line
    for z0, z1, s in sections:
        r = 0.5 * k * scale * s.outer_diameter
        sk.rectangle(k * z0, -r, k * z1, r, fill=_STEEL, name="shaft section")
        if s.inner_diameter > 0:
            ri = 0.5 * k * scale * s.inner_diameter
            for y in (-ri, ri):
                sk.line([k * z0, k * z1], [y, y], color=HATCH, width=1, dash="dash")
    sk.line([-0.6 * u, k * length + 0.6 * u], [0, 0], color=HATCH, width=1, dash="dashdot")
    # the diameters, one label per run of equal sections
    runs = []
    for z0, z1, s in sections:
        if runs and runs[-1][2] == s.outer_diameter:
            runs[-1][1] = z1
        else:
            runs.append([z0, z1, s.outer_diameter])
    for z0, z1, dia in runs:
        sk.label(0.5 * k * (z0 + z1), 0.0, f"Ø{_mm(dia)}", size=_LABEL - 1)
    if show_nodes:
        for n, z in enumerate(pos):
            r = radius(n)
            sk.line([k * z, k * z], [-r, -0.55 * r], color=HATCH, width=1)
            sk.label(k * z, -r, str(n), size=_LABEL - 3, color=HATCH, shift=(0, -7))

    # discs and point masses
    for d, outer, width in discs:
        z = k * pos[d.node]
        if outer == 0.0:
            sk.circle(z, 0.0, 1.6 * radius(d.node), fill=_DISC, name="disc")
            top = 1.6 * radius(d.node)
        else:
            half_w = max(0.5 * width, 0.12 * u)
            sk.rectangle(z - half_w, -0.5 * outer, z + half_w, 0.5 * outer, fill=_DISC,
                         name="disc")
            top = 0.5 * outer
        text = f"{d.name or 'disc'}, {d.mass:.3g} kg"
        if outer and width:
            text += f", Ø{_mm(outer / k)} × {_mm(width / k)}"
        sk.label(z, top, text, size=_LABEL, shift=(0, 9))
    for p in rotor.point_masses:
        sk.circle(k * pos[p.node], 0.0, 0.9 * radius(p.node), fill=INK, name="point mass")

    # supports
    for s in rotor.supports:
        z, r = k * pos[s.node], radius(s.node)
        if isinstance(s, Joint):
            post = 0.35 * u
            if s.kind == "cylindrical":  # a sleeve that clamps the shaft: no tilt, no motion
                half = 1.2 * u
                for sign in (1, -1):
                    sk.rectangle(z - half, sign * r, z + half, sign * (r + 0.5 * u),
                                 fill=HATCH, name="cylindrical joint")
                top = -r - 0.5 * u
            else:  # a pin on the axis: no motion, tilts free
                sk.polygon([z, z - 0.8 * u, z + 0.8 * u], [0, -r - 1.4 * u, -r - 1.4 * u],
                           fill=HATCH, name="spherical joint")
                sk.circle(z, 0.0, 0.35 * r, fill="white")
                top = -r - 1.4 * u
            sk.rectangle(z - post, y_ground, z + post, top, fill=HATCH, name="post")
            sk.label(z, y_ground, s.kind, size=_LABEL - 2, shift=(0, -25))
        elif isinstance(s, LinearBearing | BallBearingSupport):
            half_w, half_h = bearing_box(s)
            sk.rectangle(z - half_w, -half_h, z + half_w, half_h, fill=_BEARING, name="bearing")
            sk.line([z - half_w, z + half_w], [-half_h, half_h], width=1)
            sk.line([z - half_w, z + half_w], [half_h, -half_h], width=1)
            sk.rectangle(z - half_w, -r, z + half_w, r, fill=_STEEL, width=1)
            bearing = getattr(s, "bearing", None)
            text = (bearing.label() if bearing is not None
                    else f"k<sub>yy</sub> {_power(s.kyy)} N/m")
            h = s.housing
            if h is None:
                _spring_damper(sk, z, -half_h, y_ground, u, bool(getattr(s, "cyy", 0.0)),
                               "spring")
                sk.label(z, 0.5 * (y_ground - half_h), text, size=_LABEL - 1, anchor="left",
                         shift=(0.5 * u, 0))
                continue
            y_top = -half_h - 1.4 * u  # the housing block between two springs
            y_bot = y_top - 1.0 * u
            sk.spring(z, -half_h, z, y_top, coils=3, amplitude=0.25 * u)
            sk.traces[-1].name = "spring"
            sk.rectangle(z - 1.3 * u, y_bot, z + 1.3 * u, y_top, fill=_HOUSING, name="housing")
            _spring_damper(sk, z, y_bot, y_ground, u, bool(h.cyy), "housing spring")
            sk.label(z, 0.5 * (y_top - half_h), text, size=_LABEL - 1, anchor="left",
                     shift=(8, 0))
            sk.label(z, 0.5 * (y_top + y_bot), f"{h.mass:.3g} kg", size=_LABEL - 2)
        elif isinstance(s, Belt):
            y0 = -max([r] + [0.5 * o for d, o, _ in discs if d.node == s.node])
            sk.spring(z, y0, z, y_ground, coils=5, amplitude=0.3 * u, color=COLORS["series"])
            sk.traces[-1].name = "belt"
            text = "belt"
            if s.pull:
                sk.arrow(z - 1.2 * u, y0, z - 1.2 * u, y0 - 2.0 * u, color=COLORS["series"])
                text += f", pull {s.pull:.3g} N"
            sk.label(z, 0.5 * (y0 + y_ground), text, size=_LABEL - 1, anchor="right",
                     shift=(-0.8 * u, 0), color=COLORS["series"])
        else:  # any other support: a spring to ground
            sk.spring(z, -r, z, y_ground, coils=4, amplitude=0.25 * u)
            sk.traces[-1].name = "spring"
        sk.ground(z - 1.3 * u, z + 1.3 * u, y_ground, depth=0.4 * u)

    for key, node in names.items():
        sk.label(k * pos[node], y_ground, str(key).replace("_", " "), size=_LABEL - 1,
                 shift=(0, -12))

    # the chain of dimensions between the ends, the supports and the discs, then the length
    features = sorted({0.0, length, *(pos[s.node] for s in rotor.supports),
                       *(pos[d.node] for d in rotor.discs)})
    top = max([reach] + [0.5 * o for _, o, _ in discs])
    y_dim = top + 2.2 * u
    for za, zb in zip(features[:-1], features[1:], strict=True):
        if zb - za > 1e-9:
            sk.dimension(k * za, y_dim, k * zb, y_dim, _mm(zb - za))
    if len(features) > 2:
        sk.dimension(0.0, y_dim + 1.6 * u, k * length, y_dim + 1.6 * u, _mm(length))
    note = "to scale, lengths in mm"
    if scale != 1.0:
        note += f"; shaft and bearing diameters × {scale:g}"
    sk.label(-0.6 * u, y_ground - 3.4 * u, note, size=_LABEL - 1, color=HATCH, anchor="left")
    return sk.figure(height=height, title=rotor.name or None)


def _spiral(sk: Sketch, xc: float, yc: float, r0: float, r1: float, turns: float,
            end: float) -> tuple[float, float]:
    """A spiral (a torsional spring) about (xc, yc) from radius r0 to r1, ending at angle
    ``end`` (rad); returns its outer end."""
    t = np.linspace(0.0, 1.0, 160)
    angle = end - 2 * math.pi * turns * (1 - t)
    r = r0 + (r1 - r0) * t
    sk.line(xc + r * np.cos(angle), yc + r * np.sin(angle), width=1.5)
    sk.traces[-1].name = "tilt spring"
    return xc + r1 * math.cos(end), yc + r1 * math.sin(end)


def support_models_drawing(bearing: BallBearing | None = None, housing: Housing | None = None,
                           *, height: int = 300) -> go.Figure:
    """The support models of the rig side by side: what each one does to the shaft.

    From left to right: a cylindrical joint (a sleeve clamping the shaft: no translation, no
    tilt), a spherical joint (a pin on the axis: no translation, the tilts free; the dashed
    outline is a tilted shaft), a linear bearing (springs on the translations and a tilt
    spring, the thesis's "bushing") and a ball bearing in a housing, seen along the axis and
    drawn to scale from the bearing's geometry (rings, Z balls on the pitch circle, the
    shaft in the bore), its housing on springs (and dampers) to ground. The side views of
    the first three use the same scale, the shaft's diameter being the bearing's bore.

    Parameters
    ----------
    bearing : BallBearing, optional
        The ball bearing drawn; default ``rotorlab.bearing("6206")``, the rig's. Without
        boundary dimensions its bore and outside diameter are taken as the inner and outer
        race diameters ∓ one ball diameter.
    housing : Housing, optional
        The housing: its mass and stiffnesses are written beside it; default the rig's SNL 206
        with the updated stiffnesses (:data:`rotorlab.rig.RIG_FITTED`) and
        :data:`rotorlab.rig.RIG_HOUSING_DAMPING_RATIO`.
    height : int, optional
        Figure height, px, in [200, 900]; default 300.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing, lengths in mm; the balls are the traces named "ball", the outer ring's
        outline the trace named "outer ring".

    Raises
    ------
    TypeError
        If ``bearing`` is not a BallBearing or ``housing`` not a Housing.
    ValueError
        If ``height`` is out of range.
    """
    b = catalogue("6206") if bearing is None else v.instance("bearing", bearing, BallBearing)
    if housing is None:
        housing = Housing.with_damping_ratio(RIG_DIMENSIONS["housing_mass"],
                                             RIG_FITTED["housing_kx"], RIG_FITTED["housing_ky"],
                                             RIG_HOUSING_DAMPING_RATIO, name="SNL 206")
    v.instance("housing", housing, Housing)
    height = v.integer("height", height, 200, 900)

    k = 1e3  # mm
    bore = k * (b.bore or b.inner_race_diameter - b.ball_diameter)
    od = k * (b.outside_diameter or b.outer_race_diameter + b.ball_diameter)
    r = 0.5 * bore
    pitch = 2.5 * od  # between the panels' centres
    y_ground = -1.5 * od
    y_title = 1.05 * od
    half_shaft = 0.85 * od
    sk = Sketch()

    def shaft(x, dash=None, angle=0.0):
        c, s = math.cos(angle), math.sin(angle)
        xs = np.array([-half_shaft, half_shaft, half_shaft, -half_shaft])
        ys = np.array([-r, -r, r, r])
        if dash is None:
            sk.rectangle(x - half_shaft, -r, x + half_shaft, r, fill=_STEEL, name="shaft")
        else:
            px, py = x + c * xs - s * ys, s * xs + c * ys
            sk.line(np.append(px, px[0]), np.append(py, py[0]), color=HATCH, dash=dash,
                    width=1.2)
        sk.line([x - half_shaft - 4, x + half_shaft + 4], [0, 0], color=HATCH, width=1,
                dash="dashdot")

    def titles(x, title, caption):
        sk.label(x, y_title, f"<b>{title}</b>", size=_LABEL + 1)
        sk.label(x, y_ground, caption, size=_LABEL - 1, shift=(0, -22))

    # 1 cylindrical joint: a sleeve clamps the shaft
    x = 0.0
    shaft(x)
    t, half = 0.14 * od, 0.35 * od
    for sign in (1, -1):
        sk.rectangle(x - half, sign * r, x + half, sign * (r + t), fill=HATCH,
                     name="cylindrical joint")
    sk.rectangle(x - 0.08 * od, y_ground, x + 0.08 * od, -r - t, fill=HATCH, name="post")
    sk.ground(x - 0.4 * od, x + 0.4 * od, y_ground, depth=0.12 * od)
    titles(x, "cylindrical joint", "u<sub>x</sub> = u<sub>y</sub> = 0,  "
                                   "θ<sub>x</sub> = θ<sub>y</sub> = 0")

    # 2 spherical joint: a pin on the axis
    x = pitch
    shaft(x, dash="dot", angle=math.radians(9.0))
    shaft(x)
    apex_depth = r + 0.45 * od
    sk.polygon([x, x - 0.3 * od, x + 0.3 * od], [0, -apex_depth, -apex_depth], fill=HATCH,
               name="spherical joint")
    sk.circle(x, 0.0, 0.3 * r, fill="white")
    sk.rectangle(x - 0.08 * od, y_ground, x + 0.08 * od, -apex_depth, fill=HATCH, name="post")
    sk.ground(x - 0.4 * od, x + 0.4 * od, y_ground, depth=0.12 * od)
    titles(x, "spherical joint", "u<sub>x</sub> = u<sub>y</sub> = 0,  tilts free")

    # 3 linear bearing: springs on the translations, a tilt spring on the rotations
    x = 2 * pitch
    shaft(x)
    sk.spring(x, -r, x, y_ground, coils=5, amplitude=0.12 * od)
    sk.traces[-1].name = "spring"
    sk.label(x, 0.5 * (y_ground - r), "k<sub>yy</sub>", anchor="left", shift=(14, 0))
    ex, ey = _spiral(sk, x, 0.0, 0.08 * od, 0.42 * od, 2.0, 0.5 * math.pi)
    sk.line([ex, ex], [ey, 0.85 * od - 0.12 * od])
    sk.ground(x - 0.3 * od, x + 0.3 * od, 0.73 * od, below=False, depth=0.1 * od)
    sk.label(x, 0.42 * od, "k<sub>θ</sub>", anchor="left", shift=(14, 0))
    titles(x, "linear bearing", "k<sub>xx</sub>, k<sub>yy</sub> on u; k<sub>θ</sub> on θ")

    # 4 a ball bearing in its housing, along the axis, to scale
    x = 3 * pitch + 0.1 * od
    hw, h_bottom, h_top = 0.8 * od, -0.8 * od, 0.75 * od
    sk.rectangle(x - hw, h_bottom, x + hw, h_top, fill=_HOUSING, name="housing")
    sk.circle(x, 0.0, 0.5 * od, fill=COLORS["ring"], name="outer ring")
    sk.circle(x, 0.0, 0.5 * k * b.outer_race_diameter, fill="white")
    sk.circle(x, 0.0, 0.5 * k * b.inner_race_diameter, fill=COLORS["ring"], name="inner ring")
    sk.circle(x, 0.0, r, fill=_STEEL, name="shaft")
    ball = 0.5 * k * b.ball_diameter
    for j in range(b.n_balls):
        phi = -0.5 * math.pi + 2 * math.pi * j / b.n_balls
        sk.circle(x + 0.5 * k * b.pitch_diameter * math.cos(phi),
                  0.5 * k * b.pitch_diameter * math.sin(phi), ball, fill=COLORS["ball"],
                  width=1.0, name="ball")
    _spring_damper(sk, x, h_bottom, y_ground, 0.25 * od, bool(housing.cyy), "housing spring")
    sk.ground(x - 0.45 * od, x + 0.45 * od, y_ground, depth=0.12 * od)
    wall = x + hw + 1.0 * od
    sk.spring(x + hw, 0.0, wall, 0.0, coils=4, amplitude=0.08 * od)
    sk.traces[-1].name = "housing spring"
    sk.wall(wall, -0.35 * od, 0.35 * od, left=False, depth=0.12 * od)
    sk.label(x, 0.5 * (h_bottom + y_ground), f"k<sub>y</sub> {_power(housing.kyy)} N/m",
             anchor="left", shift=(0.25 * od + 14, 0), size=_LABEL - 1)
    sk.label(0.5 * (x + hw + wall), 0.0, f"k<sub>x</sub><br>{_power(housing.kxx)} N/m",
             size=_LABEL - 1, shift=(0, 30))
    sk.label(x, h_top, f"{housing.name or 'housing'}, {housing.mass:.3g} kg",
             size=_LABEL - 1, shift=(0, -10))
    titles(x, "ball bearing in a housing",
           f"{b.label()}: Z = {b.n_balls}, Ø{od:.4g} mm, axial view to scale")
    return sk.figure(height=height, xrange=(-half_shaft - 0.1 * od, wall + 0.5 * od))
