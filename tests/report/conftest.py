"""Recordings the report tests share: a simulated GaitWatch walk written to a .mat file (so
the header has a file and its SHA-256), its standing part (no gait), and their analyses."""

from __future__ import annotations

from dataclasses import dataclass
from datetime import date
from pathlib import Path

import numpy as np
import pytest

import gaitscope
from gaitscope.gait import GaitResult, analyse
from gaitscope.pipeline import Result
from gaitscope.report import PatientInfo
from gaitscope.simulate import simulate
from tests.gait.recordings import subset


@dataclass(frozen=True)
class Session:
    path: Path | None
    processed: Result
    gait: GaitResult


@pytest.fixture(scope="session")
def walk_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A 50 s simulated GaitWatch walk (two 180° turns) as a lab .mat file."""
    path = tmp_path_factory.mktemp("report") / "GaitWatch_walk.mat"
    simulate("gaitwatch", 50.0, seed=3).write(path)
    return path


@pytest.fixture(scope="session")
def walk(walk_file: Path) -> Session:
    processed = gaitscope.process(gaitscope.read(walk_file))
    return Session(walk_file, processed, analyse(processed))


#: The slow simulated walker's prescribed gait speed (m/s) and cadence (steps/min).
SLOW_SPEED_M_S, SLOW_CADENCE_SPM = 0.6, 90.0


@pytest.fixture(scope="session")
def slow_walk() -> Session:
    """A 50 s simulated GaitWatch walk at ``SLOW_SPEED_M_S`` (0.8 m strides)."""
    sim = simulate(
        "gaitwatch", 50.0, seed=3, speed_m_s=SLOW_SPEED_M_S, cadence_spm=SLOW_CADENCE_SPM
    )
    processed = gaitscope.process(sim.recording())
    return Session(None, processed, analyse(processed))


@pytest.fixture(scope="session")
def standing(walk: Session) -> Session:
    """The first 4 s of the walk: the walker stands (no gait)."""
    rec = walk.processed.recording
    keep = np.flatnonzero(rec.time < 4.0)
    processed = gaitscope.process(subset(rec, keep))
    return Session(None, processed, analyse(processed))


@pytest.fixture
def patient() -> PatientInfo:
    return PatientInfo(
        id="P-017", name="Jane Doe", birth_date=date(1951, 3, 2), sex="female",
        session_date=date(2026, 11, 30), condition="OFF medication", clinician="Dr A. Smith",
    )  # fmt: skip


@pytest.fixture(scope="session")
def insoles() -> Session:
    """A 40 s simulated ECnsole walk (another device: a comparison warns)."""
    processed = gaitscope.process(simulate("ecnsole", 40.0, seed=1).recording())
    return Session(None, processed, analyse(processed))
