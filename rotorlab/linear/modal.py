"""Damped eigen-solution of a rotor at one speed."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from .._blas import single_threaded_blas
from ..rotor.model import Rotor
from ._common import (
    canonical_degenerate_modes,
    check_free_dofs,
    check_rotor,
    check_speed,
    expand,
    rotor_rigid_body_filter,
    state_space_eig,
    whirl_direction,
    x_translation_map,
)


@dataclass(frozen=True)
class ModalResult:
    """Modes of ``rotor`` spinning at ``speed``, sorted by natural frequency.

    Made by :func:`modal`. Degenerate modes (an axisymmetric rotor's pairs, equal to 1e-7
    relative) have a defined order and basis, the same on every machine
    (:func:`rotorlab.linear._common.canonical_degenerate_modes`): at rest each pair is the
    limit of the spinning rotor's modes, backward whirl before forward; pairs that speed does
    not split (no gyroscopic coupling) are planar, horizontal (x) before vertical.

    Attributes
    ----------
    rotor : Rotor
        The rotor analysed.
    speed : float
        Shaft speed, rad/s.
    eigenvalues : ndarray
        (n_modes,) λ = −ζω_n + iω_d, 1/s, one per mode (positive imaginary part).
    whirl : tuple of str
        "forward" / "backward" / "mixed" / "planar" per mode.
    shapes : ndarray
        (n_dofs, n_modes) complex mode shapes on all DOFs (constrained ones zero), each
        normalised to a largest translation of 1.
    rigid_body_modes : int
        How many rigid-body motions the supports leave free (4 for a free rotor: two
        translations, two tilts); their zero-frequency modes are left out, and so is any mode
        below 1 % of the lowest flexible frequency at rest (a free rotor's slow nutation at
        very low speed).

    Notes
    -----
    Derived per mode: :attr:`frequencies_hz` (damped, ω_d/2π), :attr:`natural_frequencies_hz`
    (undamped, |λ|/2π), :attr:`damping_ratios` ζ = −Re λ / |λ| and :attr:`log_decrements`
    2πζ/√(1 − ζ²) (infinite for the :attr:`overdamped` modes, ζ = 1).
    """

    rotor: Rotor
    speed: float
    eigenvalues: np.ndarray
    whirl: tuple[str, ...]
    shapes: np.ndarray
    rigid_body_modes: int

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Damped natural frequencies ω_d/2π = Im λ/2π, Hz."""
        return self.eigenvalues.imag / (2.0 * math.pi)

    @property
    def natural_frequencies_hz(self) -> np.ndarray:
        """Undamped natural frequencies |λ|/2π, Hz."""
        return np.abs(self.eigenvalues) / (2.0 * math.pi)

    @property
    def damping_ratios(self) -> np.ndarray:
        """Damping ratios ζ = −Re λ / |λ|, dimensionless."""
        return -self.eigenvalues.real / np.abs(self.eigenvalues)

    @property
    def overdamped(self) -> np.ndarray:
        """True for modes that do not oscillate.

        ζ ≥ 1 to rounding: a real eigenvalue, no damped frequency; their log decrement is
        infinite.
        """
        return self.damping_ratios >= 1.0 - 1e-12

    @property
    def log_decrements(self) -> np.ndarray:
        """Logarithmic decrements 2πζ/√(1 − ζ²), dimensionless.

        Infinite for overdamped modes (:attr:`overdamped`).
        """
        z = self.damping_ratios
        oscillating = ~self.overdamped
        out = np.full(z.shape, np.inf)
        out[oscillating] = 2.0 * math.pi * z[oscillating] / np.sqrt(1.0 - z[oscillating] ** 2)
        return out

    @property
    def n_modes(self) -> int:
        """Number of modes."""
        return self.eigenvalues.size

    def translations(self, mode: int) -> tuple[np.ndarray, np.ndarray]:
        """Complex translations of one mode at every shaft node.

        Parameters
        ----------
        mode : int
            Mode index, in [0, n_modes − 1] (not checked beyond numpy's indexing).

        Returns
        -------
        (u_x, u_y) : tuple of ndarray
            (n_nodes,) complex translations, normalised as :attr:`shapes` (dimensionless).
        """
        n = self.rotor.n_nodes
        s = self.shapes[: 4 * n, mode]
        return s[0::4], s[1::4]

    def orbit(self, mode: int, node: int, n_points: int = 73):
        """Orbit of one node in one mode over one period (unit amplitude).

        Parameters
        ----------
        mode : int
            Mode index, in [0, n_modes − 1].
        node : int
            Shaft node, in [0, n_nodes − 1].
        n_points : int, optional
            Points over the period; default 73 (not checked).

        Returns
        -------
        (x, y) : tuple of ndarray
            (n_points,) coordinates, in the normalisation of :attr:`shapes`.
        """
        ux, uy = self.translations(mode)
        t = np.linspace(0.0, 2.0 * math.pi, n_points)
        e = np.exp(1j * t)
        return np.real(ux[node] * e), np.real(uy[node] * e)


def _normalise(shapes: np.ndarray, n_nodes: int) -> np.ndarray:
    trans = np.concatenate([shapes[0 : 4 * n_nodes : 4], shapes[1 : 4 * n_nodes : 4]])
    if trans.size == 0:
        return shapes
    # the reference entry: the first (x before y, lowest node first) within 1e-6 of the
    # largest; a circular whirl has |u_x| = |u_y| to rounding, and a bare argmax would pick
    # one or the other (and so the shape's phase) by the BLAS kernel's last bits
    mag = np.abs(trans)
    idx = np.argmax(mag >= (1.0 - 1e-6) * mag.max(axis=0), axis=0)
    ref = trans[idx, np.arange(shapes.shape[1])]
    ref = np.where(np.abs(ref) > 0, ref, 1.0)
    return shapes / ref


@single_threaded_blas()
def modal(rotor: Rotor, speed: float = 0.0, n_modes: int | None = None, *,
          method: str | None = None, n_basis: int | None = None) -> ModalResult:
    """Damped lateral modes of a rotor at one speed, lowest first.

    Parameters
    ----------
    rotor : Rotor
        The rotor.
    speed : float, optional
        Shaft speed, rad/s, 0 or in [1e-23, 1e7]; default 0.
    n_modes : int, optional
        Number of modes, ≥ 1; default None (all).
    method : {"full", "reduced"}, optional
        "full" solves the full state-space eigenproblem; "reduced" solves it in the basis of
        the lowest undamped modes at rest (see :func:`rotorlab.linear.campbell`), accurate to
        better than 1e-5 relative for the modes asked for. The default is "reduced" when
        ``n_modes`` is given and "full" otherwise (all modes).
    n_basis : int, optional
        Size of the reduced basis, ≥ 1; default
        :func:`~rotorlab.linear.campbell.default_basis_size` of ``n_modes`` (or of 8).

    Returns
    -------
    ModalResult
        The flexible modes (rigid-body modes left out and counted).

    Raises
    ------
    TypeError
        If ``rotor`` is not a :class:`~rotorlab.rotor.model.Rotor`.
    ValueError
        If an argument is out of range or the joints fix every DOF.
    """
    rotor = check_rotor(rotor)
    speed = check_speed(speed)
    if n_modes is not None:
        n_modes = v.integer("n_modes", n_modes, 1, None)
    method = method or ("full" if n_modes is None else "reduced")
    v.choice("method", method, ("full", "reduced"))
    if n_basis is not None:
        n_basis = v.integer("n_basis", n_basis, 1, None)
    check_free_dofs(rotor)
    M, K, C, G = rotor.assembled.reduced()
    if method == "reduced":
        from .campbell import default_basis_size, projected_system

        phi, Mr, Kr, Cr, Gr = projected_system(rotor, n_basis or default_basis_size(n_modes or 8))
        lam, vec = state_space_eig(Mr, Kr, Cr + speed * Gr)
        lam, vec = canonical_degenerate_modes(lam, vec, Mr, Gr, x_translation_map(rotor, phi))
        vec = phi @ vec
    else:
        lam, vec = state_space_eig(M, K, C + speed * G)
        lam, vec = canonical_degenerate_modes(lam, vec, M, G, x_translation_map(rotor))
    n_rigid, threshold = rotor_rigid_body_filter(rotor)
    flexible = np.abs(lam) >= threshold
    lam, vec = lam[flexible], vec[:, flexible]
    if n_modes is not None:
        lam, vec = lam[:n_modes], vec[:, :n_modes]
    shapes = _normalise(expand(rotor, vec), rotor.n_nodes)
    return ModalResult(rotor, speed, lam, tuple(whirl_direction(shapes, rotor.n_nodes)),
                       shapes, n_rigid)
