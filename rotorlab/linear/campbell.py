"""Campbell diagram: modes tracked across speeds, whirl labels, critical speeds.

The eigenproblem at each speed is solved in a reduced basis: the lowest undamped modes of
the non-rotating rotor (mass-normalised). The gyroscopic and damping matrices are projected
onto that basis, so each speed costs one small dense eigen-solution. With the default basis
(three times the modes asked for, at least 24) the tracked frequencies agree with the full
solution to better than 1e-5 relative on the textbook rotors (see tests/test_linear.py).
``method="full"`` solves the full problem at every speed instead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from scipy.optimize import linear_sum_assignment

from .. import _validate as v
from .._blas import single_threaded_blas
from ..rotor.model import Rotor
from ._common import (
    canonical_degenerate_modes,
    check_free_dofs,
    check_rotor,
    check_speeds,
    rotor_rigid_body_filter,
    state_space_eig,
    whirl_direction,
    x_translation_map,
)


@dataclass(frozen=True)
class CriticalSpeed:
    """A crossing of a tracked branch with an excitation order: ``speed`` (rad/s) where the
    natural frequency equals ``order`` × speed/2π; ``frequency_hz`` there; ``branch`` index;
    ``whirl`` of the branch at the crossing (a 1× unbalance excites forward whirl)."""

    order: float
    branch: int
    speed: float
    frequency_hz: float
    whirl: str

    @property
    def rpm(self) -> float:
        return self.speed * 60.0 / (2.0 * math.pi)


@dataclass(frozen=True)
class CampbellResult:
    """Tracked modes over ``speeds`` (rad/s): ``frequencies_hz`` and ``damping_ratios`` of
    shape (n_speeds, n_modes), ``whirl`` labels of the same shape, the excitation ``orders``
    and the ``critical_speeds`` where branches cross them."""

    speeds: np.ndarray
    frequencies_hz: np.ndarray
    damping_ratios: np.ndarray
    whirl: np.ndarray
    orders: tuple[float, ...]
    critical_speeds: tuple[CriticalSpeed, ...]
    method: str
    n_basis: int

    @property
    def n_modes(self) -> int:
        return self.frequencies_hz.shape[1]

    def criticals(self, order: float = 1.0, whirl: str | None = None) -> list[CriticalSpeed]:
        """Critical speeds of one order, optionally only those of one whirl direction."""
        return [c for c in self.critical_speeds if c.order == order
                and (whirl is None or c.whirl == whirl)]


def modal_basis(rotor: Rotor, n_basis: int) -> np.ndarray:
    """Lowest ``n_basis`` mass-normalised undamped modes of the non-rotating rotor on its free
    DOFs (the symmetric part of K is used, so cross-coupled bearings are fine: the basis
    only needs to span the low-frequency motion). Cached on the rotor."""
    return projected_system(rotor, n_basis)[0]


def projected_system(rotor: Rotor, n_basis: int):
    """(φ, M_r, K_r, C_r, G_r): the basis of :func:`modal_basis` and the rotor's matrices
    projected on it, computed once per rotor and basis size."""
    cache = rotor.__dict__.setdefault("_analysis_cache", {})
    key = ("basis", n_basis)
    if key not in cache:
        M, K, C, G = rotor.assembled.reduced()
        m = min(n_basis, M.shape[0])
        _, phi = sla.eigh(0.5 * (K + K.T), M, subset_by_index=(0, m - 1))
        cache[key] = (phi, *(phi.T @ X @ phi for X in (M, K, C, G)))
    return cache[key]


def default_basis_size(n_modes: int) -> int:
    """Three times the modes asked for, at least 24. Measured error of the tracked
    frequencies against the full solution: below 7e-7 on the ROSS comparison rotor and below
    6e-6 on Friswell's 48-element rotors up to 2000 rad/s (4n: 2e-7 and 6e-7, at twice the
    cost per speed)."""
    return max(3 * n_modes, 24)


def _mac(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Modal assurance criterion between the columns of a and b (complex)."""
    num = np.abs(a.conj().T @ b) ** 2
    den = np.outer(np.sum(np.abs(a) ** 2, axis=0), np.sum(np.abs(b) ** 2, axis=0))
    return num / np.where(den > 0, den, 1.0)


@single_threaded_blas()
def campbell(
    rotor: Rotor,
    speeds,
    n_modes: int = 8,
    *,
    orders=(1.0,),
    method: str = "reduced",
    n_basis: int | None = None,
) -> CampbellResult:
    """Campbell diagram of ``rotor`` over ``speeds`` (rad/s, ≥ 0, strictly increasing).

    Branch numbering: branch j is the j-th flexible mode (by natural frequency) at the first
    speed, degenerate pairs in the order of :class:`ModalResult` (at rest: backward before
    forward, by continuity from the lowest positive speed). From there each branch follows
    its mode from speed to speed by shape (MAC) with a one-to-one assignment (Hungarian
    algorithm), so no two branches claim the same mode and a branch keeps its number through
    crossings. Whirl labels at zero speed are those the branch has at the next speed.
    Rigid-body modes are left out. ``orders`` are the excitation orders whose crossings are
    reported as critical speeds.
    """
    rotor = check_rotor(rotor)
    speeds = check_speeds(speeds)
    n_modes = v.integer("n_modes", n_modes, 1, 1000)
    v.choice("method", method, ("reduced", "full"))
    orders = tuple(v.positive("order", o) for o in np.atleast_1d(np.asarray(orders,
                                                                            dtype=object)))
    check_free_dofs(rotor)
    M, K, C, G = rotor.assembled.reduced()
    n_free = M.shape[0]
    if method == "reduced":
        nb = n_basis if n_basis is not None else default_basis_size(n_modes)
        nb = v.integer("n_basis", nb, 1, None)
        phi, Mr, Kr, Cr, Gr = projected_system(rotor, nb)
    else:
        phi = np.eye(n_free)
        Mr, Kr, Cr, Gr = M, K, C, G
    n_nodes = rotor.n_nodes
    free = rotor.assembled.free
    n_all = rotor.assembled.M.shape[0]
    # rows of phi that give the shaft translations, for whirl labels
    to_full = np.zeros((n_all, phi.shape[1]))
    to_full[free] = phi
    x_map = x_translation_map(rotor, phi)

    _, threshold = rotor_rigid_body_filter(rotor)
    n_keep = n_modes + 4  # candidates per speed, so a branch can be followed past a crossing
    freqs = np.full((speeds.size, n_modes), np.nan)
    zetas = np.full((speeds.size, n_modes), np.nan)
    whirl = np.empty((speeds.size, n_modes), dtype=object)
    previous = None
    for k, speed in enumerate(speeds):
        lam, vec = state_space_eig(Mr, Kr, Cr + speed * Gr)
        lam, vec = canonical_degenerate_modes(lam, vec, Mr, Gr, x_map)
        keep = np.abs(lam) >= threshold
        lam, vec = lam[keep][:n_keep], vec[:, keep][:, :n_keep]
        if lam.size < n_modes:
            raise ValueError(
                f"n_modes={n_modes}: only {lam.size} flexible modes exist"
                + (" in the reduced basis; raise n_basis" if method == "reduced" else "")
            )
        if previous is None:
            chosen = np.arange(n_modes)
        else:
            cost = 1.0 - _mac(previous, vec)
            _, chosen = linear_sum_assignment(cost)
        lam_k, vec_k = lam[chosen], vec[:, chosen]
        freqs[k] = lam_k.imag / (2.0 * math.pi)
        zetas[k] = -lam_k.real / np.abs(lam_k)
        whirl[k] = whirl_direction(to_full @ vec_k, n_nodes)
        previous = vec_k
    if speeds[0] == 0.0 and speeds.size > 1:
        # at rest forward and backward whirl coincide (any combination is a mode): label each
        # branch by what it becomes as soon as the rotor turns
        whirl[0] = whirl[1]
    crit = _critical_speeds(speeds, freqs, whirl, orders)
    return CampbellResult(speeds, freqs, zetas, whirl, orders, tuple(crit), method,
                          phi.shape[1])


def _critical_speeds(speeds, freqs, whirl, orders):
    out = []
    for order in orders:
        excitation = order * speeds / (2.0 * math.pi)
        for b in range(freqs.shape[1]):
            g = freqs[:, b] - excitation
            for k in range(speeds.size - 1):
                g0, g1 = g[k], g[k + 1]
                if g0 == 0.0 or g0 * g1 < 0.0:
                    t = 0.0 if g0 == 0.0 else g0 / (g0 - g1)
                    s = speeds[k] + t * (speeds[k + 1] - speeds[k])
                    label = whirl[k if t < 0.5 else k + 1, b]
                    out.append(CriticalSpeed(order, b, float(s), order * s / (2.0 * math.pi),
                                             label))
    out.sort(key=lambda c: (c.order, c.speed))
    return out
