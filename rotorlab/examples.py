"""Canonical models shared by tests, benchmarks, notebooks and apps."""

from __future__ import annotations

from . import _validate as v
from .bearing import BallBearing, bearing
from .materials import Material
from .rotor import Disc, JeffcottRotor, Joint, LinearBearing, OverhungDisc, Rotor, ShaftSection
from .rotor.materials import SHAFT_STEEL


def bearing_6206() -> BallBearing:
    """The thesis's 6206 deep-groove bearing.

    Returns
    -------
    BallBearing
        The catalogue 6206 (``rotorlab.bearing("6206")``, C3 clearance), SI units.
    """
    return bearing("6206")


def jeffcott(**overrides) -> JeffcottRotor:
    """A Jeffcott rotor of the size of the thesis rig.

    10 kg disc, k_s = 4 MN/m (critical speed ≈ 632 rad/s ≈ 100 Hz), 2 % damping, 0.1 mm
    eccentricity, rigid supports.

    Parameters
    ----------
    **overrides
        ``mass`` (kg), ``shaft_stiffness`` (N/m), ``damping_ratio`` (dimensionless) and any
        other field of :class:`~rotorlab.rotor.JeffcottRotor` (``eccentricity`` in m,
        ``support_stiffness_x``/``_y`` in N/m), within the ranges of
        :meth:`~rotorlab.rotor.JeffcottRotor.from_damping_ratio`.

    Returns
    -------
    JeffcottRotor
        The rotor.

    Raises
    ------
    TypeError, ValueError
        If an override is unknown, of the wrong type or outside its range.
    """
    base = dict(mass=10.0, shaft_stiffness=4e6, damping_ratio=0.02)
    base.update(overrides)
    zeta = base.pop("damping_ratio")
    m, k = base.pop("mass"), base.pop("shaft_stiffness")
    return JeffcottRotor.from_damping_ratio(m, k, zeta, **base)


def friswell_two_disc(n_elements: int = 6, kyy: float = 1e6, *, damping: float = 0.0) -> Rotor:
    """Friswell, Penny, Garvey & Lees (2010), Examples 5.9.1 and 5.9.2.

    A 1.5 m steel shaft Ø50 mm, discs Ø280 × 70 mm at 0.5 m and Ø350 × 70 mm at 1.0 m,
    bearings of 1 MN/m (horizontal) at both ends; Example 5.9.1 is isotropic (kyy = 1 MN/m),
    5.9.2 has kyy = 0.8 MN/m.

    Parameters
    ----------
    n_elements : int, optional
        Shaft elements, in [3, 3000] and a multiple of 3 (discs at thirds); default 6.
    kyy : float, optional
        Vertical stiffness of each bearing, N/m, 0 or in [1e-15, 1e15]; default 1e6.
    damping : float, optional
        Damping of each bearing in both directions, N·s/m, 0 or in [1e-15, 1e15]; default 0.

    Returns
    -------
    Rotor
        The rotor, on :class:`~rotorlab.rotor.LinearBearing` supports.

    Raises
    ------
    TypeError, ValueError
        If an argument is of the wrong type or outside its range.
    """
    n_elements = v.integer("n_elements", n_elements, 3, 3000)
    if n_elements % 3:
        raise ValueError(f"n_elements={n_elements}: it must be a multiple of 3 (discs at thirds)")
    shaft = [ShaftSection(1.5, 0.05, material=SHAFT_STEEL, n_elements=n_elements)]
    discs = [Disc.from_geometry(n_elements // 3, 0.28, 0.07, 0.05, SHAFT_STEEL),
             Disc.from_geometry(2 * n_elements // 3, 0.35, 0.07, 0.05, SHAFT_STEEL)]
    supports = [LinearBearing(0, 1e6, kyy, cxx=damping), LinearBearing(n_elements, 1e6, kyy,
                                                                        cxx=damping)]
    return Rotor(shaft, discs, supports, name="Friswell Example 5.9.1/5.9.2")


def friswell_overhung(n_elements: int = 6) -> Rotor:
    """Friswell et al. (2010), Example 5.9.9.

    A 1.5 m shaft Ø50 mm on bearings of 10 MN/m at 0 and 1.0 m, disc Ø350 × 70 mm at the
    free end (1.5 m).

    Parameters
    ----------
    n_elements : int, optional
        Shaft elements, in [3, 3000] and a multiple of 3; default 6.

    Returns
    -------
    Rotor
        The rotor.

    Raises
    ------
    TypeError, ValueError
        If ``n_elements`` is not such an integer.
    """
    n_elements = v.integer("n_elements", n_elements, 3, 3000)
    if n_elements % 3:
        raise ValueError(f"n_elements={n_elements}: it must be a multiple of 3")
    shaft = [ShaftSection(1.5, 0.05, material=SHAFT_STEEL, n_elements=n_elements)]
    disc = Disc.from_geometry(n_elements, 0.35, 0.07, 0.05, SHAFT_STEEL)
    supports = [LinearBearing(0, 10e6), LinearBearing(2 * n_elements // 3, 10e6)]
    return Rotor(shaft, [disc], supports, name="Friswell Example 5.9.9")


#: steel of the ROSS comparison (issue 3): E = 211 GPa, ν = 0.3, ρ = 7810 kg/m³
BENCH_STEEL = Material(youngs_modulus=211e9, poisson_ratio=0.3, density=7810.0,
                       name="steel (ROSS comparison)")


def overhung_rotor(n_elements: int | None = 20, bearing_stiffness: float = 1e8,
                   bearing_damping: float = 100.0, disc_diameter: float = 0.25,
                   disc_width: float = 0.02, overhang: float = 0.15, *,
                   rigid_bearings: bool = False) -> Rotor:
    """The rotor of the ROSS comparison: a steel shaft on two bearings with an overhung disc.

    A 30 mm shaft of :data:`BENCH_STEEL`, 0.35 m + ``overhang`` long (500 mm by default), on
    two bearings 300 mm apart (at 50 and 350 mm) with a rigid steel disc (Ø250 × 20 mm by
    default) ``overhang`` beyond the second bearing at the shaft's end. The mesh puts nodes at
    the bearings and the disc: ``n_elements`` equal elements over the whole shaft, or, with
    ``n_elements=None``, elements of about 25 mm in each span, which fits any overhang (the
    gyroscopic app's slider) and with the default overhang is the 20-element mesh.

    Parameters
    ----------
    n_elements : int or None, optional
        Shaft elements, in [1, 3000], such that nodes fall at 50 and 350 mm; None: about
        25 mm per element in each span. Default 20.
    bearing_stiffness : float, optional
        Stiffness of each isotropic bearing, N/m, 0 or in [1e-15, 1e15]; default 1e8.
    bearing_damping : float, optional
        Damping of each bearing in both directions, N·s/m, 0 or in [1e-15, 1e15]; default 100.
    disc_diameter : float, optional
        m, in [1e-28, 100] (a solid disc); default 0.25.
    disc_width : float, optional
        m, in [1e-28, 100]; default 0.02.
    overhang : float, optional
        Second bearing to the shaft's end (the disc), m, in [1e-28, 100] (and at least the
        1e-6 m of a shaft section); default 0.15.
    rigid_bearings : bool, optional
        Pinned joints instead of the bearings (translations fixed, tilts free), the
        stiff-bearing limit; the bearing arguments are then unused. Default False.

    Returns
    -------
    Rotor
        The rotor, the disc at the last node.

    Raises
    ------
    TypeError, ValueError
        If an argument is of the wrong type or outside its range, or no nodes fall at the
        bearings.
    """
    overhang = v.bounded("overhang", overhang, v.MAX_LENGTH, "m", kind="positive")
    rigid_bearings = v.flag("rigid_bearings", rigid_bearings)
    first, second = 0.05, 0.35  # bearing positions, m
    lengths = (first, second - first, overhang)
    if n_elements is None:
        element = 0.025  # m: the element length of the 20 elements over 500 mm
        counts = [max(1, round(length / element)) for length in lengths]
    else:
        n_elements = v.integer("n_elements", n_elements, 1, 3000)
        element = (second + overhang) / n_elements
        n_b0, n_b1 = round(first / element), round(second / element)
        if (n_b0 == 0 or n_b1 >= n_elements or abs(n_b0 * element - first) > 1e-9
                or abs(n_b1 * element - second) > 1e-9):
            raise ValueError(f"n_elements={n_elements}: no nodes fall at the bearings 50 mm "
                             f"and 350 mm; choose a mesh whose element length divides both")
        counts = [n_b0, n_b1 - n_b0, n_elements - n_b1]
    # one section per span (a uniform shaft: the matrices are those of one section)
    shaft = [ShaftSection(length, 0.03, material=BENCH_STEEL, n_elements=n)
             for length, n in zip(lengths, counts, strict=True)]
    n_first, n_second = counts[0], counts[0] + counts[1]
    disc = Disc.from_geometry(sum(counts), disc_diameter, disc_width, 0.0, BENCH_STEEL)
    if rigid_bearings:
        supports = [Joint("spherical", n_first), Joint("spherical", n_second)]
    else:
        supports = [LinearBearing(n_first, bearing_stiffness, cxx=bearing_damping),
                    LinearBearing(n_second, bearing_stiffness, cxx=bearing_damping)]
    return Rotor(shaft, [disc], supports, name="overhung rotor")


def overhung_disc(length: float = 0.3, diameter: float = 0.03, disc_diameter: float = 0.25,
                  disc_width: float = 0.02) -> OverhungDisc:
    """Closed-form overhung disc on a massless steel cantilever (Euler–Bernoulli).

    Shaft and disc of :data:`BENCH_STEEL`; the disc is solid.

    Parameters
    ----------
    length : float, optional
        Cantilever length, m, in [1e-6, 100]; default 0.3.
    diameter : float, optional
        Shaft diameter, m (sets EI = E π d⁴/64, which must lie in [1e-15, 1e15] N·m²);
        default 0.03.
    disc_diameter : float, optional
        m, in [1e-28, 100]; default 0.25.
    disc_width : float, optional
        m, in [1e-28, 100]; default 0.02.

    Returns
    -------
    OverhungDisc
        The closed-form model.

    Raises
    ------
    TypeError, ValueError
        If a derived quantity (EI, disc mass or inertia) or a dimension is out of range.
    """
    import math

    ei = BENCH_STEEL.youngs_modulus * math.pi * diameter**4 / 64.0
    d = Disc.from_geometry(0, disc_diameter, disc_width, 0.0, BENCH_STEEL)
    return OverhungDisc(length, ei, d.mass, d.polar_inertia, d.diametral_inertia)
