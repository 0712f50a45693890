"""How the apps reach the browser: light figures, the static gallery, warm kernels, gzip.

The browser tests (tests/browser) check the whole path on a live server; these check each
piece alone, fast enough for the development loop.
"""

from __future__ import annotations

import asyncio
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import tornado.web
from tornado.httpclient import AsyncHTTPClient
from tornado.httpserver import HTTPServer
from tornado.testing import bind_unused_port

from rotorlab import cli
from rotorlab.ui._figure import FIGURE_BUNDLE_ENV, loader_module

REPO = Path(__file__).resolve().parents[1]

FIGURE_STATE = """
import json, plotly.graph_objects as go
from rotorlab.ui._figure import FigureWidget
fig = FigureWidget(go.Figure(go.Scatter(x=[0, 1], y=[1, 2])))
state = fig.get_state()
print(json.dumps({"esm": len(state["_esm"]), "has_url": "figure-widget.js" in state["_esm"],
                  "traces": len(state["_widget_data"]), "cls": type(fig).__module__,
                  "figure_id": state.get("_rotorlab_figure_id")}))
"""

STATIC = cli.template_dir() / "static" / "figure"


def figure_state(env_value: str | None) -> dict:
    env = dict(os.environ)
    env.pop(FIGURE_BUNDLE_ENV, None)
    if env_value is not None:
        env[FIGURE_BUNDLE_ENV] = env_value
    out = subprocess.run([sys.executable, "-c", FIGURE_STATE], env=env, check=True,
                         capture_output=True, text=True, timeout=120).stdout
    return json.loads(out.strip().splitlines()[-1])


def test_under_rotorlab_serve_a_figure_sends_a_loader_not_plotly_js():
    # the variable rotorlab serve sets for its kernels: the widget's JavaScript is a few
    # hundred bytes that import rotorlab's figure front end by URL (plotly's inlines ~5 MB)
    light = figure_state(cli.figure_bundle_url())
    assert light["esm"] < 1000 and light["has_url"]
    assert light["traces"] == 1  # the figure itself still travels whole at construction
    assert len(light["figure_id"]) == 32  # the key of the front end's per-figure state
    stock = figure_state(None)
    assert stock["esm"] > 1_000_000 and stock["cls"].startswith("plotly")


def test_loader_imports_the_bundle_relative_to_the_voila_base_url():
    js = loader_module("templates/rotorlab/static/figure/figure-widget.js?v=7")
    assert "document.body.dataset.baseUrl" in js
    assert '"templates/rotorlab/static/figure/figure-widget.js?v=7"' in js
    assert "export default" in js and "http" not in js.replace("window.location.href", "")


def test_bundle_url_is_voilas_own_versioned_static_url(monkeypatch):
    # the page preloads the module by the URL Voilà makes (resources.include_url), the
    # figures import it by the URL rotorlab serve gives the kernels: one URL, one fetch
    from voila.utils import make_url

    monkeypatch.setenv("JUPYTER_PATH", str(cli.template_root()))
    assert make_url("rotorlab", "/", "static/" + cli.FIGURE_BUNDLE) == (
        "/voila/" + cli.figure_bundle_url())


def test_bundle_is_built_from_the_plotly_js_that_plotly_py_ships():
    # js/package.json pins plotly.js; plotly.py's figures follow its own plotly.js's schema.
    # After an upgrade of plotly, rebuild the bundle (npm ci && npm run build in js/).
    import plotly

    shipped = Path(plotly.__file__).parent / "package_data" / "plotly.min.js"
    header = shipped.read_text(encoding="utf-8", errors="replace")[:200]
    version = header.split("plotly.js v", 1)[1].split()[0]
    assert (STATIC / "VERSION").read_text().split() == ["plotly.js", version]
    pinned = json.loads((REPO / "js" / "package.json").read_text())["devDependencies"]
    assert pinned["plotly.js"] == version


def test_page_preloads_the_entry_and_the_chunks_it_imports():
    preload = (cli.template_dir() / "figure_preload.html.j2").read_text()
    entry = (STATIC / "figure-widget.js").read_text()
    chunks = sorted(p.name for p in STATIC.glob("chunk-*.js"))
    assert chunks and all(f'"./{name}"' in entry for name in chunks)
    assert "include_url('static/figure/figure-widget.js')" in preload
    for name in chunks:
        assert f"static/figure/{name}" in preload
    # the 3-D scatter is fetched by a figure that has one, not preloaded
    three_d = [p.name for p in STATIC.glob("three-d-*.js")]
    assert len(three_d) == 1 and three_d[0] not in preload and three_d[0] in entry
    index = (cli.template_dir() / "index.html.j2").read_text()
    assert "{% include 'figure_preload.html.j2' %}" in index


async def _get(app: tornado.web.Application, path: str, **headers):
    sock, port = bind_unused_port()
    server = HTTPServer(app)
    server.add_sockets([sock])
    try:
        return await AsyncHTTPClient().fetch(f"http://127.0.0.1:{port}{path}", headers=headers,
                                             raise_error=False, decompress_response=False)
    finally:
        server.stop()


def test_gallery_is_a_plain_page_with_links_into_voila_render():
    from rotorlab._server import GalleryHandler

    app = tornado.web.Application(
        [("/voila/gallery", GalleryHandler,
          {"notebook": REPO / "apps" / "index.ipynb", "render_url": "/voila/render/"})],
        compress_response=True)
    response = asyncio.run(_get(app, "/voila/gallery"))
    assert response.code == 200
    page = response.body.decode()
    assert '<base href="/voila/render/">' in page
    assert 'href="hertz_contact.ipynb"' in page and 'href="runup_order_tracking.ipynb"' in page
    # no script at all: no widget manager, no plotting library, nothing to wait for
    assert "<script" not in page and len(page) < 20_000


def test_gallery_of_a_missing_notebook_is_not_found(tmp_path):
    from rotorlab._server import GalleryHandler

    app = tornado.web.Application([("/g", GalleryHandler, {
        "notebook": tmp_path / "index.ipynb", "render_url": "/voila/render/"})])
    assert asyncio.run(_get(app, "/g")).code == 404


def test_server_compresses_javascript():
    # rotorlab._server.RotorlabVoila builds its application with compress_response: check
    # that the setting reaches tornado's gzip transform on the bundle's content type
    from rotorlab._server import RotorlabVoila

    assert "init_settings" in RotorlabVoila.__dict__
    bundle = cli.figure_bundle()

    class Bundle(tornado.web.RequestHandler):
        def get(self):
            self.set_header("Content-Type", "text/javascript")
            self.write(bundle.read_bytes())

    app = tornado.web.Application([("/b.js", Bundle)], compress_response=True)
    response = asyncio.run(_get(app, "/b.js", **{"Accept-Encoding": "gzip"}))
    assert response.headers.get("Content-Encoding") == "gzip"
    assert len(response.body) < 0.45 * bundle.stat().st_size  # minified JS: ~0.35


def test_static_files_are_compressed_once_and_served_whole(tmp_path):
    import gzip

    from rotorlab._server import CachedGZipContentEncoding

    # larger than tornado's 64 kB read chunk, so the file streams in several chunks
    payload = (b"function f(x) { return x * 2; }\n" * 8000)
    (tmp_path / "a.js").write_bytes(payload)
    (tmp_path / "b.js").write_bytes(payload[:5000])
    CachedGZipContentEncoding._store.clear()
    CachedGZipContentEncoding._stored_bytes = 0
    app = tornado.web.Application([(r"/s/(.*)", tornado.web.StaticFileHandler,
                                    {"path": str(tmp_path)})])
    app.transforms = [CachedGZipContentEncoding]
    gz = {"Accept-Encoding": "gzip"}

    async def scenario():
        first = await _get(app, "/s/a.js", **gz)
        assert len(CachedGZipContentEncoding._store) == 1
        again = await _get(app, "/s/a.js", **gz)
        plain = await _get(app, "/s/a.js")
        small = await _get(app, "/s/b.js?v=1", **gz)
        return first, again, plain, small

    first, again, plain, small = asyncio.run(scenario())
    for response in (first, again):
        assert response.code == 200 and response.headers["Content-Encoding"] == "gzip"
        assert gzip.decompress(response.body) == payload
    assert again.body == first.body  # from the store: the same bytes
    assert plain.body == payload and "Content-Encoding" not in plain.headers
    assert gzip.decompress(small.body) == payload[:5000]
    assert len(CachedGZipContentEncoding._store) == 2  # keyed by URL, ETag, time, length
    # a changed file (tornado keeps its first ETag per path; its length and time change) is
    # compressed anew, never served as the stale bytes
    (tmp_path / "a.js").write_bytes(payload[::-1] + b"//")
    changed = asyncio.run(_get(app, "/s/a.js", **gz))
    assert gzip.decompress(changed.body) == payload[::-1] + b"//"


def test_warm_kernel_manager_hands_out_warmed_kernels_and_refills():
    from rotorlab._server import WarmKernelManager

    async def scenario():
        km = WarmKernelManager(warm_kernels=1, warm_up_code="warmed = 6 * 7")
        try:
            for _ in range(600):  # the first warm kernel: start Python, run the warm-up
                if km._ready:
                    break
                await asyncio.sleep(0.1)
            assert len(km._ready) == 1
            warm = km._ready[0]
            got = await km.start_kernel(kernel_name="python3", path="")
            assert got == warm  # a page gets the warm kernel ...
            client = km.get_kernel(got).client()
            client.start_channels()
            reply = await client.execute_interactive(
                "print(warmed)", timeout=60, output_hook=lambda msg: outputs.append(msg))
            client.stop_channels()
            assert reply["content"]["status"] == "ok"
            assert any(m["content"].get("text", "").strip() == "42" for m in outputs)
            for _ in range(600):  # ... and the pool refills by itself
                if km._ready:
                    break
                await asyncio.sleep(0.1)
            assert len(km._ready) == 1 and km._ready[0] != got
            # a kernel for another folder is started fresh, not taken from the pool
            other = await km.start_kernel(kernel_name="python3", path="elsewhere")
            assert other not in (got, km._ready[0])
        finally:
            await km.shutdown_all()

    outputs: list = []
    asyncio.run(scenario())


def test_serve_rejects_a_silly_number_of_warm_kernels(capsys):
    assert cli.main(["serve", str(REPO / "apps"), "--warm-kernels", "-1", "--no-browser"]) == 2
    assert "--warm-kernels=-1" in capsys.readouterr().err


@pytest.mark.parametrize("notebook, cls", [("runup_order_tracking.ipynb", "RunupApp"),
                                           ("defect_spectra.ipynb", "DefectSpectraApp")])
def test_simulation_apps_show_their_page_first(notebook, cls):
    source = "".join(json.loads((REPO / "apps" / notebook).read_text())["cells"][0]["source"])
    assert f'{cls}(first_run="background").widget' in source


def test_culling_spares_a_kernel_whose_page_has_not_connected_yet():
    # under a class's load a page took minutes to connect to its kernel, and culling at the
    # idle timeout took the kernel from the page still loading; a connected page's kernel,
    # once idle, is culled as before
    from datetime import timedelta

    from jupyter_server._tz import utcnow

    from rotorlab._server import WarmKernelManager

    async def scenario():
        km = WarmKernelManager(warm_kernels=0, cull_idle_timeout=1, cull_interval=1)
        try:
            kid = await km.start_kernel(kernel_name="python3", path="")
            kernel = km.get_kernel(kid)
            kernel.last_activity = utcnow() - timedelta(seconds=30)
            await km.cull_kernels()
            assert kid in km  # no page connected yet: spared
            km.notify_connect(kid)  # the page connects and leaves between two passes: ...
            km.notify_disconnect(kid)
            kernel.last_activity = utcnow() - timedelta(seconds=30)
            await km.cull_kernels()  # ... its kernel is culled once idle, not held 600 s
            for _ in range(100):
                if kid not in km:
                    break
                await asyncio.sleep(0.1)
            assert kid not in km
        finally:
            await km.shutdown_all()

    asyncio.run(scenario())


EDITED_STATE = """
import json, numpy as np, plotly.graph_objects as go
from rotorlab.ui._figure import FigureWidget
fig = FigureWidget(go.Figure(go.Scatter(y=[1.0, 2.0]), layout=dict(title=dict(text="built"))))
fig.data[0].y = np.array([5.0, 6.0])
fig.layout.title.text = "edited"
state = fig.get_state()
print(json.dumps({"y": np.frombuffer(state["_widget_data"][0]["y"]["buffer"]).tolist(),
                  "title": state["_widget_layout"]["title"]["text"]}))
"""


def test_a_page_that_connects_after_edits_gets_the_edited_figure():
    # under Voilà the notebook runs before any page connects: the state a page asks for
    # must be the figure as it is now, not as it was built (plotly's own keeps the latter)
    env = dict(os.environ, **{FIGURE_BUNDLE_ENV: cli.figure_bundle_url()})
    out = subprocess.run([sys.executable, "-c", EDITED_STATE], env=env, check=True,
                         capture_output=True, text=True, timeout=120).stdout
    assert json.loads(out.strip().splitlines()[-1]) == {"y": [5.0, 6.0], "title": "edited"}


def test_culling_gives_a_kernel_still_starting_an_activity_time():
    # under a class's burst a cull pass meets kernels whose start has not finished: they have
    # no last_activity yet, and jupyter_server's culler logged a traceback for each
    from rotorlab._server import WarmKernelManager

    async def scenario():
        km = WarmKernelManager(warm_kernels=0, cull_idle_timeout=60, cull_interval=1)
        try:
            kid = await km.start_kernel(kernel_name="python3", path="")
            kernel = km.get_kernel(kid)
            del kernel._trait_values["last_activity"]  # as while it is still starting
            assert not kernel.trait_has_value("last_activity")
            await km.cull_kernels()
            assert kernel.trait_has_value("last_activity") and kid in km
        finally:
            await km.shutdown_all()

    asyncio.run(scenario())


# Addresses the figure module may name without ever fetching them: XML namespaces, and links
# in plotly.js's attribute descriptions and messages (documentation, "get WebGL").
NAMED_NOT_FETCHED = {"www.w3.org", "plotly.com", "developer.mozilla.org", "github.com",
                     "get.webgl.org"}


def test_the_figure_module_names_no_server_on_the_internet():
    # the apps work offline: plotly.js's defaults named its CDN (the topojson of geo charts)
    # and Chart Studio; js/build.mjs replaces both, and any address a plotly.js upgrade
    # brings in fails here until it is looked at
    import re

    hosts = set()
    for path in STATIC.glob("*.js"):
        hosts |= set(re.findall(r"https?://([A-Za-z0-9.-]+)", path.read_text(encoding="utf-8")))
    assert hosts - NAMED_NOT_FETCHED == set()
    assert not any("cdn" in host for host in hosts)
