"""Amounts in the plan: the phrases manuals write read into typed settings, durations and
schedules (plan/amounts.py), and the compiler giving them to the right steps on hand-bracketed
trees (rules/45-amounts.rules), the words they state claimed from locations, repetitions,
conditions and objects."""

from __future__ import annotations

import math
from dataclasses import replace

import jsonschema
import pytest

from manualplan.plan import schema
from manualplan.plan.amounts import read_duration, read_schedule, read_setting
from manualplan.plan.model import (ActionKind, Condition, Duration, Plan, Schedule, Setting,
                                   Step)

MINUTE = 60.0


@pytest.mark.parametrize("text, seconds, upto, bound", [
    ("for 20 minutes", 20 * MINUTE, None, None),
    ("20 min.", 20 * MINUTE, None, None),
    ("30s", 30, None, None),
    ("2 hrs", 7200, None, None),
    ("10-15 seconds", 10, 15, None),
    ("3 - 5 seconds", 3, 5, None),
    ("half an hour", 30 * MINUTE, None, None),
    ("a quarter of an hour", 15 * MINUTE, None, None),
    ("for 1 1/2 hours", 90 * MINUTE, None, None),
    ("1 hour 30 minutes", 90 * MINUTE, None, None),
    ("ten minutes", 10 * MINUTE, None, None),
    ("for about 20 minutes", 20 * MINUTE, None, "about"),
    ("for at least 30 minutes", 30 * MINUTE, None, "at least"),
    ("up to 2 minutes", 2 * MINUTE, None, "at most"),
    ("a few minutes", 3 * MINUTE, None, "about"),
    ("overnight", 8 * 3600, None, "about"),
])
def test_durations_are_read_from_real_phrasing(text, seconds, upto, bound):
    assert read_duration(text.split(), text) == Duration(text, seconds, upto, bound)


@pytest.mark.parametrize("text", ["until it clicks", "for a while", "the minutes", "3 times"])
def test_what_states_no_duration_is_none(text):
    assert read_duration(text.split(), text) is None


@pytest.mark.parametrize("text, expected", [
    ("to 4", Setting("to 4", "to", value=4.0)),
    ("to position 3", Setting("to position 3", "to", value=3.0)),
    ("to setting 3", Setting("to setting 3", "to", value=3.0)),
    ("to 3 minutes", Setting("to 3 minutes", "to", value=3.0, unit="minute")),
    ("to 180 degrees", Setting("to 180 degrees", "to", value=180.0, unit="degree")),
    ("to MAX", Setting("to MAX", "to", label="max")),
    ("to the OFF position", Setting("to the OFF position", "to", label="off")),
    ("to the desired setting", Setting("to the desired setting", "to")),
    ("to the right", Setting("to the right", "by", direction="clockwise")),
    ("a quarter turn", Setting("a quarter turn", "by", angle=math.pi / 2)),
    ("half a turn", Setting("half a turn", "by", angle=math.pi)),
    ("one full turn", Setting("one full turn", "by", angle=2 * math.pi)),
    ("three quarters of a turn", Setting("three quarters of a turn", "by", angle=1.5 * math.pi)),
    ("90 degrees", Setting("90 degrees", "by", angle=math.pi / 2)),
    ("180°", Setting("180°", "by", angle=math.pi)),
    ("counterclockwise", Setting("counterclockwise", "by", direction="counterclockwise")),
    ("fully", Setting("fully", "fully")),
    ("all the way", Setting("all the way", "fully")),
])
def test_settings_are_read_from_real_phrasing(text, expected):
    got = read_setting(text.split(), text)
    assert got is not None and replace(got, angle=None) == replace(expected, angle=None)
    assert (got.angle is None) == (expected.angle is None)
    if expected.angle is not None:
        assert got.angle == pytest.approx(expected.angle)


@pytest.mark.parametrize("text", ["to the sink", "to the service centre", "the knob"])
def test_a_place_is_no_setting(text):
    assert read_setting(text.split(), text) is None


@pytest.mark.parametrize("text, times, every, unit", [
    ("once a week", 1, 1.0, "week"),
    ("twice a month", 2, 1.0, "month"),
    ("three times a year", 3, 1.0, "year"),
    ("every month", 1, 1.0, "month"),
    ("every 3 months", 1, 3.0, "month"),
    ("every other day", 1, 2.0, "day"),
    ("once every two weeks", 1, 2.0, "week"),
    ("after each use", 1, 1.0, "use"),
    ("weekly", 1, 1.0, "week"),
    ("fortnightly", 1, 2.0, "week"),
    ("regularly", 1, None, None),
])
def test_schedules_are_read_from_real_phrasing(text, times, every, unit):
    assert read_schedule(text.split(), text) == Schedule(text, times, every, unit)


def test_three_months_alone_is_no_schedule():
    assert read_schedule(["3", "months"], "3 months") is None


# -- the compiler ---------------------------------------------------------------------------------

def only(plan) -> Step:
    (step,) = [s for s in plan.steps if not s.implied]
    return step


def test_turn_to_a_number_is_a_setting_not_a_location(compile_trees):
    step = only(compile_trees(
        "(ROOT (S (VP (VB Turn) (NP (DT the) (NN dial)) (PP (TO to) (NP (CD 4)))) (. .)))"))
    assert (step.kind, step.setting, step.location) == (
        ActionKind.TURN, Setting("to 4", "to", value=4.0), None)


def test_set_the_timer_to_minutes_sets_a_control_no_pick_no_place(compile_trees):
    plan = compile_trees("(ROOT (S (VP (VB Set) (NP (DT the) (NN timer)) (PP (TO to) "
                         "(NP (CD 2) (NNS minutes)))) (. .)))")
    (step,) = plan.steps
    assert (step.action, step.kind, step.object.head) == ("set", ActionKind.TURN, "timer")
    assert step.setting == Setting("to 2 minutes", "to", value=2.0, unit="minute")
    assert not any("destination" in d.message for d in plan.diagnostics)


def test_a_place_phrase_stays_the_location_of_a_place(compile_trees):
    plan = compile_trees("(ROOT (S (VP (VB Return) (NP (DT the) (NN cup)) (PP (TO to) "
                         "(NP (PRP$ its) (JJ original) (NN position)))) (. .)))")
    step = only(plan)
    assert step.kind is ActionKind.PLACE and step.setting is None
    assert step.location.object.head == "position"


def test_angle_and_direction_of_one_turn_are_one_setting(compile_trees):
    step = only(compile_trees(
        "(ROOT (S (VP (VB Turn) (NP (DT the) (NN knob)) (NP (DT a) (JJ quarter) (NN turn)) "
        "(ADVP (RB clockwise))) (. .)))"))
    assert step.setting.mode == "by" and step.setting.angle == pytest.approx(math.pi / 2)
    assert (step.setting.direction, step.setting.text) == ("clockwise", "a quarter turn clockwise")


def test_half_a_turn_the_parser_split_is_put_back_together(compile_trees):
    step = only(compile_trees(
        "(ROOT (S (VP (VB Turn) (NP (DT the) (NN knob) (NN half)) (NP (DT a) (NN turn))) (. .)))"))
    assert step.object.name == "knob" and step.setting.angle == pytest.approx(math.pi)


def test_as_far_as_it_will_go_is_fully_and_no_condition(compile_trees):
    step = only(compile_trees(
        "(ROOT (S (VP (VB Turn) (NP (DT the) (NN knob)) (ADVP (RB as) (RB far)) (SBAR (IN as) "
        "(S (NP (PRP it)) (VP (MD will) (VP (VB go)))))) (. .)))"))
    assert step.setting == Setting("as far as it will go", "fully") and step.condition is None


def test_a_setting_is_not_given_to_a_step_it_cannot_turn(compile_trees):
    step = only(compile_trees(
        "(ROOT (S (VP (VB Clean) (NP (DT the) (NN filter)) (ADVP (RB completely))) (. .)))"))
    assert step.setting is None and step.kind is not ActionKind.TURN


def test_wait_a_duration_has_the_duration_and_no_object(compile_trees):
    plan = compile_trees("(ROOT (S (VP (VB Wait) (NP (DT a) (JJ few) (NNS minutes))) (. .)))",
                         "(ROOT (S (VP (VB Wait) (PP (IN for) (NP (CD 10-15) (NNS seconds)))) (. .)))")
    first, second = plan.steps
    assert (first.kind, first.object, first.duration) == (
        ActionKind.WAIT, None, Duration("a few minutes", 180.0, bound="about"))
    assert second.duration == Duration("for 10-15 seconds", 10.0, upto=15.0)


def test_allow_it_to_cool_for_a_time_is_a_wait_of_that_time(compile_trees):
    step = only(compile_trees(
        "(ROOT (S (VP (VB Allow) (NP (DT the) (NN water)) (S (VP (TO to) (VP (VB cool) "
        "(PP (IN for) (NP (CD 10) (NNS minutes))))))) (. .)))"))
    assert step.kind is ActionKind.WAIT and step.duration.seconds == 600


def test_a_schedule_is_kept_as_a_schedule_never_as_repetitions(compile_trees):
    plan = compile_trees(
        "(ROOT (S (VP (VB Descale) (NP (DT the) (NN kettle)) (ADVP (RB twice)) "
        "(NP (DT a) (NN month))) (. .)))",
        "(ROOT (S (VP (VB Run) (NP (DT the) (NN dishwasher)) (ADVP (RB once)) "
        "(NP (DT a) (NN week))) (. .)))",
        "(ROOT (S (VP (VB Press) (NP (DT the) (NN key)) (ADVP (RB twice))) (. .)))")
    descale, run, press = plan.steps
    assert (descale.times, descale.schedule) == (1, Schedule("twice a month", 2, 1.0, "month"))
    assert (run.times, run.duration, run.schedule.unit) == (1, None, "week")
    assert (press.times, press.schedule) == (2, None)


def test_a_prohibition_keeps_its_condition_and_action_kind(compile_trees):
    plan = compile_trees(
        "(ROOT (S (VP (VB Do) (RB not) (VP (VB open) (NP (DT the) (NN door)) (PP (IN during) "
        "(NP (NN cooking))))) (. .)))",
        "(ROOT (S (ADVP (RB Never)) (VP (VB touch) (NP (DT the) (NN warming) (NN plate))) (. .)))")
    door, plate = plan.constraints
    assert (door.action, door.action_kind, door.condition) == (
        "open", ActionKind.OPEN, Condition("during", "during cooking"))
    assert (plate.action, plate.action_kind, plate.condition) == ("touch", ActionKind.PRESS, None)


def test_amounts_round_trip_and_validate_against_the_schema(compile_trees):
    plan = compile_trees(
        "(ROOT (S (VP (VB Turn) (NP (DT the) (NN timer)) (PP (TO to) (NP (CD 3) (NNS minutes)))) (. .)))",
        "(ROOT (S (VP (VB Wait) (NP (CD 20) (NNS minutes))) (. .)))",
        "(ROOT (S (VP (VB Clean) (NP (DT the) (NN filter)) (NP (DT every) (NN month))) (. .)))",
        "(ROOT (S (VP (VB Do) (RB not) (VP (VB open) (NP (DT the) (NN door)) (PP (IN during) "
        "(NP (NN cooking))))) (. .)))")
    data = plan.to_json()
    jsonschema.validate(data, schema.plan_schema())
    assert Plan.from_json(data) == plan
    turn, wait, clean = data["steps"]
    assert turn["setting"] == {"text": "to 3 minutes", "mode": "to", "value": 3.0, "unit": "minute"}
    assert wait["duration"] == {"text": "20 minutes", "seconds": 1200.0}
    assert clean["schedule"] == {"text": "every month", "times": 1, "every": 1.0, "unit": "month"}
    assert data["constraints"][0]["condition"] == "during cooking"


def test_a_hand_written_plan_with_a_bad_amount_is_refused_by_name():
    data = {"schema": "manualplan.plan/2", "steps": [
        {"id": "1", "sentence": 1, "action": "wait", "kind": "wait",
         "duration": {"text": "forever", "seconds": "long"}}]}
    with pytest.raises(Exception, match=r"steps\[0\]\.duration\.seconds: expected a number"):
        Plan.from_json(data)
