"""Supports of the rotor: linear bearings (with an optional tilting "bushing"), ball bearings
(linearised from the bearing model, rotorlab.bearing), exact joint constraints and belts.

A bearing of either kind may sit in a :class:`Housing` (a mass on its own springs to
ground): ``LinearBearing(..., housing=Housing(...))``, ``BallBearingSupport(...,
housing=...)``. That one object is what every analysis reads: the assembly of the linear
model (two more DOFs), the static solution with the ball bearings' nonlinear contacts
(:func:`rotorlab.linear.linearise_ball_bearings`) and the time simulation
(:func:`rotorlab.sim.simulate_rotor`, :func:`rotorlab.sim.simulate_bearing`).

Every support that adds stiffness implements ``_stamp(asm)`` on the assembler of
:mod:`rotorlab.rotor.model`, returning the global DOFs of its housing (or None).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from ..bearing.geometry import BallBearing
from ..bearing.stiffness import bearing_stiffness

JOINTS = ("cylindrical", "spherical")


@dataclass(frozen=True)
class Housing:
    """A bearing housing (pedestal): a mass on its own springs to ground.

    It carries the outer ring of the bearing that names it as its ``housing`` and adds two
    DOFs to the rotor (the housing's u_x, u_y); its weight rests on its springs.
    :meth:`with_damping_ratio` gives damping as a fraction of critical.

    Parameters
    ----------
    mass : float
        Mass, kg, in [1e-21, 1e9].
    kxx : float
        Stiffness to ground in x, N/m, in [1e-15, 1e15] (> 0).
    kyy : float or None
        Stiffness to ground in y, N/m, in [1e-15, 1e15]; None (default) takes ``kxx``.
    cxx : float
        Damping to ground in x, N·s/m, 0 or in [1e-15, 1e15]; default 0.
    cyy : float or None
        Damping to ground in y, N·s/m, 0 or in [1e-15, 1e15]; None (default) takes ``cxx``.
    name : str
        Label (default ""); the DOFs are labelled with it.

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range.
    """

    mass: float
    kxx: float
    kyy: float | None = None
    cxx: float = 0.0
    cyy: float | None = None
    name: str = ""

    def __post_init__(self):
        v.bounded("mass", self.mass, v.MAX_MASS, "kg", kind="positive")
        top = v.MAX_COEFFICIENT
        v.bounded("kxx", self.kxx, top, "N/m", kind="positive")
        if self.kyy is None:
            object.__setattr__(self, "kyy", float(self.kxx))
        v.bounded("kyy", self.kyy, top, "N/m", kind="positive")
        v.bounded("cxx", self.cxx, top, "N·s/m")
        if self.cyy is None:
            object.__setattr__(self, "cyy", float(self.cxx))
        v.bounded("cyy", self.cyy, top, "N·s/m")
        if not isinstance(self.name, str):
            raise TypeError(f"name must be a string, got {type(self.name).__name__}")

    @classmethod
    def with_damping_ratio(cls, mass: float, kxx: float, kyy: float | None = None,
                           ratio: float = 0.02, name: str = "") -> Housing:
        """A housing whose damping in each direction is a fraction of critical.

        c = 2 ζ √(k m) for its mass on that spring.

        Parameters
        ----------
        mass : float
            Mass, kg, > 0 (and within the range of :class:`Housing`).
        kxx : float
            Stiffness in x, N/m, > 0.
        kyy : float, optional
            Stiffness in y, N/m, > 0; default ``kxx``.
        ratio : float, optional
            Damping ratio ζ, dimensionless, in [0, 1]; default 0.02.
        name : str, optional
            Label (default "").

        Returns
        -------
        Housing
            The housing with cxx, cyy set.

        Raises
        ------
        TypeError, ValueError
            If an argument has the wrong type or lies outside its range.
        """
        ratio = v.in_range("ratio", v.non_negative("ratio", ratio), 0.0, 1.0)
        kyy = kxx if kyy is None else kyy
        mass = v.positive("mass", mass, "kg")
        kx, ky = v.positive("kxx", kxx, "N/m"), v.positive("kyy", kyy, "N/m")
        return cls(mass, kx, ky, 2 * ratio * math.sqrt(kx * mass),
                   2 * ratio * math.sqrt(ky * mass), name)

    @property
    def stiffness(self) -> np.ndarray:
        """2×2 stiffness to ground, N/m."""
        return np.diag([self.kxx, self.kyy])

    @property
    def damping(self) -> np.ndarray:
        """2×2 damping to ground, N·s/m."""
        return np.diag([self.cxx, self.cyy])

    def _stamp(self, asm, label: str) -> np.ndarray:
        """Add the housing's two DOFs, mass and springs to ground; their global indices."""
        h = asm.add_dofs(2, f"housing {self.name or label}")
        asm.mass(h, self.mass * np.eye(2))
        asm.spring(h, None, self.stiffness, self.damping)
        return h


def _check_housing(housing) -> None:
    if housing is not None and not isinstance(housing, Housing):
        raise TypeError(f"housing must be a rotorlab.Housing or None, got "
                        f"{type(housing).__name__} {housing!r:.80}")


@dataclass(frozen=True)
class LinearBearing:
    """Linear bearing at a shaft node with stiffness and damping coefficients.

    Force on the shaft f = −[k] u − [c] u̇ on (u_x, u_y). ``tilt_stiffness`` and
    ``tilt_damping`` act on both rotations φ_x, φ_y: the "bushing" with which the thesis lets
    a deep-groove bearing tilt a little. With a ``housing`` the bearing links the shaft to the
    housing instead of to ground (the tilt bushing stays grounded).

    Parameters
    ----------
    node : int
        Shaft node, ≥ 0 (the :class:`~rotorlab.rotor.model.Rotor` checks that it exists).
    kxx : float
        Direct stiffness in x, N/m, 0 or in [1e-15, 1e15].
    kyy : float or None
        Direct stiffness in y, N/m, 0 or in [1e-15, 1e15]; None (default) takes ``kxx``.
    kxy, kyx : float
        Cross-coupled stiffnesses, N/m, signed, at most 1e15 in magnitude; default 0.
    cxx : float
        Direct damping in x, N·s/m, 0 or in [1e-15, 1e15]; default 0.
    cyy : float or None
        Direct damping in y, N·s/m, 0 or in [1e-15, 1e15]; None (default) takes ``cxx``.
    cxy, cyx : float
        Cross-coupled damping, N·s/m, signed, at most 1e15 in magnitude; default 0.
    tilt_stiffness : float
        Tilt stiffness on φ_x and φ_y, N·m/rad, 0 or in [1e-15, 1e15]; default 0.
    tilt_damping : float
        Tilt damping on φ_x and φ_y, N·m·s/rad, 0 or in [1e-15, 1e15]; default 0.
    name : str
        Label (default "").
    housing : Housing or None
        The housing the bearing sits in (default None: to ground).

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range.
    """

    node: int
    kxx: float
    kyy: float | None = None
    kxy: float = 0.0
    kyx: float = 0.0
    cxx: float = 0.0
    cyy: float | None = None
    cxy: float = 0.0
    cyx: float = 0.0
    tilt_stiffness: float = 0.0
    tilt_damping: float = 0.0
    name: str = ""
    housing: Housing | None = None

    def __post_init__(self):
        v.integer("node", self.node, 0, None)
        _check_housing(self.housing)
        top = v.MAX_COEFFICIENT
        v.bounded("kxx", self.kxx, top, "N/m")
        if self.kyy is None:
            object.__setattr__(self, "kyy", float(self.kxx))
        v.bounded("kyy", self.kyy, top, "N/m")
        v.bounded("kxy", self.kxy, top, "N/m", kind="real")
        v.bounded("kyx", self.kyx, top, "N/m", kind="real")
        v.bounded("cxx", self.cxx, top, "N·s/m")
        if self.cyy is None:
            object.__setattr__(self, "cyy", float(self.cxx))
        v.bounded("cyy", self.cyy, top, "N·s/m")
        v.bounded("cxy", self.cxy, top, "N·s/m", kind="real")
        v.bounded("cyx", self.cyx, top, "N·s/m", kind="real")
        v.bounded("tilt_stiffness", self.tilt_stiffness, top, "N·m/rad")
        v.bounded("tilt_damping", self.tilt_damping, top, "N·m·s/rad")

    @property
    def stiffness(self) -> np.ndarray:
        """2×2 translational stiffness [[kxx, kxy], [kyx, kyy]], N/m."""
        return np.array([[self.kxx, self.kxy], [self.kyx, self.kyy]], dtype=float)

    @property
    def damping(self) -> np.ndarray:
        """2×2 translational damping [[cxx, cxy], [cyx, cyy]], N·s/m."""
        return np.array([[self.cxx, self.cxy], [self.cyx, self.cyy]], dtype=float)

    def _stamp(self, asm):
        """Add this bearing between the shaft node and the ground or its housing; returns
        the housing's two global DOF indices (None without a housing)."""
        shaft = asm.node_dofs(self.node)
        housing = None if self.housing is None else self.housing._stamp(asm, str(self.node))
        asm.spring(shaft[:2], housing, self.stiffness, self.damping)
        if self.tilt_stiffness or self.tilt_damping:
            eye = np.eye(2)
            asm.spring(shaft[2:], None, self.tilt_stiffness * eye, self.tilt_damping * eye)
        return housing


@dataclass(frozen=True)
class Joint:
    """An ideal joint at a shaft node, imposed as an exact constraint (the DOFs are removed).

    Parameters
    ----------
    kind : {"cylindrical", "spherical"}
        "cylindrical" fixes translations and tilts, "spherical" fixes translations and leaves
        the tilts free.
    node : int
        Shaft node, ≥ 0 (default 0).
    name : str
        Label (default "").

    Raises
    ------
    TypeError, ValueError
        If ``kind`` is unknown or ``node`` is not an integer ≥ 0.
    """

    kind: str
    node: int = 0
    name: str = ""

    def __post_init__(self):
        v.choice("kind", self.kind, JOINTS)
        v.integer("node", self.node, 0, None)

    def fixed_local_dofs(self) -> tuple[int, ...]:
        """Which of the node's DOFs are fixed.

        Returns
        -------
        tuple of int
            Indices into the node's (u_x, u_y, φ_x, φ_y): (0, 1, 2, 3) for "cylindrical",
            (0, 1) for "spherical".
        """
        return (0, 1, 2, 3) if self.kind == "cylindrical" else (0, 1)


@dataclass(frozen=True)
class Belt:
    """A belt: a spring and damper along one direction and the constant pull of its tension.

    The pull acts on the shaft towards the driving pulley, which lies along
    −(cos angle, sin angle): with the default vertical belt, below the shaft.

    Parameters
    ----------
    node : int
        Shaft node, ≥ 0.
    stiffness : float
        Belt stiffness along ``angle``, N/m, 0 or in [1e-15, 1e15].
    angle : float
        Direction of the belt, rad from +x (π/2 = vertical, the default); any finite value.
    damping : float
        Damping along ``angle``, N·s/m, 0 or in [1e-15, 1e15]; default 0.
    name : str
        Label (default "").
    pull : float
        Constant pull of the belt's tension on the shaft, N, 0 or in [1e-15, 1e15]; default 0.

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range.
    """

    node: int
    stiffness: float
    angle: float = math.pi / 2
    damping: float = 0.0
    name: str = ""
    pull: float = 0.0

    def __post_init__(self):
        v.integer("node", self.node, 0, None)
        v.bounded("stiffness", self.stiffness, v.MAX_COEFFICIENT, "N/m")
        v.real("angle", self.angle, "rad")
        v.bounded("damping", self.damping, v.MAX_COEFFICIENT, "N·s/m")
        v.bounded("pull", self.pull, v.MAX_COEFFICIENT, "N")

    @property
    def static_force(self) -> np.ndarray:
        """The pull as a force (F_x, F_y) on the shaft, N."""
        return -self.pull * np.array([math.cos(self.angle), math.sin(self.angle)])

    def _stamp(self, asm):
        n = np.array([math.cos(self.angle), math.sin(self.angle)])
        nn = np.outer(n, n)
        asm.spring(asm.node_dofs(self.node)[:2], None, self.stiffness * nn, self.damping * nn)


@dataclass(frozen=True)
class BallBearingSupport:
    """A ball bearing at a shaft node, linearised about its static operating point.

    The radial stiffness is the cage-averaged tangent stiffness of ``bearing``
    (:mod:`rotorlab.bearing`) under ``load``. Leave ``load`` None and call
    :func:`rotorlab.linear.linearise_ball_bearings` to take the loads from the rotor's static
    solution (gravity, belt pull), iterated to consistency.

    Parameters
    ----------
    node : int
        Shaft node, ≥ 0.
    bearing : BallBearing
        The bearing.
    load : (float, float) or None
        (F_x, F_y), N, finite: the load the shaft puts on the bearing (−y for weight); stored
        as a tuple of floats. Default None (not yet known).
    tilt_stiffness : float
        N·m/rad, 0 or in [1e-15, 1e15]: the thesis's "bushing" that lets a deep-groove bearing
        tilt a little; default 0.
    damping : float
        N·s/m, 0 or in [1e-15, 1e15], in both directions; default 0.
    tilt_damping : float
        N·m·s/rad, 0 or in [1e-15, 1e15], on both tilts; default 0.
    name : str
        Label (default "").
    housing : Housing or None
        The :class:`Housing` its outer ring sits in (None, the default: the outer ring is
        fixed to ground).

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range.
    """

    node: int
    bearing: BallBearing
    load: tuple | None = None
    tilt_stiffness: float = 0.0
    damping: float = 0.0
    tilt_damping: float = 0.0
    name: str = ""
    housing: Housing | None = None

    def __post_init__(self):
        v.integer("node", self.node, 0, None)
        _check_housing(self.housing)
        if not isinstance(self.bearing, BallBearing):
            raise TypeError(f"bearing must be a BallBearing, got {type(self.bearing).__name__}")
        if self.load is not None:
            load = tuple(float(x) for x in v.vector("load", self.load, 2, "N"))
            object.__setattr__(self, "load", load)
        v.bounded("tilt_stiffness", self.tilt_stiffness, v.MAX_COEFFICIENT, "N·m/rad")
        v.bounded("damping", self.damping, v.MAX_COEFFICIENT, "N·s/m")
        v.bounded("tilt_damping", self.tilt_damping, v.MAX_COEFFICIENT, "N·m·s/rad")

    @property
    def stiffness(self) -> np.ndarray:
        """2×2 cage-averaged tangent stiffness at ``load``, N/m.

        Averaged over 8 cage angles; zero for an unloaded bearing with clearance (its journal
        floats). Raises ValueError when ``load`` is None, and when no ball touches at a zero load
        without clearance (see :func:`~rotorlab.bearing.stiffness.bearing_stiffness`).
        """
        if self.load is None:
            raise ValueError(
                f"BallBearingSupport at node {self.node} has no operating load: pass "
                "load=(F_x, F_y) or use rotorlab.linear.linearise_ball_bearings(rotor)"
            )
        fx, fy = self.load
        magnitude = math.hypot(fx, fy)
        if magnitude == 0.0 and self.bearing.clearance > 0.0:
            # the journal floats in the clearance: no ball touches, no stiffness (the tangent
            # stiffness falls to zero as F^(1/3) when the load goes to zero)
            return np.zeros((2, 2))
        angle = math.atan2(fy, fx) if magnitude > 0 else -0.5 * math.pi
        return bearing_stiffness(self.bearing, magnitude, load_angle=angle,
                                 cage_averaged=True, n_angles=8).radial

    def as_linear(self) -> LinearBearing:
        """The equivalent LinearBearing at this operating point.

        Returns
        -------
        LinearBearing
            :attr:`stiffness` (N/m), ``damping`` in both directions (N·s/m), the tilt bushing
            and the housing of this support.

        Raises
        ------
        ValueError
            If ``load`` is None, or the bearing has no stiffness at it (see :attr:`stiffness`).
        """
        k = self.stiffness
        return LinearBearing(self.node, k[0, 0], k[1, 1], k[0, 1], k[1, 0], self.damping,
                             self.damping, tilt_stiffness=self.tilt_stiffness,
                             tilt_damping=self.tilt_damping, name=self.name,
                             housing=self.housing)

    def _stamp(self, asm):
        return self.as_linear()._stamp(asm)
