"""Hertz theory of elliptical point contact (Hamrock & Brewe 1983; Harris & Kotzalas ch. 6).

Conventions (Hamrock): x is the rolling direction, y the transverse direction. The curvature
sum is 1/R = 1/R_x + 1/R_y, the curvature difference R_d = R (1/R_x − 1/R_y), the curvature
ratio α_r = R_y/R_x ≥ 1 for a ball in a groove. Under a normal load W the contact is an
ellipse with semi-major axis a along y and semi-minor axis b along x; the ellipticity is
k = a/b.

The ellipticity solves the Hertz equation (Johnson, *Contact Mechanics*, eq. 4.39)

    R_y/R_x = (k² ℰ(m) − ℱ(m)) / (ℱ(m) − ℰ(m)),  m = 1 − 1/k²,

with ℱ, ℰ the complete elliptic integrals of the first and second kind in parameter m
(scipy's ``ellipk``/``ellipe``). It is solved here to machine precision ("exact") or
approximated by the Brewe–Hamrock (1977) curve fits (thesis eqs. 3.15–3.17, with the symbols
ξ̄, ζ̄ of the thesis swapped back: ℰ̄ ≈ 1.0003 + 0.5968 R_x/R_y is the *second* kind).

Every function accepts numpy arrays and broadcasts, so one call can treat thousands of
geometries.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from scipy.special import ellipe, ellipk

from .. import _validate as v
from .geometry import BallBearing

METHODS = ("exact", "brewe-hamrock")
RACES = ("inner", "outer")

# Below this excess ε = α_r − 1 the series k = 1 + (2/3)ε − (1/9)ε² + O(ε³) is used (its
# truncation error is < 1e-13 there; coefficients checked against a 50-digit solution),
# because the difference ℱ − ℰ in the Hertz equation loses its digits to cancellation as
# k → 1: at ε = 1e-7 the Newton branch would carry a 1 % error in k − 1.
_NEARLY_CIRCULAR = 1e-4
# Below this relative step a Newton iterate that no longer halves its step has reached the
# rounding floor of the elliptic integrals.
_STALL = 1e-10


class EllipticSolution(NamedTuple):
    """Solution of the Hertz ellipticity problem (floats or arrays).

    Attributes
    ----------
    ellipticity : float or ndarray
        k = a/b, dimensionless, ≥ 1.
    first_kind : float or ndarray
        ℱ(m), complete elliptic integral of the first kind, m = 1 − 1/k².
    second_kind : float or ndarray
        ℰ(m), complete elliptic integral of the second kind.
    """

    ellipticity: np.ndarray | float
    first_kind: np.ndarray | float
    second_kind: np.ndarray | float


#: Largest curvature ratio R_y/R_x accepted: the exact solution is verified up to it
#: (tests/test_hertz.py); beyond it the ellipse is practically a line contact and ℱ, ℰ lose
#: their digits (at 1e13 the stiffness comes out 0).
MAX_CURVATURE_RATIO = 1e4
#: Largest normal load of one contact, N (a ball of a 10 m bearing crushed many times over).
MAX_LOAD = 1e12
#: Reduced radii accepted, m.
RADIUS_RANGE = (1e-9, 1e3)


def _check_ratio(curvature_ratio, name: str = "curvature_ratio") -> np.ndarray:
    ratio = v.real_array(name, curvature_ratio)
    if ratio.ndim == 0:  # one contact: plain floats are several times cheaper
        r = float(ratio)
        ok = 1.0 <= r <= MAX_CURVATURE_RATIO
    else:
        ok = bool(np.all((ratio >= 1.0) & (ratio <= MAX_CURVATURE_RATIO)))
    if not ok:
        bad = ratio[~((ratio >= 1.0) & (ratio <= MAX_CURVATURE_RATIO))].ravel()[0]
        raise ValueError(f"{name}={bad:.6g}: it must lie in [1, {MAX_CURVATURE_RATIO:g}] "
                         "(R_y/R_x of a point contact)")
    return ratio


def _check_contact(rx, ry, ep) -> None:
    """Point-contact inputs: broadcastable, a curvature ratio the solver handles, radii and
    modulus within range (checked on floats for one contact, on arrays otherwise)."""
    limits = (("Rx", rx, RADIUS_RANGE), ("Ry", ry, RADIUS_RANGE),
              ("effective_modulus", ep, (1e3, v.MAX_MODULUS)))
    if rx.ndim == ry.ndim == ep.ndim == 0:
        x, y = float(rx), float(ry)
        _check_ratio(np.asarray(max(x, y) / min(x, y)), "Ry/Rx")
        for name, arr, (low, high) in limits:
            if not low <= float(arr) <= high:
                raise ValueError(f"{name} contains {float(arr):.6g}: entries must lie in "
                                 f"[{low:g}, {high:g}]")
        return
    v.broadcastable(("Rx", rx), ("Ry", ry), ("effective_modulus", ep))
    with np.errstate(over="ignore"):
        _check_ratio(np.maximum(rx, ry) / np.minimum(rx, ry), "Ry/Rx")
    for name, arr, (low, high) in limits:
        if np.any((arr < low) | (arr > high)):
            raise ValueError(f"{name} contains {arr[(arr < low) | (arr > high)].ravel()[0]:.6g}"
                             f": entries must lie in [{low:g}, {high:g}]")


def _hertz_ratio_and_slope(u):
    """α_r(k) and dα_r/du for u = ln k > 0 (arrays)."""
    m = -np.expm1(-2.0 * u)  # 1 − 1/k², accurate for small u
    K = ellipk(m)
    E = ellipe(m)
    one_m = 1.0 - m
    dK = (E - one_m * K) / (2.0 * m * one_m)
    dE = (E - K) / (2.0 * m)
    num = E / one_m - K
    den = K - E
    dnum = E / one_m**2 + dE / one_m - dK
    dden = dK - dE
    ratio = num / den
    slope = (dnum * den - num * dden) / den**2 * (2.0 * one_m)
    return ratio, slope


def _ellipticity_exact_scalar(r: float, tol: float, max_iter: int):
    """The same safeguarded Newton iteration in plain floats: one bearing contact is then
    a few microseconds instead of the ~100 µs of array overhead."""
    if r - 1.0 < _NEARLY_CIRCULAR:
        eps = r - 1.0
        k = 1.0 + eps * (2.0 / 3.0 - eps / 9.0)
    else:
        lo, hi = 0.0, math.log(r)
        u = min(max(math.log(1.0339 * r**0.6360), 0.1 * hi), 0.9 * hi)
        previous = math.inf
        for _ in range(max_iter):
            g, dg = _hertz_ratio_and_slope(u)
            g = float(g) - r
            if g < 0.0:
                lo = u
            elif g > 0.0:
                hi = u
            u_new = u - g / float(dg)
            if not lo <= u_new <= hi or not math.isfinite(u_new):
                u_new = 0.5 * (lo + hi)
            step = abs(u_new - u)
            # converged, or stalled at the rounding level of ℱ and ℰ (about 1e-12 in u for
            # α_r of several thousand): the iterate then hops between two neighbours
            converged = step <= tol * max(1.0, u) or (step <= _STALL * max(1.0, u)
                                                      and step >= 0.5 * previous)
            previous = step
            u = u_new
            if converged:
                break
        else:  # the bracket guarantees convergence in a few dozen steps
            raise ValueError(f"max_iter={max_iter}: the Hertz ellipticity iteration did not "
                             f"converge to tol={tol:g} in that many steps; raise max_iter")
        k = math.exp(u)
    m = 1.0 - 1.0 / k**2
    return EllipticSolution(k, float(ellipk(m)), float(ellipe(m)))


def ellipticity_exact(curvature_ratio, *, tol: float = 1e-13, max_iter: int = 60):
    """Exact ellipticity k and elliptic integrals for curvature ratios α_r = R_y/R_x ≥ 1.

    Safeguarded Newton iteration on u = ln k, bracketed in [0, ln α_r] (k never exceeds
    α_r), started from the Brewe–Hamrock fit. Converges in 3–6 steps for 1 ≤ α_r ≤ 1e4.
    Nearly circular contacts (α_r − 1 < 1e-4) use the series k = 1 + (2/3)ε − (1/9)ε²,
    ε = α_r − 1, where the Hertz equation loses its digits to cancellation.

    Parameters
    ----------
    curvature_ratio : float or array_like
        α_r = R_y/R_x, dimensionless, in [1, 1e4] (beyond 1e4 the contact is practically a
        line and ℱ, ℰ lose their digits).
    tol : float, optional
        Convergence tolerance on the Newton step in u = ln k, relative to max(1, u), in
        [1e-16, 1e-3]; default 1e-13.
    max_iter : int, optional
        Largest number of Newton steps, in [1, 10000]; default 60.

    Returns
    -------
    EllipticSolution
        (ellipticity k, first_kind ℱ, second_kind ℰ): arrays, or floats for scalar input.

    Raises
    ------
    ValueError
        If a curvature ratio lies outside [1, 1e4], ``tol`` or ``max_iter`` is out of range,
        or the iteration does not converge in ``max_iter`` steps.
    """
    ratio = _check_ratio(curvature_ratio)
    tol = v.in_range("tol", tol, 1e-16, 1e-3)
    max_iter = v.iterations("max_iter", max_iter)
    if ratio.ndim == 0:
        return _ellipticity_exact_scalar(float(ratio), tol, max_iter)
    k = np.ones_like(ratio)
    circular = ratio - 1.0 < _NEARLY_CIRCULAR
    eps = ratio[circular] - 1.0
    k[circular] = 1.0 + eps * (2.0 / 3.0 - eps / 9.0)
    todo = ~circular
    if np.any(todo):
        r = ratio[todo]
        lo = np.zeros_like(r)
        hi = np.log(r)
        u = np.clip(np.log(1.0339 * r**0.6360), 0.1 * hi, 0.9 * hi)
        active = np.ones(r.shape, dtype=bool)
        previous = np.full(r.shape, np.inf)
        for _ in range(max_iter):
            g, dg = _hertz_ratio_and_slope(u)
            g = g - r
            lo = np.where(g < 0.0, u, lo)
            hi = np.where(g > 0.0, u, hi)
            u_new = u - g / dg
            # a Newton step that leaves the bracket falls back to bisection; the bracket is
            # closed so that a converged iterate sitting on its end is kept
            outside = (u_new < lo) | (u_new > hi) | ~np.isfinite(u_new)
            u_new = np.where(outside, 0.5 * (lo + hi), u_new)
            u_new = np.where(active, u_new, u)  # converged entries stay where they are
            step = np.abs(u_new - u)
            scale = np.maximum(1.0, u)
            stalled = (step <= _STALL * scale) & (step >= 0.5 * previous)
            active &= (step > tol * scale) & ~stalled
            previous = step
            u = u_new
            if not np.any(active):
                break
        else:  # the bracket guarantees convergence in a few dozen steps
            raise ValueError(f"max_iter={max_iter}: the Hertz ellipticity iteration did not "
                             f"converge to tol={tol:g} in that many steps; raise max_iter")
        k[todo] = np.exp(u)
    m = 1.0 - 1.0 / k**2
    return EllipticSolution(k, ellipk(m), ellipe(m))


def ellipticity_brewe_hamrock(curvature_ratio):
    """Brewe & Hamrock (1977) curve fits of the Hertz ellipticity (thesis eqs. 3.15–3.17).

    k̄ = 1.0339 α_r^0.6360, ℰ̄ = 1.0003 + 0.5968/α_r, ℱ̄ = 1.5277 + 0.6023 ln α_r.

    Parameters
    ----------
    curvature_ratio : float or array_like
        α_r = R_y/R_x, dimensionless, in [1, 1e4].

    Returns
    -------
    EllipticSolution
        (k, first_kind, second_kind): arrays, or floats for scalar input.

    Raises
    ------
    ValueError
        If a curvature ratio lies outside [1, 1e4].
    """
    ratio = _check_ratio(curvature_ratio)
    k = 1.0339 * ratio**0.6360
    second = 1.0003 + 0.5968 / ratio
    first = 1.5277 + 0.6023 * np.log(ratio)
    if ratio.ndim == 0:
        return EllipticSolution(float(k), float(first), float(second))
    return EllipticSolution(k, first, second)


def effective_modulus(e1, nu1, e2=None, nu2=None):
    """Contact modulus E′ = 2 / ((1 − ν₁²)/E₁ + (1 − ν₂²)/E₂) (thesis eq. 3.19).

    Hamrock's convention, twice Johnson's E*. With one material given, both bodies are of it.

    Parameters
    ----------
    e1 : float
        Young's modulus E₁ of the first body, Pa, in [1e-17, 1e13] (> 0).
    nu1 : float
        Poisson ratio ν₁ of the first body, dimensionless, in (−1, 0.5).
    e2 : float, optional
        Young's modulus E₂ of the second body, Pa, in [1e-17, 1e13]; default ``e1``.
    nu2 : float, optional
        Poisson ratio ν₂ of the second body, in (−1, 0.5); default ``nu1``.

    Returns
    -------
    float
        E′, Pa.

    Raises
    ------
    TypeError
        If a modulus or ratio is not a real number.
    ValueError
        If a modulus or ratio lies outside its range.
    """
    e1 = v.bounded("e1", e1, v.MAX_MODULUS, "Pa", kind="positive")
    nu1 = v.in_range("nu1", nu1, -1.0, 0.5, low_open=True, high_open=True)
    e2 = e1 if e2 is None else v.bounded("e2", e2, v.MAX_MODULUS, "Pa", kind="positive")
    nu2 = nu1 if nu2 is None else v.in_range("nu2", nu2, -1.0, 0.5, low_open=True, high_open=True)
    return 2.0 / ((1.0 - nu1**2) / e1 + (1.0 - nu2**2) / e2)


def reduced_radii(r1x, r1y, r2x, r2y):
    """Reduced radii R_x, R_y from the principal radii of two bodies.

    The principal planes of the two bodies must coincide (thesis eqs. 3.9–3.10 with the
    misprint of 3.9 corrected: 1/R_x = 1/R₁ₓ + 1/R₂ₓ). Arrays broadcast.

    Parameters
    ----------
    r1x, r1y : float or array_like
        Principal radii of body 1 in the x (rolling) and y (transverse) planes, m. Concave
        surfaces have negative radii; ``np.inf`` is a flat surface.
    r2x, r2y : float or array_like
        Principal radii of body 2, m, with the same conventions.

    Returns
    -------
    (Rx, Ry) : tuple of float or ndarray
        Reduced radii, m, both > 0: floats for scalar input.

    Raises
    ------
    ValueError
        If the bodies do not touch at a point (a curvature sum 1/R₁ + 1/R₂ not positive: a
        concave radius must be larger than the convex one).
    """
    r1x, r1y, r2x, r2y = (np.asarray(r, dtype=float) for r in (r1x, r1y, r2x, r2y))
    with np.errstate(divide="ignore"):
        cx = 1.0 / r1x + 1.0 / r2x
        cy = 1.0 / r1y + 1.0 / r2y
    if np.any(~(cx > 0.0)) or np.any(~(cy > 0.0)):
        raise ValueError(
            "the principal radii give a non-positive curvature sum in x or y: the surfaces are "
            "not in point contact (a concave radius must be larger than the convex one)"
        )
    rx, ry = 1.0 / cx, 1.0 / cy
    return (float(rx), float(ry)) if rx.ndim == 0 else (rx, ry)


def race_radii(bearing: BallBearing, race: str):
    """Reduced radii of the ball–race contact of a bearing (Hamrock & Anderson 1983).

    inner: R_x = D(d_m − D cos α)/(2 d_m), R_y = r_i D/(2 r_i − D);
    outer: R_x = D(d_m + D cos α)/(2 d_m), R_y = r_o D/(2 r_o − D).

    Parameters
    ----------
    bearing : BallBearing
        The bearing.
    race : {"inner", "outer"}
        Which raceway contact.

    Returns
    -------
    (Rx, Ry) : tuple of float
        Reduced radii in the rolling (x) and transverse (y) directions, m.

    Raises
    ------
    TypeError
        If ``bearing`` is not a :class:`BallBearing`.
    ValueError
        If ``race`` is not "inner" or "outer".
    """
    v.instance("bearing", bearing, BallBearing)
    v.choice("race", race, RACES)
    D, dm = bearing.ball_diameter, bearing.pitch_diameter
    c = D * math.cos(bearing.contact_angle)
    if race == "inner":
        r = bearing.inner_groove_radius
        rx = D * (dm - c) / (2.0 * dm)
    else:
        r = bearing.outer_groove_radius
        rx = D * (dm + c) / (2.0 * dm)
    ry = r * D / (2.0 * r - D)
    return rx, ry


@dataclass(frozen=True)
class ContactUnderLoad:
    """The loaded Hertz contact: fields are floats or arrays broadcast over the load.

    Attributes
    ----------
    load : float or ndarray
        Normal load W, N.
    semi_major : float or ndarray
        Semi-major axis a of the contact ellipse, along y, m.
    semi_minor : float or ndarray
        Semi-minor axis b, along x, m.
    max_pressure : float or ndarray
        Maximum (central) Hertz pressure p₀, Pa.
    deflection : float or ndarray
        Mutual approach δ of the two bodies, m.
    """

    load: np.ndarray | float
    semi_major: np.ndarray | float
    semi_minor: np.ndarray | float
    max_pressure: np.ndarray | float
    deflection: np.ndarray | float

    @property
    def mean_pressure(self):
        """Mean pressure W / (π a b), Pa: 2/3 of the maximum (0 at zero load, like the maximum)."""
        return (2.0 / 3.0) * self.max_pressure

    @property
    def area(self):
        """Contact area π a b, m²."""
        return math.pi * self.semi_major * self.semi_minor

    def pressure(self, x, y):
        """Hertz pressure p = p₀ √(1 − (x/b)² − (y/a)²) at points of the contact plane.

        Parameters
        ----------
        x : float or array_like
            Coordinate along the rolling direction (the minor axis), m.
        y : float or array_like
            Coordinate along the transverse direction (the major axis), m; broadcast with ``x``.

        Returns
        -------
        float or ndarray
            Pressure, Pa, 0 outside the ellipse (and everywhere at zero load).

        Raises
        ------
        ValueError
            If the contact is not under one scalar load, or ``x``/``y`` are not finite.
        """
        x = v.real_array("x", x, "m")
        y = v.real_array("y", y, "m")
        if np.ndim(self.load) != 0:
            raise ValueError("pressure(x, y) needs the contact under one scalar load")
        if self.load == 0.0:  # no contact area: no pressure anywhere
            return np.zeros(np.broadcast(x, y).shape) if np.ndim(x) or np.ndim(y) else 0.0
        s = 1.0 - (x / self.semi_minor) ** 2 - (y / self.semi_major) ** 2
        return self.max_pressure * np.sqrt(np.clip(s, 0.0, None))


@dataclass(frozen=True)
class PointContact:
    """Hertz point contact of two bodies with reduced radii R_x ≤ R_y (floats or arrays).

    ``ellipticity``, ``first_kind``, ``second_kind`` and ``stiffness`` belong to ``method``;
    ``exact`` and ``approximate`` hold both solutions (k, ℱ, ℰ) so the error of the curve fit
    can be shown. ``stiffness`` is the load–deflection constant K of W = K δ^1.5 in N/m^1.5
    (thesis eq. 3.18 corrected). Made by :func:`point_contact` or :func:`hertz_contact`.

    Attributes
    ----------
    Rx, Ry : float or ndarray
        Reduced radii in the rolling (x) and transverse (y) directions, m, R_x ≤ R_y.
    effective_modulus : float or ndarray
        Contact modulus E′, Pa (see :func:`effective_modulus`).
    method : {"exact", "brewe-hamrock"}
        Which solution the derived properties use.
    exact : EllipticSolution
        Solution of the Hertz equation to machine precision.
    approximate : EllipticSolution
        Brewe–Hamrock curve-fit solution.
    race : str
        "inner", "outer" or "" (a contact not taken from a bearing).
    """

    Rx: np.ndarray | float
    Ry: np.ndarray | float
    effective_modulus: np.ndarray | float
    method: str
    exact: EllipticSolution
    approximate: EllipticSolution
    race: str = ""

    @property
    def curvature_sum(self):
        """Curvature sum 1/R = 1/R_x + 1/R_y, 1/m."""
        return 1.0 / self.Rx + 1.0 / self.Ry

    @property
    def R(self):
        """Curvature-sum radius R, m."""
        return 1.0 / self.curvature_sum

    @property
    def curvature_difference(self):
        """Curvature difference R_d = R (1/R_x − 1/R_y), dimensionless, in [0, 1)."""
        return self.R * (1.0 / self.Rx - 1.0 / self.Ry)

    @property
    def curvature_ratio(self):
        """Curvature ratio α_r = R_y / R_x, dimensionless, ≥ 1."""
        return self.Ry / self.Rx

    @property
    def _chosen(self):
        return self.exact if self.method == "exact" else self.approximate

    @property
    def ellipticity(self):
        """Ellipticity k = a/b, dimensionless."""
        return self._chosen[0]

    @property
    def first_kind(self):
        """ℱ, complete elliptic integral of the first kind, dimensionless."""
        return self._chosen[1]

    @property
    def second_kind(self):
        """ℰ, complete elliptic integral of the second kind, dimensionless."""
        return self._chosen[2]

    @property
    def stiffness(self):
        """Load–deflection constant K = π k E′ √(R ℰ / (4.5 ℱ³)), N/m^1.5."""
        return _stiffness(self.ellipticity, self.first_kind, self.second_kind, self.R,
                          self.effective_modulus)

    @property
    def stiffness_exact(self):
        """K from the exact solution, N/m^1.5."""
        k, f, e = self.exact
        return _stiffness(k, f, e, self.R, self.effective_modulus)

    @property
    def stiffness_approximate(self):
        """K from the Brewe–Hamrock fits, N/m^1.5."""
        k, f, e = self.approximate
        return _stiffness(k, f, e, self.R, self.effective_modulus)

    def under_load(self, load) -> ContactUnderLoad:
        """Semi-axes, maximum pressure and approach under a normal load.

        Hamrock & Anderson 1983, eqs. for D_y, D_x, δ:
        a = (6 k² ℰ W R / (π E′))^⅓, b = (6 ℰ W R / (π k E′))^⅓,
        δ = ℱ [9/(2 ℰ R) · (W/(π k E′))²]^⅓, p₀ = 3W/(2π a b).

        Parameters
        ----------
        load : float or array_like
            Normal load W, N, in [0, 1e12] (contact carries compression only); scalar or array.

        Returns
        -------
        ContactUnderLoad
            Floats for a scalar load (and scalar contact), arrays otherwise.

        Raises
        ------
        ValueError
            If a load is negative, above 1e12 N or not finite, or the loads' shape does not
            broadcast with the contact's (one load, or one per geometry of an array contact).
        """
        w = v.real_array("load", load, "N")
        _check_broadcast("load", w, np.shape(self.R))
        if np.any(w > MAX_LOAD):
            raise ValueError(f"load={w[w > MAX_LOAD].ravel()[0]:.6g} N: a contact load must be "
                             f"at most {MAX_LOAD:g} N")
        if np.any(w < 0.0):
            raise ValueError(
                f"load={w[w < 0].ravel()[0]:.6g} N: a contact load must be >= 0 (contact "
                "carries compression only)"
            )
        k, f, e = self.ellipticity, self.first_kind, self.second_kind
        R, ep = self.R, self.effective_modulus
        a = np.cbrt(6.0 * k**2 * e * w * R / (math.pi * ep))
        b = np.cbrt(6.0 * e * w * R / (math.pi * k * ep))
        delta = f * np.cbrt(9.0 / (2.0 * e * R) * (w / (math.pi * k * ep)) ** 2)
        # p₀ = 3W/(2πab) with ab = (6ℰWR/(πE′))^⅔ k^⅓, written without the division by ab
        # (which underflows to 0 for a subnormal load)
        p0 = 1.5 / math.pi * np.cbrt(w) / (np.cbrt(6.0 * e * R / (math.pi * ep)) ** 2
                                           * np.cbrt(k))
        if np.ndim(a) == 0:
            a, b, delta, p0 = float(a), float(b), float(delta), float(p0)
            w = float(w)
        return ContactUnderLoad(w, a, b, p0, delta)

    def load_at(self, deflection):
        """Normal load W = K δ^1.5 for a given approach.

        Parameters
        ----------
        deflection : float or array_like
            Mutual approach δ, m, in [0, 100] (a negative approach is a gap: no load).

        Returns
        -------
        float or ndarray
            Load W, N: a float for scalar input.

        Raises
        ------
        ValueError
            If a deflection is negative, above 100 m or not finite, or the deflections' shape
            does not broadcast with the contact's.
        """
        d = v.real_array("deflection", deflection, "m")
        _check_broadcast("deflection", d, np.shape(self.R))
        if np.any(d < 0.0):
            raise ValueError("deflection must be >= 0 m (a negative approach is a gap: no load)")
        if np.any(d > v.MAX_LENGTH):
            raise ValueError(f"deflection={d[d > v.MAX_LENGTH].ravel()[0]:.6g} m: it must be at "
                             f"most {v.MAX_LENGTH:g} m")
        out = self.stiffness * d**1.5
        return float(out) if np.ndim(out) == 0 else out


def _check_broadcast(name: str, values: np.ndarray, shape: tuple) -> None:
    """Refuse, naming the argument, values whose shape does not broadcast with an array
    contact's (numpy would raise its own message from deep inside the formulas)."""
    try:
        np.broadcast_shapes(values.shape, shape)
    except ValueError:
        raise ValueError(f"{name} of shape {values.shape} does not broadcast with the contact's "
                         f"shape {shape}: give one value, or one per geometry") from None


def _stiffness(k, first, second, R, ep):
    return math.pi * k * ep * np.sqrt(R * second / (4.5 * first**3))


def point_contact(Rx, Ry, effective_modulus, method: str = "exact", race: str = "") -> PointContact:
    """Hertz contact for given reduced radii and contact modulus.

    Arrays broadcast. If R_x > R_y the axes are relabelled so that R_x ≤ R_y (the minor axis
    lies along the smaller radius).

    Parameters
    ----------
    Rx, Ry : float or array_like
        Reduced radii, m, in [1e-9, 1e3], with max/min ≤ 1e4 (the curvature ratio the exact
        solution is verified for).
    effective_modulus : float or array_like
        Contact modulus E′, Pa, in [1e3, 1e13] (see :func:`effective_modulus`).
    method : {"exact", "brewe-hamrock"}, optional
        Solution the derived properties use (default "exact"); both are computed.
    race : str, optional
        Label stored in the result ("inner", "outer"; default "").

    Returns
    -------
    PointContact
        Floats for scalar input, arrays otherwise.

    Raises
    ------
    TypeError
        If an input is not real or ``method`` not a string.
    ValueError
        If a radius or the modulus is out of range, the shapes do not broadcast or ``method``
        is unknown.
    """
    v.choice("method", method, METHODS)
    rx = v.real_array("Rx", Rx, "m", positive_only=True)
    ry = v.real_array("Ry", Ry, "m", positive_only=True)
    ep = v.real_array("effective_modulus", effective_modulus, "Pa", positive_only=True)
    _check_contact(rx, ry, ep)
    rx, ry = np.minimum(rx, ry), np.maximum(rx, ry)
    ratio = ry / rx
    exact = ellipticity_exact(ratio)
    approx = ellipticity_brewe_hamrock(ratio)
    if rx.ndim == 0:
        rx, ry = float(rx), float(ry)
    if ep.ndim == 0:
        ep = float(ep)
    return PointContact(rx, ry, ep, method, exact, approx, race)


def hertz_contact(bearing: BallBearing, race: str = "inner", method: str = "exact") -> PointContact:
    """The ball–race Hertz contact of a bearing.

    Radii from :func:`race_radii`, contact modulus from the bearing's material (both bodies
    of it, :func:`effective_modulus`).

    Parameters
    ----------
    bearing : BallBearing
        The bearing.
    race : {"inner", "outer"}, optional
        Which raceway contact (default "inner").
    method : {"exact", "brewe-hamrock"}, optional
        Solution the derived properties use (default "exact").

    Returns
    -------
    PointContact
        The contact, with ``race`` set.

    Raises
    ------
    TypeError
        If ``bearing`` is not a :class:`BallBearing`.
    ValueError
        If ``race`` or ``method`` is unknown.
    """
    if not isinstance(bearing, BallBearing):
        raise TypeError(f"bearing must be a BallBearing, got {type(bearing).__name__}")
    rx, ry = race_radii(bearing, race)
    mat = bearing.material
    ep = effective_modulus(mat.youngs_modulus, mat.poisson_ratio)
    return point_contact(rx, ry, ep, method=method, race=race)


def series_stiffness(k_inner, k_outer):
    """Load–deflection constant of two Hertz contacts in series.

    Same load, approaches add: K = [K_i^(−2/3) + K_o^(−2/3)]^(−3/2).

    Parameters
    ----------
    k_inner, k_outer : float or array_like
        Load–deflection constants of the two contacts, N/m^1.5, > 0; broadcast together.

    Returns
    -------
    float or ndarray
        K, N/m^1.5: a float for scalar input.

    Raises
    ------
    ValueError
        If a constant is not positive and finite, or the shapes do not broadcast.
    """
    ki = v.real_array("k_inner", k_inner, "N/m^1.5", positive_only=True)
    ko = v.real_array("k_outer", k_outer, "N/m^1.5", positive_only=True)
    v.broadcastable(("k_inner", ki), ("k_outer", ko))
    with np.errstate(over="ignore", divide="ignore"):
        out = (ki ** (-2.0 / 3.0) + ko ** (-2.0 / 3.0)) ** -1.5
    return float(out) if out.ndim == 0 else out


def ball_stiffness(bearing: BallBearing, method: str = "exact") -> float:
    """Load–deflection constant of one ball between both races, N/m^1.5.

    The inner and outer contacts (:func:`hertz_contact`) in series (:func:`series_stiffness`).

    Parameters
    ----------
    bearing : BallBearing
        The bearing.
    method : {"exact", "brewe-hamrock"}, optional
        Hertz solution used (default "exact").

    Returns
    -------
    float
        K of W = K δ^1.5, N/m^1.5.

    Raises
    ------
    TypeError
        If ``bearing`` is not a :class:`BallBearing`.
    """
    v.instance("bearing", bearing, BallBearing)
    ki = hertz_contact(bearing, "inner", method).stiffness
    ko = hertz_contact(bearing, "outer", method).stiffness
    return series_stiffness(ki, ko)
