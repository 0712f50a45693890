"""rotorlab.course.check: the verdicts a student gets, on exercises made up here (so that
these tests do not move when a notebook's exercises change), and the registry's rules."""

import math

import numpy as np
import pytest

from rotorlab import course
from rotorlab.course import Choice, Numeric, Open, _check


@pytest.fixture
def registry(monkeypatch):
    """Notebook "01" of these tests: a numeric exercise with reference 0.025 m, one with two
    values, a concept question and an open one."""
    made_up = (
        Numeric("01.1", "a length", lambda: 0.025, asked="the length, in m", rtol=0.01,
                why_rtol="1 %: read from a chart", hint="think of the radius", kind="inverse",
                display_unit="mm", display_scale=1e3),
        Numeric("01.2", "two speeds", lambda: (100.0, 250.0), asked="two speeds, in rad/s",
                rtol=0.02, why_rtol="2 %", hint="two critical speeds"),
        Choice("01.3", "which way", {"a": "forward", "b": "backward"}, "b",
               {"a": "no: between the criticals it runs backward", "b": "yes: backward"}),
        Open("01.4", "discuss", ("the damping", "the supports")),
    )
    monkeypatch.setattr(_check, "exercises", lambda notebook: made_up)
    _check.reference.cache_clear()
    yield made_up
    _check.reference.cache_clear()


@pytest.mark.parametrize("answer, verdict", [
    (0.025, "right"),
    (0.02524, "right"),      # 0.96 % off: inside 1 %
    (0.0253, "close"),       # 1.2 %: inside 5 × 1 %
    (0.0262, "close"),       # 4.8 %
    (0.0264, "wrong"),       # 5.6 %
    (25.0, "wrong"),         # mm for m
    (-0.025, "wrong"),
    (..., "unanswered"),
    (None, "unanswered"),
    (np.float32(0.025), "right"),
    ([0.025], "right"),
])
def test_numeric_verdicts(registry, answer, verdict):
    assert course.check("01.1", answer).verdict == verdict


def test_a_right_answer_says_the_tolerance_and_never_the_answer(registry):
    message = str(course.check("01.1", 0.025))
    assert message == "01.1 right: within 1 % of the answer."
    for wrong in (0.0253, 0.03, 25.0, 0.05):
        text = str(course.check("01.1", wrong))
        assert "25 mm" not in text and "0.025" not in text, text


def test_a_close_answer_says_why_the_tolerance_is_what_it_is(registry):
    text = str(course.check("01.1", 0.0253))
    assert "25.3 mm is within 5 % but not 1 %" in text
    assert "1 %: read from a chart" in text


@pytest.mark.parametrize("factor, slip", [
    (1e3, "factor 1000"), (1e-3, "factor 1/1000"), (2 * math.pi, "factor 2π"),
    (1 / (2 * math.pi), "factor 1/(2π)"), (60, "factor 60"), (30 / math.pi, "factor 30/π"),
    (2.0, "a diameter where a radius is asked"), (0.5, "a radius where a diameter is asked"),
])
def test_a_unit_slip_is_named(registry, factor, slip):
    text = str(course.check("01.1", 0.025 * factor * 1.01))  # and 1 % of rounding on top
    assert "wrong" in text and slip in text and "Hint: think of the radius" in text


def test_an_answer_off_by_no_known_factor_gets_the_hint_only(registry):
    text = str(course.check("01.1", 0.025 * 3.3))
    assert "looks like" not in text and "Hint: think of the radius" in text


def test_several_values_are_checked_each(registry):
    assert course.check("01.2", (100.0, 250.0)).right
    assert course.check("01.2", np.array([101.0, 249.0])).right
    assert course.check("01.2", (100.0, 260.0)).verdict == "close"
    with pytest.raises(ValueError, match="wants 2 value"):
        course.check("01.2", 100.0)


def test_nan_is_wrong_not_an_error(registry):
    verdict = course.check("01.1", float("nan"))
    assert verdict.verdict == "wrong" and "not a finite number" in verdict.message


@pytest.mark.parametrize("answer", ["0.025", True, {"d": 0.025}])
def test_a_numeric_exercise_rejects_what_is_not_a_number(registry, answer):
    with pytest.raises(TypeError, match="answer="):
        course.check("01.1", answer)


def test_a_concept_question_explains_the_chosen_option(registry):
    assert str(course.check("01.3", "b")) == "01.3 right: (b) yes: backward"
    assert str(course.check("01.3", " (A) ")) == ("01.3 wrong: (a) no: between the criticals "
                                                  "it runs backward")
    with pytest.raises(ValueError, match="has the options a, b"):
        course.check("01.3", "c")
    with pytest.raises(TypeError, match="letter"):
        course.check("01.3", 2)
    explained = course.explain("01.3")
    assert "**(b)** backward — **right.**" in explained and "**(a)** forward — wrong." in explained


def test_an_open_question_lists_what_a_good_answer_discusses(registry):
    verdict = course.check("01.4", "It depends on the supports.")
    assert verdict.verdict == "open"
    assert "  - the damping\n  - the supports" in verdict.message
    with pytest.raises(TypeError, match="as text"):
        course.check("01.4", 3.0)


@pytest.mark.parametrize("bad, match", [
    ("1.1", "an exercise id is 'NN.k'"), (4.1, "an exercise id is 'NN.k'"),
    ("01.9", "notebook 01 has the exercises 01.1, 01.2, 01.3, 01.4"),
])
def test_an_unknown_exercise_is_named(registry, bad, match):
    with pytest.raises(ValueError, match=match):
        course.check(bad, 1.0)


def test_an_unknown_notebook_is_named():
    with pytest.raises(ValueError, match="notebook='42'"):
        course.exercises("42")


def test_the_reference_is_computed_once(monkeypatch):
    calls = []
    made_up = (Numeric("01.1", "x", lambda: calls.append(1) or 2.0, asked="x", rtol=0.1,
                       why_rtol="10 %", hint="h"),)
    monkeypatch.setattr(_check, "exercises", lambda notebook: made_up)
    _check.reference.cache_clear()
    try:
        for _ in range(3):
            course.check("01.1", 2.0)
        assert calls == [1]
    finally:
        _check.reference.cache_clear()


def test_a_reference_that_is_not_finite_is_an_error_not_a_verdict(monkeypatch):
    made_up = (Numeric("01.1", "x", lambda: float("nan"), asked="x", rtol=0.1, why_rtol="10 %",
                       hint="h"),)
    monkeypatch.setattr(_check, "exercises", lambda notebook: made_up)
    _check.reference.cache_clear()
    try:
        with pytest.raises(RuntimeError, match="not a finite value"):
            course.check("01.1", 1.0)
    finally:
        _check.reference.cache_clear()


@pytest.mark.parametrize("make, match", [
    (lambda: Numeric("1", "t", float, asked="x", rtol=0.1, why_rtol="", hint=""), "'NN.k'"),
    (lambda: Numeric("01.1", "t", float, asked="x", rtol=0.0, why_rtol="", hint=""), "rtol"),
    (lambda: Numeric("01.1", "t", float, asked="x", rtol=0.1, why_rtol="", hint="",
                     close_rtol=0.05), "close_rtol"),
    (lambda: Numeric("01.1", "t", float, asked="x", rtol=0.1, why_rtol="", hint="",
                     kind="guess"), "kind"),
    (lambda: Choice("01.1", "t", {"a": "x"}, "a", {"a": ""}), "two options"),
    (lambda: Choice("01.1", "t", {"a": "x", "b": "y"}, "c", {"a": "", "b": ""}), "correct"),
    (lambda: Choice("01.1", "t", {"a": "x", "b": "y"}, "a", {"a": ""}), "explanation"),
    (lambda: Open("01.1", "t", ()), "discusses"),
])
def test_an_exercise_is_validated_when_it_is_written(make, match):
    with pytest.raises(ValueError, match=match):
        make()
