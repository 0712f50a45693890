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

numba also judges a cached kernel fresh by its own source file alone, yet the machine code
it saves holds every kernel it calls (or inlines) from other files: with the kernels in
several modules, an edited contact law would leave the bearing kernel running the old one
from the cache. :func:`lock_caches` therefore also stamps each kernel's cache with the
size and modification time of every module of the package that the kernel's module uses
(their kernels, structures or the modules themselves, and what those use in turn), so
that a change to any of them recompiles it.
"""

from __future__ import annotations

import contextlib
import os
import sys
import types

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


#: the name under which :func:`lock_caches` records, in a module's namespace, the source
#: files its kernels' caches depend on
KERNEL_SOURCES = "__kernel_sources__"


def _defining_module(value) -> str | None:
    """The name of the module that defines ``value`` when it is a module, a numba
    dispatcher or a class (a structure a kernel takes), else None."""
    if isinstance(value, types.ModuleType):
        return value.__name__
    py_func = getattr(value, "py_func", None)
    if py_func is not None:
        return py_func.__module__
    if isinstance(value, type):
        return value.__module__
    return None


def kernel_sources(namespace: dict) -> tuple[str, ...]:
    """The source files (absolute paths, sorted) whose change must recompile the kernels of
    the module whose ``globals()`` is ``namespace``: its own file and those of every module
    of its top-level package that it uses, with what they use in turn (as recorded by
    their own :func:`lock_caches`)."""
    own = namespace["__name__"]
    package = own.partition(".")[0]
    sources = {os.path.abspath(namespace["__file__"])}
    for value in list(namespace.values()):
        name = _defining_module(value)
        if name is None or name == own or name.partition(".")[0] != package:
            continue
        module = sys.modules.get(name)
        if module is None or getattr(module, "__file__", None) is None:
            continue
        sources.update(getattr(module, KERNEL_SOURCES, (os.path.abspath(module.__file__),)))
    return tuple(sorted(sources))


def _stamp(paths, root: str) -> tuple:
    """(path relative to ``root``, modification time, size) of every file: what numba
    compares for its own source file, for all of them."""
    stamps = []
    for path in paths:
        st = os.stat(path)
        stamps.append((os.path.relpath(path, root), st.st_mtime, st.st_size))
    return tuple(stamps)


def lock_caches(namespace: dict) -> int:
    """Give every cached numba dispatcher in ``namespace`` (a module's ``globals()``) the
    locked cache file, and make the caches of those the module defines depend on every
    source file of :func:`kernel_sources` (recorded in the namespace as
    ``__kernel_sources__``); returns how many were locked."""
    sources = kernel_sources(namespace)
    namespace[KERNEL_SOURCES] = sources
    own = namespace["__name__"]
    depends = _stamp([p for p in sources if p != os.path.abspath(namespace["__file__"])],
                     os.path.dirname(os.path.abspath(namespace["__file__"])))
    changed = 0
    for value in list(namespace.values()):
        cache_file = cache_file_of(value)
        if cache_file is None:
            continue
        if depends and _defining_module(value) == own:
            # numba's own stamp of the defining file, then the files it depends on
            own_stamp = value._cache._impl.locator.get_source_stamp()
            cache_file._source_stamp = (own_stamp, depends)
        if fcntl is not None and type(cache_file) is IndexDataCacheFile:
            cache_file.__class__ = LockedIndexDataCacheFile
            changed += 1
    return changed
