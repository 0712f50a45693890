"""Static load distribution and bearing stiffness against the continuous (Stribeck–Sjövall)
theory, equilibrium and the clearance effects of thesis Fig. 3.6."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import integrate

import rotorlab as rl
from rotorlab.bearing.stiffness import zero_round_off


def many_balls(n_balls=200, clearance=0.0):
    """A thin-section bearing with many small balls: the continuous load-zone limit."""
    d = 2e-3
    return rl.BallBearing(n_balls=n_balls, ball_diameter=d, pitch_diameter=0.3,
                          inner_groove_radius=0.52 * d, outer_groove_radius=0.52 * d,
                          clearance=clearance)


def sjovall_jr(eps):
    """Sjövall's radial integral J_r(ε) = (1/2π)∫ [1 − (1 − cos ψ)/(2ε)]^1.5 cos ψ dψ over
    the load zone (Harris & Kotzalas, eq. 7.22, point contact)."""
    lim = math.pi if eps >= 1.0 else math.acos(1.0 - 2.0 * eps)

    def f(psi):
        return max(1.0 - (1.0 - math.cos(psi)) / (2.0 * eps), 0.0) ** 1.5 * math.cos(psi)

    return integrate.quad(f, -lim, lim, epsabs=1e-13, epsrel=1e-12)[0] / (2.0 * math.pi)


def test_stribeck_number_for_zero_clearance():
    # Harris & Kotzalas Table 7.1: J_r(0.5) = 0.2288, so Q_max = F_r/(Z J_r) = 4.37 F_r/Z
    # (Stribeck). With 200 balls the discrete bearing is within 0.1 % of the integral.
    assert sjovall_jr(0.5) == pytest.approx(0.2288, abs=5e-5)
    b = many_balls(200)
    ld = rl.load_distribution(b, 2000.0, load_angle=0.7)
    assert ld.stribeck_number == pytest.approx(ld.max_ball_load * b.n_balls / 2000.0, rel=1e-14)
    assert ld.stribeck_number == pytest.approx(1 / sjovall_jr(0.5), rel=1e-3)
    assert ld.load_distribution_factor == pytest.approx(0.5, abs=1e-12)
    # no radial load: the number is undefined, and says so rather than dividing by zero
    pure_axial = rl.load_distribution(rl.bearing("6206"), 0.0, axial_load=500.0)
    assert pure_axial.stribeck_number == math.inf


@pytest.mark.parametrize("clearance", [5e-6, 20e-6, -5e-6])
def test_load_zone_matches_sjovall_integral_with_clearance(clearance):
    b = many_balls(360, clearance)
    fr = 3000.0
    ld = rl.load_distribution(b, fr)
    eps = ld.load_distribution_factor
    # F_r = Z Q_max J_r(ε) for the continuous zone; 360 balls: agreement to 0.2 %
    assert fr / (b.n_balls * ld.max_ball_load) == pytest.approx(sjovall_jr(eps), rel=2e-3)
    # clearance narrows the zone below ±90°, preload widens it
    half = math.degrees(ld.load_zone_half_angle)
    assert (half < 90.0) if clearance > 0 else (half > 90.0)


@settings(max_examples=40, deadline=None)
@given(load=st.floats(1e-3, 2e4), cage=st.floats(0.0, 2 * math.pi),
       angle=st.floats(-math.pi, math.pi), clearance=st.sampled_from([0.0, 10e-6, 40e-6, -5e-6]))
def test_equilibrium_for_any_load_and_cage_angle(load, cage, angle, clearance):
    b = rl.bearing("6206", clearance=clearance)
    ld = rl.load_distribution(b, load, load_angle=angle, cage_angle=cage)
    # the balls' forces on the ring balance the load (relative 1e-9)
    c, s = np.cos(ld.ball_angles), np.sin(ld.ball_angles)
    f = np.array([np.sum(ld.loads * np.cos(ld.contact_angles) * c),
                  np.sum(ld.loads * np.cos(ld.contact_angles) * s)])
    np.testing.assert_allclose(f, load * np.array([math.cos(angle), math.sin(angle)]),
                               rtol=1e-8, atol=1e-9 * load + 1e-11)
    assert ld.n_loaded >= 1 and np.all(np.isfinite(ld.loads))


def test_few_loaded_balls_and_tiny_loads():
    b = rl.bearing("6206")  # 40 µm clearance: tiny loads are carried by one or two balls
    for load in (1e-6, 1e-3, 1.0):
        ld = rl.load_distribution(b, load)
        assert 1 <= ld.n_loaded <= 2
        assert ld.radial_displacement > 0.5 * b.clearance  # the gap is taken up first
    # a load straight at a ball is carried by that ball alone
    ld = rl.load_distribution(b, 10.0, load_angle=0.0, cage_angle=0.0)
    assert ld.n_loaded == 1 and ld.loads[0] == pytest.approx(10.0, rel=1e-9)


def test_zero_load_inside_clearance_and_no_stiffness_error():
    b = rl.bearing("6206")
    ld = rl.load_distribution(b, 0.0)
    assert ld.n_loaded == 0 and np.all(ld.displacement == 0.0)
    with pytest.raises(ValueError, match="no ball touches"):
        rl.bearing_stiffness(b, 0.0)
    # a preloaded bearing is stiff at zero load
    assert rl.bearing_stiffness(rl.bearing("6206", clearance=-5e-6), 0.0).kyy > 0


def test_clearance_effect_as_in_thesis_fig_3_6():
    # larger clearance: fewer balls carry the load, the largest ball load rises, and the
    # ring moves further (thesis Fig. 3.6, Harris Fig. 7.4)
    results = [rl.load_distribution(rl.bearing("6206", clearance=c), 1000.0)
               for c in (-10e-6, 0.0, 20e-6, 60e-6)]
    n_loaded = [r.n_loaded for r in results]
    q_max = [r.max_ball_load for r in results]
    assert n_loaded == sorted(n_loaded, reverse=True) and n_loaded[0] > n_loaded[-1]
    assert q_max == sorted(q_max)
    eps = [r.load_distribution_factor for r in results]
    assert eps[0] > 0.5 and eps[1] == pytest.approx(0.5) and eps[-1] < 0.5


def test_axial_load_engages_all_balls_at_a_contact_angle():
    b = rl.bearing("6206")
    fa = 500.0
    ld = rl.load_distribution(b, 0.0, axial_load=fa)
    assert ld.n_loaded == b.n_balls
    np.testing.assert_allclose(ld.loads, ld.loads[0], rtol=1e-9)
    # Z Q sin α = F_a, and α exceeds the free contact angle (the contacts deflect)
    assert b.n_balls * ld.loads[0] * math.sin(ld.contact_angles[0]) == pytest.approx(fa, rel=1e-8)
    assert ld.contact_angles[0] > b.free_contact_angle


def test_stiffness_is_the_derivative_of_the_load():
    b = rl.bearing("6206")
    s = rl.bearing_stiffness(b, 800.0)
    # finite difference of the equilibrium displacement with load (central, 0.1 N)
    d_plus = rl.load_distribution(b, 800.1).displacement[1]
    d_minus = rl.load_distribution(b, 799.9).displacement[1]
    # dδ_y/dF_y = (K⁻¹)_yy: x and y couple at a cage angle without mirror symmetry
    compliance = np.linalg.inv(s.radial)[1, 1]
    assert -(d_plus - d_minus) / 0.2 == pytest.approx(compliance, rel=1e-6)


def test_stiffness_varies_over_a_ball_pitch_and_averages():
    b = rl.bearing("6206")
    s = rl.bearing_stiffness(b, 1000.0, cage_averaged=True, n_angles=32)
    k = s.radial_vs_angle[:, 1, 1]
    assert k.min() < s.kyy < k.max() and s.variation > 0.01
    assert s.kyy == pytest.approx(k.mean())
    # the variation repeats with the ball pitch
    one = rl.bearing_stiffness(b, 1000.0, cage_angle=0.1).kyy
    shifted = rl.bearing_stiffness(b, 1000.0, cage_angle=0.1 + 2 * math.pi / 9).kyy
    assert one == pytest.approx(shifted, rel=1e-9)


def test_kyy_follows_the_hertz_power_law_without_clearance():
    # zero clearance: δ ∝ F^(2/3) so k = dF/dδ ∝ F^(1/3)
    b = rl.bearing("6206", clearance=0.0)
    k1 = rl.bearing_stiffness(b, 500.0).kyy
    k8 = rl.bearing_stiffness(b, 4000.0).kyy
    assert k8 / k1 == pytest.approx(2.0, rel=1e-6)


def test_varying_compliance_is_non_monotonic_in_clearance():
    # the quasi-static vibration at the ball-pass rate changes with clearance, but not
    # monotonically: as the clearance grows the number of loaded balls steps down, and the
    # peak-to-peak jumps at each step and eases between them
    ptp = [rl.varying_compliance(rl.bearing("6206", clearance=c), 500.0, n_angles=48).peak_to_peak
           for c in np.linspace(0.0, 40e-6, 21)]
    d = np.diff(ptp)
    assert np.any(d > 0) and ptp[-1] > ptp[0]


def test_linearise_ball_bearings_matches_the_static_reactions():
    from rotorlab import examples

    r = examples.overhung_rotor()
    b = rl.bearing("6206")
    rb = rl.linearise_ball_bearings(r.with_supports(
        [rl.BallBearingSupport(s.node, b) for s in r.supports]))
    loads = np.array([s.load for s in rb.supports])
    assert loads[:, 1].sum() == pytest.approx(-r.mass * 9.80665, rel=1e-9)
    # the overhung disc lifts the first bearing: the shaft pushes it up
    assert loads[0, 1] > 0 > loads[1, 1]
    m = rl.modal(rb, 0.0, n_modes=4)
    assert np.all(m.frequencies_hz > 0)
    with pytest.raises(ValueError, match="no operating load"):
        _ = rl.BallBearingSupport(0, b).stiffness


def test_bad_load_arguments():
    b = rl.bearing("6206")
    with pytest.raises(ValueError, match="radial_load=-1 N"):
        rl.load_distribution(b, -1.0)
    with pytest.raises(ValueError, match="axial_load"):
        rl.load_distribution(b, 1.0, axial_load=float("inf"))
    with pytest.raises(TypeError):
        rl.load_distribution("6206", 1.0)


def test_load_zone_under_combined_load_covers_the_loaded_balls():
    # with an axial load the zone widens: every loaded ball lies inside ±ψ_l about the
    # radial displacement and every ball outside it carries nothing
    b = rl.bearing("6206")
    for fa in (0.0, 300.0, 1000.0):
        ld = rl.load_distribution(b, 1000.0, axial_load=fa)
        half = ld.load_zone_half_angle
        direction = math.atan2(ld.displacement[1], ld.displacement[0])
        off = np.abs(np.angle(np.exp(1j * (ld.ball_angles - direction))))
        assert np.all(off[ld.loads > 0] <= half + 1e-9)
        assert np.all(ld.loads[off > half + 1e-9] == 0)
    assert rl.load_distribution(b, 1000.0, axial_load=1000.0).load_zone_half_angle == math.pi


@pytest.mark.parametrize("clearance", [-8e-6, 0.0, 40e-6])
@pytest.mark.parametrize("axial", [0.0, 100.0, 300.0])
def test_load_zone_with_axial_load_contains_exactly_the_loaded_balls(clearance, axial):
    b = rl.bearing("6206", clearance=clearance)
    for cage in np.linspace(0.0, 0.7, 6):
        ld = rl.load_distribution(b, 1000.0, axial_load=axial, cage_angle=cage)
        half = ld.load_zone_half_angle
        centre = math.atan2(ld.displacement[1], ld.displacement[0])
        phi = np.angle(np.exp(1j * (ld.ball_angles - centre)))
        np.testing.assert_array_equal(np.abs(phi) < half, ld.loads > 0)


# --- shortcuts of the stiffness: turned, over a pitch at once, round-off cleared -------------

def test_rotated_stiffness_is_the_stiffness_under_the_turned_load():
    # invariant: the bearing is axisymmetric but for the balls, so turning the load and the
    # cage together turns the equilibrium and its stiffness (tilt included) rigidly
    b = rl.bearing("6206")
    ref = rl.bearing_stiffness(b, 800.0, axial_load=150.0, load_angle=-0.5 * math.pi,
                               n_angles=8, include_tilt=True)
    for angle in (0.4, 2.0, -2.9):
        turned = ref.rotated(angle)
        direct = rl.bearing_stiffness(b, 800.0, axial_load=150.0,
                                      load_angle=-0.5 * math.pi + angle,
                                      cage_angle=float(turned.cage_angles[0]), n_angles=8,
                                      include_tilt=True)
        scale = np.abs(direct.matrix).max()
        np.testing.assert_allclose(turned.radial_vs_angle, direct.radial_vs_angle,
                                   atol=1e-12 * scale)
        np.testing.assert_allclose(turned.radial, direct.radial, atol=1e-12 * scale)
        np.testing.assert_allclose(turned.matrix, direct.matrix, atol=1e-12 * scale)
        tilt_scale = np.abs(direct.tilt).max()
        np.testing.assert_allclose(turned.tilt, direct.tilt, atol=1e-11 * tilt_scale)
        np.testing.assert_allclose(turned.displacements, direct.displacements, atol=1e-15)
        np.testing.assert_allclose(turned.load, direct.load, atol=1e-9)
        assert turned.variation == pytest.approx(direct.variation, rel=1e-9)
    assert ref.rotated(0.0).matrix.tolist() == ref.matrix.tolist()
    with pytest.raises(ValueError, match="angle=inf rad"):
        ref.rotated(math.inf)


@pytest.mark.parametrize("clearance, radial, axial", [(40e-6, 1000.0, 0.0), (0.0, 3000.0, 200.0),
                                                    (-5e-6, 0.0, 0.0), (40e-6, 0.0, 300.0)])
def test_bearing_stiffness_solves_the_equilibria_of_load_distribution(clearance, radial, axial):
    # the equilibria over a pitch are solved together (batched Newton); each must be the one
    # load_distribution finds alone at that cage angle, to its tolerance (1e-10 of the load:
    # 1e-12 of the stiffness scale is well inside it, 1e-15 m of the displacements too)
    b = rl.bearing("6206", clearance=clearance)
    together = rl.bearing_stiffness(b, radial, axial_load=axial, n_angles=20, cage_angle=0.1,
                                    include_tilt=True)
    alone = [rl.load_distribution(b, radial, axial_load=axial, cage_angle=a)
             for a in together.cage_angles]
    scale = np.abs(together.matrix).max()
    np.testing.assert_allclose(together.cage_angles, 0.1 + np.arange(20) * 2 * np.pi / (9 * 20))
    np.testing.assert_allclose(together.radial_vs_angle, [r.stiffness[:2, :2] for r in alone],
                               atol=1e-12 * scale)
    np.testing.assert_allclose(together.matrix, alone[0].stiffness, atol=1e-12 * scale)
    np.testing.assert_allclose(together.displacements, [r.displacement for r in alone],
                               atol=1e-15)
    np.testing.assert_allclose(together.load, alone[0].load, atol=1e-9)
    assert not together.cage_averaged and together.tilt.shape == (5, 5)


def test_bearing_stiffness_refuses_bad_input():
    b = rl.bearing("6206")
    with pytest.raises(ValueError, match="no ball touches"):
        rl.bearing_stiffness(b, 0.0)
    with pytest.raises(ValueError, match="radial_load=-1 N"):
        rl.bearing_stiffness(b, -1.0)
    with pytest.raises(ValueError, match=r"axial_load=1e\+09 N: it must lie in \[0, "):
        rl.bearing_stiffness(b, 1.0, axial_load=1e9)
    with pytest.raises(ValueError, match="n_angles=0"):
        rl.bearing_stiffness(b, 1.0, n_angles=0)
    with pytest.raises(TypeError, match="n_angles must be an integer"):
        rl.bearing_stiffness(b, 1.0, n_angles=2.0)
    with pytest.raises(TypeError, match="bearing must be a BallBearing"):
        rl.bearing_stiffness("6206", 1000.0)
    with pytest.raises(ValueError, match="load_angle=nan rad"):
        rl.bearing_stiffness(b, 1000.0, load_angle=math.nan)


def test_mean_radial_is_the_cage_averaged_stiffness():
    b = rl.bearing("6206")
    each = rl.bearing_stiffness(b, 1000.0, n_angles=12)
    averaged = rl.bearing_stiffness(b, 1000.0, n_angles=12, cage_averaged=True)
    np.testing.assert_array_equal(each.mean_radial, averaged.radial)
    np.testing.assert_array_equal(averaged.mean_radial, averaged.radial)


def test_zero_round_off_clears_what_symmetry_cancels():
    b = rl.bearing("6206")
    # a ball right under the load along −y: the ball set is mirror-symmetric about the load
    # line, so k_xy vanishes; it comes out as round-off
    k = rl.load_distribution(b, 1000.0, cage_angle=-0.5 * math.pi).stiffness
    assert 0.0 < abs(k[0, 1]) < 1e-12 * np.abs(k).max()
    clean = zero_round_off(k)
    assert clean[0, 1] == clean[1, 0] == 0.0
    np.testing.assert_array_equal(np.diag(clean), np.diag(k))
    assert k[0, 1] != 0.0  # a copy: the result's own matrix stays as computed
    # averaged over a pitch sampled symmetrically about the load line, likewise
    mean = rl.bearing_stiffness(b, 1000.0, n_angles=20).mean_radial
    assert mean[0, 1] != 0.0 and zero_round_off(mean)[0, 1] == 0.0
    # a real coupling stays: at a cage angle without the mirror symmetry k_xy is ~1e-2 of k
    generic = rl.load_distribution(b, 1000.0, cage_angle=0.1).stiffness
    np.testing.assert_array_equal(zero_round_off(generic)[:2, :2], generic[:2, :2])
    np.testing.assert_array_equal(zero_round_off(np.zeros((2, 2))), 0.0)
    assert zero_round_off(k, 0.0).tolist() == k.tolist()
    with pytest.raises(ValueError, match=r"relative_tolerance=1: it must lie in \[0, 1\)"):
        zero_round_off(k, 1.0)
    with pytest.raises(ValueError, match="stiffness contains nan"):
        zero_round_off([[1.0, math.nan]])
    with pytest.raises(ValueError, match="at least one term"):
        zero_round_off([])
    with pytest.raises(TypeError, match="stiffness must be an array"):
        zero_round_off("k")


def test_linearise_with_a_belt_pull_on_two_bearings_gives_the_statically_determinate_loads():
    # two ball bearings (no tilt bushing) and a belt pulling 300 N down at node 0: the
    # reactions of a beam on two supports do not depend on the supports' stiffness, so very
    # stiff linear springs give them too (to 1e-6 of the load: the springs' 1e12 N/m). The
    # nonlinear solution with clearance must find the same loads
    from rotorlab import examples

    r = examples.overhung_rotor()
    b = rl.bearing("6206")
    belt = rl.Belt(0, 0.0, pull=300.0)
    nonlinear = rl.linearise_ball_bearings(r.with_supports(
        [rl.BallBearingSupport(s.node, b) for s in r.supports] + [belt]))
    loads = np.array([s.load for s in nonlinear.supports[:2]])
    stiff = rl.static_deflection(r.with_supports(
        [rl.LinearBearing(s.node, 1e12) for s in r.supports] + [belt]))
    np.testing.assert_allclose(loads, stiff.bearing_loads[:2], atol=1e-6 * np.abs(loads).max())
    assert loads[:, 1].sum() == pytest.approx(-(r.mass * 9.80665 + 300.0), rel=1e-9)


def test_a_bearing_left_floating_in_its_clearance_warns_and_has_no_stiffness(monkeypatch):
    # the rig without its belt pull: the stiff belt spring holds the pulley end and the
    # overhung disc's moment lifts the shaft at bearing A off its lower balls, but not as far
    # as the upper ones — A floats. linearise says so, gives it load (0, 0) and no stiffness
    # (the tangent stiffness falls to zero with the load as F^(1/3)), never a division by zero
    from rotorlab import rig

    monkeypatch.setitem(rig.RIG_DIMENSIONS, "belt_pull", 0.0)
    with pytest.warns(UserWarning, match="node 5 floats in its clearance"):
        rotor, _, _ = rig.thesis_rig("improved", **rig.RIG_FITTED)
    a = rotor.supports[0]
    assert a.load == (0.0, 0.0) and np.all(a.stiffness == 0.0)
    assert a.housing is not None  # in its housing, as the linear model and the run-up have it
    assert np.all(rl.BallBearingSupport(0, rl.bearing("6206"), load=(0.0, 0.0)).stiffness == 0)
