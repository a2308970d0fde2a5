"""A table of signals on one time axis: what every data export writes."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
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

    def with_float32(self) -> SignalTable:
        """This table, its float64 signals to be stored as float32 (the time axis stays float64).

        float32 keeps 24 significant bits: 256 steps within one count of a 16-bit converter,
        0.0001° on an angle of 1000°. Integer and boolean signals are unchanged. Nothing is
        copied here: writers convert slice by slice (:meth:`stored`).
        """
        return replace(self, metadata={**self.metadata, "float_precision": "float32"})

    @property
    def float32(self) -> bool:
        """Whether writers store the float64 signals as float32 (the metadata says so)."""
        return bool(self.metadata.get("float_precision") == "float32")

    def stored(self, column: Column, start: int = 0, stop: int | None = None) -> NDArray[Any]:
        """Samples ``start:stop`` of ``column`` in their storage type (a new array if converted)."""
        values = column.values[start:stop]
        if self.float32 and values.dtype == np.float64:
            return values.astype(np.float32)
        return values
