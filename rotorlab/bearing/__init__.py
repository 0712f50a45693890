"""Ball-bearing geometry, catalogue, Hertz contact and kinematics."""

from .catalogue import bearing, bearing_source, catalogue
from .geometry import BallBearing
from .hertz import (
    ContactUnderLoad,
    EllipticSolution,
    PointContact,
    ball_stiffness,
    effective_modulus,
    ellipticity_brewe_hamrock,
    ellipticity_exact,
    hertz_contact,
    point_contact,
    race_radii,
    reduced_radii,
    series_stiffness,
)
from .load import LoadDistribution, contact_forces, load_distribution
from .stiffness import (
    BearingStiffness,
    ClearanceSweep,
    VaryingCompliance,
    bearing_stiffness,
    clearance_sweep,
    varying_compliance,
)

__all__ = [
    "BallBearing",
    "BearingStiffness",
    "ClearanceSweep",
    "LoadDistribution",
    "VaryingCompliance",
    "bearing_stiffness",
    "clearance_sweep",
    "contact_forces",
    "load_distribution",
    "varying_compliance",
    "ContactUnderLoad",
    "EllipticSolution",
    "PointContact",
    "ball_stiffness",
    "bearing",
    "bearing_source",
    "catalogue",
    "effective_modulus",
    "ellipticity_brewe_hamrock",
    "ellipticity_exact",
    "hertz_contact",
    "point_contact",
    "race_radii",
    "reduced_radii",
    "series_stiffness",
]
