"""Frequency response functions between two DOFs of a rotor at a given speed."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from ..rotor.model import Rotor
from ._common import check_free_dofs, check_rotor, check_speed, dof_index, solve_dynamic

KINDS = {"receptance": "m/N", "mobility": "m/(N·s)", "inertance": "m/(N·s²)"}


@dataclass(frozen=True)
class FRFResult:
    """A frequency response function between two DOFs, made by :func:`frf`.

    Attributes
    ----------
    frequencies_hz : ndarray
        (n_f,) frequencies, Hz.
    values : ndarray
        (n_f,) complex H(f) from a force (or moment) at ``input_dof`` to ``output_dof``.
    kind : str
        "receptance", "mobility" or "inertance".
    units : str
        Unit of ``values`` for translations: "m/N", "m/(N·s)" or "m/(N·s²)" (a rotation DOF
        puts rad for m, a moment input N·m for N).
    input_dof, output_dof : int
        Global DOF indices of the excitation and the response.
    speed : float
        Shaft speed, rad/s.
    """

    frequencies_hz: np.ndarray
    values: np.ndarray
    kind: str
    units: str
    input_dof: int
    output_dof: int
    speed: float

    @property
    def magnitude(self) -> np.ndarray:
        """|H(f)|, in :attr:`units`."""
        return np.abs(self.values)

    @property
    def phase(self) -> np.ndarray:
        """Phase of H(f), rad, in (−π, π]."""
        return np.angle(self.values)


def frf(rotor: Rotor, speed: float, freqs, input_dof, output_dof,
        kind: str = "receptance") -> FRFResult:
    """FRF of a rotor spinning at a given speed.

    H(ω) = [K − ω²M + iω(C + ΩG)]⁻¹ on the free DOFs, times iω for mobility and −ω² for
    inertance.

    Parameters
    ----------
    rotor : Rotor
        The rotor.
    speed : float
        Shaft speed Ω, rad/s, 0 or in [1e-23, 1e7].
    freqs : array_like
        Frequencies, Hz: non-empty 1-D, each in [0, 1e7].
    input_dof, output_dof : int or (int, str)
        Global indices or (node, "u_x" | "u_y" | "phi_x" | "phi_y"); neither may be fixed by a
        joint.
    kind : {"receptance", "mobility", "inertance"}, optional
        Default "receptance".

    Returns
    -------
    FRFResult
        H at every frequency.

    Raises
    ------
    TypeError
        If ``rotor`` is not a :class:`~rotorlab.rotor.model.Rotor`.
    ValueError
        If an argument is out of range, a DOF is constrained, or the dynamic stiffness is
        singular at a frequency (an undamped resonance, or a rigid-body mode at 0 Hz).
    """
    rotor = check_rotor(rotor)
    speed = check_speed(speed)
    v.choice("kind", kind, tuple(KINDS))
    f = v.real_array("freqs", freqs, "Hz")
    if f.ndim != 1 or f.size == 0 or np.any(f < 0) or np.any(f > v.MAX_FREQUENCY):
        raise ValueError(f"freqs={freqs!r:.80}: it must be a non-empty 1-D array of "
                         f"frequencies in [0, {v.MAX_FREQUENCY:g}] Hz")
    check_free_dofs(rotor)
    i_in, i_out = dof_index(rotor, input_dof), dof_index(rotor, output_dof)
    asm = rotor.assembled
    free = list(asm.free)
    for name, idx in (("input_dof", i_in), ("output_dof", i_out)):
        if idx not in free:
            raise ValueError(f"{name}={idx} ({asm.labels[idx]}) is constrained by a joint")
    M, K, C, G = asm.reduced()
    a, b = free.index(i_in), free.index(i_out)
    unit = np.zeros(M.shape[0])
    unit[a] = 1.0
    out = np.empty(f.size, dtype=complex)
    for k, fk in enumerate(f):
        w = 2.0 * math.pi * fk
        h = solve_dynamic(K - w**2 * M + 1j * w * (C + speed * G), unit, "freqs", fk,
                          "Hz")[b]
        out[k] = h * (1.0 if kind == "receptance" else 1j * w if kind == "mobility" else -w**2)
    return FRFResult(f, out, kind, KINDS[kind], i_in, i_out, speed)
