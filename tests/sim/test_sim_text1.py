"""Acceptance: Text 1 ("dispensing water") on worlds/thermos_pot.yaml through the CLI.

`manualplan simulate tests/data/plans/text1.json --world worlds/thermos_pot.yaml --format json`:
press the Lock/Unlock key, pick the cup (implied), place it beneath the spout, press the Push
key — all done, each with its measured effect.
"""

from __future__ import annotations

import json

import pytest

from manualplan.cli.main import main
from manualplan.data import worlds_dir
from tests.support import DATA, DRAKE_MODELS

pytestmark = pytest.mark.pr2


@pytest.fixture(scope="module")
def text1_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("text1") / "report.json"
    code = main(["simulate", str(DATA / "plans/text1.json"),
                 "--world", str(worlds_dir() / "thermos_pot.yaml"),
                 "--drake-models", str(DRAKE_MODELS), "--format", "json", "-o", str(out)])
    return code, json.loads(out.read_text(encoding="utf-8"))


def test_text1_runs_every_step_to_done(text1_report):
    code, report = text1_report
    assert code == 0
    assert report["schema"] == "manualplan.sim-report/2"
    assert report["ok"] is True
    assert [(s["id"], s["kind"], s["status"]) for s in report["steps"]] == [
        ("1.1", "press", "done"), ("2.0", "pick", "done"),
        ("2.1", "place", "done"), ("2.2", "press", "done")]
    assert report["steps"][1]["implied"] is True
    assert all(s["sim_time"] > 0 and s["wall_time"] > 0 for s in report["steps"])


def test_text1_effects_are_measured(text1_report):
    _, report = text1_report
    lock, pick, place, push = (s["effect"] for s in report["steps"])
    for key in (lock, push):
        assert key["ok"]
        assert key["measured"]["peak_travel_m"][0] >= key["measured"]["threshold_m"]
        assert key["measured"]["final_travel_m"][0] < 0.002
    assert pick["measured"]["rise_m"] > 0.03 and pick["measured"]["in_contact"]
    # The grip is limited to about the PR2 gripper's 80 N, not whatever the PD error gives.
    assert 60 <= pick["measured"]["grip_force_n"] <= 90
    assert place["measured"]["in_region"] and place["measured"]["released"]
    assert place["measured"]["tilt_deg"] < 15
    # Beneath the spout: the manifest's region is 3 cm across.
    assert place["measured"]["error_m"] < 0.025
    assert report["ik"]["poses"] > 0


def test_text1_effects_still_hold_at_the_end(text1_report):
    _, report = text1_report
    place = report["steps"][2]
    (rests,) = place["lasting"]
    assert rests["holds"] and "broken_by" not in rests
    assert rests["condition"] == "the cup stays in beneath_spout, upright, let go"
    # The pick's "held" is superseded by the place of the same cup.
    assert report["steps"][1]["lasting"][0]["superseded_by"] == "2.1"
    final = {e["element"]: e["state"] for e in report["final_state"]}
    assert final["cup"].startswith("in beneath_spout")
    assert final["Lock/Unlock key"] == final["Push key"] == "released"
