"""Build and check the course notebooks from their MyST Markdown sources.

Each course notebook has one source a lecturer edits: ``notebooks/NN_name.md``, in Jupytext's
MyST Markdown format, beside the executed notebook ``notebooks/NN_name.ipynb`` that is
committed and that ``pytest --nbval-lax`` checks. Edit the ``.md`` in any editor, or open either
file in Jupyter with jupytext installed (``jupytext.toml`` at the repository root pairs the two,
so Jupyter saves both), then rebuild the notebook::

    python tools/course.py build              # every notebook
    python tools/course.py build 03 06        # notebooks 03 and 06 (a number, a name or a path)
    python tools/course.py build --no-execute 03   # a draft without outputs (check rejects it)
    python tools/course.py build --no-images 03    # without the figures' static images
    python tools/course.py check              # does every .ipynb match its .md? (no execution)
    python tools/course.py edition student    # build/course-student/: no solution cells
    python tools/course.py edition instructor --out DIR   # the notebooks as built

``build`` reads the MyST source with jupytext, executes it with nbclient in a kernel of the
Python that runs this script (the venv's), and writes ``NN_name.ipynb`` stripped as follows:

* the cell ids are ``"NN-KK"``: the notebook's number and the cell's position (00, 01, ...),
  derived here and not stored in the source, so rebuilding gives no spurious diff (inserting a
  cell renumbers the ones after it);
* every output and execution count is cleared except in the cells whose first line is
  ``# NBVAL_CHECK_OUTPUT``; those hold the plain, rounded, deterministic numbers nbval compares,
  their consecutive stream outputs merged into one (the kernel splits printing by timing);
* the figures a cell shows with plotly are kept as PNG images (the kernel's plotly renderer
  is ``png``: kaleido with the system's Chromium), each at most 160 kB and 600 kB in all
  (later figures keep none), so that a reader without a kernel sees them and the notebook
  stays under 1 MB; a student's kernel shows the interactive figures instead;
* cells tagged ``solution`` (an exercise's solution) are folded: JupyterLab shows them as
  "..." until clicked (``metadata.jupyter.source_hidden``/``outputs_hidden``);
* no widget state, no execution timings; the kernelspec is ``python3`` and the language info is
  the kernel's.

The committed notebooks are the instructor edition. ``edition student`` writes the same
notebooks without their solution cells (no execution; each exercise keeps its answer cell,
whose ``check`` says right, close or wrong, see ``rotorlab.course``).

Running it twice gives identical files.

``check`` executes nothing. For every source (or only those named) it requires the committed
notebook to exist and its cells to equal what the source gives: type, source text, id and
metadata (tags and the like); code cells outside ``# NBVAL_CHECK_OUTPUT`` without outputs, the
checked ones executed; the build's kernelspec and no other notebook metadata (no widget state,
none of what Jupyter adds when it saves the pair). It also rejects a numbered notebook without a
source. If anything differs it prints a diff-like message naming the notebook and the cell, and
exits 1. ``tests/test_course.py`` runs it, so CI fails on a notebook that was edited or saved
without a rebuild, and on a source that was edited without one.

Jupytext is needed here and in the tests only (the ``test`` extra); the rotorlab package does not
depend on it.
"""

from __future__ import annotations

import argparse
import copy
import difflib
import re
import sys
from collections.abc import Iterable, Sequence
from pathlib import Path

import jupytext
import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook, new_raw_cell

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
CHECK = "# NBVAL_CHECK_OUTPUT"
SOLUTION = "solution"
#: plotly's renderer in the build's kernel: figures become PNG images (kaleido, with the
#: system's Chromium), the static figures of the committed notebooks; a student's kernel keeps
#: plotly's interactive default
STATIC_RENDERER = "png"
#: the most a static image may weigh, and all of a notebook's together, bytes (they are
#: committed, base64-encoded: 600 kB of images keep a notebook under 1 MB); figures past the
#: budget keep no image (a reader without a kernel sees the earlier ones)
STATIC_MAX_BYTES = 160_000
STATIC_BUDGET_BYTES = 600_000
EDITIONS = ("student", "instructor")
FORMAT = "md:myst"
KERNELSPEC = {"display_name": "Python 3", "language": "python", "name": "python3"}
#: A course notebook's file name: two digits, an underscore, a name.
NAME = re.compile(r"^(\d\d)_[\w-]+$")
_NEW_CELL = {"code": new_code_cell, "markdown": new_markdown_cell, "raw": new_raw_cell}


# --------------------------------------------------------------------------- sources
def sources(directory: Path | None = None) -> list[Path]:
    """The MyST sources ``NN_name.md`` in ``directory`` (default ``notebooks/``), in order."""
    directory = NOTEBOOKS if directory is None else Path(directory)
    return sorted(p for p in directory.glob("*.md") if NAME.match(p.stem))


def select(names: Sequence[str] | None, directory: Path | None = None) -> list[Path]:
    """The sources named by ``names``: "03", "03_load_distribution", or a path to the .md or
    .ipynb. All of them if ``names`` is empty."""
    available = sources(directory)
    if not names:
        return available
    chosen = []
    for name in names:
        stem = Path(name).stem if name.endswith((".md", ".ipynb")) else Path(name).name
        hits = [p for p in available if p.stem == stem or p.stem.split("_", 1)[0] == stem]
        if len(hits) != 1:
            known = ", ".join(p.stem for p in available)
            raise SystemExit(f"no single course notebook matches {name!r} (sources: {known})")
        if hits[0] not in chosen:
            chosen.append(hits[0])
    return chosen


def read_source(path: Path) -> nbformat.NotebookNode:
    """The MyST source as jupytext reads it (cells and header metadata, no outputs)."""
    return jupytext.read(path, fmt=FORMAT)


def notebook_from_source(path: Path) -> nbformat.NotebookNode:
    """The unexecuted notebook the build makes of a MyST source: its cells (type, source,
    metadata) with the ids "NN-KK", solution cells folded, and the build's notebook
    metadata."""
    number = NAME.match(Path(path).stem)
    if number is None:
        raise ValueError(f"{path}: a course notebook is named NN_name.md")
    cells = []
    for i, cell in enumerate(read_source(path).cells):
        new = _NEW_CELL[cell.cell_type](cell.source, metadata=copy.deepcopy(dict(cell.metadata)))
        new.id = f"{number.group(1)}-{i:02d}"  # stable ids: rebuilding gives no spurious diff
        if is_solution(new):  # JupyterLab shows a folded cell as "..." until it is clicked
            new.metadata["jupyter"] = {"source_hidden": True, "outputs_hidden": True}
        cells.append(new)
    nb = new_notebook(cells=cells)
    nb.metadata["kernelspec"] = dict(KERNELSPEC)
    nb.metadata["language_info"] = {"name": "python"}  # the kernel's replaces it on execution
    return nb


def is_checked(cell) -> bool:
    return cell.cell_type == "code" and cell.source.startswith(CHECK)


def is_solution(cell) -> bool:
    """A cell of an exercise's solution (tag ``solution``): folded in the instructor
    edition, absent from the student edition."""
    return SOLUTION in cell.metadata.get("tags", ())


def is_static_figure(output) -> bool:
    """An output the build keeps outside checked cells: a figure's static image, which a
    reader without a kernel (a code-hosting site) sees in place of the interactive figure."""
    return output.get("output_type") == "display_data" and set(output.get("data", {})) == {
        "image/png"}


# --------------------------------------------------------------------------- build
def _kernel_manager_class():
    """An nbclient kernel manager that starts the kernel of the running Python (the venv's),
    whatever "python3" kernelspec a user or system Jupyter directory holds."""
    from jupyter_client import AsyncKernelManager
    from jupyter_client.kernelspec import KernelSpecManager
    from traitlets import default

    class ThisPythonKernel(AsyncKernelManager):
        @default("kernel_spec_manager")
        def _kernel_spec_manager_default(self):
            # no kernel directories: only the native kernel, i.e. ipykernel on sys.executable
            return KernelSpecManager(kernel_dirs=[])

    return ThisPythonKernel


def execute(nb: nbformat.NotebookNode, cwd: Path, *, images: bool = True
            ) -> nbformat.NotebookNode:
    """Run every cell in a fresh kernel, in directory ``cwd``; a cell's error stops the build.
    With ``images``, plotly figures shown by the cells are rendered as PNG images."""
    import os

    from nbclient import NotebookClient

    if images:
        _require_static_renderer()
        os.environ["PLOTLY_RENDERER"] = STATIC_RENDERER  # the kernel inherits it
    else:
        os.environ.pop("PLOTLY_RENDERER", None)

    client = NotebookClient(nb, timeout=600, kernel_name="python3", record_timing=False,
                            store_widget_state=False,
                            kernel_manager_class=_kernel_manager_class(),
                            resources={"metadata": {"path": str(cwd)}})
    client.execute()
    return nb


def _require_static_renderer() -> None:
    """Fail early, with what to install, if plotly cannot write PNG images here."""
    import plotly.graph_objects as go
    import plotly.io as pio

    try:
        pio.to_image(go.Figure(), format="png", width=20, height=20)
    except Exception as exc:  # kaleido missing, or no Chromium for it
        raise SystemExit("the build renders the notebooks' figures as PNG images with kaleido "
                         "and Chromium (pip install -e '.[test]'; apt-get install chromium); "
                         f"plotly said: {exc}\n(or build with --no-images, a draft)") from exc


def _merged_streams(outputs: list) -> list:
    """Consecutive stream outputs of one name (stdout, stderr) merged into one. How the kernel
    splits a cell's printing into messages depends on timing (it flushes every 0.2 s or so);
    nbval merges them the same way before it compares."""
    merged = []
    for output in outputs:
        last = merged[-1] if merged else None
        if (output.output_type == "stream" and last is not None
                and last.output_type == "stream" and last.name == output.name):
            last.text += output.text
        else:
            merged.append(output)
    return merged


def strip(nb: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """Drop widget state and every output except those of NBVAL_CHECK_OUTPUT cells, whose
    consecutive stream outputs are merged, and the static images of figures."""
    nb.metadata.pop("widgets", None)
    spent = 0
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        cell.metadata.pop("execution", None)
        if is_checked(cell):
            cell.outputs = _merged_streams(cell.outputs)
            continue
        kept = []
        for output in (o for o in cell.outputs if is_static_figure(o)):
            size = len(output.data["image/png"]) * 3 // 4
            if size > STATIC_MAX_BYTES:
                raise SystemExit(f"cell {cell.id}: a static figure of {size / 1e3:.0f} kB, more "
                                 f"than {STATIC_MAX_BYTES / 1e3:.0f} kB; make it smaller")
            if spent + size <= STATIC_BUDGET_BYTES:
                output.metadata = {}
                kept.append(output)
                spent += size
        cell.outputs = kept
        if not cell.outputs:  # nbval refuses a cell with outputs and no execution count
            cell.execution_count = None
    return nb


def build_notebook(source: Path, target: Path | None = None, *, run: bool = True,
                   images: bool = True) -> Path:
    """Build one notebook from its MyST source and write it (by default beside the source).
    The kernel runs in the source's directory, wherever the notebook is written; ``images``:
    the figures' static PNG images are kept (kaleido and Chromium needed)."""
    source = Path(source)
    target = Path(target) if target is not None else source.with_suffix(".ipynb")
    nb = notebook_from_source(source)
    if run:
        nb = execute(nb, source.parent, images=images)
    nb = strip(nb)
    nbformat.validate(nb)
    target.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, target)
    return target


def build(names: Sequence[str] | None = None, *, run: bool = True, images: bool = True,
          directory: Path | None = None) -> list[Path]:
    """Build the named notebooks (all by default) of ``directory`` (``notebooks/``)."""
    written = []
    for source in select(names, directory):
        target = build_notebook(source, run=run, images=images)
        print(f"wrote {_shown(target)} ({target.stat().st_size / 1024:.0f} kB)", flush=True)
        written.append(target)
    return written


# --------------------------------------------------------------------------- check
def _shown(path: Path) -> str:
    try:
        return str(Path(path).resolve().relative_to(ROOT))
    except ValueError:
        return str(path)


def _diff(expected: str, got: str, source: str, notebook: str) -> str:
    lines = difflib.unified_diff(expected.splitlines(), got.splitlines(), fromfile=source,
                                 tofile=notebook, lineterm="", n=1)
    return "\n".join("    " + line for line in lines)


def _compare(source: Path, notebook: Path) -> list[str]:
    """What differs between a MyST source and its committed notebook (empty: nothing)."""
    src, nbk = _shown(source), _shown(notebook)
    rebuild = f"(rebuild: python tools/course.py build {source.stem[:2]})"
    if not notebook.exists():
        return [f"{nbk}: missing; {src} has no built notebook {rebuild}"]
    want = notebook_from_source(source)
    got = nbformat.read(notebook, as_version=4)
    problems = []
    if got.metadata.get("kernelspec") != want.metadata["kernelspec"]:
        problems.append(f"{nbk}: kernelspec {got.metadata.get('kernelspec')} is not the build's "
                        f"{want.metadata['kernelspec']}")
    if "widgets" in got.metadata:
        problems.append(f"{nbk}: holds widget state, which the build drops")
    extra = sorted(set(got.metadata) - {"kernelspec", "language_info", "widgets"})
    if extra:  # e.g. "jupytext", when Jupyter saved the pair: the notebook was not rebuilt
        problems.append(f"{nbk}: notebook metadata {extra} that the build does not write")
    for i, (w, g) in enumerate(zip(want.cells, got.cells, strict=False)):  # lengths: below
        where = f"{nbk}, cell {i} (id {w.id})"
        if g.cell_type != w.cell_type:
            problems.append(f"{where}: a {g.cell_type} cell, but {src} has a {w.cell_type} cell")
        if g.get("id") != w.id:
            problems.append(f"{where}: id {g.get('id')!r}, the build gives {w.id!r}")
        if g.source != w.source:
            problems.append(f"{where}: source differs from {src}\n"
                            + _diff(w.source, g.source, f"{src} (cell {i})", f"{nbk} (cell {i})"))
        metadata = {k: v for k, v in g.metadata.items() if k != "execution"}
        if metadata != dict(w.metadata):
            problems.append(f"{where}: metadata {metadata} differs from the source's "
                            f"{dict(w.metadata)}")
        if w.cell_type == "code" and g.cell_type == "code":
            if is_checked(w) and g.get("execution_count") is None:
                problems.append(f"{where}: a {CHECK} cell that was not executed")
            outputs = g.get("outputs", ())
            kept = all(is_static_figure(o) for o in outputs)
            counted = g.get("execution_count") is not None
            if not is_checked(w) and (not kept or counted != bool(outputs)):
                problems.append(f"{where}: outputs or an execution count the build strips")
    if len(got.cells) != len(want.cells):
        extra = got.cells[len(want.cells):] or want.cells[len(got.cells):]
        first = extra[0].source.splitlines()[0] if extra[0].source else ""
        problems.append(f"{nbk}: {len(got.cells)} cells, {src} gives {len(want.cells)}; the "
                        f"first unmatched one (cell {min(len(got.cells), len(want.cells))}) "
                        f"starts {first!r}")
    if problems:
        problems[-1] += f"\n    {rebuild}"
    return problems


def check(names: Sequence[str] | None = None, directory: Path | None = None) -> list[str]:
    """Every difference between the MyST sources and the committed notebooks of ``directory``
    (``notebooks/``), as messages; an empty list when every notebook is what its source builds
    (outputs aside)."""
    directory = NOTEBOOKS if directory is None else Path(directory)
    chosen = select(names, directory)
    problems = []
    if not chosen:
        problems.append(f"{_shown(directory)}: no course notebook sources (NN_name.md)")
    for source in chosen:
        problems += _compare(source, source.with_suffix(".ipynb"))
    if not names:
        have = {p.stem for p in chosen}
        problems += [f"{_shown(p)}: a course notebook without its source {p.stem}.md"
                     for p in sorted(directory.glob("*.ipynb"))
                     if NAME.match(p.stem) and p.stem not in have]
    return problems


# --------------------------------------------------------------------------- editions
def edition(nb: nbformat.NotebookNode, which: str) -> nbformat.NotebookNode:
    """The ``"student"`` or ``"instructor"`` edition of a built notebook: the instructor's is
    the notebook itself (solutions folded); the student's has no solution cell, and the rest
    as built (static figures, checked outputs)."""
    if which not in EDITIONS:
        raise ValueError(f"edition {which!r}: one of {EDITIONS}")
    nb = copy.deepcopy(nb)
    if which == "student":
        nb.cells = [cell for cell in nb.cells if not is_solution(cell)]
    return nb


def write_edition(which: str, out: Path, names: Sequence[str] | None = None,
                  directory: Path | None = None) -> list[Path]:
    """Write the ``which`` edition of the built notebooks (all, or those named) to ``out``;
    no execution: it is made of the committed notebooks, so ``check`` first."""
    problems = check(names, directory)
    if problems:
        raise SystemExit("\n".join(problems) + "\nthe notebooks differ from their sources: "
                         "build them first")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for source in select(names, directory):
        target = out / source.with_suffix(".ipynb").name
        nbformat.write(edition(nbformat.read(source.with_suffix(".ipynb"), as_version=4),
                               which), target)
        written.append(target)
    return written


# --------------------------------------------------------------------------- command line
def main(argv: Iterable[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python tools/course.py",
                                     description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    p_build = sub.add_parser("build", help="execute the MyST sources and write the notebooks")
    p_build.add_argument("names", nargs="*", help="notebooks: 03, 03_load_distribution, a path "
                         "(default: all)")
    p_build.add_argument("--no-execute", action="store_true",
                         help="write without outputs (a draft: check rejects it)")
    p_build.add_argument("--no-images", action="store_true",
                         help="no static images of the figures (no kaleido/Chromium needed)")
    p_edition = sub.add_parser("edition", help="write the student edition (no solutions) or "
                               "the instructor edition of the built notebooks")
    p_edition.add_argument("which", choices=EDITIONS)
    p_edition.add_argument("names", nargs="*", help="notebooks (default: all)")
    p_edition.add_argument("--out", type=Path, default=None,
                           help="folder (default: build/course-<edition>)")
    p_check = sub.add_parser("check", help="compare the notebooks with their sources, "
                             "without executing; exit 1 if they differ")
    p_check.add_argument("names", nargs="*", help="notebooks (default: all)")
    args = parser.parse_args(None if argv is None else list(argv))

    if args.command == "build":
        build(args.names, run=not args.no_execute, images=not args.no_images)
        return 0
    if args.command == "edition":
        out = args.out or ROOT / "build" / f"course-{args.which}"
        for path in write_edition(args.which, out, args.names):
            print(f"wrote {_shown(path)}")
        return 0
    problems = check(args.names)
    if problems:
        print("\n".join(problems), file=sys.stderr)
        print(f"\n{len(problems)} difference(s) between the notebooks and their MyST sources",
              file=sys.stderr)
        return 1
    n = len(select(args.names))
    print(f"{n} notebook(s) match their MyST sources")
    return 0


if __name__ == "__main__":
    sys.exit(main())
