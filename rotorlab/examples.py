"""Canonical models shared by tests, benchmarks, notebooks and apps."""

from __future__ import annotations

from . import _validate as v
from .bearing import BallBearing, bearing
from .materials import Material
from .rotor import Disc, JeffcottRotor, LinearBearing, OverhungDisc, Rotor, ShaftSection
from .rotor.materials import SHAFT_STEEL


def bearing_6206() -> BallBearing:
    """The thesis's 6206 deep-groove bearing."""
    return bearing("6206")


def jeffcott(**overrides) -> JeffcottRotor:
    """A Jeffcott rotor of the size of the thesis rig: 10 kg disc, k_s = 4 MN/m (critical
    speed ≈ 632 rad/s ≈ 100 Hz), 2 % damping, 0.1 mm eccentricity, rigid supports."""
    base = dict(mass=10.0, shaft_stiffness=4e6, damping_ratio=0.02)
    base.update(overrides)
    zeta = base.pop("damping_ratio")
    m, k = base.pop("mass"), base.pop("shaft_stiffness")
    return JeffcottRotor.from_damping_ratio(m, k, zeta, **base)


def friswell_two_disc(n_elements: int = 6, kyy: float = 1e6, *, damping: float = 0.0) -> Rotor:
    """Friswell, Penny, Garvey & Lees (2010), Example 5.9.1 (isotropic, kyy = 1 MN/m) and
    5.9.2 (kyy = 0.8 MN/m): a 1.5 m steel shaft Ø50 mm, discs Ø280 × 70 mm at 0.5 m and
    Ø350 × 70 mm at 1.0 m, bearings of 1 MN/m at both ends. ``n_elements`` must be a
    multiple of 3."""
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
    """Friswell et al. (2010), Example 5.9.9: 1.5 m shaft Ø50 mm on bearings of 10 MN/m at
    0 and 1.0 m, disc Ø350 × 70 mm at the free end (1.5 m). ``n_elements`` a multiple of 3."""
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


def overhung_rotor(n_elements: int = 20, bearing_stiffness: float = 1e8,
                   bearing_damping: float = 100.0, disc_diameter: float = 0.25,
                   disc_width: float = 0.02, overhang: float = 0.15) -> Rotor:
    """A 30 mm steel shaft, 500 mm long, on two bearings 300 mm apart (at 50 and 350 mm) with
    a rigid steel disc Ø250 × 20 mm ``overhang`` beyond the second bearing at the shaft's
    end (the rotor of the ROSS comparison). The mesh puts nodes at the bearings."""
    n_elements = v.integer("n_elements", n_elements, 1, 3000)
    overhang = v.bounded("overhang", overhang, v.MAX_LENGTH, "m", kind="positive")
    length = 0.35 + overhang
    element = length / n_elements
    n_b0, n_b1 = round(0.05 / element), round(0.35 / element)
    if abs(n_b0 * element - 0.05) > 1e-9 or abs(n_b1 * element - 0.35) > 1e-9:
        raise ValueError(f"n_elements={n_elements}: no nodes fall at the bearings 50 mm and "
                         f"350 mm; choose a mesh whose element length divides both")
    shaft = [ShaftSection(length, 0.03, material=BENCH_STEEL, n_elements=n_elements)]
    disc = Disc.from_geometry(n_elements, disc_diameter, disc_width, 0.0, BENCH_STEEL)
    supports = [LinearBearing(n_b0, bearing_stiffness, cxx=bearing_damping),
                LinearBearing(n_b1, bearing_stiffness, cxx=bearing_damping)]
    return Rotor(shaft, [disc], supports, name="overhung rotor")


def overhung_disc(length: float = 0.3, diameter: float = 0.03, disc_diameter: float = 0.25,
                  disc_width: float = 0.02) -> OverhungDisc:
    """Closed-form overhung disc on a massless steel cantilever (Euler–Bernoulli)."""
    import math

    ei = BENCH_STEEL.youngs_modulus * math.pi * diameter**4 / 64.0
    d = Disc.from_geometry(0, disc_diameter, disc_width, 0.0, BENCH_STEEL)
    return OverhungDisc(length, ei, d.mass, d.polar_inertia, d.diametral_inertia)


# --- the thesis test rig -------------------------------------------------------------------

#: Natural frequencies of the rig in Hz: measured (thesis Table 6.1) and predicted by the
#: thesis's own models (Tables 4.9, 4.10, 6.1); modes: 1st bending horizontal and vertical,
#: torsion, 2nd bending horizontal and vertical.
THESIS_MODES = ("1st bending H", "1st bending V", "torsion", "2nd bending H", "2nd bending V")
THESIS_FREQUENCIES = {
    "measured": (27.21, 31.35, 44.72, 169.27, 174.48),
    "cylindrical": (41.59, 41.59, 45.59, 204.5, 204.5),
    "spherical": (37.09, 37.09, 45.59, 196.1, 196.1),
    "ball-bearing": (33.27, 34.21, 44.54, 183.32, 185.21),
    "improved": (28.36, 30.25, 45.82, 167.73, 174.65),
}

#: Dimensions the thesis text does not give (they are only in its missing figures), chosen
#: here and written down. The shaft (Ø30 mm, a Ø35 mm rabbet beside the first bearing) runs
#: from the pulley end (z = 0) through bearing A (z = 60 mm) and bearing B (160 mm) to the
#: disc at its free end. The span, the overhang and the disc thickness were chosen so that
#: rotorlab's cylindrical- and spherical-joint models land within 3 % of the thesis's own
#: primitive-joint predictions (Table 4.9); the disc diameter (250 mm) is the smallest that
#: holds the 12 holes of Ø12 mm on a 100 mm radius with a rim. The pulley (Ø300 mm) is taken
#: as a light-alloy V-belt pulley of 2.0 kg (radius of gyration 87 mm) whose hub sits 60 mm
#: from bearing A: with a 3.5 kg cast-iron pulley 100 mm out, no housing, belt or bushing
#: stiffness brings the second horizontal bending mode within 4 % of the measured 169 Hz
#: (the pulley's overhang sets that mode). The housings (SKF SNL 206) weigh 1.4 kg above
#: their bolts. The belt pulls the pulley down towards the motor with 300 N: two strands at a
#: static tension of 150 N, the usual order for one V-belt of this size (the thesis sets the
#: tension with its motor's coaster mechanism but gives no value). Without a pull the
#: overhung disc levers the pulley end up against the belt spring, and bearing A floats in
#: its clearance, unloaded: no stiffness to linearise and a rattling run-up.
RIG_DIMENSIONS = dict(
    lead=0.060,          # pulley end to bearing A, m
    span=0.100,          # bearing A to bearing B, m
    overhang=0.2343,     # bearing B to the disc, m
    rabbet=0.020,        # length of the Ø35 mm shoulder beside bearing A, m
    disc_diameter=0.250,
    disc_width=0.0566,
    hole_radius=0.100,   # unbalance holes on this radius, m
    pulley_mass=2.0,     # kg
    pulley_polar_inertia=0.015,  # kg·m²
    housing_mass=1.4,    # kg
    belt_pull=300.0,     # N, static pull of the belt on the pulley, downwards
)

#: Parameters of the improved model, the ones model updating adjusts: housing stiffness
#: (horizontal x, vertical y, N/m), belt stiffness (vertical, N/m) and the tilt ("bushing")
#: stiffness of each ball bearing (N·m/rad). These defaults are a starting guess.
RIG_PARAMETERS = dict(housing_kx=2.0e7, housing_ky=6.0e7, belt_stiffness=2.0e5,
                      tilt_stiffness=2.0e3)

#: The improved model's parameters after updating against the measured frequencies
#: (:func:`fit_thesis_rig` from RIG_PARAMETERS, rounded to two digits): within 1.2 % of
#: thesis Table 6.1 on all five modes. The horizontal housing ends on its upper bound: next
#: to the bearings' own horizontal stiffness (3e6 and 2e7 N/m under their static loads with
#: C3 clearance) it is rigid, and the frequencies no longer tell its value. The stiff belt
#: holds the pulley end: bearing A, between it and the overhung disc's bearing B, carries
#: only ~14 N (B ~455 N). The run-up simulation uses these.
RIG_FITTED = dict(housing_kx=1.0e9, housing_ky=6.2e7, belt_stiffness=3.8e6,
                  tilt_stiffness=3.3e4)

RIG_VARIANTS = ("cylindrical", "spherical", "ball-bearing", "improved")


def thesis_rig(variant: str = "improved", *, clearance: float | None = None, **parameters):
    """The thesis test rig as a lateral Rotor and its TorsionalModel.

    ``variant``: "cylindrical" / "spherical" joints at the bearings (no pulley: the thesis's
    primitive models), "ball-bearing" (two 6206 bearings linearised from their geometry,
    clearance and static load, with the tilting bushing, outer rings fixed), "improved"
    (ball bearings on anisotropic SNL 206 housings, the pulley's mass and inertia, a
    vertical belt spring and the belt's pull; the bearings' loads from the nonlinear static
    solution with all of these). ``parameters`` override :data:`RIG_PARAMETERS`;
    ``clearance`` (m) overrides the 6206's C3 clearance. Returns (rotor, torsional_model,
    nodes) with nodes a dict of the pulley, bearing and disc node numbers. All assumed
    dimensions: :data:`RIG_DIMENSIONS`."""
    return _thesis_rig(variant, clearance, parameters, on_housings=True)


def _thesis_rig(variant, clearance, parameters, *, on_housings):
    """:func:`thesis_rig`; with ``on_housings`` False the improved rig keeps its two
    BallBearingSupport (loads solved with the housings) instead of housing-mounted linear
    bearings: the rotor :func:`thesis_rig_for_simulation` needs, from the same solution."""
    from .linear import linearise_ball_bearings
    from .materials import STEEL
    from .rotor import Belt, Housing, Joint, TorsionalModel
    from .rotor.supports import BallBearingSupport

    v.choice("variant", variant, RIG_VARIANTS)
    unknown = set(parameters) - set(RIG_PARAMETERS)
    if unknown:
        raise ValueError(f"unknown rig parameters {sorted(unknown)}; "
                         f"known: {sorted(RIG_PARAMETERS)}")
    par = {**RIG_PARAMETERS, **parameters}
    for name, value in par.items():  # N/m or N·m/rad: from a slack spring to a rigid one
        v.in_range(name, v.positive(name, value), 1.0, v.MAX_COEFFICIENT)
    dim = RIG_DIMENSIONS
    shaft = [
        ShaftSection(dim["lead"], 0.030, material=STEEL, n_elements=5),
        ShaftSection(dim["rabbet"], 0.035, material=STEEL, n_elements=1),
        ShaftSection(dim["span"] - dim["rabbet"], 0.030, material=STEEL, n_elements=4),
        ShaftSection(dim["overhang"], 0.030, material=STEEL, n_elements=10),
    ]
    n_a, n_b, n_disc = 5, 10, 20
    disc = Disc.from_geometry(n_disc, dim["disc_diameter"], dim["disc_width"], 0.030, STEEL,
                              name="disc")
    nodes = dict(pulley=0, bearing_a=n_a, bearing_b=n_b, disc=n_disc)
    drive_clamp = 1e9  # N·m/rad: the primitive models prescribe the drive's rotation
    if variant in ("cylindrical", "spherical"):
        rotor = Rotor(shaft, [disc], [Joint(variant, n_a), Joint(variant, n_b)],
                      name=f"thesis rig, {variant} joints")
        return rotor, TorsionalModel(rotor, springs={0: drive_clamp}), nodes
    b6206 = bearing("6206") if clearance is None else bearing("6206", clearance=clearance)
    supports = [BallBearingSupport(n_a, b6206, tilt_stiffness=par["tilt_stiffness"]),
                BallBearingSupport(n_b, b6206, tilt_stiffness=par["tilt_stiffness"])]
    discs = [disc]
    if variant == "ball-bearing":
        rotor = linearise_ball_bearings(Rotor(shaft, discs, supports,
                                              name="thesis rig, ball bearings"))
        return rotor, TorsionalModel(rotor, springs={0: drive_clamp}), nodes
    pulley_m, pulley_j = dim["pulley_mass"], dim["pulley_polar_inertia"]
    discs.append(Disc(0, pulley_m, pulley_j, 0.5 * pulley_j, name="pulley"))
    belt = Belt(0, par["belt_stiffness"], pull=dim["belt_pull"], name="belt")
    rotor = Rotor(shaft, discs, supports + [belt], name="thesis rig, improved")
    # the bearings' static loads, solved with the housings' compliance in series: with a
    # stiff belt the rotor is statically indeterminate, and the micrometres a housing gives
    # move the load split (the run-up's nonlinear static state must find the same loads)
    housing = (par["housing_kx"], par["housing_ky"], dim["housing_mass"])
    rotor = linearise_ball_bearings(rotor, housings={n_a: housing, n_b: housing})
    belt_torsion = par["belt_stiffness"] * 0.150**2  # belt spring at the pulley radius
    if not on_housings:
        return rotor, TorsionalModel(rotor, springs={0: belt_torsion}), nodes
    final = []
    for s in rotor.supports:
        if isinstance(s, BallBearingSupport):
            final.append(Housing(s.as_linear(), dim["housing_mass"], par["housing_kx"],
                                 par["housing_ky"], name=f"SNL 206 at node {s.node}"))
        else:
            final.append(s)
    rotor = rotor.with_supports(final)
    return rotor, TorsionalModel(rotor, springs={0: belt_torsion}), nodes


def thesis_rig_frequencies(variant: str = "improved", **parameters):
    """The five modes of :data:`THESIS_MODES` (Hz) of :func:`thesis_rig`: first and second
    bending, horizontal and vertical, and the first torsional mode."""
    import numpy as np

    from .linear import modal, torsional_modes
    from .linear.updating import bending_frequencies

    rotor, torsion, _ = thesis_rig(variant, **parameters)
    horizontal, vertical = bending_frequencies(modal(rotor, 0.0, n_modes=12))
    t = torsional_modes(torsion, n_modes=1).frequencies_hz[0]
    return np.array([horizontal[0], vertical[0], t, horizontal[1], vertical[1]])


#: Physical bounds for updating the improved rig model: housings from a soft pedestal to a
#: near-rigid block (N/m), belt from slack to a stiff flat belt (N/m), bushing tilt from free
#: to nearly clamped (N·m/rad).
RIG_BOUNDS = dict(housing_kx=(1e6, 1e9), housing_ky=(1e6, 1e9), belt_stiffness=(1e4, 1e7),
                  tilt_stiffness=(1e1, 1e6))


def fit_thesis_rig(measured=None, initial=None, bounds=None):
    """Model updating of the improved rig against the measured frequencies (thesis Table
    6.1): housing stiffness x and y, belt stiffness and bearing tilt stiffness."""
    from .linear.updating import update_model

    target = THESIS_FREQUENCIES["measured"] if measured is None else measured
    return update_model(lambda p: thesis_rig_frequencies("improved", **p), target,
                        dict(initial or RIG_PARAMETERS), dict(bounds or RIG_BOUNDS))


def thesis_rig_for_simulation(**parameters):
    """The improved rig for :func:`rotorlab.sim.simulate_rotor`: the rotor with its two 6206
    :class:`BallBearingSupport` bearings (static loads set), the pulley and the belt, and the
    {node: HousingModel} of the two SNL 206 housings. Returns (rotor, housings, nodes).
    The parameters default to the updated ones, :data:`RIG_FITTED`."""
    from .sim.pack import HousingModel

    parameters = {**RIG_FITTED, **parameters}
    par = {**RIG_PARAMETERS, **parameters}
    # the same static solution as thesis_rig("improved"): the bearings keep their loads
    rotor, _, nodes = _thesis_rig("improved", None, parameters, on_housings=False)
    mass, kx, ky = RIG_DIMENSIONS["housing_mass"], par["housing_kx"], par["housing_ky"]
    damping = (0.02 * 2 * (kx * mass) ** 0.5, 0.02 * 2 * (ky * mass) ** 0.5)  # 2 % of critical
    housings = {nodes[name]: HousingModel(mass, kx, ky, *damping)
                for name in ("bearing_a", "bearing_b")}
    return rotor, housings, nodes


def rig_unbalance(mass: float, nodes: dict | None = None, phase: float = 0.0):
    """An unbalance mass (kg; the thesis used 0.030 and 0.066) in a hole of the disc, on the
    100 mm radius, as (node, kg·m, phase). A mass heavier than the disc is refused."""
    from .rotor import Disc

    v.positive("mass", mass, "kg")
    phase = v.real("phase", phase, "rad")
    disc = Disc.from_geometry(0, RIG_DIMENSIONS["disc_diameter"], RIG_DIMENSIONS["disc_width"],
                              0.030)
    if mass >= disc.mass:
        raise ValueError(f"mass={mass:.6g} kg: an unbalance mass must be lighter than the disc "
                         f"({disc.mass:.3g} kg)")
    node = (nodes or {"disc": 20})["disc"]
    return (node, mass * RIG_DIMENSIONS["hole_radius"], phase)


#: The belt ratio of the rig's drive: a Ø300 mm pulley driven by the Ø27.3 mm motor shaft
#: (thesis §5: "about 11.0"; the 11× order of its measured spectra).
RIG_BELT_RATIO = 300.0 / 27.3


def rig_motor(force: float = 20.0, speed: float = 1200.0 * 2 * 3.141592653589793 / 60.0):
    """The drive motor as a :class:`rotorlab.sim.MotorExcitation` on the rig's pulley: a
    vertical (belt-direction) force at the belt ratio (≈ 11×) of the shaft speed, ``force``
    N at the shaft speed ``speed`` rad/s (default 20 N at 1200 rpm, an assumption — the
    thesis does not measure it), growing with the square of the speed."""
    from .sim.rotor_sim import MotorExcitation

    return MotorExcitation(0, force, speed, order=RIG_BELT_RATIO)
