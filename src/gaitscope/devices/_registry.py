"""Loading device descriptions: the built-in ones and user YAML files."""

from __future__ import annotations

from functools import cache
from importlib import resources
from pathlib import Path

from gaitscope._validation import parse_yaml_model
from gaitscope._yaml import read_user_text
from gaitscope.devices import _spec_cache
from gaitscope.devices._spec import DeviceSpec
from gaitscope.exceptions import DeviceError

_SPEC_PACKAGE = "gaitscope.devices.specs"


def parse_device(text: str, source: str = "<device>") -> DeviceSpec:
    """Validate a device description given as YAML text; errors name the field."""
    return parse_yaml_model(text, source, DeviceSpec, "device description", DeviceError)


def validate_builtin(files: list[tuple[str, str]]) -> dict[str, DeviceSpec]:
    """The built-in descriptions (file name, YAML text) validated, by id."""
    specs: dict[str, DeviceSpec] = {}
    for name, text in files:
        spec = parse_device(text, f"built-in {name}")
        specs[spec.id] = spec
    return specs


def builtin_files() -> list[tuple[str, str]]:
    """(file name, YAML text) of each built-in description, by name."""
    entries = sorted(resources.files(_SPEC_PACKAGE).iterdir(), key=lambda e: e.name)
    return [(e.name, e.read_text(encoding="utf-8")) for e in entries if e.name.endswith(".yaml")]


@cache
def _builtin_specs() -> dict[str, DeviceSpec]:
    """Validated once per installation and kept (:mod:`gaitscope.devices._spec_cache`)."""
    files = builtin_files()
    key = _spec_cache.cache_key(files)
    cached = _spec_cache.load_cached(key) if key is not None else None
    if cached is not None and all(isinstance(s, DeviceSpec) for s in cached.values()):
        return cached
    specs = validate_builtin(files)
    if key is not None:
        _spec_cache.store(key, specs)
    return specs


def builtin_devices() -> dict[str, DeviceSpec]:
    """The built-in device descriptions by id."""
    return dict(_builtin_specs())


def load_device(device: str | Path | DeviceSpec) -> DeviceSpec:
    """Return a device description from a built-in id, a YAML path, or a spec (returned as is)."""
    if isinstance(device, DeviceSpec):
        return device
    text = str(device)
    builtins = _builtin_specs()
    if text in builtins:
        return builtins[text]
    path = Path(text)
    if path.suffix.lower() in {".yaml", ".yml"} or path.exists():
        return parse_device(read_user_text(path, "device description file", DeviceError), str(path))
    known = ", ".join(sorted(builtins))
    raise DeviceError(
        f"unknown device {text!r}; built-in devices are: {known} (or give a YAML file)"
    )


def list_devices(extra: list[str | Path] | None = None) -> list[DeviceSpec]:
    """Built-in devices followed by the user device files in ``extra``."""
    return list(_builtin_specs().values()) + [load_device(p) for p in extra or []]
