"""Signal-processing pieces that more than one layer needs (the time simulation and the
signal layer): kept here, below both, so that each exists once."""

from __future__ import annotations

import numpy as np
import scipy.signal as sps

from . import _validate as v


def anti_alias_decimate(x: np.ndarray, q: int, axis: int = -1) -> np.ndarray:
    """Decimate ``x`` by ``q`` along ``axis`` behind a zero-phase anti-aliasing low-pass.

    Keep every ``q``-th sample of ``x`` along ``axis`` after a zero-phase FIR low-pass at
    0.8 × the new Nyquist frequency (Hamming window, 40·q + 1 taps, applied forward and
    backward, i.e. |H|²): what a data-acquisition system's anti-aliasing filter does. The
    ends are extended by odd reflection over 3 filter lengths, as scipy's ``filtfilt`` does.
    The forward–backward pair is applied as one FFT convolution.

    Parameters
    ----------
    x : array_like
        Real, finite samples, any unit, at least 1-D (a scalar is refused), with at least 2
        samples along ``axis`` when ``q`` > 1.
    q : int
        Decimation factor, in [1, 10000]; the new sampling rate is fs/q.
    axis : int, optional
        The time axis, in [−x.ndim, x.ndim − 1]; default −1 (the last).

    Returns
    -------
    ndarray
        ⌈n/q⌉ samples along ``axis`` (n the samples of ``x`` there), at ``x[::q]``'s
        instants, in the unit of ``x``; the other axes unchanged. ``q = 1`` returns ``x``
        unchanged (the very object given: neither checked nor converted to an array).

    Raises
    ------
    TypeError
        If ``q`` or ``axis`` is not an integer, or ``x`` is not an array of real numbers.
    ValueError
        If ``q`` or ``axis`` is out of range, ``x`` has a non-finite entry, is a scalar, or
        has fewer than 2 samples along ``axis``.
    """
    q = v.integer("q", q, 1, 10_000)
    if q == 1:
        return x
    x = v.real_array("x", x)
    if x.ndim == 0:
        raise ValueError("x must be an array with a time axis, got a scalar")
    axis = v.integer("axis", axis, -x.ndim, x.ndim - 1)
    x = np.moveaxis(x, axis, -1)
    taps = sps.firwin(40 * q + 1, 0.8 / q)
    both_ways = np.convolve(taps, taps[::-1])  # forward then backward: zero phase, |H|²
    pad = min(3 * taps.size, x.shape[-1] - 1)
    if pad < 1:
        raise ValueError(f"x has {x.shape[-1]} samples along axis {axis}: too few to decimate "
                         f"by q={q} (at least 2 are needed)")
    head = 2.0 * x[..., :1] - x[..., pad:0:-1]
    tail = 2.0 * x[..., -1:] - x[..., -2:-pad - 2:-1]
    extended = np.concatenate([head, x, tail], axis=-1)
    kernel = both_ways.reshape((1,) * (x.ndim - 1) + (-1,))
    y = sps.oaconvolve(extended, kernel, mode="same", axes=-1)[..., pad:pad + x.shape[-1]]
    return np.moveaxis(y[..., ::q], -1, axis)
