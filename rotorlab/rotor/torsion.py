"""The torsional model of a rotor, kept apart from the lateral one so that torsional modes
are always computed and labelled as torsional, never mixed into lateral lists.

One DOF per shaft node (the twist angle, rad): shaft elements with GJ/L stiffness and
consistent polar inertia, the polar inertias of the discs, extra inertias (a pulley not
modelled as a disc, a coupling) and torsional springs to ground (a belt held by a motor
acts on the pulley as k_belt·r² N·m/rad for a belt stiffness k_belt at pulley radius r)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from .elements import torsional_matrices
from .model import Rotor


@dataclass(frozen=True)
class TorsionalModel:
    """The torsional model of a rotor (module notes).

    Parameters
    ----------
    rotor : Rotor
        The rotor: its shaft elements and disc polar inertias.
    inertias : dict or sequence of (int, float)
        Extra polar inertias {node: kg·m²} (a pulley not modelled as a disc, a coupling), each
        ≥ 0, at nodes in [0, n_nodes − 1]; stored as a tuple of (node, inertia) pairs.
    springs : dict or sequence of (int, float)
        Torsional springs to ground {node: N·m/rad}, each ≥ 0, at nodes in [0, n_nodes − 1];
        stored as a tuple of (node, stiffness) pairs.

    Raises
    ------
    TypeError
        If ``rotor`` is not a :class:`~rotorlab.rotor.model.Rotor` or a node not an integer.
    ValueError
        If a node does not exist or an amount is negative.
    """

    rotor: Rotor
    inertias: tuple = ()
    springs: tuple = ()

    def __post_init__(self):
        if not isinstance(self.rotor, Rotor):
            raise TypeError("rotor must be a Rotor")
        for attr in ("inertias", "springs"):
            value = getattr(self, attr)
            items = tuple(value.items()) if isinstance(value, dict) else tuple(value)
            for node, amount in items:
                v.integer(f"{attr} node", node, 0, self.rotor.n_nodes - 1)
                v.non_negative(f"{attr}[{node}]", amount)
            object.__setattr__(self, attr, items)

    def matrices(self):
        """Torsional inertia and stiffness matrices, one twist DOF (rad) per shaft node.

        Returns
        -------
        J : ndarray
            (n_nodes, n_nodes) inertia matrix, kg·m².
        K : ndarray
            (n_nodes, n_nodes) stiffness matrix, N·m/rad.
        """
        n = self.rotor.n_nodes
        J = np.zeros((n, n))
        K = np.zeros((n, n))
        for e, (length, section) in enumerate(self.rotor.elements):
            m, k = torsional_matrices(length, section)
            J[e : e + 2, e : e + 2] += m
            K[e : e + 2, e : e + 2] += k
        for d in self.rotor.discs:
            J[d.node, d.node] += d.polar_inertia
        for node, inertia in self.inertias:
            J[node, node] += inertia
        for node, stiffness in self.springs:
            K[node, node] += stiffness
        return J, K
