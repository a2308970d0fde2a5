"""Request and response models of the calibration screens' API (``/api/calibrate``).

Times are in seconds from the recording's first sample; sample indices are 0-based with
``stop`` exclusive. Plot arrays are rounded to about seven significant digits; missing values
are null.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from gaitscope.server.schemas import CalibrationEntryOut, ParamSpecOut, ParamValue

Flow = Literal["acc1d", "acc3d", "gyro", "mag"]


class _Out(BaseModel):
    model_config = ConfigDict(extra="forbid")


class _In(BaseModel):
    model_config = ConfigDict(extra="forbid")


# -- options and flows ------------------------------------------------------------------------
class CalibrateOptionsOut(_Out):
    """The parameters of every fit (controls are generated from them) and the defaults."""

    static_params: list[ParamSpecOut] = Field(description="Quasi-static detection.")
    gyro_params: list[ParamSpecOut] = Field(description="Gyroscope turns and scale.")
    ellipsoid_params: list[ParamSpecOut] = Field(description="Ellipsoid fit (acc 3-axis, mag).")
    default_field_gauss: float = Field(description="Local field used when none is given (G).")
    calibration_folder: str = Field(description="Where new calibration sets are created.")


class FlowUnitsOut(_Out):
    """Units that each calibration flow can calibrate (by unit id)."""

    acc1d: list[str] = Field(description="Units with a 1-axis accelerometer (two-point).")
    acc3d: list[str] = Field(description="Units with a 3-axis accelerometer.")
    gyro: list[str] = Field(description="Units with a gyroscope.")
    mag: list[str] = Field(description="Units with a 3-axis magnetometer.")


# -- recordings -------------------------------------------------------------------------------
class CalSensorOut(_Out):
    """A sensor of a calibration recording."""

    id: str
    label: str
    axes: list[str]
    signs: list[int] = Field(description="Axis signs of the device description.")
    raw_unit: str
    unit: str = Field(description="Physical unit after calibration.")
    calibration: str = Field(description="Calibration model the device description names.")


class CalUnitOut(_Out):
    """A unit of a calibration recording."""

    id: str
    label: str
    sensors: list[CalSensorOut]


class CalRecordingOut(_Out):
    """A loaded calibration recording."""

    id: str
    file_name: str
    device: str
    device_name: str
    format: str
    fs: float
    n_samples: int
    duration_s: float
    start_date: str | None
    units: list[CalUnitOut]
    flows: FlowUnitsOut


class CalLoadRequest(_In):
    """Body of ``POST /api/calibrate/recordings``: a file inside a data root."""

    root: int = Field(ge=0)
    path: str
    device: str | None = Field(default=None, description="Device id; detected when omitted.")


# -- fits -------------------------------------------------------------------------------------
class FieldChoice(_In):
    """The magnetometer's reference field: typed in, or from a place and date (IGRF)."""

    gauss: float | None = Field(default=None, gt=0, le=10, description="Typed-in intensity (G).")
    lat: float | None = Field(default=None, ge=-90, le=90, description="Latitude (°).")
    lon: float | None = Field(default=None, ge=-180, le=360, description="Longitude (°, east).")
    alt_km: float = Field(default=0.0, ge=-1, le=600, description="Altitude (km).")
    date: str | None = Field(default=None, description="YYYY-MM-DD (default: the recording's).")


class FitRequest(_In):
    """Body of ``POST /api/calibrate/recordings/{id}/fit``."""

    flow: Flow
    unit: str
    axis: str | None = Field(default=None, description="acc1d and gyro: the axis to calibrate.")
    static_params: dict[str, ParamValue] = Field(
        default_factory=dict, description="Quasi-static detection parameters (static_params)."
    )
    fit_params: dict[str, ParamValue] = Field(
        default_factory=dict, description="gyro_params (gyro) or ellipsoid_params (acc3d, mag)."
    )
    intervals: list[tuple[float, float]] | None = Field(
        default=None,
        description="Static intervals / rests [t0, t1] in s chosen by the user; detected if null.",
    )
    rotations: list[tuple[float, float]] | None = Field(
        default=None, description="gyro: turns [t0, t1] in s chosen by the user; found if null."
    )
    field: FieldChoice | None = Field(default=None, description="mag: the reference field.")


class IntervalOut(_Out):
    """A static interval, rest or turn on the time axis."""

    kind: Literal["static", "rest", "turn"]
    start: int
    stop: int
    t0: float
    t1: float
    level: list[float | None] = Field(default_factory=list, description="Raw level per axis.")
    position: int | None = Field(default=None, description="Distinct position it belongs to.")
    role: Literal["up", "down"] | None = Field(default=None, description="acc1d: ±1 g position.")
    angle_deg: float | None = Field(default=None, description="Turn: calibrated angle (°).")


class SeriesOut(_Out):
    """Samples for one time plot (downsampled, extremes kept)."""

    name: str
    unit: str
    axes: list[str]
    time: list[float]
    values: list[list[float | None]] = Field(description="One list per axis.")


class TurnOut(_Out):
    """One gyroscope calibration turn."""

    number: int
    t0: float
    t1: float
    angle_deg: float
    error_deg: float = Field(description="|angle| minus the known rotation (°).")


class PointCloudOut(_Out):
    """3-axis samples with the fitted surface: the ellipsoid (raw) or the sphere (calibrated)."""

    unit: str
    x: list[float]
    y: list[float]
    z: list[float]
    wire_x: list[float | None] = Field(description="Wireframe of the surface (null: break).")
    wire_y: list[float | None]
    wire_z: list[float | None]
    outlines: dict[str, list[list[float]]] = Field(
        description="Projected outline of the surface per plane (xy, xz, yz): [u values, v values]."
    )


class CoveragePointOut(_Out):
    """A test direction of the coverage sphere and whether a calibrated sample is near it."""

    x: float
    y: float
    z: float
    covered: bool


class CoverageOut(_Out):
    """Which directions the calibrated samples cover (the library's definition)."""

    fraction: float = Field(description="Fraction of the sphere covered (quality.coverage).")
    radius_deg: float = Field(description="A direction is covered within this angle.")
    grid: list[CoveragePointOut]
    samples: list[list[float]] = Field(description="Calibrated sample directions [x, y, z].")
    missing_axes: list[str] = Field(description="Axis directions never covered: '+x', '-z'…")


class VerdictOut(_Out):
    """The plain-language verdict."""

    level: Literal["good", "acceptable", "poor", "refused"]
    headline: str
    hints: list[str]


class FieldOut(_Out):
    """A reference field intensity and where it comes from."""

    gauss: float
    source: str
    inclination_deg: float | None = None
    declination_deg: float | None = None


class FitOut(_Out):
    """The outcome of one calibration: parameters and quality, or the library's refusal."""

    fit_id: str | None = Field(description="Id to save the parameters (null when refused).")
    flow: Flow
    unit: str
    sensor: str
    axes: list[str]
    raw_unit: str
    physical_unit: str
    refused: str | None = Field(description="The library's refusal: what to record instead.")
    verdict: VerdictOut
    summary: str
    warnings: list[str]
    model: str | None
    parameters: dict[str, Any] | None
    standard_errors: dict[str, Any] | None
    quality: dict[str, Any] | None
    intervals: list[IntervalOut]
    edited: bool = Field(description="Intervals were given by the user.")
    positions: int | None = Field(description="Distinct static positions (acc).")
    series: list[SeriesOut]
    turns: list[TurnOut] = Field(default_factory=list)
    spread_relative: float | None = None
    raw_points: PointCloudOut | None = None
    calibrated_points: PointCloudOut | None = None
    coverage: CoverageOut | None = None
    field: FieldOut | None = None


# -- saving -----------------------------------------------------------------------------------
class WritableSetOut(_Out):
    """A calibration set the server may write into (inside its calibration folder)."""

    id: str
    device: str
    label: str
    folder: str
    entries: list[str] = Field(description="unit/sensor of each file.")


class SaveTarget(_In):
    """Where to save: an existing writable set, or a new one."""

    set_id: str | None = Field(default=None, description="An existing writable set.")
    new_set: str | None = Field(
        default=None, description="Name (id) of a new set: lower-case letters, digits, - and _."
    )
    label: str = Field(default="", max_length=200, description="Label of a new set.")


class SaveRequest(SaveTarget):
    """Body of ``POST /api/calibrate/fits/{id}/save``."""

    overwrite: bool = Field(default=False, description="Confirm replacing calibrated axes.")


class ParameterChange(_Out):
    """One parameter before and after saving."""

    name: str
    before: float | None
    after: float | None


class SaveDiffOut(_Out):
    """What saving would change in the set's file for the unit and sensor."""

    set_id: str
    set_exists: bool
    file_name: str
    file_exists: bool
    overwrite_needed: bool = Field(description="Saving replaces calibrated axes: confirm it.")
    kept_axes: list[str] = Field(description="Axes of the current file kept as they are.")
    note: str
    changes: list[ParameterChange]
    before_text: str
    after_text: str
    unified_diff: str


class SavedOut(_Out):
    """The written calibration file, as the calibration options list it."""

    set_id: str
    file_name: str
    entry: CalibrationEntryOut
