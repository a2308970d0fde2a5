"""The episode detectors of an analysis, run when their episodes or the result's warnings are
first read.

Nothing else the analysis gives depends on the episodes (the stride table, events, bouts,
turns, parameters and cycles are the same without them), except the bouts of steps whose
sides are unknown, which leave the freezes out: that analysis runs them at once
(:meth:`DeferredEpisodes.found`). A result whose episodes and warnings nobody reads (a
lower-back benchmark reading contacts and stride parameters) never pays for them: the
freezing detector's spectra were ~13 % of a UNISS lower-back analysis. Reading either runs
every detector once, in the reading thread, then drops the freezing episodes both legs
walked through (:func:`~gaitscope.gait.episodes._walked_through.drop_walked_through`); an
error a detector raises is raised by that read.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Mapping
from typing import Any

from gaitscope.gait._config import GaitPlan
from gaitscope.gait._types import BoolArray, Episodes, FloatArray, GaitUnit, StrideFrame
from gaitscope.gait.episodes._walked_through import drop_walked_through


class DeferredEpisodes:
    """Every episode detector of ``plan`` on every unit it suits (or once on all of them when
    it fuses units), run by the first :meth:`found`."""

    def __init__(self, units: Mapping[str, GaitUnit], plan: GaitPlan) -> None:
        calls: list[tuple[Callable[..., Episodes], Any, dict[str, Any]]] = []
        for info, params in plan.episodes:
            suited = [
                u for u in units.values()
                if info.applies_to(u.segment) and all(u.has(s) for s in info.requires)
            ]  # fmt: skip
            for arg in [suited] if info.multi_unit and suited else suited:
                calls.append((info.run, arg, dict(params)))  # type: ignore[arg-type]
        self._calls = calls
        self._found: list[Episodes] | None = None
        self._checked: tuple[list[Episodes], tuple[str, ...]] | None = None
        self._lock = threading.Lock()

    def found(self) -> list[Episodes]:
        """The detectors' episodes, in the plan's order (run once; the units are then let
        go)."""
        with self._lock:
            if self._found is None:
                self._found = [run(arg, params) for run, arg, params in self._calls]
                self._calls = []
            return self._found

    def checked(
        self, strides: StrideFrame, measured: BoolArray, stride_length: FloatArray | None
    ) -> tuple[list[Episodes], tuple[str, ...]]:
        """The episodes without those both legs walked through, and the warnings: each
        detector's, then the walked-through note (made once: the same arguments every call)."""
        found = self.found()
        with self._lock:
            if self._checked is None:
                kept, walked = drop_walked_through(found, strides, measured, stride_length)
                notes = [w for episodes in found for w in episodes.warnings]
                self._checked = kept, (*notes, *([walked] if walked else []))
            return self._checked
