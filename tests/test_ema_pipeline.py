"""The virtual modal test end to end on the thesis rig (issue 13 §4): records simulated by
``ema.measurement``, FRFs estimated by ``ema.frf``, modes identified by ``ema.identify``,
against the modal analysis of the very model under test (``rl.modal``), as a clean test
should give them."""

import warnings

import numpy as np
import pytest

import rotorlab as rl
from rotorlab import rig
from rotorlab.ema import measurement as me
from rotorlab.ema.frf import estimate_frf
from rotorlab.ema.identify import lscf

#: roving points along the shaft (nodes of the improved rig), the hit at the disc's node
POINTS = (0, 2, 4, 5, 8, 10, 12, 15, 18, 20)
HIT = 20
BAND = (5.0, 400.0)  # Hz: the thesis's band of interest (its five modes are below 400 Hz)


@pytest.fixture(scope="module")
def identified():
    rotor, _, _ = rig.thesis_rig("improved", **rig.RIG_FITTED)
    # 8 s records decay fully at 2 % damping (no leakage); a massless accelerometer leaves
    # every row of the FRF matrix the same system, so one set of poles fits them all
    acquisition = me.Acquisition(fs=2560.0, record_length=8.0, n_averages=1)
    found = {}
    for direction in "xy":
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", me.MeasurementWarning)
            test = me.simulate_impact_test(
                rotor, me.TestPoint(HIT, direction), [me.TestPoint(n, direction) for n in POINTS],
                hammer=me.Hammer.with_tip("plastic"), accelerometer=me.Accelerometer(),
                acquisition=acquisition, added_damping_ratio=0.02, seed=1)
        estimate = estimate_frf(test.force, test.response, test.fs).as_kind("receptance")
        keep = (estimate.frequency_hz >= BAND[0]) & (estimate.frequency_hz <= BAND[1])
        modes = lscf(estimate.frequency_hz[keep], estimate.values[:, keep], BAND,
                     30).identify_modes()
        found[direction] = (modes, rl.modal(test.model(0), 0.0, 12))
    return found


@pytest.mark.parametrize("direction", ["x", "y"])
def test_a_clean_test_identifies_the_models_modes(identified, direction):
    # issue 13 §4 asks 0.2 % of modal for a clean test; noise-free records of the exact
    # model leave only the estimator's fit: measured ≤ 1.2e-5 in frequency and ≤ 1e-4 in
    # damping over three BLAS kernels (the vertical mode seen by a horizontal hit is the
    # least accurate: it is barely excited), so 1e-4 and 1e-2 here. Both are the undamped
    # natural frequency |λ|/2π (modal's frequencies_hz is the damped one, ζ²/2 = 2e-4 lower).
    modes, model = identified[direction]
    f_model = model.natural_frequencies_hz
    zeta_model = model.damping_ratios
    assert modes.frequency_hz.size >= 4
    for f, zeta in zip(modes.frequency_hz, modes.damping_ratio, strict=True):
        nearest = int(np.argmin(np.abs(f_model - f)))
        assert f == pytest.approx(f_model[nearest], rel=1e-4), (f, f_model)
        assert zeta == pytest.approx(zeta_model[nearest], rel=1e-2), (zeta, zeta_model[nearest])


def test_the_first_bending_pair_is_found_in_both_directions(identified):
    # the rig's first bending modes (27.2 and 31.1 Hz in the updated model; thesis Table 6.1
    # measured 27.21 and 31.35 Hz) are seen by a hit in either direction
    model = identified["x"][1].natural_frequencies_hz
    for direction in "xy":
        got = identified[direction][0].frequency_hz
        for f in model[:2]:
            assert np.min(np.abs(got - f)) / f < 1e-4, (direction, f, got)
