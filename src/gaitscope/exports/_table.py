"""A table of signals on one time axis: what every data export writes."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gaitscope.exceptions import GaitScopeError


@dataclass(frozen=True)
class Column:
    """One exported signal: stable id, unit, values and a display label."""

    id: str
    unit: str
    values: NDArray[Any]
    label: str = ""


@dataclass(frozen=True)
class SignalTable:
    """Signals sharing the time axis ``time`` (seconds from the first sample).

    Attributes
    ----------
    time
        (N,) sample times in seconds.
    columns
        The signals, each (N,).
    metadata
        JSON-friendly description (source file, SHA-256, device, processing settings...).
    """

    time: NDArray[np.float64]
    columns: list[Column]
    metadata: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        n = self.time.shape[0]
        for c in self.columns:
            if c.values.shape != (n,):
                raise GaitScopeError(f"signal {c.id!r} has {c.values.shape} values for {n} times")
        ids = [c.id for c in self.columns]
        if len(set(ids)) != len(ids):
            raise GaitScopeError("each exported signal must appear once")
