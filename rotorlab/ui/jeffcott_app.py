"""The Jeffcott-rotor app: a point-mass disc on a light shaft, on rigid or anisotropic
supports; unbalance response against speed, critical speeds, and the animated orbit."""

from __future__ import annotations

import math

import ipywidgets as widgets
import numpy as np

from ..plotting.jeffcott import (
    jeffcott_response_figure,
    orbit_figure,
    orbit_marker,
    phase_lags_deg,
    whirl_text,
)
from ..rotor.jeffcott import JeffcottRotor, shaft_stiffness_at, support_stiffness_at
from ..units import rad_s_to_hz, rpm, to_rpm
from ._base import App
from ._controls import (
    _LAYOUT,
    _STYLE,
    Row,
    build_panel,
    checkbox,
    control,
    log_slider,
    slider,
    table_html,
    toggle,
)
from ._figure import FigureWidget

_N_SPEEDS = 600
_FRAMES = 72  # animation frames per revolution of the shaft (5° each)


class JeffcottApp(App):
    """The Jeffcott rotor: unbalance response, critical speeds and orbits.

    Place a disc (a point mass with an eccentricity e) on a light steel shaft (E = 200 GPa,
    massless) between two bearings, set the damping and the bearing stiffness in x and y
    (or rigid bearings), and see the amplitude, phase and transmitted force against speed
    with the critical speeds, and the orbit at one speed, animated, with its whirl
    direction. The app takes no arguments: it starts from a 10 kg disc at mid-span.

    Attributes
    ----------
    widget : ipywidgets.VBox
        The app: title, controls beside the orbit, status line, table, response figure.
    position : ipywidgets.FloatSlider
        Disc position a/L, fraction of the span, 0 to 1.
    span : ipywidgets.FloatSlider
        Bearing span L, mm, 100 to 2000.
    diameter : ipywidgets.FloatSlider
        Shaft diameter d, mm, 5 to 100.
    mass : ipywidgets.FloatSlider
        Disc mass m, kg, 0 to 100 (0 is refused by the model, in the status line).
    eccentricity : ipywidgets.FloatLogSlider
        Eccentricity e of the disc's mass centre, µm, 1 to 1000.
    damping_ratio : ipywidgets.FloatSlider
        Damping ratio ζ of the rotor on rigid bearings, 0 to 0.3.
    rigid : ipywidgets.Checkbox
        Rigid bearings (k = ∞); disables ``kx`` and ``ky``.
    kx, ky : ipywidgets.FloatLogSlider
        Stiffness of each bearing in x and y, N/m, 1e5 to 1e10.
    speed_range : ipywidgets.FloatRangeSlider
        Speed range of the response, rpm, 0 to 30000 (the upper end above the lower).
    log : ipywidgets.Checkbox
        Log scale for the amplitude and the force.
    unit : ipywidgets.ToggleButtons
        Amplitude in "µm" or in multiples of e ("e").
    orbit_rpm : ipywidgets.FloatSlider
        Speed of the orbit, rpm, 0 to 30000.
    play : ipywidgets.Play
        The orbit's animation frame, 72 per revolution (5° each).
    rotor : JeffcottRotor
        The rotor of the controls.
    speeds : ndarray
        The response's speeds, rad/s: an even grid over the range, refined around each
        critical speed so that a lightly damped peak is drawn at its true height.
    response : FigureWidget
        Amplitude, phase and transmitted force against speed
        (:func:`rotorlab.plotting.jeffcott_response_figure`).
    orbit : FigureWidget
        The orbit at ``orbit_rpm`` with the disc's position
        (:func:`rotorlab.plotting.orbit_figure`).
    table : ipywidgets.HTML
        Stiffnesses, critical speeds, damping ratios, and amplitude, phase lag, force and
        whirl at ``orbit_rpm``, in x and y.
    frame_info : ipywidgets.HTML
        The shaft angle of the frame and the real time per frame.
    status : ipywidgets.HTML
        The status line; ``last_error`` holds the failure shown, or None (:class:`App`).
    """

    title = "The Jeffcott rotor: unbalance response, critical speeds and orbits"

    def __init__(self):
        super().__init__()
        change = "_on_change"
        self.frame_info = widgets.HTML()
        self.table = widgets.HTML()
        controls = build_panel(self, [
            "<b>Rotor</b> (steel shaft, E = 200 GPa, massless; disc as a point mass)",
            control("position", slider, "disc position a/L (fraction of the span)", 0.5, 0.0,
                    1.0, 0.01, ".2f", on=change),
            control("span", slider, "bearing span L (mm)", 500.0, 100.0, 2000.0, 10.0, ".0f",
                    on=change),
            control("diameter", slider, "shaft diameter d (mm)", 30.0, 5.0, 100.0, 0.5, ".1f",
                    on=change),
            control("mass", slider, "disc mass m (kg)", 10.0, 0.0, 100.0, 0.5, ".1f", on=change),
            control("eccentricity", log_slider, "eccentricity e (µm)", 100.0, 0.0, 3.0, 0.02,
                    ".3g", on=change),
            control("damping_ratio", slider, "damping ratio ζ (rigid bearings)", 0.02, 0.0, 0.3,
                    0.005, ".3f", on=change),
            "<b>Bearings</b> (two equal ones, one at each end)",
            control("rigid", checkbox, "rigid bearings (k = ∞)", on=change),
            control("kx", log_slider, "bearing stiffness kₓ, each (N/m)", 5e6, 5.0, 10.0, 0.05,
                    ".3g", on=change),
            control("ky", log_slider, "bearing stiffness kᵧ, each (N/m)", 5e7, 5.0, 10.0, 0.05,
                    ".3g", on=change),
            "<b>Plots</b>",
            control("speed_range", widgets.FloatRangeSlider, value=(0.0, 12000.0), min=0.0,
                    max=30000.0, step=100.0, description="speed range (rpm)",
                    readout_format=".0f", continuous_update=True, style=_STYLE,
                    layout=widgets.Layout(**_LAYOUT), on=change),
            control("log", checkbox, "log scale (amplitude, force)", on=change),
            control("unit", toggle, "amplitude in", [("µm", "µm"), ("multiples of e", "e")],
                    "µm", on=change),
            control("orbit_rpm", slider, "orbit at speed (rpm)", 4900.0, 0.0, 30000.0, 10.0,
                    ".0f", on=change),
            Row(control("play", widgets.Play, value=0, min=0, max=_FRAMES - 1, step=1,
                        interval=50, description="animate the orbit", show_repeat=True,
                        repeat=True, on="_on_frame"), self.frame_info),
        ])
        self.rotor = self._rotor_from_controls()
        self.speeds = self._speeds(self.rotor)
        self.response = FigureWidget(jeffcott_response_figure(
            self.rotor, self.speeds, orbit_speed=rpm(self.orbit_rpm.value)))
        self.orbit = FigureWidget(orbit_figure(self.rotor, rpm(self.orbit_rpm.value)))
        self.orbit.layout.width = 520
        self._render_table()
        self._render_frame_info()
        self._sync_rigid()
        self.widget = widgets.VBox([
            widgets.HTML(f"<h3 style='margin:4px 0'>{self.title}</h3>"),
            widgets.HBox([controls, self.orbit]),
            self.status,
            self.table,
            self.response,
        ])

    # --- model from the controls ---------------------------------------------------------
    def _rotor_from_controls(self) -> JeffcottRotor:
        length = self.span.value * 1e-3
        a = self.position.value * length
        k_shaft = shaft_stiffness_at(a, length, self.diameter.value * 1e-3)
        if self.rigid.value:
            kbx = kby = math.inf
        else:
            kbx = support_stiffness_at(a, length, float(self.kx.value))
            kby = support_stiffness_at(a, length, float(self.ky.value))
        return JeffcottRotor.from_damping_ratio(
            self.mass.value, k_shaft, self.damping_ratio.value,
            eccentricity=self.eccentricity.value * 1e-6,
            support_stiffness_x=kbx, support_stiffness_y=kby)

    def _speeds(self, rotor: JeffcottRotor) -> np.ndarray:
        """An even grid over the speed range (rad/s), refined around each critical speed so a
        lightly damped peak is drawn at its true height."""
        lo, hi = (float(v) for v in self.speed_range.value)
        if not hi > lo:
            raise ValueError(f"speed range {lo:.0f} … {hi:.0f} rpm: the upper end must be above "
                             f"the lower one")
        lo, hi = rpm(lo), rpm(hi)
        parts = [np.linspace(lo, hi, _N_SPEEDS)]
        for c, zeta in zip(rotor.critical_speeds, rotor.damping_ratios(), strict=True):
            if zeta > 0:
                rel = zeta * np.linspace(-6.0, 6.0, 61)
            else:  # undamped: approach the singular critical speed without landing on it
                side = np.geomspace(1e-4, 0.05, 30)
                rel = np.r_[-side[::-1], side]
            parts.append(c * (1.0 + rel))
        w = np.unique(np.concatenate(parts))
        return w[(w >= lo) & (w <= hi)]

    # --- callbacks -----------------------------------------------------------------------
    def _sync_rigid(self):
        self.kx.disabled = self.ky.disabled = bool(self.rigid.value)

    def _on_change(self, change):
        if change["owner"] is self.rigid:
            self._sync_rigid()
        self._guarded(self._redraw)

    def _on_frame(self, change):
        self._guarded(self._draw_marker)

    def _phase(self) -> float:
        return 2.0 * math.pi * self.play.value / _FRAMES

    def _redraw(self):
        rotor = self._rotor_from_controls()  # raises with a clear message if it cannot exist
        speeds = self._speeds(rotor)
        orbit_speed = rpm(self.orbit_rpm.value)
        with self.response.batch_update():
            jeffcott_response_figure(rotor, speeds, log=self.log.value,
                                     amplitude_unit=self.unit.value, orbit_speed=orbit_speed,
                                     fig=self.response)
        with self.orbit.batch_update():
            orbit_figure(rotor, orbit_speed, phase=self._phase(), fig=self.orbit)
        self.rotor, self.speeds = rotor, speeds
        self._render_table()
        self._render_frame_info()
        if self.last_error is not None:
            self._show_info("")

    def _draw_marker(self):
        with self.orbit.batch_update():
            orbit_marker(self.rotor, rpm(self.orbit_rpm.value), self._phase(), self.orbit)
        self._render_frame_info()

    def _render_frame_info(self):
        w = rpm(self.orbit_rpm.value)
        angle = 360.0 * self.play.value / _FRAMES
        dt = (1.0 / _FRAMES) / rad_s_to_hz(w) if w > 0 else math.inf
        real = f"{dt * 1e3:.2f} ms of real time per frame" if math.isfinite(dt) else "at rest"
        self.frame_info.value = f"<small>shaft angle Ωt = {angle:.0f}° ({real})</small>"

    def _render_table(self):
        r = self.rotor
        w = rpm(self.orbit_rpm.value)
        (cx, cy), (zx, zy) = r.critical_speeds, r.damping_ratios()
        x, y = r.response(w)
        fx, fy = r.transmitted_force(w)
        lag_x, lag_y = phase_lags_deg(r, w)
        r_f, r_b = abs(x + 1j * y) / 2.0, abs(x - 1j * y) / 2.0

        def stiff(k):
            return "∞ (rigid)" if math.isinf(k) else f"{k:.4g}"

        rows = [
            ["shaft stiffness at the disc kₛ = 3EIL/(a²b²) (N/m)",
             f"{r.shaft_stiffness:.4g}", f"{r.shaft_stiffness:.4g}"],
            ["both bearings, seen at the disc (N/m)", stiff(r.support_stiffness_x),
             stiff(r.support_stiffness_y)],
            ["effective stiffness k (in series) (N/m)", f"{r.stiffness_x:.4g}",
             f"{r.stiffness_y:.4g}"],
            ["undamped critical speed (rpm / Hz)",
             f"{to_rpm(cx):.0f} / {rad_s_to_hz(cx):.2f}",
             f"{to_rpm(cy):.0f} / {rad_s_to_hz(cy):.2f}"],
            ["damping ratio ζ", f"{zx:.4f}", f"{zy:.4f}"],
            [f"amplitude at {self.orbit_rpm.value:.0f} rpm (µm, 0-peak)",
             f"{abs(x) * 1e6:.4g}", f"{abs(y) * 1e6:.4g}"],
            ["phase lag behind the unbalance (°)", f"{float(lag_x):.1f}", f"{float(lag_y):.1f}"],
            ["force transmitted to ground (N, 0-peak)", f"{float(fx):.4g}", f"{float(fy):.4g}"],
        ]
        orbit = (f"<p style='margin:4px 0'>At {self.orbit_rpm.value:.0f} rpm: "
                 f"<b>{whirl_text(r, w)}</b>; orbit semi-axes {(r_f + r_b) * 1e6:.4g} µm × "
                 f"{abs(r_f - r_b) * 1e6:.4g} µm (forward and backward circles "
                 f"{r_f * 1e6:.4g} and {r_b * 1e6:.4g} µm). Unbalance force m e Ω² = "
                 f"{r.mass * r.eccentricity * w**2:.4g} N.</p>")
        self.table.value = table_html(["", "x", "y"], rows, "Rotor and response") + orbit
