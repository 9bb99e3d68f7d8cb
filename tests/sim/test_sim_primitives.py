"""Each primitive on a small world, run with physics and checked by what it measured.

One executor (one built station) per world, shared by that world's tests in file order: the
world keeps its state between them (what was opened stays open), as in a real run.
"""

from __future__ import annotations

import numpy as np
import pytest

from manualplan.sim.report import Status
from tests.sim.support import executor_for, plan_of, step

pytestmark = pytest.mark.pr2


@pytest.fixture(scope="module")
def press_world():
    return executor_for("test_press")


@pytest.fixture(scope="module")
def pick_world():
    return executor_for("test_pick_place")


@pytest.fixture(scope="module")
def hinge_world():
    return executor_for("test_hinge")


@pytest.fixture(scope="module")
def lift_world():
    return executor_for("test_lift")


def only(report):
    (s,) = report.steps
    return s


def test_press_moves_the_key_past_its_threshold_and_back(press_world):
    result = only(press_world.run(plan_of(step("press", "key", ["Lock/Unlock"]))))
    assert result.status is Status.DONE, result.reason
    m = result.effect.measured
    threshold = press_world.world.element("Lock/Unlock key").press.threshold
    assert m["peak_travel_m"][0] >= threshold
    assert m["final_travel_m"][0] <= press_world.world.element("Lock/Unlock key").press.release
    assert result.sim_time > 0 and result.wall_time > 0


def test_press_twice_presses_twice(press_world):
    result = only(press_world.run(plan_of(step("press", "key", ["Push"], times=2))))
    assert result.status is Status.DONE, result.reason
    assert result.effect.measured["presses"] == 2
    assert len(result.effect.measured["peak_travel_m"]) == 2
    assert min(result.effect.measured["peak_travel_m"]) >= 0.004


def test_pick_lifts_the_cup_and_place_sets_it_down_in_the_region(pick_world):
    report = pick_world.run(plan_of(
        step("pick", "cup", id="1"),
        step("place", "cup", location=("on", "target area"), id="2")))
    picked, placed = report.steps
    assert picked.status is Status.DONE, picked.reason
    assert picked.effect.measured["rise_m"] > 0.03
    assert picked.effect.measured["slip_in_gripper_m"] < 0.02
    assert picked.effect.measured["grasp"] == "cup::side_grasp"        # the one it has
    # The grip is limited to about the PR2 gripper's 80 N, not whatever the PD error gives.
    assert 60 <= picked.effect.measured["grip_force_n"] <= 90
    assert placed.status is Status.DONE, placed.reason
    m = placed.effect.measured
    assert m["in_region"] and m["released"] and m["tilt_deg"] < 15
    # The check is the world's: the cup's origin really is inside the target box.
    ex = pick_world
    region = ex.live.region(ex.world.region("target_area"))
    assert region.contains(ex.live.position(ex.world.element("cup")))


def test_close_the_open_tank_cover_by_pushing_it(lift_world):
    ex = lift_world              # its cover starts open (a test world may stage a state)
    cover = ex.world.element("Hot Water Tank cover").hinge
    closed = only(ex.run(plan_of(step("close", "cover", ["Hot", "Water", "Tank"]))))
    assert closed.status is Status.DONE, closed.reason
    m = closed.effect.measured
    assert m["start"] >= cover.open_threshold          # it really started open
    assert m["final"] <= cover.closed_threshold and m["by"] == "push"


def test_turn_the_knob(hinge_world):
    turned = only(hinge_world.run(plan_of(step("turn", "knob", ["timer"]))))
    assert turned.status is Status.DONE, turned.reason
    # The plan gives no angle: the primitive's own, a quarter turn.
    assert turned.effect.measured["requested"] == pytest.approx(np.pi / 2, abs=1e-4)
    assert abs(turned.effect.measured["turned"]) >= 0.7 * abs(turned.effect.measured["requested"])


def test_lift_then_lower_the_facing(lift_world):
    facing = lift_world.world.element("front facing").lift
    lifted = only(lift_world.run(plan_of(step("lift", "facing", ["front"]))))
    assert lifted.status is Status.DONE, lifted.reason
    assert lifted.effect.measured["final"] >= facing.up_threshold
    lowered = only(lift_world.run(plan_of(step("lower", "facing", ["front"]))))
    assert lowered.status is Status.DONE, lowered.reason
    assert lowered.effect.measured["final"] <= facing.down_threshold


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
