"""The time-simulation kernel of one ball bearing (:func:`rotorlab.simulate_bearing`): a
journal (the inner ring) on the ball contacts of :mod:`~rotorlab.sim._contact`, its outer
ring fixed or in a housing, under a constant load and an unbalance, at a prescribed shaft
speed. Structures in :mod:`rotorlab.sim._params`; slow obvious twin ``tests/naive.py``
(``derivative`` and ``rk4``).

State (9,): [x, y, vx, vy, xh, yh, vxh, vyh, θ]: the journal's displacement (m) and
velocity (m/s), the housing's (zero without one), and the shaft angle θ (rad).
The right-hand side: m a = F_balls + F_load + F_unbalance − c v − k r for the journal,
m_h a_h = −F_balls − k_h r_h − c_h v_h for the housing.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._contact import ball_forces, housing_acceleration, profile_offsets
from ._integrate import (
    DOPRI_C,
    dopri5_stage_state,
    dopri5_step,
    dopri5_step_factor,
    motion_at,
    speed_at,
    unbalance_force,
)

N_STATES = 9
#: the states the adaptive integrator's error control covers: all but the shaft angle,
#: which is exact for a piecewise-linear speed
N_CONTROLLED = 8


@njit(cache=True, error_model="numpy", inline="always")
def _accelerations(x, y, vx, vy, xh, yh, vxh, vyh, fx, fy, fux, fuy, journal, housing):
    """Journal and housing accelerations (m/s²) for the ball forces (fx, fy) and the
    unbalance force (fux, fuy) on the journal (N)."""
    ax = (fx + journal.load_x + fux - journal.damping * vx - journal.stiffness * x) / journal.mass
    ay = (fy + journal.load_y + fuy - journal.damping * vy - journal.stiffness * y) / journal.mass
    if not housing.present:
        return ax, ay, 0.0, 0.0
    axh, ayh = housing_acceleration(housing, fx, fy, xh, yh, vxh, vyh)
    return ax, ay, axh, ayh


@njit(cache=True, error_model="numpy")
def rhs(t, s, journal, bearing, profile, motion, ds, q):
    """Time derivative ``ds`` (9,) of the state ``s`` at time t (s), and the ball forces
    ``q`` (Z,) in N: the adaptive integrator's right-hand side (RK4 uses the fused
    :func:`integrate_rk4`). The shaft angle is the state's own, s[8]."""
    w, wdot = speed_at(t, motion)
    theta = s[8]
    cage = bearing.cage_start + bearing.cage_ratio * theta
    c = math.cos(cage)
    sn = math.sin(cage)
    rx, ry, rvx, rvy = s[0] - s[4], s[1] - s[5], s[2] - s[6], s[3] - s[7]
    if profile is None:
        fx, fy = ball_forces(rx, ry, rvx, rvy, c, sn, bearing, None, q)
    else:
        profile_offsets(cage, theta, bearing, profile, q)
        fx, fy = ball_forces(rx, ry, rvx, rvy, c, sn, bearing, q, q)
    fux, fuy = unbalance_force(journal.unbalance, theta + journal.unbalance_phase, w, wdot)
    ax, ay, axh, ayh = _accelerations(s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], fx, fy,
                                      fux, fuy, journal, bearing.housing)
    ds[0] = s[2]
    ds[1] = s[3]
    ds[2] = ax
    ds[3] = ay
    ds[4] = s[6]
    ds[5] = s[7]
    ds[6] = axh
    ds[7] = ayh
    ds[8] = w


@njit(cache=True, error_model="numpy")
def _record(i, t, s, journal, bearing, profile, motion, ds, q, states, accel, forces):
    """Write sample i (time is the last axis) of the state ``s`` at time t, with its
    accelerations and ball forces from the right-hand side."""
    rhs(t, s, journal, bearing, profile, motion, ds, q)
    for m in range(N_STATES):
        states[m, i] = s[m]
    accel[0, i] = ds[2]
    accel[1, i] = ds[3]
    accel[2, i] = ds[6]
    accel[3, i] = ds[7]
    for j in range(q.shape[0]):
        forces[j, i] = q[j]


@njit(cache=True, error_model="numpy")
def _frame(t, theta0, journal, bearing, motion):
    """Everything a stage needs that depends on time only: the shaft angle θ (rad), the
    cage angle with its cosine and sine, and the unbalance force (N)."""
    turned, w, wdot = motion_at(t, motion)
    theta = theta0 + turned
    cage = bearing.cage_start + bearing.cage_ratio * theta
    fux, fuy = unbalance_force(journal.unbalance, theta + journal.unbalance_phase, w, wdot)
    return theta, cage, math.cos(cage), math.sin(cage), fux, fuy


@njit(cache=True, error_model="numpy", inline="always")
def _stage(x, y, vx, vy, xh, yh, vxh, vyh, c, sn, fux, fuy, journal, bearing, offsets, q):
    """The accelerations at one RK4 stage, whose time-only frame is (c, sn, fux, fuy) and
    the balls' profile ``offsets`` (None for perfect races)."""
    fx, fy = ball_forces(x - xh, y - yh, vx - vxh, vy - vyh, c, sn, bearing, offsets, q)
    return _accelerations(x, y, vx, vy, xh, yh, vxh, vyh, fx, fy, fux, fuy, journal,
                          bearing.housing)


@njit(cache=True, error_model="numpy", inline="always")
def _stage_state(x, y, vx, vy, xh, yh, vxh, vyh, rx, ry, rvx, rvy, rxh, ryh, rvxh, rvyh, h):
    """The state s + h·k at which an RK4 stage is evaluated: the journal's and the
    housing's displacements and velocities (x … vyh), each moved by h times its rate in
    the earlier stage's derivative k (rx … rvyh)."""
    return (x + h * rx, y + h * ry, vx + h * rvx, vy + h * rvy, xh + h * rxh, yh + h * ryh,
            vxh + h * rvxh, vyh + h * rvyh)


@njit(cache=True, error_model="numpy")
def integrate_rk4(s0, t_out, n_sub, journal, bearing, profile, motion, offsets_mid,
                  offsets_end, states, accel, forces):
    """Classical RK4 from the state ``s0`` (9,) with ``n_sub`` equal steps between
    consecutive output times ``t_out`` (s) for the :class:`Journal`, the
    :class:`BearingParams`, its :class:`RaceProfile` and the :class:`ShaftMotion`; the
    balls' profile offsets at the middle and the end of each step go to ``offsets_mid``,
    ``offsets_end`` (Z,). For perfect races the profile and both are None, and numba
    compiles the kernel without the profile code (the caller chooses: numba would compile
    both branches of a test here). Writes ``states`` (9, n_t), ``accel`` (4, n_t: journal
    x, y, housing x, y in m/s²) and ``forces`` (Z, n_t) in N.

    The shaft angle is not integrated: θ(t) = θ₀ + ∫ω dt is known exactly at every stage
    time. Stages 2 and 3 share their time, so each step needs the cage's cosine and sine,
    the unbalance force and the profile offsets at two new times, not four, and the
    derivative evaluated for a sample (accelerations, ball forces) is the first stage of
    the next step: four contact evaluations per step. The state lives in local variables
    (the stages are inlined; no array traffic inside a step)."""
    theta0 = s0[8]
    x, y, vx, vy, xh, yh, vxh, vyh = s0[0], s0[1], s0[2], s0[3], s0[4], s0[5], s0[6], s0[7]
    q = np.empty(bearing.pitch_cos.shape[0])
    th1, cg1, c1, s1, ux1, uy1 = _frame(t_out[0], theta0, journal, bearing, motion)
    if offsets_end is not None:
        profile_offsets(cg1, th1, bearing, profile, offsets_end)
    ax1, ay1, axh1, ayh1 = _stage(x, y, vx, vy, xh, yh, vxh, vyh, c1, s1, ux1, uy1, journal,
                                  bearing, offsets_end, q)
    for i in range(t_out.shape[0]):
        if i > 0:
            h = (t_out[i] - t_out[i - 1]) / n_sub
            t = t_out[i - 1]
            for sub in range(n_sub):
                if sub > 0:
                    ax1, ay1, axh1, ayh1 = _stage(x, y, vx, vy, xh, yh, vxh, vyh, c1, s1, ux1,
                                                  uy1, journal, bearing, offsets_end, q)
                thm, cgm, cm, sm, uxm, uym = _frame(t + 0.5 * h, theta0, journal, bearing,
                                                    motion)
                # the end of the last substep is the next output time itself
                t_end = t_out[i] if sub == n_sub - 1 else t + h
                th1, cg1, c1, s1, ux1, uy1 = _frame(t_end, theta0, journal, bearing, motion)
                if offsets_mid is not None:
                    profile_offsets(cgm, thm, bearing, profile, offsets_mid)
                    profile_offsets(cg1, th1, bearing, profile, offsets_end)
                hh = 0.5 * h
                x2, y2, vx2, vy2, xh2, yh2, vxh2, vyh2 = _stage_state(
                    x, y, vx, vy, xh, yh, vxh, vyh, vx, vy, ax1, ay1, vxh, vyh, axh1, ayh1, hh)
                ax2, ay2, axh2, ayh2 = _stage(x2, y2, vx2, vy2, xh2, yh2, vxh2, vyh2, cm, sm,
                                              uxm, uym, journal, bearing, offsets_mid, q)
                x3, y3, vx3, vy3, xh3, yh3, vxh3, vyh3 = _stage_state(
                    x, y, vx, vy, xh, yh, vxh, vyh, vx2, vy2, ax2, ay2, vxh2, vyh2, axh2, ayh2, hh)
                ax3, ay3, axh3, ayh3 = _stage(x3, y3, vx3, vy3, xh3, yh3, vxh3, vyh3, cm, sm,
                                              uxm, uym, journal, bearing, offsets_mid, q)
                x4, y4, vx4, vy4, xh4, yh4, vxh4, vyh4 = _stage_state(
                    x, y, vx, vy, xh, yh, vxh, vyh, vx3, vy3, ax3, ay3, vxh3, vyh3, axh3, ayh3, h)
                ax4, ay4, axh4, ayh4 = _stage(x4, y4, vx4, vy4, xh4, yh4, vxh4, vyh4, c1, s1,
                                              ux1, uy1, journal, bearing, offsets_end, q)
                h6 = h / 6.0
                x += h6 * (vx + 2.0 * vx2 + 2.0 * vx3 + vx4)
                y += h6 * (vy + 2.0 * vy2 + 2.0 * vy3 + vy4)
                xh += h6 * (vxh + 2.0 * vxh2 + 2.0 * vxh3 + vxh4)
                yh += h6 * (vyh + 2.0 * vyh2 + 2.0 * vyh3 + vyh4)
                vx += h6 * (ax1 + 2.0 * ax2 + 2.0 * ax3 + ax4)
                vy += h6 * (ay1 + 2.0 * ay2 + 2.0 * ay3 + ay4)
                vxh += h6 * (axh1 + 2.0 * axh2 + 2.0 * axh3 + axh4)
                vyh += h6 * (ayh1 + 2.0 * ayh2 + 2.0 * ayh3 + ayh4)
                t += h
            # the sample's derivative, reused as the first stage of the next step
            ax1, ay1, axh1, ayh1 = _stage(x, y, vx, vy, xh, yh, vxh, vyh, c1, s1, ux1, uy1,
                                          journal, bearing, offsets_end, q)
        states[0, i] = x
        states[1, i] = y
        states[2, i] = vx
        states[3, i] = vy
        states[4, i] = xh
        states[5, i] = yh
        states[6, i] = vxh
        states[7, i] = vyh
        states[8, i] = th1
        accel[0, i] = ax1
        accel[1, i] = ay1
        accel[2, i] = axh1
        accel[3, i] = ayh1
        for j in range(q.shape[0]):
            forces[j, i] = q[j]
    return 0


@njit(cache=True, error_model="numpy")
def integrate_dopri5(s0, t_out, rtol, atol, h_min, journal, bearing, profile, motion, states,
                     accel, forces, stats):
    """Adaptive Dormand–Prince 5(4) from ``s0`` (9,) with error control on the journal and
    housing states (``atol`` (9,) per state, ``rtol``), writing the same arrays as
    :func:`integrate_rk4` at the output times ``t_out`` (s). Steps are clipped to land on
    every output time. Returns 0, or 1 when the step size falls below ``h_min`` (s: the
    controller cannot meet the tolerance). ``stats`` receives (accepted steps, rejected
    steps, smallest step in s)."""
    s = s0.copy()
    ks = np.empty((7, N_STATES))
    tmp = np.empty(N_STATES)
    s5 = np.empty(N_STATES)
    q = np.empty(bearing.pitch_cos.shape[0])
    t = t_out[0]
    _record(0, t, s, journal, bearing, profile, motion, ks[0], q, states, accel, forces)
    rhs(t, s, journal, bearing, profile, motion, ks[0], q)
    h = (t_out[1] - t_out[0]) if t_out.shape[0] > 1 else 1e-6
    accepted = 0
    rejected = 0
    smallest = h
    for i in range(t_out.shape[0] - 1):
        t_end = t_out[i + 1]
        while t < t_end:
            if t + h > t_end:
                h = t_end - t
            for stage in range(1, 7):
                dopri5_stage_state(s, h, ks, stage, tmp)
                rhs(t + DOPRI_C[stage] * h, tmp, journal, bearing, profile, motion, ks[stage],
                    q)
            err = dopri5_step(s, h, ks, rtol, atol, N_CONTROLLED, s5)
            if err <= 1.0:
                t += h
                for m in range(N_STATES):
                    s[m] = s5[m]
                    ks[0, m] = ks[6, m]  # first same as last
                accepted += 1
            else:
                rejected += 1
            h *= dopri5_step_factor(err, err <= 1.0)
            if h < smallest:
                smallest = h
            if h < h_min:
                stats[0] = accepted
                stats[1] = rejected
                stats[2] = smallest
                return 1
        _record(i + 1, t_end, s, journal, bearing, profile, motion, tmp, q, states, accel,
                forces)
    stats[0] = accepted
    stats[1] = rejected
    stats[2] = smallest
    return 0


# numba's cache is not safe for two processes compiling different specialisations at once,
# and it does not notice a change in a module a kernel calls into: lock_caches handles both
from ._cache_lock import lock_caches  # noqa: E402 - after the kernels it changes

lock_caches(globals())
