"""The figure widget every app uses: plotly's FigureWidget, light on the wire under Voilà.

plotly's FigureWidget is an anywidget whose JavaScript (~5 MB, plotly.js inside) travels in
every figure's widget message: a page with four figures pulled 20 MB per view, and the
browser can never cache a widget message. When the server says where it serves that same
JavaScript as a static, cacheable file (``rotorlab serve`` sets ``ROTORLAB_PLOTLY_BUNDLE`` for
its kernels), each figure sends instead a few hundred bytes of loader that imports the file
by URL: the browser fetches it once, keeps it in its cache, and a page shares one copy among
its figures. Without the variable (JupyterLab, a plain notebook server) this is plotly's
FigureWidget unchanged. Python-side behaviour — ``batch_update``, trace and layout updates,
deltas sent as restyle/relayout messages — is plotly's own either way.
"""

from __future__ import annotations

import json
import os

import plotly.graph_objects as go

#: Environment variable naming the bundle's URL relative to the Voilà base URL
#: (``<body data-base-url>``, e.g. ``/voila/``); set by ``rotorlab serve`` and binder/start.
PLOTLY_BUNDLE_ENV = "ROTORLAB_PLOTLY_BUNDLE"

_LOADER = """\
// rotorlab: plotly's widget JavaScript from the server, as a cacheable file
const base = document.body.dataset.baseUrl || "/voila/";
const plotlyWidget = await import(new URL(base + %s, window.location.href).href);
export default plotlyWidget.default;
"""


def loader_module(bundle_path: str) -> str:
    """The ES module each figure sends: import the bundle at ``bundle_path`` (relative to
    the Voilà base URL) and re-export its widget definition."""
    return _LOADER % json.dumps(bundle_path)


_BUNDLE_PATH = os.environ.get(PLOTLY_BUNDLE_ENV, "").strip()

if _BUNDLE_PATH:

    class FigureWidget(go.FigureWidget):
        """plotly's FigureWidget whose JavaScript is loaded by URL (see the module doc)."""

        _esm = loader_module(_BUNDLE_PATH)

else:
    FigureWidget = go.FigureWidget
