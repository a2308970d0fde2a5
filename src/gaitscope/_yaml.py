"""YAML parsing with libyaml's C loader when PyYAML was built with it (ten times faster).

Device descriptions and calibration files are read on every run; with the pure-Python
loader they cost a tenth of a second of a one-hour recording's processing.
:func:`read_user_text` reads the text of a file the user names, with one message per refusal.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from gaitscope.exceptions import GaitScopeError

_Loader: type[yaml.SafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_yaml(text: str) -> Any:
    """The document in ``text``, parsed as YAML's safe subset (as ``yaml.safe_load``)."""
    return yaml.load(text, Loader=_Loader)


#: Byte-order marks accepted at the start of a user's file, with the codec that reads past them.
_BOMS = ((b"\xef\xbb\xbf", "utf-8-sig"), (b"\xff\xfe", "utf-16"), (b"\xfe\xff", "utf-16"))


def read_user_text(path: Path, what: str, error: type[GaitScopeError] = GaitScopeError) -> str:
    """The text of a file the user names (a configuration, a device description, a patient
    sidecar): UTF-8 with or without a byte-order mark, or UTF-16 with one (as Windows' editors
    save it). ``error`` names the file and ``what`` it is when it is missing, a folder,
    unreadable or in another encoding (then with the first offending byte)."""
    if path.is_dir():
        raise error(f"{path}: is a folder, not a {what}")
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise error(f"{path}: {what} not found") from None
    except OSError as exc:
        raise error(f"{path}: cannot read the {what} ({exc.strerror or exc})") from None
    codec = next((c for bom, c in _BOMS if data.startswith(bom)), "utf-8")
    if codec == "utf-8" and b"\x00" in data[:2048]:  # UTF-16 saved without its mark
        raise error(f"{path} looks like UTF-16 text without a byte-order mark: save it as UTF-8")
    try:
        return data.decode(codec)
    except UnicodeDecodeError as exc:
        byte = exc.object[exc.start]
        encoding = "UTF-8" if codec == "utf-8" else "UTF-16 (it starts with UTF-16's mark)"
        raise error(
            f"{path} is not {encoding} text (byte 0x{byte:02x} at position {exc.start}): "
            "save it as UTF-8"
        ) from None
