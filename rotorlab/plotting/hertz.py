"""Figures for Hertz point contact: ellipses to scale, pressure profiles, load–deflection."""

from __future__ import annotations

import numpy as np
import plotly.graph_objects as go
from plotly.subplots import make_subplots

from ..bearing.hertz import PointContact, series_stiffness
from .theme import COLORS, apply_theme, update_traces_in_place

_THETA = np.linspace(0.0, 2.0 * np.pi, 121)
_UM = 1e6  # m -> µm
_GPA = 1e-9  # Pa -> GPa


def _trace_data(inner: PointContact, outer: PointContact, load: float) -> list[dict]:
    li, lo = inner.under_load(load), outer.under_load(load)
    data = []
    # 1) ellipses to scale: semi-minor b along x (rolling), semi-major a along y
    for c in (li, lo):
        data.append(dict(x=c.semi_minor * np.cos(_THETA) * _UM,
                         y=c.semi_major * np.sin(_THETA) * _UM))
    # 2) pressure along the major axis (y) for both contacts
    for c in (li, lo):
        y = np.linspace(-1.0, 1.0, 101) * c.semi_major
        data.append(dict(x=y * _UM, y=c.pressure(0.0, y) * _GPA))
    # 3) load–deflection up to twice the chosen load (at least 100 N)
    w = np.linspace(0.0, max(2.0 * load, 100.0), 121)
    k_series = series_stiffness(inner.stiffness, outer.stiffness)
    for k in (inner.stiffness, outer.stiffness, k_series):
        data.append(dict(x=(w / k) ** (2.0 / 3.0) * _UM, y=w))
    d_now = (load / k_series) ** (2.0 / 3.0) if load > 0 else 0.0
    data.append(dict(x=[d_now * _UM], y=[load]))
    return data


def hertz_figure(inner: PointContact, outer: PointContact, load: float, *, fig=None):
    """Three panels for the inner and outer contact of one ball under a load.

    The contact ellipses to scale (µm), the Hertz pressure along the major axis (GPa) and the
    load–deflection curves W(δ) of each contact and of the ball between both races (up to
    twice ``load``, at least 100 N).

    Parameters
    ----------
    inner, outer : PointContact
        The inner- and outer-race contacts of one ball (scalar geometry), e.g. from
        :func:`rotorlab.hertz_contact`.
    load : float
        Ball load W, N, in [0, 1e12] (see :meth:`~rotorlab.bearing.PointContact.under_load`).
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure (``fig`` itself when given and compatible).
    """
    data = _trace_data(inner, outer, load)
    if fig is not None and len(fig.data) == len(data):
        update_traces_in_place(fig, data)
        return fig
    fig = make_subplots(
        rows=1, cols=3, horizontal_spacing=0.09,
        subplot_titles=("Contact ellipses (to scale)", "Pressure along the major axis",
                        "Load–deflection W = K δ<sup>1.5</sup>"),
    )
    names = ["inner race", "outer race"]
    for i, race in enumerate(("inner", "outer")):
        fig.add_trace(go.Scatter(mode="lines", name=names[i], legendgroup=race,
                                 line=dict(color=COLORS[race], width=2), **data[i]), 1, 1)
    for i, race in enumerate(("inner", "outer")):
        fig.add_trace(go.Scatter(mode="lines", name=names[i], legendgroup=race, showlegend=False,
                                 line=dict(color=COLORS[race], width=2), **data[2 + i]), 1, 2)
    for i, (race, label) in enumerate((("inner", "inner contact"), ("outer", "outer contact"),
                                       ("series", "ball between both races"))):
        fig.add_trace(go.Scatter(mode="lines", name=label, legendgroup=race,
                                 showlegend=race == "series",
                                 line=dict(color=COLORS[race], width=2,
                                           dash="solid" if race == "series" else "dot"),
                                 **data[4 + i]), 1, 3)
    fig.add_trace(go.Scatter(mode="markers", name="chosen load", showlegend=False,
                             marker=dict(color="black", size=9), **data[7]), 1, 3)
    fig.update_xaxes(title_text="x (rolling direction), µm", row=1, col=1)
    fig.update_yaxes(title_text="y (across the groove), µm", row=1, col=1,
                     scaleanchor="x", scaleratio=1)
    fig.update_xaxes(title_text="y, µm", row=1, col=2)
    fig.update_yaxes(title_text="p, GPa", row=1, col=2, rangemode="tozero")
    fig.update_xaxes(title_text="approach δ, µm", row=1, col=3, rangemode="tozero")
    fig.update_yaxes(title_text="load W, N", row=1, col=3, rangemode="tozero")
    apply_theme(fig, height=460)
    # the subplot titles sit where the theme puts the legend: move the legend below
    fig.update_layout(legend=dict(orientation="h", yanchor="top", y=-0.2, x=0.0),
                      margin=dict(b=90))
    return fig


def approximation_error_figure(curvature_ratio, exact, approximate, *, fig=None):
    """Relative error (%) of the Brewe–Hamrock fits against the exact solution.

    Over a range of curvature ratios.

    Parameters
    ----------
    curvature_ratio : array_like
        (n,) curvature ratios R_y/R_x, dimensionless (the x axis, logarithmic).
    exact, approximate : tuple of array_like
        (k, ℱ, ℰ) tuples of (n,) arrays: the exact and the curve-fit solutions, e.g. from
        :func:`rotorlab.ellipticity_exact` and :func:`rotorlab.ellipticity_brewe_hamrock`.
    fig : plotly.graph_objects.Figure, optional
        A figure this function made before: its traces are updated in place.

    Returns
    -------
    plotly.graph_objects.Figure
        The figure.
    """
    names = ("k (ellipticity)", "ℱ (first kind)", "ℰ (second kind)")
    data = [dict(x=curvature_ratio, y=100.0 * (np.asarray(a) / np.asarray(e) - 1.0))
            for e, a in zip(exact, approximate, strict=True)]
    if fig is not None and len(fig.data) == 3:
        update_traces_in_place(fig, data)
        return fig
    fig = go.Figure([go.Scatter(mode="lines", name=n, **d) for n, d in zip(names, data,
                                                                            strict=True)])
    fig.update_xaxes(type="log", title_text="curvature ratio R<sub>y</sub>/R<sub>x</sub>")
    fig.update_yaxes(title_text="Brewe–Hamrock error, %")
    return apply_theme(fig, height=360)
