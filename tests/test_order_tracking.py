"""Order tracking and the STFT Campbell diagram against signals whose orders, amplitudes and
instantaneous frequencies are known by construction: a linear run-up of the shaft from 5 to
20 Hz in 10 s sampled at 5 kHz (thesis §3.2.2: the fixed-rate spectrum smears, the order
spectrum does not; §5.3: order and Campbell diagrams of a run-up from a tachometer)."""

import math

import numpy as np
import pytest

from rotorlab import signal as rs
from rotorlab.signal.spectrum import window_array

FS = 5_000.0  # Hz
DURATION = 10.0  # s
F0, RAMP = 5.0, 1.5  # shaft frequency f_r(t) = F0 + RAMP·t, Hz and Hz/s: 5 → 20 Hz
T = np.arange(int(FS * DURATION)) / FS
THETA = 2 * math.pi * (F0 * T + 0.5 * RAMP * T**2)  # shaft angle, rad: 125 revolutions
SPEED = 2 * math.pi * (F0 + RAMP * T)  # rad/s
SPR = 64  # samples per revolution
MAX_ORDER = 10.0  # 10 × 20 Hz = 200 Hz ≪ fs/2


def run_up(amplitudes=((1.0, 1.0), (3.5, 0.3))):
    """Σ A·sin(k·θ(t)) over (order k, amplitude A)."""
    return sum(a * np.sin(k * THETA) for k, a in amplitudes)


def time_at_angle(theta):
    """Inverse of THETA: t(θ) = (√(F0² + 2·RAMP·θ/2π) − F0)/RAMP, s."""
    return (np.sqrt(F0**2 + RAMP * np.asarray(theta) / math.pi) - F0) / RAMP


def peak(spec, order):
    """Amplitude at the order bin nearest ``order``."""
    return spec.amplitude[..., int(np.argmin(np.abs(spec.orders - order)))]


# ------------------------------------------------------------------ resampling


def test_resampled_signal_is_the_pure_angle_domain_signal():
    # resampled at 2π/64, sin(θ) + 0.3 sin(3.5θ) must be exactly that function of the grid
    # angle. Error budget: FIR passband ripple 1e-4 (80 dB Kaiser design) and cubic
    # interpolation ~3e-5 (content at ≤ 0.05 fs); 1e-3 leaves room for the end transients.
    a = rs.resample_angle(run_up(), FS, THETA, samples_per_rev=SPR, max_order=MAX_ORDER)
    assert np.allclose(np.diff(a.angle), 2 * math.pi / SPR, rtol=1e-12)
    # the grid sits on multiples of 2π/64 and covers the 125 revolutions less the filters'
    # half-lengths at both ends (12.6 ms of the time filter ≈ 0.06 rev at 5 Hz, plus a few
    # angle samples of the order filter): under one revolution in all
    assert a.angle[0] / (2 * math.pi / SPR) == pytest.approx(round(a.angle[0] * SPR
                                                                   / (2 * math.pi)))
    assert 124 < a.revolutions < 125 and 0 < a.angle[0] < 2 * math.pi
    exact = np.sin(a.angle) + 0.3 * np.sin(3.5 * a.angle)
    assert np.abs(a.x - exact).max() < 1e-3
    # the times and speeds of the angle samples follow the known run-up (cubic spline of
    # an exactly quadratic θ(t): rounding-level agreement away from the spline's ends)
    assert np.allclose(a.time, time_at_angle(a.angle), atol=1e-9)
    assert np.allclose(a.speed, 2 * math.pi * (F0 + RAMP * a.time), rtol=1e-6)


def test_anti_alias_filter_removes_orders_that_would_fold():
    # a 1 kHz resonance-like tone: at 5 Hz shaft speed it is order 200, far above the
    # angular Nyquist 32; without the anti-alias low-pass it would fold onto low orders.
    # Everything above max_order is stopped by ≥ 80 dB, so the order spectrum below
    # max_order must show order 1 and nothing else above the 1e-3 flat-top leakage floor.
    x = np.sin(THETA) + np.sin(2 * math.pi * 1000.0 * T)
    s = rs.order_spectrum(x, FS, THETA, samples_per_rev=SPR, max_order=MAX_ORDER)
    assert peak(s, 1.0) == pytest.approx(1.0, abs=1e-3)
    away = np.abs(s.orders - 1.0) > 0.1
    assert s.amplitude[away].max() < 1e-3


# ------------------------------------------------------------------ order spectrum


def test_order_spectrum_recovers_orders_and_amplitudes_fixed_rate_spectrum_smears():
    x = run_up()
    s = rs.order_spectrum(x, FS, THETA, samples_per_rev=SPR, max_order=MAX_ORDER)
    # 124 whole revolutions once the filters' ends are dropped: resolution 1/124 order
    assert s.n_revolutions == 124 and s.resolution == pytest.approx(1 / 124)
    assert s.rpm_range == pytest.approx((300.0, 1200.0), rel=1e-2)
    # orders 1 and 3.5 fall on bins (124, 434); the budget 2e-3 is the flat-top window's
    # ~1e-3 scalloping loss should they not (see the next test), the filters' 1e-4 ripple;
    # measured 4.4e-5 and 1.6e-4 relative
    assert peak(s, 1.0) == pytest.approx(1.0, rel=2e-3)
    assert peak(s, 3.5) == pytest.approx(0.3, rel=2e-3)
    # the fixed-rate spectrum of the same record is smeared: by stationary phase, a line
    # sweeping at RAMP Hz/s under a Hann window over DURATION reads 2·w(t_f)/(DURATION·√RAMP)
    # at the frequency f it passes at time t_f, i.e. 2/(10·√1.5) = 0.163 at mid-record
    # (12.5 Hz). Corrections are of relative order 1/(RAMP·DURATION²) < 1 %; measured 5e-5.
    fixed = rs.spectrum(x, FS)
    smeared = 2.0 / (DURATION * math.sqrt(RAMP))
    assert fixed.amplitude.max() == pytest.approx(smeared, rel=1e-2)
    assert fixed.frequencies_hz[np.argmax(fixed.amplitude)] == pytest.approx(12.5, abs=0.2)
    assert fixed.amplitude.max() < 0.2 * peak(s, 1.0)  # six times below the true amplitude
    # the 3.5× line sweeps 3.5 times faster: 0.3·2/(10·√5.25) = 0.026 at 43.75 Hz
    band = np.abs(fixed.frequencies_hz - 43.75) < 1.0
    assert fixed.amplitude[band].max() == pytest.approx(0.6 / (DURATION * math.sqrt(5.25)),
                                                        rel=2e-2)


def test_order_spectrum_of_channels_is_per_channel_and_reads_orders_between_bins():
    # order 2.1 lies 0.4 bin off (2.1 × 124 = 260.4): the flat-top window still reads its
    # amplitude within its ~1e-3 scalloping loss (measured 2e-4); Hann loses 10 %
    x = np.stack([run_up(), run_up(((2.1, 0.5),))])
    s = rs.order_spectrum(x, FS, THETA, samples_per_rev=SPR, max_order=MAX_ORDER)
    assert s.amplitude.shape == (2, s.orders.size)
    assert peak(s, 1.0) == pytest.approx([1.0, 0.0], abs=2e-3)
    assert peak(s, 2.1) == pytest.approx([0.0, 0.5], abs=2e-3)
    hann = rs.order_spectrum(x[1], FS, THETA, samples_per_rev=SPR, max_order=MAX_ORDER,
                             window="hann")
    assert peak(hann, 2.1) < 0.95 * 0.5


# ------------------------------------------------------------------ tachometer


def pulse_times(pulses_per_rev=1):
    """When the shaft passes 2πk/pulses_per_rev: exact, from the inverse of THETA."""
    k = np.arange(int(125 * pulses_per_rev) + 1)
    tk = time_at_angle(2 * math.pi * k / pulses_per_rev)
    return tk[tk <= T[-1]]


def test_tacho_angle_cubic_is_exact_for_a_linear_ramp_linear_errs_by_the_bound():
    tk = pulse_times()
    inside = T <= tk[-1]
    # a linear speed ramp makes θ(t) quadratic: the not-a-knot cubic spline through the
    # pulses reproduces it to rounding (1e-12 rad over 785 rad, measured 5e-13)
    cubic = rs.tacho_to_angle(tk, 1, T[inside])
    assert np.abs(cubic - THETA[inside]).max() < 1e-9
    # straight lines between pulses err by α·Δt²/8 at mid-interval (α = 2π·RAMP rad/s²),
    # the largest for the longest (first) interval, 0.2 s: 0.0445 rad
    linear = rs.tacho_to_angle(tk, 1, T[inside], method="linear")
    bound = 2 * math.pi * RAMP * np.diff(tk).max() ** 2 / 8
    assert np.abs(linear - THETA[inside]).max() == pytest.approx(bound, rel=1e-2)
    # several pulses per revolution shrink Δt: 4 pulses/rev, 16 times smaller error
    four = rs.tacho_to_angle(pulse_times(4), 4, T[inside], method="linear")
    assert np.abs(four - THETA[inside]).max() < bound / 15


def test_order_spectrum_from_quantised_tacho_pulses():
    # a digitised tacho knows each pulse only to the nearest sample: time error ≤ 1/(2 fs),
    # angle error ≤ Ω_max/(2 fs) = 2π·20/10⁴ = 0.0126 rad (measured 0.0121). A phase error
    # φ on order k costs at most 1 − cos(kφ) of its amplitude: 1 − cos(3.5·0.0121) = 9e-4
    # on top of the 1.6e-4 read with the exact angle (measured: 1.0e-3 in all for order
    # 3.5, 5e-5 for order 1), so both still read within 2e-3.
    tk = np.round(pulse_times() * FS) / FS
    inside = (T >= tk[0]) & (T <= tk[-1])
    theta = rs.tacho_to_angle(tk, 1, T[inside])
    assert tk[0] == 0.0  # the first pulse, θ = 0, is at the first sample
    assert np.abs(theta - THETA[inside]).max() < 2 * math.pi * 20 / (2 * FS)
    s = rs.order_spectrum(run_up()[inside], FS, theta, samples_per_rev=SPR,
                          max_order=MAX_ORDER)
    assert peak(s, 1.0) == pytest.approx(1.0, rel=2e-3)
    assert peak(s, 3.5) == pytest.approx(0.3, rel=2e-3)


# ------------------------------------------------------------------ order map and cuts


def test_order_cut_of_a_constant_order_is_flat():
    m = rs.order_map(run_up(), FS, THETA, revs_per_block=8, samples_per_rev=SPR,
                     max_order=MAX_ORDER)
    assert m.amplitude.shape == (m.orders.size, m.rpm.size)
    assert m.resolution == pytest.approx(1 / 8)
    # blocks of 8 revolutions overlapping by half: 125 revolutions give 30 blocks, their
    # mean speeds rising from the first block's (≈ 360 rpm) to the last's (≈ 1177 rpm)
    assert m.rpm.size == 30 and np.all(np.diff(m.rpm) > 0)
    assert 300 < m.rpm[0] < 400 and 1150 < m.rpm[-1] < 1200
    # the mean speed of a block is its angle span over its duration: by the known profile
    ends = m.start_angles + (8 * SPR - 1) * 2 * math.pi / SPR
    assert np.allclose(m.speeds, (ends - m.start_angles)
                       / (time_at_angle(ends) - time_at_angle(m.start_angles)), rtol=1e-6)
    # order 1 (on a bin) is 1 in every block, the first and last included (end transients
    # of the filters last a fraction of a revolution); 1e-3: filter ripple 1e-4 + leakage
    # of the flat-top window from order 3.5 (20 bins away, < 1e-5); measured 7e-5
    cut = rs.order_cut(m, 1.0)
    assert cut.bin_order == 1.0
    assert np.abs(cut.amplitude - 1.0).max() < 1e-3
    assert np.allclose(rs.order_cut(m, 3.5).amplitude, 0.3, rtol=2e-3)


def test_order_cut_recovers_a_resonance_crossed_by_an_order():
    # order 2 through a single-degree-of-freedom resonance at fn = 25 Hz (ζ = 0.1), quasi-
    # static: x = Re[H(2 f_r) e^{2iθ}], H(f) = 1/(1 − (f/fn)² + 2iζ f/fn), so the amplitude
    # peaks at 1/(2ζ√(1 − ζ²)) = 5.03 when 2 f_r = fn√(1 − 2ζ²), i.e. at 742 rpm.
    fn, zeta = 25.0, 0.1

    def h(f):
        return 1.0 / (1.0 - (f / fn) ** 2 + 2j * zeta * f / fn)

    x = np.real(h(2 * (F0 + RAMP * T)) * np.exp(2j * THETA)) + np.sin(THETA)
    revs = 8
    m = rs.order_map(x, FS, THETA, revs_per_block=revs, samples_per_rev=SPR,
                     max_order=MAX_ORDER)
    cut = rs.order_cut(m, 2.0)
    # exact reference: a block's order-2 bin is the window-weighted mean of the complex
    # amplitude H over the block's angle samples, |Σ w H| / Σ w (the image at order −2 is
    # 32 bins away, below the flat-top side lobes). Budget 1e-3: filter ripple 1e-4,
    # interpolation 3e-5, leakage from order 1 (8 bins away) 2e-5; measured 1.4e-4.
    w = window_array("flattop", revs * SPR)
    reference = []
    for start in m.start_angles:
        theta = start + np.arange(revs * SPR) * 2 * math.pi / SPR
        reference.append(abs(np.sum(w * h(2 * (F0 + RAMP * time_at_angle(theta))))) / w.sum())
    assert np.allclose(cut.amplitude, reference, rtol=1e-3)
    # against the nominal |H| at the block's mean speed the cut differs only by that
    # averaging over the block (≈ 1 Hz of shaft speed near the peak): measured 0.8 %
    assert np.allclose(cut.amplitude, np.abs(h(2 * m.speeds / (2 * math.pi))), rtol=2e-2)
    i = int(np.argmax(cut.amplitude))
    assert cut.rpm[i] == pytest.approx(60 * fn * math.sqrt(1 - 2 * zeta**2) / 2,
                                       abs=np.diff(cut.rpm).max())
    assert cut.amplitude[i] == pytest.approx(1 / (2 * zeta * math.sqrt(1 - zeta**2)),
                                             rel=2e-2)


# ------------------------------------------------------------------ STFT Campbell


def test_stft_of_a_steady_sine_reads_its_amplitude_and_order_line_is_k_omega():
    # a sine of amplitude 1.7 on bin 40 of a 512-sample Hann segment at constant speed:
    # every segment reads 1.7 (same 0-peak convention as spectrum), to rounding
    n_seg = 512
    f = 40 * FS / n_seg
    x = 1.7 * np.sin(2 * math.pi * f * T[:20 * n_seg])
    omega = 2 * math.pi * 25.0
    c = rs.stft_campbell(x, FS, np.full(x.size, omega), nperseg=n_seg)
    assert c.amplitude.shape == (n_seg // 2 + 1, 39)  # 1 + (10240 − 512)/256 segments
    assert np.allclose(c.amplitude[40], 1.7, rtol=1e-12)
    assert c.times[0] == pytest.approx(256 / FS)  # the periodic Hann window's centroid
    assert np.allclose(c.order_line(2.5), 2.5 * omega / (2 * math.pi), rtol=1e-15)
    assert np.allclose(c.rpm, 1500.0)


def hann_dtft(mu, n):
    """W(μ) = Σ_m w_m e^{−j2πμm/n} of the periodic Hann window w_m = ½ − ½cos(2πm/n), μ in
    bins, non-integer: ½D(μ) − ¼D(μ − 1) − ¼D(μ + 1), D(μ) = Σ_m e^{−j2πμm/n} =
    e^{−jπμ(n−1)/n} sin(πμ)/sin(πμ/n) (the Dirichlet kernel)."""
    def dirichlet(m):
        return np.exp(-1j * np.pi * m * (n - 1) / n) * np.sin(np.pi * m) / np.sin(np.pi * m / n)
    return 0.5 * dirichlet(mu) - 0.25 * dirichlet(mu - 1) - 0.25 * dirichlet(mu + 1)


def test_stft_of_a_sine_between_bins_reads_the_analytic_hann_amplitude():
    # A sin(2πνm/N + φ_p) on segment p (ν = 40.3 bins, φ_p = φ + 2πν·p·hop/N: the segment
    # starts at sample p·hop) has the DFT (A/2j)[e^{jφ_p} W(k − ν) − e^{−jφ_p} W(k + ν)], and
    # the 0-peak amplitude 2|X_k|/Σw with Σw = N/2: the closed form, no FFT. Near ν the
    # negative-frequency image is 1e-6 of the line, and the scalloping loss 0.3 bin off is
    # |W(0.3)|/W(0) = 0.88; both must come out to rounding.
    n_seg, nu, a, phi, hop = 512, 40.3, 2.5, 0.7, 200
    m = np.arange(12 * n_seg)
    x = a * np.sin(2 * math.pi * nu * m / n_seg + phi)
    c = rs.stft_campbell(x, FS, np.zeros(x.size), nperseg=n_seg, noverlap=n_seg - hop,
                         detrend=False)
    k = np.arange(36, 46)[:, None]
    phase = phi + 2 * math.pi * nu * hop * np.arange(c.times.size) / n_seg
    coefficient = a / 2j * (np.exp(1j * phase) * hann_dtft(k - nu, n_seg)
                            - np.exp(-1j * phase) * hann_dtft(k + nu, n_seg))
    np.testing.assert_allclose(c.amplitude[36:46], 2 * np.abs(coefficient) / (n_seg / 2),
                               rtol=1e-11, atol=1e-13)
    assert c.amplitude[40, 0] / a == pytest.approx(abs(hann_dtft(0.3, n_seg)) / (n_seg / 2),
                                                   rel=1e-5)


@pytest.mark.parametrize(("nperseg", "noverlap", "window", "detrend"),
                         [(300, 113, "hann", False), (301, 0, ("kaiser", 8.0), True),
                          (256, 128, "boxcar", True)])
def test_stft_segments_satisfy_parseval_on_the_samples_they_start_at(nperseg, noverlap,
                                                                     window, detrend):
    # Parseval per segment: with a_k the 0-peak amplitudes (DC and, nperseg even, Nyquist
    # counted once, the others halved back to |X_k|),
    # a_0² + a_N/2² + ½ Σ a_k² = N Σ_m (w_m x[p·hop + m])² / (Σw)²: this pins segment p to the
    # samples p·hop … p·hop + nperseg − 1 (no centring, no padding) and the scaling
    x = np.random.default_rng(5).normal(1.0, 1.0, size=(2, 5000))
    c = rs.stft_campbell(x, FS, np.zeros(5000), nperseg=nperseg, noverlap=noverlap,
                         window=window, detrend=detrend)
    hop = nperseg - noverlap
    n_seg = 1 + (5000 - nperseg) // hop
    assert c.amplitude.shape == (2, nperseg // 2 + 1, n_seg)
    w = window_array(window, nperseg)
    starts = hop * np.arange(n_seg)
    segments = x[:, starts[:, None] + np.arange(nperseg)]  # (2, n_seg, nperseg)
    if detrend:
        segments = segments - segments.mean(axis=-1, keepdims=True)
    expected = nperseg * np.sum((segments * w) ** 2, axis=-1) / w.sum() ** 2
    twin = 1 if nperseg % 2 == 0 else 0  # bins with a negative-frequency twin: 1 … n_f − 1 − twin
    power = c.amplitude**2
    parseval = (power[:, 0] + twin * power[:, -1]
                + 0.5 * power[:, 1:power.shape[1] - twin].sum(axis=1))
    np.testing.assert_allclose(parseval, expected, rtol=1e-12)


def test_stft_leaves_the_callers_window_array_writeable():
    # scipy's ShortTimeFFT marks the window it is given read-only: it must get a copy
    w = np.hanning(256)
    rs.stft_campbell(run_up()[:4096], FS, SPEED[:4096], nperseg=256, window=w)
    assert w.flags.writeable


def test_stft_ridges_follow_the_run_up_orders():
    # Campbell diagram of the run-up: the 1× and 3.5× ridges must lie on the order lines
    # k·Ω/2π (a linear Campbell diagram) within half a bin (1.22 Hz at nperseg = 2048); the
    # speed at each segment centre is the known ramp (linear, so interpolation is exact)
    c = rs.stft_campbell(run_up(), FS, SPEED, nperseg=2048)
    assert np.allclose(c.speeds, 2 * math.pi * (F0 + RAMP * c.times), rtol=1e-12)
    for order in (1.0, 3.5):
        r = c.ridge(order)
        assert r.valid.all()
        assert np.allclose(r.expected_hz, order * c.speeds / (2 * math.pi))
        assert np.abs(r.bin_hz - r.expected_hz).max() <= 0.5 * c.resolution_hz + 1e-9
    # a callable speed(t) gives the same diagram
    same = rs.stft_campbell(run_up(), FS, lambda t: 2 * math.pi * (F0 + RAMP * t),
                            nperseg=2048)
    assert np.allclose(same.speeds, c.speeds) and np.array_equal(same.amplitude, c.amplitude)


def test_stft_ridge_of_a_chirp_follows_its_instantaneous_frequency():
    # chirp f(t) = 200 + 30 t Hz; nperseg = 512: bins 9.77 Hz, each segment sweeps 3 Hz.
    # The peak bin is within half a bin of f at the segment centre; the log-parabola
    # vertex within 0.05 bin (its bias on a steady Hann line is ≤ 0.016 bin; measured
    # 0.016 bin here). Tracks given as an array or as a function of the shaft speed.
    x = np.sin(2 * math.pi * (200.0 * T + 15.0 * T**2))
    c = rs.stft_campbell(x, FS, SPEED, nperseg=512, max_frequency=1000.0)
    assert c.frequencies_hz[-1] <= 1000.0
    r = c.ridge(track_hz=200.0 + 30.0 * c.times)
    assert np.abs(r.bin_hz - r.expected_hz).max() <= 0.5 * c.resolution_hz + 1e-9
    assert np.abs(r.deviation_hz).max() < 0.05 * c.resolution_hz
    assert np.allclose(r.amplitude, 1.0, atol=0.05)  # 3 Hz of sweep: little smearing
    # f = 200 + 30 t and Ω = 2π(5 + 1.5 t): the same track as a function of speed
    by_speed = c.ridge(track_hz=lambda w: 200.0 + 20.0 * (w / (2 * math.pi) - F0))
    assert np.allclose(by_speed.frequency_hz, r.frequency_hz)


def test_stft_ridge_on_the_flank_of_a_stronger_line_reads_its_bin_not_an_extrapolation():
    # a 100 Hz line on a bin (1 Hz bins, Hann) searched for at 101 Hz ± 0.5 Hz: the band
    # holds only the flank bin, between the line (stronger) and the window's zero at 102 Hz.
    # The log-parabola through these three would put its vertex outside the band and read
    # 64 times the line's amplitude (a regression, found on a simulated run-up); the ridge
    # must read the bin itself, never more than the spectrum holds
    fs = 1000.0
    t = np.arange(4000) / fs
    st = rs.stft_campbell(np.sin(2 * np.pi * 100.0 * t), fs, np.full(t.size, 10.0),
                          nperseg=1000)
    r = st.ridge(track_hz=101.0, tolerance_hz=0.5)
    assert np.all(r.amplitude <= st.amplitude.max())
    np.testing.assert_allclose(r.frequency_hz, 101.0)


def test_stft_ridge_is_invalid_where_the_order_line_leaves_the_diagram():
    c = rs.stft_campbell(run_up(), FS, SPEED, nperseg=1024, max_frequency=50.0)
    r = c.ridge(3.5, tolerance_hz=3.0)  # 3.5 × f_r passes 50 Hz when f_r = 14.3 Hz
    # valid while the band expected ± 3 Hz still reaches the last bin (48.8 Hz)
    assert np.array_equal(r.valid, r.expected_hz - 3.0 <= c.frequencies_hz[-1])
    assert 0 < r.valid.sum() < r.valid.size
    assert np.isnan(r.frequency_hz[~r.valid]).all() and np.isfinite(r.frequency_hz[r.valid]).all()


# ------------------------------------------------------------------ bad input


def test_fs_too_low_for_max_order_names_fs_and_max_order():
    # 10 × 20 Hz = 200 Hz needs fs > 400 Hz
    fs = 300.0
    t = np.arange(int(fs * DURATION)) / fs
    theta = 2 * math.pi * (F0 * t + 0.5 * RAMP * t**2)
    with pytest.raises(ValueError, match=r"fs=300 Hz is too low for max_order=10"):
        rs.order_spectrum(np.sin(theta), fs, theta, samples_per_rev=SPR, max_order=10.0)
    with pytest.raises(ValueError, match=r"fs=300 Hz .* max_order=10"):
        rs.order_map(np.sin(theta), fs, theta, revs_per_block=4, samples_per_rev=SPR,
                     max_order=10.0)


def test_non_monotonic_or_standing_shaft_angle_is_refused():
    theta = THETA.copy()
    theta[1000] = theta[998]
    with pytest.raises(ValueError, match="shaft_angle is not monotonic"):
        rs.resample_angle(run_up(), FS, theta, samples_per_rev=SPR)
    theta = THETA.copy()
    theta[1001] = theta[1000]
    with pytest.raises(ValueError, match="stands still"):
        rs.resample_angle(run_up(), FS, theta, samples_per_rev=SPR)
    with pytest.raises(ValueError, match=r"shaft_angle has shape \(10,\)"):
        rs.resample_angle(run_up(), FS, THETA[:10], samples_per_rev=SPR)


def test_max_order_must_be_below_the_angular_nyquist():
    with pytest.raises(ValueError, match=r"max_order=32: .* angular Nyquist"):
        rs.resample_angle(run_up(), FS, THETA, samples_per_rev=64, max_order=32)
    with pytest.raises(TypeError, match="samples_per_rev must be an integer"):
        rs.resample_angle(run_up(), FS, THETA, samples_per_rev=64.0)


def test_stft_bad_input():
    x = run_up()[:1000]
    with pytest.raises(ValueError, match=r"nperseg=2048: it must lie in \[4, 1000\]"):
        rs.stft_campbell(x, FS, SPEED[:1000], nperseg=2048)
    with pytest.raises(ValueError, match=r"speed has shape \(999,\)"):
        rs.stft_campbell(x, FS, SPEED[:999], nperseg=256)
    with pytest.raises(ValueError, match="must be >= 0"):
        rs.stft_campbell(x, FS, -SPEED[:1000], nperseg=256)
    with pytest.raises(ValueError, match="max_frequency=3000 Hz"):
        rs.stft_campbell(x, FS, SPEED[:1000], nperseg=256, max_frequency=3000.0)
    c = rs.stft_campbell(x, FS, SPEED[:1000], nperseg=256)
    with pytest.raises(TypeError, match="exactly one of order"):
        c.ridge()
    with pytest.raises(ValueError, match="tolerance_hz=1 Hz"):
        c.ridge(1.0, tolerance_hz=1.0)  # below half a bin (9.77 Hz)


def test_tacho_and_order_cut_bad_input():
    tk = pulse_times()
    with pytest.raises(ValueError, match="pulse_times is not strictly increasing"):
        rs.tacho_to_angle(tk[::-1], 1, T)
    with pytest.raises(ValueError, match=r"t spans \[-1"):
        rs.tacho_to_angle(tk, 1, T - 1.0)
    with pytest.raises(ValueError, match="method='spline'"):
        rs.tacho_to_angle(tk, 1, T, method="spline")
    m = rs.order_map(run_up(), FS, THETA, revs_per_block=8, samples_per_rev=SPR,
                     max_order=MAX_ORDER)
    with pytest.raises(ValueError, match=r"order=12 \(cycles/rev\): it must lie in \[0, 10\]"):
        rs.order_cut(m, 12.0)
    with pytest.raises(ValueError, match="revs_per_block=500"):
        rs.order_map(run_up(), FS, THETA, revs_per_block=500, samples_per_rev=SPR)
