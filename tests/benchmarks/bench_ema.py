"""The simulated impact test (issue 13 §5): a roving test of the thesis rig, 10 points × 2
directions × 5 averages of 2 s at 2560 Hz (hit at the disc, a 5 g accelerometer roved over
10 shaft nodes, horizontal and then vertical), against the same FRFs from ``rl.frf`` (one
solve of the dynamic stiffness per bin: 1 of the 20 FRFs timed, scaled).

Targets: the whole test simulated in under 0.5 s from a cold start (ten eigen-solutions: the
accelerometer's mass moves with it); under 0.25 s when the rig's decompositions are cached
(a second test of the same plan, as an app step makes) or the accelerometer is massless.

The processing of such a test: its records (20 channels × 5 hits of 5120 samples) to FRFs
with both windows, ≤ 0.3 s, against a plain ``np.fft.rfft`` of the same arrays; and the
identification of 0–400 Hz with a stabilisation diagram (20 FRFs of 801 lines, ten modes
with two close pairs, orders 1–40, the automatic choice with its LSFD) ≤ 0.5 s, against one
``np.linalg.lstsq`` of the size of its largest shape fit (1602 × 82, 20 right-hand sides), on
one BLAS thread like the identification.
"""

from __future__ import annotations

import warnings

import numpy as np
from _harness import row, timeit_best

import rotorlab as rl
from rotorlab import rig
from rotorlab._blas import single_threaded_blas
from rotorlab.ema import measurement as me
from rotorlab.ema.frf import estimate_frf
from rotorlab.ema.identify import lscf

NODES = (0, 2, 4, 5, 8, 10, 12, 15, 18, 20)


def _roving_test(rotor, accelerometer, acquisition):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", me.MeasurementWarning)
        for d in "xy":
            me.simulate_impact_test(rotor, me.TestPoint(20, d), [me.TestPoint(n, d) for n in NODES],
                                    accelerometer=accelerometer, acquisition=acquisition,
                                    added_damping_ratio=0.02, seed=1)


def main(quick: bool = False) -> list[dict]:
    repeat = 2 if quick else 5
    rotor, _ = rig.thesis_rig_for_simulation()
    acq = me.Acquisition(fs=2560.0, record_length=2.0, n_averages=5)
    loaded = me.Accelerometer(mass=0.005, noise=0.01)
    massless = me.Accelerometer(noise=0.01)

    def cold():
        me._CACHE.clear()
        _roving_test(rotor, loaded, acq)

    cold_s = timeit_best(cold, repeat=repeat)
    _roving_test(rotor, loaded, acq)
    warm_s = timeit_best(lambda: _roving_test(rotor, loaded, acq), repeat=repeat)
    me._CACHE.clear()
    massless_s = timeit_best(lambda: (me._CACHE.clear(), _roving_test(rotor, massless, acq)),
                             repeat=repeat)
    freqs = np.arange(acq.n_samples // 2 + 1) * acq.frequency_resolution
    one_frf = timeit_best(lambda: rl.frf(rotor, 0.0, freqs, (20, "u_x"), (10, "u_x"),
                                         kind="inertance"), repeat=max(1, repeat // 2))
    base = 20 * one_frf
    label = "rl.frf at the 2561 bins, 20 FRFs (1 timed)"
    return [
        row("roving impact test of the rig, 20 points × 5 hits, cold", cold_s, label, base,
            target="rotorlab_s < 0.5 s", ok=cold_s < 0.5),
        row("the same test again (decompositions cached)", warm_s, label, base,
            target="rotorlab_s < 0.25 s", ok=warm_s < 0.25),
        row("the same test, massless accelerometer, cold", massless_s, label, base,
            target="rotorlab_s < 0.25 s", ok=massless_s < 0.25),
        *_processing_rows(repeat),
    ]


def _processing_rows(repeat: int) -> list[dict]:
    rng = np.random.default_rng(50)
    fs, n_t, n_avg, n_ch = 2560.0, 5120, 5, 20
    t = np.arange(n_t) / fs
    pulse = np.where(t < 2e-3, np.sin(np.pi * t / 2e-3), 0.0)  # a 2 ms half-sine hit
    force = np.repeat(100.0 * pulse[None], n_avg, axis=0) + 0.01 * rng.standard_normal((n_avg, n_t))
    x = rng.standard_normal((n_avg, n_ch, n_t))
    frf_s = timeit_best(lambda: estimate_frf(force, x, fs, force_window=0.02,
                                             exponential_tau=0.5), repeat=repeat)
    fft_s = timeit_best(lambda: (np.fft.rfft(force), np.fft.rfft(x)), repeat=repeat)

    fr = np.array([23.0, 61.0, 64.0, 118.0, 152.0, 158.0, 233.0, 301.0, 342.0, 370.0])
    phi = rng.standard_normal((20, fr.size))
    f = np.linspace(0.0, 400.0, 801)
    w, wr = 2.0 * np.pi * f, 2.0 * np.pi * fr
    h = ((phi * phi[0])[:, None, :]
         / (wr**2 - w[:, None] ** 2 + 2j * 0.02 * wr * w[:, None])[None]).sum(axis=-1)
    ident_s = timeit_best(lambda: lscf(f, h, (0.0, 400.0), 40).identify_modes(), repeat=repeat)
    basis, rhs = rng.standard_normal((2 * 801, 82)), rng.standard_normal((2 * 801, 20))
    with single_threaded_blas():
        lstsq_s = timeit_best(lambda: np.linalg.lstsq(basis, rhs, rcond=None), repeat=repeat)
    return [
        row("estimate_frf: 20 channels × 5 hits × 5120 samples, both windows", frf_s,
            "np.fft.rfft of the same arrays", fft_s, target="rotorlab_s < 0.3 s",
            ok=frf_s < 0.3),
        row("lscf + identify_modes: 20 FRFs × 801 lines, 0-400 Hz, orders 1-40", ident_s,
            "one lstsq 1602 × 82, 20 right-hand sides", lstsq_s, target="rotorlab_s < 0.5 s",
            ok=ident_s < 0.5),
    ]


if __name__ == "__main__":
    from _harness import run_standalone

    run_standalone(main)
