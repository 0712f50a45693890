"""Model updating: adjust physical parameters so that computed natural frequencies match
measured ones (scipy.optimize.least_squares within physical bounds), with the residuals and
the sensitivity of every frequency to every parameter."""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import least_squares

from .. import _validate as v
from .modal import ModalResult

#: A fitted parameter within this distance of a bound in log space, |ln p − ln bound|,
#: "ended on a bound" (0.01 ≈ 1 %). The optimiser approaches an active bound only to its
#: termination tolerance (housing_kx of the thesis rig stops at 0.99992e9 or 1e9 depending on
#: the BLAS kernel), so an exact comparison would make the verdict machine-dependent; 1 % is
#: far below what five frequencies resolve and far above where termination leaves a value.
AT_BOUND_TOLERANCE = 0.01


def _bending_indices(result: ModalResult, n_per_direction: int):
    """(horizontal, vertical, pairs): the indices in ``result`` of its lowest modes whose
    shaft motion is mostly along x or along y, until each direction has ``n_per_direction``,
    and the degenerate pairs (i, i + 1) among those scanned, split by frequency order."""
    v.instance("result", result, ModalResult)
    n_per_direction = v.integer("n_per_direction", n_per_direction, 1, 1000)
    horizontal, vertical, pairs = [], [], []
    freqs = result.frequencies_hz
    i = 0
    while i < freqs.size and (len(horizontal) < n_per_direction
                              or len(vertical) < n_per_direction):
        pair = i + 1 < freqs.size and abs(freqs[i + 1] - freqs[i]) <= 1e-6 * freqs[i]
        if pair:
            horizontal.append(i)
            vertical.append(i + 1)
            pairs.append((i, i + 1))
            i += 2
            continue
        ux, uy = result.translations(i)
        ex, ey = np.sum(np.abs(ux) ** 2), np.sum(np.abs(uy) ** 2)
        (horizontal if ex >= ey else vertical).append(i)
        i += 1
    if len(horizontal) < n_per_direction or len(vertical) < n_per_direction:
        raise ValueError("not enough bending modes found in each direction; ask modal for more")
    return horizontal[:n_per_direction], vertical[:n_per_direction], pairs


def bending_frequencies(result: ModalResult, n_per_direction: int = 2):
    """The lowest bending frequencies of a modal result in each direction.

    The lowest ``n_per_direction`` modes whose shaft motion is mostly along x (horizontal) or y
    (vertical). A degenerate pair of an isotropic rotor (any combination is a mode) is split by
    frequency order.

    Parameters
    ----------
    result : ModalResult
        The modes (typically at rest).
    n_per_direction : int, optional
        How many modes in each direction, in [1, 1000]; default 2.

    Returns
    -------
    (horizontal, vertical) : tuple of ndarray
        (n_per_direction,) frequencies each, Hz, ascending.

    Raises
    ------
    TypeError
        If ``result`` is not a ModalResult or ``n_per_direction`` not an integer.
    ValueError
        If ``n_per_direction`` is out of range, or ``result`` holds fewer bending modes in a
        direction (ask :func:`rotorlab.modal` for more modes).
    """
    horizontal, vertical, _ = _bending_indices(result, n_per_direction)
    freqs = result.frequencies_hz
    return freqs[horizontal], freqs[vertical]


@dataclass(frozen=True)
class BendingModes:
    """The lowest bending modes of a rotor in each direction (:func:`bending_modes`).

    Attributes
    ----------
    result : ModalResult
        The modes, each degenerate pair among the modes classified turned so that its
        horizontal mode moves along x only and its vertical mode along y only, each normalised
        to a largest translation of 1 (the other modes as they were).
    horizontal, vertical : tuple of int
        Indices into ``result`` of the lowest modes whose shaft motion is mostly along x,
        along y, ascending in frequency.
    """

    result: ModalResult
    horizontal: tuple[int, ...]
    vertical: tuple[int, ...]

    @property
    def horizontal_hz(self) -> np.ndarray:
        """Frequencies of the horizontal bending modes, Hz (:func:`bending_frequencies`)."""
        return self.result.frequencies_hz[list(self.horizontal)]

    @property
    def vertical_hz(self) -> np.ndarray:
        """Frequencies of the vertical bending modes, Hz."""
        return self.result.frequencies_hz[list(self.vertical)]


def _turn_pair(shapes: np.ndarray, i: int, n_nodes: int) -> np.ndarray:
    """Turn the degenerate pair (i, i + 1) of ``shapes`` (any combination of it is a mode)
    so that mode i has no y and mode i + 1 no x translation: the combination is the right
    singular vector of the translations that must vanish with the smallest singular value
    (exactly 0 for a pair of an isotropic rotor). Each is normalised to a largest
    translation of 1."""
    pair = shapes[:, i:i + 2]
    out = shapes.copy()
    for k, (drop, keep) in enumerate(((1, 0), (0, 1))):  # horizontal: no y; vertical: no x
        part = pair[drop:4 * n_nodes:4]
        _, _, vh = np.linalg.svd(part)
        s = pair @ vh[-1].conj()
        trans = s[keep:4 * n_nodes:4]
        out[:, i + k] = s / trans[np.argmax(np.abs(trans))]
    return out


def bending_modes(result: ModalResult, n_per_direction: int = 2) -> BendingModes:
    """The lowest bending modes in each direction, degenerate pairs turned to x and y.

    Each degenerate pair of ``result`` is turned into a horizontal and a vertical mode.

    The modes are classified as :func:`bending_frequencies` classifies them. An isotropic
    rotor's pair has no preferred direction (any combination of it is a mode); turned, its
    first mode moves along x only and its second along y only, which is what a mode-shape
    plot of "the horizontal mode" should show.

    Parameters
    ----------
    result : ModalResult
        The modes (typically at rest, speed 0 rad/s).
    n_per_direction : int, optional
        How many modes in each direction, in [1, 1000]; default 2.

    Returns
    -------
    BendingModes
        The turned result, the indices of the horizontal and the vertical modes
        (``horizontal_hz`` and ``vertical_hz`` their frequencies, Hz).

    Raises
    ------
    TypeError
        If ``result`` is not a ModalResult, ``n_per_direction`` not an integer.
    ValueError
        If ``n_per_direction`` is out of range, or ``result`` holds fewer bending modes in a
        direction (ask :func:`rotorlab.modal` for more modes).
    """
    horizontal, vertical, pairs = _bending_indices(result, n_per_direction)
    shapes = result.shapes
    for i, _ in pairs:
        shapes = _turn_pair(shapes, i, result.rotor.n_nodes)
    return BendingModes(replace(result, shapes=shapes), tuple(horizontal), tuple(vertical))


@dataclass(frozen=True)
class FitResult:
    """Outcome of :func:`update_model`.

    Attributes
    ----------
    parameters : dict
        Name -> fitted value (units of the parameter).
    initial : dict
        Name -> starting value.
    bounds : dict
        Name -> (low, high).
    frequencies_hz : ndarray
        Model frequencies at the fitted parameters, Hz.
    measured_hz : ndarray
        The measured frequencies, Hz.
    errors_percent : ndarray
        100 (model − measured)/measured, %.
    sensitivity : ndarray
        (n_freq, n_params) ∂ln f/∂ln p, from a 1 % step of each parameter (a 1 % change of
        parameter j moves frequency i by that many %).
    at_bound : tuple of str
        Names of parameters that ended on a bound, i.e. within :data:`AT_BOUND_TOLERANCE` of
        it in the log space the fit works in (1 %: where the optimiser stops within that
        distance depends on its termination and on the machine's arithmetic, not on the data,
        which want the parameter at or beyond the bound).
    success : bool
        Whether the optimiser converged.
    message : str
        The optimiser's message.
    evaluations : int
        Function evaluations of the fit (0 when it failed with an exception).
    """

    parameters: dict
    initial: dict
    bounds: dict
    frequencies_hz: np.ndarray
    measured_hz: np.ndarray
    errors_percent: np.ndarray
    sensitivity: np.ndarray
    at_bound: tuple
    success: bool
    message: str
    evaluations: int


def update_model(evaluate: Callable[[dict], np.ndarray], measured, initial: dict,
                 bounds: dict, *, weights=None, max_evaluations: int = 200) -> FitResult:
    """Fit physical parameters so that computed natural frequencies match measured ones.

    Least squares of the relative errors (optionally weighted), with
    :func:`scipy.optimize.least_squares` within the bounds. Parameters are searched in log
    space: stiffnesses span decades. A fit that does not converge is reported with
    ``success=False`` and a warning, and its parameters are the best found (never NaN).

    Parameters
    ----------
    evaluate : callable
        ``evaluate(parameters)`` with ``parameters`` a dict name -> value returns the model
        frequencies, Hz, in the order of ``measured``.
    measured : array_like
        Measured frequencies, Hz, each > 0.
    initial : dict
        Name -> starting value, each > 0 and within its bounds.
    bounds : dict
        Name -> (low, high), 0 < low < high, for exactly the names of ``initial``.
    weights : array_like, optional
        Weight of each relative error (broadcast against ``measured``); default all 1.
    max_evaluations : int, optional
        Largest number of evaluations of the fit, in [1, 10000]; default 200.

    Returns
    -------
    FitResult
        Fitted parameters, residual errors and sensitivities.

    Raises
    ------
    TypeError
        If ``evaluate`` is not callable or ``initial``/``bounds`` not dicts.
    ValueError
        If the bounds do not match ``initial``, a value is not positive, or an initial value
        lies outside its bounds.

    Warns
    -----
    UserWarning
        When the fit does not converge.
    """
    if not callable(evaluate):
        raise TypeError(f"evaluate must be a callable of the parameters, got "
                        f"{type(evaluate).__name__}")
    max_evaluations = v.iterations("max_evaluations", max_evaluations)
    for name, value in (("initial", initial), ("bounds", bounds)):
        if not isinstance(value, dict):
            raise TypeError(f"{name} must be a dict name -> value, got {type(value).__name__}")
    measured = v.real_array("measured", measured, "Hz", positive_only=True)
    names = list(initial)
    if set(bounds) != set(names):
        raise ValueError("bounds must give (low, high) for exactly the parameters in initial")
    lo = np.array([v.positive(f"bounds[{n!r}][0]", bounds[n][0]) for n in names])
    hi = np.array([v.positive(f"bounds[{n!r}][1]", bounds[n][1]) for n in names])
    x0 = np.array([v.positive(f"initial[{n!r}]", initial[n]) for n in names])
    if np.any(lo >= hi) or np.any(x0 < lo) or np.any(x0 > hi):
        raise ValueError("each initial value must lie within its bounds, low < high")
    w = np.ones(measured.size) if weights is None else v.real_array("weights", weights)
    best = {"cost": np.inf, "x": np.log(x0)}

    def residual(logx):
        f = np.asarray(evaluate(dict(zip(names, np.exp(logx), strict=True))), dtype=float)
        r = w * (f / measured - 1.0)
        cost = float(r @ r)
        if np.all(np.isfinite(r)) and cost < best["cost"]:
            best.update(cost=cost, x=logx.copy())
        return r

    try:
        sol = least_squares(residual, np.log(x0), bounds=(np.log(lo), np.log(hi)),
                            x_scale=1.0, diff_step=1e-4, max_nfev=max_evaluations)
        success, message, x, nfev = sol.success, sol.message, sol.x, sol.nfev
    except (ValueError, np.linalg.LinAlgError) as exc:
        success, message, x, nfev = False, f"the fit failed: {exc}", best["x"], 0
    if not success:
        x = best["x"]
        warnings.warn(f"model updating did not converge ({message}); the best parameters "
                      "found are returned", stacklevel=2)
    params = dict(zip(names, np.exp(x), strict=True))
    f = np.asarray(evaluate(params), dtype=float)
    sens = np.empty((f.size, len(names)))
    for j, name in enumerate(names):
        bumped = dict(params)
        bumped[name] = params[name] * 1.01
        sens[:, j] = (np.asarray(evaluate(bumped)) / f - 1.0) * 100.0  # % per 1 %
    at_bound = tuple(n for n, xi, a, b in zip(names, x, np.log(lo), np.log(hi), strict=True)
                     if xi <= a + AT_BOUND_TOLERANCE or xi >= b - AT_BOUND_TOLERANCE)
    return FitResult(params, dict(initial), dict(bounds), f, measured,
                     100.0 * (f / measured - 1.0), sens, at_bound, bool(success), str(message),
                     int(nfev))
