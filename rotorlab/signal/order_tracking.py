"""Computed order tracking: resampling at constant shaft-angle increments, order spectra,
order maps (order × rpm) and order cuts.

Why (thesis §3.2.2): during a run-up a component locked to the shaft, A·sin(k·θ(t)), has a
frequency k·Ω(t)/2π that sweeps; a fixed-rate spectrum spreads its power over every bin it
crosses (*smearing*: a line of amplitude 1 sweeping 15 Hz in 10 s reads about 0.16 with a
Hann window). Sampled at equal increments of shaft angle instead, the same component is a
pure sinusoid of k cycles per revolution: its spectrum against *order* (cycles/rev) is one
sharp line of amplitude A, whatever the speed. Constant-frequency components (resonances)
go the other way: they smear across orders.

How (computed order tracking, Potter 1990; Fyfe & Munck 1997; Brandt 2011 §12): the
record x(t), sampled at fs, and the shaft angle θ(t) (rad, strictly increasing: from the
simulation, or :func:`tacho_to_angle` from tachometer pulses) give the times t(θ_j) at
which the shaft passes the angles θ_j = j·2π/N (N = ``samples_per_rev``), and x is
interpolated there. The angular sampling rate is N samples/rev, so its Nyquist limit is
N/2 *orders*: an order above N/2 folds back onto a lower one. Because the angle grid is
coarse where the shaft turns fast and fine where it turns slowly, a *time-domain* low-pass
cannot protect it on its own — a fixed-frequency resonance at f reaches order
f·2π/Ω, unbounded as Ω falls. The anti-alias filtering therefore has two stages:

1. **Time domain** (fixed low-pass, zero phase): keep f ≤ f_pass = max_order·Ω_max/2π — the
   highest requested order at the top speed, which must be below fs/2 or it was never
   sampled — and stop above f_stop = min(2·f_pass, fs − f_pass), upsampling by an integer
   factor at the same time so that f_pass ≤ 0.05 × the new rate (cubic interpolation is
   then accurate to ~3e-5 of the amplitude).
2. **Angle domain**: interpolate (cubic splines) onto a *fine* angle grid of q·N
   samples/rev, q chosen so that the fastest content left, f_stop, is below that grid's
   Nyquist at the slowest speed (q·N/2 ≥ f_stop·2π/Ω_min): no aliasing there. Then a
   zero-phase low-pass in the **order** domain keeps orders ≤ ``max_order`` and stops those
   ≥ N − max_order (the only ones that fold onto [0, max_order] when every q-th sample is
   kept), and the signal is decimated to N samples/rev. Hence ``max_order`` < N/2, strictly;
   the default N/2.56 is the analysers' convention (a transition band of 0.44·N orders).

Both low-passes are zero-phase Kaiser-window FIR filters with 80 dB stopband attenuation
and 1e-4 passband ripple (Kaiser 1974). Samples whose filter support reaches past either
end of the record would carry end transients: they are dropped, so the angle-domain signal
starts a filter half-length after the record does (≈ 2.5/(max_order·f_max) s for the time
filter, f_max the top shaft speed in Hz; a fraction of a revolution for the order filter)
and ends as much before. Amplitudes are 0-peak (a sine of amplitude A reads A, as
:func:`rotorlab.signal.spectrum`).

References: K. R. Fyfe, E. D. S. Munck, "Analysis of computed order tracking", MSSP 11(2),
187–205, 1997; R. Potter, "A new order tracking method for rotating machinery", Sound and
Vibration 24(9), 30–34, 1990; A. Brandt, "Noise and Vibration Analysis", Wiley, 2011, ch. 12;
Brüel & Kjær, "Order tracking analysis", BT 0137 (thesis ref. [14]).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.signal as sps
from scipy import ndimage
from scipy.interpolate import CubicSpline, make_interp_spline

from .. import _validate as v
from ..units import to_rpm
from .spectrum import _window_name, check_fs, check_signal, spectrum

ATTENUATION_DB = 80.0  # stopband attenuation of both anti-alias filters (ripple 1e-4)
DEFAULT_OVERSAMPLING = 2.56  # samples_per_rev / max_order by default (analysers' choice)
SPLINE_FRACTION = 0.05  # upsample in time until f_pass ≤ this × the sampling rate
MAX_FINE_SAMPLES = 2**25  # cap on the fine angle grid (268 MB of float64 per channel)
TACHO_METHODS = ("cubic", "linear")
MAX_TAPS = 2**22  # longest anti-alias FIR filter (32 MiB), taps
MIN_ORDER = 1e-3  # smallest max_order, cycles/rev


# ---------------------------------------------------------------- results


@dataclass(frozen=True)
class AngleSignal:
    """A record resampled at constant shaft-angle increments.

    Attributes
    ----------
    angle : (n_θ,) shaft angle of each sample, rad: consecutive multiples of
        2π/samples_per_rev (the grid is anchored at θ = 0 of the given shaft angle), over
        the record less the filters' half-lengths at both ends (see the module notes).
    x : (n_θ,) or (n_channels, n_θ) the samples, signal unit, angle last.
    time : (n_θ,) when the shaft passed each angle, s from the first time sample.
    speed : (n_θ,) shaft speed there, rad/s.
    samples_per_rev : angular sampling rate, samples/rev (its Nyquist is half that, orders).
    max_order : orders above this were low-passed away (80 dB), cycles/rev.
    fs : sampling rate of the original record, Hz.
    oversampling : q, the fine grid used for interpolation had q·samples_per_rev per rev.
    upsampling : integer factor of the time-domain upsampling before interpolation.
    """

    angle: np.ndarray
    x: np.ndarray
    time: np.ndarray
    speed: np.ndarray
    samples_per_rev: int
    max_order: float
    fs: float
    oversampling: int
    upsampling: int

    @property
    def revolutions(self) -> float:
        """Number of revolutions covered, n_θ / samples_per_rev."""
        return self.angle.size / self.samples_per_rev


@dataclass(frozen=True)
class OrderSpectrum:
    """0-peak amplitude against shaft order.

    Attributes
    ----------
    orders : (n_o,) k / n_revs, cycles per revolution, 0 … max_order.
    amplitude : (n_o,) or (n_channels, n_o), signal unit (0-peak).
    n_revolutions : whole revolutions analysed; the order resolution is 1/n_revolutions.
    samples_per_rev, max_order : as :class:`AngleSignal`. window : window name.
    rpm_range : (min, max) shaft speed during the record, rpm.
    """

    orders: np.ndarray
    amplitude: np.ndarray
    n_revolutions: int
    samples_per_rev: int
    max_order: float
    window: str
    rpm_range: tuple[float, float]

    @property
    def resolution(self) -> float:
        """Order bin spacing 1/n_revolutions, cycles/rev."""
        return 1.0 / self.n_revolutions


@dataclass(frozen=True)
class OrderMap:
    """Order spectra of consecutive blocks of whole revolutions (an order diagram).

    Attributes
    ----------
    orders : (n_o,) k / revs_per_block, cycles/rev, 0 … max_order.
    speeds : (n_blocks,) mean shaft speed of each block (its angle span over its duration),
        rad/s. times : (n_blocks,) s, when the shaft passed the block's middle angle.
    amplitude : (n_o, n_blocks) or (n_channels, n_o, n_blocks), 0-peak, block last.
    start_angles : (n_blocks,) shaft angle of each block's first sample, rad.
    revs_per_block, samples_per_rev, max_order, window, overlap : the analysis settings.
    """

    orders: np.ndarray
    speeds: np.ndarray
    times: np.ndarray
    amplitude: np.ndarray
    start_angles: np.ndarray
    revs_per_block: int
    samples_per_rev: int
    max_order: float
    window: str
    overlap: float

    @property
    def rpm(self) -> np.ndarray:
        """Mean shaft speed of each block, rpm."""
        return to_rpm(self.speeds)

    @property
    def resolution(self) -> float:
        """Order bin spacing 1/revs_per_block, cycles/rev."""
        return 1.0 / self.revs_per_block


@dataclass(frozen=True)
class OrderCut:
    """One order of an :class:`OrderMap` against shaft speed.

    Made by :func:`order_cut`.

    Attributes
    ----------
    order : float
        The requested order, cycles/rev.
    bin_order : float
        The map's bin read (the nearest), cycles/rev.
    speeds : ndarray
        (n_blocks,) mean shaft speed of each block, rad/s.
    times : ndarray
        (n_blocks,) s, when the shaft passed each block's middle angle.
    amplitude : ndarray
        (n_blocks,) or (n_channels, n_blocks), 0-peak, signal unit.
    """

    order: float
    bin_order: float
    speeds: np.ndarray
    times: np.ndarray
    amplitude: np.ndarray

    @property
    def rpm(self) -> np.ndarray:
        """Shaft speed of each block, rpm."""
        return to_rpm(self.speeds)


# ---------------------------------------------------------------- checks


def check_shaft_angle(shaft_angle, n: int) -> np.ndarray:
    """Shaft angle in rad, shape (n,), strictly increasing."""
    theta = v.real_array("shaft_angle", shaft_angle, "rad")
    if theta.shape != (n,):
        raise ValueError(f"shaft_angle has shape {theta.shape}: it must be sampled like x, "
                         f"shape ({n},) in rad")
    step = np.diff(theta)
    if np.any(step < 0.0):
        i = int(np.flatnonzero(step < 0.0)[0])
        raise ValueError(
            f"shaft_angle is not monotonic: it decreases from {theta[i]:.6g} rad to "
            f"{theta[i + 1]:.6g} rad between samples {i} and {i + 1}; it must increase "
            f"(negate it for a shaft turning the other way)")
    if np.any(step == 0.0):
        i = int(np.flatnonzero(step == 0.0)[0])
        raise ValueError(
            f"shaft_angle stands still at {theta[i]:.6g} rad between samples {i} and "
            f"{i + 1}: it must increase strictly (order tracking needs a turning shaft; "
            f"trim the record to where it turns)")
    return theta


def check_orders(samples_per_rev, max_order) -> tuple[int, float]:
    """samples_per_rev (integer in [4, 2²⁰]) and max_order in [MIN_ORDER, samples_per_rev/2)
    (default samples_per_rev/2.56)."""
    spr = v.integer("samples_per_rev", samples_per_rev, 4, 2**20)
    if max_order is None:
        return spr, spr / DEFAULT_OVERSAMPLING
    max_order = v.real("max_order", max_order)
    if max_order < MIN_ORDER:
        raise ValueError(f"max_order={max_order:.6g}: it must lie in [{MIN_ORDER:g}, "
                         f"{spr / 2:.6g}) cycles/rev (below a thousandth of an order the "
                         "anti-alias filters would need millions of taps)")
    if not max_order < spr / 2.0:
        raise ValueError(
            f"max_order={max_order:.6g}: it must lie in [{MIN_ORDER:g}, {spr / 2:.6g}), below "
            "the angular "
            f"Nyquist samples_per_rev/2 = {spr}/2 orders (orders above it fold back); raise "
            f"samples_per_rev to at least {math.floor(2 * max_order) + 1}")
    return spr, max_order


def _check_band_limit(fs: float, max_order: float, top_speed: float) -> float:
    """f_pass = max_order·Ω_max/2π, Hz, which must lie below fs/2."""
    f_pass = max_order * top_speed / (2.0 * math.pi)
    if f_pass >= fs / 2.0:
        raise ValueError(
            f"fs={fs:.6g} Hz is too low for max_order={max_order:.6g}: at the top speed "
            f"{top_speed:.6g} rad/s ({top_speed / (2 * math.pi):.6g} Hz) that order lies at "
            f"{f_pass:.6g} Hz, which must be below fs/2 = {fs / 2:.6g} Hz; lower max_order "
            f"below {fs * math.pi / top_speed:.6g} or record with fs > {2 * f_pass:.6g} Hz")
    return f_pass


# ---------------------------------------------------------------- filtering helpers


def _kaiser_lowpass(f_pass: float, f_stop: float, rate: float) -> np.ndarray:
    """Odd-length linear-phase FIR low-pass, passband [0, f_pass], stopband [f_stop, rate/2]
    (Hz or orders, with ``rate`` in the same unit per sample), ATTENUATION_DB."""
    width = (f_stop - f_pass) / (rate / 2.0)
    if not width > 1e-9:  # a transition band narrower than that needs billions of taps
        raise ValueError(f"max_order: its anti-alias transition band ({f_stop - f_pass:.3g} "
                         f"against a rate of {rate:.3g} per sample) is too narrow for a filter; "
                         "raise max_order (or lower fs)")
    numtaps, beta = sps.kaiserord(ATTENUATION_DB, width)
    numtaps += 1 - numtaps % 2
    if numtaps > MAX_TAPS:
        raise ValueError(
            f"max_order: its transition band ({f_stop - f_pass:.3g} against a rate of "
            f"{rate:.3g} per sample) needs an anti-alias filter of {numtaps:.3g} taps, more "
            f"than {MAX_TAPS}; raise max_order (or lower fs)")
    return sps.firwin(numtaps, 0.5 * (f_pass + f_stop), window=("kaiser", beta), fs=rate)


def _fir_resample(x: np.ndarray, h: np.ndarray, up: int, down: int) -> np.ndarray:
    """Zero-phase FIR filtering with ``h`` plus integer up/down-sampling along the last
    axis; output sample i lies at input sample i·down/up. The ends are extended by odd
    reflection (2·x_end − mirrored x) over the filter's half-length; the outputs that
    depend on that padding are the callers' to drop."""
    half = (h.size - 1) // 2
    pad = -(-half // (up * down)) * down  # ≥ half input samples and a multiple of down
    width = [(0, 0)] * (x.ndim - 1) + [(pad, pad)]
    padded = np.pad(x, width, mode="reflect", reflect_type="odd")
    if up == down == 1:  # resample_poly would return its input unfiltered; here pad = half
        kernel = h.reshape((1,) * (x.ndim - 1) + (-1,))
        return sps.oaconvolve(padded, kernel, mode="valid", axes=-1)
    y = sps.resample_poly(padded, up, down, axis=-1, window=h, padtype="constant")
    skip = pad * up // down
    n_out = (x.shape[-1] - 1) * up // down + 1
    return y[..., skip:skip + n_out]


def _band_limit_time(x: np.ndarray, fs: float, f_pass: float):
    """Stage 1: low-pass to f_pass … f_stop and upsample by u so that f_pass ≤ 0.05·u·fs.
    Returns (x_u, u, f_stop, margin): samples within ``margin`` s of either end of the
    record carry the filter's transient (its half-length)."""
    f_stop = min(2.0 * f_pass, fs - f_pass)
    up = max(1, math.ceil(f_pass / (SPLINE_FRACTION * fs)))
    h = _kaiser_lowpass(f_pass, f_stop, up * fs)
    return _fir_resample(x, h, up, 1), up, f_stop, (h.size - 1) / 2 / (up * fs)


def _decimate_orders(x_fine: np.ndarray, spr: int, q: int, max_order: float):
    """Stage 2: order-domain low-pass (pass ≤ max_order, stop ≥ spr − max_order) and
    keeping every q-th sample. Returns (x_a, keep): keep marks, among fine[::q], the
    samples farther than the filter's half-length from the ends (no transient)."""
    h = _kaiser_lowpass(max_order, spr - max_order, q * spr)
    half = (h.size - 1) // 2
    n_fine = x_fine.shape[-1]
    index = np.arange(0, n_fine, q)
    keep = (index >= half) & (index <= n_fine - 1 - half)
    if keep.sum() < 2:
        return x_fine[..., :0], keep
    return _fir_resample(x_fine, h, 1, q)[..., keep], keep


def _cubic_at(x: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """Cubic-spline interpolation of the uniformly sampled x (last axis) at fractional
    sample ``positions`` (interpolating cubic B-spline, mirror ends)."""
    rows = x.reshape(-1, x.shape[-1])
    out = [ndimage.map_coordinates(ndimage.spline_filter1d(r, 3, mode="mirror"), positions[None],
                                   order=3, prefilter=False, mode="mirror") for r in rows]
    return np.stack(out).reshape(x.shape[:-1] + positions.shape)


def _fine_grid(theta_lo: float, theta_hi: float, spr: int, q: int) -> np.ndarray:
    """Angles j·2π/(q·spr) inside [theta_lo, theta_hi], starting at a multiple of 2π/spr."""
    step = 2.0 * math.pi / (q * spr)
    first = math.ceil(theta_lo / (q * step) - 1e-12) * q
    last = math.floor(theta_hi / step + 1e-12)
    return np.arange(first, max(first, last + 1)) * step


def _oversampling(theta, speed, spr, f_stop) -> int:
    """q ≥ 2 such that the fine grid's Nyquist q·spr/2 exceeds f_stop·2π/Ω_min orders,
    refused if the grid would exceed MAX_FINE_SAMPLES."""
    slowest = float(speed.min())
    q = max(2, math.ceil(2.0 * f_stop * 2.0 * math.pi / slowest / spr))
    n_fine = (theta[-1] - theta[0]) / (2.0 * math.pi) * q * spr
    if n_fine > MAX_FINE_SAMPLES:
        i = int(np.argmin(speed))
        raise ValueError(
            f"shaft_angle: the shaft turns as slowly as {slowest:.6g} rad/s (sample {i}) and "
            f"as fast as {float(speed.max()):.6g} rad/s; alias-free resampling up to "
            f"the content left below {f_stop:.6g} Hz needs {n_fine:.3g} fine angle samples "
            f"(> {MAX_FINE_SAMPLES}): trim the slow part of the record or lower max_order")
    return q


# ---------------------------------------------------------------- public functions


def resample_angle(x, fs, shaft_angle, *, samples_per_rev, max_order=None) -> AngleSignal:
    """Resample ``x`` at constant shaft-angle increments 2π/samples_per_rev (computed order
    tracking, with the two-stage anti-alias filtering of the module notes).

    Parameters
    ----------
    x : array (n_t,) or (n_channels, n_t)
        Real samples, time last, any unit; n_t ≥ 16.
    fs : float
        Sampling rate, Hz.
    shaft_angle : array (n_t,)
        Shaft angle at every sample of x, rad, strictly increasing (e.g.
        ``BearingSimulation.shaft_angle`` or :func:`tacho_to_angle`).
    samples_per_rev : int
        Angular sampling rate N, samples per revolution, in [4, 2²⁰]; orders up to N/2
        exist.
    max_order : float, optional
        Highest order kept, cycles/rev, in [0.001, N/2); default N/2.56. Its frequency at
        the top speed, max_order·Ω_max/2π, must be below fs/2.

    Returns
    -------
    AngleSignal
        Amplitudes of orders ≤ max_order preserved to the filters' 1e-4 ripple (plus the
        cubic interpolation error of ~3e-5); orders ≥ N − max_order (which alone fold onto
        them) attenuated 80 dB. It starts a filter half-length after the record and ends
        one before it (no end transients; see the module notes).
    """
    fs = check_fs(fs)
    x = check_signal(x)
    n = x.shape[-1]
    theta = check_shaft_angle(shaft_angle, n)
    spr, max_order = check_orders(samples_per_rev, max_order)
    t = np.arange(n) / fs
    speed = np.gradient(theta, 1.0 / fs)
    f_pass = _check_band_limit(fs, max_order, float(speed.max()))
    x_u, up, f_stop, margin = _band_limit_time(x, fs, f_pass)
    q = _oversampling(theta, speed, spr, f_stop)
    lo, hi = np.interp([margin, t[-1] - margin], t, theta)
    fine = _fine_grid(lo, hi, spr, q)
    time_of_angle = make_interp_spline(theta, t, k=3)  # not-a-knot cubic t(θ)
    t_fine = time_of_angle(fine)
    x_fine = _cubic_at(x_u, t_fine * (up * fs))
    x_a, keep = _decimate_orders(x_fine, spr, q, max_order)
    if x_a.shape[-1] < 2:
        raise ValueError(
            f"x is too short: it covers {(theta[-1] - theta[0]) / (2 * math.pi):.3g} "
            f"revolutions, and once the anti-alias filters' transients are dropped "
            f"({margin:.3g} s at each end in time, more in angle) fewer than two of the "
            f"samples_per_rev={spr} angle samples remain: give a longer record")
    angle = fine[::q][keep]
    return AngleSignal(
        angle=angle,
        x=x_a,
        time=t_fine[::q][keep],
        speed=1.0 / time_of_angle(angle, 1),
        samples_per_rev=spr,
        max_order=max_order,
        fs=fs,
        oversampling=q,
        upsampling=up,
    )


def tacho_to_angle(pulse_times, pulses_per_rev, t, *, method="cubic") -> np.ndarray:
    """Shaft angle (rad) at times ``t`` from a tachometer pulse train.

    Pulse k (k = 0, 1, …) marks the angle 2π·k/pulses_per_rev: the first pulse defines
    θ = 0, and the pulses are assumed equally spaced around the shaft.

    Parameters
    ----------
    pulse_times : array (n_p,)
        Times of the pulses, s, strictly increasing, n_p ≥ 2 (≥ 4 for "cubic").
    pulses_per_rev : int
        Pulses per revolution, ≥ 1 (after any gear or belt ratio has been accounted for).
    t : array (n_t,)
        Times at which the angle is wanted, s; within one pulse interval of the first and
        the last pulse (extrapolated there from the end interval).
    method : "cubic" (default) or "linear"
        "cubic": a not-a-knot cubic spline through the (time, angle) pulses — exact for
        angles up to cubic in time (a linear speed ramp is quadratic), speed continuous.
        "linear": straight lines between pulses — the speed is constant within each
        interval, so the angle errs by up to α·Δt²/8 (α the angular acceleration, rad/s²,
        Δt the pulse interval); always monotonic. A cubic spline that would not increase
        (pulse trains with abrupt speed changes) is refused: use "linear".

    Returns
    -------
    ndarray or float
        Shaft angle at each of ``t``, rad, shape of ``t``, 0 at the first pulse. For a scalar
        ``t``: a 0-d array with "cubic", a float with "linear".
    """
    v.choice("method", method, TACHO_METHODS)
    ppr = v.integer("pulses_per_rev", pulses_per_rev, 1, 2**20)
    tp = v.real_array("pulse_times", pulse_times, "s")
    need = 4 if method == "cubic" else 2
    if tp.ndim != 1 or tp.size < need:
        raise ValueError(f"pulse_times has shape {tp.shape}: it must be 1-D with at least "
                         f"{need} pulses for method={method!r}")
    if np.any(np.diff(tp) <= 0.0):
        i = int(np.flatnonzero(np.diff(tp) <= 0.0)[0])
        raise ValueError(f"pulse_times is not strictly increasing: pulse {i + 1} at "
                         f"{tp[i + 1]:.6g} s follows pulse {i} at {tp[i]:.6g} s")
    tt = v.real_array("t", t, "s")
    first, last = tp[0] - (tp[1] - tp[0]), tp[-1] + (tp[-1] - tp[-2])
    if tt.size and (tt.min() < first or tt.max() > last):
        raise ValueError(
            f"t spans [{tt.min():.6g}, {tt.max():.6g}] s: it must lie within one pulse "
            f"interval of the pulses, [{first:.6g}, {last:.6g}] s (no angle is known further)")
    angles = 2.0 * math.pi * np.arange(tp.size) / ppr
    if method == "linear":
        return _linear_extrapolating(tt, tp, angles)
    spline = CubicSpline(tp, angles)
    grid = np.linspace(first, last, 16 * tp.size)
    if np.any(spline(grid, 1) <= 0.0):
        raise ValueError("pulse_times: the cubic spline through the pulses does not increase "
                         "everywhere (abrupt speed changes); use method='linear'")
    return spline(tt)


def _linear_extrapolating(t, tp, angles):
    """Piecewise-linear interpolation, extended with the end intervals' slopes."""
    if np.ndim(t) == 0:
        return float(_linear_extrapolating(np.atleast_1d(t), tp, angles)[0])
    out = np.interp(t, tp, angles)
    lo, hi = t < tp[0], t > tp[-1]
    out[lo] = angles[0] + (t[lo] - tp[0]) * (angles[1] - angles[0]) / (tp[1] - tp[0])
    out[hi] = angles[-1] + (t[hi] - tp[-1]) * (angles[-1] - angles[-2]) / (tp[-1] - tp[-2])
    return out


def order_spectrum(x, fs, shaft_angle, *, samples_per_rev, max_order=None,
                   window="flattop") -> OrderSpectrum:
    """Amplitude spectrum against shaft order of a whole record (run-up or steady).

    ``x``, ``fs``, ``shaft_angle``, ``samples_per_rev``, ``max_order`` as
    :func:`resample_angle`; the angle-domain signal is cut to whole revolutions (so integer
    orders fall on bins) and its amplitude spectrum taken with ``window``.
    ``rotorlab.signal.order_track`` is another name for this function.

    Parameters
    ----------
    x : array (n_t,) or (n_channels, n_t)
        Real samples, time last, any unit; n_t ≥ 16.
    fs : float
        Sampling rate, Hz.
    shaft_angle : array (n_t,)
        Shaft angle at every sample of x, rad, strictly increasing.
    samples_per_rev : int
        Angular sampling rate N, samples per revolution, in [4, 2²⁰].
    max_order : float, optional
        Highest order kept, cycles/rev, in [0.001, N/2); default N/2.56. Its frequency at
        the top speed must be below fs/2.
    window : str, tuple or array, optional
        Window of the whole angle-domain record (see
        :func:`rotorlab.signal.spectrum.window_array`; an array needs one weight per
        sample, n_revolutions·N). Default "flattop": amplitudes to ~1e-3 wherever the order
        falls between bins — bearing orders such as BPFO/f_r = 3.58 rarely fall on one;
        "hann" for three times finer resolution.

    Returns
    -------
    OrderSpectrum
        0-peak amplitudes (signal unit) at orders 0 … max_order, resolution
        1/n_revolutions cycles/rev.

    Raises
    ------
    ValueError
        Besides the checks of :func:`resample_angle`: if less than one whole revolution is
        left once resampled.
    """
    a = resample_angle(x, fs, shaft_angle, samples_per_rev=samples_per_rev,
                       max_order=max_order)
    n_revs = a.x.shape[-1] // a.samples_per_rev
    if n_revs < 1:
        raise ValueError(f"shaft_angle spans {a.revolutions:.3g} revolutions once resampled: "
                         "an order spectrum needs at least one whole revolution")
    s = spectrum(a.x[..., : n_revs * a.samples_per_rev], a.samples_per_rev, window=window)
    keep = s.frequencies_hz <= a.max_order + 1e-9
    return OrderSpectrum(
        orders=s.frequencies_hz[keep],
        amplitude=s.amplitude[..., keep],
        n_revolutions=n_revs,
        samples_per_rev=a.samples_per_rev,
        max_order=a.max_order,
        window=_window_name(window),
        rpm_range=(float(to_rpm(a.speed.min())), float(to_rpm(a.speed.max()))),
    )


def order_map(x, fs, shaft_angle, *, revs_per_block, samples_per_rev, max_order=None,
              overlap=0.5, window="flattop") -> OrderMap:
    """Order spectra of consecutive blocks of ``revs_per_block`` revolutions: amplitude
    against order and shaft speed (the "order diagram" of an analyser, thesis §5.3).

    Parameters
    ----------
    x, fs, shaft_angle, samples_per_rev, max_order : as :func:`resample_angle`.
    revs_per_block : int
        Revolutions per block, in [1, the whole revolutions of the resampled record]: order
        resolution 1/revs_per_block; a block's speed is its mean speed, so fewer
        revolutions resolve rpm better (the analyser's trade-off).
    overlap : float in [0, 1)
        Fraction of a block shared with the next (default 0.5).
    window : window of each block (default "flattop", see :func:`order_spectrum`).

    Returns
    -------
    OrderMap
        ``amplitude`` (n_o, n_blocks) or (n_channels, n_o, n_blocks), 0-peak, against orders
        0 … max_order (resolution 1/revs_per_block cycles/rev) and each block's mean speed
        (rad/s) and middle time (s); blocks start every
        round(revs_per_block·samples_per_rev·(1 − overlap)) angle samples (at least one).
    """
    a = resample_angle(x, fs, shaft_angle, samples_per_rev=samples_per_rev,
                       max_order=max_order)
    spr = a.samples_per_rev
    total = a.x.shape[-1] // spr
    revs = v.integer("revs_per_block", revs_per_block, 1, max(total, 1))
    overlap = v.in_range("overlap", overlap, 0.0, 1.0, high_open=True)
    length = revs * spr
    if total < 1 or a.x.shape[-1] < length:
        raise ValueError(f"revs_per_block={revs}: the record covers only {a.revolutions:.3g} "
                         "revolutions once resampled")
    hop = max(1, round(length * (1.0 - overlap)))
    starts = np.arange(0, a.x.shape[-1] - length + 1, hop)
    blocks = np.stack([a.x[..., s:s + length] for s in starts], axis=-2)  # (..., n_b, L)
    s = spectrum(blocks.reshape(-1, length), spr, window=window)
    keep = s.frequencies_hz <= a.max_order + 1e-9
    amplitude = s.amplitude[:, keep].reshape(blocks.shape[:-1] + (-1,))  # (..., n_b, n_o)
    ends = starts + length - 1
    speeds = (a.angle[ends] - a.angle[starts]) / (a.time[ends] - a.time[starts])
    return OrderMap(
        orders=s.frequencies_hz[keep],
        speeds=speeds,
        times=np.interp(0.5 * (a.angle[starts] + a.angle[ends]), a.angle, a.time),
        amplitude=np.swapaxes(amplitude, -1, -2).copy(),
        start_angles=a.angle[starts],
        revs_per_block=revs,
        samples_per_rev=spr,
        max_order=a.max_order,
        window=_window_name(window),
        overlap=overlap,
    )


def order_cut(order_map: OrderMap, order) -> OrderCut:
    """Amplitude of one order against shaft speed, read at the map's nearest order bin
    (exact on a bin; with the default flat-top window within ~1e-3 between bins).

    Parameters
    ----------
    order_map : OrderMap
        The map, from :func:`order_map`.
    order : float
        The shaft order, cycles/rev, in [0, order_map.max_order].

    Returns
    -------
    OrderCut
        The amplitude of the nearest order bin in every block, 0-peak, against the blocks'
        speeds (rad/s) and times (s).

    Raises
    ------
    TypeError
        If ``order_map`` is not an :class:`OrderMap`.
    ValueError
        If ``order`` is out of range.
    """
    if not isinstance(order_map, OrderMap):
        raise TypeError(f"order_map must be an OrderMap (from order_map()), got "
                        f"{type(order_map).__name__}")
    order = v.in_range("order", order, 0.0, order_map.max_order, "(cycles/rev)")
    k = int(np.argmin(np.abs(order_map.orders - order)))
    return OrderCut(
        order=order,
        bin_order=float(order_map.orders[k]),
        speeds=order_map.speeds,
        times=order_map.times,
        amplitude=order_map.amplitude[..., k, :].copy(),
    )
