"""The nonlinear bearing simulation (issue 4, §7): a 9-ball 6206, 1 s simulated, sampled at
50 kHz, against real time and against the same model integrated by scipy's solve_ivp with a
numpy right-hand side, measured in the same run. Also: the cost of one ball-contact
evaluation and the numba compile time, cold and from the cache."""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from _harness import row, timeit_best
from scipy.integrate import solve_ivp

import rotorlab as rl
from rotorlab.sim import _kernels as kern
from rotorlab.sim import simulate_bearing
from rotorlab.sim.pack import pack_params

BEARING = rl.bearing("6206")
SPEED = rl.rpm(1200.0)
LOAD = 500.0
FS = 50_000.0


def numpy_rhs(bearing, p):
    """The kernel's model as a vectorised numpy function (the obvious scipy approach)."""
    z = bearing.n_balls
    j = np.arange(z)

    def f(t, s):
        psi = p[kern.P_CAGE0] + p[kern.P_KCAGE] * s[8] + 2 * np.pi * j / z
        c, sn = np.cos(psi), np.sin(psi)
        delta = s[0] * c + s[1] * sn - p[kern.P_GAP]
        rate = s[2] * c + s[3] * sn
        q = np.where(delta > 0, p[kern.P_K] * np.clip(delta, 0, None) ** 1.5
                     + p[kern.P_CD] * rate, 0.0)
        q = np.clip(q, 0.0, None)
        m = p[kern.P_M]
        return np.array([s[2], s[3], (-q @ c + p[kern.P_FX]) / m, (-q @ sn + p[kern.P_FY]) / m,
                         0, 0, 0, 0, SPEED])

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
    contact_ns = sim_s / (steps * 4 * BEARING.n_balls) * 1e9  # 4 stages per RK4 step

    # the same model, solve_ivp (RK45) with a numpy right-hand side, over 0.05 s (scaled)
    p = pack_params(BEARING, journal_mass=1.0, journal_damping=0.0, journal_stiffness=0.0,
                    contact_damping=200.0, load=np.array([0.0, -LOAD]), unbalance=0.0,
                    unbalance_phase=0.0, slip=0.0, housing=None, cage_angle=0.0)
    s0 = np.zeros(9)
    s0[:2] = sim.displacement[:, 0]
    span = 0.05
    t_eval = np.arange(int(span * FS) + 1) / FS
    start = time.perf_counter()
    ivp = solve_ivp(numpy_rhs(BEARING, p), (0.0, span), s0, t_eval=t_eval, rtol=1e-9,
                    atol=1e-13, method="RK45")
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
        row(f"one ball-contact evaluation: {contact_ns:.1f} ns", contact_ns * 1e-9,
            "(information)", None, "(information)", True),
        row("first simulation, fresh process: cold numba compile", cold,
            "from the numba cache", warm, "(information)", True),
    ]


if __name__ == "__main__":
    from _harness import run_standalone

    run_standalone(main)
