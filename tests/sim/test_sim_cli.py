"""`manualplan simulate` on bad input, and the report's two formats (no physics here)."""

from __future__ import annotations

import json

import pytest

from manualplan.cli.main import main
from manualplan.data import worlds_dir
from manualplan.sim.primitives import Effect
from manualplan.sim.report import Report, Status, StepReport
from tests.support import DATA, DRAKE_MODELS, TEST_WORLDS

THERMOS = str(worlds_dir() / "thermos_pot.yaml")
TEXT1 = DATA / "plans/text1.json"


def simulate(*args) -> int:
    return main(["simulate", *map(str, args)])


def test_not_json_names_the_file_and_position(tmp_path, capsys):
    bad = tmp_path / "plan.json"
    bad.write_text('{"schema": "manualplan.plan/1", "steps": [\n  {"id": 1,,}]}', encoding="utf-8")
    assert simulate(bad, "--world", THERMOS) == 2
    err = capsys.readouterr().err
    assert f"{bad}:2:" in err and "not valid JSON" in err
    assert "Traceback" not in err


def test_wrong_schema_is_refused(tmp_path, capsys):
    bad = tmp_path / "plan.json"
    bad.write_text(json.dumps({"schema": "something/else", "steps": []}), encoding="utf-8")
    assert simulate(bad, "--world", THERMOS) == 2
    assert "expected schema 'manualplan.plan/1'" in capsys.readouterr().err


def test_empty_file_is_refused(tmp_path, capsys):
    empty = tmp_path / "plan.json"
    empty.write_text("  \n", encoding="utf-8")
    assert simulate(empty, "--world", THERMOS) == 2
    assert "empty" in capsys.readouterr().err


def test_unknown_object_lists_candidates_before_building_the_scene(tmp_path, capsys):
    plan = json.loads(TEXT1.read_text(encoding="utf-8"))
    plan["steps"][0]["object"] = {"head": "toaster", "modifiers": [], "text": "the toaster"}
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(plan), encoding="utf-8")
    assert simulate(path, "--world", THERMOS) == 2
    err = capsys.readouterr().err
    assert "toaster" in err and "Lock/Unlock key" in err   # the candidates are listed


def test_unknown_world_file(capsys):
    assert simulate(TEXT1, "--world", worlds_dir() / "no_such_world.yaml") == 2
    assert "no_such_world.yaml" in capsys.readouterr().err


def test_time_step_out_of_range(capsys):
    assert simulate(TEXT1, "--world", THERMOS, "--time-step", "0.5") == 2
    assert "--time-step" in capsys.readouterr().err


def test_drake_models_without_the_pr2(tmp_path, capsys):
    assert simulate(TEXT1, "--world", THERMOS, "--drake-models", tmp_path) == 2
    assert "pr2_description" in capsys.readouterr().err


def report_of(*statuses: Status) -> Report:
    steps = []
    for i, status in enumerate(statuses):
        effect = None
        if status in (Status.DONE, Status.FAILED):
            effect = Effect(status is Status.DONE, {"rise_m": 0.09 if status is Status.DONE else 0.0},
                            "lifted" if status is Status.DONE else "pick failed: not lifted")
        steps.append(StepReport(str(i + 1), "pick", "pick", "cup", False, status,
                                "skipped: no primitive" if status is Status.SKIPPED else "",
                                effect, sim_time=2.0, wall_time=1.0))
    return Report.of("plan.json", "worlds/w.yaml", tuple(steps))


def test_report_json_counts_and_real_time_factor():
    data = report_of(Status.DONE, Status.SKIPPED, Status.FAILED, Status.NOT_RUN).to_json()
    assert data["ok"] is False
    assert data["counts"] == {"done": 1, "already": 0, "undone": 0, "failed": 1, "skipped": 1,
                              "not run": 1}
    assert data["real_time_factor"] == pytest.approx(2.0)
    assert data["steps"][2]["effect"]["measured"] == {"rise_m": 0.0}


def test_report_table_shows_the_failed_step_and_its_measurements():
    table = report_of(Status.DONE, Status.FAILED).to_table()
    assert "step 2 failed: pick failed: not lifted" in table
    assert "rise_m: 0.0" in table
    assert report_of(Status.DONE, Status.SKIPPED).ok
    assert report_of(Status.DONE, Status.ALREADY).ok
    assert not report_of(Status.UNDONE, Status.DONE).ok      # an effect undone is not achieved


@pytest.mark.slow
def test_record_writes_a_standalone_meshcat_replay(tmp_path, capsys):
    drake_models = DRAKE_MODELS
    if not (drake_models / "pr2_description").is_dir():
        pytest.skip(f"no local drake_models at {drake_models} (the PR2 model)")
    plan = json.loads(TEXT1.read_text(encoding="utf-8"))
    plan["steps"] = plan["steps"][:1]                       # press the Lock/Unlock key
    path, replay = tmp_path / "plan.json", tmp_path / "replay.html"
    path.write_text(json.dumps(plan), encoding="utf-8")
    assert simulate(path, "--world", TEST_WORLDS / "test_press.yaml", "--drake-models",
                    drake_models, "--record", replay) == 0
    html = replay.read_text(encoding="utf-8")
    assert html.lstrip().lower().startswith("<!doctype html") and "meshcat" in html.lower()
    assert len(html) > 100_000                              # the recorded animation is in it
    out = capsys.readouterr()
    assert "done" in out.out and "localhost" in out.err


def test_a_plan_without_steps_is_refused(tmp_path, capsys):
    plan = json.loads(TEXT1.read_text(encoding="utf-8"))
    plan["steps"] = []
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(plan), encoding="utf-8")
    assert simulate(path, "--world", THERMOS) == 2
    assert "no steps" in capsys.readouterr().err
