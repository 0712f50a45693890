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
from rotorlab.ui._figure import PLOTLY_BUNDLE_ENV, loader_module

REPO = Path(__file__).resolve().parents[1]

FIGURE_STATE = """
import json, plotly.graph_objects as go
from rotorlab.ui._figure import FigureWidget
fig = FigureWidget(go.Figure(go.Scatter(x=[0, 1], y=[1, 2])))
state = fig.get_state()
print(json.dumps({"esm": len(state["_esm"]), "has_url": "plotly-widget.js" in state["_esm"],
                  "traces": len(state["_widget_data"]), "cls": type(fig).__module__}))
"""


def figure_state(env_value: str | None) -> dict:
    env = dict(os.environ)
    env.pop(PLOTLY_BUNDLE_ENV, None)
    if env_value is not None:
        env[PLOTLY_BUNDLE_ENV] = env_value
    out = subprocess.run([sys.executable, "-c", FIGURE_STATE], env=env, check=True,
                         capture_output=True, text=True, timeout=120).stdout
    return json.loads(out.strip().splitlines()[-1])


def test_under_rotorlab_serve_a_figure_sends_a_loader_not_plotly_js():
    # the variable rotorlab serve sets for its kernels: the widget's JavaScript is a few
    # hundred bytes that import plotly.js by URL (the stock widget inlines ~5 MB)
    _, bundle_url = cli.static_files_root()
    light = figure_state(bundle_url)
    assert light["esm"] < 1000 and light["has_url"]
    assert light["traces"] == 1  # the figure itself still travels whole at construction
    stock = figure_state(None)
    assert stock["esm"] > 1_000_000 and stock["cls"].startswith("plotly")


def test_loader_imports_the_bundle_relative_to_the_voila_base_url():
    js = loader_module("templates/rotorlab/static/plotly-widget.js?v=7")
    assert "document.body.dataset.baseUrl" in js
    assert '"templates/rotorlab/static/plotly-widget.js?v=7"' in js
    assert "export default" in js and "http" not in js.replace("window.location.href", "")


def test_static_bundle_is_plotlys_own_file_and_renewed_when_it_changes(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    root, url = cli.static_files_root()
    served = root / "voila" / "templates" / "rotorlab" / "static" / cli.PLOTLY_BUNDLE_FILE
    bundle, version = cli.plotly_widget_bundle()
    assert served.read_bytes() == bundle.read_bytes() and not served.is_symlink()
    assert url.endswith(f"?v={version}")
    served.write_text("stale")
    cli.static_files_root()
    assert served.read_bytes() == bundle.read_bytes()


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
    bundle, _ = cli.plotly_widget_bundle()

    class Bundle(tornado.web.RequestHandler):
        def get(self):
            self.set_header("Content-Type", "text/javascript")
            self.write(bundle.read_bytes())

    app = tornado.web.Application([("/b.js", Bundle)], compress_response=True)
    response = asyncio.run(_get(app, "/b.js", **{"Accept-Encoding": "gzip"}))
    assert response.headers.get("Content-Encoding") == "gzip"
    assert len(response.body) < 0.4 * bundle.stat().st_size  # plotly.js: ~5 MB -> ~1.5 MB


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
            km._kernel_connections[kid] = 1  # the page connects ...
            await km.cull_kernels()
            km._kernel_connections[kid] = 0  # ... and leaves
            kernel.last_activity = utcnow() - timedelta(seconds=30)
            await km.cull_kernels()
            for _ in range(100):
                if kid not in km:
                    break
                await asyncio.sleep(0.1)
            assert kid not in km
        finally:
            await km.shutdown_all()

    asyncio.run(scenario())
