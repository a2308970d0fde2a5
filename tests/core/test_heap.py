"""``gaitscope._heap.keep_freed_memory``: a freed array's memory, already faulted in, is the
next array's — on the same thread or another — instead of being unmapped and faulted in
anew. Each check runs in a fresh interpreter (the setting is process-wide); page faults are
counted per thread (``RUSAGE_THREAD``), with NumPy's huge-page advice off so that a page is
4 KiB."""

from __future__ import annotations

import os
import resource
import subprocess
import sys

import pytest

from gaitscope._heap import _glibc

pytestmark = pytest.mark.skipif(
    not (_glibc() is not None and hasattr(resource, "RUSAGE_THREAD")),
    reason="glibc's malloc and per-thread page-fault counts (Linux) only",
)

#: ``remade_array_faults(where)``: a 24 MB float64 array (a one-hour (N, 4) quaternion series)
#: made, freed and made again, on the same thread as the first or on another; the second
#: array's page faults.
REMADE_ARRAY_FAULTS = """
import resource, threading
import numpy as np

def _faults():
    return resource.getrusage(resource.RUSAGE_THREAD).ru_minflt

def remade_array_faults(where):
    def first():
        a = np.ones(3_000_000)
        del a
    def second(out):
        before = _faults()
        b = np.ones(3_000_000)
        out.append(_faults() - before)
    out = []
    if where == "same thread":
        first()
        second(out)
    else:
        for job, args in ((first, ()), (second, (out,))):
            t = threading.Thread(target=job, args=args)
            t.start()
            t.join()
    return out[0]
"""

#: Prints whether the setting was taken and the remade array's page faults.
REMAKE = (
    REMADE_ARRAY_FAULTS
    + """
import sys
from gaitscope._heap import keep_freed_memory
kept = keep_freed_memory() if sys.argv[1] == "keep" else None
print(kept, remade_array_faults(sys.argv[2]))
"""
)

#: Whether this system can tell: glibc's malloc and per-thread page-fault counts.
MEASURABLE = _glibc() is not None and hasattr(resource, "RUSAGE_THREAD")

#: Pages of 24 MB.
PAGES = 3_000_000 * 8 // 4096


def remake(setting: str, where: str) -> tuple[str, int]:
    environ = {**os.environ, "NUMPY_MADVISE_HUGEPAGE": "0"}
    proc = subprocess.run(
        [sys.executable, "-c", REMAKE, setting, where],
        capture_output=True, text=True, timeout=120, env=environ,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    kept, faults = proc.stdout.split()
    return kept, int(faults)


@pytest.mark.parametrize("where", ["same thread", "another thread"])
def test_a_freed_arrays_memory_is_the_next_arrays(where: str) -> None:
    kept, faults = remake("keep", where)
    assert kept == "True"
    assert faults < PAGES // 20  # a few pages of bookkeeping, not the array's 5,859


@pytest.mark.parametrize("where", ["same thread", "another thread"])
def test_by_default_the_next_array_is_faulted_in_anew(where: str) -> None:
    """What the setting changes: glibc's default maps the first 24 MB array on its own and
    unmaps it when freed; the next comes from a heap (this thread's, or the other thread's
    own arena), whose pages are new."""
    kept, faults = remake("default", where)
    assert kept == "None"
    assert faults > PAGES * 9 // 10
