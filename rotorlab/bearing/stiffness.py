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
from .load import _TOL_ABS, _TOL_REL, contact_forces, load_distribution


@dataclass(frozen=True)
class BearingStiffness:
    """Tangent stiffness of ``bearing`` under ``load`` (F_x, F_y, F_a in N).

    radial : (2, 2) N/m on (x, y) — at ``cage_angle``, or averaged over one ball pitch when
        ``cage_averaged``; matrix : the full (3, 3) on (x, y, z) likewise; tilt : (5, 5) on
        (x, y, z, θ_x, θ_y) (N/m, N/rad, N·m/rad) when asked for, else None.
    cage_angles (n,) rad and radial_vs_angle (n, 2, 2) N/m: the variation over one ball pitch
    (the parametric "varying compliance" excitation of the shaft).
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
        return float(self.radial[0, 0])

    @property
    def kyy(self) -> float:
        return float(self.radial[1, 1])

    @property
    def variation(self) -> float:
        """Peak-to-peak variation of k_yy over a ball pitch relative to its mean."""
        k = self.radial_vs_angle[:, 1, 1]
        return float((k.max() - k.min()) / k.mean()) if k.mean() > 0 else 0.0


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
    """Tangent stiffness of ``bearing`` at the static equilibrium under ``radial_load`` (N) in
    the direction ``load_angle`` and ``axial_load`` (N). The variation over one ball pitch is
    sampled at ``n_angles`` cage angles; ``cage_averaged`` returns the mean over them.

    Raises ValueError when no ball touches (zero load inside the clearance): the bearing has
    no stiffness there, and a linear model cannot represent it."""
    if not isinstance(bearing, BallBearing):
        raise TypeError(f"bearing must be a BallBearing, got {type(bearing).__name__}")
    n = v.integer("n_angles", n_angles, 1, 10_000)
    cage_angle = v.real("cage_angle", cage_angle, "rad")
    cage_averaged = v.flag("cage_averaged", cage_averaged)
    include_tilt = v.flag("include_tilt", include_tilt)
    pitch = 2.0 * math.pi / bearing.n_balls
    angles = cage_angle + pitch * np.arange(n) / n
    results = [load_distribution(bearing, radial_load, axial_load=axial_load,
                                 load_angle=load_angle, cage_angle=a) for a in angles]
    if all(r.n_loaded == 0 for r in results):
        raise ValueError(
            f"radial_load={radial_load:.6g} N, axial_load={axial_load:.6g} N: no ball touches "
            f"(radial clearance {0.5 * bearing.clearance * 1e6:.3g} µm), so the bearing has "
            "no stiffness at this load; give a load, or a preload (negative clearance)"
        )
    mats = np.array([r.stiffness for r in results])
    chosen = mats.mean(axis=0) if cage_averaged else mats[0]
    tilt = None
    if include_tilt:
        k = ball_stiffness(bearing)
        tilts = [_tilt_matrix(bearing, r.displacement, a, k) for r, a in zip(results, angles,
                                                                               strict=True)]
        tilt = np.mean(tilts, axis=0) if cage_averaged else tilts[0]
    return BearingStiffness(bearing, results[0].load, cage_averaged, chosen[:2, :2].copy(),
                            chosen, tilt, angles, mats[:, :2, :2],
                            np.array([r.displacement for r in results]))


@dataclass(frozen=True)
class VaryingCompliance:
    """How the inner ring moves under a constant load as the balls roll through one pitch:
    ``cage_angles`` (n,) rad, ``displacement`` (n, 2) m, and the peak-to-peak of the
    displacement along the load (m). It repeats at the ball-pass frequency."""

    cage_angles: np.ndarray
    displacement: np.ndarray
    peak_to_peak: float


def varying_compliance(bearing: BallBearing, radial_load: float, *, n_angles: int = 64,
                       load_angle: float = -0.5 * math.pi) -> VaryingCompliance:
    """Quasi-static displacement of the inner ring over one ball pitch under a constant
    ``radial_load`` (N): its peak-to-peak (along the load) is the size of the parametric
    varying-compliance vibration."""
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

    clearances (n,) m, diametral (negative = preload); cage_offsets (m,) rad, the cage
    positions sampled, from a ball under the load (0) to two balls straddling it (half a
    pitch); displacements (n, m, 3) m and stiffness (n, m, 3, 3) N/m, the inner ring's
    equilibrium and the tangent stiffness ∂F/∂δ there (as :func:`rotorlab.load_distribution`);
    loaded (n, m) the balls in contact; peak_to_peak (n,) m of the ring's motion along the
    load over one pitch; n_loaded (n, 2) the fewest and most loaded balls over it."""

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
    """The varying compliance of ``bearing`` under a constant ``radial_load`` (N, along
    ``load_angle``) and ``axial_load`` (N) for each of ``clearances`` (m, diametral; negative
    = preload): how far the inner ring moves along the load as the balls roll through one
    pitch, and how many balls carry it.

    The ball set is mirror-symmetric about the load line when a ball sits under the load and
    again half a pitch later, so the motion along the load is an even, pitch-periodic
    function of the cage offset: ``n_offsets`` cage positions from 0 to half a pitch cover it.
    Its extremes sit at those two positions except near the clearances where they swap,
    where this underestimates the full-pitch :func:`varying_compliance` by a few nm.
    ``cage_offsets`` (rad from the load line) samples other cage positions instead, e.g. a
    whole pitch for the stiffness's variation (:func:`bearing_stiffness`'s). Each
    point is the equilibrium :func:`rotorlab.load_distribution` finds (same Newton method,
    tolerance and result), all ``len(clearances) × n_offsets`` of them solved together, so
    a sweep of 41 clearances costs about as much as a few single equilibria."""
    if not isinstance(bearing, BallBearing):
        raise TypeError(f"bearing must be a BallBearing, got {type(bearing).__name__}")
    fr = v.non_negative("radial_load", radial_load, "N")
    fa = v.non_negative("axial_load", axial_load, "N")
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
