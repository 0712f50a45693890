"""Test–model correlation: the modal assurance criterion (MAC) between two sets of mode
shapes (Allemang & Brown 1982; Allemang 2003, "The modal assurance criterion — twenty years
of use and abuse")."""

from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["mac"]


def _shape_matrix(name: str, value) -> np.ndarray:
    """(n_points, n_modes) finite shapes, no column zero, each scaled to a largest entry of
    magnitude 1 (the MAC does not see the scale; scaling first keeps |φ|² far from overflow
    and underflow, so the invariance holds for any scale a double can hold)."""
    arr = v.complex_array(name, value)
    if arr.ndim == 1:
        arr = arr[:, None]
    if arr.ndim != 2 or arr.shape[0] == 0 or arr.shape[1] == 0:
        raise ValueError(f"{name} has shape {arr.shape}: it must be (n_points, n_modes) with "
                         "n_points, n_modes ≥ 1, one mode shape per column (or a single "
                         "shape, (n_points,))")
    top = np.abs(arr).max(axis=0)
    if np.any(top == 0.0):
        raise ValueError(f"{name}[:, {int(np.argmax(top == 0.0))}] is zero everywhere: a mode "
                         "shape must move some point")
    return arr / top


def mac(a, b) -> np.ndarray:
    """Modal assurance criterion between every shape of ``a`` and every shape of ``b``.

    MAC_ij = |a_iᴴ b_j|² / ((a_iᴴ a_i)(b_jᴴ b_j)): the squared cosine of the angle between
    the two complex vectors, 1 for shapes equal up to a complex factor (scale and phase),
    0 for orthogonal ones (aᴴb = 0).

    Parameters
    ----------
    a : array_like
        (n_points, n_modes_a) mode shapes, one per column, real or complex, finite, none
        zero everywhere (a 1-D array is one shape); any unit.
    b : array_like
        (n_points, n_modes_b) mode shapes at the same points, in the same order.

    Returns
    -------
    ndarray
        (n_modes_a, n_modes_b) MAC values, each in [0, 1]; mac(b, a) is its transpose.

    Raises
    ------
    TypeError
        If a shape matrix is not an array of numbers.
    ValueError
        If a shape matrix is empty, not 1-D or 2-D, has a non-finite entry or a zero column,
        or the two have different numbers of points.
    """
    pa = _shape_matrix("a", a)
    pb = _shape_matrix("b", b)
    if pa.shape[0] != pb.shape[0]:
        raise ValueError(f"a has {pa.shape[0]} points and b has {pb.shape[0]} (shapes "
                         f"{pa.shape} and {pb.shape}): the shapes must be given at the same "
                         "points")
    cross = pa.conj().T @ pb
    norm_a = np.sum(np.abs(pa) ** 2, axis=0)
    norm_b = np.sum(np.abs(pb) ** 2, axis=0)
    out = np.abs(cross) ** 2 / np.outer(norm_a, norm_b)
    # Cauchy–Schwarz bounds the MAC by 1; rounding can exceed it by an ulp
    return np.minimum(out, 1.0)
