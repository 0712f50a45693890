"""Steady-state unbalance response."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from ..rotor.components import Unbalance
from ..rotor.model import Rotor
from ..rotor.supports import Housing, LinearBearing
from ._common import check_free_dofs, check_rotor, check_speeds, expand, solve_dynamic


@dataclass(frozen=True)
class UnbalanceResponse:
    """Steady response to rotating unbalance at ``speeds`` (rad/s).

    ``response`` (n_speeds, n_nodes, 2) holds the complex amplitudes X, Y of u_x, u_y at
    every shaft node: u_x(t) = Re(X e^{iΩt}). Amplitudes are 0-peak (m), phases in rad (lag
    is negative). ``bearing_forces`` (n_speeds, n_supports, 2) are the complex dynamic forces
    each linear bearing (or housing bearing) transmits, N; NaN rows for other supports.
    """

    speeds: np.ndarray
    response: np.ndarray
    bearing_forces: np.ndarray
    unbalance: tuple[Unbalance, ...]

    def amplitude(self, node: int, direction: str = "x") -> np.ndarray:
        """0-peak amplitude (m) of u_x or u_y at ``node``."""
        return np.abs(self.response[:, self._node(node), self._direction(direction)])

    def _node(self, node) -> int:
        return v.integer("node", node, 0, self.response.shape[1] - 1)

    @staticmethod
    def _direction(direction) -> int:
        return "xy".index(v.choice("direction", direction, ("x", "y")))

    def phase(self, node: int, direction: str = "x") -> np.ndarray:
        """Phase (rad) of u_x or u_y at ``node`` relative to the unbalance reference."""
        return np.angle(self.response[:, self._node(node), self._direction(direction)])

    def orbit_axes(self, node: int):
        """Semi-major and semi-minor axes (m, 0-peak) of the orbit of ``node`` and its sense:
        +1 forward, −1 backward (from the forward and backward circular components
        r± = |X ± iY|/2)."""
        node = self._node(node)
        x, y = self.response[:, node, 0], self.response[:, node, 1]
        r_f, r_b = np.abs(x + 1j * y) / 2.0, np.abs(x - 1j * y) / 2.0
        return r_f + r_b, np.abs(r_f - r_b), np.sign(r_f - r_b)


def unbalance_response(rotor: Rotor, speeds, unbalance) -> UnbalanceResponse:
    """Response of ``rotor`` to ``unbalance`` — a list of :class:`Unbalance` or of tuples
    (node, mass × radius in kg·m, phase in rad) — at each of ``speeds`` (rad/s), solving
    [K − Ω²M + iΩ(C + ΩG)] q = F with the rotating force F = m e Ω² e^{iφ} (1, −i)."""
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
    """Complex force transmitted by a linear bearing (shaft to ground or housing), N."""
    if isinstance(support, LinearBearing):
        rel = q[4 * support.node : 4 * support.node + 2]
        return (support.stiffness + 1j * w * support.damping) @ rel
    if isinstance(support, Housing):
        b = support.bearing
        rel = q[4 * b.node : 4 * b.node + 2] - q[asm.housing_dofs[index]]
        return (b.stiffness + 1j * w * b.damping) @ rel
    return np.full(2, np.nan, dtype=complex)
