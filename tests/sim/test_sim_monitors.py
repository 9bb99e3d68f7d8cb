"""With physics: prohibitions watched during a run (a plan that breaks one on purpose is
reported as a violation, with the step, the time and what was measured; a clean plan as held),
a wait of 20 minutes fast-forwarded, and a schedule reported, not repeated. One executor per
world for the module; each world's runs follow one another in it."""

from __future__ import annotations

import time
from dataclasses import replace

import pytest

from manualplan.plan.model import (ActionKind, Condition, Constraint, Duration, ObjectRef, Plan,
                                   Schedule, SentenceInfo, Step)
from manualplan.sim.monitors import Verdict
from manualplan.sim.report import Status
from tests.sim.support import executor_for, step

pytestmark = pytest.mark.pr2


def prohibition(sentence, action, kind, head, mods=(), condition=None) -> Constraint:
    return Constraint(sentence, "forbid", action, ObjectRef(head, tuple(mods)),
                      action_kind=ActionKind(kind),
                      condition=Condition.from_text(condition) if condition else None)


def plan_with(constraints, *steps, sentences=()) -> Plan:
    infos = tuple(SentenceInfo(i, text, (0, len(text))) for i, text in sentences)
    return Plan(source="<test>", title=None, steps=steps, constraints=tuple(constraints),
                sentences=infos)


@pytest.fixture(scope="module")
def thermos_runs():
    """A clean plan, then a plan that presses the key the text forbids to touch."""
    executor = executor_for("thermos_pot")
    touch = prohibition(1, "touch", "press", "key", ("Push",))
    wait = Step(id="2.1", sentence=2, action="wait", kind=ActionKind.WAIT,
                duration=Duration("20 minutes", 1200.0))
    lock = replace(step("press", "key", ("Lock/Unlock",), id="3.1"),
                   schedule=Schedule("once a week", 1, 1.0, "week"))
    clean = plan_with([touch], wait, lock, sentences=[(1, "Do not touch the Push key.")])
    started = time.perf_counter()
    clean_report = executor.run(clean)
    clean_wall = time.perf_counter() - started
    boiling = prohibition(2, "open", "open", "lid", condition="while the water is boiling")
    broken = plan_with([touch, boiling], step("press", "key", ("Push",), id="4.1"),
                       sentences=[(1, "Do not touch the Push key."),
                                  (2, "Do not open the lid while the water is boiling.")])
    return clean_report, clean_wall, executor.run(broken)


def test_a_clean_plan_holds_its_prohibition(thermos_runs):
    clean, _, _ = thermos_runs
    (touch,) = clean.constraints
    assert clean.ok and touch.verdict is Verdict.HELD and touch.violation is None
    # Watched all along, not only at step ends: at 20 ms, a press alone is dozens of samples.
    assert touch.samples > 100 and touch.watched == "contact between the robot and the Push key"


def test_a_plan_breaking_a_prohibition_is_reported_violated_with_step_time_and_measure(
        thermos_runs):
    clean, _, broken = thermos_runs
    touch, boiling = broken.constraints
    assert not broken.ok and broken.steps[0].status is Status.DONE
    assert touch.verdict is Verdict.VIOLATED and touch.text == "Do not touch the Push key."
    v = touch.violation
    assert v.step == "4.1" and v.measured["force_n"] >= 0.05
    assert "between the robot's" in v.what and "Push key" in v.what
    # The violation happened during the press: after the clean run ended, within the step.
    assert clean.sim_time < v.time < clean.sim_time + broken.sim_time + 1.0
    assert 0 < touch.violations < touch.samples
    assert boiling.verdict is Verdict.NOT_MONITORABLE
    assert boiling.reason.startswith("this world does not model 'while the water is boiling'")


def test_a_long_wait_is_fast_forwarded_and_a_schedule_reported_not_repeated(thermos_runs):
    clean, wall, _ = thermos_runs
    wait, lock = clean.steps
    assert wait.status is Status.DONE and wait.sim_time == pytest.approx(1200.0, abs=0.5)
    assert wait.fast_forwarded > 1190 and wall < 120      # 20 min of waiting cost seconds
    assert wait.effect.measured["fast_forwarded_s"] == pytest.approx(wait.fast_forwarded)
    assert "fast-forwarded with the robot holding still (the world at rest)" in wait.reason
    assert clean.fast_forwarded == wait.fast_forwarded
    assert clean.real_time_factor < 50                    # physics time only, not the clock
    assert lock.schedule == "once a week" and lock.effect.measured["presses"] == 1


@pytest.fixture(scope="module")
def door_during_cooking():
    """Start cooking (60 s in this world), then open the door at once."""
    executor = executor_for("test_hinge")
    rule = prohibition(1, "open", "open", "door", condition="during cooking")
    plan = plan_with([rule], step("press", "button", ("start",), id="2.1"),
                     step("open", "door", id="3.1"),
                     sentences=[(1, "Do not open the door during cooking.")])
    return executor.run(plan)


def test_opening_the_door_while_cooking_is_a_violation_of_a_joint_state(door_during_cooking):
    report = door_during_cooking
    (rule,) = report.constraints
    assert [s.status for s in report.steps] == [Status.DONE, Status.DONE]
    assert rule.verdict is Verdict.VIOLATED and rule.watched == "the door becoming open, while cooking"
    assert rule.violation.step == "3.1" and rule.violation.measured["position"] >= 1.0
    assert not report.ok
