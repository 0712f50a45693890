"""runup_analysis against a synthetic run-up whose orders and amplitudes are known by
construction (a linear ramp of the shaft from 0 to 20 Hz in 10 s, sampled at 2 kHz), the
overlays against their definitions, and bad input; plus one short simulated run-up of the
thesis rig through the same function."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

import rotorlab as rl
from rotorlab.rig import thesis_rig
from rotorlab.signal import RunupAnalysis, runup_analysis

FS = 2000.0  # Hz: order 20 at 20 Hz is 400 Hz ≪ fs/2
DURATION = 10.0  # s
RAMP = 2.0  # Hz/s: f_r(t) = RAMP·t, 0 → 20 Hz (1200 rpm)
T = np.arange(int(FS * DURATION) + 1) / FS
THETA = 2 * math.pi * 0.5 * RAMP * T**2  # rad
SPEED = 2 * math.pi * RAMP * T  # rad/s
B = rl.bearing("6206")
BPFO = rl.bearing_frequencies(B, 1.0).orders.bpfo  # 3.545 (kinematic; thesis: 3.55)
A1, A_BPFO = 0.5, 0.2  # m/s², the amplitudes put in


def record(**extra):
    """Housing B vertical carries A1·sin θ + A_BPFO·sin(BPFO·θ); housing A horizontal a 2×
    line of 1 m/s² (to show which channel was read); the others are zero."""
    acc = np.zeros((2, 2, T.size))
    acc[1, 1] = A1 * np.sin(THETA) + A_BPFO * np.sin(BPFO * THETA)
    acc[0, 0] = np.sin(2 * THETA)
    return SimpleNamespace(housing_acceleration=acc, shaft_angle=THETA, speed=SPEED, fs=FS,
                           **extra)


@pytest.fixture(scope="module")
def linear_campbell():
    rotor, _, _ = thesis_rig("improved")
    return rl.campbell(rotor, np.linspace(0.0, rl.rpm(1200), 13), n_modes=6)


@pytest.fixture(scope="module")
def result(linear_campbell):
    return runup_analysis(record(), bearing=B, label="synthetic",
                          natural_frequencies=linear_campbell)


def test_record_holds_the_chosen_channel_and_its_analyses(result):
    assert isinstance(result, RunupAnalysis)
    assert result.sensor == ("B", "vertical") and result.sensor_text == "housing B, vertical"
    np.testing.assert_array_equal(result.signal, record().housing_acceleration[1, 1])
    assert result.rpm_range == pytest.approx((0.0, 1200.0))
    assert set(result.cuts) == {"1×", "2×", "BPFO"}
    assert result.bpfo_order == pytest.approx(BPFO)
    # the STFT covers 0 … 400 Hz at fs/nperseg = 2000/2048 Hz, the order map orders 0 … 20
    assert result.stft.frequencies_hz[-1] <= 400.0 < result.stft.frequencies_hz[-1] + 1.0
    assert result.order_map.max_order == 20.0
    # order analysis above 100 rpm only (thesis §5.3): no block slower than that
    assert result.order_map.rpm.min() > 100.0


def test_order_cuts_return_the_amplitudes_put_in(result):
    # blocks of 8 revolutions, flat-top window: order 1 falls on a bin (filters' ripple
    # 1e-4); BPFO 3.545 lies 0.36 bin off (bins of 1/8 order), where the flat-top window
    # reads within ~1e-3 (order_tracking docs). 5e-3 leaves room for both.
    one, bpfo, two = result.cuts["1×"], result.cuts["BPFO"], result.cuts["2×"]
    np.testing.assert_allclose(one.amplitude, A1, rtol=5e-3)
    np.testing.assert_allclose(bpfo.amplitude, A_BPFO, rtol=5e-3)
    # nothing at 2× on this channel: only the flat-top sidelobes of the others (< 1e-3 A1)
    assert np.all(two.amplitude < 1e-3 * A1)
    # the order spectrum of the whole record is as sharp
    s = result.order_spectrum
    assert s.amplitude[np.argmin(np.abs(s.orders - 1.0))] == pytest.approx(A1, rel=5e-3)


def test_fixed_rate_spectrum_is_smeared_by_the_sweep(result):
    # stationary phase (as tests/test_order_tracking.py): a line sweeping at k·RAMP Hz/s
    # under a Hann window over the analysed span T' reads 2·A·w(t_f)/(T'·√(k·RAMP)) at the
    # frequency passed at time t_f; the span starts at 100 rpm (t = 0.833 s), so at
    # mid-span w = 1. Corrections are of relative order 1/(RAMP·T'²) < 1 %: 2 % tolerance.
    t_start = (100.0 / 60.0) / RAMP
    span = DURATION - t_start
    f = result.fixed_spectrum
    mid = 0.5 * (t_start + DURATION) * RAMP  # Hz, 1× at mid-span
    near = np.abs(f.frequencies_hz - mid) < 0.5
    assert f.amplitude[near].max() == pytest.approx(2 * A1 / (span * math.sqrt(RAMP)), rel=2e-2)
    assert f.amplitude.max() < 0.25 * A1  # four times below what order tracking reads


def test_overlays_follow_their_definitions(result, linear_campbell):
    names = [ln.name for ln in result.order_lines]
    assert names[:2] == ["1×", "2×"] and names[2].startswith("BPFO 3.5")
    for ln in result.order_lines:  # f = order·Ω/2π at the segments' speeds
        np.testing.assert_allclose(ln.frequency_hz, ln.order * result.stft.speeds / (2 * math.pi))
    nf = result.natural_frequencies
    # branches below the 400 Hz top of the diagram, unchanged from the linear model
    keep = linear_campbell.frequencies_hz.min(axis=0) <= 400.0
    np.testing.assert_array_equal(nf.frequencies_hz, linear_campbell.frequencies_hz[:, keep])
    assert nf.rpm[-1] == pytest.approx(1200.0)
    none = runup_analysis(record(), bearing=B)
    assert none.natural_frequencies is None


def test_sensor_selects_the_channel():
    r = runup_analysis(record(), bearing=B, sensor=("housing A", "horizontal"))
    assert r.sensor == ("A", "horizontal")
    # the 2× line of 1 m/s² is on that channel
    np.testing.assert_allclose(r.cuts["2×"].amplitude, 1.0, rtol=5e-3)
    assert np.all(r.cuts["1×"].amplitude < 1e-3)


@pytest.mark.parametrize("kwargs, match", [
    (dict(sensor=("C", "vertical")), "sensor housing='C'.*A, B"),
    (dict(sensor=("B", "up")), "sensor direction='up'"),
    (dict(nperseg=10**7), "nperseg=10000000"),
    (dict(max_order=3.0), "max_order=3.*BPFO order 3.5"),
    (dict(max_order=40.0), "max_order=40"),  # above the angular Nyquist 64/2
    (dict(max_frequency=2000.0), "max_frequency=2000"),
    (dict(min_speed=200.0), "min_speed=200"),  # faster than the 125.7 rad/s top speed
    (dict(min_speed=0.0), "min_speed=0"),
])
def test_bad_input_raises_value_error_naming_the_argument(kwargs, match):
    with pytest.raises(ValueError, match=match):
        runup_analysis(record(), bearing=B, **kwargs)


def test_bad_types_raise_type_error():
    with pytest.raises(TypeError, match="sim must be a RotorSimulation.*housing_acceleration"):
        runup_analysis(SimpleNamespace(shaft_angle=THETA, speed=SPEED, fs=FS), bearing=B)
    with pytest.raises(TypeError, match="bearing must be a BallBearing"):
        runup_analysis(record(), bearing="6206")
    with pytest.raises(TypeError, match="natural_frequencies must be a CampbellResult"):
        runup_analysis(record(), bearing=B, natural_frequencies=[30.0])
    with pytest.raises(TypeError, match="sensor must be a"):
        runup_analysis(record(), bearing=B, sensor="B")
    silent = record()
    silent.housing_acceleration[:] = 0.0
    with pytest.raises(ValueError, match="all zeros.*housing="):
        runup_analysis(silent, bearing=B)


def test_a_simulated_run_up_of_the_thesis_rig_goes_through():
    # 2 s from 0 to 600 rpm at 2.5 kHz (a fraction of a second to simulate): the housing
    # accelerometers of the real simulation, read the way the app reads them
    from rotorlab.rig import rig_unbalance, thesis_rig_for_simulation
    from rotorlab.sim import runup, simulate_rotor

    rotor, nodes = thesis_rig_for_simulation()
    sim = simulate_rotor(rotor, runup(0.0, rl.rpm(600), 2.0), fs=2500.0,
                         unbalance=[rig_unbalance(0.030, nodes)])
    r = runup_analysis(sim, bearing=B, nperseg=512, revs_per_block=4)
    np.testing.assert_array_equal(r.signal, sim.housing_acceleration[1, 1])
    assert r.rpm_range == pytest.approx((0.0, 600.0))
    assert np.all(np.isfinite(r.stft.amplitude)) and r.order_map.amplitude.shape[-1] >= 3
    assert np.all(r.cuts["1×"].amplitude > 0.0)
