"""The magnetometer screen's reference field: typed in, IGRF at a place and date, or the lab's."""

from __future__ import annotations

import datetime as dt

from gaitscope.calibration import geomagnetic_field
from gaitscope.constants import MUNICH_FIELD_GAUSS
from gaitscope.exceptions import ParameterError
from gaitscope.recording import Recording
from gaitscope.server._calibration_schemas import FieldChoice, FieldOut


def resolve_field(choice: FieldChoice | None, rec: Recording | None) -> FieldOut:
    """The magnetometer's reference intensity: typed in, IGRF at a place, or the lab's."""
    choice = choice or FieldChoice()
    located = choice.lat is not None or choice.lon is not None
    if choice.gauss is not None and located:
        raise ParameterError("give either the field intensity or a location (lat, lon), not both")
    if located:
        if choice.lat is None or choice.lon is None:
            raise ParameterError("a location needs both latitude and longitude")
        when = choice.date or (
            rec.start_time.date().isoformat() if rec is not None and rec.start_time else None
        )
        f = geomagnetic_field(choice.lat, choice.lon, choice.alt_km, when)
        return FieldOut(
            gauss=f.intensity_gauss,
            source=(
                f"IGRF at {choice.lat:g}°, {choice.lon:g}°, {choice.alt_km:g} km, "
                f"{when or dt.date.today().isoformat()}: {f.intensity_gauss:.6f} G"
            ),
            inclination_deg=f.inclination_deg,
            declination_deg=f.declination_deg,
        )
    if choice.gauss is not None:
        return FieldOut(gauss=choice.gauss, source=f"field {choice.gauss:g} G (typed in)")
    return FieldOut(gauss=MUNICH_FIELD_GAUSS, source=f"field {MUNICH_FIELD_GAUSS:g} G (the lab's)")
