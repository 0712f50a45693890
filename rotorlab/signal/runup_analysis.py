"""Analysis of a run-up record for the run-up notebook and app: one channel of a housing
accelerometer, its STFT Campbell diagram, its order map and order cuts (1×, 2×, BPFO), the
fixed-rate spectrum of the whole record beside its order spectrum, and the lines drawn over
the diagrams — the shaft orders and the natural frequencies of a linear model.

The thesis (ITU 2010, §6.3) reads the acceleration "from the top of the housing" during a
run-up and plots its STFT against speed (Figs. 6.10–6.13); the analyser of §5.3 gives the
order diagram of the same record, which starts at 100 rpm (an order needs a turning shaft:
the angle grid of computed order tracking is infinitely fine at standstill). This module
does both on one record and keeps the numbers, never the figures
(:mod:`rotorlab.plotting.runup` draws them).

The natural frequencies come in from the caller as a :class:`rotorlab.CampbellResult` of
the linear model (the signal layer does not build rotors), e.g.
``rl.campbell(rl.rig.thesis_rig("improved")[0], speeds, n_modes=6)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from ..bearing.geometry import BallBearing
from ..bearing.kinematics import bearing_frequencies
from ..linear.campbell import CampbellResult
from ..units import to_rpm
from .order_tracking import OrderCut, OrderMap, OrderSpectrum, order_cut, order_map, order_spectrum
from .spectrum import Spectrum, spectrum
from .stft import STFTCampbell, stft_campbell

#: Housings are lettered A, B, … in the order of the simulation's bearings (thesis rig: A at
#: the pulley end, B beside the disc); directions as in RotorSimulation.housing_acceleration.
DIRECTIONS = ("horizontal", "vertical")
#: The order analysis starts where the thesis's analyser did (§5.3: from 100 rpm), rad/s.
DEFAULT_MIN_SPEED = 100.0 * 2.0 * math.pi / 60.0


@dataclass(frozen=True)
class OrderLine:
    """A shaft order drawn on the diagrams.

    Made by :func:`runup_analysis` (:attr:`RunupAnalysis.order_lines`).

    Attributes
    ----------
    name : str
        E.g. "1×", "BPFO 3.55×".
    order : float
        The order, cycles/rev.
    frequency_hz : ndarray
        (n_seg,) its frequency at the STFT segments' speeds, Hz
        (:meth:`STFTCampbell.order_line`).
    """

    name: str
    order: float
    frequency_hz: np.ndarray


@dataclass(frozen=True)
class NaturalFrequencyLines:
    """Natural frequencies of a linear model against speed, for the Campbell overlay.

    Made by :func:`runup_analysis` from the :class:`~rotorlab.CampbellResult` it is given.

    Attributes
    ----------
    speeds : ndarray
        (n_s,) shaft speeds, rad/s.
    frequencies_hz : ndarray
        (n_s, n_modes) natural frequencies, Hz (branches above the diagram's top frequency
        are left out).
    whirl : ndarray of str
        (n_s, n_modes) "forward"/"backward"/"mixed" (or "planar", as in the
        :class:`~rotorlab.CampbellResult`).
    source : str
        One line on the model they came from.
    """

    speeds: np.ndarray
    frequencies_hz: np.ndarray
    whirl: np.ndarray
    source: str

    @property
    def rpm(self) -> np.ndarray:
        """The speeds in rpm."""
        return to_rpm(self.speeds)


@dataclass(frozen=True)
class RunupAnalysis:
    """One accelerometer channel of a run-up, analysed (time last everywhere).

    Attributes
    ----------
    label : one line saying what was simulated or measured (figure titles).
    sensor : (housing letter, direction), e.g. ("B", "vertical").
    unit : unit of ``signal``, "m/s²".
    fs : sampling rate, Hz. time (n_t,) s; signal (n_t,) the channel; speed (n_t,) rad/s;
        shaft_angle (n_t,) rad.
    min_speed : the order analysis uses the part of the record above this speed, rad/s.
    stft : STFT Campbell diagram of the whole record (0 … max_frequency Hz).
    order_map : order spectra of blocks of revolutions (record above ``min_speed``).
    cuts : {"1×", "2×", "BPFO"}: OrderCut of each against speed.
    fixed_spectrum : fixed-rate amplitude spectrum of the record above ``min_speed``
        (Hann window): the orders smear over the frequencies they sweep.
    order_spectrum : order spectrum of the same samples (flat-top window): sharp lines.
    bpfo_order : BPFO / shaft speed of the bearing (kinematic, no slip).
    order_lines : 1×, 2×, BPFO over the STFT segments (Hz).
    natural_frequencies : NaturalFrequencyLines or None.
    """

    label: str
    sensor: tuple[str, str]
    unit: str
    fs: float
    time: np.ndarray
    signal: np.ndarray
    speed: np.ndarray
    shaft_angle: np.ndarray
    min_speed: float
    stft: STFTCampbell
    order_map: OrderMap
    cuts: dict[str, OrderCut]
    fixed_spectrum: Spectrum
    order_spectrum: OrderSpectrum
    bpfo_order: float
    order_lines: tuple[OrderLine, ...]
    natural_frequencies: NaturalFrequencyLines | None

    @property
    def sensor_text(self) -> str:
        """E.g. "housing B, vertical"."""
        return f"housing {self.sensor[0]}, {self.sensor[1]}"

    @property
    def rpm_range(self) -> tuple[float, float]:
        """(lowest, highest) shaft speed of the record, rpm."""
        return float(to_rpm(self.speed.min())), float(to_rpm(self.speed.max()))


def _check_sensor(sensor, n_housings: int) -> tuple[str, str, int, int]:
    if not isinstance(sensor, tuple | list) or len(sensor) != 2:
        raise TypeError(f"sensor must be a (housing, direction) pair such as ('B', "
                        f"'vertical'), got {sensor!r}")
    housing, direction = sensor
    letters = tuple(chr(ord("A") + k) for k in range(n_housings))
    name = str(housing).removeprefix("housing ").strip().upper()
    if name not in letters:
        raise ValueError(f"sensor housing={housing!r}: the record has housings "
                         f"{', '.join(letters)} (in the order of its bearings)")
    v.choice("sensor direction", direction, DIRECTIONS)
    return name, direction, letters.index(name), DIRECTIONS.index(direction)


def _record(sim):
    """(acceleration (n_b, 2, n_t), angle (n_t,), speed (n_t,), fs) of a RotorSimulation-like
    record, shapes checked."""
    missing = [a for a in ("housing_acceleration", "shaft_angle", "speed", "fs")
               if not hasattr(sim, a)]
    if missing:
        raise TypeError(f"sim must be a RotorSimulation (or a record with housing_acceleration, "
                        f"shaft_angle, speed and fs); {type(sim).__name__} has no "
                        f"{', '.join(missing)}")
    fs = v.positive("sim.fs", sim.fs, "Hz")
    acc = v.real_array("sim.housing_acceleration", sim.housing_acceleration, "m/s²")
    if acc.ndim != 3 or acc.shape[1] != 2:
        raise ValueError(f"sim.housing_acceleration has shape {acc.shape}: it must be "
                         "(n_housings, 2, n_t), x horizontal and y vertical")
    n = acc.shape[-1]
    theta = v.real_array("sim.shaft_angle", sim.shaft_angle, "rad")
    speed = v.real_array("sim.speed", sim.speed, "rad/s")
    if theta.shape != (n,) or speed.shape != (n,):
        raise ValueError(f"sim.shaft_angle {theta.shape} and sim.speed {speed.shape} must be "
                         f"sampled like the accelerations, shape ({n},)")
    if not np.any(acc):
        raise ValueError("sim.housing_acceleration is all zeros: the simulation had no "
                         "housings (give the ball bearings one: BallBearingSupport(..., "
                         "housing=rotorlab.Housing(...)))")
    return acc, theta, speed, fs


def _natural_lines(campbell: CampbellResult | None, max_frequency: float):
    if campbell is None:
        return None
    if not isinstance(campbell, CampbellResult):
        raise TypeError(f"natural_frequencies must be a CampbellResult (from rotorlab.campbell "
                        f"of the linear model) or None, got {type(campbell).__name__}")
    f = np.asarray(campbell.frequencies_hz, dtype=float)
    keep = np.nanmin(f, axis=0) <= max_frequency
    return NaturalFrequencyLines(
        speeds=np.asarray(campbell.speeds, dtype=float), frequencies_hz=f[:, keep],
        whirl=np.asarray(campbell.whirl)[:, keep],
        source=f"linear model, {int(keep.sum())} modes ≤ {max_frequency:g} Hz")


def runup_analysis(sim, *, bearing: BallBearing, sensor=("B", "vertical"), label: str = "",
                   nperseg: int = 2048, max_frequency: float = 400.0, max_order: float = 20.0,
                   samples_per_rev: int = 64, revs_per_block: int = 8, overlap: float = 0.75,
                   min_speed: float = DEFAULT_MIN_SPEED,
                   natural_frequencies: CampbellResult | None = None) -> RunupAnalysis:
    """Analyse one housing accelerometer of a run-up.

    Parameters
    ----------
    sim : RotorSimulation
        Or any record with ``housing_acceleration`` (n_housings, 2, n_t) m/s² (x horizontal,
        y vertical), ``shaft_angle`` (n_t,) rad, ``speed`` (n_t,) rad/s and ``fs`` Hz.
    bearing : BallBearing
        The bearing whose BPFO order is drawn and cut (outer ring fixed).
    sensor : (housing, direction)
        Housing letter "A", "B", … in the order of the record's bearings ("housing B" is
        accepted), direction "horizontal" or "vertical". Default ("B", "vertical"): the
        housing beside the disc, on top, as in the thesis.
    label : str
        One line for the figure titles.
    nperseg : int
        STFT segment, samples, in [16, n_t]: resolution fs/nperseg Hz over nperseg/fs s.
    max_frequency : float
        Top of the STFT diagram, Hz, in (0, fs/2] (default 400 Hz, the thesis's span).
    max_order : float
        Top of the order analysis, cycles/rev, in (0, samples_per_rev/2); its frequency at
        the top speed must be below fs/2 (default 20: the thesis's order span was 15).
    samples_per_rev : int
        Angular sampling, samples/rev, ≥ 4. revs_per_block : int ≥ 1, revolutions per block
        of the order map (order resolution 1/revs_per_block). overlap : in [0, 1).
    min_speed : float
        Order analysis of the record above this speed, rad/s, > 0 (default 100 rpm).
    natural_frequencies : CampbellResult, optional
        Natural frequencies of the linear model against speed, for the overlay.

    Returns
    -------
    RunupAnalysis
    """
    acc, theta, speed, fs = _record(sim)
    if not isinstance(bearing, BallBearing):
        raise TypeError(f"bearing must be a BallBearing (e.g. rotorlab.bearing('6206')), got "
                        f"{type(bearing).__name__}")
    name, direction, i, j = _check_sensor(sensor, acc.shape[0])
    if not isinstance(label, str):
        raise TypeError(f"label must be a str, got {type(label).__name__}")
    n = acc.shape[-1]
    nperseg = v.integer("nperseg", nperseg, 16, n)
    max_frequency = v.in_range("max_frequency", max_frequency, 0.0, fs / 2.0, "Hz",
                               low_open=True)
    top = float(speed.max())
    min_speed = v.in_range("min_speed", min_speed, 0.0, top, "rad/s", low_open=True,
                           high_open=True)
    bpfo = float(bearing_frequencies(bearing, 1.0).orders.bpfo)
    if v.positive("max_order", max_order) < bpfo:
        raise ValueError(f"max_order={max_order:.6g}: it must reach the BPFO order "
                         f"{bpfo:.4g} of the bearing")
    x = acc[i, j]
    stft = stft_campbell(x, fs, speed, nperseg=nperseg, max_frequency=max_frequency)
    above = np.flatnonzero(speed >= min_speed)
    part = slice(int(above[0]), int(above[-1]) + 1)
    if np.any(speed[part] < min_speed):
        raise ValueError(f"min_speed={min_speed:.6g} rad/s: the shaft falls below it again "
                         "inside the record; order analysis here is for one run-up")
    kw = dict(samples_per_rev=samples_per_rev, max_order=max_order)
    omap = order_map(x[part], fs, theta[part], revs_per_block=revs_per_block, overlap=overlap,
                     **kw)
    cuts = {"1×": order_cut(omap, 1.0), "2×": order_cut(omap, 2.0),
            "BPFO": order_cut(omap, bpfo)}
    ospec = order_spectrum(x[part], fs, theta[part], **kw)
    fixed = spectrum(x[part], fs)
    lines = tuple(OrderLine(nm, k, stft.order_line(k))
                  for nm, k in (("1×", 1.0), ("2×", 2.0), (f"BPFO {bpfo:.2f}×", bpfo)))
    return RunupAnalysis(
        label=label, sensor=(name, direction), unit="m/s²", fs=fs,
        time=np.arange(n) / fs, signal=x.copy(), speed=speed, shaft_angle=theta,
        min_speed=min_speed, stft=stft, order_map=omap, cuts=cuts, fixed_spectrum=fixed,
        order_spectrum=ospec, bpfo_order=bpfo, order_lines=lines,
        natural_frequencies=_natural_lines(natural_frequencies, max_frequency),
    )
