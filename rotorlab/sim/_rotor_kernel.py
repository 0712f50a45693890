"""The time-simulation kernel of a rotor on nonlinear ball bearings
(:func:`rotorlab.simulate_rotor`): the Craig–Bampton reduced rotor (:class:`RotorMatrices`,
n coordinates q whose first 2·n_b are the shaft's x, y at the bearings) on the ball
contacts of :mod:`~rotorlab.sim._contact`, each bearing's outer ring in its housing,
driven by order forces (unbalances, the drive motor) at a prescribed shaft speed.
Structures in :mod:`rotorlab.sim._params`; slow obvious twin ``tests/naive.py``
(``rotor_derivative``).

State (2n + 4 n_b + 1,): [q, q̇, then per bearing its housing's xh, yh, vxh, vyh, then θ].
M q̈ + (C + ωG) q̇ + K q = f₀ + (bearing forces at their coordinates) + (order forces);
m_h a_h = −F_b − k_h r_h − c_h v_h + (the housing's weight).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._contact import ball_forces, housing_acceleration, profile_offsets
from ._integrate import add_scaled, motion_at, unbalance_force


@njit(cache=True, error_model="numpy", inline="always")
def _rotor_frame(t, theta0, bearings, profiles, order_forces, motion, cs, sn, fu, offsets,
                 frame):
    """Everything a rotor stage needs that depends on time only, written into ``cs``, ``sn``
    (n_b,: cosine and sine of each bearing's cage angle), ``fu`` (n_u, 2: each order force,
    N) and, with defects, ``offsets[frame]`` (n_b, max Z: each ball's profile offset, m).
    Returns the shaft angle θ (rad) and speed ω (rad/s) at time t (s)."""
    turned, w, wdot = motion_at(t, motion)
    theta = theta0 + turned
    for b in range(len(bearings)):
        bearing = bearings[b]
        cage = bearing.cage_start + bearing.cage_ratio * theta
        cs[b] = math.cos(cage)
        sn[b] = math.sin(cage)
        if offsets is not None:  # None, like profiles, for perfect races: compiled away
            profile_offsets(cage, theta, bearing, profiles[b], offsets[frame, b])
    for u in range(order_forces.order.shape[0]):
        order = order_forces.order[u]
        fx, fy = unbalance_force(order_forces.mass_radius[u],
                                 order * theta + order_forces.phase[u], order * w, order * wdot)
        if order_forces.directional[u]:  # along α only
            fy = fx * order_forces.sin_angle[u]
            fx = fx * order_forces.cos_angle[u]
        fu[u, 0] = fx
        fu[u, 1] = fy
    return theta, w


@njit(cache=True, error_model="numpy", inline="always")
def _rotor_stage(s, w, cs, sn, fu, offsets, frame, rotor, bearings, order_forces, acc, ds, fb,
                 q):
    """Derivative ``ds`` of the rotor state ``s`` at a time whose frame is (ω, cs, sn, fu,
    offsets[frame]; ``offsets`` None for perfect races): q̈ = M⁻¹f₀ − (M⁻¹K) q − (M⁻¹C + ω M⁻¹G) q̇
    + M⁻¹(bearing and order forces). ``fb`` (n_b, 2) receives the bearing forces on the
    shaft (N); ``acc`` (n,) and ``q`` (max Z,) are scratch."""
    n = rotor.stiffness.shape[0]
    n_b = len(bearings)
    h0 = 2 * n
    for i in range(n):
        a = rotor.load_acceleration[i]
        for m in range(n):
            a -= (rotor.stiffness[i, m] * s[m]
                  + (rotor.damping[i, m] + w * rotor.gyroscopic[i, m]) * s[n + m])
        acc[i] = a
    for u in range(fu.shape[0]):
        fx = fu[u, 0]
        fy = fu[u, 1]
        for i in range(n):
            acc[i] += fx * order_forces.accel_x[u, i] + fy * order_forces.accel_y[u, i]
    for b in range(n_b):
        bearing = bearings[b]
        hx = s[h0 + 4 * b]
        hy = s[h0 + 4 * b + 1]
        hvx = s[h0 + 4 * b + 2]
        hvy = s[h0 + 4 * b + 3]
        rx = s[2 * b] - hx
        ry = s[2 * b + 1] - hy
        rvx = s[n + 2 * b] - hvx
        rvy = s[n + 2 * b + 1] - hvy
        if offsets is None:
            fx, fy = ball_forces(rx, ry, rvx, rvy, cs[b], sn[b], bearing, None, q)
        else:
            fx, fy = ball_forces(rx, ry, rvx, rvy, cs[b], sn[b], bearing, offsets[frame, b], q)
        fb[b, 0] = fx
        fb[b, 1] = fy
        for i in range(n):
            acc[i] += (fx * rotor.bearing_inverse_mass[i, 2 * b]
                       + fy * rotor.bearing_inverse_mass[i, 2 * b + 1])
        if bearing.housing.present:
            axh, ayh = housing_acceleration(bearing.housing, fx, fy, hx, hy, hvx, hvy)
            ds[h0 + 4 * b] = hvx
            ds[h0 + 4 * b + 1] = hvy
            ds[h0 + 4 * b + 2] = axh
            ds[h0 + 4 * b + 3] = ayh
        else:
            for m in range(4):
                ds[h0 + 4 * b + m] = 0.0
    for i in range(n):
        ds[i] = s[n + i]
        ds[n + i] = acc[i]
    ds[2 * n + 4 * n_b] = w


@njit(cache=True, error_model="numpy")
def integrate_rotor(s0, theta0, t_out, first, last, n_sub, rotor, bearings, profiles,
                    order_forces, motion, offsets, states, forces, housing_acc):
    """RK4 for the reduced rotor on its ball bearings from the state ``s0`` at
    ``t_out[first]`` to ``t_out[last]`` (s), ``n_sub`` steps per output interval; writes
    samples ``first`` … ``last`` of the state ``states`` (n_s, n_t), the bearing forces on
    the shaft ``forces`` (n_b, 2, n_t) in N and the housing accelerations ``housing_acc``
    (n_b, 2, n_t) in m/s². ``bearings`` is a tuple of :class:`BearingParams`, ``profiles``
    a tuple of their :class:`RaceProfile`; ``offsets`` (2, n_b, max Z) receives the balls'
    profile offsets at the middle (row 0) and the end (row 1) of each step. For perfect
    races both are None, and numba compiles the kernel without the profile
    code (the caller chooses: numba would compile both branches of a test here).

    As :func:`rotorlab.sim._bearing_kernel.integrate_rk4`: the shaft angle is prescribed,
    θ(t) = ``theta0`` + ∫₀ᵗ ω dt (``theta0`` the angle at t = 0, so that a run continued
    from a later sample is the same arithmetic), stages 2 and 3 share their time-only
    frame, and the derivative at the end of a step is the next step's first stage and, at
    an output time, the sample's accelerations and forces. The stage and the frame are
    inlined (as separate functions they made the run-up 1.6 times slower), each at one call
    site in the step: numba copies an inlined function into every place that calls it, and
    five copies of the stage took twice as long to compile as the whole kernel does now."""
    n_s = s0.shape[0]
    n = rotor.stiffness.shape[0]
    n_b = len(bearings)
    n_u = order_forces.order.shape[0]
    z = 0
    for b in range(n_b):
        z = max(z, bearings[b].pitch_cos.shape[0])
    s = s0.copy()
    ks = np.empty((4, n_s))  # the derivatives of the four stages
    tmp = np.empty(n_s)
    acc = np.empty(n)
    fb = np.empty((n_b, 2))
    q = np.empty(z)
    # the time-only frames: row 0 the middle of a step, row 1 its end
    cs = np.empty((2, n_b))
    sn = np.empty((2, n_b))
    fu = np.empty((2, n_u, 2))
    speed = np.empty(2)
    theta_end = 0.0
    h = 0.0
    t = t_out[first]
    # step "-1" evaluates the first sample's derivative only; each later step evaluates
    # its frames, its three inner stages and the derivative at its end (the next step's
    # first stage), each at one call site
    i = first
    sub = -1
    while i <= last:
        if sub >= 0:
            h = (t_out[i] - t_out[i - 1]) / n_sub
            t = t_out[i - 1] + sub * h
        for f in range(0 if sub >= 0 else 1, 2):
            if f == 0:
                t_f = t + 0.5 * h
            else:  # the end of the last substep is the output time itself
                t_f = t_out[i] if sub < 0 or sub == n_sub - 1 else t + h
            theta_f, w_f = _rotor_frame(t_f, theta0, bearings, profiles, order_forces, motion,
                                        cs[f], sn[f], fu[f], offsets, f)
            speed[f] = w_f
            if f == 1:
                theta_end = theta_f
        for stage in range(1 if sub >= 0 else 4, 5):
            if stage < 4:  # s + c·h·k at stage 2, 3, 4: c = 1/2, 1/2, 1
                add_scaled(tmp, s, (0.5 if stage < 3 else 1.0) * h, ks[stage - 1])
                point = tmp
            else:  # the step's end: the new state, and its derivative is the next k1
                if sub >= 0:
                    for m in range(n_s - 1):  # the shaft angle is not integrated
                        s[m] += h / 6.0 * (ks[0, m] + 2.0 * ks[1, m] + 2.0 * ks[2, m]
                                           + ks[3, m])
                s[n_s - 1] = theta_end
                point = s
            f = 0 if stage < 3 else 1
            _rotor_stage(point, speed[f], cs[f], sn[f], fu[f], offsets, f, rotor, bearings,
                         order_forces, acc, ks[stage % 4], fb, q)
        if sub < 0 or sub == n_sub - 1:  # an output time: record it, go to the next
            sub = 0 if sub < 0 else sub
            record = True
        else:
            sub += 1
            record = False
        if not record:
            continue
        for m in range(n_s):
            states[m, i] = s[m]
        for b in range(n_b):
            forces[b, 0, i] = fb[b, 0]
            forces[b, 1, i] = fb[b, 1]
            housing_acc[b, 0, i] = ks[0, 2 * n + 4 * b + 2]
            housing_acc[b, 1, i] = ks[0, 2 * n + 4 * b + 3]
        i += 1
        sub = 0
    return 0


# numba's cache is not safe for two processes compiling different specialisations at once,
# and it does not notice a change in a module a kernel calls into: lock_caches handles both
from ._cache_lock import lock_caches  # noqa: E402 - after the kernels it changes

lock_caches(globals())
