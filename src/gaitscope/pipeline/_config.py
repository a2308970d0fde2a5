"""Processing configuration: which units, which calibration, which orientation algorithms.

A :class:`ProcessingConfig` is what the user chooses (CLI ``--config``, the web app's option
dialogs, a workspace). Everything left out defaults from the device description. YAML or JSON:

.. code-block:: yaml

    units: [right_shank, right_thigh, trunk]
    calibration_set: gaitwatch-lab-2014
    calibration_files:                 # per unit and sensor, overriding the set
      trunk: {mag: calibration/trunk.mag.yaml}
    orientation:                       # per unit: algorithm -> parameters (replaces the defaults)
      right_shank: {acc: {}, kf: {alpha: 500, beta: 0.001}}
    spikes:                            # edits of the automatic magnetometer spike flags
      - {unit: trunk, axis: x, add: [1200, 1201], remove: [88]}
    gyro_bias: auto                    # auto | rests | calibration (see below)
    frame: NED
    gait:                              # gait analysis options (gaitscope.gait.GaitConfig)
      bouts: {walking_bouts: {min_bout_strides: 4}}

``gyro_bias``: ``auto`` reads the gyroscope bias on the recording's own standing rests at its
start and end (:func:`gaitscope.calibration.estimate_rest_bias`) when the calibration set is
marked ``nominal`` or ``unverified`` and the unit's gyroscope calibration comes from it;
``rests`` always does; ``calibration`` keeps the calibration's bias.

:meth:`ProcessingConfig.resolve` checks every name and parameter against the device and the
orientation registry (type and range come from the algorithms' parameter specs) and returns a
:class:`ProcessingPlan` with nothing left implicit.

The ``gait`` section belongs to the gait layer, above this one: the pipeline keeps it, passes
it on in the plan (``plan.gait``) and writes it back, but never reads it. ``gaitscope.gait``
checks it against the gait registry (:func:`gaitscope.gait.gait_config`) and writes its
defaults out (:func:`gaitscope.gait.explicit_config`); processing the signals does not depend
on it, so changing it recomputes no unit.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from gaitscope._validation import describe
from gaitscope._yaml import load_yaml, read_user_text
from gaitscope.devices import DeviceSpec
from gaitscope.exceptions import GaitScopeError, ParameterError
from gaitscope.orientation import get_algorithm

GyroBias = Literal["auto", "rests", "calibration"]


class SpikeEdit(BaseModel):
    """Manual edits of a sensor's automatic spike flags (sample indices on the time grid)."""

    # the JSON Schema of what the library gives back lists every field (the web app's types)
    model_config = ConfigDict(extra="forbid", json_schema_serialization_defaults_required=True)

    unit: str
    sensor: str = "mag"
    axis: str
    add: list[int] = Field(default_factory=list)
    remove: list[int] = Field(default_factory=list)


class ProcessingConfig(BaseModel):
    """What to compute; see the module docstring for the file format."""

    # the JSON Schema of what the library gives back lists every field (the web app's types)
    model_config = ConfigDict(extra="forbid", json_schema_serialization_defaults_required=True)

    units: list[str] | None = Field(default=None, description="Units to process (all if omitted).")
    calibration_set: str | None = Field(default=None, description="Set id or folder.")
    calibration_roots: list[str] = Field(default_factory=list, description="Extra set folders.")
    calibration_files: dict[str, dict[str, str]] = Field(default_factory=dict)
    orientation: dict[str, dict[str, dict[str, Any]]] = Field(default_factory=dict)
    spikes: list[SpikeEdit] = Field(default_factory=list)
    gyro_bias: GyroBias = Field(
        default="auto",
        description="Gyroscope bias: 'auto' (read on the standing rests when the calibration "
        "set is nominal or unverified), 'rests' (always) or 'calibration' (never).",
    )
    frame: Literal["NED", "ENU"] = "NED"
    gait: dict[str, Any] = Field(
        default_factory=dict,
        description="Gait analysis options (gaitscope.gait.GaitConfig: events, turns, bouts, "
        "parameters, episodes, disabled, orientation), checked by the gait layer.",
    )

    @classmethod
    def load(cls, path: str | Path) -> ProcessingConfig:
        """Read a YAML or JSON configuration file; errors name the file and the field."""
        path = Path(path)
        text = read_user_text(path, "configuration file")
        try:
            data = load_yaml(text) or {}
        except yaml.YAMLError as exc:
            raise GaitScopeError(f"{path}: not valid YAML/JSON ({exc})") from None
        return cls.parse(data, str(path))

    @classmethod
    def parse(cls, data: Any, source: str = "configuration") -> ProcessingConfig:
        """Validate a mapping (from a file, a request or a workspace)."""
        try:
            return cls.model_validate(data)
        except ValidationError as exc:
            raise GaitScopeError(
                f"{source}: invalid processing configuration: {describe(exc)}"
            ) from None

    def with_algorithm_params(
        self,
        params: Mapping[str, Mapping[str, Any]],
        device: DeviceSpec,
        available: tuple[str, ...] | None = None,
    ) -> ProcessingConfig:
        """This configuration, resolved, with ``params[algorithm]`` set on every unit that runs
        that algorithm (chosen here or by the device's defaults): ``gaitscope process
        --kf.alpha 500``. Raises naming the algorithm when no selected unit runs it."""
        params = {name: values for name, values in params.items() if values}
        if not params:
            return self
        config = self.resolve(device, available).to_config()
        for name, values in params.items():
            runs = [algorithms for algorithms in config.orientation.values() if name in algorithms]
            if not runs:
                label = get_algorithm(name).label  # raises for an unknown name
                raise ParameterError(
                    f"parameters given for {label} ({name}), which no selected unit runs; "
                    f"choose it in the configuration's orientation section"
                )
            for algorithms in runs:
                algorithms[name] = {**algorithms[name], **values}
        return config

    def resolve(
        self, device: DeviceSpec, available: tuple[str, ...] | None = None
    ) -> ProcessingPlan:
        """Fill in the defaults and check every unit, algorithm and parameter."""
        present = available if available is not None else device.unit_ids
        units = list(self.units) if self.units is not None else list(present)
        if not units:
            raise GaitScopeError("no unit selected: choose at least one body unit")
        for unit in units:
            device.unit(unit)  # raises naming the device's units
            if unit not in present:
                raise GaitScopeError(f"unit {unit!r} has no data in this recording")
        for unit in [*self.orientation, *self.calibration_files, *(e.unit for e in self.spikes)]:
            if unit not in units:
                device.unit(unit)
                raise GaitScopeError(
                    f"the configuration sets options for {unit!r}, which is not selected"
                )
        plans = {}
        for unit in units:
            spec = device.unit(unit)
            chosen = self.orientation.get(unit)
            if chosen is None:
                chosen = {name: {} for name in device.orientation_algorithms(unit)}
            algorithms: list[tuple[str, dict[str, Any]]] = []
            for name, params in chosen.items():
                info = get_algorithm(name)
                if not info.applies_to(spec.segment):
                    raise ParameterError(
                        f"algorithm {name!r} ({info.label}) does not apply to the {spec.segment} "
                        f"unit {unit!r}"
                    )
                try:
                    algorithms.append((name, info.validate(params, spec.segment)))
                except ParameterError as exc:
                    raise ParameterError(f"{unit}: {exc}") from None
            files = self.calibration_files.get(unit, {})
            for sensor in files:
                if sensor not in spec.sensors:
                    raise GaitScopeError(
                        f"calibration file given for {unit} {sensor!r}, which it lacks"
                    )
            plans[unit] = UnitPlan(
                unit=unit,
                segment=spec.segment,
                algorithms=tuple(algorithms),
                calibration_files=dict(files),
                spikes=tuple(e for e in self.spikes if e.unit == unit),
                gyro_bias=self.gyro_bias,
            )
        return ProcessingPlan(
            device=device.id,
            units=plans,
            calibration_set=self.calibration_set or device.calibration_set,
            calibration_roots=tuple(self.calibration_roots),
            frame=self.frame,
            gyro_bias=self.gyro_bias,
            gait=dict(self.gait),
        )


@dataclass(frozen=True)
class UnitPlan:
    """Everything computed for one unit; its JSON form keys the result cache."""

    unit: str
    segment: str
    algorithms: tuple[tuple[str, dict[str, Any]], ...]
    calibration_files: dict[str, str] = field(default_factory=dict)
    spikes: tuple[SpikeEdit, ...] = ()
    gyro_bias: GyroBias = "auto"

    def key(self, calibration: str, frame: str) -> str:
        """Canonical JSON of the plan and the calibration it uses."""
        return json.dumps(
            {
                "unit": self.unit,
                "algorithms": [[n, p] for n, p in self.algorithms],
                "files": self.calibration_files,
                "spikes": [e.model_dump() for e in self.spikes],
                "gyro_bias": self.gyro_bias,
                "calibration": calibration,
                "frame": frame,
            },
            sort_keys=True,
            default=str,
        )


@dataclass(frozen=True)
class ProcessingPlan:
    """A resolved configuration: units in order with their algorithms and parameters."""

    device: str
    units: dict[str, UnitPlan]
    calibration_set: str | None
    calibration_roots: tuple[str, ...]
    frame: Literal["NED", "ENU"]
    gyro_bias: GyroBias = "auto"
    #: The configuration's gait section as given (the gait layer reads it).
    gait: dict[str, Any] = field(default_factory=dict)

    def to_config(self) -> ProcessingConfig:
        """The explicit configuration this plan came from (every default written out)."""
        return ProcessingConfig(
            units=list(self.units),
            calibration_set=self.calibration_set,
            calibration_roots=list(self.calibration_roots),
            calibration_files={
                u: p.calibration_files for u, p in self.units.items() if p.calibration_files
            },
            orientation={
                u: {n: dict(prm) for n, prm in p.algorithms} for u, p in self.units.items()
            },
            spikes=[e for p in self.units.values() for e in p.spikes],
            gyro_bias=self.gyro_bias,
            frame=self.frame,
            gait=dict(self.gait),
        )
