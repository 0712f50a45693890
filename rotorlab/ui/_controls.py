"""Factories for labelled controls with units, so every app looks and behaves alike, and a
declarative panel: an app lists its controls (what each is, the attribute it becomes, the
method its changes call) and headings, and :func:`build_panel` makes, wires and lays them
out, so that an app's ``__init__`` reads as its layout."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import ipywidgets as widgets

_STYLE = {"description_width": "15em"}
# min_width: inside an HBox beside a wide table the controls must not be squeezed (their
# readouts would be clipped)
_LAYOUT = dict(width="30em", min_width="30em")


def slider(description: str, value: float, low: float, high: float, step: float,
           fmt: str = ".3g") -> widgets.FloatSlider:
    """A float slider whose label carries its unit, e.g. "ball diameter D (mm)" (HTML such
    as ``<sub>`` in the label is rendered)."""
    return widgets.FloatSlider(
        value=value, min=low, max=high, step=step, description=description,
        description_allow_html="<" in description, readout_format=fmt,
        continuous_update=True, style=_STYLE, layout=widgets.Layout(**_LAYOUT),
    )


def log_slider(description: str, value: float, low_exp: float, high_exp: float,
               step: float = 0.01, fmt: str = ".4g") -> widgets.FloatLogSlider:
    """A logarithmic slider between 10**low_exp and 10**high_exp."""
    return widgets.FloatLogSlider(
        value=value, base=10, min=low_exp, max=high_exp, step=step, description=description,
        readout_format=fmt, continuous_update=True, style=_STYLE,
        layout=widgets.Layout(**_LAYOUT),
    )


def released_slider(description: str, value: float, low: float, high: float, step: float,
                    fmt: str = ".3g", *, log: bool = False):
    """A slider (``log``: logarithmic, ``low``/``high`` then exponents of 10) that reports
    its value on release only: one recomputation per release, none queued while a slow one
    runs."""
    widget = (log_slider if log else slider)(description, value, low, high, step, fmt)
    widget.continuous_update = False
    return widget


def int_slider(description: str, value: int, low: int, high: int) -> widgets.IntSlider:
    """An integer slider."""
    return widgets.IntSlider(
        value=value, min=low, max=high, step=1, description=description,
        continuous_update=True, style=_STYLE, layout=widgets.Layout(**_LAYOUT),
    )


def dropdown(description: str, options, value) -> widgets.Dropdown:
    """A dropdown with a long label."""
    return widgets.Dropdown(options=options, value=value, description=description,
                            style=_STYLE, layout=widgets.Layout(**_LAYOUT))


def table_html(header: list[str], rows: list[list[str]], caption: str = "") -> str:
    """A small HTML table (the Voilà page renders it with its own CSS)."""
    head = "".join(f"<th style='text-align:left;padding:2px 10px'>{h}</th>" for h in header)
    body = "".join(
        "<tr>" + "".join(f"<td style='padding:2px 10px'>{c}</td>" for c in row) + "</tr>"
        for row in rows
    )
    cap = f"<caption style='text-align:left;font-weight:600'>{caption}</caption>" if caption else ""
    return (f"<table class='rotorlab-table' style='border-collapse:collapse'>{cap}"
            f"<tr>{head}</tr>{body}</table>")


def toggle(description: str, options, value) -> widgets.ToggleButtons:
    """Toggle buttons with a long label."""
    return widgets.ToggleButtons(options=options, value=value, description=description,
                                 style=_STYLE)


def checkbox(description: str, value: bool = False) -> widgets.Checkbox:
    """A checkbox aligned with the sliders."""
    return widgets.Checkbox(value=value, description=description, style=_STYLE,
                            layout=widgets.Layout(**_LAYOUT))


@dataclass(frozen=True)
class Control:
    """One control of a panel: ``name``, the app attribute it becomes; ``make``, the call
    that creates it (one of the factories above, usually through :func:`control`); ``on``,
    the name of the app method its value changes call, ``click`` the one a button's click
    calls (None: no callback)."""

    name: str
    make: Callable[[], widgets.Widget]
    on: str | None = None
    click: str | None = None


def control(name: str, factory: Callable[..., widgets.Widget], *args, on: str | None = None,
            click: str | None = None, **kwargs) -> Control:
    """``Control(name, lambda: factory(*args, **kwargs), on)``: the panel entry of one
    control, e.g. ``control("span", slider, "bearing span L (mm)", 500.0, 100.0, 2000.0,
    10.0, ".0f", on="_on_change")``."""
    return Control(name, lambda: factory(*args, **kwargs), on, click)


class Row:
    """Controls (or headings, or other widgets) side by side."""

    def __init__(self, *items):
        self.items = items


def build_panel(app, items, layout: widgets.Layout | None = None) -> widgets.VBox:
    """Make every :class:`Control` in ``items`` (with :class:`Row` for controls side by
    side, a ``str`` for an HTML heading or note, any widget as it is), set it as the app's
    attribute ``name`` and observe its value with the app's method ``on`` (a button's click
    with ``click``). Returns the
    panel, the items one below the other (with ``layout``, if given)."""
    children = [_panel_item(app, item) for item in items]
    return widgets.VBox(children) if layout is None else widgets.VBox(children, layout=layout)


def _panel_item(app, item) -> widgets.Widget:
    if isinstance(item, str):
        return widgets.HTML(item)
    if isinstance(item, Row):
        return widgets.HBox([_panel_item(app, i) for i in item.items])
    if isinstance(item, Control):
        if hasattr(app, item.name):
            raise ValueError(f"panel control {item.name!r}: the app already has that attribute")
        widget = item.make()
        setattr(app, item.name, widget)
        if item.on is not None:
            widget.observe(getattr(app, item.on), names="value")
        if item.click is not None:
            widget.on_click(getattr(app, item.click))
        return widget
    if isinstance(item, widgets.Widget):
        return item
    raise TypeError(f"a panel item must be a Control, Row, str or widget, got "
                    f"{type(item).__name__}")
