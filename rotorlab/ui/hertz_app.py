"""The Hertz-contact app: one ball between the inner and outer race of a bearing."""

from __future__ import annotations

import math
from dataclasses import replace

import ipywidgets as widgets

from ..bearing import BallBearing, bearing, catalogue, hertz_contact, series_stiffness
from ..materials import Material
from ..plotting import hertz_figure
from ..units import N_PER_M15_TO_N_PER_MM15
from ._base import App
from ._controls import (
    build_panel,
    control,
    dropdown,
    int_slider,
    log_slider,
    slider,
    table_html,
    toggle,
)
from ._figure import FigureWidget

_CUSTOM = "custom (edited)"


class HertzContactApp(App):
    """Hertz contact of one ball between the inner and the outer race of a bearing.

    Pick a catalogue bearing or edit one and a ball load; see both contact ellipses to
    scale, the pressure, K for the inner and outer contact and for the ball in series, the
    load–deflection curve, and the exact solution beside the Brewe–Hamrock fits. Moving a
    geometry or material control turns the choice into "custom (edited)"; clearance does not
    enter Hertz contact, so the edited bearing is built with zero clearance. An impossible
    geometry is explained in the status line and the plots keep the last valid bearing.

    Parameters
    ----------
    name : str, optional
        Catalogue bearing to start from (:func:`rotorlab.bearing.catalogue`); default "6206".
    load : float, optional
        Initial ball load W, N; default 500 (the slider spans 1 N to 100 kN and clips it).

    Raises
    ------
    TypeError, ValueError
        If ``name`` is not a catalogue bearing (:func:`rotorlab.bearing.bearing`).

    Attributes
    ----------
    widget : ipywidgets.VBox
        The app: title, controls beside the table, status line, figure.
    choice : ipywidgets.Dropdown
        The catalogue bearing, or "custom (edited)"; choosing one loads its geometry.
    n_balls : ipywidgets.IntSlider
        Number of balls Z, 3 to 40.
    ball_diameter : ipywidgets.FloatSlider
        Ball diameter D, mm, 1 to 50.
    pitch_diameter : ipywidgets.FloatSlider
        Pitch diameter dₘ, mm, 5 to 300.
    inner_conformity, outer_conformity : ipywidgets.FloatSlider
        Groove conformity fᵢ = rᵢ/D and fₒ = rₒ/D, 0.501 to 0.600.
    contact_angle : ipywidgets.FloatSlider
        Contact angle α, °, 0 to 45.
    youngs : ipywidgets.FloatSlider
        Young's modulus E of the balls and rings, GPa, 50 to 450.
    poisson : ipywidgets.FloatSlider
        Poisson ratio ν, 0 to 0.49.
    load : ipywidgets.FloatLogSlider
        Ball load W, N, 1 to 1e5 (logarithmic).
    method : ipywidgets.ToggleButtons
        What the plots use: the "exact" solution or the "brewe-hamrock" fits.
    bearing : BallBearing
        The bearing shown.
    figure : FigureWidget
        Contact ellipses, pressure and load–deflection curve
        (:func:`rotorlab.plotting.hertz_figure`).
    table : ipywidgets.HTML
        Per contact: Rᵧ/Rₓ, k, ℱ, ℰ and K exact against Brewe–Hamrock, a × b, p₀ and δ at W;
        and K of the ball in series.
    status : ipywidgets.HTML
        The status line; ``last_error`` holds the failure shown, or None (:class:`App`).
    """

    title = "Hertz contact in a ball bearing"

    def __init__(self, name: str = "6206", load: float = 500.0):
        super().__init__()
        start = bearing(name)
        geometry = "_on_geometry"
        self.table = widgets.HTML()
        controls = build_panel(self, [
            control("choice", dropdown, "bearing", catalogue() + [_CUSTOM], name,
                    on="_on_choice"),
            control("n_balls", int_slider, "number of balls Z", start.n_balls, 3, 40,
                    on=geometry),
            control("ball_diameter", slider, "ball diameter D (mm)", start.ball_diameter * 1e3,
                    1.0, 50.0, 0.01, ".2f", on=geometry),
            control("pitch_diameter", slider, "pitch diameter dₘ (mm)",
                    start.pitch_diameter * 1e3, 5.0, 300.0, 0.1, ".1f", on=geometry),
            control("inner_conformity", slider, "inner conformity fᵢ = rᵢ/D",
                    start.inner_conformity, 0.501, 0.600, 0.001, ".3f", on=geometry),
            control("outer_conformity", slider, "outer conformity fₒ = rₒ/D",
                    start.outer_conformity, 0.501, 0.600, 0.001, ".3f", on=geometry),
            control("contact_angle", slider, "contact angle α (°)",
                    math.degrees(start.contact_angle), 0.0, 45.0, 0.5, ".1f", on=geometry),
            control("youngs", slider, "Young's modulus E (GPa)",
                    start.material.youngs_modulus * 1e-9, 50.0, 450.0, 1.0, ".0f", on=geometry),
            control("poisson", slider, "Poisson ratio ν", start.material.poisson_ratio, 0.0,
                    0.49, 0.01, ".2f", on=geometry),
            control("load", log_slider, "ball load W (N)", load, 0.0, 5.0, 0.01, ".4g",
                    on="_on_change"),
            control("method", toggle, "plots use",
                    [("exact", "exact"), ("Brewe–Hamrock", "brewe-hamrock")], "exact",
                    on="_on_change"),
        ])
        self.bearing: BallBearing = start
        inner, outer = self._contacts(start)
        self.figure = FigureWidget(hertz_figure(inner, outer, load))
        self._render_table(inner, outer, load)
        self.widget = widgets.VBox([
            widgets.HTML(f"<h3 style='margin:4px 0'>{self.title}</h3>"),
            widgets.HBox([controls, self.table]),
            self.status,
            self.figure,
        ])
        self._show_info("Clearance does not enter Hertz contact; the edited bearing is built "
                        "with zero clearance.")

    # --- model from the controls ---------------------------------------------------------
    def _bearing_from_controls(self) -> BallBearing:
        d = self.ball_diameter.value * 1e-3
        material = Material(youngs_modulus=self.youngs.value * 1e9,
                            poisson_ratio=self.poisson.value,
                            density=self.bearing.material.density)
        return BallBearing(
            n_balls=self.n_balls.value, ball_diameter=d,
            pitch_diameter=self.pitch_diameter.value * 1e-3,
            inner_groove_radius=self.inner_conformity.value * d,
            outer_groove_radius=self.outer_conformity.value * d,
            clearance=0.0, contact_angle=math.radians(self.contact_angle.value),
            material=material, name=_CUSTOM,
        )

    def _same_geometry(self, b: BallBearing) -> bool:
        """True if ``b`` differs from the current bearing only by slider rounding."""
        a = self.bearing
        pairs = [(a.n_balls, b.n_balls), (a.ball_diameter, b.ball_diameter),
                 (a.pitch_diameter, b.pitch_diameter), (a.inner_conformity, b.inner_conformity),
                 (a.outer_conformity, b.outer_conformity),
                 (math.degrees(a.contact_angle), math.degrees(b.contact_angle)),
                 (a.material.youngs_modulus, b.material.youngs_modulus),
                 (a.material.poisson_ratio, b.material.poisson_ratio)]
        # half a slider step of the finest control (0.001 in conformity, 0.01 mm in D)
        return all(math.isclose(x, y, rel_tol=5e-4, abs_tol=1e-12) for x, y in pairs)

    def _contacts(self, b: BallBearing):
        method = getattr(self, "method", None)
        m = method.value if method is not None else "exact"
        return hertz_contact(b, "inner", m), hertz_contact(b, "outer", m)

    # --- callbacks -----------------------------------------------------------------------
    def _on_choice(self, change):
        if change["new"] == _CUSTOM or self.is_quiet:
            return
        self._guarded(self._load_catalogue, change["new"])

    def _load_catalogue(self, name: str):
        b = bearing(name)
        with self.quiet():
            self.n_balls.value = b.n_balls
            self.ball_diameter.value = b.ball_diameter * 1e3
            self.pitch_diameter.value = b.pitch_diameter * 1e3
            self.inner_conformity.value = b.inner_conformity
            self.outer_conformity.value = b.outer_conformity
            self.contact_angle.value = math.degrees(b.contact_angle)
            self.youngs.value = b.material.youngs_modulus * 1e-9
            self.poisson.value = b.material.poisson_ratio
        self._set_bearing(replace(b, clearance=0.0))

    def _on_geometry(self, change):
        if self.is_quiet:
            return
        self._guarded(self._edit)

    def _edit(self):
        b = self._bearing_from_controls()  # raises with a clear message if it cannot exist
        if self._same_geometry(b):
            # the browser echoes slider values rounded to their step on first render: that
            # is no edit, and must not turn the catalogue bearing into "custom". But a
            # control back on its last valid value after an impossible one (26 balls, then
            # 9 again) ends that error: the bearing shown is valid again
            if self.last_error is not None:
                self._redraw()
            return
        with self.quiet():
            self.choice.value = _CUSTOM
        self._set_bearing(b)

    def _on_change(self, change):
        self._guarded(self._redraw)

    def _set_bearing(self, b: BallBearing):
        self.bearing = b
        self._redraw()

    def _redraw(self):
        inner, outer = self._contacts(self.bearing)
        load = float(self.load.value)
        with self.figure.batch_update():
            hertz_figure(inner, outer, load, fig=self.figure)
        self._render_table(inner, outer, load)
        if self.last_error is not None:
            self._show_info("")

    def _render_table(self, inner, outer, load):
        to_mm15 = N_PER_M15_TO_N_PER_MM15
        k_ball = series_stiffness(inner.stiffness, outer.stiffness)
        li, lo = inner.under_load(load), outer.under_load(load)
        rows = []
        for label, c, lc in (("inner", inner, li), ("outer", outer, lo)):
            ke, fe, ee = c.exact
            ka, fa, ea = c.approximate
            rows.append([
                label, f"{c.curvature_ratio:.2f}", f"{ke:.4f} / {ka:.4f}",
                f"{fe:.4f} / {fa:.4f}", f"{ee:.4f} / {ea:.4f}",
                f"{c.stiffness_exact * to_mm15:.4g} / {c.stiffness_approximate * to_mm15:.4g}",
                f"{100 * (c.stiffness_approximate / c.stiffness_exact - 1):+.2f} %",
                f"{lc.semi_major * 1e3:.3f} × {lc.semi_minor * 1e3:.3f}",
                f"{lc.max_pressure * 1e-9:.3f}", f"{lc.deflection * 1e6:.2f}",
            ])
        header = ["contact", "Rᵧ/Rₓ", "k exact / B–H", "ℱ exact / B–H", "ℰ exact / B–H",
                  "K (N/mm^1.5) exact / B–H", "B–H error in K", "a × b (mm)", "p₀ (GPa)",
                  "δ (µm)"]
        ball = (f"<p style='margin:4px 0'>Ball between both races (contacts in series): "
                f"K = <b>{k_ball * to_mm15:.4g} N/mm<sup>1.5</sup></b> "
                f"({k_ball:.4g} N/m<sup>1.5</sup>); approach at W = {load:.4g} N: "
                f"{(load / k_ball) ** (2 / 3) * 1e6:.2f} µm. Plots use the "
                f"{'exact solution' if inner.method == 'exact' else 'Brewe–Hamrock fits'}.</p>")
        self.table.value = table_html(header, rows, f"Hertz contact, {self.bearing.label()}") + ball
