"""The `rotorlab` console script, without a browser: errors, version, template, import."""

from __future__ import annotations

import json
import os
import shutil
import socket
import stat
import subprocess
import sys
from importlib.metadata import entry_points
from pathlib import Path

import pytest

import rotorlab
from rotorlab import cli

PACKAGE_DIR = Path(rotorlab.__file__).resolve().parent


def run_cli(*args: str, **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "rotorlab.cli", *args],
        capture_output=True, text=True, timeout=60, **kwargs,
    )  # fmt: skip


def assert_one_line_error(result: subprocess.CompletedProcess, *fragments: str) -> None:
    assert result.returncode == 2, result
    assert result.stdout == ""
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, f"expected one line on stderr, got: {result.stderr!r}"
    assert "Traceback" not in result.stderr
    for fragment in fragments:
        assert fragment in lines[0]


def test_serve_missing_folder_exits_2_with_one_line():
    result = run_cli("serve", "/nonexistent/apps", "--no-browser")
    assert_one_line_error(result, "/nonexistent/apps")


def test_serve_busy_port_exits_2_with_one_line(tmp_path):
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        result = run_cli("serve", str(tmp_path), "--port", str(port), "--no-browser")
    assert_one_line_error(result, str(port), "busy")


def test_serve_rejects_culling_that_could_kill_a_fresh_kernel(tmp_path):
    result = run_cli("serve", str(tmp_path), "--cull-interval", "60", "--cull-idle-timeout", "60")
    assert_one_line_error(result, "--cull-idle-timeout")


def test_claim_port_zero_picks_a_free_port():
    port = cli.claim_port(0)
    assert 1024 <= port <= 65535
    cli.claim_port(port)  # nothing listens there: claiming it again works


def test_version_matches_the_package():
    result = run_cli("--version")
    assert result.returncode == 0, result
    assert result.stdout.strip() == f"rotorlab {rotorlab.__version__}"


def test_console_script_points_at_main():
    (script,) = entry_points(group="console_scripts", name="rotorlab")
    assert script.value == "rotorlab.cli:main"


def test_cli_imports_nothing_heavy():
    """`rotorlab --version` must stay fast: the CLI module imports only the standard library
    (Voilà and jupyter_server load in the server's own process)."""
    code = "import sys, rotorlab.cli; print(sorted(m for m in sys.modules if m.split('.')[0] in "
    code += "{'voila', 'jupyter_server', 'tornado', 'plotly', 'ipywidgets', 'numba'}))"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[]"


def test_voila_template_ships_with_the_installed_package():
    folder = cli.template_dir()
    assert folder == PACKAGE_DIR / "templates" / "voila" / "templates" / "rotorlab"
    assert json.loads((folder / "conf.json").read_text()) == {"base_template": "lab"}
    index = (folder / "index.html.j2").read_text()
    assert "extends 'voila/templates/lab/index.html.j2'" in index
    for template in folder.iterdir():
        if template.is_dir():  # static/: the figure widget's JavaScript (tests/test_delivery)
            continue
        text = template.read_text()
        # the point of the template: nothing fetched from a CDN (comments may name them)
        assert 'href="http' not in text and 'src="http' not in text, template.name


def test_serve_puts_the_template_on_the_jupyter_path(monkeypatch):
    monkeypatch.setenv("JUPYTER_PATH", "/somewhere/else")
    monkeypatch.setenv("NUMBA_CACHE_DIR", "/tmp/keep-this")
    env = cli.voila_environment()
    assert env["JUPYTER_PATH"].split(os.pathsep) == [str(cli.template_root()), "/somewhere/else"]
    # the figure widget is a static file of the template, its content's hash in the URL
    assert env[cli.FIGURE_BUNDLE_ENV] == cli.figure_bundle_url()
    assert env[cli.FIGURE_BUNDLE_ENV].startswith(
        "templates/rotorlab/static/figure/figure-widget.js?v=")
    assert env["NUMBA_CACHE_DIR"] == "/tmp/keep-this"


def test_serve_command_binds_localhost_with_rotorlab_template_and_culling(tmp_path):
    command = cli.voila_command(tmp_path, 8123, cull_interval=7, cull_idle_timeout=70)
    assert command[:3] == [sys.executable, "-m", "rotorlab._server"]
    for flag in ("--Voila.ip=127.0.0.1", "--port=8123", "--template=rotorlab",
                 "--WarmKernelManager.warm_kernels=2", "--VoilaExecutor.iopub_timeout=120",
                 "--VoilaConfiguration.extension_allowlist="
                 + json.dumps(list(cli.EXTENSION_ALLOWLIST)),
                 "--MappingKernelManager.cull_interval=7",
                 "--MappingKernelManager.cull_idle_timeout=70", "--no-browser"):  # fmt: skip
        assert flag in command


# --------------------------------------------------------------------------- numba cache


def read_only_copy_of_package(root: Path) -> Path:
    """The package copied under root with no writable place for numba's in-tree cache.

    Every `__pycache__` is a plain file, so creating the cache folder fails even for root
    (who ignores permission bits); the files are made read-only as well.
    """
    site = root / "site"
    shutil.copytree(PACKAGE_DIR, site / "rotorlab",
                    ignore=shutil.ignore_patterns("__pycache__", "*.nbi", "*.nbc"))  # fmt: skip
    for folder in [site / "rotorlab", *(p for p in (site / "rotorlab").rglob("*") if p.is_dir())]:
        (folder / "__pycache__").write_text("not a folder\n")
    for path in site.rglob("*"):
        path.chmod(path.stat().st_mode & ~(stat.S_IWUSR | stat.S_IWGRP | stat.S_IWOTH))
    return site


def jitted_modules(site: Path) -> list[str]:
    modules = []
    for path in sorted((site / "rotorlab").rglob("*.py")):
        if "cache=True" in path.read_text():
            parts = path.relative_to(site).with_suffix("").parts
            modules.append(".".join(parts[:-1] if parts[-1] == "__init__" else parts))
    return modules


def import_in_locked_down_process(tmp_path: Path, numba_cache_dir: str | None):
    site = read_only_copy_of_package(tmp_path)
    modules = ["rotorlab", *jitted_modules(site)]
    unwritable_home = tmp_path / "home-is-a-file"  # HOME/.cache cannot be created, even by root
    unwritable_home.write_text("")
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "XDG_CACHE_HOME")}
    env.update(HOME=str(unwritable_home), XDG_CACHE_HOME=str(unwritable_home / ".cache"),
               PYTHONPATH=str(site), PYTHONDONTWRITEBYTECODE="1")  # fmt: skip
    if numba_cache_dir is not None:
        env["NUMBA_CACHE_DIR"] = numba_cache_dir
    code = (
        "import importlib, rotorlab\n"
        f"assert rotorlab.__file__.startswith({str(site)!r}), rotorlab.__file__\n"
        f"for name in {modules!r}: importlib.import_module(name)\n"
        "print('ok')\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            env=env, cwd=tmp_path, timeout=300)  # fmt: skip
    return result, modules


def make_writable(root: Path) -> None:
    for path in root.rglob("*"):
        path.chmod(path.stat().st_mode | stat.S_IWUSR)


def test_import_works_read_only_with_unwritable_home_when_numba_cache_dir_is_set(tmp_path):
    cache = tmp_path / "numba-cache"
    cache.mkdir()
    try:
        result, _ = import_in_locked_down_process(tmp_path, str(cache))
    finally:
        make_writable(tmp_path)  # so pytest can clean tmp_path up
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "ok"


def test_without_numba_cache_dir_the_locked_down_import_fails(tmp_path):
    """The control: it is NUMBA_CACHE_DIR that makes the import above work."""
    try:
        result, modules = import_in_locked_down_process(tmp_path, None)
    finally:
        make_writable(tmp_path)
    if modules == ["rotorlab"]:
        pytest.skip("no @njit(cache=True) function in the package yet")
    assert result.returncode != 0
    assert "cannot cache function" in result.stderr
