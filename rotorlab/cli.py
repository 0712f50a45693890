"""The ``rotorlab`` console script.

``rotorlab serve [PATH]``
    Serve the app notebooks with Voilà as offline browser apps (gallery: ``index.ipynb``).
``rotorlab bench [--quick]``
    Run ``tests/benchmarks/bench_*.py`` of the repository in the current directory and print
    one table. ``rotorlab bench --load N [N ...]`` runs ``tests/benchmarks/load_test.py``.
``rotorlab --version``

Only the standard library is imported here: the console script must start fast, and Voilà
runs in a child process (``python -m rotorlab._server``: Voilà with gzip, warm kernels and a
static gallery) so that Ctrl-C and tests can stop it cleanly.
"""

from __future__ import annotations

import argparse
import hashlib
import importlib.util
import inspect
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import webbrowser
from pathlib import Path

HOST = "127.0.0.1"
DEFAULT_PORT = 8866
TEMPLATE_NAME = "rotorlab"
GALLERY_NOTEBOOK = "index.ipynb"
GALLERY_URL = "voila/gallery"  # served by rotorlab._server.GalleryHandler
# Every page view leaves a kernel behind (its shutdown on unload gets a 403, an open Voilà
# bug), so idle kernels are culled; these defaults suit a laptop, tests pass shorter ones.
DEFAULT_CULL_INTERVAL_S = 60
DEFAULT_CULL_IDLE_TIMEOUT_S = 120
EXIT_USAGE = 2

PACKAGE_DIR = Path(__file__).resolve().parent


class CliError(Exception):
    """A user error: reported as one line on stderr, exit status 2, no traceback."""


# --------------------------------------------------------------------------- paths


def template_root() -> Path:
    """The Jupyter data folder shipped in the package (holds ``voila/templates/rotorlab``).

    Voilà looks templates up in the Jupyter data path only (it recomputes its template paths
    from the template name, so ``--Voila.template_paths`` is overwritten): ``serve`` puts this
    folder on ``JUPYTER_PATH``.
    """
    return PACKAGE_DIR / "templates"


def template_dir() -> Path:
    return template_root() / "voila" / "templates" / TEMPLATE_NAME


def resolve_apps_dir(path: str | None) -> Path:
    """The folder to serve: PATH, else ``./apps``, else ``apps/`` next to the package source."""
    if path is not None:
        folder = Path(path).expanduser()
        if not folder.is_dir():
            raise CliError(f"rotorlab serve: no such folder: {folder}")
        return folder.resolve()
    candidates = [Path.cwd() / "apps", PACKAGE_DIR.parent / "apps"]
    for folder in candidates:
        if folder.is_dir():
            return folder.resolve()
    tried = " or ".join(str(c) for c in candidates)
    raise CliError(f"rotorlab serve: no apps folder ({tried} does not exist); pass PATH")


def user_cache_dir(name: str) -> Path:
    """A writable folder ``name`` in the user's cache dir (else in the temporary dir)."""
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    candidates = [
        Path(base) / "rotorlab" / name,
        Path(tempfile.gettempdir()) / f"rotorlab-{name}-{os.getuid()}",
    ]
    for folder in candidates:
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError:
            continue
        if os.access(folder, os.W_OK):
            return folder
    raise CliError(f"rotorlab: no writable folder for its {name} cache")


def default_numba_cache_dir() -> Path:
    """A writable cache folder for numba's compiled kernels, preferring the user cache dir.

    Without one, importing jitted code fails when the package folder is read-only
    ("cannot cache function ... no locator"); with one, every new kernel loads the kernels
    compiled by the previous ones instead of compiling again.
    """
    return user_cache_dir("numba")


# --------------------------------------------------------------------------- static files

# rotorlab's figure widget (js/, built into the template's static folder): plotly.js with the
# trace types the apps draw, and the front end of plotly.py's FigureWidget protocol
FIGURE_BUNDLE = "figure/figure-widget.js"
FIGURE_BUNDLE_ENV = "ROTORLAB_FIGURE_BUNDLE"  # read by rotorlab.ui._figure in each kernel


def figure_bundle() -> Path:
    """The figure widget's entry module, a static file of rotorlab's Voilà template."""
    bundle = template_dir() / "static" / FIGURE_BUNDLE
    if not bundle.is_file():
        raise CliError(f"rotorlab serve: the figure widget's JavaScript is missing ({bundle}); "
                       "build it with `npm ci && npm run build` in js/")
    return bundle


def figure_bundle_url() -> str:
    """The bundle's URL relative to the Voilà base URL, with a hash of its content.

    Voilà serves a template's ``static/`` files as ordinary files (ETag), and a ``?v=`` query
    makes them cacheable for good: the browser fetches plotly.js once, not once per figure
    and page view. The hash changes whenever the bundle does (its chunks' names carry their
    own hashes, which the entry names), so a cached copy is never stale. It is the hash Voilà
    itself puts in a template's static URLs (tornado's: SHA-512 of the content), so that the
    page's ``<link rel=modulepreload>`` (``resources.include_url``) and the kernels' import
    name the same URL and the browser fetches the module once.
    """
    digest = hashlib.sha512(figure_bundle().read_bytes()).hexdigest()
    return f"templates/{TEMPLATE_NAME}/static/{FIGURE_BUNDLE}?v={digest}"


# --------------------------------------------------------------------------- kernels

# Imported by Voilà by name, in the server process only (jupyter_server is far too heavy to
# import for ``rotorlab --version``).
KERNEL_MANAGER = "rotorlab._server.WarmKernelManager"
# How long Voilà waits for a cell's output (voila_command says why). Like the allowlist, also
# in the repository's jupyter_config.json, for the Voilà that Binder starts.
IOPUB_TIMEOUT_S = 120
# The JupyterLab extensions a page loads: the widget manager (controls), anywidget (the
# figures' front end is an anywidget module) and Voilà's own widget manager.
EXTENSION_ALLOWLIST = ("@jupyter-widgets/jupyterlab-manager", "anywidget",
                       "@voila-dashboards/widgets-manager8")
DEFAULT_WARM_KERNELS = 2
MAX_WARM_KERNELS = 64  # a class; each idle warm kernel holds ~165 MB


# --------------------------------------------------------------------------- serve


def claim_port(port: int) -> int:
    """Check that HOST:port is free (0 picks a free one) and return the port to use.

    SO_REUSEADDR mirrors what the server does, so a port left in TIME_WAIT by a server that
    just stopped counts as free while a listening one counts as busy.
    """
    if not 0 <= port <= 65535:
        raise CliError(f"rotorlab serve: port={port} is not a TCP port (0..65535)")
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            sock.bind((HOST, port))
        except OSError as exc:
            raise CliError(
                f"rotorlab serve: port {port} on {HOST} is busy ({exc.strerror}); "
                "pass --port N or --port 0 for a free one"
            ) from None
        return sock.getsockname()[1]


def voila_environment() -> dict[str, str]:
    """The server's environment (its kernels inherit it): the template on the Jupyter data
    path, the figure bundle's URL, numba's cache folder."""
    env = dict(os.environ)
    jupyter_path = [str(template_root())]
    env[FIGURE_BUNDLE_ENV] = figure_bundle_url()
    if env.get("JUPYTER_PATH"):
        jupyter_path.append(env["JUPYTER_PATH"])
    env["JUPYTER_PATH"] = os.pathsep.join(jupyter_path)
    if not env.get("NUMBA_CACHE_DIR"):
        env["NUMBA_CACHE_DIR"] = str(default_numba_cache_dir())
    return env


def voila_command(apps_dir: Path, port: int, cull_interval: int, cull_idle_timeout: int,
                  warm_kernels: int = DEFAULT_WARM_KERNELS):
    return [
        # Voilà with gzip and warm kernels (rotorlab._server)
        sys.executable, "-m", "rotorlab._server", str(apps_dir),
        "--no-browser",  # rotorlab opens the gallery itself, once the server answers
        f"--port={port}",
        "--Voila.port_retries=0",  # never drift to another port than the one printed
        f"--Voila.ip={HOST}",
        f"--template={TEMPLATE_NAME}",
        # A small pool of warm generic kernels serves every app (rotorlab._server), not
        # Voilà's preheating, which executes every notebook of the folder in its own kernel.
        f"--VoilaConfiguration.multi_kernel_manager_class={KERNEL_MANAGER}",
        f"--WarmKernelManager.warm_kernels={warm_kernels}",
        f"--MappingKernelManager.cull_interval={cull_interval}",
        f"--MappingKernelManager.cull_idle_timeout={cull_idle_timeout}",
        # Voilà runs the notebook through nbclient, which waits only 4 s after a cell's reply
        # for its output: with a class's pages starting kernels at once the output came later,
        # and the page had no app ("Timeout waiting for IOPub output", 19 of 25 pages)
        f"--VoilaExecutor.iopub_timeout={IOPUB_TIMEOUT_S}",
        # only the front-end extensions the apps use: each other one installed beside them
        # (plotly's 4.8 MB renderer of static figures, pygments' styles, whatever a user
        # added to the environment) would load on every page for nothing
        "--VoilaConfiguration.extension_allowlist=" + json.dumps(list(EXTENSION_ALLOWLIST)),
    ]  # fmt: skip


def open_when_listening(url: str, port: int, timeout_s: float = 120.0) -> None:
    """Open url in the default browser once something accepts connections on HOST:port."""

    def wait_then_open():
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            try:
                with socket.create_connection((HOST, port), timeout=1.0):
                    webbrowser.open(url)
                    return
            except OSError:
                time.sleep(0.25)

    threading.Thread(target=wait_then_open, daemon=True).start()


def start_compiling(env: dict[str, str]) -> subprocess.Popen | None:
    """Fill numba's cache with the simulation apps' kernels in one low-priority process
    (``rotorlab.ui._warm``: it returns at once when the cache is already filled)."""
    try:
        return subprocess.Popen(
            [sys.executable, "-m", "rotorlab.ui._warm"], env=env, stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL, preexec_fn=lambda: os.nice(10),
        )
    except OSError:  # no harm done: the first simulation app then compiles them itself
        return None


def run_until_stopped(command: list[str], env: dict[str, str]) -> int:
    """Run the server; on Ctrl-C or SIGTERM stop it and wait, so its kernels are shut down."""
    compiling = start_compiling(env)
    child = subprocess.Popen(command, env=env)

    def forward_sigterm(signum, frame):
        child.terminate()

    previous = signal.signal(signal.SIGTERM, forward_sigterm)
    try:
        while True:
            try:
                return child.wait()
            except KeyboardInterrupt:
                # The terminal sent SIGINT to the child too; give it time to shut kernels down.
                try:
                    return child.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    child.terminate()
    finally:
        signal.signal(signal.SIGTERM, previous)
        if child.poll() is None:
            child.kill()
        if compiling is not None and compiling.poll() is None:
            compiling.kill()


def check_culling(cull_interval: int, cull_idle_timeout: int) -> None:
    if cull_interval < 1 or cull_idle_timeout <= cull_interval:
        raise CliError(
            f"rotorlab serve: --cull-interval={cull_interval} --cull-idle-timeout="
            f"{cull_idle_timeout}: need 1 <= interval < idle timeout (a warm kernel "
            "handed to a page is safe from culling for the difference)"
        )


def cmd_serve(args: argparse.Namespace) -> int:
    check_culling(args.cull_interval, args.cull_idle_timeout)
    apps_dir = resolve_apps_dir(args.path)
    port = claim_port(args.port)
    env = voila_environment()
    base_url = f"http://{HOST}:{port}/"
    gallery = apps_dir / GALLERY_NOTEBOOK
    # the gallery as a plain page (rotorlab._server.GalleryHandler): no kernel, no widgets
    open_url = f"{base_url}{GALLERY_URL}" if gallery.is_file() else base_url
    print(f"rotorlab: serving {apps_dir} on port {port}: {base_url}", flush=True)
    print(f"rotorlab: open {open_url}  (Ctrl-C stops the server)", flush=True)
    if not args.no_browser:
        open_when_listening(open_url, port)
    if not 0 <= args.warm_kernels <= MAX_WARM_KERNELS:
        raise CliError(f"rotorlab serve: --warm-kernels={args.warm_kernels}: allowed 0.."
                       f"{MAX_WARM_KERNELS} (each idle warm kernel holds ~165 MB)")
    command = voila_command(apps_dir, port, args.cull_interval, args.cull_idle_timeout,
                            args.warm_kernels)
    return run_until_stopped(command, env)


def cmd_static_files(args: argparse.Namespace) -> int:
    """For a Voilà started otherwise (Binder: the notebook server's Voilà extension): print
    the Jupyter data folder holding the template and the figure bundle's URL, one a line."""
    print(template_root())
    print(figure_bundle_url())
    return 0


# --------------------------------------------------------------------------- bench

BENCH_DIR = Path("tests") / "benchmarks"


def load_script(path: Path):
    """Import a benchmark script by path (its folder is on sys.path, for ``_harness``)."""
    spec = importlib.util.spec_from_file_location(f"rotorlab_bench_{path.stem}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def run_benchmark(path: Path, quick: bool) -> list[dict]:
    main = load_script(path).main
    if "quick" in inspect.signature(main).parameters:
        return list(main(quick=quick))
    return list(main())


def error_row(path: Path, exc: BaseException) -> dict:
    return {
        "benchmark": f"{path.stem}: {type(exc).__name__}: {exc}",
        "rotorlab_s": None,
        "baseline": None,
        "baseline_s": None,
        "ratio": None,
        "target": None,
        "ok": False,
    }


def cmd_bench(args: argparse.Namespace) -> int:
    bench_dir = (Path.cwd() / BENCH_DIR).resolve()
    scripts = sorted(bench_dir.glob("bench_*.py"))
    if not scripts:
        raise CliError(f"rotorlab bench: no {BENCH_DIR}/bench_*.py here; run it from the repo")
    sys.path.insert(0, str(bench_dir))
    if args.load:  # the classroom load test instead of the benchmark table
        return load_script(bench_dir / "load_test.py").main(
            ["--students", *(str(n) for n in args.load)]
        )
    harness = load_script(bench_dir / "_harness.py")
    rows = []
    for script in scripts:
        print(f"rotorlab bench: {script.name} ...", file=sys.stderr, flush=True)
        try:
            rows.extend(run_benchmark(script, args.quick))
        except Exception as exc:  # one broken benchmark must not hide the others' rows
            rows.append(error_row(script, exc))
    print(harness.format_table(rows))
    return 0 if all(row.get("ok") for row in rows) else 1


# --------------------------------------------------------------------------- parser


def package_version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("rotorlab")
    except PackageNotFoundError:  # running from a source tree that was never installed
        return "unknown"


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="rotorlab", description="rotor–ball-bearing dynamics lab: apps and benchmarks"
    )
    parser.add_argument("--version", action="version", version=f"rotorlab {package_version()}")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    serve = commands.add_parser("serve", help="serve the app gallery with Voilà (offline)")
    serve.add_argument("path", nargs="?", metavar="PATH", help="folder of app notebooks")
    serve.add_argument("--port", type=int, default=DEFAULT_PORT, help="0 picks a free port")
    serve.add_argument("--no-browser", action="store_true", help="do not open a browser")
    serve.add_argument("--cull-interval", type=int, default=DEFAULT_CULL_INTERVAL_S,
                       metavar="S", help="seconds between checks for idle kernels")  # fmt: skip
    serve.add_argument("--cull-idle-timeout", type=int, default=DEFAULT_CULL_IDLE_TIMEOUT_S,
                       metavar="S", help="shut a kernel down after S idle seconds")  # fmt: skip
    serve.add_argument("--warm-kernels", type=int, default=DEFAULT_WARM_KERNELS, metavar="N",
                       help="kernels kept warm for new pages (default 2)")  # fmt: skip
    serve.set_defaults(func=cmd_serve)

    static = commands.add_parser(
        "static-files", help="prepare the apps' static files (for a Voilà started otherwise)")
    static.set_defaults(func=cmd_static_files)

    bench = commands.add_parser("bench", help="run tests/benchmarks/bench_*.py, print a table")
    bench.add_argument("--quick", action="store_true", help="fewer repeats (smoke run)")
    bench.add_argument("--load", type=int, nargs="+", metavar="N",
                       help="instead: the classroom load test, N students (≤ 60) each")  # fmt: skip
    bench.set_defaults(func=cmd_bench)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except CliError as exc:
        print(exc, file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":
    sys.exit(main())
