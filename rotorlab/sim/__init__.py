"""Nonlinear time simulation (numba kernels in ``_kernels.py``)."""

from .bearing_sim import (
    DEFAULT_CONTACT_DAMPING,
    THESIS_CONTACT_DAMPING,
    BearingSimulation,
    simulate_bearing,
)
from .defects import Spall, Waviness
from .pack import HousingModel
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
    "HousingModel",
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
