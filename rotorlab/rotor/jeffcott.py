"""Closed forms: the Jeffcott (Laval) rotor and the overhung disc on a massless cantilever.

Both are teaching models and test oracles for the finite-element rotor in their limits.

Jeffcott rotor (thesis §3.1.3, eq. 3.46 corrected to m e ω² − F_y = m ÿ): a disc of mass m
with eccentricity e at mid-span of a massless shaft of stiffness k_s, carried by supports of
stiffness k_bx, k_by (total of both bearings, per direction; ∞ = rigid) in series with the
shaft, viscous damping c at the disc. Per direction, with k = (1/k_s + 1/k_b)⁻¹:

    X = m e Ω² / (k_x − mΩ² + icΩ),   Y = −i m e Ω² / (k_y − mΩ² + icΩ)

(u_x = Re(X e^{iΩt}); the unbalance points along +x at t = 0 and turns with Ω about +z).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from ..materials import STEEL


def shaft_stiffness_at(a: float, length: float, diameter: float,
                       youngs_modulus: float = STEEL.youngs_modulus) -> float:
    """Lateral stiffness of a simply supported, solid round shaft at a point of its span.

    Euler–Bernoulli: a point load at a from one support deflects the shaft there by
    F a²b²/(3EIL), so k_s = 3EIL/(a²b²) with b = L − a, I = πd⁴/64 (48EI/L³ at mid-span).

    Parameters
    ----------
    a : float
        Distance of the point from one support, m, strictly between the bearings,
        0 < a < ``length`` (at a bearing the shaft cannot deflect).
    length : float
        Span L between the supports, m.
    diameter : float
        Shaft diameter d, m, > 0.
    youngs_modulus : float, optional
        E, Pa; default that of :data:`rotorlab.materials.STEEL` (not checked).

    Returns
    -------
    float
        k_s, N/m.

    Raises
    ------
    ValueError
        If ``a`` is not finite or not in (0, length), or ``diameter`` ≤ 0.
    """
    if not (math.isfinite(a) and 0.0 < a < length):
        raise ValueError(f"disc position a={a * 1e3:.4g} mm: the disc must sit strictly between "
                         f"the bearings, 0 < a < L = {length * 1e3:.4g} mm (at a bearing the "
                         f"shaft cannot deflect)")
    if diameter <= 0.0:
        raise ValueError(f"shaft diameter={diameter * 1e3:.4g} mm: it must be > 0")
    b = length - a
    inertia = math.pi * diameter**4 / 64.0
    return 3.0 * youngs_modulus * inertia * length / (a**2 * b**2)


def support_stiffness_at(a: float, length: float, bearing_stiffness: float) -> float:
    """Stiffness that two equal bearings give at a point of the span.

    The light shaft moves at a point a from the first bearing by (b/L)·u_A + (a/L)·u_B under
    bearing deflections u_A, u_B, so the disc sees 1/k = (a² + b²)/(L² k_b) (2 k_b at
    mid-span), in series with the shaft.

    Parameters
    ----------
    a : float
        Distance from the first bearing, m (not checked; 0 ≤ a ≤ L is meant).
    length : float
        Span L, m.
    bearing_stiffness : float
        Stiffness k_b of each bearing, N/m, > 0; math.inf = rigid.

    Returns
    -------
    float
        k, N/m (math.inf for rigid bearings).

    Raises
    ------
    ValueError
        If ``bearing_stiffness`` ≤ 0.
    """
    if math.isinf(bearing_stiffness):
        return math.inf
    if bearing_stiffness <= 0.0:
        raise ValueError(f"bearing stiffness={bearing_stiffness:.4g} N/m: it must be > 0")
    b = length - a
    return bearing_stiffness * length**2 / (a**2 + b**2)


def _series(k_shaft: float, k_support: float) -> float:
    return k_shaft if math.isinf(k_support) else 1.0 / (1.0 / k_shaft + 1.0 / k_support)


@dataclass(frozen=True)
class JeffcottRotor:
    """Jeffcott rotor (module notes).

    Parameters
    ----------
    mass : float
        Disc mass m, kg, in [1e-21, 1e9].
    shaft_stiffness : float
        Shaft stiffness k_s at the disc, N/m, in [1e-15, 1e15].
    eccentricity : float
        Eccentricity e of the disc's mass centre, m, 0 or in [1e-28, 100]; default 1e-4.
    damping : float
        Viscous damping c at the disc, N·s/m, 0 or in [1e-15, 1e15]; default 0.
    support_stiffness_x, support_stiffness_y : float
        Stiffness of the supports (total of both bearings, per direction), N/m, in
        [1e-15, 1e15], or math.inf = rigid (the default).

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range.
    """

    mass: float
    shaft_stiffness: float
    eccentricity: float = 1e-4
    damping: float = 0.0
    support_stiffness_x: float = math.inf
    support_stiffness_y: float = math.inf

    def __post_init__(self):
        v.bounded("mass", self.mass, v.MAX_MASS, "kg", kind="positive")
        v.bounded("shaft_stiffness", self.shaft_stiffness, v.MAX_COEFFICIENT, "N/m",
                  kind="positive")
        v.bounded("eccentricity", self.eccentricity, v.MAX_LENGTH, "m")
        v.bounded("damping", self.damping, v.MAX_COEFFICIENT, "N·s/m")
        for name in ("support_stiffness_x", "support_stiffness_y"):
            value = v.positive_or_inf(name, getattr(self, name), "N/m")
            if math.isfinite(value):
                v.bounded(name, value, v.MAX_COEFFICIENT, "N/m", kind="positive")
            object.__setattr__(self, name, value)

    @classmethod
    def from_damping_ratio(cls, mass, shaft_stiffness, damping_ratio, **kw) -> JeffcottRotor:
        """A Jeffcott rotor with damping given as a ratio of critical.

        The damping is c = 2 ζ √(k_s m), ζ the ratio of the rotor on rigid supports.

        Parameters
        ----------
        mass : float
            Disc mass m, kg, in [1e-21, 1e9].
        shaft_stiffness : float
            k_s, N/m, in [1e-15, 1e15].
        damping_ratio : float
            ζ = c / (2√(k_s m)), dimensionless, 0 or in [1e-27, 1e3].
        **kw
            The other fields of :class:`JeffcottRotor` (``eccentricity``,
            ``support_stiffness_x``, ``support_stiffness_y``).

        Returns
        -------
        JeffcottRotor
            The rotor with ``damping`` set.

        Raises
        ------
        TypeError, ValueError
            If an argument has the wrong type or lies outside its range.
        """
        mass = v.bounded("mass", mass, v.MAX_MASS, "kg", kind="positive")
        shaft_stiffness = v.bounded("shaft_stiffness", shaft_stiffness, v.MAX_COEFFICIENT,
                                    "N/m", kind="positive")
        damping_ratio = v.bounded("damping_ratio", damping_ratio, 1e3)
        return cls(mass, shaft_stiffness,
                   damping=2.0 * damping_ratio * math.sqrt(shaft_stiffness * mass), **kw)

    @property
    def stiffness_x(self) -> float:
        """Effective stiffness in x, shaft and supports in series, N/m."""
        return _series(self.shaft_stiffness, self.support_stiffness_x)

    @property
    def stiffness_y(self) -> float:
        """Effective stiffness in y, shaft and supports in series, N/m."""
        return _series(self.shaft_stiffness, self.support_stiffness_y)

    @property
    def critical_speeds(self) -> tuple[float, float]:
        """Undamped critical speeds √(k_x/m), √(k_y/m), rad/s (equal when isotropic)."""
        return math.sqrt(self.stiffness_x / self.mass), math.sqrt(self.stiffness_y / self.mass)

    def damping_ratios(self) -> tuple[float, float]:
        """Damping ratios in each direction.

        Returns
        -------
        (zeta_x, zeta_y) : tuple of float
            ζ = c / (2√(k m)) with the effective stiffness k of each direction, dimensionless.
        """
        return tuple(self.damping / (2.0 * math.sqrt(k * self.mass))
                     for k in (self.stiffness_x, self.stiffness_y))

    def response(self, speed):
        """Complex amplitudes of the disc centre's unbalance response.

        X, Y of the module notes: u_x = Re(X e^{iΩt}), u_y = Re(Y e^{iΩt}).

        Parameters
        ----------
        speed : float or array_like
            Shaft speed Ω, rad/s, in [0, 1e7].

        Returns
        -------
        (X, Y) : tuple of complex or ndarray
            Complex amplitudes, m (0-peak), shaped like ``speed``.

        Raises
        ------
        ValueError
            If a speed lies outside [0, 1e7] rad/s, or an undamped rotor is asked for its
            response exactly at its critical speed (it has none; add damping or step around it).
        """
        w = v.real_array("speed", speed, "rad/s")
        if np.any(w < 0) or np.any(w > v.MAX_SPEED):
            bad = w[(w < 0) | (w > v.MAX_SPEED)].ravel()[0]
            raise ValueError(f"speed={bad:.6g} rad/s: it must lie in [0, {v.MAX_SPEED:g}] rad/s")
        f = self.mass * self.eccentricity * w**2
        dx = self.stiffness_x - self.mass * w**2 + 1j * self.damping * w
        dy = self.stiffness_y - self.mass * w**2 + 1j * self.damping * w
        # |k − mΩ²| at the rounding level of its terms: the speed is the critical speed in
        # floating point, and 1/(k − mΩ²) would be a number made of rounding errors
        rounding = 64 * np.finfo(float).eps
        level_x = rounding * (self.stiffness_x + self.mass * w**2)
        level_y = rounding * (self.stiffness_y + self.mass * w**2)
        if np.any(np.abs(dx) <= level_x) or np.any(np.abs(dy) <= level_y):
            raise ValueError("an undamped Jeffcott rotor has no steady response exactly at its "
                             "critical speed; add damping or step around it")
        return f / dx, -1j * f / dy

    def amplitude(self, speed):
        """0-peak amplitudes of the disc centre.

        Parameters
        ----------
        speed : float or array_like
            Shaft speed Ω, rad/s, in [0, 1e7].

        Returns
        -------
        (abs_X, abs_Y) : tuple of float or ndarray
            |X|, |Y|, m.
        """
        x, y = self.response(speed)
        return np.abs(x), np.abs(y)

    def phase(self, speed):
        """Phase lag of x behind the unbalance.

        Parameters
        ----------
        speed : float or array_like
            Shaft speed Ω, rad/s, in [0, 1e7].

        Returns
        -------
        float or ndarray
            Lag, rad, in [0, π] (π/2 at the critical speed).
        """
        x, _ = self.response(speed)
        return -np.angle(x)

    def orbit(self, speed: float, n_points: int = 121):
        """Path of the disc centre over one revolution.

        Parameters
        ----------
        speed : float
            Shaft speed Ω, rad/s, 0 or in [1e-23, 1e7].
        n_points : int, optional
            Points along the revolution, in [2, 1000000]; default 121.

        Returns
        -------
        (x, y) : tuple of ndarray
            (n_points,) coordinates of the disc centre, m.
        """
        speed = v.speed("speed", speed)
        n_points = v.integer("n_points", n_points, 2, 1_000_000)
        x, y = self.response(speed)
        t = np.linspace(0.0, 2.0 * math.pi, n_points)
        e = np.exp(1j * t)
        return np.real(x * e), np.real(y * e)

    def whirl(self, speed) -> np.ndarray:
        """Whirl direction of the orbit, from r± = |X ± iY|/2.

        Parameters
        ----------
        speed : float or array_like
            Shaft speed Ω, rad/s, in [0, 1e7].

        Returns
        -------
        ndarray
            +1 forward, −1 backward, 0 straight line.
        """
        x, y = self.response(speed)
        return np.sign(np.round(np.abs(x + 1j * y) - np.abs(x - 1j * y), 300))

    def transmitted_force(self, speed):
        """Amplitudes of the dynamic force the supports transmit to ground in x and y.

        The series spring k_x u plus the disc damper cΩu (both act between disc and ground).

        Parameters
        ----------
        speed : float or array_like
            Shaft speed Ω, rad/s, in [0, 1e7].

        Returns
        -------
        (F_x, F_y) : tuple of float or ndarray
            0-peak force amplitudes, N.
        """
        x, y = self.response(speed)
        w = np.asarray(speed, dtype=float)
        return (np.abs((self.stiffness_x + 1j * self.damping * w) * x),
                np.abs((self.stiffness_y + 1j * self.damping * w) * y))


@dataclass(frozen=True)
class OverhungDisc:
    """A rigid disc at the free end of a massless cantilever (clamped at the other end).

    Tip flexibility (Euler–Bernoulli): [[L³/3EI, L²/2EI], [L²/2EI, L/EI]] on (force, moment)
    → (deflection, slope). With a whirl e^{iωt} (ω > 0 forward, ω < 0 backward) the
    gyroscopic moment adds Iₚ Ω ω to the rotational stiffness, so the natural frequencies are
    the real roots of the quartic

        (k₁₁ − mω²)(k₂₂ − I_d ω² + Iₚ Ω ω) − k₁₂² = 0.

    Parameters
    ----------
    length : float
        Cantilever length L, m, in [1e-6, 100].
    bending_stiffness : float
        EI, N·m², in [1e-15, 1e15].
    mass : float
        Disc mass m, kg, in [1e-21, 1e9].
    polar_inertia : float
        Polar inertia Iₚ, kg·m², 0 or in [1e-21, 1e9].
    diametral_inertia : float
        Diametral inertia I_d, kg·m², in [1e-21, 1e9].

    Raises
    ------
    TypeError, ValueError
        If a field has the wrong type or lies outside its range.
    """

    length: float
    bending_stiffness: float
    mass: float
    polar_inertia: float
    diametral_inertia: float

    def __post_init__(self):
        v.in_range("length", v.positive("length", self.length, "m"), 1e-6, v.MAX_LENGTH, "m")
        v.bounded("bending_stiffness", self.bending_stiffness, v.MAX_COEFFICIENT, "N·m²",
                  kind="positive")
        v.bounded("mass", self.mass, v.MAX_MASS, "kg", kind="positive")
        v.bounded("polar_inertia", self.polar_inertia, v.MAX_INERTIA, "kg·m²")
        v.bounded("diametral_inertia", self.diametral_inertia, v.MAX_INERTIA, "kg·m²",
                  kind="positive")

    @property
    def stiffness(self) -> np.ndarray:
        """Tip stiffness matrix [[k₁₁, k₁₂], [k₁₂, k₂₂]] on (deflection, slope).

        Units N/m, N/rad and N·m/rad (the inverse of the tip flexibility).
        """
        L, EI = self.length, self.bending_stiffness
        flex = np.array([[L**3 / 3.0, L**2 / 2.0], [L**2 / 2.0, L]]) / EI
        return np.linalg.inv(flex)

    def frequencies(self, speed: float):
        """Natural frequencies at one spin speed.

        Parameters
        ----------
        speed : float
            Spin speed Ω, rad/s, 0 or in [1e-23, 1e7].

        Returns
        -------
        forward : ndarray
            Forward whirl frequencies, rad/s, ascending (two of them).
        backward : ndarray
            Backward whirl frequencies (as positive numbers), rad/s, ascending (two of them).
        """
        speed = v.speed("speed", speed)
        (k11, k12), (_, k22) = self.stiffness
        m, ip, i_d = self.mass, self.polar_inertia, self.diametral_inertia
        # expand (k11 − m w²)(k22 − Id w² + Ip S w) − k12² in powers of w
        coeffs = [m * i_d, -m * ip * speed, -(m * k22 + i_d * k11), ip * speed * k11,
                  k11 * k22 - k12**2]
        roots = np.roots(coeffs)
        real = np.sort(roots[np.abs(roots.imag) <= 1e-9 * np.abs(roots).max()].real)
        return np.sort(real[real > 0]), np.sort(-real[real < 0])

    def frequencies_hz(self, speeds) -> tuple[np.ndarray, np.ndarray]:
        """The closed form's Campbell diagram: :meth:`frequencies` at each of ``speeds``.

        Parameters
        ----------
        speeds : float or array_like
            Spin speeds, rad/s, each in [0, 1e7]; a number or a 1-D array.

        Returns
        -------
        forward_hz, backward_hz : ndarray
            (n_speeds, 2), Hz, the two forward and the two backward whirl frequencies at each
            speed, ascending. The quartic of a clamped cantilever has two real roots of each sign
            at every speed; a root the solver returns as complex (two nearly coincident roots, by
            rounding) is NaN, so each row keeps its shape.

        Raises
        ------
        TypeError, ValueError
            If ``speeds`` is not a number or a 1-D array of finite speeds in [0, 1e7] rad/s.
        """
        w = np.atleast_1d(v.real_array("speeds", speeds, "rad/s"))
        if w.ndim != 1:
            raise ValueError(f"speeds must be a number or a 1-D array, got shape {w.shape}")
        outside = w[(w < 0.0) | (w > v.MAX_SPEED)]
        if outside.size:
            raise ValueError(f"speeds contains {outside[0]:.6g} rad/s: every speed must lie in "
                             f"[0, {v.MAX_SPEED:g}] rad/s")
        forward = np.full((w.size, 2), np.nan)
        backward = np.full((w.size, 2), np.nan)
        for j, speed in enumerate(w):
            fw, bw = self.frequencies(float(speed))
            forward[j, : min(2, fw.size)] = fw[:2] / (2.0 * math.pi)
            backward[j, : min(2, bw.size)] = bw[:2] / (2.0 * math.pi)
        return forward, backward
