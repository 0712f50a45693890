"""The Voilà server behind ``rotorlab serve`` (``python -m rotorlab._server``): Voilà with
gzip on, and warm kernels.

Gzip: Voilà's tornado application is built without ``compress_response``, and its
``tornado_settings`` are applied after the application exists, too late for tornado to add
the gzip transform: :class:`RotorlabVoila` puts it into the settings the application is
built from. plotly's widget JavaScript then crosses the wire in ~1.5 MB instead of 5 MB.

Warm kernels: a page view gets a kernel that is already running,
with rotorlab, numpy, scipy, plotly and ipywidgets imported and the closed-form apps built
once, instead of starting Python and importing all of it while the student waits.

Voilà's own preheating executes every notebook of the folder in its own kernel at start-up:
nine kernels (2.75 GB) and both cores busy for a minute, so that the first pages opened
waited longest. Here a small pool of ``warm_kernels`` generic kernels (2 by default) serves
any app: the notebook itself still runs when the page is requested (a few hundred
milliseconds for the closed-form apps once the imports are done), and one kernel at a time is
warmed to refill the pool, so that a class opening pages at once is not slowed further by
refills competing for the CPU.

Voilà imports :class:`WarmKernelManager` by name (``--VoilaConfiguration.
multi_kernel_manager_class``); jupyter_server and voila are imported only here, in the
server process, never by the package.
"""

from __future__ import annotations

import asyncio
import html
import json
import os
from collections import OrderedDict
from pathlib import Path

from rotorlab._lazy import skip_iri_grammar

skip_iri_grammar()  # before jupyter_server's imports: 2.6-3 s of the server's start

import tornado.web  # noqa: E402 - after skip_iri_grammar()
from jupyter_server._tz import utcnow  # noqa: E402 - after skip_iri_grammar()
from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager  # noqa: E402 - after skip_iri_grammar()
from jupyter_server.utils import url_path_join  # noqa: E402 - after skip_iri_grammar()
from traitlets import Integer, Unicode  # noqa: E402 - after skip_iri_grammar()
from voila.app import Voila  # noqa: E402 - after skip_iri_grammar()

#: Run in every warm kernel before it joins the pool. Building the closed-form apps once
#: imports their modules and plotly's validators for every trace type they draw (plotly
#: imports those lazily, ~0.5 s at the first figure); closing all widgets afterwards keeps
#: them out of the page that will use the kernel. The time-simulation apps are imported
#: but not built: numba adds ~120 MB per kernel, and those apps show their controls first
#: and simulate after the page is up.
WARM_UP_CODE = """\
def _rotorlab_warm_up():
    import ipywidgets

    from rotorlab import ui

    for name in ("HertzContactApp", "BearingKinematicsApp", "JeffcottApp",
                 "LoadDistributionApp", "GyroscopicApp", "SupportModelsApp"):
        getattr(ui, name)()
    ipywidgets.Widget.close_all()


_rotorlab_warm_up()
del _rotorlab_warm_up
"""

WARM_UP_TIMEOUT_S = 300.0
# A page that took a warm kernel still has its own work to do (its notebook runs, its
# scripts load): the next warm-up waits this long so as not to compete with it for the CPU.
REFILL_DELAY_S = 4.0
PAGE_CONNECT_TIMEOUT_S = 600.0  # a page still not connected after this has gone away


class WarmKernelManager(AsyncMappingKernelManager):
    """A mapping kernel manager that keeps ``warm_kernels`` warmed kernels ready and hands
    one out for each new page, refilling the pool one kernel at a time.

    Culling counts waiting in the pool as activity, and so is waiting for the page: a
    kernel handed to a page (warm or newly started) has no connection until the page's
    scripts have loaded — minutes when a class opens pages at once — and a cull pass then
    would shut it down ("Kernel does not exist", a page without figures). Such kernels count
    as active until their page connects or PAGE_CONNECT_TIMEOUT_S has passed.
    """

    warm_kernels = Integer(2, config=True, help="warmed kernels kept ready for new pages")
    warm_up_code = Unicode(WARM_UP_CODE, config=True, help="code run in each warm kernel")

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._ready: list[str] = []  # warmed kernel ids, oldest first
        self._awaiting_page: dict[str, object] = {}  # kernel id -> when it was handed out
        self._filling: asyncio.Task | None = None
        self._fill_soon()

    # ------------------------------------------------------------------ pool

    def _fill_soon(self) -> None:
        if self.warm_kernels < 1 or (self._filling is not None and not self._filling.done()):
            return
        try:
            loop = asyncio.get_event_loop()
        except RuntimeError:
            loop = asyncio.new_event_loop()
            asyncio.set_event_loop(loop)
        self._filling = loop.create_task(self._fill())

    async def _fill(self) -> None:
        while len(self._ready) < self.warm_kernels:
            try:
                kernel_id = await self._start_warm_kernel()
            except Exception:  # noqa: BLE001 - a failed warm-up must not stop the server
                self.log.exception("rotorlab: a warm kernel failed to start")
                return
            self._ready.append(kernel_id)
            self.log.info("rotorlab: %d of %d warm kernel(s) ready", len(self._ready),
                          self.warm_kernels)

    async def _start_warm_kernel(self) -> str:
        kernel_id = await super().start_kernel(path="", env=dict(os.environ))
        kernel = self.get_kernel(kernel_id)
        client = kernel.client()
        client.start_channels()
        try:
            await client.wait_for_ready(timeout=WARM_UP_TIMEOUT_S)
            reply = await client.execute_interactive(
                self.warm_up_code, store_history=False, timeout=WARM_UP_TIMEOUT_S,
                output_hook=lambda msg: None,
            )
            if reply["content"].get("status") != "ok":
                self.log.warning("rotorlab: warm-up of kernel %s: %s", kernel_id,
                                 reply["content"].get("evalue"))
        finally:
            client.stop_channels()
        kernel.last_activity = utcnow()
        return kernel_id

    def _take_warm_kernel(self, kernel_name, path) -> str | None:
        if kernel_name not in (None, self.default_kernel_name) or path not in (None, ""):
            return None
        while self._ready:
            kernel_id = self._ready.pop(0)
            if kernel_id in self._kernels:
                return kernel_id
        return None

    # ------------------------------------------------------------------ overrides

    async def start_kernel(self, *, kernel_id=None, path=None, **kwargs):
        """A warm kernel when one is ready (its environment is the server's, Voilà's
        per-request variables aside), else a new one; either way the pool is refilled."""
        taken = None
        if kernel_id is None:
            taken = self._take_warm_kernel(kwargs.get("kernel_name"), path)
        if taken is not None:
            self.get_kernel(taken).last_activity = utcnow()
            self.log.info("rotorlab: page served by warm kernel %s", taken)
        else:
            taken = await super().start_kernel(kernel_id=kernel_id, path=path, **kwargs)
        self._awaiting_page[taken] = utcnow()
        asyncio.get_event_loop().call_later(REFILL_DELAY_S, self._fill_soon)
        return taken

    async def shutdown_kernel(self, kernel_id, *args, **kwargs):
        if kernel_id in self._ready:
            self._ready.remove(kernel_id)
        self._awaiting_page.pop(kernel_id, None)
        return await super().shutdown_kernel(kernel_id, *args, **kwargs)

    def notify_connect(self, kernel_id):
        # the page has connected: from now on its kernel is culled like any other
        self._awaiting_page.pop(kernel_id, None)
        super().notify_connect(kernel_id)

    async def cull_kernels(self):
        now = utcnow()
        for kernel_id in self._ready:
            kernel = self._kernels.get(kernel_id)
            if kernel is not None:
                kernel.last_activity = now
        # a kernel still starting (a class's burst) has no activity yet; jupyter_server's
        # culler would log a traceback for each
        for kernel in list(self._kernels.values()):
            if not kernel.trait_has_value("last_activity"):
                kernel.last_activity = now
        # A page's kernel has no connection until the page's scripts have loaded, which under
        # a class's load took minutes: until its page connects (notify_connect, however short
        # the visit) or PAGE_CONNECT_TIMEOUT_S has passed, a handed-out kernel counts as
        # active, so culling never takes it from a page that is still loading.
        for kernel_id, started in list(self._awaiting_page.items()):
            kernel = self._kernels.get(kernel_id)
            waited = (now - started).total_seconds()
            if (kernel is None or self._kernel_connections.get(kernel_id, 0) > 0
                    or waited > PAGE_CONNECT_TIMEOUT_S):
                del self._awaiting_page[kernel_id]
            else:
                kernel.last_activity = now
        await super().cull_kernels()


GALLERY_NOTEBOOK = "index.ipynb"
GALLERY_URL = "voila/gallery"

_GALLERY_PAGE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<link rel="icon" href="data:,">
<base href="{render_url}">
<style>
  body {{ font-family: system-ui, -apple-system, "Segoe UI", sans-serif; color: #222;
         background: #f4f5f7; margin: 0; line-height: 1.5; }}
  main {{ max-width: 60em; margin: 2em auto; background: #fff; padding: 2em 3em;
         border-radius: 6px; box-shadow: 0 1px 4px rgba(0,0,0,.15); }}
  a {{ color: #1f5fa8; }}
  li {{ margin: .45em 0; }}
  code {{ background: #f0f0f0; padding: 0 .2em; border-radius: 3px; }}
</style>
</head>
<body><main>
{body}
</main></body>
</html>
"""


class GalleryHandler(tornado.web.RequestHandler):
    """The app gallery as a plain page: the markdown of the folder's ``index.ipynb``.

    Rendered by Voilà the gallery would take a kernel (a warm one, leaving the next app a
    cold start) and load the widget manager's JavaScript for a page that has no widget; as
    HTML it is ~5 kB and shows at once, also while the warm kernels are still starting.
    Its links are relative to ``voila/render/`` (the page's ``<base>``), as in the notebook.
    """

    def initialize(self, notebook: Path, render_url: str):
        self.notebook = notebook
        self.render_url = render_url

    def get(self):
        from nbconvert.filters.markdown_mistune import markdown2html_mistune

        try:
            nb = json.loads(self.notebook.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            raise tornado.web.HTTPError(404) from None
        cells = [c for c in nb.get("cells", []) if c.get("cell_type") == "markdown"]
        body = "\n".join(markdown2html_mistune("".join(c.get("source", ""))) for c in cells)
        title = nb.get("metadata", {}).get("title", "rotorlab apps")
        self.set_header("Content-Type", "text/html; charset=UTF-8")
        self.write(_GALLERY_PAGE.format(title=html.escape(title), body=body,
                                        render_url=html.escape(self.render_url)))


class CachedGZipContentEncoding(tornado.web.GZipContentEncoding):
    """tornado's gzip transform that compresses each static file once per server.

    A page view fetches ~100 static files (Voilà's chunks, the widget extensions, the figure
    widget: ~3 MB of JavaScript) and tornado gzips each of them again for every request, on
    the server's one thread: ~0.2 s of CPU per page view, which a class opening pages at
    once pays 25 times over. A response with an ETag (tornado's static files: a hash of the
    content, which tornado caches per path) is compressed once; later requests for the same
    URL, ETag, modification time and length get the stored bytes. Everything else is
    compressed as before. The store is bounded (`MAX_BYTES`; the
    apps' static files take ~1 MB compressed); the oldest entries go first.
    """

    MAX_BYTES = 64 * 2**20
    _store: OrderedDict[tuple, bytes] = OrderedDict()
    _stored_bytes = 0

    def __init__(self, request) -> None:
        super().__init__(request)
        self._uri = request.uri
        self._key: tuple | None = None
        self._parts: list[bytes] | None = None
        self._served_from_store = False

    def transform_first_chunk(self, status_code, headers, chunk, finishing):
        etag = headers.get("Etag")
        if self._gzipping and status_code == 200 and etag and "Content-Encoding" not in headers:
            key = (self._uri, etag, headers.get("Last-Modified"), headers.get("Content-Length"))
            stored = self._store.get(key)
            if stored is not None:
                self._store.move_to_end(key)
                self._served_from_store = True
                headers["Vary"] = (headers["Vary"] + ", Accept-Encoding" if "Vary" in headers
                                   else "Accept-Encoding")
                headers["Content-Encoding"] = "gzip"
                headers["Content-Length"] = str(len(stored))
                return status_code, headers, stored
            self._key, self._parts = key, []
        return super().transform_first_chunk(status_code, headers, chunk, finishing)

    def transform_chunk(self, chunk: bytes, finishing: bool) -> bytes:
        if self._served_from_store:
            return b""  # the whole compressed body went with the first chunk
        out = super().transform_chunk(chunk, finishing)
        if self._parts is not None and self._gzipping:
            self._parts.append(out)
            if finishing:
                self._remember(self._key, b"".join(self._parts))
                self._parts = None
        return out

    @classmethod
    def _remember(cls, key: tuple, body: bytes) -> None:
        if len(body) > cls.MAX_BYTES or key in cls._store:
            return
        cls._store[key] = body
        cls._stored_bytes += len(body)
        while cls._stored_bytes > cls.MAX_BYTES:
            _, old = cls._store.popitem(last=False)
            cls._stored_bytes -= len(old)


class RotorlabVoila(Voila):
    """Voilà whose tornado application compresses its responses (each static file once)
    and serves the static gallery (see the module doc, :class:`CachedGZipContentEncoding`
    and :class:`GalleryHandler`)."""

    def init_settings(self):
        settings = super().init_settings()
        settings["compress_response"] = True
        return settings

    def listen(self):
        # Voilà's start() builds the application and then listens; tornado reads the
        # transforms per request, so swapping its gzip for the caching one here, before
        # the server accepts anything, is enough.
        self.app.transforms = [CachedGZipContentEncoding
                               if t is tornado.web.GZipContentEncoding else t
                               for t in self.app.transforms]
        super().listen()

    def init_handlers(self):
        handlers = super().init_handlers()
        notebook = Path(self.root_dir) / GALLERY_NOTEBOOK
        render_url = url_path_join(self.server_url, "voila/render/")
        gallery = (url_path_join(self.server_url, GALLERY_URL), GalleryHandler,
                   {"notebook": notebook, "render_url": render_url})
        return [gallery, *handlers]


if __name__ == "__main__":
    RotorlabVoila.launch_instance()
