"""Freed memory kept for the next array in a one-shot command (glibc's ``malloc`` tuned).

By default glibc's ``malloc`` gives an allocation of 128 KiB or more (raised up to 32 MiB as
such blocks are freed) a mapping of its own, unmapped when it is freed; gives each thread that
allocates an arena (a heap) of its own; and returns a heap's free top to the system past a
threshold. NumPy's arrays and numba's kernel outputs are such blocks: ``gaitscope process``
of a one-hour recording makes and frees many 5.8-23 MB arrays on two worker threads, each new
one's pages faulted in (and zeroed) anew, each unmapping a TLB flush on the other cores
running its threads. :func:`keep_freed_memory` makes every thread allocate from the one main
heap, serves blocks up to 32 MiB (glibc's limit for the setting) from it and never shrinks
it, so a freed array's memory, already faulted in, is what the next array of any thread
gets: on the project's 2-core VM, ≈ 45,000 fewer page faults (of 208,000-217,000) and
0.1-0.25 s less CPU for that command. The heap is the system's again when the process ends
(at once: the console script does not tear its objects down). Values and files are the
same; only where the bytes live changes.

Called by the commands that read a recording once and exit — only in a process that ends
with them (:class:`gaitscope.cli._app.OneShot`: the console script, not ``run()`` in a
longer-lived process) — for the rest of the process, before their worker threads start (a
thread that allocated before keeps its own arena). A C library without ``mallopt`` (musl,
macOS, Windows) is left as it is.
"""

from __future__ import annotations

import ctypes
import os

#: ``mallopt`` parameters (glibc's malloc.h).
M_TRIM_THRESHOLD = -1
M_MMAP_THRESHOLD = -3
M_ARENA_MAX = -8
#: The largest block glibc serves from a heap on 64-bit systems (HEAP_MAX_SIZE / 2).
LARGEST_HEAP_BLOCK = 32 << 20
#: Free top of the heap kept, in bytes (never trimmed while the process runs).
KEEP_FREE_TOP = (1 << 31) - 1


def _glibc() -> ctypes.CDLL | None:
    try:
        os.confstr("CS_GNU_LIBC_VERSION")  # raises where the C library is not glibc
        libc = ctypes.CDLL(None)
        libc.mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
        libc.mallopt.restype = ctypes.c_int
    except (AttributeError, OSError, ValueError):
        return None
    return libc


def keep_freed_memory() -> bool:
    """One heap for every thread, blocks up to 32 MiB served from it, its free top never
    returned to the system: freed arrays' memory is reused. Returns whether glibc took all
    three settings (False where the C library is not glibc)."""
    libc = _glibc()
    if libc is None:
        return False
    settings = ((M_ARENA_MAX, 1), (M_MMAP_THRESHOLD, LARGEST_HEAP_BLOCK),
                (M_TRIM_THRESHOLD, KEEP_FREE_TOP))  # fmt: skip
    taken = [libc.mallopt(param, value) == 1 for param, value in settings]  # each one tried
    return all(taken)


__all__ = ["keep_freed_memory"]
