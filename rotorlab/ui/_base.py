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
    """What stands where figures will be while the first (heavy) run is computed."""
    return widgets.HTML(f'<div class="rotorlab-preparing" style="{_PREPARING_STYLE}">⏳ '
                        f"{html.escape(text)}</div>")


class RunControls:
    """The Run button, the progress bar (``maximum`` steps) and the busy note of an app whose
    runs take seconds. :meth:`start` disables the button ("Running…"), :meth:`stage` moves
    the bar and says what is being done, :meth:`finish` gives the button back and colours
    the bar by the outcome. With ``hide_idle_bar`` the bar shows only during a run."""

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
        """The button, any ``extra`` widgets beside it, the bar and the note in one row."""
        return widgets.HBox([self.button, *extra, self.progress, self.busy])

    def stage(self, value: int, text: str) -> None:
        self.progress.value = value
        self.busy.value = (f'<div class="rotorlab-busy" style="{_BUSY_STYLE}">⏳ '
                           f"{html.escape(self._busy_prefix + text)}</div>")

    def start(self, text: str, value: int = 0) -> None:
        self.running = True
        self.button.disabled = True
        self.button.description = "Running…"
        self.button.icon = "hourglass-half"
        self.progress.bar_style = "info"
        self.progress.layout.visibility = "visible"
        self.stage(value, text)

    def finish(self, outcome: str | None = None) -> None:
        """End a run: ``outcome`` "success" fills the bar, "danger" marks it failed, None
        leaves it (an idle bar that hides is reset and hidden in any case)."""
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
    """Base class. Subclasses build ``self.widget`` (what notebooks and Voilà display) and
    call :meth:`_guarded` around every recomputation."""

    title = "rotorlab app"

    def __init__(self):
        self.status = widgets.HTML(value="", layout=widgets.Layout(min_height="1.6em"))
        self.last_error: str | None = None
        self._quiet = False

    @contextlib.contextmanager
    def quiet(self):
        """Set several controls at once (a preset, a catalogue entry) without each change
        recomputing: observers check :attr:`is_quiet` and return; the caller redraws once
        afterwards. Nests."""
        was, self._quiet = self._quiet, True
        try:
            yield
        finally:
            self._quiet = was

    @property
    def running(self) -> bool:
        """A run of an app with :class:`RunControls` (``self.run_controls``) is going on."""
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
        """Wait for a background run to finish (tests, scripts); True when none is left."""
        thread = getattr(self, "_background", None)
        if thread is not None:
            thread.join(timeout)
            return not thread.is_alive()
        return True

    def _ipython_display_(self):  # pragma: no cover - notebook convenience
        from IPython.display import display

        display(self.widget)
