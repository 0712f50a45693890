"""The nonlinear bearing simulation (issue 4, §7): a 9-ball 6206, 1 s simulated, sampled at
50 kHz, against real time and against the same model integrated by scipy's solve_ivp with a
numpy right-hand side, measured in the same run. The cost of one ball-contact evaluation in
the bearing kernel against the floor, a minimal allocation-free RK4 loop of the same
bearing, load and time step (issue 11; the logic of /work/shared/tools/
bearing_kernel_floor.py), timed in this process; and the numba compile time, cold and from
the cache."""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from _harness import row, timeit_best
from numba import njit
from scipy.integrate import solve_ivp

import rotorlab as rl
from rotorlab.sim import _bearing_kernel as kern
from rotorlab.sim import simulate_bearing
from rotorlab.sim.pack import pack_bearing, pack_housing, pack_journal, pack_motion
from rotorlab.sim.profiles import constant

BEARING = rl.bearing("6206")
SPEED = rl.rpm(1200.0)
LOAD = 500.0
FS = 50_000.0
CONTACT_DAMPING = 200.0  # simulate_bearing's default
STAGES = 4  # ball-contact evaluations per RK4 step, per ball


# --- the floor: a rigid journal on Z Hertz contacts with clearance, balls carried by the
# cage, classical RK4, nothing else (no contact damping, no ball forces stored, one output
# per step). Compiled without numba's cache: it lives outside rotorlab's locked kernels.
@njit(inline="always")
def _floor_force(px, py, tt, k, clr, cj, sj, wc, nb):
    cp = np.cos(wc * tt)
    sp = np.sin(wc * tt)
    fx = 0.0
    fy = 0.0
    for j in range(nb):
        cs = cj[j] * cp - sj[j] * sp
        sn = sj[j] * cp + cj[j] * sp
        d = px * cs + py * sn - clr
        if d > 0.0:
            f = k * d * np.sqrt(d)
            fx -= f * cs
            fy -= f * sn
    return fx, fy


@njit
def floor_run(n_steps, dt, m, c, k, clr, nb, wc, fy0, x, y):
    """``n_steps`` RK4 steps of ``dt`` s from (x, y) at rest; returns vy at every step."""
    cj = np.cos(2 * np.pi * np.arange(nb) / nb)
    sj = np.sin(2 * np.pi * np.arange(nb) / nb)
    vx = 0.0
    vy = 0.0
    t = 0.0
    out = np.empty(n_steps)
    for i in range(n_steps):
        fx, fy = _floor_force(x, y, t, k, clr, cj, sj, wc, nb)
        k1x, k1y, k1vx, k1vy = vx, vy, (fx - c * vx) / m, (fy - c * vy + fy0) / m
        x2, y2 = x + 0.5 * dt * k1x, y + 0.5 * dt * k1y
        vx2, vy2 = vx + 0.5 * dt * k1vx, vy + 0.5 * dt * k1vy
        fx, fy = _floor_force(x2, y2, t + 0.5 * dt, k, clr, cj, sj, wc, nb)
        k2x, k2y, k2vx, k2vy = vx2, vy2, (fx - c * vx2) / m, (fy - c * vy2 + fy0) / m
        x3, y3 = x + 0.5 * dt * k2x, y + 0.5 * dt * k2y
        vx3, vy3 = vx + 0.5 * dt * k2vx, vy + 0.5 * dt * k2vy
        fx, fy = _floor_force(x3, y3, t + 0.5 * dt, k, clr, cj, sj, wc, nb)
        k3x, k3y, k3vx, k3vy = vx3, vy3, (fx - c * vx3) / m, (fy - c * vy3 + fy0) / m
        x4, y4, vx4, vy4 = x + dt * k3x, y + dt * k3y, vx + dt * k3vx, vy + dt * k3vy
        fx, fy = _floor_force(x4, y4, t + dt, k, clr, cj, sj, wc, nb)
        k4x, k4y, k4vx, k4vy = vx4, vy4, (fx - c * vx4) / m, (fy - c * vy4 + fy0) / m
        x += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
        y += dt / 6 * (k1y + 2 * k2y + 2 * k3y + k4y)
        vx += dt / 6 * (k1vx + 2 * k2vx + 2 * k3vx + k4vx)
        vy += dt / 6 * (k1vy + 2 * k2vy + 2 * k3vy + k4vy)
        t += dt
        out[i] = vy
    return out


def contact_costs(sim, repeat: int) -> tuple[float, float]:
    """Seconds per ball-contact evaluation of the bearing kernel (integrate_rk4 on the
    packed structures of ``sim``'s run, its output arrays allocated once) and of the floor
    on the same bearing, load, speed and time step; best of ``repeat``, alternating."""
    journal = pack_journal(mass=1.0, damping=0.0, stiffness=0.0, load=(0.0, -LOAD),
                           unbalance=0.0, unbalance_phase=0.0)
    bearing = pack_bearing(BEARING, contact_damping=CONTACT_DAMPING, slip=0.0, cage_angle=0.0,
                           housing=pack_housing(None))
    motion = pack_motion(constant(SPEED))
    n_sub = sim.stats["substeps"]
    n_t = sim.time.size
    s0 = np.zeros(9)
    s0[:2] = sim.displacement[:, 0]
    states, accel, forces = np.empty((9, n_t)), np.empty((4, n_t)), np.empty((BEARING.n_balls,
                                                                             n_t))

    def kernel():
        kern.integrate_rk4(s0, sim.time, n_sub, journal, bearing, None, motion, None, None,
                           states, accel, forces)

    steps = (n_t - 1) * n_sub
    floor_args = (steps, 1.0 / (FS * n_sub), 1.0, 0.0, bearing.ball_stiffness,
                  bearing.half_clearance, BEARING.n_balls, bearing.cage_ratio * SPEED, -LOAD,
                  s0[0], s0[1])

    def floor():
        floor_run(*floor_args)

    kernel()
    floor()  # compile
    best_kernel = best_floor = float("inf")
    for _ in range(repeat):
        best_kernel = min(best_kernel, timeit_best(kernel, repeat=1))
        best_floor = min(best_floor, timeit_best(floor, repeat=1))
    contacts = steps * STAGES * BEARING.n_balls
    return best_kernel / contacts, best_floor / contacts


def numpy_rhs(bearing, params, journal):
    """The kernel's model as a vectorised numpy function (the obvious scipy approach)."""
    z = bearing.n_balls
    j = np.arange(z)

    def f(t, s):
        psi = params.cage_start + params.cage_ratio * s[8] + 2 * np.pi * j / z
        c, sn = np.cos(psi), np.sin(psi)
        delta = s[0] * c + s[1] * sn - params.half_clearance
        rate = s[2] * c + s[3] * sn
        q = np.where(delta > 0, params.ball_stiffness * np.clip(delta, 0, None) ** 1.5
                     + params.contact_damping * rate, 0.0)
        q = np.clip(q, 0.0, None)
        m = journal.mass
        return np.array([s[2], s[3], (-q @ c + journal.load_x) / m,
                         (-q @ sn + journal.load_y) / m, 0, 0, 0, 0, SPEED])

    return f


def compile_times() -> tuple[float, float]:
    """Seconds to the first simulation in a fresh process: with an empty numba cache
    (cold) and with the cache that run left (warm)."""
    code = ("import time; t = time.perf_counter(); import rotorlab as rl; "
            "from rotorlab.sim import simulate_bearing; "
            "simulate_bearing(rl.bearing('6206'), 100.0, 100.0, 0.001, 1e4); "
            "print(time.perf_counter() - t)")
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        cold = float(subprocess.run([sys.executable, "-c", code], env=env, check=True,
                                    capture_output=True, text=True).stdout.split()[-1])
        warm = float(subprocess.run([sys.executable, "-c", code], env=env, check=True,
                                    capture_output=True, text=True).stdout.split()[-1])
    return cold, warm


def main(quick: bool = False) -> list[dict]:
    repeat = 2 if quick else 5
    simulate_bearing(BEARING, SPEED, LOAD, 0.01, FS)  # compile / load from cache
    sim_s = timeit_best(lambda: simulate_bearing(BEARING, SPEED, LOAD, 1.0, FS),
                        repeat=repeat)
    spall = (rl.sim.Spall("outer", 1.5e-3, 20e-6),)
    simulate_bearing(BEARING, SPEED, LOAD, 0.01, FS, defects=spall)
    spall_s = timeit_best(lambda: simulate_bearing(BEARING, SPEED, LOAD, 1.0, FS,
                                                   defects=spall), repeat=repeat)
    sim = simulate_bearing(BEARING, SPEED, LOAD, 1.0, FS)
    steps = sim.stats["steps"]
    contacts = steps * STAGES * BEARING.n_balls
    kernel_s, floor_s = contact_costs(sim, 3 * repeat)
    ratio = kernel_s / floor_s
    whole_s = sim_s / contacts

    # the same model, solve_ivp (RK45) with a numpy right-hand side, over 0.05 s (scaled)
    params = pack_bearing(BEARING, contact_damping=CONTACT_DAMPING, slip=0.0, cage_angle=0.0,
                          housing=pack_housing(None))
    journal = pack_journal(mass=1.0, damping=0.0, stiffness=0.0, load=(0.0, -LOAD),
                           unbalance=0.0, unbalance_phase=0.0)
    s0 = np.zeros(9)
    s0[:2] = sim.displacement[:, 0]
    span = 0.05
    t_eval = np.arange(int(span * FS) + 1) / FS
    start = time.perf_counter()
    ivp = solve_ivp(numpy_rhs(BEARING, params, journal), (0.0, span), s0, t_eval=t_eval,
                    rtol=1e-9, atol=1e-13, method="RK45")
    ivp_s = (time.perf_counter() - start) / span  # per simulated second
    ours = sim.displacement[:, : t_eval.size]
    mismatch = float(np.abs(ivp.y[:2] - ours).max() / np.abs(ours).max())

    cold, warm = compile_times()
    return [
        row("simulate_bearing 6206, 1 s at 50 kHz (RK4)", sim_s, "real time", 1.0,
            "ratio ≤ 1/50", sim_s <= 1.0 / 50.0),
        row("the same with an outer-race spall", spall_s, "real time", 1.0, "(information)",
            True),
        row("same model, per simulated second", sim_s, "solve_ivp RK45 + numpy RHS", ivp_s,
            "ratio ≤ 1/100", sim_s <= ivp_s / 100.0),
        row(f"results: max |Δ| / motion (solve_ivp vs RK4) = {mismatch:.1e}", mismatch,
            "agreement", 1.0, "≤ 1e-3", mismatch <= 1e-3),
        row(f"bearing kernel, one ball contact: {kernel_s * 1e9:.2f} ns (floor "
            f"{floor_s * 1e9:.2f} ns, ratio {ratio:.2f})", kernel_s,
            "floor: minimal RK4, same bearing, load and step", floor_s, "ratio ≤ 1.5",
            ratio <= 1.5),
        row(f"simulate_bearing per ball contact, end to end: {whole_s * 1e9:.2f} ns (checks, "
            "static start, step choice, fresh output arrays)", whole_s, "the floor", floor_s,
            "(information)", True),
        row("first simulation, fresh process: cold numba compile", cold,
            "from the numba cache", warm, "(information)", True),
    ]


if __name__ == "__main__":
    from _harness import run_standalone

    run_standalone(main)
