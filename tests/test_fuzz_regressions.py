"""Regression tests for the cases found when the public API was fuzzed (issue 9 §3).

Each case once let another exception type escape (UnboundLocalError, LinAlgError,
ZeroDivisionError, AttributeError, OverflowError, IndexError, numba's TypingError ...), gave
a message that named no argument, or went wrong silently. Now invalid input raises
ValueError/TypeError naming the argument, and valid input gives a finite result.
"""

import math
import warnings

import numpy as np
import pytest

import rotorlab as rl
from rotorlab import examples
from rotorlab.bearing.load import max_load
from rotorlab.sim import rotor_sim

B = rl.bearing("6206")
FS0 = 1000.0
X0 = np.sin(2 * np.pi * 50.0 * np.arange(256) / FS0)


@pytest.fixture(scope="module")
def rot():
    return rl.Rotor(
        [rl.ShaftSection(0.5, 0.03, n_elements=4)],
        [rl.Disc.from_geometry(2, 0.2, 0.02)],
        [rl.LinearBearing(0, 1e7), rl.LinearBearing(4, 1e7)],
    )


@pytest.fixture(scope="module")
def srot():
    """A small rotor on two nonlinear 6206 ball bearings, for simulate_rotor."""
    return rl.linearise_ball_bearings(
        rl.Rotor(
            [rl.ShaftSection(0.3, 0.03, n_elements=3)],
            [rl.Disc.from_geometry(1, 0.1, 0.02)],
            [rl.BallBearingSupport(0, B), rl.BallBearingSupport(3, B)],
        )
    )


@pytest.fixture(scope="module")
def free():
    """An unsupported rotor: valid, with four rigid-body modes."""
    return rl.Rotor([rl.ShaftSection(0.5, 0.03, n_elements=2)])


# ------------------------------------------------------------ other exception types escaping


def test_load_distribution_bounds_max_iter():
    # was UnboundLocalError (max_iter=0) and a loop that never returned (2**70)
    for bad in (0, -1, 2**70):
        with pytest.raises(ValueError, match=rf"max_iter={bad}: it must lie in \[1, 10000\]"):
            rl.load_distribution(B, 1000.0, max_iter=bad)
    with pytest.raises(TypeError, match="max_iter must be an integer"):
        rl.load_distribution(B, 1000.0, max_iter=10.0)


def test_huge_loads_are_refused_with_the_bearing_s_limit():
    # was LinAlgError "SVD did not converge"
    with pytest.raises(ValueError, match=r"radial_load=1e\+308 N: it must lie in \[0, "):
        rl.load_distribution(B, 1e308)
    with pytest.raises(ValueError, match=r"radial_load=1e\+308 N"):
        rl.bearing_stiffness(B, 1e308)
    with pytest.raises(ValueError, match=r"axial_load=1e\+300 N"):
        rl.load_distribution(B, 0.0, axial_load=1e300)
    # just inside the limit the equilibrium is found
    limit = 0.99 * max_load(B)
    ld = rl.load_distribution(B, limit)
    assert np.all(np.isfinite(ld.loads)) and ld.residual <= 1e-10 * limit + 1e-12


def test_zero_load_is_valid_for_the_contact():
    # was ZeroDivisionError; the array form returned NaN at zero load
    c = rl.hertz_contact(B, "inner")
    assert c.under_load(0.0).mean_pressure == 0.0
    assert c.under_load(0.0).pressure(0.0, 0.0) == 0.0
    loaded = c.under_load(np.array([0.0, 100.0]))
    assert np.all(np.isfinite(loaded.mean_pressure)) and loaded.mean_pressure[0] == 0.0
    assert loaded.mean_pressure[1] == pytest.approx(2.0 / 3.0 * loaded.max_pressure[1])


def test_wrong_types_name_the_argument():
    # were AttributeError, AttributeError and numpy's UFuncTypeError
    with pytest.raises(TypeError, match="bearing must be a BallBearing, got NoneType"):
        rl.varying_compliance(None, 1000.0)
    with pytest.raises(TypeError, match="material must be a rotorlab Material"):
        rl.Disc.from_geometry(3, 0.25, 0.02, material=None)
    with pytest.raises(TypeError, match="cage_angle must be a real number, got str"):
        rl.bearing_stiffness(B, 1000.0, cage_angle="a")


def test_geometry_out_of_double_range_names_the_dimension():
    # were OverflowError (max_balls of D/d_m → 0, a disc's mass of 1e200 m)
    with pytest.raises(ValueError, match=r"pitch_diameter=1e\+308 m: it must lie in"):
        rl.BallBearing(9, 0.00996, 1e308, 0.00518, 0.00518)
    with pytest.raises(ValueError, match="ball_diameter=.* m: it must lie in"):
        rl.BallBearing(9, 1e-320, 0.046, 0.00518, 0.00518)
    with pytest.raises(ValueError, match=r"ball_diameter=1e-05 m: it must be at least 0.001"):
        rl.BallBearing(9, 1e-5, 1.0, 0.52e-5, 0.52e-5)
    with pytest.raises(
        ValueError,
        match=r"outer_diameter=1e\+200 m: its magnitude must be at "
        r"most 100 m",
    ):
        rl.Disc.from_geometry(3, 1e200, 0.02)


def test_simulate_bearing_checks_its_sequences():
    # were IndexError, "'float' object is not subscriptable", "'Spall' object is not iterable"
    with pytest.raises(ValueError, match=r"initial_velocity=\[1.0\]: it must be a sequence of 2"):
        rl.simulate_bearing(B, 100.0, 500.0, 0.01, 5000.0, initial_velocity=[1.0])
    with pytest.raises(ValueError, match="initial_velocity=0.0: it must be a sequence of 2"):
        rl.simulate_bearing(B, 100.0, 500.0, 0.01, 5000.0, initial_velocity=0.0)
    with pytest.raises(TypeError, match=r"defects must be a list of Spall, got a single Spall"):
        rl.simulate_bearing(
            B, 100.0, 500.0, 0.01, 5000.0, defects=rl.sim.Spall("outer", 1e-3, 1e-5)
        )
    with pytest.raises(TypeError, match=r"waviness\[0\] must be a Waviness"):
        rl.simulate_bearing(B, 100.0, 500.0, 0.01, 5000.0, waviness=[1.0])


def test_simulate_rotor_refuses_what_broke_the_kernel(srot):
    # contact_damping=1e30 was a numba TypingError (an auto substep count beyond int64), a
    # sampling rate of 5e-324 Hz a ZeroDivisionError
    with pytest.raises(ValueError, match=r"contact_damping=1e\+30 N·s/m: its magnitude must be"):
        rl.simulate_rotor(srot, 100.0, 0.01, 2000.0, contact_damping=1e30)
    with pytest.raises(
        ValueError,
        match=r"duration=0.02 s at fs=4.94066e-324 Hz gives fewer "
        r"than 2 samples",
    ):
        rl.simulate_rotor(srot, 100.0, 0.02, fs=5e-324)
    # the largest damping accepted needs more substeps than allowed: a clear error, no hang
    with pytest.raises(ValueError, match=r"fs=2000 Hz: a stable RK4 step needs .* substeps"):
        rl.simulate_rotor(srot, 100.0, 0.01, 2000.0, contact_damping=1e15)


def test_signal_functions_name_the_argument():
    # envelope: LinAlgError (singular matrix) from a band-pass scipy cannot realise
    with pytest.raises(ValueError, match=r"band=\(1e-09, 2e-09\) Hz: a Butterworth band-pass"):
        rl.signal.envelope_spectrum(X0, 1.0, band=(1e-9, 2e-9))
    # tacho_to_angle at one scalar time, method="linear": was a TypeError from item assignment
    pulses = np.arange(20) * 0.01
    linear = rl.signal.tacho_to_angle(pulses, 4, 0.05, method="linear")
    cubic = rl.signal.tacho_to_angle(pulses, 4, 0.05)
    assert isinstance(linear, float) and linear == pytest.approx(cubic) == pytest.approx(
        2 * math.pi * 5 / 4
    )
    # match_peaks: OverflowError from 10**(1e308/20)
    spec = rl.signal.spectrum(X0, FS0)
    with pytest.raises(ValueError, match=r"min_snr_db=1e\+308 dB: it must lie in \[-300, 300\]"):
        rl.signal.match_peaks(spec, 50.0, 0.5, min_snr_db=1e308)


def test_overhung_disc_refuses_an_overflowing_stiffness():
    # was LinAlgError from the inverse of a 1e-300 flexibility
    with pytest.raises(ValueError, match=r"bending_stiffness=1e\+300 N·m²: its magnitude"):
        rl.OverhungDisc(0.3, 1e300, 7.7, 0.0, 0.03).frequencies(500.0)
    fw, bw = rl.OverhungDisc(0.3, 1e15, 7.7, 0.0, 0.03).frequencies(500.0)
    assert np.all(np.isfinite(fw)) and np.all(np.isfinite(bw))


def test_unsupported_rotor_is_valid_for_frf_and_unbalance(free):
    # both were LinAlgError (singular matrix) although an unsupported rotor is valid
    with pytest.raises(ValueError, match=r"freqs=0 Hz: the dynamic stiffness is singular there"):
        rl.frf(free, 0.0, [0.0], 0, 0)
    h = rl.frf(free, 0.0, [10.0, 100.0], 0, 0)
    assert np.all(np.isfinite(h.values))
    r = rl.unbalance_response(free, [0.0, 10.0], [(1, 1e-4, 0.0)])
    assert np.all(np.isfinite(r.response)) and np.all(r.response[0] == 0.0)


def test_memory_guards_refuse_before_allocating():
    # were attempts to allocate 11.9 GiB, 16 GiB and 16 GiB
    with pytest.raises(
        ValueError,
        match=r"n_elements=10000: it would need an array of .* GiB, "
        r"above the limit of 2 GiB",
    ):
        rl.Rotor([rl.ShaftSection(0.5, 0.03, n_elements=10000)])
    with pytest.raises(ValueError, match=r"nfft=2147483648: it would need .* GiB"):
        rl.signal.spectrum(X0, FS0, nfft=2**31)
    fs = 2000.0
    t = np.arange(4000) / fs
    theta = 2 * np.pi * 10.0 * t
    x = np.sin(3 * theta)
    with pytest.raises(ValueError, match=r"max_order=1e-06: it must lie in \[0.001, 32\)"):
        rl.signal.order_spectrum(x, fs, theta, samples_per_rev=64, max_order=1e-6)
    # a long filter within the limits is built, and the record is then too short for it
    with pytest.raises(ValueError, match="x is too short"):
        rl.signal.order_spectrum(x, fs, theta, samples_per_rev=64, max_order=1e-3)
    # the filter-length guard itself: refused before a 2**22-tap filter is designed
    from rotorlab.signal.order_tracking import _kaiser_lowpass

    with pytest.raises(ValueError, match=r"max_order: .* taps, more than 4194304"):
        _kaiser_lowpass(1e-4, 2e-4, 2000.0)


# ------------------------------------------------------------ messages that named nothing


def test_vague_messages_now_name_the_argument(rot, srot):
    with pytest.raises(ValueError, match=r"n_basis=-5: it must lie in \[1, inf\]"):
        rl.modal(rot, n_modes=4, n_basis=-5)
    held = rl.Rotor(
        [rl.ShaftSection(0.5, 0.03, n_elements=2)],
        supports=[rl.Joint("cylindrical", i) for i in range(3)],
    )
    with pytest.raises(ValueError, match="no free degree of freedom"):
        rl.modal(held)
    with pytest.raises(ValueError, match="no free degree of freedom"):
        rl.campbell(held, [0.0, 10.0])
    static = rl.static_deflection(held)  # nothing moves: a valid (zero) static solution
    assert np.all(static.displacements == 0.0)
    with pytest.raises(ValueError, match=r"mass=-10 kg: it must be > 0"):
        rl.JeffcottRotor.from_damping_ratio(-10.0, 4e6, 0.02)
    with pytest.raises(ValueError, match=r"damping_ratio=-1: it must be >= 0"):
        rl.JeffcottRotor.from_damping_ratio(10.0, 4e6, -1.0)
    with pytest.raises(ValueError, match=r"n_points=-1: it must lie in \[2, "):
        examples.jeffcott().orbit(632.0, -1)
    with pytest.raises(TypeError, match="extra_loads must be an array of real numbers, got str"):
        rl.static_deflection(rot, "abc")
    with pytest.raises(ValueError, match=r"extra_loads has shape \(3,\): it must be a vector"):
        rl.static_deflection(rot, [1.0, 2.0, 3.0])
    with pytest.raises(TypeError, match="unbalance must be an Unbalance.*got NoneType"):
        rl.unbalance_response(rot, [100.0, 200.0], None)
    with pytest.raises(TypeError, match="unbalance must be a list.*got NoneType"):
        rl.simulate_rotor(srot, 100.0, 0.01, 2000.0, unbalance=None)


# ------------------------------------------------------------ silent or misleading


@pytest.mark.parametrize("substeps", [0, -1])
def test_simulate_rotor_refuses_no_substeps(srot, substeps):
    # substeps=0 returned a run without motion, -1 ran without complaint
    with pytest.raises(ValueError, match=rf"substeps={substeps}: it must lie in \[1, 100000\]"):
        rl.simulate_rotor(srot, 100.0, 0.01, 2000.0, substeps=substeps)


@pytest.mark.parametrize("name", ["unbalance_phase", "cage_angle", "load_angle"])
def test_nan_inputs_of_simulate_bearing_are_called_nan(name):
    # were reported as "the time step is too large for the contact stiffness"
    with pytest.raises(ValueError, match=rf"{name}=nan rad: it must be finite"):
        rl.simulate_bearing(B, 100.0, 500.0, 0.01, 5000.0, **{name: float("nan")})


def test_curvature_ratio_beyond_the_solver_is_refused():
    # returned stiffness 0.0 and an infinite elliptic integral
    with pytest.raises(ValueError, match=r"Ry/Rx=1e\+13: it must lie in \[1, 10000\]"):
        rl.point_contact(1e-3, 1e10, 2.2e11)
    c = rl.point_contact(1e-3, 10.0, 2.2e11)  # the largest ratio accepted
    assert np.isfinite(c.stiffness) and c.stiffness > 0 and np.isfinite(c.first_kind)


def test_an_overdamped_mode_is_reported_as_overdamped():
    rotor = rl.Rotor(
        [rl.ShaftSection(0.5, 0.03, n_elements=4)],
        [rl.Disc.from_geometry(2, 0.2, 0.02)],
        [rl.LinearBearing(0, 1e7), rl.LinearBearing(4, 1e7), rl.LinearBearing(0, 0.0, cxx=1e4)],
    )
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no divide-by-zero warning on the way
        m = rl.modal(rotor)
        over = m.overdamped
    assert np.any(over) and np.all(np.isinf(m.log_decrements[over]))


def test_an_overdamped_mode_has_a_damping_ratio_of_one_never_nan():
    # how it is reported today: ζ = 1 and an infinite log decrement, never NaN
    rotor = rl.Rotor(
        [rl.ShaftSection(0.5, 0.03, n_elements=4)],
        [rl.Disc.from_geometry(2, 0.2, 0.02)],
        [rl.LinearBearing(0, 1e7), rl.LinearBearing(4, 1e7), rl.LinearBearing(0, 0.0, cxx=1e4)],
    )
    with np.errstate(divide="ignore"):
        m = rl.modal(rotor)
        log_dec = m.log_decrements
    z = m.damping_ratios
    assert np.all((z >= -1e-9) & (z <= 1.0)) and not np.any(np.isnan(log_dec))
    assert np.all(np.isinf(log_dec[z == 1.0])) and np.any(z == 1.0)
    # a 1e12 N·s/m damper clamps its node: every mode left is lightly damped and finite
    clamped = rl.Rotor(
        rotor.shaft, rotor.discs, [rl.LinearBearing(0, 1e7, cxx=1e12), rl.LinearBearing(4, 1e7)]
    )
    assert np.all(np.isfinite(rl.modal(clamped).log_decrements))


def test_preload_no_bearing_can_have_is_refused():
    # was accepted, then load_distribution did not converge (and with 2**70 never returned)
    with pytest.raises(ValueError, match=r"clearance=-0.000995 m: it must lie in \(−0.02·D"):
        rl.bearing("6206", clearance=-0.000995)
    strong = rl.bearing("6206", clearance=-1.99e-4)  # the heaviest preload accepted
    for load in (0.0, 1.0, 1e4):
        assert np.isfinite(rl.load_distribution(strong, load).residual)


def test_a_preloaded_bearing_reaches_equilibrium_under_a_tiny_load():
    # "did not reach equilibrium (residual 1.1e-12 N for load 1e-12 N)": the tolerance now
    # allows for the rounding of the preloaded balls' forces
    five = rl.bearing("6206", n_balls=5, clearance=-2e-5)
    for load in (1e-12, 1e-9, 1e-3):
        ld = rl.load_distribution(five, load)
        assert ld.n_loaded == 5 and ld.residual < 1e-7


def test_a_three_ball_bearing_slides_until_a_second_ball_engages():
    # found by the fuzz tests: one loaded ball that does not line up with the load leaves a
    # tangential residual (here 99.8 N of 1000 N); the push along the free direction was a
    # tenth of the clearance (0.05 µm) per step, too little to reach the next ball in 100
    three = rl.bearing("6206", n_balls=3, clearance=-1e-6)
    ld = rl.load_distribution(three, 1000.0, load_angle=0.0, cage_angle=0.1)
    assert ld.residual <= 1e-10 * 1000.0 + 1e-8 and ld.n_loaded >= 2
    f = np.array(
        [
            np.sum(ld.loads * np.cos(ld.contact_angles) * np.cos(ld.ball_angles)),
            np.sum(ld.loads * np.cos(ld.contact_angles) * np.sin(ld.ball_angles)),
        ]
    )
    np.testing.assert_allclose(f, [1000.0, 0.0], atol=1e-6)


def test_flags_must_be_booleans_and_numpy_numbers_are_numbers(rot):
    with pytest.raises(TypeError, match="shear must be True or False, got str 'no'"):
        rl.Rotor(rot.shaft, shear="no")
    with pytest.raises(TypeError, match="gravity must be True or False, got NoneType"):
        rl.static_deflection(rot, gravity=None)
    with pytest.raises(TypeError, match="cage_averaged must be True or False, got str"):
        rl.bearing_stiffness(B, 1000.0, cage_averaged="yes")
    with pytest.raises(TypeError, match="include_tilt must be True or False"):
        rl.bearing_stiffness(B, 1000.0, include_tilt=1)
    j = rl.JeffcottRotor(10.0, 4e6, support_stiffness_x=np.int64(5))
    assert j.support_stiffness_x == 5.0 and np.isfinite(j.critical_speeds[0])
    assert rl.JeffcottRotor(np.float64(10.0), np.int64(4_000_000)).critical_speeds[0] > 0
    with pytest.raises(TypeError, match="support_stiffness_y must be a real number"):
        rl.JeffcottRotor(10.0, 4e6, support_stiffness_y=True)
    # the argument is called q, and so is it named
    with pytest.raises(ValueError, match=r"q=0: it must lie in \[1, "):
        rl.signal.anti_alias_decimate(X0, 0)


def test_results_that_would_overflow_are_refused(rot):
    # each returned NaN silently
    with pytest.raises(ValueError, match=r"speed=1e\+200 rad/s: it must lie in \[0, 1e\+07\]"):
        rl.JeffcottRotor(10.0, 4e6).response(1e200)
    with pytest.raises(ValueError, match=r"freqs=\[1e\+200\]: .*frequencies in \[0, 1e\+07\] Hz"):
        rl.frf(rot, 0.0, [1e200], 0, 0)
    with pytest.raises(ValueError, match=r"speeds contains 1e\+200 rad/s"):
        rl.unbalance_response(rot, [1e200], [(1, 1e-4, 0.0)])
    with pytest.raises(ValueError, match=r"speed=1e\+200 rad/s: its magnitude must be at most"):
        rl.modal(rot, 1e200)
    n = rot.assembled.M.shape[0]
    with pytest.raises(ValueError, match=r"extra_loads contains 1e\+308 N"):
        rl.static_deflection(rot, np.full(n, 1e308))
    # the largest values accepted give finite results
    assert np.all(np.isfinite(rl.JeffcottRotor(10.0, 4e6).amplitude(1e7)))
    assert np.all(np.isfinite(rl.frf(rot, 1e7, [1e7], 0, 0).values))
    assert np.all(np.isfinite(rl.static_deflection(rot, np.full(n, 1e12)).displacements))


def test_bearing_forces_of_a_rotor_run_are_checked_for_finiteness(srot, monkeypatch):
    original = rotor_sim.kern.integrate_rotor

    def poisoned(*args):
        original(*args)
        args[-2][...] = np.nan  # the bearing forces of the piece

    monkeypatch.setattr(rotor_sim.kern, "integrate_rotor", poisoned)
    with pytest.raises(ValueError, match=r"non-finite state or bearing force"):
        rl.simulate_rotor(srot, 100.0, 0.005, 2000.0)


def test_ball_forces_of_a_bearing_run_are_checked_for_finiteness(monkeypatch):
    from rotorlab.sim import bearing_sim

    original = bearing_sim.kern.integrate_rk4

    def poisoned(*args):
        original(*args)
        args[-1][...] = np.nan  # the ball forces

    monkeypatch.setattr(bearing_sim.kern, "integrate_rk4", poisoned)
    with pytest.raises(ValueError, match=r"non-finite state or ball force"):
        rl.simulate_bearing(B, 100.0, 500.0, 0.005, 5000.0)


def test_contact_loads_that_do_not_fit_an_array_contact_are_named():
    # hypothesis (test_point_contact): an empty load array on a two-geometry contact raised
    # numpy's "operands could not be broadcast" from inside the formulas, naming nothing
    from rotorlab.bearing.hertz import point_contact

    contact = point_contact(1.0, [1.0, 2.0], 1e9)
    for call, name in ((contact.under_load, "load"), (contact.load_at, "deflection")):
        for bad in (np.array([]), [1e-6, 2e-6, 3e-6]):
            with pytest.raises(ValueError, match=rf"{name} of shape \(\d,\) does not broadcast"):
                call(bad)
    assert np.shape(contact.under_load([1.0, 2.0]).semi_major) == (2,)
    assert np.shape(contact.load_at(1e-6)) == (2,)
