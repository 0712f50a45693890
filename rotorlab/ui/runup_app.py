"""The run-up app: the thesis rig (overhung disc on two 6206 ball bearings in SNL housings,
pulley and belt) run up from standstill with an unbalance mass in the disc, optionally with
a spall on the outer race of bearing B; the acceleration of one housing as an STFT Campbell
diagram with the shaft orders and the linear model's natural frequencies over it, as an
order map and order cuts, and its fixed-rate spectrum beside its order spectrum.

A run is a nonlinear time simulation (numba RK4, Craig–Bampton rotor, Hertz contacts with
clearance) at 5 kHz: a 10 s run-up takes 1–1.5 s here, plus the kernel's compilation
(about 10 s, once per machine: numba caches it) the first time. The simulation settings
(unbalance, top speed, defect, run-up time) therefore wait for the **Run** button; the
analysis settings (sensor, STFT segment) re-analyse the last simulation at once (~0.1 s),
and the colour range only redraws.

The progress bar follows the integration (``simulate_rotor(progress=…)`` reports the
fraction done about forty times a run), then the analysis and the figures. The motor's 11×
excitation seen in the measured spectra (thesis §6.3) can be switched on:
:func:`rotorlab.rig.rig_motor`, a force along the belt at the belt ratio (its 20 N at
1200 rpm is an assumption; the thesis does not measure it).
"""

from __future__ import annotations

import functools
import html
import math
import time

import ipywidgets as widgets
import numpy as np

from .. import _validate as v
from ..bearing import bearing
from ..linear import campbell
from ..plotting.runup import (
    order_cut_figure,
    order_map_figure,
    runup_spectra_figure,
    stft_campbell_figure,
)
from ..rig import rig_motor, rig_unbalance, thesis_rig_for_simulation
from ..signal.runup_analysis import runup_analysis
from ..sim import Spall, runup, simulate_rotor
from ..units import rpm
from ._base import FIRST_RUN_MODES, App, RunControls, preparing_placeholder
from ._controls import _LAYOUT, build_panel, control, dropdown, released_slider, toggle
from ._figure import FigureWidget

FS = 5000.0  # Hz: the simulation's sampling rate (0–400 Hz analysed; orders ≤ 20 at 1200 rpm)
UNBALANCES = (("30 g", 0.030), ("66 g", 0.066))  # thesis §6.3.1.1
TOP_SPEEDS = (("1000 rpm", 1000.0), ("1200 rpm", 1200.0))  # 66 g went to 1000 rpm, 30 g 1200
RUNUP_TIMES = (("2 s", 2.0), ("4 s", 4.0), ("6 s", 6.0), ("8 s", 8.0), ("10 s", 10.0))
SEGMENTS = (("512 (0.10 s, 9.8 Hz)", 512), ("1024 (0.20 s, 4.9 Hz)", 1024),
            ("2048 (0.41 s, 2.4 Hz)", 2048), ("4096 (0.82 s, 1.2 Hz)", 4096))
#: The outer-race spall (thesis §6.3.1.2 sizes none): 1 mm along the rolling direction,
#: 10 µm deep, at the bottom of the outer race of bearing B (270° from +x), the middle of its
#: load zone — the disc's weight pushes that bearing's journal down. As the defect app.
SPALL = dict(width=1.0e-3, depth=10e-6, angle=1.5 * math.pi)
#: Where each stage starts on the progress bar (per cent): the integration fills 0–80 %.
_STAGE_PERCENT = {0: 0, 1: 80, 2: 90, 3: 100}


@functools.cache
def _rig():
    """(rotor, nodes) of the updated rig (RIG_FITTED): one rotor, simulated on its ball
    bearings and housings, and linearised (bearings at their static loads) for the
    Campbell diagram."""
    return thesis_rig_for_simulation()


@functools.cache
def _campbell(top_rpm: float):
    """Natural frequencies of the linear rig from 0 to ``top_rpm`` (25 speeds)."""
    rotor, _ = _rig()
    return campbell(rotor, np.linspace(0.0, rpm(top_rpm), 25), n_modes=6)


class RunupApp(App):
    """Run-up and order tracking of the thesis rig.

    Run the thesis rig up with 30 g or 66 g in the disc (and optionally an outer-race
    spall), and read a housing accelerometer as an STFT Campbell diagram, an order map,
    order cuts and a fixed-rate against an order spectrum. A run is a nonlinear time
    simulation (:func:`rotorlab.sim.simulate_rotor` at :data:`FS`), so the simulation
    settings wait for the **Run** button; the analysis settings re-analyse the last
    simulation at once (~0.1 s), and the colour range only redraws.

    Parameters
    ----------
    first_run : {"now", "background"}, optional
        "now" (default) simulates the defaults before the app is returned (notebooks,
        tests); "background" returns at once with the controls, a "preparing the
        simulation" note and the progress bar, and simulates in a background thread (the
        Voilà app: the page shows at once, even while numba compiles on a new machine).

    Raises
    ------
    TypeError, ValueError
        If ``first_run`` is not one of the two.

    Attributes
    ----------
    widget : ipywidgets.VBox
        The app: title, controls, the run row, status line, figures.
    unbalance : ipywidgets.ToggleButtons
        The unbalance mass in the disc, 30 g or 66 g (kg values; thesis §6.3.1.1).
    top_speed : ipywidgets.ToggleButtons
        The run-up's top speed, 1000 or 1200 rpm (from standstill, linear in time).
    runup_time : ipywidgets.ToggleButtons
        Duration of the run-up, 2 to 10 s.
    defect : ipywidgets.Checkbox
        An outer-race spall in bearing B (:data:`SPALL`: 1 mm × 10 µm, in its load zone).
    motor : ipywidgets.Checkbox
        The motor's order (≈ 11×) through the belt (:func:`rotorlab.rig.rig_motor`).
    housing : ipywidgets.ToggleButtons
        The housing the sensor is on: "A" (pulley end) or "B" (disc end).
    direction : ipywidgets.ToggleButtons
        The sensor's direction, "vertical" or "horizontal".
    segment : ipywidgets.Dropdown
        STFT segment, 512 to 4096 samples.
    colour_range : ipywidgets.FloatSlider
        Colour range of the maps, dB, 20 to 100 (on release).
    run_controls : RunControls
        The Run button, progress bar and busy note; also as ``run_button``, ``progress``
        and ``busy``.
    sim : RotorSimulation or None
        The last simulation, None before the first one.
    result : RunupAnalysis or None
        Its analysis as shown, None before the first run has finished.
    runs : int
        Runs made after the first.
    timings : dict of str to float
        Time of each stage of the last run, s ("simulation", "analysis", "figures",
        "total").
    campbell_figure, order_map_figure, cut_figure, spectra_figure : FigureWidget or None
        STFT Campbell diagram, order map, order cuts, fixed-rate and order spectra; None
        before the first run.
    figures : ipywidgets.VBox
        Holds the figures (a "preparing" note before the first run).
    kernel_ready : bool
        Class attribute: the simulation kernel has run in this process (compiled, or loaded
        from numba's cache).
    status : ipywidgets.HTML
        The status line; ``last_error`` holds the failure shown, or None (:class:`App`).
    """

    title = "Run-up and order tracking"
    #: The simulation kernel has run in this process (compiled, or loaded from numba's
    #: cache): knowledge of the process, shared by every app in it, hence on the class.
    kernel_ready = False

    def __init__(self, *, first_run: str = "now"):
        """Build the app and make its first run, now or in the background (``first_run``:
        see the class docstring)."""
        super().__init__()
        v.choice("first_run", first_run, FIRST_RUN_MODES)
        self.run_controls = RunControls("simulate the run-up with these settings")
        self.run_button = self.run_controls.button
        self.progress = self.run_controls.progress
        self.busy = self.run_controls.busy
        self.run_button.on_click(lambda _: self.run())
        self.runs = 0
        self.timings: dict[str, float] = {}
        self.sim = None
        self._sim_settings = None
        self.result = None
        self.campbell_figure = self.order_map_figure = self.cut_figure = None
        self.spectra_figure = None
        self.figures = widgets.VBox([preparing_placeholder(
            "Preparing the simulation: the thesis rig is run up with the default settings "
            "(a few seconds; the first time on a new machine also ~10–30 s to compile it). "
            "The controls can be set meanwhile.")])

        # a change of the run-up needs a new simulation (Run); one of the analysis, only a
        # new analysis of the last record (at once)
        simulation, analysis = "_on_simulation_input", "_on_analysis_input"
        controls = build_panel(self, [
            "<b>Run-up</b> (thesis rig, 0 → top speed, linear in time; needs <b>Run</b>)",
            control("unbalance", toggle, "unbalance mass", UNBALANCES, 0.030, on=simulation),
            control("top_speed", toggle, "run up to", TOP_SPEEDS, 1200.0, on=simulation),
            control("runup_time", toggle, "run-up time", RUNUP_TIMES, 10.0, on=simulation),
            control("defect", widgets.Checkbox, value=False, indent=False,
                    description="outer-race spall in bearing B",
                    layout=widgets.Layout(**_LAYOUT), on=simulation),
            control("motor", widgets.Checkbox, value=False, indent=False,
                    description="motor order (≈11×) through the belt",
                    layout=widgets.Layout(**_LAYOUT), on=simulation),
            "<b>Analysis</b> (of the last run, at once)",
            control("housing", toggle, "sensor on housing",
                    (("A (pulley end)", "A"), ("B (disc end)", "B")), "B", on=analysis),
            control("direction", toggle, "direction", ("vertical", "horizontal"), "vertical",
                    on=analysis),
            control("segment", dropdown, "STFT segment (samples)", SEGMENTS, 2048, on=analysis),
            control("colour_range", released_slider, "colour range (dB)", 60.0, 20.0, 100.0,
                    5.0, ".0f", on="_on_display_input"),
        ])
        self.widget = widgets.VBox([
            widgets.HTML(f"<h3 style='margin:4px 0'>{self.title}</h3>"),
            controls,
            self.run_controls.row(),
            self.status,
            self.figures,
        ])
        if first_run == "now":
            self._first_run()  # the defaults: an error here is a bug, not input
        else:
            self.run_controls.start("preparing the simulation…")
            self._run_in_background(self._first_run)

    # --- settings ------------------------------------------------------------------------
    def _settings(self) -> tuple:
        return (float(self.unbalance.value), float(self.top_speed.value),
                float(self.runup_time.value), bool(self.defect.value), bool(self.motor.value))

    def _label(self, settings=None) -> str:
        mass, top, duration, defect, motor = settings or self._sim_settings
        text = f"{mass * 1e3:.0f} g, 0 → {top:.0f} rpm in {duration:g} s"
        return (text + (", outer-race spall in B" if defect else "")
                + (", motor order" if motor else ""))

    def _stage(self, n: int, text: str) -> None:
        self.run_controls.stage(_STAGE_PERCENT[n], text)

    # --- the computation -----------------------------------------------------------------
    def _first_run(self):
        """Simulate and analyse the defaults and put the figures up (new FigureWidgets, so
        a page that connects later still gets them whole)."""
        self.run_controls.start("the first run")
        try:
            self._simulate()
            self._stage(2, "analysing")
            result = self._analyse()
            self._stage(2, "drawing")
            figures = [FigureWidget(build(result)) for build in (
                stft_campbell_figure, order_map_figure, order_cut_figure,
                runup_spectra_figure)]
        except BaseException:
            self.run_controls.finish("danger")
            raise
        self.run_controls.finish("success")
        self.result = result
        (self.campbell_figure, self.order_map_figure, self.cut_figure,
         self.spectra_figure) = figures
        self.figures.children = figures
        self._show_info(self._done_text())

    def _simulate(self):
        """Simulate the run-up with the current settings into ``self.sim``."""
        settings = self._settings()
        mass, top, duration, defect, motor = settings
        rotor, nodes = _rig()
        text = f"simulating {self._label(settings)} at {FS / 1e3:g} kHz"
        if not RunupApp.kernel_ready:
            text = "compiling (first run only, ~10 s; cached afterwards)… then " + text
        self._stage(0, text)
        defects = ({nodes["bearing_b"]: [Spall("outer", SPALL["width"], SPALL["depth"],
                                               angle=SPALL["angle"])]} if defect else None)
        t0 = time.perf_counter()
        sim = simulate_rotor(rotor, runup(0.0, rpm(top), duration), fs=FS,
                             unbalance=[rig_unbalance(mass, nodes)],
                             defects=defects, motor=rig_motor() if motor else None,
                             progress=self._on_simulation_progress)
        self.timings = {"simulation": time.perf_counter() - t0}
        RunupApp.kernel_ready = True
        self.sim, self._sim_settings = sim, settings
        self._stage(1, "simulated")
        return sim

    def _on_simulation_progress(self, fraction: float) -> None:
        self.progress.value = int(round(_STAGE_PERCENT[1] * fraction))

    def _analyse(self):
        """Analyse the last simulation with the current analysis settings."""
        t0 = time.perf_counter()
        top = self._sim_settings[1]
        result = runup_analysis(self.sim, bearing=bearing("6206"),
                                sensor=(self.housing.value, self.direction.value),
                                nperseg=int(self.segment.value), label=self._label(),
                                natural_frequencies=_campbell(top))
        self.timings["analysis"] = time.perf_counter() - t0
        return result

    def _draw(self, result):
        t0 = time.perf_counter()
        rng = float(self.colour_range.value)
        with self.campbell_figure.batch_update():
            stft_campbell_figure(result, dynamic_range_db=rng, fig=self.campbell_figure)
        with self.order_map_figure.batch_update():
            order_map_figure(result, dynamic_range_db=rng, fig=self.order_map_figure)
        with self.cut_figure.batch_update():
            order_cut_figure(result, fig=self.cut_figure)
        with self.spectra_figure.batch_update():
            runup_spectra_figure(result, fig=self.spectra_figure)
        self.timings["figures"] = time.perf_counter() - t0
        return True

    def _simulate_and_analyse(self):
        self._simulate()
        self._stage(2, "analysing: STFT, order tracking, spectra")
        return self._analyse()

    def run(self):
        """Simulate, analyse and redraw with the current settings.

        On failure the status line says why and the plots keep the last valid state. A call
        during a run does nothing; before the first run has drawn, this is the first run.

        Returns
        -------
        RunupAnalysis or None
            The analysis, or None on failure (or when a run was going on).
        """
        if self.running:  # a click that arrived during a run
            return None
        if self.campbell_figure is None:  # the first run failed: this is the first run
            self._guarded(self._first_run)
            return self.result
        start = time.perf_counter()
        self.run_controls.start("starting")
        drawn = None
        try:
            result = self._guarded(self._simulate_and_analyse)
            if result is not None:
                self._stage(2, "drawing")
                drawn = self._guarded(self._draw, result)
        finally:
            self.run_controls.finish("danger" if drawn is None else "success")
        if drawn is None:
            return None
        self.timings["total"] = time.perf_counter() - start
        self.result = result
        self.runs += 1
        self._show_info(self._done_text())
        return result

    def reanalyse(self):
        """Analyse the last simulation again (sensor, STFT segment) and redraw.

        Returns
        -------
        RunupAnalysis or None
            The new analysis; None during a run, before the first result, or on failure.
        """
        if self.running or self.result is None:
            return None
        result = self._guarded(self._analyse)
        if result is None or self._guarded(self._draw, result) is None:
            return None
        self.result = result
        self._show_info(self._done_text())
        return result

    # --- callbacks -----------------------------------------------------------------------
    def _on_simulation_input(self, _change):
        if self.result is None:  # the first run is still going: it keeps the defaults
            return
        if self._settings() == self._sim_settings:
            self._show_info(self._done_text())
        else:
            self._show_info(f"Settings changed ({html.escape(self._label(self._settings()))}):"
                            " press <b>Run</b> to simulate them. The plots show "
                            f"{html.escape(self._label())}.")

    def _on_analysis_input(self, _change):
        self.reanalyse()

    def _on_display_input(self, _change):
        if self.result is None:
            return
        if self._guarded(self._draw, self.result) is not None:
            self._show_info(self._done_text())

    # --- text ----------------------------------------------------------------------------
    def _done_text(self) -> str:
        t = self.timings
        parts = [f"simulation {t.get('simulation', 0.0):.2f} s",
                 f"analysis {t.get('analysis', 0.0):.2f} s"]
        if "figures" in t:
            parts.append(f"figures {t['figures']:.2f} s")
        r = self.result
        lo, hi = r.rpm_range
        return (f"{html.escape(r.label)}; {r.sensor_text}, {lo:.0f}–{hi:.0f} rpm, order "
                f"analysis above {r.min_speed * 60 / (2 * math.pi):.0f} rpm. "
                "Computed in " + ", ".join(parts) + ".")
