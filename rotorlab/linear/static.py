"""Static deflection under gravity (and any extra nodal loads) with the support reactions."""

from __future__ import annotations

import dataclasses
import math
import warnings
from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from .._blas import single_threaded_blas
from ..rotor.model import GRAVITY, Rotor
from ..rotor.supports import BallBearingSupport, Belt, Joint, LinearBearing
from ._common import check_rotor


@dataclass(frozen=True)
class StaticResult:
    """Static solution, made by :func:`static_deflection`.

    Attributes
    ----------
    rotor : Rotor
        The rotor solved.
    displacements : ndarray
        (n_nodes, 4) of (u_x, u_y, φ_x, φ_y), m and rad.
    reactions : ndarray
        (n_supports, 2) force each support exerts on the shaft in x and y, N (positive y =
        upwards, so supports carrying weight show positive y); :attr:`bearing_loads` is minus
        that, the load the shaft puts on each support.
    full_solution : ndarray
        (n_dofs,) the solution on all DOFs (housings included, constrained ones 0), m and rad.
    """

    rotor: Rotor
    displacements: np.ndarray
    reactions: np.ndarray
    full_solution: np.ndarray

    @property
    def bearing_loads(self) -> np.ndarray:
        """(n_supports, 2) load the shaft puts on each support, −reactions, N."""
        return -self.reactions

    @property
    def deflection_y(self) -> np.ndarray:
        """(n_nodes,) vertical deflection u_y of every node, m."""
        return self.displacements[:, 1]


#: Largest nodal load accepted in ``extra_loads``, N or N·m.
MAX_LOAD = 1e12


def _extra_loads(extra_loads, n: int) -> np.ndarray:
    """A finite load vector of length n (N, N·m), each entry at most MAX_LOAD."""
    extra = v.real_array("extra_loads", extra_loads, "N")
    if extra.shape != (n,):
        raise ValueError(f"extra_loads has shape {extra.shape}: it must be a vector of length "
                         f"{n} (one entry per DOF, N and N·m)")
    if np.any(np.abs(extra) > MAX_LOAD):
        bad = extra[np.abs(extra) > MAX_LOAD][0]
        raise ValueError(f"extra_loads contains {bad:.6g} N: entries must be at most "
                         f"{MAX_LOAD:g} N (N·m) in magnitude")
    return extra


@single_threaded_blas()
def static_deflection(rotor: Rotor, extra_loads=None, *, gravity: bool = True) -> StaticResult:
    """Static deflection of a rotor under gravity and nodal loads, with the support reactions.

    Solves K q = f for gravity acting in −y (if ``gravity``), the supports' constant forces (a
    :class:`~rotorlab.rotor.Belt`'s pull) and ``extra_loads``.

    Parameters
    ----------
    rotor : Rotor
        The rotor.
    extra_loads : array_like, optional
        (n_dofs,) vector over all DOFs (housings included), N and N·m, each entry at most 1e12
        in magnitude; default None.
    gravity : bool, optional
        Include the weight (default True).

    Returns
    -------
    StaticResult
        Displacements and support reactions.

    Raises
    ------
    TypeError
        If ``rotor`` is not a :class:`~rotorlab.rotor.model.Rotor` or ``gravity`` not a bool.
    ValueError
        If ``extra_loads`` has the wrong shape or entries out of range, the deflection is not
        finite, or the supports leave a rigid-body motion (K singular): a rotor must be
        supported to carry a static load.
    """
    rotor = check_rotor(rotor)
    gravity = v.flag("gravity", gravity)
    asm = rotor.assembled
    f = asm.static_load.copy() if gravity else asm.static_load - asm.gravity
    if extra_loads is not None:
        f = f + _extra_loads(extra_loads, f.size)
    K = asm.K[np.ix_(asm.free, asm.free)]
    ks = 0.5 * (K + K.T)
    evals = np.linalg.eigvalsh(ks) if K.size else np.ones(1)  # joints may hold every DOF
    if evals.min() <= 1e-12 * max(abs(evals).max(), 1.0):
        raise ValueError(
            "the rotor is not statically supported: its stiffness matrix is singular "
            "(a rigid-body motion is free); add supports before asking for a static deflection"
        )
    q = np.zeros(f.size)
    q[asm.free] = np.linalg.solve(K, f[asm.free])
    v.finite_result("extra_loads", q, "the static deflection")
    residual = asm.K @ q - f  # nonzero only on the constrained DOFs: the joint reactions
    reactions = np.zeros((len(rotor.supports), 2))
    for i, s in enumerate(rotor.supports):
        if isinstance(s, Joint):
            reactions[i] = residual[4 * s.node : 4 * s.node + 2]
        elif isinstance(s, LinearBearing | BallBearingSupport):
            rel = q[4 * s.node : 4 * s.node + 2]
            if i in asm.housing_dofs:  # the bearing's spring acts between shaft and housing
                rel = rel - q[asm.housing_dofs[i]]
            reactions[i] = -s.stiffness @ rel
        elif isinstance(s, Belt):
            n = np.array([np.cos(s.angle), np.sin(s.angle)])
            reactions[i] = -s.stiffness * n * (n @ q[4 * s.node : 4 * s.node + 2])
    disp = q[: 4 * rotor.n_nodes].reshape(rotor.n_nodes, 4)
    return StaticResult(rotor, disp, reactions, q)


@single_threaded_blas()
def linearise_ball_bearings(rotor: Rotor, extra_loads=None, *, max_iter: int = 100,
                            rtol: float = 1e-10) -> Rotor:
    """The rotor with every :class:`BallBearingSupport` given its static operating load.

    The loads are consistent with the rotor's static solution under gravity, the supports'
    constant forces (a belt's pull) and ``extra_loads``. The static problem is solved with the
    bearings' nonlinear Hertz forces, clearance included (Newton's method with the analytic
    contact Jacobians and a backtracking line search, from a secant-stiffness start), their
    tilt bushings and, under the bearings, their housings (each support's ``housing``: its
    springs and its weight). For a rotor on two bearings the loads are statically
    determinate; a belt or more bearings make them depend on every stiffness, and then a
    housing's few micrometres move a stiff belt's force by tens of newtons. The returned
    supports carry their loads; their dynamic stiffness is the tangent one at that load.

    Parameters
    ----------
    rotor : Rotor
        The rotor; returned unchanged if it has no :class:`BallBearingSupport`.
    extra_loads : array_like, optional
        (n_dofs,) vector over the rotor's DOFs (housings included), N and N·m, each entry at
        most 1e12 in magnitude; default None.
    max_iter : int, optional
        Largest number of Newton steps, in [1, 10000]; default 100.
    rtol : float, optional
        Residual accepted, relative to max(|f|, 1 N), in [1e-15, 1e-2] (checked by
        :func:`~rotorlab.bearing.load.solve_contact_statics`); default 1e-10.

    Returns
    -------
    Rotor
        A copy whose ball-bearing supports carry their ``load`` (N).

    Raises
    ------
    TypeError
        If ``rotor`` is not a :class:`~rotorlab.rotor.model.Rotor`.
    ValueError
        If an argument is out of range, a bearing's shaft translation is fixed by a joint, or
        the static solution does not converge.

    Warns
    -----
    UserWarning
        For a bearing that the solution leaves unloaded (its journal floating in the
        clearance): it gets load (0, 0) and no stiffness, and the warning names it.
    """
    from ..bearing.load import solve_contact_statics

    rotor = check_rotor(rotor)
    max_iter = v.iterations("max_iter", max_iter)
    indices = [i for i, s in enumerate(rotor.supports) if isinstance(s, BallBearingSupport)]
    if not indices:
        return rotor
    supports = list(rotor.supports)
    # the linear part: each ball bearing's tilt bushing, and its housing (springs and mass:
    # the housing's own weight sags its springs and so moves the load split too)
    trial = list(supports)
    for i in indices:
        s = supports[i]
        trial[i] = LinearBearing(s.node, 0.0, 0.0, tilt_stiffness=s.tilt_stiffness,
                                 name=s.name, housing=s.housing)
    lin = dataclasses.replace(rotor, supports=tuple(trial))
    asm = lin.assembled
    position = {int(dof): k for k, dof in enumerate(asm.free)}
    K = asm.K[np.ix_(asm.free, asm.free)]
    f = asm.static_load[asm.free].copy()
    extra = None
    if extra_loads is not None:
        # the trial rotor has the rotor's DOFs, housings included, in the same order
        extra = _extra_loads(extra_loads, asm.M.shape[0])
        f += extra[asm.free]
    links = []
    for i in indices:
        node = supports[i].node
        if 4 * node not in position or 4 * node + 1 not in position:
            raise ValueError(f"supports[{i}]: the shaft's translation at node {node} is fixed")
        shaft = [position[4 * node], position[4 * node + 1]]
        ground = [position[int(d)] for d in asm.housing_dofs[i][:2]] if i in asm.housing_dofs \
            else None
        links.append((i, shaft, ground))

    start = _secant_start(rotor, supports, indices, links, extra, asm, position)
    _, ball_forces = solve_contact_statics(
        K, f, [(supports[i].bearing, shaft, ground) for i, shaft, ground in links], start,
        max_iter=max_iter, rtol=rtol)
    forces = {i: ball_forces[k] for k, (i, _, _) in enumerate(links)}
    scale = max(float(np.linalg.norm(f)), 1.0)
    loads = {}
    for i, _, _ in links:
        loads[i] = -forces[i]  # the shaft's load on the bearing
        if np.linalg.norm(loads[i]) <= 1e-9 * scale:
            loads[i] = np.zeros(2)
            warnings.warn(
                f"supports[{i}]: in the static solution the journal of the bearing at node "
                f"{supports[i].node} floats in its clearance, unloaded: it has no stiffness "
                "(load it, e.g. with a belt pull, or reduce the clearance)", stacklevel=2)
    for i in indices:
        supports[i] = dataclasses.replace(supports[i], load=tuple(float(x) for x in loads[i]))
    return dataclasses.replace(rotor, supports=tuple(supports))


#: Secant steps before Newton: enough to bring every journal out to its races (Newton then
#: converges quadratically); more only cost time (each is a static solve and a load
#: distribution per bearing).
SECANT_STEPS = 3


def _secant_start(rotor, supports, indices, links, extra, asm, position):
    """A starting point for Newton: each ball bearing replaced by its secant stiffness
    |F|/|δ| along its load (δ from the ring's centre, clearance included), in series with
    its housing, the static problem solved and the loads fed back, a few times. Newton
    cannot start inside the clearance (no contact force, no stiffness); the secant springs
    put every journal out at the races."""
    from ..bearing.load import load_distribution

    secant = {i: 1e8 for i in indices}  # N/m, the order of a small bearing's stiffness
    q_trial = None
    for _ in range(SECANT_STEPS):
        trial = list(supports)
        for i in indices:
            s = supports[i]
            k = secant[i]
            kx, ky = (math.inf, math.inf) if s.housing is None else (s.housing.kxx,
                                                                     s.housing.kyy)
            trial[i] = LinearBearing(s.node, k * kx / (k + kx) if kx < math.inf else k,
                                     k * ky / (k + ky) if ky < math.inf else k,
                                     tilt_stiffness=s.tilt_stiffness, name=s.name)
        trial_rotor = dataclasses.replace(rotor, supports=tuple(trial))
        # the trial rotor's DOFs among the full ones: the shaft's, then the housings of the
        # supports other than the ball bearings (whose housings are in series in the trial)
        to_full = np.arange(trial_rotor.assembled.M.shape[0])
        for i, dofs in trial_rotor.assembled.housing_dofs.items():
            to_full[dofs] = asm.housing_dofs[i]
        q_trial = static_deflection(trial_rotor, None if extra is None else extra[to_full])
        for i in indices:
            load = q_trial.bearing_loads[i]
            magnitude = float(np.linalg.norm(load))
            if magnitude == 0.0:
                continue
            ld = load_distribution(supports[i].bearing, magnitude,
                                   load_angle=float(np.arctan2(load[1], load[0])))
            new = magnitude / ld.radial_displacement if ld.radial_displacement > 0 else 1e8
            secant[i] = new
    q = np.zeros(len(asm.free))
    for trial_dof, value in enumerate(q_trial.full_solution):
        k = position.get(int(to_full[trial_dof]))
        if k is not None:
            q[k] = value
    for i, _, ground in links:
        if ground is not None:  # the housing carries the bearing's load on its springs
            housing = supports[i].housing
            load = q_trial.bearing_loads[i]
            q[ground] = [load[0] / housing.kxx, (load[1] - housing.mass * GRAVITY) / housing.kyy]
    return q
