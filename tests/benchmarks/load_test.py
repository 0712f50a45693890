"""Classroom load (issue 10): N students open an app at the same moment and move a slider.

For each N: a fresh `rotorlab serve` (short culling) is started and left to settle, its idle
memory is taken, then N pages in N fresh browser contexts of ONE Chromium start navigating
at once, student i to app i mod 8 (all eight apps in turn). Reported: the time until every
page rendered (harness.py's definition, measured in each page), one slider step per page
(all pressed together; keydown to the first frame with a redrawn figure), peak memory of the
server and its kernels (and of Chromium, apart), errors (page errors, console errors, pages
that never rendered with what they show instead, failure texts in pages, failing lines in
the server log), and, once every page is closed, whether the kernels are culled and memory
returns within 10 % of the idle level.

Bounded: N <= 60; each run's load phase stops after --timeout s (default 300) whatever its
state, then waits at most cull timeout + 70 s for culling; server start-up and settling have
their own bound (--settle-timeout, 240 s), and a watchdog kills the server and this process
if a run takes 2 minutes longer than all that. Only 127.0.0.1 is addressed.

    python tests/benchmarks/load_test.py --students 10 25 50
    rotorlab bench --load 10 25
Writes test-artifacts/load_test.json; exit status 1 when a page failed or errors were seen.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import statistics
import sys
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "browser"))

import harness  # noqa: E402

MAX_STUDENTS = 60
ARTIFACT = harness.ARTIFACTS / "load_test.json"
RENDER_TARGET_S = {25: 30.0}
# Culling as `rotorlab serve` does by default (interval 60 s there, 10 s here so that the
# recovery is seen sooner). A shorter idle timeout is not "just faster": at 30 s, every page
# of a class of 10 lost its kernel (culled with 0 connections while the page was still
# loading its scripts) and showed the widgets' text fallback "VBox(children=...)".
CULL_INTERVAL_S, CULL_IDLE_TIMEOUT_S = 10, 120
MEMORY_RECOVERY = 0.10  # within 10 % of idle
PROBE_POLL_MS = 100  # the in-page probe checks every 100 ms (raf on 60 pages costs CPU)
SLIDER_TIMEOUT_S = 60.0


def log(message: str) -> None:
    print(f"load_test [{time.strftime('%H:%M:%S')}]: {message}", file=sys.stderr, flush=True)


class Student:
    """One page in its own context, with what it reported."""

    def __init__(self, index: int, notebook: str, context):
        self.index, self.notebook, self.context = index, notebook, context
        self.page = context.new_page()
        self.page_errors: list[str] = []
        self.console_errors: list[str] = []
        self.failed_requests: list[str] = []
        self.foreign_requests: list[str] = []
        self.websocket_closed = 0
        self.rendered_s: float | None = None  # since the burst started
        self.render_s: float | None = None  # since this page's navigation started
        self.error_text: str | None = None
        self.slider: dict | None = None
        page = self.page
        page.on("pageerror", lambda e: self.page_errors.append(str(e)[:300]))
        page.on("console", self._on_console)
        page.on("requestfailed", lambda r: self.failed_requests.append(f"{r.url}: {r.failure}"))
        page.on("request", self._on_request)
        page.on("websocket", lambda ws: ws.on("close", self._on_ws_close))

    def _on_console(self, message) -> None:
        if message.type == "error":
            self.console_errors.append(message.text)

    def _on_request(self, request) -> None:
        if not harness.is_local(request.url):
            self.foreign_requests.append(request.url)

    def _on_ws_close(self, _ws) -> None:
        self.websocket_closed += 1

    def poll(self, burst_at: float) -> None:
        state = harness.probe_state(self.page)
        if not state:
            return
        if state.get("errorText") and self.error_text is None:
            self.error_text = state["errorText"]
        if state.get("done") and self.rendered_s is None:
            self.render_s = state["renderedAt"] / 1000
            self.rendered_s = (state["timeOrigin"] + state["renderedAt"]) / 1000 - burst_at

    def describe_failure(self) -> dict:
        """What a page that never rendered shows instead (so that it is not silent)."""
        try:
            text = harness.page_text(self.page)
            state = harness.probe_state(self.page) or {}
        except Exception as exc:  # noqa: BLE001
            return {"student": self.index, "notebook": self.notebook, "error": str(exc)[:300]}
        if any("does not exist" in e for e in self.console_errors):
            reason = "its kernel was gone (culled or died) when the page connected"
        elif "(children=" in text:
            reason = "widgets not rendered: the page shows their text fallback"
        elif not state.get("domContentLoaded"):
            reason = "the server never finished sending the page (notebook still executing?)"
        elif state.get("controlsAt") is None:
            reason = "still loading: no control shown"
        else:
            reason = "controls shown, figures not drawn"
        return {
            "student": self.index,
            "notebook": self.notebook,
            "reason": reason,
            "figures_seen": state.get("figures"),
            "figures_drawn": state.get("drawn"),
            "controls_seen": state.get("controlsAt") is not None,
            "html_complete": bool(state.get("domContentLoaded")),
            "page_error_texts": [t for t in harness.PAGE_ERROR_TEXTS if t in text],
            "text": " ".join(text.split())[:300],
            "websocket_closed": self.websocket_closed,
        }


def figure_sliders() -> dict[str, str]:
    """notebook -> the label of the slider the browser tests found to redraw a figure
    (test-artifacts/browser_apps.json), if they ran; else each page's first slider is used."""
    try:
        apps = json.loads((harness.ARTIFACTS / "browser_apps.json").read_text())["apps"]
    except (OSError, ValueError, KeyError):
        return {}
    return {
        nb: r["slider"]["slider"] for nb, r in apps.items() if r.get("slider", {}).get("slider")
    }


def press_slider(student: Student, preferred: dict[str, str]) -> bool:
    """Arm the redraw observer and press one arrow key on a slider of the page."""
    handles = harness.slider_handles(student.page)
    if not handles:
        student.slider = {"error": "no visible slider"}
        return False
    wanted = preferred.get(student.notebook)
    label, handle = next(((lb, h) for lb, h in handles if lb == wanted), handles[0])
    handle.focus()
    harness.arm_step(student.page)
    student.page.keyboard.press(harness.step_key(handle))
    student.slider = {"slider": label}
    return True


def idle_memory(server, samples: int = 3) -> dict:
    snaps = []
    for _ in range(samples):
        snaps.append(harness.memory_snapshot(server.process.pid))
        time.sleep(1.0)
    return {
        "total_rss_mb": statistics.median(s["total_rss_mb"] for s in snaps),
        "total_pss_mb": statistics.median(s["total_pss_mb"] for s in snaps),
        "n_kernels": max(s["n_kernels"] for s in snaps),
    }


def run(n_students: int, timeout_s: float = 300.0, settle_timeout_s: float = 240.0,
        apps: list[str] | None = None,
        cull_idle_timeout: int = CULL_IDLE_TIMEOUT_S) -> dict:  # fmt: skip
    """One classroom of n_students; the result dict (see the module docstring)."""
    if not 1 <= n_students <= MAX_STUDENTS:
        raise ValueError(f"students={n_students}: must be 1..{MAX_STUDENTS}")
    notebooks = apps or harness.app_notebooks()
    result: dict = {"students": n_students, "apps": notebooks, "errors": []}
    log(f"N={n_students}: starting the server")
    server = harness.launch_server(harness.ARTIFACTS / f"load-test-server-{n_students}.log",
                                   cull_interval=CULL_INTERVAL_S,
                                   cull_idle_timeout=cull_idle_timeout,
                                   timeout_s=settle_timeout_s)  # fmt: skip
    # culling check (<= 80 s) and shutting down come after the load phase's timeout
    recovery_s = cull_idle_timeout + 4 * CULL_INTERVAL_S + 30
    watchdog = threading.Timer(settle_timeout_s + timeout_s + recovery_s + 120, kill_everything,
                               [server])  # fmt: skip
    watchdog.daemon = True
    watchdog.start()
    try:
        server.wait_settled(settle_timeout_s)
        result["settled_after_s"] = time.time() - server.started_at
        result["idle_before"] = idle = idle_memory(server)
        log(f"N={n_students}: settled, idle {idle['total_rss_mb']:.0f} MB, "
            f"{idle['n_kernels']} kernels")  # fmt: skip
        log_mark = len(server.log())
        deadline = time.monotonic() + timeout_s
        with harness.Browser(poll_ms=PROBE_POLL_MS) as browser:
            students = [Student(i, notebooks[i % len(notebooks)], browser.new_context())
                        for i in range(n_students)]  # fmt: skip
            with harness.MemorySampler(server.process.pid, 0.5, browser.pid) as sampler:
                burst(students, server, deadline, result)
                sliders(students, result)
                result["peak"] = {
                    "server_kernels_rss_mb": sampler.peak_rss_mb,
                    "server_kernels_pss_mb": sampler.peak_pss_mb,
                    "kernels": sampler.peak_kernels,
                    "chromium_rss_mb": sampler.peak_extra_rss_mb,
                }
            collect_errors(students, result)
            for student in students:
                student.context.close()
        result["server_errors"] = server.server_errors(log_mark)
        result["errors"].extend(f"server log: {line[:200]}" for line in result["server_errors"])
        recovery(server, idle, recovery_s, result)
    finally:
        watchdog.cancel()
        server.stop()
    result["ok"] = ok(result)
    return result


def burst(students: list[Student], server, deadline: float, result: dict) -> None:
    burst_at = time.time()
    for student in students:
        url = server.url(student.notebook)
        student.page.evaluate("url => { window.location.href = url; }", url)
    result["navigations_started_within_s"] = time.time() - burst_at
    log(f"N={len(students)}: {len(students)} navigations started")
    pending = list(students)
    while pending and time.monotonic() < deadline:
        students[0].page.wait_for_timeout(1000)  # pumps the events; times are in-page
        for student in pending:
            student.poll(burst_at)
        pending = [s for s in pending if s.rendered_s is None]
    rendered = [s.rendered_s for s in students if s.rendered_s is not None]
    result["rendered"] = len(rendered)
    result["all_rendered_s"] = max(rendered) if not pending else None
    result["render_s_median"] = statistics.median(rendered) if rendered else None
    result["render_s_max"] = max(rendered) if rendered else None
    result["per_student_render_s"] = [
        None if s.rendered_s is None else round(s.rendered_s, 2) for s in students
    ]
    log(f"N={len(students)}: {len(rendered)} rendered, slowest "
        f"{result['render_s_max'] or float('nan'):.1f} s after the burst")  # fmt: skip


def sliders(students: list[Student], result: dict) -> None:
    ready = [s for s in students if s.rendered_s is not None]
    preferred = figure_sliders()
    pressed = [s for s in ready if press_slider(s, preferred)]
    end = time.monotonic() + SLIDER_TIMEOUT_S  # its own bound, after the load phase's
    waiting = list(pressed)
    while waiting and time.monotonic() < end:
        pressed[0].page.wait_for_timeout(200)
        for student in waiting:
            try:
                if harness.step_painted(student.page):
                    step = harness.step_result(student.page)
                    student.slider["latency_s"] = step.first_s if step else None
            except Exception as exc:  # noqa: BLE001 - a crashed page
                student.slider["error"] = str(exc)[:200]
        waiting = [s for s in waiting if "latency_s" not in s.slider and "error" not in s.slider]
    for student in waiting:
        student.slider["error"] = f"no figure redrawn within {SLIDER_TIMEOUT_S:g} s"
    latencies = [s.slider["latency_s"] for s in pressed if s.slider.get("latency_s") is not None]
    result["slider_steps"] = len(pressed)
    result["slider_redrawn"] = len(latencies)
    result["slider_latency_median_s"] = statistics.median(latencies) if latencies else None
    result["slider_latency_max_s"] = max(latencies) if latencies else None
    result["slider_failures"] = [
        {"student": s.index, "notebook": s.notebook, **s.slider}
        for s in ready
        if s.slider is None or "error" in s.slider
    ]


def collect_errors(students: list[Student], result: dict) -> None:
    errors = result["errors"]
    result["never_rendered"] = [s.describe_failure() for s in students if s.rendered_s is None]
    for failure in result["never_rendered"]:
        shows = failure.get("reason") or failure.get("error")
        errors.append(f"student {failure['student']} ({failure['notebook']}) never rendered, "
                      f"shows: {shows}")  # fmt: skip
    for s in students:
        tag = f"student {s.index} ({s.notebook})"
        errors.extend(f"{tag} page error: {e}" for e in s.page_errors)
        errors.extend(f"{tag} console error: {e[:200]}" for e in s.console_errors)
        errors.extend(f"{tag} request left 127.0.0.1: {u}" for u in s.foreign_requests)
        if s.error_text:
            errors.append(f"{tag} page shows: {s.error_text}")
    for failure in result.get("slider_failures", []):
        errors.append(f"student {failure['student']} ({failure['notebook']}) slider: "
                      f"{failure.get('error')}")  # fmt: skip
    result["failed_requests"] = [r for s in students for r in s.failed_requests][:50]


def recovery(server, idle: dict, wait_s: float, result: dict) -> None:
    """After the pages closed: wait (at most wait_s) for culling to bring memory back."""
    closed_at = time.monotonic()
    limit = idle["total_rss_mb"] * (1 + MEMORY_RECOVERY)
    end = closed_at + wait_s
    snap = harness.memory_snapshot(server.process.pid)
    while time.monotonic() < end:
        snap = harness.memory_snapshot(server.process.pid)
        if snap["n_kernels"] <= idle["n_kernels"] and snap["total_rss_mb"] <= limit:
            break
        time.sleep(1.0)
    recovered = snap["n_kernels"] <= idle["n_kernels"] and snap["total_rss_mb"] <= limit
    result["after_close"] = {
        "total_rss_mb": snap["total_rss_mb"],
        "n_kernels": snap["n_kernels"],
        "seconds_after_close": time.monotonic() - closed_at,
        "within_10pct_of_idle": recovered,
    }
    log(f"N={result['students']}: after close {snap['total_rss_mb']:.0f} MB, "
        f"{snap['n_kernels']} kernels, recovered: {recovered}")  # fmt: skip


def ok(result: dict) -> bool:
    target = RENDER_TARGET_S.get(result["students"])
    rendered_in_time = result.get("all_rendered_s") is not None and (
        target is None or result["all_rendered_s"] <= target
    )
    return (not result["errors"] and rendered_in_time
            and result.get("after_close", {}).get("within_10pct_of_idle", False))  # fmt: skip


def kill_everything(server) -> None:
    """The watchdog: the run overshot its bounds; stop the server and this process."""
    log("watchdog: time is up, stopping everything")
    try:
        os.killpg(server.process.pid, signal.SIGKILL)
    finally:
        os._exit(3)


def fmt(value, scale: float = 1.0, digits: int = 1) -> str:
    return "-" if value is None else f"{value * scale:.{digits}f}"


def table(results: list[dict]) -> str:
    head = ("N", "rendered", "all rendered s", "render median s", "slider median ms",
            "slider max ms", "peak MB", "peak kernels", "chromium MB", "errors", "recovered",
            "ok")  # fmt: skip
    lines = [head]
    for r in results:
        peak = r.get("peak", {})
        after = r.get("after_close", {})
        lines.append((
            str(r["students"]), f"{r.get('rendered', 0)}/{r['students']}",
            fmt(r.get("all_rendered_s")), fmt(r.get("render_s_median")),
            fmt(r.get("slider_latency_median_s"), 1e3, 0),
            fmt(r.get("slider_latency_max_s"), 1e3, 0),
            fmt(peak.get("server_kernels_rss_mb"), 1, 0), str(peak.get("kernels", "-")),
            fmt(peak.get("chromium_rss_mb"), 1, 0), str(len(r.get("errors", []))),
            str(after.get("within_10pct_of_idle", "-")), "ok" if r.get("ok") else "FAIL",
        ))  # fmt: skip
    widths = [max(len(line[i]) for line in lines) for i in range(len(head))]
    out = ["  ".join(c.ljust(w) for c, w in zip(line, widths, strict=True)) for line in lines]
    out.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(line.rstrip() for line in out)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="load_test.py", description=__doc__.split("\n")[0])
    parser.add_argument("--students", type=int, nargs="+", default=[10], metavar="N",
                        help=f"class sizes, one run each (≤ {MAX_STUDENTS})")  # fmt: skip
    parser.add_argument("--timeout", type=float, default=300.0, metavar="S",
                        help="bound of each run's load phase (default 300 s)")  # fmt: skip
    parser.add_argument("--settle-timeout", type=float, default=240.0, metavar="S",
                        help="bound of each server's start and settling (240 s)")  # fmt: skip
    parser.add_argument("--cull-idle-timeout", type=int, default=CULL_IDLE_TIMEOUT_S,
                        metavar="S", help="the server's idle-kernel timeout (default "
                        f"{CULL_IDLE_TIMEOUT_S} s, as rotorlab serve)")  # fmt: skip
    parser.add_argument("--apps", nargs="+", metavar="NAME", help="only these app notebooks")
    args = parser.parse_args(argv)
    bad = [n for n in args.students if not 1 <= n <= MAX_STUDENTS]
    if bad:
        parser.error(f"--students {bad}: each must be 1..{MAX_STUDENTS}")
    if not 0 < args.timeout <= 900:
        parser.error("--timeout must be in (0, 900] s")
    apps = None
    if args.apps:
        apps = [a if a.endswith(".ipynb") else f"{a}.ipynb" for a in args.apps]
    report = {"machine": harness.machine_info(), "runs": []}
    for n in args.students:
        try:
            report["runs"].append(run(n, args.timeout, args.settle_timeout, apps,
                                      args.cull_idle_timeout))  # fmt: skip
        except Exception as exc:  # noqa: BLE001 - report it, go on with the next size
            log(f"N={n}: {type(exc).__name__}: {exc}")
            report["runs"].append({"students": n, "errors": [f"{type(exc).__name__}: {exc}"],
                                   "ok": False})  # fmt: skip
        harness.write_json(ARTIFACT, report)
    print(table(report["runs"]))
    for r in report["runs"]:
        for error in r.get("errors", [])[:20]:
            print(f"N={r['students']}: {error}")
    print(f"details: {ARTIFACT}")
    return 0 if all(r.get("ok") for r in report["runs"]) else 1


if __name__ == "__main__":
    sys.exit(main())
