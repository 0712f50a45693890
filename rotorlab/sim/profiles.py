"""Shaft-speed profiles: piecewise-linear speed against time."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _validate as v


@dataclass(frozen=True)
class SpeedProfile:
    """Piecewise-linear shaft speed ω(t) against time.

    Linear between the breakpoints (``times``, ``speeds``), constant after the last one.
    :func:`constant` and :func:`runup` make the common ones.

    Parameters
    ----------
    times : array_like
        (n,) breakpoint times, s, finite, strictly increasing, starting at exactly 0; n ≥ 1.
    speeds : array_like
        (n,) shaft speed at the breakpoints, rad/s, finite and ≥ 0.

    Raises
    ------
    TypeError
        If ``times`` or ``speeds`` is not an array of real numbers.
    ValueError
        If they are not 1-D arrays of equal, non-zero length, hold a non-finite entry,
        ``times`` does not start at 0 or is not strictly increasing, or a speed is < 0.
    """

    times: np.ndarray
    speeds: np.ndarray

    def __post_init__(self):
        t = v.real_array("times", self.times, "s")
        w = v.real_array("speeds", self.speeds, "rad/s")
        if t.ndim != 1 or t.shape != w.shape or t.size == 0:
            raise ValueError("times and speeds must be 1-D arrays of equal, non-zero length")
        if t[0] != 0.0:
            raise ValueError(f"times[0]={t[0]:.6g} s: a speed profile starts at t = 0")
        if np.any(np.diff(t) <= 0):
            raise ValueError("times must be strictly increasing (a non-monotonic profile)")
        if np.any(w < 0):
            raise ValueError(f"speeds contains {w[w < 0][0]:.6g} rad/s: speeds must be >= 0")
        object.__setattr__(self, "times", t)
        object.__setattr__(self, "speeds", w)

    def speed(self, t):
        """Shaft speed ω at given times.

        Parameters
        ----------
        t : float or array_like
            Times, s (not checked); before 0 the first speed, after the last breakpoint the
            last.

        Returns
        -------
        float or ndarray
            ω(t), rad/s, the shape of ``t``.
        """
        return np.interp(t, self.times, self.speeds)

    def angle(self, t):
        """Shaft angle θ(t) = ∫₀ᵗ ω dt, exact for the piecewise-linear profile.

        Parameters
        ----------
        t : float or array_like
            Times, s, meant to be ≥ 0 (not checked: before 0 the first segment is
            extrapolated).

        Returns
        -------
        float or ndarray
            θ(t), rad, the shape of ``t``; θ(0) = 0.
        """
        t = np.asarray(t, dtype=float)
        tk, wk = self.times, self.speeds
        slopes = np.append(np.diff(wk) / np.diff(tk), 0.0)  # constant after the last point
        start = self.breakpoint_angles
        i = np.clip(np.searchsorted(tk, t, side="right") - 1, 0, tk.size - 1)
        dt = t - tk[i]
        return start[i] + wk[i] * dt + 0.5 * slopes[i] * dt**2

    @property
    def breakpoint_angles(self) -> np.ndarray:
        """(n,) θ at every breakpoint, rad: the trapezoids of the linear speed summed in order."""
        tk, wk = self.times, self.speeds
        return np.concatenate([[0.0], np.cumsum(0.5 * (wk[1:] + wk[:-1]) * np.diff(tk))])

    @property
    def max_speed(self) -> float:
        """The highest speed of the profile, rad/s."""
        return float(self.speeds.max())


def constant(speed: float) -> SpeedProfile:
    """A constant shaft speed.

    Parameters
    ----------
    speed : float
        Shaft speed, rad/s, finite and ≥ 0.

    Returns
    -------
    SpeedProfile
        One breakpoint (t = 0, ``speed``): it has no length of its own, so
        :func:`simulate_rotor` needs a ``duration`` with it.

    Raises
    ------
    TypeError, ValueError
        If ``speed`` is not a finite real number ≥ 0.
    """
    return SpeedProfile(np.array([0.0]), np.array([v.non_negative("speed", speed, "rad/s")]))


def runup(start: float, stop: float, duration: float) -> SpeedProfile:
    """A linear run-up (or run-down) between two speeds.

    Parameters
    ----------
    start : float
        Speed at t = 0, rad/s, finite and ≥ 0.
    stop : float
        Speed at t = ``duration`` (and constant after it), rad/s, finite and ≥ 0.
    duration : float
        Length of the ramp, s, finite and > 0.

    Returns
    -------
    SpeedProfile
        Two breakpoints, (0, ``start``) and (``duration``, ``stop``).

    Raises
    ------
    TypeError, ValueError
        If an argument is not a finite real number in its range.
    """
    v.non_negative("start", start, "rad/s")
    v.non_negative("stop", stop, "rad/s")
    v.positive("duration", duration, "s")
    return SpeedProfile(np.array([0.0, duration]), np.array([start, stop], dtype=float))
