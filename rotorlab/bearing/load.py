"""Static load distribution in a ball bearing with rigid rings (Harris & Kotzalas, *Rolling
Bearing Analysis*, ch. 7; Jones's model restricted to the ring translations).

The inner ring is displaced by (δ_x, δ_y, δ_z) relative to the outer ring. Ball j sits at
ψ_j = ψ_c + 2πj/Z (ψ_c the cage angle, from +x towards +y). Its groove curvature centres,
A = (f_i + f_o − 1)D apart when touching without load, are then

    radial  A − P_d/2 + δ_x cos ψ_j + δ_y sin ψ_j,     axial  δ_z

apart, so the ball is compressed by δ_j = √(radial² + axial²) − A (no force when δ_j ≤ 0:
clearance) and carries Q_j = K δ_j^1.5 (K of the ball between both races, in series) along
the line of centres, at the contact angle α_j = atan2(axial, radial). Equilibrium with the
applied load (F_x, F_y, F_a) on the inner ring is solved by Newton's method with the
analytic Jacobian, which at the solution is also the bearing's tangent stiffness.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from .._blas import single_threaded_blas
from .geometry import BallBearing
from .hertz import ball_stiffness

_TOL_REL = 1e-10  # equilibrium residual accepted, relative to the load ...
_TOL_ABS = 1e-12  # ... plus this many newtons (Newton converges quadratically: cheap)
#: Largest ball compression, as a fraction of D, that a load may ask for (by Stribeck's
#: estimate Q_max ≈ 5F/Z): far beyond the static load rating, where Hertz theory (small
#: strains) has long stopped holding; 2.2e5 N radial for the 6206.
MAX_COMPRESSION = 0.05


def max_load(bearing: BallBearing, k_ball: float | None = None) -> float:
    """The largest radial or axial load the static solvers accept for a bearing.

    Z·K·(0.05·D)^1.5 / 5: the load whose Stribeck estimate (Q_max ≈ 5F/Z) compresses the most
    loaded ball by 5 % of its diameter, far beyond the static load rating, where Hertz theory
    (small strains) has long stopped holding; 2.2e5 N radial for the 6206.

    Parameters
    ----------
    bearing : BallBearing
        The bearing.
    k_ball : float, optional
        Load–deflection constant of one ball between both races, N/m^1.5; default
        :func:`~rotorlab.bearing.hertz.ball_stiffness` of ``bearing`` (not checked: pass it
        only to save recomputing it).

    Returns
    -------
    float
        The load limit, N.
    """
    k = ball_stiffness(bearing) if k_ball is None else k_ball
    return bearing.n_balls * k * (MAX_COMPRESSION * bearing.ball_diameter) ** 1.5 / 5.0


def _check_load(name: str, value, limit: float) -> float:
    load = v.non_negative(name, value, "N")
    if load > limit:
        raise ValueError(
            f"{name}={load:.6g} N: it must lie in [0, {limit:.6g}] N for this bearing (a larger "
            f"load would compress a ball by more than {MAX_COMPRESSION:g}·D, far outside "
            "Hertz theory)")
    return load


def preload_force(bearing: BallBearing, k_ball: float) -> float:
    """Sum of the ball loads the preload alone sets up, Z·K·(−P_d/2)^1.5, N (0 with clearance).

    The scale of the internal forces that the equilibrium residual is measured against.

    Parameters
    ----------
    bearing : BallBearing
        The bearing (its ``clearance`` P_d, negative for preload).
    k_ball : float
        Load–deflection constant of one ball between both races, N/m^1.5.

    Returns
    -------
    float
        The force, N, ≥ 0.
    """
    return bearing.n_balls * k_ball * max(-0.5 * bearing.clearance, 0.0) ** 1.5


def _norm(x) -> float:
    """Euclidean norm of a short vector (np.linalg.norm costs more than the sum here)."""
    x = np.asarray(x, dtype=float)
    return math.sqrt(float(x @ x))


def _ball_angles(bearing: BallBearing, cage_angle: float) -> np.ndarray:
    return cage_angle + 2.0 * math.pi * np.arange(bearing.n_balls) / bearing.n_balls


def contact_forces(bearing: BallBearing, displacement, cage_angle: float = 0.0,
                   k_ball: float | None = None):
    """Ball forces on the inner ring for a given inner-ring displacement.

    The force law of the module notes, evaluated without any checks (the solvers' inner
    loop).

    Parameters
    ----------
    bearing : BallBearing
        The bearing.
    displacement : array_like
        (δ_x, δ_y) or (δ_x, δ_y, δ_z) of the inner ring relative to the outer ring, m
        (δ_z = 0 when omitted).
    cage_angle : float, optional
        Cage angle ψ_c of ball 0, rad from +x towards +y; default 0.
    k_ball : float, optional
        Load–deflection constant of one ball between both races, N/m^1.5; default
        :func:`~rotorlab.bearing.hertz.ball_stiffness` of ``bearing``.

    Returns
    -------
    force : ndarray
        (3,) force exerted BY the balls ON the inner ring, N.
    jacobian : ndarray
        (3, 3) derivative of that force with respect to the displacement, N/m.
    deflection : ndarray
        (Z,) per-ball compression δ_j, m (negative = gap).
    load : ndarray
        (Z,) per-ball load Q_j, N.
    contact_angle : ndarray
        (Z,) per-ball contact angle α_j, rad.
    ball_stiffness : tuple of ndarray
        (k_rr, k_ra, k_aa), each (Z,): per-ball stiffness in the ball's radial–axial plane,
        N/m.
    """
    d = np.zeros(3)
    d[: len(displacement)] = displacement
    k = ball_stiffness(bearing) if k_ball is None else k_ball
    psi = _ball_angles(bearing, cage_angle)
    c, s = np.cos(psi), np.sin(psi)
    a = bearing.groove_center_distance
    radial = a - 0.5 * bearing.clearance + d[0] * c + d[1] * s
    axial = np.full_like(radial, d[2])
    dist = np.hypot(radial, axial)
    defl = dist - a
    loaded = defl > 0.0
    dp = np.where(loaded, defl, 0.0)
    q = k * dp**1.5
    with np.errstate(invalid="ignore", divide="ignore"):
        nr = np.where(dist > 0, radial / dist, 1.0)  # direction cosines of the contact line
        na = np.where(dist > 0, axial / dist, 0.0)
    # force on the inner ring: each compressed ball pushes it back along the contact line
    force = -np.array([np.sum(q * nr * c), np.sum(q * nr * s), np.sum(q * na)])
    # Jacobian: d(q n)/dd = 1.5 k δ^0.5 n nᵀ + q (I − n nᵀ)/dist  (in ball-local r, a), mapped
    # to x, y, z by ∂radial/∂d = (c, s, 0), ∂axial/∂d = (0, 0, 1)
    kn = 1.5 * k * np.sqrt(dp)
    kt = np.where(loaded & (dist > 0), q / np.where(dist > 0, dist, 1.0), 0.0)
    krr = kn * nr**2 + kt * (1.0 - nr**2)
    kra = (kn - kt) * nr * na
    kaa = kn * na**2 + kt * (1.0 - na**2)
    jac = -np.array([
        [np.sum(krr * c * c), np.sum(krr * c * s), np.sum(kra * c)],
        [np.sum(krr * c * s), np.sum(krr * s * s), np.sum(kra * s)],
        [np.sum(kra * c), np.sum(kra * s), np.sum(kaa)],
    ])
    alpha = np.arctan2(axial, radial)
    return force, jac, defl, q, alpha, (krr, kra, kaa)


@dataclass(frozen=True)
class LoadDistribution:
    """Equilibrium of a loaded bearing, made by :func:`load_distribution`.

    Attributes
    ----------
    bearing : BallBearing
        The bearing solved.
    load : ndarray
        The applied (F_x, F_y, F_a), N.
    cage_angle : float
        Cage angle ψ_c of ball 0, rad.
    displacement : ndarray
        (δ_x, δ_y, δ_z) of the inner ring relative to the outer ring, m.
    ball_angles : ndarray
        (Z,) angular positions ψ_j of the balls, rad.
    deflections : ndarray
        (Z,) ball compressions, m (negative = gap).
    loads : ndarray
        (Z,) ball loads, N.
    contact_angles : ndarray
        (Z,) contact angles, rad.
    stiffness : ndarray
        (3, 3) tangent stiffness ∂F/∂δ of the bearing at this point, N/m (x, y, z).
    residual : float
        Equilibrium error, N.
    iterations : int
        Newton iterations taken (0 for the unloaded bearing with clearance).
    """

    bearing: BallBearing
    load: np.ndarray
    cage_angle: float
    displacement: np.ndarray
    ball_angles: np.ndarray
    deflections: np.ndarray
    loads: np.ndarray
    contact_angles: np.ndarray
    stiffness: np.ndarray
    residual: float
    iterations: int

    @property
    def max_ball_load(self) -> float:
        """Largest ball load Q_max, N."""
        return float(self.loads.max())

    @property
    def n_loaded(self) -> int:
        """Number of balls in contact."""
        return int(np.count_nonzero(self.loads > 0.0))

    @property
    def radial_displacement(self) -> float:
        """Radial displacement δ_r = |(δ_x, δ_y)| of the inner ring, m."""
        return float(np.hypot(*self.displacement[:2]))

    @property
    def load_zone_half_angle(self) -> float:
        """Half-width ψ_l of the continuous load zone about the ring's radial displacement δ_r, rad.

        A ball at φ from δ_r is compressed when (A − P_d/2 + δ_r cos φ)² + δ_z² > A², i.e.
        cos φ > (√(A² − δ_z²) − A + P_d/2)/δ_r (Harris eq. 7.6, cos ψ_l = (P_d/2)/δ_r, without
        axial displacement). π when every ball is loaded.
        """
        a = self.bearing.groove_center_distance
        dz = abs(float(self.displacement[2]))
        threshold = (math.sqrt(a * a - dz * dz) if dz < a else 0.0) - a + self.clearance_gap
        dr = self.radial_displacement
        if dr == 0.0:
            return math.pi if threshold < 0.0 else 0.0
        ratio = threshold / dr
        return math.pi if ratio <= -1.0 else 0.0 if ratio >= 1.0 else math.acos(ratio)

    @property
    def clearance_gap(self) -> float:
        """Radial clearance P_d/2, m (negative under preload)."""
        return 0.5 * self.bearing.clearance

    @property
    def stribeck_number(self) -> float:
        """Z·Q_max/F_r, dimensionless, F_r the radial load (N).

        How many times the mean share F_r/Z the most loaded ball carries. Stribeck's 4.37 for many
        balls at zero clearance (1/J_r(0.5), Harris & Kotzalas Table 7.1); designers take ≈ 5 to
        allow for clearance. math.inf without radial load, where it is undefined.
        """
        radial_load = float(np.hypot(*self.load[:2]))
        if radial_load == 0.0:
            return math.inf
        return self.bearing.n_balls * self.max_ball_load / radial_load

    @property
    def load_distribution_factor(self) -> float:
        """Load distribution factor ε = ½(1 − P_d/(2δ_r)), dimensionless (Harris eq. 7.5).

        0.5 for zero clearance, < 0.5 with clearance, > 0.5 with preload; math.inf without radial
        displacement (δ_r = 0), where it is undefined.
        """
        dr = self.radial_displacement
        return 0.5 * (1.0 - self.clearance_gap / dr) if dr > 0 else math.inf


@single_threaded_blas()
def load_distribution(
    bearing: BallBearing,
    radial_load: float = 0.0,
    *,
    axial_load: float = 0.0,
    load_angle: float = -0.5 * math.pi,
    cage_angle: float = 0.0,
    max_iter: int = 100,
) -> LoadDistribution:
    """Static equilibrium of a bearing under radial and axial load on the inner ring.

    Solved by Newton's method with the analytic Jacobian and a backtracking line search (module
    notes). Zero load with clearance leaves the ring free inside the clearance: the centred
    position is returned with no ball loaded. A deep-groove bearing with clearance cannot carry
    an axial load alone before the clearance is taken up: the solution then finds the axial
    offset at which the balls engage.

    Parameters
    ----------
    bearing : BallBearing
        The bearing.
    radial_load : float, optional
        Radial load on the inner ring, N, in [0, :func:`max_load`] (a larger load would
        compress a ball by more than 0.05·D, far outside Hertz theory); default 0.
    axial_load : float, optional
        Axial load along +z, N, in [0, :func:`max_load`]; default 0.
    load_angle : float, optional
        Direction of the radial load, rad from +x (any finite value); default −π/2, i.e. −y
        (gravity).
    cage_angle : float, optional
        Cage angle ψ_c of ball 0, rad (any finite value); default 0.
    max_iter : int, optional
        Largest number of Newton iterations, in [1, 10000]; default 100.

    Returns
    -------
    LoadDistribution
        The equilibrium, with the tangent stiffness there.

    Raises
    ------
    TypeError
        If ``bearing`` is not a :class:`BallBearing`.
    ValueError
        If a load or ``max_iter`` is out of range, or equilibrium is not reached in
        ``max_iter`` iterations (or the contact forces overflow on the way).
    """
    v.instance("bearing", bearing, BallBearing)
    k = ball_stiffness(bearing)
    limit = max_load(bearing, k)
    fr = _check_load("radial_load", radial_load, limit)
    fa = _check_load("axial_load", axial_load, limit)
    theta = v.real("load_angle", load_angle, "rad")
    psi_c = v.real("cage_angle", cage_angle, "rad")
    max_iter = v.iterations("max_iter", max_iter)
    applied = np.array([fr * math.cos(theta), fr * math.sin(theta), fa])
    if fr == 0.0 and fa == 0.0 and bearing.clearance >= 0.0:
        _, jac, defl, q, alpha, _ = contact_forces(bearing, np.zeros(3), psi_c, k)
        return LoadDistribution(bearing, applied, psi_c, np.zeros(3), _ball_angles(bearing, psi_c),
                                defl, q, alpha, -jac, 0.0, 0)
    d = _initial_guess(bearing, fr, fa, theta, k)
    # the residual is a difference of ball forces: measured against the applied load and the
    # preload's internal forces, both of which it carries to rounding
    tolerance = _TOL_REL * float(_norm(applied)) + _TOL_ABS
    floor = tolerance + _TOL_REL * preload_force(bearing, k)  # reachable under any preload
    norm = math.inf
    for it in range(1, max_iter + 1):  # noqa: B007 - the count is returned
        force, jac, *_ = contact_forces(bearing, d, psi_c, k)
        r = force + applied
        norm = _norm(r)
        if norm <= tolerance:
            break
        step = _newton_step(jac, r, d, bearing)
        # backtracking: accept the first step length that reduces the residual
        t = 1.0
        reduced = False
        while t > 1e-6:
            trial = d + t * step
            f_trial = contact_forces(bearing, trial, psi_c, k)[0] + applied
            if _norm(f_trial) <= norm:  # equal: sliding freely inside the clearance
                reduced = True
                break
            t *= 0.5
        if not reduced and norm <= floor:
            break  # at the rounding floor of the preloaded balls' forces: converged
        d = trial
    else:
        if norm <= floor:
            return _result(bearing, applied, psi_c, d, k, max_iter)
        raise ValueError(
            f"load_distribution did not reach equilibrium in max_iter={max_iter} iterations "
            f"(residual {norm:.3g} N for load {_norm(applied):.3g} N)"
        )
    return _result(bearing, applied, psi_c, d, k, it)


def _result(bearing, applied, psi_c, d, k, iterations):
    force, jac, defl, q, alpha, _ = contact_forces(bearing, d, psi_c, k)
    return LoadDistribution(bearing, applied, psi_c, d, _ball_angles(bearing, psi_c), defl, q,
                            alpha, -jac, float(_norm(force + applied)), iterations)


def _initial_guess(bearing, fr, fa, theta, k):
    """Stribeck's estimate: Q_max ≈ 5 F_r / Z, so δ_r ≈ P_d/2 + (Q_max/K)^(2/3) along the
    load; for axial load the clearance is taken up at the free contact angle."""
    z = bearing.n_balls
    a = bearing.groove_center_distance
    dr = max(0.5 * bearing.clearance, 0.0) + (5.0 * max(fr, 1e-6 * fa) / (z * k)) ** (2 / 3)
    d = np.array([dr * math.cos(theta), dr * math.sin(theta), 0.0])
    if fa > 0.0:
        alpha = max(bearing.free_contact_angle, 0.05)
        engage = (a - 0.5 * bearing.clearance) * math.tan(alpha)
        d[2] = engage + (fa / (z * k * math.sin(alpha))) ** (2 / 3) / math.sin(alpha)
    return d


def _newton_step(jac, r, d, bearing):
    """Newton step for force(d) + applied = r → 0, with ∂force/∂d = jac.

    Directions in which no loaded ball resists (the null space of jac: all of them when no
    ball touches, the tangent of the clearance circle when only one does) get a push along
    the residual of a tenth of the radial clearance or of the ring's displacement, whichever
    is larger (at least 0.1 µm), so the ring slides until enough balls engage (a 3-ball
    bearing whose one loaded ball does not line up with the load must slide far); the other
    directions take the Newton step."""
    if not (np.all(np.isfinite(jac)) and np.all(np.isfinite(r))):
        raise ValueError("load_distribution: the contact forces overflow (not finite) on the "
                         "way to equilibrium; the load is too large for this bearing")
    u, sv, vt = np.linalg.svd(-jac)
    stiff = sv > 1e-9 * max(sv.max(), 1e-300)
    step = vt[stiff].T @ ((u[:, stiff].T @ r) / sv[stiff])
    free = vt[~stiff]
    push = free.T @ (free @ r)
    if _norm(push) > 0.0:
        gap = max(0.5 * abs(bearing.clearance), _norm(d), 1e-6)
        step = step + 0.1 * gap * push / _norm(push)
    return step


def solve_contact_statics(stiffness, load, links, start, *, max_iter: int = 100,
                          rtol: float = 1e-10):
    """Static equilibrium of a linear structure joined to ball bearings: K q = f + Σ F_b(q).

    Newton's method with the analytic contact Jacobians (:func:`contact_forces`, clearance
    included) and a backtracking line search; a weak spring (1 kN/m) in the step's Jacobian
    keeps it defined while a journal floats inside its clearance.

    Parameters
    ----------
    stiffness : array_like
        (n, n) stiffness matrix K of the linear part, N/m.
    load : array_like
        (n,) load vector f of the linear part, N.
    links : list of (BallBearing, sequence of int, sequence of int or None)
        (bearing, shaft, ground) per bearing: the inner ring moves with the two DOFs ``shaft``
        (indices of x, y), the outer ring with ``ground`` (two indices, e.g. a housing) or
        stands still (None).
    start : array_like
        (n,) first guess, m (and rad); it should put the journals at their races.
    max_iter : int, optional
        Largest number of Newton steps, in [1, 10000]; default 100.
    rtol : float, optional
        Residual accepted, relative to max(|f|, 1 N), in [1e-15, 1e-2]; default 1e-10.

    Returns
    -------
    q : ndarray
        (n,) static displacement.
    forces : ndarray
        (n_links, 2) ball forces on each shaft, N (x, y).

    Raises
    ------
    ValueError
        If ``max_iter`` or ``rtol`` is out of range, or the iteration does not converge.
    """
    K = np.asarray(stiffness, dtype=float)
    f = np.asarray(load, dtype=float)
    max_iter = v.iterations("max_iter", max_iter)
    rtol = v.in_range("rtol", rtol, 1e-15, 1e-2)

    def residual(q):
        r = f - K @ q
        jac = -K.copy()
        forces = np.zeros((len(links), 2))
        for k, (bearing, shaft, ground) in enumerate(links):
            rel = q[shaft] - (q[ground] if ground is not None else 0.0)
            force, jb, *_ = contact_forces(bearing, rel)
            forces[k] = force[:2]
            jb = jb[:2, :2]
            r[shaft] += force[:2]
            jac[np.ix_(shaft, shaft)] += jb
            if ground is not None:
                r[ground] -= force[:2]
                jac[np.ix_(shaft, ground)] -= jb
                jac[np.ix_(ground, shaft)] -= jb
                jac[np.ix_(ground, ground)] += jb
        return r, jac, forces

    # a journal inside its clearance has no contact stiffness, and a structure held only by
    # such bearings no stiffness at all: a weak spring (1 kN/m, far below any contact) in
    # the step's Jacobian keeps it defined and points it towards the races
    soft = np.zeros_like(K)
    for _, shaft, ground in links:
        soft[shaft, shaft] += 1e3
        if ground is not None:
            soft[ground, ground] += 1e3
            soft[shaft, ground] -= 1e3
            soft[ground, shaft] -= 1e3
    scale = max(float(np.linalg.norm(f)), 1.0)
    q = np.array(start, dtype=float)
    r, jac, forces = residual(q)
    for _ in range(max_iter):
        if np.linalg.norm(r) <= rtol * scale:
            return q, forces
        step = np.linalg.lstsq(jac - soft, r, rcond=None)[0]
        # backtracking: the contact law is stiffening and has a kink at the clearance
        t = 1.0
        for _ in range(30):
            trial = q - t * step
            r_new, jac_new, forces_new = residual(trial)
            if np.linalg.norm(r_new) < np.linalg.norm(r):
                break
            t *= 0.5
        q, r, jac, forces = trial, r_new, jac_new, forces_new
    if np.linalg.norm(r) <= rtol * scale:
        return q, forces
    raise ValueError(f"the static solution with the ball bearings did not converge in "
                     f"{max_iter} Newton steps (residual {np.linalg.norm(r):.3g} N)")
