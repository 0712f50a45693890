"""The simulation apps under Voilà: controls at once, the first run in the background."""

import pytest

from rotorlab.ui import DefectSpectraApp, RunupApp
from rotorlab.ui._base import preparing_placeholder


@pytest.mark.parametrize("cls", [DefectSpectraApp, RunupApp])
def test_background_first_run_shows_the_controls_then_the_figures(cls):
    app = cls(first_run="background")
    # at once: the page (controls, a "preparing" note, the busy state), no figure yet
    assert app.result is None and app.running
    assert "rotorlab-preparing" in app.figures.children[0].value
    assert app.run() is None  # a click while preparing is ignored, not queued twice
    assert app.wait(timeout=300)
    assert app.last_error is None and not app.running and app.result is not None
    kinds = {type(child).__name__ for child in app.figures.children}
    assert kinds == {"FigureWidget"} and len(app.figures.children) >= 3
    assert app.run() is not None  # and the app works as one built the other way


def test_first_run_mode_is_checked():
    with pytest.raises(ValueError, match="first_run"):
        RunupApp(first_run="later")


def test_placeholder_escapes_its_text():
    assert "&lt;b&gt;" in preparing_placeholder("<b>").value
