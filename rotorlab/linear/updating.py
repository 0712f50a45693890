"""Model updating: adjust physical parameters so that computed natural frequencies match
measured ones (scipy.optimize.least_squares within physical bounds), with the residuals and
the sensitivity of every frequency to every parameter."""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass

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


def bending_frequencies(result: ModalResult, n_per_direction: int = 2):
    """(horizontal, vertical) bending frequencies (Hz), the lowest ``n_per_direction`` modes
    whose shaft motion is mostly along x (horizontal) or y (vertical). A degenerate pair of
    an isotropic rotor (any combination is a mode) is split by frequency order."""
    v.instance("result", result, ModalResult)
    n_per_direction = v.integer("n_per_direction", n_per_direction, 1, 1000)
    horizontal, vertical = [], []
    freqs = result.frequencies_hz
    i = 0
    while i < freqs.size and (len(horizontal) < n_per_direction
                              or len(vertical) < n_per_direction):
        ux, uy = result.translations(i)
        ex, ey = np.sum(np.abs(ux) ** 2), np.sum(np.abs(uy) ** 2)
        pair = i + 1 < freqs.size and abs(freqs[i + 1] - freqs[i]) <= 1e-6 * freqs[i]
        if pair:
            horizontal.append(freqs[i])
            vertical.append(freqs[i + 1])
            i += 2
            continue
        (horizontal if ex >= ey else vertical).append(freqs[i])
        i += 1
    if len(horizontal) < n_per_direction or len(vertical) < n_per_direction:
        raise ValueError("not enough bending modes found in each direction; ask modal for more")
    return np.array(horizontal[:n_per_direction]), np.array(vertical[:n_per_direction])


@dataclass(frozen=True)
class FitResult:
    """Outcome of :func:`update_model`.

    parameters / initial : dict name -> value; bounds : name -> (low, high);
    frequencies_hz : model frequencies at the fitted parameters; measured_hz;
    errors_percent : 100 (model − measured)/measured; sensitivity : (n_freq, n_params)
    array of ∂ln f/∂ln p (a 1 % change of parameter j moves frequency i by that many %);
    at_bound : names of parameters that ended on a bound, i.e. within
        :data:`AT_BOUND_TOLERANCE` of it in the log space the fit works in (1 %: where the
        optimiser stops within that distance depends on its termination and on the machine's
        arithmetic, not on the data, which want the parameter at or beyond the bound);
    success, message, evaluations.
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
    """Fit the parameters ``initial`` (name -> value, all > 0) within ``bounds``
    (name -> (low, high)) so that ``evaluate(parameters)`` matches ``measured`` (Hz) in the
    least-squares sense of relative errors (optionally ``weights``). Parameters are searched
    in log space: stiffnesses span decades. A fit that does not converge is reported with
    ``success=False`` and a warning, and its parameters are the best found (never NaN)."""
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
