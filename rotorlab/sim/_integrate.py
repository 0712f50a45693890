"""What every time-simulation kernel shares: the prescribed shaft motion, the force of a
mass turning with it, and the pieces of the integrators (RK4 stages, the Dormand–Prince
tableau and step control). Plain arrays, scalars and the structures of
:mod:`rotorlab.sim._params` in (docs/architecture.md). The slow obvious twins are in
``tests/naive.py`` (``speed``, ``shaft_angle``, ``rotating_force``, ``rk4``); the
Dormand–Prince tableau is checked against its order conditions in ``tests/test_sim.py``.

The shaft speed is prescribed, piecewise linear in time (:class:`~rotorlab.sim._params.
ShaftMotion`), so the shaft angle is never integrated: θ(t) = θ₀ + ∫₀ᵗ ω dt is exact at
every stage time.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

# Every kernel is compiled with error_model="numpy": division by zero gives inf/nan as in
# numpy instead of raising, which removes a branch from every division in the time loop.
# The wrappers check the results for non-finite values.


@njit(cache=True, error_model="numpy")
def _segment(t, times):
    """Index of the profile segment that holds t (the last one past the end)."""
    n = times.shape[0]
    if n == 1 or t >= times[n - 1]:
        return n - 1
    i = 0
    while i < n - 2 and t >= times[i + 1]:
        i += 1
    return i


@njit(cache=True, error_model="numpy")
def speed_at(t, motion):
    """ω(t) (rad/s) and dω/dt (rad/s²) of the :class:`ShaftMotion` ``motion``."""
    times, speeds = motion.times, motion.speeds
    i = _segment(t, times)
    if i == times.shape[0] - 1:
        return speeds[i], 0.0
    slope = (speeds[i + 1] - speeds[i]) / (times[i + 1] - times[i])
    return speeds[i] + slope * (t - times[i]), slope


@njit(cache=True, error_model="numpy")
def motion_at(t, motion):
    """Shaft angle turned since t = 0 (rad), ω (rad/s) and dω/dt (rad/s²) at time t (s),
    exact for the piecewise-linear speed of ``motion``."""
    times, speeds = motion.times, motion.speeds
    i = _segment(t, times)
    dt = t - times[i]
    if i == times.shape[0] - 1:
        return motion.angles[i] + speeds[i] * dt, speeds[i], 0.0
    slope = (speeds[i + 1] - speeds[i]) / (times[i + 1] - times[i])
    return motion.angles[i] + (speeds[i] + 0.5 * slope * dt) * dt, speeds[i] + slope * dt, slope


@njit(cache=True, error_model="numpy", inline="always")
def unbalance_force(mass_radius, angle, w, wdot):
    """Force (N) of a ``mass_radius`` (kg·m) at ``angle`` (rad) on a shaft turning at ω
    (rad/s) and accelerating at dω/dt (rad/s²): the centripetal and the tangential part."""
    if mass_radius == 0.0:
        return 0.0, 0.0
    ca = math.cos(angle)
    sa = math.sin(angle)
    return (mass_radius * (w * w * ca + wdot * sa),
            mass_radius * (w * w * sa - wdot * ca))


@njit(cache=True, error_model="numpy", inline="always")
def add_scaled(out, s, h, k):
    """``out`` = ``s`` + h·``k``: the state at which an RK stage is evaluated."""
    for m in range(out.shape[0]):
        out[m] = s[m] + h * k[m]


# Dormand–Prince 5(4) coefficients (Dormand & Prince 1980; Hairer, Nørsett & Wanner, Table 5.2)
DOPRI_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
DOPRI_A = np.array([
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [1 / 5, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3 / 40, 9 / 40, 0.0, 0.0, 0.0, 0.0],
    [44 / 45, -56 / 15, 32 / 9, 0.0, 0.0, 0.0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0.0, 0.0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0.0],
    [35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
])
DOPRI_B5 = np.array([35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0.0])
DOPRI_B4 = np.array([5179 / 57600, 0.0, 7571 / 16695, 393 / 640, -92097 / 339200,
                     187 / 2100, 1 / 40])


@njit(cache=True, error_model="numpy")
def dopri5_stage_state(s, h, ks, stage, out):
    """``out`` = the state at which Dormand–Prince stage ``stage`` (1 … 6) is evaluated,
    from the state ``s``, the step ``h`` (s) and the earlier stage derivatives ``ks``."""
    for m in range(s.shape[0]):
        acc = s[m]
        for r in range(stage):
            acc += h * DOPRI_A[stage, r] * ks[r, m]
        out[m] = acc


@njit(cache=True, error_model="numpy")
def dopri5_step(s, h, ks, rtol, atol, n_controlled, out):
    """The 5th-order solution into ``out`` and the RMS error of the embedded 4th-order
    one, relative to atol + rtol·|s| (``atol`` per state), over the first
    ``n_controlled`` states."""
    err = 0.0
    for m in range(s.shape[0]):
        y5 = s[m]
        y4 = s[m]
        for r in range(7):
            y5 += h * DOPRI_B5[r] * ks[r, m]
            y4 += h * DOPRI_B4[r] * ks[r, m]
        out[m] = y5
        if m < n_controlled:
            scale = atol[m] + rtol * max(abs(s[m]), abs(y5))
            e = (y5 - y4) / scale
            err += e * e
    return math.sqrt(err / n_controlled)


@njit(cache=True, error_model="numpy")
def dopri5_step_factor(err, accepted):
    """How much to grow or shrink the next step after a step of error ``err`` (≤ 1 is
    accepted): 0.9·err^(−1/5), at most ×5 after a success and at least ×0.2 after a
    failure."""
    if accepted:
        return 5.0 if err == 0.0 else min(5.0, 0.9 * err ** -0.2)
    return max(0.2, 0.9 * err ** -0.2)


# numba's cache is not safe for two processes compiling different specialisations at once,
# and it does not notice a change in a module a kernel calls into: lock_caches handles both
from ._cache_lock import lock_caches  # noqa: E402 - after the kernels it changes

lock_caches(globals())
