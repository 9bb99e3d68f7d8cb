"""The report's contract and the lasting-effects bookkeeping, without physics: the published
schema is the one the report's dataclasses generate, a report validates against it, and the
ledger supersedes, breaks and end-checks conditions as the executor relies on."""

from __future__ import annotations

import json
from dataclasses import dataclass

import jsonschema
import pytest

from manualplan.sim import report as report_module
from manualplan.sim.executor import with_lasting
from manualplan.sim.lasting import END, ElementState, Ledger, Verdict
from manualplan.sim.primitives import Effect
from manualplan.sim.report import REPORT_SCHEMA, Report, Status, StepReport, report_schema


@dataclass(frozen=True)
class Scripted:
    """A lasting condition whose checks give the next answer of a script (shared list)."""

    element: str
    answers: list

    def describe(self) -> str:
        return f"the {self.element} stays open"

    def check(self, live) -> Verdict:
        holds = self.answers.pop(0)
        return Verdict(holds, {"position": 1.1 if holds else 0.87},
                       f"the {self.element} is at {1.1 if holds else 0.87:.2f}")


def step_report(step_id: str, status: Status = Status.DONE) -> StepReport:
    return StepReport(step_id, "open", "open", "door", False, status, "moved",
                      Effect(True, {"final": 1.12}, "door_hinge moved 0.00 → 1.12"), 3.0, 2.0)


def test_committed_report_schema_is_the_generated_one():
    assert report_module.main(["--check"]) == 0, (
        "manualplan/sim/report.schema.json is stale: run `python -m manualplan.sim.report`")
    committed = json.loads(report_module.SCHEMA_PATH.read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(committed)
    assert committed["$id"] == REPORT_SCHEMA
    assert committed["$defs"]["status"]["enum"] == [s.value for s in Status]


def test_a_later_step_that_breaks_an_effect_undid_it():
    ledger = Ledger()
    door = Scripted("door", [True, True, False])
    ledger.after_step("1.1", ("door",), (door,), live=None)      # added and checked: holds
    ledger.after_step("2.1", ("mug",), (), live=None)           # the door no longer open
    (kept,) = ledger.of_step("1.1")
    assert kept.broken_by == "2.1" and not kept.active
    report = with_lasting(step_report("1.1"), ledger.of_step("1.1"))
    assert report.status is Status.UNDONE and report.undone_by == "2.1"
    assert report.reason == "undone by step 2.1: the door is at 0.87"
    assert report.lasting[0].broken_by == "2.1" and not report.lasting[0].holds


def test_a_later_step_on_the_same_element_supersedes_instead():
    ledger = Ledger()
    ledger.after_step("1.1", ("door",), (Scripted("door", [True, True]),), live=None)
    ledger.after_step("3.1", ("door",), (), live=None)           # "close the door"
    (kept,) = ledger.of_step("1.1")
    assert kept.superseded_by == "3.1" and kept.broken_by is None
    assert with_lasting(step_report("1.1"), [kept]).status is Status.DONE
    assert ledger.active() == []


def test_the_end_of_plan_check_and_a_step_undone_by_its_own_retreat():
    ledger = Ledger()
    ledger.after_step("1.1", ("door",), (Scripted("door", [True, True, False]),), live=None)
    ledger.at_end(live=None)
    end = with_lasting(step_report("1.1"), ledger.of_step("1.1"))
    assert end.undone_by == END and end.reason.startswith("undone at the end of the plan")
    own = Ledger()
    own.after_step("4.1", ("cover",), (Scripted("cover", [True, False]),), live=None)
    assert with_lasting(step_report("4.1"), own.of_step("4.1")).reason.startswith(
        "undone by its own retreat")


def test_a_report_validates_against_the_published_schema_and_shows_undone_by():
    ledger = Ledger()
    ledger.after_step("1.1", ("door",), (Scripted("door", [True, False]),), live=None)
    steps = (with_lasting(step_report("1.1"), ledger.of_step("1.1")),
             step_report("2.1", Status.ALREADY), step_report("3", Status.SKIPPED))
    report = Report.of("plan.json", "worlds/microwave.yaml", steps,
                       {"time_step": 0.005, "contact_model": "point"}, (0.004, 0.012),
                       (ElementState("door", "hinge", "partly open", {"position": 0.87}),))
    data = json.loads(report.to_json_text())
    jsonschema.Draft202012Validator(report_schema()).validate(data)
    assert data["ok"] is False and data["counts"]["undone"] == 1
    assert data["steps"][0]["undone_by"] == "1.1" and "undone_by" not in data["steps"][1]
    assert data["ik"] == {"poses": 2, "mean_ms": 8.0, "p90_ms": 4.0}
    table = report.to_table()
    assert "undone by 1.1" in table and "final state:" in table and "door: partly open" in table
    bad = {**data, "steps": [{**data["steps"][0], "status": "half done"}]}
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.Draft202012Validator(report_schema()).validate(bad)
