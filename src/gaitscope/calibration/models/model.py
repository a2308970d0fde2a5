"""The calibration-model base class: raw values → physical units, and back.

Every model of ``docs/conventions.md`` (``two_point``, ``gyro_bias_scale``, ``ellipsoid``,
``matrix``, ``full_imu``, ``lookup``, ``none``) is a frozen dataclass deriving from
:class:`Calibration`. Fits return them (with a :class:`CalibrationQuality`), calibration files
hold them (one file per unit and sensor) and calibration sets group them.
"""

from __future__ import annotations

import dataclasses
from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, ClassVar, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gaitscope.calibration.models.quality import CalibrationQuality
from gaitscope.exceptions import CalibrationError

#: Version tag written in every calibration file.
FILE_FORMAT = "gaitscope-calibration/1"


@dataclass(frozen=True)
class CalibrationInfo:
    """Where a calibration came from.

    Attributes
    ----------
    device
        Device id the calibration belongs to (``gaitwatch``).
    unit, sensor
        Body unit id and sensor id (``trunk``, ``mag``).
    created
        ISO 8601 date or date-time of the calibration session (or of the table it came from).
    source
        The calibration recording's file name, or where a table came from.
    source_sha256
        SHA-256 of the calibration recording (hex), when made from a recording.
    software
        Program and version that produced it (``gaitscope 0.1.0``).
    notes
        Free text: anything a later reader should know (nominal values, sources...).
    """

    device: str | None = None
    unit: str | None = None
    sensor: str | None = None
    created: str | None = None
    source: str | None = None
    source_sha256: str | None = None
    software: str | None = None
    notes: str = ""

    def to_dict(self) -> dict[str, Any]:
        """A JSON/YAML-friendly dict."""
        return dataclasses.asdict(self)


@dataclass(frozen=True, eq=False, kw_only=True)
class Calibration(ABC):
    """A calibration model for one sensor of one unit.

    Attributes
    ----------
    axes
        Axis ids, one per column of the raw array (``("x", "z")``).
    physical_unit
        Unit of the calibrated values (``g``, ``deg/s``, ``G``, ``deg``).
    raw_unit
        Unit of the raw values (``counts`` for converter output).
    quality
        The fit's quality report; None for parameters taken from a table.
    info
        Provenance (device, unit, sensor, date, source, software).
    """

    model: ClassVar[str]

    axes: tuple[str, ...]
    physical_unit: str
    raw_unit: str = "counts"
    quality: CalibrationQuality | None = None
    info: CalibrationInfo = field(default_factory=CalibrationInfo)

    # -- applying ------------------------------------------------------------------------
    def _as_2d(
        self, values: ArrayLike, what: str, *, keep_numbers: bool = False
    ) -> tuple[NDArray[np.float64], bool]:
        # keep_numbers: integer or float arrays are returned as they are (not converted to
        # float64): a ufunc writing float64 output converts each value exactly as a float64
        # copy would, without making the copy (17 MB for a 1-hour (N, 3) int16 sensor)
        arr = np.asarray(values)
        if not keep_numbers or arr.dtype.kind not in "iuf":
            arr = np.asarray(arr, dtype=np.float64)
        n = len(self.axes)
        if arr.ndim == 1 and n == 1:
            return arr[:, None], True
        if arr.ndim != 2 or arr.shape[1] != n:
            raise CalibrationError(
                f"{self.describe()}: {what} of shape {arr.shape} do not match the calibration's "
                f"{n} axis/axes ({', '.join(self.axes)}); expected an (N, {n}) array"
            )
        return arr, False

    def apply(self, raw: ArrayLike) -> NDArray[np.float64]:
        """Calibrated values (N, n_axes) in :attr:`physical_unit` from raw values (N, n_axes).

        A 1-axis calibration also accepts and returns (N,) arrays. The input is not changed.
        """
        arr, squeeze = self._as_2d(raw, "raw values")
        out = self._apply(arr)
        return out[:, 0] if squeeze else out

    def apply_by_axis(self, raw: NDArray[np.float64]) -> NDArray[np.float64]:
        """The same values as :meth:`apply` of an (N, n_axes) ``raw``, in a fresh array whose
        columns may each be contiguous (column-major) when the model can write them so.

        The orientation kernels read one contiguous (N,) array per axis: a column-major
        result lets them read the calibrated columns themselves instead of a copy of each
        (:class:`~gaitscope.orientation.SegmentSignals`). The models whose values are one
        operation per axis write that layout directly; the others return :meth:`apply`'s.
        """
        return self.apply(raw)

    def _two_ufuncs_by_axis(
        self, raw: NDArray[np.float64], first: np.ufunc, a: Any, second: np.ufunc, b: Any
    ) -> NDArray[np.float64]:
        """``second(first(raw, a), b)`` written column-major: :meth:`apply_by_axis` of the
        models whose values are two operations per value, in :meth:`_apply`'s order (int16
        counts read as they are, without a float64 copy)."""
        arr, _ = self._as_2d(raw, "raw values", keep_numbers=True)
        out = column_major_like(arr)
        first(arr, a, out=out)
        second(out, b, out=out)
        return out

    def inverse(self, values: ArrayLike) -> NDArray[np.float64]:
        """Raw values (unrounded) that calibrate to ``values``: what a simulator does."""
        arr, squeeze = self._as_2d(values, "physical values")
        out = self._inverse(arr)
        return out[:, 0] if squeeze else out

    @abstractmethod
    def _apply(self, raw: NDArray[np.float64]) -> NDArray[np.float64]: ...

    @abstractmethod
    def _inverse(self, values: NDArray[np.float64]) -> NDArray[np.float64]: ...

    # -- parameters ----------------------------------------------------------------------
    @abstractmethod
    def parameters(self) -> dict[str, Any]:
        """The model's parameters in the conventions' terms, JSON-friendly."""

    @classmethod
    @abstractmethod
    def from_parameters(
        cls, axes: tuple[str, ...], parameters: Mapping[str, Any], where: str, **common: Any
    ) -> Calibration:
        """Build the model from the ``parameters`` mapping of a calibration file."""

    def parameter_units(self) -> dict[str, str]:
        """The unit of each of :meth:`parameters` ("" for a pure number such as a rotation
        matrix), from :attr:`physical_unit` and :attr:`raw_unit`: what a reader needs beside
        "k = 0.000438". Empty for a model without parameters."""
        return {}

    def _per(self, top: str, bottom: str) -> str:
        """``top`` per one ``bottom`` ("g/count", "counts/(deg/s)")."""
        one = bottom.removesuffix("s") if bottom == self.raw_unit else bottom
        return f"{top}/({one})" if "/" in one else f"{top}/{one}"

    def describe(self) -> str:
        """Short name for messages: ``"two_point calibration of left_shank acc"``."""
        who = " ".join(p for p in (self.info.unit, self.info.sensor) if p)
        return f"{self.model} calibration" + (f" of {who}" if who else "")

    def with_info(self, **changes: Any) -> Calibration:
        """A copy with some provenance fields changed."""
        return dataclasses.replace(self, info=dataclasses.replace(self.info, **changes))

    def to_dict(self) -> dict[str, Any]:
        """Everything a calibration file holds, JSON/YAML-friendly."""
        info = self.info
        return {
            "format": FILE_FORMAT,
            "model": self.model,
            "device": info.device,
            "unit": info.unit,
            "sensor": info.sensor,
            "axes": list(self.axes),
            "raw_unit": self.raw_unit,
            "physical_unit": self.physical_unit,
            "parameters": self.parameters(),
            "created": info.created,
            "source": info.source,
            "source_sha256": info.source_sha256,
            "software": info.software,
            "notes": info.notes,
            "quality": None if self.quality is None else self.quality.to_dict(),
        }


# -- model registry ------------------------------------------------------------------------
_MODELS: dict[str, type[Calibration]] = {}
C = TypeVar("C", bound=type[Calibration])


def column_major_like(values: NDArray[np.float64]) -> NDArray[np.float64]:
    """An uninitialised float64 array of ``values``' (N, k) shape, column-major: each column
    one contiguous (N,) block (the transpose of a C-ordered (k, N) array)."""
    return np.empty((values.shape[1], values.shape[0]), dtype=np.float64).T


def register_model(cls: C) -> C:
    """Class decorator: make a model readable from files by its ``model`` name."""
    _MODELS[cls.model] = cls
    return cls


def model_class(name: str, where: str) -> type[Calibration]:
    """The model class called ``name``; raises naming the known models."""
    try:
        return _MODELS[name]
    except KeyError:
        known = ", ".join(sorted(_MODELS))
        raise CalibrationError(
            f"{where}: unknown calibration model {name!r}; known: {known}"
        ) from None


# -- parsing helpers (messages name the file and the field) --------------------------------
def number(value: Any, where: str) -> float:
    """A finite float, or CalibrationError naming ``where``."""
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise CalibrationError(f"{where}: {value!r} is not a number") from None
    if not np.isfinite(out):
        raise CalibrationError(f"{where}: {value!r} is not a finite number")
    return out


def array(value: Any, shape: tuple[int, ...], where: str) -> NDArray[np.float64]:
    """A finite float array of ``shape`` (a (3, 1) column is accepted for a (3,) vector)."""
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise CalibrationError(
            f"{where}: expected numbers of shape {shape}, got {value!r}"
        ) from None
    if arr.size == int(np.prod(shape)) and arr.shape != shape and len(shape) == 1:
        arr = arr.reshape(shape)
    if arr.shape != shape:
        raise CalibrationError(f"{where}: expected shape {shape}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise CalibrationError(f"{where}: holds a non-finite value")
    return arr


def per_axis(
    parameters: Mapping[str, Any], axes: tuple[str, ...], names: tuple[str, ...], where: str
) -> dict[str, NDArray[np.float64]]:
    """Read ``{axis: {name: value}}`` into one (n_axes,) array per name."""
    out = {name: np.empty(len(axes)) for name in names}
    for i, axis in enumerate(axes):
        entry = parameters.get(axis)
        if not isinstance(entry, Mapping):
            raise CalibrationError(
                f"{where}: parameters of axis {axis!r} are missing; expected "
                f"{axis}: {{{', '.join(f'{n}: <number>' for n in names)}}}"
            )
        for name in names:
            if name not in entry:
                raise CalibrationError(f"{where}: parameter {name!r} of axis {axis!r} is missing")
            out[name][i] = number(entry[name], f"{where}: parameter {name!r} of axis {axis!r}")
    return out


def calibration_from_dict(
    data: Mapping[str, Any],
    where: str,
    resolve: Callable[[Mapping[str, Any], str], Mapping[str, Any]] | None = None,
) -> Calibration:
    """Build a calibration from a file's content (the inverse of :meth:`Calibration.to_dict`).

    Parameters
    ----------
    data
        The parsed file.
    where
        The file's name, used in messages.
    resolve
        Called with a ``parameters_from`` mapping to load parameters kept in another file
        (the Wagyromag set reads the lab's ``.mat`` files at run time).
    """
    fmt = data.get("format")
    if fmt != FILE_FORMAT:
        raise CalibrationError(
            f"{where}: not a GaitScope calibration file (format {fmt!r}, expected {FILE_FORMAT!r})"
        )
    cls = model_class(str(data.get("model")), where)
    axes_raw = data.get("axes")
    if (
        not isinstance(axes_raw, list)
        or not axes_raw
        or not all(isinstance(a, str) for a in axes_raw)
    ):
        raise CalibrationError(f"{where}: 'axes' must be a list of axis names, e.g. [x, y, z]")
    axes = tuple(axes_raw)
    parameters: Any
    if "parameters_from" in data:
        if resolve is None:
            raise CalibrationError(f"{where}: 'parameters_from' cannot be resolved here")
        parameters = resolve(data["parameters_from"], where)
    else:
        parameters = data.get("parameters")
    if not isinstance(parameters, Mapping):
        raise CalibrationError(f"{where}: 'parameters' must be a mapping")
    info = CalibrationInfo(
        device=data.get("device"),
        unit=data.get("unit"),
        sensor=data.get("sensor"),
        created=None if data.get("created") is None else str(data.get("created")),
        source=data.get("source"),
        source_sha256=data.get("source_sha256"),
        software=data.get("software"),
        notes=str(data.get("notes") or ""),
    )
    physical_unit = data.get("physical_unit")
    if not isinstance(physical_unit, str):
        raise CalibrationError(f"{where}: 'physical_unit' is missing (g, deg/s, G, deg...)")
    return cls.from_parameters(
        axes,
        parameters,
        where,
        physical_unit=physical_unit,
        raw_unit=str(data.get("raw_unit", "counts")),
        quality=CalibrationQuality.from_dict(data.get("quality")),
        info=info,
    )
