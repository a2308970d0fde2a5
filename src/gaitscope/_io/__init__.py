"""Atomic file writing: a file is either fully written or untouched.

:func:`atomic_path` yields a hidden temporary file beside the target
(``.NAME.xxxxxxxx.gaitscope.tmp``); the caller writes it, and on success it is flushed to the
disk (``fsync``), renamed over the target and the folder's entry flushed too, so neither a
crash nor a power cut leaves a half-written file under the target's name. The writer holds
a lock on its temporary file while it lives (an open-file-description lock where Linux has
them: it survives the writing libraries opening and closing the file, and does not clash with
HDF5's own ``flock``; a POSIX lock elsewhere); a process killed mid-write
(SIGKILL, power cut) leaves its temporary file behind, unlocked, and the next write into the
same folder removes it (:func:`remove_stale_temporaries`: only files of that pattern, not
locked by a live writer, untouched for :data:`STALE_AFTER_S`).

Ctrl-C stops a write and leaves nothing, even inside libraries that swallow it (h5py runs
Python callbacks from C, where a KeyboardInterrupt is printed and dropped): while the main
thread writes, SIGINT is also recorded, and a recorded interrupt is raised again before the
rename (:func:`interrupts_recorded`), or sooner by writers that call
:func:`raise_if_interrupted` between the library's calls.

Every refusal of the system (a read-only or missing folder, a parent that is a file, a name
longer than the file system allows, a full disk) is a :class:`~gaitscope.exceptions.OutputError`
naming the path: one message for the user, never a traceback.
"""

from gaitscope._io._atomic import (
    atomic_path,
    write_bytes_atomic,
    write_text_atomic,
    write_whole_atomic,
)
from gaitscope._io._checks import check_output, check_target, refuse_overwriting_inputs
from gaitscope._io._interrupts import raise_if_interrupted
from gaitscope._io._temporaries import STALE_AFTER_S, TEMP_SUFFIX, remove_stale_temporaries
from gaitscope._io._user_dirs import user_data_dir

__all__ = [
    "STALE_AFTER_S",
    "TEMP_SUFFIX",
    "atomic_path",
    "check_output",
    "check_target",
    "raise_if_interrupted",
    "refuse_overwriting_inputs",
    "remove_stale_temporaries",
    "user_data_dir",
    "write_bytes_atomic",
    "write_text_atomic",
    "write_whole_atomic",
]
