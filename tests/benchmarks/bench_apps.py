"""The apps as a new user meets them (issue 10): start-up, first render, bytes, slider, idle.

Drives Debian's Chromium through tests/browser/harness.py (definitions of "rendered", bytes
on the wire and slider latency are there) against servers it starts itself:

(a) gallery visible after `rotorlab serve` starts (baseline: the server's first HTTP answer
    of a static file, same start); the gallery must load no plotting library;
(b) every app opened 10 s after a fresh server start (one start per app), in a fresh
    profile: median and worst first render, from the click at 10 s (a refused connection is
    retried every 50 ms, as a user pressing reload);
(c) settled first render: once the kernel pool is filled and every kernel quiet (at least
    90 s, quick: 30 s, after start), fresh profile per app;
(d) first-view and repeat-view bytes per app (repeat: a new tab in the same profile);
(e) slider latency per app (keydown to the first frame showing a redrawn figure);
(f) the idle server after every page is closed and culled: CPU over 10 s, memory of the
    server and its kernels (/proc);
(g) first launch ever: a fresh server with an empty numba cache, the run-up app opened at
    10 s in a fresh profile: when its controls and its "preparing the simulation" note show,
    and when its figures do (numba compiles the simulation kernels meanwhile).

Rows use an in-run baseline (a static file of the same server) where a time is compared;
the targets are the issue's absolute ones, in words. Everything measured also goes to
test-artifacts/bench_apps.json.

    python tests/benchmarks/bench_apps.py [--quick] [--apps hertz_contact jeffcott_rotor]
    ROTORLAB_BENCH_APPS=hertz_contact,jeffcott_rotor rotorlab bench --quick
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import threading
import time
import traceback
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "browser"))

import harness  # noqa: E402
from _harness import format_table, row  # noqa: E402

ARTIFACT = harness.ARTIFACTS / "bench_apps.json"
GALLERY_TARGET_S = 3.0
OPEN_AT_S = 10.0
AT_START_MEDIAN_S, AT_START_WORST_S = 3.0, 5.0
SETTLED_MEDIAN_S = 2.0
FIRST_VIEW_MB, REPEAT_VIEW_MB = 8.0, 1.5
GALLERY_MAX_RESPONSE_BYTES = 1_000_000
EMPTY_CACHE_APP = "runup_order_tracking.ipynb"
EMPTY_CACHE_CONTROLS_S, EMPTY_CACHE_USABLE_S = 3.0, 15.0
SLIDER_TARGET_S = {
    "hertz_contact.ipynb": 0.100,
    "bearing_kinematics.ipynb": 0.100,
    "load_distribution.ipynb": 0.100,
    "jeffcott_rotor.ipynb": 0.100,
    "gyroscopic_splitting.ipynb": 0.100,
    "support_models.ipynb": 0.250,
    "defect_spectra.ipynb": 0.250,
    "runup_order_tracking.ipynb": 0.250,
}
IDLE_CPU_SHARE = 0.02
IDLE_KERNEL_MB, IDLE_TOTAL_MB = 180.0, 1200.0
# Short culling on the server of the settled visits, so that the idle phase comes soon after
# the last page closes; a page in use keeps its websocket open and is not culled
# (cull_connected=False), and on the settled server a page connects within seconds.
CULL_INTERVAL_S, CULL_IDLE_TIMEOUT_S = 5, 60
RENDER_TIMEOUT_S = 300.0


def selected_apps(apps: list[str] | None = None) -> list[str]:
    """All app notebooks, or those named (with or without .ipynb) in apps or in the
    ROTORLAB_BENCH_APPS environment variable (comma-separated)."""
    every = harness.app_notebooks()
    names = apps or [a for a in os.environ.get("ROTORLAB_BENCH_APPS", "").split(",") if a]
    if not names:
        return every
    wanted = [n if n.endswith(".ipynb") else f"{n}.ipynb" for n in names]
    unknown = sorted(set(wanted) - set(every))
    if unknown:
        raise ValueError(f"no such app notebook(s): {unknown}; have {every}")
    return [nb for nb in every if nb in wanted]


def log(message: str) -> None:
    print(f"bench_apps [{time.strftime('%H:%M:%S')}]: {message}", file=sys.stderr, flush=True)


def mb(n_bytes: float) -> float:
    return n_bytes / 1e6


def breakdown(snapshot: dict) -> str:
    kinds = snapshot["http_by_kind"]
    other = sum(kinds.values()) - kinds["js"] - kinds["css"]
    parts = [f"js {mb(kinds['js']):.1f}", f"css {mb(kinds['css']):.1f}",
             f"ws in {mb(snapshot['ws_in_bytes']):.1f}",
             f"ws out {mb(snapshot['ws_out_bytes']):.2f}", f"other {mb(other):.1f}"]  # fmt: skip
    return ", ".join(parts)


def error_row(what: str, exc: BaseException) -> dict:
    text = f"{what}: {type(exc).__name__}: {exc}"[:300]
    return {"benchmark": text, "rotorlab_s": None, "baseline": None, "baseline_s": None,
            "ratio": None, "target": None, "ok": False}  # fmt: skip


# --------------------------------------------------------------------------- (a) gallery


def first_answer_thread(url: str, started_at: float, out: dict) -> threading.Thread:
    """Polls url every 50 ms; out["first_answer_s"] = seconds from start to its first answer."""

    def poll():
        while "first_answer_s" not in out and time.time() - started_at < RENDER_TIMEOUT_S:
            if harness.http_answers(url, timeout_s=2):
                out["first_answer_s"] = time.time() - started_at
                return
            time.sleep(0.05)

    thread = threading.Thread(target=poll, daemon=True)
    thread.start()
    return thread


def open_gallery_when_up(browser, server, timeout_s: float = RENDER_TIMEOUT_S):
    """Navigate to the gallery until the server takes the connection; wait for its links."""
    context = browser.new_context()
    view = harness.open_view(context, server.gallery_url(), harness.GALLERY,
                             retry_refused_s=timeout_s)  # fmt: skip
    harness.wait_rendered(view, timeout_s, what="linksAt")
    return context, view


def measure_gallery(browser, server) -> dict:
    answers: dict = {}
    first_answer_thread(server.static_url(), server.started_at, answers).join(0)
    context, view = open_gallery_when_up(browser, server)
    try:
        state = view.state
        visible_at = (state["timeOrigin"] + state["linksAt"]) / 1000.0
        view.meter.wait_quiet(2.0, timeout_s=30)
        snap = view.meter.snapshot()
        plotly_urls = [u for u in view.meter.requests if "plotly" in u.lower()]
        big_responses = [r for r in snap["largest_http"]
                         if r["bytes"] > GALLERY_MAX_RESPONSE_BYTES]  # fmt: skip
        big_frames = [f for f in snap["largest_ws_frames"]
                      if f["bytes"] > GALLERY_MAX_RESPONSE_BYTES
                      or f.get("has_plotly_js")]  # fmt: skip
        return {
            "visible_after_start_s": visible_at - server.started_at,
            "visible_after_navigation_s": state["linksAt"] / 1000.0,
            "first_answer_s": answers.get("first_answer_s"),
            "bytes": snap,
            "plotly_urls": plotly_urls,
            "responses_over_1MB": big_responses,
            "frames_over_1MB_or_plotly": big_frames,
            "problems": view.meter.problems(),
        }
    finally:
        view.close()
        context.close()


# --------------------------------------------------------------------------- (b) at 10 s


def open_at_start(browser, notebook: str, index: int) -> dict:
    """A fresh server; at OPEN_AT_S after its start, a fresh profile opens notebook."""
    # culling as `rotorlab serve` by default: a shorter idle timeout culls a page's kernel
    # while the page, on a machine busy starting up, has not connected to it yet
    server = harness.launch_server(harness.ARTIFACTS / f"bench-apps-start-{index}.log",
                                   cull_interval=60, cull_idle_timeout=120,
                                   wait_http=False)  # fmt: skip
    try:
        answers: dict = {}
        answering = first_answer_thread(server.static_url(), server.started_at, answers)
        time.sleep(max(0.0, server.started_at + OPEN_AT_S - time.time()))
        context = browser.new_context()
        clicked_at = time.time()  # a refused connection is retried: the user's wait counts
        view = harness.open_view(context, server.url(notebook), notebook,
                                 retry_refused_s=RENDER_TIMEOUT_S)  # fmt: skip
        never_rendered = {}
        try:
            state = harness.wait_rendered(view, RENDER_TIMEOUT_S)
            render_s = (state["timeOrigin"] + state["renderedAt"]) / 1000 - clicked_at
        except TimeoutError as exc:  # what the page showed, for the report: CI keeps no more
            render_s = None
            never_rendered = {"timeout": str(exc)[:2000],
                              "page_text": harness.page_text(view.page)[:2000],
                              "figures_in_page": harness.count_figures(view.page),
                              "page_errors_text": harness.page_error_texts(view.page)}
            log(f"{notebook} never rendered: {never_rendered}")
        opened_after_s = clicked_at - server.started_at
        record = harness.view_record(view, view.meter.snapshot())
        record["render_from_connected_navigation_s"] = record["render_s"]
        record["connected_after_start_s"] = view.started_at - server.started_at
        answering.join(timeout=1)
        record.update(opened_after_start_s=opened_after_s, render_s=render_s,
                      server_first_answer_s=answers.get("first_answer_s"),
                      problems=view.meter.problems(), **never_rendered)  # fmt: skip
        view.close()
        context.close()
        return record
    finally:
        server.stop()


# --------------------------------------------------------------------------- (g) cold cache


def open_with_empty_numba_cache(browser, notebook: str = EMPTY_CACHE_APP) -> dict:
    """A fresh server whose numba cache is empty (a first launch ever); at OPEN_AT_S after
    its start a fresh profile opens notebook: controls, the "preparing" note, figures."""
    with tempfile.TemporaryDirectory(prefix="rotorlab-numba-") as cache:
        saved = os.environ.get("NUMBA_CACHE_DIR")
        os.environ["NUMBA_CACHE_DIR"] = cache  # launch_server passes it to the server
        try:
            server = harness.launch_server(harness.ARTIFACTS / "bench-apps-cold-cache.log",
                                           cull_interval=60, cull_idle_timeout=120,
                                           wait_http=False)  # fmt: skip
        finally:
            if saved is None:
                os.environ.pop("NUMBA_CACHE_DIR", None)
            else:
                os.environ["NUMBA_CACHE_DIR"] = saved
        try:
            time.sleep(max(0.0, server.started_at + OPEN_AT_S - time.time()))
            context = browser.new_context()
            view = harness.open_view(context, server.url(notebook), notebook,
                                     retry_refused_s=RENDER_TIMEOUT_S)  # fmt: skip
            try:
                controls_s = preparing_s = None
                deadline = time.monotonic() + RENDER_TIMEOUT_S
                while time.monotonic() < deadline and (preparing_s is None or controls_s is None):
                    state = harness.probe_state(view.page) or {}
                    if state.get("controlsAt") is not None and controls_s is None:
                        controls_s = state["controlsAt"] / 1000
                    if (preparing_s is None
                            and view.page.query_selector(".rotorlab-preparing") is not None):
                        preparing_s = view.page.evaluate("performance.now()") / 1000
                    time.sleep(0.05)
                try:
                    state = harness.wait_rendered(view, RENDER_TIMEOUT_S)
                    usable_s = state["renderedAt"] / 1000
                except TimeoutError:
                    usable_s = None
                return {"notebook": notebook, "controls_s": controls_s,
                        "preparing_note_s": preparing_s, "usable_s": usable_s,
                        "problems": view.meter.problems(),
                        "page_errors_text": harness.page_error_texts(view.page)}
            finally:
                view.close()
                context.close()
        finally:
            server.stop()


def cold_cache_rows(record: dict) -> list[dict]:
    name = record["notebook"].removesuffix(".ipynb")
    shown = [t for t in (record["controls_s"], record["preparing_note_s"]) if t is not None]
    shown_s = max(shown) if len(shown) == 2 else None
    usable = record["usable_s"]
    return [
        row(f"empty numba cache: {name} shows controls and 'preparing' note", shown_s,
            "", None, f"rotorlab_s ≤ {EMPTY_CACHE_CONTROLS_S:g} s",
            shown_s is not None and shown_s <= EMPTY_CACHE_CONTROLS_S),
        row(f"empty numba cache: {name} usable (figures drawn)", usable, "", None,
            f"rotorlab_s ≤ {EMPTY_CACHE_USABLE_S:g} s",
            usable is not None and usable <= EMPTY_CACHE_USABLE_S),
    ]


# --------------------------------------------------------------------------- (f) idle


def wait_culled(server, n_pool: int, timeout_s: float) -> float | None:
    """Seconds until no more than the n_pool kernels of the settled server are left (None:
    not within timeout_s)."""
    start = time.monotonic()
    while time.monotonic() - start < timeout_s:
        if memory_kernels(server) <= n_pool:
            return time.monotonic() - start
        time.sleep(1.0)
    return None


def memory_kernels(server) -> int:
    return harness.memory_snapshot(server.process.pid)["n_kernels"]


def measure_idle(server, n_pool: int, cpu_window_s: float) -> dict:
    culled_s = wait_culled(server, n_pool, CULL_IDLE_TIMEOUT_S + 4 * CULL_INTERVAL_S + 60)
    try:
        server.wait_kernels_quiet(60)
    except TimeoutError:
        pass
    cpu = harness.cpu_percent(server.process.pid, cpu_window_s)
    memory = harness.memory_snapshot(server.process.pid)
    return {"culled_after_s": culled_s, "cpu": cpu, "memory": memory}


# --------------------------------------------------------------------------- main


def main(quick: bool = False, apps: list[str] | None = None) -> list[dict]:
    notebooks = selected_apps(apps)
    slider_steps = 5 if quick else 10
    settle_min_s = 30.0 if quick else 90.0
    cpu_window_s = 5.0 if quick else 10.0
    at_start_apps = notebooks[:3] if quick else notebooks
    rows: list[dict] = []
    report: dict = {"machine": harness.machine_info(), "quick": quick, "apps": {}}

    def save():
        harness.write_json(ARTIFACT, report)

    with harness.Browser() as browser:
        # -- (a) gallery, then (c)-(e) on the settled server, then (f) idle
        log("starting the server for gallery, settled views and idle")
        server = harness.launch_server(harness.ARTIFACTS / "bench-apps-server.log",
                                       cull_interval=CULL_INTERVAL_S,
                                       cull_idle_timeout=CULL_IDLE_TIMEOUT_S,
                                       wait_http=False)  # fmt: skip
        try:
            try:
                gallery = report["gallery"] = measure_gallery(browser, server)
                save()
                rows.append(row("gallery visible after `rotorlab serve` start",
                                gallery["visible_after_start_s"],
                                "server's first HTTP answer (static file), same start",
                                gallery["first_answer_s"], f"rotorlab_s ≤ {GALLERY_TARGET_S:g} s",
                                gallery["visible_after_start_s"] <= GALLERY_TARGET_S))  # fmt: skip
                clean = not (gallery["plotly_urls"] or gallery["responses_over_1MB"]
                             or gallery["frames_over_1MB_or_plotly"])  # fmt: skip
                total = mb(gallery["bytes"]["total_bytes"])
                rows.append(row(f"gallery loads no plotting library ({total:.1f} MB; "
                                f"{len(gallery['plotly_urls'])} plotly URLs, "
                                f"{len(gallery['responses_over_1MB'])} responses > 1 MB, "
                                f"{len(gallery['frames_over_1MB_or_plotly'])} plotly/big frames)",
                                gallery["visible_after_navigation_s"], "static file fetch",
                                harness.fetch_time(server.static_url()),
                                "no plotly URL, no response or frame > 1 MB", clean))  # fmt: skip
            except Exception as exc:  # noqa: BLE001 - the other phases still report
                traceback.print_exc()
                rows.append(error_row("gallery", exc))

            log("waiting for the server to settle")
            try:
                server.wait_settled(300 if quick else 600, min_age_s=settle_min_s)
            except TimeoutError as exc:
                rows.append(error_row("settling (pools filled, kernels quiet)", exc))
            report["settled_after_s"] = time.time() - server.started_at
            # the kernels of a settled server with no page open: what culling must return to
            n_idle_kernels = report["idle_kernels"] = memory_kernels(server)
            static_s = harness.fetch_time(server.static_url(), repeat=5)
            report["static_fetch_s"] = static_s
            for notebook in notebooks:
                log(f"settled visit: {notebook}")
                try:
                    record = harness.visit_app(browser, server, notebook,
                                               slider_steps=slider_steps,
                                               timeout_s=RENDER_TIMEOUT_S)  # fmt: skip
                except Exception as exc:  # noqa: BLE001
                    traceback.print_exc()
                    rows.append(error_row(f"{notebook} settled visit", exc))
                    continue
                report["apps"][notebook] = {"settled": record}
                save()
                rows.extend(app_rows(notebook, record, static_s))
            settled = [r["settled"]["first_view"]["render_s"] for r in report["apps"].values()]
            if settled:
                median = statistics.median(settled)
                rows.append(row(f"settled first render, median of {len(settled)} apps "
                                f"(worst {max(settled):.2f} s)", median,
                                "static file fetch", static_s,
                                f"rotorlab_s ≤ {SETTLED_MEDIAN_S:g} s",
                                median <= SETTLED_MEDIAN_S))  # fmt: skip

            log("waiting for culling, then measuring the idle server")
            try:
                idle = report["idle"] = measure_idle(server, n_idle_kernels, cpu_window_s)
                save()
                rows.extend(idle_rows(idle))
            except Exception as exc:  # noqa: BLE001
                traceback.print_exc()
                rows.append(error_row("idle server", exc))
        finally:
            server.stop()

        # -- (b) each app opened 10 s after a fresh start
        at_start = {}
        for index, notebook in enumerate(at_start_apps):
            log(f"fresh start, {notebook} opened at {OPEN_AT_S:g} s")
            try:
                record = at_start[notebook] = open_at_start(browser, notebook, index)
            except Exception as exc:  # noqa: BLE001
                traceback.print_exc()
                rows.append(error_row(f"{notebook} opened 10 s after start", exc))
                continue
            report["apps"].setdefault(notebook, {})["at_start"] = record
            save()
        rows.extend(at_start_rows(at_start))

        # -- (g) first launch ever
        log(f"fresh start with an empty numba cache, {EMPTY_CACHE_APP} opened at {OPEN_AT_S:g} s")
        try:
            cold = report["empty_numba_cache"] = open_with_empty_numba_cache(browser)
            save()
            rows.extend(cold_cache_rows(cold))
        except Exception as exc:  # noqa: BLE001
            traceback.print_exc()
            rows.append(error_row("empty numba cache", exc))
    report["rows"] = rows
    save()
    return rows


def app_rows(notebook: str, record: dict, static_s: float) -> list[dict]:
    name = notebook.removesuffix(".ipynb")
    first, repeat, slider = record["first_view"], record["repeat_view"], record["slider"]
    first_mb, repeat_mb = mb(first["bytes"]["total_bytes"]), mb(repeat["bytes"]["total_bytes"])
    rows = [
        row(f"{name} first view {first_mb:.1f} MB ({breakdown(first['bytes'])})",
            first["render_s"], "static file fetch", static_s,
            f"bytes ≤ {FIRST_VIEW_MB:g} MB (rotorlab_s: its render)", first_mb <= FIRST_VIEW_MB),
        row(f"{name} repeat view {repeat_mb:.1f} MB ({breakdown(repeat['bytes'])})",
            repeat["render_s"], "static file fetch", static_s,
            f"bytes ≤ {REPEAT_VIEW_MB:g} MB (rotorlab_s: its render)",
            repeat_mb <= REPEAT_VIEW_MB),
    ]  # fmt: skip
    target = SLIDER_TARGET_S.get(notebook, 0.250)
    if slider.get("latency_median_s") is None:
        rows.append(error_row(f"{name} slider", RuntimeError(slider.get("error"))))
    else:
        rows.append(row(f"{name} slider '{slider['slider']}' → redrawn figure, median of "
                        f"{slider['steps']} (max {slider['latency_max_s'] * 1e3:.0f} ms)",
                        slider["latency_median_s"], "static file fetch", static_s,
                        f"rotorlab_s ≤ {target * 1e3:.0f} ms",
                        slider["latency_median_s"] <= target))  # fmt: skip
    return rows


def idle_rows(idle: dict) -> list[dict]:
    cpu, memory = idle["cpu"], idle["memory"]
    kernel_max = max(memory["kernel_rss_mb"], default=0.0)
    memory_ok = memory["total_rss_mb"] <= IDLE_TOTAL_MB and kernel_max <= IDLE_KERNEL_MB
    culled = idle["culled_after_s"]
    return [
        row(f"idle server + {memory['n_kernels']} kernels: CPU s over the window "
            f"({cpu['percent_of_core']:.1f} % of a core)", cpu["cpu_s"],
            "wall time of the window", cpu["window_s"],
            f"ratio ≤ {IDLE_CPU_SHARE:g} (share of a core)",
            cpu["cpu_s"] / cpu["window_s"] <= IDLE_CPU_SHARE),
        row(f"idle memory: {memory['total_rss_mb']:.0f} MB RSS in all "
            f"(PSS {memory['total_pss_mb']:.0f}; server {memory['server_rss_mb']:.0f}; "
            f"{memory['n_kernels']} kernels, largest {kernel_max:.0f} MB); "
            "rotorlab_s: time to cull the pages' kernels",
            culled if culled is not None else float("nan"),
            "cull idle timeout + interval", CULL_IDLE_TIMEOUT_S + CULL_INTERVAL_S,
            f"≤ {IDLE_TOTAL_MB:g} MB total, ≤ {IDLE_KERNEL_MB:g} MB per kernel, all culled",
            memory_ok and culled is not None),
    ]  # fmt: skip


def at_start_rows(at_start: dict) -> list[dict]:
    if not at_start:
        return []
    renders = {nb: r["render_s"] for nb, r in at_start.items()}
    never = [nb for nb, s in renders.items() if s is None]
    times = [RENDER_TIMEOUT_S if s is None else s for s in renders.values()]
    statics = [r["server_first_answer_s"] for r in at_start.values()
               if r["server_first_answer_s"] is not None]  # fmt: skip
    static_s = statistics.median(statics) if statics else None
    worst_nb = max(renders, key=lambda nb: RENDER_TIMEOUT_S if renders[nb] is None else renders[nb])
    suffix = f"; never rendered: {never}" if never else ""
    median, worst = statistics.median(times), max(times)
    return [
        row(f"app opened {OPEN_AT_S:g} s after start, first render, median of {len(times)}"
            f"{suffix}", median, "server's first HTTP answer after start (median)", static_s,
            f"rotorlab_s ≤ {AT_START_MEDIAN_S:g} s", median <= AT_START_MEDIAN_S and not never),
        row(f"app opened {OPEN_AT_S:g} s after start, first render, worst "
            f"({worst_nb.removesuffix('.ipynb')})", worst,
            "server's first HTTP answer after start (median)", static_s,
            f"rotorlab_s ≤ {AT_START_WORST_S:g} s", worst <= AT_START_WORST_S and not never),
    ]  # fmt: skip


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="fewer steps, shorter waits")
    parser.add_argument("--apps", nargs="+", metavar="NAME", help="only these app notebooks")
    args = parser.parse_args()
    print(format_table(main(quick=args.quick, apps=args.apps)))
