"""The thesis rig: the support-model ordering comes out of the physics, the assumed
dimensions reproduce the thesis's primitive-joint models, and model updating brings the
improved model within a few per cent of the measured frequencies (thesis Table 6.1)."""

import numpy as np
import pytest

from rotorlab import rig


@pytest.fixture(scope="module")
def table():
    return {v: rig.thesis_rig_frequencies(v) for v in rig.RIG_VARIANTS[:3]}


def test_primitive_joint_models_match_thesis_table_4_9(table):
    # the unknown span, overhang and disc thickness were chosen for this (RIG_DIMENSIONS):
    # a regression check of that calibration, 3 % on the bending modes. The torsion is not
    # calibrated: with the drive clamped at the pulley, 60 mm from bearing A (a choice made
    # for the second bending mode, see RIG_DIMENSIONS), it is 48.9 Hz for the thesis's
    # 45.59 (+7.2 %, measured): the thesis's shaft is longer from drive to disc. 8 %.
    bending = [0, 1, 3, 4]
    for variant in ("cylindrical", "spherical"):
        thesis = np.asarray(rig.THESIS_FREQUENCIES[variant])
        np.testing.assert_allclose(table[variant][bending], thesis[bending], rtol=0.03)
        assert table[variant][2] == pytest.approx(thesis[2], rel=0.08)


def test_support_model_ordering_comes_from_the_physics(table):
    # cylindrical joints clamp the tilt, spherical joints free it, ball bearings add the
    # Hertz and clearance compliance: each step lowers every bending frequency
    for mode in (0, 1, 3, 4):
        assert table["cylindrical"][mode] > table["spherical"][mode] > table["ball-bearing"][mode]
    # the load zone under gravity makes the ball bearings stiffer vertically than
    # horizontally: the horizontal bending modes sit below the vertical ones
    assert table["ball-bearing"][0] < table["ball-bearing"][1]
    assert table["ball-bearing"][3] < table["ball-bearing"][4]
    # torsion does not depend on the lateral supports
    assert len({round(table[v][2], 9) for v in table}) == 1


def test_bad_rig_arguments():
    with pytest.raises(ValueError, match="variant='rigid'"):
        rig.thesis_rig("rigid")
    with pytest.raises(ValueError, match="unknown rig parameters"):
        rig.thesis_rig("improved", housing_kz=1.0)
    with pytest.raises(ValueError, match="belt_stiffness"):
        rig.thesis_rig("improved", belt_stiffness=-1.0)


@pytest.fixture(scope="module")
def fit():
    return rig.fit_thesis_rig()


@pytest.mark.slow
def test_improved_model_fit_lands_within_a_few_percent_of_the_measurements(fit):
    # thesis Table 6.1, measured: 27.21, 31.35, 44.72, 169.27, 174.48 Hz. The fit reaches
    # 0.1–1.2 % (measured); 2 % is the test. The thesis's own improved model is off by up to
    # 4.2 % (28.36 Hz for 27.21): the fitted model must do better than that
    assert fit.success
    np.testing.assert_allclose(fit.frequencies_hz, rig.THESIS_FREQUENCIES["measured"],
                               rtol=0.02)
    thesis = np.asarray(rig.THESIS_FREQUENCIES["improved"])
    measured = np.asarray(rig.THESIS_FREQUENCIES["measured"])
    assert np.abs(fit.errors_percent).max() < np.abs(100 * (thesis / measured - 1)).max()
    # and the fitted model is the model: evaluating it again gives the reported frequencies
    np.testing.assert_allclose(rig.thesis_rig_frequencies("improved", **fit.parameters),
                               fit.frequencies_hz, rtol=1e-12)


@pytest.mark.slow
def test_rig_fitted_is_the_fit_rounded(fit):
    # RIG_FITTED is the fit rounded to two digits (5 %), and as good: within 1.5 % (measured
    # 1.19 % at most)
    for name, value in rig.RIG_FITTED.items():
        assert value == pytest.approx(fit.parameters[name], rel=0.05), name
    np.testing.assert_allclose(rig.thesis_rig_frequencies("improved", **rig.RIG_FITTED),
                               rig.THESIS_FREQUENCIES["measured"], rtol=0.015)


@pytest.mark.slow
def test_fitted_parameters_stay_inside_their_bounds(fit):
    for name, value in fit.parameters.items():
        low, high = rig.RIG_BOUNDS[name]
        assert low <= value <= high, name
    # a parameter that ends on a bound does so because the frequencies no longer feel it
    # (the horizontal housing, rigid next to the bearing's ~1e7 N/m): < 0.01 % per 1 %
    names = list(fit.parameters)
    for name in fit.at_bound:
        assert np.abs(fit.sensitivity[:, names.index(name)]).max() < 0.01, name


def test_rig_campbell_first_bending_hardly_moves_second_bending_splits():
    # thesis §6 (Fig. 6.8): over 0–1200 rpm the first bending pair of the updated rig moves
    # by under 3 % (measured 2.5 % at most: the disc's gyroscopic moment is small at these
    # frequencies), the second pair, dominated by the disc's tilt, splits: its gap grows
    # from 8.2 Hz to 33.6 Hz (measured), i.e. more than threefold
    import rotorlab as rl

    rotor, _, _ = rig.thesis_rig("improved", **rig.RIG_FITTED)
    camp = rl.campbell(rotor, np.linspace(0.0, rl.rpm(1200.0), 13), n_modes=4)
    f = camp.frequencies_hz
    assert np.all(np.abs(f[:, :2] / f[0, :2] - 1.0) < 0.03)
    gap = f[:, 3] - f[:, 2]
    assert gap[-1] > 3.0 * gap[0]
    assert np.all(np.diff(gap) > 0)  # the split widens steadily with speed
