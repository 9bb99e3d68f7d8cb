"""`manualplan simulate` on bad input, and the report's two formats (no physics here)."""

from __future__ import annotations

import json

import pytest

from manualplan.cli.main import main
from manualplan.data import worlds_dir
from manualplan.sim.primitives import Effect
from manualplan.sim.report import Report, Status, StepReport
from tests.support import DATA, DRAKE_MODELS, TEST_WORLDS, run_on_terminal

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
    with pytest.raises(SystemExit) as done:      # refused by the argument parser: exit 2
        simulate(TEXT1, "--world", THERMOS, "--time-step", "0.5")
    assert done.value.code == 2
    assert "--time-step: 0.5: give a step between" in capsys.readouterr().err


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


def test_a_manual_is_compiled_with_the_given_rules_lexicon_and_parser(tmp_path, capsys):
    manual = tmp_path / "manual.txt"
    manual.write_text("Tap the toaster.\n", encoding="utf-8")
    lexicon = tmp_path / "verbs.tsv"
    lexicon.write_text("tap\t-\tpress\n", encoding="utf-8")
    # With this lexicon "tap" is a press, so its object is looked up (before any physics).
    assert simulate(manual, "--world", THERMOS, "--lexicon", lexicon) == 2
    assert "no 'the toaster' here" in capsys.readouterr().err
    (tmp_path / "rules").mkdir()
    (tmp_path / "rules" / "bad.rules").write_text("stage extract\n\nrule r:\n    match VP <\n",
                                                  encoding="utf-8")
    assert simulate(manual, "--world", THERMOS, "--rules", tmp_path / "rules") == 2
    assert "bad.rules:3:6: error: rule r neither edits" in capsys.readouterr().err
    assert simulate(manual, "--world", THERMOS, "--parser", "stanza",
                    "--stanza-dir", tmp_path / "no-models") == 2
    assert "stanza" in capsys.readouterr().err


def test_compile_options_are_refused_for_a_plan(capsys):
    assert simulate(TEXT1, "--world", THERMOS, "--rules", "rules", "--no-cache") == 2
    assert (f"--rules, --no-cache: for compiling a manual; {TEXT1} is a plan (JSON)"
            in capsys.readouterr().err)


@pytest.mark.pr2
def test_a_terminal_sees_each_step_run_and_end():
    plan = json.loads(TEXT1.read_text(encoding="utf-8"))
    plan["steps"] = plan["steps"][:1]                       # press the Lock/Unlock key
    code, out, shown = run_on_terminal(["simulate", "-", "--world",
                                        TEST_WORLDS / "test_press.yaml"],
                                       stdin=json.dumps(plan))
    assert code == 0, shown
    assert "building the scene: test_press.yaml and the PR2 in Drake" in shown
    assert "running step 1.1: press Lock/Unlock key [press]" in shown    # while it runs
    assert "step 1.1: press Lock/Unlock key [press]: done" in shown      # when it ended
    assert out.splitlines()[0].split()[:3] == ["step", "action", "object"]
    assert "\x1b" not in out and "building" not in out
