"""No numba "llvm_lock" events in a one-shot command (each LLVM call then costs less).

numba registers two callbacks with llvmlite (``numba.core.base``) that run around every call
into LLVM: each makes an ``Event`` and broadcasts it to numba's listeners, which time the
LLVM lock for the compile metadata (``dispatcher.get_metadata()[...]["timers"]["llvm_lock"]``).
Loading a kernel from the cache calls LLVM hundreds of times (reading the cached module's
symbols): a 1-hour ``gaitscope process`` makes ≈ 4,400 such calls while its ≈ 24 cached kernels
load, most of them holding the GIL, and the events cost 0.03-0.05 s of its CPU. A command
that exits when done reads no compile timer; :func:`drop_llvm_lock_events` removes the two
callbacks for the rest of the process. The compiled code and every result are the same; only
the ``llvm_lock`` timer of a later compilation reads 0.
"""

from __future__ import annotations

#: Where numba defines the callbacks (``_initialize_llvm_lock_event``'s two closures).
_NUMBA_MODULE = "numba.core.base"
_NUMBA_FUNCTION = "_initialize_llvm_lock_event"


def numba_lock_callbacks() -> list[tuple[object, object]]:
    """numba's (acquire, release) callbacks registered with llvmlite's lock (none once
    dropped, or with an llvmlite whose lock keeps them otherwise)."""
    import numba.core.base  # noqa: F401  (registers them when first imported)
    from llvmlite.binding import ffi

    registered = getattr(getattr(getattr(ffi, "lib", None), "_lock", None), "_cblist", [])
    found = []
    for entry in list(registered):
        if not (isinstance(entry, tuple) and len(entry) == 2):  # another llvmlite: leave it
            return []
        acquire, release = entry
        if getattr(acquire, "__module__", None) == _NUMBA_MODULE and getattr(
            acquire, "__qualname__", ""
        ).startswith(_NUMBA_FUNCTION):
            found.append((acquire, release))
    return found


def drop_llvm_lock_events() -> int:
    """Unregister numba's LLVM-lock event callbacks; returns how many pairs were removed (0,
    and nothing changed, where llvmlite or numba keep them otherwise)."""
    try:
        from llvmlite.binding import ffi

        found = numba_lock_callbacks()
        for acquire, release in found:
            ffi.unregister_lock_callback(acquire, release)
    except Exception:  # an optimisation only: never a reason for the command to fail
        return 0
    return len(found)


__all__ = ["drop_llvm_lock_events", "numba_lock_callbacks"]
