"""Third-party algorithms through a real ``gaitscope.orientation`` entry point."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from gaitscope.orientation import (
    SegmentSignals,
    apply,
    estimate,
    get_algorithm,
    list_algorithms,
    plugin_errors,
    reload_plugins,
)
from tests.plugin_dist import install_plugin

PLUGIN = '''
"""A tiny third-party orientation algorithm: pitch from the gyroscope, scaled."""
import numpy as np
from gaitscope.orientation import SegmentOrientation
from gaitscope.params import ParamSpec


class ScaledGyro:
    name = "scaled_gyro"
    label = "Scaled Gyro"
    kind = "angle"
    requires = ("gyr",)
    outputs = ("pitch",)
    help = "Integrated gyroscope Y times a gain."
    params = (ParamSpec(name="gain", label="Gain", default=2.0, min=0.0, max=10.0),)

    def apply(self, signals, params):
        pitch = np.cumsum(signals.axis("gyr", "y")) / signals.fs * params["gain"]
        return SegmentOrientation(algorithm=self.name, angles={"pitch": pitch},
                                  frame=signals.frame, params=params,
                                  segment=signals.segment, fs=signals.fs)


ALGORITHM = ScaledGyro()


def angles_only(signals, params):
    return {"pitch": np.zeros(signals.n_samples)}


class AnglesOnly:
    name = "angles_only"
    label = "Zero"
    kind = "angle"
    requires = ("gyr",)
    apply = staticmethod(angles_only)


ZERO = AnglesOnly()


class Clash(ScaledGyro):
    name = "kf"


CLASH = Clash()


# Declared exactly as a built-in algorithm module declares its own (orientation/algorithms/).
from gaitscope.orientation.algorithms.madgwick import PARAMS, estimate_madgwick
from gaitscope.orientation.core.orientation_unit import orientation_algorithm

MADGWICK_COPY = orientation_algorithm(
    name="madgwick_copy", label="Madgwick copy", params=PARAMS, help="The built-in, again.",
    estimate=estimate_madgwick,
)
ALGORITHMS = (MADGWICK_COPY,)
'''


def _install(tmp: Path, entry_points: str) -> Path:
    """A module plus a dist-info directory declaring its entry points, as pip would leave it."""
    return install_plugin(tmp, "gs_demo_plugin", PLUGIN, entry_points)


@pytest.fixture
def plugin_path(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    monkeypatch.syspath_prepend(str(tmp_path))
    yield tmp_path
    monkeypatch.delitem(sys.modules, "gs_demo_plugin", raising=False)
    monkeypatch.undo()
    reload_plugins()


def test_plugin_is_listed_validated_and_runnable(plugin_path: Path) -> None:
    _install(
        plugin_path,
        "[gaitscope.orientation]\n"
        "scaled_gyro = gs_demo_plugin:ALGORITHM\n"
        "angles_only = gs_demo_plugin:ZERO\n",
    )
    found = {a.name for a in reload_plugins()}
    assert found == {"scaled_gyro", "angles_only"}
    names = [a.name for a in list_algorithms()]
    assert names.index("scaled_gyro") > names.index("vqf")  # after the built-ins
    info = get_algorithm("scaled_gyro")
    assert info.source == "gs-demo-plugin" and info.label == "Scaled Gyro"
    assert list(info.to_json()["params_schema"]["properties"]) == ["gain"]

    signals = SegmentSignals(fs=100.0, segment="arm", gyr={"y": np.full(200, 10.0)})
    result = apply("scaled_gyro", signals, {"gain": 3.0})
    np.testing.assert_allclose(result.angles["pitch"][-1], 200 * 10.0 / 100.0 * 3.0)
    assert result.params == {"gain": 3.0}
    with pytest.raises(Exception, match=r"'gain'.*above the maximum"):
        apply("scaled_gyro", signals, {"gain": 11.0})
    # A plugin may return its angles as a plain mapping.
    zero = apply("angles_only", signals)
    assert zero.algorithm == "angles_only" and not np.any(zero.angles["pitch"])


def test_a_plugin_declared_like_a_built_in_runs_like_it(plugin_path: Path) -> None:
    _install(plugin_path, "[gaitscope.orientation]\nmadgwick_copy = gs_demo_plugin:MADGWICK_COPY\n")
    assert [a.name for a in reload_plugins()] == ["madgwick_copy"]
    copy, builtin = get_algorithm("madgwick_copy"), get_algorithm("madgwick")
    assert copy.source == "gs-demo-plugin" and builtin.source == "gaitscope"
    assert copy.to_json() | {"name": "", "label": "", "help": "", "source": ""} == (
        builtin.to_json() | {"name": "", "label": "", "help": "", "source": ""}
    )
    rng = np.random.default_rng(3)
    gyr = rng.normal(0.0, 0.5, (300, 3))
    acc = rng.normal(0.0, 0.3, (300, 3)) + np.array([0.0, 0.0, -9.81])
    mag = rng.normal(0.0, 0.05, (300, 3)) + np.array([0.2, 0.0, 0.4])
    ours = estimate("madgwick_copy", fs=100.0, gyr=gyr, acc=acc, mag=mag)
    np.testing.assert_array_equal(
        ours.quat, estimate("madgwick", fs=100.0, gyr=gyr, acc=acc, mag=mag).quat
    )
    signals = SegmentSignals(
        fs=100.0,
        segment="trunk",
        gyr=dict(zip("xyz", np.degrees(gyr).T, strict=True)),
        acc=dict(zip("xyz", acc.T / 9.80665, strict=True)),
    )
    assert apply("madgwick_copy", signals).algorithm == "madgwick_copy"


def test_broken_plugin_is_reported_and_the_built_ins_survive(plugin_path: Path) -> None:
    _install(
        plugin_path,
        "[gaitscope.orientation]\n"
        "missing = gs_demo_plugin:NOT_THERE\n"
        "clash = gs_demo_plugin:CLASH\n",
    )
    with pytest.warns(RuntimeWarning):
        reload_plugins()
    errors = plugin_errors()
    assert any("'missing'" in e and "could not be loaded" in e for e in errors)
    assert any("reuses the name 'kf'" in e for e in errors)
    assert get_algorithm("kf").source == "gaitscope"
