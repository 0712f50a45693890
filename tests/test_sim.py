"""Nonlinear bearing simulation: kernel against its naive twin, quasi-static and energy
limits, step convergence, spectral content of healthy and damaged bearings, bad input."""

import warnings

import numba
import numpy as np
import pytest

import rotorlab as rl
from rotorlab import Housing
from rotorlab.sim import Spall, Waviness, _bearing_kernel, _integrate, runup, simulate_bearing
from rotorlab.sim.pack import pack_bearing, pack_housing, pack_journal, pack_motion, pack_profile

from . import naive

B = rl.bearing("6206")


def naive_model(bearing, *, load=(0.0, -500.0), me=0.0, phase=0.0, m=1.0, c=0.0, k=0.0,
                c_contact=200.0, spalls=(), waviness=(), housing=None, tp=(0.0,), wp=(125.0,),
                slip=0.0):
    return dict(
        balls=naive.ball_model(bearing, c_contact=c_contact, slip=slip, spalls=spalls,
                               waviness=waviness),
        m=m, c=c, k=k, Fx=load[0], Fy=load[1], me=me, unbalance_phase=phase, housing=housing,
        tp=list(tp), wp=list(wp))


def test_kernel_matches_naive_twin():
    # everything switched on: run-up, unbalance, housing, three spall kinds, waviness
    spalls = [Spall("outer", 1.5e-3, 20e-6, angle=-1.7), Spall("inner", 1e-3, 10e-6, angle=0.3),
              Spall("ball", 0.8e-3, 10e-6, angle=1.0)]
    wav = [Waviness("outer", (3, 9), (0.2e-6, 0.1e-6), (0.1, 0.7))]
    housing = Housing(3.0, 2e8, 1e8, 300.0, 200.0)
    profile = runup(50.0, 150.0, 0.01)
    sim = simulate_bearing(B, profile, 400.0, 0.004, 20000.0, defects=spalls, waviness=wav,
                           unbalance=1e-4, unbalance_phase=0.4, housing=housing,
                           journal_damping=5.0, journal_stiffness=1e5, slip=0.02,
                           method="rk4", substeps=3)
    model = naive_model(B, load=(0.0, -400.0), me=1e-4, phase=0.4, c=5.0, k=1e5,
                        spalls=spalls, waviness=wav, housing=(3.0, 2e8, 1e8, 300.0, 200.0),
                        tp=profile.times, wp=profile.speeds, slip=0.02)
    start = np.concatenate([sim.displacement[:, 0], sim.velocity[:, 0],
                            sim.housing_displacement[:, 0], [0.0, 0.0], [0.0]])
    ref = naive.rk4(naive.derivative, start, sim.time, 3, model)
    # 1e-12 of the motion's scale: both sum the same terms in a different order
    scale = np.abs(ref[:2]).max()
    np.testing.assert_allclose(sim.displacement, ref[:2], rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(sim.housing_displacement, ref[4:6], rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(sim.shaft_angle, ref[8], rtol=1e-13)
    # ball forces at the last sample from the naive right-hand side
    _, forces = naive.derivative(sim.time[-1], ref[:, -1], model)
    np.testing.assert_allclose(sim.ball_forces[:, -1], forces, rtol=1e-9, atol=1e-9)


def test_adaptive_right_hand_side_matches_naive_twin():
    # the right-hand side dopri5 integrates (its shaft angle is the state's own, which
    # the twin takes from the profile: set it so) with everything switched on, at states
    # scattered around the loaded equilibrium
    spalls = [Spall("outer", 1.5e-3, 20e-6, angle=-1.7), Spall("inner", 1e-3, 10e-6, angle=0.3),
              Spall("ball", 0.8e-3, 10e-6, angle=1.0)]
    wav = [Waviness("outer", (3, 9), (0.2e-6, 0.1e-6), (0.1, 0.7))]
    housing = Housing(3.0, 2e8, 1e8, 300.0, 200.0)
    profile = runup(50.0, 150.0, 0.01)
    journal = pack_journal(mass=1.0, damping=5.0, stiffness=1e5, load=(0.0, -400.0),
                           unbalance=1e-4, unbalance_phase=0.4)
    bearing = pack_bearing(B, contact_damping=200.0, slip=0.02, cage_angle=0.0,
                           housing=pack_housing(housing))
    model = naive_model(B, load=(0.0, -400.0), me=1e-4, phase=0.4, c=5.0, k=1e5,
                        spalls=spalls, waviness=wav, housing=(3.0, 2e8, 1e8, 300.0, 200.0),
                        tp=profile.times, wp=profile.speeds, slip=0.02)
    rng = np.random.default_rng(11)
    ds, q = np.empty(9), np.empty(B.n_balls)
    loaded = 0
    for t in rng.uniform(0.0, 0.02, 20):
        state = np.r_[rng.normal(0.0, 1e-5, 2) + [0.0, -2.5e-5], rng.normal(0.0, 1e-2, 2),
                      rng.normal(0.0, 2e-6, 2), rng.normal(0.0, 1e-3, 2),
                      naive.shaft_angle(t, profile.times, profile.speeds)]
        _bearing_kernel.rhs(t, state, journal, bearing, pack_profile(B, spalls, wav),
                 pack_motion(profile), ds, q)
        ref, forces = naive.derivative(t, state, model)
        np.testing.assert_allclose(ds, ref, rtol=1e-12, atol=1e-12 * np.abs(ref).max())
        np.testing.assert_allclose(q, forces, rtol=1e-12, atol=1e-9)
        loaded += np.count_nonzero(q)
    assert loaded > 20  # the balls do push


def test_dormand_prince_tableau_meets_its_order_conditions():
    # Hairer, Nørsett & Wanner, Table 5.2: each stage's time is its row sum, the 5th-order
    # weights integrate t⁰ … t⁴ exactly (Σ b c^k = 1/(k+1)), the embedded 4th-order ones
    # t⁰ … t³, and the last stage is the 5th-order solution (first same as last)
    a, c = _integrate.DOPRI_A, _integrate.DOPRI_C
    np.testing.assert_allclose(a.sum(axis=1), c, atol=1e-15)
    for b, order in ((_integrate.DOPRI_B5, 5), (_integrate.DOPRI_B4, 4)):
        for k in range(order):
            assert np.sum(b * c**k) == pytest.approx(1.0 / (k + 1), abs=1e-14), (order, k)
    np.testing.assert_array_equal(a[6], _integrate.DOPRI_B5[:6])


def test_packed_structures_have_one_numba_type_whatever_the_input_types():
    # numba types a structure's fields by their values: an int where a float belongs would
    # compile every kernel again (and fill the cache) instead of failing
    def packed(number):
        return (pack_journal(mass=number(1), damping=number(0), stiffness=number(0),
                             load=(number(0), number(-500)), unbalance=number(0),
                             unbalance_phase=number(0)),
                pack_bearing(B, contact_damping=number(200), slip=number(0),
                             cage_angle=number(0),
                             housing=pack_housing(Housing(number(3), number(2e8)),
                                                  (number(0), number(-30)))),
                pack_bearing(B, contact_damping=200.0, slip=0.0, cage_angle=0.0,
                             housing=pack_housing(None)),
                pack_profile(B, [Spall("outer", 1e-3, 1e-5, angle=number(0))],
                             [Waviness("inner", (number(3),), (1e-7,))]),
                pack_profile(B))

    as_int, as_float = packed(int), packed(float)
    assert [numba.typeof(p) for p in as_int] == [numba.typeof(p) for p in as_float]
    for p in as_float:
        for name, value in zip(p._fields, p, strict=True):
            assert isinstance(value, float | bool | np.ndarray | tuple), (name, value)
            if isinstance(value, np.ndarray):
                assert value.flags.c_contiguous and value.dtype in (np.float64, np.int64), name


def test_quasi_static_limit_equals_static_load_distribution():
    # very slow rotation with damping: the journal follows the static equilibrium of the
    # current cage angle (1e-9 m on a 31 µm displacement)
    sim = simulate_bearing(B, 0.05, 600.0, 0.5, 200.0, journal_damping=2e4)
    for i in (50, 100):
        ld = rl.load_distribution(B, 600.0, cage_angle=sim.cage_angle[i])
        np.testing.assert_allclose(sim.displacement[:, i], ld.displacement[:2], atol=1e-9)


def test_energy_is_conserved_without_damping():
    # at rest (the balls do not move), no damping, a constant load: a journal kicked from its
    # equilibrium bounces on the balls. Kinetic + Hertz (2/5 K δ^2.5 per ball) − F·u is
    # conserved; dopri5 at rtol 1e-11 keeps it to 1e-8 of the energy exchanged
    b = rl.bearing("6206", clearance=10e-6)
    k = rl.ball_stiffness(b)
    load = 800.0
    sim = simulate_bearing(b, 0.0, load, 0.01, 1e5, contact_damping=0.0, method="dopri5",
                           rtol=1e-11, atol=1e-17, cage_angle=0.1, initial_velocity=(0.01, 0.02))
    psi = sim.cage_angle[:, None] + 2 * np.pi * np.arange(b.n_balls)[None, :] / b.n_balls
    delta = (sim.displacement[0][:, None] * np.cos(psi)
             + sim.displacement[1][:, None] * np.sin(psi)) - b.clearance / 2
    hertz = 0.4 * k * np.sum(np.clip(delta, 0, None) ** 2.5, axis=1)
    energy = 0.5 * np.sum(sim.velocity**2, axis=0) + hertz + load * sim.displacement[1]
    kinetic0 = 0.5 * (0.01**2 + 0.02**2)
    assert np.ptp(energy) < 1e-8 * kinetic0
    assert np.ptp(hertz) > 0.5 * kinetic0  # the journal really did bounce


def test_rk4_converges_to_dopri5_as_the_step_shrinks():
    # The right-hand side has kinks (a contact switching on as δ^1.5, the spall edges, the
    # no-tension clip), so RK4 does not show a clean h⁴ rate: its error depends on where the
    # kinks fall within a step. Measured against dopri5 at rtol 1e-12 (self-consistent to
    # 6e-14 m): 1.6e-8, 5.4e-9, 4.3e-9, 1.6e-9, 1.1e-10 m for 1, 2, 4, 8, 16 substeps on a
    # 40 µm motion. Required: 16 substeps at least 20× better than 1, and 1 substep (the
    # default at these settings) within 1e-3 of the motion.
    kw = dict(defects=[Spall("outer", 1.5e-3, 15e-6)], unbalance=2e-4)
    ref = simulate_bearing(B, 125.0, 300.0, 0.02, 20000.0, method="dopri5", rtol=1e-12,
                           atol=1e-17, **kw)
    scale = np.abs(ref.displacement).max()
    err = {n: np.abs(simulate_bearing(B, 125.0, 300.0, 0.02, 20000.0, substeps=n, **kw)
                     .displacement - ref.displacement).max() for n in (1, 16)}
    assert err[16] < err[1] / 20
    assert err[1] < 1e-3 * scale


def _peak_hz(x, fs, lo, hi):
    spec = np.abs(np.fft.rfft((x - x.mean()) * np.hanning(x.size)))
    f = np.fft.rfftfreq(x.size, 1 / fs)
    band = (f >= lo) & (f <= hi)
    return f[band][np.argmax(spec[band])]


def test_healthy_bearing_vibrates_at_the_ball_pass_frequency():
    sim = simulate_bearing(B, rl.rpm(1200), 500.0, 1.0, 10000.0)
    bpf = sim.frequencies.varying_compliance_hz
    assert bpf == pytest.approx(70.90, abs=0.01)  # thesis §4.1.2: BPF ≈ 71 Hz
    y = sim.displacement[1]
    # the vertical motion repeats at Z·f_cage: its strongest line is the BPF (1 Hz bins)
    assert _peak_hz(y, sim.fs, 10, 400) == pytest.approx(bpf, abs=1.0)
    assert _peak_hz(y, sim.fs, 1.5 * bpf, 2.5 * bpf) == pytest.approx(2 * bpf, abs=1.0)


def _envelope_peak(x, fs, band, lo, hi):
    from scipy import signal

    sos = signal.butter(4, band, btype="bandpass", fs=fs, output="sos")
    env = np.abs(signal.hilbert(signal.sosfiltfilt(sos, x)))
    return _peak_hz(env, fs, lo, hi)


@pytest.mark.parametrize("place", ["outer", "inner", "ball"])
def test_defect_lines_fall_on_the_kinematic_frequencies(place):
    # The strongest envelope line near the defect frequency belongs to its family
    # f₀ + j·f_m, |j| ≤ 1: f₀ = BPFO, BPFI or 2×BSF, f_m the modulation by the load zone
    # (none, f_r, FTF). With the clearance of the 6206 only 2–3 balls carry load, the
    # modulation is pulse-like and a sideband can outgrow the carrier.
    angle = -0.5 * np.pi if place != "ball" else 0.0
    spall = Spall(place, 1.2e-3, 20e-6, angle=angle)
    sim = simulate_bearing(B, rl.rpm(1200), 500.0, 2.0, 20000.0, defects=[spall])
    f = sim.frequencies
    lines = rl.defect_lines(f, place, n_harmonics=1, n_sidebands=1)
    f0, fm = lines.fundamental_hz, lines.modulation_hz
    lo, hi = (0.6 * f0, 1.4 * f0) if fm == 0 else (f0 - 1.5 * fm, f0 + 1.5 * fm)
    got = _envelope_peak(sim.acceleration[1], sim.fs, (2000, 8000), lo, hi)
    assert np.min(np.abs(lines.frequency_hz - got)) < 1.0  # 0.5 Hz bins, ±2 bins


def test_inner_race_defect_has_shaft_speed_sidebands():
    sim = simulate_bearing(B, rl.rpm(1200), 500.0, 2.0, 20000.0,
                           defects=[Spall("inner", 1.2e-3, 20e-6, angle=0.0)])
    f = sim.frequencies
    from scipy import signal

    sos = signal.butter(4, (2000, 8000), btype="bandpass", fs=sim.fs, output="sos")
    env = np.abs(signal.hilbert(signal.sosfiltfilt(sos, sim.acceleration[1])))
    spec = np.abs(np.fft.rfft((env - env.mean()) * np.hanning(env.size)))
    freq = np.fft.rfftfreq(env.size, 1 / sim.fs)

    def level(x):
        return spec[np.argmin(np.abs(freq - x))]

    floor = np.median(spec[(freq > 50) & (freq < 300)])
    # the defect passes through the load zone once per shaft turn: BPFI ± f_r stand out
    assert level(f.bpfi - f.inner_hz) > 5 * floor and level(f.bpfi + f.inner_hz) > 5 * floor


def test_slip_moves_the_defect_lines_and_the_markers_follow():
    # 4 % slip: BPFO falls from 70.90 to 68.07 Hz (0.96 × Z·f_c for a fixed outer ring). The
    # envelope line of an outer spall sits on the slipping BPFO that sim.frequencies reports
    # (0.5 Hz bins: within 2 bins), 2.8 Hz away from the no-slip one
    sim = simulate_bearing(B, rl.rpm(1200), 500.0, 2.0, 20000.0, slip=0.04,
                           defects=[Spall("outer", 1.5e-3, 20e-6)])
    pure = rl.bearing_frequencies(B, rl.rpm(1200))
    assert sim.frequencies.bpfo == pytest.approx(0.96 * pure.bpfo, rel=1e-12)
    got = _envelope_peak(sim.acceleration[1], sim.fs, (2000, 8000), 50.0, 100.0)
    assert got == pytest.approx(sim.frequencies.bpfo, abs=1.0)
    assert abs(got - pure.bpfo) > 2.0


def test_oversample_is_a_finer_run_through_the_anti_aliasing_filter():
    from rotorlab.signal import spectrum

    spall = [Spall("outer", 1.5e-3, 20e-6)]
    fs = 5000.0
    over = simulate_bearing(B, rl.rpm(1200), 500.0, 1.0, fs, defects=spall, oversample=8)
    fine = simulate_bearing(B, rl.rpm(1200), 500.0, 1.0, 8 * fs, defects=spall)
    point = simulate_bearing(B, rl.rpm(1200), 500.0, 1.0, fs, defects=spall)
    assert over.fs == fs and over.time.size == point.time.size
    # exactly the fine run decimated (same steps: both integrate at 40 kHz); the decimator
    # itself is scipy's filtfilt (tested in test_defect_app)
    np.testing.assert_allclose(over.acceleration,
                               rl.signal.anti_alias_decimate(fine.acceleration, 8),
                               rtol=0, atol=1e-12 * np.abs(fine.acceleration).max())
    np.testing.assert_array_equal(over.ball_forces, fine.ball_forces[:, ::8])
    np.testing.assert_array_equal(over.shaft_angle, fine.shaft_angle[::8])

    def band(sim, lo, hi):
        s = spectrum(sim.acceleration[1], sim.fs)
        keep = (s.frequencies_hz >= lo) & (s.frequencies_hz < hi)
        return np.sqrt(np.sum(s.amplitude[keep] ** 2))

    # above the filter (0.85–1 × fs/2) the strikes' folded content is gone (measured 50 dB
    # down), below 0.6 × fs/2 the filtered signal is the fine one's (measured 0.3 %; 1 %)
    assert band(over, 2125, 2500) < 1e-2 * band(point, 2125, 2500)
    assert band(over, 100, 1500) == pytest.approx(band(fine, 100, 1500), rel=1e-2)
    with pytest.raises(ValueError, match="oversample=0"):
        simulate_bearing(B, 100.0, 100.0, 0.01, 1e4, oversample=0)
    with pytest.raises(TypeError, match="oversample must be an integer"):
        simulate_bearing(B, 100.0, 100.0, 0.01, 1e4, oversample=1.5)


def test_bad_input():
    with pytest.raises(ValueError, match="wider than the outer race"):
        simulate_bearing(B, 100.0, 100.0, 0.01, 1e4, defects=[Spall("outer", 0.2, 1e-6)])
    with pytest.raises(ValueError, match="depth=-1e-06 m"):
        Spall("outer", 1e-3, -1e-6)
    with pytest.raises(ValueError, match="below twice max_frequency"):
        simulate_bearing(B, 100.0, 100.0, 0.01, 1e4, max_frequency=6000.0)
    with pytest.raises(ValueError, match="too short for a resolution"):
        simulate_bearing(B, 100.0, 100.0, 0.01, 1e4, resolution=1.0)
    with pytest.raises(ValueError, match="cannot meet"):
        simulate_bearing(B, 100.0, 100.0, 0.001, 1e4, method="dopri5", rtol=1e-16, atol=1e-30)
    with pytest.raises(ValueError, match="non-monotonic"):
        rl.sim.SpeedProfile(np.array([0.0, 1.0, 0.5]), np.array([0.0, 1.0, 2.0]))
    with pytest.raises(ValueError, match="speed=-1"):
        simulate_bearing(B, -1.0, 100.0, 0.01, 1e4)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        sim = simulate_bearing(B, 100.0, 0.0, 0.01, 1e4)
    assert any("no ball touches" in str(w.message) for w in caught)
    assert np.all(sim.ball_forces == 0.0) and np.all(np.isfinite(sim.displacement))

