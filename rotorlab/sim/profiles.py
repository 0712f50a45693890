"""Shaft-speed profiles: piecewise-linear speed against time."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _validate as v


@dataclass(frozen=True)
class SpeedProfile:
    """Shaft speed ω(t) in rad/s, linear between the breakpoints ``times`` (s, increasing,
    starting at 0) and ``speeds`` (rad/s, ≥ 0), constant after the last one."""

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
        """ω at times ``t`` (s), rad/s."""
        return np.interp(t, self.times, self.speeds)

    def angle(self, t):
        """Shaft angle θ(t) = ∫₀ᵗ ω dt (rad), exact for the piecewise-linear profile."""
        t = np.asarray(t, dtype=float)
        tk, wk = self.times, self.speeds
        slopes = np.append(np.diff(wk) / np.diff(tk), 0.0)  # constant after the last point
        start = self.breakpoint_angles
        i = np.clip(np.searchsorted(tk, t, side="right") - 1, 0, tk.size - 1)
        dt = t - tk[i]
        return start[i] + wk[i] * dt + 0.5 * slopes[i] * dt**2

    @property
    def breakpoint_angles(self) -> np.ndarray:
        """θ at every breakpoint (rad): the trapezoids of the linear speed summed in order."""
        tk, wk = self.times, self.speeds
        return np.concatenate([[0.0], np.cumsum(0.5 * (wk[1:] + wk[:-1]) * np.diff(tk))])

    @property
    def max_speed(self) -> float:
        return float(self.speeds.max())


def constant(speed: float) -> SpeedProfile:
    """A constant speed (rad/s)."""
    return SpeedProfile(np.array([0.0]), np.array([v.non_negative("speed", speed, "rad/s")]))


def runup(start: float, stop: float, duration: float) -> SpeedProfile:
    """A linear run-up (or run-down) from ``start`` to ``stop`` rad/s over ``duration`` s."""
    v.non_negative("start", start, "rad/s")
    v.non_negative("stop", stop, "rad/s")
    v.positive("duration", duration, "s")
    return SpeedProfile(np.array([0.0, duration]), np.array([start, stop], dtype=float))
