"""Linearised (tangent) stiffness of a loaded ball bearing, its variation with the cage angle
and its average over one ball pitch, and the varying compliance against the clearance."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .. import _validate as v
from .._blas import single_threaded_blas
from .geometry import BallBearing
from .hertz import ball_stiffness
from .load import (
    _TOL_ABS,
    _TOL_REL,
    _check_load,
    contact_forces,
    load_distribution,
    max_load,
)


@dataclass(frozen=True)
class BearingStiffness:
    """Tangent stiffness of ``bearing`` under ``load``.

    Made by :func:`bearing_stiffness`.

    Attributes
    ----------
    bearing : BallBearing
        The bearing.
    load : ndarray
        The applied (F_x, F_y, F_a), N.
    cage_averaged : bool
        Whether ``radial``, ``matrix`` and ``tilt`` are averaged over one ball pitch.
    radial : ndarray
        (2, 2) stiffness on (x, y), N/m — at the first cage angle sampled (``cage_angle``), or
        averaged over one ball pitch when ``cage_averaged``.
    matrix : ndarray
        The full (3, 3) stiffness on (x, y, z), N/m, likewise.
    tilt : ndarray or None
        (5, 5) stiffness on (x, y, z, θ_x, θ_y) (N/m, N/rad, N·m/rad) when asked for, else
        None.
    cage_angles : ndarray
        (n,) cage angles sampled over one ball pitch, rad.
    radial_vs_angle : ndarray
        (n, 2, 2) radial stiffness at each of them, N/m: the variation over one ball pitch
        (the parametric "varying compliance" excitation of the shaft).
    displacements : ndarray
        (n, 3) equilibrium displacement (δ_x, δ_y, δ_z) of the inner ring at each cage angle,
        m.
    """

    bearing: BallBearing
    load: np.ndarray
    cage_averaged: bool
    radial: np.ndarray
    matrix: np.ndarray
    tilt: np.ndarray | None
    cage_angles: np.ndarray
    radial_vs_angle: np.ndarray
    displacements: np.ndarray

    @property
    def kxx(self) -> float:
        """Direct radial stiffness k_xx, N/m (``radial[0, 0]``)."""
        return float(self.radial[0, 0])

    @property
    def kyy(self) -> float:
        """Direct radial stiffness k_yy, N/m (``radial[1, 1]``)."""
        return float(self.radial[1, 1])

    @property
    def variation(self) -> float:
        """Peak-to-peak variation of k_yy over a ball pitch relative to its mean, dimensionless.

        0 when the mean is not positive.
        """
        k = self.radial_vs_angle[:, 1, 1]
        return float((k.max() - k.min()) / k.mean()) if k.mean() > 0 else 0.0

    @property
    def mean_radial(self) -> np.ndarray:
        """(2, 2) radial stiffness on (x, y) averaged over the cage angles sampled, N/m.

        The average over one ball pitch, what a shaft model that ignores the ball passes sees;
        the same as ``radial`` when ``cage_averaged``.
        """
        return self.radial_vs_angle.mean(axis=0)

    def rotated(self, angle: float) -> BearingStiffness:
        """This stiffness for the same load turned about the bearing axis, cage angles with it.

        The bearing is axisymmetric but for the ball positions, so turning the load and the balls
        together turns the equilibrium rigidly: K(θ + angle, ψ + angle) = R K(θ, ψ) Rᵀ exactly, R
        the rotation by ``angle`` on (x, y, z), and on (x, y, z, θ_x, θ_y) for ``tilt`` (the tilts
        turn as a vector, like x and y). A change of load direction thus costs no new equilibria.

        Parameters
        ----------
        angle : float
            The turn, rad, from +x towards +y (any finite value).

        Returns
        -------
        BearingStiffness
            load (N), radial/matrix/tilt (N/m, N/rad, N·m/rad), cage_angles (rad),
            radial_vs_angle (N/m) and displacements (m) turned.

        Raises
        ------
        TypeError, ValueError
            If ``angle`` is not a finite real number.
        """
        angle = v.real("angle", angle, "rad")
        c, s = math.cos(angle), math.sin(angle)
        r2 = np.array([[c, -s], [s, c]])
        r3 = np.eye(3)
        r3[:2, :2] = r2
        tilt = None
        if self.tilt is not None:
            r5 = np.eye(5)
            r5[:2, :2] = r2
            r5[3:, 3:] = r2
            tilt = r5 @ self.tilt @ r5.T
        return replace(self, load=r3 @ self.load, radial=r2 @ self.radial @ r2.T,
                       matrix=r3 @ self.matrix @ r3.T, tilt=tilt,
                       cage_angles=self.cage_angles + angle,
                       radial_vs_angle=np.einsum("ij,njk,lk->nil", r2, self.radial_vs_angle,
                                                 r2),
                       displacements=self.displacements @ r3.T)


def zero_round_off(stiffness, relative_tolerance: float = 1e-9) -> np.ndarray:
    """A stiffness with its round-off set to exactly 0.

    The couplings that the symmetry of a ball set makes vanish (k_xy with a ball under the
    load, or averaged over a pitch) come out of the sums over the balls as round-off, about
    1e-16 of the largest term; a real coupling below 1e-9 of it is below what the equilibrium
    resolves (its residual tolerance is 1e-10 of the load). Tables then show such terms as 0
    instead of a meaningless ±1e-16.

    Parameters
    ----------
    stiffness : array_like
        Any shape, at least one term, finite; N/m (or any one unit).
    relative_tolerance : float, optional
        Terms smaller in magnitude than this × the largest are zeroed; in [0, 1), default
        1e-9.

    Returns
    -------
    ndarray
        A copy of ``stiffness`` (same unit), the small terms 0.

    Raises
    ------
    TypeError, ValueError
        If ``stiffness`` is not a non-empty array of finite real numbers, or
        ``relative_tolerance`` lies outside [0, 1).
    """
    k = v.real_array("stiffness", stiffness)
    if k.size == 0:
        raise ValueError("stiffness must hold at least one term, got an empty array")
    tol = v.in_range("relative_tolerance", relative_tolerance, 0.0, 1.0, high_open=True)
    k = np.array(k, dtype=float)  # a copy: the caller's matrix stays as computed
    k[np.abs(k) < tol * np.abs(k).max()] = 0.0
    return k


def _tilt_matrix(bearing, displacement, cage_angle, k_ball):
    """5×5 stiffness Σ Tⱼᵀ kⱼ Tⱼ with Tⱼ mapping (x, y, z, θ_x, θ_y) to the ball's (radial,
    axial) motion: radial = c δ_x + s δ_y, axial = δ_z + R (s θ_x − c θ_y), R the radius of
    the inner groove curvature centre."""
    *_, (krr, kra, kaa) = contact_forces(bearing, displacement, cage_angle, k_ball)
    psi = cage_angle + 2.0 * math.pi * np.arange(bearing.n_balls) / bearing.n_balls
    c, s = np.cos(psi), np.sin(psi)
    r = 0.5 * bearing.inner_race_diameter + bearing.inner_groove_radius
    z = np.zeros_like(c)
    t_rad = np.stack([c, s, z, z, z], axis=1)
    t_ax = np.stack([z, z, 1.0 + z, r * s, -r * c], axis=1)
    return (np.einsum("j,ja,jb->ab", krr, t_rad, t_rad)
            + np.einsum("j,ja,jb->ab", kra, t_rad, t_ax)
            + np.einsum("j,ja,jb->ab", kra, t_ax, t_rad)
            + np.einsum("j,ja,jb->ab", kaa, t_ax, t_ax))


def _cage_angles_over_pitch(bearing: BallBearing, start: float, n: int) -> np.ndarray:
    """``n`` equally spaced cage angles over one ball pitch 2π/Z from ``start`` (rad)."""
    pitch = 2.0 * math.pi / bearing.n_balls
    return start + pitch * np.arange(n) / n


def _no_contact_error(bearing: BallBearing, radial_load: float, axial_load: float) -> ValueError:
    """The error of a stiffness asked for where no ball touches at any cage angle."""
    return ValueError(
        f"radial_load={radial_load:.6g} N, axial_load={axial_load:.6g} N: no ball touches "
        f"(radial clearance {0.5 * bearing.clearance * 1e6:.3g} µm), so the bearing has "
        "no stiffness at this load; give a load, or a preload (negative clearance)"
    )


def bearing_stiffness(
    bearing: BallBearing,
    radial_load: float = 0.0,
    *,
    axial_load: float = 0.0,
    load_angle: float = -0.5 * math.pi,
    cage_angle: float = 0.0,
    cage_averaged: bool = False,
    n_angles: int = 16,
    include_tilt: bool = False,
) -> BearingStiffness:
    """Tangent stiffness of a bearing at its static equilibrium under load.

    The equilibrium (that of :func:`~rotorlab.bearing.load.load_distribution`) is solved at
    ``n_angles`` cage angles over one ball pitch, all at once (the batched Newton solver of
    :func:`clearance_sweep`: about the cost of one equilibrium, and the same result to the
    equilibrium tolerance, 1e-10 of the load); the stiffness is taken at the first angle, or
    averaged over them with ``cage_averaged``.

    Parameters
    ----------
    bearing : BallBearing
        The bearing.
    radial_load : float, optional
        Radial load on the inner ring, N, in [0, :func:`~rotorlab.bearing.load.max_load`];
        default 0.
    axial_load : float, optional
        Axial load, N, in the same range; default 0.
    load_angle : float, optional
        Direction of the radial load, rad from +x towards +y; default −π/2 (−y).
    cage_angle : float, optional
        The first of the cage angles sampled, rad; default 0.
    cage_averaged : bool, optional
        Return the mean over the cage angles instead of the stiffness at ``cage_angle``
        (default False).
    n_angles : int, optional
        Cage angles sampled over one ball pitch 2π/Z, in [1, 10000]; default 16.
    include_tilt : bool, optional
        Also compute the (5, 5) stiffness with the tilts θ_x, θ_y (default False).

    Returns
    -------
    BearingStiffness
        The stiffness and its variation over one ball pitch.

    Raises
    ------
    TypeError
        If ``bearing`` is not a :class:`BallBearing` or a flag is not a bool.
    ValueError
        If an argument is out of range, or no ball touches (zero load inside the clearance):
        the bearing has no stiffness there, and a linear model cannot represent it.
    """
    v.instance("bearing", bearing, BallBearing)
    n = v.integer("n_angles", n_angles, 1, 10_000)
    cage_angle = v.real("cage_angle", cage_angle, "rad")
    theta = v.real("load_angle", load_angle, "rad")
    cage_averaged = v.flag("cage_averaged", cage_averaged)
    include_tilt = v.flag("include_tilt", include_tilt)
    limit = max_load(bearing)
    fr = _check_load("radial_load", radial_load, limit)
    fa = _check_load("axial_load", axial_load, limit)
    angles = _cage_angles_over_pitch(bearing, cage_angle, n)
    # clearance_sweep measures the cage position from the load line
    sweep = clearance_sweep(bearing, fr, [bearing.clearance], axial_load=fa, load_angle=theta,
                            cage_offsets=angles - theta)
    if not sweep.loaded.any():
        raise _no_contact_error(bearing, fr, fa)
    mats = sweep.stiffness[0]
    displacements = sweep.displacements[0]
    chosen = mats.mean(axis=0) if cage_averaged else mats[0]
    tilt = None
    if include_tilt:
        k = ball_stiffness(bearing)
        tilts = [_tilt_matrix(bearing, d, a, k) for d, a in zip(displacements, angles,
                                                                strict=True)]
        tilt = np.mean(tilts, axis=0) if cage_averaged else tilts[0]
    load = np.array([fr * math.cos(theta), fr * math.sin(theta), fa])
    return BearingStiffness(bearing, load, cage_averaged, chosen[:2, :2].copy(), chosen, tilt,
                            angles, mats[:, :2, :2], displacements)


@dataclass(frozen=True)
class VaryingCompliance:
    """How the inner ring moves under a constant load as the balls roll through one pitch.

    The motion repeats at the ball-pass frequency. Made by :func:`varying_compliance`.

    Attributes
    ----------
    cage_angles : ndarray
        (n,) cage angles over one pitch, rad.
    displacement : ndarray
        (n, 2) inner-ring displacement (δ_x, δ_y) at each, m.
    peak_to_peak : float
        Peak-to-peak of the displacement along the load, m.
    """

    cage_angles: np.ndarray
    displacement: np.ndarray
    peak_to_peak: float


def varying_compliance(bearing: BallBearing, radial_load: float, *, n_angles: int = 64,
                       load_angle: float = -0.5 * math.pi) -> VaryingCompliance:
    """Quasi-static displacement of the inner ring over one ball pitch under a constant load.

    Its peak-to-peak (along the load) is the size of the parametric varying-compliance
    vibration.

    Parameters
    ----------
    bearing : BallBearing
        The bearing.
    radial_load : float
        Radial load, N, in [0, :func:`~rotorlab.bearing.load.max_load`].
    n_angles : int, optional
        Cage angles sampled over one pitch, in [2, 100000]; default 64.
    load_angle : float, optional
        Direction of the load, rad from +x towards +y; default −π/2 (−y).

    Returns
    -------
    VaryingCompliance
        The displacements and their peak-to-peak along the load.

    Raises
    ------
    TypeError
        If ``bearing`` is not a :class:`BallBearing`.
    ValueError
        If an argument is out of range or an equilibrium is not reached.
    """
    v.instance("bearing", bearing, BallBearing)
    n = v.integer("n_angles", n_angles, 2, 100_000)
    load_angle = v.real("load_angle", load_angle, "rad")
    pitch = 2.0 * math.pi / bearing.n_balls
    angles = pitch * np.arange(n) / n
    disp = np.array([load_distribution(bearing, radial_load, load_angle=load_angle,
                                       cage_angle=a).displacement[:2] for a in angles])
    along = disp @ np.array([math.cos(load_angle), math.sin(load_angle)])
    return VaryingCompliance(angles, disp, float(along.max() - along.min()))


@dataclass(frozen=True)
class ClearanceSweep:
    """The varying compliance of one bearing under one load against its clearance.

    Made by :func:`clearance_sweep`; n clearances, m cage positions.

    Attributes
    ----------
    bearing : BallBearing
        The bearing (at its own clearance).
    radial_load : float
        Radial load, N.
    axial_load : float
        Axial load, N.
    load_angle : float
        Direction of the radial load, rad from +x.
    clearances : ndarray
        (n,) diametral clearances, m (negative = preload).
    cage_offsets : ndarray
        (m,) cage positions sampled, rad from the load line: by default from a ball under the
        load (0) to two balls straddling it (half a pitch).
    displacements : ndarray
        (n, m, 3) the inner ring's equilibrium (δ_x, δ_y, δ_z), m.
    stiffness : ndarray
        (n, m, 3, 3) the tangent stiffness ∂F/∂δ there, N/m (as
        :func:`rotorlab.load_distribution`).
    loaded : ndarray of int
        (n, m) the number of balls in contact.
    peak_to_peak : ndarray
        (n,) peak-to-peak of the ring's motion along the load over the cage positions, m.
    n_loaded : ndarray of int
        (n, 2) the fewest and most loaded balls over them.
    """

    bearing: BallBearing
    radial_load: float
    axial_load: float
    load_angle: float
    clearances: np.ndarray
    cage_offsets: np.ndarray
    displacements: np.ndarray
    stiffness: np.ndarray
    loaded: np.ndarray
    peak_to_peak: np.ndarray
    n_loaded: np.ndarray


def _batched_contacts(a, half_gap, k, c, s, d):
    """:func:`rotorlab.bearing.load.contact_forces` for N problems at once: half_gap (N,) the
    radial clearance P_d/2 of each, c, s (N, Z) the cosines and sines of its ball angles,
    d (N, 3) its displacements. Returns force (N, 3), Jacobian (N, 3, 3), ball loads (N, Z)."""
    radial = a - half_gap[:, None] + d[:, :1] * c + d[:, 1:2] * s
    axial = np.broadcast_to(d[:, 2:3], radial.shape)
    dist = np.hypot(radial, axial)
    defl = dist - a
    loaded = defl > 0.0
    dp = np.where(loaded, defl, 0.0)
    q = k * dp**1.5
    safe = np.where(dist > 0, dist, 1.0)
    nr = np.where(dist > 0, radial / safe, 1.0)
    na = np.where(dist > 0, axial / safe, 0.0)
    force = -np.stack([np.sum(q * nr * c, 1), np.sum(q * nr * s, 1), np.sum(q * na, 1)], 1)
    kn = 1.5 * k * np.sqrt(dp)
    kt = np.where(loaded & (dist > 0), q / safe, 0.0)
    krr = kn * nr**2 + kt * (1.0 - nr**2)
    kra = (kn - kt) * nr * na
    kaa = kn * na**2 + kt * (1.0 - na**2)
    xy = np.sum(krr * c * s, 1)
    xz, yz = np.sum(kra * c, 1), np.sum(kra * s, 1)
    jac = -np.stack([
        np.stack([np.sum(krr * c * c, 1), xy, xz], 1),
        np.stack([xy, np.sum(krr * s * s, 1), yz], 1),
        np.stack([xz, yz, np.sum(kaa, 1)], 1),
    ], 1)
    return force, jac, q


def _batched_newton_step(jac, r, gap):
    """:func:`rotorlab.bearing.load._newton_step` for N problems: the Newton step in the
    directions a loaded ball resists, a push of a tenth of ``gap`` (N,) along the residual in
    the others (no ball touches, or one does: the ring slides until enough engage)."""
    u, sv, vt = np.linalg.svd(-jac)
    stiff = sv > 1e-9 * np.maximum(sv.max(axis=1, keepdims=True), 1e-300)
    ur = np.einsum("nji,nj->ni", u, r)
    step = np.einsum("nji,nj->ni", vt, np.where(stiff, ur / np.where(stiff, sv, 1.0), 0.0))
    push = np.einsum("nji,nj->ni", vt, np.where(stiff, 0.0, np.einsum("nij,nj->ni", vt, r)))
    size = np.sqrt(np.sum(push * push, 1))
    scale = np.where(size > 0.0, 0.1 * gap / np.where(size > 0.0, size, 1.0), 0.0)
    return step + scale[:, None] * push


@single_threaded_blas()
def clearance_sweep(
    bearing: BallBearing,
    radial_load: float,
    clearances,
    *,
    axial_load: float = 0.0,
    load_angle: float = -0.5 * math.pi,
    n_offsets: int = 3,
    cage_offsets=None,
    max_iter: int = 100,
) -> ClearanceSweep:
    """The varying compliance of a bearing under a constant load for each of several clearances.

    How far the inner ring moves along the load as the balls roll through one pitch, and how
    many balls carry it.

    The ball set is mirror-symmetric about the load line when a ball sits under the load and
    again half a pitch later, so the motion along the load is an even, pitch-periodic function
    of the cage offset: ``n_offsets`` cage positions from 0 to half a pitch cover it. Its
    extremes sit at those two positions except near the clearances where they swap, where this
    underestimates the full-pitch :func:`varying_compliance` by a few nm. Each point is the
    equilibrium :func:`rotorlab.load_distribution` finds (same Newton method, tolerance and
    result), all ``len(clearances) × n_offsets`` of them solved together, so a sweep of 41
    clearances costs about as much as a few single equilibria.

    Parameters
    ----------
    bearing : BallBearing
        The bearing; its own clearance is replaced by each of ``clearances``.
    radial_load : float
        Radial load, N, in [0, :func:`~rotorlab.bearing.load.max_load`] (the largest load
        the bearing's Hertz contacts represent, as for
        :func:`~rotorlab.bearing.load.load_distribution`).
    clearances : array_like
        (n,) diametral clearances, m (negative = preload), non-empty 1-D; each must be valid
        for the bearing (see :class:`BallBearing`: in (−0.02·D, 2A)).
    axial_load : float, optional
        Axial load, N, in the same range; default 0.
    load_angle : float, optional
        Direction of the radial load, rad from +x towards +y; default −π/2 (−y).
    n_offsets : int, optional
        Cage positions from 0 to half a pitch, in [2, 1000]; default 3. Ignored when
        ``cage_offsets`` is given.
    cage_offsets : array_like, optional
        Cage positions to sample instead, rad from the load line, non-empty 1-D: e.g. a whole
        pitch for the stiffness's variation (:func:`bearing_stiffness`'s).
    max_iter : int, optional
        Largest number of Newton iterations, in [1, 10000]; default 100.

    Returns
    -------
    ClearanceSweep
        Displacements, stiffnesses and loaded balls at every clearance and cage position.

    Raises
    ------
    TypeError
        If ``bearing`` is not a :class:`BallBearing`.
    ValueError
        If an argument is out of range, a clearance is invalid for the bearing, or
        equilibrium is not reached in ``max_iter`` iterations.
    """
    if not isinstance(bearing, BallBearing):
        raise TypeError(f"bearing must be a BallBearing, got {type(bearing).__name__}")
    limit = max_load(bearing)
    fr = _check_load("radial_load", radial_load, limit)
    fa = _check_load("axial_load", axial_load, limit)
    theta = v.real("load_angle", load_angle, "rad")
    n_off = v.integer("n_offsets", n_offsets, 2, 1000)
    if cage_offsets is not None:
        offsets = v.real_array("cage_offsets", cage_offsets, "rad")
        if offsets.ndim != 1 or offsets.size == 0:
            raise ValueError(f"cage_offsets must be a non-empty 1-D array, got shape "
                             f"{offsets.shape}")
        n_off = offsets.size
    iters = v.integer("max_iter", max_iter, 1, 10_000)
    cl = v.real_array("clearances", clearances, "m")
    if cl.ndim != 1 or cl.size == 0:
        raise ValueError(f"clearances must be a non-empty 1-D array, got shape {cl.shape}")
    for extreme in (cl.min(), cl.max()):  # the geometric limits are monotone in P_d
        replace(bearing, clearance=float(extreme))
    z, a = bearing.n_balls, bearing.groove_center_distance
    k = ball_stiffness(bearing)  # the contact radii do not depend on the clearance
    pitch = 2.0 * math.pi / z
    if cage_offsets is None:
        offsets = np.linspace(0.0, 0.5 * pitch, n_off)
    n = cl.size * n_off
    gaps = np.repeat(0.5 * cl, n_off)
    psi = ((theta + np.tile(offsets, cl.size))[:, None] + pitch * np.arange(z))
    c, s = np.cos(psi), np.sin(psi)
    applied = np.array([fr * math.cos(theta), fr * math.sin(theta), fa])
    tolerance = _TOL_REL * math.sqrt(float(applied @ applied)) + _TOL_ABS

    # Stribeck's first guess, as load_distribution's
    dr = np.maximum(gaps, 0.0) + (5.0 * max(fr, 1e-6 * fa) / (z * k)) ** (2 / 3)
    d = np.zeros((n, 3))
    d[:, 0], d[:, 1] = dr * math.cos(theta), dr * math.sin(theta)
    if fa > 0.0:
        free = np.arccos(1.0 - np.maximum(2.0 * gaps, 0.0) / (2.0 * a))
        alpha = np.maximum(free, 0.05)
        d[:, 2] = ((a - gaps) * np.tan(alpha)
                   + (fa / (z * k * np.sin(alpha))) ** (2 / 3) / np.sin(alpha))
    # no load with clearance: the ring rests centred, no ball loaded
    settled = np.zeros(n, dtype=bool)
    if fr == 0.0 and fa == 0.0:
        settled = gaps >= 0.0
        d[settled] = 0.0
    push_gap = np.maximum(np.abs(gaps), 1e-6)

    def residual(idx, trial):
        force = _batched_contacts(a, gaps[idx], k, c[idx], s[idx], trial)[0] + applied
        return np.sqrt(np.sum(force * force, 1))

    for _ in range(iters):
        force, jac, _ = _batched_contacts(a, gaps, k, c, s, d)
        r = force + applied
        norm = np.sqrt(np.sum(r * r, 1))
        active = np.flatnonzero((norm > tolerance) & ~settled)
        if active.size == 0:
            break
        step = _batched_newton_step(jac[active], r[active], push_gap[active])
        # backtracking per problem: the first step length that does not raise the residual
        t = np.ones(active.size)
        trial = d[active] + step
        pending = np.arange(active.size)
        while pending.size:
            ok = residual(active[pending], trial[pending]) <= norm[active[pending]]
            t[pending[~ok]] *= 0.5
            pending = pending[~ok & (t[pending] > 1e-6)]
            trial[pending] = d[active[pending]] + t[pending, None] * step[pending]
        d[active] = trial
    else:
        force = _batched_contacts(a, gaps, k, c, s, d)[0] + applied
        norm = np.sqrt(np.sum(force * force, 1))
        bad = (norm > tolerance) & ~settled
        if bad.any():
            worst = int(np.argmax(np.where(bad, norm, -1.0)))
            raise ValueError(
                f"clearance_sweep did not reach equilibrium in {iters} iterations at "
                f"clearance={cl[worst // n_off]:.6g} m (residual {norm[worst]:.3g} N for load "
                f"{math.sqrt(float(applied @ applied)):.3g} N)")
    _, jac, q = _batched_contacts(a, gaps, k, c, s, d)
    disp = d.reshape(cl.size, n_off, 3)
    along = disp[..., :2] @ np.array([math.cos(theta), math.sin(theta)])
    loaded = np.count_nonzero(q > 0.0, axis=1).reshape(cl.size, n_off)
    return ClearanceSweep(
        bearing, fr, fa, theta, cl.copy(), offsets, disp, -jac.reshape(cl.size, n_off, 3, 3),
        loaded, along.max(axis=1) - along.min(axis=1),
        np.stack([loaded.min(axis=1), loaded.max(axis=1)], axis=1))
