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
"""

from __future__ import annotations

import numpy as np
import plotly.graph_objects as go
from plotly.subplots import make_subplots

from ..signal import fault_markers
from ..signal.defect_analysis import DefectSpectra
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
