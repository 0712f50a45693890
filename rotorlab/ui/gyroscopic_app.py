"""The gyroscopic app: an overhung disc rotor whose forward and backward whirl split with
speed; Campbell diagram, critical speeds, the whirling mode shape and the closed form of a
disc on a massless cantilever beside the finite-element model."""

from __future__ import annotations

import math
import re
import time
from dataclasses import replace

import ipywidgets as widgets
import numpy as np

from .._blas import single_threaded_blas
from ..examples import overhung_disc, overhung_rotor
from ..linear import campbell, modal
from ..plotting.rotor import campbell_figure, mode_shape_2d_figure, mode_shape_figure
from ..rotor import Disc, Joint, Rotor, ShaftSection
from ..units import rpm, to_rpm
from ._base import App
from ._controls import build_panel, control, int_slider, log_slider, slider, table_html
from ._figure import FigureWidget

N_SPEEDS = 80
N_MODES = 6
#: density of the (nearly) massless shaft of the closed form's idealisation in FE, kg/m³
LIGHT_DENSITY = 1e-3


def cantilever_fe(overhang: float, disc: Disc, shaft: ShaftSection) -> Rotor:
    """The closed form's idealisation as a finite-element model.

    One Euler–Bernoulli element (no shear) of ``shaft``'s section and modulus, ``overhang``
    long, without rotary inertia and (nearly) without mass (density 1e-3 kg/m³), clamped at
    node 0 (a cylindrical joint), ``disc`` at node 1.

    Parameters
    ----------
    overhang : float
        Length of the cantilever, m, in [1e-6, 100] (checked by
        :class:`~rotorlab.rotor.ShaftSection`).
    disc : Disc
        The overhung disc: its mass (kg) and polar and diametral inertias (kg·m²) are put
        at node 1 (its own node is not used).
    shaft : ShaftSection
        The shaft section whose outer diameter (m) and material (its modulus; the density
        is replaced) the element takes; the element is solid (an inner diameter is not
        carried over).

    Returns
    -------
    Rotor
        Two nodes, one element, clamped at node 0, the disc at node 1.
    """
    light = replace(shaft.material, density=LIGHT_DENSITY, name="massless shaft")
    d = Disc(1, disc.mass, disc.polar_inertia, disc.diametral_inertia)
    return Rotor([ShaftSection(overhang, shaft.outer_diameter, material=light)], [d],
                 [Joint("cylindrical", 0)], shear=False, rotary_inertia=False)


def parse_orders(text: str) -> tuple[float, ...]:
    """The excitation orders typed in the app's text box: "1, 2, 0.5" -> (1.0, 2.0, 0.5).

    Parameters
    ----------
    text : str
        Orders separated by commas, semicolons or white space; each a number, finite and
        > 0, cycles/rev, optionally with a "×" or "x" (e.g. "2×"). At least one.

    Returns
    -------
    tuple of float
        The orders, cycles/rev, in the order given, repeats dropped.

    Raises
    ------
    ValueError
        If ``text`` holds no order, or an entry is not a number or not finite and > 0; the
        message names the bad entry.
    """
    items = [t for t in re.split(r"[,;\s]+", text.strip()) if t]
    if not items:
        raise ValueError("excitation orders: give at least one order, e.g. '1' or '1, 2'")
    orders = []
    for item in items:
        try:
            value = float(item.replace("×", "").replace("x", ""))
        except ValueError:
            raise ValueError(f"excitation orders: {item!r} is not a number; "
                             "write orders like '1, 2, 0.5'") from None
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"excitation orders: {item!r} must be a number > 0")
        orders.append(value)
    return tuple(dict.fromkeys(orders))


def _lowest(freqs_hz, whirls, label):
    vals = [f for f, w in zip(freqs_hz, whirls, strict=True) if w == label]
    return min(vals) if vals else math.nan


def _fmt_hz(value: float) -> str:
    return "–" if not math.isfinite(value) else f"{value:.2f}"


class GyroscopicApp(App):
    """Gyroscopic effects: forward and backward whirl of an overhung rotor.

    An overhung disc on a Ø30 mm shaft between two bearings: set the overhang, the disc
    (thin disc to long drum: Iₚ/I_d), the bearing stiffness and the speed range; see the
    Campbell diagram with forward and backward whirl coloured, the chosen excitation orders
    and the critical speeds, the whirl of a chosen mode at a chosen speed, and the closed
    form of a disc on a massless cantilever beside the finite-element model. A rotor change
    redraws the mode shapes first (one modal solution), then the Campbell diagram (80
    speeds). The arguments are the sliders' initial values (clipped into their ranges).

    Parameters
    ----------
    overhang_mm : float, optional
        Initial overhang L, mm; default 150.
    disc_diameter_mm : float, optional
        Initial disc diameter D, mm; default 250.
    disc_width_mm : float, optional
        Initial disc width w, mm; default 20.
    bearing_stiffness : float, optional
        Initial stiffness k of each (isotropic) bearing, N/m; default 1e8.
    max_rpm : float, optional
        Initial top speed of the Campbell diagram, rpm; default 25 000.

    Attributes
    ----------
    widget : ipywidgets.VBox
        The app: title, controls beside the disc and critical-speed notes, status line,
        Campbell diagram, comparison table, mode shapes.
    overhang : ipywidgets.FloatSlider
        Overhang L of the disc beyond the outboard bearing, mm, 25 to 400.
    disc_diameter : ipywidgets.FloatSlider
        Disc diameter D, mm, 40 to 500.
    disc_width : ipywidgets.FloatSlider
        Disc width w, mm, 2 to 400.
    stiffness : ipywidgets.FloatLogSlider
        Stiffness k of each bearing, N/m, 1e5 to 1e10.
    max_rpm : ipywidgets.FloatSlider
        Top speed of the Campbell diagram, rpm, 1000 to 60 000.
    orders : ipywidgets.Text
        Excitation orders (× speed), e.g. "1, 2", each a number > 0.
    mode_rpm : ipywidgets.FloatSlider
        Speed of the mode shape, rpm, 0 to ``max_rpm``.
    mode : ipywidgets.IntSlider
        The mode shown, 1 (the lowest) to 6.
    rotor : Rotor
        The rotor of the controls.
    orders_used : tuple of float
        The orders parsed from ``orders``.
    result : CampbellResult
        The Campbell diagram (80 speeds, 6 modes) with its critical speeds.
    campbell_seconds : float
        Time its computation took, s.
    modal_result : ModalResult
        The modes at ``mode_rpm``.
    comparison : dict
        The lowest (forward, backward) whirl frequencies at ``mode_rpm``, Hz, of the
        "closed" form, the "cantilever" FE of its idealisation, the rotor on "rigid"
        bearings and the "fe" model.
    campbell_figure : FigureWidget
        The Campbell diagram with the orders, the closed form and the selected mode.
    mode_figure, mode_2d_figure : FigureWidget
        The selected mode's shape in 3-D and in two planes.
    disc_info : ipywidgets.HTML
        The disc's mass, inertias and Iₚ/I_d, and what that ratio means.
    criticals_table : ipywidgets.HTML
        The critical speeds (crossings of the branches with the orders).
    comparison_table : ipywidgets.HTML
        ``comparison`` as a table, FE against the closed form.
    status : ipywidgets.HTML
        The status line; ``last_error`` holds the failure shown, or None (:class:`App`).
    """

    title = "Gyroscopic effects: forward and backward whirl of an overhung rotor"

    def __init__(self, overhang_mm: float = 150.0, disc_diameter_mm: float = 250.0,
                 disc_width_mm: float = 20.0, bearing_stiffness: float = 1e8,
                 max_rpm: float = 25000.0):
        super().__init__()
        rotor, mode = "_on_rotor", "_on_mode"
        controls = build_panel(self, [
            "<b>Rotor</b>",
            control("overhang", slider, "overhang L (mm)", overhang_mm, 25.0, 400.0, 5.0, ".0f",
                    on=rotor),
            control("disc_diameter", slider, "disc diameter D (mm)", disc_diameter_mm, 40.0,
                    500.0, 5.0, ".0f", on=rotor),
            control("disc_width", slider, "disc width w (mm)", disc_width_mm, 2.0, 400.0, 1.0,
                    ".0f", on=rotor),
            control("stiffness", log_slider, "bearing stiffness k (N/m)", bearing_stiffness,
                    5.0, 10.0, 0.05, ".3g", on=rotor),
            "<b>Campbell diagram</b>",
            control("max_rpm", slider, "maximum speed (rpm)", max_rpm, 1000.0, 60000.0, 500.0,
                    ".0f", on=rotor),
            control("orders", widgets.Text, value="1, 2",
                    description="excitation orders (× speed)", continuous_update=False,
                    style={"description_width": "15em"}, layout=widgets.Layout(width="30em"),
                    on=rotor),
            "<b>Mode shape</b>",
            control("mode_rpm", slider, "mode-shape speed (rpm)", min(10000.0, max_rpm), 0.0,
                    max_rpm, 100.0, ".0f", on=mode),
            control("mode", int_slider, "mode (1 = lowest)", 1, 1, N_MODES, on=mode),
        ], layout=widgets.Layout(flex="0 0 auto", width="31em"))
        self.disc_info = widgets.HTML()
        self.criticals_table = widgets.HTML()
        self.comparison_table = widgets.HTML()

        self._cache: dict = {}
        with single_threaded_blas():
            self._compute_rotor()
            self._compute_mode()
        self.campbell_figure = FigureWidget(self._campbell_fig())
        self.mode_figure = FigureWidget(mode_shape_figure(self.modal_result,
                                                             self._mode_index()))
        self.mode_2d_figure = FigureWidget(mode_shape_2d_figure(self.modal_result,
                                                                   self._mode_index()))
        self._render_text()
        info = widgets.VBox([self.disc_info, self.criticals_table],
                            layout=widgets.Layout(flex="1 1 auto", min_width="20em"))
        self.widget = widgets.VBox([
            widgets.HTML(f"<h3 style='margin:4px 0'>{self.title}</h3>"),
            widgets.HBox([controls, info]),
            self.status,
            self.campbell_figure,
            self.comparison_table,
            self.mode_figure,
            self.mode_2d_figure,
        ])

    # --- computation ---------------------------------------------------------------------
    def _geometry(self):
        return (self.overhang.value * 1e-3, self.disc_diameter.value * 1e-3,
                self.disc_width.value * 1e-3)

    def _speeds(self) -> np.ndarray:
        return np.linspace(0.0, rpm(self.max_rpm.value), N_SPEEDS)

    def _compute_rotor(self):
        """Everything that depends on the rotor and the speed range; raises on bad input
        before anything is stored, so the last valid state stays."""
        self._set_rotor(*self._new_rotor())
        self._compute_campbell()

    def _new_rotor(self):
        """(rotor, orders, cache) for the controls, validated; nothing is stored."""
        orders = parse_orders(self.orders.value)
        overhang, diameter, width = self._geometry()
        rotor = overhung_rotor(None, float(self.stiffness.value), 0.0, diameter, width,
                               overhang)
        key = (overhang, diameter, width)
        cache = self._cache
        if cache.get("key") != key:  # what does not depend on the bearings
            shaft = rotor.shaft[-1]  # the overhang's section
            cache = dict(key=key,
                         closed_form=overhung_disc(overhang, shaft.outer_diameter, diameter,
                                                   width),
                         cantilever=cantilever_fe(overhang, rotor.discs[0], shaft),
                         rigid=overhung_rotor(None, disc_diameter=diameter,
                                              disc_width=width, overhang=overhang,
                                              rigid_bearings=True))
        return rotor, orders, cache

    def _set_rotor(self, rotor, orders, cache):
        self._cache, self.rotor, self.orders_used = cache, rotor, orders

    def _compute_campbell(self):
        """The Campbell diagram of the stored rotor, with the closed form beside it."""
        speeds = self._speeds()
        t0 = time.perf_counter()
        result = campbell(self.rotor, speeds, N_MODES, orders=self.orders_used)
        elapsed = time.perf_counter() - t0
        cache = self._cache
        if cache.get("reference_speeds") is None or not np.array_equal(
                cache["reference_speeds"], speeds):
            forward_hz, backward_hz = cache["closed_form"].frequencies_hz(speeds)
            cache["reference"] = dict(name="closed form (cantilever)",
                                      forward_hz=forward_hz, backward_hz=backward_hz)
            cache["reference_speeds"] = speeds
        self.result = result
        self.campbell_seconds = elapsed

    def _mode_index(self) -> int:
        return min(self.mode.value - 1, self.modal_result.n_modes - 1)

    def _compute_mode(self):
        speed = rpm(self.mode_rpm.value)
        self.modal_result = modal(self.rotor, speed, N_MODES)
        # the first forward/backward pair of four models at this speed (Hz)
        fw, bw = self._cache["closed_form"].frequencies_hz(speed)
        rows = {"closed": (float(fw[0, 0]), float(bw[0, 0]))}
        for name, rotor, n in (("cantilever", self._cache["cantilever"], None),
                               ("rigid", self._cache["rigid"], N_MODES)):
            m = modal(rotor, speed, n)
            rows[name] = (_lowest(m.frequencies_hz, m.whirl, "forward"),
                          _lowest(m.frequencies_hz, m.whirl, "backward"))
        m = self.modal_result
        rows["fe"] = (_lowest(m.frequencies_hz, m.whirl, "forward"),
                      _lowest(m.frequencies_hz, m.whirl, "backward"))
        self.comparison = rows

    # --- figures -------------------------------------------------------------------------
    def _selected(self):
        i = self._mode_index()
        m = self.modal_result
        return (m.speed, float(m.frequencies_hz[i]), f"mode {i + 1} ({m.whirl[i]})")

    def _campbell_fig(self, fig=None):
        return campbell_figure(self.result, orders=self.orders_used,
                               reference=self._cache["reference"], selected=self._selected(),
                               fig=fig)

    # --- callbacks -----------------------------------------------------------------------
    def _on_rotor(self, change):
        if self.is_quiet:
            return
        self._guarded(self._update_rotor)

    def _on_mode(self, change):
        if self.is_quiet:
            return
        self._guarded(self._update_mode)

    def _update_rotor(self):
        # The mode shapes first: they need one modal solution (the Campbell diagram ~80), so
        # they redraw while the kernel computes the diagram, and a slider step shows at
        # once. The rotor is validated before anything is stored or drawn.
        with single_threaded_blas():
            self._set_rotor(*self._new_rotor())
            with self.quiet():  # the mode-shape speed follows the speed range
                self.mode_rpm.max = self.max_rpm.value
            self._compute_mode()
        self._draw_mode()
        with single_threaded_blas():
            self._compute_campbell()
        with self.campbell_figure.batch_update():
            self._campbell_fig(fig=self.campbell_figure)
        self._render_text()

    def _update_mode(self):
        with single_threaded_blas():
            self._compute_mode()
        s, f, label = self._selected()
        with self.campbell_figure.batch_update():  # trace 7 is the selected point
            self.campbell_figure.data[7].update(x=[to_rpm(s)], y=[f], hovertext=[label],
                                                showlegend=True)
        self._draw_mode()
        self._render_text()

    def _draw_mode(self):
        # the 2-D view first: the browser redraws it in half the time of the 3-D one
        i = self._mode_index()
        with self.mode_2d_figure.batch_update():
            mode_shape_2d_figure(self.modal_result, i, fig=self.mode_2d_figure)
        with self.mode_figure.batch_update():
            mode_shape_figure(self.modal_result, i, fig=self.mode_figure)

    # --- text ----------------------------------------------------------------------------
    def _render_text(self):
        disc = self.rotor.discs[0]
        ratio = disc.inertia_ratio
        _, diameter, width = self._geometry()
        ratio_html = "I<sub>p</sub>/I<sub>d</sub>"
        if ratio > 1.0:
            kind = (f"disc-like ({ratio_html} > 1, w < 0.866 D = {0.866 * diameter * 1e3:.0f} "
                    "mm): the gyroscopic moment stiffens forward whirl faster than the speed "
                    "grows, so the conical forward mode stays above 1× (in the closed form it "
                    "never meets it)")
        else:
            kind = (f"drum-like ({ratio_html} ≤ 1, w ≥ 0.866 D): forward whirl stiffens more "
                    "slowly than the speed grows, so the conical forward mode can meet 1× as "
                    "well: a second forward critical speed")
        self.disc_info.value = (
            f"<p style='margin:4px 0'><b>Disc</b> Ø{diameter * 1e3:.0f} × {width * 1e3:.0f} mm, "
            f"steel: m = {disc.mass:.3g} kg, I<sub>p</sub> = {disc.polar_inertia:.3g} kg·m², "
            f"I<sub>d</sub> = {disc.diametral_inertia:.3g} kg·m², "
            f"<b>I<sub>p</sub>/I<sub>d</sub> = {ratio:.3f}</b>: {kind}.</p>"
            f"<p style='margin:4px 0'>Undamped rotor, isotropic bearings of "
            f"{self.stiffness.value:.3g} N/m at 50 and 350 mm; {self.rotor.n_elements} "
            f"Timoshenko elements.</p>")
        crit = sorted((c for c in self.result.critical_speeds), key=lambda c: (c.order, c.speed))
        rows = [[f"{c.order:g}×", f"{c.rpm:.0f}", f"{c.frequency_hz:.2f}", c.whirl,
                 str(c.branch + 1)] for c in crit]
        if not rows:
            rows = [["–", "none below the maximum speed", "", "", ""]]
        self.criticals_table.value = table_html(
            ["order", "speed (rpm)", "frequency (Hz)", "whirl", "mode"], rows,
            "Critical speeds (crossings of the branches with the orders)") + (
            "<p style='margin:4px 0;font-size:90%'>An unbalance (1×) excites forward whirl "
            "only in this isotropic rotor; backward crossings need an asymmetric excitation "
            "or anisotropic supports.</p>")
        c = self.comparison
        s = self.mode_rpm.value
        labels = (("closed", "closed form: disc on a massless cantilever of length = overhang, "
                             "clamped at the bearing (Euler–Bernoulli)"),
                  ("cantilever", "FE of the same idealisation (1 element, massless shaft, "
                                 "no shear, no rotary inertia)"),
                  ("rigid", "FE of this rotor on rigid bearings (pinned: tilts free)"),
                  ("fe", "FE of this rotor on its bearings"))
        rows = [[text, _fmt_hz(c[k][0]), _fmt_hz(c[k][1]), _fmt_hz(c[k][0] - c[k][1])]
                for k, text in labels]
        self.comparison_table.value = table_html(
            ["model", "forward 1 (Hz)", "backward 1 (Hz)", "split (Hz)"], rows,
            f"Lowest forward and backward whirl at {s:.0f} rpm: FE against the closed form") + (
            "<p style='margin:4px 0;font-size:90%'>The closed form (dotted on the diagram) "
            "assumes what rows 1 and 2 share: no shaft mass, a root that can neither move "
            "nor tilt. The FE check in row 2 reproduces it; the real rotor is softer because "
            "the shaft tilts at the outboard bearing (the span between the bearings bends), "
            "the bearings yield, and the shaft has mass.</p>")
        self._show_info(f"Campbell diagram: {N_SPEEDS} speeds × {N_MODES} modes in "
                        f"{self.campbell_seconds * 1e3:.0f} ms.")
