"""Model updating (rotorlab.linear.update_model) on problems whose answer is known."""

import math
import warnings

import numpy as np
import pytest

from rotorlab.linear.updating import update_model

MASSES = (2.0, 1.0)  # kg


def chain(p):
    """Natural frequencies (Hz) of ground–k1–m1–k2–m2: the 2×2 eigenproblem in closed form."""
    k1, k2 = p["k1"], p["k2"]
    m1, m2 = MASSES
    a, b, c = m1 * m2, -(m1 * k2 + m2 * (k1 + k2)), k1 * k2
    disc = math.sqrt(b * b - 4 * a * c)
    w2 = np.array([(-b - disc) / (2 * a), (-b + disc) / (2 * a)])
    return np.sqrt(w2) / (2 * math.pi)


TRUE = dict(k1=3.0e5, k2=1.2e5)
BOUNDS = dict(k1=(1e3, 1e8), k2=(1e3, 1e8))


def test_recovers_the_parameters_that_made_the_measurements():
    # two frequencies, two stiffnesses: the measurements determine them; from a start a
    # decade off the fit returns them to 1e-6 (least_squares' default tolerances, log space)
    measured = chain(TRUE)
    fit = update_model(chain, measured, dict(k1=3e4, k2=1e6), BOUNDS)
    assert fit.success and fit.at_bound == ()
    for name, value in TRUE.items():
        assert fit.parameters[name] == pytest.approx(value, rel=1e-6)
    np.testing.assert_allclose(fit.errors_percent, 0.0, atol=1e-6)


def test_sensitivities_are_the_logarithmic_derivatives():
    # one mass on one spring: f ∝ √k, so 1 % more k moves f by 100·(√1.01 − 1) = 0.4988 %
    def single(p):
        return np.array([math.sqrt(p["k"] / 3.0) / (2 * math.pi)])

    fit = update_model(single, single(dict(k=1e5)), dict(k=1e5), dict(k=(1e3, 1e7)))
    assert fit.sensitivity[0, 0] == pytest.approx(100 * (math.sqrt(1.01) - 1), rel=1e-9)


def test_a_fit_that_cannot_converge_says_so_and_keeps_the_best_model():
    measured = chain(TRUE)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fit = update_model(chain, measured, dict(k1=3e3, k2=1e7), BOUNDS, max_evaluations=3)
    assert not fit.success
    assert any("did not converge" in str(w.message) for w in caught)
    assert all(np.isfinite(v) and BOUNDS[n][0] <= v <= BOUNDS[n][1]
               for n, v in fit.parameters.items())
    # the best model seen, never worse than the start
    start = np.linalg.norm(chain(dict(k1=3e3, k2=1e7)) / measured - 1)
    assert np.linalg.norm(fit.errors_percent / 100) <= start


def test_bad_arguments():
    measured = chain(TRUE)
    with pytest.raises(ValueError, match="within its bounds"):
        update_model(chain, measured, dict(k1=1e2, k2=1e5), BOUNDS)
    with pytest.raises(ValueError, match="exactly the parameters"):
        update_model(chain, measured, dict(k1=1e5, k2=1e5), dict(k1=(1e3, 1e8)))
    with pytest.raises(ValueError, match="initial"):
        update_model(chain, measured, dict(k1=-1.0, k2=1e5), BOUNDS)
    with pytest.raises(ValueError, match="measured"):
        update_model(chain, [-1.0, 2.0], dict(k1=1e5, k2=1e5), BOUNDS)


def _single(p):
    return np.array([math.sqrt(p["k"] / 3.0) / (2 * math.pi)])


def test_at_bound_means_within_the_stated_log_distance_of_a_bound():
    # the measurement wants k = 1e8 N/m beyond the upper bound 1e7: the fit stops at (or a
    # termination tolerance short of) 1e7, and that counts as "on a bound" whatever the
    # optimiser's last digits (they depend on the machine's arithmetic)
    from rotorlab.linear.updating import AT_BOUND_TOLERANCE

    fit = update_model(_single, _single(dict(k=1e8)), dict(k=1e5), dict(k=(1e3, 1e7)))
    assert fit.at_bound == ("k",)
    assert abs(math.log(fit.parameters["k"] / 1e7)) <= AT_BOUND_TOLERANCE
    # 5 % inside the bound (ln 0.95 = -0.051, five times the tolerance) is identified
    fit = update_model(_single, _single(dict(k=0.95e7)), dict(k=1e5), dict(k=(1e3, 1e7)))
    assert fit.at_bound == ()
    assert fit.parameters["k"] == pytest.approx(0.95e7, rel=1e-6)
