"""numba's on-disk cache shared by several processes (rotorlab.sim._cache_lock).

numba's own save (read the index, take the first free data-file number, write index and
data) is not atomic across processes: two processes saving different specialisations of a
kernel at once can leave an index whose entry names the other's machine code (numba issue
#10128). A classroom server's kernels compile the defect and run-up apps' specialisations
of the same kernels at the same moment on a cold cache; one of them then hung with no error.
These tests check the lock that rotorlab puts around numba's cache, on a toy kernel in a
temporary module and cache folder, each process a fresh Python.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
import time

import numba
import pytest

from rotorlab.sim import _kernels
from rotorlab.sim._cache_lock import LockedIndexDataCacheFile, cache_file_of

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


def test_every_rotorlab_kernel_saves_and_loads_under_the_lock():
    dispatchers = [v for v in vars(_kernels).values()
                   if isinstance(v, numba.core.registry.CPUDispatcher)]
    assert len(dispatchers) >= 20, "the kernels module lost its kernels?"
    unlocked = [d.__name__ for d in dispatchers
                if not isinstance(cache_file_of(d), LockedIndexDataCacheFile)]
    assert not unlocked, f"kernels whose numba cache is not locked: {unlocked}"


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
