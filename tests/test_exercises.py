"""The course reads like a lesson and its exercises check themselves (notebooks/README.md):

* (a) every notebook poses at least six exercises, mixed in kind: a concept question, two
  computations, an inverse or design problem and an open question, each registered in
  ``rotorlab.course`` with a reference answer rotorlab computes;
* (b) every exercise has an answer cell (``answer = ...`` and ``check``) and a solution
  tagged ``solution`` whose committed output is ``check`` calling it right; no exercise is
  posed in a notebook without its registry entry, or the other way round;
* (c) the student edition has no solution, and keeps every answer cell;
* (d) the notebooks read like lessons: prerequisites and time at the top, short cells, a task
  after each app, at least two drawings made by code and static images of the figures.
"""

import re
import sys
from pathlib import Path

import jupytext
import nbformat
import numpy as np
import pytest

from rotorlab import course

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import course as build  # noqa: E402  (tools/course.py)

SOURCES = {p.stem[:2]: p for p in build.sources()}
NOTEBOOKS = [n for n in course.NOTEBOOKS if n in SOURCES]
CHECK_CALL = re.compile(r"""check\(\s*["'](\d\d\.\d+)["']\s*,\s*([^)]*)\)""")
#: the longest a Markdown cell (theory in short steps) and a code cell (teaching code) may be
MAX_MARKDOWN_LINES, MAX_CODE_LINES = 30, 40


def cells(number):
    return jupytext.read(SOURCES[number], fmt=build.FORMAT).cells


def built(number):
    return nbformat.read(SOURCES[number].with_suffix(".ipynb"), as_version=4)


def text_of(cell) -> str:
    parts = []
    for output in cell.get("outputs", ()):
        if output.output_type == "stream":
            parts.append(output.text)
        elif "text/plain" in output.get("data", {}):
            parts.append(output.data["text/plain"])
    return "".join(parts)


def test_every_course_notebook_with_exercises_has_a_registry():
    assert set(NOTEBOOKS) == set(course.NOTEBOOKS)


# ------------------------------------------------------------------ (a) six, mixed in kind
@pytest.mark.parametrize("number", NOTEBOOKS)
def test_six_exercises_mixed_in_kind(number):
    exercises = course.exercises(number)
    ids = [e.id for e in exercises]
    assert ids == [f"{number}.{k}" for k in range(1, len(ids) + 1)], "numbered 1, 2, 3, ..."
    assert len(exercises) >= 6
    kinds = [e.kind for e in exercises]
    assert "concept" in kinds and "open" in kinds
    assert kinds.count("computation") >= 2
    assert {"inverse", "design"} & set(kinds)


@pytest.mark.parametrize("number", NOTEBOOKS)
def test_reference_answers_are_finite(number):
    for ex in course.exercises(number):
        if isinstance(ex, course.Numeric):
            assert np.all(np.isfinite(course.reference(ex.id))), ex.id


# ------------------------------------------------------------------ (b) answer and solution
@pytest.mark.parametrize("number", NOTEBOOKS)
def test_every_exercise_has_an_answer_cell_and_a_solution_the_check_calls_right(number):
    registered = [e.id for e in course.exercises(number)]
    answer_cells, solved = {}, {}
    for cell in built(number).cells:
        if cell.cell_type != "code":
            continue
        for exercise_id, argument in CHECK_CALL.findall(cell.source):
            if build.is_solution(cell):
                solved[exercise_id] = cell
            elif argument.strip() == "answer" and re.search(r"^answer = \.\.\.", cell.source,
                                                            re.M):
                answer_cells[exercise_id] = cell
    assert sorted(answer_cells) == sorted(registered), "one answer cell per exercise"
    assert sorted(solved) == sorted(registered), "one solution cell per exercise"
    for exercise_id in registered:
        ex = course.exercise(exercise_id)
        answer, solution = answer_cells[exercise_id], solved[exercise_id]
        assert build.is_checked(answer) and text_of(answer).startswith(
            f"{exercise_id} ({ex.title}): no answer yet"), exercise_id
        assert build.is_checked(solution), f"{exercise_id}: its solution's verdict is checked"
        expected = f"{exercise_id} (" if ex.kind == "open" else f"{exercise_id} right"
        assert expected in text_of(solution), (exercise_id, text_of(solution))


@pytest.mark.parametrize("number", NOTEBOOKS)
def test_solutions_are_folded(number):
    for cell in built(number).cells:
        if build.is_solution(cell):
            assert cell.metadata["jupyter"] == {"source_hidden": True, "outputs_hidden": True}


# ------------------------------------------------------------------ (c) the student edition
@pytest.mark.parametrize("number", NOTEBOOKS)
def test_the_student_edition_has_no_solution(number):
    instructor = built(number)
    student = build.edition(instructor, "student")
    assert not [c for c in student.cells if build.is_solution(c)]
    solutions = [c for c in instructor.cells if build.is_solution(c)]
    assert len(student.cells) == len(instructor.cells) - len(solutions) > 0
    asked = {i for c in student.cells for i, a in CHECK_CALL.findall(c.source)}
    assert asked == {e.id for e in course.exercises(number)}, "every answer cell is kept"
    assert build.edition(instructor, "instructor") == instructor


def test_the_edition_command_writes_both(tmp_path):
    written = build.write_edition("student", tmp_path / "s", ["04"])
    assert [p.name for p in written] == [SOURCES["04"].with_suffix(".ipynb").name]
    nb = nbformat.read(written[0], as_version=4)
    assert nb.cells and not [c for c in nb.cells if build.is_solution(c)]
    with pytest.raises(ValueError, match="edition 'teacher'"):
        build.edition(nb, "teacher")


# ------------------------------------------------------------------ (d) reads like a lesson
@pytest.mark.parametrize("number", sorted(SOURCES))
def test_prerequisites_and_time_at_the_top(number):
    head = next(c for c in cells(number) if c.cell_type == "markdown").source
    assert "**Prerequisites.**" in head and "**Time.**" in head


@pytest.mark.parametrize("number", sorted(SOURCES))
def test_cells_are_short(number):
    for i, cell in enumerate(cells(number)):
        limit = MAX_MARKDOWN_LINES if cell.cell_type == "markdown" else MAX_CODE_LINES
        n = len(cell.source.splitlines())
        assert n <= limit, f"cell {i} ({cell.cell_type}) has {n} lines, more than {limit}"


@pytest.mark.parametrize("number", sorted(SOURCES))
def test_a_task_follows_every_app(number):
    source = cells(number)
    for i, cell in enumerate(source):
        if cell.cell_type == "code" and re.search(r"App\(.*\)\.widget\s*$", cell.source, re.M):
            after = next((c for c in source[i + 1:] if c.cell_type == "markdown"), None)
            assert after is not None and after.source.lstrip().startswith("**Try it.**"), (
                f"cell {i} shows an app: the next Markdown cell starts with **Try it.**")


@pytest.mark.parametrize("number", sorted(SOURCES))
def test_at_least_two_drawings_and_static_figures(number):
    code = "\n".join(c.source for c in cells(number) if c.cell_type == "code")
    drawings = set(re.findall(r"\b(\w+_drawing)\(", code))
    assert len(drawings) >= 2, f"drawings made by code: {sorted(drawings)}"
    images = [o for c in built(number).cells for o in c.get("outputs", ())
              if "image/png" in o.get("data", {})]
    assert len(images) >= 2, "the committed notebook shows its figures without a kernel"


@pytest.mark.parametrize("number", sorted(SOURCES))
def test_committed_notebooks_are_light(number):
    # a notebook is read on a code-hosting site and cloned by every student: no widget
    # state, under 1 MB with its static figures (the build's image budget keeps it there)
    path = SOURCES[number].with_suffix(".ipynb")
    assert path.stat().st_size < 1_000_000, f"{path.name}: {path.stat().st_size} bytes"
    assert "widgets" not in built(number).metadata
