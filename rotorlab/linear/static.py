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
from ..rotor.supports import BallBearingSupport, Belt, Housing, Joint, LinearBearing
from ._common import check_rotor


@dataclass(frozen=True)
class StaticResult:
    """Static solution: ``displacements`` (n_nodes, 4) of (u_x, u_y, φ_x, φ_y) in m and rad;
    ``reactions`` (n_supports, 2): force (N) each support exerts on the shaft in x and y
    (positive y = upwards, so supports carrying weight show positive y); ``bearing_loads`` is
    minus that, the load the shaft puts on each support."""

    rotor: Rotor
    displacements: np.ndarray
    reactions: np.ndarray
    full_solution: np.ndarray

    @property
    def bearing_loads(self) -> np.ndarray:
        return -self.reactions

    @property
    def deflection_y(self) -> np.ndarray:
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
    """Solve K q = f for gravity acting in −y (if ``gravity``), the supports' constant forces
    (a :class:`~rotorlab.rotor.Belt`'s pull) and ``extra_loads``, a vector over all DOFs in N
    and N·m. Raises if the supports leave a rigid-body motion (K singular): a rotor must be
    supported to carry a static load."""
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
            reactions[i] = -s.stiffness @ q[4 * s.node : 4 * s.node + 2]
        elif isinstance(s, Housing):
            rel = q[4 * s.node : 4 * s.node + 2] - q[asm.housing_dofs[i]]
            reactions[i] = -s.bearing.stiffness @ rel
        elif isinstance(s, Belt):
            n = np.array([np.cos(s.angle), np.sin(s.angle)])
            reactions[i] = -s.stiffness * n * (n @ q[4 * s.node : 4 * s.node + 2])
    disp = q[: 4 * rotor.n_nodes].reshape(rotor.n_nodes, 4)
    return StaticResult(rotor, disp, reactions, q)


@single_threaded_blas()
def linearise_ball_bearings(rotor: Rotor, extra_loads=None, *, housings=None,
                            max_iter: int = 100, rtol: float = 1e-10) -> Rotor:
    """The rotor with every :class:`BallBearingSupport` given its static operating load,
    consistent with the rotor's static solution under gravity, the supports' constant forces
    (a belt's pull) and ``extra_loads`` (a vector over the rotor's DOFs, N and N·m).

    The static problem is solved with the bearings' nonlinear Hertz forces, clearance
    included (Newton's method with the analytic contact Jacobians and a backtracking line
    search), their tilt bushings and, under the bearings, the housings ``housings`` =
    {node: (k_x, k_y)} in N/m or {node: (k_x, k_y, mass)} with the housing's mass in kg
    (its weight on its springs). For a rotor on two bearings the loads are
    statically determinate; a belt or more bearings make them depend on every stiffness,
    and then a housing's few micrometres move a stiff belt's force by tens of newtons. The
    returned supports carry their loads; their dynamic stiffness is the tangent one at that
    load. A bearing that the solution leaves unloaded (its journal floating in the
    clearance) gets load (0, 0) and no stiffness, with a warning naming it."""
    from ..bearing.load import solve_contact_statics

    rotor = check_rotor(rotor)
    max_iter = v.iterations("max_iter", max_iter)
    if housings is not None and not isinstance(housings, dict):
        raise TypeError(f"housings must be a dict {{node: (k_x, k_y[, mass])}}, got "
                        f"{type(housings).__name__}")
    indices = [i for i, s in enumerate(rotor.supports) if isinstance(s, BallBearingSupport)]
    if not indices:
        return rotor
    supports = list(rotor.supports)
    series, weights = {}, {}
    for node, spec in dict(housings or {}).items():
        if not isinstance(spec, list | tuple) or len(spec) not in (2, 3):
            raise ValueError(f"housings[{node}]={spec!r}: give (k_x, k_y) in N/m, or "
                             "(k_x, k_y, mass) with the housing's mass in kg")
        series[node] = tuple(
            v.in_range(f"housings[{node}][{j}]", v.positive(f"housings[{node}][{j}]", spec[j],
                                                             "N/m"), 1.0, v.MAX_COEFFICIENT,
                       "N/m") for j in (0, 1))
        weights[node] = v.bounded(f"housings[{node}][2]", spec[2], v.MAX_MASS, "kg") \
            if len(spec) == 3 else 0.0
    # the linear part: each ball bearing's tilt bushing, on a housing spring where one is given
    # (the housing's own weight sags its springs and so moves the load split too)
    trial = list(supports)
    for i in indices:
        s = supports[i]
        bush = LinearBearing(s.node, 0.0, 0.0, tilt_stiffness=s.tilt_stiffness, name=s.name)
        trial[i] = Housing(bush, max(weights.get(s.node, 0.0), 1e-9), *series[s.node]) \
            if s.node in series else bush
    lin = dataclasses.replace(rotor, supports=tuple(trial))
    asm = lin.assembled
    position = {int(dof): k for k, dof in enumerate(asm.free)}
    K = asm.K[np.ix_(asm.free, asm.free)]
    f = asm.static_load[asm.free].copy()
    if extra_loads is not None:
        # the rotor's own DOFs (its ball bearings cannot be assembled before they have loads)
        n_rotor = 4 * rotor.n_nodes + 2 * sum(isinstance(s, Housing) for s in rotor.supports)
        extra = _extra_loads(extra_loads, n_rotor)
        padded = np.zeros(asm.M.shape[0])
        padded[:n_rotor] = extra
        f += padded[asm.free]
    links = []
    for i in indices:
        node = supports[i].node
        if 4 * node not in position or 4 * node + 1 not in position:
            raise ValueError(f"supports[{i}]: the shaft's translation at node {node} is fixed")
        shaft = [position[4 * node], position[4 * node + 1]]
        ground = [position[int(d)] for d in asm.housing_dofs[i][:2]] if i in asm.housing_dofs \
            else None
        links.append((i, shaft, ground))

    start = _secant_start(rotor, supports, indices, links, series, weights, extra_loads, asm,
                          position)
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


def _secant_start(rotor, supports, indices, links, series, weights, extra_loads, asm,
                  position):
    """A starting point for Newton: each ball bearing replaced by its secant stiffness
    |F|/|δ| along its load (δ from the ring's centre, clearance included), in series with
    its housing, the static problem solved and the loads fed back, a few times. Newton
    cannot start inside the clearance (no contact force, no stiffness); the secant springs
    put every journal out at the races."""
    from ..bearing.load import load_distribution

    secant = {i: 1e8 for i in indices}  # N/m, the order of a small bearing's stiffness
    q_trial = None
    for it in range(SECANT_STEPS):
        trial = list(supports)
        for i in indices:
            s = supports[i]
            k = secant[i]
            kx, ky = series.get(s.node, (math.inf, math.inf))
            trial[i] = LinearBearing(s.node, k * kx / (k + kx) if kx < math.inf else k,
                                     k * ky / (k + ky) if ky < math.inf else k,
                                     tilt_stiffness=s.tilt_stiffness, name=s.name)
        q_trial = static_deflection(dataclasses.replace(rotor, supports=tuple(trial)),
                                    extra_loads)
        for i in indices:
            load = q_trial.bearing_loads[i]
            magnitude = float(np.linalg.norm(load))
            if magnitude == 0.0:
                continue
            ld = load_distribution(supports[i].bearing, magnitude,
                                   load_angle=float(np.arctan2(load[1], load[0])))
            new = magnitude / ld.radial_displacement if ld.radial_displacement > 0 else 1e8
            # relaxed (geometric mean) after a few plain steps: a stiff belt makes them swing
            secant[i] = new if it < 4 else math.sqrt(secant[i] * new)
    q = np.zeros(len(asm.free))
    full = q_trial.full_solution
    for dof, k in position.items():
        if dof < full.size:
            q[k] = full[dof]
    for i, _, ground in links:
        if ground is not None:  # the housing carries the bearing's load on its springs
            kx, ky = series[supports[i].node]
            load = q_trial.bearing_loads[i]
            weight = weights.get(supports[i].node, 0.0) * GRAVITY
            q[ground] = [load[0] / kx, (load[1] - weight) / ky]
    return q
