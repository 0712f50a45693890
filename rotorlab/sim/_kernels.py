"""All jitted code of the time simulation: plain float64 arrays in, no Python objects, no
callbacks inside the time loop (architecture.md). ``pack.py`` builds the arrays; the slow
obvious twin of every kernel is ``tests/naive.py``.

Parameter vector ``p`` (indices below), state vector (9,):
    [x, y, vx, vy, xh, yh, vxh, vyh, θ]  — inner ring / journal, housing (zero if absent),
    shaft angle θ (rad). Ball j sits at ψ_j = ψ₀ + k_cage θ + 2πj/Z.
Defects ``dfx`` (n, 4): [kind (0 outer, 1 inner, 2 ball), angle, width (m), depth (m)].
Waviness ``wav`` (n, 4): [place (0 outer, 1 inner), order, amplitude (m), phase (rad)].
Both are None for perfect races (a separate, faster compilation; see contacts_in_frame).
Speed profile: breakpoints ``tp`` (s) and ``wp`` (rad/s), linear between them.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

# Every kernel is compiled with error_model="numpy": division by zero gives inf/nan as in
# numpy instead of raising, which removes a branch from every division in the time loop.
# The wrappers check the result for non-finite values.

P_Z = 0          # number of balls
P_GAP = 1        # radial clearance P_d/2 (m)
P_K = 2          # ball load–deflection constant, both races in series (N/m^1.5)
P_CD = 3         # contact damping (N·s/m), acts only while in contact
P_M = 4          # journal / inner-ring mass (kg)
P_C = 5          # journal damping to ground (N·s/m)
P_KS = 6         # journal stiffness to ground (N/m), e.g. a soft parallel path
P_FX = 7         # constant load on the journal (N)
P_FY = 8
P_ME = 9         # unbalance mass × radius (kg·m)
P_UPH = 10       # unbalance phase (rad)
P_KCAGE = 11     # cage angle per shaft angle (includes slip)
P_KSPIN = 12     # ball spin angle (relative to the cage) per shaft angle
P_RB = 13        # ball radius (m)
P_RI = 14        # inner raceway radius (m)
P_RO = 15        # outer raceway radius (m)
P_HAS_H = 16     # 1.0 with a housing
P_MH = 17        # housing mass, stiffness and damping to ground
P_KHX = 18
P_KHY = 19
P_CHX = 20
P_CHY = 21
P_CAGE0 = 22     # cage angle at t = 0 (rad)
N_PARAMS = 23    # then cos(2πj/Z), j = 0 … Z−1, and sin(2πj/Z): p has N_PARAMS + 2Z entries

TWO_PI = 2.0 * math.pi


@njit(cache=True, error_model="numpy")
def _segment(t, tp):
    """Index of the profile segment that holds t (the last one past the end)."""
    n = tp.shape[0]
    if n == 1 or t >= tp[n - 1]:
        return n - 1
    i = 0
    while i < n - 2 and t >= tp[i + 1]:
        i += 1
    return i


@njit(cache=True, error_model="numpy")
def speed_at(t, tp, wp):
    """ω(t) and dω/dt of a piecewise-linear profile (constant after the last point)."""
    i = _segment(t, tp)
    if i == tp.shape[0] - 1:
        return wp[i], 0.0
    slope = (wp[i + 1] - wp[i]) / (tp[i + 1] - tp[i])
    return wp[i] + slope * (t - tp[i]), slope


@njit(cache=True, error_model="numpy")
def spall_drop(s, width, depth, radius):
    """How far a ball of ``radius`` dips at arc position ``s`` (m) into a spall of ``width``
    and ``depth``: limited by the nearer edge, R − √(R² − e²), and by the depth."""
    if s < 0.0 or s >= width:
        return 0.0
    e = s if s < width - s else width - s
    if e >= radius:
        return depth
    edge = radius - math.sqrt(radius * radius - e * e)
    return edge if edge < depth else depth


@njit(cache=True, error_model="numpy")
def _wrap(a):
    """a reduced to [0, 2π). floor, not %: fmod is several times slower and this runs for
    every ball, spall and stage."""
    a -= TWO_PI * math.floor(a / TWO_PI)
    return a if a < TWO_PI else 0.0


@njit(cache=True, error_model="numpy")
def profile_offsets(cage, theta, p, dfx, wav, out):
    """Loss of compression of every ball (m) into ``out`` (Z,): spalls dip, waviness adds
    (negative). Ball j sits at ψ_j = cage + 2πj/Z; θ is the shaft angle. All balls in one
    call: a call per ball costs more than the dips themselves."""
    n_balls = int(p[P_Z])
    pitch = TWO_PI / n_balls
    rb = p[P_RB]
    for j in range(n_balls):
        out[j] = 0.0
    for k in range(dfx.shape[0]):
        kind = int(dfx[k, 0])
        width = dfx[k, 2]
        depth = dfx[k, 3]
        if kind == 0:
            for j in range(n_balls):
                out[j] += spall_drop(p[P_RO] * _wrap(cage + j * pitch - dfx[k, 1]), width,
                                     depth, rb)
        elif kind == 1:
            for j in range(n_balls):
                out[j] += spall_drop(p[P_RI] * _wrap(cage + j * pitch - dfx[k, 1] - theta),
                                     width, depth, rb)
        else:  # on ball 0, turning with its spin, striking each race in turn
            beta = _wrap(dfx[k, 1] + p[P_KSPIN] * theta)
            out[0] += spall_drop(rb * beta, width, depth, rb)  # facing the outer race
            out[0] += spall_drop(rb * _wrap(beta - math.pi), width, depth, rb)  # the inner
    for k in range(wav.shape[0]):
        for j in range(n_balls):
            psi = cage + j * pitch
            angle = psi if wav[k, 0] == 0.0 else psi - theta
            out[j] -= wav[k, 2] * math.cos(wav[k, 1] * angle + wav[k, 3])


@njit(cache=True, error_model="numpy")
def contacts_in_frame(rx, ry, rvx, rvy, c, sn, p, off, q):
    """:func:`ball_contacts` with the cosine ``c`` and sine ``sn`` of the cage angle and the
    balls' profile offsets ``off`` (Z,) (from :func:`profile_offsets`; None for perfect
    races) given: an integrator whose stages share a time computes them once. ``off`` may
    be ``q`` itself. With ``off`` None numba compiles the offset away; the loop below has no
    call in it, which keeps it four times faster than with the profile computed inside."""
    n_balls = int(p[P_Z])
    gap = p[P_GAP]
    k = p[P_K]
    cd = p[P_CD]
    fx = 0.0
    fy = 0.0
    for j in range(n_balls):
        # ball j's direction from the cage's by the tabulated pitch angles: independent per
        # ball (rotating from ball to ball chains them, which is slower)
        cp = p[N_PARAMS + j]
        sp = p[N_PARAMS + n_balls + j]
        cj = c * cp - sn * sp
        sj = sn * cp + c * sp
        delta = rx * cj + ry * sj - gap
        if off is not None:
            delta -= off[j]
        f = 0.0
        if delta > 0.0:
            f = k * delta * math.sqrt(delta) + cd * (rvx * cj + rvy * sj)
            if f < 0.0:  # a contact can push, never pull
                f = 0.0
        q[j] = f
        fx -= f * cj
        fy -= f * sj
    return fx, fy


@njit(cache=True, error_model="numpy")
def ball_contacts(rx, ry, rvx, rvy, theta, p, dfx, wav, q):
    """Force (fx, fy) of the balls of one bearing (parameters ``p``, defects ``dfx``,
    waviness ``wav``, both None for perfect races) on the journal, for the journal's motion
    (rx, ry, rvx, rvy) relative to the outer ring and the shaft angle θ; the ball forces go
    to ``q`` (Z,)."""
    cage = p[P_CAGE0] + p[P_KCAGE] * theta
    c = math.cos(cage)
    sn = math.sin(cage)
    if dfx is None:
        return contacts_in_frame(rx, ry, rvx, rvy, c, sn, p, None, q)
    profile_offsets(cage, theta, p, dfx, wav, q)
    return contacts_in_frame(rx, ry, rvx, rvy, c, sn, p, q, q)


@njit(cache=True, error_model="numpy")
def rhs(t, s, p, tp, wp, dfx, wav, ds, q):
    """Time derivative ``ds`` (9,) of the state ``s`` and the ball forces ``q`` (Z,) in N.
    (The adaptive integrator's right-hand side; RK4 uses the fused :func:`integrate_rk4`.)"""
    w, wdot = speed_at(t, tp, wp)
    theta = s[8]
    fx, fy = ball_contacts(s[0] - s[4], s[1] - s[5], s[2] - s[6], s[3] - s[7], theta, p, dfx,
                           wav, q)
    fux, fuy = unbalance_force(p[P_ME], theta + p[P_UPH], w, wdot)
    ax, ay, axh, ayh = _accelerations(s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], fx, fy,
                                      fux, fuy, p)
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
def unbalance_force(me, angle, w, wdot):
    """Force (N) of a mass × radius ``me`` at ``angle`` on a shaft turning at ω, dω/dt."""
    if me == 0.0:
        return 0.0, 0.0
    ca = math.cos(angle)
    sa = math.sin(angle)
    return me * (w * w * ca + wdot * sa), me * (w * w * sa - wdot * ca)


@njit(cache=True, error_model="numpy")
def _accelerations(x, y, vx, vy, xh, yh, vxh, vyh, fx, fy, fux, fuy, p):
    """Journal and housing accelerations for ball forces (fx, fy) on the journal."""
    m = p[P_M]
    ax = (fx + p[P_FX] + fux - p[P_C] * vx - p[P_KS] * x) / m
    ay = (fy + p[P_FY] + fuy - p[P_C] * vy - p[P_KS] * y) / m
    if p[P_HAS_H] == 0.0:
        return ax, ay, 0.0, 0.0
    mh = p[P_MH]
    return (ax, ay, (-fx - p[P_KHX] * xh - p[P_CHX] * vxh) / mh,
            (-fy - p[P_KHY] * yh - p[P_CHY] * vyh) / mh)


@njit(cache=True, error_model="numpy")
def _store(i, s, ds, q, states, accel, forces):
    """Write sample i (time is the last axis) from ``s`` and its derivative ``ds``."""
    for m in range(9):
        states[m, i] = s[m]
    accel[0, i] = ds[2]
    accel[1, i] = ds[3]
    accel[2, i] = ds[6]
    accel[3, i] = ds[7]
    for j in range(q.shape[0]):
        forces[j, i] = q[j]


@njit(cache=True, error_model="numpy")
def _record(i, t, s, p, tp, wp, dfx, wav, ds, q, states, accel, forces):
    rhs(t, s, p, tp, wp, dfx, wav, ds, q)
    _store(i, s, ds, q, states, accel, forces)


@njit(cache=True, error_model="numpy")
def profile_angles(tp, wp):
    """∫₀^{tp[i]} ω dt at every breakpoint of the profile (rad)."""
    ap = np.zeros(tp.shape[0])
    for i in range(1, tp.shape[0]):
        ap[i] = ap[i - 1] + 0.5 * (wp[i] + wp[i - 1]) * (tp[i] - tp[i - 1])
    return ap


@njit(cache=True, error_model="numpy")
def motion_at(t, tp, wp, ap):
    """Shaft angle turned since t = 0 (rad), ω (rad/s) and dω/dt (rad/s²) at time t, exact
    for the piecewise-linear profile (``ap`` from :func:`profile_angles`)."""
    i = _segment(t, tp)
    dt = t - tp[i]
    if i == tp.shape[0] - 1:
        return ap[i] + wp[i] * dt, wp[i], 0.0
    slope = (wp[i + 1] - wp[i]) / (tp[i + 1] - tp[i])
    return ap[i] + (wp[i] + 0.5 * slope * dt) * dt, wp[i] + slope * dt, slope


@njit(cache=True, error_model="numpy")
def _frame(t, theta0, tp, wp, ap, p):
    """Everything the right-hand side needs that depends on time only: shaft angle, cage
    angle with its cosine and sine, and the unbalance force."""
    turned, w, wdot = motion_at(t, tp, wp, ap)
    theta = theta0 + turned
    cage = p[P_CAGE0] + p[P_KCAGE] * theta
    fux, fuy = unbalance_force(p[P_ME], theta + p[P_UPH], w, wdot)
    return theta, cage, math.cos(cage), math.sin(cage), fux, fuy


@njit(cache=True, error_model="numpy")
def _stage(x, y, vx, vy, xh, yh, vxh, vyh, c, sn, fux, fuy, p, off, q):
    fx, fy = contacts_in_frame(x - xh, y - yh, vx - vxh, vy - vyh, c, sn, p, off, q)
    return _accelerations(x, y, vx, vy, xh, yh, vxh, vyh, fx, fy, fux, fuy, p)


@njit(cache=True, error_model="numpy")
def integrate_rk4(s0, t_out, n_sub, p, tp, wp, dfx, wav, states, accel, forces):
    """Classical RK4 with ``n_sub`` equal steps between consecutive output times ``t_out``.
    Writes ``states`` (9, n_t), ``accel`` (4, n_t), ``forces`` (Z, n_t).

    The shaft angle is not integrated: the speed is prescribed, so θ(t) = θ₀ + ∫ω dt is
    known exactly at every stage time. Stages 2 and 3 share their time, so each step needs
    the cage's cosine and sine, the unbalance force and the profile offsets at two new
    times, not four, and the derivative evaluated for a sample (accelerations, ball forces)
    is the first stage of the next step: four contact evaluations per step. The state lives
    in local variables (the stages are fused; no array traffic inside a step)."""
    z = int(p[P_Z])
    if dfx is None:
        return _rk4_loop(s0, t_out, n_sub, p, tp, wp, dfx, wav, None, None, states, accel,
                         forces)
    return _rk4_loop(s0, t_out, n_sub, p, tp, wp, dfx, wav, np.empty(z), np.empty(z), states,
                     accel, forces)


@njit(cache=True, error_model="numpy")
def _rk4_loop(s0, t_out, n_sub, p, tp, wp, dfx, wav, off_m, off_1, states, accel, forces):
    """:func:`integrate_rk4`; ``off_m`` / ``off_1`` hold the profile offsets at the middle
    and the end of the step (None, None for perfect races)."""
    ap = profile_angles(tp, wp)
    theta0 = s0[8]
    x, y, vx, vy, xh, yh, vxh, vyh = s0[0], s0[1], s0[2], s0[3], s0[4], s0[5], s0[6], s0[7]
    q = np.empty(int(p[P_Z]))
    th1, cg1, c1, s1, ux1, uy1 = _frame(t_out[0], theta0, tp, wp, ap, p)
    if off_1 is not None:
        profile_offsets(cg1, th1, p, dfx, wav, off_1)
    ax1, ay1, axh1, ayh1 = _stage(x, y, vx, vy, xh, yh, vxh, vyh, c1, s1, ux1, uy1, p, off_1,
                                  q)
    n_t = t_out.shape[0]
    for i in range(n_t):
        if i > 0:
            h = (t_out[i] - t_out[i - 1]) / n_sub
            t = t_out[i - 1]
            for sub in range(n_sub):
                if sub > 0:
                    ax1, ay1, axh1, ayh1 = _stage(x, y, vx, vy, xh, yh, vxh, vyh, c1, s1, ux1,
                                                  uy1, p, off_1, q)
                thm, cgm, cm, sm, uxm, uym = _frame(t + 0.5 * h, theta0, tp, wp, ap, p)
                # the end of the last substep is the next output time itself
                t_end = t_out[i] if sub == n_sub - 1 else t + h
                th1, cg1, c1, s1, ux1, uy1 = _frame(t_end, theta0, tp, wp, ap, p)
                if off_m is not None:
                    profile_offsets(cgm, thm, p, dfx, wav, off_m)
                    profile_offsets(cg1, th1, p, dfx, wav, off_1)
                hh = 0.5 * h
                x2, y2, xh2, yh2 = x + hh * vx, y + hh * vy, xh + hh * vxh, yh + hh * vyh
                vx2, vy2 = vx + hh * ax1, vy + hh * ay1
                vxh2, vyh2 = vxh + hh * axh1, vyh + hh * ayh1
                ax2, ay2, axh2, ayh2 = _stage(x2, y2, vx2, vy2, xh2, yh2, vxh2, vyh2, cm, sm,
                                              uxm, uym, p, off_m, q)
                x3, y3, xh3, yh3 = x + hh * vx2, y + hh * vy2, xh + hh * vxh2, yh + hh * vyh2
                vx3, vy3 = vx + hh * ax2, vy + hh * ay2
                vxh3, vyh3 = vxh + hh * axh2, vyh + hh * ayh2
                ax3, ay3, axh3, ayh3 = _stage(x3, y3, vx3, vy3, xh3, yh3, vxh3, vyh3, cm, sm,
                                              uxm, uym, p, off_m, q)
                x4, y4, xh4, yh4 = x + h * vx3, y + h * vy3, xh + h * vxh3, yh + h * vyh3
                vx4, vy4 = vx + h * ax3, vy + h * ay3
                vxh4, vyh4 = vxh + h * axh3, vyh + h * ayh3
                ax4, ay4, axh4, ayh4 = _stage(x4, y4, vx4, vy4, xh4, yh4, vxh4, vyh4, c1, s1,
                                              ux1, uy1, p, off_1, q)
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
            ax1, ay1, axh1, ayh1 = _stage(x, y, vx, vy, xh, yh, vxh, vyh, c1, s1, ux1, uy1, p,
                                          off_1, q)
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


# Dormand–Prince 5(4) coefficients (Dormand & Prince 1980; Hairer, Nørsett & Wanner, Table 5.2)
_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
_A = np.array([
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [1 / 5, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3 / 40, 9 / 40, 0.0, 0.0, 0.0, 0.0],
    [44 / 45, -56 / 15, 32 / 9, 0.0, 0.0, 0.0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0.0, 0.0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0.0],
    [35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
])
_B5 = np.array([35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0.0])
_B4 = np.array([5179 / 57600, 0.0, 7571 / 16695, 393 / 640, -92097 / 339200, 187 / 2100,
                1 / 40])


@njit(cache=True, error_model="numpy")
def integrate_dopri5(s0, t_out, rtol, atol, h_min, p, tp, wp, dfx, wav, states, accel,
                     forces, stats):
    """Adaptive Dormand–Prince 5(4) with error control on the journal and housing states
    (the shaft angle is exact for a piecewise-linear speed and is left out of the norm).
    ``atol`` (9,) per state. Steps are clipped to land on every output time. Returns 0, or
    1 when the step size falls below ``h_min`` (the controller cannot meet the tolerance).
    ``stats`` receives (accepted steps, rejected steps, smallest step)."""
    n = s0.shape[0]
    s = s0.copy()
    ks = np.empty((7, n))
    tmp = np.empty(n)
    s5 = np.empty(n)
    q = np.empty(int(p[P_Z]))
    t = t_out[0]
    _record(0, t, s, p, tp, wp, dfx, wav, ks[0], q, states, accel, forces)
    rhs(t, s, p, tp, wp, dfx, wav, ks[0], q)
    h = (t_out[1] - t_out[0]) if t_out.shape[0] > 1 else 1e-6
    accepted = 0
    rejected = 0
    smallest = h
    for i in range(t_out.shape[0] - 1):
        t_end = t_out[i + 1]
        while t < t_end:
            if t + h > t_end:
                h = t_end - t
            for st in range(1, 7):
                for m in range(n):
                    acc = s[m]
                    for r in range(st):
                        acc += h * _A[st, r] * ks[r, m]
                    tmp[m] = acc
                rhs(t + _C[st] * h, tmp, p, tp, wp, dfx, wav, ks[st], q)
            err = 0.0
            for m in range(n):
                y5 = s[m]
                y4 = s[m]
                for r in range(7):
                    y5 += h * _B5[r] * ks[r, m]
                    y4 += h * _B4[r] * ks[r, m]
                s5[m] = y5
                if m < 8:
                    scale = atol[m] + rtol * max(abs(s[m]), abs(y5))
                    e = (y5 - y4) / scale
                    err += e * e
            err = math.sqrt(err / 8.0)
            if err <= 1.0:
                t += h
                for m in range(n):
                    s[m] = s5[m]
                    ks[0, m] = ks[6, m]  # first same as last
                accepted += 1
                factor = 5.0 if err == 0.0 else min(5.0, 0.9 * err ** -0.2)
            else:
                rejected += 1
                factor = max(0.2, 0.9 * err ** -0.2)
            h *= factor
            if h < smallest:
                smallest = h
            if h < h_min:
                stats[0] = accepted
                stats[1] = rejected
                stats[2] = smallest
                return 1
        _record(i + 1, t_end, s, p, tp, wp, dfx, wav, tmp, q, states, accel, forces)
    stats[0] = accepted
    stats[1] = rejected
    stats[2] = smallest
    return 0


# --- rotor on nonlinear ball bearings ---------------------------------------------------------
# Reduced rotor (Craig–Bampton): coordinates q (n,), the first 2·n_b of which are the
# physical translations (x, y) of the shaft at the bearings. State vector:
#   [q (n), q̇ (n), housing (4 per bearing: xh, yh, vxh, vyh), θ]
# Bearing parameters ``bp`` (n_b, N_PARAMS + 2·max Z) use the same indices as the bearing kernel
# (P_M unused; P_FX/P_FY are the housing's own weight); housing data in bp[:, P_HAS_H …].
# The ball contacts are :func:`contacts_in_frame`, the same as for one bearing. ``unb`` rows
# (length 6 + 2n), one per rotating or order force: [me (kg·m), phase (rad), order k,
# directional (0 or 1), cos α, sin α, then the reduced force shapes of a unit x and a unit y
# force at its node]. A row turns at k times the shaft angle with the force of an unbalance
# me at that speed, me·(kω)²; a directional row (a motor's pull through the belt) acts along
# α only, with the x component of that rotating force.


@njit(cache=True, error_model="numpy")
def _rotor_frame(t, theta0, tp, wp, ap, bp, unb, cs, sn, fu, dfx, wav, off):
    """Everything a rotor stage needs that depends on time only, written into ``cs``, ``sn``
    (n_b,: cosine and sine of each bearing's cage angle), ``fu`` (n_u, 2: each order force)
    and, with defects, ``off`` (n_b, Z: each ball's profile offset). Returns θ, ω."""
    turned, w, wdot = motion_at(t, tp, wp, ap)
    theta = theta0 + turned
    for b in range(bp.shape[0]):
        cage = bp[b, P_CAGE0] + bp[b, P_KCAGE] * theta
        cs[b] = math.cos(cage)
        sn[b] = math.sin(cage)
        if off is not None:
            profile_offsets(cage, theta, bp[b], dfx[b], wav, off[b])
    for u in range(unb.shape[0]):
        order = unb[u, 2]
        fx, fy = unbalance_force(unb[u, 0], order * theta + unb[u, 1], order * w, order * wdot)
        if unb[u, 3] != 0.0:  # directional: along α only
            fy = fx * unb[u, 5]
            fx = fx * unb[u, 4]
        fu[u, 0] = fx
        fu[u, 1] = fy
    return theta, w


@njit(cache=True, error_model="numpy")
def _rotor_stage(s, w, cs, sn, fu, off, acc, minv_f0, kd, cd, gd, pb, pu, bp, ds, fb, q):
    """Derivative ``ds`` of the rotor state ``s`` at a time whose frame is (ω, cs, sn, fu,
    off): q̈ = M⁻¹f₀ − (M⁻¹K) q − (M⁻¹C + ω M⁻¹G) q̇ + M⁻¹(bearing and order forces), the
    products with M⁻¹ formed once (``kd``, ``cd``, ``gd``, ``pb``, ``pu``). ``fb`` (n_b, 2)
    receives the bearing forces on the shaft; ``acc`` (n,) and ``q`` (Z,) are scratch."""
    n = kd.shape[0]
    n_b = bp.shape[0]
    h0 = 2 * n
    for i in range(n):
        a = minv_f0[i]
        for m in range(n):
            a -= kd[i, m] * s[m] + (cd[i, m] + w * gd[i, m]) * s[n + m]
        acc[i] = a
    for u in range(fu.shape[0]):
        fx = fu[u, 0]
        fy = fu[u, 1]
        for i in range(n):
            acc[i] += fx * pu[u, 0, i] + fy * pu[u, 1, i]
    for b in range(n_b):
        hx = s[h0 + 4 * b]
        hy = s[h0 + 4 * b + 1]
        hvx = s[h0 + 4 * b + 2]
        hvy = s[h0 + 4 * b + 3]
        rx = s[2 * b] - hx
        ry = s[2 * b + 1] - hy
        rvx = s[n + 2 * b] - hvx
        rvy = s[n + 2 * b + 1] - hvy
        if off is None:
            fx, fy = contacts_in_frame(rx, ry, rvx, rvy, cs[b], sn[b], bp[b], None, q)
        else:
            fx, fy = contacts_in_frame(rx, ry, rvx, rvy, cs[b], sn[b], bp[b], off[b], q)
        fb[b, 0] = fx
        fb[b, 1] = fy
        for i in range(n):
            acc[i] += fx * pb[i, 2 * b] + fy * pb[i, 2 * b + 1]
        if bp[b, P_HAS_H] != 0.0:
            mh = bp[b, P_MH]
            ds[h0 + 4 * b] = hvx
            ds[h0 + 4 * b + 1] = hvy
            ds[h0 + 4 * b + 2] = (-fx - bp[b, P_KHX] * hx - bp[b, P_CHX] * hvx
                                  + bp[b, P_FX]) / mh
            ds[h0 + 4 * b + 3] = (-fy - bp[b, P_KHY] * hy - bp[b, P_CHY] * hvy
                                  + bp[b, P_FY]) / mh
        else:
            for m in range(4):
                ds[h0 + 4 * b + m] = 0.0
    for i in range(n):
        ds[i] = s[n + i]
        ds[n + i] = acc[i]
    ds[2 * n + 4 * n_b] = w


@njit(cache=True, error_model="numpy")
def integrate_rotor(s0, theta0, t_out, n_sub, minv_f0, kd, cd, gd, pb, pu, unb, tp, wp, bp,
                    dfx, states, forces, housing_acc):
    """RK4 for the reduced rotor on its ball bearings, ``n_sub`` steps per output interval;
    stores the state (n_t, n_s), the bearing forces (n_t, n_b, 2) and the housing
    accelerations (n_t, n_b, 2) at every output time ``t_out``. As :func:`integrate_rk4`: the
    shaft angle is prescribed, θ(t) = ``theta0`` + ∫₀ᵗ ω dt (``theta0`` the angle at t = 0,
    so that a run continued from a later ``t_out[0]`` is the same arithmetic), stages 2 and 3
    share their time-only frame, and the sample's derivative is the next step's first stage.
    ``dfx`` (n_b, m, 4) the bearings' spalls, or None for perfect races (compiled apart)."""
    n_b = bp.shape[0]
    z = int(np.max(bp[:, P_Z]))
    if dfx is None:
        return _rotor_loop(s0, theta0, t_out, n_sub, minv_f0, kd, cd, gd, pb, pu, unb, tp, wp,
                           bp, dfx, None, None, states, forces, housing_acc)
    return _rotor_loop(s0, theta0, t_out, n_sub, minv_f0, kd, cd, gd, pb, pu, unb, tp, wp, bp,
                       dfx, np.zeros((n_b, z)), np.zeros((n_b, z)), states, forces,
                       housing_acc)


@njit(cache=True, error_model="numpy")
def _rotor_loop(s0, theta0, t_out, n_sub, minv_f0, kd, cd, gd, pb, pu, unb, tp, wp, bp, dfx,
                off_m, off_1, states, forces, housing_acc):
    n_s = s0.shape[0]
    n = kd.shape[0]
    n_b = bp.shape[0]
    n_u = unb.shape[0]
    ap = profile_angles(tp, wp)
    wav = np.zeros((0, 4))
    s = s0.copy()
    k1 = np.empty(n_s)
    k2 = np.empty(n_s)
    k3 = np.empty(n_s)
    k4 = np.empty(n_s)
    tmp = np.empty(n_s)
    acc = np.empty(n)
    fb = np.empty((n_b, 2))
    q = np.empty(int(np.max(bp[:, P_Z])))
    c1 = np.empty(n_b)
    s1 = np.empty(n_b)
    u1 = np.empty((n_u, 2))
    cm = np.empty(n_b)
    sm = np.empty(n_b)
    um = np.empty((n_u, 2))
    th1, w1 = _rotor_frame(t_out[0], theta0, tp, wp, ap, bp, unb, c1, s1, u1, dfx, wav, off_1)
    s[n_s - 1] = th1
    _rotor_stage(s, w1, c1, s1, u1, off_1, acc, minv_f0, kd, cd, gd, pb, pu, bp, k1, fb, q)
    for i in range(t_out.shape[0]):
        if i > 0:
            h = (t_out[i] - t_out[i - 1]) / n_sub
            t = t_out[i - 1]
            for sub in range(n_sub):
                if sub > 0:
                    _rotor_stage(s, w1, c1, s1, u1, off_1, acc, minv_f0, kd, cd, gd, pb, pu,
                                 bp, k1, fb, q)
                _, wm = _rotor_frame(t + 0.5 * h, theta0, tp, wp, ap, bp, unb, cm, sm, um,
                                       dfx, wav, off_m)
                t_end = t_out[i] if sub == n_sub - 1 else t + h
                th1, w1 = _rotor_frame(t_end, theta0, tp, wp, ap, bp, unb, c1, s1, u1, dfx,
                                       wav, off_1)
                for m in range(n_s):
                    tmp[m] = s[m] + 0.5 * h * k1[m]
                _rotor_stage(tmp, wm, cm, sm, um, off_m, acc, minv_f0, kd, cd, gd, pb, pu, bp,
                             k2, fb, q)
                for m in range(n_s):
                    tmp[m] = s[m] + 0.5 * h * k2[m]
                _rotor_stage(tmp, wm, cm, sm, um, off_m, acc, minv_f0, kd, cd, gd, pb, pu, bp,
                             k3, fb, q)
                for m in range(n_s):
                    tmp[m] = s[m] + h * k3[m]
                _rotor_stage(tmp, w1, c1, s1, u1, off_1, acc, minv_f0, kd, cd, gd, pb, pu, bp,
                             k4, fb, q)
                for m in range(n_s - 1):
                    s[m] += h / 6.0 * (k1[m] + 2.0 * k2[m] + 2.0 * k3[m] + k4[m])
                s[n_s - 1] = th1
                t += h
            _rotor_stage(s, w1, c1, s1, u1, off_1, acc, minv_f0, kd, cd, gd, pb, pu, bp, k1,
                         fb, q)
        for m in range(n_s):
            states[i, m] = s[m]
        for b in range(n_b):
            forces[i, b, 0] = fb[b, 0]
            forces[i, b, 1] = fb[b, 1]
            housing_acc[i, b, 0] = k1[2 * n + 4 * b + 2]
            housing_acc[i, b, 1] = k1[2 * n + 4 * b + 3]
    return 0


# numba's cache is not safe for two processes compiling different specialisations at once
# (the apps' kernels in a classroom server): every kernel above saves and loads under a lock.
from ._cache_lock import lock_caches  # noqa: E402 - after the kernels it changes

lock_caches(globals())
