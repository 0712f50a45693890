"""numba's on-disk cache made safe for several processes at once.

numba saves a compiled specialisation by reading the function's index file, picking the
first free data-file number, writing the index and then the data, with no lock between
processes (numba issue #10128). Two processes compiling *different* specialisations of the
same kernel at the same moment (the defect app's kernels with defect arrays, the run-up's
without, say, each in its own Voilà kernel while ``rotorlab serve`` fills the cache) can
both pick ``.1.nbc``: the index then names one signature while the file holds the other's
machine code, and every process that loads it runs the wrong code (a hang or a crash, no
error). A cold cache on a classroom server hit exactly this.

:func:`lock_caches` gives each cached dispatcher an index file whose ``save`` holds an
exclusive ``flock`` on ``<index>.lock`` and whose ``load`` a shared one, so that a save
(index and data) is atomic for every rotorlab process and a load never sees an index
whose data file is still being written. Locks are taken only when numba touches the disk
(once per specialisation and process), never in a call that is already compiled. Where
``fcntl`` is missing (Windows) or the lock file cannot be opened, numba's own behaviour is
kept.
"""

from __future__ import annotations

import contextlib
import os

try:
    import fcntl
except ImportError:  # pragma: no cover - Windows: numba's unlocked cache as it is
    fcntl = None

from numba.core.caching import IndexDataCacheFile


@contextlib.contextmanager
def _flocked(index_path: str, mode: int):
    try:
        handle = open(index_path + ".lock", "a")  # noqa: SIM115 - closed in finally
    except OSError:  # an unwritable cache folder: numba falls back on its own
        yield
        return
    try:
        fcntl.flock(handle.fileno(), mode)
        yield
    finally:
        handle.close()  # closing releases the lock


class LockedIndexDataCacheFile(IndexDataCacheFile):
    """numba's index/data cache file with inter-process locks around save and load."""

    def save(self, key, data):
        os.makedirs(self._cache_path, exist_ok=True)
        with _flocked(self._index_path, fcntl.LOCK_EX):
            super().save(key, data)

    def load(self, key):
        if not os.path.isdir(self._cache_path):
            return None
        with _flocked(self._index_path, fcntl.LOCK_SH):
            return super().load(key)


def cache_file_of(dispatcher):
    """The index/data cache file of a numba dispatcher compiled with ``cache=True``, or None."""
    cache = getattr(dispatcher, "_cache", None)
    return getattr(cache, "_cache_file", None)


def lock_caches(namespace: dict) -> int:
    """Give every cached numba dispatcher in ``namespace`` (a module's ``globals()``) the
    locked cache file; returns how many were changed."""
    if fcntl is None:  # pragma: no cover - Windows
        return 0
    changed = 0
    for value in list(namespace.values()):
        cache_file = cache_file_of(value)
        if type(cache_file) is IndexDataCacheFile:
            cache_file.__class__ = LockedIndexDataCacheFile
            changed += 1
    return changed
