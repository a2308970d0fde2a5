"""Quality flags attached to a recording when it is read."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any, Literal

FlagKind = Literal[
    "gap",
    "counter_wrap",
    "repeated_timestamp",
    "dead_channel",
    "saturation",
    "mag_spikes",
    "truncated",
    "dropped_values",
    "out_of_range",
    "header_field",
    "counter_backwards",
    "wrong_unit",
]


@dataclass(frozen=True)
class QualityFlag:
    """One quality finding: what, where, how many samples, and what was done about it.

    Attributes
    ----------
    kind
        Category (``gap``, ``counter_wrap``, ``repeated_timestamp``, ``dead_channel``,
        ``saturation``, ``mag_spikes``, ``truncated``, ``dropped_values``, ``out_of_range``
        (raw values the sensor cannot produce, set to NaN), ``header_field`` (an informative
        header field that was not valid and was ignored), ``counter_backwards`` (a sample
        counter that stepped back where no wrap explains it), ``wrong_unit`` (raw values that do
        not look like the unit the description gives: an accelerometer in g declared m/s²)).
    message
        One sentence for a person, saying what was found and what GaitScope did.
    unit, sensor, axes
        Where, when it concerns particular channels.
    count
        Number of samples or events concerned.
    samples
        Up to 20 example sample indices (0-based, on the recording's time grid).
    """

    kind: FlagKind
    message: str
    unit: str | None = None
    sensor: str | None = None
    axes: tuple[str, ...] = ()
    count: int = 0
    samples: tuple[int, ...] = field(default=())

    def to_dict(self) -> dict[str, Any]:
        """A JSON-friendly dict."""
        d = asdict(self)
        d["axes"] = list(self.axes)
        d["samples"] = list(self.samples)
        return d
