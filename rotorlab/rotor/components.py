"""Rigid bodies carried by the shaft: discs, point masses, and unbalance masses."""

from __future__ import annotations

import math
from dataclasses import dataclass

from .. import _validate as v
from ..materials import STEEL, Material


@dataclass(frozen=True)
class Disc:
    """A rigid disc at a shaft node.

    Parameters
    ----------
    node : int
        Shaft node, ≥ 0 (the :class:`~rotorlab.rotor.model.Rotor` checks that it exists).
    mass : float
        Mass, kg, in [1e-21, 1e9].
    polar_inertia : float
        Polar moment of inertia Iₚ about the disc's centre, kg·m², 0 or in [1e-21, 1e9].
    diametral_inertia : float
        Diametral moment of inertia I_d about the disc's centre, kg·m², 0 or in
        [1e-21, 1e9].
    name : str
        Label (default "").

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range.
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
        """A cylindrical disc from its dimensions and material.

        A cylinder of ``width`` between ``inner_diameter`` and ``outer_diameter``:
        m = ρπ(D² − d²)w/4, Iₚ = m(D² + d²)/8, I_d = Iₚ/2 + m w²/12.

        Parameters
        ----------
        node : int
            Shaft node, ≥ 0.
        outer_diameter : float
            Outer diameter D, m, in [1e-28, 100].
        width : float
            Axial width w, m, in [1e-28, 100].
        inner_diameter : float, optional
            Bore d, m, ≥ 0 and smaller than ``outer_diameter``; default 0 (solid).
        material : Material, optional
            Material (its density ρ is used); default :data:`rotorlab.materials.STEEL`.
        name : str, optional
            Label (default "").

        Returns
        -------
        Disc
            The disc, its mass and inertias derived.

        Raises
        ------
        TypeError, ValueError
            If an argument has the wrong type or lies outside its range, or the derived mass or
            inertia lies outside the range of :class:`Disc` (the message names the dimensions).
        """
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
        """Inertia ratio Iₚ/I_d, dimensionless.

        2 for a thin disc, below 1 for a long drum; math.inf if I_d = 0.
        """
        return self.polar_inertia / self.diametral_inertia if self.diametral_inertia else math.inf


@dataclass(frozen=True)
class PointMass:
    """A translational mass at a shaft node (no rotary inertia).

    Parameters
    ----------
    node : int
        Shaft node, ≥ 0.
    mass : float
        Mass, kg, in [1e-21, 1e9].

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range.
    """

    node: int
    mass: float

    def __post_init__(self):
        v.integer("node", self.node, 0, None)
        v.bounded("mass", self.mass, v.MAX_MASS, "kg", kind="positive")


@dataclass(frozen=True)
class Unbalance:
    """An unbalance at a shaft node; it rotates with the shaft.

    Parameters
    ----------
    node : int
        Shaft node, ≥ 0.
    magnitude : float
        Mass × radius, kg·m, 0 or in [1e-21, 1e9].
    phase : float
        Angle of the unbalance at t = 0, rad, from +x towards +y (any finite value; default
        0).

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range.
    """

    node: int
    magnitude: float
    phase: float = 0.0

    def __post_init__(self):
        v.integer("node", self.node, 0, None)
        v.bounded("magnitude", self.magnitude, v.MAX_MASS, "kg·m")
        v.real("phase", self.phase, "rad")

    @classmethod
    def coerce(cls, item) -> Unbalance:
        """Accept an Unbalance or a tuple (node, magnitude[, phase]).

        Parameters
        ----------
        item : Unbalance, tuple or list
            An :class:`Unbalance`, or its fields (node, mass·radius in kg·m[, phase in rad]).

        Returns
        -------
        Unbalance
            ``item`` itself, or the Unbalance built from it.

        Raises
        ------
        TypeError
            If ``item`` is neither, or has the wrong number of entries.
        ValueError
            If a field lies outside its range.
        """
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
