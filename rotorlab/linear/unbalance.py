"""Steady-state unbalance response."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from ..rotor.components import Unbalance
from ..rotor.model import Rotor
from ..rotor.supports import BallBearingSupport, LinearBearing
from ._common import check_free_dofs, check_rotor, check_speeds, expand, solve_dynamic


@dataclass(frozen=True)
class UnbalanceResponse:
    """Steady response to rotating unbalance, made by :func:`unbalance_response`.

    Attributes
    ----------
    speeds : ndarray
        (n_speeds,) shaft speeds Ω, rad/s.
    response : ndarray
        (n_speeds, n_nodes, 2) complex amplitudes X, Y of u_x, u_y at every shaft node, m
        (0-peak): u_x(t) = Re(X e^{iΩt}). Phases in rad (lag is negative).
    bearing_forces : ndarray
        (n_speeds, n_supports, 2) complex dynamic forces each bearing transmits from the shaft
        to the ground or to its housing (a ball bearing at its linearised stiffness), N; NaN
        rows for the supports that are no bearings (joints, belts).
    unbalance : tuple of Unbalance
        The unbalances applied.
    """

    speeds: np.ndarray
    response: np.ndarray
    bearing_forces: np.ndarray
    unbalance: tuple[Unbalance, ...]

    def amplitude(self, node: int, direction: str = "x") -> np.ndarray:
        """0-peak amplitude of u_x or u_y at a node.

        Parameters
        ----------
        node : int
            Shaft node, in [0, n_nodes − 1].
        direction : {"x", "y"}, optional
            Default "x".

        Returns
        -------
        ndarray
            (n_speeds,) amplitude, m.
        """
        return np.abs(self.response[:, self._node(node), self._direction(direction)])

    def _node(self, node) -> int:
        return v.integer("node", node, 0, self.response.shape[1] - 1)

    @staticmethod
    def _direction(direction) -> int:
        return "xy".index(v.choice("direction", direction, ("x", "y")))

    def phase(self, node: int, direction: str = "x") -> np.ndarray:
        """Phase of u_x or u_y at a node relative to the unbalance reference.

        Parameters
        ----------
        node : int
            Shaft node, in [0, n_nodes − 1].
        direction : {"x", "y"}, optional
            Default "x".

        Returns
        -------
        ndarray
            (n_speeds,) phase, rad, in (−π, π] (lag is negative).
        """
        return np.angle(self.response[:, self._node(node), self._direction(direction)])

    def orbit_axes(self, node: int):
        """Semi-axes and sense of the orbit of a node at every speed.

        From the forward and backward circular components r± = |X ± iY|/2: semi-major axis
        r₊ + r₋, semi-minor |r₊ − r₋|.

        Parameters
        ----------
        node : int
            Shaft node, in [0, n_nodes − 1].

        Returns
        -------
        semi_major, semi_minor : ndarray
            (n_speeds,) semi-axes, m (0-peak).
        sense : ndarray
            (n_speeds,) +1 forward, −1 backward (0 for a straight line).
        """
        node = self._node(node)
        x, y = self.response[:, node, 0], self.response[:, node, 1]
        r_f, r_b = np.abs(x + 1j * y) / 2.0, np.abs(x - 1j * y) / 2.0
        return r_f + r_b, np.abs(r_f - r_b), np.sign(r_f - r_b)


def unbalance_response(rotor: Rotor, speeds, unbalance) -> UnbalanceResponse:
    """Steady response of a rotor to rotating unbalance at each of several speeds.

    Solves [K − Ω²M + iΩ(C + ΩG)] q = F with the rotating force F = m e Ω² e^{iφ} (1, −i).
    At Ω = 0 the unbalance exerts no force: the response is 0.

    Parameters
    ----------
    rotor : Rotor
        The rotor.
    speeds : array_like
        Shaft speeds Ω, rad/s: non-empty 1-D, in [0, 1e7], strictly increasing.
    unbalance : Unbalance, tuple or list
        One :class:`~rotorlab.rotor.components.Unbalance`, one tuple (node, mass × radius in
        kg·m, phase in rad), or a non-empty list of either; nodes in [0, n_nodes − 1].

    Returns
    -------
    UnbalanceResponse
        Amplitudes at every node and bearing forces at every speed.

    Raises
    ------
    TypeError
        If ``rotor`` is not a :class:`~rotorlab.rotor.model.Rotor` or ``unbalance`` not of
        those forms.
    ValueError
        If an argument is out of range, ``unbalance`` is empty, the joints fix every DOF, or
        the dynamic stiffness is singular at a speed (an undamped critical speed).
    """
    rotor = check_rotor(rotor)
    speeds = check_speeds(speeds)
    items = _coerce_unbalance(unbalance)
    if not items:
        raise ValueError("unbalance must name at least one (node, mass·radius, phase)")
    check_free_dofs(rotor)
    for i, u in enumerate(items):
        if u.node >= rotor.n_nodes:
            raise ValueError(f"unbalance[{i}].node={u.node}: the shaft has nodes 0 … "
                             f"{rotor.n_nodes - 1}")
    asm = rotor.assembled
    M, K, C, G = asm.reduced()
    n_all = asm.M.shape[0]
    pattern = np.zeros(n_all, dtype=complex)
    for u in items:
        pattern[4 * u.node] += u.magnitude * np.exp(1j * u.phase)
        pattern[4 * u.node + 1] += -1j * u.magnitude * np.exp(1j * u.phase)
    f_free = pattern[asm.free]
    response = np.empty((speeds.size, rotor.n_nodes, 2), dtype=complex)
    forces = np.full((speeds.size, len(rotor.supports), 2), np.nan, dtype=complex)
    for k, w in enumerate(speeds):
        if w == 0.0:  # at rest the unbalance exerts no force: no response
            q = np.zeros(n_all, dtype=complex)
        else:
            dyn = K - w**2 * M + 1j * w * (C + w * G)
            q = expand(rotor, solve_dynamic(dyn, w**2 * f_free, "speeds", w, "rad/s"))
        response[k, :, 0] = q[0 : 4 * rotor.n_nodes : 4]
        response[k, :, 1] = q[1 : 4 * rotor.n_nodes : 4]
        for i, s in enumerate(rotor.supports):
            forces[k, i] = _bearing_force(s, i, q, w, asm)
    return UnbalanceResponse(speeds, response, forces, items)


def _coerce_unbalance(unbalance) -> tuple[Unbalance, ...]:
    """One Unbalance, one (node, m·e, phase) tuple, or a list of either."""
    if isinstance(unbalance, Unbalance):
        return (unbalance,)
    if not isinstance(unbalance, list | tuple):
        raise TypeError(f"unbalance must be an Unbalance, a (node, mass·radius, phase) tuple or "
                        f"a list of them, got {type(unbalance).__name__} {unbalance!r:.80}")
    if isinstance(unbalance, tuple) and unbalance and isinstance(unbalance[0], int | np.integer):
        return (Unbalance.coerce(unbalance),)
    return tuple(Unbalance.coerce(u) for u in unbalance)


def _bearing_force(support, index, q, w, asm):
    """Complex force transmitted by a bearing (shaft to ground or to its housing), N."""
    if isinstance(support, BallBearingSupport):
        support = support.as_linear()
    if isinstance(support, LinearBearing):
        rel = q[4 * support.node : 4 * support.node + 2]
        if index in asm.housing_dofs:
            rel = rel - q[asm.housing_dofs[index]]
        return (support.stiffness + 1j * w * support.damping) @ rel
    return np.full(2, np.nan, dtype=complex)
