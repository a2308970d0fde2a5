"""Saving a fit into a calibration set of the server's calibration folder, never elsewhere.

The folder is the server's ``--calibration-dir`` or, without one, the user calibration folder
(where ``gaitscope calibrate`` writes too); both are searched by "Select calibration
parameters", so a saved file is selectable at once. A new set is a sub-folder named by its id.

What is written is shown first: a per-axis calibration (two-point, gyroscope) of an axis the
file lacks is merged into it (the other axes are kept, nothing is overwritten); a calibration
that replaces calibrated axes — or a whole 3-axis model — is an overwrite and needs the user's
explicit confirmation. The file is written atomically by the library's ``save_calibration``.
"""

from __future__ import annotations

import dataclasses
import difflib
import re
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from gaitscope.calibration import (
    SET_FILE,
    Calibration,
    CalibrationSet,
    calibration_text,
    create_set,
    list_sets,
    merge_axes,
    read_calibration_file,
    save_calibration,
    user_root,
)
from gaitscope.exceptions import GaitScopeError
from gaitscope.server._calibration_schemas import ParameterChange, SaveDiffOut, SaveTarget
from gaitscope.server._calibration_store import StoredFit
from gaitscope.server._paths import PathNotAllowedError
from gaitscope.server.config import Settings

#: Ids of new sets: lower-case letters, digits, ``-`` and ``_``, starting with a letter or digit.
SET_NAME = re.compile(r"^[a-z0-9][a-z0-9_-]{0,63}$")


class OverwriteNotConfirmedError(GaitScopeError):
    """Saving would replace calibrated axes and the user has not confirmed it."""


def calibration_folder(settings: Settings) -> Path:
    """Where the server creates and writes calibration sets."""
    folder = settings.calibration_dir if settings.calibration_dir is not None else user_root()
    return Path(folder).expanduser().resolve()


def writable_sets(settings: Settings, device: str | None = None) -> list[CalibrationSet]:
    """The sets inside the calibration folder (for ``device`` when given)."""
    folder = calibration_folder(settings)
    return [
        s
        for s in list_sets(device, roots=[folder])
        if s.path.resolve().parent == folder or s.path.resolve() == folder
    ]


@dataclass(frozen=True)
class Target:
    """The set folder a fit goes to."""

    set_id: str
    folder: Path
    exists: bool
    label: str = ""
    files: dict[tuple[str, str], Path] = dataclasses.field(default_factory=dict)


def resolve_target(settings: Settings, target: SaveTarget, device: str) -> Target:
    """The set to write into: an existing writable set of ``device``, or a new one.

    Raises
    ------
    GaitScopeError
        For no or two choices, an unknown or read-only set, another device's set, or a new
        name that is not a plain identifier or already names a set.
    """
    if (target.set_id is None) == (target.new_set is None):
        raise GaitScopeError("choose an existing calibration set (set_id) or name a new one")
    folder = calibration_folder(settings)
    if target.set_id is not None:
        for s in writable_sets(settings):
            if s.id == target.set_id:
                if s.device != device:
                    raise GaitScopeError(
                        f"calibration set {s.id!r} is for device {s.device!r}, not {device!r}; "
                        "choose another set or create one"
                    )
                return Target(s.id, s.path.resolve(), True, s.label, dict(s.files))
        mine = ", ".join(s.id for s in writable_sets(settings, device)) or "none yet"
        raise GaitScopeError(
            f"no calibration set {target.set_id!r} in the server's calibration folder {folder} "
            f"(sets there for {device}: {mine}); shipped and other sets are read-only"
        )
    name = (target.new_set or "").strip()
    if not SET_NAME.match(name):
        raise PathNotAllowedError(
            f"{name!r}: a new calibration set needs a plain name of lower-case letters, digits, "
            "'-' and '_' (no folders), e.g. gaitwatch-2024-05-02"
        )
    taken = {s.id for s in list_sets(roots=[folder])}
    if name in taken or (folder / name).exists() or (folder / name).is_symlink():
        raise GaitScopeError(f"a calibration set {name!r} exists already; choose it or rename")
    return Target(name, folder / name, False, target.label.strip())


@dataclass(frozen=True)
class Plan:
    """What saving will write, and whether it replaces calibrated axes."""

    target: Target
    file: Path
    existing: Path | None
    result: Calibration
    overwrite_needed: bool
    kept_axes: tuple[str, ...]
    note: str


def plan_save(settings: Settings, fit: StoredFit, target: SaveTarget) -> Plan:
    """What saving ``fit`` into ``target`` writes (nothing is written)."""
    where = resolve_target(settings, target, fit.device)
    new = fit.calibration
    name = f"{fit.unit}.{fit.sensor}.yaml"
    existing = where.files.get((fit.unit, fit.sensor))
    if existing is None:
        what = "a new calibration set" if not where.exists else f"set {where.set_id!r}"
        note = f"{name} is new in {what}: nothing is overwritten"
        return Plan(where, where.folder / name, None, new, False, (), note)
    old = read_calibration_file(existing)
    merged = merge_axes(old, new)
    if merged is not None:
        others = tuple(a for a in old.axes if a not in new.axes)
        note = f"axis {', '.join(new.axes)} is added to {existing.name}; its other axes are kept"
        return Plan(where, where.folder / name, existing, merged, False, others, note)
    replacing = merge_axes(old, new, replace=True)  # per-axis models keep their other axes
    result = replacing if replacing is not None else new
    kept = tuple(a for a in old.axes if a not in new.axes) if replacing is not None else ()
    replaced = [a for a in old.axes if a not in kept]
    note = (
        f"{existing.name} already calibrates {', '.join(replaced)}: saving replaces "
        + ("those axes" if kept else "the whole file")
        + (f" and keeps {', '.join(kept)}" if kept else "")
        + "; confirm the overwrite"
    )
    return Plan(where, where.folder / name, existing, result, True, kept, note)


def _flat(prefix: str, value: Any, out: dict[str, float]) -> None:
    if isinstance(value, dict):
        for k, v in value.items():
            _flat(f"{prefix}.{k}" if prefix else str(k), v, out)
    elif isinstance(value, list | tuple | np.ndarray):
        for i, v in enumerate(value):
            _flat(f"{prefix}[{i}]", v, out)
    elif isinstance(value, int | float) and not isinstance(value, bool):
        out[prefix] = float(value)


def parameter_changes(old: Calibration | None, new: Calibration) -> list[ParameterChange]:
    """Every parameter of ``old`` and ``new``, before and after (None where absent)."""
    before: dict[str, float] = {}
    after: dict[str, float] = {}
    if old is not None:
        _flat("", old.parameters(), before)
    _flat("", new.parameters(), after)
    names = list(after) + [n for n in before if n not in after]
    return [ParameterChange(name=n, before=before.get(n), after=after.get(n)) for n in names]


def diff(plan: Plan) -> SaveDiffOut:
    """The saving plan as the screen shows it: parameters and file text before and after."""
    before_text = plan.existing.read_text(encoding="utf-8") if plan.existing is not None else ""
    after_text = calibration_text(plan.result, "yaml")
    old = read_calibration_file(plan.existing) if plan.existing is not None else None
    unified = "".join(
        difflib.unified_diff(
            before_text.splitlines(keepends=True),
            after_text.splitlines(keepends=True),
            fromfile=f"{plan.target.set_id}/{plan.existing.name if plan.existing else '(none)'}",
            tofile=f"{plan.target.set_id}/{plan.file.name}",
        )
    )
    return SaveDiffOut(
        set_id=plan.target.set_id,
        set_exists=plan.target.exists,
        file_name=plan.file.name,
        file_exists=plan.existing is not None,
        overwrite_needed=plan.overwrite_needed,
        kept_axes=list(plan.kept_axes),
        note=plan.note,
        changes=parameter_changes(old, plan.result),
        before_text=before_text,
        after_text=after_text,
        unified_diff=unified,
    )


def save(
    settings: Settings, fit: StoredFit, target: SaveTarget, overwrite: bool
) -> tuple[Target, Path]:
    """Write ``fit`` as :func:`plan_save` describes it; the set and the file written.

    Raises
    ------
    OverwriteNotConfirmedError
        When saving would replace calibrated axes and ``overwrite`` is False (nothing written).
    """
    plan = plan_save(settings, fit, target)
    if plan.overwrite_needed and not overwrite:
        raise OverwriteNotConfirmedError(
            f"{plan.note}. Nothing was written: tick 'Overwrite' to replace it"
        )
    folder = plan.target.folder
    created = False
    if not plan.target.exists:
        folder.parent.mkdir(parents=True, exist_ok=True)
        create_set(folder, plan.target.set_id, fit.device, label=plan.target.label)
        created = True
    try:
        path = save_calibration(
            folder,
            fit.unit,
            fit.sensor,
            plan.result,
            force=plan.existing is not None,
            device=fit.device,
        )
    except BaseException:
        if created and [p.name for p in folder.iterdir()] == [SET_FILE]:
            shutil.rmtree(folder, ignore_errors=True)
        raise
    return plan.target, path
