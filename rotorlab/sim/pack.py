"""Packing models into the plain arrays the kernels take (once per simulation)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from ..bearing.geometry import BallBearing
from ..bearing.hertz import ball_stiffness
from . import _kernels as kern
from .defects import Spall, Waviness

_PLACE_CODE = {"outer": 0.0, "inner": 1.0, "ball": 2.0}


@dataclass(frozen=True)
class HousingModel:
    """A bearing housing (pedestal) under the outer ring: ``mass`` (kg) on ``kx``, ``ky``
    (N/m) and ``cx``, ``cy`` (N·s/m) to ground."""

    mass: float
    kx: float
    ky: float
    cx: float = 0.0
    cy: float = 0.0

    def __post_init__(self):
        v.positive("mass", self.mass, "kg")
        v.positive("kx", self.kx, "N/m")
        v.positive("ky", self.ky, "N/m")
        v.non_negative("cx", self.cx, "N·s/m")
        v.non_negative("cy", self.cy, "N·s/m")


def pack_params(bearing: BallBearing, *, journal_mass: float, journal_damping: float,
                journal_stiffness: float, contact_damping: float, load: np.ndarray,
                unbalance: float, unbalance_phase: float, slip: float,
                housing: HousingModel | None, cage_angle: float) -> np.ndarray:
    """The parameter vector ``p`` of :mod:`rotorlab.sim._kernels`."""
    gamma = bearing.diameter_ratio
    z = bearing.n_balls
    p = np.zeros(kern.N_PARAMS + 2 * z)
    p[kern.P_Z] = bearing.n_balls
    p[kern.P_GAP] = 0.5 * bearing.clearance
    p[kern.P_K] = ball_stiffness(bearing)
    p[kern.P_CD] = contact_damping
    p[kern.P_M] = journal_mass
    p[kern.P_C] = journal_damping
    p[kern.P_KS] = journal_stiffness
    p[kern.P_FX], p[kern.P_FY] = load
    p[kern.P_ME] = unbalance
    p[kern.P_UPH] = unbalance_phase
    # cage and ball-spin angles per shaft angle, outer ring fixed; slip holds the cage back
    p[kern.P_KCAGE] = 0.5 * (1.0 - gamma) * (1.0 - slip)
    p[kern.P_KSPIN] = -bearing.pitch_diameter / (2 * bearing.ball_diameter) * (1 - gamma**2) * (
        1.0 - slip)
    p[kern.P_RB] = 0.5 * bearing.ball_diameter
    p[kern.P_RI] = 0.5 * bearing.inner_race_diameter
    p[kern.P_RO] = 0.5 * bearing.outer_race_diameter
    if housing is not None:
        p[kern.P_HAS_H] = 1.0
        p[kern.P_MH], p[kern.P_KHX], p[kern.P_KHY] = housing.mass, housing.kx, housing.ky
        p[kern.P_CHX], p[kern.P_CHY] = housing.cx, housing.cy
    p[kern.P_CAGE0] = cage_angle
    pitch = 2.0 * np.pi * np.arange(z) / z  # each ball's angle ahead of ball 0
    p[kern.N_PARAMS: kern.N_PARAMS + z] = np.cos(pitch)
    p[kern.N_PARAMS + z:] = np.sin(pitch)
    return p


def pack_defects(bearing: BallBearing, defects) -> np.ndarray:
    """Spalls as rows [kind, angle, width, depth]; checks each fits its race or ball."""
    rows = []
    for i, d in enumerate(defects):
        if not isinstance(d, Spall):
            raise TypeError(f"defects[{i}] must be a Spall, got {type(d).__name__}")
        circumference = 2 * math.pi * {
            "outer": 0.5 * bearing.outer_race_diameter,
            "inner": 0.5 * bearing.inner_race_diameter,
            "ball": 0.5 * bearing.ball_diameter,
        }[d.place]
        limit = circumference if d.place != "ball" else 0.5 * circumference
        if d.width >= limit:
            raise ValueError(
                f"defects[{i}].width={d.width:.6g} m is wider than the {d.place} "
                f"{'race' if d.place != 'ball' else 'half-circumference'} "
                f"({limit:.6g} m)"
            )
        rows.append([_PLACE_CODE[d.place], d.angle, d.width, d.depth])
    return np.array(rows, dtype=float).reshape(-1, 4)


def pack_waviness(waviness) -> np.ndarray:
    rows = []
    for i, w in enumerate(waviness):
        if not isinstance(w, Waviness):
            raise TypeError(f"waviness[{i}] must be a Waviness, got {type(w).__name__}")
        place = 0.0 if w.place == "outer" else 1.0
        rows += [[place, n, a, ph] for n, a, ph in zip(w.orders, w.amplitudes, w.phases,
                                                       strict=True)]
    return np.array(rows, dtype=float).reshape(-1, 4)
