"""The three kinds of exercise a course notebook poses, and the verdict ``check`` gives.

An exercise is a frozen description: its id ``"NN.k"`` (notebook NN, exercise k), a short
title, what kind of task it is, and what a right answer is. The reference answer of a numeric
exercise is a function, computed by rotorlab when a student first checks an answer, so the key
is the physics and not a typed number.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

#: "NN.k": notebook number (two digits) and the exercise's number in it
EXERCISE_ID = re.compile(r"^(\d\d)\.(\d+)$")
#: the kinds a numeric exercise may be: compute a value, or find the input that gives one
NUMERIC_KINDS = ("computation", "inverse", "design")

#: factors between a wrong answer and the right one that are a slip of units, not of physics,
#: and what the slip probably was
UNIT_SLIPS = (
    (1e3, "a factor 1000: mm or kN or g where the SI unit is m, N or kg?"),
    (1e-3, "a factor 1/1000: m where mm is asked, or N where kN?"),
    (1e6, "a factor 10^6: MPa or mm² where Pa or m² are asked?"),
    (1e-6, "a factor 10^-6: Pa or m² where MPa or mm² are asked?"),
    (2 * math.pi, "a factor 2π: rad/s where Hz is asked?"),
    (1 / (2 * math.pi), "a factor 1/(2π): Hz where rad/s is asked?"),
    (60.0, "a factor 60: rpm where Hz (rev/s) is asked?"),
    (1 / 60.0, "a factor 1/60: Hz where rpm is asked?"),
    (30 / math.pi, "a factor 30/π: rpm where rad/s is asked?"),
    (math.pi / 30, "a factor π/30: rad/s where rpm is asked?"),
    (2.0, "a factor 2: a diameter where a radius is asked, a peak-to-peak value for a peak, "
          "or two bearings for one?"),
    (0.5, "a factor 1/2: a radius where a diameter is asked, or one bearing for two?"),
)


def _check_id(exercise_id: str, notebook: str | None = None) -> str:
    if not isinstance(exercise_id, str) or EXERCISE_ID.match(exercise_id) is None:
        raise ValueError(f"exercise_id={exercise_id!r}: an exercise id is 'NN.k', notebook NN "
                         "and exercise k, e.g. '04.1'")
    if notebook is not None and not exercise_id.startswith(notebook + "."):
        raise ValueError(f"exercise_id={exercise_id!r} is not an exercise of notebook {notebook}")
    return exercise_id


@dataclass(frozen=True)
class Numeric:
    """A numeric answer: one value or a fixed number of values, in SI units.

    Parameters
    ----------
    id, title : str
        ``"NN.k"`` and a few words naming the task.
    answer : callable
        ``answer() -> float | tuple[float, ...]``: the reference answer in SI units,
        computed with rotorlab (called once, on the first check).
    asked : str
        What the answer is, with its unit, as the student cell says it, e.g.
        ``"the shaft diameter d, in m"``.
    rtol : float
        Relative tolerance of a right answer; state in ``why_rtol`` why it is that size
        (rounding a chart, a closed form against a numerical model, ...).
    why_rtol : str
        Why the tolerance is ``rtol``; shown with a close answer.
    hint : str
        What to reconsider when the answer is wrong; never the answer itself.
    close_rtol : float, optional
        Relative distance still called close (default ``5 * rtol``).
    kind : {"computation", "inverse", "design"}
        Compute a value; find the input that gives a wanted output; choose a design.
    display_unit, display_scale : str, float
        How values are shown in messages: ``value * display_scale`` followed by
        ``display_unit`` (e.g. ``"mm"``, ``1e3``); default SI as given.
    """

    id: str
    title: str
    answer: Callable[[], float | tuple[float, ...]] = field(repr=False)
    asked: str
    rtol: float
    why_rtol: str
    hint: str
    close_rtol: float | None = None
    kind: str = "computation"
    display_unit: str = ""
    display_scale: float = 1.0

    def __post_init__(self):
        _check_id(self.id)
        if self.kind not in NUMERIC_KINDS:
            raise ValueError(f"kind={self.kind!r}: one of {NUMERIC_KINDS}")
        if not 0 < self.rtol < 1:
            raise ValueError(f"rtol={self.rtol!r}: a relative tolerance in (0, 1)")
        if self.close_rtol is not None and not self.rtol < self.close_rtol:
            raise ValueError(f"close_rtol={self.close_rtol!r} must exceed rtol={self.rtol!r}")
        if not callable(self.answer):
            raise TypeError(f"answer={self.answer!r}: a function returning the reference value")

    @property
    def close(self) -> float:
        return 5 * self.rtol if self.close_rtol is None else self.close_rtol


@dataclass(frozen=True)
class Choice:
    """A concept question: options by letter, one of them right, and why each is or is not.

    Parameters
    ----------
    id, title : str
        ``"NN.k"`` and a few words naming the question.
    options : mapping of str to str
        ``{"a": "option text", ...}``.
    correct : str
        The letter of the right option.
    why : mapping of str to str
        For every option, a sentence on why it is right or wrong; a student who picks it
        reads that sentence.
    """

    id: str
    title: str
    options: Mapping[str, str]
    correct: str
    why: Mapping[str, str]
    kind: str = field(default="concept", init=False)

    def __post_init__(self):
        _check_id(self.id)
        object.__setattr__(self, "options", MappingProxyType(dict(self.options)))
        object.__setattr__(self, "why", MappingProxyType(dict(self.why)))
        if len(self.options) < 2:
            raise ValueError(f"{self.id}: a choice needs two options or more")
        if self.correct not in self.options:
            raise ValueError(f"{self.id}: correct={self.correct!r} is not one of the options "
                             f"{sorted(self.options)}")
        if set(self.why) != set(self.options):
            raise ValueError(f"{self.id}: why explains {sorted(self.why)}, the options are "
                             f"{sorted(self.options)}; every option needs its explanation")


@dataclass(frozen=True)
class Open:
    """An open question: no single answer; ``check`` lists what a good answer discusses.

    Parameters
    ----------
    id, title : str
        ``"NN.k"`` and a few words naming the question.
    points : tuple of str
        What a good answer discusses (shown by ``check`` once the student has written one).
    """

    id: str
    title: str
    points: tuple[str, ...]
    kind: str = field(default="open", init=False)

    def __post_init__(self):
        _check_id(self.id)
        object.__setattr__(self, "points", tuple(self.points))
        if not self.points:
            raise ValueError(f"{self.id}: an open question lists what a good answer discusses")


Exercise = Numeric | Choice | Open


@dataclass(frozen=True)
class Verdict:
    """What ``check`` says of an answer: ``verdict`` is ``"right"``, ``"close"``, ``"wrong"``,
    ``"unanswered"`` or ``"open"``; ``message`` says it in words (never the answer)."""

    exercise_id: str
    verdict: str
    message: str

    @property
    def right(self) -> bool:
        return self.verdict == "right"

    def __repr__(self) -> str:  # what a notebook cell shows
        return self.message

    def __str__(self) -> str:
        return self.message
