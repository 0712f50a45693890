"""Localised and distributed bearing defects."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _validate as v

SPALL_PLACES = ("outer", "inner", "ball")


@dataclass(frozen=True)
class Spall:
    """A localised spall on a race or a ball.

    As a ball crosses it the ball's centre can drop only as far as the edges allow,
    R − √(R² − s²) at distance s from the nearer edge (R the ball radius), and at most
    ``depth``: a gradual entry and a sharp strike at the exit edge, with the finite ball size
    accounted for. The simulations also check that it fits: narrower than its race's
    circumference, or than half the ball's.

    Parameters
    ----------
    place : {"outer", "inner", "ball"}
        "outer" race (fixed in space), "inner" race (turns with the shaft) or a "ball"
        (ball 0; turns with the ball's spin and strikes both races).
    width : float
        Arc length along the rolling direction, m, in [1e-30, 1].
    depth : float
        Depth, m, 0 or in [1e-32, 1e-2].
    angle : float, optional
        Where the spall starts, rad, any finite value: on the outer race from +x, on the
        inner race from +x at t = 0, on the ball from the outward radial direction at t = 0;
        default −π/2.

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range.
    """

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
    """Race waviness: the radial profile Σ aₙ cos(n φ + φₙ) of one race.

    The fields are stored as tuples (``orders`` of int, the others of float).

    Parameters
    ----------
    place : {"outer", "inner"}
        The race.
    orders : sequence of int
        The lobe counts n per turn (a list, tuple or array), each an integer in
        [1, 10000] (integral floats accepted).
    amplitudes : sequence of float
        aₙ, m, each 0 or in [1e-32, 1e-2].
    phases : sequence of float or None, optional
        φₙ, rad, finite; None or empty (default): all 0.

    Raises
    ------
    TypeError
        If ``orders``, ``amplitudes`` or ``phases`` is not a sequence, or an entry has the
        wrong type.
    ValueError
        If an entry lies outside its range, or the sequences differ in length.
    """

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
