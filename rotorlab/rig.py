"""The thesis test rig: its measured and predicted frequencies, its model in every variant,
the fit of its uncertain parameters, and the run-up model.

The rig (the M.Sc. thesis behind rotorlab, §4.2 and §5) is a Ø30 mm steel shaft driven by a
belt at one end through a Ø300 mm pulley, carried by two 6206 deep-groove ball bearings in
SKF SNL 206 plummer-block housings, with a Ø250 mm steel disc overhung at the other end.
Its text gives the bearings, the shaft diameter, the disc's unbalance holes and the measured
natural frequencies, but the drawings with the lengths are missing. This docstring is the one
place where every value rotorlab had to assume is written down with its reason; the
numbers themselves are in :data:`RIG_DIMENSIONS`, :data:`RIG_PARAMETERS` and
:data:`RIG_HOUSING_DAMPING_RATIO`.

Geometry (:data:`RIG_DIMENSIONS`)
    The shaft runs from the pulley end (z = 0) through bearing A (``lead`` = 60 mm) and
    bearing B (``lead + span`` = 160 mm) to the disc at its free end (``overhang`` =
    234.3 mm beyond B); a Ø35 mm ``rabbet`` (shoulder) of 20 mm sits beside bearing A. The
    span, the overhang and the disc width (``disc_width`` = 56.6 mm) were chosen so that
    rotorlab's cylindrical- and spherical-joint models land within 3 % of the thesis's own
    primitive-joint predictions (its Table 4.9). The disc diameter (250 mm) is the smallest
    that holds the thesis's 12 unbalance holes of Ø12 mm on the ``hole_radius`` of 100 mm
    with a rim.
Pulley
    A light-alloy V-belt pulley of 2.0 kg (``pulley_mass``; polar inertia 0.015 kg·m², a
    radius of gyration of 87 mm) whose hub sits at the shaft's end, 60 mm from bearing A.
    With a 3.5 kg cast-iron pulley 100 mm out, no housing, belt or bushing stiffness brings
    the second horizontal bending mode within 4 % of the measured 169 Hz: the pulley's
    overhang sets that mode.
Housings
    SKF SNL 206 housings weigh 1.4 kg above their bolts (``housing_mass``). Their stiffness
    on the bench is not known (the thesis estimates a range from hammer tests, §5.2): it is
    one of the fitted parameters. Their damping is 2 % of critical for the housing's mass
    on each spring (:data:`RIG_HOUSING_DAMPING_RATIO`; the thesis measured none, 2 % is the
    order of a bolted steel joint). One :class:`~rotorlab.rotor.Housing` object carries both
    bearings in the linear model and in the run-up simulation alike.
Belt
    The belt pulls the pulley down towards the motor with 300 N (``belt_pull``): two strands
    at a static tension of 150 N, the usual order for one V-belt of this size (the thesis
    sets the tension with its motor's coaster mechanism but gives no value). Without a pull
    the overhung disc levers the pulley end up against the belt spring and bearing A floats
    in its clearance, unloaded: no stiffness to linearise and a rattling run-up. The belt's
    stiffness is fitted; its torsional stiffness is that spring at the pulley radius.
Bearings
    Two catalogue 6206 bearings with the C3 clearance (``rl.bearing("6206")``), their outer
    rings in the housings, their loads from the nonlinear static solution of the whole rig.
    Each gets a tilt "bushing" (the thesis's device for a deep-groove bearing that tilts a
    little), whose stiffness is fitted.
Drive
    The belt ratio is 300 / 27.3 ≈ 11.0 (thesis §5: "about 11.0", the 11× order of its
    measured spectra). The motor's order force on the pulley, 20 N at 1200 rpm growing with
    the square of the speed, is an assumption (:func:`rig_motor`).

The fitted parameters (:data:`RIG_PARAMETERS` as the start, :data:`RIG_BOUNDS` as bounds,
:data:`RIG_FITTED` as the result rounded to two digits) are the housings' stiffness in x
and y, the belt's stiffness and the bushings' tilt stiffness.
"""

from __future__ import annotations

from . import _validate as v
from .bearing import bearing
from .rotor import Disc, Rotor, ShaftSection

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

#: The dimensions the thesis does not give, chosen here; each is explained in the module
#: docstring (lengths m, diameters m, masses kg, inertia kg·m², pull N).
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


#: Damping of the SNL 206 housings on their bolts, a fraction of critical for the housing's
#: mass on each spring (an assumption: the thesis measured none; 2 % is the order of a bolted
#: steel joint). The linear model and the run-up simulation use the same housings.
RIG_HOUSING_DAMPING_RATIO = 0.02


def thesis_rig(variant: str = "improved", *, clearance: float | None = None, **parameters):
    """The thesis test rig as a lateral Rotor and its TorsionalModel.

    Every assumed dimension and its reason is in the module docstring; the values are in
    :data:`RIG_DIMENSIONS`. The improved rotor is also the one
    :func:`rotorlab.sim.simulate_rotor` runs (its ball bearings keep their
    :class:`~rotorlab.rotor.BallBearingSupport` and housings).

    Parameters
    ----------
    variant : {"cylindrical", "spherical", "ball-bearing", "improved"}, optional
        "cylindrical" / "spherical": joints at the bearings (no pulley: the thesis's primitive
        models; the drive's rotation clamped by a 1e9 N·m/rad torsional spring). "ball-bearing":
        two 6206 bearings linearised from their geometry, clearance and static load, with the
        tilting bushing, outer rings fixed. "improved" (default): the ball bearings in
        anisotropic SNL 206 :class:`~rotorlab.rotor.Housing`, the pulley's mass and inertia, a
        vertical belt spring and the belt's pull; the bearings' loads from the nonlinear static
        solution with all of these.
    clearance : float, optional
        Diametral clearance of both 6206 bearings, m, overriding the catalogue's C3 clearance
        (checked by :class:`~rotorlab.bearing.BallBearing`); ignored by the joint variants.
        Default None.
    **parameters
        Override :data:`RIG_PARAMETERS` (``housing_kx``, ``housing_ky``, ``belt_stiffness`` in
        N/m, ``tilt_stiffness`` in N·m/rad), each in [1, 1e15]: from a slack spring to a rigid
        one. A variant uses only those it models.

    Returns
    -------
    rotor : Rotor
        The lateral model.
    torsional_model : TorsionalModel
        The torsional model (the belt spring at the 150 mm pulley radius for "improved").
    nodes : dict
        Node numbers of the ``pulley``, ``bearing_a``, ``bearing_b`` and ``disc``.

    Raises
    ------
    ValueError
        If ``variant`` or a parameter name is unknown, or a value is out of range.
    """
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
    if variant == "ball-bearing":
        supports = [BallBearingSupport(n, b6206, tilt_stiffness=par["tilt_stiffness"])
                    for n in (n_a, n_b)]
        rotor = linearise_ball_bearings(Rotor(shaft, [disc], supports,
                                              name="thesis rig, ball bearings"))
        return rotor, TorsionalModel(rotor, springs={0: drive_clamp}), nodes
    housing = Housing.with_damping_ratio(dim["housing_mass"], par["housing_kx"],
                                         par["housing_ky"], RIG_HOUSING_DAMPING_RATIO,
                                         name="SNL 206")
    supports = [BallBearingSupport(n, b6206, tilt_stiffness=par["tilt_stiffness"],
                                   housing=housing) for n in (n_a, n_b)]
    pulley_m, pulley_j = dim["pulley_mass"], dim["pulley_polar_inertia"]
    discs = [disc, Disc(0, pulley_m, pulley_j, 0.5 * pulley_j, name="pulley")]
    belt = Belt(0, par["belt_stiffness"], pull=dim["belt_pull"], name="belt")
    # the bearings' static loads, solved with the housings' compliance in series: with a
    # stiff belt the rotor is statically indeterminate, and the micrometres a housing gives
    # move the load split (the run-up's nonlinear static state finds the same loads)
    rotor = linearise_ball_bearings(Rotor(shaft, discs, supports + [belt],
                                          name="thesis rig, improved"))
    belt_torsion = par["belt_stiffness"] * 0.150**2  # belt spring at the pulley radius
    return rotor, TorsionalModel(rotor, springs={0: belt_torsion}), nodes


def thesis_rig_frequencies(variant: str = "improved", **parameters):
    """The five modes of :data:`THESIS_MODES` of :func:`thesis_rig`.

    First and second bending, horizontal and vertical, and the first torsional mode, in the
    order of :data:`THESIS_MODES`.

    Parameters
    ----------
    variant : str, optional
        As :func:`thesis_rig` (default "improved").
    **parameters
        As :func:`thesis_rig` (:data:`RIG_PARAMETERS` overrides, or ``clearance``).

    Returns
    -------
    ndarray
        (5,) frequencies, Hz: 1st bending H, 1st bending V, torsion, 2nd bending H, 2nd
        bending V.
    """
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
    """Model updating of the improved rig against the measured frequencies (thesis Table 6.1).

    The fitted parameters are the housing stiffness x and y, the belt stiffness and the bearing
    tilt stiffness (module docstring; :func:`rotorlab.linear.update_model`).

    Parameters
    ----------
    measured : array_like, optional
        (5,) target frequencies of :data:`THESIS_MODES`, Hz, each > 0; default the measured
        ones of :data:`THESIS_FREQUENCIES`.
    initial : dict, optional
        Starting values, names of :data:`RIG_PARAMETERS`; default :data:`RIG_PARAMETERS`.
    bounds : dict, optional
        (low, high) for the same names; default :data:`RIG_BOUNDS`.

    Returns
    -------
    FitResult
        The fitted parameters (:data:`RIG_FITTED` is this, rounded), residuals and
        sensitivities.
    """
    from .linear.updating import update_model

    target = THESIS_FREQUENCIES["measured"] if measured is None else measured
    return update_model(lambda p: thesis_rig_frequencies("improved", **p), target,
                        dict(initial or RIG_PARAMETERS), dict(bounds or RIG_BOUNDS))


def thesis_rig_for_simulation(**parameters):
    """The improved rig for :func:`rotorlab.sim.simulate_rotor`.

    :func:`thesis_rig` ("improved") with the parameters defaulting to the updated ones,
    :data:`RIG_FITTED` — the very rotor whose linear modes the support-models app shows.

    Parameters
    ----------
    **parameters
        Override :data:`RIG_FITTED` (or give ``clearance``), as for :func:`thesis_rig`.

    Returns
    -------
    rotor : Rotor
        The improved rig.
    nodes : dict
        Node numbers of the ``pulley``, ``bearing_a``, ``bearing_b`` and ``disc``.
    """
    rotor, _, nodes = thesis_rig("improved", **{**RIG_FITTED, **parameters})
    return rotor, nodes


def rig_unbalance(mass: float, nodes: dict | None = None, phase: float = 0.0):
    """An unbalance mass in a hole of the rig's disc, on the 100 mm radius.

    Parameters
    ----------
    mass : float
        Unbalance mass, kg, > 0 and lighter than the disc (the thesis used 0.030 and 0.066).
    nodes : dict, optional
        Node numbers as returned by :func:`thesis_rig`; only ``nodes["disc"]`` is used
        (default node 20).
    phase : float, optional
        Angle of the hole, rad (any finite value); default 0.

    Returns
    -------
    tuple
        (node, mass × radius in kg·m, phase in rad), as :func:`rotorlab.unbalance_response`
        accepts it.

    Raises
    ------
    TypeError, ValueError
        If ``mass`` is not positive, or not lighter than the disc, or ``phase`` not finite.
    """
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
    """The drive motor as a :class:`rotorlab.sim.MotorExcitation` on the rig's pulley.

    A vertical (belt-direction) force at the belt ratio :data:`RIG_BELT_RATIO` (≈ 11×) of the
    shaft speed, growing with the square of the speed. Its size is an assumption: the thesis
    does not measure it (module docstring).

    Parameters
    ----------
    force : float, optional
        Force at the shaft speed ``speed``, N (0-peak), > 0; default 20.
    speed : float, optional
        Shaft speed at which the force is ``force``, rad/s, > 0; default 1200 rpm.

    Returns
    -------
    MotorExcitation
        At node 0 (the pulley), order :data:`RIG_BELT_RATIO`.
    """
    from .sim.rotor_sim import MotorExcitation

    return MotorExcitation(0, force, speed, order=RIG_BELT_RATIO)
