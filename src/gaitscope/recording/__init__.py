"""The recording model: what a reader returns.

A :class:`Recording` holds the raw samples of every unit and sensor of one device on one
time grid, with its metadata and quality flags. Raw arrays are never modified.
"""

from gaitscope.recording._flags import FlagKind, QualityFlag
from gaitscope.recording._recording import Metadata, NativeSamples, Recording
from gaitscope.recording._sensor_array import SensorArray
from gaitscope.recording._spikes import hampel_mask

__all__ = [
    "FlagKind",
    "Metadata",
    "NativeSamples",
    "QualityFlag",
    "Recording",
    "SensorArray",
    "hampel_mask",
]
