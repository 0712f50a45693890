"""The repository stands on its own: no path outside it, errata citations that resolve, and
notebook text without stray control characters.

* The project cites nothing outside its repository. The thesis errata it relies on are in
  ``docs/thesis-errata.md``, not in a reading-notes file beside a checkout.
* A citation "``docs/thesis-errata.md``, E7" (also "E1–E6", "E18, E19 and E21–E23") must name
  entries that exist there.
* Notebook sources (the cells of ``notebooks/*.ipynb`` and the MyST Markdown sources
  ``notebooks/NN_name.md`` they are built from, see ``tools/course.py``) hold no ASCII control
  character other than newline and tab. (When the notebooks were generated from Python strings,
  a ``"\\approx"`` in a non-raw string became a BEL followed by "pprox", and markdown showed it
  as "pprox"; a stray control character in a source would do the same.)
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
ERRATA = ROOT / "docs" / "thesis-errata.md"

#: Where a path outside the repository must not appear.
SCANNED = ("notebooks", "tools", "rotorlab", "apps", "docs", "README.md")
#: Text that names a place outside the repository (the shared thesis folder, this
#: machine's checkout, the reading notes that used to be cited).
FORBIDDEN = ("../shared", "shared/thesis", "/work/", "NOTES.md")
#: A relative path that climbs out of the file's own directory.
CLIMB = re.compile(r"(?<![\w.])((?:\.\./)+)([\w.\-]*)")

SKIP_DIRS = {"__pycache__", "node_modules", ".ipynb_checkpoints", "test-artifacts"}
BINARY = {".png", ".jpg", ".jpeg", ".gif", ".ico", ".svg", ".pdf", ".woff", ".woff2", ".ttf",
          ".pyc", ".so", ".nbi", ".nbc", ".npz", ".npy", ".zip", ".gz"}
TEXT = {".py", ".ipynb", ".md", ".csv", ".txt", ".toml", ".cfg", ".ini", ".json", ".yml",
        ".yaml", ".rst", ".html", ".js", ".mjs", ".css"}

#: "thesis-errata.md" (optionally in backticks), a comma, then entries: E7, E1–E6, "E26 and E27".
ENTRY = r"E\d+(?:\s*[–-]\s*E\d+)?"
CITATION = re.compile(r"thesis-errata\.md`?\s*,\s*(" + ENTRY + r"(?:\s*(?:,\s*and|,|and)\s*"
                      + ENTRY + r")*)")
HEADING = re.compile(r"^#{2,6}\s+E(\d+)\b", re.MULTILINE)
#: Every ASCII control character except \t and \n.
CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f]")


def _pruned(name: str) -> bool:
    return name in SKIP_DIRS or name.startswith(".") or name.endswith(".egg-info")


def _files(root: Path):
    if root.is_file():
        yield root
        return
    for top, dirs, names in os.walk(root):
        dirs[:] = sorted(d for d in dirs if not _pruned(d))  # no .git, .venv, caches, builds
        for name in sorted(names):
            yield Path(top) / name


def _text_files(*roots: Path):
    """(path, text) of every text file under ``roots`` (binary files and caches skipped)."""
    for root in roots:
        for path in _files(root):
            if path.suffix.lower() in BINARY:
                continue
            data = path.read_bytes()
            if b"\0" in data:
                continue
            yield path, data.decode("utf-8", errors="replace")


def _notebook_text(raw: str) -> str:
    """All the text of a notebook: the cell sources and the text outputs, joined."""
    nb = json.loads(raw)
    parts = []
    for cell in nb["cells"]:
        parts.append("".join(cell["source"]))
        for out in cell.get("outputs", []):
            parts.append("".join(out.get("text", "")))
            for value in out.get("data", {}).values():
                parts.append("".join(value) if isinstance(value, list) else str(value))
    return "\n".join(parts)


def _lines_with(text: str, needle: str) -> list[str]:
    return [line.strip()[:160] for line in text.splitlines() if needle in line]


# ------------------------------------------------------------------ (a) no outside paths
def test_no_file_names_a_path_outside_the_repository():
    bad = []
    for path, text in _text_files(*(ROOT / s for s in SCANNED)):
        rel = path.relative_to(ROOT)
        bad += [f"{rel}: {needle!r} in {line!r}" for needle in FORBIDDEN
                for line in _lines_with(text, needle)]
        depth = len(rel.parts) - 1  # directories between the repository root and the file
        for m in CLIMB.finditer(text):
            if m.group(1).count("../") > depth:
                bad.append(f"{rel}: {m.group(0)!r} climbs out of the repository")
    assert not bad, "paths outside the repository:\n" + "\n".join(bad)


def test_the_scanned_places_exist():
    # a renamed directory must not make the test above pass vacuously
    for name in SCANNED:
        assert (ROOT / name).exists(), name


# ------------------------------------------------------------------ (b) citations resolve
def _entries() -> list[int]:
    return [int(n) for n in HEADING.findall(ERRATA.read_text(encoding="utf-8"))]


def _cited(group: str) -> list[int]:
    out = []
    for item in re.findall(ENTRY, group):
        ends = [int(n) for n in re.findall(r"\d+", item)]
        out += list(range(ends[0], ends[-1] + 1)) if len(ends) == 2 else ends
    return out


def _citations():
    """(file, cited entry numbers) for every errata citation in the repository's text."""
    found = []
    for path, text in _text_files(ROOT):
        if path.suffix.lower() not in TEXT or path == Path(__file__).resolve():
            continue  # (this file's own examples are not citations)
        if path.suffix == ".ipynb":
            text = _notebook_text(text)
        for m in CITATION.finditer(text):
            found.append((path.relative_to(ROOT), m.group(0), _cited(m.group(1))))
    return found


def test_errata_entries_are_numbered_once_each_from_E1():
    entries = _entries()
    assert entries, "docs/thesis-errata.md has no E<n> entries"
    assert entries == list(range(1, len(entries) + 1)), entries


def test_every_errata_citation_names_an_existing_entry():
    entries = set(_entries())
    citations = _citations()
    assert citations, "nothing cites docs/thesis-errata.md (the citation pattern broke?)"
    bad = [f"{rel}: {text!r} cites E{n}" for rel, text, numbers in citations for n in numbers
           if n not in entries]
    assert not bad, "citations of missing errata entries:\n" + "\n".join(bad)


@pytest.mark.parametrize("text, expected", [
    ("see docs/thesis-errata.md, E26)", [26]),
    ("`docs/thesis-errata.md`, E1–E6, E26 and E27, gives", [1, 2, 3, 4, 5, 6, 26, 27]),
    ("`docs/thesis-errata.md`, E18, E19 and E21–E23, gives", [18, 19, 21, 22, 23]),
    ("(`docs/thesis-errata.md`, E16 and E17).", [16, 17]),
])
def test_the_citation_pattern_reads_lists_and_ranges(text, expected):
    (m,) = CITATION.finditer(text)
    assert _cited(m.group(1)) == expected


# ------------------------------------------------------------------ (c) no control characters
def _sources() -> list[Path]:
    """The MyST Markdown sources of the course notebooks, ``notebooks/NN_name.md``."""
    return sorted(p for p in (ROOT / "notebooks").glob("*.md") if re.match(r"\d\d_", p.name))


def _notebooks() -> list[Path]:
    return sorted((ROOT / "notebooks").glob("*.ipynb"))


def test_there_are_notebooks_and_sources_to_check():
    assert _sources() and _notebooks()
    assert [p.stem for p in _sources()] == [p.stem for p in _notebooks()]


def test_notebook_sources_hold_no_control_characters():
    bad = []
    for path in _notebooks():
        nb = json.loads(path.read_text(encoding="utf-8"))
        for i, cell in enumerate(nb["cells"]):
            for line in "".join(cell["source"]).splitlines():
                if CONTROL.search(line):
                    bad.append(f"{path.name} cell {i} ({cell.get('id')}): {line!r}")
    assert not bad, "control characters in notebook cells:\n" + "\n".join(bad)


def test_myst_sources_hold_no_control_characters():
    bad = []
    for path in _sources():
        text = path.read_text(encoding="utf-8")
        lines = text.split("\n")  # not splitlines(): it splits on \f, \x1c and others
        for m in CONTROL.finditer(text):
            n = text.count("\n", 0, m.start())
            bad.append(f"{path.name}, line {n + 1}: {lines[n]!r}")
    assert not bad, "control characters in the MyST sources:\n" + "\n".join(bad)


def test_notebook_05_writes_approx_as_latex():
    # the known case: "$w \approx 230$" once read "$w <BEL>pprox 230$"
    want = r"$w \approx 230$"
    nb = json.loads((ROOT / "notebooks" / "05_gyroscopic_splitting.ipynb").read_text("utf-8"))
    assert any(want in "".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
    text = (ROOT / "notebooks" / "05_gyroscopic_splitting.md").read_text("utf-8")
    assert want in text
    assert not re.search(r"(?<!\\a)pprox", text), "an 'approx' without its backslash"
