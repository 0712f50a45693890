"""Torsional natural frequencies (a separate, undamped model: see rotorlab.rotor.torsion)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from .. import _validate as v
from ..rotor.torsion import TorsionalModel


@dataclass(frozen=True)
class TorsionalModes:
    """Torsional modes, made by :func:`torsional_modes`.

    Every mode here is torsional: ``kind`` says so for tables that mix them.

    Attributes
    ----------
    frequencies_hz : ndarray
        (n_modes,) natural frequencies, Hz, ascending (rigid-body rotation excluded).
    shapes : ndarray
        (n_nodes, n_modes) twist angles, normalised to a largest value of 1 (dimensionless).
    rigid_body_modes : int
        Rigid-body rotations excluded (1 for a shaft free to turn).
    kind : str
        "torsional".
    """

    frequencies_hz: np.ndarray
    shapes: np.ndarray
    rigid_body_modes: int
    kind: str = "torsional"


def torsional_modes(model: TorsionalModel, n_modes: int | None = None) -> TorsionalModes:
    """Undamped torsional modes of a torsional model (a free shaft has one rigid-body rotation).

    Parameters
    ----------
    model : TorsionalModel
        The model.
    n_modes : int, optional
        Number of flexible modes, ≥ 1; default None (all).

    Returns
    -------
    TorsionalModes
        Frequencies (Hz) and twist shapes.

    Raises
    ------
    TypeError
        If ``model`` is not a :class:`~rotorlab.rotor.torsion.TorsionalModel`.
    ValueError
        If ``n_modes`` is out of range.
    """
    if not isinstance(model, TorsionalModel):
        raise TypeError("model must be a TorsionalModel")
    if n_modes is not None:
        n_modes = v.integer("n_modes", n_modes, 1, None)
    J, K = model.matrices()
    w2, shapes = sla.eigh(K, J)
    # rigid-body rotations: the null space of K (exact to rounding, ~1e-16 of its largest
    # eigenvalue); counted on K itself, since a stiff spring on a light node can push the
    # largest ω² so high that any threshold on ω² would also swallow real modes
    k_eigs = np.linalg.eigvalsh(K)
    n_rigid = int(np.count_nonzero(k_eigs < 1e-12 * max(abs(k_eigs).max(), 1e-300)))
    w2, shapes = w2[n_rigid:], shapes[:, n_rigid:]
    if n_modes is not None:
        w2, shapes = w2[:n_modes], shapes[:, :n_modes]
    shapes = shapes / shapes[np.argmax(np.abs(shapes), axis=0), np.arange(shapes.shape[1])]
    return TorsionalModes(np.sqrt(np.clip(w2, 0.0, None)) / (2.0 * math.pi), shapes, n_rigid)
