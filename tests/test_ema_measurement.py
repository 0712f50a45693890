"""The simulated impact test (rotorlab.ema.measurement) against independent references: the
spring–mass impact for the hammer, quadrature for its spectrum, the closed-form single-DOF
response for the modal superposition, rl.frf for the rig's records, √(k/(m + m_a)) for the
mass loading, and the statistics of the added noise."""

import math
import warnings

import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp

import rotorlab as rl
from rotorlab import rig
from rotorlab.ema import measurement as me
from rotorlab.ema.measurement import (
    Accelerometer,
    Acquisition,
    ClippingWarning,
    DoubleHitWarning,
    Hammer,
    HammerBandWarning,
    LeakageWarning,
    TestPoint,
    TorsionIgnoredWarning,
    model_under_test,
    simulate_impact_test,
)


@pytest.fixture(scope="module")
def rig_rotor():
    rotor, _, nodes = rig.thesis_rig("improved", **rig.RIG_FITTED)
    return rotor


def quiet(fn, *args, **kwargs):
    """Call fn with the measurement warnings silenced (tests that check them say so)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", me.MeasurementWarning)
        return fn(*args, **kwargs)


# --- hammer ---------------------------------------------------------------------------------
def test_pulse_is_the_head_mass_bouncing_on_the_tip_spring():
    # Newton's law for the head (mass m, speed v0) on the tip spring k against a rigid wall,
    # integrated numerically until the spring is unloaded: the contact time, the peak force
    # v0·√(km) and the force history k·x(t). Tolerance 1e-8: the integrator runs at
    # rtol 1e-12, its error on these quantities is ~1e-10.
    hammer = Hammer(tip_stiffness=2.5e6, head_mass=0.2)
    m, k, v0 = hammer.head_mass, hammer.tip_stiffness, 1.3

    def unloaded(t, y):
        return y[0]

    unloaded.terminal, unloaded.direction = True, -1
    sol = solve_ivp(lambda t, y: [y[1], -k / m * y[0]], (0.0, 1.0), [0.0, v0], method="DOP853",
                    rtol=1e-12, atol=1e-18, events=unloaded, dense_output=True)
    t_c = sol.t_events[0][0]
    assert hammer.contact_duration == pytest.approx(t_c, rel=1e-8)
    peak = v0 * math.sqrt(k * m)
    fs, n, delay = 2.0e5, 200, 1e-4
    pulse = hammer.pulse(fs, n, peak, delay=delay)
    t = np.arange(n) / fs
    inside = (t >= delay) & (t <= delay + t_c)
    ref = np.zeros(n)
    ref[inside] = k * sol.sol(t[inside] - delay)[0]
    np.testing.assert_allclose(pulse, ref, rtol=0, atol=1e-8 * peak)
    assert pulse.max() == pytest.approx(peak, rel=1e-3)  # a sample near the peak


def _quad_spectrum(hammer, f, pulses):
    """∫ f(t) e^{−i2πft} dt by adaptive quadrature (QUADPACK's QAWO for the oscillating
    weights cos, sin) over each contact."""
    tc = hammer.contact_duration
    w = 2 * math.pi * f
    out = 0j
    for t0, a in pulses:
        def force(t, t0=t0, a=a):
            return a * math.sin(math.pi * (t - t0) / tc)

        opts = dict(epsabs=1e-14 * a * tc, epsrel=1e-13, limit=400)
        re = quad(force, t0, t0 + tc, weight="cos", wvar=w, **opts)[0]
        im = -quad(force, t0, t0 + tc, weight="sin", wvar=w, **opts)[0]
        out += re + 1j * im
    return out


def test_spectrum_matches_quadrature_including_its_removable_singularities():
    # Tolerance 1e-10 of F(0): quadrature at epsrel 1e-13 of smooth integrands; the closed
    # form's removable singularities (f = ±1/(2T_c)) and the first zero (1.5/T_c) included.
    hammer = Hammer.with_tip("plastic")
    tc = hammer.contact_duration
    f = np.array([0.0, 0.3 / tc, 0.5 / tc, -0.5 / tc, 1.0 / tc, 1.5 / tc, 2.7 / tc, 7.1 / tc,
                  -3.3 / tc, 0.5 / tc * (1 + 1e-9)])
    for delay, double in ((0.0, None), (3e-3, (2.5 * tc, 0.4))):
        spec = hammer.spectrum(f, 80.0, delay=delay, double_hit=double)
        pulses = hammer._pulses(80.0, delay, double)
        ref = np.array([_quad_spectrum(hammer, fi, pulses) for fi in f])
        scale = 2 * 80.0 * tc / math.pi
        np.testing.assert_allclose(spec, ref, rtol=0, atol=1e-10 * scale)
    # the impulse: 2AT_c/π (the area of the half-sine), exactly
    assert hammer.spectrum([0.0], 80.0)[0].real == pytest.approx(2 * 80.0 * tc / math.pi,
                                                                 rel=1e-14)


def test_usable_band_is_the_exact_root_of_the_spectrum():
    hammer = Hammer.with_tip("rubber")
    tc = hammer.contact_duration
    # |F(1/T_c)/F(0)| = |cos π/(1 − 4)| = 1/3 exactly: −9.54 dB lands on 1/T_c (to brentq's
    # 1e-15 in x)
    assert hammer.usable_band_hz(20 * math.log10(3.0)) == pytest.approx(1.0 / tc, rel=1e-12)
    for drop in (3.0, 10.0, 40.0):
        f = hammer.usable_band_hz(drop)
        level = abs(hammer.spectrum([f])[0]) / abs(hammer.spectrum([0.0])[0])
        assert level == pytest.approx(10 ** (-drop / 20), rel=1e-10)
        assert 0 < f < 1.5 / tc  # on the main lobe, before its first zero
    # the rule of thumb: −10 dB at ≈ 1/T_c (1.02/T_c), 1 % (−40 dB) before 1.5/T_c
    assert hammer.usable_band_hz(10.0) * tc == pytest.approx(1.02, abs=0.01)


def test_named_tips_have_the_stated_bands():
    # TIP_STIFFNESS's docstring: −10 dB at ≈ 0.5, 2 and 8 kHz with the 0.16 kg head (5 %:
    # the stiffnesses are rounded to two digits)
    bands = {tip: Hammer.with_tip(tip).usable_band_hz() for tip in me.TIP_STIFFNESS}
    assert bands["rubber"] == pytest.approx(500, rel=0.05)
    assert bands["plastic"] == pytest.approx(2000, rel=0.05)
    assert bands["steel"] == pytest.approx(8000, rel=0.05)


# --- the modal superposition on one DOF -----------------------------------------------------
SDOF = dict(m=2.0, f_n=20.0, zeta=0.05)


def _sdof_reference():
    """Closed-form acceleration of m ẍ + cẋ + kx = f(t) from rest for a half-sine f: the
    convolution with the impulse response e^{−σt} sin(ω_d t)/(mω_d) by quadrature during the
    contact, the textbook free decay after it."""
    m, zeta = SDOF["m"], SDOF["zeta"]
    wn = 2 * math.pi * SDOF["f_n"]
    k, c = m * wn**2, 2 * zeta * m * wn
    sig, wd = zeta * wn, wn * math.sqrt(1 - zeta**2)
    hammer = Hammer(tip_stiffness=0.16 * (math.pi / 0.004) ** 2)  # T_c = 4 ms
    tc, a_sin, amp, t0 = hammer.contact_duration, math.pi / hammer.contact_duration, 50.0, 0.01

    def h(t):
        return math.exp(-sig * t) * math.sin(wd * t) / (m * wd)

    def hd(t):
        return math.exp(-sig * t) * (math.cos(wd * t) - sig / wd * math.sin(wd * t)) / m

    def state(s):
        e = min(s, tc)
        opts = dict(epsabs=0.0, epsrel=1e-13, limit=200)
        x = quad(lambda u: h(s - u) * amp * math.sin(a_sin * u), 0, e, **opts)[0]
        v = quad(lambda u: hd(s - u) * amp * math.sin(a_sin * u), 0, e, **opts)[0]
        return x, v

    x_e, v_e = state(tc)

    def acc(t):
        s = t - t0
        if s <= 0:
            return 0.0
        if s <= tc:
            x, v = state(s)
            return (amp * math.sin(a_sin * s) - c * v - k * x) / m
        d = s - tc
        x = math.exp(-sig * d) * (x_e * math.cos(wd * d) + (v_e + sig * x_e) / wd
                                  * math.sin(wd * d))
        v = math.exp(-sig * d) * (v_e * math.cos(wd * d) - (sig * v_e + wn**2 * x_e) / wd
                                  * math.sin(wd * d))
        return (-c * v - k * x) / m

    matrices = (np.array([[m]]), np.array([[k]]), np.array([[c]]))
    return matrices, hammer, ((t0, amp),), acc


def test_modal_response_of_one_dof_matches_the_closed_form():
    # Tolerance 1e-12 of the peak: both sides are exact (quadrature at 1e-13); this checks the
    # modal residues, the closed-form integration of the half-sine per mode (sampled records)
    # and, for the filtered records, the Fourier-series response minus the decay of the
    # record's periodic predecessors, Σ_{m≥1} a(t + mT), summed here from the closed form.
    (M, K, C), hammer, pulses, acc = _sdof_reference()
    modes = me._modes(me._decompose(M, K, C), 0, [0])
    fs, n = 1024.0, 256  # T = 0.25 s: e^{−ζωT} = 0.21, a strongly leaking record
    t = np.arange(n) / fs
    ref = np.array([acc(ti) for ti in t])
    _, sampled = me._records_sampled(modes, hammer, pulses, fs, n)
    np.testing.assert_allclose(sampled[0], ref, rtol=0, atol=1e-12 * np.abs(ref).max())

    period = n / fs
    f_k = np.arange(n // 2 + 1) * fs / n
    spec = hammer._spectrum(f_k, pulses)
    spec[-1] = 0.0
    w = 2 * np.pi * f_k
    m, k, c = M[0, 0], K[0, 0], C[0, 0]
    inertance = -(w**2) / (k - m * w**2 + 1j * c * w)
    periodic = np.fft.irfft(fs * inertance * spec, n)
    earlier = sum(np.array([acc(ti + j * period) for ti in t]) for j in range(1, 60))
    _, filtered = me._records_filtered(modes, hammer, pulses, fs, n)
    np.testing.assert_allclose(filtered[0], periodic - earlier, rtol=0,
                               atol=1e-12 * np.abs(ref).max())
    # the modal inertance itself, against the closed form, on a fine grid through resonance
    f = np.linspace(0.0, 200.0, 2001)
    w = 2 * np.pi * f
    np.testing.assert_allclose(me._inertance(modes, f)[0], -(w**2) / (k - m * w**2 + 1j * c * w),
                               rtol=1e-12, atol=1e-15)


# --- the rig: records against rl.frf --------------------------------------------------------
@pytest.mark.parametrize("speed, mass", [(0.0, 0.0), (0.0, 0.005), (125.7, 0.005)])
def test_noise_free_records_give_the_model_inertance(rig_rotor, speed, mass):
    # issue 13 §4: the DFT ratio of noise-free records is the model's FRF within 1e-6
    # relative wherever the force spectrum is above 1 % of its peak. The record (8 s, 3 %
    # damping added) decays to e^{−25} of the slowest mode, so no leakage enters; the modal
    # sum itself agrees with rl.frf's direct solve to ~1e-8 (its worst bins are the tiny
    # cross-direction FRFs).
    hit = TestPoint(20, "x")
    points = [TestPoint(0, "x"), TestPoint(10, "x"), TestPoint(20, "x"), TestPoint(20, "y"),
              TestPoint(5, "y", housing=True)]
    acq = Acquisition(fs=2560.0, record_length=8.0, n_averages=2)
    with warnings.catch_warnings():
        warnings.simplefilter("error", me.MeasurementWarning)  # a clean test warns of nothing
        test = simulate_impact_test(rig_rotor, hit, points, acquisition=acq,
                                    accelerometer=Accelerometer(mass=mass), speed=speed,
                                    added_damping_ratio=0.03)
    assert test.residual_decay < 1e-10
    assert not test.any_clipped and not test.double_hit.any()
    f = np.fft.rfftfreq(acq.n_samples, 1.0 / acq.fs)
    force = np.fft.rfft(test.force, axis=-1)
    level = np.abs(force[0]) / np.abs(force[0]).max()
    band = np.flatnonzero((level > 0.01) & (f > 0))
    assert f[band].max() > 1200.0  # the plastic tip's force covers the whole 1280 Hz
    sel = band[::67]  # 150 of the 10 240 bins: rl.frf solves the model once per bin
    for i in range(len(points)):
        ratio = np.fft.rfft(test.response[:, i], axis=-1)[:, sel] / force[:, sel]
        ref = rl.frf(test.model(i), speed, f[sel], test.hit_dof, int(test.point_dofs[i]),
                     kind="inertance").values
        assert np.max(np.abs(ratio - ref) / np.abs(ref)) < 1e-6, points[i]
    # roving: each point's record came from the rotor with the accelerometer at that point
    if mass:
        f0 = rl.modal(test.model(0), speed, n_modes=1).frequencies_hz[0]
        f2 = rl.modal(test.model(2), speed, n_modes=1).frequencies_hz[0]
        assert f0 != f2


def test_short_record_warns_of_leakage_and_says_by_how_much(rig_rotor):
    acq = Acquisition(fs=2560.0, record_length=0.5, n_averages=1)
    with pytest.warns(LeakageWarning, match=r"record_length=0\.5 s .* still .* % .* needs a "
                                            r"record of"):
        test = simulate_impact_test(rig_rotor, TestPoint(20, "x"), [TestPoint(20, "x")],
                                    acquisition=acq)
    # the amount is the slowest excited mode's decay over the record: one of the model's
    # e^{Re λ (T − t_hit)}, to rounding
    lam = rl.modal(test.model(0), 0.0).eigenvalues
    left = np.exp(lam.real * (acq.duration - acq.pretrigger))
    assert np.min(np.abs(left - test.residual_decay)) < 1e-9
    assert 0.01 < test.residual_decay < 1.0
    # and the leak is real: the DFT ratio departs from the FRF by far more than 1e-6
    f = np.fft.rfftfreq(acq.n_samples, 1.0 / acq.fs)[1:400]
    ratio = (np.fft.rfft(test.response[0, 0])[1:400] / np.fft.rfft(test.force[0])[1:400])
    ref = rl.frf(test.model(0), 0.0, f, test.hit_dof, test.hit_dof, kind="inertance").values
    assert np.max(np.abs(ratio - ref) / np.abs(ref)) > 1e-2


def test_filtered_and_unfiltered_records_agree_for_a_soft_tip(rig_rotor):
    # The filter removes the force above fs/2: for the rubber tip at 10240 Hz (x = fs·T_c =
    # 20) the pointwise difference of the force records is bounded by 2∫_{fs/2}^∞ |F| df ≤
    # (A/π) ln((x + 1)/(x − 1)) (the side lobes' envelope 1/(x² − 1)).
    hammer = Hammer.with_tip("rubber")
    common = dict(hammer=hammer, added_damping_ratio=0.02, peak_force=100.0)
    a = Acquisition(fs=10240.0, record_length=0.4, n_averages=1)
    b = Acquisition(fs=10240.0, record_length=0.4, n_averages=1, anti_aliasing=False)
    points = [TestPoint(20, "x")]
    ta = quiet(simulate_impact_test, rig_rotor, TestPoint(20, "x"), points, acquisition=a,
               **common)
    tb = quiet(simulate_impact_test, rig_rotor, TestPoint(20, "x"), points, acquisition=b,
               **common)
    x = a.fs * hammer.contact_duration
    bound = 100.0 / math.pi * math.log((x + 1) / (x - 1))
    gap = np.abs(ta.force - tb.force).max()
    assert gap < bound
    assert gap > 0.05 * bound  # and the filter does act
    # the unfiltered force is the sampled half-sine itself
    np.testing.assert_array_equal(tb.force[0], hammer.pulse(b.fs, b.n_samples, 100.0,
                                                            delay=b.pretrigger))


# --- mass loading ---------------------------------------------------------------------------
def test_mass_loading_lowers_the_frequency_as_sqrt_k_over_m_plus_ma():
    # A short, thick (rigid) shaft with equal discs and springs at both ends, its tilts held
    # by stiff bushings: its lowest mode is a rigid translation (bounce), ω² = 2k/(m + 2m_a)
    # with the accelerometers (one per end, both mounted) adding 2m_a. The shaft's bending
    # (≈ 5e4 times stiffer than the springs) moves it by ~1e-5 relative: the tolerance.
    k, m_disc, m_a = 1e5, 5.0, 0.05
    shaft = rl.ShaftSection(0.05, 0.05, n_elements=1)
    discs = [rl.Disc(0, m_disc, 0.01, 0.005), rl.Disc(1, m_disc, 0.01, 0.005)]
    rotor = rl.Rotor([shaft], discs, [rl.LinearBearing(0, k, tilt_stiffness=1e7),
                                      rl.LinearBearing(1, k, tilt_stiffness=1e7)])
    m_total = rotor.mass
    points = [TestPoint(0, "x"), TestPoint(1, "x")]
    acq = Acquisition(fs=512.0, record_length=4.0, n_averages=1)
    test = quiet(simulate_impact_test, rotor, TestPoint(0, "x"), points, acquisition=acq,
                 accelerometer=Accelerometer(mass=m_a), roving=False)
    f_base = rl.modal(rotor, 0.0, n_modes=1).frequencies_hz[0]
    f_loaded = rl.modal(test.model(0), 0.0, n_modes=1).frequencies_hz[0]
    assert f_base == pytest.approx(math.sqrt(2 * k / m_total) / (2 * math.pi), rel=1e-5)
    assert f_loaded == pytest.approx(math.sqrt(2 * k / (m_total + 2 * m_a)) / (2 * math.pi),
                                     rel=1e-5)
    # and the records are those of the loaded rotor: the FRF peak sits at its frequency
    # (the damping is the springs' nil plus none added: a sharp line, located to 1 bin)
    # (the last bin, fs/2, is the filter's edge: no force there)
    ratio = np.abs(np.fft.rfft(test.response[0, 0])[:-1] / np.fft.rfft(test.force[0])[:-1])
    f = np.fft.rfftfreq(acq.n_samples, 1 / acq.fs)[:-1]
    low = f < 1.5 * f_base
    assert abs(f[low][np.argmax(ratio[low])] - f_loaded) <= acq.frequency_resolution


# --- noise, clipping, double hits ------------------------------------------------------------
def test_noise_is_seeded_additive_and_of_the_asked_rms(rig_rotor):
    acq = Acquisition(fs=2560.0, record_length=1.0, n_averages=4)
    common = dict(acquisition=acq, added_damping_ratio=0.05)
    points = [TestPoint(n, "y") for n in (0, 10, 20)]
    clean = simulate_impact_test(rig_rotor, TestPoint(20, "y"), points, **common)
    noisy = [simulate_impact_test(rig_rotor, TestPoint(20, "y"), points,
                                  accelerometer=Accelerometer(noise=0.2),
                                  hammer=Hammer(noise=0.05), seed=s, **common)
             for s in (7, 7, 8)]
    np.testing.assert_array_equal(noisy[0].response, noisy[1].response)  # same seed
    assert not np.array_equal(noisy[0].response, noisy[2].response)
    # the noise's rms over 4 × 3 × 2560 samples: its relative standard error is 1/√(2n) =
    # 0.4 %; 2 % is five of them
    assert np.std(noisy[0].response - clean.response) == pytest.approx(0.2, rel=0.02)
    assert np.std(noisy[0].force - clean.force) == pytest.approx(0.05, rel=0.04)
    assert np.mean(noisy[0].response - clean.response) == pytest.approx(0.0, abs=0.02)
    # SNR: each channel's noise is its clean rms over 10^(SNR/20), exactly as stored
    snr = simulate_impact_test(rig_rotor, TestPoint(20, "y"), points, seed=1,
                               accelerometer=Accelerometer(snr_db=20.0), **common)
    rms = np.sqrt(np.mean(clean.response**2, axis=(0, 2)))
    np.testing.assert_allclose(snr.noise_rms, rms / 10.0, rtol=1e-12)
    np.testing.assert_allclose(np.std(snr.response - clean.response, axis=(0, 2)), rms / 10,
                               rtol=0.04)


def test_clipping_is_flagged_and_warned(rig_rotor):
    acq = Acquisition(fs=2560.0, record_length=1.0, n_averages=2)
    points = [TestPoint(20, "x"), TestPoint(5, "x")]
    clean = quiet(simulate_impact_test, rig_rotor, TestPoint(20, "x"), points, acquisition=acq)
    peak = np.abs(clean.response).max(axis=(0, 2))
    full = 0.5 * (peak[0] + peak[1])  # between the two channels' peaks
    with pytest.warns(ClippingWarning, match="full_scale"):
        test = quiet_except(ClippingWarning, simulate_impact_test, rig_rotor, TestPoint(20, "x"),
                            points, acquisition=acq, accelerometer=Accelerometer(full_scale=full))
    expected = peak > full
    assert expected.any() and not expected.all()
    np.testing.assert_array_equal(test.clipped, np.broadcast_to(expected, (2, 2)))
    assert np.abs(test.response).max() == pytest.approx(full, rel=1e-15)
    ok = ~expected
    np.testing.assert_array_equal(test.response[:, ok], clean.response[:, ok])


def test_double_hit_is_in_the_force_and_flagged(rig_rotor):
    hammer = Hammer.with_tip("plastic")
    tc = hammer.contact_duration
    acq = Acquisition(fs=20480.0, record_length=0.2, n_averages=3, anti_aliasing=False)
    with pytest.warns(DoubleHitWarning):
        test = quiet_except(DoubleHitWarning, simulate_impact_test, rig_rotor,
                            TestPoint(20, "y"), [TestPoint(20, "y")], hammer=hammer,
                            acquisition=acq, double_hit=(4 * tc, 0.5), double_hit_averages=[1],
                            added_damping_ratio=0.05)
    np.testing.assert_array_equal(test.double_hit, [False, True, False])
    second = test.time > acq.pretrigger + 2 * tc
    assert test.force[0, second].max() == 0.0
    assert test.force[1, second].max() == pytest.approx(0.5 * test.peak_force, rel=1e-2)
    np.testing.assert_array_equal(test.force[1, ~second], test.force[0, ~second])


def quiet_except(kind, fn, *args, **kwargs):
    """fn with every measurement warning but ``kind`` silenced."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", me.MeasurementWarning)
        warnings.simplefilter("always", kind)
        return fn(*args, **kwargs)


# --- bad input ------------------------------------------------------------------------------
def test_bad_input_names_the_argument(rig_rotor):
    hit = TestPoint(20, "x")
    with pytest.raises(ValueError, match=r"points\[1\]\.node=25: the point is off the shaft"):
        simulate_impact_test(rig_rotor, hit, [TestPoint(3, "x"), TestPoint(25, "x")])
    with pytest.raises(ValueError, match=r"hit: there is no bearing housing at node 20"):
        simulate_impact_test(rig_rotor, TestPoint(20, "x", housing=True), [hit])
    with pytest.raises(TypeError, match="points must be a list of TestPoint"):
        simulate_impact_test(rig_rotor, hit, hit)
    with pytest.raises(ValueError, match="points is empty"):
        simulate_impact_test(rig_rotor, hit, [])
    with pytest.raises(ValueError, match="direction='z'"):
        TestPoint(3, "z")
    # the sampling rate: too low for the band asked, or (without the filter) for the hammer
    with pytest.raises(ValueError, match=r"band_hz=2000 Hz .* fs=2560 Hz is too low"):
        Acquisition(fs=2560.0, band_hz=2000.0)
    with pytest.raises(ValueError, match=r"acquisition\.fs=2560 Hz is too low for the steel "
                                         r"tip .* alias"):
        simulate_impact_test(rig_rotor, hit, [hit], hammer=Hammer.with_tip("steel"),
                             acquisition=Acquisition(anti_aliasing=False))
    with pytest.raises(ValueError, match=r"acquisition\.pretrigger=1\.9999 s: the hit"):
        simulate_impact_test(rig_rotor, hit, [hit], acquisition=Acquisition(pretrigger=1.9999))
    with pytest.raises(ValueError, match="double_hit=.*its delay must lie in"):
        simulate_impact_test(rig_rotor, hit, [hit], double_hit=(1e-5, 0.5))
    with pytest.raises(ValueError, match="noise=.*and snr_db=.*not both"):
        Accelerometer(noise=0.1, snr_db=30.0)
    with pytest.raises(ValueError, match="added_damping_ratio=1"):
        simulate_impact_test(rig_rotor, hit, [hit], added_damping_ratio=1.0)
    with pytest.raises(ValueError, match="record_length=0.001 s"):
        Acquisition(record_length=1e-3)
    with pytest.raises(TypeError, match="seed must be an integer"):
        simulate_impact_test(rig_rotor, hit, [hit], seed=1.5)


def test_rotor_must_be_linear_and_supported():
    bearing = rl.BallBearingSupport(1, rl.bearing("6206"))
    shaft = rl.ShaftSection(0.3, 0.03, n_elements=2)
    with pytest.raises(ValueError, match="linearise_ball_bearings"):
        simulate_impact_test(rl.Rotor([shaft], [], [bearing]), TestPoint(0, "x"),
                             [TestPoint(0, "x")])
    with pytest.raises(ValueError, match="rigid-body mode"):
        simulate_impact_test(rl.Rotor([shaft]), TestPoint(0, "x"), [TestPoint(0, "x")])
    joint = rl.Rotor([shaft], [], [rl.Joint("spherical", 0), rl.Joint("spherical", 2)])
    with pytest.raises(ValueError, match=r"hit=node 0 x: that DOF is fixed by a joint"):
        simulate_impact_test(joint, TestPoint(0, "x"), [TestPoint(1, "x")])


def test_offset_is_refused_loudly_not_dropped(rig_rotor):
    acq = Acquisition(record_length=0.5, n_averages=1)
    with pytest.warns(TorsionIgnoredWarning, match=r"hit\.offset=0\.015 m.*torsional"):
        off = quiet_except(TorsionIgnoredWarning, simulate_impact_test, rig_rotor,
                           TestPoint(20, "x", offset=0.015), [TestPoint(20, "x")],
                           acquisition=acq)
    on = quiet(simulate_impact_test, rig_rotor, TestPoint(20, "x"), [TestPoint(20, "x")],
               acquisition=acq)
    np.testing.assert_array_equal(off.response, on.response)  # the lateral part is kept


def test_soft_tip_warns_when_the_band_asked_is_wider():
    rotor, _, _ = rig.thesis_rig("ball-bearing")
    with pytest.warns(HammerBandWarning, match="falls by 10 dB at"):
        quiet_except(HammerBandWarning, simulate_impact_test, rotor, TestPoint(20, "y"),
                     [TestPoint(20, "y")], hammer=Hammer.with_tip("rubber"),
                     acquisition=Acquisition(record_length=0.5, n_averages=1))


# --- what the result tells --------------------------------------------------------------------
def test_result_describes_the_test_and_its_model(rig_rotor):
    points = [TestPoint.at(rig_rotor, rig_rotor.node_positions[10], "y"),
              TestPoint(5, "y", housing=True)]
    acq = Acquisition(record_length=0.5, n_averages=2)
    test = quiet(simulate_impact_test, rig_rotor, TestPoint(20, "y"), points, acquisition=acq,
                 accelerometer=Accelerometer(mass=0.01))
    assert test.force.shape == (2, acq.n_samples)
    assert test.response.shape == (2, 2, acq.n_samples)
    np.testing.assert_allclose(test.time, np.arange(acq.n_samples) / acq.fs)
    assert test.point_dofs[0] == 4 * 10 + 1
    assert rig_rotor.assembled.labels[test.point_dofs[1]].endswith("u_y")
    assert rig_rotor.assembled.labels[test.point_dofs[1]].startswith("housing")
    assert "roving accelerometer" in test.description and "10 g" in test.description
    np.testing.assert_allclose(test.response_volts, test.response * (0.1 / 9.80665))
    # the model as tested: 10 g on both translations of the measured point, nothing else
    base, loaded = rig_rotor.assembled.M, test.model(1).assembled.M
    added = np.diag(loaded - base)
    housing = rig_rotor.assembled.housing_dofs[0]
    assert set(np.flatnonzero(added)) == set(housing.tolist())
    np.testing.assert_allclose(added[housing], 0.01)
    # no damping added: the model under test keeps the rotor's own C
    np.testing.assert_array_equal(model_under_test(rig_rotor).assembled.C,
                                  rig_rotor.assembled.C)


def test_added_modal_damping_gives_every_mode_that_ratio():
    # C_add = MΦ diag(2ζω) ΦᵀM on a rotor without damping of its own: each undamped mode
    # becomes a damped one of ratio ζ exactly (the modes stay uncoupled at rest), to rounding.
    rotor = rl.examples.friswell_two_disc(6, kyy=8e5)
    m = rl.modal(model_under_test(rotor, added_damping_ratio=0.02), 0.0)
    np.testing.assert_allclose(m.damping_ratios, 0.02, rtol=1e-9)
    np.testing.assert_allclose(m.natural_frequencies_hz, rl.modal(rotor, 0.0)
                               .natural_frequencies_hz, rtol=1e-9)


def test_undamped_rotor_rings_on_and_is_refused_only_on_a_harmonic():
    # Friswell's two-disc rotor has no damping: its records never decay (leakage of 100 %),
    # which is a valid if useless test; only a mode exactly on a harmonic of 1/T (where the
    # periodic response of the filtered record is unbounded) is refused, naming the record.
    rotor = rl.examples.friswell_two_disc(6)
    f1 = rl.modal(rotor, 0.0).frequencies_hz[0]
    hit = [TestPoint(2, "x")]
    with pytest.warns(LeakageWarning, match=r"100 %"):
        quiet_except(LeakageWarning, simulate_impact_test, rotor, hit[0], hit,
                     acquisition=Acquisition(fs=2560.0, record_length=0.5, n_averages=1))
    harmonic = Acquisition(fs=1024 * f1 / 3, record_length=3 / f1, n_averages=1)
    assert harmonic.n_samples == 1024
    with pytest.raises(ValueError, match=r"record_length=.* falls on a harmonic"):
        quiet(simulate_impact_test, rotor, hit[0], hit, acquisition=harmonic)


def test_repeated_tests_reuse_the_decomposition_and_agree(rig_rotor):
    # the cache of eigen-solutions is keyed by everything the model depends on: the same
    # test twice gives the same records bit for bit, another damping other records
    acq = Acquisition(record_length=0.5, n_averages=1)
    args = (rig_rotor, TestPoint(20, "x"), [TestPoint(10, "x")])
    acc = Accelerometer(mass=0.005)
    first = quiet(simulate_impact_test, *args, acquisition=acq, accelerometer=acc)
    again = quiet(simulate_impact_test, *args, acquisition=acq, accelerometer=acc)
    other = quiet(simulate_impact_test, *args, acquisition=acq, accelerometer=acc,
                  added_damping_ratio=0.01)
    np.testing.assert_array_equal(first.response, again.response)
    assert np.abs(first.response - other.response).max() > 1e-3 * np.abs(first.response).max()
