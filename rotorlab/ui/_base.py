"""What every rotorlab App shares: a status line that shows errors without breaking the app,
and a guard that keeps the last valid figures when a callback fails."""

from __future__ import annotations

import html
import threading
import traceback

import ipywidgets as widgets

_ERROR_STYLE = (
    "background:#fdecea;border-left:4px solid #d62728;padding:6px 10px;margin:4px 0;"
    "font-family:system-ui,sans-serif;"
)
_INFO_STYLE = "color:#555;padding:2px 0;font-family:system-ui,sans-serif;font-size:90%;"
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


class App:
    """Base class. Subclasses build ``self.widget`` (what notebooks and Voilà display) and
    call :meth:`_guarded` around every recomputation."""

    title = "rotorlab app"

    def __init__(self):
        self.status = widgets.HTML(value="", layout=widgets.Layout(min_height="1.6em"))
        self.last_error: str | None = None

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
