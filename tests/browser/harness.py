"""Measuring instruments for the apps as a browser meets them (no pytest in here).

Used by the browser tests (tests/browser/conftest.py, test_apps.py) and by the benchmarks
(tests/benchmarks/bench_apps.py, load_test.py). What it measures, precisely:

* **Rendered** (`wait_rendered`): an init script in every page polls (each animation frame,
  or every `poll_ms`) for: at least one control (`CONTROLS`) visible, at least one figure
  (`FIGURES`, a plotly graph div) displayed, and every displayed figure *drawn*: it has a
  non-empty box, an ``svg.main-svg``, plotly's ``_fullLayout``, and a drawn trace (or no trace
  at all). The render time is the first moment the condition held, provided it then held with
  the same number of figures for `stable_ms`: a figure that shows up later resets the clock.
  Times are ``performance.now()`` in the page, i.e. since the navigation started (the click),
  so they include the server's answer. After the page settled, `count_figures` tells whether
  the figure count at render time was the final one (`figures_at_render` vs `figures_final`).
* **Bytes on the wire** (`PageMeter`): a CDP session per page. HTTP: per request the
  ``encodedDataLength`` of ``Network.loadingFinished`` (headers + body as transferred; a cache
  hit counts 0), split by kind (js, css, html, font, xhr, image, other). WebSocket: the payload
  of every ``Network.webSocketFrameReceived/Sent`` (binary frames base64-decoded, text frames
  UTF-8), by direction, and the largest frames decoded (Jupyter's v1 websocket protocol or
  JSON: channel, msg_type, comm state keys) so that a report says where the bytes go.
* **Slider latency** (`step_slider`): a MutationObserver on the figures is armed, a capture
  ``keydown`` listener stamps the key press, one arrow key is pressed on a focused noUiSlider
  handle, and the latency is from the keydown to the first animation frame after the first
  mutation of a figure (``first_s``); ``last_s`` is the same for the last mutation before the
  figures stayed quiet for `quiet_ms` (all figures redrawn). ``changed`` says whether the
  figures' SVG differs afterwards.
* **Offline**: every request and websocket URL is recorded; `foreign_requests` are those to a
  host other than 127.0.0.1/localhost/::1. Console errors and page errors are recorded.
* **Server processes** (`process_tree`, `memory_snapshot`, `cpu_seconds`): from /proc only
  (VmRSS, Pss from smaps_rollup, utime+stime), for the `rotorlab serve` process tree, with
  the kernels told apart by their command line.
"""

from __future__ import annotations

import base64
import json
import os
import re
import shutil
import signal
import statistics
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from urllib.parse import urlsplit

REPO = Path(__file__).resolve().parents[2]
APPS_DIR = REPO / "apps"
ARTIFACTS = REPO / "test-artifacts"
GALLERY = "index.ipynb"
#: the gallery as `rotorlab serve` opens it: the plain page rotorlab._server renders from
#: index.ipynb (no kernel, no widgets); voila/render/index.ipynb is the same notebook in Voilà
GALLERY_PAGE = "voila/gallery"

# Flags that keep Chromium from reaching for the network on its own (updates, sync, QUIC
# probes), so that any request that leaves 127.0.0.1 comes from the page under test.
CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",  # CI runs as root
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
VIEWPORT = {"width": 1280, "height": 900}
LOCAL_HOSTS = {"127.0.0.1", "localhost", "::1"}

CONTROLS = (".widget-slider, .widget-dropdown, .widget-toggle-buttons, .widget-button, "
            ".widget-checkbox, .widget-text")  # fmt: skip
FIGURES = ".js-plotly-plot"
# the gallery's links, in the plain page (main) or in Voilà (not the hidden ¶ heading anchors)
GALLERY_LINKS = "main a[href], #rendered_cells a[href]:not(.anchor-link)"
# What Voilà or the widget manager put in the page when a cell, a kernel or a widget fails.
PAGE_ERROR_TEXTS = (
    "There was an error when executing cell",
    "Cell execution timed out",
    "Error displaying widget",
    "Kernel does not exist",
    "Kernel died",
    "Traceback (most recent call last)",
)
# Server log lines that mean a page did not get (or lost) its kernel, or a cell failed.
SERVER_ERROR_PATTERNS = (
    r"\[\w*Voila\] ERROR",
    r"rotorlab: a warm kernel failed",
    r"rotorlab: warm-up of kernel",
    r"Traceback \(most recent call last\)",
    r"Kernel does not exist",
    r"KernelRestarter: restarting kernel",
    r"Kernel died",
    r"Timeout waiting for IOPub output",  # a notebook's execution stalled: its page hangs
    r"WARNING \| 40[34] ",
    r"\b50[0-9] (GET|POST)",
)

STABLE_MS = 1500
SERVER_START_TIMEOUT_S = 180.0
POOL_REFILL_TIMEOUT_S = 180.0


def app_notebooks(apps_dir: Path = APPS_DIR) -> list[str]:
    return sorted(p.name for p in apps_dir.glob("*.ipynb") if p.name != GALLERY)


def find_chromium() -> str | None:
    return shutil.which("chromium") or (
        "/usr/bin/chromium" if os.path.exists("/usr/bin/chromium") else None
    )


def is_local(url: str) -> bool:
    parts = urlsplit(url)
    if parts.scheme in ("data", "blob", "about", "chrome", "chrome-extension", "devtools"):
        return True
    return parts.hostname in LOCAL_HOSTS


# --------------------------------------------------------------------------- server


@dataclass
class VoilaServer:
    """A `rotorlab serve` in its own process group; `started_at` is time.time() at Popen."""

    base_url: str
    log_path: Path
    process: subprocess.Popen
    started_at: float

    @property
    def port(self) -> int:
        return urlsplit(self.base_url).port

    def url(self, notebook: str) -> str:
        return f"{self.base_url}voila/render/{notebook}"

    def gallery_url(self) -> str:
        """The gallery page `rotorlab serve` opens in the browser."""
        return f"{self.base_url}{GALLERY_PAGE}"

    def static_url(self) -> str:
        """A small static file of the same server: the in-run reference for answer times."""
        return f"{self.base_url}voila/static/voila.js"

    def log(self) -> str:
        return self.log_path.read_text(errors="replace")

    def pool_is_filled(self, notebook: str | None = None) -> bool:
        """Whether the server's pool of ready kernels is full again (for `notebook`).

        Two kinds of pool, told apart by their log lines: Voilà's preheating (one kernel
        per notebook; one "Kernel pool of NB is filled" line per pooled kernel started, one
        "Using pre-heated kernel: ID for NB" per page served from it; "filled" comes when the
        notebook starts executing, not when it is done: see kernels_are_quiet), and
        rotorlab's warm kernels (rotorlab._server: "N of M warm kernel(s) ready" after each
        refill, "page served by warm kernel ID" per page). With neither in the log, True.
        """
        log = self.log()
        if "Kernel pool of" in log:
            names = [notebook] if notebook else set(re.findall(r"Kernel pool of (\S+) is", log))
            for name in names:
                name = re.escape(name)
                filled = len(re.findall(rf"Kernel pool of {name} is filled", log))
                used = len(re.findall(rf"Using pre-heated kernel: \S+ for {name}$", log, re.M))
                if filled < used + 1:
                    return False
            return True
        ready = list(re.finditer(r"(\d+) of (\d+) warm kernel\(s\) ready", log))
        if ready:
            last = ready[-1]
            served = log.rfind("page served by warm kernel")
            return int(last[1]) >= int(last[2]) and last.start() > served
        return True

    def kernel_models(self) -> list[dict]:
        """The REST models of the kernels the log says were started and not shut down."""
        log = self.log()
        gone = set(re.findall(r"Kernel shutdown: (\S+)", log))
        models = []
        for kernel_id in dict.fromkeys(re.findall(r"Kernel started: (\S+)", log)):
            if kernel_id in gone:
                continue
            try:
                with urllib.request.urlopen(
                    f"{self.base_url}api/kernels/{kernel_id}", timeout=10
                ) as reply:
                    models.append(json.load(reply))
            except (urllib.error.URLError, TimeoutError, ConnectionError):
                continue  # 404: shut down between the log read and now
        return models

    live_kernels = kernel_models

    def kernels_are_quiet(self, quiet_s: float = 1.5) -> bool:
        """No kernel busy, and none active for quiet_s: preheated notebooks have finished."""
        now = datetime.now(UTC)
        for model in self.kernel_models():
            last = datetime.fromisoformat(model["last_activity"])
            if model["execution_state"] != "idle" or (now - last).total_seconds() < quiet_s:
                return False
        return True

    def wait_pool_ready(self, notebook: str, timeout_s: float = POOL_REFILL_TIMEOUT_S) -> None:
        """Wait until `notebook` has a fully executed preheated kernel and nothing else runs."""
        self._wait(lambda: self.pool_is_filled(notebook) and self.kernels_are_quiet(),
                   f"the kernel pool of {notebook} to be ready", timeout_s)  # fmt: skip

    def wait_kernels_quiet(self, timeout_s: float = POOL_REFILL_TIMEOUT_S) -> None:
        """Wait until no kernel works: a page's figures have sent their first acknowledgements
        (plotly's views answer their kernel once drawn) and pool refills are done."""
        self._wait(self.kernels_are_quiet, "the kernels to go quiet", timeout_s)

    def wait_settled(self, timeout_s: float = POOL_REFILL_TIMEOUT_S, min_age_s: float = 20.0):
        """Every kernel pool filled and every kernel quiet, and at least min_age_s since the
        start (before its first log lines a pool cannot be told from no pool)."""
        time.sleep(max(0.0, self.started_at + min_age_s - time.time()))
        self._wait(lambda: self.pool_is_filled() and self.kernels_are_quiet(),
                   "every kernel pool to be filled and quiet", timeout_s)  # fmt: skip

    def server_errors(self, since_char: int = 0) -> list[str]:
        """Log lines (from character since_char on) that say a kernel or a cell failed."""
        pattern = re.compile("|".join(SERVER_ERROR_PATTERNS))
        return [line for line in self.log()[since_char:].splitlines() if pattern.search(line)]

    def stop(self) -> None:
        stop_process_group(self.process)

    def _wait(self, condition, what: str, timeout_s: float) -> None:
        deadline = time.monotonic() + timeout_s
        while not condition():
            if self.process.poll() is not None:
                raise RuntimeError(f"rotorlab serve exited ({self.process.returncode})")
            if time.monotonic() > deadline:
                raise TimeoutError(f"waited {timeout_s} s for {what}")
            time.sleep(0.5)


def serve_command(apps_dir: Path, cull_interval: int, cull_idle_timeout: int,
                  extra_args=()) -> list[str]:  # fmt: skip
    return [sys.executable, "-m", "rotorlab.cli", "serve", str(apps_dir),
            "--port", "0", "--no-browser",
            "--cull-interval", str(cull_interval), "--cull-idle-timeout", str(cull_idle_timeout),
            *extra_args]  # fmt: skip


def launch_server(log_path: Path, apps_dir: Path = APPS_DIR, cull_interval: int = 10,
                  cull_idle_timeout: int = 240, extra_args=(), wait_http: bool = True,
                  timeout_s: float = SERVER_START_TIMEOUT_S) -> VoilaServer:  # fmt: skip
    """`rotorlab serve APPS --port 0 --no-browser` in its own process group, log to log_path.

    Returns once the port is printed (and, with wait_http, once the server answers HTTP).
    """
    log_path.parent.mkdir(parents=True, exist_ok=True)
    command = serve_command(apps_dir, cull_interval, cull_idle_timeout, extra_args)
    env = dict(os.environ)
    env.setdefault("NUMBA_CACHE_DIR", str(REPO / ".numba_cache"))
    with open(log_path, "w") as log:
        started_at = time.time()
        process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, cwd=REPO,
                                   env=env, start_new_session=True)  # fmt: skip
    try:
        deadline = time.monotonic() + timeout_s
        port = wait_for_port(log_path, process, deadline)
        server = VoilaServer(f"http://127.0.0.1:{port}/", log_path, process, started_at)
        if wait_http:
            wait_for_http(server.base_url, process, deadline)
        return server
    except BaseException:
        stop_process_group(process)
        raise


def wait_for_port(log_path: Path, process: subprocess.Popen, deadline: float) -> int:
    """The port `rotorlab serve --port 0` printed."""
    while time.monotonic() < deadline:
        match = re.search(r"on port (\d+)", log_path.read_text(errors="replace"))
        if match:
            return int(match.group(1))
        if process.poll() is not None:
            raise RuntimeError(f"rotorlab serve exited ({process.returncode}): see {log_path}")
        time.sleep(0.02)
    raise TimeoutError(f"rotorlab serve printed no port: see {log_path}")


def http_answers(url: str, timeout_s: float = 5.0) -> bool:
    """Whether url answers HTTP at all (any status counts: the server is up)."""
    try:
        with urllib.request.urlopen(url, timeout=timeout_s):
            return True
    except urllib.error.HTTPError:
        return True
    except (urllib.error.URLError, ConnectionError, TimeoutError, OSError):
        return False


def wait_for_http(url: str, process: subprocess.Popen, deadline: float,
                  interval_s: float = 0.25) -> float:  # fmt: skip
    """Poll url until it answers; return time.time() of the first answer."""
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise RuntimeError(f"rotorlab serve exited ({process.returncode})")
        if http_answers(url):
            return time.time()
        time.sleep(interval_s)
    raise TimeoutError(f"{url} did not answer in time")


def fetch_time(url: str, repeat: int = 3) -> float:
    """Best wall time of a GET of url (body read), in s."""
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        with urllib.request.urlopen(url, timeout=30) as reply:
            reply.read()
        best = min(best, time.perf_counter() - start)
    return best


def stop_process_group(process: subprocess.Popen) -> None:
    """SIGTERM first (Voilà then shuts its kernels down), SIGKILL if it lingers."""
    if process.poll() is not None:
        return
    try:
        os.killpg(process.pid, signal.SIGTERM)
        process.wait(timeout=30)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.wait(timeout=10)
    except ProcessLookupError:
        pass


# --------------------------------------------------------------------------- /proc

CLK_TCK = os.sysconf("SC_CLK_TCK")
MB = 1e6


def _read(path: str) -> str | None:
    try:
        with open(path, errors="replace") as f:
            return f.read()
    except OSError:
        return None


def _stat_fields(pid: int) -> list[str] | None:
    text = _read(f"/proc/{pid}/stat")
    if text is None:
        return None
    return text[text.rindex(")") + 2 :].split()  # fields from 3 (state) on


def process_tree(root_pid: int) -> list[int]:
    """root_pid and all its descendants (from /proc/*/stat's ppid)."""
    children: dict[int, list[int]] = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            fields = _stat_fields(int(entry))
            if fields:
                children.setdefault(int(fields[1]), []).append(int(entry))
    tree, todo = [], [root_pid]
    while todo:
        pid = todo.pop()
        tree.append(pid)
        todo.extend(children.get(pid, []))
    return tree


def is_kernel(pid: int) -> bool:
    cmdline = _read(f"/proc/{pid}/cmdline") or ""
    return "ipykernel" in cmdline


def _kb_field(text: str | None, name: str) -> int:
    match = re.search(rf"^{name}:\s+(\d+) kB", text or "", re.M)
    return int(match.group(1)) * 1024 if match else 0


def process_memory(pid: int) -> dict:
    """RSS (VmRSS) and PSS (smaps_rollup: shared pages split among sharers), in bytes."""
    return {
        "pid": pid,
        "rss": _kb_field(_read(f"/proc/{pid}/status"), "VmRSS"),
        "pss": _kb_field(_read(f"/proc/{pid}/smaps_rollup"), "Pss"),
        "kernel": is_kernel(pid),
    }


def memory_snapshot(root_pid: int) -> dict:
    """Memory of the server's process tree: total, server part, per kernel (MB)."""
    procs = [process_memory(pid) for pid in process_tree(root_pid)]
    procs = [p for p in procs if p["rss"]]
    kernels = [p for p in procs if p["kernel"]]
    server = [p for p in procs if not p["kernel"]]
    return {
        "total_rss_mb": sum(p["rss"] for p in procs) / MB,
        "total_pss_mb": sum(p["pss"] for p in procs) / MB,
        "server_rss_mb": sum(p["rss"] for p in server) / MB,
        "n_kernels": len(kernels),
        "kernel_rss_mb": sorted((round(p["rss"] / MB, 1) for p in kernels), reverse=True),
        "kernel_pss_mb": sorted((round(p["pss"] / MB, 1) for p in kernels), reverse=True),
    }


def cpu_ticks(pids: list[int]) -> dict[int, int]:
    ticks = {}
    for pid in pids:
        fields = _stat_fields(pid)
        if fields:
            ticks[pid] = int(fields[11]) + int(fields[12])  # utime + stime
    return ticks


def cpu_percent(root_pid: int, window_s: float = 10.0) -> dict:
    """CPU used by the server's process tree over window_s, in % of one core."""
    before = cpu_ticks(process_tree(root_pid))
    start = time.monotonic()
    time.sleep(window_s)
    after = cpu_ticks(process_tree(root_pid))
    elapsed = time.monotonic() - start
    used = sum(after[pid] - before.get(pid, 0) for pid in after) / CLK_TCK
    per_kernel = [(after[p] - before.get(p, 0)) / CLK_TCK for p in after if is_kernel(p)]
    return {
        "window_s": elapsed,
        "cpu_s": used,
        "percent_of_core": 100.0 * used / elapsed,
        "kernel_cpu_s_max": max(per_kernel, default=0.0),
    }


class MemorySampler:
    """Samples memory_snapshot(root_pid) every interval_s in a thread; keeps the peaks."""

    def __init__(self, root_pid: int, interval_s: float = 0.5, extra_root: int | None = None):
        self.root_pid, self.interval_s, self.extra_root = root_pid, interval_s, extra_root
        self.peak_rss_mb = self.peak_pss_mb = self.peak_extra_rss_mb = 0.0
        self.peak_kernels = 0
        self.samples: list[tuple[float, float, int]] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self):
        while not self._stop.is_set():
            snap = memory_snapshot(self.root_pid)
            self.peak_rss_mb = max(self.peak_rss_mb, snap["total_rss_mb"])
            self.peak_pss_mb = max(self.peak_pss_mb, snap["total_pss_mb"])
            self.peak_kernels = max(self.peak_kernels, snap["n_kernels"])
            self.samples.append((time.time(), snap["total_rss_mb"], snap["n_kernels"]))
            if self.extra_root:
                extra = memory_snapshot(self.extra_root)["total_rss_mb"]
                self.peak_extra_rss_mb = max(self.peak_extra_rss_mb, extra)
            self._stop.wait(self.interval_s)

    def __enter__(self):
        self._thread.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self._thread.join(timeout=10)


# --------------------------------------------------------------------------- page probes

# Installed in every page (context.add_init_script) before its scripts run; it records into
# window.__rotorlab the ms since navigation start at which controls, a first drawn figure,
# the gallery links and "rendered" (see the module docstring) were first seen.
RENDER_PROBE_JS = r"""
(() => {
  if (window.__rotorlab) return;
  const cfg = %CONFIG%;
  const s = window.__rotorlab = {
    timeOrigin: performance.timeOrigin, controlsAt: null, firstFigureAt: null, linksAt: null,
    renderedAt: null, figures: 0, drawn: 0, done: false, errorText: null, polls: 0,
  };
  const displayed = el => el.getClientRects().length > 0;
  const hasBox = el => {
    const b = el.getBoundingClientRect();
    return b.width > 0 && b.height > 0;
  };
  const drawn = gd => {
    if (!hasBox(gd) || !gd.querySelector('svg.main-svg') || !gd._fullLayout) return false;
    const traces = gd._fullData || [];
    return traces.length === 0 || !!gd.querySelector(cfg.traces);
  };
  let candidate = null, candidateCount = -1, lastTextCheck = -1e9;
  const poll = () => {
    s.polls += 1;
    const now = performance.now();
    if (s.controlsAt === null && Array.from(document.querySelectorAll(cfg.controls))
        .some(el => displayed(el) && hasBox(el))) s.controlsAt = now;
    if (s.linksAt === null && Array.from(document.querySelectorAll(cfg.links))
        .some(el => displayed(el) && hasBox(el))) s.linksAt = now;
    const figures = Array.from(document.querySelectorAll(cfg.figures)).filter(displayed);
    const nDrawn = figures.filter(drawn).length;
    s.figures = figures.length; s.drawn = nDrawn;
    if (nDrawn > 0 && s.firstFigureAt === null) s.firstFigureAt = now;
    const ok = s.controlsAt !== null && figures.length > 0 && nDrawn === figures.length;
    if (!ok || figures.length !== candidateCount) {
      candidate = ok ? now : null; candidateCount = ok ? figures.length : -1;
    } else if (now - candidate >= cfg.stableMs) {
      s.renderedAt = candidate; s.figuresAtRender = candidateCount; s.done = true;
    }
    if (now - lastTextCheck > 1000 && document.body) {
      lastTextCheck = now;
      const text = document.body.textContent || '';
      const hit = cfg.errorTexts.find(t => text.includes(t));
      if (hit && s.errorText === null) { s.errorText = hit; s.errorAt = now; }
    }
    if (s.done || now > cfg.maxMs) return;
    if (cfg.pollMs > 0) setTimeout(poll, cfg.pollMs); else requestAnimationFrame(poll);
  };
  if (cfg.pollMs > 0) setTimeout(poll, 0); else requestAnimationFrame(poll);
})();
"""
DRAWN_TRACES = ".trace, .hm, .imagelayer image, .gl-container canvas, .pielayer .slice, .table"


def render_probe_script(poll_ms: int = 0, stable_ms: int = STABLE_MS,
                        max_ms: int = 600_000) -> str:  # fmt: skip
    config = {
        "pollMs": poll_ms, "stableMs": stable_ms, "maxMs": max_ms, "controls": CONTROLS,
        "figures": FIGURES, "links": GALLERY_LINKS, "traces": DRAWN_TRACES,
        "errorTexts": list(PAGE_ERROR_TEXTS),
    }  # fmt: skip
    return RENDER_PROBE_JS.replace("%CONFIG%", json.dumps(config))


PROBE_STATE_JS = """() => {
  const s = window.__rotorlab;
  if (!s) return null;
  const nav = performance.getEntriesByType('navigation')[0];
  return Object.assign({}, s, nav ? {responseStart: nav.responseStart,
    domContentLoaded: nav.domContentLoadedEventEnd, loadEnd: nav.loadEventEnd} : {});
}"""

# A MutationObserver on the figures plus a keydown stamp, for one slider step.
ARM_STEP_JS = """(figures) => {
  const old = window.__rotorlabStep;
  if (old && old.observer) old.observer.disconnect();
  const st = window.__rotorlabStep = {keyAt: null, firstAt: null, firstPaint: null,
                                      lastAt: null, lastPaint: null, mutations: 0};
  st.observer = new MutationObserver(records => {
    if (st.keyAt === null) return;
    if (!records.some(r => !(r.target.closest && r.target.closest('.modebar-container')))) return;
    const now = performance.now();
    st.mutations += records.length; st.lastAt = now;
    if (st.firstAt === null) {
      st.firstAt = now;
      requestAnimationFrame(() => { st.firstPaint = performance.now(); });
    }
    requestAnimationFrame(() => { st.lastPaint = performance.now(); });
  });
  for (const gd of document.querySelectorAll(figures)) {
    st.observer.observe(gd, {subtree: true, childList: true, attributes: true,
                             characterData: true});
  }
  document.addEventListener('keydown', () => { st.keyAt = performance.now(); },
                            {once: true, capture: true});
}"""
STEP_PAINTED_JS = "() => window.__rotorlabStep && window.__rotorlabStep.firstPaint !== null"
STEP_QUIET_JS = """(quietMs) => { const st = window.__rotorlabStep;
  return st.lastPaint !== null && performance.now() - st.lastAt > quietMs; }"""
STEP_RESULT_JS = """() => {
  const st = window.__rotorlabStep;
  if (st.observer) st.observer.disconnect();
  return {keyAt: st.keyAt, firstAt: st.firstAt, firstPaint: st.firstPaint, lastAt: st.lastAt,
          lastPaint: st.lastPaint, mutations: st.mutations}; }"""
# A short fingerprint of everything the figures draw (length + hash of the SVG markup).
FIGURES_SIGNATURE_JS = """(figures) => {
  const text = Array.from(document.querySelectorAll(figures + ' svg.main-svg'),
                          svg => svg.innerHTML).join('\\n');
  let h = 0; for (let i = 0; i < text.length; i++) h = (h * 31 + text.charCodeAt(i)) | 0;
  return text.length + ':' + h;
}"""
COUNT_FIGURES_JS = """(figures) => Array.from(document.querySelectorAll(figures))
  .filter(el => el.getClientRects().length > 0).length"""


# --------------------------------------------------------------------------- browser


class Browser:
    """Debian's Chromium driven by Playwright (sync API); `new_context()` is a fresh profile.

    `playwright install` is never needed: the executable is Debian's.
    """

    def __init__(self, executable: str | None = None, poll_ms: int = 0,
                 stable_ms: int = STABLE_MS):  # fmt: skip
        self.executable = executable or find_chromium()
        if self.executable is None:
            raise RuntimeError("no chromium on PATH (apt-get install -y chromium)")
        self.probe = render_probe_script(poll_ms, stable_ms)
        self._playwright = self.browser = None

    def __enter__(self) -> Browser:
        from playwright.sync_api import sync_playwright

        self._playwright = sync_playwright().start()
        try:
            self.browser = self._playwright.chromium.launch(
                executable_path=self.executable, headless=True, args=CHROMIUM_FLAGS
            )
        except BaseException:
            self._playwright.stop()
            raise
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        if self.browser is not None:
            try:
                self.browser.close()
            except Exception:  # noqa: BLE001 - the driver may already be gone
                pass
            self.browser = None
        if self._playwright is not None:
            self._playwright.stop()
            self._playwright = None

    @property
    def pid(self) -> int | None:
        """The browser process id (for its memory), found as a child of the driver."""
        for pid in process_tree(os.getpid()):
            argv = (_read(f"/proc/{pid}/cmdline") or "").split("\0")
            if "chromium" in argv[0] and not any(a.startswith("--type=") for a in argv):
                return pid
        return None

    def new_context(self, default_timeout_ms: float = 60_000):
        """A new browser context: its own empty cache, cookies and storage (a fresh profile)."""
        context = self.browser.new_context(viewport=VIEWPORT)
        context.set_default_timeout(default_timeout_ms)
        context.add_init_script(self.probe)
        return context


# --------------------------------------------------------------------------- bytes


def _kind(resource_type: str | None, mime: str | None, url: str) -> str:
    resource_type, mime = (resource_type or "").lower(), (mime or "").lower()
    if resource_type == "script" or "javascript" in mime:
        return "js"
    if resource_type == "stylesheet" or "css" in mime:
        return "css"
    if resource_type == "document":
        return "html"
    if resource_type == "font" or "font" in mime:
        return "font"
    if resource_type in ("xhr", "fetch"):
        return "xhr"
    if resource_type == "image" or mime.startswith("image/"):
        return "image"
    return "other"


def decode_frame(payload: str, opcode: int, parse_content: bool) -> tuple[int, dict]:
    """Size in bytes of one websocket frame and what it is (channel, msg_type, comm state)."""
    if opcode == 2:
        data = base64.b64decode(payload)
        size = len(data)
        info = _v1_message(data, parse_content)
    else:
        size = len(payload.encode())
        info = _json_message(payload, parse_content)
    return size, info


def _v1_message(data: bytes, parse_content: bool) -> dict:
    """Jupyter's v1.kernel.websocket.jupyter.org framing: offsets, channel, header, ..."""
    try:
        n = int.from_bytes(data[:8], "little")
        offsets = [int.from_bytes(data[8 * (i + 1) : 8 * (i + 2)], "little") for i in range(n)]
        offsets.append(len(data))
        parts = [data[offsets[i] : offsets[i + 1]] for i in range(n)]
        info = {"channel": parts[0].decode(), **_header(json.loads(parts[1]))}
        info["buffers_bytes"] = sum(len(p) for p in parts[5:])
        if parse_content:
            info.update(_content(json.loads(parts[4])))
        return info
    except (ValueError, IndexError, UnicodeDecodeError):
        return {"channel": "?", "msg_type": "?"}


def _json_message(text: str, parse_content: bool) -> dict:
    if not parse_content:
        match = re.search(r'"msg_type":\s*"(\w+)"', text[:4000])
        channel = re.search(r'"channel":\s*"(\w+)"', text[:4000])
        return {"channel": channel.group(1) if channel else "?",
                "msg_type": match.group(1) if match else "?"}  # fmt: skip
    try:
        msg = json.loads(text)
    except ValueError:
        return {"channel": "?", "msg_type": "?"}
    info = {"channel": msg.get("channel", "?"), **_header(msg.get("header", {}))}
    info.update(_content(msg.get("content", {})))
    return info


def _header(header: dict) -> dict:
    return {"msg_type": header.get("msg_type", "?")}


def _content(content: dict) -> dict:
    """For comm messages: the target/method and the largest keys of the widget state."""
    info = {}
    if "target_name" in content:
        info["target_name"] = content["target_name"]
    data = content.get("data") if isinstance(content, dict) else None
    if isinstance(data, dict):
        if "method" in data:
            info["method"] = data["method"]
        state = data.get("state")
        if isinstance(state, dict):
            sizes = {k: len(json.dumps(v)) for k, v in state.items()}
            top = sorted(sizes.items(), key=lambda kv: -kv[1])[:4]
            info["state_keys_bytes"] = dict(top)
            if "_model_name" in state:
                info["model"] = f"{state.get('_model_module', '')}:{state['_model_name']}"
    return info


HTTP_KINDS = ("js", "css", "html", "font", "xhr", "image", "other")
BIG_FRAME_BYTES = 50_000


class PageMeter:
    """Bytes on the wire, requests and errors of one page (attach before navigating).

    Event handlers run when the sync API pumps its events: wait with page.wait_for_timeout,
    not time.sleep, while bytes are still arriving.
    """

    def __init__(self, page, keep_frames: int = 8):
        self.page, self.keep_frames = page, keep_frames
        self.requests: list[str] = []
        self.failed_requests: list[str] = []
        self.http_errors: list[str] = []
        self.console_errors: list[str] = []
        self.page_errors: list[str] = []
        self.websocket_closed: list[str] = []
        self._requests: dict[str, dict] = {}
        self.reset()
        page.on("request", lambda request: self.requests.append(request.url))
        page.on("websocket", self._on_websocket)
        page.on("requestfailed", lambda r: self.failed_requests.append(f"{r.url}: {r.failure}"))
        page.on("console", self._on_console)
        page.on("pageerror", lambda error: self.page_errors.append(str(error)))
        self.cdp = page.context.new_cdp_session(page)
        for event, handler in (
            ("Network.requestWillBeSent", self._on_request),
            ("Network.responseReceived", self._on_response),
            ("Network.requestServedFromCache", self._on_cache_hit),
            ("Network.loadingFinished", self._on_finished),
            ("Network.webSocketFrameReceived", lambda e: self._on_frame(e, "in")),
            ("Network.webSocketFrameSent", lambda e: self._on_frame(e, "out")),
        ):
            self.cdp.on(event, handler)
        self.cdp.send("Network.enable")

    # -- counters
    def reset(self) -> None:
        """Start a new window of counters (the request/error lists are kept)."""
        self.http = {kind: 0 for kind in HTTP_KINDS}
        self.http_count = self.cache_hits = self.not_modified = 0
        self.ws = {"in": 0, "out": 0}
        self.ws_frames = {"in": 0, "out": 0}
        self.ws_by_type: dict[str, int] = {}
        self.big_frames: list[dict] = []
        self.largest_http: list[tuple[int, str]] = []
        self.last_event = time.monotonic()

    def snapshot(self) -> dict:
        http_total = sum(self.http.values())
        ws_total = self.ws["in"] + self.ws["out"]
        return {
            "total_bytes": http_total + ws_total,
            "http_bytes": http_total,
            "ws_bytes": ws_total,
            "http_by_kind": dict(self.http),
            "ws_in_bytes": self.ws["in"],
            "ws_out_bytes": self.ws["out"],
            "ws_frames": dict(self.ws_frames),
            "ws_by_msg_type": dict(sorted(self.ws_by_type.items(), key=lambda kv: -kv[1])),
            "http_requests": self.http_count,
            "http_cache_hits": self.cache_hits,
            "http_304": self.not_modified,
            "largest_http": [
                {"bytes": b, "url": u} for b, u in sorted(self.largest_http, reverse=True)[:8]
            ],
            "largest_ws_frames": sorted(self.big_frames, key=lambda f: -f["bytes"])[
                : self.keep_frames
            ],
        }

    def wait_quiet(self, quiet_s: float = 2.0, timeout_s: float = 30.0) -> bool:
        """Wait until no network event for quiet_s (True) or timeout_s passed (False)."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            self.page.wait_for_timeout(200)
            if time.monotonic() - self.last_event >= quiet_s:
                return True
        return False

    # -- offline and errors
    def foreign_requests(self) -> list[str]:
        return [url for url in self.requests if not is_local(url)]

    def problems(self) -> dict:
        return {
            "foreign_requests": self.foreign_requests(),
            "failed_requests": self.failed_requests,
            "http_errors": self.http_errors,
            "console_errors": self.console_errors,
            "page_errors": self.page_errors,
            "websocket_closed": self.websocket_closed,
        }

    # -- handlers
    def _on_websocket(self, socket) -> None:
        self.requests.append(socket.url)
        socket.on("close", lambda ws: self.websocket_closed.append(ws.url))

    def _on_console(self, message) -> None:
        if message.type == "error":
            self.console_errors.append(message.text)

    def _on_request(self, event) -> None:
        self.last_event = time.monotonic()
        self._requests[event["requestId"]] = {
            "url": event["request"]["url"], "type": event.get("type"), "cached": False,
        }  # fmt: skip

    def _on_response(self, event) -> None:
        self.last_event = time.monotonic()
        req = self._requests.setdefault(event["requestId"], {"cached": False})
        response = event["response"]
        req.update(url=response["url"], type=event.get("type"), mime=response.get("mimeType"))
        req["cached"] |= bool(response.get("fromDiskCache") or response.get("fromPrefetchCache")
                              or response.get("fromServiceWorker"))  # fmt: skip
        status = response.get("status", 0)
        if status == 304:
            self.not_modified += 1
        elif status >= 400:
            self.http_errors.append(f"{status} {response['url']}")

    def _on_cache_hit(self, event) -> None:
        self._requests.setdefault(event["requestId"], {})["cached"] = True

    def _on_finished(self, event) -> None:
        self.last_event = time.monotonic()
        req = self._requests.pop(event["requestId"], {})
        url = req.get("url", "")
        if not url.startswith(("http:", "https:")):
            return
        self.http_count += 1
        if req.get("cached"):
            self.cache_hits += 1
            return
        size = int(event.get("encodedDataLength", 0))
        self.http[_kind(req.get("type"), req.get("mime"), url)] += size
        self.largest_http.append((size, url))
        if len(self.largest_http) > 64:
            self.largest_http = sorted(self.largest_http, reverse=True)[:16]

    def _on_frame(self, event, direction: str) -> None:
        self.last_event = time.monotonic()
        response = event["response"]
        payload, opcode = response.get("payloadData", ""), response.get("opcode", 1)
        big = len(payload) > BIG_FRAME_BYTES
        size, info = decode_frame(payload, opcode, parse_content=big)
        self.ws[direction] += size
        self.ws_frames[direction] += 1
        key = f"{direction} {info.get('channel', '?')}/{info.get('msg_type', '?')}"
        self.ws_by_type[key] = self.ws_by_type.get(key, 0) + size
        if big:
            info.update(bytes=size, direction=direction)
            info["has_plotly_js"] = _has_plotly(payload, opcode)
            self.big_frames.append(info)
            self.big_frames = sorted(self.big_frames, key=lambda f: -f["bytes"])[:32]


def _has_plotly(payload: str, opcode: int) -> bool:
    """Whether a frame carries plotly.js's source (its banner or its bundle's name)."""
    text = base64.b64decode(payload).decode("utf-8", "replace") if opcode == 2 else payload
    return "plotly.js v" in text or "Plotly.newPlot" in text or "plotly.min.js" in text


# --------------------------------------------------------------------------- views


@dataclass
class View:
    """One page view: its page, its meter, its render state (times in s since navigation)."""

    notebook: str
    page: object
    meter: PageMeter
    started_at: float  # time.time() just before the navigation
    state: dict = field(default_factory=dict)

    @property
    def render_s(self) -> float | None:
        at = self.state.get("renderedAt")
        return None if at is None else at / 1000.0

    def close(self) -> None:
        try:
            self.page.close()
        except Exception:  # noqa: BLE001 - a crashed page is already closed
            pass


def open_view(context, url: str, notebook: str = "", blocking: bool = True,
              retry_refused_s: float = 0.0) -> View:  # fmt: skip
    """A new tab with a PageMeter attached, navigated to url.

    blocking=False starts the navigation without waiting for the server's answer (many pages
    at once); the render probe measures from navigation start either way. With
    retry_refused_s, a refused connection (server not listening yet) is retried every 50 ms
    in a new tab for that long, as a user pressing reload would; `started_at` is then the
    start of the navigation that connected.
    """
    deadline = time.monotonic() + retry_refused_s
    while True:
        page = context.new_page()
        meter = PageMeter(page)
        started_at = time.time()
        if not blocking:
            page.evaluate("url => { window.location.href = url; }", url)
            break
        try:
            page.goto(url, wait_until="commit", timeout=300_000)
            break
        except Exception as exc:  # noqa: BLE001 - playwright's Error
            page.close()
            if "ERR_CONNECTION_REFUSED" not in str(exc) or time.monotonic() > deadline:
                raise
            time.sleep(0.05)
    return View(notebook, page, meter, started_at)


def probe_state(page) -> dict | None:
    try:
        return page.evaluate(PROBE_STATE_JS)
    except Exception:  # noqa: BLE001 - navigating (context destroyed): not there yet
        return None


def wait_rendered(view: View, timeout_s: float = 180.0, what: str = "done") -> dict:
    """Wait until the probe reports `what` ("done" = rendered, or "linksAt" for the gallery);
    view.state gets the probe's state. Raises TimeoutError (state kept) if it never does."""
    deadline = time.monotonic() + timeout_s
    condition = "s.done" if what == "done" else f"s.{what} !== null"
    js = f"() => {{ const s = window.__rotorlab; return !!(s && {condition}); }}"
    while True:
        remaining = deadline - time.monotonic()
        try:
            view.page.wait_for_function(js, polling=100, timeout=max(remaining, 0.1) * 1000)
            break
        except Exception as exc:  # noqa: BLE001
            if "Timeout" in type(exc).__name__ or time.monotonic() >= deadline:
                view.state = probe_state(view.page) or {}
                raise TimeoutError(f"{view.notebook}: not {what} within {timeout_s} s: "
                                   f"{json.dumps(view.state)}") from None  # fmt: skip
            view.page.wait_for_timeout(100)  # the page navigated under us: poll again
    view.state = probe_state(view.page) or {}
    return view.state


def count_figures(page) -> int:
    return page.evaluate(COUNT_FIGURES_JS, FIGURES)


def figures_signature(page) -> str:
    return page.evaluate(FIGURES_SIGNATURE_JS, FIGURES)


def page_text(page) -> str:
    return page.locator("body").inner_text()


def page_error_texts(page) -> list[str]:
    text = page_text(page)
    return [message for message in PAGE_ERROR_TEXTS if message in text]


# --------------------------------------------------------------------------- sliders


@dataclass
class StepResult:
    first_s: float  # keydown -> first frame after the first figure mutation
    last_s: float  # keydown -> first frame after the last mutation (figures quiet again)
    changed: bool  # the figures' SVG differs from before the step
    mutations: int


def step_key(handle) -> str:
    """ArrowRight, unless the handle already sits at its maximum."""
    now, top = handle.get_attribute("aria-valuenow"), handle.get_attribute("aria-valuemax")
    try:
        return "ArrowLeft" if float(now) >= float(top) else "ArrowRight"
    except (TypeError, ValueError):
        return "ArrowRight"


def arm_step(page) -> None:
    page.evaluate(ARM_STEP_JS, FIGURES)


def step_painted(page) -> bool:
    return bool(page.evaluate(STEP_PAINTED_JS))


def step_result(page, before: str | None = None) -> StepResult | None:
    raw = page.evaluate(STEP_RESULT_JS)
    if raw["keyAt"] is None or raw["firstPaint"] is None:
        return None
    changed = before is None or figures_signature(page) != before
    last_paint = raw["lastPaint"] if raw["lastPaint"] is not None else raw["firstPaint"]
    return StepResult((raw["firstPaint"] - raw["keyAt"]) / 1000,
                      (last_paint - raw["keyAt"]) / 1000, changed, raw["mutations"])  # fmt: skip


def step_slider(page, handle, timeout_ms: float = 15_000, quiet_ms: float = 300
                ) -> StepResult | None:  # fmt: skip
    """One arrow key on a slider handle; None if no figure changed within timeout_ms."""
    from playwright.sync_api import TimeoutError as PlaywrightTimeout

    handle.focus()
    before = figures_signature(page)
    arm_step(page)
    page.keyboard.press(step_key(handle))
    try:
        page.wait_for_function(STEP_PAINTED_JS, polling=50, timeout=timeout_ms)
    except PlaywrightTimeout:
        page.evaluate(STEP_RESULT_JS)  # disconnect the observer
        return None
    try:
        page.wait_for_function(STEP_QUIET_JS, arg=quiet_ms, polling=50, timeout=timeout_ms)
    except PlaywrightTimeout:
        pass  # still redrawing after timeout_ms: last_s is the last seen
    result = step_result(page, before)
    if result is not None and not result.changed:
        return None
    return result


def slider_handles(page):
    """(label, handle) of every visible, enabled slider, in page order."""
    sliders = page.locator(".widget-slider:visible")
    found = []
    for index in range(sliders.count()):
        slider = sliders.nth(index)
        handle = slider.locator(".noUi-handle").first
        if handle.count() == 0 or handle.get_attribute("disabled") is not None:
            continue
        label = slider.locator(".widget-label")
        text = label.first.inner_text().strip() if label.count() else f"slider {index}"
        found.append((text, handle))
    return found


def find_figure_slider(page, timeouts_ms=(5_000, 15_000)):
    """The first slider whose step redraws a figure: (label, handle, first StepResult), or
    None. A slider whose step leaves every figure unchanged within the first timeout is taken
    to drive no figure and the next is tried; a second pass waits longer (a stalled kernel on
    a loaded machine was seen to swallow a whole first pass)."""
    for timeout_ms in timeouts_ms:
        for label, handle in slider_handles(page):
            result = step_slider(page, handle, timeout_ms)
            if result is not None:
                return label, handle, result
    return None


def slider_latencies(page, steps: int = 5, timeout_ms: float = 15_000) -> dict:
    """Steps of the first figure-driving slider: median/max of first_s, bytes per step."""
    found = find_figure_slider(page)
    if found is None:
        return {"slider": None, "error": "no slider step changed any figure"}
    label, handle, first = found
    results, missed = [first], 0
    for _ in range(steps - 1):
        result = step_slider(page, handle, timeout_ms)
        if result is None:
            missed += 1
        else:
            results.append(result)
    firsts = [r.first_s for r in results]
    return {
        "slider": label,
        "steps": len(results),
        "missed_steps": missed,
        "latency_median_s": statistics.median(firsts),
        "latency_max_s": max(firsts),
        "latencies_s": [round(x, 4) for x in firsts],
        "all_redrawn_median_s": statistics.median(r.last_s for r in results),
    }


# --------------------------------------------------------------------------- one app visit


def screenshot(page, path: Path) -> None:
    """A PNG of the whole app: Voilà scrolls inside #rendered_cells, so grow the viewport."""
    viewport = page.viewport_size
    height = page.evaluate(
        "() => (document.querySelector('#rendered_cells') || document.body).scrollHeight"
    )
    page.set_viewport_size({"width": viewport["width"], "height": min(int(height) + 40, 4000)})
    page.wait_for_timeout(700)  # let plotly re-lay out after the resize
    page.screenshot(path=str(path))
    page.set_viewport_size(viewport)


def view_record(view: View, bytes_snapshot: dict) -> dict:
    s = view.state
    ms = lambda key: None if s.get(key) is None else round(s[key] / 1000, 3)  # noqa: E731
    return {
        "render_s": view.render_s,
        "server_answer_s": ms("responseStart"),
        "dom_content_loaded_s": ms("domContentLoaded"),
        "controls_s": ms("controlsAt"),
        "first_figure_s": ms("firstFigureAt"),
        "figures_at_render": s.get("figuresAtRender"),
        "page_error_text": s.get("errorText"),
        "bytes": bytes_snapshot,
    }


def measure_view(context, server: VoilaServer, notebook: str, timeout_s: float = 180.0,
                 quiet_s: float = 2.0) -> tuple[View, dict]:  # fmt: skip
    """Open notebook in a new tab of context; wait rendered and network-quiet; the view and
    its record (render times, bytes of this view)."""
    view = open_view(context, server.url(notebook), notebook)
    try:
        wait_rendered(view, timeout_s)
    except TimeoutError as exc:
        # what the student would see and what the server said: the only traces a CI run keeps
        try:
            text = page_text(view.page)[-800:]
        except Exception:  # noqa: BLE001 - a crashed or navigating page
            text = "(unreadable)"
        log_tail = "\n".join(server.log().splitlines()[-40:])
        view.close()
        raise TimeoutError(f"{exc}\n--- the page shows:\n{text}\n"
                           f"--- the server's last log lines:\n{log_tail}") from None
    view.meter.wait_quiet(quiet_s, timeout_s=30)
    return view, view_record(view, view.meter.snapshot())


def visit_app(browser: Browser, server: VoilaServer, notebook: str, *, slider_steps: int = 5,
              repeat_view: bool = True, settle: bool = True, timeout_s: float = 180.0,
              screenshot_path: Path | None = None) -> dict:  # fmt: skip
    """A new user's visit: first view in a fresh context (cold cache), slider steps, then a
    repeat view of the same app in a new tab of the same context (warm cache).

    With settle, the first view starts when the notebook's pool kernel is ready and the
    server is quiet, and the slider steps start when the kernels are quiet again.
    Returns the record: first_view, slider, repeat_view, figures_final, problems, machine load.
    """
    record: dict = {"notebook": notebook, "load_average_1min": round(os.getloadavg()[0], 2)}
    context = browser.new_context()
    try:
        if settle:
            server.wait_pool_ready(notebook)
        view, record["first_view"] = measure_view(context, server, notebook, timeout_s)
        try:
            if settle:
                server.wait_kernels_quiet()
            record["figures_final"] = count_figures(view.page)
            # more figures after settling than at "rendered": a figure came later than
            # STABLE_MS after the others and the render time is too early
            record["render_premature"] = record["figures_final"] > (
                record["first_view"]["figures_at_render"] or 0
            )
            record["first_view"]["page_errors_after_settle"] = page_error_texts(view.page)
            if screenshot_path is not None:
                screenshot(view.page, screenshot_path)
            view.meter.reset()
            record["slider"] = slider_latencies(view.page, slider_steps)
            steps = max(record["slider"].get("steps") or 0, 1)
            record["slider"]["ws_bytes_per_step"] = round(view.meter.snapshot()["ws_bytes"] / steps)
            record["problems"] = view.meter.problems()
            record["page_errors_text"] = page_error_texts(view.page)
        finally:
            view.close()
        if repeat_view:
            if settle:
                server.wait_pool_ready(notebook)
            repeat, record["repeat_view"] = measure_view(context, server, notebook, timeout_s)
            try:
                for key, value in repeat.meter.problems().items():
                    record["problems"][key] = record["problems"].get(key, []) + value
            finally:
                repeat.close()
    finally:
        context.close()
    return record


def machine_info() -> dict:
    try:
        command = [find_chromium() or "chromium", "--version"]
        chromium = subprocess.run(command, capture_output=True, text=True, timeout=30).stdout
        chromium = chromium.strip()
    except (OSError, subprocess.SubprocessError):
        chromium = None
    import platform

    return {"cpus": os.cpu_count(), "python": platform.python_version(), "chromium": chromium,
            "load_average_1min": round(os.getloadavg()[0], 2)}  # fmt: skip


def write_json(path: Path, data) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=2, default=str) + "\n")
