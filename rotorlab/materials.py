"""Materials shared by every layer (bearing and rotor alike)."""

from __future__ import annotations

from dataclasses import dataclass

from . import _validate as v


@dataclass(frozen=True)
class Material:
    """An isotropic linear-elastic material.

    Parameters
    ----------
    youngs_modulus : float
        E, Pa, in [1e-17, 1e13].
    poisson_ratio : float
        ν, dimensionless, in (−1, 0.5).
    density : float
        ρ, kg/m³, in [1e-25, 1e5].
    name : str
        Label for tables and plots (default "").

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range.
    """

    youngs_modulus: float
    poisson_ratio: float
    density: float
    name: str = ""

    def __post_init__(self):
        v.bounded("youngs_modulus", self.youngs_modulus, v.MAX_MODULUS, "Pa", kind="positive")
        v.in_range("poisson_ratio", self.poisson_ratio, -1.0, 0.5, low_open=True, high_open=True)
        v.bounded("density", self.density, v.MAX_DENSITY, "kg/m³", kind="positive")
        if not isinstance(self.name, str):
            raise TypeError(f"name must be a string, got {type(self.name).__name__}")

    @property
    def shear_modulus(self) -> float:
        """Shear modulus G = E / (2(1 + ν)), Pa."""
        return self.youngs_modulus / (2.0 * (1.0 + self.poisson_ratio))

    @property
    def plane_strain_modulus(self) -> float:
        """Plane-strain modulus E / (1 − ν²), Pa: one body's share of the Hertz contact modulus."""
        return self.youngs_modulus / (1.0 - self.poisson_ratio**2)


#: Bearing steel as in the thesis, Table 4.2 (E = 200 GPa, ν = 0.29, ρ = 7820 kg/m³).
STEEL = Material(youngs_modulus=200e9, poisson_ratio=0.29, density=7820.0, name="steel")

#: AISI 52100 bearing steel as used in the worked examples of Harris & Kotzalas and of
#: Hamrock & Anderson (E = 207.5 GPa, ν = 0.3, ρ = 7830 kg/m³).
AISI_52100 = Material(youngs_modulus=2.075e11, poisson_ratio=0.3, density=7830.0, name="AISI 52100")
