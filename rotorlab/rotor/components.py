"""Rigid bodies carried by the shaft: discs, point masses, and unbalance masses."""

from __future__ import annotations

import math
from dataclasses import dataclass

from .. import _validate as v
from ..materials import STEEL, Material


@dataclass(frozen=True)
class Disc:
    """A rigid disc at shaft node ``node``.

    mass (kg), polar_inertia Iₚ and diametral_inertia I_d (kg·m², about the disc's centre).
    """

    node: int
    mass: float
    polar_inertia: float
    diametral_inertia: float
    name: str = ""

    def __post_init__(self):
        v.integer("node", self.node, 0, None)
        v.bounded("mass", self.mass, v.MAX_MASS, "kg", kind="positive")
        v.bounded("polar_inertia", self.polar_inertia, v.MAX_INERTIA, "kg·m²")
        v.bounded("diametral_inertia", self.diametral_inertia, v.MAX_INERTIA, "kg·m²")

    @classmethod
    def from_geometry(cls, node: int, outer_diameter: float, width: float,
                      inner_diameter: float = 0.0, material: Material = STEEL,
                      name: str = "") -> Disc:
        """A cylinder of ``width`` (m) between ``inner_diameter`` and ``outer_diameter`` (m):
        m = ρπ(D² − d²)w/4, Iₚ = m(D² + d²)/8, I_d = Iₚ/2 + m w²/12."""
        outer_diameter = v.bounded("outer_diameter", outer_diameter, v.MAX_LENGTH, "m",
                                   kind="positive")
        width = v.bounded("width", width, v.MAX_LENGTH, "m", kind="positive")
        inner_diameter = v.non_negative("inner_diameter", inner_diameter, "m")
        v.instance("material", material, Material, "rotorlab Material")
        if inner_diameter >= outer_diameter:
            raise ValueError(f"inner_diameter={inner_diameter:.6g} m: it must be smaller than "
                             f"outer_diameter={outer_diameter:.6g} m")
        m = material.density * math.pi * (outer_diameter**2 - inner_diameter**2) * width / 4.0
        ip = m * (outer_diameter**2 + inner_diameter**2) / 8.0
        try:
            return cls(node, m, ip, ip / 2.0 + m * width**2 / 12.0, name)
        except ValueError as exc:  # the derived mass or inertia out of range: say from what
            raise ValueError(f"outer_diameter={outer_diameter:.6g} m, width={width:.6g} m, "
                             f"inner_diameter={inner_diameter:.6g} m give a disc whose {exc}"
                             ) from None

    @property
    def inertia_ratio(self) -> float:
        """Iₚ/I_d: 2 for a thin disc, below 1 for a long drum."""
        return self.polar_inertia / self.diametral_inertia if self.diametral_inertia else math.inf


@dataclass(frozen=True)
class PointMass:
    """A translational mass (kg) at shaft node ``node`` (no rotary inertia)."""

    node: int
    mass: float

    def __post_init__(self):
        v.integer("node", self.node, 0, None)
        v.bounded("mass", self.mass, v.MAX_MASS, "kg", kind="positive")


@dataclass(frozen=True)
class Unbalance:
    """An unbalance at ``node``: ``magnitude`` = mass × radius (kg·m) at angle ``phase``
    (rad, from +x towards +y at t = 0). It rotates with the shaft."""

    node: int
    magnitude: float
    phase: float = 0.0

    def __post_init__(self):
        v.integer("node", self.node, 0, None)
        v.bounded("magnitude", self.magnitude, v.MAX_MASS, "kg·m")
        v.real("phase", self.phase, "rad")

    @classmethod
    def coerce(cls, item) -> Unbalance:
        """Accept an Unbalance or a tuple (node, magnitude[, phase])."""
        if isinstance(item, Unbalance):
            return item
        if not isinstance(item, list | tuple):
            raise TypeError(f"unbalance entries must be Unbalance or (node, mass·radius, "
                            f"phase), got {type(item).__name__} {item!r}")
        try:
            return cls(*item)
        except TypeError as exc:
            raise TypeError(
                f"unbalance entries must be Unbalance or (node, mass·radius, phase), got {item!r}"
            ) from exc
