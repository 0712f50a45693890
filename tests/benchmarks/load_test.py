"""Classroom load (issue 10): what ONE server machine serves when N students, each on a
computer of their own, open an app at the same moment and move a slider.

A simulated student speaks the browser's protocol to the server, from this process (asyncio,
one task per student). Student i opens app i mod 8 (all eight apps in turn); all N start at
the same moment (a start barrier) and each, in order:

1. GETs ``voila/render/<app>`` with gzip accepted (Voilà executes the notebook in a kernel
   and streams the HTML) and reads the page's kernel id from its config JSON (``kernelId``);
2. fetches the page's static files as a fresh browser does: cold cache, gzip, at most 6
   requests at a time (Chromium's limit per host on HTTP/1.1), in the order Chromium asked
   for them. The list is recorded once per invocation, before the first class, from one real
   visit per app in headless Chromium (``performance.getEntriesByType('resource')``, the
   kernel's own ``/api/kernels/...`` URLs left out) on a server of its own, so that no
   recording kernel is left on the servers measured;
3. opens the kernel's websocket with Jupyter's v1 websocket protocol, as the browser's
   front end does (see V1_PROTOCOL for why not the legacy JSON one), sends
   ``kernel_info_request`` and waits for the reply, then asks for the widgets as ipywidgets
   8's front end does (``comm_open`` on ``jupyter.widget.control``, ``request_states``) and
   waits for ``update_states``, and for a figure in the page: a plotly figure widget
   reachable from the page's own widget views (those in its HTML) through the models'
   references. Most apps have that in their states; an app that simulates after its page is
   up (defect spectra, run-up) creates its figures and puts them in their box when its first
   run is over; a page whose HTML has no widget view fails at once (a browser shows no app).
   That moment is the student's **rendered** time, from the common start; the times to the
   first HTML byte, the whole HTML, the static files, the kernel_info reply and the widget
   states are kept too;
4. once every student rendered (or the load phase ended), all at once: one step of the
   slider that drives a figure (the one the browser tests found, test-artifacts/
   browser_apps.json, else the first slider), sent as the slider's front end sends it; the
   **slider latency** is until the first figure update (a ``comm_msg`` whose state has a
   ``_py2js_`` key: plotly's FigureWidget protocol) arrives;
5. closes its websocket (the browser leaving the page).

What a simulated student does NOT do: run the page's JavaScript. No parsing, layout, widget
views, plotly drawing: what a browser computes, it computes on the student's own computer,
and 25 Chromium pages on this 2-core machine measure Chromium, not the server. It sends no
cookie, opens a connection per request where a browser keeps six open (cheap on 127.0.0.1),
and asks for the static files once the HTML is complete, where a browser starts on those of
the page's head earlier. So one **canary**, a real headless Chromium page (--canary-app,
default jeffcott_rotor), opens its app at the same moment as the class (one page more for
the server) and steps its slider together with them: its render time (harness.py's
definition: controls shown and every figure drawn, measured in the page from its
navigation) and its slider latency (keydown to the first frame with a redrawn figure) are
one true student's under the class's load.

For each N: a fresh `rotorlab serve` (short culling) is started and left to settle, its
idle memory is taken, then the class and the canary. Reported (two tables on stdout, all
details in test-artifacts/load_test.json): the time until every student rendered and the
median; the canary's render time and slider latency; the class's slider latency, median and
max; peak memory of the server and its kernels (/proc, every 0.5 s); CPU during the load
phase of the server process, its kernels, this load generator, the canary's Chromium, and
the machine's busy share (other work on the machine included); errors; and, once every
websocket is closed, whether every kernel is culled and memory returns within 10 % of idle
(with the pages whose kernels are left). Errors, each of which fails the run: HTTP errors,
websocket errors, students not rendered before the deadline, kernel ``error`` messages,
error replies and tracebacks on stderr, Voilà's error texts in a page, the canary's page
errors, console errors and failed requests, requests that left 127.0.0.1, failing lines in
the server log. Target for N = 25: every page (the students' and the canary's) rendered
within 30 s, with no error.

Bounded: N <= 60; each run's load phase stops after --timeout s (default 300) whatever its
state, the slider steps have 60 s of their own, then culling is awaited at most cull
timeout + 70 s; server start-up and settling have their own bound (--settle-timeout, 240 s),
and a watchdog kills the server and this process if a run takes 2 minutes longer than all
that. The recording visits have 180 s each. Only 127.0.0.1 is addressed.

    python tests/benchmarks/load_test.py --students 10 25 50
    rotorlab bench --load 10 25
Writes test-artifacts/load_test.json; exit status 1 when a student failed or errors were seen.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import math
import os
import re
import signal
import statistics
import struct
import sys
import threading
import time
import uuid
import zlib
from pathlib import Path
from urllib.parse import urlsplit

from tornado.httpclient import AsyncHTTPClient, HTTPRequest
from tornado.websocket import websocket_connect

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
MEMORY_SAMPLE_S = 0.5
SLIDER_TIMEOUT_S = 60.0
BROWSER_CONNECTIONS = 6  # Chromium's parallel connections per host over HTTP/1.1
CANARY_APP = "jeffcott_rotor.ipynb"
RECORD_TIMEOUT_S = 180.0  # one recording visit (a simulation app draws after its run)
WS_MAX_MESSAGE_BYTES = 512 * 2**20  # tornado's default, 10 MiB, would cut big widget states
GZIP = {"Accept-Encoding": "gzip"}

KERNEL_ID = re.compile(r'"kernelId":\s*"([0-9a-fA-F-]{36})"')
KERNEL_IN_URL = re.compile(r"/api/kernels/([0-9a-fA-F-]{36})")
# the widget views a page shows (its outputs' application/vnd.jupyter.widget-view+json)
PAGE_VIEW = re.compile(r'widget-view\+json":\s*\{"model_id":\s*"(\w+)"')
NO_WIDGET_VIEW = ("the page's HTML has no widget view: the notebook's output is missing "
                  "(see 'Timeout waiting for IOPub output' in the server log)")  # fmt: skip
SLIDER_MODELS = ("FloatSliderModel", "IntSliderModel", "FloatLogSliderModel",
                 "SelectionSliderModel")  # fmt: skip
# ipywidgets 8's protocol versions (ipywidgets/_version.py); a major mismatch is refused
WIDGET_PROTOCOL_VERSION, CONTROL_PROTOCOL_VERSION = "2.1.0", "1.0.0"
JUPYTER_PROTOCOL_VERSION = "5.3"
# The browser's protocol (@jupyterlab/services). Not the legacy JSON one: Voilà 0.5.13's
# websocket handler reads every binary frame it sends as v1 (to drop execute_input), so a
# legacy frame with buffers (widget states with figure data) has it build a list of some
# 1e17 offsets: the server hangs at 100 % CPU, its memory growing until it is killed.
V1_PROTOCOL = "v1.kernel.websocket.jupyter.org"
# Resource entries of a page, in the order the browser started them
RESOURCES_JS = """() => performance.getEntriesByType('resource')
  .sort((a, b) => a.startTime - b.startTime).map(e => e.name)"""


def log(message: str) -> None:
    print(f"load_test [{time.strftime('%H:%M:%S')}]: {message}", file=sys.stderr, flush=True)


def since(start: float) -> float:
    return time.monotonic() - start


# --------------------------------------------------------------------------- messages


def jupyter_message(channel: str, msg_type: str, content: dict, session: str,
                    metadata: dict | None = None) -> dict:  # fmt: skip
    """A message as a Jupyter front end builds it (msg_id in the header)."""
    header = {"msg_id": uuid.uuid4().hex, "msg_type": msg_type, "session": session,
              "username": "load-test", "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
              "version": JUPYTER_PROTOCOL_VERSION}  # fmt: skip
    return {"channel": channel, "header": header, "parent_header": {},
            "metadata": metadata or {}, "content": content, "buffers": []}  # fmt: skip


# Jupyter's v1 websocket protocol (jupyter_server's serialize_msg_to_ws_v1 and
# deserialize_msg_from_ws_v1), both ways binary: a little-endian uint64 count of offsets, the
# offsets (uint64, from the frame's start, the last one its end), then the channel name, the
# header, parent header, metadata and content as JSON, and the buffers.
PARTS = ("header", "parent_header", "metadata", "content")


def encode_frame(message: dict) -> bytes:
    chunks = [
        message["channel"].encode(),
        *(json.dumps(message[part]).encode() for part in PARTS),
        *message["buffers"],
    ]
    offsets = [8 * (len(chunks) + 2)]
    for chunk in chunks:
        offsets.append(offsets[-1] + len(chunk))
    words = [len(offsets), *offsets]
    return b"".join([struct.pack(f"<{len(words)}Q", *words), *chunks])


def decode_frame(frame: bytes) -> dict:
    (count,) = struct.unpack_from("<Q", frame, 0)
    offsets = struct.unpack_from(f"<{count}Q", frame, 8)
    chunks = [frame[a:b] for a, b in zip(offsets[:-1], offsets[1:], strict=True)]
    message = {"channel": chunks[0].decode(), "buffers": chunks[1 + len(PARTS) :]}
    for part, chunk in zip(PARTS, chunks[1:], strict=False):
        message[part] = json.loads(chunk)
    return message


def comm_data(message: dict) -> dict:
    content = message.get("content") or {}
    data = content.get("data") if isinstance(content, dict) else None
    return data if isinstance(data, dict) else {}


def is_figure_state(state: dict) -> bool:
    """plotly's FigureWidget syncs its outgoing messages as `_py2js_*` traits."""
    return any(key.startswith("_py2js_") for key in state)


def widget_states(message: dict) -> list[tuple[str, dict]]:
    """(model id, state) of every widget a kernel message creates, updates or lists."""
    msg_type = message.get("header", {}).get("msg_type")
    data = comm_data(message)
    if msg_type == "comm_open" or (msg_type == "comm_msg" and data.get("method") == "update"):
        return [(message["content"].get("comm_id"), data.get("state") or {})]
    if msg_type == "comm_msg" and data.get("method") == "update_states":
        return [(model_id, s.get("state") or {}) for model_id, s in data["states"].items()]
    return []


def referenced_models(value) -> set[str]:
    """The models a widget state refers to: "IPY_MODEL_<id>" values (a box's children, a
    layout) and the widget views in an Output widget's outputs ("model_id")."""
    if isinstance(value, str):
        return {value.removeprefix("IPY_MODEL_")} if value.startswith("IPY_MODEL_") else set()
    if isinstance(value, dict):
        found = {value["model_id"]} if isinstance(value.get("model_id"), str) else set()
        return found.union(*(referenced_models(v) for v in value.values()))
    if isinstance(value, list):
        return set().union(*(referenced_models(v) for v in value))
    return set()


class FigureShown:
    """A predicate over a kernel's messages: true at the first after which a figure widget
    is part of what the page shows (reachable from the page's own widget views through the
    models' references), when a browser has a figure to draw.

    The widget states hold the figures of an app that draws them while its notebook runs;
    an app that simulates first (in a thread, after the page is up) creates its figures
    later and then puts them in its figure box, once its run is over (a slider step sent
    during that run is dropped by the app).
    """

    def __init__(self, page_views: list[str]):
        self.page_views = page_views
        self.figures: set[str] = set()
        self.references: dict[str, dict[str, set[str]]] = {}  # model -> trait -> models

    def __call__(self, message: dict) -> bool:
        for model_id, state in widget_states(message):
            if is_figure_state(state):  # its data holds no reference, and is big
                self.figures.add(model_id)
            else:  # an update carries only the traits that changed
                traits = self.references.setdefault(model_id, {})
                traits.update({key: referenced_models(v) for key, v in state.items()})
        return self._figure_reachable()

    def _figure_reachable(self) -> bool:
        seen, todo = set(), list(self.page_views)
        while todo:
            model_id = todo.pop()
            if model_id in self.figures:
                return True
            if model_id not in seen:
                seen.add(model_id)
                for targets in self.references.get(model_id, {}).values():
                    todo.extend(targets)
        return False


def is_figure_update(message: dict) -> bool:
    """A figure redrawn by the kernel: an update carrying a plotly restyle/relayout/..."""
    data = comm_data(message)
    state = data.get("state") or {}
    if message.get("header", {}).get("msg_type") != "comm_msg" or data.get("method") != "update":
        return False
    return any(key.startswith("_py2js_") and value is not None for key, value in state.items())


def kernel_error(message: dict) -> str | None:
    """The error a kernel message reports: an `error` message, an error reply, or a
    traceback written to stderr (an app's callback that failed: _base.App._guarded)."""
    msg_type = message.get("header", {}).get("msg_type", "?")
    content = message.get("content") or {}
    if msg_type == "error" or content.get("status") == "error":
        return f"{msg_type}: {content.get('ename')}: {str(content.get('evalue'))[:200]}"
    if msg_type == "stream" and content.get("name") == "stderr":
        text = content.get("text", "")
        if "Traceback" in text:
            return f"stderr: {' '.join(text.split())[-300:]}"
    return None


class KernelChannel:
    """One student's websocket to its kernel: sends Jupyter messages and reads every frame
    in the background; `first(predicate)` is a future of the first matching message."""

    def __init__(self, ws, session: str):
        self.ws, self.session = ws, session
        self.errors: list[str] = []
        self.bytes_in = self.frames_in = 0
        self._closing = False
        self._waiters: list[tuple[object, asyncio.Future]] = []
        self._reader = asyncio.ensure_future(self._read())

    def send(self, channel: str, msg_type: str, content: dict, metadata=None) -> str:
        message = jupyter_message(channel, msg_type, content, self.session, metadata)
        self.ws.write_message(encode_frame(message), binary=True)
        return message["header"]["msg_id"]

    def first(self, predicate) -> asyncio.Future:
        future = asyncio.get_running_loop().create_future()
        self._waiters.append((predicate, future))
        return future

    async def request(self, channel: str, msg_type: str, content: dict) -> dict:
        """Send a request and wait for its reply (the message whose parent is the request)."""
        msg_id = uuid.uuid4().hex
        reply = self.first(lambda m: m.get("parent_header", {}).get("msg_id") == msg_id
                           and m.get("channel") == channel)  # fmt: skip
        message = jupyter_message(channel, msg_type, content, self.session)
        message["header"]["msg_id"] = msg_id
        self.ws.write_message(encode_frame(message), binary=True)
        return await reply

    def close(self) -> None:
        self._closing = True
        self.ws.close()

    async def _read(self) -> None:
        while True:
            frame = await self.ws.read_message()
            if frame is None:
                break
            self.frames_in += 1
            self.bytes_in += len(frame)
            try:
                message = decode_frame(frame)
            except (ValueError, struct.error, UnicodeDecodeError) as exc:
                self.errors.append(f"a frame not in the v1 protocol: {exc}")
                continue
            self._dispatch(message)
        if not self._closing:
            self.errors.append(f"websocket closed by the server (code {self.ws.close_code})")
        for _, future in self._waiters:
            if not future.done():
                future.set_exception(ConnectionError("websocket closed"))

    def _dispatch(self, message: dict) -> None:
        error = kernel_error(message)
        if error:
            self.errors.append(error)
        for predicate, future in self._waiters:
            if not future.done() and predicate(message):
                future.set_result(message)
        self._waiters = [(p, f) for p, f in self._waiters if not f.done()]


# --------------------------------------------------------------------------- sliders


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


def plain_text(html_text: str | None) -> str:
    return " ".join(re.sub(r"<[^>]+>", "", html_text or "").split())


def choose_slider(states: dict, label: str | None) -> tuple[str, str, dict] | None:
    """(model id, model name, state) of the slider labelled `label`, else the first one."""
    sliders = [
        (model_id, s["model_name"], s["state"])
        for model_id, s in states.items()
        if s.get("model_name") in SLIDER_MODELS and not s["state"].get("disabled")
    ]
    wanted = plain_text(label)
    named = [s for s in sliders if plain_text(s[2].get("description")) == wanted]
    return (named or sliders or [None])[0]


def one_step(model_name: str, state: dict) -> dict:
    """The state change of one arrow key: one step up, or down when at the top."""
    if model_name == "SelectionSliderModel":
        index, count = state["index"], len(state["_options_labels"])
        return {"index": index + 1 if index + 1 < count else index - 1}
    low, high, value = state["min"], state["max"], state["value"]
    step = state.get("step") or (high - low) / 100
    if model_name == "FloatLogSliderModel":  # min, max and step are exponents of base
        exponent = math.log(value, state["base"])
        up = exponent + step
        value = state["base"] ** (up if up <= high + 1e-12 else exponent - step)
    else:
        up = value + step
        value = up if up <= high + 1e-12 * max(1.0, abs(high)) else value - step
    if model_name == "IntSliderModel":
        return {"value": int(value)}
    return {"value": float(f"{value:.12g}")}  # as a slider shows it: 9.97, not 9.970000000000002


# --------------------------------------------------------------------------- a student


class Student:
    """One simulated student: what it did, when (s since the common start), what failed.

    (A plain class: `rotorlab bench --load` imports this file without registering it as a
    module, which @dataclass needs for these annotations.)
    """

    def __init__(self, index: int, notebook: str):
        self.index, self.notebook = index, notebook
        self.phase = "waiting for the start"
        self.times: dict[str, float] = {}
        self.html_bytes = self.asset_bytes = self.assets = 0
        self.kernel_id: str | None = None
        self.page_views: list[str] = []
        self.states: dict = {}
        self.slider: dict = {}
        self.errors: list[str] = []
        self.channel: KernelChannel | None = None

    @property
    def rendered_s(self) -> float | None:
        return self.times.get("rendered")

    def record(self) -> dict:
        return {"student": self.index, "notebook": self.notebook, "kernel_id": self.kernel_id,
                "times_s": {k: round(v, 3) for k, v in self.times.items()},
                "page_views": self.page_views,
                "html_bytes": self.html_bytes, "static_files": self.assets,
                "static_bytes": self.asset_bytes,
                "ws_bytes_in": self.channel.bytes_in if self.channel else 0,
                "slider": self.slider, "errors": self.all_errors()}  # fmt: skip

    def all_errors(self) -> list[str]:
        return self.errors + (self.channel.errors if self.channel else [])


class Classroom:
    """N protocol students against one server, in an asyncio loop of their own thread."""

    def __init__(self, server, notebooks: list[str], n_students: int,
                 assets: dict[str, list[str]], preferred: dict[str, str]):  # fmt: skip
        self.server, self.assets, self.preferred = server, assets, preferred
        self.students = [Student(i, notebooks[i % len(notebooks)]) for i in range(n_students)]
        self.failure: str | None = None

    async def run(self, start: float, deadline: float, step_barrier: threading.Barrier):
        """All students start at `start`, render (until `deadline` at the latest), meet the
        canary at `step_barrier`, step their sliders together, and leave."""
        client = AsyncHTTPClient(
            force_instance=True, max_clients=len(self.students) * BROWSER_CONNECTIONS + 1
        )
        go = asyncio.Event()
        visits = [asyncio.ensure_future(self._bounded_visit(s, client, go, start, deadline))
                  for s in self.students]  # fmt: skip
        try:
            await asyncio.sleep(max(0.0, start - time.monotonic()))
            go.set()
            await asyncio.gather(*visits)
            client.close()
            await rendezvous(step_barrier, deadline)
            ready = [s for s in self.students if s.rendered_s is not None]
            await asyncio.gather(*(self._step_slider(s) for s in ready))
        finally:
            for student in self.students:
                if student.channel is not None:
                    student.channel.close()
            await asyncio.sleep(0.5)  # let the close frames go out before the loop ends

    def run_in_thread(self, start: float, deadline: float,
                      step_barrier: threading.Barrier) -> threading.Thread:  # fmt: skip
        def target():
            try:
                asyncio.run(self.run(start, deadline, step_barrier))
            except Exception as exc:  # noqa: BLE001 - reported, and the run fails
                self.failure = f"{type(exc).__name__}: {exc}"
                step_barrier.abort()

        thread = threading.Thread(target=target, name="classroom", daemon=True)
        thread.start()
        return thread

    async def _bounded_visit(self, student: Student, client, go: asyncio.Event, start: float,
                             deadline: float) -> None:  # fmt: skip
        await go.wait()
        try:
            await asyncio.wait_for(self._visit(student, client, start, deadline),
                                   max(0.1, deadline - time.monotonic()))  # fmt: skip
        except TimeoutError:
            student.errors.append(f"not rendered within the load phase, {student.phase}")
        except Exception as exc:  # noqa: BLE001 - one student's failure, recorded
            student.errors.append(f"{student.phase}: {type(exc).__name__}: {exc}"[:300])

    async def _visit(self, student: Student, client, start: float, deadline: float) -> None:
        html = await self._get_page(student, client, start, deadline)
        student.kernel_id = page_kernel_id(student, html)
        student.page_views = PAGE_VIEW.findall(html)
        if html and not student.page_views:  # a browser would show a page without the app
            student.errors.append(NO_WIDGET_VIEW)
        if student.kernel_id is None or not student.page_views:
            return
        await self._get_static_files(student, client, start, deadline)
        await self._connect(student, start, deadline)
        await self._load_widgets(student, start)

    async def _get_page(self, student: Student, client, start: float, deadline: float) -> str:
        student.phase = "loading the page's HTML"
        chunks: list[bytes] = []

        def on_chunk(chunk: bytes) -> None:
            student.times.setdefault("first_byte", since(start))
            chunks.append(chunk)

        request = HTTPRequest(self.server.url(student.notebook), headers=GZIP,
                              decompress_response=False, streaming_callback=on_chunk,
                              **timeouts(deadline))  # fmt: skip
        response = await client.fetch(request, raise_error=False)
        student.times["html"] = since(start)
        body = b"".join(chunks)
        student.html_bytes = len(body)
        if response.code != 200:
            student.errors.append(f"HTTP {response.code} {request.url}: {response.error}")
            return ""
        return gunzip(body).decode("utf-8", "replace")

    async def _get_static_files(self, student: Student, client, start: float,
                                deadline: float) -> None:  # fmt: skip
        student.phase = "loading the static files"
        connections = asyncio.Semaphore(BROWSER_CONNECTIONS)
        paths = self.assets.get(student.notebook, [])
        await asyncio.gather(*(self._get_static_file(student, client, self.server.base_url
                                                     + path.lstrip("/"), connections, deadline)
                               for path in paths))  # fmt: skip
        student.times["static_files"] = since(start)

    async def _get_static_file(self, student: Student, client, url: str,
                               connections: asyncio.Semaphore,
                               deadline: float) -> None:  # fmt: skip
        received = [0]

        def on_chunk(chunk: bytes) -> None:
            received[0] += len(chunk)

        async with connections:
            request = HTTPRequest(url, headers=GZIP, decompress_response=False,
                                  streaming_callback=on_chunk, **timeouts(deadline))  # fmt: skip
            response = await client.fetch(request, raise_error=False)
        student.asset_bytes += received[0]
        student.assets += 1
        if response.code != 200:
            student.errors.append(f"HTTP {response.code} {url}: {response.error}")

    async def _connect(self, student: Student, start: float, deadline: float) -> None:
        student.phase = "connecting to the kernel"
        session = str(uuid.uuid4())
        url = (
            f"ws://127.0.0.1:{self.server.port}/api/kernels/{student.kernel_id}/channels"
            f"?session_id={session}"
        )
        ws = await websocket_connect(HTTPRequest(url, **timeouts(deadline)),
                                     max_message_size=WS_MAX_MESSAGE_BYTES,
                                     subprotocols=[V1_PROTOCOL])  # fmt: skip
        if ws.selected_subprotocol != V1_PROTOCOL:
            raise ConnectionError(f"the server chose {ws.selected_subprotocol!r}, not v1")
        student.channel = KernelChannel(ws, session)
        student.times["websocket"] = since(start)
        student.phase = "waiting for kernel_info_reply"
        await student.channel.request("shell", "kernel_info_request", {})
        student.times["kernel_info"] = since(start)

    async def _load_widgets(self, student: Student, start: float) -> None:
        """What ipywidgets 8's widget manager does on connecting: open the control comm,
        ask for every widget's state; then wait for a figure among them (or created soon)."""
        channel = student.channel
        control = uuid.uuid4().hex
        figure = channel.first(FigureShown(student.page_views))  # may come with the states
        states = channel.first(lambda m: m.get("header", {}).get("msg_type") == "comm_msg"
                               and comm_data(m).get("method") == "update_states"
                               and m["content"].get("comm_id") == control)  # fmt: skip
        student.phase = "waiting for the widget states"
        channel.send("shell", "comm_open",
                     {"comm_id": control, "target_name": "jupyter.widget.control", "data": {}},
                     {"version": CONTROL_PROTOCOL_VERSION})  # fmt: skip
        channel.send("shell", "comm_msg",
                     {"comm_id": control, "data": {"method": "request_states"}},
                     {"version": CONTROL_PROTOCOL_VERSION})  # fmt: skip
        student.states = comm_data(await states)["states"]
        student.times["widget_states"] = since(start)
        student.phase = "waiting for a figure in the page (the app's first run)"
        await figure
        student.times["rendered"] = since(start)
        student.phase = "rendered"

    async def _step_slider(self, student: Student) -> None:
        chosen = choose_slider(student.states, self.preferred.get(student.notebook))
        if chosen is None:
            student.slider = {"error": "no slider among the widget states"}
            return
        model_id, model_name, state = chosen
        change = one_step(model_name, state)
        student.slider = {"slider": plain_text(state.get("description")), "change": change}
        redrawn = student.channel.first(is_figure_update)
        sent_at = time.monotonic()
        try:
            student.channel.send("shell", "comm_msg",
                                 {"comm_id": model_id,
                                  "data": {"method": "update", "state": change,
                                           "buffer_paths": []}},
                                 {"version": WIDGET_PROTOCOL_VERSION})  # fmt: skip
            await asyncio.wait_for(redrawn, SLIDER_TIMEOUT_S)
            student.slider["latency_s"] = round(since(sent_at), 4)
        except TimeoutError:
            student.slider["error"] = f"no figure update within {SLIDER_TIMEOUT_S:g} s"
        except Exception as exc:  # noqa: BLE001 - its websocket is gone: recorded
            student.slider["error"] = f"{type(exc).__name__}: {exc}"


def timeouts(deadline: float) -> dict:
    remaining = max(0.1, deadline - time.monotonic())
    return {"connect_timeout": remaining, "request_timeout": remaining}


def gunzip(body: bytes) -> bytes:
    return zlib.decompress(body, wbits=31) if body[:2] == b"\x1f\x8b" else body


def page_kernel_id(student: Student, html: str) -> str | None:
    """The kernel id in the page's config JSON; Voilà's error texts in the page are errors."""
    for text in harness.PAGE_ERROR_TEXTS:
        if text in html:
            student.errors.append(f"page shows: {text}")
    match = KERNEL_ID.search(html)
    if match is None and html:
        student.errors.append("no kernelId in the page")
    return match.group(1) if match else None


async def rendezvous(barrier: threading.Barrier, deadline: float) -> None:
    """Wait for the canary at the barrier without blocking the loop (the websockets)."""
    timeout = max(1.0, deadline - time.monotonic()) + 30.0
    try:
        await asyncio.get_running_loop().run_in_executor(None, barrier.wait, timeout)
    except threading.BrokenBarrierError:
        pass  # the canary failed or is late: step without it


# --------------------------------------------------------------------------- the canary


class Canary:
    """One real page in headless Chromium, opened with the class, stepping with it."""

    def __init__(self, browser, server, notebook: str, slider_label: str | None):
        self.server, self.notebook, self.slider_label = server, notebook, slider_label
        self.context = browser.new_context()  # a fresh profile: cold cache
        self.view = self.document = None
        self.result: dict = {"notebook": notebook, "errors": []}

    def open_and_render(self, start: float, deadline: float) -> None:
        """Navigate at `start` (the tab and its meter made before, so as not to be late),
        wait until rendered; the render time is the page's, from its navigation."""
        page = self.context.new_page()
        meter = harness.PageMeter(page)
        page.on("response", self._on_response)
        time.sleep(max(0.0, start - time.monotonic()))
        self.view = harness.View(self.notebook, page, meter, time.time())
        page.evaluate("url => { window.location.href = url; }", self.server.url(self.notebook))
        self._wait_rendered(deadline)

    def _on_response(self, response) -> None:
        if response.request.resource_type == "document" and self.document is None:
            self.document = response  # its body is read later: not in an event handler

    def _wait_rendered(self, deadline: float) -> None:
        """harness.wait_rendered in slices of 2 s; in between, a page whose HTML came without
        a widget view fails at once (it would never render; Voilà's script removes the
        outputs from the DOM once read, so the HTML is what tells)."""
        while True:
            try:
                harness.wait_rendered(self.view, min(2.0, max(0.1, deadline - time.monotonic())))
                self.result["render_s"] = self.view.render_s
                return
            except TimeoutError as exc:
                if time.monotonic() >= deadline:
                    self.result["errors"].append(f"canary not rendered: {str(exc)[:300]}")
                    return
            if self._html_lacks_widget_view():
                self.result["errors"].append(f"canary: {NO_WIDGET_VIEW}")
                return

    def _html_lacks_widget_view(self) -> bool:
        if self.document is None or not self.view.state.get("domContentLoaded"):
            return False  # the HTML is not complete yet
        try:
            return "widget-view+json" not in self.document.text()
        except Exception:  # noqa: BLE001 - the body is gone from the browser: no verdict
            return False

    def step_slider(self) -> None:
        if self.result.get("render_s") is None:
            return
        handles = harness.slider_handles(self.view.page)
        if not handles:
            self.result["errors"].append("canary: no visible slider")
            return
        label, handle = next(((lb, h) for lb, h in handles if lb == self.slider_label),
                             handles[0])  # fmt: skip
        step = harness.step_slider(self.view.page, handle, timeout_ms=SLIDER_TIMEOUT_S * 1000)
        self.result["slider"] = label
        if step is None:
            self.result["errors"].append(f"canary slider {label!r}: no figure redrawn")
        else:
            self.result["slider_latency_s"] = step.first_s
            self.result["slider_all_redrawn_s"] = step.last_s

    def close(self) -> None:
        if self.view is not None:
            self.collect_problems()
        self.context.close()

    def collect_problems(self) -> None:
        problems = self.view.meter.problems()
        problems.pop("websocket_closed")
        self.result["problems"] = problems
        for kind, items in problems.items():
            self.result["errors"].extend(f"canary {kind}: {str(i)[:200]}" for i in items)
        if self.view.state.get("errorText"):
            self.result["errors"].append(f"canary page shows: {self.view.state['errorText']}")
        self.result["bytes"] = self.view.meter.snapshot()["total_bytes"]
        kernel_urls = [u for u in self.view.meter.requests if "/api/kernels/" in u]
        if kernel_urls:
            self.result["kernel_id"] = KERNEL_IN_URL.search(kernel_urls[0]).group(1)


# --------------------------------------------------------------------------- static files


def record_static_files(browser, notebooks: list[str], settle_timeout_s: float) -> dict:
    """notebook -> the static files (paths from the server root, in request order) one
    fresh Chromium page of the app fetched, on a `rotorlab serve` of its own."""
    log(f"recording the static files of {len(notebooks)} app(s) in Chromium")
    server = harness.launch_server(harness.ARTIFACTS / "load-test-record-server.log",
                                   timeout_s=settle_timeout_s)  # fmt: skip
    try:
        server.wait_settled(settle_timeout_s)
        return {nb: record_page_files(browser, server, nb) for nb in notebooks}
    finally:
        server.stop()


def record_page_files(browser, server, notebook: str) -> list[str]:
    context = browser.new_context()
    try:
        view = harness.open_view(context, server.url(notebook), notebook)
        harness.wait_rendered(view, RECORD_TIMEOUT_S)
        view.meter.wait_quiet(2.0, timeout_s=30)  # chunks imported after the render, too
        urls = view.page.evaluate(RESOURCES_JS)
    finally:
        context.close()
    paths = [server_path(u) for u in urls if harness.is_local(u) and "/api/kernels/" not in u]
    return list(dict.fromkeys(paths))


def server_path(url: str) -> str:
    """The URL without scheme and host (the recording server's port is not the class's)."""
    parts = urlsplit(url)
    return parts.path + (f"?{parts.query}" if parts.query else "")


# --------------------------------------------------------------------------- one class


def idle_memory(server, samples: int = 3) -> dict:
    snaps = []
    for _ in range(samples):
        snaps.append(harness.memory_snapshot(server.process.pid))
        time.sleep(1.0)
    return {
        "total_rss_mb": statistics.median(s["total_rss_mb"] for s in snaps),
        "total_pss_mb": statistics.median(s["total_pss_mb"] for s in snaps),
        "server_rss_mb": statistics.median(s["server_rss_mb"] for s in snaps),
        "n_kernels": max(s["n_kernels"] for s in snaps),
    }


def machine_jiffies() -> tuple[int, int]:
    """(busy, total) CPU time of the whole machine so far, from /proc/stat's first line."""
    with open("/proc/stat") as f:
        fields = [int(x) for x in f.readline().split()[1:]]
    idle = fields[3] + fields[4]  # idle + iowait
    return sum(fields) - idle, sum(fields)


class CpuWindow:
    """CPU seconds over a window: the server process(es), its kernels, this process (the
    load generator), Chromium (the canary), and the whole machine's busy share (other work
    on it included) — from /proc; processes born in the window count from zero."""

    def __init__(self, server_pid: int, chromium_pid: int | None):
        self.server_pid, self.chromium_pid = server_pid, chromium_pid

    def _ticks(self) -> dict[str, dict[int, int]]:
        tree = harness.process_tree(self.server_pid)
        kernels = {pid for pid in tree if harness.is_kernel(pid)}
        chromium = harness.process_tree(self.chromium_pid) if self.chromium_pid else []
        return {"server": harness.cpu_ticks([p for p in tree if p not in kernels]),
                "kernels": harness.cpu_ticks(sorted(kernels)),
                "chromium_canary": harness.cpu_ticks(chromium)}  # fmt: skip

    def __enter__(self) -> CpuWindow:
        self.started, self.before = time.monotonic(), self._ticks()
        self.process_before, self.machine_before = os.times(), machine_jiffies()
        return self

    def __exit__(self, *exc) -> None:
        self.elapsed, after = since(self.started), self._ticks()
        own, machine = os.times(), machine_jiffies()
        self.cpu_s = {group: sum(t - self.before[group].get(p, 0) for p, t in ticks.items())
                      / harness.CLK_TCK for group, ticks in after.items()}  # fmt: skip
        self.cpu_s["load_generator"] = (own.user + own.system - self.process_before.user
                                        - self.process_before.system)  # fmt: skip
        busy, total = (m - b for m, b in zip(machine, self.machine_before, strict=True))
        self.machine_busy = busy / total if total else None

    def report(self) -> dict:
        return {"window_s": round(self.elapsed, 1), "cores": os.cpu_count(),
                "machine_busy_percent": round(100 * self.machine_busy, 1),
                **{f"{group}_cpu_s": round(s, 1) for group, s in self.cpu_s.items()},
                **{f"{group}_percent_of_core": round(100 * s / self.elapsed, 1)
                   for group, s in self.cpu_s.items()}}  # fmt: skip


def run(n_students: int, browser, static_files: dict[str, list[str]], timeout_s: float = 300.0,
        settle_timeout_s: float = 240.0, apps: list[str] | None = None,
        cull_idle_timeout: int = CULL_IDLE_TIMEOUT_S,
        canary_app: str = CANARY_APP, warm_kernels: int | None = None) -> dict:  # fmt: skip
    """One classroom of n_students and the canary; the result dict (see the module doc)."""
    if not 1 <= n_students <= MAX_STUDENTS:
        raise ValueError(f"students={n_students}: must be 1..{MAX_STUDENTS}")
    notebooks = apps or harness.app_notebooks()
    result: dict = {"students": n_students, "apps": notebooks, "canary_app": canary_app,
                    "warm_kernels": warm_kernels, "errors": []}  # fmt: skip
    log(f"N={n_students}: starting the server")
    server = harness.launch_server(harness.ARTIFACTS / f"load-test-server-{n_students}.log",
                                   cull_interval=CULL_INTERVAL_S,
                                   cull_idle_timeout=cull_idle_timeout,
                                   extra_args=(() if warm_kernels is None else
                                               ("--warm-kernels", str(warm_kernels))),
                                   timeout_s=settle_timeout_s)  # fmt: skip
    # the slider steps (<= 60 s), the culling check (<= cull timeout + 70 s) and shutting
    # down come after the load phase's timeout
    recovery_s = cull_idle_timeout + 4 * CULL_INTERVAL_S + 30
    watchdog = threading.Timer(settle_timeout_s + timeout_s + SLIDER_TIMEOUT_S + recovery_s
                               + 120, kill_everything, [server])  # fmt: skip
    watchdog.daemon = True
    watchdog.start()
    try:
        server.wait_settled(settle_timeout_s)
        result["settled_after_s"] = time.time() - server.started_at
        result["idle_before"] = idle = idle_memory(server)
        log(f"N={n_students}: settled, idle {idle['total_rss_mb']:.0f} MB, "
            f"{idle['n_kernels']} kernels")  # fmt: skip
        log_mark = len(server.log())
        preferred = figure_sliders()
        classroom = Classroom(server, notebooks, n_students, static_files, preferred)
        canary = Canary(browser, server, canary_app, preferred.get(canary_app))
        load_phase(classroom, canary, server, browser, timeout_s, result)
        summarise(classroom, canary, result)
        result["server_errors"] = server.server_errors(log_mark)
        result["errors"].extend(f"server log: {line[:200]}" for line in result["server_errors"])
        recovery(server, idle, recovery_s, kernel_owners(classroom, canary), result)
    finally:
        watchdog.cancel()
        server.stop()
    result["ok"] = ok(result)
    return result


def load_phase(classroom: Classroom, canary: Canary, server, browser, timeout_s: float,
               result: dict) -> None:  # fmt: skip
    """The class and the canary start together, render, step their sliders together."""
    start = time.monotonic() + 1.0  # time for the class's thread to be waiting
    deadline = start + timeout_s
    step_barrier = threading.Barrier(2)
    with (harness.MemorySampler(server.process.pid, MEMORY_SAMPLE_S) as sampler,
          CpuWindow(server.process.pid, browser.pid) as cpu):  # fmt: skip
        thread = classroom.run_in_thread(start, deadline, step_barrier)
        log(f"N={len(classroom.students)}: the class and the canary start")
        try:
            canary.open_and_render(start, deadline)
            try:
                step_barrier.wait(max(1.0, deadline - time.monotonic()) + 30.0)
                canary.step_slider()
            except threading.BrokenBarrierError:
                canary.result["errors"].append("canary: the class never reached its slider step")
        finally:
            thread.join(SLIDER_TIMEOUT_S + 30)
            canary.close()
    if thread.is_alive():
        result["errors"].append("the class did not finish its slider steps")
    if classroom.failure:
        result["errors"].append(f"the class failed: {classroom.failure}")
    result["load_phase_s"] = round(since(start), 1)
    result["peak"] = {"server_kernels_rss_mb": round(sampler.peak_rss_mb),
                      "server_kernels_pss_mb": round(sampler.peak_pss_mb),
                      "kernels": sampler.peak_kernels}  # fmt: skip
    result["cpu"] = cpu.report()


def median_max(values: list[float]) -> dict:
    return {"median": statistics.median(values) if values else None,
            "max": max(values) if values else None}  # fmt: skip


def summarise(classroom: Classroom, canary: Canary, result: dict) -> None:
    """The class's numbers (renders, phases, sliders, bytes) and its errors into result."""
    students = classroom.students
    rendered = [s.rendered_s for s in students if s.rendered_s is not None]
    result["rendered"] = len(rendered)
    result["all_rendered_s"] = max(rendered) if len(rendered) == len(students) else None
    result["render_s"] = median_max(rendered)
    result["render_s_by_app"] = {nb: median_max([s.rendered_s for s in students
                                                 if s.notebook == nb and s.rendered_s])
                                 for nb in sorted({s.notebook for s in students})}  # fmt: skip
    result["phases_s"] = {phase: median_max([s.times[phase] for s in students
                                             if phase in s.times])
                          for phase in ("first_byte", "html", "static_files", "websocket",
                                        "kernel_info", "widget_states", "rendered")}  # fmt: skip
    latencies = [s.slider["latency_s"] for s in students if "latency_s" in s.slider]
    result["slider_steps"] = sum(1 for s in students if "change" in s.slider)
    result["slider_latency_s"] = median_max(latencies)
    result["bytes_per_student"] = median_max(
        [
            s.html_bytes + s.asset_bytes + (s.channel.bytes_in if s.channel else 0)
            for s in students
            if s.rendered_s is not None
        ]
    )
    result["canary"] = canary.result
    result["per_student"] = [s.record() for s in students]
    collect_errors(students, canary, result["errors"])
    log(
        f"N={len(students)}: {len(rendered)} rendered, slowest "
        f"{fmt(result['render_s']['max'])} s, canary {fmt(canary.result.get('render_s'))} s"
    )


def collect_errors(students: list[Student], canary: Canary, errors: list[str]) -> None:
    for s in students:
        tag = f"student {s.index} ({s.notebook})"
        errors.extend(f"{tag}: {e}" for e in s.all_errors())
        if s.rendered_s is not None and "error" in s.slider:
            errors.append(f"{tag} slider {s.slider.get('slider')!r}: {s.slider['error']}")
    errors.extend(canary.result["errors"])


def kernel_owners(classroom: Classroom, canary: Canary) -> dict[str, str]:
    owners = {s.kernel_id: f"student {s.index} ({s.notebook})"
              for s in classroom.students if s.kernel_id}  # fmt: skip
    if canary.result.get("kernel_id"):
        owners[canary.result["kernel_id"]] = f"the canary ({canary.notebook})"
    return owners


def kernels_left(server, owners: dict[str, str]) -> list[dict]:
    """The kernels still running, with whose page they served (the warm pool's have none)."""
    return [{"kernel_id": m["id"], "page": owners.get(m["id"], "none (warm pool)"),
             "connections": m.get("connections"), "last_activity": m.get("last_activity"),
             "execution_state": m.get("execution_state")}
            for m in server.kernel_models()]  # fmt: skip


def recovery(server, idle: dict, wait_s: float, owners: dict[str, str], result: dict) -> None:
    """After the websockets closed: wait (at most wait_s) for culling to bring memory back;
    name the kernels of pages that are left."""
    closed_at = time.monotonic()
    limit = idle["total_rss_mb"] * (1 + MEMORY_RECOVERY)
    end = closed_at + wait_s
    snap = harness.memory_snapshot(server.process.pid)
    while time.monotonic() < end:
        snap = harness.memory_snapshot(server.process.pid)
        if snap["n_kernels"] <= idle["n_kernels"] and snap["total_rss_mb"] <= limit:
            break
        time.sleep(1.0)
    culled = snap["n_kernels"] <= idle["n_kernels"]
    recovered = culled and snap["total_rss_mb"] <= limit
    result["after_close"] = {
        "total_rss_mb": snap["total_rss_mb"],
        "server_rss_mb": snap["server_rss_mb"],  # the server process(es), kernels apart
        "kernel_rss_mb": snap["kernel_rss_mb"],
        "n_kernels": snap["n_kernels"],
        "seconds_after_close": time.monotonic() - closed_at,
        "every_kernel_culled": culled,
        "within_10pct_of_idle": recovered,
        "page_kernels_left": [k for k in kernels_left(server, owners) if k["kernel_id"] in owners],
    }
    log(f"N={result['students']}: after close {snap['total_rss_mb']:.0f} MB, "
        f"{snap['n_kernels']} kernels, recovered: {recovered}")  # fmt: skip


def every_page_render_s(result: dict) -> float | None:
    """The slowest render of the students and the canary (None if one never rendered)."""
    canary = result.get("canary", {}).get("render_s")
    if result.get("all_rendered_s") is None or canary is None:
        return None
    return max(result["all_rendered_s"], canary)


def ok(result: dict) -> bool:
    target = RENDER_TARGET_S.get(result["students"])
    slowest = every_page_render_s(result)
    rendered_in_time = slowest is not None and (target is None or slowest <= target)
    return (not result["errors"] and rendered_in_time
            and result.get("after_close", {}).get("within_10pct_of_idle", False))  # fmt: skip


def kill_everything(server) -> None:
    """The watchdog: the run overshot its bounds; stop the server and this process."""
    log("watchdog: time is up, stopping everything")
    try:
        os.killpg(server.process.pid, signal.SIGKILL)
    finally:
        os._exit(3)


# --------------------------------------------------------------------------- report


def fmt(value, scale: float = 1.0, digits: int = 1) -> str:
    return "-" if value is None else f"{value * scale:.{digits}f}"


def columns(lines: list[tuple[str, ...]]) -> str:
    widths = [max(len(line[i]) for line in lines) for i in range(len(lines[0]))]
    out = ["  ".join(c.ljust(w) for c, w in zip(line, widths, strict=True)) for line in lines]
    out.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(line.rstrip() for line in out)


def table(results: list[dict]) -> str:
    """The headline per N: renders, slider latencies, memory, CPU, errors, culling."""
    head = ("N", "rendered", "all s", "median s", "canary s", "canary slider ms",
            "slider median ms", "slider max ms", "peak MB", "kernels", "server %core",
            "kernels %core", "errors", "culled", "recovered", "ok")  # fmt: skip
    lines = [head]
    for r in results:
        peak, after, cpu = r.get("peak", {}), r.get("after_close", {}), r.get("cpu", {})
        canary = r.get("canary", {})
        lines.append((
            str(r["students"]), f"{r.get('rendered', 0)}/{r['students']}",
            fmt(r.get("all_rendered_s")), fmt(r.get("render_s", {}).get("median")),
            fmt(canary.get("render_s")), fmt(canary.get("slider_latency_s"), 1e3, 0),
            fmt(r.get("slider_latency_s", {}).get("median"), 1e3, 0),
            fmt(r.get("slider_latency_s", {}).get("max"), 1e3, 0),
            str(peak.get("server_kernels_rss_mb", "-")), str(peak.get("kernels", "-")),
            fmt(cpu.get("server_percent_of_core"), 1, 0),
            fmt(cpu.get("kernels_percent_of_core"), 1, 0), str(len(r.get("errors", []))),
            str(after.get("every_kernel_culled", "-")),
            str(after.get("within_10pct_of_idle", "-")), "ok" if r.get("ok") else "FAIL",
        ))  # fmt: skip
    return columns(lines)


def phases_table(results: list[dict]) -> str:
    """Where a student's time went: median / max seconds since the common start."""
    phases = ("first_byte", "html", "static_files", "kernel_info", "widget_states")
    head = ("N", *(f"{p} s" for p in phases), "MB/student", "load gen %core",
            "canary %core", "machine busy %")  # fmt: skip
    lines = [head]
    for r in results:
        times = r.get("phases_s", {})
        cells = [f"{fmt(times.get(p, {}).get('median'))} / {fmt(times.get(p, {}).get('max'))}"
                 for p in phases]  # fmt: skip
        cpu = r.get("cpu", {})
        lines.append((str(r["students"]), *cells,
                      fmt(r.get("bytes_per_student", {}).get("median"), 1e-6, 2),
                      fmt(cpu.get("load_generator_percent_of_core"), 1, 0),
                      fmt(cpu.get("chromium_canary_percent_of_core"), 1, 0),
                      fmt(cpu.get("machine_busy_percent"), 1, 0)))  # fmt: skip
    return columns(lines)


def parse_args(argv: list[str] | None) -> argparse.Namespace:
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
    parser.add_argument("--warm-kernels", type=int, default=None, metavar="K",
                        help="the server's pool of warm kernels (default: rotorlab serve's); "
                        "a class is served best with one per student, started before it")
    parser.add_argument(
        "--canary-app",
        default=CANARY_APP,
        metavar="NAME",
        help=f"the app of the one real browser page (default {CANARY_APP})",
    )
    args = parser.parse_args(argv)
    bad = [n for n in args.students if not 1 <= n <= MAX_STUDENTS]
    if bad:
        parser.error(f"--students {bad}: each must be 1..{MAX_STUDENTS}")
    if not 0 < args.timeout <= 900:
        parser.error("--timeout must be in (0, 900] s")
    notebook = lambda name: name if name.endswith(".ipynb") else f"{name}.ipynb"  # noqa: E731
    args.apps = [notebook(a) for a in args.apps] if args.apps else None
    args.canary_app = notebook(args.canary_app)
    unknown = sorted((set(args.apps or []) | {args.canary_app}) - set(harness.app_notebooks()))
    if unknown:
        parser.error(f"no such app notebook(s): {unknown}")
    return args


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    report = {"machine": harness.machine_info(), "runs": []}
    with harness.Browser() as browser:
        try:
            notebooks = args.apps or harness.app_notebooks()
            report["static_files"] = static = record_static_files(
                browser, notebooks, args.settle_timeout
            )
        except Exception as exc:  # noqa: BLE001 - without the lists there is no class
            log(f"recording the static files failed: {type(exc).__name__}: {exc}")
            report["error"] = f"recording the static files: {type(exc).__name__}: {exc}"
            harness.write_json(ARTIFACT, report)
            return 1
        for n in args.students:
            try:
                report["runs"].append(run(
                    n, browser, static, timeout_s=args.timeout,
                    settle_timeout_s=args.settle_timeout, apps=args.apps,
                    cull_idle_timeout=args.cull_idle_timeout, canary_app=args.canary_app,
                    warm_kernels=args.warm_kernels,
                ))  # fmt: skip
            except Exception as exc:  # noqa: BLE001 - report it, go on with the next size
                log(f"N={n}: {type(exc).__name__}: {exc}")
                report["runs"].append({"students": n, "ok": False,
                                       "errors": [f"{type(exc).__name__}: {exc}"]})  # fmt: skip
            harness.write_json(ARTIFACT, report)
    print(table(report["runs"]))
    print()
    print(phases_table(report["runs"]))
    for r in report["runs"]:
        for error in r.get("errors", [])[:20]:
            print(f"N={r['students']}: {error}")
        left = r.get("after_close", {}).get("page_kernels_left", [])
        for kernel in left[:5]:
            print(f"N={r['students']}: not culled: the kernel of {kernel['page']} "
                  f"({kernel['connections']} connections, last activity "
                  f"{kernel['last_activity']})")  # fmt: skip
    print(f"details: {ARTIFACT}")
    return 0 if all(r.get("ok") for r in report["runs"]) else 1


if __name__ == "__main__":
    sys.exit(main())
