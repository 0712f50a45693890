"""Compile the simulation apps' numba kernels into the cache, once per machine:
``python -m rotorlab.ui._warm``.

numba compiles a kernel the first time a process calls it (~10–30 s on a small machine for
the run-up's kernel) and caches the machine code in ``NUMBA_CACHE_DIR``; every later process
loads it in about a second. ``rotorlab serve`` runs this once in one low-priority process
when the cache has not been filled for this version of rotorlab and numba, instead of letting
the first page views of the defect and run-up apps compile it, each in its own kernel, while
a student waits. Building each simulation app once runs exactly the kernels (and their
specialisations) the apps use.
"""

from __future__ import annotations

import hashlib
import os
import sys
from pathlib import Path


def marker_path() -> Path | None:
    """The file that says the cache holds this rotorlab's and numba's kernels, or None when
    no cache folder is set (numba then caches beside the package)."""
    cache = os.environ.get("NUMBA_CACHE_DIR")
    if not cache:
        return None
    from importlib.metadata import version

    stamp = f"{version('rotorlab')}-{version('numba')}-{sys.version_info[:2]}"
    digest = hashlib.sha1(stamp.encode()).hexdigest()[:12]
    return Path(cache) / f".rotorlab-compiled-{digest}"


def compile_simulation_apps() -> None:
    from rotorlab.ui import DefectSpectraApp, RunupApp

    for app in (DefectSpectraApp, RunupApp):
        app()  # the first run, with the defaults, in this process


def main() -> int:
    marker = marker_path()
    if marker is not None and marker.exists():
        return 0
    compile_simulation_apps()
    if marker is not None:
        marker.touch()
    return 0


if __name__ == "__main__":
    sys.exit(main())
