"""Pure plotly figure builders: ``fn(result, *, fig=None) -> go.Figure``.

Passing the figure a builder made before (for instance a ``go.FigureWidget``) updates its
traces in place, which is what the apps do inside ``fig.batch_update()``.

The builders are imported on first use (``from rotorlab.plotting import hertz_figure``
imports the Hertz figures only): the spectra and run-up figures bring the signal layer and
scipy.signal (~26 MB and 0.5 s per kernel), which the closed-form apps never draw.
"""

from .._lazy import lazy_names

_BUILDERS = {
    "COLORS": "theme",
    "amplitude_spectrum_figure": "spectra",
    "angular_resampling_drawing": "runup",
    "apply_theme": "theme",
    "approximation_error_figure": "hertz",
    "ball_groove_drawing": "hertz",
    "bearing_geometry_drawing": "kinematics",
    "bearing_schematic": "kinematics",
    "campbell_figure": "rotor",
    "clearance_drawing": "load",
    "contact_ellipse_drawing": "hertz",
    "defect_lines_figure": "kinematics",
    "envelope_spectrum_figure": "spectra",
    "frequency_ladder_drawing": "method",
    "gyroscopic_moment_drawing": "rotor",
    "hertz_figure": "hertz",
    "inner_race_modulation_drawing": "spectra",
    "jeffcott_drawing": "jeffcott",
    "jeffcott_response_figure": "jeffcott",
    "jeffcott_supports_drawing": "jeffcott",
    "load_distribution_figure": "load",
    "load_zone_drawing": "load",
    "mark_torsion": "rig",
    "measurement_setup_drawing": "runup",
    "method_drawing": "method",
    "mode_shape_2d_figure": "rotor",
    "mode_shape_figure": "rotor",
    "orbit_figure": "jeffcott",
    "orbit_marker": "jeffcott",
    "order_cut_figure": "runup",
    "order_map_figure": "runup",
    "outer_race_defect_drawing": "spectra",
    "overhung_whirl_drawing": "rotor",
    "rig_drawing": "rig",
    "rolling_velocity_drawing": "kinematics",
    "runup_spectra_figure": "runup",
    "stft_campbell_figure": "runup",
    "stiffness_figure": "load",
    "support_models_drawing": "rig",
    "support_models_figure": "rig",
    "time_signal_figure": "spectra",
    "varying_compliance_figure": "load",
}

__all__ = sorted(_BUILDERS)
__getattr__, __dir__ = lazy_names(__name__, _BUILDERS, globals())
