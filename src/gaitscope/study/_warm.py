"""Warming a study's workers once, when its run starts, instead of in its first recordings.

A fresh worker process pays, in the first task it runs, ≈ 0.9–1.3 s of CPU beyond a warm
one: the imports of the processing and gait layers, of pandas (pyarrow's NumPy conversion
imports it) and of numba (≈ 0.4 s), then each numba kernel loaded from the cache at its
first call (the rest). :func:`warm_workers` runs :func:`warm_up_worker` on every worker at
once (``client.run``) before the tasks are submitted, so that the imports are counted in the
run, not in the first recording's ``seconds``, and a worker that cannot run GaitScope at all
(not installed, another version) is one clear error before any work instead of a failure
per recording. On workers already warm it costs a round trip. The kernels still load in the
first recording: loading them needs their argument types, which only a recording gives.
"""

from __future__ import annotations

import time
from typing import Any

from gaitscope._version import __version__
from gaitscope.study._file import StudyError
from gaitscope.study._scheduler import within


def warm_up_worker() -> dict[str, Any]:
    """Import what a task needs (run on a worker); returns its GaitScope version and the
    seconds it took."""
    t0 = time.perf_counter()
    import numba  # noqa: F401  (its compiler: the kernels load from its cache)
    import numpy as np
    import pyarrow as pa
    import pyarrow.parquet

    import gaitscope.exports
    import gaitscope.gait
    import gaitscope.pipeline
    import gaitscope.readers  # noqa: F401

    pa.array(np.zeros(1))  # pyarrow's NumPy conversion (imports pandas where installed)
    return {"gaitscope": __version__, "seconds": time.perf_counter() - t0}


def warm_workers(client: Any) -> dict[str, float]:
    """Run :func:`warm_up_worker` on every worker of ``client``; seconds per worker.

    Raises
    ------
    StudyError
        Naming the workers that could not (the error, or their other GaitScope version), or
        the scheduler when the answers did not come within
        :data:`~gaitscope.study._scheduler.ANSWER_TIMEOUT_S`.
    """
    answers = within(client, "warming its workers", client.run, warm_up_worker, on_error="return")
    problems = []
    for worker, answer in sorted(answers.items()):
        if isinstance(answer, BaseException):
            problems.append(f"{worker}: {type(answer).__name__}: {answer}")
        elif answer.get("gaitscope") != __version__:
            problems.append(
                f"{worker}: runs GaitScope {answer.get('gaitscope')}, this machine {__version__}"
            )
    if problems:
        raise StudyError(
            "the Dask workers cannot run this study (install the same GaitScope on every "
            "worker): " + "; ".join(problems)
        )
    return {worker: float(answer["seconds"]) for worker, answer in answers.items()}
