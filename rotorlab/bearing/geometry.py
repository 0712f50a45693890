"""Deep-groove ball-bearing geometry (Harris & Kotzalas, *Rolling Bearing Analysis*, ch. 2).

Symbols: Z balls of diameter D on a pitch circle of diameter d_m; inner and outer groove
(transverse) radii r_i, r_o; diametral clearance P_d (negative = preload); contact angle α.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from .. import _validate as v
from ..materials import STEEL, Material

#: Range of the ball and pitch diameters, m: from a miniature bearing's 10 µm balls to a
#: slewing ring's 10 m pitch circle.
SIZE_RANGE = (1e-5, 10.0)
#: Smallest D/d_m (about 3000 balls around the pitch circle).
MIN_DIAMETER_RATIO = 1e-3
#: Largest groove conformity r/D (deep-groove bearings: 0.505–0.56).
MAX_CONFORMITY = 5.0
#: Largest preload interference −P_d as a fraction of D. At −0.01·D the preload alone
#: presses each ball of a 6206 with 3.3 GPa of Hertz pressure, at −0.02·D (the limit) with
#: ~4.7 GPa (p ∝ δ^½), beyond the 4.2 GPa of the static load rating (ISO 76): no bearing in
#: service has it. Real preloads are a few micrometres; notebook 03 goes to −0.01·D on a
#: thin-section bearing to show the limit of a fully preloaded ring.
MAX_PRELOAD = 0.02


@dataclass(frozen=True)
class BallBearing:
    """A single-row ball bearing with rigid rings.

    All fields are checked on construction (the ranges below); the derived geometry follows
    Harris & Kotzalas ch. 2.

    Parameters
    ----------
    n_balls : int
        Number of balls Z, ≥ 3 and at most :attr:`max_balls` (the balls must fit around the
        pitch circle without overlapping).
    ball_diameter : float
        Ball diameter D, m, in [1e-5, 10]; at least 1e-3 × ``pitch_diameter`` and smaller
        than it.
    pitch_diameter : float
        Pitch (ball-centre circle) diameter d_m, m, in [1e-5, 10].
    inner_groove_radius, outer_groove_radius : float
        Groove radii r_i, r_o, m, transverse to rolling; each must exceed D/2 and be at most
        5·D (conformity r/D in (0.5, 5]; a flatter groove no longer guides the ball).
    clearance : float
        Diametral clearance P_d, m (unloaded, unmounted), default 0; negative values are
        preload (interference). It must lie in (−0.02·D, 2A), A = (f_i + f_o − 1)·D the
        groove-centre distance: a preload interference beyond 0.02·D would press every ball
        past the static load rating.
    contact_angle : float
        Contact angle α, rad, used for kinematics and curvature, 0 ≤ α < π/2 (default 0). For a
        deep-groove bearing under radial load this is 0; see :attr:`free_contact_angle` for
        the angle the clearance allows under pure axial load.
    material : Material
        Material of balls and rings (default :data:`rotorlab.materials.STEEL`).
    name : str
        Designation, e.g. "6206" (default "").
    bore, outside_diameter, width : float or None
        Boundary dimensions, m (for drawings and tables only; optional, default None). When
        given they must be > 0, the bore smaller than the inner race diameter and the outside
        diameter larger than the outer race diameter.

    Raises
    ------
    TypeError
        If ``n_balls`` is not an integer, ``material`` not a :class:`Material` or ``name`` not
        a string.
    ValueError
        If a dimension lies outside the ranges above, or the balls do not fit (the inner race
        diameter d_m − D − P_d/2 must stay positive).
    """

    n_balls: int
    ball_diameter: float
    pitch_diameter: float
    inner_groove_radius: float
    outer_groove_radius: float
    clearance: float = 0.0
    contact_angle: float = 0.0
    material: Material = field(default=STEEL)
    name: str = ""
    bore: float | None = None
    outside_diameter: float | None = None
    width: float | None = None

    def __post_init__(self):
        v.integer("n_balls", self.n_balls, 3, None)
        D = v.in_range("ball_diameter", v.positive("ball_diameter", self.ball_diameter, "m"),
                       *SIZE_RANGE, "m")
        dm = v.in_range("pitch_diameter", v.positive("pitch_diameter", self.pitch_diameter, "m"),
                        *SIZE_RANGE, "m")
        ri = v.positive("inner_groove_radius", self.inner_groove_radius, "m")
        ro = v.positive("outer_groove_radius", self.outer_groove_radius, "m")
        pd = v.real("clearance", self.clearance, "m")
        v.in_range("contact_angle", self.contact_angle, 0.0, math.pi / 2, "rad", high_open=True)
        if not isinstance(self.material, Material):
            raise TypeError(
                f"material must be a rotorlab Material, got {type(self.material).__name__}"
            )
        if not isinstance(self.name, str):
            raise TypeError(f"name must be a string, got {type(self.name).__name__}")
        if D < MIN_DIAMETER_RATIO * dm:
            raise ValueError(
                f"ball_diameter={D:.6g} m: it must be at least {MIN_DIAMETER_RATIO:g} × "
                f"pitch_diameter={dm:.6g} m (D/d_m = {D / dm:.3g}; no ball bearing has balls "
                "that small against its pitch circle)"
            )
        if D >= dm:
            raise ValueError(
                f"ball_diameter={D:.6g} m does not fit: it must be smaller than "
                f"pitch_diameter={dm:.6g} m (the inner race diameter d_m − D − P_d/2 "
                "must stay positive)"
            )
        for label, radius in (("inner_groove_radius", ri), ("outer_groove_radius", ro)):
            if radius <= D / 2:
                raise ValueError(
                    f"{label}={radius:.6g} m: it must exceed the ball radius D/2 = {D / 2:.6g} m "
                    f"(conformity r/D = {radius / D:.4g} must be > 0.5)"
                )
        if self.inner_race_diameter <= 0.0:
            raise ValueError(
                f"ball_diameter={D:.6g} m does not fit radially: the inner race diameter "
                f"d_m − D − P_d/2 = {self.inner_race_diameter:.6g} m must be > 0"
            )
        for label, radius in (("inner_groove_radius", ri), ("outer_groove_radius", ro)):
            if radius > MAX_CONFORMITY * D:
                raise ValueError(
                    f"{label}={radius:.6g} m: it must be at most {MAX_CONFORMITY:g}·D = "
                    f"{MAX_CONFORMITY * D:.6g} m (conformity r/D = {radius / D:.4g}; a groove "
                    "that flat no longer guides the ball)"
                )
        max_gap = 2.0 * self.groove_center_distance
        min_gap = -MAX_PRELOAD * D
        if not min_gap < pd < max_gap:
            raise ValueError(
                f"clearance={pd:.6g} m: it must lie in (−{MAX_PRELOAD:g}·D, 2A) = "
                f"({min_gap:.6g}, {max_gap:.6g}) m, where A = (f_i + f_o − 1)·D is the "
                "groove-centre distance (a preload interference beyond "
                f"{MAX_PRELOAD:g}·D would press every ball past the static load rating)"
            )
        z_max = self.max_balls
        if self.n_balls > z_max:
            allowed = f"allowed range [3, {z_max}]" if z_max >= 3 else "a bearing needs at least 3"
            raise ValueError(
                f"n_balls={self.n_balls}: only {z_max} balls of D={D:.6g} m fit around the "
                f"pitch circle d_m={dm:.6g} m ({allowed})"
            )
        if self.bore is not None:
            bore = v.positive("bore", self.bore, "m")
            if bore >= self.inner_race_diameter:
                raise ValueError(
                    f"bore={bore:.6g} m: it must be smaller than the inner race diameter "
                    f"{self.inner_race_diameter:.6g} m"
                )
        if self.outside_diameter is not None:
            od = v.positive("outside_diameter", self.outside_diameter, "m")
            if od <= self.outer_race_diameter:
                raise ValueError(
                    f"outside_diameter={od:.6g} m: it must exceed the outer race diameter "
                    f"{self.outer_race_diameter:.6g} m"
                )
        if self.width is not None:
            v.positive("width", self.width, "m")

    # --- derived geometry ---------------------------------------------------------------
    @property
    def ball_radius(self) -> float:
        """Ball radius D/2, m."""
        return 0.5 * self.ball_diameter

    @property
    def inner_race_diameter(self) -> float:
        """Diameter of the inner raceway at the groove bottom, d_i = d_m − D − P_d/2, m."""
        return self.pitch_diameter - self.ball_diameter - 0.5 * self.clearance

    @property
    def outer_race_diameter(self) -> float:
        """Diameter of the outer raceway at the groove bottom, d_o = d_m + D + P_d/2, m."""
        return self.pitch_diameter + self.ball_diameter + 0.5 * self.clearance

    @property
    def inner_conformity(self) -> float:
        """Inner groove conformity f_i = r_i / D, dimensionless (> 0.5; 0.52 is common).

        The thesis calls this 'osculation'.
        """
        return self.inner_groove_radius / self.ball_diameter

    @property
    def outer_conformity(self) -> float:
        """Outer groove conformity f_o = r_o / D, dimensionless (> 0.5)."""
        return self.outer_groove_radius / self.ball_diameter

    @property
    def inner_osculation(self) -> float:
        """Inner osculation D / (2 r_i) = 1/(2 f_i), dimensionless.

        < 1; 1 would be a perfectly conforming groove.
        """
        return 0.5 / self.inner_conformity

    @property
    def outer_osculation(self) -> float:
        """Outer osculation D / (2 r_o) = 1/(2 f_o), dimensionless."""
        return 0.5 / self.outer_conformity

    @property
    def total_conformity(self) -> float:
        """Total conformity B = f_i + f_o − 1, dimensionless (Harris eq. 2.6)."""
        return self.inner_conformity + self.outer_conformity - 1.0

    @property
    def groove_center_distance(self) -> float:
        """Groove-centre distance A = B·D, m (Harris eq. 2.7).

        The distance between the groove curvature centres in the unloaded, centred bearing.
        """
        return self.total_conformity * self.ball_diameter

    @property
    def free_contact_angle(self) -> float:
        """Free contact angle α₀ = arccos(1 − P_d / (2A)), rad (Harris eq. 2.10).

        The angle reached when the clearance is taken up axially; 0 for zero clearance or
        preload.
        """
        if self.clearance <= 0.0:
            return 0.0
        return math.acos(1.0 - self.clearance / (2.0 * self.groove_center_distance))

    @property
    def axial_play(self) -> float:
        """Free end play P_e = 2 A sin α₀, m (Harris eq. 2.12); 0 for zero clearance or preload."""
        return 2.0 * self.groove_center_distance * math.sin(self.free_contact_angle)

    @property
    def max_balls(self) -> int:
        """Largest ball count Z whose balls fit around the pitch circle without overlapping.

        The condition is d_m sin(π/Z) ≥ D.
        """
        return int(math.floor(math.pi / math.asin(self.ball_diameter / self.pitch_diameter)))

    @property
    def diameter_ratio(self) -> float:
        """γ = D cos α / d_m, dimensionless: the ratio that sets every kinematic frequency."""
        return self.ball_diameter * math.cos(self.contact_angle) / self.pitch_diameter

    @property
    def ball_mass(self) -> float:
        """Mass of one ball, ρ π D³ / 6, kg."""
        return self.material.density * math.pi * self.ball_diameter**3 / 6.0

    def label(self) -> str:
        """A short human label.

        Returns
        -------
        str
            :attr:`name` if set, otherwise Z, D and d_m (in mm).
        """
        return self.name or (
            f"Z={self.n_balls}, D={self.ball_diameter * 1e3:.3g} mm, "
            f"d_m={self.pitch_diameter * 1e3:.3g} mm"
        )
