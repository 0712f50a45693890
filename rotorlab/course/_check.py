"""``check(exercise_id, answer)``: right, close or wrong, with the tolerance and a hint."""

from __future__ import annotations

import functools
import importlib
import math
from numbers import Real

import numpy as np

from ._exercise import UNIT_SLIPS, Choice, Exercise, Numeric, Open, Verdict, _check_id

#: the notebooks that pose exercises: their registries are modules ``nbNN`` of this package
NOTEBOOKS = ("01", "02", "03", "04", "05", "06", "07", "08", "10")


def exercises(notebook: str) -> tuple[Exercise, ...]:
    """The exercises of course notebook ``notebook`` (one of :data:`NOTEBOOKS`), in order."""
    if notebook not in NOTEBOOKS:
        raise ValueError(f"notebook={notebook!r}: the course notebooks with exercises are "
                         f"{', '.join(NOTEBOOKS)}")
    return importlib.import_module(f".nb{notebook}", __package__).EXERCISES


def exercise(exercise_id: str) -> Exercise:
    """The exercise with id ``"NN.k"``."""
    notebook = _check_id(exercise_id)[:2]
    found = {e.id: e for e in exercises(notebook)}
    if exercise_id not in found:
        raise ValueError(f"exercise_id={exercise_id!r}: notebook {notebook} has the "
                         f"exercises {', '.join(found)}")
    return found[exercise_id]


@functools.cache
def reference(exercise_id: str) -> np.ndarray:
    """The reference answer of a numeric exercise, as a float array (computed once)."""
    ex = exercise(exercise_id)
    if not isinstance(ex, Numeric):
        raise ValueError(f"exercise {exercise_id} is a {ex.kind} question, not a numeric one")
    value = np.atleast_1d(np.asarray(ex.answer(), dtype=float))
    if value.ndim != 1 or not np.all(np.isfinite(value)):
        raise RuntimeError(f"exercise {exercise_id}: the reference answer {value!r} is not a "
                           "finite value or a flat sequence of them")
    return value


def check(exercise_id: str, answer) -> Verdict:
    """Check an answer to a course exercise without revealing the solution.

    Parameters
    ----------
    exercise_id : str
        ``"NN.k"``: exercise k of course notebook NN, as the notebook names it.
    answer
        A numeric exercise: a number (or as many numbers as asked, in a sequence) in SI
        units unless the exercise asks otherwise. A concept question: the option's letter.
        An open question: your answer as text. ``...`` or ``None``: not answered yet.

    Returns
    -------
    Verdict
        ``right``, ``close`` (within a few tolerances: rounding, or a small slip), ``wrong``
        (with a hint, and the probable slip when the answer is off by a unit factor),
        ``unanswered`` or, for an open question, ``open`` with what a good answer discusses.
    """
    ex = exercise(exercise_id)
    if answer is ... or answer is None:
        asked = ex.asked if isinstance(ex, Numeric) else (
            "the letter of your choice" if isinstance(ex, Choice) else "your answer, as text")
        return Verdict(ex.id, "unanswered",
                       f"{ex.id} ({ex.title}): no answer yet. Replace ... with {asked}.")
    if isinstance(ex, Choice):
        return _check_choice(ex, answer)
    if isinstance(ex, Open):
        return _check_open(ex, answer)
    return _check_numeric(ex, answer)


def _check_choice(ex: Choice, answer) -> Verdict:
    if not isinstance(answer, str):
        raise TypeError(f"answer={answer!r}: exercise {ex.id} wants the letter of an option, "
                        f"one of {', '.join(sorted(ex.options))}")
    letter = answer.strip().lower().strip("()").strip()
    if letter not in ex.options:
        raise ValueError(f"answer={answer!r}: exercise {ex.id} has the options "
                         f"{', '.join(sorted(ex.options))}")
    verdict = "right" if letter == ex.correct else "wrong"
    return Verdict(ex.id, verdict, f"{ex.id} {verdict}: ({letter}) {ex.why[letter]}")


def _check_open(ex: Open, answer) -> Verdict:
    if not isinstance(answer, str):
        raise TypeError(f"answer={answer!r}: exercise {ex.id} is an open question; write your "
                        "answer as text")
    points = "\n".join(f"  - {p}" for p in ex.points)
    return Verdict(ex.id, "open", f"{ex.id} ({ex.title}) has no single answer. Compare yours "
                                  f"with what a good answer discusses:\n{points}")


def _shown(ex: Numeric, values: np.ndarray) -> str:
    unit = f" {ex.display_unit}" if ex.display_unit else ""
    text = ", ".join(f"{v * ex.display_scale:.4g}" for v in values)
    return f"({text}){unit}" if values.size > 1 else f"{text}{unit}"


def _as_values(ex: Numeric, answer, n: int) -> np.ndarray:
    if isinstance(answer, bool | str) or not (
            isinstance(answer, Real | np.ndarray | list | tuple)):
        raise TypeError(f"answer={answer!r}: exercise {ex.id} wants {ex.asked} as a number"
                        + (f" or {n} numbers" if n > 1 else ""))
    values = np.atleast_1d(np.asarray(answer, dtype=float)).ravel()
    if values.size != n:
        raise ValueError(f"answer={answer!r}: exercise {ex.id} wants {n} value(s) "
                         f"({ex.asked}), got {values.size}")
    return values


def _unit_slip(ratio: np.ndarray, rtol: float) -> str | None:
    for factor, slip in UNIT_SLIPS:
        if np.all(np.abs(ratio / factor - 1) <= rtol):
            return slip
    return None


def _check_numeric(ex: Numeric, answer) -> Verdict:
    ref = reference(ex.id)
    values = _as_values(ex, answer, ref.size)
    if not np.all(np.isfinite(values)):
        return Verdict(ex.id, "wrong", f"{ex.id} wrong: {_shown(ex, values)} is not a finite "
                                       f"number. Hint: {ex.hint}")
    scale = np.where(ref != 0, np.abs(ref), 1.0)  # a zero reference: an absolute tolerance
    error = float(np.max(np.abs(values - ref) / scale))
    pct = f"{100 * ex.rtol:.2g} %"
    if error <= ex.rtol:
        return Verdict(ex.id, "right", f"{ex.id} right: within {pct} of the answer.")
    if error <= ex.close:
        return Verdict(ex.id, "close",
                       f"{ex.id} close: {_shown(ex, values)} is within "
                       f"{100 * ex.close:.2g} % but not {pct} ({ex.why_rtol}). Check your "
                       "rounding and the values you read.")
    slip = None
    if np.all(ref != 0) and np.all(values != 0):
        slip = _unit_slip(values / ref, ex.close)
    said = f" It looks like {slip}" if slip else ""
    off = "far " if not math.isfinite(error) or error > 1 else ""
    return Verdict(ex.id, "wrong", f"{ex.id} wrong: {_shown(ex, values)} is {off}off."
                                   f"{said} Hint: {ex.hint}")


def explain(exercise_id: str) -> str:
    """Every option of a concept question with why it is right or wrong (for solutions), as
    Markdown."""
    ex = exercise(exercise_id)
    if not isinstance(ex, Choice):
        raise ValueError(f"exercise {exercise_id} is a {ex.kind} question, not a choice")
    return "\n".join(f"- **({k})** {ex.options[k]} — "
                     f"{'**right.**' if k == ex.correct else 'wrong.'} {ex.why[k]}"
                     for k in sorted(ex.options))
