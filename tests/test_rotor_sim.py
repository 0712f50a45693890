"""Run-up simulation of the rig on nonlinear ball bearings (issue 5)."""

import dataclasses
import math

import numpy as np
import pytest
import scipy.linalg as sla

import rotorlab as rl
from rotorlab import examples
from rotorlab import rig as thesis  # the fixture below is called rig
from rotorlab.sim import Spall, runup
from rotorlab.sim.rotor_sim import craig_bampton, simulate_rotor

from . import naive


def test_craig_bampton_keeps_the_frequencies_below_400_hz():
    # the reduced model with the bearings' tangent stiffness at the boundary DOFs against
    # the full FE model with the same linear bearings: < 0.5 % below 400 Hz (issue 5 §8)
    rotor, _, _ = thesis.thesis_rig("ball-bearing")
    full = rl.modal(rotor, 0.0, method="full").frequencies_hz
    bare = rotor.with_supports([])
    red = craig_bampton(bare, [s.node for s in rotor.supports], cutoff_hz=1500.0)
    k = red.K.copy()
    for b, s in enumerate(rotor.supports):
        k[2 * b : 2 * b + 2, 2 * b : 2 * b + 2] += s.stiffness
        # the tilt bushing acts on rotations, which are not boundary DOFs: put it back
    tilt = np.zeros_like(bare.assembled.K)
    for s in rotor.supports:
        tilt[4 * s.node + 2, 4 * s.node + 2] = tilt[4 * s.node + 3, 4 * s.node + 3] = (
            s.tilt_stiffness)
    k += red.T.T @ tilt[np.ix_(bare.assembled.free, bare.assembled.free)] @ red.T
    w2 = sla.eigh(0.5 * (k + k.T), red.M, eigvals_only=True)
    reduced = np.sqrt(np.clip(w2, 0, None)) / (2 * math.pi)
    below = full[full < 400.0]
    np.testing.assert_allclose(reduced[: below.size], below, rtol=5e-3)


@pytest.fixture(scope="module")
def rig():
    return thesis.thesis_rig_for_simulation()


def naive_rotor_model(sim, rotor, profile, *, unbalance, motor, defects, contact_damping):
    """The naive twin's model of ``rotor`` (reduced as ``sim`` reduced it) from the public
    objects: each ball bearing's balls, its node's shapes and its housing, each order force
    with its node's shapes (a motor's equivalent mass × radius from its force at its speed)."""
    red = sim.reduced
    bearings = []
    for s in rotor.supports:
        if isinstance(s, rl.BallBearingSupport):
            h = s.housing
            bearings.append(dict(
                balls=naive.ball_model(s.bearing, c_contact=contact_damping,
                                       spalls=defects.get(s.node, ())),
                ux=red.shape(s.node, "x"), uy=red.shape(s.node, "y"),
                housing=None if h is None else (h.mass, h.kxx, h.kyy, h.cxx, h.cyy)))
    forces = [dict(me=me, phase=phase, order=1.0, along=None, ux=red.shape(node, "x"),
                   uy=red.shape(node, "y")) for node, me, phase in unbalance]
    forces.append(dict(me=motor.force / (motor.order * motor.speed) ** 2, phase=motor.phase,
                       order=motor.order, along=motor.angle, ux=red.shape(motor.node, "x"),
                       uy=red.shape(motor.node, "y")))
    return dict(M=red.M, K=red.K, C=red.C, G=red.G, f0=red.gravity, bearings=bearings,
                forces=forces, g=9.80665, tp=list(profile.times), wp=list(profile.speeds),
                theta0=float(sim.shaft_angle[0]))


def test_rotor_kernel_matches_naive_twin(rig):
    # everything switched on: the rig's Craig–Bampton coordinates, both ball bearings with
    # clearance in their housings, a run-up, an unbalance (0.05 kg·m: its rotating load
    # brings ball 0 of bearing B into contact, which the weight alone does not in 30 ms), the
    # motor's order force along the belt, an outer-race and a ball spall on bearing B and an
    # inner-race spall on bearing A, placed where the run strikes them
    rotor, nodes = rig
    a, b = nodes["bearing_a"], nodes["bearing_b"]
    profile = runup(rl.rpm(900.0), rl.rpm(1200.0), 0.1)
    defects = {b: [Spall("outer", 1.5e-3, 20e-6, angle=-0.5),
                   Spall("ball", 1.0e-3, 10e-6, angle=0.0)],
               a: [Spall("inner", 1.0e-3, 10e-6, angle=-0.5 * np.pi - 0.6)]}
    options = dict(fs=5000.0, unbalance=[(nodes["disc"], 0.05, 0.0)], defects=defects,
                   motor=thesis.rig_motor(force=100.0))
    sim = simulate_rotor(rotor, profile, 0.03, **options)
    model = naive_rotor_model(sim, rotor, profile, unbalance=options["unbalance"],
                              motor=options["motor"], defects=defects, contact_damping=200.0)
    ref = naive.rk4(naive.rotor_derivative, sim.states[:, 0], sim.time, sim.substeps, model)
    n = sim.reduced.K.shape[0]
    assert sim.states.shape == (2 * n + 4 * 2 + 1, sim.time.size)  # time last
    # 1e-10 of each part's largest value over the run: the kernel forms M⁻¹K, M⁻¹C, M⁻¹G
    # once where the twin solves M q̈ = f at every stage, and sums in another order (seen:
    # 6e-14 on q, 2e-13 on q̇, 5e-13 on the housings: the stiff contacts amplify rounding;
    # a twin with g = 9.8 instead of 9.80665 m/s² is off by 4e-7)
    parts = {"q": slice(0, n), "q̇": slice(n, 2 * n), "housings": slice(2 * n, -1)}
    for name, part in parts.items():
        scale = np.abs(ref[part]).max()
        assert scale > 0, name
        np.testing.assert_allclose(sim.states[part], ref[part], rtol=0, atol=1e-10 * scale,
                                   err_msg=name)
    np.testing.assert_allclose(sim.shaft_angle, ref[-1], rtol=1e-13)
    _, forces = naive.rotor_derivative(sim.time[-1], ref[:, -1], model)
    np.testing.assert_allclose(sim.bearing_forces[:, :, -1], forces, rtol=1e-9)
    # and each of them shapes this run (so the comparison covers it): without it the
    # motion differs by far more than the tolerance (seen: 1e-4 to 0.5 of the motion)
    scale = np.abs(sim.states[:n]).max()
    for name, change in [("outer spall", dict(defects={b: defects[b][1:], a: defects[a]})),
                         ("ball spall", dict(defects={b: defects[b][:1], a: defects[a]})),
                         ("inner spall", dict(defects={b: defects[b]})),
                         ("unbalance", dict(unbalance=[])), ("motor", dict(motor=None))]:
        other = simulate_rotor(rotor, profile, 0.03, **{**options, **change})
        assert np.abs(other.states[:n] - sim.states[:n]).max() > 1e-6 * scale, name


def test_linear_and_simulated_rig_are_one_model(rig):
    # one housing object: the rotor the run-up simulates is the rotor whose linear modes the
    # support-models app shows; its two ball bearings sit in the same SNL 206 housing (2 % of
    # critical damping in both models)
    rotor, _ = rig
    linear, _, _ = thesis.thesis_rig("improved", **thesis.RIG_FITTED)
    balls = [s for s in rotor.supports if isinstance(s, rl.BallBearingSupport)]
    assert [s.housing for s in balls] == [s.housing for s in linear.supports
                                          if isinstance(s, rl.BallBearingSupport)]
    housing = balls[0].housing
    assert housing.cyy == pytest.approx(2 * thesis.RIG_HOUSING_DAMPING_RATIO
                                        * math.sqrt(housing.kyy * housing.mass))
    # the run-up model's own static state (its Newton on the reduced model and the housings)
    # linearised again gives the linear model's frequencies. The static loads agree to 1e-6
    # of the largest (bearing B, ~455 N), which is 3e-5 of the load of bearing A (~14 N:
    # the belt holds the pulley end); the tangent stiffness goes as F^(1/3), so 1e-5 of A's
    # stiffness, of which a frequency takes at most half: 1e-5 (seen: 6e-6)
    at_rest = simulate_rotor(rotor, 0.0, 0.01, fs=2000.0)
    loads = -at_rest.bearing_forces[:, :, 0]
    again = rotor.with_supports([dataclasses.replace(s, load=tuple(loads[b]))
                                 for b, s in enumerate(balls)]
                                + [s for s in rotor.supports
                                   if not isinstance(s, rl.BallBearingSupport)])
    np.testing.assert_allclose(rl.modal(again, 0.0, n_modes=8).frequencies_hz,
                               rl.modal(linear, 0.0, n_modes=8).frequencies_hz, rtol=1e-5)
    # and the simulated housings sit on the linear model's springs under its loads and the
    # housing's weight: y_h = (F_y − m_h g)/k_yy, x_h = F_x/k_xx (to the loads' 1e-6)
    n = at_rest.reduced.T.shape[1]
    scale = np.abs(loads).max()
    for b, s in enumerate(linear.supports[:2]):
        h = s.housing
        expected = [s.load[0] / h.kxx, (s.load[1] - h.mass * 9.80665) / h.kyy]
        np.testing.assert_allclose(at_rest.states[2 * n + 4 * b : 2 * n + 4 * b + 2, 0],
                                   expected, rtol=0, atol=2e-6 * scale / h.kyy)


def test_static_start_is_in_equilibrium(rig):
    rotor, nodes = rig
    sim = simulate_rotor(rotor, 0.0, 0.05, fs=2000.0)
    # at rest nothing moves: the start is the static equilibrium (forces constant to 1e-6)
    f = sim.bearing_forces
    assert np.abs(f - f[:, :, :1]).max() < 1e-6 * np.abs(f[:, :, 0]).max()
    # the bearings and the belt's spring carry the weight of the rotor (shaft, disc, pulley)
    # and the belt's pull (300 N down). The spring's force comes from the pulley's
    # displacement recovered from the reduced coordinates; the pulley is an interior node:
    # its static sag is exact because the reduced basis holds the static correction for the
    # constant load (without it: 8e-4 of the weight off)
    belt = [s for s in rotor.supports if isinstance(s, rl.Belt)][0]
    spring = -belt.stiffness * sim.displacement(belt.node)[1][0]
    assert belt.pull == thesis.RIG_DIMENSIONS["belt_pull"] > 0
    assert f[:, 1, 0].sum() + spring == pytest.approx(rotor.mass * 9.80665 + belt.pull,
                                                      rel=1e-6)
    # and they are the loads the linearised rig was built with (the same static problem,
    # solved on the full model by linearise_ball_bearings): 1e-6 of the largest
    loads = np.array([s.load for s in rotor.supports if isinstance(s, rl.BallBearingSupport)])
    np.testing.assert_allclose(-f[:, :, 0], loads, atol=1e-6 * np.abs(loads).max())


def test_one_x_response_scales_with_the_unbalance(rig):
    # where the system is linear (well below the first critical, bearings loaded by the
    # weight), the 1× vibration grows in proportion to the unbalance: 30 g against 66 g at
    # 300 rpm, the last 2 s of 3 s (the start-up transient decays first). Measured ratio
    # 2.188 (x) and 2.204 (y) for 2.2; at 600 rpm the clearance nonlinearity shows (2.11).
    rotor, nodes = rig
    amps = []
    for mass in (0.030, 0.066):
        sim = simulate_rotor(rotor, rl.rpm(300.0), 3.0, fs=2000.0,
                             unbalance=[thesis.rig_unbalance(mass, nodes)])
        u = sim.displacement(nodes["disc"])[:, 2000:]
        spec = np.abs(np.fft.rfft((u - u.mean(axis=1, keepdims=True)) * np.hanning(u.shape[1])))
        f = np.fft.rfftfreq(u.shape[1], 1 / sim.fs)
        amps.append(spec[:, np.argmin(np.abs(f - 5.0))])
    np.testing.assert_allclose(amps[1] / amps[0], 0.066 / 0.030, rtol=0.02)


def test_motor_excitation_appears_at_the_belt_ratio_along_the_belt(rig):
    # the motor's order force acts vertically at the pulley at 10.99× the shaft speed
    # (thesis §5, belt ratio 300/27.3): at 600 rpm (10 Hz) a line at 109.9 Hz in the
    # housing acceleration (0.5 Hz bins) far above the level there without the motor (the
    # ball passes' broadband response; measured ×33 with 100 N at 1200 rpm, i.e. 25 N at
    # 600 rpm; test ×10), stronger vertically, along the belt, than horizontally (the rotor
    # couples the directions a little; measured 0.02, test 0.35)
    rotor, nodes = rig
    motor = thesis.rig_motor(force=100.0)
    line = 10.0 * thesis.RIG_BELT_RATIO
    levels = []
    for m in (None, motor):
        sim = simulate_rotor(rotor, rl.rpm(600.0), 2.0, fs=2000.0, motor=m)
        a = sim.housing_acceleration[1]  # bearing B, (x, y)
        a = a[:, 1000:] - a[:, 1000:].mean(axis=1, keepdims=True)
        spec = np.abs(np.fft.rfft(a * np.hanning(a.shape[1]), axis=1))
        f = np.fft.rfftfreq(a.shape[1], 1 / sim.fs)
        near = np.abs(f - line) <= 1.0
        levels.append(spec[:, near].max(axis=1))
    (_, y_without), (x_with, y_with) = levels
    assert y_with > 10 * y_without
    assert x_with < 0.35 * y_with
    with pytest.raises(ValueError, match="too low for the motor's order"):
        simulate_rotor(rotor, rl.rpm(1200.0), 0.1, fs=400.0, motor=motor)
    with pytest.raises(TypeError, match="motor must be a MotorExcitation"):
        simulate_rotor(rotor, rl.rpm(600.0), 0.1, motor=(0, 1.0))


@pytest.mark.slow
def test_stft_order_ridge_peaks_where_the_linear_campbell_diagram_puts_the_criticals(rig):
    # A slow run-up with a 1 g unbalance (2–5 N at the criticals, against ~250 N of weight:
    # the bearings stay near their static operating point) through the first bending modes.
    # The 1× ridge of the STFT Campbell diagram of the disc's motion has its two resonance
    # peaks where 1× crosses the linear model's first bending branches (rotorlab.campbell of
    # the same rig with the bearings linearised): 1570 rpm (mostly horizontal) and 1963 rpm
    # (vertical); both show in both directions. Measured: 1540–1550 and 1900 rpm (−1.3 to
    # −1.9 % and −3.2 %: the time-varying stiffness of the clearance bearings averages a
    # little softer than their cage-averaged tangent stiffness; the sweep, 100 rpm/s,
    # delays a peak by less than a segment step); 5 %.
    import scipy.signal as sps

    rotor, nodes = rig
    linear, _, _ = thesis.thesis_rig("improved", **thesis.RIG_FITTED)
    lin = rl.campbell(linear, np.linspace(rl.rpm(1000.0), rl.rpm(2400.0), 15), n_modes=4)
    first = np.sort([c.speed for c in lin.critical_speeds if c.order == 1.0])[:2]
    sim = simulate_rotor(rotor, rl.sim.runup(rl.rpm(1200.0), rl.rpm(2200.0), 10.0), fs=500.0,
                         unbalance=[thesis.rig_unbalance(0.001, nodes)])
    for direction in (0, 1):
        x = sim.displacement(nodes["disc"])[direction]
        st = rl.signal.stft_campbell(x, sim.fs, sim.speed, nperseg=500, noverlap=450)
        ridge = st.ridge(order=1.0)
        peaks, props = sps.find_peaks(ridge.amplitude, prominence=0.0)
        two = np.sort(ridge.speeds[peaks[np.argsort(props["prominences"])[-2:]]])
        np.testing.assert_allclose(two, first, rtol=0.05, err_msg=f"direction {direction}")


def test_progress_reports_the_fraction_done_and_changes_nothing(rig):
    # the run in pieces, each from the state the last ended in, is the same arithmetic:
    # bit-for-bit the same result; the fractions rise to exactly 1
    rotor, nodes = rig
    kwargs = dict(fs=2000.0, unbalance=[thesis.rig_unbalance(0.03, nodes)])
    whole = simulate_rotor(rotor, rl.sim.runup(0.0, rl.rpm(600.0), 0.5), **kwargs)
    seen = []
    pieces = simulate_rotor(rotor, rl.sim.runup(0.0, rl.rpm(600.0), 0.5), progress=seen.append,
                            **kwargs)
    np.testing.assert_array_equal(pieces.states, whole.states)
    np.testing.assert_array_equal(pieces.housing_acceleration, whole.housing_acceleration)
    assert len(seen) == rl.sim.rotor_sim.PROGRESS_STEPS and seen[-1] == 1.0
    assert np.all(np.diff(seen) > 0)
    with pytest.raises(TypeError, match="progress must be a callable"):
        simulate_rotor(rotor, rl.rpm(600.0), 0.01, progress=0.5)


def test_a_window_is_the_run_cut_in_time(rig):
    # a window is the very samples of the run between two times (time the last axis of every
    # array), and its displacements are the run's: an analyser started during the run
    rotor, nodes = rig
    run = simulate_rotor(rotor, rl.sim.runup(0.0, rl.rpm(600.0), 0.2), fs=2000.0)
    part = run.window(0.05, 0.1)
    keep = (run.time >= 0.05) & (run.time <= 0.1)
    assert part.time.tolist() == run.time[keep].tolist() and part.time.size == 101
    np.testing.assert_array_equal(part.states, run.states[:, keep])
    np.testing.assert_array_equal(part.speed, run.speed[keep])
    np.testing.assert_array_equal(part.housing_acceleration, run.housing_acceleration[..., keep])
    # (the same products of fewer columns: BLAS may sum them in another order, 1e-12)
    whole = run.displacement(nodes["disc"])
    np.testing.assert_allclose(part.displacement(nodes["disc"]), whole[:, keep], rtol=0,
                               atol=1e-12 * np.abs(whole).max())
    assert run.window(0.15).time[-1] == run.time[-1] and part.fs == run.fs
    with pytest.raises(ValueError, match="start=0.3 s"):
        run.window(0.3)
    with pytest.raises(ValueError, match="stop=0.01 s"):
        run.window(0.05, 0.01)
    with pytest.raises(ValueError, match="fewer than two samples"):
        run.window(0.1, 0.1)


def test_bad_input(rig):
    rotor, nodes = rig
    with pytest.raises(ValueError, match="lighter than the disc"):
        thesis.rig_unbalance(50.0)
    with pytest.raises(ValueError, match="too low for max_order"):
        simulate_rotor(rotor, rl.runup(0, rl.rpm(1200), 1.0), fs=200.0, max_order=11)
    with pytest.raises(ValueError, match="non-monotonic"):
        rl.sim.SpeedProfile(np.array([0.0, 2.0, 1.0]), np.array([0.0, 1.0, 2.0]))
    with pytest.raises(ValueError, match="no BallBearingSupport"):
        simulate_rotor(examples.friswell_overhung(6), 10.0, 0.1)
    with pytest.raises(ValueError, match=r"defects has node\(s\) \[20\] without a Ball"):
        simulate_rotor(rotor, 10.0, 0.01, defects={nodes["disc"]: [rl.sim.Spall("outer", 1e-3,
                                                                                1e-5)]})
    with pytest.raises(ValueError, match=r"defects\[10\]\[0\].width=0.2 m is wider"):
        simulate_rotor(rotor, 10.0, 0.01, defects={nodes["bearing_b"]: [rl.sim.Spall(
            "outer", 0.2, 1e-5)]})
