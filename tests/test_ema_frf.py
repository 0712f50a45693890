"""FRF estimation (rotorlab.ema.frf) and the MAC (rotorlab.ema.correlate), against systems
whose FRF is known in closed form: a 2-DOF oscillator (its receptance by a direct solve of
[K − ω²M + iωC], its sampled impulse response by modal superposition, realised in the time
domain by a recursive filter, independent of any FFT), the textbook statistics of H1, H2 and
the coherence under input and output noise (Bendat & Piersol, Random Data, 2010), the exact
pole shift of the exponential window checked by the log-decrement of a windowed decaying
sinusoid, and the MAC's invariants. Every record is built here: nothing depends on the
simulated measurement."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg as sl
import scipy.signal as sps

from rotorlab.ema.correlate import mac
from rotorlab.ema.frf import (
    FRFEstimate,
    convert_frf,
    estimate_frf,
    exponential_window_correction,
)

FS = 1024.0  # Hz
N_T = 4096  # samples: a 4 s record
DT = 1.0 / FS

# A 2-DOF chain, ground–k1–m1–k2–m2, hit at m1, responses at m1 and m2; Rayleigh damping
# giving ζ = 3 % on both modes (40.6 Hz and 86.4 Hz). The slower mode decays as
# e^(−7.65 t): e^(−30) = 1e-13 of its start at the end of the 4 s record, so a record holds
# the whole transient and a circular DFT sees no leakage.
MASS = np.diag([1.0, 0.5])  # kg
K1, K2 = 1.2e5, 8e4  # N/m
STIFF = np.array([[K1 + K2, -K2], [-K2, K2]])
_W2, PHI = sl.eigh(STIFF, MASS)  # mass-normalised modes
W_N = np.sqrt(_W2)  # rad/s
ZETA = 0.03
_ALPHA, _BETA = np.linalg.solve([[0.5 / W_N[0], 0.5 * W_N[0]], [0.5 / W_N[1], 0.5 * W_N[1]]],
                                [ZETA, ZETA])
DAMP = _ALPHA * MASS + _BETA * STIFF
SIGMA = ZETA * W_N  # decay rates, 1/s
W_D = W_N * math.sqrt(1.0 - ZETA**2)
RESIDUE = PHI * PHI[0]  # (point, mode): φ_j φ_0, the modal constants of the column of m1


def receptance(freq_hz):
    """(2, n_f) receptance of m1 and m2 to a force at m1, m/N, by a direct solve."""
    w = 2.0 * math.pi * np.asarray(freq_hz)
    dyn = STIFF[None] - w[:, None, None] ** 2 * MASS[None] + 1j * w[:, None, None] * DAMP[None]
    return np.linalg.solve(dyn, np.array([1.0, 0.0])[None, :, None].repeat(w.size, 0))[..., 0].T


def sampled_receptance(freq_hz, extra_decay=0.0):
    """(2, n_f) FRF of the sampled system, x[n] = dt Σ_m h[n − m] f[m] with
    h[n] = Σ_r φ_jr φ_0r e^(−σ_r n dt) sin(ω_dr n dt)/ω_dr: the closed-form sum of its
    geometric series, dt Σ_r (φφ/ω_dr) Im-part of 1/(1 − z_r e^(−iω dt)), z_r = e^((−σ_r +
    iω_dr) dt); ``extra_decay`` (1/s) is added to every σ_r (the exponential window)."""
    q = np.exp(-2j * math.pi * np.asarray(freq_hz) * DT)[None, :]
    out = 0.0
    for r in range(2):
        z = np.exp((-(SIGMA[r] + extra_decay) + 1j * W_D[r]) * DT)
        geom = (1.0 / (1.0 - z * q) - 1.0 / (1.0 - np.conj(z) * q)) / 2j
        out = out + DT * RESIDUE[:, r : r + 1] / W_D[r] * geom
    return out


def time_domain_response(force):
    """(n_avg, 2, n_t) displacements of m1, m2 by the recursion of each mode's sampled
    impulse response e^(−σn dt) sin(ω_d n dt): the second-order section
    r sinθ q⁻¹ / (1 − 2r cosθ q⁻¹ + r² q⁻²), r = e^(−σ dt), θ = ω_d dt (no FFT)."""
    out = np.zeros((force.shape[0], 2, force.shape[1]))
    for r in range(2):
        rad, theta = math.exp(-SIGMA[r] * DT), W_D[r] * DT
        modal = sps.lfilter([0.0, rad * math.sin(theta)],
                            [1.0, -2.0 * rad * math.cos(theta), rad**2], force, axis=-1)
        out += DT * (RESIDUE[:, r] / W_D[r])[None, :, None] * modal[:, None, :]
    return out


def hammer(rng, n_avg, n_t=N_T, fs=FS):
    """(n_avg, n_t) half-sine hammer pulses, each different: 50–200 N peak, 2–4 ms long
    (a usable band of a few hundred Hz), arriving 10–60 ms into the record."""
    t = np.arange(n_t) / fs
    amp = rng.uniform(50.0, 200.0, (n_avg, 1))
    dur = rng.uniform(2e-3, 4e-3, (n_avg, 1))
    t0 = rng.uniform(10e-3, 60e-3, (n_avg, 1))
    s = (t[None, :] - t0) / dur
    return np.where((s >= 0) & (s <= 1), amp * np.sin(np.pi * np.clip(s, 0, 1)), 0.0)


def excited(est: FRFEstimate, fraction=0.01):
    """The bins where the force spectrum is above ``fraction`` of its peak, without the
    0 Hz and Nyquist bins (a real record's DFT is real there, so their phase says nothing)."""
    band = est.force_spectrum >= fraction * est.force_spectrum.max()
    band[0] = band[-1] = False
    return band


# ----------------------------------------------------------------- noise-free records
def test_noise_free_inertance_equals_model_frf():
    """Accelerations built in the frequency domain from the model's inertance −ω²α (the
    response of the periodically repeated hits): H1 returns the model's FRF within 1e-6
    relative where the force spectrum exceeds 1 % of its peak (issue §4; what is left is
    rounding, ~1e-13), coherence 1 within 1e-9; H1 and H2 agree there, and as_kind gives
    the receptance back."""
    rng = np.random.default_rng(1)
    force = hammer(rng, 6)
    freq = np.fft.rfftfreq(N_T, DT)
    inertance = -((2 * math.pi * freq) ** 2) * receptance(freq)
    acc = np.fft.irfft(inertance[None] * np.fft.rfft(force)[:, None, :], n=N_T)
    est = estimate_frf(force, acc, FS)
    assert est.kind == "inertance" and est.estimator == "H1" and est.n_averages == 6
    assert est.values.shape == est.coherence.shape == (2, N_T // 2 + 1)
    np.testing.assert_allclose(est.frequency_hz, freq, rtol=0, atol=1e-12)
    band = excited(est)
    assert band.sum() > 1000  # the test covers most of the band
    rel = np.abs(est.values[:, band] / inertance[:, band] - 1)
    assert rel.max() < 1e-6
    assert np.abs(est.coherence[:, band] - 1).max() < 1e-9
    h2 = estimate_frf(force, acc, FS, estimator="H2")
    assert np.abs(h2.values[:, band] / inertance[:, band] - 1).max() < 1e-6
    rec = est.as_kind("receptance")  # the 0 Hz bin dropped: α = A/(−ω²) is infinite there
    assert rec.kind == "receptance" and rec.units == "m/N"
    np.testing.assert_array_equal(rec.frequency_hz, freq[1:])
    assert np.abs(rec.values[:, band[1:]] / receptance(freq[1:])[:, band[1:]] - 1).max() < 1e-6


@pytest.mark.parametrize("tau", [None, 0.5])
def test_time_domain_records_match_sampled_system(tau):
    """Displacement records made in the time domain (a recursive filter, no FFT): H1
    equals the sampled system's FRF in closed form within 1e-6 relative over the excited
    band — the part of the transient beyond the record end, 1e-13, and rounding are all
    that separate them. With the exponential window e^(−t/τ), H1 equals the FRF of the
    system whose decay rates are σ_r + 1/τ: the window moves every pole by −1/τ, exactly."""
    rng = np.random.default_rng(2)
    force = hammer(rng, 5)
    x = time_domain_response(force)
    est = estimate_frf(force, x, FS, kind="receptance", exponential_tau=tau)
    assert est.exponential_tau == tau
    band = excited(est)
    ref = sampled_receptance(est.frequency_hz, 0.0 if tau is None else 1.0 / tau)
    assert np.abs(est.values[:, band] / ref[:, band] - 1).max() < 1e-6
    assert np.abs(est.coherence[:, band] - 1).max() < 1e-9
    # the reference is the sampled system, not the continuous one: at low frequency their
    # difference is the rectangle rule's error on ∫h (Euler–Maclaurin), −dt² h'(0)/12 with
    # h'(0) = M⁻¹ e₁ the jump of the velocity at the hit; 1 % of the receptance of m1 here.
    # Removing that term leaves the next one, O(dt⁴ h'''(0)), 3e-5: an independent check of
    # the closed form (and a reminder that a test sees the sampled system)
    if tau is None:
        low = np.array([0.0, 5.0, 20.0])
        jump = np.linalg.solve(MASS, [1.0, 0.0])[:, None]
        cont = receptance(low)
        euler = sampled_receptance(low) - cont + DT**2 / 12 * jump
        assert np.abs(euler / cont).max() < 1e-4
        assert np.abs(sampled_receptance(low) / cont - 1).max() > 5e-3


def test_h1_is_coherence_times_h2():
    """γ² = H1/H2: an identity of the averaged spectra, true to
    rounding (1e-12) whatever the noise; γ² stays in [0, 1]."""
    rng = np.random.default_rng(3)
    force = hammer(rng, 8) + 0.5 * rng.standard_normal((8, N_T))
    x = time_domain_response(force) + 1e-7 * rng.standard_normal((8, 2, N_T))
    a = estimate_frf(force, x, FS)
    b = estimate_frf(force, x, FS, estimator="H2")
    assert a.estimator == "H1" and b.estimator == "H2"
    np.testing.assert_allclose(a.values, a.coherence * b.values, rtol=1e-12, atol=0)
    np.testing.assert_array_equal(a.coherence, b.coherence)
    assert a.coherence.max() <= 1.0 and a.coherence.min() >= 0.0
    assert a.coherence.min() < 0.5  # the noise is there: the identity is not 1 = 1


# ----------------------------------------------------------------------------- windows
def test_force_window_removes_what_lies_outside_it():
    """Load-cell noise (0.5 N, against 50–200 N hits) all along the force records: a force
    window of 20 ms gives exactly (1e-12) the FRF of the records with the force set to zero
    beyond ±10 ms of each peak by hand, so the window has the stated extent; it removes most
    of the noise's effect (the FRF error against the clean force falls by more than 3×),
    and without it the noise changes the FRF (so the first check can fail)."""
    rng = np.random.default_rng(4)
    force = hammer(rng, 4)
    x = time_domain_response(force)
    noisy = force + np.where(force == 0.0, 0.5 * rng.standard_normal(force.shape), 0.0)
    peak = np.argmax(noisy, axis=1)
    inside = np.abs(np.arange(N_T)[None, :] - peak[:, None]) <= 0.5 * 20e-3 * FS
    by_hand = estimate_frf(np.where(inside, noisy, 0.0), x, FS, kind="receptance")
    windowed = estimate_frf(noisy, x, FS, kind="receptance", force_window=20e-3)
    assert windowed.force_window == 20e-3
    np.testing.assert_allclose(windowed.values, by_hand.values, rtol=1e-12, atol=0)
    clean = estimate_frf(force, x, FS, kind="receptance")
    raw = estimate_frf(noisy, x, FS, kind="receptance")
    band = excited(clean)
    err_raw = np.abs(raw.values[:, band] / clean.values[:, band] - 1)
    err_win = np.abs(windowed.values[:, band] / clean.values[:, band] - 1)
    assert err_raw.max() > 1e-3
    assert np.median(err_win) < np.median(err_raw) / 3


def test_force_window_warns_when_it_cuts_the_hit():
    """A window shorter than the pulse (1 ms on a 2–4 ms hit) or one that leaves out a
    second hit cuts off force that caused the response: a RuntimeWarning names it."""
    rng = np.random.default_rng(5)
    force = hammer(rng, 3)
    x = time_domain_response(force)
    with pytest.warns(RuntimeWarning, match="force_window=0.001 s cuts off"):
        estimate_frf(force, x, FS, force_window=1e-3)
    double = force + np.roll(force, int(0.1 * FS), axis=1) * 0.5  # a second hit 100 ms later
    with pytest.warns(RuntimeWarning, match="second hit"):
        estimate_frf(double, time_domain_response(double), FS, force_window=20e-3)


def test_exponential_window_correction_recovers_damping_by_log_decrement():
    """A lightly damped mode (ζ = 0.5 %, damped frequency 16 Hz) hit by one impulse, its
    record windowed by e^(−t/τ), τ = 0.25 s, inside estimate_frf: the impulse response
    irfft(H1)/dt is the windowed one, whose log-decrement (ratio of samples 4 damped periods
    apart: the same phase, so exact for any phase) gives the identified σ_id = σ + 1/τ and
    ζ_id ≈ 9 × ζ. exponential_window_correction brings it back to ζ within 1e-9 relative
    (the FFT round trip's rounding, ~1e-15 of the peak, over a decay of e^(−1.2)); the first-
    order form ζ_id − 1/(τω_n) errs by the second order, (1/(τω_n))² / 2 at most here."""
    fs, n_t = 1024.0, 8192  # 64 samples per damped period; 8 s: e^(−36) left at the end
    f_d, zeta, tau = 16.0, 0.005, 0.25
    w_d = 2 * math.pi * f_d
    w_n = w_d / math.sqrt(1 - zeta**2)
    sigma = zeta * w_n
    n0 = 100
    force = np.zeros((1, n_t))
    force[0, n0] = 100.0  # one sample: an impulse of 100/fs N·s
    k = np.arange(n_t - n0) / fs
    x = np.zeros((1, 1, n_t))
    x[0, 0, n0:] = 100.0 / fs * np.exp(-sigma * k) * np.sin(w_d * k) / w_d
    est = estimate_frf(force, x, fs, kind="receptance", exponential_tau=tau)
    h = np.fft.irfft(est.values[0], n=n_t) * fs  # the windowed impulse response, m/(N·s)
    cycles = 4
    delta = math.log(h[16] / h[16 + 64 * cycles]) / cycles  # log-decrement per period
    zeta_id = delta / math.sqrt(4 * math.pi**2 + delta**2)
    f_id = f_d / math.sqrt(1 - zeta_id**2)  # identified natural frequency |λ_id|/2π
    assert abs(delta * f_d - (sigma + 1 / tau)) < 1e-9 * (sigma + 1 / tau)  # σ_id = σ + 1/τ
    corrected = exponential_window_correction(f_id, zeta_id, tau)
    assert isinstance(corrected, float)
    assert abs(corrected / zeta - 1) < 1e-9
    first_order = zeta_id - 1 / (tau * 2 * math.pi * f_id)
    eps = 1 / (tau * 2 * math.pi * f_id)
    assert abs(first_order - zeta) < 0.5 * eps**2


def test_exponential_window_correction_inverts_the_pole_shift():
    """Vectorised over a grid of modes (1 Hz–10 kHz, ζ 1e-4–0.5) and windows: moving the
    true pole λ by −1/τ and correcting returns the true ζ within 1e-12 (rounding: the
    subtraction σ_id − 1/τ loses at most the digits that ζ_id/ζ gains, ≤ 1e3 here), and no
    window (τ = 1e30 s) changes nothing."""
    f = np.geomspace(1.0, 1e4, 7)[:, None, None]
    zeta = np.geomspace(1e-4, 0.5, 6)[None, :, None]
    tau_cycles = np.array([3.0, 30.0, 300.0])[None, None, :]  # τ in periods of the mode
    tau = tau_cycles / f
    lam = 2 * math.pi * f * (-zeta + 1j * np.sqrt(1 - zeta**2))
    lam_id = lam - 1 / tau
    f_id, zeta_id = np.abs(lam_id) / (2 * math.pi), -lam_id.real / np.abs(lam_id)
    out = exponential_window_correction(f_id, zeta_id, tau)
    assert out.shape == (7, 6, 3)
    np.testing.assert_allclose(out, np.broadcast_to(zeta, out.shape), rtol=1e-12)
    same = exponential_window_correction(f[:, 0, 0], 0.02, 1e30)
    np.testing.assert_allclose(same, 0.02, rtol=1e-15)


def test_exponential_window_correction_refuses_more_window_than_damping():
    """A window decaying faster than the identified mode would give a negative damping:
    refused, naming the rates; bad ζ, f and τ refused."""
    with pytest.raises(ValueError, match="exceeds the identified one"):
        exponential_window_correction([10.0, 20.0], [0.01, 0.001], 0.5)  # 1/τ = 2 > 0.126
    with pytest.raises(ValueError, match="damping_ratio contains 1"):
        exponential_window_correction(10.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="damping_ratio contains -0.1"):
        exponential_window_correction(10.0, -0.1, 1.0)
    with pytest.raises(ValueError, match="frequency_hz contains 0"):
        exponential_window_correction(0.0, 0.1, 1.0)
    with pytest.raises(ValueError, match="tau contains -1"):
        exponential_window_correction(10.0, 0.1, -1.0)
    with pytest.raises(ValueError, match="do not broadcast"):
        exponential_window_correction([10.0, 20.0], [0.1, 0.1, 0.1], 1.0)
    with pytest.raises(TypeError, match="tau must be an array of real numbers"):
        exponential_window_correction(10.0, 0.1, "1")


# ------------------------------------------------------------------------------- noise
def _records_with_noise(rng, n_avg, eps, where):
    """Records of the 2-DOF system (frequency-domain construction, as in the first test)
    with Gaussian noise of a noise-to-signal power ratio ``eps`` at every bin, on the
    response (``where="output"``) or on the measured force ("input"; the structure still
    feels the clean force). The noise is circular complex Gaussian in the DFT, independent
    between bins and averages, with E|N|² = eps·|signal|² averaged over the hits: real in
    time (irfft), so the estimator cannot tell it from any other noise of that spectrum."""
    force = hammer(rng, n_avg)
    freq = np.fft.rfftfreq(N_T, DT)
    h = receptance(freq)
    big_f = np.fft.rfft(force)
    power = np.mean(np.abs(big_f) ** 2, axis=0)  # (n_f,)
    shape = (n_avg, 2, freq.size) if where == "output" else (n_avg, freq.size)
    g = (rng.standard_normal(shape) + 1j * rng.standard_normal(shape)) / math.sqrt(2)
    if where == "output":
        noise = np.fft.irfft(g * np.sqrt(eps * power * np.abs(h) ** 2)[None], n=N_T)
        x = np.fft.irfft(h[None] * big_f[:, None, :], n=N_T) + noise
        return force, x, h
    x = np.fft.irfft(h[None] * big_f[:, None, :], n=N_T)
    return force + np.fft.irfft(g * np.sqrt(eps * power), n=N_T), x, h


@pytest.mark.parametrize("n_avg", [5, 40])
def test_noise_on_the_response_h1_unbiased_h2_biased_up(n_avg):
    """Output noise of noise-to-signal ratio ε = 0.25 at every bin. Per bin, H1/H − 1 =
    ⟨F̄N⟩/(H⟨|F|²⟩): zero mean, complex variance ε/n_avg exactly (so the scatter shrinks as
    1/√n_avg). H2/H = (1 + 2Re u + η)/(1 + ū) with u that error and E η = ε: its mean is
    1 + ε − ε/n_avg (the odd moments of circular noise vanish), biased up by ε. Tested over
    the K = 4094 bins of both points (independent: white in the DFT), each mean within 4
    standard errors of the mean (the analytic √(ε/(n_avg K)) for H1, the sample one for H2),
    the scatter's variance within 5 standard errors (1/√K relative) of ε/n_avg."""
    eps = 0.25
    rng = np.random.default_rng(10 + n_avg)
    force, x, h = _records_with_noise(rng, n_avg, eps, "output")
    inner = slice(1, -1)  # DC and Nyquist: real in the DFT, not circular noise
    r1 = (estimate_frf(force, x, FS, kind="receptance").values / h)[:, inner].ravel()
    r2 = (estimate_frf(force, x, FS, kind="receptance", estimator="H2").values
          / h)[:, inner].ravel()
    k = r1.size
    se1 = math.sqrt(eps / (n_avg * k))  # |complex| standard error of the mean
    assert abs(np.mean(r1) - 1) < 4 * se1
    assert abs(np.mean(np.abs(r1 - 1) ** 2) / (eps / n_avg) - 1) < 5 / math.sqrt(k)
    expected2 = 1 + eps - eps / n_avg
    se2 = np.std(r2) / math.sqrt(k)
    assert abs(np.mean(r2) - expected2) < 4 * se2
    assert np.mean(r2).real - 1 > 0.5 * eps  # the bias is real and large against the scatter


@pytest.mark.parametrize("n_avg", [5, 40])
def test_noise_on_the_force_h2_unbiased_h1_biased_down(n_avg):
    """Input noise (on the measured force, ratio ε = 0.25): H2/H = 1/(1 + u), mean 1 (odd
    moments of circular noise vanish); H1/H = (1 + ū)/(1 + 2Re u + η), biased down to
    (1 + ε/(n_avg(1+ε)²))/(1 + ε) to first order in 1/n_avg (the second-order remainder,
    ~(ε/n_avg)², is within the tolerance). Means within 4 sample standard errors over the
    4094 bins."""
    eps = 0.25
    rng = np.random.default_rng(20 + n_avg)
    force, x, h = _records_with_noise(rng, n_avg, eps, "input")
    inner = slice(1, -1)
    r1 = (estimate_frf(force, x, FS, kind="receptance").values / h)[:, inner].ravel()
    r2 = (estimate_frf(force, x, FS, kind="receptance", estimator="H2").values
          / h)[:, inner].ravel()
    k = r1.size
    expected1 = (1 + eps / (n_avg * (1 + eps) ** 2)) / (1 + eps)
    assert abs(np.mean(r1) - expected1) < 4 * np.std(r1) / math.sqrt(k) + (eps / n_avg) ** 2
    assert abs(np.mean(r2) - 1) < 4 * np.std(r2) / math.sqrt(k)
    assert 1 - np.mean(r1).real > 0.5 * eps / (1 + eps)  # biased down by ε/(1+ε) = 20 %


def test_coherence_drops_where_the_signal_to_noise_ratio_is_low():
    """White noise on the response (time-domain Gaussian samples): the noise-to-signal
    ratio ε_k = E|N|²/(|H|²⟨|F|²⟩) spans decades over the band, low at the resonances and
    high beyond the hammer's band. The true coherence is 1/(1 + ε_k); its estimate from
    n_avg averages is biased up by about (1 − γ²)²/n_avg (Carter, Knapp & Nuttall 1973).
    Checked: the median coherence is above 0.98 where ε < 0.01 and below 0.15 where ε > 30
    (expected there ≤ 0.03 plus the 1/n_avg = 0.05 floor); where ε ≈ 1 its mean is
    1/(1 + ε) within 0.07 (the bias, 0.0125, plus 4 standard errors of the mean over those
    ~150 bins, 4 × 0.16/√150); coherence and ε are rank-anticorrelated (Spearman < −0.9)."""
    n_avg = 20
    rng = np.random.default_rng(30)
    force = hammer(rng, n_avg)
    x = time_domain_response(force)
    noise_std = 2e-7  # m: 1.7e-4 of the largest displacement, 1.2 mm
    x = x + noise_std * rng.standard_normal(x.shape)
    est = estimate_frf(force, x, FS, kind="receptance")
    big_f = np.fft.rfft(force)
    signal = np.abs(sampled_receptance(est.frequency_hz)) ** 2 * np.mean(np.abs(big_f) ** 2, 0)
    ratio = N_T * noise_std**2 / signal  # E|N_k|² of white noise is n_t σ²
    inner = np.s_[:, 1:-1]
    coh, ratio = est.coherence[inner].ravel(), ratio[inner].ravel()
    assert (ratio < 0.01).sum() > 50 and (ratio > 30).sum() > 50  # both regimes present
    assert np.median(coh[ratio < 0.01]) > 0.98
    assert np.median(coh[ratio > 30]) < 0.15
    mid = (ratio > 0.8) & (ratio < 1.25)
    assert mid.sum() > 50
    assert abs(coh[mid].mean() - np.mean(1 / (1 + ratio[mid]))) < 0.07
    rank = np.corrcoef(np.argsort(np.argsort(coh)), np.argsort(np.argsort(ratio)))[0, 1]
    assert rank < -0.9


def test_single_average_has_coherence_one():
    """One hit: the averaged spectra are one product each, so γ² = 1 at every excited bin
    however noisy the record (the coherence needs averages)."""
    rng = np.random.default_rng(6)
    force = hammer(rng, 1)
    x = time_domain_response(force) + 1e-5 * rng.standard_normal((1, 2, N_T))
    est = estimate_frf(force, x, FS)
    assert np.abs(est.coherence[:, 1:] - 1).max() < 1e-9


def test_zero_response_channel_warns_for_h2():
    """A response channel that is zero (a dead sensor): H1 is 0 and γ² is 0 (no linear
    relation in evidence); H2 = 0/0 is NaN at every bin, with a RuntimeWarning saying so."""
    rng = np.random.default_rng(7)
    force = hammer(rng, 3)
    x = time_domain_response(force)
    x[:, 1] = 0.0
    est = estimate_frf(force, x, FS)
    assert np.all(est.values[1] == 0) and np.all(est.coherence[1] == 0)
    with pytest.warns(RuntimeWarning, match="H2 is undefined"):
        est2 = estimate_frf(force, x, FS, estimator="H2")
    assert np.all(np.isnan(est2.values[1])) and np.all(np.isfinite(est2.values[0]))
    acc = est2.as_kind("receptance")  # the NaN stay NaN, the rest is converted
    assert np.all(np.isnan(acc.values[1])) and np.all(np.isfinite(acc.values[0]))


# ------------------------------------------------------------------------- conversions
def test_convert_frf_follows_table_5_1():
    """Mobility = iω α and inertance = −ω² α (the thesis's Table 5.1, with the sign of
    a = −ω²x for a harmonic motion), checked on the 2-DOF receptance; every round trip is
    the identity within 1e-14 relative; at 0 Hz the conversions that multiply by iω give 0
    and those that divide are refused."""
    freq = np.linspace(0.0, 300.0, 301)
    alpha = receptance(freq)
    w = 2 * math.pi * freq
    mob = convert_frf(alpha, freq, "receptance", "mobility")
    acc = convert_frf(alpha, freq, "receptance", "inertance")
    np.testing.assert_allclose(mob, 1j * w * alpha, rtol=1e-15)
    np.testing.assert_allclose(acc, -(w**2) * alpha, rtol=1e-15)
    np.testing.assert_allclose(convert_frf(mob, freq, "mobility", "inertance"), acc,
                               rtol=1e-14)
    assert acc[0, 0] == 0 and mob[0, 0] == 0
    for kind in ("mobility", "inertance"):
        with pytest.raises(ValueError, match=r"frequency_hz\[0\] = 0 Hz: drop that bin"):
            convert_frf(acc, freq, kind, "receptance")
    back = convert_frf(acc[:, 1:], freq[1:], "inertance", "receptance")
    np.testing.assert_allclose(back, alpha[:, 1:], rtol=1e-14)
    np.testing.assert_array_equal(convert_frf(alpha, freq, "receptance", "receptance"), alpha)
    # the test's reference is independent: the direct solve at the static limit is K⁻¹
    np.testing.assert_allclose(alpha[:, 0], np.linalg.solve(STIFF, [1.0, 0.0]), rtol=1e-12)


def test_as_kind_keeps_what_it_can():
    """as_kind to a higher form keeps every bin (the 0 Hz value becomes 0); to a lower one
    it drops the 0 Hz bin from every array; coherence is unchanged by the conversion."""
    rng = np.random.default_rng(8)
    force = hammer(rng, 3)
    x = time_domain_response(force) + 1e-9 * rng.standard_normal((3, 2, N_T))
    est = estimate_frf(force, x, FS, kind="receptance")
    acc = est.as_kind("inertance")
    assert acc.frequency_hz.size == est.frequency_hz.size and np.all(acc.values[:, 0] == 0)
    np.testing.assert_array_equal(acc.coherence, est.coherence)
    mob = acc.as_kind("mobility")
    assert mob.frequency_hz.size == est.frequency_hz.size - 1
    assert mob.coherence.shape == mob.values.shape
    assert mob.force_spectrum.size == mob.values.shape[1]
    np.testing.assert_allclose(mob.values, est.as_kind("mobility").values[:, 1:], rtol=1e-14)
    assert mob.units == "m/(N·s)" and acc.units == "m/(N·s²)"
    np.testing.assert_allclose(mob.magnitude * np.exp(1j * mob.phase), mob.values, rtol=1e-14)
    with pytest.raises(ValueError, match="kind='velocity'"):
        est.as_kind("velocity")


def test_convert_frf_refuses_bad_input():
    f = np.array([1.0, 2.0])
    with pytest.raises(ValueError, match="its last axis must hold the 2 frequencies"):
        convert_frf(np.ones(3), f, "receptance", "mobility")
    with pytest.raises(ValueError, match="frequency_hz="):
        convert_frf(np.ones(2), [-1.0, 2.0], "receptance", "mobility")
    with pytest.raises(ValueError, match="from_kind='displacement'"):
        convert_frf(np.ones(2), f, "displacement", "mobility")
    with pytest.raises(ValueError, match="values contains nan"):
        convert_frf([np.nan, 1.0], f, "receptance", "mobility")
    with pytest.raises(TypeError, match="values must be an array"):
        convert_frf(["a", "b"], f, "receptance", "mobility")


# ----------------------------------------------------------------------------- bad input
_GOOD_FORCE = np.zeros((2, 64))
_GOOD_FORCE[:, 5] = 1.0
_GOOD_RESPONSE = np.ones((2, 3, 64))


@pytest.mark.parametrize(
    ("force", "response", "fs", "kwargs", "error", "match"),
    [
        (_GOOD_FORCE[0], _GOOD_RESPONSE, 100.0, {}, ValueError, r"force has shape \(64,\)"),
        (_GOOD_FORCE, _GOOD_RESPONSE[:, 0], 100.0, {}, ValueError,
         r"response has shape \(2, 64\)"),
        (_GOOD_FORCE, _GOOD_RESPONSE[:1], 100.0, {}, ValueError, "same n_avg"),
        (_GOOD_FORCE, _GOOD_RESPONSE[..., :32], 100.0, {}, ValueError, "same n_avg"),
        (_GOOD_FORCE[:, :1], _GOOD_RESPONSE[..., :1], 100.0, {}, ValueError, "n_t=1"),
        (np.zeros((2, 64)), _GOOD_RESPONSE, 100.0, {}, ValueError,
         r"force\[0\] is zero everywhere"),
        (_GOOD_FORCE, _GOOD_RESPONSE, 0.0, {}, ValueError, "fs=0 Hz: it must be > 0"),
        (_GOOD_FORCE, _GOOD_RESPONSE, math.nan, {}, ValueError, "fs=nan"),
        (_GOOD_FORCE, _GOOD_RESPONSE, True, {}, TypeError, "fs must be a real number"),
        (_GOOD_FORCE, _GOOD_RESPONSE, 100.0, {"estimator": "H3"}, ValueError,
         "estimator='H3'"),
        (_GOOD_FORCE, _GOOD_RESPONSE, 100.0, {"kind": "acceleration"}, ValueError,
         "kind='acceleration'"),
        (_GOOD_FORCE, _GOOD_RESPONSE, 100.0, {"force_window": 0.65}, ValueError,
         r"force_window=0.65 s: it must lie in \(0, 0.64\] s"),
        (_GOOD_FORCE, _GOOD_RESPONSE, 100.0, {"force_window": 0.0}, ValueError,
         "force_window=0 s"),
        (_GOOD_FORCE, _GOOD_RESPONSE, 100.0, {"exponential_tau": 0.001}, ValueError,
         r"exponential_tau=0.001 s: it must lie in \[0.01, 1e\+09\] s"),
        (_GOOD_FORCE, _GOOD_RESPONSE, 100.0, {"exponential_tau": "1"}, TypeError,
         "exponential_tau must be a real number"),
        (_GOOD_FORCE + 1j, _GOOD_RESPONSE, 100.0, {}, TypeError,
         "force must be an array of real numbers"),
        (_GOOD_FORCE, _GOOD_RESPONSE * np.inf, 100.0, {}, ValueError,
         "response contains inf"),
    ],
)
def test_estimate_frf_refuses_bad_input(force, response, fs, kwargs, error, match):
    with pytest.raises(error, match=match):
        estimate_frf(force, response, fs, **kwargs)


def test_estimate_frf_accepts_a_window_as_long_as_the_record():
    est = estimate_frf(_GOOD_FORCE, _GOOD_RESPONSE, 100.0, force_window=0.64,
                       exponential_tau=0.01)
    assert est.values.shape == (3, 33) and np.all(np.isfinite(est.values))


# --------------------------------------------------------------------------------- MAC
def _shapes(rng, n_points, n_modes):
    return rng.standard_normal((n_points, n_modes)) + 1j * rng.standard_normal((n_points,
                                                                                n_modes))


def test_mac_of_a_shape_with_itself_is_one_and_scaling_invariant():
    """MAC(φ, cφ) = 1 for any complex c (scale and phase), within 1e-14, scales from 1e-150
    to 1e150 included; the diagonal of mac(a, a) is 1."""
    rng = np.random.default_rng(40)
    a = _shapes(rng, 12, 4)
    np.testing.assert_allclose(np.diag(mac(a, a)), 1.0, rtol=1e-14)
    for c in (2.0, -1.0, 1j, 3e-150 * np.exp(0.7j), 5e150 * np.exp(-2.1j)):
        np.testing.assert_allclose(np.diag(mac(a, c * a)), 1.0, rtol=1e-14)
        np.testing.assert_allclose(mac(a, c * a), mac(a, a), rtol=1e-13, atol=1e-15)
    # column-wise factors too: each shape scaled by its own complex number
    d = np.exp(1j * rng.uniform(0, 2 * np.pi, 4)) * rng.uniform(0.1, 10, 4)
    np.testing.assert_allclose(mac(a * d, a), mac(a, a), rtol=1e-13, atol=1e-15)


def test_mac_is_symmetric_and_matches_the_definition():
    """mac(a, b) = mac(b, a)ᵀ (to 1e-15: the BLAS kernel may sum aᴴb and bᴴa in another
    order, seen 1 ulp apart under OpenBLAS Sandybridge); each entry equals
    |a_iᴴ b_j|²/((a_iᴴa_i)(b_jᴴb_j)) computed with np.vdot, one pair at a time (1e-13), and
    lies in [0, 1] (Cauchy–Schwarz)."""
    rng = np.random.default_rng(41)
    a, b = _shapes(rng, 9, 3), _shapes(rng, 9, 5)
    m = mac(a, b)
    assert m.shape == (3, 5)
    np.testing.assert_allclose(m, mac(b, a).T, rtol=0, atol=1e-15)
    ref = np.array([[abs(np.vdot(a[:, i], b[:, j])) ** 2
                     / (np.vdot(a[:, i], a[:, i]).real * np.vdot(b[:, j], b[:, j]).real)
                     for j in range(5)] for i in range(3)])
    np.testing.assert_allclose(m, ref, rtol=1e-13)
    assert np.all((m >= 0) & (m <= 1))


def test_mac_of_orthogonal_shapes_is_zero():
    """The columns of a unitary matrix (the DFT's, complex; an orthogonal real one from a
    QR) are orthogonal: their MAC matrix is the identity: 1 within 1e-15 on the diagonal, within
    1e-28 off it (|aᴴb| is rounding, ~1e-15, squared); real shapes are accepted as they are."""
    n = 8
    dft = np.exp(-2j * np.pi * np.outer(np.arange(n), np.arange(n)) / n)
    m = mac(dft, dft)
    np.testing.assert_allclose(np.diag(m), 1.0, rtol=1e-15)
    np.testing.assert_allclose(m - np.diag(np.diag(m)), 0.0, rtol=0, atol=1e-28)
    q, _ = np.linalg.qr(np.random.default_rng(42).standard_normal((n, n)))
    np.testing.assert_allclose(mac(q[:, :3], q[:, 3:]), 0.0, atol=1e-28)
    assert mac(np.array([1.0, 0.0]), np.array([1.0, 1.0]))[0, 0] == pytest.approx(0.5)


@pytest.mark.parametrize(
    ("a", "b", "error", "match"),
    [
        (np.ones((4, 2)), np.ones((5, 2)), ValueError, "a has 4 points and b has 5"),
        (np.ones((4, 2, 1)), np.ones((4, 2)), ValueError, r"a has shape \(4, 2, 1\)"),
        (np.ones((0, 2)), np.ones((0, 2)), ValueError, r"a has shape \(0, 2\)"),
        (np.ones((4, 2)), np.ones((4, 0)), ValueError, r"b has shape \(4, 0\)"),
        (np.array([[1.0, 0.0], [1.0, 0.0]]), np.ones((2, 1)), ValueError,
         r"a\[:, 1\] is zero everywhere"),
        (np.ones((3, 1)), np.array([[1.0], [np.nan], [1.0]]), ValueError, "b contains nan"),
        (np.ones((3, 1)), np.array([["x"], ["y"], ["z"]]), TypeError, "b must be an array"),
        (np.ones((3, 1), dtype=bool), np.ones((3, 1)), TypeError, "a must be an array"),
    ],
)
def test_mac_refuses_bad_shapes(a, b, error, match):
    with pytest.raises(error, match=match):
        mac(a, b)
