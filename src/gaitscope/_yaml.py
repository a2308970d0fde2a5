"""YAML parsing with libyaml's C loader when PyYAML was built with it (ten times faster).

Device descriptions and calibration files are read on every run; with the pure-Python
loader they cost a tenth of a second of a one-hour recording's processing.
"""

from __future__ import annotations

from typing import Any

import yaml

_Loader: type[yaml.SafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_yaml(text: str) -> Any:
    """The document in ``text``, parsed as YAML's safe subset (as ``yaml.safe_load``)."""
    return yaml.load(text, Loader=_Loader)
