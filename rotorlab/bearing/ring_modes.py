"""Natural frequencies of a bearing's parts taken as free elastic bodies, in closed form.

They show how far above a rotor's frequency range the rings and the balls of a bearing
resonate, and so why rotorlab (and the thesis behind it, §4.1.1) may take them rigid.

* A ring: the in-plane flexural (inextensional) modes of a free thin circular ring of mean
  radius R, bending stiffness EI and mass ρA per length (Hoppe 1871; Love, *Mathematical
  Theory of Elasticity* §293; Blevins, *Formulas for Natural Frequency and Mode Shape*,
  Table 9-2, "ring, in-plane bending"):

  .. math:: f_n = \\frac{1}{2\\pi}\\,\\frac{n(n^2-1)}{\\sqrt{n^2+1}}
            \\sqrt{\\frac{EI}{\\rho A R^4}}, \\qquad n = 2, 3, \\ldots

  (n = 0 and 1 are rigid-body motions). Each mode is a pair (cos nθ and sin nθ), as the
  finite-element tables of a real ring show. Thin means t/R ≪ 1: shear and rotary inertia,
  which the formula leaves out, lower the frequencies by a few per cent at t/R ≈ 0.2.
* A bearing ring as such a ring: :func:`bearing_rings` takes the section of each ring as a
  rectangle of the bearing's width and of the radial thickness at the bottom of its groove
  (outer ring: raceway to outside diameter; inner ring: bore to raceway). That is an
  *assumption*: a real ring has shoulders beside the groove, thicker than its bottom, so this
  section is the thinnest the ring has and its frequencies are estimates on the low side, of
  the right order and not more.
* A ball: the torsional modes of a free elastic sphere (Lamb 1882), which need only the
  shear-wave speed c_s = √(G/ρ): ω a / c_s = x, x a root of
  (n − 1) j_n(x) − x j_{n+1}(x) = 0 (j_n the spherical Bessel function), n ≥ 1. The lowest,
  n = 2, has x = 2.501. The spheroidal modes (Lamb's other family) need the full frequency
  equation and are not computed here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq
from scipy.special import spherical_jn

from .. import _validate as v
from ..materials import STEEL, Material
from .geometry import BallBearing

#: The highest mode number accepted. The thin-ring formula also needs the wavelength 2πR/n to
#: be long against the ring's thickness; for a bearing ring that holds for the first few n only.
MAX_ORDER = 1000


@dataclass(frozen=True)
class RingSection:
    """A ring of rectangular cross-section, for :func:`ring_flexural_frequencies`.

    Parameters
    ----------
    inner_radius, outer_radius : float
        Radii of the ring's bore and outside, m, 0 < inner_radius < outer_radius ≤ 100.
    width : float
        Axial width, m, in (0, 100].
    name : str, optional
        A label ("outer ring"), default "".

    Raises
    ------
    ValueError
        If a dimension is out of range, naming it and its value.
    """

    inner_radius: float
    outer_radius: float
    width: float
    name: str = ""

    def __post_init__(self):
        ri = v.bounded("inner_radius", self.inner_radius, v.MAX_LENGTH, "m", kind="positive")
        v.in_range("outer_radius", self.outer_radius, ri, v.MAX_LENGTH, "m", low_open=True)
        v.bounded("width", self.width, v.MAX_LENGTH, "m", kind="positive")

    @property
    def thickness(self) -> float:
        """Radial thickness t, m."""
        return self.outer_radius - self.inner_radius

    @property
    def mean_radius(self) -> float:
        """Radius R of the section's centroid (the ring's neutral circle), m."""
        return 0.5 * (self.inner_radius + self.outer_radius)

    @property
    def area(self) -> float:
        """Cross-section A = width × t, m²."""
        return self.width * self.thickness

    @property
    def second_moment(self) -> float:
        """Second moment of area for bending in the ring's plane, I = width·t³/12, m⁴."""
        return self.width * self.thickness**3 / 12.0


def _orders(orders) -> np.ndarray:
    values = np.atleast_1d(np.asarray(orders))
    if values.ndim != 1 or values.size == 0:
        raise ValueError(f"orders={orders!r}: a non-empty sequence of mode numbers n ≥ 2")
    return np.array([v.integer("orders", n, 2, MAX_ORDER) for n in values.tolist()],
                    dtype=float)


def ring_flexural_frequencies(section: RingSection, material: Material = STEEL, *,
                              orders=(2, 3, 4, 5)) -> np.ndarray:
    """In-plane flexural natural frequencies of a free thin ring, Hz.

    f_n = n(n² − 1)/(2π√(n² + 1)) · √(EI/(ρA R⁴)) (module notes; Blevins Table 9-2).

    Parameters
    ----------
    section : RingSection
        The ring: mean radius R, area A and second moment I of its section.
    material : Material, optional
        Young's modulus E and density ρ; default :data:`rotorlab.materials.STEEL`.
    orders : sequence of int, optional
        Mode numbers n (nodal diameters), each in [2, 1000]; default (2, 3, 4, 5).

    Returns
    -------
    ndarray
        One frequency per order, Hz (each a pair of modes, cos nθ and sin nθ).

    Raises
    ------
    TypeError
        If ``section`` is not a :class:`RingSection` or ``material`` not a Material.
    ValueError
        If an order is below 2 (n = 0, 1 are rigid-body motions) or above 1000.
    """
    v.instance("section", section, RingSection)
    v.instance("material", material, Material, "rotorlab.Material")
    n = _orders(orders)
    scale = math.sqrt(material.youngs_modulus * section.second_moment
                      / (material.density * section.area * section.mean_radius**4))
    return n * (n**2 - 1) / np.sqrt(n**2 + 1) * scale / (2 * math.pi)


def bearing_rings(bearing: BallBearing) -> tuple[RingSection, RingSection]:
    """The outer and the inner ring of ``bearing`` as rectangular sections (an assumption).

    Each ring's section is taken as a rectangle of the bearing's width and of the radial
    thickness at the bottom of its groove: outer ring from the outer raceway radius to the
    outside radius, inner ring from the bore radius to the inner raceway radius. A real ring
    is thicker at its shoulders, so these are its thinnest sections (module notes).

    Parameters
    ----------
    bearing : BallBearing
        A bearing with its boundary dimensions (``bore``, ``outside_diameter``, ``width``).

    Returns
    -------
    (RingSection, RingSection)
        The outer ring, the inner ring.

    Raises
    ------
    ValueError
        If the bearing lacks a boundary dimension, naming it.
    """
    v.instance("bearing", bearing, BallBearing)
    for name in ("bore", "outside_diameter", "width"):
        if getattr(bearing, name) is None:
            raise ValueError(f"bearing.{name}=None: the ring sections need the bearing's "
                             "boundary dimensions (bore, outside_diameter, width)")
    outer = RingSection(0.5 * bearing.outer_race_diameter, 0.5 * bearing.outside_diameter,
                        bearing.width, name="outer ring")
    inner = RingSection(0.5 * bearing.bore, 0.5 * bearing.inner_race_diameter, bearing.width,
                        name="inner ring")
    return outer, inner


def _torsional_equation(n: int):
    return lambda x: (n - 1) * spherical_jn(n, x) - x * spherical_jn(n + 1, x)


def sphere_torsional_roots(order: int = 2, count: int = 1) -> np.ndarray:
    """The first ``count`` positive roots x of (n − 1) j_n(x) − x j_{n+1}(x) = 0.

    x = ω a / c_s of the torsional modes of order n of a free elastic sphere of radius a
    (Lamb 1882); the roots are bracketed on a fine grid and refined by Brent's method.

    Parameters
    ----------
    order : int, optional
        n, in [1, 50]; default 2 (n = 1 is a rotation about a diameter, its lowest root
        the first zero of j_2).
    count : int, optional
        How many roots, in [1, 50]; default 1.

    Returns
    -------
    ndarray
        (count,) roots, increasing, dimensionless.

    Raises
    ------
    ValueError
        If ``order`` or ``count`` is out of range.
    """
    n = v.integer("order", order, 1, 50)
    k = v.integer("count", count, 1, 50)
    g = _torsional_equation(n)
    grid = np.linspace(1e-3, n + 4.0 * (k + 2) * math.pi, 40 * (n + 4 * (k + 2)))
    values = g(grid)
    roots = [brentq(g, a, b, xtol=1e-14) for a, b, ga, gb in
             zip(grid[:-1], grid[1:], values[:-1], values[1:], strict=True) if ga * gb < 0]
    return np.array(roots[:k])


def sphere_torsional_frequencies(diameter: float, material: Material = STEEL, *,
                                 order: int = 2, count: int = 1) -> np.ndarray:
    """Torsional natural frequencies of a free elastic sphere (a ball), Hz.

    f = x c_s / (2π a), c_s = √(G/ρ) the shear-wave speed, a the radius and x a root of
    :func:`sphere_torsional_roots` (module notes). Each is (2n + 1)-fold degenerate.

    Parameters
    ----------
    diameter : float
        Ball diameter, m, in (0, 100].
    material : Material, optional
        Shear modulus G = E/(2(1 + ν)) and density ρ; default STEEL.
    order, count : int, optional
        As in :func:`sphere_torsional_roots`; default the lowest mode (n = 2, one root).

    Returns
    -------
    ndarray
        (count,) frequencies, Hz.

    Raises
    ------
    ValueError
        If ``diameter``, ``order`` or ``count`` is out of range.
    """
    d = v.bounded("diameter", diameter, v.MAX_LENGTH, "m", kind="positive")
    v.instance("material", material, Material, "rotorlab.Material")
    shear_speed = math.sqrt(material.shear_modulus / material.density)
    return sphere_torsional_roots(order, count) * shear_speed / (math.pi * d)


__all__ = ["RingSection", "bearing_rings", "ring_flexural_frequencies",
           "sphere_torsional_frequencies", "sphere_torsional_roots"]
