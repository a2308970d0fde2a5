"""Turning pydantic validation errors into the one-line messages users see."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

from pydantic import ValidationError


def error_items(errors: Iterable[Mapping[str, Any]], skip: tuple[str, ...] = ()) -> list[str]:
    """``"figures.1.rows: Input should be ..."`` per problem; location parts in ``skip`` dropped."""
    items = []
    for e in errors:
        where = ".".join(str(p) for p in e.get("loc", ()) if p not in skip) or "(top level)"
        items.append(f"{where}: {e.get('msg', 'invalid')}")
    return items


def describe(exc: ValidationError) -> str:
    """All problems of ``exc`` on one line, separated by semicolons."""
    return "; ".join(error_items(exc.errors()))
