"""Gait analysis as the step after processing: the processing configuration's ``gait``
section, its explicit form, the cached analysis of a processed result, and both in one call.

The pipeline sits below the gait layer, so it keeps the configuration's ``gait`` section
without reading it (``ProcessingPlan.gait``); this module is where the two meet:

>>> import gaitscope
>>> from gaitscope import gait
>>> config = gaitscope.ProcessingConfig.parse({"gait": {"bouts": {"walking_bouts": {}}}})
>>> both = gait.process_with_gait(gaitscope.read("walk.mat"), config)  # doctest: +SKIP
>>> both.result.signals, both.gait.summary                             # doctest: +SKIP
"""

from __future__ import annotations

import json
import threading
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from gaitscope.gait._config import GaitConfig
from gaitscope.gait._result import GaitResult

if TYPE_CHECKING:
    from gaitscope.devices import DeviceSpec
    from gaitscope.pipeline import (
        ProcessingConfig,
        ProcessingPlan,
        ProgressCallback,
        Result,
        ResultCache,
        UnitResult,
    )

#: Share of a combined job's progress the signal processing takes (the rest is gait).
PROCESSING_SHARE = 0.95


def gait_config(
    source: GaitConfig | ProcessingConfig | ProcessingPlan | Mapping[str, Any] | None,
    device: DeviceSpec | None = None,
    where: str = "processing configuration",
) -> GaitConfig:
    """The gait options of a processing configuration (or plan, or a gait configuration),
    checked against the gait registry, with the device description's ``gait`` defaults (its
    mounting) under them; ``where`` names the configuration in messages (its file).

    Raises
    ------
    GaitScopeError
        An unknown algorithm or parameter, or a value out of range (the message names it).
    """
    if isinstance(source, GaitConfig):
        config = source
    else:
        section = source if source is None or isinstance(source, Mapping) else source.gait
        config = GaitConfig.parse(dict(section or {}), f"{where} 'gait'")
    if device is not None and device.gait:
        config = config.with_defaults(dict(device.gait), f"device {device.id!r} gait defaults")
    return config


def explicit_config(
    config: ProcessingConfig, device: DeviceSpec, available: tuple[str, ...] | None = None
) -> ProcessingConfig:
    """``config`` with every default written out: the units' algorithms and parameters
    (:meth:`ProcessingConfig.resolve`) and the gait section (every gait algorithm that will
    run, with its parameters, including the device's mounting)."""
    plan = config.resolve(device, available)
    gait = gait_config(config, device).resolve().to_config()
    return plan.to_config().model_copy(update={"gait": gait.model_dump(mode="json")})


@dataclass(frozen=True)
class GaitCacheEntry:
    """A cached analysis and the unit results it was computed from (held, so that their
    ids, which key the cache, cannot be reused while the entry lives)."""

    inputs: tuple[UnitResult, ...]
    gait: GaitResult


def _cache_key(result: Result, config: GaitConfig) -> tuple[str, str]:
    """(recording hash, the unit results' identities and the resolved gait plan).

    The pipeline's cache hands out the same :class:`UnitResult` object as long as a unit's
    inputs (recording, calibration, algorithms, parameters) are unchanged, so the objects'
    identities stand for those inputs; the gait plan covers every gait option."""
    rec = result.recording
    units = [[unit, id(value)] for unit, value in result.units.items()]
    plan = config.resolve().to_config().model_dump(mode="json")
    text = json.dumps({"device": rec.device.id, "units": units, "gait": plan}, sort_keys=True)
    return rec.metadata.sha256, text


_DEFAULT_CACHE: ResultCache[GaitCacheEntry] | None = None
_CACHE_LOCK = threading.Lock()


def default_cache() -> ResultCache[GaitCacheEntry]:
    """The gait results shared by every call that does not pass its own cache."""
    global _DEFAULT_CACHE
    with _CACHE_LOCK:
        if _DEFAULT_CACHE is None:
            from gaitscope.pipeline import ResultCache

            _DEFAULT_CACHE = ResultCache(max_entries=16)
        return _DEFAULT_CACHE


def analyse_processed(
    result: Result,
    config: GaitConfig | Mapping[str, Any] | None = None,
    *,
    cache: ResultCache[GaitCacheEntry] | None = None,
) -> GaitResult:
    """Gait analysis of a processed result, cached like the pipeline's units.

    Parameters
    ----------
    result
        From :func:`gaitscope.process`.
    config
        Gait options; None takes the processing configuration's ``gait`` section
        (``result.plan.gait``).
    cache
        Where results are kept (:func:`default_cache` when None). The analysis is computed
        again only when its inputs change: a unit the pipeline recomputed (other data,
        calibration or orientation options) or other gait options.
    """
    from gaitscope.gait._analyse import analyse

    cfg = gait_config(result.plan if config is None else config, result.recording.device)
    store = default_cache() if cache is None else cache
    key = _cache_key(result, cfg)
    hit = store.get(key)
    if hit is not None:
        return hit.gait
    gait = analyse(result, cfg)
    store.put(key, GaitCacheEntry(tuple(result.units.values()), gait))
    return gait


@dataclass(frozen=True)
class Processed:
    """A processed recording and its gait analysis.

    Attributes
    ----------
    result
        The signal catalogue and per-unit results (:func:`gaitscope.process`).
    gait
        The gait analysis the configuration's ``gait`` section asks for.
    """

    result: Result
    gait: GaitResult


def process_with_gait(
    recording: Any,
    config: ProcessingConfig | Mapping[str, Any] | None = None,
    *,
    progress: ProgressCallback | None = None,
    cancel: threading.Event | None = None,
    cache: ResultCache[UnitResult] | None = None,
    gait_cache: ResultCache[GaitCacheEntry] | None = None,
) -> Processed:
    """Process a recording (:func:`gaitscope.process`) and analyse its gait.

    The configuration's ``gait`` section is checked before any processing starts. Progress
    runs to 95 % over the processing and then reports "Gait analysis"; ``cancel`` is honoured
    before the gait step and after it (the analysis itself is not interrupted: it takes
    ~0.2 s on an hour). Both steps use their caches: changing only gait options
    recomputes only the gait analysis.
    """
    from gaitscope.exceptions import CancelledError
    from gaitscope.pipeline import ProcessingConfig, process

    if not isinstance(config, ProcessingConfig):
        config = ProcessingConfig.parse(dict(config or {}))
    gait_cfg = gait_config(config, recording.device)

    def scaled(fraction: float, stage: str) -> None:
        if progress is not None and stage != "Done":
            progress(fraction * PROCESSING_SHARE, stage)

    result = process(recording, config, progress=scaled, cancel=cancel, cache=cache)
    if cancel is not None and cancel.is_set():
        raise CancelledError("processing cancelled")
    if progress is not None:
        progress(PROCESSING_SHARE, "Gait analysis")
    gait = analyse_processed(result, gait_cfg, cache=gait_cache)
    if cancel is not None and cancel.is_set():  # pressed during the analysis: honoured too
        raise CancelledError("processing cancelled")
    if progress is not None:
        progress(1.0, "Done")
    return Processed(result, gait)
