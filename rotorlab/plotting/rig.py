"""Figures for the thesis test rig: the support-model table (the five natural frequencies of
each support model beside the measured ones and the thesis's own predictions, with their
errors) and a mark for the torsional mode on a Campbell diagram.

Modes follow :data:`rotorlab.rig.THESIS_MODES` (1st bending H, 1st bending V,
torsion, 2nd bending H, 2nd bending V); frequencies in Hz, errors in % of the measured value.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import plotly.graph_objects as go
from plotly.subplots import make_subplots

from ..rig import THESIS_FREQUENCIES, THESIS_MODES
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
