"""rotorlab.bearing.clearance_sweep: the varying compliance against clearance, every point
solved together. Each point is exactly the equilibrium load_distribution finds, with the
tangent stiffness bearing_stiffness reports there, and the sweep meets its limits."""

import math

import numpy as np
import pytest

import rotorlab as rl
from rotorlab.bearing import ClearanceSweep, clearance_sweep

B = rl.bearing("6206")
CLEARANCES = np.array([-10e-6, 0.0, 20e-6, 40e-6])


@pytest.mark.parametrize(
    "radial, axial, angle", [(1000.0, 0.0, -0.5 * math.pi), (3000.0, 200.0, 0.3), (0.0, 400.0, 0.0)]
)
def test_each_point_is_the_load_distribution_equilibrium(radial, axial, angle):
    s = clearance_sweep(B, radial, CLEARANCES, axial_load=axial, load_angle=angle, n_offsets=3)
    assert isinstance(s, ClearanceSweep)
    assert s.displacements.shape == (4, 3, 3) and s.stiffness.shape == (4, 3, 3, 3)
    pitch = 2 * math.pi / B.n_balls
    np.testing.assert_allclose(s.cage_offsets, [0.0, pitch / 4, pitch / 2])
    for i, c in enumerate(CLEARANCES):
        b = rl.bearing("6206", clearance=float(c))
        along = []
        for j, offset in enumerate(s.cage_offsets):
            ld = rl.load_distribution(
                b, radial, axial_load=axial, load_angle=angle, cage_angle=angle + offset
            )
            np.testing.assert_allclose(s.displacements[i, j], ld.displacement, rtol=0, atol=1e-12)
            scale = np.abs(ld.stiffness).max()
            np.testing.assert_allclose(s.stiffness[i, j], ld.stiffness, rtol=0, atol=1e-7 * scale)
            assert s.loaded[i, j] == ld.n_loaded
            along.append(ld.displacement[:2] @ [math.cos(angle), math.sin(angle)])
        assert s.peak_to_peak[i] == pytest.approx(max(along) - min(along), abs=1e-13)
        assert tuple(s.n_loaded[i]) == (min(s.loaded[i]), max(s.loaded[i]))


def test_at_zero_clearance_it_is_bearing_stiffness_at_the_same_load():
    # four cage angles over a pitch from a ball under the load: the sweep's 0, ¼ and ½ pitch
    theta = -0.5 * math.pi
    bs = rl.bearing_stiffness(
        rl.bearing("6206", clearance=0.0), 1500.0, load_angle=theta, cage_angle=theta, n_angles=4
    )
    s = clearance_sweep(B, 1500.0, [0.0], load_angle=theta)
    scale = np.abs(bs.matrix).max()
    np.testing.assert_allclose(
        s.stiffness[0, :, :2, :2], bs.radial_vs_angle[:3], rtol=0, atol=1e-7 * scale
    )
    np.testing.assert_allclose(s.displacements[0], bs.displacements[:3], rtol=0, atol=1e-12)


def test_it_agrees_with_the_full_pitch_varying_compliance():
    c = np.array([0.0, 20e-6, 45e-6])
    s = clearance_sweep(B, 1000.0, c)
    for i, ci in enumerate(c):
        full = rl.varying_compliance(
            rl.bearing("6206", clearance=float(ci)), 1000.0, n_angles=96
        ).peak_to_peak
        # half a pitch at 3 points: never more than the full pitch, within a few nm of it
        assert s.peak_to_peak[i] <= full * (1 + 1e-9) + 1e-15
        assert s.peak_to_peak[i] == pytest.approx(full, abs=0.02e-6)


@pytest.mark.parametrize("name, clearance", [("6206", 20e-6), ("6206", 45e-6), ("6002", 0.0),
                                             ("6206", -5e-6)])
def test_one_clearance_is_the_full_pitch_varying_compliance(name, clearance):
    # the point the load app shows for the current clearance, on another bearing and under
    # preload too
    b = rl.bearing(name, clearance=clearance)
    full = rl.varying_compliance(b, 1000.0, n_angles=96).peak_to_peak
    s = clearance_sweep(b, 1000.0, [b.clearance])
    # the two symmetric positions are the extremes away from the sign changes; close to one
    # the 3-point sampling may miss a few nm (1 % of the curve's scale of ~1 µm)
    assert s.peak_to_peak[0] <= full * (1 + 1e-9) + 1e-15
    assert s.peak_to_peak[0] == pytest.approx(full, abs=0.02e-6)
    n_min, n_max = s.n_loaded[0]
    assert n_max - n_min in (0, 1)


def test_it_is_non_monotonic_and_the_loaded_balls_step_down():
    s = clearance_sweep(B, 1000.0, np.arange(0.0, 61e-6, 2.5e-6))
    d = np.diff(s.peak_to_peak)
    assert np.any(d > 0) and np.any(d < 0)
    # the fewest loaded balls never rise with clearance, and fall from 4 to 2
    assert np.all(np.diff(s.n_loaded[:, 0]) <= 0)
    assert s.n_loaded[0, 0] == 4 and s.n_loaded[-1, 0] == 2


def test_limits():
    # unloaded inside the clearance: the ring rests centred, no ball loaded, no motion
    free = clearance_sweep(B, 0.0, [0.0, 40e-6])
    np.testing.assert_array_equal(free.displacements, 0.0)
    np.testing.assert_array_equal(free.n_loaded, 0)
    np.testing.assert_array_equal(free.peak_to_peak, 0.0)
    # a preload holds every ball and shrinks the motion; a large clearance leaves few balls
    s = clearance_sweep(B, 1000.0, [-20e-6, 60e-6])
    assert tuple(s.n_loaded[0]) == (9, 9) and s.n_loaded[1, 0] <= 3
    assert 0.0 <= s.peak_to_peak[0] < 0.1 * s.peak_to_peak[1]
    # the load is carried: the stiffness is positive definite at every point
    assert np.all(np.linalg.eigvalsh(s.stiffness[..., :2, :2]) > 0.0)


def test_bad_arguments_are_named():
    with pytest.raises(TypeError, match="BallBearing"):
        clearance_sweep("6206", 1000.0, [0.0])
    with pytest.raises(ValueError, match="radial_load"):
        clearance_sweep(B, -1.0, [0.0])
    with pytest.raises(ValueError, match="axial_load"):
        clearance_sweep(B, 1.0, [0.0], axial_load=math.nan)
    with pytest.raises(ValueError, match="clearances"):
        clearance_sweep(B, 1.0, [])
    with pytest.raises(ValueError, match="clearances"):
        clearance_sweep(B, 1.0, [0.0, math.inf])
    with pytest.raises(ValueError, match="clearance="):
        clearance_sweep(B, 1.0, [0.0, -5e-3])  # beyond −0.1·D
    with pytest.raises(ValueError, match="n_offsets"):
        clearance_sweep(B, 1.0, [0.0], n_offsets=1)


def test_a_load_beyond_hertz_theory_is_refused_as_in_load_distribution():
    # the same range as load_distribution: past max_load a ball would be crushed far outside
    # Hertz theory, and the sweep would give a number that means nothing
    from rotorlab.bearing.load import max_load

    b = rl.bearing("6206")
    limit = max_load(b)
    with pytest.raises(ValueError, match=r"radial_load=.* must lie in \[0, "):
        clearance_sweep(b, 1.01 * limit, [b.clearance])
    with pytest.raises(ValueError, match=r"axial_load=.* must lie in \[0, "):
        clearance_sweep(b, 100.0, [b.clearance], axial_load=1.01 * limit)
