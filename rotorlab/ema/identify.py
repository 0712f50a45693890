"""Modal identification from FRFs: peak picking, the circle fit (Kennedy–Pancu) and a
least-squares complex-frequency estimator (LSCF, the family of PolyMAX) with its stabilisation
diagram, whose mode shapes come from a least-squares frequency-domain fit (LSFD).

Conventions (those of :func:`rotorlab.frf`, the e^(iωt) convention):

* An FRF set is ``values`` (n_points, n_f), complex, one row per response point (or per
  excitation point of a roving hammer), at ``frequency_hz`` (n_f,), of one ``kind``:
  receptance α (m/N), mobility iωα or inertance −ω²α.
* A mode r has the pole λ_r = −ζ_r ω_r + iω_r√(1 − ζ_r²) (rad/s); ``frequency_hz`` is the
  undamped natural frequency ω_r/2π and ``damping_ratio`` the viscous ζ_r.
* ``shapes`` are **modal constants** A_jr (1/kg = m/(N·s²)): near mode r the receptance of
  row j is α_j(ω) ≈ A_jr / (ω_r² − ω² + 2iζ_r ω_r ω). In the pole–residue form
  α_j = Σ_r [R_jr/(iω − λ_r) + R̄_jr/(iω − λ̄_r)], A_jr = 2iω_dr R_jr with ω_dr = Im λ_r.
  For a proportionally damped structure with mass-normalised modes φ_r and the force at
  DOF k, A_jr = φ_jr φ_kr: real, and the point FRF gives φ_kr = √A_kr. In general A_jr is
  complex; any column is a mode shape up to a complex factor (the MAC does not see it).

References: Ewins, *Modal Testing* (2000), §4.3 (peak picking, the circle fit) and §4.4
(residuals); Guillaume, Verboven, Vanlanduit, Van der Auweraer & Peeters, "A poly-reference
implementation of the least-squares complex frequency-domain estimator", IMAC XXI (2003);
Peeters, Van der Auweraer, Guillaume & Leuridan, "The PolyMAX frequency-domain method",
Shock and Vibration 11 (2004).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla

from .. import _validate as v
from .._blas import single_threaded_blas

__all__ = [
    "KINDS",
    "IdentifiedModes",
    "StabilisationDiagram",
    "circle_fit",
    "lscf",
    "lsfd",
    "peak_picking",
]

#: The forms of an FRF: receptance x/F, mobility v/F = iω x/F, inertance a/F = −ω² x/F.
KINDS = ("receptance", "mobility", "inertance")
#: The power of iω that takes a receptance to each form.
_POWER = {"receptance": 0, "mobility": 1, "inertance": 2}
#: Fewest frequency lines in a band, per method: peak picking needs a line either side of a
#: peak; the circle fit needs a resonance with two lines either side of it (its angle sweep
#: rate has a maximum inside) for its three-parameter angle law; LSCF needs at least one
#: line per polynomial coefficient (see :func:`lscf` for its bound through ``max_order``).
_MIN_LINES = {"peak_picking": 3, "circle_fit": 6, "lscf": 4, "lsfd": 2}
#: The circle fit refuses a band whose Nyquist plot sweeps less than this angle around its
#: circle (rad): a mode's circle sweeps 180° over its half-power band alone, so a smaller
#: sweep is the skirt of a mode outside the band.
_MIN_SWEEP = 0.5 * math.pi


@dataclass(frozen=True)
class IdentifiedModes:
    """Modes identified from a set of FRFs.

    Attributes
    ----------
    frequency_hz : ndarray
        (n_modes,) undamped natural frequencies ω_r/2π, Hz, ascending.
    damping_ratio : ndarray
        (n_modes,) viscous damping ratios ζ_r, in (0, 1).
    shapes : ndarray
        (n_points, n_modes) complex modal constants A_jr, 1/kg (see the module docstring: the
        receptance near mode r is A_jr/(ω_r² − ω² + 2iζ_r ω_r ω); φ_jr φ_kr for real
        mass-normalised modes and the force at DOF k).
    method : str
        "peak_picking", "circle_fit", "lscf" or "lsfd".
    band : tuple of float
        (low, high), Hz: the band the modes were identified in.
    kind : str, optional
        The form of the FRFs they were identified from (default "receptance"); the modal
        constants are those of the receptance whatever the form.
    upper_residual : ndarray or None, optional
        (n_points,) receptance residual of the modes above the band, m/N (a constant: their
        stiffness line), or None where the method fits none.
    lower_residual : ndarray or None, optional
        (n_points,) residual of the modes below the band, 1/kg: the receptance holds
        −lower_residual/ω² (their mass line; rigid-body modes' Σ φ_j φ_k), or None.
    """

    frequency_hz: np.ndarray
    damping_ratio: np.ndarray
    shapes: np.ndarray
    method: str
    band: tuple
    kind: str = "receptance"
    upper_residual: np.ndarray | None = None
    lower_residual: np.ndarray | None = None

    def __post_init__(self):
        f = np.atleast_1d(v.real_array("frequency_hz", self.frequency_hz, "Hz"))
        z = np.atleast_1d(v.real_array("damping_ratio", self.damping_ratio))
        a = np.asarray(self.shapes, dtype=complex)
        if a.ndim == 1:
            a = a[:, None]
        if f.ndim != 1 or z.shape != f.shape or a.ndim != 2 or a.shape[1] != f.size:
            raise ValueError(f"frequency_hz {f.shape}, damping_ratio {z.shape} and shapes "
                             f"{a.shape} disagree: they must be (n_modes,), (n_modes,) and "
                             "(n_points, n_modes)")
        if np.any(f <= 0.0) or np.any((z <= 0.0) | (z >= 1.0)):
            raise ValueError("every frequency_hz must be > 0 and every damping_ratio in (0, 1)")
        v.choice("kind", self.kind, KINDS)
        object.__setattr__(self, "frequency_hz", f)
        object.__setattr__(self, "damping_ratio", z)
        object.__setattr__(self, "shapes", a)
        object.__setattr__(self, "band", tuple(float(x) for x in self.band))
        for name in ("upper_residual", "lower_residual"):
            res = getattr(self, name)
            if res is not None:
                res = np.asarray(res, dtype=float)
                if res.shape != (a.shape[0],):
                    raise ValueError(f"{name} has shape {res.shape}: it must be "
                                     f"(n_points,) = ({a.shape[0]},)")
                object.__setattr__(self, name, res)

    @property
    def n_modes(self) -> int:
        """Number of modes."""
        return int(self.frequency_hz.size)

    @property
    def poles(self) -> np.ndarray:
        """(n_modes,) poles λ_r = −ζ_r ω_r + iω_r√(1 − ζ_r²), rad/s."""
        w = 2.0 * math.pi * self.frequency_hz
        z = self.damping_ratio
        return -z * w + 1j * w * np.sqrt(1.0 - z * z)

    def frf(self, frequency_hz, kind: str = "receptance") -> np.ndarray:
        """The FRFs these modes (and residuals) synthesise.

        Parameters
        ----------
        frequency_hz : array_like
            (n_f,) frequencies, Hz, each > 0 where a lower residual is held (it is infinite
            at 0 Hz), else ≥ 0.
        kind : {"receptance", "mobility", "inertance"}, optional
            Form of the FRFs returned (default "receptance").

        Returns
        -------
        ndarray
            (n_points, n_f) complex FRFs: Σ_r [R_jr/(iω − λ_r) + R̄_jr/(iω − λ̄_r)] plus the
            residuals, times (iω)^p for the form (p = 0, 1, 2).

        Raises
        ------
        ValueError
            If a frequency is negative or not finite (or 0 Hz with a lower residual), or
            ``kind`` is not one of the three forms.
        """
        v.choice("kind", kind, KINDS)
        f = np.atleast_1d(v.real_array("frequency_hz", frequency_hz, "Hz"))
        if f.ndim != 1 or np.any(f < 0.0):
            raise ValueError("frequency_hz must be a 1-D array of frequencies ≥ 0 Hz")
        if self.lower_residual is not None and np.any(f == 0.0):
            raise ValueError("frequency_hz contains 0 Hz, where the lower residual "
                             "−lower_residual/ω² is infinite: leave 0 Hz out")
        iw = 2j * math.pi * f[:, None]
        lam = self.poles
        residue = self.shapes / (2j * lam.imag)
        h = (1.0 / (iw - lam)) @ residue.T + (1.0 / (iw - lam.conj())) @ residue.conj().T
        if self.upper_residual is not None:
            h = h + self.upper_residual
        if self.lower_residual is not None:
            h = h + self.lower_residual / iw**2
        return (h * iw ** _POWER[kind]).T


@dataclass(frozen=True)
class StabilisationDiagram:
    """The poles an LSCF estimator finds at increasing model orders, made by :func:`lscf`.

    One entry per physical pole (a decaying pole whose damped frequency lies in the band;
    each mode shows once, its conjugate left out), flat over the orders: plot
    ``frequency_hz`` against ``order`` coloured by ``status``.

    Attributes
    ----------
    orders : ndarray
        (n_orders,) the model orders (degrees of the common denominator, one pole each)
        solved: 1, 2, …, max_order.
    order : ndarray
        (n_poles,) the order each pole was found at.
    poles : ndarray
        (n_poles,) complex poles λ, rad/s.
    frequency_hz : ndarray
        (n_poles,) undamped natural frequencies |λ|/2π, Hz.
    damping_ratio : ndarray
        (n_poles,) damping ratios −Re λ/|λ|.
    shapes : ndarray
        (n_points, n_poles) complex modal constants of each pole, 1/kg, from the LSFD fit of
        all the poles of its order (with the residuals).
    stable_frequency, stable_damping, stable_shape : ndarray
        (n_poles,) bool: the pole matches the nearest pole (in frequency) of the previous
        order within ``frequency_tol`` in frequency, within ``damping_tol`` in damping ratio,
        and with a MAC of at least ``min_mac`` between their shapes (all False at the first
        order).
    stable_run : ndarray
        (n_poles,) int: over how many consecutive order steps, up to this one, the pole has
        been stable in all three (0: not stable in all three at this order).
    band : tuple of float
        (low, high), Hz.
    kind : str
        The form of the FRFs.
    frequency_tol, damping_tol, min_mac : float
        The stability criteria.
    residuals : bool
        Whether the LSFD fits hold upper and lower residuals.
    data_frequency_hz : ndarray
        (n_lines,) the frequency lines of the band, Hz.
    data_values : ndarray
        (n_points, n_lines) the FRFs on them: what :meth:`select` and :meth:`identify_modes`
        fit the shapes to.
    """

    orders: np.ndarray
    order: np.ndarray
    poles: np.ndarray
    frequency_hz: np.ndarray
    damping_ratio: np.ndarray
    shapes: np.ndarray
    stable_frequency: np.ndarray
    stable_damping: np.ndarray
    stable_shape: np.ndarray
    stable_run: np.ndarray
    band: tuple
    kind: str
    frequency_tol: float
    damping_tol: float
    min_mac: float
    residuals: bool
    data_frequency_hz: np.ndarray = field(repr=False)
    data_values: np.ndarray = field(repr=False)

    def __repr__(self) -> str:
        return (f"StabilisationDiagram(band={self.band} Hz, kind={self.kind!r}, orders "
                f"{int(self.orders[0])}–{int(self.orders[-1])}, {self.order.size} poles, "
                f"{int(self.stable.sum())} stable in frequency, damping and shape)")

    @property
    def stable(self) -> np.ndarray:
        """(n_poles,) bool: stable in frequency, damping and shape."""
        return self.stable_frequency & self.stable_damping & self.stable_shape

    @property
    def status(self) -> np.ndarray:
        """(n_poles,) one-letter codes of the usual diagram: "s" stable in all three, "d" in
        frequency and damping, "v" in frequency and shape (vector), "f" in frequency only,
        "o" in none."""
        code = np.full(self.order.shape, "o", dtype="<U1")
        code[self.stable_frequency] = "f"
        code[self.stable_frequency & self.stable_shape] = "v"
        code[self.stable_frequency & self.stable_damping] = "d"
        code[self.stable] = "s"
        return code

    def _at_order(self, order) -> tuple[int, np.ndarray]:
        """The order asked (default the highest) and the indices of its poles."""
        if order is None:
            order = int(self.orders[-1])
        order = v.integer("order", order)
        if order not in set(self.orders.tolist()):
            raise ValueError(f"order={order}: it must be one of the orders solved, "
                             f"{self.orders.tolist()}")
        return order, np.flatnonzero(self.order == order)

    def select(self, frequency_hz, *, order=None) -> IdentifiedModes:
        """The modes whose stable poles lie nearest given frequencies, with their shapes.

        Parameters
        ----------
        frequency_hz : float or array_like
            Approximate natural frequencies of the modes wanted, Hz (read off the diagram).
        order : int, optional
            The order whose poles are taken (default: the highest).

        Returns
        -------
        IdentifiedModes
            One mode per frequency asked, the fully stable pole ("s") of that order nearest
            to it, sorted by frequency; shapes and residuals from one LSFD fit of these poles
            to the band's FRFs (method "lscf").

        Raises
        ------
        ValueError
            If ``order`` was not solved, or a frequency has no fully stable pole within 10 %
            of it at that order, or two frequencies pick the same pole.
        """
        order, idx = self._at_order(order)
        want = np.atleast_1d(v.real_array("frequency_hz", frequency_hz, "Hz", positive_only=True))
        if want.ndim != 1:
            raise ValueError("frequency_hz must be one frequency or a 1-D array of them")
        cand = idx[self.stable[idx]]
        if cand.size == 0:
            raise ValueError(f"order={order}: no pole is stable in frequency, damping and shape "
                             f"at this order in band={self.band} Hz; choose another order or "
                             "band")
        pick = cand[np.argmin(np.abs(self.frequency_hz[cand][None, :] - want[:, None]), axis=1)]
        far = np.abs(self.frequency_hz[pick] - want) > 0.1 * want
        if np.any(far):
            i = int(np.argmax(far))
            raise ValueError(f"frequency_hz={want[i]:.6g} Hz: no stable pole within 10 % of it "
                             f"at order {order}; the stable poles there are at "
                             f"{np.round(self.frequency_hz[cand], 3).tolist()} Hz")
        if np.unique(pick).size != pick.size:
            raise ValueError(f"frequency_hz={want.tolist()}: two of them pick the same pole "
                             f"(the stable poles at order {order} are at "
                             f"{np.round(self.frequency_hz[cand], 3).tolist()} Hz)")
        return self._fit(self.poles[pick])

    def identify_modes(self, *, order=None, min_stable_orders: int = 3,
                       max_damping: float = 0.2) -> IdentifiedModes:
        """The modes of the diagram, chosen automatically.

        A pole of the chosen order is a mode when it has been stable in frequency, damping
        and shape over at least ``min_stable_orders`` consecutive order steps and its damping
        ratio is at most ``max_damping`` (a structure's modes are lightly damped; the
        computational poles that model the noise and the out-of-band modes wander from
        order to order or are heavily damped).

        Parameters
        ----------
        order : int, optional
            The order whose poles are taken (default: the highest).
        min_stable_orders : int, optional
            Consecutive stable order steps required, in [1, 10000]; default 3.
        max_damping : float, optional
            Largest damping ratio of a mode, in (0, 1); default 0.2.

        Returns
        -------
        IdentifiedModes
            The modes, sorted by frequency; shapes and residuals from one LSFD fit of their
            poles to the band's FRFs (method "lscf").

        Raises
        ------
        ValueError
            If an argument is out of range, or no pole meets the criteria (naming the band:
            it may hold no mode, or the order is too low).
        """
        order, idx = self._at_order(order)
        runs = v.iterations("min_stable_orders", min_stable_orders)
        zmax = v.in_range("max_damping", max_damping, 0.0, 1.0, low_open=True, high_open=True)
        keep = idx[(self.stable_run[idx] >= runs) & (self.damping_ratio[idx] <= zmax)]
        if keep.size == 0:
            raise ValueError(f"band={self.band} Hz: no pole at order {order} has been stable in "
                             f"frequency, damping and shape over {runs} consecutive orders with "
                             f"a damping ratio ≤ {zmax:g}: the band may hold no mode, or "
                             "max_order is too low for it")
        return self._fit(self.poles[keep])

    def _fit(self, lam: np.ndarray) -> IdentifiedModes:
        lam = lam[np.argsort(np.abs(lam))]
        pos = self.data_frequency_hz > 0.0  # the lower residual is infinite at 0 Hz
        w = 2.0 * math.pi * self.data_frequency_hz[pos]
        a, ur, lr = _lsfd(w, self.data_values[:, pos], lam, _POWER[self.kind], self.residuals)
        wn = np.abs(lam)
        return IdentifiedModes(wn / (2.0 * math.pi), -lam.real / wn, a, "lscf", self.band,
                               self.kind, ur, lr)


# ----------------------------------------------------------------------------- validation


def _check_frf(frequency_hz, values, kind) -> tuple[np.ndarray, np.ndarray, int]:
    """Frequencies (n_f,) strictly increasing in [0, MAX_FREQUENCY], values (n_points, n_f)."""
    v.choice("kind", kind, KINDS)
    f = v.real_array("frequency_hz", frequency_hz, "Hz")
    if f.ndim != 1 or f.size < 2:
        raise ValueError(f"frequency_hz has shape {f.shape}: it must be a 1-D array of at least "
                         "2 frequencies, Hz")
    if f[0] < 0.0 or f[-1] > v.MAX_FREQUENCY:
        raise ValueError(f"frequency_hz spans [{f[0]:.6g}, {f[-1]:.6g}] Hz: every frequency must "
                         f"lie in [0, {v.MAX_FREQUENCY:.6g}] Hz")
    if np.any(np.diff(f) <= 0.0):
        raise ValueError("frequency_hz must increase strictly (one FRF value per frequency line)")
    h = v.complex_array("values", values).astype(complex)
    if h.ndim == 1:
        h = h[None, :]
    if h.ndim != 2 or h.shape[1] != f.size or h.shape[0] == 0:
        raise ValueError(f"values has shape {np.shape(values)}: it must be (n_points, n_f) with "
                         f"n_f = len(frequency_hz) = {f.size} (or (n_f,) for one FRF)")
    return f, h, _POWER[kind]


def _check_band(f: np.ndarray, band, method: str, *, positive: bool = False):
    """The band as floats and the mask of its lines (``positive``: 0 Hz left out), refusing a
    band outside the data or one with too few lines for ``method``."""
    if band is None:
        lo, hi = float(f[0]), float(f[-1])
    else:
        if isinstance(band, str) or not hasattr(band, "__len__") or len(band) != 2:
            raise TypeError(f"band must be a pair (low, high) of frequencies in Hz, got "
                            f"{band!r:.80}")
        lo = v.non_negative("band[0]", band[0], "Hz")
        hi = v.non_negative("band[1]", band[1], "Hz")
        if hi <= lo:
            raise ValueError(f"band=({lo:.6g}, {hi:.6g}) Hz: its upper end must exceed its "
                             "lower end")
        slack = 1e-9 * (f[-1] - f[0])
        if lo < f[0] - slack or hi > f[-1] + slack:
            raise ValueError(f"band=({lo:.6g}, {hi:.6g}) Hz: it must lie within the data's "
                             f"frequency range [{f[0]:.6g}, {f[-1]:.6g}] Hz")
    mask = (f >= lo) & (f <= hi)
    if positive:
        mask &= f > 0.0
    n = int(mask.sum())
    need = _MIN_LINES[method]
    if n < need:
        df = float(np.median(np.diff(f)))
        raise ValueError(f"band=({lo:.6g}, {hi:.6g}) Hz holds {n} frequency line(s) of the data "
                         f"(spacing {df:.3g} Hz): {method} needs at least {need}; widen the band")
    return (lo, hi), mask


def _nonzero(h: np.ndarray, band) -> float:
    """The largest magnitude of the band's FRFs (their scale), refusing all-zero data."""
    top = float(np.abs(h).max())
    if top == 0.0:
        raise ValueError(f"values are zero everywhere in band=({band[0]:.6g}, {band[1]:.6g}) Hz: "
                         "no response to identify")
    return top


# ----------------------------------------------------------------------------- peak picking


def peak_picking(frequency_hz, values, band=None, n_modes=None, *,
                 kind: str = "receptance") -> IdentifiedModes:
    """Modes from the peaks of the FRF magnitude, damping from the half-power bandwidth.

    The peaks are those of the mean square receptance over the rows, ⟨|α_j|²⟩ (a mode shows
    unless every row sits at its node); a peak counts when it rises at least a factor 2
    (half power) above the lowest point on each side before a higher peak, so that both
    its half-power points exist. Around each, the lines above half power are fitted with
    the single-mode form, which is exact there for one mode: 1/⟨|α|²⟩ ∝ (ω_r² − ω²)² +
    (2ζω_r ω)², a quadratic in ω², whose coefficients give ω_r and ζ. ζ is the half-power
    bandwidth of that interpolant: the mobility |iωα| falls to 1/√2 of its peak (at ω_r)
    at ω_1,2 = ω_r(√(1 + ζ²) ∓ ζ), so ζ = (ω_2 − ω_1)/(2ω_r) exactly — reading ω_1,2 between
    the lines rather than at them removes the frequency resolution from the estimate. The
    modal constants are the least-squares fit of A_j/(ω_r² − ω² + 2iζω_r ω) to each row over
    the same lines.

    Sound for well-separated, lightly damped modes only: a neighbour within a few
    bandwidths shifts the peak and widens it (use :func:`lscf` for close modes).

    Parameters
    ----------
    frequency_hz : array_like
        (n_f,) frequency lines, Hz, strictly increasing, in [0, 1e7].
    values : array_like
        (n_points, n_f) complex FRFs of the form ``kind`` (or (n_f,) for one).
    band : (float, float), optional
        (low, high) band to search, Hz, within the data's range, at least 3 lines; default
        the whole range.
    n_modes : int, optional
        Keep the ``n_modes`` highest peaks, in [1, 10000] (default: every peak that counts).
    kind : {"receptance", "mobility", "inertance"}, optional
        Form of ``values`` (default "receptance").

    Returns
    -------
    IdentifiedModes
        Method "peak_picking", no residuals, modes sorted by frequency.

    Raises
    ------
    TypeError
        If an argument has the wrong type.
    ValueError
        If an argument is out of range, the band lies outside the data or has too few lines,
        the band holds no peak (naming it), or fewer than ``n_modes`` peaks.
    """
    # imported here: scipy.signal (with scipy.stats) costs 0.6 s, which lscf need not pay
    from scipy.signal import find_peaks

    f, h, p = _check_frf(frequency_hz, values, kind)
    if n_modes is not None:
        n_modes = v.iterations("n_modes", n_modes)
    band, mask = _check_band(f, band, "peak_picking", positive=p > 0)
    w = 2.0 * math.pi * f[mask]
    alpha = h[:, mask] / (1j * w) ** p
    alpha = alpha / _nonzero(alpha, band)
    g2 = np.mean(np.abs(alpha) ** 2, axis=0)
    # log scale: a prominence of ln 2 is a drop to half power on both sides
    with np.errstate(divide="ignore"):
        peaks, props = find_peaks(np.log(g2), prominence=math.log(2.0))
    if peaks.size == 0:
        raise ValueError(f"band=({band[0]:.6g}, {band[1]:.6g}) Hz: no mode in it: no peak of the "
                         "FRF magnitude rises to twice the power of its surroundings on both "
                         "sides within the band (a mode needs both half-power points inside)")
    if n_modes is not None:
        if peaks.size < n_modes:
            raise ValueError(f"n_modes={n_modes}: band=({band[0]:.6g}, {band[1]:.6g}) Hz holds "
                             f"only {peaks.size} peak(s) with both half-power points, at "
                             f"{np.round(f[mask][peaks], 3).tolist()} Hz")
        peaks = np.sort(peaks[np.argsort(g2[peaks])[::-1][:n_modes]])
    wn = np.empty(peaks.size)
    zeta = np.empty(peaks.size)
    shapes = np.empty((h.shape[0], peaks.size), dtype=complex)
    for i, k in enumerate(peaks):  # a loop over the few peaks, not over samples
        half = g2 < 0.5 * g2[k]
        left = np.flatnonzero(half[:k])[-1]  # the last line below half power on each side
        right = k + np.flatnonzero(half[k:])[0]
        lines = np.arange(min(left + 1, k - 1), max(right, k + 2))
        wn[i], zeta[i] = _sdof_magnitude_fit(w[lines], g2[lines], w[k])
        if not (w[lines[0]] <= wn[i] <= w[lines[-1]] and 0.0 < zeta[i] < 1.0 / math.sqrt(2.0)):
            # the quadratic of a noisy peak is not that of a mode: the textbook reading,
            # half-power points by linear interpolation between the lines (they exist: the
            # peak's prominence is at least half power)
            w1 = np.interp(0.5 * g2[k], g2[left:left + 2], w[left:left + 2])
            w2 = np.interp(0.5 * g2[k], g2[right - 1:right + 1][::-1], w[right - 1:right + 1][::-1])
            wn[i] = math.sqrt(w1 * w2)
            zeta[i] = (w2 - w1) / (2.0 * wn[i])
        den = wn[i] ** 2 - w[lines] ** 2 + 2j * zeta[i] * wn[i] * w[lines]
        basis = 1.0 / den
        shapes[:, i] = alpha[:, lines] @ basis.conj() / np.vdot(basis, basis).real
    shapes *= _nonzero(h[:, mask] / (1j * w) ** p, band)
    return IdentifiedModes(wn / (2.0 * math.pi), zeta, shapes, "peak_picking", band, kind)


def _sdof_magnitude_fit(w: np.ndarray, g2: np.ndarray, w_peak: float) -> tuple[float, float]:
    """ω_r and ζ from the lines of one peak: 1/|α|² = c(q² − 2ω_r²(1 − 2ζ²)q + ω_r⁴), q = ω²,
    fitted by weighted least squares (NaN when the quadratic is not one of a mode)."""
    q = (w / w_peak) ** 2  # scaled for conditioning
    c2, c1, c0 = np.polyfit(q, 1.0 / g2, 2, w=g2)  # weights: relative error of 1/g2
    if c2 > 0.0 and c0 > 0.0:
        wn2 = math.sqrt(c0 / c2)  # (ω_r/ω_peak)²
        z2 = 0.5 * (1.0 + c1 / (2.0 * c2 * wn2))
        if z2 > 0.0:
            return w_peak * math.sqrt(wn2), math.sqrt(z2)
    return math.nan, math.nan


# ----------------------------------------------------------------------------- circle fit


def circle_fit(frequency_hz, values, band, *, kind: str = "receptance") -> IdentifiedModes:
    """One well-separated mode by the circle fit (Kennedy–Pancu).

    The FRFs are taken as mobility Y = iωα, whose Nyquist plot is an exact circle for one
    viscously damped mode (the receptance's only for hysteretic damping; Ewins §4.3.2):
    Y = A/(2ζω_r) · 1/(1 − ix), x = (ω_r² − ω²)/(2ζω_r ω), a circle through the origin of
    diameter |A|/(2ζω_r) whose radius to the point at ω turns by ψ = 2 arctan x from the
    radius to the resonance point. Steps, on the row of the largest response:

    1. a least-squares circle (Kåsa's algebraic fit) through the band's points;
    2. ω_r where the angle sweeps fastest against ln ω — exactly at ω_r, since
       dψ/d(ln ω) = −2 cosh u / (ζ(1 + sinh²u/ζ²)), u = ln(ω/ω_r), is even in u (against
       ω itself the maximum lies ζ²/2 low);
    3. ζ from the angles θ_a, θ_b of points above and below, ζ = (ω_a² − ω_b²) /
       (2ω_r(ω_a tan(θ_a/2) + ω_b tan(θ_b/2))), the median over all pairs;
    4. ω_r, ζ and the resonance angle refined together by least squares on the angle law
       tan(ψ/2) = −sinh(u)/ζ at every point (the law step 3 applies to two).

    The modal constant of each row is its circle's diameter and orientation: the
    least-squares fit Y_j = A_j iω/(ω_r² − ω² + 2iζω_r ω) + c_j (c_j the circle's offset
    from the origin, the other modes' nearly constant share), which stays well posed at a
    node, where a free circle through a few near-collinear points is not.

    Parameters
    ----------
    frequency_hz : array_like
        (n_f,) frequency lines, Hz, strictly increasing, in [0, 1e7].
    values : array_like
        (n_points, n_f) complex FRFs of the form ``kind`` (or (n_f,) for one).
    band : (float, float)
        (low, high) band around the mode, Hz, within the data and holding at least 6 lines
        (0 Hz excluded); best spanning a few half-power bandwidths 2ζf_r either side.
    kind : {"receptance", "mobility", "inertance"}, optional
        Form of ``values`` (default "receptance").

    Returns
    -------
    IdentifiedModes
        One mode, method "circle_fit", no residuals.

    Raises
    ------
    TypeError
        If an argument has the wrong type.
    ValueError
        If an argument is out of range, the band lies outside the data or has too few lines,
        or the band holds no resonance (naming it: the angle sweep is fastest at an end of
        the band, or the plot sweeps less than 90° around its circle), or the plot turns
        anticlockwise (not a passive FRF in the e^(iωt) convention).
    """
    from scipy.optimize import least_squares  # 0.3 s to import: only here

    f, h, p = _check_frf(frequency_hz, values, kind)
    band, mask = _check_band(f, band, "circle_fit", positive=True)
    w = 2.0 * math.pi * f[mask]
    scale = _nonzero(h[:, mask], band)
    y = h[:, mask] / scale * (1j * w) ** (1 - p)  # mobility, scaled
    ref = int(np.argmax(np.abs(y).max(axis=1)))
    centre, _ = _kasa_circle(y[ref])
    phi = np.unwrap(np.angle(y[ref] - centre))
    sweep = phi[0] - phi[-1]
    name = f"band=({band[0]:.6g}, {band[1]:.6g}) Hz"
    if sweep < 0.0:
        raise ValueError(f"{name}: the Nyquist plot turns anticlockwise with frequency: not a "
                         "passive FRF in the e^(iωt) convention of rotorlab (H = [K − ω²M + "
                         "iωC]⁻¹); conjugate values measured with e^(−iωt)")
    s = np.log(w)
    rate = -np.diff(phi) / np.diff(s)  # sweep rate at the midpoints
    k = int(np.argmax(rate))
    if sweep < _MIN_SWEEP:
        raise ValueError(f"{name}: no mode in it: the Nyquist plot sweeps only "
                         f"{math.degrees(sweep):.0f}° around its circle, where a resonance sweeps "
                         "180° over its half-power band alone: centre the band on a peak")
    if k == 0 or k == rate.size - 1:
        raise ValueError(f"{name}: no mode in it: the Nyquist plot sweeps fastest at an end of "
                         "the band, where a resonance sweeps fastest at its natural frequency: "
                         "centre the band on a peak")
    mid = 0.5 * (s[1:] + s[:-1])
    # the vertex of the parabola through the three fastest midpoints
    c = np.polyfit(mid[k - 1:k + 2] - mid[k], rate[k - 1:k + 2], 2)
    s_r = mid[k] + (-c[1] / (2.0 * c[0]) if c[0] < 0.0 else 0.0)
    s_r = float(np.clip(s_r, mid[k - 1], mid[k + 1]))
    phi_r = float(np.interp(s_r, s, phi))
    w_r = math.exp(s_r)
    below, above = w < w_r, w > w_r  # neither empty: w_r lies between two inner midpoints
    wb, wa = np.meshgrid(w[below], w[above])
    tb, ta = np.meshgrid(np.tan(0.5 * (phi[below] - phi_r)), np.tan(0.5 * (phi_r - phi[above])))
    zeta0 = float(np.median((wa**2 - wb**2) / (2.0 * w_r * (wa * ta + wb * tb))))
    zeta0 = min(max(zeta0, 1e-6), 0.9)

    def residual(x):
        # the angle law, wrapped to (−π, π] so that a point across the branch cut counts
        # by its true distance
        d = phi - x[2] + 2.0 * np.arctan(np.sinh(s - x[0]) / math.exp(x[1]))
        return np.angle(np.exp(1j * d))

    sol = least_squares(residual, [s_r, math.log(zeta0), phi_r], method="lm", xtol=1e-14,
                        ftol=1e-14, gtol=1e-14)
    if sol.success and np.all(np.isfinite(sol.x)) and abs(sol.x[0] - s_r) < np.ptp(s):
        s_r, zeta = float(sol.x[0]), math.exp(float(sol.x[1]))
    else:
        zeta = zeta0
    if not 0.0 < zeta < 1.0:
        raise ValueError(f"{name}: the fitted damping ratio {zeta:.3g} is not that of a mode "
                         "(it must lie in (0, 1)): centre the band on one resonance")
    w_r = math.exp(s_r)
    g = 1j * w / (w_r**2 - w**2 + 2j * zeta * w_r * w)
    basis = np.column_stack([g, np.ones_like(g)])
    coef = np.linalg.lstsq(basis, y.T, rcond=None)[0]
    shapes = coef[0][:, None] * scale
    return IdentifiedModes(np.array([w_r / (2.0 * math.pi)]), np.array([zeta]), shapes,
                           "circle_fit", band, kind)


def _kasa_circle(y: np.ndarray) -> tuple[complex, float]:
    """Least-squares circle through complex points (Kåsa 1976): x² + y² + Dx + Ey + F = 0
    solved linearly; exact for points on a circle."""
    x, z = y.real, y.imag
    a = np.column_stack([x, z, np.ones_like(x)])
    d, e, f0 = np.linalg.lstsq(a, -(x * x + z * z), rcond=None)[0]
    centre = complex(-0.5 * d, -0.5 * e)
    return centre, math.sqrt(max(abs(centre) ** 2 - f0, 0.0))


# ----------------------------------------------------------------------------- LSFD


def _lsfd(w: np.ndarray, h: np.ndarray, lam: np.ndarray, p: int, residuals: bool,
          quick: bool = False):
    """Modal constants (n_points, n_modes) and residuals of the poles ``lam`` fitted to the
    FRFs ``h`` (n_points, n_lines) of form (iω)^p α at ``w`` > 0 rad/s, by linear least
    squares on the real and imaginary parts together. ``quick`` solves the normal equations
    (the stabilisation diagram's shapes at every order, which a MAC compares: a few times
    faster, at the squared condition number) instead of an SVD of the whole system."""
    iw = 1j * w[:, None]
    n_m = lam.size
    a = 1.0 / (iw - lam)
    b = 1.0 / (iw - lam.conj())
    cols = [a + b, 1j * (a - b)]  # the parts Re R and Im R of each residue R
    if residuals:
        cols += [np.ones_like(iw), 1.0 / iw**2]  # upper (stiffness) and lower (mass) lines
    basis = np.concatenate(cols, axis=1) * iw**p
    # real unknowns, complex data: |P x − h|² = xᵀ Re(PᴴP) x − 2 xᵀ Re(Pᴴh) + |h|²
    norm = np.sqrt(np.sum(np.abs(basis) ** 2, axis=0))  # column scaling: residuals differ by ω²
    norm[norm == 0.0] = 1.0
    basis = basis / norm
    if quick:
        gram = (basis.conj().T @ basis).real
        x = np.linalg.lstsq(gram, (basis.conj().T @ h.T).real, rcond=1e-13)[0]
    else:
        real = np.concatenate([basis.real, basis.imag])
        x = np.linalg.lstsq(real, np.concatenate([h.T.real, h.T.imag]), rcond=None)[0]
    x = x / norm[:, None]
    residue = (x[:n_m] + 1j * x[n_m:2 * n_m]).T
    shapes = 2j * lam.imag * residue
    if residuals:
        return shapes, x[2 * n_m], x[2 * n_m + 1]
    return shapes, None, None


def lsfd(frequency_hz, values, band, modal_frequency_hz, damping_ratio, *,
         kind: str = "receptance", residuals: bool = True) -> IdentifiedModes:
    """Modal constants of given modes by a least-squares frequency-domain fit (LSFD).

    With the poles fixed, the pole–residue model of each row, Σ_r [R_jr/(iω − λ_r) +
    R̄_jr/(iω − λ̄_r)] + UR_j − LR_j/ω² (the residuals of the modes above and below the band),
    times (iω)^p for the form, is linear in the residues and residuals: one least-squares
    solve for all rows, on the real and imaginary parts of every line of the band. The
    poles may come from :func:`lscf`, another method or a model.

    Parameters
    ----------
    frequency_hz : array_like
        (n_f,) frequency lines, Hz, strictly increasing, in [0, 1e7].
    values : array_like
        (n_points, n_f) complex FRFs of the form ``kind`` (or (n_f,) for one).
    band : (float, float) or None
        (low, high) band fitted, Hz, within the data (None: all of it); 0 Hz is left out
        (the lower residual is infinite there). Its lines must outnumber the unknowns:
        2 × lines ≥ 2 × modes + (2 with residuals) + 1.
    modal_frequency_hz : float or array_like
        (n_modes,) undamped natural frequencies of the modes, Hz, > 0.
    damping_ratio : float or array_like
        (n_modes,) their damping ratios, in (0, 1).
    kind : {"receptance", "mobility", "inertance"}, optional
        Form of ``values`` (default "receptance").
    residuals : bool, optional
        Fit the upper and lower residuals (default True).

    Returns
    -------
    IdentifiedModes
        Method "lsfd", the modes as given (sorted by frequency) with their modal constants
        and residuals.

    Raises
    ------
    TypeError
        If an argument has the wrong type.
    ValueError
        If an argument is out of range, the band lies outside the data, or has too few lines
        for the unknowns.
    """
    f, h, p = _check_frf(frequency_hz, values, kind)
    residuals = v.flag("residuals", residuals)
    fn = np.atleast_1d(v.real_array("modal_frequency_hz", modal_frequency_hz, "Hz",
                                    positive_only=True))
    zeta = np.atleast_1d(v.real_array("damping_ratio", damping_ratio))
    if fn.ndim != 1 or zeta.shape != fn.shape:
        raise ValueError(f"modal_frequency_hz {fn.shape} and damping_ratio {zeta.shape} must be "
                         "1-D arrays of the same length, one entry per mode")
    if np.any((zeta <= 0.0) | (zeta >= 1.0)):
        raise ValueError(f"damping_ratio={zeta.tolist()}: every entry must lie in (0, 1)")
    band, mask = _check_band(f, band, "lsfd", positive=True)
    n_unknown = 2 * fn.size + (2 if residuals else 0)
    if 2 * int(mask.sum()) <= n_unknown:
        raise ValueError(f"band=({band[0]:.6g}, {band[1]:.6g}) Hz holds {int(mask.sum())} lines: "
                         f"too few for {fn.size} mode(s){' and 2 residuals' if residuals else ''}"
                         f" ({n_unknown} real unknowns per row from 2 per line); widen the band")
    order = np.argsort(fn)
    fn, zeta = fn[order], zeta[order]
    wn = 2.0 * math.pi * fn
    lam = -zeta * wn + 1j * wn * np.sqrt(1.0 - zeta**2)
    scale = _nonzero(h[:, mask], band)
    a, ur, lr = _lsfd(2.0 * math.pi * f[mask], h[:, mask] / scale, lam, p, residuals)
    return IdentifiedModes(fn, zeta, a * scale, "lsfd", band, kind,
                           None if ur is None else ur * scale, None if lr is None else lr * scale)


# ----------------------------------------------------------------------------- LSCF

#: The fraction of the unit circle the band is mapped onto: the band's ends must not meet
#: (z = e^(iθ) at θ = ±π is one point), and a gap of a tenth keeps them apart while the
#: basis z^k stays nearly orthogonal over the lines (the Toeplitz matrix R near n_lines × I).
_CIRCLE_FRACTION = 0.9


def _mac_pairs(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """MAC between matching columns of a and b (0 where either is zero)."""
    num = np.abs(np.sum(a.conj() * b, axis=0)) ** 2
    den = np.sum(np.abs(a) ** 2, axis=0) * np.sum(np.abs(b) ** 2, axis=0)
    return np.divide(num, den, out=np.zeros_like(num), where=den > 0.0)


def lscf(frequency_hz, values, band, max_order, *, kind: str = "receptance",
         frequency_tol: float = 0.01, damping_tol: float = 0.05, min_mac: float = 0.98,
         residuals: bool = True) -> StabilisationDiagram:
    """Poles at increasing model orders by the least-squares complex-frequency estimator.

    The FRFs in the band share one denominator: H_j(ω) ≈ B_j(z)/A(z), polynomials of degree n
    in z = e^(i(ω − ω_c)Δt), a discrete-time model in the z-domain (as in LSCF and PolyMAX)
    zoomed on the band: ω_c is its centre and Δt maps it onto 0.9 of the unit circle, where
    the basis z^k is nearly orthogonal, so the normal equations stay well conditioned at any
    order and for any band (a model with real coefficients needs 0 Hz in its Nyquist range
    and, for a band far from it, turns ill-conditioned). The coefficients are complex, so
    each mode is one pole (its conjugate lies outside the band; its share of the band is
    smooth and the numerators take it). A monic A is fitted by the linearised least squares
    Σ_j Σ_k |B_j(z_k) − H_jk A(z_k)|². Its normal equations are Toeplitz: R = Σ_k z_k^l,
    S_j = −Σ_k H_jk z_k^l, T = Σ_j Σ_k |H_jk|² z_k^l, whose lags for every order come from one
    matrix product; eliminating the numerators leaves (T − Σ_j S_jᴴR⁻¹S_j) a = 0, one small
    solve per order. The roots z_p of A give the poles λ = ln(z_p)/Δt + iω_c (Guillaume et al.
    2003). The data are not rational in z, so the poles converge as the order rises past the
    number of modes: over-modelling is normal, and the extra (computational) poles wander
    from order to order.

    At each order the shapes of its in-band poles are fitted by LSFD (:func:`lsfd`, with the
    residuals), and every pole is compared with the nearest pole (in frequency) of the
    previous order.

    Parameters
    ----------
    frequency_hz : array_like
        (n_f,) frequency lines, Hz, strictly increasing, in [0, 1e7] (need not be uniform).
    values : array_like
        (n_points, n_f) complex FRFs of the form ``kind`` (or (n_f,) for one).
    band : (float, float) or None
        (low, high) band analysed, Hz, within the data (None: all of it), at least 4 lines.
    max_order : int
        Highest model order (degree of A, one pole per order), ≥ 1; the orders 1, 2, …,
        max_order are solved. At most (n_lines − 1) // 2, n_lines the band's lines, so that
        each FRF's numerator and the denominator (4n + 2 real unknowns) are fitted to more than
        their number of real data (2 per line). Twice to four times the number of modes in the
        band is typical.
    kind : {"receptance", "mobility", "inertance"}, optional
        Form of ``values`` (default "receptance"); the poles do not depend on it, the
        weighting of the fit and the shapes' model do.
    frequency_tol : float, optional
        Relative frequency change for a pole to be stable, in (0, 1); default 0.01.
    damping_tol : float, optional
        Relative damping-ratio change for a pole to be stable, in (0, 1]; default 0.05.
    min_mac : float, optional
        Smallest MAC between the shapes of a stable pole and its predecessor, in [0, 1];
        default 0.98.
    residuals : bool, optional
        Fit upper and lower residuals in the LSFD steps (default True).

    Returns
    -------
    StabilisationDiagram
        The poles of every order, their stability and shapes; its
        :meth:`~StabilisationDiagram.select` and :meth:`~StabilisationDiagram.identify_modes`
        give :class:`IdentifiedModes`.

    Warns
    -----
    RuntimeWarning
        If no pole of any order is stable in frequency, damping and shape: the band may hold
        no mode (named in the message).

    Raises
    ------
    TypeError
        If an argument has the wrong type.
    ValueError
        If an argument is out of range, the band lies outside the data or has too few lines,
        or ``max_order`` exceeds (n_lines − 1) // 2 (naming both).
    """
    f, h, p = _check_frf(frequency_hz, values, kind)
    n_max = v.integer("max_order", max_order, 1, 10_000)
    ftol = v.in_range("frequency_tol", frequency_tol, 0.0, 1.0, low_open=True, high_open=True)
    dtol = v.in_range("damping_tol", damping_tol, 0.0, 1.0, low_open=True)
    mac_min = v.in_range("min_mac", min_mac, 0.0, 1.0)
    residuals = v.flag("residuals", residuals)
    band, mask = _check_band(f, band, "lscf")
    n_lines = int(mask.sum())
    name = f"band=({band[0]:.6g}, {band[1]:.6g}) Hz"
    if n_max > (n_lines - 1) // 2:
        raise ValueError(f"max_order={n_max}: too large for the {n_lines} frequency lines of "
                         f"{name}: it must be at most (n_lines − 1) // 2 = {(n_lines - 1) // 2} "
                         "(each FRF's numerator and the denominator, 4 × max_order + 2 real "
                         "coefficients, must be fitted to more real data, 2 per line); lower "
                         "max_order or widen the band")
    fb = f[mask]
    scale = _nonzero(h[:, mask], band)
    hb = h[:, mask] / scale
    w = 2.0 * math.pi * fb
    w_lo, w_hi = 2.0 * math.pi * band[0], 2.0 * math.pi * band[1]
    w_c = 0.5 * (w_lo + w_hi)
    dt = 2.0 * math.pi * _CIRCLE_FRACTION / (w_hi - w_lo)
    # many small dense problems: one BLAS thread is several times faster on 2 cores
    with single_threaded_blas():
        lam_all = _lscf_poles(w, hb, n_max, w_c, dt)
        order, lam, fn, zeta, sf, sd, sv, run, shapes = _stability(
            w, hb, lam_all, (w_lo, w_hi), p, residuals, ftol, dtol, mac_min)
    shapes = shapes * scale
    if not np.any(sf & sd & sv):
        warnings.warn(f"{name}: no pole is stable in frequency, damping and shape at any order "
                      f"up to {n_max}: the band may hold no mode (or max_order is too low)",
                      RuntimeWarning, stacklevel=2)
    return StabilisationDiagram(np.arange(1, n_max + 1), order.astype(int), lam, fn, zeta,
                                shapes, sf, sd, sv, run.astype(int), band, kind, ftol, dtol,
                                mac_min, residuals, fb, h[:, mask])


def _stability(w, hb, lam_all, w_band, p, residuals, ftol, dtol, mac_min):
    """The in-band poles of every order, their LSFD shapes and their stability against the
    previous order, flat over the orders."""
    w_lo, w_hi = w_band
    # LSFD needs lines off 0 Hz (its lower residual is infinite there)
    pos = w > 0.0
    n_pos = int(pos.sum())
    n_out = hb.shape[0]
    found = []
    prev = None
    for n, lam in enumerate(lam_all, start=1):  # a loop over the orders
        lam = lam[(lam.imag >= w_lo) & (lam.imag <= w_hi) & (lam.imag > 0.0) & (lam.real < 0.0)]
        lam = lam[np.argsort(np.abs(lam))]
        if lam.size and n_pos > lam.size + residuals:  # more data than unknowns
            shapes = _lsfd(w[pos], hb[:, pos], lam, p, residuals, quick=True)[0]
        else:
            shapes = np.zeros((n_out, lam.size), dtype=complex)
        fn = np.abs(lam) / (2.0 * math.pi)
        zeta = -lam.real / np.abs(lam)
        sf = np.zeros(lam.size, dtype=bool)
        sd, sv = sf.copy(), sf.copy()
        run = np.zeros(lam.size, dtype=int)
        if prev is not None and prev[0].size and lam.size:
            pf, pz, pa, prun = prev
            j = np.argmin(np.abs(fn[:, None] - pf[None, :]), axis=1)
            sf = np.abs(fn - pf[j]) <= ftol * pf[j]
            sd = np.abs(zeta - pz[j]) <= dtol * pz[j]
            sv = _mac_pairs(shapes, pa[:, j]) >= mac_min
            run = np.where(sf & sd & sv, prun[j] + 1, 0)
        found.append((np.full(lam.size, n), lam, fn, zeta, sf, sd, sv, run, shapes))
        prev = (fn, zeta, shapes, run)
    order, lam, fn, zeta, sf, sd, sv, run = (np.concatenate([item[i] for item in found])
                                             for i in range(8))
    shapes = np.concatenate([item[8] for item in found], axis=1)
    return order, lam, fn, zeta, sf, sd, sv, run, shapes


def _lscf_poles(w: np.ndarray, h: np.ndarray, n_max: int, w_c: float,
                dt: float) -> list[np.ndarray]:
    """The s-domain poles (rad/s) of the LSCF denominator at the orders 1…n_max.

    The Cholesky factor of a leading block of R is the leading block of R's factor, and
    the first q rows of L⁻¹S_j depend only on the leading q × q blocks: so one factorisation
    and one triangular solve at n_max serve every order, and each order adds only its Gram
    Σ_j X_jᴴX_j (X_j the leading block of L⁻¹S_j) and one solve."""
    lags = np.arange(-n_max, n_max + 1)
    zl = np.exp(1j * dt * np.outer(w - w_c, lags))  # (n_lines, 2 n_max + 1)
    r_lag = zl.sum(axis=0)
    s_lag = -(h @ zl)
    t_lag = np.sum(np.abs(h) ** 2, axis=0) @ zl
    ij = np.arange(n_max + 1)
    toe = ij[None, :] - ij[:, None] + n_max  # (i, j) → lag j − i: Σ conj(z^i) z^j
    n_out = h.shape[0]
    chol = np.linalg.cholesky(r_lag[toe])  # R Hermitian positive definite (see the bound)
    x = sla.solve_triangular(chol, s_lag[:, toe].transpose(1, 0, 2).reshape(n_max + 1, -1),
                             lower=True, check_finite=False)
    x = x.reshape(n_max + 1, n_out, n_max + 1).transpose(1, 0, 2)  # (n_out, q, q)
    t_full = t_lag[toe]
    poles = []
    for n in range(1, n_max + 1):
        q = n + 1
        xq = x[:, :q, :q].reshape(n_out * q, q)
        d = t_full[:q, :q] - xq.conj().T @ xq
        a = np.linalg.solve(d[:n, :n], -d[:n, n])
        zp = np.roots(np.append(a, 1.0)[::-1])
        zp = zp[np.abs(zp) > 0.0]
        poles.append(np.log(zp) / dt + 1j * w_c)
    return poles
