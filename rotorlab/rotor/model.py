"""The rotor model: shaft sections meshed into beam elements, rigid bodies, supports, and the
assembled matrices M, K, C, G (conventions in :mod:`rotorlab.rotor.elements`)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .. import _validate as v
from .components import Disc, PointMass
from .elements import NODE_DOFS, ShaftSection, element_matrices, gravity_load
from .supports import BallBearingSupport, Belt, Joint, LinearBearing

GRAVITY = 9.80665  # m/s², standard gravity
_SUPPORT_TYPES = (LinearBearing, Joint, Belt, BallBearingSupport)


class _Assembler:
    """Accumulates global matrices; supports stamp themselves into it."""

    def __init__(self, n_nodes: int):
        self.labels = [f"{d}[{n}]" for n in range(n_nodes) for d in NODE_DOFS]
        self._blocks = []  # (rows, cols, M, K, C, G) to add after all DOFs exist

    @property
    def n(self) -> int:
        return len(self.labels)

    @staticmethod
    def node_dofs(node: int) -> np.ndarray:
        return 4 * node + np.arange(4)

    def add_dofs(self, count: int, name: str) -> np.ndarray:
        start = self.n
        self.labels += [f"{name} {d}" for d in ("u_x", "u_y")[:count]]
        return np.arange(start, start + count)

    def add(self, dofs, M=None, K=None, C=None, G=None):
        self._blocks.append((np.asarray(dofs), M, K, C, G))

    def mass(self, dofs, M):
        self.add(dofs, M=M)

    def spring(self, dofs, other, k, c):
        """A 2×2 (or n×n) spring/damper between ``dofs`` and ``other`` (None: ground)."""
        dofs = np.asarray(dofs)
        if other is None:
            self.add(dofs, K=k, C=c)
            return
        both = np.concatenate([dofs, np.asarray(other)])
        kk = np.block([[k, -k], [-k, k]])
        cc = np.block([[c, -c], [-c, c]])
        self.add(both, K=kk, C=cc)

    def build(self):
        n = self.n
        out = {name: np.zeros((n, n)) for name in ("M", "K", "C", "G")}
        for dofs, *mats in self._blocks:
            idx = np.ix_(dofs, dofs)
            for name, mat in zip(("M", "K", "C", "G"), mats, strict=True):
                if mat is not None:
                    out[name][idx] += mat
        return out


@dataclass(frozen=True)
class AssembledRotor:
    """Global matrices of a rotor on all DOFs (constrained ones included) and the free DOFs.

    Made by :attr:`Rotor.assembled`. n DOFs: four per shaft node (u_x, u_y, φ_x, φ_y; see
    :mod:`rotorlab.rotor.elements`), then two per housing.

    Attributes
    ----------
    M : ndarray
        (n, n) mass matrix (kg, kg·m, kg·m²).
    K : ndarray
        (n, n) stiffness matrix (N/m, N/rad, N·m/rad).
    C : ndarray
        (n, n) damping matrix of the supports (N·s/m, N·m·s/rad).
    G : ndarray
        (n, n) gyroscopic matrix, skew-symmetric, multiplied by Ω q̇ (kg·m²).
    gravity : ndarray
        (n,) the weight load in −y, N and N·m (housings' weights included).
    free : ndarray of int
        Indices of the DOFs not removed by a :class:`~rotorlab.rotor.supports.Joint`.
    labels : tuple of str
        Name of every DOF, e.g. "u_y[3]" or "housing 2 u_x".
    housing_dofs : dict
        {index of the support in ``Rotor.supports``: its housing's two global DOF indices}.
    static_load : ndarray
        (n,) the weight plus the supports' constant forces (a belt's pull), N and N·m.
    """

    M: np.ndarray
    K: np.ndarray
    C: np.ndarray
    G: np.ndarray
    gravity: np.ndarray
    free: np.ndarray
    labels: tuple[str, ...]
    housing_dofs: dict
    static_load: np.ndarray

    def reduced(self):
        """The matrices restricted to the free DOFs.

        Computed once; do not modify them.

        Returns
        -------
        M, K, C, G : ndarray
            (n_free, n_free) each, units as the full matrices.
        """
        return self._reduced

    @cached_property
    def _reduced(self):
        ix = np.ix_(self.free, self.free)
        return self.M[ix], self.K[ix], self.C[ix], self.G[ix]


@dataclass(frozen=True)
class Rotor:
    """A rotor: shaft sections, rigid bodies at nodes and supports.

    Nodes are numbered 0 … n_elements from the left; :meth:`node_at` finds the node at a
    position. A rotor with too few supports is valid: its rigid-body modes are reported.
    Shear deformation uses Cowper's shear coefficient
    (:func:`rotorlab.rotor.elements.shear_coefficient`).

    Parameters
    ----------
    shaft : ShaftSection or sequence of ShaftSection
        Sections from left to right (z = 0 at the left end), at least one; stored as a tuple.
    discs : sequence of Disc
        Discs at nodes (default none).
    supports : sequence
        :class:`~rotorlab.rotor.supports.LinearBearing`,
        :class:`~rotorlab.rotor.supports.BallBearingSupport` (either possibly in a
        :class:`~rotorlab.rotor.supports.Housing`), :class:`~rotorlab.rotor.supports.Joint`
        (one per node), :class:`~rotorlab.rotor.supports.Belt` (default none).
    point_masses : sequence of PointMass
        Point masses at nodes (default none).
    shear : bool
        False gives Euler–Bernoulli elements (Rayleigh beams while ``rotary_inertia`` stays
        True); default True.
    gyroscopic : bool
        False drops G (default True).
    rotary_inertia : bool
        Include the rotary inertia of the shaft elements (default True).
    name : str
        Label (default "").

    Raises
    ------
    TypeError
        If an item is not of its kind, a flag not a bool or ``name`` not a string.
    ValueError
        If ``shaft`` is empty, an item sits at a node the shaft does not have, two joints
        share a node, or the mesh's dense matrices would exceed the allocation limit (2 GiB).
    """

    shaft: tuple
    discs: tuple = ()
    supports: tuple = ()
    point_masses: tuple = ()
    shear: bool = True
    gyroscopic: bool = True
    rotary_inertia: bool = True
    name: str = ""

    def __post_init__(self):
        for attr in ("shaft", "discs", "supports", "point_masses"):
            value = getattr(self, attr)
            if not isinstance(value, list | tuple):
                value = (value,)
            object.__setattr__(self, attr, tuple(value))
        if not self.shaft:
            raise ValueError("shaft must contain at least one ShaftSection")
        for attr in ("shear", "gyroscopic", "rotary_inertia"):
            v.flag(attr, getattr(self, attr))
        if not isinstance(self.name, str):
            raise TypeError(f"name must be a string, got {type(self.name).__name__}")
        for i, s in enumerate(self.shaft):
            if not isinstance(s, ShaftSection):
                raise TypeError(f"shaft[{i}] must be a ShaftSection, got {type(s).__name__}")
        n_nodes = self.n_nodes
        # the dense matrices of the assembly (M, K, C, G and their working copies): refuse a
        # mesh they would not fit in before allocating them
        v.allocation("n_elements", self.n_elements, 8 * (4 * n_nodes + 2 * len(self.supports)) ** 2)
        for i, d in enumerate(self.discs):
            if not isinstance(d, Disc):
                raise TypeError(f"discs[{i}] must be a Disc, got {type(d).__name__}")
            self._check_node(f"discs[{i}].node", d.node, n_nodes)
        for i, p in enumerate(self.point_masses):
            if not isinstance(p, PointMass):
                raise TypeError(f"point_masses[{i}] must be a PointMass, got {type(p).__name__}")
            self._check_node(f"point_masses[{i}].node", p.node, n_nodes)
        constrained: dict[int, int] = {}
        for i, s in enumerate(self.supports):
            if not (isinstance(s, _SUPPORT_TYPES) or hasattr(s, "_stamp")):
                raise TypeError(f"supports[{i}] is a {type(s).__name__}, not a support")
            self._check_node(f"supports[{i}].node", s.node, n_nodes)
            if isinstance(s, Joint):
                if s.node in constrained:
                    raise ValueError(
                        f"supports[{i}]: node {s.node} is already constrained by "
                        f"supports[{constrained[s.node]}]; one joint per node"
                    )
                constrained[s.node] = i

    @staticmethod
    def _check_node(name, node, n_nodes):
        if not 0 <= node < n_nodes:
            raise ValueError(f"{name}={node}: the shaft has nodes 0 … {n_nodes - 1}")

    # --- mesh ----------------------------------------------------------------------------
    @property
    def n_elements(self) -> int:
        """Number of shaft elements, the sum over the sections."""
        return sum(s.n_elements for s in self.shaft)

    @property
    def n_nodes(self) -> int:
        """Number of shaft nodes, n_elements + 1."""
        return self.n_elements + 1

    @property
    def elements(self) -> list[tuple[float, ShaftSection]]:
        """(length in m, section) of every element, left to right."""
        return [(s.length / s.n_elements, s) for s in self.shaft for _ in range(s.n_elements)]

    @property
    def node_positions(self) -> np.ndarray:
        """Axial position z of every node, m."""
        return np.concatenate([[0.0], np.cumsum([length for length, _ in self.elements])])

    @property
    def length(self) -> float:
        """Shaft length, m (the position of the last node)."""
        return float(self.node_positions[-1])

    def node_at(self, z: float, tol: float = 1e-9) -> int:
        """The node at an axial position.

        Parameters
        ----------
        z : float
            Axial position, m (any finite value).
        tol : float, optional
            Largest distance between ``z`` and the node, m, ≥ 0; default 1e-9.

        Returns
        -------
        int
            Index of the nearest node.

        Raises
        ------
        ValueError
            If no node lies within ``tol`` of ``z`` (refine the shaft sections so that a node
            falls on it), or ``z``/``tol`` is invalid.
        """
        z = v.real("z", z, "m")
        tol = v.non_negative("tol", tol, "m")
        pos = self.node_positions
        i = int(np.argmin(np.abs(pos - z)))
        if abs(pos[i] - z) > tol:
            raise ValueError(
                f"z={z:.6g} m: no node there (nearest node {i} at {pos[i]:.6g} m); refine the "
                "shaft sections so that a node falls on it"
            )
        return i

    @property
    def mass(self) -> float:
        """Total rotating mass (shaft, discs, point masses), kg."""
        return (sum(s.mass for s in self.shaft) + sum(d.mass for d in self.discs)
                + sum(p.mass for p in self.point_masses))

    # --- assembly ------------------------------------------------------------------------
    @cached_property
    def assembled(self) -> AssembledRotor:
        """Global matrices (built once per rotor), as an :class:`AssembledRotor`."""
        asm = _Assembler(self.n_nodes)
        n_shaft = 4 * self.n_nodes
        shaft = {name: np.zeros((n_shaft, n_shaft)) for name in ("M", "K", "G")}
        f_nodes = np.zeros(n_shaft)
        e = 0
        for section in self.shaft:
            # all elements of a section are equal: form their matrices once
            length = section.length / section.n_elements
            M, K, G = element_matrices(length, section, self.shear, self.rotary_inertia)
            f = gravity_load(length, section, GRAVITY)
            for _ in range(section.n_elements):
                block = slice(4 * e, 4 * e + 8)  # an element's DOFs are contiguous
                shaft["M"][block, block] += M
                shaft["K"][block, block] += K
                shaft["G"][block, block] += G
                f_nodes[block] += f
                e += 1
        asm.add(np.arange(n_shaft), M=shaft["M"], K=shaft["K"],
                G=shaft["G"] if self.gyroscopic else None)
        for d in self.discs:
            dofs = asm.node_dofs(d.node)
            m = np.diag([d.mass, d.mass, d.diametral_inertia, d.diametral_inertia])
            g = np.zeros((4, 4))
            g[2, 3], g[3, 2] = d.polar_inertia, -d.polar_inertia
            asm.add(dofs, M=m, G=g if self.gyroscopic else None)
            f_nodes[dofs[1]] -= d.mass * GRAVITY
        for p in self.point_masses:
            dofs = asm.node_dofs(p.node)[:2]
            asm.add(dofs, M=p.mass * np.eye(2))
            f_nodes[dofs[1]] -= p.mass * GRAVITY
        fixed = []
        housing_dofs = {}
        for i, s in enumerate(self.supports):
            if isinstance(s, Joint):
                fixed += list(4 * s.node + np.array(s.fixed_local_dofs()))
                continue
            dofs = s._stamp(asm)
            if dofs is not None:  # the bearing sits in a housing: its two DOFs
                housing_dofs[i] = dofs
        mats = asm.build()
        gravity = np.zeros(asm.n)
        gravity[: f_nodes.size] = f_nodes
        for i, dofs in housing_dofs.items():  # a housing's weight rests on its springs
            gravity[dofs[1]] -= self.supports[i].housing.mass * GRAVITY
        static_load = gravity.copy()
        for s in self.supports:
            if isinstance(s, Belt):
                static_load[4 * s.node : 4 * s.node + 2] += s.static_force
        free = np.setdiff1d(np.arange(asm.n), np.array(fixed, dtype=int))
        return AssembledRotor(mats["M"], mats["K"], mats["C"], mats["G"], gravity, free,
                              tuple(asm.labels), housing_dofs, static_load)

    def with_supports(self, supports) -> Rotor:
        """The same rotor on other supports.

        Parameters
        ----------
        supports : sequence
            The new supports (as for :class:`Rotor`).

        Returns
        -------
        Rotor
            A copy with ``supports`` replaced (validated again).
        """
        return dataclasses.replace(self, supports=tuple(supports))
