"""Localised and distributed bearing defects."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _validate as v

SPALL_PLACES = ("outer", "inner", "ball")


@dataclass(frozen=True)
class Spall:
    """A localised spall on the ``place`` "outer" race (fixed in space), "inner" race (turns
    with the shaft) or a "ball" (ball 0; turns with the ball's spin and strikes both races).

    ``angle`` (rad) places its start: on the outer race from +x, on the inner race from +x at
    t = 0, on the ball from the outward radial direction at t = 0. ``width`` (m) is the arc
    length along the rolling direction, ``depth`` (m) its depth. As a ball crosses it the
    ball's centre can drop only as far as the edges allow, R − √(R² − s²) at distance s from
    the nearer edge (R the ball radius), and at most ``depth``: a gradual entry and a sharp
    strike at the exit edge, with the finite ball size accounted for."""

    place: str
    width: float
    depth: float
    angle: float = -0.5 * np.pi

    def __post_init__(self):
        v.choice("place", self.place, SPALL_PLACES)
        v.bounded("width", self.width, 1.0, "m", kind="positive")
        v.bounded("depth", self.depth, 1e-2, "m")
        v.real("angle", self.angle, "rad")


@dataclass(frozen=True)
class Waviness:
    """Race waviness: radial profile Σ aₙ cos(n φ + φₙ) on the ``place`` "outer" or "inner"
    race, ``orders`` n (integers ≥ 1), ``amplitudes`` aₙ (m), ``phases`` φₙ (rad)."""

    place: str
    orders: tuple
    amplitudes: tuple
    phases: tuple | None = None

    def __post_init__(self):
        v.choice("place", self.place, ("outer", "inner"))
        for name in ("orders", "amplitudes") + (("phases",) if self.phases is not None else ()):
            if not isinstance(getattr(self, name), list | tuple | np.ndarray):
                raise TypeError(f"{name} must be a sequence, got {getattr(self, name)!r:.80}")
        orders = tuple(v.integer("orders", int(n) if isinstance(n, float | np.floating)
                                 and float(n).is_integer() else n, 1, 10_000)
                       for n in self.orders)
        amps = tuple(v.bounded("amplitudes", a, 1e-2, "m") for a in self.amplitudes)
        phases = tuple(v.real("phases", p, "rad") for p in (self.phases or (0.0,) * len(orders)))
        if not len(orders) == len(amps) == len(phases):
            raise ValueError("orders, amplitudes and phases must have the same length")
        object.__setattr__(self, "orders", orders)
        object.__setattr__(self, "amplitudes", amps)
        object.__setattr__(self, "phases", phases)
