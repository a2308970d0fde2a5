"""``/api/algorithms``: the orientation-algorithm registry, from which the GUI builds its forms."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter

from gaitscope.exceptions import GaitScopeError
from gaitscope.server.schemas import AlgorithmOut

router = APIRouter(tags=["algorithms"])


def _registry() -> Any:
    try:
        from gaitscope import orientation
    except ImportError as exc:  # the orientation layer failed to import: say so, once
        raise GaitScopeError(f"the orientation algorithms are not available ({exc})") from None
    return orientation


@router.get("/algorithms")
def list_algorithms() -> list[AlgorithmOut]:
    """Every orientation algorithm (built-in and plugins) with its typed parameters."""
    return [AlgorithmOut(**info.to_json()) for info in _registry().list_algorithms()]


@router.get("/algorithms/{name}")
def get_algorithm(name: str) -> AlgorithmOut:
    """One algorithm by name."""
    return AlgorithmOut(**_registry().get_algorithm(name).to_json())
