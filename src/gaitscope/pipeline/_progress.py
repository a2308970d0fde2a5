"""Progress reporting and cancellation for long computations."""

from __future__ import annotations

import threading
from collections.abc import Callable

from gaitscope.exceptions import CancelledError

#: ``progress(fraction, stage)`` with fraction in [0, 1] and a stage text such as
#: "Calibrating right shank".
ProgressCallback = Callable[[float, str], None]


class Progress:
    """Thread-safe stage counter that reports fractions and honours a cancel event."""

    def __init__(
        self, total: int, callback: ProgressCallback | None, cancel: threading.Event | None
    ) -> None:
        self._total = max(total, 1)
        self._done = 0
        self._callback = callback
        self._cancel = cancel
        self._lock = threading.Lock()

    def check(self) -> None:
        """Raise :class:`CancelledError` if cancellation was requested."""
        if self._cancel is not None and self._cancel.is_set():
            raise CancelledError("processing cancelled")

    def stage(self, text: str) -> None:
        """Announce a stage (checks for cancellation first)."""
        self.check()
        if self._callback is not None:
            with self._lock:
                self._callback(self._done / self._total, text)

    def advance(self, steps: int = 1) -> None:
        """Mark ``steps`` stages done."""
        with self._lock:
            self._done = min(self._done + steps, self._total)

    def finish(self, text: str = "Done") -> None:
        """Report completion."""
        if self._callback is not None:
            with self._lock:
                self._callback(1.0, text)
