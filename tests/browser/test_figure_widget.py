"""rotorlab's figure front end (js/src/figure-widget.js) against every edit plotly.py sends.

The apps mostly restyle and relayout; this drives each operation of plotly's FigureWidget
protocol once, from buttons of a small notebook served by `rotorlab serve`, and checks what
plotly.js then holds in the page (`gd.data`, `gd.layout` of the graph div): restyle,
relayout, update (batch_update), addTraces (also of a 3-D scatter, whose trace type is a
chunk fetched only then), moveTraces, deleteTraces, and a figure edited after it was created
but before the page connected (the page must show the edited figure).
"""

from __future__ import annotations

import json
import time

import harness
import nbformat
import pytest

pytestmark = pytest.mark.browser

NOTEBOOK = "figure_protocol.ipynb"

SOURCE = '''\
import ipywidgets as w
import numpy as np
import plotly.graph_objects as go
from rotorlab.ui._figure import FigureWidget

fig = FigureWidget(go.Figure([go.Scatter(y=[1.0, 2.0, 3.0], name="a")],
                             layout=dict(title=dict(text="start"), height=300)))
# edited after it was created, before any page showed it
fig.data[0].y = np.array([3.0, 2.0, 1.0])
fig.layout.title.text = "edited before view"


def update():
    with fig.batch_update():
        fig.data[0].y = np.array([7.0, 8.0, 9.0])
        fig.layout.title.text = "update"


def delete():
    fig.data = fig.data[:1]


def move():
    fig.data = fig.data[::-1]


OPERATIONS = {
    "restyle": lambda: setattr(fig.data[0], "y", np.array([5.0, 6.0, 7.0])),
    "relayout": lambda: fig.update_layout(title_text="relayout"),
    "update": update,
    "add": lambda: fig.add_scatter(y=[1.0, 1.0], name="b"),
    "move": move,
    "delete": delete,
    "add3d": lambda: fig.add_scatter3d(x=[0.0, 1.0], y=[0.0, 1.0], z=[0.0, 1.0], name="c"),
}
buttons = []
for name, operation in OPERATIONS.items():
    button = w.Button(description=name)
    button.on_click(lambda _, operation=operation: operation())
    buttons.append(button)
display(w.VBox([w.HBox(buttons), fig]))
'''

STATE = """() => {
  const gd = document.querySelector('.js-plotly-plot');
  if (!gd || !gd.data || !gd._fullLayout) return null;
  return {names: gd.data.map(t => t.name), types: gd.data.map(t => t.type || 'scatter'),
          y0: gd.data[0].y ? Array.from(gd.data[0].y) : null,
          title: gd.layout.title && gd.layout.title.text,
          drawn3d: !!gd.querySelector('.gl-container canvas')};
}"""


@pytest.fixture(scope="module")
def protocol_page(tmp_path_factory, browser, artifacts_dir):
    folder = tmp_path_factory.mktemp("figure-protocol")
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(SOURCE)])
    nbformat.write(nb, folder / NOTEBOOK)
    server = harness.launch_server(artifacts_dir / "figure-protocol-server.log", apps_dir=folder,
                                   cull_interval=10, cull_idle_timeout=240)
    context = browser.new_context()
    try:
        view = harness.open_view(context, server.url(NOTEBOOK), NOTEBOOK)
        harness.wait_rendered(view, 180)
        yield view
        view.close()
    finally:
        context.close()
        server.stop()


def wait_state(page, predicate, what: str, timeout_s: float = 30.0) -> dict:
    deadline = time.monotonic() + timeout_s
    state = None
    while time.monotonic() < deadline:
        state = page.evaluate(STATE)
        if state is not None and predicate(state):
            return state
        time.sleep(0.1)
    raise AssertionError(f"{what}: the figure in the page is {json.dumps(state)}")


def click(page, name: str) -> None:
    page.get_by_role("button", name=name, exact=True).click()


def test_every_edit_reaches_the_page(protocol_page):
    page = protocol_page.page
    first = wait_state(page, lambda s: True, "first render")
    assert first["y0"] == [3.0, 2.0, 1.0] and first["title"] == "edited before view"

    click(page, "restyle")
    wait_state(page, lambda s: s["y0"] == [5.0, 6.0, 7.0], "restyle")
    click(page, "relayout")
    wait_state(page, lambda s: s["title"] == "relayout", "relayout")
    click(page, "update")
    wait_state(page, lambda s: s["y0"] == [7.0, 8.0, 9.0] and s["title"] == "update", "update")
    click(page, "add")
    wait_state(page, lambda s: s["names"] == ["a", "b"], "addTraces")
    click(page, "move")
    wait_state(page, lambda s: s["names"] == ["b", "a"], "moveTraces")
    click(page, "delete")
    wait_state(page, lambda s: s["names"] == ["b"], "deleteTraces")
    # a trace type of the lazily loaded chunk, first seen in an edit
    click(page, "add3d")
    state = wait_state(page, lambda s: s["names"] == ["b", "c"] and s["drawn3d"], "3-D trace",
                       timeout_s=60)
    assert state["types"] == ["scatter", "scatter3d"]
    problems = protocol_page.meter.problems()
    assert not problems["page_errors"] and not problems["console_errors"], problems
    assert not problems["foreign_requests"], problems
    assert not page.query_selector(".rotorlab-figure-error")
