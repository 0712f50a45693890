"""Degenerate modes have one order and one basis, whatever the CPU or BLAS kernel.

An axisymmetric rotor's x/y pairs are exactly degenerate at rest: LAPACK returns any basis
of each pair, split in the 10th digit in either order, and the choice changed with the
OpenBLAS kernel (branch numbers and whirl labels of a Campbell diagram swapped). The rule
(rotorlab.linear._common.canonical_degenerate_modes): at rest a pair is the limit of the
spinning rotor's modes, backward before forward; pairs that speed does not split are planar,
x before y. These tests check the rule's invariants: it depends on the span of each cluster
only (a rotated input basis gives the same output), and it is continuous in speed.
"""

import numpy as np
import pytest

import rotorlab as rl
from rotorlab import examples
from rotorlab.linear._common import (
    canonical_degenerate_modes,
    state_space_eig,
    x_translation_map,
)
from rotorlab.linear.campbell import _mac

OVERHUNG = examples.overhung_rotor()


def _random_rotation_within_pairs(vec, rng):
    """Mix each adjacent pair of columns by a random unitary, as another BLAS kernel may."""
    out = vec.copy()
    for j in range(0, vec.shape[1] - 1, 2):
        a = rng.normal(size=(2, 2)) + 1j * rng.normal(size=(2, 2))
        q, _ = np.linalg.qr(a)
        out[:, j : j + 2] = vec[:, j : j + 2] @ q
    return out


def test_the_rule_depends_only_on_the_span_of_each_cluster():
    # the same eigen-spaces in any basis and either order give the same modes to rounding
    M, K, C, G = OVERHUNG.assembled.reduced()
    lam, vec = state_space_eig(M, K, C)
    x_map = x_translation_map(OVERHUNG)
    ref_lam, ref = canonical_degenerate_modes(lam, vec, M, G, x_map)
    rng = np.random.default_rng(7)
    for _ in range(5):
        mixed = _random_rotation_within_pairs(vec[:, :8], rng)
        _, out = canonical_degenerate_modes(lam[:8], mixed, M, G, x_map)
        # vectors equal up to normalisation (phase fixed by the rule, scale by M-norm)
        for j in range(8):
            mac = _mac(ref[:, j : j + 1], out[:, j : j + 1])[0, 0]
            assert mac == pytest.approx(1.0, abs=1e-9)
            k = np.argmax(np.abs(ref[:, j]))
            assert out[k, j] / ref[k, j] == pytest.approx(abs(out[k, j] / ref[k, j]), abs=1e-9)
    np.testing.assert_array_equal(ref_lam, lam)


def test_at_rest_each_pair_is_the_limit_of_the_spinning_modes_backward_first():
    at_rest = rl.modal(OVERHUNG, 0.0)
    slow = rl.modal(OVERHUNG, 1.0)  # 1 rad/s: the pairs split by ~0.03 Hz
    n = 6
    assert at_rest.whirl[:n] == ("backward", "forward") * 3
    assert slow.whirl[:n] == ("backward", "forward") * 3
    assert np.all(np.diff(slow.frequencies_hz[:n])[::2] > 0)  # backward below forward
    mac = np.diag(_mac(at_rest.shapes[:, :n], slow.shapes[:, :n]))
    # the shapes move continuously with speed: 1 rad/s changes them by < 1e-6 (MAC)
    np.testing.assert_allclose(mac, 1.0, atol=1e-6)


def test_reduced_and_full_solutions_follow_the_same_rule():
    full = rl.modal(OVERHUNG, 0.0)
    reduced = rl.modal(OVERHUNG, 0.0, 6, method="reduced")
    assert reduced.whirl == full.whirl[:6]
    mac = np.diag(_mac(full.shapes[:, :6], reduced.shapes[:, :6]))
    np.testing.assert_allclose(mac, 1.0, atol=1e-6)  # reduced basis error ~1e-6 (campbell)


def test_pairs_without_gyroscopic_splitting_are_planar_x_first():
    # a rotor without gyroscopic moments: speed splits no pair, at rest or spinning, and the
    # rule makes each pair planar, x then y
    pins = [rl.Joint("spherical", 0), rl.Joint("spherical", 4)]
    rotor = rl.Rotor([rl.ShaftSection(0.8, 0.02, n_elements=4)], supports=pins,
                     point_masses=[rl.PointMass(2, 5.0)], gyroscopic=False)
    for speed in (0.0, 300.0):
        m = rl.modal(rotor, speed)
        ux, uy = m.translations(0)
        assert np.abs(uy).max() < 1e-9 * np.abs(ux).max()
        ux, uy = m.translations(1)
        assert np.abs(ux).max() < 1e-9 * np.abs(uy).max()
        assert m.whirl[:2] == ("planar", "planar")


@pytest.mark.parametrize("method", ["reduced", "full"])
def test_campbell_branch_numbers_start_from_the_rule(method):
    cb = rl.campbell(OVERHUNG, np.linspace(0.0, 2600.0, 27), n_modes=4, method=method)
    assert list(cb.whirl[0]) == ["backward", "forward"] * 2
    assert list(cb.whirl[-1]) == ["backward", "forward"] * 2
    # backward branches fall, forward branches rise with speed (gyroscopic stiffening)
    assert cb.frequencies_hz[-1, 0] < cb.frequencies_hz[0, 0] < cb.frequencies_hz[-1, 1]
