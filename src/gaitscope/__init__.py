"""GaitScope: gait analysis with body-worn inertial sensors.

>>> import gaitscope
>>> rec = gaitscope.read("GaitWatch_1301_030214_1110.mat")   # doctest: +SKIP
>>> result = gaitscope.process(rec)                          # doctest: +SKIP
>>> result.signal("right_shank/pitch/kf").name               # doctest: +SKIP
'Pitch-KF-Right Shank'

The public names load on first use (PEP 562): ``import gaitscope`` (and so every
``gaitscope.<subpackage>``) costs no numba, SciPy or orientation import, so ``gaitscope
--help`` starts in the time Python and typer take. Importing it first chooses numba's kernel
cache folder (:mod:`gaitscope._numba_cache`), before any kernel module is loaded, and lets
numba's start skip importing ``scipy.linalg`` (:mod:`gaitscope._numba_blas`) and its cached
kernels load without starting its compiler (:mod:`gaitscope._numba_cached_load`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from gaitscope import _numba_blas, _numba_cache, _numba_cached_load
from gaitscope._lazy import lazy_exports
from gaitscope._version import __version__

_numba_blas.install()
_numba_cached_load.install()
_numba_cache.configure()  # last: its finder goes first, to choose the folder before numba loads

if TYPE_CHECKING:
    from gaitscope.exceptions import GaitScopeError
    from gaitscope.pipeline import ProcessingConfig, Result, process
    from gaitscope.readers import read
    from gaitscope.recording import Recording

#: Where each public name lives.
_EXPORTS = {
    "GaitScopeError": "gaitscope.exceptions",
    "ProcessingConfig": "gaitscope.pipeline",
    "Result": "gaitscope.pipeline",
    "process": "gaitscope.pipeline",
    "read": "gaitscope.readers",
    "Recording": "gaitscope.recording",
}


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)


__all__ = [
    "GaitScopeError",
    "ProcessingConfig",
    "Recording",
    "Result",
    "__version__",
    "process",
    "read",
]
