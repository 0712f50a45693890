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
    """H(f) at ``frequencies_hz`` from a force (or moment) at ``input_dof`` to ``output_dof``,
    as ``kind`` (receptance, mobility or inertance; ``units`` says which), at ``speed``."""

    frequencies_hz: np.ndarray
    values: np.ndarray
    kind: str
    units: str
    input_dof: int
    output_dof: int
    speed: float

    @property
    def magnitude(self) -> np.ndarray:
        return np.abs(self.values)

    @property
    def phase(self) -> np.ndarray:
        return np.angle(self.values)


def frf(rotor: Rotor, speed: float, freqs, input_dof, output_dof,
        kind: str = "receptance") -> FRFResult:
    """FRF of ``rotor`` spinning at ``speed`` (rad/s) at frequencies ``freqs`` (Hz, ≥ 0).
    DOFs are global indices or (node, "u_x" | "u_y" | "phi_x" | "phi_y")."""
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
