"""``gaitscope algorithms`` lists the registry, as JSON too."""

from __future__ import annotations

import json

import pytest

from gaitscope.cli import run


def test_lists_and_describes(capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["algorithms", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    names = [a["name"] for a in data["algorithms"]]
    assert names[:3] == ["acc", "gyro", "int"] and "vqf" in names
    assert run(["algorithms", "--kind", "orientation", "--json"]) == 0
    kinds = {a["kind"] for a in json.loads(capsys.readouterr().out)["algorithms"]}
    assert kinds == {"orientation"}
    assert run(["algorithms", "kf"]) == 0
    out = capsys.readouterr().out
    assert "KF Alpha" in out and "defaults on trunk: alpha 100, beta 0.01" in out


def test_unknown_algorithm_is_a_user_error(capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["algorithms", "kalman"]) == 2
    assert "unknown orientation algorithm 'kalman'" in capsys.readouterr().err
