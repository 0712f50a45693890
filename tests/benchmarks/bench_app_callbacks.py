"""How long the apps take to answer a control, headless (no browser, no websocket).

The functional tests (tests/test_*_app.py) check what a callback does; this script checks
how long it takes. The closed-form apps (Hertz, kinematics, Jeffcott, the load app's cage,
direction and clearance steps) have an absolute target: a callback under 100 ms follows a
slider drag. The apps that wrap an analysis are timed against the bare analysis call they
wrap, measured in the same run: the ratio is what the app adds (figures, tables, caches).
"""

from __future__ import annotations

import itertools
import math

import numpy as np
from _harness import row, timeit_best

DRAG_S = 0.1  # a callback a slider drag can follow


def _cycle(control, values):
    """A callable that steps ``control`` through ``values`` (round and round): one call is one
    user step, so a callback runs every call."""
    it = itertools.cycle(values)

    def step():
        control.value = next(it)

    return step


def _fresh(control, start, factor):
    """A callable that sets ``control`` to a value never seen before (defeats the caches)."""
    value = [start]

    def step():
        value[0] *= factor
        control.value = value[0]

    return step


def _closed_form_rows(repeat: int, number: int) -> list[dict]:
    import rotorlab as rl
    from rotorlab.ui import BearingKinematicsApp, HertzContactApp, JeffcottApp

    rows = []
    hertz = HertzContactApp()
    b = hertz.bearing
    t_app = timeit_best(_cycle(hertz.load, [500.0, 700.0, 900.0]), repeat, number)
    t_bare = timeit_best(
        lambda: (
            rl.hertz_contact(b, "inner").under_load(700.0),
            rl.hertz_contact(b, "outer").under_load(700.0),
        ),
        repeat,
        number,
    )
    rows.append(
        row(
            "Hertz app: ball-load step",
            t_app,
            "hertz_contact ×2 + under_load",
            t_bare,
            f"rotorlab_s < {DRAG_S * 1e3:.0f} ms",
            t_app < DRAG_S,
        )
    )

    kin = BearingKinematicsApp()
    t_app = timeit_best(_cycle(kin.inner_rpm, [1200.0, 1500.0, 1800.0]), repeat, number)
    t_bare = timeit_best(
        lambda: rl.defect_lines(rl.bearing_frequencies(kin.bearing, rl.rpm(1500.0)), "outer"),
        repeat,
        number,
    )
    rows.append(
        row(
            "kinematics app: speed step",
            t_app,
            "bearing_frequencies + defect_lines",
            t_bare,
            f"rotorlab_s < {DRAG_S * 1e3:.0f} ms",
            t_app < DRAG_S,
        )
    )

    jeff = JeffcottApp()
    t_app = timeit_best(_cycle(jeff.mass, [10.5, 11.0, 11.5, 12.0]), repeat, number)
    t_bare = timeit_best(jeff._rotor_from_controls, repeat, number)
    rows.append(
        row(
            "Jeffcott app: disc-mass step",
            t_app,
            "the JeffcottRotor it draws",
            t_bare,
            f"rotorlab_s < {DRAG_S * 1e3:.0f} ms",
            t_app < DRAG_S,
        )
    )
    return rows


def _load_rows(repeat: int, number: int) -> list[dict]:
    from dataclasses import replace

    import rotorlab as rl
    from rotorlab.bearing import clearance_sweep
    from rotorlab.ui import LoadDistributionApp
    from rotorlab.ui import load_app as la

    rows = []
    app = LoadDistributionApp()
    redraw = {}
    for name, control, values in (
        ("cage-angle step", app.cage_angle, np.arange(1.0, 11.0)),
        ("load-direction step", app.load_angle, np.arange(-89.0, -79.0)),
        ("clearance step", app.clearance, np.arange(30.0, 35.0, 0.5)),
    ):
        t_app = timeit_best(_cycle(control, list(values)), repeat, number)
        redraw[name] = t_app
        b = app.state["b"]
        t_bare = timeit_best(lambda b=b: rl.load_distribution(b, 1000.0), repeat, number)
        rows.append(
            row(
                f"load app: {name}",
                t_app,
                "one load_distribution",
                t_bare,
                f"rotorlab_s < {DRAG_S * 1e3:.0f} ms",
                t_app < DRAG_S,
            )
        )

    # a new load recomputes everything (the equilibrium, the stiffness over a pitch, the
    # curve: 20 + 3 + 123 equilibria, solved together) and redraws; against a cage step, the
    # same redraw after one equilibrium. Target: it follows a drag like the closed-form steps
    # (it cost 290 ms on average, 980 ms at worst, when the curve was solved one equilibrium
    # at a time)
    app.clearance.value = 40.0
    t_new = timeit_best(_fresh(app.radial, 1000.0, 1.01), repeat, number)
    b = app.state["b"]
    rows.append(
        row(
            "load app: new radial load",
            t_new,
            "load app: cage-angle step",
            redraw["cage-angle step"],
            f"rotorlab_s < {DRAG_S * 1e3:.0f} ms",
            t_new < DRAG_S,
        )
    )
    # a load seen before comes from the caches (the step the test suite used to time)
    t_cached = timeit_best(_cycle(app.radial, [1000.0, 1500.0]), repeat, number)
    rows.append(
        row(
            "load app: load seen before (cached)",
            t_cached,
            "new radial load",
            t_new,
            "ratio < 0.7",
            t_cached / t_new < 0.7,
        )
    )

    # the varying-compliance curve: 41 clearances × 3 cage positions solved together, against
    # the same equilibria one load_distribution at a time
    lo, hi = la.CLEARANCE_RANGE_UM
    cl = np.arange(lo, hi + 0.5 * la.CLEARANCE_STEP_UM, la.CLEARANCE_STEP_UM) * 1e-6
    offsets = np.linspace(0.0, math.pi / b.n_balls, 3)
    t_sweep = timeit_best(lambda: clearance_sweep(b, 1000.0, cl), repeat, 1)

    def loop():
        for c in cl:
            bc = replace(b, clearance=float(c))
            for o in offsets:
                rl.load_distribution(bc, 1000.0, cage_angle=-0.5 * math.pi + o)

    t_loop = timeit_best(loop, max(1, repeat // 2), 1)
    rows.append(
        row(
            "clearance_sweep, 41 clearances × 3 cage angles",
            t_sweep,
            "load_distribution loop",
            t_loop,
            "ratio < 0.2",
            t_sweep / t_loop < 0.2,
        )
    )
    # the stiffness over a pitch the same way: 20 cage angles solved together, against
    # the same equilibria one load_distribution at a time
    angles = np.arange(la.N_STIFFNESS_ANGLES) * 2 * np.pi / (b.n_balls * la.N_STIFFNESS_ANGLES)
    t_pitch = timeit_best(
        lambda: rl.bearing_stiffness(b, 1000.0, n_angles=la.N_STIFFNESS_ANGLES), repeat, number
    )
    t_each = timeit_best(
        lambda: [rl.load_distribution(b, 1000.0, cage_angle=a).stiffness for a in angles],
        repeat, 1
    )
    rows.append(
        row(
            f"load app: stiffness over a pitch, {la.N_STIFFNESS_ANGLES} cage angles",
            t_pitch,
            "load_distribution loop (one equilibrium each)",
            t_each,
            "ratio < 0.3",
            t_pitch / t_each < 0.3,
        )
    )
    return rows


def _linear_rows(repeat: int, number: int) -> list[dict]:
    from rotorlab.examples import overhung_rotor
    from rotorlab.linear import campbell
    from rotorlab.ui import GyroscopicApp, SupportModelsApp
    from rotorlab.ui import gyroscopic_app as ga
    from rotorlab.ui import support_app as sa

    rows = []
    gyro = GyroscopicApp()
    rotor = overhung_rotor(None, 1.3e8, 0.0)
    speeds = gyro._speeds()
    t_app = timeit_best(_fresh(gyro.stiffness, 1e8, 1.05), repeat, number)
    t_bare = timeit_best(
        lambda: campbell(rotor, speeds, ga.N_MODES, orders=(1.0, 2.0)), repeat, number
    )
    rows.append(
        row(
            "gyroscopic app: bearing-stiffness step",
            t_app,
            f"campbell(), {ga.N_SPEEDS} speeds × {ga.N_MODES} modes",
            t_bare,
            "ratio < 3",
            t_app / t_bare < 3.0,
        )
    )

    support = SupportModelsApp()
    s = support.sliders["housing_ky"]
    t_app = timeit_best(_fresh(s, 6e7, 1.05), repeat, 1)
    params = support.parameters()
    t_bare = timeit_best(lambda: sa.RigState("improved", dict(params, housing_ky=7e7)), repeat, 1)
    rows.append(
        row(
            "support app: slider step",
            t_app,
            "RigState (rig, modes, Campbell)",
            t_bare,
            "ratio < 1.5",
            t_app / t_bare < 1.5,
        )
    )
    return rows


def _simulation_rows(repeat: int) -> list[dict]:
    from rotorlab.ui import DefectSpectraApp, RunupApp
    from rotorlab.ui import defect_app as da
    from rotorlab.ui import runup_app as ra

    rows = []
    defect = DefectSpectraApp()
    defect._healthy_cache = None
    t_app = timeit_best(lambda: (setattr(defect, "_healthy_cache", None), defect.run()), repeat, 1)

    def bare():
        import rotorlab as rl
        from rotorlab.signal.defect_analysis import defect_spectra
        from rotorlab.sim import Spall, simulate_bearing

        b = rl.bearing(da.BEARING, clearance=40e-6)
        kw = dict(speed=rl.rpm(1200.0), radial_load=500.0, duration=1.0, fs=da.OVERSAMPLE * 20000.0)
        sim = simulate_bearing(
            b, defects=[Spall("outer", 1e-3, 10e-6, angle=math.radians(270.0))], **kw
        )
        healthy = simulate_bearing(b, **kw)
        defect_spectra(sim, "outer", healthy=healthy, decimate=da.OVERSAMPLE, noise_rms=0.5)

    t_bare = timeit_best(bare, repeat, 1)
    rows.append(
        row(
            "defect app: a run at the defaults (1 s at 20 kHz + healthy twin)",
            t_app,
            "simulate_bearing ×2 + defect_spectra",
            t_bare,
            "ratio < 2",
            t_app / t_bare < 2.0,
        )
    )

    runup = RunupApp()
    t_app = timeit_best(_cycle(runup.segment, [1024, 2048]), repeat, 1)
    sim = runup.sim
    top = runup._sim_settings[1]

    def analyse():
        from rotorlab.bearing import bearing
        from rotorlab.signal.runup_analysis import runup_analysis

        runup_analysis(
            sim,
            bearing=bearing("6206"),
            sensor=("B", "vertical"),
            nperseg=2048,
            label="x",
            natural_frequencies=ra._campbell(top),
        )

    t_bare = timeit_best(analyse, repeat, 1)
    rows.append(
        row(
            "run-up app: STFT-segment step (re-analysis)",
            t_app,
            "runup_analysis, called bare",
            t_bare,
            "ratio < 2",
            t_app / t_bare < 2.0,
        )
    )
    return rows


def main(quick: bool = False) -> list[dict]:
    from rotorlab._blas import single_threaded_blas

    repeat, number = (3, 2) if quick else (7, 3)
    with single_threaded_blas():
        return (
            _closed_form_rows(repeat, number)
            + _load_rows(repeat, number)
            + _linear_rows(repeat, number)
            + _simulation_rows(2 if quick else 3)
        )


if __name__ == "__main__":
    from _harness import run_standalone

    run_standalone(main)
