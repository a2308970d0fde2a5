"""The API models' base and error, and the library models answered as they are.

Each route family has its own module of request and response models (``_session_schemas``,
``_file_schemas``, ``_device_schemas``, ``_gait_schemas``...); the front end's types are generated
from them (``make api-types``).
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from gaitscope.orientation import AlgorithmInfo as AlgorithmInfo
from gaitscope.params import ParamSchema as ParamSchema
from gaitscope.params import ParamsSchema as ParamsSchema
from gaitscope.params import ParamValue as ParamValue


class _Out(BaseModel):
    model_config = ConfigDict(extra="forbid", json_schema_serialization_defaults_required=True)


# -- errors -----------------------------------------------------------------------------------
class FieldProblemOut(_Out):
    """One field of a refused request and why (a form shows it beside the field)."""

    field: list[str] = Field(description="Where the field is in the body: ['patient', 'age'].")
    message: str = Field(description="Why it is refused, in words.")


class ErrorOut(_Out):
    """An error: one message for the user. When a file cannot be opened, also what the app
    can offer instead (``kind``: the file is not recognised, or its device's reader refused
    it; ``devices``: the devices to choose from). A refused request body also lists its
    fields' problems (``problems``)."""

    detail: str
    kind: Literal["unrecognised", "unreadable"] | None = None
    file_name: str | None = None
    devices: list[str] | None = None
    problems: list[FieldProblemOut] | None = None
