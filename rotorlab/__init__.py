"""rotorlab — an interactive, validated lab for rotor–ball-bearing dynamics.

Conventions
-----------
* SI units everywhere inside (m, kg, s, N, Pa, rad, rad/s). Rotational speeds are angular
  speeds in rad/s named ``speed``; vibration frequencies are in Hz (``*_hz``). Display units
  exist only in :mod:`rotorlab.plotting` and :mod:`rotorlab.ui`; convert with
  :func:`rotorlab.rpm` and friends.
* Array axes: time (or frequency) is the **last** axis, ``(n_channels, n_t)``.
* Models are frozen dataclasses validated on construction; analyses are functions returning
  result objects that never plot.

Importing rotorlab is free: each name below loads its layer on first use (``rotorlab.campbell``
the linear layer with numpy and scipy; ``rotorlab.simulate_bearing`` numba), and nothing of
plotly or ipywidgets comes with the core.
"""

import sys
import types

from ._lazy import lazy_names

__version__ = "0.1.0"

# Every public name is imported from its layer on first use (PEP 562), so that
# ``import rotorlab`` costs nothing: the console script and the app server are modules of
# this package and import it first (eagerly it took ~0.9 s, numpy and scipy included, before
# ``rotorlab serve`` could even start the server); a kernel loads only the layers it uses.
_NAMES = {
    # bearing (``bearing``, the catalogue function, is also served by _Rotorlab)
    "BallBearing": "bearing",
    "bearing": "bearing",
    "ball_stiffness": "bearing",
    "bearing_source": "bearing",
    "bearing_stiffness": "bearing",
    "catalogue": "bearing",
    "effective_modulus": "bearing",
    "hertz_contact": "bearing",
    "load_distribution": "bearing",
    "point_contact": "bearing",
    "series_stiffness": "bearing",
    "varying_compliance": "bearing",
    # bearing.kinematics
    "BearingFrequencies": "bearing.kinematics",
    "bearing_frequencies": "bearing.kinematics",
    "defect_lines": "bearing.kinematics",
    "kinematic_state": "bearing.kinematics",
    # linear
    "campbell": "linear",
    "frf": "linear",
    "linearise_ball_bearings": "linear",
    "modal": "linear",
    "static_deflection": "linear",
    "torsional_modes": "linear",
    "unbalance_response": "linear",
    # materials
    "AISI_52100": "materials",
    "STEEL": "materials",
    "Material": "materials",
    # rotor
    "SHAFT_STEEL": "rotor",
    "BallBearingSupport": "rotor",
    "Belt": "rotor",
    "Disc": "rotor",
    "Housing": "rotor",
    "JeffcottRotor": "rotor",
    "Joint": "rotor",
    "LinearBearing": "rotor",
    "OverhungDisc": "rotor",
    "PointMass": "rotor",
    "Rotor": "rotor",
    "ShaftSection": "rotor",
    "TorsionalModel": "rotor",
    "Unbalance": "rotor",
    # units
    "hz_to_rad_s": "units",
    "mm": "units",
    "rad_s_to_hz": "units",
    "rpm": "units",
    "to_mm": "units",
    "to_rpm": "units",
}
# the layers themselves (not ``bearing``, the catalogue function: see _Rotorlab), and the time
# simulation's names, which load numba
_NAMES.update({name: f"{name}:" for name in ("units", "materials", "rotor", "linear", "sim",
                                             "signal", "examples", "rig", "plotting", "ui")})
_NAMES.update({name: "sim" for name in ("simulate_bearing", "simulate_rotor", "Spall",
                                        "Waviness", "SpeedProfile", "runup")})
_NAMES["constant_speed"] = "sim:constant"
__getattr__, __dir__ = lazy_names(__name__, _NAMES, globals())


class _Rotorlab(types.ModuleType):
    """The package's module type, for one name that is both a function and a subpackage.

    ``rotorlab.bearing("6206")`` is the catalogue function, as it always was; the import
    system, when it first imports the subpackage ``rotorlab.bearing``, records the subpackage
    as the package's attribute of that name. A property on the module's type wins over that
    (the subpackage stays in ``sys.modules``, where ``from rotorlab.bearing import ...`` finds
    it).
    """

    @property
    def bearing(self):
        from .bearing import bearing

        return bearing

    @bearing.setter
    def bearing(self, _subpackage):
        pass


sys.modules[__name__].__class__ = _Rotorlab


__all__ = [
    "AISI_52100",
    "BallBearing",
    "BallBearingSupport",
    "BearingFrequencies",
    "Belt",
    "Disc",
    "Housing",
    "JeffcottRotor",
    "Joint",
    "LinearBearing",
    "Material",
    "OverhungDisc",
    "PointMass",
    "Rotor",
    "SHAFT_STEEL",
    "STEEL",
    "ShaftSection",
    "TorsionalModel",
    "Unbalance",
    "campbell",
    "frf",
    "modal",
    "static_deflection",
    "torsional_modes",
    "unbalance_response",
    "ball_stiffness",
    "bearing",
    "bearing_frequencies",
    "bearing_source",
    "bearing_stiffness",
    "load_distribution",
    "varying_compliance",
    "catalogue",
    "defect_lines",
    "effective_modulus",
    "hertz_contact",
    "hz_to_rad_s",
    "linearise_ball_bearings",
    "kinematic_state",
    "mm",
    "point_contact",
    "rad_s_to_hz",
    "rpm",
    "series_stiffness",
    "to_mm",
    "to_rpm",
    "units",
]
