"""The contact law of a ball bearing and its housing, shared by the bearing and the rotor
kernels: Hertzian ball contacts with clearance and contact damping, the race profile
(spalls, waviness) that changes each ball's compression, and the housing the outer ring
sits in. Structures in :mod:`rotorlab.sim._params`; slow obvious twins in
``tests/naive.py``.

Ball j of a bearing sits at ψ_j = cage + 2πj/Z (cage = ``cage_start`` + ``cage_ratio``·θ).
For the journal's displacement r and velocity v relative to the outer ring it is
compressed by δ_j = r·e_j − P_d/2 − (profile offset), e_j = (cos ψ_j, sin ψ_j), and pushes
the journal back with F_j = max(0, K δ_j^1.5 + c_d v·e_j) while δ_j > 0.

Everything here is inlined into the kernels' time loops (``inline="always"``): numba passes
a structure to a function that is not inlined field by field, and called per stage or per
ball these helpers made the rotor run-up 1.6 times slower and the bearing kernel's contact
1.4 times dearer.
"""

from __future__ import annotations

import math

from numba import njit

# the module itself, not its names: a kernel's cache then depends on its structures' file
from . import _params

TWO_PI = 2.0 * math.pi


@njit(cache=True, error_model="numpy", inline="always")
def spall_drop(s, width, depth, radius):
    """How far (m) a ball of ``radius`` (m) dips at arc position ``s`` (m) into a spall of
    ``width`` and ``depth`` (m): limited by the nearer edge, R − √(R² − e²), and by the
    depth."""
    if s < 0.0 or s >= width:
        return 0.0
    e = s if s < width - s else width - s
    if e >= radius:
        return depth
    edge = radius - math.sqrt(radius * radius - e * e)
    return edge if edge < depth else depth


@njit(cache=True, error_model="numpy", inline="always")
def wrap_angle(a):
    """``a`` (rad) reduced to [0, 2π). floor, not %: fmod is several times slower and this
    runs for every ball, spall and stage."""
    a -= TWO_PI * math.floor(a / TWO_PI)
    return a if a < TWO_PI else 0.0


@njit(cache=True, error_model="numpy", inline="always")
def profile_offsets(cage, theta, bearing, profile, out):
    """Loss of compression (m) of every ball of ``bearing`` into ``out`` (Z,) for its
    :class:`RaceProfile` ``profile``: spalls dip, waviness adds (negative). ``cage`` is the
    cage angle and θ the shaft angle (rad). All balls in one call: a call per ball costs
    more than the dips themselves. (Every kernel inlines this, and numba copies an inlined
    function once per call in it: one call of each helper per case keeps compiling short.)"""
    n_balls = bearing.pitch_cos.shape[0]
    pitch = TWO_PI / n_balls
    rb = bearing.ball_radius
    for j in range(n_balls):
        out[j] = 0.0
    for k in range(profile.spall_place.shape[0]):
        place = profile.spall_place[k]
        start = profile.spall_start[k]
        width = profile.spall_width[k]
        depth = profile.spall_depth[k]
        if place == _params.BALL:  # on ball 0, turning with its spin, striking each race in turn
            beta = wrap_angle(start + bearing.spin_ratio * theta)
            for face in range(2):  # facing the outer race, then (half a turn on) the inner
                arc = beta if face == 0 else wrap_angle(beta - math.pi)
                out[0] += spall_drop(rb * arc, width, depth, rb)
        else:
            on_inner = place == _params.INNER_RACE  # the inner race turns with the shaft
            radius = bearing.inner_race_radius if on_inner else bearing.outer_race_radius
            for j in range(n_balls):
                angle = cage + j * pitch - start
                if on_inner:
                    angle -= theta
                out[j] += spall_drop(radius * wrap_angle(angle), width, depth, rb)
    for k in range(profile.wave_place.shape[0]):
        on_inner = profile.wave_place[k] == _params.INNER_RACE
        for j in range(n_balls):
            psi = cage + j * pitch
            angle = psi - theta if on_inner else psi
            out[j] -= profile.wave_amplitude[k] * math.cos(profile.wave_order[k] * angle
                                                           + profile.wave_phase[k])


@njit(cache=True, error_model="numpy", inline="always")
def ball_forces(rx, ry, rvx, rvy, cos_cage, sin_cage, bearing, offsets, q):
    """Force (fx, fy) in N of the balls of ``bearing`` on the journal, for the journal's
    displacement (rx, ry) in m and velocity (rvx, rvy) in m/s relative to the outer ring,
    the cosine and sine of the cage angle and the balls' profile offsets ``offsets`` (Z,)
    in m (from :func:`profile_offsets`; None for perfect races). Each ball's force (N)
    goes to ``q`` (Z,); ``offsets`` may be ``q`` itself.

    The cage's cosine and sine are given (an integrator whose stages share a time computes
    them once), and each ball's direction comes from them and its tabulated pitch angle,
    independently per ball: rotating from ball to ball chains the balls, which is slower.
    With ``offsets`` None numba compiles the offset away."""
    gap = bearing.half_clearance
    k = bearing.ball_stiffness
    cd = bearing.contact_damping
    pitch_cos = bearing.pitch_cos
    pitch_sin = bearing.pitch_sin
    fx = 0.0
    fy = 0.0
    for j in range(pitch_cos.shape[0]):
        cj = cos_cage * pitch_cos[j] - sin_cage * pitch_sin[j]
        sj = sin_cage * pitch_cos[j] + cos_cage * pitch_sin[j]
        delta = rx * cj + ry * sj - gap
        if offsets is not None:
            delta -= offsets[j]
        f = 0.0
        if delta > 0.0:
            f = k * delta * math.sqrt(delta) + cd * (rvx * cj + rvy * sj)
            if f < 0.0:  # a contact can push, never pull
                f = 0.0
        q[j] = f
        fx -= f * cj
        fy -= f * sj
    return fx, fy


@njit(cache=True, error_model="numpy", inline="always")
def housing_acceleration(housing, fx, fy, hx, hy, hvx, hvy):
    """Acceleration (m/s²) of the :class:`HousingParams` ``housing`` at (hx, hy) m moving
    at (hvx, hvy) m/s, under the ball forces (fx, fy) N that push the journal (the outer
    ring feels the opposite), its springs, dampers and constant load."""
    return ((-fx - housing.kxx * hx - housing.cxx * hvx + housing.load_x) / housing.mass,
            (-fy - housing.kyy * hy - housing.cyy * hvy + housing.load_y) / housing.mass)


# numba's cache is not safe for two processes compiling different specialisations at once,
# and it does not notice a change in a module a kernel calls into: lock_caches handles both
from ._cache_lock import lock_caches  # noqa: E402 - after the kernels it changes

lock_caches(globals())
