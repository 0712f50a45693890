"""The bearing-kinematics app: animated rings, cage and balls; frequencies; defect lines."""

from __future__ import annotations

import math
from dataclasses import replace

import ipywidgets as widgets

from ..bearing import bearing, catalogue
from ..bearing.kinematics import bearing_frequencies, defect_lines, kinematic_state
from ..plotting import bearing_schematic, defect_lines_figure
from ..units import rpm
from ._base import App
from ._controls import Row, build_panel, control, dropdown, int_slider, slider, table_html
from ._figure import FigureWidget

_DEFECTS = [("outer race", "outer"), ("inner race", "inner"), ("ball", "ball"),
            ("none (cage lines)", "cage")]
# The animation turns the faster ring by this angle per frame, whatever the speed, so the
# motion stays visible; the real time per frame is shown beside the Play button.
_DEG_PER_FRAME = 4.0


class BearingKinematicsApp(App):
    """Kinematics of a ball bearing and the frequencies of its defects.

    Pick a bearing, set inner- and outer-ring speeds (rpm) and the contact angle; watch the
    rings, cage and balls move with a marked defect; read the characteristic frequencies and
    orders; see where the defect's harmonics and sidebands fall. The animation turns the
    faster ring by 4° per frame whatever the speed, so the motion stays visible; the real
    time per frame is shown beside the Play button.

    Parameters
    ----------
    name : str, optional
        Catalogue bearing to start from (:func:`rotorlab.bearing.catalogue`); default "6206".
    inner_rpm, outer_rpm : float, optional
        Initial ring speeds, rpm, signed (the sliders span ±3000 and clip them); defaults
        1200 and 0.

    Raises
    ------
    TypeError, ValueError
        If ``name`` is not a catalogue bearing (:func:`rotorlab.bearing.bearing`).

    Attributes
    ----------
    widget : ipywidgets.VBox
        The app: title, controls beside the schematic, status line, defect-line figure.
    choice : ipywidgets.Dropdown
        The catalogue bearing; choosing one also sets its contact angle.
    inner_rpm, outer_rpm : ipywidgets.FloatSlider
        Inner- and outer-ring speed, rpm, −3000 to 3000.
    contact_angle : ipywidgets.FloatSlider
        Contact angle α, °, 0 to 45.
    defect : ipywidgets.Dropdown
        The defect marked and whose lines are drawn: "outer", "inner", "ball", or "cage"
        (no defect: the cage lines).
    harmonics : ipywidgets.IntSlider
        Harmonics of the defect frequency drawn, 1 to 10.
    sidebands : ipywidgets.IntSlider
        Sidebands drawn each side of each harmonic, 0 to 5.
    play : ipywidgets.Play
        The animation's frame counter, 0 to 3600 (60 ms a frame).
    bearing : BallBearing
        The bearing shown, with the slider's contact angle.
    freqs : BearingFrequencies
        Its characteristic frequencies at the ring speeds.
    schematic : FigureWidget
        Rings, cage and balls at the current frame (:func:`rotorlab.plotting.bearing_schematic`).
    lines_figure : FigureWidget
        The defect's harmonics and sidebands (:func:`rotorlab.plotting.defect_lines_figure`).
    table : ipywidgets.HTML
        FTF, BPFO, BPFI, BSF, 2×BSF and Z·|f_c| in Hz and as orders of |fᵢ − fₒ| ("–" when
        the rings turn together).
    frame_info : ipywidgets.HTML
        The animation's time and the real time per frame.
    status : ipywidgets.HTML
        The status line; ``last_error`` holds the failure shown, or None (:class:`App`).
    """

    title = "Ball-bearing kinematics and defect frequencies"

    def __init__(self, name: str = "6206", inner_rpm: float = 1200.0, outer_rpm: float = 0.0):
        super().__init__()
        b = bearing(name)
        self.bearing = b
        change = "_on_change"
        self.frame_info = widgets.HTML()
        self.table = widgets.HTML()
        controls = build_panel(self, [
            control("choice", dropdown, "bearing", catalogue(), name, on="_on_choice"),
            control("inner_rpm", slider, "inner-ring speed (rpm)", inner_rpm, -3000.0, 3000.0,
                    10.0, ".0f", on=change),
            control("outer_rpm", slider, "outer-ring speed (rpm)", outer_rpm, -3000.0, 3000.0,
                    10.0, ".0f", on=change),
            control("contact_angle", slider, "contact angle α (°)",
                    math.degrees(b.contact_angle), 0.0, 45.0, 0.5, ".1f", on=change),
            control("defect", dropdown, "defect", _DEFECTS, "outer", on=change),
            control("harmonics", int_slider, "harmonics", 3, 1, 10, on=change),
            control("sidebands", int_slider, "sidebands each side", 2, 0, 5, on=change),
            Row(control("play", widgets.Play, value=0, min=0, max=3600, step=1, interval=60,
                        description="animate", show_repeat=True, on="_on_frame"),
                self.frame_info),
            self.table,
        ])
        self.freqs = self._frequencies()
        self.schematic = FigureWidget(
            bearing_schematic(b, kinematic_state(self.freqs, 0.0), defect=self.defect.value))
        self.lines_figure = FigureWidget(defect_lines_figure(self.freqs, self._lines()))
        self._render_table()
        self.widget = widgets.VBox([
            widgets.HTML(f"<h3 style='margin:4px 0'>{self.title}</h3>"),
            widgets.HBox([controls, self.schematic]),
            self.status,
            self.lines_figure,
        ])

    # --- computation ---------------------------------------------------------------------
    def _frequencies(self):
        return bearing_frequencies(self.bearing, rpm(self.inner_rpm.value),
                                   rpm(self.outer_rpm.value),
                                   contact_angle=math.radians(self.contact_angle.value))

    def _lines(self):
        return defect_lines(self.freqs, self.defect.value, n_harmonics=self.harmonics.value,
                            n_sidebands=self.sidebands.value)

    def _frame_time(self) -> float:
        """Real time (s) per animation frame."""
        fastest = max(abs(self.freqs.inner_hz), abs(self.freqs.outer_hz), 1e-9)
        return _DEG_PER_FRAME / 360.0 / fastest

    # --- callbacks -----------------------------------------------------------------------
    def _on_choice(self, change):
        self._guarded(self._load_catalogue, change["new"])

    def _load_catalogue(self, name):
        b = bearing(name)
        self.bearing = b
        with self.contact_angle.hold_trait_notifications():
            self.contact_angle.value = math.degrees(b.contact_angle)
        self._update()

    def _on_change(self, change):
        self._guarded(self._update)

    def _on_frame(self, change):
        self._guarded(self._draw_schematic)

    def _update(self):
        self.bearing = replace(self.bearing, contact_angle=math.radians(self.contact_angle.value))
        self.freqs = self._frequencies()
        with self.lines_figure.batch_update():
            defect_lines_figure(self.freqs, self._lines(), fig=self.lines_figure)
        self._draw_schematic()
        self._render_table()
        if self.last_error is not None:
            self._show_info("")

    def _draw_schematic(self):
        dt = self._frame_time()
        state = kinematic_state(self.freqs, self.play.value * dt)
        defect = self.defect.value if self.defect.value != "cage" else "none"
        with self.schematic.batch_update():
            bearing_schematic(self.bearing, state, defect=defect, fig=self.schematic)
        self.frame_info.value = (f"<small>t = {state.time * 1e3:.1f} ms "
                                 f"({dt * 1e3:.2f} ms per frame)</small>")

    def _render_table(self):
        f = self.freqs
        try:
            rows = [[s, m, f"{hz:.3f}", f"{o:.4f}"] for s, m, hz, o in f.table()]
        except ValueError:  # equal ring speeds: no relative rotation, orders undefined
            rows = [[s, m, f"{hz:.3f}", "–"] for s, m, hz in (
                ("FTF", "cage", f.ftf), ("BPFO", "outer race", f.bpfo),
                ("BPFI", "inner race", f.bpfi), ("BSF", "ball spin", f.bsf),
                ("2×BSF", "ball spall", f.bsf2))]
        rows.append(["Z·|f_c|", "varying compliance", f"{f.varying_compliance_hz:.3f}", ""])
        self.table.value = table_html(
            ["", "meaning", "Hz", "order of |fᵢ − fₒ|"], rows,
            f"{self.bearing.label()}, γ = D cos α / dₘ = {f.diameter_ratio:.4f}")
