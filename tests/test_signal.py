"""Signal layer: amplitude spectrum, Welch PSD, spectral kurtosis, envelope spectrum and
fault markers — against window theory (Harris 1978), Parseval, the statistics of Gaussian
noise, and synthetic bearing-fault signals whose lines are known by construction."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import rotorlab as rl
from rotorlab import signal as rs
from rotorlab.examples import bearing_6206

FS = 20_000.0  # Hz, a typical accelerometer record
RESONANCE = 3_000.0  # Hz, the structural resonance the defect impacts ring
ZETA = 0.05  # its damping ratio: the ring-down time constant 1/(ζ·2π·3 kHz) = 1.06 ms


def impacts(rate_hz, duration, *, amplitude=lambda t: 1.0, jitter=0.01, seed=0):
    """A train of impacts at ``rate_hz`` (s⁻¹) each ringing the resonance:
    Σ a(t_k) e^{−ζω(t−t_k)} sin(ω_d (t−t_k)), t ≥ t_k, on the grid of FS over ``duration``.
    The impact times carry a random jitter of ``jitter`` × period (Randall & Antoni 2011
    quote 1–2 % for real bearings: the rolling elements slip)."""
    rng = np.random.default_rng(seed)
    n = int(round(FS * duration))
    t = np.arange(n) / FS
    tk = np.arange(0.0, duration, 1.0 / rate_hz)
    tk = tk + rng.normal(0.0, jitter / rate_hz, tk.size)
    wn = 2 * math.pi * RESONANCE
    wd = wn * math.sqrt(1 - ZETA**2)
    length = int(12 / (ZETA * wn) * FS)  # 12 time constants: the tail is e^-12 = 6e-6
    x = np.zeros(n)
    for t0 in tk:
        i0 = max(0, math.ceil(t0 * FS))
        i1 = min(n, i0 + length)
        tau = t[i0:i1] - t0
        x[i0:i1] += amplitude(t0) * np.exp(-ZETA * wn * tau) * np.sin(wd * tau)
    return t, x


@pytest.fixture(scope="module")
def kinematics():
    # thesis rig: 6206 at 1200 rpm, outer ring fixed: BPFO 70.9 Hz, BPFI 109.1 Hz, f_r 20 Hz
    return rl.bearing_frequencies(bearing_6206(), inner_speed=rl.rpm(1200.0))


@pytest.fixture(scope="module")
def outer_race(kinematics):
    """Impacts at BPFO, buried in white noise of twice their RMS (−6 dB broadband SNR) and
    a shaft-speed vibration of five times their RMS, 1 s."""
    t, x = impacts(kinematics.bpfo, 1.0, seed=3)
    rng = np.random.default_rng(4)
    s = x.std()
    noise = rng.normal(0.0, 2 * s, x.size)
    shaft = 5 * s * np.sin(2 * math.pi * kinematics.inner_hz * t)
    return x + noise + shaft, noise + shaft


# ------------------------------------------------------------------ amplitude spectrum


def test_rectangular_window_returns_line_amplitudes_exactly():
    # a DC offset, a sine on bin 37 and a line at Nyquist (cos(πn)); with the rectangular
    # window the DFT of each is a single bin: 0-peak amplitude back to rounding, 1e-12
    n = 1000
    t = np.arange(n) / FS
    f1 = 37 * FS / n
    x = 0.25 + 1.7 * np.sin(2 * math.pi * f1 * t + 0.3) + 0.6 * np.cos(math.pi * np.arange(n))
    s = rs.spectrum(x, FS, window="boxcar", detrend=None)
    assert s.frequencies_hz[37] == pytest.approx(f1, rel=1e-15)
    assert s.amplitude[0] == pytest.approx(0.25, abs=1e-12)
    assert s.amplitude[37] == pytest.approx(1.7, abs=1e-12)
    assert s.frequencies_hz[-1] == FS / 2 and s.amplitude[-1] == pytest.approx(0.6, abs=1e-12)
    others = np.delete(s.amplitude, [0, 37, n // 2])
    assert others.max() < 1e-12
    # the default detrend removes the mean, the line stays
    assert rs.spectrum(x, FS, window="boxcar").amplitude[0] < 1e-12


@pytest.mark.parametrize("window", ["hann", "hamming", "blackmanharris", "flattop"])
def test_coherent_gain_is_corrected_for_every_window(window):
    # on a bin (and far from DC) every window's peak reads the amplitude: only the window's
    # own sidelobe leakage from the negative-frequency image remains (< 1e-10 at bin 500)
    n = 4096
    t = np.arange(n) / FS
    x = 2.5 * np.sin(2 * math.pi * 500 * FS / n * t + 1.0)
    s = rs.spectrum(x, FS, window=window)
    assert s.amplitude[500] == pytest.approx(2.5, rel=1e-10)


def test_hann_scalloping_loss_at_half_bin():
    # Harris (1978) Table 1: Hann scalloping loss 1.42 dB; exactly, a line half-way between
    # two bins reads |W(½)|/|W(0)| = sinc(½)/(1 − ¼) = 8/(3π) of its amplitude. Finite N
    # departs from the sinc by (π/2N)²/6 ~ 2e-8 and the image adds < 1e-9: tolerance 1e-6.
    n = 4096
    t = np.arange(n) / FS
    x = np.sin(2 * math.pi * 1000.5 * FS / n * t)
    s = rs.spectrum(x, FS)
    assert s.amplitude[1000] == pytest.approx(8 / (3 * math.pi), rel=1e-6)
    assert s.amplitude[1001] == pytest.approx(8 / (3 * math.pi), rel=1e-6)
    assert s.enbw_hz == pytest.approx(1.5 * FS / n, rel=1e-12)  # Harris: ENBW 1.50 bins


def test_flattop_reads_amplitude_anywhere_between_bins():
    # scipy's 5-term flat-top window has a passband ripple (scalloping) of ~0.01 dB =
    # 1.2e-3 (D'Antona & Ferrero 2006); measured worst case 1.12e-3 at half a bin:
    # tolerance 1.5e-3, which a Hann window (15 % low) could not meet
    n = 4096
    t = np.arange(n) / FS
    errors = []
    for offset in np.linspace(0.0, 0.5, 11):
        x = 0.8 * np.sin(2 * math.pi * (700 + offset) * FS / n * t + 0.4)
        errors.append(rs.spectrum(x, FS, window="flattop").amplitude.max() / 0.8 - 1)
    assert np.max(np.abs(errors)) < 1.5e-3
    assert np.max(np.abs(errors)) > 1e-4  # the ripple is real: the test can see it
    x = np.sin(2 * math.pi * 700.5 * FS / n * t)
    assert rs.spectrum(x, FS).amplitude.max() < 0.85  # Hann, for contrast


def test_zero_padding_keeps_line_amplitude_and_db():
    n = 512
    t = np.arange(n) / FS
    x = 0.3 * np.sin(2 * math.pi * 40 * FS / n * t)
    s = rs.spectrum(x, FS, window="boxcar", nfft=4 * n)
    k = np.argmax(s.amplitude)
    assert s.frequencies_hz[k] == pytest.approx(40 * FS / n)
    assert s.amplitude[k] == pytest.approx(0.3, abs=1e-12)
    assert s.resolution_hz == pytest.approx(FS / (4 * n))
    assert s.db(reference=0.3)[k] == pytest.approx(0.0, abs=1e-9)
    assert np.all(np.isfinite(rs.spectrum(np.zeros(64), FS).db()))  # floor, never -inf


def test_channels_along_the_first_axis():
    n = 800
    t = np.arange(n) / FS
    x = np.stack([np.sin(2 * math.pi * 100 * FS / n * t), 3 * np.cos(2 * math.pi * 7 * FS / n * t)])
    s = rs.spectrum(x, FS, window="boxcar")
    assert s.amplitude.shape == (2, n // 2 + 1)
    assert s.amplitude[0, 100] == pytest.approx(1.0) and s.amplitude[1, 7] == pytest.approx(3.0)


# ------------------------------------------------------------------ PSD and Parseval


def test_parseval_is_exact_for_one_rectangular_segment():
    # with one boxcar segment and no detrend, Σ psd·Δf = mean(x²) identically (Parseval)
    x = np.random.default_rng(0).normal(0.3, 1.5, 1001)  # odd length: no Nyquist bin
    p = rs.psd(x, FS, nperseg=x.size, window="boxcar", detrend=None)
    assert p.rms() ** 2 == pytest.approx(np.mean(x**2), rel=1e-12)


def test_welch_psd_of_white_noise_integrates_to_its_variance():
    # σ = 2 m/s², 2^17 samples, Hann segments of 1024 with 50 % overlap (255 averages). The
    # estimate is a w²-weighted mean of x²: relative std ≈ √(2·Σw⁴/(Σw²)² · (1 + 2·3/35)
    # / (N·K)) = √(2.28/n) = 0.4 %; 3 % is 7 σ. Flat level: σ²/(fs/2) per Hz.
    sigma, fs = 2.0, 1000.0
    x = np.random.default_rng(1).normal(0.0, sigma, 2**17)
    p = rs.psd(x, fs, nperseg=1024)
    assert p.n_segments == 255
    assert p.rms() ** 2 == pytest.approx(sigma**2, rel=0.03)
    assert np.median(p.psd) == pytest.approx(sigma**2 / (fs / 2), rel=0.05)
    assert p.rms(band=(1e-9, fs / 4)) ** 2 == pytest.approx(sigma**2 / 2, rel=0.03)
    # the amplitude spectrum's ENBW links the two: E[A²] = 2·PSD·ENBW (65 535 bins, each
    # A² exponential: the mean to 0.4 %)
    s = rs.spectrum(x, fs)
    level = np.mean(s.amplitude[1:-1] ** 2) / (2 * s.enbw_hz)
    assert level == pytest.approx(sigma**2 / (fs / 2), rel=0.03)


def test_psd_of_a_sine_holds_its_power_near_the_line():
    # A sin → A²/2 of power; off-bin Hann leakage outside ±5 bins is < 1e-5 of it
    fs, a, f0 = 1000.0, 3.0, 125.37
    t = np.arange(2**15) / fs
    p = rs.psd(a * np.sin(2 * math.pi * f0 * t), fs, nperseg=1024)
    assert p.rms() ** 2 == pytest.approx(a**2 / 2, rel=1e-4)
    df = p.resolution_hz
    assert p.rms(band=(f0 - 5 * df, f0 + 5 * df)) ** 2 == pytest.approx(a**2 / 2, rel=1e-4)
    assert p.rms(band=(200.0, 400.0)) < 1e-3 * a
    assert p.db().shape == p.psd.shape


# ------------------------------------------------------------------ spectral kurtosis


def test_spectral_kurtosis_of_a_steady_sine_is_minus_one():
    # constant |X| at the sine's bin: ⟨|X|⁴⟩/⟨|X|²⟩² = 1, SK = −1 exactly (Antoni 2006).
    # On a bin of the 64-sample periodic Hann window the negative-frequency image falls on
    # the window's spectral zeros, so only rounding remains.
    nperseg = 64
    n = 64 * 200
    x = np.sin(2 * math.pi * 10 * FS / nperseg * np.arange(n) / FS)
    sk = rs.spectral_kurtosis(x, FS, nperseg)
    assert sk.kurtosis[10] == pytest.approx(-1.0, abs=1e-9)
    assert sk.noverlap == 48 and sk.resolution_hz == FS / nperseg


@pytest.mark.parametrize(("nperseg", "noverlap"), [(16, None), (64, 10), (101, 50)])
def test_spectral_kurtosis_segments_are_those_of_scipy_short_time_fft(nperseg, noverlap):
    # the SK frames by hand (ShortTimeFFT transforms one segment per Python-loop pass, 20-40×
    # slower at the SK's hops); its segments must be ShortTimeFFT's with the first one on
    # sample 0 (k_offset = nperseg // 2) and none padded: SK from those, to rounding
    import scipy.signal as sps

    x = impacts(110.0, 0.2)[1] + np.random.default_rng(8).normal(0.0, 0.1, 4000)
    x = np.stack([x, x[::-1]])
    sk = rs.spectral_kurtosis(x, FS, nperseg, noverlap=noverlap)
    hop = nperseg - sk.noverlap
    sft = sps.ShortTimeFFT(sps.get_window("hann", nperseg), hop, FS, phase_shift=None)
    n_seg = 1 + (x.shape[-1] - nperseg) // hop
    power = np.abs(sft.stft(x - x.mean(axis=-1, keepdims=True), 0, n_seg,
                            k_offset=nperseg // 2)) ** 2  # (2, n_f, n_seg)
    expected = (power**2).mean(axis=-1) / power.mean(axis=-1) ** 2 - 2.0
    assert sk.n_segments == n_seg
    np.testing.assert_allclose(sk.frequencies_hz, sft.f)
    np.testing.assert_allclose(sk.kurtosis, expected, rtol=1e-12, atol=1e-12)


def test_spectral_kurtosis_of_gaussian_noise_is_zero_within_its_noise_level():
    # 127 inner bins of nperseg = 256 over 2^16 samples: the spread of SK across bins
    # estimates the estimator's std to ±6 % (1/√(2·127)); the large-sample formula in
    # ``noise_level`` must hold to ±20 % (3σ). The mean over bins is 0 within 4·σ/√127.
    x = np.random.default_rng(2).normal(size=2**16)
    sk = rs.spectral_kurtosis(x, 1.0, 256)
    inner = sk.kurtosis[3:-3]  # bins 1, 2 and N/2 − 1, N/2 − 2 see the real-valued DC/Nyquist
    assert np.std(inner) == pytest.approx(sk.noise_level, rel=0.2)
    assert abs(np.mean(inner)) < 4 * sk.noise_level / math.sqrt(inner.size)


# ------------------------------------------------------------------ envelope analysis


def test_outer_race_envelope_spectrum_with_kurtogram_band(kinematics, outer_race):
    signal, _ = outer_race
    env = rs.envelope_spectrum(signal, FS, band="kurtogram")
    sel = env.band_selection
    assert env.band_source == "spectral kurtosis"
    lo, hi = env.band_hz
    assert lo < RESONANCE < hi
    assert np.array_equal(sel.band_hz, env.band_hz) and len(sel.levels) == 6
    level = next(lv for lv in sel.levels if lv.nperseg == sel.nperseg)
    assert sel.kurtosis > 30 * level.noise_level  # a finding, far above estimation noise
    # the largest envelope line above the shaft-speed region is BPFO (1 Hz bins)
    above = env.frequencies_hz > 30.0
    peak = env.frequencies_hz[above][np.argmax(env.amplitude[above])]
    assert peak == pytest.approx(kinematics.bpfo, abs=env.resolution_hz)
    # BPFO and its harmonics stand out: > 10 dB everywhere, the fundamental > 20 dB
    # (measured 24–29 dB over 10 seeds, 3×BPFO 19–24 dB)
    markers = rs.fault_markers(kinematics, "outer", n_harmonics=3)
    m = rs.match_peaks(env, markers, tolerance_hz=1.5)
    assert m.all_found, m.describe()
    assert m.snr_db[0] > 20.0
    assert np.all(np.abs(m.error_hz) <= env.resolution_hz)
    assert m.describe()[0].startswith("BPFO found at 71.0 Hz")


def test_envelope_band_matters(kinematics, outer_race):
    signal, noise_only = outer_race
    markers = rs.fault_markers(kinematics, "outer", n_harmonics=3)
    # the user's band on the resonance works as well as the kurtogram's
    on = rs.envelope_spectrum(signal, FS, band=(2000.0, 4000.0))
    assert on.band_source == "user" and on.band_selection is None
    assert rs.match_peaks(on, markers, 1.5).all_found
    # a band far above the resonance holds only noise: no line at 10 dB
    off = rs.envelope_spectrum(signal, FS, band=(7000.0, 9000.0))
    assert not rs.match_peaks(off, markers, 1.5).found.any()
    # and without the impacts nothing is found and the selected SK is unremarkable
    healthy = rs.envelope_spectrum(noise_only, FS)
    assert not rs.match_peaks(healthy, markers, 1.5).found.any()
    sel = healthy.band_selection
    level = next(lv for lv in sel.levels if lv.nperseg == sel.nperseg)
    assert sel.kurtosis < 10 * level.noise_level


def test_squared_envelope_spectrum(kinematics, outer_race):
    env = rs.envelope_spectrum(outer_race[0], FS, squared=True)
    assert env.squared
    assert np.allclose(env.envelope, np.abs(env.envelope))
    assert rs.match_peaks(env, rs.fault_markers(kinematics, "outer", n_harmonics=3), 1.5).all_found


def test_inner_race_sidebands_at_shaft_speed(kinematics):
    # impacts at BPFI whose strength follows the load zone rotating with the inner ring:
    # a(t) = 1 + m cos(2π f_r t). The envelope spectrum shows n·BPFI ± f_r.
    m, fr = 0.8, kinematics.inner_hz
    _, x = impacts(kinematics.bpfi, 2.0, amplitude=lambda t: 1 + m * np.cos(2 * math.pi * fr * t),
                   seed=5)
    noisy = x + np.random.default_rng(6).normal(0.0, x.std(), x.size)
    env = rs.envelope_spectrum(noisy, FS)
    lo, hi = env.band_hz
    assert lo < RESONANCE < hi
    markers = rs.fault_markers(kinematics, "inner", n_harmonics=2, n_sidebands=1)
    assert markers.label == ("BPFI − 1×f_i", "BPFI", "BPFI + 1×f_i",
                             "2×BPFI − 1×f_i", "2×BPFI", "2×BPFI + 1×f_i")
    found = rs.match_peaks(env, markers, tolerance_hz=1.0)
    assert found.all_found, found.describe()
    # nothing at BPFO: the matcher discriminates between defects
    assert not rs.match_peaks(env, [kinematics.bpfo], 1.0).found.any()


def test_inner_race_sideband_ratio_matches_the_modulation_depth(kinematics):
    # Tier 2, noise-free, no jitter: bursts that do not overlap have the envelope
    # Σ a_k g(t − t_k) with g = e^{−t/τ}, whose lines at BPFI and BPFI ± f_r have the ratio
    # (m/2)·|G(BPFI ± f_r)|/|G(BPFI)|, G(f) = τ/(1 + j2πfτ). A flat-top window keeps the
    # amplitudes to 1e-3 off-bin; the band-pass (2–4 kHz around a 300 Hz wide resonance)
    # reshapes the bursts slightly: tolerance 3 % (measured 0.8 %).
    m, fr = 0.8, kinematics.inner_hz
    _, x = impacts(kinematics.bpfi, 2.0, amplitude=lambda t: 1 + m * np.cos(2 * math.pi * fr * t),
                   jitter=0.0)
    env = rs.envelope_spectrum(x, FS, band=(2000.0, 4000.0), window="flattop")
    found = rs.match_peaks(env, rs.fault_markers(kinematics, "inner", n_harmonics=1,
                                                 n_sidebands=1), 1.0)
    assert found.all_found
    below, carrier, above = found.amplitude
    tau = 1 / (ZETA * 2 * math.pi * RESONANCE)

    def g(f):
        return 1 / abs(1 + 2j * math.pi * f * tau)

    bpfi = kinematics.bpfi
    assert below / carrier == pytest.approx(m / 2 * g(bpfi - fr) / g(bpfi), rel=0.03)
    assert above / carrier == pytest.approx(m / 2 * g(bpfi + fr) / g(bpfi), rel=0.03)


def test_envelope_of_two_channels_gets_a_band_each(kinematics, outer_race):
    signal, noise_only = outer_race
    env = rs.envelope_spectrum(np.stack([signal, noise_only]), FS)
    assert env.amplitude.shape == (2, env.frequencies_hz.size)
    assert env.band_hz.shape == (2, 2) and env.envelope.shape == (2, signal.size)
    markers = rs.fault_markers(kinematics, "outer", n_harmonics=3)
    assert rs.match_peaks(env, markers, 1.5, channel=0).all_found
    assert not rs.match_peaks(env, markers, 1.5, channel=1).found.any()
    single = rs.envelope_spectrum(signal, FS)
    assert np.allclose(env.amplitude[0], single.amplitude, rtol=1e-10, atol=1e-14)


# ------------------------------------------------------------------ markers


def test_fault_markers_are_the_kinematic_lines(kinematics):
    mk = rs.fault_markers(kinematics, "inner", n_harmonics=3, n_sidebands=2,
                          max_frequency=300.0)
    lines = rl.defect_lines(kinematics, "inner", n_harmonics=3, n_sidebands=2,
                            max_frequency=300.0)
    assert np.array_equal(mk.frequency_hz, lines.frequency_hz) and mk.label == lines.label
    assert np.array_equal(mk.is_sideband, lines.sideband != 0)
    assert mk.frequency_hz.max() <= 300.0
    assert rs.fault_markers(kinematics, "outer").is_sideband.sum() == 0  # fixed outer ring


def test_match_peaks_picks_and_reports():
    f = np.arange(0.0, 200.0, 0.5)
    a = np.full(f.size, 0.01)
    a[[100, 104, 300]] = [1.0, 0.5, 0.2]  # peaks at 50, 52 and 150 Hz
    spec = rs.Spectrum(f, a, fs=400.0, window="boxcar", nfft=800, n_samples=800, enbw_hz=0.5)
    largest = rs.match_peaks(spec, [51.5, 150.2, 120.0], tolerance_hz=2.0)
    assert largest.found.tolist() == [True, True, False]
    assert largest.frequency_hz[:2].tolist() == [50.0, 150.0]
    assert np.isnan(largest.frequency_hz[2]) and np.isnan(largest.amplitude[2])
    assert largest.snr_db[0] == pytest.approx(40.0)
    nearest = rs.match_peaks(spec, [51.5], tolerance_hz=2.0, pick="nearest")
    assert nearest.frequency_hz[0] == 52.0 and nearest.amplitude[0] == 0.5
    assert rs.match_peaks(spec, [150.0], 2.0, min_snr_db=30.0).found[0] == False  # noqa: E712
    assert "not found within ±2 Hz" in largest.describe()[2]


# ------------------------------------------------------------------ validation


@pytest.mark.parametrize(
    ("call", "exc", "pattern"),
    [
        (lambda x: rs.spectrum(x, 0.0), ValueError, r"fs=0 Hz: it must be > 0"),
        (lambda x: rs.spectrum(x, float("nan")), ValueError, r"fs=nan"),
        (lambda x: rs.spectrum(x, "fast"), TypeError, r"fs must be a real number"),
        (lambda x: rs.spectrum(np.r_[x[:-1], np.nan], FS), ValueError, r"x contains nan"),
        (lambda x: rs.spectrum(x[:10], FS), ValueError, r"n_t=10 .* at least 16"),
        (lambda x: rs.spectrum(x.reshape(2, 2, -1), FS), ValueError, r"x has shape \(2, 2, 64\)"),
        (lambda x: rs.spectrum(x + 1j, FS), TypeError, r"x must be real-valued"),
        (lambda x: rs.spectrum(x, FS, window="hanning-ish"), ValueError, r"window='hanning-ish'"),
        (lambda x: rs.spectrum(x, FS, window=np.ones(3)), ValueError, r"window .* shape \(256,\)"),
        (lambda x: rs.spectrum(x, FS, nfft=100), ValueError, r"nfft=100: it must lie in \[256"),
        (lambda x: rs.spectrum(x, FS, detrend="quadratic"), ValueError, r"detrend='quadratic'"),
        (lambda x: rs.psd(x, FS, nperseg=512), ValueError,
         r"nperseg=512: it must lie in \[4, 256\]"),
        (lambda x: rs.psd(x, FS, nperseg=64, noverlap=64), ValueError, r"noverlap=64"),
        (lambda x: rs.psd(x, FS).rms(band=(10.0, 2e4)), ValueError, r"band\[1\] \(f_hi\)=20000 Hz"),
        (lambda x: rs.envelope_spectrum(x, FS, band=(0.0, 100.0)), ValueError,
         r"band\[0\] \(f_lo\)=0 Hz: it must lie in \(0, 10000\) Hz"),
        (lambda x: rs.envelope_spectrum(x, FS, band=(500.0, 100.0)), ValueError, r"f_lo < f_hi"),
        (lambda x: rs.envelope_spectrum(x, FS, band=3000.0), TypeError, r"band must be a pair"),
        (lambda x: rs.envelope_spectrum(x, FS, band="auto"), ValueError, r"band='auto'"),
        (lambda x: rs.envelope_spectrum(x[:40], FS), ValueError, r"give band=\(f_lo, f_hi\)"),
        (lambda x: rs.envelope_spectrum(x, FS, band=(1e3, 2e3), filter_order=0), ValueError,
         r"filter_order=0"),
        (lambda x: rs.select_band(x, FS, npersegs=[16, 4]), ValueError, r"npersegs\[1\]=4"),
        (lambda x: rs.spectral_kurtosis(x, FS, 300), ValueError, r"nperseg=300"),
        (lambda x: rs.spectral_kurtosis(np.ones(64), FS, 16), ValueError, r"x is constant"),
        (lambda x: rs.match_peaks(rs.spectrum(x, FS), [100.0], 0.0), ValueError,
         r"tolerance_hz=0 Hz"),
        (lambda x: rs.match_peaks(rs.spectrum(x, FS), [100.0], 1.0, pick="best"), ValueError,
         r"pick='best'"),
        (lambda x: rs.match_peaks(x, [100.0], 1.0), TypeError, r"spectrum must be a Spectrum"),
        (lambda x: rs.match_peaks(rs.spectrum(np.stack([x, x]), FS), [1e2], 1.0), ValueError,
         r"give channel="),
    ],
)
def test_bad_input_names_the_argument(call, exc, pattern):
    x = np.random.default_rng(0).normal(size=256)
    with pytest.raises(exc, match=pattern):
        call(x)


# ------------------------------------------------------------------ properties

signals = arrays(np.float64, st.integers(16, 300),
                 elements=st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False))


@settings(max_examples=60, deadline=None)
@given(x=signals, c=st.floats(-1e3, 1e3).filter(lambda c: abs(c) > 1e-3),
       window=st.sampled_from(["hann", "boxcar", "flattop"]))
def test_amplitude_spectrum_scales_with_the_signal(x, c, window):
    a = rs.spectrum(x, FS, window=window).amplitude
    b = rs.spectrum(c * x, FS, window=window).amplitude
    # rounding is relative to the signal (a constant x detrends to rounding noise)
    np.testing.assert_allclose(b, abs(c) * a, rtol=1e-9, atol=1e-12 * abs(c) * np.abs(x).max())


@settings(max_examples=40, deadline=None)
@given(k=st.lists(st.integers(1, 60), min_size=1, max_size=4, unique=True),
       amps=st.lists(st.floats(0.01, 100.0), min_size=4, max_size=4),
       phases=st.lists(st.floats(0.0, 2 * math.pi), min_size=4, max_size=4))
def test_on_bin_sines_superpose(k, amps, phases):
    # linearity: a sum of sines on distinct bins (rectangular window) returns each amplitude
    n = 128
    t = np.arange(n) / FS
    x = sum(a * np.sin(2 * math.pi * kk * FS / n * t + p) for kk, a, p in zip(k, amps, phases,
                                                                          strict=False))
    s = rs.spectrum(x, FS, window="boxcar")
    for kk, a in zip(k, amps, strict=False):
        assert s.amplitude[kk] == pytest.approx(a, rel=1e-9, abs=1e-9 * max(amps))


@settings(max_examples=40, deadline=None)
@given(x=signals)
def test_channels_are_independent_and_parseval_holds(x):
    both = rs.spectrum(np.stack([x, 2 * x[::-1]]), FS)
    np.testing.assert_allclose(both.amplitude[0], rs.spectrum(x, FS).amplitude, rtol=1e-12,
                               atol=1e-12 * (np.abs(x).max() + 1e-300))
    p = rs.psd(x, FS, nperseg=x.size, window="boxcar", detrend=None)
    assert p.rms() ** 2 == pytest.approx(np.mean(x**2), rel=1e-10, abs=1e-300)
