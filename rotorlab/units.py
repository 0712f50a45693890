"""SI convention and converters.

Everything inside rotorlab is SI: m, kg, s, N, Pa, rad and rad/s. Rotational speeds are
angular speeds in rad/s; frequencies of vibration are in Hz. Display units (mm, rpm, µm,
N/mm^1.5) appear only in ``plotting`` and ``ui``, through these converters. Each converter
returns a float for a scalar and a float array for anything array-like.
"""

from __future__ import annotations

import math

import numpy as np

_RPM = 2.0 * math.pi / 60.0  # rad/s per rpm


def _scale(value, factor: float):
    # NaN passes through (a converter only changes the unit); strings, None, booleans and
    # complex numbers are refused
    if isinstance(value, float | int | np.floating | np.integer) and not isinstance(value, bool):
        out = float(value) * factor  # Python floats overflow to inf without a warning
        if math.isinf(out) and math.isfinite(float(value)):
            raise ValueError(f"value={value!r}: the converted value overflows double precision")
        return out
    if isinstance(value, bool | str | bytes) or value is None:
        raise TypeError(f"value must be a real number or an array of them, got "
                        f"{type(value).__name__} {value!r}")
    try:
        arr = np.asarray(value)
    except ValueError as exc:  # ragged nested lists
        raise TypeError(f"value must be a real number or an array of them, got {value!r:.80}"
                        ) from exc
    if arr.dtype.kind not in "iuf":
        raise TypeError(f"value must be a real number or an array of them, got "
                        f"{type(value).__name__} {value!r:.80}")
    with np.errstate(over="ignore"):
        out = arr.astype(float) * factor
    if not np.all(np.isfinite(out) | ~np.isfinite(arr)):
        raise ValueError(f"value={value!r:.80}: the converted value overflows double precision")
    return float(out) if out.ndim == 0 else out


def rpm(value):
    """Revolutions per minute -> rad/s.

    Parameters
    ----------
    value : float or array_like
        Speed, rpm (real; NaN passes through).

    Returns
    -------
    float or ndarray
        Speed, rad/s: a float for a scalar, a float array otherwise.

    Raises
    ------
    TypeError
        If ``value`` is not a real number or an array of them (strings, None, booleans and
        complex numbers are refused).
    """
    return _scale(value, _RPM)


def to_rpm(speed):
    """rad/s -> revolutions per minute.

    Parameters
    ----------
    speed : float or array_like
        Speed, rad/s (real; NaN passes through).

    Returns
    -------
    float or ndarray
        Speed, rpm: a float for a scalar, a float array otherwise.

    Raises
    ------
    TypeError
        If ``speed`` is not a real number or an array of them.
    ValueError
        If the converted value overflows double precision.
    """
    return _scale(speed, 1.0 / _RPM)


def hz_to_rad_s(frequency_hz):
    """Hz -> rad/s.

    Parameters
    ----------
    frequency_hz : float or array_like
        Frequency, Hz (real; NaN passes through).

    Returns
    -------
    float or ndarray
        Angular frequency, rad/s: a float for a scalar, a float array otherwise.

    Raises
    ------
    TypeError
        If ``frequency_hz`` is not a real number or an array of them.
    ValueError
        If the converted value overflows double precision.
    """
    return _scale(frequency_hz, 2.0 * math.pi)


def rad_s_to_hz(speed):
    """rad/s -> Hz.

    Parameters
    ----------
    speed : float or array_like
        Angular speed, rad/s (real; NaN passes through).

    Returns
    -------
    float or ndarray
        Frequency, Hz: a float for a scalar, a float array otherwise.

    Raises
    ------
    TypeError
        If ``speed`` is not a real number or an array of them.
    """
    return _scale(speed, 1.0 / (2.0 * math.pi))


def mm(value):
    """Millimetres -> metres.

    Parameters
    ----------
    value : float or array_like
        Length, mm (real; NaN passes through).

    Returns
    -------
    float or ndarray
        Length, m: a float for a scalar, a float array otherwise.

    Raises
    ------
    TypeError
        If ``value`` is not a real number or an array of them.
    """
    return _scale(value, 1e-3)


def to_mm(value):
    """Metres -> millimetres.

    Parameters
    ----------
    value : float or array_like
        Length, m (real; NaN passes through).

    Returns
    -------
    float or ndarray
        Length, mm: a float for a scalar, a float array otherwise.

    Raises
    ------
    TypeError
        If ``value`` is not a real number or an array of them.
    ValueError
        If the converted value overflows double precision.
    """
    return _scale(value, 1e3)


#: Multiply a load–deflection constant in N/m^1.5 by this to get N/mm^1.5.
N_PER_M15_TO_N_PER_MM15 = 1e-3**1.5
