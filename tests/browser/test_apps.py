"""The apps as a user meets them: Chromium on a live `rotorlab serve apps`.

Checks that the gallery links every app, that each app renders controls and figures with no
error and no request leaving 127.0.0.1 (the apps must work offline), that a slider step
redraws a figure, and that a repeat view renders. Assertions are about behaviour only; the
measurements (first render, bytes on the wire by kind for the first and the repeat view,
slider latency; see harness.py for their definitions) go to
test-artifacts/browser_apps.json, and the timing and byte targets of issue 10 are checked by
tests/benchmarks/bench_apps.py. Screenshots of every app land in test-artifacts/.
"""

from __future__ import annotations

import json

import harness
import pytest

pytestmark = pytest.mark.browser

APPS = harness.app_notebooks()
GALLERY = harness.GALLERY
SLIDER_STEPS = 5


def assert_clean(problems: dict, error_texts: list[str], what: str) -> None:
    summary = json.dumps(problems, indent=1)
    assert not problems["foreign_requests"], f"{what}: requests left 127.0.0.1: {summary}"
    assert not problems["page_errors"], f"{what}: page errors: {summary}"
    assert not problems["console_errors"], f"{what}: console errors: {summary}"
    assert not error_texts, f"{what}: the page reports a failure: {error_texts}"


# --------------------------------------------------------------------------- gallery


@pytest.fixture(scope="module")
def gallery(voila_server, browser, artifacts_dir):
    context = browser.new_context()
    view = harness.open_view(context, voila_server.gallery_url(), GALLERY)
    try:
        harness.wait_rendered(view, 180, what="linksAt")
        view.meter.wait_quiet(1.0)  # late requests (fonts, extensions) still get recorded
        links = view.page.eval_on_selector_all(harness.GALLERY_LINKS,
                                               "as => as.map(a => a.href)")  # fmt: skip
        view.page.screenshot(path=str(artifacts_dir / "gallery.png"))
        yield view, links
    finally:
        view.close()
        context.close()


def test_gallery_renders_offline(gallery):
    view, links = gallery
    assert links, "the gallery links nothing"
    assert_clean(view.meter.problems(), harness.page_error_texts(view.page), GALLERY)


@pytest.mark.parametrize("notebook", APPS)
def test_gallery_links_app(gallery, voila_server, notebook):
    _, links = gallery
    assert voila_server.url(notebook) in links, f"{notebook} is not linked from {GALLERY}"


# --------------------------------------------------------------------------- each app


@pytest.fixture(scope="module")
def records(artifacts_dir):
    """Per-app measurements, rewritten to test-artifacts/browser_apps.json after each app."""
    data = {"machine": harness.machine_info(), "apps": {}}
    yield data
    harness.write_json(artifacts_dir / "browser_apps.json", data)


@pytest.fixture(scope="module", params=APPS)
def app_visit(request, voila_server, browser, artifacts_dir, records):
    """One user's visit: first view (fresh profile), slider steps, repeat view (same cache)."""
    notebook = request.param
    shot = artifacts_dir / f"app-{notebook.removesuffix('.ipynb')}.png"
    record = harness.visit_app(browser, voila_server, notebook, slider_steps=SLIDER_STEPS,
                               screenshot_path=shot)  # fmt: skip
    records["apps"][notebook] = record
    harness.write_json(artifacts_dir / "browser_apps.json", records)
    print(f"{notebook}: {json.dumps(summary(record))}")
    return record


def summary(record: dict) -> dict:
    first, repeat, slider = record["first_view"], record.get("repeat_view", {}), record["slider"]
    return {
        "render_s": first["render_s"],
        "first_view_MB": round(first["bytes"]["total_bytes"] / 1e6, 2),
        "repeat_view_MB": round(repeat.get("bytes", {}).get("total_bytes", 0) / 1e6, 2),
        "slider": slider.get("slider"),
        "slider_median_ms": round(1e3 * slider["latency_median_s"], 1)
        if slider.get("latency_median_s") is not None
        else None,
    }


def test_app_renders_controls_and_figures_offline(app_visit):
    notebook = app_visit["notebook"]
    first = app_visit["first_view"]
    assert first["render_s"] is not None, f"{notebook}: never rendered"
    assert first["controls_s"] is not None, f"{notebook}: no visible control"
    assert app_visit["figures_final"] >= 1, f"{notebook}: no visible figure"
    error_texts = first["page_errors_after_settle"] + app_visit["page_errors_text"]
    assert_clean(app_visit["problems"], error_texts, notebook)


def test_slider_step_redraws_a_figure(app_visit):
    notebook, slider = app_visit["notebook"], app_visit["slider"]
    assert slider.get("slider") is not None, f"{notebook}: {slider.get('error')}"
    assert slider["missed_steps"] == 0, f"{notebook}: a slider step redrew no figure: {slider}"
    assert len(slider["latencies_s"]) == SLIDER_STEPS


def test_repeat_view_renders(app_visit):
    notebook, repeat = app_visit["notebook"], app_visit["repeat_view"]
    assert repeat["render_s"] is not None, f"{notebook}: the repeat view never rendered"
    assert repeat["page_error_text"] is None, f"{notebook}: {repeat['page_error_text']}"
