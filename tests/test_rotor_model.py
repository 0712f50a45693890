"""Rotor finite elements: invariants, analytic beam frequencies (Euler–Bernoulli, Rayleigh,
Timoshenko), convergence, closed-form limits (Jeffcott, overhung disc) and bad input."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

import rotorlab as rl
from rotorlab import examples
from rotorlab.rotor.elements import element_matrices, shear_coefficient

STEEL = rl.Material(210e9, 0.3, 7800.0)
LIGHT = rl.Material(210e9, 0.3, 1e-3)  # a (nearly) massless shaft for closed-form limits


def beam(n_el=40, supports=(), length=1.0, d=0.02, shear=False, rotary=False, material=STEEL):
    return rl.Rotor([rl.ShaftSection(length, d, material=material, n_elements=n_el)],
                    supports=supports, shear=shear, rotary_inertia=rotary)


def test_element_matrices_invariants():
    section = rl.ShaftSection(0.1, 0.05, 0.02, STEEL)
    M, K, G = element_matrices(0.1, section, shear=True)
    np.testing.assert_allclose(M, M.T, atol=1e-15 * abs(M).max())
    np.testing.assert_allclose(K, K.T, atol=1e-12 * abs(K).max())
    np.testing.assert_allclose(G, -G.T, atol=1e-15 * abs(G).max())
    # K is positive semi-definite with exactly the 4 rigid-body motions in its null space
    w = np.linalg.eigvalsh(K)
    assert np.sum(np.abs(w) < 1e-9 * w.max()) == 4 and w.min() > -1e-9 * w.max()
    assert np.all(np.linalg.eigvalsh(M) > 0)
    # total translational mass of the element: rigid translation in x gives ρAL
    ux = np.array([1, 0, 0, 0, 1, 0, 0, 0], dtype=float)
    assert ux @ M @ ux == pytest.approx(section.mass, rel=1e-12)


def test_assembled_matrices_invariants():
    r = examples.friswell_two_disc(9)
    a = r.assembled
    np.testing.assert_allclose(a.M, a.M.T, atol=1e-14 * abs(a.M).max())
    np.testing.assert_allclose(a.K, a.K.T, atol=1e-12 * abs(a.K).max())
    np.testing.assert_allclose(a.G, -a.G.T, atol=1e-14 * abs(a.G).max())
    assert np.linalg.eigvalsh(a.K).min() > -1e-6 * abs(a.K).max()
    # gravity load adds up to the weight
    assert -a.gravity[1::4].sum() == pytest.approx(r.mass * 9.80665, rel=1e-12)


def test_shear_coefficients():
    # Cowper (1966), solid circle: 6(1+ν)/(7+6ν); Hutchinson (2001): 6(1+ν)/(7+12ν+4ν²)
    assert shear_coefficient(0, 1, 0.3) == pytest.approx(7.8 / 8.8, rel=1e-14)
    assert shear_coefficient(0, 1, 0.3, "hutchinson") == pytest.approx(7.8 / 10.96, rel=1e-14)
    # thin-walled tube limit (m -> 1): Cowper gives 2(1+ν)/(4+3ν)
    assert shear_coefficient(0.999999, 1, 0.3) == pytest.approx(2.6 / 4.9, rel=1e-5)


def ss_timoshenko(n, L, d, mat, kappa, rotary=True, shear=True):
    """Exact n-th frequency (rad/s) of a simply supported uniform beam: with w = sin(kz),
    (κGAk² − ρAω²)(EIk² + κGA − ρIω²) = (κGAk)² (Timoshenko); rotary inertia only
    (Rayleigh) for κG → ∞; neither: ω = k²√(EI/ρA)."""
    A, I = math.pi * d**2 / 4, math.pi * d**4 / 64
    E, G, rho = mat.youngs_modulus, mat.shear_modulus, mat.density
    k = n * math.pi / L
    if not shear and not rotary:
        return k**2 * math.sqrt(E * I / (rho * A))
    if not shear:
        return k**2 * math.sqrt(E * I / (rho * A)) / math.sqrt(1 + k**2 * I / A)
    kga = kappa * G * A

    def det(w2):
        return (kga * k**2 - rho * A * w2) * (E * I * k**2 + kga - rho * I * w2) - (kga * k) ** 2

    upper = (k**2 * math.sqrt(E * I / (rho * A))) ** 2
    return math.sqrt(brentq(det, 1e-9 * upper, upper))


@pytest.mark.parametrize("shear, rotary", [(False, False), (False, True), (True, True)])
def test_simply_supported_beam_matches_analytic(shear, rotary):
    # A stubby beam (L/d = 10) so shear and rotary inertia matter at the percent level.
    # Euler–Bernoulli and Rayleigh elements converge as h⁴: 60 elements give < 2e-6 on the
    # first three modes. The Timoshenko element converges as h² once Φ = 12EI/(κGAL²) is
    # large (measured: 1.3e-4, 3.4e-5, 8.4e-6 on mode 3 for 60, 120, 240 elements), so it
    # is checked at 240 elements to 1e-5 and for its h² rate.
    L, d = 0.5, 0.05
    kappa = shear_coefficient(0, d, STEEL.poisson_ratio)
    ref = np.array([ss_timoshenko(n, L, d, STEEL, kappa, rotary, shear) for n in (1, 2, 3)])

    def first_three(n_el):
        pins = [rl.Joint("spherical", 0), rl.Joint("spherical", n_el)]
        # at rest the reduced basis holds the exact undamped modes: no basis error
        f = rl.modal(beam(n_el, pins, L, d, shear, rotary), 0.0, n_modes=6).frequencies_hz
        return np.unique(np.round(f, 6))[:3] * 2 * math.pi

    if not shear:
        np.testing.assert_allclose(first_three(60), ref, rtol=1e-5)
        return
    err120, err240 = first_three(120) / ref - 1, first_three(240) / ref - 1
    np.testing.assert_allclose(err240, 0.0, atol=1e-5)
    np.testing.assert_allclose(err120 / err240, 4.0, rtol=0.05)


@pytest.mark.parametrize("kind, roots", [
    ("cantilever", [1.875104069, 4.694091133, 7.854757438]),   # cos βL cosh βL = −1
    ("free", [4.730040745, 7.853204624, 10.995607838]),        # cos βL cosh βL = 1
])
def test_euler_bernoulli_cantilever_and_free_free(kind, roots):
    L, d = 1.0, 0.02
    supports = [rl.Joint("cylindrical", 0)] if kind == "cantilever" else []
    r = beam(40, supports, L, d)
    m = rl.modal(r, 0.0)
    f = np.unique(np.round(m.frequencies_hz, 5))[:3] * 2 * math.pi
    A, I = math.pi * d**2 / 4, math.pi * d**4 / 64
    ref = np.array(roots) ** 2 / L**2 * math.sqrt(STEEL.youngs_modulus * I / (STEEL.density * A))
    # 40 elements: measured errors up to 3.9e-6 (third free–free mode), converging as h⁴
    np.testing.assert_allclose(f, ref, rtol=1e-5)
    # a free rotor is analysed, not crashed: its four rigid-body motions are reported
    assert m.rigid_body_modes == (0 if kind == "cantilever" else 4)  # 2 translations, 2 tilts


def test_convergence_under_mesh_refinement():
    # consistent-mass elements converge from above, monotonically, at about h⁴
    errors = []
    ref = ss_timoshenko(2, 1.0, 0.02, STEEL, 1.0, rotary=False, shear=False)
    for n in (4, 8, 16, 32):
        pins = [rl.Joint("spherical", 0), rl.Joint("spherical", n)]
        f = rl.modal(beam(n, pins), 0.0).frequencies_hz
        # one frequency per x/y pair (the pair agrees to ~1e-12; rounding to a fixed
        # decimal split it on some BLAS kernels): the second distinct one is mode 2
        distinct = f[np.r_[True, np.diff(f) > 1e-6 * f[1:]]]
        errors.append(distinct[1] * 2 * math.pi / ref - 1)
    errors = np.array(errors)
    assert np.all(errors > 0) and np.all(np.diff(errors) < 0)
    rates = np.log2(errors[:-1] / errors[1:])
    assert np.all(rates > 3.5)


def test_jeffcott_limit_of_the_fe_model():
    # massless shaft, point mass at mid-span, pinned ends: k = 48EI/L³ (Euler–Bernoulli).
    # Two cubic elements reproduce the static flexibility exactly, and no nearly massless
    # inner nodes make the eigenproblem ill-conditioned.
    L, d, m = 0.8, 0.02, 5.0
    pins = [rl.Joint("spherical", 0), rl.Joint("spherical", 2)]
    damper = rl.LinearBearing(1, 0.0, cxx=40.0)
    r = rl.Rotor([rl.ShaftSection(L, d, material=LIGHT, n_elements=2)],
                 supports=pins + [damper], point_masses=[rl.PointMass(1, m)],
                 shear=False, rotary_inertia=False)
    k = 48 * LIGHT.youngs_modulus * math.pi * d**4 / 64 / L**3
    jeff = rl.JeffcottRotor(m, k, eccentricity=1e-4, damping=40.0)
    wn = rl.modal(r, 0.0).natural_frequencies_hz[0] * 2 * math.pi
    # the 1e-3 kg/m³ shaft adds ~1e-9 of the disc mass: agreement to 1e-7
    assert wn == pytest.approx(jeff.critical_speeds[0], rel=1e-7)
    speeds = np.linspace(10, 3 * wn, 40)
    ub = rl.unbalance_response(r, speeds, [(1, m * 1e-4, 0.0)])
    x, y = jeff.response(speeds)
    np.testing.assert_allclose(ub.response[:, 1, 0], x, rtol=1e-6)
    np.testing.assert_allclose(ub.response[:, 1, 1], y, rtol=1e-6)


def test_overhung_disc_quartic_matches_fe_with_gyroscopics():
    # massless cantilever with a disc at the tip: forward and backward whirl from the quartic
    L, d = 0.3, 0.03
    disc = rl.Disc.from_geometry(1, 0.25, 0.02, 0.0, STEEL)
    r = rl.Rotor([rl.ShaftSection(L, d, material=LIGHT, n_elements=1)], [disc],
                 [rl.Joint("cylindrical", 0)], shear=False, rotary_inertia=False)
    closed = rl.OverhungDisc(L, LIGHT.youngs_modulus * math.pi * d**4 / 64, disc.mass,
                             disc.polar_inertia, disc.diametral_inertia)
    for speed in (0.0, 500.0, 2000.0):
        m = rl.modal(r, speed)
        fw, bw = closed.frequencies(speed)
        fe = m.frequencies_hz[:4] * 2 * math.pi
        fe_fw = np.sort([f for f, w in zip(fe, m.whirl[:4], strict=True) if w != "backward"])
        fe_bw = np.sort([f for f, w in zip(fe, m.whirl[:4], strict=True) if w != "forward"])
        if speed == 0.0:
            np.testing.assert_allclose(np.sort(fe), np.sort(np.r_[fw, bw]), rtol=1e-7)
        else:
            np.testing.assert_allclose(fe_fw, fw, rtol=1e-7)
            np.testing.assert_allclose(fe_bw, bw, rtol=1e-7)
            assert fw[0] > bw[0]  # gyroscopic stiffening of forward whirl


def test_bad_rotor_input():
    s = rl.ShaftSection(1.0, 0.05)
    with pytest.raises(ValueError, match="length=-1 m"):
        rl.ShaftSection(-1.0, 0.05)
    with pytest.raises(ValueError, match="inner_diameter=0.05 m: it must be smaller"):
        rl.ShaftSection(1.0, 0.05, 0.05)
    with pytest.raises(ValueError, match=r"discs\[0\].node=5: the shaft has nodes 0 … 1"):
        rl.Rotor([s], [rl.Disc(5, 1.0, 0.1, 0.05)])
    with pytest.raises(ValueError, match="already constrained"):
        rl.Rotor([s], supports=[rl.Joint("spherical", 0), rl.Joint("cylindrical", 0)])
    with pytest.raises(ValueError, match="kind='ball'"):
        rl.Joint("ball", 0)
    with pytest.raises(TypeError, match="ShaftSection"):
        rl.Rotor(["shaft"])
    with pytest.raises(ValueError, match="kxx=-1 N/m"):
        rl.LinearBearing(0, -1.0)
    with pytest.raises(ValueError, match="z=0.3 m: no node there"):
        rl.Rotor([rl.ShaftSection(1.0, 0.05, n_elements=4)]).node_at(0.3)
    assert rl.Rotor([rl.ShaftSection(1.0, 0.05, n_elements=4)]).node_at(0.25) == 1


def _rigid_rotor_in_housings(housing, kb=(2e7, 5e7)):
    """A near-rigid, near-massless Euler–Bernoulli shaft (Ø200 mm, E = 1e13 Pa,
    ρ = 1e-3 kg/m³: bending stiffness 48EI/L³ ≈ 5e12 N/m, 1e5 × the bearings') carrying a
    20 kg disc at its middle, on two equal bearings (k_b) in equal housings: its bounce in x
    and in y is a two-degree-of-freedom chain, half the disc on one bearing spring on one
    housing."""
    rigid = rl.Material(1e13, 0.3, 1e-3, name="rigid")
    shaft = [rl.ShaftSection(0.2, 0.2, material=rigid, n_elements=2)]
    disc = rl.Disc(1, 20.0, 0.2, 0.1)
    supports = [rl.LinearBearing(n, kb[0], kb[1], housing=housing) for n in (0, 2)]
    return rl.Rotor(shaft, [disc], supports, gyroscopic=False, shear=False)


def test_housing_adds_the_two_dof_chain_of_a_mass_on_springs():
    # analytic: (K − ω²M) x = 0 with K = [[k_b, −k_b], [−k_b, k_b + k_h]], M = diag(m/2, m_h)
    # per side and direction. The shaft's compliance, k_b/k_shaft ≈ 1e-5, shifts them by
    # about half that: 1e-5
    from scipy.linalg import eigh

    housing = rl.Housing(1.5, 3e7, 8e7)
    rotor = _rigid_rotor_in_housings(housing)
    found = np.sort(rl.modal(rotor, 0.0, method="full").natural_frequencies_hz)
    expected = []
    for kb, kh in ((2e7, 3e7), (5e7, 8e7)):
        w2 = eigh(np.array([[kb, -kb], [-kb, kb + kh]]), np.diag([rotor.mass / 2, 1.5]),
                  eigvals_only=True)
        expected += list(np.sqrt(w2) / (2 * math.pi))
    # the bounce modes are the lowest four; the tilt modes (rocking on the same springs) lie
    # between or above: pick the bounce frequencies out by value
    for f in expected:
        assert np.min(np.abs(found / f - 1)) < 1e-5, (f, found[:8])


def test_housing_carries_its_weight_and_the_bearings_load_on_its_springs():
    # statics of a rigid rotor: each housing sinks by (m/2 + m_h) g / k_h, the shaft by
    # m/2 g / k_b more; the bearing's reaction is m g / 2 whatever the housing. The reactions
    # are exact (1e-9, statically determinate); the shaft's own sag, ~1e-5 of the bearings',
    # is in the displacement (1e-4)
    housing = rl.Housing(1.5, 3e7, 8e7)
    rotor = _rigid_rotor_in_housings(housing)
    st = rl.static_deflection(rotor)
    g = 9.80665
    half = rotor.mass / 2
    for i in (0, 1):
        h = st.full_solution[rotor.assembled.housing_dofs[i]]
        assert h[1] == pytest.approx(-(half + 1.5) * g / 8e7, rel=1e-9)
        assert abs(h[0]) < 1e-18
        assert st.reactions[i, 1] == pytest.approx(half * g, rel=1e-9)
    assert st.displacements[0, 1] == pytest.approx(-(half + 1.5) * g / 8e7 - half * g / 5e7,
                                                   rel=1e-4)


def test_housing_damping_ratio_and_bad_input():
    h = rl.Housing.with_damping_ratio(2.0, 1e8, 4e8, 0.05)
    assert h.cxx == pytest.approx(2 * 0.05 * math.sqrt(1e8 * 2.0))
    assert h.cyy == pytest.approx(2 * 0.05 * math.sqrt(4e8 * 2.0))
    assert rl.Housing(1.0, 1e7).kyy == 1e7  # kyy, cyy default to kxx, cxx
    with pytest.raises(ValueError, match="mass=0"):
        rl.Housing(0.0, 1e7)
    with pytest.raises(ValueError, match="kxx=-1"):
        rl.Housing(1.0, -1.0)
    with pytest.raises(ValueError, match="ratio=2"):
        rl.Housing.with_damping_ratio(1.0, 1e7, ratio=2.0)
    with pytest.raises(TypeError, match="housing must be a rotorlab.Housing"):
        rl.LinearBearing(0, 1e7, housing=(1.0, 1e7, 1e7))
    with pytest.raises(TypeError, match="housing must be a rotorlab.Housing"):
        rl.BallBearingSupport(0, rl.bearing("6206"), housing="SNL 206")


@pytest.mark.parametrize("make", [
    lambda: rl.JeffcottRotor(10.0, 4e6),
    lambda: rl.JeffcottRotor(7.3, 2.9e6, support_stiffness_x=1e6, support_stiffness_y=3e6),
])
def test_undamped_jeffcott_at_its_critical_speed_in_floating_point_is_refused(make):
    # Ω = √(k/m) rounded to a float makes k − mΩ² a rounding error, not zero: the "response"
    # would be e·mΩ²/(rounding), a meaningless huge number; it must be refused, and a speed
    # 1e-6 away (a true, large but finite response) must not be
    rotor = make()
    for w in rotor.critical_speeds:
        with pytest.raises(ValueError, match="no steady response exactly at its critical"):
            rotor.response(w)
        x, y = rotor.amplitude(w * (1 + 1e-6))
        assert np.isfinite(x) and np.isfinite(y) and max(x, y) > 1e3 * rotor.eccentricity
