"""Simulated recordings shared by the simulator's tests (module-independent, session-scoped)."""

from __future__ import annotations

import pytest

from gaitscope.simulate import Simulation, simulate

#: Options that switch off every random sensor error (rounding to counts remains).
CLEAN = {"noise_scale": 0.0, "gyro_drift_dps": 0.0, "mag_spikes_per_min": 0.0, "mag_drop_rate": 0.0}


@pytest.fixture(scope="session")
def clean_walk() -> Simulation:
    """60 s of GaitWatch walking (10 m walkway), no noise, no drift, no spikes."""
    return simulate("gaitwatch", 60.0, seed=3, **CLEAN)


@pytest.fixture(scope="session")
def clean_hanging_walk() -> Simulation:
    """``clean_walk`` with the hanging legs (the normative thigh and knee curves unchanged)."""
    return simulate("gaitwatch", 60.0, seed=3, leg_model="hanging", **CLEAN)


@pytest.fixture(scope="session")
def noisy_walk() -> Simulation:
    """60 s of GaitWatch walking with the default sensor errors."""
    return simulate("gaitwatch", 60.0, seed=4, mag_spikes_per_min=6.0)


@pytest.fixture(scope="session")
def insole_walk() -> Simulation:
    """90 s of ECnsole walking (lab-like random calibration), no sensor errors."""
    return simulate("ecnsole", 90.0, seed=5, randomize_calibration=True, **CLEAN)


@pytest.fixture(scope="session")
def calibrated_walk() -> Simulation:
    """GaitWatch with a calibration part before 40 s of walking, no sensor errors."""
    return simulate("gaitwatch", 40.0, seed=6, with_calibration=True, **CLEAN)
