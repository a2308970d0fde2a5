"""Simulated recordings (with ground truth) shared by the pipeline tests."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import gaitscope
from gaitscope.simulate import simulate


@pytest.fixture(scope="session")
def gaitwatch_walk(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, np.ndarray]]:
    """A 40 s simulated GaitWatch walk written as a .mat file, and its ground truth arrays."""
    folder = tmp_path_factory.mktemp("walk")
    path = folder / "GaitWatch_walk.mat"
    simulate("gaitwatch", 40.0, seed=3).write(path)
    truth = dict(np.load(folder / "GaitWatch_walk.truth.npz"))
    return path, truth


@pytest.fixture(scope="session")
def gaitwatch_rec(gaitwatch_walk: tuple[Path, dict[str, np.ndarray]]) -> gaitscope.Recording:
    return gaitscope.read(gaitwatch_walk[0])


@pytest.fixture(scope="session")
def ecnsole_rec(tmp_path_factory: pytest.TempPathFactory) -> gaitscope.Recording:
    path = tmp_path_factory.mktemp("insoles") / "insoles.csv"
    simulate("ecnsole", 30.0, seed=4).write(path)
    return gaitscope.read(path)
