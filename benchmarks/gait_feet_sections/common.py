"""What the foot sections of the gait validation share: the Markdown table."""

from __future__ import annotations

from typing import Any


def table(header: list[str], rows: list[list[Any]]) -> None:
    """A Markdown table (the format of gait_sections/common.py)."""
    from gait_sections.common import table as markdown

    markdown(header, rows)
