"""The figure widget every app uses: plotly's FigureWidget, light on the wire under Voilà.

plotly's FigureWidget is an anywidget whose JavaScript (~5 MB, all of plotly.js inside)
travels in every figure's widget message: a page with four figures pulled 20 MB per view,
and the browser can never cache a widget message. Under ``rotorlab serve`` (which sets
``ROTORLAB_FIGURE_BUNDLE`` for its kernels; binder/start does the same) each figure sends
instead a few hundred bytes of loader that imports rotorlab's own front end by URL, a static
file of the Voilà template (built from ``js/``): plotly.js with only the trace types the apps
draw (1.3 MB, ~0.4 MB gzipped; the 3-D scatter is a chunk of its own, fetched only by a figure
that has one), fetched once per browser and shared by all figures of a page.

The Python side is plotly's FigureWidget unchanged — ``batch_update``, trace and layout
updates sent as restyle/relayout/update messages. The front end applies those with plotly.js
and, unlike plotly's own, sends nothing back (no layout and trace deltas after each edit, no
zoom or click events): the apps read none of it, and each delta cost the kernel a round
trip after every slider step. So ``on_edits_completed`` callbacks never run, and a figure's
Python-side layout does not learn the ranges plotly.js computed.

Without the variable (JupyterLab, a plain notebook server, tests) this is plotly's own
FigureWidget with its own front end.
"""

from __future__ import annotations

import json
import os
import uuid

import plotly.graph_objects as go
import traitlets

from .._lazy import skip_iri_grammar

#: Environment variable naming the bundle's URL relative to the Voilà base URL
#: (``<body data-base-url>``, e.g. ``/voila/``); set by ``rotorlab serve`` and binder/start.
FIGURE_BUNDLE_ENV = "ROTORLAB_FIGURE_BUNDLE"

_LOADER = """\
// rotorlab: the figure's front end from the server, as a cacheable file
const base = document.body.dataset.baseUrl || "/voila/";
const figureWidget = await import(new URL(base + %s, window.location.href).href);
export default figureWidget.default;
"""


def loader_module(bundle_path: str) -> str:
    """The ES module each figure sends: import the bundle and re-export its widget definition.

    Parameters
    ----------
    bundle_path : str
        URL of the bundle relative to the Voilà base URL (``<body data-base-url>``,
        ``/voila/`` if unset), e.g. the value of :data:`FIGURE_BUNDLE_ENV`.

    Returns
    -------
    str
        The module's JavaScript source.
    """
    return _LOADER % json.dumps(bundle_path)


_BUNDLE_PATH = os.environ.get(FIGURE_BUNDLE_ENV, "").strip()

if _BUNDLE_PATH:
    # in a kernel of rotorlab serve, before plotly's FigureWidget imports nbformat: 1.4 s and
    # 16 MB per kernel
    skip_iri_grammar()

    class FigureWidget(go.FigureWidget):
        """plotly's FigureWidget with rotorlab's light front end (see the module doc).

        Defined only in a kernel where :data:`FIGURE_BUNDLE_ENV` is set; elsewhere
        ``FigureWidget`` is plotly's own.

        Parameters
        ----------
        data, layout, frames : optional
            The figure (a ``go.Figure``, or its dict, as the first argument) or its traces,
            layout and frames, as for :class:`plotly.graph_objects.FigureWidget`.
        skip_invalid : bool, optional
            Ignore invalid properties instead of raising (default False), as plotly.
        **kwargs
            Further properties of the figure, as plotly.
        """

        _esm = loader_module(_BUNDLE_PATH)
        # the front end keeps one state per figure for its views (anywidget gives each view
        # its own proxy of the model, so the model object cannot be the key)
        _rotorlab_figure_id = traitlets.Unicode().tag(sync=True)

        @traitlets.default("_rotorlab_figure_id")
        def _new_figure_id(self) -> str:
            return uuid.uuid4().hex

        def get_state(self, key=None, drop_defaults=False):
            """The widget's state, with the figure as it is now.

            plotly keeps ``_widget_data`` and ``_widget_layout`` as the figure was when
            built (or last displayed by itself) and sends later edits as messages. Under
            Voilà the notebook has run before any page connected, so those messages
            reached nobody, and a page asking for the state would draw the figure as it was
            built: an app that draws its figures and then redraws them for its controls'
            values showed stale figures. The state a page asks for is the current one.

            Parameters
            ----------
            key : str, list of str or None, optional
                The traits to return (None, default: all), as ipywidgets' ``get_state``.
            drop_defaults : bool, optional
                Leave out traits at their default value (default False).

            Returns
            -------
            dict
                The state, with ``_widget_data`` and ``_widget_layout`` those of the figure
                now (plotly's own while it is still building the figure).
            """
            state = super().get_state(key, drop_defaults)
            if getattr(self, "_layout_obj", None) is None:  # still being built by plotly
                return state
            for name, current in (("_widget_data", self._data),
                                  ("_widget_layout", self._layout_obj._props)):
                if name in state:
                    to_json = self.trait_metadata(name, "to_json", self._trait_to_json)
                    state[name] = to_json(current, self)
            return state

else:
    FigureWidget = go.FigureWidget
