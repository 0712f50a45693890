"""The load-distribution app: how a radial (and axial) load spreads over the balls of a bearing
with rigid rings, how clearance or preload sizes the load zone, and how the stiffness and the
ring position vary as the balls roll through one pitch (the varying-compliance vibration)."""

from __future__ import annotations

import math
from collections import OrderedDict
from dataclasses import replace

import ipywidgets as widgets
import numpy as np

from ..bearing import BallBearing, bearing, catalogue, load_distribution
from ..bearing.stiffness import bearing_stiffness, clearance_sweep, zero_round_off
from ..plotting.load import (
    load_distribution_figure,
    stiffness_figure,
    varying_compliance_figure,
)
from ._base import App
from ._controls import build_panel, control, dropdown, slider, table_html
from ._figure import FigureWidget

#: clearance range of the slider and of the varying-compliance curve, µm (diametral)
CLEARANCE_RANGE_UM = (-20.0, 80.0)
#: spacing of the varying-compliance curve, µm
CLEARANCE_STEP_UM = 2.5
#: cage positions sampled over half a ball pitch for each point of the curve and for the
#: current clearance (see :func:`rotorlab.bearing.clearance_sweep`: a few nm below the
#: full-pitch :func:`rotorlab.varying_compliance` near the clearances where its extremes
#: swap, about 1 % of the curve's scale)
N_OFFSETS = 3
#: cage angles over one pitch for the stiffness-vs-cage-angle curve
N_STIFFNESS_ANGLES = 20
#: results kept per cache (curves, stiffnesses, peak-to-peaks): the bearings and loads a
#: user goes back and forth between
CACHE_SIZE = 48
#: the load direction the stiffness and the curves are computed for (rad): the bearing is
#: axisymmetric but for the balls, so any direction gives the same curve, and the stiffness
#: for another is this one turned (:meth:`rotorlab.bearing.BearingStiffness.rotated`)
REFERENCE_LOAD_ANGLE = -0.5 * math.pi


class _LRUCache(OrderedDict):
    """The ``maxsize`` results used last, by key (UI state: one per app instance)."""

    def __init__(self, maxsize: int = CACHE_SIZE):
        super().__init__()
        self.maxsize = maxsize

    def get_or(self, key, make):
        if key in self:
            self.move_to_end(key)
            return self[key]
        value = make()
        self[key] = value
        if len(self) > self.maxsize:
            self.popitem(last=False)
        return value


_EXPLANATION = """
<div style='font-family:system-ui,sans-serif;font-size:90%;line-height:1.35;padding:4px 8px;
border-left:3px solid #b0b7c3'>
<b>Why the curve zig-zags.</b> As the balls roll through one pitch the inner ring moves
between two mirror-image positions: <i>A</i>, a ball right under the load, and <i>B</i>, two
balls straddling it. The peak-to-peak is how much deeper one of them sits.
<ul style='margin:4px 0;padding-left:1.2em'>
<li>A larger clearance narrows the load zone, and the number of loaded balls steps down
(dotted lines; over a pitch it alternates between the two counts on top). At each step
<i>A</i> or <i>B</i> loses a pair of balls.</li>
<li>Both positions sink deeper as the clearance grows, each at its own rate, set by where its
loaded balls sit (an outer ball must travel P<sub>d</sub>/2 ÷ cos ψ to close its gap).
Losing a pair changes that rate, so the gap between <i>A</i> and <i>B</i> starts to close
or to open.</li>
<li>Where it closes, the peak-to-peak dips to (almost) zero. Both sit equally deep there, and
the vibration's phase flips. Then the gap reopens with the other position deeper.</li>
<li>A ball takes up load gradually (Q = Kδ<sup>1.5</sup>), so the curve bends rather than
jumps: humps and V-shaped dips.</li>
<li>Preload engages more balls and the motion fades. A large clearance leaves two or three
balls, and the motion grows steadily.</li>
</ul>
The motion repeats at the ball-pass frequency Z·f<sub>c</sub>. Even a perfect bearing
has it.
</div>
"""


class LoadDistributionApp(App):
    """Load distribution, load zone and stiffness of a ball bearing with rigid rings.

    Pick a catalogue bearing, set its clearance (negative = preload), the radial and axial
    load, the load direction and the cage angle. See the ball loads on a polar chart with the
    load zone, the inner ring's displacement, the number of loaded balls, Q<sub>max</sub> and ε,
    the stiffness over one ball pitch, and the varying compliance against clearance. The
    stiffness is computed for the load along −y and turned to the chosen direction (the
    curve does not depend on it); the results that do not depend on the clearance slider,
    the load direction or the cage angle are kept for the last 48 bearings and loads.

    Parameters
    ----------
    name : str, optional
        Catalogue bearing (:func:`rotorlab.bearing.catalogue`); default "6206".
    radial_load : float, optional
        Initial radial load, N; default 1000 (the slider spans 0 to 10 000 N and clips it).
    clearance_um : float or None, optional
        Initial diametral clearance, µm (negative = preload); None (default) takes the
        bearing's own. The slider spans −20 to 80 µm and clips it.

    Raises
    ------
    TypeError, ValueError
        If ``name`` is not a catalogue bearing, or the initial state has no solution (for
        instance no load inside the clearance: the bearing then has no stiffness).

    Attributes
    ----------
    widget : ipywidgets.VBox
        The app: title, controls beside the table, status line, the three figures.
    choice : ipywidgets.Dropdown
        The catalogue bearing.
    clearance : ipywidgets.FloatSlider
        Diametral clearance P<sub>d</sub>, µm, −20 to 80 (negative = preload).
    radial : ipywidgets.FloatSlider
        Radial load F<sub>r</sub> on the inner ring, N, 0 to 10 000.
    axial : ipywidgets.FloatSlider
        Axial load F<sub>a</sub>, N, 0 to 5000.
    load_angle : ipywidgets.FloatSlider
        Direction of the radial load, ° from +x, −180 to 180 (default −90: downwards).
    cage_angle : ipywidgets.FloatSlider
        Cage angle ψ<sub>c</sub>, °, 0 to 360.
    base : BallBearing
        The catalogue bearing chosen, at its own clearance.
    state : dict
        What is shown: "b" the bearing at the slider's clearance, "ld" its
        :class:`~rotorlab.bearing.LoadDistribution`, "bs" its
        :class:`~rotorlab.bearing.BearingStiffness` over a pitch, "ptp" (peak-to-peak of the
        varying compliance, m; fewest and most loaded balls over a pitch), "sweep" the
        :class:`~rotorlab.bearing.ClearanceSweep` of the curve.
    load_figure : FigureWidget
        The ball loads on a polar chart with the load zone.
    stiffness_figure : FigureWidget
        The stiffness as the balls roll through one pitch.
    compliance_figure : FigureWidget
        The varying compliance against clearance; the diamond is the current clearance.
    table : ipywidgets.HTML
        Loaded balls, Q<sub>max</sub>, Stribeck number, ε, load zone, ring displacement,
        stiffness here and over a pitch, varying compliance.
    sweep_info : ipywidgets.HTML
        The loads the curve was computed for.
    explanation : ipywidgets.HTML
        Why the varying-compliance curve zig-zags, beside it.
    status : ipywidgets.HTML
        The status line; ``last_error`` holds the failure shown, or None (:class:`App`).
    """

    title = "Load distribution, load zone and stiffness of a ball bearing"

    def __init__(self, name: str = "6206", radial_load: float = 1000.0,
                 clearance_um: float | None = None):
        super().__init__()
        self.base = bearing(name)
        # the results that do not depend on the clearance slider, the load direction or
        # the cage angle, kept for the bearings and loads seen last
        self._sweeps = _LRUCache()
        self._stiffness = _LRUCache()
        self._ptp = _LRUCache()
        lo, hi = CLEARANCE_RANGE_UM
        c0 = self.base.clearance * 1e6 if clearance_um is None else clearance_um
        change = "_on_change"
        controls = build_panel(self, [
            control("choice", dropdown, "bearing", catalogue(), name, on="_on_choice"),
            control("clearance", slider, "clearance P<sub>d</sub> (µm)", c0, lo, hi, 0.5, ".1f",
                    on=change),
            control("radial", slider, "radial load F<sub>r</sub> (N)", radial_load, 0.0,
                    10000.0, 10.0, ".0f", on=change),
            control("axial", slider, "axial load F<sub>a</sub> (N)", 0.0, 0.0, 5000.0, 10.0,
                    ".0f", on=change),
            control("load_angle", slider, "load direction (° from +x)", -90.0, -180.0, 180.0,
                    1.0, ".0f", on=change),
            control("cage_angle", slider, "cage angle ψ<sub>c</sub> (°)", 0.0, 0.0, 360.0, 0.5,
                    ".1f", on=change),
            widgets.HTML("<small>P<sub>d</sub>: diametral clearance, negative = preload. "
                         "Loads act on the inner ring; rigid rings, Hertz contacts.</small>",
                         layout=widgets.Layout(width="30em")),
        ])
        self.table = widgets.HTML()
        self.sweep_info = widgets.HTML()
        #: why the varying-compliance curve zig-zags, beside it
        self.explanation = widgets.HTML(_EXPLANATION, layout=widgets.Layout(width="26em"))

        state = self._compute()
        self.load_figure = FigureWidget(load_distribution_figure(state["ld"]))
        self.stiffness_figure = FigureWidget(stiffness_figure(state["bs"], state["ld"]))
        sweep = state["sweep"]
        self.compliance_figure = FigureWidget(varying_compliance_figure(
            sweep.clearances, sweep.peak_to_peak, labels=[self.base.name or "bearing"],
            n_loaded=sweep.n_loaded, current=(state["b"].clearance, state["ptp"][0])))
        self.compliance_figure.layout.width = 720
        self.state = state
        self._render_text(state)

        self.widget = widgets.VBox([
            widgets.HTML(f"<h3 style='margin:4px 0'>{self.title}</h3>"),
            widgets.HBox([controls, self.table]),
            self.status,
            self.load_figure,
            widgets.HTML("<b>Stiffness as the balls roll through one pitch</b> (tangent "
                         "stiffness at the equilibrium; it repeats at every ball pass)"),
            self.stiffness_figure,
            widgets.HTML("<b>Varying compliance against clearance</b> (the ring's motion "
                         "along the load over one pitch; the diamond is the current "
                         "clearance)"),
            self.sweep_info,
            widgets.HBox([self.compliance_figure, self.explanation]),
        ])

    # --- model from the controls -------------------------------------------------------------
    def _inputs(self):
        b = replace(self.base, clearance=float(self.clearance.value) * 1e-6)
        return (b, float(self.radial.value), float(self.axial.value),
                math.radians(self.load_angle.value), math.radians(self.cage_angle.value))

    def _compute(self) -> dict:
        """Everything the plots need; raises (ValueError) before anything is drawn."""
        b, fr, fa, theta, psi_c = self._inputs()
        ld = load_distribution(b, fr, axial_load=fa, load_angle=theta, cage_angle=psi_c)
        # the stiffness over a pitch for the load along the reference direction, turned to
        # the chosen one: a change of load direction needs no new equilibria
        bs_ref = self._stiffness.get_or((b, fr, fa), lambda: bearing_stiffness(
            b, fr, axial_load=fa, load_angle=REFERENCE_LOAD_ANGLE, n_angles=N_STIFFNESS_ANGLES))
        bs = bs_ref.rotated(theta - REFERENCE_LOAD_ANGLE)
        ptp = self._ptp.get_or((b, fr, fa), lambda: self._peak_to_peak(b, fr, fa))
        # the curve depends on the bearing and the load, not on the clearance chosen, the
        # load direction or the cage angle; its equilibria are solved together (about 20 ms,
        # so it follows a load drag at once)
        key = self._sweep_key(b, fr, fa)
        sweep = self._sweeps.get_or(key, lambda: clearance_sweep(
            b, fr, self.curve_clearances(), axial_load=fa, load_angle=REFERENCE_LOAD_ANGLE,
            n_offsets=N_OFFSETS))
        return dict(b=b, ld=ld, bs=bs, ptp=ptp, sweep=sweep, key=key)

    @staticmethod
    def curve_clearances() -> np.ndarray:
        """The clearances of the varying-compliance curve: the slider's range.

        Returns
        -------
        ndarray
            Diametral clearances, m, from −20 to 80 µm every 2.5 µm.
        """
        lo, hi = CLEARANCE_RANGE_UM
        return np.arange(lo, hi + 0.5 * CLEARANCE_STEP_UM, CLEARANCE_STEP_UM) * 1e-6

    @staticmethod
    def _peak_to_peak(b: BallBearing, fr: float, fa: float) -> tuple[float, int, int]:
        """(peak-to-peak along the load (m), fewest and most loaded balls) at ``b``'s own
        clearance: one point of the curve."""
        point = clearance_sweep(b, fr, [b.clearance], axial_load=fa,
                                load_angle=REFERENCE_LOAD_ANGLE, n_offsets=N_OFFSETS)
        return float(point.peak_to_peak[0]), int(point.n_loaded[0, 0]), int(point.n_loaded[0, 1])

    @staticmethod
    def _sweep_key(b: BallBearing, fr: float, fa: float):
        return (replace(b, clearance=0.0), fr, fa)

    # --- callbacks -----------------------------------------------------------------------------
    def _on_choice(self, change):
        self._guarded(self._load_catalogue, change["new"])

    def _load_catalogue(self, name: str):
        b = bearing(name)
        with self.quiet():
            self.clearance.value = min(max(b.clearance * 1e6, self.clearance.min),
                                       self.clearance.max)
        self.base = b
        self._redraw()

    def _on_change(self, change):
        if self.is_quiet:
            return
        self._guarded(self._redraw)

    def _redraw(self):
        state = self._compute()
        ld, sweep = state["ld"], state["sweep"]
        with self.load_figure.batch_update():
            load_distribution_figure(ld, fig=self.load_figure)
        with self.stiffness_figure.batch_update():
            stiffness_figure(state["bs"], ld, fig=self.stiffness_figure)
        with self.compliance_figure.batch_update():
            varying_compliance_figure(sweep.clearances, sweep.peak_to_peak,
                                      labels=[self.base.name or "bearing"],
                                      n_loaded=sweep.n_loaded,
                                      current=(state["b"].clearance, state["ptp"][0]),
                                      fig=self.compliance_figure)
        self.state = state
        self._render_text(state)
        if self.last_error is not None:
            self._show_info("")

    # --- text ----------------------------------------------------------------------------------
    def _render_text(self, state):
        b, ld, bs = state["b"], state["ld"], state["bs"]
        fr, fa = float(np.hypot(*ld.load[:2])), float(ld.load[2])
        k = zero_round_off(ld.stiffness[:2, :2] * 1e-6)
        mean = zero_round_off(bs.mean_radial * 1e-6)
        kyy = bs.radial_vs_angle[:, 1, 1] * 1e-6
        i_max = int(np.argmax(ld.loads))
        eps = ld.load_distribution_factor
        stribeck = f"{ld.stribeck_number:.3f}" if fr > 0 else "–"
        direction = math.degrees(math.atan2(ld.displacement[1], ld.displacement[0]))
        ptp, n_min, n_max = state["ptp"]
        rows = [
            ["balls loaded", f"{ld.n_loaded} of {b.n_balls} (over a pitch: {n_min}–{n_max})"],
            ["largest ball load Q<sub>max</sub>",
             f"{ld.max_ball_load:.4g} N (ball {i_max}, α = "
             f"{math.degrees(ld.contact_angles[i_max]):.2f}°)"],
            ["Stribeck number Z·Q<sub>max</sub>/F<sub>r</sub>",
             f"{stribeck} (4.37 for many balls and P<sub>d</sub> = 0; ≈ 5 is the design value)"],
            ["load-distribution factor ε = ½(1 − P<sub>d</sub>/2δ<sub>r</sub>)",
             (f"{eps:.4g}" if math.isfinite(eps) else "–")
             + (" (radial theory: ignores F<sub>a</sub>)" if fa > 0 else "")],
            ["load zone ±ψ<sub>l</sub>", f"±{math.degrees(ld.load_zone_half_angle):.1f}°"],
            ["ring displacement δ<sub>r</sub>",
             f"{ld.radial_displacement * 1e6:.3f} µm towards {direction:.1f}° "
             f"(δ<sub>z</sub> = {ld.displacement[2] * 1e6:.3f} µm)"],
            ["k<sub>xx</sub>, k<sub>yy</sub>, k<sub>xy</sub> here",
             f"{k[0, 0]:.4g}, {k[1, 1]:.4g}, {k[0, 1]:.3g} N/µm"],
            ["mean over a pitch", f"{mean[0, 0]:.4g}, {mean[1, 1]:.4g}, {mean[0, 1]:.3g} N/µm"],
            ["k<sub>yy</sub> variation over a pitch",
             f"{kyy.min():.4g} … {kyy.max():.4g} N/µm ({100 * bs.variation:.2f} % p-p)"],
            ["varying compliance (p-p along the load)", f"{ptp * 1e6:.4f} µm"],
        ]
        self.table.value = table_html(["", ""], rows, f"Bearing {b.label()}, "
                                      f"P<sub>d</sub> = {b.clearance * 1e6:.1f} µm")
        sweep = state["sweep"]
        note = (f"curve for F<sub>r</sub> = {sweep.radial_load:.0f} N, F<sub>a</sub> = "
                f"{sweep.axial_load:.0f} N")
        self.sweep_info.value = f"<small>{note}</small>"
