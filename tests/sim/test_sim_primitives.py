"""Primitives on small worlds, run with physics and checked by what they measured: what the
acceptance scenarios (tests/sim/test_sim_acceptance.py, one manual per shipped world, which
open, close, lift, lower, turn, press, pick, place, insert and remove) leave out: a step
repeated, "push" as a press, a pose out of reach, kinds no primitive carries out.

One executor (one built station) per world, shared by that world's tests in file order: the
world keeps its state between them, as in a real run.
"""

from __future__ import annotations

import pytest

from manualplan.sim.report import Status
from tests.sim.support import executor_for, plan_of, step

pytestmark = pytest.mark.pr2


@pytest.fixture(scope="module")
def press_world():
    return executor_for("test_press")


def only(report):
    (s,) = report.steps
    return s


def test_push_twice_presses_the_key_twice(press_world):
    result = only(press_world.run(plan_of(step("push", "key", ["Push"], times=2))))
    assert result.status is Status.DONE, result.reason
    assert result.effect.measured["presses"] == 2
    key = press_world.world.element("Push key").press
    assert max(result.effect.measured["final_travel_m"]) <= key.release
    assert len(result.effect.measured["peak_travel_m"]) == 2
    assert min(result.effect.measured["peak_travel_m"]) >= 0.004


def test_an_unreachable_cup_fails_with_the_reason_and_stops_the_run():
    ex = executor_for("test_unreachable")
    report = ex.run(plan_of(step("pick", "cup", id="1"),
                            step("place", "cup", location=("on", "counter"), id="2")))
    failed, after = report.steps
    assert failed.status is Status.FAILED
    assert not report.ok and report.failed_step is failed
    assert "reach" in failed.effect.message
    assert failed.effect.measured["miss_m"] > 0.01
    assert failed.effect.measured["grasps_tried"] == ["cup::side_grasp"]
    assert after.status is Status.NOT_RUN


def test_actions_without_a_primitive_are_skipped_never_done(press_world):
    report = press_world.run(plan_of(step("fill", "key", ["Push"], id="1"),
                                     step("plug", "key", ["Push"], id="2"),
                                     step("pick", "key", ["Push"], id="3")))
    assert [s.status for s in report.steps] == [Status.SKIPPED] * 3
    assert "not simulated" in report.steps[0].reason
    assert "cannot pick" in report.steps[2].reason
    assert report.ok
