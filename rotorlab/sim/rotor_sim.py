"""Run-up simulation of a rotor on nonlinear ball bearings.

The finite-element rotor is reduced by Craig–Bampton component-mode synthesis: the shaft
translations at the ball bearings stay physical (the contact forces act on them), the rest
is represented by the fixed-interface modes below a cut-off frequency. Gyroscopic and
damping matrices are projected on the same basis; gravity, unbalance and the bearing
contact forces drive it. The jitted right-hand side and RK4 loop are in
``_rotor_kernel.py`` (the ball contacts in ``_contact.py``).
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass, replace

import numpy as np
import scipy.linalg as sla

from .. import _validate as v
from ..bearing.load import solve_contact_statics
from ..rotor.components import Unbalance
from ..rotor.model import GRAVITY, Rotor
from ..rotor.supports import BallBearingSupport, LinearBearing
from . import _rotor_kernel as kern
from .bearing_sim import MAX_SUBSTEPS, check_steps, sample_count
from .defects import Spall
from .pack import (
    is_perfect,
    pack_bearing,
    pack_housing,
    pack_motion,
    pack_order_forces,
    pack_profile,
    pack_rotor,
)
from .profiles import SpeedProfile, constant


@dataclass(frozen=True)
class ReducedRotor:
    """Craig–Bampton reduction of a rotor without its ball bearings.

    Made by :func:`craig_bampton`. The n reduced coordinates q are, in order, u_x, u_y at
    each of the n_b bearing nodes (physical, m), the fixed-interface modes kept, and the
    static correction for the constant load (modal, mass-normalised: kg^½·m).

    Attributes
    ----------
    rotor : Rotor
        The rotor reduced (without its ball bearings).
    bearing_nodes : tuple of int
        The n_b shaft nodes whose translations stay physical.
    T : ndarray
        (n_free, n) maps the reduced coordinates to the rotor's free DOFs; the first 2·n_b
        reduced coordinates are u_x, u_y at the bearing nodes.
    M, K, C, G : ndarray
        (n, n) the projected mass, stiffness, damping and gyroscopic (per rad/s of shaft
        speed) matrices, Tᵀ X T.
    gravity : ndarray
        (n,) the projected constant load (the weight and any belt pull), Tᵀ f₀.
    cutoff_hz : float
        The highest fixed-interface mode kept, Hz (0 when none is kept).
    """

    rotor: Rotor
    bearing_nodes: tuple
    T: np.ndarray
    M: np.ndarray
    K: np.ndarray
    C: np.ndarray
    G: np.ndarray
    gravity: np.ndarray
    cutoff_hz: float

    def shape(self, node: int, direction: str) -> np.ndarray:
        """Reduced-coordinate row giving u_x or u_y of one shaft node.

        Parameters
        ----------
        node : int
            Shaft node whose translation is a free DOF of the rotor (not checked otherwise).
        direction : str
            "x" for u_x; any other value gives u_y (not checked).

        Returns
        -------
        ndarray
            (n,) the row of :attr:`T`: u = row @ q, m.

        Raises
        ------
        ValueError
            If that translation is not a free DOF (fixed by a joint, or the node is not on
            the shaft).
        """
        free = list(self.rotor.assembled.free)
        dof = 4 * node + (0 if direction == "x" else 1)
        return self.T[free.index(dof)]


def craig_bampton(rotor: Rotor, bearing_nodes, cutoff_hz: float = 1500.0) -> ReducedRotor:
    """Craig–Bampton reduction of a rotor, keeping the translations at its bearing nodes.

    Kept: u_x, u_y at ``bearing_nodes`` (the constraint modes: the interior's static shape
    for each unit boundary displacement), the fixed-interface modes (bearing nodes held) up
    to ``cutoff_hz`` — at least the four lowest — and the static correction for the
    constant load (the weight, any belt pull: the interior's deflection under it with the
    bearing nodes held, M-orthogonal to the kept modes, when it is not negligible). With it
    the reduced model's static equilibrium is the full model's for any bearing forces.

    Parameters
    ----------
    rotor : Rotor
        The rotor without the bearings at ``bearing_nodes`` (its other supports stay in K).
    bearing_nodes : list or tuple of int
        Non-empty; each a shaft node in [0, n_nodes − 1] whose translations are free (not
        fixed by a joint).
    cutoff_hz : float, optional
        Highest fixed-interface mode kept, Hz, > 0; default 1500.

    Returns
    -------
    ReducedRotor
        The reduced matrices and the basis T.

    Raises
    ------
    TypeError
        If ``rotor`` is not a :class:`Rotor`, ``bearing_nodes`` not a non-empty list or tuple,
        or a node not an integer.
    ValueError
        If ``cutoff_hz`` is not finite and > 0, a node is off the shaft or its translation
        fixed by a joint, or with the bearing nodes held the rotor can still move as a rigid
        body (at least two bearings, or other supports, are needed).
    """
    v.instance("rotor", rotor, Rotor)
    v.positive("cutoff_hz", cutoff_hz, "Hz")
    if not isinstance(bearing_nodes, list | tuple) or not bearing_nodes:
        raise TypeError(f"bearing_nodes must be a non-empty list of node numbers, got "
                        f"{bearing_nodes!r:.80}")
    bearing_nodes = [v.integer(f"bearing_nodes[{i}]", n, 0, rotor.n_nodes - 1)
                     for i, n in enumerate(bearing_nodes)]
    asm = rotor.assembled
    free = list(asm.free)
    M, K, C, G = asm.reduced()
    boundary = []
    for node in bearing_nodes:
        for d in (0, 1):
            dof = 4 * node + d
            if dof not in free:
                raise ValueError(f"bearing node {node}: its translation is fixed by a joint")
            boundary.append(free.index(dof))
    boundary = np.array(boundary)
    interior = np.setdiff1d(np.arange(len(free)), boundary)
    kii = K[np.ix_(interior, interior)]
    kib = K[np.ix_(interior, boundary)]
    try:
        with warnings.catch_warnings():
            # an ill-conditioned interior is a rigid-body motion to rounding: not a warning
            warnings.simplefilter("error", sla.LinAlgWarning)
            psi = -sla.solve(0.5 * (kii + kii.T), kib, assume_a="pos")
    except (sla.LinAlgError, sla.LinAlgWarning, ValueError) as exc:
        raise ValueError("with its bearing nodes held the rotor can still move as a rigid body: "
                         "at least two bearings (or other supports) are needed") from exc
    w2, phi = sla.eigh(0.5 * (kii + kii.T), M[np.ix_(interior, interior)])
    keep = np.sqrt(np.clip(w2, 0, None)) / (2 * math.pi) <= cutoff_hz
    keep[: min(4, keep.size)] = True
    phi = phi[:, keep]
    # the static correction for the constant load (weight, belt pull): the interior's
    # deflection under it with the bearing nodes held, M-orthogonal to the kept modes. With
    # it the reduced model's static equilibrium is the full model's for any bearing forces
    # (the truncated modes otherwise miss part of the sag at interior nodes such as the
    # pulley); it is a smooth shape, so it adds no stiff mode (no shorter time step)
    g_i = asm.static_load[asm.free][interior]
    if np.any(g_i):
        m_ii = M[np.ix_(interior, interior)]
        sag = sla.solve(0.5 * (kii + kii.T), g_i, assume_a="pos")
        whole = math.sqrt(max(float(sag @ m_ii @ sag), 0.0))
        sag -= phi @ (phi.T @ (m_ii @ sag))
        # small next to the whole sag (most of it is in the first modes), but a stiff belt
        # turns even 0.05 µm at the pulley into a visible force
        norm = math.sqrt(max(float(sag @ m_ii @ sag), 0.0))
        if norm > 1e-10 * whole:
            phi = np.column_stack([phi, sag / norm])
    n_b, n_m = boundary.size, phi.shape[1]
    T = np.zeros((len(free), n_b + n_m))
    T[boundary, np.arange(n_b)] = 1.0
    T[np.ix_(interior, np.arange(n_b))] = psi
    T[np.ix_(interior, n_b + np.arange(n_m))] = phi
    red = [T.T @ X @ T for X in (M, K, C, G)]
    gravity = T.T @ asm.static_load[asm.free]
    cut = float(np.sqrt(w2[keep].max()) / (2 * math.pi)) if n_m else 0.0
    return ReducedRotor(rotor, tuple(bearing_nodes), T, *red, gravity, cut)


#: How many times simulate_rotor reports progress during a run (when asked to).
PROGRESS_STEPS = 40


@dataclass(frozen=True)
class MotorExcitation:
    """The drive motor felt through the belt: an order force along the belt.

    A force along the belt at shaft ``node`` at ``order`` times the shaft speed, of
    ``force`` (0-peak) at the shaft speed ``speed`` and growing with the square of the speed
    like the motor rotor's own unbalance: the x component of an unbalance of
    :attr:`mass_radius` turning at ``order`` × the shaft angle, applied along ``angle``.

    Parameters
    ----------
    node : int
        Shaft node, ≥ 0 (:func:`simulate_rotor` checks that it lies on the shaft).
    force : float
        Amplitude at the shaft speed ``speed``, N, 0-peak, finite and > 0.
    speed : float
        The shaft speed at which the amplitude is ``force``, rad/s, finite and > 0.
    order : float, optional
        Order of the force, × the shaft speed, finite and > 0; default 11.0 (the belt ratio:
        the thesis's motor turns 11.0 times faster than the rig, hence the 11× order in its
        measured spectra).
    angle : float, optional
        Direction of the belt, rad from +x towards +y, any finite value; default π/2
        (vertical).
    phase : float, optional
        Phase of the rotating force at t = 0, rad, any finite value; default 0.

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range.
    """

    node: int
    force: float
    speed: float
    order: float = 11.0
    angle: float = 0.5 * math.pi
    phase: float = 0.0

    def __post_init__(self):
        v.integer("node", self.node, 0, None)
        v.positive("force", self.force, "N")
        v.positive("speed", self.speed, "rad/s")
        v.positive("order", self.order)
        v.real("angle", self.angle, "rad")
        v.real("phase", self.phase, "rad")

    @property
    def mass_radius(self) -> float:
        """The equivalent unbalance me at ``order``, kg·m: force / (order·speed)²."""
        return self.force / (self.order * self.speed) ** 2


@dataclass(frozen=True)
class RotorSimulation:
    """Time record of a rotor simulated on its nonlinear ball bearings.

    Made by :func:`simulate_rotor`. Arrays have time as the last axis; n_b is the number of
    ball bearings, n the number of reduced coordinates. :meth:`displacement` gives the
    motion of any shaft node.

    Attributes
    ----------
    reduced : ReducedRotor
        The Craig–Bampton model simulated (its linear part).
    time : ndarray
        (n_t,) sample times, s, from 0.
    shaft_angle : ndarray
        (n_t,) shaft angle, rad.
    speed : ndarray
        (n_t,) shaft speed of the profile, rad/s.
    states : ndarray
        (n_s, n_t), n_s = 2n + 4 n_b + 1: the reduced coordinates q (n of them, m, or
        kg^½·m for the modal ones), their rates q̇, the housings' (x_h, y_h, ẋ_h, ẏ_h) per
        ball bearing (m, m/s; zero without a housing) and the shaft angle (rad).
    bearing_forces : ndarray
        (n_b, 2, n_t) the ball bearings' forces on the shaft in x, y, N.
    housing_acceleration : ndarray
        (n_b, 2, n_t) each housing's acceleration, m/s² (x horizontal, y vertical; zeros
        without housings).
    fs : float
        Sampling rate, Hz.
    elapsed : float
        Wall time of the integration, s.
    substeps : int
        RK4 substeps per sample.
    """

    reduced: ReducedRotor
    time: np.ndarray
    shaft_angle: np.ndarray
    speed: np.ndarray
    states: np.ndarray
    bearing_forces: np.ndarray
    housing_acceleration: np.ndarray
    fs: float
    elapsed: float
    substeps: int

    def displacement(self, node: int) -> np.ndarray:
        """Translations of one shaft node over time.

        Parameters
        ----------
        node : int
            Shaft node whose translation is a free DOF of the rotor.

        Returns
        -------
        ndarray
            (2, n_t) (u_x, u_y), m.

        Raises
        ------
        ValueError
            If that translation is not a free DOF (see :meth:`ReducedRotor.shape`).
        """
        n = self.reduced.K.shape[0]
        q = self.states[:n]
        return np.stack([self.reduced.shape(node, "x") @ q, self.reduced.shape(node, "y") @ q])

    def window(self, start: float, stop: float | None = None) -> RotorSimulation:
        """The part of the run between two times, as a simulation of its own.

        What an analyser records when it is started during a run (the samples keep their
        times; every array is cut along its last axis, time).

        Parameters
        ----------
        start : float
            First time kept, s, in [0, the run's last time].
        stop : float, optional
            Last time kept, s, in [start, the run's last time]; default the run's end.

        Returns
        -------
        RotorSimulation
            The samples with start ≤ t ≤ stop.

        Raises
        ------
        ValueError
            If a time is outside the run, or the window holds fewer than two samples.
        """
        end = float(self.time[-1])
        start = v.in_range("start", start, 0.0, end, "s")
        stop = end if stop is None else v.in_range("stop", stop, start, end, "s")
        keep = (self.time >= start) & (self.time <= stop)
        if np.count_nonzero(keep) < 2:
            raise ValueError(f"start={start:g} s, stop={stop:g} s: the window holds fewer than "
                             f"two samples at fs={self.fs:g} Hz")
        return replace(self, time=self.time[keep], shaft_angle=self.shaft_angle[keep],
                       speed=self.speed[keep], states=self.states[:, keep],
                       bearing_forces=self.bearing_forces[..., keep],
                       housing_acceleration=self.housing_acceleration[..., keep])


def simulate_rotor(
    rotor: Rotor,
    profile,
    duration: float | None = None,
    fs: float = 5000.0,
    *,
    unbalance=(),
    defects=None,
    contact_damping: float = 200.0,
    cutoff_hz: float = 1500.0,
    substeps: int | None = None,
    max_order: float | None = None,
    motor: MotorExcitation | None = None,
    progress=None,
) -> RotorSimulation:
    """Run-up (or constant-speed) simulation of a rotor on nonlinear ball bearings.

    The rotor's :class:`BallBearingSupport` bearings are simulated as Hertz contacts with
    clearance; each one's :class:`~rotorlab.rotor.Housing` (its ``housing``) is simulated
    with it, its mass on its springs. Other supports of the rotor (belt, linear bearings,
    joints) stay linear, and so does each ball bearing's tilt bushing. The rest of the rotor
    is reduced by :func:`craig_bampton`. The rotor starts at its static equilibrium (under
    gravity, the bearings nonlinear).

    Parameters
    ----------
    rotor : Rotor
        The rotor; at least one of its supports a :class:`BallBearingSupport`.
    profile : SpeedProfile or float
        The shaft speed: a :class:`SpeedProfile`, or a constant speed, rad/s, finite and ≥ 0.
    duration : float or None, optional
        Record length, s, > 0; None (default) takes the profile's length (its last
        breakpoint), and is refused with a constant speed.
    fs : float, optional
        Sampling rate, Hz, > 0; default 5000. duration × fs must give at least 2 samples and
        at most 2e9, and the record at most 2 GiB.
    unbalance : list or tuple, optional
        (node, mass × radius kg·m, phase rad) tuples or :class:`~rotorlab.rotor.Unbalance`
        (default none); each node in [0, n_nodes − 1], each mass × radius 0 or in
        [1e-21, 1e9] and at most 0.05 × the rotor's mass (50 mm of mass-centre offset of
        the whole rotor).
    defects : dict or None, optional
        {node: [Spall, ...]}, keyed by the node of a :class:`BallBearingSupport`, each list
        as :func:`simulate_bearing`'s ``defects``; None (default): none.
    contact_damping : float, optional
        Damping per loaded contact, N·s/m, 0 or in [1e-15, 1e15]; default 200.
    cutoff_hz : float, optional
        Highest fixed-interface mode of the reduction, Hz, > 0; default 1500.
    substeps : int or None, optional
        RK4 substeps per sample, in [1, 100000]; None (default) chooses them so that
        h × ω ≤ 0.3 for the stiffest reduced mode with the bearings linearised and for the
        contact damping rate.
    max_order : float or None, optional
        The highest order you will analyse, > 0: at the top speed it must stay below fs/2.
        None (default): not checked.
    motor : MotorExcitation or None, optional
        The belt-driven motor's order force (its node on the shaft, its order below fs/2 at
        the top speed), or None (default).
    progress : callable or None, optional
        Called with the fraction done, in (0, 1], about :data:`PROGRESS_STEPS` (40) times
        during the run (for a progress bar); None (default): not called.

    Returns
    -------
    RotorSimulation
        The record: reduced states, bearing forces and housing accelerations.

    Raises
    ------
    TypeError
        If ``rotor`` is not a :class:`Rotor`, ``unbalance`` not a list or tuple (or an entry
        not an unbalance), ``defects`` not a dict of lists of :class:`Spall`, ``motor`` not
        a :class:`MotorExcitation`, ``progress`` not callable, or an argument has the wrong
        type.
    ValueError
        If an argument lies outside its range; ``duration`` is None with a constant speed;
        ``max_order`` or the motor's order reaches fs/2 at the top speed; the rotor has no
        :class:`BallBearingSupport`; an unbalance is too large or off the shaft; the motor's
        node is off the shaft; ``defects`` names a node without a ball bearing; the record
        has fewer than 2 samples or exceeds the limits of samples, steps or memory; the
        reduction fails (:func:`craig_bampton`); or the integration diverges (a non-finite
        state: raise ``substeps``).
    """
    v.instance("rotor", rotor, Rotor)
    prof = profile if isinstance(profile, SpeedProfile) else constant(
        v.non_negative("profile", profile, "rad/s"))
    contact_damping = v.bounded("contact_damping", contact_damping, v.MAX_COEFFICIENT,
                                "N·s/m")
    if not isinstance(unbalance, list | tuple):
        raise TypeError(f"unbalance must be a list of (node, mass·radius, phase) tuples or "
                        f"Unbalance, got {type(unbalance).__name__} {unbalance!r:.80}")
    if defects is not None and not isinstance(defects, dict):
        raise TypeError(f"defects must be a dict keyed by bearing node, got "
                        f"{type(defects).__name__} {defects!r:.80}")
    if duration is None:
        if prof.times.size < 2:
            raise ValueError("duration is needed with a constant speed")
        duration = float(prof.times[-1])
    duration = v.positive("duration", duration, "s")
    fs = v.positive("fs", fs, "Hz")
    if max_order is not None:
        top = v.positive("max_order", max_order) * prof.max_speed / (2 * math.pi)
        if top >= fs / 2:
            raise ValueError(f"fs={fs:.6g} Hz is too low for max_order={max_order:g} at the top "
                             f"speed: order {max_order:g} reaches {top:.6g} Hz ≥ fs/2")
    ball = [s for s in rotor.supports if isinstance(s, BallBearingSupport)]
    if not ball:
        raise ValueError("the rotor has no BallBearingSupport: nothing nonlinear to simulate")
    items = [Unbalance.coerce(u) for u in unbalance]
    for i, u in enumerate(items):
        # more than 50 mm of mass-centre offset of the whole rotor is no unbalance any more
        if u.magnitude > 0.05 * rotor.mass:
            raise ValueError(f"unbalance[{i}] = {u.magnitude:.3g} kg·m would put the mass centre "
                             f"of the {rotor.mass:.3g} kg rotor more than 50 mm off its axis: is "
                             "the mass or the radius in the wrong unit?")
        if not 0 <= u.node < rotor.n_nodes:
            raise ValueError(f"unbalance[{i}].node={u.node}: the shaft has nodes 0 … "
                             f"{rotor.n_nodes - 1}")
    if progress is not None and not callable(progress):
        raise TypeError(f"progress must be a callable taking the fraction done, got "
                        f"{type(progress).__name__}")
    if motor is not None:
        if not isinstance(motor, MotorExcitation):
            raise TypeError(f"motor must be a MotorExcitation, got {type(motor).__name__}")
        if not 0 <= motor.node < rotor.n_nodes:
            raise ValueError(f"motor.node={motor.node}: the shaft has nodes 0 … "
                             f"{rotor.n_nodes - 1}")
        top = motor.order * prof.max_speed / (2 * math.pi)
        if top >= fs / 2:
            raise ValueError(f"fs={fs:.6g} Hz is too low for the motor's order {motor.order:g}: "
                             f"it reaches {top:.6g} Hz ≥ fs/2 at the top speed")
    defects = {node: v.items_of(f"defects[{node}]", d, Spall)
               for node, d in (defects or {}).items()}
    elsewhere = [node for node in defects if node not in {s.node for s in ball}]
    if elsewhere:  # a spall where no ball bearing sits would be silently left out
        raise ValueError(f"defects has node(s) {elsewhere!r:.80} without a BallBearingSupport: "
                         f"the ball bearings sit at nodes {[s.node for s in ball]}")
    n_samples = sample_count(duration, fs)
    if n_samples < 2:
        raise ValueError(f"duration={duration:.6g} s at fs={fs:.6g} Hz gives fewer than 2 "
                         "samples: raise fs or duration")
    # the ball contacts are simulated; each bearing's tilt bushing (a rotational spring the
    # contacts do not give) stays in the linear part
    linear = rotor.with_supports(
        [LinearBearing(s.node, 0.0, 0.0, tilt_stiffness=s.tilt_stiffness,
                       tilt_damping=s.tilt_damping, name=f"tilt bushing at node {s.node}")
         if isinstance(s, BallBearingSupport) else s for s in rotor.supports])
    nodes = tuple(s.node for s in ball)
    red = craig_bampton(linear, nodes, cutoff_hz)
    bearings = tuple(
        pack_bearing(s.bearing, contact_damping=contact_damping, slip=0.0, cage_angle=0.0,
                     # a housing's weight rests on its springs
                     housing=pack_housing(s.housing, (0.0, -s.housing.mass * GRAVITY)
                                          if s.housing is not None else (0.0, 0.0)))
        for s in ball)
    profiles = tuple(pack_profile(s.bearing, defects.get(s.node, ()), name=f"defects[{s.node}]")
                     for s in ball)
    if all(is_perfect(p) for p in profiles):
        profiles = None  # perfect races: the kernel compiles without the profile code
    minv = np.linalg.inv(red.M)
    matrices = pack_rotor(red, minv, len(ball))
    order_forces = pack_order_forces(red, minv, items, motor)
    s0 = _static_state(red, ball)
    v.allocation("duration", duration, n_samples * (s0.size + 4 * len(ball)))
    t_out = np.arange(n_samples) / fs
    n_sub = (_substeps(red, ball, fs, contact_damping) if substeps is None
             else v.integer("substeps", substeps, 1, MAX_SUBSTEPS))
    check_steps(n_sub, t_out.size, fs)
    # time is the last axis, as in the result
    states = np.empty((s0.size, t_out.size))
    forces = np.empty((len(ball), 2, t_out.size))
    hacc = np.empty((len(ball), 2, t_out.size))
    motion = pack_motion(prof)
    start = time.perf_counter()
    # with a progress callback the run goes in pieces, each starting from the state the last
    # one ended in (the same arithmetic: the results do not change)
    n_pieces = 1 if progress is None else int(min(PROGRESS_STEPS, max(1, t_out.size - 1)))
    # piece edges (sample indices); a single sample is one piece from 0 to 0
    edges = np.unique(np.linspace(0, t_out.size - 1, n_pieces + 1).round().astype(int))
    edges = edges if edges.size > 1 else np.array([0, 0])
    theta0 = float(s0[-1])  # the shaft angle at t = 0; every piece counts from it
    state = s0
    # the balls' profile offsets at the middle and the end of a step (scratch), or None for
    # perfect races: the kernel then compiles without the profile code
    most_balls = max(s.bearing.n_balls for s in ball)
    offsets = None if profiles is None else np.zeros((2, len(ball), most_balls))
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        kern.integrate_rotor(state, theta0, t_out, int(a), int(b), n_sub, matrices, bearings,
                             profiles, order_forces, motion, offsets, states, forces, hacc)
        state = np.ascontiguousarray(states[:, b])
        if progress is not None:
            progress(b / (t_out.size - 1) if t_out.size > 1 else 1.0)
    elapsed = time.perf_counter() - start
    if not (np.all(np.isfinite(states)) and np.all(np.isfinite(forces))):
        raise ValueError(f"the integration diverged (non-finite state or bearing force) with "
                         f"substeps={n_sub}: raise substeps")
    return RotorSimulation(red, t_out, states[-1].copy(), prof.speed(t_out), states, forces,
                           hacc, fs, elapsed, n_sub)


def _static_state(red, ball):
    """Static equilibrium under gravity with the nonlinear bearings and the housings on
    their springs: Newton on (q, housing displacements) with the contact Jacobians."""
    n = red.K.shape[0]
    nb = len(ball)
    housed = [b for b in range(nb) if ball[b].housing is not None]
    nh = 2 * len(housed)
    kh = np.zeros((nh, nh))
    wh = np.zeros(nh)
    for i, b in enumerate(housed):
        h = ball[b].housing
        kh[2 * i, 2 * i], kh[2 * i + 1, 2 * i + 1] = h.kxx, h.kyy
        wh[2 * i + 1] = -h.mass * GRAVITY
    # the reduced rotor and the housings' springs as one linear structure, the ball bearings
    # between them (the same Newton as rotorlab.linear.linearise_ball_bearings), started
    # from the bearings as stiff linear springs
    stiffness = np.zeros((n + nh, n + nh))
    stiffness[:n, :n] = red.K
    stiffness[n:, n:] = kh
    guess = red.K + np.diag(np.r_[np.full(2 * nb, 1e8), np.zeros(n - 2 * nb)])
    start = np.r_[np.linalg.solve(guess, red.gravity), np.zeros(nh)]
    links = []
    for b, sup in enumerate(ball):
        ground = [n + 2 * housed.index(b), n + 2 * housed.index(b) + 1] if b in housed else None
        links.append((sup.bearing, [2 * b, 2 * b + 1], ground))
    x, _ = solve_contact_statics(stiffness, np.r_[red.gravity, wh], links, start, rtol=1e-9)
    s0 = np.zeros(2 * n + 4 * nb + 1)
    s0[:n] = x[:n]
    for i, b in enumerate(housed):
        s0[2 * n + 4 * b : 2 * n + 4 * b + 2] = x[n + 2 * i : n + 2 * i + 2]
    return s0


def _substeps(red, ball, fs, contact_damping):
    """RK4 substeps: h·ω ≤ 0.3 for the stiffest reduced mode with the bearings linearised
    (their tangent stiffness at the static load) and for the contact damping rate."""
    k = red.K.copy()
    for b, s in enumerate(ball):
        k[2 * b : 2 * b + 2, 2 * b : 2 * b + 2] += (s.stiffness if s.load is not None
                                                     else 1e8 * np.eye(2))
    w2 = sla.eigh(0.5 * (k + k.T), red.M, eigvals_only=True)
    rate = math.sqrt(max(w2.max(), 0.0))
    m_min = float(np.min(np.diag(red.M)[: 2 * len(ball)]))
    damping = 0.5 * max(s.bearing.n_balls for s in ball) * contact_damping / m_min
    need = max(rate, damping) / (0.3 * fs)
    return max(1, math.ceil(need)) if need <= MAX_SUBSTEPS else MAX_SUBSTEPS + 1
