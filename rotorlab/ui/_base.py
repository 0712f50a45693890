"""What every rotorlab App shares: a status line that shows errors without breaking the app,
a guard that keeps the last valid figures when a callback fails, a way to set controls
without their observers reacting (:meth:`App.quiet`), and the Run button, progress bar and
busy note of the apps whose work takes seconds (:class:`RunControls`)."""

from __future__ import annotations

import contextlib
import html
import threading
import traceback

import ipywidgets as widgets

_ERROR_STYLE = (
    "background:#fdecea;border-left:4px solid #d62728;padding:6px 10px;margin:4px 0;"
    "font-family:system-ui,sans-serif;"
)
_INFO_STYLE = "color:#555;padding:2px 0;font-family:system-ui,sans-serif;font-size:90%;"
_BUSY_STYLE = ("color:#7a4b00;background:#fff4e0;border-left:4px solid #f0a020;"
               "padding:4px 10px;font-family:system-ui,sans-serif;")
_PREPARING_STYLE = (
    "color:#7a4b00;background:#fff4e0;border-left:4px solid #f0a020;padding:10px 14px;"
    "margin:6px 0;font-family:system-ui,sans-serif;"
)
#: How long a background first run waits before it starts (s): Voilà's page fetches the state
#: of every widget when its scripts have loaded, and a simulation holding the GIL would make
#: the page wait for it.
FIRST_RUN_DELAY_S = 0.5
FIRST_RUN_MODES = ("now", "background")


def preparing_placeholder(text: str) -> widgets.HTML:
    """What stands where figures will be while the first (heavy) run is computed.

    Parameters
    ----------
    text : str
        The note shown, plain text (HTML-escaped).

    Returns
    -------
    ipywidgets.HTML
        An hourglass and the note, in the "rotorlab-preparing" style.
    """
    return widgets.HTML(f'<div class="rotorlab-preparing" style="{_PREPARING_STYLE}">⏳ '
                        f"{html.escape(text)}</div>")


class RunControls:
    """The Run button, the progress bar and the busy note of an app whose runs take seconds.

    :meth:`start` disables the button ("Running…"), :meth:`stage` moves the bar and says
    what is being done, :meth:`finish` gives the button back and colours the bar by the
    outcome. :meth:`row` lays them out. Nothing is checked: the apps pass constants.

    Parameters
    ----------
    tooltip : str
        The Run button's tooltip.
    maximum : int, optional
        Steps of the progress bar (its ``max``); default 100.
    hide_idle_bar : bool, optional
        Show the bar only during a run (default False: always).
    busy_prefix : str, optional
        Text put before every busy note (default "").

    Attributes
    ----------
    button : ipywidgets.Button
        The Run button; the app connects its click.
    progress : ipywidgets.IntProgress
        The progress bar, from 0 to ``maximum``.
    busy : ipywidgets.HTML
        The note saying what is being computed (empty when idle).
    running : bool
        True between :meth:`start` and :meth:`finish`.
    """

    def __init__(self, tooltip: str, *, maximum: int = 100, hide_idle_bar: bool = False,
                 busy_prefix: str = ""):
        self.button = widgets.Button(description="Run", icon="play", button_style="primary",
                                     tooltip=tooltip)
        self.progress = widgets.IntProgress(
            value=0, min=0, max=maximum,
            layout=widgets.Layout(width="12em",
                                  visibility="hidden" if hide_idle_bar else "visible"))
        self.busy = widgets.HTML(value="", layout=widgets.Layout(min_height="1.6em"))
        self.running = False
        self._hide_idle_bar = hide_idle_bar
        self._busy_prefix = busy_prefix

    def row(self, *extra) -> widgets.HBox:
        """The button, any extra widgets beside it, the bar and the note in one row.

        Parameters
        ----------
        *extra : ipywidgets.Widget
            Widgets placed right of the button (e.g. a "run on release" checkbox).

        Returns
        -------
        ipywidgets.HBox
            The row.
        """
        return widgets.HBox([self.button, *extra, self.progress, self.busy])

    def stage(self, value: int, text: str) -> None:
        """Move the bar and say what is being done.

        Parameters
        ----------
        value : int
            New position of the bar, in [0, ``maximum``] (ipywidgets clips it).
        text : str
            What is being computed, plain text (HTML-escaped), after ``busy_prefix``.
        """
        self.progress.value = value
        self.busy.value = (f'<div class="rotorlab-busy" style="{_BUSY_STYLE}">⏳ '
                           f"{html.escape(self._busy_prefix + text)}</div>")

    def start(self, text: str, value: int = 0) -> None:
        """Begin a run: disable the button ("Running…"), show the bar, set the first stage.

        Parameters
        ----------
        text : str
            What is being computed first (see :meth:`stage`).
        value : int, optional
            Starting position of the bar; default 0.
        """
        self.running = True
        self.button.disabled = True
        self.button.description = "Running…"
        self.button.icon = "hourglass-half"
        self.progress.bar_style = "info"
        self.progress.layout.visibility = "visible"
        self.stage(value, text)

    def finish(self, outcome: str | None = None) -> None:
        """End a run: give the button back, clear the note and colour the bar.

        An idle bar that hides (``hide_idle_bar``) is reset and hidden in any case.

        Parameters
        ----------
        outcome : {"success", "danger"} or None, optional
            "success" fills the bar, "danger" marks it failed (another of ipywidgets' bar
            styles, "info", "warning" or "", is set as it is); None (default) leaves it.
        """
        self.running = False
        self.busy.value = ""
        self.button.disabled = False
        self.button.description = "Run"
        self.button.icon = "play"
        if outcome == "success":
            self.progress.value = self.progress.max
        if outcome is not None:
            self.progress.bar_style = outcome
        if self._hide_idle_bar:
            self.progress.value = 0
            self.progress.layout.visibility = "hidden"


class App:
    """Base class of the rotorlab apps.

    Subclasses build ``self.widget`` (what notebooks and Voilà display) and call
    :meth:`_guarded` around every recomputation: a bad input (ValueError, TypeError) or any
    other failure is shown in :attr:`status`, and the figures keep the last valid state.

    Attributes
    ----------
    title : str
        The app's heading (a class attribute).
    widget : ipywidgets.Widget
        What a notebook or Voilà displays (built by the subclass).
    status : ipywidgets.HTML
        The status line: an error ("Not possible: …") or an information note.
    last_error : str or None
        "ExceptionType: message" of the last failure shown, None once a valid state is
        shown again.
    """

    title = "rotorlab app"

    def __init__(self):
        self.status = widgets.HTML(value="", layout=widgets.Layout(min_height="1.6em"))
        self.last_error: str | None = None
        self._quiet = False

    @contextlib.contextmanager
    def quiet(self):
        """Context manager: set several controls at once without each change recomputing.

        For a preset or a catalogue entry: inside it observers check :attr:`is_quiet` and
        return; the caller redraws once afterwards. Nests (the state before is restored on
        exit, also on an error).
        """
        was, self._quiet = self._quiet, True
        try:
            yield
        finally:
            self._quiet = was

    @property
    def running(self) -> bool:
        """True while a run of an app with :class:`RunControls` (``self.run_controls``) is
        going on; always False for an app without them."""
        controls = getattr(self, "run_controls", None)
        return controls is not None and controls.running

    @property
    def is_quiet(self) -> bool:
        """True inside :meth:`quiet`: observers should not recompute."""
        return self._quiet

    def _show_error(self, exc: BaseException) -> None:
        self.last_error = f"{type(exc).__name__}: {exc}"
        self.status.value = (
            f'<div class="rotorlab-error" style="{_ERROR_STYLE}"><b>Not possible:</b> '
            f"{html.escape(str(exc))}<br><small>The plots show the last valid state.</small>"
            "</div>"
        )

    def _show_info(self, text: str) -> None:
        self.last_error = None
        self.status.value = f'<div class="rotorlab-info" style="{_INFO_STYLE}">{text}</div>'

    def _guarded(self, fn, *args, **kwargs):
        """Run ``fn``; on a ValueError/TypeError (bad input) show its message in the app.
        Any other exception is shown too, with its type, so the app stays usable."""
        try:
            result = fn(*args, **kwargs)
        except (ValueError, TypeError) as exc:
            self._show_error(exc)
            return None
        except Exception as exc:  # noqa: BLE001 - an app must survive any callback failure
            self._show_error(exc)
            traceback.print_exc()
            return None
        return result

    def _run_in_background(self, fn, delay_s: float = FIRST_RUN_DELAY_S) -> threading.Thread:
        """Run ``fn`` in a daemon thread after ``delay_s`` (the page is shown first); any
        failure is shown in the app like a callback's."""
        def target():
            self._guarded(fn)

        thread = threading.Timer(delay_s, target)
        thread.daemon = True
        thread.start()
        self._background = thread
        return thread

    def wait(self, timeout: float | None = None) -> bool:
        """Wait for a background run to finish (tests, scripts).

        Parameters
        ----------
        timeout : float or None, optional
            Longest wait, s (as :meth:`threading.Thread.join`); None (default): as long as
            it takes.

        Returns
        -------
        bool
            True when no background run is left (none was started, or it has finished).
        """
        thread = getattr(self, "_background", None)
        if thread is not None:
            thread.join(timeout)
            return not thread.is_alive()
        return True

    def _ipython_display_(self):  # pragma: no cover - notebook convenience
        from IPython.display import display

        display(self.widget)
