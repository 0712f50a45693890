"""Slow, obvious twins of the numba kernels of rotorlab/sim: the bearing kernel
(_bearing_kernel.py: ``derivative``), the rotor kernel (_rotor_kernel.py:
``rotor_derivative``), the contact law they share (_contact.py: ``ball_forces``) and the
prescribed shaft motion (_integrate.py: ``speed``, ``shaft_angle``), integrated by a plain
``rk4``. Written from the physics in the kernels' docstrings, not from their code: plain
Python and numpy, one ball at a time with its own cos/sin, the rotor's accelerations by
solving M q̈ = f at every stage. Models are dicts of physical parameters (see
``ball_model``). The kernels must match them to rounding."""

import math

import numpy as np

import rotorlab as rl


def speed(t, tp, wp):
    """ω(t) and dω/dt of the speed linear between the breakpoints (tp, wp), constant after."""
    if len(tp) == 1 or t >= tp[-1]:
        return wp[-1], 0.0
    for i in range(len(tp) - 1):
        if tp[i] <= t < tp[i + 1]:
            slope = (wp[i + 1] - wp[i]) / (tp[i + 1] - tp[i])
            return wp[i] + slope * (t - tp[i]), slope
    return wp[0], 0.0


def shaft_angle(t, tp, wp):
    """θ(t) = ∫₀ᵗ ω dt for the piecewise-linear speed: whole trapezoids, then the part."""
    angle = 0.0
    for i in range(len(tp) - 1):
        if t <= tp[i + 1]:
            w_t = speed(t, tp, wp)[0]
            return angle + 0.5 * (wp[i] + w_t) * (t - tp[i])
        angle += 0.5 * (wp[i] + wp[i + 1]) * (tp[i + 1] - tp[i])
    return angle + wp[-1] * (t - tp[-1])


def dip(s, width, depth, radius):
    """Ball of radius R at arc s in a spall of width w: limited by the nearer edge."""
    if not 0.0 <= s < width:
        return 0.0
    edge_distance = min(s, width - s)
    if edge_distance >= radius:
        return depth
    return min(depth, radius - math.sqrt(radius**2 - edge_distance**2))


def rotating_force(me, angle, w, wdot):
    """Force of a mass × radius ``me`` at ``angle`` on a shaft turning at ω, accelerating at
    dω/dt: centripetal me·ω² outwards plus tangential me·dω/dt behind the mass."""
    outward = (math.cos(angle), math.sin(angle))
    behind = (math.sin(angle), -math.cos(angle))
    return (me * (w**2 * outward[0] + wdot * behind[0]),
            me * (w**2 * outward[1] + wdot * behind[1]))


def ball_model(bearing, *, c_contact, slip=0.0, spalls=(), waviness=(), cage0=0.0):
    """The balls of ``bearing`` (a rotorlab.BallBearing) from its geometry: Z balls carried
    by the cage (cage angle per shaft angle (1 − γ)/2, outer ring fixed, less the slip),
    spinning at −d_m/(2D)(1 − γ²) per shaft angle, pressed with K δ^1.5 (rl.ball_stiffness)
    beyond half the clearance, damped by ``c_contact`` N·s/m while in contact."""
    gamma = bearing.ball_diameter * math.cos(bearing.contact_angle) / bearing.pitch_diameter
    return dict(
        Z=bearing.n_balls, gap=bearing.clearance / 2, K=rl.ball_stiffness(bearing),
        c_contact=c_contact, cage0=cage0, k_cage=(1 - gamma) / 2 * (1 - slip),
        k_spin=-bearing.pitch_diameter / (2 * bearing.ball_diameter) * (1 - gamma**2)
        * (1 - slip),
        r_b=bearing.ball_diameter / 2, r_i=bearing.inner_race_diameter / 2,
        r_o=bearing.outer_race_diameter / 2,
        spalls=[(s.place, s.angle, s.width, s.depth) for s in spalls],
        waviness=[(w.place, n, a, p) for w in waviness
                  for n, a, p in zip(w.orders, w.amplitudes, w.phases, strict=True)])


def ball_forces(balls, theta, r, v):
    """Force (fx, fy) of the balls (``ball_model``) on the journal at the shaft angle θ,
    for the journal's displacement ``r`` and velocity ``v`` relative to the outer ring, and
    the force of each ball."""
    z = balls["Z"]
    fx = fy = 0.0
    forces = []
    for j in range(z):
        psi = balls["cage0"] + balls["k_cage"] * theta + 2 * math.pi * j / z
        n = (math.cos(psi), math.sin(psi))
        compression = r[0] * n[0] + r[1] * n[1] - balls["gap"]
        for kind, angle, width, depth in balls["spalls"]:
            if kind == "outer":
                compression -= dip(balls["r_o"] * ((psi - angle) % (2 * math.pi)), width, depth,
                                   balls["r_b"])
            elif kind == "inner":
                compression -= dip(balls["r_i"] * ((psi - angle - theta) % (2 * math.pi)), width,
                                   depth, balls["r_b"])
            elif j == 0:
                beta = (angle + balls["k_spin"] * theta) % (2 * math.pi)
                compression -= dip(balls["r_b"] * beta, width, depth, balls["r_b"])
                compression -= dip(balls["r_b"] * ((beta - math.pi) % (2 * math.pi)), width,
                                   depth, balls["r_b"])
        for place, order, amp, phase in balls["waviness"]:
            angle = psi if place == "outer" else psi - theta
            compression += amp * math.cos(order * angle + phase)
        q = 0.0
        if compression > 0:
            approach_rate = v[0] * n[0] + v[1] * n[1]
            q = max(0.0, balls["K"] * compression**1.5 + balls["c_contact"] * approach_rate)
        forces.append(q)
        fx -= q * n[0]
        fy -= q * n[1]
    return fx, fy, forces


def derivative(t, state, model):
    """One bearing: model is a dict with ``balls`` (``ball_model``), the journal's m, c, k,
    load Fx, Fy and unbalance me, unbalance_phase, the housing (mh, khx, khy, chx, chy) or
    None, the speed breakpoints tp, wp. The speed is prescribed, so the shaft angle is θ(t)
    from the profile (state[8] only carries it along)."""
    x, y, vx, vy, xh, yh, vxh, vyh, _ = state
    theta = model.get("theta0", 0.0) + shaft_angle(t, model["tp"], model["wp"])
    w, wdot = speed(t, model["tp"], model["wp"])
    fx, fy, forces = ball_forces(model["balls"], theta, (x - xh, y - yh), (vx - vxh, vy - vyh))
    fux, fuy = rotating_force(model["me"], theta + model["unbalance_phase"], w, wdot)
    m = model["m"]
    ax = (fx + model["Fx"] + fux - model["c"] * vx - model["k"] * x) / m
    ay = (fy + model["Fy"] + fuy - model["c"] * vy - model["k"] * y) / m
    if model["housing"]:
        mh, khx, khy, chx, chy = model["housing"]
        axh = (-fx - khx * xh - chx * vxh) / mh
        ayh = (-fy - khy * yh - chy * vyh) / mh
        dh = [vxh, vyh, axh, ayh]
    else:
        dh = [0.0, 0.0, 0.0, 0.0]
    return np.array([vx, vy, ax, ay] + dh + [w]), forces


def rotor_derivative(t, state, model):
    """A reduced rotor on ball bearings: M q̈ + (C + ωG) q̇ + K q = f₀ + Σ (bearing forces)
    + Σ (order forces), each force entering through the reduced shape of a unit force at
    its node (virtual work). model is a dict with the reduced M, K, C, G and f0, the
    ``bearings`` (each a dict with ``balls``, the shapes ``ux``, ``uy`` of the shaft's x, y
    at its node and its ``housing`` (mh, kxx, kyy, cxx, cyy) or None), the ``forces`` (each
    with me, phase, order, ``along`` — the angle of a directional force, or None — and the
    shapes ``ux``, ``uy`` at its node), gravity g, the speed breakpoints tp, wp and theta0.

    The state is [q, q̇, (xh, yh, vxh, vyh) per bearing, θ]; returns its derivative and the
    bearing forces (fx, fy) on the shaft. A housing carries its weight: m_h a_h = −F − k r
    − c v − m_h g ŷ; an order-k force is that of its mass at k·θ on a shaft turning at k·ω,
    along ``along`` only (its x component) when directional."""
    M, K, C, G = model["M"], model["K"], model["C"], model["G"]
    n = M.shape[0]
    q, qd = state[:n], state[n:2 * n]
    theta = model["theta0"] + shaft_angle(t, model["tp"], model["wp"])
    w, wdot = speed(t, model["tp"], model["wp"])
    f = model["f0"] - K @ q - (C + w * G) @ qd
    housings = []
    bearing_forces = []
    for i, b in enumerate(model["bearings"]):
        xh, yh, vxh, vyh = state[2 * n + 4 * i: 2 * n + 4 * i + 4]
        shaft = (b["ux"] @ q, b["uy"] @ q)
        shaft_rate = (b["ux"] @ qd, b["uy"] @ qd)
        fx, fy, _ = ball_forces(b["balls"], theta, (shaft[0] - xh, shaft[1] - yh),
                                (shaft_rate[0] - vxh, shaft_rate[1] - vyh))
        bearing_forces.append((fx, fy))
        f = f + fx * b["ux"] + fy * b["uy"]
        if b["housing"]:
            mh, kxx, kyy, cxx, cyy = b["housing"]
            housings += [vxh, vyh, (-fx - kxx * xh - cxx * vxh) / mh,
                         (-fy - kyy * yh - cyy * vyh - mh * model["g"]) / mh]
        else:
            housings += [0.0, 0.0, 0.0, 0.0]
    for u in model["forces"]:
        k = u["order"]
        fx, fy = rotating_force(u["me"], k * theta + u["phase"], k * w, k * wdot)
        if u["along"] is not None:
            fx, fy = fx * math.cos(u["along"]), fx * math.sin(u["along"])
        f = f + fx * u["ux"] + fy * u["uy"]
    qdd = np.linalg.solve(M, f)
    return np.concatenate([qd, qdd, housings, [w]]), bearing_forces


def rk4(derivative, state, t_out, n_sub, model):
    """Classical RK4 of ``derivative(t, state, model)`` (its first result) from ``state``
    at t_out[0], n_sub equal steps per output interval; the states at t_out, (n_s, n_t):
    time last, as everywhere in rotorlab."""
    out = [np.array(state, dtype=float)]
    s = np.array(state, dtype=float)
    for i in range(len(t_out) - 1):
        h = (t_out[i + 1] - t_out[i]) / n_sub
        t = t_out[i]
        for _ in range(n_sub):
            k1 = derivative(t, s, model)[0]
            k2 = derivative(t + h / 2, s + h / 2 * k1, model)[0]
            k3 = derivative(t + h / 2, s + h / 2 * k2, model)[0]
            k4 = derivative(t + h, s + h * k3, model)[0]
            s = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            t += h
        out.append(s.copy())
    return np.array(out).T
