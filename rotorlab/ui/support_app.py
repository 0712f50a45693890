"""The support-models app: the thesis rig on cylindrical joints, spherical joints, linearised
ball bearings, and the improved model (ball bearings on housings, pulley and belt); its five
natural frequencies against the measurements and the thesis's own models, hand tuning and
model updating of the improved model, the mode shapes and the Campbell diagram."""

from __future__ import annotations

import functools
import html
import math
import time
import warnings

import ipywidgets as widgets
import numpy as np

from .. import rig
from .._blas import single_threaded_blas
from ..linear import campbell, modal, torsional_modes
from ..linear.updating import bending_frequencies, bending_modes
from ..plotting.rig import errors_percent, mark_torsion, support_models_figure
from ..plotting.rotor import campbell_figure, mode_shape_figure
from ..rig import (
    RIG_BELT_RATIO,
    RIG_BOUNDS,
    RIG_PARAMETERS,
    RIG_VARIANTS,
    THESIS_FREQUENCIES,
    THESIS_MODES,
    thesis_rig,
)
from ..units import rpm
from ._base import App
from ._controls import Row, build_panel, control, dropdown, log_slider, table_html
from ._figure import FigureWidget

#: Campbell grid: 0–1500 rpm (the thesis ran up to 1200 rpm) in 31 speeds, the 4 lowest
#: lateral modes (the two bending pairs; the next modes of the joint models lie above 1.9 kHz
#: and would squash the diagram)
MAX_RPM = 1500.0
N_SPEEDS = 31
N_MODES = 4
#: excitation orders: the shaft (1×) and the motor, which turns ≈ 11 times faster than the
#: rotor (RIG_BELT_RATIO: pulley Ø300 mm on a Ø27.3 mm motor shaft, the 11× of its spectra)
ORDERS = (1.0, round(RIG_BELT_RATIO, 2))
#: the lateral modes of THESIS_MODES (torsion has no lateral shape), index into THESIS_MODES
LATERAL = (0, 1, 3, 4)
_N_MODAL = 12  # modes solved at rest: enough for two bending modes in each direction
_SLIDERS = (("housing_kx", "housing stiffness, horizontal (N/m)"),
            ("housing_ky", "housing stiffness, vertical (N/m)"),
            ("belt_stiffness", "belt stiffness, vertical (N/m)"),
            ("tilt_stiffness", "bearing tilt stiffness (N·m/rad)"))
_LABELS = {
    "cylindrical": "cylindrical joints (translation and tilt fixed)",
    "spherical": "spherical joints (translation fixed, tilt free)",
    "ball-bearing": "ball bearings (Hertz, clearance, load zone)",
    "improved": "improved: ball bearings on housings, pulley, belt",
}


class RigState:
    """Everything shown for one support model.

    The rotor, its five frequencies (Hz, order of THESIS_MODES), the modes at rest, the
    lateral-mode indices and the Campbell diagram; computed on construction.

    Parameters
    ----------
    variant : {"cylindrical", "spherical", "ball-bearing", "improved"}
        The support model (:data:`rotorlab.rig.RIG_VARIANTS`), as
        :func:`rotorlab.rig.thesis_rig`.
    parameters : dict
        Overrides of :data:`rotorlab.rig.RIG_PARAMETERS` passed to
        :func:`rotorlab.rig.thesis_rig` (``housing_kx``, ``housing_ky``,
        ``belt_stiffness`` in N/m, ``tilt_stiffness`` in N·m/rad, each in [1, 1e15]); empty
        for the joint and ball-bearing models. Kept as given, not copied.

    Attributes
    ----------
    variant : str
        The support model.
    parameters : dict
        The parameters it was built with.
    rotor : Rotor
        The lateral model.
    nodes : dict
        Node numbers of the ``pulley``, ``bearing_a``, ``bearing_b`` and ``disc``.
    frequencies_hz : ndarray
        (5,) Hz, in the order of THESIS_MODES: 1st bending H, 1st bending V, torsion (the
        torsional model's first mode), 2nd bending H, 2nd bending V.
    modal : ModalResult
        The lateral modes at rest (12 solved), degenerate pairs turned so that the
        horizontal mode moves along x and the vertical along y.
    lateral : tuple of int
        Indices into ``modal`` of the lateral modes of THESIS_MODES (1st H, 1st V, 2nd H,
        2nd V).
    campbell : CampbellResult
        The 4 lowest lateral modes at 31 speeds from 0 to 1500 rpm, with the orders 1× and
        the motor's (≈ 11×).

    Raises
    ------
    ValueError
        If ``variant`` or a parameter name is unknown, or a value is out of range (from
        :func:`rotorlab.rig.thesis_rig`).
    """

    def __init__(self, variant: str, parameters: dict):
        rotor, torsion, nodes = thesis_rig(variant, **parameters)
        at_rest = modal(rotor, 0.0, n_modes=_N_MODAL)  # reduced basis (3 × 12 modes)
        horizontal, vertical = bending_frequencies(at_rest)
        t = torsional_modes(torsion, n_modes=1).frequencies_hz[0]
        self.variant, self.parameters, self.rotor, self.nodes = variant, parameters, rotor, nodes
        self.frequencies_hz = np.array([horizontal[0], vertical[0], t, horizontal[1],
                                        vertical[1]])
        # the lateral modes of THESIS_MODES (1st H, 1st V, 2nd H, 2nd V), degenerate pairs
        # turned so that the horizontal mode moves along x and the vertical along y
        bending = bending_modes(at_rest)
        self.modal = bending.result
        self.lateral = (bending.horizontal[0], bending.vertical[0], bending.horizontal[1],
                        bending.vertical[1])
        self.campbell = campbell(rotor, rpm(np.linspace(0.0, MAX_RPM, N_SPEEDS)), N_MODES,
                                 orders=ORDERS)


@functools.cache
def _fixed_state(variant: str) -> RigState:
    """The three support models without parameters never change: computed once."""
    return RigState(variant, {})


def _fmt_pct(x: float) -> str:
    return f"{x:+.2f} %"


class SupportModelsApp(App):
    """Support models of the thesis rig: joints, ball bearings, housings.

    The thesis rig on four support models. Choose the model; for the improved one tune the
    housing, belt and tilt stiffness by hand (log sliders within the physical bounds of
    :data:`rotorlab.rig.RIG_BOUNDS`) or fit them to the measured frequencies (thesis
    Table 6.1) by least squares; see the table of the five modes of every model against the
    measurements and the thesis's own predictions, the mode shapes at rest and the Campbell
    diagram to 1500 rpm. The three models without parameters are computed once per process.

    Parameters
    ----------
    variant : {"cylindrical", "spherical", "ball-bearing", "improved"}, optional
        The support model shown first (:data:`rotorlab.rig.RIG_VARIANTS`); default
        "improved".
    **parameters
        Initial values of the improved model's parameters, overriding
        :data:`rotorlab.rig.RIG_PARAMETERS`: ``housing_kx``, ``housing_ky``,
        ``belt_stiffness`` (N/m) and ``tilt_stiffness`` (N·m/rad), each within its
        :data:`rotorlab.rig.RIG_BOUNDS`.

    Raises
    ------
    ValueError
        If ``variant`` is not one of the four, a parameter name is unknown, or a value lies
        outside its bounds (or is a string that is not a number).
    TypeError
        If a parameter value is not a number.

    Attributes
    ----------
    widget : ipywidgets.VBox
        The app: title, controls beside the comparison and fit report, status line, the
        frequency table, the Campbell diagram and its caption, the mode shape.
    variant : ipywidgets.Dropdown
        The support model shown: cylindrical joints, spherical joints, linearised ball
        bearings, or the improved model (ball bearings on housings, pulley, belt).
    sliders : dict of str to ipywidgets.FloatLogSlider
        The improved model's parameters by name (``housing_kx``, ``housing_ky``,
        ``belt_stiffness`` in N/m, ``tilt_stiffness`` in N·m/rad), within RIG_BOUNDS;
        reported on release, enabled for the improved model only.
    fit_button : ipywidgets.Button
        "Fit to the measurements": least squares in log space within the bounds (about
        6 s); the sliders then take the fitted values.
    reset_button : ipywidgets.Button
        "Starting guess": the sliders back to RIG_PARAMETERS.
    mode : ipywidgets.Dropdown
        The lateral mode whose shape is drawn (index into the four lateral modes).
    state : RigState
        The chosen model: its rotor, five frequencies (Hz, in the order of THESIS_MODES),
        modes at rest and Campbell diagram.
    improved : RigState
        The improved model at the sliders' parameters.
    models : dict
        The five frequencies (Hz) of every model, by variant name.
    fit_result : FitResult or None
        The last fit's result, None before the first fit.
    compute_seconds, recompute_seconds : float
        Time of the last computation, and of the last update with its figures (NaN before
        the first update), s.
    table_figure : FigureWidget
        The five modes of every model against the measurements.
    campbell_figure : FigureWidget
        The chosen model's Campbell diagram with the torsion line and the orders 1× and the
        motor's.
    mode_figure : FigureWidget
        The chosen mode's shape at rest.
    comparison : ipywidgets.HTML
        The chosen model's frequencies against the measurements and the thesis's improved
        model (Table 6.1).
    fit_report : ipywidgets.HTML
        The last fit: parameters, residuals, sensitivities, parameters on a bound.
    campbell_caption : ipywidgets.HTML
        What the Campbell diagram shows.
    status : ipywidgets.HTML
        The status line; ``last_error`` holds the failure shown, or None (:class:`App`).
    """

    title = "Support models of the thesis rig: joints, ball bearings, housings"

    def __init__(self, variant: str = "improved", **parameters):
        super().__init__()
        if variant not in RIG_VARIANTS:
            raise ValueError(f"variant={variant!r}: choose one of {RIG_VARIANTS}")
        unknown = set(parameters) - set(RIG_PARAMETERS)
        if unknown:
            raise ValueError(f"unknown rig parameters {sorted(unknown)}; "
                             f"known: {sorted(RIG_PARAMETERS)}")
        start = {**RIG_PARAMETERS, **parameters}
        self.sliders = {name: self._parameter_slider(name, label, float(start[name]))
                        for name, label in _SLIDERS}
        controls = build_panel(self, [
            "<b>Support model</b>",
            control("variant", dropdown, "support model",
                    [(_LABELS[v], v) for v in RIG_VARIANTS], variant, on="_on_change"),
            "<b>Improved model: parameters</b>",
            *self.sliders.values(),
            Row(control("fit_button", widgets.Button, description="Fit to the measurements",
                        button_style="primary", icon="crosshairs",
                        layout=widgets.Layout(width="16em"), click="_on_fit"),
                control("reset_button", widgets.Button, description="Starting guess",
                        layout=widgets.Layout(width="10em"), click="_on_reset")),
            "<b>Mode shape</b>",
            control("mode", dropdown, "mode shape",
                    [(THESIS_MODES[j], k) for k, j in enumerate(LATERAL)], 0, on="_on_mode"),
        ], layout=widgets.Layout(flex="0 0 auto", width="31em"))
        self.comparison = widgets.HTML()
        self.fit_report = widgets.HTML(
            "<p style='margin:4px 0;font-size:90%'>The fit adjusts the four parameters of the "
            "improved model (log space, within the bounds of the sliders) so that its five "
            "frequencies match the measured ones; it takes about 6 s.</p>")
        self.campbell_caption = widgets.HTML(self._campbell_caption())
        self.fit_result = None
        self.recompute_seconds = math.nan

        with single_threaded_blas():
            self._compute()
        self.table_figure = FigureWidget(self._table_fig())
        self.campbell_figure = FigureWidget(self._campbell_fig())
        self.mode_figure = FigureWidget(mode_shape_figure(self.state.modal, self._mode_index()))
        self._render_text()
        self._sync_enabled()
        info = widgets.VBox([self.comparison, self.fit_report],
                            layout=widgets.Layout(flex="1 1 auto", min_width="22em"))
        self.widget = widgets.VBox([
            widgets.HTML(f"<h3 style='margin:4px 0'>{self.title}</h3>"),
            widgets.HBox([controls, info]),
            self.status,
            self.table_figure,
            self.campbell_figure,
            self.campbell_caption,
            self.mode_figure,
        ])

    def _parameter_slider(self, name: str, label: str, value: float):
        """The log slider of one improved-model parameter over its bounds (RIG_BOUNDS)."""
        low, high = RIG_BOUNDS[name]
        if not low <= value <= high:
            raise ValueError(f"{name}={value:.4g}: it must lie within RIG_BOUNDS "
                             f"[{low:.3g}, {high:.3g}]")
        s = log_slider(label, value, math.log10(low), math.log10(high), 0.02, ".3g")
        s.continuous_update = False  # one recompute per release (~70 ms each)
        s.observe(self._on_change, names="value")
        return s

    # --- computation ---------------------------------------------------------------------
    def parameters(self) -> dict:
        """The improved model's parameters as set on the sliders.

        Returns
        -------
        dict of str to float
            ``housing_kx``, ``housing_ky``, ``belt_stiffness`` (N/m) and ``tilt_stiffness``
            (N·m/rad).
        """
        return {name: float(s.value) for name, s in self.sliders.items()}

    def _compute(self):
        """Recompute what the chosen model and the sliders determine; raises before storing
        anything, so the last valid state stays."""
        t0 = time.perf_counter()
        params = self.parameters()
        improved = getattr(self, "improved", None)
        if improved is None or improved.parameters != params:
            improved = RigState("improved", params)
        chosen = self.variant.value
        state = improved if chosen == "improved" else _fixed_state(chosen)
        models = {v: _fixed_state(v).frequencies_hz for v in RIG_VARIANTS[:3]}
        models["improved"] = improved.frequencies_hz
        self.state, self.improved, self.models = state, improved, models
        self.compute_seconds = time.perf_counter() - t0

    def _mode_index(self) -> int:
        return self.state.lateral[self.mode.value]

    # --- figures -------------------------------------------------------------------------
    def _table_fig(self, fig=None):
        return support_models_figure(self.models, selected=self.variant.value, fig=fig)

    def _campbell_fig(self, fig=None):
        s = self.state
        f = campbell_figure(s.campbell, fig=fig)
        mark_torsion(f, s.frequencies_hz[2])
        f.update_layout(title=dict(text=f"Campbell diagram: {_LABELS[s.variant]}", x=0.0,
                                   y=0.98, yanchor="top"), margin=dict(t=90))
        return f

    # --- callbacks -----------------------------------------------------------------------
    def _on_change(self, change):
        if self.is_quiet:
            return
        self._guarded(self._update)

    def _on_mode(self, change):
        if self.is_quiet:
            return
        self._guarded(self._draw_mode)

    def _update(self):
        t0 = time.perf_counter()
        with single_threaded_blas():
            self._compute()
        self._sync_enabled()
        with self.table_figure.batch_update():
            self._table_fig(fig=self.table_figure)
        with self.campbell_figure.batch_update():
            self._campbell_fig(fig=self.campbell_figure)
        self.recompute_seconds = time.perf_counter() - t0
        self._draw_mode()
        self._render_text()

    def _draw_mode(self):
        with self.mode_figure.batch_update():
            mode_shape_figure(self.state.modal, self._mode_index(), fig=self.mode_figure)

    def _sync_enabled(self):
        off = self.variant.value != "improved"
        for s in self.sliders.values():
            s.disabled = off

    def _set_parameters(self, values: dict):
        """Move the sliders to ``values`` without a recompute per slider."""
        with self.quiet():
            for name, value in values.items():
                self.sliders[name].value = float(value)
            self.variant.value = "improved"

    def _on_reset(self, _button):
        self._set_parameters(RIG_PARAMETERS)
        self._guarded(self._update)

    def _on_fit(self, _button):
        self._guarded(self._fit)

    def _fit(self):
        """Run the model updating (≈ 6 s): the button is disabled and the status says
        "fitting…" meanwhile; then the sliders take the fitted values."""
        self.fit_button.disabled = True
        self._show_info("fitting… (least squares in log space, about 6 s)")
        try:
            t0 = time.perf_counter()
            with warnings.catch_warnings(record=True) as caught, single_threaded_blas():
                warnings.simplefilter("always")
                result = rig.fit_thesis_rig(initial=self._clipped(self.parameters()))
            seconds = time.perf_counter() - t0
        finally:
            self.fit_button.disabled = False
        self.fit_result = result
        self._set_parameters(result.parameters)
        self._update()
        self._render_fit(result, seconds, [str(w.message) for w in caught])

    @staticmethod
    def _clipped(params: dict) -> dict:
        """Slider values inside their bounds (a log slider's readout may round past one)."""
        return {k: min(max(v, RIG_BOUNDS[k][0]), RIG_BOUNDS[k][1]) for k, v in params.items()}

    # --- text ----------------------------------------------------------------------------
    @staticmethod
    def _campbell_caption() -> str:
        return (
            "<p style='margin:4px 0;font-size:90%;max-width:60em'>Lateral modes from 0 to "
            f"{MAX_RPM:.0f} rpm, at rest labelled by what they become once the rotor turns. "
            "The <b>first bending</b> pair hardly moves with speed: the disc barely tilts in "
            "it. The <b>second bending</b> pair tilts the disc and <b>splits</b>: its forward "
            "whirl stiffens and its backward whirl softens (gyroscopic moments; the thesis's "
            "run-ups show the same). <b>Torsion</b> is a separate model (dotted line): it "
            "does not depend on the speed and no lateral support changes it except the belt. "
            f"The dashed lines are the excitation orders 1× (unbalance) and {ORDERS[1]:g}× (the "
            "motor, which turns that much faster than the rotor through the belt).</p>")

    def _render_text(self):
        s = self.state
        measured = np.asarray(THESIS_FREQUENCIES["measured"])
        thesis_improved = np.asarray(THESIS_FREQUENCIES["improved"])
        f = s.frequencies_hz
        e_meas = errors_percent(f, measured)
        e_thesis = errors_percent(f, thesis_improved)
        rows = [[m, f"{fm:.2f}", f"{fi:.2f}", _fmt_pct(a), f"{ft:.2f}", _fmt_pct(b)]
                for m, fm, fi, a, ft, b in zip(THESIS_MODES, measured, f, e_meas,
                                               thesis_improved, e_thesis, strict=True)]
        rms = float(np.sqrt(np.mean(e_meas**2)))
        rows.append(["<b>rms / worst</b>", "", "", f"{rms:.2f} / {np.max(np.abs(e_meas)):.2f} %",
                     "", f"{np.max(np.abs(e_thesis)):.2f} % worst"])
        thesis_err = errors_percent(thesis_improved, measured)
        self.comparison.value = table_html(
            ["mode", "measured (Hz)", "this model (Hz)", "vs measured",
             "thesis improved (Hz)", "vs thesis improved"], rows,
            f"How far the {s.variant} model is from the measurements (Table 6.1)") + (
            "<p style='margin:4px 0;font-size:90%'>The thesis's own improved model is off the "
            f"measurements by rms {np.sqrt(np.mean(thesis_err**2)):.2f} %, worst "
            f"{np.max(np.abs(thesis_err)):.2f} %.</p>")
        if math.isfinite(self.recompute_seconds):
            self._show_info(f"Table and Campbell diagram recomputed in "
                            f"{self.recompute_seconds * 1e3:.0f} ms.")
        else:
            self._show_info(f"Improved model and its Campbell diagram ({N_SPEEDS} speeds × "
                            f"{N_MODES} modes) computed in {self.compute_seconds * 1e3:.0f} ms.")

    def _render_fit(self, result, seconds: float, warned: list[str]):
        names = list(result.parameters)
        labels = dict(_SLIDERS)
        rows = []
        for name in names:
            low, high = result.bounds[name]
            flag = "<b>on a bound</b>" if name in result.at_bound else ""
            rows.append([labels[name], f"{result.initial[name]:.3g}",
                         f"{result.parameters[name]:.4g}", f"{low:.0e} … {high:.0e}", flag])
        par_table = table_html(["parameter", "start", "fitted", "bounds", ""], rows,
                               "Fitted parameters")
        res_rows = []
        for i, m in enumerate(THESIS_MODES):
            sens = ", ".join(f"{result.sensitivity[i, j]:+.3f}" for j in range(len(names)))
            res_rows.append([m, f"{result.measured_hz[i]:.2f}", f"{result.frequencies_hz[i]:.2f}",
                             _fmt_pct(result.errors_percent[i]), sens])
        res_table = table_html(["mode", "measured (Hz)", "fitted model (Hz)", "residual",
                                "∂ln f/∂ln p (housing x, housing y, belt, tilt)"], res_rows,
                               "Residuals and sensitivities")
        bound = (f"{', '.join(result.at_bound)} ended on a bound: the frequencies no longer "
                 "feel it there (its sensitivity is ≈ 0), so its value is not identified, only "
                 "that it is at least that stiff or soft." if result.at_bound
                 else "No parameter ended on a bound.")
        verdict = ("converged" if result.success else "<b>did not converge</b>; the best "
                   "parameters found are shown")
        extra = "".join(f"<br>{html.escape(w)}" for w in warned)
        self.fit_report.value = (
            f"<p style='margin:4px 0'>Fit {verdict} after {result.evaluations} evaluations "
            f"in {seconds:.1f} s ({html.escape(result.message)}). {bound}{extra}</p>"
            + par_table + res_table)
        self._show_info(f"Fitted in {seconds:.1f} s: worst residual "
                        f"{np.max(np.abs(result.errors_percent)):.2f} %; the sliders now hold "
                        "the fitted values.")
