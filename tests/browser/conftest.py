"""Fixtures for the browser tests: a live `rotorlab serve apps` and Debian's Chromium.

The measuring itself (server, pages, bytes, render and slider probes) is in harness.py,
shared with the benchmarks (tests/benchmarks/bench_apps.py, load_test.py).

Chromium is Debian's (`apt-get install -y chromium`), driven by Playwright through
`executable_path`; `playwright install` is never run (it downloads a browser). Without
chromium or playwright the tests skip, except under CI=true, where they fail.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

import harness  # noqa: E402

# Culling: every page load leaves a ~130 MB kernel behind (Voilà bug), and a test session
# loads a couple of dozen pages: culling keeps that bounded (24 GiB here). The idle timeout
# must outlast one test's use of a page even on a loaded machine: at 30 s a kernel was
# culled while the slider-timing test still drove its page (its keys then changed nothing).
CULL_INTERVAL_S, CULL_IDLE_TIMEOUT_S = 10, 240


def unavailable(reason: str):
    """Skip, or fail under CI=true: CI must not pass by silently skipping the browser."""
    if os.environ.get("CI") == "true":
        pytest.fail(f"{reason} (CI=true, so this fails instead of skipping)", pytrace=False)
    pytest.skip(reason)


@pytest.fixture(scope="session")
def chromium_executable() -> str:
    path = harness.find_chromium()
    if path is None:
        unavailable("Debian's chromium is not on PATH (apt-get install -y chromium)")
    return path


@pytest.fixture(scope="session")
def artifacts_dir() -> Path:
    harness.ARTIFACTS.mkdir(exist_ok=True)
    return harness.ARTIFACTS


@pytest.fixture(scope="module")
def voila_server(chromium_executable, artifacts_dir):
    """`rotorlab serve apps --port 0 --no-browser` in its own process group, log in artifacts."""
    if not (harness.APPS_DIR / harness.GALLERY).is_file():
        pytest.fail(f"no gallery notebook {harness.APPS_DIR / harness.GALLERY}")
    server = harness.launch_server(
        artifacts_dir / "voila-server.log",
        cull_interval=CULL_INTERVAL_S,
        cull_idle_timeout=CULL_IDLE_TIMEOUT_S,
    )
    try:
        yield server
    finally:
        server.stop()


@pytest.fixture(scope="module")
def browser(chromium_executable):
    """One Chromium; every `browser.new_context()` is a fresh profile (empty cache)."""
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        unavailable("playwright is not installed (pip install -e '.[test]')")
    with harness.Browser(chromium_executable) as instance:
        yield instance
