"""The course notebooks and their MyST sources (``tools/course.py``).

* (a) Every committed notebook ``notebooks/NN_name.ipynb`` is what its source
  ``notebooks/NN_name.md`` builds: cell types, sources, ids, metadata, stripped outputs.
* (b) ``check`` fails, naming the notebook and the cell, when a source and its notebook differ.
* (c) The code cells of every source pass ruff with the package's configuration, minus the rules
  that cannot apply to notebook code (``DROPPED``).
* (d) The build is deterministic: building a notebook twice gives the same bytes.
* (e) No markdown cell of a source types a number of 4 or more significant digits other than
  the data values of ``DATA_VALUES``: computed numbers are rendered from code (issue 12, §2).
"""

from __future__ import annotations

import importlib.util
import json
import re
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
PYPROJECT = ROOT / "pyproject.toml"


def _load_course():
    spec = importlib.util.spec_from_file_location("course", ROOT / "tools" / "course.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("course", module)
    spec.loader.exec_module(module)
    return module


course = _load_course()
SOURCES = course.sources()


def test_every_course_notebook_has_a_source():
    # a renamed folder or a glob that matches nothing must not make the tests pass vacuously
    # 01-08 and the capstone 10 (09, the virtual modal test, is to come)
    assert [p.stem[:2] for p in SOURCES] == [*(f"{n:02d}" for n in range(1, 9)), "10"], [
        p.name for p in SOURCES]
    numbered = sorted(p.stem for p in NOTEBOOKS.glob("*.ipynb") if course.NAME.match(p.stem))
    assert [p.stem for p in SOURCES] == numbered


# ------------------------------------------------------------------ (a) check passes
def test_committed_notebooks_match_their_myst_sources(capsys):
    problems = course.check()
    assert not problems, "\n".join(problems) + "\n(run: python tools/course.py build NN)"
    assert course.main(["check"]) == 0
    assert f"{len(SOURCES)} notebook(s) match their MyST sources" in capsys.readouterr().out


def test_ids_are_the_notebook_number_and_the_cell_position():
    nb = course.notebook_from_source(NOTEBOOKS / "06_support_models.md")
    assert [c.id for c in nb.cells] == [f"06-{i:02d}" for i in range(len(nb.cells))]
    checked = [c for c in nb.cells if course.is_checked(c)]
    assert checked and all(c.cell_type == "code" for c in checked)


def test_names_select_sources():
    assert [p.stem for p in course.select(["03", "notebooks/06_support_models.ipynb"])] == [
        "03_load_distribution", "06_support_models"]
    assert course.select(["01_hertz_contact"]) == [NOTEBOOKS / "01_hertz_contact.md"]
    with pytest.raises(SystemExit, match="no single course notebook"):
        course.select(["99"])


# ------------------------------------------------------------------ (b) check can fail
@pytest.fixture
def copy_01(tmp_path):
    """A temporary notebooks folder holding 01's source and committed notebook."""
    for suffix in (".md", ".ipynb"):
        shutil.copy(NOTEBOOKS / f"01_hertz_contact{suffix}", tmp_path)
    assert course.check(directory=tmp_path) == []
    return tmp_path


def _replace_once(path: Path, old: str, new: str):
    text = path.read_text(encoding="utf-8")
    assert text.count(old) == 1, old
    path.write_text(text.replace(old, new), encoding="utf-8")


def test_check_fails_when_a_source_word_changes(copy_01, capsys):
    _replace_once(copy_01 / "01_hertz_contact.md", "a handful of tiny contact ellipses",
                  "a handful of small contact ellipses")
    problems = course.check(directory=copy_01)
    assert len(problems) == 1, problems
    assert "01_hertz_contact.ipynb, cell 0 (id 01-00): source differs" in problems[0]
    assert "-A ball bearing carries its load through a handful of small contact" in problems[0]
    assert "+A ball bearing carries its load through a handful of tiny contact" in problems[0]
    assert "python tools/course.py build 01" in problems[0]


def test_check_fails_when_the_notebook_is_edited_without_its_source(copy_01):
    path = copy_01 / "01_hertz_contact.ipynb"
    nb = nbformat.read(path, as_version=4)
    nb.cells[1].source = nb.cells[1].source.replace("import math", "import cmath")
    nb.cells[3].id = "random-id"
    nb.cells[1].outputs = [nbformat.v4.new_output("stream", text="left over\n")]
    nb.metadata["jupytext"] = {"default_lexer": "ipython3"}  # what Jupyter's save adds
    nbformat.write(nb, path)
    text = "\n".join(course.check(directory=copy_01))
    assert "cell 1 (id 01-01): source differs" in text
    assert "\n    -import math\n    +import cmath" in text
    assert "cell 3 (id 01-03): id 'random-id', the build gives '01-03'" in text
    assert "cell 1 (id 01-01): outputs or an execution count the build strips" in text
    assert "notebook metadata ['jupytext'] that the build does not write" in text


def test_check_fails_on_a_missing_cell_or_a_missing_notebook(copy_01):
    path = copy_01 / "01_hertz_contact.ipynb"
    nb = nbformat.read(path, as_version=4)
    n = len(nb.cells)
    del nb.cells[-1]
    nbformat.write(nb, path)
    assert any(f"{n - 1} cells" in p and f"gives {n}" in p
               for p in course.check(directory=copy_01))
    path.unlink()
    (problem,) = course.check(directory=copy_01)
    assert "01_hertz_contact.ipynb: missing" in problem


def test_the_command_line_check_exits_1_on_a_difference(copy_01, monkeypatch, capsys):
    _replace_once(copy_01 / "01_hertz_contact.md", "Units: rotorlab works in SI",
                  "Units: rotorlab works in CGS")
    monkeypatch.setattr(course, "NOTEBOOKS", copy_01)
    assert course.main(["check"]) == 1
    err = capsys.readouterr().err
    assert "01_hertz_contact.ipynb, cell 0 (id 01-00): source differs" in err
    assert "1 difference(s)" in err


# ------------------------------------------------------------------ (c) lint the code cells
#: Rules of the package's ruff configuration that cannot apply to notebook code, where a file
#: is a sequence of cells: E501, code cells are content and may be long; E402, a notebook imports
#: at the top of the cell that needs it (the app in the last cell), not of the file; B018, the
#: last expression of a cell is its displayed result (``App().widget``), not a useless
#: expression. Ruff's own notebook mode exempts the last two in the same way.
DROPPED = ("E501", "E402", "B018")


def _joined_code(source: Path) -> tuple[str, list[tuple[int, int, str]]]:
    """The code cells of a MyST source as one Python text, and (first line, cell index, id)
    of each, to name the cell of a finding."""
    nb = course.notebook_from_source(source)
    parts, starts, line = [], [], 1
    for i, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        header = f"# %% cell {i} ({cell.id})"
        parts.append(header + "\n" + cell.source + "\n")
        starts.append((line + 1, i, cell.id))
        line += 2 + cell.source.count("\n") + 1  # header, the source, a blank line
    return "\n".join(parts), starts


def _ruff(path: Path) -> list[dict]:
    config = tomllib.loads(PYPROJECT.read_text(encoding="utf-8"))["tool"]["ruff"]["lint"]
    ignore = sorted(set(config.get("ignore", [])) | set(DROPPED))
    cmd = [sys.executable, "-m", "ruff", "check", "--no-cache", "--output-format", "json",
           "--config", str(PYPROJECT), "--config", f"lint.ignore = {json.dumps(ignore)}",
           str(path)]
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert done.returncode in (0, 1), done.stderr
    return json.loads(done.stdout)


@pytest.mark.parametrize("source", SOURCES, ids=[p.stem for p in SOURCES])
def test_code_cells_pass_ruff(source, tmp_path):
    text, starts = _joined_code(source)
    path = tmp_path / f"{source.stem}.py"
    path.write_text(text, encoding="utf-8")
    bad = []
    for f in _ruff(path):
        row = f["location"]["row"]
        first, i, cell_id = max(s for s in starts if s[0] <= row)
        bad.append(f"{source.name} cell {i} ({cell_id}), line {row - first + 1}: "
                   f"{f['code'] or 'syntax error'} {f['message']}")
    assert not bad, "ruff on the code cells:\n" + "\n".join(bad)


def test_the_lint_finds_an_error_in_a_cell(tmp_path):
    # the lint above must be able to fail: an unused import and an f-string without a field
    source = tmp_path / "09_lint_probe.md"
    source.write_text("# probe\n\n```{code-cell} ipython3\nimport os\n```\n\nText.\n\n"
                      "```{code-cell} ipython3\nx = 1\nprint(f\"x\")\n```\n", encoding="utf-8")
    text, starts = _joined_code(source)
    path = tmp_path / "probe.py"
    path.write_text(text, encoding="utf-8")
    found = {(f["code"], f["location"]["row"]) for f in _ruff(path)}
    assert {c for c, _ in found} == {"F401", "F541"}
    assert [(first, i) for first, i, _ in starts] == [(2, 1), (5, 3)]
    (f541_row,) = [r for c, r in found if c == "F541"]
    assert max(s for s in starts if s[0] <= f541_row)[1] == 3


# ------------------------------------------------------------------ (d) deterministic build
def test_building_01_twice_gives_the_same_bytes(tmp_path):
    source = NOTEBOOKS / "01_hertz_contact.md"
    first = course.build_notebook(source, tmp_path / "a" / "01_hertz_contact.ipynb")
    second = course.build_notebook(source, tmp_path / "b" / "01_hertz_contact.ipynb")
    assert first.read_bytes() == second.read_bytes()
    # and the build is what check compares against: a fresh build passes it
    shutil.copy(source, tmp_path / "a")
    assert course.check(directory=tmp_path / "a") == []


# ------------------------------------------------------------------ (e) no typed computed numbers
#: A number in a markdown cell: digits, optionally grouped in thousands by a space, a thin space
#: or LaTeX's "\," ("31\,623", "16 267"), with a fractional part. A token with two or more dots
#: is a section or equation number ("3.1.1.1"); a number glued to a letter is a name ("E26").
NUMBER = re.compile(r"(?<![\w.§])\d+(?:(?:[ \u2009\u202f]|\\,)\d{3}(?!\d))*(?:\.\d+)*\.?")

#: The numbers of 4 or more significant digits that the markdown may type, because they are data
#: or given, not computed by the notebook: value (as written, without grouping) -> where from.
#: Anything else of that precision in prose must come from the computation that produces it
#: (a hidden ``display(Markdown(...))`` cell), so that it cannot go stale (issue 12, §2).
DATA_VALUES = {
    # bearing designations
    "6206": "the thesis bearing", "6205": "CWRU drive-end bearing", "6203": "CWRU fan-end bearing",
    # years of the references cited
    **{year: "a reference's year" for year in (
        "1901", "1919", "1933", "1968", "1977", "1978", "1983", "1997", "2006", "2007", "2011")},
    # constants of published formulas
    "1.0339": "Brewe–Hamrock fit (thesis eqs. 3.15–3.17)", "0.6360": "Brewe–Hamrock fit",
    "1.0003": "Brewe–Hamrock fit", "0.5968": "Brewe–Hamrock fit",
    "1.5277": "Brewe–Hamrock fit", "0.6023": "Brewe–Hamrock fit",
    "31623": "10^4.5, N/mm^1.5 in N/m^1.5",
    "0.2288": "J_r(0.5), Harris & Kotzalas Table 7.1",
    # the thesis's data and their documented corrections
    "9.2201": "thesis Table 4.7", "9.6880": "thesis Table 4.7",
    "18.01": "Table 4.6 corrected, docs/thesis-errata.md E26",
    "27.99": "Table 4.6 corrected, docs/thesis-errata.md E26",
    "9693": "thesis Table 4.4 (inner ring's natural frequency)",
    "27.21": "thesis Table 6.1, measured", "31.35": "thesis Table 6.1, measured",
    "44.72": "thesis Table 6.1, measured", "169.27": "thesis Table 6.1, measured",
    "174.48": "thesis Table 6.1, measured",
    # givens of an exercise or a setting
    "1797": "the CWRU rig's speed, rpm", "162.2": "notebook 02, exercise 1 (given spectrum)",
    "324.4": "notebook 02, exercise 1 (given spectrum)",
    "8192": "notebook 08, exercise 1 (nperseg)",
}


def significant_digits(token: str) -> tuple[int, str]:
    """(number of significant digits, the number without grouping) of a NUMBER token; 0 for a
    section number. Leading zeros never count; an integer's trailing zeros do not either
    ("1500" has 2), a decimal's do ("70.90" has 4)."""
    token = token.rstrip(".")
    if token.count(".") > 1:
        return 0, token
    digits = re.sub(r"[ \u2009\u202f]|\\,", "", token)
    if "." in digits:
        return len(digits.replace(".", "").lstrip("0")), digits
    return len(digits.strip("0")), digits


def typed_numbers(source: Path) -> list[str]:
    """The numbers of 4 or more significant digits in the markdown cells of a MyST source that
    are not in DATA_VALUES, each with its cell and context."""
    found = []
    for i, cell in enumerate(course.read_source(source).cells):
        if cell.cell_type != "markdown":
            continue
        for m in NUMBER.finditer(cell.source):
            n, value = significant_digits(m.group(0))
            if n >= 4 and value not in DATA_VALUES:
                context = cell.source[max(0, m.start() - 50):m.end() + 20].replace("\n", " ")
                found.append(f"{source.name} cell {i}: {value} in ...{context}...")
    return found


@pytest.mark.parametrize("source", SOURCES, ids=[p.stem for p in SOURCES])
def test_no_computed_number_is_typed_in_the_prose(source):
    bad = typed_numbers(source)
    assert not bad, ("numbers of 4+ significant digits typed in markdown; render them from the "
                     "computation (a hide-input display(Markdown(...)) cell) or, if they are "
                     "data, add them to DATA_VALUES:\n" + "\n".join(bad))


@pytest.mark.parametrize("token, expected", [
    ("3.545", (4, "3.545")), ("70.90", (4, "70.90")), ("0.0237", (3, "0.0237")),
    ("1500", (2, "1500")), ("16 267", (5, "16267")), ("31\\,623", (5, "31623")),
    ("10 000", (1, "10000")), ("3.1.1.1", (0, "3.1.1.1")), ("3.58.", (3, "3.58")),
])
def test_significant_digits(token, expected):
    (m,) = NUMBER.finditer(token)
    assert m.group(0) == token
    assert significant_digits(token) == expected


def test_the_number_guard_finds_a_typed_number(tmp_path):
    # the guard above must be able to fail: a computed number typed in, beside data it allows,
    # numbers in names and section numbers, and the same number in a code cell (not prose)
    source = tmp_path / "09_probe.md"
    source.write_text("# probe\n\nThe 6206 (§3.1.1.1, E26) gives BPFO = 70.90 Hz at 1200 rpm, "
                      "order 3.545; the thesis measured 27.21 Hz.\n\n```{code-cell} ipython3\n"
                      "print(3.5451)\n```\n", encoding="utf-8")
    bad = typed_numbers(source)
    assert [b.split(" in ")[0] for b in bad] == ["09_probe.md cell 0: 70.90",
                                                 "09_probe.md cell 0: 3.545"]
