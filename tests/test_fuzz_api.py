"""Property (fuzz) tests over the public API (issue 9 §3).

Every entry point is called with valid values, boundary values (0, tiny, huge), negative
values, NaN, ±inf, wrong types (str, None, bool, complex, lists, arrays of the wrong shape),
empty arrays and physically inconsistent combinations. The outcome must be one of

* a finite result, or
* a ValueError or TypeError whose message names the argument.

No other exception type may escape, and no RuntimeWarning (an overflow or a division by
zero on the way) either: :func:`outcome` turns those into errors. Runs are deterministic
(``derandomize=True``) and sized for a 2-core machine; the simulations of a whole rotor
are marked ``slow``.
"""

import dataclasses
import math
import os
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import rotorlab as rl
from rotorlab import examples, rig
from rotorlab import signal as rs

ALLOWED = (ValueError, TypeError)

NAN, INF = float("nan"), float("inf")
#: values every numeric argument is also tried with
SPECIAL = (
    0,
    0.0,
    -0.0,
    5e-324,
    1e-300,
    1e-12,
    1e12,
    1e300,
    1.7976931348623157e308,
    -1.0,
    -1e300,
    NAN,
    INF,
    -INF,
    "abc",
    "1.5",
    None,
    True,
    False,
    1j,
    [1.0, 2.0],
    np.zeros((2, 2)),
    np.array([]),
    np.float64(0.5),
    np.int64(3),
    np.nan,
)
#: values every array argument is also tried with
SPECIAL_ARRAYS = (
    np.array([]),
    np.zeros((0, 4)),
    np.zeros((2, 3, 4)),
    np.full(64, np.nan),
    np.full(64, np.inf),
    np.ones(64, dtype=complex),
    "abc",
    None,
    True,
    3.0,
    [[1.0, 2.0], [3.0]],
    np.ones(3),
    np.full(64, 1e308),
    np.zeros(64),
    np.arange(64, dtype=np.int64),
)


#: ROTORLAB_FUZZ_SCALE=10 runs ten times the examples (a longer local search; CI uses 1)
SCALE = float(os.environ.get("ROTORLAB_FUZZ_SCALE", "1"))


def fuzz(n):
    n = max(1, round(n * SCALE))
    return settings(
        max_examples=n,
        derandomize=True,
        deadline=None,
        database=None,
        suppress_health_check=list(HealthCheck),
    )


def _mostly(valid, special):
    """``valid`` nine times in ten, else ``special``: with several arguments fuzzed at once,
    about half the examples are then valid throughout and reach the computation."""
    return st.one_of(*([valid] * 9), special)


def num(low, high):
    """A valid float in [low, high] (either end included), or any of SPECIAL."""
    return _mostly(
        st.one_of(st.floats(low, high, allow_nan=False), st.sampled_from([low, high])),
        st.sampled_from(SPECIAL),
    )


def integer(low, high):
    return _mostly(st.integers(low, high), st.sampled_from(SPECIAL))


def word(*allowed):
    return _mostly(st.sampled_from(allowed), st.sampled_from(("nope", "", None, 3, True)))


def _floats_in(value, seen=None):
    """Every float array and scalar reachable in a result (dataclass fields, tuples, lists,
    dicts), for the finiteness check."""
    seen = set() if seen is None else seen
    if id(value) in seen:
        return
    seen.add(id(value))
    if isinstance(value, bool | str | type(None)):
        return
    if isinstance(value, float | complex | int | np.number):
        yield np.asarray(value)
    elif isinstance(value, np.ndarray):
        if value.dtype.kind in "fc":
            yield value
    elif isinstance(value, list | tuple):
        for item in value:
            yield from _floats_in(item, seen)
    elif isinstance(value, dict):
        for item in value.values():
            yield from _floats_in(item, seen)
    elif hasattr(value, "__dataclass_fields__"):
        for name in value.__dataclass_fields__:
            yield from _floats_in(getattr(value, name), seen)


def outcome(call, names, finite=None):
    """Run ``call()``. A ValueError/TypeError must name one of ``names`` (the arguments
    fuzzed); a result must be finite — every float in it, or only what ``finite(result)``
    returns when given (some fields are NaN by design, e.g. a line not found). Any other
    exception, and any RuntimeWarning, fails the test. Returns the result or None."""
    names = (names,) if isinstance(names, str) else tuple(names)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", RuntimeWarning)
            warnings.simplefilter("ignore", UserWarning)  # e.g. "no ball touches": legitimate
            result = call()
            values = (
                list(_floats_in(result))
                if finite is None
                else [np.asarray(x) for x in finite(result)]
            )
    except ALLOWED as exc:
        message = str(exc)
        assert any(n in message for n in names), (
            f"{type(exc).__name__} names none of {names}: {message}"
        )
        return None
    for x in values:
        assert np.all(np.isfinite(x)), f"non-finite result {x!r}"
    return result


# ------------------------------------------------------------------ bearing


B = rl.bearing("6206")
BEARINGS = [
    B,
    rl.bearing("6206", clearance=0.0),
    rl.bearing("6206", clearance=-5e-6),
    rl.bearing("6206", n_balls=5, clearance=-2e-5),
    rl.bearing("6206", clearance=6e-5),
    rl.bearing("6206", n_balls=3, clearance=-1e-6),
]
GEOMETRY = (
    "n_balls",
    "ball_diameter",
    "pitch_diameter",
    "inner_groove_radius",
    "outer_groove_radius",
    "clearance",
    "contact_angle",
    "material",
    "name",
    "balls",
    "bore",
    "outside_diameter",
    "width",
)


@fuzz(150)
@given(
    z=integer(1, 40),
    d=num(1e-4, 0.05),
    dm=num(1e-3, 0.3),
    fi=num(0.49, 0.6),
    fo=num(0.49, 0.6),
    pd=num(-2e-4, 2e-4),
    alpha=num(0.0, 1.6),
    material=st.sampled_from([rl.STEEL, None, "steel"]),
)
def test_ball_bearing_geometry(z, d, dm, fi, fo, pd, alpha, material):
    def call():
        ri = fi * d if isinstance(fi, float) and isinstance(d, float) else fi
        ro = fo * d if isinstance(fo, float) and isinstance(d, float) else fo
        b = rl.BallBearing(z, d, dm, ri, ro, pd, alpha, material=material)
        return (
            b.max_balls,
            b.free_contact_angle,
            b.axial_play,
            b.diameter_ratio,
            b.ball_mass,
            b.inner_race_diameter,
            b.outer_race_diameter,
            b.total_conformity,
        )

    outcome(call, GEOMETRY)


@fuzz(60)
@given(
    name=st.one_of(st.sampled_from(rl.catalogue()), st.sampled_from(SPECIAL)),
    field=st.sampled_from(["clearance", "n_balls", "ball_diameter", "contact_angle"]),
    value=num(-1e-3, 1e-2),
)
def test_catalogue(name, field, value):
    outcome(lambda: rl.bearing(name), "name")
    outcome(lambda: rl.bearing_source(name), "name")
    outcome(lambda: rl.bearing("6206", **{field: value}).label(), GEOMETRY)


@fuzz(150)
@given(
    rx=num(1e-6, 1.0),
    ry=num(1e-6, 1.0),
    ep=num(1e9, 1e12),
    method=word("exact", "brewe-hamrock"),
    load=num(0.0, 1e5),
    defl=num(0.0, 1e-4),
)
def test_point_contact(rx, ry, ep, method, load, defl):
    c = outcome(
        lambda: rl.point_contact(rx, ry, ep, method=method),
        ("Rx", "Ry", "effective_modulus", "method"),
        finite=lambda c: [c.stiffness, c.ellipticity, c.first_kind, c.second_kind],
    )
    if c is not None:
        outcome(
            lambda: c.under_load(load),
            "load",
            finite=lambda u: [
                u.semi_major,
                u.semi_minor,
                u.max_pressure,
                u.deflection,
                u.mean_pressure,
                u.area,
            ],
        )
        outcome(lambda: c.load_at(defl), "deflection")


@fuzz(80)
@given(
    b=st.sampled_from(BEARINGS + [None, "6206"]),
    race=word("inner", "outer"),
    method=word("exact", "brewe-hamrock"),
    ki=num(1e6, 1e12),
    ko=num(1e6, 1e12),
    e1=num(1e9, 1e12),
    nu1=num(-0.9, 0.49),
)
def test_hertz_entry_points(b, race, method, ki, ko, e1, nu1):
    outcome(lambda: rl.hertz_contact(b, race, method).stiffness, ("bearing", "race", "method"))
    outcome(lambda: rl.ball_stiffness(b, method), ("bearing", "method"))
    outcome(lambda: rl.series_stiffness(ki, ko), ("k_inner", "k_outer"))
    outcome(lambda: rl.effective_modulus(e1, nu1), ("e1", "nu1"))


@fuzz(120)
@given(
    b=st.sampled_from(BEARINGS + [None]),
    wi=num(-1e4, 1e4),
    wo=num(-1e4, 1e4),
    alpha=st.one_of(st.none(), num(0.0, 1.5)),
    slip=num(0.0, 0.5),
    defect=word("outer", "inner", "ball", "cage"),
    n_h=integer(1, 20),
    n_s=integer(0, 5),
    fmax=st.one_of(st.none(), num(1.0, 1e4)),
    t=num(-10.0, 10.0),
)
def test_kinematics(b, wi, wo, alpha, slip, defect, n_h, n_s, fmax, t):
    names = ("bearing", "inner_speed", "outer_speed", "contact_angle", "slip")
    f = outcome(
        lambda: rl.bearing_frequencies(b, wi, wo, contact_angle=alpha, slip=slip),
        names,
        finite=lambda f: [f.bpfo, f.bpfi, f.ftf, f.bsf, f.bsf2],
    )
    if f is None:
        return
    if np.all(np.asarray(f.inner_hz) != np.asarray(f.outer_hz)):
        assert np.all(np.isfinite(f.orders.bpfo))
    outcome(
        lambda: rl.defect_lines(f, defect, n_harmonics=n_h, n_sidebands=n_s, max_frequency=fmax),
        ("freqs", "defect", "n_harmonics", "n_sidebands", "max_frequency"),
    )
    outcome(lambda: rl.kinematic_state(f, t), ("freqs", "time"))


LOAD_NAMES = ("bearing", "radial_load", "axial_load", "load_angle", "cage_angle", "max_iter")


@fuzz(120)
@given(
    b=st.sampled_from(BEARINGS),
    fr=num(0.0, 2e4),
    fa=num(0.0, 5e3),
    angle=num(-7.0, 7.0),
    cage=num(-7.0, 7.0),
    max_iter=integer(1, 200),
)
def test_load_distribution(b, fr, fa, angle, cage, max_iter):
    outcome(
        lambda: rl.load_distribution(
            b, fr, axial_load=fa, load_angle=angle, cage_angle=cage, max_iter=max_iter
        ),
        LOAD_NAMES,
        finite=lambda r: [
            r.displacement,
            r.loads,
            r.deflections,
            r.stiffness,
            r.contact_angles,
            r.residual,
            r.load_zone_half_angle,
        ],
    )


@fuzz(50)
@given(
    b=st.sampled_from(BEARINGS + [None]),
    fr=num(0.0, 2e4),
    fa=num(0.0, 5e3),
    cage=num(-7.0, 7.0),
    averaged=st.sampled_from([True, False, np.True_, "yes", 1, None]),
    n=integer(1, 4),
    tilt=st.sampled_from([True, False, 0, "no"]),
)
def test_bearing_stiffness(b, fr, fa, cage, averaged, n, tilt):
    outcome(
        lambda: rl.bearing_stiffness(
            b,
            fr,
            axial_load=fa,
            cage_angle=cage,
            cage_averaged=averaged,
            n_angles=n,
            include_tilt=tilt,
        ),
        (
            "bearing",
            "radial_load",
            "axial_load",
            "cage_angle",
            "cage_averaged",
            "n_angles",
            "include_tilt",
            "no ball touches",
            "did not reach equilibrium",  # a clear non-convergence (tiny loads in a clearance)
        ),
        finite=lambda s: (
            [s.radial, s.matrix, s.radial_vs_angle, s.variation]
            + ([s.tilt] if s.tilt is not None else [])
        ),
    )


@fuzz(30)
@given(
    b=st.sampled_from(BEARINGS + [None, "6206"]),
    fr=num(0.0, 2e4),
    n=integer(2, 6),
    angle=num(-4.0, 4.0),
)
def test_varying_compliance(b, fr, n, angle):
    outcome(
        lambda: rl.varying_compliance(b, fr, n_angles=n, load_angle=angle),
        ("bearing", "radial_load", "n_angles", "load_angle", "did not reach equilibrium"),
    )


# ------------------------------------------------------------------ rotor building blocks


@fuzz(150)
@given(
    length=num(1e-3, 2.0),
    od=num(1e-3, 0.3),
    idr=num(0.0, 0.2),
    n=integer(1, 20),
    e=num(1e9, 1e12),
    nu=num(-0.9, 0.49),
    rho=num(100.0, 2e4),
)
def test_materials_and_shaft_sections(length, od, idr, n, e, nu, rho):
    mat = outcome(lambda: rl.Material(e, nu, rho), ("youngs_modulus", "poisson_ratio", "density"))
    mat = mat or rl.STEEL
    s = outcome(
        lambda: rl.ShaftSection(length, od, idr, mat, n),
        ("length", "outer_diameter", "inner_diameter", "n_elements"),
        finite=lambda s: [s.area, s.second_moment, s.mass],
    )
    if s is not None and s.n_elements <= 20:
        outcome(lambda: rl.modal(rl.Rotor([s]), 0.0, n_modes=2).frequencies_hz, "rotor")


@fuzz(150)
@given(
    node=integer(0, 8),
    m=num(0.0, 100.0),
    ip=num(0.0, 10.0),
    idd=num(0.0, 10.0),
    od=num(1e-3, 1.0),
    w=num(1e-3, 0.5),
    idr=num(0.0, 0.5),
    material=st.sampled_from([rl.STEEL, None, 7800.0]),
    e=num(0.0, 1e-2),
    phase=num(-10.0, 10.0),
)
def test_discs_masses_and_unbalance(node, m, ip, idd, od, w, idr, material, e, phase):
    outcome(
        lambda: rl.Disc(node, m, ip, idd).inertia_ratio,
        ("node", "mass", "polar_inertia", "diametral_inertia"),
        finite=lambda r: [] if idd == 0 else [r],
    )
    outcome(
        lambda: rl.Disc.from_geometry(node, od, w, idr, material),
        ("node", "outer_diameter", "width", "inner_diameter", "material", "mass"),
    )
    outcome(lambda: rl.PointMass(node, m), ("node", "mass"))
    outcome(lambda: rl.Unbalance(node, e, phase), ("node", "magnitude", "phase"))
    outcome(
        lambda: rl.Unbalance.coerce((node, e, phase)), ("node", "magnitude", "phase", "unbalance")
    )


SUPPORT_NAMES = (
    "node",
    "kxx",
    "kyy",
    "kxy",
    "kyx",
    "cxx",
    "cyy",
    "tilt_stiffness",
    "tilt_damping",
    "kind",
    "mass",
    "bearing",
    "stiffness",
    "angle",
    "damping",
    "pull",
    "load",
)


@fuzz(150)
@given(
    node=integer(0, 8),
    k=num(0.0, 1e10),
    c=num(0.0, 1e6),
    kc=num(-1e8, 1e8),
    m=num(0.0, 100.0),
    angle=num(-7.0, 7.0),
    kind=word("cylindrical", "spherical"),
    load=st.one_of(st.none(), st.tuples(num(-1e4, 1e4), num(-1e4, 1e4)), st.sampled_from(SPECIAL)),
)
def test_supports(node, k, c, kc, m, angle, kind, load):
    lb = outcome(
        lambda: rl.LinearBearing(node, k, k, kc, kc, c, c, tilt_stiffness=k, tilt_damping=c),
        SUPPORT_NAMES,
        finite=lambda b: [b.stiffness, b.damping],
    )
    outcome(lambda: rl.Joint(kind, node), SUPPORT_NAMES)
    housing = outcome(lambda: rl.Housing(m, k, k, c, c), SUPPORT_NAMES)
    outcome(lambda: rl.Housing.with_damping_ratio(m, k, k, c), SUPPORT_NAMES + ("ratio",))
    if lb is not None and housing is not None:
        outcome(lambda: rl.LinearBearing(node, k, housing=housing), SUPPORT_NAMES)
    outcome(lambda: rl.Belt(node, k, angle, c, pull=m).static_force, SUPPORT_NAMES)
    bb = outcome(
        lambda: rl.BallBearingSupport(node, B, load=load, tilt_stiffness=k, damping=c),
        SUPPORT_NAMES,
    )
    if bb is not None and bb.load is not None:
        outcome(lambda: bb.stiffness, ("radial_load", "no ball touches"))


def _rotor(length, od, n, disc_m, k, c, kxy, shear, gyro):
    return rl.Rotor(
        [rl.ShaftSection(length, od, n_elements=n)],
        [
            rl.Disc(
                n // 2,
                disc_m,
                0.1 * disc_m * od**2
                if isinstance(disc_m, float) and isinstance(od, float)
                else 0.0,
                0.05,
            )
        ],
        [rl.LinearBearing(0, k, cxx=c, kxy=kxy), rl.LinearBearing(n, k, cxx=c)],
        shear=shear,
        gyroscopic=gyro,
    )


@fuzz(60)
@given(
    length=num(1e-2, 3.0),
    od=num(5e-3, 0.2),
    n=integer(2, 12),
    disc_m=num(1e-3, 100.0),
    k=num(0.0, 1e12),
    c=num(0.0, 1e8),
    kxy=num(-1e7, 1e7),
    shear=st.sampled_from([True, False, "no", None, 1]),
    gyro=st.sampled_from([True, False]),
    speed=num(0.0, 5e3),
)
def test_rotor_and_its_modes(length, od, n, disc_m, k, c, kxy, shear, gyro, speed):
    names = (
        "length",
        "outer_diameter",
        "n_elements",
        "node",
        "mass",
        "kxx",
        "kxy",
        "cxx",
        "shear",
        "gyroscopic",
        "polar_inertia",
    )
    rotor = outcome(
        lambda: _rotor(length, od, n, disc_m, k, c, kxy, shear, gyro),
        names,
        finite=lambda r: [r.mass, r.node_positions, r.assembled.M, r.assembled.K],
    )
    if rotor is None:
        return
    outcome(
        lambda: rl.modal(rotor, speed),
        "speed",
        finite=lambda m: [m.eigenvalues, m.shapes, m.damping_ratios],
    )


# ------------------------------------------------------------------ linear analyses


def _small_rotor(**kw):
    return rl.Rotor(
        [rl.ShaftSection(0.5, 0.03, n_elements=4)],
        [rl.Disc.from_geometry(2, 0.2, 0.02)],
        [rl.LinearBearing(0, 1e7, **kw), rl.LinearBearing(4, 1e7, **kw)],
    )


ROTORS = [
    _small_rotor(),
    _small_rotor(cxx=200.0),
    rl.Rotor([rl.ShaftSection(0.5, 0.03, n_elements=2)]),
    examples.overhung_rotor(10),
]
for _r in ROTORS:  # assembled once, outside the timed examples
    _r.assembled.reduced()


@fuzz(80)
@given(
    rotor=st.sampled_from(ROTORS + [None, "rotor"]),
    speed=num(0.0, 2e3),
    n_modes=st.one_of(st.none(), integer(1, 12)),
    method=st.one_of(st.none(), word("full", "reduced")),
    n_basis=st.one_of(st.none(), integer(1, 40)),
)
def test_modal(rotor, speed, n_modes, method, n_basis):
    outcome(
        lambda: rl.modal(rotor, speed, n_modes, method=method, n_basis=n_basis),
        ("rotor", "speed", "n_modes", "method", "n_basis", "modes"),
        finite=lambda m: [m.eigenvalues, m.shapes, m.frequencies_hz, m.natural_frequencies_hz],
    )


SPEEDS = st.one_of(
    st.lists(st.floats(0.0, 2e3), min_size=1, max_size=6).map(sorted),
    st.sampled_from(SPECIAL_ARRAYS),
    st.sampled_from([[0.0, 10.0, 5.0], [-1.0, 2.0], [1e200]]),
)


@fuzz(40)
@given(
    rotor=st.sampled_from(ROTORS + [None]),
    speeds=SPEEDS,
    n_modes=integer(1, 8),
    orders=st.sampled_from([(1.0,), (1.0, 2.0), 1.0, (-1.0,), ("x",), (), (NAN,)]),
    method=word("reduced", "full"),
)
def test_campbell(rotor, speeds, n_modes, orders, method):
    outcome(
        lambda: rl.campbell(rotor, speeds, n_modes, orders=orders, method=method),
        ("rotor", "speeds", "n_modes", "order", "method", "n_basis", "modes"),
        finite=lambda c: [c.speeds] + [x.speed for x in c.critical_speeds],
    )


DOFS = st.one_of(
    integer(0, 30),
    st.tuples(integer(0, 6), word("u_x", "u_y", "phi_x", "phi_y")),
    st.sampled_from([(1,), (1, "u_x", 2), "u_x"]),
)


@fuzz(80)
@given(
    rotor=st.sampled_from(ROTORS + [None]),
    speed=num(0.0, 2e3),
    freqs=st.one_of(
        st.lists(st.floats(0.0, 5e3), min_size=1, max_size=5), st.sampled_from(SPECIAL_ARRAYS)
    ),
    i=DOFS,
    o=DOFS,
    kind=word("receptance", "mobility", "inertance"),
)
def test_frf(rotor, speed, freqs, i, o, kind):
    outcome(
        lambda: rl.frf(rotor, speed, freqs, i, o, kind),
        ("rotor", "speed", "freqs", "dof", "node", "input_dof", "output_dof", "kind"),
        finite=lambda h: [h.values],
    )


UNBALANCE = st.one_of(
    st.tuples(integer(0, 12), num(0.0, 1e-2), num(-7.0, 7.0)),
    st.lists(st.tuples(integer(0, 12), num(0.0, 1e-2), num(-7.0, 7.0)), max_size=3),
    st.sampled_from(SPECIAL),
    st.sampled_from([rl.Unbalance(1, 1e-4), [rl.Unbalance(2, 1e-3)], ((1, 2),), [(1,)], [None]]),
)


@fuzz(80)
@given(rotor=st.sampled_from(ROTORS + [None]), speeds=SPEEDS, unbalance=UNBALANCE)
def test_unbalance_response(rotor, speeds, unbalance):
    outcome(
        lambda: rl.unbalance_response(rotor, speeds, unbalance),
        ("rotor", "speeds", "unbalance", "node", "magnitude", "phase"),
        finite=lambda r: [r.response],
    )


@fuzz(60)
@given(
    rotor=st.sampled_from(ROTORS + [None]),
    extra=st.one_of(st.none(), st.sampled_from(SPECIAL_ARRAYS), st.integers(0, 3).map(lambda k: k)),
    gravity=st.sampled_from([True, False, None, 0, "yes", np.True_]),
)
def test_static_deflection(rotor, extra, gravity):
    if isinstance(extra, int):  # a load vector of the right length, of 10^k N
        n = rotor.assembled.M.shape[0] if isinstance(rotor, rl.Rotor) else 4
        extra = np.full(n, 10.0 ** (4 * extra))
    outcome(
        lambda: rl.static_deflection(rotor, extra, gravity=gravity),
        ("rotor", "extra_loads", "gravity", "not statically supported"),
        finite=lambda r: [r.displacements, r.reactions],
    )


# ------------------------------------------------------------------ closed forms


@fuzz(120)
@given(
    m=num(1e-3, 1e3),
    k=num(1e2, 1e9),
    e=num(0.0, 1e-2),
    c=num(0.0, 1e4),
    kx=st.one_of(num(1e3, 1e10), st.just(math.inf), st.sampled_from([np.int64(5)])),
    zeta=num(0.0, 2.0),
    speed=st.one_of(num(0.0, 1e4), st.sampled_from(SPECIAL_ARRAYS)),
    n_points=integer(2, 200),
)
def test_jeffcott(m, k, e, c, kx, zeta, speed, n_points):
    names = (
        "mass",
        "shaft_stiffness",
        "eccentricity",
        "damping",
        "support_stiffness_x",
        "damping_ratio",
    )
    j = outcome(
        lambda: rl.JeffcottRotor(m, k, e, c, support_stiffness_x=kx),
        names,
        finite=lambda j: list(j.critical_speeds) + list(j.damping_ratios()),
    )
    outcome(
        lambda: rl.JeffcottRotor.from_damping_ratio(m, k, zeta),
        names,
        finite=lambda j: [j.damping, j.critical_speeds],
    )
    if j is None:
        return
    s_names = ("speed", "critical speed", "n_points")
    outcome(lambda: j.response(speed), s_names)
    outcome(lambda: j.amplitude(speed), s_names)
    outcome(lambda: j.phase(speed), s_names)
    outcome(lambda: j.whirl(speed), s_names)
    outcome(lambda: j.transmitted_force(speed), s_names)
    outcome(lambda: j.orbit(speed, n_points), s_names)


@fuzz(120)
@given(
    length=num(1e-3, 2.0),
    ei=num(1e2, 1e8),
    m=num(1e-2, 100.0),
    ip=num(0.0, 1.0),
    idd=num(1e-4, 1.0),
    speed=num(0.0, 1e4),
)
def test_overhung_disc(length, ei, m, ip, idd, speed):
    d = outcome(
        lambda: rl.OverhungDisc(length, ei, m, ip, idd),
        ("length", "bending_stiffness", "mass", "polar_inertia", "diametral_inertia"),
    )
    if d is not None:
        outcome(lambda: d.frequencies(speed), "speed")


# ------------------------------------------------------------------ time simulation


@fuzz(25)
@given(
    speed=num(0.0, 500.0),
    load=num(0.0, 2e3),
    duration=num(1e-3, 4e-3),
    fs=num(5e3, 2e4),
    unb=num(0.0, 1e-4),
    phase=num(-7.0, 7.0),
    mass=num(0.1, 10.0),
    cd=num(0.0, 1e3),
    slip=num(0.0, 0.5),
    method=word("rk4", "dopri5"),
    v0=st.one_of(st.tuples(num(-1e-2, 1e-2), num(-1e-2, 1e-2)), st.sampled_from(SPECIAL)),
    defects=st.sampled_from(
        [
            (),
            [rl.sim.Spall("outer", 1e-3, 1e-5)],
            rl.sim.Spall("inner", 1e-3, 1e-5),
            ["spall"],
            None,
        ]
    ),
    over=integer(1, 2),
)
def test_simulate_bearing(
    speed, load, duration, fs, unb, phase, mass, cd, slip, method, v0, defects, over
):
    names = (
        "bearing",
        "speed",
        "radial_load",
        "duration",
        "fs",
        "unbalance",
        "journal_mass",
        "contact_damping",
        "slip",
        "method",
        "initial_velocity",
        "defects",
        "oversample",
        "substeps",
        "samples",
    )
    outcome(
        lambda: rl.simulate_bearing(
            B,
            speed,
            load,
            duration,
            fs,
            unbalance=unb,
            unbalance_phase=phase,
            journal_mass=mass,
            contact_damping=cd,
            slip=slip,
            method=method,
            initial_velocity=v0,
            defects=defects,
            oversample=over,
        ),
        names,
        finite=lambda s: [s.displacement, s.velocity, s.acceleration, s.ball_forces, s.shaft_angle],
    )


@pytest.fixture(scope="module")
def srot():
    return rl.linearise_ball_bearings(
        rl.Rotor(
            [rl.ShaftSection(0.3, 0.03, n_elements=3)],
            [rl.Disc.from_geometry(1, 0.1, 0.02)],
            [rl.BallBearingSupport(0, B), rl.BallBearingSupport(3, B)],
        )
    )


@pytest.mark.slow
@fuzz(20)
@given(
    speed=num(0.0, 300.0),
    duration=num(2e-3, 5e-3),
    fs=num(1e3, 4e3),
    unbalance=st.one_of(
        st.lists(st.tuples(integer(0, 3), num(0.0, 1e-4), num(-7.0, 7.0)), max_size=2),
        st.sampled_from(SPECIAL),
    ),
    cd=num(0.0, 1e3),
    substeps=st.one_of(st.none(), integer(1, 50)),
    defects=st.sampled_from(
        [
            None,
            {0: [rl.sim.Spall("outer", 1e-3, 1e-5)]},
            {0: rl.sim.Spall("outer", 1e-3, 1e-5)},
            [],
            {3: None},
        ]
    ),
)
def test_simulate_rotor(srot, speed, duration, fs, unbalance, cd, substeps, defects):
    outcome(
        lambda: rl.simulate_rotor(
            srot,
            speed,
            duration,
            fs,
            unbalance=unbalance,
            contact_damping=cd,
            substeps=substeps,
            defects=defects,
        ),
        (
            "profile",
            "duration",
            "fs",
            "unbalance",
            "contact_damping",
            "substeps",
            "defects",
            "node",
            "magnitude",
            "phase",
            "samples",
            "diverged",
        ),
        finite=lambda s: [s.states, s.bearing_forces, s.shaft_angle],
    )


@fuzz(60)
@given(
    start=num(0.0, 1e3),
    stop=num(0.0, 1e3),
    duration=num(1e-3, 10.0),
    times=st.sampled_from(SPECIAL_ARRAYS + (np.array([0.0, 1.0]),)),
    place=word("outer", "inner", "ball"),
    width=num(1e-5, 1e-2),
    depth=num(0.0, 1e-4),
    orders=st.sampled_from([(1, 2), (1.5,), ("a",), (0,), (2.0,)]),
)
def test_simulation_inputs(start, stop, duration, times, place, width, depth, orders):
    outcome(lambda: rl.sim.runup(start, stop, duration), ("start", "stop", "duration"))
    outcome(lambda: rl.sim.constant(start), "speed")
    outcome(lambda: rl.sim.SpeedProfile(times, times), ("times", "speeds"))
    outcome(lambda: rl.sim.Spall(place, width, depth), ("place", "width", "depth"))
    outcome(
        lambda: rl.sim.Waviness(place, orders, (1e-6,) * len(orders)),
        ("place", "orders", "amplitudes", "phases"),
    )
    outcome(lambda: rl.Housing(width, start, stop, depth), ("mass", "kxx", "kyy", "cxx"))


# ------------------------------------------------------------------ signal processing


FS = 2000.0
_T = np.arange(1024) / FS
_GOOD = np.sin(2 * np.pi * 100.0 * _T) + 0.3 * np.sin(2 * np.pi * 437.0 * _T)
SIGNALS = st.one_of(
    st.sampled_from(
        [_GOOD, _GOOD[:20], np.vstack([_GOOD, _GOOD[::-1]]), list(_GOOD[:64]), np.zeros(256)]
    ),
    st.sampled_from(SPECIAL_ARRAYS),
)


@fuzz(100)
@given(
    x=SIGNALS,
    fs=num(10.0, 1e5),
    window=st.sampled_from(["hann", "flattop", ("kaiser", 8.0), "nope", np.ones(3), None, 3]),
    detrend=st.sampled_from(["constant", "linear", None, "x", 1]),
    nfft=st.one_of(st.none(), integer(1, 4096)),
    nperseg=st.one_of(st.none(), integer(1, 2048)),
)
def test_spectrum_and_psd(x, fs, window, detrend, nfft, nperseg):
    names = ("x", "fs", "window", "detrend", "nfft", "nperseg", "noverlap")
    outcome(lambda: rs.spectrum(x, fs, window=window, detrend=detrend, nfft=nfft), names)
    outcome(lambda: rs.psd(x, fs, nperseg=nperseg, detrend=detrend), names)


@fuzz(60)
@given(
    x=SIGNALS,
    fs=num(10.0, 1e5),
    band=st.one_of(
        st.none(),
        st.just("kurtogram"),
        st.tuples(num(0.0, 1e3), num(0.0, 1e3)),
        st.sampled_from(SPECIAL),
    ),
    order=integer(1, 12),
    squared=st.sampled_from([True, False, 1, "no"]),
    nperseg=integer(1, 600),
)
def test_envelope_and_kurtosis(x, fs, band, order, squared, nperseg):
    names = ("x", "fs", "band", "filter_order", "squared", "nperseg", "npersegs", "constant")
    outcome(
        lambda: rs.envelope_spectrum(x, fs, band=band, filter_order=order, squared=squared), names
    )
    outcome(lambda: rs.spectral_kurtosis(x, fs, nperseg), names)


@fuzz(80)
@given(
    lines=st.one_of(st.lists(st.floats(0.0, 1e3), max_size=4), st.sampled_from(SPECIAL_ARRAYS)),
    tol=num(1e-3, 50.0),
    snr=num(-50.0, 50.0),
    pick=word("largest", "nearest"),
    channel=st.one_of(st.none(), integer(0, 2)),
    defect=word("outer", "inner", "ball"),
    speed=num(1.0, 500.0),
)
def test_markers_and_peaks(lines, tol, snr, pick, channel, defect, speed):
    spec = rs.spectrum(_GOOD, FS)
    outcome(
        lambda: rs.match_peaks(spec, lines, tol, min_snr_db=snr, pick=pick, channel=channel),
        ("lines", "tolerance_hz", "min_snr_db", "pick", "channel"),
        finite=lambda m: [m.expected_hz, m.background],
    )
    freqs = outcome(lambda: rl.bearing_frequencies(B, speed), "inner_speed")
    if freqs is not None:
        outcome(
            lambda: rs.fault_markers(freqs, defect, max_frequency=tol),
            ("freqs", "defect", "max_frequency"),
        )


_FS_OT = 2000.0
_T_OT = np.arange(4000) / _FS_OT
_THETA = 2 * np.pi * (10.0 * _T_OT + 2.0 * _T_OT**2)  # a run-up from 10 to 18 rev/s
_X_OT = np.sin(3 * _THETA)


@fuzz(40)
@given(
    x=st.one_of(st.just(_X_OT), st.sampled_from(SPECIAL_ARRAYS)),
    theta=st.sampled_from(
        [_THETA, _THETA[::-1], np.zeros(4000), _THETA[:100], None, np.full(4000, np.nan)]
    ),
    spr=integer(1, 256),
    max_order=st.one_of(st.none(), num(1e-6, 200.0)),
    revs=integer(1, 20),
    overlap=num(0.0, 1.0),
    order=num(0.0, 30.0),
)
def test_order_tracking(x, theta, spr, max_order, revs, overlap, order):
    names = (
        "x",
        "fs",
        "shaft_angle",
        "samples_per_rev",
        "max_order",
        "revs_per_block",
        "overlap",
        "order",
    )
    outcome(
        lambda: rs.order_spectrum(x, _FS_OT, theta, samples_per_rev=spr, max_order=max_order), names
    )
    m = outcome(
        lambda: rs.order_map(
            x,
            _FS_OT,
            theta,
            revs_per_block=revs,
            samples_per_rev=spr,
            max_order=max_order,
            overlap=overlap,
        ),
        names,
    )
    if m is not None:
        outcome(lambda: rs.order_cut(m, order), "order")


@fuzz(80)
@given(
    pulses=st.sampled_from(
        [
            np.arange(20) * 0.01,
            np.arange(3) * 0.01,
            np.zeros(10),
            np.arange(20)[::-1] * 0.01,
            SPECIAL_ARRAYS[3],
            None,
        ]
    ),
    ppr=integer(1, 8),
    t=st.one_of(num(-0.1, 0.3), st.sampled_from(SPECIAL_ARRAYS)),
    method=word("cubic", "linear"),
    q=integer(1, 8),
    axis=integer(-2, 1),
)
def test_tacho_and_decimation(pulses, ppr, t, method, q, axis):
    outcome(
        lambda: rs.tacho_to_angle(pulses, ppr, t, method=method),
        ("pulse_times", "pulses_per_rev", "t", "method"),
    )
    outcome(lambda: rs.anti_alias_decimate(np.vstack([_GOOD, _GOOD]), q, axis), ("q", "axis", "x"))


@fuzz(40)
@given(
    x=SIGNALS,
    speed=st.sampled_from(
        [
            np.full(1024, 100.0),
            100.0,
            None,
            np.full(10, 1.0),
            lambda t: 50.0 + t,
            np.full(1024, np.nan),
        ]
    ),
    nperseg=integer(1, 2048),
    fmax=st.one_of(st.none(), num(1.0, 5e3)),
)
def test_stft_campbell(x, speed, nperseg, fmax):
    outcome(
        lambda: rs.stft_campbell(x, FS, speed, nperseg=nperseg, max_frequency=fmax),
        ("x", "fs", "speed", "nperseg", "noverlap", "max_frequency"),
    )


# ------------------------------------------------------------------ rig helpers and examples


@fuzz(60)
@given(
    mass=num(0.0, 10.0),
    phase=num(-7.0, 7.0),
    force=num(0.0, 1e3),
    speed=num(0.0, 1e3),
    n=integer(1, 30),
    kyy=num(1e4, 1e9),
    overhang=num(0.0, 0.5),
)
def test_examples_and_rig_helpers(mass, phase, force, speed, n, kyy, overhang):
    outcome(lambda: rig.rig_unbalance(mass, phase=phase), ("mass", "phase"))
    outcome(lambda: rig.rig_motor(force, speed), ("force", "speed"))
    outcome(lambda: examples.jeffcott(mass=mass).critical_speeds, "mass")
    outcome(lambda: examples.friswell_two_disc(n, kyy).mass, ("n_elements", "kyy"))
    outcome(
        lambda: examples.overhung_rotor(n, overhang=overhang).mass,
        ("n_elements", "overhang", "bearing"),
    )
    outcome(lambda: examples.overhung_disc(overhang, 0.03).frequencies(speed), ("length", "speed"))


@pytest.mark.slow
@fuzz(8)
@given(
    variant=word("cylindrical", "spherical", "ball-bearing", "improved"),
    value=num(1e3, 1e9),
    name=st.sampled_from(["housing_kx", "belt_stiffness", "tilt_stiffness", "unknown"]),
)
def test_thesis_rig(variant, value, name):
    outcome(
        lambda: rig.thesis_rig(variant, **{name: value})[0].mass,
        ("variant", name, "rig parameters", "did not converge", "clearance", "load"),
    )


# ------------------------------------------------------------------ units, torsion, results


@fuzz(60)
@given(
    value=st.one_of(st.floats(-1e6, 1e6), st.sampled_from(SPECIAL), st.sampled_from(SPECIAL_ARRAYS))
)
def test_unit_converters(value):
    for convert in (rl.rpm, rl.to_rpm, rl.hz_to_rad_s, rl.rad_s_to_hz, rl.mm, rl.to_mm):
        try:
            out = convert(value)
        except (TypeError, ValueError) as exc:
            assert "value" in str(exc)
            continue
        # a converter changes the unit only: finite in, finite out (NaN passes through)
        assert np.array_equal(np.isfinite(out), np.isfinite(np.asarray(value, dtype=float)))


@fuzz(60)
@given(
    node=integer(0, 6),
    amount=num(0.0, 10.0),
    n_modes=st.one_of(st.none(), integer(1, 8)),
    direction=word("x", "y"),
    probe=integer(0, 6),
)
def test_torsion_and_result_accessors(node, amount, n_modes, direction, probe):
    rotor = ROTORS[0]
    model = outcome(
        lambda: rl.TorsionalModel(rotor, inertias=[(node, amount)], springs={0: 1e4}),
        ("inertias", "springs", "node"),
    )
    if model is not None:
        outcome(
            lambda: rl.torsional_modes(model, n_modes),
            ("model", "n_modes"),
            finite=lambda t: [t.frequencies_hz, t.shapes],
        )
    r = rl.unbalance_response(rotor, [10.0, 100.0], [(2, 1e-4, 0.0)])
    outcome(lambda: r.amplitude(probe, direction), ("node", "direction"))
    outcome(lambda: r.phase(probe, direction), ("node", "direction"))
    outcome(lambda: r.orbit_axes(probe), "node")
    outcome(lambda: rotor.node_at(amount), ("z", "no node there"))


_BALL_ROTOR = rl.Rotor(
    [rl.ShaftSection(0.3, 0.03, n_elements=3)],
    [rl.Disc.from_geometry(1, 0.1, 0.02)],
    [rl.BallBearingSupport(0, B), rl.BallBearingSupport(3, B)],
)


@fuzz(15)
@given(
    housings=st.one_of(
        st.none(),
        st.tuples(num(1e5, 1e10), num(1e5, 1e10)).map(lambda k: {0: (*k, 1.0), 3: (*k, 1.0)}),
        st.tuples(num(1e5, 1e10), num(1e5, 1e10), num(1e-3, 10.0)).map(lambda k: {0: k}),
    ),
    extra=st.one_of(st.none(), st.sampled_from(SPECIAL_ARRAYS)),
    max_iter=integer(1, 100),
    nodes=st.sampled_from([[0, 3], [1], [], [0, 0], [9], "0", None, [1.5]]),
    cutoff=num(10.0, 1e4),
)
def test_ball_bearing_statics_and_reduction(housings, extra, max_iter, nodes, cutoff):
    rotor = outcome(lambda: _BALL_ROTOR.with_supports([
        dataclasses.replace(s, housing=rl.Housing(m, kx, ky)) if (housings or {}).get(s.node)
        else s for s in _BALL_ROTOR.supports
        for kx, ky, m in [(housings or {}).get(s.node, (1.0, 1.0, 1.0))]]),
        ("mass", "kxx", "kyy"))
    if rotor is not None:
        outcome(
            lambda: rl.linearise_ball_bearings(rotor, extra, max_iter=max_iter).supports[0].load,
            ("extra_loads", "max_iter", "did not converge", "radial_load", "rotor"),
        )
    outcome(
        lambda: rl.sim.craig_bampton(_BALL_ROTOR.with_supports([]), nodes, cutoff).K,
        ("bearing_nodes", "cutoff_hz", "bearing node", "rigid body"),
    )


@fuzz(40)
@given(
    measured=st.one_of(
        st.lists(st.floats(1.0, 100.0), min_size=1, max_size=3), st.sampled_from(SPECIAL_ARRAYS)
    ),
    x0=num(1e-3, 1e3),
    low=num(1e-6, 1.0),
    high=num(1.0, 1e6),
    max_evaluations=integer(1, 30),
)
def test_update_model(measured, x0, low, high, max_evaluations):
    def evaluate(p):
        n = len(measured) if isinstance(measured, list) else 1
        return np.full(n, 10.0) * np.sqrt(p["k"])

    outcome(
        lambda: rl.linear.update_model(
            evaluate, measured, {"k": x0}, {"k": (low, high)}, max_evaluations=max_evaluations
        ),
        ("measured", "initial", "bounds", "max_evaluations", "weights"),
        finite=lambda f: [f.frequencies_hz, f.errors_percent, f.parameters["k"]],
    )
