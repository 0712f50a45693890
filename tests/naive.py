"""Slow, obvious twins of the numba kernels (rotorlab/sim/_kernels.py), written from the
equations in the docstrings rather than from the kernel code: plain Python, math module,
one ball at a time with its own cos/sin. The kernels must match them to rounding."""

import math

import numpy as np


def speed(t, tp, wp):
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


def derivative(t, state, model):
    """model: dict with the physical parameters (see make_model). The speed is prescribed,
    so the shaft angle is θ(t) from the profile (state[8] only carries it along)."""
    x, y, vx, vy, xh, yh, vxh, vyh, _ = state
    theta = model.get("theta0", 0.0) + shaft_angle(t, model["tp"], model["wp"])
    w, wdot = speed(t, model["tp"], model["wp"])
    z = model["Z"]
    fx = fy = 0.0
    forces = []
    for j in range(z):
        psi = model["cage0"] + model["k_cage"] * theta + 2 * math.pi * j / z
        n = (math.cos(psi), math.sin(psi))
        compression = (x - xh) * n[0] + (y - yh) * n[1] - model["gap"]
        for kind, angle, width, depth in model["spalls"]:
            if kind == "outer":
                compression -= dip(model["r_o"] * ((psi - angle) % (2 * math.pi)), width, depth,
                                   model["r_b"])
            elif kind == "inner":
                compression -= dip(model["r_i"] * ((psi - angle - theta) % (2 * math.pi)), width,
                                   depth, model["r_b"])
            elif j == 0:
                beta = (angle + model["k_spin"] * theta) % (2 * math.pi)
                compression -= dip(model["r_b"] * beta, width, depth, model["r_b"])
                compression -= dip(model["r_b"] * ((beta - math.pi) % (2 * math.pi)), width,
                                   depth, model["r_b"])
        for place, order, amp, phase in model["waviness"]:
            angle = psi if place == "outer" else psi - theta
            compression += amp * math.cos(order * angle + phase)
        q = 0.0
        if compression > 0:
            approach_rate = (vx - vxh) * n[0] + (vy - vyh) * n[1]
            q = max(0.0, model["K"] * compression**1.5 + model["c_contact"] * approach_rate)
        forces.append(q)
        fx -= q * n[0]
        fy -= q * n[1]
    a = theta + model["unbalance_phase"]
    me = model["me"]
    fux = me * (w**2 * math.cos(a) + wdot * math.sin(a))
    fuy = me * (w**2 * math.sin(a) - wdot * math.cos(a))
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


def rk4(state, t_out, n_sub, model):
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
    return np.array(out)
