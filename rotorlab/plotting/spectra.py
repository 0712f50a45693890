"""Figures for the vibration of a damaged ball bearing: a short window of the time signal, the
amplitude spectrum and the envelope spectrum, with the kinematic fault lines marked
(harmonics solid, sidebands dashed, each labelled in its hover text) and, optionally, a
healthy bearing beside the damaged one — overlaid, or in a second column.

The builders take a :class:`~rotorlab.signal.defect_analysis.DefectSpectra`, a plain record
of one analysed signal that :func:`rotorlab.signal.defect_analysis.defect_spectra` makes from
a :class:`~rotorlab.sim.BearingSimulation` (no plotly in it). Every builder has the
signature ``fn(result, *, ..., fig=None) -> go.Figure``; given a figure it made before (e.g.
a ``go.FigureWidget``) it writes the new data into the same traces — the trace count is
fixed by the layout alone (``compare``), never by the data — which is what the apps do
inside ``fig.batch_update()``. Labels are Unicode and plotly's ``<sub>``/``<sup>``: no LaTeX
(it does not render offline under Voilà).

Two drawings (:class:`~rotorlab.plotting.drawing.Sketch`, to scale from the bearing model)
show where the impacts come from: :func:`outer_race_defect_drawing`, a spall on the fixed outer
race in the load zone and its impulse train of period 1/BPFO, and
:func:`inner_race_modulation_drawing`, an inner-race spall carried through the load zone, whose
impacts are modulated at the shaft speed.
"""

from __future__ import annotations

import math

import numpy as np
import plotly.graph_objects as go
from plotly.subplots import make_subplots

from .. import _validate as v
from ..bearing.geometry import BallBearing
from ..bearing.kinematics import bearing_frequencies
from ..bearing.load import load_distribution
from ..signal import fault_markers
from ..signal.defect_analysis import DefectSpectra
from .drawing import INK, Sketch
from .theme import COLORS, apply_theme, update_traces_in_place

#: Marker families drawn on every spectrum, (defect of :func:`fault_markers`, short name);
#: "shaft" are the harmonics of the shaft speed f_r (an inner-race spall's load-zone
#: modulation, unbalance), drawn here.
FAMILIES = (("outer", "BPFO"), ("inner", "BPFI"), ("ball", "2×BSF"), ("cage", "FTF"),
            ("shaft", "f<sub>r</sub>"))
_FAMILY_TEXT = {"outer": "outer race", "inner": "inner race", "ball": "ball spall, both races",
                "cage": "cage", "shaft": "shaft speed"}
_FAMILY_COLOR = {"outer": COLORS["outer"], "inner": COLORS["inner"], "ball": COLORS["ball"],
                 "cage": COLORS["cage"], "shaft": COLORS["series"]}
_MAX_SHAFT_HARMONICS = 40
COMPARE = ("overlay", "columns")
_HEALTHY_COLOR = "#7f7f7f"
_DAMAGED_COLOR = "#1a1a2e"
_ENVELOPE_COLOR = COLORS["defect"]
_DISPLAY_BINS = 1500  # the amplitude spectrum is drawn with at most this many points
_DYNAMIC_RANGE = 1e5  # amplitude spectrum: 100 dB below the top of the plot
_LOWEST_HZ = 5.0  # left end of the (logarithmic) frequency axis of the amplitude spectrum
_HOVER = "%{text}<extra></extra>"
_N_MARKER_TRACES = 10  # 5 families × (harmonics, sidebands)


# ---------------------------------------------------------------- shared pieces


def _html(label: str) -> str:
    """Kinematics labels ("BPFI − 1×f_i") in plotly's HTML subset."""
    return (label.replace("f_i", "f<sub>i</sub>").replace("f_o", "f<sub>o</sub>")
            .replace("f_c", "f<sub>c</sub>").replace("f_r", "f<sub>r</sub>"))


def _stems(freqs, labels, lo: float, hi: float) -> dict:
    """Vertical segments from lo to hi at each frequency, NaN-separated, with hover text."""
    freqs = np.asarray(freqs, dtype=float)
    n = freqs.size
    x = np.repeat(freqs, 3)
    y = np.tile([lo, hi, np.nan], n)
    x[2::3] = np.nan
    text = [t for f, lab in zip(freqs, labels, strict=True)
            for t in (f"{_html(lab)}: {f:.2f} Hz",) * 3]
    return dict(x=x, y=y, text=text)


def _marker_data(result: DefectSpectra, lo: float, hi: float, fmax: float) -> list[dict]:
    """Two traces per family (harmonics, sidebands): 10 dicts, fixed order."""
    freqs = result.frequencies
    out = []
    for family, short in FAMILIES:
        visible = True if family == result.family else "legendonly"
        if family == "shaft":
            fr = abs(float(freqs.relative_hz))
            n = np.arange(1, min(_MAX_SHAFT_HARMONICS, int(fmax / fr) if fr > 0 else 0) + 1)
            labels = [f"{k}×f_r" if k > 1 else "f_r" for k in n]
            out.append(dict(_stems(n * fr, labels, lo, hi), visible=visible,
                            name=f"{short} ({_FAMILY_TEXT[family]}): {fr:.2f} Hz"))
            out.append(dict(_stems([], [], lo, hi), name=f"{short} sidebands", visible=visible))
            continue
        m = fault_markers(freqs, family, n_harmonics=3, n_sidebands=1, max_frequency=fmax)
        carrier, side = ~m.is_sideband, m.is_sideband
        lab = np.array(m.label, dtype=object)
        mod = m.lines.modulation_name
        title = (f"{short} ({_FAMILY_TEXT[family]}): {m.lines.fundamental_hz:.2f} Hz"
                 + (f", sidebands ±{_html(mod)}" if side.any() else ""))
        out.append(dict(_stems(m.frequency_hz[carrier], lab[carrier], lo, hi), name=title,
                        visible=visible))
        out.append(dict(_stems(m.frequency_hz[side], lab[side], lo, hi),
                        name=f"{short} sidebands", visible=visible))
    return out


def _marker_traces(data: list[dict], row=None, col=None, legend=True) -> list[tuple]:
    traces = []
    for i, (family, _) in enumerate(FAMILIES):
        for j, dash in enumerate(("solid", "dash")):
            d = data[2 * i + j]
            traces.append((go.Scatter(
                mode="lines", legendgroup=family, showlegend=legend and j == 0,
                line=dict(color=_FAMILY_COLOR[family], width=1.4 if j == 0 else 1.0,
                          dash=dash),
                opacity=0.85, hovertemplate=_HOVER, **d), row, col))
    return traces


def _check_compare(compare: str) -> str:
    if compare not in COMPARE:
        raise ValueError(f"compare={compare!r}: it must be 'overlay' or 'columns'")
    return compare


def _updated(fig, meta: str, data: list[dict], layout: dict, subtitles=None) -> bool:
    """Write ``data`` and ``layout`` into ``fig`` if it is a figure of this kind (same
    builder, same ``compare``, same trace count); False if it must be built anew."""
    if fig is None or getattr(fig.layout, "meta", None) != meta or len(fig.data) != len(data):
        return False
    update_traces_in_place(fig, data)
    fig.update_layout(**layout)
    for annotation, text in zip(fig.layout.annotations, subtitles or (), strict=False):
        annotation.text = text
    return True


def _built(fig, new: go.Figure, meta: str, layout: dict):
    """``new`` with its layout and kind (``meta``); copied into ``fig`` when one was given
    (a figure of another kind), so a FigureWidget stays the same object."""
    new.update_layout(meta=meta, **layout)
    if fig is None:
        return new
    fig.data = []
    fig.add_traces(list(new.data))
    fig.layout = new.layout
    return fig


def _legend_below(fig) -> None:
    """Legend in rows under the plot (long marker names would run into the title)."""
    fig.update_layout(legend=dict(orientation="h", yanchor="top", y=-0.3, x=0.0,
                                  font=dict(size=11)),
                      margin=dict(b=130))
    fig.update_layout(height=(fig.layout.height or 400) + 80)


def _empty():
    return dict(x=[], y=[], text=[])


def _title(result: DefectSpectra, what: str) -> str:
    return f"{what}: {result.label}"


# ---------------------------------------------------------------- time signal


def _time_window(result: DefectSpectra, start: float, window: float) -> np.ndarray:
    t = result.time
    t0 = min(start, max(0.0, t[-1] - window))
    return (t >= t0) & (t <= t0 + window)


def time_signal_figure(result: DefectSpectra, *, window: float = 0.1, start: float = 0.05,
                       compare: str = "overlay", fig=None):
    """A short window of the time signal and its envelope, the healthy bearing beside it.

    The signal on top, below it its envelope in the envelope band (its own scale: the band
    often holds a small part of the signal). The healthy bearing is overlaid in grey
    (``compare="overlay"``) or drawn in a second column (``"columns"``); 4 traces either way.
    Time in ms, acceleration in the result's unit.

    Parameters
    ----------
    result : DefectSpectra
        The analysed signal (:func:`rotorlab.signal.defect_analysis.defect_spectra`).
    window : float, optional
        Length of the window, s; default 0.1.
    start : float, optional
        Start of the window, s, clipped to the record; default 0.05.
    compare : {"overlay", "columns"}, optional
        Layout of the healthy bearing; default "overlay".
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces are updated in place (rebuilt into it
        when its kind differs).

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.

    Raises
    ------
    ValueError
        If ``compare`` is unknown.
    """
    compare = _check_compare(compare)

    def pair(r):
        if r is None:
            return [dict(x=[], y=[]), dict(x=[], y=[])]
        k = _time_window(r, start, window)
        t_ms = r.time[k] * 1e3
        return [dict(x=t_ms, y=r.signal[k]), dict(x=t_ms, y=np.asarray(r.envelope.envelope)[k])]

    damaged, healthy = pair(result), pair(result.healthy)
    band = result.band_text()
    damaged[1]["name"] = f"envelope in {band}"
    data = damaged + healthy
    title = _title(result, "Time signal")
    cols = 1 if compare == "overlay" else 2
    subtitles = (None if cols == 1 else
                 (f"{result.label}: signal", "healthy bearing: signal",
                  f"envelope in {band}", "envelope in the same band"))
    meta = f"rotorlab.spectra.time.{compare}"
    layout = dict(title_text=title)
    if _updated(fig, meta, data, layout, subtitles):
        return fig
    new = make_subplots(rows=2, cols=cols, shared_xaxes=True, vertical_spacing=0.12,
                        horizontal_spacing=0.08, subplot_titles=subtitles,
                        row_heights=[0.6, 0.4])
    for k, (row, is_healthy) in enumerate(((1, False), (2, False), (1, True), (2, True))):
        col = 2 if (is_healthy and cols == 2) else 1
        color = _HEALTHY_COLOR if is_healthy else (_DAMAGED_COLOR if row == 1
                                                   else _ENVELOPE_COLOR)
        name = {(1, False): "signal", (1, True): "healthy bearing",
                (2, True): "healthy envelope"}.get((row, is_healthy))
        trace = dict(data[k], name=name) if name else data[k]
        new.add_trace(go.Scatter(mode="lines", line=dict(color=color,
                                                         width=1 if row == 1 else 1.4),
                                 **trace), row, col)
    for c in range(1, cols + 1):
        new.update_xaxes(title_text="time, ms", row=2, col=c)
    new.update_yaxes(title_text=f"acceleration, {result.unit}", row=1, col=1)
    new.update_yaxes(title_text=f"envelope, {result.unit}", row=2, col=1)
    apply_theme(new, height=440, title=title)
    _legend_below(new)
    return _built(fig, new, meta, layout)


# ---------------------------------------------------------------- amplitude spectrum


def display_decimate(f: np.ndarray, a: np.ndarray, n_bins: int = _DISPLAY_BINS):
    """Points to draw of a spectrum on a logarithmic frequency axis.

    The largest sample in each of ``n_bins`` log-spaced bins above ``_LOWEST_HZ`` (5 Hz), so
    every line keeps its height; where a bin holds at most one sample every sample is kept.

    Parameters
    ----------
    f : ndarray
        (n,) frequencies, Hz, ascending.
    a : ndarray
        (n,) amplitudes (any unit).
    n_bins : int, optional
        Number of log-spaced bins; default 1500.

    Returns
    -------
    (f, a) : tuple of ndarray
        The samples kept, at most ``n_bins`` of them, in frequency order.
    """
    keep = f >= _LOWEST_HZ
    f, a = f[keep], a[keep]
    if f.size <= n_bins:
        return f, a
    edges = np.geomspace(f[0], f[-1] * (1 + 1e-12), n_bins + 1)
    seg = np.searchsorted(edges, f, side="right") - 1
    order = np.lexsort((-a, seg))
    first = np.r_[True, seg[order][1:] != seg[order][:-1]]
    pick = np.sort(order[first])
    return f[pick], a[pick]


def _spectrum_range(result: DefectSpectra, with_healthy: bool) -> tuple[float, float]:
    tops = [np.max(result.spectrum.amplitude[result.spectrum.frequencies_hz >= _LOWEST_HZ])]
    if with_healthy and result.healthy is not None:
        h = result.healthy.spectrum
        tops.append(np.max(h.amplitude[h.frequencies_hz >= _LOWEST_HZ]))
    top = 2.0 * max(max(tops), 1e-300)
    return top / _DYNAMIC_RANGE, top


def _band_box(result: DefectSpectra, lo: float, hi: float) -> dict:
    f_lo, f_hi = result.band_hz
    text = f"envelope band {result.band_text()}"
    return dict(x=[f_lo, f_hi, f_hi, f_lo, f_lo], y=[lo, lo, hi, hi, lo], text=[text] * 5,
                name=f"envelope band {result.band_text()}")


def _line(name, color, hover, width=1.0, **data):
    return go.Scatter(mode="lines", name=name, line=dict(color=color, width=width),
                      hovertemplate=hover, **data)


def _box(showlegend=True, **data):
    return go.Scatter(mode="lines", fill="toself", line=dict(width=0), showlegend=showlegend,
                      legendgroup="band", fillcolor="rgba(228,26,28,0.10)",
                      hovertemplate=_HOVER, **data)


def _found_trace(**data):
    return go.Scatter(mode="markers", name="lines found", hovertemplate=_HOVER,
                      marker=dict(symbol="circle-open", size=11, color="black",
                                  line=dict(width=1.5)), **data)


def amplitude_spectrum_figure(result: DefectSpectra, *, compare: str = "overlay", fig=None):
    """Amplitude spectrum of the signal with the envelope band and the fault lines marked.

    0-peak, logarithmic axes from 5 Hz to fs/2, the envelope band shaded; the healthy bearing
    overlaid in grey (``compare="overlay"``, 13 traces) or in a second column (``"columns"``,
    24 traces). Both columns share the y range, so their levels compare directly.

    Parameters
    ----------
    result : DefectSpectra
        The analysed signal.
    compare : {"overlay", "columns"}, optional
        Layout of the healthy bearing; default "overlay".
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.

    Raises
    ------
    ValueError
        If ``compare`` is unknown.
    """
    compare = _check_compare(compare)
    lo, hi = _spectrum_range(result, True)
    fmax = result.fs / 2.0
    f, a = display_decimate(result.spectrum.frequencies_hz, result.spectrum.amplitude)
    spec = dict(x=f, y=a)
    hspec = dict(x=[], y=[])
    if result.healthy is not None:
        fh, ah = display_decimate(result.healthy.spectrum.frequencies_hz,
                                  result.healthy.spectrum.amplitude)
        hspec = dict(x=fh, y=ah)
    box = _band_box(result, lo, hi)
    marks = _marker_data(result, lo, hi, fmax)
    unit = result.unit
    hover = "%{x:.1f} Hz: %{y:.3g} " + unit + "<extra></extra>"
    xr = [float(np.log10(_LOWEST_HZ)), float(np.log10(fmax))]
    yr = [float(np.log10(lo)), float(np.log10(hi))]
    title = _title(result, "Amplitude spectrum")
    meta = f"rotorlab.spectra.amplitude.{compare}"
    if compare == "overlay":
        data = [spec, hspec, box] + marks
        layout = dict(title_text=title, xaxis_range=xr, yaxis_range=yr)
        subtitles = None
    else:
        hbox = dict(box) if result.healthy is not None else dict(_empty(), name=box["name"])
        data = [spec, box] + marks + [hspec, hbox] + marks
        layout = dict(title_text=title, xaxis_range=xr, xaxis2_range=xr, yaxis_range=yr,
                      yaxis2_range=yr)
        subtitles = (result.label, "healthy bearing")
    if _updated(fig, meta, data, layout, subtitles):
        return fig
    if compare == "overlay":
        new = go.Figure()
        new.add_trace(_line("signal", _DAMAGED_COLOR, hover, **data[0]))
        new.add_trace(_line("healthy bearing", _HEALTHY_COLOR, "healthy " + hover, **data[1]))
        new.add_trace(_box(**data[2]))
        for trace, _, _ in _marker_traces(marks):
            new.add_trace(trace)
        new.update_xaxes(type="log", title_text="frequency, Hz")
        new.update_yaxes(type="log", title_text=f"amplitude (0-peak), {unit}")
    else:
        new = make_subplots(rows=1, cols=2, horizontal_spacing=0.07, shared_yaxes=True,
                            subplot_titles=subtitles)
        for c in (1, 2):
            off = 0 if c == 1 else 2 + _N_MARKER_TRACES
            if c == 1:
                new.add_trace(_line("signal", _DAMAGED_COLOR, hover, **data[off]), 1, c)
            else:
                new.add_trace(_line("healthy bearing", _HEALTHY_COLOR, "healthy " + hover,
                                    **data[off]), 1, c)
            new.add_trace(_box(showlegend=c == 1, **data[off + 1]), 1, c)
            for trace, r, cc in _marker_traces(data[off + 2:off + 2 + _N_MARKER_TRACES], 1, c,
                                               legend=c == 1):
                new.add_trace(trace, r, cc)
            new.update_xaxes(type="log", title_text="frequency, Hz", row=1, col=c)
        new.update_yaxes(type="log")
        new.update_yaxes(title_text=f"amplitude (0-peak), {unit}", row=1, col=1)
    apply_theme(new, height=380, title=title)
    _legend_below(new)
    return _built(fig, new, meta, layout)


# ---------------------------------------------------------------- envelope spectrum


def _found_data(result: DefectSpectra) -> dict:
    m = result.matches
    ok = np.asarray(m.found, dtype=bool)
    text = [f"{_html(lab)} found at {f:.1f} Hz (expected {e:.1f} Hz), {s:.1f} dB above "
            f"background" for lab, f, e, s, k in zip(m.label, m.frequency_hz, m.expected_hz,
                                                      m.snr_db, ok, strict=True) if k]
    return dict(x=np.asarray(m.frequency_hz)[ok], y=np.asarray(m.amplitude)[ok], text=text)


def _envelope_part(r: DefectSpectra | None, fmax: float):
    if r is None:
        return dict(x=[], y=[]), 0.0
    f = r.envelope.frequencies_hz
    keep = f <= fmax
    a = np.asarray(r.envelope.amplitude)[keep]
    return dict(x=f[keep], y=a), float(a[1:].max()) if a.size > 1 else 0.0


def envelope_spectrum_figure(result: DefectSpectra, *, compare: str = "overlay", fig=None):
    """Envelope spectrum with the fault lines marked and the lines found circled.

    0-peak, linear axes, 0 … ``result.max_frequency_hz``; the lines
    :func:`~rotorlab.signal.match_peaks` found are circled. The healthy bearing (enveloped in
    the same band) is overlaid in grey (``compare="overlay"``, 13 traces) or in a second column
    with its own y range (``"columns"``, 23 traces).

    Parameters
    ----------
    result : DefectSpectra
        The analysed signal.
    compare : {"overlay", "columns"}, optional
        Layout of the healthy bearing; default "overlay".
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.

    Raises
    ------
    ValueError
        If ``compare`` is unknown.
    """
    compare = _check_compare(compare)
    fmax = float(result.max_frequency_hz)
    env, top = _envelope_part(result, fmax)
    henv, htop = _envelope_part(result.healthy, fmax)
    unit = result.unit + ("²" if result.envelope.squared else "")
    title = _title(result, f"Envelope spectrum, band {result.band_text()}")
    found = _found_data(result)
    hover = "%{x:.2f} Hz: %{y:.3g} " + unit + "<extra></extra>"
    meta = f"rotorlab.spectra.envelope.{compare}"
    if compare == "overlay":
        hi = 1.1 * max(top, htop, 1e-300)
        marks = _marker_data(result, 0.0, hi, fmax)
        data = [env, henv, found] + marks
        layout = dict(title_text=title, xaxis_range=[0.0, fmax], yaxis_range=[0.0, hi])
        subtitles = None
    else:
        hi, hhi = 1.1 * max(top, 1e-300), 1.1 * max(htop, 1e-300)
        marks, hmarks = _marker_data(result, 0.0, hi, fmax), _marker_data(result, 0.0, hhi,
                                                                           fmax)
        data = [env, found] + marks + [henv] + hmarks
        layout = dict(title_text=title, xaxis_range=[0.0, fmax], xaxis2_range=[0.0, fmax],
                      yaxis_range=[0.0, hi], yaxis2_range=[0.0, hhi])
        subtitles = (result.label, "healthy bearing (same band)")
    if _updated(fig, meta, data, layout, subtitles):
        return fig
    ylab = f"envelope amplitude (0-peak), {unit}"
    if compare == "overlay":
        new = go.Figure()
        new.add_trace(_line("envelope spectrum", _DAMAGED_COLOR, hover, 1.3, **data[0]))
        new.add_trace(_line("healthy bearing", _HEALTHY_COLOR, "healthy " + hover, 1.3,
                            **data[1]))
        new.add_trace(_found_trace(**data[2]))
        for trace, _, _ in _marker_traces(marks):
            new.add_trace(trace)
        new.update_xaxes(title_text="frequency, Hz")
        new.update_yaxes(title_text=ylab)
    else:
        new = make_subplots(rows=1, cols=2, horizontal_spacing=0.08,
                            subplot_titles=subtitles)
        new.add_trace(_line("envelope spectrum", _DAMAGED_COLOR, hover, 1.3, **data[0]), 1, 1)
        new.add_trace(_found_trace(**data[1]), 1, 1)
        for trace, r, c in _marker_traces(marks, 1, 1):
            new.add_trace(trace, r, c)
        new.add_trace(_line("healthy bearing", _HEALTHY_COLOR, "healthy " + hover, 1.3,
                            **data[2 + _N_MARKER_TRACES]), 1, 2)
        for trace, r, c in _marker_traces(hmarks, 1, 2, legend=False):
            new.add_trace(trace, r, c)
        new.update_xaxes(title_text="frequency, Hz")
        new.update_yaxes(title_text=ylab, row=1, col=1)
    apply_theme(new, height=400, title=title)
    _legend_below(new)
    return _built(fig, new, meta, layout)


# ---------------------------------------------------------------- drawings: where impacts come from

_MM = 1e3  # the drawings are in mm
_RING_FILL = "#dfe3ea"
_LOADED_FILL = "#ffd7a8"
_SPALL_WIDTH_PX = 7.0


def _check_drawing_args(bearing, speed, radial_load, spall_width, height, race: str):
    """Validate the arguments common to the two defect drawings; the race's radius, m."""
    if not isinstance(bearing, BallBearing):
        raise TypeError(f"bearing must be a BallBearing, got {type(bearing).__name__}")
    v.positive("speed", v.speed("speed", speed), "rad/s")
    v.positive("radial_load", radial_load, "N")
    radius = 0.5 * (bearing.outer_race_diameter if race == "outer"
                    else bearing.inner_race_diameter)
    v.in_range("spall_width", spall_width, 0.0, 0.25 * math.pi * radius, "m", low_open=True)
    if isinstance(height, bool) or not isinstance(height, int | np.integer):
        raise TypeError(f"height must be an integer number of pixels, got {height!r}")
    if not 150 <= height <= 1200:
        raise ValueError(f"height={height} px: a drawing's height must lie in [150, 1200] px")
    return radius


def _ball_load_at(bearing: BallBearing, radial_load: float, angle: float) -> float:
    """The load, N, of a ball that sits at ``angle`` (rad from +x) under ``radial_load``
    downwards: ball 0 of the equilibrium with the cage at that angle."""
    return float(load_distribution(bearing, radial_load, cage_angle=angle).loads[0])


def _bearing_section(s: Sketch, bearing: BallBearing, ld, *, load_scale: float) -> dict:
    """The rings, the balls of the equilibrium ``ld`` (loaded ones shaded, their loads as
    arrows outside the outer ring, ``load_scale`` mm per N) and the radial load; radii, mm."""
    r_out = 0.5 * bearing.outside_diameter * _MM if bearing.outside_diameter else None
    r_orace = 0.5 * bearing.outer_race_diameter * _MM
    r_irace = 0.5 * bearing.inner_race_diameter * _MM
    rb = 0.5 * bearing.ball_diameter * _MM
    r_out = r_out or r_orace + 0.35 * 2 * rb
    r_bore = 0.5 * bearing.bore * _MM if bearing.bore else max(r_irace - 0.7 * rb, 0.3 * r_irace)
    rp = 0.5 * bearing.pitch_diameter * _MM
    s.circle(0.0, 0.0, r_out, fill=_RING_FILL, color=COLORS["outer"], width=2, name="outer ring")
    s.circle(0.0, 0.0, r_orace, fill="white", color=COLORS["outer"], width=1.5,
             name="outer raceway")
    s.circle(0.0, 0.0, r_irace, fill=_RING_FILL, color=COLORS["inner"], width=1.5,
             name="inner raceway")
    s.circle(0.0, 0.0, r_bore, fill="white", color=COLORS["inner"], width=2, name="bore")
    for psi, q in zip(ld.ball_angles, ld.loads, strict=True):
        c, sn = math.cos(psi), math.sin(psi)
        s.circle(rp * c, rp * sn, rb, fill=_LOADED_FILL if q > 0 else "white",
                 color=COLORS["ball"], width=1.5, name="ball")
        if q > 0:
            r0 = r_out + 1.0
            s.line([r0 * c, (r0 + load_scale * q) * c], [r0 * sn, (r0 + load_scale * q) * sn],
                   color=COLORS["ball"], width=4, name="ball load")
    s.arrow(0.0, 0.45 * r_bore, 0.0, -0.75 * r_bore, color=INK)
    s.label(0.0, 0.45 * r_bore, f"<i>F</i><sub>r</sub> = {float(np.hypot(*ld.load[:2])):.0f} N",
            shift=(0, 10), size=12)
    # the shaft turns counter-clockwise (its speed f_r), the cage with the balls at f_c
    rr = 0.72 * r_bore
    s.arc(0.0, 0.0, rr, 0.8 * math.pi, 1.15 * math.pi, color=COLORS["inner"])
    a = 1.15 * math.pi
    s.arrow(rr * math.cos(a - 0.05), rr * math.sin(a - 0.05), rr * math.cos(a + 0.08),
            rr * math.sin(a + 0.08), color=COLORS["inner"], width=1.5)
    s.label(-0.42 * r_bore, 0.0, "<i>f</i><sub>r</sub>", color=COLORS["inner"], size=12)
    k = int(np.argmax(ld.loads))
    c, sn = math.cos(ld.ball_angles[k]), math.sin(ld.ball_angles[k])
    tip = r_out + 1.0 + load_scale * float(ld.loads[k])
    s.label(tip * c, tip * sn, f"<i>Q</i><sub>max</sub> = {float(ld.loads[k]):.0f} N",
            color=COLORS["ball"], shift=(-48, -8), size=12)
    return dict(outside=r_out, outer_race=r_orace, inner_race=r_irace, bore=r_bore, pitch=rp,
                ball=rb)


def _spall_mark(s: Sketch, radius_mm: float, start: float, width_m: float, *,
                opacity: float = 1.0, name: str = "spall") -> None:
    """A spall: a thick arc on a raceway of radius ``radius_mm`` from ``start`` (rad), its
    width along the race ``width_m`` (m), to scale (with a minimum visible thickness)."""
    stop = start + width_m * _MM / radius_mm
    t = np.linspace(start, stop, 9)
    color = COLORS["defect"] if opacity >= 1.0 else f"rgba(228,26,28,{opacity:.2f})"
    s.line(radius_mm * np.cos(t), radius_mm * np.sin(t), color=color, width=_SPALL_WIDTH_PX,
           name=name)


def _period_dimension(s: Sketch, x0: float, x1: float, y: float, text: str) -> None:
    """A horizontal dimension from x0 to x1 at height y, its text below it (so that it may be
    longer than the dimension)."""
    mid = 0.5 * (x0 + x1)
    s.arrow(mid, y, x0, y, width=1.2)
    s.arrow(mid, y, x1, y, width=1.2)
    s.label(0.5 * (x0 + x1), y, text, shift=(0, -14), size=12)


def _caption(s: Sketch, x0: float, top: float, step: float, lines) -> None:
    """Lines of text, left-aligned at x0, the last one ``step`` above ``top``."""
    for i, text in enumerate(reversed(lines)):
        s.label(x0, top + (i + 1) * step, text, anchor="left", size=12)


def _time_axis(s: Sketch, x0: float, y0: float, length: float, text: str) -> None:
    s.line([x0, x0 + length], [y0, y0], color=INK, width=1.5, name="time axis")
    s.arrow(x0 + length, y0, x0 + length + 4.0, y0)
    s.label(x0 + length + 4.0, y0, text, shift=(0, -14), size=12)


def outer_race_defect_drawing(bearing: BallBearing, speed: float, radial_load: float, *,
                              spall_width: float = 1e-3, spall_angle: float = -0.5 * math.pi,
                              n_impacts: int = 5, height: int = 380) -> go.Figure:
    """A spall on the fixed outer race in the load zone, and the impulse train it makes.

    Left, to scale in mm: the bearing's rings and balls at the instant a ball sits on the
    spall (the cage angle that puts ball 0 on the spall's centre), the loaded balls shaded,
    their loads (static equilibrium, :func:`rotorlab.load_distribution`, ``radial_load``
    downwards) as arrows outside the outer ring, and the spall as a red arc of its width on
    the outer raceway. Right: the impacts, one each time a ball rolls over the spall, every
    1/BPFO (:func:`rotorlab.bearing_frequencies` at ``speed``), each as a stem whose height is
    the load of a ball at the spall. The spall does not move, so every impact is alike: lines
    at n·BPFO and no sidebands. The time axis is drawn to its own scale (its length holds
    ``n_impacts`` periods); the dimension gives 1/BPFO in ms.

    Parameters
    ----------
    bearing : BallBearing
        The bearing (outer ring fixed), e.g. ``rotorlab.bearing("6206")``.
    speed : float
        Shaft speed, rad/s, > 0.
    radial_load : float
        Radial load on the inner ring, N, downwards, > 0.
    spall_width : float, optional
        Spall length along the race, m, in (0, πr/4] (r the outer raceway radius); default
        1e-3.
    spall_angle : float, optional
        Where the spall starts on the outer race, rad from +x (default −π/2, the bottom, the
        middle of the load zone).
    n_impacts : int, optional
        Impacts drawn, in [2, 20]; default 5.
    height : int, optional
        Figure height, px, in [150, 1200]; default 380.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing, equal scales, lengths in mm.

    Raises
    ------
    TypeError
        If ``bearing`` is not a BallBearing or ``height`` not an integer.
    ValueError
        If an argument is out of its range, naming it.
    """
    r_race = _check_drawing_args(bearing, speed, radial_load, spall_width, height, "outer")
    theta = v.real("spall_angle", spall_angle, "rad")
    n_impacts = v.integer("n_impacts", n_impacts, 2, 20)
    freqs = bearing_frequencies(bearing, float(speed))
    centre = theta + 0.5 * spall_width / r_race
    ld = load_distribution(bearing, radial_load, cage_angle=centre)
    q_max = float(ld.loads.max())
    s = Sketch()
    r = _bearing_section(s, bearing, ld, load_scale=0.45 * r_race * _MM / q_max)
    _spall_mark(s, r["outer_race"], theta, spall_width)
    spot = r["outer_race"] * math.cos(centre), r["outer_race"] * math.sin(centre)
    s.arrow(spot[0] + 0.7 * r["outside"], spot[1] - 0.1 * r["outside"], *spot,
            color=COLORS["defect"], width=1.5)
    s.label(spot[0] + 0.7 * r["outside"], spot[1] - 0.1 * r["outside"],
            f"spall {spall_width * _MM:.1f} mm", color=COLORS["defect"], shift=(0, -12),
            size=12)
    # the impulse train: one impact per ball pass, all of the load of a ball at the spall
    q_spall = _ball_load_at(bearing, radial_load, centre)
    x0, y0 = 1.45 * r["outside"] + 2.0, -0.55 * r["outside"]
    period = 1.0 / float(freqs.bpfo)
    length, h_max = 2.6 * r["outside"], 1.1 * r["outside"]
    scale = length / ((n_impacts + 0.5) * period)  # mm per s
    _time_axis(s, x0, y0, length, "<i>t</i>")
    tips = []
    for k in range(n_impacts):
        x, h = x0 + scale * (k + 0.25) * period, h_max * q_spall / q_max
        s.line([x, x], [y0, y0 + h], color=COLORS["defect"], width=3, name="impact")
        tips.append((x, y0 + h))
    _period_dimension(s, tips[1][0], tips[2][0], y0 - 0.12 * r["outside"],
                      f"1/BPFO = {1e3 * period:.2f} ms")
    _caption(s, x0, y0 + h_max, 0.17 * r["outside"], (
        f"a ball meets the spall every 1/BPFO, BPFO = {float(freqs.bpfo):.2f} Hz",
        f"each carries <i>Q</i> = {q_spall:.0f} N there: equal impacts",
        "lines at <i>n</i>·BPFO, no sidebands"))
    pad = 0.1 * r["outside"]
    return s.figure(height=height,
                    xrange=(-r["outside"] - 0.6 * r_race * _MM - pad, x0 + length + 25.0),
                    yrange=(-r["outside"] - 0.5 * r_race * _MM - pad, 1.25 * r["outside"]))


def inner_race_modulation_drawing(bearing: BallBearing, speed: float, radial_load: float, *,
                                  spall_width: float = 1e-3, spall_angle: float = 0.5 * math.pi,
                                  revolutions: float = 3.0, positions: int = 8,
                                  height: int = 380) -> go.Figure:
    """An inner-race spall carried round through the load zone, and its modulated impacts.

    Left, to scale in mm: the bearing under ``radial_load`` downwards, its loaded balls and
    their loads, and the load q(ψ) that a ball carries at the angle ψ
    (:func:`rotorlab.load_distribution` with the cage at ψ) as a shaded lobe outside the outer
    ring; the spall, turning with the shaft at f_r, drawn at ``positions`` places of one
    revolution (the first solid). Right: its impacts over ``revolutions`` shaft revolutions, one
    each time the spall meets a ball, every 1/BPFI (:func:`rotorlab.bearing_frequencies`),
    each as a stem of the height q at the angle where it happens; the dashed line is q along
    the spall's path, of period 1/f_r. The impacts are an impulse train at BPFI multiplied by
    that load function, so their spectrum has lines at n·BPFI ± j·f_r (and the envelope at
    j·f_r). Outside the load zone a meeting is only a dot: no load, no impact.

    Parameters
    ----------
    bearing : BallBearing
        The bearing (outer ring fixed).
    speed : float
        Shaft speed, rad/s, > 0.
    radial_load : float
        Radial load, N, downwards, > 0.
    spall_width : float, optional
        Spall length along the inner race, m, in (0, πr/4]; default 1e-3.
    spall_angle : float, optional
        Where the spall starts at t = 0, rad from +x (default π/2: at the top, out of the load
        zone, so the train starts with silence).
    revolutions : float, optional
        Shaft revolutions drawn, in [0.5, 6]; default 3.
    positions : int, optional
        Places of the spall drawn on the section, in [1, 24]; default 8.
    height : int, optional
        Figure height, px, in [150, 1200]; default 380.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing, equal scales, lengths in mm.

    Raises
    ------
    TypeError
        If ``bearing`` is not a BallBearing or ``height`` not an integer.
    ValueError
        If an argument is out of its range, naming it.
    """
    r_race = _check_drawing_args(bearing, speed, radial_load, spall_width, height, "inner")
    theta0 = v.real("spall_angle", spall_angle, "rad")
    revolutions = v.in_range("revolutions", revolutions, 0.5, 6.0)
    positions = v.integer("positions", positions, 1, 24)
    freqs = bearing_frequencies(bearing, float(speed))
    fr, bpfi = float(freqs.inner_hz), float(freqs.bpfi)
    ld = load_distribution(bearing, radial_load, cage_angle=-0.5 * math.pi)
    q_max = float(ld.loads.max())
    s = Sketch()
    # the load a ball carries at ψ, drawn as a lobe outside the outer ring
    r_out = 0.5 * (bearing.outside_diameter or bearing.outer_race_diameter) * _MM
    lobe_scale = 0.45 * 0.5 * bearing.outer_race_diameter * _MM / q_max
    psi = np.linspace(-math.pi, math.pi, 145)
    q_psi = np.array([_ball_load_at(bearing, radial_load, p) for p in psi])
    base = r_out + 1.0
    on = q_psi > 0
    if on.any():
        p, q = psi[on], q_psi[on]
        s.polygon(np.concatenate([(base + lobe_scale * q) * np.cos(p), base * np.cos(p[::-1])]),
                  np.concatenate([(base + lobe_scale * q) * np.sin(p), base * np.sin(p[::-1])]),
                  fill="rgba(255,127,14,0.18)", color=COLORS["ball"], width=1, name="load lobe")
    r = _bearing_section(s, bearing, ld, load_scale=lobe_scale)
    side = -0.5 * math.pi + 0.55
    s.label((base + 0.5 * lobe_scale * q_max) * math.cos(side),
            (base + 0.5 * lobe_scale * q_max) * math.sin(side), "<i>q</i>(ψ)",
            color=COLORS["ball"], shift=(14, 0), size=12)
    for k in range(positions):
        _spall_mark(s, r["inner_race"], theta0 + 2 * math.pi * k / positions, spall_width,
                    opacity=1.0 if k == 0 else 0.35, name="spall" if k == 0 else "spall later")
    # the impacts: the spall meets ball j when θ₀ + ω t = ψ_j(t); ball 0 on it at t = 0
    centre0 = theta0 + 0.5 * spall_width / r_race
    duration = revolutions / fr
    meetings = np.arange(0.0, duration, 1.0 / bpfi)
    x0, y0 = 1.45 * r["outside"] + 2.0, -0.55 * r["outside"]
    length, h_max = 2.6 * r["outside"], 1.1 * r["outside"]
    scale = length / duration
    _time_axis(s, x0, y0, length, "<i>t</i>")
    t_fine = np.linspace(0.0, duration, 481)  # q along the path: the lobe's q(ψ), interpolated
    q_fine = np.interp(centre0 + 2 * math.pi * fr * t_fine, psi, q_psi, period=2 * math.pi)
    s.line(x0 + scale * t_fine, y0 + h_max * q_fine / q_max, color=COLORS["ball"], width=1.5,
           dash="dash", name="load along the spall's path")
    for t in meetings:
        q = _ball_load_at(bearing, radial_load, centre0 + 2 * math.pi * fr * t)
        x = x0 + scale * t
        if q > 0:
            s.line([x, x], [y0, y0 + h_max * q / q_max], color=COLORS["defect"], width=3,
                   name="impact")
        else:
            s.circle(x, y0, 0.012 * length, fill=COLORS["defect"], color=COLORS["defect"],
                     width=1, name="unloaded meeting")
    _period_dimension(s, x0, x0 + scale / fr, y0 - 0.12 * r["outside"],
                      f"1/<i>f</i><sub>r</sub> = {1e3 / fr:.2f} ms")
    _caption(s, x0, y0 + h_max, 0.17 * r["outside"], (
        f"a ball meets the spall every 1/BPFI, BPFI = {bpfi:.2f} Hz",
        f"its load repeats every shaft turn, <i>f</i><sub>r</sub> = {fr:.2f} Hz",
        "lines at <i>n</i>·BPFI ± <i>j</i>·<i>f</i><sub>r</sub>"))
    pad = 0.1 * r["outside"]
    reach = base + lobe_scale * q_max
    return s.figure(height=height, xrange=(-reach - pad, x0 + length + 25.0),
                    yrange=(-reach - pad - 4.0, 1.25 * r["outside"]))
