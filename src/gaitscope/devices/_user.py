"""The user's device folder: descriptions written by the app's device editor (or by hand).

Every ``*.yaml`` in the folder is a device description offered besides the built-in ones. The
folder is ``$GAITSCOPE_DEVICE_DIR``, else ``gaitscope/devices`` in the XDG data folder
(``~/.local/share/gaitscope/devices``).
"""

from __future__ import annotations

from pathlib import Path

from gaitscope._yaml import read_user_text
from gaitscope.devices._registry import parse_device
from gaitscope.devices._spec import DeviceSpec
from gaitscope.exceptions import DeviceError

#: Environment variable naming the user's device folder.
USER_DEVICE_DIR_ENV = "GAITSCOPE_DEVICE_DIR"


def user_device_dir() -> Path:
    """The user's device folder (it may not exist yet)."""
    from gaitscope._io import user_data_dir

    return user_data_dir("devices", USER_DEVICE_DIR_ENV)


def user_devices(folder: Path) -> tuple[list[tuple[DeviceSpec, Path]], list[str]]:
    """The valid descriptions in ``folder`` (by file name) and one message per invalid file."""
    found: list[tuple[DeviceSpec, Path]] = []
    problems: list[str] = []
    if not folder.is_dir():
        return found, problems
    for path in sorted(folder.glob("*.yaml")):
        try:
            text = read_user_text(path, "device description file", DeviceError)
            found.append((parse_device(text, str(path)), path))
        except DeviceError as exc:
            problems.append(f"{path.name}: {exc}")
    return found, problems


def save_user_device(
    yaml_text: str, folder: Path, *, taken: set[str], overwrite: bool = False
) -> tuple[DeviceSpec, Path]:
    """Validate ``yaml_text`` and write it to ``folder/<id>.yaml`` atomically.

    ``taken`` are the ids of the devices known from elsewhere (built-in, files given on the
    command line): a description may not reuse one. A file of the folder is replaced only
    with ``overwrite``.
    """
    from gaitscope._io import write_text_atomic

    spec = parse_device(yaml_text, "the new description")
    path = folder / f"{spec.id}.yaml"
    if spec.id in taken:
        raise DeviceError(f"id {spec.id!r} is already a known device: choose another id")
    if path.exists() and not overwrite:
        raise DeviceError(
            f"{path.name} already exists in the device folder: choose another id, or replace it"
        )
    write_text_atomic(path, yaml_text, overwrite=True)
    return spec, path
