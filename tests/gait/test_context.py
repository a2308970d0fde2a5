"""What parameter estimators see: every detector's events, none overwritten, and one toe-off
definition per side."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

import gaitscope
from gaitscope import gait, process
from gaitscope.gait import reload_plugins
from gaitscope.simulate import simulate
from tests.plugin_dist import install_plugin

PLUGIN = '''
"""A parameter estimator reporting which detectors' events it was given on the stride's foot."""
import numpy as np
from gaitscope.gait import ParameterOutput, StrideColumn


class DetectorsSeen:
    name = "detectors_seen"
    label = "Detectors seen"
    family = "parameters"
    segments = ("foot",)
    outputs = ("n_foot_detectors", "n_own_final_contacts")

    def run(self, ctx, params):
        st = ctx.strides
        n = np.full(len(st), np.nan)
        fcs = np.full(len(st), np.nan)
        for i in range(len(st)):
            unit = ctx.unit_for(str(st.side[i]), "foot")
            if unit is not None:
                n[i] = sum(1 for (u, _) in ctx.events if u == unit.unit)
                fcs[i] = ctx.final_contacts(str(st.side[i])).shape[0]
        return ParameterOutput(columns=(
            StrideColumn("n_foot_detectors", "Detectors on the foot", "", n),
            StrideColumn("n_own_final_contacts", "Final contacts of the side", "", fcs),
        ))


ESTIMATOR = DetectorsSeen()
'''


@pytest.fixture
def estimator(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[None]:
    install_plugin(
        tmp_path,
        "gs_ctx_plugin",
        PLUGIN,
        "[gaitscope.gait]\ndetectors_seen = gs_ctx_plugin:ESTIMATOR\n",
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    reload_plugins()
    yield
    monkeypatch.delitem(sys.modules, "gs_ctx_plugin", raising=False)
    monkeypatch.undo()
    reload_plugins()


def test_a_foot_carries_both_its_imu_and_its_pressure_events(
    estimator: None, tmp_path: Path
) -> None:
    """ECnsole feet run two detectors (foot IMU and pressure cells): the estimators see both,
    keyed (unit, algorithm); the side's toe offs are those of its stride source only."""
    path = tmp_path / "insoles.csv"
    simulate("ecnsole", 30.0, seed=2).write(path)
    result = gait.analyse(process(gaitscope.read(path)))
    st = result.strides
    assert len(st) > 20
    measured = ~st["excluded"]  # the table blanks the parameters of excluded strides
    assert np.count_nonzero(measured) > 20
    np.testing.assert_array_equal(st["n_foot_detectors"][measured], 2.0)
    ev = result.events
    for side in ("left", "right"):
        algorithm, unit = result.sources[side].split("@")
        own = (ev["unit"] == unit) & (ev["algorithm"] == algorithm)
        n_own = np.count_nonzero(own & (ev["kind"] == "final_contact"))
        other = (ev["unit"] == unit) & (ev["algorithm"] != algorithm)
        assert np.count_nonzero(other & (ev["kind"] == "final_contact")) > 0
        assert set(st["n_own_final_contacts"][measured & (st["side"] == side)]) == {n_own}
