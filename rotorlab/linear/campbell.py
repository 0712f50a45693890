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
    """A crossing of a tracked branch with an excitation order.

    Attributes
    ----------
    order : float
        Excitation order, a multiple of the shaft speed (a 1× unbalance excites forward
        whirl).
    branch : int
        Index of the branch in :class:`CampbellResult`.
    speed : float
        Shaft speed where the natural frequency equals ``order`` × speed/2π, rad/s (linear
        interpolation between the speeds computed).
    frequency_hz : float
        The natural frequency there, Hz.
    whirl : str
        Whirl of the branch at the crossing: "forward", "backward", "mixed" or "planar".
    """

    order: float
    branch: int
    speed: float
    frequency_hz: float
    whirl: str

    @property
    def rpm(self) -> float:
        """The critical speed in rpm."""
        return self.speed * 60.0 / (2.0 * math.pi)


@dataclass(frozen=True)
class CampbellResult:
    """Tracked modes over a range of speeds, made by :func:`campbell`.

    Attributes
    ----------
    speeds : ndarray
        (n_speeds,) shaft speeds, rad/s.
    frequencies_hz : ndarray
        (n_speeds, n_modes) damped natural frequency of each branch, Hz.
    damping_ratios : ndarray
        (n_speeds, n_modes) damping ratio −Re λ/|λ| of each branch, dimensionless.
    whirl : ndarray of str
        (n_speeds, n_modes) whirl labels, "forward", "backward", "mixed" or "planar".
    orders : tuple of float
        The excitation orders whose crossings are reported.
    critical_speeds : tuple of CriticalSpeed
        Where branches cross them, sorted by order, then speed.
    method : str
        "reduced" or "full".
    n_basis : int
        Size of the basis the eigenproblem was solved in (the number of free DOFs for
        "full").
    """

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
        """Number of tracked branches."""
        return self.frequencies_hz.shape[1]

    def criticals(self, order: float = 1.0, whirl: str | None = None) -> list[CriticalSpeed]:
        """Critical speeds of one order, optionally only those of one whirl direction.

        Parameters
        ----------
        order : float, optional
            Excitation order, one of :attr:`orders` (default 1); compared exactly.
        whirl : str, optional
            "forward", "backward", "mixed" or "planar"; default None (all).

        Returns
        -------
        list of CriticalSpeed
            The stored crossings that match, sorted by speed (rad/s).
        """
        return [c for c in self.critical_speeds if c.order == order
                and (whirl is None or c.whirl == whirl)]

    def critical_speeds_of(self, orders) -> list[CriticalSpeed]:
        """The crossings of the tracked branches with excitation ``orders``.

        Also orders the diagram was not computed for (found from the branches as
        :func:`campbell` finds its own, linear between the speeds).

        Parameters
        ----------
        orders : float or sequence of float
            Excitation orders, multiples of the shaft speed, each > 0 (one number or a sequence).

        Returns
        -------
        list of CriticalSpeed
            Those of ``self.orders`` among ``orders`` as stored (sorted by order, then speed),
            then those of the other orders, likewise sorted; speeds in rad/s, frequencies in Hz.

        Raises
        ------
        TypeError, ValueError
            An order that is not a finite number > 0, named.
        """
        wanted = _check_orders(orders)
        known = [c for c in self.critical_speeds if c.order in wanted]
        missing = tuple(o for o in wanted if o not in self.orders)
        if missing:
            known += _critical_speeds(self.speeds, self.frequencies_hz, self.whirl, missing)
        return known


def modal_basis(rotor: Rotor, n_basis: int) -> np.ndarray:
    """Lowest mass-normalised undamped modes of the non-rotating rotor on its free DOFs.

    The symmetric part of K is used, so cross-coupled bearings are fine: the basis only needs
    to span the low-frequency motion. Cached on the rotor.

    Parameters
    ----------
    rotor : Rotor
        The rotor.
    n_basis : int
        Number of modes, ≥ 1 (at most the number of free DOFs are returned); not checked here.

    Returns
    -------
    ndarray
        (n_free, min(n_basis, n_free)) mode shapes, φᵀMφ = I.
    """
    return projected_system(rotor, n_basis)[0]


def projected_system(rotor: Rotor, n_basis: int):
    """The basis of :func:`modal_basis` and the rotor's matrices projected on it.

    Computed once per rotor and basis size (cached on the rotor).

    Parameters
    ----------
    rotor : Rotor
        The rotor.
    n_basis : int
        Number of modes in the basis, ≥ 1; not checked here.

    Returns
    -------
    (phi, M_r, K_r, C_r, G_r) : tuple of ndarray
        The basis (n_free, m) and the projected (m, m) mass (identity), stiffness, damping and
        gyroscopic matrices.
    """
    cache = rotor.__dict__.setdefault("_analysis_cache", {})
    key = ("basis", n_basis)
    if key not in cache:
        M, K, C, G = rotor.assembled.reduced()
        m = min(n_basis, M.shape[0])
        _, phi = sla.eigh(0.5 * (K + K.T), M, subset_by_index=(0, m - 1))
        cache[key] = (phi, *(phi.T @ X @ phi for X in (M, K, C, G)))
    return cache[key]


def default_basis_size(n_modes: int) -> int:
    """Default size of the reduced basis: three times the modes asked for, at least 24.

    Measured error of the tracked frequencies against the full solution: below 7e-7 on the
    ROSS comparison rotor and below 6e-6 on Friswell's 48-element rotors up to 2000 rad/s
    (4n: 2e-7 and 6e-7, at twice the cost per speed).

    Parameters
    ----------
    n_modes : int
        Number of modes asked for.

    Returns
    -------
    int
        max(3·n_modes, 24).
    """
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
    """Campbell diagram of a rotor over a range of speeds.

    Branch numbering: branch j is the j-th flexible mode (by natural frequency) at the first
    speed, degenerate pairs in the order of :class:`ModalResult` (at rest: backward before
    forward, by continuity from the lowest positive speed). From there each branch follows its
    mode from speed to speed by shape (MAC) with a one-to-one assignment (Hungarian
    algorithm), so no two branches claim the same mode and a branch keeps its number through
    crossings. Whirl labels at zero speed are those the branch has at the next speed.
    Rigid-body modes are left out.

    Parameters
    ----------
    rotor : Rotor
        The rotor.
    speeds : array_like
        Shaft speeds, rad/s: non-empty 1-D, in [0, 1e7], strictly increasing.
    n_modes : int, optional
        Number of branches tracked, in [1, 1000]; default 8.
    orders : float or sequence of float, optional
        Excitation orders (multiples of the shaft speed), each > 0, whose crossings are
        reported as critical speeds; default (1.0,).
    method : {"reduced", "full"}, optional
        "reduced" (default) solves each speed in the modal basis (module notes); "full" solves
        the full problem at every speed.
    n_basis : int, optional
        Size of the reduced basis, ≥ 1; default :func:`default_basis_size` of ``n_modes``.
        Ignored for "full".

    Returns
    -------
    CampbellResult
        Frequencies (Hz), damping ratios and whirl of every branch at every speed, and the
        critical speeds.

    Raises
    ------
    TypeError
        If ``rotor`` is not a :class:`~rotorlab.rotor.model.Rotor`.
    ValueError
        If an argument is out of range, the joints fix every DOF, or fewer than ``n_modes``
        flexible modes exist (in the reduced basis: raise ``n_basis``).
    """
    rotor = check_rotor(rotor)
    speeds = check_speeds(speeds)
    n_modes = v.integer("n_modes", n_modes, 1, 1000)
    v.choice("method", method, ("reduced", "full"))
    orders = _check_orders(orders)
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


def _check_orders(orders) -> tuple[float, ...]:
    """Excitation orders (one number or a sequence), each a finite number > 0."""
    return tuple(v.positive("order", o) for o in np.atleast_1d(np.asarray(orders, dtype=object)))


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
