"""Shaft finite elements: Timoshenko beams with rotary inertia, shear deformation and the
gyroscopic matrix (Nelson 1980; Friswell et al. 2010, §5.4), Euler–Bernoulli as the limit
without shear.

Coordinates and signs (used everywhere in rotorlab)
---------------------------------------------------
z runs along the shaft axis, x and y across it; the shaft spins at Ω about +z. Each node has
four lateral degrees of freedom, in this order:

    u_x, u_y   translations (m)
    φ_x, φ_y   small rotations about +x and +y (rad), right-handed.

With these, the slopes of the deflected axis are ∂u_x/∂z = φ_y and ∂u_y/∂z = −φ_x. The
equations of motion are M q̈ + (C + Ω G) q̇ + K q = f with G skew-symmetric; for a rigid disc
G couples the tilts as Iₚ[[0, 1], [−1, 0]] on (φ_x, φ_y), so a forward whirl (in the sense of
Ω) is stiffened by the gyroscopic moments and a backward whirl softened.

The element matrices are formed per bending plane on (w₁, s₁, w₂, s₂) with s = dw/dz, then
placed into the global coordinates with the sign flip s_y = −φ_x.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from ..materials import STEEL, Material

#: DOFs of one node, in order
NODE_DOFS = ("u_x", "u_y", "phi_x", "phi_y")
_PLANE_X = np.array([0, 3, 4, 7])  # u_x1, φ_y1, u_x2, φ_y2: slope = +φ_y
_PLANE_Y = np.array([1, 2, 5, 6])  # u_y1, φ_x1, u_y2, φ_x2: slope = −φ_x
_SIGN_Y = np.array([1.0, -1.0, 1.0, -1.0])


SHEAR_FORMULAS = ("cowper", "hutchinson")
#: Shortest section and thinnest shaft accepted, m (a micrometre: the element matrices,
#: ∝ 1/L³ and d⁴, stay far from overflow and underflow).
MIN_LENGTH = 1e-6


def shear_coefficient(inner_diameter: float, outer_diameter: float, poisson_ratio: float,
                      formula: str = "cowper") -> float:
    """Timoshenko shear coefficient κ of a (hollow) circular section.

    With m = d_i/d_o:
    "cowper" (default; Cowper, *J. Appl. Mech.* 33, 1966, table 1, hollow circle):
    κ = 6(1 + ν)(1 + m²)² / [(7 + 6ν)(1 + m²)² + (20 + 12ν) m²], which for a solid shaft is
    6(1 + ν)/(7 + 6ν) = 0.886 at ν = 0.3 (ROSS's default too).
    "hutchinson" (Hutchinson, *J. Appl. Mech.* 68, 2001): 0.712 for the solid shaft at ν = 0.3.
    The choice moves the frequencies of slender shafts by far less than 0.1 %.

    Parameters
    ----------
    inner_diameter : float
        Inner diameter d_i, m (0 for a solid shaft); not checked.
    outer_diameter : float
        Outer diameter d_o, m, > 0; not checked.
    poisson_ratio : float
        ν, dimensionless; not checked.
    formula : {"cowper", "hutchinson"}, optional
        Which formula (default "cowper").

    Returns
    -------
    float
        κ, dimensionless.

    Raises
    ------
    ValueError
        If ``formula`` is unknown.
    """
    r2 = (inner_diameter / outer_diameter) ** 2
    r12 = (1.0 + r2) ** 2
    nu = poisson_ratio
    if formula == "cowper":
        return 6.0 * r12 * (1.0 + nu) / (r12 * (7.0 + 6.0 * nu) + r2 * (20.0 + 12.0 * nu))
    if formula == "hutchinson":
        return 6.0 * r12 * (1.0 + nu) / (r12 * (7.0 + 12.0 * nu + 4.0 * nu**2)
                                         + 4.0 * r2 * (5.0 + 6.0 * nu + 2.0 * nu**2))
    raise ValueError(f"formula={formula!r}: it must be one of {SHEAR_FORMULAS}")


@dataclass(frozen=True)
class ShaftSection:
    """A uniform (possibly hollow) shaft section, meshed into ``n_elements`` equal elements.

    Parameters
    ----------
    length : float
        Section length, m, in [1e-6, 100].
    outer_diameter : float
        Outer diameter, m, in [1e-6, 100].
    inner_diameter : float
        Inner diameter, m, 0 ≤ inner < outer (default 0, solid).
    material : Material
        Shaft material (default :data:`rotorlab.materials.STEEL`).
    n_elements : int
        Number of finite elements in this section, in [1, 10000] (default 1).

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range.
    """

    length: float
    outer_diameter: float
    inner_diameter: float = 0.0
    material: Material = STEEL
    n_elements: int = 1

    def __post_init__(self):
        v.in_range("length", v.positive("length", self.length, "m"), MIN_LENGTH, v.MAX_LENGTH,
                   "m")
        v.in_range("outer_diameter", v.positive("outer_diameter", self.outer_diameter, "m"),
                   MIN_LENGTH, v.MAX_LENGTH, "m")
        v.non_negative("inner_diameter", self.inner_diameter, "m")
        if self.inner_diameter >= self.outer_diameter:
            raise ValueError(
                f"inner_diameter={self.inner_diameter:.6g} m: it must be smaller than "
                f"outer_diameter={self.outer_diameter:.6g} m"
            )
        if not isinstance(self.material, Material):
            raise TypeError(f"material must be a Material, got {type(self.material).__name__}")
        v.integer("n_elements", self.n_elements, 1, 10_000)

    @property
    def area(self) -> float:
        """Cross-section area, m²."""
        return math.pi / 4.0 * (self.outer_diameter**2 - self.inner_diameter**2)

    @property
    def second_moment(self) -> float:
        """Diametral second moment of area I, m⁴ (the polar one is 2I)."""
        return math.pi / 64.0 * (self.outer_diameter**4 - self.inner_diameter**4)

    @property
    def mass(self) -> float:
        """Mass of the section, kg."""
        return self.material.density * self.area * self.length


def plane_matrices(length, section: ShaftSection, shear: bool = True,
                   rotary_inertia: bool = True):
    """Element matrices of one element in one bending plane on (w₁, s₁, w₂, s₂), s = dw/dz.

    Mass (translational + rotary), stiffness and rotary-inertia matrices (Friswell et al.
    2010, eqs. 5.69–5.75; Φ = 12EI/(κGAL²), Φ = 0 for Euler–Bernoulli).

    Parameters
    ----------
    length : float
        Element length L, m (not checked).
    section : ShaftSection
        The section the element belongs to (diameters and material).
    shear : bool, optional
        Include shear deformation with Cowper's κ (Timoshenko; default True).
    rotary_inertia : bool, optional
        Include the rotary inertia in M (default True).

    Returns
    -------
    M : ndarray
        (4, 4) mass matrix, kg, kg·m, kg·m².
    K : ndarray
        (4, 4) stiffness matrix, N/m, N, N·m.
    R : ndarray
        (4, 4) rotary-inertia matrix per unit ρI, 1/m, 1, m: the element's rotary mass is ρI·R
        and its gyroscopic coupling uses ρ(2I)·R.
    """
    L = float(length)
    mat = section.material
    E, G, rho = mat.youngs_modulus, mat.shear_modulus, mat.density
    A, I = section.area, section.second_moment
    if shear:
        kappa = shear_coefficient(section.inner_diameter, section.outer_diameter,
                                  mat.poisson_ratio)
        phi = 12.0 * E * I / (kappa * G * A * L**2)
    else:
        phi = 0.0
    k = E * I / ((1.0 + phi) * L**3)
    K = k * np.array([
        [12.0, 6.0 * L, -12.0, 6.0 * L],
        [6.0 * L, (4.0 + phi) * L**2, -6.0 * L, (2.0 - phi) * L**2],
        [-12.0, -6.0 * L, 12.0, -6.0 * L],
        [6.0 * L, (2.0 - phi) * L**2, -6.0 * L, (4.0 + phi) * L**2],
    ])
    m1 = 312.0 + 588.0 * phi + 280.0 * phi**2
    m2 = (44.0 + 77.0 * phi + 35.0 * phi**2) * L
    m3 = 108.0 + 252.0 * phi + 140.0 * phi**2
    m4 = (26.0 + 63.0 * phi + 35.0 * phi**2) * L
    m5 = (8.0 + 14.0 * phi + 7.0 * phi**2) * L**2
    m6 = (6.0 + 14.0 * phi + 7.0 * phi**2) * L**2
    Mt = rho * A * L / (840.0 * (1.0 + phi) ** 2) * np.array([
        [m1, m2, m3, -m4],
        [m2, m5, m4, -m6],
        [m3, m4, m1, -m2],
        [-m4, -m6, -m2, m5],
    ])
    m7 = (3.0 - 15.0 * phi) * L
    m8 = (4.0 + 5.0 * phi + 10.0 * phi**2) * L**2
    m9 = (1.0 + 5.0 * phi - 5.0 * phi**2) * L**2
    R = 1.0 / (30.0 * (1.0 + phi) ** 2 * L) * np.array([
        [36.0, m7, -36.0, m7],
        [m7, m8, -m7, -m9],
        [-36.0, -m7, 36.0, -m7],
        [m7, -m9, -m7, m8],
    ])
    Mr = rho * I * R if rotary_inertia else 0.0
    return Mt + Mr, K, R


def element_matrices(length, section: ShaftSection, shear: bool = True,
                     rotary_inertia: bool = True):
    """Global 8×8 mass, stiffness and gyroscopic matrices of one element.

    On (u_x1, u_y1, φ_x1, φ_y1, u_x2, u_y2, φ_x2, φ_y2), with the sign conventions of the
    module notes. G multiplies Ω q̇.

    Parameters
    ----------
    length : float
        Element length, m (not checked).
    section : ShaftSection
        The section the element belongs to.
    shear : bool, optional
        Timoshenko (True, default) or Euler–Bernoulli elements.
    rotary_inertia : bool, optional
        Include the rotary inertia (default True).

    Returns
    -------
    M, K, G : ndarray
        (8, 8) each: mass (SI), stiffness (SI) and gyroscopic (kg·m², per rad/s of spin)
        matrices.
    """
    Mp, Kp, R = plane_matrices(length, section, shear, rotary_inertia)
    Rp = section.material.density * 2.0 * section.second_moment * R  # polar: J = 2I
    M = np.zeros((8, 8))
    K = np.zeros((8, 8))
    G = np.zeros((8, 8))
    sy = _SIGN_Y
    ix, iy = np.ix_(_PLANE_X, _PLANE_X), np.ix_(_PLANE_Y, _PLANE_Y)
    M[ix] = Mp
    K[ix] = Kp
    M[iy] = sy[:, None] * Mp * sy[None, :]
    K[iy] = sy[:, None] * Kp * sy[None, :]
    G[np.ix_(_PLANE_X, _PLANE_Y)] = Rp * sy[None, :]
    G[np.ix_(_PLANE_Y, _PLANE_X)] = -sy[:, None] * Rp
    return M, K, G


def gravity_load(length, section: ShaftSection, g: float = 9.80665):
    """Consistent nodal load of the element's own weight acting in −y.

    Parameters
    ----------
    length : float
        Element length, m.
    section : ShaftSection
        The section (its area and density).
    g : float, optional
        Gravitational acceleration, m/s²; default 9.80665 (standard gravity).

    Returns
    -------
    ndarray
        (8,) nodal forces and moments, N and N·m, on the element's DOFs.
    """
    q = -section.material.density * section.area * g
    L = float(length)
    plane = q * L * np.array([0.5, L / 12.0, 0.5, -L / 12.0])
    f = np.zeros(8)
    f[_PLANE_Y] = _SIGN_Y * plane
    return f


def torsional_matrices(length, section: ShaftSection):
    """Torsion element: consistent polar mass and stiffness.

    Stiffness GJ/L [[1, −1], [−1, 1]] and consistent polar mass ρJL/6 [[2, 1], [1, 2]]
    (J = 2I, polar second moment).

    Parameters
    ----------
    length : float
        Element length L, m.
    section : ShaftSection
        The section (its second moment and material).

    Returns
    -------
    M : ndarray
        (2, 2) polar mass, kg·m².
    K : ndarray
        (2, 2) torsional stiffness, N·m/rad.
    """
    L = float(length)
    J = 2.0 * section.second_moment
    k = section.material.shear_modulus * J / L
    m = section.material.density * J * L / 6.0
    return m * np.array([[2.0, 1.0], [1.0, 2.0]]), k * np.array([[1.0, -1.0], [-1.0, 1.0]])
