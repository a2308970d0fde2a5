"""Patient and session fields of a report (a YAML sidecar or typed in the app), anonymisation.

A sidecar (``walk.patient.yaml``) holds any of::

    id: P-017
    name: Jane Doe
    birth_date: 1951-03-02      # or age: 73
    sex: female
    session_date: 2026-11-30
    condition: OFF medication
    clinician: Dr A. Smith
    notes: first visit after DBS programming

Anonymising drops the names (``name``, ``clinician``) and shifts every date by the same
whole number of days (so intervals and the age stay right), and says so in the report.
"""

from __future__ import annotations

import secrets
from datetime import date, datetime, timedelta
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, ValidationInfo, field_validator

from gaitscope._yaml import read_user_text
from gaitscope.exceptions import GaitScopeError
from gaitscope.report._yaml_files import located_errors, parse_mapping


class PatientError(GaitScopeError):
    """A patient file is missing or has a bad field (named with its line)."""


class PatientInfo(BaseModel):
    """Who was recorded, when and in which condition (every field optional)."""

    model_config = ConfigDict(extra="forbid")

    id: str | None = None
    name: str | None = None
    birth_date: date | None = None
    age: float | None = Field(default=None, ge=0, le=130, description="Age in years.")
    sex: Literal["female", "male", "other"] | None = None
    session_date: date | None = None
    condition: str | None = None
    clinician: str | None = None
    notes: str | None = None

    @field_validator("session_date")
    @classmethod
    def _after_birth(cls, session: date | None, info: ValidationInfo) -> date | None:
        """A session after the birth date, at the age given (when both are given)."""
        birth, age = info.data.get("birth_date"), info.data.get("age")
        if session is None or birth is None:
            return session
        if birth > session:
            raise ValueError(f"the session ({session}) is before the birth date ({birth})")
        years = _whole_years(birth, session)
        if age is not None and abs(age - years) > 1:
            raise ValueError(f"the age given ({age:g} y) is not the {years:g} y from birth_date "
                             "to session_date: give one, or make them agree")  # fmt: skip
        return session

    def age_years(self) -> float | None:
        """``age``, else the whole years from ``birth_date`` to ``session_date``."""
        if self.age is not None:
            return self.age
        if self.birth_date is None or self.session_date is None:
            return None
        return _whole_years(self.birth_date, self.session_date)

    def anonymised(self, shift_days: int) -> PatientInfo:
        """Without names, every date moved ``shift_days`` days earlier; the age is kept."""
        age = self.age_years()

        def shift(d: date | None) -> date | None:
            return None if d is None else d - timedelta(days=shift_days)

        return self.model_copy(
            update={
                "name": None,
                "clinician": None,
                "birth_date": shift(self.birth_date),
                "session_date": shift(self.session_date),
                "age": age,
            }
        )


def _whole_years(birth: date, on: date) -> float:
    """Whole years from ``birth`` to ``on``."""
    return float(on.year - birth.year - ((on.month, on.day) < (birth.month, birth.day)))


def random_shift_days() -> int:
    """A random date shift of 1 to 3650 days for anonymising."""
    return 1 + secrets.randbelow(3650)


def shift_datetime(value: datetime | None, shift_days: int | None) -> datetime | None:
    """``value`` moved ``shift_days`` days earlier (unchanged when ``shift_days`` is None)."""
    if value is None or shift_days is None:
        return value
    return value - timedelta(days=shift_days)


def load_patient(path: str | Path) -> PatientInfo:
    """Read a patient sidecar YAML; errors name the file, the line and the field."""
    path = Path(path)
    text = read_user_text(path, "patient file", PatientError)
    expected = "a patient file is a mapping (id, name, session_date, ...)"
    data = parse_mapping(text, str(path), expected, PatientError)
    try:
        return PatientInfo.model_validate(data)
    except ValidationError as exc:
        found = [(e["loc"], e["msg"]) for e in exc.errors()]
        raise PatientError(f"{path}: {located_errors(text, found)}") from None
