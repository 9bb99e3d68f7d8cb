"""Acceptance: Text 2 ("how to operate" a coffee maker) on worlds/coffee_maker.yaml.

The steps a PR2 can do are done (lift the front facing, place the K-Cup into the housing,
lower the facing, press the water marking button, which opens the tank by itself, close the
tank cover, place the cup on the drip tray, press BREWNOW), and every effect still holds at
the end of the plan; the rest are skipped with their reasons: placing the brewer
(fixed here), the protective sheet (named in the manifest as not modelled), plugging in and
filling with water (no primitive). An object the world does not have is still an error.
"""

from __future__ import annotations

import json

import pytest

from manualplan.cli.main import main
from manualplan.data import worlds_dir
from tests.support import DATA, DRAKE_MODELS

pytestmark = pytest.mark.pr2

PLAN = DATA / "plans/text2.json"
WORLD = worlds_dir() / "coffee_maker.yaml"
DONE = {"3.1", "4.0", "4.1", "5.1", "6.1", "8.1", "9.0", "9.1", "10.1"}
SKIPPED = {"1.1": "fixed", "1.2": "not modelled", "1.3": "plug", "7.1": "fill"}


def test_an_object_the_world_lacks_is_refused_with_the_candidates(tmp_path, capsys):
    plan = json.loads(PLAN.read_text(encoding="utf-8"))
    sheet = next(s for s in plan["steps"] if s["id"] == "1.2")
    sheet["object"] = {"head": "filter", "modifiers": ["water"], "text": "water filter"}
    path = tmp_path / "text2_filter.json"
    path.write_text(json.dumps(plan), encoding="utf-8")
    assert main(["simulate", str(path), "--world", str(WORLD)]) == 2
    err = capsys.readouterr().err
    assert "water filter" in err and "Brewer" in err and "Traceback" not in err


@pytest.fixture(scope="module")
def text2_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("text2") / "report.json"
    code = main(["simulate", str(PLAN), "--world", str(WORLD),
                 "--drake-models", str(DRAKE_MODELS), "--format", "json", "-o", str(out)])
    return code, json.loads(out.read_text(encoding="utf-8"))


def test_text2_skips_what_a_pr2_cannot_do_with_reasons(text2_report):
    _, report = text2_report
    by_id = {s["id"]: s for s in report["steps"]}
    for step_id, why in SKIPPED.items():
        assert by_id[step_id]["status"] == "skipped"
        assert why in by_id[step_id]["reason"]
    # Nothing skipped or failed is ever reported done, and each done step measured its effect.
    for s in report["steps"]:
        if s["status"] == "done":
            assert s["effect"]["ok"] and s["effect"]["measured"]
        else:
            assert s["effect"] is None or not s["effect"]["ok"]
    assert by_id["3.1"]["status"] == "done"             # the facing is lifted
    assert by_id["3.1"]["effect"]["measured"]["final"] >= 1.1


def test_text2_does_every_step_a_pr2_can(text2_report):
    code, report = text2_report
    by_id = {s["id"]: s for s in report["steps"]}
    failed = [(s["id"], s["reason"]) for s in report["steps"] if s["status"] == "failed"]
    assert not failed, failed
    assert {i for i, s in by_id.items() if s["status"] == "done"} == DONE
    assert code == 0


def test_text2_effects_are_measured(text2_report):
    _, report = text2_report
    by_id = {s["id"]: s for s in report["steps"]}
    assert by_id["3.1"]["effect"]["measured"]["final"] >= 1.1          # facing up
    assert by_id["5.1"]["effect"]["measured"]["final"] <= 0.05         # and down again
    assert by_id["4.1"]["effect"]["measured"]["in_region"]             # K-Cup in the housing
    assert by_id["8.1"]["effect"]["measured"]["final"] <= 0.05         # tank cover closed
    assert by_id["9.1"]["effect"]["measured"]["in_region"]             # cup in the dispense area
    for press in ("6.1", "10.1"):
        m = by_id[press]["effect"]["measured"]
        assert m["peak_travel_m"][0] >= m["threshold_m"]


def test_the_water_marking_button_opens_the_tank_by_itself(text2_report):
    # Not staged: the cover starts closed, and the press releases it (the world's cause).
    _, report = text2_report
    by_id = {s["id"]: s for s in report["steps"]}
    caused = by_id["6.1"]["effect"]["measured"]["caused"]["Hot Water Tank cover"]
    assert caused["start"] <= 0.05 and caused["final"] >= caused["threshold"]
    assert "by itself" in by_id["6.1"]["effect"]["message"]
    (opened,) = by_id["6.1"]["lasting"]
    assert opened["superseded_by"] == "8.1"           # the cover is closed by step 8
    assert by_id["8.1"]["effect"]["measured"]["start"] >= 0.6


def test_text2_effects_all_hold_at_the_end(text2_report):
    _, report = text2_report
    broken = [(s["id"], held["found"]) for s in report["steps"] for held in s["lasting"]
              if not held["holds"]]
    assert not broken
    final = {e["element"]: e["state"] for e in report["final_state"]}
    assert final["front facing"] == "down" and final["Hot Water Tank cover"] == "closed"
    assert final["K-Cup"].startswith("in kcup_housing")
    assert final["coffee cup"].startswith("in dispense_area")
