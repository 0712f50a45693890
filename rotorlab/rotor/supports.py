"""Supports of the rotor: linear bearings (with an optional tilting "bushing"), exact joint
constraints, housings (a mass on its own springs, linked to the shaft by a bearing) and belts.

Every support that adds stiffness implements ``_stamp(asm)`` on the assembler of
:mod:`rotorlab.rotor.model`; the ball-bearing support (linearised from the bearing model,
rotorlab.bearing) plugs into the same slot.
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
class LinearBearing:
    """Linear bearing at shaft node ``node`` with stiffness (N/m) and damping (N·s/m)
    coefficients: force on the shaft f = −[k] u − [c] u̇ on (u_x, u_y). ``tilt_stiffness``
    (N·m/rad) and ``tilt_damping`` (N·m·s/rad) act on both rotations φ_x, φ_y: the "bushing"
    with which the thesis lets a deep-groove bearing tilt a little."""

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

    def __post_init__(self):
        v.integer("node", self.node, 0, None)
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
        """2×2 translational stiffness [[kxx, kxy], [kyx, kyy]] in N/m."""
        return np.array([[self.kxx, self.kxy], [self.kyx, self.kyy]], dtype=float)

    @property
    def damping(self) -> np.ndarray:
        """2×2 translational damping in N·s/m."""
        return np.array([[self.cxx, self.cxy], [self.cyx, self.cyy]], dtype=float)

    def _stamp(self, asm, ground=None):
        """Add this bearing between the shaft node and ``ground`` (None: the fixed ground;
        else the two global DOF indices of a housing)."""
        shaft = asm.node_dofs(self.node)
        trans = shaft[:2]
        asm.spring(trans, ground, self.stiffness, self.damping)
        if self.tilt_stiffness or self.tilt_damping:
            eye = np.eye(2)
            asm.spring(shaft[2:], None, self.tilt_stiffness * eye, self.tilt_damping * eye)


@dataclass(frozen=True)
class Joint:
    """An ideal joint at ``node``, imposed as an exact constraint (the DOFs are removed):
    "cylindrical" fixes translations and tilts, "spherical" fixes translations and leaves
    the tilts free."""

    kind: str
    node: int = 0
    name: str = ""

    def __post_init__(self):
        v.choice("kind", self.kind, JOINTS)
        v.integer("node", self.node, 0, None)

    def fixed_local_dofs(self) -> tuple[int, ...]:
        """Which of the node's (u_x, u_y, φ_x, φ_y) are fixed."""
        return (0, 1, 2, 3) if self.kind == "cylindrical" else (0, 1)


@dataclass(frozen=True)
class Housing:
    """A bearing housing: ``mass`` (kg) on its own stiffness and damping to ground
    (``kxx``, ``kyy`` in N/m; ``cxx``, ``cyy`` in N·s/m), carrying the shaft through
    ``bearing``. Adds two DOFs (housing u_x, u_y)."""

    bearing: LinearBearing
    mass: float
    kxx: float
    kyy: float
    cxx: float = 0.0
    cyy: float = 0.0
    name: str = ""

    def __post_init__(self):
        if not isinstance(self.bearing, LinearBearing):
            raise TypeError("bearing must be a LinearBearing (the link between shaft and housing)")
        v.bounded("mass", self.mass, v.MAX_MASS, "kg", kind="positive")
        for name, unit in (("kxx", "N/m"), ("kyy", "N/m"), ("cxx", "N·s/m"), ("cyy", "N·s/m")):
            v.bounded(name, getattr(self, name), v.MAX_COEFFICIENT, unit)

    @property
    def node(self) -> int:
        return self.bearing.node

    def _stamp(self, asm):
        h = asm.add_dofs(2, f"housing {self.name or self.node}")
        asm.mass(h, self.mass * np.eye(2))
        self.bearing._stamp(asm, ground=h)
        asm.spring(h, None, np.diag([self.kxx, self.kyy]), np.diag([self.cxx, self.cyy]))
        return h


@dataclass(frozen=True)
class Belt:
    """A belt modelled as a spring of ``stiffness`` (N/m) and ``damping`` (N·s/m) acting at
    shaft ``node`` along the direction ``angle`` (rad from +x; π/2 = vertical), and the
    constant ``pull`` (N) of its tension on the shaft, towards the driving pulley, which
    lies along −(cos angle, sin angle): with the default vertical belt, below the shaft."""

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
    """A ball bearing at shaft ``node``, linearised about its static operating point: the
    radial stiffness is the cage-averaged tangent stiffness of ``bearing`` (rotorlab.bearing)
    under ``load`` = (F_x, F_y) N, the load the shaft puts on the bearing (−y for weight).

    ``tilt_stiffness`` (N·m/rad) is the thesis's "bushing" that lets a deep-groove bearing
    tilt a little; ``damping``/``tilt_damping`` act in both directions. Leave ``load`` None
    and call :func:`rotorlab.linear.linearise_ball_bearings` to take the loads from the
    rotor's static solution (gravity, belt pull), iterated to consistency."""

    node: int
    bearing: BallBearing
    load: tuple | None = None
    tilt_stiffness: float = 0.0
    damping: float = 0.0
    tilt_damping: float = 0.0
    name: str = ""

    def __post_init__(self):
        v.integer("node", self.node, 0, None)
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
        """2×2 cage-averaged tangent stiffness at ``load``, N/m (zero for an unloaded bearing
    with clearance: its journal floats)."""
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
        """The equivalent LinearBearing at this operating point."""
        k = self.stiffness
        return LinearBearing(self.node, k[0, 0], k[1, 1], k[0, 1], k[1, 0], self.damping,
                             self.damping, tilt_stiffness=self.tilt_stiffness,
                             tilt_damping=self.tilt_damping, name=self.name)

    def _stamp(self, asm):
        self.as_linear()._stamp(asm)
