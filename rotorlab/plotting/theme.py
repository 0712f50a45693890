"""One look for every rotorlab figure, applied per figure (never set globally)."""

from __future__ import annotations

import plotly.graph_objects as go

#: Colours by role, so an inner race is the same colour in every app.
COLORS = {
    "inner": "#1f77b4",
    "outer": "#d62728",
    "series": "#2ca02c",
    "ball": "#ff7f0e",
    "cage": "#9467bd",
    "approx": "#7f7f7f",
    "ring": "#b0b7c3",
    "defect": "#e41a1c",
    "grid": "#e5e8ee",
}

FONT = dict(family="system-ui, -apple-system, Segoe UI, Roboto, sans-serif", size=13)


def apply_theme(fig: go.Figure, *, height: int | None = None, title: str | None = None):
    """Apply the rotorlab theme to a figure in place.

    Parameters
    ----------
    fig : plotly.graph_objects.Figure
        The figure (a ``go.FigureWidget`` too).
    height : int, optional
        Figure height, px; default None (unchanged).
    title : str, optional
        Title, left-aligned; default None (none, and a smaller top margin).

    Returns
    -------
    plotly.graph_objects.Figure
        ``fig`` itself.
    """
    fig.update_layout(
        template="plotly_white",
        font=FONT,
        margin=dict(l=60, r=20, t=50 if title else 30, b=50),
        legend=dict(orientation="h", yanchor="bottom", y=1.02, x=0.0),
        hovermode="closest",
    )
    if height is not None:
        fig.update_layout(height=height)
    if title is not None:
        fig.update_layout(title=dict(text=title, x=0.0, xanchor="left"))
    # Fixed tick angles and labels allowed past the plot's edge spare plotly.js measuring
    # every tick label's box on every redraw (auto-angling, overflow hiding): a third of a
    # slider step's drawing time in the apps, for labels the margins already keep inside.
    ticks = dict(tickangle=0, ticklabeloverflow="allow")
    fig.update_xaxes(showline=True, linecolor="#888", gridcolor=COLORS["grid"], zeroline=False,
                     **ticks)
    fig.update_yaxes(showline=True, linecolor="#888", gridcolor=COLORS["grid"], zeroline=False,
                     **ticks)
    return fig


def update_traces_in_place(fig, data: list[dict]) -> None:
    """Write new trace data into a figure, one dict of properties per trace, same order.

    With a ``go.FigureWidget`` this sends one message per batch: callers wrap it in
    ``fig.batch_update()``.

    Parameters
    ----------
    fig : plotly.graph_objects.Figure
        The figure whose traces are updated.
    data : list of dict
        Properties for each of ``fig.data``, in order (as many dicts as traces).

    Raises
    ------
    ValueError
        If ``data`` and ``fig.data`` differ in length.
    """
    for trace, props in zip(fig.data, data, strict=True):
        trace.update(props)
