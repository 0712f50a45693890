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
    """A float slider whose label carries its unit, e.g. "ball diameter D (mm)".

    Continuous updates (the value is reported while dragging), the panel's label width and
    layout. Nothing is checked here; ipywidgets refuses ``low`` > ``high`` and clips
    ``value`` into [low, high].

    Parameters
    ----------
    description : str
        The label, with the unit in parentheses; HTML such as ``<sub>`` is rendered.
    value : float
        Initial value, in the display unit.
    low, high : float
        Range of the slider, display unit.
    step : float
        Step, display unit, > 0.
    fmt : str, optional
        Format of the readout (a format spec, default ".3g").

    Returns
    -------
    ipywidgets.FloatSlider
        The slider.
    """
    return widgets.FloatSlider(
        value=value, min=low, max=high, step=step, description=description,
        description_allow_html="<" in description, readout_format=fmt,
        continuous_update=True, style=_STYLE, layout=widgets.Layout(**_LAYOUT),
    )


def log_slider(description: str, value: float, low_exp: float, high_exp: float,
               step: float = 0.01, fmt: str = ".4g") -> widgets.FloatLogSlider:
    """A logarithmic slider between 10**low_exp and 10**high_exp.

    Continuous updates, the panel's label width and layout; ipywidgets clips ``value`` into
    the range.

    Parameters
    ----------
    description : str
        The label, with the unit in parentheses.
    value : float
        Initial value (not an exponent), display unit.
    low_exp, high_exp : float
        Decimal exponents of the ends of the range.
    step : float, optional
        Step of the exponent, > 0; default 0.01.
    fmt : str, optional
        Format of the readout (default ".4g").

    Returns
    -------
    ipywidgets.FloatLogSlider
        The slider.
    """
    return widgets.FloatLogSlider(
        value=value, base=10, min=low_exp, max=high_exp, step=step, description=description,
        readout_format=fmt, continuous_update=True, style=_STYLE,
        layout=widgets.Layout(**_LAYOUT),
    )


def released_slider(description: str, value: float, low: float, high: float, step: float,
                    fmt: str = ".3g", *, log: bool = False):
    """A slider that reports its value on release only.

    One recomputation per release, none queued while a slow one runs.

    Parameters
    ----------
    description : str
        The label, with the unit in parentheses.
    value : float
        Initial value, display unit (not an exponent, also with ``log``).
    low, high : float
        Range, display unit; with ``log`` the decimal exponents of its ends.
    step : float
        Step, > 0 (of the exponent with ``log``).
    fmt : str, optional
        Format of the readout (default ".3g").
    log : bool, optional
        A logarithmic slider (:func:`log_slider`) instead of a linear one (default False).

    Returns
    -------
    ipywidgets.FloatSlider or ipywidgets.FloatLogSlider
        The slider, with ``continuous_update`` False.
    """
    widget = (log_slider if log else slider)(description, value, low, high, step, fmt)
    widget.continuous_update = False
    return widget


def int_slider(description: str, value: int, low: int, high: int) -> widgets.IntSlider:
    """An integer slider with a long label.

    Parameters
    ----------
    description : str
        The label.
    value : int
        Initial value (ipywidgets clips it into [low, high]).
    low, high : int
        Range of the slider; step 1.

    Returns
    -------
    ipywidgets.IntSlider
        The slider, with continuous updates.
    """
    return widgets.IntSlider(
        value=value, min=low, max=high, step=1, description=description,
        continuous_update=True, style=_STYLE, layout=widgets.Layout(**_LAYOUT),
    )


def dropdown(description: str, options, value) -> widgets.Dropdown:
    """A dropdown with a long label.

    Parameters
    ----------
    description : str
        The label.
    options : list
        The choices: values, or (label, value) pairs.
    value : object
        The initial choice, one of the values (ipywidgets refuses any other).

    Returns
    -------
    ipywidgets.Dropdown
        The dropdown.
    """
    return widgets.Dropdown(options=options, value=value, description=description,
                            style=_STYLE, layout=widgets.Layout(**_LAYOUT))


def table_html(header: list[str], rows: list[list[str]], caption: str = "") -> str:
    """A small HTML table (the Voilà page renders it with its own CSS).

    The cells are inserted as they are (HTML allowed, nothing escaped).

    Parameters
    ----------
    header : list of str
        The column headings.
    rows : list of list of str
        The cells, row by row.
    caption : str, optional
        A caption above the table (default none).

    Returns
    -------
    str
        The table's HTML, of class "rotorlab-table".
    """
    head = "".join(f"<th style='text-align:left;padding:2px 10px'>{h}</th>" for h in header)
    body = "".join(
        "<tr>" + "".join(f"<td style='padding:2px 10px'>{c}</td>" for c in row) + "</tr>"
        for row in rows
    )
    cap = f"<caption style='text-align:left;font-weight:600'>{caption}</caption>" if caption else ""
    return (f"<table class='rotorlab-table' style='border-collapse:collapse'>{cap}"
            f"<tr>{head}</tr>{body}</table>")


def toggle(description: str, options, value) -> widgets.ToggleButtons:
    """Toggle buttons with a long label.

    Parameters
    ----------
    description : str
        The label.
    options : list
        The choices: values, or (label, value) pairs.
    value : object
        The initial choice, one of the values.

    Returns
    -------
    ipywidgets.ToggleButtons
        The buttons.
    """
    return widgets.ToggleButtons(options=options, value=value, description=description,
                                 style=_STYLE)


def checkbox(description: str, value: bool = False) -> widgets.Checkbox:
    """A checkbox aligned with the sliders.

    Parameters
    ----------
    description : str
        The label.
    value : bool, optional
        Initially ticked (default False).

    Returns
    -------
    ipywidgets.Checkbox
        The checkbox.
    """
    return widgets.Checkbox(value=value, description=description, style=_STYLE,
                            layout=widgets.Layout(**_LAYOUT))


@dataclass(frozen=True)
class Control:
    """One control of a panel, as :func:`build_panel` makes it.

    Usually made through :func:`control`.

    Parameters
    ----------
    name : str
        The app attribute it becomes (it must not exist yet).
    make : callable
        The call, without arguments, that creates the widget (one of the factories above).
    on : str or None, optional
        Name of the app method its value changes call; None (default): no callback.
    click : str or None, optional
        Name of the app method a button's click calls; None (default): no callback.
    """

    name: str
    make: Callable[[], widgets.Widget]
    on: str | None = None
    click: str | None = None


def control(name: str, factory: Callable[..., widgets.Widget], *args, on: str | None = None,
            click: str | None = None, **kwargs) -> Control:
    """The panel entry of one control: ``Control(name, lambda: factory(*args, **kwargs), on,
    click)``.

    E.g. ``control("span", slider, "bearing span L (mm)", 500.0, 100.0, 2000.0, 10.0, ".0f",
    on="_on_change")``. The widget is made only when the panel is built.

    Parameters
    ----------
    name : str
        The app attribute the widget becomes.
    factory : callable
        What makes the widget: a factory of this module or a widget class.
    *args
        Positional arguments of ``factory``.
    on : str or None, optional
        Name of the app method its value changes call (default None: none).
    click : str or None, optional
        Name of the app method a button's click calls (default None: none).
    **kwargs
        Keyword arguments of ``factory``.

    Returns
    -------
    Control
        The entry, for :func:`build_panel`.
    """
    return Control(name, lambda: factory(*args, **kwargs), on, click)


class Row:
    """Controls (or headings, or other widgets) side by side in a panel.

    Parameters
    ----------
    *items : Control, Row, str or ipywidgets.Widget
        The entries, left to right, as :func:`build_panel` takes them.

    Attributes
    ----------
    items : tuple
        The entries.
    """

    def __init__(self, *items):
        self.items = items


def build_panel(app, items, layout: widgets.Layout | None = None) -> widgets.VBox:
    """Make, wire and lay out an app's controls.

    Every :class:`Control` in ``items`` is made, set as the app's attribute ``name`` and
    its value observed with the app's method ``on`` (a button's click with ``click``).

    Parameters
    ----------
    app : App
        The app the controls belong to.
    items : iterable
        The entries, top to bottom: a :class:`Control`, a :class:`Row` for entries side by
        side, a ``str`` for an HTML heading or note, or any widget as it is.
    layout : ipywidgets.Layout or None, optional
        The panel's layout (default None: ipywidgets' own).

    Returns
    -------
    ipywidgets.VBox
        The panel, the items one below the other.

    Raises
    ------
    ValueError
        If the app already has an attribute of a control's name.
    TypeError
        If an item is not a Control, Row, str or widget.
    AttributeError
        If the app has no method named by ``on`` or ``click``.
    """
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
