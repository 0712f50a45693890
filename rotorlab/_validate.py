"""Argument checks that raise ValueError/TypeError naming the argument, its value and the
allowed range. Every public function and every model's ``__post_init__`` uses these, so the
messages read the same everywhere."""

from __future__ import annotations

import math
import numbers

import numpy as np


def _fmt(value) -> str:
    if isinstance(value, float):
        return f"{value:.6g}"
    return repr(value)


def real(name: str, value, unit: str = "") -> float:
    """A finite real scalar (bools refused)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__} {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name}={_fmt(value)} {unit}".rstrip() + ": it must be finite")
    return value


def positive(name: str, value, unit: str = "") -> float:
    """A finite scalar > 0."""
    value = real(name, value, unit)
    if value <= 0.0:
        raise ValueError(f"{name}={_fmt(value)} {unit}".rstrip() + ": it must be > 0")
    return value


def non_negative(name: str, value, unit: str = "") -> float:
    """A finite scalar >= 0."""
    value = real(name, value, unit)
    if value < 0.0:
        raise ValueError(f"{name}={_fmt(value)} {unit}".rstrip() + ": it must be >= 0")
    return value


#: Smallest positive model parameter, relative to the largest of its kind.
POSITIVE_SPAN = 1e-30


def bounded(name: str, value, high: float, unit: str = "", *, kind: str = "non_negative",
            why: str = "") -> float:
    """A finite scalar checked as ``kind`` ("real", "positive" or "non_negative", with those
    functions' messages) and at most ``high`` in magnitude: the physical range of model
    parameters, which keeps the assembled matrices far from overflow. A "positive" one must
    also be at least ``high`` × POSITIVE_SPAN (a subnormal 5e-324 kg is not a mass), and so
    must a "non_negative" one that is not 0."""
    value = {"real": real, "positive": positive, "non_negative": non_negative}[kind](
        name, value, unit)
    floor = high * POSITIVE_SPAN
    if kind == "positive" and value < floor:
        return in_range(name, value, floor, high, unit)
    if kind == "non_negative" and 0.0 < value < floor:
        raise ValueError(f"{name}={_fmt(value)} {unit}".rstrip()
                         + f": it must be 0 or lie in [{_fmt(floor)}, {_fmt(float(high))}]"
                         + (f" {unit}" if unit else ""))
    if abs(value) > high:
        raise ValueError(f"{name}={_fmt(value)} {unit}".rstrip()
                         + f": its magnitude must be at most {_fmt(float(high))}"
                         + (f" {unit}" if unit else "") + (f" ({why})" if why else ""))
    return value


#: Ranges of the model parameters (SI): far beyond any machine, well inside double precision.
MAX_LENGTH = 100.0  # m: shaft sections, diameters, disc widths
MAX_MASS = 1e9  # kg
MAX_INERTIA = 1e9  # kg·m²
MAX_COEFFICIENT = 1e15  # stiffness N/m, N·m/rad and damping N·s/m, N·m·s/rad
MAX_MODULUS = 1e13  # Pa
MAX_DENSITY = 1e5  # kg/m³
MAX_SPEED = 1e7  # rad/s (about 1e8 rpm), shaft speeds; vibration frequencies up to 1e7 Hz
MAX_FREQUENCY = 1e7  # Hz


def speed(name: str, value, unit: str = "rad/s") -> float:
    """A shaft speed: finite, ≥ 0 and at most MAX_SPEED."""
    return bounded(name, value, MAX_SPEED, unit,
                   why="beyond it the dynamic stiffness Ω²M overflows the model's range")


def in_range(
    name: str,
    value,
    low: float,
    high: float,
    unit: str = "",
    *,
    low_open: bool = False,
    high_open: bool = False,
) -> float:
    """A finite scalar in [low, high] (either end may be open)."""
    value = real(name, value, unit)
    below = value <= low if low_open else value < low
    above = value >= high if high_open else value > high
    if below or above:
        left = "(" if low_open else "["
        right = ")" if high_open else "]"
        raise ValueError(
            f"{name}={_fmt(value)} {unit}".rstrip()
            + f": it must lie in {left}{_fmt(float(low))}, {_fmt(float(high))}{right}"
            + (f" {unit}" if unit else "")
        )
    return value


def integer(name: str, value, low: int | None = None, high: int | None = None) -> int:
    """An integer (numpy integers accepted, floats and bools refused) within [low, high]."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__} {value!r}")
    value = int(value)
    if (low is not None and value < low) or (high is not None and value > high):
        lo = "-inf" if low is None else str(low)
        hi = "inf" if high is None else str(high)
        raise ValueError(f"{name}={value}: it must lie in [{lo}, {hi}]")
    return value


#: Upper bound of every iteration count a caller may set (max_iter and friends).
MAX_ITERATIONS = 10_000


def iterations(name: str, value, high: int = MAX_ITERATIONS) -> int:
    """An iteration count in [1, high]: every loop the user can size stays bounded."""
    return integer(name, value, 1, high)


def choice(name: str, value, allowed) -> str:
    """One of a fixed set of strings (``None`` too where ``allowed`` holds it)."""
    if not (isinstance(value, str) or value is None):
        raise TypeError(f"{name} must be one of {', '.join(map(repr, allowed))}, got "
                        f"{type(value).__name__} {value!r}")
    if value not in allowed:
        raise ValueError(f"{name}={value!r}: it must be one of {', '.join(map(repr, allowed))}")
    return value


def flag(name: str, value) -> bool:
    """A boolean switch: True or False (numpy booleans accepted; 0, 1, "yes", None refused)."""
    if not isinstance(value, bool | np.bool_):
        raise TypeError(f"{name} must be True or False, got {type(value).__name__} {value!r}")
    return bool(value)


def instance(name: str, value, cls, what: str | None = None):
    """An instance of ``cls`` (a class or a tuple of classes); ``what`` names it in the
    message (default: the class name)."""
    if not isinstance(value, cls):
        if what is None:
            classes = cls if isinstance(cls, tuple) else (cls,)
            what = " or ".join(c.__name__ for c in classes)
        raise TypeError(f"{name} must be a {what}, got {type(value).__name__} {value!r:.80}")
    return value


def items_of(name: str, value, cls, what: str | None = None) -> tuple:
    """A list or tuple whose every entry is a ``cls``; a lone ``cls`` (not in a list) and
    anything else are refused, naming the argument."""
    label = what or cls.__name__
    if isinstance(value, cls):
        raise TypeError(f"{name} must be a list of {label}, got a single {label}: wrap it in a "
                        f"list, {name}=[{label}(...)]")
    if not isinstance(value, list | tuple):
        raise TypeError(f"{name} must be a list of {label}, got {type(value).__name__} "
                        f"{value!r:.80}")
    for i, item in enumerate(value):
        instance(f"{name}[{i}]", item, cls, what)
    return tuple(value)


def positive_or_inf(name: str, value, unit: str = "") -> float:
    """A scalar > 0 that may be +inf (rigid), bools refused, numpy scalars accepted."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number (math.inf for rigid), got "
                        f"{type(value).__name__} {value!r}")
    value = float(value)
    if not value > 0.0:  # NaN too
        raise ValueError(f"{name}={_fmt(value)} {unit}".rstrip()
                         + ": it must be > 0 (math.inf for rigid)")
    return value


def broadcastable(*named) -> None:
    """Arrays given as (name, array) pairs must broadcast against each other."""
    try:
        np.broadcast_shapes(*(arr.shape for _, arr in named))
    except ValueError:
        shapes = ", ".join(f"{name} {arr.shape}" for name, arr in named)
        raise ValueError(f"the shapes do not broadcast together: {shapes}") from None


def vector(name: str, value, length: int, unit: str = "") -> np.ndarray:
    """A finite real vector of exactly ``length`` entries (a scalar is refused)."""
    arr = real_array(name, value, unit)
    if arr.shape != (length,):
        raise ValueError(f"{name}={value!r:.80}: it must be a sequence of {length} real numbers"
                         + (f" ({unit})" if unit else "") + f", got shape {arr.shape}")
    return arr


#: The largest array a single call may allocate, bytes (above it the call is refused with
#: the size it would need, before allocating anything).
MAX_BYTES = 2 * 1024**3


def allocation(name: str, value, n_items: float, item_bytes: int = 8,
               limit: int = MAX_BYTES) -> None:
    """Refuse an argument ``name`` = ``value`` that would make one array of ``n_items``
    entries of ``item_bytes`` each exceed ``limit`` bytes."""
    need = float(n_items) * item_bytes
    if need > limit:
        raise ValueError(f"{name}={value!r}: it would need an array of {need / 1024**3:.3g} GiB, "
                         f"above the limit of {limit / 1024**3:.3g} GiB; reduce {name}")


def finite_result(name: str, value, what: str) -> None:
    """Raise ValueError when a computed ``what`` is not finite: the input ``name`` is too
    large (or too small) for double precision."""
    if not np.all(np.isfinite(value)):
        raise ValueError(f"{what} overflows double precision (not finite) for this {name}: "
                         f"it lies outside the range the model can represent")


def _finite_entry(name: str, x: float, unit: str, positive_only: bool) -> float:
    """The check of :func:`real_array` on one number."""
    if not math.isfinite(x):
        raise ValueError(f"{name} contains {x} {unit}".rstrip() + ": every entry must be finite")
    if positive_only and x <= 0.0:
        raise ValueError(f"{name} contains {x:.6g} {unit}".rstrip() + ": entries must be > 0")
    return x


def real_array(name: str, value, unit: str = "", *, positive_only: bool = False) -> np.ndarray:
    """A float array with only finite entries (optionally all > 0). Strings, booleans,
    complex numbers, None and ragged lists are refused (TypeError naming ``name``)."""
    if isinstance(value, float | int | np.floating | np.integer) and not isinstance(value, bool):
        # one number: plain floats are several times cheaper than arrays
        return np.array(_finite_entry(name, float(value), unit, positive_only))
    if isinstance(value, np.ndarray) and value.dtype.kind == "f":
        arr = value.astype(float, copy=False)
    else:
        try:
            raw = np.asarray(value)
        except (TypeError, ValueError) as exc:  # ragged nested lists
            raise TypeError(f"{name} must be an array of real numbers, got {value!r:.80}") from exc
        if raw.dtype.kind not in "iuf":
            raise TypeError(f"{name} must be an array of real numbers, got "
                            f"{type(value).__name__} {value!r:.80}"
                            + (" (of dtype " + str(raw.dtype) + ")" if raw.ndim else ""))
        arr = raw.astype(float)
    if arr.ndim == 0:
        _finite_entry(name, float(arr), unit, positive_only)
        return arr
    if not np.all(np.isfinite(arr)):
        bad = arr[~np.isfinite(arr)].ravel()[0]
        raise ValueError(f"{name} contains {bad} {unit}".rstrip() + ": every entry must be finite")
    if positive_only and np.any(arr <= 0.0):
        bad = arr[arr <= 0.0].ravel()[0]
        raise ValueError(f"{name} contains {bad:.6g} {unit}".rstrip() + ": entries must be > 0")
    return arr


def complex_array(name: str, value, unit: str = "") -> np.ndarray:
    """A finite real or complex array, as given (booleans, strings, objects and ragged lists
    refused, naming ``name``); the complex counterpart of :func:`real_array`."""
    try:
        arr = np.asarray(value)
    except (TypeError, ValueError) as exc:  # ragged nested lists
        raise TypeError(f"{name} must be an array of real or complex numbers, got "
                        f"{value!r:.80}") from exc
    if arr.dtype.kind not in "iufc":
        raise TypeError(f"{name} must be an array of real or complex numbers, got "
                        f"{type(value).__name__} {value!r:.80}"
                        + (f" (of dtype {arr.dtype})" if arr.ndim else ""))
    if not np.all(np.isfinite(arr)):
        bad = arr[~np.isfinite(arr)].ravel()[0]
        raise ValueError(f"{name} contains {bad} {unit}".rstrip() + ": every entry must be finite")
    return arr
