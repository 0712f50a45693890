"""The defect-spectra app: simulate a 6206 with a spall on the outer race, the inner race or a
ball (or none), and see the time signal, the amplitude spectrum and the envelope spectrum with
the kinematic fault lines marked, a healthy bearing beside it, and which lines were found.

A run is a nonlinear time simulation, not a formula: numba RK4 at 40 kHz, filtered and
decimated to the 20 kHz record as a data-acquisition system would (see ``OVERSAMPLE``). So
the plots do not follow a slider while it is dragged. Sliders report only on release
(``continuous_update=False``), and each release starts one run, unless "run on release" is
unticked; then the Run button starts it. A run at the defaults (1 s at 20 kHz, with its
healthy twin) takes 0.1–0.3 s of computing plus about 0.05 s to update the figures. Running
on release therefore keeps the plots in step without queueing work. ipykernel handles widget
messages one after another, so a slider with continuous updates would queue one full run per
step of a drag. During a run the Run button is disabled and reads "Running…", a progress bar
counts the stages and a status line says what is being computed. They are set before the
work and cleared in a ``finally`` after it, so an error cannot leave them on.
"""

from __future__ import annotations

import html
import math
import time

import ipywidgets as widgets

from .. import _validate as v
from ..bearing import bearing
from ..plotting.spectra import (
    amplitude_spectrum_figure,
    envelope_spectrum_figure,
    time_signal_figure,
)
from ..signal.defect_analysis import defect_spectra
from ..sim import Spall, simulate_bearing
from ..units import rpm
from ._base import FIRST_RUN_MODES, App, RunControls, preparing_placeholder
from ._controls import (
    _LAYOUT,
    _STYLE,
    build_panel,
    checkbox,
    control,
    dropdown,
    released_slider,
    table_html,
    toggle,
)
from ._figure import FigureWidget

BEARING = "6206"
DEFECTS = (("outer race", "outer"), ("inner race", "inner"), ("ball", "ball"),
           ("none (healthy)", "none"))
SAMPLING_RATES = (("10 kHz", 10000.0), ("20 kHz", 20000.0), ("40 kHz", 40000.0),
                  ("50 kHz", 50000.0))

#: The "thesis" preset. The thesis (ITU 2010, §6) compares a defective outer ring at 1180 rpm
#: on its rig of 6206 bearings (C3, 40 µm) and reports BPFO with sidebands, but it sizes
#: neither the spall nor the bearing load. Assumed here: a small, early spall 1.0 mm long
#: in the rolling direction and 10 µm deep (a 1 mm gap lets the 9.96 mm ball drop
#: 25 µm, so the depth limits the drop), at the bottom of the outer race (270° from +x,
#: the middle of the load zone of a downward load), and an assumed radial load of 300 N on
#: the one bearing simulated (the thesis gives none for its defect test; on the rotorlab rig
#: model, rotorlab.rig, the statics put ~460 N on bearing B and ~13 N on A); sensor noise
#: 0.5 m/s² rms; 1 s at 20 kHz (1 Hz bins).
THESIS_PRESET = dict(defect="outer", width=1.0, depth=10.0, angle=270.0, speed=1180.0,
                     load=300.0, clearance=40.0, slip=0.0, duration=1.0, fs=20000.0, noise=0.5,
                     band_mode="auto", compare=True)

_N_STAGES = 4  # damaged simulation, healthy simulation, spectra, figures
#: The record is simulated at OVERSAMPLE × the sampling rate and brought down to it through
#: an anti-aliasing low-pass (:func:`rotorlab.signal.anti_alias_decimate`), as a
#: data-acquisition system does: point samples of the sharp spall strikes alias into the band
#: near fs/2, where they beat with the sample grid and give false sidebands. At the defaults
#: the RK4 step stays the same (1 substep at 40 kHz instead of 2 at 20 kHz).
OVERSAMPLE = 2




class DefectSpectraApp(App):
    """Bearing defects: spectra and envelope analysis of a simulated 6206.

    Put a spall on the outer race, the inner race or a ball of a 6206 (or none), choose
    speed, load, clearance, the record and the envelope band, and see the vibration of the
    journal, its spectrum and its envelope spectrum with BPFO/BPFI/2×BSF/FTF marked and the
    lines found listed; optionally beside a healthy bearing at the same operating point.
    A run is a nonlinear time simulation (:func:`rotorlab.sim.simulate_bearing` at
    :data:`OVERSAMPLE` × the sampling rate, anti-alias filtered down to it) and the
    analysis of :func:`rotorlab.signal.defect_analysis.defect_spectra`. The sliders report on
    release, and each release starts one run (unless "run on release" is unticked: then the
    Run button does); the healthy twin is reused while its settings do not change.

    Parameters
    ----------
    first_run : {"now", "background"}, optional
        "now" (default) simulates the defaults before the app is returned (notebooks,
        tests); "background" returns at once with the controls and a "preparing the
        simulation" note, and simulates in a background thread (the Voilà app).

    Raises
    ------
    TypeError, ValueError
        If ``first_run`` is not one of the two.

    Attributes
    ----------
    widget : ipywidgets.VBox
        The app: title, controls beside the report, the run row, status line, figures.
    preset : ipywidgets.Button
        Loads :data:`THESIS_PRESET` and runs (:meth:`load_thesis_preset`).
    defect : ipywidgets.ToggleButtons
        Where the spall is: "outer", "inner", "ball", or "none" (healthy).
    width : ipywidgets.FloatSlider
        Spall width along the rolling direction, mm, 0.1 to 20.
    depth : ipywidgets.FloatSlider
        Spall depth, µm, 0 to 100.
    angle : ipywidgets.FloatSlider
        Defect position, ° from +x counter-clockwise, 0 to 360: the load points down, so
        270° is the middle of the load zone; for the inner race and the ball it is the
        position at t = 0.
    speed : ipywidgets.FloatSlider
        Shaft speed, rpm, 100 to 6000.
    load : ipywidgets.FloatLogSlider
        Radial load (downwards), N, 10 to 10 000.
    clearance : ipywidgets.FloatSlider
        Diametral clearance, µm, 0 to 100.
    slip : ipywidgets.FloatSlider
        Cage slip, %, 0 to 5 (real cages lag their rolling speed by 1–2 %); the simulation
        and the fault lines follow it.
    duration : ipywidgets.FloatSlider
        Record length, s, 0.25 to 4.
    fs : ipywidgets.Dropdown
        Sampling rate of the record: 10, 20, 40 or 50 kHz.
    noise : ipywidgets.FloatSlider
        Sensor noise added to the record, m/s² rms, 0 to 20.
    band_mode : ipywidgets.ToggleButtons
        Envelope band: "auto" (chosen by spectral kurtosis) or "manual".
    band : ipywidgets.FloatRangeSlider
        The manual band, kHz, from 0.05 to 0.49 × the sampling rate.
    compare : ipywidgets.Checkbox
        Also simulate and analyse a healthy bearing at the same operating point.
    auto_run : ipywidgets.Checkbox
        "run on release": every input change starts a run.
    requested_band : tuple of float
        The manual band the user set, kHz. A lower sampling rate cannot analyse above
        0.49·fs, so the slider then shows (and a run uses) the part below that, with a
        note; the band set is kept and comes back when the rate allows it. A band entirely
        above the limit is refused with a message.
    run_controls : RunControls
        The Run button, progress bar and busy note; also as ``run_button``, ``progress``
        and ``busy``.
    result : DefectSpectra or None
        The analysis of the last run, None before the first run has finished.
    runs : int
        Runs made after the first.
    timings : dict of str to float
        Time of each stage of the last run, s ("simulation", "healthy", "analysis",
        "figures", "total").
    time_figure, spectrum_figure, envelope_figure : FigureWidget or None
        Time signal, amplitude spectrum and envelope spectrum; None before the first run.
    figures : ipywidgets.VBox
        Holds the figures (a "preparing" note before the first run).
    report : ipywidgets.HTML
        The kinematic frequencies and the lines found.
    status : ipywidgets.HTML
        The status line; ``last_error`` holds the failure shown, or None (:class:`App`).
    """

    title = "Bearing defects: spectra and envelope analysis"

    def __init__(self, *, first_run: str = "now"):
        """Build the app and make its first run, now or in the background (``first_run``:
        see the class docstring)."""
        super().__init__()
        v.choice("first_run", first_run, FIRST_RUN_MODES)
        #: the manual band the user set (kHz). A lower sampling rate cannot analyse above
        #: 0.49·fs, so the slider then shows (and a run uses) the part below that, with a
        #: note; the band the user set is kept and comes back when the rate allows it. A band
        #: entirely above the limit is refused with a message: the analysis would otherwise
        #: quietly look somewhere else than asked. (An analyser keeps its setting when the
        #: span shrinks and says what it can show, rather than forgetting it.)
        self.requested_band = (2.0, 8.0)
        self._band_note = ""
        self.run_controls = RunControls("simulate and analyse with these settings",
                                        maximum=_N_STAGES, hide_idle_bar=True,
                                        busy_prefix="Computing: ")
        self.run_button = self.run_controls.button
        self.progress = self.run_controls.progress
        self.busy = self.run_controls.busy
        self.run_button.on_click(lambda _: self.run())
        self.report = widgets.HTML()
        self.runs = 0
        self.timings: dict[str, float] = {}
        self._healthy_cache = None
        self.result = None
        self.time_figure = self.spectrum_figure = self.envelope_figure = None
        self.figures = widgets.VBox([preparing_placeholder(
            "Preparing the simulation of the 6206 with the default spall (a second or two; the "
            "first time on a new machine also ~10 s to compile it). The controls can be set "
            "meanwhile.")])

        rerun = "_on_input"  # every input asks for a new run (on release: one run, none queued)
        controls = build_panel(self, [
            control("preset", widgets.Button, description="thesis: outer-ring defect at 1180 rpm",
                    icon="book", layout=widgets.Layout(width="22em"),
                    tooltip="6206, outer-race spall 1.0 mm × 10 µm, 1180 rpm, 300 N (assumed; "
                            "see the docstring)", click="_on_preset"),
            "<b>Defect</b> (bearing 6206, outer ring fixed, load downward)",
            control("defect", toggle, "defect", DEFECTS, "outer", on=rerun),
            control("width", released_slider, "spall width (mm)", 1.0, 0.1, 20.0, 0.05, ".2f",
                    on=rerun),
            control("depth", released_slider, "spall depth (µm)", 10.0, 0.0, 100.0, 0.5, ".1f",
                    on=rerun),
            control("angle", released_slider, "defect position (°)", 270.0, 0.0, 360.0, 1.0,
                    ".0f", on=rerun),
            widgets.HTML("<small>Width along the rolling direction. Position from +x, "
                         "counter-clockwise: the load points down, so 270° is the middle of "
                         "the load zone; for the inner race and the ball it is the position "
                         "at t = 0.</small>", layout=widgets.Layout(width="30em")),
            "<b>Operating point</b>",
            control("speed", released_slider, "shaft speed (rpm)", 1200.0, 100.0, 6000.0, 10.0,
                    ".0f", on=rerun),
            control("load", released_slider, "radial load (N)", 500.0, 1.0, 4.0, 0.01, ".4g",
                    log=True, on=rerun),
            control("clearance", released_slider, "diametral clearance (µm)", 40.0, 0.0, 100.0,
                    1.0, ".0f", on=rerun),
            # real cages lag their rolling speed by 1–2 % (the thesis's FTF of 7.72 Hz is
            # 1.5–2 % below the no-slip value); the simulation and the fault lines follow it
            control("slip", released_slider, "cage slip (%)", 0.0, 0.0, 5.0, 0.1, ".1f", on=rerun),
            "<b>Record and analysis</b>",
            control("duration", released_slider, "record length (s)", 1.0, 0.25, 4.0, 0.25,
                    ".2f", on=rerun),
            control("fs", dropdown, "sampling rate", SAMPLING_RATES, 20000.0, on=rerun),
            control("noise", released_slider, "sensor noise (m/s² rms)", 0.5, 0.0, 20.0, 0.1,
                    ".1f", on=rerun),
            control("band_mode", toggle, "envelope band",
                    [("auto (spectral kurtosis)", "auto"), ("manual", "manual")], "auto",
                    on=rerun),
            control("band", widgets.FloatRangeSlider, value=self.requested_band, min=0.05,
                    max=self._band_max(20000.0), step=0.05, description="manual band (kHz)",
                    readout_format=".2f", continuous_update=False, style=_STYLE,
                    layout=widgets.Layout(**_LAYOUT), on=rerun),
            control("compare", checkbox, "compare with healthy", True, on=rerun),
        ])
        self.auto_run = widgets.Checkbox(value=True, description="run on release",
                                         indent=False, layout=widgets.Layout(width="10em"))
        self._sync_enabled()
        self.widget = widgets.VBox([
            widgets.HTML(f"<h3 style='margin:4px 0'>{self.title}</h3>"),
            widgets.HBox([controls, self.report]),
            self.run_controls.row(self.auto_run),
            self.status,
            self.figures,
        ])
        if first_run == "now":
            self._first_run()  # the defaults: an error here is a bug, not input
        else:
            self.run_controls.start("preparing the simulation…")
            self._run_in_background(self._first_run)

    def _first_run(self):
        """Simulate and analyse the current settings and put the figures up (new
        FigureWidgets, so a page that connects later still gets them whole)."""
        self.run_controls.start("the first run")
        try:
            result = self._compute()
            figures = [FigureWidget(build(result)) for build in (
                time_signal_figure, amplitude_spectrum_figure, envelope_spectrum_figure)]
        finally:
            self.run_controls.finish()
        self.result = result
        self.time_figure, self.spectrum_figure, self.envelope_figure = figures
        self.figures.children = figures
        self._render_report()
        self._show_info(self._done_text())

    # --- settings from the controls ------------------------------------------------------
    @staticmethod
    def _band_max(fs: float) -> float:
        return round(0.49 * fs / 1e3, 2)

    def _bearing(self):
        return bearing(BEARING, clearance=float(self.clearance.value) * 1e-6)

    def _defects(self):
        if self.defect.value == "none":
            return []
        return [Spall(self.defect.value, float(self.width.value) * 1e-3,
                      float(self.depth.value) * 1e-6, angle=math.radians(self.angle.value))]

    def _band(self, fs: float):
        """The manual band (Hz) a run analyses: the requested one, cut at 0.49·fs when the
        sampling rate is too low for its top (with a note), refused when nothing is left."""
        self._band_note = ""
        if self.band_mode.value == "auto":
            return None
        lo, hi = (float(v) * 1e3 for v in self.requested_band)
        if not 0.0 < lo < hi:
            raise ValueError(f"manual band {lo:.0f}–{hi:.0f} Hz: it needs 0 < f_lo < f_hi < "
                             f"fs/2 = {fs / 2:.0f} Hz")
        top = self._band_max(fs) * 1e3
        if lo >= top:
            raise ValueError(f"manual band {lo:.0f}–{hi:.0f} Hz lies above what a sampling "
                             f"rate of {fs:.0f} Hz can analyse (up to {top:.0f} Hz): lower the "
                             "band or raise the sampling rate")
        if hi > top:
            self._band_note = (f" Manual band {lo / 1e3:.2f}–{hi / 1e3:.2f} kHz analysed up "
                               f"to {top / 1e3:.2f} kHz, the limit at {fs / 1e3:g} kHz "
                               "sampling; it returns in full at a higher rate.")
            hi = top
        return lo, hi

    def _fit_band(self, fs: float) -> None:
        """The band slider's range for ``fs`` (Hz), showing the requested band as far as it
        fits; no run."""
        top = self._band_max(fs)
        lo, hi = self.requested_band
        with self.quiet():
            if top > self.band.max:
                self.band.max = top
                self.band.value = (min(lo, top), min(hi, top))
            else:
                self.band.value = (min(lo, top), min(hi, top))
                self.band.max = top

    def _label(self) -> str:
        op = (f"{self.speed.value:.0f} rpm, {self.load.value:.0f} N, clearance "
              f"{self.clearance.value:.0f} µm")
        if self.slip.value > 0.0:
            op += f", cage slip {self.slip.value:.1f} %"
        if self.defect.value == "none":
            return f"healthy {BEARING}, {op}"
        where = {"outer": "outer-race", "inner": "inner-race", "ball": "ball"}[self.defect.value]
        return (f"{where} spall {self.width.value:.2f} mm × {self.depth.value:.1f} µm, "
                f"{op}")

    # --- the computation -----------------------------------------------------------------
    def _simulate(self, b, defects, speed, load, duration, fs):
        """The bearing simulated at OVERSAMPLE × ``fs`` (Hz)."""
        return simulate_bearing(b, speed, load, duration, OVERSAMPLE * fs, defects=defects,
                                slip=float(self.slip.value) / 100.0)

    def _healthy(self, b, speed, load, duration, fs):
        key = (b.clearance, speed, load, duration, fs, float(self.slip.value))
        if self._healthy_cache is not None and self._healthy_cache[0] == key:
            return self._healthy_cache[1], True
        sim = self._simulate(b, [], speed, load, duration, fs)
        self._healthy_cache = (key, sim)
        return sim, False

    def _compute(self):
        """Simulate and analyse with the current settings (no figures): the result, with
        the stage times in ``self.timings``. Raises ValueError on an impossible setting."""
        fs = float(self.fs.value)
        duration = float(self.duration.value)
        speed, load = rpm(float(self.speed.value)), float(self.load.value)
        b = self._bearing()
        defects = self._defects()  # Spall checks its own width and depth
        band = self._band(fs)
        timings = {}
        self.run_controls.stage(0, f"simulating {duration:g} s at {OVERSAMPLE * fs / 1e3:g} kHz "
                       f"({self.defect.label.lower()})")
        t0 = time.perf_counter()
        sim = self._simulate(b, defects, speed, load, duration, fs)
        timings["simulation"] = time.perf_counter() - t0
        self.run_controls.stage(1, "simulating the healthy bearing")
        healthy = None
        timings["healthy"] = 0.0
        if self.compare.value and self.defect.value != "none":
            t0 = time.perf_counter()
            healthy, cached = self._healthy(b, speed, load, duration, fs)
            timings["healthy"] = 0.0 if cached else time.perf_counter() - t0
        self.run_controls.stage(2, "spectra, envelope and peak matching")
        t0 = time.perf_counter()
        result = defect_spectra(sim, self.defect.value, band=band, healthy=healthy,
                                decimate=OVERSAMPLE, noise_rms=float(self.noise.value),
                                label=self._label())
        timings["analysis"] = time.perf_counter() - t0
        self.timings = timings
        return result

    def run(self):
        """Simulate, analyse and redraw with the current settings.

        On bad input the status line says why and the plots keep the last valid state. A
        call during a run does nothing; before the first run has drawn, this is the first
        run.

        Returns
        -------
        DefectSpectra or None
            The analysis, or None if the input was not possible (or a run was going on).
        """
        if self.running:  # a click that arrived during a run
            return None
        if self.time_figure is None:  # no figures yet: this is the first run
            self._guarded(self._first_run)
            return self.result
        start = time.perf_counter()
        self.run_controls.start("starting")
        try:
            result = self._guarded(self._compute)
            if result is None:
                return None
            self.run_controls.stage(3, "drawing")
            t0 = time.perf_counter()
            drawn = self._guarded(self._draw, result)
            self.timings["figures"] = time.perf_counter() - t0
        finally:
            self.run_controls.finish()
        if drawn is None:
            return None
        self.timings["total"] = time.perf_counter() - start
        self.result = result
        self.runs += 1
        self._render_report()
        self._show_info(self._done_text())
        return result

    def _draw(self, result):
        with self.time_figure.batch_update():
            time_signal_figure(result, fig=self.time_figure)
        with self.spectrum_figure.batch_update():
            amplitude_spectrum_figure(result, fig=self.spectrum_figure)
        with self.envelope_figure.batch_update():
            envelope_spectrum_figure(result, fig=self.envelope_figure)
        return True

    # --- callbacks -----------------------------------------------------------------------
    def _sync_enabled(self):
        healthy = self.defect.value == "none"
        self.width.disabled = self.depth.disabled = self.angle.disabled = healthy
        self.band.disabled = self.band_mode.value == "auto"

    def _on_input(self, change):
        if change["owner"] is self.fs:
            self._fit_band(float(self.fs.value))
        elif change["owner"] is self.band and not self.is_quiet:
            self.requested_band = tuple(float(v) for v in self.band.value)
        self._sync_enabled()
        if self.is_quiet:
            return
        if self.auto_run.value:
            self.run()
        else:
            self._show_info("Settings changed: press <b>Run</b> to simulate them.")

    def _on_preset(self, _button):
        self.load_thesis_preset()

    def load_thesis_preset(self):
        """Set the controls to :data:`THESIS_PRESET` and run once.

        Returns
        -------
        DefectSpectra or None
            What :meth:`run` returns.
        """
        p = THESIS_PRESET
        with self.quiet():
            self.fs.value = p["fs"]
            self._fit_band(p["fs"])
            self.defect.value = p["defect"]
            self.width.value = p["width"]
            self.depth.value = p["depth"]
            self.angle.value = p["angle"]
            self.speed.value = p["speed"]
            self.load.value = p["load"]
            self.clearance.value = p["clearance"]
            self.slip.value = p["slip"]
            self.duration.value = p["duration"]
            self.noise.value = p["noise"]
            self.band_mode.value = p["band_mode"]
            self.compare.value = p["compare"]
        self._sync_enabled()
        return self.run()

    # --- text ------------------------------------------------------------------------------
    def _done_text(self) -> str:
        t = self.timings
        parts = [f"simulation {t.get('simulation', 0.0):.2f} s"]
        if self.result.healthy is not None:
            parts.append(f"healthy {t.get('healthy', 0.0):.2f} s"
                         + (" (reused)" if t.get("healthy", 0.0) == 0.0 else ""))
        parts.append(f"spectra {t.get('analysis', 0.0):.2f} s")
        if "figures" in t:
            parts.append(f"figures {t['figures']:.2f} s")
        return (f"{self.result.label}. Computed in " + ", ".join(parts) + "."
                + self._band_note)

    def _render_report(self):
        r = self.result
        f = r.frequencies
        rows = [["shaft f<sub>r</sub>", f"{f.inner_hz:.2f}"],
                ["cage FTF", f"{f.ftf:.2f}"],
                ["BPFO (= Z·f<sub>c</sub>, the ball-pass rate)", f"{f.bpfo:.2f}"],
                ["BPFI", f"{f.bpfi:.2f}"],
                ["BSF / 2×BSF", f"{f.bsf:.2f} / {f.bsf2:.2f}"]]
        freq_table = table_html(["line", "Hz"], rows, f"Kinematics at {f.inner_hz * 60:.0f} rpm")
        m = r.matches
        what = ("healthy bearing: no defect lines expected; BPFO family checked"
                if r.defect == "none" else f"{r.defect} defect")
        items = []
        for sentence, ok in zip(m.describe(), m.found, strict=True):
            style = "color:#1b5e20;font-weight:600" if ok else "color:#777"
            items.append(f"<li style='{style}'>{html.escape(sentence)}</li>")
        found = (f"<p style='margin:4px 0'><b>Envelope spectrum</b>, band {r.band_text()}: "
                 f"{int(m.found.sum())} of {m.found.size} lines of the {what} found "
                 f"(±{m.tolerance_hz:.2g} Hz, ≥ {m.min_snr_db:.0f} dB above the local "
                 f"background):</p><ul style='margin:0 0 4px 1.2em;padding:0'>"
                 + "".join(items) + "</ul>")
        c = r.compliance_matches
        compliance = (f"<p style='margin:4px 0'><b>Amplitude spectrum</b>: ball-pass "
                      f"harmonics Z·f<sub>c</sub> (varying compliance) found "
                      f"{int(c.found.sum())} of {c.found.size}.</p>")
        healthy = ""
        if r.healthy is not None:
            h = r.healthy.matches
            healthy = (f"<p style='margin:4px 0'><b>Healthy bearing</b>, same band: "
                       f"{int(h.found.sum())} of {h.found.size} of these lines found.</p>")
        self.report.value = (f"<div style='max-width:46em;font-size:92%'>{freq_table}"
                             f"{found}{compliance}{healthy}</div>")
