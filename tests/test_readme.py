"""The README's library tour runs as written (a user copies it first)."""

import warnings
from pathlib import Path

import pytest

README = Path(__file__).resolve().parent.parent / "README.md"


@pytest.mark.slow
def test_readme_library_snippet_runs():
    text = README.read_text(encoding="utf-8")
    code = text.split("## Using the library", 1)[1].split("```python", 1)[1].split("```", 1)[0]
    scope: dict = {}
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no warning in the tour either
        exec(compile(code, "README.md", "exec"), scope)  # noqa: S102 - our own README
    assert abs(scope["fit"].errors_percent).max() < 2.0
    assert set(scope["ra"].cuts) == {"1×", "2×", "BPFO"}
