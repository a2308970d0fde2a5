"""The study file (``study.yaml``): which recordings, which device, calibration and settings.

.. code-block:: yaml

    name: PD cohort 2024
    recordings:
      manifest: manifest.csv        # path, subject, session, condition, group, ... columns
      # glob: ["data/**/*.mat"]     # or one or more globs (relative to this file)
    device: gaitwatch               # optional: a manifest 'device' column, else detected
    calibration: gaitwatch-lab-2014 # set id or folder; a 'calibration_set' column overrides
    processing: {gyro_bias: auto}   # a ProcessingConfig, inline or a file name
    gait: gait.yaml                 # a GaitConfig, inline or a file name
    outputs:
      folder: results               # default: results/ beside this file (--out overrides)
      strides: true
      summary: true
      exports: [parquet]            # per-recording signal exports: csv, parquet, h5, mat

Errors name the file, the line and the field (``study.yaml:7: outputs.exports.0: ...``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from gaitscope._yaml import read_user_text
from gaitscope.exceptions import GaitScopeError
from gaitscope.gait import GaitConfig
from gaitscope.pipeline import ProcessingConfig

#: Signal-table formats a study may export per recording.
EXPORT_FORMATS = ("csv", "parquet", "h5", "mat")


class StudyError(GaitScopeError):
    """The study file, its manifest or its recordings are not usable as given."""


class RecordingsSpec(BaseModel):
    """Where the recordings are: a CSV manifest or one or more globs."""

    model_config = ConfigDict(extra="forbid")

    manifest: str | None = Field(default=None, description="CSV manifest (a 'path' column).")
    glob: list[str] | None = Field(default=None, description="Glob(s) relative to the study.")

    @model_validator(mode="before")
    @classmethod
    def _one_glob(cls, data: Any) -> Any:
        if isinstance(data, dict) and isinstance(data.get("glob"), str):
            return {**data, "glob": [data["glob"]]}
        return data

    @model_validator(mode="after")
    def _exactly_one(self) -> RecordingsSpec:
        if (self.manifest is None) == (not self.glob):
            raise ValueError("give either 'manifest' (a CSV file) or 'glob' (one or more globs)")
        return self


class OutputsSpec(BaseModel):
    """What the study writes and where."""

    model_config = ConfigDict(extra="forbid")

    folder: str = Field(default="results", description="Output folder or fsspec URL.")
    strides: bool = Field(default=True, description="Write strides.parquet.")
    summary: bool = Field(default=True, description="Write summary.parquet and summary.csv.")
    exports: list[Literal["csv", "parquet", "h5", "mat"]] = Field(
        default_factory=list, description="Per-recording signal exports."
    )
    reports: bool = Field(default=False, description="Per-recording reports (not available yet).")

    @model_validator(mode="after")
    def _no_reports_yet(self) -> OutputsSpec:
        if self.reports:
            raise ValueError("per-recording reports are not available in this version")
        return self


class StudyModel(BaseModel):
    """The validated content of a study file (paths still as written)."""

    model_config = ConfigDict(extra="forbid")

    name: str = ""
    recordings: RecordingsSpec
    device: str | None = None
    calibration: str | None = None
    processing: ProcessingConfig | str = Field(default_factory=ProcessingConfig)
    gait: GaitConfig | str = Field(default_factory=GaitConfig)
    outputs: OutputsSpec = Field(default_factory=OutputsSpec)


@dataclass(frozen=True)
class Study:
    """A study file with every path resolved and every configuration validated.

    Attributes
    ----------
    path
        The study file.
    name
        Its ``name`` (the file's stem when not given).
    recordings
        Where the recordings are (paths relative to the study file's folder).
    device
        Device id or YAML path for every recording (None: a ``device`` column or detection).
    calibration
        Calibration set id or folder (None: each device's own set).
    processing, gait
        The processing and gait configurations every recording is analysed with.
    outputs
        What is written; ``outputs.folder`` resolved against the study file's folder.
    """

    path: Path
    name: str
    recordings: RecordingsSpec
    device: str | None
    calibration: str | None
    processing: ProcessingConfig
    gait: GaitConfig
    outputs: OutputsSpec

    @property
    def folder(self) -> Path:
        """The study file's folder (relative paths start here)."""
        return self.path.parent

    def resolve_path(self, text: str) -> str:
        """A path of the study file made absolute (URLs and absolute paths as they are)."""
        if "://" in text or Path(text).expanduser().is_absolute():
            return str(Path(text).expanduser()) if "://" not in text else text
        return str((self.folder / text).resolve())

    def output_folder(self, override: str | Path | None = None) -> str:
        """Where results go: ``--out``, else ``outputs.folder`` beside the study file."""
        if override is not None:
            text = str(override)
            return text if "://" in text else str(Path(text).expanduser().resolve())
        return self.resolve_path(self.outputs.folder)


def _line_of(node: yaml.Node | None, loc: tuple[Any, ...]) -> int | None:
    """1-based line of the YAML node at pydantic location ``loc`` (the deepest one found)."""
    line = None
    for part in loc:
        if node is None:
            break
        line = node.start_mark.line + 1
        if isinstance(node, yaml.MappingNode):
            node = next((v for k, v in node.value if k.value == str(part)), None)
        elif isinstance(node, yaml.SequenceNode) and isinstance(part, int):
            node = node.value[part] if part < len(node.value) else None
        else:
            break
    if node is not None:
        line = node.start_mark.line + 1
    return line


def _describe(path: Path, exc: ValidationError, root: yaml.Node | None) -> str:
    items = []
    for e in exc.errors():
        loc = tuple(p for p in e.get("loc", ()) if not (isinstance(p, str) and "[" in p))
        # pydantic tries each member of a union: drop the member names from the location
        loc = tuple(p for p in loc if p not in ("ProcessingConfig", "GaitConfig", "str"))
        where = ".".join(str(p) for p in loc) or "(top level)"
        line = _line_of(root, loc)
        items.append(f"{path}{f':{line}' if line else ''}: {where}: {e.get('msg', 'invalid')}")
    return "; ".join(dict.fromkeys(items))


def _config_file(study: Path, text: str, what: str) -> Path:
    path = Path(text).expanduser()
    path = path if path.is_absolute() else study.parent / path
    if not path.is_file():
        raise StudyError(f"{study}: {what}: {text!r} is not a file (relative to {study.parent})")
    return path


def load_study(path: str | Path) -> Study:
    """Read and validate a study file.

    Raises
    ------
    StudyError
        Naming the file, the line and the field, and what was expected.
    """
    path = Path(path).expanduser().resolve()
    text = read_user_text(path, "study file", StudyError)
    try:
        root = yaml.compose(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise StudyError(f"{path}: not valid YAML ({exc})") from None
    if not isinstance(data, dict):
        raise StudyError(f"{path}: expected a mapping with at least 'recordings'")
    try:
        model = StudyModel.model_validate(data)
    except ValidationError as exc:
        raise StudyError(_describe(path, exc, root)) from None
    if isinstance(model.processing, str):
        processing = ProcessingConfig.load(_config_file(path, model.processing, "processing"))
    else:
        processing = model.processing
    gait = model.gait
    if isinstance(gait, str):
        gait = GaitConfig.load(_config_file(path, gait, "gait"))
    else:
        try:
            gait.resolve()  # every algorithm name and parameter checked now
        except GaitScopeError as exc:
            raise StudyError(f"{path}:{_line_of(root, ('gait',))}: gait: {exc}") from None
    roots = [
        str((path.parent / r).resolve()) if not Path(r).is_absolute() else r
        for r in processing.calibration_roots
    ]
    files = {
        unit: {s: str(_config_file(path, f, f"processing.calibration_files.{unit}.{s}"))
               for s, f in sensors.items()}
        for unit, sensors in processing.calibration_files.items()
    }  # fmt: skip
    processing = processing.model_copy(
        update={"calibration_roots": roots, "calibration_files": files}
    )
    calibration = model.calibration or processing.calibration_set
    if calibration is not None and (path.parent / calibration).is_dir():
        calibration = str((path.parent / calibration).resolve())
    return Study(
        path=path,
        name=model.name or path.stem,
        recordings=model.recordings,
        device=model.device,
        calibration=calibration,
        processing=processing.model_copy(update={"calibration_set": None}),
        gait=gait,
        outputs=model.outputs,
    )
