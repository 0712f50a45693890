"""Modal identification (rotorlab.ema.identify): peak picking, the circle fit, LSCF with its
stabilisation diagram, and LSFD.

The references are analytic and independent of the code under test:

* a single-DOF receptance A/(ω_r² − ω² + 2iζω_r ω) (its natural frequency, damping ratio and
  modal constant are the numbers that built it), with the residual of a far mode;
* a 3-DOF mass–spring chain with Rayleigh damping C = βK, whose receptance is computed by
  solving the dynamic stiffness (K − ω²M + iωC) x = e₀ at every line (no modal sum), and
  whose true modes come from the undamped eigenproblem: for proportional damping the modes are
  real, ζ_r = βω_r/2, and the receptance column of the force at DOF 0 has modal constants
  A_jr = φ_jr φ_0r (φ mass-normalised). Two of its modes lie 4 % apart, about two half-power
  bandwidths: close enough that their peaks merge (peak picking finds one of them only).
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
import scipy.linalg as sla

from rotorlab.ema.identify import (
    IdentifiedModes,
    StabilisationDiagram,
    circle_fit,
    lscf,
    lsfd,
    peak_picking,
)

# ----------------------------------------------------------------------------- references

FR, ZETA, A = 100.0, 0.01, 2.0  # Hz, –, 1/kg
WR = 2.0 * math.pi * FR
F_SDOF = np.arange(50.0, 150.0 + 1e-9, 0.25)  # Hz: 8 lines per half-power bandwidth


def sdof(f, residual: bool = True, zeta: float = ZETA):
    """The receptance of one mode, plus (``residual``) that of a mode of the same modal
    constant at 5 × its frequency: about 1/1200 of the peak, nearly constant in the band."""
    w = 2.0 * math.pi * np.asarray(f)
    h = A / (WR**2 - w**2 + 2j * zeta * WR * w)
    if residual:
        wf = 5.0 * WR
        h = h + A / (wf**2 - w**2 + 2j * 0.01 * wf * w)
    return h


def mac(a, b) -> float:
    """|aᴴb|² / (aᴴa · bᴴb), written out here independently of the code under test."""
    return abs(np.vdot(a, b)) ** 2 / (np.vdot(a, a).real * np.vdot(b, b).real)


def chain3():
    """The 3-DOF chain: ground–k0–m0–kc–m1–kc–m2–1.05k0–ground, C = βK (ζ = 1 % at 100 Hz).

    Returns the lines (0–200 Hz, 0.25 Hz), the receptances (3, n_f) of the force at DOF 0,
    the true frequencies (Hz), damping ratios and mass-normalised shapes (3, 3)."""
    m = np.diag([1.0, 0.2, 1.0])
    k0, kc = (2.0 * math.pi * 100.0) ** 2, 2.5e4
    k = np.array([[k0 + kc, -kc, 0.0], [-kc, 2.0 * kc, -kc], [0.0, -kc, kc + 1.05 * k0]])
    beta = 2.0 * 0.01 / (2.0 * math.pi * 100.0)
    c = beta * k
    f = np.arange(0.0, 200.0 + 1e-9, 0.25)
    w = 2.0 * math.pi * f
    z = k[None] - w[:, None, None] ** 2 * m[None] + 1j * w[:, None, None] * c[None]
    rhs = np.zeros((f.size, 3, 1), dtype=complex)
    rhs[:, 0, 0] = 1.0
    h = np.linalg.solve(z, rhs)[..., 0].T
    w2, phi = sla.eigh(k, m)  # mass-normalised: φᵀMφ = I
    wr = np.sqrt(w2)
    return f, h, wr / (2.0 * math.pi), beta * wr / 2.0, phi


@pytest.fixture(scope="module")
def three_dof():
    return chain3()


@pytest.fixture(scope="module")
def diagram(three_dof):
    f, h, *_ = three_dof
    return lscf(f, h, (40.0, 150.0), 24)


# ----------------------------------------------------------------------------- circle fit


def test_circle_fit_single_dof_with_residual():
    """The brief's check: frequency within 1e-4, damping within 1e-3 relative. The far mode's
    residual (1/1200 of the peak) moves the circle slightly across the band; measured errors
    3e-8 in frequency, 1.1e-4 in damping and 1.3e-4 in the modal constant, so the modal
    constant is held to 1e-3 too (about the residual's share of the peak)."""
    m = circle_fit(F_SDOF, sdof(F_SDOF), (90.0, 110.0))
    assert isinstance(m, IdentifiedModes) and m.method == "circle_fit" and m.n_modes == 1
    assert m.frequency_hz[0] == pytest.approx(FR, rel=1e-4)
    assert m.damping_ratio[0] == pytest.approx(ZETA, rel=1e-3)
    assert abs(m.shapes[0, 0] / A - 1.0) < 1e-3
    assert m.band == (90.0, 110.0) and m.shapes.shape == (1, 1)


def test_circle_fit_exact_for_one_viscous_mode():
    """Without the residual the mobility circle and its angle law are exact, so the fit
    returns the mode to round-off (1e-9: the least-squares refinement's tolerance, with
    room), even in a band of 13 lines."""
    for band in [(90.0, 110.0), (98.5, 101.5)]:
        m = circle_fit(F_SDOF, sdof(F_SDOF, residual=False), band)
        assert m.frequency_hz[0] == pytest.approx(FR, rel=1e-9)
        assert m.damping_ratio[0] == pytest.approx(ZETA, rel=1e-9)
        assert abs(m.shapes[0, 0] / A - 1.0) < 1e-9


def test_circle_fit_every_form_gives_the_same_mode():
    """Mobility iωα and inertance −ω²α of the same receptance are converted back exactly:
    the same mode to 1e-10."""
    w = 2.0 * math.pi * F_SDOF
    ref = circle_fit(F_SDOF, sdof(F_SDOF), (90.0, 110.0))
    for kind, factor in [("mobility", 1j * w), ("inertance", -(w**2))]:
        m = circle_fit(F_SDOF, sdof(F_SDOF) * factor, (90.0, 110.0), kind=kind)
        assert m.kind == kind
        np.testing.assert_allclose(m.frequency_hz, ref.frequency_hz, rtol=1e-10)
        np.testing.assert_allclose(m.damping_ratio, ref.damping_ratio, rtol=1e-10)
        np.testing.assert_allclose(m.shapes, ref.shapes, rtol=1e-8)


def test_circle_fit_rows_share_the_mode_and_a_node_gives_zero():
    """Rows of one mode scaled by −0.5, 0 (a node: a free circle would be meaningless there)
    and 3i: one mode, modal constants in those ratios (1e-9, exact data)."""
    h = sdof(F_SDOF, residual=False)
    rows = np.array([1.0, -0.5, 0.0, 3j])[:, None] * h
    m = circle_fit(F_SDOF, rows, (90.0, 110.0))
    np.testing.assert_allclose(m.shapes[:, 0], A * np.array([1.0, -0.5, 0.0, 3j]), atol=1e-9 * A)
    assert m.frequency_hz[0] == pytest.approx(FR, rel=1e-9)


def test_circle_fit_unbiased_under_noise():
    """Complex noise of 1 % of the peak on every line (fixed seed, 40 tests): the mean errors
    lie within 4 standard errors of zero (an unbiased estimator; 4σ makes a false alarm
    ~1e-4), and the scatter of the damping stays below 1 % (measured 0.45 %)."""
    rng = np.random.default_rng(7)
    h = sdof(F_SDOF, residual=False)
    err = []
    for _ in range(40):
        noise = rng.standard_normal(h.shape) + 1j * rng.standard_normal(h.shape)
        m = circle_fit(F_SDOF, h + 0.01 * np.abs(h).max() * noise / math.sqrt(2.0), (95, 105))
        err.append([m.frequency_hz[0] / FR - 1.0, m.damping_ratio[0] / ZETA - 1.0])
    err = np.array(err)
    mean, std = err.mean(axis=0), err.std(axis=0, ddof=1)
    assert np.all(np.abs(mean) < 4.0 * std / math.sqrt(len(err)))
    assert std[1] < 0.01 and std[0] < 1e-3


def test_circle_fit_bad_input():
    h = sdof(F_SDOF)
    with pytest.raises(ValueError, match=r"band=\(120, 140\) Hz: no mode in it"):
        circle_fit(F_SDOF, h, (120.0, 140.0))  # the skirt of the mode: sweeps 3°
    with pytest.raises(ValueError, match=r"band=\(101, 110\) Hz: no mode in it"):
        circle_fit(F_SDOF, h, (101.0, 110.0))  # half the circle, fastest at its end
    with pytest.raises(ValueError, match=r"band=\(140, 160\) Hz: it must lie within the data"):
        circle_fit(F_SDOF, h, (140.0, 160.0))
    with pytest.raises(ValueError, match=r"band=\(100, 101\) Hz holds 5 frequency line.*at "
                                         r"least 6"):
        circle_fit(F_SDOF, h, (100.0, 101.0))
    with pytest.raises(ValueError, match="anticlockwise"):
        circle_fit(F_SDOF, h.conj(), (90.0, 110.0))
    with pytest.raises(TypeError, match="band must be a pair"):
        circle_fit(F_SDOF, h, 100.0)
    with pytest.raises(ValueError, match=r"band=\(110, 90\) Hz: its upper end"):
        circle_fit(F_SDOF, h, (110.0, 90.0))
    with pytest.raises(ValueError, match="kind='acceleration'"):
        circle_fit(F_SDOF, h, (90.0, 110.0), kind="acceleration")


# ----------------------------------------------------------------------------- peak picking


def test_peak_picking_single_dof():
    """The residual shifts the peak and its width a little: measured 1.2e-5 in frequency and
    2.8e-4 in damping; held to 1e-4 and 1e-3 (the circle fit's tolerances), and the modal
    constant to 3e-3 (measured 1.9e-3: the residual's share at the peak, in quadrature)."""
    m = peak_picking(F_SDOF, sdof(F_SDOF))
    assert m.method == "peak_picking" and m.n_modes == 1 and m.band == (50.0, 150.0)
    assert m.frequency_hz[0] == pytest.approx(FR, rel=1e-4)
    assert m.damping_ratio[0] == pytest.approx(ZETA, rel=1e-3)
    assert abs(m.shapes[0, 0] / A - 1.0) < 3e-3


def test_peak_picking_does_not_depend_on_the_resolution():
    """One mode on 1 Hz and 2 Hz lines that miss its natural frequency by 0.4 and 0.7 Hz, a
    half-power bandwidth of 2 Hz (1 to 2 lines above half power): exact to 1e-9. The
    textbook reading at the lines — the peak line, and the half-power points by linear
    interpolation between lines — is off by 0.4–0.7 % in frequency and 24–71 % in damping
    here, as computed below for contrast."""
    for df, offset in ((1.0, 0.4), (2.0, 0.7)):
        f = np.arange(50.0 + offset, 150.0, df)
        h = sdof(f, residual=False)
        m = peak_picking(f, h)
        assert m.frequency_hz[0] == pytest.approx(FR, rel=1e-9)
        assert m.damping_ratio[0] == pytest.approx(ZETA, rel=1e-9)
        y2 = np.abs(h * 2j * math.pi * f) ** 2  # the mobility's power
        k = int(np.argmax(y2))
        lo = np.flatnonzero(y2[:k] < y2[k] / 2)[-1]
        hi = k + np.flatnonzero(y2[k:] < y2[k] / 2)[0]
        f1 = np.interp(y2[k] / 2, y2[lo:lo + 2], f[lo:lo + 2])
        f2 = np.interp(y2[k] / 2, y2[hi - 1:hi + 1][::-1], f[hi - 1:hi + 1][::-1])
        assert abs(f[k] / FR - 1.0) > 3e-3
        assert abs((f2 - f1) / (2 * f[k]) / ZETA - 1.0) > 0.2


def test_peak_picking_two_separated_modes_and_n_modes():
    """Modes at 100 and 140 Hz of equal modal constants (20 half-power bandwidths apart; each
    one's skirt is 4 % of the other's peak). Peak picking takes all it sees near a peak as
    one mode, so that share biases it: measured 3e-4 and 6e-4 in frequency, 0.5 % and 0.7 %
    in damping, held to 1e-3 and 1e-2, the magnitudes of the modal constants to 1e-2 (their
    phase moves by the skirt's share, 5–9 %, not held). Every row sees the same modes: the
    constants of a row twice another are twice (1e-12). The circle fit, whose circle has an
    offset for the other modes, does better from the same data at 100 Hz: measured 2e-6 in
    frequency, 0.4 % in damping, 0.5 % and 2e-4 rad in the modal constant's magnitude and
    phase (held to 1e-5, 1e-2, 1e-2 and 1e-3). n_modes=1 keeps the higher peak; a band keeps
    its peak."""
    w = 2.0 * math.pi * F_SDOF
    w2 = 2.0 * math.pi * 140.0
    h = sdof(F_SDOF, residual=False) + A / (w2**2 - w**2 + 2j * ZETA * w2 * w)
    rows = np.vstack([h, 2.0 * h])
    m = peak_picking(F_SDOF, rows)
    np.testing.assert_allclose(m.frequency_hz, [FR, 140.0], rtol=1e-3)
    np.testing.assert_allclose(m.damping_ratio, [ZETA, ZETA], rtol=1e-2)
    np.testing.assert_allclose(np.abs(m.shapes[0]), [A, A], rtol=1e-2)
    np.testing.assert_allclose(m.shapes[1] / m.shapes[0], [2.0, 2.0], rtol=1e-12)
    c = circle_fit(F_SDOF, rows, (95.0, 105.0))
    assert c.frequency_hz[0] == pytest.approx(FR, rel=1e-5)
    assert c.damping_ratio[0] == pytest.approx(ZETA, rel=1e-2)
    assert abs(abs(c.shapes[0, 0]) / A - 1.0) < 1e-2 and abs(np.angle(c.shapes[0, 0])) < 1e-3
    one = peak_picking(F_SDOF, rows, n_modes=1)
    assert one.n_modes == 1 and one.frequency_hz[0] == pytest.approx(FR, rel=1e-3)
    inside = peak_picking(F_SDOF, rows, band=(120.0, 150.0))
    assert inside.n_modes == 1 and inside.frequency_hz[0] == pytest.approx(140.0, rel=1e-3)


def test_peak_picking_falls_back_on_the_textbook_reading():
    """A peak that is no mode's (a box: power 1 over 98.25–101.75 Hz, 0.01 outside) has no
    single-mode interpolant, so peak picking reads its half-power points between the lines
    as the textbook does: here, by linear interpolation of the power, at 98 + 0.25 × 0.49/0.99
    and 101.75 + 0.25 × 0.5/0.99 Hz (1e-12), ω_r their geometric mean."""
    g = np.where(np.abs(F_SDOF - 100.0) < 2.0, 1.0, 0.1).astype(complex)
    m = peak_picking(F_SDOF, g)
    f1, f2 = 98.0 + 0.25 * 0.49 / 0.99, 101.75 + 0.25 * 0.5 / 0.99
    fr = math.sqrt(f1 * f2)
    assert m.frequency_hz[0] == pytest.approx(fr, rel=1e-12)
    assert m.damping_ratio[0] == pytest.approx((f2 - f1) / (2.0 * fr), rel=1e-12)


def test_peak_picking_bad_input():
    h = sdof(F_SDOF)
    with pytest.raises(ValueError, match=r"band=\(120, 140\) Hz: no mode in it"):
        peak_picking(F_SDOF, h, band=(120.0, 140.0))
    with pytest.raises(ValueError, match=r"n_modes=2: band=\(50, 150\) Hz holds only 1 peak"):
        peak_picking(F_SDOF, h, n_modes=2)
    with pytest.raises(ValueError, match=r"n_modes=0"):
        peak_picking(F_SDOF, h, n_modes=0)
    with pytest.raises(ValueError, match=r"band=\(0, 60\) Hz: it must lie within"):
        peak_picking(F_SDOF, h, band=(0.0, 60.0))
    with pytest.raises(ValueError, match=r"values has shape \(3,\)"):
        peak_picking(F_SDOF, h[:3])
    with pytest.raises(ValueError, match="frequency_hz must increase strictly"):
        peak_picking(F_SDOF[::-1], h)
    with pytest.raises(TypeError, match="values must be an array of real or complex numbers"):
        peak_picking(F_SDOF, ["a"] * F_SDOF.size)
    bad = h.copy()
    bad[3] = np.nan
    with pytest.raises(ValueError, match=r"values contains \(?nan.*every entry must be finite"):
        peak_picking(F_SDOF, bad)
    with pytest.raises(ValueError, match="values are zero everywhere"):
        peak_picking(F_SDOF, np.zeros_like(h))


# ----------------------------------------------------------------------------- LSCF


def test_lscf_three_dof_close_modes(three_dof, diagram):
    """The brief's check: frequencies within 1e-4, damping within 1e-2, MAC with the true
    shapes ≥ 0.999. Exact data, so the measured errors are far smaller (1e-10, 1e-8 and
    1 − MAC ~ 1e-15); the modal constants also match φ_j φ_0 to 1e-6 of the largest."""
    _, _, fr, zeta, phi = three_dof
    assert isinstance(diagram, StabilisationDiagram)
    m = diagram.identify_modes()
    assert m.method == "lscf" and m.n_modes == 3 and m.band == (40.0, 150.0)
    np.testing.assert_allclose(m.frequency_hz, fr, rtol=1e-4)
    np.testing.assert_allclose(m.damping_ratio, zeta, rtol=1e-2)
    for r in range(3):
        assert mac(m.shapes[:, r], phi[:, r]) >= 0.999
    a = phi * phi[0]
    assert np.abs(m.shapes - a).max() < 1e-6 * np.abs(a).max()
    assert np.abs(m.shapes.imag).max() < 1e-6 * np.abs(a).max()  # real modes: real constants
    # what the single-mode methods make of the pair: peak picking sees one peak there
    f, h, *_ = three_dof
    assert peak_picking(f, h, band=(40.0, 150.0)).n_modes == 2


def test_lscf_diagram_marks_the_true_poles_stable(three_dof, diagram):
    """One pole per mode (complex coefficients): the true order is 3. The z-domain model of
    the s-domain FRFs is not exact, so the poles settle as the order rises: from order 6
    (twice the true order) on, every order holds, within 1e-3 of each true mode, a pole
    stable in frequency (1 %), damping (5 %) and shape (MAC ≥ 0.98) — status "s". Below,
    the criteria do their job: at order 4 the close pair has not settled (108 Hz is 1e-4
    off and its damping still moves by more than 5 %), and some true mode has no "s" pole."""
    _, _, fr, _, _ = three_dof
    assert diagram.orders.tolist() == list(range(1, 25))
    assert set(diagram.status.tolist()) <= set("sdvfo")
    for n in diagram.orders:
        at = diagram.order == n
        for f_true in fr:
            near = np.abs(diagram.frequency_hz[at] / f_true - 1.0)
            if n >= 6:
                assert np.any((near < 1e-3) & diagram.stable[at])
    at4 = diagram.order == 4
    assert not all(np.any((np.abs(diagram.frequency_hz[at4] / f_true - 1.0) < 1e-3)
                          & diagram.stable[at4]) for f_true in fr)
    assert diagram.stable_run[diagram.order == 24].max() >= 15
    assert diagram.shapes.shape == (3, diagram.order.size)


def test_lscf_select_matches_identify(three_dof, diagram):
    """Picking the poles by hand near 74, 104 and 108 Hz gives the automatic choice; a
    frequency with no stable pole near it is refused."""
    auto = diagram.identify_modes()
    picked = diagram.select([108.0, 74.0, 104.0], order=20)
    np.testing.assert_allclose(picked.frequency_hz, auto.frequency_hz, rtol=1e-7)
    np.testing.assert_allclose(picked.damping_ratio, auto.damping_ratio, rtol=1e-5)
    with pytest.raises(ValueError, match=r"frequency_hz=140 Hz: no stable pole within 10 %"):
        diagram.select([140.0])
    with pytest.raises(ValueError, match="two of them pick the same pole"):
        diagram.select([104.0, 104.5])
    with pytest.raises(ValueError, match=r"order=30: it must be one of the orders solved"):
        diagram.select([104.0], order=30)


def test_lscf_every_form_and_residuals(three_dof):
    """Mobility and inertance data of the same system give the same modes (1e-7 in
    frequency, 1e-5 in damping: the fit's weighting changes with the form, exact data keep
    every form's poles at their true values), and the LSFD of the identified modes with its
    residuals reproduces the band's receptances to 1e-6 of their peak."""
    f, h, fr, zeta, _ = three_dof
    w = 2.0 * math.pi * f
    for kind, factor in [("mobility", 1j * w), ("inertance", -(w**2))]:
        m = lscf(f, h * factor, (40.0, 150.0), 16, kind=kind).identify_modes()
        assert m.kind == kind
        np.testing.assert_allclose(m.frequency_hz, fr, rtol=1e-7)
        np.testing.assert_allclose(m.damping_ratio, zeta, rtol=1e-5)
    m = lscf(f, h, (40.0, 150.0), 16).identify_modes()
    band = (f >= 40.0) & (f <= 150.0)
    synth = m.frf(f[band])
    assert np.abs(synth - h[:, band]).max() < 1e-6 * np.abs(h[:, band]).max()
    assert m.upper_residual.shape == (3,) and m.lower_residual.shape == (3,)


def test_lscf_noisy_data(three_dof):
    """Complex noise of 1e-4 of the peak (fixed seed): the three modes still found, within
    2e-5 in frequency and 1e-2 in damping (measured 2e-6 and 2e-4)."""
    f, h, fr, zeta, phi = three_dof
    rng = np.random.default_rng(3)
    noise = (rng.standard_normal(h.shape) + 1j * rng.standard_normal(h.shape)) / math.sqrt(2)
    m = lscf(f, h + 1e-4 * np.abs(h).max() * noise, (40.0, 150.0), 30).identify_modes()
    assert m.n_modes == 3
    np.testing.assert_allclose(m.frequency_hz, fr, rtol=2e-5)
    np.testing.assert_allclose(m.damping_ratio, zeta, rtol=1e-2)
    assert min(mac(m.shapes[:, r], phi[:, r]) for r in range(3)) >= 0.999


def test_lscf_narrow_band_far_from_zero(three_dof):
    """A zoom on the close pair alone, 95–115 Hz (the band mapped onto the unit circle: no
    loss of conditioning far from 0 Hz): both modes within 1e-6 and 1e-4."""
    f, h, fr, zeta, _ = three_dof
    m = lscf(f, h, (95.0, 115.0), 20).identify_modes()
    np.testing.assert_allclose(m.frequency_hz, fr[1:], rtol=1e-6)
    np.testing.assert_allclose(m.damping_ratio, zeta[1:], rtol=1e-4)


def test_lscf_bad_input(three_dof):
    f, h, *_ = three_dof
    with pytest.raises(ValueError, match=r"max_order=60: too large for the 41 frequency lines "
                                         r"of band=\(90, 100\) Hz: it must be at most"):
        lscf(f, h, (90.0, 100.0), 60)
    with pytest.raises(ValueError, match=r"band=\(150, 250\) Hz: it must lie within"):
        lscf(f, h, (150.0, 250.0), 10)
    with pytest.raises(ValueError, match=r"band=\(100, 100.5\) Hz holds 3 frequency line"):
        lscf(f, h, (100.0, 100.5), 1)
    with pytest.raises(ValueError, match="max_order=0"):
        lscf(f, h, (40.0, 150.0), 0)
    with pytest.raises(TypeError, match="max_order must be an integer"):
        lscf(f, h, (40.0, 150.0), 10.0)
    with pytest.raises(ValueError, match="min_mac=1.5"):
        lscf(f, h, (40.0, 150.0), 10, min_mac=1.5)
    with pytest.raises(ValueError, match="frequency_tol=0"):
        lscf(f, h, (40.0, 150.0), 10, frequency_tol=0.0)
    # a band between the modes: the stabilisation diagram warns, naming it, and the automatic
    # choice refuses
    with pytest.warns(RuntimeWarning, match=r"band=\(80, 95\) Hz: no pole is stable"):
        empty = lscf(f, h, (80.0, 95.0), 20)
    with pytest.raises(ValueError, match=r"band=\(80.0, 95.0\) Hz: no pole at order 20"):
        empty.identify_modes()
    with pytest.raises(ValueError, match="max_damping=1"):
        empty.identify_modes(max_damping=1.0)


# ----------------------------------------------------------------------------- LSFD


def test_lsfd_with_the_true_poles_recovers_the_modal_constants(three_dof):
    """Given the true poles, the fit is linear and the model exact: modal constants φ_j φ_0
    to 1e-9 of the largest, without residuals over the whole band (0 Hz left out). Over a
    band that cuts the lowest mode off (95–200 Hz, 75 Hz mode outside), the lower residual
    −LR/ω² stands for it: only approximately (a mode 20 Hz below the band is no mass line),
    measured 3e-3 of the largest constant, held to 5e-3; without the residuals the error is
    ten times larger (3.4e-2), held to more than 3 ×."""
    f, h, fr, zeta, phi = three_dof
    a = phi * phi[0]
    m = lsfd(f, h, None, fr, zeta, residuals=False)
    assert m.method == "lsfd" and m.band == (0.0, 200.0) and m.upper_residual is None
    assert np.abs(m.shapes - a).max() < 1e-9 * np.abs(a).max()
    part = lsfd(f, h, (95.0, 200.0), fr[1:], zeta[1:])
    bare = lsfd(f, h, (95.0, 200.0), fr[1:], zeta[1:], residuals=False)
    err = np.abs(part.shapes - a[:, 1:]).max() / np.abs(a).max()
    assert err < 5e-3
    assert np.abs(bare.shapes - a[:, 1:]).max() / np.abs(a).max() > 3.0 * err
    with pytest.raises(ValueError, match=r"damping_ratio=\[0.0\]"):
        lsfd(f, h, None, [100.0], [0.0])
    with pytest.raises(ValueError, match=r"band=\(100, 100.5\) Hz holds 3 lines: too few for "
                                         r"3 mode"):
        lsfd(f, h, (100.0, 100.5), fr, zeta)


def test_identified_modes_frf_forms():
    """The synthesised FRF of one mode is the analytic receptance, and the forms are iω and
    −ω² times it (1e-12); a lower residual is refused at 0 Hz."""
    m = IdentifiedModes(np.array([FR]), np.array([ZETA]), np.array([[A]]), "lsfd", (50, 150))
    np.testing.assert_allclose(m.frf(F_SDOF)[0], sdof(F_SDOF, residual=False), rtol=1e-12)
    w = 2.0 * math.pi * F_SDOF
    np.testing.assert_allclose(m.frf(F_SDOF, "inertance")[0],
                               -(w**2) * sdof(F_SDOF, residual=False), rtol=1e-12)
    lam = m.poles[0]
    assert lam.real == pytest.approx(-ZETA * WR) and abs(lam) == pytest.approx(WR)
    with_lr = IdentifiedModes([FR], [ZETA], [[A]], "lsfd", (50, 150), lower_residual=[1.0])
    with pytest.raises(ValueError, match="0 Hz"):
        with_lr.frf([0.0, 10.0])
    with pytest.raises(ValueError, match="disagree"):
        IdentifiedModes([FR, 2 * FR], [ZETA], [[A]], "lsfd", (50, 150))


# ----------------------------------------------------------------------------- speed


def test_ten_modes_with_two_close_pairs_over_0_400_hz():
    """The case of the speed benchmark (tests/benchmarks/bench_ema.py): 20 FRFs of 801 lines
    over 0–400 Hz, ten modes with two close pairs, orders 1–40, the automatic choice with its
    LSFD; noise-free, so the frequencies come back to 1e-6, without a warning."""
    rng = np.random.default_rng(1)
    fr = np.array([23.0, 61.0, 64.0, 118.0, 152.0, 158.0, 233.0, 301.0, 342.0, 370.0])
    phi = rng.standard_normal((20, fr.size))
    f = np.linspace(0.0, 400.0, 801)
    w, wr = 2.0 * math.pi * f, 2.0 * math.pi * fr
    h = ((phi * phi[0])[:, None, :]
         / (wr**2 - w[:, None] ** 2 + 2j * 0.02 * wr * w[:, None])[None]).sum(axis=-1)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        m = lscf(f, h, (0.0, 400.0), 40).identify_modes()
    np.testing.assert_allclose(m.frequency_hz, fr, rtol=1e-6)
