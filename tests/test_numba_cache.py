"""numba's on-disk cache shared by several processes (rotorlab.sim._cache_lock).

numba's own save (read the index, take the first free data-file number, write index and
data) is not atomic across processes: two processes saving different specialisations of a
kernel at once can leave an index whose entry names the other's machine code (numba issue
#10128). A classroom server's kernels compile the defect and run-up apps' specialisations
of the same kernels at the same moment on a cold cache; one of them then hung with no error.
These tests check the lock that rotorlab puts around numba's cache, on a toy kernel in a
temporary module and cache folder, each process a fresh Python; and that a kernel's cache
goes stale when a module it calls into changes (numba itself watches only the kernel's own
file, yet saves the machine code of everything it calls).
"""

from __future__ import annotations

import importlib
import os
import pkgutil
import subprocess
import sys
import textwrap
import time

import numba
import pytest

import rotorlab.sim
from rotorlab.sim._cache_lock import KERNEL_SOURCES, LockedIndexDataCacheFile, cache_file_of

fcntl = pytest.importorskip("fcntl")

TOY_MODULE = """\
from numba import njit

@njit(cache=True)
def affine(x):
    return x * 3 + 1
"""

# a child: import the toy module, lock its cache, compile one specialisation
CHILD = """\
import os, sys, time
sys.path.insert(0, {folder!r})
import numpy as np
from numba import njit
import toy
from rotorlab.sim._cache_lock import cache_file_of, lock_caches
lock_caches(vars(toy))

@njit  # not cached: compiling it first warms numba up, so the toy compiles in milliseconds
def warm(x):
    return x + 1
warm(1.0)
print(cache_file_of(toy.affine)._index_path, flush=True)
go = {go!r}
while go and not os.path.exists(go):
    time.sleep(0.001)
if go is None:
    sys.stdin.readline()
value = {{"int": np.int64(5), "float": 5.0, "complex": 5.0 + 2.0j,
          "array": np.arange(3.0), "int32": np.int32(5)}}[{kind!r}]
toy.affine(value)
print("done", flush=True)
"""

KINDS = ["int", "float", "complex", "array", "int32"]


def child(tmp_path, kind: str, *, go: str | None = None):
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    code = CHILD.format(folder=str(tmp_path), go=go, kind=kind)
    return subprocess.Popen([sys.executable, "-c", code], env=env, text=True,
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE)


@pytest.fixture
def toy(tmp_path):
    (tmp_path / "toy.py").write_text(TOY_MODULE)
    return tmp_path


def kernel_modules() -> dict:
    """Every module of rotorlab.sim that defines a numba dispatcher: {name: (module, its
    dispatchers)}."""
    found = {}
    for info in pkgutil.iter_modules(rotorlab.sim.__path__):
        module = importlib.import_module(f"{rotorlab.sim.__name__}.{info.name}")
        own = [v for v in vars(module).values()
               if isinstance(v, numba.core.registry.CPUDispatcher)
               and v.py_func.__module__ == module.__name__]
        if own:
            found[module.__name__] = (module, own)
    return found


def test_every_rotorlab_kernel_saves_and_loads_under_the_lock():
    modules = kernel_modules()
    assert {"rotorlab.sim._contact", "rotorlab.sim._integrate", "rotorlab.sim._bearing_kernel",
            "rotorlab.sim._rotor_kernel"} <= set(modules), "a kernel module lost its kernels?"
    dispatchers = [d for _, own in modules.values() for d in own]
    assert len(dispatchers) >= 20, "the kernel modules lost their kernels?"
    unlocked = [f"{d.py_func.__module__}.{d.__name__}" for d in dispatchers
                if not isinstance(cache_file_of(d), LockedIndexDataCacheFile)]
    assert not unlocked, f"kernels whose numba cache is not locked: {unlocked}"


def test_every_rotorlab_kernel_cache_depends_on_the_modules_it_uses():
    # the bearing kernel's cache holds the contact law's machine code: it must go stale
    # when _contact.py (or the structures' _params.py) changes, not only its own file
    modules = kernel_modules()
    for name, (module, own) in modules.items():
        sources = set(getattr(module, KERNEL_SOURCES))
        assert os.path.abspath(module.__file__) in sources, name
        for value in vars(module).values():
            other = getattr(value, "py_func", None)
            if other is not None and other.__module__ in modules and other.__module__ != name:
                used = modules[other.__module__][0]
                assert set(getattr(used, KERNEL_SOURCES)) <= sources, (name, used.__name__)
        for d in own:
            stamp = cache_file_of(d)._source_stamp
            if len(sources) > 1:
                named = {path for path, _, _ in stamp[1]}
                assert len(named) == len(sources) - 1, (name, d.__name__, stamp)
    kernel = modules["rotorlab.sim._bearing_kernel"][0]
    files = {os.path.basename(p) for p in getattr(kernel, KERNEL_SOURCES)}
    assert {"_bearing_kernel.py", "_contact.py", "_integrate.py", "_params.py"} <= files


CALLEE = """\
from numba import njit
from rotorlab.sim._cache_lock import lock_caches

@njit(cache=True)
def scale(x):
    return x * {factor}

lock_caches(globals())
"""

CALLER = """\
from numba import njit
from rotorlab.sim._cache_lock import lock_caches
from .callee import scale

@njit(cache=True)
def affine(x):
    return scale(x) + 1

lock_caches(globals())
"""


def test_a_change_to_a_called_module_recompiles_its_callers(tmp_path):
    """A kernel calling into another module of its package, compiled and cached; the other
    module then changes: a fresh process runs the new code (numba alone would load the
    caller's stale machine code: 7 instead of 61), and an unchanged one loads from the
    cache."""
    package = tmp_path / "toypkg"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "caller.py").write_text(CALLER)
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    code = textwrap.dedent(f"""\
        import sys
        sys.path.insert(0, {str(tmp_path)!r})
        from toypkg.caller import affine
        print(affine(2.0), sum(affine.stats.cache_hits.values()))
        """)

    def run():
        done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                              text=True, timeout=120)
        assert done.returncode == 0, done.stderr
        value, hits = done.stdout.split()
        return float(value), int(hits)

    (package / "callee.py").write_text(CALLEE.format(factor=3))
    assert run() == (7.0, 0)  # compiled and saved
    assert run() == (7.0, 1)  # loaded from the cache
    (package / "callee.py").write_text(CALLEE.format(factor=30))
    assert run() == (61.0, 0)  # the callee changed: compiled again


def test_a_save_waits_for_the_lock(toy):
    """While another process holds the index's lock, a process that must compile neither
    loads nor saves; it finishes once the lock is released."""
    proc = child(toy, "float")
    try:
        index_path = proc.stdout.readline().strip()
        assert index_path.endswith(".nbi"), index_path
        os.makedirs(os.path.dirname(index_path), exist_ok=True)
        with open(index_path + ".lock", "a") as handle:
            fcntl.flock(handle.fileno(), fcntl.LOCK_EX)
            proc.stdin.write("go\n")
            proc.stdin.flush()
            # warm-up done, the toy compiles in ~0.1 s: 2 s is 20× that
            time.sleep(2.0)
            assert proc.poll() is None, "the child finished while the lock was held"
            assert not os.path.exists(index_path), "the child saved while the lock was held"
        assert proc.stdout.readline().strip() == "done"
        assert proc.wait(timeout=60) == 0
        assert os.path.exists(index_path)
    finally:
        proc.kill()
        proc.wait()


def test_concurrent_specialisations_all_load_back(toy):
    """Five processes save five specialisations of one kernel at the same moment; a fresh
    process then loads every one of them from the cache (no recompilation) and computes
    right with each: one index entry per signature, each naming its own data file. (With
    the lock left out, 1 run in 4 here lost a specialisation.)"""
    go = str(toy / "go")
    procs = [child(toy, kind, go=go) for kind in KINDS]
    try:
        for proc in procs:
            proc.stdout.readline()  # each is warmed up and waits for the go file
        open(go, "w").close()
        for proc in procs:
            assert proc.stdout.readline().strip() == "done"
            assert proc.wait(timeout=60) == 0
    finally:
        for proc in procs:
            proc.kill()
            proc.wait()

    check = textwrap.dedent(f"""\
        import sys
        sys.path.insert(0, {str(toy)!r})
        import numpy as np
        import toy
        assert toy.affine(np.int64(5)) == 16
        assert toy.affine(5.0) == 16.0
        assert toy.affine(5.0 + 2.0j) == 16.0 + 6.0j
        assert list(toy.affine(np.arange(3.0))) == [1.0, 4.0, 7.0]
        assert toy.affine(np.int32(5)) == 16
        stats = toy.affine.stats
        assert sum(stats.cache_misses.values()) == 0, stats
        assert sum(stats.cache_hits.values()) == 5, stats
        """)
    env = {**os.environ, "NUMBA_CACHE_DIR": str(toy / "cache")}
    done = subprocess.run([sys.executable, "-c", check], env=env, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
