"""The gait registry, its configuration and third-party plugins through the entry point."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from gaitscope.exceptions import GaitScopeError, ParameterError
from gaitscope.gait import (
    GaitConfig,
    GaitUnit,
    analyse_units,
    get_algorithm,
    list_algorithms,
    plugin_errors,
    reload_plugins,
)
from tests.plugin_dist import install_plugin


def test_builtins_are_listed_by_family_and_segment() -> None:
    assert "shank_gyro" in [a.name for a in list_algorithms("events", "shank")]
    assert "shank_gyro" not in [a.name for a in list_algorithms("events", "trunk")]
    info = get_algorithm("shank_gyro")
    assert info.family == "events" and info.requires == ("gyr",)
    spec = next(p for p in info.params if p.name == "min_swing_peak_dps")
    assert spec.unit == "deg/s" and spec.default == 40.0
    assert next(iter(info.to_json()["params_schema"]["properties"])) == "swing_filter_hz"
    with pytest.raises(ParameterError, match="unknown gait algorithm 'nope'; known: shank_gyro"):
        get_algorithm("nope")


def test_config_is_validated_through_the_specs() -> None:
    plan = GaitConfig().resolve()
    assert [i.name for i, _ in plan.events["shank"]] == ["shank_gyro"]
    assert plan.params_of("shank_gyro")["min_swing_peak_dps"] == 40.0
    cfg = GaitConfig.parse({"events": {"shank": {"shank_gyro": {"min_swing_peak_dps": 25}}}})
    assert cfg.resolve().params_of("shank_gyro")["min_swing_peak_dps"] == 25.0
    with pytest.raises(ParameterError, match=r"'min_swing_peak_dps'.*above the maximum"):
        GaitConfig.parse({"events": {"shank": {"shank_gyro": {"min_swing_peak_dps": 5000}}}})
    with pytest.raises(ParameterError, match="does not run on trunk units"):
        GaitConfig.parse({"events": {"trunk": {"shank_gyro": {}}}})
    with pytest.raises(ParameterError, match="is a events algorithm, not bouts"):
        GaitConfig.parse({"bouts": {"shank_gyro": {}}})
    with pytest.raises(GaitScopeError, match=r"invalid gait configuration: .*unknown_key"):
        GaitConfig.parse({"unknown_key": 1})
    # CLI-style overrides and the round trip through the explicit configuration
    cfg = GaitConfig().with_params({"walking_bouts": {"min_bout_strides": 5}})
    plan = cfg.resolve()
    assert plan.params_of("walking_bouts")["min_bout_strides"] == 5
    assert GaitConfig.parse(plan.to_config().model_dump()).resolve() == plan


def test_one_detectors_options_keep_the_segments_other_default_detectors() -> None:
    """Setting a foot-IMU parameter must not silently stop the pressure events of the feet."""
    foot = GaitConfig().with_params({"foot_imu": {"swing_filter_hz": 3}}).resolve().events["foot"]
    assert {info.name: p.get("swing_filter_hz") for info, p in foot} == {
        "foot_imu": 3.0,
        "pressure_insole": None,
    }
    # a configuration that names the foot's detectors still chooses them
    chosen = GaitConfig.parse({"events": {"foot": {"pressure_insole": {}}}})
    assert [i.name for i, _ in chosen.with_params({"pressure_insole": {"min_swing_s": 0.2}})
            .resolve().events["foot"]] == ["pressure_insole"]  # fmt: skip
    # a device's defaults for a detector that does not run do not make it run
    only = GaitConfig.parse({"events": {"foot": {"pressure_insole": {}}}})
    defaults = only.with_defaults({"foot_imu": {"swing_filter_hz": 3}}).resolve().events["foot"]
    assert [i.name for i, _ in defaults] == ["pressure_insole"]


def test_config_file_errors_name_the_file(tmp_path: Path) -> None:
    path = tmp_path / "gait.yaml"
    path.write_text("bouts: {walking_bouts: {min_bout_strides: zero}}\n")
    with pytest.raises(ParameterError, match=r"'min_bout_strides'.*not a number"):
        GaitConfig.load(path)
    with pytest.raises(GaitScopeError, match=r"missing\.yaml: gait configuration file not found"):
        GaitConfig.load(tmp_path / "missing.yaml")


PLUGIN = '''
"""A third-party gait event detector: a contact at every positive peak of acc z."""
import numpy as np
from gaitscope.gait import Events
from gaitscope.params import ParamSpec


class PeakContacts:
    name = "peak_contacts"
    label = "Peak contacts"
    family = "events"
    segments = ("foot",)
    requires = ("acc",)
    priority = 5
    params = (ParamSpec(name="level_g", label="Level", default=0.5, min=0.0, max=5.0, unit="g"),)

    def run(self, unit, params):
        z = unit.axis("acc", "z")
        up = np.flatnonzero((z[1:] >= params["level_g"]) & (z[:-1] < params["level_g"])) + 1
        return Events(unit.unit, unit.side, self.name, dict(params),
                      {"initial_contact": unit.time[up]})


DETECTOR = PeakContacts()


class Clash(PeakContacts):
    name = "shank_gyro"


CLASH = Clash()


class Louder(PeakContacts):
    params = (ParamSpec(name="level_g", label="Level", default=0.8, min=0.0, max=5.0, unit="g"),)


LOUDER = Louder()
'''


def _install(tmp: Path, entry_points: str) -> None:
    install_plugin(tmp, "gs_gait_plugin", PLUGIN, entry_points)


@pytest.fixture
def plugin_path(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    monkeypatch.syspath_prepend(str(tmp_path))
    yield tmp_path
    monkeypatch.delitem(sys.modules, "gs_gait_plugin", raising=False)
    monkeypatch.undo()
    reload_plugins()


def test_plugin_detector_runs_like_a_builtin(plugin_path: Path) -> None:
    _install(plugin_path, "[gaitscope.gait]\npeak_contacts = gs_gait_plugin:DETECTOR\n")
    assert [a.name for a in reload_plugins()] == ["peak_contacts"]
    info = get_algorithm("peak_contacts")
    assert info.source == "gs-gait-plugin" and info.family == "events"
    plan = GaitConfig().resolve()
    assert [i.name for i, _ in plan.events["foot"]][-1] == "peak_contacts"  # after built-ins
    # a foot stepping every second: acc z crosses 0.5 g once per second
    fs, n = 100.0, 1000
    t = np.arange(n) / fs
    z = np.sin(2 * np.pi * t - np.pi / 2)
    unit = GaitUnit("right_foot", "Right Foot", "right", "foot", fs, t, acc={"z": z})
    result = analyse_units({"right_foot": unit}, plan)
    assert result.sources == {"right": "peak_contacts@right_foot"}
    np.testing.assert_allclose(result.strides["stride_time"], 1.0, atol=0.011)
    with pytest.raises(ParameterError, match=r"'level_g'.*above the maximum"):
        GaitConfig.parse({"events": {"foot": {"peak_contacts": {"level_g": 9}}}})


def test_broken_plugin_is_reported_and_the_builtins_survive(plugin_path: Path) -> None:
    _install(
        plugin_path,
        "[gaitscope.gait]\nmissing = gs_gait_plugin:NOT_THERE\nclash = gs_gait_plugin:CLASH\n",
    )
    with pytest.warns(RuntimeWarning):
        reload_plugins()
    errors = plugin_errors()
    assert any("'missing'" in e and "could not be loaded" in e for e in errors)
    assert any("reuses the name 'shank_gyro'" in e for e in errors)
    assert get_algorithm("shank_gyro").source == "gaitscope"


def test_a_configuration_is_resolved_once_until_the_algorithms_change(plugin_path: Path) -> None:
    config = {"parameters": {"temporal": {}}, "disabled": ["arm_swing"]}
    before = GaitConfig.parse(config).resolve()
    assert GaitConfig.parse(dict(config)).resolve() is before  # an equal configuration
    assert "peak_contacts" not in [i.name for i, _ in before.events["foot"]]
    _install(plugin_path, "[gaitscope.gait]\npeak_contacts = gs_gait_plugin:DETECTOR\n")
    reload_plugins()
    after = GaitConfig.parse(config).resolve()
    assert [i.name for i, _ in after.events["foot"]][-1] == "peak_contacts"
    assert after.to_config().disabled == before.to_config().disabled


def test_a_reload_reusing_the_old_algorithms_ids_does_not_hit_their_plans(
    plugin_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A reload frees the old plugin's objects, whose ``id()``s CPython may give the new ones:
    the plans are keyed by the registry's generation, not by ids (every id the same here, the
    worst reuse)."""
    from gaitscope.gait import _config, _registry

    monkeypatch.setattr(_config, "id", lambda obj: 0, raising=False)  # every id reused
    _install(plugin_path, "[gaitscope.gait]\npeak_contacts = gs_gait_plugin:DETECTOR\n")
    reload_plugins()
    config = {"events": {"foot": {"peak_contacts": {}}}}
    assert GaitConfig.parse(config).resolve().params_of("peak_contacts")["level_g"] == 0.5
    assert _config.plan_of_mapping(config).params_of("peak_contacts")["level_g"] == 0.5
    before = _registry.generation()
    (plugin_path / "gs_gait_plugin-0.1.dist-info" / "entry_points.txt").write_text(
        "[gaitscope.gait]\npeak_contacts = gs_gait_plugin:LOUDER\n"
    )
    reload_plugins()  # a different algorithm under the same name
    assert _registry.generation() > before
    plan = GaitConfig.parse(config).resolve()
    assert plan.params_of("peak_contacts")["level_g"] == 0.8
    assert type(plan.events["foot"][0][0].run.__self__).__name__ == "Louder"  # type: ignore[union-attr]
    assert _config.plan_of_mapping(config).params_of("peak_contacts")["level_g"] == 0.8


def test_the_generation_changes_with_every_registration() -> None:
    from gaitscope.gait import _registry

    before = _registry.generation()
    assert _registry.generation() == before  # asking does not change it
    reload_plugins()
    assert _registry.generation() == before + 1
    _registry.register(name="generation_probe", label="Probe", family="bouts", default=False)(
        lambda ctx, params: None
    )
    try:
        assert _registry.generation() == before + 2
    finally:
        del _registry._BUILTINS["generation_probe"]
        reload_plugins()
