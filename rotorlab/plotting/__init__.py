"""Pure plotly figure builders: ``fn(result, *, fig=None) -> go.Figure``.

Passing the figure a builder made before (for instance a ``go.FigureWidget``) updates its
traces in place, which is what the apps do inside ``fig.batch_update()``."""

from .hertz import approximation_error_figure, hertz_figure
from .jeffcott import jeffcott_response_figure, orbit_figure, orbit_marker
from .kinematics import bearing_schematic, defect_lines_figure
from .load import load_distribution_figure, stiffness_figure, varying_compliance_figure
from .rig import mark_torsion, support_models_figure
from .rotor import campbell_figure, mode_shape_2d_figure, mode_shape_figure
from .runup import (
    order_cut_figure,
    order_map_figure,
    runup_spectra_figure,
    stft_campbell_figure,
)
from .spectra import amplitude_spectrum_figure, envelope_spectrum_figure, time_signal_figure
from .theme import COLORS, apply_theme

__all__ = [
    "COLORS",
    "amplitude_spectrum_figure",
    "apply_theme",
    "approximation_error_figure",
    "bearing_schematic",
    "campbell_figure",
    "defect_lines_figure",
    "envelope_spectrum_figure",
    "hertz_figure",
    "jeffcott_response_figure",
    "load_distribution_figure",
    "mark_torsion",
    "mode_shape_2d_figure",
    "mode_shape_figure",
    "orbit_figure",
    "orbit_marker",
    "order_cut_figure",
    "order_map_figure",
    "runup_spectra_figure",
    "stft_campbell_figure",
    "stiffness_figure",
    "support_models_figure",
    "time_signal_figure",
    "varying_compliance_figure",
]
