"""Calibration files: one human-readable YAML (or JSON) file per unit and sensor.

A file holds the model, its parameters in the conventions' terms, units, date, source recording
and its SHA-256, the quality report and the software version (see ``docs/calibration.md``).
A file may take its parameters from another file at run time (``parameters_from``), which is
how the Wagyromag set reads the lab's ``calib_wagyromag.mat`` without copying it.
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from gaitscope._json import parse_json
from gaitscope._yaml import load_yaml, read_user_text
from gaitscope.calibration.models.model import Calibration, calibration_from_dict
from gaitscope.calibration.storage.mat_files import load_mat_arrays
from gaitscope.exceptions import CalibrationError

#: Environment variable naming the real-data folder (``$GAITSCOPE_DATA``).
DATA_ENV = "GAITSCOPE_DATA"
#: Where the data folder is when ``$GAITSCOPE_DATA`` is not set (as the Makefile and the data
#: README say: ``../shared/data`` from the project root, the working directory).
DEFAULT_DATA_DIR = Path("..") / "shared" / "data"
#: File suffixes a calibration file may have.
SUFFIXES = (".yaml", ".yml", ".json")

_VAR = re.compile(r"\$\{([A-Za-z_][A-Za-z0-9_]*)\}|\$([A-Za-z_][A-Za-z0-9_]*)")


def parse_mapping(path: Path) -> dict[str, Any]:
    """The YAML/JSON mapping stored in ``path``; errors name the file."""
    text = read_user_text(path, "calibration file", CalibrationError)
    try:
        data = parse_json(text) if path.suffix.lower() == ".json" else load_yaml(text)
    except (yaml.YAMLError, json.JSONDecodeError) as exc:
        raise CalibrationError(f"{path}: not valid {path.suffix[1:].upper()} ({exc})") from None
    if not isinstance(data, dict):
        raise CalibrationError(f"{path}: expected a mapping of fields at the top level")
    return data


def expand_path(text: str, base: Path, data_dir: Path | None, where: str) -> Path:
    """Expand ``$VAR`` / ``${VAR}`` (``GAITSCOPE_DATA`` may be overridden).

    A variable holding a relative folder is taken relative to the working directory; a path
    that is still relative after the expansion is relative to ``base`` (the file's folder).
    """

    def sub(match: re.Match[str]) -> str:
        name = match.group(1) or match.group(2)
        if name == DATA_ENV and data_dir is not None:  # relative: to the working directory
            return str(Path(data_dir).expanduser().absolute())
        value = os.environ.get(name)
        if value is None and name == DATA_ENV and DEFAULT_DATA_DIR.is_dir():
            return str(DEFAULT_DATA_DIR.resolve())
        if value is None:
            raise CalibrationError(
                f"{where}: the parameters are read from {text!r}, but ${name} is not set; set "
                f"{name} to the folder holding the data (e.g. export {name}=../shared/data)"
            )
        # A relative folder in the environment is relative to the working directory, as in a
        # shell, not to the calibration file that names the variable.
        return str(Path(value).expanduser().absolute())

    path = Path(_VAR.sub(sub, text)).expanduser()
    return path if path.is_absolute() else base / path


def resolver(base: Path, data_dir: Path | None) -> Any:
    """A ``parameters_from`` resolver for files in folder ``base``."""

    def resolve(spec: Mapping[str, Any], where: str) -> Mapping[str, Any]:
        if not isinstance(spec, Mapping) or "file" not in spec:
            raise CalibrationError(f"{where}: 'parameters_from' needs 'file' and 'variables'")
        path = expand_path(str(spec["file"]), base, data_dir, where)
        if not path.is_file():
            raise CalibrationError(
                f"{where}: the parameters come from {path}, which does not exist; check "
                f"${DATA_ENV} or give the file"
            )
        arrays = load_mat_arrays(path)
        out: dict[str, Any] = {}
        scale = dict(spec.get("scale") or {})
        for name, var in dict(spec.get("variables") or {}).items():
            if var not in arrays:
                have = ", ".join(sorted(arrays)) or "none"
                raise CalibrationError(
                    f"{path}: variable {var!r} is missing (needed for {where}); it has: {have}"
                )
            value = arrays[var] * float(scale.get(name, 1.0))
            out[name] = value.ravel().tolist() if min(value.shape) == 1 else value.tolist()
        out.update({k: v for k, v in dict(spec.get("fixed") or {}).items()})
        return out

    return resolve


def read_calibration_file(path: str | Path, *, data_dir: Path | None = None) -> Calibration:
    """Read one calibration file (YAML or JSON).

    Parameters
    ----------
    path
        The file.
    data_dir
        Replaces ``$GAITSCOPE_DATA`` in ``parameters_from`` paths.
    """
    path = Path(path)
    data = parse_mapping(path)
    return calibration_from_dict(data, str(path), resolver(path.parent, data_dir))


def _plain(value: Any) -> Any:
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


class _Dumper(yaml.SafeDumper):
    """Lists of numbers on one line (matrices read row by row); mappings in block style."""


def _represent_list(dumper: yaml.SafeDumper, data: list[Any]) -> yaml.Node:
    scalars = all(isinstance(v, (int, float, str)) for v in data)
    return dumper.represent_sequence(
        "tag:yaml.org,2002:seq", data, flow_style=bool(data) and scalars
    )


_Dumper.add_representer(list, _represent_list)


def calibration_text(calibration: Calibration | Mapping[str, Any], fmt: str = "yaml") -> str:
    """The file content for ``calibration`` (``yaml`` or ``json``)."""
    data = _plain(calibration.to_dict() if isinstance(calibration, Calibration) else calibration)
    if fmt == "json":
        return json.dumps(data, indent=2) + "\n"
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, allow_unicode=True, width=100)
