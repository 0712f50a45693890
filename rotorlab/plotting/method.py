"""Drawings of the thesis's method on its rig (the capstone, notebook 10): the loop a model
goes through (:func:`method_drawing`) and the frequencies it predicts against the measured
ones, before and after updating (:func:`frequency_ladder_drawing`).

The method is a loop: build a model, predict with it, compare the prediction with a
measurement, update the uncertain parameters, and predict again something the update did not
use. Each box of :func:`method_drawing` names the rotorlab function that does its step
(:data:`METHOD_STEPS`). The ladder draws every frequency it is given as a horizontal rung at
its value, to scale in Hz, with the relative error of each prediction written under it.
"""

from __future__ import annotations

import numpy as np
import plotly.graph_objects as go

from .. import _validate as v
from ..rig import THESIS_MODES
from .drawing import HATCH, INK, Sketch
from .theme import COLORS

#: The steps of the method as :func:`method_drawing` draws them: (key, title, the rotorlab
#: functions that do the step, as a reader calls them after ``import rotorlab as rl`` and
#: ``from rotorlab import rig``). "measurement" is the data the comparison needs, not a step.
METHOD_STEPS = (
    ("model", "1 build the model", ("rl.Rotor", "rl.linearise_ball_bearings")),
    ("predict", "2 predict", ("rl.modal", "rig.thesis_rig_frequencies")),
    ("compare", "3 compare with the measurement", ("rl.linear.updating.bending_frequencies",)),
    ("update", "4 update", ("rig.fit_thesis_rig", "rl.linear.update_model")),
    ("predict again", "5 predict again", ("rl.campbell",)),
    ("measurement", "measurement", ('rig.THESIS_FREQUENCIES["measured"]',)),
)
_KEYS = tuple(key for key, _, _ in METHOD_STEPS)
#: centre (x, y) of each box, in the drawing's units: the loop model → predict → compare →
#: update → model clockwise, the measurement feeding the comparison from below, and predict
#: again leaving the loop below the update, towards a new measurement
_PLACES = {"model": (0.0, 1.1), "predict": (4.0, 1.1), "compare": (4.0, 0.0),
           "update": (0.0, 0.0), "predict again": (0.0, -1.1), "measurement": (4.0, -1.1)}
_HALF_W, _HALF_H = 1.4, 0.36
_BOX = "#eef2f8"
_DATA = "#f6efe0"
_HIGHLIGHT = "#ffe9a8"
_LABEL = 12

#: the colours of the ladder's rungs: measured, predicted before and after the update
LADDER_COLORS = {"measured": INK, "before": COLORS["outer"], "after": COLORS["series"]}


def _code(name: str) -> str:
    return f'<span style="font-family:monospace">{name}</span>'


def method_drawing(*, highlight: str | None = None, height: int = 380) -> go.Figure:
    """The method of the thesis as a loop of boxes and arrows.

    Build the model → predict → compare with the measurement → update the uncertain
    parameters → back to the model, and out of the loop: predict again, with the updated
    model, what the update did not use (a test of the model, not a fit). Each box names the
    rotorlab functions that do its step (:data:`METHOD_STEPS`).

    Parameters
    ----------
    highlight : str, optional
        The key of a box to fill in yellow ("you are here"): one of "model", "predict",
        "compare", "update", "predict again", "measurement"; default None (none).
    height : int, optional
        Figure height, px, in [200, 900]; default 380.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing (unitless coordinates). Each box is a trace named ``"box <key>"``; each
        arrow an annotation with an arrow head.

    Raises
    ------
    TypeError
        If ``highlight`` is not a string or ``height`` not an integer.
    ValueError
        If ``highlight`` is not one of the keys or ``height`` is out of range.
    """
    v.choice("highlight", highlight, (*_KEYS, None))
    height = v.integer("height", height, 200, 900)
    sk = Sketch()
    for key, title, functions in METHOD_STEPS:
        x, y = _PLACES[key]
        fill = _HIGHLIGHT if key == highlight else (_DATA if key == "measurement" else _BOX)
        sk.rectangle(x - _HALF_W, y - _HALF_H, x + _HALF_W, y + _HALF_H, fill=fill,
                     color=INK if key != "measurement" else HATCH, name=f"box {key}")
        sk.label(x, y + 0.17, f"<b>{title}</b>", size=_LABEL + 1)
        sk.label(x, y - 0.1, "<br>".join(_code(f) for f in functions), size=_LABEL - 1)

    def ends(a, b):
        """From the side of box a that faces b to the side of box b that faces a."""
        (xa, ya), (xb, yb) = _PLACES[a], _PLACES[b]
        if abs(xb - xa) > abs(yb - ya):
            s = np.sign(xb - xa)
            return (xa + s * _HALF_W, ya), (xb - s * _HALF_W, yb)
        s = np.sign(yb - ya)
        return (xa, ya + s * _HALF_H), (xb, yb - s * _HALF_H)

    def note(tail, head, text):
        xm, ym = 0.5 * (tail[0] + head[0]), 0.5 * (tail[1] + head[1])
        if tail[1] == head[1]:  # a horizontal arrow: the note above it
            sk.label(xm, ym, f"<i>{text}</i>", size=_LABEL - 1, color=HATCH, shift=(0, 10))
        else:                   # a vertical one: beside it
            sk.label(xm, ym, f"<i>{text}</i>", size=_LABEL - 1, color=HATCH, anchor="left",
                     shift=(8, 0))

    for a, b, text in (("model", "predict", "frequencies, Hz"),
                       ("predict", "compare", "pair the modes"),
                       ("measurement", "compare", "impact tests"),
                       ("compare", "update", "relative errors"),
                       ("update", "model", "new parameters"),
                       ("update", "predict again", "the updated model")):
        tail, head = ends(a, b)
        sk.arrow(*tail, *head)
        note(tail, head, text)
    # out of the loop: what was not fitted is a test of the model, which a new measurement
    # (a modal test, a run-up) decides
    tail, head = ends("predict again", "measurement")
    sk.line([tail[0], head[0]], [tail[1], head[1]], color=INK, width=2.0, dash="dash",
            name="arrow to a new test")
    sk.arrow(head[0] - 0.05, head[1], *head)
    note(tail, head, "a new test")
    return sk.figure(height=height, xrange=(-1.5, 5.5), yrange=(-1.6, 1.6))


def _frequencies(name: str, values, n: int | None) -> np.ndarray:
    """A 1-D array of frequencies, Hz, each finite and > 0 (and n of them if n is given)."""
    f = v.real_array(name, values, "Hz", positive_only=True)
    if f.ndim != 1 or f.size == 0 or (n is not None and f.size != n):
        want = "a 1-D sequence of frequencies" if n is None else f"{n} frequencies, one per mode"
        raise ValueError(f"{name}: {want} (Hz), got shape {f.shape}")
    return f


def frequency_ladder_drawing(measured, predicted_before, predicted_after=None, *, modes=None,
                             height: int = 420) -> go.Figure:
    """Measured and predicted natural frequencies as a ladder of rungs, one column per mode.

    In each mode's column three short horizontal lines ("rungs") at their frequencies, to scale
    in Hz: the prediction before the update (left, red), the measurement (middle, black) and
    the prediction after the update (right, green), each labelled with its value, the
    predictions also with their relative error 100 (f − f<sub>measured</sub>)/f<sub>measured
    </sub> %. Dotted lines join each prediction to its measurement: the update closes the
    gaps.

    Parameters
    ----------
    measured : array_like
        (n,) measured frequencies, Hz, each finite and > 0; 1 ≤ n ≤ 12.
    predicted_before : array_like
        (n,) the model's frequencies before the update, Hz, in the order of ``measured``.
    predicted_after : array_like, optional
        (n,) the model's frequencies after the update, Hz; default None (no third rung).
    modes : sequence of str, optional
        The n modes' names, written under their columns; default
        :data:`rotorlab.rig.THESIS_MODES` for five frequencies, else "mode 1", "mode 2", ...
    height : int, optional
        Figure height, px, in [200, 900]; default 420.

    Returns
    -------
    plotly.graph_objects.Figure
        The drawing, frequencies in Hz upwards. The rungs are the traces named
        ``"measured <mode>"``, ``"before <mode>"`` and ``"after <mode>"``, each with
        y = (f, f).

    Raises
    ------
    TypeError
        If a frequency is not a real number or a mode's name not a string.
    ValueError
        If an argument is not n finite, positive frequencies (n of ``measured``), ``modes``
        does not hold n names, or ``height`` is out of range.
    """
    m = _frequencies("measured", measured, None)
    n = m.size
    if n > 12:
        raise ValueError(f"measured: at most 12 modes fit in a ladder, got {n}")
    before = _frequencies("predicted_before", predicted_before, n)
    after = None if predicted_after is None else _frequencies("predicted_after",
                                                              predicted_after, n)
    if modes is None:
        modes = THESIS_MODES if n == len(THESIS_MODES) else tuple(f"mode {k + 1}"
                                                                  for k in range(n))
    if isinstance(modes, str) or not isinstance(modes, list | tuple):
        raise TypeError(f"modes must be a list or tuple of {n} names, got {modes!r:.80}")
    for k, name in enumerate(modes):
        if not isinstance(name, str):
            raise TypeError(f"modes[{k}] must be a string, got {type(name).__name__} {name!r}")
    if len(modes) != n:
        raise ValueError(f"modes: {n} names, one per frequency, got {len(modes)}")
    height = v.integer("height", height, 200, 900)

    columns = [("before", before), ("measured", m)] + ([("after", after)] if after is not None
                                                        else [])
    top = float(max(np.max(f) for _, f in columns))
    step = _tick_step(top)
    ticks = np.arange(0.0, top + step, step)
    fmax = float(ticks[-1])
    total = 2.4 * fmax        # the ladder's width in the drawing's units (Hz, to scale)
    width = total / n         # a mode's column
    rung = 0.22 * width       # a rung's length
    gap = 0.12 * width        # between two modes' columns
    pitch = (width - gap - rung) / (len(columns) - 1)   # between the rungs of one column
    sk = Sketch()
    # the frequency axis, to scale
    x_axis = -0.12 * fmax
    sk.line([x_axis, x_axis], [0.0, fmax], color=HATCH, width=1.5)
    for t in ticks:
        sk.line([x_axis - 0.015 * fmax, x_axis], [t, t], color=HATCH, width=1.5)
        sk.label(x_axis - 0.025 * fmax, t, f"{t:g}", size=_LABEL - 1, color=HATCH,
                 anchor="right")
    sk.label(x_axis, fmax, "Hz", size=_LABEL - 1, color=HATCH, shift=(0, 14))
    for k, mode in enumerate(modes):
        x0 = k * width
        centres = {}
        for j, (key, f) in enumerate(columns):
            xc = x0 + 0.5 * rung + j * pitch
            centres[key] = xc
            y = float(f[k])
            sk.line([xc - 0.5 * rung, xc + 0.5 * rung], [y, y], color=LADDER_COLORS[key],
                    width=3.0, name=f"{key} {mode}")
            sk.label(xc, y, f"{y:.2f}", size=_LABEL - 2, color=LADDER_COLORS[key],
                     shift=(0, 9))
            if key != "measured":
                err = 100.0 * (y / float(m[k]) - 1.0)
                sk.label(xc, y, f"{err:+.1f} %".replace("-", "−"), size=_LABEL - 2,
                         color=LADDER_COLORS[key], shift=(0, -10))
        for key in ("before", "after"):
            if key in centres:
                f = dict(columns)[key]
                side = -1.0 if key == "before" else 1.0
                xa = centres[key] - side * 0.5 * rung
                xb = centres["measured"] + side * 0.5 * rung
                sk.line([xa, xb], [float(f[k]), float(m[k])], color=LADDER_COLORS[key],
                        width=1.0, dash="dot")
        sk.label(x0 + 0.5 * (width - gap), 0.0, mode, size=_LABEL - 1,
                 shift=(0, -14))
    # the key, above the ladder
    names = {"before": "before the update", "measured": "measured",
             "after": "after the update"}
    for j, (key, _) in enumerate(columns):
        xk = j * 0.8 * fmax
        sk.line([xk, xk + 0.12 * fmax], [1.1 * fmax] * 2, color=LADDER_COLORS[key], width=3.0)
        sk.label(xk + 0.15 * fmax, 1.1 * fmax, names[key], size=_LABEL - 1, anchor="left")
    right = n * width
    return sk.figure(height=height, xrange=(x_axis - 0.14 * fmax, right),
                     yrange=(-0.12 * fmax, 1.18 * fmax))


def _tick_step(top: float) -> float:
    """A round tick step (1, 2 or 5 × 10^k) giving 3 to 7 ticks up to ``top``."""
    exponent = np.floor(np.log10(top))
    for mantissa in (1.0, 2.0, 5.0, 10.0):
        step = mantissa * 10.0**(exponent - 1)
        if top / step <= 6:
            return float(step)
    return float(10.0**exponent)


__all__ = ["LADDER_COLORS", "METHOD_STEPS", "frequency_ladder_drawing", "method_drawing"]
