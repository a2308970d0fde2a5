"""The result of processing: the signal catalogue and per-unit outputs."""

from __future__ import annotations

import difflib
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from gaitscope.devices import unit_display_name
from gaitscope.exceptions import GaitScopeError
from gaitscope.exports import Column, SignalTable, recording_metadata
from gaitscope.pipeline import _naming as naming
from gaitscope.pipeline._signal import GROUPS, Signal
from gaitscope.recording import Recording

if TYPE_CHECKING:
    from gaitscope.pipeline._config import ProcessingPlan
    from gaitscope.pipeline._engine import UnitResult


Catalogue = dict[str, Signal]


#: Held while a catalogue is built: two threads reading a new result's catalogue at once (the
#: server's requests) build it once and see the same one.
_BUILDING = threading.Lock()


class _BuiltOnFirstRead:
    """A field given as its value or as a function returning it, called on the first read
    (the signal catalogue: an analysis that never reads it never builds it), once."""

    def __set_name__(self, owner: type, name: str) -> None:
        self.name, self.slot = name, f"_{name}_value"

    def __get__(self, result: Result | None, owner: type | None = None) -> Catalogue:
        if result is None:  # the dataclass asks for a default: there is none
            raise AttributeError(self.name)
        value = result.__dict__[self.slot]
        if callable(value):
            with _BUILDING:
                value = result.__dict__[self.slot]
                if callable(value):  # not built by another thread meanwhile
                    value = value()
                    result.__dict__[self.slot] = value
        return value

    def __set__(self, result: Result, value: Catalogue | Callable[[], Catalogue]) -> None:
        result.__dict__[self.slot] = value


@dataclass(frozen=True)
class Result:
    """Processed recording.

    Attributes
    ----------
    recording
        The source recording.
    plan
        The resolved configuration (every default written out).
    units
        Per-unit results (calibrated arrays, orientation outputs, spike masks).
    signals
        Every signal by id, in catalogue order (Raw data, Calibrated, Orientation); given as
        the catalogue or as a function building it when first read (:func:`gaitscope.process`
        gives the function: a gait analysis reads the units, not the catalogue). A result is
        pickled as it is (a catalogue not yet built is built where it is first read).
    """

    recording: Recording
    plan: ProcessingPlan
    units: dict[str, UnitResult]
    signals: _BuiltOnFirstRead = _BuiltOnFirstRead()

    def signal(self, signal_id: str) -> Signal:
        """One signal; an unknown id raises naming the closest known ones."""
        try:
            return self.signals[signal_id]
        except KeyError:
            close = difflib.get_close_matches(signal_id, list(self.signals), n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise GaitScopeError(f"unknown signal id {signal_id!r}{hint}") from None

    def select(self, ids: Sequence[str] | None = None) -> list[Signal]:
        """Signals by id (all when None), checking every id."""
        if ids is None:
            return list(self.signals.values())
        return [self.signal(i) for i in ids]

    def catalogue(self) -> list[dict[str, Any]]:
        """JSON-friendly list of every signal (id, name, group, unit)."""
        return [s.describe() for s in self.signals.values()]

    def warning_summary(self) -> list[tuple[str, list[str]]]:
        """Every distinct signal warning once with the signals it concerns, then why
        algorithms were not run: ``[(message, [signal ids]), ...]``."""
        by_message: dict[str, list[str]] = {}
        for s in self.signals.values():
            for w in s.warnings:
                by_message.setdefault(w.message, []).append(s.id)
        for result in self.units.values():
            label = unit_display_name(self.recording.device, result.unit)
            for reason in result.skipped.values():
                by_message.setdefault(f"{label}: {reason}", [])
        return list(by_message.items())

    def groups(self) -> dict[str, list[Signal]]:
        """Signals by group, in the 2014 order."""
        return {g: [s for s in self.signals.values() if s.group == g] for g in GROUPS}

    def lab_names(self, ids: Sequence[str] | None = None) -> dict[str, str]:
        """The lab toolbox's MATLAB variable name of each signal (where it has one)."""
        device = self.recording.device
        names: dict[str, str] = {}
        for s in self.select(ids):
            parts = s.id.split("/")
            if s.unit_id not in device.unit_ids:
                continue
            unit = device.unit(s.unit_id)
            if len(parts) == 4 and parts[3] in ("raw", "cal"):
                names[s.id] = naming.lab_sensor_variable(
                    unit, parts[1], parts[2], parts[3] == "cal"
                )
            elif len(parts) == 3 and parts[1] in ("pitch", "roll", "yaw"):
                names[s.id] = naming.lab_angle_variable(unit, parts[1], parts[2])
        return names

    def table(self, ids: Sequence[str] | None = None) -> SignalTable:
        """The chosen signals as a table for export, with the processing settings, the
        gyroscope biases read on the rests and the chosen signals' warnings."""
        signals = self.select(ids)
        meta = recording_metadata(self.recording)
        meta["processing"] = self.plan.to_config().model_dump(mode="json")
        biases = {u: r.gyro_bias.to_dict() for u, r in self.units.items() if r.gyro_bias}
        if biases:
            meta["gyro_bias_from_rests"] = biases
        warned = {s.id: [w.to_dict() for w in s.warnings] for s in signals if s.warnings}
        if warned:
            meta["signal_warnings"] = warned
        columns = [Column(s.id, s.unit, s.values, s.name) for s in signals]
        return SignalTable(time=self.recording.time, columns=columns, metadata=meta)
