"""Experimental modal analysis on a virtual rig: the impact test the thesis made (§3.2.1,
§5.1–5.2) simulated on rotorlab's linear model, and the processing of its records.

* :mod:`~rotorlab.ema.measurement` — the hammer, the accelerometer, the acquisition and the
  test itself: the exact response of a linear :class:`~rotorlab.rotor.Rotor` to the hammer's
  force, with noise, mass loading and clipping;
* :mod:`~rotorlab.ema.frf` — FRF estimation from the records (H1, H2, coherence over the
  averages; receptance, mobility and inertance; the exponential window and its added damping);
* :mod:`~rotorlab.ema.identify` — modal identification (peak picking, circle fit, a
  least-squares complex-frequency estimator with its stabilisation diagram);
* :mod:`~rotorlab.ema.correlate` — test–model correlation (the MAC matrix).

A layer below the analyses and the signal processing, above plotting and ui; nothing here
draws. Names load on first use.
"""

from .._lazy import lazy_names

_NAMES = {
    "measurement": "measurement:",
    "frf": "frf:",
    "identify": "identify:",
    "correlate": "correlate:",
}

__all__ = sorted(_NAMES)
__getattr__, __dir__ = lazy_names(__name__, _NAMES, globals())
