"""The IGRF reference field."""

from __future__ import annotations

import datetime as dt

import pytest

from gaitscope.calibration import geomagnetic_field, local_field
from gaitscope.constants import MUNICH_FIELD_GAUSS
from gaitscope.exceptions import ParameterError


def test_munich_2014_matches_the_labs_value() -> None:
    # Munich (48.14° N, 11.58° E, 0.52 km): the lab used 0.482352 G
    assert local_field(48.14, 11.58, 0.52, dt.date(2014, 3, 2)) == pytest.approx(
        MUNICH_FIELD_GAUSS, abs=0.001
    )


def test_direction_of_the_field_in_munich() -> None:
    f = geomagnetic_field(48.14, 11.58, 0.52, "2014-03-02")
    # inclination ≈ 64° down (docs/conventions.md, the simulator's Munich field); declination
    # maps of the World Magnetic Model put Munich at 2–3° east in 2014
    assert f.inclination_deg == pytest.approx(64.0, abs=1.0)
    assert 1.5 < f.declination_deg < 4.0
    assert f.north_east_down_gauss[2] > 0


def test_southern_hemisphere_points_up() -> None:
    f = geomagnetic_field(-33.9, 151.2, 0.0, "2020-01-01")  # Sydney
    assert f.inclination_deg < -50


def test_bad_input() -> None:
    with pytest.raises(ParameterError, match="latitude 95"):
        local_field(95.0, 0.0)
    with pytest.raises(ParameterError, match="IGRF model covers"):
        local_field(48.0, 11.0, 0.0, "1850-01-01")
    with pytest.raises(ParameterError, match="ISO date"):
        local_field(48.0, 11.0, 0.0, "March 2014")
