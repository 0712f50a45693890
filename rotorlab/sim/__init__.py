"""Nonlinear time simulation. The numba kernels: ``_contact.py`` (the ball contacts and
housing), ``_bearing_kernel.py``, ``_rotor_kernel.py`` and ``_integrate.py`` (what they
share); ``_params.py`` the named structures they take, ``pack.py`` what builds them."""

from .bearing_sim import (
    DEFAULT_CONTACT_DAMPING,
    THESIS_CONTACT_DAMPING,
    BearingSimulation,
    simulate_bearing,
)
from .defects import Spall, Waviness
from .profiles import SpeedProfile, constant, runup
from .rotor_sim import (
    MotorExcitation,
    ReducedRotor,
    RotorSimulation,
    craig_bampton,
    simulate_rotor,
)

__all__ = [
    "DEFAULT_CONTACT_DAMPING",
    "THESIS_CONTACT_DAMPING",
    "BearingSimulation",
    "MotorExcitation",
    "ReducedRotor",
    "RotorSimulation",
    "Spall",
    "SpeedProfile",
    "Waviness",
    "constant",
    "craig_bampton",
    "runup",
    "simulate_bearing",
    "simulate_rotor",
]
